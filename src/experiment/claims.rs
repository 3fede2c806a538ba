//! The paper's four claims, judged on a run against its full state with the paired
//! statistics of `paired.rs` (differences of the mean reward per episode, space minus
//! full, in the same trials, with 95 % bootstrap intervals over trials):
//!
//! 1. *Below 4 dimensions learning converges fast to poor policies*: at each of k = 1–3,
//!    the last [`SPAN`] episodes are below the full state's (the interval's top under
//!    0) and the mean curve rises to 90 % of its final level sooner than the full
//!    state's does ([`rise_time`]).
//! 2. *From 4 dimensions on it beats the full state and converges faster*, "in as few
//!    as 4": at k = 4 both the first and the last [`SPAN`] episodes are above the full
//!    state's (the intervals' bottoms over 0). Partly, when that holds only at a
//!    larger k.
//! 3. *Above 5 dimensions it behaves like the full state*: at each of k = 6–9 the
//!    intervals of the last [`SPAN`] episodes and of the whole run lie within ±10 % of
//!    the full state's final level ([`LIKE_FULL`]), an equivalence test.
//! 4. *Jump, ground and direction load the first components, the close enemies the
//!    last* ("entirely in the last few"): a feature's weight is spread over the 9
//!    components (its squared loadings, summing to 1); the claim holds when can-jump,
//!    on-ground and direction each have more of theirs in components 1–3, and
//!    enemies-close more of its in components 7–9, than an even spread would put there
//!    ([`EVEN_SHARE`]). It is about the basis, so it has no interval; random directions
//!    have none.

use std::fmt::Write;

use crate::experiment::Space;
use crate::experiment::paired::{Comparison, Interval, Paired, SPAN, SpaceValues};
use crate::experiment::svg::loadings::Loadings;

/// The equivalence margin of claim 3, as a share of the full state's final level.
pub const LIKE_FULL: f64 = 0.10;

/// How far a claim holds in one run.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Holds {
    Yes,
    Partly,
    No,
    /// The run has none of the spaces (or no basis) the claim is about.
    Untested,
}

impl Holds {
    pub fn word(self) -> &'static str {
        match self {
            Holds::Yes => "yes",
            Holds::Partly => "partly",
            Holds::No => "no",
            Holds::Untested => "n/a",
        }
    }

    /// Yes when all of `tests` pass, partly when some do.
    fn of(tests: &[bool]) -> Holds {
        match tests.iter().filter(|&&t| t).count() {
            _ if tests.is_empty() => Holds::Untested,
            n if n == tests.len() => Holds::Yes,
            0 => Holds::No,
            _ => Holds::Partly,
        }
    }
}

/// One claim in one run: how far it holds, and the numbers that say so.
#[derive(Clone, Debug, PartialEq)]
pub struct Verdict {
    pub holds: Holds,
    pub detail: String,
    /// One row per space and statistic tested, for `claims.csv`.
    pub rows: Vec<Row>,
}

/// A statistic of one space: the paired difference (or a rise time), and the test.
#[derive(Clone, Debug, PartialEq)]
pub struct Row {
    pub k: Space,
    pub statistic: &'static str,
    pub value: Interval,
    pub pass: bool,
}

/// The episodes until a space's mean curve (means over trials of `window`-episode
/// windows) first reaches 90 % of its rise from the first window to the mean of the last
/// `span` episodes; `None` if it never rises.
pub fn rise_time(space: &SpaceValues, window: u32, span: u32) -> Option<u32> {
    let episodes = space.trials.first()?.1.len();
    let (window, span) = (window.max(1) as usize, (span.max(1) as usize).min(episodes));
    let level = |range: std::ops::Range<usize>| {
        let means: Vec<f64> = space
            .trials
            .iter()
            .map(|(_, r)| r[range.clone()].iter().sum::<f64>() / range.len() as f64)
            .collect();
        means.iter().sum::<f64>() / means.len() as f64
    };
    let first = level(0..window.min(episodes));
    let rise = level(episodes - span..episodes) - first;
    if rise <= 0.0 {
        return None;
    }
    (0..episodes.div_ceil(window)).find_map(|w| {
        let end = ((w + 1) * window).min(episodes);
        (level(w * window..end) >= first + 0.9 * rise).then_some(end as u32)
    })
}

fn row(paired: &Paired, k: usize) -> Option<&Comparison> {
    paired.rows.iter().find(|r| r.k == Space::Pca(k))
}

fn interval(i: &Interval) -> String {
    format!("{:+.0} [{:+.0}, {:+.0}]", i.mean, i.low, i.high)
}

fn point(v: Option<u32>) -> Interval {
    let v = v.map_or(f64::NAN, f64::from);
    Interval {
        mean: v,
        low: v,
        high: v,
    }
}

/// Claim 1. `rise` gives a space's [`rise_time`].
pub fn claim_1(paired: &Paired, rise: &dyn Fn(Space) -> Option<u32>) -> Verdict {
    let full_rise = rise(Space::Full);
    let (mut rows, mut tests, mut parts) = (Vec::new(), Vec::new(), Vec::new());
    for k in 1..=3 {
        let Some(c) = row(paired, k) else { continue };
        let poor = c.last.high < 0.0;
        let time = rise(Space::Pca(k));
        let fast = matches!((time, full_rise), (Some(t), Some(f)) if t < f);
        rows.push(Row {
            k: c.k,
            statistic: "last",
            value: c.last,
            pass: poor,
        });
        rows.push(Row {
            k: c.k,
            statistic: "rise_time",
            value: point(time),
            pass: fast,
        });
        tests.push(poor && fast);
        let time = time.map_or("never".into(), |t| t.to_string());
        parts.push(format!("k{k} last {}, 90% in {time}", interval(&c.last)));
    }
    let full = full_rise.map_or("never".into(), |t| t.to_string());
    let detail = if parts.is_empty() {
        "no k in 1–3".into()
    } else {
        format!("{}; full 90% in {full}", parts.join("; "))
    };
    Verdict {
        holds: Holds::of(&tests),
        detail,
        rows,
    }
}

/// Claim 2.
pub fn claim_2(paired: &Paired) -> Verdict {
    let mut rows = Vec::new();
    let mut wins = Vec::new();
    for k in 4..=9 {
        let Some(c) = row(paired, k) else { continue };
        let (early, late) = (c.first.low > 0.0, c.last.low > 0.0);
        rows.push(Row {
            k: c.k,
            statistic: "first",
            value: c.first,
            pass: early,
        });
        rows.push(Row {
            k: c.k,
            statistic: "last",
            value: c.last,
            pass: late,
        });
        if early && late {
            wins.push(k);
        }
    }
    let Some(four) = row(paired, 4) else {
        return Verdict {
            holds: Holds::Untested,
            detail: "no k = 4".into(),
            rows,
        };
    };
    let holds = match wins.first() {
        Some(4) => Holds::Yes,
        Some(_) => Holds::Partly,
        None => Holds::No,
    };
    let others = match wins.as_slice() {
        [] => "at no k".to_string(),
        ks => format!(
            "at k {}",
            ks.iter()
                .map(|k| k.to_string())
                .collect::<Vec<_>>()
                .join(", ")
        ),
    };
    Verdict {
        holds,
        detail: format!(
            "k4 first {}, last {}; ahead at both {others}",
            interval(&four.first),
            interval(&four.last)
        ),
        rows,
    }
}

/// Claim 3, its margin from the full state's final level.
pub fn claim_3(paired: &Paired) -> Verdict {
    let margin = LIKE_FULL * paired.final_level.abs();
    let within = |i: &Interval| i.low >= -margin && i.high <= margin;
    let (mut rows, mut tests, mut like) = (Vec::new(), Vec::new(), Vec::new());
    for k in 6..=9 {
        let Some(c) = row(paired, k) else { continue };
        let pass = within(&c.last) && within(&c.whole);
        for (statistic, value) in [("last", c.last), ("whole", c.whole)] {
            rows.push(Row {
                k: c.k,
                statistic,
                value,
                pass: within(&value),
            });
        }
        tests.push(pass);
        if pass {
            like.push(k.to_string());
        }
    }
    let detail = match (tests.len(), like.is_empty()) {
        (0, _) => "no k in 6–9".into(),
        (n, true) => format!("0 of {n} within ±{margin:.0}"),
        (n, false) => format!(
            "{} of {n} within ±{margin:.0} (k {})",
            like.len(),
            like.join(", ")
        ),
    };
    Verdict {
        holds: Holds::of(&tests),
        detail,
        rows,
    }
}

/// How much of feature `f`'s weight (its squared loadings, which sum to 1 over the
/// components) lies in components `from..=to` (numbered from 1).
pub fn share(l: &Loadings, f: usize, from: usize, to: usize) -> f64 {
    (from - 1..to).map(|c| l.components[c][f].powi(2)).sum()
}

/// Claim 4's features, each with the components it should weigh most in, and the name
/// of its statistic; `k` in `claims.csv` is the last of those components.
const CLAIM_4: [(usize, usize, usize, &str); 4] = [
    (0, 1, 3, "can jump in PC1-3"),
    (1, 1, 3, "on ground in PC1-3"),
    (3, 1, 3, "direction in PC1-3"),
    (4, 7, 9, "enemies close in PC7-9"),
];

/// What an even spread over the 9 components puts in any three.
pub const EVEN_SHARE: f64 = 3.0 / 9.0;

/// Claim 4; `None` when the run has no one basis (random directions).
pub fn claim_4(loadings: Option<&Loadings>) -> Verdict {
    let Some(l) = loadings else {
        return Verdict {
            holds: Holds::Untested,
            detail: "no basis".into(),
            rows: Vec::new(),
        };
    };
    let rows: Vec<Row> = CLAIM_4
        .iter()
        .map(|&(f, from, to, statistic)| {
            let v = share(l, f, from, to);
            Row {
                k: Space::Pca(to),
                statistic,
                value: Interval {
                    mean: v,
                    low: v,
                    high: v,
                },
                pass: v > EVEN_SHARE,
            }
        })
        .collect();
    let passes: Vec<bool> = rows.iter().map(|r| r.pass).collect();
    let v = |i: usize| rows[i].value.mean;
    Verdict {
        holds: Holds::of(&passes),
        detail: format!(
            "in PC1–3: jump {:.2}, ground {:.2}, direction {:.2}; enemies close in PC7–9: {:.2}",
            v(0),
            v(1),
            v(2),
            v(3)
        ),
        rows,
    }
}

/// The four verdicts of one run: `paired` against its full state, whose rewards are
/// `full`; `spaces` the run's own.
pub fn judge(
    paired: &Paired,
    spaces: &[SpaceValues],
    full: &SpaceValues,
    window: u32,
    loadings: Option<&Loadings>,
) -> [Verdict; 4] {
    let rise = |k: Space| {
        let s = if k == Space::Full {
            Some(full)
        } else {
            spaces.iter().find(|s| s.k == k)
        };
        s.and_then(|s| rise_time(s, window, SPAN))
    };
    [
        claim_1(paired, &rise),
        claim_2(paired),
        claim_3(paired),
        claim_4(loadings),
    ]
}

/// The columns of `claims.csv`.
pub const CSV_HEADER: &str = "variant,claim,holds,k,statistic,value,low,high,pass";

/// Append a variant's verdicts to `claims.csv`'s text.
pub fn csv_rows(out: &mut String, variant: &str, verdicts: &[Verdict; 4]) {
    for (i, v) in verdicts.iter().enumerate() {
        for r in &v.rows {
            let _ = writeln!(
                out,
                "{variant},{},{},{},{},{},{},{},{}",
                i + 1,
                v.holds.word(),
                r.k,
                r.statistic,
                r.value.mean,
                r.value.low,
                r.value.high,
                u8::from(r.pass)
            );
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiment::paired::{Measure, compare_with};

    /// `trials` trials of 1000 episodes whose reward is `curve(episode) + trial`.
    fn space(k: Space, trials: u32, curve: impl Fn(usize) -> f64) -> SpaceValues {
        SpaceValues {
            k,
            trials: (0..trials)
                .map(|t| (t, (0..1000).map(|e| curve(e) + f64::from(t)).collect()))
                .collect(),
        }
    }

    /// A rise from `from` to `to` over the first `over` episodes, then flat.
    fn ramp(from: f64, to: f64, over: usize) -> impl Fn(usize) -> f64 {
        move |e| from + (to - from) * (e.min(over) as f64 / over as f64)
    }

    #[test]
    fn the_rise_time_is_where_the_mean_curve_reaches_ninety_percent_of_its_rise() {
        let s = space(Space::Full, 3, ramp(-500.0, 500.0, 400));
        // 90 % of the rise from the first window (−438) to 501 is 407: the window
        // ending at episode 350 averages 311, the one ending at 400 436.
        assert_eq!(rise_time(&s, 50, 200), Some(400));
        let flat = space(Space::Full, 3, |_| 7.0);
        assert_eq!(rise_time(&flat, 50, 200), None);
    }

    #[test]
    fn the_paper_s_shape_passes_claims_one_to_three_and_its_opposite_fails() {
        // The paper's picture: k ≤ 3 rises fast to a low level, k = 4 fast to above the
        // full state, k ≥ 6 like it; the full state slowly to 500.
        let full = space(Space::Full, 5, ramp(-500.0, 500.0, 900));
        let mut spaces = Vec::new();
        for k in 1..=3 {
            spaces.push(space(Space::Pca(k), 5, ramp(-500.0, 0.0, 100)));
        }
        spaces.push(space(Space::Pca(4), 5, ramp(-300.0, 700.0, 200)));
        for k in 6..=9 {
            spaces.push(space(Space::Pca(k), 5, ramp(-500.0, 500.0, 900)));
        }
        let paired = compare_with(&spaces, &full, Measure::Reward, 100, 50).unwrap();
        let v = judge(&paired, &spaces, &full, 50, None);
        let holds: Vec<Holds> = v.iter().map(|v| v.holds).collect();
        assert_eq!(holds, [Holds::Yes, Holds::Yes, Holds::Yes, Holds::Untested]);
        assert!(
            v[2].detail.starts_with("4 of 4 within ±50"),
            "{}",
            v[2].detail
        );

        // Upside down: the small spaces end on top, k = 4 below, k ≥ 6 far off.
        let mut spaces = Vec::new();
        for k in 1..=3 {
            spaces.push(space(Space::Pca(k), 5, ramp(-500.0, 900.0, 900)));
        }
        spaces.push(space(Space::Pca(4), 5, ramp(-500.0, 300.0, 900)));
        spaces.push(space(Space::Pca(6), 5, ramp(-500.0, 500.0, 900)));
        spaces.push(space(Space::Pca(7), 5, ramp(-600.0, 900.0, 900)));
        let paired = compare_with(&spaces, &full, Measure::Reward, 100, 50).unwrap();
        let v = judge(&paired, &spaces, &full, 50, None);
        let holds: Vec<Holds> = v.iter().map(|v| v.holds).collect();
        assert_eq!(
            holds,
            [Holds::No, Holds::No, Holds::Partly, Holds::Untested]
        );
    }

    #[test]
    fn claim_four_weighs_where_each_feature_s_loadings_lie() {
        let mut components = [[0.0; 9]; 9];
        // Component c carries feature σ(c) alone: jump, ground, direction first,
        // enemies close last.
        for (c, f) in [0, 1, 3, 2, 5, 6, 7, 8, 4].into_iter().enumerate() {
            components[c][f] = 1.0;
        }
        let l = Loadings {
            components,
            explained: [1.0 / 9.0; 9],
            names: crate::learn::features::FEATURE_NAMES,
        };
        let v = claim_4(Some(&l));
        assert_eq!(v.holds, Holds::Yes, "{}", v.detail);
        assert_eq!(
            v.detail,
            "in PC1–3: jump 1.00, ground 1.00, direction 1.00; enemies close in PC7–9: 1.00"
        );
        // Jump and ground split between components 1 and 9, as a correlated pair does
        // (half of each in the first three is more than an even share); enemies close
        // in component 4.
        let h = std::f64::consts::FRAC_1_SQRT_2;
        let mut components = [[0.0; 9]; 9];
        (components[0][0], components[0][1]) = (h, h);
        (components[8][0], components[8][1]) = (h, -h);
        for (c, f) in [(1, 3), (2, 2), (3, 4), (4, 6), (5, 7), (6, 8), (7, 5)] {
            components[c][f] = 1.0;
        }
        let l = Loadings { components, ..l };
        let v = claim_4(Some(&l));
        assert_eq!(v.holds, Holds::Partly, "{}", v.detail);
        assert_eq!(
            v.detail,
            "in PC1–3: jump 0.50, ground 0.50, direction 1.00; enemies close in PC7–9: 0.00"
        );
    }
}
