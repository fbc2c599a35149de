//! Wavefront OBJ input: the vertices and elements as a [`Mesh`].
//!
//! Read: `v x y z` (an optional `w` divides the others; three colour components after
//! the coordinates are ignored), faces `f` (triangulated as fans), lines `l` (each
//! segment a degenerate triangle, which a cut ignores) and points `p` (each a degenerate
//! triangle, so the vertex is kept), and objects or groups `o`, `g`. Indices may be
//! negative (relative to the vertices read so far) and carry texture and normal indices
//! (`1/2/3`, `1//3`), which are ignored, as are every other statement (`vt`, `vn`,
//! `usemtl`, `mtllib`, `s`) and comments (`#`). Each object or group is a [`MeshPart`]
//! holding the vertices its elements use, in the order of first use, so a vertex shared by
//! two objects appears in each (and is reported as a duplicate point). An OBJ whose
//! vertices no element uses (a point cloud of `v` lines) gives all its vertices. Every
//! error names the 1-based line.
//!
//! ```
//! use outliner::io::obj_read;
//! # fn main() -> Result<(), Box<dyn std::error::Error>> {
//! let text = "# a unit square in z = 2\nv 0 0 2\nv 1 0 2\nv 1 1 2\nv 0 1 2\nf 1 2 3 4\n";
//! let mesh = obj_read::parse(text.as_bytes())?;
//! assert_eq!(mesh.positions.len(), 4);
//! assert_eq!(mesh.triangles, [[0, 1, 2], [0, 2, 3]]);
//!
//! let err = obj_read::parse(b"v 0 0 0\nf 1 2 3\n").unwrap_err();
//! assert_eq!(err.to_string(), "OBJ line 2: vertex index 2 is past the 1 vertices");
//! # Ok(())
//! # }
//! ```

use super::echo::echo;
use super::mesh::{Mesh, MeshPart};
use std::collections::HashMap;

/// Why an OBJ file gave no mesh.
///
/// ```
/// use outliner::io::obj_read::{parse, ObjError};
/// let err = parse(b"").unwrap_err();
/// assert!(matches!(err, ObjError::NoVertices));
/// assert_eq!(err.to_string(), "OBJ: no vertices (no `v` lines)");
/// ```
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum ObjError {
    /// A line could not be read.
    #[error("OBJ line {line}: {message}")]
    Line {
        /// The 1-based line.
        line: usize,
        /// What was wrong (quoting the line, cut and escaped).
        message: String,
    },
    /// The file is not UTF-8 text.
    #[error("OBJ line {line}: not UTF-8 text")]
    NotUtf8 {
        /// The 1-based line of the first invalid byte.
        line: usize,
    },
    /// The file has no vertices.
    #[error("OBJ: no vertices (no `v` lines)")]
    NoVertices,
}

/// An element: its line and the 0-based vertex indices it names.
struct Element {
    line: usize,
    kind: Kind,
    vertices: Vec<usize>,
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum Kind {
    Face,
    Line,
    Point,
}

/// An object or group and its elements.
struct Object {
    name: String,
    elements: Vec<Element>,
}

/// Parses an OBJ file's bytes.
///
/// # Errors
/// [`ObjError::Line`] naming the line of a malformed `v`, `f`, `l` or `p` statement or an
/// index out of range; [`ObjError::NotUtf8`]; [`ObjError::NoVertices`].
///
/// # Example
/// ```
/// use outliner::io::obj_read::{parse, ObjError};
/// assert!(matches!(parse(b"# nothing here\n"), Err(ObjError::NoVertices)));
/// let err = parse(b"v 1 2\n").unwrap_err(); // two coordinates
/// assert_eq!(err.to_string(), r#"OBJ line 1: expected three numbers after `v` (and an optional w), found "v 1 2""#);
/// // A point cloud: no elements, every vertex.
/// assert_eq!(parse(b"v 1 2 3\nv 4 5 6\n").unwrap().positions, [[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]]);
/// // A point element keeps its vertex beside a face.
/// let mesh = parse(b"v 0 0 0\nv 1 0 0\nv 0 1 0\nv 5 5 5\nf 1 2 3\np 4\n").unwrap();
/// assert_eq!(mesh.positions.len(), 4);
/// ```
///
/// # Complexity
/// O(size of the file), expected (vertex indices are hashed per object).
pub fn parse(bytes: &[u8]) -> Result<Mesh, ObjError> {
    let text = std::str::from_utf8(bytes).map_err(|e| ObjError::NotUtf8 {
        line: 1 + bytes[..e.valid_up_to()]
            .iter()
            .filter(|&&b| b == b'\n')
            .count(),
    })?;
    let mut vertices: Vec<[f64; 3]> = Vec::new();
    let mut objects = vec![Object {
        name: "unnamed_object".to_owned(),
        elements: Vec::new(),
    }];
    for (k, raw) in text.lines().enumerate() {
        let line = k + 1;
        let content = raw.split('#').next().unwrap_or_default();
        let mut words = content.split_whitespace();
        let Some(keyword) = words.next() else {
            continue;
        };
        let error = |message: String| ObjError::Line { line, message };
        match keyword {
            "v" => {
                let position = vertex(words).ok_or_else(|| {
                    error(format!(
                        "expected three numbers after `v` (and an optional w), found \"{}\"",
                        echo(content.trim())
                    ))
                })?;
                if !position.iter().all(|c| c.is_finite()) {
                    return Err(error(format!(
                        "vertex {}: \"{}\" is not a finite position",
                        vertices.len() + 1,
                        echo(content.trim())
                    )));
                }
                vertices.push(position);
            }
            "f" | "l" | "p" => {
                let kind = match keyword {
                    "f" => Kind::Face,
                    "l" => Kind::Line,
                    _ => Kind::Point,
                };
                let least = match kind {
                    Kind::Face => 3,
                    Kind::Line => 2,
                    Kind::Point => 1,
                };
                let indices = words
                    .map(|w| index(w, vertices.len()).map_err(&error))
                    .collect::<Result<Vec<usize>, ObjError>>()?;
                if indices.len() < least {
                    return Err(error(format!(
                        "`{keyword}` needs at least {least} vertices, found \"{}\"",
                        echo(content.trim())
                    )));
                }
                let object = objects.last_mut().expect("there is always an object");
                object.elements.push(Element {
                    line,
                    kind,
                    vertices: indices,
                });
            }
            "o" | "g" => {
                let name = content.trim()[keyword.len()..].trim();
                let name = if name.is_empty() {
                    "unnamed_object"
                } else {
                    name
                };
                let object = objects.last_mut().expect("there is always an object");
                if object.elements.is_empty() {
                    object.name = name.to_owned();
                } else {
                    objects.push(Object {
                        name: name.to_owned(),
                        elements: Vec::new(),
                    });
                }
            }
            _ => {} // vt, vn, usemtl, mtllib, s, ...: nothing to do with positions
        }
    }
    if vertices.is_empty() {
        return Err(ObjError::NoVertices);
    }
    build(&vertices, &objects)
}

/// The mesh of the objects: each object's vertices in the order of first use.
fn build(vertices: &[[f64; 3]], objects: &[Object]) -> Result<Mesh, ObjError> {
    let mut mesh = Mesh::default();
    let used: Vec<&Object> = objects.iter().filter(|o| !o.elements.is_empty()).collect();
    if used.is_empty() {
        mesh.positions = vertices.to_vec();
        return Ok(mesh);
    }
    for object in &used {
        let first = mesh.positions.len();
        let mut local: HashMap<usize, u32> = HashMap::new();
        for element in &object.elements {
            let mut corner = |v: usize| -> Result<u32, ObjError> {
                if v >= vertices.len() {
                    return Err(ObjError::Line {
                        line: element.line,
                        message: format!(
                            "vertex index {} is past the {} vertices",
                            v + 1,
                            vertices.len()
                        ),
                    });
                }
                if let Some(&id) = local.get(&v) {
                    return Ok(id);
                }
                let id = u32::try_from(mesh.positions.len()).map_err(|_| ObjError::Line {
                    line: element.line,
                    message: "more than 2³² vertices".to_owned(),
                })?;
                mesh.positions.push(vertices[v]);
                local.insert(v, id);
                Ok(id)
            };
            let ids = element
                .vertices
                .iter()
                .map(|&v| corner(v))
                .collect::<Result<Vec<u32>, ObjError>>()?;
            match element.kind {
                Kind::Face => {
                    for pair in ids[1..].windows(2) {
                        mesh.triangles.push([ids[0], pair[0], pair[1]]);
                    }
                }
                Kind::Line => {
                    for pair in ids.windows(2) {
                        mesh.triangles.push([pair[0], pair[1], pair[1]]);
                    }
                }
                Kind::Point => mesh.triangles.extend(ids.iter().map(|&v| [v, v, v])),
            }
        }
        if used.len() > 1 {
            mesh.parts.push(MeshPart {
                first_vertex: first,
                label: format!("object \"{}\"", echo(&object.name)),
            });
        }
    }
    Ok(mesh)
}

/// The coordinates of a `v` statement: `x y z`, `x y z w` (divided by `w`, which must not
/// be zero) or `x y z r g b` (the colour ignored).
fn vertex<'a>(words: impl Iterator<Item = &'a str>) -> Option<[f64; 3]> {
    let values = words
        .map(str::parse::<f64>)
        .collect::<Result<Vec<f64>, _>>()
        .ok()?;
    match values[..] {
        [x, y, z] | [x, y, z, _, _, _] => Some([x, y, z]),
        [x, y, z, w] if w != 0.0 => Some([x / w, y / w, z / w]),
        _ => None,
    }
}

/// The 0-based vertex an element's word names (`7`, `-1`, `7/2/5`, `7//5`), given the
/// vertices read so far; an index past the end is checked once the file is read (OBJ
/// allows naming vertices defined later).
fn index(word: &str, read: usize) -> Result<usize, String> {
    let bad = || format!("\"{}\" is not a vertex index", echo(word));
    let position = word.split('/').next().unwrap_or_default();
    let value: i64 = position.parse().map_err(|_| bad())?;
    match value {
        0 => Err(format!(
            "vertex index 0 in \"{}\" (indices start at 1)",
            echo(word)
        )),
        v if v > 0 => usize::try_from(v - 1).map_err(|_| bad()),
        v => {
            let back = usize::try_from(v.unsigned_abs()).map_err(|_| bad())?;
            read.checked_sub(back).ok_or_else(|| {
                format!(
                    "relative vertex index {v} reaches before the first vertex ({read} read so far)"
                )
            })
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn objects_are_parts_and_lines_are_kept() {
        let text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 5 5 5\no first\nf 1 2 3\no second\nl 3 4\n";
        let mesh = parse(text.as_bytes()).unwrap();
        assert_eq!(mesh.positions.len(), 5); // vertex 3 is in both objects
        assert_eq!(mesh.parts.len(), 2);
        assert_eq!(mesh.vertex_origin(4).unwrap(), "object \"second\" vertex 1");
        assert_eq!(mesh.triangles.len(), 2); // the line as a degenerate triangle
    }

    #[test]
    fn garbage_is_an_error_not_a_panic() {
        for bytes in [
            &b"\xff\xfe\x00garbage"[..],
            b"v 1 2 x\n",
            b"v 0 0 0\nf 0 1 2\n",
            b"v 0 0 0\nf -5 1 1\n",
            b"f 1 2 3\n",
            b"",
        ] {
            assert!(parse(bytes).is_err(), "{bytes:?}");
        }
    }

    #[test]
    fn every_error_names_its_line() {
        for (text, line) in [
            ("v 0 0 0\nv 1 2 zz\n", 2),
            ("v 0 0 0\n\n# c\nv 1\n", 4),
            ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n", 4),
            ("v 0 0 0\nf 0 1 1\n", 2),
            ("v 0 0 0\nv 1 0 0\nf -5 1 2\n", 3),
            ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n", 4),
            ("v 0 0 0\nl 1\n", 2),
            ("v 0 0 0\np\n", 2),
            ("v 0 0 0\np x\n", 2),
            ("v 0 0 0\nv 0 0 0 0\n", 2),
            ("v 0 0 0\nv 0 0 0 1 1\n", 2),
            ("v 0 0 0\nf 1/1/1 99999999999999999999 1\n", 2),
        ] {
            let err = parse(text.as_bytes()).unwrap_err();
            assert!(
                matches!(err, ObjError::Line { line: l, .. } if l == line),
                "{text:?}: {err}"
            );
        }
        let err = parse(b"v 0 0 0\n\n\xff\n").unwrap_err();
        assert_eq!(err, ObjError::NotUtf8 { line: 3 });
    }

    #[test]
    fn points_keep_their_vertices_and_indices_may_be_relative() {
        let mesh =
            parse(b"v 0 0 0\nv 1 0 0\nv 0 1 0\nv 5 5 5\nv 6 6 6\nf -5/1 2//3 3/2/1\np 4 -1\n")
                .unwrap();
        assert_eq!(mesh.positions.len(), 5);
        assert_eq!(mesh.triangles, [[0, 1, 2], [3, 3, 3], [4, 4, 4]]);
        let mesh = parse(b"v 2 4 6 2\nv 1 1 1 0.5 0.5 0.5\np 1 2\n").unwrap();
        assert_eq!(mesh.positions, [[1.0, 2.0, 3.0], [1.0, 1.0, 1.0]]);
    }
}
