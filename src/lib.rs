//! mario-pca: tabular Q(λ) agents learning Infinite Mario in a PCA-projected state space.
//!
//! Layers, each using only those below it: `engine` (the game), then the agent and
//! experiment layers, then the terminal front end. See ARCHITECTURE.md.
//!
//! The terminal front end (`app`, the only code that uses ratatui and crossterm) is the
//! `tui` feature, on by default; everything else builds without it.

#[cfg(feature = "tui")]
pub mod app;
pub mod bench;
pub mod bench_training;
pub mod cli;
pub mod engine;
pub mod experiment;
pub mod files;
pub mod learn;

/// The version of the rules that decide results: the engine's mechanics, the reward, the
/// learner, and the built-in players whose play makes the default demonstrations (the
/// A* expert's `saves/demos/expert.demo` is that play, not an input of its own). Bump it
/// whenever a change to them makes a run give other results; a
/// results folder records it, and resuming or merging across a change is refused.
/// 2: generated levels played as the benchmark's (creatures inside tiles, passable inside
/// corners, the original wave goomba and bump generator), the reward paid per stomp, and
/// the learner in f64. 3: trial seeds drawn from the episodes' settings only, so that
/// variants of the learner and the PCA play the same trials. 4: eligibility traces kept
/// per step and written lazily (`learn::qlambda`): each visit's part of a trace is dropped
/// below the cut-off on its own, and a state's values are summed in another order.
pub const RULES_VERSION: u32 = 4;
