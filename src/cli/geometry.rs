//! A result in coordinates, for the GIS formats (GeoJSON, WKT).

use outliner::geometry::simplify::{Path, SimplifyError, simplify_paths};
use outliner::geometry::{Point, Polygon};
use outliner::io::crs::Crs;
use outliner::io::geojson::{self, CoordinateCurve, Feature, Shape};
use outliner::io::json::Output;
use outliner::io::wkt;
use serde_json::{Map, Value};
use std::borrow::Cow;

/// A result in coordinates for the GIS formats: polygons with holes, curves, loose points,
/// and the properties (method, parameters, measures) GeoJSON carries along.
#[derive(Debug, Clone, Default)]
pub struct Geometry {
    /// Polygons with holes (exteriors counter-clockwise, holes clockwise).
    pub polygons: Vec<Polygon>,
    /// Per-polygon properties, one per polygon, when each polygon is a feature of its
    /// own (Delaunay triangles, Voronoi cells: polygons that share edges, which one
    /// MultiPolygon may not); empty when the polygons together are one feature.
    pub polygon_properties: Vec<Map<String, Value>>,
    /// Curves (the open ones of a curve reconstruction: its closed ones are polygons).
    pub curves: Vec<CoordinateCurve>,
    /// Loose points (such as an α-shape's isolated points).
    pub points: Vec<Point>,
    /// Properties of every feature of this result.
    pub properties: Map<String, Value>,
    /// The CRS the coordinates are in, when the input named one (GeoJSON writes a
    /// projected one as the legacy `crs` member, a shapefile gets its `.prj`).
    pub crs: Option<Crs>,
}

impl Geometry {
    /// The result's features: the polygons as one (Multi)Polygon (an empty MultiPolygon
    /// when the result has nothing at all, so that its properties are written), or one
    /// Polygon each with its own properties; a LineString per curve (property `curve`,
    /// numbered from 0); a MultiPoint of the loose points.
    pub fn features(&self) -> Vec<Feature<'_>> {
        let mut features = Vec::new();
        let shared = || Cow::Borrowed(&self.properties);
        let with = |own: &Map<String, Value>| {
            let mut properties = self.properties.clone();
            properties.extend(own.iter().map(|(k, v)| (k.clone(), v.clone())));
            Cow::Owned(properties)
        };
        if self.polygon_properties.len() == self.polygons.len() && !self.polygons.is_empty() {
            for (polygon, own) in self.polygons.iter().zip(&self.polygon_properties) {
                features.push(Feature {
                    shape: Shape::Polygons(std::slice::from_ref(polygon)),
                    properties: with(own),
                });
            }
        } else if !self.polygons.is_empty() || (self.curves.is_empty() && self.points.is_empty()) {
            features.push(Feature {
                shape: Shape::Polygons(&self.polygons),
                properties: shared(),
            });
        }
        for (k, curve) in self.curves.iter().enumerate() {
            let mut own = Map::new();
            own.insert("curve".into(), k.into());
            features.push(Feature {
                shape: Shape::Line(curve),
                properties: with(&own),
            });
        }
        if !self.points.is_empty() {
            features.push(Feature {
                shape: Shape::Points(&self.points),
                properties: shared(),
            });
        }
        features
    }

    /// The WKT of this result: `POLYGON`/`MULTIPOLYGON` for polygons only (a
    /// `GEOMETRYCOLLECTION` of `POLYGON`s when each is a feature of its own, since they
    /// share edges), `MULTILINESTRING` for curves only, otherwise a `GEOMETRYCOLLECTION`
    /// of the polygons, the curves and a `MULTIPOINT` of the loose points.
    pub fn to_wkt(&self) -> String {
        let tiles = !self.polygon_properties.is_empty();
        let (polygons, curves, points) = (
            !self.polygons.is_empty(),
            !self.curves.is_empty(),
            !self.points.is_empty(),
        );
        let polygon_parts = || -> Vec<String> {
            if tiles {
                self.polygons.iter().map(wkt::polygon).collect()
            } else {
                vec![wkt::polygons(&self.polygons)]
            }
        };
        if !curves && !points && !tiles {
            return wkt::polygons(&self.polygons);
        }
        if curves && !polygons && !points {
            return wkt::curves(&self.curves);
        }
        let mut parts = Vec::new();
        if polygons {
            parts.extend(polygon_parts());
        }
        if curves {
            parts.push(wkt::curves(&self.curves));
        }
        if points {
            parts.push(wkt::points(&self.points));
        }
        if parts.is_empty() {
            return "GEOMETRYCOLLECTION EMPTY".into();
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
    /// comes to repeat its predecessor dropped (in a ring, the last one repeating the
    /// first too).
    pub fn rounded(mut self, digits: u32) -> Geometry {
        let round = |points: &mut Vec<Point>| {
            for p in points.iter_mut() {
                *p = round_point(*p, digits);
            }
            points.dedup();
        };
        let round_ring = |ring: &mut Vec<Point>| {
            round(ring);
            while ring.len() > 1 && ring.first() == ring.last() {
                ring.pop();
            }
        };
        for polygon in &mut self.polygons {
            round_ring(&mut polygon.exterior);
            polygon.holes.iter_mut().for_each(round_ring);
        }
        for curve in &mut self.curves {
            if curve.closed {
                round_ring(&mut curve.points);
            } else {
                round(&mut curve.points);
            }
        }
        for p in &mut self.points {
            *p = round_point(*p, digits);
        }
        self
    }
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

/// The GeoJSON FeatureCollection of every result's features, with the legacy `crs` member
/// naming the EPSG code of a projected CRS (longitude/latitude, RFC 7946's default, needs
/// none).
pub fn to_geojson(results: &[Geometry]) -> String {
    let features: Vec<Feature<'_>> = results.iter().flat_map(Geometry::features).collect();
    let projected = results
        .iter()
        .filter_map(|r| r.crs.as_ref())
        .find(|crs| crs.is_geographic() == Some(false))
        .and_then(Crs::epsg);
    geojson::feature_collection(&features, projected)
}

/// The WKT of the results: one result's as it is, several as one `GEOMETRYCOLLECTION`.
pub fn to_wkt(results: &[Geometry]) -> String {
    match results {
        [one] => one.to_wkt(),
        many => {
            let parts: Vec<String> = many.iter().map(Geometry::to_wkt).collect();
            format!("GEOMETRYCOLLECTION ({})", parts.join(", "))
        }
    }
}

/// The JSON result with its coordinate fields (the Voronoi vertices, the denoised
/// positions) rounded by [`round_point`]; indices, directions and measures unchanged.
pub fn rounded_output(mut out: Output, digits: u32) -> Output {
    for v in out.vertices.iter_mut().flatten() {
        *v = round_point(*v, digits);
    }
    for d in out.denoised.iter_mut().flatten() {
        d.point = round_point(d.point, digits);
    }
    out
}
