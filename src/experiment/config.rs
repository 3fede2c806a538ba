//! The experiment's configuration: a TOML file with the sections `[experiment]`,
//! `[episode]` (with `[episode.reward]`), `[learner]` and `[pca]`. Every key has a default
//! (the paper's setup), so an empty file is the paper's experiment.

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::experiment::Space;
use crate::experiment::validation;
pub use crate::experiment::validation::Problem;
use crate::files::content_hash;
use crate::learn::discretize::Discretization;
use crate::learn::env::EpisodeConfig;
use crate::learn::iterative::Schedule;
use crate::learn::pca::{Projection, Scaling};
use crate::learn::qlambda::{QLambdaParams, TraceKind};
use crate::learn::setup::{DemoChoice, DemoSource};

/// The whole configuration.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ExperimentConfig {
    pub experiment: ExperimentSection,
    pub episode: EpisodeConfig,
    pub learner: LearnerConfig,
    pub pca: PcaConfig,
}

/// `[experiment]`: what to run.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ExperimentSection {
    /// The master seed; every trial's seed derives from it (see `jobs::trial_seed`).
    pub seed: u64,
    /// Trials per state space.
    pub trials: u32,
    /// Episodes per trial.
    pub episodes: u32,
    /// The state spaces, in the order of the outputs; `k` in the file.
    #[serde(rename = "k")]
    pub spaces: Vec<Space>,
    /// Episodes per summary window. 100 gives 50 points per curve over the paper's 5000
    /// episodes, each the mean of 100 episodes × 100 trials, which smooths out the
    /// level-to-level noise while still showing the first few hundred episodes' rise.
    pub window: u32,
}

impl Default for ExperimentSection {
    fn default() -> Self {
        ExperimentSection {
            seed: 2015,
            trials: 100,
            episodes: 5000,
            spaces: Space::paper(),
            window: 100,
        }
    }
}

/// `[learner]`: tabular Watkins Q(λ) with ε-greedy exploration; the paper's values.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct LearnerConfig {
    /// Step size α, in (0, 1]. With tile coding each of the `tilings` tiles moves by
    /// α / tilings, so that their sum moves by α.
    pub alpha: f64,
    /// Discount γ, in [0, 1].
    pub gamma: f64,
    /// Trace decay λ, in [0, 1]; traces decay by γλ per step and are cut to zero after an
    /// exploratory action (Watkins).
    pub lambda: f64,
    /// Probability ε of a uniformly random action, in [0, 1].
    pub epsilon: f64,
    /// What a visit does to its trace: `accumulating` (e ← e + 1) or `replacing` (e ← 1).
    pub traces: TraceKind,
    /// Traces below this are dropped, in [0, 1).
    pub trace_cutoff: f64,
    /// `fixed`: learn in the k components from the start; `iterative`: start in one and
    /// add one at a time up to k, the lower tables frozen (the paper's future work).
    pub schedule: Schedule,
    /// How a projected (or identity's scaled) state becomes table entries (the full
    /// state keys on its 9 integers as they are).
    pub discretization: Discretization,
}

/// The learner's own defaults (`QLambdaParams::default()`, the paper's), the authors'
/// discretization and the fixed schedule.
impl Default for LearnerConfig {
    fn default() -> Self {
        let p = QLambdaParams::default();
        LearnerConfig {
            alpha: p.alpha,
            gamma: p.gamma,
            lambda: p.lambda,
            epsilon: p.epsilon,
            traces: p.traces,
            trace_cutoff: p.cutoff,
            schedule: Schedule::Fixed,
            discretization: Discretization::AUTHORS,
        }
    }
}

impl LearnerConfig {
    /// The learner's parameters this section sets: the one conversion from the
    /// configuration to the learner.
    pub fn params(&self) -> QLambdaParams {
        QLambdaParams {
            alpha: self.alpha,
            gamma: self.gamma,
            lambda: self.lambda,
            epsilon: self.epsilon,
            traces: self.traces,
            cutoff: self.trace_cutoff,
        }
    }
}

/// `[pca]`: how the basis is fitted, and on which demonstrations.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PcaConfig {
    /// `pca`: the principal components; `random`: as many random orthonormal directions
    /// (a control: does it matter that PCA picks the directions?).
    pub projection: Projection,
    /// How each variable is scaled before the eigendecomposition.
    pub scaling: Scaling,
    /// Who played the demonstrations: a built-in player, `files` or `agent`.
    pub source: DemoSource,
    /// Episodes a built-in player or the agent plays, or the first this many of the
    /// files; 0 for the default (30 played, all of the files).
    pub episodes: u32,
    /// Fit on the first this many states of those episodes only; 0 for all.
    pub states: u32,
    /// Demonstration files to fit on with `source = "files"` (paths from the working
    /// folder).
    pub demos: Vec<PathBuf>,
    /// The saved agent whose greedy play is the demonstration, with `source = "agent"`
    /// (a path from the working folder). Absent, it is not written at all, so the
    /// hashes of configurations without one are those they had before it existed.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub agent: Option<PathBuf>,
}

impl PcaConfig {
    /// Fit on these files, or on the default set when there are none.
    pub fn with_files(scaling: Scaling, demos: Vec<PathBuf>) -> PcaConfig {
        PcaConfig {
            scaling,
            source: if demos.is_empty() {
                DemoSource::Expert
            } else {
                DemoSource::Files
            },
            demos,
            ..PcaConfig::default()
        }
    }

    /// The demonstrations this section chooses.
    pub fn demo_choice(&self) -> DemoChoice<'_> {
        DemoChoice {
            source: self.source,
            files: &self.demos,
            agent: self.agent.as_deref(),
            episodes: self.episodes as usize,
            states: self.states as usize,
        }
    }
}

/// A configuration that cannot be used; every message names where it came from.
#[derive(Debug, thiserror::Error)]
pub enum ConfigError {
    // The messages include the underlying error's, so it is not also a `source`.
    #[error("{path}: {error}")]
    Read {
        path: PathBuf,
        error: std::io::Error,
    },
    /// toml's message already gives the line and column and shows the line.
    #[error("{origin}: {}", error.to_string().trim_end())]
    Parse {
        origin: String,
        error: toml::de::Error,
    },
    #[error("{}", validation::describe(origin, problems))]
    Invalid {
        origin: String,
        problems: Vec<Problem>,
    },
}

impl ExperimentConfig {
    /// Read, parse and check a configuration file.
    pub fn load(path: &Path) -> Result<ExperimentConfig, ConfigError> {
        let text = std::fs::read_to_string(path).map_err(|error| ConfigError::Read {
            path: path.to_path_buf(),
            error,
        })?;
        ExperimentConfig::from_toml(&text, &path.display().to_string())
    }

    /// Parse and check a configuration; `origin` names it in messages. A value out of
    /// range is reported with its line.
    pub fn from_toml(text: &str, origin: &str) -> Result<ExperimentConfig, ConfigError> {
        let parsed = toml::from_str(text);
        ExperimentConfig::checked(parsed, origin, |problems| {
            validation::locate(problems, text)
        })
    }

    /// A configuration from TOML already parsed (a sweep's variant), checked; problems
    /// are located by `locate` when it can.
    pub fn from_value(
        value: toml::Table,
        origin: &str,
        locate: impl FnOnce(&mut [Problem]),
    ) -> Result<ExperimentConfig, ConfigError> {
        ExperimentConfig::checked(toml::Value::Table(value).try_into(), origin, locate)
    }

    fn checked(
        parsed: Result<ExperimentConfig, toml::de::Error>,
        origin: &str,
        locate: impl FnOnce(&mut [Problem]),
    ) -> Result<ExperimentConfig, ConfigError> {
        let config = parsed.map_err(|error| ConfigError::Parse {
            origin: origin.to_string(),
            error,
        })?;
        let mut problems = validation::problems(&config);
        if problems.is_empty() {
            return Ok(config);
        }
        locate(&mut problems);
        Err(ConfigError::Invalid {
            origin: origin.to_string(),
            problems,
        })
    }

    /// Check the ranges, e.g. after command-line overrides.
    pub fn validate(&self) -> Result<(), ConfigError> {
        let problems = validation::problems(self);
        if problems.is_empty() {
            Ok(())
        } else {
            Err(ConfigError::Invalid {
                origin: "the configuration".into(),
                problems,
            })
        }
    }

    /// The configuration as TOML, each key under a short comment. It parses back to
    /// `self`. For a checked configuration (TOML has no integer above 2^63 − 1).
    pub fn to_toml(&self) -> String {
        let plain = toml::to_string(self).expect("a checked configuration is valid TOML");
        comment(&plain)
    }

    /// A hash of the whole configuration, written in the outputs.
    pub fn hash(&self) -> u64 {
        json_hash(self)
    }

    /// What makes a trial what it is: the rules version, the master seed and the
    /// `[episode]`, `[learner]` and `[pca]` sections, and the contents (not the paths) of
    /// the files they name; not the numbers of trials and episodes, the spaces or the
    /// summary window. Trials with the same identity, number and episodes are the same
    /// trial, so a results folder may be extended with more trials, spaces or a
    /// different window.
    pub fn identity(&self) -> TrialIdentity {
        let mut episode = self.episode.clone();
        let level = episode.level_file.take();
        let mut pca = self.pca.clone();
        let demos = std::mem::take(&mut pca.demos);
        let agent = pca.agent.take();
        // A file that cannot be read hashes as absent; the run then fails on reading it.
        let contents = |path: &Path| std::fs::read(path).ok().map(|b| content_hash(&b));
        let files = (
            level.as_deref().map(contents),
            demos.iter().map(|d| contents(d)).collect::<Vec<_>>(),
        );
        TrialIdentity {
            rules: crate::RULES_VERSION,
            settings: json_hash(&(self.experiment.seed, &episode, &self.learner, &pca)),
            // The agent joins only when there is one: the identities of trials without
            // it stay what they were.
            inputs: match agent {
                None => json_hash(&files),
                Some(path) => json_hash(&(files.0, files.1, contents(&path))),
            },
        }
    }

    /// The input files the identity covers: the level file, the demonstrations, then
    /// the agent.
    pub fn input_files(&self) -> Vec<&Path> {
        let level = self.episode.level_file.as_deref();
        level
            .into_iter()
            .chain(self.pca.demos.iter().map(PathBuf::as_path))
            .chain(self.pca.agent.as_deref())
            .collect()
    }

    /// What a full-state trial depends on: its seed, its episodes and the learner's
    /// parameters, not the discretization, the schedule or the PCA (it uses none).
    pub fn full_state_trials(&self) -> u64 {
        let l = &self.learner;
        json_hash(&(
            self.trial_hash(),
            self.experiment.episodes,
            &self.episode.reward,
            (
                l.alpha,
                l.gamma,
                l.lambda,
                l.epsilon,
                l.traces,
                l.trace_cutoff,
            ),
        ))
    }

    /// What an identity trial depends on: everything a trial does but the projection and
    /// the schedule, which it uses neither of (its directions are the 9 variables, and
    /// it is never brought in component by component), and its episodes.
    pub fn identity_trials(&self) -> u64 {
        let mut c = self.clone();
        c.pca.projection = Projection::Pca;
        c.learner.schedule = Schedule::Fixed;
        json_hash(&(c.identity().hash(), self.experiment.episodes))
    }

    /// What the trial seeds derive from: the rules version, the master seed, the
    /// `[episode]` section but its reward, and the level file's contents. The learner,
    /// the PCA and the reward are left out on purpose: trial t of any variant of a setup
    /// plays the same levels and starting modes and draws the same random numbers, so
    /// variants compare on paired differences, and the full state (which neither the
    /// discretization nor the PCA touch) is the same trial in all of them.
    pub fn trial_hash(&self) -> u64 {
        let mut episode = self.episode.clone();
        let level = episode.level_file.take();
        episode.reward = Default::default();
        let contents = level
            .as_deref()
            .and_then(|path| std::fs::read(path).ok())
            .map(|b| content_hash(&b));
        json_hash(&(TRIAL_SEEDS, self.experiment.seed, &episode, contents))
    }
}

/// The rules version that trial seeds are drawn with: the one they were drawn with
/// until it was fixed, at rules 3, so that builds of other rules play the same trials and
/// can be compared pair by pair (`sweep compare`); a trial file still records the rules
/// that played it, and a run is never resumed or merged across them.
const TRIAL_SEEDS: u32 = 3;

/// What a trial's results depend on, in parts, so that a folder of other trials can
/// say what changed.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub struct TrialIdentity {
    /// [`crate::RULES_VERSION`] of the program that ran it.
    pub rules: u32,
    /// The seed and the settings, paths of files left out.
    pub settings: u64,
    /// The contents of the input files.
    pub inputs: u64,
}

impl TrialIdentity {
    pub fn hash(&self) -> u64 {
        json_hash(&(self.rules, self.settings, self.inputs))
    }
}

/// A hash as written in files.
pub fn hex(hash: u64) -> String {
    format!("{hash:016x}")
}

/// FNV-1a over the canonical JSON: stable across runs, platforms and thread counts (struct
/// fields in declaration order, floats in their shortest exact form).
fn json_hash<T: Serialize>(value: &T) -> u64 {
    content_hash(&serde_json::to_vec(value).expect("configurations serialize to JSON"))
}

/// One comment per section and key of the printed configuration.
const DOCS: &[(&str, &str)] = &[
    (
        "experiment",
        "What to run: `trials` trials of `episodes` episodes in each state space.",
    ),
    (
        "experiment.seed",
        "Master seed. With [episode], [learner] and [pca] it fixes every trial's seed.",
    ),
    (
        "experiment.trials",
        "Trials per state space (the paper: 100).",
    ),
    (
        "experiment.episodes",
        "Episodes per trial (the paper: 5000).",
    ),
    (
        "experiment.k",
        "State spaces: PCA dimensions 1 to 9; \"identity\", the 9 variables scaled as for PCA and discretized as the projections are (the authors' full-state baseline); \"full\", the 9 variables as they are, an exact table.",
    ),
    (
        "experiment.window",
        "Episodes per point of summary.csv and curves.svg.",
    ),
    (
        "episode",
        "Each episode's level and starting mode; level_file = \"PATH\" plays one level file.",
    ),
    ("episode.difficulty", "Difficulty of generated levels."),
    (
        "episode.theme",
        "Type of generated levels: overground, underground or castle.",
    ),
    ("episode.length", "Length of generated levels, in tiles."),
    (
        "episode.level_seeds",
        "Level seeds are drawn uniformly from 0..=level_seeds.",
    ),
    (
        "episode.modes",
        "Starting modes, one drawn per episode: small, large, fire.",
    ),
    (
        "episode.time_limit",
        "Ticks before a time-out (24 a second), at least 1.",
    ),
    (
        "episode.reward",
        "Points per event: the benchmark's own intermediate reward, as in the paper.",
    ),
    (
        "episode.reward.reading",
        "What `stomp` pays: \"original\", each stomp (a creature killed or unwinged, a shell, a bullet bill); \"kills\", each kill by any means (an older reading).",
    ),
    (
        "learner",
        "Tabular Watkins Q(λ), ε-greedy (the paper's values).",
    ),
    ("learner.alpha", "Step size, in (0, 1]."),
    ("learner.gamma", "Discount, in [0, 1]."),
    ("learner.lambda", "Trace decay, in [0, 1]."),
    (
        "learner.epsilon",
        "Probability of a random action, in [0, 1].",
    ),
    (
        "learner.traces",
        "\"accumulating\" (e += 1) or \"replacing\" (e = 1).",
    ),
    ("learner.trace_cutoff", "Traces below this are dropped."),
    (
        "learner.schedule",
        "\"fixed\" (all k components from the start) or \"iterative\" (one, then one more at each switch, up to k).",
    ),
    (
        "learner.discretization",
        "kind = \"tiles\" (tilings offset grids of bins, summed; 32 × 10 as the authors' code) or \"grid\" (one grid; kind = \"grid\", bins = 10 is the plain table).",
    ),
    ("pca", "How the PCA basis is fitted."),
    (
        "pca.projection",
        "\"pca\" (the principal components) or \"random\" (random orthonormal directions, drawn per trial).",
    ),
    (
        "pca.scaling",
        "Before fitting: \"standard\" (z-score), \"range\" (divide by range) or \"none\".",
    ),
    (
        "pca.source",
        "Demonstrations: \"expert\" (the A* player's), \"right\", \"random\", \"mix\" (both), \"files\" or \"agent\" (a saved agent's greedy play; agent = \"FILE\").",
    ),
    (
        "pca.episodes",
        "Episodes a built-in player or the agent plays, or the first ones of the files; 0: 30, or all.",
    ),
    (
        "pca.states",
        "Fit on the first this many states only; 0 for all.",
    ),
    ("pca.demos", "Demonstration files, with source = \"files\"."),
    (
        "pca.agent",
        "A saved agent (a .agent file), with source = \"agent\": its greedy play on the episodes the built-in players play.",
    ),
];

/// Put the comment of `DOCS` above each section and key of `plain` (toml's output: one
/// `[section]` header or `key = value` per line).
fn comment(plain: &str) -> String {
    let mut out = String::new();
    let mut section = String::new();
    for line in plain.lines() {
        let path = if let Some(name) = line.strip_prefix('[').and_then(|l| l.strip_suffix(']')) {
            section = name.to_string();
            Some(section.clone())
        } else {
            line.split_once(" = ")
                .map(|(key, _)| format!("{section}.{key}"))
        };
        if let Some(doc) = path.and_then(|p| DOCS.iter().find(|(k, _)| *k == p)) {
            out.push_str("# ");
            out.push_str(doc.1);
            out.push('\n');
        }
        out.push_str(line);
        out.push('\n');
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::learn::reward::Reading;

    #[test]
    fn the_default_prints_with_comments_and_parses_back() {
        let default = ExperimentConfig::default();
        let text = default.to_toml();
        assert_eq!(
            ExperimentConfig::from_toml(&text, "default").unwrap(),
            default
        );
        assert!(
            text.contains("k = [1, 2, 3, 4, 5, 6, 7, 8, 9, \"full\"]"),
            "{text}"
        );
        // A key that is absent unless set is documented where it is printed.
        let mut agent = default.clone();
        agent.pca.source = DemoSource::Agent;
        agent.pca.agent = Some("a.agent".into());
        let with_agent = agent.to_toml();
        assert!(with_agent.contains("agent = \"a.agent\""), "{with_agent}");
        for (key, doc) in DOCS {
            assert!(with_agent.contains(doc), "the comment of {key} is printed");
        }
        assert_eq!(
            with_agent.replace("\nsource = \"agent\"\n", "\nsource = \"expert\"\n"),
            text.replace(
                "demos = []\n",
                &format!(
                    "demos = []\n# {}\nagent = \"a.agent\"\n",
                    DOCS.last().unwrap().1
                )
            ),
            "the agent adds its line and nothing else"
        );
        assert_eq!(ExperimentConfig::from_toml("", "empty").unwrap(), default);
    }

    #[test]
    fn the_learner_defaults_are_the_learners_own() {
        let l = LearnerConfig::default();
        assert_eq!(l.params(), QLambdaParams::default());
        let mut changed = l.clone();
        changed.alpha = 0.5;
        changed.trace_cutoff = 0.2;
        let p = changed.params();
        assert_eq!((p.alpha, p.cutoff), (0.5, 0.2));
    }

    #[test]
    fn the_trial_hash_ignores_what_only_selects_or_summarises_trials() {
        let a = ExperimentConfig::default();
        let mut b = a.clone();
        b.experiment.trials = 7;
        b.experiment.episodes = 9;
        b.experiment.window = 3;
        b.experiment.spaces = vec![Space::Full];
        assert_eq!(a.trial_hash(), b.trial_hash());
        assert_ne!(a.hash(), b.hash());
        b.experiment.seed += 1;
        assert_ne!(a.trial_hash(), b.trial_hash());
        let mut c = a.clone();
        c.learner.discretization = Discretization::Tiles {
            tilings: 8,
            bins: 10,
        };
        c.pca.scaling = Scaling::None;
        c.episode.reward.reading = Reading::Kills;
        assert_eq!(
            a.trial_hash(),
            c.trial_hash(),
            "variants of the learner, the PCA and the reward play the same trials"
        );
        assert_ne!(a.identity(), c.identity(), "but they are other results");
        c.episode.difficulty = 1;
        assert_ne!(a.trial_hash(), c.trial_hash());
    }

    #[test]
    fn the_identity_covers_the_contents_of_input_files_not_their_paths() {
        let dir = tempfile::tempdir().unwrap();
        let (one, two) = (dir.path().join("one.txt"), dir.path().join("two.txt"));
        std::fs::write(&one, "same").unwrap();
        std::fs::write(&two, "same").unwrap();
        let with = |level: &Path, demo: &Path| {
            let mut c = ExperimentConfig::default();
            c.episode.level_file = Some(level.to_path_buf());
            c.pca.demos = vec![demo.to_path_buf()];
            c
        };
        let a = with(&one, &two);
        let before = a.identity();
        assert_eq!(before, with(&two, &one).identity());
        assert_eq!(a.input_files(), [one.as_path(), two.as_path()]);
        // Read when asked: the same configuration, its file changed, is another.
        std::fs::write(&two, "changed").unwrap();
        let after = a.identity();
        assert_ne!(before.inputs, after.inputs);
        assert_eq!(before.settings, after.settings);
        assert_ne!(before.hash(), after.hash());
    }

    #[test]
    fn the_agent_counts_by_its_contents_and_leaves_other_identities_alone() {
        // Without an agent nothing of it is hashed: the identities of the trials made
        // before the key existed are still theirs.
        let plain = ExperimentConfig::default();
        let json = serde_json::to_string(&plain.pca).unwrap();
        assert!(!json.contains("agent"), "{json}");

        let dir = tempfile::tempdir().unwrap();
        let (one, two) = (dir.path().join("one.agent"), dir.path().join("two.agent"));
        std::fs::write(&one, "same").unwrap();
        std::fs::write(&two, "same").unwrap();
        let with = |agent: &Path| {
            let mut c = plain.clone();
            c.pca.source = DemoSource::Agent;
            c.pca.agent = Some(agent.to_path_buf());
            c
        };
        let a = with(&one);
        assert_eq!(a.input_files(), [one.as_path()]);
        assert_eq!(
            a.identity(),
            with(&two).identity(),
            "moved, the same trials"
        );
        assert_eq!(a.trial_hash(), plain.trial_hash(), "on the same levels");
        let before = a.identity();
        std::fs::write(&one, "changed").unwrap();
        let after = a.identity();
        assert_ne!(before.inputs, after.inputs, "changed, other trials");
        assert_eq!(before.settings, after.settings);
    }
}
