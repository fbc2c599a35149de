//! Every curve method against one Delaunay triangulation of the same points, in one run:
//! median user CPU times (all threads) and their ratios, at 10⁵ and 10⁶ samples.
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
//! samples with their Voronoi vertices). User CPU time is read from `/proc/self/stat`
//! (Linux, clock ticks of 10 ms), so each step is repeated until it has taken at least a
//! second of CPU, and a parallel step counts every thread's time.

use outliner::delaunay::Triangulation;
use outliner::geometry::Point;
use outliner::reconstruct::curve::{Method, reconstruct_with};
use outliner::reconstruct::nn_crust::NeighbourOptions;
use outliner::synth::shapes;
use rand::rngs::StdRng;
use rand::seq::SliceRandom;
use rand::{RngExt, SeedableRng};

/// The user CPU time of this process so far, in seconds.
fn user_cpu() -> f64 {
    let stat = std::fs::read_to_string("/proc/self/stat").expect("Linux /proc/self/stat");
    // The command name is in parentheses and may hold spaces: count the fields after it.
    let after = &stat[stat.rfind(')').expect("a stat line") + 2..];
    let ticks: f64 = after
        .split_whitespace()
        .nth(11)
        .and_then(|f| f.parse().ok())
        .expect("utime");
    ticks / 100.0
}

/// The user CPU seconds per call of `f` (repeated until a second of CPU has passed), and
/// its last result.
fn cpu_per_call<T>(mut f: impl FnMut() -> T) -> (f64, T) {
    let start = user_cpu();
    let mut calls = 0;
    loop {
        let out = std::hint::black_box(f());
        calls += 1;
        let spent = user_cpu() - start;
        if spent >= 1.0 {
            return (spent / calls as f64, out);
        }
    }
}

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
    let open = NeighbourOptions::default().with_open_ends(true);
    let mut runs: Vec<(&str, Method, NeighbourOptions)> = Method::ALL
        .iter()
        .map(|&m| (m.name(), m, NeighbourOptions::default()))
        .collect();
    runs.insert(2, ("nn-crust --open-ends", Method::NnCrust, open));
    println!("user CPU time, median of {reps} interleaved runs; ms; ratio = method / Delaunay\n");
    print!("| input | n | Delaunay |");
    for (name, _, _) in &runs {
        print!(" {name} | ratio |");
    }
    println!();
    println!("|---|---|---|{}", "---|---|".repeat(runs.len()));
    for &n in &sizes {
        for (label, noise) in [("blob, clean", 0.0), ("blob, noise 0.5×", 0.5)] {
            let points = blob(n, noise);
            let mut delaunay = Vec::new();
            let mut methods: Vec<Vec<f64>> = vec![Vec::new(); runs.len()];
            let mut chosen = "";
            for _ in 0..reps {
                let (time, t) = cpu_per_call(|| Triangulation::new(&points).expect("valid"));
                delaunay.push(time);
                for (k, &(_, m, options)) in runs.iter().enumerate() {
                    let (time, r) = cpu_per_call(|| {
                        reconstruct_with(&t, m, &options).expect("within the size limit")
                    });
                    methods[k].push(time);
                    if m == Method::Auto {
                        chosen = r.method;
                    }
                }
            }
            let d = median(delaunay);
            print!("| {label} | {n} | {:.1} |", d * 1e3);
            for times in methods {
                let m = median(times);
                print!(" {:.1} | {:.2} |", m * 1e3, m / d);
            }
            println!(" auto ran {chosen}");
        }
    }
    Ok(())
}
