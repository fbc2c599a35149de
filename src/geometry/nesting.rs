//! Closed curves nested by containment into polygons with holes, by exact predicates.
//!
//! The rings come from a curve reconstruction: they do not cross, and two of them share
//! vertices only where the curves branch. A ring is inside another when one of its
//! vertices that the other does not have is inside it (an exact winding count: every
//! comparison is on the input coordinates or is [`orientation`]); when every vertex is
//! shared, an edge leaving a shared vertex into the other ring's interior decides (an
//! exact wedge test). A ring inside an even number of others is an exterior
//! (counter-clockwise), inside an odd number a hole (clockwise) of the ring that holds it
//! most closely; an island in a hole is an exterior again.

use super::{BoundingBox, Orientation, Point, Polygon, lexicographic, orientation};
use std::collections::HashMap;

/// Nests non-crossing closed rings (each a vertex list without the closing repeat, in
/// either orientation) into polygons: exteriors counter-clockwise, holes clockwise, in
/// the order of the rings given. Rings of fewer than three vertices are left out.
///
/// # Example
/// ```
/// use outliner::geometry::nesting::nest;
/// let outer = vec![[0.0, 0.0], [0.0, 9.0], [9.0, 9.0], [9.0, 0.0]]; // clockwise
/// let atrium = vec![[3.0, 3.0], [6.0, 3.0], [6.0, 6.0], [3.0, 6.0]]; // counter-clockwise
/// let island = vec![[4.0, 4.0], [5.0, 4.0], [4.5, 5.0]];
/// let polygons = nest(&[atrium, island, outer]);
/// assert_eq!(polygons.len(), 2);
/// assert!(polygons[0].holes.is_empty()); // the island, in the atrium
/// // The outer ring turned counter-clockwise, the atrium clockwise.
/// assert_eq!(polygons[1].exterior, [[9.0, 0.0], [9.0, 9.0], [0.0, 9.0], [0.0, 0.0]]);
/// assert_eq!(polygons[1].holes, [vec![[3.0, 6.0], [6.0, 6.0], [6.0, 3.0], [3.0, 3.0]]]);
/// ```
pub fn nest(rings: &[Vec<Point>]) -> Vec<Polygon> {
    let rings: Vec<Ring<'_>> = rings
        .iter()
        .filter(|r| r.len() >= 3)
        .map(|r| Ring::new(r))
        .collect();
    let n = rings.len();
    // holders[i]: the rings that contain ring i.
    let holders: Vec<Vec<usize>> = (0..n)
        .map(|i| {
            (0..n)
                .filter(|&j| j != i && rings[j].contains(&rings[i]))
                .collect()
        })
        .collect();
    let depth = |i: usize| holders[i].len();
    let mut polygon_of = vec![usize::MAX; n];
    let mut polygons = Vec::new();
    for i in (0..n).filter(|&i| depth(i) % 2 == 0) {
        polygon_of[i] = polygons.len();
        polygons.push(Polygon {
            exterior: rings[i].oriented(true),
            holes: Vec::new(),
        });
    }
    for i in (0..n).filter(|&i| depth(i) % 2 == 1) {
        // The closest holder is the one held by all the others.
        let parent = holders[i].iter().copied().max_by_key(|&j| depth(j));
        if let Some(parent) = parent {
            polygons[polygon_of[parent]]
                .holes
                .push(rings[i].oriented(false));
        }
    }
    polygons
}

/// A ring with what containment tests need.
struct Ring<'a> {
    points: &'a [Point],
    /// Each vertex's position, by its bits.
    position: HashMap<[u64; 2], usize>,
    bbox: BoundingBox,
    counter_clockwise: bool,
}

fn bits([x, y]: Point) -> [u64; 2] {
    [x.to_bits(), y.to_bits()]
}

/// Where a point is with respect to a ring.
#[derive(Debug, PartialEq, Eq)]
enum Side {
    Inside,
    Outside,
    Boundary,
}

impl<'a> Ring<'a> {
    fn new(points: &'a [Point]) -> Ring<'a> {
        let n = points.len();
        // At the lexicographically smallest vertex a simple ring turns its own way.
        let lowest = (0..n)
            .min_by(|&a, &b| lexicographic(points[a], points[b]))
            .unwrap_or(0);
        let turn = orientation(
            points[(lowest + n - 1) % n],
            points[lowest],
            points[(lowest + 1) % n],
        );
        Ring {
            points,
            position: points
                .iter()
                .enumerate()
                .map(|(k, &p)| (bits(p), k))
                .collect(),
            bbox: BoundingBox::of(points).unwrap_or(BoundingBox {
                min: [0.0, 0.0],
                max: [0.0, 0.0],
            }),
            counter_clockwise: turn != Orientation::Clockwise,
        }
    }

    /// The vertices, counter-clockwise or clockwise.
    fn oriented(&self, counter_clockwise: bool) -> Vec<Point> {
        let mut points = self.points.to_vec();
        if self.counter_clockwise != counter_clockwise {
            points.reverse();
        }
        points
    }

    fn has_vertex(&self, p: Point) -> bool {
        self.position.contains_key(&bits(p))
    }

    /// Whether `other` lies inside this ring.
    fn contains(&self, other: &Ring<'_>) -> bool {
        let (b, o) = (&self.bbox, &other.bbox);
        if o.min[0] < b.min[0] || o.min[1] < b.min[1] || o.max[0] > b.max[0] || o.max[1] > b.max[1]
        {
            return false;
        }
        for &p in other.points.iter().filter(|&&p| !self.has_vertex(p)) {
            match self.side(p) {
                Side::Inside => return true,
                Side::Outside => return false,
                Side::Boundary => {}
            }
        }
        // Every vertex is shared (or on this ring): an edge leaving a shared vertex that
        // is no edge of this ring goes either into it or out of it.
        let m = other.points.len();
        for k in 0..m {
            let (a, next) = (other.points[k], other.points[(k + 1) % m]);
            if let Some(inside) = self.edge_goes_inside(a, next) {
                return inside;
            }
        }
        false
    }

    /// The exact winding test of `p`, which is no vertex of the ring.
    fn side(&self, p: Point) -> Side {
        let n = self.points.len();
        let mut winding = 0i64;
        for k in 0..n {
            let (a, b) = (self.points[k], self.points[(k + 1) % n]);
            if a[1] == p[1] && b[1] == p[1] && a[0].min(b[0]) <= p[0] && p[0] <= a[0].max(b[0]) {
                return Side::Boundary;
            }
            let upward = a[1] <= p[1] && b[1] > p[1];
            let downward = a[1] > p[1] && b[1] <= p[1];
            if !upward && !downward {
                continue;
            }
            match orientation(a, b, p) {
                Orientation::Collinear => return Side::Boundary,
                Orientation::CounterClockwise if upward => winding += 1,
                Orientation::Clockwise if downward => winding -= 1,
                _ => {}
            }
        }
        if winding == 0 {
            Side::Outside
        } else {
            Side::Inside
        }
    }

    /// Whether the edge from `a` (a vertex of this ring) towards `b` starts into the
    /// ring's interior; `None` when `a` is not a vertex, the edge is one of the ring's,
    /// or it runs along one.
    fn edge_goes_inside(&self, a: Point, b: Point) -> Option<bool> {
        let &k = self.position.get(&bits(a))?;
        let n = self.points.len();
        let (mut before, mut after) = (self.points[(k + n - 1) % n], self.points[(k + 1) % n]);
        if !self.counter_clockwise {
            std::mem::swap(&mut before, &mut after);
        }
        if b == before || b == after {
            return None;
        }
        // Walking before -> a -> after counter-clockwise, the interior is on the left.
        let left_of_after = orientation(a, after, b);
        let left_of_before = orientation(a, before, b);
        if left_of_after == Orientation::Collinear || left_of_before == Orientation::Collinear {
            return None;
        }
        let convex = orientation(before, a, after) == Orientation::CounterClockwise;
        let in_convex_wedge = left_of_after == Orientation::CounterClockwise
            && left_of_before == Orientation::Clockwise;
        let in_reflex_outside = left_of_before == Orientation::CounterClockwise
            && left_of_after == Orientation::Clockwise;
        Some(if convex {
            in_convex_wedge
        } else {
            !in_reflex_outside
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::polygon::signed_area;

    fn square(x: f64, y: f64, side: f64) -> Vec<Point> {
        vec![[x, y], [x + side, y], [x + side, y + side], [x, y + side]]
    }

    #[test]
    fn a_ring_with_an_atrium_and_islands_in_holes() {
        let outer = square(0.0, 0.0, 20.0);
        let mut atrium = square(2.0, 2.0, 10.0);
        atrium.reverse();
        let island = square(4.0, 4.0, 4.0);
        let lake = square(5.0, 5.0, 1.0);
        let separate = square(30.0, 0.0, 3.0);
        let polygons = nest(&[lake, separate.clone(), island, atrium, outer]);
        assert_eq!(polygons.len(), 3);
        for p in &polygons {
            assert!(signed_area(&p.exterior) > 0.0);
            assert!(p.holes.iter().all(|h| signed_area(h) < 0.0));
        }
        // In ring order among the exteriors: the separate square, the island, the outer.
        assert_eq!(polygons[0].exterior, separate);
        assert_eq!(polygons[1].exterior[0], [4.0, 4.0]);
        assert_eq!(polygons[1].holes.len(), 1);
        assert_eq!(polygons[2].exterior[0], [0.0, 0.0]);
        assert_eq!(polygons[2].holes.len(), 1);
        assert_eq!(signed_area(&polygons[2].holes[0]), -100.0);
    }

    #[test]
    fn rings_sharing_a_branch_vertex() {
        // A hole touching its exterior at one vertex, and a ring beside it sharing
        // another: containment is decided by the vertices not shared.
        let outer = vec![[0.0, 0.0], [10.0, 0.0], [10.0, 10.0], [0.0, 10.0]];
        let hole = vec![[0.0, 0.0], [4.0, 2.0], [2.0, 4.0]];
        let beside = vec![[10.0, 10.0], [14.0, 10.0], [12.0, 14.0]];
        let polygons = nest(&[outer, hole, beside]);
        assert_eq!(polygons.len(), 2);
        assert_eq!(polygons[0].holes.len(), 1);
        assert!(polygons[1].holes.is_empty());
    }

    #[test]
    fn a_ring_whose_vertices_all_lie_on_the_other() {
        // The inner triangle's corners are vertices of the hexagon: its edges are chords.
        let hexagon: Vec<Point> = (0..6)
            .map(|k| {
                let a = f64::from(k) * std::f64::consts::PI / 3.0;
                [(10.0 * a.cos()).round(), (10.0 * a.sin()).round()]
            })
            .collect();
        let chords = vec![hexagon[0], hexagon[2], hexagon[4]];
        let polygons = nest(&[hexagon.clone(), chords]);
        assert_eq!(polygons.len(), 1);
        assert_eq!(polygons[0].holes.len(), 1);
        // Outside: a triangle on a hexagon edge, pointing away.
        let outside = vec![hexagon[0], [20.0, 10.0], hexagon[1]];
        let polygons = nest(&[hexagon, outside]);
        assert_eq!(polygons.len(), 2);
    }

    #[test]
    fn the_result_does_not_depend_on_the_ring_order_but_for_its_order() {
        let rings = [
            square(0.0, 0.0, 10.0),
            square(1.0, 1.0, 8.0),
            square(2.0, 2.0, 6.0),
            square(3.0, 3.0, 4.0),
        ];
        let mut reversed = rings.to_vec();
        reversed.reverse();
        let (a, b) = (nest(&rings), nest(&reversed));
        assert_eq!(a.len(), 2);
        let key = |p: &Polygon| (p.exterior[0][0].to_bits(), p.holes.len());
        let mut ka: Vec<_> = a.iter().map(key).collect();
        let mut kb: Vec<_> = b.iter().map(key).collect();
        ka.sort_unstable();
        kb.sort_unstable();
        assert_eq!(ka, kb);
    }
}
