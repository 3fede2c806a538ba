//! What the Train screen shows of a session, gathered from its reports: for each agent
//! its rewards, wins, table size and, under the iterative schedule, its components and
//! where it switched to more; for each state space the mean learning curve over its
//! trials, window by window, with the standard error.

use crate::experiment::live::Report;
use crate::experiment::summary::mean_and_stderr;
use crate::experiment::{Job, Space};

/// One agent's record so far.
#[derive(Clone, Debug)]
pub struct AgentStats {
    pub job: Job,
    /// Episodes played.
    pub played: usize,
    /// Rewards of the latest episodes, in order: at least the last [`RECENT`], at most
    /// twice as many, so that a long session's memory stays flat.
    recent: Vec<f32>,
    pub wins: u32,
    /// Distinct states (or tiles) in its table.
    pub states: u32,
    /// Components its latest episode was learned in (0 before the first).
    pub dims: u8,
    /// Episodes it had played when it moved up to more components, in order (the
    /// iterative schedule's switches, as its saved stages list them).
    pub switches: Vec<u32>,
    /// Why it could not start.
    pub failed: Option<String>,
    /// Mean reward of each finished window of episodes.
    windows: Vec<f64>,
    window_sum: f64,
}

/// How many of the latest rewards an agent's stats keep (the screen shows at most 100).
pub const RECENT: usize = 256;

impl AgentStats {
    /// Rewards of the last `n` episodes (at most [`RECENT`]), in order.
    pub fn recent(&self, n: usize) -> &[f32] {
        &self.recent[self.recent.len().saturating_sub(n.min(RECENT))..]
    }

    /// Mean reward of the last `n` (at most [`RECENT`]) episodes (0 before the first).
    pub fn recent_mean(&self, n: usize) -> f64 {
        let tail = self.recent(n);
        if tail.is_empty() {
            return 0.0;
        }
        tail.iter().map(|&r| f64::from(r)).sum::<f64>() / tail.len() as f64
    }
}

/// A point of a learning curve: the mean over trials of each trial's mean reward over a
/// window of episodes, and its standard error over trials (0 for one trial).
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct CurvePoint {
    /// Episodes played by the end of the window.
    pub episode: u32,
    pub mean: f64,
    pub stderr: f64,
}

#[derive(Clone, Debug)]
pub struct RunStats {
    pub agents: Vec<AgentStats>,
    /// Episodes each agent is to train.
    pub episodes: u32,
    /// Episodes per point of the curves.
    pub window: u32,
}

impl RunStats {
    pub fn new(jobs: &[Job], episodes: u32) -> RunStats {
        RunStats {
            agents: jobs
                .iter()
                .map(|&job| AgentStats {
                    job,
                    played: 0,
                    recent: Vec::new(),
                    wins: 0,
                    states: 0,
                    dims: 0,
                    switches: Vec::new(),
                    failed: None,
                    windows: Vec::new(),
                    window_sum: 0.0,
                })
                .collect(),
            episodes,
            window: window_for(episodes),
        }
    }

    pub fn record(&mut self, report: &Report) {
        match report {
            Report::Episode(p) => {
                let window = self.window as usize;
                let a = &mut self.agents[p.job];
                if a.recent.len() == 2 * RECENT {
                    a.recent.drain(..RECENT);
                }
                a.recent.push(p.outcome.reward as f32);
                a.wins += u32::from(p.outcome.win);
                a.states = p.outcome.states;
                if a.dims != 0 && p.outcome.dims > a.dims {
                    a.switches.push(a.played as u32);
                }
                a.dims = p.outcome.dims;
                a.played += 1;
                a.window_sum += p.outcome.reward;
                if a.played.is_multiple_of(window) {
                    a.windows.push(a.window_sum / window as f64);
                    a.window_sum = 0.0;
                }
            }
            Report::Failed { job, error } => self.agents[*job].failed = Some(error.clone()),
        }
    }

    /// Episodes played, over all agents.
    pub fn done(&self) -> u64 {
        self.agents.iter().map(|a| a.played as u64).sum()
    }

    /// Episodes still to play, over the agents that could start.
    pub fn remaining(&self) -> u64 {
        self.agents
            .iter()
            .filter(|a| a.failed.is_none())
            .map(|a| u64::from(self.episodes).saturating_sub(a.played as u64))
            .sum()
    }

    /// The state spaces, in the order of the jobs.
    pub fn spaces(&self) -> Vec<Space> {
        let mut spaces: Vec<Space> = Vec::new();
        for a in &self.agents {
            if !spaces.contains(&a.job.space) {
                spaces.push(a.job.space);
            }
        }
        spaces
    }

    /// Where `space`'s trials switched to more components: the episodes, each once, in
    /// order.
    pub fn switches(&self, space: Space) -> Vec<u32> {
        let mut at: Vec<u32> = self
            .agents
            .iter()
            .filter(|a| a.job.space == space)
            .flat_map(|a| a.switches.iter().copied())
            .collect();
        at.sort_unstable();
        at.dedup();
        at
    }

    /// The learning curve of `space`: one point per window that at least one trial has
    /// finished, over the trials that have.
    pub fn curve(&self, space: Space) -> Vec<CurvePoint> {
        let trials: Vec<&[f64]> = self
            .agents
            .iter()
            .filter(|a| a.job.space == space)
            .map(|a| a.windows.as_slice())
            .collect();
        let longest = trials.iter().map(|w| w.len()).max().unwrap_or(0);
        (0..longest)
            .map(|w| {
                let values: Vec<f64> = trials.iter().filter_map(|t| t.get(w).copied()).collect();
                let (mean, stderr) = mean_and_stderr(&values);
                CurvePoint {
                    episode: (w as u32 + 1) * self.window,
                    mean,
                    stderr,
                }
            })
            .collect()
    }
}

/// About 50 points per curve, each of 10 to 100 episodes (100 for the paper's 5000).
fn window_for(episodes: u32) -> u32 {
    (episodes / 50).clamp(10, 100).min(episodes.max(1))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiment::live::Progress;
    use crate::learn::agent::EpisodeOutcome;

    fn episode(job: usize, episode: u32, reward: f64) -> Report {
        in_dims(job, episode, reward, 9)
    }

    fn job(space: Space, trial: u32) -> Job {
        Job {
            space,
            trial,
            seed: 0,
        }
    }

    fn in_dims(job: usize, episode: u32, reward: f64, dims: u8) -> Report {
        Report::Episode(Progress {
            job,
            episode,
            outcome: EpisodeOutcome {
                reward,
                win: reward > 100.0,
                states: 7,
                dims,
                ..EpisodeOutcome::default()
            },
        })
    }

    #[test]
    fn switches_are_the_episodes_played_before_the_components_went_up() {
        let jobs = [
            job(Space::Pca(3), 0),
            job(Space::Pca(3), 1),
            job(Space::Full, 0),
        ];
        let mut stats = RunStats::new(&jobs, 400);
        // Trial 0 learns episodes 0…54 in one component, 55…159 in two, then three;
        // trial 1 moves up after 255 episodes, then only once.
        for e in 0..400 {
            let t0 = 1 + u8::from(e >= 55) + u8::from(e >= 160);
            stats.record(&in_dims(0, e, 0.0, t0));
            stats.record(&in_dims(1, e, 0.0, 1 + u8::from(e >= 255)));
            stats.record(&episode(2, e, 0.0));
        }
        let a = &stats.agents;
        assert_eq!((a[0].switches.as_slice(), a[0].dims), (&[55, 160][..], 3));
        assert_eq!((a[1].switches.as_slice(), a[1].dims), (&[255][..], 2));
        assert!(a[2].switches.is_empty(), "the full state never switches");
        assert_eq!(stats.switches(Space::Pca(3)), [55, 160, 255]);
        assert!(stats.switches(Space::Full).is_empty());
    }

    #[test]
    fn curves_average_window_means_over_the_trials_that_have_them() {
        let jobs = [
            job(Space::Pca(2), 0),
            job(Space::Pca(2), 1),
            job(Space::Full, 0),
        ];
        let mut stats = RunStats::new(&jobs, 20);
        assert_eq!(stats.window, 10);
        for e in 0..20 {
            stats.record(&episode(0, e, 10.0));
            stats.record(&episode(2, e, 200.0));
        }
        for e in 0..10 {
            stats.record(&episode(1, e, 30.0));
        }
        let k2 = stats.curve(Space::Pca(2));
        assert_eq!(k2.len(), 2);
        assert_eq!((k2[0].episode, k2[0].mean, k2[0].stderr), (10, 20.0, 10.0));
        // Only trial 0 has finished the second window.
        assert_eq!((k2[1].episode, k2[1].mean, k2[1].stderr), (20, 10.0, 0.0));
        assert_eq!(stats.curve(Space::Full)[1].mean, 200.0);
        assert_eq!(stats.spaces(), [Space::Pca(2), Space::Full]);
        assert_eq!((stats.done(), stats.remaining()), (50, 10));
        assert_eq!(stats.agents[2].wins, 20);
        assert_eq!(stats.agents[1].recent_mean(100), 30.0);
    }

    #[test]
    fn a_long_session_keeps_only_the_latest_rewards() {
        let job = Job {
            space: Space::Full,
            trial: 0,
            seed: 0,
        };
        let mut stats = RunStats::new(&[job], 100_000);
        for e in 0..10_000 {
            stats.record(&episode(0, e, f64::from(e)));
        }
        let a = &stats.agents[0];
        assert_eq!((a.played, stats.done()), (10_000, 10_000));
        assert!(a.recent.len() <= 2 * RECENT);
        assert_eq!(a.recent(3), [9997.0, 9998.0, 9999.0]);
        assert_eq!(a.recent_mean(100), 9949.5);
        assert_eq!(
            stats.curve(Space::Full).len(),
            10_000 / stats.window as usize
        );
    }

    #[test]
    fn windows_are_10_to_100_episodes_and_never_longer_than_the_run() {
        assert_eq!(window_for(300), 10);
        assert_eq!(window_for(5000), 100);
        assert_eq!(window_for(100_000), 100);
        assert_eq!(window_for(4), 4);
    }
}
