//! A learning agent: its state space (the full 9-variable state, or a k-dimensional PCA
//! projection discretized), its Q(λ) learner and exploration stream, and what it has
//! learned so far. A saved agent holds everything needed to act and to go on training.

use std::path::Path;

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rustc_hash::FxHashMap;

use super::actions::N_ACTIONS;
use super::discretize::{Discretization, Encoder};
use super::env::{EpisodeConfig, Step};
use super::features::{Features, N_FEATURES};
use super::pca::Pca;
use super::qlambda::{Choice, MAX_TILINGS, QLambda, QLambdaParams, Tiles, choose};
use super::qtable::{QTable, QTableData, Row};
use crate::files::{self, FileError, Kind};

const KIND: Kind = Kind {
    tag: *b"AGNT",
    // 2: the reward's reading; 3: the episode stream; 4: action values in f64 (and all
    // three: two lines of work numbered 2 and 3 differently).
    version: 4,
    name: "saved agent",
};

/// The state an agent learns in.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum Space {
    /// The 9 raw features.
    Full,
    /// The first `k` principal components of `pca`, binned over `ranges` (each
    /// component's extent over the demonstrations).
    Pca {
        k: usize,
        pca: Box<Pca>,
        ranges: Vec<(f64, f64)>,
        discretization: Discretization,
    },
}

impl Space {
    /// A PCA space of `k` components, binned over the range `samples` span in it.
    pub fn pca(pca: Pca, k: usize, samples: &[[f64; N_FEATURES]], disc: Discretization) -> Space {
        let k = k.clamp(1, N_FEATURES);
        let ranges = pca.ranges(samples, k);
        Space::Pca {
            k,
            pca: Box::new(pca),
            ranges,
            discretization: disc,
        }
    }

    /// `"full"` or the number of components.
    pub fn label(&self) -> String {
        match self {
            Space::Full => "full".into(),
            Space::Pca { k, .. } => k.to_string(),
        }
    }

    fn encoder(&self) -> Encoder {
        match self {
            Space::Full => Encoder::Full,
            Space::Pca {
                k,
                pca,
                ranges,
                discretization,
            } => Encoder::projected(&pca.linear(*k), ranges, *discretization),
        }
    }
}

/// How one episode went.
#[derive(Copy, Clone, Debug, Default, PartialEq)]
pub struct EpisodeOutcome {
    pub reward: f64,
    pub win: bool,
    /// Furthest x reached, pixels.
    pub distance: f32,
    pub kills: u32,
    pub coins: u32,
    pub ticks: u32,
    /// Distinct states (or tiles) in the table afterwards.
    pub states: u32,
}

/// What the agent makes of a moment: its state, the values there, what it would do.
#[derive(Clone, Debug, PartialEq)]
pub struct Thought {
    /// The projected coordinates (empty for the full state).
    pub projected: Vec<f64>,
    /// The discrete cell (of the first tiling).
    pub cell: Vec<u32>,
    pub values: Row,
    /// Whether every tile of this state was seen in training.
    pub visited: bool,
    pub greedy: usize,
}

/// A learning agent.
#[derive(Clone, Debug)]
pub struct Agent {
    pub space: Space,
    /// The episodes it learns on.
    pub episode: EpisodeConfig,
    pub learner: QLambda,
    /// The seed its streams came from.
    pub seed: u64,
    /// Reward of every episode trained, in order.
    pub curve: Vec<f32>,
    pub wins: u32,
    /// The stream its training episodes (levels, starting modes) are drawn from, where
    /// the next episode starts; saved, so that training resumed goes on exactly.
    pub(crate) episode_stream: ChaCha8Rng,
    encoder: Encoder,
    rng: ChaCha8Rng,
    /// The last state looked up: features often stay the same from one tick to the next.
    last: Option<(Features, Tiles)>,
    /// The tiles of every feature vector met so far in a projected space, so that the
    /// projection and binning run once per distinct vector rather than once per tick.
    /// Rows are never removed from the table, so an entry stays true.
    projected: FxHashMap<u64, Tiles>,
}

/// Most feature vectors [`Agent`] keeps the tiles of (about 5 MB).
const PROJECTED_CACHE: usize = 1 << 16;

/// A saved agent, as it is written.
#[derive(serde::Serialize, serde::Deserialize)]
struct AgentFile {
    space: Space,
    episode: EpisodeConfig,
    params: QLambdaParams,
    table: QTableData,
    seed: u64,
    curve: Vec<f32>,
    wins: u32,
    rng: ChaCha8Rng,
    episode_stream: ChaCha8Rng,
}

impl Agent {
    pub fn new(space: Space, params: QLambdaParams, episode: EpisodeConfig, seed: u64) -> Agent {
        Agent {
            encoder: space.encoder(),
            space,
            episode,
            learner: QLambda::new(params, QTable::new()),
            seed,
            curve: Vec::new(),
            wins: 0,
            episode_stream: ChaCha8Rng::seed_from_u64(seed.wrapping_mul(0x9e37_79b9_7f4a_7c15)),
            rng: ChaCha8Rng::seed_from_u64(seed ^ 0x5eed_a9e7),
            last: None,
            projected: FxHashMap::default(),
        }
    }

    pub fn episodes(&self) -> usize {
        self.curve.len()
    }

    /// Mean reward of the last `n` episodes trained.
    pub fn recent_mean(&self, n: usize) -> f64 {
        let tail = &self.curve[self.curve.len().saturating_sub(n)..];
        if tail.is_empty() {
            0.0
        } else {
            tail.iter().map(|&r| r as f64).sum::<f64>() / tail.len() as f64
        }
    }

    /// The state of `f`, creating rows for tiles seen for the first time.
    #[inline]
    fn visit(&mut self, f: &Features) -> Tiles {
        if let Some((last, tiles)) = self.last
            && last == *f
        {
            return self.revisit(tiles);
        }
        let tiles = if matches!(self.encoder, Encoder::Projected(_)) {
            match self.projected.get(&f.key()) {
                Some(&tiles) => self.revisit(tiles),
                None => {
                    let tiles = self.visit_keys(f);
                    // Bounded, so that a long run's memory stays flat: emptied when full
                    // (its capacity kept). Only speed depends on it: a vector looked up
                    // again visits the same rows.
                    if self.projected.len() >= PROJECTED_CACHE {
                        self.projected.clear();
                    }
                    self.projected.insert(f.key(), tiles);
                    tiles
                }
            }
        } else {
            self.visit_keys(f)
        };
        self.last = Some((*f, tiles));
        tiles
    }

    /// Count another visit of tiles already in the table.
    #[inline(always)]
    fn revisit(&mut self, tiles: Tiles) -> Tiles {
        for &row in tiles.rows() {
            self.learner.table.revisit(row);
        }
        tiles
    }

    /// Look up (and count a visit of) each tile of `f`.
    fn visit_keys(&mut self, f: &Features) -> Tiles {
        let mut keys = [0u64; MAX_TILINGS];
        let n = self.encoder.keys(f, &mut keys);
        let mut rows = [0u32; MAX_TILINGS];
        for (r, &k) in rows.iter_mut().zip(&keys[..n]) {
            *r = self.learner.table.visit(k);
        }
        Tiles::from_rows(&rows[..n])
    }

    /// The action values of `f` without learning: tiles never seen count as zero.
    pub fn values(&self, f: &Features) -> (Row, bool) {
        let mut keys = [0u64; MAX_TILINGS];
        let n = self.encoder.keys(f, &mut keys);
        let mut q = [0.0f64; N_ACTIONS];
        let mut visited = true;
        for k in &keys[..n] {
            match self.learner.table.find(*k) {
                Some(row) => {
                    for (v, w) in q.iter_mut().zip(self.learner.table.row(row)) {
                        *v += w;
                    }
                }
                None => visited = false,
            }
        }
        (q, visited)
    }

    /// The greedy action for `f` (ties broken by the agent's stream).
    pub fn greedy(&mut self, f: &Features) -> usize {
        let (q, _) = self.values(f);
        choose(&q, 0.0, &mut self.rng).action
    }

    /// Everything the agent makes of `f`, for display.
    pub fn think(&self, f: &Features) -> Thought {
        let (values, visited) = self.values(f);
        let best = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let greedy = values.iter().position(|&v| v == best).unwrap_or(0);
        let projected = match &self.space {
            Space::Full => Vec::new(),
            Space::Pca { k, pca, .. } => {
                let mut y = vec![0.0; *k];
                pca.linear(*k).apply(f, &mut y);
                y
            }
        };
        Thought {
            projected,
            cell: self.encoder.cell(f),
            values,
            visited,
            greedy,
        }
    }

    /// Play one episode in `env` from its next reset, learning on every tick when `learn`
    /// (ε-greedy), else greedily and without changing anything it knows.
    pub fn run_episode(&mut self, env: &mut super::env::Env, learn: bool) -> EpisodeOutcome {
        let (f, _) = env.reset(None);
        let last = if learn {
            self.learn_episode(env, f)
        } else {
            let mut f = f;
            loop {
                let a = self.greedy(&f);
                let step = env.step(a);
                if step.done() {
                    break step;
                }
                f = step.features;
            }
        };
        let info = last.info;
        let outcome = EpisodeOutcome {
            reward: info.total_reward,
            win: info.won,
            distance: info.distance,
            kills: info.kills,
            coins: info.coins,
            ticks: info.ticks,
            states: self.learner.table.len() as u32,
        };
        if learn {
            self.curve.push(outcome.reward as f32);
            self.wins += outcome.win as u32;
        }
        outcome
    }

    fn learn_episode(&mut self, env: &mut super::env::Env, f: Features) -> Step {
        let epsilon = self.learner.params.epsilon;
        let mut s = self.visit(&f);
        let mut a = choose(&self.learner.values(&s), epsilon, &mut self.rng).action;
        loop {
            let step = env.step(a);
            if step.done() {
                self.learner.update(&s, a, step.reward, None);
                self.learner.end_episode();
                return step;
            }
            let next = self.visit(&step.features);
            let choice: Choice = choose(&self.learner.values(&next), epsilon, &mut self.rng);
            self.learner.update(&s, a, step.reward, Some(choice));
            s = next;
            a = choice.action;
        }
    }

    pub fn save(&self, path: &Path) -> Result<(), FileError> {
        let file = AgentFile {
            space: self.space.clone(),
            episode: self.episode.clone(),
            params: self.learner.params,
            table: self.learner.table.to_data(),
            seed: self.seed,
            curve: self.curve.clone(),
            wins: self.wins,
            rng: self.rng.clone(),
            episode_stream: self.episode_stream.clone(),
        };
        files::save(path, KIND, &file)
    }

    pub fn load(path: &Path) -> Result<Agent, FileError> {
        let (_, file): (_, AgentFile) = files::load(path, KIND)?;
        let corrupted = |detail: &str| FileError::Corrupted {
            path: path.to_path_buf(),
            detail: detail.into(),
        };
        let table =
            QTable::from_data(file.table).ok_or_else(|| corrupted("its table is inconsistent"))?;
        if let Some((name, message)) = file.params.problems().into_iter().next() {
            return Err(corrupted(&format!("its learner's {name} {message}")));
        }
        if let Space::Pca {
            k,
            ranges,
            discretization,
            ..
        } = &file.space
            && (!(1..=N_FEATURES).contains(k)
                || ranges.len() != *k
                || discretization.problem().is_some())
        {
            return Err(corrupted("its state space is inconsistent"));
        }
        Ok(Agent {
            encoder: file.space.encoder(),
            space: file.space,
            episode: file.episode,
            learner: QLambda::new(file.params, table),
            seed: file.seed,
            curve: file.curve,
            wins: file.wins,
            rng: file.rng,
            episode_stream: file.episode_stream,
            last: None,
            projected: FxHashMap::default(),
        })
    }
}
