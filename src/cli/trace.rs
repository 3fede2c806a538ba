//! `mario-pca trace`: replay a key script on a level file or a generated level and print
//! the state and the reward after every tick.

use std::io::{BufWriter, Write};
use std::path::PathBuf;
use std::sync::Arc;

use anyhow::{Context, Result, bail};
use clap::Args;

use crate::cli::levels::GenArgs;
use crate::engine::buttons::parse_script;
use crate::engine::{Mode, World};
use crate::learn::env::{EpisodeSpec, LevelSource};
use crate::learn::reward::{Reading, RewardWeights};

#[derive(Args, Debug)]
pub struct TraceArgs {
    /// Level file in the text format; without it, `--seed` picks a generated level.
    #[arg(long, required_unless_present = "seed", conflicts_with_all = ["seed", "theme", "length"])]
    pub level: Option<PathBuf>,
    /// The generated level (as `levels show`), played as an experiment episode plays it.
    /// `--difficulty` also applies to a level file: above 4 a "?" block may give a green
    /// mushroom.
    #[command(flatten)]
    pub gen_args: GenArgs,
    /// Mario's starting power.
    #[arg(long, default_value = "small", value_parser = parse_mode)]
    pub mode: Mode,
    /// Mario's start in pixels, `X,Y` (x = centre, y = feet); default: the level's.
    #[arg(long, value_parser = parse_start)]
    pub start: Option<(f32, f32)>,
    /// Ticks until a time-out death; 0 for none.
    #[arg(long, default_value_t = 3000)]
    pub time_limit: u32,
    /// Comma-separated runs `COUNT:KEYS`, KEYS from L R D J S or `-`, e.g. `30:-,40:RS`.
    #[arg(long)]
    pub keys: String,
    /// What the reward column's stomp weight pays for: `original` (each stomp) or
    /// `kills` (each kill of any kind).
    #[arg(long, default_value = "original", value_parser = parse_reading)]
    pub reward: Reading,
}

pub(crate) fn parse_reading(s: &str) -> Result<Reading, String> {
    Reading::parse(s)
        .ok_or_else(|| format!("`{s}` is not a reading of the reward: use original or kills"))
}

pub(crate) fn parse_mode(s: &str) -> Result<Mode, String> {
    Mode::parse(s).ok_or_else(|| format!("`{s}` is not a mode: use small, large or fire"))
}

fn parse_start(s: &str) -> Result<(f32, f32), String> {
    let bad = || format!("`{s}` is not a position: use X,Y in pixels, e.g. 32,32");
    let (x, y) = s.split_once(',').ok_or_else(bad)?;
    let x: f32 = x.trim().parse().map_err(|_| bad())?;
    let y: f32 = y.trim().parse().map_err(|_| bad())?;
    if !x.is_finite() || !y.is_finite() {
        return Err(bad());
    }
    Ok((x, y))
}

/// The world at the start of the episode: the experiment's (`Env`'s) setup of the level,
/// with the start and, for a level file, the difficulty given here.
fn world(args: &TraceArgs) -> Result<World> {
    let (source, level) = match &args.level {
        Some(path) => LevelSource::file(path)?,
        None => {
            let seed = args
                .gen_args
                .seed
                .expect("clap requires --seed without --level");
            let source = LevelSource::Generated(args.gen_args.params(seed));
            let level = source.load()?;
            (source, level)
        }
    };
    let spec = EpisodeSpec {
        level: source,
        mode: args.mode,
        time_limit: args.time_limit,
    };
    let mut config = spec.world_config();
    config.start = args.start;
    config.difficulty = args.gen_args.difficulty;
    Ok(World::new(Arc::new(level), &config))
}

pub fn run(args: &TraceArgs) -> Result<()> {
    let script = parse_script(&args.keys)
        .map_err(anyhow::Error::msg)
        .context("--keys")?;
    if script.is_empty() {
        bail!("--keys: the script has no ticks");
    }
    let mut world = world(args)?;
    let weights = RewardWeights::with_reading(args.reward);
    let stdout = std::io::stdout();
    let mut out = BufWriter::new(stdout.lock());
    writeln!(
        out,
        "tick,x,y,xa,ya,onGround,mode,status,coins,kills,reward"
    )?;
    write_row(&mut out, 0, &world, 0.0)?;
    for (i, keys) in script.iter().enumerate() {
        let events = world.step(*keys);
        write_row(&mut out, i + 1, &world, weights.reward(&events))?;
    }
    out.flush()?;
    Ok(())
}

/// One CSV row; floats print in the shortest form that reads back as the same f32.
fn write_row(out: &mut impl Write, tick: usize, world: &World, reward: f64) -> std::io::Result<()> {
    let m = world.mario();
    let t = world.totals();
    writeln!(
        out,
        "{tick},{:?},{:?},{:?},{:?},{},{},{},{},{},{reward}",
        m.x,
        m.y,
        m.xa,
        m.ya,
        m.on_ground as u8,
        m.mode().code(),
        m.status.code(),
        t.coins,
        t.kills
    )
}
