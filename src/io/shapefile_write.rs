//! ESRI shapefile output (through the `shapefile` crate; feature `gis`): polygons with
//! holes, curves as polylines, or points, in `.shp`, `.shx` and `.dbf` (an `id` per
//! shape and the shape's attributes), and the CRS's WKT in a `.prj`.
//!
//! Rings are written as the shapefile format wants them: closed, the exterior clockwise
//! and holes counter-clockwise (the reverse of OGC's order, which readers turn back). The
//! four files are written under temporary names beside the target and renamed into place
//! only when all are complete, so a failed write leaves no partial shapefile.
//!
//! ```
//! use outliner::geometry::Polygon;
//! use outliner::io::shapefile_write::{self, Shapes};
//! # fn main() -> Result<(), Box<dyn std::error::Error>> {
//! let dir = std::env::temp_dir().join(format!("outliner-doc-shpw-{}", std::process::id()));
//! std::fs::create_dir_all(&dir)?;
//! let square = Polygon { exterior: vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], holes: vec![] };
//! shapefile_write::write(&dir.join("square.shp"), &Shapes::Polygons(vec![square]), None)?;
//! assert!(dir.join("square.dbf").exists() && !dir.join("square.prj").exists());
//! # std::fs::remove_dir_all(&dir)?;
//! # Ok(())
//! # }
//! ```

use crate::geometry::{Point, Polygon};
use serde_json::{Map, Value};
use shapefile::dbase::{self, FieldValue, TableWriterBuilder};
use shapefile::{PolygonRing, Polyline};
use std::path::{Path, PathBuf};

/// What to write: one shapefile holds one kind of shape.
#[derive(Debug, Clone, PartialEq)]
pub enum Shapes {
    /// Polygons with holes (OGC orientation or any: rings are re-oriented).
    Polygons(Vec<Polygon>),
    /// Open or closed curves (a closed curve repeats its first vertex at the end).
    Lines(Vec<Vec<Point>>),
    /// Points.
    Points(Vec<Point>),
}

/// Why a shapefile could not be written.
#[derive(Debug, thiserror::Error)]
pub enum ShapefileWriteError {
    /// The `shapefile` crate refused (I/O, or an empty shape).
    #[error("{path}: {error}")]
    Shape {
        /// The target.
        path: String,
        /// What went wrong.
        #[source]
        error: Box<shapefile::Error>,
    },
    /// A file could not be written or moved into place.
    #[error("{path}: {error}")]
    Io {
        /// The file.
        path: String,
        /// What the operating system said.
        #[source]
        error: std::io::Error,
    },
    /// The path does not end in `.shp`.
    #[error("{0}: a shapefile's path must end in .shp")]
    Extension(String),
}

/// The extensions of the files written.
const PARTS: [&str; 4] = ["shp", "shx", "dbf", "prj"];

/// Writes `shapes` to `path` (`….shp`) and its `.shx`, `.dbf` and, with `prj`, `.prj`.
///
/// # Errors
/// A [`ShapefileWriteError`]; nothing is left at `path` then.
pub fn write(path: &Path, shapes: &Shapes, prj: Option<&str>) -> Result<(), ShapefileWriteError> {
    let parts = write_temporary(path, shapes, &[], prj)?;
    let mut result = Ok(());
    for (from, to) in &parts {
        if result.is_ok() {
            result = std::fs::rename(from, to).map_err(|error| ShapefileWriteError::Io {
                path: to.display().to_string(),
                error,
            });
        } else {
            let _ = std::fs::remove_file(from);
        }
    }
    if result.is_ok() && prj.is_none() {
        // A .prj of an earlier shapefile at this path would describe the wrong data.
        let _ = std::fs::remove_file(path.with_extension("prj"));
    }
    result
}

/// Writes the shapefile's parts under temporary names beside `path` and returns each
/// `(temporary, final path)`, for a caller that renames them together with other outputs.
/// `attributes` holds each shape's attributes (or is empty): each key becomes a `.dbf`
/// field ([`fields`]), a shape without it gets a null.
///
/// # Errors
/// A [`ShapefileWriteError`]; no temporary file is left then.
pub fn write_temporary(
    path: &Path,
    shapes: &Shapes,
    attributes: &[Map<String, Value>],
    prj: Option<&str>,
) -> Result<Vec<(PathBuf, PathBuf)>, ShapefileWriteError> {
    let shown = path.display().to_string();
    let is_shp = path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("shp"));
    if !is_shp {
        return Err(ShapefileWriteError::Extension(shown));
    }
    let temporary = temporary_path(path);
    if let Err(error) = write_parts(&temporary, shapes, attributes, prj) {
        for ext in PARTS {
            let _ = std::fs::remove_file(temporary.with_extension(ext));
        }
        return Err(error);
    }
    Ok(PARTS
        .iter()
        .filter(|ext| **ext != "prj" || prj.is_some())
        .map(|ext| (temporary.with_extension(ext), path.with_extension(ext)))
        .collect())
}

/// `dir/.name.tmp-PID.shp` beside `path`.
fn temporary_path(path: &Path) -> PathBuf {
    let stem = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    path.with_file_name(format!(".{stem}.tmp-{}.shp", std::process::id()))
}

/// The type of a `.dbf` field.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FieldKind {
    /// Numbers, with this many decimals (0 for integers).
    Numeric {
        /// Decimals written.
        decimals: u8,
    },
    /// True or false.
    Logical,
    /// Text of at most this many bytes (other JSON values as their JSON text).
    Character {
        /// The field's width in bytes (1 to 254).
        width: u8,
    },
}

/// A `.dbf` field: its name (at most 10 bytes, unique), the attribute key it holds, its type.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Field {
    /// The name in the `.dbf`.
    pub name: String,
    /// The attribute key.
    pub key: String,
    /// The type.
    pub kind: FieldKind,
}

/// The width of a numeric field (GDAL's for reals).
const NUMERIC_WIDTH: u8 = 24;

/// The name of the record-number field every shapefile we write has: `id`, or `fid` when a
/// property is itself named `id` (as when grouping by an `id` field), so that the property
/// keeps its name.
///
/// ```
/// use outliner::io::shapefile_write::record_field;
/// let grouped = serde_json::json!({"ID": "a", "points": 4});
/// assert_eq!(record_field(&[grouped.as_object().unwrap().clone()]), "fid");
/// assert_eq!(record_field(&[]), "id");
/// ```
pub fn record_field(attributes: &[Map<String, Value>]) -> &'static str {
    let named_id = attributes
        .iter()
        .any(|map| map.keys().any(|key| key.eq_ignore_ascii_case("id")));
    if named_id { "fid" } else { "id" }
}

/// The `.dbf` fields of `attributes`, after the [`record_field`] every shapefile we write has:
/// one per key, in the order first seen; named by the key cut to 10 bytes (made unique
/// by a number at the end); numeric when every value is a number (with as many decimals,
/// up to 15, as the largest value leaves room for in 24 characters; none when all are
/// integers), logical when every value is a boolean, else text (nulls are left empty).
///
/// ```
/// use outliner::io::shapefile_write::{FieldKind, fields};
/// let a = serde_json::json!({"point": 3, "method": "voronoi", "area": 2.5});
/// let f = fields(&[a.as_object().unwrap().clone()]);
/// let kind = |key: &str| f.iter().find(|f| f.key == key).unwrap().kind;
/// assert_eq!(kind("point"), FieldKind::Numeric { decimals: 0 });
/// assert_eq!(kind("method"), FieldKind::Character { width: 7 });
/// assert_eq!(kind("area"), FieldKind::Numeric { decimals: 15 });
/// ```
pub fn fields(attributes: &[Map<String, Value>]) -> Vec<Field> {
    let mut keys: Vec<&String> = Vec::new();
    for map in attributes {
        for key in map.keys() {
            if !keys.contains(&key) {
                keys.push(key);
            }
        }
    }
    let mut names = vec![record_field(attributes).to_owned()];
    keys.into_iter()
        .map(|key| {
            let values: Vec<&Value> = attributes
                .iter()
                .filter_map(|m| m.get(key))
                .filter(|v| !v.is_null())
                .collect();
            let kind = if values.iter().all(|v| v.is_number()) {
                let integers = values.iter().all(|v| v.is_i64() || v.is_u64());
                let largest = values
                    .iter()
                    .filter_map(|v| v.as_f64())
                    .fold(0.0f64, |m, v| m.max(v.abs()));
                let digits = if largest >= 1.0 {
                    largest.log10().floor() as u8 + 1
                } else {
                    1
                };
                let room = NUMERIC_WIDTH.saturating_sub(digits.min(NUMERIC_WIDTH) + 2);
                FieldKind::Numeric {
                    decimals: if integers { 0 } else { room.min(15) },
                }
            } else if values.iter().all(|v| v.is_boolean()) {
                FieldKind::Logical
            } else {
                let longest = values.iter().map(|v| text(v).len()).max().unwrap_or(1);
                FieldKind::Character {
                    width: longest.clamp(1, 254) as u8,
                }
            };
            let name = unique_name(key, &names);
            names.push(name.clone());
            Field {
                name,
                key: key.clone(),
                kind,
            }
        })
        .collect()
}

/// `key` cut to 10 bytes at a character boundary, with a number at its end if `taken`
/// has it.
fn unique_name(key: &str, taken: &[String]) -> String {
    let cut = |s: &str, max: usize| {
        let mut end = s.len().min(max);
        while !s.is_char_boundary(end) {
            end -= 1;
        }
        s[..end].to_owned()
    };
    let base = cut(if key.is_empty() { "field" } else { key }, 10);
    let mut name = base.clone();
    let mut k = 1;
    while taken.iter().any(|t| t.eq_ignore_ascii_case(&name)) {
        let suffix = k.to_string();
        name = format!("{}{suffix}", cut(&base, 10 - suffix.len()));
        k += 1;
    }
    name
}

/// A value as `.dbf` text: a string as it is, anything else as its JSON.
fn text(value: &Value) -> String {
    match value {
        Value::String(s) => s.clone(),
        other => other.to_string(),
    }
}

/// `value` in `field`'s type, text cut to the field's width at a character boundary.
fn field_value(field: &Field, value: Option<&Value>) -> FieldValue {
    let value = value.filter(|v| !v.is_null());
    match field.kind {
        FieldKind::Numeric { .. } => FieldValue::Numeric(value.and_then(Value::as_f64)),
        FieldKind::Logical => FieldValue::Logical(value.and_then(Value::as_bool)),
        FieldKind::Character { width } => FieldValue::Character(value.map(|v| {
            let mut s = text(v);
            let mut end = s.len().min(usize::from(width));
            while !s.is_char_boundary(end) {
                end -= 1;
            }
            s.truncate(end);
            s
        })),
    }
}

fn write_parts(
    temporary: &Path,
    shapes: &Shapes,
    attributes: &[Map<String, Value>],
    prj: Option<&str>,
) -> Result<(), ShapefileWriteError> {
    let shown = temporary.display().to_string();
    let shape_error = |error| ShapefileWriteError::Shape {
        path: shown.clone(),
        error: Box::new(error),
    };
    let name_error = |_| {
        shape_error(shapefile::Error::IoError(std::io::Error::other(
            "bad field name",
        )))
    };
    let fields = fields(attributes);
    let id = record_field(attributes);
    let mut table =
        TableWriterBuilder::new().add_numeric_field(id.try_into().map_err(name_error)?, 10, 0);
    for field in &fields {
        let name = field.name.as_str().try_into().map_err(name_error)?;
        table = match field.kind {
            FieldKind::Numeric { decimals } => {
                table.add_numeric_field(name, NUMERIC_WIDTH, decimals)
            }
            FieldKind::Logical => table.add_logical_field(name),
            FieldKind::Character { width } => table.add_character_field(name, width),
        };
    }
    let mut writer = shapefile::Writer::from_path(temporary, table).map_err(shape_error)?;
    let record = |k: usize| {
        let mut r = dbase::Record::default();
        r.insert(id.into(), FieldValue::Numeric(Some(k as f64)));
        for field in &fields {
            let value = attributes.get(k).and_then(|m| m.get(&field.key));
            r.insert(field.name.clone(), field_value(field, value));
        }
        r
    };
    let point = |p: &Point| shapefile::Point { x: p[0], y: p[1] };
    match shapes {
        Shapes::Polygons(polygons) => {
            for (k, polygon) in polygons.iter().enumerate() {
                let rings = std::iter::once(PolygonRing::Outer(
                    polygon.exterior.iter().map(point).collect(),
                ))
                .chain(
                    polygon
                        .holes
                        .iter()
                        .map(|h| PolygonRing::Inner(h.iter().map(point).collect())),
                )
                .collect();
                let shape = shapefile::Polygon::with_rings(rings);
                writer
                    .write_shape_and_record(&shape, &record(k))
                    .map_err(shape_error)?;
            }
        }
        Shapes::Lines(lines) => {
            for (k, line) in lines.iter().enumerate() {
                let shape = Polyline::new(line.iter().map(point).collect());
                writer
                    .write_shape_and_record(&shape, &record(k))
                    .map_err(shape_error)?;
            }
        }
        Shapes::Points(points) => {
            for (k, p) in points.iter().enumerate() {
                writer
                    .write_shape_and_record(&point(p), &record(k))
                    .map_err(shape_error)?;
            }
        }
    }
    drop(writer);
    if let Some(prj) = prj {
        let target = temporary.with_extension("prj");
        std::fs::write(&target, prj).map_err(|error| ShapefileWriteError::Io {
            path: target.display().to_string(),
            error,
        })?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::polygon::signed_area;

    fn scratch(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("outliner-shpw-{name}-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        dir
    }

    /// Polygons read back with the `shapefile` crate, rings turned to OGC order.
    fn read_polygons(path: &Path) -> Vec<Polygon> {
        let shapes = shapefile::read_shapes_as::<_, shapefile::Polygon>(path).unwrap();
        shapes
            .into_iter()
            .map(|p| {
                let mut exterior = Vec::new();
                let mut holes = Vec::new();
                for ring in p.rings() {
                    let pts = ring.points();
                    assert_eq!(pts.first(), pts.last(), "ring not closed");
                    let mut ring_points: Vec<Point> =
                        pts[..pts.len() - 1].iter().map(|q| [q.x, q.y]).collect();
                    // The shapefile order: exterior clockwise, holes counter-clockwise.
                    match ring {
                        PolygonRing::Outer(_) => {
                            assert!(signed_area(&ring_points) < 0.0);
                            ring_points.reverse();
                            exterior = ring_points;
                        }
                        PolygonRing::Inner(_) => {
                            assert!(signed_area(&ring_points) > 0.0);
                            ring_points.reverse();
                            holes.push(ring_points);
                        }
                    }
                }
                Polygon { exterior, holes }
            })
            .collect()
    }

    /// A ring as a cycle starting at its smallest vertex (the writer may rotate a ring
    /// it reverses).
    fn canonical(ring: &[Point]) -> Vec<Point> {
        let start = (0..ring.len())
            .min_by(|&a, &b| crate::geometry::lexicographic(ring[a], ring[b]))
            .unwrap_or(0);
        ring[start..]
            .iter()
            .chain(&ring[..start])
            .copied()
            .collect()
    }

    #[test]
    fn polygons_round_trip_valid() {
        let dir = scratch("polygons");
        let path = dir.join("p.shp");
        let exterior = vec![[0.0, 0.0], [10.0, 0.0], [10.0, 10.0], [0.0, 10.0]];
        let hole = vec![[2.0, 2.0], [2.0, 4.0], [4.0, 4.0], [4.0, 2.0]];
        let input = vec![
            Polygon {
                exterior: exterior.clone(),
                holes: vec![hole.clone()],
            },
            Polygon {
                exterior: vec![[20.0, 0.0], [21.0, 0.0], [20.5, 1.5]],
                holes: vec![],
            },
        ];
        write(
            &path,
            &Shapes::Polygons(input.clone()),
            Some("PROJCS[\"t\"]"),
        )
        .unwrap();
        let back = read_polygons(&path);
        assert_eq!(back.len(), 2);
        for (a, b) in input.iter().zip(&back) {
            assert_eq!(canonical(&a.exterior), canonical(&b.exterior));
            assert_eq!(a.holes.len(), b.holes.len());
            for (h, g) in a.holes.iter().zip(&b.holes) {
                assert_eq!(canonical(h), canonical(g));
            }
            assert!(signed_area(&b.exterior) > 0.0);
        }
        assert_eq!(
            std::fs::read_to_string(dir.join("p.prj")).unwrap(),
            "PROJCS[\"t\"]"
        );
        let leftovers: Vec<_> = std::fs::read_dir(&dir)
            .unwrap()
            .filter_map(|e| e.ok())
            .filter(|e| e.file_name().to_string_lossy().contains(".tmp-"))
            .collect();
        assert!(leftovers.is_empty());
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn lines_and_points_round_trip() {
        let dir = scratch("lines");
        let lines = vec![
            vec![[0.0, 0.0], [1.0, 1.0], [2.0, 0.5]],
            vec![[5.0, 5.0], [6.0, 5.0], [5.0, 6.0], [5.0, 5.0]],
        ];
        let path = dir.join("l.shp");
        write(&path, &Shapes::Lines(lines.clone()), None).unwrap();
        let back = shapefile::read_shapes_as::<_, Polyline>(&path).unwrap();
        let back: Vec<Vec<Point>> = back
            .iter()
            .map(|l| l.parts()[0].iter().map(|p| [p.x, p.y]).collect())
            .collect();
        assert_eq!(back, lines);
        let points = vec![[1.5, -2.0], [3.0, 4.0]];
        let path = dir.join("p.shp");
        write(&path, &Shapes::Points(points.clone()), None).unwrap();
        let back = shapefile::read_shapes_as::<_, shapefile::Point>(&path).unwrap();
        let back: Vec<Point> = back.iter().map(|p| [p.x, p.y]).collect();
        assert_eq!(back, points);
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn a_path_without_shp_is_refused() {
        let err = write(Path::new("out.geojson"), &Shapes::Points(vec![]), None).unwrap_err();
        assert_eq!(
            err.to_string(),
            "out.geojson: a shapefile's path must end in .shp"
        );
    }
}
