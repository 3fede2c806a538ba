//! The paper's claims as reports give them: every line (a sweep's variant, or one run)
//! judged against each baseline of `claims::BASELINES` it has, as a table, as CSV and in
//! words generated from the same verdicts; a sweep's (`claims.md` and `claims.csv` of
//! `sweep table`) adds what each variant's runs took; `experiment report --holm` the
//! tests' p-values with Holm's correction.

use std::collections::HashMap;
use std::collections::hash_map::Entry;
use std::fmt::Write;
use std::path::Path;

use anyhow::{Context, Result, bail};

use crate::experiment::Space;
use crate::experiment::claims::{self, BASELINES, Holds, Verdict};
use crate::experiment::convergence;
use crate::experiment::paired::{self, Measure, RESAMPLES, SPAN, SpaceValues};
use crate::experiment::significance::{ALPHA, Adjusted, Test, holm};
use crate::experiment::sittings::{Sitting, recorded};
use crate::experiment::sweep::{Sweep, Tuned};
use crate::experiment::trial::Fits;

/// The files a report is written to: in a sweep's folder by `sweep table`, in a run's
/// by `experiment report`.
pub const CLAIMS_MD: &str = "claims.md";
pub const CLAIMS_CSV: &str = "claims.csv";

/// The report as `claims.md` and `claims.csv` hold it.
pub struct ClaimsReport {
    pub markdown: String,
    pub csv: String,
}

/// Claims 1–3 against one baseline: the trials judged on and the verdicts, or why there
/// are none.
pub struct Against {
    pub space: Space,
    pub judged: Result<(usize, [Verdict; 3]), String>,
}

/// One line of a report: a variant or a run, judged against each of its baselines.
pub struct Line {
    pub name: String,
    /// The trials the configuration plans.
    pub planned: u32,
    pub against: Vec<Against>,
    /// Claim 4, or why it cannot be judged (no basis could be fitted).
    pub claim_4: Result<Verdict, String>,
}

/// The baselines to judge against: [`BASELINES`], then `extra` if it is not among them.
pub fn baselines(extra: Option<Space>) -> Vec<Space> {
    let mut all = BASELINES.to_vec();
    all.extend(extra.filter(|s| !all.contains(s)));
    all
}

/// Claims 1–3 of `spaces` against `base` (which may come from another run of the same
/// trials), over the trials all of them have, and how many those are.
pub fn judge_against(
    spaces: &[SpaceValues],
    base: &SpaceValues,
    window: u32,
) -> Result<(usize, [Verdict; 3])> {
    let (mut spaces, mut base) = (spaces.to_vec(), base.clone());
    let trials = paired::keep_common_trials(&mut spaces, &mut base);
    if trials == 0 {
        bail!("no trial finished in every space yet");
    }
    let compared = paired::compare_with(&spaces, &base, Measure::Reward, SPAN, window)?;
    Ok((trials, claims::judge(&compared, &spaces, &base, window)))
}

/// Judge every variant of `sweep`, whose folders are in `dir`; a variant that cannot be
/// judged yet says why in its row. Bases are fitted into `fits`.
pub fn claims_report(sweep: &Sweep, dir: &Path, fits: &Fits) -> ClaimsReport {
    let mut lines: Vec<Line> = (0..sweep.variants.len())
        .map(|i| variant_line(sweep, dir, i, fits))
        .collect();
    let (mut picked, mut notes) = (String::new(), String::new());
    for t in &sweep.tuned {
        let (line, picks) = tuned_line(sweep, dir, t, fits);
        lines.push(line);
        picked += &picks;
        if !t.note.is_empty() {
            notes += &format!("- `{}`: {}\n", t.name, t.note);
        }
    }
    let mut md = markdown(&lines);
    if !picked.is_empty() {
        md += &format!(
            "\n| tuned line | space | from | α | λ | mean reward per episode, whole run |\n\
             | --- | --- | --- | ---: | ---: | --- |\n{picked}\nA tuned line takes each space from \
             the variant named for it (`from`), or from whichever of its variants has the \
             highest mean reward per episode over the whole run (`among`; every candidate's \
             mean is shown, over the trials all of them have, the chosen one in bold).\n{notes}"
        );
    }
    md += &wall_times(sweep, dir);
    ClaimsReport {
        markdown: md,
        csv: csv(&lines),
    }
}

/// Variant `i`'s line. Each baseline is the variant's own space, or, for the full state
/// and identity, that of the first variant that plays the same trials of it
/// (`Sweep::baseline`); a baseline it has neither way is left out.
fn variant_line(sweep: &Sweep, dir: &Path, i: usize, fits: &Fits) -> Line {
    let v = &sweep.variants[i];
    let window = v.config.experiment.window;
    let spaces = paired::read_trials(&dir.join(&v.name), &v.config, Measure::Reward)
        .map_err(|e| format!("{e:#}"));
    let mut against = Vec::new();
    for space in baselines(None) {
        let Some(b) = sweep.baseline(i, space) else {
            continue;
        };
        let judged = spaces.as_ref().map_err(Clone::clone).and_then(|spaces| {
            // The variant's own baseline is among the spaces already read.
            let own = if b == i { Some(&spaces[..]) } else { None };
            base_trials(sweep, dir, b, space, own)
                .and_then(|base| judge_against(spaces, &base, window))
                .map_err(|e| format!("{e:#}"))
        });
        against.push(Against { space, judged });
    }
    if against.is_empty() {
        against.push(Against {
            space: Space::Full,
            judged: Err("no variant has the full state for its trials".into()),
        });
    }
    Line {
        name: v.name.clone(),
        planned: v.config.experiment.trials,
        against,
        claim_4: fits
            .loadings(&v.config)
            .map(|l| claims::claim_4(l.as_ref()))
            .map_err(|e| format!("{e:#}")),
    }
}

/// What a tuned line takes for each of its spaces: the space, the variant, its trials.
pub type Picked = Vec<(Space, usize, SpaceValues)>;

/// A tuned line's picks (`Sweep::candidates`, the best by whole-run mean where there is a
/// choice), the table rows that list every candidate, and the first space that could not
/// be read, if any (its picks are left out).
pub fn tuned_picks(sweep: &Sweep, dir: &Path, t: &Tuned) -> (Picked, String, Option<String>) {
    let mut read: HashMap<usize, Vec<SpaceValues>> = HashMap::new();
    let mut picks: Picked = Vec::new();
    let mut rows = String::new();
    let mut failed = None;
    for (space, candidates) in sweep.candidates(t) {
        let mut found = Vec::new();
        for &c in &candidates {
            let v = &sweep.variants[c];
            let all = match read.entry(c) {
                Entry::Occupied(e) => Ok(e.into_mut()),
                Entry::Vacant(e) => {
                    paired::read_trials(&dir.join(&v.name), &v.config, Measure::Reward)
                        .map(|all| e.insert(all))
                }
            };
            match all.and_then(|all| base_trials(sweep, dir, c, space, Some(&all[..]))) {
                Ok(values) => found.push((c, values)),
                Err(e) => failed = failed.or(Some(format!("{space}: {e:#}"))),
            }
        }
        if found.len() < candidates.len() {
            continue;
        }
        let means = whole_run_means(&found);
        let best = (0..means.len()).fold(0, |b, i| if means[i] > means[b] { i } else { b });
        for (i, ((c, _), mean)) in found.iter().zip(&means).enumerate() {
            let l = &sweep.variants[*c].config.learner;
            let mean = if i == best {
                format!("**{mean:.1}**")
            } else {
                format!("{mean:.1}")
            };
            let _ = writeln!(
                rows,
                "| {} | {space} | {} | {} | {} | {mean} |",
                t.name, sweep.variants[*c].name, l.alpha, l.lambda
            );
        }
        let (c, values) = found.swap_remove(best);
        picks.push((space, c, values));
    }
    (picks, rows, failed)
}

/// A tuned line judged as a variant's spaces are, and the rows that say what it took.
fn tuned_line(sweep: &Sweep, dir: &Path, t: &Tuned, fits: &Fits) -> (Line, String) {
    let (picks, rows, failed) = tuned_picks(sweep, dir, t);
    let planned = picks
        .iter()
        .map(|(_, c, _)| sweep.variants[*c].config.experiment.trials)
        .min()
        .unwrap_or(0);
    let spaces: Vec<SpaceValues> = picks.iter().map(|(_, _, v)| v.clone()).collect();
    let window = picks
        .first()
        .map_or(0, |(_, c, _)| sweep.variants[*c].config.experiment.window);
    let against = baselines(None)
        .into_iter()
        .filter_map(|space| {
            let base = spaces.iter().find(|s| s.k == space)?;
            let judged = match &failed {
                Some(e) => Err(e.clone()),
                None => judge_against(&spaces, base, window).map_err(|e| format!("{e:#}")),
            };
            Some(Against { space, judged })
        })
        .collect();
    let claim_4 = match picks.first() {
        Some((_, c, _)) => fits
            .loadings(&sweep.variants[*c].config)
            .map(|l| claims::claim_4(l.as_ref()))
            .map_err(|e| format!("{e:#}")),
        None => Err(failed.clone().unwrap_or_else(|| "no space to take".into())),
    };
    let line = Line {
        name: t.name.clone(),
        planned,
        against,
        claim_4,
    };
    (line, rows)
}

/// Each candidate's mean reward per episode over its whole run, averaged over the trials
/// every candidate has.
fn whole_run_means(found: &[(usize, SpaceValues)]) -> Vec<f64> {
    let mut spaces: Vec<SpaceValues> = found.iter().map(|(_, v)| v.clone()).collect();
    let mut first = spaces.remove(0);
    paired::keep_common_trials(&mut spaces, &mut first);
    std::iter::once(first)
        .chain(spaces)
        .map(|v| {
            let per_trial: Vec<f64> = v
                .trials
                .iter()
                .map(|(_, r)| r.iter().sum::<f64>() / r.len().max(1) as f64)
                .collect();
            per_trial.iter().sum::<f64>() / per_trial.len().max(1) as f64
        })
        .collect()
}

/// The finished trials of `space` in variant `b`, from `read` (its spaces, when already
/// read) or its folder.
fn base_trials(
    sweep: &Sweep,
    dir: &Path,
    b: usize,
    space: Space,
    read: Option<&[SpaceValues]>,
) -> Result<SpaceValues> {
    let base = &sweep.variants[b];
    let found = match read {
        Some(spaces) => spaces.iter().find(|s| s.k == space).cloned(),
        None => paired::read_trials(&dir.join(&base.name), &base.config, Measure::Reward)?
            .into_iter()
            .find(|s| s.k == space),
    };
    found
        .filter(|s| !s.trials.is_empty())
        .with_context(|| format!("no finished trial of {space} in `{}` yet", base.name))
}

/// A baseline as a table names it.
fn baseline_name(space: Space) -> String {
    match space {
        Space::Pca(k) => format!("k = {k}"),
        other => other.to_string(),
    }
}

/// The lines as a table, the words generated from the same verdicts, and what the tests
/// are.
pub fn markdown(lines: &[Line]) -> String {
    let mut md = String::from(
        "| variant | against | trials | 1. below 4: fast, to poor | 2. from 4: better, faster | \
         3. above 5: like the baseline | 4. loadings |\n| --- | --- | ---: | --- | --- | --- | --- |\n",
    );
    let cell = |v: &Verdict| format!("**{}**: {}", v.holds.word(), v.detail);
    for line in lines {
        for (row, a) in line.against.iter().enumerate() {
            let claim_4 = match (row, &line.claim_4) {
                (0, Ok(v)) => cell(v),
                (0, Err(e)) => format!("not judged: {e}"),
                _ => "″".to_string(),
            };
            let (name, against) = (&line.name, baseline_name(a.space));
            match &a.judged {
                Ok((trials, verdicts)) => {
                    let trials = if *trials as u32 >= line.planned {
                        trials.to_string()
                    } else {
                        format!("{trials} of {}", line.planned)
                    };
                    let cells: Vec<String> = verdicts.iter().map(cell).collect();
                    let _ = writeln!(
                        md,
                        "| {name} | {against} | {trials} | {} | {claim_4} |",
                        cells.join(" | ")
                    );
                }
                Err(e) => {
                    let _ = writeln!(
                        md,
                        "| {name} | {against} | 0 of {} | not judged: {e} | | | {claim_4} |",
                        line.planned
                    );
                }
            }
        }
    }
    md += &in_words(lines);
    let _ = write!(
        md,
        "\nEach claim against each baseline ({}; k = 9 the same variant's), never a space \
         against itself. Paired differences (space − baseline) of the mean reward \
         per episode over the first and last {SPAN} episodes, with 95% percentile-bootstrap \
         intervals over trials ({RESAMPLES} resamples); \"90% in T vs B: D\": the mean over \
         trials of the episodes until a trial's {}-episode moving mean first reaches 90% of the \
         way from its first {1} episodes to its final level (its mean over the last {SPAN}), \
         the space's T and the baseline's B, and their paired difference D with its interval; \
         \"N never\": trials that do not get there, counted as the run's length. Claim 1: \
         last below and D under 0 at each of k = 1–3; claim 2: last above and D under 0 at k = 4 \
         (partly: only at a larger k); claim 3: last and whole run within ±{2:.0}% of the \
         baseline's final level at each of k = 6–9; claim 4 weighs the share of each feature's \
         squared loadings in components 1–3 (7–9 for enemies close) against an even spread's \
         third. \"Holds at\" names the spaces where every test of the claim passes.\n",
        BASELINES
            .iter()
            .map(|&b| baseline_name(b))
            .collect::<Vec<_>>()
            .join(", "),
        convergence::WINDOW,
        claims::LIKE_BASELINE * 100.0
    );
    md
}

/// The verdicts in words, against each baseline: in which lines each claim holds,
/// partly (and at which k), not, or is not tested; made from the verdicts' own `holds`
/// and `at`, so the words cannot say what a row does not.
fn in_words(lines: &[Line]) -> String {
    let mut out = String::from("\nIn words (generated from the verdicts above):\n\n");
    let mut spaces: Vec<Space> = Vec::new();
    for a in lines.iter().flat_map(|l| &l.against) {
        if !spaces.contains(&a.space) {
            spaces.push(a.space);
        }
    }
    for space in spaces {
        for claim in 0..3 {
            let verdicts: Vec<(&str, &Verdict)> = lines
                .iter()
                .flat_map(|l| {
                    l.against
                        .iter()
                        .filter(|a| a.space == space)
                        .filter_map(|a| a.judged.as_ref().ok())
                        .map(|(_, v)| (l.name.as_str(), &v[claim]))
                })
                .collect();
            let _ = writeln!(
                out,
                "- Against {}, claim {}: {}.",
                baseline_name(space),
                claim + 1,
                grouped(&verdicts)
            );
        }
    }
    let fourth: Vec<(&str, &Verdict)> = lines
        .iter()
        .filter_map(|l| l.claim_4.as_ref().ok().map(|v| (l.name.as_str(), v)))
        .collect();
    let _ = writeln!(out, "- Claim 4: {}.", grouped(&fourth));
    out
}

/// "holds in a, b; holds partly in c (at k 1); does not hold in d; is not tested in e".
fn grouped(verdicts: &[(&str, &Verdict)]) -> String {
    let mut parts = Vec::new();
    for (holds, words) in [
        (Holds::Yes, "holds in"),
        (Holds::Partly, "holds partly in"),
        (Holds::No, "does not hold in"),
        (Holds::Untested, "is not tested in"),
    ] {
        let names: Vec<String> = verdicts
            .iter()
            .filter(|(_, v)| v.holds == holds)
            .map(|(name, v)| {
                let at: Vec<String> = v.at.iter().map(|k| k.to_string()).collect();
                match holds {
                    Holds::Partly if !at.is_empty() => format!("{name} (at k {})", at.join(", ")),
                    _ => name.to_string(),
                }
            })
            .collect();
        if !names.is_empty() {
            parts.push(format!("{words} {}", names.join(", ")));
        }
    }
    if parts.is_empty() {
        "judged nowhere".to_string()
    } else {
        parts.join("; ")
    }
}

/// The lines as `claims.csv`.
pub fn csv(lines: &[Line]) -> String {
    let mut csv = format!("{}\n", claims::CSV_HEADER);
    for line in lines {
        for a in &line.against {
            if let Ok((_, verdicts)) = &a.judged {
                for (i, v) in verdicts.iter().enumerate() {
                    claims::csv_rows(&mut csv, &line.name, Some(a.space), i + 1, v);
                }
            }
        }
        if let Ok(v) = &line.claim_4 {
            claims::csv_rows(&mut csv, &line.name, None, 4, v);
        }
    }
    csv
}

/// A test of the family: the line, its baseline, the claim, the row, the test, its p.
type HolmTest<'a> = (&'a String, Space, usize, &'a claims::Row, Test, f64);

/// Every tested row of the lines' claims 1–3 with its p-value, Holm-adjusted over all of
/// them as one family at [`ALPHA`], as a table.
pub fn holm_table(lines: &[Line]) -> String {
    let mut tests: Vec<HolmTest> = Vec::new();
    for line in lines {
        for a in &line.against {
            let Ok((_, verdicts)) = &a.judged else {
                continue;
            };
            for (claim, v) in verdicts.iter().enumerate() {
                for r in &v.rows {
                    if let (Some(p), Some((test, _))) = (r.p(), &r.sample) {
                        tests.push((&line.name, a.space, claim + 1, r, *test, p));
                    }
                }
            }
        }
    }
    let p: Vec<f64> = tests.iter().map(|t| t.5).collect();
    let adjusted = holm(&p, ALPHA);
    let mut out = format!(
        "\nHolm's correction over the {} tests of claims 1–3 above, as one family at α = {ALPHA}: \
         p = 2 × the share of the {RESAMPLES} bootstrap means on the wrong side of the test's \
         bound (for \"within ±m\", the larger of the two sides), capped at 1, so p ≤ {ALPHA} \
         exactly when the 95% interval passes; Holm's p multiplies the i-th smallest of m by \
         m − i + 1, made non-decreasing; a test passes when Holm's p ≤ {ALPHA}. Claim 4 has \
         no interval and is not in the family.\n",
        tests.len()
    );
    let _ = writeln!(
        out,
        "{:<12} {:<9} {:>5}  {:>2}  {:<18} {:<14} {:>8}  {:>8}  decision",
        "line", "against", "claim", "k", "statistic", "test", "p", "Holm p"
    );
    for ((name, against, claim, r, test, p), a) in tests.iter().zip(&adjusted) {
        let _ = writeln!(
            out,
            "{name:<12} {:<9} {claim:>5}  {:>2}  {:<18} {:<14} {p:>8.4}  {:>8.4}  {}",
            against.to_string(),
            r.k.to_string(),
            r.statistic,
            test.describe(),
            a.p,
            if a.reject { "passes" } else { "fails" }
        );
    }
    out.push_str(&holm_verdicts(&tests, &adjusted));
    out
}

/// The claims as the corrected decisions judge them: a space passes a claim when each
/// of its tests of it is rejected after the correction, and the claim's rule
/// ([`claims::holds_at`]) reads how far it holds from those spaces.
fn holm_verdicts(tests: &[HolmTest], adjusted: &[Adjusted]) -> String {
    let mut out = format!(
        "\nThe claims after Holm's correction (a space passes a claim when every one of its tests of it passes above):\n{:<12} {:<9} {:>5}  {:<8} holds at k\n",
        "line", "against", "claim", "holds"
    );
    let mut groups: Vec<(&String, Space, usize)> = Vec::new();
    for t in tests {
        if !groups.contains(&(t.0, t.1, t.2)) {
            groups.push((t.0, t.1, t.2));
        }
    }
    for (name, against, claim) in groups {
        let mut tested: Vec<Space> = Vec::new();
        let mut at: Vec<Space> = Vec::new();
        let in_group = tests
            .iter()
            .zip(adjusted)
            .filter(|(t, _)| (t.0, t.1, t.2) == (name, against, claim));
        for (t, _) in in_group.clone() {
            if !tested.contains(&t.3.k) {
                tested.push(t.3.k);
            }
        }
        for &k in &tested {
            if in_group
                .clone()
                .filter(|(t, _)| t.3.k == k)
                .all(|(_, a)| a.reject)
            {
                at.push(k);
            }
        }
        let ks: Vec<String> = at.iter().map(|k| k.to_string()).collect();
        let _ = writeln!(
            out,
            "{name:<12} {:<9} {claim:>5}  {:<8} {}",
            against.to_string(),
            claims::holds_at(claim, &tested, &at).word(),
            if ks.is_empty() {
                "none".to_string()
            } else {
                ks.join(", ")
            }
        );
    }
    out
}

/// What each variant's runs took, from the sittings its `run.json` lists.
fn wall_times(sweep: &Sweep, dir: &Path) -> String {
    let mut md = String::from(
        "\n| variant | trials played | wall time | sittings | threads | machine |\n\
         | --- | ---: | ---: | ---: | --- | --- |\n",
    );
    for v in &sweep.variants {
        let run = recorded(&dir.join(&v.name));
        let sittings: Vec<Sitting> = run.history.into_iter().filter(|s| s.trials > 0).collect();
        if sittings.is_empty() {
            continue;
        }
        let distinct = |field: &dyn Fn(&Sitting) -> String| {
            let mut seen: Vec<String> = Vec::new();
            for s in &sittings {
                let value = field(s);
                if !seen.contains(&value) {
                    seen.push(value);
                }
            }
            seen.join("; ")
        };
        let trials: usize = sittings.iter().map(|s| s.trials).sum();
        let trials = if trials < run.trials_in_folder {
            format!("{trials} of {}", run.trials_in_folder)
        } else {
            trials.to_string()
        };
        let seconds: f64 = sittings.iter().map(|s| s.wall_seconds).sum();
        md += &format!(
            "| {} | {trials} | {:.2} h | {} | {} | {} |\n",
            v.name,
            seconds / 3600.0,
            sittings.len(),
            distinct(&|s| s.threads.to_string()),
            distinct(&|s| s.machine.clone()),
        );
    }
    md + "\nWall time: the sittings that played trials (`run.json`'s history), added up; \
          \"N of M\": M trials are in the folder, of which M − N were played before run.json \
          kept a history.\n"
}

#[cfg(test)]
mod tests {
    use super::*;

    fn verdict(holds: Holds, at: &[usize]) -> Verdict {
        Verdict {
            holds,
            at: at.iter().map(|&k| Space::Pca(k)).collect(),
            detail: String::new(),
            rows: Vec::new(),
        }
    }

    #[test]
    fn the_words_name_each_line_under_its_verdict_and_where_it_holds() {
        let (yes, partly, no, untested) = (
            verdict(Holds::Yes, &[1, 2, 3]),
            verdict(Holds::Partly, &[2]),
            verdict(Holds::No, &[]),
            verdict(Holds::Untested, &[]),
        );
        let words = grouped(&[
            ("grid-10", &yes),
            ("demos-random", &partly),
            ("scaling-range", &no),
            ("authors", &partly),
            ("iterative", &untested),
        ]);
        assert_eq!(
            words,
            "holds in grid-10; holds partly in demos-random (at k 2), authors (at k 2); \
             does not hold in scaling-range; is not tested in iterative"
        );
        assert_eq!(grouped(&[]), "judged nowhere");
    }
}
