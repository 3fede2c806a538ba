//! The game world: a deterministic re-implementation of the Mario AI Benchmark v0.1.9.
//!
//! Nothing here reads the clock, the terminal or files, and nothing keeps global state:
//! a `World` is a plain value, and cloning it takes a snapshot.

pub mod buttons;
pub mod level;
pub mod tile;

pub use buttons::Buttons;
pub use level::{BlockCoins, CELL, EnemyKind, EnemySpawn, Level, LevelError, Theme};
pub use tile::Tile;
