//! `mario-pca sweep`: run the variants of a sweep file into one folder, merge a sharded
//! sweep, and judge the paper's claims on every variant.

use std::collections::HashMap;
use std::collections::hash_map::Entry;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use clap::{Args, Subcommand};

use super::experiment::{Workers, run_in};
use crate::experiment::checkpoint::recorded_rules;
use crate::experiment::checkpoint::trial_path;
use crate::experiment::claims_report::{CLAIMS_CSV, CLAIMS_MD, claims_report, tuned_picks};
use crate::experiment::jobs::jobs;
use crate::experiment::outputs::{curves_so_far, summaries_so_far};
use crate::experiment::paired::{self, Measure, SPAN};
use crate::experiment::svg::chosen_colour;
use crate::experiment::svg::curves::{Line, lines_svg};
use crate::experiment::sweep::{SWEEP_FILE, Sweep, Variant, judging_file};
use crate::experiment::trial::Fits;
use crate::experiment::{self, Space};
use crate::files::write_atomic;

/// Where `sweep table` draws each variant's learning curves.
const FIGURES: &str = "figures";

#[derive(Subcommand, Debug)]
pub enum SweepCommand {
    /// Run (or resume) every variant of a sweep file, one after another, each into
    /// DIR/NAME, an ordinary results folder.
    Run(SweepRunArgs),
    /// Join the folders of a sharded sweep into the folder one unsharded run makes.
    Merge {
        /// The shards' sweep folders.
        #[arg(required = true, value_name = "DIR")]
        dirs: Vec<PathBuf>,
        /// The merged sweep folder.
        #[arg(long, value_name = "DIR")]
        out: PathBuf,
    },
    /// Draw chosen curves of several variants in one figure (SVG), over their finished
    /// trials, e.g. `--line authors:4 --line grid-10:4 --line authors:full`.
    Figure {
        /// A sweep folder.
        #[arg(value_name = "DIR")]
        dir: PathBuf,
        /// A variant and one of its spaces, `NAME:K` (K is 1–9, identity or full); in
        /// legend order.
        #[arg(long = "line", required = true, value_name = "NAME:K")]
        lines: Vec<String>,
        /// The SVG file to write.
        #[arg(long, value_name = "FILE")]
        out: PathBuf,
    },
    /// Compare chosen spaces of several variants with one of them on paired differences
    /// (trial t of every variant plays the same levels), e.g. whether the iterative
    /// schedule beats fixed k = 9: `--against authors:9 --line iterative:9`.
    Compare {
        /// A sweep folder.
        #[arg(value_name = "DIR")]
        dir: PathBuf,
        /// The baseline, `NAME:K`; or `NAME`, each line against its own space in that
        /// variant (`--against authors --line random:1 --line random:2`).
        #[arg(long, value_name = "NAME[:K]")]
        against: String,
        /// A variant's space to compare with it, `NAME:K`; in row order.
        #[arg(long = "line", required = true, value_name = "NAME:K")]
        lines: Vec<String>,
        /// Also write the rows as CSV (the columns of `paired.csv`, the first named `line`).
        #[arg(long, value_name = "FILE")]
        csv: Option<PathBuf>,
        /// What to compare: reward, wins (per cent of episodes won) or distance (pixels).
        /// Variants that learn from different rewards compare on wins or distance.
        #[arg(long, default_value = "reward", value_name = "MEASURE")]
        measure: Measure,
        /// Read only the first N episodes of every trial, as if the runs had stopped
        /// there: "last" is then the 500 episodes up to N, and convergence is timed within
        /// them (how a longer run stood at a shorter one's end).
        #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..))]
        until: Option<u32>,
    },
    /// Judge the paper's four claims on every variant of a sweep folder (finished trials
    /// only, so also while it runs) against each baseline it has (the full state, its own
    /// identity and k = 9): print the table, write claims.md and claims.csv.
    Table {
        /// A sweep folder.
        #[arg(value_name = "DIR")]
        dir: PathBuf,
    },
    /// Write the sweep file that judges a finished sweep's tuned lines on another master
    /// seed: each line's picks, as `sweep table` lists them, named in `from` lines, and the
    /// variants they come from with only the spaces picked of them.
    Picks {
        /// A finished sweep folder with [[tuned]] lines.
        #[arg(value_name = "DIR")]
        dir: PathBuf,
        /// The judging run's master seed (not the sweep's own).
        #[arg(long)]
        seed: u64,
        /// The sweep file to write (it must not exist).
        #[arg(long, value_name = "FILE")]
        out: PathBuf,
    },
}

#[derive(Args, Debug)]
pub struct SweepRunArgs {
    /// The sweep file: `[base]`, an experiment configuration, and `[[variant]]`s, each
    /// a name and the keys it changes (configs/sweep.toml is the shipped one).
    #[arg(value_name = "FILE")]
    pub file: PathBuf,
    /// Sweep folder [default: saves/runs/NAME, the file's name].
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Threads, and the share of every variant's jobs to run (e.g. one node's).
    #[command(flatten)]
    pub workers: Workers,
    /// Only these variants, by name (comma-separated).
    #[arg(long, value_delimiter = ',', value_name = "NAMES")]
    pub only: Vec<String>,
    /// At most this many trials of each variant: a first pass over all of them, which a
    /// later run without it extends (trial t is the same trial in both).
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..))]
    pub trials: Option<u32>,
}

pub fn run(cmd: &SweepCommand) -> Result<()> {
    match cmd {
        SweepCommand::Run(args) => run_sweep(args),
        SweepCommand::Merge { dirs, out } => merge(dirs, out),
        SweepCommand::Table { dir } => table(dir),
        SweepCommand::Picks { dir, seed, out } => picks(dir, *seed, out),
        SweepCommand::Figure { dir, lines, out } => figure(dir, lines, out),
        SweepCommand::Compare {
            dir,
            against,
            lines,
            csv,
            measure,
            until,
        } => compare(dir, against, lines, csv.as_deref(), *measure, *until),
    }
}

/// The sweep of a sweep folder, or an error saying it is not one.
fn folder_sweep(dir: &Path) -> Result<Sweep> {
    if !dir.join(SWEEP_FILE).exists() {
        bail!(
            "{}: not a sweep folder (it has no {SWEEP_FILE}; `mario-pca sweep run FILE --out \
             DIR` makes one)",
            dir.display()
        );
    }
    Sweep::load(&dir.join(SWEEP_FILE))
}

/// The variant and space a `--FLAG NAME:K` names.
fn line<'a>(sweep: &'a Sweep, flag: &str, spec: &str) -> Result<(&'a Variant, Space)> {
    let bad = || {
        format!(
            "--{flag} {spec}: expected NAME:K, e.g. authors:4, authors:identity or authors:full"
        )
    };
    let (name, k) = spec.split_once(':').with_context(bad)?;
    let space: Space = k
        .parse()
        .map_err(|e: String| anyhow::anyhow!("{}: {e}", bad()))?;
    let Some(v) = sweep.variants.iter().find(|v| v.name == name) else {
        bail!("--{flag} {spec}: the sweep has no variant `{name}`");
    };
    Ok((v, space))
}

fn figure(dir: &Path, specs: &[String], out: &Path) -> Result<()> {
    let sweep = folder_sweep(dir)?;
    let mut curves = Vec::new();
    let mut episodes = 0;
    for spec in specs {
        let (v, space) = line(&sweep, "line", spec)?;
        let name = &v.name;
        let summary = summaries_so_far(&dir.join(name), &v.config)?
            .into_iter()
            .find(|s| s.space == space)
            .with_context(|| format!("--line {spec}: no finished trial of {space} in `{name}`"))?;
        episodes = episodes.max(v.config.experiment.episodes);
        let label = match space {
            Space::Pca(k) => format!("{name}, k = {k}"),
            baseline => format!("{name}, {baseline}"),
        };
        curves.push((label, summary));
    }
    let lines: Vec<Line> = curves
        .iter()
        .scan(0, |pca_lines, (label, summary)| {
            let colour = chosen_colour(summary.space, *pca_lines);
            *pca_lines += usize::from(matches!(summary.space, Space::Pca(_)));
            Some(Line {
                label: label.clone(),
                colour,
                summary,
            })
        })
        .collect();
    write_atomic(out, lines_svg(&lines, episodes).as_bytes())?;
    say!("wrote {}", out.display())?;
    Ok(())
}

/// The finished trials of the space a `--FLAG NAME:K` names, and its variant. `read`
/// keeps each variant's trials once read: a comparison k by k reads a variant once, not
/// once a line.
fn line_trials<'a>(
    sweep: &'a Sweep,
    dir: &Path,
    read: &mut HashMap<String, Vec<paired::SpaceValues>>,
    measure: Measure,
    flag: &str,
    spec: &str,
) -> Result<(&'a Variant, paired::SpaceValues)> {
    let (v, space) = line(sweep, flag, spec)?;
    let spaces = match read.entry(v.name.clone()) {
        Entry::Occupied(e) => e.into_mut(),
        Entry::Vacant(e) => e.insert(paired::read_trials(&dir.join(&v.name), &v.config, measure)?),
    };
    let trials = spaces
        .iter()
        .find(|s| s.k == space && !s.trials.is_empty())
        .cloned()
        .with_context(|| {
            format!(
                "--{flag} {spec}: no finished trial of {space} in `{}`",
                v.name
            )
        })?;
    Ok((v, trials))
}

fn compare(
    dir: &Path,
    against: &str,
    specs: &[String],
    csv: Option<&Path>,
    measure: Measure,
    until: Option<u32>,
) -> Result<()> {
    let sweep = folder_sweep(dir)?;
    let cut = |flag: &str, spec: &str, mut values: paired::SpaceValues| {
        let Some(n) = until else {
            return Ok(values);
        };
        for (t, v) in &mut values.trials {
            if v.len() < n as usize {
                bail!(
                    "--{flag} {spec}: trial {t} has {} episodes, fewer than --until {n}",
                    v.len()
                );
            }
            v.truncate(n as usize);
        }
        Ok(values)
    };
    let mut compared: Vec<(String, paired::Paired)> = Vec::new();
    let mut read = HashMap::new();
    for spec in specs {
        let (v, trials) = line_trials(&sweep, dir, &mut read, measure, "line", spec)?;
        let trials = cut("line", spec, trials)?;
        // `--against NAME`: the line's own space in that variant.
        let base_spec = if against.contains(':') {
            against.to_string()
        } else {
            format!("{against}:{}", trials.k)
        };
        let (base_variant, base) =
            line_trials(&sweep, dir, &mut read, measure, "against", &base_spec)?;
        let base = cut("against", &base_spec, base)?;
        if v.config.trial_hash() != base_variant.config.trial_hash() {
            bail!(
                "--line {spec}: its trials play other levels than {base_spec}'s (the \
                 variants' seeds or episode settings differ), so they cannot be paired"
            );
        }
        let window = base_variant.config.experiment.window;
        let p = paired::compare_with(&[trials], &base, measure, SPAN, window)
            .with_context(|| format!("--line {spec} against {base_spec}"))?;
        if let Some((_, first)) = compared.first()
            && first.episodes != p.episodes
        {
            bail!("--line {spec}: its trials are not as long as the first line's");
        }
        let (line_rules, base_rules) = (
            recorded_rules(&dir.join(&v.name)),
            recorded_rules(&dir.join(&base_variant.name)),
        );
        if line_rules != base_rules {
            eprintln!(
                "note: {spec} was played under rules version {}, {base_spec} under {}: \
                 the same trials, learned by builds of other rules",
                line_rules.unwrap_or(crate::RULES_VERSION),
                base_rules.unwrap_or(crate::RULES_VERSION)
            );
        }
        compared.push((base_spec, p));
    }
    let rows: Vec<paired::Shown> = specs
        .iter()
        .zip(&compared)
        .map(|(spec, (base_spec, p))| paired::Shown {
            name: spec.clone(),
            against: base_spec.clone(),
            paired: p,
            row: &p.rows[0],
        })
        .collect();
    super::put(&paired::shown_table("line", &rows))?;
    if let Some(file) = csv {
        write_atomic(file, paired::shown_csv("line", &rows).as_bytes())?;
        say!("wrote {}", file.display())?;
    }
    Ok(())
}

fn run_sweep(args: &SweepRunArgs) -> Result<()> {
    let sweep = Sweep::load(&args.file)?;
    for name in &args.only {
        if !sweep.variants.iter().any(|v| &v.name == name) {
            bail!("{}: no variant is named `{name}`", args.file.display());
        }
    }
    let out = args.out.clone().unwrap_or_else(|| {
        let stem = args.file.file_stem().unwrap_or_default().to_string_lossy();
        Path::new("saves/runs").join(stem.as_ref())
    });
    std::fs::create_dir_all(&out).with_context(|| out.display().to_string())?;
    let text = std::fs::read(&args.file).with_context(|| args.file.display().to_string())?;
    write_atomic(&out.join(SWEEP_FILE), &text)?;
    // One cache of PCA fits for the whole sweep: variants that share a `[pca]` fit it once.
    let fits = Fits::default();
    let chosen: Vec<&Variant> = sweep
        .variants
        .iter()
        .filter(|v| args.only.is_empty() || args.only.contains(&v.name))
        .collect();
    for (i, v) in chosen.iter().enumerate() {
        eprintln!(
            "\nvariant {} of {}: {} — {}",
            i + 1,
            chosen.len(),
            v.name,
            v.note
        );
        let dir = out.join(&v.name);
        let mut config = v.config.clone();
        if let Some(cap) = args.trials.filter(|&cap| cap < config.experiment.trials) {
            config.experiment.trials = cap;
            // A folder already past the cap keeps its outputs of all its trials: a capped
            // run would rewrite them over its first `cap` alone.
            if jobs(&config).iter().all(|j| trial_path(&dir, j).exists()) {
                eprintln!("its first {cap} trials are finished; left as it is");
                continue;
            }
        }
        run_in(&config, &dir, &args.workers, &fits)?;
    }
    eprintln!(
        "\nthe claims, on the trials finished so far: mario-pca sweep table {}",
        out.display()
    );
    Ok(())
}

fn merge(dirs: &[PathBuf], out: &Path) -> Result<()> {
    let file = dirs[0].join(SWEEP_FILE);
    let sweep = Sweep::load(&file)?;
    let text = std::fs::read(&file).with_context(|| file.display().to_string())?;
    for d in &dirs[1..] {
        if std::fs::read(d.join(SWEEP_FILE)).ok().as_deref() != Some(&text[..]) {
            bail!(
                "{}: not a shard of the same sweep as {} (their {SWEEP_FILE} differ)",
                d.display(),
                dirs[0].display()
            );
        }
    }
    std::fs::create_dir_all(out).with_context(|| out.display().to_string())?;
    for v in &sweep.variants {
        let parts: Vec<PathBuf> = dirs.iter().map(|d| d.join(&v.name)).collect();
        let report = experiment::merge(&parts, &out.join(&v.name))
            .with_context(|| format!("variant `{}`", v.name))?;
        eprintln!("{}: merged {} trials", v.name, report.trials_total);
    }
    write_atomic(&out.join(SWEEP_FILE), &text)?;
    Ok(())
}

fn table(dir: &Path) -> Result<()> {
    let sweep = folder_sweep(dir)?;
    let report = claims_report(&sweep, dir, &Fits::default());
    super::put(&report.markdown)?;
    write_atomic(&dir.join(CLAIMS_MD), report.markdown.as_bytes())?;
    write_atomic(&dir.join(CLAIMS_CSV), report.csv.as_bytes())?;
    let figures = dir.join(FIGURES);
    for v in &sweep.variants {
        if let Some(svg) = curves_so_far(&dir.join(&v.name), &v.config)? {
            write_atomic(&figures.join(format!("{}.svg", v.name)), svg.as_bytes())?;
        }
    }
    say!(
        "written to {}, {CLAIMS_CSV} and {FIGURES}/NAME.svg (each variant's curves so far)",
        dir.join(CLAIMS_MD).display()
    )?;
    Ok(())
}

fn picks(dir: &Path, seed: u64, out: &Path) -> Result<()> {
    let sweep = folder_sweep(dir)?;
    if sweep.tuned.is_empty() {
        bail!("{}: its {SWEEP_FILE} has no [[tuned]] line", dir.display());
    }
    if sweep
        .variants
        .iter()
        .any(|v| v.config.experiment.seed == seed)
    {
        bail!("--seed {seed} is the sweep's own: the picks are judged on another seed");
    }
    if out.exists() {
        bail!("{}: already exists; name a new file", out.display());
    }
    let mut lines = Vec::new();
    for t in &sweep.tuned {
        let (picked, _, failed) = tuned_picks(&sweep, dir, t);
        if let Some(e) = failed {
            bail!("tuned line `{}`: {e}", t.name);
        }
        for (space, c, values) in &picked {
            let v = &sweep.variants[*c];
            if values.trials.len() < v.config.experiment.trials as usize {
                bail!(
                    "tuned line `{}`: {space} of `{}` has {} of its {} trials; finish the sweep first",
                    t.name,
                    v.name,
                    values.trials.len(),
                    v.config.experiment.trials
                );
            }
        }
        let from = picked
            .iter()
            .map(|(space, c, _)| (*space, sweep.variants[*c].name.as_str()))
            .collect();
        lines.push((t, from));
    }
    let file = dir.join(SWEEP_FILE);
    let text = std::fs::read_to_string(&file).with_context(|| file.display().to_string())?;
    let judging = judging_file(&text, &lines, seed, &dir.display().to_string())?;
    write_atomic(out, judging.as_bytes())?;
    say!(
        "wrote {}: run it with mario-pca sweep run {}",
        out.display(),
        out.display()
    )?;
    Ok(())
}
