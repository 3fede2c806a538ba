//! The reward: a weight per event, the paper's by default. The paper's is the benchmark's
//! own intermediate reward (`appendBonusPoints` in the original's Mario sprite), paid for
//! the events that call it.

use crate::engine::TickEvents;

/// Which events earn the `stomp` weight.
#[derive(Copy, Clone, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Reading {
    /// The benchmark's: every stomp (a creature killed or only unwinged, a shell stopped,
    /// set off or picked up, a bullet bill); nothing for a kill by fireball, shell or
    /// bumped block, nothing for a kick.
    #[default]
    Original,
    /// An older reading of the paper: every creature killed by any means (stomp,
    /// fireball, shell, bumped block); nothing for taking wings or landing on a shell.
    Kills,
}

impl Reading {
    pub fn name(self) -> &'static str {
        match self {
            Reading::Original => "original",
            Reading::Kills => "kills",
        }
    }

    pub fn parse(s: &str) -> Option<Reading> {
        [Reading::Original, Reading::Kills]
            .into_iter()
            .find(|r| r.name() == s)
    }
}

/// Points per event. The defaults are the paper's (the benchmark's intermediate reward):
/// stomp 10, mushroom 58, fire flower 64, coin 16, hidden block 24, level finished 1024,
/// hurt −42, death −512 (pit, creature and time-out alike).
#[derive(Copy, Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RewardWeights {
    /// What `stomp` pays for.
    pub reading: Reading,
    /// Per stomp, or per kill of any kind under [`Reading::Kills`].
    pub stomp: f64,
    /// Per mushroom eaten (also when already large, which adds a coin).
    pub mushroom: f64,
    /// Per fire flower eaten (also when already fire, which adds a coin).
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
            reading: Reading::Original,
            stomp: 10.0,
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
    /// The paper's weights under another reading.
    pub fn with_reading(reading: Reading) -> RewardWeights {
        RewardWeights {
            reading,
            ..RewardWeights::default()
        }
    }

    /// The reward for one tick's events.
    pub fn reward(&self, e: &TickEvents) -> f64 {
        let stomps = match self.reading {
            Reading::Original => e.stomps as u32,
            Reading::Kills => e.kills(),
        };
        self.stomp * stomps as f64
            + self.mushroom * e.mushrooms as f64
            + self.flower * e.flowers as f64
            + self.coin * e.coins as f64
            + self.hidden_block * e.hidden_blocks as f64
            + self.hurt * e.hurts as f64
            + self.one_up * e.one_ups as f64
            + if e.win { self.win } else { 0.0 }
            + if e.death.is_some() { self.death } else { 0.0 }
    }

    /// The weights' names and values, for display and checks.
    pub fn entries(&self) -> [(&'static str, f64); 9] {
        [
            ("stomp", self.stomp),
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
        // Three stomps (two kills and a landing on a shell), a kill by fire, two by a
        // shell and one by a bumped block.
        let e = TickEvents {
            stomps: 3,
            stomp_kills: 2,
            fire_kills: 1,
            shell_kills: 2,
            bump_kills: 1,
            coins: 3,
            mushrooms: 1,
            ..TickEvents::default()
        };
        assert_eq!(w.reward(&e), 3.0 * 10.0 + 3.0 * 16.0 + 58.0);
        let kills = RewardWeights::with_reading(Reading::Kills);
        assert_eq!(kills.reward(&e), 6.0 * 10.0 + 3.0 * 16.0 + 58.0);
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
            stomps: 2,
            ..TickEvents::default()
        };
        assert_eq!(w.reward(&e), 1024.0 + 64.0 + 24.0 + 20.0);
        assert_eq!(
            kills.reward(&e),
            1024.0 + 64.0 + 24.0,
            "stomps that kill nothing pay nothing under the kills reading"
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

    #[test]
    fn readings_parse_from_their_names() {
        for r in [Reading::Original, Reading::Kills] {
            assert_eq!(Reading::parse(r.name()), Some(r));
        }
        assert_eq!(Reading::parse("stomps"), None);
    }
}
