//! `crust` and `nn-crust`: curve reconstruction, written as edges and ordered curves.

use super::RunArgs;
use super::error::CliError;
use super::geometry::Geometry;
use super::pipeline::{Job, Method, Solution, ms};
use super::report::plural;
use clap::Args;
use outliner::delaunay::{Triangulation, VertexId};
use outliner::geometry::nesting::nest;
use outliner::io::geojson::CoordinateCurve;
use outliner::io::json::Output;
use outliner::io::raster::PixelMode;
use outliner::reconstruct::crust::{CrustError, CurveReconstruction, crust};
use outliner::reconstruct::nn_crust::{NeighbourOptions, nn_crust_with};
use outliner::render::{CurveOverlays, Scene};
use std::time::Instant;

/// Options of `crust` and `nn-crust`.
#[derive(Debug, Args)]
pub struct CurveArgs {
    /// In .png and .svg output, draw the Voronoi diagram of the points under the curves
    /// (cell boundaries, and the Voronoi vertices the crust adds).
    #[arg(long)]
    pub show_voronoi: bool,

    /// In .png and .svg output, draw the Delaunay edges under the curves.
    #[arg(long)]
    pub show_delaunay: bool,

    #[command(flatten)]
    pub run: RunArgs,
}

/// Options of `nn-crust`.
#[derive(Debug, Args)]
pub struct NnCrustArgs {
    #[command(flatten)]
    pub ends: super::curve::OpenEndsArgs,

    #[command(flatten)]
    pub curve: CurveArgs,
}

/// Which curve reconstruction.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CurveMethod {
    /// Amenta–Bern–Eppstein: Delaunay edges of the samples plus their Voronoi vertices.
    Crust,
    /// Dey–Kumar: nearest-neighbour and half-neighbour edges.
    NnCrust,
}

/// A curve reconstruction with its drawing options.
pub struct Curves<'a> {
    /// The reconstruction.
    pub method: CurveMethod,
    /// Its drawing options.
    pub args: &'a CurveArgs,
    /// NN-crust's options (the crust has none).
    pub options: NeighbourOptions,
}

impl Method for Curves<'_> {
    fn name(&self) -> &'static str {
        match self.method {
            CurveMethod::Crust => "crust",
            CurveMethod::NnCrust => "nn-crust",
        }
    }

    fn image_pixels(&self) -> PixelMode {
        PixelMode::Blobs
    }

    fn solve(&self, job: &Job<'_>) -> Result<Solution, CliError> {
        let t = job.triangulation()?;
        let clock = Instant::now();
        let result = match self.method {
            CurveMethod::Crust => {
                crust(t).map_err(|e: CrustError| CliError::Usage(format!("{}: {e}", job.input)))?
            }
            CurveMethod::NnCrust => nn_crust_with(t, &self.options),
        };
        let times = vec![(self.name(), ms(clock))];
        let mut out = output(self.name(), t, &result);
        if self.options.open_ends {
            out = out.with_parameter("open_ends", true);
        }
        let picture = if job.want.picture {
            let overlays = CurveOverlays::default()
                .with_voronoi(self.args.show_voronoi)
                .with_delaunay(self.args.show_delaunay);
            Scene::curves(t, &result.curves, overlays)
        } else {
            Scene::new()
        };
        Ok(Solution {
            summary: summary(self.name(), &out, &result),
            simplified: false,
            output: out,
            times,
            picture,
            geometry: job.want.geometry.then(|| geometry(self.name(), t, &result)),
        })
    }
}

/// The JSON result: edges, curves, components, branch vertices, timings.
pub(super) fn output(name: &str, t: &Triangulation, result: &CurveReconstruction) -> Output {
    let mut out = Output::new(name, t)
        .with_edge_list(&result.edges)
        .with_curves(&result.curves);
    out.stats.components = Some(result.components());
    out
}

fn points_of(t: &Triangulation, vertices: &[VertexId]) -> Vec<[f64; 2]> {
    vertices.iter().map(|&v| t.point(v)).collect()
}

/// The curves in coordinates: the closed ones nested by containment into polygons
/// (exteriors counter-clockwise, holes clockwise), the open ones as curves; the method and
/// counts as properties.
pub(super) fn geometry(name: &str, t: &Triangulation, result: &CurveReconstruction) -> Geometry {
    let mut properties = serde_json::Map::new();
    properties.insert("method".into(), name.into());
    properties.insert("components".into(), result.components().into());
    properties.insert(
        "branch_vertices".into(),
        result.curves.branch_vertices.len().into(),
    );
    let (closed, open): (Vec<_>, Vec<_>) = result.curves.curves.iter().partition(|c| c.closed);
    let rings: Vec<Vec<[f64; 2]>> = closed.iter().map(|c| points_of(t, &c.vertices)).collect();
    let curves = open
        .iter()
        .map(|c| CoordinateCurve {
            closed: false,
            points: points_of(t, &c.vertices),
        })
        .collect();
    Geometry {
        polygons: nest(&rings),
        curves,
        properties,
        ..Geometry::default()
    }
}

/// The summary line, without the time.
pub(super) fn summary(name: &str, out: &Output, result: &CurveReconstruction) -> String {
    let input = &out.input;
    let closed = result.curves.curves.iter().filter(|c| c.closed).count();
    let open = result.curves.curves.len() - closed;
    format!(
        "{name}: {} ({} unique), {}, {} ({closed} closed, {open} open), {}",
        plural(input.points, "point", "points"),
        input.unique,
        plural(result.edges.len(), "edge", "edges"),
        plural(result.curves.curves.len(), "curve", "curves"),
        plural(
            result.curves.branch_vertices.len(),
            "branch vertex",
            "branch vertices"
        ),
    )
}
