//! GeoJSON input (RFC 7946): the positions of every geometry, as points.
//!
//! A `FeatureCollection`, a `Feature` or a bare geometry is read whole: `Point` and
//! `MultiPoint` give their positions, and every other geometry (`LineString`,
//! `MultiLineString`, `Polygon`, `MultiPolygon`, `GeometryCollection`, nested at any depth)
//! gives its vertices, in document order. A polygon ring's closing position (the repeat of
//! its first) is skipped, so the first vertex of a ring is not reported as a duplicate; an
//! unclosed ring is read as it is. A third coordinate (elevation) and any further ones are
//! ignored, as are `bbox` and foreign members; a feature whose geometry is `null` gives no
//! points. Each feature's `properties` become the attributes of its points
//! ([`GeoJsonPoints::attributes`]), and a top-level legacy `crs` member naming a CRS
//! (`{"type": "name", "properties": {"name": "EPSG:3067"}}`) is kept
//! ([`GeoJsonPoints::crs`]).
//!
//! Errors give the JSON location (`features[3].geometry.coordinates[2]`) and what was
//! wrong; every point's location is kept too ([`GeoJsonPoints::location_of`]), so a
//! coordinate that parses but is too large for the triangulation can be named where it is.
//!
//! ```
//! use outliner::io::geojson_read;
//! # fn main() -> Result<(), Box<dyn std::error::Error>> {
//! let text = r#"{"type": "FeatureCollection", "features": [
//!   {"type": "Feature", "properties": {}, "geometry": {"type": "Point", "coordinates": [5, 5]}},
//!   {"type": "Feature", "properties": {}, "geometry": {"type": "Polygon",
//!    "coordinates": [[[0, 0], [4, 0], [4, 3], [0, 0]]]}}
//! ]}"#;
//! let read = geojson_read::parse(text.as_bytes())?;
//! assert_eq!(read.points, [[5.0, 5.0], [0.0, 0.0], [4.0, 0.0], [4.0, 3.0]]); // ring closure skipped
//! assert_eq!(read.location_of(2).unwrap(), "features[1].geometry.coordinates[0][1]");
//!
//! let bad = r#"{"type": "MultiPoint", "coordinates": [[0, 0], [1, "a"]]}"#;
//! let err = geojson_read::parse(bad.as_bytes()).unwrap_err();
//! assert_eq!(err.to_string(), r#"coordinates[1][1]: expected a number, found the string "a""#);
//! # Ok(())
//! # }
//! ```

use super::attributes::{Attributes, Field, Values};
use super::crs::Crs;
use super::echo::echo;
use crate::geometry::Point;
use serde_json::{Map, Value};

/// Points read from GeoJSON, with the JSON location of each.
///
/// ```
/// let read = outliner::io::geojson_read::parse(br#"{"type": "Point", "coordinates": [1, 2]}"#).unwrap();
/// assert_eq!(read.points, [[1.0, 2.0]]);
/// assert_eq!(read.locations.len(), 1);
/// ```
#[derive(Debug, Clone, Default, PartialEq)]
pub struct GeoJsonPoints {
    /// The positions' first two coordinates, in document order.
    pub points: Vec<Point>,
    /// Where each point is in the document.
    pub locations: Locations,
    /// The features' properties, one record per feature, and each point's feature (empty
    /// when the document has no features).
    pub attributes: Attributes,
    /// The CRS a top-level legacy `crs` member names (none: RFC 7946's WGS 84).
    pub crs: Option<Crs>,
}

impl GeoJsonPoints {
    /// The JSON location of point `index`, such as `features[0].geometry.coordinates[2]`.
    ///
    /// ```
    /// let text = br#"{"type": "LineString", "coordinates": [[0, 0], [1, 1]]}"#;
    /// let read = outliner::io::geojson_read::parse(text).unwrap();
    /// assert_eq!(read.location_of(1).unwrap(), "coordinates[1]");
    /// assert_eq!(read.location_of(2), None);
    /// ```
    pub fn location_of(&self, index: usize) -> Option<String> {
        self.locations.get(index)
    }
}

/// The JSON locations of read points, kept compactly: one path per geometry and up to three
/// array indices per point.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Locations {
    /// The path of each geometry's `coordinates` member.
    geometries: Vec<String>,
    /// Per point: its geometry, how many indices follow the path, and the indices.
    places: Vec<(u32, u8, [u32; 3])>,
}

impl Locations {
    /// The location of point `index`, if there is such a point.
    ///
    /// ```
    /// let text = br#"{"type": "Point", "coordinates": [0, 0]}"#;
    /// let read = outliner::io::geojson_read::parse(text).unwrap();
    /// assert_eq!(read.locations.get(0).unwrap(), "coordinates");
    /// ```
    pub fn get(&self, index: usize) -> Option<String> {
        use std::fmt::Write;
        let &(geometry, depth, indices) = self.places.get(index)?;
        let mut out = self.geometries[geometry as usize].clone();
        for i in &indices[..depth as usize] {
            let _ = write!(out, "[{i}]");
        }
        Some(out)
    }

    /// How many points have a location.
    ///
    /// ```
    /// let read = outliner::io::geojson_read::parse(br#"{"type": "FeatureCollection", "features": []}"#).unwrap();
    /// assert_eq!(read.locations.len(), 0);
    /// assert!(read.locations.is_empty());
    /// ```
    pub fn len(&self) -> usize {
        self.places.len()
    }

    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.places.is_empty()
    }

    /// The locations of the points `kept` (indices into these, increasing), so that
    /// location `k` of the result is location `kept[k]` here; only the geometries they
    /// name are kept.
    ///
    /// ```
    /// let text = br#"{"type": "GeometryCollection", "geometries": [
    ///     {"type": "Point", "coordinates": [0, 0]},
    ///     {"type": "MultiPoint", "coordinates": [[1, 1], [2, 2]]}]}"#;
    /// let read = outliner::io::geojson_read::parse(text).unwrap();
    /// let picked = read.locations.pick(&[2]);
    /// assert_eq!(picked.len(), 1);
    /// assert_eq!(picked.get(0).unwrap(), "geometries[1].coordinates[1]");
    /// ```
    pub fn pick(&self, kept: &[usize]) -> Locations {
        let mut renumbered = std::collections::HashMap::new();
        let mut picked = Locations::default();
        for &i in kept {
            let Some(&(geometry, depth, indices)) = self.places.get(i) else {
                continue;
            };
            let new = *renumbered.entry(geometry).or_insert_with(|| {
                picked
                    .geometries
                    .push(self.geometries[geometry as usize].clone());
                u32::try_from(picked.geometries.len() - 1).unwrap_or(u32::MAX)
            });
            picked.places.push((new, depth, indices));
        }
        picked
    }
}

/// Why GeoJSON could not be read.
///
/// ```
/// use outliner::io::geojson_read::{parse, GeoJsonError};
/// let err = parse(br#"{"type": "Polygon"}"#).unwrap_err();
/// assert_eq!(err, GeoJsonError::Shape { at: "top level".into(), message: "missing \"coordinates\"".into() });
/// assert_eq!(parse(b"").unwrap_err(), GeoJsonError::Empty);
/// ```
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum GeoJsonError {
    /// The input is empty or only whitespace.
    #[error("empty input (expected a GeoJSON object)")]
    Empty,
    /// The input is not JSON.
    #[error("invalid JSON at line {line}, column {column}: {message}")]
    Json {
        /// The 1-based line.
        line: usize,
        /// The 1-based column.
        column: usize,
        /// What the JSON parser said.
        message: String,
    },
    /// The JSON is not the GeoJSON expected at some location.
    #[error("{at}: {message}")]
    Shape {
        /// The JSON location, such as `features[3].geometry.coordinates[2]` (`top level`
        /// for the document itself).
        at: String,
        /// What was wrong.
        message: String,
    },
}

/// Parses GeoJSON text (UTF-8 bytes).
///
/// # Errors
/// [`GeoJsonError::Empty`], [`GeoJsonError::Json`] for text that is not JSON (a number too
/// large for an `f64`, such as `1e400`, is one), and [`GeoJsonError::Shape`] naming the
/// location of the first member that is not as GeoJSON requires: a missing or unknown
/// `type`, missing `coordinates` or `features`, a position with fewer than two numbers, a
/// coordinate that is not a number.
///
/// # Example
/// ```
/// use outliner::io::geojson_read::{parse, GeoJsonError};
/// let err = parse(br#"{"type": "Feature", "geometry": {"type": "Point", "coordinates": [1]}}"#);
/// assert_eq!(
///     err.unwrap_err().to_string(),
///     "geometry.coordinates: a position needs at least two numbers, found 1"
/// );
/// assert!(matches!(parse(b"{\"type\": ").unwrap_err(), GeoJsonError::Json { line: 1, .. }));
/// ```
///
/// # Complexity
/// O(length of the input).
pub fn parse(bytes: &[u8]) -> Result<GeoJsonPoints, GeoJsonError> {
    let bytes = bytes.strip_prefix(b"\xef\xbb\xbf").unwrap_or(bytes);
    if bytes.iter().all(u8::is_ascii_whitespace) {
        return Err(GeoJsonError::Empty);
    }
    let value: Value = serde_json::from_slice(bytes).map_err(|e| {
        let full = e.to_string();
        let suffix = format!(" at line {} column {}", e.line(), e.column());
        GeoJsonError::Json {
            line: e.line(),
            column: e.column(),
            message: full.strip_suffix(&suffix).unwrap_or(&full).to_owned(),
        }
    })?;
    let mut reader = Reader::default();
    reader.object(&value, String::new(), Expect::Any)?;
    let mut read = reader.read;
    read.crs = value
        .pointer("/crs/properties/name")
        .and_then(Value::as_str)
        .and_then(Crs::from_name);
    if !reader.properties.is_empty() {
        read.attributes = attribute_table(&reader.properties, reader.feature_of);
    }
    Ok(read)
}

/// The table of the features' properties: the fields in order of first appearance, `null`
/// where a feature lacks one.
fn attribute_table(properties: &[Map<String, Value>], feature_of: Vec<u32>) -> Attributes {
    let mut names: Vec<&String> = Vec::new();
    for record in properties {
        for name in record.keys() {
            if !names.contains(&name) {
                names.push(name);
            }
        }
    }
    let fields = names
        .into_iter()
        .map(|name| Field {
            name: name.clone(),
            values: Values::Json(
                properties
                    .iter()
                    .map(|record| record.get(name).cloned().unwrap_or(Value::Null))
                    .collect(),
            ),
        })
        .collect();
    Attributes {
        fields,
        record_of: Some(feature_of),
    }
}

/// What an object at some place may be.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Expect {
    Any,
    Geometry,
}

#[derive(Default)]
struct Reader {
    read: GeoJsonPoints,
    /// Each feature's properties (an empty map for `null`).
    properties: Vec<Map<String, Value>>,
    /// Each point's feature; points outside any feature belong to none.
    feature_of: Vec<u32>,
    /// The feature being read.
    feature: Option<u32>,
}

fn shape(at: &str, message: String) -> GeoJsonError {
    GeoJsonError::Shape {
        at: if at.is_empty() {
            "top level".to_owned()
        } else {
            at.to_owned()
        },
        message,
    }
}

fn member(path: &str, key: &str) -> String {
    if path.is_empty() {
        key.to_owned()
    } else {
        format!("{path}.{key}")
    }
}

/// A JSON value, described for an error message.
fn describe(value: &Value) -> String {
    match value {
        Value::Null => "null".to_owned(),
        Value::Bool(b) => b.to_string(),
        Value::Number(n) => n.to_string(),
        Value::String(s) => format!("the string \"{}\"", echo(s)),
        Value::Array(a) => format!("an array of {}", a.len()),
        Value::Object(_) => "an object".to_owned(),
    }
}

impl Reader {
    fn object(&mut self, value: &Value, path: String, expect: Expect) -> Result<(), GeoJsonError> {
        let Some(object) = value.as_object() else {
            return Err(shape(
                &path,
                format!("expected a GeoJSON object, found {}", describe(value)),
            ));
        };
        let kind = match object.get("type") {
            Some(Value::String(kind)) => kind.as_str(),
            Some(other) => {
                return Err(shape(
                    &member(&path, "type"),
                    format!("expected a string, found {}", describe(other)),
                ));
            }
            None => return Err(shape(&path, "missing \"type\"".to_owned())),
        };
        let depth = match kind {
            "FeatureCollection" | "Feature" if expect == Expect::Geometry => {
                return Err(shape(
                    &member(&path, "type"),
                    format!("expected a geometry, found a {kind}"),
                ));
            }
            "FeatureCollection" => {
                let at = member(&path, "features");
                let features = array(object.get("features"), &at, "features")?;
                for (i, feature) in features.iter().enumerate() {
                    let feature_path = format!("{at}[{i}]");
                    match feature.get("type") {
                        Some(Value::String(t)) if t == "Feature" => {}
                        Some(Value::String(t)) => {
                            return Err(shape(
                                &member(&feature_path, "type"),
                                format!("expected a Feature, found a {}", echo(t)),
                            ));
                        }
                        _ => {}
                    }
                    self.object(feature, feature_path, Expect::Any)?;
                }
                return Ok(());
            }
            "Feature" => {
                let properties = match object.get("properties") {
                    Some(Value::Object(map)) => map.clone(),
                    _ => Map::new(),
                };
                self.feature = Some(u32::try_from(self.properties.len()).unwrap_or(u32::MAX));
                self.properties.push(properties);
                let read = match object.get("geometry") {
                    None | Some(Value::Null) => Ok(()),
                    Some(geometry) => {
                        self.object(geometry, member(&path, "geometry"), Expect::Geometry)
                    }
                };
                self.feature = None;
                return read;
            }
            "GeometryCollection" => {
                let at = member(&path, "geometries");
                let geometries = array(object.get("geometries"), &at, "geometries")?;
                for (i, geometry) in geometries.iter().enumerate() {
                    self.object(geometry, format!("{at}[{i}]"), Expect::Geometry)?;
                }
                return Ok(());
            }
            "Point" => 0,
            "MultiPoint" | "LineString" => 1,
            "MultiLineString" | "Polygon" => 2,
            "MultiPolygon" => 3,
            other => {
                return Err(shape(
                    &member(&path, "type"),
                    format!("unknown GeoJSON type \"{}\"", echo(other)),
                ));
            }
        };
        let at = member(&path, "coordinates");
        let Some(coordinates) = object.get("coordinates") else {
            return Err(shape(&path, "missing \"coordinates\"".to_owned()));
        };
        let rings = match kind {
            "Polygon" => Some(1),
            "MultiPolygon" => Some(2),
            _ => None,
        };
        let geometry = u32::try_from(self.read.locations.geometries.len()).unwrap_or(u32::MAX);
        self.read.locations.geometries.push(at.clone());
        self.positions(coordinates, &at, depth, rings, geometry, (0, [0; 3]))
    }

    /// Reads `value`, an array nested `depth` deep whose leaves are positions; `ring_level`
    /// is the depth of the arrays that are polygon rings.
    fn positions(
        &mut self,
        value: &Value,
        at: &str,
        depth: u8,
        ring_level: Option<u8>,
        geometry: u32,
        (level, indices): (u8, [u32; 3]),
    ) -> Result<(), GeoJsonError> {
        if depth == 0 {
            let p = position(value, at)?;
            self.read.points.push(p);
            self.feature_of.push(self.feature.unwrap_or(0));
            self.read.locations.places.push((geometry, level, indices));
            return Ok(());
        }
        let Some(items) = value.as_array() else {
            let what = if depth == 1 {
                "an array of positions"
            } else {
                "an array of arrays of positions"
            };
            return Err(shape(
                at,
                format!("expected {what}, found {}", describe(value)),
            ));
        };
        let mut items = &items[..];
        if ring_level == Some(level) && items.len() >= 2 {
            let first = position(&items[0], &format!("{at}[0]"))?;
            let last = position(
                &items[items.len() - 1],
                &format!("{at}[{}]", items.len() - 1),
            )?;
            if first == last {
                items = &items[..items.len() - 1];
            }
        }
        for (i, item) in items.iter().enumerate() {
            let mut next = indices;
            next[level as usize] = u32::try_from(i).unwrap_or(u32::MAX);
            self.positions(
                item,
                &format!("{at}[{i}]"),
                depth - 1,
                ring_level,
                geometry,
                (level + 1, next),
            )?;
        }
        Ok(())
    }
}

/// The array member `key` (at `at`), or an error.
fn array<'a>(value: Option<&'a Value>, at: &str, key: &str) -> Result<&'a [Value], GeoJsonError> {
    match value {
        Some(Value::Array(items)) => Ok(items),
        Some(other) => Err(shape(
            at,
            format!("expected an array, found {}", describe(other)),
        )),
        None => {
            let parent = at.strip_suffix(key).unwrap_or(at).trim_end_matches('.');
            Err(shape(parent, format!("missing \"{key}\"")))
        }
    }
}

/// A position: an array of at least two numbers; its first two.
fn position(value: &Value, at: &str) -> Result<Point, GeoJsonError> {
    let Some(numbers) = value.as_array() else {
        return Err(shape(
            at,
            format!(
                "expected a position (an array of numbers), found {}",
                describe(value)
            ),
        ));
    };
    if numbers.len() < 2 {
        return Err(shape(
            at,
            format!(
                "a position needs at least two numbers, found {}",
                numbers.len()
            ),
        ));
    }
    let mut p = [0.0; 2];
    for (k, coordinate) in numbers.iter().enumerate() {
        match coordinate.as_f64() {
            Some(v) if k < 2 => p[k] = v,
            Some(_) => {}
            None => {
                return Err(shape(
                    &format!("{at}[{k}]"),
                    format!("expected a number, found {}", describe(coordinate)),
                ));
            }
        }
    }
    Ok(p)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn points(text: &str) -> Vec<Point> {
        parse(text.as_bytes()).unwrap().points
    }

    fn error(text: &str) -> String {
        parse(text.as_bytes()).unwrap_err().to_string()
    }

    #[test]
    fn every_geometry_type() {
        assert_eq!(
            points(r#"{"type": "Point", "coordinates": [1, 2, 30]}"#),
            [[1.0, 2.0]]
        );
        assert_eq!(
            points(r#"{"type": "MultiPoint", "coordinates": [[1, 2], [3.5, -4e2]]}"#),
            [[1.0, 2.0], [3.5, -400.0]]
        );
        // A closed LineString keeps its repeat (only polygon rings drop it).
        assert_eq!(
            points(r#"{"type": "LineString", "coordinates": [[0, 0], [1, 0], [0, 0]]}"#).len(),
            3
        );
        assert_eq!(
            points(r#"{"type": "MultiLineString", "coordinates": [[[0, 0], [1, 0]], [[2, 2]]]}"#)
                .len(),
            3
        );
        let polygon = r#"{"type": "Polygon", "coordinates": [
            [[0, 0], [10, 0], [10, 10], [0, 10], [0, 0]],
            [[2, 2], [2, 4], [4, 4], [2, 2]]]}"#;
        assert_eq!(points(polygon).len(), 7);
        let multi = r#"{"type": "MultiPolygon", "coordinates": [
            [[[0, 0], [1, 0], [1, 1], [0, 0]]],
            [[[5, 5], [6, 5], [6, 6]]]]}"#; // the second ring is not closed: read as it is
        assert_eq!(points(multi).len(), 6);
        let collection = r#"{"type": "GeometryCollection", "geometries": [
            {"type": "Point", "coordinates": [9, 9]},
            {"type": "GeometryCollection", "geometries": [
                {"type": "LineString", "coordinates": [[1, 1], [2, 2]]}]}]}"#;
        let read = parse(collection.as_bytes()).unwrap();
        assert_eq!(read.points, [[9.0, 9.0], [1.0, 1.0], [2.0, 2.0]]);
        assert_eq!(
            read.location_of(2).unwrap(),
            "geometries[1].geometries[0].coordinates[1]"
        );
    }

    #[test]
    fn properties_become_attributes_and_a_legacy_crs_is_kept() {
        let text = r#"{"type": "FeatureCollection",
          "crs": {"type": "name", "properties": {"name": "urn:ogc:def:crs:EPSG::3067"}},
          "features": [
            {"type": "Feature", "properties": {"district": "north", "id": 7},
             "geometry": {"type": "MultiPoint", "coordinates": [[0, 0], [1, 0]]}},
            {"type": "Feature", "properties": null,
             "geometry": {"type": "Point", "coordinates": [2, 2]}},
            {"type": "Feature", "properties": {"district": "south"},
             "geometry": {"type": "Point", "coordinates": [3, 3]}}]}"#;
        let read = parse(text.as_bytes()).unwrap();
        assert_eq!(read.crs, Some(Crs::Epsg(3067)));
        let table = &read.attributes;
        assert_eq!(table.len_records(), 3);
        assert_eq!(table.value("district", 1), Some(Value::from("north")));
        assert_eq!(table.value("district", 2), Some(Value::Null));
        assert_eq!(table.value("district", 3), Some(Value::from("south")));
        assert_eq!(table.value("id", 0), Some(Value::from(7)));
        // A bare geometry has no records and RFC 7946's CRS.
        let bare = parse(br#"{"type": "Point", "coordinates": [1, 2]}"#).unwrap();
        assert!(bare.attributes.is_empty() && bare.crs.is_none());
    }

    #[test]
    fn features_and_null_geometries() {
        let text = r#"{"type": "FeatureCollection", "bbox": [0, 0, 1, 1], "features": [
            {"type": "Feature", "geometry": null, "properties": {"name": "nowhere"}},
            {"type": "Feature", "geometry": {"type": "MultiPolygon", "coordinates":
                [[[[0, 0], [1, 0], [1, 1], [0, 0]]], [[[3, 3], [4, 3], [4, 4], [3, 3]]]]},
             "properties": null}]}"#;
        let read = parse(text.as_bytes()).unwrap();
        assert_eq!(read.points.len(), 6);
        assert_eq!(
            read.location_of(4).unwrap(),
            "features[1].geometry.coordinates[1][0][1]"
        );
        assert_eq!(
            points(r#"{"type": "FeatureCollection", "features": []}"#),
            Vec::<Point>::new()
        );
    }

    #[test]
    fn errors_name_the_location() {
        assert_eq!(error(""), "empty input (expected a GeoJSON object)");
        assert_eq!(error(" \n "), "empty input (expected a GeoJSON object)");
        assert!(
            error(r#"{"type": "Point", "coordinates": [1e400, 0]}"#)
                .starts_with("invalid JSON at line 1, column "),
        );
        assert_eq!(
            error("[1, 2]"),
            "top level: expected a GeoJSON object, found an array of 2"
        );
        assert_eq!(
            error(r#"{"coordinates": [1, 2]}"#),
            "top level: missing \"type\""
        );
        assert_eq!(
            error(r#"{"type": "Circle", "coordinates": [1, 2]}"#),
            "type: unknown GeoJSON type \"Circle\""
        );
        assert_eq!(
            error(r#"{"type": "FeatureCollection"}"#),
            "top level: missing \"features\""
        );
        assert_eq!(
            error(r#"{"type": "FeatureCollection", "features": {}}"#),
            "features: expected an array, found an object"
        );
        assert_eq!(
            error(
                r#"{"type": "FeatureCollection", "features": [{"type": "Feature", "geometry": {"type": "Point"}}]}"#
            ),
            "features[0].geometry: missing \"coordinates\""
        );
        assert_eq!(
            error(
                r#"{"type": "FeatureCollection", "features": [{"type": "Point", "coordinates": [0, 0]}]}"#
            ),
            "features[0].type: expected a Feature, found a Point"
        );
        assert_eq!(
            error(r#"{"type": "Feature", "geometry": {"type": "Feature", "geometry": null}}"#),
            "geometry.type: expected a geometry, found a Feature"
        );
        assert_eq!(
            error(r#"{"type": "LineString", "coordinates": [[0, 0], [1, null]]}"#),
            "coordinates[1][1]: expected a number, found null"
        );
        assert_eq!(
            error(r#"{"type": "LineString", "coordinates": [[0, 0], 7]}"#),
            "coordinates[1]: expected a position (an array of numbers), found 7"
        );
        assert_eq!(
            error(r#"{"type": "Polygon", "coordinates": [[0, 0], [1, 1]]}"#),
            "coordinates[0][0]: expected a position (an array of numbers), found 0"
        );
        assert_eq!(
            error(r#"{"type": "MultiPoint", "coordinates": "none"}"#),
            "coordinates: expected an array of positions, found the string \"none\""
        );
        assert_eq!(
            error(r#"{"type": 3, "coordinates": [0, 0]}"#),
            "type: expected a string, found 3"
        );
    }

    #[test]
    fn huge_numbers_parse_and_keep_their_location() {
        let read =
            parse(br#"{"type": "MultiPoint", "coordinates": [[0, 0], [1e300, 1]]}"#).unwrap();
        assert_eq!(read.points[1], [1e300, 1.0]);
        assert_eq!(read.location_of(1).unwrap(), "coordinates[1]");
    }
}
