//! The hostile-input table: each case is files (or standard input) + a command + the class
//! of outcome it must have, run through the binary under the memory and time limits of
//! `support/run.rs`:
//! - `Error(pieces)`: exit non-zero with one `outliner: error:` message (or the argument
//!   parser's `error:`) holding every piece
//!   (the file, the line or index, what was wrong), and the folder exactly as it was (no
//!   output written, no temporary file left, the input untouched);
//! - `Points(n)`: exit 0 with `--json`, the JSON holding no `null` (no number lost to NaN
//!   or infinity), `input.points == n`, unique plus duplicates `== n`, and for the
//!   triangulation every point in a triangle, an edge or a duplicate;
//! - `Check(f)`: exit 0 and `f` on the folder and standard output.
//!
//! Generators fill the tables: extreme coordinates × every command, tied inputs × every
//! method (a shuffled input gives the same result mapped back), and lists of hostile files.
#![cfg(all(feature = "cli", unix))]

#[path = "support/gltf.rs"]
mod gltf;
#[path = "support/run.rs"]
mod run;
use gltf::gltf_reading;

use run::Feed;
use serde_json::Value;
use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;
use std::process::Output;

type CheckFn = Box<dyn Fn(&Path, &Output) -> Result<(), String>>;

enum Expect {
    Error(Vec<String>),
    Points(usize),
    /// `Points(n)`, or a clear error holding the piece (a result doubles cannot hold).
    PointsOr(usize, &'static str),
    Check(CheckFn),
    /// Whatever the input holds, a sound outcome: an `Error` naming the file, or exit 0 with
    /// at least one point read and every point accounted for (`Points` of what it read),
    /// and nothing in the folder but the outputs asked for.
    Sound(&'static str),
    /// `f` on the folder and the outcome, whatever the exit status.
    Any(CheckFn),
}

enum File {
    Bytes(Vec<u8>),
    Link(String),
    HardLink(String),
    Dir,
}

struct Case {
    name: String,
    files: Vec<(String, File)>,
    args: Vec<String>,
    stdin: Option<Vec<u8>>,
    expect: Expect,
}

fn case(name: &str, args: &[&str], expect: Expect) -> Case {
    Case {
        name: name.to_owned(),
        files: Vec::new(),
        args: args.iter().map(|a| a.to_string()).collect(),
        stdin: None,
        expect,
    }
}

impl Case {
    fn file(mut self, name: &str, bytes: impl Into<Vec<u8>>) -> Case {
        self.files
            .push((name.to_owned(), File::Bytes(bytes.into())));
        self
    }
    fn entry(mut self, name: &str, file: File) -> Case {
        self.files.push((name.to_owned(), file));
        self
    }
    fn stdin(mut self, bytes: impl Into<Vec<u8>>) -> Case {
        self.stdin = Some(bytes.into());
        self
    }
}

fn error(pieces: &[&str]) -> Expect {
    Expect::Error(pieces.iter().map(|p| p.to_string()).collect())
}

/// Every file under `dir` (relative path → bytes, or the target of a link).
fn snapshot(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    fn walk(root: &Path, dir: &Path, out: &mut BTreeMap<String, Vec<u8>>) {
        for entry in std::fs::read_dir(dir).unwrap() {
            let path = entry.unwrap().path();
            let name = path.strip_prefix(root).unwrap().display().to_string();
            let meta = std::fs::symlink_metadata(&path).unwrap();
            if meta.file_type().is_symlink() {
                let target = std::fs::read_link(&path).unwrap();
                out.insert(name, format!("-> {}", target.display()).into_bytes());
            } else if meta.is_dir() {
                out.insert(name + "/", Vec::new());
                walk(root, &path, out);
            } else {
                out.insert(name, std::fs::read(&path).unwrap());
            }
        }
    }
    let mut out = BTreeMap::new();
    walk(dir, dir, &mut out);
    out
}

/// Runs every case of a table; fails with the list of the cases that went wrong.
fn run_table(table: &str, cases: Vec<Case>) {
    let mut failures = Vec::new();
    let count = cases.len();
    eprintln!("{table}: {count} cases");
    for (k, case) in cases.into_iter().enumerate() {
        let dir = run::scratch(&format!("{table}-{k}"));
        for (name, file) in &case.files {
            let path = dir.join(name);
            std::fs::create_dir_all(path.parent().unwrap()).unwrap();
            match file {
                File::Bytes(bytes) => std::fs::write(&path, bytes).unwrap(),
                File::Link(target) => std::os::unix::fs::symlink(target, &path).unwrap(),
                File::HardLink(target) => std::fs::hard_link(dir.join(target), &path).unwrap(),
                File::Dir => std::fs::create_dir_all(&path).unwrap(),
            }
        }
        let shown = dir.display().to_string();
        let mut args: Vec<String> = case
            .args
            .iter()
            .map(|a| a.replace("{dir}", &shown))
            .collect();
        if matches!(
            case.expect,
            Expect::Points(_) | Expect::PointsOr(..) | Expect::Sound(_)
        ) {
            args.push("--json".into());
        }
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let before = snapshot(&dir);
        let feed = case.stdin.as_deref().map_or(Feed::Nothing, Feed::Bytes);
        let out = run::run(&dir, &args, feed);
        let err = String::from_utf8_lossy(&out.stderr).into_owned();
        let clear_error = |pieces: &[String]| {
            if !(err.starts_with("outliner: error: ") || err.starts_with("error: ")) {
                Err(format!("not one clear error: {err}"))
            } else if let Some(missing) = pieces.iter().find(|p| !err.contains(p.as_str())) {
                Err(format!("{missing:?} not in {err}"))
            } else if snapshot(&dir) != before {
                Err(format!("the folder changed: {:?}", snapshot(&dir).keys()))
            } else {
                Ok(())
            }
        };
        let verdict = match &case.expect {
            Expect::Sound(_) if out.status.success() => {
                let read = serde_json::from_slice::<Value>(&out.stdout)
                    .ok()
                    .and_then(|json| json["input"]["points"].as_u64());
                match read {
                    Some(0) | None => Err(format!("exit 0 with {read:?} points read")),
                    Some(n) => accounted(&out.stdout, n as usize).and_then(|()| {
                        (snapshot(&dir) == before)
                            .then_some(())
                            .ok_or(format!("the folder changed: {:?}", snapshot(&dir).keys()))
                    }),
                }
            }
            Expect::Sound(file) => clear_error(&[file.to_string()]),
            Expect::Error(_) if out.status.success() => Err(format!("succeeded: {err}")),
            Expect::Error(pieces) => clear_error(pieces),
            Expect::Points(n) | Expect::PointsOr(n, _) if out.status.success() => {
                accounted(&out.stdout, *n)
            }
            Expect::PointsOr(_, piece)
                if err.starts_with("outliner: error: ") && err.contains(piece) =>
            {
                Ok(())
            }
            Expect::Points(_) | Expect::PointsOr(..) => Err(format!("failed: {err}")),
            Expect::Check(f) if out.status.success() => f(&dir, &out),
            Expect::Check(_) => Err(format!("failed: {err}")),
            Expect::Any(f) => f(&dir, &out),
        };
        if let Err(why) = verdict {
            failures.push(format!("{table} {k} {} {args:?}: {why}", case.name));
        }
    }
    assert!(
        failures.is_empty(),
        "{} of {count} cases failed:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

/// Every point of the JSON result accounted for.
fn accounted(stdout: &[u8], n: usize) -> Result<(), String> {
    let text = String::from_utf8_lossy(stdout);
    let mut json: Value =
        serde_json::from_str(&text).map_err(|e| format!("{e}: {}", cut(&text)))?;
    // Measures (an area of 10⁶⁰⁰) and parameters may be beyond the doubles; indices and
    // coordinates may not.
    let measures = json
        .as_object_mut()
        .map(|o| (o.remove("stats"), o.remove("parameters")));
    if json.to_string().contains("null") {
        return Err(format!("a null in {}", cut(&text)));
    }
    if let Some((Some(stats), _)) = measures {
        json["stats"] = stats;
    }
    let input = &json["input"];
    if input["points"] != n {
        return Err(format!("input {input} for {n} points"));
    }
    let duplicates = input["duplicates"].as_array().map_or(0, Vec::len);
    if input["unique"].as_u64().map(|u| u as usize + duplicates) != Some(n) {
        return Err(format!("input {input}: unique and duplicates are not {n}"));
    }
    if let Some(triangles) = json["triangles"].as_array().filter(|t| !t.is_empty()) {
        let mut seen: BTreeSet<u64> = BTreeSet::new();
        let lists = triangles
            .iter()
            .chain(input["duplicates"].as_array().into_iter().flatten());
        for list in lists {
            seen.extend(
                list.as_array()
                    .into_iter()
                    .flatten()
                    .filter_map(Value::as_u64),
            );
        }
        if seen.len() != n {
            return Err(format!(
                "{} of {n} points in a triangle or a duplicate",
                seen.len()
            ));
        }
    }
    Ok(())
}

fn cut(text: &str) -> String {
    text.chars().take(300).collect()
}

/// Points as a text file, every coordinate written to round-trip.
fn text_of(points: &[[f64; 2]]) -> String {
    points
        .iter()
        .map(|p| format!("{:?} {:?}\n", p[0], p[1]))
        .collect()
}

/// Point sets at the extremes of the doubles: none has three collinear points only.
fn extreme_sets() -> Vec<(&'static str, Vec<[f64; 2]>)> {
    let m = f64::MAX;
    let tiny = 5e-324;
    let mut line: Vec<[f64; 2]> = (0..100).map(|i| [i as f64 / 99.0, 0.0]).collect();
    line.push([0.5, 1e-300]);
    let ulps = |v: f64, k: u64| f64::from_bits(v.to_bits() + k);
    let mut grid_ulp = Vec::new();
    for i in 0..3 {
        for j in 0..3 {
            grid_ulp.push([ulps(1e200, i), ulps(1e200, j)]);
        }
    }
    let k = 2f64.powi(900);
    let circle: Vec<[f64; 2]> = [
        [5.0, 0.0],
        [-5.0, 0.0],
        [0.0, 5.0],
        [0.0, -5.0],
        [3.0, 4.0],
        [-3.0, 4.0],
        [3.0, -4.0],
        [-3.0, -4.0],
        [4.0, 3.0],
        [-4.0, 3.0],
        [4.0, -3.0],
        [-4.0, -3.0],
    ]
    .iter()
    .map(|p| [p[0] * k, p[1] * k])
    .collect();
    let sub = 2f64.powi(-1060);
    let mut subnormal_grid = Vec::new();
    for i in 0..4 {
        for j in 0..4 {
            subnormal_grid.push([i as f64 * sub, j as f64 * sub]);
        }
    }
    let mut wide_grid = Vec::new();
    for i in -2..=2 {
        for j in -2..=2 {
            wide_grid.push([i as f64 * 1e300, j as f64 * 1e300]);
        }
    }
    vec![
        ("line-and-1e-300", line),
        (
            "subnormal-square",
            vec![
                [0.0, 0.0],
                [tiny, 0.0],
                [0.0, tiny],
                [tiny, tiny],
                [2.0 * tiny, 3.0 * tiny],
            ],
        ),
        (
            "max-corners",
            vec![[-m, -m], [m, -m], [m, m], [-m, m], [0.0, 0.0]],
        ),
        (
            "1e300-and-1e-300",
            vec![
                [1e300, 0.0],
                [0.0, 1e300],
                [-1e300, -1e300],
                [1e-300, 1e-300],
                [-1e-300, 2e-300],
                [0.0, 0.0],
            ],
        ),
        ("ulp-grid-at-1e200", grid_ulp),
        ("cocircular-at-2^900", circle),
        ("subnormal-grid", subnormal_grid),
        (
            "one-ulp-off-a-line",
            vec![
                [0.0, 0.0],
                [1.0, 1.0],
                [2.0, 2.0],
                [3.0, ulps(3.0, 1)],
                [4.0, 4.0],
            ],
        ),
        ("grid-at-1e300", wide_grid),
        (
            "duplicates-at-extremes",
            vec![[m, m], [m, m], [-m, m], [0.0, -m], [tiny, 0.0], [tiny, 0.0]],
        ),
    ]
}

/// Every command that reads points, with the parameters it needs.
const COMMANDS: &[&[&str]] = &[
    &["delaunay"],
    &["voronoi"],
    &["hull"],
    &["alpha", "--optimal"],
    &["chi"],
    &["crust"],
    &["nn-crust"],
    &["hnn-crust"],
    &["strokes"],
    &["curve"],
    &["fit"],
];

#[test]
fn every_command_takes_every_finite_double() {
    let mut cases = Vec::new();
    for (name, points) in extreme_sets() {
        for command in COMMANDS {
            let mut args = command.to_vec();
            args.push("p.txt");
            // The circumcenters of the Voronoi diagram are constructions: every one that is a
            // finite double comes out (exact arithmetic where scaling would lose it: the
            // 1e300-and-1e-300 set failed before), and only one beyond the doubles is a clear
            // error: in duplicates-at-extremes, the center of (5e-324, 0), (-MAX, MAX),
            // (0, -MAX) is (-1.5 MAX, -0.5 MAX) exactly.
            let expect = match command[0] {
                "voronoi" if name == "duplicates-at-extremes" => {
                    Expect::PointsOr(points.len(), "cannot be computed in doubles")
                }
                "voronoi" => Expect::Points(points.len()),
                "fit" => Expect::Points(points.len()),
                _ => Expect::Points(points.len()),
            };
            cases.push(case(name, &args, expect).file("p.txt", text_of(&points)));
        }
    }
    run_table("exact", cases);
}

/// A measure in the JSON's stats: a finite double within 1e-12 of `want` where `want` is
/// finite, else `null` with its decimal starting with `digits`.
fn measure_is(stats: &Value, name: &str, want: f64, digits: &str) -> Result<(), String> {
    let value = &stats[name];
    let decimal = &stats[format!("{name}_decimal")];
    if want.is_finite() {
        let got = value
            .as_f64()
            .ok_or(format!("{name} {value} for {want:e}"))?;
        let close = (got - want).abs() <= 1e-12 * want.abs();
        return (close && decimal.is_null())
            .then_some(())
            .ok_or(format!("{name} {got:e} ({decimal}) for {want:e}"));
    }
    let text = decimal.as_str().unwrap_or_default();
    (value.is_null() && text.starts_with(digits))
        .then_some(())
        .ok_or(format!("{name} {value}, decimal {decimal}, for {digits}…"))
}

/// Areas and perimeters at the ends of the doubles: finite whenever the true value is a
/// finite double (a 10¹⁵⁴ square: its doubled area overflowed on the way, `null` before),
/// and beyond them `null` with the value in `*_decimal` (a 10³⁰⁰ square; a square with
/// corners at ±MAX, whose perimeter is 8 MAX).
#[test]
fn measures_are_finite_where_doubles_hold_them_and_decimal_beyond() {
    let m = f64::MAX;
    let square = |s: f64| vec![[0.0, 0.0], [s, 0.0], [s, s], [0.0, s]];
    // Each set: its name, its points, and the area and perimeter (a finite double, or
    // infinity and the first digits of the decimal).
    type Want = [(f64, &'static str); 2];
    let sets: Vec<(&str, Vec<[f64; 2]>, Want)> = vec![
        ("1e154", square(1e154), [(1e308, ""), (4e154, "")]),
        (
            "1e300",
            square(1e300),
            [(f64::INFINITY, "1.0000000000000001e600"), (4e300, "")],
        ),
        (
            "max",
            vec![[-m, -m], [m, -m], [m, m], [-m, m]],
            [(f64::INFINITY, "1.29268"), (f64::INFINITY, "1.43815")],
        ),
        (
            "sliver",
            vec![[0.0, 0.0], [1e300, 0.0], [0.0, 1e-300]],
            [(0.5, ""), (2e300, "")],
        ),
    ];
    let mut cases = Vec::new();
    for (name, points, [(area, area_digits), (perimeter, perimeter_digits)]) in sets {
        for command in [&["hull"][..], &["chi"], &["alpha", "--optimal"]] {
            let check: CheckFn = Box::new(move |_, out| {
                let json: Value = serde_json::from_slice(&out.stdout).map_err(|e| e.to_string())?;
                measure_is(&json["stats"], "area", area, area_digits)?;
                measure_is(&json["stats"], "perimeter", perimeter, perimeter_digits)
            });
            let mut args = command.to_vec();
            args.extend(["p.txt", "--json"]);
            cases.push(case(name, &args, Expect::Check(check)).file("p.txt", text_of(&points)));
        }
    }
    run_table("measures", cases);
}

/// Tied inputs: grids (cocircular quadruples everywhere), a pixel staircase, samples
/// rounded to 6 digits, and a regular polygon with its centre.
fn tied_sets() -> Vec<(&'static str, Vec<[f64; 2]>)> {
    let mut grid = Vec::new();
    for i in 0..6 {
        for j in 0..5 {
            grid.push([i as f64, j as f64]);
        }
    }
    // The centres of a blob's boundary pixels: a staircase ring.
    let mut pixels = Vec::new();
    for i in 0..12i32 {
        for j in 0..12i32 {
            let inside = |x: i32, y: i32| (x - 6).pow(2) + (y - 6).pow(2) <= 25;
            let edge = inside(i, j)
                && [(1, 0), (-1, 0), (0, 1), (0, -1)]
                    .iter()
                    .any(|(dx, dy)| !inside(i + dx, j + dy));
            if edge {
                pixels.push([i as f64 + 0.5, j as f64 + 0.5]);
            }
        }
    }
    let rounded: Vec<[f64; 2]> = (0..40)
        .map(|i| {
            let t = i as f64 / 40.0 * std::f64::consts::TAU;
            let r = |v: f64| (v * 1e6).round() / 1e6;
            [r(3.0 * t.cos()), r(2.0 * t.sin())]
        })
        .collect();
    let mut polygon: Vec<[f64; 2]> = [
        [1.0, 0.0],
        [0.0, 1.0],
        [-1.0, 0.0],
        [0.0, -1.0],
        [0.6, 0.8],
        [-0.6, 0.8],
        [0.6, -0.8],
        [-0.6, -0.8],
        [0.8, 0.6],
        [-0.8, 0.6],
        [0.8, -0.6],
        [-0.8, -0.6],
    ]
    .to_vec();
    polygon.push([0.0, 0.0]);
    vec![
        ("grid", grid),
        ("pixels", pixels),
        ("rounded", rounded),
        ("cocircular", polygon),
    ]
}

/// The result's index structures as sets of edges (every triangle, ring, curve and list
/// broken into its undirected edges) and of single indices, keyed by where they came from,
/// with index `i` renamed `rename[i]`; Voronoi vertices by their coordinates.
fn canonical(json: &Value, rename: &[usize]) -> BTreeMap<String, BTreeSet<String>> {
    let mut out: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    let index = |v: &Value| v.as_u64().map(|i| rename[i as usize]);
    let mut ring = |key: &str, list: &Value, closed: bool| {
        let ids: Vec<usize> = list
            .as_array()
            .into_iter()
            .flatten()
            .filter_map(index)
            .collect();
        let n = ids.len();
        let pairs = if closed { n } else { n.saturating_sub(1) };
        for k in 0..pairs {
            let (a, b) = (ids[k], ids[(k + 1) % n]);
            out.entry(key.into())
                .or_default()
                .insert(format!("{}-{}", a.min(b), a.max(b)));
        }
        if n == 1 {
            out.entry(key.into())
                .or_default()
                .insert(ids[0].to_string());
        }
    };
    for t in json["triangles"].as_array().into_iter().flatten() {
        ring("triangles", t, true);
    }
    for e in json["edges"].as_array().into_iter().flatten() {
        ring("edges", e, false);
    }
    ring("hull", &json["hull"], true);
    for p in json["polygons"].as_array().into_iter().flatten() {
        ring("exterior", &p["exterior"], true);
        for h in p["holes"].as_array().into_iter().flatten() {
            ring("holes", h, true);
        }
    }
    for c in json["curves"].as_array().into_iter().flatten() {
        ring("curves", &c["vertices"], c["closed"] == true);
    }
    for key in ["outliers", "noise", "branch_vertices"] {
        for v in json[key].as_array().into_iter().flatten().filter_map(index) {
            out.entry(key.into()).or_default().insert(v.to_string());
        }
    }
    for v in json["vertices"].as_array().into_iter().flatten() {
        out.entry("voronoi".into())
            .or_default()
            .insert(v.to_string());
    }
    out
}

#[test]
fn every_method_is_independent_of_the_input_order_on_ties() {
    let mut cases = Vec::new();
    let mut commands: Vec<Vec<&str>> = COMMANDS.iter().map(|c| c.to_vec()).collect();
    commands.push(vec!["alpha", "--radius", "0.8"]);
    commands.push(vec!["chi", "--ratio", "0.3"]);
    for (name, points) in tied_sets() {
        // A fixed shuffle: position k of the shuffled file holds point order[k].
        let n = points.len();
        let mut order: Vec<usize> = (0..n).collect();
        let mut state = 0x9e37_79b9_7f4a_7c15u64;
        for k in (1..n).rev() {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            order.swap(k, (state % (k as u64 + 1)) as usize);
        }
        let shuffled: Vec<[f64; 2]> = order.iter().map(|&k| points[k]).collect();
        for command in &commands {
            let mut args = command.clone();
            args.extend(["p.txt", "--json"]);
            let original = args.clone();
            let order = order.clone();
            let check: CheckFn = Box::new(move |dir, out| {
                let first: Value =
                    serde_json::from_slice(&out.stdout).map_err(|e| e.to_string())?;
                let again = run::run_in(
                    dir,
                    &original
                        .iter()
                        .map(|a| a.replace("p.txt", "q.txt"))
                        .collect::<Vec<_>>()
                        .iter()
                        .map(String::as_str)
                        .collect::<Vec<_>>(),
                );
                let second: Value = serde_json::from_slice(&again.stdout)
                    .map_err(|e| format!("{e}: {}", String::from_utf8_lossy(&again.stderr)))?;
                let identity: Vec<usize> = (0..order.len()).collect();
                let (a, b) = (canonical(&first, &identity), canonical(&second, &order));
                if a == b {
                    return Ok(());
                }
                let differ: Vec<String> = a
                    .keys()
                    .chain(b.keys())
                    .filter(|k| a.get(*k) != b.get(*k))
                    .map(|k| {
                        let (x, y) = (
                            a.get(k).cloned().unwrap_or_default(),
                            b.get(k).cloned().unwrap_or_default(),
                        );
                        format!(
                            "{k}: {} only in the original, {} only in the shuffled",
                            x.difference(&y).count(),
                            y.difference(&x).count()
                        )
                    })
                    .collect();
                Err(differ.join("; "))
            });
            cases.push(
                case(name, &args, Expect::Check(check))
                    .file("p.txt", text_of(&points))
                    .file("q.txt", text_of(&shuffled)),
            );
        }
    }
    run_table("order", cases);
}

const SQUARE: &str = "0 0\n1 0\n1 1\n0 1\n0.5 0.5\n";

/// [`SQUARE`] as GeoJSON, so that an output may be named like the input.
const SQUARE_GEOJSON: &str =
    r#"{"type": "MultiPoint", "coordinates": [[0, 0], [1, 0], [1, 1], [0, 1], [0.5, 0.5]]}"#;

#[test]
fn inputs_that_are_not_points_are_clear_errors() {
    let png =
        std::fs::read(Path::new(env!("CARGO_MANIFEST_DIR")).join("fuzz/corpus/image/small.png"))
            .unwrap();
    let cases = vec![
        case(
            "empty",
            &["hull", "p.txt"],
            error(&["p.txt: the input is empty"]),
        )
        .file("p.txt", ""),
        case("four bytes", &["hull", "p.txt"], error(&["p.txt: "])).file("p.txt", [0u8, 1, 2, 3]),
        case(
            "comments only",
            &["hull", "p.txt"],
            error(&["p.txt: ", "no points"]),
        )
        .file("p.txt", "# a\n# b\n"),
        case(
            "header only",
            &["hull", "p.txt"],
            error(&["p.txt: ", "no points"]),
        )
        .file("p.txt", "x y\n"),
        case(
            "blank lines",
            &["hull", "p.txt"],
            error(&["p.txt: ", "white space"]),
        )
        .file("p.txt", "\n\n  \n"),
        case(
            "corrupt first line",
            &["hull", "p.txt"],
            error(&["p.txt:1:"]),
        )
        .file("p.txt", "1.2.3 4\n1 2\n3 4\n5 5\n"),
        case("word on line 3", &["hull", "p.txt"], error(&["p.txt:3:"]))
            .file("p.txt", "0 0\n1 0\nabc def\n0 1\n"),
        case("one column", &["hull", "p.txt"], error(&["p.txt:1:"])).file("p.txt", "1\n2\n3\n"),
        case("NaN", &["hull", "p.txt"], error(&["p.txt:2:"])).file("p.txt", "0 0\nNaN 1\n1 1\n"),
        case("infinity", &["hull", "p.txt"], error(&["p.txt:2:"]))
            .file("p.txt", "0 0\ninf 1\n1 1\n"),
        case("beyond a double", &["hull", "p.txt"], error(&["p.txt:2:"]))
            .file("p.txt", "0 0\n1e400 1\n1 1\n"),
        case("hexadecimal", &["hull", "p.txt"], error(&["p.txt:1:"]))
            .file("p.txt", "0x10 1\n0 0\n1 1\n"),
        case("invalid UTF-8", &["hull", "p.txt"], error(&["p.txt: "]))
            .file("p.txt", b"0 0\n1 \xff\xfe\n0 1\n".to_vec()),
        case("NUL in a line", &["hull", "p.txt"], error(&["p.txt: "]))
            .file("p.txt", b"0 0\n1\x00 0\n0 1\n".to_vec()),
        case(
            "GeoPackage",
            &["hull", "p.gpkg"],
            error(&["p.gpkg: ", "GeoPackage"]),
        )
        .file("p.gpkg", b"SQLite format 3\x00rest of a database".to_vec()),
        case(
            "GeoPackage named .txt",
            &["hull", "p.txt"],
            error(&["p.txt: ", "GeoPackage"]),
        )
        .file("p.txt", b"SQLite format 3\x00rest".to_vec()),
        case("ZIP", &["hull", "p.txt"], error(&["p.txt: ", "ZIP"]))
            .file("p.txt", b"PK\x03\x04rest of an archive".to_vec()),
        case("KML", &["hull", "p.kml"], error(&["p.kml: ", "KML"])).file(
            "p.kml",
            "<?xml version=\"1.0\"?><kml xmlns=\"http://www.opengis.net/kml/2.2\"></kml>",
        ),
        case("truncated PNG", &["hull", "p.png"], error(&["p.png: "]))
            .file("p.png", &png[..png.len() / 2]),
        case(
            "PNG signature only",
            &["hull", "p.txt"],
            error(&["p.txt: "]),
        )
        .file("p.txt", b"\x89PNG\r\n\x1a\n".to_vec()),
        case("JPEG start only", &["hull", "p.jpg"], error(&["p.jpg: "]))
            .file("p.jpg", b"\xff\xd8\xff\xe0".to_vec()),
        case("glb header only", &["hull", "p.glb"], error(&["p.glb: "]))
            .file("p.glb", b"glTF\x02\x00\x00\x00".to_vec()),
        case(
            "LAS signature only",
            &["hull", "p.las"],
            error(&["p.las: "]),
        )
        .file("p.las", "LASF"),
        case(
            "shapefile header cut",
            &["hull", "p.shp"],
            error(&["p.shp: "]),
        )
        .file("p.shp", [0u8, 0, 0x27, 0x0a, 0, 0]),
        case(
            "geojson without points",
            &["hull", "p.geojson"],
            error(&["p.geojson: ", "no points"]),
        )
        .file(
            "p.geojson",
            r#"{"type": "FeatureCollection", "features": []}"#,
        ),
        case(
            "geojson wrong type",
            &["hull", "p.geojson"],
            error(&["p.geojson: "]),
        )
        .file("p.geojson", r#"{"type": "Pointy", "coordinates": [0, 0]}"#),
        case(
            "geojson one coordinate",
            &["hull", "p.geojson"],
            error(&["p.geojson: "]),
        )
        .file("p.geojson", r#"{"type": "Point", "coordinates": [0]}"#),
        case(
            "geojson string coordinate",
            &["hull", "p.geojson"],
            error(&["p.geojson: "]),
        )
        .file(
            "p.geojson",
            r#"{"type": "MultiPoint", "coordinates": [[0, 0], ["1", 0]]}"#,
        ),
        case(
            "geojson deep nesting",
            &["hull", "p.geojson"],
            error(&["p.geojson: "]),
        )
        .file(
            "p.geojson",
            format!(
                "{{\"type\": \"MultiPoint\", \"coordinates\": {}{}}}",
                "[".repeat(100_000),
                "]".repeat(100_000)
            ),
        ),
        case(
            "geojson cut",
            &["hull", "p.geojson"],
            error(&["p.geojson: "]),
        )
        .file(
            "p.geojson",
            r#"{"type": "MultiPoint", "coordinates": [[0, 0], [1"#,
        ),
        case(
            "wkt empty",
            &["hull", "p.wkt"],
            error(&["p.wkt: ", "no points"]),
        )
        .file("p.wkt", "MULTIPOINT EMPTY"),
        case("wkt cut", &["hull", "p.wkt"], error(&["p.wkt: "]))
            .file("p.wkt", "POLYGON ((0 0, 1 0, 1 1"),
        case("wkt deep nesting", &["hull", "p.wkt"], error(&["p.wkt: "])).file(
            "p.wkt",
            format!(
                "{}POINT (0 0){}",
                "GEOMETRYCOLLECTION (".repeat(100_000),
                ")".repeat(100_000)
            ),
        ),
        case("wkt word", &["hull", "p.wkt"], error(&["p.wkt:1:"])).file("p.wkt", "POINTS (0 0)"),
        case("wkt NaN", &["hull", "p.wkt"], error(&["p.wkt: "]))
            .file("p.wkt", "MULTIPOINT ((0 0), (NaN 1), (1 1))"),
        case(
            "svg is not an input",
            &["hull", "p.svg"],
            error(&["p.svg: "]),
        )
        .file(
            "p.svg",
            "<svg xmlns=\"http://www.w3.org/2000/svg\"><path d=\"M 0 0 L 1 1\"/></svg>",
        ),
        case("a folder", &["hull", "d"], error(&["--output-dir"])).entry("d", File::Dir),
        case(
            "missing",
            &["hull", "nothing.txt"],
            error(&["nothing.txt: "]),
        ),
        case("device", &["hull", "/dev/null"], error(&["/dev/null: "])),
        case("stdin empty", &["hull", "-"], error(&["<stdin>: "])).stdin(""),
        case("stdin binary", &["hull", "-"], error(&["<stdin>: "])).stdin([0u8, 1, 2, 3]),
        case(
            "budget",
            &["hull", "p.txt", "--max-points", "4"],
            error(&["p.txt: ", "point budget of 4", "--max-points"]),
        )
        .file("p.txt", SQUARE),
        case(
            "geojson budget",
            &["hull", "p.geojson", "--max-points", "2"],
            error(&["p.geojson: ", "point budget of 2"]),
        )
        .file(
            "p.geojson",
            r#"{"type": "MultiPoint", "coordinates": [[0, 0], [1, 0], [0, 1]]}"#,
        ),
    ];
    run_table("not-points", cases);
}

#[test]
fn inputs_are_read_by_their_content() {
    let png =
        std::fs::read(Path::new(env!("CARGO_MANIFEST_DIR")).join("fuzz/corpus/image/small.png"))
            .unwrap();
    let points = |n: usize| Expect::Points(n);
    let ok_image: CheckFn = Box::new(|_, out| {
        let json: Value = serde_json::from_slice(&out.stdout).map_err(|e| e.to_string())?;
        (json["input"]["points"].as_u64() > Some(0))
            .then_some(())
            .ok_or(format!("{json}"))
    });
    let cases = vec![
        case("geojson named .txt", &["hull", "p.txt"], points(3)).file(
            "p.txt",
            r#"{"type": "MultiPoint", "coordinates": [[0, 0], [1, 0], [0, 1]]}"#,
        ),
        case("wkt named .txt", &["hull", "p.txt"], points(3))
            .file("p.txt", "MULTIPOINT ((0 0), (1 0), (0 1))"),
        case("wkt lower case", &["hull", "p.wkt"], points(3))
            .file("p.wkt", "multipoint ((0 0), (1 0), (0 1))"),
        case("geojson on stdin", &["hull", "-"], points(3))
            .stdin(r#"{"type": "MultiPoint", "coordinates": [[0, 0], [1, 0], [0, 1]]}"#),
        case("wkt on stdin", &["hull", "-"], points(3)).stdin("MULTIPOINT ((0 0), (1 0), (0 1))"),
        case("text on stdin", &["hull", "-"], points(5)).stdin(SQUARE),
        case(
            "png named .txt",
            &["hull", "p.txt", "--json"],
            Expect::Check(ok_image),
        )
        .file("p.txt", png),
        case("header", &["hull", "p.txt"], points(5)).file("p.txt", format!("x y\n{SQUARE}")),
        case("lon lat header", &["hull", "p.txt"], points(3))
            .file("p.txt", "lon,lat\n10,50\n10.01,50\n10,50.01\n"),
        case("comma separated", &["hull", "p.txt"], points(3)).file("p.txt", "0,0\n1,0\n0,1\n"),
        case("CRLF", &["hull", "p.txt"], points(3)).file("p.txt", "0 0\r\n1 0\r\n0 1\r\n"),
        case("tabs", &["hull", "p.txt"], points(3)).file("p.txt", "0\t0\n1\t0\n0\t1\n"),
        case("byte order mark", &["hull", "p.txt"], points(3))
            .file("p.txt", "\u{feff}0 0\n1 0\n0 1\n"),
        case("third column", &["hull", "p.txt"], points(3)).file("p.txt", "0 0 5\n1 0 5\n0 1 5\n"),
        case("comments", &["hull", "p.txt"], points(3))
            .file("p.txt", "# made by hand\n0 0\n1 0 # the corner\n0 1\n"),
        case("no final newline", &["hull", "p.txt"], points(3)).file("p.txt", "0 0\n1 0\n0 1"),
        case("exponents", &["hull", "p.txt"], points(3))
            .file("p.txt", "0e0 0E-3\n1e+0 0\n0 1.0e0\n"),
        case(
            "allow empty",
            &["hull", "p.txt", "--allow-empty"],
            points(0),
        )
        .file("p.txt", "# nothing\n"),
        case("obj points", &["hull", "p.obj"], points(3))
            .file("p.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\np 1 2 3\n"),
        case("obj faces", &["hull", "p.obj"], points(4)).file(
            "p.obj",
            "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf -1 -2 -3\n",
        ),
    ];
    run_table("content", cases);
}

#[test]
fn obj_errors_name_their_line() {
    let cases = [
        ("bad number", "v 0 0 0\nv 1 x 0\n", "line 2"),
        ("NaN", "v 0 0 0\nv nan 0 0\n", "line 2"),
        (
            "beyond a double",
            "v 0 0 0\nv 1e999 0 0\nv 0 1 0\n",
            "line 2",
        ),
        ("face before vertices", "f 1 2 3\nv 0 0 0\n", "line 1"),
        (
            "index zero",
            "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n",
            "line 4",
        ),
        (
            "index past the end",
            "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99\n",
            "line 4",
        ),
        (
            "negative past the start",
            "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -5 1 2\n",
            "line 4",
        ),
        ("line index", "v 0 0 0\nv 1 0 0\nl 1 7\n", "line 3"),
        (
            "point index",
            "v 0 0 0\nv 1 0 0\nv 0 1 0\n\n# c\np 9\n",
            "line 6",
        ),
        (
            "word index",
            "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 three\n",
            "line 4",
        ),
    ]
    .into_iter()
    .map(|(name, text, line)| {
        case(name, &["hull", "m.obj"], error(&["m.obj: ", line])).file("m.obj", text)
    })
    .chain(
        [case("no vertices", &["hull", "m.obj"], error(&["m.obj: "]))
            .file("m.obj", "# nothing\nvt 0 0\n")],
    )
    .collect();
    run_table("obj", cases);
}

#[test]
fn outputs_are_all_or_nothing_and_never_the_input() {
    let with = |mut c: Case| {
        c.files
            .insert(0, ("p.geojson".into(), File::Bytes(SQUARE_GEOJSON.into())));
        c
    };
    let no_temporaries = |expected: &'static [&'static str]| -> CheckFn {
        Box::new(move |dir, _| {
            let names: BTreeSet<String> = std::fs::read_dir(dir)
                .unwrap()
                .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
                .collect();
            let want: BTreeSet<String> = expected.iter().map(|s| s.to_string()).collect();
            (names == want)
                .then_some(())
                .ok_or(format!("{names:?} against {want:?}"))
        })
    };
    let csv_edges: CheckFn = Box::new(|dir, _| {
        let csv = std::fs::read_to_string(dir.join("h.csv")).map_err(|e| e.to_string())?;
        let rows = csv.lines().count();
        // A header and the four hull edges of the square (the centre is inside).
        (rows == 5)
            .then_some(())
            .ok_or(format!("{rows} rows: {csv}"))
    });
    let cases = vec![
        with(case(
            "output is the input",
            &["hull", "p.geojson", "-o", "p.geojson"],
            error(&["p.geojson", "input"]),
        )),
        with(case(
            "output is ./input",
            &["hull", "p.geojson", "-o", "./p.geojson"],
            error(&["input"]),
        )),
        with(
            case(
                "output is sub/../input",
                &["hull", "p.geojson", "-o", "sub/../p.geojson"],
                error(&["input"]),
            )
            .entry("sub", File::Dir),
        ),
        with(case(
            "output is the absolute input",
            &["hull", "p.geojson", "-o", "{dir}/p.geojson"],
            error(&["input"]),
        )),
        with(case(
            "input is the absolute output",
            &["hull", "{dir}/p.geojson", "-o", "p.geojson"],
            error(&["input"]),
        )),
        with(
            case(
                "output is a link to the input",
                &["hull", "p.geojson", "-o", "l.geojson"],
                error(&["input"]),
            )
            .entry("l.geojson", File::Link("p.geojson".into())),
        ),
        with(
            case(
                "output is a hard link to the input",
                &["hull", "p.geojson", "-o", "h.geojson"],
                error(&["input"]),
            )
            .entry("h.geojson", File::HardLink("p.geojson".into())),
        ),
        with(
            case(
                "input through a link",
                &["hull", "l.geojson", "-o", "p.geojson"],
                error(&["input"]),
            )
            .entry("l.geojson", File::Link("p.geojson".into())),
        ),
        with(case(
            "second output is the input",
            &["hull", "p.geojson", "-o", "a.json", "-o", "p.geojson"],
            error(&["input"]),
        )),
        with(case(
            "unknown extension second",
            &["hull", "p.geojson", "-o", "a.json", "-o", "b.xyz"],
            error(&["b.xyz"]),
        )),
        with(case(
            "missing folder second",
            &["hull", "p.geojson", "-o", "a.json", "-o", "no/such/b.json"],
            error(&["no/such/b.json"]),
        )),
        with(
            case(
                "folder as output",
                &["hull", "p.geojson", "-o", "a.json", "-o", "d.json"],
                error(&["d.json"]),
            )
            .entry("d.json", File::Dir),
        ),
        with(case(
            "same output twice",
            &["hull", "p.geojson", "-o", "a.json", "-o", "a.json"],
            error(&["a.json"]),
        )),
        with(case(
            "same output spelled twice",
            &["hull", "p.geojson", "-o", "a.json", "-o", "./a.json"],
            error(&["a.json"]),
        )),
        with(case(
            "shapefile and a bad one",
            &["delaunay", "p.geojson", "-o", "t.shp", "-o", "b.xyz"],
            error(&["b.xyz"]),
        )),
        with(case(
            "stdout twice",
            &[
                "hull",
                "p.geojson",
                "-o",
                "-",
                "-o",
                "-",
                "--output-format",
                "json",
            ],
            error(&["-o -"]),
        )),
        with(case(
            "stdout and --json",
            &[
                "hull",
                "p.geojson",
                "-o",
                "-",
                "--output-format",
                "json",
                "--json",
            ],
            error(&["--json"]),
        )),
        with(
            case(
                "old output kept on error",
                &["hull", "p.geojson", "-o", "a.json", "-o", "b.xyz"],
                error(&["b.xyz"]),
            )
            .file("a.json", "old"),
        ),
        with(case(
            "hull csv",
            &["hull", "p.geojson", "-o", "h.csv"],
            Expect::Check(csv_edges),
        )),
        with(case(
            "no temporary left",
            &[
                "alpha",
                "p.geojson",
                "--optimal",
                "-o",
                "a.geojson",
                "-o",
                "a.json",
                "-o",
                "a.svg",
            ],
            Expect::Check(no_temporaries(&[
                "p.geojson",
                "a.geojson",
                "a.json",
                "a.svg",
            ])),
        )),
        with(case(
            "shapefile parts",
            &["hull", "p.geojson", "-o", "h.shp"],
            Expect::Check(no_temporaries(&[
                "p.geojson",
                "h.shp",
                "h.shx",
                "h.dbf",
                "h.prj",
            ])),
        )),
    ];
    run_table("outputs", cases);
}

#[test]
fn sample_arithmetic_is_checked() {
    let zero_area =
        "<svg xmlns=\"http://www.w3.org/2000/svg\"><path d=\"M 0 0 L 10 0 L 0 0 Z\"/></svg>";
    let point_path = "<svg xmlns=\"http://www.w3.org/2000/svg\"><path d=\"M 5 5 L 5 5\"/></svg>";
    let cases = vec![
        case(
            "count past usize",
            &["sample", "circle", "-n", "18446744073709551615"],
            error(&["sample: "]),
        ),
        case(
            "count 1e9",
            &["sample", "circle", "-n", "1e9"],
            error(&["1e9"]),
        ),
        case(
            "count 10^9",
            &["sample", "circle", "-n", "1000000000", "-o", "s.txt"],
            error(&["1000000000"]),
        ),
        case(
            "count zero",
            &["sample", "circle", "-n", "0"],
            error(&["sample: "]),
        ),
        case(
            "count one",
            &["sample", "circle", "-n", "1"],
            error(&["sample: "]),
        ),
        case(
            "outliers 1e12",
            &["sample", "circle", "-n", "100", "--outliers", "1e12"],
            error(&["sample: "]),
        ),
        case(
            "outliers negative",
            &["sample", "circle", "--outliers=-0.1"],
            error(&["sample: "]),
        ),
        case(
            "outliers infinite",
            &["sample", "circle", "--outliers", "inf"],
            error(&["sample: "]),
        ),
        case(
            "noise 1e308",
            &["sample", "circle", "--noise", "1e308", "-o", "s.txt"],
            error(&["sample: "]),
        ),
        case(
            "noise negative",
            &["sample", "circle", "--noise=-1"],
            error(&["sample: "]),
        ),
        case(
            "noise NaN",
            &["sample", "circle", "--noise", "NaN"],
            error(&["sample: "]),
        ),
        case(
            "eps zero",
            &["sample", "circle", "--eps", "0"],
            error(&["sample: "]),
        ),
        case(
            "eps negative",
            &["sample", "circle", "--eps=-1"],
            error(&["sample: "]),
        ),
        case(
            "eps NaN",
            &["sample", "circle", "--eps", "NaN"],
            error(&["sample: "]),
        ),
        case(
            "eps tiny",
            &["sample", "circle", "--eps", "1e-300", "-o", "s.txt"],
            error(&["sample: ", "finer than"]),
        ),
        case(
            "unknown shape",
            &["sample", "no-such-shape"],
            error(&["no-such-shape"]),
        ),
        case(
            "zero area",
            &["sample", "--svg", "z.svg", "--area", "-n", "10"],
            error(&["sample: "]),
        )
        .file("z.svg", zero_area),
        case(
            "zero-length path",
            &["sample", "--svg", "z.svg", "-n", "10", "-o", "s.txt"],
            error(&["z.svg"]),
        )
        .file("z.svg", point_path),
        case(
            "svg missing",
            &["sample", "--svg", "none.svg"],
            error(&["none.svg"]),
        ),
        case(
            "svg a device",
            &["sample", "--svg", "/dev/zero"],
            error(&["/dev/zero"]),
        ),
        case(
            "svg deep nesting",
            &["sample", "--svg", "g.svg"],
            error(&["g.svg"]),
        )
        .file(
            "g.svg",
            format!(
                "<svg>{}{}</svg>",
                "<g>".repeat(100_000),
                "</g>".repeat(100_000)
            ),
        ),
        case(
            "svg not xml",
            &["sample", "--svg", "x.svg"],
            error(&["x.svg"]),
        )
        .file("x.svg", "M 0 0 L 1 1"),
    ];
    run_table("sample", cases);
}

#[test]
fn svg_regions_are_sampled_inside() {
    // Zigzag bands, a ring with a hole, a self-crossing star: every point inside.
    let zigzag: String = (0..400)
        .map(|i| format!(" L {} {}", i, if i % 2 == 0 { 0 } else { 50 }))
        .collect();
    let shapes = [
        ("zigzag", format!("M 0 -10{zigzag} L 400 -10 Z")),
        (
            "ring",
            "M 0 0 L 100 0 L 100 100 L 0 100 Z M 25 25 L 25 75 L 75 75 L 75 25 Z".to_owned(),
        ),
        (
            "star",
            "M 50 0 L 80 100 L 0 35 L 100 35 L 20 100 Z".to_owned(),
        ),
        (
            "arcs",
            "M 0 0 A 50 50 0 1 0 100 0 A 50 50 0 1 0 0 0 Z".to_owned(),
        ),
        ("huge", "M 0 0 L 1e300 0 L 1e300 1e300 Z".to_owned()),
    ];
    let cases = shapes
        .into_iter()
        .map(|(name, d)| {
            let count: CheckFn = Box::new(|dir, _| {
                let text = std::fs::read_to_string(dir.join("s.txt")).map_err(|e| e.to_string())?;
                let rows: Vec<&str> = text.lines().filter(|l| !l.starts_with('#')).collect();
                let finite = rows.iter().all(|l| {
                    l.split_whitespace()
                        .all(|v| v.parse::<f64>().is_ok_and(f64::is_finite))
                });
                (rows.len() == 300 && finite)
                    .then_some(())
                    .ok_or(format!("{} rows", rows.len()))
            });
            case(
                name,
                &[
                    "sample", "--svg", "s.svg", "--area", "-n", "300", "-o", "s.txt",
                ],
                Expect::Check(count),
            )
            .file(
                "s.svg",
                format!("<svg xmlns=\"http://www.w3.org/2000/svg\"><path d=\"{d}\"/></svg>"),
            )
        })
        .collect();
    run_table("svg-regions", cases);
}

#[test]
fn readers_never_leave_the_inputs_folder() {
    let triangle: Vec<u8> = [0.0f32, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0]
        .iter()
        .flat_map(|v| v.to_le_bytes())
        .collect();
    let uris = [
        "./../secret.bin",
        "sub/./../../secret.bin",
        "sub/%2E%2E/%2E%2E/secret.bin",
        "%2e%2e/secret.bin",
        "..\\secret.bin",
        "file://localhost/etc/hostname",
        "FILE:///etc/hostname",
        "file:/etc/hostname",
        "//etc/hostname",
        "outside/secret.bin",
        "%252E%252E/secret.bin",
        "sub/../../model/../secret.bin",
        "data:application/octet-stream;base64,!!!",
        "",
        "%",
        "%zz",
    ];
    let mut cases: Vec<Case> = uris
        .iter()
        .map(|uri| {
            case(uri, &["hull", "model/m.gltf"], error(&["m.gltf: "]))
                .file("secret.bin", triangle.clone())
                .file("model/m.gltf", gltf_reading(uri, 36))
                .entry("model/outside", File::Link("..".into()))
        })
        .collect();
    cases.push(
        case(
            "dbf a device",
            &["hull", "p.shp"],
            error(&["p.dbf: not a regular file"]),
        )
        .file("p.shp", shapefile_of_points())
        .entry("p.dbf", File::Link("/dev/zero".into())),
    );
    cases.push(
        case(
            "prj a folder",
            &["hull", "p.shp"],
            error(&["p.prj: not a regular file"]),
        )
        .file("p.shp", shapefile_of_points())
        .entry("p.prj", File::Dir),
    );
    run_table("folder", cases);
}

/// A shapefile (`.shp` only) of three points, as written by the library.
fn shapefile_of_points() -> Vec<u8> {
    use outliner::io::shapefile_write::{Shapes, write};
    // A folder of its own per call: the tests run at once, and several make this fixture.
    static CALLS: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let call = CALLS.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let dir = run::scratch(&format!("shapefile-fixture-{call}"));
    let path = dir.join("p.shp");
    write(
        &path,
        &Shapes::Points(vec![[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]]),
        None,
    )
    .unwrap();
    std::fs::read(path).unwrap()
}

#[test]
fn counts_must_be_backed_by_bytes() {
    let las = {
        let mut bytes = outliner::io::las_read::write(
            &[([0.0, 0.0], 2), ([1.0, 0.0], 2), ([0.0, 1.0], 2)],
            None,
        )
        .unwrap();
        bytes[247..255].copy_from_slice(&1_000_000_000u64.to_le_bytes());
        bytes[107..111].copy_from_slice(&1_000_000_000u32.to_le_bytes());
        bytes
    };
    let dbf_billion = {
        use outliner::io::shapefile_write::{Shapes, write};
        let dir = run::scratch("dbf-fixture");
        let path = dir.join("p.shp");
        write(
            &path,
            &Shapes::Points(vec![[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]]),
            None,
        )
        .unwrap();
        let mut dbf = std::fs::read(path.with_extension("dbf")).unwrap();
        dbf[4..8].copy_from_slice(&1_000_000_000u32.to_le_bytes());
        dbf
    };
    let many_v: String = "v 0 0 0\n".repeat(50);
    let cases = vec![
        case(
            "las billion records",
            &["hull", "p.las"],
            error(&["p.las: ", "1000000000 point records"]),
        )
        .file("p.las", las),
        case(
            "dbf billion records",
            &["hull", "p.shp"],
            error(&["p.dbf: ", "1000000000 records for 3 shapes"]),
        )
        .file("p.shp", shapefile_of_points())
        .file("p.dbf", dbf_billion),
        case(
            "obj over budget",
            &["hull", "m.obj", "--max-points", "10"],
            error(&["m.obj: ", "point budget of 10"]),
        )
        .file("m.obj", many_v),
        case(
            "wkt over budget",
            &["hull", "p.wkt", "--max-points", "2"],
            error(&["p.wkt: ", "point budget of 2"]),
        )
        .file("p.wkt", "MULTIPOINT ((0 0), (1 0), (0 1))"),
        case(
            "text stdin over budget",
            &["hull", "-", "--max-points", "3"],
            error(&["<stdin>: ", "point budget of 3"]),
        )
        .stdin(SQUARE),
    ];
    run_table("counts", cases);
}

// ---------------------------------------------------------------------------------------
// Generated cases: every reader × every kind of damage, every command × every small or
// degenerate point set, every output format × every way an output can go wrong, and the
// headers of the binary formats with counts and offsets that lie.

/// The fuzzing corpus file `path`.
fn corpus(path: &str) -> Vec<u8> {
    std::fs::read(
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("fuzz/corpus")
            .join(path),
    )
    .unwrap()
}

/// A `width × height` image, foreground (white) where `ink` says, as PNG or JPEG bytes.
fn image_bytes(
    width: u32,
    height: u32,
    ink: impl Fn(u32, u32) -> bool,
    format: image::ImageFormat,
) -> Vec<u8> {
    let img = image::GrayImage::from_fn(width, height, |x, y| {
        image::Luma([if ink(x, y) { 255 } else { 0 }])
    });
    let mut bytes = std::io::Cursor::new(Vec::new());
    img.write_to(&mut bytes, format).unwrap();
    bytes.into_inner()
}

/// One valid input of every reader, by file name.
fn valid_inputs() -> Vec<(&'static str, Vec<u8>)> {
    let disk = |x: u32, y: u32| (x as i32 - 8).pow(2) + (y as i32 - 8).pow(2) < 30;
    let las = outliner::io::las_read::write(
        &[
            ([0.0, 0.0], 2),
            ([1.0, 0.0], 2),
            ([0.0, 1.0], 2),
            ([1.0, 1.0], 6),
        ],
        None,
    )
    .unwrap();
    vec![
        (
            "p.txt",
            b"0 0\n1 0\n1 1\n0 1\n0.5 0.25\n0.25 0.75\n".to_vec(),
        ),
        ("p.csv", b"x,y\n0,0\n1,0\n1,1\n0,1\n0.5,0.25\n".to_vec()),
        ("p.geojson", corpus("geojson/features.geojson")),
        ("p.wkt", corpus("wkt/points.wkt")),
        ("p.obj", corpus("obj/box.obj")),
        ("p.gltf", corpus("gltf/sparse.gltf")),
        ("p.glb", corpus("gltf/tower.glb")),
        ("p.png", image_bytes(16, 16, disk, image::ImageFormat::Png)),
        ("p.jpg", image_bytes(16, 16, disk, image::ImageFormat::Jpeg)),
        ("p.las", las),
        ("p.shp", shapefile_of_points()),
    ]
}

/// A way of damaging a file's bytes.
type Damage = Box<dyn Fn(&[u8]) -> Vec<u8>>;

/// Damage done to any file: emptied, cut at eight places, bytes overwritten, garbage
/// appended, doubled, a byte-order mark in front, a 2 MiB line in the middle.
fn damages() -> Vec<(String, Damage)> {
    let mut out: Vec<(String, Damage)> = vec![
        ("empty".into(), Box::new(|_| Vec::new())),
        (
            "cut one byte".into(),
            Box::new(|b| b[..b.len() - 1].to_vec()),
        ),
        (
            "garbage after".into(),
            Box::new(|b| [b, b"\x00\xff garbage 1 2\n"].concat()),
        ),
        ("twice".into(), Box::new(|b| [b, b].concat())),
        (
            "byte-order mark".into(),
            Box::new(|b| [b"\xef\xbb\xbf", b].concat()),
        ),
        (
            "2 MiB line".into(),
            Box::new(|b| {
                let at = b.len() / 2;
                [&b[..at], &vec![b'7'; 2 << 20], &b[at..]].concat()
            }),
        ),
    ];
    for k in 1..8 {
        out.push((
            format!("cut at {k}/8"),
            Box::new(move |b| b[..b.len() * k / 8].to_vec()),
        ));
    }
    for (name, byte) in [("0xff", 0xffu8), ("NUL", 0), ("BEL", 7), ("digit", b'9')] {
        for k in [0, 1, 2, 3] {
            out.push((
                format!("{name} at {k}/4"),
                Box::new(move |b| {
                    let mut b = b.to_vec();
                    let at = (b.len() * k / 4).min(b.len() - 1);
                    b[at] = byte;
                    b
                }),
            ));
        }
    }
    out
}

/// Every reader's valid input under every damage: never a panic, a hang or an
/// allocation beyond the limit; an error naming the file, or points read and accounted.
#[test]
fn every_reader_survives_every_damage() {
    let mut cases = Vec::new();
    for (file, bytes) in valid_inputs() {
        cases.push(case(file, &["delaunay", file], Expect::Sound(file)).file(file, bytes.clone()));
        for (damage, apply) in damages() {
            let name = format!("{file} {damage}");
            let damaged = apply(&bytes);
            let expect = if damaged.is_empty() {
                error(&[file, "empty"])
            } else {
                Expect::Sound(file)
            };
            cases.push(case(&name, &["delaunay", file], expect).file(file, damaged.clone()));
            // The same bytes on standard input (read as text unless the bytes say more).
            if file == "p.txt" || file == "p.geojson" {
                cases
                    .push(case(&name, &["delaunay", "-"], Expect::Sound("<stdin>")).stdin(damaged));
            }
        }
    }
    run_table("damage", cases);
}

/// The text formats' line endings and separators, and every value a coordinate can take:
/// CRLF, blank lines, tabs and semicolons read the same points (a lone CR, old Mac OS's line
/// end, is not one: a clear error naming the line); NaN, infinities, numbers beyond a
/// double and hexadecimal are errors naming the file (and the line, for text and OBJ),
/// subnormals and negative zero are points.
#[test]
fn text_formats_take_every_line_ending_and_refuse_every_non_number() {
    let text = "0 0\n1 0\n1 1\n0 1\n0.5 0.25\n";
    let csv = "x,y\n0,0\n1,0\n1,1\n0,1\n0.5,0.25\n";
    let geojson = |v: &str| {
        format!(
            r#"{{"type": "MultiPoint", "coordinates": [[0, 0], [{v}, 0], [1, 1], [0, 1], [0.5, 0.25]]}}"#
        )
    };
    let wkt = |v: &str| format!("MULTIPOINT ((0 0), ({v} 0), (1 1), (0 1), (0.5 0.25))");
    let obj = |v: &str| format!("v 0 0 0\nv {v} 0 0\nv 1 1 0\nv 0 1 0\nv 0.5 0.25 0\n");
    let mut cases = Vec::new();
    for (ending, with) in [
        ("CRLF", "\r\n"),
        ("LF LF", "\n\n"),
        ("CRLF CRLF", "\r\n\r\n"),
    ] {
        cases.push(
            case(ending, &["delaunay", "p.txt"], Expect::Points(5))
                .file("p.txt", text.replace('\n', with)),
        );
        cases.push(
            case(ending, &["delaunay", "p.csv"], Expect::Points(5))
                .file("p.csv", csv.replace('\n', with)),
        );
        cases.push(
            case(ending, &["delaunay", "p.obj"], Expect::Points(5))
                .file("p.obj", obj("1").replace('\n', with)),
        );
    }
    for (file, lines) in [("p.txt", text), ("p.csv", csv)] {
        cases.push(
            case("CR", &["delaunay", file], error(&[&format!("{file}:1:")]))
                .file(file, lines.replace('\n', "\r")),
        );
    }
    for (name, separator) in [
        ("tabs", "\t"),
        ("semicolons", ";"),
        ("spaces", "   "),
        ("comma space", ", "),
    ] {
        cases.push(
            case(name, &["delaunay", "p.txt"], Expect::Points(5))
                .file("p.txt", text.replace(' ', separator)),
        );
    }
    let bad = [
        "NaN", "nan", "-NaN", "inf", "-inf", "Infinity", "1e309", "-1e309", "1e99999", "0x10",
        "--1", "1e", ".", "+-1",
    ];
    for v in bad {
        let line = format!("0 0\n{v} 0\n1 1\n0 1\n");
        cases.push(case(v, &["delaunay", "p.txt"], error(&["p.txt:2:"])).file("p.txt", line));
        cases.push(
            case(v, &["delaunay", "p.csv"], error(&["p.csv:3:"]))
                .file("p.csv", format!("x,y\n0,0\n{v},0\n1,1\n0,1\n")),
        );
        cases.push(
            case(v, &["delaunay", "p.geojson"], error(&["p.geojson"]))
                .file("p.geojson", geojson(v)),
        );
        cases.push(case(v, &["delaunay", "p.wkt"], error(&["p.wkt"])).file("p.wkt", wkt(v)));
        cases.push(
            case(v, &["delaunay", "p.obj"], error(&["p.obj: OBJ line 2"])).file("p.obj", obj(v)),
        );
    }
    for v in [
        "5e-324",
        "-0",
        "-0.0",
        "2.2250738585072014e-308",
        "1.7976931348623157e308",
        "1e-300",
        "0.1e1",
    ] {
        let line = format!("0 0\n{v} 0\n1 1\n0 1\n");
        cases.push(case(v, &["delaunay", "p.txt"], Expect::Points(4)).file("p.txt", line));
        cases.push(
            case(v, &["delaunay", "p.geojson"], Expect::Points(5)).file("p.geojson", geojson(v)),
        );
        cases.push(case(v, &["delaunay", "p.wkt"], Expect::Points(5)).file("p.wkt", wkt(v)));
        cases.push(case(v, &["delaunay", "p.obj"], Expect::Points(5)).file("p.obj", obj(v)));
    }
    run_table("values", cases);
}

/// The 36 bytes of [`gltf_reading`]'s triangle: `f32` positions (0,0,0), (1,0,0), (0,1,0).
fn triangle_buffer() -> Vec<u8> {
    [0f32, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0]
        .iter()
        .flat_map(|x| x.to_le_bytes())
        .collect()
}

/// GeoJSON and glTF with every JSON type where another is due, and nesting too deep.
#[test]
fn json_inputs_of_the_wrong_types_are_clear_errors() {
    let wrong = [
        "null",
        "true",
        "\"0 0\"",
        "{}",
        "1",
        "[]",
        "[[]]",
        "[[[[[[0]]]]]]",
        "[1e999]",
        "-1",
        "1e20",
        "\"3\"",
    ];
    let mut cases = Vec::new();
    for w in wrong {
        for template in [
            r#"{"type": "MultiPoint", "coordinates": W}"#,
            r#"{"type": "MultiPoint", "coordinates": [[0, 0], W, [1, 1]]}"#,
            r#"{"type": W, "coordinates": [[0, 0], [1, 0], [1, 1]]}"#,
            r#"{"type": "FeatureCollection", "features": W}"#,
            r#"{"type": "FeatureCollection", "features": [{"type": "Feature", "properties": {}, "geometry": W}]}"#,
            r#"{"type": "GeometryCollection", "geometries": W}"#,
        ] {
            let text = template.replace('W', w);
            cases.push(
                case(
                    &text,
                    &["delaunay", "p.geojson"],
                    Expect::Sound("p.geojson"),
                )
                .file("p.geojson", text),
            );
        }
        // glTF: every field of the one-triangle document given the wrong value.
        for (path, key) in [
            ("accessors", "count"),
            ("accessors", "componentType"),
            ("accessors", "type"),
            ("accessors", "bufferView"),
            ("accessors", "byteOffset"),
            ("bufferViews", "byteLength"),
            ("bufferViews", "byteOffset"),
            ("bufferViews", "buffer"),
            ("bufferViews", "byteStride"),
            ("buffers", "byteLength"),
            ("buffers", "uri"),
            ("nodes", "mesh"),
            ("nodes", "children"),
            ("scenes", "nodes"),
        ] {
            let mut doc: Value = serde_json::from_str(&gltf_reading("b.bin", 36)).unwrap();
            doc[path][0][key] = serde_json::from_str(w).unwrap_or(Value::Null);
            cases.push(
                case(
                    &format!("gltf {path}.{key} = {w}"),
                    &["delaunay", "m.gltf"],
                    Expect::Sound("m.gltf"),
                )
                .file("m.gltf", doc.to_string())
                .file("b.bin", triangle_buffer()),
            );
        }
    }
    for depth in [64, 1000, 100_000] {
        let nested = format!("{}0{}", "[".repeat(depth), "]".repeat(depth));
        let gltf = gltf_reading("b.bin", 36).replacen(
            "\"asset\"",
            &format!("\"extras\": {nested}, \"asset\""),
            1,
        );
        cases.push(
            case(
                &format!("gltf depth {depth}"),
                &["delaunay", "m.gltf"],
                Expect::Sound("m.gltf"),
            )
            .file("m.gltf", gltf),
        );
        let geojson = format!(
            r#"{{"type": "Feature", "properties": {nested}, "geometry": {{"type": "Point", "coordinates": [0, 0]}}}}"#
        );
        cases.push(
            case(
                &format!("geojson depth {depth}"),
                &["delaunay", "p.geojson"],
                Expect::Sound("p.geojson"),
            )
            .file("p.geojson", geojson),
        );
    }
    run_table("json-types", cases);
}

/// Every command on every small or degenerate point set: none, one, two, three points,
/// collinear ones, duplicates, all equal, a cocircular grid, a sliver, extreme ranges.
/// Each gives its result with every point accounted for, or one clear error; an empty
/// input is an error unless `--allow-empty` asks for it.
#[test]
fn every_command_takes_every_small_or_degenerate_set() {
    let m = f64::MAX;
    let sets: Vec<(&str, Vec<[f64; 2]>)> = vec![
        ("one", vec![[1.0, 2.0]]),
        ("two", vec![[0.0, 0.0], [1.0, 1.0]]),
        ("three", vec![[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]]),
        ("three collinear", vec![[0.0, 0.0], [1.0, 1.0], [2.0, 2.0]]),
        (
            "ten collinear",
            (0..10).map(|i| [i as f64, -2.0 * i as f64]).collect(),
        ),
        ("duplicates", [[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]].repeat(4)),
        ("all equal", vec![[3.0, 4.0]; 7]),
        ("two distinct", [[0.0, 0.0], [5.0, 5.0]].repeat(3)),
        (
            "grid",
            (0..16).map(|i| [(i % 4) as f64, (i / 4) as f64]).collect(),
        ),
        (
            "sliver",
            vec![[0.0, 0.0], [1e6, 0.0], [5e5, 1e-9], [2e5, -1e-9]],
        ),
        (
            "negative zero",
            vec![[0.0, 0.0], [-0.0, 1.0], [1.0, -0.0], [-0.0, -0.0]],
        ),
        ("huge range", vec![[-m, -m], [m, m], [m, -m], [0.0, 5e-324]]),
        (
            "tiny range",
            vec![
                [1.0, 1.0],
                [1.0 + f64::EPSILON, 1.0],
                [1.0, 1.0 + f64::EPSILON],
            ],
        ),
    ];
    let mut commands: Vec<Vec<&str>> = COMMANDS.iter().map(|c| c.to_vec()).collect();
    commands.extend([
        vec!["alpha", "--radius", "1"],
        vec!["alpha", "--radius", "1", "--mode", "general"],
        vec!["chi", "--ratio", "0.5", "--allow-holes"],
        vec!["chi", "--target-vertices", "3"],
    ]);
    let mut cases = Vec::new();
    for command in &commands {
        let mut args = command.clone();
        args.push("p.txt");
        for (name, points) in &sets {
            cases.push(case(name, &args, Expect::Sound("p.txt")).file("p.txt", text_of(points)));
        }
        cases.push(case("empty", &args, error(&["p.txt", "empty"])).file("p.txt", ""));
        cases.push(
            case("comments only", &args, error(&["p.txt", "no points"]))
                .file("p.txt", "# nothing\n"),
        );
        let mut allowed = args.clone();
        allowed.push("--allow-empty");
        // Allowed: an empty result, or the method's own clear error (no triangle).
        cases.push(
            case("empty allowed", &allowed, Expect::PointsOr(0, "p.txt"))
                .file("p.txt", "# nothing\n"),
        );
    }
    run_table("degenerate", cases);
}

/// Every output format × every way an output can go wrong: the input however spelled (the
/// same name, `./`, `sub/..`, a symbolic link, a hard link), a folder, a path through a
/// file, a missing folder, one path twice, a second target that fails after a good
/// first. Each is an error before any work, leaving the folder as it was; a good target
/// alone is written whole, with no temporary file beside it.
#[test]
fn every_output_format_refuses_every_bad_target() {
    let formats = ["json", "geojson", "wkt", "svg", "png", "csv", "obj", "shp"];
    let commands: [&[&str]; 4] = [
        &["hull"],
        &["alpha", "--optimal"],
        &["nn-crust"],
        &["voronoi"],
    ];
    let mut cases = Vec::new();
    for ext in formats {
        // The input has the output's extension (read as text), so that it can be named
        // as an output.
        let input = format!("in.{ext}");
        for command in commands {
            let run = |targets: &[String]| -> Vec<String> {
                let mut args: Vec<String> = command.iter().map(|s| s.to_string()).collect();
                args.extend([input.clone(), "--format".into(), "text".into()]);
                for target in targets {
                    args.extend(["-o".into(), target.clone()]);
                }
                args
            };
            let one = |target: String| run(&[target]);
            let bad: Vec<(&str, Vec<String>, String)> = vec![
                ("the input", one(input.clone()), "input".into()),
                ("./input", one(format!("./{input}")), "input".into()),
                (
                    "sub/../input",
                    one(format!("sub/../{input}")),
                    "input".into(),
                ),
                (
                    "a link to the input",
                    one(format!("link.{ext}")),
                    "input".into(),
                ),
                (
                    "a hard link to the input",
                    one(format!("hard.{ext}")),
                    "input".into(),
                ),
                ("a folder", one(format!("sub.{ext}")), format!("sub.{ext}")),
                (
                    "through a file",
                    one(format!("{input}/x.{ext}")),
                    format!("x.{ext}"),
                ),
                (
                    "a missing folder",
                    one(format!("none/x.{ext}")),
                    format!("none/x.{ext}"),
                ),
                (
                    "twice",
                    run(&[format!("o.{ext}"), format!("o.{ext}")]),
                    format!("o.{ext}"),
                ),
                (
                    "good then missing",
                    run(&[format!("o.{ext}"), "none/o.json".into()]),
                    "none/o.json".into(),
                ),
                (
                    "missing then good",
                    run(&["none/o.json".into(), format!("o.{ext}")]),
                    "none/o.json".into(),
                ),
            ];
            for (name, args, piece) in bad {
                let args: Vec<&str> = args.iter().map(String::as_str).collect();
                let (folder, link, hard) = (
                    format!("sub.{ext}"),
                    format!("link.{ext}"),
                    format!("hard.{ext}"),
                );
                cases.push(
                    case(name, &args, error(&[&piece]))
                        .file(&input, SQUARE)
                        .entry("sub", File::Dir)
                        .entry(&folder, File::Dir)
                        .entry(&link, File::Link(input.clone()))
                        .entry(&hard, File::HardLink(input.clone())),
                );
            }
            let written = format!("o.{ext}");
            let args = one(written.clone());
            let args: Vec<&str> = args.iter().map(String::as_str).collect();
            let check: CheckFn = Box::new(move |dir, _| {
                let names: Vec<String> = std::fs::read_dir(dir)
                    .unwrap()
                    .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
                    .filter(|n| !n.starts_with("in."))
                    .collect();
                // A shapefile is its .shp, .shx and .dbf.
                let only_outputs = names
                    .iter()
                    .all(|n| n.starts_with("o.") && !n.ends_with(".tmp"));
                let size = std::fs::metadata(dir.join(&written)).map_or(0, |m| m.len());
                (only_outputs && size > 0)
                    .then_some(())
                    .ok_or(format!("{names:?}, {written} of {size} bytes"))
            });
            cases.push(case("good", &args, Expect::Check(check)).file(&input, SQUARE));
        }
    }
    run_table("targets", cases);
}

/// The binary formats' headers with every count, length and offset replaced by values that
/// lie (0, 1, the largest, beyond the file): an error naming the file, or the points.
#[test]
fn binary_headers_that_lie_are_refused_or_read() {
    let las =
        outliner::io::las_read::write(&[([0.0, 0.0], 2), ([1.0, 0.0], 2), ([0.0, 1.0], 2)], None)
            .unwrap();
    let shp = shapefile_of_points();
    let glb = corpus("gltf/tower.glb");
    // (file, bytes, fields as (name, offset, width, big-endian)).
    type Field = (&'static str, usize, usize, bool);
    let formats: Vec<(&str, Vec<u8>, Vec<Field>)> = vec![
        (
            "p.las",
            las,
            vec![
                ("header size", 94, 2, false),
                ("offset to points", 96, 4, false),
                ("variable records", 100, 4, false),
                ("point format", 104, 1, false),
                ("record length", 105, 2, false),
                ("legacy count", 107, 4, false),
                ("count", 247, 8, false),
            ],
        ),
        (
            "p.shp",
            shp,
            vec![
                ("file code", 0, 4, true),
                ("file length", 24, 4, true),
                ("version", 28, 4, false),
                ("shape type", 32, 4, false),
                ("record number", 100, 4, true),
                ("content length", 104, 4, true),
                ("record shape type", 108, 4, false),
            ],
        ),
        (
            "p.glb",
            glb,
            vec![
                ("version", 4, 4, false),
                ("length", 8, 4, false),
                ("JSON chunk length", 12, 4, false),
                ("JSON chunk type", 16, 4, false),
            ],
        ),
    ];
    let mut cases = Vec::new();
    for (file, bytes, fields) in formats {
        for (name, at, width, big) in fields {
            let mut values: Vec<u64> = vec![
                0,
                1,
                2,
                3,
                0xff,
                bytes.len() as u64 + 1,
                1 << (8 * width - 1),
            ];
            values.push(if width == 8 {
                u64::MAX
            } else {
                (1u64 << (8 * width)) - 1
            });
            for value in values {
                let mut patched = bytes.clone();
                let le = value.to_le_bytes();
                for k in 0..width {
                    patched[at + k] = if big { le[width - 1 - k] } else { le[k] };
                }
                cases.push(
                    case(
                        &format!("{file} {name} = {value}"),
                        &["delaunay", file],
                        Expect::Sound(file),
                    )
                    .file(file, patched),
                );
            }
        }
    }
    run_table("headers", cases);
}

/// glTF structures: sparse accessors whose counts and indices lie, node graphs with
/// cycles, shared or missing children and deep chains, scenes naming missing nodes.
#[test]
fn gltf_structures_that_lie_are_refused_or_read() {
    let base = || -> Value { serde_json::from_str(&gltf_reading("b.bin", 36)).unwrap() };
    let mut docs: Vec<(String, Value)> = Vec::new();
    for (name, sparse) in [
        (
            "sparse count above count",
            serde_json::json!({"count": 9, "indices": {"bufferView": 0, "componentType": 5125}, "values": {"bufferView": 0}}),
        ),
        (
            "sparse count 0",
            serde_json::json!({"count": 0, "indices": {"bufferView": 0, "componentType": 5125}, "values": {"bufferView": 0}}),
        ),
        (
            "sparse indices as floats",
            serde_json::json!({"count": 1, "indices": {"bufferView": 0, "componentType": 5126}, "values": {"bufferView": 0}}),
        ),
        (
            "sparse without values",
            serde_json::json!({"count": 1, "indices": {"bufferView": 0, "componentType": 5125}}),
        ),
        (
            "sparse missing view",
            serde_json::json!({"count": 1, "indices": {"bufferView": 7, "componentType": 5125}, "values": {"bufferView": 7}}),
        ),
        (
            "sparse huge offset",
            serde_json::json!({"count": 1, "indices": {"bufferView": 0, "byteOffset": 4_000_000_000u64, "componentType": 5125}, "values": {"bufferView": 0}}),
        ),
    ] {
        let mut doc = base();
        doc["accessors"][0]["sparse"] = sparse;
        docs.push((name.into(), doc));
        let mut doc = base();
        doc["accessors"][0]["sparse"] = docs.last().unwrap().1["accessors"][0]["sparse"].clone();
        doc["accessors"][0]
            .as_object_mut()
            .unwrap()
            .remove("bufferView");
        docs.push((format!("{name}, no bufferView"), doc));
    }
    let chain: Vec<Value> = (0..10_000)
        .map(|k| {
            if k < 9_999 {
                serde_json::json!({"children": [k + 1]})
            } else {
                serde_json::json!({"mesh": 0})
            }
        })
        .collect();
    for (name, nodes, scene) in [
        (
            "own child",
            serde_json::json!([{"mesh": 0, "children": [0]}]),
            serde_json::json!([0]),
        ),
        (
            "missing child",
            serde_json::json!([{"mesh": 0, "children": [5]}]),
            serde_json::json!([0]),
        ),
        (
            "missing mesh",
            serde_json::json!([{"mesh": 3}]),
            serde_json::json!([0]),
        ),
        (
            "scene names a missing node",
            serde_json::json!([{"mesh": 0}]),
            serde_json::json!([4]),
        ),
        (
            "scene names a child",
            serde_json::json!([{"children": [1]}, {"mesh": 0}]),
            serde_json::json!([0, 1]),
        ),
        (
            "scene names a node twice",
            serde_json::json!([{"mesh": 0}]),
            serde_json::json!([0, 0]),
        ),
        (
            "no scene nodes",
            serde_json::json!([{"mesh": 0}]),
            serde_json::json!([]),
        ),
        (
            "chain of 10000",
            Value::Array(chain),
            serde_json::json!([0]),
        ),
        (
            "a non-finite matrix",
            serde_json::json!([{"mesh": 0, "matrix": [1e308, 0, 0, 0, 0, 1e308, 0, 0, 0, 0, 1e308, 0, 1e308, 1e308, 0, 1]}, ]),
            serde_json::json!([0]),
        ),
        (
            "a zero scale",
            serde_json::json!([{"mesh": 0, "scale": [0, 0, 0]}]),
            serde_json::json!([0]),
        ),
    ] {
        let mut doc = base();
        doc["nodes"] = nodes;
        doc["scenes"][0]["nodes"] = scene;
        docs.push((name.into(), doc));
    }
    let cases = docs
        .into_iter()
        .map(|(name, doc)| {
            case(&name, &["delaunay", "m.gltf"], Expect::Sound("m.gltf"))
                .file("m.gltf", doc.to_string())
                .file("b.bin", triangle_buffer())
        })
        .collect();
    run_table("gltf-structures", cases);
}

/// Images at the edges: one pixel, one row, all foreground, all background, foreground
/// covering the border, a checkerboard, each through every way of taking points.
#[test]
fn images_at_the_edges_are_refused_or_read() {
    type Ink = fn(u32, u32) -> bool;
    let images: Vec<(&str, u32, u32, Ink)> = vec![
        ("1x1 white", 1, 1, |_, _| true),
        ("1x1 black", 1, 1, |_, _| false),
        ("one row", 9, 1, |x, _| x % 3 == 0),
        ("one column", 1, 9, |_, y| y > 3),
        ("all foreground", 12, 12, |_, _| true),
        ("all background", 12, 12, |_, _| false),
        ("frame", 12, 12, |x, y| {
            x == 0 || y == 0 || x == 11 || y == 11
        }),
        ("border half", 12, 12, |x, _| x < 6),
        ("checkerboard", 12, 12, |x, y| (x + y) % 2 == 0),
        ("one pixel inside", 12, 12, |x, y| x == 5 && y == 5),
    ];
    let modes: [&[&str]; 6] = [
        &["hull"],
        &["hull", "--pixels", "fill"],
        &["hull", "--pixels", "boundary"],
        &["crust", "--pixels", "blobs"],
        &["alpha"],
        &["hull", "--invert"],
    ];
    let mut cases = Vec::new();
    for (name, w, h, ink) in images {
        for format in [image::ImageFormat::Png, image::ImageFormat::Jpeg] {
            let file = if format == image::ImageFormat::Png {
                "p.png"
            } else {
                "p.jpg"
            };
            let bytes = image_bytes(w, h, ink, format);
            for mode in modes {
                let mut args = mode.to_vec();
                args.push(file);
                cases.push(case(name, &args, Expect::Sound(file)).file(file, bytes.clone()));
            }
        }
    }
    run_table("images", cases);
}

/// The JSON result without its step times, which differ from run to run.
fn without_times(mut json: Value) -> Value {
    if let Some(stats) = json["stats"].as_object_mut() {
        stats.remove("time_ms");
    }
    json
}

/// Batch mode on a folder holding one input of every reader, all undamaged or all damaged
/// the same way: every input that fails alone is named as failed (and the run fails), every
/// one that succeeds alone has its output, the same as alone, and nothing else is written.
#[test]
fn batch_runs_keep_every_input_to_itself() {
    let mut cases = Vec::new();
    let mut all: Vec<(String, Damage)> =
        vec![("undamaged".into(), Box::new(|b: &[u8]| b.to_vec()))];
    all.extend(damages());
    for (damage, apply) in all {
        // Distinct stems: the reader's extension.
        let files: Vec<(String, Vec<u8>)> = valid_inputs()
            .into_iter()
            .map(|(file, bytes)| {
                let ext = file.rsplit('.').next().unwrap();
                (format!("in/{ext}.{ext}"), apply(&bytes))
            })
            .collect();
        let names: Vec<String> = files.iter().map(|(name, _)| name.clone()).collect();
        let check: CheckFn = Box::new(move |dir, out| {
            let err = String::from_utf8_lossy(&out.stderr);
            let mut failed = 0;
            for name in &names {
                let stem = name.rsplit('/').next().unwrap().split('.').next().unwrap();
                let alone = run::run_in(dir, &["delaunay", name, "--json"]);
                let written = dir.join("out").join(format!("{stem}.json"));
                if alone.status.success() {
                    let want = without_times(
                        serde_json::from_slice(&alone.stdout).map_err(|e| e.to_string())?,
                    );
                    let got =
                        std::fs::read(&written).map_err(|e| format!("{name}: no output: {e}"))?;
                    let got = without_times(
                        serde_json::from_slice(&got).map_err(|e| format!("{name}: {e}"))?,
                    );
                    if got != want {
                        return Err(format!("{name}: the batch output is not the one alone"));
                    }
                } else {
                    failed += 1;
                    if written.exists() {
                        return Err(format!("{name} failed alone but has an output"));
                    }
                    if !err.contains(&format!("outliner: error: {name}")) {
                        return Err(format!("{name} failed alone and is not named: {err}"));
                    }
                }
            }
            let outputs = std::fs::read_dir(dir.join("out")).map_or(0, |d| d.count());
            if outputs != names.len() - failed {
                return Err(format!(
                    "{outputs} files in out/ for {} inputs read",
                    names.len() - failed
                ));
            }
            if out.status.success() != (failed == 0) {
                return Err(format!(
                    "exit {:?} with {failed} inputs failed",
                    out.status.code()
                ));
            }
            Ok(())
        });
        let mut c = case(
            &damage,
            &["delaunay", "in", "--output-dir", "out", "-o", "{stem}.json"],
            Expect::Any(check),
        );
        for (name, bytes) in files {
            c = c.file(&name, bytes);
        }
        cases.push(c);
    }
    run_table("batch", cases);
}

/// A shapefile's sidecars (`.shx`, `.dbf`, `.prj`) under every damage, beside a sound
/// `.shp`: an error naming the damaged file, or the points.
#[test]
fn shapefile_sidecars_survive_every_damage() {
    use outliner::io::shapefile_write::{Shapes, write};
    let dir = run::scratch("sidecar-fixture");
    let path = dir.join("p.shp");
    let prj = r#"GEOGCS["GCS_WGS_1984",DATUM["D_WGS_1984",SPHEROID["WGS_1984",6378137,298.257223563]],PRIMEM["Greenwich",0],UNIT["Degree",0.0174532925199433]]"#;
    write(
        &path,
        &Shapes::Points(vec![[0.0, 0.0], [1.0, 0.0], [0.0, 1.0], [1.0, 1.0]]),
        Some(prj),
    )
    .unwrap();
    let files: Vec<(String, Vec<u8>)> = ["shp", "shx", "dbf", "prj"]
        .iter()
        .map(|ext| {
            (
                format!("p.{ext}"),
                std::fs::read(path.with_extension(ext)).unwrap(),
            )
        })
        .collect();
    let mut cases = Vec::new();
    for damaged in ["p.shx", "p.dbf", "p.prj"] {
        for (damage, apply) in damages() {
            let mut c = case(
                &format!("{damaged} {damage}"),
                &["delaunay", "p.shp"],
                Expect::Sound(damaged),
            );
            for (name, bytes) in &files {
                let bytes = if name == damaged {
                    apply(bytes)
                } else {
                    bytes.clone()
                };
                c = c.file(name, bytes);
            }
            cases.push(c);
        }
    }
    run_table("sidecars", cases);
}

/// File names holding control characters (an escape sequence, a bell, a newline, a tab,
/// DEL) or thousands of characters, as inputs and as outputs, one and in batch: the error
/// line escapes them and stays short (both checked on every run), and still says what was
/// wrong.
#[test]
fn names_with_control_characters_or_thousands_of_characters_are_escaped_and_cut() {
    let long = "n".repeat(3000);
    let names = [
        "a\u{1b}[2J\u{1b}[31mb".to_string(),
        "bell\u{7}".into(),
        "new\nline".into(),
        "tab\there".into(),
        "del\u{7f}".into(),
        "zero\u{200b}width".into(),
        long.clone(),
    ];
    let mut cases = Vec::new();
    for name in &names {
        let file = format!("{}.txt", name.chars().take(200).collect::<String>());
        cases.push(
            case(
                "empty input",
                &["hull", &file],
                error(&["the input is empty"]),
            )
            .file(&file, ""),
        );
        cases.push(case(
            "missing input",
            &["hull", &format!("{name}.txt")],
            error(&["outliner: error: "]),
        ));
        cases.push(
            case(
                "bad line",
                &["hull", &file],
                error(&[":2:", "expected two numbers"]),
            )
            .file(&file, "0 0\nx\n1 1\n"),
        );
        cases.push(
            case(
                "output in a missing folder",
                &["hull", "p.txt", "-o", &format!("{name}/o.json")],
                error(&["does not exist"]),
            )
            .file("p.txt", SQUARE),
        );
        let output = format!("{}.json", name.chars().take(200).collect::<String>());
        let written = output.clone();
        let whole: CheckFn = Box::new(move |dir, _| {
            let json: Value = serde_json::from_slice(
                &std::fs::read(dir.join(&written)).map_err(|e| e.to_string())?,
            )
            .map_err(|e| e.to_string())?;
            (json["input"]["points"] == 5)
                .then_some(())
                .ok_or(format!("{json}"))
        });
        cases.push(
            case(
                "output named strangely",
                &["hull", "p.txt", "-o", &output],
                Expect::Check(whole),
            )
            .file("p.txt", SQUARE),
        );
        let batch: CheckFn = Box::new(|dir, out| {
            let err = String::from_utf8_lossy(&out.stderr);
            let good = dir.join("out/good.json").exists();
            (!out.status.success()
                && good
                && err.contains("1 of 2 inputs failed")
                && err.contains("the input is empty"))
            .then_some(())
            .ok_or(format!(
                "{:?}, out/good.json {good}: {err}",
                out.status.code()
            ))
        });
        cases.push(
            case(
                "batch",
                &["hull", "in", "--output-dir", "out", "-o", "{stem}.json"],
                Expect::Any(batch),
            )
            .file("in/good.txt", SQUARE)
            .file(&format!("in/{file}"), ""),
        );
    }
    run_table("names", cases);
}

/// Numbers in messages are written short: a spacing of 10⁻³⁰⁰ is `1e-300`, not three
/// hundred digits.
#[test]
fn numbers_in_messages_are_short() {
    let building = corpus("obj/building.obj");
    let cases = vec![
        case(
            "tiny spacing",
            &[
                "hull",
                "b.obj",
                "--slice",
                "y=1",
                "--slice-spacing",
                "1e-300",
            ],
            error(&["b.obj: a spacing of 1e-300 along a cut", "gives more than"]),
        )
        .file("b.obj", building.clone()),
        case(
            "subnormal spacing",
            &[
                "hull",
                "b.obj",
                "--slice",
                "y=1",
                "--slice-spacing",
                "5e-324",
            ],
            error(&["a spacing of 5e-324 along"]),
        )
        .file("b.obj", building),
    ];
    run_table("numbers", cases);
}
