//! PNG output of a [`Scene`], drawn with tiny-skia (anti-aliased).
//!
//! ```
//! use outliner::delaunay::Triangulation;
//! use outliner::render::{Scene, png};
//! # fn main() -> Result<(), Box<dyn std::error::Error>> {
//! let t = Triangulation::new(&[[0.0, 0.0], [3.0, 0.0], [0.0, 2.0], [2.0, 2.0]])?;
//! let scene = Scene::voronoi(&t);
//! let pixmap = png::render(&scene, 120, 80)?;
//! assert_eq!((pixmap.width(), pixmap.height()), (120, 80));
//! let bytes = png::encode(&scene, 120, 80)?;
//! assert_eq!(&bytes[1..4], b"PNG");
//! # Ok(())
//! # }
//! ```

use super::{Fit, Scene, Shapes, Style};
use crate::geometry::Polygon;
use tiny_skia::{FillRule, LineCap, LineJoin, Paint, PathBuilder, Pixmap, Stroke, Transform};

/// Why a scene could not be drawn or saved.
#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    /// The image size is zero or too large to allocate.
    #[error("cannot make a {width}×{height} image (each side must be 1 to {max})", max = super::MAX_SIZE)]
    Size {
        /// The requested width.
        width: u32,
        /// The requested height.
        height: u32,
    },
    /// PNG encoding failed.
    #[error("PNG encoding failed: {0}")]
    Encode(String),
    /// The file could not be written.
    #[error("{path}: {error}")]
    Write {
        /// The file.
        path: String,
        /// What the operating system said.
        #[source]
        error: std::io::Error,
    },
}

/// Draws `scene` into a new `width` × `height` pixmap.
///
/// # Errors
/// [`RenderError::Size`] for a zero side or one above [`super::MAX_SIZE`].
pub fn render(scene: &Scene, width: u32, height: u32) -> Result<Pixmap, RenderError> {
    let too_big = width == 0 || height == 0 || width > super::MAX_SIZE || height > super::MAX_SIZE;
    let mut pixmap = match too_big {
        true => None,
        false => Pixmap::new(width, height),
    }
    .ok_or(RenderError::Size { width, height })?;
    pixmap.fill(color(scene.background));
    let fit = scene.fit(width, height);
    for layer in &scene.layers {
        draw_layer(&mut pixmap, &fit, &layer.shapes, &layer.style);
    }
    Ok(pixmap)
}

/// Draws `scene` and encodes it as PNG bytes.
///
/// # Errors
/// As [`render`], or [`RenderError::Encode`].
pub fn encode(scene: &Scene, width: u32, height: u32) -> Result<Vec<u8>, RenderError> {
    render(scene, width, height)?
        .encode_png()
        .map_err(|e| RenderError::Encode(e.to_string()))
}

/// Draws `scene` and writes it as a PNG file.
///
/// # Errors
/// As [`encode`], or [`RenderError::Write`] naming the file.
pub fn save(
    scene: &Scene,
    width: u32,
    height: u32,
    path: impl AsRef<std::path::Path>,
) -> Result<(), RenderError> {
    let bytes = encode(scene, width, height)?;
    let path = path.as_ref();
    std::fs::write(path, bytes).map_err(|error| RenderError::Write {
        path: path.display().to_string(),
        error,
    })
}

fn color(c: super::Color) -> tiny_skia::Color {
    tiny_skia::Color::from_rgba8(c.r, c.g, c.b, c.a)
}

fn paint(c: super::Color) -> Paint<'static> {
    let mut paint = Paint::default();
    paint.set_color(color(c));
    paint.anti_alias = true;
    paint
}

fn stroke(width: f64) -> Stroke {
    Stroke {
        width: width as f32,
        line_cap: LineCap::Round,
        line_join: LineJoin::Round,
        ..Stroke::default()
    }
}

/// Pixel coordinates as f32; far-away points (infinitely far included) are clamped to
/// their side so paths stay finite.
fn px(fit: &Fit, p: [f64; 2]) -> (f32, f32) {
    let [x, y] = fit.map(p);
    let clamp = |v: f64| {
        if v.is_nan() {
            0.0
        } else {
            v.clamp(-1e7, 1e7) as f32
        }
    };
    (clamp(x), clamp(y))
}

fn ring(pb: &mut PathBuilder, fit: &Fit, ring: &[[f64; 2]], closed: bool) {
    let mut points = ring.iter().map(|&p| px(fit, p));
    if let Some((x, y)) = points.next() {
        pb.move_to(x, y);
        for (x, y) in points {
            pb.line_to(x, y);
        }
        if closed {
            pb.close();
        }
    }
}

fn append_polygon(pb: &mut PathBuilder, fit: &Fit, polygon: &Polygon) {
    ring(pb, fit, &polygon.exterior, true);
    for hole in &polygon.holes {
        ring(pb, fit, hole, true);
    }
}

/// Shapes per path: tiny-skia sorts a path's edges, so a few thousand shapes per path
/// keep million-point drawings fast without changing the picture.
const CHUNK: usize = 4096;

fn draw_layer(pixmap: &mut Pixmap, fit: &Fit, shapes: &Shapes, style: &Style) {
    let identity = Transform::identity();
    let s = stroke(style.stroke_width);
    let stroke_color = style.stroke.filter(|_| style.stroke_width > 0.0);
    match shapes {
        Shapes::Points(points) => {
            let (Some(fill), true) = (style.fill, style.point_radius > 0.0) else {
                return;
            };
            let r = style.point_radius as f32;
            for chunk in points.chunks(CHUNK) {
                let mut pb = PathBuilder::new();
                for &p in chunk {
                    let (x, y) = px(fit, p);
                    pb.push_circle(x, y, r);
                }
                if let Some(path) = pb.finish() {
                    pixmap.fill_path(&path, &paint(fill), FillRule::Winding, identity, None);
                }
            }
        }
        Shapes::Segments(segments) => {
            let Some(color) = stroke_color else { return };
            for chunk in segments.chunks(CHUNK) {
                let mut pb = PathBuilder::new();
                for &[a, b] in chunk {
                    let (ax, ay) = px(fit, a);
                    let (bx, by) = px(fit, b);
                    pb.move_to(ax, ay);
                    pb.line_to(bx, by);
                }
                if let Some(path) = pb.finish() {
                    pixmap.stroke_path(&path, &paint(color), &s, identity, None);
                }
            }
        }
        Shapes::Polygons(polygons) => {
            // Polygons are painted in chunks, each polygon by the even-odd rule (the
            // polygons of a layer are disjoint, so a chunk's path is their union): far
            // faster than a path per polygon for thousands of cells.
            if let Some(fill) = style.fill {
                for chunk in polygons.chunks(CHUNK) {
                    let mut pb = PathBuilder::new();
                    for polygon in chunk {
                        append_polygon(&mut pb, fit, polygon);
                    }
                    if let Some(path) = pb.finish() {
                        pixmap.fill_path(&path, &paint(fill), FillRule::EvenOdd, identity, None);
                    }
                }
            }
            // Outlines after all fills, so a neighbour's fill never covers a border.
            let Some(color) = stroke_color else { return };
            for chunk in polygons.chunks(CHUNK) {
                let mut pb = PathBuilder::new();
                for polygon in chunk {
                    append_polygon(&mut pb, fit, polygon);
                }
                if let Some(path) = pb.finish() {
                    pixmap.stroke_path(&path, &paint(color), &s, identity, None);
                }
            }
        }
        Shapes::Polylines(lines) => {
            let Some(color) = stroke_color else { return };
            for chunk in lines.chunks(CHUNK) {
                let mut pb = PathBuilder::new();
                for line in chunk {
                    ring(&mut pb, fit, &line.points, line.closed);
                }
                if let Some(path) = pb.finish() {
                    pixmap.stroke_path(&path, &paint(color), &s, identity, None);
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::delaunay::Triangulation;
    use crate::geometry::Point;

    #[test]
    fn y_points_up() {
        // One point at the top of the data: its dot must be in the top rows.
        let t = Triangulation::new(&[[0.0, 0.0], [10.0, 0.0], [5.0, 10.0]]).unwrap();
        let mut scene = Scene::new();
        scene.view = Scene::padded_bounds(t.points());
        scene.add_points(&[[5.0, 10.0]]);
        let pixmap = render(&scene, 100, 100).unwrap();
        let dark = |x: u32, y: u32| pixmap.pixel(x, y).unwrap().red() < 128;
        assert!((0..20).any(|y| dark(50, y)));
        assert!(!(80..100).any(|y| dark(50, y)));
    }

    /// Which pixels of `scene`, drawn at its own size, are not white.
    fn inked(scene: &Scene) -> ((u32, u32), Vec<bool>) {
        let (w, h) = scene.image_size(None, None);
        let pixmap = render(scene, w, h).unwrap();
        let ink = pixmap
            .pixels()
            .iter()
            .map(|p| p.red() < 250 || p.blue() < 250);
        ((w, h), ink.collect())
    }

    /// A filled, outlined polygon with a hole and dots at its vertices, all of `points`
    /// times `s`, in the view of their padded bounds.
    fn shape_scene(points: &[Point], s: f64) -> Scene {
        let scaled: Vec<Point> = points.iter().map(|p| [p[0] * s, p[1] * s]).collect();
        let mut scene = Scene::new();
        scene.view = Scene::padded_bounds(&scaled);
        let polygon = Polygon {
            exterior: scaled[..3].to_vec(),
            holes: vec![scaled[3..].to_vec()],
        };
        scene.push(
            "shape",
            Shapes::Polygons(vec![polygon]),
            super::super::Style::SHAPE,
        );
        scene.add_points(&scaled);
        scene
    }

    #[test]
    fn extreme_coordinate_ranges_are_drawn_as_their_copy_near_one() {
        // Coordinates in sixteenths, so that every power-of-two copy is exact.
        let points = [
            [-0.875, -0.625],
            [0.9375, -0.8125],
            [0.125, 0.875],
            [0.0625, -0.25],
            [0.25, -0.375],
            [0.1875, 0.125],
        ];
        let (size, reference) = inked(&shape_scene(&points, 1.0));
        let count = |ink: &[bool]| ink.iter().filter(|&&i| i).count();
        assert!(count(&reference) > reference.len() / 10, "drawn");
        assert!(count(&reference) < reference.len() / 2, "not all ink");
        // Powers of two from spreads of 2⁻¹⁰⁶⁰ (subnormal vertices) to 2¹⁰²³ (the doubles'
        // whole range): the same picture, to the pixel where the copy is exact.
        for k in [-1060, -1000, -30, 30, 1000, 1023] {
            let s = 2f64.powi(k / 2) * 2f64.powi(k - k / 2);
            let (got_size, got) = inked(&shape_scene(&points, s));
            assert_eq!(got_size, size, "2^{k}");
            let differ = got.iter().zip(&reference).filter(|(a, b)| a != b).count();
            // The padding of a subnormal view is rounded: a pixel's worth at the edges.
            let allowed = if k < -1022 { reference.len() / 100 } else { 0 };
            assert!(differ <= allowed, "2^{k}: {differ} pixels differ");
        }
        // Decimal scales, spreads of 10³⁰⁰ and 10⁻³⁰⁰: the same picture but for rounding.
        for s in [1e300, 1e-300, 1.7e308] {
            let (got_size, got) = inked(&shape_scene(&points, s));
            assert_eq!(got_size, size, "{s}");
            let differ = got.iter().zip(&reference).filter(|(a, b)| a != b).count();
            assert!(
                differ < reference.len() / 200,
                "{s}: {differ} pixels differ"
            );
        }
    }

    #[test]
    fn a_single_point_and_equal_points_are_a_dot_in_the_middle() {
        for at in [
            [0.0, 0.0],
            [3.0, 4.0],
            [1e300, -1e300],
            [1e-300, 2e-300],
            [f64::MAX, -f64::MAX],
        ] {
            for copies in [1, 5] {
                let mut scene = Scene::new();
                scene.add_points(&vec![at; copies]);
                let ((w, h), ink) = inked(&scene);
                assert_eq!((w, h), (1024, 1024), "{at:?}");
                let inked_at = |x: u32, y: u32| ink[(y * w + x) as usize];
                assert!(inked_at(w / 2, h / 2), "{at:?}: the dot");
                let count = ink.iter().filter(|&&i| i).count();
                assert!((4..200).contains(&count), "{at:?}: {count} pixels inked");
            }
        }
    }

    #[test]
    fn sizes_are_checked() {
        let scene = Scene::new();
        assert!(matches!(
            render(&scene, 0, 10),
            Err(RenderError::Size { .. })
        ));
        assert!(matches!(
            render(&scene, 10, super::super::MAX_SIZE + 1),
            Err(RenderError::Size { .. })
        ));
        assert!(render(&scene, 1, 1).is_ok());
    }
}
