//! The experiment's jobs: one per state space and trial, each with its own seed; and the
//! shards that split them between machines.

use std::fmt;
use std::str::FromStr;

use crate::experiment::ExperimentConfig;
use crate::files::content_hash;
/// Which state space a job learns in (the one "k or full" type, shared with `learn`).
pub use crate::learn::space_choice::SpaceChoice as Space;

/// One trial in one state space.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub struct Job {
    pub space: Space,
    pub trial: u32,
    /// Everything random in the trial (levels, modes, exploration) comes from this seed.
    pub seed: u64,
}

/// The experiment's jobs in output order: each space in the configuration's order, and
/// within it trials 0, 1, ….
pub fn jobs(config: &ExperimentConfig) -> Vec<Job> {
    let trial_hash = config.trial_hash();
    config
        .experiment
        .spaces
        .iter()
        .flat_map(|&space| {
            (0..config.experiment.trials).map(move |trial| Job {
                space,
                trial,
                seed: trial_seed(trial_hash, trial),
            })
        })
        .collect()
}

/// A trial's seed: a hash of the configuration's trial hash (the master seed and the
/// episodes' settings, see [`ExperimentConfig::trial_hash`]) and the trial number.
///
/// The state space, the number of trials and of episodes are left out on purpose:
/// trial 7 plays the same stream of levels and starting modes in every space (a paired
/// comparison, which takes the level-to-level noise out of the differences between
/// spaces), and the same in a longer run as in a shorter one.
pub fn trial_seed(trial_hash: u64, trial: u32) -> u64 {
    let mut bytes = [0u8; 12];
    bytes[..8].copy_from_slice(&trial_hash.to_le_bytes());
    bytes[8..].copy_from_slice(&trial.to_le_bytes());
    content_hash(&bytes)
}

/// Part `index` of `count` of the jobs: those whose position in `jobs()` is `index`
/// modulo `count`.
///
/// Interleaving rather than contiguous blocks gives every shard the same mix of spaces,
/// so shards take about as long as each other even when the full state's trials are the
/// slow ones.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub struct Shard {
    pub index: usize,
    pub count: usize,
}

impl Shard {
    /// All the jobs.
    pub const ALL: Shard = Shard { index: 0, count: 1 };

    pub fn contains(&self, job_index: usize) -> bool {
        job_index % self.count == self.index
    }
}

impl Default for Shard {
    fn default() -> Shard {
        Shard::ALL
    }
}

impl fmt::Display for Shard {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

impl FromStr for Shard {
    type Err = String;

    fn from_str(s: &str) -> Result<Shard, String> {
        let bad = || format!("`{s}` is not a shard: use I/N with 0 ≤ I < N, e.g. 3/16");
        let (i, n) = s.split_once('/').ok_or_else(bad)?;
        let (index, count) = (
            i.trim().parse().map_err(|_| bad())?,
            n.trim().parse().map_err(|_| bad())?,
        );
        if index >= count {
            return Err(bad());
        }
        Ok(Shard { index, count })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spaces_read_and_print_as_k() {
        for s in Space::all() {
            assert_eq!(s.to_string().parse::<Space>(), Ok(s));
        }
        assert_eq!("4".parse::<Space>(), Ok(Space::Pca(4)));
        assert!("0".parse::<Space>().is_err());
        assert!("10".parse::<Space>().is_err());
        assert!("Full".parse::<Space>().is_err());
        assert_eq!(
            serde_json::to_string(&[Space::Pca(3), Space::Full]).unwrap(),
            r#"[3,"full"]"#
        );
        let back: Vec<Space> = serde_json::from_str(r#"[3,"5","full"]"#).unwrap();
        assert_eq!(back, [Space::Pca(3), Space::Pca(5), Space::Full]);
        assert!(serde_json::from_str::<Space>("-1").is_err());
    }

    #[test]
    fn a_trial_has_the_same_seed_in_every_space_run_length_and_variant() {
        let mut config = ExperimentConfig::default();
        config.experiment.trials = 3;
        let short = jobs(&config);
        assert_eq!(short.len(), 3 * 10);
        assert_eq!(short[0].seed, short[3].seed, "k 1 and k 2, trial 0");
        assert_ne!(short[0].seed, short[1].seed);
        config.experiment.trials = 5;
        config.experiment.episodes = 10;
        assert_eq!(jobs(&config)[2].seed, short[2].seed);
        config.learner.alpha = 0.02;
        assert_eq!(jobs(&config)[0].seed, short[0].seed, "and in every variant");
        config.episode.difficulty = 2;
        assert_ne!(jobs(&config)[0].seed, short[0].seed);
    }

    #[test]
    fn shards_partition_the_jobs() {
        let shards: Vec<Shard> = (0..4).map(|i| format!("{i}/4").parse().unwrap()).collect();
        for j in 0..37 {
            assert_eq!(shards.iter().filter(|s| s.contains(j)).count(), 1);
        }
        for bad in ["4/4", "1", "a/2", "0/0", "-1/3"] {
            assert!(bad.parse::<Shard>().is_err(), "{bad}");
        }
    }
}
