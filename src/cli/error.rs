//! The command line's errors: each names the file, the line or index, and what was wrong.

use outliner::delaunay::TriangulationError;
use outliner::io::text::TextError;
use outliner::render::png::RenderError;

/// The output formats written now, for error messages.
pub const SUPPORTED_OUTPUTS: &str = ".json, .png, .svg, .geojson, .wkt, .shp, .csv, .obj";

/// Why a command failed.
#[derive(Debug, thiserror::Error)]
pub enum CliError {
    /// The points could not be read.
    #[error(transparent)]
    Read(#[from] TextError),
    /// The points of a GeoJSON, mesh or image input could not be read.
    #[error(transparent)]
    Input(#[from] outliner::io::input::InputError),
    /// A point cannot be triangulated (a coordinate that is not finite).
    #[error(
        "{at}: {error}",
        at = .origin.as_ref().map_or_else(|| .input.clone(), |o| o.after(.input))
    )]
    Points {
        /// The input as given.
        input: String,
        /// Where the offending point came from (its line, its JSON location, its vertex),
        /// when known.
        origin: Option<outliner::io::input::Origin>,
        /// What the triangulation said (it names the point's index).
        #[source]
        error: TriangulationError,
    },
    /// Longitude/latitude input that one local projection cannot hold.
    #[error(
        "{at}: {error}",
        at = .origin.as_ref().map_or_else(|| .input.clone(), |o| o.after(.input))
    )]
    Geographic {
        /// The input as given.
        input: String,
        /// Where the offending point came from, when one point is to blame.
        origin: Option<outliner::io::input::Origin>,
        /// What is wrong.
        #[source]
        error: outliner::geometry::geographic::GeographicError,
    },
    /// An output file's extension names no format.
    #[error(
        "{path}: unknown output format {shown} (supported: {SUPPORTED_OUTPUTS})",
        shown = show_ext(.ext)
    )]
    UnknownOutput {
        /// The file as given.
        path: String,
        /// Its extension, without the dot (empty if none).
        ext: String,
    },
    /// A GIS output (.geojson, .wkt) asked of a command whose result has no polygons or
    /// curves.
    #[error(
        "{path}: {command} produces no polygons or curves to write as .{ext} (use .json, .png or .svg; .{ext} is for hull, alpha, chi, crust and nn-crust)"
    )]
    OutputNotProduced {
        /// The file as given.
        path: String,
        /// Its extension, without the dot.
        ext: String,
        /// The command.
        command: String,
    },
    /// A file or directory could not be written.
    #[error("{path}: {error}")]
    Write {
        /// The file as given.
        path: String,
        /// What the operating system said.
        #[source]
        error: std::io::Error,
    },
    /// A picture could not be drawn.
    #[error("{path}: {error}")]
    Render {
        /// The file as given.
        path: String,
        /// What the renderer said.
        #[source]
        error: RenderError,
    },
    /// A sample could not be drawn (a bad parameter, ε-sampling a shape with corners).
    #[error("sample: {0}")]
    Sample(#[from] outliner::synth::sample::SampleError),
    /// An SVG file could not be read as curves.
    #[error("{path}: {error}")]
    Svg {
        /// The file as given.
        path: String,
        /// What was wrong.
        #[source]
        error: outliner::synth::svg::SvgError,
    },
    /// A file could not be read.
    #[error("{path}: {error}")]
    ReadFile {
        /// The file as given.
        path: String,
        /// What the operating system said.
        #[source]
        error: std::io::Error,
    },
    /// The command line asks for something that cannot be done.
    #[error("{0}")]
    Usage(String),
    /// A shapefile could not be written.
    #[error(transparent)]
    Shapefile(#[from] outliner::io::shapefile_write::ShapefileWriteError),
    /// `--simplify` was given a bad tolerance.
    #[error("--simplify: {0}")]
    Simplify(#[from] outliner::geometry::simplify::SimplifyError),
    /// One group of a `--group-by` run failed.
    #[error("group {group}: {error}")]
    Group {
        /// The group (`district=north`).
        group: String,
        /// What went wrong in it.
        #[source]
        error: Box<CliError>,
    },
    /// Some inputs of a batch failed (each was reported on its own line).
    #[error("{} of {inputs} inputs failed: {}", failed.len(), failed.join(", "))]
    Batch {
        /// The inputs that failed, as given.
        failed: Vec<String>,
        /// How many inputs there were.
        inputs: usize,
    },
    /// Standard output could not be written.
    #[error("standard output: {0}")]
    Stdout(#[source] std::io::Error),
    /// Standard output was closed by the reader (`outliner ... | head`): not a failure.
    #[error("standard output closed")]
    BrokenPipe,
}

impl CliError {
    /// The error for a failed write to standard output.
    pub fn stdout(error: std::io::Error) -> CliError {
        if error.kind() == std::io::ErrorKind::BrokenPipe {
            CliError::BrokenPipe
        } else {
            CliError::Stdout(error)
        }
    }
}

fn show_ext(ext: &str) -> String {
    if ext.is_empty() {
        "(no extension)".to_owned()
    } else {
        format!(".{ext}")
    }
}
