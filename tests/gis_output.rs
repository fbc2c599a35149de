//! GIS outputs through the binary: `-o -` to standard output, Delaunay triangles and
//! Voronoi cells as polygons in GeoJSON, WKT and shapefile, closed curves nested into
//! exteriors and holes, the `.prj` beside a shapefile, and `--precision`.
//!
//! Every polygon written is checked with this file's own code: rings closed, no repeated
//! vertex, exteriors counter-clockwise and holes clockwise by the exact orientation of the
//! lowest vertex.
#![cfg(feature = "cli")]

use outliner::geometry::{Orientation, Point, lexicographic, orientation};
use serde_json::Value;
use std::path::Path;
use std::process::Command;

#[path = "support/cli.rs"]
mod cli;
use cli::{BIN, run, run_ok, scratch};

/// Standard error of a failed run (nothing on standard output).
fn run_err(args: &[&str]) -> String {
    let out = run(args);
    assert!(!out.status.success(), "{args:?} succeeded");
    assert!(out.stdout.is_empty(), "{args:?} wrote to standard output");
    String::from_utf8(out.stderr).unwrap()
}

fn write_points(dir: &Path, name: &str, points: &[Point]) -> String {
    let path = dir.join(name);
    let text: String = points
        .iter()
        .map(|p| format!("{} {}\n", p[0], p[1]))
        .collect();
    std::fs::write(&path, text).unwrap();
    path.display().to_string()
}

/// A ring as written (closed) is valid: at least four positions, first equal to last,
/// no vertex repeated, turning counter-clockwise (`ccw`) or clockwise; returns it open.
fn check_ring(closed: &[Point], ccw: bool) -> Vec<Point> {
    assert!(closed.len() >= 4, "ring of {} positions", closed.len());
    assert_eq!(closed.first(), closed.last(), "ring not closed");
    let ring = &closed[..closed.len() - 1];
    let mut sorted = ring.to_vec();
    sorted.sort_by(|a, b| lexicographic(*a, *b));
    sorted.dedup();
    assert_eq!(sorted.len(), ring.len(), "a vertex repeats: {ring:?}");
    let n = ring.len();
    let low = (0..n)
        .min_by(|&a, &b| lexicographic(ring[a], ring[b]))
        .unwrap();
    let turn = orientation(ring[(low + n - 1) % n], ring[low], ring[(low + 1) % n]);
    let want = if ccw {
        Orientation::CounterClockwise
    } else {
        Orientation::Clockwise
    };
    assert_eq!(turn, want, "ring {ring:?}");
    ring.to_vec()
}

/// A polygon (rings as written) checked: exterior counter-clockwise, holes clockwise.
fn check_polygon(rings: &[Vec<Point>]) -> Vec<Vec<Point>> {
    rings
        .iter()
        .enumerate()
        .map(|(k, r)| check_ring(r, k == 0))
        .collect()
}

fn position(v: &Value) -> Point {
    [v[0].as_f64().unwrap(), v[1].as_f64().unwrap()]
}

fn json_rings(v: &Value) -> Vec<Vec<Point>> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|r| r.as_array().unwrap().iter().map(position).collect())
        .collect()
}

/// A polygon as its rings (as written) and its feature's properties.
type PolygonFeature = (Vec<Vec<Point>>, Value);

/// The polygons of a GeoJSON FeatureCollection with the properties of their feature, and
/// its LineStrings.
fn geojson_polygons(text: &str) -> (Vec<PolygonFeature>, Vec<Vec<Point>>) {
    let value: Value = serde_json::from_str(text).unwrap();
    assert_eq!(value["type"], "FeatureCollection");
    let mut polygons = Vec::new();
    let mut lines = Vec::new();
    for f in value["features"].as_array().unwrap() {
        let g = &f["geometry"];
        match g["type"].as_str().unwrap() {
            "Polygon" => polygons.push((json_rings(&g["coordinates"]), f["properties"].clone())),
            "MultiPolygon" => {
                for p in g["coordinates"].as_array().unwrap() {
                    polygons.push((json_rings(p), f["properties"].clone()));
                }
            }
            "LineString" => lines.push(
                g["coordinates"]
                    .as_array()
                    .unwrap()
                    .iter()
                    .map(position)
                    .collect(),
            ),
            other => panic!("unexpected {other}"),
        }
    }
    (polygons, lines)
}

/// A WKT text as nested lists: `(1 2, 3 4)` is a list of two coordinate lists.
#[derive(Debug)]
enum Node {
    List(Vec<Node>),
    Numbers(Vec<f64>),
}

fn parse_wkt(text: &str) -> (String, Node) {
    let keyword: String = text
        .chars()
        .take_while(|c| c.is_ascii_uppercase() || *c == ' ')
        .collect();
    let rest = &text[keyword.len()..];
    let mut chars = rest.chars().peekable();
    (keyword.trim().to_owned(), parse_list(&mut chars))
}

fn parse_list(chars: &mut std::iter::Peekable<std::str::Chars<'_>>) -> Node {
    assert_eq!(chars.next(), Some('('));
    let mut items = Vec::new();
    loop {
        while chars.peek() == Some(&' ') {
            chars.next();
        }
        if chars.peek() == Some(&'(') {
            items.push(parse_list(chars));
        } else if chars.peek().is_some_and(|c| c.is_ascii_uppercase()) {
            // A member of a GEOMETRYCOLLECTION: its keyword, then its list.
            let mut word = String::new();
            while chars.peek().is_some_and(|c| c.is_ascii_uppercase()) {
                word.push(chars.next().unwrap());
            }
            while chars.peek() == Some(&' ') {
                chars.next();
            }
            assert_eq!(word, "POLYGON", "a collection of polygons");
            items.push(parse_list(chars));
        } else {
            let mut token = String::new();
            while chars.peek().is_some_and(|c| *c != ',' && *c != ')') {
                token.push(chars.next().unwrap());
            }
            let numbers = token
                .split_whitespace()
                .map(|t| t.parse().unwrap())
                .collect();
            items.push(Node::Numbers(numbers));
        }
        match chars.next() {
            Some(',') => continue,
            Some(')') => return Node::List(items),
            other => panic!("unexpected {other:?}"),
        }
    }
}

fn node_ring(node: &Node) -> Vec<Point> {
    let Node::List(items) = node else {
        panic!("not a ring")
    };
    items
        .iter()
        .map(|c| match c {
            Node::Numbers(v) => [v[0], v[1]],
            Node::List(_) => panic!("not a coordinate"),
        })
        .collect()
}

fn node_polygon(node: &Node) -> Vec<Vec<Point>> {
    let Node::List(rings) = node else {
        panic!("not a polygon")
    };
    rings.iter().map(node_ring).collect()
}

/// The polygons of a `POLYGON`, `MULTIPOLYGON` or a `GEOMETRYCOLLECTION` of `POLYGON`s.
fn wkt_polygons(text: &str) -> Vec<Vec<Vec<Point>>> {
    let (keyword, node) = parse_wkt(text.trim());
    match (keyword.as_str(), &node) {
        ("POLYGON", _) => vec![node_polygon(&node)],
        ("MULTIPOLYGON" | "GEOMETRYCOLLECTION", Node::List(items)) => {
            items.iter().map(node_polygon).collect()
        }
        _ => panic!("unexpected {keyword}"),
    }
}

/// The polygons of a shapefile, each as its rings turned to OGC order (the shapefile has
/// exteriors clockwise), with their records.
fn shapefile_polygons(path: &Path) -> Vec<(Vec<Vec<Point>>, shapefile::dbase::Record)> {
    let read = shapefile::read_as::<_, shapefile::Polygon, shapefile::dbase::Record>(path).unwrap();
    read.into_iter()
        .map(|(shape, record)| {
            let rings = shape
                .rings()
                .iter()
                .map(|r| {
                    let outer = matches!(r, shapefile::PolygonRing::Outer(_));
                    let mut points: Vec<Point> = r.points().iter().map(|p| [p.x, p.y]).collect();
                    check_ring(&points, !outer);
                    points.reverse();
                    points
                })
                .collect();
            (rings, record)
        })
        .collect()
}

fn number(record: &shapefile::dbase::Record, field: &str) -> f64 {
    match record.get(field) {
        Some(shapefile::dbase::FieldValue::Numeric(Some(v))) => *v,
        other => panic!("{field}: {other:?}"),
    }
}

/// Twice the signed area of a ring.
fn twice_area(ring: &[Point]) -> f64 {
    let n = ring.len();
    (0..n)
        .map(|i| {
            let (a, b) = (ring[i], ring[(i + 1) % n]);
            a[0] * b[1] - b[0] * a[1]
        })
        .sum()
}

fn cloud() -> Vec<Point> {
    let mut points = outliner::synth::clouds::uniform(60, 7);
    points.push(points[3]); // a duplicate: it shares its first copy's triangles and cell
    points
}

#[test]
fn standard_output_holds_the_output_alone() {
    let dir = scratch("stdout");
    let input = write_points(&dir, "p.txt", &cloud());
    for (format, ext) in [
        ("geojson", "geojson"),
        ("wkt", "wkt"),
        ("json", "json"),
        ("svg", "svg"),
        ("csv", "csv"),
    ] {
        let file = dir.join(format!("hull.{ext}"));
        let stdout = run_ok(&[
            "hull",
            &input,
            "-o",
            "-",
            "--output-format",
            format,
            "-o",
            file.to_str().unwrap(),
        ]);
        assert_eq!(stdout, std::fs::read_to_string(&file).unwrap(), "{format}");
    }
    // The JSON of -o - is --json's.
    let json = run_ok(&[
        "alpha",
        "--optimal",
        &input,
        "-o",
        "-",
        "--output-format",
        "json",
    ]);
    let json: Value = serde_json::from_str(&json).unwrap();
    let other: Value =
        serde_json::from_str(&run_ok(&["alpha", "--optimal", &input, "--json"])).unwrap();
    assert_eq!(json["polygons"], other["polygons"]);
    assert_eq!(json["command"], "alpha");
    // PNG bytes too.
    let out = run(&["delaunay", &input, "-o", "-", "--output-format", "png"]);
    assert!(out.status.success());
    assert!(out.stdout.starts_with(b"\x89PNG"));
    // A warning goes to standard error, standard output stays GeoJSON.
    let shp = dir.join("alpha.shp");
    let out = run(&[
        "alpha",
        "--radius",
        "0.05",
        &input,
        "-o",
        "-",
        "--output-format",
        "geojson",
        "-o",
        shp.to_str().unwrap(),
    ]);
    assert!(out.status.success());
    let _: Value = serde_json::from_slice(&out.stdout).unwrap();
    // Standard input to standard output.
    let mut child = Command::new(BIN)
        .args(["chi", "-", "-o", "-", "--output-format", "wkt"])
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    use std::io::Write;
    child
        .stdin
        .take()
        .unwrap()
        .write_all(std::fs::read(&input).unwrap().as_slice())
        .unwrap();
    let out = child.wait_with_output().unwrap();
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.starts_with("POLYGON (("), "{text}");
    check_polygon(&wkt_polygons(&text)[0]);
}

#[test]
fn standard_output_is_named_once_with_its_format() {
    let dir = scratch("stdout-refusals");
    let input = write_points(&dir, "p.txt", &cloud());
    let err = run_err(&["hull", &input, "-o", "-"]);
    assert!(err.contains("needs --output-format"), "{err}");
    let err = run_err(&[
        "hull",
        &input,
        "-o",
        "-",
        "-o",
        "-",
        "--output-format",
        "wkt",
    ]);
    assert!(err.contains("more than once"), "{err}");
    let err = run_err(&["hull", &input, "--output-format", "wkt"]);
    assert!(err.contains("names the format of -o -"), "{err}");
    let err = run_err(&[
        "hull",
        &input,
        "-o",
        "-",
        "--output-format",
        "wkt",
        "--json",
    ]);
    assert!(err.contains("both write to standard output"), "{err}");
    let err = run_err(&["hull", &input, "-o", "-", "--output-format", "shp"]);
    assert!(err.contains("invalid value 'shp'"), "{err}");
    // A failing run writes neither standard output nor its files.
    let file = dir.join("never.geojson");
    let err = run_err(&[
        "hull",
        &dir.join("missing.txt").display().to_string(),
        "-o",
        "-",
        "--output-format",
        "wkt",
        "-o",
        file.to_str().unwrap(),
    ]);
    assert!(err.contains("missing.txt"), "{err}");
    assert!(!file.exists());
}

#[test]
fn delaunay_triangles_are_polygons_in_every_format() {
    let dir = scratch("delaunay");
    let points = cloud();
    let input = write_points(&dir, "p.txt", &points);
    let shp = dir.join("t.shp");
    let geojson = run_ok(&[
        "delaunay",
        &input,
        "-o",
        "-",
        "--output-format",
        "geojson",
        "-o",
        shp.to_str().unwrap(),
    ]);
    let json: Value = serde_json::from_str(&run_ok(&["delaunay", &input, "--json"])).unwrap();
    let triangles = json["triangles"].as_array().unwrap();
    let (polygons, lines) = geojson_polygons(&geojson);
    assert!(lines.is_empty());
    assert_eq!(polygons.len(), triangles.len());
    for (k, (rings, properties)) in polygons.iter().enumerate() {
        assert_eq!(rings.len(), 1);
        let ring = check_ring(&rings[0], true);
        assert_eq!(properties["triangle"], k);
        assert_eq!(properties["method"], "delaunay");
        assert_eq!(properties["vertices"], triangles[k]);
        let corners: Vec<Point> = triangles[k]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| points[v.as_u64().unwrap() as usize])
            .collect();
        assert_eq!(ring, corners);
    }
    let wkt = run_ok(&["delaunay", &input, "-o", "-", "--output-format", "wkt"]);
    assert!(wkt.starts_with("GEOMETRYCOLLECTION (POLYGON (("), "{wkt}");
    let from_wkt = wkt_polygons(&wkt);
    assert_eq!(from_wkt.len(), polygons.len());
    for (w, (g, _)) in from_wkt.iter().zip(&polygons) {
        assert_eq!(check_polygon(w), check_polygon(g));
    }
    let from_shp = shapefile_polygons(&shp);
    assert_eq!(from_shp.len(), polygons.len());
    for (k, ((rings, record), (g, _))) in from_shp.iter().zip(&polygons).enumerate() {
        assert_eq!(number(record, "triangle"), k as f64);
        let mut a = check_polygon(rings).remove(0);
        let b = check_polygon(g).remove(0);
        // The shapefile's ring may start elsewhere: compare as cycles.
        let start = a.iter().position(|p| *p == b[0]).unwrap();
        a.rotate_left(start);
        assert_eq!(a, b);
    }
}

#[test]
fn voronoi_cells_tile_their_box_in_every_format() {
    let dir = scratch("voronoi");
    let points = cloud();
    let input = write_points(&dir, "p.txt", &points);
    // The default box: the points' box enlarged by a tenth of its larger side.
    let (mut lo, mut hi) = ([f64::MAX; 2], [f64::MIN; 2]);
    for p in &points {
        for a in 0..2 {
            lo[a] = lo[a].min(p[a]);
            hi[a] = hi[a].max(p[a]);
        }
    }
    let margin = (hi[0] - lo[0]).max(hi[1] - lo[1]) / 10.0;
    let default_box = [
        lo[0] - margin,
        lo[1] - margin,
        hi[0] + margin,
        hi[1] + margin,
    ];
    let given = [0.2, 0.1, 0.9, 0.7];
    for (bounds, b) in [(None, default_box), (Some("0.2,0.1,0.9,0.7"), given)] {
        let shp = dir.join("v.shp");
        let mut args = vec![
            "voronoi",
            input.as_str(),
            "-o",
            "-",
            "--output-format",
            "geojson",
            "-o",
            shp.to_str().unwrap(),
        ];
        if let Some(bounds) = bounds {
            args.extend(["--bounds", bounds]);
        }
        let geojson = run_ok(&args);
        let (polygons, _) = geojson_polygons(&geojson);
        if bounds.is_none() {
            // One cell per distinct point; the duplicate has its first copy's.
            assert_eq!(polygons.len(), points.len() - 1);
        }
        let mut area = 0.0;
        let mut sites = Vec::new();
        for (rings, properties) in &polygons {
            assert_eq!(rings.len(), 1);
            let ring = check_ring(&rings[0], true);
            let site = properties["point"].as_u64().unwrap() as usize;
            assert_ne!(
                site,
                points.len() - 1,
                "the duplicate has no cell of its own"
            );
            sites.push(site);
            // Inside the box (a given box exactly; the default one, computed here on our
            // own, to rounding); a site inside the box is inside its (convex) cell.
            let slack = if bounds.is_some() { 0.0 } else { 1e-12 };
            for p in &ring {
                assert!(
                    p[0] >= b[0] - slack
                        && p[0] <= b[2] + slack
                        && p[1] >= b[1] - slack
                        && p[1] <= b[3] + slack,
                    "{p:?}"
                );
            }
            let s = points[site];
            if s[0] > b[0] && s[0] < b[2] && s[1] > b[1] && s[1] < b[3] {
                for i in 0..ring.len() {
                    let (a, c) = (ring[i], ring[(i + 1) % ring.len()]);
                    assert_ne!(orientation(a, c, s), Orientation::Clockwise);
                }
            }
            area += twice_area(&ring) / 2.0;
        }
        let box_area = (b[2] - b[0]) * (b[3] - b[1]);
        assert!(
            (area - box_area).abs() < 1e-9 * box_area,
            "{area} vs {box_area}"
        );
        // Shapefile: the same cells, the site in the .dbf.
        let from_shp = shapefile_polygons(&shp);
        assert_eq!(from_shp.len(), polygons.len());
        for ((_, record), site) in from_shp.iter().zip(&sites) {
            assert_eq!(number(record, "point"), *site as f64);
        }
        let wkt = run_ok(&{
            let mut a = args.clone();
            a[5] = "wkt";
            a.truncate(6);
            if let Some(bounds) = bounds {
                a.extend(["--bounds", bounds]);
            }
            a
        });
        assert_eq!(wkt_polygons(&wkt).len(), polygons.len());
    }
    let err = run_err(&[
        "voronoi",
        &input,
        "--bounds",
        "1,1,0,0",
        "-o",
        "-",
        "--output-format",
        "wkt",
    ]);
    assert!(err.contains("XMIN must be below XMAX"), "{err}");
}

/// Points along a circle of radius `r` around `c`, `n` of them.
fn circle(c: Point, r: f64, n: usize) -> Vec<Point> {
    (0..n)
        .map(|k| {
            let a = k as f64 * std::f64::consts::TAU / n as f64;
            [c[0] + r * a.cos(), c[1] + r * a.sin()]
        })
        .collect()
}

#[test]
fn closed_curves_are_exteriors_and_holes_alike_in_geojson_and_wkt() {
    let dir = scratch("nesting");
    // A ring with an atrium, an island in the atrium with a pond, and a separate ring.
    let mut points = circle([0.0, 0.0], 100.0, 160);
    points.extend(circle([0.0, 0.0], 60.0, 100));
    points.extend(circle([0.0, 0.0], 30.0, 50));
    points.extend(circle([0.0, 0.0], 10.0, 17));
    points.extend(circle([300.0, 0.0], 50.0, 80));
    let input = write_points(&dir, "rings.txt", &points);
    for method in ["crust", "nn-crust"] {
        let geojson = run_ok(&[method, &input, "-o", "-", "--output-format", "geojson"]);
        let (polygons, lines) = geojson_polygons(&geojson);
        assert!(lines.is_empty(), "{method}");
        let holes: Vec<usize> = polygons.iter().map(|(r, _)| r.len() - 1).collect();
        assert_eq!(holes, [1, 1, 0], "{method}: holes per polygon");
        let wkt = run_ok(&[method, &input, "-o", "-", "--output-format", "wkt"]);
        assert!(wkt.starts_with("MULTIPOLYGON ((("), "{wkt}");
        let from_wkt = wkt_polygons(&wkt);
        assert_eq!(from_wkt.len(), polygons.len());
        for (w, (g, _)) in from_wkt.iter().zip(&polygons) {
            assert_eq!(check_polygon(w), check_polygon(g), "{method}");
        }
    }
    // The tower's atrium is a hole of the outer wall.
    let tower = concat!(env!("CARGO_MANIFEST_DIR"), "/data/tower.gltf");
    let geojson = run_ok(&[
        "crust",
        "--slice",
        "y=6",
        tower,
        "-o",
        "-",
        "--output-format",
        "geojson",
    ]);
    let (polygons, _) = geojson_polygons(&geojson);
    assert_eq!(polygons.len(), 1);
    assert_eq!(check_polygon(&polygons[0].0).len(), 2);
}

#[test]
fn open_curves_are_linestrings_and_mixed_results_a_collection() {
    let dir = scratch("open");
    // A closed ring and an open arc far from it.
    let mut points = circle([0.0, 0.0], 10.0, 40);
    points.extend((0..30).map(|k| [100.0 + 2.0 * k as f64, (k as f64 / 5.0).sin()]));
    let input = write_points(&dir, "mixed.txt", &points);
    let geojson = run_ok(&["nn-crust", &input, "-o", "-", "--output-format", "geojson"]);
    let (polygons, lines) = geojson_polygons(&geojson);
    assert_eq!(polygons.len(), 1);
    check_polygon(&polygons[0].0);
    assert_eq!(lines.len(), 1);
    // The arc, and its NN-crust half-neighbour edge to the ring (a branch vertex).
    assert!(lines[0].len() >= 30, "{}", lines[0].len());
    let wkt = run_ok(&["nn-crust", &input, "-o", "-", "--output-format", "wkt"]);
    assert!(
        wkt.starts_with("GEOMETRYCOLLECTION (POLYGON ((") && wkt.contains("MULTILINESTRING (("),
        "{wkt}"
    );
}

#[test]
fn a_shapefile_gets_the_prj_of_a_known_crs() {
    let dir = scratch("prj");
    let points = cloud();
    let feature_collection = |crs: &str, scale: f64, offset: Point| {
        let features: Vec<Value> = points
            .iter()
            .map(|p| {
                serde_json::json!({"type": "Feature", "properties": {},
                "geometry": {"type": "Point", "coordinates": [offset[0] + scale * p[0], offset[1] + scale * p[1]]}})
            })
            .collect();
        let mut value = serde_json::json!({"type": "FeatureCollection", "features": features});
        if !crs.is_empty() {
            value["crs"] = serde_json::json!({"type": "name", "properties": {"name": crs}});
        }
        value.to_string()
    };
    let cases = [
        (
            "urn:ogc:def:crs:EPSG::32633",
            1000.0,
            [400_000.0, 6_600_000.0],
            Some("WGS_1984_UTM_Zone_33N"),
        ),
        (
            "EPSG:3067",
            1000.0,
            [400_000.0, 6_600_000.0],
            Some("ETRS_1989_TM35FIN"),
        ),
        ("", 0.01, [24.9, 60.2], Some("GEOGCS[\"GCS_WGS_1984\"")),
        ("EPSG:2056", 1000.0, [2_600_000.0, 1_200_000.0], None),
    ];
    for (k, (crs, scale, offset, prj)) in cases.into_iter().enumerate() {
        let input = dir.join(format!("in{k}.geojson"));
        std::fs::write(&input, feature_collection(crs, scale, offset)).unwrap();
        let shp = dir.join(format!("out{k}.shp"));
        let out = run(&["chi", input.to_str().unwrap(), "-o", shp.to_str().unwrap()]);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let stderr = String::from_utf8_lossy(&out.stderr);
        let written = std::fs::read_to_string(shp.with_extension("prj")).ok();
        match prj {
            Some(start) => {
                let text = written.unwrap_or_else(|| panic!("{crs}: no .prj"));
                assert!(text.contains(start), "{crs}: {text}");
            }
            None => {
                assert!(written.is_none(), "{crs}");
                assert!(stderr.contains("no .prj written"), "{stderr}");
            }
        }
        check_polygon(&shapefile_polygons(&shp)[0].0);
    }
    // A planar input without a CRS written over it leaves no stale .prj.
    let plain = write_points(&dir, "plain.txt", &points);
    let stale = dir.join("out0.shp");
    let kept = std::fs::read_to_string(stale.with_extension("prj")).unwrap();
    std::fs::write(dir.join("copy.prj"), &kept).unwrap();
    run_ok(&["hull", &plain, "-o", dir.join("copy.shp").to_str().unwrap()]);
    assert!(!dir.join("copy.prj").exists());
    // A shapefile's own .prj is passed through as it is.
    let source = dir.join("out0.shp");
    let again = dir.join("again.shp");
    run_ok(&[
        "hull",
        source.to_str().unwrap(),
        "-o",
        again.to_str().unwrap(),
    ]);
    assert_eq!(
        std::fs::read_to_string(again.with_extension("prj")).unwrap(),
        std::fs::read_to_string(source.with_extension("prj")).unwrap()
    );
}

/// The decimals of a number as written.
fn decimals(text: &str) -> usize {
    text.split_once('.').map_or(0, |(_, d)| d.len())
}

#[test]
fn precision_rounds_svg_json_and_gis_coordinates() {
    let dir = scratch("precision");
    let input = write_points(&dir, "p.txt", &cloud());
    let svg = run_ok(&[
        "voronoi",
        &input,
        "-o",
        "-",
        "--output-format",
        "svg",
        "--precision",
        "0",
    ]);
    let path_numbers: Vec<&str> = svg
        .split("d=\"")
        .skip(1)
        .flat_map(|s| {
            s.split('"')
                .next()
                .unwrap()
                .split(|c: char| c.is_ascii_alphabetic() || c == ' ')
        })
        .filter(|t| !t.is_empty())
        .collect();
    assert!(!path_numbers.is_empty());
    assert!(
        path_numbers.iter().all(|t| decimals(t) == 0),
        "{path_numbers:?}"
    );
    let svg2 = run_ok(&["voronoi", &input, "-o", "-", "--output-format", "svg"]);
    assert!(
        svg2.split("d=\"")
            .skip(1)
            .any(|s| s.split('"').next().unwrap().contains('.'))
    );
    let json: Value =
        serde_json::from_str(&run_ok(&["voronoi", &input, "--json", "--precision", "3"])).unwrap();
    let text = json["vertices"].to_string();
    let numbers: Vec<&str> = text
        .split(['[', ']', ','])
        .filter(|t| !t.is_empty())
        .collect();
    assert!(numbers.len() > 10);
    assert!(numbers.iter().all(|t| decimals(t) <= 3), "{text}");
    let unrounded: Value = serde_json::from_str(&run_ok(&["voronoi", &input, "--json"])).unwrap();
    assert!(
        unrounded["vertices"]
            .to_string()
            .split(',')
            .any(|t| decimals(t.trim_matches(|c| c == '[' || c == ']')) > 3)
    );
    let wkt = run_ok(&[
        "voronoi",
        &input,
        "-o",
        "-",
        "--output-format",
        "wkt",
        "--precision",
        "2",
    ]);
    let numbers: Vec<&str> = wkt
        .split(['(', ')', ',', ' '])
        .filter(|t| t.starts_with(|c: char| c.is_ascii_digit() || c == '-'))
        .collect();
    assert!(numbers.len() > 100);
    assert!(numbers.iter().all(|t| decimals(t) <= 2), "{wkt}");
    for polygon in wkt_polygons(&wkt) {
        check_polygon(&polygon);
    }
}
