//! Curves through noisy samples: fit each sample's neighbourhood with a line at the
//! smallest scale where it looks like a curve, project the sample onto it, join a thinned
//! subset of the projections with [`strokes`](super::strokes), then place every sample on
//! those fitted curves and join them in their order along it.
//!
//! This takes from FitConnect (Ohrhallinger & Wimmer, CGF 2018) the idea that a noisy
//! sample's neighbourhood has to grow until a fit explains it, and from moving least
//! squares the projection onto the fit. A scanned stroke (a thick band of points) fits a
//! line across its width once the neighbourhood is wider than the band, so its samples
//! project onto the centre line. Samples whose neighbourhood never looks like a curve are
//! outliers; samples whose projection lands next to a kept one are noise (represented by
//! it). Written from the papers' descriptions, not from their code.

use super::boundary::Curve;
use super::crust::CurveReconstruction;
use super::strokes::{MIN_LOOP, StrokeOptions, strokes};
use crate::delaunay::{Triangulation, TriangulationError, VertexId};
use crate::geometry::scale::Scale;
use crate::geometry::{Point, distance_order, lexicographic};
use std::collections::HashMap;

/// The first neighbourhood radius tried, in local spacings (see [`fit`]).
pub const FIRST_RADIUS: f64 = 2.0;

/// Each neighbourhood radius tried is this many times the one before.
pub const GROWTH: f64 = 1.5;

/// Neighbourhood radii tried at most (the last is about 77 local spacings).
pub const STEPS: usize = 10;

/// A neighbourhood counts as flat when it holds at least this many samples (the sample
/// itself included) and is flat ([`FLATNESS`]): a few noisy samples line up by chance.
/// Only when no such neighbourhood is found does the first flat one of half as many
/// count (a few clean samples on a tight curve, where a larger neighbourhood takes in
/// other curves).
pub const FEWEST: usize = 16;

/// A neighbourhood stops growing once it is this many times rounder than the flattest
/// one of its sample so far: noise averages out as a neighbourhood grows, curvature and
/// other curves do not.
pub const WORSE: f64 = 1.5;

/// A neighbourhood stops growing once it holds this many samples.
pub const MOST: usize = 256;

/// A neighbourhood looks like a curve when the spread across its best-fit line is at most
/// this fraction of the spread along it (the square root of the eigenvalue ratio of its
/// covariance).
pub const FLATNESS: f64 = 0.25;

/// Kept samples are at least their neighbourhood radius over this apart.
pub const THINNING: f64 = 3.0;

/// A sample is placed on the fitted curve only when its distance along the curve from
/// the last sample placed is at least this many times the sum of their distances across
/// it (the fitted curve's offsets); nearer ones could lie either side, so they are noise.
pub const ORDER_MARGIN: f64 = 1.0;

/// Two ends of the fitted skeleton that are each other's nearest are joined when they are at most
/// this many times the larger of their neighbourhood radii apart: noise thins the
/// projections unevenly (most at sharp tips), and a gap there is not a stroke end.
pub const GAP_REACH: f64 = 2.0;

/// A sample whose flattest neighbourhood is still rounder than this is an outlier.
pub const OUTLIER_FLATNESS: f64 = 0.6;

/// Curves through noisy samples, with the samples left out and the positions used.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Fit {
    /// The curves through the kept samples (input indices).
    pub reconstruction: CurveReconstruction,
    /// Each kept sample with its projected (denoised) position, sorted by vertex.
    pub positions: Vec<(VertexId, Point)>,
    /// Samples left out because a kept sample next to them stands for them, sorted.
    pub noise: Vec<VertexId>,
    /// Samples left out because no neighbourhood of theirs looks like a curve, or
    /// because they form a piece too small to be a curve, sorted.
    pub outliers: Vec<VertexId>,
    /// The median distance from a sample to its projection over the median distance to
    /// its nearest neighbour: about 0.1 or less on clean samples of smooth curves, more on
    /// noisy ones.
    pub noise_level: f64,
}

/// The noise level of the samples of `t` at the smallest scale: the median distance from
/// a sample to the principal line of its smallest neighbourhood of at least [`FEWEST`]
/// samples over the median nearest-neighbour distance (as [`Fit::noise_level`], without
/// the larger scales).
///
/// ```
/// use outliner::delaunay::Triangulation;
/// use outliner::reconstruct::fit::noise_level;
/// # fn main() -> Result<(), Box<dyn std::error::Error>> {
/// let circle = |wobble: f64| -> Vec<[f64; 2]> {
///     (0..400)
///         .map(|i| {
///             let a = i as f64 * std::f64::consts::TAU / 400.0;
///             let r = 1.0 + wobble * ((i * 7919 % 13) as f64 / 6.0 - 1.0);
///             [r * a.cos(), r * a.sin()]
///         })
///         .collect()
/// };
/// let clean = noise_level(&Triangulation::new(&circle(0.0))?);
/// let noisy = noise_level(&Triangulation::new(&circle(0.03))?);
/// assert!(clean < 0.1 && noisy > 0.3, "{clean} {noisy}");
/// # Ok(())
/// # }
/// ```
pub fn noise_level(t: &Triangulation) -> f64 {
    if let Some(unit) = at_unit_scale(t) {
        return unit.as_ref().map_or(f64::NAN, noise_level);
    }
    let mut hood = Hood::new(t);
    let (mut moved, mut spacing) = (Vec::new(), Vec::new());
    for i in (0..t.points().len()).filter(|&i| t.is_vertex(i)) {
        let p = VertexId::from_index(i);
        let local = hood.fit(p, f64::INFINITY, FEWEST / 2);
        if local.flatness.is_finite() {
            moved.push(local.moved);
        }
        spacing.push(hood.nearest[i]);
    }
    median(&mut moved) / median(&mut spacing).max(f64::MIN_POSITIVE)
}

/// One sample's fit: its projection, how far it moved, the neighbourhood radius.
#[derive(Debug, Clone, Copy)]
struct Local {
    projection: Point,
    moved: f64,
    radius: f64,
    flatness: f64,
}

/// Curves through the (noisy) samples of `t`.
///
/// 1. For each sample, the samples within [`FIRST_RADIUS`] local spacings (the median
///    nearest-neighbour distance around it), then a radius [`GROWTH`] times larger, and
///    so on, until they are at least [`FEWEST`] and their covariance is flat
///    ([`FLATNESS`]); the sample is projected onto that neighbourhood's principal line.
///    Each neighbourhood is gathered by a walk along Delaunay edges inside the disk,
///    resumed where it stopped when the radius grows, and its covariance is summed as it
///    grows: the cost per sample is about the size of its final neighbourhood (at most
///    [`MOST`] samples), so clean samples cost a few dozen steps and noisy ones more.
/// 2. Samples sorted by how far they moved (least first, ties by coordinates) are kept
///    when no kept projection lies within their neighbourhood radius over [`THINNING`].
/// 3. The kept projections are triangulated and joined by [`strokes`]; pieces of fewer
///    than [`MIN_LOOP`] samples are dropped. The chains of that skeleton are the fitted
///    curves.
/// 4. Every other sample is placed on the nearest fitted curve (within its neighbourhood
///    radius; farther ones are outliers) at the foot of its projection, and each curve's
///    samples are joined in their order along it, except that a sample nearer along the
///    curve to the last one joined than [`ORDER_MARGIN`] times their two distances across
///    it is left out as noise (its order is not known).
///
/// The curves name input indices; [`Fit::positions`] holds the denoised coordinates.
/// Every choice depends on the coordinates alone, not on the input order.
///
/// # Errors
/// A [`TriangulationError`] from the triangulation of the kept projections (not
/// expected: they are fewer than the samples).
///
/// # Example
/// ```
/// use outliner::delaunay::Triangulation;
/// use outliner::reconstruct::fit::fit;
/// # fn main() -> Result<(), Box<dyn std::error::Error>> {
/// // A circle of 400 samples, each pushed off it by up to 4% of the radius.
/// let points: Vec<[f64; 2]> = (0..400)
///     .map(|i| {
///         let a = i as f64 * std::f64::consts::TAU / 400.0;
///         let r = 1.0 + 0.04 * ((i * 7919 % 13) as f64 / 6.0 - 1.0);
///         [r * a.cos(), r * a.sin()]
///     })
///     .collect();
/// let f = fit(&Triangulation::new(&points)?)?;
/// assert_eq!(f.reconstruction.curves.curves.len(), 1);
/// assert!(f.reconstruction.curves.curves[0].closed);
/// assert!(!f.noise.is_empty());
/// # Ok(())
/// # }
/// ```
pub fn fit(t: &Triangulation) -> Result<Fit, TriangulationError> {
    let scale = Scale::of(t.points());
    if let Some(unit) = at_unit_scale(t) {
        let mut f = fit(&unit?)?;
        for (_, p) in &mut f.positions {
            *p = p.map(|x| scale.length_from_unit(x));
        }
        return Ok(f);
    }
    let n = t.points().len();
    let vertices: Vec<VertexId> = (0..n)
        .filter(|&i| t.is_vertex(i))
        .map(VertexId::from_index)
        .collect();
    if vertices.len() < MIN_LOOP as usize {
        return Ok(Fit {
            outliers: vertices,
            ..Fit::default()
        });
    }
    let mut hood = Hood::new(t);
    let locals: Vec<Option<Local>> = (0..n)
        .map(|i| {
            t.is_vertex(i)
                .then(|| hood.fit(VertexId::from_index(i), FLATNESS, FEWEST))
        })
        .collect();
    let local = |v: VertexId| locals[v.index()].expect("a vertex has a fit");
    let noise_level = {
        let mut moved: Vec<f64> = vertices.iter().map(|&v| local(v).moved).collect();
        let mut spacing: Vec<f64> = vertices.iter().map(|&v| hood.nearest[v.index()]).collect();
        median(&mut moved) / median(&mut spacing).max(f64::MIN_POSITIVE)
    };
    let (mut outliers, mut candidates): (Vec<VertexId>, Vec<VertexId>) = vertices
        .iter()
        .partition(|&&v| local(v).flatness > OUTLIER_FLATNESS);
    candidates.sort_by(|&a, &b| {
        local(a)
            .moved
            .total_cmp(&local(b).moved)
            .then_with(|| lexicographic(t.point(a), t.point(b)))
    });
    let kept = thin(
        &candidates,
        |v| local(v).projection,
        |v| local(v).radius / THINNING,
    );
    let mut noise: Vec<VertexId> = candidates
        .iter()
        .copied()
        .filter(|v| kept.binary_search(v).is_err())
        .collect();
    let positions: Vec<Point> = kept.iter().map(|&v| local(v).projection).collect();
    let sub = Triangulation::new(&positions)?;
    let joined = close_gaps(&sub, strokes(&sub, &StrokeOptions::default()), |k| {
        local(kept[k.index()]).radius
    });
    // The sub-triangulation merges projections that coincide exactly onto one: the merged
    // ones are noise too.
    for &[merged, _] in sub.duplicates() {
        noise.push(kept[merged]);
    }
    let sizes = piece_sizes(positions.len(), &joined.edges);
    let chains: Vec<Curve> = joined
        .curves
        .curves
        .iter()
        .filter(|c| sizes[c.vertices[0].index()] >= MIN_LOOP as usize)
        .map(|c| canonical(c, &positions))
        .collect();
    let mut on_skeleton = vec![false; positions.len()];
    for c in &chains {
        for &k in &c.vertices {
            on_skeleton[k.index()] = true;
        }
    }
    let mut kept_slot = vec![None; n];
    for (k, &v) in kept.iter().enumerate() {
        kept_slot[v.index()] = Some(k);
    }
    let along = Skeleton::new(&chains, &positions);
    // Every other sample near the skeleton joins the chain it lies along, at its place.
    let mut members: Vec<Vec<(f64, Point, VertexId)>> = chains
        .iter()
        .map(|c| {
            c.vertices
                .iter()
                .enumerate()
                .map(|(i, &k)| (i as f64, positions[k.index()], kept[k.index()]))
                .collect()
        })
        .collect();
    for &v in &candidates {
        if kept_slot[v.index()].is_some_and(|k| on_skeleton[k]) {
            continue;
        }
        match along.place(local(v).projection, local(v).radius) {
            Some((chain, at, position)) => members[chain].push((at, position, v)),
            None => outliers.push(v),
        }
    }
    noise.clear();
    let mut edges = Vec::new();
    let mut kept_positions = Vec::new();
    for (chain, (c, mut on)) in chains.iter().zip(members).enumerate() {
        on.sort_by(|a, b| a.0.total_cmp(&b.0).then_with(|| lexicographic(a.1, b.1)));
        // A sample whose distance along the curve from the last one kept is less than
        // their two distances across it could have been either side of it: the order
        // there is noise, so it is left out (as noise).
        let across = |v: VertexId, foot: Point| {
            let x = t.point(v);
            (x[0] - foot[0]).hypot(x[1] - foot[1])
        };
        let mut chosen: Vec<(f64, f64, Point, VertexId)> = Vec::with_capacity(on.len());
        for &(at, foot, v) in &on {
            let (arc, d) = (along.arc(chain, at), across(v, foot));
            if chosen
                .last()
                .is_none_or(|l| arc - l.0 >= ORDER_MARGIN * (l.1 + d))
            {
                chosen.push((arc, d, foot, v));
            } else {
                noise.push(v);
            }
        }
        if c.closed && chosen.len() > 2 {
            let (first, last) = (chosen[0], chosen[chosen.len() - 1]);
            if along.length(chain) - last.0 + first.0 < ORDER_MARGIN * (first.1 + last.1) {
                noise.push(last.3);
                chosen.pop();
            }
        }
        let on: Vec<(f64, Point, VertexId)> =
            chosen.into_iter().map(|(a, _, p, v)| (a, p, v)).collect();
        kept_positions.extend(on.iter().map(|&(_, p, v)| (v, p)));
        edges.extend(on.windows(2).map(|w| [w[0].2, w[1].2]));
        if c.closed && on.len() > 2 {
            edges.push([on[on.len() - 1].2, on[0].2]);
        }
    }
    outliers.sort_unstable();
    outliers.dedup();
    noise.sort_unstable();
    kept_positions.sort_unstable_by_key(|&(v, _)| v);
    kept_positions.dedup_by_key(|&mut (v, _)| v);
    Ok(Fit {
        reconstruction: CurveReconstruction::from_edges(edges),
        positions: kept_positions,
        noise,
        outliers,
        noise_level,
    })
}

/// The triangulation of `t`'s points divided by their [`Scale`], when that is not the
/// identity: the neighbourhoods' moments are sums of squared offsets, which overflow for
/// coordinates near 2⁵¹² and underflow near 2⁻⁵¹². The same mesh (the exact predicates do
/// not see a power of two), with every length divided by it.
fn at_unit_scale(t: &Triangulation) -> Option<Result<Triangulation, TriangulationError>> {
    let scale = Scale::of(t.points());
    (!scale.is_one()).then(|| Triangulation::new(&scale.points_to_unit(t.points())))
}

/// The Delaunay graph as adjacency lists, each vertex's neighbours sorted by their
/// coordinates, so that a walk over it visits samples in an order that depends on the
/// points alone (and sums over what it visits come out the same for every input order).
struct Graph {
    /// Where each vertex's neighbours start in `next` (one more entry than vertices).
    start: Vec<u32>,
    next: Vec<VertexId>,
}

impl Graph {
    fn new(t: &Triangulation) -> Graph {
        let n = t.points().len();
        let mut start = vec![0u32; n + 1];
        for [a, b] in t.edges() {
            start[a.index() + 1] += 1;
            start[b.index() + 1] += 1;
        }
        for i in 0..n {
            start[i + 1] += start[i];
        }
        let mut fill: Vec<u32> = start[..n].to_vec();
        let mut next = vec![VertexId::from_index(0); start[n] as usize];
        for [a, b] in t.edges() {
            for (p, q) in [(a, b), (b, a)] {
                next[fill[p.index()] as usize] = q;
                fill[p.index()] += 1;
            }
        }
        for i in 0..n {
            next[start[i] as usize..start[i + 1] as usize]
                .sort_unstable_by(|&a, &b| lexicographic(t.point(a), t.point(b)));
        }
        Graph { start, next }
    }

    fn around(&self, v: VertexId) -> &[VertexId] {
        &self.next[self.start[v.index()] as usize..self.start[v.index() + 1] as usize]
    }
}

/// The sums over a neighbourhood of its samples' offsets from the sample at its centre.
#[derive(Debug, Clone, Copy, Default)]
struct Moments {
    count: usize,
    x: f64,
    y: f64,
    xx: f64,
    xy: f64,
    yy: f64,
}

impl Moments {
    fn add(&mut self, [x, y]: Point) {
        self.count += 1;
        self.x += x;
        self.y += y;
        self.xx += x * x;
        self.xy += x * y;
        self.yy += y * y;
    }

    /// The principal line through the samples, for the sample at offset zero: where it
    /// projects to, how far that is, and the flatness (the square root of the small over
    /// the large eigenvalue of the covariance). `None` when the samples all coincide.
    fn fit(&self, at: Point, radius: f64) -> Option<Local> {
        let m = self.count as f64;
        let (mx, my) = (self.x / m, self.y / m);
        let (xx, xy, yy) = (
            self.xx - self.x * mx,
            self.xy - self.x * my,
            self.yy - self.y * my,
        );
        let half_trace = (xx + yy) / 2.0;
        let root = (((xx - yy) / 2.0).powi(2) + xy * xy).sqrt();
        let (large, small) = (half_trace + root, (half_trace - root).max(0.0));
        if large <= 0.0 || !large.is_finite() {
            return None;
        }
        let angle = 0.5 * (2.0 * xy).atan2(xx - yy);
        let direction = [angle.cos(), angle.sin()];
        // The sample is at offset zero, the centre at (mx, my).
        let along = -(mx * direction[0] + my * direction[1]);
        let offset = [mx + along * direction[0], my + along * direction[1]];
        Some(Local {
            projection: [at[0] + offset[0], at[1] + offset[1]],
            moved: offset[0].hypot(offset[1]),
            radius,
            flatness: (small / large).sqrt(),
        })
    }
}

/// Growing neighbourhoods of samples: the samples within a radius, gathered by a walk
/// along Delaunay edges that stays inside the disk, the radius grown by [`GROWTH`] and the
/// walk resumed where it stopped, so no sample is visited twice for one centre.
struct Hood<'a> {
    t: &'a Triangulation,
    graph: Graph,
    /// Each vertex's nearest-neighbour distance.
    nearest: Vec<f64>,
    seen: Vec<u32>,
    stamp: u32,
    /// Samples met outside the current disk, with their squared distance.
    waiting: Vec<(f64, VertexId)>,
    inside: Vec<VertexId>,
}

impl<'a> Hood<'a> {
    fn new(t: &'a Triangulation) -> Hood<'a> {
        let graph = Graph::new(t);
        let nearest = (0..t.points().len())
            .map(|i| {
                let at = t.point(VertexId::from_index(i));
                graph
                    .around(VertexId::from_index(i))
                    .iter()
                    .map(|&q| distance(at, t.point(q)))
                    .fold(f64::INFINITY, f64::min)
            })
            .collect();
        Hood {
            t,
            graph,
            nearest,
            seen: vec![0; t.points().len()],
            stamp: 0,
            waiting: Vec::new(),
            inside: Vec::new(),
        }
    }

    /// The spacing of the samples around `p`: the median nearest-neighbour distance of `p`
    /// and its Delaunay neighbours.
    fn spacing(&self, p: VertexId) -> f64 {
        let mut near: Vec<f64> = std::iter::once(p)
            .chain(self.graph.around(p).iter().copied())
            .map(|v| self.nearest[v.index()])
            .filter(|d| d.is_finite())
            .collect();
        median(&mut near)
    }

    /// The fit of `p`: its neighbourhood of radius [`FIRST_RADIUS`] local spacings, grown
    /// by [`GROWTH`] until it holds `fewest` samples and its flatness is at most `flat`.
    /// Growth also stops at [`MOST`] samples, after [`STEPS`] radii, or once a
    /// neighbourhood is [`WORSE`] than the flattest so far; then the first flat one of at
    /// least half of `fewest` samples is taken, else the flattest one.
    fn fit(&mut self, p: VertexId, flat: f64, fewest: usize) -> Local {
        let t = self.t;
        let at = t.point(p);
        self.stamp = self.stamp.wrapping_add(1);
        if self.stamp == 0 {
            self.seen.fill(0);
            self.stamp = 1;
        }
        self.seen[p.index()] = self.stamp;
        self.waiting.clear();
        self.waiting.push((0.0, p));
        let mut moments = Moments::default();
        let mut radius = FIRST_RADIUS * self.spacing(p);
        let (mut small, mut best): (Option<Local>, Option<Local>) = (None, None);
        for _ in 0..STEPS {
            let r2 = radius * radius;
            let mut i = 0;
            while i < self.waiting.len() {
                if self.waiting[i].0 <= r2 {
                    let (_, q) = self.waiting.swap_remove(i);
                    self.inside.push(q);
                } else {
                    i += 1;
                }
            }
            while let Some(q) = self.inside.pop() {
                let x = t.point(q);
                moments.add([x[0] - at[0], x[1] - at[1]]);
                for &u in self.graph.around(q) {
                    if self.seen[u.index()] != self.stamp {
                        self.seen[u.index()] = self.stamp;
                        let y = t.point(u);
                        let d2 = (y[0] - at[0]).powi(2) + (y[1] - at[1]).powi(2);
                        if d2 <= r2 {
                            self.inside.push(u);
                        } else {
                            self.waiting.push((d2, u));
                        }
                    }
                }
            }
            if moments.count >= fewest / 2
                && let Some(local) = moments.fit(at, radius)
            {
                if moments.count < fewest {
                    if local.flatness <= flat {
                        small = small.or(Some(local));
                    }
                } else if local.flatness <= flat {
                    return local;
                } else {
                    match best {
                        // Past its best scale: growing further takes in other curves.
                        Some(b) if local.flatness > WORSE * b.flatness => break,
                        Some(b) if b.flatness <= local.flatness => {}
                        _ => best = Some(local),
                    }
                }
            }
            if moments.count >= MOST || self.waiting.is_empty() {
                break;
            }
            radius *= GROWTH;
        }
        small.or(best).unwrap_or(Local {
            projection: at,
            moved: 0.0,
            radius: 0.0,
            flatness: f64::INFINITY,
        })
    }
}

/// `joined` with near ends joined (see [`GAP_REACH`]): each end of an open chain of the
/// skeleton (on the samples of `sub`) picks the nearest other end within reach (ties by
/// coordinates); ends that pick each other are joined. No direction is asked for: at a
/// sharp tip the two sides' ends meet at an acute angle.
fn close_gaps(
    sub: &Triangulation,
    joined: CurveReconstruction,
    radius: impl Fn(VertexId) -> f64,
) -> CurveReconstruction {
    let n = sub.points().len();
    let mut degree = vec![0u32; n];
    let mut back = vec![None; n];
    for &[a, b] in &joined.edges {
        for (p, q) in [(a, b), (b, a)] {
            degree[p.index()] += 1;
            back[p.index()] = Some(q);
        }
    }
    // The ends, by x, to find those within reach of each other by a sweep.
    let mut ends: Vec<(VertexId, VertexId)> = (0..n)
        .map(VertexId::from_index)
        .filter(|p| degree[p.index()] == 1)
        .filter_map(|p| Some((p, back[p.index()]?)))
        .collect();
    ends.sort_by(|a, b| lexicographic(sub.point(a.0), sub.point(b.0)));
    let farthest = ends
        .iter()
        .map(|&(p, _)| GAP_REACH * radius(p))
        .fold(0.0, f64::max);
    let choice = |i: usize| -> Option<usize> {
        let p = ends[i].0;
        let at = sub.point(p);
        let within = |j: &usize| (sub.point(ends[*j].0)[0] - at[0]).abs() <= farthest;
        let before = (0..i).rev().take_while(within);
        let after = (i + 1..ends.len()).take_while(within);
        before
            .chain(after)
            .filter(|&j| {
                let q = ends[j].0;
                distance(at, sub.point(q)) <= GAP_REACH * radius(p).max(radius(q))
            })
            .min_by(|&x, &y| {
                let (px, py) = (sub.point(ends[x].0), sub.point(ends[y].0));
                distance_order(at, px, py).then_with(|| lexicographic(px, py))
            })
    };
    let mut edges = joined.edges.clone();
    for i in 0..ends.len() {
        if let Some(j) = choice(i)
            && i < j
            && choice(j) == Some(i)
        {
            edges.push([ends[i].0, ends[j].0]);
        }
    }
    if edges.len() == joined.edges.len() {
        return joined;
    }
    CurveReconstruction::from_edges(edges)
}

/// The distance from `a` to `b`.
fn distance(a: Point, b: Point) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

/// The median of `values` (0 when empty).
fn median(values: &mut [f64]) -> f64 {
    if values.is_empty() {
        return 0.0;
    }
    let mid = values.len() / 2;
    *values.select_nth_unstable_by(mid, f64::total_cmp).1
}

/// The candidates (in priority order) kept when no earlier kept one lies within their
/// radius of their position; returned sorted.
fn thin(
    candidates: &[VertexId],
    position: impl Fn(VertexId) -> Point,
    radius: impl Fn(VertexId) -> f64,
) -> Vec<VertexId> {
    let mut radii: Vec<f64> = candidates.iter().map(|&v| radius(v)).collect();
    let cell = median(&mut radii).max(f64::MIN_POSITIVE);
    let key = |p: Point| ((p[0] / cell).floor() as i64, (p[1] / cell).floor() as i64);
    let mut grid: HashMap<(i64, i64), Vec<Point>> = HashMap::new();
    let mut kept = Vec::new();
    for &v in candidates {
        let (p, r) = (position(v), radius(v));
        let reach = (r / cell).ceil().min(64.0) as i64;
        let (cx, cy) = key(p);
        let crowded = (-reach..=reach).any(|dx| {
            (-reach..=reach).any(|dy| {
                grid.get(&(cx.saturating_add(dx), cy.saturating_add(dy)))
                    .is_some_and(|cell| {
                        cell.iter()
                            .any(|q| (q[0] - p[0]).powi(2) + (q[1] - p[1]).powi(2) < r * r)
                    })
            })
        });
        if !crowded {
            grid.entry((cx, cy)).or_default().push(p);
            kept.push(v);
        }
    }
    kept.sort_unstable();
    kept
}

/// For each vertex of `0..n`, the number of vertices of its piece of `edges`.
fn piece_sizes(n: usize, edges: &[[VertexId; 2]]) -> Vec<usize> {
    let mut parent: Vec<usize> = (0..n).collect();
    fn root(parent: &mut [usize], mut i: usize) -> usize {
        while parent[i] != i {
            parent[i] = parent[parent[i]];
            i = parent[i];
        }
        i
    }
    for &[a, b] in edges {
        let (ra, rb) = (root(&mut parent, a.index()), root(&mut parent, b.index()));
        parent[ra] = rb;
    }
    let mut count = vec![0; n];
    for i in 0..n {
        let r = root(&mut parent, i);
        count[r] += 1;
    }
    (0..n).map(|i| count[root(&mut parent, i)]).collect()
}

/// `c` started and directed by its points, not their indices: a closed chain from its
/// lexicographically smallest point towards the smaller of that point's two neighbours, an
/// open one from its smaller end. So the places of samples along it, and their order,
/// are computed the same way whatever the order of the input.
fn canonical(c: &Curve, positions: &[Point]) -> Curve {
    let at = |v: VertexId| positions[v.index()];
    let mut vertices = c.vertices.clone();
    let k = vertices.len();
    if c.closed && k > 2 {
        let start = (0..k)
            .min_by(|&a, &b| lexicographic(at(vertices[a]), at(vertices[b])))
            .expect("a chain has vertices");
        vertices.rotate_left(start);
        if lexicographic(at(vertices[k - 1]), at(vertices[1])).is_lt() {
            vertices[1..].reverse();
        }
    } else if k > 1 && lexicographic(at(vertices[k - 1]), at(vertices[0])).is_lt() {
        vertices.reverse();
    }
    Curve {
        closed: c.closed,
        vertices,
    }
}

/// The chains of a fitted skeleton as segments in a grid, to place samples along them.
struct Skeleton {
    /// `(chain, index of the segment's first vertex, start, end)`.
    segments: Vec<(usize, usize, Point, Point)>,
    /// Per chain, the arc length at each of its vertices and then its whole length.
    arcs: Vec<Vec<f64>>,
    cell: f64,
    grid: HashMap<(i64, i64), Vec<u32>>,
}

impl Skeleton {
    fn new(chains: &[Curve], positions: &[Point]) -> Skeleton {
        let mut segments = Vec::new();
        let mut arcs = Vec::new();
        for (c, chain) in chains.iter().enumerate() {
            let k = chain.vertices.len();
            let count = if chain.closed { k } else { k - 1 };
            let mut arc = vec![0.0];
            for i in 0..count {
                let (a, b) = (chain.vertices[i], chain.vertices[(i + 1) % k]);
                let (a, b) = (positions[a.index()], positions[b.index()]);
                segments.push((c, i, a, b));
                arc.push(arc[i] + (a[0] - b[0]).hypot(a[1] - b[1]));
            }
            arcs.push(arc);
        }
        let mut lengths: Vec<f64> = segments
            .iter()
            .map(|&(_, _, a, b)| (a[0] - b[0]).hypot(a[1] - b[1]))
            .collect();
        let cell = median(&mut lengths).max(f64::MIN_POSITIVE);
        let mut grid: HashMap<(i64, i64), Vec<u32>> = HashMap::new();
        for (s, &(_, _, a, b)) in segments.iter().enumerate() {
            let (x0, x1) = (a[0].min(b[0]), a[0].max(b[0]));
            let (y0, y1) = (a[1].min(b[1]), a[1].max(b[1]));
            let (i0, i1) = ((x0 / cell).floor() as i64, (x1 / cell).floor() as i64);
            let (j0, j1) = ((y0 / cell).floor() as i64, (y1 / cell).floor() as i64);
            let span = |lo: i64, hi: i64| hi.saturating_sub(lo).saturating_add(1);
            if span(i0, i1).saturating_mul(span(j0, j1)) > 4096 {
                continue; // a segment far longer than the rest: no sample is placed on it
            }
            for i in i0..=i1 {
                for j in j0..=j1 {
                    grid.entry((i, j)).or_default().push(s as u32);
                }
            }
        }
        Skeleton {
            segments,
            arcs,
            cell,
            grid,
        }
    }

    /// The arc length along `chain` at place `at` (segment index plus fraction).
    fn arc(&self, chain: usize, at: f64) -> f64 {
        let arcs = &self.arcs[chain];
        let i = (at.floor() as usize).min(arcs.len() - 1);
        let next = arcs.get(i + 1).copied().unwrap_or(arcs[i]);
        arcs[i] + (at - i as f64) * (next - arcs[i])
    }

    /// The whole length of `chain`.
    fn length(&self, chain: usize) -> f64 {
        self.arcs[chain].last().copied().unwrap_or(0.0)
    }

    /// The nearest segment to `p` within `reach`: its chain, the place along the chain
    /// (segment index plus the fraction along it) and the foot of the perpendicular.
    fn place(&self, p: Point, reach: f64) -> Option<(usize, f64, Point)> {
        if self.segments.is_empty() {
            return None;
        }
        let rings = (reach / self.cell).ceil().clamp(1.0, 64.0) as i64;
        let (ci, cj) = (
            (p[0] / self.cell).floor() as i64,
            (p[1] / self.cell).floor() as i64,
        );
        let mut best: Option<(f64, usize, f64, Point)> = None;
        for i in ci.saturating_sub(rings)..=ci.saturating_add(rings) {
            for j in cj.saturating_sub(rings)..=cj.saturating_add(rings) {
                for &s in self.grid.get(&(i, j)).into_iter().flatten() {
                    let (chain, index, a, b) = self.segments[s as usize];
                    let d = [b[0] - a[0], b[1] - a[1]];
                    let length2 = d[0] * d[0] + d[1] * d[1];
                    let f = if length2 > 0.0 {
                        (((p[0] - a[0]) * d[0] + (p[1] - a[1]) * d[1]) / length2).clamp(0.0, 1.0)
                    } else {
                        0.0
                    };
                    let foot = [a[0] + f * d[0], a[1] + f * d[1]];
                    let distance = (p[0] - foot[0]).hypot(p[1] - foot[1]);
                    let better = best.is_none_or(|(bd, bc, bi, bf)| {
                        distance
                            .total_cmp(&bd)
                            .then(chain.cmp(&bc))
                            .then((index as f64 + f).total_cmp(&bi))
                            .then_with(|| lexicographic(foot, bf))
                            .is_lt()
                    });
                    if distance <= reach && better {
                        best = Some((distance, chain, index as f64 + f, foot));
                    }
                }
            }
        }
        best.map(|(_, chain, at, foot)| (chain, at, foot))
    }
}
