//! A sweep: variants of one experiment, set in one file and run by one command into one
//! folder. Each variant is the `[base]` configuration with the keys the variant sets
//! (tables merge key by key; a table with a `kind`, a discretization, is replaced
//! whole), run into `DIR/NAME/`, an ordinary results folder: resumable, shardable and
//! mergeable like any other. `claims.rs` judges the paper's claims on them.
//!
//! A variant without the full state of its own is compared with the full state of the
//! first variant that plays the same full-state trials: the full state does not depend on
//! the PCA, the discretization or the schedule, and trial t plays the same levels in
//! every variant (`ExperimentConfig::trial_hash`).

use std::path::Path;

use anyhow::{Context, Result, bail};

use crate::experiment::validation;
use crate::experiment::{ExperimentConfig, Space};

/// The copy of the sweep's file that `sweep run` keeps in its folder.
pub const SWEEP_FILE: &str = "sweep.toml";

/// One variant: its name (its folder's), what it is, its configuration.
#[derive(Clone, Debug, PartialEq)]
pub struct Variant {
    pub name: String,
    pub note: String,
    pub config: ExperimentConfig,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Sweep {
    pub variants: Vec<Variant>,
}

impl Sweep {
    pub fn load(path: &Path) -> Result<Sweep> {
        let text = std::fs::read_to_string(path).with_context(|| format!("{}", path.display()))?;
        Sweep::from_toml(&text, &path.display().to_string())
    }

    /// Parse and check a sweep; `origin` names it in messages.
    pub fn from_toml(text: &str, origin: &str) -> Result<Sweep> {
        let mut doc: toml::Table = toml::from_str(text)
            .map_err(|e| anyhow::anyhow!("{origin}: {}", e.to_string().trim_end()))?;
        let base = match doc.remove("base") {
            None => toml::Table::new(),
            Some(toml::Value::Table(t)) => t,
            Some(_) => bail!("{origin}: `base` must be a table ([base])"),
        };
        let variants = match doc.remove("variant") {
            Some(toml::Value::Array(items)) => items,
            None => bail!("{origin}: no variant ([[variant]] with a name)"),
            Some(_) => bail!("{origin}: `variant` must be an array of tables ([[variant]])"),
        };
        if let Some(key) = doc.keys().next() {
            bail!("{origin}: unknown key `{key}`; a sweep has [base] and [[variant]]s");
        }
        let mut out: Vec<Variant> = Vec::with_capacity(variants.len());
        for (i, item) in variants.into_iter().enumerate() {
            let toml::Value::Table(mut table) = item else {
                bail!("{origin}: variant {} is not a table", i + 1);
            };
            let name = match table.remove("name") {
                Some(toml::Value::String(name)) => name,
                _ => bail!("{origin}: variant {} has no name = \"…\"", i + 1),
            };
            check_name(&name).map_err(|e| anyhow::anyhow!("{origin}: variant {}: {e}", i + 1))?;
            if out.iter().any(|v| v.name == name) {
                bail!("{origin}: two variants are named `{name}`");
            }
            let note = match table.remove("note") {
                None => String::new(),
                Some(toml::Value::String(note)) => note,
                Some(_) => bail!("{origin}: variant `{name}`: note must be a string"),
            };
            let mut merged = base.clone();
            merge(&mut merged, table);
            let where_ = format!("{origin} (variant `{name}`)");
            let config = ExperimentConfig::from_value(merged, &where_, |problems| {
                validation::locate_in(
                    problems,
                    text,
                    &[&[("variant", Some(i))], &[("base", None)]],
                )
            })?;
            out.push(Variant { name, note, config });
        }
        Ok(Sweep { variants: out })
    }

    /// The variant whose `space` (a baseline) variant `i` is compared with: its own, or,
    /// for the full state and identity, the first that plays the same trials of it (the
    /// full state uses neither the PCA nor the discretization, identity neither the
    /// projection nor the schedule); `None` if there is none.
    pub fn baseline(&self, i: usize, space: Space) -> Option<usize> {
        let v = &self.variants[i].config;
        if v.experiment.spaces.contains(&space) {
            return Some(i);
        }
        let trials = |c: &ExperimentConfig| match space {
            Space::Full => Some(c.full_state_trials()),
            Space::Identity => Some(c.identity_trials()),
            Space::Pca(_) => None,
        };
        let own = trials(v)?;
        self.variants.iter().position(|b| {
            b.config.experiment.spaces.contains(&space) && trials(&b.config) == Some(own)
        })
    }
}

/// A folder name that is a name on every system.
fn check_name(name: &str) -> Result<(), String> {
    let ok = |c: char| c.is_ascii_alphanumeric() || c == '-' || c == '_' || c == '.';
    if name.is_empty() || !name.chars().all(ok) || name.starts_with('.') {
        return Err(format!(
            "name `{name}` must be letters, digits, '-', '_' or '.' (it names a folder)"
        ));
    }
    Ok(())
}

/// Lay `over` on `into`, key by key; a table with a `kind` replaces the one it lands on
/// (a grid has no tilings to keep).
fn merge(into: &mut toml::Table, over: toml::Table) {
    for (key, value) in over {
        match (into.get_mut(&key), value) {
            (Some(toml::Value::Table(old)), toml::Value::Table(new))
                if !new.contains_key("kind") =>
            {
                merge(old, new)
            }
            (_, value) => {
                into.insert(key, value);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::learn::discretize::Discretization;
    use crate::learn::pca::Scaling;
    use crate::learn::reward::Reading;

    const TEXT: &str = r#"
[base.experiment]
trials = 3
k = [2, 4]

[base.learner]
alpha = 0.02

[[variant]]
name = "authors"
note = "the defaults"
experiment.k = [2, 4, "full"]

[[variant]]
name = "grid-5"
learner.discretization = { kind = "grid", bins = 5 }

[[variant]]
name = "kills"
episode.reward.reading = "kills"
"#;

    #[test]
    fn variants_are_the_base_with_their_own_keys() {
        let sweep = Sweep::from_toml(TEXT, "s.toml").unwrap();
        let names: Vec<&str> = sweep.variants.iter().map(|v| v.name.as_str()).collect();
        assert_eq!(names, ["authors", "grid-5", "kills"]);
        let [authors, grid, kills] = [0, 1, 2].map(|i| &sweep.variants[i].config);
        assert_eq!(authors.experiment.spaces.len(), 3);
        assert_eq!(grid.experiment.spaces, [Space::Pca(2), Space::Pca(4)]);
        assert_eq!(grid.learner.alpha, 0.02, "the base's keys stay");
        assert_eq!(
            grid.learner.discretization,
            Discretization::Grid { bins: 5 }
        );
        assert_eq!(authors.learner.discretization, Discretization::AUTHORS);
        assert_eq!(authors.pca.scaling, Scaling::Standard);
        assert_eq!(sweep.variants[0].note, "the defaults");
        assert_eq!(kills.episode.reward.reading, Reading::Kills);
        // The grid shares the authors' full state; another reward has none to share.
        assert_eq!(
            [0, 1, 2].map(|i| sweep.baseline(i, Space::Full)),
            [Some(0), Some(0), None]
        );
        assert_eq!(
            sweep.baseline(1, Space::Pca(9)),
            None,
            "k = 9 is never shared"
        );
    }

    #[test]
    fn identity_is_shared_where_only_the_projection_or_the_schedule_differs() {
        let text = r#"
[base.experiment]
trials = 2
k = [2]

[[variant]]
name = "authors"
experiment = { k = [2, "identity"] }

[[variant]]
name = "random"
pca.projection = "random"

[[variant]]
name = "iterative"
learner.schedule = "iterative"

[[variant]]
name = "grid"
learner.discretization = { kind = "grid", bins = 10 }

[[variant]]
name = "range"
pca.scaling = "range"
"#;
        let sweep = Sweep::from_toml(text, "s.toml").unwrap();
        assert_eq!(
            [0, 1, 2, 3, 4].map(|i| sweep.baseline(i, Space::Identity)),
            [Some(0), Some(0), Some(0), None, None],
            "another discretization or scaling makes another identity"
        );
    }

    #[test]
    fn bad_variants_are_named_with_their_line() {
        let bad = TEXT.replace("bins = 5", "bins = 0");
        let e = Sweep::from_toml(&bad, "s.toml").unwrap_err().to_string();
        assert!(
            e.contains(
                "s.toml (variant `grid-5`):16: learner.discretization: bins must be at least 1"
            ),
            "{e}"
        );
        let e = Sweep::from_toml(&TEXT.replace("trials = 3", "trials = 0"), "s.toml")
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("(variant `authors`):3: experiment.trials"),
            "{e}"
        );
        let e = Sweep::from_toml(&TEXT.replace("\"grid-5\"", "\"authors\""), "s.toml")
            .unwrap_err()
            .to_string();
        assert!(e.contains("two variants are named `authors`"), "{e}");
        let e = Sweep::from_toml(&TEXT.replace("\"kills\"", "\"../x\""), "s.toml")
            .unwrap_err()
            .to_string();
        assert!(e.contains("variant 3: name `../x`"), "{e}");
        let e = Sweep::from_toml(&TEXT.replace("alpha", "alfa"), "s.toml")
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("(variant `authors`)") && e.contains("alfa"),
            "{e}"
        );
        assert!(Sweep::from_toml("[base]\n", "s.toml").is_err());
    }
}
