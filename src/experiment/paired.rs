//! Each state space against a baseline on paired differences: trial t plays the same
//! levels and starting modes in every space (its seed never depends on the space), so
//! the difference of two spaces' rewards in trial t is free of the level-to-level noise
//! that both share. Read from `episodes.csv`; written as `paired.csv` by
//! `mario-pca experiment report`. A sweep's comparison may measure the levels won or
//! the distance reached instead of the reward ([`Measure`]).
//!
//! Per space and trial, the mean reward over the first [`SPAN`] episodes, the last
//! [`SPAN`] and the whole run; its difference from the baseline's in the same trial; the
//! mean of those differences over the trials both spaces have, with a 95 % percentile
//! bootstrap interval over trials ([`RESAMPLES`] resamples from a fixed seed, so the
//! numbers are the same on every run). Convergence trial by trial (`convergence.rs`):
//! the episodes each space takes to reach 90 % of its own final level and of the
//! baseline's, in each trial, with intervals over trials. And, read off the mean curve,
//! the episodes each space needs to reach 90 % of the baseline's final level (its mean
//! over the last [`SPAN`] episodes): the end of the first summary window whose mean over
//! trials gets there.

use std::fmt::Write;
use std::io::{BufRead, BufReader};
use std::path::Path;

use anyhow::{Context, Result, bail};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::experiment::checkpoint::{for_each_finished_under, recorded_rules};
use crate::experiment::convergence::{self, Convergence};
use crate::experiment::outputs::EPISODES;
use crate::experiment::{ExperimentConfig, Space};
use crate::files::write_atomic;
use crate::learn::agent::EpisodeOutcome;

/// Episodes in the first and the last span compared.
pub const SPAN: u32 = 500;
/// Bootstrap resamples per interval.
pub const RESAMPLES: usize = 10_000;
/// The bootstrap's seed, the same for every interval.
pub const BOOTSTRAP_SEED: u64 = 0;
/// The file written in the results folder.
pub const PAIRED: &str = "paired.csv";

/// What is compared, episode by episode. The reward is what the agents learn from, so
/// it means another thing under another reading of the reward; the levels won and the
/// distance reached do not, and compare variants that learn from different rewards.
#[derive(Copy, Clone, Debug, Default, PartialEq, Eq)]
pub enum Measure {
    #[default]
    Reward,
    /// Per cent of episodes won.
    Wins,
    /// The furthest x reached, in pixels (16 a cell).
    Distance,
}

impl Measure {
    pub const ALL: [Measure; 3] = [Measure::Reward, Measure::Wins, Measure::Distance];

    pub fn name(self) -> &'static str {
        match self {
            Measure::Reward => "reward",
            Measure::Wins => "wins",
            Measure::Distance => "distance",
        }
    }

    /// What a table's numbers are, in words.
    pub fn per_episode(self) -> &'static str {
        match self {
            Measure::Reward => "mean reward per episode",
            Measure::Wins => "per cent of episodes won",
            Measure::Distance => "mean distance reached per episode (pixels)",
        }
    }

    /// The baseline's level it is, in the target's sentence.
    fn level(self) -> &'static str {
        match self {
            Measure::Reward => "mean reward",
            Measure::Wins => "share of episodes won",
            Measure::Distance => "mean distance",
        }
    }

    fn of(self, o: &EpisodeOutcome) -> f64 {
        match self {
            Measure::Reward => o.reward,
            Measure::Wins => 100.0 * f64::from(u8::from(o.win)),
            Measure::Distance => f64::from(o.distance),
        }
    }
}

impl std::str::FromStr for Measure {
    type Err = String;
    fn from_str(s: &str) -> Result<Measure, String> {
        Measure::ALL
            .into_iter()
            .find(|m| m.name() == s)
            .ok_or_else(|| format!("`{s}` is not a measure: reward, wins or distance"))
    }
}

/// A mean paired difference and its 95 % interval.
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct Interval {
    pub mean: f64,
    pub low: f64,
    pub high: f64,
}

/// A statistic's value in each trial (in the order of the trials compared), and their
/// mean with its 95 % interval.
#[derive(Clone, Debug, PartialEq)]
pub struct Estimate {
    pub per_trial: Vec<f64>,
    pub interval: Interval,
}

impl Estimate {
    pub fn of(per_trial: Vec<f64>) -> Estimate {
        Estimate {
            interval: bootstrap(&per_trial),
            per_trial,
        }
    }
}

/// One space against the baseline.
#[derive(Clone, Debug, PartialEq)]
pub struct Comparison {
    pub k: Space,
    /// Trials both spaces have.
    pub trials: usize,
    pub first: Estimate,
    pub last: Estimate,
    pub whole: Estimate,
    /// Episodes to reach the target on the mean curve, if the space reaches it.
    pub episodes_to_target: Option<u32>,
    /// Trial by trial.
    pub convergence: Convergence,
}

/// Every space of a run against one of them.
#[derive(Clone, Debug, PartialEq)]
pub struct Paired {
    pub against: Space,
    pub measure: Measure,
    /// Episodes per trial, and in the first and last spans (fewer than `SPAN` in a
    /// shorter run).
    pub episodes: u32,
    pub span: u32,
    /// The baseline's final level: its mean over the last `span` episodes, over trials.
    pub final_level: f64,
    /// 90 % of the baseline's final level; none when that level is not positive, where
    /// "90 % of it" would lie above it.
    pub target: Option<f64>,
    /// The episodes the baseline takes to 90 % of its own final level, trial by trial
    /// (`convergence.rs`), and how many of its trials never get there.
    pub base_t90: Estimate,
    pub base_t90_censored: usize,
    pub rows: Vec<Comparison>,
}

/// Each trial's values of one measure (the reward unless said), episode by episode, for
/// one space.
#[derive(Clone, Debug, PartialEq)]
pub struct SpaceValues {
    pub k: Space,
    /// (trial, values), in the order read.
    pub trials: Vec<(u32, Vec<f64>)>,
}

/// The finished trials of `config`'s run in `dir`, read from its trial files (so also
/// of a run still under way), per space in the configuration's order, as `measure`;
/// trials played under other rules (an older build's) are read as they are.
pub fn read_trials(
    dir: &Path,
    config: &ExperimentConfig,
    measure: Measure,
) -> Result<Vec<SpaceValues>> {
    let mut spaces: Vec<SpaceValues> = config
        .experiment
        .spaces
        .iter()
        .map(|&k| SpaceValues {
            k,
            trials: Vec::new(),
        })
        .collect();
    let rules = recorded_rules(dir).unwrap_or(crate::RULES_VERSION);
    for_each_finished_under(dir, config, rules, |job, records| {
        let values = records.iter().map(|r| measure.of(&r.outcome)).collect();
        if let Some(s) = spaces.iter_mut().find(|s| s.k == job.space) {
            s.trials.push((job.trial, values));
        }
    })?;
    Ok(spaces)
}

/// Read `episodes.csv`'s space, trial and reward columns, in the file's order.
pub fn read_rewards(path: &Path) -> Result<Vec<SpaceValues>> {
    let file = std::fs::File::open(path).with_context(|| {
        format!(
            "{}: cannot read it (is the run finished or merged?)",
            path.display()
        )
    })?;
    let mut spaces: Vec<SpaceValues> = Vec::new();
    for (i, line) in BufReader::new(file).lines().enumerate() {
        let line = line.with_context(|| path.display().to_string())?;
        if i == 0 {
            if !line.starts_with("k,trial,episode,reward,") {
                bail!("{}: not an episodes.csv header: {line}", path.display());
            }
            continue;
        }
        let bad = |what: &str| format!("{}:{}: {what}", path.display(), i + 1);
        let mut f = line.split(',');
        let mut next = |name: &str| f.next().with_context(|| bad(&format!("no {name}")));
        let k: Space = next("k")?
            .parse()
            .map_err(|e: String| anyhow::anyhow!(bad(&e)))?;
        let trial: u32 = next("trial")?.parse().with_context(|| bad("bad trial"))?;
        let episode: usize = next("episode")?
            .parse()
            .with_context(|| bad("bad episode"))?;
        let reward: f64 = next("reward")?.parse().with_context(|| bad("bad reward"))?;
        if spaces.last().is_none_or(|s| s.k != k) {
            spaces.push(SpaceValues {
                k,
                trials: Vec::new(),
            });
        }
        let trials = &mut spaces.last_mut().expect("pushed").trials;
        if trials.last().is_none_or(|t| t.0 != trial) {
            trials.push((trial, Vec::new()));
        }
        let rewards = &mut trials.last_mut().expect("pushed").1;
        if episode != rewards.len() {
            bail!(bad(&format!("episode {episode} out of order")));
        }
        rewards.push(reward);
    }
    Ok(spaces)
}

/// The trials of `base` that every one of `spaces` has too.
fn common_trials(spaces: &[SpaceValues], base: &SpaceValues) -> Vec<u32> {
    let has = |s: &SpaceValues, t: u32| s.trials.iter().any(|(st, _)| *st == t);
    base.trials
        .iter()
        .map(|(t, _)| *t)
        .filter(|&t| spaces.iter().all(|s| has(s, t)))
        .collect()
}

/// Keep in `spaces` and `base` only the trials all of them have; how many those are.
/// [`compare_with`] compares over those alone; this is for what else reads the spaces
/// (the claims' rise times).
pub fn keep_common_trials(spaces: &mut [SpaceValues], base: &mut SpaceValues) -> usize {
    let common = common_trials(spaces, base);
    for s in spaces.iter_mut().chain([base]) {
        s.trials.retain(|(t, _)| common.contains(t));
    }
    common.len()
}

fn mean(xs: &[f64]) -> f64 {
    xs.iter().sum::<f64>() / xs.len() as f64
}

/// The means of `RESAMPLES` resamples of `d` with replacement, sorted: the same
/// resamples for every `d` of the same length (one seed, [`BOOTSTRAP_SEED`]).
pub fn resampled_means(d: &[f64]) -> Vec<f64> {
    let mut rng = ChaCha8Rng::seed_from_u64(BOOTSTRAP_SEED);
    let n = d.len();
    let mut means: Vec<f64> = (0..RESAMPLES)
        .map(|_| (0..n).map(|_| d[rng.random_range(0..n)]).sum::<f64>() / n as f64)
        .collect();
    means.sort_by(f64::total_cmp);
    means
}

/// Where the interval's ends sit among the sorted resampled means: each has
/// `RESAMPLES / 40` (2.5 %) of them strictly beyond it.
pub const LOW_INDEX: usize = RESAMPLES * 25 / 1000;
pub const HIGH_INDEX: usize = RESAMPLES * 975 / 1000 - 1;

/// The mean of `d` and its 95 % percentile bootstrap interval: the 2.5 % and 97.5 %
/// points of the sorted means of `RESAMPLES` resamples of `d` with replacement.
pub fn bootstrap(d: &[f64]) -> Interval {
    let means = resampled_means(d);
    Interval {
        mean: mean(d),
        low: means[LOW_INDEX],
        high: means[HIGH_INDEX],
    }
}

/// Compare every space of the run in `dir` with `against`: the first and last `span`
/// episodes ([`SPAN`] for the report), the run's summary `window` for the target.
pub fn compare(dir: &Path, against: Space, span: u32, window: u32) -> Result<Paired> {
    let path = dir.join(EPISODES);
    let spaces = read_rewards(&path)?;
    let Some(base) = spaces.iter().find(|s| s.k == against) else {
        bail!("{}: the run has no space {against}", path.display());
    };
    compare_with(&spaces, base, Measure::Reward, span, window)
        .with_context(|| path.display().to_string())
}

/// [`compare`] of `spaces` with `base`, which may come from another run of the same
/// trials (a sweep's variant and the full state of another), both read as `measure`.
/// Every statistic is over the trials all of them have: the differences, the baseline's
/// final level and target, and the episodes each space takes to reach it.
pub fn compare_with(
    spaces: &[SpaceValues],
    base: &SpaceValues,
    measure: Measure,
    span: u32,
    window: u32,
) -> Result<Paired> {
    let against = base.k;
    let episodes = base.trials.first().map_or(0, |t| t.1.len());
    for s in spaces {
        if let Some((t, r)) = s.trials.iter().find(|t| t.1.len() != episodes) {
            bail!(
                "space {} trial {t} has {} episodes, space {against} {episodes}",
                s.k,
                r.len()
            );
        }
    }
    if episodes == 0 {
        bail!("no finished trial of space {against}");
    }
    let common = common_trials(spaces, base);
    if common.is_empty() {
        bail!("no finished trial in common with space {against}");
    }
    fn shared<'a>(
        s: &'a SpaceValues,
        common: &'a [u32],
    ) -> impl Iterator<Item = &'a (u32, Vec<f64>)> {
        s.trials.iter().filter(|(t, _)| common.contains(t))
    }
    let span = (span.max(1) as usize).min(episodes);
    let spans = [0..span, episodes - span..episodes, 0..episodes];
    let final_level = mean(
        &shared(base, &common)
            .map(|t| mean(&t.1[spans[1].clone()]))
            .collect::<Vec<_>>(),
    );
    let target = (final_level > 0.0).then_some(0.9 * final_level);
    let window = (window as usize).clamp(1, episodes);
    let rows = spaces
        .iter()
        .map(|s| {
            let pairs: Vec<(&[f64], &[f64])> = shared(s, &common)
                .filter_map(|(t, r)| {
                    let b = base.trials.iter().find(|(bt, _)| bt == t)?;
                    Some((&r[..], &b.1[..]))
                })
                .collect();
            let [first, last, whole] = spans.clone().map(|span| {
                Estimate::of(
                    pairs
                        .iter()
                        .map(|(r, b)| mean(&r[span.clone()]) - mean(&b[span.clone()]))
                        .collect(),
                )
            });
            let episodes_to_target = target.and_then(|target| {
                (0..episodes.div_ceil(window)).find_map(|w| {
                    let end = ((w + 1) * window).min(episodes);
                    let level = mean(
                        &shared(s, &common)
                            .map(|(_, r)| mean(&r[w * window..end]))
                            .collect::<Vec<_>>(),
                    );
                    (level >= target).then_some(end as u32)
                })
            });
            Comparison {
                k: s.k,
                trials: pairs.len(),
                first,
                last,
                whole,
                episodes_to_target,
                convergence: convergence::convergence(&pairs, span),
            }
        })
        .collect();
    let base_trials: Vec<&[f64]> = shared(base, &common).map(|t| &t.1[..]).collect();
    let (base_t90, base_t90_censored) = convergence::own_times(&base_trials, span);
    Ok(Paired {
        against,
        measure,
        episodes: episodes as u32,
        span: span as u32,
        final_level,
        target,
        base_t90: Estimate::of(base_t90),
        base_t90_censored,
        rows,
    })
}

/// One row of a comparison as it is shown: named by the caller (a sweep names a
/// variant's space `NAME:K`), with its baseline's name and the comparison it is from.
pub struct Shown<'a> {
    pub name: String,
    pub against: String,
    pub paired: &'a Paired,
    pub row: &'a Comparison,
}

/// The rows of `p`, named by their spaces.
fn shown(p: &Paired) -> Vec<Shown<'_>> {
    p.rows
        .iter()
        .map(|row| Shown {
            name: row.k.to_string(),
            against: p.against.to_string(),
            paired: p,
            row,
        })
        .collect()
}

/// The comparison as a table.
pub fn table(p: &Paired) -> String {
    shown_table("k", &shown(p))
}

/// Rows of one or several comparisons as a table, its first column headed `column`.
/// Rows with one baseline share its target in the header; rows against different
/// baselines (each space of one variant against the same space of another) name theirs.
pub fn shown_table(column: &str, rows: &[Shown]) -> String {
    let Some(first) = rows.first() else {
        return String::new();
    };
    let (span, episodes) = (first.paired.span, first.paired.episodes);
    let one = rows.iter().all(|r| r.against == first.against);
    let width = rows
        .iter()
        .map(|r| r.name.chars().count())
        .max()
        .unwrap_or(0)
        .max(5);
    let against = if one {
        first.against.clone()
    } else {
        "its baseline".to_string()
    };
    let (measure, what) = (first.paired.measure, first.paired.measure.per_episode());
    let mut out = format!(
        "\npaired differences from {against}: {what}, space minus {against}, over\n\
         the trials both have, with a 95% interval (percentile bootstrap over trials, {RESAMPLES} resamples)\n"
    );
    let target = match first.paired.target {
        Some(t) if one => format!("episodes to {t:.1}"),
        _ => "episodes to 90%".to_string(),
    };
    let baseline = |name: &str| {
        if one {
            String::new()
        } else {
            format!("{name:<12}")
        }
    };
    let _ = writeln!(
        out,
        "{column:>width$}  {}trials   {:<27}{:<27}{:<27}{target}",
        baseline("against"),
        format!("first {span}"),
        format!("last {span}"),
        format!("whole run ({episodes})")
    );
    let cell = |i: &Interval| format!("{:.1} [{:.1}, {:.1}]", i.mean, i.low, i.high);
    for r in rows {
        let reach = match (r.paired.target, r.row.episodes_to_target) {
            (None, _) => "-".to_string(),
            (Some(_), None) => "never".to_string(),
            (Some(_), Some(e)) => e.to_string(),
        };
        let _ = writeln!(
            out,
            "{:>width$}  {}{:>6}   {:<27}{:<27}{:<27}{reach}",
            r.name,
            baseline(&r.against),
            r.row.trials,
            cell(&r.row.first.interval),
            cell(&r.row.last.interval),
            cell(&r.row.whole.interval),
        );
    }
    let _ = writeln!(
        out,
        "{}",
        match first.paired.target {
            _ if !one => format!(
                "the target is 90% of the line's baseline's {} over its last {span} episodes in the same trials (- where that is not positive); episodes = end of the first summary window whose mean reaches it",
                measure.level()
            ),
            Some(_) => format!(
                "the target is 90% of {against}'s {} over its last {span} episodes in the same trials; episodes = end of the first summary window whose mean reaches it",
                measure.level()
            ),
            None => format!("{against}'s final level is not positive, so there is no 90% target"),
        }
    );
    out + &convergence_table(column, width, rows, &against)
}

/// The rows' convergence, trial by trial, as a table under the paired differences.
fn convergence_table(column: &str, width: usize, rows: &[Shown], against: &str) -> String {
    let mut out = format!(
        "
convergence, trial by trial: episodes until the {}-episode moving mean first reaches \
         90% of the way from its first {0} episodes to its final level (its own, or {against}'s \
         in the same trial); mean over trials [95% interval], differences paired (space minus \
         {against}'s own time); \"never\": trials that do not get there, counted as the run's \
         length\n",
        convergence::WINDOW
    );
    let _ = writeln!(
        out,
        "{column:>width$}  {:<30}{:<27}{:<30}{1}",
        "to its own 90%", "minus baseline's", "to the baseline's 90%"
    );
    let cell = |i: &Interval| format!("{:.0} [{:.0}, {:.0}]", i.mean, i.low, i.high);
    let censored = |e: &Estimate, n: usize| match n {
        0 => cell(&e.interval),
        n => format!("{} ({n} never)", cell(&e.interval)),
    };
    for r in rows {
        let c = &r.row.convergence;
        let _ = writeln!(
            out,
            "{:>width$}  {:<30}{:<27}{:<30}{}",
            r.name,
            censored(&c.own, c.own_censored),
            cell(&c.own_diff.interval),
            censored(&c.to_base, c.to_base_censored),
            cell(&c.to_base_diff.interval),
        );
    }
    out
}

/// The columns of `paired.csv` (a sweep's comparison names its first one `line`); the
/// `t90` columns are `convergence.rs`'s, the `_censored` ones counts of trials.
pub const CSV_HEADER: &str = "k,against,trials,span,first_diff,first_low,first_high,\
     last_diff,last_low,last_high,whole_diff,whole_low,whole_high,target,episodes_to_target,measure,\
     t90_own,t90_own_low,t90_own_high,t90_own_censored,t90_own_diff,t90_own_diff_low,t90_own_diff_high,\
     t90_base,t90_base_low,t90_base_high,t90_base_censored,t90_base_diff,t90_base_diff_low,t90_base_diff_high";

/// The comparison as CSV; an empty field where there is no target or it is never reached.
pub fn csv(p: &Paired) -> String {
    shown_csv("k", &shown(p))
}

/// Rows of one or several comparisons as CSV, the first column named `column`.
pub fn shown_csv(column: &str, rows: &[Shown]) -> String {
    let header = CSV_HEADER
        .strip_prefix('k')
        .expect("the header starts with k");
    let mut out = format!("{column}{header}\n");
    for r in rows {
        let (row, span) = (r.row, r.paired.span);
        let _ = write!(out, "{},{},{},{span}", r.name, r.against, row.trials);
        let interval = |out: &mut String, e: &Estimate| {
            let i = e.interval;
            let _ = write!(out, ",{},{},{}", i.mean, i.low, i.high);
        };
        for e in [&row.first, &row.last, &row.whole] {
            interval(&mut out, e);
        }
        let target = r.paired.target.map_or(String::new(), |t| t.to_string());
        let reach = row
            .episodes_to_target
            .map_or(String::new(), |e| e.to_string());
        let _ = write!(out, ",{target},{reach},{}", r.paired.measure.name());
        let c = &row.convergence;
        for (time, censored, diff) in [
            (&c.own, c.own_censored, &c.own_diff),
            (&c.to_base, c.to_base_censored, &c.to_base_diff),
        ] {
            interval(&mut out, time);
            let _ = write!(out, ",{censored}");
            interval(&mut out, diff);
        }
        out.push('\n');
    }
    out
}

/// Write `paired.csv` into the results folder, atomically.
pub fn write(dir: &Path, p: &Paired) -> Result<()> {
    Ok(write_atomic(&dir.join(PAIRED), csv(p).as_bytes())?)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_bootstrap_interval_holds_the_resampled_means() {
        let same = bootstrap(&[3.0, 3.0, 3.0]);
        assert_eq!((same.mean, same.low, same.high), (3.0, 3.0, 3.0));
        // Resampling two trials gives a mean of 0, 1 or 2 with odds 1:2:1, so the 2.5 %
        // and 97.5 % points are the two ends.
        let two = bootstrap(&[0.0, 2.0]);
        assert_eq!((two.mean, two.low, two.high), (1.0, 0.0, 2.0));
        assert_eq!(bootstrap(&[0.0, 2.0]), two, "seeded");
    }

    /// Three trials of four episodes in space 2 and in the full state (episodes.csv's
    /// other columns do not matter here).
    fn run(full: [[f64; 4]; 3], two: [[f64; 4]; 3]) -> tempfile::TempDir {
        let dir = tempfile::tempdir().unwrap();
        let mut text =
            String::from("k,trial,episode,reward,win,distance,kills,coins,ticks,states,dims\n");
        for (k, trials) in [("2", two), ("full", full)] {
            for (t, rewards) in trials.iter().enumerate() {
                for (e, r) in rewards.iter().enumerate() {
                    text += &format!("{k},{t},{e},{r},0,0,0,0,0,0,0\n");
                }
            }
        }
        std::fs::write(dir.path().join(EPISODES), text).unwrap();
        dir
    }

    #[test]
    fn paired_differences_by_hand() {
        let full = [
            [0.0, 0.0, 10.0, 10.0],
            [0.0, 0.0, 20.0, 20.0],
            [0.0, 0.0, 30.0, 30.0],
        ];
        let two = [
            [40.0, 40.0, 10.0, 10.0],
            [30.0, 30.0, 40.0, 40.0],
            [-10.0, -10.0, 30.0, 30.0],
        ];
        let dir = run(full, two);
        let p = compare(dir.path(), Space::Full, 2, 1).unwrap();
        assert_eq!((p.episodes, p.span), (4, 2));
        // full's final level: the mean of its trials' last two episodes, (10 + 20 + 30) / 3.
        assert_eq!(p.target, Some(18.0));
        let [two, full] = &p.rows[..] else {
            panic!("two rows")
        };
        assert_eq!((two.k, two.trials), (Space::Pca(2), 3));
        // Trial by trial, first two episodes: 40 − 0, 30 − 0, −10 − 0.
        assert_eq!(two.first.interval.mean, 20.0);
        assert!(
            two.first.interval.low >= -10.0
                && two.first.interval.low < 20.0
                && two.first.interval.high > 20.0
        );
        assert!(two.first.interval.high <= 40.0);
        // Last two: 10 − 10, 40 − 20, 30 − 30; whole run: 25 − 5, 35 − 10, 10 − 15.
        assert!((two.last.interval.mean - 20.0 / 3.0).abs() < 1e-12);
        assert!((two.whole.interval.mean - 40.0 / 3.0).abs() < 1e-12);
        // Episode 0's mean over trials is already (40 + 30 − 10) / 3 = 20 ≥ 18; full gets
        // there at its third episode.
        assert_eq!(two.episodes_to_target, Some(1));
        assert_eq!(full.episodes_to_target, Some(3));
        let zero = Interval {
            mean: 0.0,
            low: 0.0,
            high: 0.0,
        };
        let intervals = |c: &Comparison| (c.first.interval, c.last.interval, c.whole.interval);
        assert_eq!(intervals(full), (zero, zero, zero));
        // A run of 4 episodes is one moving window: k = 2's first trial falls (converged at
        // once, at episode 4), the others rise after it, so never reach 90 % of their
        // rise (counted as 4 episodes); the full state's trials all rise after it.
        assert_eq!(two.convergence.own.per_trial, [4.0; 3]);
        assert_eq!((two.convergence.own_censored, p.base_t90_censored), (2, 3));
        let csv = csv(&p);
        assert!(csv.starts_with(CSV_HEADER));
        assert!(
            csv.ends_with(
                "\nfull,full,3,2,0,0,0,0,0,0,0,0,0,18,3,reward,4,4,4,3,0,0,0,4,4,4,3,0,0,0\n"
            ),
            "{csv}"
        );
        assert!(table(&p).contains("episodes to 18.0"));
        assert!(
            compare(dir.path(), Space::Pca(3), 2, 1).is_err(),
            "no such space"
        );
    }

    #[test]
    fn only_the_trials_every_space_has_are_kept() {
        let space = |k, trials: &[u32]| SpaceValues {
            k,
            trials: trials.iter().map(|&t| (t, vec![f64::from(t)])).collect(),
        };
        let mut spaces = [
            space(Space::Pca(1), &[0, 1, 3]),
            space(Space::Pca(2), &[1, 0]),
        ];
        let mut full = space(Space::Full, &[0, 1, 2, 3]);
        // compare_with pairs over the common trials by itself: the full state's final
        // level is over trials 0 and 1, (0 + 1) / 2.
        let p = compare_with(&spaces, &full, Measure::Reward, 1, 1).unwrap();
        assert_eq!(p.final_level, 0.5);
        assert!(p.rows.iter().all(|r| r.trials == 2));
        assert_eq!(keep_common_trials(&mut spaces, &mut full), 2);
        let ids = |s: &SpaceValues| s.trials.iter().map(|t| t.0).collect::<Vec<_>>();
        assert_eq!(ids(&full), [0, 1]);
        assert_eq!(ids(&spaces[0]), [0, 1]);
        assert_eq!(ids(&spaces[1]), [1, 0], "each space keeps its order");
        let none = space(Space::Pca(3), &[2]);
        assert!(compare_with(&[none], &full, Measure::Reward, 1, 1).is_err());
    }

    #[test]
    fn a_final_level_below_zero_sets_no_target() {
        let full = [[-500.0; 4]; 3];
        let dir = run(full, [[0.0; 4]; 3]);
        let p = compare(dir.path(), Space::Full, 500, 100).unwrap();
        assert_eq!((p.span, p.target), (4, None));
        assert_eq!(p.rows[0].whole.interval.mean, 500.0);
        assert!(p.rows.iter().all(|r| r.episodes_to_target.is_none()));
        // Flat: converged as soon as measured.
        assert!(
            csv(&p).ends_with(
                "\nfull,full,3,4,0,0,0,0,0,0,0,0,0,,,reward,4,4,4,0,0,0,0,4,4,4,0,0,0,0\n"
            )
        );
    }
}
