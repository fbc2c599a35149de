//! Image outlines against shapes whose truth is known: regions with holes drawn into
//! images as two-valued masks, anti-aliased (exact area coverage), with noise and through
//! JPEG, scored by intersection over union and boundary Hausdorff distance, and compared
//! with scikit-image's `find_contours` on the very same pixels.
//!
//! The reference numbers were obtained by running the ignored test
//! `write_cases_for_the_reference` (it writes each case's luma as a PNG), then
//! `examples/image_reference.py` in a Python venv with scikit-image 0.26.0 (it writes
//! `find_contours` at its default level, the middle of the image's range, as rings), then
//! the ignored test `score_the_reference` (it scores those rings with the same
//! `score_region` as here). The tests themselves need no Python.

use image::ImageEncoder;
use outliner::geometry::{Point, Polygon};
use outliner::io::budget::PointBudget;
use outliner::io::raster::{ImageOptions, Luma};
use outliner::synth::score::{RegionScore, score_region};
use rand::rngs::StdRng;
use rand::{RngExt, SeedableRng};
use std::f64::consts::TAU;
use std::path::PathBuf;

const WIDTH: usize = 240;
const HEIGHT: usize = 200;

/// An ellipse: centre and semi-axes, pixel centres, y up.
#[derive(Clone, Copy)]
struct Ellipse {
    centre: Point,
    radii: [f64; 2],
}

impl Ellipse {
    const fn circle(centre: Point, r: f64) -> Ellipse {
        Ellipse {
            centre,
            radii: [r, r],
        }
    }

    /// The normalized radius of `p`: below 1 inside.
    fn rho(&self, p: Point) -> f64 {
        let d = [p[0] - self.centre[0], p[1] - self.centre[1]];
        (d[0] / self.radii[0]).hypot(d[1] / self.radii[1])
    }

    /// A lower bound of the distance from `p` to the ellipse's boundary.
    fn distance_at_least(&self, p: Point) -> f64 {
        (self.rho(p) - 1.0).abs() * self.radii[0].min(self.radii[1])
    }

    /// The boundary as a polygon of 720 vertices, counter-clockwise or clockwise.
    fn ring(&self, ccw: bool) -> Vec<Point> {
        let sign = if ccw { 1.0 } else { -1.0 };
        (0..720)
            .map(|k| {
                let a = sign * TAU * k as f64 / 720.0;
                [
                    self.centre[0] + self.radii[0] * a.cos(),
                    self.centre[1] + self.radii[1] * a.sin(),
                ]
            })
            .collect()
    }
}

/// The true shape's boundaries: a disk with three holes, an ellipse, and a ring (annulus)
/// holding an island in its hole. Each is nested in the ones before it or apart from them,
/// so a point is inside the shape when an odd number of them hold it.
const BOUNDARIES: [Ellipse; 8] = [
    Ellipse::circle([95.0, 100.0], 78.0),
    Ellipse::circle([70.0, 120.0], 14.0),
    Ellipse::circle([120.0, 75.0], 9.5),
    Ellipse::circle([110.0, 140.0], 5.3),
    Ellipse {
        centre: [200.0, 150.0],
        radii: [22.0, 36.0],
    },
    Ellipse::circle([205.0, 50.0], 28.0),
    Ellipse::circle([205.0, 50.0], 16.0),
    Ellipse::circle([205.0, 50.0], 8.0),
];

/// The true shape as polygons with holes.
fn truth() -> Vec<Polygon> {
    let b = BOUNDARIES;
    let polygon = |exterior: Ellipse, holes: &[Ellipse]| Polygon {
        exterior: exterior.ring(true),
        holes: holes.iter().map(|h| h.ring(false)).collect(),
    };
    vec![
        polygon(b[0], &b[1..4]),
        polygon(b[4], &[]),
        polygon(b[5], &b[6..7]),
        polygon(b[7], &[]),
    ]
}

fn inside(p: Point) -> bool {
    BOUNDARIES.iter().filter(|e| e.rho(p) < 1.0).count() % 2 == 1
}

/// The fraction of each pixel (a unit square around its centre) inside the shape, by
/// 16 × 16 samples where a boundary passes within a pixel; rows from the top.
fn coverage() -> Vec<f64> {
    let n = 16;
    let mut out = Vec::with_capacity(WIDTH * HEIGHT);
    for row in 0..HEIGHT {
        let y = (HEIGHT - 1 - row) as f64;
        for col in 0..WIDTH {
            let x = col as f64;
            if BOUNDARIES
                .iter()
                .all(|e| e.distance_at_least([x, y]) > 0.75)
            {
                out.push(if inside([x, y]) { 1.0 } else { 0.0 });
                continue;
            }
            let mut hits = 0;
            for i in 0..n {
                for j in 0..n {
                    let p = [
                        x - 0.5 + (i as f64 + 0.5) / n as f64,
                        y - 0.5 + (j as f64 + 0.5) / n as f64,
                    ];
                    hits += usize::from(inside(p));
                }
            }
            out.push(hits as f64 / (n * n) as f64);
        }
    }
    out
}

/// The cases: name and luma.
fn cases() -> Vec<(&'static str, Luma)> {
    let cover = coverage();
    let grey = |background: f64, foreground: f64| -> Vec<u8> {
        cover
            .iter()
            .map(|&c| (background + c * (foreground - background)).round() as u8)
            .collect()
    };
    let mask: Vec<u8> = cover
        .iter()
        .map(|&c| if c > 0.5 { 255 } else { 0 })
        .collect();
    let mut rng = StdRng::seed_from_u64(14);
    let noisy: Vec<u8> = grey(30.0, 220.0)
        .iter()
        .map(|&v| {
            // Box–Muller, σ = 20 grey levels.
            let (u, w): (f64, f64) = (rng.random::<f64>().max(1e-300), rng.random());
            let g = (-2.0 * u.ln()).sqrt() * (TAU * w).cos();
            (f64::from(v) + 20.0 * g).round().clamp(0.0, 255.0) as u8
        })
        .collect();
    let luma = |pixels: Vec<u8>| Luma::new(WIDTH, HEIGHT, pixels);
    vec![
        ("mask", luma(mask)),
        ("anti-aliased", luma(grey(0.0, 255.0))),
        ("dark-on-paper", luma(grey(245.0, 20.0))),
        ("noise", luma(noisy)),
        ("jpeg", through_jpeg(&luma(grey(10.0, 235.0)), 60)),
    ]
}

/// `image` encoded as a JPEG of `quality` and decoded again.
fn through_jpeg(image: &Luma, quality: u8) -> Luma {
    let mut bytes = Vec::new();
    image::codecs::jpeg::JpegEncoder::new_with_quality(&mut bytes, quality)
        .write_image(
            &image.pixels,
            image.width as u32,
            image.height as u32,
            image::ExtendedColorType::L8,
        )
        .unwrap();
    outliner::io::raster::decode(&bytes, PointBudget::default()).unwrap()
}

fn outline(image: &Luma) -> Vec<Polygon> {
    image
        .outline(&ImageOptions::default(), PointBudget::default())
        .unwrap()
        .0
}

/// The polygons of `outliner alpha case.png -o case.geojson`: the default region command
/// on the image.
fn default_command(name: &str, image: &Luma) -> Vec<Polygon> {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("image-shapes");
    std::fs::create_dir_all(&dir).unwrap();
    let (png, geojson) = (
        dir.join(format!("{name}.png")),
        dir.join(format!("{name}.geojson")),
    );
    image::GrayImage::from_raw(WIDTH as u32, HEIGHT as u32, image.pixels.clone())
        .unwrap()
        .save(&png)
        .unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_outliner"))
        .arg("alpha")
        .arg(&png)
        .arg("-o")
        .arg(&geojson)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&geojson).unwrap()).unwrap();
    let ring = |r: &serde_json::Value| -> Vec<Point> {
        let mut ring: Vec<Point> = serde_json::from_value(r.clone()).unwrap();
        ring.pop(); // the closing repeat
        ring
    };
    let polygon = |rings: &serde_json::Value| {
        let rings = rings.as_array().unwrap();
        Polygon {
            exterior: ring(&rings[0]),
            holes: rings[1..].iter().map(ring).collect(),
        }
    };
    let mut polygons = Vec::new();
    for feature in v["features"].as_array().unwrap() {
        let geometry = &feature["geometry"];
        match geometry["type"].as_str().unwrap() {
            "Polygon" => polygons.push(polygon(&geometry["coordinates"])),
            "MultiPolygon" => polygons.extend(
                geometry["coordinates"]
                    .as_array()
                    .unwrap()
                    .iter()
                    .map(polygon),
            ),
            other => panic!("{name}: a {other} in the output"),
        }
    }
    polygons
}

/// scikit-image's `find_contours` on each case, scored as described at the top: (IoU,
/// boundary Hausdorff in pixels), scikit-image 0.26.0 on the pixels these tests make, to
/// eight and five digits.
const SCIKIT_IMAGE: [(&str, f64, f64); 5] = [
    ("mask", 0.98995868, 0.50086),
    ("anti-aliased", 0.99812164, 0.09256),
    ("dark-on-paper", 0.99808042, 0.09420),
    ("noise", 0.99573553, 0.44225),
    ("jpeg", 0.99724603, 0.20522),
];

/// How far below the reference's IoU a score may be and still count as equal: the
/// reference's rounding.
const ROUNDING: f64 = 5e-9;

fn report(name: &str, score: &RegionScore) {
    println!(
        "{name}: IoU {:.8}, Hausdorff {:.5} px, components {:?}, holes {:?}",
        score.iou, score.hausdorff, score.components, score.holes
    );
}

#[test]
fn the_default_region_command_matches_the_true_shapes_at_least_as_well_as_scikit_image() {
    let shape = truth();
    for ((name, image), (reference, iou, hausdorff)) in cases().iter().zip(SCIKIT_IMAGE) {
        assert_eq!(*name, reference);
        let polygons = default_command(name, image);
        assert_eq!(
            polygons.len(),
            outline(image).len(),
            "{name}: the library's outline"
        );
        let score = score_region(&shape, &polygons);
        report(name, &score);
        assert!(score.topology_right(), "{name}: {score:?}");
        assert!(
            score.iou >= iou - ROUNDING,
            "{name}: IoU {} < {iou}",
            score.iou
        );
        assert!(
            score.hausdorff <= hausdorff + 0.1,
            "{name}: Hausdorff {} > {hausdorff} + 0.1",
            score.hausdorff
        );
    }
}

fn reference_dir() -> PathBuf {
    PathBuf::from(std::env::var("OUTLINER_IMAGE_CASES").expect("set OUTLINER_IMAGE_CASES"))
}

#[test]
#[ignore = "writes the cases for examples/image_reference.py"]
fn write_cases_for_the_reference() {
    let dir = reference_dir();
    std::fs::create_dir_all(&dir).unwrap();
    for (name, image) in cases() {
        image::GrayImage::from_raw(WIDTH as u32, HEIGHT as u32, image.pixels)
            .unwrap()
            .save(dir.join(format!("{name}.png")))
            .unwrap();
    }
}

#[test]
#[ignore = "scores the rings examples/image_reference.py wrote"]
fn score_the_reference() {
    let text = std::fs::read_to_string(reference_dir().join("scikit-image.json")).unwrap();
    let rings: serde_json::Map<String, serde_json::Value> = serde_json::from_str(&text).unwrap();
    let shape = truth();
    for (name, _) in cases() {
        let got: Vec<Polygon> = rings[name]
            .as_array()
            .unwrap()
            .iter()
            .map(|ring| Polygon {
                exterior: serde_json::from_value(ring.clone()).unwrap(),
                holes: vec![],
            })
            .collect();
        report(name, &score_region(&shape, &got));
    }
}

fn outliner(args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_outliner"))
        .args(args)
        .output()
        .unwrap()
}

#[test]
fn the_border_chooses_the_foreground_and_the_summary_says_so() {
    let data = concat!(env!("CARGO_MANIFEST_DIR"), "/data/");
    // Dark dots on white paper: the dots, without --invert.
    let dots = format!("{data}dots.png");
    let out = outliner(&["alpha", &dots]);
    let summary = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success());
    assert!(
        summary.contains("48 regions")
            && summary.contains("foreground dark (the border is the ground)"),
        "{summary}"
    );
    // Asking for the paper gives the frame, with a warning that says how to get the dots.
    let out = outliner(&["alpha", &dots, "--foreground", "bright"]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success());
    assert!(
        stderr.contains("warning") && stderr.contains("--invert"),
        "{stderr}"
    );
    let out = outliner(&["alpha", &dots, "--json"]);
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["parameters"]["foreground"], "dark");
    assert_eq!(v["parameters"]["foreground_by_border"], true);
    assert_eq!(v["parameters"]["outline"], true);
    assert!(
        v.get("triangles").is_none(),
        "no triangulation on the outline path"
    );
    assert_eq!(v["polygons"].as_array().unwrap().len(), 48);
    // Points need a parameter.
    let out = outliner(&["alpha", &format!("{data}footprint.txt")]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("--optimal"));
}

/// A drawing of the ellipse centred at (200, 120) with semi-axes 150 and 70, in dark ink
/// on white, a 400 × 240 image: the pixels within `half_width` of the curve whose arc
/// length from the rightmost point `ink(s)` accepts.
fn drawn_ellipse(half_width: f64, ink: impl Fn(f64, Point) -> bool) -> Luma {
    let (w, h, c, a, b) = (400usize, 240usize, [200.0, 120.0], 150.0, 70.0);
    let steps = 7200;
    let at = |t: f64| [c[0] + a * t.cos(), c[1] + b * t.sin()];
    let mut arc = vec![0.0; steps + 1];
    for k in 1..=steps {
        let (p, q) = (
            at(TAU * (k - 1) as f64 / steps as f64),
            at(TAU * k as f64 / steps as f64),
        );
        arc[k] = arc[k - 1] + (p[0] - q[0]).hypot(p[1] - q[1]);
    }
    let mut pixels = vec![255u8; w * h];
    for row in 0..h {
        for col in 0..w {
            let p = [col as f64, (h - 1 - row) as f64];
            let t = ((p[1] - c[1]) / b).atan2((p[0] - c[0]) / a).rem_euclid(TAU);
            let q = at(t);
            let s = arc[((t / TAU) * steps as f64) as usize];
            if (p[0] - q[0]).hypot(p[1] - q[1]) <= half_width && ink(s, p) {
                pixels[row * w + col] = 0;
            }
        }
    }
    Luma::new(w, h, pixels)
}

/// The curves the crust finds on the points of `image` with `pixels`.
fn crust_curves(
    image: &Luma,
    pixels: outliner::io::raster::PixelMode,
) -> (usize, Vec<(bool, usize)>) {
    let points = image
        .points(
            &ImageOptions::default().with_pixels(pixels),
            PointBudget::default(),
        )
        .unwrap();
    let t = outliner::delaunay::Triangulation::new(&points).unwrap();
    let result = outliner::reconstruct::crust::crust(&t).unwrap();
    let curves = result
        .curves
        .curves
        .iter()
        .map(|c| (c.closed, c.vertices.len()))
        .collect();
    (points.len(), curves)
}

#[test]
fn a_dashed_and_a_dotted_ellipse_each_become_one_closed_curve() {
    use outliner::io::raster::PixelMode;
    // Dashes 24 px long, 10 px apart, 4 px wide: the crust on the dashes' centre lines.
    let dashed = drawn_ellipse(2.0, |s, _| s % 34.0 < 24.0);
    let (n, curves) = crust_curves(&dashed, PixelMode::Blobs);
    assert_eq!(curves, [(true, n)], "dashed: {n} points");
    // Dots of radius 2.5 every 12 px along the curve: one point each.
    let dotted = drawn_ellipse(2.5, |s, _| {
        let phase = s % 12.0;
        phase.min(12.0 - phase) <= 2.5
    });
    let (n, curves) = crust_curves(&dotted, PixelMode::Blobs);
    assert_eq!(curves, [(true, n)], "dotted: {n} points");
    // The ellipse is about 714 px long: 60 dots.
    assert!((59..=61).contains(&n), "one point per dot: {n}");
}

#[test]
fn curve_commands_on_a_drawing_take_its_strokes_by_default() {
    // `outliner crust drawing.png` with no options: dark ink found by the border, each dash
    // its centre line and each dot a point, joined into one closed curve.
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("image-shapes");
    std::fs::create_dir_all(&dir).unwrap();
    let dashed = drawn_ellipse(2.0, |s, _| s % 34.0 < 24.0);
    let dotted = drawn_ellipse(2.5, |s, _| {
        let phase = s % 12.0;
        phase.min(12.0 - phase) <= 2.5
    });
    for (name, image) in [("dashed", dashed), ("dotted", dotted)] {
        let png = dir.join(format!("{name}-ellipse.png"));
        image::GrayImage::from_raw(image.width as u32, image.height as u32, image.pixels)
            .unwrap()
            .save(&png)
            .unwrap();
        for command in ["crust", "nn-crust"] {
            let out = outliner(&[command, png.to_str().unwrap(), "--json"]);
            assert!(
                out.status.success(),
                "{name} {command}: {}",
                String::from_utf8_lossy(&out.stderr)
            );
            let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
            let curves = v["curves"].as_array().unwrap();
            let points = v["input"]["points"].as_u64().unwrap();
            assert_eq!(curves.len(), 1, "{name} {command}: {curves:?}");
            assert_eq!(curves[0]["closed"], true, "{name} {command}");
            let vertices = curves[0]["vertices"].as_array().unwrap().len() as u64;
            assert_eq!(
                vertices, points,
                "{name} {command}: every stroke point on it"
            );
            assert_eq!(v["parameters"]["foreground"], "dark", "{name} {command}");
            assert_eq!(v["parameters"]["foreground_by_border"], true);
            let summary = outliner(&[command, png.to_str().unwrap()]);
            let line = String::from_utf8_lossy(&summary.stdout);
            assert!(
                line.contains("foreground dark (the border is the ground)"),
                "{name} {command}: {line}"
            );
        }
    }
}

/// Whether closed segments `a` and `b` meet, by exact orientation tests.
fn segments_meet(a: [Point; 2], b: [Point; 2]) -> bool {
    use outliner::geometry::{Orientation, orientation};
    let (o1, o2) = (orientation(a[0], a[1], b[0]), orientation(a[0], a[1], b[1]));
    let (o3, o4) = (orientation(b[0], b[1], a[0]), orientation(b[0], b[1], a[1]));
    if o1 == Orientation::Collinear && o2 == Orientation::Collinear {
        let within = |p: Point, [q, r]: [Point; 2]| {
            (q[0].min(r[0])..=q[0].max(r[0])).contains(&p[0])
                && (q[1].min(r[1])..=q[1].max(r[1])).contains(&p[1])
        };
        return within(b[0], a) || within(b[1], a) || within(a[0], b) || within(a[1], b);
    }
    o1 != o2 && o3 != o4
}

/// Every ring simple and no two rings meet: all pairs of segments but neighbours.
fn assert_rings_apart(name: &str, polygons: &[Polygon]) {
    let rings: Vec<&[Point]> = polygons.iter().flat_map(Polygon::rings).collect();
    let segments: Vec<(usize, usize, [Point; 2])> = rings
        .iter()
        .enumerate()
        .flat_map(|(k, r)| (0..r.len()).map(move |i| (k, i, [r[i], r[(i + 1) % r.len()]])))
        .collect();
    for (x, &(k, i, a)) in segments.iter().enumerate() {
        for &(l, j, b) in &segments[x + 1..] {
            let n = rings[k].len();
            let adjacent = k == l && ((i + 1) % n == j || (j + 1) % n == i);
            assert!(
                adjacent || !segments_meet(a, b),
                "{name}: ring {k} segment {i} meets ring {l} segment {j}"
            );
        }
    }
}

#[test]
fn smoothing_keeps_rings_apart_and_does_not_lower_the_iou() {
    let shape = truth();
    for (name, image) in cases() {
        let traced = score_region(&shape, &outline(&image));
        let smooth = image
            .outline(
                &ImageOptions::default().with_smooth(2),
                PointBudget::default(),
            )
            .unwrap()
            .0;
        let score = score_region(&shape, &smooth);
        report(&format!("{name}, smoothed twice"), &score);
        assert!(score.topology_right(), "{name}: {score:?}");
        assert!(
            score.iou >= traced.iou,
            "{name}: IoU {} < {} traced",
            score.iou,
            traced.iou
        );
        assert_rings_apart(name, &smooth);
    }
}

#[test]
fn the_command_smooths_and_simplifies_the_outline() {
    let (_, image) = cases().swap_remove(3); // noise
    let traced = default_command("noise", &image);
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("image-shapes");
    let (png, json) = (dir.join("noise.png"), dir.join("noise-clean.json"));
    let geojson = dir.join("noise-clean.geojson");
    let out = outliner(&[
        "alpha",
        png.to_str().unwrap(),
        "--smooth",
        "2",
        "--simplify",
        "0.25",
        "-o",
        json.to_str().unwrap(),
        "-o",
        geojson.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    assert_eq!(v["parameters"]["smooth"], 2);
    let polygons = v["polygons"].as_array().unwrap();
    assert_eq!(polygons.len(), traced.len());
    let vertices = |p: &serde_json::Value| {
        p["exterior"].as_array().unwrap().len()
            + p["holes"]
                .as_array()
                .unwrap()
                .iter()
                .map(|h| h.as_array().unwrap().len())
                .sum::<usize>()
    };
    let kept: usize = polygons.iter().map(vertices).sum();
    let before: usize = traced
        .iter()
        .flat_map(Polygon::rings)
        .map(<[Point]>::len)
        .sum();
    assert!(kept < before, "{kept} vertices simplified, {before} traced");
    // The GeoJSON holds the same simplified polygons, apart and right.
    let text = std::fs::read_to_string(&geojson).unwrap();
    let g: serde_json::Value = serde_json::from_str(&text).unwrap();
    let coordinates = g["features"][0]["geometry"]["coordinates"]
        .as_array()
        .unwrap();
    let simple: Vec<Polygon> = coordinates
        .iter()
        .map(|rings| {
            let ring = |r: &serde_json::Value| {
                let mut r: Vec<Point> = serde_json::from_value(r.clone()).unwrap();
                r.pop();
                r
            };
            let rings = rings.as_array().unwrap();
            Polygon {
                exterior: ring(&rings[0]),
                holes: rings[1..].iter().map(ring).collect(),
            }
        })
        .collect();
    let ring_sizes: usize = simple
        .iter()
        .flat_map(Polygon::rings)
        .map(<[Point]>::len)
        .sum();
    assert_eq!(ring_sizes, kept);
    assert!(score_region(&truth(), &simple).topology_right());
    assert_rings_apart("noise, smoothed and simplified", &simple);
}
