//! `curve` (the automatic choice, or any curve method by `--method`), `hnn-crust`,
//! `strokes` and `fit`: curves from real samples, written like `crust`'s with the method
//! that ran, why, and the points left out.

use super::RunArgs;
use super::crust::{geometry, output, summary};
use super::error::CliError;
use super::pipeline::{Job, Method as PipelineMethod, Solution, ms};
use clap::Args;
use outliner::io::json::{Denoised, LeftOut};
use outliner::reconstruct::curve::{Method, reconstruct};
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
    pub run: RunArgs,
}

/// Options of `hnn-crust`, `strokes` and `fit`.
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
}

impl PipelineMethod for CurveCommand {
    fn name(&self) -> &'static str {
        self.command
    }

    fn solve(&self, job: &Job<'_>) -> Result<Solution, CliError> {
        let t = job.triangulation()?;
        let clock = Instant::now();
        let result = reconstruct(t, self.method)
            .map_err(|e| CliError::Usage(format!("{}: {e}", job.input)))?;
        let times = vec![(result.method, ms(clock))];
        let r = &result.reconstruction;
        let mut out = output(self.command, t, r)
            .with_parameter("method", result.method)
            .with_parameter("requested", self.method.name())
            .with_parameter("reason", result.reason.as_str());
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
