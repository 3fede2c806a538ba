//! The checkpoint: one small CSV per finished trial in `DIR/trials/`, written atomically
//! the moment the trial ends. A rerun skips the trials whose file is there, so after an
//! interruption of any kind the same command carries on where it stopped.
//!
//! A trial file starts with a line naming what it belongs to:
//! `# mario-pca-trial v2 rules=… settings=… inputs=… episodes=… k=… trial=… seed=…`
//! (the parts of the configuration's [`TrialIdentity`]), then `EpisodeRecord::CSV_HEADER`
//! and one row per episode.

use std::fs;
use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};

use crate::experiment::config::{TrialIdentity, hex};
use crate::experiment::jobs::{jobs, trial_seed};
use crate::experiment::outputs::{CONFIG, DERIVED};
use crate::experiment::{EpisodeRecord, ExperimentConfig, Job, Space};
use crate::files::{AtomicFile, write_atomic};

const TRIALS: &str = "trials";
const MAGIC_WORD: &str = "# mario-pca-trial";
const MAGIC: &str = "# mario-pca-trial v2";

/// What a trial file must match to be one of a run's trials.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub struct TrialKey {
    pub identity: TrialIdentity,
    pub episodes: u32,
}

impl TrialKey {
    pub fn of(config: &ExperimentConfig) -> TrialKey {
        TrialKey {
            identity: config.identity(),
            episodes: config.experiment.episodes,
        }
    }

    /// What differs between a folder's trials (`self`) and those of `run`, one phrase
    /// each; `config` is the run's, to name its input files.
    fn changes(&self, run: &TrialKey, config: &ExperimentConfig) -> Vec<String> {
        let (was, now) = (self.identity, run.identity);
        let mut out = Vec::new();
        if was.rules != now.rules {
            out.push(format!(
                "the rules that decide results (engine, reward, learner) changed: rules \
                 version {} there, {} in this program",
                was.rules, now.rules
            ));
        }
        if was.settings != now.settings {
            out.push("the master seed or the [episode], [learner] or [pca] settings differ".into());
        }
        if was.inputs != now.inputs {
            let files: Vec<String> = config
                .input_files()
                .iter()
                .map(|p| p.display().to_string())
                .collect();
            out.push(match files.as_slice() {
                [] => "the trials there were run on input files; this run names none".into(),
                _ => format!(
                    "the contents of the input files changed (or which files): {}",
                    files.join(", ")
                ),
            });
        }
        if self.episodes != run.episodes {
            out.push(format!(
                "{} episodes a trial there, {} in this run",
                self.episodes, run.episodes
            ));
        }
        out
    }
}

/// Where a job's trial file lives in the results folder `dir`.
pub fn trial_path(dir: &Path, job: &Job) -> PathBuf {
    dir.join(TRIALS)
        .join(format!("k{}-t{:05}.csv", job.space, job.trial))
}

/// Save a finished trial, unless another process (a shard sharing the folder) has saved
/// it already: whether this one did.
pub fn write_trial(
    dir: &Path,
    key: TrialKey,
    job: &Job,
    records: &[EpisodeRecord],
) -> Result<bool> {
    let mut text = String::with_capacity(64 * (records.len() + 2));
    text.push_str(&header_line(key, job));
    text.push('\n');
    text.push_str(EpisodeRecord::CSV_HEADER);
    text.push('\n');
    for r in records {
        r.write_csv(&mut text);
        text.push('\n');
    }
    let mut file = AtomicFile::create(&trial_path(dir, job))?;
    file.write(text.as_bytes())?;
    Ok(file.commit_new()?)
}

fn header_line(key: TrialKey, job: &Job) -> String {
    let id = key.identity;
    format!(
        "{MAGIC} rules={} settings={} inputs={} episodes={} k={} trial={} seed={}",
        id.rules,
        hex(id.settings),
        hex(id.inputs),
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
    let hash = |text: &str| u64::from_str_radix(text, 16).ok();
    let identity = TrialIdentity {
        rules: field("rules")?.parse().ok()?,
        settings: hash(field("settings")?)?,
        inputs: hash(field("inputs")?)?,
    };
    let episodes = field("episodes")?.parse().ok()?;
    let space: Space = field("k")?.parse().ok()?;
    let trial = field("trial")?.parse().ok()?;
    let seed = field("seed")?.parse().ok()?;
    Some(Header {
        key: TrialKey { identity, episodes },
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

/// The rules version the trials in `dir` were played under, from the first trial file
/// found; `None` if it holds none.
pub fn recorded_rules(dir: &Path) -> Option<u32> {
    let entries = fs::read_dir(dir.join(TRIALS)).ok()?;
    let mut names: Vec<_> = entries.filter_map(|e| e.ok()).map(|e| e.path()).collect();
    names.sort();
    names.iter().find_map(|path| {
        let text = fs::read_to_string(path).ok()?;
        Some(parse_header(text.lines().next()?)?.key.identity.rules)
    })
}

/// Call `each` with every finished trial of `config`'s run in `dir` (so also of a run
/// under way), in job order, one trial in memory at a time.
pub fn for_each_finished(
    dir: &Path,
    config: &ExperimentConfig,
    each: impl FnMut(&Job, Vec<EpisodeRecord>),
) -> Result<()> {
    for_each_finished_under(dir, config, crate::RULES_VERSION, each)
}

/// [`for_each_finished`] for trials played under the rules version `rules`, which may
/// be another build's: results are read to be compared, never resumed.
pub fn for_each_finished_under(
    dir: &Path,
    config: &ExperimentConfig,
    rules: u32,
    mut each: impl FnMut(&Job, Vec<EpisodeRecord>),
) -> Result<()> {
    let mut key = TrialKey::of(config);
    key.identity.rules = rules;
    for job in jobs(config) {
        let path = trial_path(dir, &job);
        if path.exists() {
            each(&job, read_trial(&path, key, &job)?);
        }
    }
    Ok(())
}

/// Make `dir` a results folder of `config`, or check that it is one: every trial file in
/// it must be of the same trials (same trial hash and episodes). Writes `config.toml`;
/// if the folder's outputs were of another configuration (e.g. fewer trials), removes
/// them, since they no longer describe it.
pub fn prepare_folder(dir: &Path, config: &ExperimentConfig) -> Result<()> {
    let trials = dir.join(TRIALS);
    fs::create_dir_all(&trials).with_context(|| trials.display().to_string())?;
    check_trials(dir, config)?;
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

/// Check the first line of every trial file in `dir` against `config`'s trials; the
/// error says what changed.
pub fn check_trials(dir: &Path, config: &ExperimentConfig) -> Result<()> {
    let key = TrialKey::of(config);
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
        let first = first.trim_end();
        let Some(h) = parse_header(first) else {
            if first.starts_with(MAGIC_WORD) {
                bail!(
                    "{}: a trial file of an older mario-pca ({}); its results may not be \
                     this program's: choose another --out, or delete {} to rerun",
                    path.display(),
                    first.split_whitespace().nth(2).unwrap_or("?"),
                    trials.display()
                );
            }
            bail!("{}: not a mario-pca trial file", path.display());
        };
        if h.key != key {
            bail!(
                "{} holds results of another configuration ({}): {}. Choose another \
                 --out, or run it with the configuration in {} and the same input files",
                dir.display(),
                path.display(),
                h.key.changes(&key, config).join("; "),
                dir.join(CONFIG).display()
            );
        }
        let named_right = trial_path(dir, &h.job) == path;
        if !named_right || h.job.seed != trial_seed(config.trial_hash(), h.job.trial) {
            bail!("{}: not the trial file its name says", path.display());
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
