//! `sample`: points from a synthetic shape, with their ground truth.

use super::SampleArgs;
use super::atomic::{Staged, check_outputs};
use super::error::CliError;
use super::targets::extension;
use outliner::io::budget::PointBudget;
use outliner::io::source::Source;
use outliner::io::{svg, text};
use outliner::render::{Scene, png};
use outliner::synth::sample::{CurveSampling, Sample, sample_curves, sample_region};
use outliner::synth::shapes::{self, Shape, ShapeKind};
use outliner::synth::svg::shape_from_svg;
use serde_json::json;
use std::io::Write;
use std::path::Path;

/// Runs `sample`.
pub fn run(args: &SampleArgs, quiet: bool) -> Result<(), CliError> {
    let stdout = std::io::stdout();
    let mut stdout = std::io::BufWriter::new(stdout.lock());
    if args.list {
        for info in shapes::catalogue() {
            let kind = match info.kind {
                ShapeKind::SmoothClosed => "smooth closed (curve or region)",
                ShapeKind::Open => "open curve",
                ShapeKind::Corners => "corners (curve or region)",
            };
            writeln!(
                stdout,
                "{:<14} {:<32} {}",
                info.name, kind, info.description
            )
            .map_err(CliError::stdout)?;
        }
        return stdout.flush().map_err(CliError::stdout);
    }
    for path in &args.output {
        output_kind(path)?;
    }
    let outputs: Vec<&Path> = args
        .output
        .iter()
        .chain(&args.truth)
        .map(|p| p.as_path())
        .collect();
    let inputs: Vec<&Path> = args.svg.iter().map(|p| p.as_path()).collect();
    check_outputs(&inputs, &outputs)?;
    let shape = shape_of(args)?;
    let sample = draw(&shape, args)?;
    let mut staged = Staged::default();
    for path in &args.output {
        write_output(&mut staged, path, &sample, args)?;
    }
    if let Some(path) = &args.truth {
        let truth = json!({
            "shape": shape.name(),
            "parameters": parameters(args),
            "points": sample.points.len(),
            "curve_of": sample.truth.curve_of,
            "curves": sample.truth.curves,
            "edges": sample.truth.edges,
            "region": sample.truth.region,
        });
        staged.write(path, |file| file.write_all(truth.to_string().as_bytes()))?;
    }
    staged.commit()?;
    if args.output.is_empty() {
        stdout
            .write_all(text::write(&sample.points).as_bytes())
            .map_err(CliError::stdout)?;
    } else if !quiet {
        let what = if args.area {
            "inside the region"
        } else {
            "on the curves"
        };
        writeln!(
            stdout,
            "sample: {} points {what} of {}",
            sample.points.len(),
            shape.name()
        )
        .map_err(CliError::stdout)?;
    }
    stdout.flush().map_err(CliError::stdout)
}

/// The catalogue shape named, or the curves of `--svg FILE`.
fn shape_of(args: &SampleArgs) -> Result<Shape, CliError> {
    if let Some(path) = &args.svg {
        let shown = path.display().to_string();
        // Bounded like every input: `--svg /dev/zero` is an error, not all the memory.
        let bytes = Source::open(path, PointBudget::default())?.into_bytes()?;
        let text = String::from_utf8(bytes).map_err(|_| CliError::Svg {
            path: shown.clone(),
            error: outliner::synth::svg::SvgError::Xml("not UTF-8 text".into()),
        })?;
        return shape_from_svg(&shown, &text).map_err(|error| CliError::Svg { path: shown, error });
    }
    let Some(name) = &args.shape else {
        return Err(CliError::Usage(
            "sample: name a shape (see `outliner sample --list`) or give --svg FILE".into(),
        ));
    };
    shapes::shape(name).ok_or_else(|| {
        CliError::Usage(format!(
            "sample: no shape called {name:?} (see `outliner sample --list`)"
        ))
    })
}

fn draw(shape: &Shape, args: &SampleArgs) -> Result<Sample, CliError> {
    if args.area {
        let n = args.count.unwrap_or(DEFAULT_COUNT);
        return Ok(sample_region(shape, n, args.seed)?);
    }
    let sampling = match (args.eps, args.density_ratio) {
        (Some(eps), _) => CurveSampling::epsilon(eps),
        (None, Some(ratio)) => CurveSampling::varying(args.count.unwrap_or(DEFAULT_COUNT), ratio),
        (None, None) => CurveSampling::count(args.count.unwrap_or(DEFAULT_COUNT)),
    };
    Ok(sample_curves(
        shape,
        &sampling
            .noise(args.noise)
            .outliers(args.outliers)
            .seed(args.seed),
    )?)
}

/// Points drawn when neither `-n` nor `--eps` is given.
const DEFAULT_COUNT: usize = 500;

fn parameters(args: &SampleArgs) -> serde_json::Value {
    json!({
        "n": args.count, "eps": args.eps, "density_ratio": args.density_ratio, "area": args.area,
        "noise": args.noise, "outliers": args.outliers, "seed": args.seed,
    })
}

/// Whether an output is points or a picture, by its extension.
#[derive(PartialEq)]
enum OutputKind {
    Points,
    Png,
    Svg,
}

fn output_kind(path: &Path) -> Result<OutputKind, CliError> {
    match extension(path).as_str() {
        "txt" | "csv" | "xyz" | "pts" | "p2d" => Ok(OutputKind::Points),
        "png" => Ok(OutputKind::Png),
        "svg" => Ok(OutputKind::Svg),
        _ => Err(CliError::Usage(format!(
            "{}: sample writes points (.txt .csv .xyz .pts .p2d) and pictures (.png .svg); the truth goes to --truth FILE.json",
            path.display()
        ))),
    }
}

fn write_output(
    staged: &mut Staged,
    path: &Path,
    sample: &Sample,
    args: &SampleArgs,
) -> Result<(), CliError> {
    let kind = output_kind(path)?;
    let bytes = if kind == OutputKind::Points {
        text::write(&sample.points).into_bytes()
    } else {
        let scene = Scene::truth(&sample.points, &sample.truth);
        let (w, h) = scene.image_size(args.width, args.height);
        if kind == OutputKind::Png {
            png::encode(&scene, w, h).map_err(|error| CliError::Render {
                path: path.display().to_string(),
                error,
            })?
        } else {
            svg::to_string(&scene, w, h).into_bytes()
        }
    };
    staged.write(path, |file| file.write_all(&bytes))
}
