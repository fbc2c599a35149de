//! Strokes: curves through clean samples that may be open, turn sharp corners and meet
//! at T-junctions (drawings, outlines of pixel masks, sparse polygons).
//!
//! Crust and NN-crust decide each edge from a proximity test alone, which assumes a smooth
//! closed curve: at a stroke end NN-crust adds an edge to whatever lies beyond, and at a
//! sharp corner or a pixel staircase both lose edges. Here edges are grown greedily, the
//! shortest Delaunay edge first, under three rules that say what a curve is: no vertex gets
//! a third edge, no loop closes over fewer than [`MIN_LOOP`] vertices, and an edge may not
//! be much longer than the edges already at its ends (so a stroke end, where the next
//! sample is far, stays open). A last pass joins stroke ends that run straight into the
//! middle of another stroke (T-junctions), which makes that vertex a branch vertex.

use super::crust::CurveReconstruction;
use super::links::{Links, longer, sort_by_length};
use crate::delaunay::{Triangulation, VertexId};
use crate::geometry::scale::cosine;
use crate::geometry::{Angle, Point, angle, distance_order, lexicographic};
use std::cmp::Ordering;

/// The smallest loop the greedy growth closes.
pub const MIN_LOOP: u32 = 6;

/// Options of [`strokes`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StrokeOptions {
    /// An edge is taken only if it is at most this many times as long as the edge already at
    /// one of its ends (or, at an end with no edge yet, as that end's nearest neighbour).
    pub gap: f64,
    /// Two chain ends that face each other (each lies within 60° of the other's
    /// continuation, each is the other's nearest such end, and they are Delaunay
    /// neighbours) are joined when their distance is at most this many times the edge at
    /// one of them and the joins close a loop: a dashed or sparse stretch of a closed
    /// curve, not two strokes that stop short of each other.
    pub bridge: f64,
    /// Whether stroke ends are joined to the middle of a stroke they run into.
    pub junctions: bool,
    /// An end is joined to a stroke it runs into (a T-junction) only when that stroke's
    /// sample is at most this many times the end's own edge away: strokes that truly
    /// meet, not one that stops short of the other.
    pub reach: f64,
}

impl Default for StrokeOptions {
    /// `gap` 2.5, `bridge` 8, junctions on, `reach` 1.5.
    fn default() -> StrokeOptions {
        StrokeOptions {
            gap: 2.5,
            bridge: 8.0,
            junctions: true,
            reach: 1.5,
        }
    }
}

/// The strokes through the samples of `t`.
///
/// Every decision is made from the points alone: candidate edges are ordered by length
/// with ties broken by coordinates (the shared length order of the Delaunay edges), angles are exact
/// ([`angle`]), so the result does not depend on the order of the input.
///
/// # Algorithm
/// 1. Every Delaunay edge, shortest first, is taken when both ends have fewer than two
///    edges, it does not close a loop of fewer than [`MIN_LOOP`] vertices, and it is at most
///    `gap` times as long as the edge already at one of its ends (the nearest-neighbour
///    distance at an end without one). This is the greedy matching of curve reconstruction by
///    proximity; the length rule keeps stroke ends open and the degree rule keeps
///    corners (each corner sample keeps its two shortest admissible edges whatever their
///    angle).
/// 2. Chain ends that face each other across a short gap are joined where the joins close
///    a loop (see [`StrokeOptions::bridge`]).
/// 3. With `junctions`, each end `p` of an open chain (its one edge going to `a`) is
///    joined to the Delaunay neighbour `q` most nearly straight ahead that already has two
///    edges, lies ahead of `p` (the angle `a, p, q` is obtuse), is at most `reach` times
///    `|pa|` away, and has an edge running across the end's direction. All ends choose at
///    once, from the result of step 2.
///
/// # Complexity
/// Sorting the 3n Delaunay edges: O(n log n) after the triangulation.
///
/// # Example
/// ```
/// use outliner::delaunay::Triangulation;
/// use outliner::reconstruct::strokes::{StrokeOptions, strokes};
/// # fn main() -> Result<(), Box<dyn std::error::Error>> {
/// // An L-shaped stroke: two arms at a right angle, ends open.
/// let mut points: Vec<[f64; 2]> = (0..8).map(|i| [i as f64, 0.0]).collect();
/// points.extend((1..8).map(|i| [0.0, i as f64]));
/// let t = Triangulation::new(&points)?;
/// let r = strokes(&t, &StrokeOptions::default());
/// assert_eq!(r.edges.len(), 14);
/// assert_eq!(r.curves.curves.len(), 1);
/// assert!(!r.curves.curves[0].closed && r.curves.branch_vertices.is_empty());
/// # Ok(())
/// # }
/// ```
pub fn strokes(t: &Triangulation, options: &StrokeOptions) -> CurveReconstruction {
    let n = t.points().len();
    let mut candidates: Vec<[VertexId; 2]> = t.edges().collect();
    sort_by_length(t, &mut candidates);
    // Each vertex's shortest Delaunay edge: its first in the length order.
    let mut nearest: Vec<Option<VertexId>> = vec![None; n];
    for &[a, b] in &candidates {
        for (v, u) in [(a, b), (b, a)] {
            nearest[v.index()].get_or_insert(u);
        }
    }
    let mut links = Links::new(n);
    // The edge a new edge at `v` is measured against: v's first edge, else its shortest.
    let reference = |links: &Links, v: VertexId| {
        links
            .first_neighbour(v)
            .or(nearest[v.index()])
            .map(|u| [v, u])
    };
    let too_long = |links: &Links, e: [VertexId; 2]| {
        e.iter()
            .filter_map(|&v| reference(links, v))
            .all(|r| longer(t, e, options.gap, r))
    };
    for &[a, b] in &candidates {
        if links.degree(a) >= 2 || links.degree(b) >= 2 {
            continue;
        }
        if too_long(&links, [a, b]) {
            continue;
        }
        if links.connected(a, b) && links.component_size(a) < MIN_LOOP {
            continue;
        }
        links.link(a, b);
    }
    close_gaps(t, &mut links, options.bridge);
    if options.junctions {
        let joins = junctions(t, &links, options.reach);
        for [p, q] in joins {
            if !links.linked(p, q) {
                links.link(p, q);
            }
        }
    }
    CurveReconstruction::from_edges(links.into_edges())
}

/// The ends of open chains: `(end, its one neighbour)`.
fn chain_ends(t: &Triangulation, links: &Links) -> Vec<(VertexId, VertexId)> {
    (0..t.points().len())
        .map(VertexId::from_index)
        .filter(|&p| t.is_vertex(p.index()) && links.degree(p) == 1)
        .filter_map(|p| Some((p, links.first_neighbour(p)?)))
        .collect()
}

/// The cosine of the angle between the continuation of `back → at` and `at → to`.
fn ahead(back: Point, at: Point, to: Point) -> f64 {
    cosine(
        [at[0] - back[0], at[1] - back[1]],
        [to[0] - at[0], to[1] - at[1]],
    )
}

/// Joins the chain ends that face each other across a short gap (see
/// [`StrokeOptions::bridge`]) where the joins close loops: every bridge is tried, and
/// kept only when the piece it is part of then has no end left (a dashed or sparsely
/// sampled closed curve). Two strokes of a drawing that stop short of each other stay
/// apart. Returns how many bridges were kept.
pub(crate) fn close_gaps(t: &Triangulation, links: &mut Links, bridge: f64) -> usize {
    let mut trial = links.clone();
    let mut tried = Vec::new();
    for [p, q] in facing_ends(t, links, bridge) {
        if trial.degree(p) == 1 && trial.degree(q) == 1 {
            trial.link(p, q);
            tried.push([p, q]);
        }
    }
    if tried.is_empty() {
        return 0;
    }
    let n = t.points().len();
    let mut open = vec![false; n];
    for v in (0..n).map(VertexId::from_index) {
        if trial.degree(v) == 1 {
            let root = trial.component(v);
            open[root] = true;
        }
    }
    let mut kept = 0;
    for [p, q] in tried {
        if !open[trial.component(p)] {
            links.link(p, q);
            kept += 1;
        }
    }
    kept
}

/// Pairs of chain ends that face each other (see [`StrokeOptions::bridge`]).
fn facing_ends(t: &Triangulation, links: &Links, bridge: f64) -> Vec<[VertexId; 2]> {
    let ends = chain_ends(t, links);
    let mut back = vec![None; t.points().len()];
    for &(p, a) in &ends {
        back[p.index()] = Some(a);
    }
    let choice = |p: VertexId, a: VertexId| {
        let at = t.point(p);
        t.neighbors(p)
            .into_iter()
            .filter(|&q| q != a && !links.connected_or_small(p, q))
            .filter_map(|q| Some((q, back[q.index()]?)))
            .filter(|&(q, b)| {
                let (there, behind) = (t.point(q), t.point(b));
                !(longer(t, [p, q], bridge, [p, a]) && longer(t, [p, q], bridge, [q, b]))
                    && ahead(t.point(a), at, there) > 0.5
                    && ahead(behind, there, at) > 0.5
            })
            .map(|(q, _)| q)
            .min_by(|&x, &y| {
                let (px, py) = (t.point(x), t.point(y));
                nearer(distance_order(at, px, py), px, py)
            })
    };
    let mut pairs = Vec::new();
    for &(p, a) in &ends {
        if let Some(q) = choice(p, a)
            && p < q
            && back[q.index()].and_then(|b| choice(q, b)) == Some(p)
        {
            pairs.push([p, q]);
        }
    }
    pairs
}

/// The T-junction edges: from each chain end, the Delaunay neighbour most nearly straight
/// ahead of it (the nearest of equally straight ones) that already has two edges and is
/// at most `reach` times as far as the end's edge is long, where one of the edges there
/// runs across (not along) the end's direction.
pub(crate) fn junctions(t: &Triangulation, links: &Links, reach: f64) -> Vec<[VertexId; 2]> {
    let mut joins = Vec::new();
    for (p, a) in chain_ends(t, links) {
        let (at, back) = (t.point(p), t.point(a));
        let direction = [at[0] - back[0], at[1] - back[1]];
        // The end runs across the stroke at q when one of q's two edges crosses its
        // direction (either edge, so a corner of the stroke at q counts, and the answer
        // does not depend on which edge was linked first).
        let across = |q: VertexId| {
            let there = t.point(q);
            links.first_two(q).into_iter().flatten().any(|u| {
                let other = t.point(u);
                cosine(direction, [other[0] - there[0], other[1] - there[1]]).abs() < 0.8
            })
        };
        // The candidate most nearly straight ahead (a greedy chain can turn a corner at
        // the junction sample, leaving the stroke that meets it an end pointing at it);
        // equally straight ones by distance, then by coordinates.
        let ahead = |q: VertexId| {
            let there = t.point(q);
            cosine(direction, [there[0] - at[0], there[1] - at[1]])
        };
        let best = t
            .neighbors(p)
            .into_iter()
            .filter(|&q| q != a && links.degree(q) == 2)
            .filter(|&q| angle(back, at, t.point(q)) == Angle::Obtuse)
            .filter(|&q| !longer(t, [p, q], reach, [p, a]))
            .min_by(|&x, &y| {
                let (px, py) = (t.point(x), t.point(y));
                ahead(y)
                    .total_cmp(&ahead(x))
                    .then_with(|| nearer(distance_order(at, px, py), px, py))
            });
        if let Some(q) = best.filter(|&q| across(q)) {
            joins.push([p, q]);
        }
    }
    joins
}

/// A distance comparison with ties broken by coordinates.
fn nearer(order: Ordering, a: [f64; 2], b: [f64; 2]) -> Ordering {
    order.then_with(|| lexicographic(a, b))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(points: &[[f64; 2]]) -> CurveReconstruction {
        strokes(
            &Triangulation::new(points).unwrap(),
            &StrokeOptions::default(),
        )
    }

    #[test]
    fn a_t_junction_is_joined() {
        // A horizontal stroke and a vertical one ending on its middle sample.
        let mut points: Vec<[f64; 2]> = (0..11).map(|i| [i as f64, 0.0]).collect();
        points.extend((1..6).map(|i| [5.0, i as f64 * 1.1]));
        let r = run(&points);
        assert_eq!(r.edges.len(), 15, "{:?}", r.edges);
        assert_eq!(r.curves.branch_vertices, [VertexId::from_index(5)]);
    }

    #[test]
    fn a_slanted_junction_joins_the_straight_way() {
        // A branch leaving the bar's middle sample at 60°: the greedy growth gives the
        // middle sample the branch and one side of the bar, so the other side's end points
        // at it and joins it (not the branch's first sample, which is nearer).
        let s = crate::synth::drawn::t_junction(20, 60.0, 1);
        let r = run(&s.points);
        let score = crate::synth::score::score_curves(&s.truth, &r.index_edges());
        assert!(score.is_exact(), "{score:?}");
    }

    #[test]
    fn a_stroke_that_stops_short_is_not_joined() {
        // The stem ends two of its spacings above the bar: it stops short.
        let mut points: Vec<[f64; 2]> = (0..21).map(|i| [i as f64 * 0.1, 0.0]).collect();
        points.extend((2..11).map(|i| [1.0, i as f64 * 0.1]));
        let r = run(&points);
        assert_eq!(r.edges.len(), 28, "{:?}", r.edges);
        assert!(r.curves.branch_vertices.is_empty());
    }

    #[test]
    fn a_dashed_circle_closes_and_two_strokes_in_line_stay_apart() {
        // Eight dashes of six samples 0.1 apart round a circle, 0.3 between dashes: the
        // bridges close one loop.
        let radius = 8.0 * (5.0 * 0.1 + 0.3) / std::f64::consts::TAU;
        let points: Vec<[f64; 2]> = (0..8)
            .flat_map(|dash| (0..6).map(move |i| dash as f64 * 0.8 + i as f64 * 0.1))
            .map(|s| (s / radius).sin_cos())
            .map(|(sin, cos)| [radius * cos, radius * sin])
            .collect();
        let r = run(&points);
        assert_eq!(r.edges.len(), 48);
        assert!(r.curves.curves.len() == 1 && r.curves.curves[0].closed);
        // Two strokes in line, 0.3 apart end to end: a bridge would close no loop.
        let points: Vec<[f64; 2]> = (0..11)
            .map(|i| i as f64 * 0.1)
            .chain((0..11).map(|i| 1.3 + i as f64 * 0.1))
            .map(|x| [x, 0.0])
            .collect();
        let r = run(&points);
        assert_eq!(r.edges.len(), 20);
        assert_eq!(r.curves.curves.len(), 2);
    }

    #[test]
    fn far_stroke_ends_stay_open() {
        // Two parallel strokes, 3 spacings apart: no edge between them.
        let mut points: Vec<[f64; 2]> = (0..10).map(|i| [i as f64, 0.0]).collect();
        points.extend((0..10).map(|i| [i as f64, 3.0]));
        let r = run(&points);
        assert_eq!(r.edges.len(), 18);
        assert_eq!(r.curves.curves.len(), 2);
    }

    #[test]
    fn a_square_keeps_its_corners() {
        let mut points = Vec::new();
        for i in 0..6 {
            let s = i as f64;
            points.extend([[s, 0.0], [6.0, s], [6.0 - s, 6.0], [0.0, 6.0 - s]]);
        }
        let r = run(&points);
        assert_eq!(r.edges.len(), 24);
        assert_eq!(r.curves.curves.len(), 1);
        assert!(r.curves.curves[0].closed);
    }
}
