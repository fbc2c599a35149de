//! Topology-keeping smoothing of rings: rounds of Chaikin's corner cutting, each cut
//! checked with exact predicates so that no ring comes to cross or touch itself or
//! another, and no ring comes to hold or leave another.
//!
//! # Algorithm
//! A round cuts every corner `b` (between its ring neighbours `a` and `c`) at a quarter of
//! its two edges: `b` becomes the two points `b + (a − b)/4` and `b + (c − b)/4`, which
//! is G. Chaikin's scheme ("An algorithm for high-speed curve generation", 1974): repeated,
//! the ring converges to a quadratic B-spline. Straight corners (`a`, `b`, `c` collinear)
//! are not cut. A corner is left uncut when
//!
//! - another vertex of any ring lies in the closed triangle `abc` (the cut would sweep over
//!   it: a small hole or island next to the corner would change sides), or
//! - a segment of the cut rings meets another one (other than its neighbour along the ring
//!   at their shared vertex), or has zero length, or folds back on its neighbour: every
//!   corner that made one of the two segments is left uncut and the round is checked again.
//!
//! Both tests are exact ([`orientation`] and coordinate comparisons) on the coordinates
//! the round produces, so a round's result is simple and its rings are disjoint. When a
//! round cannot cut any corner (or its checks do not settle), smoothing stops there.
//!
//! # Complexity
//! A round costs `O(n)` for `n` vertices on well-spread rings (a uniform grid of segments
//! finds the pairs to test) and at most doubles the vertices.
//!
//! ```
//! use outliner::geometry::Polygon;
//! use outliner::geometry::smooth::smooth_polygons;
//! // A square with a square hole: the hole's four corners are cut; the exterior's are
//! // not, as each corner's triangle holds vertices of the hole.
//! let square = |lo: f64, hi: f64| vec![[lo, lo], [hi, lo], [hi, hi], [lo, hi]];
//! let mut hole = square(3.0, 5.0);
//! hole.reverse();
//! let smooth = smooth_polygons(&[Polygon { exterior: square(0.0, 8.0), holes: vec![hole] }], 1);
//! assert_eq!(smooth[0].exterior.len(), 4);
//! assert_eq!(smooth[0].holes[0].len(), 8);
//! assert_eq!(smooth[0].holes[0][0], [3.0, 4.5]); // (3, 5) cut a quarter towards (3, 3)
//! ```

use super::{Orientation, Point, Polygon, lexicographic, orientation};
use std::cmp::Ordering;

/// How many times a round is checked again after leaving corners uncut before it gives up.
const MAX_CHECKS: usize = 64;

/// `polygons` smoothed by `rounds` rounds of corner cutting (see the [module](self)
/// documentation): the same polygons, holes and nesting, every ring simple and apart from
/// the others.
///
/// # Example
/// ```
/// use outliner::geometry::Polygon;
/// use outliner::geometry::smooth::smooth_polygons;
/// let triangle = Polygon { exterior: vec![[0.0, 0.0], [4.0, 0.0], [0.0, 4.0]], holes: vec![] };
/// let once = smooth_polygons(&[triangle.clone()], 1);
/// assert_eq!(once[0].exterior.len(), 6);
/// assert!(once[0].area() < triangle.area());
/// assert_eq!(smooth_polygons(&[triangle.clone()], 0), [triangle]);
/// ```
pub fn smooth_polygons(polygons: &[Polygon], rounds: u32) -> Vec<Polygon> {
    let mut rings: Vec<Vec<Point>> = polygons
        .iter()
        .flat_map(Polygon::rings)
        .map(<[Point]>::to_vec)
        .collect();
    for _ in 0..rounds {
        match round(&rings) {
            Some(next) => rings = next,
            None => break,
        }
    }
    let mut rings = rings.into_iter();
    polygons
        .iter()
        .map(|p| Polygon {
            exterior: rings.next().unwrap_or_default(),
            holes: p.holes.iter().filter_map(|_| rings.next()).collect(),
        })
        .collect()
}

/// The vertices one round makes from `rings`, at most this many: every corner cut.
///
/// ```
/// use outliner::geometry::smooth::most_vertices_after;
/// assert_eq!(most_vertices_after(100, 3), 800);
/// ```
pub fn most_vertices_after(vertices: u64, rounds: u32) -> u64 {
    vertices.saturating_mul(1u64.checked_shl(rounds).unwrap_or(u64::MAX))
}

/// One round of cuts, or `None` when no corner could be cut.
fn round(rings: &[Vec<Point>]) -> Option<Vec<Vec<Point>>> {
    let mut cut: Vec<Vec<bool>> = rings
        .iter()
        .map(|ring| (0..ring.len()).map(|i| is_corner(ring, i)).collect())
        .collect();
    leave_covered_corners(rings, &mut cut);
    for _ in 0..MAX_CHECKS {
        if cut.iter().flatten().all(|&c| !c) {
            return None;
        }
        let (cut_rings, made_by) = cut_corners(rings, &cut);
        let bad = bad_segments(&cut_rings);
        if bad.is_empty() {
            return Some(cut_rings);
        }
        let mut changed = false;
        for (k, i) in bad {
            let n = cut_rings[k].len();
            for v in [i, (i + 1) % n] {
                let corner = made_by[k][v];
                changed |= std::mem::replace(&mut cut[k][corner], false);
            }
        }
        if !changed {
            return None;
        }
    }
    None
}

/// Whether vertex `i` of `ring` is a corner that can be cut (a ring of three or more whose
/// neighbours do not line up with it).
fn is_corner(ring: &[Point], i: usize) -> bool {
    let n = ring.len();
    n >= 3 && {
        let (a, b, c) = (ring[(i + n - 1) % n], ring[i], ring[(i + 1) % n]);
        orientation(a, b, c) != Orientation::Collinear
    }
}

/// Leaves uncut every corner whose triangle `abc` holds another vertex of any ring.
fn leave_covered_corners(rings: &[Vec<Point>], cut: &mut [Vec<bool>]) {
    let grid = Grid::of_points(rings);
    for (k, ring) in rings.iter().enumerate() {
        let n = ring.len();
        for i in 0..n {
            if !cut[k][i] {
                continue;
            }
            let (a, b, c) = (ring[(i + n - 1) % n], ring[i], ring[(i + 1) % n]);
            let covered = grid
                .near(&[a, b, c])
                .any(|(l, j)| (l, j) != (k, i) && in_triangle(rings[l][j], a, b, c));
            if covered {
                cut[k][i] = false;
            }
        }
    }
}

/// Whether `p` lies in the closed triangle `abc` (either orientation), other than at `a`
/// or `c`, the corner's own neighbours.
fn in_triangle(p: Point, a: Point, b: Point, c: Point) -> bool {
    if p == a || p == c {
        return false;
    }
    let sides = [
        orientation(a, b, p),
        orientation(b, c, p),
        orientation(c, a, p),
    ];
    let turn = orientation(a, b, c);
    sides
        .iter()
        .all(|&s| s == turn || s == Orientation::Collinear)
}

/// The rings with the corners marked in `cut` cut, and for each new vertex the corner of
/// its ring it came from.
fn cut_corners(rings: &[Vec<Point>], cut: &[Vec<bool>]) -> (Vec<Vec<Point>>, Vec<Vec<usize>>) {
    let quarter = |b: Point, a: Point| [b[0] + 0.25 * (a[0] - b[0]), b[1] + 0.25 * (a[1] - b[1])];
    let mut out = Vec::with_capacity(rings.len());
    let mut made_by = Vec::with_capacity(rings.len());
    for (ring, cut) in rings.iter().zip(cut) {
        let n = ring.len();
        let (mut points, mut from) = (Vec::with_capacity(2 * n), Vec::with_capacity(2 * n));
        for i in 0..n {
            let b = ring[i];
            if cut[i] {
                points.extend([
                    quarter(b, ring[(i + n - 1) % n]),
                    quarter(b, ring[(i + 1) % n]),
                ]);
                from.extend([i, i]);
            } else {
                points.push(b);
                from.push(i);
            }
        }
        out.push(points);
        made_by.push(from);
    }
    (out, made_by)
}

/// The segments (ring, index of its first vertex) that meet a segment they should not: one
/// that is not their neighbour along the ring, a neighbour they fold back on, or that have
/// zero length.
fn bad_segments(rings: &[Vec<Point>]) -> Vec<(usize, usize)> {
    let segment = |(k, i): (usize, usize)| {
        let ring = &rings[k];
        [ring[i], ring[(i + 1) % ring.len()]]
    };
    let mut bad = Vec::new();
    for (k, ring) in rings.iter().enumerate() {
        let n = ring.len();
        for i in 0..n {
            let [p, q] = segment((k, i));
            let r = ring[(i + 2) % n];
            if p == q || folds(p, q, r) {
                bad.extend([(k, i), (k, (i + 1) % n)]);
            }
        }
    }
    let grid = Grid::of_segments(rings);
    grid.pairs(|x, y| {
        let (a, b) = (segment(x), segment(y));
        let adjacent = x.0 == y.0 && {
            let n = rings[x.0].len();
            (x.1 + 1) % n == y.1 || (y.1 + 1) % n == x.1
        };
        if !adjacent && meet(a, b) {
            bad.extend([x, y]);
        }
    });
    bad
}

/// Whether the path `p → q → r` turns back along itself (`r` on the ray from `q` to `p`).
fn folds(p: Point, q: Point, r: Point) -> bool {
    orientation(p, q, r) == Orientation::Collinear
        && direction(q, p) == direction(q, r)
        && direction(q, p) != (Ordering::Equal, Ordering::Equal)
}

/// The direction from `q` to `p` along each axis, by exact comparison.
fn direction(q: Point, p: Point) -> (Ordering, Ordering) {
    (
        p[0].partial_cmp(&q[0]).unwrap_or(Ordering::Equal),
        p[1].partial_cmp(&q[1]).unwrap_or(Ordering::Equal),
    )
}

/// Whether the closed segments `a` and `b` have a point in common (exact).
fn meet(a: [Point; 2], b: [Point; 2]) -> bool {
    let (o1, o2) = (orientation(a[0], a[1], b[0]), orientation(a[0], a[1], b[1]));
    if o1 == Orientation::Collinear && o2 == Orientation::Collinear {
        // On one line: their lexicographic extents overlap.
        let sorted = |[p, q]: [Point; 2]| {
            if lexicographic(p, q) == Ordering::Greater {
                [q, p]
            } else {
                [p, q]
            }
        };
        let ([a0, a1], [b0, b1]) = (sorted(a), sorted(b));
        return lexicographic(a0, b1) != Ordering::Greater
            && lexicographic(b0, a1) != Ordering::Greater;
    }
    let (o3, o4) = (orientation(b[0], b[1], a[0]), orientation(b[0], b[1], a[1]));
    o1 != o2 && o3 != o4
}

/// A uniform grid over the rings' vertices, holding points or segments (ring, index).
struct Grid {
    origin: Point,
    size: f64,
    columns: usize,
    rows: usize,
    cells: Vec<Vec<(usize, usize)>>,
}

impl Grid {
    /// An empty grid over `rings` with about one vertex per cell.
    fn over(rings: &[Vec<Point>]) -> Grid {
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        let mut n = 0usize;
        for p in rings.iter().flatten() {
            lo = [lo[0].min(p[0]), lo[1].min(p[1])];
            hi = [hi[0].max(p[0]), hi[1].max(p[1])];
            n += 1;
        }
        let extent = [(hi[0] - lo[0]).max(0.0), (hi[1] - lo[1]).max(0.0)];
        let size = ((extent[0] * extent[1]) / n.max(1) as f64)
            .sqrt()
            .max(extent[0].max(extent[1]) / 4096.0)
            .max(f64::MIN_POSITIVE);
        let count = |e: f64| ((e / size) as usize).clamp(0, 1 << 16) + 1;
        let (columns, rows) = (count(extent[0]), count(extent[1]));
        Grid {
            origin: lo,
            size,
            columns,
            rows,
            cells: vec![Vec::new(); columns * rows],
        }
    }

    /// The cell range `[c0, c1] × [r0, r1]` of the box around `points`.
    fn range(&self, points: &[Point]) -> [usize; 4] {
        let cell = |v: f64, o: f64, n: usize| (((v - o) / self.size) as usize).min(n - 1);
        let (mut c0, mut r0, mut c1, mut r1) = (usize::MAX, usize::MAX, 0, 0);
        for p in points {
            let (c, r) = (
                cell(p[0], self.origin[0], self.columns),
                cell(p[1], self.origin[1], self.rows),
            );
            (c0, r0, c1, r1) = (c0.min(c), r0.min(r), c1.max(c), r1.max(r));
        }
        [c0, c1, r0, r1]
    }

    fn of_points(rings: &[Vec<Point>]) -> Grid {
        let mut grid = Grid::over(rings);
        for (k, ring) in rings.iter().enumerate() {
            for (i, &p) in ring.iter().enumerate() {
                let [c, _, r, _] = grid.range(&[p]);
                grid.cells[r * grid.columns + c].push((k, i));
            }
        }
        grid
    }

    fn of_segments(rings: &[Vec<Point>]) -> Grid {
        let mut grid = Grid::over(rings);
        for (k, ring) in rings.iter().enumerate() {
            for i in 0..ring.len() {
                let [c0, c1, r0, r1] = grid.range(&[ring[i], ring[(i + 1) % ring.len()]]);
                for r in r0..=r1 {
                    for c in c0..=c1 {
                        grid.cells[r * grid.columns + c].push((k, i));
                    }
                }
            }
        }
        grid
    }

    /// The entries of the cells under the box around `points`.
    fn near(&self, points: &[Point]) -> impl Iterator<Item = (usize, usize)> + '_ {
        let [c0, c1, r0, r1] = self.range(points);
        (r0..=r1).flat_map(move |r| {
            (c0..=c1).flat_map(move |c| self.cells[r * self.columns + c].iter().copied())
        })
    }

    /// Calls `f` once on every two entries sharing a cell.
    fn pairs(&self, mut f: impl FnMut((usize, usize), (usize, usize))) {
        let mut seen = std::collections::HashSet::new();
        for cell in &self.cells {
            for (x, &a) in cell.iter().enumerate() {
                for &b in &cell[x + 1..] {
                    let key = if a < b { (a, b) } else { (b, a) };
                    if seen.insert(key) {
                        f(a, b);
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// No two segments of `rings` meet but neighbours at their shared vertex (all pairs).
    fn assert_apart(rings: &[Vec<Point>]) {
        let segments: Vec<(usize, usize, [Point; 2])> = rings
            .iter()
            .enumerate()
            .flat_map(|(k, r)| (0..r.len()).map(move |i| (k, i, [r[i], r[(i + 1) % r.len()]])))
            .collect();
        for (x, &(k, i, a)) in segments.iter().enumerate() {
            for &(l, j, b) in &segments[x + 1..] {
                let n = rings[k].len();
                let adjacent = k == l && ((i + 1) % n == j || (j + 1) % n == i);
                assert!(adjacent || !meet(a, b), "ring {k}:{i} meets ring {l}:{j}");
            }
        }
    }

    #[test]
    fn segments_meet_exactly() {
        let s = |a: Point, b: Point| [a, b];
        assert!(meet(s([0.0, 0.0], [2.0, 2.0]), s([0.0, 2.0], [2.0, 0.0])));
        assert!(meet(s([0.0, 0.0], [2.0, 0.0]), s([1.0, 0.0], [1.0, 5.0]))); // a T
        assert!(!meet(
            s([0.0, 0.0], [2.0, 0.0]),
            s([1.0, 1e-300], [1.0, 5.0])
        ));
        assert!(meet(s([0.0, 0.0], [2.0, 0.0]), s([2.0, 0.0], [3.0, 0.0]))); // end to end
        assert!(!meet(s([0.0, 0.0], [2.0, 0.0]), s([2.5, 0.0], [3.0, 0.0])));
        assert!(folds([0.0, 0.0], [2.0, 0.0], [1.0, 0.0]));
        assert!(!folds([0.0, 0.0], [2.0, 0.0], [3.0, 0.0]));
    }

    #[test]
    fn a_small_hole_next_to_a_corner_keeps_the_corner() {
        // A tiny square hole just inside the exterior's corner at (0, 0): cutting that
        // corner would leave the hole outside.
        let exterior = vec![[0.0, 0.0], [10.0, 0.0], [10.0, 10.0], [0.0, 10.0]];
        let hole = vec![[0.5, 0.5], [0.5, 0.7], [0.7, 0.7], [0.7, 0.5]];
        let polygon = Polygon {
            exterior,
            holes: vec![hole],
        };
        let smooth = smooth_polygons(&[polygon], 3);
        assert!(smooth[0].exterior.contains(&[0.0, 0.0]));
        let rings: Vec<Vec<Point>> = smooth[0].rings().map(<[Point]>::to_vec).collect();
        assert_apart(&rings);
    }

    #[test]
    fn close_rings_never_meet() {
        // Two combs of thin teeth interleaved a hair apart, smoothed many rounds.
        let comb = |x0: f64, width: f64, up: bool| -> Vec<Point> {
            let (base, tip, spine) = if up {
                (0.0, 9.0, -1.0)
            } else {
                (10.0, 1.0, 11.0)
            };
            let mut ring = Vec::new();
            for t in 0..6 {
                let x = x0 + 2.0 * t as f64;
                ring.extend([[x, base], [x, tip], [x + width, tip], [x + width, base]]);
            }
            ring.extend([[x0 + 10.0 + width, spine], [x0, spine]]);
            ring
        };
        let rings = [comb(0.0, 1.0, true), comb(1.01, 0.98, false)];
        let polygons: Vec<Polygon> = rings
            .iter()
            .map(|r| {
                let mut r = r.clone();
                if super::super::polygon::signed_area(&r) < 0.0 {
                    r.reverse();
                }
                Polygon {
                    exterior: r,
                    holes: vec![],
                }
            })
            .collect();
        let smooth = smooth_polygons(&polygons, 6);
        let rings: Vec<Vec<Point>> = smooth.iter().map(|p| p.exterior.clone()).collect();
        assert_apart(&rings);
        assert!(rings.iter().all(|r| r.len() > 24), "some corners were cut");
    }
}
