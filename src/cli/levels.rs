//! `mario-pca levels`: check, print and measure levels.

use std::path::PathBuf;

use anyhow::{Context, Result, bail};
use clap::{Args, Subcommand};

use crate::engine::generator::{self, GenParams, LevelStats};
use crate::engine::{Level, Theme, level_text};

#[derive(Subcommand, Debug)]
pub enum LevelsCommand {
    /// Load level files and report every error (file:line:column); exit 0 only if all load.
    Check {
        #[arg(required = true)]
        files: Vec<PathBuf>,
    },
    /// Print a level file, or a generated level, in the text format.
    Show(ShowArgs),
    /// Mean counts per generated level over a range of seeds.
    Stats(StatsArgs),
}

/// Which generated level: the benchmark generator's parameters.
#[derive(Args, Debug, Clone)]
pub struct GenArgs {
    /// Generator seed.
    #[arg(long)]
    pub seed: Option<u64>,
    /// Difficulty, 0 (the paper's) and up.
    #[arg(long, default_value_t = 0)]
    pub difficulty: u32,
    /// Level type.
    #[arg(long = "type", default_value = "overground", value_parser = parse_theme)]
    pub theme: Theme,
    /// Length in tiles.
    #[arg(long, default_value_t = 256)]
    pub length: usize,
}

impl GenArgs {
    pub fn params(&self, seed: u64) -> GenParams {
        GenParams {
            seed,
            difficulty: self.difficulty,
            theme: self.theme,
            length: self.length,
            ..GenParams::default()
        }
    }
}

pub(crate) fn parse_theme(s: &str) -> Result<Theme, String> {
    match s {
        "overground" => Ok(Theme::Overground),
        "underground" => Ok(Theme::Underground),
        "castle" => Ok(Theme::Castle),
        _ => Err(format!(
            "`{s}` is not a level type: use overground, underground or castle"
        )),
    }
}

#[derive(Args, Debug)]
pub struct ShowArgs {
    /// A level file; without it, `--seed` picks a generated level.
    pub file: Option<PathBuf>,
    #[command(flatten)]
    pub gen_args: GenArgs,
}

#[derive(Args, Debug)]
pub struct StatsArgs {
    #[command(flatten)]
    pub gen_args: GenArgs,
    /// Seeds to average over, `A..B` (B excluded).
    #[arg(long, default_value = "0..500", value_parser = parse_range)]
    pub seeds: std::ops::Range<u64>,
    /// Print one JSON object instead of a table.
    #[arg(long)]
    pub json: bool,
}

fn parse_range(s: &str) -> Result<std::ops::Range<u64>, String> {
    let bad = || format!("`{s}` is not a seed range: use A..B, e.g. 0..500");
    let (a, b) = s.split_once("..").ok_or_else(bad)?;
    let (a, b): (u64, u64) = (
        a.trim().parse().map_err(|_| bad())?,
        b.trim().parse().map_err(|_| bad())?,
    );
    if b <= a {
        return Err(format!("`{s}` is an empty seed range"));
    }
    Ok(a..b)
}

pub fn run(cmd: &LevelsCommand) -> Result<()> {
    match cmd {
        LevelsCommand::Check { files } => check(files),
        LevelsCommand::Show(args) => {
            let level = match (&args.file, args.gen_args.seed) {
                (Some(path), _) => level_text::parse_file(path)?,
                (None, Some(seed)) => generator::generate(&args.gen_args.params(seed)),
                (None, None) => bail!("give a level file or --seed N"),
            };
            super::put(&level_text::print(&level))?;
            Ok(())
        }
        LevelsCommand::Stats(args) => stats(args),
    }
}

fn check(files: &[PathBuf]) -> Result<()> {
    let mut failed = 0;
    for path in files {
        match level_text::parse_file(path) {
            Ok(level) => say!("ok   {}: {}", path.display(), describe(&level))?,
            Err(e) => {
                eprintln!("{e}");
                failed += 1;
            }
        }
    }
    if failed > 0 {
        bail!("{failed} of {} level files failed to load", files.len());
    }
    Ok(())
}

fn describe(level: &Level) -> String {
    format!(
        "{}×{} tiles, {} creatures, start {:?}, exit {:?}",
        level.width(),
        level.height(),
        level.enemies().len(),
        level.start(),
        level.exit()
    )
}

fn stats(args: &StatsArgs) -> Result<()> {
    let s = LevelStats::mean(args.gen_args.params(0), args.seeds.clone());
    if args.json {
        say!("{}", serde_json::to_string(&s).context("writing JSON")?)?;
        return Ok(());
    }
    say!(
        "per-level means over seeds {}..{} (difficulty {}, {}):",
        args.seeds.start,
        args.seeds.end,
        args.gen_args.difficulty,
        args.gen_args.theme.name()
    )?;
    for (name, v) in [
        ("enemies", s.enemies),
        ("goombas", s.goombas),
        ("flowers", s.flowers),
        ("tubes", s.tubes),
        ("coins", s.coins),
        ("bricks", s.bricks),
        ("question_blocks", s.question_blocks),
        ("gap_columns", s.gap_columns),
        ("cannons", s.cannons),
    ] {
        say!("  {name:<16} {v:8.2}")?;
    }
    Ok(())
}
