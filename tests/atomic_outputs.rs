//! Outputs are whole or absent: a run killed (`kill -9`) while it writes a large output
//! leaves the previous file untouched (or no file), never a truncated one; runs writing one
//! path at the same time leave one complete file, one of theirs, never an interleaving.
//! Through the binary, on outputs large enough to take a while to write.
#![cfg(all(feature = "cli", unix))]

use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::Duration;

const BIN: &str = env!("CARGO_BIN_EXE_outliner");

fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("atomic-{name}"));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// `n` points of a jittered grid, as text.
fn points(n: usize) -> String {
    let side = (n as f64).sqrt().ceil() as usize;
    (0..n)
        .map(|i| {
            let (x, y) = ((i % side) as f64, (i / side) as f64);
            let jitter = ((i as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15) >> 40) as f64 / 1e8;
            format!("{} {}\n", x + jitter, y - jitter)
        })
        .collect()
}

fn spawn(dir: &Path, input: &str, output: &str) -> Child {
    Command::new(BIN)
        .args(["delaunay", input, "-o", output])
        .current_dir(dir)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap()
}

/// The names in `dir` other than the inputs.
fn listing(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| !n.ends_with(".txt"))
        .collect();
    names.sort();
    names
}

/// The size of the run's temporary file for `output`, once it has one.
fn temporary_size(dir: &Path, output: &str) -> Option<u64> {
    std::fs::read_dir(dir).unwrap().find_map(|e| {
        let e = e.unwrap();
        let name = e.file_name().to_string_lossy().into_owned();
        (name.starts_with(&format!(".{output}.")) && name.ends_with(".tmp"))
            .then(|| e.metadata().map(|m| m.len()).unwrap_or(0))
    })
}

/// Sends `signal` (`SIGSTOP`, `SIGCONT`) to process `pid`.
#[cfg(target_os = "linux")]
fn signal(signal: libc::c_int, pid: u32) {
    // SAFETY: kill(2) takes no pointers; it fails only once the process has ended, which
    // the caller sees by itself.
    unsafe {
        libc::kill(pid as libc::pid_t, signal);
    }
}

/// Stops process `pid` and waits until it is stopped: `false` when it has ended instead.
#[cfg(target_os = "linux")]
fn stop(pid: u32) -> bool {
    signal(libc::SIGSTOP, pid);
    loop {
        let Ok(stat) = std::fs::read_to_string(format!("/proc/{pid}/stat")) else {
            return false;
        };
        // The state is the field after the command's name (in parentheses).
        match stat
            .rsplit_once(')')
            .and_then(|(_, rest)| rest.split_whitespace().next())
        {
            Some("T" | "t") => return true,
            Some("Z" | "X") | None => return false,
            _ => std::thread::yield_now(),
        }
    }
}

/// Killed with SIGKILL at several moments of writing a JSON output of several megabytes
/// (its start, middle and three quarters), each caught in the act: the run is stopped (SIGSTOP) every
/// few hundred microseconds and looked at while it stands still, and killed the first time
/// its temporary file holds that much, so the kill lands while the output is being written
/// (not after it was renamed into place). Each time the previous file is still there, byte
/// for byte, and no file at the output's path is partial. Every moment must be caught (a
/// run may slip past one between two stops: up to 24 runs each).
/// The killed process cannot remove its temporary file (a hidden `.out.json.PID-N.tmp`
/// beside the output); it is never at the output's path, and a later run does not read it.
#[cfg(target_os = "linux")]
#[test]
fn a_kill_while_writing_leaves_the_previous_file() {
    let dir = scratch("kill");
    std::fs::write(dir.join("p.txt"), points(200_000)).unwrap();
    // The size of the whole output, to kill at its start, middle and near its end.
    assert!(spawn(&dir, "p.txt", "full.json").wait().unwrap().success());
    let size = std::fs::metadata(dir.join("full.json")).unwrap().len();
    std::fs::remove_file(dir.join("full.json")).unwrap();
    assert!(size > 4 << 20, "a big output: {size} bytes");
    let previous = b"{\"previous\": true}\n";
    std::fs::write(dir.join("out.json"), previous).unwrap();
    for wait_bytes in [1, size / 2, size / 4 * 3] {
        let caught = (0..24).any(|_| {
            let mut child = spawn(&dir, "p.txt", "out.json");
            let pid = child.id();
            let killed = loop {
                if !stop(pid) {
                    break false;
                }
                if temporary_size(&dir, "out.json").is_some_and(|s| s >= wait_bytes) {
                    child.kill().unwrap();
                    break true;
                }
                signal(libc::SIGCONT, pid);
                std::thread::sleep(Duration::from_micros(300));
            };
            let _ = child.wait();
            let left = std::fs::read(dir.join("out.json")).unwrap();
            if killed {
                assert_eq!(
                    left, previous,
                    "killed at {wait_bytes} of {size} bytes written: the previous output is gone"
                );
            } else {
                // It finished between two stops: then the output is the whole new one.
                let json: Value = serde_json::from_slice(&left).expect("finished: whole JSON");
                assert_eq!(json["input"]["points"], 200_000);
                std::fs::write(dir.join("out.json"), previous).unwrap();
            }
            killed
        });
        assert!(
            caught,
            "no run was caught writing its {wait_bytes}th byte of {size}"
        );
    }
    // No previous file: a kill leaves none at the path.
    std::fs::remove_file(dir.join("out.json")).unwrap();
    let mut child = spawn(&dir, "p.txt", "out.json");
    while temporary_size(&dir, "out.json").is_none_or(|s| s < 1 << 20) {
        if child.try_wait().unwrap().is_some() {
            break;
        }
        std::thread::sleep(Duration::from_millis(1));
    }
    child.kill().unwrap();
    let _ = child.wait();
    assert!(!dir.join("out.json").exists(), "a partial output was left");
    // A run to the end writes the whole file, whatever temporaries the kills left.
    let status = spawn(&dir, "p.txt", "out.json").wait().unwrap();
    assert!(status.success());
    let json: Value = serde_json::from_slice(&std::fs::read(dir.join("out.json")).unwrap())
        .expect("the output is whole JSON");
    assert_eq!(json["input"]["points"], 200_000);
}

/// The JSON result in `path` without its step times (which differ from run to run).
fn result(path: &Path) -> Value {
    let bytes = std::fs::read(path).unwrap();
    let mut json: Value = serde_json::from_slice(&bytes).expect("whole JSON");
    json["stats"]
        .as_object_mut()
        .expect("stats")
        .remove("time_ms");
    json
}

/// Four runs on four inputs (of different sizes, so their outputs differ) write one path at once: the file left is whole JSON,
/// exactly what one of the runs writes alone (but for its step times), and no temporary file is left.
#[test]
fn concurrent_runs_on_one_path_leave_one_whole_file() {
    let dir = scratch("concurrent");
    let n = 60_000;
    let mut alone = Vec::new();
    for k in 0..4 {
        let input = format!("p{k}.txt");
        std::fs::write(dir.join(&input), points(n + k)).unwrap();
        let expect = format!("alone{k}.json");
        assert!(spawn(&dir, &input, &expect).wait().unwrap().success());
        alone.push(result(&dir.join(&expect)));
        std::fs::remove_file(dir.join(&expect)).unwrap();
    }
    for round in 0..3 {
        let children: Vec<Child> = (0..4)
            .map(|k| spawn(&dir, &format!("p{k}.txt"), "out.json"))
            .collect();
        for mut child in children {
            assert!(child.wait().unwrap().success());
        }
        let written = result(&dir.join("out.json"));
        assert!(
            alone.contains(&written),
            "round {round}: the output is none of the four runs' outputs"
        );
        // The outputs differ from run to run (so the check above can tell them apart).
        assert_eq!(
            alone.iter().filter(|a| **a == written).count(),
            1,
            "round {round}"
        );
        assert_eq!(listing(&dir), ["out.json"], "round {round}");
    }
}
