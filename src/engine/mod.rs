//! The game world: a deterministic re-implementation of the Mario AI Benchmark v0.1.9.
//!
//! Nothing here reads the clock, the terminal or files, and nothing keeps global state:
//! a `World` is a plain value, and cloning it takes a snapshot.

pub mod buttons;
mod creatures;
mod damping;
pub mod events;
pub mod generator;
pub mod level;
pub mod level_text;
pub mod mario;
pub mod observation;
pub mod sprite;
pub mod tile;
pub mod world;

pub use buttons::Buttons;
pub use events::{DeathCause, TickEvents, Totals};
pub use generator::{GenParams, LevelStats, generate};
pub use level::{BlockCoins, CELL, EnemyKind, EnemySpawn, Level, LevelError, Theme};
pub use level_text::LevelTextError;
pub use mario::{Mode, Status};
pub use observation::{MarioState, Observation, SeenEnemy};
pub use sprite::{Sprite, SpriteKind};
pub use tile::Tile;
pub use world::{World, WorldConfig};
