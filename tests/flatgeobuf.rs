//! FlatGeobuf input: files written here with the `flatgeobuf` crate's writer are read back
//! (points and vertices of every geometry, properties as attributes, the CRS), through the
//! library and the binary, with and without a spatial index; damaged files name the
//! feature.
#![cfg(feature = "cli")]

use flatgeobuf::geozero::error::Result as GeozeroResult;
use flatgeobuf::geozero::{ColumnValue, GeomProcessor, GeozeroGeometry, PropertyProcessor};
use flatgeobuf::{ColumnType, FgbCrs, FgbWriter, FgbWriterOptions, GeometryType};
use outliner::geometry::Point;
use outliner::io::crs::Crs;
use outliner::io::input::{self, InputOptions};
use serde_json::{Value, json};
use std::path::{Path, PathBuf};
use std::process::Command;

const BIN: &str = env!("CARGO_BIN_EXE_outliner");

fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("fgb-{name}"));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// A geometry to write: loose points, or one polygon ring (closed by repeating its first
/// vertex, as FlatGeobuf stores rings).
enum Shape {
    Points(Vec<Point>),
    Ring(Vec<Point>),
}

impl GeozeroGeometry for &Shape {
    fn process_geom<P: GeomProcessor>(&self, p: &mut P) -> GeozeroResult<()> {
        match self {
            Shape::Points(points) => {
                p.multipoint_begin(points.len(), 0)?;
                for (i, q) in points.iter().enumerate() {
                    p.xy(q[0], q[1], i)?;
                }
                p.multipoint_end(0)
            }
            Shape::Ring(ring) => {
                p.polygon_begin(true, 1, 0)?;
                p.linestring_begin(false, ring.len() + 1, 0)?;
                for (i, q) in ring.iter().chain(ring.first()).enumerate() {
                    p.xy(q[0], q[1], i)?;
                }
                p.linestring_end(false, 0)?;
                p.polygon_end(true, 0)
            }
        }
    }
}

/// Writes `features` (a shape, a name, a height) with an EPSG code.
fn write(path: &Path, features: &[(Shape, &str, f64)], index: bool) {
    let options = FgbWriterOptions {
        write_index: index,
        // Mixed geometry types: each feature says its own.
        detect_type: false,
        promote_to_multi: false,
        crs: FgbCrs {
            code: 3067,
            ..FgbCrs::default()
        },
        ..FgbWriterOptions::default()
    };
    let mut fgb = FgbWriter::create_with_options("test", GeometryType::Unknown, options).unwrap();
    fgb.add_column("name", ColumnType::String, |_, _| {});
    fgb.add_column("height", ColumnType::Double, |_, _| {});
    for (shape, name, height) in features {
        fgb.add_feature_geom(shape, |feature| {
            feature
                .property(0, "name", &ColumnValue::String(name))
                .unwrap();
            feature
                .property(1, "height", &ColumnValue::Double(*height))
                .unwrap();
        })
        .unwrap();
    }
    let mut bytes = Vec::new();
    fgb.write(&mut bytes).unwrap();
    std::fs::write(path, bytes).unwrap();
}

fn square(x: f64, y: f64) -> Vec<Point> {
    vec![[x, y], [x + 10.0, y], [x + 10.0, y + 10.0], [x, y + 10.0]]
}

fn features() -> Vec<(Shape, &'static str, f64)> {
    vec![
        (
            Shape::Points(vec![[500.0, 500.0], [503.0, 501.0], [501.0, 504.0]]),
            "trees",
            12.5,
        ),
        (Shape::Ring(square(600.0, 500.0)), "hall", 8.0),
        (Shape::Ring(square(600.0, 520.0)), "hall", 9.0),
    ]
}

fn stdout_of(args: &[&str]) -> String {
    let out = Command::new(BIN).args(args).output().unwrap();
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

#[test]
fn points_properties_and_crs_read_back() {
    let dir = scratch("read");
    let path = dir.join("city.fgb");
    write(&path, &features(), false);
    let read = input::read_path(&path, &InputOptions::default()).unwrap();
    // 3 loose points, then two rings of 4 corners and their closing repeats.
    assert_eq!(read.points.len(), 3 + 5 + 5);
    assert_eq!(
        read.points[3..8],
        [&square(600.0, 500.0)[..], &[[600.0, 500.0]]].concat()[..]
    );
    assert_eq!(read.crs, Some(Crs::Epsg(3067)));
    assert_eq!(read.attributes.value("name", 0), Some(json!("trees")));
    assert_eq!(read.attributes.value("height", 12), Some(json!(9.0)));
    assert_eq!(read.origin(4).unwrap().to_string(), "feature 1");

    // Through the binary, told by its content whatever the name.
    let renamed = dir.join("city.bin");
    std::fs::copy(&path, &renamed).unwrap();
    let out: Value =
        serde_json::from_str(&stdout_of(&["hull", renamed.to_str().unwrap(), "--json"])).unwrap();
    assert_eq!(out["input"]["points"], 13);
    assert_eq!(out["input"]["unique"], 11);
    let geo = dir.join("by-name.geojson");
    stdout_of(&[
        "hull",
        path.to_str().unwrap(),
        "--group-by",
        "name",
        "-o",
        geo.to_str().unwrap(),
    ]);
    let geojson: Value = serde_json::from_str(&std::fs::read_to_string(&geo).unwrap()).unwrap();
    let names: Vec<(Value, Value)> = geojson["features"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| {
            (
                f["properties"]["name"].clone(),
                f["properties"]["points"].clone(),
            )
        })
        .collect();
    assert_eq!(
        names,
        [(json!("hall"), json!(10)), (json!("trees"), json!(3))]
    );
    // The projected CRS goes to the output's legacy crs member.
    assert_eq!(
        geojson["crs"]["properties"]["name"],
        "urn:ogc:def:crs:EPSG::3067"
    );
}

#[test]
fn a_file_with_a_spatial_index_reads_every_feature() {
    let dir = scratch("index");
    let path = dir.join("indexed.fgb");
    write(&path, &features(), true);
    let read = input::read_path(&path, &InputOptions::default()).unwrap();
    assert_eq!(read.points.len(), 13);
    let mut heights: Vec<f64> = (0..read.points.len())
        .filter_map(|i| read.attributes.value("height", i)?.as_f64())
        .collect();
    heights.sort_by(f64::total_cmp);
    heights.dedup();
    assert_eq!(heights, [8.0, 9.0, 12.5]);
}

#[test]
fn damaged_files_name_the_feature() {
    let dir = scratch("damaged");
    let path = dir.join("city.fgb");
    write(&path, &features(), false);
    let bytes = std::fs::read(&path).unwrap();
    let cut = dir.join("cut.fgb");
    std::fs::write(&cut, &bytes[..bytes.len() - 7]).unwrap();
    let out = Command::new(BIN)
        .args(["hull", cut.to_str().unwrap()])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("cut.fgb: feature 2: "), "{err}");
    assert!(!err.contains("panicked"), "{err}");
    let header = dir.join("header.fgb");
    std::fs::write(&header, &bytes[..20]).unwrap();
    let out = Command::new(BIN)
        .args(["hull", header.to_str().unwrap()])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("header.fgb: header: "), "{err}");
}
