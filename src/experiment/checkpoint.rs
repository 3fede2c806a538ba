//! The checkpoint: one small CSV per finished trial in `DIR/trials/`, written atomically
//! the moment the trial ends. A rerun skips the trials whose file is there, so after an
//! interruption of any kind the same command carries on where it stopped.
//!
//! A trial file starts with a line naming what it belongs to:
//! `# mario-pca-trial v1 trial_hash=… episodes=… k=… trial=… seed=…`, then
//! `EpisodeRecord::CSV_HEADER` and one row per episode.

use std::fs;
use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};

use crate::experiment::config::hex;
use crate::experiment::jobs::trial_seed;
use crate::experiment::outputs::{CONFIG, DERIVED};
use crate::experiment::{EpisodeRecord, ExperimentConfig, Job, Space};
use crate::files::write_atomic;

const TRIALS: &str = "trials";
const MAGIC: &str = "# mario-pca-trial v1";

/// What a trial file must match to be one of a run's trials.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub struct TrialKey {
    pub trial_hash: u64,
    pub episodes: u32,
}

impl TrialKey {
    pub fn of(config: &ExperimentConfig) -> TrialKey {
        TrialKey {
            trial_hash: config.trial_hash(),
            episodes: config.experiment.episodes,
        }
    }
}

/// Where a job's trial file lives in the results folder `dir`.
pub fn trial_path(dir: &Path, job: &Job) -> PathBuf {
    dir.join(TRIALS)
        .join(format!("k{}-t{:05}.csv", job.space, job.trial))
}

/// Save a finished trial.
pub fn write_trial(dir: &Path, key: TrialKey, job: &Job, records: &[EpisodeRecord]) -> Result<()> {
    let mut text = String::with_capacity(64 * (records.len() + 2));
    text.push_str(&header_line(key, job));
    text.push('\n');
    text.push_str(EpisodeRecord::CSV_HEADER);
    text.push('\n');
    for r in records {
        r.write_csv(&mut text);
        text.push('\n');
    }
    Ok(write_atomic(&trial_path(dir, job), text.as_bytes())?)
}

fn header_line(key: TrialKey, job: &Job) -> String {
    format!(
        "{MAGIC} trial_hash={} episodes={} k={} trial={} seed={}",
        hex(key.trial_hash),
        key.episodes,
        job.space,
        job.trial,
        job.seed
    )
}

/// What a trial file's first line says.
struct Header {
    key: TrialKey,
    job: Job,
}

fn parse_header(line: &str) -> Option<Header> {
    let mut fields = line.strip_prefix(MAGIC)?.split_whitespace();
    let mut field = |name: &str| fields.next()?.strip_prefix(name)?.strip_prefix('=');
    let trial_hash = u64::from_str_radix(field("trial_hash")?, 16).ok()?;
    let episodes = field("episodes")?.parse().ok()?;
    let space: Space = field("k")?.parse().ok()?;
    let trial = field("trial")?.parse().ok()?;
    let seed = field("seed")?.parse().ok()?;
    Some(Header {
        key: TrialKey {
            trial_hash,
            episodes,
        },
        job: Job { space, trial, seed },
    })
}

/// Read a job's trial file whole, checking that it is that job's, of that run, complete.
pub fn read_trial(path: &Path, key: TrialKey, job: &Job) -> Result<Vec<EpisodeRecord>> {
    let text = fs::read_to_string(path).with_context(|| path.display().to_string())?;
    let mut lines = text.lines();
    let header = lines.next().and_then(parse_header);
    match header {
        Some(h) if h.key == key && h.job == *job => {}
        _ => bail!(
            "{}: not trial {} of k {} of this run; delete it to rerun that trial",
            path.display(),
            job.trial,
            job.space
        ),
    }
    if lines.next() != Some(EpisodeRecord::CSV_HEADER) {
        bail!(
            "{}:2: expected `{}`",
            path.display(),
            EpisodeRecord::CSV_HEADER
        );
    }
    let mut records = Vec::with_capacity(key.episodes as usize);
    for (i, line) in lines.enumerate() {
        let r = EpisodeRecord::parse_csv(line)
            .map_err(|e| anyhow::anyhow!("{}:{}: {e}", path.display(), i + 3))?;
        if r.episode as usize != i {
            bail!("{}:{}: expected episode {i}", path.display(), i + 3);
        }
        records.push(r);
    }
    if records.len() != key.episodes as usize {
        bail!(
            "{}: holds {} episodes, not {}; delete it to rerun that trial",
            path.display(),
            records.len(),
            key.episodes
        );
    }
    Ok(records)
}

/// Make `dir` a results folder of `config`, or check that it is one: every trial file in
/// it must be of the same trials (same trial hash and episodes). Writes `config.toml`;
/// if the folder's outputs were of another configuration (e.g. fewer trials), removes
/// them, since they no longer describe it.
pub fn prepare_folder(dir: &Path, config: &ExperimentConfig) -> Result<()> {
    let trials = dir.join(TRIALS);
    fs::create_dir_all(&trials).with_context(|| trials.display().to_string())?;
    check_trials(dir, TrialKey::of(config))?;
    let text = config.to_toml();
    let config_path = dir.join(CONFIG);
    if fs::read_to_string(&config_path).ok().as_deref() != Some(text.as_str()) {
        for name in DERIVED {
            match fs::remove_file(dir.join(name)) {
                Err(e) if e.kind() != std::io::ErrorKind::NotFound => {
                    return Err(e).context(dir.join(name).display().to_string());
                }
                _ => {}
            }
        }
        write_atomic(&config_path, text.as_bytes())?;
    }
    Ok(())
}

/// Check the first line of every trial file in `dir` against `key`.
pub fn check_trials(dir: &Path, key: TrialKey) -> Result<()> {
    let trials = dir.join(TRIALS);
    let entries = match fs::read_dir(&trials) {
        Ok(entries) => entries,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(()),
        Err(e) => return Err(e).context(trials.display().to_string()),
    };
    for entry in entries {
        let path = entry.with_context(|| trials.display().to_string())?.path();
        // Skip what is not a trial file, e.g. a temporary file left by a killed write.
        if path.extension().is_none_or(|e| e != "csv") {
            continue;
        }
        let mut first = String::new();
        BufReader::new(fs::File::open(&path).with_context(|| path.display().to_string())?)
            .read_line(&mut first)
            .with_context(|| path.display().to_string())?;
        let Some(h) = parse_header(first.trim_end()) else {
            bail!("{}: not a mario-pca trial file", path.display());
        };
        let named_right = trial_path(dir, &h.job) == path;
        if h.key != key || !named_right || h.job.seed != trial_seed(key.trial_hash, h.job.trial) {
            bail!(
                "{} holds results of another configuration ({}: trial hash {}, {} episodes; \
                 this run: trial hash {}, {} episodes). Choose another --out, or run it with \
                 the configuration in {}",
                dir.display(),
                path.display(),
                hex(h.key.trial_hash),
                h.key.episodes,
                hex(key.trial_hash),
                key.episodes,
                dir.join(CONFIG).display()
            );
        }
    }
    Ok(())
}

/// The configuration a results folder was made with.
pub fn folder_config(dir: &Path) -> Result<ExperimentConfig> {
    let path = dir.join(CONFIG);
    if !path.exists() {
        bail!(
            "{}: not a results folder (it has no {CONFIG})",
            dir.display()
        );
    }
    Ok(ExperimentConfig::load(&path)?)
}
