//! The command line: parse with clap, run on the library, report.
//!
//! `outliner <COMMAND> [OPTIONS] <INPUT>`; command names, options and JSON keys are a
//! contract that scripts rely on (described in the README): extend it, do not change it.

mod alpha;
mod atomic;
mod batch;
mod chi;
mod crust;
mod curve;
mod delaunay;
mod demo;
mod error;
mod eval;
mod geographic;
mod geometry;
mod groups;
mod outline;
mod pipeline;
mod progress;
mod read;
mod report;
mod sample;
mod targets;

use clap::{Args, Parser, Subcommand, ValueEnum};
use crust::{CurveMethod, Curves};
use outliner::io::echo::terminal_line;
use outliner::reconstruct::nn_crust::NeighbourOptions;
use pipeline::run;
use std::path::PathBuf;
use std::process::ExitCode;

pub use error::CliError;

/// Recover the shape of a planar point set: exact Delaunay triangulation, Voronoi diagram,
/// convex hull.
#[derive(Debug, Parser)]
#[command(name = "outliner", version, about, propagate_version = true)]
pub struct Cli {
    /// Print nothing but errors (no summary, no list of files written).
    #[arg(short, long, global = true)]
    pub quiet: bool,

    #[command(subcommand)]
    pub command: Command,
}

/// The commands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// The Delaunay triangulation: triangles, edges (each once), convex hull.
    Delaunay(RunArgs),
    /// The Voronoi diagram: the triangulation plus Voronoi vertices and cells.
    Voronoi(delaunay::VoronoiArgs),
    /// The convex hull, counter-clockwise, points on hull edges included.
    Hull(RunArgs),
    /// The α-shape at a radius, a squared radius or the optimal radius: polygons with holes.
    Alpha(alpha::AlphaArgs),
    /// The χ-shape (concave hull, as Shapely/GEOS concave_hull): one simple polygon holding
    /// every point, eroded from the convex hull by removing long boundary edges.
    Chi(chi::ChiArgs),
    /// The crust (Amenta, Bern & Eppstein): edges of the Delaunay triangulation of the
    /// points and their Voronoi vertices that join two points, as ordered curves.
    Crust(crust::CurveArgs),
    /// The NN-crust (Dey & Kumar): each point's nearest-neighbour and half-neighbour edges,
    /// as ordered curves (--open-ends: stroke ends kept open).
    NnCrust(crust::NnCrustArgs),
    /// Curves from real samples: measures the input (noise, density, how strokes come out)
    /// and picks a method, or runs the one named by --method; the JSON says which ran, why,
    /// and which points were left out as noise or outliers.
    Curve(curve::CurveCommandArgs),
    /// The HNN-crust (Ohrhallinger, Mitchell & Wimmer): nearest-neighbour edges, then
    /// half-neighbour edges only where a point lacks its second, never a third
    /// (--open-ends: none across the gap between stroke ends).
    HnnCrust(curve::HnnCrustArgs),
    /// Strokes: shortest edges first, at most two per point, no edge much longer than
    /// its neighbours (stroke ends stay open), T-junctions joined.
    Strokes(curve::NamedCurveArgs),
    /// Fit: curves through noisy samples (each projected onto a line fitted to its
    /// neighbourhood, then thinned and joined); noise and outliers are left out and the
    /// denoised positions written.
    Fit(curve::NamedCurveArgs),
    /// Triangulate the bundled data sets and write pictures and JSON for each.
    Demo(DemoArgs),
    /// Sample a synthetic shape (curves or region) with its ground truth.
    Sample(SampleArgs),
    /// Score every reconstruction method on a fixed suite of synthetic shapes.
    Eval(EvalArgs),
}

/// Options shared by the commands that read points.
#[derive(Debug, Clone, Args)]
pub struct RunArgs {
    /// Input points: a path, or - for standard input. The format follows the extension:
    /// text (`x y` per line, comma or whitespace separated, '#' comments, a header line
    /// skipped; also for - and unknown extensions), .geojson/.json, .obj, .gltf/.glb (mesh
    /// vertices or a cut), .png/.jpg (thresholded pixels). A folder, or several inputs,
    /// is batch mode (see --output-dir).
    #[arg(value_name = "INPUT")]
    pub input: PathBuf,

    /// More inputs (files or folders): batch mode, which needs --output-dir.
    #[arg(value_name = "INPUT", help_heading = "Batch")]
    pub more_inputs: Vec<PathBuf>,

    /// Batch mode: run every input (each file given, and the input files of each folder
    /// given) on its own, in parallel, writing into DIR the -o names with {stem} replaced
    /// by the input's name without extension (-o {stem}.geojson); two inputs with one stem
    /// are refused. Each input's files are written as a run on it alone writes them. One
    /// line per input; a failing input does not stop the others, and the run fails, naming
    /// the inputs that failed, if any did.
    #[arg(long, value_name = "DIR", help_heading = "Batch")]
    pub output_dir: Option<PathBuf>,

    /// Write a result file; repeatable. The format follows the extension: .json, .png,
    /// .svg, .geojson, .wkt, .shp (with .shx, .dbf and a .prj when the CRS is known),
    /// .csv, .obj; `-` is standard output, in the format --output-format names.
    #[arg(short = 'o', long = "output", value_name = "FILE")]
    pub output: Vec<PathBuf>,

    /// Print the JSON result to standard output.
    #[arg(long)]
    pub json: bool,

    /// The format of `-o -`, the output written to standard output: json, geojson, wkt,
    /// csv, obj, svg or png (a shapefile is several files). Messages and warnings go to
    /// standard error, so standard output holds this output alone.
    #[arg(long, value_enum, value_name = "FORMAT")]
    pub output_format: Option<targets::Format>,

    /// Image width in pixels (default 1024, or from --height by the aspect ratio).
    #[arg(long, value_name = "PIXELS", value_parser = clap::value_parser!(u32).range(1..=16384))]
    pub width: Option<u32>,

    /// Image height in pixels (default: from the width by the data's aspect ratio).
    #[arg(long, value_name = "PIXELS", value_parser = clap::value_parser!(u32).range(1..=16384))]
    pub height: Option<u32>,

    /// The input format, instead of the one its content shows (JSON is GeoJSON or glTF,
    /// `POINT (…)` and kin are WKT, PNG/JPEG/GLB/LAS/LAZ/shapefile by their signatures,
    /// other text is x y per line; the extension decides only where the bytes do not).
    #[arg(long, value_enum, value_name = "FORMAT")]
    pub format: Option<InputFormat>,

    /// Simplify the polygons and curves written as .geojson, .wkt and .shp: every input
    /// vertex stays within TOLERANCE of the result (metres for longitude/latitude input),
    /// rings stay valid, holes inside their exteriors, nothing crosses (as PostGIS
    /// ST_SimplifyPreserveTopology).
    #[arg(long, value_name = "TOLERANCE", help_heading = "GIS output")]
    pub simplify: Option<f64>,

    /// Round the coordinates written as .geojson, .wkt, .shp, .csv and .obj and the JSON's
    /// coordinates (Voronoi vertices, denoised points) to DIGITS decimals; in .svg, the
    /// pixel coordinates (default 2 decimals).
    #[arg(long, value_name = "DIGITS", value_parser = clap::value_parser!(u32).range(0..=17), help_heading = "GIS output")]
    pub precision: Option<u32>,

    /// One result per value of this attribute: a GeoJSON property, a CSV column, a
    /// shapefile .dbf field, a FlatGeobuf property, or a LAS point's classification or
    /// point_source_id. Groups run in parallel, come in the order of their values, and
    /// each output feature carries its group's value (under FIELD) and its `points`.
    #[arg(long, value_name = "FIELD", help_heading = "GIS output")]
    pub group_by: Option<String>,

    /// Accept an input that gives no points (by default a run that read nothing fails).
    #[arg(long)]
    pub allow_empty: bool,

    /// LAS/LAZ: keep only the points of these ASPRS classes, such as 6 (buildings) or 2,6.
    #[arg(long = "class", value_name = "CLASSES", help_heading = "LAS input")]
    pub classes: Option<outliner::io::classes::ClassSet>,

    /// Take the coordinates as longitude/latitude in degrees (WGS 84): the method runs in a
    /// local transverse Mercator projection around the data, so lengths (--radius,
    /// --length) and areas are metres, and results are written in longitude/latitude.
    /// The default for GeoJSON whose coordinates are all longitudes and latitudes.
    #[arg(long, conflicts_with = "planar", help_heading = "Coordinates")]
    pub geographic: bool,

    /// Take the coordinates as planar, in their own units, whatever the input says.
    #[arg(long, help_heading = "Coordinates")]
    pub planar: bool,

    /// Text: the x (or longitude, easting) column, by header name or 1-based number.
    /// Default: the header's x, lon/longitude/lng or easting column, else the first.
    #[arg(long, value_name = "COLUMN", help_heading = "Text input")]
    pub x: Option<outliner::io::text::Column>,

    /// Text: the y (or latitude, northing) column, by header name or 1-based number.
    /// Default: the header's y, lat/latitude or northing column, else the second. A header
    /// naming lon and lat makes the input longitude/latitude (see --geographic).
    #[arg(long, value_name = "COLUMN", help_heading = "Text input")]
    pub y: Option<outliner::io::text::Column>,

    /// Meshes (.obj .gltf .glb): project the vertices onto this plane: xy, xz or yz (the
    /// first axis becomes x); default xy. Use xz for the footprint of a y-up model.
    #[arg(long, value_name = "PLANE", help_heading = "Mesh input")]
    pub plane: Option<outliner::io::mesh::Plane>,

    /// Meshes: cut the triangles with the plane AXIS=VALUE (such as z=1.5) and sample the
    /// cross-section, projected onto the two other axes (z: xy, y: xz, x: yz).
    #[arg(long, value_name = "AXIS=VALUE", help_heading = "Mesh input")]
    pub slice: Option<outliner::io::mesh::SlicePlane>,

    /// Meshes, with --slice: the distance between samples along the cut (default 1/200 of
    /// the mesh's bounding-box diagonal); the cut's vertices are always kept.
    #[arg(
        long,
        value_name = "LENGTH",
        requires = "slice",
        help_heading = "Mesh input"
    )]
    pub slice_spacing: Option<f64>,

    /// Images: the grey level between ground and shape, 0-255, or otsu (default: Otsu's
    /// split, taken as the middle of the two classes' median lumas).
    #[arg(long, value_name = "VALUE|otsu", help_heading = "Image input")]
    pub threshold: Option<outliner::io::raster::Threshold>,

    /// Images: which side of the threshold is the shape: auto (default: the side the
    /// image's border is not on), bright, or dark.
    #[arg(
        long,
        value_name = "SIDE",
        conflicts_with = "invert",
        help_heading = "Image input"
    )]
    pub foreground: Option<outliner::io::raster::Foreground>,

    /// Images: the shape is the pixels at or below the threshold (dark ink on light
    /// paper); the same as --foreground dark.
    #[arg(long, help_heading = "Image input")]
    pub invert: bool,

    /// Images: which points the image gives: outline (the default of every command but
    /// crust and nn-crust: the sub-pixel vertices of the shape's outline, traced between
    /// the pixels where the grey level crosses the threshold), boundary (foreground
    /// pixels with a background 4-neighbour or on the border), fill (all foreground
    /// pixels), blobs (the default of crust and nn-crust: one point per 8-connected
    /// component, its centroid). Pixel (col, row) is the point (col, height-1-row): y up.
    #[arg(long, value_name = "MODE", help_heading = "Image input")]
    pub pixels: Option<outliner::io::raster::PixelMode>,

    /// Images, with --pixels outline: smooth the traced outline by N rounds of corner
    /// cutting (Chaikin's), each cut checked with exact predicates so that every ring stays
    /// simple, apart from the others and nested as traced.
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..=10), help_heading = "Image input")]
    pub smooth: Option<u32>,

    /// Images, with --pixels fill: keep every N-th pixel in x and y.
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u64).range(1..), help_heading = "Image input")]
    pub stride: Option<u64>,

    /// The most points the input may give (default 100000000, about what a triangulation
    /// fits in 24 GB), counted before they are read into memory.
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u64).range(1..))]
    pub max_points: Option<u64>,
}

/// Input formats.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum InputFormat {
    /// `x y` per line.
    Text,
    /// GeoJSON points and vertices.
    Geojson,
    /// Wavefront OBJ vertices.
    Obj,
    /// glTF / GLB vertices.
    Gltf,
    /// Pixels of a raster image.
    Image,
    /// Well-known text: the vertices of every geometry.
    Wkt,
    /// LAS or LAZ LiDAR points.
    Las,
    /// An ESRI shapefile (.shp, with its .dbf and .prj).
    Shapefile,
    /// FlatGeobuf (.fgb): the vertices of every feature.
    Flatgeobuf,
}

/// Options of `sample`.
#[derive(Debug, Args)]
pub struct SampleArgs {
    /// The shape to sample (`--list` names them).
    #[arg(value_name = "SHAPE", required_unless_present_any = ["list", "svg"])]
    pub shape: Option<String>,
    /// List the shapes and exit.
    #[arg(long)]
    pub list: bool,
    /// Sample the curves of an SVG file's paths instead of a named shape.
    #[arg(long, value_name = "FILE", conflicts_with = "shape")]
    pub svg: Option<PathBuf>,
    /// How many points (default 500).
    #[arg(short = 'n', long = "count", value_name = "N")]
    pub count: Option<usize>,
    /// An ε-sample instead: every curve point has a sample within ε·lfs (smooth shapes).
    #[arg(long, value_name = "E", conflicts_with_all = ["count", "area", "density_ratio"])]
    pub eps: Option<f64>,
    /// Let the density vary along each curve by this ratio (densest / sparsest).
    #[arg(long, value_name = "R")]
    pub density_ratio: Option<f64>,
    /// Sample the area inside the shape (holes excluded) instead of its curves.
    #[arg(long)]
    pub area: bool,
    /// Gaussian noise along the normal, standard deviation S·lfs.
    #[arg(long, value_name = "S", default_value_t = 0.0)]
    pub noise: f64,
    /// Uniform outliers, as a fraction of the curve samples.
    #[arg(long, value_name = "F", default_value_t = 0.0)]
    pub outliers: f64,
    /// The seed of every random choice.
    #[arg(long, value_name = "K", default_value_t = 0)]
    pub seed: u64,
    /// Write the points (.txt .csv .xyz) or a picture with the truth (.png .svg);
    /// repeatable. Without it the points go to standard output.
    #[arg(short = 'o', long = "output", value_name = "FILE")]
    pub output: Vec<PathBuf>,
    /// Write the ground truth as JSON.
    #[arg(long, value_name = "FILE")]
    pub truth: Option<PathBuf>,
    /// Image width in pixels.
    #[arg(long, value_name = "PIXELS", value_parser = clap::value_parser!(u32).range(1..=16384))]
    pub width: Option<u32>,
    /// Image height in pixels.
    #[arg(long, value_name = "PIXELS", value_parser = clap::value_parser!(u32).range(1..=16384))]
    pub height: Option<u32>,
}

/// Options of `eval`.
#[derive(Debug, Args)]
pub struct EvalArgs {
    /// One JSON object per row instead of the tables.
    #[arg(long)]
    pub json: bool,
    /// A small suite (two densities, no noise), for a quick look.
    #[arg(long)]
    pub quick: bool,
}

/// Options of `demo`.
#[derive(Debug, Args)]
pub struct DemoArgs {
    /// Where to write the files (created if missing).
    #[arg(long, value_name = "DIR", default_value = "outliner-demo")]
    pub output_dir: PathBuf,
}

/// Parses the command line, runs it, and reports an error on standard error.
pub fn main() -> ExitCode {
    let cli = Cli::parse();
    progress::init(cli.quiet);
    match execute(&cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(CliError::BrokenPipe) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("outliner: error: {}", terminal_line(&e.to_string()));
            ExitCode::FAILURE
        }
    }
}

/// The curve command `name` (a [`Method`](outliner::reconstruct::curve::Method) name).
fn named(
    name: &'static str,
    args: &curve::NamedCurveArgs,
    options: NeighbourOptions,
) -> Result<curve::CurveCommand, CliError> {
    let method = outliner::reconstruct::curve::Method::from_name(name)
        .ok_or_else(|| CliError::Usage(format!("unknown curve method {name}")))?;
    Ok(curve::CurveCommand {
        command: name,
        method,
        show_delaunay: args.show_delaunay,
        options,
    })
}

/// Runs a parsed command line.
pub fn execute(cli: &Cli) -> Result<(), CliError> {
    match &cli.command {
        Command::Delaunay(args) => run(&delaunay::Kind::Delaunay, args, cli.quiet),
        Command::Voronoi(args) => {
            let kind = delaunay::Kind::Voronoi {
                bounds: args.bounds,
            };
            run(&kind, &args.run, cli.quiet)
        }
        Command::Hull(args) => run(&delaunay::Kind::Hull, args, cli.quiet),
        Command::Alpha(args) => run(&alpha::Alpha::new(args)?, &args.run, cli.quiet),
        Command::Chi(args) => run(&chi::Chi::new(args)?, &args.run, cli.quiet),
        Command::Crust(args) => {
            let method = Curves {
                method: CurveMethod::Crust,
                args,
                options: NeighbourOptions::default(),
            };
            run(&method, &args.run, cli.quiet)
        }
        Command::NnCrust(args) => {
            let method = Curves {
                method: CurveMethod::NnCrust,
                args: &args.curve,
                options: args.ends.options(),
            };
            run(&method, &args.curve.run, cli.quiet)
        }
        Command::Curve(args) => run(&curve::CurveCommand::curve(args)?, &args.run, cli.quiet),
        Command::HnnCrust(args) => {
            let method = named("hnn-crust", &args.named, args.ends.options())?;
            run(&method, &args.named.run, cli.quiet)
        }
        Command::Strokes(args) => {
            let method = named("strokes", args, NeighbourOptions::default())?;
            run(&method, &args.run, cli.quiet)
        }
        Command::Fit(args) => {
            let method = named("fit", args, NeighbourOptions::default())?;
            run(&method, &args.run, cli.quiet)
        }
        Command::Demo(args) => demo::run(args, cli.quiet),
        Command::Sample(args) => sample::run(args, cli.quiet),
        Command::Eval(args) => eval::run(args),
    }
}
