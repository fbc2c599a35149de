//! GeoJSON output: polygons as one Polygon or MultiPolygon feature, curves as LineString
//! (open) or Polygon (closed) features, the method and its parameters as properties.

use crate::geometry::{Point, Polygon};
use serde::{Serialize, Serializer};
use serde_json::{Map, Value};
use std::borrow::Cow;

/// A curve in coordinates, for output.
#[derive(Debug, Clone, PartialEq)]
pub struct CoordinateCurve {
    /// Whether the last vertex joins the first.
    pub closed: bool,
    /// The vertices in order.
    pub points: Vec<Point>,
}

/// The shape of one feature, borrowed from the result.
#[derive(Debug, Clone, Copy)]
pub enum Shape<'a> {
    /// Polygons: a Polygon for one, a MultiPolygon for several (or none).
    Polygons(&'a [Polygon]),
    /// A curve as a LineString (a closed one repeats its first position at the end).
    Line(&'a CoordinateCurve),
    /// Loose points as a MultiPoint.
    Points(&'a [Point]),
}

/// One feature: its shape and its properties.
#[derive(Debug, Clone)]
pub struct Feature<'a> {
    /// The shape.
    pub shape: Shape<'a>,
    /// The properties.
    pub properties: Cow<'a, Map<String, Value>>,
}

/// A geometry's coordinates, serialized straight from the borrowed vertices (no
/// `serde_json::Value` tree: a mask's outline has hundreds of thousands of them).
enum Coordinates<'a> {
    /// A Polygon's rings.
    Polygon(&'a Polygon),
    /// A MultiPolygon's polygons.
    MultiPolygon(&'a [Polygon]),
    /// A closed curve as a Polygon's one ring.
    Ring(&'a [Point]),
    /// An open curve, or loose points.
    Line(&'a [Point]),
    /// A closed curve as a LineString.
    ClosedLine(&'a [Point]),
}

/// A GeoJSON ring: the first position repeated at the end.
struct Ring<'a>(&'a [Point]);

impl Serialize for Ring<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_seq(self.0.iter().chain(self.0.first()))
    }
}

/// A polygon's rings, exterior first.
struct Rings<'a>(&'a Polygon);

impl Serialize for Rings<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_seq(self.0.rings().map(Ring))
    }
}

impl Serialize for Coordinates<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match *self {
            Coordinates::Polygon(polygon) => Rings(polygon).serialize(s),
            Coordinates::MultiPolygon(polygons) => s.collect_seq(polygons.iter().map(Rings)),
            Coordinates::Ring(points) => s.collect_seq([Ring(points)]),
            Coordinates::Line(points) => s.collect_seq(points),
            Coordinates::ClosedLine(points) => Ring(points).serialize(s),
        }
    }
}

/// Fields in the order `serde_json::Map` keeps them (sorted), as the rest of the output.
#[derive(Serialize)]
struct Geometry<'a> {
    coordinates: Coordinates<'a>,
    #[serde(rename = "type")]
    kind: &'static str,
}

#[derive(Serialize)]
struct Written<'a> {
    geometry: Geometry<'a>,
    properties: Cow<'a, Map<String, Value>>,
    #[serde(rename = "type")]
    kind: &'static str,
}

fn written<'a>(
    kind: &'static str,
    coordinates: Coordinates<'a>,
    properties: Cow<'a, Map<String, Value>>,
) -> Written<'a> {
    Written {
        geometry: Geometry { coordinates, kind },
        properties,
        kind: "Feature",
    }
}

impl<'a> Feature<'a> {
    fn written(&self) -> Written<'_> {
        let (kind, coordinates) = self.coordinates();
        written(kind, coordinates, Cow::Borrowed(self.properties.as_ref()))
    }

    /// The feature as written, owning its properties.
    fn into_written(self) -> Written<'a> {
        let (kind, coordinates) = self.coordinates();
        written(kind, coordinates, self.properties)
    }

    /// The geometry's type and coordinates.
    fn coordinates(&self) -> (&'static str, Coordinates<'a>) {
        match self.shape {
            Shape::Polygons([one]) => ("Polygon", Coordinates::Polygon(one)),
            Shape::Polygons(many) => ("MultiPolygon", Coordinates::MultiPolygon(many)),
            Shape::Line(c) if c.closed => ("LineString", Coordinates::ClosedLine(&c.points)),
            Shape::Line(c) => ("LineString", Coordinates::Line(&c.points)),
            Shape::Points(points) => ("MultiPoint", Coordinates::Line(points)),
        }
    }
}

/// The legacy `crs` member: `{"type": "name", "properties": {"name": …}}`.
#[derive(Serialize)]
struct NamedCrs {
    properties: CrsName,
    #[serde(rename = "type")]
    kind: &'static str,
}

#[derive(Serialize)]
struct CrsName {
    name: String,
}

/// Writes a FeatureCollection: the `crs` member naming `epsg` when given, then the
/// features one at a time as `features` makes them, in the compact form serde writes.
fn write_collection<'a>(
    out: &mut dyn std::io::Write,
    features: impl IntoIterator<Item = Written<'a>>,
    epsg: Option<u32>,
) -> std::io::Result<()> {
    out.write_all(b"{")?;
    if let Some(code) = epsg {
        let crs = NamedCrs {
            properties: CrsName {
                name: format!("urn:ogc:def:crs:EPSG::{code}"),
            },
            kind: "name",
        };
        out.write_all(b"\"crs\":")?;
        serde_json::to_writer(&mut *out, &crs)?;
        out.write_all(b",")?;
    }
    out.write_all(b"\"features\":[")?;
    for (k, feature) in features.into_iter().enumerate() {
        if k > 0 {
            out.write_all(b",")?;
        }
        serde_json::to_writer(&mut *out, &feature)?;
    }
    out.write_all(b"],\"type\":\"FeatureCollection\"}")
}

fn collection(features: Vec<Written<'_>>, epsg: Option<u32>) -> String {
    let mut out = Vec::new();
    // Strings for keys and finite-or-null numbers into memory: writing cannot fail.
    let _ = write_collection(&mut out, features, epsg);
    String::from_utf8(out).unwrap_or_default()
}

/// A FeatureCollection of `features`, with the legacy `crs` member naming `epsg` when
/// given (for a projected CRS: RFC 7946's longitude/latitude needs none). Coordinates are
/// written in the shortest form that reads back to the same `f64`, straight from the
/// borrowed vertices.
///
/// # Example
/// ```
/// use outliner::io::geojson::{CoordinateCurve, Feature, Shape, feature_collection};
/// use std::borrow::Cow;
/// let arc = CoordinateCurve { closed: false, points: vec![[0.0, 0.0], [1.0, 0.5]] };
/// let properties = serde_json::Map::new();
/// let line = Feature { shape: Shape::Line(&arc), properties: Cow::Borrowed(&properties) };
/// let points = Feature { shape: Shape::Points(&[[2.0, 2.0]]), properties: Cow::Borrowed(&properties) };
/// let text = feature_collection(&[line, points], Some(3067));
/// let value: serde_json::Value = serde_json::from_str(&text).unwrap();
/// assert_eq!(value["features"][0]["geometry"]["type"], "LineString");
/// assert_eq!(value["features"][1]["geometry"]["coordinates"][0], serde_json::json!([2.0, 2.0]));
/// assert_eq!(value["crs"]["properties"]["name"], "urn:ogc:def:crs:EPSG::3067");
/// ```
pub fn feature_collection(features: &[Feature<'_>], epsg: Option<u32>) -> String {
    collection(features.iter().map(Feature::written).collect(), epsg)
}

/// Writes the FeatureCollection of [`feature_collection`] straight to `out`, each feature
/// as `features` gives it (so a million triangles need not be features at once).
///
/// # Errors
/// When the writer fails.
///
/// # Example
/// ```
/// use outliner::io::geojson::{Feature, Shape, feature_collection, write_feature_collection};
/// use std::borrow::Cow;
/// let properties = serde_json::Map::new();
/// let points = [[2.0, 2.0]];
/// let feature = || Feature { shape: Shape::Points(&points), properties: Cow::Borrowed(&properties) };
/// let mut out = Vec::new();
/// write_feature_collection(&mut out, [feature()], None).unwrap();
/// assert_eq!(String::from_utf8(out).unwrap(), feature_collection(&[feature()], None));
/// ```
pub fn write_feature_collection<'a>(
    out: &mut dyn std::io::Write,
    features: impl IntoIterator<Item = Feature<'a>>,
    epsg: Option<u32>,
) -> std::io::Result<()> {
    let features = features.into_iter();
    write_collection(out, features.map(|f| f.into_written()), epsg)
}

/// A FeatureCollection with one feature: a Polygon for one polygon, a MultiPolygon for
/// several (or none), carrying `properties`. Rings are closed as GeoJSON requires,
/// exteriors counter-clockwise and holes clockwise (RFC 7946's winding). Coordinates are
/// written in the shortest form that reads back to the same `f64`.
///
/// # Example
/// ```
/// use outliner::geometry::Polygon;
/// use outliner::io::geojson;
/// let square = Polygon { exterior: vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], holes: vec![] };
/// let mut properties = serde_json::Map::new();
/// properties.insert("method".into(), "alpha".into());
/// let text = geojson::polygons(&[square], &properties);
/// let value: serde_json::Value = serde_json::from_str(&text).unwrap();
/// assert_eq!(value["features"][0]["geometry"]["type"], "Polygon");
/// assert_eq!(value["features"][0]["geometry"]["coordinates"][0].as_array().unwrap().len(), 5);
/// assert_eq!(value["features"][0]["properties"]["method"], "alpha");
/// ```
pub fn polygons(polygons: &[Polygon], properties: &Map<String, Value>) -> String {
    let (kind, coordinates) = match polygons {
        [one] => ("Polygon", Coordinates::Polygon(one)),
        many => ("MultiPolygon", Coordinates::MultiPolygon(many)),
    };
    collection(
        vec![written(kind, coordinates, Cow::Borrowed(properties))],
        None,
    )
}

/// A FeatureCollection with one feature per curve: a LineString for an open curve, a
/// Polygon for a closed one, each carrying `properties` and its `curve` number.
///
/// # Example
/// ```
/// use outliner::io::geojson::{self, CoordinateCurve};
/// let open = CoordinateCurve { closed: false, points: vec![[0.0, 0.0], [1.0, 0.5]] };
/// let text = geojson::curves(&[open], &serde_json::Map::new());
/// assert!(text.contains("LineString"));
/// ```
pub fn curves(curves: &[CoordinateCurve], properties: &Map<String, Value>) -> String {
    let features = curves
        .iter()
        .enumerate()
        .map(|(k, c)| {
            let mut properties = properties.clone();
            properties.insert("curve".into(), k.into());
            if c.closed {
                written(
                    "Polygon",
                    Coordinates::Ring(&c.points),
                    Cow::Owned(properties),
                )
            } else {
                written(
                    "LineString",
                    Coordinates::Line(&c.points),
                    Cow::Owned(properties),
                )
            }
        })
        .collect();
    collection(features, None)
}
