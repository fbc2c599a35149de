//! `outliner crust` and `outliner nn-crust` as a built binary: the JSON keys of the
//! contract, GeoJSON (Polygon for a closed curve, LineString for an open one), WKT, and
//! the pictures with their overlays.
#![cfg(feature = "cli")]

use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

const BIN: &str = env!("CARGO_BIN_EXE_outliner");

fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("crust-cli-{name}"));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// 48 points on an ellipse (axes 1.3 and 1), then 12 on a far-away open arc (`open`) or on
/// a far-away circle, plus a repeat of point 5. (NN-crust joins the ends of an open curve
/// to whatever lies behind them, so only the crust is asked to find the arc.)
fn points_file(dir: &Path, open: bool) -> PathBuf {
    let mut text = String::from("# ellipse and arc or circle\n");
    for i in 0..48 {
        let a = i as f64 * std::f64::consts::TAU / 48.0;
        text.push_str(&format!("{} {}\n", 1.3 * a.cos(), a.sin()));
    }
    for i in 0..12 {
        let a = i as f64
            * if open {
                0.1
            } else {
                std::f64::consts::TAU / 12.0
            };
        text.push_str(&format!("{} {}\n", 10.0 + 3.0 * a.cos(), 3.0 * a.sin()));
    }
    let a = 5.0 * std::f64::consts::TAU / 48.0;
    text.push_str(&format!("{} {}\n", 1.3 * a.cos(), a.sin()));
    let path = dir.join(if open { "arc.txt" } else { "circle.txt" });
    std::fs::write(&path, text).unwrap();
    path
}

fn run(args: &[&str]) -> Output {
    Command::new(BIN).args(args).output().unwrap()
}

fn ok(out: &Output) -> String {
    assert!(
        out.status.success(),
        "stderr: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

fn keys(v: &Value) -> Vec<String> {
    let mut keys: Vec<String> = v.as_object().unwrap().keys().cloned().collect();
    keys.sort();
    keys
}

#[test]
fn json_has_the_contract_keys_and_the_curves() {
    let dir = scratch("json");
    for (command, open) in [("crust", true), ("crust", false), ("nn-crust", false)] {
        let input = points_file(&dir, open);
        let v: Value =
            serde_json::from_str(&ok(&run(&[command, "--json", input.to_str().unwrap()]))).unwrap();
        assert_eq!(keys(&v), ["command", "curves", "edges", "input", "stats"]);
        assert_eq!(v["command"], command);
        assert_eq!(v["input"]["points"], 61);
        assert_eq!(v["input"]["unique"], 60);
        assert_eq!(v["input"]["duplicates"], serde_json::json!([[60, 5]]));
        let edges = v["edges"].as_array().unwrap();
        assert_eq!(edges.len(), 48 + 12 - usize::from(open), "{command}");
        for e in edges {
            let (a, b) = (e[0].as_u64().unwrap(), e[1].as_u64().unwrap());
            assert!(a < b && b < 60, "{command}: {e}");
        }
        let curves = v["curves"].as_array().unwrap();
        assert_eq!(curves.len(), 2, "{command}");
        let closed: Vec<&Value> = curves.iter().filter(|c| c["closed"] == true).collect();
        assert_eq!(closed.len(), 2 - usize::from(open), "{command}");
        let mut sizes: Vec<usize> = curves
            .iter()
            .map(|c| c["vertices"].as_array().unwrap().len())
            .collect();
        sizes.sort_unstable();
        assert_eq!(sizes, [12, 48]);
        if open {
            let arc = curves.iter().find(|c| c["closed"] == false).unwrap();
            let ends = arc["vertices"].as_array().unwrap();
            let mut ends = [ends[0].as_u64().unwrap(), ends[11].as_u64().unwrap()];
            ends.sort_unstable();
            assert_eq!(ends, [48, 59]);
        }
        assert_eq!(v["stats"]["components"], 2);
        assert_eq!(v["stats"]["branch_vertices"], serde_json::json!([]));
        assert!(v["stats"]["time_ms"]["delaunay"].is_number());
        assert!(v["stats"]["time_ms"][command].is_number());
    }
}

#[test]
fn files_in_every_format() {
    let dir = scratch("files");
    let file = |name: &str| dir.join(name).to_str().unwrap().to_owned();
    for (command, open) in [("crust", true), ("nn-crust", false)] {
        let input = points_file(&dir, open);
        let outputs =
            ["json", "geojson", "wkt", "png", "svg"].map(|e| file(&format!("{command}.{e}")));
        let mut args = vec![
            command,
            input.to_str().unwrap(),
            "--show-voronoi",
            "--show-delaunay",
        ];
        for o in &outputs {
            args.extend(["-o", o.as_str()]);
        }
        let stdout = ok(&run(&args));
        assert!(stdout.is_empty(), "{stdout}");
        let geojson: Value =
            serde_json::from_str(&std::fs::read_to_string(&outputs[1]).unwrap()).unwrap();
        let features = geojson["features"].as_array().unwrap();
        let mut kinds: Vec<&str> = features
            .iter()
            .map(|f| f["geometry"]["type"].as_str().unwrap())
            .collect();
        kinds.sort_unstable();
        // Closed curves are polygons (two apart: one MultiPolygon), open ones LineStrings.
        let want: &[&str] = if open {
            &["LineString", "Polygon"]
        } else {
            &["MultiPolygon"]
        };
        assert_eq!(kinds, want);
        assert_eq!(features[0]["properties"]["method"], command);
        let exteriors: Vec<&Vec<Value>> = features
            .iter()
            .flat_map(|f| {
                let c = &f["geometry"]["coordinates"];
                match f["geometry"]["type"].as_str().unwrap() {
                    "Polygon" => vec![c[0].as_array().unwrap()],
                    "MultiPolygon" => c
                        .as_array()
                        .unwrap()
                        .iter()
                        .map(|p| p[0].as_array().unwrap())
                        .collect(),
                    _ => vec![],
                }
            })
            .collect();
        let ring = exteriors.iter().find(|r| r.len() > 13).unwrap();
        assert_eq!(ring.len(), 49); // closed: the first position repeated
        assert_eq!(ring[0], ring[48]);
        let wkt = std::fs::read_to_string(&outputs[2]).unwrap();
        let start = if open {
            "GEOMETRYCOLLECTION (POLYGON (("
        } else {
            "MULTIPOLYGON ((("
        };
        assert!(wkt.starts_with(start), "{wkt}");
        let png = std::fs::read(&outputs[3]).unwrap();
        assert_eq!(&png[1..4], b"PNG");
        let svg = std::fs::read_to_string(&outputs[4]).unwrap();
        for layer in [
            "voronoi-edges",
            "voronoi-vertices",
            "edges",
            "points",
            "curves-0",
            "curves-1",
        ] {
            assert!(
                svg.contains(&format!("id=\"{layer}\"")),
                "{command}: no {layer}"
            );
        }
    }
}

#[test]
fn summary_line_counts_curves() {
    let dir = scratch("summary");
    let input = points_file(&dir, true);
    let line = ok(&run(&["crust", input.to_str().unwrap()]));
    let want =
        "crust: 61 points (60 unique), 59 edges, 2 curves (1 closed, 1 open), 0 branch vertices, ";
    assert!(line.starts_with(want), "{line}");
    // Dey and Kumar's NN-crust joins each end of the open curve to what lies beyond it.
    let line = ok(&run(&["nn-crust", input.to_str().unwrap()]));
    let want = "nn-crust: 61 points (60 unique), 61 edges, 3 curves (0 closed, 3 open), 2 branch vertices, ";
    assert!(line.starts_with(want), "{line}");
    // --open-ends leaves them open.
    let line = ok(&run(&["nn-crust", "--open-ends", input.to_str().unwrap()]));
    let want = "nn-crust: 61 points (60 unique), 59 edges, 2 curves (1 closed, 1 open), 0 branch vertices, ";
    assert!(line.starts_with(want), "{line}");
}

/// `--open-ends` is named in the JSON's parameters of `nn-crust`, `hnn-crust` and `curve
/// --method nn-crust`, left out without it, and refused by `curve` with a method that does
/// not read it.
#[test]
fn open_ends_is_a_parameter_of_the_neighbour_methods() {
    let dir = scratch("open-ends");
    let input = points_file(&dir, true);
    let input = input.to_str().unwrap();
    let json = |args: &[&str]| -> Value { serde_json::from_str(&ok(&run(args))).unwrap() };
    let plain = json(&["nn-crust", input, "--json"]);
    assert_eq!(plain["parameters"].get("open_ends"), None);
    assert_eq!(plain["edges"].as_array().unwrap().len(), 61);
    for args in [
        &["nn-crust", "--open-ends", input, "--json"][..],
        &["hnn-crust", "--open-ends", input, "--json"],
        &[
            "curve",
            "--method",
            "nn-crust",
            "--open-ends",
            input,
            "--json",
        ],
    ] {
        let v = json(args);
        assert_eq!(v["parameters"]["open_ends"], true, "{args:?}");
        assert_eq!(v["edges"].as_array().unwrap().len(), 59, "{args:?}");
    }
    let refused = run(&["curve", "--open-ends", input]);
    assert!(!refused.status.success());
    let message = String::from_utf8_lossy(&refused.stderr);
    assert!(
        message.contains("--open-ends") && message.contains("auto"),
        "{message}"
    );
}
