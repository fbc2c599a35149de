//! The catalogue of synthetic shapes: smooth closed curves, open curves, curves with
//! corners, and regions with holes, each with its exact geometry.

use super::curve::{Curve, Piece};
use super::region::EvenOdd;
use crate::geometry::{BoundingBox, Point};
use std::f64::consts::{PI, TAU};

/// A named set of curves. Where every curve is closed, they also bound a region (even–odd
/// rule: a curve inside another is a hole).
#[derive(Debug, Clone)]
pub struct Shape {
    name: String,
    curves: Vec<Curve>,
}

/// What a catalogue shape is for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ShapeKind {
    /// Smooth closed curves: the crust and NN-crust guarantees apply.
    SmoothClosed,
    /// Open curves.
    Open,
    /// Closed curves with sharp corners.
    Corners,
}

/// A catalogue entry.
#[derive(Debug, Clone, Copy)]
pub struct ShapeInfo {
    /// The name `shape()` takes.
    pub name: &'static str,
    /// What it is for.
    pub kind: ShapeKind,
    /// One line on what it looks like.
    pub description: &'static str,
}

impl Shape {
    /// A shape from its curves.
    pub fn new(name: impl Into<String>, curves: Vec<Curve>) -> Shape {
        Shape {
            name: name.into(),
            curves,
        }
    }

    /// The name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The curves.
    pub fn curves(&self) -> &[Curve] {
        &self.curves
    }

    /// Whether every curve is smooth.
    pub fn is_smooth(&self) -> bool {
        self.curves.iter().all(Curve::is_smooth)
    }

    /// The region the curves bound, when they are all closed.
    ///
    /// # Example
    /// ```
    /// let annulus = outliner::synth::shapes::shape("annulus").unwrap();
    /// let region = annulus.region().unwrap();
    /// let area = std::f64::consts::PI * (1.0 - 0.55f64.powi(2));
    /// assert!((region.area() - area).abs() < 1e-5);
    /// assert!(!region.contains([0.0, 0.0]) && region.contains([0.8, 0.0]));
    /// ```
    pub fn region(&self) -> Option<EvenOdd> {
        if self.curves.is_empty() || !self.curves.iter().all(Curve::is_closed) {
            return None;
        }
        Some(EvenOdd::new(
            self.curves.iter().map(Curve::outline).collect(),
        ))
    }

    /// The bounding box of the curves.
    pub fn bbox(&self) -> BoundingBox {
        let outline: Vec<Point> = self.curves.iter().flat_map(Curve::outline).collect();
        BoundingBox::of(&outline).unwrap_or(BoundingBox {
            min: [0.0, 0.0],
            max: [0.0, 0.0],
        })
    }
}

const CATALOGUE: &[ShapeInfo] = &[
    ShapeInfo {
        name: "circle",
        kind: ShapeKind::SmoothClosed,
        description: "unit circle; its region is the disk",
    },
    ShapeInfo {
        name: "ellipse",
        kind: ShapeKind::SmoothClosed,
        description: "ellipse with axes 1 and 0.25 (aspect 1:4)",
    },
    ShapeInfo {
        name: "rose",
        kind: ShapeKind::SmoothClosed,
        description: "flower r = 1 + 0.35 cos 5θ",
    },
    ShapeInfo {
        name: "blob",
        kind: ShapeKind::SmoothClosed,
        description: "Fourier blob r = 1 + 0.15 cos 2θ + 0.1 sin 3θ + 0.05 cos 5θ",
    },
    ShapeInfo {
        name: "three-circles",
        kind: ShapeKind::SmoothClosed,
        description: "three disjoint circles of radii 1, 0.6, 0.8",
    },
    ShapeInfo {
        name: "annulus",
        kind: ShapeKind::SmoothClosed,
        description: "two concentric circles, radii 1 and 0.55; the region is the ring",
    },
    ShapeInfo {
        name: "two-holes",
        kind: ShapeKind::SmoothClosed,
        description: "an ellipse 1.6 × 1 with two circular holes",
    },
    ShapeInfo {
        name: "two-blobs",
        kind: ShapeKind::SmoothClosed,
        description: "two separate Fourier blobs",
    },
    ShapeInfo {
        name: "arc",
        kind: ShapeKind::Open,
        description: "240° arc of the unit circle",
    },
    ShapeInfo {
        name: "spiral",
        kind: ShapeKind::Open,
        description: "Archimedean spiral r = 0.2 + 0.15θ, two turns",
    },
    ShapeInfo {
        name: "sine",
        kind: ShapeKind::Open,
        description: "sine wave, two periods over length 4, amplitude 0.5",
    },
    ShapeInfo {
        name: "square",
        kind: ShapeKind::Corners,
        description: "square of side 2",
    },
    ShapeInfo {
        name: "star",
        kind: ShapeKind::Corners,
        description: "five-pointed star, radii 1 and 0.45",
    },
    ShapeInfo {
        name: "letter",
        kind: ShapeKind::Corners,
        description: "outline of a capital E",
    },
    ShapeInfo {
        name: "l-shape",
        kind: ShapeKind::Corners,
        description: "L-shaped polygon, 2 × 2 with a 1 × 1 notch",
    },
    ShapeInfo {
        name: "dumbbell",
        kind: ShapeKind::Corners,
        description: "two unit disks joined by a neck of width 0.3",
    },
    ShapeInfo {
        name: "polygon-holes",
        kind: ShapeKind::Corners,
        description: "square of side 4 with two square holes",
    },
];

/// Every shape of the catalogue.
pub fn catalogue() -> &'static [ShapeInfo] {
    CATALOGUE
}

/// The catalogue shape called `name`.
///
/// # Example
/// ```
/// use outliner::synth::shapes;
/// let star = shapes::shape("star").unwrap();
/// assert!(!star.is_smooth());
/// assert!(shapes::shape("no-such-shape").is_none());
/// assert!(shapes::catalogue().iter().all(|info| shapes::shape(info.name).is_some()));
/// ```
pub fn shape(name: &str) -> Option<Shape> {
    let curves = match name {
        "circle" => vec![circle([0.0, 0.0], 1.0)],
        "ellipse" => vec![smooth(polar(
            [0.0, 0.0],
            1.0,
            [1.0, 0.25],
            Vec::new(),
            0.0,
            TAU,
        ))],
        "rose" => vec![smooth(full_turn([0.0, 0.0], 1.0, vec![(5, 0.35, 0.0)]))],
        "blob" => vec![blob([0.0, 0.0], 1.0)],
        "three-circles" => vec![
            circle([0.0, 0.0], 1.0),
            circle([2.6, 0.0], 0.6),
            circle([1.2, 2.0], 0.8),
        ],
        "annulus" => vec![circle([0.0, 0.0], 1.0), circle([0.0, 0.0], 0.55)],
        "two-holes" => vec![
            smooth(polar([0.0, 0.0], 1.0, [1.6, 1.0], Vec::new(), 0.0, TAU)),
            circle([-0.6, 0.0], 0.3),
            circle([0.6, 0.1], 0.35),
        ],
        "two-blobs" => vec![blob([-1.5, 0.0], 0.9), blob([1.5, 0.3], 0.7)],
        "arc" => vec![Curve::new(
            vec![polar(
                [0.0, 0.0],
                1.0,
                [1.0, 1.0],
                Vec::new(),
                0.0,
                4.0 * PI / 3.0,
            )],
            false,
            true,
        )],
        "spiral" => vec![Curve::new(
            vec![Piece::Spiral {
                center: [0.0, 0.0],
                a: 0.2,
                b: 0.15,
                from: 0.0,
                to: 2.0 * TAU,
            }],
            false,
            true,
        )],
        "sine" => vec![Curve::new(
            vec![Piece::Sine {
                origin: [0.0, 0.0],
                length: 4.0,
                amplitude: 0.5,
                periods: 2.0,
            }],
            false,
            true,
        )],
        "square" => vec![polygon(&[
            [-1.0, -1.0],
            [1.0, -1.0],
            [1.0, 1.0],
            [-1.0, 1.0],
        ])],
        "star" => vec![polygon(&star(5, 1.0, 0.45))],
        "letter" => vec![polygon(&LETTER_E)],
        "l-shape" => vec![polygon(&[
            [0.0, 0.0],
            [2.0, 0.0],
            [2.0, 1.0],
            [1.0, 1.0],
            [1.0, 2.0],
            [0.0, 2.0],
        ])],
        "dumbbell" => vec![dumbbell(1.6, 1.0, 0.15)],
        "polygon-holes" => vec![
            polygon(&[[-2.0, -2.0], [2.0, -2.0], [2.0, 2.0], [-2.0, 2.0]]),
            polygon(&[[-1.5, -1.0], [-1.5, 1.0], [-0.3, 1.0], [-0.3, -1.0]]),
            polygon(&[[0.3, -1.5], [0.3, 0.5], [1.5, 0.5], [1.5, -1.5]]),
        ],
        _ => return None,
    };
    Some(Shape::new(name, curves))
}

/// The outline of a capital E, counter-clockwise.
const LETTER_E: [Point; 12] = [
    [0.0, 0.0],
    [1.2, 0.0],
    [1.2, 0.3],
    [0.35, 0.3],
    [0.35, 0.85],
    [1.0, 0.85],
    [1.0, 1.15],
    [0.35, 1.15],
    [0.35, 1.7],
    [1.2, 1.7],
    [1.2, 2.0],
    [0.0, 2.0],
];

fn polar(
    center: Point,
    radius: f64,
    scale: [f64; 2],
    harmonics: Vec<(u32, f64, f64)>,
    from: f64,
    to: f64,
) -> Piece {
    Piece::Polar {
        center,
        radius,
        scale,
        harmonics,
        from,
        to,
    }
}

fn full_turn(center: Point, radius: f64, harmonics: Vec<(u32, f64, f64)>) -> Piece {
    polar(center, radius, [1.0, 1.0], harmonics, 0.0, TAU)
}

fn smooth(piece: Piece) -> Curve {
    Curve::new(vec![piece], true, true)
}

fn circle(center: Point, radius: f64) -> Curve {
    smooth(full_turn(center, radius, Vec::new()))
}

fn blob(center: Point, radius: f64) -> Curve {
    smooth(full_turn(
        center,
        radius,
        vec![(2, 0.15, 0.0), (3, 0.0, 0.1), (5, 0.05, 0.0)],
    ))
}

/// A closed polygon through `vertices`.
pub fn polygon(vertices: &[Point]) -> Curve {
    let pieces = vertices
        .iter()
        .zip(vertices.iter().cycle().skip(1))
        .map(|(&a, &b)| Piece::Line([a, b]))
        .collect();
    Curve::new(pieces, true, false)
}

fn star(points: usize, outer: f64, inner: f64) -> Vec<Point> {
    (0..2 * points)
        .map(|i| {
            let r = if i % 2 == 0 { outer } else { inner };
            let a = PI / 2.0 + i as f64 * PI / points as f64;
            [r * a.cos(), r * a.sin()]
        })
        .collect()
}

/// Two disks of radius `r` centred at `(±c, 0)` joined by a neck of half-width `w`,
/// counter-clockwise: bottom of the neck, right disk, top of the neck, left disk.
fn dumbbell(c: f64, r: f64, w: f64) -> Curve {
    let tilt = (w / r).asin();
    let inset = r * tilt.cos();
    let disk = |x: f64, from: f64, to: f64| polar([x, 0.0], r, [1.0, 1.0], Vec::new(), from, to);
    Curve::new(
        vec![
            Piece::Line([[-c + inset, -w], [c - inset, -w]]),
            disk(c, PI + tilt, 3.0 * PI - tilt),
            Piece::Line([[c - inset, w], [-c + inset, w]]),
            disk(-c, tilt, TAU - tilt),
        ],
        true,
        false,
    )
}
