//! Well-known text output: `POLYGON`/`MULTIPOLYGON` for regions, `MULTILINESTRING` for
//! curves. Coordinates in the shortest form that reads back to the same `f64`.

use super::geojson::CoordinateCurve;
use crate::geometry::{Point, Polygon};
use std::fmt::Write;

fn coordinates(out: &mut String, points: impl Iterator<Item = Point>) {
    out.push('(');
    for (k, p) in points.enumerate() {
        if k > 0 {
            out.push_str(", ");
        }
        let _ = write!(out, "{} {}", p[0], p[1]);
    }
    out.push(')');
}

fn polygon_text(out: &mut String, polygon: &Polygon) {
    out.push('(');
    for (k, ring) in polygon.rings().enumerate() {
        if k > 0 {
            out.push_str(", ");
        }
        coordinates(out, ring.iter().chain(ring.first()).copied());
    }
    out.push(')');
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
    let mut out = String::from("POLYGON ");
    polygon_text(&mut out, polygon);
    out
}

/// `MULTIPOINT ((x y), ...)`, `MULTIPOINT EMPTY` for none.
///
/// # Example
/// ```
/// assert_eq!(outliner::io::wkt::points(&[[1.0, 2.0], [3.0, 4.5]]), "MULTIPOINT ((1 2), (3 4.5))");
/// ```
pub fn points(points: &[Point]) -> String {
    if points.is_empty() {
        return "MULTIPOINT EMPTY".into();
    }
    let mut out = String::from("MULTIPOINT (");
    for (k, &p) in points.iter().enumerate() {
        if k > 0 {
            out.push_str(", ");
        }
        coordinates(&mut out, std::iter::once(p));
    }
    out.push(')');
    out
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
    let mut out = String::new();
    match polygons {
        [] => out.push_str("POLYGON EMPTY"),
        [one] => out = polygon(one),
        many => {
            out.push_str("MULTIPOLYGON (");
            for (k, p) in many.iter().enumerate() {
                if k > 0 {
                    out.push_str(", ");
                }
                polygon_text(&mut out, p);
            }
            out.push(')');
        }
    }
    out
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
    if curves.is_empty() {
        return "MULTILINESTRING EMPTY".into();
    }
    let mut out = String::from("MULTILINESTRING (");
    for (k, c) in curves.iter().enumerate() {
        if k > 0 {
            out.push_str(", ");
        }
        let closing = if c.closed { c.points.first() } else { None };
        coordinates(&mut out, c.points.iter().chain(closing).copied());
    }
    out.push(')');
    out
}
