//! `sample` and `eval` run as the built binary.
#![cfg(feature = "cli")]

use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

const BIN: &str = env!("CARGO_BIN_EXE_outliner");

fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("cli-synth-{name}"));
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

#[test]
fn list_names_every_catalogue_shape() {
    let out = run(&["sample", "--list"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let listing = String::from_utf8(out.stdout).unwrap();
    for info in outliner::synth::shapes::catalogue() {
        assert!(
            listing.lines().any(|l| l.starts_with(info.name)),
            "{} missing",
            info.name
        );
    }
}

#[test]
fn epsilon_sample_with_truth_reads_back() {
    let dir = scratch("eps");
    let (points, truth, picture) = (
        dir.join("rose.txt"),
        dir.join("truth.json"),
        dir.join("rose.png"),
    );
    let out = run(&[
        "sample",
        "rose",
        "--eps",
        "0.25",
        "--seed",
        "4",
        "-o",
        points.to_str().unwrap(),
        "-o",
        picture.to_str().unwrap(),
        "--truth",
        truth.to_str().unwrap(),
        "--width",
        "300",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let read = outliner::io::input::read_path(&points, &Default::default()).unwrap();
    let truth: Value = serde_json::from_str(&std::fs::read_to_string(&truth).unwrap()).unwrap();
    let n = read.points.len();
    assert!(n > 50);
    assert_eq!(truth["points"], n);
    assert_eq!(truth["shape"], "rose");
    assert_eq!(
        truth["edges"].as_array().unwrap().len(),
        n,
        "a closed curve has n edges"
    );
    assert_eq!(truth["curves"][0]["closed"], true);
    let png = std::fs::read(&picture).unwrap();
    assert_eq!(&png[1..4], b"PNG");
    assert_eq!(u32::from_be_bytes(png[16..20].try_into().unwrap()), 300);
    // The same seed gives the same points.
    let again = run(&["sample", "rose", "--eps", "0.25", "--seed", "4"]);
    assert_eq!(
        String::from_utf8(again.stdout).unwrap(),
        std::fs::read_to_string(&points).unwrap()
    );
}

#[test]
fn area_samples_and_their_region() {
    let dir = scratch("area");
    let truth = dir.join("truth.json");
    let out = run(&[
        "sample",
        "annulus",
        "--area",
        "-n",
        "300",
        "--truth",
        truth.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let lines = String::from_utf8(out.stdout).unwrap();
    assert_eq!(lines.lines().count(), 300);
    let truth: Value = serde_json::from_str(&std::fs::read_to_string(&truth).unwrap()).unwrap();
    assert_eq!(truth["region"].as_array().unwrap().len(), 1);
    assert_eq!(truth["region"][0]["holes"].as_array().unwrap().len(), 1);
}

#[test]
fn bad_requests_are_clear_errors() {
    let out = run(&["sample", "star", "--eps", "0.2"]);
    assert!(!out.status.success());
    assert!(stderr(&out).contains("sharp corners"), "{}", stderr(&out));
    let out = run(&["sample", "no-such-shape"]);
    assert!(!out.status.success());
    assert!(stderr(&out).contains("no-such-shape"), "{}", stderr(&out));
    let out = run(&["sample", "spiral", "--area"]);
    assert!(!out.status.success());
    assert!(stderr(&out).contains("open curves"), "{}", stderr(&out));
    let out = run(&["sample", "circle", "-o", "points.bmp"]);
    assert!(!out.status.success());
    assert!(stderr(&out).contains("points.bmp"), "{}", stderr(&out));
    let out = run(&["sample", "--svg", "/no/such/file.svg"]);
    assert!(!out.status.success());
    assert!(
        stderr(&out).contains("/no/such/file.svg"),
        "{}",
        stderr(&out)
    );
}

#[test]
fn eval_scores_every_method_on_the_suite() {
    let out = run(&["eval", "--quick", "--json"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let rows: Vec<Value> = String::from_utf8(out.stdout)
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    let hull: Vec<&Value> = rows.iter().filter(|r| r["method"] == "hull").collect();
    assert!(!hull.is_empty());
    for r in &hull {
        let iou = r["iou"].as_f64().unwrap();
        assert!(iou > 0.3 && iou <= 1.0, "{r}");
    }
    // The convex hull cannot find holes: the annulus row says so.
    let annulus = hull.iter().find(|r| r["shape"] == "annulus").unwrap();
    assert_eq!(annulus["topology_right"], false);
    assert!(
        rows.iter()
            .any(|r| r["task"] == "curve" && r["recall"].as_f64() == Some(1.0))
    );
    let table = run(&["eval", "--quick"]);
    assert!(String::from_utf8(table.stdout).unwrap().contains("IoU"));
}
