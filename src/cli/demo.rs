//! `demo`: every method on the bundled data sets. Each run is an ordinary command line
//! (the one printed beside its result), so the demo shows exactly what the commands do.
//!
//! The data sets are compiled into the binary and written to `DIR/data/` first, so the
//! demo runs from any directory and the inputs lie next to the results.

use super::atomic::{Staged, check_outputs};
use super::error::CliError;
use super::{Cli, DemoArgs, execute};
use clap::Parser;
use serde_json::Value;
use std::io::Write;
use std::path::Path;

/// The bundled data sets (see `data/README.md`).
const DATA: [(&str, &[u8]); 8] = [
    ("footprint.txt", include_bytes!("../../data/footprint.txt")),
    ("scatter.txt", include_bytes!("../../data/scatter.txt")),
    ("curve.txt", include_bytes!("../../data/curve.txt")),
    ("mask.png", include_bytes!("../../data/mask.png")),
    ("dots.png", include_bytes!("../../data/dots.png")),
    ("building.obj", include_bytes!("../../data/building.obj")),
    ("tower.gltf", include_bytes!("../../data/tower.gltf")),
    ("tower.glb", include_bytes!("../../data/tower.glb")),
];

/// One run: the results' file stem, the input, the command and its options, and whether
/// it produces polygons or curves (written as GeoJSON too).
struct Run {
    stem: &'static str,
    input: &'static str,
    command: &'static [&'static str],
    geometry: bool,
}

const RUNS: &[Run] = &[
    Run {
        stem: "footprint.delaunay",
        input: "footprint.txt",
        command: &["delaunay"],
        geometry: false,
    },
    Run {
        stem: "footprint.voronoi",
        input: "footprint.txt",
        command: &["voronoi"],
        geometry: false,
    },
    Run {
        stem: "footprint.alpha",
        input: "footprint.txt",
        command: &["alpha", "--optimal", "--hole-threshold", "30"],
        geometry: true,
    },
    Run {
        stem: "footprint.chi",
        input: "footprint.txt",
        command: &["chi", "--grid-factor", "4", "--allow-holes"],
        geometry: true,
    },
    Run {
        stem: "scatter.hull",
        input: "scatter.txt",
        command: &["hull"],
        geometry: true,
    },
    Run {
        stem: "scatter.alpha",
        input: "scatter.txt",
        command: &["alpha", "--radius", "4"],
        geometry: true,
    },
    Run {
        stem: "curve.crust",
        input: "curve.txt",
        command: &["crust"],
        geometry: true,
    },
    Run {
        stem: "curve.nn-crust",
        input: "curve.txt",
        command: &["nn-crust", "--show-delaunay"],
        geometry: true,
    },
    Run {
        stem: "mask.alpha",
        input: "mask.png",
        command: &["alpha", "--optimal"],
        geometry: true,
    },
    Run {
        stem: "dots.crust",
        input: "dots.png",
        command: &["crust", "--invert", "--pixels", "blobs", "--show-voronoi"],
        geometry: true,
    },
    Run {
        stem: "building.slice",
        input: "building.obj",
        command: &["nn-crust", "--slice", "y=5"],
        geometry: true,
    },
    Run {
        stem: "tower.slice",
        input: "tower.gltf",
        command: &["crust", "--slice", "y=6"],
        geometry: true,
    },
];

/// Runs the demo.
pub fn run(args: &DemoArgs, quiet: bool) -> Result<(), CliError> {
    let dir = &args.output_dir;
    let data = dir.join("data");
    std::fs::create_dir_all(&data).map_err(|error| write_error(&data, error))?;
    // Every file the demo writes is checked before any is written, and the data sets are
    // staged and renamed together (each run's results are staged by the run itself).
    let inputs: Vec<_> = DATA.iter().map(|(name, _)| data.join(name)).collect();
    let results: Vec<Vec<_>> = RUNS.iter().map(|run| outputs_of(dir, run)).collect();
    let every: Vec<&Path> = inputs
        .iter()
        .chain(results.iter().flatten())
        .map(|p| p.as_path())
        .collect();
    check_outputs(&[], &every)?;
    let mut staged = Staged::default();
    for ((_, bytes), path) in DATA.iter().zip(&inputs) {
        staged.write(path, |w| w.write_all(bytes))?;
    }
    staged.commit()?;
    let stdout = std::io::stdout();
    let mut stdout = stdout.lock();
    for (run, outputs) in RUNS.iter().zip(&results) {
        let input = data.join(run.input);
        let json = &outputs[1];
        let mut argv: Vec<String> = vec!["outliner".into(), "--quiet".into()];
        argv.extend(run.command.iter().map(|s| s.to_string()));
        argv.push(input.display().to_string());
        for output in outputs {
            argv.extend(["-o".to_string(), output.display().to_string()]);
        }
        let cli = Cli::try_parse_from(&argv).map_err(|e| CliError::Usage(format!("demo: {e}")))?;
        execute(&cli)?;
        if !quiet {
            let shown: Vec<String> = outputs.iter().map(|p| p.display().to_string()).collect();
            let shell = format!("outliner {} data/{}", run.command.join(" "), run.input);
            writeln!(
                stdout,
                "{}\n    {}  [{shell}]",
                shown.join(", "),
                summary(json)?
            )
            .map_err(CliError::stdout)?;
        }
    }
    Ok(())
}

/// The files `run` writes in `dir`: its picture, its JSON, and its GeoJSON when it has
/// polygons or curves.
fn outputs_of(dir: &Path, run: &Run) -> Vec<std::path::PathBuf> {
    let mut outputs = vec![
        dir.join(format!("{}.png", run.stem)),
        dir.join(format!("{}.json", run.stem)),
    ];
    if run.geometry {
        outputs.push(dir.join(format!("{}.geojson", run.stem)));
    }
    outputs
}

/// A line on a result, read back from its JSON.
fn summary(json: &Path) -> Result<String, CliError> {
    let text = std::fs::read_to_string(json).map_err(|error| CliError::ReadFile {
        path: json.display().to_string(),
        error,
    })?;
    let v: Value = serde_json::from_str(&text)
        .map_err(|e| CliError::Usage(format!("{}: {e}", json.display())))?;
    let count = |key: &str| v[key].as_array().map(Vec::len);
    let mut parts = vec![format!("{} points", v["input"]["points"])];
    if let Some(radius) = v["parameters"]["radius"].as_f64() {
        parts.push(format!("radius {radius:.4}"));
    }
    if let (Some(triangles), None) = (count("triangles"), count("polygons")) {
        parts.push(format!("{triangles} triangles"));
    }
    if let Some(polygons) = v["polygons"].as_array() {
        let holes: usize = polygons
            .iter()
            .filter_map(|p| p["holes"].as_array())
            .map(Vec::len)
            .sum();
        parts.push(format!(
            "{} polygon(s) with {holes} hole(s)",
            polygons.len()
        ));
        if let Some(area) = v["stats"]["area"].as_f64() {
            parts.push(format!("area {area:.5}"));
        }
    }
    if let Some(curves) = v["curves"].as_array() {
        let closed = curves.iter().filter(|c| c["closed"] == true).count();
        parts.push(format!("{} curve(s), {closed} closed", curves.len()));
    }
    let ms: f64 = v["stats"]["time_ms"]
        .as_object()
        .map_or(0.0, |t| t.values().filter_map(Value::as_f64).sum());
    Ok(format!(
        "{}: {}, {ms:.1} ms",
        v["command"].as_str().unwrap_or("?"),
        parts.join(", ")
    ))
}

fn write_error(path: &Path, error: std::io::Error) -> CliError {
    CliError::Write {
        path: path.display().to_string(),
        error,
    }
}
