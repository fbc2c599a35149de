//! Triangle meshes as point sources: project the vertices onto a coordinate plane, or cut
//! the mesh with an axis-aligned plane and sample the cross-section.
//!
//! The readers [`obj_read`](super::obj_read) (Wavefront OBJ) and
//! [`gltf_read`](super::gltf_read) (glTF and GLB through `gltf`) produce a [`Mesh`]; this
//! module needs neither and works on any mesh built by hand.
//!
//! - [`Mesh::project`]: every vertex, dropped onto the plane `xy`, `xz` or `yz`
//!   ([`Plane`]); the first named axis becomes the point's x, the second its y.
//! - [`Mesh::slice`]: the cross-section with the plane `AXIS = VALUE` ([`SlicePlane`]),
//!   projected onto the two remaining axes in alphabetical order (`z` → `xy`, `y` → `xz`,
//!   `x` → `yz`). The cut's segments are sampled: their endpoints plus points every
//!   `spacing` along each segment (by default 1/200 of the mesh's bounding-box diagonal,
//!   [`DEFAULT_SPACING_FRACTION`]). Which samples are neighbours along the cut is known
//!   exactly, and is returned as ground truth ([`Section::edges`], [`Section::curves`]), in
//!   the same shape as [`synth::sample::Truth`](crate::synth::sample::Truth).
//!
//! ```
//! use outliner::io::mesh::{Mesh, Plane, SlicePlane};
//! # fn main() -> Result<(), Box<dyn std::error::Error>> {
//! let cube = Mesh::unit_cube();
//! assert_eq!(cube.project(Plane::Xz)[5], [1.0, 1.0]); // vertex 5 is (1, 0, 1)
//!
//! // The cube cut at half height: a unit square, sampled every 0.25.
//! let section = cube.slice("z=0.5".parse::<SlicePlane>()?, Some(0.25))?;
//! // 8 cut vertices (the corners, and the middle of each side where a wall's diagonal
//! // is cut), and one sample between each two of them.
//! assert_eq!(section.cut_vertices, 8);
//! assert_eq!(section.points.len(), 16);
//! assert_eq!(section.curves.len(), 1);
//! assert!(section.curves[0].closed);
//! assert_eq!(section.edges.len(), 16); // a closed chain: as many edges as points
//! # Ok(())
//! # }
//! ```

use crate::geometry::Point;
use std::collections::HashMap;
use std::fmt;
use std::str::FromStr;

/// A point in space, `[x, y, z]`.
pub type Point3 = [f64; 3];

/// The default sampling spacing along a cross-section, as a fraction of the mesh's
/// bounding-box diagonal: 1/200.
///
/// ```
/// use outliner::io::mesh::{Mesh, DEFAULT_SPACING_FRACTION};
/// let cube = Mesh::unit_cube();
/// let cut = cube.slice("z=0.5".parse().unwrap(), None).unwrap();
/// // Each side of the unit square (split in two at a wall's diagonal) is sampled at
/// // √3/200 ≈ 0.0087 or less: 116 steps per side.
/// assert!(DEFAULT_SPACING_FRACTION * cube.diagonal() < 0.0087);
/// assert_eq!(cut.points.len(), 4 * 116);
/// ```
pub const DEFAULT_SPACING_FRACTION: f64 = 1.0 / 200.0;

/// The most points [`Mesh::slice`] will produce (a spacing too small for the mesh is an
/// error, not an out-of-memory).
///
/// ```
/// use outliner::io::mesh::{Mesh, MeshError};
/// let err = Mesh::unit_cube().slice("z=0.5".parse().unwrap(), Some(1e-7)).unwrap_err();
/// assert!(matches!(err, MeshError::TooManySamples { .. }));
/// ```
pub const MAX_SECTION_POINTS: usize = 10_000_000;

/// A coordinate axis.
///
/// ```
/// use outliner::io::mesh::Axis;
/// assert_eq!("Z".parse::<Axis>(), Ok(Axis::Z));
/// assert_eq!(Axis::Y.index(), 1);
/// assert!("w".parse::<Axis>().is_err());
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Axis {
    /// The first coordinate.
    X,
    /// The second coordinate.
    Y,
    /// The third coordinate.
    Z,
}

impl Axis {
    /// The coordinate's position in a [`Point3`]: 0, 1 or 2.
    ///
    /// ```
    /// assert_eq!(outliner::io::mesh::Axis::Z.index(), 2);
    /// ```
    pub fn index(self) -> usize {
        match self {
            Axis::X => 0,
            Axis::Y => 1,
            Axis::Z => 2,
        }
    }

    /// The axis's name, `x`, `y` or `z`.
    ///
    /// ```
    /// assert_eq!(outliner::io::mesh::Axis::X.name(), "x");
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            Axis::X => "x",
            Axis::Y => "y",
            Axis::Z => "z",
        }
    }
}

impl fmt::Display for Axis {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Axis {
    type Err = String;

    fn from_str(s: &str) -> Result<Axis, String> {
        match s.trim().to_ascii_lowercase().as_str() {
            "x" => Ok(Axis::X),
            "y" => Ok(Axis::Y),
            "z" => Ok(Axis::Z),
            _ => Err(format!("unknown axis \"{s}\" (expected x, y or z)")),
        }
    }
}

/// A coordinate plane to project onto: the first named axis becomes the point's x, the
/// second its y. The default is `xy` (drop z).
///
/// `xz` is the footprint of a y-up model (glTF, most OBJ exports); seen from above (+y) it
/// is mirrored, as the x–z axes of a right-handed y-up frame are when drawn x right, z up.
///
/// ```
/// use outliner::io::mesh::{Axis, Plane};
/// assert_eq!("xz".parse::<Plane>(), Ok(Plane::Xz));
/// assert_eq!(Plane::Xz.project([1.0, 2.0, 3.0]), [1.0, 3.0]);
/// assert_eq!(Plane::across(Axis::X), Plane::Yz);
/// assert_eq!(Plane::default(), Plane::Xy);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash)]
pub enum Plane {
    /// `(x, y)`: drop z.
    #[default]
    Xy,
    /// `(x, z)`: drop y.
    Xz,
    /// `(y, z)`: drop x.
    Yz,
}

impl Plane {
    /// The two axes kept, in order.
    ///
    /// ```
    /// use outliner::io::mesh::{Axis, Plane};
    /// assert_eq!(Plane::Yz.axes(), [Axis::Y, Axis::Z]);
    /// ```
    pub fn axes(self) -> [Axis; 2] {
        match self {
            Plane::Xy => [Axis::X, Axis::Y],
            Plane::Xz => [Axis::X, Axis::Z],
            Plane::Yz => [Axis::Y, Axis::Z],
        }
    }

    /// The axis dropped.
    ///
    /// ```
    /// use outliner::io::mesh::{Axis, Plane};
    /// assert_eq!(Plane::Xz.normal(), Axis::Y);
    /// ```
    pub fn normal(self) -> Axis {
        match self {
            Plane::Xy => Axis::Z,
            Plane::Xz => Axis::Y,
            Plane::Yz => Axis::X,
        }
    }

    /// The plane perpendicular to `axis`, the one a cut along `axis` is projected onto.
    ///
    /// ```
    /// use outliner::io::mesh::{Axis, Plane};
    /// assert_eq!(Plane::across(Axis::Y), Plane::Xz);
    /// ```
    pub fn across(axis: Axis) -> Plane {
        match axis {
            Axis::X => Plane::Yz,
            Axis::Y => Plane::Xz,
            Axis::Z => Plane::Xy,
        }
    }

    /// A point's coordinates on the plane.
    ///
    /// ```
    /// use outliner::io::mesh::Plane;
    /// assert_eq!(Plane::Yz.project([1.0, 2.0, 3.0]), [2.0, 3.0]);
    /// ```
    pub fn project(self, p: Point3) -> Point {
        let [a, b] = self.axes();
        [p[a.index()], p[b.index()]]
    }

    /// The plane's name: `xy`, `xz` or `yz`.
    ///
    /// ```
    /// assert_eq!(outliner::io::mesh::Plane::Xz.name(), "xz");
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            Plane::Xy => "xy",
            Plane::Xz => "xz",
            Plane::Yz => "yz",
        }
    }
}

impl fmt::Display for Plane {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Plane {
    type Err = String;

    fn from_str(s: &str) -> Result<Plane, String> {
        match s.trim().to_ascii_lowercase().as_str() {
            "xy" => Ok(Plane::Xy),
            "xz" => Ok(Plane::Xz),
            "yz" => Ok(Plane::Yz),
            _ => Err(format!("unknown plane \"{s}\" (expected xy, xz or yz)")),
        }
    }
}

/// An axis-aligned cutting plane, `AXIS = VALUE`, written `z=1.5` on the command line.
///
/// ```
/// use outliner::io::mesh::{Axis, SlicePlane};
/// let cut: SlicePlane = "y = -2.5".parse().unwrap();
/// assert_eq!(cut, SlicePlane { axis: Axis::Y, value: -2.5 });
/// assert_eq!(cut.to_string(), "y=-2.5");
/// assert!("z".parse::<SlicePlane>().is_err());
/// assert!("z=inf".parse::<SlicePlane>().is_err());
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SlicePlane {
    /// The axis the plane is perpendicular to.
    pub axis: Axis,
    /// Where it crosses that axis.
    pub value: f64,
}

impl fmt::Display for SlicePlane {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}={}", self.axis, self.value)
    }
}

impl FromStr for SlicePlane {
    type Err = String;

    fn from_str(s: &str) -> Result<SlicePlane, String> {
        let Some((axis, value)) = s.split_once('=') else {
            return Err(format!(
                "expected AXIS=VALUE (such as z=1.5), found \"{s}\""
            ));
        };
        let axis: Axis = axis.parse()?;
        let value: f64 = value
            .trim()
            .parse()
            .map_err(|_| format!("expected a number after \"=\", found \"{}\"", value.trim()))?;
        if !value.is_finite() {
            return Err(format!(
                "the plane's position {value} is not a finite number"
            ));
        }
        Ok(SlicePlane { axis, value })
    }
}

/// A named run of vertices of a [`Mesh`] (an OBJ object, a glTF primitive), for messages
/// that name where a point came from.
///
/// ```
/// use outliner::io::mesh::{Mesh, MeshPart};
/// let mut mesh = Mesh::unit_cube();
/// mesh.parts.push(MeshPart { first_vertex: 4, label: "mesh 0 primitive 1".into() });
/// assert_eq!(mesh.vertex_origin(3).unwrap(), "vertex 3");
/// assert_eq!(mesh.vertex_origin(6).unwrap(), "mesh 0 primitive 1 vertex 2");
/// ```
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct MeshPart {
    /// The index of the part's first vertex in [`Mesh::positions`]; the part runs to the
    /// next part's first vertex.
    pub first_vertex: usize,
    /// What the part is, such as `object "walls"` or `mesh 0 primitive 1`.
    pub label: String,
}

/// A triangle mesh in space: vertex positions and triangles indexing them.
///
/// ```
/// use outliner::io::mesh::Mesh;
/// let mesh = Mesh {
///     positions: vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
///     triangles: vec![[0, 1, 2]],
///     parts: vec![],
/// };
/// assert_eq!(mesh.vertex_origin(2), Some("vertex 2".to_owned()));
/// assert_eq!(mesh.bounding_box(), Some([[0.0, 0.0, 0.0], [1.0, 1.0, 0.0]]));
/// ```
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Mesh {
    /// The vertices.
    pub positions: Vec<Point3>,
    /// Triangles, each three indices into `positions` (any orientation; degenerate
    /// triangles are allowed and ignored by [`slice`](Mesh::slice)).
    pub triangles: Vec<[u32; 3]>,
    /// Named runs of vertices, sorted by first vertex (may be empty).
    pub parts: Vec<MeshPart>,
}

/// The cross-section of a mesh: sample points and which of them are neighbours along the
/// cut.
///
/// Points are numbered in the order of the curves: each curve's samples in order along it
/// (a point where curves meet belongs to each of them but is listed once), the cut's
/// vertices first.
///
/// ```
/// use outliner::io::mesh::Mesh;
/// let cut = Mesh::unit_cube().slice("y=0.5".parse().unwrap(), Some(1.0)).unwrap();
/// // Projected onto xz: the corners and the four faces' diagonals cut.
/// assert_eq!((cut.points.len(), cut.cut_vertices), (8, 8));
/// let ring: Vec<_> = cut.curves[0].vertices.iter().map(|&i| cut.points[i]).collect();
/// assert_eq!(ring.len(), 8);
/// assert!(cut.edges.iter().all(|&[i, j]| i < j));
/// ```
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Section {
    /// The samples, in the plane's coordinates (see [`Plane::across`]).
    pub points: Vec<Point>,
    /// How many samples are vertices of the cut (segment endpoints, where the plane
    /// crosses a mesh edge); the others lie inside segments.
    pub cut_vertices: usize,
    /// Each curve of the cut: its samples in order.
    pub curves: Vec<SectionCurve>,
    /// The true neighbour edges, consecutive samples along each curve, `[i, j]` with
    /// `i < j`, sorted.
    pub edges: Vec<[usize; 2]>,
}

/// One curve of a [`Section`].
///
/// ```
/// use outliner::io::mesh::{Mesh, SectionCurve};
/// let cut = Mesh::unit_cube().slice("x=0.5".parse().unwrap(), Some(1.0)).unwrap();
/// let curve: &SectionCurve = &cut.curves[0];
/// assert!(curve.closed);
/// assert_eq!(curve.vertices.len(), cut.points.len());
/// ```
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SectionCurve {
    /// Whether the curve is closed (its last sample joins its first): always, for the cut
    /// of a closed (watertight) mesh.
    pub closed: bool,
    /// Sample indices in order along the curve.
    pub vertices: Vec<usize>,
}

/// Why a mesh gave no points.
///
/// ```
/// use outliner::io::mesh::{Mesh, MeshError};
/// let err = Mesh::default().slice("z=0".parse().unwrap(), None).unwrap_err();
/// assert_eq!(err, MeshError::NoVertices);
/// assert_eq!(err.to_string(), "the mesh has no vertices");
/// ```
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MeshError {
    /// The mesh has no vertices.
    #[error("the mesh has no vertices")]
    NoVertices,
    /// A cut was asked of a mesh without triangles.
    #[error("the mesh has no triangles to slice (only vertices, points or lines)")]
    NoTriangles,
    /// The cutting plane does not cross any triangle.
    #[error(
        "the plane {plane} misses the mesh (its {axis} runs from {min} to {max})",
        axis = .plane.axis
    )]
    Misses {
        /// The plane.
        plane: SlicePlane,
        /// The mesh's smallest coordinate along the plane's axis.
        min: f64,
        /// Its largest.
        max: f64,
    },
    /// The sampling spacing is not a positive finite number.
    #[error("the slice spacing must be a positive number, found {0:?}")]
    Spacing(f64),
    /// A vertex position is not finite (NaN or infinite, as written or after the node
    /// transforms).
    #[error("{vertex}: position {position:?} is not finite")]
    NotFinite {
        /// The vertex, such as `node 2 mesh 0 primitive 0 vertex 7`.
        vertex: String,
        /// Its position.
        position: Point3,
    },
    /// The mesh is too large for a default spacing (its bounding-box diagonal overflows).
    #[error("the mesh's extent overflows a double: give --slice-spacing")]
    NoDefaultSpacing,
    /// The spacing would give too many points.
    #[error(
        "a spacing of {spacing:?} along a cut {length:?} long gives more than {MAX_SECTION_POINTS} points"
    )]
    TooManySamples {
        /// The spacing asked for.
        spacing: f64,
        /// The total length of the cut.
        length: f64,
    },
    /// A triangle names a vertex that does not exist.
    #[error("triangle {triangle} names vertex {vertex}, but there are only {count} vertices")]
    BadIndex {
        /// The triangle's index.
        triangle: usize,
        /// The vertex index it names.
        vertex: u32,
        /// How many vertices there are.
        count: usize,
    },
}

impl Mesh {
    /// The cube `[0, 1]³`, eight vertices (vertex `i` has x = bit 0, y = bit 1, z = bit 2
    /// of `i`) and twelve triangles facing outwards; for examples and tests.
    ///
    /// ```
    /// let cube = outliner::io::mesh::Mesh::unit_cube();
    /// assert_eq!((cube.positions.len(), cube.triangles.len()), (8, 12));
    /// assert_eq!(cube.positions[5], [1.0, 0.0, 1.0]);
    /// ```
    pub fn unit_cube() -> Mesh {
        let positions = (0..8)
            .map(|i| [(i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64])
            .collect();
        let quads: [[u32; 4]; 6] = [
            [0, 2, 3, 1], // z = 0, facing -z
            [4, 5, 7, 6], // z = 1
            [0, 1, 5, 4], // y = 0
            [2, 6, 7, 3], // y = 1
            [0, 4, 6, 2], // x = 0
            [1, 3, 7, 5], // x = 1
        ];
        let triangles = quads
            .iter()
            .flat_map(|q| [[q[0], q[1], q[2]], [q[0], q[2], q[3]]])
            .collect();
        Mesh {
            positions,
            triangles,
            parts: Vec::new(),
        }
    }

    /// Every vertex projected onto `plane`, in vertex order (point `i` is vertex `i`).
    ///
    /// # Example
    /// ```
    /// use outliner::io::mesh::{Mesh, Plane};
    /// let footprint = Mesh::unit_cube().project(Plane::Xy);
    /// assert_eq!(footprint.len(), 8); // each corner twice: the reader reports duplicates
    /// assert_eq!(footprint[3], [1.0, 1.0]);
    /// ```
    pub fn project(&self, plane: Plane) -> Vec<Point> {
        self.positions.iter().map(|&p| plane.project(p)).collect()
    }

    /// The smallest box holding every vertex, `[min, max]`; `None` without vertices.
    ///
    /// ```
    /// use outliner::io::mesh::Mesh;
    /// assert_eq!(Mesh::unit_cube().bounding_box(), Some([[0.0; 3], [1.0; 3]]));
    /// assert_eq!(Mesh::default().bounding_box(), None);
    /// ```
    pub fn bounding_box(&self) -> Option<[Point3; 2]> {
        let first = *self.positions.first()?;
        let mut b = [first, first];
        for p in &self.positions {
            for k in 0..3 {
                b[0][k] = b[0][k].min(p[k]);
                b[1][k] = b[1][k].max(p[k]);
            }
        }
        Some(b)
    }

    /// The length of the bounding box's diagonal (0 without vertices).
    ///
    /// ```
    /// let d = outliner::io::mesh::Mesh::unit_cube().diagonal();
    /// assert!((d - 3f64.sqrt()).abs() < 1e-15);
    /// ```
    pub fn diagonal(&self) -> f64 {
        self.bounding_box().map_or(0.0, |[lo, hi]| {
            let d = [hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]];
            (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt()
        })
    }

    /// Where vertex `index` came from: `vertex 7`, or `object "walls" vertex 3` when the
    /// mesh has named [`parts`](Mesh::parts).
    ///
    /// ```
    /// let cube = outliner::io::mesh::Mesh::unit_cube();
    /// assert_eq!(cube.vertex_origin(7).as_deref(), Some("vertex 7"));
    /// assert_eq!(cube.vertex_origin(8), None);
    /// ```
    pub fn vertex_origin(&self, index: usize) -> Option<String> {
        if index >= self.positions.len() {
            return None;
        }
        Some(part_origin(&self.parts, index))
    }

    /// Cuts the mesh with `plane` and samples the cross-section: the cut's vertices (where
    /// the plane crosses a mesh edge) and points every `spacing` along its segments (by
    /// default [`DEFAULT_SPACING_FRACTION`] of the [`diagonal`](Mesh::diagonal)),
    /// projected onto [`Plane::across`] the plane's axis.
    ///
    /// # Errors
    /// [`MeshError::NoVertices`], [`MeshError::NoTriangles`], [`MeshError::Misses`] when
    /// no triangle crosses the plane, [`MeshError::Spacing`] for a spacing that is not
    /// positive and finite, [`MeshError::TooManySamples`], [`MeshError::BadIndex`].
    ///
    /// # Example
    /// ```
    /// use outliner::io::mesh::{Axis, Mesh, MeshError, SlicePlane};
    /// let cube = Mesh::unit_cube();
    /// let cut = cube.slice(SlicePlane { axis: Axis::X, value: 0.25 }, Some(1.0)).unwrap();
    /// // The corners of the square, in (y, z), and the four faces' diagonals crossed.
    /// assert_eq!(cut.points.len(), 8);
    /// assert!(cut.points.contains(&[1.0, 1.0]));
    /// let miss = cube.slice(SlicePlane { axis: Axis::Z, value: 3.0 }, None).unwrap_err();
    /// assert_eq!(miss.to_string(), "the plane z=3 misses the mesh (its z runs from 0 to 1)");
    /// ```
    ///
    /// # Algorithm
    /// Each vertex is classified by the sign of `p[axis] − value`, a vertex exactly on
    /// the plane counting as above it (a symbolic perturbation of the plane downwards), so
    /// every triangle is either uncut or cut along exactly two of its edges, and a
    /// triangle lying in the plane is never cut. The crossing point of a mesh edge is
    /// computed once from its lower to its upper endpoint, so the triangles sharing the
    /// edge share the point exactly; a crossing at a vertex is that vertex. Cut vertices
    /// at the same position are merged and zero-length segments dropped; the segments are
    /// then chained into curves, breaking chains at vertices of degree other than two.
    ///
    /// # Complexity
    /// O(t + s) for t triangles and s samples, expected (hashing mesh edges).
    pub fn slice(&self, plane: SlicePlane, spacing: Option<f64>) -> Result<Section, MeshError> {
        let count = self.positions.len();
        let Some([lo, hi]) = self.bounding_box() else {
            return Err(MeshError::NoVertices);
        };
        if self.triangles.is_empty() {
            return Err(MeshError::NoTriangles);
        }
        let spacing = match spacing {
            Some(spacing) => spacing,
            None => {
                let default = self.diagonal() * DEFAULT_SPACING_FRACTION;
                if !(default.is_finite() && default > 0.0) {
                    return Err(MeshError::NoDefaultSpacing);
                }
                default
            }
        };
        if !(spacing.is_finite() && spacing > 0.0) {
            return Err(MeshError::Spacing(spacing));
        }
        let axis = plane.axis.index();
        let onto = Plane::across(plane.axis);
        let above = |v: u32| self.positions[v as usize][axis] >= plane.value;
        // The crossing point of the mesh edge from `below` to `up`.
        let crossing = |below: u32, up: u32| -> Point {
            let (a, b) = (self.positions[below as usize], self.positions[up as usize]);
            let (da, db) = (a[axis] - plane.value, b[axis] - plane.value);
            if db == 0.0 {
                return onto.project(b);
            }
            let t = da / (da - db);
            let p = [
                a[0] + t * (b[0] - a[0]),
                a[1] + t * (b[1] - a[1]),
                a[2] + t * (b[2] - a[2]),
            ];
            onto.project(p)
        };

        let mut cut = Cut::default();
        let mut by_edge: HashMap<(u32, u32), usize> = HashMap::new();
        for (k, tri) in self.triangles.iter().enumerate() {
            if let Some(&vertex) = tri.iter().find(|&&v| v as usize >= count) {
                return Err(MeshError::BadIndex {
                    triangle: k,
                    vertex,
                    count,
                });
            }
            let up = tri.map(above);
            let mut ends = [0usize; 2];
            let mut found = 0;
            for e in 0..3 {
                let (u, w) = (tri[e], tri[(e + 1) % 3]);
                let (su, sw) = (up[e], up[(e + 1) % 3]);
                if su == sw {
                    continue;
                }
                let (below, upper) = if su { (w, u) } else { (u, w) };
                let node = *by_edge
                    .entry((below, upper))
                    .or_insert_with(|| cut.node(crossing(below, upper)));
                if found < 2 {
                    ends[found] = node;
                }
                found += 1;
            }
            if found == 2 {
                cut.segment(ends[0], ends[1]);
            }
        }
        if cut.segments.is_empty() {
            return Err(MeshError::Misses {
                plane,
                min: lo[axis],
                max: hi[axis],
            });
        }
        cut.sample(spacing)
    }
}

impl Mesh {
    /// Checks that every vertex position is finite.
    ///
    /// # Errors
    /// [`MeshError::NotFinite`] naming the first vertex that is not.
    ///
    /// # Example
    /// ```
    /// use outliner::io::mesh::Mesh;
    /// let mut mesh = Mesh::unit_cube();
    /// assert!(mesh.check_finite().is_ok());
    /// mesh.positions[5][1] = f64::NAN;
    /// assert_eq!(mesh.check_finite().unwrap_err().to_string(), "vertex 5: position [1.0, NaN, 1.0] is not finite");
    /// ```
    pub fn check_finite(&self) -> Result<(), MeshError> {
        match self
            .positions
            .iter()
            .position(|p| !p.iter().all(|c| c.is_finite()))
        {
            Some(i) => Err(MeshError::NotFinite {
                vertex: part_origin(&self.parts, i),
                position: self.positions[i],
            }),
            None => Ok(()),
        }
    }
}

/// `vertex 7`, or `object "walls" vertex 3` inside a part.
pub(crate) fn part_origin(parts: &[MeshPart], index: usize) -> String {
    let at = parts.partition_point(|p| p.first_vertex <= index);
    match at.checked_sub(1).map(|k| &parts[k]) {
        Some(part) => format!("{} vertex {}", part.label, index - part.first_vertex),
        None => format!("vertex {index}"),
    }
}

/// The cut under construction: merged vertices and segments between them.
#[derive(Default)]
struct Cut {
    points: Vec<Point>,
    by_position: HashMap<[u64; 2], usize>,
    segments: Vec<[usize; 2]>,
    seen: std::collections::HashSet<[usize; 2]>,
}

impl Cut {
    /// The cut vertex at `p`, merging exact repeats (`-0.0` and `0.0` are one).
    fn node(&mut self, p: Point) -> usize {
        let key = p.map(|c| if c == 0.0 { 0 } else { c.to_bits() });
        *self.by_position.entry(key).or_insert_with(|| {
            self.points.push(p);
            self.points.len() - 1
        })
    }

    fn segment(&mut self, a: usize, b: usize) {
        let key = [a.min(b), a.max(b)];
        if a != b && self.seen.insert(key) {
            self.segments.push(key);
        }
    }

    /// Chains the segments into curves and samples them.
    fn sample(self, spacing: f64) -> Result<Section, MeshError> {
        let n = self.points.len();
        let mut adjacent: Vec<Vec<(usize, usize)>> = vec![Vec::new(); n];
        for (s, &[a, b]) in self.segments.iter().enumerate() {
            adjacent[a].push((b, s));
            adjacent[b].push((a, s));
        }
        let length = |a: usize, b: usize| {
            let (p, q) = (self.points[a], self.points[b]);
            (q[0] - p[0]).hypot(q[1] - p[1])
        };
        let total: f64 = self.segments.iter().map(|&[a, b]| length(a, b)).sum();
        if total / spacing + n as f64 > MAX_SECTION_POINTS as f64 {
            return Err(MeshError::TooManySamples {
                spacing,
                length: total,
            });
        }

        // Chains between vertices of degree other than two first, then the cycles.
        let mut used = vec![false; self.segments.len()];
        let mut chains: Vec<(bool, Vec<usize>)> = Vec::new();
        let walk = |start: usize, first: (usize, usize), used: &mut Vec<bool>| {
            let mut chain = vec![start];
            let (mut at, mut via) = first;
            loop {
                used[via] = true;
                if at == start {
                    return (true, chain);
                }
                chain.push(at);
                let next = if adjacent[at].len() == 2 {
                    adjacent[at].iter().copied().find(|&(_, s)| !used[s])
                } else {
                    None
                };
                match next {
                    Some(step) => (at, via) = step,
                    None => return (false, chain),
                }
            }
        };
        for (v, steps) in adjacent.iter().enumerate() {
            if steps.len() != 2 {
                for &step in steps {
                    if !used[step.1] {
                        chains.push(walk(v, step, &mut used));
                    }
                }
            }
        }
        for (v, steps) in adjacent.iter().enumerate() {
            if let Some(&step) = steps.iter().find(|&&(_, s)| !used[s]) {
                chains.push(walk(v, step, &mut used));
            }
        }

        let mut section = Section::default();
        let mut index: Vec<Option<usize>> = vec![None; n];
        let mut place = |v: usize, points: &mut Vec<Point>| {
            *index[v].get_or_insert_with(|| {
                points.push(self.points[v]);
                points.len() - 1
            })
        };
        let mut pending: Vec<Vec<usize>> = Vec::new();
        // Cut vertices first (so they are numbered 0..cut_vertices), in curve order.
        for (_, chain) in &chains {
            pending.push(
                chain
                    .iter()
                    .map(|&v| place(v, &mut section.points))
                    .collect(),
            );
        }
        section.cut_vertices = section.points.len();
        for ((closed, chain), numbered) in chains.iter().zip(pending) {
            let mut vertices = Vec::new();
            let hops = if *closed {
                chain.len()
            } else {
                chain.len() - 1
            };
            for h in 0..hops {
                let (a, b) = (chain[h], chain[(h + 1) % chain.len()]);
                vertices.push(numbered[h]);
                // (A hair under, so that a side of exactly k spacings gets k steps.)
                let steps = (length(a, b) / spacing * (1.0 - 1e-12)).ceil().max(1.0) as usize;
                let (p, q) = (self.points[a], self.points[b]);
                for k in 1..steps {
                    let f = k as f64 / steps as f64;
                    section
                        .points
                        .push([p[0] + f * (q[0] - p[0]), p[1] + f * (q[1] - p[1])]);
                    vertices.push(section.points.len() - 1);
                }
            }
            if !*closed {
                vertices.push(numbered[chain.len() - 1]);
            }
            let m = vertices.len();
            let pairs = if *closed { m } else { m - 1 };
            for h in 0..pairs {
                let (i, j) = (vertices[h], vertices[(h + 1) % m]);
                section.edges.push([i.min(j), i.max(j)]);
            }
            section.curves.push(SectionCurve {
                closed: *closed,
                vertices,
            });
        }
        section.edges.sort_unstable();
        section.edges.dedup();
        Ok(section)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn prism(ring: &[[f64; 2]], height: f64) -> Mesh {
        let n = ring.len() as u32;
        let mut positions = Vec::new();
        for z in [0.0, height] {
            positions.extend(ring.iter().map(|p| [p[0], p[1], z]));
        }
        let mut triangles = Vec::new();
        for i in 0..n {
            let j = (i + 1) % n;
            triangles.push([i, j, n + j]);
            triangles.push([i, n + j, n + i]);
        }
        // Caps as fans (fine for the convex and star-shaped rings used here).
        for i in 1..n - 1 {
            triangles.push([0, i + 1, i]);
            triangles.push([n, n + i, n + i + 1]);
        }
        Mesh {
            positions,
            triangles,
            parts: Vec::new(),
        }
    }

    #[test]
    fn a_cut_through_vertices_is_one_closed_curve() {
        // Cutting the cube exactly at its bottom face: the face is "above" (on the plane
        // counts as above), so nothing is below and the plane misses.
        let cube = Mesh::unit_cube();
        let at_face = SlicePlane {
            axis: Axis::Z,
            value: 0.0,
        };
        assert!(matches!(
            cube.slice(at_face, None),
            Err(MeshError::Misses { .. })
        ));
        // At the top face, the side walls are cut along the top edges.
        let top = SlicePlane {
            axis: Axis::Z,
            value: 1.0,
        };
        let s = cube.slice(top, Some(10.0)).unwrap();
        assert_eq!(s.points.len(), 4);
        assert_eq!(s.cut_vertices, 4);
        assert_eq!(s.curves.len(), 1);
        assert!(s.curves[0].closed);
        assert_eq!(s.edges.len(), 4);
    }

    #[test]
    fn samples_lie_on_the_outline_and_chain_in_order() {
        let l = [
            [0.0, 0.0],
            [4.0, 0.0],
            [4.0, 1.0],
            [1.0, 1.0],
            [1.0, 3.0],
            [0.0, 3.0],
        ];
        let mesh = prism(&l, 2.0);
        let s = mesh
            .slice(
                SlicePlane {
                    axis: Axis::Z,
                    value: 0.7,
                },
                Some(0.1),
            )
            .unwrap();
        assert_eq!(s.curves.len(), 1);
        let curve = &s.curves[0];
        assert!(curve.closed);
        assert_eq!(curve.vertices.len(), s.points.len());
        // The six corners, and each wall's diagonal cut 0.35 of the way along the wall.
        assert_eq!(s.cut_vertices, 12);
        // Walls 4, 1, 3, 2, 1, 3 split 0.35 : 0.65 and sampled every 0.1 at most:
        // 14 + 26, 4 + 7, 11 + 20, 7 + 13, 4 + 7, 11 + 20 steps.
        assert_eq!(s.points.len(), 144);
        for w in curve.vertices.windows(2) {
            let (p, q) = (s.points[w[0]], s.points[w[1]]);
            assert!((q[0] - p[0]).hypot(q[1] - p[1]) <= 0.1 + 1e-12);
        }
        for p in &s.points {
            let on_edge = (0..6).any(|i| {
                let (a, b) = (l[i], l[(i + 1) % 6]);
                let cross = (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]);
                cross.abs() < 1e-12
                    && p[0] >= a[0].min(b[0]) - 1e-12
                    && p[0] <= a[0].max(b[0]) + 1e-12
                    && p[1] >= a[1].min(b[1]) - 1e-12
                    && p[1] <= a[1].max(b[1]) + 1e-12
            });
            assert!(on_edge, "{p:?}");
        }
    }

    #[test]
    fn an_open_surface_gives_an_open_chain() {
        // Two triangles of a vertical wall: the cut is one open segment, sampled.
        let mesh = Mesh {
            positions: vec![
                [0.0, 0.0, 0.0],
                [1.0, 0.0, 0.0],
                [1.0, 0.0, 1.0],
                [0.0, 0.0, 1.0],
            ],
            triangles: vec![[0, 1, 2], [0, 2, 3]],
            parts: Vec::new(),
        };
        let s = mesh
            .slice(
                SlicePlane {
                    axis: Axis::Z,
                    value: 0.5,
                },
                Some(0.25),
            )
            .unwrap();
        assert_eq!(s.curves.len(), 1);
        assert!(!s.curves[0].closed);
        assert_eq!(s.points.len(), 5); // 2 ends + 3 inside
        assert_eq!(s.edges.len(), 4);
        assert_eq!(s.cut_vertices, 3); // the two ends and the diagonal's crossing
    }

    #[test]
    fn bad_inputs_are_errors() {
        let empty = Mesh::default();
        let cut = SlicePlane {
            axis: Axis::Z,
            value: 0.5,
        };
        assert_eq!(empty.slice(cut, None), Err(MeshError::NoVertices));
        let points_only = Mesh {
            positions: vec![[0.0; 3]],
            ..Mesh::default()
        };
        assert_eq!(points_only.slice(cut, None), Err(MeshError::NoTriangles));
        let cube = Mesh::unit_cube();
        assert_eq!(cube.slice(cut, Some(0.0)), Err(MeshError::Spacing(0.0)));
        assert!(matches!(
            cube.slice(cut, Some(1e-9)),
            Err(MeshError::TooManySamples { .. })
        ));
        let mut broken = Mesh::unit_cube();
        broken.triangles.push([0, 1, 99]);
        assert!(matches!(
            broken.slice(cut, None),
            Err(MeshError::BadIndex { vertex: 99, .. })
        ));
    }

    #[test]
    fn vertex_origins_name_parts() {
        let mut mesh = Mesh::unit_cube();
        mesh.parts = vec![
            MeshPart {
                first_vertex: 0,
                label: "object \"a\"".into(),
            },
            MeshPart {
                first_vertex: 4,
                label: "object \"b\"".into(),
            },
        ];
        assert_eq!(mesh.vertex_origin(5).unwrap(), "object \"b\" vertex 1");
        assert_eq!(mesh.vertex_origin(3).unwrap(), "object \"a\" vertex 3");
        assert_eq!(mesh.vertex_origin(8), None);
    }
}
