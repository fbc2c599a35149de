//! The crust (Amenta, Bern & Eppstein 1998): curve reconstruction from the Delaunay
//! triangulation of the samples together with their Voronoi vertices.
//!
//! Also home of [`CurveReconstruction`], the result shared with
//! [`nn_crust`](super::nn_crust).

mod local;

use super::boundary::{Curves, curves};
use crate::delaunay::{Triangulation, TriangulationError, VertexId};
use crate::geometry::{Point, lexicographic};
use crate::parallel;

/// A curve reconstruction: the chosen Delaunay edges and the curves they form.
///
/// # Example
/// ```
/// use outliner::delaunay::VertexId;
/// use outliner::reconstruct::crust::CurveReconstruction;
/// let v = VertexId::from_index;
/// let r = CurveReconstruction::from_edges(vec![[v(2), v(0)], [v(0), v(1)], [v(1), v(2)]]);
/// assert_eq!(r.edges, [[v(0), v(1)], [v(0), v(2)], [v(1), v(2)]]); // i < j, sorted
/// assert_eq!(r.curves.curves.len(), 1);
/// assert!(r.curves.curves[0].closed);
/// assert_eq!(r.components(), 1);
/// ```
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct CurveReconstruction {
    /// The edges, each once as `[i, j]` with `i < j` (input indices), sorted.
    pub edges: Vec<[VertexId; 2]>,
    /// The edges assembled into ordered curves, with the vertices of degree above two.
    pub curves: Curves,
}

impl CurveReconstruction {
    /// The reconstruction made of `edges` (any order and orientation; repeats dropped),
    /// assembled into curves by [`boundary::curves`](super::boundary::curves).
    ///
    /// ```
    /// use outliner::delaunay::VertexId;
    /// use outliner::reconstruct::crust::CurveReconstruction;
    /// let v = VertexId::from_index;
    /// let r = CurveReconstruction::from_edges(vec![[v(3), v(1)], [v(1), v(3)], [v(1), v(2)]]);
    /// assert_eq!(r.index_edges(), [[1, 2], [1, 3]]);
    /// assert_eq!(r.curves.curves[0].vertices, [v(2), v(1), v(3)]);
    /// ```
    pub fn from_edges(mut edges: Vec<[VertexId; 2]>) -> CurveReconstruction {
        for e in &mut edges {
            if e[0] > e[1] {
                e.swap(0, 1);
            }
        }
        parallel::sort_unstable(&mut edges);
        edges.dedup();
        let curves = curves(&edges);
        CurveReconstruction { edges, curves }
    }

    /// The edges as pairs of input indices, for scoring and output.
    pub fn index_edges(&self) -> Vec<[usize; 2]> {
        self.edges.iter().map(|e| e.map(VertexId::index)).collect()
    }

    /// The number of connected components of the edge graph (vertices without an edge
    /// are not counted).
    pub fn components(&self) -> usize {
        let mut ids: Vec<VertexId> = self.edges.iter().flatten().copied().collect();
        ids.sort_unstable();
        ids.dedup();
        let slot = |v: VertexId| ids.binary_search(&v).unwrap_or(0);
        let mut parent: Vec<usize> = (0..ids.len()).collect();
        fn root(parent: &mut [usize], mut i: usize) -> usize {
            while parent[i] != i {
                parent[i] = parent[parent[i]];
                i = parent[i];
            }
            i
        }
        let mut components = ids.len();
        for &[a, b] in &self.edges {
            let (ra, rb) = (root(&mut parent, slot(a)), root(&mut parent, slot(b)));
            if ra != rb {
                parent[ra.max(rb)] = ra.min(rb);
                components -= 1;
            }
        }
        components
    }
}

/// Why a crust could not be computed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CrustError {
    /// The triangulation of the samples and their Voronoi vertices could not be built:
    /// together they are more points than a triangulation can index.
    #[error("the samples with their Voronoi vertices cannot be triangulated: {0}")]
    Triangulation(#[source] TriangulationError),
}

/// A crust with an account of the Voronoi vertices that went into it.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct CrustReport {
    /// The crust's edges and curves.
    pub reconstruction: CurveReconstruction,
    /// Voronoi vertices computed: one per Delaunay triangle of the samples.
    pub voronoi_vertices: usize,
    /// Voronoi vertices that coincide exactly with a sample (merged onto the sample, so
    /// they add nothing to the triangulation).
    pub on_samples: usize,
    /// Voronoi vertices that coincide exactly with another Voronoi vertex.
    pub coincident: usize,
    /// Voronoi vertices left out because a coordinate is not finite: the circumcenter of a
    /// hull sliver so flat, or of samples so far apart, that it overflowed.
    pub unrepresentable: usize,
}

/// The crust of the samples of `t`: the edges of the Delaunay triangulation of the
/// samples S together with their Voronoi vertices V that join two samples.
///
/// See [`crust_report`] for the account of the Voronoi vertices.
///
/// # Errors
/// [`CrustError::Triangulation`] when the second triangulation is needed and S and V
/// together are more than [`MAX_POINTS`](crate::delaunay::MAX_POINTS) points.
///
/// # Algorithm
/// Amenta, Bern & Eppstein, *The crust and the β-skeleton: combinatorial curve
/// reconstruction* (Graphical Models and Image Processing 60, 1998): for an ε-sample of
/// smooth closed curves with ε < 0.252 the crust contains exactly the edges between samples
/// adjacent along a curve. V is [`Triangulation::voronoi`]'s circumcenters. Each edge of
/// the samples' triangulation is decided on its own, exactly, as DT(S ∪ V) would decide it
/// (the module `local`: a left and a right point of S ∪ V that block every circle through
/// its ends reject it, a circle through its ends shown empty by a uniform grid of V keeps
/// it); only inputs beyond 2^±400 and edges whose circle covers too much of the grid take
/// the second triangulation of S ∪ V. Both are exact, so the only floating-point step is
/// the circumcenters themselves.
///
/// Degeneracies, decided as follows:
/// - every point of the second triangulation carries its role (sample or Voronoi
///   vertex); a Voronoi vertex that coincides exactly with a sample (possible only through
///   the rounding of a circumcenter) is merged with it, and the vertex that stands for both
///   is the sample, whichever of the two the merge kept, so a Voronoi vertex is never taken
///   for a sample and a sample never lost;
/// - Voronoi vertices that coincide with each other are merged (the set S ∪ V is the same);
/// - duplicate samples stay merged as in `t` (edges name the kept index);
/// - every finite Voronoi vertex is kept, however far away. The far ones (up to
///   10⁴ diameters away in a dense sample) are circumcenters of hull slivers, a sample
///   just inside a hull edge; such a vertex lies in every empty circle of that hull edge,
///   and can be the only thing that removes it (the test `far_voronoi_vertices_are_kept`
///   builds such a case). On the catalogue's samples dropping them changes nothing, but
///   keeping them costs nothing measurable either, because the core's insertion order
///   follows an adaptive Hilbert curve (split at medians, not on a grid), which far points
///   cannot stretch (a fixed grid over the box of S ∪ V once made the crust 50× slower at
///   10⁵ samples, and the cluster of a circle's Voronoi vertices 40× slower at 10⁶). Only
///   a circumcenter that overflowed (a coordinate not finite) is left out: the exact
///   predicates take every finite double;
/// - collinear input has no Voronoi vertex: the crust is the chain of the points.
///
/// # Complexity
/// The circumcenters, a grid of them and a few predicates per edge: 0.6 to 1.0 times the
/// triangulation of the samples at 10⁵ samples of the catalogue's curves, 1.5 to 2.4 at
/// 10⁶ (`examples/crust_bench.rs`). Where the fallback runs, one Delaunay triangulation of
/// about 3n points (n samples, up to 2n Voronoi vertices), O(n log n) expected: 3 to 5
/// times.
///
/// # Example
/// ```
/// use outliner::delaunay::Triangulation;
/// use outliner::reconstruct::crust::crust;
/// # fn main() -> Result<(), Box<dyn std::error::Error>> {
/// // 40 points on an ellipse: the crust joins each to its two neighbours along it.
/// let points: Vec<[f64; 2]> = (0..40)
///     .map(|i| (i as f64 * std::f64::consts::TAU / 40.0).sin_cos())
///     .map(|(s, c)| [2.0 * c, s])
///     .collect();
/// let t = Triangulation::new(&points)?;
/// let c = crust(&t)?;
/// assert_eq!(c.edges.len(), 40);
/// assert_eq!(c.curves.curves.len(), 1);
/// assert!(c.curves.curves[0].closed && c.curves.branch_vertices.is_empty());
/// # Ok(())
/// # }
/// ```
pub fn crust(t: &Triangulation) -> Result<CurveReconstruction, CrustError> {
    reconstruct(t).map(|(reconstruction, _)| reconstruction)
}

/// The crust and the circumcenters it was computed from, by triangle index (not finite
/// for ghost triangles; none for collinear input).
fn reconstruct(t: &Triangulation) -> Result<(CurveReconstruction, Vec<Point>), CrustError> {
    if t.is_collinear() {
        return Ok((
            CurveReconstruction::from_edges(t.edges().collect()),
            Vec::new(),
        ));
    }
    let centers = local::centers(t);
    let reconstruction = match local::decide(t, &centers) {
        Some(edges) => CurveReconstruction::from_edges(edges),
        None => {
            let vertices: Vec<Point> = t.triangle_ids().map(|tri| centers[tri.index()]).collect();
            with_vertices(t, &vertices)?
        }
    };
    Ok((reconstruction, centers))
}

/// The crust, with an account of the Voronoi vertices: how many there were, how many
/// coincided with samples or with each other, and how many were too far away to keep.
///
/// # Errors
/// As [`crust`].
///
/// # Example
/// ```
/// use outliner::delaunay::Triangulation;
/// use outliner::reconstruct::crust::crust_report;
/// # fn main() -> Result<(), Box<dyn std::error::Error>> {
/// // A square: its two triangles have the same circumcenter, the centre.
/// let t = Triangulation::new(&[[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]])?;
/// let report = crust_report(&t)?;
/// assert_eq!(report.voronoi_vertices, 2);
/// assert_eq!(report.coincident, 1); // merged: S ∪ V has five points
/// assert_eq!((report.on_samples, report.unrepresentable), (0, 0));
/// assert_eq!(report.reconstruction.edges.len(), 4); // the centre cuts both diagonals
/// assert!(report.reconstruction.curves.curves[0].closed);
/// # Ok(())
/// # }
/// ```
pub fn crust_report(t: &Triangulation) -> Result<CrustReport, CrustError> {
    let (reconstruction, centers) = reconstruct(t)?;
    let vertices = t.triangle_ids().map(|tri| centers[tri.index()]);
    let (finite, unrepresentable): (Vec<Point>, Vec<Point>) =
        vertices.partition(|v| v.iter().all(|c| c.is_finite()));
    let voronoi_vertices = finite.len() + unrepresentable.len();
    let (on_samples, coincident) = coincidences(t, finite);
    Ok(CrustReport {
        reconstruction,
        voronoi_vertices,
        on_samples,
        coincident,
        unrepresentable: unrepresentable.len(),
    })
}

/// Of the (finite) Voronoi `vertices`: how many coincide with a sample, and how many with
/// another Voronoi vertex and no sample (all but one of each such group).
fn coincidences(t: &Triangulation, mut vertices: Vec<Point>) -> (usize, usize) {
    let mut samples: Vec<Point> = t.points().to_vec();
    parallel::sort_unstable_by(&mut samples, |a, b| lexicographic(*a, *b));
    parallel::sort_unstable_by(&mut vertices, |a, b| lexicographic(*a, *b));
    let (mut on_samples, mut coincident) = (0, 0);
    for group in vertices.chunk_by(|a, b| a == b) {
        if samples
            .binary_search_by(|s| lexicographic(*s, group[0]))
            .is_ok()
        {
            on_samples += group.len();
        } else {
            coincident += group.len() - 1;
        }
    }
    (on_samples, coincident)
}

/// The crust of the samples of `t` (not collinear) with `vertices` for their Voronoi
/// vertices, from the triangulation of both: the general way, for the inputs and edges the
/// local decision leaves open.
fn with_vertices(t: &Triangulation, vertices: &[Point]) -> Result<CurveReconstruction, CrustError> {
    let samples: Vec<VertexId> = (0..t.points().len())
        .filter(|&i| t.is_vertex(i))
        .map(VertexId::from_index)
        .collect();
    // Every point of S ∪ V with its role: `Some(sample)` or `None` for a Voronoi vertex.
    let mut points: Vec<Point> = Vec::with_capacity(samples.len() + vertices.len());
    let mut role: Vec<Option<VertexId>> = Vec::with_capacity(points.capacity());
    for &v in &samples {
        points.push(t.point(v));
        role.push(Some(v));
    }
    for &v in vertices {
        if v.iter().all(|c| c.is_finite()) {
            points.push(v);
            role.push(None);
        }
    }
    let both = Triangulation::new(&points).map_err(CrustError::Triangulation)?;
    // A sample that coincides with a Voronoi vertex is merged with it; the samples come
    // first, so the sample is kept, but whichever is kept, the vertex that stands for both
    // is the sample.
    for &[merged, kept] in both.duplicates() {
        if let Some(sample) = role[merged] {
            role[kept] = Some(sample);
        }
    }
    let edges: Vec<[VertexId; 2]> = both
        .edges()
        .filter_map(|[a, b]| Some([role[a.index()]?, role[b.index()]?]))
        .collect();
    Ok(CurveReconstruction::from_edges(edges))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn collinear_input_is_its_chain() {
        let t = Triangulation::new(&[[0.0, 0.0], [2.0, 2.0], [1.0, 1.0], [3.0, 3.0]]).unwrap();
        let c = crust(&t).unwrap();
        let v = VertexId::from_index;
        assert_eq!(c.edges, [[v(0), v(2)], [v(1), v(2)], [v(1), v(3)]]);
        assert_eq!(c.curves.curves.len(), 1);
        assert!(!c.curves.curves[0].closed);
    }

    #[test]
    fn tiny_inputs() {
        for points in [vec![], vec![[1.0, 1.0]], vec![[0.0, 0.0], [1.0, 0.0]]] {
            let t = Triangulation::new(&points).unwrap();
            let c = crust(&t).unwrap();
            assert_eq!(c.edges.len(), points.len().saturating_sub(1));
        }
        // Three points: one triangle, its circumcenter added; a right triangle's
        // circumcenter is the hypotenuse's midpoint, which cuts the hypotenuse.
        let t = Triangulation::new(&[[0.0, 0.0], [2.0, 0.0], [0.0, 2.0]]).unwrap();
        let c = crust(&t).unwrap();
        let v = VertexId::from_index;
        assert_eq!(c.edges, [[v(0), v(1)], [v(0), v(2)]]);
    }

    /// A hull sliver: p' lies just inside the hull edge pq, so the circumcenter of
    /// (p, p', q) is about 50 000 diameters away. That far vertex is the one that removes
    /// pq from the crust; without it pq would come back. So far vertices are kept.
    #[test]
    fn far_voronoi_vertices_are_kept() {
        let points = [[0.0, 0.0], [1.0, 0.0], [0.01, -1e-7], [0.5, -1.0]];
        let t = Triangulation::new(&points).unwrap();
        let v = VertexId::from_index;
        let voronoi = t.voronoi();
        let far = voronoi.vertices().iter().filter(|p| p[1] > 1e4).count();
        assert_eq!(far, 1, "{:?}", voronoi.vertices());
        let all = crust_report(&t).unwrap();
        assert_eq!(all.unrepresentable, 0);
        assert!(!all.reconstruction.edges.contains(&[v(0), v(1)]));
        let near: Vec<Point> = voronoi
            .vertices()
            .iter()
            .copied()
            .filter(|p| p[1] <= 1e4)
            .collect();
        let dropped = with_vertices(&t, &near).unwrap();
        assert!(dropped.edges.contains(&[v(0), v(1)]));
    }

    /// A Voronoi vertex that lands exactly on a sample (possible only through the rounding
    /// of a circumcenter) merges with it, whichever the insertion order keeps, and the
    /// sample stays a sample: the result is as without that vertex.
    #[test]
    fn a_voronoi_vertex_on_a_sample_is_not_a_sample() {
        let points: Vec<Point> = (0..30)
            .map(|i| (i as f64 * std::f64::consts::TAU / 30.0).sin_cos())
            .map(|(s, c)| [1.5 * c + 0.1, s])
            .collect();
        let t = Triangulation::new(&points).unwrap();
        let voronoi = t.voronoi();
        let plain = with_vertices(&t, voronoi.vertices()).unwrap();
        assert_eq!(coincidences(&t, voronoi.vertices().to_vec()).0, 0);
        assert_eq!(plain.edges.len(), 30);
        for k in [0, 7, 29] {
            let mut vertices = voronoi.vertices().to_vec();
            vertices.insert(k % vertices.len(), points[k]);
            vertices.push(points[k]);
            assert_eq!(coincidences(&t, vertices.clone()).0, 2, "sample {k}");
            let with = with_vertices(&t, &vertices).unwrap();
            assert_eq!(with, plain, "sample {k}");
        }
    }

    /// The crust decided edge by edge is the crust of the second triangulation, and is
    /// decided locally (no fallback), on random points, rounded (tied) points, grids,
    /// cocircular points and curve samples.
    #[test]
    fn the_local_decision_is_the_second_triangulation() {
        let mut random = crate::geometry::xorshift(7);
        let mut uniform = move |scale: f64| (random() >> 11) as f64 / (1u64 << 53) as f64 * scale;
        let mut sets: Vec<Vec<Point>> = Vec::new();
        for n in [4, 5, 8, 20, 100, 500]
            .into_iter()
            .chain((0..120).map(|k| 30 + 7 * k))
        {
            sets.push((0..n).map(|_| [uniform(1.0), uniform(1.0)]).collect());
            sets.push(
                (0..n)
                    .map(|_| [uniform(8.0).round(), uniform(8.0).round()])
                    .collect(),
            );
            sets.push(
                (0..n)
                    .map(|i| (i as f64 * std::f64::consts::TAU / n as f64).sin_cos())
                    .map(|(s, c)| [c, s])
                    .collect(),
            );
        }
        for side in [3, 4, 7, 12] {
            sets.push(
                (0..side * side)
                    .map(|i| [(i % side) as f64, (i / side) as f64])
                    .collect(),
            );
        }
        for name in ["rose", "two-blobs", "spiral", "star"] {
            let shape = crate::synth::shapes::shape(name).unwrap();
            for n in [40, 300, 2000] {
                let s = crate::synth::sample::sample_curves(
                    &shape,
                    &crate::synth::sample::CurveSampling::count(n).seed(3),
                )
                .unwrap();
                sets.push(s.points);
            }
        }
        for (k, points) in sets.iter().enumerate() {
            let t = Triangulation::new(points).unwrap();
            if t.is_collinear() {
                continue;
            }
            let centers = local::centers(&t);
            let local = local::decide(&t, &centers)
                .map(CurveReconstruction::from_edges)
                .unwrap_or_else(|| panic!("set {k} ({} points) left undecided", points.len()));
            let vertices: Vec<Point> = t.triangle_ids().map(|tri| centers[tri.index()]).collect();
            let full = with_vertices(&t, &vertices).unwrap();
            assert_eq!(local.edges, full.edges, "set {k} ({} points)", points.len());
        }
    }
}
