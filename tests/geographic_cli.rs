//! Longitude/latitude input through the binary: the same α-shape as the same points in
//! metres, checked with a projection of the test's own (a local east/north tangent plane on
//! the WGS 84 ellipsoid, through earth-centred coordinates, no series), at the equator, 60°N
//! and 80°N; and the refusals.
#![cfg(feature = "cli")]

use serde_json::Value;

#[path = "support/cli.rs"]
mod cli;
use cli::{run, run_ok, scratch};

const A: f64 = 6_378_137.0;
const F: f64 = 1.0 / 298.257_223_563;

type Point = [f64; 2];

/// Earth-centred, earth-fixed coordinates of a point on the ellipsoid.
fn ecef([lon, lat]: Point) -> [f64; 3] {
    let (lon, lat) = (lon.to_radians(), lat.to_radians());
    let e2 = F * (2.0 - F);
    let n = A / (1.0 - e2 * lat.sin().powi(2)).sqrt();
    [
        n * lat.cos() * lon.cos(),
        n * lat.cos() * lon.sin(),
        n * (1.0 - e2) * lat.sin(),
    ]
}

/// Longitude and latitude of an earth-centred point (its height dropped), by iteration.
fn geodetic([x, y, z]: [f64; 3]) -> Point {
    let e2 = F * (2.0 - F);
    let p = x.hypot(y);
    let mut lat = z.atan2(p * (1.0 - e2));
    for _ in 0..20 {
        let n = A / (1.0 - e2 * lat.sin().powi(2)).sqrt();
        let h = p / lat.cos() - n;
        lat = z.atan2(p * (1.0 - e2 * n / (n + h)));
    }
    [y.atan2(x).to_degrees(), lat.to_degrees()]
}

/// The local tangent plane at `origin`: east and north unit vectors.
struct Enu {
    origin: [f64; 3],
    east: [f64; 3],
    north: [f64; 3],
}

impl Enu {
    fn at([lon, lat]: Point) -> Enu {
        let (l, p) = (lon.to_radians(), lat.to_radians());
        Enu {
            origin: ecef([lon, lat]),
            east: [-l.sin(), l.cos(), 0.0],
            north: [-p.sin() * l.cos(), -p.sin() * l.sin(), p.cos()],
        }
    }

    fn forward(&self, lonlat: Point) -> Point {
        let q = ecef(lonlat);
        let d = [0, 1, 2].map(|i| q[i] - self.origin[i]);
        let dot = |v: [f64; 3]| d[0] * v[0] + d[1] * v[1] + d[2] * v[2];
        [dot(self.east), dot(self.north)]
    }

    fn inverse(&self, [e, n]: Point) -> Point {
        geodetic([0, 1, 2].map(|i| self.origin[i] + e * self.east[i] + n * self.north[i]))
    }
}

/// Points of a 2000 m × 1200 m block with two 300 m courtyards, on a jittered 45 m grid
/// (a fixed linear congruential generator, so the data is the same every run).
fn block() -> Vec<Point> {
    let mut state: u64 = 12345;
    let mut jitter = || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((state >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 20.0
    };
    let courtyard = |x: f64, y: f64| {
        ((-700.0..-400.0).contains(&x) || (300.0..600.0).contains(&x))
            && (-150.0..150.0).contains(&y)
    };
    let mut points = Vec::new();
    for i in 0..=44 {
        for j in 0..=26 {
            let (x, y) = (-1000.0 + 45.0 * i as f64, -600.0 + 45.0 * j as f64);
            let p = [x + jitter(), y + jitter()];
            if !courtyard(p[0], p[1]) {
                points.push(p);
            }
        }
    }
    points
}

/// The rings of every polygon feature of a GeoJSON FeatureCollection.
fn rings(geojson: &str) -> Vec<Vec<Point>> {
    let value: Value = serde_json::from_str(geojson).unwrap();
    let mut rings = Vec::new();
    let ring = |r: &Value| -> Vec<Point> {
        r.as_array()
            .unwrap()
            .iter()
            .map(|c| [c[0].as_f64().unwrap(), c[1].as_f64().unwrap()])
            .collect()
    };
    for feature in value["features"].as_array().unwrap() {
        let geometry = &feature["geometry"];
        let coordinates = geometry["coordinates"].as_array().unwrap();
        match geometry["type"].as_str().unwrap() {
            "Polygon" => rings.extend(coordinates.iter().map(ring)),
            "MultiPolygon" => {
                for polygon in coordinates {
                    rings.extend(polygon.as_array().unwrap().iter().map(ring));
                }
            }
            other => panic!("unexpected {other}"),
        }
    }
    rings
}

/// The length of `y`'s horizontal line inside the rings (even–odd), as sorted intervals.
fn inside(rings: &[Vec<Point>], y: f64) -> Vec<f64> {
    let mut xs = Vec::new();
    for ring in rings {
        for i in 0..ring.len() {
            let (a, b) = (ring[i], ring[(i + 1) % ring.len()]);
            if (a[1] <= y) != (b[1] <= y) {
                xs.push(a[0] + (y - a[1]) / (b[1] - a[1]) * (b[0] - a[0]));
            }
        }
    }
    xs.sort_by(f64::total_cmp);
    xs
}

/// Areas of `a`, and of the symmetric difference of `a` and `b`, by scanlines 0.25 m apart
/// (each line's inside intervals compared exactly).
fn area_and_difference(a: &[Vec<Point>], b: &[Vec<Point>]) -> (f64, f64) {
    let (lo, hi) = a
        .iter()
        .chain(b)
        .flatten()
        .fold((f64::MAX, f64::MIN), |(l, h), p| (l.min(p[1]), h.max(p[1])));
    let dy = 0.25;
    let (mut area, mut difference) = (0.0, 0.0);
    let mut y = lo + dy / 2.0;
    while y < hi {
        let (xa, xb) = (inside(a, y), inside(b, y));
        // Walk both crossing lists: inside-a xor inside-b.
        let mut events: Vec<(f64, usize)> = xa.iter().map(|&x| (x, 0)).collect();
        events.extend(xb.iter().map(|&x| (x, 1)));
        events.sort_by(|p, q| p.0.total_cmp(&q.0));
        let mut state = [false, false];
        let mut last = f64::NAN;
        for (x, which) in events {
            if state[0] {
                area += (x - last) * dy;
            }
            if state[0] != state[1] {
                difference += (x - last) * dy;
            }
            state[which] = !state[which];
            last = x;
        }
        y += dy;
    }
    (area, difference)
}

#[test]
fn lon_lat_gives_the_shape_of_the_same_points_in_metres() {
    let dir = scratch("same-shape");
    for (lat, name) in [(0.0, "equator"), (60.0, "60N"), (80.0, "80N")] {
        let enu = Enu::at([24.9, lat]);
        let lonlat: Vec<Point> = block().iter().map(|&p| enu.inverse(p)).collect();
        let metres: Vec<Point> = lonlat.iter().map(|&p| enu.forward(p)).collect();

        let geo = dir.join(format!("{name}.geojson"));
        let coordinates: Vec<Value> = lonlat.iter().map(|p| serde_json::json!(p)).collect();
        let doc = serde_json::json!({"type": "MultiPoint", "coordinates": coordinates});
        std::fs::write(&geo, doc.to_string()).unwrap();
        let txt = dir.join(format!("{name}.txt"));
        let text: String = metres
            .iter()
            .map(|p| format!("{:?} {:?}\n", p[0], p[1]))
            .collect();
        std::fs::write(&txt, text).unwrap();

        let out_geo = dir.join(format!("{name}-geo.geojson"));
        let out_txt = dir.join(format!("{name}-metres.geojson"));
        let geo_json = run_ok(&[
            "alpha",
            "--radius",
            "100",
            geo.to_str().unwrap(),
            "-o",
            out_geo.to_str().unwrap(),
            "--json",
        ]);
        run_ok(&[
            "alpha",
            "--radius",
            "100",
            txt.to_str().unwrap(),
            "-o",
            out_txt.to_str().unwrap(),
        ]);
        let v: Value = serde_json::from_str(&geo_json).unwrap();
        assert_eq!(v["projection"]["method"], "transverse_mercator", "{name}");
        assert_eq!(v["stats"]["holes"], 2, "{name}: the two courtyards");

        // Every written vertex is an input point, in the input's own coordinates.
        let written = rings(&std::fs::read_to_string(&out_geo).unwrap());
        let input: std::collections::HashSet<[u64; 2]> = lonlat
            .iter()
            .map(|p| [p[0].to_bits(), p[1].to_bits()])
            .collect();
        assert!(
            written
                .iter()
                .flatten()
                .all(|p| input.contains(&[p[0].to_bits(), p[1].to_bits()])),
            "{name}"
        );

        let projected: Vec<Vec<Point>> = written
            .iter()
            .map(|r| r.iter().map(|&p| enu.forward(p)).collect())
            .collect();
        let reference = rings(&std::fs::read_to_string(&out_txt).unwrap());
        let (area, difference) = area_and_difference(&reference, &projected);
        assert!(area > 2.0e6, "{name}: {area}");
        eprintln!("{name}: symmetric difference {difference} m² of {area} m²");
        assert!(
            difference < 1e-3 * area,
            "{name}: symmetric difference {difference} m² of {area} m²"
        );

        // Taken as planar degrees, the same radius in degrees is another shape: the check
        // above can fail.
        if lat == 60.0 {
            let degrees = dir.join("degrees.geojson");
            run_ok(&[
                "alpha",
                "--radius",
                "0.0009",
                "--planar",
                geo.to_str().unwrap(),
                "-o",
                degrees.to_str().unwrap(),
            ]);
            let planar: Vec<Vec<Point>> = rings(&std::fs::read_to_string(&degrees).unwrap())
                .iter()
                .map(|r| r.iter().map(|&p| enu.forward(p)).collect())
                .collect();
            let (_, difference) = area_and_difference(&reference, &planar);
            assert!(difference > 1e-2 * area, "{difference} of {area}");
        }
    }
}

#[test]
fn what_one_projection_cannot_hold_is_refused() {
    let dir = scratch("refused");
    let write = |name: &str, coordinates: Value| {
        let path = dir.join(name);
        let doc = serde_json::json!({"type": "MultiPoint", "coordinates": coordinates});
        std::fs::write(&path, doc.to_string()).unwrap();
        path
    };
    let across = write(
        "across.geojson",
        serde_json::json!([[179.9, 10.0], [-179.9, 10.0], [179.95, 10.1]]),
    );
    let out = run(&["hull", across.to_str().unwrap()]);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("across.geojson") && err.contains("cross the antimeridian"),
        "{err}"
    );
    let pole = write(
        "pole.geojson",
        serde_json::json!([[0.0, 89.0], [120.0, 89.0], [-120.0, 89.0]]),
    );
    let out = run(&["hull", pole.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        !out.status.success() && err.contains("around a pole"),
        "{err}"
    );
    // Text is planar unless told otherwise; --geographic checks the range and names the
    // line.
    let text = dir.join("points.txt");
    std::fs::write(&text, "0 0\n1 0\n0 1\n200 5\n").unwrap();
    run_ok(&["hull", text.to_str().unwrap()]);
    let out = run(&["hull", "--geographic", text.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        !out.status.success() && err.contains("points.txt:4") && err.contains("not a longitude"),
        "{err}"
    );
}

#[test]
fn a_named_projected_crs_is_planar_and_passed_through() {
    let dir = scratch("crs");
    let input = dir.join("tm35.geojson");
    // Small numbers that would pass for degrees, but the legacy crs says metres.
    let doc = serde_json::json!({
        "type": "FeatureCollection",
        "crs": {"type": "name", "properties": {"name": "urn:ogc:def:crs:EPSG::3067"}},
        "features": [{"type": "Feature", "properties": {},
            "geometry": {"type": "MultiPoint",
                "coordinates": [[0, 0], [4, 0], [4, 3], [0, 3], [2, 1]]}}]
    });
    std::fs::write(&input, doc.to_string()).unwrap();
    let output = dir.join("hull.geojson");
    let json = run_ok(&[
        "hull",
        input.to_str().unwrap(),
        "-o",
        output.to_str().unwrap(),
        "--json",
    ]);
    let v: Value = serde_json::from_str(&json).unwrap();
    assert!(v.get("projection").is_none(), "{v}");
    assert_eq!(v["stats"]["area"], 12.0);
    let written: Value = serde_json::from_str(&std::fs::read_to_string(&output).unwrap()).unwrap();
    assert_eq!(
        written["crs"]["properties"]["name"],
        "urn:ogc:def:crs:EPSG::3067"
    );
    // Without the crs member the same numbers are longitude/latitude: metres squared.
    let bare = dir.join("bare.geojson");
    let mut doc = doc;
    doc.as_object_mut().unwrap().remove("crs");
    std::fs::write(&bare, doc.to_string()).unwrap();
    let v: Value =
        serde_json::from_str(&run_ok(&["hull", bare.to_str().unwrap(), "--json"])).unwrap();
    assert_eq!(v["projection"]["method"], "transverse_mercator");
    assert!(v["stats"]["area"].as_f64().unwrap() > 1e11);
}

/// Twice the signed area of a ring (counter-clockwise positive).
fn twice_area(ring: &[Point]) -> f64 {
    (0..ring.len())
        .map(|i| {
            let (a, b) = (ring[i], ring[(i + 1) % ring.len()]);
            a[0] * b[1] - b[0] * a[1]
        })
        .sum()
}

/// Whether `q` is inside the ring (even–odd crossings).
fn contains(ring: &[Point], q: Point) -> bool {
    let mut inside = false;
    for i in 0..ring.len() {
        let (a, b) = (ring[i], ring[(i + 1) % ring.len()]);
        if (a[1] <= q[1]) != (b[1] <= q[1])
            && q[0] < a[0] + (q[1] - a[1]) / (b[1] - a[1]) * (b[0] - a[0])
        {
            inside = !inside;
        }
    }
    inside
}

#[test]
fn voronoi_bounds_in_lon_lat_clip_the_cells_in_lon_lat() {
    let dir = scratch("voronoi-bounds");
    let centre = [24.9, 60.2];
    let enu = Enu::at(centre);
    // 60 sites scattered over 2 km × 2 km (a fixed generator).
    let mut state: u64 = 99;
    let mut next = || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let sites: Vec<Point> = (0..60)
        .map(|_| enu.inverse([next() * 2000.0 - 1000.0, next() * 2000.0 - 1000.0]))
        .collect();
    let input = dir.join("sites.geojson");
    let doc = serde_json::json!({"type": "MultiPoint", "coordinates": sites});
    std::fs::write(&input, doc.to_string()).unwrap();
    // Narrower than the sites east–west, wider north–south.
    let [x0, y0, x1, y1] = [24.895, 60.185, 24.91, 60.215];
    let bounds = format!("{x0},{y0},{x1},{y1}");
    let out = dir.join("cells.geojson");
    run_ok(&[
        "voronoi",
        input.to_str().unwrap(),
        &format!("--bounds={bounds}"),
        "-o",
        out.to_str().unwrap(),
    ]);
    let value: Value = serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    let mut cells: Vec<(usize, Vec<Point>)> = Vec::new();
    for feature in value["features"].as_array().unwrap() {
        assert_eq!(feature["geometry"]["type"], "Polygon");
        let site = feature["properties"]["point"].as_u64().unwrap() as usize;
        let ring = rings(&serde_json::json!({"features": [feature]}).to_string()).remove(0);
        assert_eq!(ring.first(), ring.last(), "closed");
        let ring = ring[..ring.len() - 1].to_vec();
        for p in &ring {
            assert!(
                (x0..=x1).contains(&p[0]) && (y0..=y1).contains(&p[1]),
                "{p:?} outside the box"
            );
        }
        assert!(ring.windows(2).all(|w| w[0] != w[1]), "repeated vertex");
        assert!(twice_area(&ring) > 0.0, "counter-clockwise");
        cells.push((site, ring));
    }
    // The cells tile the box in longitude/latitude.
    let total: f64 = cells.iter().map(|(_, r)| twice_area(r) / 2.0).sum();
    let box_area = (x1 - x0) * (y1 - y0);
    assert!(
        (total - box_area).abs() < 1e-9 * box_area,
        "{total} vs {box_area}"
    );
    // Every place in the box is in the cell of its nearest site, measured in metres on
    // the ellipsoid's tangent plane (up to a metre: the cells' edges are straight in
    // metres, not in degrees).
    for i in 0..40 {
        for j in 0..40 {
            let q = [
                x0 + (x1 - x0) * (i as f64 + 0.5) / 40.0,
                y0 + (y1 - y0) * (j as f64 + 0.5) / 40.0,
            ];
            let holding: Vec<usize> = cells
                .iter()
                .filter(|(_, r)| contains(r, q))
                .map(|&(s, _)| s)
                .collect();
            assert_eq!(holding.len(), 1, "{q:?} is in {holding:?}");
            let metres = |s: usize| {
                let (a, b) = (enu.forward(sites[s]), enu.forward(q));
                (a[0] - b[0]).hypot(a[1] - b[1])
            };
            let nearest = (0..sites.len()).map(metres).fold(f64::MAX, f64::min);
            assert!(metres(holding[0]) <= nearest + 1.0, "{q:?}");
        }
    }
    // A box wider than one projection holds is refused, naming --bounds.
    let result = run(&[
        "voronoi",
        input.to_str().unwrap(),
        "--bounds=-10,40,40,70",
        "-o",
        out.to_str().unwrap(),
    ]);
    let err = String::from_utf8_lossy(&result.stderr);
    assert!(
        !result.status.success() && err.contains("--bounds"),
        "{err}"
    );
}

#[test]
fn a_shapefile_prj_says_whether_it_is_lon_lat_and_is_passed_through() {
    let dir = scratch("prj");
    let enu = Enu::at([24.9, 60.2]);
    let lonlat: Vec<Point> = block().iter().map(|&p| enu.inverse(p)).collect();
    for (name, prj, geographic) in [
        (
            "wgs84",
            "GEOGCS[\"GCS_WGS_1984\",DATUM[\"D_WGS_1984\",SPHEROID[\"WGS_1984\",6378137.0,298.257223563]],PRIMEM[\"Greenwich\",0.0],UNIT[\"Degree\",0.0174532925199433]]",
            true,
        ),
        (
            "tm35",
            "PROJCS[\"ETRS89_TM35FIN_E_N\",GEOGCS[\"GCS_ETRS_1989\"]]",
            false,
        ),
    ] {
        let shp = dir.join(format!("{name}.shp"));
        let mut writer = shapefile::ShapeWriter::from_path(&shp).unwrap();
        let points: Vec<shapefile::Point> = lonlat
            .iter()
            .map(|p| shapefile::Point { x: p[0], y: p[1] })
            .collect();
        writer
            .write_shape(&shapefile::Multipoint::new(points))
            .unwrap();
        drop(writer);
        std::fs::write(shp.with_extension("prj"), prj).unwrap();
        let out = dir.join(format!("{name}-out.shp"));
        let json = run_ok(&[
            "alpha",
            "--radius",
            "100",
            shp.to_str().unwrap(),
            "--json",
            "-o",
            out.to_str().unwrap(),
        ]);
        let v: Value = serde_json::from_str(&json).unwrap();
        assert_eq!(v.get("projection").is_some(), geographic, "{name}");
        if geographic {
            // 100 m in metres: the block's one region, its two courtyards as holes.
            let polygons = v["polygons"].as_array().unwrap();
            assert_eq!(polygons.len(), 1, "{name}");
            assert_eq!(polygons[0]["holes"].as_array().unwrap().len(), 2, "{name}");
        }
        assert_eq!(
            std::fs::read_to_string(out.with_extension("prj")).unwrap(),
            prj,
            "{name}"
        );
    }
}
