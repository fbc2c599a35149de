//! `curve` (the automatic choice, or any curve method by `--method`), `hnn-crust`,
//! `strokes` and `fit`: curves from real samples, written like `crust`'s with the method
//! that ran, why, and the points left out.

use super::RunArgs;
use super::crust::{geometry, output, summary};
use super::error::CliError;
use super::pipeline::{Job, Method as PipelineMethod, Solution, ms};
use clap::Args;
use outliner::io::json::{Denoised, LeftOut};
use outliner::reconstruct::curve::{Method, reconstruct_with};
use outliner::reconstruct::nn_crust::NeighbourOptions;
use outliner::render::{CurveOverlays, Scene};
use std::time::Instant;

/// Options of `curve`.
#[derive(Debug, Args)]
pub struct CurveCommandArgs {
    /// The method: auto (measure the input and choose), crust, nn-crust, hnn-crust,
    /// strokes (open curves, corners, T-junctions) or fit (noisy samples, thick bands).
    #[arg(long, default_value = "auto", value_parser = parse_method)]
    pub method: Method,

    /// In .png and .svg output, draw the Delaunay edges under the curves.
    #[arg(long)]
    pub show_delaunay: bool,

    #[command(flatten)]
    pub ends: OpenEndsArgs,

    #[command(flatten)]
    pub run: RunArgs,
}

/// The stroke-end option of `nn-crust`, `hnn-crust` and `curve --method nn-crust|hnn-crust`.
#[derive(Debug, Args)]
pub struct OpenEndsArgs {
    /// Keep the ends of open strokes open (nn-crust, hnn-crust; a rule of outliner's own,
    /// off by default, where the published methods add an edge from a stroke end to
    /// whatever lies beyond it): nn-crust keeps a half-neighbour edge only where its far
    /// end chose it too (or has room for it) and it does not jump a gap 2.5 times the
    /// nearest-neighbour edges at both its ends, then joins facing ends and T-junctions;
    /// hnn-crust refuses a half-neighbour edge 2.5 times longer than the edges at both
    /// its ends.
    #[arg(long)]
    pub open_ends: bool,
}

impl OpenEndsArgs {
    /// The library's options.
    pub fn options(&self) -> NeighbourOptions {
        NeighbourOptions::default().with_open_ends(self.open_ends)
    }
}

/// Options of `hnn-crust`.
#[derive(Debug, Args)]
pub struct HnnCrustArgs {
    #[command(flatten)]
    pub ends: OpenEndsArgs,

    #[command(flatten)]
    pub named: NamedCurveArgs,
}

/// Options of `strokes` and `fit`.
#[derive(Debug, Args)]
pub struct NamedCurveArgs {
    /// In .png and .svg output, draw the Delaunay edges under the curves.
    #[arg(long)]
    pub show_delaunay: bool,

    #[command(flatten)]
    pub run: RunArgs,
}

fn parse_method(name: &str) -> Result<Method, String> {
    Method::from_name(name).ok_or_else(|| {
        let names: Vec<&str> = Method::ALL.iter().map(|m| m.name()).collect();
        format!("unknown method {name:?}: one of {}", names.join(", "))
    })
}

/// A curve method as a pipeline step.
pub struct CurveCommand {
    /// The command's name (`curve`, `hnn-crust`, ...).
    pub command: &'static str,
    /// The method to run.
    pub method: Method,
    /// Whether pictures show the Delaunay edges.
    pub show_delaunay: bool,
    /// NN-crust's and HNN-crust's options.
    pub options: NeighbourOptions,
}

impl CurveCommand {
    /// The `curve` command: `--open-ends` is refused with a method that does not read it.
    pub fn curve(args: &CurveCommandArgs) -> Result<CurveCommand, CliError> {
        if args.ends.open_ends && !matches!(args.method, Method::NnCrust | Method::HnnCrust) {
            return Err(CliError::Usage(format!(
                "--open-ends is an option of --method nn-crust and hnn-crust, not of {}",
                args.method.name()
            )));
        }
        Ok(CurveCommand {
            command: "curve",
            method: args.method,
            show_delaunay: args.show_delaunay,
            options: args.ends.options(),
        })
    }
}

impl PipelineMethod for CurveCommand {
    fn name(&self) -> &'static str {
        self.command
    }

    fn solve(&self, job: &Job<'_>) -> Result<Solution, CliError> {
        let t = job.triangulation()?;
        let clock = Instant::now();
        let result = reconstruct_with(t, self.method, &self.options)
            .map_err(|e| CliError::Usage(format!("{}: {e}", job.input)))?;
        let times = vec![(result.method, ms(clock))];
        let r = &result.reconstruction;
        let mut out = output(self.command, t, r)
            .with_parameter("method", result.method)
            .with_parameter("requested", self.method.name())
            .with_parameter("reason", result.reason.as_str());
        if self.options.open_ends {
            out = out.with_parameter("open_ends", true);
        }
        let index = |v: &[outliner::delaunay::VertexId]| v.iter().map(|v| v.index()).collect();
        out.left_out = Some(LeftOut {
            noise: index(&result.noise),
            outliers: index(&result.outliers),
        });
        if !result.denoised.is_empty() {
            out.denoised = Some(
                result
                    .denoised
                    .iter()
                    .map(|&(v, point)| Denoised {
                        vertex: v.index(),
                        point,
                    })
                    .collect(),
            );
        }
        let picture = if job.want.picture {
            let overlays = CurveOverlays::default().with_delaunay(self.show_delaunay);
            Scene::curves(t, &r.curves, overlays)
        } else {
            Scene::new()
        };
        let mut line = summary(self.command, &out, r);
        line.push_str(&format!(
            ", {} left out, by {}",
            result.noise.len() + result.outliers.len(),
            result.method
        ));
        Ok(Solution {
            summary: line,
            simplified: false,
            output: out,
            times,
            picture,
            geometry: job.want.geometry.then(|| geometry(result.method, t, r)),
        })
    }
}
