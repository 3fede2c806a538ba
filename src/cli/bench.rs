//! `mario-pca bench`: how fast the engine (and later the learner) runs on this machine.

use std::time::Duration;

use anyhow::Result;
use clap::Args;

use crate::learn::step_timing;
use crate::{bench, bench_training};

#[derive(Args, Debug)]
pub struct BenchArgs {
    /// Print one JSON object instead of a table.
    #[arg(long)]
    pub json: bool,
    /// Timed repetitions per figure (the median is reported).
    #[arg(long, default_value_t = 5)]
    pub reps: usize,
    /// Seconds each repetition runs for at least.
    #[arg(long, default_value_t = 0.4)]
    pub seconds: f64,
}

impl Default for BenchArgs {
    fn default() -> Self {
        BenchArgs {
            json: false,
            reps: 5,
            seconds: 0.4,
        }
    }
}

pub fn run(args: &BenchArgs) -> Result<()> {
    let each = Duration::from_secs_f64(args.seconds.clamp(0.01, 60.0));
    let reps = args.reps.clamp(1, 99);
    let f = bench::engine_figures(reps, each);
    let t = bench_training::training_figures(reps, each);
    if args.json {
        #[derive(serde::Serialize)]
        struct All<'a> {
            #[serde(flatten)]
            engine: &'a bench::EngineFigures,
            #[serde(flatten)]
            training: &'a bench_training::TrainingFigures,
        }
        let all = All {
            engine: &f,
            training: &t,
        };
        say!("{}", serde_json::to_string_pretty(&all)?)?;
        return Ok(());
    }
    say!(
        "engine, single thread, difficulty-0 levels, resets included (median of {} runs)",
        args.reps
    )?;
    say!(
        "  run-right agent            {:>12.0} ticks/s",
        f.engine_ticks_per_s
    )?;
    say!(
        "  run-right + observation    {:>12.0} ticks/s",
        f.engine_obs_ticks_per_s
    )?;
    say!(
        "  random agent               {:>12.0} ticks/s",
        f.random_ticks_per_s
    )?;
    say!(
        "  random + observation       {:>12.0} ticks/s",
        f.random_obs_ticks_per_s
    )?;
    say!("  level generation           {:>12.1} µs", f.level_gen_us)?;
    say!("  world clone                {:>12.0} ns", f.world_clone_ns)?;
    say!(
        "  run-right episode length   {:>12.0} ticks",
        f.run_right_ticks_per_episode
    )?;
    say!(
        "  A* expert                  {:>12.3} ms/tick ({:.0} nodes/tick, small Mario)",
        f.expert_ms_per_tick,
        f.expert_nodes_per_tick
    )?;
    say!("training (an engine tick, features, projection, discretization, Q(λ) update)")?;
    say!(
        "  k = 4 agent, 32 tilings    {:>12.0} steps/s",
        t.train_steps_per_s
    )?;
    say!(
        "  k = 4 agent, plain grid    {:>12.0} steps/s",
        t.train_grid_steps_per_s
    )?;
    say!(
        "  full-state agent           {:>12.0} steps/s",
        t.train_full_steps_per_s
    )?;
    say!(
        "  episode length             {:>12.0} ticks",
        t.train_ticks_per_episode
    )?;
    say!(
        "  paper's experiment         {:>12.1} hours on {} cores (estimate)",
        t.paper_experiment_estimate_s / 3600.0,
        t.cores
    )?;
    if let Some(parts) = &t.step_parts_ns {
        say!("where a training step's time goes (ns a step: 32 tilings, grid, full state)")?;
        for (i, (_, name)) in step_timing::NAMES.iter().enumerate() {
            let [t, g, f] = parts.map(|p| p.0[i]);
            say!("  {name:<24} {t:>8.1} {g:>8.1} {f:>8.1}")?;
        }
    }
    Ok(())
}
