//! Which state space a run learns in: k principal components, the 9 variables scaled and
//! discretized as the components are (`identity`), or the exact table of the full state.
//! The one "k, identity or full" type: the experiment's jobs, the command line and the app
//! all use it.

use std::fmt;
use std::str::FromStr;

use super::agent::StateSpace;
use super::discretize::Discretization;
use super::features::N_FEATURES;
use super::pca::Pca;
use super::setup::DemoSet;

/// Which state space a run learns in, before it is built: a PCA projection to k
/// dimensions (k in 1..=9); the 9 variables scaled as PCA's input is and discretized as a
/// projection is, the full-state baseline of the authors' code; or the full 9-variable
/// state as an exact table.
///
/// Written `1`…`9`, `"identity"` or `"full"` (TOML and JSON take the integer or the
/// string `"4"`); displayed `4`, `identity` or `full`, as in the CSV's `k` column. Ordered
/// as they are listed: k = 1…9, identity, full.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum SpaceChoice {
    Pca(usize),
    Identity,
    Full,
}

/// What a state space may be written as, for error messages.
const SPACES: &str = "use 1 to 9, \"identity\" or \"full\"";

impl SpaceChoice {
    /// Every space: k = 1…9, identity, then the full state.
    pub fn all() -> Vec<SpaceChoice> {
        (1..=N_FEATURES)
            .map(SpaceChoice::Pca)
            .chain([SpaceChoice::Identity, SpaceChoice::Full])
            .collect()
    }

    /// The paper's experiment: k = 1…9, then the full state.
    pub fn paper() -> Vec<SpaceChoice> {
        SpaceChoice::all()
            .into_iter()
            .filter(|s| *s != SpaceChoice::Identity)
            .collect()
    }

    /// Whether it is built from the demonstrations (a projection, or identity's scaling
    /// and ranges); the exact table needs none.
    pub fn needs_demonstrations(&self) -> bool {
        *self != SpaceChoice::Full
    }

    fn from_k(k: u64) -> Result<SpaceChoice, String> {
        if (1..=N_FEATURES as u64).contains(&k) {
            Ok(SpaceChoice::Pca(k as usize))
        } else {
            Err(format!("k = {k} is not a state space: {SPACES}"))
        }
    }
}

impl fmt::Display for SpaceChoice {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SpaceChoice::Full => f.write_str("full"),
            SpaceChoice::Identity => f.write_str("identity"),
            SpaceChoice::Pca(k) => write!(f, "{k}"),
        }
    }
}

impl FromStr for SpaceChoice {
    type Err = String;

    fn from_str(s: &str) -> Result<SpaceChoice, String> {
        match s.trim() {
            "full" => Ok(SpaceChoice::Full),
            "identity" => Ok(SpaceChoice::Identity),
            t => match t.parse::<u64>() {
                Ok(k) => SpaceChoice::from_k(k),
                Err(_) => Err(format!("`{s}` is not a state space: {SPACES}")),
            },
        }
    }
}

impl serde::Serialize for SpaceChoice {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            SpaceChoice::Full | SpaceChoice::Identity => s.collect_str(self),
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
                write!(f, "a k from 1 to {N_FEATURES}, \"identity\" or \"full\"")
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
    /// Build the space: `pca`'s first k components, or the 9 variables centred and
    /// scaled as `pca` does, binned over the range the demonstrations span; or the full
    /// state.
    pub fn build(&self, pca: &Pca, demos: &DemoSet, disc: Discretization) -> StateSpace {
        match self {
            SpaceChoice::Full => StateSpace::Full,
            SpaceChoice::Identity => StateSpace::identity(pca, &demos.rows, disc),
            SpaceChoice::Pca(k) => StateSpace::pca(pca.clone(), *k, &demos.rows, disc),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn space_choices_read_one_to_nine_identity_and_full() {
        assert_eq!("full".parse(), Ok(SpaceChoice::Full));
        assert_eq!("identity".parse(), Ok(SpaceChoice::Identity));
        assert_eq!(" 4".parse(), Ok(SpaceChoice::Pca(4)));
        for bad in ["0", "10", "k4", "", "Identity", "ident"] {
            let error = bad.parse::<SpaceChoice>().unwrap_err();
            assert!(error.contains("\"identity\""), "{bad}: {error}");
        }
        assert_eq!(SpaceChoice::Pca(9).to_string(), "9");
        assert_eq!(SpaceChoice::Identity.to_string(), "identity");
    }

    #[test]
    fn identity_is_listed_after_nine_and_before_full_and_round_trips() {
        let all = SpaceChoice::all();
        assert_eq!(
            all[8..],
            [
                SpaceChoice::Pca(9),
                SpaceChoice::Identity,
                SpaceChoice::Full
            ]
        );
        let mut sorted = all.clone();
        sorted.sort();
        assert_eq!(
            sorted, all,
            "the order they sort in is the order they are listed in"
        );
        assert!(!SpaceChoice::paper().contains(&SpaceChoice::Identity));
        assert_eq!(SpaceChoice::paper().len(), 10);
        let toml_text = toml::to_string(&Spaces { k: all.clone() }).unwrap();
        assert!(
            toml_text.contains("9, \"identity\", \"full\"]"),
            "{toml_text}"
        );
        assert_eq!(toml::from_str::<Spaces>(&toml_text).unwrap().k, all);
        let json = serde_json::to_string(&all).unwrap();
        assert_eq!(
            serde_json::from_str::<Vec<SpaceChoice>>(&json).unwrap(),
            all
        );
        assert!(toml::from_str::<Spaces>("k = [\"identity \"]").is_ok());
        assert!(toml::from_str::<Spaces>("k = [\"identities\"]").is_err());
    }

    #[derive(serde::Serialize, serde::Deserialize)]
    struct Spaces {
        k: Vec<SpaceChoice>,
    }
}
