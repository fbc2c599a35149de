//! Every curve method on a large evaluation of real and generated samples, each input
//! shuffled, scored against its truth: exact recovery and right topology (one simple curve
//! per true curve, in order), pooled per kind of input and per method.
//!
//! ```text
//! cargo run --release --example curves_eval -- [--sets] [--pictures DIR] [--data DIR] [--only NAME]
//! ```
//!
//! The kinds:
//! - `dev`: the development set of real samples (drawings, scans, noisy outlines, sparse
//!   shapes), read from `DIR/curves` (default `../shared/data/external`): `NAME.txt` with one
//!   `x y` per line and `NAME.truth.json` with `{"curves": [{"closed", "vertices"}]}`.
//! - `clean`: ε-samples (ε 0.2–0.5) of the smooth closed catalogue shapes.
//! - `drawing`: the SVG drawings of `DIR/sampling2d`, sampled clean (ε 0.33 where smooth,
//!   evenly otherwise): open strokes, closed outlines, curves that touch.
//! - `noise`: even samples of closed shapes and drawings with Gaussian noise across the
//!   curve of 0.25–2× the sample spacing.
//! - `jitter`: the same with noise in every direction (it moves samples along the curve
//!   too, so their true order is partly lost).
//! - `corners`: sparse polygons with sharp corners (2–4 samples per side, corners sampled).
//! - `staircase`: pixel outlines of disks, stretched.
//! - `open`: open catalogue curves, ε-sampled and sparse.
//! - `junction`: T-junctions at 45–135°.
//! - `band`: thick bands of points (a scanned stroke) around a curve; the truth orders them
//!   along the centre line, so only the right topology can be reached.
//!
//! The external data are GPL material kept outside the repository: kinds whose files are
//! absent are skipped (and said so). With `--sets` every set's score is printed; with
//! `--pictures DIR` a picture of every result that is not exact goes to `DIR/SET-METHOD.png`;
//! `--only NAME` keeps the sets whose name contains NAME.
//! Each set is also run under a second shuffle, and a method whose edges differ between the
//! two is counted in the `unstable` column. NN-crust and HNN-crust run as published and,
//! as `nn-ends` and `hnn-ends`, with `open_ends`.

use outliner::delaunay::Triangulation;
use outliner::geometry::BoundingBox;
use outliner::geometry::Point;
use outliner::reconstruct::curve::{Method, reconstruct_with};
use outliner::reconstruct::nn_crust::NeighbourOptions;
use outliner::render::{Color, Scene, Shapes, Style, png};
use outliner::synth::drawn::{staircase_disk, t_junction};
use outliner::synth::sample::{CurveSampling, Sample, TrueCurve, Truth, sample_curves};
use outliner::synth::score::score_curves;
use outliner::synth::shapes::{self, Shape, ShapeKind};
use outliner::synth::svg::shape_from_svg;
use rand::rngs::StdRng;
use rand::seq::SliceRandom;
use rand::{RngExt, SeedableRng};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// One evaluation set.
struct Case {
    kind: &'static str,
    name: String,
    points: Vec<Point>,
    truth: Truth,
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let value = |flag: &str| {
        args.iter()
            .position(|a| a == flag)
            .and_then(|i| args.get(i + 1))
            .map(PathBuf::from)
    };
    let data = value("--data").unwrap_or_else(|| PathBuf::from("../shared/data/external"));
    let pictures = value("--pictures");
    let per_set = args.iter().any(|a| a == "--sets");
    let only = value("--only").map(|p| p.to_string_lossy().into_owned());
    if let Some(dir) = &pictures {
        std::fs::create_dir_all(dir)?;
    }
    let mut cases = Vec::new();
    dev(&data.join("curves"), &mut cases)?;
    clean(&mut cases)?;
    drawings(&data.join("sampling2d"), &mut cases)?;
    noisy(&data.join("sampling2d"), &mut cases)?;
    corners(&mut cases);
    staircases(&mut cases);
    open(&mut cases)?;
    junctions(&mut cases);
    bands(&mut cases);
    if let Some(only) = &only {
        cases.retain(|c| c.name.contains(only.as_str()));
    }
    let mut kinds: Vec<&str> = Vec::new();
    for case in &cases {
        if !kinds.contains(&case.kind) {
            kinds.push(case.kind);
        }
    }
    // Every method as published, then NN-crust and HNN-crust with open ends.
    let open_ends = NeighbourOptions::default().with_open_ends(true);
    let mut runs: Vec<(&str, Method, NeighbourOptions)> = Method::ALL
        .iter()
        .map(|&m| (m.name(), m, NeighbourOptions::default()))
        .collect();
    runs.insert(2, ("nn-ends", Method::NnCrust, open_ends));
    runs.insert(4, ("hnn-ends", Method::HnnCrust, open_ends));
    // (kind, method) -> (sets, exact, right, unstable, false edges at true stroke ends)
    let mut table: BTreeMap<(&str, &str), [usize; 5]> = BTreeMap::new();
    if per_set {
        println!(
            "{:<10} {:<28} {:>5} {:<10} {:>5} {:>5} {:>6} {:>6} {:>5} {:>6} {:>4} {:>5} {:>6}  reason",
            "kind",
            "set",
            "n",
            "method",
            "exact",
            "right",
            "prec",
            "recall",
            "comp",
            "branch",
            "ends",
            "left",
            "order"
        );
    }
    for case in &cases {
        let (points, truth, _) = shuffled(&case.points, &case.truth, 1);
        let (again, _, _) = shuffled(&case.points, &case.truth, 2);
        let (t, t2) = (Triangulation::new(&points)?, Triangulation::new(&again)?);
        for &(label, method, options) in &runs {
            let r = reconstruct_with(&t, method, &options)?;
            let s = score_curves(&truth, &r.reconstruction.index_edges());
            // Edges as pairs of coordinates: a duplicated point is merged onto whichever of
            // its copies comes first in the input, so indices may differ where points do not.
            let by_points = |edges: Vec<[usize; 2]>, points: &[Point]| {
                let mut e: Vec<[[u64; 2]; 2]> = edges
                    .into_iter()
                    .map(|e| {
                        let [a, b] = e.map(|i| points[i].map(f64::to_bits));
                        [a.min(b), a.max(b)]
                    })
                    .collect();
                e.sort_unstable();
                e
            };
            let other = reconstruct_with(&t2, method, &options)?;
            let stable = by_points(r.reconstruction.index_edges(), &points)
                == by_points(other.reconstruction.index_edges(), &again);
            let row = table.entry((case.kind, label)).or_default();
            row[0] += 1;
            row[1] += usize::from(s.is_exact());
            row[2] += usize::from(s.topology_right());
            row[3] += usize::from(!stable);
            let at_ends = false_edges_at_ends(&points, &truth, &r.reconstruction.index_edges());
            row[4] += at_ends;
            if per_set {
                println!(
                    "{:<10} {:<28} {:>5} {:<10} {:>5} {:>5} {:>6.3} {:>6.3} {:>5} {:>6} {:>4} {:>5} {:>6}  {}",
                    case.kind,
                    case.name,
                    points.len(),
                    label,
                    u8::from(s.is_exact()),
                    u8::from(s.topology_right()),
                    s.precision,
                    s.recall,
                    s.components,
                    s.branch_vertices,
                    at_ends,
                    r.noise.len() + r.outliers.len(),
                    if stable { "same" } else { "moved" },
                    if method == Method::Auto {
                        format!("{}: {}", r.method, r.reason)
                    } else {
                        String::new()
                    }
                );
            }
            if let Some(dir) = &pictures
                && !s.is_exact()
            {
                let edges = r.reconstruction.index_edges();
                let scene = diagnosis(&points, &truth, &edges, None);
                let file = dir.join(format!("{}-{label}.png", case.name));
                png::save(&scene, 900, 900, &file)?;
                // A close-up of each false edge at a free stroke end.
                for (k, e) in false_at_ends(&points, &truth, &edges).iter().enumerate() {
                    let (p, q) = (points[e[0]], points[e[1]]);
                    let reach = 4.0 * (p[0] - q[0]).hypot(p[1] - q[1]);
                    let mid = [(p[0] + q[0]) / 2.0, (p[1] + q[1]) / 2.0];
                    let view = BoundingBox {
                        min: [mid[0] - reach, mid[1] - reach],
                        max: [mid[0] + reach, mid[1] + reach],
                    };
                    let scene = diagnosis(&points, &truth, &edges, Some(view));
                    let file = dir.join(format!("{}-{label}-end{k}.png", case.name));
                    png::save(&scene, 500, 500, &file)?;
                }
            }
        }
    }
    let methods: Vec<&str> = runs.iter().map(|r| r.0).collect();
    println!(
        "\nexact / right topology per kind (sets shuffled); unstable = edges changed with the order"
    );
    print!("{:<10} {:>5}", "kind", "sets");
    for m in &methods {
        print!(" {m:>11}");
    }
    println!();
    let mut total: BTreeMap<&str, [usize; 5]> = BTreeMap::new();
    for kind in &kinds {
        let sets = table[&(*kind, methods[0])][0];
        print!("{kind:<10} {sets:>5}");
        for m in &methods {
            let row = table[&(*kind, *m)];
            print!(" {:>11}", format!("{}/{}", row[1], row[2]));
            let t = total.entry(m).or_default();
            for i in 0..5 {
                t[i] += row[i];
            }
        }
        println!();
    }
    print!("{:<10} {:>5}", "all", total[methods[0]][0]);
    for m in &methods {
        let t = total[m];
        print!(" {:>11}", format!("{}/{}", t[1], t[2]));
    }
    println!();
    print!("{:<10} {:>5}", "unstable", "");
    for m in &methods {
        print!(" {:>11}", total[m][3]);
    }
    println!();
    print!("{:<10} {:>5}", "end edges", "");
    for m in &methods {
        print!(" {:>11}", total[m][4]);
    }
    println!("   (false edges at free ends of true open curves, all sets)");
    let clean_drawing = |m: &&str| {
        ["drawing", "open", "junction", "corners"]
            .iter()
            .filter_map(|k| table.get(&(*k, *m)))
            .map(|row| row[4])
            .sum::<usize>()
    };
    print!("{:<10} {:>5}", "clean ends", "");
    for m in &methods {
        print!(" {:>11}", clean_drawing(m));
    }
    println!("   (the same on the clean drawing, open, junction and corner sets)");
    Ok(())
}

/// The development set: every `NAME.truth.json` with its `NAME.txt` in `dir`.
fn dev(dir: &Path, cases: &mut Vec<Case>) -> Result<(), Box<dyn std::error::Error>> {
    let Ok(listing) = std::fs::read_dir(dir) else {
        println!("no development set at {}: kind dev skipped", dir.display());
        return Ok(());
    };
    let mut names: Vec<String> = listing
        .filter_map(|e| e.ok()?.file_name().into_string().ok())
        .filter_map(|f| f.strip_suffix(".truth.json").map(str::to_owned))
        .collect();
    names.sort();
    for name in names {
        let (points, truth) = load(dir, &name)?;
        cases.push(Case {
            kind: "dev",
            name,
            points,
            truth,
        });
    }
    Ok(())
}

fn push(cases: &mut Vec<Case>, kind: &'static str, name: String, s: Sample) {
    cases.push(Case {
        kind,
        name,
        points: s.points,
        truth: s.truth,
    });
}

fn names(kind: ShapeKind) -> Vec<&'static str> {
    shapes::catalogue()
        .iter()
        .filter(|s| s.kind == kind)
        .map(|s| s.name)
        .collect()
}

/// ε-samples of the smooth closed shapes.
fn clean(cases: &mut Vec<Case>) -> Result<(), Box<dyn std::error::Error>> {
    for name in names(ShapeKind::SmoothClosed) {
        let shape = shapes::shape(name).expect("catalogue");
        for (eps, seed) in [(0.2, 1), (0.35, 2), (0.5, 3)] {
            let s = sample_curves(&shape, &CurveSampling::epsilon(eps).seed(seed))?;
            push(cases, "clean", format!("{name}-e{eps}"), s);
        }
    }
    Ok(())
}

/// The SVG drawings, parsed.
fn svgs(dir: &Path) -> Vec<Shape> {
    let Ok(listing) = std::fs::read_dir(dir) else {
        return Vec::new();
    };
    let mut files: Vec<PathBuf> = listing
        .filter_map(|e| Some(e.ok()?.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "svg"))
        .collect();
    files.sort();
    files
        .iter()
        .filter_map(|f| {
            let name = f.file_stem()?.to_str()?;
            shape_from_svg(name, &std::fs::read_to_string(f).ok()?).ok()
        })
        .collect()
}

/// The drawings sampled clean.
fn drawings(dir: &Path, cases: &mut Vec<Case>) -> Result<(), Box<dyn std::error::Error>> {
    let shapes = svgs(dir);
    if shapes.is_empty() {
        println!("no drawings at {}: kind drawing skipped", dir.display());
    }
    for shape in shapes {
        let sampling = if shape.is_smooth() {
            CurveSampling::epsilon(0.33).seed(1)
        } else {
            CurveSampling::count(60 * shape.curves().len().max(8)).seed(1)
        };
        let s = sample_curves(&shape, &sampling)?;
        push(cases, "drawing", format!("svg-{}", shape.name()), s);
    }
    Ok(())
}

/// `s` with isotropic Gaussian noise of `factor` times its median true edge length.
fn with_noise(mut s: Sample, factor: f64, seed: u64) -> Sample {
    let mut lengths: Vec<f64> = s
        .truth
        .edges
        .iter()
        .map(|&[a, b]| {
            let (p, q) = (s.points[a], s.points[b]);
            (p[0] - q[0]).hypot(p[1] - q[1])
        })
        .collect();
    lengths.sort_by(f64::total_cmp);
    let sigma = factor * lengths.get(lengths.len() / 2).copied().unwrap_or(0.0);
    let mut rng = StdRng::seed_from_u64(seed);
    for p in &mut s.points {
        let (u, v): (f64, f64) = (rng.random::<f64>().max(1e-300), rng.random());
        let r = sigma * (-2.0 * u.ln()).sqrt();
        let a = std::f64::consts::TAU * v;
        p[0] += r * a.cos();
        p[1] += r * a.sin();
    }
    s
}

/// `n` samples of `shape` spread over its curves by length, evenly by arc length on each,
/// pushed along the normal by Gaussian noise of `factor` times the spacing (as a scanner or
/// a digitizing hand errs across a curve, not along it).
fn across(shape: &Shape, n: usize, factor: f64, seed: u64) -> Sample {
    let mut rng = StdRng::seed_from_u64(seed);
    let total: f64 = shape.curves().iter().map(|c| c.length()).sum();
    let spacing = total / n as f64;
    let mut points = Vec::new();
    let mut curves = Vec::new();
    for curve in shape.curves() {
        let count = ((curve.length() / spacing).round() as usize).max(3);
        let step = curve.length() / (count - usize::from(!curve.is_closed())) as f64;
        let phase = if curve.is_closed() {
            rng.random::<f64>()
        } else {
            0.0
        };
        let first = points.len();
        for i in 0..count {
            let at = curve.at_length((i as f64 + phase) * step);
            let (u, v): (f64, f64) = (rng.random::<f64>().max(1e-300), rng.random());
            let shift =
                factor * spacing * (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos();
            points.push([
                at.point[0] + shift * at.normal[0],
                at.point[1] + shift * at.normal[1],
            ]);
        }
        curves.push(TrueCurve {
            closed: curve.is_closed(),
            vertices: (first..points.len()).collect(),
        });
    }
    let truth = Truth::of_curves(points.len(), curves);
    Sample { points, truth }
}

/// Noise sweeps: closed shapes and drawings, evenly sampled, noise across the curve of
/// 0.25–2× the spacing; and a few with noise in every direction (`jitter`).
fn noisy(dir: &Path, cases: &mut Vec<Case>) -> Result<(), Box<dyn std::error::Error>> {
    let factors = [0.25, 0.5, 1.0, 2.0];
    for (k, name) in ["circle", "ellipse", "blob", "rose", "square", "star"]
        .into_iter()
        .enumerate()
    {
        let shape = shapes::shape(name).expect("catalogue");
        for (j, &f) in factors.iter().enumerate() {
            let seed = (10 * k + j) as u64;
            push(
                cases,
                "noise",
                format!("{name}-n{f}"),
                across(&shape, 300, f, seed),
            );
        }
        let s = sample_curves(&shape, &CurveSampling::count(300).seed(k as u64))?;
        let f = factors[k % 2];
        push(
            cases,
            "jitter",
            format!("{name}-j{f}"),
            with_noise(s, f, k as u64),
        );
    }
    for (k, shape) in svgs(dir)
        .into_iter()
        .enumerate()
        .filter(|(k, _)| k % 3 == 0)
    {
        let f = factors[k / 3 % factors.len()];
        let n = 150 * shape.curves().len().max(4);
        let name = format!("svg-{}-n{f}", shape.name());
        push(cases, "noise", name, across(&shape, n, f, k as u64));
    }
    Ok(())
}

/// A closed polyline through `corners`, `per_side` samples on each side (corners
/// included).
fn polygon_sample(corners: &[Point], per_side: &[usize]) -> Sample {
    let mut points = Vec::new();
    for (i, &a) in corners.iter().enumerate() {
        let b = corners[(i + 1) % corners.len()];
        let k = per_side[i % per_side.len()];
        for j in 0..k {
            let f = j as f64 / k as f64;
            points.push([a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1])]);
        }
    }
    let curves = vec![TrueCurve {
        closed: true,
        vertices: (0..points.len()).collect(),
    }];
    let truth = Truth::of_curves(points.len(), curves);
    Sample { points, truth }
}

/// Sparse star-shaped polygons with sharp corners.
fn corners(cases: &mut Vec<Case>) {
    for seed in 0..12u64 {
        let mut rng = StdRng::seed_from_u64(100 + seed);
        let k = 5 + (seed as usize % 6);
        let corners: Vec<Point> = (0..k)
            .map(|i| {
                let a = std::f64::consts::TAU * (i as f64 + 0.3 * rng.random::<f64>()) / k as f64;
                let r = if i % 2 == 0 {
                    1.0
                } else {
                    0.35 + 0.4 * rng.random::<f64>()
                };
                [r * a.cos(), r * a.sin()]
            })
            .collect();
        let per_side = [2 + (seed as usize % 3), 3, 4];
        let s = polygon_sample(&corners, &per_side);
        push(cases, "corners", format!("polygon-{seed}"), s);
    }
}

/// Pixel outlines of disks, some stretched along x.
fn staircases(cases: &mut Vec<Case>) {
    for (radius, stretch) in [
        (5, 1.0),
        (8, 1.0),
        (12, 1.5),
        (17, 1.0),
        (23, 2.0),
        (30, 1.0),
    ] {
        let mut s = staircase_disk(radius);
        for p in &mut s.points {
            p[0] *= stretch;
        }
        push(cases, "staircase", format!("disk-{radius}x{stretch}"), s);
    }
}

/// Open curves, ε-sampled and sparse.
fn open(cases: &mut Vec<Case>) -> Result<(), Box<dyn std::error::Error>> {
    for name in names(ShapeKind::Open) {
        let shape = shapes::shape(name).expect("catalogue");
        for (eps, seed) in [(0.2, 1), (0.4, 2)] {
            let s = sample_curves(&shape, &CurveSampling::epsilon(eps).seed(seed))?;
            push(cases, "open", format!("{name}-e{eps}"), s);
        }
        let s = sample_curves(&shape, &CurveSampling::count(25).seed(3))?;
        push(cases, "open", format!("{name}-n25"), s);
    }
    Ok(())
}

fn junctions(cases: &mut Vec<Case>) {
    for (k, angle) in [45.0, 60.0, 75.0, 90.0, 105.0, 120.0, 135.0]
        .into_iter()
        .enumerate()
    {
        let s = t_junction(16 + 4 * k, angle, k as u64);
        push(cases, "junction", format!("t-{angle}"), s);
    }
}

/// Bands of points around catalogue curves, `width` across (in spacings along the curve).
fn bands(cases: &mut Vec<Case>) {
    for (k, (name, across)) in [
        ("circle", 3.0),
        ("ellipse", 4.0),
        ("sine", 3.0),
        ("blob", 5.0),
        ("spiral", 3.0),
    ]
    .into_iter()
    .enumerate()
    {
        let shape = shapes::shape(name).expect("catalogue");
        let curve = &shape.curves()[0];
        let mut rng = StdRng::seed_from_u64(200 + k as u64);
        let along = 150usize;
        let spacing = curve.length() / along as f64;
        let n = (along as f64 * across) as usize;
        let mut placed: Vec<(f64, Point)> = (0..n)
            .map(|_| {
                let s = rng.random::<f64>() * curve.length();
                let off = (rng.random::<f64>() - 0.5) * across * spacing;
                let at = curve.at_length(s);
                (
                    s,
                    [
                        at.point[0] + off * at.normal[0],
                        at.point[1] + off * at.normal[1],
                    ],
                )
            })
            .collect();
        placed.sort_by(|a, b| a.0.total_cmp(&b.0));
        let points: Vec<Point> = placed.iter().map(|&(_, p)| p).collect();
        let curves = vec![TrueCurve {
            closed: curve.is_closed(),
            vertices: (0..points.len()).collect(),
        }];
        let truth = Truth::of_curves(points.len(), curves);
        push(
            cases,
            "band",
            format!("band-{name}"),
            Sample { points, truth },
        );
    }
}

/// A set's points (file order) and truth.
fn load(dir: &Path, name: &str) -> Result<(Vec<Point>, Truth), Box<dyn std::error::Error>> {
    let text = std::fs::read_to_string(dir.join(format!("{name}.txt")))?;
    let mut points = Vec::new();
    for (k, line) in text.lines().enumerate() {
        let numbers: Vec<f64> = line
            .split_whitespace()
            .map(str::parse)
            .collect::<Result<_, _>>()
            .map_err(|e| format!("{name}.txt:{}: {e}", k + 1))?;
        if let [x, y] = numbers[..] {
            points.push([x, y]);
        }
    }
    let json: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(
        dir.join(format!("{name}.truth.json")),
    )?)?;
    let curves = json["curves"]
        .as_array()
        .ok_or("no curves")?
        .iter()
        .map(|c| TrueCurve {
            closed: c["closed"].as_bool().unwrap_or(false),
            vertices: c["vertices"]
                .as_array()
                .map(|v| {
                    v.iter()
                        .filter_map(|i| i.as_u64().map(|i| i as usize))
                        .collect()
                })
                .unwrap_or_default(),
        })
        .collect();
    Ok((points.clone(), Truth::of_curves(points.len(), curves)))
}

/// The points in a random order, the truth renumbered to it, and the original index of
/// each.
fn shuffled(points: &[Point], truth: &Truth, seed: u64) -> (Vec<Point>, Truth, Vec<usize>) {
    let mut order: Vec<usize> = (0..points.len()).collect();
    order.shuffle(&mut StdRng::seed_from_u64(seed));
    let mut new_of = vec![0; points.len()];
    for (new, &old) in order.iter().enumerate() {
        new_of[old] = new;
    }
    let curves = truth
        .curves
        .iter()
        .map(|c| TrueCurve {
            closed: c.closed,
            vertices: c.vertices.iter().map(|&v| new_of[v]).collect(),
        })
        .collect();
    (
        order.iter().map(|&i| points[i]).collect(),
        Truth::of_curves(points.len(), curves),
        order,
    )
}

/// A picture of a result against its truth: samples grey, edges found and true dark grey,
/// false edges red, true edges missed blue; `view` crops it.
fn diagnosis(
    points: &[Point],
    truth: &Truth,
    edges: &[[usize; 2]],
    view: Option<BoundingBox>,
) -> Scene {
    use std::collections::HashSet;
    let key = |[a, b]: [usize; 2]| [a.min(b), a.max(b)];
    let want: HashSet<[usize; 2]> = truth.edges.iter().map(|&e| key(e)).collect();
    let got: HashSet<[usize; 2]> = edges.iter().map(|&e| key(e)).collect();
    let segments = |set: Vec<[usize; 2]>| {
        Shapes::Segments(
            set.into_iter()
                .map(|[a, b]| [points[a], points[b]])
                .collect(),
        )
    };
    let style = |color: Color, width: f64| Style {
        fill: None,
        stroke: Some(color),
        stroke_width: width,
        point_radius: 0.0,
    };
    let mut scene = Scene::new();
    scene.view = view;
    let right: Vec<[usize; 2]> = got.intersection(&want).copied().collect();
    let wrong: Vec<[usize; 2]> = got.difference(&want).copied().collect();
    let missed: Vec<[usize; 2]> = want.difference(&got).copied().collect();
    scene.push(
        "right",
        segments(right),
        style(Color::rgb(0x55, 0x55, 0x55), 1.0),
    );
    scene.push(
        "missed",
        segments(missed),
        style(Color::rgb(0x1f, 0x63, 0xd6), 2.5),
    );
    scene.push(
        "false",
        segments(wrong),
        style(Color::rgb(0xd6, 0x27, 0x28), 2.5),
    );
    scene.push(
        "samples",
        Shapes::Points(points.to_vec()),
        Style::POINTS.with_point_radius(1.5),
    );
    scene
}

/// The reconstructed edges that are not true edges and end at a free stroke end: a sample
/// with one true edge and no sample of another true curve nearer than that edge's length
/// (ends where drawn curves meet, or coincide, are junctions, not free ends).
fn false_edges_at_ends(points: &[Point], truth: &Truth, edges: &[[usize; 2]]) -> usize {
    false_at_ends(points, truth, edges).len()
}

/// The edges [`false_edges_at_ends`] counts, sorted.
fn false_at_ends(points: &[Point], truth: &Truth, edges: &[[usize; 2]]) -> Vec<[usize; 2]> {
    use std::collections::HashSet;
    let key = |[a, b]: [usize; 2]| [a.min(b), a.max(b)];
    let want: HashSet<[usize; 2]> = truth.edges.iter().map(|&e| key(e)).collect();
    let mut around = vec![Vec::new(); truth.curve_of.len()];
    for &[a, b] in &want {
        around[a].push(b);
        around[b].push(a);
    }
    let squared = |a: usize, b: usize| {
        let (p, q) = (points[a], points[b]);
        (p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2)
    };
    let free = |v: usize| {
        let [u] = around[v][..] else {
            return false;
        };
        let reach = squared(v, u);
        (0..points.len())
            .all(|w| w == v || truth.curve_of[w] == truth.curve_of[v] || squared(v, w) > reach)
    };
    let got: HashSet<[usize; 2]> = edges.iter().map(|&e| key(e)).collect();
    let mut at_ends: Vec<[usize; 2]> = got
        .into_iter()
        .filter(|e| !want.contains(e))
        .filter(|e| e.iter().any(|&v| v < around.len() && free(v)))
        .collect();
    at_ends.sort_unstable();
    at_ends
}
