//! `run.json`'s history: one sitting per command that played trials into the folder —
//! when it started, for how long, how many trials, on what machine — rewritten as each of
//! its trials ends, so a run cut short (or resumed over several days, or sharded over
//! several machines and merged) still says what it took.

use std::path::Path;
use std::time::{SystemTime, UNIX_EPOCH};

use serde::{Deserialize, Serialize};

use crate::experiment::outputs::RUN_INFO;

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

impl Sitting {
    pub fn begin(threads: usize, shard: Option<String>) -> Sitting {
        let started = SystemTime::now()
            .duration_since(UNIX_EPOCH)
            .map_or(0, |d| d.as_secs());
        Sitting {
            started,
            wall_seconds: 0.0,
            trials: 0,
            threads,
            shard,
            machine: machine(),
        }
    }
}

/// What `dir`'s `run.json` says of the folder's sittings (nothing if it has no run.json,
/// or one that cannot be read).
#[derive(Debug, Default, Deserialize)]
pub struct Recorded {
    #[serde(default)]
    pub history: Vec<Sitting>,
    /// Trials in the folder when it was last written.
    #[serde(default)]
    pub trials_in_folder: usize,
}

pub fn recorded(dir: &Path) -> Recorded {
    std::fs::read(dir.join(RUN_INFO))
        .ok()
        .and_then(|bytes| serde_json::from_slice(&bytes).ok())
        .unwrap_or_default()
}

/// The sittings `dir`'s `run.json` lists.
pub fn history(dir: &Path) -> Vec<Sitting> {
    recorded(dir).history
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
