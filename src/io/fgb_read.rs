//! FlatGeobuf input (through the `flatgeobuf` crate; feature `gis`): the vertices of every
//! feature's geometry as points, each feature's properties as attributes, the header's CRS.
//!
//! Every geometry type gives its vertices (points, line and ring vertices, the parts of
//! multi-geometries and collections, curve control points), in file order; a closed ring
//! gives its closing vertex again as a duplicate, which the triangulation merges. A feature
//! without a geometry gives no points but keeps its record. Before the crate reads a
//! feature, its size is checked against what is left of the file, so a damaged size never
//! allocates more than the file holds.
//!
//! ```
//! use outliner::io::fgb_read;
//! let err = fgb_read::read(b"fgb\x03fgb\x00\x04\x00\x00\x00abcd").unwrap_err();
//! assert!(err.to_string().starts_with("header: "), "{err}");
//! ```

use super::attributes::{Attributes, Field, Values};
use super::crs::Crs;
use crate::geometry::Point;
use flatgeobuf::geozero::error::GeozeroError;
use flatgeobuf::geozero::{
    ColumnValue, FeatureProperties, GeomProcessor, GeozeroGeometry, PropertyProcessor,
};
use flatgeobuf::{FallibleStreamingIterator, FgbReader, packed_r_tree::PackedRTree};
use serde_json::Value;
use std::io::Cursor;

/// Points read from a FlatGeobuf file.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct FgbPoints {
    /// Every vertex, in file order.
    pub points: Vec<Point>,
    /// The 0-based feature of each point.
    pub features: Vec<u32>,
    /// The header's columns, one row per feature (`record_of` is each point's feature).
    pub attributes: Attributes,
    /// The header's CRS: an EPSG code, else its WKT.
    pub crs: Option<Crs>,
}

/// Why a FlatGeobuf file could not be read.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{at}: {message}")]
pub struct FgbError {
    /// `header`, `index`, or the 0-based feature that failed (`feature 3`).
    pub at: String,
    /// What was wrong.
    pub message: String,
}

fn error(at: impl Into<String>, message: impl ToString) -> FgbError {
    FgbError {
        at: at.into(),
        message: message.to_string(),
    }
}

/// Reads the FlatGeobuf `bytes`.
///
/// # Errors
/// An [`FgbError`] naming the header, the index or the feature that failed.
pub fn read(bytes: &[u8]) -> Result<FgbPoints, FgbError> {
    let reader = FgbReader::open(Cursor::new(bytes)).map_err(|e| error("header", e))?;
    let header = reader.header();
    let features = usize::try_from(header.features_count()).unwrap_or(usize::MAX);
    let header_end = 12 + u32::from_le_bytes(bytes[8..12].try_into().unwrap_or_default()) as usize;
    let index = if header.index_node_size() > 0 && features > 0 {
        // Every feature takes at least its 4-byte size: more than that is a damaged count.
        if features > bytes.len() / 4 {
            return Err(error(
                "header",
                format!("{features} features cannot fit in {} bytes", bytes.len()),
            ));
        }
        PackedRTree::index_size(features, header.index_node_size())
    } else {
        0
    };
    check_sizes(bytes, header_end.saturating_add(index))?;
    let crs = header.crs().and_then(|crs| {
        let epsg = crs.org().is_none_or(|org| org.eq_ignore_ascii_case("epsg"));
        match (u32::try_from(crs.code()), crs.wkt()) {
            (Ok(code), _) if code > 0 && epsg => Some(Crs::Epsg(code)),
            (_, Some(wkt)) if !wkt.trim().is_empty() => Some(Crs::Wkt(wkt.to_owned())),
            _ => None,
        }
    });
    let names: Vec<String> = header
        .columns()
        .map(|columns| columns.iter().map(|c| c.name().to_owned()).collect())
        .unwrap_or_default();
    let mut vertices = Vertices::default();
    let mut table = Table {
        values: vec![Vec::new(); names.len()],
        row: 0,
    };
    let mut iter = reader.select_all_seq().map_err(|e| error("index", e))?;
    let mut k = 0u32;
    loop {
        let at = || format!("feature {k}");
        let Some(feature) = iter.next().map_err(|e| error(at(), e))? else {
            break;
        };
        for column in &mut table.values {
            column.push(Value::Null);
        }
        feature
            .process_properties(&mut table)
            .map_err(|e| error(at(), e))?;
        table.row += 1;
        let before = vertices.points.len();
        if feature.geometry().is_some() {
            feature
                .process_geom(&mut vertices)
                .map_err(|e| error(at(), e))?;
        }
        if let Some(p) = vertices.points[before..]
            .iter()
            .find(|p| !(p[0].is_finite() && p[1].is_finite()))
        {
            return Err(error(
                at(),
                format!("coordinate {p:?} is not a finite number"),
            ));
        }
        vertices.features.resize(vertices.points.len(), k);
        k = k.saturating_add(1);
    }
    let attributes = if names.is_empty() {
        Attributes::default()
    } else {
        Attributes {
            fields: names
                .into_iter()
                .zip(table.values)
                .map(|(name, values)| Field {
                    name,
                    values: Values::Json(values),
                })
                .collect(),
            record_of: Some(vertices.features.clone()),
        }
    };
    Ok(FgbPoints {
        points: vertices.points,
        features: vertices.features,
        attributes,
        crs,
    })
}

/// Walks the features' size prefixes from `start`: each must fit in what is left.
fn check_sizes(bytes: &[u8], start: usize) -> Result<(), FgbError> {
    if start > bytes.len() {
        return Err(error("index", "the file ends inside the spatial index"));
    }
    let mut at = start;
    let mut k = 0usize;
    while at < bytes.len() {
        let Some(prefix) = bytes.get(at..at + 4) else {
            return Err(error(format!("feature {k}"), "cut off in its size"));
        };
        let size = u32::from_le_bytes(prefix.try_into().unwrap_or_default()) as usize;
        let left = bytes.len() - at - 4;
        if size > left {
            return Err(error(
                format!("feature {k}"),
                format!("{size} bytes long, but only {left} are left in the file"),
            ));
        }
        at += 4 + size;
        k += 1;
    }
    Ok(())
}

/// Collects every vertex of the geometries it is shown.
#[derive(Default)]
struct Vertices {
    points: Vec<Point>,
    features: Vec<u32>,
}

impl GeomProcessor for Vertices {
    fn xy(&mut self, x: f64, y: f64, _idx: usize) -> Result<(), GeozeroError> {
        self.points.push([x, y]);
        Ok(())
    }
}

/// Collects the features' properties, one row per feature.
struct Table {
    /// Per column, one value per feature so far.
    values: Vec<Vec<Value>>,
    /// The current feature.
    row: usize,
}

impl PropertyProcessor for Table {
    fn property(
        &mut self,
        i: usize,
        _name: &str,
        value: &ColumnValue,
    ) -> Result<bool, GeozeroError> {
        if let Some(slot) = self.values.get_mut(i).and_then(|c| c.get_mut(self.row)) {
            *slot = json(value);
        }
        Ok(false)
    }
}

/// A property as JSON: numbers, booleans and strings as themselves, a JSON column parsed
/// (kept as a string if it does not parse), binary as lowercase hex.
fn json(value: &ColumnValue) -> Value {
    match *value {
        ColumnValue::Byte(v) => v.into(),
        ColumnValue::UByte(v) => v.into(),
        ColumnValue::Bool(v) => v.into(),
        ColumnValue::Short(v) => v.into(),
        ColumnValue::UShort(v) => v.into(),
        ColumnValue::Int(v) => v.into(),
        ColumnValue::UInt(v) => v.into(),
        ColumnValue::Long(v) => v.into(),
        ColumnValue::ULong(v) => v.into(),
        ColumnValue::Float(v) => {
            serde_json::Number::from_f64(f64::from(v)).map_or(Value::Null, Value::Number)
        }
        ColumnValue::Double(v) => {
            serde_json::Number::from_f64(v).map_or(Value::Null, Value::Number)
        }
        ColumnValue::String(s) | ColumnValue::DateTime(s) => s.into(),
        ColumnValue::Json(s) => serde_json::from_str(s).unwrap_or_else(|_| s.into()),
        ColumnValue::Binary(b) => b
            .iter()
            .map(|byte| format!("{byte:02x}"))
            .collect::<String>()
            .into(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_feature_size_past_the_end_is_refused_before_it_is_read() {
        let mut bytes = vec![0u8; 20];
        bytes[..4].copy_from_slice(&0xFFFF_FFF0u32.to_le_bytes());
        let err = check_sizes(&bytes, 0).unwrap_err();
        assert_eq!(err.at, "feature 0");
        assert!(err.message.contains("only 16 are left"), "{err}");
        let mut ok = 4u32.to_le_bytes().to_vec();
        ok.extend([1, 2, 3, 4]);
        assert!(check_sizes(&ok, 0).is_ok());
        ok.push(9);
        assert_eq!(
            check_sizes(&ok, 0).unwrap_err().message,
            "cut off in its size"
        );
    }

    #[test]
    fn properties_become_json() {
        assert_eq!(json(&ColumnValue::Int(-3)), serde_json::json!(-3));
        assert_eq!(
            json(&ColumnValue::Json("{\"a\": 1}")),
            serde_json::json!({"a": 1})
        );
        assert_eq!(json(&ColumnValue::Json("{")), serde_json::json!("{"));
        assert_eq!(
            json(&ColumnValue::Binary(&[0, 255])),
            serde_json::json!("00ff")
        );
        assert_eq!(json(&ColumnValue::Double(f64::NAN)), Value::Null);
    }
}
