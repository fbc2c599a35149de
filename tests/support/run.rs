//! Running the binary on a hostile case: in a scratch folder, under a memory limit and a
//! time limit, with what every run must satisfy checked on the way out (no panic, no
//! allocation failure, no error line longer than a screenful, no raw control character).
//! Shared by `tests/hostile.rs` and `tests/hostile_table.rs`.

// Each test binary uses a different subset of these helpers.
#![allow(dead_code)]

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

pub const BIN: &str = env!("CARGO_BIN_EXE_outliner");

/// The address space each run may take (`ulimit -v`, in KiB): 1 GiB, far below what any
/// of the bombs would allocate unchecked.
pub const MEMORY_KIB: u64 = 1 << 20;

/// The longest a run may take before it counts as a hang.
pub const TIME_LIMIT: Duration = Duration::from_secs(60);

/// The longest error line allowed.
pub const MAX_LINE: usize = 400;

/// A fresh scratch directory for one case.
pub fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("hostile-{name}"));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// What a run reads on standard input.
pub enum Feed<'a> {
    /// Nothing (`/dev/null`).
    Nothing,
    /// These bytes.
    Bytes(&'a [u8]),
    /// The output of a shell command (`yes 1 2`).
    Shell(&'a str),
}

/// Runs the binary in `dir` under the memory and time limits; fails the test on a hang, a
/// panic, an allocation failure, an overlong error line or a raw control character on
/// standard error.
pub fn run(dir: &Path, args: &[&str], feed: Feed<'_>) -> Output {
    let pipe = match feed {
        Feed::Shell(command) => format!("{command} |"),
        _ => "exec".to_owned(),
    };
    let mut child = Command::new("sh")
        .arg("-c")
        .arg(format!("ulimit -v {MEMORY_KIB} && {pipe} \"$0\" \"$@\""))
        .arg(BIN)
        .args(args)
        .current_dir(dir)
        .stdin(match feed {
            Feed::Bytes(_) => Stdio::piped(),
            _ => Stdio::null(),
        })
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    if let (Feed::Bytes(bytes), Some(mut stdin)) = (feed, child.stdin.take()) {
        let bytes = bytes.to_vec();
        // A run may stop reading early (an error): a broken pipe is fine.
        std::thread::spawn(move || {
            let _ = stdin.write_all(&bytes);
        });
    }
    // Drained while it runs: a long message must not fill the pipe and stall the run.
    let drain = |pipe: Option<Box<dyn std::io::Read + Send>>| {
        std::thread::spawn(move || {
            let mut bytes = Vec::new();
            if let Some(mut pipe) = pipe {
                let _ = pipe.read_to_end(&mut bytes);
            }
            bytes
        })
    };
    let stdout = drain(child.stdout.take().map(|p| Box::new(p) as _));
    let stderr = drain(child.stderr.take().map(|p| Box::new(p) as _));
    let start = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().unwrap() {
            break status;
        }
        if start.elapsed() > TIME_LIMIT {
            let _ = child.kill();
            panic!("{args:?} hangs (killed after {TIME_LIMIT:?})");
        }
        std::thread::sleep(Duration::from_millis(5));
    };
    let out = Output {
        status,
        stdout: stdout.join().unwrap(),
        stderr: stderr.join().unwrap(),
    };
    if let Err(problem) = well_behaved(&out) {
        panic!("{args:?}: {problem}");
    }
    out
}

/// What every run must satisfy, whatever its outcome: no panic, no allocation failure, no
/// death by a signal, short error lines without raw control characters.
pub fn well_behaved(out: &Output) -> Result<(), String> {
    let err = String::from_utf8_lossy(&out.stderr);
    if err.contains("panicked") {
        return Err(format!("panics: {err}"));
    }
    if err.contains("memory allocation") {
        return Err(format!("allocates beyond the limit: {err}"));
    }
    if out.status.code().is_none() {
        return Err(format!("killed by a signal ({:?}): {err}", out.status));
    }
    if let Some(line) = err.lines().find(|l| l.chars().count() > MAX_LINE) {
        return Err(format!(
            "an error line of {} characters: {}…",
            line.chars().count(),
            line.chars().take(100).collect::<String>()
        ));
    }
    if let Some(c) = err.chars().find(|&c| c.is_control() && c != '\n') {
        return Err(format!("a raw control character {c:?} in {err:?}"));
    }
    Ok(())
}

/// Runs the binary in `dir` without standard input.
pub fn run_in(dir: &Path, args: &[&str]) -> Output {
    run(dir, args, Feed::Nothing)
}

/// Runs a case that must fail with an `outliner: error:` message containing `expect`;
/// returns standard error.
pub fn fails(dir: &Path, args: &[&str], expect: &str) -> String {
    let out = run_in(dir, args);
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    assert!(!out.status.success(), "{args:?} succeeded: {err}");
    assert!(err.starts_with("outliner: error: "), "{args:?}: {err}");
    assert!(
        err.contains(expect),
        "{args:?}: expected {expect:?} in {err}"
    );
    err
}
