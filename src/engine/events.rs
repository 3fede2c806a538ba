//! What happened during a tick, so that a reward can be computed from it, and the
//! running totals the original engine keeps.

/// How Mario died.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum DeathCause {
    /// Hit by a creature (or a harmful mushroom) while small.
    Enemy,
    /// Fell below the map.
    Pit,
    /// The time limit ran out.
    TimeOut,
}

impl DeathCause {
    pub fn name(self) -> &'static str {
        match self {
            DeathCause::Enemy => "enemy",
            DeathCause::Pit => "pit",
            DeathCause::TimeOut => "time-out",
        }
    }
}

/// Everything one tick did. Counts are per tick.
#[derive(Copy, Clone, Debug, Default, PartialEq, Eq, Hash)]
pub struct TickEvents {
    /// Creatures killed by jumping on them (a koopa turns into a shell).
    pub stomp_kills: u8,
    /// Creatures killed by a fireball.
    pub fire_kills: u8,
    /// Creatures killed by a moving or carried shell.
    pub shell_kills: u8,
    /// Creatures flipped by bumping the block under them (the original counts none of these).
    pub bump_kills: u8,
    /// Stomps that only took a creature's wings.
    pub wing_removals: u8,
    /// Stomps on a shell (stopping, kicking or picking it up).
    pub shell_stomps: u8,
    /// Every stomp Mario made alive (on a creature, its wings, a shell or a bullet bill):
    /// the original's `Mario.stomp` calls that earn the stomp bonus. A dead Mario's
    /// landing on a creature still kills it, but is not a stomp.
    pub stomps: u8,
    pub coins: u8,
    pub mushrooms: u8,
    pub flowers: u8,
    pub one_ups: u8,
    pub hidden_blocks: u8,
    pub bricks_broken: u8,
    pub fireballs_thrown: u8,
    /// Times Mario was hurt (a hit while small is a hurt and a death).
    pub hurts: u8,
    pub death: Option<DeathCause>,
    pub win: bool,
}

impl TickEvents {
    /// Creature kills by any means.
    pub fn kills(&self) -> u32 {
        self.stomp_kills as u32
            + self.fire_kills as u32
            + self.shell_kills as u32
            + self.bump_kills as u32
    }

    /// The original engine's intermediate reward for this tick (`appendBonusPoints`):
    /// +10 per stomp of any kind, −42 per hurt, +1024 win, −512 death, +64 flower,
    /// +58 mushroom, +16 coin, +24 hidden block.
    pub fn original_reward(&self) -> i32 {
        10 * self.stomps as i32 - 42 * self.hurts as i32
            + 64 * self.flowers as i32
            + 58 * self.mushrooms as i32
            + 16 * self.coins as i32
            + 24 * self.hidden_blocks as i32
            + if self.win { 1024 } else { 0 }
            - if self.death.is_some() { 512 } else { 0 }
    }
}

/// Totals since the episode began, as the original engine counts them.
#[derive(Copy, Clone, Debug, Default, PartialEq, Eq, Hash)]
pub struct Totals {
    /// All kills; like the original, this also counts a carried shell lost in a collision.
    pub kills: u32,
    pub kills_by_stomp: u32,
    pub kills_by_fire: u32,
    pub kills_by_shell: u32,
    pub coins: u32,
    pub mushrooms: u32,
    pub flowers: u32,
    pub one_ups: u32,
    pub hidden_blocks: u32,
    pub hurts: u32,
}
