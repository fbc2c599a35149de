//! Well-known text input (OGC simple features): the vertices of every geometry, as points.
//!
//! One or more geometries, separated by white space, new lines or `;`: `POINT`,
//! `LINESTRING`, `POLYGON`, their `MULTI` forms and `GEOMETRYCOLLECTION` (nested), each
//! possibly `EMPTY`, with `Z`, `M` or `ZM` coordinates (only the first two are read), and
//! PostGIS's `SRID=3067;` prefix (its EPSG code becomes the input's [`Crs`]). Keywords are
//! case-insensitive; `MULTIPOINT` takes its points with or without their own brackets. A
//! polygon ring's closing vertex (the repeat of its first) is skipped, as in GeoJSON.
//!
//! Errors give the line and column and what was expected there; every point keeps its
//! line.
//!
//! ```
//! use outliner::io::crs::Crs;
//! use outliner::io::wkt_read;
//! # fn main() -> Result<(), Box<dyn std::error::Error>> {
//! let read = wkt_read::parse("SRID=3067;MULTIPOINT ((1 2), 3 4)\nPOLYGON ((0 0, 4 0, 0 3, 0 0))")?;
//! assert_eq!(read.points, [[1.0, 2.0], [3.0, 4.0], [0.0, 0.0], [4.0, 0.0], [0.0, 3.0]]);
//! assert_eq!(read.lines, [1, 1, 2, 2, 2]);
//! assert_eq!(read.crs, Some(Crs::Epsg(3067)));
//!
//! let err = wkt_read::parse("POINT (1 x)").unwrap_err();
//! assert_eq!(err.to_string(), "line 1, column 10: expected a number, found `x`");
//! # Ok(())
//! # }
//! ```

use super::crs::Crs;
use super::echo::echo;
use crate::geometry::Point;

/// The deepest nesting of `GEOMETRYCOLLECTION`s read (deeper input is refused, not
/// followed down the stack).
pub const MAX_DEPTH: usize = 32;

/// Points read from well-known text.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct WktPoints {
    /// The vertices' first two coordinates, in text order.
    pub points: Vec<Point>,
    /// The 1-based line of each point.
    pub lines: Vec<usize>,
    /// The coordinate reference system of an `SRID=` prefix (the first one given).
    pub crs: Option<Crs>,
}

/// What was wrong with well-known text, and where.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("line {line}, column {column}: {message}")]
pub struct WktError {
    /// 1-based line.
    pub line: usize,
    /// 1-based column, in characters.
    pub column: usize,
    /// What was expected, and what was found.
    pub message: String,
}

/// Reads every vertex of every geometry in `text`.
///
/// # Errors
/// A [`WktError`] for anything that is not well-known text, a coordinate that is not a
/// finite number, or collections nested deeper than [`MAX_DEPTH`].
///
/// # Example
/// ```
/// let read = outliner::io::wkt_read::parse("linestring z (0 0 5, 1 1 6)").unwrap();
/// assert_eq!(read.points, [[0.0, 0.0], [1.0, 1.0]]);
/// assert!(outliner::io::wkt_read::parse("POLYGON EMPTY").unwrap().points.is_empty());
/// ```
pub fn parse(text: &str) -> Result<WktPoints, WktError> {
    let mut parser = Parser {
        text,
        at: 0,
        read: WktPoints::default(),
        counted: (0, 0),
    };
    parser.skip_separators();
    if parser.at == text.len() {
        return Err(parser.error("expected a geometry such as POINT (1 2), found nothing".into()));
    }
    while parser.at < text.len() {
        parser.tagged_geometry(0)?;
        parser.skip_separators();
    }
    Ok(parser.read)
}

/// Whether `text` starts (after white space) like well-known text: a geometry keyword or
/// an `SRID=` prefix.
///
/// ```
/// use outliner::io::wkt_read::looks_like_wkt;
/// assert!(looks_like_wkt("  MultiPolygon (((0 0, 1 0, 0 1, 0 0)))"));
/// assert!(looks_like_wkt("SRID=4326;POINT(1 2)"));
/// assert!(!looks_like_wkt("1 2\n3 4\n"));
/// assert!(!looks_like_wkt("points,x,y"));
/// ```
pub fn looks_like_wkt(text: &str) -> bool {
    let start = text.trim_start();
    let word: String = start
        .chars()
        .take_while(|c| c.is_ascii_alphabetic())
        .collect::<String>()
        .to_ascii_uppercase();
    if word == "SRID" {
        return start[4..].trim_start().starts_with('=');
    }
    let rest = start[word.len()..].trim_start();
    let tagged = |tag: &str| {
        word.strip_prefix(tag)
            .is_some_and(|dims| ["", "Z", "M", "ZM"].contains(&dims))
    };
    let next = rest.chars().next();
    GEOMETRIES.iter().any(|&(tag, _)| tagged(tag))
        && (next == Some('(')
            || rest.to_ascii_uppercase().starts_with("EMPTY")
            || matches!(next, Some('Z' | 'M' | 'z' | 'm')))
}

/// The geometry keywords and what their brackets hold.
const GEOMETRIES: [(&str, Body); 7] = [
    ("POINT", Body::Position),
    ("LINESTRING", Body::Positions),
    ("POLYGON", Body::Rings),
    ("MULTIPOINT", Body::MultiPoint),
    ("MULTILINESTRING", Body::List(&Body::Positions)),
    ("MULTIPOLYGON", Body::List(&Body::Rings)),
    ("GEOMETRYCOLLECTION", Body::Collection),
];

/// The shape of a geometry's bracketed text.
#[derive(Debug, Clone, Copy)]
enum Body {
    /// `(x y)`
    Position,
    /// `(x y, x y, …)`
    Positions,
    /// `((…), (…))`, rings whose closing vertex is skipped.
    Rings,
    /// `(x y, …)` or `((x y), …)`
    MultiPoint,
    /// `(body, body, …)`, each possibly `EMPTY`.
    List(&'static Body),
    /// `(geometry, geometry, …)`
    Collection,
}

struct Parser<'a> {
    text: &'a str,
    at: usize,
    read: WktPoints,
    /// A byte offset and the new lines before it: where the line count last stopped, so
    /// that each point's line costs the text since the previous point, not all of it.
    counted: (usize, usize),
}

impl Parser<'_> {
    fn rest(&self) -> &str {
        &self.text[self.at..]
    }

    /// The 1-based line at the cursor.
    fn line(&mut self) -> usize {
        let (from, mut lines) = self.counted;
        let from = if self.at < from {
            lines = 0;
            0
        } else {
            from
        };
        lines += self.text[from..self.at].matches('\n').count();
        self.counted = (self.at, lines);
        lines + 1
    }

    fn error(&self, message: String) -> WktError {
        let before = &self.text[..self.at];
        let line = before.matches('\n').count() + 1;
        let line_start = before.rfind('\n').map_or(0, |k| k + 1);
        WktError {
            line,
            column: before[line_start..].chars().count() + 1,
            message,
        }
    }

    /// What is at the cursor, for messages: the next word or character.
    fn found(&self) -> String {
        let rest = self.rest();
        let word: String = rest
            .chars()
            .take_while(|c| c.is_ascii_alphanumeric() || matches!(c, '.' | '+' | '-'))
            .take(24)
            .collect();
        match (word.is_empty(), rest.chars().next()) {
            (_, None) => "the end of the text".into(),
            (false, _) => format!("`{word}`"),
            (true, Some(c)) => format!("{:?}", c),
        }
    }

    fn skip_space(&mut self) {
        let rest = self.rest();
        self.at += rest.len() - rest.trim_start().len();
    }

    fn skip_separators(&mut self) {
        loop {
            self.skip_space();
            if !self.eat(';') {
                break;
            }
        }
    }

    /// Consumes `c` (after white space) when it is next.
    fn eat(&mut self, c: char) -> bool {
        self.skip_space();
        if self.rest().starts_with(c) {
            self.at += c.len_utf8();
            true
        } else {
            false
        }
    }

    fn expect(&mut self, c: char) -> Result<(), WktError> {
        if self.eat(c) {
            Ok(())
        } else {
            Err(self.error(format!("expected `{c}`, found {}", self.found())))
        }
    }

    /// The next run of ASCII letters, upper-cased (empty when none).
    fn word(&mut self) -> String {
        self.skip_space();
        let word: String = self
            .rest()
            .chars()
            .take_while(|c| c.is_ascii_alphabetic())
            .collect();
        self.at += word.len();
        word.to_ascii_uppercase()
    }

    /// Consumes `EMPTY` when it is next.
    fn empty(&mut self) -> bool {
        self.skip_space();
        let rest = self.rest();
        let is_empty = rest.len() >= 5
            && rest.is_char_boundary(5)
            && rest[..5].eq_ignore_ascii_case("EMPTY")
            && !rest[5..].starts_with(|c: char| c.is_ascii_alphanumeric());
        if is_empty {
            self.at += 5;
        }
        is_empty
    }

    fn tagged_geometry(&mut self, depth: usize) -> Result<(), WktError> {
        if depth > MAX_DEPTH {
            return Err(self.error(format!(
                "geometry collections nested deeper than {MAX_DEPTH}"
            )));
        }
        let start = self.at;
        let mut word = self.word();
        if word == "SRID" {
            self.srid()?;
            word = self.word();
        }
        let known = GEOMETRIES.iter().find_map(|&(tag, body)| {
            let dims = word.strip_prefix(tag)?;
            ["", "Z", "M", "ZM"].contains(&dims).then_some(body)
        });
        let Some(body) = known else {
            self.at = start;
            self.skip_space();
            return Err(self.error(format!(
                "expected a geometry (POINT, LINESTRING, POLYGON, MULTIPOINT, MULTILINESTRING, \
                 MULTIPOLYGON or GEOMETRYCOLLECTION), found {}",
                self.found()
            )));
        };
        let before_dims = self.at;
        if !matches!(self.word().as_str(), "Z" | "M" | "ZM") {
            self.at = before_dims;
        }
        if self.empty() {
            return Ok(());
        }
        self.body(body, depth)
    }

    fn srid(&mut self) -> Result<(), WktError> {
        self.expect('=')?;
        self.skip_space();
        let digits: String = self
            .rest()
            .chars()
            .take_while(char::is_ascii_digit)
            .collect();
        let code = digits
            .parse::<u32>()
            .map_err(|_| self.error(format!("expected an SRID number, found {}", self.found())))?;
        self.at += digits.len();
        self.expect(';')?;
        if self.read.crs.is_none() {
            self.read.crs = Some(Crs::Epsg(code));
        }
        Ok(())
    }

    fn body(&mut self, body: Body, depth: usize) -> Result<(), WktError> {
        self.expect('(')?;
        match body {
            Body::Position => self.position()?,
            Body::Positions => self.positions(false)?,
            Body::Rings => self.list(|p| {
                p.expect('(')?;
                p.positions(true)
            })?,
            Body::MultiPoint => {
                self.skip_space();
                self.list_items(|p| {
                    if p.empty() {
                        Ok(())
                    } else if p.eat('(') {
                        p.position()
                    } else {
                        p.position_only()
                    }
                })?
            }
            Body::List(inner) => self.list_items(|p| {
                if p.empty() {
                    Ok(())
                } else {
                    p.body(*inner, depth)
                }
            })?,
            Body::Collection => self.list_items(|p| p.tagged_geometry(depth + 1))?,
        }
        Ok(())
    }

    /// Items separated by `,` up to a closing `)`, each opening with `(`.
    fn list(
        &mut self,
        item: impl FnMut(&mut Self) -> Result<(), WktError>,
    ) -> Result<(), WktError> {
        self.list_items(item)
    }

    /// Items separated by `,` up to and including the closing `)`.
    fn list_items(
        &mut self,
        mut item: impl FnMut(&mut Self) -> Result<(), WktError>,
    ) -> Result<(), WktError> {
        loop {
            item(self)?;
            if self.eat(')') {
                return Ok(());
            }
            if !self.eat(',') {
                return Err(self.error(format!("expected `,` or `)`, found {}", self.found())));
            }
        }
    }

    /// `x y …)`: one position and the closing bracket.
    fn position(&mut self) -> Result<(), WktError> {
        self.position_only()?;
        self.expect(')')
    }

    /// `x y …` (two to four numbers).
    fn position_only(&mut self) -> Result<(), WktError> {
        let line = self.line();
        let x = self.number()?;
        let y = self.number()?;
        for _ in 0..2 {
            self.skip_space();
            if self
                .rest()
                .starts_with(|c: char| c == '-' || c == '+' || c == '.' || c.is_ascii_digit())
            {
                self.number()?;
            }
        }
        self.read.points.push([x, y]);
        self.read.lines.push(line);
        Ok(())
    }

    /// `x y, x y, …)`; a ring drops its closing repeat of the first position.
    fn positions(&mut self, ring: bool) -> Result<(), WktError> {
        let first = self.read.points.len();
        self.list_items(|p| p.position_only())?;
        let n = self.read.points.len();
        if ring && n - first > 1 && self.read.points[first] == self.read.points[n - 1] {
            self.read.points.pop();
            self.read.lines.pop();
        }
        Ok(())
    }

    fn number(&mut self) -> Result<f64, WktError> {
        self.skip_space();
        let token: &str = {
            let rest = self.rest();
            let end = rest
                .find(|c: char| !(c.is_ascii_alphanumeric() || matches!(c, '.' | '+' | '-')))
                .unwrap_or(rest.len());
            &rest[..end]
        };
        let value = token.parse::<f64>().ok().filter(|v| v.is_finite());
        match value {
            Some(v) if !token.is_empty() => {
                self.at += token.len();
                Ok(v)
            }
            _ if token.parse::<f64>().is_ok() => {
                Err(self.error(format!("expected a finite number, found `{}`", echo(token))))
            }
            _ => Err(self.error(format!("expected a number, found {}", self.found()))),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn err(text: &str) -> String {
        parse(text).unwrap_err().to_string()
    }

    #[test]
    fn every_geometry_gives_its_vertices() {
        let text = "GEOMETRYCOLLECTION (POINT (1 1), LINESTRING (0 0, 2 2),\n\
                    MULTILINESTRING ((3 3, 4 4), EMPTY), MULTIPOLYGON (((0 0, 1 0, 0 1, 0 0)),\n\
                    ((5 5, 6 5, 5 6))), POINT EMPTY, MULTIPOINT EMPTY)";
        let read = parse(text).unwrap();
        assert_eq!(
            read.points,
            [
                [1.0, 1.0],
                [0.0, 0.0],
                [2.0, 2.0],
                [3.0, 3.0],
                [4.0, 4.0],
                [0.0, 0.0],
                [1.0, 0.0],
                [0.0, 1.0],
                [5.0, 5.0],
                [6.0, 5.0],
                [5.0, 6.0],
            ]
        );
        assert_eq!(read.lines, [1, 1, 1, 2, 2, 2, 2, 2, 3, 3, 3]);
    }

    #[test]
    fn dimensions_and_case_and_separators() {
        let read = parse("pointzm (1 2 3 4); Point M (5 6 7)\nPOINTZ(8 9 1e1)").unwrap();
        assert_eq!(read.points, [[1.0, 2.0], [5.0, 6.0], [8.0, 9.0]]);
        assert_eq!(read.crs, None);
    }

    #[test]
    fn malformed_text_names_the_place() {
        assert_eq!(
            err("POINT (1 2"),
            "line 1, column 11: expected `)`, found the end of the text"
        );
        assert_eq!(
            err("\n\nPOLYGON ((0 0, 1 0 0 1 0, 0 0))"),
            "line 3, column 24: expected `,` or `)`, found `0`"
        );
        // Each point's line is counted from the previous one: ten thousand lines of points
        // are read in linear time (found by fuzzing as quadratic).
        let many = "POINT (0 1)\n".repeat(10_000);
        assert_eq!(parse(&many).unwrap().lines[9_999], 10_000);
        assert!(err("CIRCLE (0 0)").starts_with("line 1, column 1: expected a geometry"));
        assert_eq!(
            err("POINT (1e999 2)"),
            "line 1, column 8: expected a finite number, found `1e999`"
        );
        assert_eq!(
            err("POINT (nan 2)"),
            "line 1, column 8: expected a finite number, found `nan`"
        );
        assert!(err("").contains("found nothing"));
        assert!(err("SRID=x;POINT(1 2)").contains("expected an SRID number"));
    }

    #[test]
    fn deep_nesting_is_refused_not_recursed() {
        let text = "GEOMETRYCOLLECTION (".repeat(10_000);
        assert!(err(&text).contains("nested deeper than 32"));
    }

    #[test]
    fn detection() {
        assert!(looks_like_wkt("point(1 2)"));
        assert!(looks_like_wkt("POINT Z (1 2 3)"));
        assert!(!looks_like_wkt("POINTS 1 2"));
        assert!(!looks_like_wkt("pointless text"));
        assert!(!looks_like_wkt(""));
    }
}
