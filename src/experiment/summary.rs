//! The learning curves' numbers: for each state space and window of episodes, the mean
//! over trials of each trial's mean over the window, and its standard error over trials.

use std::fmt::Write;

use crate::experiment::{EpisodeRecord, Space};

/// What is averaged, in the order of every `Means` array. `states` is the table size at
/// the window's last episode rather than a mean over it.
pub const METRICS: [&str; 7] = [
    "reward", "win_rate", "distance", "kills", "coins", "ticks", "states",
];

/// One value per metric of `METRICS`.
pub type Means = [f64; METRICS.len()];

/// One trial's means over each window of `window` episodes (the last may be shorter).
pub fn trial_windows(records: &[EpisodeRecord], window: u32) -> Vec<Means> {
    records
        .chunks(window as usize)
        .map(|chunk| {
            let n = chunk.len() as f64;
            let mean = |f: fn(&EpisodeRecord) -> f64| chunk.iter().map(f).sum::<f64>() / n;
            [
                mean(|r| r.outcome.reward),
                mean(|r| f64::from(u8::from(r.outcome.win))),
                mean(|r| f64::from(r.outcome.distance)),
                mean(|r| f64::from(r.outcome.kills)),
                mean(|r| f64::from(r.outcome.coins)),
                mean(|r| f64::from(r.outcome.ticks)),
                f64::from(chunk.last().map_or(0, |r| r.outcome.states)),
            ]
        })
        .collect()
}

/// One window of one state space, over trials.
#[derive(Clone, Debug, PartialEq)]
pub struct WindowStats {
    /// First and last episode of the window, numbered from 0.
    pub first: u32,
    pub last: u32,
    pub trials: usize,
    pub mean: Means,
    /// The sample standard deviation over trials divided by √trials; 0 for one trial.
    pub stderr: Means,
}

/// A state space's curve.
#[derive(Clone, Debug, PartialEq)]
pub struct SpaceSummary {
    pub space: Space,
    pub windows: Vec<WindowStats>,
}

/// Combine the trials' window means (`trial_windows` of each trial, all of `episodes`
/// episodes) into a curve.
pub fn summarize(space: Space, trials: &[Vec<Means>], window: u32, episodes: u32) -> SpaceSummary {
    let n_windows = trials.first().map_or(0, Vec::len);
    let windows = (0..n_windows)
        .map(|w| {
            let column = |m: usize| -> Vec<f64> { trials.iter().map(|t| t[w][m]).collect() };
            let stats: [(f64, f64); METRICS.len()] =
                std::array::from_fn(|m| mean_and_stderr(&column(m)));
            let mean: Means = std::array::from_fn(|m| stats[m].0);
            let stderr: Means = std::array::from_fn(|m| stats[m].1);
            let first = w as u32 * window;
            WindowStats {
                first,
                last: (first + window).min(episodes) - 1,
                trials: trials.len(),
                mean,
                stderr,
            }
        })
        .collect();
    SpaceSummary { space, windows }
}

/// The mean of `values` and its standard error (the sample standard deviation over
/// √n; 0 for fewer than two values). The one place the curves' error bars are computed:
/// the results' and the app's.
pub fn mean_and_stderr(values: &[f64]) -> (f64, f64) {
    let n = values.len() as f64;
    let mean = values.iter().sum::<f64>() / n;
    if values.len() < 2 {
        return (mean, 0.0);
    }
    let ss: f64 = values.iter().map(|v| (v - mean).powi(2)).sum();
    (mean, (ss / (n * (n - 1.0))).sqrt())
}

/// `summary.csv`: a header, then one row per space and window, in the spaces' order.
pub fn summary_csv(spaces: &[SpaceSummary]) -> String {
    let mut out = String::from("k,window_start,window_end,trials");
    for m in METRICS {
        let _ = write!(out, ",mean_{m},stderr_{m}");
    }
    out.push('\n');
    for s in spaces {
        for w in &s.windows {
            let _ = write!(out, "{},{},{},{}", s.space, w.first, w.last, w.trials);
            for (mean, se) in w.mean.iter().zip(&w.stderr) {
                let _ = write!(out, ",{mean},{se}");
            }
            out.push('\n');
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::learn::agent::EpisodeOutcome;

    fn record(episode: u32, reward: f64, win: bool, states: u32) -> EpisodeRecord {
        EpisodeRecord {
            episode,
            outcome: EpisodeOutcome {
                reward,
                win,
                distance: 10.0 * episode as f32,
                states,
                ..EpisodeOutcome::default()
            },
        }
    }

    #[test]
    fn window_means_then_mean_and_standard_error_over_trials() {
        // Two trials of 3 episodes, windows of 2: [0, 1] and the short [2].
        let a = [
            record(0, 1.0, false, 5),
            record(1, 3.0, true, 7),
            record(2, 10.0, true, 8),
        ];
        let b = [
            record(0, 5.0, true, 4),
            record(1, 7.0, true, 6),
            record(2, 20.0, false, 9),
        ];
        let wa = trial_windows(&a, 2);
        assert_eq!(wa.len(), 2);
        assert_eq!(wa[0][0], 2.0, "mean reward of episodes 0 and 1");
        assert_eq!(wa[0][1], 0.5, "win rate");
        assert_eq!(wa[0][2], 5.0, "mean distance");
        assert_eq!(wa[0][6], 7.0, "states at the window's end");
        let s = summarize(Space::Pca(3), &[wa, trial_windows(&b, 2)], 2, 3);
        let w0 = &s.windows[0];
        assert_eq!((w0.first, w0.last, w0.trials), (0, 1, 2));
        // Trial means 2 and 6: mean 4, sample sd √8, stderr √8/√2 = 2.
        assert_eq!(w0.mean[0], 4.0);
        assert_eq!(w0.stderr[0], 2.0);
        assert_eq!((w0.mean[1], w0.stderr[1]), (0.75, 0.25));
        let w1 = &s.windows[1];
        assert_eq!((w1.first, w1.last), (2, 2));
        assert_eq!((w1.mean[0], w1.stderr[0]), (15.0, 5.0));
        let csv = summary_csv(&[s]);
        let mut lines = csv.lines();
        assert!(
            lines
                .next()
                .unwrap()
                .starts_with("k,window_start,window_end,trials,mean_reward,stderr_reward,")
        );
        assert!(
            lines
                .next()
                .unwrap()
                .starts_with("3,0,1,2,4,2,0.75,0.25,5,")
        );
        assert!(lines.next().unwrap().starts_with("3,2,2,2,15,5,"));
    }

    #[test]
    fn one_trial_has_no_spread() {
        let t = trial_windows(&[record(0, 1.0, true, 1)], 10);
        let s = summarize(Space::Full, &[t], 10, 1);
        assert_eq!(s.windows[0].stderr, [0.0; METRICS.len()]);
    }
}
