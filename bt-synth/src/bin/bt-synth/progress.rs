//! A progress line for long work on a terminal: after a second, a spinner with what is
//! being done and the time so far on standard error, erased when the work ends.
//!
//! Off unless [`enable`]d: the command turns it on when standard error is a terminal,
//! and not for `--quiet` or JSON output. Synthesis and verification report no steps, so
//! this shows that work goes on and for how long, not a fraction done. Hand-written:
//! one line and a thread do not need a crate.

use std::io::Write;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{self, RecvTimeoutError};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

static ENABLED: AtomicBool = AtomicBool::new(false);

/// How long work runs before the line appears.
pub const DELAY: Duration = Duration::from_secs(1);
const FRAME: Duration = Duration::from_millis(100);
const SPINNER: [char; 4] = ['|', '/', '-', '\\'];

/// Turns progress lines on or off for the process.
pub fn enable(on: bool) {
    ENABLED.store(on, Ordering::Relaxed);
}

/// A progress line, shown while the value lives.
pub struct Progress {
    stop: Option<mpsc::Sender<()>>,
    thread: Option<JoinHandle<()>>,
}

impl Progress {
    /// Progress for `what` (e.g. `synthesizing paper-example-1.toml`) on standard
    /// error, if enabled and `shown` (false for JSON output).
    pub fn start(what: &str, shown: bool) -> Progress {
        if shown && ENABLED.load(Ordering::Relaxed) {
            Progress::to(what, Box::new(std::io::stderr()), DELAY)
        } else {
            Progress {
                stop: None,
                thread: None,
            }
        }
    }

    /// Progress for `what` on `out`, appearing after `delay`.
    #[must_use]
    pub fn to(what: &str, mut out: Box<dyn Write + Send>, delay: Duration) -> Progress {
        let (stop, stopped) = mpsc::channel::<()>();
        let what = what.to_string();
        let thread = std::thread::spawn(move || {
            let started = Instant::now();
            if stopped.recv_timeout(delay) != Err(RecvTimeoutError::Timeout) {
                return; // Done (or dropped) before the delay: nothing to show.
            }
            let mut frame = 0;
            loop {
                let secs = started.elapsed().as_secs_f64();
                let spin = SPINNER[frame % SPINNER.len()];
                let _ = write!(out, "\r{spin} {what} ({secs:.1} s)");
                let _ = out.flush();
                frame += 1;
                if stopped.recv_timeout(FRAME) != Err(RecvTimeoutError::Timeout) {
                    break;
                }
            }
            // Erase the line, so what follows starts clean.
            let _ = write!(out, "\r\x1b[2K");
            let _ = out.flush();
        });
        Progress {
            stop: Some(stop),
            thread: Some(thread),
        }
    }
}

impl Drop for Progress {
    fn drop(&mut self) {
        drop(self.stop.take());
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::{Arc, Mutex};

    /// A sink the test can read afterwards.
    #[derive(Clone, Default)]
    struct Sink(Arc<Mutex<Vec<u8>>>);

    impl Write for Sink {
        fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
            self.0.lock().unwrap().extend_from_slice(buf);
            Ok(buf.len())
        }
        fn flush(&mut self) -> std::io::Result<()> {
            Ok(())
        }
    }

    impl Sink {
        fn text(&self) -> String {
            String::from_utf8(self.0.lock().unwrap().clone()).unwrap()
        }
    }

    #[test]
    fn short_work_shows_nothing() {
        let sink = Sink::default();
        drop(Progress::to(
            "fast",
            Box::new(sink.clone()),
            Duration::from_secs(5),
        ));
        assert_eq!(sink.text(), "");
    }

    #[test]
    fn long_work_shows_a_line_and_erases_it() {
        let sink = Sink::default();
        let p = Progress::to(
            "synthesizing x.toml",
            Box::new(sink.clone()),
            Duration::ZERO,
        );
        std::thread::sleep(Duration::from_millis(250));
        drop(p);
        let text = sink.text();
        assert!(text.starts_with("\r| synthesizing x.toml ("), "{text:?}");
        assert!(text.contains(" s)"), "{text:?}");
        assert!(text.ends_with("\r\x1b[2K"), "{text:?}");
    }

    #[test]
    fn disabled_progress_starts_no_thread() {
        enable(false);
        let p = Progress::start("anything", true);
        assert!(p.thread.is_none());
    }
}
