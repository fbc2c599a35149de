//! One entry point for every curve method, and the automatic choice among them.
//!
//! [`reconstruct`] runs a named [`Method`]; [`Method::Auto`] measures the input and picks
//! one, and the result says which ran and why ([`CurveResult::reason`]).

use super::crust::{CrustError, CurveReconstruction, crust};
use super::fit::fit;
use super::hnn_crust::hnn_crust_with;
use super::links::longer;
use super::nn_crust::{NeighbourOptions, nn_crust_with};
use super::strokes::{StrokeOptions, strokes};
use crate::delaunay::{Triangulation, VertexId};
use crate::geometry::Point;
use crate::geometry::scale::Scale;

/// A curve reconstruction method.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Method {
    /// [`crust`] (Amenta, Bern & Eppstein).
    Crust,
    /// [`nn_crust`](super::nn_crust::nn_crust) (Dey & Kumar).
    NnCrust,
    /// [`hnn_crust`](super::hnn_crust::hnn_crust) (Ohrhallinger, Mitchell & Wimmer).
    HnnCrust,
    /// [`strokes`]: open curves, corners, T-junctions.
    Strokes,
    /// [`fit`]: noisy samples, thick bands; leaves points out.
    Fit,
    /// The choice by measurement (see [`reconstruct`]).
    Auto,
}

impl Method {
    /// Every method, [`Method::Auto`] last.
    pub const ALL: [Method; 6] = [
        Method::Crust,
        Method::NnCrust,
        Method::HnnCrust,
        Method::Strokes,
        Method::Fit,
        Method::Auto,
    ];

    /// The method's name on the command line and in JSON.
    ///
    /// ```
    /// use outliner::reconstruct::curve::Method;
    /// assert_eq!(Method::HnnCrust.name(), "hnn-crust");
    /// assert_eq!(Method::from_name("strokes"), Some(Method::Strokes));
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            Method::Crust => "crust",
            Method::NnCrust => "nn-crust",
            Method::HnnCrust => "hnn-crust",
            Method::Strokes => "strokes",
            Method::Fit => "fit",
            Method::Auto => "auto",
        }
    }

    /// The method called `name`.
    pub fn from_name(name: &str) -> Option<Method> {
        Method::ALL.into_iter().find(|m| m.name() == name)
    }
}

/// A curve reconstruction with an account of how it was made.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct CurveResult {
    /// The edges and curves (input indices).
    pub reconstruction: CurveReconstruction,
    /// The method that ran (never `auto`).
    pub method: &'static str,
    /// Why it ran: the measurements behind an automatic choice, or "requested".
    pub reason: String,
    /// Input points left out because a curve vertex next to them stands for them (noise),
    /// sorted.
    pub noise: Vec<VertexId>,
    /// Input points on no curve for any other reason (outliers; for the methods that keep
    /// every point, the points they left unconnected), sorted.
    pub outliers: Vec<VertexId>,
    /// Denoised positions of the curve vertices, for methods that move points:
    /// `(vertex, position)`, sorted by vertex.
    pub denoised: Vec<(VertexId, Point)>,
}

/// Runs `method` on the samples of `t`.
///
/// # Errors
/// [`CrustError`] from the crust's second triangulation (more points than a triangulation
/// can index).
///
/// # Example
/// ```
/// use outliner::delaunay::Triangulation;
/// use outliner::reconstruct::curve::{Method, reconstruct};
/// # fn main() -> Result<(), Box<dyn std::error::Error>> {
/// let points: Vec<[f64; 2]> = (0..30)
///     .map(|i| (i as f64 * std::f64::consts::TAU / 30.0).sin_cos())
///     .map(|(s, c)| [c, s])
///     .collect();
/// let r = reconstruct(&Triangulation::new(&points)?, Method::Auto)?;
/// assert_eq!(r.reconstruction.edges.len(), 30);
/// assert!(!r.reason.is_empty());
/// # Ok(())
/// # }
/// ```
pub fn reconstruct(t: &Triangulation, method: Method) -> Result<CurveResult, CrustError> {
    reconstruct_with(t, method, &NeighbourOptions::default())
}

/// Runs `method` on the samples of `t`, [`Method::NnCrust`] and [`Method::HnnCrust`] with
/// `options` ([`nn_crust_with`], [`hnn_crust_with`]); the other methods do not read them.
///
/// # Errors
/// As [`reconstruct`].
///
/// # Example
/// ```
/// use outliner::delaunay::Triangulation;
/// use outliner::reconstruct::curve::{Method, reconstruct, reconstruct_with};
/// use outliner::reconstruct::nn_crust::NeighbourOptions;
/// # fn main() -> Result<(), Box<dyn std::error::Error>> {
/// // A U: two arms 0.6 apart, sampled 0.1 apart; Dey and Kumar close its opening.
/// let mut points: Vec<[f64; 2]> = (0..=10).map(|i| [0.0, i as f64 * 0.1]).collect();
/// points.extend((1..6).map(|i| [i as f64 * 0.1, 0.0]));
/// points.extend((0..=10).map(|i| [0.6, i as f64 * 0.1]));
/// let t = Triangulation::new(&points)?;
/// assert_eq!(reconstruct(&t, Method::NnCrust)?.reconstruction.edges.len(), 27);
/// let options = NeighbourOptions::default().with_open_ends(true);
/// let r = reconstruct_with(&t, Method::NnCrust, &options)?;
/// assert_eq!(r.reconstruction.edges.len(), 26);
/// # Ok(())
/// # }
/// ```
pub fn reconstruct_with(
    t: &Triangulation,
    method: Method,
    options: &NeighbourOptions,
) -> Result<CurveResult, CrustError> {
    let plain = |reconstruction: CurveReconstruction, method: Method| CurveResult {
        reconstruction,
        method: method.name(),
        reason: "requested".into(),
        ..CurveResult::default()
    };
    let mut result = match method {
        Method::Crust => plain(crust(t)?, method),
        Method::NnCrust => plain(nn_crust_with(t, options), method),
        Method::HnnCrust => plain(hnn_crust_with(t, options), method),
        Method::Strokes => plain(strokes(t, &StrokeOptions::default()), method),
        Method::Fit => fitted(t)?,
        Method::Auto => auto(t)?,
    };
    if result.noise.is_empty() && result.outliers.is_empty() {
        result.outliers = unused(t, &result.reconstruction);
    }
    Ok(result)
}

/// Above this share of zigzag vertices along the strokes through them, samples count as
/// noisy (see the automatic choice, [`Method::Auto`]).
pub const NOISY: f64 = 0.2;

/// Fitting needs at least this many nearest-neighbour spacings across the bounding box's
/// diagonal; sparser samples are joined as they are.
pub const DENSE: f64 = 50.0;

/// The automatic choice.
///
/// 1. The clean candidates, [`crust`] and [`strokes`], are both run, and the one with
///    fewer [`defects`] (open ends, unconnected samples, branch vertices at half weight)
///    is kept; on a tie, the crust (exact on clean ε-samples within its bound, and
///    beyond it in practice). Strokes win where the crust breaks a curve: sharp corners,
///    pixel staircases, sparse polygons, T-junctions.
/// 2. When the samples are noisy (more than [`NOISY`] of the vertices of the strokes
///    through them zigzag: turn against both their neighbours), dense enough to fit
///    ([`DENSE`]) and the kept candidate has a defect, [`fit`] runs instead (a clean
///    candidate is kept: a pixel staircase zigzags, yet strokes recover it exactly).
fn auto(t: &Triangulation) -> Result<CurveResult, CrustError> {
    let density = density(t);
    let crusted = crust(t)?;
    let joined = strokes(t, &StrokeOptions::default());
    let (crust_defects, stroke_defects) = (defects(t, &crusted), defects(t, &joined));
    let noise = zigzag(t, &joined);
    let (best, method, defects) = if stroke_defects < crust_defects {
        (joined, Method::Strokes, stroke_defects)
    } else {
        (crusted, Method::Crust, crust_defects)
    };
    let broken = defects > 0;
    let signals = format!(
        "zigzag {noise:.2} (noisy above {NOISY}), {density:.0} spacings across (fit \
         needs {DENSE}); defects (open ends + unconnected + branch vertices / 2): crust \
         {}, strokes {}",
        crust_defects as f64 / 2.0,
        stroke_defects as f64 / 2.0,
    );
    if noise > NOISY && density >= DENSE && broken {
        let mut r = fitted(t)?;
        r.reason = format!("{signals}: noisy and broken, fitted");
        Ok(r)
    } else {
        Ok(CurveResult {
            reconstruction: best,
            method: method.name(),
            reason: format!("{signals}: fewest defects, joined as sampled"),
            ..CurveResult::default()
        })
    }
}

/// Twice the defects of `r` as a curve reconstruction of the samples of `t`: each open
/// end and each sample on no edge counts 2, each branch vertex 1 (a T-junction joins one
/// end into the middle of a stroke: a junction is better than the end it removes, worse
/// than a closed curve), and each [`bridge`] 5 (worse than the two ends it hides).
fn defects(t: &Triangulation, r: &CurveReconstruction) -> usize {
    let mut around: Vec<Vec<VertexId>> = vec![Vec::new(); t.points().len()];
    for &[a, b] in &r.edges {
        around[a.index()].push(b);
        around[b.index()].push(a);
    }
    let ends_and_alone = (0..around.len())
        .filter(|&i| t.is_vertex(i) && around[i].len() < 2)
        .count();
    let bridges = r.edges.iter().filter(|e| bridge(t, &around, **e)).count();
    2 * ends_and_alone + r.curves.branch_vertices.len() + 5 * bridges
}

/// Whether the edge `ab` is a bridge: more than [`StrokeOptions::gap`] (the default)
/// times as long as every other edge at `a` and at `b`, with at least one other edge at
/// each. Such an edge joins two stroke ends across a gap (the closing edge the crust can
/// add to an open arc), not neighbours along a curve.
fn bridge(t: &Triangulation, around: &[Vec<VertexId>], [a, b]: [VertexId; 2]) -> bool {
    let gap = StrokeOptions::default().gap;
    [(a, b), (b, a)].iter().all(|&(p, q)| {
        let mut others = around[p.index()].iter().filter(|&&o| o != q).peekable();
        others.peek().is_some() && others.all(|&o| longer(t, [a, b], gap, [p, o]))
    })
}

/// The share of the interior vertices of the curves of `r` where the curve zigzags: it
/// turns one way there and the other way at both its neighbours along the curve (turns
/// decided by the exact [`orientation`](crate::geometry::orientation); straight runs
/// turn neither way). Near 0 on clean samples of smooth curves and polygons, whatever
/// their density (a clean curve changes its turning only at inflections); a third or more
/// where the noise across the curve exceeds its curvature over a sample spacing, and on
/// pixel staircases.
fn zigzag(t: &Triangulation, r: &CurveReconstruction) -> f64 {
    use crate::geometry::{Orientation, orientation};
    let (mut inner, mut zigzags) = (0usize, 0usize);
    for c in &r.curves.curves {
        let k = c.vertices.len();
        if k < 3 {
            continue;
        }
        let at = |j: usize| t.point(c.vertices[j % k]);
        let turns: Vec<i8> = (0..k)
            .map(|i| match orientation(at(i + k - 1), at(i), at(i + 1)) {
                Orientation::CounterClockwise => 1,
                Orientation::Clockwise => -1,
                Orientation::Collinear => 0,
            })
            .collect();
        let range = if c.closed { 0..k } else { 1..k - 1 };
        for i in range {
            inner += 1;
            let (before, after) = (turns[(i + k - 1) % k], turns[(i + 1) % k]);
            let near_end = !c.closed && (i == 1 || i == k - 2);
            if !near_end && turns[i] != 0 && before == -turns[i] && after == -turns[i] {
                zigzags += 1;
            }
        }
    }
    if inner == 0 {
        0.0
    } else {
        zigzags as f64 / inner as f64
    }
}

/// The bounding box diagonal over the median nearest-neighbour distance (of the points
/// divided by their [`Scale`], so that subnormal spacings keep their precision).
fn density(t: &Triangulation) -> f64 {
    let scale = Scale::of(t.points());
    let points = scale.points_to_unit(t.points());
    let Some(frame) = crate::geometry::BoundingBox::of(&points) else {
        return 0.0;
    };
    let mut spacing = vec![f64::INFINITY; t.points().len()];
    for [a, b] in t.edges() {
        let (p, q) = (points[a.index()], points[b.index()]);
        let d = (p[0] - q[0]).hypot(p[1] - q[1]);
        for v in [a, b] {
            spacing[v.index()] = spacing[v.index()].min(d);
        }
    }
    let mut finite: Vec<f64> = spacing.into_iter().filter(|d| d.is_finite()).collect();
    if finite.is_empty() {
        return 0.0;
    }
    let mid = finite.len() / 2;
    let median = *finite.select_nth_unstable_by(mid, f64::total_cmp).1;
    let [w, h] = frame.size();
    w.hypot(h) / median.max(f64::MIN_POSITIVE)
}

/// The [`fit`] of `t` as a result.
fn fitted(t: &Triangulation) -> Result<CurveResult, CrustError> {
    let f = fit(t).map_err(CrustError::Triangulation)?;
    Ok(CurveResult {
        reconstruction: f.reconstruction,
        method: Method::Fit.name(),
        reason: "requested".into(),
        noise: f.noise,
        outliers: f.outliers,
        denoised: f.positions,
    })
}

/// The vertices of `t` on no edge of `r`.
fn unused(t: &Triangulation, r: &CurveReconstruction) -> Vec<VertexId> {
    let mut on = vec![false; t.points().len()];
    for v in r.edges.iter().flatten() {
        on[v.index()] = true;
    }
    (0..on.len())
        .filter(|&i| t.is_vertex(i) && !on[i])
        .map(VertexId::from_index)
        .collect()
}
