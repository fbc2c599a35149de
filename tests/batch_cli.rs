//! Batch mode through the binary: several files and a folder into an output folder, each
//! input's files the same bytes as a run on it alone (on one thread or two), one line per
//! input, a failing input reported without stopping the others and failing the run, names
//! checked before any work.
#![cfg(feature = "cli")]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

const BIN: &str = env!("CARGO_BIN_EXE_outliner");

fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("batch-{name}"));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn run_with_threads(threads: Option<&str>, args: &[&str]) -> Output {
    let mut command = Command::new(BIN);
    command.args(args);
    if let Some(threads) = threads {
        command.env("RAYON_NUM_THREADS", threads);
    }
    command.output().unwrap()
}

fn run(args: &[&str]) -> Output {
    run_with_threads(None, args)
}

fn text(out: &[u8]) -> String {
    String::from_utf8_lossy(out).into_owned()
}

fn path(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// `n` points on a wobbly ring around `(d, d)` with a few inside: an α-shape with a
/// concave side, different for every `d`.
fn blob(d: f64, n: usize) -> String {
    (0..n)
        .map(|i| {
            let t = i as f64 * std::f64::consts::TAU / n as f64;
            let r = if i % 5 == 0 {
                3.0
            } else {
                10.0 + (3.0 * t).sin()
            };
            format!("{} {}\n", d + r * t.cos(), d + r * t.sin())
        })
        .collect()
}

#[test]
fn files_and_a_folder_give_what_each_run_alone_gives() {
    let dir = scratch("ok");
    let (a, b) = (dir.join("a.txt"), dir.join("b.xyz"));
    std::fs::write(&a, blob(0.0, 60)).unwrap();
    std::fs::write(&b, blob(40.0, 80)).unwrap();
    let tiles = dir.join("tiles");
    std::fs::create_dir_all(&tiles).unwrap();
    std::fs::write(tiles.join("t1.csv"), blob(-40.0, 100)).unwrap();
    std::fs::write(
        tiles.join("t2.wkt"),
        "MULTIPOINT ((0 0), (3 0), (0 3), (1 1))",
    )
    .unwrap();
    std::fs::write(tiles.join("notes.md"), "not an input").unwrap();
    let inputs = [
        a.clone(),
        b.clone(),
        tiles.join("t1.csv"),
        tiles.join("t2.wkt"),
    ];
    let mut outputs = Vec::new();
    for threads in ["1", "2"] {
        let out = dir.join(format!("out{threads}"));
        let args = [
            "alpha",
            "--radius",
            "4",
            path(&a),
            path(&b),
            path(&tiles),
            "--output-dir",
            path(&out),
            "-o",
            "{stem}.geojson",
            "-o",
            "{stem}-shape.wkt",
        ];
        let result = run_with_threads(Some(threads), &args);
        assert!(result.status.success(), "{}", text(&result.stderr));
        let lines: Vec<String> = text(&result.stdout).lines().map(str::to_owned).collect();
        assert_eq!(lines.len(), 4, "{lines:?}");
        for (line, input) in lines.iter().zip(&inputs) {
            assert!(
                line.starts_with(&format!("{}: ", input.display())),
                "{lines:?}"
            );
        }
        assert!(lines[3].contains("t2.geojson, "), "{lines:?}");
        assert!(!out.join("notes.geojson").exists());
        outputs.push(out);
    }
    let alone = dir.join("alone");
    std::fs::create_dir_all(&alone).unwrap();
    for input in &inputs {
        let stem = input.file_stem().unwrap().to_str().unwrap();
        let geojson = alone.join(format!("{stem}.geojson"));
        let wkt = alone.join(format!("{stem}-shape.wkt"));
        let args = [
            "alpha",
            "--radius",
            "4",
            path(input),
            "-o",
            path(&geojson),
            "-o",
            path(&wkt),
        ];
        let result = run(&args);
        assert!(result.status.success(), "{}", text(&result.stderr));
        for file in [&geojson, &wkt] {
            let expected = std::fs::read(file).unwrap();
            assert!(expected.len() > 20, "{}", text(&expected));
            for out in &outputs {
                let name = file.file_name().unwrap();
                assert_eq!(std::fs::read(out.join(name)).unwrap(), expected, "{name:?}");
            }
        }
    }
}

#[test]
fn a_failing_input_is_reported_and_the_others_are_written() {
    let dir = scratch("fail");
    let good = dir.join("good.txt");
    let bad = dir.join("bad.txt");
    let empty = dir.join("empty.txt");
    std::fs::write(&good, blob(0.0, 40)).unwrap();
    std::fs::write(&bad, "0 0\n1 x\n").unwrap();
    std::fs::write(&empty, "").unwrap();
    let out = dir.join("out");
    let result = run(&[
        "hull",
        path(&bad),
        path(&good),
        path(&empty),
        "--output-dir",
        path(&out),
        "-o",
        "{stem}.json",
        "-o",
        "{stem}.geojson",
    ]);
    assert_eq!(result.status.code(), Some(1));
    let stderr = text(&result.stderr);
    assert!(!stderr.contains("panicked"), "{stderr}");
    let lines: Vec<&str> = stderr.lines().collect();
    assert_eq!(lines.len(), 3, "{stderr}");
    assert!(
        lines[0].starts_with(&format!("outliner: error: {}:2", bad.display())),
        "{stderr}"
    );
    assert!(
        lines[1].starts_with(&format!("outliner: error: {}", empty.display())),
        "{stderr}"
    );
    let summary = format!(
        "2 of 3 inputs failed: {}, {}",
        bad.display(),
        empty.display()
    );
    assert!(lines[2].contains(&summary), "{stderr}");
    assert_eq!(
        text(&result.stdout),
        format!(
            "{}: {}, {}\n",
            good.display(),
            out.join("good.json").display(),
            out.join("good.geojson").display()
        )
    );
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("good.json")).unwrap()).unwrap();
    assert_eq!(json["input"]["points"], 40);
    assert!(out.join("good.geojson").exists());
    // Nothing of the failed inputs, not even temporary files.
    let mut left: Vec<String> = std::fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    left.sort();
    assert_eq!(left, ["good.geojson", "good.json"]);
}

#[test]
fn names_are_checked_before_any_work() {
    let dir = scratch("names");
    let (a, b) = (dir.join("a.txt"), dir.join("a.csv"));
    std::fs::write(&a, blob(0.0, 20)).unwrap();
    std::fs::write(&b, blob(1.0, 20)).unwrap();
    let out = dir.join("out");
    let (a, b, o) = (path(&a), path(&b), path(&out));
    let failure = |args: &[&str]| {
        let result = run(args);
        assert_eq!(result.status.code(), Some(1), "{args:?}");
        text(&result.stderr)
    };
    let err = failure(&["hull", a, b, "--output-dir", o, "-o", "{stem}.json"]);
    assert!(
        err.contains("a.txt and") && err.contains("a.csv would both write"),
        "{err}"
    );
    let err = failure(&["hull", a, b, "--output-dir", o, "-o", "hull.json"]);
    assert!(err.contains("holds {stem}"), "{err}");
    let err = failure(&["hull", a, b, "-o", "{stem}.json"]);
    assert!(err.contains("need --output-dir"), "{err}");
    let err = failure(&["hull", path(&dir), "-o", "{stem}.json"]);
    assert!(err.contains("need --output-dir"), "{err}");
    let err = failure(&["hull", a, "--output-dir", o, "-o", "{stem}.json", "--json"]);
    assert!(err.contains("--json"), "{err}");
    let err = failure(&["hull", a, "-", "--output-dir", o, "-o", "{stem}.json"]);
    assert!(err.contains("standard input"), "{err}");
    let empty = dir.join("nothing");
    std::fs::create_dir_all(&empty).unwrap();
    let err = failure(&["hull", path(&empty), "--output-dir", o, "-o", "{stem}.json"]);
    assert!(err.contains("no input files in this folder"), "{err}");
    assert!(!out.exists());
    // An output that is an input is refused before anything is written.
    let err = failure(&["hull", a, "--output-dir", path(&dir), "-o", "{stem}.txt"]);
    assert!(err.contains("is the input"), "{err}");
    assert_eq!(std::fs::read_to_string(a).unwrap(), blob(0.0, 20));
}
