//! `outliner alpha` as a built binary: the options and JSON keys of DESIGN.md's contract,
//! every output format, and the GIS formats' errors for commands without polygons.
#![cfg(feature = "cli")]

use outliner::delaunay::Triangulation;
use outliner::reconstruct::alpha::{AlphaFiltration, AlphaOptions, Radius};
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

const BIN: &str = env!("CARGO_BIN_EXE_outliner");
const FIXTURES: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fixtures/cgal-alpha");

fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("alpha-cli-{name}"));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn run(args: &[&str]) -> Output {
    Command::new(BIN).args(args).output().unwrap()
}

fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

fn json_of(out: &Output) -> Value {
    assert!(out.status.success(), "{}", stderr(out));
    serde_json::from_slice(&out.stdout).unwrap()
}

fn fixture(name: &str) -> String {
    format!("{FIXTURES}/{name}.txt")
}

fn read_points(path: &str) -> Vec<[f64; 2]> {
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .filter_map(|l| {
            let mut f = l.split_whitespace().map(|v| v.parse::<f64>().unwrap());
            Some([f.next()?, f.next()?])
        })
        .collect()
}

#[test]
fn json_follows_the_contract() {
    let input = fixture("ref_annulus200");
    let value = json_of(&run(&["alpha", "--alpha-sq", "0.01", &input, "--json"]));
    assert_eq!(value["command"], "alpha");
    assert_eq!(value["input"]["points"], 200);
    assert_eq!(value["parameters"]["mode"], "regularized");
    assert_eq!(value["parameters"]["alpha_sq"], 0.01);
    assert_eq!(value["parameters"]["radius"], 0.1);
    for key in ["triangles", "edges", "polygons", "stats"] {
        assert!(value.get(key).is_some(), "{key}");
    }
    for key in ["curves", "hull", "vertices", "cells"] {
        assert!(value.get(key).is_none(), "{key}");
    }
    // The edges are CGAL's regular edges at this alpha.
    let want: Vec<Vec<u64>> =
        std::fs::read_to_string(format!("{FIXTURES}/ref_annulus200.alpha_2.edges"))
            .unwrap()
            .lines()
            .map(|l| l.split_whitespace().map(|v| v.parse().unwrap()).collect())
            .collect();
    let got: Vec<Vec<u64>> = value["edges"]
        .as_array()
        .unwrap()
        .iter()
        .map(|e| {
            e.as_array()
                .unwrap()
                .iter()
                .map(|v| v.as_u64().unwrap())
                .collect()
        })
        .collect();
    assert_eq!(got, want);
    assert_eq!(value["stats"]["components"], 7);
    let polygon = &value["polygons"][0];
    assert!(polygon["exterior"].as_array().unwrap().len() >= 3);
    assert!(polygon.get("holes").is_some());
    for step in ["delaunay", "filtration", "shape"] {
        assert!(value["stats"]["time_ms"][step].is_number(), "{step}");
    }
}

/// The text of the number after `"key":` in JSON output, parsed by Rust's exact parser.
fn raw_number(out: &Output, key: &str) -> (String, f64) {
    let text = String::from_utf8_lossy(&out.stdout);
    let start = text.find(&format!("\"{key}\":")).unwrap() + key.len() + 3;
    let end = start + text[start..].find([',', '}']).unwrap();
    let raw = text[start..end].to_owned();
    let value = raw.parse().unwrap();
    (raw, value)
}

#[test]
fn optimal_reports_the_radius_chosen() {
    let input = fixture("ref_uniform200");
    let out = run(&["alpha", "--optimal", &input, "--json"]);
    let value = json_of(&out);
    let points = read_points(&input);
    let t = Triangulation::new(&points).unwrap();
    let alpha = AlphaFiltration::new(&t);
    let optimal = alpha.optimal_radius(1).unwrap();
    let (radius, reported) = raw_number(&out, "radius");
    assert_eq!(reported, optimal.radius());
    assert_eq!(value["parameters"]["optimal"], true);
    assert_eq!(value["parameters"]["components"], 1);
    assert_eq!(value["stats"]["components"], 1);
    // Running again at the reported radius gives the same shape.
    let again = json_of(&run(&["alpha", "--radius", &radius, &input, "--json"]));
    assert_eq!(again["polygons"], value["polygons"]);
    assert_eq!(again["triangles"], value["triangles"]);
    // More components allowed: a smaller or equal radius.
    let out = run(&["alpha", "--optimal", "--components", "3", &input, "--json"]);
    let (_, three) = raw_number(&out, "radius");
    assert!(three <= reported);
    assert_eq!(three, alpha.optimal_radius(3).unwrap().radius());
}

#[test]
fn every_output_format() {
    let dir = scratch("formats");
    let input = fixture("own_twoholes400");
    let files: Vec<PathBuf> = ["json", "geojson", "wkt", "svg", "png"]
        .iter()
        .map(|ext| dir.join(format!("shape.{ext}")))
        .collect();
    let mut args = vec!["alpha", "--optimal", input.as_str(), "--width", "300"];
    for f in &files {
        args.push("-o");
        args.push(f.to_str().unwrap());
    }
    let out = run(&args);
    assert!(out.status.success(), "{}", stderr(&out));
    let json: Value = serde_json::from_str(&std::fs::read_to_string(&files[0]).unwrap()).unwrap();
    let polygons = json["polygons"].as_array().unwrap().len();
    let geojson: Value =
        serde_json::from_str(&std::fs::read_to_string(&files[1]).unwrap()).unwrap();
    let feature = &geojson["features"][0];
    assert_eq!(feature["properties"]["method"], "alpha");
    assert_eq!(
        feature["properties"]["radius"],
        json["parameters"]["radius"]
    );
    let kind = feature["geometry"]["type"].as_str().unwrap();
    assert_eq!(
        kind,
        if polygons == 1 {
            "Polygon"
        } else {
            "MultiPolygon"
        }
    );
    let wkt = std::fs::read_to_string(&files[2]).unwrap();
    assert!(
        wkt.starts_with(if polygons == 1 {
            "POLYGON (("
        } else {
            "MULTIPOLYGON ("
        }),
        "{wkt}"
    );
    assert!(std::fs::read_to_string(&files[3]).unwrap().contains("<svg"));
    let png = std::fs::read(&files[4]).unwrap();
    assert_eq!(&png[1..4], b"PNG");
}

#[test]
fn general_mode_writes_singular_edges_and_isolated_points() {
    let dir = scratch("general");
    let input = fixture("own_clustered300");
    let (geojson, wkt) = (dir.join("g.geojson"), dir.join("g.wkt"));
    let out = run(&[
        "alpha",
        "--alpha-sq",
        "0.001",
        "--mode",
        "general",
        &input,
        "-o",
        geojson.to_str().unwrap(),
        "-o",
        wkt.to_str().unwrap(),
        "--json",
    ]);
    let value = json_of(&out);
    assert_eq!(value["parameters"]["mode"], "general");
    let points = read_points(&input);
    let t = Triangulation::new(&points).unwrap();
    let shape = AlphaFiltration::new(&t)
        .shape(
            Radius::from_squared(0.001).unwrap(),
            &AlphaOptions::default().mode(outliner::reconstruct::alpha::Mode::General),
        )
        .unwrap();
    assert!(!shape.singular_edges.is_empty() && !shape.isolated_points.is_empty());
    assert_eq!(
        value["edges"].as_array().unwrap().len(),
        shape.edges().len()
    );
    let text = std::fs::read_to_string(&wkt).unwrap();
    assert!(
        text.starts_with("GEOMETRYCOLLECTION (MULTIPOLYGON"),
        "{text}"
    );
    assert!(text.contains("MULTILINESTRING") && text.contains("MULTIPOINT"));
    let collection: Value =
        serde_json::from_str(&std::fs::read_to_string(&geojson).unwrap()).unwrap();
    let kinds: Vec<&str> = collection["features"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f["geometry"]["type"].as_str().unwrap())
        .collect();
    assert_eq!(kinds[0], "MultiPolygon");
    assert!(kinds.contains(&"LineString") && kinds.last() == Some(&"MultiPoint"));
    let multipoint = collection["features"].as_array().unwrap().last().unwrap();
    assert_eq!(
        multipoint["geometry"]["coordinates"]
            .as_array()
            .unwrap()
            .len(),
        shape.isolated_points.len()
    );
}

#[test]
fn thresholds_and_summary() {
    let input = fixture("own_twoholes400");
    let out = run(&["alpha", "--optimal", &input]);
    assert!(out.status.success(), "{}", stderr(&out));
    let line = String::from_utf8_lossy(&out.stdout).into_owned();
    assert!(
        line.starts_with("alpha: 400 points (400 unique), radius "),
        "{line}"
    );
    assert!(line.contains("(optimal), regularized, 1 region"), "{line}");
    let plain = json_of(&run(&["alpha", "--optimal", &input, "--json"]));
    let filled = json_of(&run(&[
        "alpha",
        "--optimal",
        "--hole-threshold",
        "100",
        &input,
        "--json",
    ]));
    assert!(plain["stats"]["holes"].as_u64().unwrap() >= 2);
    assert_eq!(filled["stats"]["holes"], 0);
    assert_eq!(filled["parameters"]["hole_threshold"], 100.0);
    assert!(filled["stats"]["area"].as_f64() > plain["stats"]["area"].as_f64());
    let dropped = json_of(&run(&[
        "alpha",
        "--optimal",
        "--region-threshold",
        "100",
        &input,
        "--json",
    ]));
    assert_eq!(dropped["polygons"].as_array().unwrap().len(), 0);
}

#[test]
fn usage_errors_are_explained() {
    let input = fixture("ref_uniform200");
    let cases: [(&[&str], &str); 6] = [
        (&["alpha", &input], "--radius"),
        (
            &["alpha", "--radius", "0.1", "--optimal", &input],
            "cannot be used with",
        ),
        (
            &["alpha", "--radius", "0.1", "--components", "2", &input],
            "--optimal",
        ),
        (&["alpha", "--radius=-1", &input], "non-negative"),
        (
            &["alpha", "--optimal", "--components", "0", &input],
            "invalid value '0'",
        ),
        (
            &["alpha", "--radius", "0.1", "--hole-threshold=-2", &input],
            "non-negative",
        ),
    ];
    for (args, expected) in cases {
        let out = run(args);
        assert!(!out.status.success(), "{args:?}");
        let err = stderr(&out);
        assert!(err.contains(expected), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{err}");
    }
    // --optimal on points that bound no area.
    let dir = scratch("collinear");
    let line = dir.join("line.txt");
    std::fs::write(&line, "0 0\n1 1\n2 2\n").unwrap();
    let out = run(&["alpha", "--optimal", line.to_str().unwrap()]);
    assert!(!out.status.success());
    assert!(stderr(&out).contains("no triangle"), "{}", stderr(&out));
}

#[test]
fn gis_outputs_of_the_triangulation_commands() {
    let dir = scratch("gis");
    let input = fixture("ref_uniform200");
    // Triangles and Voronoi cells are polygons too (checked in tests/gis_output.rs).
    for command in ["delaunay", "voronoi"] {
        let file = dir.join(format!("{command}.geojson"));
        let out = run(&[command, &input, "-o", file.to_str().unwrap()]);
        assert!(out.status.success(), "{}", stderr(&out));
        let value: Value = serde_json::from_str(&std::fs::read_to_string(&file).unwrap()).unwrap();
        assert_eq!(value["features"][0]["geometry"]["type"], "Polygon");
    }
    // The hull is a polygon.
    let (geojson, wkt) = (dir.join("hull.geojson"), dir.join("hull.wkt"));
    let out = run(&[
        "hull",
        &input,
        "-o",
        geojson.to_str().unwrap(),
        "-o",
        wkt.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let value: Value = serde_json::from_str(&std::fs::read_to_string(&geojson).unwrap()).unwrap();
    assert_eq!(value["features"][0]["geometry"]["type"], "Polygon");
    assert!(
        std::fs::read_to_string(&wkt)
            .unwrap()
            .starts_with("POLYGON ((")
    );
}
