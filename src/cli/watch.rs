//! `mario-pca watch FILE`: open the app on the Watch screen, the saved agent playing a
//! level greedily.

use std::path::PathBuf;

use anyhow::{Result, bail};
use clap::Args;

use super::play::PlayArgs;
use crate::app::choice::{LevelChoice, PlayChoices};
use crate::app::screens::watch::Watched;
use crate::app::{self, AppOptions};

#[derive(Args, Debug)]
pub struct WatchArgs {
    /// A saved agent, e.g. saves/agents/k4-t0-500ep-s2015.agent.
    pub file: PathBuf,
    /// The level it plays and how Mario starts.
    #[command(flatten)]
    pub play: PlayArgs,
}

pub fn run(args: &WatchArgs) -> Result<()> {
    // What the file holds is read in the app, which shows why it does not load.
    if !args.file.is_file() {
        bail!("{}: no such file", args.file.display());
    }
    let p = &args.play;
    let level = match &p.level {
        Some(path) => LevelChoice::File(path.clone()),
        None => LevelChoice::Generated(p.gen_args.params(p.gen_args.seed.unwrap_or(1))),
    };
    app::run(&AppOptions {
        input: p.input,
        watch: Some((
            Watched::Saved(args.file.clone()),
            PlayChoices {
                level,
                mode: p.mode,
                ..PlayChoices::default()
            },
        )),
        ..AppOptions::default()
    })
}
