//! The real inputs: GeoJSON, OBJ, glTF/GLB and images, read through the library and
//! through the binary, checked against what `examples/demo_data.rs` put into `data/`; and
//! malformed inputs, which must give an error naming the file and a non-zero exit, never a
//! panic.
#![cfg(feature = "cli")]

use outliner::geometry::Point;
use outliner::io::gltf_read::{self, GltfError};
use outliner::io::input::{self, InputError, InputFormat, InputOptions, InputPoints, Origin};
use outliner::io::mesh::{Axis, Mesh, Plane, Section, SlicePlane};
use outliner::io::obj_read;
use outliner::io::raster::{ImageOptions, PixelMode, Threshold};
use serde_json::{Value, json};
use std::f64::consts::TAU;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

const BIN: &str = env!("CARGO_BIN_EXE_outliner");

fn data(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("data")
        .join(name)
}

/// A fresh scratch directory for one test.
fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("inputs-{name}"));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn read(path: &Path, options: &InputOptions) -> InputPoints {
    input::read_path(path, options).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn read_error(path: &Path, options: &InputOptions) -> String {
    match input::read_path(path, options) {
        Ok(read) => panic!("{}: read {} points", path.display(), read.points.len()),
        Err(e) => e.to_string(),
    }
}

/// Runs the binary in the package directory (so `data/...` paths work and appear in
/// messages as given).
fn run(args: &[&str]) -> Output {
    Command::new(BIN)
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap()
}

fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

fn run_json(args: &[&str]) -> Value {
    let out = run(args);
    assert!(out.status.success(), "{args:?}: {}", stderr(&out));
    serde_json::from_slice(&out.stdout).unwrap()
}

/// Runs a command that must fail: non-zero exit, an `outliner: error:` line naming
/// `name`, no panic. Returns standard error.
fn run_failing(args: &[&str], name: &str) -> String {
    let out = run(args);
    let err = stderr(&out);
    assert!(!out.status.success(), "{args:?} succeeded");
    assert!(err.starts_with("outliner: error: "), "{args:?}: {err}");
    assert!(err.contains(name), "{args:?} does not name {name}: {err}");
    assert!(!err.contains("panicked"), "{args:?}: {err}");
    err
}

fn bounds(points: &[Point]) -> [f64; 4] {
    let mut b = [
        f64::INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::NEG_INFINITY,
    ];
    for p in points {
        b = [
            b[0].min(p[0]),
            b[1].min(p[1]),
            b[2].max(p[0]),
            b[3].max(p[1]),
        ];
    }
    b
}

fn close(a: [f64; 4], b: [f64; 4], tolerance: f64) -> bool {
    a.iter().zip(&b).all(|(x, y)| (x - y).abs() <= tolerance)
}

fn distance(a: Point, b: Point) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

/// Distance from `p` to the segment `a`–`b`.
fn to_segment(p: Point, a: Point, b: Point) -> f64 {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let t = (((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / (dx * dx + dy * dy)).clamp(0.0, 1.0);
    distance(p, [a[0] + t * dx, a[1] + t * dy])
}

fn to_ring(p: Point, ring: &[Point]) -> f64 {
    (0..ring.len())
        .map(|i| to_segment(p, ring[i], ring[(i + 1) % ring.len()]))
        .fold(f64::INFINITY, f64::min)
}

/// The plan of `data/building.obj`, in (x, z).
const L: [Point; 6] = [
    [0.0, 0.0],
    [42.0, 0.0],
    [42.0, 14.0],
    [16.0, 14.0],
    [16.0, 30.0],
    [0.0, 30.0],
];

/// The area of the L's convex hull: the L (844) plus the triangle cut off by the hull.
const L_HULL_AREA: f64 = 42.0 * 14.0 + 16.0 * 16.0 + 0.5 * 26.0 * 16.0;

/// Shoelace area of a ring (signed: counter-clockwise positive).
fn area(ring: &[Point]) -> f64 {
    let n = ring.len();
    (0..n)
        .map(|i| {
            let (a, b) = (ring[i], ring[(i + 1) % n]);
            a[0] * b[1] - b[0] * a[1]
        })
        .sum::<f64>()
        / 2.0
}

fn curve_points(section: &Section, k: usize) -> Vec<Point> {
    section.curves[k]
        .vertices
        .iter()
        .map(|&i| section.points[i])
        .collect()
}

// ---------------------------------------------------------------- GeoJSON

#[test]
fn geojson_gives_points_and_the_vertices_of_every_geometry() {
    let dir = scratch("geojson");
    let path = dir.join("parcels.geojson");
    let doc = json!({
        "type": "FeatureCollection",
        "features": [
            {"type": "Feature", "properties": {"id": 1},
             "geometry": {"type": "MultiPoint", "coordinates": [[1, 1], [9, 1, 120.5]]}},
            {"type": "Feature", "properties": {"id": 2},
             "geometry": {"type": "Polygon", "coordinates": [
                 [[0, 0], [10, 0], [10, 10], [0, 10], [0, 0]],
                 [[4, 4], [4, 6], [6, 6], [6, 4], [4, 4]]]}},
            {"type": "Feature", "properties": null, "geometry": null},
            {"type": "Feature", "properties": {},
             "geometry": {"type": "GeometryCollection", "geometries": [
                 {"type": "LineString", "coordinates": [[12, 0], [12, 10]]},
                 {"type": "MultiPolygon", "coordinates": [[[[20, 0], [21, 0], [21, 1], [20, 0]]]]}]}}
        ]
    });
    std::fs::write(&path, doc.to_string()).unwrap();
    let got = read(&path, &InputOptions::default());
    // 2 + (4 + 4) ring vertices without their closing repeats + 2 + 3.
    assert_eq!(got.points.len(), 15);
    assert_eq!(got.points[1], [9.0, 1.0]); // the elevation is dropped
    assert_eq!(
        got.origin(6),
        Some(Origin::Place(
            "features[1].geometry.coordinates[1][0]".into()
        ))
    );
    assert_eq!(
        got.origin(14).unwrap().to_string(),
        "features[3].geometry.geometries[1].coordinates[0][0][2]"
    );

    // Through the binary: the hull of everything, no duplicates (ring closures skipped).
    // These coordinates are planar: GeoJSON is taken as longitude/latitude unless told
    // otherwise (and 21° of longitude is too wide for one local projection).
    let v = run_json(&["hull", path.to_str().unwrap(), "--json", "--planar"]);
    assert_eq!(v["input"]["points"], 15);
    assert_eq!(v["input"]["duplicates"], json!([]));
    // Hull (0,0) (21,0) (21,1) (12,10) (0,10): the 21 × 10 box less the corner (21,1)
    // (21,10) (12,10).
    assert_eq!(v["stats"]["area"], 21.0 * 10.0 - 0.5 * 9.0 * 9.0);

    // A .json extension is GeoJSON too; --format overrides any extension.
    let renamed = dir.join("parcels.txt");
    std::fs::copy(&path, &renamed).unwrap();
    let v = run_json(&[
        "delaunay",
        renamed.to_str().unwrap(),
        "--format",
        "geojson",
        "--json",
        "--planar",
    ]);
    assert_eq!(v["input"]["points"], 15);
}

#[test]
fn geojson_errors_name_the_file_and_the_json_location() {
    let dir = scratch("geojson-errors");
    let bad = dir.join("bad.geojson");
    std::fs::write(
        &bad,
        r#"{"type": "FeatureCollection", "features": [
            {"type": "Feature", "geometry": {"type": "Point", "coordinates": [0, 0]}},
            {"type": "Feature", "geometry": {"type": "LineString",
             "coordinates": [[0, 0], [1, 1], [2, "two"]]}}]}"#,
    )
    .unwrap();
    let shown = bad.display().to_string();
    let expected = format!(
        "{shown}: features[1].geometry.coordinates[2][1]: expected a number, found the string \"two\""
    );
    assert_eq!(read_error(&bad, &InputOptions::default()), expected);
    let err = run_failing(&["hull", &shown], &shown);
    assert!(err.contains(&expected), "{err}");

    let short = dir.join("short.geojson");
    std::fs::write(
        &short,
        r#"{"type": "MultiPoint", "coordinates": [[0, 0], [5]]}"#,
    )
    .unwrap();
    let err = run_failing(&["hull", short.to_str().unwrap()], "short.geojson");
    assert!(
        err.contains("coordinates[1]: a position needs at least two numbers, found 1"),
        "{err}"
    );

    // JSON cannot hold NaN, but it can hold 1e300, which is triangulated like any finite
    // number.
    let huge = dir.join("huge.geojson");
    std::fs::write(
        &huge,
        r#"{"type": "MultiPoint", "coordinates": [[0, 0], [1, 1], [1e300, 2]]}"#,
    )
    .unwrap();
    let out = run(&["delaunay", huge.to_str().unwrap()]);
    assert!(out.status.success(), "{}", stderr(&out));
    // Beyond f64 (1e400) the JSON itself is rejected, with its line and column.
    std::fs::write(
        &huge,
        "{\"type\": \"Point\",\n \"coordinates\": [1e400, 0]}",
    )
    .unwrap();
    let err = run_failing(&["delaunay", huge.to_str().unwrap()], "huge.geojson");
    assert!(err.contains("invalid JSON at line 2, column"), "{err}");

    for (name, bytes) in [
        ("empty.geojson", &b""[..]),
        (
            "truncated.geojson",
            br#"{"type": "FeatureCollection", "features": [{"type": "Fea"#,
        ),
        ("garbage.geojson", b"\x00\xff\xfe PK\x03\x04 not json"),
        (
            "topology.geojson",
            br#"{"type": "Topology", "objects": {}}"#,
        ),
    ] {
        let path = dir.join(name);
        std::fs::write(&path, bytes).unwrap();
        let err = read_error(&path, &InputOptions::default());
        assert!(err.starts_with(&path.display().to_string()), "{err}");
        run_failing(&["hull", path.to_str().unwrap()], name);
    }
}

// ---------------------------------------------------------------- OBJ

fn building() -> Mesh {
    obj_read::parse(&std::fs::read(data("building.obj")).unwrap()).unwrap()
}

#[test]
fn obj_projections_have_the_model_extent() {
    let mesh = building();
    assert_eq!((mesh.positions.len(), mesh.triangles.len()), (18, 32));
    let path = data("building.obj");
    let footprint = read(&path, &InputOptions::default().with_plane(Plane::Xz));
    assert_eq!(footprint.points.len(), 18);
    assert_eq!(bounds(&footprint.points), [0.0, 0.0, 42.0, 30.0]);
    for p in &footprint.points {
        assert!(L.contains(p), "{p:?} is not a corner of the L");
    }
    assert_eq!(
        footprint.origin(17),
        Some(Origin::Place("vertex 17".into()))
    );
    let front = read(&path, &InputOptions::default()); // xy: x and the height
    assert_eq!(bounds(&front.points), [0.0, 0.0, 42.0, 10.0]);
    let side = read(&path, &InputOptions::default().with_plane(Plane::Yz));
    assert_eq!(bounds(&side.points), [0.0, 0.0, 10.0, 30.0]);

    // Through the binary: each corner three times (y = 0, 4, 10), the hull of the L.
    let v = run_json(&["hull", "data/building.obj", "--plane", "xz", "--json"]);
    assert_eq!(v["input"]["points"], 18);
    assert_eq!(v["input"]["unique"], 6);
    assert_eq!(v["input"]["duplicates"].as_array().unwrap().len(), 12);
    assert_eq!(v["stats"]["area"], L_HULL_AREA);
    assert_eq!(v["hull"].as_array().unwrap().len(), 5); // the reflex corner is inside
}

#[test]
fn obj_slice_at_mid_height_samples_the_l_outline() {
    let mesh = building();
    for height in [5.0, 4.0, 0.5, 9.999] {
        // 4 is a storey line: the cut passes exactly through vertices.
        let cut = SlicePlane {
            axis: Axis::Y,
            value: height,
        };
        let section = mesh.slice(cut, Some(0.5)).unwrap();
        assert_eq!(section.curves.len(), 1, "y = {height}");
        assert!(section.curves[0].closed);
        assert_eq!(section.curves[0].vertices.len(), section.points.len());
        assert_eq!(section.edges.len(), section.points.len());
        for p in &section.points {
            assert!(to_ring(*p, &L) < 1e-9, "y = {height}: {p:?} is off the L");
        }
        for corner in L {
            assert!(section.points.contains(&corner), "y = {height}: {corner:?}");
        }
        let ring = curve_points(&section, 0);
        assert!((area(&ring).abs() - 844.0).abs() < 1e-9, "y = {height}");
        for w in ring.windows(2) {
            assert!(distance(w[0], w[1]) <= 0.5 + 1e-9);
        }
        // The perimeter is 144: at least 288 samples at spacing 0.5.
        assert!(section.points.len() >= 288, "{}", section.points.len());
    }
    // The default spacing is 1/200 of the bounding-box diagonal, √(42² + 10² + 30²).
    let section = mesh.slice("y=5".parse().unwrap(), None).unwrap();
    let spacing = (42.0f64 * 42.0 + 100.0 + 900.0).sqrt() / 200.0;
    let ring = curve_points(&section, 0);
    let longest = (0..ring.len())
        .map(|i| distance(ring[i], ring[(i + 1) % ring.len()]))
        .fold(0.0, f64::max);
    assert!(
        longest <= spacing + 1e-12 && longest > 0.9 * spacing,
        "{longest}"
    );

    // Through the binary: the same outline, its hull the L's.
    let v = run_json(&["hull", "data/building.obj", "--slice", "y=5", "--json"]);
    assert_eq!(
        v["input"]["points"].as_u64().unwrap() as usize,
        section.points.len()
    );
    assert_eq!(v["input"]["duplicates"], json!([]));
    assert!((v["stats"]["area"].as_f64().unwrap() - L_HULL_AREA).abs() < 1e-9);
    let v = run_json(&[
        "hull",
        "data/building.obj",
        "--slice",
        "y=5",
        "--slice-spacing",
        "2",
        "--json",
    ]);
    let coarse = v["input"]["points"].as_u64().unwrap();
    assert!((72..=100).contains(&coarse), "{coarse}");

    let err = run_failing(
        &["hull", "data/building.obj", "--slice", "y=20"],
        "data/building.obj",
    );
    assert!(
        err.contains("the plane y=20 misses the mesh (its y runs from 0 to 10)"),
        "{err}"
    );
    let err = run_failing(
        &[
            "hull",
            "data/building.obj",
            "--slice",
            "y=5",
            "--plane",
            "xy",
        ],
        "data/building.obj",
    );
    assert!(
        err.contains("a cut across y is projected onto xz, not xy"),
        "{err}"
    );
}

// ---------------------------------------------------------------- glTF

#[test]
fn gltf_and_glb_give_the_transformed_tower() {
    let gltf = gltf_read::parse(&std::fs::read(data("tower.gltf")).unwrap(), None).unwrap();
    let glb = gltf_read::parse(&std::fs::read(data("tower.glb")).unwrap(), None).unwrap();
    assert_eq!(gltf, glb);
    assert_eq!((gltf.positions.len(), gltf.triangles.len()), (16, 32));
    // Rotated 90° about y, doubled in height, moved to (100, 0, 50).
    let [lo, hi] = gltf.bounding_box().unwrap();
    let world = [lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]];
    let expected = [92.0, 0.0, 38.0, 108.0, 12.0, 62.0];
    assert!(
        world
            .iter()
            .zip(&expected)
            .all(|(a, b)| (a - b).abs() < 1e-4),
        "{world:?}"
    );
    assert_eq!(
        gltf.vertex_origin(3).unwrap(),
        "node 1 mesh 0 primitive 0 vertex 3"
    );

    for file in ["tower.gltf", "tower.glb"] {
        let footprint = read(&data(file), &InputOptions::default().with_plane(Plane::Xz));
        assert!(close(
            bounds(&footprint.points),
            [92.0, 38.0, 108.0, 62.0],
            1e-4
        ));
    }

    // The cut at half height: the outline and the courtyard, both closed.
    let section = gltf.slice("y=6".parse().unwrap(), Some(1.0)).unwrap();
    assert_eq!(section.curves.len(), 2);
    let mut areas: Vec<f64> = (0..2)
        .map(|k| {
            assert!(section.curves[k].closed);
            area(&curve_points(&section, k)).abs()
        })
        .collect();
    areas.sort_by(f64::total_cmp);
    assert!(
        (areas[0] - 72.0).abs() < 1e-3 && (areas[1] - 384.0).abs() < 1e-3,
        "{areas:?}"
    );
    let court = curve_points(
        &section,
        if area(&curve_points(&section, 0)).abs() < 100.0 {
            0
        } else {
            1
        },
    );
    assert!(close(bounds(&court), [97.0, 44.0, 103.0, 56.0], 1e-4));

    for file in ["data/tower.gltf", "data/tower.glb"] {
        let v = run_json(&["hull", file, "--plane", "xz", "--json"]);
        assert_eq!(v["input"]["points"], 16);
        assert!((v["stats"]["area"].as_f64().unwrap() - 384.0).abs() < 1e-3);
        let v = run_json(&["delaunay", file, "--slice", "y=6", "--json"]);
        assert!(v["input"]["points"].as_u64().unwrap() > 100);
    }
}

#[test]
fn gltf_external_buffers_are_read_next_to_the_file() {
    let dir = scratch("gltf-external");
    let mut doc: Value =
        serde_json::from_slice(&std::fs::read(data("tower.gltf")).unwrap()).unwrap();
    let uri = doc["buffers"][0]["uri"].as_str().unwrap().to_owned();
    let payload = uri.split_once(',').unwrap().1;
    let bin = gltf_read::base64_decode(payload).unwrap();
    std::fs::write(dir.join("tower data.bin"), &bin).unwrap();
    doc["buffers"][0]["uri"] = "tower%20data.bin".into();
    let path = dir.join("tower.gltf");
    std::fs::write(&path, doc.to_string()).unwrap();
    let external = read(&path, &InputOptions::default().with_plane(Plane::Xz));
    let embedded = read(
        &data("tower.gltf"),
        &InputOptions::default().with_plane(Plane::Xz),
    );
    assert_eq!(external.points, embedded.points);

    std::fs::remove_file(dir.join("tower data.bin")).unwrap();
    let err = read_error(&path, &InputOptions::default());
    assert!(
        err.contains("buffer 0: ") && err.contains("tower data.bin"),
        "{err}"
    );
}

/// A glTF document with one primitive whose attributes are `attributes`, its accessor 0 a
/// `VEC3` `FLOAT` of three vertices in an embedded buffer of `declared` bytes (36 real).
fn gltf_with(attributes: Value, declared: usize) -> String {
    let mut bytes = Vec::new();
    for v in [0.0f32, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0] {
        bytes.extend(v.to_le_bytes());
    }
    json!({
        "asset": {"version": "2.0"},
        "buffers": [{"byteLength": declared,
                     "uri": format!("data:application/octet-stream;base64,{}", gltf_read::base64_encode(&bytes))}],
        "bufferViews": [{"buffer": 0, "byteLength": declared}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                       "min": [0, 0, 0], "max": [1, 0, 1]}],
        "meshes": [{"primitives": [{"attributes": attributes}]}],
        "nodes": [{"mesh": 0}],
        "scenes": [{"nodes": [0]}]
    })
    .to_string()
}

#[test]
fn malformed_meshes_are_errors_naming_the_file() {
    let dir = scratch("meshes");
    let tower = std::fs::read(data("tower.gltf")).unwrap();
    let glb = std::fs::read(data("tower.glb")).unwrap();
    let obj = std::fs::read(data("building.obj")).unwrap();
    let cases: Vec<(&str, Vec<u8>, &str)> = vec![
        ("empty.obj", vec![], "the input is empty"),
        ("comments.obj", b"# nothing\n".to_vec(), "no vertices"),
        (
            "garbage.obj",
            b"v 1 2 zz\nf 1 2 3\n".to_vec(),
            "OBJ line 1: ",
        ),
        (
            "bad-face.obj",
            b"v 0 0 0\nv 1 0 0\nf 1 2 9\n".to_vec(),
            "OBJ line 3: vertex index 9 is past the 2 vertices",
        ),
        // Cut in the middle of the vertex list: faces point past the end.
        (
            "truncated.obj",
            [&obj[..300], b"\nf 1 2 18\n"].concat(),
            "OBJ line ",
        ),
        ("empty.gltf", vec![], "the input is empty"),
        (
            "truncated.gltf",
            tower[..tower.len() / 2].to_vec(),
            "not a valid glTF file",
        ),
        (
            "truncated.glb",
            glb[..600].to_vec(),
            "not a valid glTF file",
        ),
        (
            "header.glb",
            b"glTF\x02\0\0\0\x04\0\0\0".to_vec(),
            "not a valid GLB file",
        ),
        (
            "garbage.glb",
            b"\x00\x01\x02\x03garbage".to_vec(),
            "not a valid glTF file",
        ),
        (
            "normals-only.gltf",
            gltf_with(json!({"NORMAL": 0}), 36).into_bytes(),
            "no vertex positions: meshes[0].primitives[0] has no POSITION attribute",
        ),
        (
            "short-buffer.gltf",
            gltf_with(json!({"POSITION": 0}), 48).into_bytes(),
            "buffer 0: holds 36 bytes, but its byteLength is 48",
        ),
        (
            "no-meshes.gltf",
            br#"{"asset": {"version": "2.0"}}"#.to_vec(),
            "no vertex positions",
        ),
    ];
    for (name, bytes, message) in &cases {
        let path = dir.join(name);
        std::fs::write(&path, bytes).unwrap();
        let shown = path.display().to_string();
        let err = read_error(&path, &InputOptions::default());
        assert!(err.starts_with(&format!("{shown}: ")), "{name}: {err}");
        assert!(err.contains(message), "{name}: {err}");
        let cli = run_failing(&["delaunay", &shown], &shown);
        assert!(cli.contains(message), "{name}: {cli}");
    }
    // The library's own check of accessor ranges (the crate's validation passes this).
    let ok = gltf_with(json!({"POSITION": 0}), 36);
    assert_eq!(
        gltf_read::parse(ok.as_bytes(), None)
            .unwrap()
            .positions
            .len(),
        3
    );
    let past = ok.replace("\"count\":3", "\"count\":4");
    assert!(matches!(
        gltf_read::parse(past.as_bytes(), None),
        Err(GltfError::Accessor { accessor: 0, .. }) | Err(GltfError::Parse(_))
    ));
    // Points and lines only: no triangles to cut.
    let lines = std::fs::write(dir.join("lines.obj"), "v 0 0 0\nv 1 1 1\nl 1 2\n");
    lines.unwrap();
    let err = run_failing(
        &[
            "hull",
            dir.join("lines.obj").to_str().unwrap(),
            "--slice",
            "z=0.5",
        ],
        "lines.obj",
    );
    assert!(
        err.contains("misses the mesh") || err.contains("no triangles"),
        "{err}"
    );
}

// ---------------------------------------------------------------- images

/// The mask's circles in y-up points: (centre, radius).
const OUTER: (Point, f64) = ([127.5, 127.5], 100.0);
const HOLE: (Point, f64) = ([127.5, 151.5], 45.0);

fn off_circle(p: Point, (centre, radius): (Point, f64)) -> f64 {
    (distance(p, centre) - radius).abs()
}

#[test]
fn mask_boundary_is_both_circles_y_up() {
    let path = data("mask.png");
    let boundary = read(&path, &InputOptions::default());
    let (mut outer, mut hole) = (0, 0);
    for &p in &boundary.points {
        let (a, b) = (off_circle(p, OUTER), off_circle(p, HOLE));
        assert!(a.min(b) <= 1.5, "{p:?} is on neither circle");
        if a <= 1.5 {
            outer += 1;
        } else {
            hole += 1;
        }
    }
    // About 2π·r·(4/π) pixels per circle of radius r (a digital circle's 4-connected
    // boundary has ≈ 4√2·r/… pixels; loosely: between 4r and 8r).
    assert!((400..=800).contains(&outer), "{outer}");
    assert!((180..=360).contains(&hole), "{hole}");

    let fill = read(
        &path,
        &InputOptions::default().with_image(ImageOptions::default().with_pixels(PixelMode::Fill)),
    );
    let ring_area = TAU / 2.0 * (100.0f64.powi(2) - 45.0f64.powi(2));
    let n = fill.points.len() as f64;
    assert!((n / ring_area - 1.0).abs() < 0.01, "{n} vs {ring_area}");
    let strided = read(
        &path,
        &InputOptions::default().with_image(
            ImageOptions::default()
                .with_pixels(PixelMode::Fill)
                .with_stride(4),
        ),
    );
    let m = strided.points.len() as f64;
    assert!((m * 16.0 / ring_area - 1.0).abs() < 0.03, "{m}");
    assert!(
        strided
            .points
            .iter()
            .all(|p| (p[0] as usize).is_multiple_of(4))
    );

    // A fixed threshold near white keeps only the solid inside; inverted, the dark parts.
    let high = read(
        &path,
        &InputOptions::default()
            .with_image(ImageOptions::default().with_threshold(Threshold::Value(250.0))),
    );
    assert!(
        high.points
            .iter()
            .all(|&p| off_circle(p, OUTER).min(off_circle(p, HOLE)) <= 1.5)
    );
    let inverted = read(
        &path,
        &InputOptions::default().with_image(
            ImageOptions::default()
                .with_foreground(outliner::io::raster::Foreground::Dark)
                .with_pixels(PixelMode::Blobs),
        ),
    );
    // The black ground (touching the border) and the hole.
    assert_eq!(inverted.points.len(), 2);
    assert!(
        inverted.points.iter().any(|&p| distance(p, HOLE.0) < 0.1),
        "{:?}",
        inverted.points
    );

    // Through the binary: the hull is the outer circle.
    let v = run_json(&["hull", "data/mask.png", "--json"]);
    assert_eq!(
        v["input"]["points"].as_u64().unwrap() as usize,
        boundary.points.len()
    );
    let hull_area = v["stats"]["area"].as_f64().unwrap();
    assert!(
        (hull_area / (TAU / 2.0 * 1e4) - 1.0).abs() < 0.02,
        "{hull_area}"
    );
}

#[test]
fn dots_give_one_blob_per_dot_at_its_centre() {
    let centres: Vec<Point> = (0..48)
        .map(|k| {
            let theta = TAU * k as f64 / 48.0;
            let r = 85.0 * (1.0 + 0.2 * (3.0 * theta).cos());
            // Drawn at row 119.5 − r sin θ of a 240-row image: y up, 239 − row.
            [159.5 + r * theta.cos(), 119.5 + r * theta.sin()]
        })
        .collect();
    let options = InputOptions::default().with_image(
        ImageOptions::default()
            .with_foreground(outliner::io::raster::Foreground::Dark)
            .with_pixels(PixelMode::Blobs),
    );
    let blobs = read(&data("dots.png"), &options);
    assert_eq!(blobs.points.len(), 48);
    for c in &centres {
        let nearest = blobs
            .points
            .iter()
            .map(|&p| distance(p, *c))
            .fold(f64::INFINITY, f64::min);
        assert!(nearest < 0.5, "no blob at {c:?} ({nearest})");
    }

    let v = run_json(&[
        "delaunay",
        "data/dots.png",
        "--invert",
        "--pixels",
        "blobs",
        "--json",
    ]);
    assert_eq!(v["input"]["points"], 48);
    // Without --invert the border (white paper) is taken for the background: the dots.
    let v = run_json(&["hull", "data/dots.png", "--pixels", "blobs", "--json"]);
    assert_eq!(v["input"]["points"], 48);
}

#[test]
fn jpeg_input_reads_like_the_png() {
    let dir = scratch("jpeg");
    let mask = image::open(data("mask.png")).unwrap().to_luma8();
    let path = dir.join("mask.jpg");
    mask.save(&path).unwrap();
    let boundary = read(&path, &InputOptions::default());
    assert!(boundary.points.len() > 600);
    for &p in &boundary.points {
        assert!(
            off_circle(p, OUTER).min(off_circle(p, HOLE)) <= 2.5,
            "{p:?}"
        );
    }
    let v = run_json(&["hull", path.to_str().unwrap(), "--json"]);
    assert!(v["input"]["points"].as_u64().unwrap() > 600);
}

/// A PNG whose header says `width × height`, with valid CRCs, and no pixel data (an
/// empty data chunk).
fn png_header_only(width: u32, height: u32) -> Vec<u8> {
    fn crc32(bytes: &[u8]) -> u32 {
        let mut crc = !0u32;
        for &b in bytes {
            crc ^= u32::from(b);
            for _ in 0..8 {
                crc = if crc & 1 == 1 {
                    (crc >> 1) ^ 0xEDB8_8320
                } else {
                    crc >> 1
                };
            }
        }
        !crc
    }
    let mut ihdr = b"IHDR".to_vec();
    ihdr.extend(width.to_be_bytes());
    ihdr.extend(height.to_be_bytes());
    ihdr.extend([8, 0, 0, 0, 0]); // 8-bit greyscale
    let mut out = b"\x89PNG\r\n\x1a\n".to_vec();
    out.extend(13u32.to_be_bytes());
    out.extend(&ihdr);
    out.extend(crc32(&ihdr).to_be_bytes());
    // An empty zlib stream as the only data chunk.
    let mut idat = b"IDAT".to_vec();
    idat.extend([0x78, 0x9c, 0x03, 0x00, 0x00, 0x00, 0x00, 0x01]);
    out.extend(8u32.to_be_bytes());
    out.extend(&idat);
    out.extend(crc32(&idat).to_be_bytes());
    out.extend(0u32.to_be_bytes());
    out.extend(b"IEND");
    out.extend(crc32(b"IEND").to_be_bytes());
    out
}

#[test]
fn malformed_images_are_errors_naming_the_file() {
    let dir = scratch("images");
    let mask = std::fs::read(data("mask.png")).unwrap();
    let black = {
        let mut bytes = std::io::Cursor::new(Vec::new());
        image::GrayImage::new(8, 8)
            .write_to(&mut bytes, image::ImageFormat::Png)
            .unwrap();
        bytes.into_inner()
    };
    let cases: Vec<(&str, Vec<u8>, &str)> = vec![
        ("empty.png", vec![], "the input is empty"),
        (
            "garbage.png",
            b"\x01\x02garbage, not an image".to_vec(),
            "not a readable image",
        ),
        (
            "truncated.png",
            mask[..mask.len() / 2].to_vec(),
            "not a readable image",
        ),
        ("zero.png", png_header_only(0, 0), "image"),
        ("zero-width.png", png_header_only(0, 7), "image"),
        (
            "truncated.jpg",
            b"\xff\xd8\xff\xe0\x00\x10JFIF\x00".to_vec(),
            "not a readable image",
        ),
        ("black.png", black, "no foreground pixels"),
    ];
    for (name, bytes, message) in &cases {
        let path = dir.join(name);
        std::fs::write(&path, bytes).unwrap();
        let shown = path.display().to_string();
        let err = read_error(&path, &InputOptions::default());
        assert!(err.starts_with(&format!("{shown}: ")), "{name}: {err}");
        assert!(err.contains(message), "{name}: {err}");
        let cli = run_failing(&["hull", &shown], &shown);
        assert!(cli.contains(message), "{name}: {cli}");
    }
    // The all-black image has foreground when inverted: all 64 pixels are boundary or
    // inside.
    let v = run_json(&[
        "hull",
        dir.join("black.png").to_str().unwrap(),
        "--invert",
        "--pixels",
        "fill",
        "--json",
    ]);
    assert_eq!(v["input"]["points"], 64);
    // With a stride of 16 only pixel (0, 0) of the 8 × 8 image is on the lattice.
    let v = run_json(&[
        "hull",
        dir.join("black.png").to_str().unwrap(),
        "--invert",
        "--pixels",
        "fill",
        "--stride",
        "16",
        "--json",
    ]);
    assert_eq!(v["input"]["points"], 1);
}

// ---------------------------------------------------------------- command line

#[test]
fn options_that_do_not_apply_are_rejected() {
    for (args, message) in [
        (
            vec!["hull", "data/mask.png", "--slice", "z=1"],
            "--slice applies to mesh inputs",
        ),
        (
            vec!["hull", "data/footprint.txt", "--plane", "xz"],
            "--plane applies to mesh inputs",
        ),
        (
            vec!["hull", "data/building.obj", "--invert"],
            "--invert applies to image inputs",
        ),
        (
            vec!["hull", "data/mask.png", "--stride", "2"],
            "--stride applies to --pixels fill",
        ),
    ] {
        let err = run_failing(&args, args[1]);
        assert!(err.contains(message), "{args:?}: {err}");
    }
    // Values clap checks itself.
    for args in [
        vec!["hull", "data/building.obj", "--plane", "xw"],
        vec!["hull", "data/building.obj", "--slice", "y"],
        vec!["hull", "data/building.obj", "--slice", "w=1"],
        vec!["hull", "data/mask.png", "--threshold", "256"],
        vec!["hull", "data/mask.png", "--pixels", "edges"],
        vec!["hull", "data/mask.png", "--pixels", "fill", "--stride", "0"],
    ] {
        let out = run(&args);
        assert!(!out.status.success(), "{args:?}");
        assert!(!stderr(&out).contains("panicked"), "{args:?}");
    }
}

#[test]
fn every_command_reads_every_format() {
    for command in ["delaunay", "voronoi", "hull"] {
        for args in [
            vec!["data/mask.png"],
            vec!["data/dots.png", "--invert", "--pixels", "blobs"],
            vec!["data/building.obj", "--slice", "y=5"],
            vec!["data/tower.glb", "--plane", "xz"],
        ] {
            let mut full = vec![command];
            full.extend(&args);
            full.push("--quiet");
            let out = run(&full);
            assert!(out.status.success(), "{full:?}: {}", stderr(&out));
        }
    }
    // The library entry point with a format forced on bytes.
    let read = input::read_bytes(
        br#"{"type": "Point", "coordinates": [3, 4]}"#,
        "<stdin>",
        None,
        InputFormat::GeoJson,
        &InputOptions::default(),
    )
    .unwrap();
    assert_eq!(read.points, [[3.0, 4.0]]);
    assert!(matches!(
        input::read_bytes(
            b"",
            "x.obj",
            None,
            InputFormat::Obj,
            &InputOptions::default()
        ),
        Err(InputError::Obj { .. })
    ));
}

/// End to end, with the reconstruction commands: what the bundled inputs are for.
#[test]
fn the_bundled_inputs_reconstruct() {
    // The dotted outline: the crust joins the 48 dots into one closed curve.
    let v = run_json(&[
        "crust",
        "data/dots.png",
        "--invert",
        "--pixels",
        "blobs",
        "--json",
    ]);
    let curves = v["curves"].as_array().unwrap();
    assert_eq!(curves.len(), 1, "{curves:?}");
    assert_eq!(curves[0]["closed"], true);
    assert_eq!(curves[0]["vertices"].as_array().unwrap().len(), 48);

    // The mask: the optimal α-shape of its boundary pixels is the ring, hole included.
    let v = run_json(&["alpha", "data/mask.png", "--optimal", "--json"]);
    let polygons = v["polygons"].as_array().unwrap();
    assert_eq!(polygons.len(), 1);
    assert_eq!(polygons[0]["holes"].as_array().unwrap().len(), 1);
    let ring_area = TAU / 2.0 * (100.0f64.powi(2) - 45.0f64.powi(2));
    let got = v["stats"]["area"].as_f64().unwrap();
    assert!((got / ring_area - 1.0).abs() < 0.02, "{got}");

    // The building's cut: NN-crust recovers the L outline as one closed curve.
    let v = run_json(&["nn-crust", "data/building.obj", "--slice", "y=5", "--json"]);
    let curves = v["curves"].as_array().unwrap();
    assert_eq!(curves.len(), 1);
    assert_eq!(curves[0]["closed"], true);
}

/// An 8 × 8 grey JPEG whose frame header declares `width` × `height` instead: its
/// few hundred bytes hold the header of a large image and the data of a small one.
fn jpeg_declaring(width: u16, height: u16) -> Vec<u8> {
    use image::ImageEncoder;
    let mut bytes = Vec::new();
    image::codecs::jpeg::JpegEncoder::new_with_quality(&mut bytes, 90)
        .write_image(&[128; 64], 8, 8, image::ExtendedColorType::L8)
        .unwrap();
    // The baseline frame header: FF C0, length, precision, height, width.
    let sof = bytes.windows(2).position(|w| w == [0xFF, 0xC0]).unwrap();
    bytes[sof + 5..sof + 7].copy_from_slice(&height.to_be_bytes());
    bytes[sof + 7..sof + 9].copy_from_slice(&width.to_be_bytes());
    bytes
}

#[test]
fn image_bombs_are_refused_before_allocating() {
    use outliner::io::budget::PointBudget;
    use outliner::io::raster::{ImageError, ImageOptions, Luma, PixelMode, decode};
    // 20000² declared in a few dozen bytes: refused from the header, nothing decoded, with
    // the point budget's error and message.
    let budget = PointBudget::default();
    let dir = scratch("bombs");
    for (name, bytes) in [
        ("huge.png", png_header_only(20_000, 20_000)),
        ("huge.jpg", jpeg_declaring(20_000, 20_000)),
    ] {
        match decode(&bytes, budget) {
            Err(ImageError::Budget(over)) => {
                assert_eq!((over.count, over.max), (400_000_000, 100_000_000), "{name}");
            }
            other => panic!("{name}: {other:?}"),
        }
        let path = dir.join(name);
        std::fs::write(&path, &bytes).unwrap();
        let shown = path.display().to_string();
        let cli = run_failing(&["alpha", &shown], &shown);
        assert!(
            cli.contains(&format!(
                "{shown}: the image's 20000 × 20000 pixels: 400000000 points is more than the point budget of 100000000;"
            )) && cli.contains("crop the input")
                && cli.contains("--max-points N"),
            "{cli}"
        );
        // A budget below the pixels refuses smaller images too.
        let cli = run_failing(&["alpha", &shown, "--max-points", "399999999"], &shown);
        assert!(cli.contains("point budget of 399999999"), "{cli}");
    }
    // Within a raised budget the PNG's header is read on, and its missing pixels are the
    // error.
    let shown = dir.join("huge.png").display().to_string();
    let cli = run_failing(&["alpha", &shown, "--max-points", "400000000"], &shown);
    assert!(cli.contains("not a readable image"), "{cli}");
    // A checkerboard: every pixel is on the boundary and the outline has about two
    // vertices per pixel; both are counted against the budget before anything is built.
    let board = Luma::new(
        400,
        300,
        (0..400 * 300)
            .map(|i| if (i % 400 + i / 400) % 2 == 0 { 255 } else { 0 })
            .collect(),
    );
    for (pixels, what, at_least) in [
        (PixelMode::Outline, "the outline", 200_000),
        (PixelMode::Boundary, "the boundary pixels", 60_000),
        (PixelMode::Fill, "the foreground pixels", 60_000),
    ] {
        let options = ImageOptions::default().with_pixels(pixels);
        match board.points(&options, PointBudget::new(at_least - 1)) {
            Err(ImageError::Budget(over)) => {
                assert_eq!(over.input, what);
                assert!(over.count >= at_least, "{what}: {}", over.count);
            }
            other => panic!("{what}: {other:?}"),
        }
        let smooth = ImageOptions::default().with_smooth(1);
        if pixels == PixelMode::Outline {
            match board.outline(&smooth, PointBudget::new(at_least * 2 - 1)) {
                Err(ImageError::Budget(over)) => assert_eq!(over.input, "the smoothed outline"),
                other => panic!("smoothed: {other:?}"),
            }
        }
    }
}
