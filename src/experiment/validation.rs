//! Range checks of a parsed configuration (and that the agent it names loads), and
//! finding the line of an offending key.

use toml::de::{DeTable, DeValue};

use crate::experiment::ExperimentConfig;
use crate::learn::agent::Agent;
use crate::learn::env::MAX_TIME_LIMIT;
use crate::learn::setup::DemoSource;

/// One value out of range.
#[derive(Clone, Debug, PartialEq)]
pub struct Problem {
    /// The dotted key, e.g. `learner.alpha`.
    pub key: String,
    /// For a list, which element.
    pub index: Option<usize>,
    /// The line in the file, when the value came from one.
    pub line: Option<usize>,
    pub message: String,
}

/// Every problem of `config`, without lines.
pub fn problems(config: &ExperimentConfig) -> Vec<Problem> {
    let mut out = Vec::new();
    let mut check = |ok: bool, key: &str, message: String| {
        if !ok {
            out.push(Problem {
                key: key.to_string(),
                index: None,
                line: None,
                message,
            });
        }
    };
    let e = &config.experiment;
    check(
        e.seed <= i64::MAX as u64,
        "experiment.seed",
        "must be at most 2^63 − 1 (TOML's largest integer)".into(),
    );
    for (key, value) in [
        ("experiment.trials", e.trials),
        ("experiment.episodes", e.episodes),
        ("experiment.window", e.window),
    ] {
        check(value >= 1, key, "must be at least 1".into());
    }
    check(
        !e.spaces.is_empty(),
        "experiment.k",
        "lists no state space".into(),
    );

    let ep = &config.episode;
    check(
        !ep.modes.is_empty(),
        "episode.modes",
        "lists no starting mode".into(),
    );
    check(
        ep.time_limit >= 1,
        "episode.time_limit",
        "must be at least 1 tick: every episode must end".into(),
    );
    check(
        ep.time_limit <= MAX_TIME_LIMIT,
        "episode.time_limit",
        format!("must be at most {MAX_TIME_LIMIT} ticks (an hour of game time)"),
    );
    for (name, weight) in ep.reward.entries() {
        check(
            weight.is_finite(),
            &format!("episode.reward.{name}"),
            format!("must be a finite number, not {weight}"),
        );
    }

    let l = &config.learner;
    for (name, message) in l.params().problems() {
        check(false, &format!("learner.{name}"), message);
    }
    let discretization = l.discretization.problem();
    check(
        discretization.is_none(),
        "learner.discretization",
        discretization.unwrap_or_default(),
    );

    let p = &config.pca;
    let files = p.source == DemoSource::Files;
    check(
        !files || !p.demos.is_empty(),
        "pca.source",
        "is \"files\" but pca.demos lists none".into(),
    );
    check(
        files || p.demos.is_empty(),
        "pca.demos",
        format!(
            "lists files, but they are only read with source = \"files\" (source is \"{}\")",
            p.source.word()
        ),
    );
    let agent = p.source == DemoSource::Agent;
    check(
        !agent || p.agent.is_some(),
        "pca.source",
        "is \"agent\" but pca.agent names no agent file".into(),
    );
    check(
        agent || p.agent.is_none(),
        "pca.agent",
        format!(
            "names an agent, but it is only read with source = \"agent\" (source is \"{}\")",
            p.source.word()
        ),
    );
    // Read here, not when the PCA is fitted, so that a file missing, damaged or of
    // another kind is reported with the configuration's name and line.
    if let (true, Some(path)) = (agent, &p.agent) {
        let loaded = Agent::load(path);
        check(
            loaded.is_ok(),
            "pca.agent",
            loaded.err().map(|e| e.to_string()).unwrap_or_default(),
        );
    }

    for (i, space) in e.spaces.iter().enumerate() {
        if e.spaces[..i].contains(space) {
            out.push(Problem {
                key: "experiment.k".into(),
                index: Some(i),
                line: None,
                message: format!("lists {space} twice"),
            });
        }
    }
    out
}

/// Fill in the line of each problem whose key is in `text`.
pub fn locate(problems: &mut [Problem], text: &str) {
    let Ok(doc) = DeTable::parse(text) else {
        return;
    };
    for p in problems {
        p.line = span_of(doc.get_ref(), &p.key, p.index)
            .map(|start| text[..start].matches('\n').count() + 1);
    }
}

/// Fill in the line of each problem from the first of `tables` (ways into the parsed
/// `text`, each a list of keys and array positions from its root) that holds its key:
/// a sweep's variant, then its base.
pub fn locate_in(problems: &mut [Problem], text: &str, tables: &[&[(&str, Option<usize>)]]) {
    let Ok(doc) = DeTable::parse(text) else {
        return;
    };
    let find = |path: &[(&str, Option<usize>)]| {
        let mut table = doc.get_ref();
        for &(key, index) in path {
            table = match (table.get(key)?.get_ref(), index) {
                (DeValue::Table(t), None) => t,
                (DeValue::Array(items), Some(i)) => match items.get(i)?.get_ref() {
                    DeValue::Table(t) => t,
                    _ => return None,
                },
                _ => return None,
            };
        }
        Some(table)
    };
    for p in problems {
        p.line = tables
            .iter()
            .filter_map(|path| span_of(find(path)?, &p.key, p.index))
            .next()
            .map(|start| text[..start].matches('\n').count() + 1);
    }
}

/// Where the value of a dotted key (or one element of it) starts.
fn span_of(table: &DeTable<'_>, key: &str, index: Option<usize>) -> Option<usize> {
    let (head, rest) = match key.split_once('.') {
        Some((head, rest)) => (head, Some(rest)),
        None => (key, None),
    };
    let value = table.get(head)?;
    match (rest, value.get_ref()) {
        (Some(rest), DeValue::Table(inner)) => span_of(inner, rest, index),
        (Some(_), _) => None,
        (None, DeValue::Array(items)) if index.is_some() => Some(items.get(index?)?.span().start),
        (None, _) => Some(value.span().start),
    }
}

/// The problems, one a line, as `origin:line: key: message`.
pub fn describe(origin: &str, problems: &[Problem]) -> String {
    problems
        .iter()
        .map(|p| match p.line {
            Some(line) => format!("{origin}:{line}: {}: {}", p.key, p.message),
            None => format!("{origin}: {}: {}", p.key, p.message),
        })
        .collect::<Vec<_>>()
        .join("\n")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn problems_name_the_key_and_its_line() {
        let text = "[experiment]\ntrials = 0\nk = [1, 2, 1]\n\n[learner]\nalpha = 0.0\n\
                    discretization = { kind = \"tiles\", tilings = 0, bins = 4 }\n";
        let err = ExperimentConfig::from_toml(text, "x.toml")
            .unwrap_err()
            .to_string();
        let lines: Vec<&str> = err.lines().collect();
        assert_eq!(
            lines,
            [
                "x.toml:2: experiment.trials: must be at least 1",
                "x.toml:6: learner.alpha: is 0; it must be in (0, 1]",
                "x.toml:7: learner.discretization: tilings must be 1 to 64, not 0",
                "x.toml:3: experiment.k: lists 1 twice",
            ]
        );
    }

    #[test]
    fn limits_that_would_never_end_an_episode_or_drop_a_trace_are_refused() {
        let text = "[episode]\ntime_limit = 0\n\n[learner]\ntrace_cutoff = 0.0\nepsilon = 2\n";
        let err = ExperimentConfig::from_toml(text, "x.toml")
            .unwrap_err()
            .to_string();
        let lines: Vec<&str> = err.lines().collect();
        assert_eq!(
            lines,
            [
                "x.toml:2: episode.time_limit: must be at least 1 tick: every episode must end",
                "x.toml:6: learner.epsilon: is 2; it must be in [0, 1]",
                "x.toml:5: learner.trace_cutoff: is 0; it must be in (0, 1)",
            ]
        );
    }

    #[test]
    fn a_valid_configuration_has_no_problems() {
        assert!(problems(&ExperimentConfig::default()).is_empty());
    }
}
