//! Curves made of pieces (segments, cubic Béziers, analytic polar curves, spirals, sine
//! waves), parametrized by arc length through a dense table, so that samples lie exactly
//! on the curve.

use crate::geometry::Point;
use serde::Serialize;
use std::f64::consts::TAU;

/// One piece of a curve, parametrized over `t ∈ [0, 1]`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub enum Piece {
    /// A straight segment.
    Line([Point; 2]),
    /// A cubic Bézier curve with its four control points.
    Cubic([Point; 4]),
    /// A polar curve `r(θ) = radius · (1 + Σ aₖ cos kθ + bₖ sin kθ)` for θ from `from` to
    /// `to`, stretched by `scale` along x and y: circles, ellipses, roses, Fourier blobs
    /// and their arcs.
    Polar {
        /// The centre.
        center: Point,
        /// The base radius.
        radius: f64,
        /// Stretch along x and y (an ellipse is a circle with `scale = [a, b]`).
        scale: [f64; 2],
        /// `(k, aₖ, bₖ)` harmonics.
        harmonics: Vec<(u32, f64, f64)>,
        /// Start angle.
        from: f64,
        /// End angle.
        to: f64,
    },
    /// An Archimedean spiral `r = a + bθ` for θ from `from` to `to`.
    Spiral {
        /// The centre.
        center: Point,
        /// Radius at θ = 0.
        a: f64,
        /// Growth per radian.
        b: f64,
        /// Start angle.
        from: f64,
        /// End angle.
        to: f64,
    },
    /// `y = amplitude · sin(2π · periods · x / length)` for x from 0 to `length`, shifted
    /// to `origin`.
    Sine {
        /// Where x = 0 is.
        origin: Point,
        /// Horizontal extent.
        length: f64,
        /// Amplitude.
        amplitude: f64,
        /// Number of periods.
        periods: f64,
    },
}

impl Piece {
    /// The point at parameter `t ∈ [0, 1]`.
    pub fn at(&self, t: f64) -> Point {
        match self {
            Piece::Line([a, b]) => [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])],
            Piece::Cubic([p0, p1, p2, p3]) => {
                let u = 1.0 - t;
                let (w0, w1, w2, w3) = (u * u * u, 3.0 * u * u * t, 3.0 * u * t * t, t * t * t);
                [
                    w0 * p0[0] + w1 * p1[0] + w2 * p2[0] + w3 * p3[0],
                    w0 * p0[1] + w1 * p1[1] + w2 * p2[1] + w3 * p3[1],
                ]
            }
            Piece::Polar {
                center,
                radius,
                scale,
                harmonics,
                from,
                to,
            } => {
                let theta = from + t * (to - from);
                let wobble: f64 = harmonics
                    .iter()
                    .map(|&(k, a, b)| {
                        a * (f64::from(k) * theta).cos() + b * (f64::from(k) * theta).sin()
                    })
                    .sum();
                let r = radius * (1.0 + wobble);
                [
                    center[0] + scale[0] * r * theta.cos(),
                    center[1] + scale[1] * r * theta.sin(),
                ]
            }
            Piece::Spiral {
                center,
                a,
                b,
                from,
                to,
            } => {
                let theta = from + t * (to - from);
                let r = a + b * theta;
                [center[0] + r * theta.cos(), center[1] + r * theta.sin()]
            }
            Piece::Sine {
                origin,
                length,
                amplitude,
                periods,
            } => {
                let x = t * length;
                [
                    origin[0] + x,
                    origin[1] + amplitude * (TAU * periods * x / length).sin(),
                ]
            }
        }
    }

    /// How finely the dense table divides this piece.
    fn steps(&self) -> usize {
        match self {
            Piece::Line(_) => 64,
            Piece::Cubic(_) => 256,
            Piece::Polar {
                harmonics,
                from,
                to,
                ..
            } => {
                let turns = ((to - from).abs() / TAU).max(0.05);
                let wiggle = harmonics.iter().map(|h| h.0).max().unwrap_or(1).max(1) as f64;
                (8192.0 * turns * wiggle.sqrt()).ceil() as usize
            }
            Piece::Spiral { from, to, .. } => {
                (8192.0 * ((to - from).abs() / TAU).max(0.05)).ceil() as usize
            }
            Piece::Sine { periods, .. } => (4096.0 * periods.max(1.0)).ceil() as usize,
        }
    }
}

/// A curve: pieces joined end to end, closed or open.
#[derive(Debug, Clone)]
pub struct Curve {
    pieces: Vec<Piece>,
    closed: bool,
    /// Whether the curve is smooth (no corners, tangent-continuous where pieces meet), so
    /// that its local feature size is positive everywhere.
    smooth: bool,
    table: Vec<Span>,
    length: f64,
}

/// An interval of the dense table: from parameter `t0` to `t1` of one piece, starting at
/// arc length `s0`.
#[derive(Debug, Clone, Copy)]
struct Span {
    piece: u32,
    t0: f64,
    t1: f64,
    s0: f64,
}

/// A position on a curve: the point and its unit normal (to the left of the direction of
/// travel).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CurvePoint {
    /// The point on the curve.
    pub point: Point,
    /// The unit normal there.
    pub normal: Point,
}

impl Curve {
    /// A curve from its pieces. `smooth` declares that it has no corners.
    ///
    /// # Example
    /// ```
    /// use outliner::synth::curve::{Curve, Piece};
    /// let square = Curve::new(
    ///     vec![
    ///         Piece::Line([[0.0, 0.0], [1.0, 0.0]]),
    ///         Piece::Line([[1.0, 0.0], [1.0, 1.0]]),
    ///         Piece::Line([[1.0, 1.0], [0.0, 1.0]]),
    ///         Piece::Line([[0.0, 1.0], [0.0, 0.0]]),
    ///     ],
    ///     true,
    ///     false,
    /// );
    /// assert!((square.length() - 4.0).abs() < 1e-12);
    /// let p = square.at_length(1.5).point;
    /// assert!((p[0] - 1.0).abs() < 1e-12 && (p[1] - 0.5).abs() < 1e-12);
    /// ```
    pub fn new(pieces: Vec<Piece>, closed: bool, smooth: bool) -> Curve {
        let mut table = Vec::new();
        let mut s = 0.0;
        for (k, piece) in pieces.iter().enumerate() {
            let steps = piece.steps();
            let mut previous = piece.at(0.0);
            for i in 0..steps {
                let (t0, t1) = (i as f64 / steps as f64, (i + 1) as f64 / steps as f64);
                let next = piece.at(t1);
                table.push(Span {
                    piece: k as u32,
                    t0,
                    t1,
                    s0: s,
                });
                s += (next[0] - previous[0]).hypot(next[1] - previous[1]);
                previous = next;
            }
        }
        Curve {
            pieces,
            closed,
            smooth,
            table,
            length: s,
        }
    }

    /// Whether the curve is closed.
    pub fn is_closed(&self) -> bool {
        self.closed
    }

    /// Whether the curve was declared smooth.
    pub fn is_smooth(&self) -> bool {
        self.smooth
    }

    /// The pieces.
    pub fn pieces(&self) -> &[Piece] {
        &self.pieces
    }

    /// The arc length (of the dense table, which converges to the true length).
    pub fn length(&self) -> f64 {
        self.length
    }

    /// The point and normal at arc length `s` (wrapped for closed curves, clamped for open
    /// ones). The point lies exactly on the curve's pieces.
    pub fn at_length(&self, s: f64) -> CurvePoint {
        let s = if self.closed {
            s.rem_euclid(self.length)
        } else {
            s.clamp(0.0, self.length)
        };
        let k = self
            .table
            .partition_point(|span| span.s0 <= s)
            .saturating_sub(1);
        let span = self.table[k];
        let s1 = self.table.get(k + 1).map_or(self.length, |next| next.s0);
        let f = if s1 > span.s0 {
            ((s - span.s0) / (s1 - span.s0)).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let t = span.t0 + f * (span.t1 - span.t0);
        let piece = &self.pieces[span.piece as usize];
        let point = piece.at(t);
        let dt = (span.t1 - span.t0) * 0.25;
        let (a, b) = (piece.at((t - dt).max(0.0)), piece.at((t + dt).min(1.0)));
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        let norm = dx.hypot(dy);
        let normal = if norm > 0.0 {
            [-dy / norm, dx / norm]
        } else {
            [0.0, 0.0]
        };
        CurvePoint { point, normal }
    }

    /// The dense table's points: the curve as a fine polyline (for measuring).
    pub fn dense(&self) -> Vec<Point> {
        let mut points: Vec<Point> = self
            .table
            .iter()
            .map(|span| self.pieces[span.piece as usize].at(span.t0))
            .collect();
        if let (false, Some(last)) = (self.closed, self.pieces.last()) {
            points.push(last.at(1.0));
        }
        points
    }

    /// The curve as a polyline for regions and bounds: a straight piece by its start alone
    /// (the dense table's points along it add nothing but edges), every other piece by its
    /// dense table's points. The same outline as [`dense`](Self::dense), with fewer vertices.
    ///
    /// ```
    /// use outliner::synth::curve::{Curve, Piece};
    /// let square = Curve::new(
    ///     vec![
    ///         Piece::Line([[0.0, 0.0], [1.0, 0.0]]),
    ///         Piece::Line([[1.0, 0.0], [1.0, 1.0]]),
    ///         Piece::Line([[1.0, 1.0], [0.0, 0.0]]),
    ///     ],
    ///     true,
    ///     false,
    /// );
    /// assert_eq!(square.outline(), [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0]]);
    /// assert_eq!(square.dense().len(), 3 * 64);
    /// ```
    pub fn outline(&self) -> Vec<Point> {
        let mut points: Vec<Point> = self
            .table
            .iter()
            .filter_map(|span| match &self.pieces[span.piece as usize] {
                Piece::Line([a, _]) => (span.t0 == 0.0).then_some(*a),
                piece => Some(piece.at(span.t0)),
            })
            .collect();
        if let (false, Some(last)) = (self.closed, self.pieces.last()) {
            points.push(last.at(1.0));
        }
        points
    }

    /// The arc length at each point of [`dense`](Self::dense).
    pub fn dense_lengths(&self) -> Vec<f64> {
        let mut lengths: Vec<f64> = self.table.iter().map(|span| span.s0).collect();
        if !self.closed {
            lengths.push(self.length);
        }
        lengths
    }
}
