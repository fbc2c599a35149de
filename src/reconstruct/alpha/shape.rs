//! The α-shape at one radius: its triangles, polygons, singular edges and isolated points.

use super::filtration::AlphaFiltration;
use super::{AlphaError, Mode, Radius};
use crate::delaunay::{HalfEdgeId, Location, TriangleId, Triangulation, VertexId};
use crate::geometry::measure::Measure;
use crate::geometry::{Point, PointError, Polygon, orientation_determinant};
use crate::reconstruct::boundary::{self, IndexPolygon};

/// How to turn the α-complex at a radius into a shape: the [`Mode`], and MATLAB
/// `alphaShape`'s hole and region thresholds. The default is regularized with no
/// thresholds.
///
/// # Example
/// ```
/// use outliner::reconstruct::alpha::{AlphaOptions, Mode};
/// let options = AlphaOptions::default().mode(Mode::General).hole_threshold(0.5);
/// assert_eq!(options.mode, Mode::General);
/// assert_eq!((options.hole_threshold, options.region_threshold), (0.5, 0.0));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct AlphaOptions {
    /// Regularized (polygons only) or general (plus singular edges and isolated points).
    pub mode: Mode,
    /// Holes whose area is at most this are filled (MATLAB's `HoleThreshold`); 0 fills
    /// none. A hole's area is that of the empty region: its ring's area less any islands
    /// inside it, which filling the hole joins to the shape.
    pub hole_threshold: f64,
    /// Regions (after holes are filled) whose area is at most this are dropped, with their
    /// points (MATLAB's `RegionThreshold`); 0 drops none.
    pub region_threshold: f64,
}

impl AlphaOptions {
    /// Sets the mode.
    pub fn mode(mut self, mode: Mode) -> AlphaOptions {
        self.mode = mode;
        self
    }

    /// Sets the largest area of a hole that is filled.
    pub fn hole_threshold(mut self, area: f64) -> AlphaOptions {
        self.hole_threshold = area;
        self
    }

    /// Sets the largest area of a region that is dropped.
    pub fn region_threshold(mut self, area: f64) -> AlphaOptions {
        self.region_threshold = area;
        self
    }
}

/// An α-shape: the regularized shape as triangles and valid polygons with holes, and in
/// general mode the singular edges and isolated points too. Vertices are input indices.
///
/// Made by [`AlphaFiltration::shape`]; it borrows the triangulation, for point queries and
/// coordinates.
///
/// # Example
/// ```
/// use outliner::delaunay::Triangulation;
/// use outliner::reconstruct::alpha::{AlphaFiltration, AlphaOptions, Mode, Radius};
/// # fn main() -> Result<(), Box<dyn std::error::Error>> {
/// // A unit square of four points and a point 3 units to the right.
/// let t = Triangulation::new(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0], [4.0, 0.5]])?;
/// let alpha = AlphaFiltration::new(&t);
/// let general = alpha.shape(Radius::new(0.75)?, &AlphaOptions::default().mode(Mode::General))?;
/// assert_eq!(general.polygons.len(), 1); // the square
/// assert_eq!(general.isolated_points.len(), 1); // the far point
/// assert!(general.contains([0.5, 0.5])? && !general.contains([2.0, 0.5])?);
/// assert_eq!((general.area(), general.perimeter()), (1.0, 4.0));
/// # Ok(())
/// # }
/// ```
#[derive(Debug, Clone)]
pub struct AlphaShape<'t> {
    /// The radius it was made at.
    pub radius: Radius,
    /// Regularized or general.
    pub mode: Mode,
    /// The triangles of the regularized shape (after the thresholds), in id order.
    pub triangles: Vec<TriangleId>,
    /// The regularized shape as valid OGC polygons with holes, largest area first.
    pub polygons: Vec<IndexPolygon>,
    /// General mode: the complex edges on no triangle of the shape, `[i, j]` with
    /// `i < j`, sorted. Empty when regularized.
    pub singular_edges: Vec<[VertexId; 2]>,
    /// General mode: the points on no complex edge and no triangle of the shape, sorted.
    /// Empty when regularized.
    pub isolated_points: Vec<VertexId>,
    triangulation: &'t Triangulation,
    member: Vec<bool>,
    /// General mode: per input index, whether the vertex is part of the shape.
    present: Vec<bool>,
}

pub(super) fn build<'t>(
    filtration: &AlphaFiltration<'t>,
    radius: Radius,
    options: &AlphaOptions,
) -> Result<AlphaShape<'t>, AlphaError> {
    for (name, value) in [
        ("hole_threshold", options.hole_threshold),
        ("region_threshold", options.region_threshold),
    ] {
        if value.is_nan() || value < 0.0 {
            return Err(AlphaError::Threshold { name, value });
        }
    }
    let t = filtration.triangulation();
    let values = filtration.triangle_values();
    let threshold = filtration.threshold(radius);
    let mut member: Vec<bool> = values
        .iter()
        .enumerate()
        .map(|(i, &v)| {
            v <= threshold && (v < f64::INFINITY || !t.is_ghost(TriangleId::from_index(i)))
        })
        .collect();
    if options.hole_threshold > 0.0 {
        for region in regions(t, &member, false) {
            if !region.unbounded && region.area <= options.hole_threshold {
                for &slot in &region.slots {
                    member[slot as usize] = true;
                }
            }
        }
    }
    if options.region_threshold > 0.0 {
        for region in regions(t, &member, true) {
            if region.area <= options.region_threshold {
                for &slot in &region.slots {
                    member[slot as usize] = false;
                }
            }
        }
    }
    let polygons = boundary::polygons(t, |tri| member[tri.index()]);
    let triangles = (0..member.len())
        .filter(|&i| member[i])
        .map(TriangleId::from_index)
        .collect();
    let mut shape = AlphaShape {
        radius,
        mode: options.mode,
        triangles,
        polygons,
        singular_edges: Vec::new(),
        isolated_points: Vec::new(),
        triangulation: t,
        member,
        present: Vec::new(),
    };
    if options.mode == Mode::General {
        shape.add_general_parts(filtration);
    }
    Ok(shape)
}

impl<'t> AlphaShape<'t> {
    fn add_general_parts(&mut self, filtration: &AlphaFiltration<'t>) {
        let t = self.triangulation;
        let threshold = filtration.threshold(self.radius);
        let n = t.points().len();
        // On a complex edge or a triangle of the shape: not isolated.
        let mut touched = vec![false; n];
        let mut present = vec![false; n];
        let mut singular = Vec::new();
        if t.is_collinear() {
            for &([a, b], value) in filtration.chain() {
                if value <= threshold {
                    singular.push([a.min(b), a.max(b)]);
                    for v in [a, b] {
                        touched[v.index()] = true;
                        present[v.index()] = true;
                    }
                }
            }
        } else {
            let values = filtration.triangle_values();
            for h in (0..t.half_edge_count()).map(HalfEdgeId::from_index) {
                let (a, b) = (t.origin(h), t.destination(h));
                if a.is_ghost() || b.is_ghost() {
                    continue;
                }
                let g = t.twin(h);
                let (here, there) = (h.triangle().index(), g.triangle().index());
                let mid = values[here].min(values[there]);
                let in_complex = mid <= threshold || filtration.gabriel_value(h) <= threshold;
                let on_shape = self.member[here] || self.member[there];
                if in_complex || on_shape {
                    touched[a.index()] = true;
                    touched[b.index()] = true;
                }
                if on_shape {
                    present[a.index()] = true;
                    present[b.index()] = true;
                } else if a < b && in_complex && mid > threshold {
                    singular.push([a, b]);
                    present[a.index()] = true;
                    present[b.index()] = true;
                }
            }
        }
        singular.sort_unstable();
        let isolated: Vec<VertexId> = (0..n)
            .filter(|&i| t.is_vertex(i) && !touched[i])
            .map(VertexId::from_index)
            .collect();
        for v in &isolated {
            present[v.index()] = true;
        }
        self.singular_edges = singular;
        self.isolated_points = isolated;
        self.present = present;
    }

    /// The triangulation the shape is made of.
    pub fn triangulation(&self) -> &'t Triangulation {
        self.triangulation
    }

    /// Whether triangle `tri` is in the regularized shape.
    pub fn has_triangle(&self, tri: TriangleId) -> bool {
        self.member.get(tri.index()).copied().unwrap_or(false)
    }

    /// Whether `p` lies in the shape: inside or on the boundary of a polygon, and in
    /// general mode also on a singular edge or at an isolated point (the shape is closed).
    /// Exact: the point is located in the triangulation by exact predicates (MATLAB's
    /// `inShape`).
    ///
    /// # Errors
    /// A non-finite or out-of-range coordinate.
    pub fn contains(&self, p: Point) -> Result<bool, PointError> {
        let t = self.triangulation;
        Ok(match t.locate(p)? {
            Location::InTriangle([a, b, _]) => self
                .half_edge(a, b)
                .is_some_and(|h| self.member[h.triangle().index()]),
            Location::OnEdge([a, b]) => {
                let on_triangle = self.half_edge(a, b).is_some_and(|h| {
                    self.member[h.triangle().index()] || self.member[t.twin(h).triangle().index()]
                });
                on_triangle
                    || self
                        .singular_edges
                        .binary_search(&[a.min(b), a.max(b)])
                        .is_ok()
            }
            Location::OnVertex(v) => match self.mode {
                Mode::General => self.present.get(v.index()).copied().unwrap_or(false),
                Mode::Regularized => self.vertex_on_triangle(v),
            },
            Location::OutsideHull { .. } => false,
        })
    }

    fn half_edge(&self, a: VertexId, b: VertexId) -> Option<HalfEdgeId> {
        let t = self.triangulation;
        let start = t.outgoing(a)?;
        let mut h = start;
        loop {
            if t.destination(h) == b {
                return Some(h);
            }
            h = t.twin(h.prev());
            if h == start {
                return None;
            }
        }
    }

    fn vertex_on_triangle(&self, v: VertexId) -> bool {
        let t = self.triangulation;
        let Some(start) = t.outgoing(v) else {
            return false;
        };
        let mut h = start;
        loop {
            if self.member[h.triangle().index()] {
                return true;
            }
            h = t.twin(h.prev());
            if h == start {
                return false;
            }
        }
    }

    /// The boundary edges of the regularized shape (edges with exactly one of its
    /// triangles), `[i, j]` with `i < j`, sorted: CGAL's regular edges when no threshold
    /// is set.
    pub fn boundary_edges(&self) -> Vec<[VertexId; 2]> {
        let t = self.triangulation;
        let mut edges: Vec<[VertexId; 2]> = (0..t.half_edge_count())
            .map(HalfEdgeId::from_index)
            .filter(|&h| {
                self.member[h.triangle().index()] && !self.member[t.twin(h).triangle().index()]
            })
            .map(|h| {
                let (a, b) = (t.origin(h), t.destination(h));
                [a.min(b), a.max(b)]
            })
            .collect();
        edges.sort_unstable();
        edges
    }

    /// The shape's edges: the boundary edges, and in general mode the singular edges too,
    /// `[i, j]` with `i < j`, sorted.
    pub fn edges(&self) -> Vec<[VertexId; 2]> {
        let mut edges = self.boundary_edges();
        edges.extend_from_slice(&self.singular_edges);
        edges.sort_unstable();
        edges
    }

    /// The polygons in coordinates.
    pub fn to_polygons(&self) -> Vec<Polygon> {
        self.polygons
            .iter()
            .map(|p| p.to_polygon(self.triangulation))
            .collect()
    }

    /// The total area of the polygons.
    pub fn area(&self) -> f64 {
        let total: Measure = self.to_polygons().iter().map(Polygon::area_measure).sum();
        total.value()
    }

    /// The total length of all polygon rings (singular edges not included).
    pub fn perimeter(&self) -> f64 {
        let total: Measure = self
            .to_polygons()
            .iter()
            .map(Polygon::perimeter_measure)
            .sum();
        total.value()
    }

    /// The number of regions (polygons).
    pub fn component_count(&self) -> usize {
        self.polygons.len()
    }

    /// The number of holes over all polygons.
    pub fn hole_count(&self) -> usize {
        self.polygons.iter().map(|p| p.holes.len()).sum()
    }

    /// The polygons as a `geo-types` `MultiPolygon` (feature `geo-types`), ready for the
    /// georust algorithms; rings are closed as `geo-types` wants them.
    ///
    /// ```
    /// use outliner::delaunay::Triangulation;
    /// use outliner::reconstruct::alpha::{AlphaFiltration, Radius};
    /// # fn main() -> Result<(), Box<dyn std::error::Error>> {
    /// let t = Triangulation::new(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]])?;
    /// let shape = AlphaFiltration::new(&t).shape(Radius::INFINITE, &Default::default())?;
    /// let multi: geo_types::MultiPolygon<f64> = shape.to_multi_polygon();
    /// assert_eq!(multi.0.len(), 1);
    /// assert_eq!(multi.0[0].exterior().0.len(), 5); // closed
    /// # Ok(())
    /// # }
    /// ```
    #[cfg(feature = "geo-types")]
    pub fn to_multi_polygon(&self) -> geo_types::MultiPolygon<f64> {
        geo_types::MultiPolygon(self.to_polygons().iter().map(Into::into).collect())
    }
}

#[cfg(feature = "geo-types")]
impl From<&AlphaShape<'_>> for geo_types::MultiPolygon<f64> {
    fn from(shape: &AlphaShape<'_>) -> geo_types::MultiPolygon<f64> {
        shape.to_multi_polygon()
    }
}

/// A set of triangle slots connected across shared edges.
struct Region {
    slots: Vec<u32>,
    area: f64,
    /// Whether it contains a ghost triangle (the outside of the hull).
    unbounded: bool,
}

/// The components of the slots whose `member` value is `selected`, joined across edges.
fn regions(t: &Triangulation, member: &[bool], selected: bool) -> Vec<Region> {
    let mut seen = vec![false; member.len()];
    let mut out = Vec::new();
    let mut stack = Vec::new();
    for start in 0..member.len() {
        if seen[start] || member[start] != selected {
            continue;
        }
        seen[start] = true;
        stack.push(start);
        let mut region = Region {
            slots: Vec::new(),
            area: 0.0,
            unbounded: false,
        };
        while let Some(slot) = stack.pop() {
            region.slots.push(slot as u32);
            let tri = TriangleId::from_index(slot);
            if t.is_ghost(tri) {
                region.unbounded = true;
            } else {
                let [a, b, c] = t.corners(tri).map(|v| t.point(v));
                region.area += orientation_determinant(a, b, c) / 2.0;
            }
            for h in tri.half_edges() {
                let next = t.twin(h).triangle().index();
                if !seen[next] && member[next] == selected {
                    seen[next] = true;
                    stack.push(next);
                }
            }
        }
        out.push(region);
    }
    out
}

pub(super) fn find(parent: &mut [u32], mut i: usize) -> usize {
    while parent[i] as usize != i {
        parent[i] = parent[parent[i] as usize];
        i = parent[i] as usize;
    }
    i
}

/// Joins the sets of `a` and `b`; whether they were different.
pub(super) fn union(parent: &mut [u32], a: usize, b: usize) -> bool {
    let (ra, rb) = (find(parent, a), find(parent, b));
    if ra == rb {
        return false;
    }
    parent[ra.max(rb)] = ra.min(rb) as u32;
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 7 × 7 grid with a 1-point hole and, 10 units away, a lone triangle.
    fn points() -> Vec<Point> {
        let mut p: Vec<Point> = (0..49)
            .filter(|&i| i != 24)
            .map(|i| [(i % 7) as f64, (i / 7) as f64])
            .collect();
        p.extend([[16.0, 0.0], [17.0, 0.0], [16.0, 1.0]]);
        p
    }

    #[test]
    fn thresholds_fill_holes_and_drop_regions() {
        let t = Triangulation::new(&points()).unwrap();
        let alpha = AlphaFiltration::new(&t);
        let r = Radius::from_squared(0.5).unwrap();
        let plain = alpha.shape(r, &AlphaOptions::default()).unwrap();
        assert_eq!((plain.component_count(), plain.hole_count()), (2, 1));
        assert_eq!(plain.area(), 36.0 - 2.0 + 0.5);
        let filled = alpha
            .shape(r, &AlphaOptions::default().hole_threshold(2.0))
            .unwrap();
        assert_eq!((filled.component_count(), filled.hole_count()), (2, 0));
        assert_eq!(filled.area(), 36.5);
        let kept = alpha
            .shape(r, &AlphaOptions::default().hole_threshold(1.99))
            .unwrap();
        assert_eq!(kept.hole_count(), 1);
        let dropped = alpha
            .shape(r, &AlphaOptions::default().region_threshold(0.5))
            .unwrap();
        assert_eq!(dropped.component_count(), 1);
        assert!(!dropped.contains([16.2, 0.2]).unwrap());
        assert!(plain.contains([16.2, 0.2]).unwrap());
        assert!(plain.contains([17.0, 0.0]).unwrap()); // a vertex, on the boundary
        assert!(!plain.contains([3.0, 3.0]).unwrap()); // the missing point: in the hole
        assert!(filled.contains([3.0, 3.0]).unwrap());
        let general = alpha
            .shape(
                r,
                &AlphaOptions::default()
                    .mode(Mode::General)
                    .region_threshold(0.5),
            )
            .unwrap();
        // The dropped triangle's points are gone, not isolated.
        assert!(general.isolated_points.is_empty());
        assert!(!general.contains([17.0, 0.0]).unwrap());
        assert!(matches!(
            alpha.shape(r, &AlphaOptions::default().hole_threshold(-1.0)),
            Err(AlphaError::Threshold {
                name: "hole_threshold",
                ..
            })
        ));
    }

    #[test]
    fn union_find_counts_merges() {
        let mut parent: Vec<u32> = (0..4).collect();
        assert!(union(&mut parent, 0, 1));
        assert!(union(&mut parent, 3, 2));
        assert!(!union(&mut parent, 1, 0));
        assert!(union(&mut parent, 1, 2));
        assert_eq!(find(&mut parent, 3), 0);
    }
}
