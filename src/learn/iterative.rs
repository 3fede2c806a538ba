//! The iterative n → n+1 schedule, the paper's future work as the authors later built it
//! (DRRL, agent-facts §2): one table per number of components; a state's value is the sum
//! of the frozen lower tables' and the current one's, and only the current one learns.
//! The learner moves up one component when its greedy choices have settled.

/// How the components of a PCA space are brought in.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Schedule {
    /// All k from the first episode (the paper's experiment).
    #[default]
    Fixed,
    /// One component first, one more at each switch, up to k.
    Iterative,
}

impl Schedule {
    pub const ALL: [Schedule; 2] = [Schedule::Fixed, Schedule::Iterative];

    /// The name in configurations and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Schedule::Fixed => "fixed",
            Schedule::Iterative => "iterative",
        }
    }

    pub fn parse(s: &str) -> Option<Schedule> {
        Schedule::ALL.into_iter().find(|m| m.name() == s)
    }
}

use super::qtable::{QTable, QTableData};

/// The switch rule of agent-facts §2 (Curran's `is_converged`, called once an episode):
/// an episode counts towards a switch when, after more than 50·d episodes in the current
/// d components, either more than 90 % of its updates left the greedy action of the
/// updated state unchanged or more than 250 episodes have passed in d; five such episodes
/// in a row and the learner moves up to d + 1.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SwitchRule {
    /// Updates this episode, and those that left the greedy action as it was.
    updates: u64,
    unchanged: u64,
    /// Episodes played in the current number of components.
    in_dim: u32,
    /// Episodes in a row that met the condition.
    streak: u32,
}

/// The rule's thresholds.
const SETTLED: f64 = 0.90;
const PATIENCE: u32 = 250;
const PER_DIM: u32 = 50;
const IN_A_ROW: u32 = 5;

impl SwitchRule {
    /// One update: whether the updated state's greedy action stayed the same.
    #[inline]
    pub fn count(&mut self, unchanged: bool) {
        self.updates += 1;
        self.unchanged += unchanged as u64;
    }

    /// An episode ended in `dim` components: whether to move up one now.
    pub fn end_episode(&mut self, dim: usize) -> bool {
        self.in_dim += 1;
        let settled = self.updates > 0 && self.unchanged as f64 / self.updates as f64 > SETTLED;
        (self.updates, self.unchanged) = (0, 0);
        if (settled || self.in_dim > PATIENCE) && self.in_dim > PER_DIM * dim as u32 {
            self.streak += 1;
        } else {
            self.streak = 0;
        }
        if self.streak == IN_A_ROW {
            *self = SwitchRule::default();
            return true;
        }
        false
    }
}

/// How far an iterative learner has come: the tables of the components it has left
/// behind (frozen), the rule's counters, and where each switch happened.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Stages {
    /// Tables of 1, 2, … components, frozen; the learner's own table has one more.
    pub frozen: Vec<QTable>,
    pub rule: SwitchRule,
    /// The number of episodes trained when each switch happened: the learner moved to
    /// i + 2 components after `switches[i]` episodes.
    pub switches: Vec<u32>,
}

impl Stages {
    /// Components the learner's current table is in.
    pub fn dim(&self) -> usize {
        self.frozen.len() + 1
    }

    pub fn to_data(&self) -> StagesData {
        StagesData {
            frozen: self.frozen.iter().map(QTable::to_data).collect(),
            rule: self.rule.clone(),
            switches: self.switches.clone(),
        }
    }

    /// Rebuild from saved data; `None` if a table is inconsistent.
    pub fn from_data(data: StagesData) -> Option<Stages> {
        Some(Stages {
            frozen: data
                .frozen
                .into_iter()
                .map(QTable::from_data)
                .collect::<Option<_>>()?,
            rule: data.rule,
            switches: data.switches,
        })
    }
}

/// [`Stages`] as saved.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct StagesData {
    pub frozen: Vec<QTableData>,
    pub rule: SwitchRule,
    pub switches: Vec<u32>,
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Play episodes of `updates` updates each, `unchanged` of them leaving the greedy
    /// action as it was; the episode (from 1) each switch happens after.
    fn switches(dims: usize, episodes: u32, unchanged: impl Fn(u32) -> u64) -> Vec<u32> {
        let (mut rule, mut dim, mut out) = (SwitchRule::default(), 1, Vec::new());
        for e in 1..=episodes {
            let same = unchanged(e);
            for i in 0..100 {
                rule.count(i < same);
            }
            if dim < dims && rule.end_episode(dim) {
                out.push(e);
                dim += 1;
            }
        }
        out
    }

    #[test]
    fn settled_choices_switch_five_episodes_after_fifty_per_component() {
        // Always settled: in d components, episodes 50·d + 1 … 50·d + 5 count, so the
        // switches come after 55, then 55 + 105, then 160 + 155 episodes.
        assert_eq!(switches(4, 2000, |_| 100), vec![55, 160, 315]);
        // 90 % unchanged is not more than 90 %: only the patience of 250 episodes counts.
        assert_eq!(switches(3, 2000, |_| 90), vec![255, 510]);
        assert_eq!(switches(2, 2000, |_| 91), vec![55]);
    }

    #[test]
    fn an_unsettled_episode_restarts_the_count_of_five() {
        // Settled but for episodes 53 and 58: the five in a row are 59 … 63.
        let got = switches(2, 400, |e| if e == 53 || e == 58 { 10 } else { 100 });
        assert_eq!(got, vec![63]);
        // Beyond 50·k components it is the patience that decides: 7 components need more
        // than 350 episodes, whatever the choices do.
        let mut rule = SwitchRule::default();
        let at = (1..=1000).find(|_| {
            rule.count(true);
            rule.end_episode(7)
        });
        assert_eq!(at, Some(355));
    }

    #[test]
    fn schedule_names_are_those_of_the_configuration() {
        for s in Schedule::ALL {
            assert_eq!(
                serde_json::to_string(&s).unwrap(),
                format!("\"{}\"", s.name())
            );
            assert_eq!(Schedule::parse(s.name()), Some(s));
        }
        assert_eq!(Schedule::parse("n+1"), None);
    }

    #[test]
    fn an_episode_without_updates_is_not_settled() {
        let mut rule = SwitchRule::default();
        let at = (1..=400).find(|_| rule.end_episode(1));
        assert_eq!(at, Some(255));
    }
}
