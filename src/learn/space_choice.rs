//! Which state space a run learns in: the full state or k principal components. The one
//! "k or full" type: the experiment's jobs, the command line and the app all use it.

use std::fmt;
use std::str::FromStr;

use super::agent::StateSpace;
use super::discretize::Discretization;
use super::features::N_FEATURES;
use super::pca::Pca;
use super::setup::DemoSet;

/// Which state space a run learns in, before it is built: the full 9-variable state, or a PCA projection to
/// k dimensions (k in 1..=9).
///
/// Written `"full"` or `1`…`9` (TOML and JSON take the integer or the string `"4"`);
/// displayed `full` or `4`, as in the CSV's `k` column.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum SpaceChoice {
    Full,
    Pca(usize),
}

impl SpaceChoice {
    /// k = 1…9, then the full state: the paper's experiment.
    pub fn all() -> Vec<SpaceChoice> {
        (1..=N_FEATURES)
            .map(SpaceChoice::Pca)
            .chain([SpaceChoice::Full])
            .collect()
    }

    fn from_k(k: u64) -> Result<SpaceChoice, String> {
        if (1..=N_FEATURES as u64).contains(&k) {
            Ok(SpaceChoice::Pca(k as usize))
        } else {
            Err(format!(
                "k = {k} is not a state space: use 1 to {N_FEATURES}, or \"full\""
            ))
        }
    }
}

impl fmt::Display for SpaceChoice {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SpaceChoice::Full => f.write_str("full"),
            SpaceChoice::Pca(k) => write!(f, "{k}"),
        }
    }
}

impl FromStr for SpaceChoice {
    type Err = String;

    fn from_str(s: &str) -> Result<SpaceChoice, String> {
        match s.trim() {
            "full" => Ok(SpaceChoice::Full),
            t => match t.parse::<u64>() {
                Ok(k) => SpaceChoice::from_k(k),
                Err(_) => Err(format!(
                    "`{s}` is not a state space: use 1 to {N_FEATURES}, or \"full\""
                )),
            },
        }
    }
}

impl serde::Serialize for SpaceChoice {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            SpaceChoice::Full => s.serialize_str("full"),
            SpaceChoice::Pca(k) => s.serialize_u64(*k as u64),
        }
    }
}

impl<'de> serde::Deserialize<'de> for SpaceChoice {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<SpaceChoice, D::Error> {
        struct Visitor;
        impl serde::de::Visitor<'_> for Visitor {
            type Value = SpaceChoice;
            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                write!(f, "a k from 1 to {N_FEATURES}, or \"full\"")
            }
            fn visit_u64<E: serde::de::Error>(self, k: u64) -> Result<SpaceChoice, E> {
                SpaceChoice::from_k(k).map_err(E::custom)
            }
            fn visit_i64<E: serde::de::Error>(self, k: i64) -> Result<SpaceChoice, E> {
                SpaceChoice::from_k(u64::try_from(k).unwrap_or(u64::MAX)).map_err(E::custom)
            }
            fn visit_str<E: serde::de::Error>(self, s: &str) -> Result<SpaceChoice, E> {
                s.parse().map_err(E::custom)
            }
        }
        d.deserialize_any(Visitor)
    }
}

impl SpaceChoice {
    /// Build the space: the full state, or `pca`'s first k components binned over the
    /// range the demonstrations span.
    pub fn build(&self, pca: &Pca, demos: &DemoSet, disc: Discretization) -> StateSpace {
        match self {
            SpaceChoice::Full => StateSpace::Full,
            SpaceChoice::Pca(k) => StateSpace::pca(pca.clone(), *k, &demos.rows, disc),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn space_choices_read_full_and_one_to_nine() {
        assert_eq!("full".parse(), Ok(SpaceChoice::Full));
        assert_eq!(" 4".parse(), Ok(SpaceChoice::Pca(4)));
        for bad in ["0", "10", "k4", ""] {
            assert!(bad.parse::<SpaceChoice>().is_err(), "{bad}");
        }
        assert_eq!(SpaceChoice::Pca(9).to_string(), "9");
    }
}
