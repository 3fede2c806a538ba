//! The command line: one subcommand per job, each a thin call into the layers.
//!
//! The commands that open the terminal app (`play`, `watch`, `screenshot`, `mario-pca`
//! alone, `train` without `--headless`) exist only with the `tui` feature; without it the
//! binary has every headless command and no terminal code.

/// `println!` that returns the failure to write (a full disk, say) as an error naming
/// standard output, where `println!` would panic.
macro_rules! say {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        writeln!(std::io::stdout(), $($arg)*)
            .map_err(|e| anyhow::anyhow!("writing to standard output: {e}"))
    }};
}

mod bench;
mod config;
mod evaluate;
mod experiment;
mod levels;
mod pca;
#[cfg(feature = "tui")]
mod play;
mod record;
#[cfg(feature = "tui")]
mod screenshot;
mod sweep;
mod trace;
mod train;
#[cfg(feature = "tui")]
mod watch;

use std::io::Write as _;
use std::process::ExitCode;

use clap::{Parser, Subcommand};

#[derive(Parser, Debug)]
#[command(
    name = "mario-pca",
    version,
    about = "Q(λ) agents learning Infinite Mario in a PCA-projected state space"
)]
#[cfg_attr(not(feature = "tui"), command(after_help = WITHOUT_TUI))]
pub struct Cli {
    #[command(subcommand)]
    pub command: Option<Command>,
}

#[derive(Subcommand, Debug)]
pub enum Command {
    /// Open the terminal app on the Play screen (plain `mario-pca` opens its menu).
    #[cfg(feature = "tui")]
    Play(play::PlayArgs),
    /// Replay a key script on a level and print Mario's state after every tick as CSV.
    Trace(trace::TraceArgs),
    /// Check, print or measure levels.
    #[command(subcommand)]
    Levels(levels::LevelsCommand),
    /// Measure how fast the engine runs on this machine.
    Bench(bench::BenchArgs),
    /// Run the paper's experiment headless (every k × trials × episodes), or merge shards.
    Experiment(experiment::ExperimentArgs),
    /// Run a sweep of experiment variants (the paper's open choices) into one folder, and
    /// judge the paper's claims on each.
    #[command(subcommand)]
    Sweep(sweep::SweepCommand),
    /// Print the experiment's configuration as TOML: the default, or a file's, checked.
    Config(config::ConfigArgs),
    /// Record a built-in agent's episodes as a demonstration file.
    Record(record::RecordArgs),
    /// Fit a PCA basis on demonstrations, or show one.
    #[command(subcommand)]
    Pca(pca::PcaCommand),
    /// Open the app's Train screen and train one agent there (--headless: here), and save it.
    Train(train::TrainArgs),
    /// Open the app's Watch screen on a saved agent playing a level.
    #[cfg(feature = "tui")]
    Watch(watch::WatchArgs),
    /// Play a saved agent greedily and report wins, reward, distance, kills, coins.
    Evaluate(evaluate::EvaluateArgs),
    /// Write a frame of the Play, Watch or Levels screen as SVG, drawn as the app draws it.
    #[cfg(feature = "tui")]
    Screenshot(screenshot::ScreenshotArgs),
}

/// What a binary built without the `tui` feature says of the commands it lacks.
#[cfg(not(feature = "tui"))]
const WITHOUT_TUI: &str = "This mario-pca was built without the terminal app (cargo feature \
    `tui`): play, watch, screenshot, `mario-pca` alone and `train` without --headless are \
    not in it.";

/// Write `text` to standard output as it is; a failure to write is an error.
fn put(text: &str) -> anyhow::Result<()> {
    std::io::stdout()
        .write_all(text.as_bytes())
        .map_err(|e| anyhow::anyhow!("writing to standard output: {e}"))
}

/// Run the command line; errors go to stderr with a non-zero exit.
pub fn run() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        #[cfg(feature = "tui")]
        Some(Command::Play(args)) => play::run(&args),
        Some(Command::Trace(args)) => trace::run(&args),
        Some(Command::Levels(cmd)) => levels::run(&cmd),
        Some(Command::Bench(args)) => bench::run(&args),
        Some(Command::Experiment(args)) => experiment::run(&args),
        Some(Command::Sweep(cmd)) => sweep::run(&cmd),
        Some(Command::Config(args)) => config::run(&args),
        Some(Command::Record(args)) => record::run(&args),
        Some(Command::Pca(cmd)) => pca::run(&cmd),
        Some(Command::Train(args)) => train::run(&args),
        #[cfg(feature = "tui")]
        Some(Command::Watch(args)) => watch::run(&args),
        Some(Command::Evaluate(args)) => evaluate::run(&args),
        #[cfg(feature = "tui")]
        Some(Command::Screenshot(args)) => screenshot::run(&args),
        #[cfg(feature = "tui")]
        None => play::menu(),
        #[cfg(not(feature = "tui"))]
        None => Err(anyhow::anyhow!(
            "{WITHOUT_TUI} Give a command: `mario-pca --help` lists them."
        )),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::FAILURE
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::CommandFactory;

    #[test]
    fn command_line_definition_is_consistent() {
        Cli::command().debug_assert();
    }
}
