//! `mario-pca watch FILE [--beside OTHER]`: open the app on the Watch screen, the saved
//! agent playing a level greedily (and another, or the expert, beside it).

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
    /// Another saved agent, or `expert`, to watch beside it on the same level.
    #[arg(long)]
    pub beside: Option<PathBuf>,
    /// The level it plays and how Mario starts.
    #[command(flatten)]
    pub play: PlayArgs,
}

pub fn run(args: &WatchArgs) -> Result<()> {
    // What the file holds is read in the app, which shows why it does not load.
    if !args.file.is_file() {
        bail!("{}: no such file", args.file.display());
    }
    let beside = args.beside.as_deref().map(watched).transpose()?;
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
        watch_beside: beside,
        ..AppOptions::default()
    })
}

/// `expert`, or a saved agent's file.
pub fn watched(path: &std::path::Path) -> Result<Watched> {
    if path.as_os_str() == "expert" {
        return Ok(Watched::Expert);
    }
    if !path.is_file() {
        bail!("{}: no such file", path.display());
    }
    Ok(Watched::Saved(path.to_path_buf()))
}
