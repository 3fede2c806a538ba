//! `run.json`'s history: one sitting per command that played trials into the folder —
//! when it started, for how long, how many trials, on what machine — so a run cut short
//! (or resumed over several days, or sharded over several machines and merged) still says
//! what it took.
//!
//! Each sitting keeps its own record, `sittings/STARTED-HOST-PID-N.json`, which only it
//! writes: as each of its trials ends, and when a signal ends it. The history is those
//! records joined on read, so shards running at once into one folder never overwrite
//! each other's sittings; `run.json` is rebuilt from them. A sitting that played no trial
//! leaves no record.

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU32, Ordering};
use std::time::{Instant, SystemTime, UNIX_EPOCH};

use anyhow::{Context, Result};
use serde::{Deserialize, Serialize};

use crate::experiment::outputs::{RUN_INFO, RunReport};
use crate::files::write_atomic;

/// The folder of a results folder's sitting records.
pub const SITTINGS: &str = "sittings";

/// One command's part of a run.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Sitting {
    /// Seconds since 1970 (UTC) when it started.
    pub started: u64,
    pub wall_seconds: f64,
    /// Trials it finished.
    pub trials: usize,
    pub threads: usize,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub shard: Option<String>,
    /// The processor and how many cores the machine offered.
    pub machine: String,
}

/// A record of the folder: its file name in `sittings/`, and the sitting.
pub type Record = (String, Sitting);

/// The sitting under way in this process, and where its record goes.
pub struct Current {
    sitting: Sitting,
    path: PathBuf,
    clock: Instant,
}

impl Current {
    /// Start a sitting in the results folder `dir`. A folder from before sitting records
    /// has its `run.json` history turned into records first, so that it is kept.
    pub fn begin(dir: &Path, threads: usize, shard: Option<String>) -> Result<Current> {
        if !dir.join(SITTINGS).exists() {
            keep(dir, &records(dir))?;
        }
        let now = SystemTime::now()
            .duration_since(UNIX_EPOCH)
            .unwrap_or_default();
        // Unique: one process may begin several sittings in a second (a sweep, a test).
        static BEGUN: AtomicU32 = AtomicU32::new(0);
        let name = format!(
            "{}-{}-{}-{:06}.json",
            now.as_secs(),
            host(),
            std::process::id(),
            BEGUN.fetch_add(1, Ordering::Relaxed)
        );
        Ok(Current {
            sitting: Sitting {
                started: now.as_secs(),
                wall_seconds: 0.0,
                trials: 0,
                threads,
                shard,
                machine: machine(),
            },
            path: dir.join(SITTINGS).join(name),
            clock: Instant::now(),
        })
    }

    /// Record that the sitting has played `trials` trials so far, with its wall time up to
    /// now. Nothing is written before its first trial.
    pub fn record(&mut self, trials: usize) -> Result<()> {
        self.sitting.trials = trials;
        self.sitting.wall_seconds = self.clock.elapsed().as_secs_f64();
        if trials == 0 {
            return Ok(());
        }
        Ok(write_atomic(&self.path, &encode(&self.sitting)?)?)
    }

    pub fn wall_seconds(&self) -> f64 {
        self.clock.elapsed().as_secs_f64()
    }
}

fn encode(sitting: &Sitting) -> Result<Vec<u8>> {
    let mut json = serde_json::to_vec_pretty(sitting).context("encoding a sitting")?;
    json.push(b'\n');
    Ok(json)
}

/// The sittings that played `dir`'s trials, oldest first: its records, or for a folder
/// from before them, what its `run.json` lists. Unreadable records are left out.
pub fn records(dir: &Path) -> Vec<Record> {
    let mut out: Vec<Record> = match std::fs::read_dir(dir.join(SITTINGS)) {
        Ok(entries) => entries
            .filter_map(|e| {
                let path = e.ok()?.path();
                let name = path.file_name()?.to_str()?.to_string();
                // Not a record: e.g. a temporary file left by a killed write.
                if !name.ends_with(".json") {
                    return None;
                }
                let bytes = std::fs::read(&path).ok()?;
                Some((name, serde_json::from_slice(&bytes).ok()?))
            })
            .collect(),
        Err(_) => recorded(dir)
            .history
            .into_iter()
            .enumerate()
            .map(|(i, s)| (format!("{}-earlier-{i:06}.json", s.started), s))
            .collect(),
    };
    out.retain(|(_, s)| s.trials > 0);
    out.sort_by(|(a, x), (b, y)| (x.started, a).cmp(&(y.started, b)));
    out
}

/// The sittings of [`records`].
pub fn history(dir: &Path) -> Vec<Sitting> {
    records(dir).into_iter().map(|(_, s)| s).collect()
}

/// Put `records` (another folder's, for a merge) among `dir`'s, leaving those it has.
pub fn keep(dir: &Path, records: &[Record]) -> Result<()> {
    let folder = dir.join(SITTINGS);
    std::fs::create_dir_all(&folder).with_context(|| folder.display().to_string())?;
    for (name, sitting) in records {
        let path = folder.join(name);
        if !path.exists() {
            write_atomic(&path, &encode(sitting)?)?;
        }
    }
    Ok(())
}

/// Write `report` as `dir`'s `run.json`, its history the folder's records as they stand.
///
/// Shards running at once into one folder each rewrite it. Reading the records again
/// after writing, and writing again when one changed meanwhile, leaves in `run.json` of
/// the last writer every sitting's latest record (a later change is followed by its
/// writer's own `run.json`).
pub fn write_report(dir: &Path, report: &mut RunReport) -> Result<()> {
    report.history = history(dir);
    for _ in 0..8 {
        report.write(dir)?;
        let now = history(dir);
        if now == report.history {
            break;
        }
        report.history = now;
    }
    Ok(())
}

/// What `dir`'s `run.json` says of the folder (nothing if it has no run.json, or one that
/// cannot be read).
#[derive(Debug, Default, Deserialize)]
pub struct Recorded {
    #[serde(default)]
    pub history: Vec<Sitting>,
    /// Trials in the folder when it was last written.
    #[serde(default)]
    pub trials_in_folder: usize,
}

/// `dir`'s `run.json`, its history joined from the records (see [`history`]).
pub fn recorded(dir: &Path) -> Recorded {
    let written: Recorded = std::fs::read(dir.join(RUN_INFO))
        .ok()
        .and_then(|bytes| serde_json::from_slice(&bytes).ok())
        .unwrap_or_default();
    if dir.join(SITTINGS).exists() {
        Recorded {
            history: history(dir),
            ..written
        }
    } else {
        written
    }
}

/// The machine's name, as a file name may hold it.
fn host() -> String {
    let mut buf = [0u8; 256];
    // SAFETY: the buffer is valid for its length; gethostname writes at most that much.
    let ok = unsafe { libc::gethostname(buf.as_mut_ptr().cast(), buf.len()) } == 0;
    let len = buf.iter().position(|&b| b == 0).unwrap_or(buf.len());
    let name: String = String::from_utf8_lossy(&buf[..if ok { len } else { 0 }])
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '.' || c == '-' {
                c
            } else {
                '_'
            }
        })
        .collect();
    if name.is_empty() { "host".into() } else { name }
}

/// E.g. `Intel(R) Xeon(R) Processor @ 2.60GHz, 2 cores`.
fn machine() -> String {
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let model = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|text| {
            text.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split_once(':'))
                .map(|(_, m)| m.trim().to_string())
        })
        .unwrap_or_else(|| std::env::consts::ARCH.to_string());
    format!("{model}, {cores} cores")
}
