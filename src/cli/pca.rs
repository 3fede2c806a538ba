//! `mario-pca pca`: fit a PCA basis on demonstrations, and show what a basis holds.

use std::fmt::Write;
use std::path::PathBuf;

use anyhow::{Context, Result};
use clap::{Args, Subcommand};

use crate::learn::features::FEATURE_NAMES;
use crate::learn::pca::{Pca, Scaling};
use crate::learn::setup::DemoSet;

#[derive(Subcommand, Debug)]
pub enum PcaCommand {
    /// Fit a basis on demonstrations (the default set, the expert's, if none are given) and save it.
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
    /// How features are scaled after centring: standard (z-scores), range or none.
    #[arg(long, default_value = "standard", value_parser = parse_scaling)]
    pub scaling: Scaling,
    /// The basis file to write.
    #[arg(long)]
    pub out: PathBuf,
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
    let demos = DemoSet::load(&args.demos)?;
    if args.demos.is_empty() {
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
