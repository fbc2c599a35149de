//! A LAS tile against the same points as text: the time to read each, the time of
//! per-class α-shapes from each (read + split by class + one α-shape per class), and the
//! peak memory of each, so that the format is seen not to be the bottleneck.
//!
//! ```text
//! cargo run --release --example las_vs_text --features gis -- [POINTS] [ROUNDS] [DIR]
//! ```
//!
//! The points (default 10⁶) are a jittered grid of footprints in five classes. The LAS
//! file (millimetre scale, point format 6) and a CSV with the header `x,y,classification`
//! hold the same points exactly (the CSV is written from the LAS file's coordinates).
//! They go to DIR and are kept there (default: a temporary folder, removed at the end), so
//! that the command line can be timed on them too. Each round reads and solves both,
//! interleaved; then the medians and their ratios. Peak memory (the resident set's high
//! water mark) is measured in a child process per format and task, since a process's peak
//! only grows.

use outliner::delaunay::Triangulation;
use outliner::geometry::Point;
use outliner::io::attributes::Values;
use outliner::io::input::{self, InputOptions, InputPoints};
use outliner::io::las_read;
use outliner::reconstruct::alpha::{AlphaFiltration, AlphaOptions, Radius};
use rand::{RngExt, SeedableRng};
use std::path::{Path, PathBuf};
use std::time::Instant;

const CLASSES: u8 = 5;
const FIELD: &str = "classification";

type Error = Box<dyn std::error::Error>;

fn main() -> Result<(), Error> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if let [flag, task, file] = args.as_slice()
        && flag == "--child"
    {
        return child(task, Path::new(file));
    }
    let n: usize = args.first().map_or(Ok(1_000_000), |s| s.parse())?;
    let rounds: usize = args.get(1).map_or(Ok(5), |s| s.parse())?;
    let (dir, keep) = match args.get(2) {
        Some(dir) => (PathBuf::from(dir), true),
        None => (
            std::env::temp_dir().join(format!("outliner-las-vs-text-{}", std::process::id())),
            false,
        ),
    };
    std::fs::create_dir_all(&dir)?;
    let (las, csv) = write_files(&dir, n)?;
    let sizes = [&las, &csv].map(|p| std::fs::metadata(p).map_or(0, |m| m.len()));
    println!(
        "{n} points, {CLASSES} classes: {} ({:.1} MB), {} ({:.1} MB)",
        las.display(),
        sizes[0] as f64 / 1e6,
        csv.display(),
        sizes[1] as f64 / 1e6
    );
    let mut times = [[Vec::new(), Vec::new()], [Vec::new(), Vec::new()]];
    for round in 0..rounds {
        let mut line = format!("round {round}:");
        for (k, file) in [&las, &csv].into_iter().enumerate() {
            let start = Instant::now();
            let read = read(file)?;
            let read_ms = ms(start);
            drop(read);
            let start = Instant::now();
            let triangles = shapes(file)?;
            let shapes_ms = ms(start);
            times[0][k].push(read_ms);
            times[1][k].push(shapes_ms);
            let name = ["LAS", "text"][k];
            line += &format!(
                " {name} read {read_ms:.0} ms, α-shapes {shapes_ms:.0} ms ({triangles} triangles);"
            );
        }
        println!("{line}");
    }
    let median = |v: &mut Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    for (task, [las_ms, text_ms]) in ["read", "per-class α-shapes"].iter().zip(&mut times) {
        let (l, t) = (median(las_ms), median(text_ms));
        println!(
            "{task}: LAS {:.0} ns/point, text {:.0} ns/point, LAS/text {:.2}",
            l * 1e6 / n as f64,
            t * 1e6 / n as f64,
            l / t
        );
    }
    let me = std::env::current_exe()?;
    for task in ["read", "shapes"] {
        let mut line = format!("peak resident memory, {task}:");
        for (name, file) in [("LAS", &las), ("text", &csv)] {
            let out = std::process::Command::new(&me)
                .args(["--child", task])
                .arg(file)
                .output()?;
            if !out.status.success() {
                return Err(String::from_utf8_lossy(&out.stderr).into_owned().into());
            }
            let kb: f64 = String::from_utf8(out.stdout)?.trim().parse()?;
            line += &format!(
                " {name} {:.1} MB ({:.0} B/point);",
                kb / 1e3,
                kb * 1e3 / n as f64
            );
        }
        println!("{line}");
    }
    if !keep {
        std::fs::remove_dir_all(&dir)?;
    }
    Ok(())
}

/// Milliseconds since `start`.
fn ms(start: Instant) -> f64 {
    start.elapsed().as_secs_f64() * 1e3
}

/// The child process: does `task` on `file` and prints its peak resident set in kB.
fn child(task: &str, file: &Path) -> Result<(), Error> {
    match task {
        "read" => drop(read(file)?),
        "shapes" => drop(shapes(file)?),
        other => return Err(format!("unknown task {other}").into()),
    }
    let status = std::fs::read_to_string("/proc/self/status")?;
    let peak = status
        .lines()
        .find_map(|l| l.strip_prefix("VmHWM:"))
        .ok_or("no VmHWM in /proc/self/status")?;
    println!("{}", peak.trim().trim_end_matches("kB").trim());
    Ok(())
}

/// The tile as LAS and as CSV, the same points exactly.
fn write_files(dir: &Path, n: usize) -> Result<(PathBuf, PathBuf), Error> {
    let mut rng = rand::rngs::StdRng::seed_from_u64(7);
    let side = (n as f64).sqrt().ceil() as usize;
    let points: Vec<(Point, u8)> = (0..n)
        .map(|i| {
            let (gx, gy) = ((i % side) as f64, (i / side) as f64);
            let p = [
                gx + rng.random_range(-0.4..0.4),
                gy + rng.random_range(-0.4..0.4),
            ];
            let class = ((gx / side as f64 * f64::from(CLASSES)) as u8).min(CLASSES - 1) + 2;
            (p, class)
        })
        .collect();
    let las = dir.join("tile.las");
    std::fs::write(&las, las_read::write(&points, None)?)?;
    // The CSV from the coordinates the LAS file holds (read back from it): `{}` writes
    // the shortest text that parses back to the same double.
    let from_las = read(&las)?;
    let mut text = format!("x,y,{FIELD}\n");
    for (p, class) in from_las.points.iter().zip(classes(&from_las)?) {
        text.push_str(&format!("{},{},{class}\n", p[0], p[1]));
    }
    let csv = dir.join("tile.csv");
    std::fs::write(&csv, text)?;
    Ok((las, csv))
}

/// Reads a file with its classification kept (LAS has it; the CSV's column is asked for).
fn read(file: &Path) -> Result<InputPoints, Error> {
    let mut options = InputOptions::default();
    if file.extension().is_some_and(|e| e == "csv") {
        options.columns.keep = vec![FIELD.into()];
    }
    Ok(input::read_path(file, &options)?)
}

/// Each point's class, from the attribute table.
fn classes(read: &InputPoints) -> Result<&[i64], Error> {
    match &read.attributes.field(FIELD).map(|f| &f.values) {
        Some(Values::Integer(classes)) => Ok(classes),
        _ => Err(format!("{FIELD} is not an integer column").into()),
    }
}

/// Reads `file`, splits it by class and makes one α-shape (radius 2) per class: the
/// number of triangles of all shapes.
fn shapes(file: &Path) -> Result<usize, Error> {
    let read = read(file)?;
    let mut groups: Vec<Vec<Point>> = vec![Vec::new(); 256];
    for (&p, &c) in read.points.iter().zip(classes(&read)?) {
        groups[c.clamp(0, 255) as usize].push(p);
    }
    drop(read);
    let radius = Radius::new(2.0)?;
    let mut triangles = 0;
    for group in groups.iter().filter(|g| !g.is_empty()) {
        let t = Triangulation::new(group)?;
        let f = AlphaFiltration::new(&t);
        triangles += f.shape(radius, &AlphaOptions::default())?.triangles.len();
    }
    Ok(triangles)
}
