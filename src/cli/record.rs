//! `mario-pca record`: record a built-in agent's episodes as a demonstration file.

use std::path::PathBuf;

use anyhow::{Context, Result};
use clap::Args;

use crate::learn::demo::{AgentKind, record_agent};
use crate::learn::env::EpisodeConfig;

#[derive(Args, Debug)]
pub struct RecordArgs {
    /// Who plays: `astar` (the A* expert), `random` (random buttons) or `right` (runs
    /// right, jumping).
    #[arg(long, value_parser = AgentKind::parse)]
    pub agent: AgentKind,
    /// Episodes to record.
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..))]
    pub episodes: u32,
    /// Seeds the stream of levels and starting modes (and the random agent).
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// The demonstration file to write.
    #[arg(long)]
    pub out: PathBuf,
    /// Generator difficulty of the levels.
    #[arg(long, default_value_t = 0)]
    pub difficulty: u32,
    /// Ticks before a time-out (at least 1).
    #[arg(long, default_value_t = 3000)]
    pub time_limit: u32,
    /// Play this level file in every episode instead of generated levels.
    #[arg(long)]
    pub level: Option<PathBuf>,
}

pub fn run(args: &RecordArgs) -> Result<()> {
    let config = EpisodeConfig {
        difficulty: args.difficulty,
        time_limit: args.time_limit,
        level_file: args.level.clone(),
        ..EpisodeConfig::default()
    };
    let demo = record_agent(args.agent, args.episodes as usize, args.seed, &config)?;
    demo.save(&args.out).context("writing the demonstration")?;
    say!(
        "recorded {} episodes of the {} ({} states) to {}",
        demo.episodes.len(),
        demo.source,
        demo.states(),
        args.out.display()
    )?;
    Ok(())
}
