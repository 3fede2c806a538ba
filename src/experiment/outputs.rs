//! A results folder's outputs. Once every trial is in, `episodes.csv`, `summary.csv` and
//! `curves.svg` are built from the trial files in job order, one trial in memory at a
//! time, so they are the same bytes however the trials were run, split or resumed.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use serde::Serialize;

use crate::experiment::checkpoint::{TrialKey, for_each_finished, read_trial};
use crate::experiment::config::hex;
use crate::experiment::jobs::jobs;
use crate::experiment::sittings::Sitting;
use crate::experiment::summary::{Means, SpaceSummary, summarize, summary_csv, trial_windows};
use crate::experiment::svg::curves::curves_svg;
use crate::experiment::{ExperimentConfig, Job};
use crate::files::{AtomicFile, write_atomic};

pub const CONFIG: &str = "config.toml";
pub const EPISODES: &str = "episodes.csv";
pub const SUMMARY: &str = "summary.csv";
pub const CURVES: &str = "curves.svg";
pub const LOADINGS: &str = "loadings.svg";
pub const RUN_INFO: &str = "run.json";
/// The outputs made from the trials.
pub const DERIVED: [&str; 3] = [EPISODES, SUMMARY, CURVES];

/// The columns of `episodes.csv`: the space, the trial, then `EpisodeRecord`'s.
pub const EPISODES_HEADER: &str =
    "k,trial,episode,reward,win,distance,kills,coins,ticks,states,dims";

/// Write the outputs made from the trials into `dir`, reading each job's trial from
/// `trial_file(job)`.
pub fn write_outputs(
    dir: &Path,
    config: &ExperimentConfig,
    trial_file: impl Fn(&Job) -> PathBuf,
) -> Result<()> {
    let key = TrialKey::of(config);
    let e = &config.experiment;
    let all = jobs(config);
    let mut episodes = AtomicFile::create(&dir.join(EPISODES))?;
    episodes.write(EPISODES_HEADER.as_bytes())?;
    episodes.write(b"\n")?;
    let mut summaries = Vec::with_capacity(e.spaces.len());
    let mut row = String::new();
    for &space in &e.spaces {
        let mut windows = Vec::with_capacity(e.trials as usize);
        for job in all.iter().filter(|j| j.space == space) {
            let records = read_trial(&trial_file(job), key, job)?;
            for r in &records {
                row.clear();
                let _ = write!(row, "{},{},", job.space, job.trial);
                r.write_csv(&mut row);
                row.push('\n');
                episodes.write(row.as_bytes())?;
            }
            windows.push(trial_windows(&records, e.window));
        }
        summaries.push(summarize(space, &windows, e.window, e.episodes));
    }
    episodes.commit()?;
    write_atomic(&dir.join(SUMMARY), summary_csv(&summaries).as_bytes())?;
    write_atomic(
        &dir.join(CURVES),
        curves_svg(&summaries, e.episodes).as_bytes(),
    )?;
    Ok(())
}

/// The learning curves (as `curves.svg` draws them) of the trials finished so far in
/// `dir`, for a run under way: each space over the trials it has; `None` if it has none.
pub fn curves_so_far(dir: &Path, config: &ExperimentConfig) -> Result<Option<String>> {
    let summaries = summaries_so_far(dir, config)?;
    let episodes = config.experiment.episodes;
    Ok((!summaries.is_empty()).then(|| curves_svg(&summaries, episodes)))
}

/// The curves of [`curves_so_far`], as numbers: the spaces with a finished trial.
pub fn summaries_so_far(dir: &Path, config: &ExperimentConfig) -> Result<Vec<SpaceSummary>> {
    let e = &config.experiment;
    let mut windows: Vec<Vec<Vec<Means>>> = vec![Vec::new(); e.spaces.len()];
    for_each_finished(dir, config, |job, records| {
        if let Some(i) = e.spaces.iter().position(|&s| s == job.space) {
            windows[i].push(trial_windows(&records, e.window));
        }
    })?;
    Ok(e.spaces
        .iter()
        .zip(&windows)
        .filter(|(_, w)| !w.is_empty())
        .map(|(&space, w)| summarize(space, w, e.window, e.episodes))
        .collect())
}

/// `run.json`: what made the folder's outputs, and how long it took. The one output that
/// differs between runs of the same configuration.
#[derive(Clone, Debug, Serialize)]
pub struct RunReport {
    /// `experiment` or `experiment merge`.
    pub command: &'static str,
    pub mario_pca_version: &'static str,
    pub config_hash: String,
    pub trial_hash: String,
    /// Trials in the whole experiment.
    pub trials_total: usize,
    /// Trials this command played (for a merge, copied).
    pub trials_this_time: usize,
    /// Trials in the folder now.
    pub trials_in_folder: usize,
    /// Whether the folder holds every trial, and so the outputs.
    pub complete: bool,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub shard: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub threads: Option<usize>,
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub merged_from: Vec<PathBuf>,
    /// This command's wall time.
    pub wall_seconds: f64,
    /// Every sitting that played the folder's trials, this one last; their wall times
    /// added up.
    pub history: Vec<Sitting>,
    pub total_wall_seconds: f64,
}

impl RunReport {
    /// The fields every command fills in the same way.
    pub fn new(command: &'static str, config: &ExperimentConfig) -> RunReport {
        RunReport {
            command,
            mario_pca_version: env!("CARGO_PKG_VERSION"),
            config_hash: hex(config.hash()),
            trial_hash: hex(config.trial_hash()),
            trials_total: jobs(config).len(),
            trials_this_time: 0,
            trials_in_folder: 0,
            complete: false,
            shard: None,
            threads: None,
            merged_from: Vec::new(),
            wall_seconds: 0.0,
            history: Vec::new(),
            total_wall_seconds: 0.0,
        }
    }

    pub fn write(&self, dir: &Path) -> Result<()> {
        let mut report = self.clone();
        report.total_wall_seconds = report.history.iter().map(|s| s.wall_seconds).sum();
        let mut json = serde_json::to_string_pretty(&report).context("encoding run.json")?;
        json.push('\n');
        Ok(write_atomic(&dir.join(RUN_INFO), json.as_bytes())?)
    }
}
