//! SVG output of a [`Scene`]: the same drawing as the PNG renderer, as vector text.
//!
//! Coordinates are written in pixels of a `width` × `height` canvas, mapped by the same
//! [`Fit`] as the PNG (fitted with a margin, y pointing up), so the
//! two outputs show the same thing. Each layer is a `<g>` with the layer's name as id.
//!
//! ```
//! use outliner::delaunay::Triangulation;
//! use outliner::io::svg;
//! use outliner::render::Scene;
//! # fn main() -> Result<(), Box<dyn std::error::Error>> {
//! let t = Triangulation::new(&[[0.0, 0.0], [2.0, 0.0], [1.0, 1.5]])?;
//! let text = svg::to_string(&Scene::delaunay(&t), 300, 200);
//! assert!(text.starts_with("<svg"));
//! assert!(text.contains(r#"<g id="edges""#));
//! assert!(text.trim_end().ends_with("</svg>"));
//! # Ok(())
//! # }
//! ```

use crate::geometry::Polygon;
use crate::render::{Color, Fit, Scene, Shapes, Style};
use std::fmt::Write;

/// The SVG document for `scene` on a `width` × `height` canvas, pixel coordinates with
/// two decimals.
pub fn to_string(scene: &Scene, width: u32, height: u32) -> String {
    to_string_with_precision(scene, width, height, 2)
}

/// The SVG document for `scene` on a `width` × `height` canvas, pixel coordinates with at
/// most `digits` decimals (trailing zeros dropped).
///
/// ```
/// use outliner::render::Scene;
/// let mut scene = Scene::new();
/// scene.add_points(&[[0.0, 0.0], [1.0, 3.0], [7.0, 2.0]]);
/// let text = outliner::io::svg::to_string_with_precision(&scene, 333, 333, 0);
/// let cx = text.split("cx=\"").nth(1).unwrap().split('"').next().unwrap();
/// assert!(!cx.contains('.'));
/// ```
pub fn to_string_with_precision(scene: &Scene, width: u32, height: u32, digits: usize) -> String {
    let fit = scene.fit(width, height);
    let mut out = String::new();
    let _ = writeln!(
        out,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" viewBox="0 0 {width} {height}">"#
    );
    let _ = writeln!(
        out,
        r#"<rect width="100%" height="100%" {}/>"#,
        paint_attr("fill", scene.background)
    );
    for layer in &scene.layers {
        let _ = write!(out, r#"<g id="{}""#, escape(&layer.name));
        match &layer.shapes {
            Shapes::Polygons(polygons) => {
                // Fills first, outlines on top of every fill, as the PNG renderer does.
                out.push_str(">\n");
                out.push_str("<g");
                write_style(&mut out, &layer.shapes, &layer.style.with_stroke(None, 0.0));
                out.push_str(">\n");
                write_shapes(&mut out, &fit, &layer.shapes, &layer.style, digits);
                out.push_str("</g>\n");
                if layer.style.stroke.is_some() && layer.style.stroke_width > 0.0 {
                    out.push_str("<g");
                    write_style(&mut out, &layer.shapes, &layer.style.with_fill(None));
                    out.push_str(">\n");
                    for polygon in polygons {
                        out.push_str(r#"<path d=""#);
                        polygon_data(&mut out, &fit, polygon, digits);
                        out.push_str("\"/>\n");
                    }
                    out.push_str("</g>\n");
                }
            }
            _ => {
                write_style(&mut out, &layer.shapes, &layer.style);
                out.push_str(">\n");
                write_shapes(&mut out, &fit, &layer.shapes, &layer.style, digits);
            }
        }
        out.push_str("</g>\n");
    }
    out.push_str("</svg>\n");
    out
}

/// Writes the SVG document for `scene` to a file.
///
/// # Errors
/// When the file cannot be written.
///
/// # Example
/// ```no_run
/// # use outliner::render::Scene;
/// outliner::io::svg::save(&Scene::new(), 640, 480, "drawing.svg")?;
/// # Ok::<(), std::io::Error>(())
/// ```
pub fn save(
    scene: &Scene,
    width: u32,
    height: u32,
    path: impl AsRef<std::path::Path>,
) -> std::io::Result<()> {
    std::fs::write(path, to_string(scene, width, height))
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

fn paint_attr(name: &str, c: Color) -> String {
    if c.a == 255 {
        format!(r#"{name}="{}""#, c.hex())
    } else {
        format!(
            r#"{name}="{}" {name}-opacity="{:.3}""#,
            c.hex(),
            c.opacity()
        )
    }
}

fn write_style(out: &mut String, shapes: &Shapes, style: &Style) {
    let fill = match shapes {
        Shapes::Points(_) | Shapes::Polygons(_) => style.fill,
        Shapes::Segments(_) | Shapes::Polylines(_) => None,
    };
    match fill {
        Some(c) => {
            let _ = write!(out, " {}", paint_attr("fill", c));
            if matches!(shapes, Shapes::Polygons(_)) {
                out.push_str(r#" fill-rule="evenodd""#);
            }
        }
        None => out.push_str(r#" fill="none""#),
    }
    let stroke = match shapes {
        Shapes::Points(_) => None,
        _ => style.stroke.filter(|_| style.stroke_width > 0.0),
    };
    if let Some(c) = stroke {
        let _ = write!(
            out,
            r#" {} stroke-width="{}" stroke-linecap="round" stroke-linejoin="round""#,
            paint_attr("stroke", c),
            style.stroke_width
        );
    }
}

/// A pixel coordinate with at most `digits` decimals, far-away values clamped.
fn num(v: f64, digits: usize) -> String {
    let v = if v.is_finite() {
        v.clamp(-1e7, 1e7)
    } else {
        0.0
    };
    let s = format!("{v:.digits$}");
    let s = if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.')
    } else {
        &s
    };
    if s == "-0" {
        "0".to_owned()
    } else {
        s.to_owned()
    }
}

fn path_data(out: &mut String, fit: &Fit, ring: &[[f64; 2]], closed: bool, digits: usize) {
    for (k, &p) in ring.iter().enumerate() {
        let [x, y] = fit.map(p);
        let _ = write!(
            out,
            "{}{} {}",
            if k == 0 { 'M' } else { 'L' },
            num(x, digits),
            num(y, digits)
        );
    }
    if closed && !ring.is_empty() {
        out.push('Z');
    }
}

fn polygon_data(out: &mut String, fit: &Fit, polygon: &Polygon, digits: usize) {
    path_data(out, fit, &polygon.exterior, true, digits);
    for hole in &polygon.holes {
        path_data(out, fit, hole, true, digits);
    }
}

fn write_shapes(out: &mut String, fit: &Fit, shapes: &Shapes, style: &Style, digits: usize) {
    match shapes {
        Shapes::Points(points) => {
            let r = num(style.point_radius, digits.max(1));
            for &p in points {
                let [x, y] = fit.map(p);
                let _ = writeln!(
                    out,
                    r#"<circle cx="{}" cy="{}" r="{r}"/>"#,
                    num(x, digits),
                    num(y, digits)
                );
            }
        }
        Shapes::Segments(segments) => {
            // One path per few hundred segments keeps files small and viewers fast.
            for chunk in segments.chunks(512) {
                out.push_str(r#"<path d=""#);
                for &[a, b] in chunk {
                    path_data(out, fit, &[a, b], false, digits);
                }
                out.push_str("\"/>\n");
            }
        }
        Shapes::Polygons(polygons) => {
            for polygon in polygons {
                out.push_str(r#"<path d=""#);
                polygon_data(out, fit, polygon, digits);
                out.push_str("\"/>\n");
            }
        }
        Shapes::Polylines(lines) => {
            for line in lines {
                out.push_str(r#"<path d=""#);
                path_data(out, fit, &line.points, line.closed, digits);
                out.push_str("\"/>\n");
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_short() {
        assert_eq!(num(1.0, 2), "1");
        assert_eq!(num(1.5, 2), "1.5");
        assert_eq!(num(-0.001, 2), "0");
        assert_eq!(num(12.345, 2), "12.35");
        assert_eq!(num(f64::NAN, 2), "0");
        assert_eq!(num(12.345, 0), "12");
        assert_eq!(num(120.0, 0), "120");
        assert_eq!(num(12.3456, 3), "12.346");
    }

    #[test]
    fn y_points_up() {
        let mut scene = Scene::new();
        scene.add_points(&[[0.0, 0.0], [0.0, 10.0], [10.0, 0.0]]);
        let text = to_string(&scene, 100, 100);
        let cy: Vec<f64> = text
            .lines()
            .filter_map(|l| l.split("cy=\"").nth(1))
            .map(|s| s.split('"').next().unwrap().parse().unwrap())
            .collect();
        assert_eq!(cy.len(), 3);
        assert!(cy[1] < cy[0]); // the higher point is drawn nearer the top
    }
}
