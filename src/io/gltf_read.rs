//! glTF 2.0 input (`.gltf` JSON and `.glb` binary), through the `gltf` crate: the
//! triangles of the scene, with node transforms applied, as a [`Mesh`].
//!
//! The `gltf` crate parses and validates the document (without its `import` feature, so no
//! image decoding and no file access of its own); the buffers are resolved here: the GLB
//! binary chunk, `data:` URIs with base64 payloads (embedded buffers), and relative file
//! URIs next to the `.gltf` file. Accessors are read here too, with every offset, stride
//! and count checked against the buffer, so a malformed file is an error, never a panic.
//!
//! What is read: the default scene (or the first scene; with no scenes, every root node;
//! with no nodes, every mesh untransformed). Every node's world transform (its parents'
//! matrices times its own, computed in `f64`) is applied to its mesh's `POSITION`s; a mesh
//! used by several nodes is read once per node. Triangles come from primitives in mode
//! triangles, triangle strip or triangle fan, indexed or not; point and line primitives
//! give vertices only. Positions must be `FLOAT` `VEC3` (sparse accessors are applied).
//!
//! ```
//! use outliner::io::gltf_read;
//! # fn main() -> Result<(), Box<dyn std::error::Error>> {
//! // One triangle, its three positions in an embedded base64 buffer (36 bytes of f32).
//! let mut bytes = Vec::new();
//! for v in [0.0f32, 0.0, 0.0, 2.0, 0.0, 0.0, 0.0, 0.0, 2.0] {
//!     bytes.extend(v.to_le_bytes());
//! }
//! let uri = format!("data:application/octet-stream;base64,{}", gltf_read::base64_encode(&bytes));
//! let json = serde_json::json!({
//!     "asset": {"version": "2.0"},
//!     "buffers": [{"byteLength": 36, "uri": uri}],
//!     "bufferViews": [{"buffer": 0, "byteLength": 36}],
//!     "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
//!                    "min": [0, 0, 0], "max": [2, 0, 2]}],
//!     "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
//!     "nodes": [{"mesh": 0, "translation": [10, 0, 0]}],
//!     "scenes": [{"nodes": [0]}]
//! });
//! let mesh = gltf_read::parse(json.to_string().as_bytes(), None)?;
//! assert_eq!(mesh.positions, [[10.0, 0.0, 0.0], [12.0, 0.0, 0.0], [10.0, 0.0, 2.0]]);
//! assert_eq!(mesh.triangles, [[0, 1, 2]]);
//! # Ok(())
//! # }
//! ```

use super::budget::PointBudget;
use super::echo::echo;
use super::mesh::{Mesh, MeshPart, Point3};
use gltf::accessor::{DataType, Dimensions};
use gltf::mesh::{Mode, Semantic};
use std::path::Path;

/// Why a glTF file gave no mesh.
///
/// ```
/// use outliner::io::gltf_read::{parse, GltfError};
/// let err = parse(b"glTF\x02\0\0\0\x08\0\0\0", None).unwrap_err();
/// assert!(matches!(err, GltfError::Glb(_)));
/// assert_eq!(err.to_string(), "not a valid GLB file: declared length 8 is shorter than a header and a chunk");
/// ```
#[derive(Debug, thiserror::Error)]
pub enum GltfError {
    /// The file is not glTF: not JSON, not a valid document, a broken GLB container.
    #[error("not a valid glTF file: {0}")]
    Parse(#[source] gltf::Error),
    /// The GLB header is broken in a way the `gltf` crate does not check.
    #[error("not a valid GLB file: {0}")]
    Glb(String),
    /// A buffer cannot be resolved or is shorter than it says.
    #[error("buffer {buffer}: {message}")]
    Buffer {
        /// The buffer's index.
        buffer: usize,
        /// What was wrong.
        message: String,
    },
    /// An accessor does not fit its buffer or has an unexpected type.
    #[error("accessor {accessor}: {message}")]
    Accessor {
        /// The accessor's index.
        accessor: usize,
        /// What was wrong.
        message: String,
    },
    /// The node hierarchy loops.
    #[error("the node hierarchy has a cycle (through node {node})")]
    Cycle {
        /// A node on the cycle.
        node: usize,
    },
    /// A node is the child of two nodes (glTF requires a tree).
    #[error("node {node} has two parents, nodes {} and {} (glTF nodes form trees)", .parents[0], .parents[1])]
    SharedNode {
        /// The node.
        node: usize,
        /// Two of its parents.
        parents: [usize; 2],
    },
    /// The scene, every instance of its meshes counted, is over the point budget.
    #[error(
        "the scene holds {total} {what} (every instance of its meshes counted), more than the {max} the point budget allows; raise it with --max-points N"
    )]
    Budget {
        /// `vertices`, `indices` or `triangles`.
        what: &'static str,
        /// How many.
        total: u64,
        /// The limit: the point budget (three times it for indices).
        max: u64,
    },
    /// A primitive has no `POSITION` attribute (which glTF requires).
    #[error("no vertex positions: {at} has no POSITION attribute")]
    MissingPositions {
        /// The primitive, such as `meshes[0].primitives[1]`.
        at: String,
    },
    /// No primitive has positions.
    #[error("no vertex positions: no mesh primitive in the scene has a POSITION attribute")]
    NoPositions,
}

fn accessor_error(accessor: usize, message: impl Into<String>) -> GltfError {
    GltfError::Accessor {
        accessor,
        message: message.into(),
    }
}

/// Parses a `.gltf` or `.glb` file's bytes; `base` is the directory that relative buffer
/// URIs are resolved against (`None`, as for standard input, makes them an error).
///
/// # Errors
/// [`GltfError::Parse`] for bytes that are not a valid glTF document,
/// [`GltfError::Glb`], [`GltfError::Buffer`] for a missing, undecodable or short buffer,
/// [`GltfError::Accessor`] for data outside its buffer or positions that are not `FLOAT
/// VEC3`, [`GltfError::Cycle`], [`GltfError::MissingPositions`] for a primitive without
/// positions, and [`GltfError::NoPositions`] when nothing in the scene has any.
///
/// # Example
/// ```
/// use outliner::io::gltf_read::{parse, GltfError};
/// let empty = br#"{"asset": {"version": "2.0"}, "meshes": []}"#;
/// assert!(matches!(parse(empty, None), Err(GltfError::NoPositions)));
/// assert!(matches!(parse(b"solid cube", None), Err(GltfError::Parse(_))));
/// ```
///
/// # Complexity
/// O(size of the file + vertices and indices read).
pub fn parse(bytes: &[u8], base: Option<&Path>) -> Result<Mesh, GltfError> {
    parse_within(bytes, base, PointBudget::default())
}

/// Parses a `.gltf` or `.glb` file as [`parse`], giving at most `budget` vertices (every
/// instance of a mesh counted) and as many triangles: the totals are counted from the
/// accessors before anything is allocated.
///
/// # Errors
/// As [`parse`], and [`GltfError::Budget`] for a scene with more.
///
/// # Example
/// ```
/// use outliner::io::{budget::PointBudget, gltf_read::{parse_within, GltfError}};
/// let doc = br#"{"asset": {"version": "2.0"},
///     "buffers": [{"byteLength": 12, "uri": "data:;base64,AAAAAAAAAAAAAAAA"}],
///     "bufferViews": [{"buffer": 0, "byteLength": 12}],
///     "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4000000000, "type": "VEC3",
///                    "min": [0, 0, 0], "max": [0, 0, 0]}],
///     "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}]}"#;
/// let err = parse_within(doc, None, PointBudget::default()).unwrap_err();
/// assert!(matches!(err, GltfError::Budget { .. }), "{err}");
/// ```
pub fn parse_within(
    bytes: &[u8],
    base: Option<&Path>,
    budget: PointBudget,
) -> Result<Mesh, GltfError> {
    if let Some(header) = bytes.strip_prefix(b"glTF") {
        // The crate subtracts the header size from the declared length unchecked.
        let length = header
            .get(4..8)
            .map(|b| u32::from_le_bytes([b[0], b[1], b[2], b[3]]) as usize);
        match length {
            None => return Err(GltfError::Glb("truncated header".to_owned())),
            Some(n) if n < 20 => {
                return Err(GltfError::Glb(format!(
                    "declared length {n} is shorter than a header and a chunk"
                )));
            }
            Some(_) => {}
        }
    }
    let gltf = validated(bytes)?;
    let instances = instances(&gltf.document)?;
    check_totals(&instances, budget)?;
    let buffers = resolve_buffers(&gltf, base)?;
    let data = Data {
        backing: buffers
            .iter()
            .fold(bytes.len(), |n, b| n.saturating_add(b.len())),
        buffers: &buffers,
    };
    let mut mesh = Mesh::default();
    for (m, world, node) in &instances {
        add_mesh(&mut mesh, m, world, &data, *node)?;
    }
    if mesh.positions.is_empty() {
        return Err(GltfError::NoPositions);
    }
    Ok(mesh)
}

/// A mesh to read, its world matrix, and the node that places it (`None` for a document
/// without nodes).
type Instance<'a> = (gltf::Mesh<'a>, Matrix, Option<usize>);

/// The meshes of the scene in depth-first order with their world matrices: the default
/// scene (or the first); with no scenes, every root node; with no nodes, every mesh.
///
/// # Errors
/// [`GltfError::SharedNode`] for a node with two parents (which glTF forbids, and which
/// would let a small file name 2⁴⁰ instances), [`GltfError::Cycle`].
fn instances(document: &gltf::Document) -> Result<Vec<Instance<'_>>, GltfError> {
    let mut parent: Vec<Option<usize>> = vec![None; document.nodes().len()];
    for node in document.nodes() {
        for c in node.children() {
            if let Some(first) = parent[c.index()].replace(node.index()) {
                return Err(GltfError::SharedNode {
                    node: c.index(),
                    parents: [first, node.index()],
                });
            }
        }
    }
    // (node, parent's world matrix, depth)
    let mut stack: Vec<(gltf::Node, Matrix, usize)> = Vec::new();
    let scene = document
        .default_scene()
        .or_else(|| document.scenes().next());
    let mut out = Vec::new();
    if let Some(scene) = scene {
        stack.extend(scene.nodes().map(|n| (n, IDENTITY, 0)));
    } else if document.nodes().len() > 0 {
        stack.extend(
            document
                .nodes()
                .filter(|n| parent[n.index()].is_none())
                .map(|n| (n, IDENTITY, 0)),
        );
    } else {
        out.extend(document.meshes().map(|m| (m, IDENTITY, None)));
    }
    stack.reverse();
    let limit = document.nodes().len();
    while let Some((node, parent, depth)) = stack.pop() {
        if depth > limit {
            return Err(GltfError::Cycle { node: node.index() });
        }
        let world = multiply(&parent, &local_matrix(&node));
        if let Some(m) = node.mesh() {
            out.push((m, world, Some(node.index())));
        }
        let children: Vec<_> = node.children().collect();
        for c in children.into_iter().rev() {
            stack.push((c, world, depth + 1));
        }
    }
    Ok(out)
}

/// Checks the vertex, index and triangle totals over every instance against the budget
/// (at most `budget` vertices and triangles, three times as many indices), from the
/// accessors' counts alone.
fn check_totals(instances: &[Instance], budget: PointBudget) -> Result<(), GltfError> {
    let (mut vertices, mut indices, mut triangles) = (0u64, 0u64, 0u64);
    for (m, _, _) in instances {
        for primitive in m.primitives() {
            let Some(positions) = primitive.get(&Semantic::Positions) else {
                continue;
            };
            let count = positions.count() as u64;
            vertices = vertices.saturating_add(count);
            let corners = primitive.indices().map_or(count, |a| a.count() as u64);
            indices = indices.saturating_add(corners);
            triangles = triangles.saturating_add(match primitive.mode() {
                Mode::Triangles => corners / 3,
                Mode::TriangleStrip | Mode::TriangleFan => corners.saturating_sub(2),
                _ => 0,
            });
        }
    }
    let max = budget.max();
    for (what, total, max) in [
        ("vertices", vertices, max),
        ("indices", indices, max.saturating_mul(3)),
        ("triangles", triangles, max),
    ] {
        if total > max {
            return Err(GltfError::Budget { what, total, max });
        }
    }
    Ok(())
}

/// Parses and validates the document. The `gltf` crate's validation indexes the accessor
/// of every `POSITION` before checking that it exists (and panics when it does not), so
/// those indices are checked here first.
fn validated(bytes: &[u8]) -> Result<gltf::Gltf, GltfError> {
    let raw = gltf::Gltf::from_slice_without_validation(bytes).map_err(GltfError::Parse)?;
    let root = raw.document.as_json();
    let positions = gltf::json::validation::Checked::Valid(Semantic::Positions);
    for (m, mesh) in root.meshes.iter().enumerate() {
        for (p, primitive) in mesh.primitives.iter().enumerate() {
            if let Some(index) = primitive.attributes.get(&positions)
                && index.value() >= root.accessors.len()
            {
                return Err(GltfError::Accessor {
                    accessor: index.value(),
                    message: format!(
                        "named by meshes[{m}].primitives[{p}] as POSITION, but there are only {} accessors",
                        root.accessors.len()
                    ),
                });
            }
        }
    }
    let blob = raw.blob;
    let document = gltf::Document::from_json(raw.document.into_json()).map_err(|error| {
        if let gltf::Error::Validation(problems) = &error {
            for (path, problem) in problems {
                let path = path.to_string();
                if let Some(at) = path.strip_suffix(".attributes[\"POSITION\"]")
                    && matches!(problem, gltf::json::validation::Error::Missing)
                {
                    return GltfError::MissingPositions { at: at.to_owned() };
                }
            }
        }
        GltfError::Parse(error)
    })?;
    Ok(gltf::Gltf { document, blob })
}

type Matrix = [[f64; 4]; 4]; // column-major, as glTF: m[column][row]

const IDENTITY: Matrix = [
    [1.0, 0.0, 0.0, 0.0],
    [0.0, 1.0, 0.0, 0.0],
    [0.0, 0.0, 1.0, 0.0],
    [0.0, 0.0, 0.0, 1.0],
];

fn multiply(a: &Matrix, b: &Matrix) -> Matrix {
    let mut m = [[0.0; 4]; 4];
    for (c, column) in m.iter_mut().enumerate() {
        for (r, value) in column.iter_mut().enumerate() {
            *value = (0..4).map(|k| a[k][r] * b[c][k]).sum();
        }
    }
    m
}

/// A node's local matrix, from its matrix or its translation, rotation (a unit
/// quaternion `[x, y, z, w]`) and scale, in `f64`.
fn local_matrix(node: &gltf::Node) -> Matrix {
    match node.transform() {
        gltf::scene::Transform::Matrix { matrix } => matrix.map(|c| c.map(f64::from)),
        gltf::scene::Transform::Decomposed {
            translation,
            rotation,
            scale,
        } => trs(
            translation.map(f64::from),
            rotation.map(f64::from),
            scale.map(f64::from),
        ),
    }
}

/// The matrix of a translation, a rotation (unit quaternion `[x, y, z, w]`) and a scale,
/// applied scale first: T · R · S.
fn trs(t: [f64; 3], [x, y, z, w]: [f64; 4], s: [f64; 3]) -> Matrix {
    let r = [
        [
            1.0 - 2.0 * (y * y + z * z),
            2.0 * (x * y + z * w),
            2.0 * (x * z - y * w),
        ],
        [
            2.0 * (x * y - z * w),
            1.0 - 2.0 * (x * x + z * z),
            2.0 * (y * z + x * w),
        ],
        [
            2.0 * (x * z + y * w),
            2.0 * (y * z - x * w),
            1.0 - 2.0 * (x * x + y * y),
        ],
    ];
    let mut m = IDENTITY;
    for c in 0..3 {
        for row in 0..3 {
            m[c][row] = r[c][row] * s[c];
        }
    }
    m[3] = [t[0], t[1], t[2], 1.0];
    m
}

fn apply(m: &Matrix, p: [f32; 3]) -> Point3 {
    let p = p.map(f64::from);
    let mut out = [0.0; 3];
    for (r, value) in out.iter_mut().enumerate() {
        *value = m[0][r] * p[0] + m[1][r] * p[1] + m[2][r] * p[2] + m[3][r];
    }
    out
}

fn resolve_buffers(gltf: &gltf::Gltf, base: Option<&Path>) -> Result<Vec<Vec<u8>>, GltfError> {
    let mut buffers = Vec::new();
    for buffer in gltf.document.buffers() {
        let index = buffer.index();
        let error = |message: String| GltfError::Buffer {
            buffer: index,
            message,
        };
        let data = match buffer.source() {
            gltf::buffer::Source::Bin => gltf
                .blob
                .clone()
                .ok_or_else(|| error("refers to the GLB binary chunk, which is missing".into()))?,
            gltf::buffer::Source::Uri(uri) if uri.starts_with("data:") => {
                let Some((header, payload)) = uri.split_once(',') else {
                    return Err(error("a data URI without a comma".into()));
                };
                if !header.ends_with(";base64") {
                    return Err(error("a data URI that is not base64".into()));
                }
                base64_decode(payload)
                    .ok_or_else(|| error("the data URI's base64 payload is malformed".into()))?
            }
            gltf::buffer::Source::Uri(uri) => {
                let Some(base) = base else {
                    return Err(error(format!(
                        "the external file \"{}\" cannot be found without a file's directory",
                        echo(uri)
                    )));
                };
                read_external(base, uri, buffer.length()).map_err(error)?
            }
        };
        if data.len() < buffer.length() {
            return Err(error(format!(
                "holds {} bytes, but its byteLength is {}",
                data.len(),
                buffer.length()
            )));
        }
        buffers.push(data);
    }
    Ok(buffers)
}

/// Reads at most `length` bytes of the file a relative URI names under `base`. The URI is
/// percent-decoded first, then must be a relative path (no scheme, no leading `/`, no
/// drive) that still lies under `base` once resolved (`..` and symbolic links followed),
/// and must name a regular file (not a device or a pipe) of at least `length` bytes.
fn read_external(base: &Path, uri: &str, length: usize) -> Result<Vec<u8>, String> {
    use std::io::Read;
    let shown = echo(uri);
    let refuse = |why: &str| {
        Err(format!(
            "only data URIs and relative paths inside the model's folder are read: \"{shown}\" {why}"
        ))
    };
    let Some(decoded) = percent_decode(uri) else {
        return refuse("does not decode to UTF-8");
    };
    let relative = Path::new(&decoded);
    if decoded.contains('\0') {
        return refuse("holds a NUL byte");
    }
    if decoded.contains(':') || decoded.starts_with('\\') {
        return refuse("is not a relative path (it has a scheme or a drive)");
    }
    if relative.is_absolute() || relative.has_root() {
        return refuse("is an absolute path");
    }
    let base = if base.as_os_str().is_empty() {
        Path::new(".")
    } else {
        base
    };
    let folder = base
        .canonicalize()
        .map_err(|e| format!("{}: {e}", base.display()))?;
    let path = base.join(relative);
    let resolved = path
        .canonicalize()
        .map_err(|e| format!("{}: {e}", path.display()))?;
    if !resolved.starts_with(&folder) {
        return refuse("leads outside it");
    }
    let regular = |metadata: &std::fs::Metadata| metadata.file_type().is_file();
    let metadata = std::fs::metadata(&resolved).map_err(|e| format!("{}: {e}", path.display()))?;
    if !regular(&metadata) {
        return refuse("is not a regular file");
    }
    let file = std::fs::File::open(&resolved).map_err(|e| format!("{}: {e}", path.display()))?;
    let metadata = file
        .metadata()
        .map_err(|e| format!("{}: {e}", path.display()))?;
    if !regular(&metadata) {
        return refuse("is not a regular file");
    }
    let mut data = Vec::new();
    file.take(length as u64)
        .read_to_end(&mut data)
        .map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(data)
}

/// Decodes `%XX` escapes (a `%` without two hex digits stays as it is); `None` when the
/// result is not UTF-8.
fn percent_decode(uri: &str) -> Option<String> {
    let bytes = uri.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        let hex = |b: u8| (b as char).to_digit(16);
        if bytes[i] == b'%'
            && i + 2 < bytes.len()
            && let (Some(h), Some(l)) = (hex(bytes[i + 1]), hex(bytes[i + 2]))
        {
            out.push((h * 16 + l) as u8);
            i += 3;
            continue;
        }
        out.push(bytes[i]);
        i += 1;
    }
    String::from_utf8(out).ok()
}

/// The bytes a document's accessors read: its buffers, and how many bytes the document
/// holds in all (its own and its buffers'), which bounds the zeros an accessor without a
/// buffer view may stand for.
struct Data<'b> {
    buffers: &'b [Vec<u8>],
    backing: usize,
}

/// Adds the primitives of mesh `m`, transformed by `world`.
fn add_mesh(
    mesh: &mut Mesh,
    m: &gltf::Mesh,
    world: &Matrix,
    data: &Data,
    node: Option<usize>,
) -> Result<(), GltfError> {
    for (k, primitive) in m.primitives().enumerate() {
        let Some(positions) = primitive.get(&Semantic::Positions) else {
            continue;
        };
        let a = positions.index();
        if positions.data_type() != DataType::F32 || positions.dimensions() != Dimensions::Vec3 {
            return Err(accessor_error(
                a,
                format!(
                    "POSITION must be FLOAT VEC3, found {:?} {:?}",
                    positions.data_type(),
                    positions.dimensions()
                ),
            ));
        }
        let elements = read_accessor(&positions, data)?;
        let first = mesh.positions.len();
        let count = positions.count();
        mesh.positions.extend(elements.chunks_exact(12).map(|c| {
            let f = |i: usize| f32::from_le_bytes([c[i], c[i + 1], c[i + 2], c[i + 3]]);
            apply(world, [f(0), f(4), f(8)])
        }));
        let label = match node {
            Some(n) => format!("node {n} mesh {} primitive {k}", m.index()),
            None => format!("mesh {} primitive {k}", m.index()),
        };
        mesh.parts.push(MeshPart {
            first_vertex: first,
            label,
        });
        let indices: Vec<u32> = match primitive.indices() {
            Some(accessor) => {
                let i = accessor.index();
                let size = match (accessor.data_type(), accessor.dimensions()) {
                    (DataType::U8, Dimensions::Scalar) => 1,
                    (DataType::U16, Dimensions::Scalar) => 2,
                    (DataType::U32, Dimensions::Scalar) => 4,
                    (t, d) => {
                        return Err(accessor_error(
                            i,
                            format!("indices must be unsigned scalars, found {t:?} {d:?}"),
                        ));
                    }
                };
                let values: Vec<u32> = read_accessor(&accessor, data)?
                    .chunks_exact(size)
                    .map(|c| match size {
                        1 => u32::from(c[0]),
                        2 => u32::from(u16::from_le_bytes([c[0], c[1]])),
                        _ => u32::from_le_bytes([c[0], c[1], c[2], c[3]]),
                    })
                    .collect();
                if let Some(&bad) = values.iter().find(|&&v| v as usize >= count) {
                    return Err(accessor_error(
                        i,
                        format!("index {bad} is past the {count} positions"),
                    ));
                }
                values
            }
            None => (0..u32::try_from(count).unwrap_or(u32::MAX)).collect(),
        };
        let offset = u32::try_from(first)
            .map_err(|_| accessor_error(a, "more than 2³² vertices in the scene"))?;
        let corner = |i: usize| indices[i] + offset;
        let n = indices.len();
        match primitive.mode() {
            Mode::Triangles => {
                for t in 0..n / 3 {
                    mesh.triangles
                        .push([corner(3 * t), corner(3 * t + 1), corner(3 * t + 2)]);
                }
            }
            Mode::TriangleStrip => {
                for t in 0..n.saturating_sub(2) {
                    mesh.triangles.push(if t % 2 == 0 {
                        [corner(t), corner(t + 1), corner(t + 2)]
                    } else {
                        [corner(t + 1), corner(t), corner(t + 2)]
                    });
                }
            }
            Mode::TriangleFan => {
                for t in 1..n.saturating_sub(1) {
                    mesh.triangles.push([corner(0), corner(t), corner(t + 1)]);
                }
            }
            Mode::Points | Mode::Lines | Mode::LineLoop | Mode::LineStrip => {}
        }
    }
    Ok(())
}

/// The elements of `accessor`, tightly packed (`count × size` bytes), with sparse
/// substitutions applied; every range checked. An accessor without a buffer view stands
/// for zeros (then its sparse values): at most as many bytes of them as the document holds,
/// so that a few hundred bytes cannot ask for gigabytes.
fn read_accessor(accessor: &gltf::Accessor, data: &Data) -> Result<Vec<u8>, GltfError> {
    let buffers = data.buffers;
    let a = accessor.index();
    let size = accessor.size();
    let count = accessor.count();
    let total = count
        .checked_mul(size)
        .ok_or_else(|| accessor_error(a, "too large"))?;
    if accessor.view().is_none() && total > data.backing {
        return Err(accessor_error(
            a,
            format!(
                "{count} elements without a buffer view ({total} bytes of zeros) is more than the {} bytes of the whole document; only a sparse accessor's given values are data",
                data.backing
            ),
        ));
    }
    let mut out = match accessor.view() {
        Some(view) => {
            let elements = view_elements(&view, accessor.offset(), count, size, buffers)
                .map_err(|m| accessor_error(a, m))?;
            let mut out = Vec::with_capacity(total);
            for e in elements {
                out.extend_from_slice(e);
            }
            out
        }
        None => vec![0u8; total], // no view: zeros (then sparse values, if any)
    };
    if let Some(sparse) = accessor.sparse() {
        let n = sparse.count();
        let indices = sparse.indices();
        let index_size = indices.index_type().size();
        let index_bytes = view_elements(&indices.view(), indices.offset(), n, index_size, buffers)
            .map_err(|m| accessor_error(a, format!("sparse indices: {m}")))?;
        let values = sparse.values();
        let value_bytes = view_elements(&values.view(), values.offset(), n, size, buffers)
            .map_err(|m| accessor_error(a, format!("sparse values: {m}")))?;
        for (i, v) in index_bytes.iter().zip(value_bytes) {
            let target = match index_size {
                1 => usize::from(i[0]),
                2 => usize::from(u16::from_le_bytes([i[0], i[1]])),
                _ => u32::from_le_bytes([i[0], i[1], i[2], i[3]]) as usize,
            };
            if target >= count {
                return Err(accessor_error(
                    a,
                    format!("sparse index {target} is past the {count} elements"),
                ));
            }
            out[target * size..(target + 1) * size].copy_from_slice(v);
        }
    }
    Ok(out)
}

/// `count` elements of `size` bytes from a buffer view, starting `offset` bytes in.
fn view_elements<'b>(
    view: &gltf::buffer::View,
    offset: usize,
    count: usize,
    size: usize,
    buffers: &'b [Vec<u8>],
) -> Result<Vec<&'b [u8]>, String> {
    if count == 0 {
        return Ok(Vec::new());
    }
    let buffer = buffers
        .get(view.buffer().index())
        .ok_or_else(|| format!("buffer {} does not exist", view.buffer().index()))?;
    let start = view.offset();
    let end = start
        .checked_add(view.length())
        .filter(|&e| e <= buffer.len())
        .ok_or_else(|| {
            format!(
                "buffer view {} (bytes {start} + {}) runs past its buffer of {} bytes",
                view.index(),
                view.length(),
                buffer.len()
            )
        })?;
    let bytes = &buffer[start..end];
    let stride = view.stride().unwrap_or(size);
    if stride < size {
        return Err(format!(
            "the byte stride {stride} is smaller than an element of {size} bytes"
        ));
    }
    let last = (count - 1)
        .checked_mul(stride)
        .and_then(|x| x.checked_add(offset))
        .and_then(|x| x.checked_add(size))
        .filter(|&x| x <= bytes.len())
        .ok_or_else(|| {
            format!(
                "{count} elements of {size} bytes (stride {stride}, offset {offset}) do not fit in buffer view {} of {} bytes",
                view.index(),
                bytes.len()
            )
        })?;
    debug_assert!(last <= bytes.len());
    Ok((0..count)
        .map(|k| &bytes[offset + k * stride..offset + k * stride + size])
        .collect())
}

const BASE64: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

/// Decodes standard base64 (also the URL-safe alphabet; padding optional); `None` for
/// any other character or a dangling final character.
///
/// ```
/// use outliner::io::gltf_read::base64_decode;
/// assert_eq!(base64_decode("aGVsbG8=").as_deref(), Some(&b"hello"[..]));
/// assert_eq!(base64_decode("aGVsbG8").as_deref(), Some(&b"hello"[..]));
/// assert_eq!(base64_decode("a$=="), None);
/// ```
pub fn base64_decode(text: &str) -> Option<Vec<u8>> {
    let text = text.trim_end_matches('=');
    let mut out = Vec::with_capacity(text.len() * 3 / 4);
    let (mut acc, mut bits) = (0u32, 0u32);
    for c in text.bytes() {
        let v = match c {
            b'A'..=b'Z' => c - b'A',
            b'a'..=b'z' => c - b'a' + 26,
            b'0'..=b'9' => c - b'0' + 52,
            b'+' | b'-' => 62,
            b'/' | b'_' => 63,
            _ => return None,
        };
        acc = (acc << 6) | u32::from(v);
        bits += 6;
        if bits >= 8 {
            bits -= 8;
            out.push((acc >> bits) as u8);
            acc &= (1 << bits) - 1;
        }
    }
    if bits >= 6 {
        return None; // one character left over: not a whole byte
    }
    Some(out)
}

/// Encodes bytes as standard base64 with padding (for writing embedded buffers).
///
/// ```
/// use outliner::io::gltf_read::{base64_decode, base64_encode};
/// assert_eq!(base64_encode(b"hello"), "aGVsbG8=");
/// assert_eq!(base64_decode(&base64_encode(&[0, 255, 7])).unwrap(), [0, 255, 7]);
/// ```
pub fn base64_encode(bytes: &[u8]) -> String {
    let mut out = String::with_capacity(bytes.len().div_ceil(3) * 4);
    for chunk in bytes.chunks(3) {
        let b = [
            chunk[0],
            *chunk.get(1).unwrap_or(&0),
            *chunk.get(2).unwrap_or(&0),
        ];
        let n = (u32::from(b[0]) << 16) | (u32::from(b[1]) << 8) | u32::from(b[2]);
        for k in 0..4 {
            if k <= chunk.len() {
                out.push(BASE64[((n >> (18 - 6 * k)) & 63) as usize] as char);
            } else {
                out.push('=');
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_quarter_turn_about_y() {
        // 90° about y: x → −z, z → x.
        let h = std::f64::consts::FRAC_1_SQRT_2;
        let m = trs([0.0; 3], [0.0, h, 0.0, h], [1.0; 3]);
        let p = apply(&m, [1.0, 0.0, 0.0]);
        assert!((p[0]).abs() < 1e-15 && (p[2] + 1.0).abs() < 1e-15, "{p:?}");
        let p = apply(&m, [0.0, 0.0, 1.0]);
        assert!((p[0] - 1.0).abs() < 1e-15 && p[2].abs() < 1e-15, "{p:?}");
    }

    #[test]
    fn base64_round_trips() {
        for n in 0..20u8 {
            let bytes: Vec<u8> = (0..n).map(|k| k.wrapping_mul(37)).collect();
            assert_eq!(base64_decode(&base64_encode(&bytes)).unwrap(), bytes);
        }
        assert_eq!(base64_decode("QQ"), Some(vec![b'A']));
        assert_eq!(base64_decode("Q"), None);
    }

    #[test]
    fn short_glb_headers_are_errors() {
        for bytes in [&b"glTF"[..], b"glTF\x02\0\0\0\x05\0\0\0", b"glTF\x02\0\0\0"] {
            assert!(
                matches!(parse(bytes, None), Err(GltfError::Glb(_))),
                "{bytes:?}"
            );
        }
    }

    #[test]
    fn sparse_positions_strips_fans_and_matrices() {
        // Buffer: one u8 sparse index (2, padded to 4 bytes), then its VEC3 value.
        let mut bytes = vec![2u8, 0, 0, 0];
        for v in [1.0f32, 2.0, 3.0] {
            bytes.extend(v.to_le_bytes());
        }
        let uri = format!("data:;base64,{}", base64_encode(&bytes));
        let doc = |mode: u32| {
            serde_json::json!({
                "asset": {"version": "2.0"},
                "buffers": [{"byteLength": 16, "uri": uri}],
                "bufferViews": [{"buffer": 0, "byteLength": 4},
                                {"buffer": 0, "byteOffset": 4, "byteLength": 12}],
                "accessors": [{"componentType": 5126, "count": 4, "type": "VEC3",
                               "min": [0, 0, 0], "max": [1, 2, 3],
                               "sparse": {"count": 1,
                                          "indices": {"bufferView": 0, "componentType": 5121},
                                          "values": {"bufferView": 1}}}],
                "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "mode": mode}]}],
                "nodes": [{"mesh": 0, "matrix": [2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 5, 0, 0, 1]}]
            })
            .to_string()
        };
        let strip = parse(doc(5).as_bytes(), None).unwrap(); // no scenes: the root nodes
        assert_eq!(
            strip.positions,
            [
                [5.0, 0.0, 0.0],
                [5.0, 0.0, 0.0],
                [7.0, 4.0, 6.0],
                [5.0, 0.0, 0.0]
            ]
        );
        assert_eq!(strip.triangles, [[0, 1, 2], [2, 1, 3]]);
        let fan = parse(doc(6).as_bytes(), None).unwrap();
        assert_eq!(fan.triangles, [[0, 1, 2], [0, 2, 3]]);
        let points = parse(doc(0).as_bytes(), None).unwrap();
        assert!(points.triangles.is_empty());
        // An external buffer without a directory to look in.
        let external = doc(4).replace(&uri, "tower.bin");
        assert!(matches!(
            parse(external.as_bytes(), None),
            Err(GltfError::Buffer { buffer: 0, .. })
        ));
    }

    #[test]
    fn a_missing_position_accessor_is_an_error_not_a_panic() {
        let doc = br#"{"asset": {"version": "2.0"}, "meshes": [{"primitives": [{"attributes": {"POSITION": 3}}]}]}"#;
        assert!(matches!(
            parse(doc, None),
            Err(GltfError::Accessor { accessor: 3, .. })
        ));
    }

    #[test]
    fn percent_decoding() {
        assert_eq!(percent_decode("my%20model.bin").unwrap(), "my model.bin");
        assert_eq!(percent_decode("100%").unwrap(), "100%");
        assert_eq!(percent_decode("a%2").unwrap(), "a%2");
        assert_eq!(percent_decode("%2Fetc").unwrap(), "/etc");
        assert_eq!(percent_decode("%ff"), None);
    }
}
