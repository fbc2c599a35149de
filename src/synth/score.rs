//! Scores of a reconstruction against the ground truth: edge precision and recall and
//! exact recovery for curves; area overlap, Hausdorff distance and topology for regions.

use super::nearest::NearestIndex;
use super::region::EvenOdd;
use super::sample::Truth;
use crate::geometry::{BoundingBox, Point, Polygon};
use serde::Serialize;
use std::collections::HashSet;

/// How well reconstructed edges match the true curves.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CurveScore {
    /// Fraction of reconstructed edges that are true edges (1 when there are none).
    pub precision: f64,
    /// Fraction of true edges that were reconstructed (1 when there are none).
    pub recall: f64,
    /// True curves recovered exactly: every edge present and no other edge at their
    /// vertices, so the reconstructed component is the same cycle (or chain).
    pub exact_curves: usize,
    /// How many true curves there are.
    pub true_curves: usize,
    /// True curves that came out as one simple curve each, in order: the reconstruction,
    /// split into chains at its vertices of degree three or more, has exactly as many
    /// chains as there are true curves, and each true curve has one chain, open or closed
    /// as it is, that visits its samples in their order along it (either way round), may
    /// skip some (points left out as noise) but covers at least half of them.
    pub right_curves: usize,
    /// Connected components of the reconstruction (vertices with at least one edge).
    pub components: usize,
    /// Vertices with more than two reconstructed edges.
    pub branch_vertices: usize,
}

impl CurveScore {
    /// Whether the reconstruction is exactly the truth.
    pub fn is_exact(&self) -> bool {
        self.precision == 1.0 && self.recall == 1.0 && self.exact_curves == self.true_curves
    }

    /// Whether every true curve came out as one simple curve, in order (see
    /// [`right_curves`](CurveScore::right_curves)), or the reconstruction is exact (curves
    /// that meet at a T-junction are split there into more chains than true curves, yet
    /// their exact recovery has the right topology).
    pub fn topology_right(&self) -> bool {
        self.right_curves == self.true_curves || self.is_exact()
    }
}

/// Scores reconstructed `edges` (pairs of point indices, any order) against `truth`.
///
/// # Example
/// ```
/// use outliner::synth::{sample::{CurveSampling, sample_curves}, score::score_curves, shapes};
/// let sample = sample_curves(&shapes::shape("circle").unwrap(), &CurveSampling::count(50))?;
/// let perfect = score_curves(&sample.truth, &sample.truth.edges);
/// assert!(perfect.is_exact() && perfect.components == 1);
/// let broken = score_curves(&sample.truth, &sample.truth.edges[1..]);
/// assert!(!broken.is_exact() && broken.recall < 1.0 && broken.precision == 1.0);
/// # Ok::<(), outliner::synth::sample::SampleError>(())
/// ```
pub fn score_curves(truth: &Truth, edges: &[[usize; 2]]) -> CurveScore {
    let key = |[a, b]: [usize; 2]| [a.min(b), a.max(b)];
    let got: HashSet<[usize; 2]> = edges.iter().map(|&e| key(e)).collect();
    let want: HashSet<[usize; 2]> = truth.edges.iter().map(|&e| key(e)).collect();
    let common = got.intersection(&want).count();
    let ratio = |part: usize, whole: usize| {
        if whole == 0 {
            1.0
        } else {
            part as f64 / whole as f64
        }
    };
    let n = truth
        .curve_of
        .len()
        .max(edges.iter().flatten().map(|&v| v + 1).max().unwrap_or(0));
    let mut degree = vec![0usize; n];
    for &[a, b] in &got {
        degree[a] += 1;
        degree[b] += 1;
    }
    // A sample where curves meet (a T-junction) has an edge from each.
    let mut true_degree = vec![0usize; n];
    for &[a, b] in &want {
        true_degree[a] += 1;
        true_degree[b] += 1;
    }
    let exact_curves = truth
        .curves
        .iter()
        .filter(|c| {
            c.edges().all(|e| got.contains(&e))
                && c.vertices.iter().all(|&v| degree[v] == true_degree[v])
        })
        .count();
    CurveScore {
        precision: ratio(common, got.len()),
        recall: ratio(common, want.len()),
        exact_curves,
        true_curves: truth.curves.len(),
        right_curves: right_curves(truth, &chains(n, &got, &degree)),
        components: components(n, &got),
        branch_vertices: degree.iter().filter(|&&d| d > 2).count(),
    }
}

/// The edge set split into chains at vertices of degree other than two: `(closed,
/// vertices)`; loops through degree-two vertices are closed chains.
fn chains(n: usize, edges: &HashSet<[usize; 2]>, degree: &[usize]) -> Vec<(bool, Vec<usize>)> {
    let mut around: Vec<Vec<usize>> = vec![Vec::new(); n];
    let mut sorted: Vec<[usize; 2]> = edges.iter().copied().collect();
    sorted.sort_unstable();
    for (k, &[a, b]) in sorted.iter().enumerate() {
        around[a].push(k);
        around[b].push(k);
    }
    let mut used = vec![false; sorted.len()];
    let mut out = Vec::new();
    let walk = |start: usize, first: usize, used: &mut Vec<bool>| {
        let (mut chain, mut here, mut via) = (vec![start], start, first);
        loop {
            used[via] = true;
            let [a, b] = sorted[via];
            let next = if a == here { b } else { a };
            chain.push(next);
            match around[next].iter().find(|&&k| !used[k]) {
                Some(&k) if degree[next] == 2 => (here, via) = (next, k),
                _ => return chain,
            }
        }
    };
    for v in 0..n {
        if degree[v] != 2 {
            for &k in &around[v] {
                if !used[k] {
                    let chain = walk(v, k, &mut used);
                    let closed = chain.len() > 3 && chain.first() == chain.last();
                    out.push((closed, chain));
                }
            }
        }
    }
    for (v, at) in around.iter().enumerate() {
        if let Some(&k) = at.iter().find(|&&k| !used[k]) {
            let mut chain = walk(v, k, &mut used);
            chain.pop();
            out.push((true, chain));
        }
    }
    for (closed, chain) in &mut out {
        if *closed && chain.first() == chain.last() {
            chain.pop();
        }
    }
    out
}

/// How many true curves have exactly one chain that follows them in order (see
/// [`CurveScore::right_curves`]); 0 when the numbers of chains and curves differ.
fn right_curves(truth: &Truth, chains: &[(bool, Vec<usize>)]) -> usize {
    if chains.len() != truth.curves.len() {
        return 0;
    }
    truth
        .curves
        .iter()
        .filter(|c| {
            let position: std::collections::HashMap<usize, usize> = c
                .vertices
                .iter()
                .enumerate()
                .map(|(i, &v)| (v, i))
                .collect();
            let follows = |(closed, chain): &(bool, Vec<usize>)| {
                if *closed != c.closed || 20 * chain.len() < c.vertices.len() {
                    return false;
                }
                let Some(at) = chain
                    .iter()
                    .map(|v| position.get(v).copied())
                    .collect::<Option<Vec<usize>>>()
                else {
                    return false;
                };
                let steps = |up: bool| {
                    let pairs = at.len() - usize::from(!c.closed);
                    (0..pairs)
                        .filter(|&i| {
                            let (x, y) = (at[i], at[(i + 1) % at.len()]);
                            if up { y < x } else { y > x }
                        })
                        .count()
                };
                let wraps = usize::from(c.closed);
                steps(true) == wraps || steps(false) == wraps
            };
            chains.iter().filter(|chain| follows(chain)).count() == 1
        })
        .count()
}

/// Connected components among vertices that have an edge (union–find).
fn components(n: usize, edges: &HashSet<[usize; 2]>) -> usize {
    let mut parent: Vec<usize> = (0..n).collect();
    fn root(parent: &mut [usize], mut v: usize) -> usize {
        while parent[v] != v {
            parent[v] = parent[parent[v]];
            v = parent[v];
        }
        v
    }
    let mut used = vec![false; n];
    for &[a, b] in edges {
        used[a] = true;
        used[b] = true;
        let (ra, rb) = (root(&mut parent, a), root(&mut parent, b));
        parent[ra] = rb;
    }
    (0..n)
        .filter(|&v| used[v] && root(&mut parent, v) == v)
        .count()
}

/// How well a reconstructed region matches the true one.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RegionScore {
    /// Area of the symmetric difference over the true area.
    pub symmetric_difference: f64,
    /// Intersection over union.
    pub iou: f64,
    /// Hausdorff distance between the boundaries.
    pub hausdorff: f64,
    /// `[reconstructed, true]` numbers of polygons.
    pub components: [usize; 2],
    /// `[reconstructed, true]` numbers of holes.
    pub holes: [usize; 2],
}

impl RegionScore {
    /// Whether the numbers of components and holes are both right.
    pub fn topology_right(&self) -> bool {
        self.components[0] == self.components[1] && self.holes[0] == self.holes[1]
    }
}

/// Horizontal lines across the bounding box on which the areas are measured.
const SCAN_LINES: usize = 4000;
/// Boundary points per bounding-box diagonal for the Hausdorff distance.
const BOUNDARY_RESOLUTION: f64 = 4000.0;

/// Scores reconstructed polygons against the true region.
///
/// Areas are measured exactly along 4000 horizontal lines (the even–odd cross-sections of
/// both regions) and summed: the error is far below the differences that matter. The
/// Hausdorff distance is measured between the boundaries densified to 1/4000 of the
/// diagonal.
///
/// # Example
/// ```
/// use outliner::geometry::Polygon;
/// use outliner::synth::score::score_region;
/// let square = |s: f64| Polygon { exterior: vec![[0.0, 0.0], [s, 0.0], [s, s], [0.0, s]], holes: vec![] };
/// let same = score_region(&[square(1.0)], &[square(1.0)]);
/// assert!(same.iou > 0.9999 && same.hausdorff < 1e-3 && same.topology_right());
/// let smaller = score_region(&[square(1.0)], &[square(0.5)]);
/// assert!((smaller.iou - 0.25).abs() < 1e-3 && (smaller.symmetric_difference - 0.75).abs() < 1e-3);
/// ```
pub fn score_region(truth: &[Polygon], got: &[Polygon]) -> RegionScore {
    let rings = |polygons: &[Polygon]| {
        polygons
            .iter()
            .flat_map(|p| p.rings().map(<[Point]>::to_vec))
            .collect::<Vec<_>>()
    };
    let (want, have) = (EvenOdd::new(rings(truth)), EvenOdd::new(rings(got)));
    let frame = bbox_union(want.bbox(), have.bbox());
    let dy = frame.size()[1] / SCAN_LINES as f64;
    let (mut true_area, mut got_area, mut common) = (0.0, 0.0, 0.0);
    for k in 0..SCAN_LINES {
        let y = frame.min[1] + (k as f64 + 0.5) * dy;
        let (a, b) = (want.cross_section(y), have.cross_section(y));
        true_area += total(&a) * dy;
        got_area += total(&b) * dy;
        common += overlap(&a, &b) * dy;
    }
    let union = true_area + got_area - common;
    let holes = |polygons: &[Polygon]| polygons.iter().map(|p| p.holes.len()).sum();
    RegionScore {
        symmetric_difference: if true_area > 0.0 {
            (union - common) / true_area
        } else {
            f64::INFINITY
        },
        iou: if union > 0.0 { common / union } else { 0.0 },
        hausdorff: hausdorff(&rings(truth), &rings(got), frame),
        components: [got.len(), truth.len()],
        holes: [holes(got), holes(truth)],
    }
}

fn bbox_union(a: BoundingBox, b: BoundingBox) -> BoundingBox {
    BoundingBox {
        min: [a.min[0].min(b.min[0]), a.min[1].min(b.min[1])],
        max: [a.max[0].max(b.max[0]), a.max[1].max(b.max[1])],
    }
}

fn total(intervals: &[[f64; 2]]) -> f64 {
    intervals.iter().map(|[a, b]| b - a).sum()
}

/// The length of the intersection of two sorted lists of disjoint intervals.
fn overlap(a: &[[f64; 2]], b: &[[f64; 2]]) -> f64 {
    let (mut i, mut j, mut length) = (0, 0, 0.0);
    while i < a.len() && j < b.len() {
        let lo = a[i][0].max(b[j][0]);
        let hi = a[i][1].min(b[j][1]);
        if hi > lo {
            length += hi - lo;
        }
        if a[i][1] < b[j][1] { i += 1 } else { j += 1 }
    }
    length
}

/// The Hausdorff distance between two sets of rings (infinite when one side is empty).
fn hausdorff(a: &[Vec<Point>], b: &[Vec<Point>], frame: BoundingBox) -> f64 {
    let step = frame.size()[0].hypot(frame.size()[1]) / BOUNDARY_RESOLUTION;
    let (a, b) = (densify(a, step), densify(b, step));
    if a.is_empty() || b.is_empty() {
        return f64::INFINITY;
    }
    let directed = |from: &[Point], to: Vec<Point>| {
        let index = NearestIndex::new(to);
        from.iter()
            .map(|&p| index.nearest(p).map_or(f64::INFINITY, |(_, d)| d))
            .fold(0.0, f64::max)
    };
    directed(&a, b.clone()).max(directed(&b, a))
}

fn densify(rings: &[Vec<Point>], step: f64) -> Vec<Point> {
    let mut out = Vec::new();
    for ring in rings {
        for (&p, &q) in ring.iter().zip(ring.iter().cycle().skip(1)) {
            let pieces = ((p[0] - q[0]).hypot(p[1] - q[1]) / step).ceil().max(1.0) as usize;
            out.extend((0..pieces).map(|i| {
                let t = i as f64 / pieces as f64;
                [p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])]
            }));
        }
    }
    out
}
