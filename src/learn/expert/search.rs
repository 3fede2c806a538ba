//! The A* tree over snapshots of the world.
//!
//! A node is the world after one move held for [`HOLD`] ticks. Its cost is the time
//! played (slightly discounted, which leans towards nodes further on) plus the time still
//! needed to reach the exit at top speed, plus heavy penalties for being hurt or dying.
//! As in the 2009 winner, a child is first ranked by a guess made without simulating it;
//! it is simulated when it comes out of the open list, and put back if it turned out
//! worse than guessed. States close to ones already expanded are penalised so that the
//! many ways of standing against the same wall are not all explored.
//!
//! The tree is kept between ticks: when the player commits to the first move of the
//! best path, the subtree under it becomes the new tree and the search goes on.

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use rustc_hash::FxHashSet;

use super::moves::{HOLD, can_jump, goal_x, guess, moves, remaining_ticks};
use crate::engine::{Buttons, CELL, DeathCause, Mode, Status, World};

/// Weight of the time played in a node's rank (below 1: a slight lean towards progress).
const PLAYED_WEIGHT: f64 = 0.9;
/// Penalty per unit of damage (losing a power 1, dying 2, falling in a pit 5), less a
/// little per tick it happens later, so that harm that cannot be avoided is put off.
const DAMAGE_PENALTY: f64 = 1_000_000.0;
const LATER_CREDIT: f64 = 100.0;
/// Added to a node whose state is close to one already expanded.
const REVISIT_PENALTY: f64 = 1500.0;
/// A node is put back when its simulation is this much worse than its guess.
const GUESS_SLACK: f64 = 0.1;
/// Won nodes rank this far ahead of any other.
const WIN_BONUS: f64 = 1000.0;

const NO_PARENT: u32 = u32::MAX;

#[derive(Clone, Debug)]
struct Node {
    parent: u32,
    /// The move from the parent.
    buttons: Buttons,
    /// The world after the move, once simulated.
    world: Option<World>,
    /// The world's tick count after the move.
    ticks: u32,
    /// Time still needed to win, with the penalties: guessed, then simulated.
    remaining: f64,
    /// Damage penalties of this node and its ancestors.
    penalty: f64,
    /// Whether its children have been made, and how many it has.
    expanded: bool,
    children: u8,
    /// Whether it waits in the open list.
    open: bool,
    revisit: bool,
}

impl Node {
    fn rank(&self) -> f64 {
        self.remaining + PLAYED_WEIGHT * self.ticks as f64
    }

    fn mario_x(&self) -> f32 {
        self.world.as_ref().map_or(f32::MIN, |w| w.mario().x)
    }

    /// Whether Mario stands on something here: a path that ends in the air may still
    /// end in a pit, so the search goes on past it.
    fn landed(&self) -> bool {
        self.world.as_ref().is_some_and(|w| w.mario().on_ground)
    }
}

/// An open-list entry: lowest rank first, then the older node.
#[derive(Copy, Clone, Debug)]
struct Open {
    rank: f64,
    node: u32,
}

impl PartialEq for Open {
    fn eq(&self, other: &Self) -> bool {
        self.cmp(other) == Ordering::Equal
    }
}

impl Eq for Open {}

impl PartialOrd for Open {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for Open {
    /// Reversed, for the max-heap.
    fn cmp(&self, other: &Self) -> Ordering {
        other
            .rank
            .total_cmp(&self.rank)
            .then(other.node.cmp(&self.node))
    }
}

/// The search tree, rooted at the state the next committed move starts from.
#[derive(Clone, Debug)]
pub struct Tree {
    nodes: Vec<Node>,
    open: BinaryHeap<Open>,
    /// Expanded states, cut into cells of 4 px × 4 px × 4 ticks.
    seen: FxHashSet<(i32, i32, u32)>,
    goal: f64,
    /// The simulated node with the least time still needed, for stopping early.
    best: u32,
    scratch: Vec<Buttons>,
}

impl Tree {
    pub fn new(root: World) -> Tree {
        let goal = goal_x(&root);
        let m = root.mario();
        let remaining = remaining_ticks(goal, m.x, m.xa);
        let mut tree = Tree {
            nodes: vec![Node {
                parent: NO_PARENT,
                buttons: Buttons::NONE,
                ticks: root.ticks(),
                world: Some(root),
                remaining,
                penalty: 0.0,
                expanded: false,
                children: 0,
                open: false,
                revisit: false,
            }],
            open: BinaryHeap::new(),
            seen: FxHashSet::default(),
            goal,
            best: 0,
            scratch: Vec::new(),
        };
        tree.expand(0);
        tree
    }

    pub fn root(&self) -> &World {
        self.nodes[0].world.as_ref().expect("the root is simulated")
    }

    /// Simulate up to `budget` nodes, stopping early once the best path reaches
    /// `horizon` pixels past the root with Mario on his feet. Returns the number simulated.
    pub fn search(&mut self, budget: u32, horizon: f32) -> u32 {
        let root_x = self.nodes[0].mario_x();
        let mut simulated = 0;
        while simulated < budget {
            let best = &self.nodes[self.best as usize];
            if best.mario_x() - root_x >= horizon && best.landed() {
                break;
            }
            let Some(Open { node, .. }) = self.open.pop() else {
                break;
            };
            let i = node as usize;
            self.nodes[i].open = false;
            if self.nodes[i].world.is_none() {
                let guessed = self.nodes[i].remaining;
                self.simulate(i);
                simulated += 1;
                let key = self.cell(i);
                let n = &mut self.nodes[i];
                if !n.revisit && self.seen.contains(&key) {
                    n.revisit = true;
                    n.remaining += REVISIT_PENALTY;
                    self.push(i);
                    continue;
                }
                if self.nodes[i].remaining - guessed > GUESS_SLACK {
                    self.push(i);
                    continue;
                }
            }
            self.take(i);
        }
        simulated
    }

    /// The node to commit towards. Among the simulated nodes reached without harm and
    /// with a way on that is not known to end in harm: the one with the least time still
    /// needed, or the furthest right when that one has not got `horizon` far and the
    /// furthest is well ahead of it. When harm cannot be avoided, the least bad.
    fn target(&self, horizon: f32) -> u32 {
        let n = self.nodes.len();
        let harmed = |i: usize| {
            let p = self.nodes[i].parent;
            p != NO_PARENT && self.nodes[i].penalty > self.nodes[p as usize].penalty
        };
        // Unharmed all the way from the root (parents come before their children).
        let mut clean = vec![true; n];
        for i in 1..n {
            clean[i] = clean[self.nodes[i].parent as usize] && !harmed(i);
        }
        // A node has a way on unless it is harmed or every child it has is a dead end;
        // one not simulated yet may have.
        let mut ways_on = vec![0u32; n];
        let mut open_way = vec![false; n];
        for i in (1..n).rev() {
            let node = &self.nodes[i];
            open_way[i] =
                node.world.is_none() || (!harmed(i) && (node.children == 0 || ways_on[i] > 0));
            if open_way[i] {
                ways_on[node.parent as usize] += 1;
            }
        }
        let root_x = self.nodes[0].mario_x();
        let (mut best, mut furthest, mut least_bad) = (None::<usize>, None::<usize>, 0usize);
        for i in (1..n).filter(|&i| self.nodes[i].world.is_some()) {
            let node = &self.nodes[i];
            if least_bad == 0 || node.remaining < self.nodes[least_bad].remaining {
                least_bad = i;
            }
            if !(clean[i] && open_way[i]) {
                continue;
            }
            if best.is_none_or(|b| node.remaining < self.nodes[b].remaining) {
                best = Some(i);
            }
            if furthest.is_none_or(|f| node.mario_x() > self.nodes[f].mario_x()) {
                furthest = Some(i);
            }
        }
        let pick = match (best, furthest) {
            (Some(b), Some(f)) => {
                let (bx, fx) = (self.nodes[b].mario_x(), self.nodes[f].mario_x());
                if bx - root_x < horizon && fx > bx + 20.0 {
                    f
                } else {
                    b
                }
            }
            _ => least_bad,
        };
        pick as u32
    }

    /// Mario's position (x, feet y) after each move from the root to the target node.
    pub fn plan(&self, horizon: f32) -> Vec<(f32, f32)> {
        let mut path = Vec::new();
        let mut i = self.target(horizon);
        while i != 0 {
            let n = &self.nodes[i as usize];
            let m = n
                .world
                .as_ref()
                .expect("nodes on a path are simulated")
                .mario();
            path.push((m.x, m.y));
            i = n.parent;
        }
        path.reverse();
        path
    }

    /// Commit to the first move of the plan: the subtree under it becomes the tree. When
    /// there is no plan yet, run right. Returns the move.
    pub fn advance(&mut self, horizon: f32) -> Buttons {
        let mut i = self.target(horizon);
        if i == 0 {
            let mut world = self.root().clone();
            let b = Buttons::RIGHT | Buttons::SPEED;
            for _ in 0..HOLD {
                world.step(b);
            }
            *self = Tree::new(world);
            return b;
        }
        while self.nodes[i as usize].parent != 0 {
            i = self.nodes[i as usize].parent;
        }
        let b = self.nodes[i as usize].buttons;
        self.reroot(i as usize);
        b
    }

    /// Keep only the subtree of node `r` (a child of the root), renumbered in order.
    fn reroot(&mut self, r: usize) {
        let old = std::mem::take(&mut self.nodes);
        let mut new_index = vec![NO_PARENT; old.len()];
        self.open.clear();
        self.seen.clear();
        for (i, mut n) in old.into_iter().enumerate() {
            let keep =
                i == r || (n.parent != NO_PARENT && new_index[n.parent as usize] != NO_PARENT);
            if !keep {
                continue;
            }
            let j = self.nodes.len() as u32;
            new_index[i] = j;
            n.parent = if i == r {
                NO_PARENT
            } else {
                new_index[n.parent as usize]
            };
            if i == r {
                n.open = false;
            }
            self.nodes.push(n);
        }
        self.best = 0;
        for j in 0..self.nodes.len() {
            let n = &self.nodes[j];
            if n.open {
                self.open.push(Open {
                    rank: n.rank(),
                    node: j as u32,
                });
            }
            if n.expanded {
                let key = self.cell(j);
                self.seen.insert(key);
                self.note(j);
            }
        }
        if !self.nodes[0].expanded {
            self.expand(0);
        }
    }

    /// Accept a simulated node: remember its state, rank it, make its children.
    fn take(&mut self, i: usize) {
        let key = self.cell(i);
        self.seen.insert(key);
        self.note(i);
        self.expand(i);
    }

    fn note(&mut self, i: usize) {
        let n = &self.nodes[i];
        if n.remaining < self.nodes[self.best as usize].remaining {
            self.best = i as u32;
        }
    }

    fn expand(&mut self, i: usize) {
        self.nodes[i].expanded = true;
        let n = &self.nodes[i];
        let world = n.world.as_ref().expect("an expanded node is simulated");
        if world.is_over() || doomed(world) {
            return;
        }
        let parent_jumps = n.parent != NO_PARENT
            && can_jump(
                self.nodes[n.parent as usize]
                    .world
                    .as_ref()
                    .expect("simulated"),
            );
        moves(parent_jumps || can_jump(world), &mut self.scratch);
        let (x, xa, ticks, penalty) = (world.mario().x, world.mario().xa, n.ticks, n.penalty);
        self.nodes[i].children = self.scratch.len() as u8;
        for k in 0..self.scratch.len() {
            let b = self.scratch[k];
            let (gx, gxa) = guess(x, xa, b, HOLD);
            let j = self.nodes.len();
            self.nodes.push(Node {
                parent: i as u32,
                buttons: b,
                world: None,
                ticks: ticks + HOLD,
                remaining: remaining_ticks(self.goal, gx, gxa) + penalty,
                penalty,
                expanded: false,
                children: 0,
                open: false,
                revisit: false,
            });
            self.push(j);
        }
    }

    fn push(&mut self, i: usize) {
        let n = &mut self.nodes[i];
        n.open = true;
        self.open.push(Open {
            rank: n.rank(),
            node: i as u32,
        });
    }

    /// Play the node's move from its parent's world and score where it led.
    fn simulate(&mut self, i: usize) {
        let parent = self.nodes[i].parent as usize;
        let mut world = self.nodes[parent]
            .world
            .clone()
            .expect("a parent is simulated");
        let before = world.mario().mode();
        let b = self.nodes[i].buttons;
        for _ in 0..HOLD {
            world.step(b);
        }
        let root_ticks = self.nodes[0].ticks;
        let n = &mut self.nodes[i];
        let damage = damage(before, &world) + if doomed(&world) { 5.0 } else { 0.0 };
        if damage > 0.0 {
            n.penalty += damage * (DAMAGE_PENALTY - LATER_CREDIT * (n.ticks - root_ticks) as f64);
        }
        let m = world.mario();
        n.remaining = if world.status() == Status::Won {
            -WIN_BONUS
        } else {
            remaining_ticks(self.goal, m.x, m.xa)
        } + n.penalty;
        n.world = Some(world);
    }

    fn cell(&self, i: usize) -> (i32, i32, u32) {
        let n = &self.nodes[i];
        let m = n.world.as_ref().expect("simulated").mario();
        (
            (m.x / 4.0).floor() as i32,
            (m.y / 4.0).floor() as i32,
            n.ticks / 4,
        )
    }
}

/// Whether Mario has fallen below the map, where nothing can catch him: he is as good as
/// dead in the pit, a few ticks before the engine says so.
fn doomed(world: &World) -> bool {
    world.status() == Status::Running
        && world.mario().y > (world.level().height() as i32 * CELL) as f32
}

/// The 2009 winner's damage units: a power lost 1, death by a creature 2, by a pit 5.
fn damage(before: Mode, world: &World) -> f64 {
    let after = world.mario().mode();
    let mut d = if after.code() < before.code() {
        1.0
    } else {
        0.0
    };
    match world.mario().death_cause {
        Some(DeathCause::Pit) => d += 5.0,
        Some(DeathCause::TimeOut) | None => {}
        Some(_) => d += 2.0,
    }
    d
}
