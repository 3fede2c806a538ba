//! `mario-pca screenshot`: a frame of any screen of the app written as SVG, drawn by the
//! app exactly as the terminal would get it (for the documentation and the tests).

use std::path::PathBuf;

use anyhow::{Result, anyhow, bail};
use clap::{Args, ValueEnum};

use super::levels::GenArgs;
use super::trace::parse_mode;
use super::watch::watched;
use crate::app::choice::{LevelChoice, PlayChoices};
use crate::app::screens::watch::Watched;
use crate::app::screenshot::{Shot, ShotOptions, frame};
use crate::app::svg_frame::buffer_svg;
use crate::app::widgets::world_view::{MAX_FIXED_SCALE, Zoom};
use crate::engine::{Mode, level_text};
use crate::files::write_atomic;

#[derive(Copy, Clone, Debug, ValueEnum)]
pub enum ShotScreen {
    Menu,
    Play,
    Levels,
    Pca,
    Train,
    Watch,
    /// Two players on one level: --agent (else the expert) and --beside.
    Watch2,
}

#[derive(Args, Debug)]
pub struct ScreenshotArgs {
    /// The screen: the menu, Play (Mario running right), Levels, PCA (the built-in
    /// demonstrations' basis), Train (the set-up), Watch (--agent, else the A* expert)
    /// or Watch2 (--agent and --beside on one level).
    #[arg(long, value_enum, default_value = "play")]
    pub screen: ShotScreen,
    #[command(flatten)]
    pub gen_args: GenArgs,
    /// Draw this level file instead of a generated level.
    #[arg(long, conflicts_with = "seed")]
    pub level: Option<PathBuf>,
    /// Mario's starting power.
    #[arg(long, default_value = "large", value_parser = parse_mode)]
    pub mode: Mode,
    /// The saved agent to watch; the A* expert plays without one.
    #[arg(long)]
    pub agent: Option<PathBuf>,
    /// For watch2: the saved agent, or `expert`, watched beside --agent.
    #[arg(long)]
    pub beside: Option<PathBuf>,
    /// The terminal's size, columns × rows.
    #[arg(long, default_value = "120x40", value_parser = parse_size)]
    pub size: (u16, u16),
    /// Ticks played before the frame is taken.
    #[arg(long, default_value_t = 60)]
    pub ticks: u32,
    /// The world's scale: `fit` (as the app starts) or 1 to 4.
    #[arg(long, default_value = "fit", value_parser = parse_zoom)]
    pub zoom: Zoom,
    /// Where the team's level files are (the Levels screen).
    #[arg(long, default_value = "levels")]
    pub levels_dir: PathBuf,
    /// The SVG file to write.
    #[arg(long)]
    pub out: PathBuf,
}

fn parse_size(s: &str) -> Result<(u16, u16), String> {
    let bad = || format!("`{s}` is not a size: use COLUMNSxROWS, e.g. 120x40");
    let (w, h) = s.split_once(['x', '×']).ok_or_else(bad)?;
    let (w, h): (u16, u16) = (w.parse().map_err(|_| bad())?, h.parse().map_err(|_| bad())?);
    if w < 20 || h < 8 {
        return Err(format!("{w}x{h} is too small: 20x8 at least"));
    }
    Ok((w, h))
}

fn parse_zoom(s: &str) -> Result<Zoom, String> {
    match s {
        "fit" => Ok(Zoom::Fit),
        _ => match s.parse::<u16>() {
            Ok(n) if (1..=MAX_FIXED_SCALE).contains(&n) => Ok(Zoom::Fixed(n)),
            _ => Err(format!(
                "`{s}` is not a scale: use fit or 1 to {MAX_FIXED_SCALE}"
            )),
        },
    }
}

pub fn run(args: &ScreenshotArgs) -> Result<()> {
    let level = match &args.level {
        Some(path) => {
            level_text::parse_file(path)?;
            LevelChoice::File(path.clone())
        }
        None => LevelChoice::Generated(args.gen_args.params(args.gen_args.seed.unwrap_or(1))),
    };
    let watching = matches!(args.screen, ShotScreen::Watch | ShotScreen::Watch2);
    if args.agent.is_some() && !watching {
        bail!("--agent is for --screen watch or watch2");
    }
    if args.beside.is_some() != matches!(args.screen, ShotScreen::Watch2) {
        bail!("--screen watch2 needs --beside, and --beside is for it alone");
    }
    let agent = match &args.agent {
        Some(agent) => Watched::Saved(agent.clone()),
        None => Watched::Expert,
    };
    let shot = match args.screen {
        ShotScreen::Menu => Shot::Menu,
        ShotScreen::Play => Shot::Play,
        ShotScreen::Levels => Shot::Levels,
        ShotScreen::Pca => Shot::Pca,
        ShotScreen::Train => Shot::Train,
        ShotScreen::Watch => Shot::Watch(agent, None),
        ShotScreen::Watch2 => Shot::Watch(agent, args.beside.as_deref().map(watched).transpose()?),
    };
    let buffer = frame(&ShotOptions {
        shot,
        choices: PlayChoices {
            level,
            mode: args.mode,
            ..PlayChoices::default()
        },
        size: args.size,
        ticks: args.ticks,
        zoom: args.zoom,
        levels_dir: args.levels_dir.clone(),
    })
    .map_err(|e| anyhow!(e))?;
    write_atomic(&args.out, buffer_svg(&buffer).as_bytes())?;
    println!(
        "wrote {} ({}×{} cells)",
        args.out.display(),
        args.size.0,
        args.size.1
    );
    Ok(())
}
