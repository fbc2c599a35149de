//! The α-complex filtration: every simplex's entry value, computed once.

use super::shape::{self, AlphaOptions, AlphaShape};
use super::{AlphaError, Classification, Mode, Radius};
use crate::delaunay::{HalfEdgeId, TriangleId, Triangulation, VertexId};
use crate::geometry::scale::Scale;
use crate::geometry::{Angle, Point, angle, orientation_determinant};
use crate::parallel;
use std::sync::OnceLock;

/// The critical radii MATLAB's `criticalAlpha` names.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Critical {
    /// `'all-points'`: the smallest radius whose regularized shape has every input point
    /// on its boundary or inside (CGAL's `find_alpha_solid`).
    AllPoints,
    /// `'one-region'`: the smallest radius whose regularized shape has every input point on
    /// its boundary or inside and is one region ([`AlphaFiltration::optimal_radius`] with
    /// one component).
    OneRegion,
}

/// The α-complex filtration of a Delaunay triangulation: the squared radius at which every
/// triangle, edge and vertex enters the complex, and the sorted spectrum of those values.
///
/// - A triangle enters at its squared circumradius.
/// - An edge is *Gabriel* when its smallest circle (the one with the edge as diameter)
///   holds no other point strictly inside, decided exactly ([`angle`]: an apex inside makes
///   an obtuse angle over the edge). A Gabriel edge enters at its squared half-length; any
///   edge enters at the latest with its first incident triangle (a hull edge has one).
/// - A vertex is in the general complex from radius 0, and in the regularized shape with
///   its first incident triangle.
///
/// Squared circumradii are computed from the coordinates as CGAL's
/// `Compute_squared_radius_2` computes them: the circumcenter relative to one corner, from
/// products of differences over twice the signed area (here from adaptive arithmetic,
/// which is the plain formula wherever that is accurate and stays finite on slivers).
/// CGAL takes the corner its face stores first; outliner takes the smallest value over the
/// three corners, which never exceeds CGAL's, so every alpha at which CGAL includes a
/// triangle includes it here too (the values agree to rounding: a few units in the last
/// place, more on the slivers along the hull, where the formula is ill-conditioned). A
/// squared radius is never the square of a rounded root: a grid cell enters at exactly
/// 0.5.
///
/// At any scale: the values are computed from the points divided by the power of two
/// [`Self::scale`] (the identity for coordinates within 2^±200, so all ordinary data gets
/// the plain values), so that the squared radii of coordinates near 2⁹⁹⁶ do not overflow,
/// nor those near 2⁻¹⁰⁰⁰ underflow; a point set scaled by a power of two gives the same
/// shapes at the radius scaled with it, and the same spectrum up to that factor.
///
/// # Example
/// ```
/// use outliner::delaunay::Triangulation;
/// use outliner::reconstruct::alpha::{AlphaFiltration, Critical, Radius};
/// # fn main() -> Result<(), Box<dyn std::error::Error>> {
/// // Two right triangles sharing the diagonal of the unit square, and a far point.
/// let t = Triangulation::new(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0], [5.0, 0.5]])?;
/// let alpha = AlphaFiltration::new(&t);
/// // Unit edges at ¼; the square's two triangles at ½; the long triangles later.
/// assert_eq!(&alpha.squared_spectrum()[..2], &[0.25, 0.5]);
/// assert_eq!(alpha.critical_radius(Critical::AllPoints)?, alpha.optimal_radius(1)?);
/// let square = alpha.shape(Radius::from_squared(0.5)?, &Default::default())?;
/// assert_eq!(square.area(), 1.0);
/// # Ok(())
/// # }
/// ```
///
/// # Complexity
/// O(n) time and memory to build (one exact angle test per half-edge, one squared radius
/// per triangle); the spectrum is sorted on first use, O(n log n). A shape at any radius is
/// O(n).
#[derive(Debug, Clone)]
pub struct AlphaFiltration<'t> {
    triangulation: &'t Triangulation,
    /// What the points are divided by before squaring: every value below is of the scaled
    /// points.
    scale: Scale,
    /// Per triangle slot: the squared circumradius; +∞ for ghost triangles.
    triangle: Vec<f64>,
    /// Per half-edge, one bit: whether its edge is Gabriel (it enters at its squared
    /// half-length, computed when asked; otherwise only with a triangle). A bit rather
    /// than the value: 6 bits per point instead of 48 bytes.
    gabriel: Vec<u64>,
    /// Collinear input (no triangles): the chain's edges and their squared half-lengths.
    chain: Vec<([VertexId; 2], f64)>,
    spectrum: OnceLock<Vec<f64>>,
}

impl<'t> AlphaFiltration<'t> {
    /// The filtration of `t`.
    pub fn new(t: &'t Triangulation) -> AlphaFiltration<'t> {
        let half_edges = t.half_edge_count();
        let scale = Scale::of(t.points());
        let mut triangle = vec![f64::INFINITY; half_edges / 3];
        parallel::fill(&mut triangle, |i| {
            let tri = TriangleId::from_index(i);
            if t.is_ghost(tri) {
                return f64::INFINITY;
            }
            let [a, b, c] = t.corners(tri).map(|v| scale.to_unit(t.point(v)));
            squared_circumradius(a, b, c)
        });
        // First per side: whether the triangle's apex over it is outside the circle on the
        // edge or on it (not an obtuse angle); never for a ghost triangle's sides.
        let mut gabriel = vec![0u64; half_edges.div_ceil(64)];
        parallel::fill(&mut gabriel, |word| {
            let mut bits = 0u64;
            for i in (64 * word..half_edges).take(64) {
                let h = HalfEdgeId::from_index(i);
                if t.is_ghost(h.triangle()) {
                    continue;
                }
                let [p, apex, q] =
                    [t.origin(h), t.origin(h.prev()), t.destination(h)].map(|v| t.point(v));
                if angle(p, apex, q) != Angle::Obtuse {
                    bits |= 1 << (i % 64);
                }
            }
            bits
        });
        // Then per edge: Gabriel when neither side's apex is inside; a hull edge has one
        // side (its ghost triangle's apex is the ghost vertex), which the ghost side copies.
        for tri in t.triangle_ids() {
            for h in tri.half_edges() {
                let g = t.twin(h);
                if t.origin(g.prev()).is_ghost() {
                    let side = bit(&gabriel, h.index());
                    set_bit(&mut gabriel, g.index(), side);
                } else if h < g {
                    let both = bit(&gabriel, h.index()) && bit(&gabriel, g.index());
                    set_bit(&mut gabriel, h.index(), both);
                    set_bit(&mut gabriel, g.index(), both);
                }
            }
        }
        let chain = if t.is_collinear() {
            t.edges()
                .map(|[a, b]| {
                    let [p, q] = [a, b].map(|v| scale.to_unit(t.point(v)));
                    ([a, b], squared_half_length(p, q))
                })
                .collect()
        } else {
            Vec::new()
        };
        AlphaFiltration {
            triangulation: t,
            scale,
            triangle,
            gabriel,
            chain,
            spectrum: OnceLock::new(),
        }
    }

    /// The triangulation this filtration is of.
    pub fn triangulation(&self) -> &'t Triangulation {
        self.triangulation
    }

    /// The power of two the points are divided by before squared radii are computed: the
    /// identity unless some coordinate is beyond 2²⁰⁰ (or all are below 2⁻²⁰⁰). The values
    /// of [`Self::squared_spectrum`] are of the scaled points.
    pub fn scale(&self) -> Scale {
        self.scale
    }

    /// The squared threshold of `radius` in the units of the stored values.
    #[inline]
    pub(super) fn threshold(&self, radius: Radius) -> f64 {
        radius.square_in(self.scale)
    }

    /// The squared circumradius of triangle `tri`, the value at which it enters, in input
    /// units (infinite or zero where the doubles cannot hold it: see [`Self::scale`]);
    /// `None` for a ghost triangle.
    pub fn triangle_value(&self, tri: TriangleId) -> Option<f64> {
        let value = self.triangle[tri.index()];
        (!self.triangulation.is_ghost(tri)).then_some(self.scale.square_from_unit(value))
    }

    /// Whether the edge of `h` is Gabriel: no input point strictly inside the circle on it
    /// as diameter (false for the edges to the ghost vertex).
    pub fn is_gabriel(&self, h: HalfEdgeId) -> bool {
        bit(&self.gabriel, h.index())
    }

    /// The squared half-length of the edge of `h` (of the scaled points) if it is Gabriel,
    /// else +∞ (it enters only with a triangle).
    pub(super) fn gabriel_value(&self, h: HalfEdgeId) -> f64 {
        if self.is_gabriel(h) {
            let t = self.triangulation;
            let [p, q] = [t.origin(h), t.destination(h)].map(|v| self.scale.to_unit(t.point(v)));
            squared_half_length(p, q)
        } else {
            f64::INFINITY
        }
    }

    /// The squared radius at which the edge of half-edge `h` enters the shape of `mode`:
    /// with its first triangle when regularized; at its squared half-length if it is
    /// Gabriel, else with its first triangle, in general mode; in input units, as
    /// [`Self::triangle_value`]. `None` for an edge to the ghost vertex.
    pub fn edge_value(&self, h: HalfEdgeId, mode: Mode) -> Option<f64> {
        let t = self.triangulation;
        if t.origin(h).is_ghost() || t.destination(h).is_ghost() {
            return None;
        }
        let mid = self.mid(h);
        let value = match mode {
            Mode::Regularized => mid,
            Mode::General => self.gabriel_value(h).min(mid),
        };
        Some(self.scale.square_from_unit(value))
    }

    /// The squared radius at which vertex `v` enters the shape of `mode`: 0 in general
    /// mode; with its first triangle when regularized (in input units, as
    /// [`Self::triangle_value`]). `None` for a duplicate, an unknown index, or
    /// (regularized) a vertex on no triangle.
    pub fn vertex_value(&self, v: VertexId, mode: Mode) -> Option<f64> {
        let t = self.triangulation;
        if v.is_ghost() || !t.is_vertex(v.index()) {
            return None;
        }
        match mode {
            Mode::General => Some(0.0),
            Mode::Regularized => {
                let (low, _) = self.vertex_range(v);
                (low < f64::INFINITY).then_some(self.scale.square_from_unit(low))
            }
        }
    }

    /// The smaller of the two incident triangles' values (ghosts +∞).
    fn mid(&self, h: HalfEdgeId) -> f64 {
        let t = self.triangulation;
        let g = t.twin(h);
        self.triangle[h.triangle().index()].min(self.triangle[g.triangle().index()])
    }

    /// The larger of the two incident triangles' values; +∞ on the hull.
    fn max(&self, h: HalfEdgeId) -> f64 {
        let t = self.triangulation;
        let g = t.twin(h);
        self.triangle[h.triangle().index()].max(self.triangle[g.triangle().index()])
    }

    /// The smallest and largest value of the triangles around `v` (the largest +∞ on the
    /// hull), CGAL's vertex interval.
    fn vertex_range(&self, v: VertexId) -> (f64, f64) {
        let t = self.triangulation;
        let Some(start) = t.outgoing(v) else {
            return (f64::INFINITY, f64::INFINITY);
        };
        let (mut low, mut high) = (f64::INFINITY, 0.0_f64);
        let mut h = start;
        loop {
            let value = self.triangle[h.triangle().index()];
            low = low.min(value);
            high = high.max(value);
            h = t.twin(h.prev());
            if h == start {
                return (low, high);
            }
        }
    }

    /// How triangle `tri` stands at `radius`: [`Classification::Interior`] when in the
    /// complex, else [`Classification::Exterior`].
    pub fn classify_triangle(&self, tri: TriangleId, radius: Radius) -> Classification {
        let value = self.triangle[tri.index()];
        if !self.triangulation.is_ghost(tri) && value <= self.threshold(radius) {
            Classification::Interior
        } else {
            Classification::Exterior
        }
    }

    /// How the edge of half-edge `h` stands at `radius` in `mode`, as CGAL classifies it:
    /// interior with both triangles in the complex, regular with one, singular (general
    /// mode only) with none but a Gabriel edge short enough, else exterior.
    ///
    /// # Example
    /// ```
    /// use outliner::delaunay::Triangulation;
    /// use outliner::reconstruct::alpha::{AlphaFiltration, Classification, Mode, Radius};
    /// # fn main() -> Result<(), Box<dyn std::error::Error>> {
    /// let t = Triangulation::new(&[[0.0, 0.0], [4.0, 0.0], [2.0, 1.0]])?;
    /// let alpha = AlphaFiltration::new(&t);
    /// // The long edge's half-length is 2, the triangle's circumradius 2.5.
    /// let r = Radius::new(2.1)?;
    /// let edge = |i: usize, j: usize| {
    ///     (0..t.half_edge_count())
    ///         .map(outliner::delaunay::HalfEdgeId::from_index)
    ///         .find(|&h| t.origin(h).index() == i && t.destination(h).index() == j)
    ///         .unwrap()
    /// };
    /// let long = edge(0, 1);
    /// assert!(!alpha.is_gabriel(long)); // (2, 1) sees it at an obtuse angle
    /// assert_eq!(alpha.classify_edge(long, r, Mode::General), Classification::Exterior);
    /// let short = edge(2, 0); // Gabriel, half-length √5 / 2
    /// assert_eq!(alpha.classify_edge(short, r, Mode::General), Classification::Singular);
    /// assert_eq!(alpha.classify_edge(short, r, Mode::Regularized), Classification::Exterior);
    /// let r = Radius::new(2.5)?; // the triangle is in: every edge on the boundary
    /// assert_eq!(alpha.classify_edge(long, r, Mode::General), Classification::Regular);
    /// # Ok(())
    /// # }
    /// ```
    pub fn classify_edge(&self, h: HalfEdgeId, radius: Radius, mode: Mode) -> Classification {
        let t = self.triangulation;
        if t.origin(h).is_ghost() || t.destination(h).is_ghost() {
            return Classification::Exterior;
        }
        let threshold = self.threshold(radius);
        if self.mid(h) > threshold {
            let singular = mode == Mode::General && self.gabriel_value(h) <= threshold;
            return if singular {
                Classification::Singular
            } else {
                Classification::Exterior
            };
        }
        let max = self.max(h);
        if max == f64::INFINITY || max > threshold {
            Classification::Regular
        } else {
            Classification::Interior
        }
    }

    /// How vertex `v` stands at `radius` in `mode`, as CGAL classifies it: singular
    /// (general mode) or exterior (regularized) before its first triangle, interior once
    /// all its triangles are in (never on the hull), regular in between. A duplicate or
    /// unknown index is exterior.
    pub fn classify_vertex(&self, v: VertexId, radius: Radius, mode: Mode) -> Classification {
        let t = self.triangulation;
        if v.is_ghost() || !t.is_vertex(v.index()) {
            return Classification::Exterior;
        }
        let (low, high) = self.vertex_range(v);
        let threshold = self.threshold(radius);
        if low > threshold {
            return match mode {
                Mode::General => Classification::Singular,
                Mode::Regularized => Classification::Exterior,
            };
        }
        if high == f64::INFINITY || high > threshold {
            Classification::Regular
        } else {
            Classification::Interior
        }
    }

    /// The sorted, distinct squared critical radii: the triangles' squared circumradii and
    /// the Gabriel edges' squared half-lengths (CGAL's alpha spectrum, whose values are
    /// squared radii). Between two consecutive values every shape is the same. They are of
    /// the points divided by [`Self::scale`], which is the identity (input units) unless
    /// the coordinates reach beyond 2^±200, where the squares in input units may not be
    /// doubles; [`Self::spectrum`] gives the radii in input units at any scale.
    pub fn squared_spectrum(&self) -> &[f64] {
        self.spectrum.get_or_init(|| {
            let t = self.triangulation;
            let mut values: Vec<f64> = t
                .triangle_ids()
                .map(|tri| self.triangle[tri.index()])
                .collect();
            values.extend(
                (0..t.half_edge_count())
                    .map(HalfEdgeId::from_index)
                    .filter(|&h| t.origin(h) < t.destination(h) && self.is_gabriel(h))
                    .map(|h| self.gabriel_value(h)),
            );
            values.extend(self.chain.iter().map(|&(_, value)| value));
            // Positive values (and +∞) sort as their bit patterns do.
            let mut bits: Vec<u64> = values
                .into_iter()
                .filter(|&v| v > 0.0)
                .map(f64::to_bits)
                .collect();
            parallel::sort_unstable(&mut bits);
            bits.dedup();
            bits.into_iter().map(f64::from_bits).collect()
        })
    }

    /// The critical radii in increasing order ([`Self::squared_spectrum`] as radii).
    pub fn spectrum(&self) -> impl ExactSizeIterator<Item = Radius> + '_ {
        self.squared_spectrum().iter().map(|&s| self.radius_of(s))
    }

    /// The radius at which the simplices of (scaled) value `value` enter.
    fn radius_of(&self, value: f64) -> Radius {
        Radius::of_scaled_square(value, self.scale)
    }

    /// The first critical radius above `radius` (the next change of the shape), or `None`
    /// past the last one.
    ///
    /// CGAL 5.5's `find_optimal_alpha` returns the critical value *after* the smallest one
    /// that satisfies its conditions, so `alpha.next_critical(alpha.optimal_radius(k)?)` is
    /// what CGAL reports; [`Self::optimal_radius`] is the smallest.
    pub fn next_critical(&self, radius: Radius) -> Option<Radius> {
        let spectrum = self.squared_spectrum();
        let threshold = self.threshold(radius);
        let k = spectrum.partition_point(|&s| s <= threshold);
        spectrum.get(k).map(|&s| self.radius_of(s))
    }

    /// The smallest radius whose regularized shape has at most `components` regions and
    /// every input point on its boundary or inside: the smallest spectrum value meeting
    /// the conditions CGAL's `find_optimal_alpha` states (CGAL itself returns the next
    /// value; see [`Self::next_critical`]).
    ///
    /// Computed exactly from the filtration, not by bisection. Every point is covered from
    /// the [`Critical::AllPoints`] value s₀ on (the largest, over the points, of their
    /// first triangle's value), so the answer is at least s₀: the triangles up to s₀ are
    /// joined by a union–find over shared edges, in memory order; if that leaves too many
    /// regions, the later triangles are added in order of entry (ties together, from a
    /// heap) until few enough remain. Regions that share only a vertex count separately,
    /// as in CGAL.
    ///
    /// # Errors
    /// [`AlphaError::NoComponents`] for `components == 0`; [`AlphaError::NoTriangles`]
    /// when the input has no triangle.
    ///
    /// # Complexity
    /// O(n) for the triangles up to s₀, and O(log n) for each triangle added after it.
    pub fn optimal_radius(&self, components: usize) -> Result<Radius, AlphaError> {
        if components == 0 {
            return Err(AlphaError::NoComponents);
        }
        let all_points = self.all_points()?;
        let value = self.first_with_regions(all_points, components);
        Ok(self.radius_of(value))
    }

    /// One of MATLAB's critical radii.
    ///
    /// # Errors
    /// [`AlphaError::NoTriangles`] when the input has no triangle.
    pub fn critical_radius(&self, which: Critical) -> Result<Radius, AlphaError> {
        match which {
            Critical::AllPoints => Ok(self.radius_of(self.all_points()?)),
            Critical::OneRegion => self.optimal_radius(1),
        }
    }

    /// The largest, over the vertices, of the smallest value of their triangles (CGAL's
    /// `find_alpha_solid`).
    fn all_points(&self) -> Result<f64, AlphaError> {
        let t = self.triangulation;
        let mut first = vec![f64::INFINITY; t.points().len()];
        let mut any = false;
        for tri in t.triangle_ids() {
            any = true;
            let value = self.triangle[tri.index()];
            for v in t.corners(tri) {
                let slot = &mut first[v.index()];
                *slot = slot.min(value);
            }
        }
        if !any {
            return Err(AlphaError::NoTriangles);
        }
        Ok((0..first.len())
            .filter(|&i| t.is_vertex(i))
            .map(|i| first[i])
            .fold(0.0, f64::max))
    }

    /// The smallest value, at least `from`, at which the triangles up to it form at most
    /// `components` regions joined across edges.
    fn first_with_regions(&self, from: f64, components: usize) -> f64 {
        let t = self.triangulation;
        let slots = self.triangle.len();
        let mut inside = vec![false; slots];
        let mut parent: Vec<u32> = (0..slots as u32).collect();
        let mut regions = 0usize;
        let mut later = Vec::new();
        for tri in t.triangle_ids() {
            let value = self.triangle[tri.index()];
            if value > from {
                later.push(std::cmp::Reverse((value.to_bits(), tri.index() as u32)));
                continue;
            }
            inside[tri.index()] = true;
            regions += 1;
            for h in tri.half_edges() {
                let other = t.twin(h).triangle().index();
                if other < tri.index()
                    && inside[other]
                    && shape::union(&mut parent, tri.index(), other)
                {
                    regions -= 1;
                }
            }
        }
        if regions <= components {
            return from;
        }
        let mut heap = std::collections::BinaryHeap::from(later);
        let mut last = from;
        while let Some(&std::cmp::Reverse((bits, _))) = heap.peek() {
            while let Some(&std::cmp::Reverse((b, index))) = heap.peek() {
                if b != bits {
                    break;
                }
                heap.pop();
                let index = index as usize;
                inside[index] = true;
                regions += 1;
                for h in TriangleId::from_index(index).half_edges() {
                    let other = t.twin(h).triangle().index();
                    if inside[other] && shape::union(&mut parent, index, other) {
                        regions -= 1;
                    }
                }
            }
            last = f64::from_bits(bits);
            if regions <= components {
                return last;
            }
        }
        last
    }

    /// The α-shape at `radius`.
    ///
    /// # Errors
    /// [`AlphaError::Threshold`] for a negative or NaN threshold in `options`.
    pub fn shape(
        &self,
        radius: Radius,
        options: &AlphaOptions,
    ) -> Result<AlphaShape<'t>, AlphaError> {
        shape::build(self, radius, options)
    }

    pub(super) fn triangle_values(&self) -> &[f64] {
        &self.triangle
    }

    pub(super) fn chain(&self) -> &[([VertexId; 2], f64)] {
        &self.chain
    }
}

/// The squared circumradius of a counter-clockwise triangle as CGAL's `squared_radiusC2`
/// computes it, the smallest over the three choices of the corner it is computed from.
///
/// CGAL computes from whichever corner its face happens to store first, so its value is
/// one of these three (they differ in the last bits). The smallest is independent of how
/// the triangle is stored and never above CGAL's: at any alpha at which CGAL includes a
/// triangle, so does outliner.
fn squared_circumradius(a: Point, b: Point, c: Point) -> f64 {
    squared_radius(a, b, c)
        .min(squared_radius(b, c, a))
        .min(squared_radius(c, a, b))
}

/// CGAL's `circumcenter_translateC2` and `squared_radiusC2`: the circumcenter relative to
/// `p`, squared length. The denominator `2 · det` is the adaptive orientation determinant
/// (equal to the plain one when that is accurate; nonzero for any non-collinear triangle).
pub(super) fn squared_radius(p: Point, q: Point, r: Point) -> f64 {
    let (dqx, dqy) = (q[0] - p[0], q[1] - p[1]);
    let (drx, dry) = (r[0] - p[0], r[1] - p[1]);
    let r2 = drx * drx + dry * dry;
    let q2 = dqx * dqx + dqy * dqy;
    let den = 2.0 * orientation_determinant(q, r, p);
    let dcx = (dry * q2 - r2 * dqy) / den;
    let dcy = -(drx * q2 - r2 * dqx) / den;
    let value = dcx * dcx + dcy * dcy;
    if value.is_nan() { f64::INFINITY } else { value }
}

/// Bit `i` of `bits`.
fn bit(bits: &[u64], i: usize) -> bool {
    (bits[i / 64] >> (i % 64)) & 1 == 1
}

/// Sets bit `i` of `bits` to `value`.
fn set_bit(bits: &mut [u64], i: usize, value: bool) {
    let mask = 1u64 << (i % 64);
    if value {
        bits[i / 64] |= mask;
    } else {
        bits[i / 64] &= !mask;
    }
}

/// CGAL's `squared_radiusC2(p, q)`: the squared distance over 4 (the same either way
/// round: the differences only change sign).
fn squared_half_length(a: Point, b: Point) -> f64 {
    let (dx, dy) = (a[0] - b[0], a[1] - b[1]);
    (dx * dx + dy * dy) / 4.0
}
