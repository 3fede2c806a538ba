//! Joining the results folders of a sharded run into the folder an unsharded run makes:
//! the same trial files, `config.toml`, outputs and `loadings.svg`.

use std::fs;
use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{Context, Result, bail};

use crate::experiment::checkpoint::{check_trials, folder_config, prepare_folder, trial_path};
use crate::experiment::config::hex;
use crate::experiment::jobs::jobs;
use crate::experiment::outputs::{LOADINGS, RunReport, write_outputs};
use crate::experiment::sittings;
use crate::experiment::{ExperimentConfig, Space};
use crate::files::write_atomic;

/// Merge the results folders `inputs` (made with one configuration) into `out`, which
/// may be one of them. Every trial of the experiment must be in one of the inputs.
pub fn merge(inputs: &[PathBuf], out: &Path) -> Result<RunReport> {
    let start = Instant::now();
    let config = common_config(inputs)?;
    for dir in inputs {
        check_trials(dir, &config)?;
    }
    let all = jobs(&config);
    let mut sources = Vec::with_capacity(all.len());
    // The missing trials of each space; jobs come space by space.
    let mut missing: Vec<(Space, Vec<u32>)> = Vec::new();
    for job in &all {
        match inputs
            .iter()
            .map(|d| trial_path(d, job))
            .find(|p| p.exists())
        {
            Some(path) => sources.push(path),
            None => match missing.last_mut() {
                Some((space, trials)) if *space == job.space => trials.push(job.trial),
                _ => missing.push((job.space, vec![job.trial])),
            },
        }
    }
    if !missing.is_empty() {
        bail!(
            "{} of {} trials are in none of the folders; run the shards that hold them, \
             then merge again. Missing: {}",
            missing.iter().map(|(_, t)| t.len()).sum::<usize>(),
            all.len(),
            missing
                .iter()
                .map(|(space, trials)| format!("k {space}: trials {}", ranges(trials)))
                .collect::<Vec<_>>()
                .join("; ")
        );
    }
    let loadings = common_loadings(inputs)?;

    prepare_folder(out, &config)?;
    let mut copied = 0;
    for (job, source) in all.iter().zip(&sources) {
        let dest = trial_path(out, job);
        if !dest.exists() {
            let bytes = fs::read(source).with_context(|| source.display().to_string())?;
            write_atomic(&dest, &bytes)?;
            copied += 1;
        }
    }
    if let Some(svg) = loadings {
        write_atomic(&out.join(LOADINGS), &svg)?;
    }
    write_outputs(out, &config, |job| trial_path(out, job))?;
    // The shards' sittings: what the whole run took, machine by machine.
    for dir in inputs {
        sittings::keep(out, &sittings::records(dir))?;
    }
    let mut report = RunReport {
        trials_this_time: copied,
        trials_in_folder: all.len(),
        complete: true,
        merged_from: inputs.to_vec(),
        wall_seconds: start.elapsed().as_secs_f64(),
        ..RunReport::new("experiment merge", &config)
    };
    sittings::write_report(out, &mut report)?;
    Ok(report)
}

/// The configuration all the inputs share.
fn common_config(inputs: &[PathBuf]) -> Result<ExperimentConfig> {
    let Some(first) = inputs.first() else {
        bail!("no results folders to merge");
    };
    let config = folder_config(first)?;
    for dir in &inputs[1..] {
        let other = folder_config(dir)?;
        if other != config {
            bail!(
                "{} and {} were made with different configurations (hashes {} and {}); \
                 only the shards of one run can be merged",
                first.display(),
                dir.display(),
                hex(config.hash()),
                hex(other.hash())
            );
        }
    }
    Ok(config)
}

/// The inputs' `loadings.svg`, which must be the same wherever there is one.
fn common_loadings(inputs: &[PathBuf]) -> Result<Option<Vec<u8>>> {
    let mut found: Option<(&PathBuf, Vec<u8>)> = None;
    for dir in inputs {
        let path = dir.join(LOADINGS);
        let Ok(bytes) = fs::read(&path) else {
            continue;
        };
        match &found {
            Some((first, svg)) if *svg != bytes => bail!(
                "{} and {} differ: the shards fitted different PCA bases (other \
                 demonstrations?)",
                first.join(LOADINGS).display(),
                path.display()
            ),
            Some(_) => {}
            None => found = Some((dir, bytes)),
        }
    }
    Ok(found.map(|(_, svg)| svg))
}

/// Sorted numbers as runs: `0-2, 7`.
fn ranges(numbers: &[u32]) -> String {
    let mut runs: Vec<(u32, u32)> = Vec::new();
    for &n in numbers {
        match runs.last_mut() {
            Some((_, end)) if *end + 1 == n => *end = n,
            _ => runs.push((n, n)),
        }
    }
    runs.iter()
        .map(|&(a, b)| {
            if a == b {
                a.to_string()
            } else {
                format!("{a}-{b}")
            }
        })
        .collect::<Vec<_>>()
        .join(", ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn missing_trials_read_as_runs() {
        assert_eq!(ranges(&[0, 1, 2, 7, 9, 10]), "0-2, 7, 9-10");
        assert_eq!(ranges(&[3]), "3");
    }
}
