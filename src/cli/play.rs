//! `mario-pca play` (and `mario-pca` alone): open the terminal app.

use std::path::PathBuf;

use anyhow::Result;
use clap::Args;

use super::levels::GenArgs;
use super::trace::parse_mode;
use crate::app::choice::{LevelChoice, PlayChoices};
use crate::app::terminal::InputChoice;
use crate::app::{self, AppOptions};
use crate::engine::{Mode, level_text};

#[derive(Args, Debug)]
pub struct PlayArgs {
    #[command(flatten)]
    pub gen_args: GenArgs,
    /// Play this level file instead of a generated level.
    #[arg(long, conflicts_with = "seed")]
    pub level: Option<PathBuf>,
    /// Mario's starting power.
    #[arg(long, default_value = "fire", value_parser = parse_mode)]
    pub mode: Mode,
    /// How held keys are read: ask the terminal, or force one way.
    #[arg(long, value_enum, default_value_t)]
    pub input: InputChoice,
}

/// Open the app on the Play screen.
pub fn run(args: &PlayArgs) -> Result<()> {
    let level = match &args.level {
        Some(path) => {
            // A bad file is reported before the terminal is taken over.
            level_text::parse_file(path)?;
            LevelChoice::File(path.clone())
        }
        None => LevelChoice::Generated(args.gen_args.params(args.gen_args.seed.unwrap_or(1))),
    };
    app::run(&AppOptions {
        input: args.input,
        play: Some(PlayChoices {
            level,
            mode: args.mode,
            ..PlayChoices::default()
        }),
        ..AppOptions::default()
    })
}

/// Open the app on its menu.
pub fn menu() -> Result<()> {
    app::run(&AppOptions::default())
}
