//! The HNN-crust (Ohrhallinger, Mitchell & Wimmer, *Curve reconstruction with many fewer
//! samples*, SGP 2016): nearest-neighbour edges first, then half-neighbour edges only where
//! a vertex still lacks its second edge, never giving a vertex a third.

use super::crust::CurveReconstruction;
use super::links::{Links, longer, sort_by_length};
use super::nn_crust::{NeighbourOptions, neighbours};
use super::strokes::StrokeOptions;
use crate::delaunay::{Triangulation, VertexId};
use crate::geometry::{Angle, angle, distance_order, lexicographic};

/// The HNN-crust of the samples of `t`.
///
/// 1. Every sample is joined to its nearest neighbour (a Delaunay neighbour).
/// 2. Every sample that has exactly one edge after step 1 proposes its half-neighbour: the
///    nearest Delaunay neighbour `r` with the angle `q, p, r` at least 90°, `q` being its
///    one neighbour. The proposals are taken shortest first, each only while both its
///    ends have fewer than two edges.
///
/// Where NN-crust joins every sample to its half-neighbour (so a sample that is the
/// half-neighbour of several gets more than two edges, and every stroke end gets an edge
/// to whatever lies beyond it), the HNN-crust adds a half-neighbour edge only to complete a
/// vertex of degree one and only into a vertex of degree below two; the paper proves it
/// exact for ρ-samples with ρ < 0.9 (which admits ε-samples with ε < 0.47) and shows it
/// keeps sharp corners and open ends in practice. This module is written from the
/// paper's description; it is not a port of the authors' code.
///
/// Ties in distance are broken by coordinates (never by index) and the angle test is
/// exact, so the result does not depend on the order of the input.
///
/// Two stroke ends facing each other across a gap (the opening of an arc) can still be
/// each other's half-neighbours and get joined; [`hnn_crust_with`] with
/// [`open_ends`](NeighbourOptions::open_ends) refuses such edges.
///
/// # Complexity
/// A pass over the Delaunay neighbours and a sort of at most n proposals: O(n log n)
/// after the triangulation.
///
/// # Example
/// ```
/// use outliner::delaunay::Triangulation;
/// use outliner::reconstruct::hnn_crust::hnn_crust;
/// # fn main() -> Result<(), Box<dyn std::error::Error>> {
/// // 12 points on a circle: one closed curve.
/// let points: Vec<[f64; 2]> = (0..12)
///     .map(|i| (i as f64 * std::f64::consts::TAU / 12.0).sin_cos())
///     .map(|(s, c)| [c, s])
///     .collect();
/// let r = hnn_crust(&Triangulation::new(&points)?);
/// assert_eq!(r.edges.len(), 12);
/// assert!(r.curves.curves.len() == 1 && r.curves.curves[0].closed);
/// # Ok(())
/// # }
/// ```
pub fn hnn_crust(t: &Triangulation) -> CurveReconstruction {
    hnn_crust_with(t, &NeighbourOptions::default())
}

/// The HNN-crust of the samples of `t` with `options`: [`hnn_crust`] by default.
///
/// With [`open_ends`](NeighbourOptions::open_ends) (not in the paper) a half-neighbour
/// edge is refused when it is more than [`StrokeOptions::gap`] times as long as the edge
/// already at each of its ends that has one: the gap between two stroke ends, not the
/// next stretch of a curve. It can cut a true edge only where a stretch is sampled 2.5
/// times more sparsely than at both its ends.
///
/// # Example
/// ```
/// use outliner::delaunay::Triangulation;
/// use outliner::reconstruct::hnn_crust::{hnn_crust, hnn_crust_with};
/// use outliner::reconstruct::nn_crust::NeighbourOptions;
/// # fn main() -> Result<(), Box<dyn std::error::Error>> {
/// // A U of two long arms 0.1 apart along, their ends 0.6 apart across the opening.
/// let mut points: Vec<[f64; 2]> = (0..=10).map(|i| [0.0, i as f64 * 0.1]).collect();
/// points.extend((1..6).map(|i| [i as f64 * 0.1, 0.0]));
/// points.extend((0..=10).map(|i| [0.6, i as f64 * 0.1]));
/// let t = Triangulation::new(&points)?;
/// assert!(hnn_crust(&t).curves.curves[0].closed);
/// let open = hnn_crust_with(&t, &NeighbourOptions::default().with_open_ends(true));
/// assert!(!open.curves.curves[0].closed);
/// # Ok(())
/// # }
/// ```
pub fn hnn_crust_with(t: &Triangulation, options: &NeighbourOptions) -> CurveReconstruction {
    let n = t.points().len();
    let mut links = Links::new(n);
    let mut around = Vec::new();
    let vertices: Vec<VertexId> = (0..n)
        .filter(|&i| t.is_vertex(i))
        .map(VertexId::from_index)
        .collect();
    for &p in &vertices {
        neighbours(t, p, &mut around);
        if let Some(q) = nearest(t, p, around.iter().copied())
            && !links.linked(p, q)
        {
            links.link(p, q);
        }
    }
    let mut proposals = Vec::new();
    for &p in &vertices {
        if links.degree(p) != 1 {
            continue;
        }
        let Some(q) = links.first_neighbour(p) else {
            continue;
        };
        neighbours(t, p, &mut around);
        let (at, towards) = (t.point(p), t.point(q));
        let ahead = around
            .iter()
            .copied()
            .filter(|&r| angle(towards, at, t.point(r)) != Angle::Acute);
        if let Some(r) = nearest(t, p, ahead) {
            proposals.push([p, r]);
        }
    }
    sort_by_length(t, &mut proposals);
    let gap = StrokeOptions::default().gap;
    // Longer than `gap` times the edge already at each end that has one: the gap between
    // two stroke ends, not the next stretch of a curve.
    let across_a_gap = |links: &Links, p: VertexId, r: VertexId| {
        [p, r].into_iter().all(|v| match links.first_neighbour(v) {
            Some(u) => longer(t, [p, r], gap, [v, u]),
            None => true,
        })
    };
    for [p, r] in proposals {
        if links.degree(p) < 2
            && links.degree(r) < 2
            && !links.linked(p, r)
            && !(options.open_ends && across_a_gap(&links, p, r))
        {
            links.link(p, r);
        }
    }
    CurveReconstruction::from_edges(links.into_edges())
}

/// The nearest of `candidates` to `p`; equally near ones by coordinates.
pub(crate) fn nearest(
    t: &Triangulation,
    p: VertexId,
    candidates: impl Iterator<Item = VertexId>,
) -> Option<VertexId> {
    let at = t.point(p);
    candidates.min_by(|&a, &b| {
        let (pa, pb) = (t.point(a), t.point(b));
        distance_order(at, pa, pb).then_with(|| lexicographic(pa, pb))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_open_arc_gets_no_closing_edge() {
        let points: Vec<[f64; 2]> = (0..9)
            .map(|i| (i as f64 * 0.35).sin_cos())
            .map(|(s, c)| [c, s])
            .collect();
        let r = hnn_crust(&Triangulation::new(&points).unwrap());
        assert_eq!(r.edges.len(), 8);
        assert!(!r.curves.curves[0].closed);
    }

    #[test]
    fn no_vertex_gets_a_third_half_neighbour_edge() {
        // NN-crust gives the centre three edges (it is everyone's half-neighbour)...
        let points = [
            [0.0, 0.0],
            [1.0, 0.0],
            [-1.0, 0.1],
            [-1.0, -0.1],
            [2.0, 0.0],
        ];
        let r = hnn_crust(&Triangulation::new(&points).unwrap());
        assert!(r.curves.branch_vertices.is_empty(), "{:?}", r.edges);
    }
}
