//! The one pipeline of every command that reads points: read, project (longitude/latitude
//! to local metres), solve (triangulating on demand), project back, write.
//!
//! A method (`delaunay`, `alpha`, `crust`, …) is a value holding its parsed parameters
//! that implements [`Method`]: it gets the triangulation of the input and returns a
//! [`Solution`]. Everything around the solve step (reading, the options of the input
//! formats, the output files, `--json`, the summary line, and what later wraps every
//! command) lives here, once.

use super::RunArgs;
use super::atomic::check_outputs;
use super::error::CliError;
use super::geographic::{Projected, is_geographic};
use super::geometry::{Geometry, round_point, rounded_output};
use super::progress;
use super::read::{input_name, read_input};
use super::report::format_ms;
use super::targets::{Delivery, Target, check_geometry_targets, deliver, targets};
use outliner::delaunay::{Triangulation, TriangulationError};
use outliner::geometry::{Point, PointError};
use outliner::io::input::InputPoints;
use outliner::io::json::Output;
use outliner::io::raster::PixelMode;
use outliner::render::Scene;
use std::cell::OnceCell;
use std::path::Path;
use std::time::Instant;

/// A reconstruction method as the pipeline runs it: its name and its solve step.
pub trait Method: Sync {
    /// The command's name, as in the JSON `command` key and the summary line.
    fn name(&self) -> &'static str;

    /// Whether the result has polygons or curves, so that .geojson and .wkt can be
    /// written (checked before any input is read).
    fn has_geometry(&self) -> bool;

    /// The method's work on the input (`job.triangulation()` triangulates it once, on
    /// first use): the JSON result, the geometry, the picture and the summary, each as
    /// far as `job.want` asks.
    fn solve(&self, job: &Job<'_>) -> Result<Solution, CliError>;

    /// The points an image input gives unless `--pixels` says otherwise: its outline's
    /// vertices (crust and NN-crust take the blobs of a drawing instead).
    fn image_pixels(&self) -> PixelMode {
        PixelMode::Outline
    }
}

/// What a solve step is asked for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Want {
    /// The JSON result (for `--json`, .json, .csv, .obj and the summary line).
    pub output: bool,
    /// Whether the JSON result is wanted whole (`--json`, .json, .csv, .obj): when only
    /// the summary line reads it, a method may leave out the lists the line just counts
    /// (the triangles and edges of a triangulation: about 100 bytes per point).
    pub lists: bool,
    /// The picture (for .png and .svg).
    pub picture: bool,
    /// The polygons and curves in coordinates (for .geojson and .wkt).
    pub geometry: bool,
}

/// One solve step's input and what is asked of it.
pub struct Job<'a> {
    /// The input as error messages name it (a path, or `<stdin>`).
    pub input: &'a str,
    /// Which parts of the [`Solution`] are needed; the others may be left empty.
    pub want: Want,
    /// The points read, in the coordinates the method works in, with their origins.
    pub points: &'a InputPoints,
    /// Whether the input is longitude/latitude, projected to local metres for the method
    /// (so that parameters in the input's coordinates do not apply as they are).
    pub geographic: bool,
    /// The triangulation of `points` and its milliseconds, once made.
    triangulation: OnceCell<(Triangulation, f64)>,
}

impl<'a> Job<'a> {
    /// A job on read points.
    pub fn new(input: &'a str, want: Want, points: &'a InputPoints) -> Job<'a> {
        Job {
            input,
            want,
            points,
            geographic: false,
            triangulation: OnceCell::new(),
        }
    }

    /// The Delaunay triangulation of the points, made on the first call; a rejected
    /// coordinate is reported with its origin (the line, the JSON location, the vertex).
    pub fn triangulation(&self) -> Result<&Triangulation, CliError> {
        if let Some((t, _)) = self.triangulation.get() {
            return Ok(t);
        }
        let made = triangulate(self.input, self.points)?;
        Ok(&self.triangulation.get_or_init(|| made).0)
    }

    /// The milliseconds the triangulation took, if it was made.
    fn triangulation_ms(&self) -> Option<f64> {
        self.triangulation.get().map(|&(_, ms)| ms)
    }
}

/// What a method returns. The pipeline adds the triangulation's time (when the method
/// used it) to `output` and `times`, and ends `summary` with the total time.
#[derive(Debug, Default)]
pub struct Solution {
    /// The JSON result without times (`Output::new(name, t)` and the method's keys);
    /// `Output::default()` when `want.output` is off.
    pub output: Output,
    /// The method's steps and their milliseconds, in order (`("alpha", 1.2)`); they go
    /// to the JSON's `stats.time_ms` and into the total of the summary.
    pub times: Vec<(&'static str, f64)>,
    /// The picture; `Scene::new()` when `want.picture` is off.
    pub picture: Scene,
    /// Polygons, curves and properties in the triangulation's coordinates; `None` when
    /// the method has none or `want.geometry` is off.
    pub geometry: Option<Geometry>,
    /// The summary line without the time at its end, starting with the command's name
    /// (`"alpha: 120 points (120 unique), …"`).
    pub summary: String,
}

/// Milliseconds since `clock`.
pub fn ms(clock: Instant) -> f64 {
    clock.elapsed().as_secs_f64() * 1e3
}

/// Runs a method on the input of `args` and writes what `args` asks for: longitude/latitude
/// input is projected to local metres for the solve step and its results projected back.
pub fn run(method: &dyn Method, args: &RunArgs, quiet: bool) -> Result<(), CliError> {
    let targets = targets(&args.output, args.output_format, args.json)?;
    check_geometry_targets(method.name(), &targets, method.has_geometry())?;
    let outputs: Vec<&Path> = targets.iter().map(Target::path).collect();
    check_outputs(&[args.input.as_path()], &outputs)?;
    let (mut read, format) = read_input(args, method.image_pixels())?;
    let input = input_name(args);
    let projected = if is_geographic(args, format, &read) {
        Some(Projected::new(&input, &mut read)?)
    } else {
        None
    };
    let summarize = !args.json && targets.is_empty() && !quiet;
    let want = Want {
        output: args.json || summarize || targets.iter().any(Target::is_from_output),
        lists: args.json || targets.iter().any(Target::is_from_output),
        picture: targets.iter().any(Target::is_picture),
        geometry: targets.iter().any(Target::is_geometry),
    };
    let mut job = Job::new(&input, want, &read);
    job.geographic = projected.is_some();
    let mut solution = method.solve(&job)?;
    let delaunay = job.triangulation_ms().map(|ms| ("delaunay", ms));
    let mut out = solution.output;
    let mut total = 0.0;
    for &(step, ms) in delaunay.iter().chain(&solution.times) {
        out = out.with_time(step, ms);
        total += ms;
    }
    let mut summary = solution.summary;
    if let Some(tolerance) = args.simplify {
        // In the solve step's coordinates: metres for longitude/latitude input.
        solution.geometry = solution
            .geometry
            .map(|g| g.simplified(tolerance))
            .transpose()?;
    }
    if let Some(projected) = &projected {
        out = projected.output_back(out);
        solution.geometry = solution.geometry.map(|g| projected.geometry_back(g));
        summary = format!("{summary}, {}", projected.summary());
    }
    if let Some(geometry) = &mut solution.geometry {
        // Longitude/latitude input is written back in its own CRS, WGS 84 unless it names one.
        geometry.crs = match (&read.crs, projected.is_some()) {
            (None, true) => Some(outliner::io::crs::Crs::Epsg(4326)),
            (crs, _) => crs.clone(),
        };
    }
    let mut points: &[Point] = projected.as_ref().map_or(&read.points, |p| p.original());
    let rounded;
    if let Some(digits) = args.precision {
        solution.geometry = solution.geometry.map(|g| g.rounded(digits));
        out = rounded_output(out, digits);
        rounded = points
            .iter()
            .map(|&p| round_point(p, digits))
            .collect::<Vec<_>>();
        points = &rounded;
    }
    let geometries: Vec<Geometry> = solution.geometry.into_iter().collect();
    let delivery = Delivery {
        out: &out,
        points,
        picture: &solution.picture,
        geometries: &geometries,
    };
    let summary = summarize.then(|| format!("{summary}, {}", format_ms(total)));
    deliver(&targets, &delivery, args, summary)
}

/// Triangulates read points, with its time in milliseconds.
fn triangulate(input: &str, read: &InputPoints) -> Result<(Triangulation, f64), CliError> {
    let _stage = progress::stage(format!("triangulating {} points", read.points.len()));
    let start = Instant::now();
    let triangulation = Triangulation::new(&read.points).map_err(|error| {
        let index = match &error {
            TriangulationError::Point(PointError::NotFinite { index, .. }) => Some(*index),
            _ => None,
        };
        CliError::Points {
            input: input.to_owned(),
            origin: index.and_then(|i| read.origin(i)),
            error,
        }
    })?;
    Ok((triangulation, ms(start)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_triangulation_is_made_once_and_only_when_asked() {
        let read = InputPoints::new(vec![[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]]);
        let want = Want {
            output: true,
            lists: true,
            picture: false,
            geometry: false,
        };
        let job = Job::new("points.txt", want, &read);
        assert!(job.triangulation_ms().is_none());
        let first: *const Triangulation = job.triangulation().unwrap();
        let second: *const Triangulation = job.triangulation().unwrap();
        assert_eq!(first, second);
        assert!(job.triangulation_ms().is_some());
    }

    #[test]
    fn a_rejected_coordinate_names_the_input() {
        let read = InputPoints::new(vec![[0.0, 0.0], [f64::NAN, 0.0], [0.0, 1.0]]);
        let want = Want {
            output: false,
            lists: false,
            picture: false,
            geometry: false,
        };
        let job = Job::new("points.txt", want, &read);
        let error = job.triangulation().unwrap_err().to_string();
        assert!(error.starts_with("points.txt"), "{error}");
        assert!(job.triangulation_ms().is_none());
    }
}
