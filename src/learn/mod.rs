//! The paper's agent: its state features, actions and reward, PCA, the tabular Q(λ)
//! learner, and the built-in players (the A* expert among them). It knows the engine, never the terminal.

pub mod actions;
pub mod agent;
mod agent_v5;
pub mod demo;
pub mod demonstrators;
pub mod discretize;
pub mod env;
pub mod expert;
pub mod features;
mod huge_pages;
pub mod iterative;
pub mod pca;
mod prefetch;
pub mod qlambda;
pub mod qtable;
pub mod reward;
pub mod setup;
pub mod space_choice;
pub mod state_cache;
pub mod step_timing;
pub mod train;
