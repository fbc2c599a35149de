//! Well-known text output: `POLYGON`/`MULTIPOLYGON` for regions, `MULTILINESTRING` for
//! curves. Coordinates in the shortest form that reads back to the same `f64`. Each
//! `write_…` function writes its text straight to a writer (a file of millions of
//! triangles is never held in memory); the others return it as a `String`.

use super::geojson::CoordinateCurve;
use crate::geometry::{Point, Polygon};
use std::io::{Result, Write};

/// `(x y, x y, …)`.
fn coordinates(out: &mut dyn Write, points: impl Iterator<Item = Point>) -> Result<()> {
    out.write_all(b"(")?;
    for (k, p) in points.enumerate() {
        if k > 0 {
            out.write_all(b", ")?;
        }
        write!(out, "{} {}", p[0], p[1])?;
    }
    out.write_all(b")")
}

/// `((ring), (ring), …)`, each ring closed.
fn polygon_text(out: &mut dyn Write, polygon: &Polygon) -> Result<()> {
    out.write_all(b"(")?;
    for (k, ring) in polygon.rings().enumerate() {
        if k > 0 {
            out.write_all(b", ")?;
        }
        coordinates(out, ring.iter().chain(ring.first()).copied())?;
    }
    out.write_all(b")")
}

/// The text one of the `write_…` functions writes.
fn text(write: impl FnOnce(&mut dyn Write) -> Result<()>) -> String {
    let mut out = Vec::new();
    // Writing into memory cannot fail, and every piece written is UTF-8.
    let _ = write(&mut out);
    String::from_utf8(out).unwrap_or_default()
}

/// Writes `POLYGON (...)`, rings closed.
///
/// # Errors
/// When the writer fails.
pub fn write_polygon(out: &mut dyn Write, polygon: &Polygon) -> Result<()> {
    out.write_all(b"POLYGON ")?;
    polygon_text(out, polygon)
}

/// Writes `MULTIPOINT ((x y), ...)`, `MULTIPOINT EMPTY` for none.
///
/// # Errors
/// When the writer fails.
pub fn write_points(out: &mut dyn Write, points: &[Point]) -> Result<()> {
    if points.is_empty() {
        return out.write_all(b"MULTIPOINT EMPTY");
    }
    out.write_all(b"MULTIPOINT (")?;
    for (k, &p) in points.iter().enumerate() {
        if k > 0 {
            out.write_all(b", ")?;
        }
        coordinates(out, std::iter::once(p))?;
    }
    out.write_all(b")")
}

/// Writes `POLYGON (...)` for one polygon, `MULTIPOLYGON (...)` for several, `POLYGON
/// EMPTY` for none; rings closed.
///
/// # Errors
/// When the writer fails.
pub fn write_polygons(out: &mut dyn Write, polygons: &[Polygon]) -> Result<()> {
    match polygons {
        [] => out.write_all(b"POLYGON EMPTY"),
        [one] => write_polygon(out, one),
        many => {
            out.write_all(b"MULTIPOLYGON (")?;
            for (k, p) in many.iter().enumerate() {
                if k > 0 {
                    out.write_all(b", ")?;
                }
                polygon_text(out, p)?;
            }
            out.write_all(b")")
        }
    }
}

/// Writes `MULTILINESTRING (...)`, closed curves repeating their first point at the end;
/// `MULTILINESTRING EMPTY` for none.
///
/// # Errors
/// When the writer fails.
pub fn write_curves(out: &mut dyn Write, curves: &[CoordinateCurve]) -> Result<()> {
    if curves.is_empty() {
        return out.write_all(b"MULTILINESTRING EMPTY");
    }
    out.write_all(b"MULTILINESTRING (")?;
    for (k, c) in curves.iter().enumerate() {
        if k > 0 {
            out.write_all(b", ")?;
        }
        let closing = if c.closed { c.points.first() } else { None };
        coordinates(out, c.points.iter().chain(closing).copied())?;
    }
    out.write_all(b")")
}

/// `POLYGON (...)`, rings closed.
///
/// # Example
/// ```
/// use outliner::geometry::Polygon;
/// let triangle = Polygon { exterior: vec![[0.0, 0.0], [1.0, 0.0], [0.0, 0.5]], holes: vec![] };
/// assert_eq!(outliner::io::wkt::polygon(&triangle), "POLYGON ((0 0, 1 0, 0 0.5, 0 0))");
/// ```
pub fn polygon(polygon: &Polygon) -> String {
    text(|out| write_polygon(out, polygon))
}

/// `MULTIPOINT ((x y), ...)`, `MULTIPOINT EMPTY` for none.
///
/// # Example
/// ```
/// assert_eq!(outliner::io::wkt::points(&[[1.0, 2.0], [3.0, 4.5]]), "MULTIPOINT ((1 2), (3 4.5))");
/// ```
pub fn points(points: &[Point]) -> String {
    text(|out| write_points(out, points))
}

/// `POLYGON (...)` for one polygon, `MULTIPOLYGON (...)` for several, `POLYGON EMPTY` for
/// none; rings closed.
///
/// # Example
/// ```
/// use outliner::geometry::Polygon;
/// let triangle = Polygon { exterior: vec![[0.0, 0.0], [1.0, 0.0], [0.0, 0.5]], holes: vec![] };
/// assert_eq!(outliner::io::wkt::polygons(&[triangle]), "POLYGON ((0 0, 1 0, 0 0.5, 0 0))");
/// ```
pub fn polygons(polygons: &[Polygon]) -> String {
    text(|out| write_polygons(out, polygons))
}

/// `MULTILINESTRING (...)`, closed curves repeating their first point at the end;
/// `MULTILINESTRING EMPTY` for none.
///
/// # Example
/// ```
/// use outliner::io::geojson::CoordinateCurve;
/// let loop_ = CoordinateCurve { closed: true, points: vec![[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]] };
/// assert_eq!(outliner::io::wkt::curves(&[loop_]), "MULTILINESTRING ((0 0, 1 0, 0 1, 0 0))");
/// ```
pub fn curves(curves: &[CoordinateCurve]) -> String {
    text(|out| write_curves(out, curves))
}
