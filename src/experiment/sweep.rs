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

/// A line judged as a variant is, whose spaces are taken from variants of the same
/// trials, each space at a setting of its own: the claims at the step size and trace
/// decay that suit each space (`[[tuned]]` in a sweep file).
#[derive(Clone, Debug, PartialEq)]
pub struct Tuned {
    pub name: String,
    pub note: String,
    pub pick: Pick,
}

/// Where a tuned line's spaces come from (variants by index).
#[derive(Clone, Debug, PartialEq)]
pub enum Pick {
    /// Each space from the variant named for it: settings chosen on another seed.
    From(Vec<(Space, usize)>),
    /// Each space from whichever of these variants does best in it, by its mean reward
    /// per episode over the whole run: settings chosen on this sweep's own trials.
    Among(Vec<usize>),
}

#[derive(Clone, Debug, PartialEq)]
pub struct Sweep {
    pub variants: Vec<Variant>,
    pub tuned: Vec<Tuned>,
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
        let tuned = match doc.remove("tuned") {
            None => Vec::new(),
            Some(toml::Value::Array(items)) => items,
            Some(_) => bail!("{origin}: `tuned` must be an array of tables ([[tuned]])"),
        };
        if let Some(key) = doc.keys().next() {
            bail!(
                "{origin}: unknown key `{key}`; a sweep has [base], [[variant]]s and [[tuned]] lines"
            );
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
        let mut sweep = Sweep {
            variants: out,
            tuned: Vec::new(),
        };
        for (i, item) in tuned.into_iter().enumerate() {
            let line = sweep
                .tuned_line(item)
                .map_err(|e| anyhow::anyhow!("{origin}: [[tuned]] {}: {e}", i + 1))?;
            sweep.tuned.push(line);
        }
        Ok(sweep)
    }

    /// A `[[tuned]]` table: a name, a note, and `from = { K = "VARIANT", … }` or
    /// `among = ["VARIANT", …]`, variants that all play the same trials.
    fn tuned_line(&self, item: toml::Value) -> Result<Tuned, String> {
        let toml::Value::Table(mut table) = item else {
            return Err("not a table".into());
        };
        let name = match table.remove("name") {
            Some(toml::Value::String(name)) => name,
            _ => return Err("no name = \"…\"".into()),
        };
        let taken = self.variants.iter().any(|v| v.name == name)
            || self.tuned.iter().any(|t| t.name == name);
        if taken {
            return Err(format!("`{name}` is already the name of a line"));
        }
        let note = match table.remove("note") {
            None => String::new(),
            Some(toml::Value::String(note)) => note,
            Some(_) => return Err(format!("`{name}`: note must be a string")),
        };
        let variant = |value: &toml::Value| -> Result<usize, String> {
            let found = value
                .as_str()
                .and_then(|n| self.variants.iter().position(|v| v.name == n));
            found.ok_or_else(|| format!("`{name}`: {value} is not a variant of this sweep"))
        };
        let pick = match (table.remove("from"), table.remove("among")) {
            (Some(toml::Value::Table(from)), None) => {
                let mut picks = Vec::new();
                for (k, v) in &from {
                    let space: Space = k.parse().map_err(|e| format!("`{name}`: from.{k}: {e}"))?;
                    let i = variant(v)?;
                    if self.baseline(i, space).is_none() {
                        return Err(format!("`{name}`: from.{k}: {v} plays no {space}"));
                    }
                    picks.push((space, i));
                }
                picks.sort();
                Pick::From(picks)
            }
            (None, Some(toml::Value::Array(among))) if !among.is_empty() => {
                Pick::Among(among.iter().map(variant).collect::<Result<_, _>>()?)
            }
            _ => {
                return Err(format!(
                    "`{name}` needs one of from = {{ K = \"VARIANT\", … }} or among = [\"VARIANT\", …]"
                ));
            }
        };
        if let Some(key) = table.keys().next() {
            return Err(format!("`{name}`: unknown key `{key}`"));
        }
        let line = Tuned { name, note, pick };
        let used = self.sources(&line);
        let first = &self.variants[used[0]].config;
        for &i in &used[1..] {
            let c = &self.variants[i].config;
            if c.trial_hash() != first.trial_hash()
                || c.experiment.window != first.experiment.window
            {
                return Err(format!(
                    "`{}`: `{}` plays other trials than `{}` (their seeds, episodes or windows \
                     differ), so their spaces cannot be paired",
                    line.name, self.variants[i].name, self.variants[used[0]].name
                ));
            }
        }
        Ok(line)
    }

    /// The variants a tuned line may take each of its spaces from, in the file's order:
    /// a space's own variant, or for a baseline the one that variant borrows it from.
    pub fn candidates(&self, line: &Tuned) -> Vec<(Space, Vec<usize>)> {
        let mut out: Vec<(Space, Vec<usize>)> = Vec::new();
        let mut add = |space: Space, i: usize| match out.iter_mut().find(|(s, _)| *s == space) {
            Some((_, from)) if !from.contains(&i) => from.push(i),
            Some(_) => {}
            None => out.push((space, vec![i])),
        };
        match &line.pick {
            Pick::From(picks) => {
                for &(space, v) in picks {
                    add(space, self.baseline(v, space).unwrap_or(v));
                }
            }
            Pick::Among(among) => {
                for &v in among {
                    let own = &self.variants[v].config.experiment.spaces;
                    for &space in own.iter().chain(&[Space::Identity, Space::Full]) {
                        if let Some(b) = self.baseline(v, space) {
                            add(space, b);
                        }
                    }
                }
            }
        }
        out.sort_by_key(|(space, _)| *space);
        out
    }

    /// Every variant a tuned line reads.
    fn sources(&self, line: &Tuned) -> Vec<usize> {
        let mut used: Vec<usize> = self
            .candidates(line)
            .into_iter()
            .flat_map(|(_, c)| c)
            .collect();
        used.sort();
        used.dedup();
        used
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

/// A sweep file that plays each tuned line's picks (`picks`: the line, and for each of its
/// spaces the variant it takes it from) on master seed `seed`: `text`'s base with that
/// seed, the variants picked from with only the spaces picked of them, and every tuned
/// line as `from`, so that settings chosen on one seed are judged on another.
pub fn judging_file(
    text: &str,
    picks: &[(&Tuned, Vec<(Space, &str)>)],
    seed: u64,
    origin: &str,
) -> Result<String> {
    let mut doc: toml::Table = toml::from_str(text).with_context(|| origin.to_string())?;
    let mut base = match doc.remove("base") {
        Some(toml::Value::Table(t)) => t,
        _ => toml::Table::new(),
    };
    let experiment = base
        .entry("experiment")
        .or_insert_with(|| toml::Value::Table(toml::Table::new()));
    if let toml::Value::Table(e) = experiment {
        e.insert("seed".into(), toml::Value::Integer(seed as i64));
    }
    let space_value = |s: Space| match s {
        Space::Pca(k) => toml::Value::Integer(k as i64),
        other => toml::Value::String(other.to_string()),
    };
    let mut variants = Vec::new();
    if let Some(toml::Value::Array(all)) = doc.remove("variant") {
        for item in all {
            let toml::Value::Table(mut table) = item else {
                continue;
            };
            let name = table.get("name").and_then(|n| n.as_str()).unwrap_or("");
            let mut spaces: Vec<Space> = picks
                .iter()
                .flat_map(|(_, p)| p.iter().filter(|(_, v)| *v == name).map(|(s, _)| *s))
                .collect();
            spaces.sort();
            spaces.dedup();
            if spaces.is_empty() {
                continue;
            }
            let experiment = table
                .entry("experiment")
                .or_insert_with(|| toml::Value::Table(toml::Table::new()));
            if let toml::Value::Table(e) = experiment {
                let k = spaces.iter().map(|&s| space_value(s)).collect();
                e.insert("k".into(), toml::Value::Array(k));
            }
            variants.push(toml::Value::Table(table));
        }
    }
    let tuned = picks
        .iter()
        .map(|(t, p)| {
            let from: toml::Table = p
                .iter()
                .map(|(s, v)| (s.to_string(), toml::Value::String(v.to_string())))
                .collect();
            let mut line = toml::Table::new();
            line.insert("name".into(), toml::Value::String(t.name.clone()));
            line.insert("note".into(), toml::Value::String(t.note.clone()));
            line.insert("from".into(), toml::Value::Table(from));
            toml::Value::Table(line)
        })
        .collect();
    let mut out = toml::Table::new();
    out.insert("base".into(), toml::Value::Table(base));
    out.insert("variant".into(), toml::Value::Array(variants));
    out.insert("tuned".into(), toml::Value::Array(tuned));
    let text = format!(
        "# The settings {origin}'s tuned lines picked, to be judged on master seed {seed}.\n\
         # Written by `mario-pca sweep picks`; run it with `mario-pca sweep run FILE`.\n\n{}",
        toml::to_string(&out)?
    );
    Sweep::from_toml(&text, "the judging file").context("the judging file does not read back")?;
    Ok(text)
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
    fn a_tuned_line_takes_each_space_from_its_variant_or_the_borrowed_baseline() {
        let text = format!(
            "{TEXT}\n[[tuned]]\nname = \"best\"\namong = [\"authors\", \"grid-5\"]\n\n\
             [[tuned]]\nname = \"picked\"\nfrom = {{ 4 = \"grid-5\", full = \"grid-5\" }}\n"
        );
        let sweep = Sweep::from_toml(&text, "s.toml").unwrap();
        let [best, picked] = [0, 1].map(|i| sweep.candidates(&sweep.tuned[i]));
        // The grid has no full state of its own: it borrows the authors'.
        assert_eq!(
            best,
            [
                (Space::Pca(2), vec![0, 1]),
                (Space::Pca(4), vec![0, 1]),
                (Space::Full, vec![0])
            ]
        );
        assert_eq!(picked, [(Space::Pca(4), vec![1]), (Space::Full, vec![0])]);

        let bad = |tuned: &str| {
            Sweep::from_toml(&format!("{TEXT}\n[[tuned]]\n{tuned}\n"), "s.toml")
                .unwrap_err()
                .to_string()
        };
        for (tuned, says) in [
            (
                "name = \"x\"\namong = [\"nope\"]",
                "`x`: \"nope\" is not a variant",
            ),
            (
                "name = \"x\"\nfrom = { 9 = \"authors\" }",
                "from.9: \"authors\" plays no 9",
            ),
            ("name = \"x\"\nfrom = { 11 = \"authors\" }", "`x`: from.11:"),
            ("name = \"x\"", "`x` needs one of from = "),
            (
                "name = \"authors\"\namong = [\"authors\"]",
                "already the name of a line",
            ),
            (
                "name = \"x\"\namong = [\"authors\"]\nextra = 1",
                "unknown key `extra`",
            ),
        ] {
            let e = bad(tuned);
            assert!(
                e.contains("s.toml: [[tuned]] 1: ") && e.contains(says),
                "{tuned}: {e}"
            );
        }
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
