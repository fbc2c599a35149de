//! Wavefront OBJ output of lines: every input point as a vertex (so vertex `k + 1` is input
//! point `k`), and one `l` element per chain of indices.

use crate::geometry::Point;
use std::io::Write;

/// A chain of input indices; a closed one repeats its first index at the end of its `l`
/// element.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Chain {
    /// Whether the last vertex joins the first.
    pub closed: bool,
    /// Input indices in order.
    pub vertices: Vec<usize>,
}

/// The OBJ text: `v x y 0` for every point, then `l` elements (1-based indices).
///
/// # Example
/// ```
/// use outliner::io::obj::{Chain, lines};
/// let points = [[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]];
/// let text = lines(&points, &[Chain { closed: true, vertices: vec![0, 1, 2] }]);
/// assert!(text.ends_with("l 1 2 3 1\n"));
/// assert_eq!(text.lines().filter(|l| l.starts_with("v ")).count(), 3);
/// ```
pub fn lines(points: &[Point], chains: &[Chain]) -> String {
    let mut out = Vec::new();
    // Writing into memory cannot fail, and the text is ASCII.
    let _ = write_lines(&mut out, points, chains);
    String::from_utf8(out).unwrap_or_default()
}

/// Writes the text of [`lines`] straight to `out`.
///
/// # Errors
/// When the writer fails.
pub fn write_lines(out: &mut dyn Write, points: &[Point], chains: &[Chain]) -> std::io::Result<()> {
    out.write_all(b"# outliner: every input point is a vertex, in input order\n")?;
    for p in points {
        writeln!(out, "v {} {} 0", p[0], p[1])?;
    }
    for chain in chains {
        out.write_all(b"l")?;
        let closing = if chain.closed {
            chain.vertices.first()
        } else {
            None
        };
        for &v in chain.vertices.iter().chain(closing) {
            write!(out, " {}", v + 1)?;
        }
        out.write_all(b"\n")?;
    }
    Ok(())
}
