//! Every curve method against one Delaunay triangulation of the same points, in one run:
//! median wall times and their ratios, at 10⁵ and 10⁶ samples.
//!
//! ```text
//! cargo run --release --example curves_bench -- [REPS] [SIZE...]   # default 3 reps, 1e5 1e6
//! ```
//!
//! Two inputs per size: a clean even sample of the blob (a smooth closed curve), and the
//! same with Gaussian noise of half the spacing across the curve (where `auto` fits).
//! Repetitions are interleaved (triangulation, then each method, then again), so a change
//! in the machine's load touches every method alike. A method's time excludes the
//! triangulation it starts from (the crust's includes its second triangulation of the
//! samples with their Voronoi vertices).

use outliner::delaunay::Triangulation;
use outliner::geometry::Point;
use outliner::reconstruct::curve::{Method, reconstruct};
use outliner::synth::shapes;
use rand::rngs::StdRng;
use rand::seq::SliceRandom;
use rand::{RngExt, SeedableRng};
use std::time::Instant;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// `n` samples of the blob, evenly by arc length, pushed across it by Gaussian noise of
/// `noise` times the spacing, shuffled.
fn blob(n: usize, noise: f64) -> Vec<Point> {
    let shape = shapes::shape("blob").expect("catalogue");
    let curve = &shape.curves()[0];
    let spacing = curve.length() / n as f64;
    let mut rng = StdRng::seed_from_u64(n as u64);
    let mut points: Vec<Point> = (0..n)
        .map(|i| {
            let at = curve.at_length(i as f64 * spacing);
            let (u, v): (f64, f64) = (rng.random::<f64>().max(1e-300), rng.random());
            let shift =
                noise * spacing * (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos();
            [
                at.point[0] + shift * at.normal[0],
                at.point[1] + shift * at.normal[1],
            ]
        })
        .collect();
    points.shuffle(&mut rng);
    points
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let reps: usize = args.next().map_or(Ok(3), |a| a.parse())?;
    let sizes: Vec<usize> = args
        .map(|a| a.parse::<f64>().map(|v| v as usize))
        .collect::<Result<_, _>>()?;
    let sizes = if sizes.is_empty() {
        vec![100_000, 1_000_000]
    } else {
        sizes
    };
    println!("median of {reps} interleaved runs; seconds; ratio = method time / Delaunay time\n");
    print!("| input | n | Delaunay |");
    for m in Method::ALL {
        print!(" {} | ratio |", m.name());
    }
    println!();
    println!("|---|---|---|{}", "---|---|".repeat(Method::ALL.len()));
    for &n in &sizes {
        for (label, noise) in [("blob, clean", 0.0), ("blob, noise 0.5×", 0.5)] {
            let points = blob(n, noise);
            let mut delaunay = Vec::new();
            let mut methods: Vec<Vec<f64>> = vec![Vec::new(); Method::ALL.len()];
            let mut chosen = "";
            for _ in 0..reps {
                let start = Instant::now();
                let t = std::hint::black_box(Triangulation::new(&points)?);
                delaunay.push(start.elapsed().as_secs_f64());
                for (k, &m) in Method::ALL.iter().enumerate() {
                    let start = Instant::now();
                    let r = std::hint::black_box(reconstruct(&t, m)?);
                    methods[k].push(start.elapsed().as_secs_f64());
                    if m == Method::Auto {
                        chosen = r.method;
                    }
                }
            }
            let d = median(delaunay);
            print!("| {label} | {n} | {d:.3} |");
            for times in methods {
                let m = median(times);
                print!(" {m:.3} | {:.2} |", m / d);
            }
            println!(" auto ran {chosen}");
        }
    }
    Ok(())
}
