//! The curve methods for real samples (HNN-crust, strokes, fit, the automatic choice)
//! against the ground truth of `synth`: exact on clean ε-samples of smooth closed curves
//! within the crust's proven bound, open curves without a closing edge, noisy samples to
//! one curve each, and every result independent of the order of the input.

use outliner::delaunay::Triangulation;
use outliner::geometry::Point;
use outliner::reconstruct::curve::{Method, reconstruct, reconstruct_with};
use outliner::reconstruct::nn_crust::{NeighbourOptions, nn_crust};
use outliner::synth::sample::{CurveSampling, Sample, sample_curves};
use outliner::synth::score::score_curves;
use outliner::synth::shapes::{self, ShapeKind};
use rand::SeedableRng;
use rand::rngs::StdRng;
use rand::seq::SliceRandom;

fn names(kind: ShapeKind) -> Vec<&'static str> {
    shapes::catalogue()
        .iter()
        .filter(|s| s.kind == kind)
        .map(|s| s.name)
        .collect()
}

fn sample(name: &str, sampling: CurveSampling) -> Sample {
    sample_curves(&shapes::shape(name).unwrap(), &sampling).unwrap()
}

fn edges(points: &[Point], method: Method) -> Vec<[usize; 2]> {
    let t = Triangulation::new(points).unwrap();
    reconstruct(&t, method)
        .unwrap()
        .reconstruction
        .index_edges()
}

#[test]
fn auto_hnn_and_strokes_are_exact_on_clean_epsilon_samples() {
    for name in names(ShapeKind::SmoothClosed) {
        for eps in [0.1, 0.2, 0.25] {
            for seed in [1, 2] {
                let s = sample(name, CurveSampling::epsilon(eps).seed(seed));
                for method in [Method::Auto, Method::Strokes, Method::HnnCrust] {
                    let score = score_curves(&s.truth, &edges(&s.points, method));
                    assert!(
                        score.is_exact(),
                        "{} on {name} ε {eps} seed {seed}: {score:?}",
                        method.name()
                    );
                }
            }
        }
    }
}

#[test]
fn open_curves_get_no_closing_edge() {
    for name in names(ShapeKind::Open) {
        for eps in [0.1, 0.2] {
            let s = sample(name, CurveSampling::epsilon(eps).seed(1));
            for method in [Method::Auto, Method::Strokes] {
                let score = score_curves(&s.truth, &edges(&s.points, method));
                assert!(
                    score.is_exact(),
                    "{} on {name} ε {eps}: {score:?}",
                    method.name()
                );
            }
        }
    }
}

#[test]
fn noisy_dense_samples_give_one_curve_per_contour() {
    for name in ["circle", "ellipse", "blob"] {
        let s = sample(name, CurveSampling::count(600).noise(0.03).seed(1));
        let t = Triangulation::new(&s.points).unwrap();
        let r = reconstruct(&t, Method::Auto).unwrap();
        let score = score_curves(&s.truth, &r.reconstruction.index_edges());
        assert_eq!(r.method, "fit", "{name}: {}", r.reason);
        assert!(score.topology_right(), "{name}: {score:?}");
        assert!(!r.noise.is_empty() && !r.denoised.is_empty(), "{name}");
    }
}

/// Edges as pairs of coordinates (a duplicated point is merged onto whichever copy comes
/// first in the input, so indices can differ where the points do not), sorted.
fn edge_points(points: &[Point], method: Method) -> Vec<[[u64; 2]; 2]> {
    let mut e: Vec<[[u64; 2]; 2]> = edges(points, method)
        .into_iter()
        .map(|e| {
            let [a, b] = e.map(|i| points[i].map(f64::to_bits));
            [a.min(b), a.max(b)]
        })
        .collect();
    e.sort_unstable();
    e
}

/// Every method gives the same edges on a shuffled input, on untied samples and on tied
/// ones (a pixel grid's outline, a pixel staircase, T-junctions on a grid, rounded noisy
/// coordinates, drawings with duplicated stroke ends).
#[test]
fn results_do_not_depend_on_input_order() {
    use outliner::synth::drawn::{staircase_disk, t_junction};
    let cases = [
        sample("rose", CurveSampling::epsilon(0.5).seed(3)),
        sample("star", CurveSampling::count(90).seed(1)),
        sample("sine", CurveSampling::epsilon(0.4).seed(2)),
        sample("circle", CurveSampling::count(500).noise(0.03).seed(2)),
        staircase_disk(9),
        t_junction(40, 90.0, 1),
    ];
    let mut inputs: Vec<Vec<Point>> = cases.iter().map(|s| s.points.clone()).collect();
    // A pixel grid's outline: many equal distances, so ties decide.
    let mut grid: Vec<Point> = Vec::new();
    for i in 0..12 {
        let s = i as f64;
        grid.extend([[s, 0.0], [12.0, s], [12.0 - s, 12.0], [0.0, 12.0 - s]]);
    }
    inputs.push(grid);
    // A noisy circle rounded to a coarse grid: ties and duplicates.
    inputs.push(
        sample("circle", CurveSampling::count(400).noise(0.02).seed(4))
            .points
            .iter()
            .map(|p| p.map(|x| (x * 64.0).round() / 64.0))
            .collect(),
    );
    // The drawings on a grid, each stroke end listed twice (duplicates).
    for (_, strokes) in drawings() {
        inputs.push(
            strokes
                .iter()
                .flat_map(|s| s.iter().chain([&s[0], &s[s.len() - 1]]))
                .map(|p| p.map(|x| (x * 20.0).round() / 20.0))
                .collect(),
        );
    }
    for (k, points) in inputs.iter().enumerate() {
        for method in Method::ALL {
            let want = edge_points(points, method);
            for seed in [7, 8] {
                let mut shuffled = points.clone();
                shuffled.shuffle(&mut StdRng::seed_from_u64(seed));
                assert_eq!(
                    edge_points(&shuffled, method),
                    want,
                    "{} on input {k}, shuffle {seed}",
                    method.name()
                );
            }
        }
    }
}

/// A thick band of points around a circle (a scanned stroke, four spacings wide) fits to
/// one closed curve whose denoised points lie near the centre line, in order around it.
#[test]
fn a_thick_band_fits_to_its_centre_line() {
    let mut rng = StdRng::seed_from_u64(5);
    let along = 200;
    let spacing = std::f64::consts::TAU / along as f64;
    let points: Vec<Point> = (0..4 * along)
        .map(|_| {
            use rand::RngExt;
            let a = rng.random::<f64>() * std::f64::consts::TAU;
            let r = 1.0 + (rng.random::<f64>() - 0.5) * 4.0 * spacing;
            [r * a.cos(), r * a.sin()]
        })
        .collect();
    let t = Triangulation::new(&points).unwrap();
    let r = reconstruct(&t, Method::Auto).unwrap();
    assert_eq!(r.method, "fit", "{}", r.reason);
    let curves = &r.reconstruction.curves;
    assert_eq!(curves.curves.len(), 1, "{:?}", curves.branch_vertices);
    assert!(curves.curves[0].closed && curves.branch_vertices.is_empty());
    // The fitted positions lie nearer the centre line than the input points do.
    let off = |p: Point| (p[0].hypot(p[1]) - 1.0).abs();
    let fitted = r.denoised.iter().map(|&(_, p)| off(p)).sum::<f64>() / r.denoised.len() as f64;
    let input = points.iter().map(|&p| off(p)).sum::<f64>() / points.len() as f64;
    assert!(
        fitted < 0.75 * input,
        "denoised points {fitted} off the centre line, input {input}"
    );
    // Around the circle in one direction: the angles of the curve's fitted vertices turn
    // once.
    let angle = |v: outliner::delaunay::VertexId| {
        let k = r.denoised.binary_search_by_key(&v, |&(u, _)| u).unwrap();
        let p = r.denoised[k].1;
        p[1].atan2(p[0])
    };
    let c = &curves.curves[0].vertices;
    let backwards = (0..c.len())
        .filter(|&i| {
            let d = angle(c[(i + 1) % c.len()]) - angle(c[i]);
            let d =
                (d + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU) - std::f64::consts::PI;
            d < 0.0
        })
        .count();
    assert!(
        backwards == 0 || backwards == c.len(),
        "{backwards} of {} steps back",
        c.len()
    );
}

/// Clean, sparse samples of two nested circles (90 and 45 samples) fit to two closed
/// curves: a neighbourhood stops growing once curvature makes it rounder, so it does not
/// take in the whole shape.
#[test]
fn fit_keeps_clean_sparse_circles_apart() {
    let circle = |n: usize, r: f64, c: Point| -> Vec<Point> {
        (0..n)
            .map(|i| {
                let a = i as f64 * std::f64::consts::TAU / n as f64;
                [c[0] + r * a.cos(), c[1] + r * a.sin()]
            })
            .collect()
    };
    let mut points = circle(90, 2.0, [0.0, 0.0]);
    points.extend(circle(45, 0.7, [0.3, 0.1]));
    let t = Triangulation::new(&points).unwrap();
    let r = reconstruct(&t, Method::Fit).unwrap();
    let curves = &r.reconstruction.curves.curves;
    assert_eq!(curves.len(), 2, "{curves:?}");
    assert!(curves.iter().all(|c| c.closed), "{curves:?}");
}

/// Evenly spaced samples along a polyline (`spacing` apart, both ends sampled).
fn along(corners: &[Point], spacing: f64) -> Vec<Point> {
    let mut out = vec![corners[0]];
    for w in corners.windows(2) {
        let (a, b) = (w[0], w[1]);
        let steps = ((a[0] - b[0]).hypot(a[1] - b[1]) / spacing)
            .round()
            .max(1.0) as usize;
        out.extend((1..=steps).map(|i| {
            let f = i as f64 / steps as f64;
            [a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1])]
        }));
    }
    out
}

/// `n` samples of the arc of radius `r` around `centre` from angle `from` to `to`.
fn arc(centre: Point, r: f64, from: f64, to: f64, n: usize) -> Vec<Point> {
    (0..n)
        .map(|i| from + (to - from) * i as f64 / (n - 1) as f64)
        .map(|a| [centre[0] + r * a.cos(), centre[1] + r * a.sin()])
        .collect()
}

/// Clean drawings made of open strokes: an arc whose ends face each other, a spiral, a
/// zigzag, the letters C, I and U side by side, and two parallel strokes.
fn drawings() -> Vec<(&'static str, Vec<Vec<Point>>)> {
    use std::f64::consts::PI;
    let spiral: Vec<Point> = (0..160)
        .map(|i| i as f64 * 4.0 * PI / 159.0)
        .map(|a| (a, 0.3 + 0.12 * a))
        .map(|(a, r)| [r * a.cos(), r * a.sin()])
        .collect();
    let zigzag = along(
        &[[0.0, 0.0], [1.0, 1.7], [2.0, 0.0], [3.0, 1.7], [4.0, 0.0]],
        0.1,
    );
    let u: Vec<Point> = along(&[[6.0, 2.0], [6.0, 0.5]], 0.1)
        .into_iter()
        .chain(arc([6.5, 0.5], 0.5, PI, 2.0 * PI, 17).into_iter().skip(1))
        .chain(along(&[[7.0, 0.5], [7.0, 2.0]], 0.1).into_iter().skip(1))
        .collect();
    vec![
        ("arc", vec![arc([0.0, 0.0], 1.0, 0.6, 2.0 * PI - 0.6, 51)]),
        ("spiral", vec![spiral]),
        ("zigzag", vec![zigzag]),
        (
            "C I U",
            vec![
                arc([0.0, 1.0], 1.0, 0.9, 2.0 * PI - 0.9, 45),
                along(&[[2.0, 0.0], [2.0, 2.0]], 0.1),
                u,
            ],
        ),
        (
            "parallel strokes",
            vec![
                along(&[[0.0, 0.0], [3.0, 0.0]], 0.1),
                along(&[[0.0, 0.5], [3.0, 0.5]], 0.1),
            ],
        ),
    ]
}

/// At every end of every stroke of a clean drawing the only edge is the one along the
/// stroke: no edge across the gap to the other end, to another stroke, or beyond (for
/// NN-crust and HNN-crust with `open_ends`).
#[test]
fn stroke_ends_of_clean_drawings_get_no_edge() {
    for (name, strokes) in drawings() {
        let points: Vec<Point> = strokes.iter().flatten().copied().collect();
        let mut ends = Vec::new();
        let mut first = 0;
        for s in &strokes {
            let last = first + s.len() - 1;
            ends.extend([(first, first + 1), (last, last - 1)]);
            first = last + 1;
        }
        let t = Triangulation::new(&points).unwrap();
        let options = NeighbourOptions::default().with_open_ends(true);
        for method in [
            Method::NnCrust,
            Method::HnnCrust,
            Method::Strokes,
            Method::Auto,
        ] {
            let got = reconstruct_with(&t, method, &options)
                .unwrap()
                .reconstruction
                .index_edges();
            for &(end, next) in &ends {
                let at: Vec<[usize; 2]> =
                    got.iter().copied().filter(|e| e.contains(&end)).collect();
                assert_eq!(
                    at,
                    [[end.min(next), end.max(next)]],
                    "{} on {name}: edges at the stroke end {end}",
                    method.name()
                );
            }
        }
    }
}

/// Without options NN-crust and HNN-crust are the published methods: Dey and Kumar's
/// NN-crust joins the stroke ends of these drawings to what lies beyond them (this test
/// fails if the open-ends rule becomes the default).
#[test]
fn nn_crust_is_dey_and_kumar_unless_asked_to_keep_ends_open() {
    let (mut joined, mut hnn_joined) = (0, 0);
    for (name, strokes) in drawings() {
        let points: Vec<Point> = strokes.iter().flatten().copied().collect();
        let t = Triangulation::new(&points).unwrap();
        let published = nn_crust(&t).index_edges();
        assert_eq!(published, edges(&points, Method::NnCrust), "{name}");
        // The edges at a stroke end that do not run along its stroke.
        let (mut first, mut ends) = (0, Vec::new());
        for s in &strokes {
            ends.extend([
                [first, first + 1],
                [first + s.len() - 1, first + s.len() - 2],
            ]);
            first += s.len();
        }
        let at_ends = |edges: &[[usize; 2]]| {
            edges
                .iter()
                .filter(|e| {
                    ends.iter()
                        .any(|&[end, next]| e.contains(&end) && !e.contains(&next))
                })
                .count()
        };
        joined += at_ends(&published);
        hnn_joined += at_ends(&edges(&points, Method::HnnCrust));
    }
    assert!(
        joined >= 5,
        "Dey and Kumar's rule joined only {joined} stroke ends"
    );
    // HNN-crust joins two ends that are each other's half-neighbours (the parallel
    // strokes' ends, across).
    assert!(
        hnn_joined >= 2,
        "HNN-crust joined only {hnn_joined} stroke ends"
    );
}
