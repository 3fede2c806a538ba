//! `mario-pca bench`: how fast the engine (and later the learner) runs on this machine.

use std::time::Duration;

use anyhow::Result;
use clap::Args;

use crate::bench;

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
    let f = bench::engine_figures(args.reps.clamp(1, 99), each);
    if args.json {
        println!("{}", serde_json::to_string_pretty(&f)?);
        return Ok(());
    }
    println!(
        "engine, single thread, difficulty-0 levels, resets included (median of {} runs)",
        args.reps
    );
    println!(
        "  run-right agent            {:>12.0} ticks/s",
        f.engine_ticks_per_s
    );
    println!(
        "  run-right + observation    {:>12.0} ticks/s",
        f.engine_obs_ticks_per_s
    );
    println!(
        "  random agent               {:>12.0} ticks/s",
        f.random_ticks_per_s
    );
    println!(
        "  random + observation       {:>12.0} ticks/s",
        f.random_obs_ticks_per_s
    );
    println!("  level generation           {:>12.1} µs", f.level_gen_us);
    println!("  world clone                {:>12.0} ns", f.world_clone_ns);
    println!(
        "  run-right episode length   {:>12.0} ticks",
        f.run_right_ticks_per_episode
    );
    Ok(())
}
