//! The progress line on stderr while trials run: episodes done of those to run, speed,
//! and time left. Rewritten in place on a terminal; a plain line every few seconds
//! otherwise (a log file or a cluster job's output).

use std::io::{IsTerminal, Write};
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::time::{Duration, Instant};

/// Counters the worker threads bump.
pub struct Progress {
    episodes: AtomicU64,
    trials: AtomicU64,
    total_episodes: u64,
    total_trials: u64,
    start: Instant,
}

impl Progress {
    pub fn new(trials: usize, episodes_per_trial: u32) -> Progress {
        Progress {
            episodes: AtomicU64::new(0),
            trials: AtomicU64::new(0),
            total_episodes: trials as u64 * u64::from(episodes_per_trial),
            total_trials: trials as u64,
            start: Instant::now(),
        }
    }

    pub fn episode_done(&self) {
        self.episodes.fetch_add(1, Ordering::Relaxed);
    }

    pub fn trial_done(&self) {
        self.trials.fetch_add(1, Ordering::Relaxed);
    }

    fn line(&self) -> String {
        let done = self.episodes.load(Ordering::Relaxed);
        let seconds = self.start.elapsed().as_secs_f64();
        let rate = done as f64 / seconds.max(1e-9);
        let eta = if done == 0 {
            "?".to_string()
        } else {
            duration((self.total_episodes - done.min(self.total_episodes)) as f64 / rate)
        };
        format!(
            "{done}/{} episodes, {rate:.0}/s, trials {}/{}, elapsed {}, ETA {eta}",
            self.total_episodes,
            self.trials.load(Ordering::Relaxed),
            self.total_trials,
            duration(seconds)
        )
    }
}

/// `1h 02m`, `3m 07s`, `12s`.
fn duration(seconds: f64) -> String {
    let s = seconds.round() as u64;
    match (s / 3600, s / 60 % 60, s % 60) {
        (0, 0, s) => format!("{s}s"),
        (0, m, s) => format!("{m}m {s:02}s"),
        (h, m, _) => format!("{h}h {m:02}m"),
    }
}

/// Sets its flag when dropped: tells a helper thread to stop however the work it watches
/// ends, a panic included (a thread scope waits for its threads).
pub struct SetOnDrop<'a>(pub &'a AtomicBool);

impl Drop for SetOnDrop<'_> {
    fn drop(&mut self) {
        self.0.store(true, Ordering::Relaxed);
    }
}

/// Run `work` while another thread shows `progress` on stderr.
pub fn show_while<R>(progress: &Progress, work: impl FnOnce() -> R) -> R {
    let stop = AtomicBool::new(false);
    let terminal = std::io::stderr().is_terminal();
    let every = Duration::from_secs(if terminal { 1 } else { 10 });
    std::thread::scope(|scope| {
        scope.spawn(|| {
            let mut last = Instant::now();
            while !stop.load(Ordering::Relaxed) {
                std::thread::sleep(Duration::from_millis(100));
                if last.elapsed() >= every {
                    last = Instant::now();
                    print(&progress.line(), terminal);
                }
            }
            print(&progress.line(), terminal);
            if terminal {
                eprintln!();
            }
        });
        // Stops the printer however `work` ends, a panic included.
        let _stop = SetOnDrop(&stop);
        work()
    })
}

fn print(line: &str, terminal: bool) {
    let mut err = std::io::stderr().lock();
    let _ = if terminal {
        write!(err, "\r{line}\x1b[K")
    } else {
        writeln!(err, "{line}")
    };
    let _ = err.flush();
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn durations_read_naturally() {
        assert_eq!(duration(12.4), "12s");
        assert_eq!(duration(187.0), "3m 07s");
        assert_eq!(duration(3720.0), "1h 02m");
    }
}
