//! `mario-pca pca`: fit a PCA basis on demonstrations, and show what a basis holds.

use std::fmt::Write;
use std::path::PathBuf;

use anyhow::{Context, Result, bail};
use clap::{Args, Subcommand};

use crate::learn::features::FEATURE_NAMES;
use crate::learn::pca::{Pca, Scaling};
use crate::learn::setup::{DemoChoice, DemoSet, DemoSource};

#[derive(Subcommand, Debug)]
pub enum PcaCommand {
    /// Fit a basis on demonstrations (the default set, the expert's, if none are given;
    /// a built-in player's; or a saved agent's greedy play) and save it.
    Fit(FitArgs),
    /// Print a basis: the variance each component explains and the loadings.
    Show {
        /// A basis written by `pca fit`.
        file: PathBuf,
    },
}

#[derive(Args, Debug)]
pub struct FitArgs {
    /// Demonstration files whose states to fit on; default: saves/demos/expert.demo.
    #[arg(long, num_args = 1..)]
    pub demos: Vec<PathBuf>,
    /// Who played the demonstrations: expert, right, random, mix (right and random),
    /// files (the --demos) or agent (the --agent's greedy play) [default: agent with
    /// --agent, files with --demos, else expert].
    #[arg(long, value_parser = DemoSource::parse)]
    pub source: Option<DemoSource>,
    /// A saved agent whose greedy play to fit on, as `[pca] agent` in a configuration.
    #[arg(long, value_name = "FILE", conflicts_with = "demos")]
    pub agent: Option<PathBuf>,
    /// Episodes a built-in player or the agent plays, or the first this many of the
    /// files [default: 30, or all of the files].
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..))]
    pub episodes: Option<u32>,
    /// How features are scaled after centring: standard (z-scores), range or none.
    #[arg(long, default_value = "standard", value_parser = parse_scaling)]
    pub scaling: Scaling,
    /// The basis file to write.
    #[arg(long)]
    pub out: PathBuf,
}

impl FitArgs {
    /// The demonstrations the flags choose, or why they choose none.
    fn choice(&self) -> Result<DemoChoice<'_>> {
        let source = match (self.source, &self.agent, self.demos.is_empty()) {
            (Some(source), _, _) => source,
            (None, Some(_), _) => DemoSource::Agent,
            (None, None, false) => DemoSource::Files,
            (None, None, true) => DemoSource::Expert,
        };
        let (files, agent) = (source == DemoSource::Files, source == DemoSource::Agent);
        if files == self.demos.is_empty() {
            bail!("--demos goes with --source files, and --source files needs --demos");
        }
        if agent != self.agent.is_some() {
            bail!("--agent goes with --source agent, and --source agent needs --agent FILE");
        }
        Ok(DemoChoice {
            source,
            files: &self.demos,
            agent: self.agent.as_deref(),
            episodes: self.episodes.unwrap_or(0) as usize,
            states: 0,
        })
    }
}

fn parse_scaling(s: &str) -> Result<Scaling, String> {
    Scaling::parse(s).ok_or_else(|| format!("`{s}` is not a scaling: use standard, range or none"))
}

pub fn run(cmd: &PcaCommand) -> Result<()> {
    match cmd {
        PcaCommand::Fit(args) => fit(args),
        PcaCommand::Show { file } => {
            let pca = Pca::load(file)?;
            super::put(&format!("PCA basis {}\n{}", file.display(), report(&pca)))?;
            Ok(())
        }
    }
}

fn fit(args: &FitArgs) -> Result<()> {
    let choice = args.choice()?;
    let demos = DemoSet::choose(&choice).context(match args.agent {
        Some(_) => "reading --agent",
        None => "reading the demonstrations",
    })?;
    if args.source.is_none() && choice.source == DemoSource::Expert {
        say!(
            "no --demos given: fitting on the default set, {}",
            demos.name
        )?;
    }
    let pca = demos
        .fit(args.scaling)
        .with_context(|| format!("fitting PCA on {}", demos.name))?;
    pca.save(&args.out).context("writing the basis")?;
    super::put(&format!(
        "saved to {}\n{}",
        args.out.display(),
        report(&pca)
    ))?;
    Ok(())
}

/// The variance table and the loadings, within 80 columns (the source may run longer).
fn report(pca: &Pca) -> String {
    let mut out = String::new();
    let source = match pca.source.as_str() {
        "" => "unknown demonstrations",
        s => s,
    };
    let _ = writeln!(
        out,
        "fitted on {} states ({} scaling) from",
        pca.samples,
        pca.scaling.name()
    );
    let _ = writeln!(out, "  {source}\n");
    let _ = writeln!(out, "component   variance  explained  cumulative");
    let mut cumulative = 0.0;
    for (i, (v, r)) in pca.variances.iter().zip(pca.explained_ratio()).enumerate() {
        cumulative += r;
        let _ = writeln!(
            out,
            "  PC{:<6} {v:>10.4}  {:>8.1}%  {:>9.1}%",
            i + 1,
            100.0 * r,
            100.0 * cumulative
        );
    }
    let _ = write!(out, "\nloadings (features × components)\n{:<14}", "");
    for i in 0..pca.components.len() {
        let _ = write!(out, "{:>7}", format!("PC{}", i + 1));
    }
    for (j, name) in FEATURE_NAMES.iter().enumerate() {
        let _ = write!(out, "\n{name:<14}");
        for c in &pca.components {
            let _ = write!(out, "{:>7.3}", c[j]);
        }
    }
    out.push('\n');
    out
}
