//! The reward: a weight per event, the paper's weights by default.

use crate::engine::TickEvents;

/// Points per event. The defaults are the paper's (and the benchmark's intermediate
/// reward): kill 10, mushroom 58, fire flower 64, coin 16, hidden block 24, level
/// finished 1024, hurt −42, death −512 (pit, creature and time-out alike).
#[derive(Copy, Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RewardWeights {
    /// Per creature killed by any means (stomp, fireball, shell, bumped block).
    pub kill: f64,
    pub mushroom: f64,
    pub flower: f64,
    pub coin: f64,
    pub hidden_block: f64,
    /// Finishing the level.
    pub win: f64,
    /// Per hit taken (a hit that kills small Mario is a hurt and a death).
    pub hurt: f64,
    pub death: f64,
    /// A 1-up mushroom (not in the paper; levels of the text format can hold them).
    pub one_up: f64,
}

impl Default for RewardWeights {
    fn default() -> Self {
        RewardWeights {
            kill: 10.0,
            mushroom: 58.0,
            flower: 64.0,
            coin: 16.0,
            hidden_block: 24.0,
            win: 1024.0,
            hurt: -42.0,
            death: -512.0,
            one_up: 0.0,
        }
    }
}

impl RewardWeights {
    /// The reward for one tick's events.
    pub fn reward(&self, e: &TickEvents) -> f64 {
        self.kill * e.kills() as f64
            + self.mushroom * e.mushrooms as f64
            + self.flower * e.flowers as f64
            + self.coin * e.coins as f64
            + self.hidden_block * e.hidden_blocks as f64
            + self.hurt * e.hurts as f64
            + self.one_up * e.one_ups as f64
            + if e.win { self.win } else { 0.0 }
            + if e.death.is_some() { self.death } else { 0.0 }
    }

    /// Names and values, for display.
    pub fn entries(&self) -> [(&'static str, f64); 9] {
        [
            ("kill", self.kill),
            ("mushroom", self.mushroom),
            ("flower", self.flower),
            ("coin", self.coin),
            ("hidden_block", self.hidden_block),
            ("win", self.win),
            ("hurt", self.hurt),
            ("death", self.death),
            ("one_up", self.one_up),
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::DeathCause;

    #[test]
    fn the_reward_sums_weighted_events() {
        let w = RewardWeights::default();
        assert_eq!(w.reward(&TickEvents::default()), 0.0);
        let e = TickEvents {
            stomp_kills: 1,
            fire_kills: 1,
            shell_kills: 2,
            bump_kills: 1,
            coins: 3,
            mushrooms: 1,
            ..TickEvents::default()
        };
        assert_eq!(w.reward(&e), 5.0 * 10.0 + 3.0 * 16.0 + 58.0);
        // A creature's hit on small Mario: hurt and death.
        let e = TickEvents {
            hurts: 1,
            death: Some(DeathCause::Enemy),
            ..TickEvents::default()
        };
        assert_eq!(w.reward(&e), -554.0);
        let e = TickEvents {
            death: Some(DeathCause::TimeOut),
            ..TickEvents::default()
        };
        assert_eq!(w.reward(&e), -512.0, "a time-out is a death");
        let e = TickEvents {
            win: true,
            flowers: 1,
            hidden_blocks: 1,
            wing_removals: 2,
            ..TickEvents::default()
        };
        assert_eq!(
            w.reward(&e),
            1024.0 + 64.0 + 24.0,
            "taking wings is not a kill"
        );
        let custom = RewardWeights {
            coin: 1.0,
            ..RewardWeights::default()
        };
        assert_eq!(
            custom.reward(&TickEvents {
                coins: 5,
                ..TickEvents::default()
            }),
            5.0
        );
    }
}
