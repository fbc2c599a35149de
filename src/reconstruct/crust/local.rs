//! The crust's edges decided one Delaunay edge at a time, from certificates found near the
//! edge, instead of triangulating the samples S together with their Voronoi vertices V.
//!
//! An edge `pq` of DT(S) is an edge of DT(S ∪ V) exactly when some circle through `p` and
//! `q` has no point of S ∪ V inside. The circles through `p` and `q` form a pencil, and a
//! point `x` left of the line `pq` lies inside those beyond one member of the pencil on the
//! left, a point right of it inside those beyond one member on the right (a point of the
//! open segment `pq` lies inside all of them). So only the *tightest* point on each side
//! matters, the one making the widest angle over `pq` (the other lies in its circle
//! through `p`, `q`), and `pq` survives exactly when the tightest right point lies outside
//! the circle through `p`, `q` and the tightest left point. With the lifted perturbation of
//! [`in_circle`] this holds for cocircular points too, with the same ties as any
//! triangulation of S ∪ V, because the perturbation depends on the points alone.
//!
//! Certificates:
//! - **rejection**: a left and a right point of S ∪ V, the right one inside the circle
//!   through `p`, `q` and the left one (or a point on the open segment). The two apexes of
//!   `pq`'s triangles and their two circumcenters, the edge's dual Voronoi edge (the
//!   one-step test of Gold and Snoeyink), are tried first, and reject nearly every edge the
//!   crust drops;
//! - **acceptance**: a circle through `p`, `q` with no point of S ∪ V inside. The circle is
//!   chosen between the tightest points known: the diametral circle when both make acute
//!   angles, else the circle through the one that does not. It has no sample inside (it
//!   lies within the two empty circumcircles of `pq`'s triangles); the Voronoi vertices in
//!   its bounding box are read from a uniform grid, each one inside is a tighter point, and
//!   the test repeats with it.
//!
//! Every decision is an exact predicate ([`orientation`], [`angle`], [`in_circle`]); the
//! grid and the circles' boxes are floating point with a margin (the grid only has to give
//! a superset). Inputs where that margin cannot be guaranteed (coordinates beyond 2^±400)
//! and edges whose circle covers too many cells or points are left to the second
//! triangulation.

use crate::delaunay::{HalfEdgeId, TriangleId, Triangulation, VertexId};
use crate::geometry::circle::circumcenter;
use crate::geometry::{Angle, BoundingBox, Orientation, Point, angle, in_circle, orientation};
use crate::parallel;

/// Grid cells one circle may cover before its edge is left undecided.
const CELL_BUDGET: usize = 1 << 12;
/// Voronoi vertices one circle's cells may hold before its edge is left undecided.
const POINT_BUDGET: usize = 1 << 14;
/// Circles one edge may try (each tighter than the last) before it is left undecided.
const ROUNDS: usize = 16;
/// Relative growth of a circle's radius for its box: covers the rounding of its center.
const MARGIN: f64 = 1e-6;
/// Squared ratio of the shortest side of `p, q, x` to the longest below which the rounded
/// center of their circle may be off by more than [`MARGIN`].
const SIDE_RATIO: f64 = 1e-12;
/// Coordinates (in magnitude, or zero) within which squared distances neither overflow nor
/// underflow: 2⁻⁴⁰⁰ and 2⁴⁰⁰.
const SAFE_MIN: f64 = f64::from_bits((1023 - 400) << 52);
const SAFE_MAX: f64 = f64::from_bits((1023 + 400) << 52);
/// Triangles per range of work split over the threads.
const RANGE: usize = 1 << 15;

/// The circumcenter of every triangle, by triangle index (not finite for ghosts and for
/// centers beyond the doubles).
pub(super) fn centers(t: &Triangulation) -> Vec<Point> {
    let mut centers = vec![[f64::NAN; 2]; t.half_edge_count() / 3];
    parallel::fill(&mut centers, |i| {
        let tri = TriangleId::from_index(i);
        if t.is_ghost(tri) {
            return [f64::NAN; 2];
        }
        let [a, b, c] = t.corners(tri).map(|v| t.point(v));
        circumcenter(a, b, c)
    });
    centers
}

/// The crust's edges of `t` (not collinear) decided edge by edge, given the circumcenters of
/// its triangles by triangle index; `None` where that cannot be done (coordinates beyond
/// 2^±400, or an edge whose circle covers too much of the grid).
pub(super) fn decide(t: &Triangulation, centers: &[Point]) -> Option<Vec<[VertexId; 2]>> {
    if !in_safe_range(t.points()) {
        return None;
    }
    let grid = Grid::new(BoundingBox::of(t.points())?, centers);
    crust_edges(&Context {
        t,
        centers,
        grid: &grid,
    })
}

/// Whether every coordinate is zero or within 2^±400 in magnitude, so that the circles'
/// boxes and the grid are exact enough.
fn in_safe_range(points: &[Point]) -> bool {
    points
        .iter()
        .flatten()
        .all(|&x| x == 0.0 || (SAFE_MIN..=SAFE_MAX).contains(&x.abs()))
}

/// The finite Voronoi vertices in a uniform grid over the samples' box grown by one and a
/// half times its size on every side, about one per cell (those outside it apart: the
/// centers of the hull's slivers, few but far).
struct Grid {
    low: Point,
    cell: f64,
    columns: usize,
    rows: usize,
    /// `points[start[k]..start[k + 1]]` lie in cell `k` (row-major).
    start: Vec<u32>,
    points: Vec<Point>,
    outside: Vec<Point>,
}

impl Grid {
    /// The grid of the finite `centers` around `samples`, the samples' box (of positive
    /// width and height).
    fn new(samples: BoundingBox, centers: &[Point]) -> Grid {
        let [sw, sh] = samples.size();
        let bbox = BoundingBox {
            min: [samples.min[0] - 1.5 * sw, samples.min[1] - 1.5 * sh],
            max: [samples.max[0] + 1.5 * sw, samples.max[1] + 1.5 * sh],
        };
        let finite = centers
            .iter()
            .filter(|c| c.iter().all(|x| x.is_finite()))
            .count();
        let [w, h] = bbox.size();
        let cell = (w * h / finite.max(1) as f64).sqrt().max(w.max(h) / 4096.0);
        let columns = ((w / cell).ceil() as usize).max(1);
        let rows = ((h / cell).ceil() as usize).max(1);
        let mut grid = Grid {
            low: bbox.min,
            cell,
            columns,
            rows,
            start: vec![0; columns * rows + 1],
            points: Vec::new(),
            outside: Vec::new(),
        };
        let slot: Vec<u32> = centers
            .iter()
            .map(|&c| match grid.cell_of(c) {
                Some([i, j]) => (j * columns + i) as u32,
                None => u32::MAX,
            })
            .collect();
        for (&k, &c) in slot.iter().zip(centers) {
            if k != u32::MAX {
                grid.start[k as usize + 1] += 1;
            } else if c.iter().all(|x| x.is_finite()) {
                grid.outside.push(c);
            }
        }
        for k in 0..columns * rows {
            grid.start[k + 1] += grid.start[k];
        }
        let mut fill = grid.start.clone();
        grid.points = vec![[0.0; 2]; grid.start[columns * rows] as usize];
        for (&k, &c) in slot.iter().zip(centers) {
            if k != u32::MAX {
                grid.points[fill[k as usize] as usize] = c;
                fill[k as usize] += 1;
            }
        }
        grid
    }

    /// The cell of a finite point inside the grid's box.
    fn cell_of(&self, p: Point) -> Option<[usize; 2]> {
        let [i, j] = [self.index(p[0], 0), self.index(p[1], 1)];
        (i >= 0.0 && i < self.columns as f64 && j >= 0.0 && j < self.rows as f64)
            .then_some([i as usize, j as usize])
    }

    /// The (unbounded) cell index of coordinate `x` along `axis`: monotonic in `x`, so the
    /// cells of a box hold every point in it.
    fn index(&self, x: f64, axis: usize) -> f64 {
        ((x - self.low[axis]) / self.cell).floor()
    }

    /// Calls `visit` on every Voronoi vertex that may lie in the box `[low, high]` (and on
    /// others), until it returns `true`; `None` when that is more than the budgets.
    fn each_near(
        &self,
        [low, high]: [Point; 2],
        mut visit: impl FnMut(Point) -> bool,
    ) -> Option<()> {
        let first = [self.index(low[0], 0), self.index(low[1], 1)];
        let last = [self.index(high[0], 0), self.index(high[1], 1)];
        let counts = [self.columns as f64, self.rows as f64];
        if (0..2).any(|k| first[k] < 0.0 || last[k] >= counts[k]) {
            if self.outside.len() > POINT_BUDGET {
                return None;
            }
            if self.outside.iter().any(|&v| visit(v)) {
                return Some(());
            }
        }
        let first = [0, 1].map(|k| first[k].max(0.0));
        let last = [0, 1].map(|k| last[k].min(counts[k] - 1.0));
        if (0..2).any(|k| first[k] > last[k]) {
            return Some(());
        }
        if (last[0] - first[0] + 1.0) * (last[1] - first[1] + 1.0) > CELL_BUDGET as f64 {
            return None;
        }
        let [i0, j0, i1, j1] = [first[0], first[1], last[0], last[1]].map(|x| x as usize);
        let mut seen = 0;
        for j in j0..=j1 {
            let row = j * self.columns;
            let points =
                &self.points[self.start[row + i0] as usize..self.start[row + i1 + 1] as usize];
            seen += points.len();
            if seen > POINT_BUDGET {
                return None;
            }
            if points.iter().any(|&v| visit(v)) {
                return Some(());
            }
        }
        Some(())
    }
}

/// What an edge is decided from: the triangulation of the samples, the circumcenters of its
/// triangles (by triangle index) and their grid.
struct Context<'a> {
    t: &'a Triangulation,
    centers: &'a [Point],
    grid: &'a Grid,
}

/// The crust's edges of `cx.t` (not collinear); `None` when some edge could not be decided
/// locally.
fn crust_edges(cx: &Context<'_>) -> Option<Vec<[VertexId; 2]>> {
    let t = cx.t;
    let parts = parallel::map_ranges(cx.centers.len(), RANGE, |range| {
        let mut kept = Vec::new();
        for i in range {
            let tri = TriangleId::from_index(i);
            if t.is_ghost(tri) {
                continue;
            }
            for h in tri.half_edges() {
                let g = t.twin(h);
                if g.index() < h.index() && !t.is_ghost(g.triangle()) {
                    continue; // decided from the other side
                }
                if keeps(cx, h)? {
                    kept.push([t.origin(h), t.destination(h)]);
                }
            }
        }
        Some(kept)
    });
    let mut edges = Vec::new();
    for part in parts {
        edges.extend(part?);
    }
    Some(edges)
}

/// Whether the edge of `h` is an edge of DT(S ∪ V); `None` when undecided.
fn keeps(cx: &Context<'_>, h: HalfEdgeId) -> Option<bool> {
    let t = cx.t;
    let edge = Edge {
        p: t.point(t.origin(h)),
        q: t.point(t.destination(h)),
    };
    let mut blockers = Blockers::default();
    for side in [h, t.twin(h)] {
        let apex = t.origin(side.prev());
        if !apex.is_ghost() {
            edge.add(&mut blockers, t.point(apex));
        }
        edge.add(&mut blockers, cx.centers[side.triangle().index()]);
    }
    for _ in 0..ROUNDS {
        if edge.blocked(&blockers) {
            return Some(false);
        }
        let circle = edge.circle(&blockers);
        let mut found = false;
        cx.grid.each_near(edge.reach(circle)?, |v| {
            if edge.inside(circle, v) {
                found = true;
                edge.add(&mut blockers, v);
                edge.blocked(&blockers)
            } else {
                false
            }
        })?;
        if !found {
            return Some(true);
        }
    }
    None
}

/// The tightest points known on each side of an edge.
#[derive(Debug, Default)]
struct Blockers {
    left: Option<Point>,
    right: Option<Point>,
    /// A point on the open segment: inside every circle through the edge's ends.
    through: bool,
}

/// A circle through the edge's ends.
#[derive(Debug, Clone, Copy)]
enum Circle {
    /// The smallest, with the edge as diameter.
    Diametral,
    /// Through a third point, on the given side (`true`: left of `p → q`).
    Through(Point, bool),
}

/// The edge being decided, from `p` to `q`.
struct Edge {
    p: Point,
    q: Point,
}

impl Edge {
    /// Takes `x` (a sample or a Voronoi vertex) into the tightest points if it is tighter.
    fn add(&self, blockers: &mut Blockers, x: Point) {
        let (p, q) = (self.p, self.q);
        if !x.iter().all(|c| c.is_finite()) || x == p || x == q {
            return;
        }
        match orientation(p, q, x) {
            Orientation::CounterClockwise => {
                if blockers
                    .left
                    .is_none_or(|l| x != l && in_circle(p, q, l, x))
                {
                    blockers.left = Some(x);
                }
            }
            Orientation::Clockwise => {
                if blockers
                    .right
                    .is_none_or(|r| x != r && in_circle(q, p, r, x))
                {
                    blockers.right = Some(x);
                }
            }
            Orientation::Collinear => blockers.through |= angle(p, x, q) == Angle::Obtuse,
        }
    }

    /// Whether the tightest points leave no empty circle through the edge's ends.
    fn blocked(&self, blockers: &Blockers) -> bool {
        blockers.through
            || matches!((blockers.left, blockers.right),
                (Some(l), Some(r)) if in_circle(self.p, self.q, l, r))
    }

    /// The circle to certify: the diametral one if both tightest points lie outside it,
    /// else the one through the tightest point that does not.
    fn circle(&self, blockers: &Blockers) -> Circle {
        let acute = |x: Point| angle(self.p, x, self.q) == Angle::Acute;
        match (blockers.left, blockers.right) {
            (Some(l), _) if !acute(l) => Circle::Through(l, true),
            (_, Some(r)) if !acute(r) => Circle::Through(r, false),
            _ => Circle::Diametral,
        }
    }

    /// Whether `v` lies inside `circle` (or on it, for the diametral circle, which passes
    /// through no third point): a point the certificate cannot ignore.
    fn inside(&self, circle: Circle, v: Point) -> bool {
        let (p, q) = (self.p, self.q);
        if !v.iter().all(|c| c.is_finite()) || v == p || v == q {
            return false;
        }
        match circle {
            Circle::Diametral => angle(p, v, q) != Angle::Acute,
            Circle::Through(x, true) => v != x && in_circle(p, q, x, v),
            Circle::Through(x, false) => v != x && in_circle(q, p, x, v),
        }
    }

    /// The box of `circle`, grown by the margin that covers the rounding of its center;
    /// `None` when that margin cannot be guaranteed.
    fn reach(&self, circle: Circle) -> Option<[Point; 2]> {
        let (p, q) = (self.p, self.q);
        let center = match circle {
            Circle::Diametral => [0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1])],
            Circle::Through(x, _) => {
                if !sides_within_ratio([p, q, x]) {
                    return None;
                }
                circumcenter(p, q, x)
            }
        };
        let radius = (center[0] - p[0]).hypot(center[1] - p[1]);
        let slack = (center[0].abs() + center[1].abs()) * f64::EPSILON * 4.0;
        let reach = radius * (1.0 + MARGIN) + slack;
        let low = [center[0] - reach, center[1] - reach];
        let high = [center[0] + reach, center[1] + reach];
        low.iter()
            .chain(&high)
            .all(|c| c.is_finite())
            .then_some([low, high])
    }
}

/// Whether the shortest side of the triangle is within [`SIDE_RATIO`] of its longest.
fn sides_within_ratio([a, b, c]: [Point; 3]) -> bool {
    let squared = |p: Point, q: Point| (p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2);
    let sides = [squared(a, b), squared(b, c), squared(c, a)];
    let longest = sides.iter().copied().fold(0.0, f64::max);
    let shortest = sides.iter().copied().fold(f64::INFINITY, f64::min);
    shortest >= SIDE_RATIO * longest
}
