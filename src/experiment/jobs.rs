//! The experiment's jobs: one per state space and trial, each with its own seed; and the
//! shards that split them between machines.

use std::fmt;
use std::str::FromStr;

use crate::experiment::ExperimentConfig;
use crate::learn::env::content_hash;
use crate::learn::features::N_FEATURES;

/// Which state space a run learns in: the full 9-variable state, or a PCA projection to
/// k dimensions (k in 1..=9).
///
/// Written `"full"` or `1`…`9` (TOML and JSON take the integer or the string `"4"`);
/// displayed `full` or `4`, as in the CSV's `k` column.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash)]
pub enum Space {
    Full,
    Pca(usize),
}

impl Space {
    /// k = 1…9, then the full state: the paper's experiment.
    pub fn all() -> Vec<Space> {
        (1..=N_FEATURES)
            .map(Space::Pca)
            .chain([Space::Full])
            .collect()
    }

    fn from_k(k: u64) -> Result<Space, String> {
        if (1..=N_FEATURES as u64).contains(&k) {
            Ok(Space::Pca(k as usize))
        } else {
            Err(format!(
                "k = {k} is not a state space: use 1 to {N_FEATURES}, or \"full\""
            ))
        }
    }
}

impl fmt::Display for Space {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Space::Full => f.write_str("full"),
            Space::Pca(k) => write!(f, "{k}"),
        }
    }
}

impl FromStr for Space {
    type Err = String;

    fn from_str(s: &str) -> Result<Space, String> {
        match s.trim() {
            "full" => Ok(Space::Full),
            t => match t.parse::<u64>() {
                Ok(k) => Space::from_k(k),
                Err(_) => Err(format!(
                    "`{s}` is not a state space: use 1 to {N_FEATURES}, or \"full\""
                )),
            },
        }
    }
}

impl serde::Serialize for Space {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            Space::Full => s.serialize_str("full"),
            Space::Pca(k) => s.serialize_u64(*k as u64),
        }
    }
}

impl<'de> serde::Deserialize<'de> for Space {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Space, D::Error> {
        struct Visitor;
        impl serde::de::Visitor<'_> for Visitor {
            type Value = Space;
            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                write!(f, "a k from 1 to {N_FEATURES}, or \"full\"")
            }
            fn visit_u64<E: serde::de::Error>(self, k: u64) -> Result<Space, E> {
                Space::from_k(k).map_err(E::custom)
            }
            fn visit_i64<E: serde::de::Error>(self, k: i64) -> Result<Space, E> {
                Space::from_k(u64::try_from(k).unwrap_or(u64::MAX)).map_err(E::custom)
            }
            fn visit_str<E: serde::de::Error>(self, s: &str) -> Result<Space, E> {
                s.parse().map_err(E::custom)
            }
        }
        d.deserialize_any(Visitor)
    }
}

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

/// A trial's seed: a hash of the configuration's trial hash (the master seed and every
/// setting that changes what a trial means) and the trial number.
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
    fn a_trial_has_the_same_seed_in_every_space_and_run_length() {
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
