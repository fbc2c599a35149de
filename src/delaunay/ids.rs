//! Typed handles: vertices, half-edges and triangles are `u32` newtypes.

/// A vertex of a triangulation: the 0-based index of its point in the input, or the ghost
/// vertex at infinity that closes the hull. Serializes as the bare index.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, serde::Serialize)]
#[serde(transparent)]
pub struct VertexId(pub(crate) u32);

impl VertexId {
    /// The vertex at infinity. Every hull edge has a ghost triangle joining it to this
    /// vertex, so every half-edge has a twin. Public iterators never yield it.
    pub const GHOST: VertexId = VertexId(u32::MAX);

    /// The position of this vertex's point in the input.
    #[inline]
    pub fn index(self) -> usize {
        self.0 as usize
    }

    /// Whether this is [`VertexId::GHOST`].
    #[inline]
    pub fn is_ghost(self) -> bool {
        self == Self::GHOST
    }
}

/// A directed edge. Triangle `t` owns half-edges `3t, 3t+1, 3t+2`, counter-clockwise.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct HalfEdgeId(pub(crate) u32);

impl HalfEdgeId {
    /// No half-edge: the mark of a vertex without one (a duplicate) in a per-vertex table,
    /// four bytes where an `Option` would take eight.
    pub(crate) const NONE: HalfEdgeId = HalfEdgeId(u32::MAX);

    /// The 0-based index of this half-edge.
    #[inline]
    pub fn index(self) -> usize {
        self.0 as usize
    }

    /// The half-edge with index `i`.
    ///
    /// # Panics
    /// If `i` does not fit a `u32`.
    #[inline]
    pub fn from_index(i: usize) -> HalfEdgeId {
        HalfEdgeId(u32::try_from(i).expect("index fits a u32 half-edge id"))
    }

    /// The triangle this half-edge belongs to.
    #[inline]
    pub fn triangle(self) -> TriangleId {
        TriangleId(self.0 / 3)
    }

    /// The next half-edge counter-clockwise in the same triangle.
    #[inline]
    pub fn next(self) -> HalfEdgeId {
        HalfEdgeId(if self.0 % 3 == 2 {
            self.0 - 2
        } else {
            self.0 + 1
        })
    }

    /// The previous half-edge in the same triangle.
    #[inline]
    pub fn prev(self) -> HalfEdgeId {
        HalfEdgeId(if self.0.is_multiple_of(3) {
            self.0 + 2
        } else {
            self.0 - 1
        })
    }
}

/// A triangle, real or ghost.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct TriangleId(pub(crate) u32);

impl TriangleId {
    /// The 0-based index of this triangle.
    #[inline]
    pub fn index(self) -> usize {
        self.0 as usize
    }

    /// The triangle with index `i`.
    ///
    /// # Panics
    /// If `i` does not fit a `u32`.
    #[inline]
    pub fn from_index(i: usize) -> TriangleId {
        TriangleId(u32::try_from(i).expect("index fits a u32 triangle id"))
    }

    /// The triangle's three half-edges, counter-clockwise.
    #[inline]
    pub fn half_edges(self) -> [HalfEdgeId; 3] {
        let h = self.0 * 3;
        [HalfEdgeId(h), HalfEdgeId(h + 1), HalfEdgeId(h + 2)]
    }
}
