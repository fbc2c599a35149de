//! Output files: their formats by extension, writing each, and the report on standard
//! output.

use super::RunArgs;
use super::atomic::Staged;
use super::error::CliError;
use super::geometry::{Geometry, geojson_of, wkt_of};
use super::progress;
use outliner::geometry::Point;
use outliner::io::json::Output;
use outliner::io::{csv, obj, svg};
use outliner::render::{Scene, png};
use std::io::Write;
use std::path::{Path, PathBuf};

/// An output file and its format.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Target {
    /// The JSON result object.
    Json(PathBuf),
    /// A PNG picture.
    Png(PathBuf),
    /// An SVG picture.
    Svg(PathBuf),
    /// GeoJSON of the result's polygons and curves (commands that produce them).
    Geojson(PathBuf),
    /// Well-known text of the result's polygons and curves (commands that produce them).
    Wkt(PathBuf),
    /// The result's edges, one a line with both endpoints.
    Csv(PathBuf),
    /// The result's curves, rings or edges as OBJ lines over every input point.
    Obj(PathBuf),
    /// An ESRI shapefile (.shp, .shx, .dbf) of the result's polygons, else its curves.
    Shp(PathBuf),
}

impl Target {
    /// The file.
    pub fn path(&self) -> &Path {
        match self {
            Target::Json(p)
            | Target::Png(p)
            | Target::Svg(p)
            | Target::Geojson(p)
            | Target::Csv(p)
            | Target::Obj(p)
            | Target::Shp(p)
            | Target::Wkt(p) => p,
        }
    }

    /// Whether this is a GIS format (.geojson, .wkt, .shp), which needs polygons or curves.
    pub fn is_geometry(&self) -> bool {
        matches!(self, Target::Geojson(_) | Target::Wkt(_) | Target::Shp(_))
    }

    /// Whether this target is a picture (.png, .svg), drawn from the command's scene.
    pub fn is_picture(&self) -> bool {
        matches!(self, Target::Png(_) | Target::Svg(_))
    }

    /// Whether this target is written from the JSON result (.json, .csv, .obj).
    pub fn is_from_output(&self) -> bool {
        matches!(self, Target::Json(_) | Target::Csv(_) | Target::Obj(_))
    }
}

/// Refuses .geojson and .wkt outputs for a command whose result has no polygons or curves,
/// before any work is done.
pub fn check_geometry_targets(
    command: &str,
    targets: &[Target],
    produces_geometry: bool,
) -> Result<(), CliError> {
    match targets.iter().find(|t| t.is_geometry()) {
        Some(target) if !produces_geometry => Err(not_produced(command, target)),
        _ => Ok(()),
    }
}

fn not_produced(command: &str, target: &Target) -> CliError {
    let path = target.path();
    CliError::OutputNotProduced {
        path: path.display().to_string(),
        ext: extension(path),
        command: command.to_owned(),
    }
}

/// A file's extension in lower case, without the dot (empty if none).
pub fn extension(path: &Path) -> String {
    path.extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase())
        .unwrap_or_default()
}

/// The format of each output file, by extension, checked before any work is done.
pub fn targets(outputs: &[PathBuf]) -> Result<Vec<Target>, CliError> {
    outputs
        .iter()
        .map(|path| {
            let ext = extension(path);
            let shown = path.display().to_string();
            match ext.as_str() {
                "json" => Ok(Target::Json(path.clone())),
                "png" => Ok(Target::Png(path.clone())),
                "svg" => Ok(Target::Svg(path.clone())),
                "geojson" => Ok(Target::Geojson(path.clone())),
                "wkt" => Ok(Target::Wkt(path.clone())),
                "csv" => Ok(Target::Csv(path.clone())),
                "obj" => Ok(Target::Obj(path.clone())),
                "shp" => Ok(Target::Shp(path.clone())),
                _ => Err(CliError::UnknownOutput { path: shown, ext }),
            }
        })
        .collect()
}

/// Writes one result file into `staged`; .geojson and .wkt come from `geometries` (one
/// per result: per group with `--group-by`), and are refused when there are none.
#[allow(clippy::too_many_arguments)]
pub fn write_target(
    staged: &mut Staged,
    target: &Target,
    out: &Output,
    points: &[Point],
    scene: &Scene,
    geometries: &[Geometry],
    width: Option<u32>,
    height: Option<u32>,
) -> Result<(), CliError> {
    let (w, h) = scene.image_size(width, height);
    let path = target.path();
    let _stage = progress::stage(format!("writing {}", path.display()));
    // CSV and OBJ draw the lists of every group over all input points.
    let lists = || out.merged_groups();
    let bytes = match target {
        Target::Csv(_) => csv::edges(points, &edges_of(&lists())).into_bytes(),
        Target::Obj(_) => obj::lines(points, &obj_chains(&lists())).into_bytes(),
        Target::Geojson(_) | Target::Wkt(_) => {
            if geometries.is_empty() {
                return Err(not_produced(&out.command, target));
            }
            let mut text = if matches!(target, Target::Wkt(_)) {
                wkt_of(geometries)
            } else {
                geojson_of(geometries)
            };
            text.push('\n');
            text.into_bytes()
        }
        Target::Shp(_) => {
            let [geometry] = geometries else {
                return Err(not_produced(&out.command, target));
            };
            return write_shapefile(staged, path, geometry);
        }
        Target::Json(_) => return staged.write(path, |file| out.write(file)),
        Target::Png(_) => png::encode(scene, w, h).map_err(|error| CliError::Render {
            path: path.display().to_string(),
            error,
        })?,
        Target::Svg(_) => svg::to_string(scene, w, h).into_bytes(),
    };
    staged.write(path, |file| file.write_all(&bytes))
}

/// The edges a CSV file lists: the result's edges, or else the segments of what an OBJ
/// file draws (a hull's or a shape's rings, curves).
fn edges_of(out: &Output) -> Vec<[usize; 2]> {
    if let Some(edges) = &out.edges {
        return edges.clone();
    }
    obj_chains(out)
        .iter()
        .flat_map(|chain| {
            let v = &chain.vertices;
            let joins = if chain.closed && v.len() > 2 {
                v.len()
            } else {
                v.len().saturating_sub(1)
            };
            (0..joins).map(move |i| [v[i], v[(i + 1) % v.len()]])
        })
        .collect()
}

/// A shapefile holds one kind of shape: the polygons when there are any, else the curves
/// (closed ones repeat their first vertex), else the loose points.
fn write_shapefile(staged: &mut Staged, path: &Path, geometry: &Geometry) -> Result<(), CliError> {
    use outliner::io::shapefile_write::{self, Shapes};
    let shapes = if !geometry.polygons.is_empty() {
        Shapes::Polygons(geometry.polygons.clone())
    } else if !geometry.curves.is_empty() {
        Shapes::Lines(
            geometry
                .curves
                .iter()
                .map(|c| {
                    let closing = if c.closed { c.points.first() } else { None };
                    c.points.iter().chain(closing).copied().collect()
                })
                .collect(),
        )
    } else {
        Shapes::Points(geometry.points.clone())
    };
    for (temporary, part) in shapefile_write::write_temporary(path, &shapes, None)? {
        staged.adopt(temporary, part);
    }
    Ok(())
}

/// What an OBJ file draws: the curves if the result has them, else the polygons' rings,
/// else its edges.
fn obj_chains(out: &Output) -> Vec<obj::Chain> {
    if let Some(curves) = &out.curves {
        return curves
            .iter()
            .map(|c| obj::Chain {
                closed: c.closed,
                vertices: c.vertices.clone(),
            })
            .collect();
    }
    if let Some(polygons) = out.polygons.as_ref().filter(|p| !p.is_empty()) {
        return polygons
            .iter()
            .flat_map(|p| std::iter::once(&p.exterior).chain(&p.holes))
            .map(|ring| obj::Chain {
                closed: true,
                vertices: ring.clone(),
            })
            .collect();
    }
    let edges = out.edges.as_deref().unwrap_or_default();
    edges
        .iter()
        .map(|&[a, b]| obj::Chain {
            closed: false,
            vertices: vec![a, b],
        })
        .collect()
}

/// A command's result, ready to be written.
pub struct Delivery<'a> {
    /// The JSON result (also the source of CSV and OBJ).
    pub out: &'a Output,
    /// The input points.
    pub points: &'a [Point],
    /// The picture (empty when no picture is asked for).
    pub picture: &'a Scene,
    /// Polygons and curves for GeoJSON and WKT, one per result (per group with
    /// `--group-by`); none when the command has none.
    pub geometries: &'a [Geometry],
}

/// Writes every target (all or none of them), then the JSON to standard output (`--json`) or the summary line
/// (given when nothing else is asked for and `--quiet` is off).
pub fn deliver(
    targets: &[Target],
    result: &Delivery<'_>,
    args: &RunArgs,
    summary: Option<String>,
) -> Result<(), CliError> {
    let mut staged = Staged::default();
    for target in targets {
        write_target(
            &mut staged,
            target,
            result.out,
            result.points,
            result.picture,
            result.geometries,
            args.width,
            args.height,
        )?;
    }
    staged.commit()?;
    let stdout = std::io::stdout();
    let mut stdout = std::io::BufWriter::new(stdout.lock());
    if args.json {
        result.out.write(&mut stdout).map_err(CliError::stdout)?;
    } else if let Some(line) = summary {
        writeln!(stdout, "{line}").map_err(CliError::stdout)?;
    }
    stdout.flush().map_err(CliError::stdout)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn output_extensions() {
        let ok = targets(&["a.JSON".into(), "b.png".into(), "c.svg".into()]).unwrap();
        assert_eq!(ok.len(), 3);
        assert!(matches!(
            targets(&["a.csv".into(), "b.obj".into()]).unwrap()[..],
            [Target::Csv(_), Target::Obj(_)]
        ));
        let gis = targets(&["a.geojson".into(), "b.WKT".into()]).unwrap();
        assert!(gis.iter().all(Target::is_geometry));
        let err = check_geometry_targets("delaunay", &gis, false).unwrap_err();
        assert!(
            err.to_string().contains("delaunay produces no polygons"),
            "{err}"
        );
        assert!(check_geometry_targets("hull", &gis, true).is_ok());
        let err = targets(&["a.bmp".into()]).unwrap_err().to_string();
        assert!(err.contains(".json, .png, .svg"), "{err}");
    }
}
