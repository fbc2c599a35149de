//! A 3000 × 2000 mask to polygons: outliner against OpenCV's `findContours` and
//! scikit-image's `find_contours`, in one run, interleaved.
//!
//! ```sh
//! cargo build --release
//! cargo run --release --example image_bench -- PYTHON [RUNS]
//! ```
//!
//! PYTHON is an interpreter with `opencv-python-headless`, `scikit-image` and `pillow`
//! (a venv). Each tool runs as its own process under `/usr/bin/time`, which gives its wall
//! time and peak resident memory; each also reports the milliseconds of its own library
//! calls (reading the PNG and tracing it), without the interpreter's start and imports:
//!
//! - outliner (library): `raster::decode` and `Luma::outline`, polygons with holes nested;
//! - outliner (command): `outliner alpha mask.png -o mask.geojson`, the whole command,
//!   GeoJSON written;
//! - OpenCV: `imread`, Otsu `threshold`, `findContours(RETR_CCOMP, CHAIN_APPROX_NONE)`
//!   (pixel chains, holes linked to their outer contour);
//! - scikit-image: Pillow's PNG reader, `find_contours` at the middle level (sub-pixel
//!   rings, not nested).
//!
//! The median of the runs is printed, with the ratios outliner / peer (own calls, the
//! whole process's wall time and its peak memory), the date and the machine's load.

use outliner::io::{
    budget::PointBudget,
    raster::{ImageOptions, decode},
};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

const WIDTH: u32 = 3000;
const HEIGHT: u32 = 2000;

/// The mask: a 15 × 10 grid of disks, each with two holes, and a frame of bars.
fn mask() -> image::GrayImage {
    image::GrayImage::from_fn(WIDTH, HEIGHT, |x, y| {
        let (x, y) = (f64::from(x), f64::from(y));
        let (cx, cy) = (
            (x / 200.0).floor() * 200.0 + 100.0,
            (y / 200.0).floor() * 200.0 + 100.0,
        );
        let d = (x - cx).hypot(y - cy);
        let hole_a = (x - cx + 35.0).hypot(y - cy + 20.0) < 22.0;
        let hole_b = (x - cx - 40.0).hypot(y - cy - 30.0) < 14.0;
        let bar = (x as u32 % 200 < 6) && (y as u32 % 400 < 300);
        let inside = (d < 85.0 && !hole_a && !hole_b) || bar;
        image::Luma([if inside { 255 } else { 0 }])
    })
}

/// One measured run: the tool's own milliseconds, wall seconds and peak RSS in MB.
#[derive(Clone, Copy, Default)]
struct Run {
    ms: f64,
    wall: f64,
    rss_mb: f64,
}

/// Runs `command` under `/usr/bin/time`; the tool prints its milliseconds first on
/// standard output (or nothing: the wall time is used).
fn timed(command: &mut Command) -> Run {
    let program = command.get_program().to_owned();
    let args: Vec<_> = command.get_args().map(|a| a.to_owned()).collect();
    let out = Command::new("/usr/bin/time")
        .args(["-f", "%e %M"])
        .arg(program)
        .args(args)
        .output()
        .expect("/usr/bin/time");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    let last = stderr.lines().last().unwrap_or_default();
    let mut fields = last.split_whitespace();
    let wall: f64 = fields
        .next()
        .and_then(|f| f.parse().ok())
        .unwrap_or(f64::NAN);
    let rss_kb: f64 = fields
        .next()
        .and_then(|f| f.parse().ok())
        .unwrap_or(f64::NAN);
    let ms = String::from_utf8_lossy(&out.stdout)
        .split_whitespace()
        .next()
        .and_then(|f| f.parse().ok())
        .unwrap_or(wall * 1e3);
    Run {
        ms,
        wall,
        rss_mb: rss_kb / 1024.0,
    }
}

/// The library path in this process: read, decode, trace. Prints milliseconds and rings.
fn library(path: &Path) {
    let start = Instant::now();
    let bytes = std::fs::read(path).expect("the mask");
    let budget = PointBudget::default();
    let luma = decode(&bytes, budget).expect("a PNG");
    let (polygons, _) = luma
        .outline(&ImageOptions::default(), budget)
        .expect("an outline");
    let ms = start.elapsed().as_secs_f64() * 1e3;
    let rings: usize = polygons.iter().map(|p| 1 + p.holes.len()).sum();
    println!("{ms:.3} {rings}");
}

/// The 1-, 5- and 15-minute load averages.
fn load() -> String {
    std::fs::read_to_string("/proc/loadavg")
        .map(|l| l.split_whitespace().take(3).collect::<Vec<_>>().join(" "))
        .unwrap_or_else(|_| "unknown".into())
}

/// The date and time in UTC, from `date`.
fn now() -> String {
    Command::new("date")
        .args(["-u", "+%Y-%m-%d %H:%M UTC"])
        .output()
        .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_owned())
        .unwrap_or_default()
}

fn median(mut values: Vec<f64>) -> f64 {
    values.sort_by(f64::total_cmp);
    values[values.len() / 2]
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.first().map(String::as_str) == Some("--library") {
        library(Path::new(&args[1]));
        return;
    }
    let python = args.first().cloned().unwrap_or_else(|| "python3".into());
    let runs: usize = args.get(1).and_then(|r| r.parse().ok()).unwrap_or(5);
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/image-bench");
    std::fs::create_dir_all(&dir).unwrap();
    let png = dir.join("mask.png");
    mask().save(&png).unwrap();
    let me = std::env::current_exe().unwrap();
    let cli = me
        .parent()
        .and_then(Path::parent)
        .map(|release| release.join("outliner"))
        .unwrap();
    let peers = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("examples/image_peers.py");
    let geojson = dir.join("mask.geojson");
    let names = [
        "outliner (library)",
        "outliner (command)",
        "OpenCV",
        "scikit-image",
    ];
    let mut results: Vec<Vec<Run>> = vec![Vec::new(); names.len()];
    let (started, load_before) = (now(), load());
    for _ in 0..runs {
        results[0].push(timed(Command::new(&me).arg("--library").arg(&png)));
        results[1].push(timed(
            Command::new(&cli)
                .arg("alpha")
                .arg(&png)
                .arg("-o")
                .arg(&geojson)
                .arg("--quiet"),
        ));
        results[2].push(timed(
            Command::new(&python).arg(&peers).arg("opencv").arg(&png),
        ));
        results[3].push(timed(
            Command::new(&python).arg(&peers).arg("skimage").arg(&png),
        ));
    }
    let medians: Vec<[f64; 3]> = results
        .iter()
        .map(|r| {
            [
                median(r.iter().map(|x| x.ms).collect()),
                median(r.iter().map(|x| x.wall).collect()),
                median(r.iter().map(|x| x.rss_mb).collect()),
            ]
        })
        .collect();
    println!(
        "{WIDTH} × {HEIGHT} mask, median of {runs} interleaved runs, {started}, load {load_before} before and {} after",
        load()
    );
    println!("| tool | own calls ms | process wall s | peak RSS MB |");
    println!("| --- | ---: | ---: | ---: |");
    for (name, [ms, wall, rss]) in names.iter().zip(&medians) {
        println!("| {name} | {ms:.1} | {wall:.2} | {rss:.0} |");
    }
    let ratio = |ours: usize, peer: usize, k: usize| medians[ours][k] / medians[peer][k];
    for (ours, what) in [(0, "library"), (1, "command")] {
        for (peer, name) in [(2, "OpenCV"), (3, "scikit-image")] {
            println!(
                "outliner {what} / {name}: own calls {:.2}, wall {:.2}, memory {:.2}",
                ratio(ours, peer, 0),
                ratio(ours, peer, 1),
                ratio(ours, peer, 2)
            );
        }
    }
}
