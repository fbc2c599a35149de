//! The Voronoi diagram as a borrowed view of the triangulation: vertices are circumcenters
//! of the triangles, each site's cell is the ring of circumcenters around it.

use super::ids::{HalfEdgeId, TriangleId, VertexId};
use super::triangulation::Triangulation;
use crate::geometry::{BoundingBox, Point, circle::circumcenter};

/// The Voronoi diagram of a triangulation's sites.
///
/// # Example
/// ```
/// use outliner::delaunay::Triangulation;
/// use outliner::geometry::BoundingBox;
/// # fn main() -> Result<(), Box<dyn std::error::Error>> {
/// let points = [[0.0, 0.0], [2.0, 0.0], [0.0, 2.0], [2.0, 2.0], [1.0, 1.2]];
/// let t = Triangulation::new(&points)?;
/// let voronoi = t.voronoi();
/// assert_eq!(voronoi.vertices().len(), t.triangle_count());
/// let centre = voronoi.cell(t.hull()[0]).unwrap();
/// assert!(centre.rays.is_some()); // a hull site's cell is unbounded
/// let inner = voronoi.cell(outliner::delaunay::VertexId::from_index(4)).unwrap();
/// assert!(inner.rays.is_none() && inner.vertices.len() == 4);
/// let clipped = voronoi.clipped_cell(t.hull()[0], BoundingBox { min: [-1.0, -1.0], max: [3.0, 3.0] });
/// assert!(clipped.len() >= 4);
/// # Ok(())
/// # }
/// ```
#[derive(Debug, Clone)]
pub struct Voronoi<'a> {
    triangulation: &'a Triangulation,
    vertices: Vec<Point>,
    /// The Voronoi vertex of each triangle id; `None` for ghosts.
    vertex_of: Vec<Option<u32>>,
}

/// The Voronoi cell of one site.
#[derive(Debug, Clone, PartialEq)]
pub struct Cell {
    /// The site.
    pub site: VertexId,
    /// Indices into [`Voronoi::vertices`], counter-clockwise around the site.
    pub vertices: Vec<usize>,
    /// For a hull site the cell is unbounded: its boundary comes in from infinity along the
    /// first direction (reversed) to the first vertex, and leaves the last vertex along the
    /// second. Both directions point away from the vertices, outward perpendicular to the
    /// two hull edges at the site.
    pub rays: Option<[Point; 2]>,
}

impl Triangulation {
    /// The dual Voronoi diagram (computes one circumcenter per triangle).
    pub fn voronoi(&self) -> Voronoi<'_> {
        let mut vertices = Vec::with_capacity(self.triangle_count());
        let mut vertex_of = vec![None; self.half_edge_count() / 3];
        for t in self.triangle_ids() {
            vertex_of[t.index()] = Some(vertices.len() as u32);
            let [a, b, c] = self.corners(t).map(|v| self.point(v));
            vertices.push(circumcenter(a, b, c));
        }
        Voronoi {
            triangulation: self,
            vertices,
            vertex_of,
        }
    }
}

impl VertexId {
    /// The vertex of input point `i`.
    ///
    /// # Panics
    /// If `i` does not fit a `u32` id.
    pub fn from_index(i: usize) -> VertexId {
        VertexId(u32::try_from(i).expect("index fits a u32 vertex id"))
    }
}

impl<'a> Voronoi<'a> {
    /// The triangulation it is the dual of.
    pub fn triangulation(&self) -> &'a Triangulation {
        self.triangulation
    }

    /// The Voronoi vertices: the circumcenters of the triangles, in the order of
    /// [`Triangulation::triangle_ids`].
    pub fn vertices(&self) -> &[Point] {
        &self.vertices
    }

    /// The Voronoi vertex of a real triangle.
    pub fn vertex_of(&self, t: TriangleId) -> Option<usize> {
        self.vertex_of
            .get(t.index())
            .copied()
            .flatten()
            .map(|i| i as usize)
    }

    /// The cell of `site`, or `None` for a duplicate point or a collinear input (whose
    /// cells are parallel strips without vertices: use [`clipped_cell`](Self::clipped_cell)).
    pub fn cell(&self, site: VertexId) -> Option<Cell> {
        let t = self.triangulation;
        if t.is_collinear() || !t.is_vertex(site.index()) {
            return None;
        }
        let start = self.first_half_edge(site)?;
        let mut vertices = Vec::new();
        let mut h = start;
        while let Some(v) = self.vertex_of(h.triangle()) {
            vertices.push(v);
            h = t.twin(h.prev());
            if h == start {
                return Some(Cell {
                    site,
                    vertices,
                    rays: None,
                });
            }
        }
        // `start` is the outgoing hull edge site → w and `h` the reversed incoming one.
        let outward = |from: VertexId, to: VertexId| {
            let (a, b) = (t.point(from), t.point(to));
            let ray = [b[1] - a[1], a[0] - b[0]];
            if ray.iter().all(|c| c.is_finite()) {
                ray
            } else {
                // A hull edge longer than the largest double: the same direction, halved.
                [b[1] / 2.0 - a[1] / 2.0, a[0] / 2.0 - b[0] / 2.0]
            }
        };
        let w = t.destination(start);
        let u = t.destination(h);
        Some(Cell {
            site,
            vertices,
            rays: Some([outward(site, w), outward(u, site)]),
        })
    }

    /// An outgoing half-edge of `site`: the outgoing hull edge for a hull site (so the walk
    /// around it meets the real triangles first), any otherwise.
    fn first_half_edge(&self, site: VertexId) -> Option<HalfEdgeId> {
        let t = self.triangulation;
        let start = t.outgoing(site)?;
        let mut h = start;
        loop {
            if !t.is_ghost(h.triangle()) && t.is_ghost(t.twin(h).triangle()) {
                return Some(h);
            }
            h = t.twin(h.prev());
            if h == start {
                return Some(start);
            }
        }
    }

    /// The cell of `site` intersected with `bbox`, as a counter-clockwise polygon (empty
    /// when the cell misses the box or the site is a duplicate). Works for every input,
    /// collinear ones included.
    ///
    /// Computed as the box cut by the bisector half-plane of each Delaunay neighbour, in
    /// floating point: for drawing, not for deciding anything.
    pub fn clipped_cell(&self, site: VertexId, bbox: BoundingBox) -> Vec<Point> {
        let t = self.triangulation;
        if !t.is_vertex(site.index()) {
            return Vec::new();
        }
        let s = t.point(site);
        let mut polygon = vec![
            bbox.min,
            [bbox.max[0], bbox.min[1]],
            bbox.max,
            [bbox.min[0], bbox.max[1]],
        ];
        for q in t.neighbors(site) {
            let q = t.point(q);
            polygon = clip_closer_to(&polygon, s, q);
            if polygon.is_empty() {
                break;
            }
        }
        polygon
    }
}

/// Sutherland–Hodgman: the part of a convex polygon nearer to `s` than to `q`.
///
/// Computed with a normal scaled by a power of two to a length near ½, so that the sides
/// of points near the bisector do not underflow, and, when some coordinate is beyond a
/// quarter of the largest double, on halved coordinates, so that nothing overflows (the
/// box may span the whole range of a double).
fn clip_closer_to(polygon: &[Point], s: Point, q: Point) -> Vec<Point> {
    let far = |p: &Point| p[0].abs() > f64::MAX / 4.0 || p[1].abs() > f64::MAX / 4.0;
    let h = if polygon.iter().chain([&s, &q]).any(far) {
        0.5
    } else {
        1.0
    };
    let (s, q) = ([s[0] * h, s[1] * h], [q[0] * h, q[1] * h]);
    let normal = [q[0] - s[0], q[1] - s[1]];
    let size = normal[0].abs().max(normal[1].abs());
    if size == 0.0 {
        return polygon.to_vec();
    }
    let normal = crate::geometry::circle::scaled(normal, -(size.log2().floor() as i32) - 2);
    let mid = [(s[0] + q[0]) / 2.0, (s[1] + q[1]) / 2.0];
    let side = |p: Point| (p[0] * h - mid[0]) * normal[0] + (p[1] * h - mid[1]) * normal[1];
    let mut out = Vec::with_capacity(polygon.len() + 1);
    for (i, &a) in polygon.iter().enumerate() {
        let b = polygon[(i + 1) % polygon.len()];
        let (da, db) = (side(a), side(b));
        if da <= 0.0 {
            out.push(a);
        }
        if (da < 0.0 && db > 0.0) || (da > 0.0 && db < 0.0) {
            // da and db have opposite signs: their difference overflows only when both
            // are huge, and then their halves do not; halving the smallest subnormals
            // would flush them to 0 (and the fraction to 0 / 0).
            let f = if (da - db).is_finite() {
                da / (da - db)
            } else {
                (da / 2.0) / (da / 2.0 - db / 2.0)
            };
            // A coordinate a and b share is kept exactly (a crossing on a box edge stays on it).
            let between = |x: f64, y: f64| if x == y { x } else { x * (1.0 - f) + y * f };
            out.push([between(a[0], b[0]), between(a[1], b[1])]);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use crate::delaunay::{Triangulation, VertexId};
    use crate::geometry::BoundingBox;

    /// Found by fuzzing (round 4, the shapefile target): sides of the smallest subnormals
    /// were halved to zero, and the crossing fraction came out 0 / 0, a NaN corner.
    #[test]
    fn cells_of_subnormal_sites_are_finite() {
        let points = [
            [0.0, 0.0],
            [0.0, 0.0],
            [0.0, 2.0000000074505806],
            [2.5e-323, 0.0],
            [0.0, 5.31017013e-315],
        ];
        let t = Triangulation::new(&points).unwrap();
        let bounds = BoundingBox::of(&points).unwrap();
        for i in 0..points.len() {
            let cell = t.voronoi().clipped_cell(VertexId::from_index(i), bounds);
            assert!(
                cell.iter().flatten().all(|c| c.is_finite()),
                "{i}: {cell:?}"
            );
        }
    }

    /// Found by fuzzing and by the issue: at 10³⁰⁰ the bisectors' arithmetic overflowed and
    /// the cells came out NaN. Every cell is finite, and at every scale the cells are the
    /// unit cells scaled (to rounding).
    #[test]
    fn cells_at_every_scale_are_the_scaled_cells() {
        let unit = [
            [0.0, 0.0],
            [1.0, 0.25],
            [-0.5, 1.0],
            [0.75, -1.0],
            [0.25, 0.5],
        ];
        let cells = |k: i32| {
            let points: Vec<_> = unit
                .iter()
                .map(|&p| crate::geometry::circle::scaled(p, k))
                .collect();
            let t = Triangulation::new(&points).unwrap();
            let v = t.voronoi();
            let big = crate::geometry::circle::scaled([1.75, 1.75], k);
            let bounds = BoundingBox {
                min: [-big[0], -big[1]],
                max: big,
            };
            let circle = |p| crate::geometry::circle::scaled(p, -k);
            (0..points.len())
                .map(|i| {
                    v.clipped_cell(VertexId::from_index(i), bounds)
                        .into_iter()
                        .map(circle)
                        .collect()
                })
                .collect::<Vec<Vec<[f64; 2]>>>()
        };
        let want = cells(0);
        for k in [-1000, -600, -300, 300, 600, 1000, 1023] {
            let got = cells(k);
            let near =
                |p: [f64; 2], q: [f64; 2]| (p[0] - q[0]).abs() < 1e-9 && (p[1] - q[1]).abs() < 1e-9;
            for (g, w) in got.iter().zip(&want) {
                // The same ring, perhaps from another first vertex.
                assert_eq!(g.len(), w.len(), "2^{k}: {g:?} against {w:?}");
                let start = g.iter().position(|&p| near(p, w[0]));
                let same =
                    start.is_some_and(|s| (0..w.len()).all(|i| near(g[(s + i) % g.len()], w[i])));
                assert!(same, "2^{k}: {g:?} against {w:?}");
            }
        }
        // The widest box there is.
        let m = f64::MAX;
        let t = Triangulation::new(&[[-m, -m], [m, m], [m, -m], [0.0, 0.0]]).unwrap();
        let bounds = BoundingBox {
            min: [-m, -m],
            max: [m, m],
        };
        for i in 0..4 {
            let cell = t.voronoi().clipped_cell(VertexId::from_index(i), bounds);
            assert!(
                cell.len() >= 3 && cell.iter().flatten().all(|c| c.is_finite()),
                "{cell:?}"
            );
        }
    }
}
