//! `--group-by` through the binary: one result per group equal to running the group
//! alone, indices into the whole input, group values and counts on every feature, LAS
//! classes and point sources, errors that name the group.
#![cfg(feature = "cli")]

use outliner::geometry::Point;
use serde_json::{Value, json};
use std::path::Path;

#[path = "support/cli.rs"]
mod cli;
use cli::{run, run_ok as ok, scratch};

fn error(args: &[&str]) -> String {
    let out = run(args);
    assert_eq!(out.status.code(), Some(1), "{args:?}");
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    assert!(!stderr.contains("panicked"), "{stderr}");
    stderr
}

fn read_json(path: &Path) -> Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

/// A ring of `n` points around `centre` with a bite out of it, plus scattered inner
/// points: enough for an α-shape with a concave side.
fn district(centre: Point, n: usize, seed: u64) -> Vec<Point> {
    let mut state = seed;
    let mut next = move || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    (0..n)
        .map(|_| {
            let angle = next() * std::f64::consts::TAU;
            let r = 200.0 * next().sqrt();
            let bite = if angle.cos() > 0.7 { 0.4 } else { 1.0 };
            [
                centre[0] + r * bite * angle.cos(),
                centre[1] + r * angle.sin(),
            ]
        })
        .collect()
}

/// A GeoJSON feature with a MultiPoint of `points` and `properties`.
fn feature(points: &[Point], properties: Value) -> Value {
    json!({
        "type": "Feature",
        "properties": properties,
        "geometry": {"type": "MultiPoint", "coordinates": points},
    })
}

fn collection(features: Vec<Value>) -> String {
    json!({"type": "FeatureCollection", "features": features}).to_string()
}

/// The geometry of each feature of a FeatureCollection.
fn geometries(geojson: &Value) -> Vec<Value> {
    geojson["features"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f["geometry"].clone())
        .collect()
}

#[test]
fn three_districts_give_the_results_of_each_district_alone() {
    let dir = scratch("districts");
    // Metric coordinates (outside the longitude/latitude range): planar. Each district
    // is two features, listed out of key order and interleaved, so that groups gather
    // points from several records in input order.
    let names = ["south", "east", "north"];
    let centres = [[5000.0, 1000.0], [9000.0, 3000.0], [5000.0, 6000.0]];
    let parts: Vec<Vec<Point>> = (0..6)
        .map(|k| district(centres[k % 3], 150, k as u64 + 1))
        .collect();
    let features: Vec<Value> = parts
        .iter()
        .enumerate()
        .map(|(k, p)| feature(p, json!({"district": names[k % 3], "block": k})))
        .collect();
    let all = dir.join("all.geojson");
    std::fs::write(&all, collection(features.clone())).unwrap();
    let (geo, js) = (dir.join("all-out.geojson"), dir.join("all-out.json"));
    let args = ["alpha", "--radius", "40"];
    ok(&[
        &args[..],
        &[all.to_str().unwrap(), "--group-by", "district"],
        &["-o", geo.to_str().unwrap(), "-o", js.to_str().unwrap()],
    ]
    .concat());
    let grouped = read_json(&geo);
    let report = read_json(&js);
    assert_eq!(report["group_by"], "district");
    assert_eq!(report["input"]["points"], 900);
    let keys: Vec<&Value> = report["groups"]
        .as_array()
        .unwrap()
        .iter()
        .map(|g| &g["key"])
        .collect();
    assert_eq!(keys, [&json!("east"), &json!("north"), &json!("south")]);
    // The input's points, in input order, to check the group's indices against.
    let input: Vec<Point> = parts.iter().flatten().copied().collect();
    let mut features_seen = 0;
    for (g, name) in ["east", "north", "south"].iter().enumerate() {
        let k = names.iter().position(|n| n == name).unwrap();
        let alone_in = dir.join(format!("{name}.geojson"));
        std::fs::write(
            &alone_in,
            collection(vec![features[k].clone(), features[k + 3].clone()]),
        )
        .unwrap();
        let (alone_geo, alone_js) = (
            dir.join(format!("{name}-out.geojson")),
            dir.join(format!("{name}-out.json")),
        );
        ok(&[
            &args[..],
            &[alone_in.to_str().unwrap()],
            &[
                "-o",
                alone_geo.to_str().unwrap(),
                "-o",
                alone_js.to_str().unwrap(),
            ],
        ]
        .concat());
        let alone = read_json(&alone_geo);
        let alone_features = geometries(&alone);
        let n = alone_features.len();
        assert_eq!(
            geometries(&grouped)[features_seen..features_seen + n],
            alone_features[..],
            "{name}: the group's features differ from the district run alone"
        );
        for f in &grouped["features"].as_array().unwrap()[features_seen..features_seen + n] {
            assert_eq!(f["properties"]["district"], *name);
            assert_eq!(f["properties"]["points"], 300);
            assert_eq!(f["properties"]["method"], "alpha");
        }
        features_seen += n;
        // Indices: the group's are positions in the whole input; the district alone's
        // are positions in its own file. Both name the same points.
        let group = &report["groups"][g];
        let own = read_json(&alone_js);
        assert_eq!(group["points"], 300);
        let alone_points: Vec<Point> = [&parts[k][..], &parts[k + 3][..]].concat();
        let ring = |polygon: &Value, points: &[Point]| -> Vec<Point> {
            polygon["exterior"]
                .as_array()
                .unwrap()
                .iter()
                .map(|i| points[i.as_u64().unwrap() as usize])
                .collect()
        };
        let grouped_rings: Vec<Vec<Point>> = group["polygons"]
            .as_array()
            .unwrap()
            .iter()
            .map(|p| ring(p, &input))
            .collect();
        let alone_rings: Vec<Vec<Point>> = own["polygons"]
            .as_array()
            .unwrap()
            .iter()
            .map(|p| ring(p, &alone_points))
            .collect();
        assert!(!grouped_rings.is_empty());
        assert_eq!(grouped_rings, alone_rings, "{name}");
        assert_eq!(group["stats"]["area"], own["stats"]["area"]);
    }
    assert_eq!(features_seen, grouped["features"].as_array().unwrap().len());
}

#[test]
fn one_input_feature_brings_its_properties() {
    let dir = scratch("one-feature");
    let path = dir.join("park.geojson");
    let points = district([3000.0, 3000.0], 60, 9);
    std::fs::write(
        &path,
        collection(vec![feature(
            &points,
            json!({"name": "park", "method": "survey"}),
        )]),
    )
    .unwrap();
    let out = dir.join("hull.geojson");
    ok(&["hull", path.to_str().unwrap(), "-o", out.to_str().unwrap()]);
    let properties = &read_json(&out)["features"][0]["properties"];
    assert_eq!(properties["name"], "park");
    // The method's own keys win over an input property of the same name.
    assert_eq!(properties["method"], "hull");
    // Several features: no single record's properties come along.
    let two = dir.join("two.geojson");
    let half = points.len() / 2;
    std::fs::write(
        &two,
        collection(vec![
            feature(&points[..half], json!({"name": "a"})),
            feature(&points[half..], json!({"name": "b"})),
        ]),
    )
    .unwrap();
    ok(&["hull", two.to_str().unwrap(), "-o", out.to_str().unwrap()]);
    assert!(
        read_json(&out)["features"][0]["properties"]
            .get("name")
            .is_none()
    );
    // Grouped by a field that is unique per feature: each group is one feature.
    ok(&[
        "hull",
        two.to_str().unwrap(),
        "--group-by",
        "name",
        "-o",
        out.to_str().unwrap(),
    ]);
    let names: Vec<Value> = read_json(&out)["features"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f["properties"]["name"].clone())
        .collect();
    assert_eq!(names, [json!("a"), json!("b")]);
}

/// A LAS tile made with the `las` crate (LAZ when the path ends in `.laz`): two buildings (class 6) from two flight lines
/// (point source 1 and 2), ground (class 2) around them from source 3.
fn las_tile(path: &Path) -> usize {
    let mut builder = las::Builder::from((1, 4));
    builder.point_format = las::point::Format::new(6).unwrap();
    builder.point_format.is_compressed = path.extension().is_some_and(|e| e == "laz");
    let scale = las::Transform {
        scale: 0.001,
        offset: 0.0,
    };
    builder.transforms = las::Vector {
        x: scale,
        y: scale,
        z: scale,
    };
    let header = builder.into_header().unwrap();
    let mut writer = las::Writer::from_path(path, header).unwrap();
    let mut n = 0;
    let mut put = |points: Vec<Point>, class: u8, source: u16| {
        for p in points {
            let point = las::Point {
                x: p[0],
                y: p[1],
                classification: las::point::Classification::new(class).unwrap(),
                point_source_id: source,
                gps_time: Some(0.0),
                ..las::Point::default()
            };
            writer.write_point(point).unwrap();
            n += 1;
        }
    };
    put(district([1000.0, 1000.0], 80, 1), 6, 1);
    put(district([1600.0, 1000.0], 80, 2), 6, 2);
    put(
        district([1300.0, 1300.0], 200, 3)
            .iter()
            .map(|p| [p[0] * 1.5 - 650.0, p[1]])
            .collect(),
        2,
        3,
    );
    writer.close().unwrap();
    n
}

#[test]
fn a_las_tile_gives_one_footprint_per_class_and_per_point_source() {
    let dir = scratch("las");
    let tile = dir.join("tile.las");
    let n = las_tile(&tile);
    let out = dir.join("classes.geojson");
    ok(&[
        "hull",
        tile.to_str().unwrap(),
        "--group-by",
        "classification",
        "-o",
        out.to_str().unwrap(),
    ]);
    let classes = read_json(&out);
    let features = classes["features"].as_array().unwrap();
    let keys: Vec<(Value, Value)> = features
        .iter()
        .map(|f| {
            (
                f["properties"]["classification"].clone(),
                f["properties"]["points"].clone(),
            )
        })
        .collect();
    assert_eq!(keys, [(json!(2), json!(200)), (json!(6), json!(160))]);
    let sources = ok(&[
        "hull",
        tile.to_str().unwrap(),
        "--group-by",
        "point_source_id",
        "--json",
    ]);
    let sources: Value = serde_json::from_str(&sources).unwrap();
    let groups = sources["groups"].as_array().unwrap();
    assert_eq!(
        groups.iter().map(|g| g["key"].clone()).collect::<Vec<_>>(),
        [json!(1), json!(2), json!(3)]
    );
    assert_eq!(
        groups
            .iter()
            .map(|g| g["points"].as_u64().unwrap())
            .sum::<u64>() as usize,
        n
    );
    // Source 2's hull names points 80..160 of the tile.
    let hull: Vec<u64> = groups[1]["hull"]
        .as_array()
        .unwrap()
        .iter()
        .map(|i| i.as_u64().unwrap())
        .collect();
    assert!(hull.iter().all(|i| (80..160).contains(i)), "{hull:?}");
    // The summary names each group.
    let summary = ok(&[
        "hull",
        tile.to_str().unwrap(),
        "--group-by",
        "classification",
    ]);
    assert!(
        summary.contains("classification=2: hull: 200 points"),
        "{summary}"
    );
    assert!(
        summary.contains("hull: 2 groups by classification, 360 points"),
        "{summary}"
    );
}

#[test]
fn csv_columns_group_and_errors_name_the_group_or_the_fields() {
    let dir = scratch("csv");
    let csv = dir.join("p.csv");
    std::fs::write(
        &csv,
        "x,y,id\n0,0,a\n1,0,a\n0,1,a\n1,1,a\n10,10,b\n11,10,b\n5,5,c\n6,6,c\n",
    )
    .unwrap();
    let err = error(&[
        "alpha",
        "--optimal",
        csv.to_str().unwrap(),
        "--group-by",
        "id",
    ]);
    assert!(err.contains("group id=b: "), "{err}");
    assert!(err.contains("p.csv"), "{err}");
    let out: Value = serde_json::from_str(&ok(&[
        "hull",
        csv.to_str().unwrap(),
        "--group-by",
        "id",
        "--json",
    ]))
    .unwrap();
    let hulls: Vec<Value> = out["groups"]
        .as_array()
        .unwrap()
        .iter()
        .map(|g| g["hull"].clone())
        .collect();
    assert_eq!(hulls, [json!([0, 1, 3, 2]), json!([4, 5]), json!([6, 7])]);
    let geo = dir.join("p.geojson");
    std::fs::write(
        &geo,
        collection(vec![feature(
            &[[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]],
            json!({"kind": 1}),
        )]),
    )
    .unwrap();
    let err = error(&["hull", geo.to_str().unwrap(), "--group-by", "district"]);
    assert!(
        err.contains("--group-by district: no such field (the input has kind)"),
        "{err}"
    );
    let txt = dir.join("p.txt");
    std::fs::write(&txt, "0 0\n1 0\n0 1\n").unwrap();
    let err = error(&["hull", txt.to_str().unwrap(), "--group-by", "id"]);
    assert!(
        err.contains("p.txt: --group-by id: the input has no header line"),
        "{err}"
    );
    let wkt = dir.join("p.wkt");
    std::fs::write(&wkt, "MULTIPOINT ((0 0), (1 0), (0 1))").unwrap();
    let err = error(&["hull", wkt.to_str().unwrap(), "--group-by", "id"]);
    assert!(err.contains("has no attributes"), "{err}");
    // A shapefile of groups: one record per group's polygon, its value and count in the .dbf.
    let shp = dir.join("out.shp");
    ok(&[
        "hull",
        csv.to_str().unwrap(),
        "--group-by",
        "id",
        "-o",
        shp.to_str().unwrap(),
    ]);
    let records =
        shapefile::read_as::<_, shapefile::Polygon, shapefile::dbase::Record>(&shp).unwrap();
    let square = records
        .iter()
        .find(|(_, record)| {
            matches!(record.get("id"), Some(shapefile::dbase::FieldValue::Character(Some(v))) if v == "a")
        })
        .expect("a record for group a");
    assert!(
        matches!(square.1.get("points"), Some(shapefile::dbase::FieldValue::Numeric(Some(n))) if *n == 4.0),
        "{:?}",
        square.1
    );
    let area: f64 = square
        .0
        .rings()
        .iter()
        .map(|ring| {
            let p = ring.points();
            (0..p.len())
                .map(|i| {
                    let (a, b) = (&p[i], &p[(i + 1) % p.len()]);
                    a.x * b.y - b.x * a.y
                })
                .sum::<f64>()
                / 2.0
        })
        .sum::<f64>();
    assert!(
        (area.abs() - 1.0).abs() < 1e-12,
        "group a's hull is the unit square: {area}"
    );
}

/// The keys and point counts of a grouped run's JSON, and the type-kept values of `field`
/// on the GeoJSON features it writes.
fn keys_and_properties(input: &Path, field: &str, out: &Path) -> (Vec<Value>, Vec<Value>) {
    let json: Value = serde_json::from_str(&ok(&[
        "hull",
        input.to_str().unwrap(),
        "--group-by",
        field,
        "--json",
        "-o",
        out.to_str().unwrap(),
    ]))
    .unwrap();
    let keys = json["groups"]
        .as_array()
        .unwrap()
        .iter()
        .map(|g| g["key"].clone())
        .collect();
    let properties = read_json(out)["features"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f["properties"][field].clone())
        .collect();
    (keys, properties)
}

/// Three points around `(x, 0)`: a triangle, so every group has a hull.
fn triangle_at(x: f64) -> Vec<Point> {
    vec![[x, 0.0], [x + 1.0, 0.0], [x, 1.0]]
}

#[test]
fn group_keys_keep_their_type_numbers_by_value_strings_by_bytes() {
    let dir = scratch("types");
    let out = dir.join("out.geojson");
    // CSV: a column of numbers is numbers, one with a code written with a leading zero
    // stays text, and so does a column with a word in it.
    let csv = dir.join("p.csv");
    let mut text = String::from("x,y,zone,code,name\n");
    for (x, zone, code, name) in [
        (0.0, "10", "010", "b10"),
        (5.0, "2", "2", "b2"),
        (9.0, "2.5", "1", "b2"),
    ] {
        for p in triangle_at(x) {
            text.push_str(&format!("{},{},{zone},{code},{name}\n", p[0], p[1]));
        }
    }
    std::fs::write(&csv, text).unwrap();
    let (keys, properties) = keys_and_properties(&csv, "zone", &out);
    assert_eq!(keys, [json!(2), json!(2.5), json!(10)]);
    assert_eq!(properties, keys);
    let (keys, properties) = keys_and_properties(&csv, "code", &out);
    assert_eq!(keys, [json!("010"), json!("1"), json!("2")]);
    assert_eq!(properties, keys);
    let (keys, _) = keys_and_properties(&csv, "name", &out);
    assert_eq!(keys, [json!("b10"), json!("b2")]);
    // GeoJSON: numbers as numbers, strings that look like numbers as strings.
    let geo = dir.join("p.geojson");
    let features = [(0.0, 10, "10"), (5.0, 2, "2"), (9.0, 1, "1")]
        .iter()
        .map(|&(x, n, s)| feature(&triangle_at(x), json!({"n": n, "s": s})))
        .collect();
    std::fs::write(&geo, collection(features)).unwrap();
    let (keys, properties) = keys_and_properties(&geo, "n", &out);
    assert_eq!(keys, [json!(1), json!(2), json!(10)]);
    assert_eq!(properties, keys);
    let (keys, properties) = keys_and_properties(&geo, "s", &out);
    assert_eq!(keys, [json!("1"), json!("10"), json!("2")]);
    assert_eq!(properties, keys);
    // A shapefile: a numeric .dbf field by value, a character one by bytes.
    let shp = dir.join("in.shp");
    let table = shapefile::dbase::TableWriterBuilder::new()
        .add_numeric_field("zone".try_into().unwrap(), 10, 0)
        .add_character_field("label".try_into().unwrap(), 10);
    let mut writer = shapefile::Writer::from_path(&shp, table).unwrap();
    for (x, zone) in [(0.0, 10.0), (5.0, 2.0), (9.0, 1.0)] {
        let shape = shapefile::Multipoint::new(
            triangle_at(x)
                .iter()
                .map(|p| shapefile::Point { x: p[0], y: p[1] })
                .collect(),
        );
        let mut record = shapefile::dbase::Record::default();
        record.insert(
            "zone".into(),
            shapefile::dbase::FieldValue::Numeric(Some(zone)),
        );
        record.insert(
            "label".into(),
            shapefile::dbase::FieldValue::Character(Some(format!("{zone}"))),
        );
        writer.write_shape_and_record(&shape, &record).unwrap();
    }
    drop(writer);
    let (keys, properties) = keys_and_properties(&shp, "zone", &out);
    let numbers: Vec<f64> = keys.iter().map(|k| k.as_f64().unwrap()).collect();
    assert_eq!(numbers, [1.0, 2.0, 10.0]);
    assert!(properties.iter().all(Value::is_number), "{properties:?}");
    let (keys, properties) = keys_and_properties(&shp, "label", &out);
    assert_eq!(keys, [json!("1"), json!("10"), json!("2")]);
    assert_eq!(properties, keys);
}

#[test]
fn a_missing_group_field_names_the_option_the_input_and_the_fields_there_are() {
    let dir = scratch("missing");
    let csv = dir.join("p.csv");
    std::fs::write(&csv, "x,y,district\n0,0,a\n1,0,a\n0,1,a\n").unwrap();
    let geo = dir.join("p.geojson");
    let features = vec![feature(
        &triangle_at(0.0),
        json!({"district": "a", "kind": 1}),
    )];
    std::fs::write(&geo, collection(features)).unwrap();
    let shp = dir.join("p.shp");
    ok(&[
        "hull",
        csv.to_str().unwrap(),
        "--group-by",
        "district",
        "-o",
        shp.to_str().unwrap(),
    ]);
    let las = dir.join("p.las");
    las_tile(&las);
    for (input, fields) in [
        (&csv, "x, y, district"),
        (&geo, "district, kind"),
        (&shp, "id, district, method, points"),
        (&las, "classification, point_source_id"),
    ] {
        let err = error(&["hull", input.to_str().unwrap(), "--group-by", "nope"]);
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(err.contains(input.to_str().unwrap()), "{err}");
        assert!(err.contains("--group-by nope: no such field"), "{err}");
        assert!(err.contains(fields), "{input:?}: {err}");
    }
}

#[test]
fn a_laz_tile_gives_what_the_same_las_tile_gives() {
    let dir = scratch("laz");
    let (las, laz) = (dir.join("tile.las"), dir.join("tile.laz"));
    assert_eq!(las_tile(&las), las_tile(&laz));
    let bytes = std::fs::read(&laz).unwrap();
    // LAZ marks its point format as compressed (bit 7 of the header's format byte).
    assert_eq!(bytes[104] & 0x80, 0x80, "not compressed");
    assert!(bytes.len() < std::fs::read(&las).unwrap().len());
    let groups = |tile: &Path| {
        let out: Value = serde_json::from_str(&ok(&[
            "alpha",
            "--radius",
            "40",
            tile.to_str().unwrap(),
            "--group-by",
            "classification",
            "--class",
            "2,6",
            "--json",
        ]))
        .unwrap();
        out["groups"]
            .as_array()
            .unwrap()
            .iter()
            .map(|g| (g["key"].clone(), g["points"].clone(), g["polygons"].clone()))
            .collect::<Vec<_>>()
    };
    let from_laz = groups(&laz);
    assert_eq!(from_laz.len(), 2);
    assert!(from_laz.iter().all(|g| !g.2.as_array().unwrap().is_empty()));
    assert_eq!(from_laz, groups(&las));
}
