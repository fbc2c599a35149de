//! A result in coordinates, for the GIS formats (GeoJSON, WKT).

use outliner::geometry::simplify::{Path, SimplifyError, simplify_paths};
use outliner::geometry::{Point, Polygon};
use outliner::io::crs::Crs;
use outliner::io::geojson::{self, CoordinateCurve};
use outliner::io::wkt;

/// A result in coordinates for the GIS formats: polygons with holes, curves, loose points,
/// and the properties (method, parameters, measures) GeoJSON carries along.
#[derive(Debug, Clone, Default)]
pub struct Geometry {
    /// Polygons with holes (exteriors counter-clockwise, holes clockwise).
    pub polygons: Vec<Polygon>,
    /// Open or closed curves.
    pub curves: Vec<CoordinateCurve>,
    /// Loose points (such as an α-shape's isolated points).
    pub points: Vec<Point>,
    /// GeoJSON properties of every feature.
    pub properties: serde_json::Map<String, serde_json::Value>,
    /// The projected CRS the coordinates are in, when the input named one (GeoJSON writes
    /// it as the legacy `crs` member; longitude/latitude needs none).
    pub crs: Option<Crs>,
}

impl Geometry {
    /// The GeoJSON text: one Polygon/MultiPolygon feature, one feature per curve, and one
    /// MultiPoint feature for loose points, in one FeatureCollection (polygons only, or
    /// curves only, as [`geojson::polygons`] and [`geojson::curves`] write them), with the
    /// legacy `crs` member naming a projected input's EPSG code.
    pub fn to_geojson(&self) -> String {
        let text = self.features();
        let Some(code) = self.crs.as_ref().and_then(Crs::epsg) else {
            return text;
        };
        let mut value: serde_json::Value = serde_json::from_str(&text).unwrap_or_default();
        if let Some(object) = value.as_object_mut() {
            object.insert(
                "crs".into(),
                serde_json::json!({
                    "type": "name",
                    "properties": {"name": format!("urn:ogc:def:crs:EPSG::{code}")}
                }),
            );
        }
        value.to_string()
    }

    /// The FeatureCollection of [`Geometry::to_geojson`] without a `crs` member.
    fn features(&self) -> String {
        let (polygons, curves, points) = (
            !self.polygons.is_empty(),
            !self.curves.is_empty(),
            !self.points.is_empty(),
        );
        if !curves && !points {
            return geojson::polygons(&self.polygons, &self.properties);
        }
        if curves && !polygons && !points {
            return geojson::curves(&self.curves, &self.properties);
        }
        let features = |text: String| -> Vec<serde_json::Value> {
            let mut value: serde_json::Value = serde_json::from_str(&text).unwrap_or_default();
            match value.get_mut("features").map(serde_json::Value::take) {
                Some(serde_json::Value::Array(features)) => features,
                _ => Vec::new(),
            }
        };
        let mut all = Vec::new();
        if polygons {
            all.extend(features(geojson::polygons(
                &self.polygons,
                &self.properties,
            )));
        }
        if curves {
            all.extend(features(geojson::curves(&self.curves, &self.properties)));
        }
        if points {
            let coordinates: Vec<serde_json::Value> = self
                .points
                .iter()
                .map(|p| serde_json::json!([p[0], p[1]]))
                .collect();
            all.push(serde_json::json!({
                "type": "Feature",
                "geometry": {"type": "MultiPoint", "coordinates": coordinates},
                "properties": self.properties,
            }));
        }
        serde_json::json!({"type": "FeatureCollection", "features": all}).to_string()
    }

    /// The WKT text: `POLYGON`/`MULTIPOLYGON` for polygons only, `MULTILINESTRING` for
    /// curves only, otherwise a `GEOMETRYCOLLECTION` of the polygons, the curves and a
    /// `MULTIPOINT` of the loose points.
    pub fn to_wkt(&self) -> String {
        let (polygons, curves, points) = (
            !self.polygons.is_empty(),
            !self.curves.is_empty(),
            !self.points.is_empty(),
        );
        if !curves && !points {
            return wkt::polygons(&self.polygons);
        }
        if curves && !polygons && !points {
            return wkt::curves(&self.curves);
        }
        let mut parts = Vec::new();
        if polygons {
            parts.push(wkt::polygons(&self.polygons));
        }
        if curves {
            parts.push(wkt::curves(&self.curves));
        }
        if points {
            let list: Vec<String> = self
                .points
                .iter()
                .map(|p| format!("({} {})", p[0], p[1]))
                .collect();
            parts.push(format!("MULTIPOINT ({})", list.join(", ")));
        }
        format!("GEOMETRYCOLLECTION ({})", parts.join(", "))
    }

    /// The polygons' rings and the curves simplified together by `tolerance`
    /// ([`simplify_paths`]: topology kept, rings valid, curve ends fixed); loose points
    /// unchanged.
    pub fn simplified(mut self, tolerance: f64) -> Result<Geometry, SimplifyError> {
        let rings = self.polygons.iter().flat_map(Polygon::rings).map(|r| Path {
            closed: true,
            points: r.to_vec(),
        });
        let curves = self.curves.iter().map(|c| Path {
            closed: c.closed,
            points: c.points.clone(),
        });
        let paths: Vec<Path> = rings.chain(curves).collect();
        let mut simple = simplify_paths(&paths, tolerance)?
            .into_iter()
            .map(|p| p.points);
        for polygon in &mut self.polygons {
            polygon.exterior = simple.next().unwrap_or_default();
            for hole in &mut polygon.holes {
                *hole = simple.next().unwrap_or_default();
            }
        }
        for curve in &mut self.curves {
            curve.points = simple.next().unwrap_or_default();
        }
        Ok(self)
    }

    /// Every coordinate rounded to `digits` decimals ([`round_point`]), a vertex that
    /// comes to repeat its predecessor dropped.
    pub fn rounded(mut self, digits: u32) -> Geometry {
        let round = |points: &mut Vec<Point>| {
            for p in points.iter_mut() {
                *p = round_point(*p, digits);
            }
            points.dedup();
        };
        for polygon in &mut self.polygons {
            round(&mut polygon.exterior);
            polygon.holes.iter_mut().for_each(round);
        }
        for curve in &mut self.curves {
            round(&mut curve.points);
        }
        for p in &mut self.points {
            *p = round_point(*p, digits);
        }
        self
    }
}

/// The GeoJSON of several results (one per group) in one FeatureCollection: every
/// result's features in order, each with its result's properties, and the legacy `crs`
/// member of the first result's CRS.
pub fn geojson_of(parts: &[Geometry]) -> String {
    if let [one] = parts {
        return one.to_geojson();
    }
    let mut features = Vec::new();
    let mut crs = None;
    for part in parts {
        let mut value: serde_json::Value =
            serde_json::from_str(&part.to_geojson()).unwrap_or_default();
        if let Some(serde_json::Value::Array(list)) =
            value.get_mut("features").map(serde_json::Value::take)
        {
            features.extend(list);
        }
        crs = crs.or_else(|| value.get_mut("crs").map(serde_json::Value::take));
    }
    let mut collection = serde_json::json!({"type": "FeatureCollection", "features": features});
    if let Some(crs) = crs {
        collection["crs"] = crs;
    }
    collection.to_string()
}

/// The WKT of several results (one per group): one line each, in order.
pub fn wkt_of(parts: &[Geometry]) -> String {
    parts
        .iter()
        .map(Geometry::to_wkt)
        .collect::<Vec<_>>()
        .join("\n")
}

/// `p` with each coordinate rounded to `digits` decimals (the nearest double to the
/// rounded decimal, so that it prints with at most `digits` decimals); coordinates too
/// large for that are kept.
pub fn round_point(p: Point, digits: u32) -> Point {
    let scale = 10f64.powi(i32::try_from(digits.min(300)).unwrap_or(300));
    p.map(|x| {
        let scaled = x * scale;
        if scaled.is_finite() && scaled.abs() < 9.0e15 {
            scaled.round() / scale
        } else {
            x
        }
    })
}
