//! Which format an input is in, from its bytes first and its extension second.
//!
//! Binary formats are known by their signatures (PNG, JPEG and other images, GLB, LAS/LAZ,
//! shapefile, FlatGeobuf); text by its first word (a JSON document is GeoJSON unless it is
//! a glTF model, `POINT (…)` and its kin are WKT, `v 1 2 3` lines are OBJ). Formats that
//! outliner does not read (GeoPackage, KML, GML, ZIP, gzip, PDF, Parquet, a lone `.dbf`)
//! are named, so that the error says what the file is instead of "not UTF-8 text".
//!
//! ```
//! use outliner::io::detect::{detect, Detected};
//! use outliner::io::input::InputFormat;
//! assert_eq!(detect(b"\x89PNG\r\n\x1a\n....", None), Detected::Format(InputFormat::Image));
//! assert_eq!(detect(b" {\"type\": \"Point\", \"coordinates\": [1, 2]}", None), Detected::Format(InputFormat::GeoJson));
//! assert_eq!(detect(b"POINT (1 2)", None), Detected::Format(InputFormat::Wkt));
//! assert_eq!(detect(b"1 2\n3 4\n", None), Detected::Format(InputFormat::Text));
//! assert!(matches!(detect(b"SQLite format 3\0...", None), Detected::Unreadable(why) if why.contains("GeoPackage")));
//! assert!(matches!(detect(b"", None), Detected::Unreadable(why) if why == "the input is empty"));
//! ```

use super::input::InputFormat;
use std::path::Path;

/// What an input's bytes are.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Detected {
    /// A format outliner reads.
    Format(InputFormat),
    /// Something outliner does not read, and what it is (a sentence without the input's
    /// name).
    Unreadable(String),
}

/// Signatures at the start of a file, and the format each means.
const SIGNATURES: [(&[u8], InputFormat); 10] = [
    (b"\x89PNG\r\n\x1a\n", InputFormat::Image),
    (b"\xFF\xD8\xFF", InputFormat::Image),
    (b"GIF87a", InputFormat::Image),
    (b"GIF89a", InputFormat::Image),
    (b"II*\0", InputFormat::Image),
    (b"MM\0*", InputFormat::Image),
    (b"glTF", InputFormat::Gltf),
    (b"LASF", InputFormat::Las),
    (b"\x00\x00\x27\x0A", InputFormat::Shapefile),
    (b"fgb\x03", InputFormat::FlatGeobuf),
];

/// Signatures of formats outliner does not read, and what to say about them.
const FOREIGN: [(&[u8], &str); 6] = [
    (
        b"SQLite format 3\0",
        "a SQLite database (GeoPackage?), which outliner does not read; export the layer to \
         GeoJSON or a shapefile (ogr2ogr points.shp input.gpkg)",
    ),
    (
        b"PK\x03\x04",
        "a ZIP archive (KMZ, a zipped shapefile?), which outliner does not read; unzip it first",
    ),
    (
        b"\x1F\x8B",
        "gzip-compressed, which outliner does not read; decompress it first",
    ),
    (b"%PDF", "a PDF document, which outliner does not read"),
    (
        b"PAR1",
        "a Parquet file (GeoParquet?), which outliner does not read; export it to a shapefile \
         or GeoJSON",
    ),
    (b"\x7FELF", "an executable program, not points"),
];

/// The formats whose extension is trusted for binary bytes that match no signature, so
/// that the format's own reader can say what is wrong with a damaged file.
fn binary_extension(ext: &str) -> Option<InputFormat> {
    match ext {
        "png" | "jpg" | "jpeg" | "gif" | "bmp" | "tif" | "tiff" | "webp" | "pgm" | "pbm" => {
            Some(InputFormat::Image)
        }
        "glb" => Some(InputFormat::Gltf),
        "las" | "laz" => Some(InputFormat::Las),
        "shp" => Some(InputFormat::Shapefile),
        "fgb" => Some(InputFormat::FlatGeobuf),
        _ => None,
    }
}

/// What `bytes` are; `path`, when given, lends its extension where the bytes alone do not
/// tell (a damaged image, OBJ text without vertices yet).
///
/// # Example
/// ```
/// use outliner::io::detect::{detect, Detected};
/// use outliner::io::input::InputFormat;
/// // Four bytes of nothing in particular.
/// let Detected::Unreadable(why) = detect(&[0, 1, 2, 3], None) else { panic!() };
/// assert_eq!(why, "binary data (00 01 02 03) in no format outliner reads (text, GeoJSON, WKT, \
///     OBJ, glTF/GLB, PNG/JPEG, LAS/LAZ, shapefile, FlatGeobuf)");
/// // A truncated PNG named .png goes to the image reader, which says what is wrong.
/// assert_eq!(detect(&[0x89, b'P'], Some("a.png".as_ref())), Detected::Format(InputFormat::Image));
/// ```
pub fn detect(bytes: &[u8], path: Option<&Path>) -> Detected {
    let ext = path
        .and_then(Path::extension)
        .map(|e| e.to_string_lossy().to_ascii_lowercase())
        .unwrap_or_default();
    if bytes.is_empty() {
        return Detected::Unreadable("the input is empty".into());
    }
    if let Some(&(_, format)) = SIGNATURES.iter().find(|(sig, _)| bytes.starts_with(sig)) {
        if format == InputFormat::Shapefile && ext == "shx" {
            return Detected::Unreadable(
                "a shapefile index (.shx); give the .shp beside it".into(),
            );
        }
        return Detected::Format(format);
    }
    if bytes.len() >= 12 && bytes.starts_with(b"RIFF") && &bytes[8..12] == b"WEBP" {
        return Detected::Format(InputFormat::Image);
    }
    if let Some((_, what)) = FOREIGN.iter().find(|(sig, _)| bytes.starts_with(sig)) {
        return Detected::Unreadable((*what).into());
    }
    if ext == "dbf" {
        return Detected::Unreadable(
            "a dBase table (.dbf) holds a shapefile's attributes only; give the .shp beside it"
                .into(),
        );
    }
    let text = bytes.strip_prefix(b"\xEF\xBB\xBF").unwrap_or(bytes);
    let text = match std::str::from_utf8(text) {
        Ok(text) if !text.chars().any(is_binary_control) => text,
        _ => {
            if let Some(format) = binary_extension(&ext) {
                return Detected::Format(format);
            }
            return Detected::Unreadable(unknown_binary(bytes));
        }
    };
    detect_text(text, &ext)
}

/// A control character that text files do not hold (all but tab, new line, carriage
/// return and form feed).
fn is_binary_control(c: char) -> bool {
    c.is_control() && !matches!(c, '\t' | '\n' | '\r' | '\x0c')
}

fn unknown_binary(bytes: &[u8]) -> String {
    let first: Vec<String> = bytes.iter().take(8).map(|b| format!("{b:02x}")).collect();
    format!(
        "binary data ({}) in no format outliner reads (text, GeoJSON, WKT, OBJ, glTF/GLB, \
         PNG/JPEG, LAS/LAZ, shapefile, FlatGeobuf)",
        first.join(" ")
    )
}

/// The format of text: JSON (GeoJSON or glTF), XML (named, not read), WKT, OBJ or points.
fn detect_text(text: &str, ext: &str) -> Detected {
    let start = text.trim_start();
    if start.is_empty() {
        return Detected::Unreadable("the input holds only white space".into());
    }
    if start.starts_with('{') || start.starts_with('[') {
        return Detected::Format(if ext == "gltf" || is_gltf_json(start) {
            InputFormat::Gltf
        } else {
            InputFormat::GeoJson
        });
    }
    if start.starts_with('<') {
        return Detected::Unreadable(xml_kind(start));
    }
    if super::wkt_read::looks_like_wkt(start) {
        return Detected::Format(InputFormat::Wkt);
    }
    if ext == "obj" || looks_like_obj(start) {
        return Detected::Format(InputFormat::Obj);
    }
    Detected::Format(InputFormat::Text)
}

/// Whether a JSON document's top level has glTF's `asset` member and no GeoJSON `type`.
fn is_gltf_json(text: &str) -> bool {
    #[derive(serde::Deserialize)]
    struct Top {
        asset: Option<serde::de::IgnoredAny>,
        #[serde(rename = "type")]
        kind: Option<serde::de::IgnoredAny>,
    }
    serde_json::from_str::<Top>(text).is_ok_and(|top| top.asset.is_some() && top.kind.is_none())
}

/// What kind of XML document this is, as a sentence.
fn xml_kind(text: &str) -> String {
    let head: String = text
        .chars()
        .take(4096)
        .collect::<String>()
        .to_ascii_lowercase();
    if head.contains("<kml") {
        "KML, which outliner does not read; export the points to GeoJSON (ogr2ogr points.geojson \
         input.kml)"
            .into()
    } else if head.contains("<svg") {
        "an SVG drawing; outliner samples SVG paths with `outliner sample --svg FILE`".into()
    } else if head.contains("gml") {
        "GML, which outliner does not read; export the points to GeoJSON or a shapefile".into()
    } else if head.contains("<gpx") {
        "GPX, which outliner does not read; export the points to GeoJSON".into()
    } else {
        "XML of a kind outliner does not read".into()
    }
}

/// Whether the first line that is not a comment is an OBJ statement (`v`, `o`, `g`,
/// `mtllib`, `f`).
fn looks_like_obj(text: &str) -> bool {
    let Some(line) = text
        .lines()
        .map(str::trim)
        .find(|l| !l.is_empty() && !l.starts_with('#'))
    else {
        return false;
    };
    let word = line.split_whitespace().next().unwrap_or("");
    matches!(
        word,
        "v" | "o" | "g" | "mtllib" | "f" | "vn" | "vt" | "usemtl"
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn unreadable(bytes: &[u8], path: Option<&str>) -> String {
        match detect(bytes, path.map(Path::new)) {
            Detected::Unreadable(why) => why,
            other => panic!("{other:?}"),
        }
    }

    fn format(bytes: &[u8], path: Option<&str>) -> InputFormat {
        match detect(bytes, path.map(Path::new)) {
            Detected::Format(f) => f,
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn content_wins_over_the_extension() {
        assert_eq!(format(b"POINT (1 2)", Some("p.txt")), InputFormat::Wkt);
        assert_eq!(
            format(b"{\"type\": \"Point\"}", Some("p.csv")),
            InputFormat::GeoJson
        );
        assert_eq!(format(b"LASF\x00\x00", Some("p.txt")), InputFormat::Las);
        assert_eq!(format(b"1 2\n", Some("p.geojson")), InputFormat::Text);
        assert_eq!(
            format(br#"{"asset": {"version": "2.0"}, "meshes": []}"#, None),
            InputFormat::Gltf
        );
        assert_eq!(format(b"glTF\x02\0\0\0", None), InputFormat::Gltf);
        assert_eq!(format(b"fgb\x03fgb\x00", None), InputFormat::FlatGeobuf);
        assert_eq!(format(b"\0\0\x27\x0a\0\0", None), InputFormat::Shapefile);
        assert_eq!(format(b"# cube\nv 0 0 0\n", None), InputFormat::Obj);
        assert_eq!(format(b"\xEF\xBB\xBFx,y\n1,2\n", None), InputFormat::Text);
    }

    #[test]
    fn foreign_formats_are_named() {
        assert!(unreadable(b"PK\x03\x04rest", None).contains("ZIP"));
        assert!(unreadable(b"<?xml version=\"1.0\"?><kml xmlns=\"\">", None).contains("KML"));
        assert!(unreadable(b"<svg></svg>", None).contains("sample --svg"));
        assert!(unreadable(b"\x03\x7d\x01\x01", Some("a.dbf")).contains("dBase"));
        assert!(unreadable(b"\0\0\x27\x0a", Some("a.shx")).contains(".shx"));
        assert!(unreadable(b"\x1f\x8b\x08", None).contains("gzip"));
        assert_eq!(
            unreadable(b"  \n\t", None),
            "the input holds only white space"
        );
    }

    #[test]
    fn damaged_binaries_go_to_their_reader_by_extension() {
        assert_eq!(format(b"\x89PN", Some("x.PNG")), InputFormat::Image);
        assert_eq!(format(b"\xff\x00", Some("x.laz")), InputFormat::Las);
        assert!(unreadable(b"\xff\x00", Some("x.txt")).starts_with("binary data (ff 00)"));
        assert_eq!(
            format(b"\x01\x02garbage", Some("x.png")),
            InputFormat::Image
        );
    }
}
