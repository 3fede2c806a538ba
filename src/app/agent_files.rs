//! The saved agents in `saves/agents/`, read on a background thread: the folder's list
//! first, then what each file holds (a file that does not load keeps its error).

use std::path::{Path, PathBuf};
use std::time::SystemTime;

use super::background::Background;
use super::choice::files_in;
use super::demo_file::utc_stamp;
use crate::learn::agent::Agent;

/// What the list shows of a saved agent.
#[derive(Clone, Debug, PartialEq)]
pub struct AgentSummary {
    /// `"full"` or k.
    pub space: String,
    pub episodes: usize,
    /// Mean reward of its last 100 training episodes.
    pub mean_reward: f64,
    pub wins: u32,
}

impl AgentSummary {
    pub fn of(agent: &Agent) -> AgentSummary {
        AgentSummary {
            space: agent.space().label(),
            episodes: agent.episodes(),
            mean_reward: agent.recent_mean(100),
            wins: agent.wins,
        }
    }
}

/// A file of the folder.
#[derive(Clone, Debug)]
pub struct AgentFile {
    pub path: PathBuf,
    pub modified: Option<SystemTime>,
    /// `None` while it is read.
    pub summary: Option<Result<AgentSummary, String>>,
}

impl AgentFile {
    pub fn name(&self) -> String {
        self.path
            .file_name()
            .map_or_else(String::new, |n| n.to_string_lossy().into_owned())
    }
}

/// What the scan sends: the files, then each one's contents.
enum Found {
    Files(Vec<(PathBuf, Option<SystemTime>)>),
    Read(usize, Result<AgentSummary, String>),
}

/// A folder's agents, filling in as they are read.
pub struct AgentFiles {
    pub files: Vec<AgentFile>,
    /// Until the folder has been listed.
    pub listed: bool,
    scan: Background<Found>,
}

impl AgentFiles {
    /// Start reading `dir`.
    pub fn scan(dir: &Path) -> AgentFiles {
        let dir = dir.to_path_buf();
        let scan = Background::stream(move |tx| {
            let files: Vec<(PathBuf, Option<SystemTime>)> = files_in(&dir, "agent")
                .into_iter()
                .map(|p| {
                    let modified = std::fs::metadata(&p).and_then(|m| m.modified()).ok();
                    (p, modified)
                })
                .collect();
            let paths: Vec<PathBuf> = files.iter().map(|(p, _)| p.clone()).collect();
            if tx.send(Found::Files(files)).is_err() {
                return;
            }
            for (i, path) in paths.iter().enumerate() {
                let read = Agent::load(path)
                    .map(|a| AgentSummary::of(&a))
                    .map_err(|e| e.to_string());
                if tx.send(Found::Read(i, read)).is_err() {
                    return;
                }
            }
        });
        AgentFiles {
            files: Vec::new(),
            listed: false,
            scan,
        }
    }

    /// Take what the scan has found since the last call.
    pub fn update(&mut self) {
        for found in self.scan.arrived() {
            match found {
                Found::Files(files) => {
                    self.listed = true;
                    self.files = files
                        .into_iter()
                        .map(|(path, modified)| AgentFile {
                            path,
                            modified,
                            summary: None,
                        })
                        .collect();
                }
                Found::Read(i, summary) => self.files[i].summary = Some(summary),
            }
        }
    }

    /// Whether files are still being read.
    pub fn busy(&self) -> bool {
        !self.listed || self.files.iter().any(|f| f.summary.is_none())
    }
}

/// `2026-12-14 19:30` (UTC).
pub fn date(at: SystemTime) -> String {
    let s = utc_stamp(at);
    format!(
        "{}-{}-{} {}:{}",
        &s[0..4],
        &s[4..6],
        &s[6..8],
        &s[9..11],
        &s[11..13]
    )
}
