//! The experiment runner with a stand-in learner: results do not depend on threads,
//! shards or interruptions; folders of other configurations are refused.

use std::collections::BTreeMap;
use std::path::Path;
use std::sync::atomic::{AtomicUsize, Ordering};

use anyhow::bail;
use mario_pca::experiment::{
    EpisodeRecord, ExperimentConfig, Job, Loadings, RunOptions, Shard, Space, merge, run_experiment,
};
use mario_pca::learn::agent::EpisodeOutcome;
use mario_pca::learn::features::{FEATURE_NAMES, N_FEATURES};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn config() -> ExperimentConfig {
    let mut c = ExperimentConfig::default();
    c.experiment.trials = 3;
    c.experiment.episodes = 40;
    c.experiment.window = 15;
    c.experiment.spaces = vec![Space::Pca(1), Space::Pca(4), Space::Full];
    c
}

/// A stand-in learner, deterministic in (space, trial, seed, episode): noise from the
/// trial's seed plus a trend that rises faster for larger k.
fn fake_trial(
    config: &ExperimentConfig,
    job: &Job,
    report: &mut dyn FnMut(&EpisodeRecord),
) -> anyhow::Result<()> {
    let mut rng = ChaCha8Rng::seed_from_u64(job.seed);
    let k = match job.space {
        Space::Pca(k) => k as f64,
        Space::Identity => 9.5,
        Space::Full => 10.0,
    };
    for episode in 0..config.experiment.episodes {
        let noise: f64 = rng.random_range(-100.0..100.0);
        report(&EpisodeRecord {
            episode,
            outcome: EpisodeOutcome {
                reward: -500.0 + k * f64::from(episode) + noise,
                win: rng.random_bool(0.1),
                distance: rng.random_range(0.0..4000.0f32),
                kills: rng.random_range(0..5),
                coins: rng.random_range(0..20),
                ticks: rng.random_range(100..3000),
                states: 10 * (episode + 1) * k as u32,
                dims: k.min(9.0) as u8,
            },
        });
        std::thread::yield_now();
    }
    Ok(())
}

fn options(threads: usize) -> RunOptions {
    RunOptions {
        threads: Some(threads),
        ..RunOptions::default()
    }
}

/// Every file of a results folder but `run.json`, by relative path.
fn outputs(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    let mut files = BTreeMap::new();
    for sub in ["", "trials"] {
        for entry in std::fs::read_dir(dir.join(sub)).unwrap() {
            let path = entry.unwrap().path();
            let name = path.strip_prefix(dir).unwrap().display().to_string();
            if path.is_file() && name != "run.json" {
                files.insert(name, std::fs::read(&path).unwrap());
            }
        }
    }
    files
}

fn text(dir: &Path, name: &str) -> String {
    std::fs::read_to_string(dir.join(name)).unwrap()
}

fn loadings() -> Loadings {
    let mut components = [[0.0; N_FEATURES]; N_FEATURES];
    for (c, row) in components.iter_mut().enumerate() {
        row[c] = 1.0;
    }
    Loadings {
        components,
        explained: [1.0 / N_FEATURES as f64; N_FEATURES],
        names: FEATURE_NAMES,
    }
}

#[test]
fn a_run_writes_every_output_in_job_order() {
    let dir = tempfile::tempdir().unwrap();
    let c = config();
    let report =
        run_experiment(&c, dir.path(), &options(2), Some(&loadings()), fake_trial).unwrap();
    assert!(report.complete);
    assert_eq!((report.trials_total, report.trials_this_time), (9, 9));

    let episodes = text(dir.path(), "episodes.csv");
    let mut lines = episodes.lines();
    assert_eq!(
        lines.next(),
        Some("k,trial,episode,reward,win,distance,kills,coins,ticks,states,dims")
    );
    let keys: Vec<(String, String, String)> = lines
        .map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            (f[0].into(), f[1].into(), f[2].into())
        })
        .collect();
    assert_eq!(keys.len(), 3 * 3 * 40);
    assert_eq!(keys[0], ("1".into(), "0".into(), "0".into()));
    assert_eq!(keys[40], ("1".into(), "1".into(), "0".into()));
    assert_eq!(
        keys.last().unwrap(),
        &("full".into(), "2".into(), "39".into())
    );

    // Windows of 15 over 40 episodes: 0-14, 15-29, 30-39.
    let summary = text(dir.path(), "summary.csv");
    let rows: Vec<&str> = summary.lines().skip(1).collect();
    assert_eq!(rows.len(), 3 * 3);
    assert!(rows[2].starts_with("1,30,39,3,"), "{}", rows[2]);
    assert!(rows[8].starts_with("full,30,39,3,"), "{}", rows[8]);

    let curves = text(dir.path(), "curves.svg");
    assert!(curves.starts_with("<svg"));
    assert_eq!(curves.matches("<polyline").count(), 3);
    for legend in [">k = 1<", ">k = 4<", ">full state<"] {
        assert!(curves.contains(legend), "{legend}");
    }
    assert!(!curves.contains("NaN"));
    assert!(text(dir.path(), "loadings.svg").starts_with("<svg"));
    assert_eq!(
        ExperimentConfig::load(&dir.path().join("config.toml")).unwrap(),
        c
    );
    let run: serde_json::Value = serde_json::from_str(&text(dir.path(), "run.json")).unwrap();
    assert_eq!(run["config_hash"], format!("{:016x}", c.hash()));
    assert!(run["wall_seconds"].is_number());
}

#[test]
fn the_thread_count_does_not_change_the_results() {
    let (one, two) = (tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap());
    run_experiment(&config(), one.path(), &options(1), None, fake_trial).unwrap();
    run_experiment(&config(), two.path(), &options(2), None, fake_trial).unwrap();
    assert_eq!(outputs(one.path()), outputs(two.path()));
}

#[test]
fn shards_merged_give_the_unsharded_run() {
    let root = tempfile::tempdir().unwrap();
    let whole = root.path().join("whole");
    run_experiment(
        &config(),
        &whole,
        &options(2),
        Some(&loadings()),
        fake_trial,
    )
    .unwrap();

    let shards: Vec<_> = (0..4)
        .map(|i| root.path().join(format!("shard-{i}")))
        .collect();
    for (i, dir) in shards.iter().enumerate() {
        let opts = RunOptions {
            shard: Shard { index: i, count: 4 },
            ..options(1)
        };
        let report = run_experiment(&config(), dir, &opts, Some(&loadings()), fake_trial).unwrap();
        assert!(!report.complete);
        assert!(
            !dir.join("episodes.csv").exists(),
            "a shard alone has no outputs"
        );
    }
    let err = merge(&shards[..3], &root.path().join("partial")).unwrap_err();
    // Jobs 3 and 7 (k 4 trial 0, k full trial 1) are the fourth shard's.
    assert!(
        err.to_string().contains("2 of 9 trials")
            && err.to_string().contains("k 4: trials 0; k full: trials 1"),
        "{err}"
    );

    let merged = root.path().join("merged");
    let report = merge(&shards, &merged).unwrap();
    assert!(report.complete);
    assert_eq!(outputs(&merged), outputs(&whole));
    // Merging into one of the shards works too.
    merge(&shards, &shards[0]).unwrap();
    assert_eq!(outputs(&shards[0]), outputs(&whole));
}

#[test]
fn a_run_stopped_part_way_resumes_to_the_same_results() {
    let root = tempfile::tempdir().unwrap();
    let whole = root.path().join("whole");
    run_experiment(&config(), &whole, &options(2), None, fake_trial).unwrap();

    // A learner that fails once four trials have finished, as a crash would.
    let dir = root.path().join("stopped");
    let finished = AtomicUsize::new(0);
    let failing = |c: &ExperimentConfig, job: &Job, report: &mut dyn FnMut(&EpisodeRecord)| {
        if finished.load(Ordering::SeqCst) >= 4 {
            bail!("killed");
        }
        fake_trial(c, job, report)?;
        finished.fetch_add(1, Ordering::SeqCst);
        Ok(())
    };
    let err = run_experiment(&config(), &dir, &options(1), None, failing).unwrap_err();
    assert!(format!("{err:#}").contains("killed"), "{err:#}");
    assert_eq!(std::fs::read_dir(dir.join("trials")).unwrap().count(), 4);
    assert!(!dir.join("episodes.csv").exists());

    // A panic in the middle of a trial (as Ctrl-C would, mid-episode) loses only that trial.
    let panicking = |c: &ExperimentConfig, job: &Job, report: &mut dyn FnMut(&EpisodeRecord)| {
        if job.space == Space::Full && job.trial == 1 {
            let mut n = 0;
            fake_trial(c, job, &mut |r| {
                n += 1;
                assert!(n < 20, "interrupted");
                report(r)
            })?;
        }
        fake_trial(c, job, report)
    };
    let run =
        std::panic::catch_unwind(|| run_experiment(&config(), &dir, &options(1), None, panicking));
    assert!(run.is_err());

    let report = run_experiment(&config(), &dir, &options(2), None, fake_trial).unwrap();
    assert!(report.complete);
    assert!(report.trials_this_time < 9 - 4);
    assert_eq!(outputs(&dir), outputs(&whole));

    // run.json keeps every sitting, the one cut short too: what each played, on what.
    let run: serde_json::Value = serde_json::from_str(&text(&dir, "run.json")).unwrap();
    let history = run["history"].as_array().unwrap();
    let trials: Vec<u64> = history
        .iter()
        .map(|s| s["trials"].as_u64().unwrap())
        .collect();
    assert_eq!(trials.len(), 3, "{run}");
    assert_eq!(trials[0], 4);
    assert_eq!(
        trials.iter().sum::<u64>(),
        9,
        "every trial counted once: {trials:?}"
    );
    assert_eq!(history[2]["threads"], 2);
    assert!(history[0]["machine"].as_str().unwrap().ends_with(" cores"));
    let total: f64 = history
        .iter()
        .map(|s| s["wall_seconds"].as_f64().unwrap())
        .sum();
    // serde_json's default float parsing may be one ulp off what was written.
    let recorded = run["total_wall_seconds"].as_f64().unwrap();
    assert!(
        (recorded - total).abs() <= 1e-9 * total.max(1.0),
        "{recorded} vs {total}"
    );
}

#[test]
fn a_folder_grows_with_more_trials_and_spaces() {
    let root = tempfile::tempdir().unwrap();
    let fresh = root.path().join("fresh");
    run_experiment(&config(), &fresh, &options(2), None, fake_trial).unwrap();

    let dir = root.path().join("grown");
    let mut small = config();
    small.experiment.trials = 2;
    small.experiment.spaces = vec![Space::Pca(1), Space::Full];
    run_experiment(&small, &dir, &options(2), None, fake_trial).unwrap();
    let report = run_experiment(&config(), &dir, &options(2), None, fake_trial).unwrap();
    assert_eq!(report.trials_this_time, 9 - 4);
    assert_eq!(outputs(&dir), outputs(&fresh));
}

#[test]
fn a_folder_of_another_configuration_is_refused() {
    let root = tempfile::tempdir().unwrap();
    let dir = root.path().join("run");
    run_experiment(&config(), &dir, &options(2), None, fake_trial).unwrap();
    let mut other = config();
    other.learner.alpha = 0.5;
    let err = run_experiment(&other, &dir, &options(2), None, fake_trial).unwrap_err();
    assert!(
        err.to_string()
            .contains("holds results of another configuration"),
        "{err}"
    );
    let mut longer = config();
    longer.experiment.episodes = 41;
    assert!(run_experiment(&longer, &dir, &options(2), None, fake_trial).is_err());

    let elsewhere = root.path().join("other");
    run_experiment(&other, &elsewhere, &options(2), None, fake_trial).unwrap();
    let err = merge(&[dir, elsewhere], &root.path().join("merged")).unwrap_err();
    assert!(
        err.to_string().contains("different configurations"),
        "{err}"
    );
}

#[test]
fn a_changed_input_file_or_rules_version_is_refused_saying_what_changed() {
    let root = tempfile::tempdir().unwrap();
    let level = root.path().join("level.txt");
    std::fs::write(&level, "one level").unwrap();
    let mut with_level = config();
    with_level.episode.level_file = Some(level.clone());
    let dir = root.path().join("run");
    run_experiment(&with_level, &dir, &options(2), None, fake_trial).unwrap();
    // The same contents under another name are the same configuration.
    let moved = root.path().join("moved.txt");
    std::fs::copy(&level, &moved).unwrap();
    let mut renamed = with_level.clone();
    renamed.episode.level_file = Some(moved);
    run_experiment(&renamed, &dir, &options(2), None, fake_trial).unwrap();

    std::fs::write(&level, "another level").unwrap();
    let err = run_experiment(&with_level, &dir, &options(2), None, fake_trial).unwrap_err();
    let err = err.to_string();
    assert!(
        err.contains("the contents of the input files changed") && err.contains("level.txt"),
        "{err}"
    );
    assert!(!err.contains("rules"), "{err}");

    // A trial of an earlier version of the rules.
    std::fs::write(&level, "one level").unwrap();
    let trial = dir.join("trials/k1-t00000.csv");
    let text = std::fs::read_to_string(&trial).unwrap();
    let rules = format!("rules={}", mario_pca::RULES_VERSION);
    assert!(text.contains(&rules), "{text}");
    std::fs::write(&trial, text.replacen(&rules, "rules=0", 1)).unwrap();
    let err = run_experiment(&with_level, &dir, &options(2), None, fake_trial).unwrap_err();
    assert!(
        err.to_string().contains(&format!(
            "rules version 0 there, {} in this program",
            mario_pca::RULES_VERSION
        )),
        "{err}"
    );
    let err = merge(std::slice::from_ref(&dir), &root.path().join("merged")).unwrap_err();
    assert!(err.to_string().contains("rules version 0"), "{err}");

    // A trial file of the format before the rules version was recorded.
    let first = text.lines().next().unwrap();
    std::fs::write(
        &trial,
        text.replacen(first, "# mario-pca-trial v1 trial_hash=00", 1),
    )
    .unwrap();
    let err = run_experiment(&with_level, &dir, &options(2), None, fake_trial).unwrap_err();
    assert!(err.to_string().contains("an older mario-pca (v1)"), "{err}");
}

#[test]
fn a_learner_that_skips_episodes_is_an_error() {
    let dir = tempfile::tempdir().unwrap();
    let short = |c: &ExperimentConfig, job: &Job, report: &mut dyn FnMut(&EpisodeRecord)| {
        fake_trial(c, job, &mut |r| {
            if r.episode != 7 {
                report(r)
            }
        })
    };
    let err = run_experiment(&config(), dir.path(), &options(1), None, short).unwrap_err();
    assert!(err.to_string().contains("out of order"), "{err}");
}
