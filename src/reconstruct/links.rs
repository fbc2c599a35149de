//! The bookkeeping shared by the greedy curve methods ([`hnn_crust`](super::hnn_crust),
//! [`strokes`](super::strokes)): edges ordered by length with ties broken by the points
//! themselves, and a growing edge set that knows each vertex's degree, its first two
//! neighbours and which vertices are already connected.

use crate::delaunay::{Triangulation, VertexId};
use crate::geometry::{length_order, lexicographic};
use std::cmp::Ordering;

/// Sorts `edges` by length, shortest first; edges of the same length by the coordinates
/// of their endpoints (lexicographically smaller endpoint first), so the order depends on
/// the points alone, never on their indices or the input order.
///
/// Lengths are compared exactly ([`length_order`]): two edges whose squared lengths round
/// to the same double are still told apart, and a tie is a true tie.
pub(crate) fn sort_by_length(t: &Triangulation, edges: &mut [[VertexId; 2]]) {
    let ends = |e: &[VertexId; 2]| {
        let (a, b) = (t.point(e[0]), t.point(e[1]));
        if lexicographic(a, b) == Ordering::Greater {
            (b, a)
        } else {
            (a, b)
        }
    };
    edges.sort_by(|x, y| {
        let ((ax, bx), (ay, by)) = (ends(x), ends(y));
        length_order(ax, bx, 1.0, ay, by)
            .then_with(|| lexicographic(ax, ay))
            .then_with(|| lexicographic(bx, by))
    });
}

/// Whether the edge `ab` is more than `scale` times as long as the edge `cd`, exactly.
pub(crate) fn longer(
    t: &Triangulation,
    [a, b]: [VertexId; 2],
    scale: f64,
    [c, d]: [VertexId; 2],
) -> bool {
    length_order(t.point(a), t.point(b), scale, t.point(c), t.point(d)) == Ordering::Greater
}

/// A growing edge set over the vertices of a triangulation.
#[derive(Debug, Clone)]
pub(crate) struct Links {
    degree: Vec<u32>,
    /// The first two neighbours of each vertex, in the order they were linked.
    first: Vec<[Option<VertexId>; 2]>,
    parent: Vec<u32>,
    size: Vec<u32>,
    edges: Vec<[VertexId; 2]>,
}

impl Links {
    /// No edges over `n` vertex ids.
    pub(crate) fn new(n: usize) -> Links {
        Links {
            degree: vec![0; n],
            first: vec![[None; 2]; n],
            parent: (0..n as u32).collect(),
            size: vec![1; n],
            edges: Vec::new(),
        }
    }

    /// How many edges `v` has.
    pub(crate) fn degree(&self, v: VertexId) -> u32 {
        self.degree[v.index()]
    }

    /// The neighbour `v` was linked to first, if any.
    pub(crate) fn first_neighbour(&self, v: VertexId) -> Option<VertexId> {
        self.first[v.index()][0]
    }

    /// The first two neighbours of `v`, in the order they were linked.
    pub(crate) fn first_two(&self, v: VertexId) -> [Option<VertexId>; 2] {
        self.first[v.index()]
    }

    /// Whether `a` and `b` are joined by an edge.
    pub(crate) fn linked(&self, a: VertexId, b: VertexId) -> bool {
        self.first[a.index()].contains(&Some(b))
            || (self.degree(a) > 2 && self.edges.iter().any(|&e| e == [a, b] || e == [b, a]))
    }

    /// The number of vertices of the component of `v` (1 when it has no edge).
    pub(crate) fn component_size(&mut self, v: VertexId) -> u32 {
        let r = self.root(v.index());
        self.size[r]
    }

    /// The component of `v`, named by one of its vertices' indices (the same for every
    /// vertex of the component until the next link).
    pub(crate) fn component(&mut self, v: VertexId) -> usize {
        self.root(v.index())
    }

    /// Whether `a` and `b` are in one component.
    pub(crate) fn connected(&mut self, a: VertexId, b: VertexId) -> bool {
        self.root(a.index()) == self.root(b.index())
    }

    /// Whether joining `a` and `b` would close a loop of fewer than `MIN_LOOP` vertices.
    pub(crate) fn connected_or_small(&self, a: VertexId, b: VertexId) -> bool {
        let (mut ra, mut rb) = (a.index(), b.index());
        while self.parent[ra] as usize != ra {
            ra = self.parent[ra] as usize;
        }
        while self.parent[rb] as usize != rb {
            rb = self.parent[rb] as usize;
        }
        ra == rb && self.size[ra] < super::strokes::MIN_LOOP
    }

    /// Adds the edge `ab` (the caller checks that it is new).
    pub(crate) fn link(&mut self, a: VertexId, b: VertexId) {
        for (p, q) in [(a, b), (b, a)] {
            let d = self.degree[p.index()] as usize;
            if d < 2 {
                self.first[p.index()][d] = Some(q);
            }
            self.degree[p.index()] += 1;
        }
        let (ra, rb) = (self.root(a.index()), self.root(b.index()));
        if ra != rb {
            let (small, large) = if self.size[ra] < self.size[rb] {
                (ra, rb)
            } else {
                (rb, ra)
            };
            self.parent[small] = large as u32;
            self.size[large] += self.size[small];
        }
        self.edges.push([a, b]);
    }

    /// The edges added, in order.
    pub(crate) fn into_edges(self) -> Vec<[VertexId; 2]> {
        self.edges
    }

    fn root(&mut self, mut i: usize) -> usize {
        while self.parent[i] as usize != i {
            let up = self.parent[self.parent[i] as usize];
            self.parent[i] = up;
            i = up as usize;
        }
        i
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lengths_are_ordered_exactly() {
        // 0.96² + 0.28² and 0.6² + 0.8² both round to 1, but the doubles nearest 0.96 and
        // 0.28 lie a hair inside the unit circle and those nearest 0.6 and 0.8 a hair
        // outside: the edge to [0.96, 0.28] is shorter, though its far end is
        // lexicographically larger (which would decide a tie of rounded lengths).
        let points = [[0.0, 0.0], [0.6, 0.8], [0.96, 0.28]];
        let t = Triangulation::new(&points).unwrap();
        let v = VertexId::from_index;
        let mut edges = [[v(0), v(1)], [v(0), v(2)]];
        sort_by_length(&t, &mut edges);
        assert_eq!(edges, [[v(0), v(2)], [v(0), v(1)]]);
        assert!(longer(&t, [v(0), v(1)], 1.0, [v(0), v(2)]));
        assert!(!longer(&t, [v(0), v(2)], 1.0, [v(0), v(1)]));
    }
}
