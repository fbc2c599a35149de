//! SVG path data as absolute lines and cubic Béziers: relative commands made absolute,
//! `H`/`V` as lines, `S`/`T` with their reflected control points, quadratics raised to
//! cubics, and elliptical arcs as at most four cubics a full turn, whatever their size.
//!
//! `svgtypes` parses the data; its own simplifier cuts arcs to an absolute tolerance of
//! 0.1, which makes an arc of radius 10³⁰⁰ into more cubics than the machine can hold
//! (found by fuzzing). Here the tolerance is relative to the arc's radius.
//!
//! ```
//! use outliner::synth::svg_path::{segments, Segment};
//! let path = segments("M 0 0 h 2 v 2 Z").unwrap();
//! assert_eq!(path, [
//!     Segment::MoveTo([0.0, 0.0]),
//!     Segment::LineTo([2.0, 0.0]),
//!     Segment::LineTo([2.0, 2.0]),
//!     Segment::ClosePath,
//! ]);
//! // A full circle of radius 10³⁰⁰ is four quarter turns.
//! let huge = segments("M 0 0 A 1e300 1e300 0 1 0 2e300 0 A 1e300 1e300 0 1 0 0 0").unwrap();
//! assert_eq!(huge.len(), 5);
//! ```

use crate::geometry::Point;
use crate::geometry::circle::scaled;
use svgtypes::{PathParser, PathSegment};

/// An absolute path segment.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Segment {
    /// Starts a subpath.
    MoveTo(Point),
    /// A straight line from the current point.
    LineTo(Point),
    /// A cubic Bézier from the current point: two control points and the end.
    CubicTo(Point, Point, Point),
    /// Closes the subpath (back to its start, which becomes the current point).
    ClosePath,
}

impl Segment {
    /// The points of the segment.
    pub fn points(&self) -> Vec<Point> {
        match *self {
            Segment::MoveTo(p) | Segment::LineTo(p) => vec![p],
            Segment::CubicTo(a, b, c) => vec![a, b, c],
            Segment::ClosePath => Vec::new(),
        }
    }
}

/// An arc's cubics stay within this fraction of its larger radius of the ellipse: four
/// cubics a full turn (a quarter turn's cubic is within 2.7 · 10⁻⁴ of the radius).
const ARC_TOLERANCE: f64 = 1e-3;

/// The segments of path data `d`.
///
/// # Errors
/// The parser's message for malformed data.
pub fn segments(d: &str) -> Result<Vec<Segment>, String> {
    let mut out = Vec::new();
    let mut current: Point = [0.0, 0.0];
    let mut start: Point = [0.0, 0.0];
    // The control point a following `S` (cubic) or `T` (quadratic) reflects.
    let mut cubic_control: Option<Point> = None;
    let mut quadratic_control: Option<Point> = None;
    for segment in PathParser::from(d) {
        let segment = segment.map_err(|e| e.to_string())?;
        let at = |abs: bool, x: f64, y: f64| {
            if abs {
                [x, y]
            } else {
                [current[0] + x, current[1] + y]
            }
        };
        let reflect = |control: Option<Point>| {
            control.map_or(current, |c| {
                [2.0 * current[0] - c[0], 2.0 * current[1] - c[1]]
            })
        };
        let (mut next_cubic, mut next_quadratic) = (None, None);
        match segment {
            PathSegment::MoveTo { abs, x, y } => {
                current = at(abs, x, y);
                start = current;
                out.push(Segment::MoveTo(current));
            }
            PathSegment::LineTo { abs, x, y } => {
                current = at(abs, x, y);
                out.push(Segment::LineTo(current));
            }
            PathSegment::HorizontalLineTo { abs, x } => {
                current = [if abs { x } else { current[0] + x }, current[1]];
                out.push(Segment::LineTo(current));
            }
            PathSegment::VerticalLineTo { abs, y } => {
                current = [current[0], if abs { y } else { current[1] + y }];
                out.push(Segment::LineTo(current));
            }
            PathSegment::CurveTo {
                abs,
                x1,
                y1,
                x2,
                y2,
                x,
                y,
            } => {
                let (c1, c2, to) = (at(abs, x1, y1), at(abs, x2, y2), at(abs, x, y));
                out.push(Segment::CubicTo(c1, c2, to));
                (current, next_cubic) = (to, Some(c2));
            }
            PathSegment::SmoothCurveTo { abs, x2, y2, x, y } => {
                let (c1, c2, to) = (reflect(cubic_control), at(abs, x2, y2), at(abs, x, y));
                out.push(Segment::CubicTo(c1, c2, to));
                (current, next_cubic) = (to, Some(c2));
            }
            PathSegment::Quadratic { abs, x1, y1, x, y } => {
                let (control, to) = (at(abs, x1, y1), at(abs, x, y));
                out.push(raised(current, control, to));
                (current, next_quadratic) = (to, Some(control));
            }
            PathSegment::SmoothQuadratic { abs, x, y } => {
                let (control, to) = (reflect(quadratic_control), at(abs, x, y));
                out.push(raised(current, control, to));
                (current, next_quadratic) = (to, Some(control));
            }
            PathSegment::EllipticalArc {
                abs,
                rx,
                ry,
                x_axis_rotation,
                large_arc,
                sweep,
                x,
                y,
            } => {
                let to = at(abs, x, y);
                let arc = kurbo::SvgArc {
                    from: kurbo::Point::new(current[0], current[1]),
                    to: kurbo::Point::new(to[0], to[1]),
                    radii: kurbo::Vec2::new(rx, ry),
                    x_rotation: x_axis_rotation.to_radians(),
                    large_arc,
                    sweep,
                };
                arc_segments(&arc, to, &mut out);
                current = to;
            }
            PathSegment::ClosePath { .. } => {
                out.push(Segment::ClosePath);
                current = start;
            }
        }
        (cubic_control, quadratic_control) = (next_cubic, next_quadratic);
    }
    Ok(out)
}

/// The quadratic Bézier `from, control, to` as the cubic that traces it.
fn raised(from: Point, control: Point, to: Point) -> Segment {
    let two_thirds = |p: Point| {
        [
            p[0] + 2.0 / 3.0 * (control[0] - p[0]),
            p[1] + 2.0 / 3.0 * (control[1] - p[1]),
        ]
    };
    Segment::CubicTo(two_thirds(from), two_thirds(to), to)
}

/// Appends `arc` as cubics ending exactly at `to`; a line when it is no arc (a radius of
/// zero, the end at the start). The arc is constructed scaled by a power of two to sizes
/// near one, so that its squares neither overflow nor underflow.
fn arc_segments(arc: &kurbo::SvgArc, to: Point, out: &mut Vec<Segment>) {
    let line = Segment::LineTo(to);
    let size = [
        arc.from.x,
        arc.from.y,
        arc.to.x,
        arc.to.y,
        arc.radii.x,
        arc.radii.y,
    ]
    .into_iter()
    .fold(0.0, |m: f64, v| m.max(v.abs()));
    if !(size.is_finite() && size > 0.0) {
        out.push(line);
        return;
    }
    let k = size.log2().floor() as i32;
    let down = |p: kurbo::Point| {
        let [x, y] = scaled([p.x, p.y], -k);
        kurbo::Point::new(x, y)
    };
    let unit = kurbo::SvgArc {
        from: down(arc.from),
        to: down(arc.to),
        radii: down(arc.radii.to_point()).to_vec2(),
        ..*arc
    };
    let Some(arc) = kurbo::Arc::from_svg_arc(&unit) else {
        out.push(line);
        return;
    };
    let radius = arc.radii.x.abs().max(arc.radii.y.abs());
    if !(radius.is_finite() && radius > 0.0 && arc.sweep_angle.is_finite()) {
        out.push(line);
        return;
    }
    let first = out.len();
    let up = |p: kurbo::Point| scaled([p.x, p.y], k);
    arc.to_cubic_beziers(ARC_TOLERANCE * radius, |c1, c2, end| {
        out.push(Segment::CubicTo(up(c1), up(c2), up(end)));
    });
    let made = out.len() > first;
    match out.last_mut() {
        Some(Segment::CubicTo(_, _, end)) if made => *end = to,
        _ => out.push(line),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn relative_smooth_and_quadratic_commands_are_made_absolute() {
        let path = segments("m 1 1 c 1 0 2 1 2 2 s 1 2 2 2 q 1 0 1 1 t 1 1").unwrap();
        assert_eq!(
            path,
            [
                Segment::MoveTo([1.0, 1.0]),
                Segment::CubicTo([2.0, 1.0], [3.0, 2.0], [3.0, 3.0]),
                // The first control reflects (3, 2) through (3, 3).
                Segment::CubicTo([3.0, 4.0], [4.0, 5.0], [5.0, 5.0]),
                raised([5.0, 5.0], [6.0, 5.0], [6.0, 6.0]),
                // The control reflects (6, 5) through (6, 6).
                raised([6.0, 6.0], [6.0, 7.0], [7.0, 7.0]),
            ]
        );
        // `S` after a line reflects nothing: its first control is the current point.
        let path = segments("M 0 0 L 1 0 S 2 1 3 0").unwrap();
        assert_eq!(
            path[2],
            Segment::CubicTo([1.0, 0.0], [2.0, 1.0], [3.0, 0.0])
        );
    }

    #[test]
    fn arcs_are_a_few_cubics_at_any_size() {
        for r in [1e-300, 1e-3, 1.0, 100.0, 1e29, 1e300] {
            let d = format!("M 0 0 A {r} {r} 0 1 1 0 {} Z", 2.0 * r);
            let path = segments(&d).unwrap();
            // A half turn: two cubics, the last one ending exactly on the given end.
            assert_eq!(path.len(), 4, "radius {r}: {path:?}");
            assert!(matches!(path[2], Segment::CubicTo(_, _, end) if end == [0.0, 2.0 * r]));
            let Segment::CubicTo(_, _, middle) = path[1] else {
                panic!("radius {r}: {path:?}")
            };
            assert!(
                (middle[0].abs() / r - 1.0).abs() < 1e-9,
                "radius {r}: {middle:?}"
            );
        }
        // A zero radius is a line; radii near the largest double are an arc.
        assert_eq!(
            segments("M 0 0 A 0 5 0 0 0 4 0").unwrap()[1],
            Segment::LineTo([4.0, 0.0])
        );
        let path = segments("M -1e308 0 A 1e308 1.7e308 0 1 0 1e308 0").unwrap();
        assert!(path.len() <= 5, "{path:?}");
        assert!(
            path.iter()
                .flat_map(Segment::points)
                .flatten()
                .all(f64::is_finite)
        );
    }

    #[test]
    fn a_close_path_returns_to_the_start() {
        let path = segments("M 1 1 l 1 0 z l 0 1").unwrap();
        assert_eq!(path[3], Segment::LineTo([1.0, 2.0]));
    }
}
