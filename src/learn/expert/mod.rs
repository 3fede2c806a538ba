//! The expert: a player that plans with A* over copies of the world, as the winner of
//! the 2009 Mario AI competition did (Robin Baumgarten's agent). The engine's forward
//! model is exact, so what it plans is what happens.
//!
//! Every tick it searches for a fixed number of simulated nodes (not a time budget, so
//! the same level and seed give the same play bit for bit on any machine), in a tree kept
//! from tick to tick. Every [`HOLD`] ticks it commits to the first move of the best path
//! and the subtree under that move becomes the tree.

mod moves;
mod search;

use std::collections::VecDeque;

use crate::engine::{Buttons, World};
pub use moves::HOLD;
use search::Tree;

/// How hard the expert thinks.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub struct ExpertConfig {
    /// Nodes simulated per tick at most (each is a world copy and [`HOLD`] ticks).
    pub budget: u32,
    /// The search stops early once its best path reaches this far right, pixels.
    pub horizon: u32,
}

impl Default for ExpertConfig {
    fn default() -> Self {
        ExpertConfig {
            budget: 300,
            horizon: 176,
        }
    }
}

/// The A* player.
#[derive(Clone, Debug)]
pub struct Expert {
    config: ExpertConfig,
    tree: Option<Tree>,
    /// Moves committed to and not yet played; the tree's root is the world after them.
    queue: VecDeque<Buttons>,
    /// The world the next call should be given if the last move was played.
    expected: Option<World>,
    simulated: u64,
}

impl Expert {
    pub fn new(config: ExpertConfig) -> Expert {
        Expert {
            config,
            tree: None,
            queue: VecDeque::new(),
            expected: None,
            simulated: 0,
        }
    }

    /// The buttons to hold this tick in `world`. Any world will do: when it is not the
    /// one the last answer led to (a new episode, or a person played in between) the
    /// expert starts planning afresh from it.
    pub fn act(&mut self, world: &World) -> Buttons {
        if !self
            .expected
            .as_ref()
            .is_some_and(|e| same_moment(e, world))
        {
            self.queue.clear();
            self.tree = Some(Tree::new(world.clone()));
        }
        let horizon = self.config.horizon as f32;
        let tree = self.tree.as_mut().expect("made above");
        self.simulated += tree.search(self.config.budget, horizon) as u64;
        if self.queue.is_empty() {
            let b = tree.advance(horizon);
            self.queue.extend(std::iter::repeat_n(b, HOLD as usize));
        }
        let b = self.queue.pop_front().expect("filled above");
        let mut next = world.clone();
        next.step(b);
        self.expected = Some(next);
        b
    }

    /// Where Mario is planned to go after the moves already committed to: his position
    /// (x, feet y, in pixels) every [`HOLD`] ticks, starting with where those moves leave
    /// him. Empty before the first call of [`Expert::act`].
    pub fn planned_path(&self) -> Vec<(f32, f32)> {
        let Some(tree) = &self.tree else {
            return Vec::new();
        };
        let m = tree.root().mario();
        std::iter::once((m.x, m.y))
            .chain(tree.plan(self.config.horizon as f32))
            .collect()
    }

    /// Nodes simulated since the expert was made, for measuring.
    pub fn simulated(&self) -> u64 {
        self.simulated
    }
}

impl Default for Expert {
    fn default() -> Self {
        Expert::new(ExpertConfig::default())
    }
}

/// Whether two worlds are at the same moment of the same play: the same tick, Mario and
/// sprites (the map only changes through them).
fn same_moment(a: &World, b: &World) -> bool {
    std::sync::Arc::ptr_eq(a.level(), b.level())
        && a.ticks() == b.ticks()
        && a.mario() == b.mario()
        && a.sprites().eq(b.sprites())
}
