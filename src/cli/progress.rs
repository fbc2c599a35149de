//! A progress line on standard error for long work: the stage and the seconds it has taken,
//! redrawn in place. Silent unless standard error is a terminal and `--quiet` is off, and
//! for stages shorter than [`DELAY`], so small inputs and pipelines see nothing.

use outliner::io::echo::terminal_line;
use std::io::{IsTerminal, Write};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, mpsc};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

static ENABLED: AtomicBool = AtomicBool::new(false);
static QUIET: AtomicBool = AtomicBool::new(false);

/// How long a stage runs before its line appears.
const DELAY: Duration = Duration::from_millis(400);
/// How often the line is redrawn.
const TICK: Duration = Duration::from_millis(250);

/// Turns the progress line on when standard error is a terminal and not `quiet`.
pub fn init(quiet: bool) {
    ENABLED.store(!quiet && std::io::stderr().is_terminal(), Ordering::Relaxed);
    QUIET.store(quiet, Ordering::Relaxed);
}

/// Turns the progress line off (warnings stay as `--quiet` says), for work that runs
/// several inputs at once.
pub fn hide_stages() {
    ENABLED.store(false, Ordering::Relaxed);
}

/// Prints `outliner: warning: {message}` on standard error, unless `--quiet`.
pub fn warn(message: &str) {
    if !QUIET.load(Ordering::Relaxed) {
        eprintln!("outliner: warning: {}", terminal_line(message));
    }
}

/// A running stage; the line is cleared when it is dropped.
pub struct Stage {
    stop: Option<mpsc::Sender<()>>,
    ticker: Option<JoinHandle<()>>,
}

/// Starts a stage called `what` (shown only if it lasts).
pub fn stage(what: impl Into<String>) -> Stage {
    if !ENABLED.load(Ordering::Relaxed) {
        return Stage {
            stop: None,
            ticker: None,
        };
    }
    let what = what.into();
    let (stop, stopped) = mpsc::channel::<()>();
    let shown = Arc::new(AtomicBool::new(false));
    let ticker = std::thread::spawn(move || {
        let start = Instant::now();
        if stopped.recv_timeout(DELAY).is_ok() {
            return;
        }
        let mut err = std::io::stderr();
        loop {
            let _ = write!(err, "\r\x1b[K{}", line(&what, start.elapsed()));
            let _ = err.flush();
            shown.store(true, Ordering::Relaxed);
            if stopped.recv_timeout(TICK).is_ok() {
                let _ = write!(err, "\r\x1b[K");
                let _ = err.flush();
                return;
            }
        }
    });
    Stage {
        stop: Some(stop),
        ticker: Some(ticker),
    }
}

/// The text of the line.
fn line(what: &str, elapsed: Duration) -> String {
    format!("outliner: {what}… {:.1} s", elapsed.as_secs_f64())
}

impl Drop for Stage {
    fn drop(&mut self) {
        if let Some(stop) = self.stop.take() {
            let _ = stop.send(());
        }
        if let Some(ticker) = self.ticker.take() {
            let _ = ticker.join();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_line_names_the_stage_and_the_time() {
        assert_eq!(
            line("triangulating 1000000 points", Duration::from_millis(4240)),
            "outliner: triangulating 1000000 points… 4.2 s"
        );
    }

    #[test]
    fn disabled_stages_do_nothing() {
        ENABLED.store(false, Ordering::Relaxed);
        let s = stage("anything");
        assert!(s.stop.is_none() && s.ticker.is_none());
    }
}
