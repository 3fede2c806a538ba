//! `mario-pca sweep` end to end: variants run into one folder, resumed, sharded and
//! merged, and judged on the paper's claims.

use std::path::Path;
use std::process::{Command, Output};

fn mario_pca(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_mario-pca"))
        .args(args)
        .output()
        .unwrap()
}

fn ok(out: Output) -> (String, String) {
    let (stdout, stderr) = (
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    );
    assert!(out.status.success(), "{stderr}");
    (stdout, stderr)
}

/// Two variants of 2 trials × 4 short episodes: the default tile coding with its two
/// baselines (identity and the full state), and a grid compared with that full state.
const SWEEP: &str = r#"
[base.experiment]
trials = 2
episodes = 4
window = 2
k = [1, 2]

[base.episode]
time_limit = 200

[[variant]]
name = "tiles"
note = "the defaults"
experiment.k = [1, 2, "identity", "full"]

[[variant]]
name = "grid"
learner.discretization = { kind = "grid", bins = 5 }
"#;

fn write_sweep(dir: &Path, text: &str) -> String {
    let path = dir.join("tiny.toml");
    std::fs::write(&path, text).unwrap();
    path.to_str().unwrap().to_string()
}

fn run(file: &str, out: &Path, extra: &[&str]) -> String {
    let mut args = vec!["sweep", "run", file, "--out", out.to_str().unwrap()];
    args.extend_from_slice(extra);
    ok(mario_pca(&args)).1
}

#[test]
fn a_sweep_runs_each_variant_into_its_folder_resumes_and_is_judged() {
    let dir = tempfile::tempdir().unwrap();
    let file = write_sweep(dir.path(), SWEEP);
    let out = dir.path().join("out");

    // A first pass of one trial each, then the rest: trial 0 is the same trial in both.
    let first = run(&file, &out, &["--trials", "1", "--threads", "2"]);
    assert!(first.contains("variant 2 of 2: grid"), "{first}");
    let rest = run(&file, &out, &[]);
    assert!(rest.contains("played 4 trials"), "{rest}");
    assert!(rest.contains("played 2 trials"), "{rest}");
    for name in ["tiles", "grid"] {
        let episodes = std::fs::read_to_string(out.join(name).join("episodes.csv")).unwrap();
        assert!(episodes.starts_with("k,trial,episode,"), "{name}");
    }
    let again = run(&file, &out, &[]);
    assert_eq!(again.matches("played 0 trials").count(), 2, "{again}");
    // A first pass again, after the full run: the folders keep their outputs of both trials.
    let episodes = std::fs::read(out.join("grid/episodes.csv")).unwrap();
    let capped = run(&file, &out, &["--trials", "1"]);
    assert_eq!(
        capped
            .matches("its first 1 trials are finished; left as it is")
            .count(),
        2,
        "{capped}"
    );
    assert!(std::fs::read(out.join("grid/episodes.csv")).unwrap() == episodes);

    // Trial 0 of both variants has the same seed: the same levels, paired.
    let seed = |name: &str| {
        let text = std::fs::read_to_string(out.join(name).join("trials/k1-t00000.csv")).unwrap();
        text.lines()
            .next()
            .unwrap()
            .rsplit("seed=")
            .next()
            .unwrap()
            .to_string()
    };
    assert_eq!(seed("tiles"), seed("grid"));

    let (table, _) = ok(mario_pca(&["sweep", "table", out.to_str().unwrap()]));
    assert!(table.contains("| tiles | full | 2 | **"), "{table}");
    assert!(table.contains("| grid | full | 2 | **"), "{table}");
    assert!(
        !table.contains("| k = 9 |"),
        "no k = 9 to judge against: {table}"
    );
    assert!(table.contains("no k = 4"), "claim 2 needs k = 4: {table}");
    let csv = std::fs::read_to_string(out.join("claims.csv")).unwrap();
    assert!(csv.starts_with("variant,against,claim,holds,k,statistic,value,low,high,pass,p\n"));
    assert!(csv.contains("\ngrid,full,1,"), "{csv}");
    let md = std::fs::read_to_string(out.join("claims.md")).unwrap();
    assert!(table.starts_with(&md), "claims.md is the table printed");
    // What each variant took: two sittings played trials (the third found none to play).
    for (name, trials) in [("tiles", "8"), ("grid", "4")] {
        let row = md
            .lines()
            .find(|l| l.starts_with(&format!("| {name} | {trials} | ")))
            .unwrap_or_else(|| panic!("no wall-time row of {name}: {md}"));
        let cells: Vec<&str> = row.split('|').map(str::trim).collect();
        assert!(cells[3].ends_with(" h"), "{row}");
        assert_eq!(cells[4], "2", "{row}");
        assert!(cells[6].ends_with(" cores"), "{row}");
    }
    // A folder whose first sitting predates run.json's history (and sitting records):
    // its trials are counted apart from those the history accounts for.
    std::fs::remove_dir_all(out.join("grid/sittings")).unwrap();
    let run_json = out.join("grid/run.json");
    let mut run: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&run_json).unwrap()).unwrap();
    run["history"].as_array_mut().unwrap().remove(0);
    std::fs::write(&run_json, run.to_string()).unwrap();
    let (table, _) = ok(mario_pca(&["sweep", "table", out.to_str().unwrap()]));
    assert!(table.contains("| grid | 2 of 4 | "), "{table}");
    assert!(out.join("figures/grid.svg").exists());

    // One figure of lines from both variants, named by variant and space.
    let svg = dir.path().join("lines.svg");
    let figure = |lines: &[&str]| {
        let mut args = vec!["sweep", "figure", out.to_str().unwrap()];
        for l in lines {
            args.extend(["--line", l]);
        }
        args.extend(["--out", svg.to_str().unwrap()]);
        mario_pca(&args)
    };
    ok(figure(&[
        "tiles:2",
        "grid:2",
        "tiles:identity",
        "tiles:full",
    ]));
    let text = std::fs::read_to_string(&svg).unwrap();
    for label in [
        "tiles, k = 2",
        "grid, k = 2",
        "tiles, identity",
        "tiles, full",
    ] {
        assert!(text.contains(label), "{label}");
    }
    // The baselines keep their own colours.
    assert!(text.contains(r##"stroke="#7f7f7f""##) && text.contains(r##"stroke="#222222""##));
    let bad = figure(&["grid:full"]);
    assert!(!bad.status.success());
    assert!(String::from_utf8_lossy(&bad.stderr).contains("no finished trial of full in `grid`"));
}

#[test]
fn a_sharded_sweep_merges_into_what_one_run_makes() {
    let dir = tempfile::tempdir().unwrap();
    let file = write_sweep(dir.path(), SWEEP);
    let whole = dir.path().join("whole");
    run(&file, &whole, &["--only", "grid,tiles"]);
    let shards: Vec<_> = (0..2).map(|i| dir.path().join(format!("s{i}"))).collect();
    for (i, s) in shards.iter().enumerate() {
        run(&file, s, &["--shard", &format!("{i}/2")]);
    }
    let merged = dir.path().join("merged");
    ok(mario_pca(&[
        "sweep",
        "merge",
        shards[0].to_str().unwrap(),
        shards[1].to_str().unwrap(),
        "--out",
        merged.to_str().unwrap(),
    ]));
    for name in ["tiles", "grid"] {
        let read = |d: &Path| std::fs::read(d.join(name).join("episodes.csv")).unwrap();
        assert!(read(&whole) == read(&merged), "{name}");
    }
}

#[test]
fn a_bad_variant_is_named_with_its_line_and_nothing_runs() {
    let dir = tempfile::tempdir().unwrap();
    let file = write_sweep(dir.path(), &SWEEP.replace("bins = 5", "bins = 0"));
    let out = dir.path().join("out");
    let run = mario_pca(&["sweep", "run", &file, "--out", out.to_str().unwrap()]);
    assert!(!run.status.success());
    let err = String::from_utf8_lossy(&run.stderr);
    assert!(
        err.contains(
            "tiny.toml (variant `grid`):18: learner.discretization: bins must be at least 1"
        ),
        "{err}"
    );
    assert!(
        !out.exists(),
        "nothing is written for a sweep that cannot run"
    );

    let only = mario_pca(&[
        "sweep",
        "run",
        &write_sweep(dir.path(), SWEEP),
        "--only",
        "nope",
    ]);
    assert!(!only.status.success());
    assert!(String::from_utf8_lossy(&only.stderr).contains("no variant is named `nope`"));
    let table = mario_pca(&["sweep", "table", dir.path().to_str().unwrap()]);
    assert!(!table.status.success());
    assert!(String::from_utf8_lossy(&table.stderr).contains("not a sweep folder"));
}

/// Each trial's mean of one column (3: reward, 5: distance) of a space, from a results
/// folder's episodes.csv.
fn trial_means(dir: &Path, k: &str, column: usize) -> Vec<f64> {
    let text = std::fs::read_to_string(dir.join("episodes.csv")).unwrap();
    let mut sums: Vec<(f64, f64)> = Vec::new();
    for line in text.lines().skip(1) {
        let f: Vec<&str> = line.split(',').collect();
        if f[0] != k {
            continue;
        }
        let t: usize = f[1].parse().unwrap();
        if sums.len() <= t {
            sums.resize(t + 1, (0.0, 0.0));
        }
        sums[t].0 += f[column].parse::<f64>().unwrap();
        sums[t].1 += 1.0;
    }
    sums.iter().map(|(s, n)| s / n).collect()
}

#[test]
fn spaces_of_different_variants_compare_on_paired_trials() {
    let dir = tempfile::tempdir().unwrap();
    let other = "\n[[variant]]\nname = \"longer\"\nepisode.time_limit = 150\n\
                 \n[[variant]]\nname = \"kills\"\nepisode.reward.reading = \"kills\"\n";
    let file = write_sweep(dir.path(), &format!("{SWEEP}{other}"));
    let out = dir.path().join("out");
    run(&file, &out, &[]);
    let csv = dir.path().join("compare.csv");
    let compare_on = |measure: &str, against: &str, lines: &[&str]| {
        let mut args = vec![
            "sweep",
            "compare",
            out.to_str().unwrap(),
            "--against",
            against,
        ];
        for l in lines {
            args.extend(["--line", l]);
        }
        args.extend(["--csv", csv.to_str().unwrap(), "--measure", measure]);
        mario_pca(&args)
    };
    let compare = |against: &str, lines: &[&str]| compare_on("reward", against, lines);
    let (table, _) = ok(compare("tiles:2", &["grid:2", "tiles:1"]));
    assert!(table.contains("paired differences from tiles:2"), "{table}");
    assert!(table.contains(" grid:2       2   "), "{table}");

    // The episodes are fewer than the span, so each difference is over whole trials:
    // trial by trial, grid's mean reward minus tiles'.
    let paired_mean = |column: usize| {
        let (grid, tiles) = (
            trial_means(&out.join("grid"), "2", column),
            trial_means(&out.join("tiles"), "2", column),
        );
        (grid[0] - tiles[0] + grid[1] - tiles[1]) / 2.0
    };
    let want = paired_mean(3);
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut rows = text.lines();
    assert!(
        rows.next()
            .unwrap()
            .starts_with("line,against,trials,span,first_diff,")
    );
    let row: Vec<&str> = rows.next().unwrap().split(',').collect();
    assert_eq!(&row[..4], ["grid:2", "tiles:2", "2", "4"]);
    let got: f64 = row[4].parse().unwrap();
    assert!((got - want).abs() < 1e-9, "{got} against {want}");
    assert!(rows.next().unwrap().starts_with("tiles:1,tiles:2,2,4,"));

    // `--against NAME`: each line against its own space in that variant.
    let (table, _) = ok(compare("tiles", &["grid:1", "grid:2"]));
    assert!(
        table.contains("paired differences from its baseline"),
        "{table}"
    );
    let text = std::fs::read_to_string(&csv).unwrap();
    let rows: Vec<&str> = text.lines().skip(1).collect();
    assert!(rows[0].starts_with("grid:1,tiles:1,2,4,"), "{text}");
    assert!(
        rows[1].starts_with(&format!("grid:2,tiles:2,2,4,{got},")),
        "{text}"
    );

    // Another reading of the reward pays for other things, so those variants compare on
    // what does not depend on it: the distance reached (or the levels won).
    let (table, _) = ok(compare_on("distance", "tiles:2", &["grid:2", "kills:2"]));
    assert!(
        table.contains("mean distance reached per episode (pixels), space minus tiles:2"),
        "{table}"
    );
    let text = std::fs::read_to_string(&csv).unwrap();
    let rows: Vec<&str> = text.lines().collect();
    let header: Vec<&str> = rows[0].split(',').collect();
    assert_eq!(
        header[14..17],
        ["episodes_to_target", "measure", "t90_own"],
        "{text}"
    );
    let row: Vec<&str> = rows[1].split(',').collect();
    assert_eq!(row.len(), header.len());
    let got: f64 = row[4].parse().unwrap();
    // Distances are f32: printed to their shortest form, read back as f64.
    assert!((got - paired_mean(5)).abs() < 1e-3, "{got}");
    assert_eq!(row[15], "distance");
    assert!(rows[2].starts_with("kills:2,tiles:2,2,4,"), "{text}");
    let bad = compare_on("score", "tiles:2", &["grid:2"]);
    assert!(String::from_utf8_lossy(&bad.stderr).contains("`score` is not a measure"));

    // Trials of another episode setting play other levels: no pairing.
    let bad = compare("tiles:2", &["longer:2"]);
    assert!(!bad.status.success());
    let err = String::from_utf8_lossy(&bad.stderr);
    assert!(
        err.contains("--line longer:2: its trials play other levels"),
        "{err}"
    );
    // Against identity, the authors' baseline.
    let (table, _) = ok(compare("tiles:identity", &["tiles:2", "tiles:full"]));
    assert!(
        table.contains("paired differences from tiles:identity"),
        "{table}"
    );
    let text = std::fs::read_to_string(&csv).unwrap();
    assert!(text.contains("\ntiles:full,tiles:identity,2,4,"), "{text}");
    let bad = compare("tiles:2", &["grid:full"]);
    assert!(String::from_utf8_lossy(&bad.stderr).contains("no finished trial of full in `grid`"));
}

#[test]
fn a_line_is_compared_on_the_trials_it_shares_with_a_longer_baseline() {
    let dir = tempfile::tempdir().unwrap();
    let file = write_sweep(dir.path(), SWEEP);
    let out = dir.path().join("out");
    run(&file, &out, &["--trials", "1"]);
    run(&file, &out, &["--only", "tiles"]);
    let csv = dir.path().join("compare.csv");
    ok(mario_pca(&[
        "sweep",
        "compare",
        out.to_str().unwrap(),
        "--against",
        "tiles:2",
        "--line",
        "grid:2",
        "--measure",
        "distance",
        "--csv",
        csv.to_str().unwrap(),
    ]));
    let text = std::fs::read_to_string(&csv).unwrap();
    let row: Vec<&str> = text.lines().nth(1).unwrap().split(',').collect();
    assert_eq!(&row[..3], ["grid:2", "tiles:2", "1"], "{text}");
    // The target is 90 % of the baseline's level in trial 0, the one grid has, not over
    // both of the baseline's trials (an episode is shorter than the span: the whole trial).
    let tiles = trial_means(&out.join("tiles"), "2", 5);
    assert_eq!(tiles.len(), 2);
    let target: f64 = row[13].parse().unwrap();
    assert!((target - 0.9 * tiles[0]).abs() < 1e-3, "{target} {tiles:?}");
}

/// Three trials of 24 episodes at k = 1, 4, 9 and the full state, and a grid without a
/// full state of its own.
const TWO_BASELINES: &str = r#"
[base.experiment]
trials = 3
episodes = 24
window = 4
k = [1, 4, 9]

[base.episode]
time_limit = 150

[[variant]]
name = "tiles"
experiment.k = [1, 4, 9, "full"]

[[variant]]
name = "grid"
learner.discretization = { kind = "grid", bins = 5 }
"#;

#[test]
fn the_table_judges_every_claim_against_the_full_state_and_k_nine() {
    let dir = tempfile::tempdir().unwrap();
    let file = write_sweep(dir.path(), TWO_BASELINES);
    let out = dir.path().join("out");
    run(&file, &out, &[]);
    let (table, _) = ok(mario_pca(&["sweep", "table", out.to_str().unwrap()]));
    // A row per variant and baseline; the grid's full state is the tiles'.
    let rows: Vec<&str> = table
        .lines()
        .filter(|l| l.starts_with("| tiles |") || l.starts_with("| grid |"))
        .collect();
    let heads: Vec<String> = rows
        .iter()
        .map(|r| r.split('|').take(4).collect::<Vec<_>>().join("|"))
        .collect();
    assert_eq!(
        heads[..4],
        [
            "| tiles | full | 3 ",
            "| tiles | k = 9 | 3 ",
            "| grid | full | 3 ",
            "| grid | k = 9 | 3 "
        ],
        "{table}"
    );
    // Each cell says where its claim holds, and claim 4 is given once per variant.
    for row in &rows[..4] {
        let cells: Vec<&str> = row.split(" | ").collect();
        for claim in &cells[3..5] {
            assert!(claim.contains("holds at "), "{row}");
        }
    }
    assert!(rows[1].trim_end().ends_with("| ″ |"), "{}", rows[1]);
    assert!(rows[1].contains("**n/a**: no k in 6–9"), "{}", rows[1]);
    for against in ["full", "k = 9"] {
        for claim in 1..=3 {
            let words = format!("- Against {against}, claim {claim}: ");
            assert!(table.contains(&words), "{words}: {table}");
        }
    }

    let csv = std::fs::read_to_string(out.join("claims.csv")).unwrap();
    let rows: Vec<Vec<&str>> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect())
        .collect();
    assert!(rows.iter().all(|r| r.len() == 11), "{csv}");
    for variant in ["tiles", "grid"] {
        // Against k = 9, claim 3 has no k in 6–8 to test.
        for (against, claim, has) in [
            ("full", "1", true),
            ("full", "2", true),
            ("full", "3", true),
            ("9", "1", true),
            ("9", "2", true),
            ("9", "3", false),
        ] {
            assert_eq!(
                rows.iter().any(|r| r[..3] == [variant, against, claim]),
                has,
                "claim {claim} of {variant} against {against}: {csv}"
            );
        }
        assert!(rows.iter().any(|r| r[..3] == [variant, "", "4"]), "{csv}");
    }
    // Against k = 9, k = 9 is never tested; every tested row has a p-value in [0, 1]
    // that decides as its interval does, and every other row has none.
    for r in &rows {
        let (k, pass, p) = (r[4], r[9], r[10]);
        if r[1] == "9" && !pass.is_empty() {
            assert_ne!(k, "9", "{r:?}");
        }
        if r[2] == "4" {
            continue;
        }
        match (pass, p) {
            ("", "") => {}
            (pass, p) => {
                let p: f64 = p.parse().unwrap();
                assert!((0.0..=1.0).contains(&p), "{r:?}");
                assert_eq!(pass == "1", p <= 0.05, "{r:?}");
            }
        }
    }
    // The convergence statistics are there, per space and baseline.
    assert!(
        rows.iter()
            .any(|r| r[..2] == ["tiles", "full"] && r[4] == "1" && r[5] == "t90_own_diff")
    );
    assert!(
        rows.iter()
            .any(|r| r[..2] == ["grid", "9"] && r[4] == "4" && r[5] == "t90_own_diff")
    );
}

/// `configs/confirmatory.toml` is the run `docs/preregistration.md` fixes: its seed,
/// trials, episodes, spaces and readings may not drift from what was registered.
#[test]
fn the_confirmatory_run_is_the_one_preregistered() {
    use mario_pca::experiment::{ExperimentConfig, Space, sweep::Sweep};
    use mario_pca::learn::discretize::Discretization;
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let sweep = Sweep::load(&root.join("configs/confirmatory.toml")).unwrap();
    let names: Vec<&str> = sweep.variants.iter().map(|v| v.name.as_str()).collect();
    assert_eq!(names, ["authors", "grid-10"]);
    let defaults = ExperimentConfig::default();
    for v in &sweep.variants {
        let e = &v.config.experiment;
        assert_eq!(
            (e.seed, e.trials, e.episodes),
            (20261220, 100, 5000),
            "{}",
            v.name
        );
        assert_ne!(
            e.seed, defaults.experiment.seed,
            "a seed no exploratory run used"
        );
        assert_eq!(
            e.spaces,
            Space::all(),
            "{}: k = 1…9, identity, full",
            v.name
        );
        assert_eq!(v.config.learner.params(), defaults.learner.params());
        assert_eq!(v.config.pca, defaults.pca);
        assert_eq!(v.config.episode, defaults.episode);
    }
    assert_eq!(
        sweep.variants[0].config.learner.discretization,
        defaults.learner.discretization
    );
    assert_eq!(
        sweep.variants[1].config.learner.discretization,
        Discretization::Grid { bins: 10 }
    );
}

/// Every sweep file shipped in `configs/` reads, and names its variants uniquely.
#[test]
fn every_shipped_sweep_file_reads() {
    use mario_pca::experiment::sweep::Sweep;
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("configs");
    let mut read = 0;
    for entry in std::fs::read_dir(&root).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "toml") {
            let sweep = Sweep::load(&path).unwrap_or_else(|e| panic!("{e:#}"));
            let mut names: Vec<&str> = sweep.variants.iter().map(|v| v.name.as_str()).collect();
            let n = names.len();
            names.sort();
            names.dedup();
            assert_eq!(names.len(), n, "{}: variant names repeat", path.display());
            read += 1;
        }
    }
    assert!(read >= 5, "configs/ holds the shipped sweep files");
}

/// Two step sizes, each space judged at the one that suits it: `among` picks by the whole
/// run's mean on these trials, `from` takes what it is told.
const STEP_SIZES: &str = r#"
[base.experiment]
trials = 2
episodes = 6
window = 2

[base.episode]
time_limit = 200

[[variant]]
name = "slow"
experiment.k = [1, 9, "full"]
learner.alpha = 0.01

[[variant]]
name = "fast"
experiment.k = [1, 9, "full"]
learner.alpha = 0.5

[[variant]]
name = "grid-fast"
experiment.k = [1, 9]
learner.alpha = 0.5
learner.discretization = { kind = "grid", bins = 5 }

[[tuned]]
name = "best"
note = "each space at its best α"
among = ["slow", "fast"]

[[tuned]]
name = "chosen"
from = { 1 = "fast", 9 = "slow", full = "grid-fast" }
"#;

#[test]
fn a_tuned_line_judges_each_space_at_the_setting_chosen_for_it() {
    let dir = tempfile::tempdir().unwrap();
    let file = write_sweep(dir.path(), STEP_SIZES);
    let out = dir.path().join("out");
    run(&file, &out, &[]);
    let (table, _) = ok(mario_pca(&["sweep", "table", out.to_str().unwrap()]));
    let mean = |variant: &str, k: &str| {
        let m = trial_means(&out.join(variant), k, 3);
        m.iter().sum::<f64>() / m.len() as f64
    };
    let picks: Vec<&str> = table
        .lines()
        .filter(|l| {
            l.starts_with("| best |")
                && (l.contains("| slow | 0.01 | 0.5 |") || l.contains("| fast | 0.5 | 0.5 |"))
        })
        .collect();
    for k in ["1", "9", "full"] {
        let rows: Vec<&&str> = picks
            .iter()
            .filter(|l| l.starts_with(&format!("| best | {k} |")))
            .collect();
        assert_eq!(
            rows.len(),
            2,
            "both step sizes are candidates for {k}: {table}"
        );
        let best = if mean("fast", k) > mean("slow", k) {
            "fast"
        } else {
            "slow"
        };
        let chosen: Vec<&&&str> = rows.iter().filter(|r| r.contains("**")).collect();
        assert_eq!(chosen.len(), 1, "{table}");
        assert!(
            chosen[0].contains(&format!("| {best} |")),
            "{k} is taken from the variant with the higher whole-run mean ({best}): {table}"
        );
        let shown = format!("{:.1}", mean(best, k));
        assert!(chosen[0].contains(&shown), "{shown}: {}", chosen[0]);
    }
    // `from` takes what it names; the grid's full state is the one it borrows (fast's).
    for (k, from) in [("1", "fast"), ("9", "slow"), ("full", "fast")] {
        let row = format!("| chosen | {k} | {from} |");
        assert!(table.contains(&row), "{row}: {table}");
    }
    // Both are judged like variants, against the full state and k = 9.
    for line in ["best", "chosen"] {
        for against in ["full", "k = 9"] {
            let row = format!("| {line} | {against} | 2 |");
            assert!(table.contains(&row), "{row}: {table}");
        }
    }

    // The picks, written as a sweep that judges them on another seed: it plays only what
    // was picked, and its tuned lines take what this table chose.
    let judge = dir.path().join("judge.toml");
    let judge_s = judge.to_str().unwrap();
    let picks = |seed: &str| {
        mario_pca(&[
            "sweep",
            "picks",
            out.to_str().unwrap(),
            "--seed",
            seed,
            "--out",
            judge_s,
        ])
    };
    let own = picks("2015");
    assert!(!own.status.success());
    assert!(String::from_utf8_lossy(&own.stderr).contains("is the sweep's own"));
    ok(picks("9"));
    assert!(String::from_utf8_lossy(&picks("9").stderr).contains("already exists"));
    let judged = dir.path().join("judged");
    run(judge_s, &judged, &[]);
    let (again, _) = ok(mario_pca(&["sweep", "table", judged.to_str().unwrap()]));
    for k in ["1", "9", "full"] {
        let best = if mean("fast", k) > mean("slow", k) {
            "fast"
        } else {
            "slow"
        };
        let row = format!("| best | {k} | {best} |");
        assert!(again.contains(&row), "{row}: {again}");
    }
    let config = std::fs::read_to_string(judged.join("sweep.toml")).unwrap();
    assert!(config.contains("seed = 9"), "{config}");
    assert!(
        !config.contains("grid-fast"),
        "nothing picked the grid: {config}"
    );

    // A tuned line over variants of other trials is refused, naming both.
    let bad = STEP_SIZES.replace(
        "name = \"fast\"\n",
        "name = \"fast\"\nexperiment.seed = 7\n",
    );
    let file = write_sweep(dir.path(), &bad);
    let out = mario_pca(&[
        "sweep",
        "run",
        &file,
        "--out",
        dir.path().join("bad").to_str().unwrap(),
    ]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success());
    assert!(
        err.contains("[[tuned]] 1: `best`: `fast` plays other trials than `slow`"),
        "{err}"
    );
}

/// A longer run read up to an earlier episode is the shorter run: trial t's first episodes
/// do not depend on the run's length.
#[test]
fn a_longer_run_read_until_an_episode_compares_as_the_shorter_run() {
    let text = r#"
[base.experiment]
trials = 2
window = 2
k = [1, "full"]

[base.episode]
time_limit = 200

[[variant]]
name = "long"
experiment.episodes = 6

[[variant]]
name = "short"
experiment.episodes = 4
"#;
    let dir = tempfile::tempdir().unwrap();
    let file = write_sweep(dir.path(), text);
    let out = dir.path().join("out");
    run(&file, &out, &[]);
    let compare = |name: &str, extra: &[&str]| {
        let csv = dir.path().join(format!("{name}.csv"));
        let against = format!("{name}:full");
        let line = format!("{name}:1");
        let mut args = vec![
            "sweep",
            "compare",
            out.to_str().unwrap(),
            "--against",
            &against,
            "--line",
            &line,
            "--csv",
            csv.to_str().unwrap(),
        ];
        args.extend_from_slice(extra);
        ok(mario_pca(&args));
        std::fs::read_to_string(csv).unwrap().replace(name, "RUN")
    };
    let (cut, short, whole) = (
        compare("long", &["--until", "4"]),
        compare("short", &[]),
        compare("long", &[]),
    );
    assert_eq!(cut, short);
    assert_ne!(whole, short, "the last two episodes count without --until");
    let err = mario_pca(&[
        "sweep",
        "compare",
        out.to_str().unwrap(),
        "--against",
        "short:full",
        "--line",
        "short:1",
        "--until",
        "5",
    ]);
    assert!(!err.status.success());
    let err = String::from_utf8_lossy(&err.stderr);
    assert!(
        err.contains("--line short:1: trial 0 has 4 episodes, fewer than --until 5"),
        "{err}"
    );
}
