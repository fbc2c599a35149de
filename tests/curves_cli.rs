//! The curve commands through the binary: the JSON says which method ran, and the denoised
//! points of `fit` come back in the input's coordinates (longitude/latitude for geographic
//! input, not the metres the method ran in).
#![cfg(feature = "cli")]

use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::Command;

const BIN: &str = env!("CARGO_BIN_EXE_outliner");

fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("curves-cli-{name}"));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// A circle of about 1 km around 24.9°E, 60.2°N, 400 samples, each pushed off it by up to
/// 3% of the radius, as `lon lat` lines.
fn noisy_circle_lon_lat() -> (String, Vec<[f64; 2]>) {
    let mut text = String::from("lon lat\n");
    let mut points = Vec::new();
    for i in 0..400 {
        let a = i as f64 * std::f64::consts::TAU / 400.0;
        let r = 1.0 + 0.03 * ((i * 7919 % 13) as f64 / 6.0 - 1.0);
        let p = [24.9 + 0.018 * r * a.cos(), 60.2 + 0.009 * r * a.sin()];
        text.push_str(&format!("{} {}\n", p[0], p[1]));
        points.push(p);
    }
    (text, points)
}

#[test]
fn fit_denoised_points_are_in_longitude_and_latitude() {
    let dir = scratch("denoised");
    let (text, points) = noisy_circle_lon_lat();
    let input = dir.join("circle.txt");
    std::fs::write(&input, text).unwrap();
    let output = dir.join("out.json");
    let run = Command::new(BIN)
        .args(["fit", input.to_str().unwrap(), "--geographic", "-o"])
        .arg(&output)
        .output()
        .unwrap();
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let json: Value = serde_json::from_str(&std::fs::read_to_string(&output).unwrap()).unwrap();
    let denoised = json["denoised"].as_array().expect("denoised points");
    assert!(!denoised.is_empty());
    for d in denoised {
        let v = d["vertex"].as_u64().unwrap() as usize;
        let p = [
            d["point"][0].as_f64().unwrap(),
            d["point"][1].as_f64().unwrap(),
        ];
        // Within 5% of the radius (in degrees) of the sample it stands for.
        let q = points[v];
        assert!(
            ((p[0] - q[0]) / 0.018).hypot((p[1] - q[1]) / 0.009) < 0.05,
            "vertex {v}: {p:?} for {q:?}"
        );
    }
    assert_eq!(json["parameters"]["method"], "fit");
}
