//! `mario-pca experiment`: run the paper's experiment headless into a results folder, or
//! merge the folders of a sharded run.

use std::path::{Path, PathBuf};

use anyhow::Result;
use clap::{Args, Subcommand};

use super::config::{Overrides, effective_config};
use crate::experiment::claims_report::{self, CLAIMS_CSV, CLAIMS_MD};
use crate::experiment::config::hex;
use crate::experiment::trial::Fits;
use crate::experiment::{self, ExperimentConfig, RunOptions, Shard, Space, claims, paired};
use crate::files::write_atomic;

#[derive(Args, Debug)]
#[command(args_conflicts_with_subcommands = true)]
pub struct ExperimentArgs {
    #[command(subcommand)]
    pub command: Option<ExperimentCommand>,
    #[command(flatten)]
    pub run: RunArgs,
}

#[derive(Subcommand, Debug)]
pub enum ExperimentCommand {
    /// Join the results folders of a sharded run into the folder one unsharded run makes.
    Merge(MergeArgs),
    /// Sum up a finished run per state space: first and last window, wins, best, overall;
    /// then each space against a baseline on paired differences (also written as
    /// `paired.csv` in the folder); then the paper's claims judged against every
    /// baseline the run has (the full state, identity, k = 9, and --against's), also written as
    /// `claims.md` and `claims.csv`.
    Report {
        /// A results folder.
        #[arg(value_name = "DIR")]
        dir: PathBuf,
        /// The baseline space of the paired table, and one more to judge the claims
        /// against [default: full, when the run has it].
        #[arg(long, value_name = "K")]
        against: Option<Space>,
        /// Also print every claim test's p-value, raw and after Holm's correction over
        /// all of them (α = 0.05), and its decision.
        #[arg(long)]
        holm: bool,
    },
}

#[derive(Args, Debug)]
pub struct RunArgs {
    /// Configuration file (TOML); `mario-pca config` prints the default one.
    #[arg(long, value_name = "FILE")]
    pub config: Option<PathBuf>,
    /// Results folder [default: saves/runs/NAME-HASH: the config file's name, or
    /// `default`, and the configuration's hash, so the same command finds its folder again].
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    #[command(flatten)]
    pub workers: Workers,
    #[command(flatten)]
    pub overrides: Overrides,
}

/// Where a run's jobs go: how many threads, and which share of the jobs.
#[derive(Args, Debug)]
pub struct Workers {
    /// Worker threads [default: one per core].
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..))]
    pub threads: Option<u32>,
    /// Run only the jobs numbered I modulo N (0 ≤ I < N), e.g. one node's share.
    #[arg(long, value_name = "I/N", default_value_t = Shard::ALL)]
    pub shard: Shard,
}

#[derive(Args, Debug)]
pub struct MergeArgs {
    /// The shards' results folders.
    #[arg(required = true, value_name = "DIR")]
    pub dirs: Vec<PathBuf>,
    /// The merged results folder (may be one of the shards').
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
}

pub fn run(args: &ExperimentArgs) -> Result<()> {
    match &args.command {
        Some(ExperimentCommand::Merge(m)) => merge(m),
        Some(ExperimentCommand::Report { dir, against, holm }) => report(dir, *against, *holm),
        None => run_experiment(&args.run),
    }
}

fn report(dir: &Path, against: Option<Space>, holm: bool) -> Result<()> {
    super::put(&experiment::report::table(&experiment::report::read(dir)?))?;
    let config = ExperimentConfig::load(&dir.join(experiment::outputs::CONFIG))?;
    let base = against.unwrap_or(Space::Full);
    if against.is_none() && !config.experiment.spaces.contains(&base) {
        say!("\nno paired comparison: the run has no full state (choose one with --against K)")?;
    } else {
        let p = paired::compare(dir, base, paired::SPAN, config.experiment.window)?;
        super::put(&paired::table(&p))?;
        paired::write(dir, &p)?;
        say!("written to {}", dir.join(paired::PAIRED).display())?;
    }
    let line = claims_line(dir, &config, against)?;
    if line.against.is_empty() {
        say!(
            "\nno claims judged: the run has none of the baselines (choose one with --against K)"
        )?;
        return Ok(());
    }
    let lines = [line];
    let markdown = claims_report::markdown(&lines);
    super::put(&format!("\n{markdown}"))?;
    if holm {
        super::put(&claims_report::holm_table(&lines))?;
    }
    write_atomic(&dir.join(CLAIMS_MD), markdown.as_bytes())?;
    write_atomic(&dir.join(CLAIMS_CSV), claims_report::csv(&lines).as_bytes())?;
    say!(
        "written to {} and {CLAIMS_CSV}",
        dir.join(CLAIMS_MD).display()
    )?;
    Ok(())
}

/// The run's claims against each baseline it has, `against`'s included; the run is
/// named by its folder.
fn claims_line(
    dir: &Path,
    config: &ExperimentConfig,
    against: Option<Space>,
) -> Result<claims_report::Line> {
    let spaces = paired::read_rewards(&dir.join(experiment::outputs::EPISODES))?;
    let window = config.experiment.window;
    let against = claims_report::baselines(against)
        .into_iter()
        .filter_map(|space| {
            let base = spaces.iter().find(|s| s.k == space)?;
            let judged =
                claims_report::judge_against(&spaces, base, window).map_err(|e| format!("{e:#}"));
            Some(claims_report::Against { space, judged })
        })
        .collect();
    Ok(claims_report::Line {
        name: dir
            .file_name()
            .map_or("run".into(), |n| n.to_string_lossy().into_owned()),
        planned: config.experiment.trials,
        against,
        claim_4: Fits::default()
            .loadings(config)
            .map(|l| claims::claim_4(l.as_ref()))
            .map_err(|e| format!("{e:#}")),
    })
}

fn run_experiment(args: &RunArgs) -> Result<()> {
    let config = effective_config(args.config.as_deref(), &args.overrides)?;
    let out = match &args.out {
        Some(dir) => dir.clone(),
        None => default_out(args.config.as_deref(), &config),
    };
    run_in(&config, &out, &args.workers, &Fits::default())?;
    Ok(())
}

/// Run (or resume) `config`'s experiment into `out`, saying what it does on stderr; its
/// PCA is fitted into `fits`, or found there.
pub(super) fn run_in(
    config: &ExperimentConfig,
    out: &Path,
    workers: &Workers,
    fits: &Fits,
) -> Result<experiment::RunReport> {
    let (threads, shard) = (workers.threads, workers.shard);
    let e = &config.experiment;
    let spaces: Vec<String> = e.spaces.iter().map(|s| s.to_string()).collect();
    eprintln!(
        "experiment {}: k {} × {} trials × {} episodes{} → {}",
        hex(config.hash()),
        spaces.join(","),
        e.trials,
        e.episodes,
        if shard == Shard::ALL {
            String::new()
        } else {
            format!(", shard {shard}")
        },
        out.display()
    );
    eprintln!(
        "each finished trial is saved at once: after an interruption, rerun the same command to resume"
    );
    let options = RunOptions {
        threads: threads.map(|n| n as usize),
        shard,
        progress: true,
        end_on_signal: true,
    };
    if let Some((name, states)) = fits.demonstrations(config)? {
        eprintln!("PCA is fitted on {name} ({states} states)");
    }
    let loadings = fits.loadings(config)?;
    let report =
        experiment::run_experiment(config, out, &options, loadings.as_ref(), |c, j, on| {
            fits.run_trial(c, j, on)
        })?;
    eprintln!(
        "played {} trials in {:.0} s; {} of {} are in {}",
        report.trials_this_time,
        report.wall_seconds,
        report.trials_in_folder,
        report.trials_total,
        out.display()
    );
    if report.complete {
        eprintln!("wrote episodes.csv, summary.csv and curves.svg");
    } else if shard != Shard::ALL {
        eprintln!("when every shard is done: mario-pca experiment merge SHARD_DIRS... --out DIR");
    }
    Ok(report)
}

/// `saves/runs/NAME-HASH`: the same configuration always finds the same folder.
fn default_out(file: Option<&Path>, config: &ExperimentConfig) -> PathBuf {
    let name = file
        .and_then(Path::file_stem)
        .map_or("default".into(), |s| s.to_string_lossy().into_owned());
    Path::new("saves/runs").join(format!("{name}-{}", hex(config.hash())))
}

fn merge(args: &MergeArgs) -> Result<()> {
    let report = experiment::merge(&args.dirs, &args.out)?;
    eprintln!(
        "merged {} trials from {} folders into {}: wrote episodes.csv, summary.csv and curves.svg",
        report.trials_total,
        args.dirs.len(),
        args.out.display()
    );
    Ok(())
}
