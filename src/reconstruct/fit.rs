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
use crate::geometry::{Point, lexicographic};
use std::collections::HashMap;

/// Neighbourhood sizes tried, smallest first.
pub const SCALES: [usize; 5] = [8, 16, 32, 64, 128];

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
/// a sample to the principal line of its [`SCALES`]`[0]` nearest samples over the median
/// nearest-neighbour distance (as [`Fit::noise_level`], without the larger scales).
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
    let mut gather = Gather::new(t.points().len());
    let (mut moved, mut spacing) = (Vec::new(), Vec::new());
    for i in 0..t.points().len() {
        let p = VertexId::from_index(i);
        if !t.is_vertex(i) {
            continue;
        }
        let at = t.point(p);
        let near = gather.nearest(t, p, SCALES[0]);
        if let Some((centre, direction, _, _)) = line_fit(at, near.iter().map(|&(_, q)| q)) {
            let offset = [at[0] - centre[0], at[1] - centre[1]];
            moved.push((offset[0] * direction[1] - offset[1] * direction[0]).abs());
        }
        spacing.push(near.first().map_or(0.0, |&(d, _)| d.sqrt()));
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
/// 1. For each sample, its 8, 16, 32, ... nearest samples (gathered along Delaunay
///    edges) until their covariance is flat ([`FLATNESS`]); the sample is projected onto
///    that neighbourhood's principal line.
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
    let mut gather = Gather::new(n);
    let locals: Vec<Option<Local>> = (0..n)
        .map(|i| {
            t.is_vertex(i)
                .then(|| local_fit(t, VertexId::from_index(i), &mut gather))
        })
        .collect();
    let local = |v: VertexId| locals[v.index()].expect("a vertex has a fit");
    let noise_level = {
        let mut moved: Vec<f64> = vertices.iter().map(|&v| local(v).moved).collect();
        let mut spacing: Vec<f64> = vertices.iter().map(|&v| nearest_distance(t, v)).collect();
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
    let joined = strokes(&sub, &StrokeOptions::default());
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

/// The fit of one sample: the flattest-enough neighbourhood, smallest first.
fn local_fit(t: &Triangulation, p: VertexId, gather: &mut Gather) -> Local {
    let at = t.point(p);
    let mut best: Option<Local> = None;
    let largest = *SCALES.last().expect("scales");
    let near = gather.nearest(t, p, largest);
    for &k in &SCALES {
        if k > near.len() + 1 && best.is_some() {
            break;
        }
        let hood = &near[..k.min(near.len())];
        let Some(fitted) = line_fit(at, hood.iter().map(|&(_, q)| q)) else {
            continue;
        };
        let radius = hood.last().map_or(0.0, |&(d, _)| d.sqrt());
        let (centre, direction, flatness, _) = fitted;
        let offset = [at[0] - centre[0], at[1] - centre[1]];
        let along = offset[0] * direction[0] + offset[1] * direction[1];
        let projection = [
            centre[0] + along * direction[0],
            centre[1] + along * direction[1],
        ];
        let local = Local {
            projection,
            moved: (at[0] - projection[0]).hypot(at[1] - projection[1]),
            radius,
            flatness,
        };
        if best.is_none_or(|b| flatness < b.flatness) {
            best = Some(local);
        }
        if flatness <= FLATNESS {
            return local;
        }
    }
    best.unwrap_or(Local {
        projection: at,
        moved: 0.0,
        radius: 0.0,
        flatness: f64::INFINITY,
    })
}

/// The principal line of `p` and `others`: centre, unit direction, flatness (the square
/// root of the small over the large eigenvalue of the covariance) and spread (the root
/// mean square distance of the points from the line).
fn line_fit(p: Point, others: impl Iterator<Item = Point>) -> Option<(Point, Point, f64, f64)> {
    let points: Vec<Point> = std::iter::once(p).chain(others).collect();
    if points.len() < 3 {
        return None;
    }
    let m = points.len() as f64;
    // Centred on p to keep the sums small.
    let (mut sx, mut sy) = (0.0, 0.0);
    for q in &points {
        sx += q[0] - p[0];
        sy += q[1] - p[1];
    }
    let (mx, my) = (sx / m, sy / m);
    let (mut xx, mut xy, mut yy) = (0.0, 0.0, 0.0);
    for q in &points {
        let (dx, dy) = (q[0] - p[0] - mx, q[1] - p[1] - my);
        xx += dx * dx;
        xy += dx * dy;
        yy += dy * dy;
    }
    let half_trace = (xx + yy) / 2.0;
    let root = (((xx - yy) / 2.0).powi(2) + xy * xy).sqrt();
    let (large, small) = (half_trace + root, (half_trace - root).max(0.0));
    if large <= 0.0 {
        return None;
    }
    let angle = 0.5 * (2.0 * xy).atan2(xx - yy);
    Some((
        [p[0] + mx, p[1] + my],
        [angle.cos(), angle.sin()],
        (small / large).sqrt(),
        (small / m).sqrt(),
    ))
}

/// Nearest samples by a breadth-first walk along Delaunay edges.
struct Gather {
    seen: Vec<u32>,
    stamp: u32,
}

impl Gather {
    fn new(n: usize) -> Gather {
        Gather {
            seen: vec![0; n],
            stamp: 0,
        }
    }

    /// About the `k` samples nearest `p` (not `p` itself) as `(squared distance, point)`,
    /// nearest first (ties by coordinates): rings of Delaunay neighbours are gathered
    /// until they hold twice `k` samples, then the nearest `k` kept.
    fn nearest(&mut self, t: &Triangulation, p: VertexId, k: usize) -> Vec<(f64, Point)> {
        self.stamp += 1;
        let at = t.point(p);
        self.seen[p.index()] = self.stamp;
        let mut ring = vec![p];
        let mut found: Vec<VertexId> = Vec::new();
        while !ring.is_empty() && found.len() < 2 * k {
            let mut next = Vec::new();
            for &v in &ring {
                for q in t.neighbors(v) {
                    if self.seen[q.index()] != self.stamp {
                        self.seen[q.index()] = self.stamp;
                        next.push(q);
                    }
                }
            }
            found.extend_from_slice(&next);
            ring = next;
        }
        let mut near: Vec<(f64, Point)> = found
            .iter()
            .map(|&q| {
                let x = t.point(q);
                ((x[0] - at[0]).powi(2) + (x[1] - at[1]).powi(2), x)
            })
            .collect();
        near.sort_by(|a, b| a.0.total_cmp(&b.0).then_with(|| lexicographic(a.1, b.1)));
        near.truncate(k);
        near
    }
}

/// The distance from `v` to its nearest Delaunay neighbour.
fn nearest_distance(t: &Triangulation, v: VertexId) -> f64 {
    let at = t.point(v);
    t.neighbors(v)
        .iter()
        .map(|&q| {
            let x = t.point(q);
            (x[0] - at[0]).hypot(x[1] - at[1])
        })
        .fold(f64::INFINITY, f64::min)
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
