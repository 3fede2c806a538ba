//! A sweep's claims report: the paper's four claims judged on every variant over the
//! trials finished so far (`claims.md` and `claims.csv` of `sweep table`), with what
//! each variant's runs took.

use std::path::Path;

use anyhow::{Context, Result, bail};

use crate::experiment::Space;
use crate::experiment::claims::{self, Verdict};
use crate::experiment::paired::{self, Measure, SPAN};
use crate::experiment::sittings::{Sitting, recorded};
use crate::experiment::sweep::Sweep;
use crate::experiment::trial::Fits;

/// The report as `claims.md` and `claims.csv` hold it.
pub struct ClaimsReport {
    pub markdown: String,
    pub csv: String,
}

/// Judge every variant of `sweep`, whose folders are in `dir`; a variant that cannot be
/// judged yet says why in its row. Bases are fitted into `fits`.
pub fn claims_report(sweep: &Sweep, dir: &Path, fits: &Fits) -> ClaimsReport {
    let mut md = String::from(
        "| variant | trials | 1. below 4: fast, to poor | 2. from 4: better, faster | \
         3. above 5: like full | 4. loadings |\n| --- | ---: | --- | --- | --- | --- |\n",
    );
    let mut csv = format!("{}\n", claims::CSV_HEADER);
    for (i, v) in sweep.variants.iter().enumerate() {
        let judged = verdicts(sweep, dir, i, fits);
        let finished = judged.as_ref().map_or(0, |(trials, _)| *trials);
        let planned = v.config.experiment.trials;
        let trials = if finished as u32 >= planned {
            finished.to_string()
        } else {
            format!("{finished} of {planned}")
        };
        let name = &v.name;
        match judged {
            Ok((_, verdicts)) => {
                let cells: Vec<String> = verdicts
                    .iter()
                    .map(|v| format!("**{}**: {}", v.holds.word(), v.detail))
                    .collect();
                md += &format!("| {name} | {trials} | {} |\n", cells.join(" | "));
                claims::csv_rows(&mut csv, name, &verdicts);
            }
            Err(e) => {
                md += &format!("| {name} | {trials} | not judged: {e:#} | | | |\n");
            }
        }
    }
    md += &format!(
        "\nPaired differences (space − full state) of the mean reward per episode over the \
         first and last {SPAN} episodes, with 95% percentile-bootstrap intervals over trials; \
         \"90% in\": episodes until the mean curve reaches 90% of its rise; claim 3's margin \
         is ±{:.0}% of the full state's final level; claim 4 weighs the share of each \
         feature's squared loadings in components 1–3 (7–9 for enemies close) against an \
         even spread's third.\n",
        claims::LIKE_FULL * 100.0
    );
    md += &wall_times(sweep, dir);
    ClaimsReport { markdown: md, csv }
}

/// Variant `i`'s verdicts, and the trials they are judged on: those finished in every
/// space, the full state's included. One set of trials for every statistic: a variant
/// judged against another's full state may have fewer trials than that one, and the
/// full state's rise time and final level are then over the variant's trials alone.
fn verdicts(sweep: &Sweep, dir: &Path, i: usize, fits: &Fits) -> Result<(usize, [Verdict; 4])> {
    let v = &sweep.variants[i];
    let mut spaces = paired::read_trials(&dir.join(&v.name), &v.config, Measure::Reward)?;
    let Some(b) = sweep.baseline(i) else {
        bail!("no variant has the full state for its trials");
    };
    let base = &sweep.variants[b];
    let mut full = paired::read_trials(&dir.join(&base.name), &base.config, Measure::Reward)?
        .into_iter()
        .find(|s| s.k == Space::Full && !s.trials.is_empty())
        .with_context(|| format!("no finished full-state trial in `{}` yet", base.name))?;
    let trials = paired::keep_common_trials(&mut spaces, &mut full);
    if trials == 0 {
        bail!("no trial finished in every space yet");
    }
    let window = v.config.experiment.window;
    let compared = paired::compare_with(&spaces, &full, Measure::Reward, SPAN, window)?;
    let loadings = fits.loadings(&v.config)?;
    let verdicts = claims::judge(&compared, &spaces, &full, window, loadings.as_ref());
    Ok((trials, verdicts))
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
