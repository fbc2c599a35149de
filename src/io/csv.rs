//! CSV output of edges: one edge a line, with both endpoints' indices and coordinates.

use crate::geometry::Point;
use std::io::Write;

/// `a,b,ax,ay,bx,by` lines under a header, for edges given as input indices into `points`.
/// Coordinates in the shortest form that reads back to the same `f64`.
///
/// # Example
/// ```
/// let points = [[0.0, 0.0], [1.5, 0.0], [0.0, 2.0]];
/// let text = outliner::io::csv::edges(&points, &[[0, 1], [1, 2]]);
/// assert_eq!(text, "a,b,ax,ay,bx,by\n0,1,0,0,1.5,0\n1,2,1.5,0,0,2\n");
/// ```
pub fn edges(points: &[Point], edges: &[[usize; 2]]) -> String {
    let mut out = Vec::new();
    // Writing into memory cannot fail, and the text is ASCII.
    let _ = write_edges(&mut out, points, edges.iter().copied());
    String::from_utf8(out).unwrap_or_default()
}

/// Writes the text of [`edges`] straight to `out`, one edge at a time as `edges` gives
/// them (so the edges of millions of triangles need not be listed first).
///
/// # Errors
/// When the writer fails.
///
/// # Example
/// ```
/// let points = [[0.0, 0.0], [1.5, 0.0]];
/// let mut out = Vec::new();
/// outliner::io::csv::write_edges(&mut out, &points, [[0, 1]]).unwrap();
/// assert_eq!(out, b"a,b,ax,ay,bx,by\n0,1,0,0,1.5,0\n");
/// ```
pub fn write_edges(
    out: &mut dyn Write,
    points: &[Point],
    edges: impl IntoIterator<Item = [usize; 2]>,
) -> std::io::Result<()> {
    out.write_all(b"a,b,ax,ay,bx,by\n")?;
    for [a, b] in edges {
        let (p, q) = (points[a], points[b]);
        writeln!(out, "{a},{b},{},{},{},{}", p[0], p[1], q[0], q[1])?;
    }
    Ok(())
}
