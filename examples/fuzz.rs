//! A seeded mutation fuzzer for the readers and methods, on the stable toolchain (no
//! cargo-fuzz): start from the corpus in `fuzz/corpus/TARGET/`, mutate it (bytes, or the
//! format's structure: see `fuzz/mutate.rs`), run the target, and keep every input that panics in `fuzz/crashes/TARGET/` and
//! every input that takes more than two seconds of CPU time in `fuzz/slow/TARGET/`. The input being
//! run is in `fuzz/last-TARGET`, for `fuzz/run.sh` to keep when the process dies (out of
//! memory under its limit, or stopped as hung).
//!
//! `cargo run --release --example fuzz --features raster,mesh,gis -- TARGET [SECONDS] [SEED]`
//! (default ten minutes, seed 1); `fuzz/run.sh` runs every target. The kept corpus and
//! crashes are replayed by `tests/fuzz_corpus.rs` in `cargo test`; `-- TARGET --replay
//! FILE...` runs the target once on each file and prints how long it took.

#[path = "../fuzz/mutate.rs"]
mod mutate;
#[path = "../fuzz/targets.rs"]
mod targets;

use mutate::Rng;

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

fn load(dir: &Path) -> Vec<Vec<u8>> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
        .map(|d| d.filter_map(|e| e.ok().map(|e| e.path())).collect())
        .unwrap_or_default();
    files.sort();
    files.iter().filter_map(|f| std::fs::read(f).ok()).collect()
}

fn keep(dir: &Path, bytes: &[u8]) -> PathBuf {
    std::fs::create_dir_all(dir).expect("the findings folder");
    let hash = bytes.iter().fold(0xcbf2_9ce4_8422_2325u64, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x100_0000_01b3)
    });
    let path = dir.join(format!("{hash:016x}"));
    std::fs::write(&path, bytes).expect("a finding written");
    path
}

/// The CPU time this thread has used, in seconds (from `/proc/thread-self/stat`, in clock
/// ticks of 10 ms), so that a run on a loaded machine is not taken for a slow input; the
/// wall time where that file is missing.
fn cpu_seconds(wall: Instant) -> f64 {
    let ticks = std::fs::read_to_string("/proc/thread-self/stat")
        .ok()
        .and_then(|stat| {
            // The fields after the command name in parentheses: utime and stime are the
            // 12th and 13th of them.
            let after = stat.rsplit_once(')')?.1;
            let fields: Vec<&str> = after.split_whitespace().collect();
            let user: f64 = fields.get(11)?.parse().ok()?;
            let system: f64 = fields.get(12)?.parse().ok()?;
            Some(user + system)
        });
    ticks.map_or_else(|| wall.elapsed().as_secs_f64(), |t| t / 100.0)
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let Some(target) = args
        .first()
        .filter(|t| targets::TARGETS.contains(&t.as_str()))
    else {
        eprintln!(
            "usage: fuzz TARGET [SECONDS] [SEED]; targets: {}",
            targets::TARGETS.join(" ")
        );
        std::process::exit(2);
    };
    if args.get(1).is_some_and(|a| a == "--replay") {
        for file in &args[2..] {
            let bytes = std::fs::read(file).expect("a file to replay");
            let start = Instant::now();
            let cpu_start = cpu_seconds(start);
            targets::run(target, &bytes);
            let cpu = cpu_seconds(start) - cpu_start;
            println!(
                "{file}: {:.3} s ({cpu:.2} s of CPU)",
                start.elapsed().as_secs_f64()
            );
        }
        return;
    }
    let seconds: u64 = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(600);
    let seed: u64 = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(1);
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("fuzz");
    let corpus = load(&root.join("corpus").join(target));
    if corpus.is_empty() {
        eprintln!("fuzz: no corpus in fuzz/corpus/{target}");
        std::process::exit(2);
    }
    // Where each panic happened, on standard error (the finding itself is reported below).
    std::panic::set_hook(Box::new(|info| eprintln!("panic: {info}")));
    let mut rng = Rng(seed.max(1).wrapping_mul(0x9e37_79b9_7f4a_7c15) | 1);
    let last = root.join(format!("last-{target}"));
    let end = Instant::now() + Duration::from_secs(seconds);
    let (mut runs, mut crashes, mut slow) = (0u64, 0u64, 0u64);
    while Instant::now() < end {
        let base = &corpus[rng.below(corpus.len())];
        let input = mutate::mutate(target, base, &corpus, &mut rng);
        // Kept until the next input: if this one aborts the process (memory), the script
        // finds it here.
        std::fs::write(&last, &input).expect("the last input written");
        let start = Instant::now();
        let cpu_start = cpu_seconds(start);
        let result = std::panic::catch_unwind(|| targets::run(target, &input));
        let cpu = cpu_seconds(start) - cpu_start;
        runs += 1;
        if let Err(panic) = result {
            crashes += 1;
            let message = panic
                .downcast_ref::<String>()
                .cloned()
                .or_else(|| panic.downcast_ref::<&str>().map(|s| s.to_string()))
                .unwrap_or_default();
            let path = keep(&root.join("crashes").join(target), &input);
            println!("crash: {} ({message})", path.display());
        } else if cpu > 2.0 {
            slow += 1;
            let path = keep(&root.join("slow").join(target), &input);
            println!(
                "slow ({cpu:.1} s of CPU, {:.1} s wall): {}",
                start.elapsed().as_secs_f64(),
                path.display()
            );
        }
    }
    println!(
        "fuzz {target}: {runs} inputs in {seconds} s, {crashes} crashes, {slow} slow (seed {seed})"
    );
    if crashes > 0 || slow > 0 {
        std::process::exit(1);
    }
}
