//! Convergence measured trial by trial: how many episodes a space takes to get most of
//! the way to where it ends, and to where the baseline ends, in each trial, summed up
//! over trials with the bootstrap of `paired.rs`.
//!
//! The definitions, for one trial's series of `n` episodes:
//!
//! * the *curve* is the trailing moving mean over [`WINDOW`] episodes (fewer in a run
//!   shorter than that): its value after episode e is the mean of the `WINDOW` episodes
//!   ending at e, defined from episode `WINDOW` on;
//! * the *start* is the curve's first value (the mean of the first `WINDOW` episodes);
//!   the *final level* the mean of the last `SPAN` episodes (`paired::SPAN`, 500) (all of them in a shorter
//!   run);
//! * a trial's *90 % level* is 90 % of the way from its start to its final level, and
//!   the curve *reaches* a level when it is at or above it; the time to a level is the
//!   number of episodes played when it first does (at least `WINDOW`). A curve that ends
//!   no higher than it starts (a flat one) reaches its own level at once: it has
//!   converged, to wherever it is;
//! * `t90 own`: the episodes a space takes to reach its own 90 % level, in each trial;
//! * `t90 base`: the episodes it takes to reach the *baseline's* 90 % level in the same
//!   trial (the same level the baseline's own `t90` is timed to, so the two compare);
//! * a trial whose curve never reaches the level is *censored*: its time is the run's
//!   length `n`, and the count of such trials is reported. `n` is below the unknown true
//!   time, so a censored space looks faster than it is; but `n` is never below the
//!   other space's time, so a censored trial never counts towards "faster".
//!
//! Differences are paired as in `paired.rs`: space minus baseline, trial by trial.

use crate::experiment::paired::Estimate;

/// Episodes in the moving mean the curve is read from: early enough to time a space that
/// converges within a few dozen episodes, long enough that one lucky level does not.
pub const WINDOW: usize = 20;

/// One trial's curve, start and final level.
struct Curve {
    /// The moving mean after each episode, from episode `window` on.
    moving: Vec<f64>,
    window: usize,
    start: f64,
    final_level: f64,
}

impl Curve {
    fn new(r: &[f64], span: usize) -> Curve {
        let n = r.len();
        let window = WINDOW.clamp(1, n.max(1));
        let span = span.clamp(1, n.max(1));
        let mut sum: f64 = r[..window].iter().sum();
        let mut moving = Vec::with_capacity(n + 1 - window);
        moving.push(sum / window as f64);
        for e in window..n {
            sum += r[e] - r[e - window];
            moving.push(sum / window as f64);
        }
        Curve {
            start: moving[0],
            final_level: r[n - span..].iter().sum::<f64>() / span as f64,
            moving,
            window,
        }
    }

    /// 90 % of the way from the start to the final level.
    fn ninety(&self) -> f64 {
        self.start + 0.9 * (self.final_level - self.start)
    }

    /// Episodes until the curve first reaches `level`; `None` if it never does.
    fn time_to(&self, level: f64) -> Option<u32> {
        self.moving
            .iter()
            .position(|&m| m >= level)
            .map(|i| (i + self.window) as u32)
    }
}

/// One space's convergence against a baseline, over the trials they share.
#[derive(Clone, Debug, PartialEq)]
pub struct Convergence {
    /// Episodes to its own 90 % level (mean over trials).
    pub own: Estimate,
    /// Trials that never reach it (counted as the run's length).
    pub own_censored: usize,
    /// `own` minus the baseline's own, trial by trial.
    pub own_diff: Estimate,
    /// Episodes to the baseline's 90 % level in the same trial.
    pub to_base: Estimate,
    pub to_base_censored: usize,
    /// `to_base` minus the baseline's own time, trial by trial.
    pub to_base_diff: Estimate,
}

/// The episodes each of a space's trials takes to its own 90 % level (censored at the
/// run's length), and how many never get there; `span` episodes make the final level.
pub fn own_times(trials: &[&[f64]], span: usize) -> (Vec<f64>, usize) {
    censor(trials.iter().map(|r| {
        let c = Curve::new(r, span);
        (c.time_to(c.ninety()), r.len())
    }))
}

/// Times censored at the run's length, and the count censored.
fn censor(times: impl Iterator<Item = (Option<u32>, usize)>) -> (Vec<f64>, usize) {
    let mut censored = 0;
    let values = times
        .map(|(t, n)| {
            censored += usize::from(t.is_none());
            t.map_or(n as f64, f64::from)
        })
        .collect();
    (values, censored)
}

/// A space's [`Convergence`] against the baseline, from pairs of (space, baseline)
/// series of the same trial; `span` episodes make the final level.
pub fn convergence(pairs: &[(&[f64], &[f64])], span: usize) -> Convergence {
    let space: Vec<&[f64]> = pairs.iter().map(|p| p.0).collect();
    let base: Vec<&[f64]> = pairs.iter().map(|p| p.1).collect();
    let (own, own_censored) = own_times(&space, span);
    let (base_own, _) = own_times(&base, span);
    let (to_base, to_base_censored) = censor(pairs.iter().map(|(r, b)| {
        let level = Curve::new(b, span).ninety();
        (Curve::new(r, span).time_to(level), r.len())
    }));
    let minus_base =
        |xs: &[f64]| -> Vec<f64> { xs.iter().zip(&base_own).map(|(x, b)| x - b).collect() };
    Convergence {
        own_diff: Estimate::of(minus_base(&own)),
        to_base_diff: Estimate::of(minus_base(&to_base)),
        own: Estimate::of(own),
        own_censored,
        to_base: Estimate::of(to_base),
        to_base_censored,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A rise from `from` to `to` over the first `over` of `n` episodes, then flat.
    fn ramp(from: f64, to: f64, over: usize, n: usize) -> Vec<f64> {
        (0..n)
            .map(|e| from + (to - from) * (e.min(over) as f64 / over as f64))
            .collect()
    }

    #[test]
    fn a_curve_that_rises_fast_and_stays_poor_has_converged_fast() {
        // −500 to −300 over 40 episodes of 1000: 90 % of the way from the first window
        // (mean −452.5) to the last 500 (−300) is −315.25, which the moving mean first
        // reaches over episodes 30–49.
        let poor = ramp(-500.0, -300.0, 40, 1000);
        assert_eq!(own_times(&[&poor], 500), (vec![50.0], 0));
        // Flat from the start: converged as soon as the curve is measured.
        let flat = vec![-700.0; 1000];
        assert_eq!(own_times(&[&flat], 500), (vec![WINDOW as f64], 0));
    }

    #[test]
    fn a_curve_still_rising_at_the_end_is_slow() {
        // 600 − 1100 e^(−e/400): still rising at episode 1000. Its final level is
        // 419.9, 90 % of the way there from the first window's −474.3 is 330.5, first
        // reached by the moving mean over episodes 554–573 (331.1; 330.4 a step before).
        let rising: Vec<f64> = (0..1000)
            .map(|e| 600.0 - 1100.0 * (-f64::from(e) / 400.0).exp())
            .collect();
        assert_eq!(own_times(&[&rising], 500), (vec![574.0], 0));
    }

    #[test]
    fn a_trial_that_never_reaches_the_baseline_s_level_is_censored_at_the_run_length() {
        let base = ramp(-500.0, 500.0, 100, 400);
        let below = ramp(-500.0, 0.0, 50, 400);
        let quick = ramp(-500.0, 800.0, 20, 400);
        let c = convergence(&[(&below, &base), (&quick, &base)], 200);
        assert_eq!((c.own_censored, c.to_base_censored), (0, 1));
        // The baseline's 90 % level is −405 + 0.9 × 905 = 409.5, which it reaches at
        // episode 102; the poor space never (counted as 400), the quick one at 25.
        assert_eq!(c.to_base.per_trial, [400.0, 25.0]);
        assert_eq!(c.to_base_diff.per_trial, [298.0, -77.0]);
        // Each converges to its own level sooner: at 58 and 34.
        assert_eq!(c.own.per_trial, [58.0, 34.0]);
        assert_eq!(c.own_diff.per_trial, [-44.0, -68.0]);
        assert_eq!(c.own_diff.interval.mean, -56.0);
    }

    #[test]
    fn a_run_shorter_than_the_window_is_timed_on_what_there_is() {
        let short = [0.0, 10.0, 20.0, 30.0];
        // One window of all four: start = final = 15, reached at once.
        assert_eq!(own_times(&[&short], 500), (vec![4.0], 0));
    }
}
