//! Reading points from any supported input: the format follows the extension (or is
//! given), and every point remembers where it came from.
//!
//! | format | extensions | points |
//! | --- | --- | --- |
//! | [text] | anything else (`.txt .csv .xyz .pts .p2d`) | `x y` per line |
//! | [GeoJSON](super::geojson_read) | `.geojson .json` | positions of every geometry |
//! | [OBJ](super::obj_read), [glTF](super::gltf_read) | `.obj`, `.gltf .glb` | vertices projected onto a [`Plane`], or a [`SlicePlane`] cut sampled ([`mesh`]) |
//! | [image](super::raster) | `.png .jpg .jpeg` (and other image extensions, which fail to decode with a clear message) | thresholded pixels: boundary, fill or blob centroids |
//!
//! Options that do not apply to the input's format are ignored here (the command line
//! rejects them). OBJ and glTF need the `mesh` feature and images the `raster` feature
//! (both on by default); without them those formats are an [`InputError::Disabled`].
//!
//! ```
//! use outliner::io::input::{read_bytes, InputFormat, InputOptions, Origin};
//! # fn main() -> Result<(), Box<dyn std::error::Error>> {
//! let text = b"# two points\n0 0\n1 2\n";
//! let read = read_bytes(text, "p.txt", None, InputFormat::Text, &InputOptions::default())?;
//! assert_eq!(read.points, [[0.0, 0.0], [1.0, 2.0]]);
//! assert_eq!(read.origin(1), Some(Origin::Line(3)));
//! assert_eq!(read.origin(1).unwrap().after("p.txt"), "p.txt:3");
//!
//! let geojson = br#"{"type": "MultiPoint", "coordinates": [[0, 0], [5, 1]]}"#;
//! let read = read_bytes(geojson, "p.geojson", None, InputFormat::GeoJson, &InputOptions::default())?;
//! assert_eq!(read.origin(1).unwrap().after("p.geojson"), "p.geojson: coordinates[1]");
//! # Ok(())
//! # }
//! ```

use super::attributes::Attributes;
use super::budget::{BudgetError, PointBudget};
use super::classes::ClassSet;
use super::crs::Crs;
use super::detect::Detected;
use super::geojson_read::{self, GeoJsonError, Locations};
use super::mesh::{self, Mesh, MeshError, MeshPart, Plane, SlicePlane};
use super::raster::{ImageError, ImageOptions, ImageRead};
use super::source::Source;
use super::text::{self, LineNumbers, TextError, TextPoints};
use crate::geometry::Point;
use std::fmt;
use std::path::Path;

/// An input format.
///
/// ```
/// use outliner::io::input::InputFormat;
/// assert_eq!(InputFormat::from_path("scan.PNG".as_ref()), InputFormat::Image);
/// assert_eq!(InputFormat::from_path("roads.json".as_ref()), InputFormat::GeoJson);
/// assert_eq!(InputFormat::from_path("points.xyz".as_ref()), InputFormat::Text);
/// assert_eq!("glb".parse::<InputFormat>(), Ok(InputFormat::Gltf));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum InputFormat {
    /// `x y` per line ([`text`]).
    Text,
    /// GeoJSON ([`geojson_read`]).
    GeoJson,
    /// Wavefront OBJ ([`obj_read`](super::obj_read)).
    Obj,
    /// glTF 2.0, `.gltf` or `.glb` ([`gltf_read`](super::gltf_read)).
    Gltf,
    /// A raster image ([`raster`](super::raster)).
    Image,
    /// Well-known text ([`wkt_read`](super::wkt_read)).
    Wkt,
    /// LAS or LAZ LiDAR points ([`las_read`](super::las_read), feature `gis`).
    Las,
    /// An ESRI shapefile `.shp`, with its `.dbf` and `.prj` beside it
    /// ([`shapefile_read`](super::shapefile_read), feature `gis`).
    Shapefile,
    /// FlatGeobuf ([`fgb_read`](super::fgb_read), feature `gis`).
    FlatGeobuf,
}

impl InputFormat {
    /// The format an extension implies (case-insensitive); text for anything unknown.
    ///
    /// ```
    /// use outliner::io::input::InputFormat;
    /// assert_eq!(InputFormat::from_path("model.GLB".as_ref()), InputFormat::Gltf);
    /// assert_eq!(InputFormat::from_path("no-extension".as_ref()), InputFormat::Text);
    /// ```
    pub fn from_path(path: &Path) -> InputFormat {
        let ext = path
            .extension()
            .map(|e| e.to_string_lossy().to_ascii_lowercase())
            .unwrap_or_default();
        match ext.as_str() {
            "geojson" | "json" => InputFormat::GeoJson,
            "obj" => InputFormat::Obj,
            "gltf" | "glb" => InputFormat::Gltf,
            "wkt" => InputFormat::Wkt,
            "las" | "laz" => InputFormat::Las,
            "shp" => InputFormat::Shapefile,
            "fgb" => InputFormat::FlatGeobuf,
            "png" | "jpg" | "jpeg" | "gif" | "bmp" | "tif" | "tiff" | "webp" | "pgm" | "pbm" => {
                InputFormat::Image
            }
            _ => InputFormat::Text,
        }
    }

    /// The format's name in messages: `text`, `GeoJSON`, `OBJ`, `glTF`, `image`, `WKT`,
    /// `LAS`, `shapefile`.
    ///
    /// ```
    /// assert_eq!(outliner::io::input::InputFormat::GeoJson.name(), "GeoJSON");
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            InputFormat::Text => "text",
            InputFormat::GeoJson => "GeoJSON",
            InputFormat::Obj => "OBJ",
            InputFormat::Gltf => "glTF",
            InputFormat::Image => "image",
            InputFormat::Wkt => "WKT",
            InputFormat::Las => "LAS",
            InputFormat::Shapefile => "shapefile",
            InputFormat::FlatGeobuf => "FlatGeobuf",
        }
    }

    /// Whether the format is a mesh (OBJ or glTF), the formats `plane` and `slice` apply to.
    ///
    /// ```
    /// use outliner::io::input::InputFormat;
    /// assert!(InputFormat::Obj.is_mesh() && !InputFormat::Image.is_mesh());
    /// ```
    pub fn is_mesh(self) -> bool {
        matches!(self, InputFormat::Obj | InputFormat::Gltf)
    }
}

impl std::str::FromStr for InputFormat {
    type Err = String;

    fn from_str(s: &str) -> Result<InputFormat, String> {
        match s.trim().to_ascii_lowercase().as_str() {
            "text" | "txt" => Ok(InputFormat::Text),
            "geojson" => Ok(InputFormat::GeoJson),
            "obj" => Ok(InputFormat::Obj),
            "gltf" | "glb" => Ok(InputFormat::Gltf),
            "image" => Ok(InputFormat::Image),
            "wkt" => Ok(InputFormat::Wkt),
            "las" | "laz" => Ok(InputFormat::Las),
            "shapefile" | "shp" => Ok(InputFormat::Shapefile),
            "flatgeobuf" | "fgb" => Ok(InputFormat::FlatGeobuf),
            _ => Err(format!(
                "unknown input format \"{s}\" (expected text, geojson, obj, gltf, image, wkt, \
                 las, shapefile or flatgeobuf)"
            )),
        }
    }
}

/// How to read an input; `Default` reads any format with its defaults.
///
/// ```
/// use outliner::io::input::{InputFormat, InputOptions};
/// use outliner::io::mesh::Plane;
/// let options = InputOptions::default()
///     .with_format(InputFormat::Obj)
///     .with_plane(Plane::Xz)
///     .with_slice("y=1.5".parse().unwrap())
///     .with_spacing(0.1);
/// assert_eq!(options.spacing, Some(0.1));
/// ```
#[derive(Debug, Clone, Default, PartialEq)]
pub struct InputOptions {
    /// The format, instead of the one the extension implies.
    pub format: Option<InputFormat>,
    /// Meshes: the plane the vertices are projected onto (default `xy`).
    pub plane: Option<Plane>,
    /// Meshes: cut with this plane and sample the cross-section instead.
    pub slice: Option<SlicePlane>,
    /// Meshes, with `slice`: the sampling spacing along the cut (default: 1/200 of the
    /// mesh's bounding-box diagonal).
    pub spacing: Option<f64>,
    /// Images: threshold, invert, pixel mode, stride.
    pub image: ImageOptions,
    /// The most points the input may give, checked before they are allocated.
    pub budget: PointBudget,
    /// LAS: keep only the points of these classes.
    pub classes: Option<ClassSet>,
    /// Accept an input that gives no points (an error otherwise: a run that read nothing
    /// is not a success).
    pub allow_empty: bool,
    /// Text: which columns are the coordinates, and which to keep as attributes.
    pub columns: text::Columns,
}

impl InputOptions {
    /// Sets the format.
    pub fn with_format(mut self, format: InputFormat) -> InputOptions {
        self.format = Some(format);
        self
    }

    /// Keeps only the LAS points of `classes`.
    pub fn with_classes(mut self, classes: ClassSet) -> InputOptions {
        self.classes = Some(classes);
        self
    }

    /// Accepts an input that gives no points.
    pub fn with_allow_empty(mut self, allow: bool) -> InputOptions {
        self.allow_empty = allow;
        self
    }

    /// Sets the projection plane of meshes.
    pub fn with_plane(mut self, plane: Plane) -> InputOptions {
        self.plane = Some(plane);
        self
    }

    /// Cuts meshes with `slice`.
    pub fn with_slice(mut self, slice: SlicePlane) -> InputOptions {
        self.slice = Some(slice);
        self
    }

    /// Sets the sampling spacing of a cut.
    pub fn with_spacing(mut self, spacing: f64) -> InputOptions {
        self.spacing = Some(spacing);
        self
    }

    /// Sets how images become points.
    pub fn with_image(mut self, image: ImageOptions) -> InputOptions {
        self.image = image;
        self
    }

    /// Sets the point budget.
    ///
    /// ```
    /// use outliner::io::{budget::PointBudget, input::{read_bytes, InputFormat, InputOptions}};
    /// let options = InputOptions::default().with_budget(PointBudget::new(1));
    /// let err = read_bytes(b"0 0\n1 1\n", "p.txt", None, InputFormat::Text, &options).unwrap_err();
    /// assert!(err.to_string().starts_with("p.txt: 2 points is more than the point budget of 1;"));
    /// ```
    pub fn with_budget(mut self, budget: PointBudget) -> InputOptions {
        self.budget = budget;
        self
    }
}

/// Where a point came from, for messages.
///
/// ```
/// use outliner::io::input::Origin;
/// assert_eq!(Origin::Line(12).to_string(), "line 12");
/// assert_eq!(Origin::Place("vertex 3".into()).to_string(), "vertex 3");
/// ```
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Origin {
    /// A 1-based line of a text input.
    Line(usize),
    /// A place in a structured input: a JSON location (`features[3].geometry.coordinates[2]`)
    /// or a mesh vertex (`object "walls" vertex 3`).
    Place(String),
}

impl Origin {
    /// The origin after an input's name: `points.txt:12` for a line (as compilers write
    /// it), `roads.geojson: features[3].geometry.coordinates[2]` for a place.
    ///
    /// ```
    /// use outliner::io::input::Origin;
    /// assert_eq!(Origin::Line(12).after("points.txt"), "points.txt:12");
    /// assert_eq!(Origin::Place("vertex 3".into()).after("m.obj"), "m.obj: vertex 3");
    /// ```
    pub fn after(&self, input: &str) -> String {
        match self {
            Origin::Line(line) => format!("{input}:{line}"),
            Origin::Place(place) => format!("{input}: {place}"),
        }
    }
}

impl fmt::Display for Origin {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Origin::Line(line) => write!(f, "line {line}"),
            Origin::Place(place) => f.write_str(place),
        }
    }
}

/// Where each point of an [`InputPoints`] came from.
#[derive(Debug, Clone, Default, PartialEq)]
enum Origins {
    /// Not recorded (images, cuts: their points are computed and always in range).
    #[default]
    None,
    /// Text and WKT: the line of each point.
    Lines(LineNumbers),
    /// GeoJSON: the location of each point.
    Json(Locations),
    /// A projected mesh: point `i` is vertex `i`.
    Vertices(Vec<MeshPart>),
    /// An image: computed points, and what was found reading it (made only with the
    /// `raster` feature).
    #[cfg_attr(not(feature = "raster"), allow(dead_code))]
    Image(Box<ImageRead>),
    /// LAS: the 0-based point record of each point.
    #[cfg(feature = "gis")]
    Records(Vec<u64>),
    /// Shapefile: the 0-based shape of each point.
    #[cfg(feature = "gis")]
    Shapes(Vec<u32>),
    /// FlatGeobuf: the 0-based feature of each point.
    #[cfg(feature = "gis")]
    Features(Vec<u32>),
}

/// Points read from an input, and where each came from.
///
/// ```
/// use outliner::io::input::{InputPoints, Origin};
/// let read: InputPoints = outliner::io::text::parse("1 2\n\n3 4\n", "p.txt").unwrap().into();
/// assert_eq!(read.points.len(), 2);
/// assert_eq!(read.origin(1), Some(Origin::Line(3)));
/// ```
#[derive(Debug, Clone, Default, PartialEq)]
pub struct InputPoints {
    /// The points, in input order; results name them by their index here.
    pub points: Vec<Point>,
    /// What the reader skipped or doubts, for the user (a header line that was skipped):
    /// the command line prints each on standard error.
    pub warnings: Vec<String>,
    origins: Origins,
    /// Each point's attributes (fields of its feature, row, shape or LAS record); empty
    /// when the input has none.
    pub attributes: Attributes,
    /// The coordinate reference system the input names, if it names one.
    pub crs: Option<Crs>,
}

impl InputPoints {
    /// Points without recorded origins.
    ///
    /// ```
    /// let read = outliner::io::input::InputPoints::new(vec![[0.0, 1.0]]);
    /// assert_eq!(read.origin(0), None);
    /// ```
    pub fn new(points: Vec<Point>) -> InputPoints {
        InputPoints {
            points,
            warnings: Vec::new(),
            origins: Origins::None,
            ..InputPoints::default()
        }
    }

    /// Where point `index` came from, when known: its line in a text input, its JSON
    /// location in GeoJSON, its vertex in a projected mesh.
    ///
    /// ```
    /// let read = outliner::io::input::InputPoints::new(vec![[0.0, 0.0]]);
    /// assert_eq!(read.origin(0), None); // not recorded
    /// assert_eq!(read.origin(1), None); // no such point
    /// ```
    pub fn origin(&self, index: usize) -> Option<Origin> {
        if index >= self.points.len() {
            return None;
        }
        match &self.origins {
            Origins::None | Origins::Image(_) => None,
            Origins::Lines(lines) => lines.get(index).map(Origin::Line),
            Origins::Json(locations) => locations.get(index).map(Origin::Place),
            Origins::Vertices(parts) => Some(Origin::Place(mesh::part_origin(parts, index))),
            #[cfg(feature = "gis")]
            Origins::Records(records) => records
                .get(index)
                .map(|r| Origin::Place(format!("point record {r}"))),
            #[cfg(feature = "gis")]
            Origins::Shapes(shapes) => shapes
                .get(index)
                .map(|s| Origin::Place(format!("shape {s}"))),
            #[cfg(feature = "gis")]
            Origins::Features(features) => features
                .get(index)
                .map(|f| Origin::Place(format!("feature {f}"))),
        }
    }

    /// The points `kept` (indices into these, increasing) with their origins and
    /// attributes: point `k` of the result is point `kept[k]` here (one group of a
    /// `--group-by`). The CRS comes along; warnings, which are about the whole input, do not.
    ///
    /// ```
    /// use outliner::io::input::{InputPoints, Origin};
    /// let read: InputPoints = outliner::io::text::parse("0 0\n1 1\n2 2\n", "p.txt").unwrap().into();
    /// let part = read.subset(&[0, 2]);
    /// assert_eq!(part.points, [[0.0, 0.0], [2.0, 2.0]]);
    /// assert_eq!(part.origin(1), Some(Origin::Line(3)));
    /// ```
    pub fn subset(&self, kept: &[usize]) -> InputPoints {
        fn rows<T: Copy>(v: &[T], kept: &[usize]) -> Vec<T> {
            kept.iter().filter_map(|&i| v.get(i).copied()).collect()
        }
        let origins = match &self.origins {
            Origins::Lines(lines) => Origins::Lines(lines.pick(kept)),
            Origins::Json(locations) => Origins::Json(locations.pick(kept)),
            #[cfg(feature = "gis")]
            Origins::Records(records) => Origins::Records(rows(records, kept)),
            #[cfg(feature = "gis")]
            Origins::Shapes(shapes) => Origins::Shapes(rows(shapes, kept)),
            #[cfg(feature = "gis")]
            Origins::Features(features) => Origins::Features(rows(features, kept)),
            // Mesh vertices and image points carry no attributes, so they are never
            // grouped: their places are told by the whole input only.
            Origins::None | Origins::Vertices(_) | Origins::Image(_) => Origins::None,
        };
        InputPoints {
            points: rows(&self.points, kept),
            warnings: Vec::new(),
            origins,
            attributes: self.attributes.subset(kept),
            crs: self.crs.clone(),
        }
    }

    /// What reading an image input found: its size, level and foreground, and the
    /// outline whose vertices are the points (see [`ImageRead`]); `None` for other inputs.
    ///
    /// ```
    /// let read = outliner::io::input::InputPoints::new(vec![[0.0, 0.0]]);
    /// assert!(read.image().is_none());
    /// ```
    pub fn image(&self) -> Option<&ImageRead> {
        match &self.origins {
            Origins::Image(read) => Some(read),
            _ => None,
        }
    }

    /// The points of a projected mesh (point `i` is vertex `i`).
    ///
    /// ```
    /// use outliner::io::input::{InputPoints, Origin};
    /// use outliner::io::mesh::{Mesh, Plane};
    /// let read = InputPoints::projected(&Mesh::unit_cube(), Plane::Xy);
    /// assert_eq!(read.origin(7), Some(Origin::Place("vertex 7".into())));
    /// ```
    pub fn projected(mesh: &Mesh, plane: Plane) -> InputPoints {
        InputPoints {
            points: mesh.project(plane),
            warnings: Vec::new(),
            origins: Origins::Vertices(mesh.parts.clone()),
            ..InputPoints::default()
        }
    }
}

impl From<TextPoints> for InputPoints {
    fn from(read: TextPoints) -> InputPoints {
        let warnings = read
            .header
            .map(|(line, header)| format!("skipped line {line} as a header: \"{header}\""))
            .into_iter()
            .collect();
        InputPoints {
            points: read.points,
            warnings,
            origins: Origins::Lines(read.lines),
            attributes: read.attributes,
            crs: read.geographic.then_some(Crs::Epsg(4326)),
        }
    }
}

impl From<geojson_read::GeoJsonPoints> for InputPoints {
    fn from(read: geojson_read::GeoJsonPoints) -> InputPoints {
        InputPoints {
            points: read.points,
            warnings: Vec::new(),
            origins: Origins::Json(read.locations),
            attributes: read.attributes,
            crs: read.crs,
        }
    }
}

/// Why an input gave no points. Every variant names the input (a path, or `<stdin>`).
///
/// ```
/// use outliner::io::input::{read_bytes, InputError, InputFormat, InputOptions};
/// let err = read_bytes(b"{}", "a.geojson", None, InputFormat::GeoJson, &InputOptions::default());
/// let err = err.unwrap_err();
/// assert!(matches!(err, InputError::GeoJson { .. }));
/// assert_eq!(err.to_string(), "a.geojson: top level: missing \"type\"");
/// ```
#[derive(Debug, thiserror::Error)]
pub enum InputError {
    /// The input could not be read at all.
    #[error("{input}: {error}")]
    Io {
        /// The path, or `<stdin>`.
        input: String,
        /// What the operating system said.
        #[source]
        error: std::io::Error,
    },
    /// Text points could not be read (the error names the input and the line).
    #[error(transparent)]
    Text(#[from] TextError),
    /// GeoJSON could not be read.
    #[error("{input}: {error}")]
    GeoJson {
        /// The path, or `<stdin>`.
        input: String,
        /// What was wrong, and where in the document.
        #[source]
        error: GeoJsonError,
    },
    /// An OBJ file could not be read.
    #[cfg(feature = "mesh")]
    #[error("{input}: {error}")]
    Obj {
        /// The path, or `<stdin>`.
        input: String,
        /// What was wrong.
        #[source]
        error: super::obj_read::ObjError,
    },
    /// A glTF file could not be read.
    #[cfg(feature = "mesh")]
    #[error("{input}: {error}")]
    Gltf {
        /// The path, or `<stdin>`.
        input: String,
        /// What was wrong.
        #[source]
        error: super::gltf_read::GltfError,
    },
    /// A mesh gave no points (a cut that misses it, a bad spacing).
    #[error("{input}: {error}")]
    Mesh {
        /// The path, or `<stdin>`.
        input: String,
        /// What was wrong.
        #[source]
        error: MeshError,
    },
    /// An image could not be read or gave no points.
    #[error("{input}: {error}")]
    Image {
        /// The path, or `<stdin>`.
        input: String,
        /// What was wrong.
        #[source]
        error: ImageError,
    },
    /// The input would give more points than the budget allows.
    #[error(transparent)]
    Budget(#[from] BudgetError),
    /// Well-known text could not be read (the error names the line and column).
    #[error("{input}: {error}")]
    Wkt {
        /// The path, or `<stdin>`.
        input: String,
        /// What was wrong, and where.
        #[source]
        error: super::wkt_read::WktError,
    },
    /// A LAS or LAZ file could not be read.
    #[cfg(feature = "gis")]
    #[error("{input}: {error}")]
    Las {
        /// The path, or `<stdin>`.
        input: String,
        /// What was wrong, and where.
        #[source]
        error: super::las_read::LasError,
    },
    /// A shapefile could not be read.
    #[cfg(feature = "gis")]
    #[error("{input}: {error}")]
    Shapefile {
        /// The path, or `<stdin>`.
        input: String,
        /// What was wrong, and where.
        #[source]
        error: super::shapefile_read::ShapefileError,
    },
    /// A FlatGeobuf file could not be read.
    #[cfg(feature = "gis")]
    #[error("{input}: {error}")]
    FlatGeobuf {
        /// The path, or `<stdin>`.
        input: String,
        /// What was wrong, and where.
        #[source]
        error: super::fgb_read::FgbError,
    },
    /// The input is empty, or in a format outliner does not read (named).
    #[error("{input}: {what}")]
    Unreadable {
        /// The path, or `<stdin>`.
        input: String,
        /// What the input is.
        what: String,
    },
    /// The input is longer than its point budget allows ([`PointBudget::max_bytes`]).
    #[error(
        "{input}: the input is longer than {max_bytes} bytes, the most read for a point budget of {max_points}; raise the budget with --max-points N"
    )]
    TooLong {
        /// The path, or `<stdin>`.
        input: String,
        /// The most bytes read.
        max_bytes: u64,
        /// The point budget.
        max_points: u64,
    },
    /// The input was read and gave no points.
    #[error("{input}: no points in this {format} input")]
    NoPoints {
        /// The path, or `<stdin>`.
        input: String,
        /// The format's name.
        format: &'static str,
    },
    /// The format needs a feature this build does not have.
    #[error("{input}: {format} input needs outliner's `{feature}` feature")]
    Disabled {
        /// The path, or `<stdin>`.
        input: String,
        /// The format's name.
        format: &'static str,
        /// The feature.
        feature: &'static str,
    },
    /// The options contradict each other.
    #[error("{input}: {message}")]
    Options {
        /// The path, or `<stdin>`.
        input: String,
        /// What was wrong.
        message: String,
    },
}

/// Reads the points of a file; the format is `options.format`, or the one its content
/// says ([`detect`](super::detect::detect), the extension where the bytes do not tell).
/// A shapefile's `.dbf` and `.prj` are read from beside it. Errors name the file as given.
///
/// # Errors
/// [`InputError::Io`] when the file cannot be read, [`InputError::Unreadable`] for an
/// empty file or one in a format outliner does not read, and any error of [`read_bytes`].
///
/// # Example
/// ```
/// use outliner::io::input::{read_path, InputOptions};
/// let err = read_path("no/such/mask.png".as_ref(), &InputOptions::default()).unwrap_err();
/// assert!(err.to_string().starts_with("no/such/mask.png: "));
/// ```
pub fn read_path(path: &Path, options: &InputOptions) -> Result<InputPoints, InputError> {
    read_source(Source::open(path, options.budget)?, options)
}

/// The points of an opened source, in `options.format` or the one its content says.
fn read_source(mut source: Source, options: &InputOptions) -> Result<InputPoints, InputError> {
    let format = match options.format {
        Some(format) => format,
        None => source.format()?,
    };
    source.read(format, options)
}

/// Reads `bytes` in `format`, bytes that came from the file `path` when given (a glTF's
/// buffers and a shapefile's `.dbf` and `.prj` are found beside it). `input` names it in
/// errors.
///
/// # Errors
/// As [`read_bytes`].
///
/// # Example
/// ```
/// use outliner::io::input::{read_from, InputFormat, InputOptions};
/// let read = read_from(b"POINT (3 4)", "p.wkt", None, InputFormat::Wkt, &InputOptions::default()).unwrap();
/// assert_eq!(read.points, [[3.0, 4.0]]);
/// ```
pub fn read_from(
    bytes: &[u8],
    input: &str,
    path: Option<&Path>,
    format: InputFormat,
    options: &InputOptions,
) -> Result<InputPoints, InputError> {
    let base = path.and_then(Path::parent);
    let read = read_format(bytes, input, base, path, format, options)?;
    checked(read, input, format, options)
}

/// The format `detect` finds in `bytes`, or the error that names what they are.
///
/// # Errors
/// [`InputError::Unreadable`] for an empty input or a format outliner does not read.
///
/// # Example
/// ```
/// use outliner::io::input::{detect_format, InputFormat};
/// assert_eq!(detect_format(b"POINT (0 1)", "p.txt", None).unwrap(), InputFormat::Wkt);
/// let err = detect_format(b"", "p.txt", None).unwrap_err();
/// assert_eq!(err.to_string(), "p.txt: the input is empty");
/// ```
pub fn detect_format(
    bytes: &[u8],
    input: &str,
    path: Option<&Path>,
) -> Result<InputFormat, InputError> {
    detected(bytes, input, path)
}

fn detected(bytes: &[u8], input: &str, path: Option<&Path>) -> Result<InputFormat, InputError> {
    match super::detect::detect(bytes, path) {
        Detected::Format(format) => Ok(format),
        Detected::Unreadable(what) => Err(InputError::Unreadable {
            input: input.to_owned(),
            what,
        }),
    }
}

/// `read` unless it has no points and the options do not allow that, within the budget.
pub(crate) fn checked(
    read: InputPoints,
    input: &str,
    format: InputFormat,
    options: &InputOptions,
) -> Result<InputPoints, InputError> {
    // Formats whose readers cannot count ahead are at least bounded by their size; this
    // keeps what flows on within the budget.
    options.budget.check_len(input, read.points.len())?;
    if read.points.is_empty() && !options.allow_empty {
        return Err(InputError::NoPoints {
            input: input.to_owned(),
            format: format.name(),
        });
    }
    Ok(read)
}

/// Reads the points of standard input, to its end; the format is `options.format`, or
/// the one its content says. Errors name it `<stdin>`.
///
/// # Errors
/// As [`read_path`].
///
/// # Example
/// ```no_run
/// use outliner::io::input::{read_stdin, InputFormat, InputOptions};
/// # fn main() -> Result<(), Box<dyn std::error::Error>> {
/// let read = read_stdin(&InputOptions::default().with_format(InputFormat::GeoJson))?;
/// println!("{} points", read.points.len());
/// # Ok(())
/// # }
/// ```
pub fn read_stdin(options: &InputOptions) -> Result<InputPoints, InputError> {
    read_source(Source::stdin(options.budget)?, options)
}

/// Reads points from an input's bytes in `format`; `input` names it in errors and `base`
/// is the directory that a glTF file's relative buffer URIs are resolved against.
///
/// # Errors
/// The format's reader's error, wrapped with the input's name: [`InputError::Text`],
/// [`InputError::GeoJson`], [`InputError::Obj`], [`InputError::Gltf`],
/// [`InputError::Mesh`] (a cut that misses the mesh, a mesh without vertices),
/// [`InputError::Image`], [`InputError::Wkt`], `InputError::Las`,
/// `InputError::Shapefile` (a shapefile from bytes has no `.dbf`: no attributes);
/// [`InputError::Options`] for a `plane` that contains the `slice` axis;
/// [`InputError::Disabled`]; [`InputError::NoPoints`] when nothing was read, unless
/// `options.allow_empty`.
///
/// # Example
/// ```
/// use outliner::io::input::{read_bytes, InputFormat, InputOptions};
/// let options = InputOptions::default();
/// let err = read_bytes(b"\x89PNG\r\n\x1a\n", "cut.png", None, InputFormat::Image, &options);
/// assert!(err.unwrap_err().to_string().starts_with("cut.png: not a readable image: "));
/// ```
pub fn read_bytes(
    bytes: &[u8],
    input: &str,
    base: Option<&Path>,
    format: InputFormat,
    options: &InputOptions,
) -> Result<InputPoints, InputError> {
    let read = read_format(bytes, input, base, None, format, options)?;
    checked(read, input, format, options)
}

/// Reads `bytes` in `format`; `path` is the file they came from, when they did (a
/// shapefile's `.dbf` and `.prj` are beside it).
fn read_format(
    bytes: &[u8],
    input: &str,
    base: Option<&Path>,
    path: Option<&Path>,
    format: InputFormat,
    options: &InputOptions,
) -> Result<InputPoints, InputError> {
    match format {
        InputFormat::Text => {
            Ok(text::parse_bytes_columns(bytes, input, options.budget, &options.columns)?.into())
        }
        InputFormat::GeoJson => {
            geojson_read::parse(bytes)
                .map(InputPoints::from)
                .map_err(|error| InputError::GeoJson {
                    input: input.to_owned(),
                    error,
                })
        }
        InputFormat::Obj | InputFormat::Gltf => {
            let mesh = read_mesh(bytes, input, base, format, options.budget)?;
            mesh_points(&mesh, input, options)
        }
        InputFormat::Image => read_image(bytes, input, &options.image, options.budget),
        InputFormat::Wkt => read_wkt(bytes, input),
        InputFormat::Las => read_las(bytes, input, options),
        InputFormat::Shapefile => read_shapefile(bytes, input, path, options.budget),
        InputFormat::FlatGeobuf => read_fgb(bytes, input),
    }
}

fn read_wkt(bytes: &[u8], input: &str) -> Result<InputPoints, InputError> {
    let wkt_error = |error| InputError::Wkt {
        input: input.to_owned(),
        error,
    };
    let text = std::str::from_utf8(bytes).map_err(|e| {
        let before = &bytes[..e.valid_up_to()];
        wkt_error(super::wkt_read::WktError {
            line: before.iter().filter(|&&b| b == b'\n').count() + 1,
            column: 1 + before.iter().rev().take_while(|&&b| b != b'\n').count(),
            message: "not UTF-8 text".into(),
        })
    })?;
    let read = super::wkt_read::parse(text).map_err(wkt_error)?;
    Ok(InputPoints {
        points: read.points,
        origins: Origins::Lines(read.lines.into_iter().collect()),
        crs: read.crs,
        ..InputPoints::default()
    })
}

#[cfg(feature = "gis")]
fn read_las(bytes: &[u8], input: &str, options: &InputOptions) -> Result<InputPoints, InputError> {
    use super::las_read;
    let las_error = |error| InputError::Las {
        input: input.to_owned(),
        error,
    };
    let file = las_read::open(std::io::Cursor::new(bytes.to_vec())).map_err(las_error)?;
    options.budget.check(input, file.total())?;
    let read = file.read(options.classes.as_ref()).map_err(las_error)?;
    Ok(InputPoints {
        points: read.points,
        origins: Origins::Records(read.records),
        attributes: read.attributes,
        crs: read.crs,
        ..InputPoints::default()
    })
}

#[cfg(feature = "gis")]
fn read_shapefile(
    bytes: &[u8],
    input: &str,
    path: Option<&Path>,
    budget: PointBudget,
) -> Result<InputPoints, InputError> {
    let read = super::shapefile_read::read(bytes, path, budget).map_err(|error| {
        InputError::Shapefile {
            input: input.to_owned(),
            error,
        }
    })?;
    Ok(InputPoints {
        points: read.points,
        origins: Origins::Shapes(read.attributes.record_of.clone().unwrap_or_default()),
        attributes: read.attributes,
        crs: read.crs,
        ..InputPoints::default()
    })
}

#[cfg(feature = "gis")]
fn read_fgb(bytes: &[u8], input: &str) -> Result<InputPoints, InputError> {
    let read = super::fgb_read::read(bytes).map_err(|error| InputError::FlatGeobuf {
        input: input.to_owned(),
        error,
    })?;
    Ok(InputPoints {
        points: read.points,
        origins: Origins::Features(read.features),
        attributes: read.attributes,
        crs: read.crs,
        ..InputPoints::default()
    })
}

#[cfg(not(feature = "gis"))]
fn read_fgb(_bytes: &[u8], input: &str) -> Result<InputPoints, InputError> {
    Err(InputError::Disabled {
        input: input.to_owned(),
        format: "FlatGeobuf",
        feature: "gis",
    })
}

#[cfg(not(feature = "gis"))]
fn read_las(
    _bytes: &[u8],
    input: &str,
    _options: &InputOptions,
) -> Result<InputPoints, InputError> {
    Err(InputError::Disabled {
        input: input.to_owned(),
        format: "LAS",
        feature: "gis",
    })
}

#[cfg(not(feature = "gis"))]
fn read_shapefile(
    _bytes: &[u8],
    input: &str,
    _path: Option<&Path>,
    _budget: PointBudget,
) -> Result<InputPoints, InputError> {
    Err(InputError::Disabled {
        input: input.to_owned(),
        format: "shapefile",
        feature: "gis",
    })
}

#[cfg(feature = "mesh")]
fn read_mesh(
    bytes: &[u8],
    input: &str,
    base: Option<&Path>,
    format: InputFormat,
    budget: PointBudget,
) -> Result<Mesh, InputError> {
    if format == InputFormat::Obj {
        // OBJ's vertices (repeated per object that uses them) are bounded by the file's
        // size: the budget is checked on what it gives.
        super::obj_read::parse(bytes).map_err(|error| InputError::Obj {
            input: input.to_owned(),
            error,
        })
    } else {
        super::gltf_read::parse_within(bytes, base, budget).map_err(|error| InputError::Gltf {
            input: input.to_owned(),
            error,
        })
    }
}

#[cfg(not(feature = "mesh"))]
fn read_mesh(
    _bytes: &[u8],
    input: &str,
    _base: Option<&Path>,
    format: InputFormat,
    _budget: PointBudget,
) -> Result<Mesh, InputError> {
    Err(InputError::Disabled {
        input: input.to_owned(),
        format: format.name(),
        feature: "mesh",
    })
}

/// The points of a mesh under `options`: projected vertices, or a sampled cut.
///
/// # Errors
/// [`InputError::Mesh`] for a mesh without vertices or a cut that fails, and
/// [`InputError::Options`] for a `plane` that contains the `slice` axis.
///
/// # Example
/// ```
/// use outliner::io::input::{mesh_points, InputOptions};
/// use outliner::io::mesh::Mesh;
/// let options = InputOptions::default().with_slice("z=0.5".parse().unwrap()).with_spacing(2.0);
/// let read = mesh_points(&Mesh::unit_cube(), "cube.obj", &options).unwrap();
/// assert_eq!(read.points.len(), 8);
/// let wrong = options.with_plane("xz".parse().unwrap());
/// let err = mesh_points(&Mesh::unit_cube(), "cube.obj", &wrong).unwrap_err();
/// assert_eq!(err.to_string(), "cube.obj: a cut across z is projected onto xy, not xz");
/// ```
pub fn mesh_points(
    mesh: &Mesh,
    input: &str,
    options: &InputOptions,
) -> Result<InputPoints, InputError> {
    let mesh_error = |error| InputError::Mesh {
        input: input.to_owned(),
        error,
    };
    if mesh.positions.is_empty() {
        return Err(mesh_error(MeshError::NoVertices));
    }
    mesh.check_finite().map_err(mesh_error)?;
    let Some(slice) = options.slice else {
        return Ok(InputPoints::projected(
            mesh,
            options.plane.unwrap_or_default(),
        ));
    };
    let onto = Plane::across(slice.axis);
    if let Some(plane) = options.plane.filter(|&p| p != onto) {
        return Err(InputError::Options {
            input: input.to_owned(),
            message: format!(
                "a cut across {} is projected onto {onto}, not {plane}",
                slice.axis
            ),
        });
    }
    let section = mesh.slice(slice, options.spacing).map_err(mesh_error)?;
    Ok(InputPoints::new(section.points))
}

#[cfg(feature = "raster")]
fn read_image(
    bytes: &[u8],
    input: &str,
    options: &ImageOptions,
    budget: PointBudget,
) -> Result<InputPoints, InputError> {
    let image_error = |error| InputError::Image {
        input: input.to_owned(),
        error,
    };
    // The budget bounds the pixels decoded and every count of points.
    let luma = super::raster::decode(bytes, budget).map_err(image_error)?;
    let (points, read) = luma.read(options, budget).map_err(image_error)?;
    let reading = &read.reading;
    let mut warnings = Vec::new();
    if reading.border_foreground > 0.5 {
        warnings.push(format!(
            "the {} foreground covers most of the image's border, so it is probably the ground; {} to take the other side",
            reading.side(),
            if reading.bright {
                "--invert or --foreground dark"
            } else {
                "--foreground bright"
            }
        ));
    }
    Ok(InputPoints {
        points,
        warnings,
        origins: Origins::Image(Box::new(read)),
        ..InputPoints::default()
    })
}

#[cfg(not(feature = "raster"))]
fn read_image(
    _bytes: &[u8],
    input: &str,
    _options: &ImageOptions,
    _budget: PointBudget,
) -> Result<InputPoints, InputError> {
    Err(InputError::Disabled {
        input: input.to_owned(),
        format: "image",
        feature: "raster",
    })
}
