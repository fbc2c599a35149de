//! ESRI shapefile input (through the `shapefile` crate; feature `gis`): the vertices of
//! every shape as points, the `.dbf` fields of each shape as attributes, the `.prj` as the
//! CRS.
//!
//! Every shape type gives its vertices (points, multipoints, polyline parts, polygon
//! rings without their closing repeat, multipatches), in file order; null shapes give
//! none. The `.dbf` and `.prj` are read from beside the `.shp` when there is a path; the
//! `.dbf` must then have one record per shape. Both must be regular files; the `.dbf`'s
//! header is checked against the shapes and against its own length before anything is
//! allocated for it, and the `.prj` is at most [`MAX_PRJ_BYTES`].
//!
//! ```
//! use outliner::io::budget::PointBudget;
//! use outliner::io::shapefile_read;
//! use outliner::io::shapefile_write::{self, Shapes};
//! # fn main() -> Result<(), Box<dyn std::error::Error>> {
//! let dir = std::env::temp_dir().join(format!("outliner-doc-shp-{}", std::process::id()));
//! std::fs::create_dir_all(&dir)?;
//! let path = dir.join("dots.shp");
//! let shapes = Shapes::Points(vec![[0.0, 0.0], [2.0, 1.0]]);
//! shapefile_write::write(&path, &shapes, Some("PROJCS[\"x\"]"))?;
//! let bytes = std::fs::read(&path)?;
//! let read = shapefile_read::read(&bytes, Some(&path), PointBudget::default())?;
//! assert_eq!(read.points, [[0.0, 0.0], [2.0, 1.0]]);
//! assert_eq!(read.attributes.value("id", 1), Some(serde_json::json!(1.0)));
//! assert_eq!(read.crs.unwrap().to_string(), "PROJCS[\"x\"]");
//! # std::fs::remove_dir_all(&dir)?;
//! # Ok(())
//! # }
//! ```

use super::attributes::{Attributes, Field, Values};
use super::budget::PointBudget;
use super::crs::Crs;
use crate::geometry::Point;
use serde_json::Value;
use shapefile::Shape;
use shapefile::dbase;
use shapefile::record::traits::HasXY;
use std::io::{Cursor, Read, Seek};
use std::path::Path;

/// The longest `.prj` read: a WKT definition is a few kilobytes.
pub const MAX_PRJ_BYTES: u64 = 1 << 20;

/// Points read from a shapefile.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ShapefilePoints {
    /// Every vertex, in file order.
    pub points: Vec<Point>,
    /// The `.dbf` fields, one row per shape; `record_of` gives each point's shape.
    pub attributes: Attributes,
    /// The `.prj`'s WKT.
    pub crs: Option<Crs>,
}

/// Why a shapefile could not be read.
#[derive(Debug, thiserror::Error)]
pub enum ShapefileError {
    /// The `.shp` (or a shape in it) could not be decoded.
    #[error("{at}: {error}")]
    Shape {
        /// `header`, or the 0-based shape that failed.
        at: String,
        /// What the `shapefile` crate said.
        #[source]
        error: Box<shapefile::Error>,
    },
    /// The `.dbf` beside it could not be read.
    #[error("{path}: {message}")]
    Table {
        /// The `.dbf`'s path.
        path: String,
        /// What was wrong (and at which record).
        message: String,
    },
    /// The `.prj` beside it could not be read.
    #[error("{path}: {message}")]
    Projection {
        /// The `.prj`'s path.
        path: String,
        /// What was wrong (what the operating system said, or that it is no regular file
        /// or too long).
        message: String,
    },
    /// A coordinate is not finite.
    #[error("shape {shape}: coordinate is not a finite number")]
    NotFinite {
        /// The 0-based shape.
        shape: usize,
    },
}

/// Reads the `.shp` `bytes`; with `path` (the `.shp`'s), its `.dbf` and `.prj` too, the
/// `.dbf` at most `budget`'s [`max_bytes`](PointBudget::max_bytes) long.
///
/// # Errors
/// A [`ShapefileError`] naming the shape, the `.dbf` record or the file that failed.
pub fn read(
    bytes: &[u8],
    path: Option<&Path>,
    budget: PointBudget,
) -> Result<ShapefilePoints, ShapefileError> {
    let mut reader =
        shapefile::ShapeReader::new(Cursor::new(bytes)).map_err(|error| ShapefileError::Shape {
            at: "header".into(),
            error: Box::new(error),
        })?;
    let mut points = Vec::new();
    let mut record_of = Vec::new();
    let mut shapes = 0usize;
    for (k, shape) in reader.iter_shapes().enumerate() {
        let shape = shape.map_err(|error| ShapefileError::Shape {
            at: format!("shape {k}"),
            error: Box::new(error),
        })?;
        let before = points.len();
        vertices(&shape, &mut points);
        if points[before..]
            .iter()
            .any(|p| !(p[0].is_finite() && p[1].is_finite()))
        {
            return Err(ShapefileError::NotFinite { shape: k });
        }
        let shape_index = u32::try_from(k).unwrap_or(u32::MAX);
        record_of.resize(points.len(), shape_index);
        shapes = k + 1;
    }
    let (fields, crs) = match path {
        Some(path) => (table(path, shapes, budget)?, projection(path)?),
        None => (Vec::new(), None),
    };
    Ok(ShapefilePoints {
        points,
        attributes: Attributes {
            fields,
            record_of: Some(record_of),
        },
        crs,
    })
}

/// Appends the vertices of `shape`.
fn vertices(shape: &Shape, out: &mut Vec<Point>) {
    fn xy<P: HasXY>(points: &[P], out: &mut Vec<Point>) {
        out.extend(points.iter().map(|p| [p.x(), p.y()]));
    }
    fn ring<P: HasXY>(points: &[P], out: &mut Vec<Point>) {
        let closed = points.len() > 1
            && points.first().map(|p| [p.x(), p.y()]) == points.last().map(|p| [p.x(), p.y()]);
        xy(&points[..points.len() - usize::from(closed)], out);
    }
    match shape {
        Shape::NullShape => {}
        Shape::Point(p) => xy(std::slice::from_ref(p), out),
        Shape::PointM(p) => xy(std::slice::from_ref(p), out),
        Shape::PointZ(p) => xy(std::slice::from_ref(p), out),
        Shape::Polyline(l) => l.parts().iter().for_each(|part| xy(part, out)),
        Shape::PolylineM(l) => l.parts().iter().for_each(|part| xy(part, out)),
        Shape::PolylineZ(l) => l.parts().iter().for_each(|part| xy(part, out)),
        Shape::Polygon(p) => p.rings().iter().for_each(|r| ring(r.points(), out)),
        Shape::PolygonM(p) => p.rings().iter().for_each(|r| ring(r.points(), out)),
        Shape::PolygonZ(p) => p.rings().iter().for_each(|r| ring(r.points(), out)),
        Shape::Multipoint(m) => xy(m.points(), out),
        Shape::MultipointM(m) => xy(m.points(), out),
        Shape::MultipointZ(m) => xy(m.points(), out),
        Shape::Multipatch(m) => m.patches().iter().for_each(|p| xy(p.points(), out)),
    }
}

/// The file beside a shapefile at `path`, when it is there: a regular file (not a device
/// or a pipe, which could be endless or block) of at most `max_bytes`.
fn beside(path: &Path, max_bytes: u64) -> Result<Option<std::fs::File>, String> {
    let metadata = match std::fs::metadata(path) {
        Ok(metadata) => metadata,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
        Err(e) => return Err(e.to_string()),
    };
    if !metadata.is_file() {
        return Err("not a regular file".into());
    }
    if metadata.len() > max_bytes {
        return Err(format!(
            "{} bytes is longer than the {max_bytes} bytes allowed",
            metadata.len()
        ));
    }
    std::fs::File::open(path)
        .map(Some)
        .map_err(|e| e.to_string())
}

/// The `.dbf`'s record count, header length and record length (bytes 4–11 of its header).
fn dbf_header(file: &mut std::fs::File) -> std::io::Result<(u64, u64, u64)> {
    let mut header = [0u8; 12];
    file.read_exact(&mut header)?;
    let records = u32::from_le_bytes([header[4], header[5], header[6], header[7]]);
    let header_len = u16::from_le_bytes([header[8], header[9]]);
    let record_len = u16::from_le_bytes([header[10], header[11]]);
    file.rewind()?;
    Ok((records.into(), header_len.into(), record_len.into()))
}

/// The `.dbf` fields beside `path`, one value per shape; none when there is no `.dbf`.
/// Its header must declare one record per shape, records its length holds, and fields of
/// at least one byte, so what is allocated for it is bounded by its bytes.
fn table(path: &Path, shapes: usize, budget: PointBudget) -> Result<Vec<Field>, ShapefileError> {
    let dbf = path.with_extension("dbf");
    let shown = dbf.display().to_string();
    let table_error = |message: String| ShapefileError::Table {
        path: shown.clone(),
        message,
    };
    let Some(mut file) = beside(&dbf, budget.max_bytes()).map_err(table_error)? else {
        return Ok(Vec::new());
    };
    let length = file
        .metadata()
        .map_err(|e| table_error(e.to_string()))?
        .len();
    let (records, header_len, record_len) =
        dbf_header(&mut file).map_err(|e| table_error(format!("header: {e}")))?;
    if records != shapes as u64 {
        return Err(table_error(format!(
            "{records} records for {shapes} shapes (one record per shape expected)"
        )));
    }
    if header_len.saturating_add(records.saturating_mul(record_len)) > length {
        return Err(table_error(format!(
            "header: {records} records of {record_len} bytes after a {header_len}-byte header, but the file has only {length} bytes"
        )));
    }
    let file = std::io::BufReader::new(file);
    let mut reader = dbase::Reader::new(file).map_err(|e| table_error(e.to_string()))?;
    if let Some(empty) = reader.fields().iter().find(|f| f.length() == 0) {
        return Err(table_error(format!(
            "header: field \"{}\" has a length of 0 bytes",
            super::echo::echo(empty.name())
        )));
    }
    let record_bytes: u64 = 1 + reader
        .fields()
        .iter()
        .map(|f| u64::from(f.length()))
        .sum::<u64>();
    if header_len.saturating_add(records.saturating_mul(record_bytes)) > length {
        return Err(table_error(format!(
            "header: {records} records of {record_bytes} bytes (its fields) after a {header_len}-byte header, but the file has only {length} bytes"
        )));
    }
    let names: Vec<String> = reader
        .fields()
        .iter()
        .map(|f| f.name().to_owned())
        .collect();
    let mut columns: Vec<Vec<Value>> = vec![Vec::with_capacity(shapes); names.len()];
    let mut count = 0usize;
    for (k, record) in reader.iter_records().enumerate() {
        let record = record.map_err(|e| table_error(format!("record {k}: {e}")))?;
        for (name, column) in names.iter().zip(&mut columns) {
            column.push(record.get(name).map_or(Value::Null, json_of));
        }
        count = k + 1;
    }
    if count != shapes {
        return Err(table_error(format!(
            "{count} records for {shapes} shapes (one record per shape expected)"
        )));
    }
    Ok(names
        .into_iter()
        .zip(columns)
        .map(|(name, values)| Field {
            name,
            values: Values::Json(values),
        })
        .collect())
}

/// A dBase value as JSON (dates as `YYYY-MM-DD` text).
fn json_of(value: &dbase::FieldValue) -> Value {
    use dbase::FieldValue as F;
    match value {
        F::Character(s) => s
            .as_deref()
            .map_or(Value::Null, |s| Value::from(s.trim_end())),
        F::Memo(s) => Value::from(s.as_str()),
        F::Numeric(n) => n.map_or(Value::Null, Value::from),
        F::Float(n) => n.map_or(Value::Null, |n| Value::from(f64::from(n))),
        F::Double(n) | F::Currency(n) => Value::from(*n),
        F::Integer(n) => Value::from(*n),
        F::Logical(b) => b.map_or(Value::Null, Value::from),
        F::Date(d) => d.map_or(Value::Null, |d| {
            Value::from(format!("{:04}-{:02}-{:02}", d.year(), d.month(), d.day()))
        }),
        F::DateTime(t) => {
            let d = t.date();
            Value::from(format!("{:04}-{:02}-{:02}", d.year(), d.month(), d.day()))
        }
    }
}

/// The `.prj` beside `path` (its WKT), when there is one.
fn projection(path: &Path) -> Result<Option<Crs>, ShapefileError> {
    let prj = path.with_extension("prj");
    let projection_error = |message: String| ShapefileError::Projection {
        path: prj.display().to_string(),
        message,
    };
    let Some(file) = beside(&prj, MAX_PRJ_BYTES).map_err(projection_error)? else {
        return Ok(None);
    };
    let mut bytes = Vec::new();
    file.take(MAX_PRJ_BYTES)
        .read_to_end(&mut bytes)
        .map_err(|e| projection_error(e.to_string()))?;
    let text = String::from_utf8_lossy(&bytes).trim().to_owned();
    Ok((!text.is_empty()).then_some(Crs::Wkt(text)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::io::shapefile_write::{self, Shapes};

    /// A two-point shapefile in a fresh folder; the `.shp`'s path and bytes.
    fn two_points(name: &str) -> (std::path::PathBuf, Vec<u8>) {
        let dir = std::env::temp_dir().join(format!("outliner-shp-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("p.shp");
        let shapes = Shapes::Points(vec![[0.0, 0.0], [2.0, 1.0]]);
        shapefile_write::write(&path, &shapes, Some("GEOGCS[\"x\"]")).unwrap();
        let bytes = std::fs::read(&path).unwrap();
        (path, bytes)
    }

    fn patched_dbf(path: &Path, at: usize, patch: &[u8]) {
        let dbf = path.with_extension("dbf");
        let mut bytes = std::fs::read(&dbf).unwrap();
        bytes[at..at + patch.len()].copy_from_slice(patch);
        std::fs::write(&dbf, bytes).unwrap();
    }

    fn error_of(path: &Path, bytes: &[u8]) -> String {
        read(bytes, Some(path), PointBudget::default())
            .unwrap_err()
            .to_string()
    }

    #[test]
    fn a_dbf_claiming_a_billion_records_is_refused_from_its_header() {
        let (path, bytes) = two_points("billion");
        patched_dbf(&path, 4, &1_000_000_000u32.to_le_bytes());
        let err = error_of(&path, &bytes);
        assert!(
            err.ends_with("p.dbf: 1000000000 records for 2 shapes (one record per shape expected)"),
            "{err}"
        );
    }

    #[test]
    fn a_dbf_shorter_than_its_records_is_refused() {
        let (path, bytes) = two_points("records");
        patched_dbf(&path, 10, &u16::MAX.to_le_bytes());
        let err = error_of(&path, &bytes);
        assert!(
            err.contains("p.dbf: header: 2 records of 65535 bytes"),
            "{err}"
        );
        // The first field's length (byte 16 of its descriptor) beyond what the records hold.
        let (path, bytes) = two_points("fields");
        patched_dbf(&path, 32 + 16, &[255]);
        let err = error_of(&path, &bytes);
        assert!(err.contains("(its fields)"), "{err}");
        let (path, bytes) = two_points("empty-field");
        patched_dbf(&path, 32 + 16, &[0]);
        let err = error_of(&path, &bytes);
        assert!(err.contains("has a length of 0 bytes"), "{err}");
    }

    #[cfg(unix)]
    #[test]
    fn a_dbf_or_prj_that_is_no_regular_file_is_refused() {
        let (path, bytes) = two_points("device");
        std::fs::remove_file(path.with_extension("dbf")).unwrap();
        std::os::unix::fs::symlink("/dev/zero", path.with_extension("dbf")).unwrap();
        let err = error_of(&path, &bytes);
        assert!(err.ends_with("p.dbf: not a regular file"), "{err}");
        std::fs::remove_file(path.with_extension("dbf")).unwrap();
        std::fs::remove_file(path.with_extension("prj")).unwrap();
        std::fs::create_dir(path.with_extension("prj")).unwrap();
        let err = error_of(&path, &bytes);
        assert!(err.ends_with("p.prj: not a regular file"), "{err}");
    }

    #[test]
    fn a_prj_longer_than_any_definition_is_refused() {
        let (path, bytes) = two_points("long-prj");
        std::fs::write(path.with_extension("prj"), vec![b'x'; 2 << 20]).unwrap();
        let err = error_of(&path, &bytes);
        assert!(
            err.ends_with("p.prj: 2097152 bytes is longer than the 1048576 bytes allowed"),
            "{err}"
        );
        std::fs::write(path.with_extension("prj"), "PROJCS[\"y\"]").unwrap();
        let read = read(&bytes, Some(&path), PointBudget::default()).unwrap();
        assert_eq!(read.crs, Some(Crs::Wkt("PROJCS[\"y\"]".into())));
        assert_eq!(read.points.len(), 2);
    }
}
