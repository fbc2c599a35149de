//! Drawings of results: a plain-data [`Scene`] and its renderers.
//!
//! A scene is a list of [`Layer`]s drawn in order (points, segments, polygons with holes,
//! polylines), each with a [`Style`], and a view box in data coordinates. Builders turn
//! library results into layers with a default style: light filled cells and shapes, thin
//! grey edges, dark points, the hull in orange. The same scene goes to PNG
//! ([`png`], with the `render` feature) and to SVG ([`crate::io::svg`]), so both show the
//! same thing: fitted to the view box with a margin, y pointing up.
//!
//! ```
//! use outliner::delaunay::Triangulation;
//! use outliner::render::Scene;
//! # fn main() -> Result<(), Box<dyn std::error::Error>> {
//! let points = [[0.0, 0.0], [4.0, 0.0], [4.0, 2.0], [0.0, 2.0], [1.0, 1.0]];
//! let t = Triangulation::new(&points)?;
//! let scene = Scene::delaunay(&t);
//! assert_eq!(scene.layers.len(), 4); // hull fill, edges, hull outline, points
//! let (width, height) = scene.image_size(Some(400), None);
//! assert_eq!(width, 400);
//! assert!(height < width); // the aspect ratio follows the data
//! # Ok(())
//! # }
//! ```

mod curves;
#[cfg(feature = "render")]
pub mod png;
mod truth;

pub use curves::{CURVE_PALETTE, CurveOverlays};

use crate::delaunay::{Triangulation, VertexId};
use crate::geometry::{BoundingBox, Point, Polygon};

/// An sRGB colour with straight (not premultiplied) alpha.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Color {
    /// Red.
    pub r: u8,
    /// Green.
    pub g: u8,
    /// Blue.
    pub b: u8,
    /// Opacity, 255 opaque.
    pub a: u8,
}

impl Color {
    /// An opaque colour.
    pub const fn rgb(r: u8, g: u8, b: u8) -> Color {
        Color { r, g, b, a: 255 }
    }

    /// A colour with opacity `a`.
    pub const fn rgba(r: u8, g: u8, b: u8, a: u8) -> Color {
        Color { r, g, b, a }
    }

    /// White.
    pub const WHITE: Color = Color::rgb(255, 255, 255);

    /// `#rrggbb`, for SVG.
    ///
    /// ```
    /// assert_eq!(outliner::render::Color::rgb(255, 128, 0).hex(), "#ff8000");
    /// ```
    pub fn hex(&self) -> String {
        format!("#{:02x}{:02x}{:02x}", self.r, self.g, self.b)
    }

    /// The opacity as a fraction in `[0, 1]`.
    pub fn opacity(&self) -> f64 {
        f64::from(self.a) / 255.0
    }
}

/// How a layer is painted. Widths and radii are in pixels of the output image.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Style {
    /// Fill of polygons and points; `None` leaves them unfilled.
    pub fill: Option<Color>,
    /// Stroke of segments, polylines and polygon outlines; `None` for no stroke.
    pub stroke: Option<Color>,
    /// Stroke width in pixels.
    pub stroke_width: f64,
    /// Radius of a point's dot in pixels.
    pub point_radius: f64,
}

impl Style {
    /// Light filled cells or shapes with a thin darker outline.
    pub const SHAPE: Style = Style {
        fill: Some(Color::rgb(0xdb, 0xe9, 0xf6)),
        stroke: Some(Color::rgb(0x7b, 0x9c, 0xc0)),
        stroke_width: 0.8,
        point_radius: 0.0,
    };
    /// Thin grey edges.
    pub const EDGES: Style = Style {
        fill: None,
        stroke: Some(Color::rgba(0x60, 0x60, 0x60, 0xb0)),
        stroke_width: 0.6,
        point_radius: 0.0,
    };
    /// The convex hull: an orange outline.
    pub const HULL: Style = Style {
        fill: None,
        stroke: Some(Color::rgb(0xe0, 0x6c, 0x00)),
        stroke_width: 2.0,
        point_radius: 0.0,
    };
    /// Dark points.
    pub const POINTS: Style = Style {
        fill: Some(Color::rgb(0x1a, 0x1a, 0x2e)),
        stroke: None,
        stroke_width: 0.0,
        point_radius: 2.5,
    };

    /// The same style with another fill.
    pub fn with_fill(mut self, fill: Option<Color>) -> Style {
        self.fill = fill;
        self
    }

    /// The same style with another stroke colour and width.
    pub fn with_stroke(mut self, stroke: Option<Color>, width: f64) -> Style {
        self.stroke = stroke;
        self.stroke_width = width;
        self
    }

    /// The same style with another point radius.
    pub fn with_point_radius(mut self, radius: f64) -> Style {
        self.point_radius = radius;
        self
    }
}

/// A chain of vertices, closed (a ring) or open.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Polyline {
    /// The vertices in order.
    pub points: Vec<Point>,
    /// Whether the last vertex joins the first.
    pub closed: bool,
}

/// What a layer holds.
#[derive(Debug, Clone, PartialEq)]
pub enum Shapes {
    /// Dots, drawn with the style's fill and point radius.
    Points(Vec<Point>),
    /// Line segments, drawn with the style's stroke.
    Segments(Vec<[Point; 2]>),
    /// Polygons with holes, disjoint from each other, each filled by the even-odd rule,
    /// then outlined.
    Polygons(Vec<Polygon>),
    /// Open or closed chains, stroked.
    Polylines(Vec<Polyline>),
}

/// One layer of a scene: shapes of one kind and how to paint them.
#[derive(Debug, Clone, PartialEq)]
pub struct Layer {
    /// A short name (used as the SVG group id).
    pub name: String,
    /// The shapes.
    pub shapes: Shapes,
    /// How to paint them.
    pub style: Style,
}

/// A drawing: layers painted in order over a background, fitted to a view box.
#[derive(Debug, Clone, PartialEq)]
pub struct Scene {
    /// The region of the plane to show, in data coordinates; `None` for the bounds of all
    /// shapes, padded by [`Scene::PADDING`].
    pub view: Option<BoundingBox>,
    /// The background colour.
    pub background: Color,
    /// The layers, bottom first.
    pub layers: Vec<Layer>,
}

impl Default for Scene {
    fn default() -> Scene {
        Scene::new()
    }
}

/// The default PNG width in pixels.
pub const DEFAULT_WIDTH: u32 = 1024;

/// The largest width or height accepted by [`Scene::image_size`].
pub const MAX_SIZE: u32 = 16384;

impl Scene {
    /// The padding around the data, as a fraction of the data's larger side.
    pub const PADDING: f64 = 0.03;

    /// An empty scene on a white background.
    pub fn new() -> Scene {
        Scene {
            view: None,
            background: Color::WHITE,
            layers: Vec::new(),
        }
    }

    /// Adds a layer on top.
    pub fn push(&mut self, name: &str, shapes: Shapes, style: Style) -> &mut Scene {
        self.layers.push(Layer {
            name: name.to_owned(),
            shapes,
            style,
        });
        self
    }

    /// The view box for `points`: their bounds padded by [`Scene::PADDING`] of the larger
    /// side (a box a thousandth of their magnitude, at least 10⁻³, around a single point),
    /// less where the finite doubles end.
    ///
    /// ```
    /// use outliner::render::Scene;
    /// let b = Scene::padded_bounds(&[[-1.7e308, 0.0], [1.7e308, 1.0]]).unwrap();
    /// assert!(b.min[0] < -1.7e308 && b.max[0] > 1.7e308); // padded,
    /// assert!(b.min[0].is_finite() && b.max[0].is_finite()); // not infinite
    /// ```
    pub fn padded_bounds(points: &[Point]) -> Option<BoundingBox> {
        let b = BoundingBox::of(points)?;
        let [w, h] = half_size(&b);
        let half_extent = w.max(h);
        let largest = [b.min, b.max]
            .iter()
            .flatten()
            .fold(0.0f64, |m, v| m.max(v.abs()));
        let pad = if half_extent > 0.0 {
            half_extent * (2.0 * Self::PADDING)
        } else {
            largest.max(1.0) * (1e-3 * Self::PADDING)
        };
        // The same on every side, as much as the doubles have room for.
        let pad = pad.min(f64::MAX - largest);
        let within = |v: f64| v.clamp(-f64::MAX, f64::MAX);
        Some(BoundingBox {
            min: [within(b.min[0] - pad), within(b.min[1] - pad)],
            max: [within(b.max[0] + pad), within(b.max[1] + pad)],
        })
    }

    /// The region shown: [`Scene::view`], or the padded bounds of every shape.
    pub fn view_box(&self) -> BoundingBox {
        if let Some(view) = self.view {
            return view;
        }
        let mut all = Vec::new();
        for layer in &self.layers {
            match &layer.shapes {
                Shapes::Points(p) => all.extend_from_slice(p),
                Shapes::Segments(s) => all.extend(s.iter().flatten()),
                Shapes::Polygons(p) => all.extend(p.iter().flat_map(|p| p.exterior.iter())),
                Shapes::Polylines(p) => all.extend(p.iter().flat_map(|p| p.points.iter())),
            }
        }
        all.retain(|p| p[0].is_finite() && p[1].is_finite());
        Self::padded_bounds(&all).unwrap_or(BoundingBox {
            min: [0.0, 0.0],
            max: [1.0, 1.0],
        })
    }

    /// The image size for a requested width and height: both given are kept; one given
    /// fixes the other by the view's aspect ratio (kept within 1:4 and 4:1); neither gives
    /// [`DEFAULT_WIDTH`] wide. Each side is clamped to `1..=`[`MAX_SIZE`].
    ///
    /// ```
    /// use outliner::geometry::BoundingBox;
    /// use outliner::render::Scene;
    /// let mut scene = Scene::new();
    /// scene.view = Some(BoundingBox { min: [0.0, 0.0], max: [2.0, 1.0] });
    /// assert_eq!(scene.image_size(None, None).0, 1024);
    /// assert_eq!(scene.image_size(Some(300), Some(200)), (300, 200));
    /// let (w, h) = scene.image_size(None, Some(300));
    /// assert!(w > 500 && h == 300);
    /// ```
    pub fn image_size(&self, width: Option<u32>, height: Option<u32>) -> (u32, u32) {
        let [w, h] = half_size(&self.view_box());
        let aspect = if w > 0.0 && h > 0.0 { h / w } else { 1.0 };
        let aspect = aspect.clamp(0.25, 4.0);
        let clamp = |v: f64| (v.round() as u32).clamp(1, MAX_SIZE);
        match (width, height) {
            (Some(w), Some(h)) => (w.clamp(1, MAX_SIZE), h.clamp(1, MAX_SIZE)),
            (Some(w), None) => (w.clamp(1, MAX_SIZE), clamp(f64::from(w) * aspect)),
            (None, Some(h)) => (clamp(f64::from(h) / aspect), h.clamp(1, MAX_SIZE)),
            (None, None) => (DEFAULT_WIDTH, clamp(f64::from(DEFAULT_WIDTH) * aspect)),
        }
    }

    /// The mapping from data to pixel coordinates for an image of this size.
    pub fn fit(&self, width: u32, height: u32) -> Fit {
        Fit::new(self.view_box(), width, height)
    }

    /// The points as dark dots, sized by how many there are.
    pub fn add_points(&mut self, points: &[Point]) -> &mut Scene {
        let radius = match points.len() {
            0..=2_000 => 2.5,
            2_001..=20_000 => 1.6,
            _ => 0.8,
        };
        self.push(
            "points",
            Shapes::Points(points.to_vec()),
            Style::POINTS.with_point_radius(radius),
        )
    }

    /// Every Delaunay edge as a thin grey segment.
    pub fn add_edges(&mut self, t: &Triangulation) -> &mut Scene {
        let segments = t
            .edges()
            .map(|[a, b]| [t.point(a), t.point(b)])
            .collect::<Vec<_>>();
        let width = if segments.len() > 60_000 { 0.3 } else { 0.6 };
        self.push(
            "edges",
            Shapes::Segments(segments),
            Style::EDGES.with_stroke(Style::EDGES.stroke, width),
        )
    }

    /// The convex hull as an orange ring (an open chain for collinear input).
    pub fn add_hull(&mut self, t: &Triangulation) -> &mut Scene {
        let points = hull_points(t);
        let closed = !t.is_collinear();
        self.push(
            "hull",
            Shapes::Polylines(vec![Polyline { points, closed }]),
            Style::HULL,
        )
    }

    /// The convex hull as a light filled polygon, without outline.
    pub fn add_hull_fill(&mut self, t: &Triangulation) -> &mut Scene {
        let polygon = Polygon {
            exterior: hull_points(t),
            holes: Vec::new(),
        };
        self.push(
            "hull-fill",
            Shapes::Polygons(vec![polygon]),
            Style::SHAPE.with_stroke(None, 0.0),
        )
    }

    /// The Voronoi cells clipped to `bbox`, light filled with thin blue borders.
    pub fn add_voronoi_cells(&mut self, t: &Triangulation, bbox: BoundingBox) -> &mut Scene {
        let voronoi = t.voronoi();
        let polygons = (0..t.points().len())
            .filter(|&i| t.is_vertex(i))
            .map(|i| Polygon {
                exterior: voronoi.clipped_cell(VertexId::from_index(i), bbox),
                holes: Vec::new(),
            })
            .filter(|cell| cell.exterior.len() >= 3)
            .collect();
        let width = if t.vertex_count() > 20_000 { 0.4 } else { 0.8 };
        self.push(
            "voronoi-cells",
            Shapes::Polygons(polygons),
            Style::SHAPE.with_stroke(Some(Color::rgb(0x5a, 0x82, 0xb4)), width),
        )
    }

    /// The Delaunay triangulation: the hull lightly filled, the edges, the hull outline
    /// and the points; the view is the points' padded bounds.
    pub fn delaunay(t: &Triangulation) -> Scene {
        let mut scene = Scene::new();
        scene.view = Self::padded_bounds(t.points());
        scene
            .add_hull_fill(t)
            .add_edges(t)
            .add_hull(t)
            .add_points(t.points());
        scene
    }

    /// The Voronoi diagram: cells clipped to the view (the points' padded bounds), the
    /// Delaunay edges faintly, the points.
    pub fn voronoi(t: &Triangulation) -> Scene {
        let mut scene = Scene::new();
        scene.view = Self::padded_bounds(t.points());
        if let Some(view) = scene.view {
            scene.add_voronoi_cells(t, view);
        }
        scene.add_edges(t);
        if let Some(edges) = scene.layers.last_mut() {
            edges.style.stroke = Some(Color::rgba(0x70, 0x70, 0x70, 0x50));
        }
        scene.add_points(t.points());
        scene
    }

    /// A reconstructed region: the polygons lightly filled, then the points, then the
    /// boundary drawn over them (every ring, holes included), then `segments` (such as an
    /// α-shape's singular edges) and `marked` points (such as its isolated points) in red.
    /// The view is the points' padded bounds.
    ///
    /// ```
    /// use outliner::geometry::Polygon;
    /// use outliner::render::Scene;
    /// let points = [[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0], [4.0, 1.0]];
    /// let square = Polygon { exterior: points[..4].to_vec(), holes: vec![] };
    /// let scene = Scene::filled_shape(&points, &[square], &[], &[points[4]]);
    /// let names: Vec<&str> = scene.layers.iter().map(|l| l.name.as_str()).collect();
    /// assert_eq!(names, ["shape-fill", "points", "boundary", "singular-edges", "isolated-points"]);
    /// ```
    pub fn filled_shape(
        points: &[Point],
        polygons: &[Polygon],
        segments: &[[Point; 2]],
        marked: &[Point],
    ) -> Scene {
        let mut scene = Scene::new();
        scene.view = Self::padded_bounds(points);
        scene.push(
            "shape-fill",
            Shapes::Polygons(polygons.to_vec()),
            Style::SHAPE.with_stroke(None, 0.0),
        );
        scene.add_points(points);
        let rings = polygons
            .iter()
            .flat_map(|p| p.rings())
            .map(|ring| Polyline {
                points: ring.to_vec(),
                closed: true,
            })
            .collect();
        let width = if points.len() > 20_000 { 0.9 } else { 1.6 };
        let boundary = Color::rgb(0x1f, 0x4e, 0x8c);
        scene.push(
            "boundary",
            Shapes::Polylines(rings),
            Style::EDGES.with_stroke(Some(boundary), width),
        );
        let red = Color::rgb(0xc0, 0x39, 0x2b);
        scene.push(
            "singular-edges",
            Shapes::Segments(segments.to_vec()),
            Style::EDGES.with_stroke(Some(red), width),
        );
        let radius = scene.layers[1].style.point_radius * 1.4;
        scene.push(
            "isolated-points",
            Shapes::Points(marked.to_vec()),
            Style::POINTS.with_fill(Some(red)).with_point_radius(radius),
        );
        scene
    }

    /// The convex hull: a light filled polygon with an orange outline, the Delaunay edges
    /// faintly, the points.
    pub fn hull(t: &Triangulation) -> Scene {
        let mut scene = Scene::new();
        scene.view = Self::padded_bounds(t.points());
        scene.add_hull_fill(t).add_edges(t);
        if let Some(edges) = scene.layers.last_mut() {
            edges.style.stroke = Some(Color::rgba(0x70, 0x70, 0x70, 0x40));
        }
        scene.add_hull(t).add_points(t.points());
        scene
    }
}

fn hull_points(t: &Triangulation) -> Vec<Point> {
    t.hull().iter().map(|&v| t.point(v)).collect()
}

/// Half the width and height of `b`, which stay finite for every box of finite doubles
/// (the whole width of one from −10³⁰⁸ to 10³⁰⁸ is not).
fn half_size(b: &BoundingBox) -> [f64; 2] {
    [
        b.max[0] / 2.0 - b.min[0] / 2.0,
        b.max[1] / 2.0 - b.min[1] / 2.0,
    ]
}

/// `v` times 2^`k`, exactly unless the result leaves the doubles' range (`k` within
/// ±2200), in two steps so that each factor is a double.
fn times_power_of_two(v: f64, k: i32) -> f64 {
    let half = k / 2;
    v * 2f64.powi(half) * 2f64.powi(k - half)
}

/// The similarity that maps a view box onto an image: uniform scale, centred, with a
/// margin, y flipped so that y points up in the image.
///
/// Coordinates are first multiplied by a power of two (exact) that brings the view's
/// magnitude near 1, so that a view of any finite doubles — spreads of 10³⁰⁰ or 10⁻³⁰⁰,
/// the whole range of the doubles — is drawn the same as its scaled copy near 1.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fit {
    /// The power of two data coordinates are multiplied by before the similarity.
    shift: i32,
    /// Pixels per unit of the shifted coordinates.
    scale: f64,
    /// The view's centre, in shifted coordinates.
    center: Point,
    size: [f64; 2],
}

impl Fit {
    /// The margin on each side, as a fraction of the image's smaller side.
    pub const MARGIN: f64 = 0.025;

    /// Fits `view` into a `width` × `height` image. A view without area is widened so the
    /// mapping stays finite.
    ///
    /// ```
    /// use outliner::geometry::BoundingBox;
    /// use outliner::render::Fit;
    /// let fit = Fit::new(BoundingBox { min: [0.0, 0.0], max: [10.0, 10.0] }, 100, 100);
    /// let [x, y] = fit.map([0.0, 0.0]);
    /// assert!(x < 50.0 && y > 50.0); // the lower-left corner is drawn lower left
    /// assert_eq!(fit.map([5.0, 5.0]), [50.0, 50.0]);
    /// ```
    pub fn new(view: BoundingBox, width: u32, height: u32) -> Fit {
        let size = [f64::from(width.max(1)), f64::from(height.max(1))];
        let margin = Self::MARGIN * size[0].min(size[1]);
        let magnitude = [view.min, view.max]
            .iter()
            .flatten()
            .map(|v| v.abs())
            .filter(|v| v.is_finite())
            .fold(0.0, f64::max);
        let shift = if magnitude > 0.0 {
            -(magnitude.log2().floor() as i32)
        } else {
            0
        };
        let shifted = |p: Point| {
            [
                times_power_of_two(p[0], shift),
                times_power_of_two(p[1], shift),
            ]
        };
        let view = BoundingBox {
            min: shifted(view.min),
            max: shifted(view.max),
        };
        let [w, h] = view.size();
        let inner = [
            (size[0] - 2.0 * margin).max(1.0),
            (size[1] - 2.0 * margin).max(1.0),
        ];
        let sx = if w > 0.0 { inner[0] / w } else { f64::INFINITY };
        let sy = if h > 0.0 { inner[1] / h } else { f64::INFINITY };
        let mut scale = sx.min(sy);
        if !scale.is_finite() || scale <= 0.0 {
            scale = 1.0;
        }
        let center = [
            (view.min[0] + view.max[0]) / 2.0,
            (view.min[1] + view.max[1]) / 2.0,
        ];
        Fit {
            shift,
            scale,
            center,
            size,
        }
    }

    /// Pixel coordinates of a data point (x right, y down, origin top left); far outside
    /// the view they may be infinite.
    ///
    /// ```
    /// use outliner::geometry::BoundingBox;
    /// use outliner::render::Fit;
    /// let huge = Fit::new(BoundingBox { min: [-1e308, -1e308], max: [1e308, 1e308] }, 100, 100);
    /// assert_eq!(huge.map([0.0, 0.0]), [50.0, 50.0]);
    /// let [x, y] = huge.map([1e308, -1e308]);
    /// assert!(x > 90.0 && x <= 100.0 && y > 90.0 && y <= 100.0); // the lower right corner
    /// ```
    pub fn map(&self, p: Point) -> [f64; 2] {
        let [x, y] = [
            times_power_of_two(p[0], self.shift),
            times_power_of_two(p[1], self.shift),
        ];
        [
            self.size[0] / 2.0 + (x - self.center[0]) * self.scale,
            self.size[1] / 2.0 - (y - self.center[1]) * self.scale,
        ]
    }

    /// Pixels per data unit (infinite or zero when that is beyond the doubles, for views
    /// of extreme size).
    pub fn scale(&self) -> f64 {
        times_power_of_two(self.scale, self.shift)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fit_flips_y_and_keeps_aspect() {
        let view = BoundingBox {
            min: [10.0, 20.0],
            max: [30.0, 30.0],
        };
        let fit = Fit::new(view, 200, 100);
        let lo = fit.map(view.min);
        let hi = fit.map(view.max);
        assert!(lo[1] > hi[1] && lo[0] < hi[0]);
        let (dx, dy) = (hi[0] - lo[0], lo[1] - hi[1]);
        assert!((dx / dy - 2.0).abs() < 1e-12);
        assert!(lo[0] >= 0.0 && hi[0] <= 200.0 && hi[1] >= 0.0 && lo[1] <= 100.0);
    }

    #[test]
    fn degenerate_views_stay_finite() {
        for points in [vec![[5.0, 5.0]], vec![[0.0, 1.0], [4.0, 1.0]]] {
            let scene = {
                let mut s = Scene::new();
                s.add_points(&points);
                s
            };
            let (w, h) = scene.image_size(None, None);
            let fit = scene.fit(w, h);
            for p in points {
                let q = fit.map(p);
                assert!(q[0].is_finite() && q[1].is_finite());
                assert!((0.0..=w as f64).contains(&q[0]) && (0.0..=h as f64).contains(&q[1]));
            }
        }
    }
}
