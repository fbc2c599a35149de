//! A topology with coordinates: point location by walking, insertion by splitting, and
//! legalization by Lawson flips. Every decision here is an exact predicate.

use super::ids::{HalfEdgeId, TriangleId, VertexId};
use super::topology::Topology;
use crate::geometry::{Orientation, Point, in_circle, orientation};

/// What a walk found at a query point.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Found {
    /// Strictly inside this triangle; a ghost triangle means strictly outside the hull,
    /// beyond the ghost's hull edge.
    Triangle(TriangleId),
    /// In the relative interior of this half-edge's edge.
    Edge(HalfEdgeId),
    /// Exactly on this vertex.
    Vertex(VertexId),
}

/// Which flips legalization may make.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Flips {
    /// Every illegal edge: the Delaunay insertion (`LegalizeEdge`).
    Delaunay,
    /// Only edges between ghost triangles: this grows the hull around a point outside it
    /// and leaves the interior as it is (the sweep that starts the edge-flip algorithm).
    HullOnly,
}

#[derive(Debug, Clone, Default)]
pub(crate) struct Mesh {
    pub(crate) topology: Topology,
    /// Coordinates, indexed by vertex id.
    pub(crate) points: Vec<Point>,
    stack: Vec<HalfEdgeId>,
}

impl Mesh {
    /// A mesh to build on `points`, with room for `triangles`.
    pub(crate) fn new(points: Vec<Point>, triangles: usize) -> Mesh {
        Mesh {
            topology: Topology::with_capacity(triangles, points.len()),
            points,
            stack: Vec::new(),
        }
    }

    /// The mesh of collinear `points`: no triangles.
    pub(crate) fn without_triangles(points: Vec<Point>) -> Mesh {
        Mesh {
            points,
            ..Mesh::default()
        }
    }

    #[inline]
    fn point(&self, v: VertexId) -> Point {
        self.points[v.index()]
    }

    #[inline]
    pub(crate) fn orient(&self, a: VertexId, b: VertexId, p: Point) -> Orientation {
        orientation(self.point(a), self.point(b), p)
    }

    /// The half-edge of a ghost triangle that joins two real vertices (its hull edge, seen
    /// from outside).
    #[inline]
    pub(crate) fn hull_edge_of_ghost(&self, t: TriangleId) -> HalfEdgeId {
        let [h0, h1, h2] = t.half_edges();
        if self.topology.origin(h2).is_ghost() {
            h0
        } else if self.topology.origin(h0).is_ghost() {
            h1
        } else {
            h2
        }
    }

    /// Whether `p` is in conflict with triangle `t`: inside its circumcircle (a point on
    /// the circle by the symbolic perturbation of [`in_circle`]), or for a ghost triangle,
    /// strictly outside its hull edge.
    #[inline]
    fn in_conflict(&self, t: TriangleId, p: Point) -> bool {
        let [a, b, c] = self.topology.corners(t);
        let outside =
            |x: VertexId, y: VertexId| self.orient(x, y, p) == Orientation::CounterClockwise;
        if c.is_ghost() {
            outside(a, b)
        } else if a.is_ghost() {
            outside(b, c)
        } else if b.is_ghost() {
            outside(c, a)
        } else {
            in_circle(self.point(a), self.point(b), self.point(c), p)
        }
    }

    /// Walks from `start` towards `p` by exact orientation tests, crossing an edge that has
    /// `p` strictly on its far side (chosen at random among the candidates, so the walk
    /// cannot cycle), until `p` is inside, on an edge, on a vertex, or outside the hull.
    pub(crate) fn locate(&self, start: TriangleId, p: Point) -> Found {
        let mut t = start;
        if self.topology.is_ghost(t) {
            t = self.topology.twin(self.hull_edge_of_ghost(t)).triangle();
        }
        let mut entered: Option<HalfEdgeId> = None;
        let mut random = (p[0].to_bits() ^ p[1].to_bits().rotate_left(29)) as u32 | 1;
        'walk: loop {
            #[cfg(outliner_stats)]
            super::stats::count(&super::stats::WALK_STEPS);
            let edges = t.half_edges();
            let corners = self.topology.corners(t).map(|v| self.point(v));
            random ^= random << 13;
            random ^= random >> 17;
            random ^= random << 5;
            let first = (random % 3) as usize;
            let mut on_line: [Option<HalfEdgeId>; 2] = [None; 2];
            for k in 0..3 {
                let i = (first + k) % 3;
                let h = edges[i];
                if entered == Some(h) {
                    continue;
                }
                match orientation(corners[i], corners[(i + 1) % 3], p) {
                    Orientation::Clockwise => {
                        let g = self.topology.twin(h);
                        t = g.triangle();
                        if self.topology.is_ghost(t) {
                            return Found::Triangle(t);
                        }
                        entered = Some(g);
                        continue 'walk;
                    }
                    Orientation::Collinear => {
                        let slot = usize::from(on_line[0].is_some());
                        on_line[slot] = Some(h);
                    }
                    Orientation::CounterClockwise => {}
                }
            }
            return match on_line {
                [None, _] => Found::Triangle(t),
                [Some(h), None] => Found::Edge(h),
                [Some(h), Some(g)] => Found::Vertex(if g == h.next() {
                    self.topology.destination(h)
                } else {
                    self.topology.origin(h)
                }),
            };
        }
    }

    /// Inserts vertex `v` (its point already in `points`), walking from `hint`. Returns a
    /// triangle incident to `v`, or the vertex already at that position.
    pub(crate) fn insert(
        &mut self,
        v: VertexId,
        hint: TriangleId,
        flips: Flips,
    ) -> Result<TriangleId, VertexId> {
        #[cfg(outliner_stats)]
        super::stats::count(&super::stats::INSERTIONS);
        let p = self.point(v);
        let mut stack = std::mem::take(&mut self.stack);
        match self.locate(hint, p) {
            Found::Vertex(w) => {
                self.stack = stack;
                return Err(w);
            }
            Found::Triangle(t) => stack.extend(self.topology.split_triangle(t, v)),
            Found::Edge(h) => stack.extend(self.topology.split_edge(h, v)),
        }
        let around = stack[0].triangle();
        while let Some(e) = stack.pop() {
            let beyond = self.topology.twin(e).triangle();
            if flips == Flips::HullOnly
                && !(self.topology.is_ghost(beyond) && self.topology.is_ghost(e.triangle()))
            {
                continue;
            }
            #[cfg(outliner_stats)]
            super::stats::count(&super::stats::CONFLICT_TESTS);
            if self.in_conflict(beyond, p) {
                #[cfg(outliner_stats)]
                super::stats::count(&super::stats::FLIPS);
                stack.extend(self.topology.flip(e));
            }
        }
        self.stack = stack;
        Ok(around)
    }

    /// Whether the edge of `e` is illegal: both triangles real and the far apex inside the
    /// circumcircle of `e`'s triangle (ties by the perturbation of [`in_circle`]).
    pub(crate) fn is_illegal(&self, e: HalfEdgeId) -> bool {
        let g = self.topology.twin(e);
        let (here, beyond) = (e.triangle(), g.triangle());
        if self.topology.is_ghost(here) || self.topology.is_ghost(beyond) {
            return false;
        }
        let [a, b, c] = self.topology.corners(here);
        let far = self.point(self.topology.origin(g.prev()));
        in_circle(self.point(a), self.point(b), self.point(c), far)
    }
}
