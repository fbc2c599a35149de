//! The NN-crust (Dey & Kumar 1999): each sample joined to its nearest neighbour and to its
//! nearest "half-neighbour" on the other side, all read off the Delaunay triangulation.

use super::crust::CurveReconstruction;
use super::links::{Links, longer};
use super::strokes::{StrokeOptions, close_gaps, junctions};
use crate::delaunay::{Triangulation, VertexId};
use crate::geometry::{Angle, angle, distance_order, lexicographic};
use crate::parallel;
use std::cmp::Ordering;

/// Options of [`nn_crust_with`] and of
/// [`hnn_crust_with`](super::hnn_crust::hnn_crust_with).
///
/// The default is the published method. `open_ends` adds a rule of this crate's own that
/// keeps the ends of open strokes open (see [`nn_crust_with`] and
/// [`hnn_crust_with`](super::hnn_crust::hnn_crust_with) for what it does to each).
///
/// ```
/// use outliner::reconstruct::nn_crust::NeighbourOptions;
/// assert!(!NeighbourOptions::default().open_ends);
/// assert!(NeighbourOptions::default().with_open_ends(true).open_ends);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct NeighbourOptions {
    /// Keep stroke ends open (off: the published method).
    pub open_ends: bool,
}

impl NeighbourOptions {
    /// These options with `open_ends` set to `on`.
    pub fn with_open_ends(mut self, on: bool) -> NeighbourOptions {
        self.open_ends = on;
        self
    }
}

/// The NN-crust of the samples of `t` (Dey and Kumar's): for each sample p, the edge pq
/// to its nearest neighbour q, and the shortest edge pr with ∠qpr ≥ 90° (the
/// half-neighbour edge) where there is one.
///
/// Both edges are Delaunay edges (a nearest neighbour and a half-neighbour are Delaunay
/// neighbours), so only the neighbours of p in `t` are examined.
///
/// Decisions, all exact:
/// - distances are compared with [`distance_order`] (no rounding of squared distances);
///   among equally near neighbours the lexicographically smallest point wins (by its
///   coordinates, not its place in the input, so the result does not depend on the
///   input's order), for the nearest neighbour and for the half-neighbour alike;
/// - the angle test ∠qpr ≥ 90° is [`angle`]`(q, p, r) != Acute`, the exact sign of
///   (q − p) · (r − p) ≤ 0, so a right angle counts;
/// - duplicate samples are merged as in `t` (the edges name the kept index); collinear input
///   gives the chain of the points.
///
/// A sample can be the nearest neighbour of several others, so a vertex may have more than
/// two edges on arbitrary input (they are reported as branch vertices); on an ε-sample with
/// ε < 1/3 every vertex has exactly two. At the end of an open curve the half-neighbour is
/// whatever lies beyond the end, so Dey and Kumar's rule adds an edge (and a branch vertex)
/// at nearly every stroke end; [`nn_crust_with`] with
/// [`open_ends`](NeighbourOptions::open_ends) keeps them open.
///
/// # Algorithm
/// Dey & Kumar, *A simple provable algorithm for curve reconstruction* (SODA 1999): for an
/// ε-sample of smooth closed curves with ε < 1/3 the NN-crust is exactly the polygonal
/// reconstruction (each sample joined to its two neighbours along its curve).
///
/// # Complexity
/// One pass over the half-edges of `t`: O(n) after the triangulation.
///
/// # Example
/// ```
/// use outliner::delaunay::{Triangulation, VertexId};
/// use outliner::reconstruct::nn_crust::nn_crust;
/// # fn main() -> Result<(), Box<dyn std::error::Error>> {
/// // Five points along an open arc: a chain, its ends of degree one.
/// let points: Vec<[f64; 2]> = (0..5).map(|i| (i as f64 * 0.3).sin_cos()).map(|(s, c)| [c, s]).collect();
/// let t = Triangulation::new(&points)?;
/// let r = nn_crust(&t);
/// let v = VertexId::from_index;
/// assert_eq!(r.edges, [[v(0), v(1)], [v(1), v(2)], [v(2), v(3)], [v(3), v(4)]]);
/// assert_eq!(r.curves.curves.len(), 1);
/// assert!(!r.curves.curves[0].closed);
/// # Ok(())
/// # }
/// ```
pub fn nn_crust(t: &Triangulation) -> CurveReconstruction {
    nn_crust_with(t, &NeighbourOptions::default())
}

/// The NN-crust of the samples of `t` with `options`: [`nn_crust`] by default.
///
/// With [`open_ends`](NeighbourOptions::open_ends) a half-neighbour edge pr is kept only
/// where r agrees: it chose p too (as its nearest neighbour or its half-neighbour), or it
/// has no half-neighbour of its own (one edge chosen, room for another); and, unless p is
/// the nearest neighbour of r, pr is at most [`StrokeOptions::gap`] times the
/// nearest-neighbour edge of p or of r. At the end p of an open curve the half-neighbour
/// is a sample r in the middle of another stretch that has chosen its own two neighbours,
/// or the other end of an arc across its opening: these conditions leave p open. Where
/// the NN-crust is the polygonal reconstruction the agreement changes nothing: every
/// sample has exactly two edges and every edge it chose is one of them, so an edge that r
/// did not choose leaves r only one choice (its other edge), and r agrees. The gap
/// condition cuts a true edge only where a stretch is sampled more than 2.5 times as
/// sparsely as at both its ends. Ends left with one edge are then joined as
/// [`strokes`](super::strokes) joins them: ends that face each other across short gaps
/// where the joins close a loop (a dashed closed curve; see [`StrokeOptions::bridge`]), and an end to the middle of a
/// stroke it runs into (a T-junction: the stroke runs across, it lies ahead within
/// [`StrokeOptions::reach`] times the end's edge).
///
/// # Complexity
/// As [`nn_crust`], plus one pass over the Delaunay neighbours of the stroke ends.
///
/// # Example
/// ```
/// use outliner::delaunay::Triangulation;
/// use outliner::reconstruct::nn_crust::{NeighbourOptions, nn_crust, nn_crust_with};
/// # fn main() -> Result<(), Box<dyn std::error::Error>> {
/// // Two parallel strokes of 11 samples, 0.1 apart along and 0.5 across.
/// let points: Vec<[f64; 2]> = (0..22).map(|i| [(i % 11) as f64 * 0.1, (i / 11) as f64 * 0.5]).collect();
/// let t = Triangulation::new(&points)?;
/// // Dey and Kumar join each end to the end across: one closed loop.
/// let published = nn_crust(&t);
/// assert_eq!(published.edges.len(), 22);
/// assert!(published.curves.curves.len() == 1 && published.curves.curves[0].closed);
/// // With open ends, two open strokes.
/// let open = nn_crust_with(&t, &NeighbourOptions::default().with_open_ends(true));
/// assert_eq!(open.edges.len(), 20);
/// assert_eq!(open.curves.curves.len(), 2);
/// # Ok(())
/// # }
/// ```
pub fn nn_crust_with(t: &Triangulation, options: &NeighbourOptions) -> CurveReconstruction {
    let vertices = vertices_in_mesh_order(t);
    // Each vertex's choice reads the triangulation only: the vertices split over threads.
    let chosen = parallel::map_with(&vertices, Vec::new, |around, &p| {
        neighbours(t, p, around);
        nearest_and_half(t, p, around)
    });
    if !options.open_ends {
        let mut edges: Vec<[VertexId; 2]> = Vec::with_capacity(2 * vertices.len());
        for (&p, (nearest, half)) in vertices.iter().zip(chosen) {
            edges.extend(nearest.into_iter().chain(half).map(|q| [p, q]));
        }
        return CurveReconstruction::from_edges(edges);
    }
    let mut choice: Vec<[Option<VertexId>; 2]> = vec![[None; 2]; t.points().len()];
    for (&p, (nearest, half)) in vertices.iter().zip(chosen) {
        choice[p.index()] = [nearest, half];
    }
    open_ends(t, &vertices, &choice)
}

/// The edges of the NN-crust with open ends (see [`nn_crust_with`]) from each vertex's
/// nearest neighbour and half-neighbour.
fn open_ends(
    t: &Triangulation,
    vertices: &[VertexId],
    choice: &[[Option<VertexId>; 2]],
) -> CurveReconstruction {
    // r agrees to the edge from p when it chose p too, or when it chose one edge only (no
    // half-neighbour: a sharp corner), leaving room for a second.
    let agrees = |r: VertexId, p: VertexId| {
        let [nearest, half] = choice[r.index()];
        half.is_none() || nearest == Some(p) || half == Some(p)
    };
    // Two ends facing each other (each the other's half-neighbour, or one with no
    // half-neighbour: a stroke end beyond a sharp corner) are joined only when their edge is
    // at most `gap` times one of their nearest-neighbour edges: a sparse stretch of one
    // curve, not the gap between two stroke ends.
    let gap = StrokeOptions::default().gap;
    let across_a_gap = |p: VertexId, r: VertexId| {
        let ([Some(q), _], [Some(s), _]) = (choice[p.index()], choice[r.index()]) else {
            return false;
        };
        s != p && longer(t, [p, r], gap, [p, q]) && longer(t, [p, r], gap, [r, s])
    };
    let mut edges: Vec<[VertexId; 2]> = Vec::with_capacity(2 * vertices.len());
    for &p in vertices {
        let [nearest, half] = choice[p.index()];
        edges.extend(nearest.map(|q| [p, q]));
        edges.extend(
            half.filter(|&r| agrees(r, p) && !across_a_gap(p, r))
                .map(|r| [p, r]),
        );
    }
    let agreed = CurveReconstruction::from_edges(edges);
    let mut links = Links::new(t.points().len());
    for &[a, b] in &agreed.edges {
        links.link(a, b);
    }
    let bridges = close_gaps(t, &mut links, StrokeOptions::default().bridge);
    let joins = junctions(t, &links, StrokeOptions::default().reach);
    if joins.is_empty() && bridges == 0 {
        return agreed;
    }
    let mut edges = links.into_edges();
    edges.extend(joins);
    CurveReconstruction::from_edges(edges)
}

/// Every vertex once, in the order the triangles are stored (which follows the
/// construction's space-filling curve, so the walks around consecutive vertices touch
/// nearby memory); input order for collinear input.
fn vertices_in_mesh_order(t: &Triangulation) -> Vec<VertexId> {
    if t.is_collinear() {
        return (0..t.points().len())
            .filter(|&i| t.is_vertex(i))
            .map(VertexId::from_index)
            .collect();
    }
    let mut seen = vec![false; t.points().len()];
    let mut order = Vec::with_capacity(t.vertex_count());
    for tri in t.triangle_ids() {
        for v in t.corners(tri) {
            if !std::mem::replace(&mut seen[v.index()], true) {
                order.push(v);
            }
        }
    }
    order
}

/// The Delaunay neighbours of `p` into `out` (cleared first).
pub(crate) fn neighbours(t: &Triangulation, p: VertexId, out: &mut Vec<VertexId>) {
    out.clear();
    let Some(start) = t.outgoing(p) else {
        out.extend(t.neighbors(p)); // collinear input: the chain
        return;
    };
    let mut h = start;
    loop {
        let q = t.destination(h);
        if !q.is_ghost() {
            out.push(q);
        }
        h = t.twin(h.prev());
        if h == start {
            return;
        }
    }
}

/// The nearest of `around` to `p`, and the nearest of those making an angle of at least
/// 90° with it at `p`; ties go to the lexicographically smaller point.
fn nearest_and_half(
    t: &Triangulation,
    p: VertexId,
    around: &[VertexId],
) -> (Option<VertexId>, Option<VertexId>) {
    let at = t.point(p);
    let nearer = |a: VertexId, b: VertexId| {
        distance_order(at, t.point(a), t.point(b))
            .then_with(|| lexicographic(t.point(a), t.point(b)))
            == Ordering::Less
    };
    let nearest_of = |candidates: &mut dyn Iterator<Item = VertexId>| {
        candidates.fold(None, |best: Option<VertexId>, r| match best {
            Some(b) if !nearer(r, b) => Some(b),
            _ => Some(r),
        })
    };
    let Some(q) = nearest_of(&mut around.iter().copied()) else {
        return (None, None);
    };
    let towards = t.point(q);
    let half = nearest_of(
        &mut around
            .iter()
            .copied()
            .filter(|&r| angle(towards, at, t.point(r)) != Angle::Acute),
    );
    (Some(q), half)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn edges(points: &[[f64; 2]]) -> Vec<[usize; 2]> {
        nn_crust(&Triangulation::new(points).unwrap()).index_edges()
    }

    /// The nearest and half-neighbour of point 0.
    fn of_first(points: &[[f64; 2]]) -> (Option<usize>, Option<usize>) {
        let t = Triangulation::new(points).unwrap();
        let p = VertexId::from_index(0);
        let mut around = Vec::new();
        neighbours(&t, p, &mut around);
        let (q, r) = nearest_and_half(&t, p, &around);
        (q.map(VertexId::index), r.map(VertexId::index))
    }

    #[test]
    fn ties_go_to_the_smaller_point() {
        // Point 0 at the centre of a square: all four corners equally near, so the
        // nearest is the lexicographically smallest, (−1, −1); (−1, 1) and (1, −1) make 90°
        // with it and (1, 1) makes 180°, all equally near: (−1, 1).
        let points = [
            [0.0, 0.0],
            [1.0, 1.0],
            [-1.0, 1.0],
            [1.0, -1.0],
            [-1.0, -1.0],
        ];
        assert_eq!(of_first(&points), (Some(4), Some(2)));
        // The same points with the indices of the corners reversed: the same points win.
        let points = [
            [0.0, 0.0],
            [-1.0, -1.0],
            [1.0, -1.0],
            [-1.0, 1.0],
            [1.0, 1.0],
        ];
        assert_eq!(of_first(&points), (Some(1), Some(3)));
    }

    #[test]
    fn right_angles_count_as_half_neighbours() {
        // From 0 the nearest is 1 (along x); 2 is at exactly 90°, 3 (nearer) at less.
        let points = [[0.0, 0.0], [1.0, 0.0], [0.0, 1.5], [0.2, -1.2], [5.0, 5.0]];
        assert_eq!(of_first(&points), (Some(1), Some(2)));
        // With 2 moved a hair past 90° towards 1, 4 is too, so no half-neighbour from
        // the left; 3 is still acute.
        let points = [
            [0.0, 0.0],
            [1.0, 0.0],
            [1e-12, 1.5],
            [0.2, -1.2],
            [5.0, 5.0],
        ];
        assert_eq!(of_first(&points), (Some(1), None));
    }

    #[test]
    fn a_point_can_be_nearest_to_three() {
        // A centre with three spokes of length 1: the centre has degree three.
        let spokes: Vec<[f64; 2]> = (0..3)
            .map(|k| (k as f64 * std::f64::consts::TAU / 3.0).sin_cos())
            .map(|(s, c)| [c, s])
            .collect();
        let points = [[0.0, 0.0], spokes[0], spokes[1], spokes[2]];
        let r = nn_crust(&Triangulation::new(&points).unwrap());
        assert_eq!(r.curves.branch_vertices, [VertexId::from_index(0)]);
    }

    #[test]
    fn degenerate_inputs() {
        assert!(edges(&[]).is_empty());
        assert!(edges(&[[1.0, 2.0]]).is_empty());
        assert_eq!(edges(&[[0.0, 0.0], [1.0, 0.0]]), [[0, 1]]);
        // Collinear: the chain. A duplicate is merged onto its first occurrence.
        let line = [[0.0, 0.0], [3.0, 3.0], [1.0, 1.0], [2.0, 2.0], [1.0, 1.0]];
        assert_eq!(edges(&line), [[0, 2], [1, 3], [2, 3]]);
    }
}
