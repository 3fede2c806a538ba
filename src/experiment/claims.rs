//! The paper's four claims, judged on a run against a baseline space with the paired
//! statistics of `paired.rs` (differences space minus baseline in the same trials, with
//! 95 % bootstrap intervals over trials) and the per-trial convergence times of
//! `convergence.rs`. Every claim is judged against each of [`BASELINES`] a run has: the
//! full state, and the same reading's k = 9 (a rotation of the scaled state, nothing
//! dropped), which asks what dropping dimensions does at a fixed representation. A
//! space is never tested against itself.
//!
//! 1. *Below 4 dimensions learning converges fast to poor policies*: at each of k = 1–3,
//!    the last [`SPAN`] episodes are below the baseline's (the interval's top under 0),
//!    and the space reaches 90 % of its own final level in fewer episodes than the
//!    baseline reaches its own (`t90_own_diff`, the top under 0).
//! 2. *From 4 dimensions on it beats the full state and converges faster*, "in as few
//!    as 4": at k = 4 the last [`SPAN`] episodes are above the baseline's (the bottom
//!    over 0) and it reaches 90 % of its own final level in fewer episodes (as in 1).
//!    Partly, when that holds only at a larger k.
//! 3. *Above 5 dimensions it behaves like the full state*: at each of k = 6–9 the
//!    intervals of the last [`SPAN`] episodes and of the whole run lie within ±10 % of
//!    the baseline's final level ([`LIKE_BASELINE`]), an equivalence test.
//! 4. *Jump, ground and direction load the first components, the close enemies the
//!    last* ("entirely in the last few"): a feature's weight is spread over the 9
//!    components (its squared loadings, summing to 1); the claim holds when can-jump,
//!    on-ground and direction each have more of theirs in components 1–3, and
//!    enemies-close more of its in components 7–9, than an even spread would put there
//!    ([`EVEN_SHARE`]). It is about the basis, so it has no baseline and no interval;
//!    random directions have none.
//!
//! The earlier statistics stay in `claims.csv` as rows shown but not tested: claim 1's
//! rise time of the mean curve ([`rise_time`]) and claim 2's first [`SPAN`] episodes.
//! Each tested row has a p-value (`significance.rs`) for Holm's correction.

use std::fmt::Write;
use std::ops::RangeInclusive;

use crate::experiment::Space;
use crate::experiment::paired::{Comparison, Estimate, Interval, Paired, SPAN, SpaceValues};
use crate::experiment::significance::Test;
use crate::experiment::svg::loadings::Loadings;

/// The baselines every claim is judged against, in the order reports give them; those
/// a run lacks are skipped. The one list: `sweep table` and `experiment report` read it.
pub const BASELINES: &[Space] = &[Space::Full, Space::Identity, Space::Pca(9)];

/// The equivalence margin of claim 3, as a share of the baseline's final level.
pub const LIKE_BASELINE: f64 = 0.10;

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

/// One claim in one run: how far it holds, where, and the numbers that say so.
#[derive(Clone, Debug, PartialEq)]
pub struct Verdict {
    pub holds: Holds,
    /// The spaces at which every one of the claim's tests passes: what `holds` and the
    /// words "holds at" in `detail` are both made from (empty for claim 4, whose tests
    /// are features, not spaces).
    pub at: Vec<Space>,
    pub detail: String,
    /// One row per space and statistic, for `claims.csv`.
    pub rows: Vec<Row>,
}

/// A statistic of one space: a paired difference (or a time, or a share), and the test
/// it is put to, if any.
#[derive(Clone, Debug, PartialEq)]
pub struct Row {
    pub k: Space,
    pub statistic: &'static str,
    pub value: Interval,
    /// Whether the test passes; `None` for a statistic shown, not tested.
    pub pass: Option<bool>,
    /// The test and the per-trial values its p-value comes from; `None` for one with no
    /// interval over trials (claim 4) or none tested.
    pub sample: Option<(Test, Vec<f64>)>,
}

impl Row {
    fn tested(k: Space, statistic: &'static str, e: &Estimate, test: Test) -> Row {
        Row {
            k,
            statistic,
            value: e.interval,
            pass: Some(test.passes(&e.interval)),
            sample: Some((test, e.per_trial.clone())),
        }
    }

    fn shown(k: Space, statistic: &'static str, value: Interval) -> Row {
        Row {
            k,
            statistic,
            value,
            pass: None,
            sample: None,
        }
    }

    /// The test's p-value (`significance.rs`), when it has one.
    pub fn p(&self) -> Option<f64> {
        self.sample.as_ref().map(|(test, d)| test.p_value(d))
    }

    fn passes(&self) -> bool {
        self.pass == Some(true)
    }
}

/// The episodes until a space's mean curve (means over trials of `window`-episode
/// windows) first reaches 90 % of its rise from the first window to the mean of the last
/// `span` episodes; `None` if it never rises. The statistic claim 1 tested before the
/// per-trial times; shown in `claims.csv`.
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

/// The comparisons of the k in `ks`, the baseline's own space left out.
fn compared(paired: &Paired, ks: RangeInclusive<usize>) -> impl Iterator<Item = &Comparison> {
    paired
        .rows
        .iter()
        .filter(move |r| r.k != paired.against && matches!(r.k, Space::Pca(k) if ks.contains(&k)))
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

fn count(n: usize) -> Interval {
    point(Some(n as u32))
}

/// "90% in T vs B: D [L, H]": a space's mean episodes to its own 90 % level, the
/// baseline's, and their paired difference, with the trials that never get there.
fn t90(c: &Comparison, paired: &Paired) -> String {
    let never = |n: usize| match n {
        0 => String::new(),
        n => format!(" ({n} never)"),
    };
    format!(
        "90% in {:.0}{} vs {:.0}{}: {}",
        c.convergence.own.interval.mean,
        never(c.convergence.own_censored),
        paired.base_t90.interval.mean,
        never(paired.base_t90_censored),
        interval(&c.convergence.own_diff.interval)
    )
}

/// The per-trial convergence rows of a space: the tested difference, and its own time
/// and the count censored, shown.
fn t90_rows(c: &Comparison) -> [Row; 3] {
    let conv = &c.convergence;
    [
        Row::tested(c.k, "t90_own_diff", &conv.own_diff, Test::Below(0.0)),
        Row::shown(c.k, "t90_own", conv.own.interval),
        Row::shown(c.k, "t90_own_censored", count(conv.own_censored)),
    ]
}

/// The baseline's own convergence, shown in the rows of claims 1 and 2.
fn base_rows(paired: &Paired) -> [Row; 2] {
    [
        Row::shown(paired.against, "t90_own", paired.base_t90.interval),
        Row::shown(
            paired.against,
            "t90_own_censored",
            count(paired.base_t90_censored),
        ),
    ]
}

/// Where a claim holds, in words: `at`, the spaces where all its tests pass, and the
/// others with their failed tests named by `names`.
fn where_it_holds(at: &[Space], results: &[(Space, Vec<bool>)], names: &[&str]) -> String {
    let mut out = match at {
        [] => "holds at no k".to_string(),
        ks => {
            let ks: Vec<String> = ks.iter().map(|k| k.to_string()).collect();
            format!("holds at k {}", ks.join(", "))
        }
    };
    let failed: Vec<String> = results
        .iter()
        .filter(|(k, _)| !at.contains(k))
        .map(|(k, t)| {
            let why: Vec<&str> = t
                .iter()
                .zip(names)
                .filter(|(p, _)| !**p)
                .map(|(_, n)| *n)
                .collect();
            format!("{k} ({})", why.join(", "))
        })
        .collect();
    if !failed.is_empty() {
        let _ = write!(out, "; not at k {}", failed.join(", "));
    }
    out
}

/// Claim `claim`'s verdict from each tested space's test results (named by `names`),
/// the numbers `parts` to show, and its rows; `none` is its detail when no space was
/// tested. Its `holds` (by [`holds_at`]), `at` and the words "holds at" all come from
/// `results`.
fn verdict(
    claim: usize,
    results: Vec<(Space, Vec<bool>)>,
    names: &[&str],
    parts: Vec<String>,
    rows: Vec<Row>,
    none: &str,
) -> Verdict {
    let at: Vec<Space> = results
        .iter()
        .filter(|(_, t)| t.iter().all(|&p| p))
        .map(|(k, _)| *k)
        .collect();
    let detail = if results.is_empty() {
        none.to_string()
    } else {
        format!(
            "{}; {}",
            parts.join("; "),
            where_it_holds(&at, &results, names)
        )
    };
    let tested: Vec<Space> = results.iter().map(|(k, _)| *k).collect();
    Verdict {
        holds: holds_at(claim, &tested, &at),
        at,
        detail,
        rows,
    }
}

/// How far claim `claim` (1–3) holds when, of the spaces it tested (`tested`, in
/// order), every test passes at those of `at`: claims 1 and 3 need every tested space,
/// claim 2 ("in as few as 4") holds at k = 4, partly when only at a larger k. The one
/// statement of the rule, for the verdicts and for their Holm-corrected reading alike.
pub fn holds_at(claim: usize, tested: &[Space], at: &[Space]) -> Holds {
    if claim != 2 {
        let all: Vec<bool> = tested.iter().map(|k| at.contains(k)).collect();
        return Holds::of(&all);
    }
    match at.first() {
        _ if !tested.contains(&Space::Pca(4)) => Holds::Untested,
        Some(Space::Pca(4)) => Holds::Yes,
        Some(_) => Holds::Partly,
        None => Holds::No,
    }
}

/// Claim 1. `rise` gives a space's [`rise_time`] (shown, not tested).
pub fn claim_1(paired: &Paired, rise: &dyn Fn(Space) -> Option<u32>) -> Verdict {
    let (mut rows, mut results, mut parts) = (Vec::new(), Vec::new(), Vec::new());
    for c in compared(paired, 1..=3) {
        let poor = Row::tested(c.k, "last", &c.last, Test::Below(0.0));
        let [fast, own, censored] = t90_rows(c);
        results.push((c.k, vec![poor.passes(), fast.passes()]));
        parts.push(format!(
            "k{} last {}, {}",
            c.k,
            interval(&c.last.interval),
            t90(c, paired)
        ));
        let old = Row::shown(c.k, "rise_time", point(rise(c.k)));
        rows.extend([poor, fast, own, censored, old]);
    }
    if !results.is_empty() {
        rows.extend(base_rows(paired));
        rows.push(Row::shown(
            paired.against,
            "rise_time",
            point(rise(paired.against)),
        ));
    }
    verdict(
        1,
        results,
        &["not below", "not faster"],
        parts,
        rows,
        "no k in 1–3",
    )
}

/// Claim 2.
pub fn claim_2(paired: &Paired) -> Verdict {
    let (mut rows, mut results, mut parts) = (Vec::new(), Vec::new(), Vec::new());
    for c in compared(paired, 4..=9) {
        let better = Row::tested(c.k, "last", &c.last, Test::Above(0.0));
        let [faster, own, censored] = t90_rows(c);
        results.push((c.k, vec![better.passes(), faster.passes()]));
        if c.k == Space::Pca(4) {
            parts.push(format!(
                "k4 last {}, {}; first {} {}",
                interval(&c.last.interval),
                t90(c, paired),
                paired.span,
                interval(&c.first.interval)
            ));
        }
        let conv = &c.convergence;
        rows.extend([
            better,
            faster,
            own,
            censored,
            Row::shown(c.k, "first", c.first.interval),
            Row::shown(c.k, "t90_base_diff", conv.to_base_diff.interval),
            Row::shown(c.k, "t90_base_censored", count(conv.to_base_censored)),
        ]);
    }
    if !results.is_empty() {
        rows.extend(base_rows(paired));
    }
    let mut v = verdict(
        2,
        results,
        &["not above", "not faster"],
        parts,
        rows,
        "no k in 4–9",
    );
    if v.holds == Holds::Untested {
        v.detail = "no k = 4".into();
    }
    v
}

/// Claim 3, its margin from the baseline's final level.
pub fn claim_3(paired: &Paired) -> Verdict {
    let margin = LIKE_BASELINE * paired.final_level.abs();
    let test = Test::Within(margin);
    let (mut rows, mut results) = (Vec::new(), Vec::new());
    for c in compared(paired, 6..=9) {
        let last = Row::tested(c.k, "last", &c.last, test);
        let whole = Row::tested(c.k, "whole", &c.whole, test);
        results.push((c.k, vec![last.passes(), whole.passes()]));
        rows.extend([last, whole]);
    }
    let like = results.iter().filter(|(_, t)| t.iter().all(|&p| p)).count();
    let parts = vec![format!("{like} of {} within ±{margin:.0}", results.len())];
    verdict(
        3,
        results,
        &["last not within", "whole not within"],
        parts,
        rows,
        "no k in 6–9",
    )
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
            at: Vec::new(),
            detail: "no basis".into(),
            rows: Vec::new(),
        };
    };
    let rows: Vec<Row> = CLAIM_4
        .iter()
        .map(|&(f, from, to, statistic)| {
            let v = share(l, f, from, to);
            Row {
                pass: Some(v > EVEN_SHARE),
                ..Row::shown(
                    Space::Pca(to),
                    statistic,
                    Interval {
                        mean: v,
                        low: v,
                        high: v,
                    },
                )
            }
        })
        .collect();
    let passes: Vec<bool> = rows.iter().map(Row::passes).collect();
    let v = |i: usize| rows[i].value.mean;
    Verdict {
        holds: Holds::of(&passes),
        at: Vec::new(),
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

/// Claims 1–3 of one run against one baseline: `paired` against it, whose rewards are
/// `base`; `spaces` the run's own (for the mean curves' rise times).
pub fn judge(
    paired: &Paired,
    spaces: &[SpaceValues],
    base: &SpaceValues,
    window: u32,
) -> [Verdict; 3] {
    let rise = |k: Space| {
        let s = if k == base.k {
            Some(base)
        } else {
            spaces.iter().find(|s| s.k == k)
        };
        s.and_then(|s| rise_time(s, window, SPAN))
    };
    [claim_1(paired, &rise), claim_2(paired), claim_3(paired)]
}

/// The columns of `claims.csv`: `against` is empty for claim 4, `pass` for a statistic
/// shown, not tested; `p` is the test's p-value (`significance.rs`), empty without one.
pub const CSV_HEADER: &str = "variant,against,claim,holds,k,statistic,value,low,high,pass,p";

/// Append verdict `claim` (numbered from 1) of a variant, against `against`, to
/// `claims.csv`'s text.
pub fn csv_rows(
    out: &mut String,
    variant: &str,
    against: Option<Space>,
    claim: usize,
    v: &Verdict,
) {
    let against = against.map_or(String::new(), |s| s.to_string());
    for r in &v.rows {
        let pass = r.pass.map_or(String::new(), |p| u8::from(p).to_string());
        let p = r.p().map_or(String::new(), |p| p.to_string());
        let _ = writeln!(
            out,
            "{variant},{against},{claim},{},{},{},{},{},{},{pass},{p}",
            v.holds.word(),
            r.k,
            r.statistic,
            r.value.mean,
            r.value.low,
            r.value.high,
        );
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn a_claim_holds_as_far_as_its_rule_reads_the_spaces_that_pass() {
        let ks = |v: &[usize]| v.iter().map(|&k| Space::Pca(k)).collect::<Vec<_>>();
        let (low, high) = (ks(&[1, 2, 3]), ks(&[4, 5, 6, 7, 8, 9]));
        assert_eq!(holds_at(1, &low, &low), Holds::Yes);
        assert_eq!(holds_at(1, &low, &ks(&[1])), Holds::Partly);
        assert_eq!(holds_at(3, &ks(&[6, 7]), &[]), Holds::No);
        assert_eq!(holds_at(2, &high, &ks(&[4])), Holds::Yes, "in as few as 4");
        assert_eq!(holds_at(2, &high, &ks(&[5, 6])), Holds::Partly);
        assert_eq!(holds_at(2, &high, &[]), Holds::No);
        assert_eq!(
            holds_at(2, &ks(&[5, 6]), &ks(&[5])),
            Holds::Untested,
            "no k = 4"
        );
    }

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

    /// The paper's picture: k ≤ 3 rises fast to a low level (k = 3 is flat and poor
    /// from the start: converged at once), k = 4 fast to above the full state, k ≥ 6
    /// like it; the full state slowly to 500.
    fn paper_shape() -> (Vec<SpaceValues>, SpaceValues) {
        let full = space(Space::Full, 5, ramp(-500.0, 500.0, 900));
        let mut spaces = Vec::new();
        for k in 1..=2 {
            spaces.push(space(Space::Pca(k), 5, ramp(-500.0, 0.0, 100)));
        }
        spaces.push(space(Space::Pca(3), 5, |_| -600.0));
        spaces.push(space(Space::Pca(4), 5, ramp(-300.0, 700.0, 200)));
        for k in 6..=9 {
            spaces.push(space(Space::Pca(k), 5, ramp(-500.0, 500.0, 900)));
        }
        (spaces, full)
    }

    fn holds(v: &[Verdict]) -> Vec<Holds> {
        v.iter().map(|v| v.holds).collect()
    }

    #[test]
    fn the_paper_s_shape_passes_claims_one_to_three_and_its_opposite_fails() {
        let (spaces, full) = paper_shape();
        let paired = compare_with(&spaces, &full, Measure::Reward, 100, 50).unwrap();
        let v = judge(&paired, &spaces, &full, 50);
        assert_eq!(holds(&v), [Holds::Yes; 3], "{v:#?}");
        assert_eq!(v[0].at, [Space::Pca(1), Space::Pca(2), Space::Pca(3)]);
        assert!(
            v[0].detail.ends_with("; holds at k 1, 2, 3"),
            "{}",
            v[0].detail
        );
        // The flat k = 3 never rises, so the mean curve's rise time (shown) is none; its
        // per-trial time is the first window's end.
        let k3 = |stat: &str| {
            v[0].rows
                .iter()
                .find(|r| r.k == Space::Pca(3) && r.statistic == stat)
                .unwrap()
                .clone()
        };
        assert!(k3("rise_time").value.mean.is_nan());
        assert_eq!(k3("t90_own").value.mean, 20.0);
        assert_eq!(k3("t90_own_diff").pass, Some(true));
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
        let v = judge(&paired, &spaces, &full, 50);
        assert_eq!(holds(&v), [Holds::No, Holds::No, Holds::Partly]);
        assert!(
            v[2].detail
                .ends_with("holds at k 6; not at k 7 (last not within, whole not within)"),
            "{}",
            v[2].detail
        );
    }

    #[test]
    fn against_k_nine_the_claims_leave_k_nine_out() {
        let (spaces, _) = paper_shape();
        let nine = spaces
            .iter()
            .find(|s| s.k == Space::Pca(9))
            .unwrap()
            .clone();
        let paired = compare_with(&spaces, &nine, Measure::Reward, 100, 50).unwrap();
        let v = judge(&paired, &spaces, &nine, 50);
        assert_eq!(holds(&v), [Holds::Yes; 3], "{v:#?}");
        assert!(v[2].detail.starts_with("3 of 3 within"), "{}", v[2].detail);
        let tested: Vec<Space> = v
            .iter()
            .flat_map(|v| &v.rows)
            .filter(|r| r.pass.is_some())
            .map(|r| r.k)
            .collect();
        assert!(
            !tested.contains(&Space::Pca(9)),
            "not tested against itself"
        );
        // The baseline's own time is shown under its name.
        assert!(
            v[0].rows
                .iter()
                .any(|r| r.k == Space::Pca(9) && r.statistic == "t90_own")
        );
    }

    #[test]
    fn the_words_say_where_the_claim_holds_from_the_verdict_s_own_tests() {
        // k = 1 ends poor but is still rising at the end, slower than the full state
        // (the `demos-random` case: poor, but not fast); k = 2 fast to poor.
        let full = space(Space::Full, 5, ramp(-500.0, 500.0, 300));
        let spaces = vec![
            space(Space::Pca(1), 5, ramp(-900.0, -100.0, 1000)),
            space(Space::Pca(2), 5, ramp(-500.0, 0.0, 50)),
        ];
        let paired = compare_with(&spaces, &full, Measure::Reward, 100, 50).unwrap();
        let v = claim_1(&paired, &|_| None);
        assert_eq!((v.holds, &v.at[..]), (Holds::Partly, &[Space::Pca(2)][..]));
        assert!(
            v.detail
                .ends_with("; holds at k 2; not at k 1 (not faster)"),
            "{}",
            v.detail
        );
        let fast = |k| {
            v.rows
                .iter()
                .find(|r| r.k == Space::Pca(k) && r.statistic == "t90_own_diff")
                .unwrap()
                .pass
        };
        assert_eq!((fast(1), fast(2)), (Some(false), Some(true)));
    }

    #[test]
    fn a_tested_row_s_p_value_decides_as_its_interval_does() {
        let (spaces, full) = paper_shape();
        let paired = compare_with(&spaces, &full, Measure::Reward, 100, 50).unwrap();
        let mut tested = 0;
        for v in judge(&paired, &spaces, &full, 50) {
            for r in &v.rows {
                match (r.pass, r.p()) {
                    (Some(pass), Some(p)) => {
                        assert_eq!(pass, p <= crate::experiment::significance::ALPHA, "{r:?}");
                        tested += 1;
                    }
                    (None, None) => {}
                    _ => panic!("a row tested without a p-value, or the reverse: {r:?}"),
                }
            }
        }
        // Claim 1: 2 tests at each of k 1–3; claim 2: 2 at k 4, 6–9; claim 3: 2 at 6–9.
        assert_eq!(tested, 6 + 10 + 8);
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
