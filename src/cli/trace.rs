//! `mario-pca trace`: replay a key script and print the state after every tick.

use std::io::{BufWriter, Write};
use std::path::PathBuf;
use std::sync::Arc;

use anyhow::{Context, Result, bail};
use clap::Args;

use crate::engine::buttons::parse_script;
use crate::engine::{Mode, World, WorldConfig, level_text};

#[derive(Args, Debug)]
pub struct TraceArgs {
    /// Level file in the text format.
    #[arg(long)]
    pub level: PathBuf,
    /// Mario's starting power.
    #[arg(long, default_value = "small", value_parser = parse_mode)]
    pub mode: Mode,
    /// Mario's start in pixels, `X,Y` (x = centre, y = feet); default: the level's `M`.
    #[arg(long, value_parser = parse_start)]
    pub start: Option<(f32, f32)>,
    /// Ticks until a time-out death; 0 for none.
    #[arg(long, default_value_t = 3000)]
    pub time_limit: u32,
    /// Comma-separated runs `COUNT:KEYS`, KEYS from L R D J S or `-`, e.g. `30:-,40:RS`.
    #[arg(long)]
    pub keys: String,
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

pub fn run(args: &TraceArgs) -> Result<()> {
    let level = level_text::parse_file(&args.level)?;
    let script = parse_script(&args.keys)
        .map_err(anyhow::Error::msg)
        .context("--keys")?;
    if script.is_empty() {
        bail!("--keys: the script has no ticks");
    }
    let config = WorldConfig {
        mode: args.mode,
        time_limit: args.time_limit,
        start: args.start,
        ..WorldConfig::default()
    };
    let mut world = World::new(Arc::new(level), &config);
    let stdout = std::io::stdout();
    let mut out = BufWriter::new(stdout.lock());
    writeln!(out, "tick,x,y,xa,ya,onGround,mode,status,coins,kills")?;
    write_row(&mut out, 0, &world)?;
    for (i, keys) in script.iter().enumerate() {
        world.step(*keys);
        write_row(&mut out, i + 1, &world)?;
    }
    out.flush()?;
    Ok(())
}

/// One CSV row; floats print in the shortest form that reads back as the same f32.
fn write_row(out: &mut impl Write, tick: usize, world: &World) -> std::io::Result<()> {
    let m = world.mario();
    let t = world.totals();
    writeln!(
        out,
        "{tick},{:?},{:?},{:?},{:?},{},{},{},{},{}",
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
