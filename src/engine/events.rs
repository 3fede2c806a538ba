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
    /// The original's `Mario.stomp` calls that counted (Mario alive): landing on a
    /// creature (killing it or only taking its wings), a shell (stopping, setting off or
    /// picking it up) or a bullet bill. A kick is not a stomp.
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
}

/// Totals since the episode began, as the original engine counts them.
#[derive(Copy, Clone, Debug, Default, PartialEq, Eq, Hash)]
pub struct Totals {
    /// All kills; like the original, this also counts a carried shell lost in a collision.
    pub kills: u32,
    pub kills_by_stomp: u32,
    pub kills_by_fire: u32,
    pub kills_by_shell: u32,
    /// `Mario.stomp` calls, as [`TickEvents::stomps`].
    pub stomps: u32,
    pub coins: u32,
    pub mushrooms: u32,
    pub flowers: u32,
    pub one_ups: u32,
    pub hidden_blocks: u32,
    pub hurts: u32,
}
