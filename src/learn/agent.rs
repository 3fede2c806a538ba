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
use super::iterative::{Schedule, Stages, StagesData};
use super::pca::Pca;
use super::qlambda::{Choice, MAX_TILINGS, QLambda, QLambdaParams, Tiles, choose};
use super::qtable::{QTable, QTableData, Row};
use crate::files::{self, FileError, Kind};

const KIND: Kind = Kind {
    tag: *b"AGNT",
    // 2: the reward's reading; 3: the episode stream; 4: action values in f64 (and all
    // three: two lines of work numbered 2 and 3 differently); 5: the iterative schedule.
    version: 5,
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

    /// The encoder of the space's first `dims` components (the full state has one).
    fn encoder(&self, dims: usize) -> Encoder {
        match self {
            Space::Full => Encoder::Full,
            Space::Pca {
                pca,
                ranges,
                discretization,
                ..
            } => {
                let dims = dims.min(ranges.len());
                Encoder::projected(&pca.linear(dims), &ranges[..dims], *discretization)
            }
        }
    }

    /// How many numbers a state of the space has.
    pub fn dims(&self) -> usize {
        match self {
            Space::Full => N_FEATURES,
            Space::Pca { k, .. } => *k,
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
    /// Components the episode was learned in: the space's k, or under the iterative
    /// schedule the current stage's (9 for the full state).
    pub dims: u8,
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
    /// Under the iterative schedule (`None`: fixed), the frozen tables and the switch
    /// rule; the learner's own table is the current stage's.
    pub stages: Option<Stages>,
    /// The encoders of the frozen tables, and what those tables say of each feature
    /// vector met in this stage (they never change, so neither does that).
    frozen_encoders: Vec<Encoder>,
    frozen_values: FxHashMap<u64, Row>,
}

/// A state as the learner sees it: its tiles in the current table and, under the
/// iterative schedule, the frozen tables' values there.
#[derive(Copy, Clone)]
struct State {
    tiles: Tiles,
    frozen: Option<Row>,
}

/// Most feature vectors [`Agent`] keeps the tiles of (up to about 17 MB: an entry holds
/// room for 64 rows, `MAX_TILINGS`).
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
    stages: Option<StagesData>,
}

impl Agent {
    pub fn new(space: Space, params: QLambdaParams, episode: EpisodeConfig, seed: u64) -> Agent {
        Agent {
            encoder: space.encoder(N_FEATURES),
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
            stages: None,
            frozen_encoders: Vec::new(),
            frozen_values: FxHashMap::default(),
        }
    }

    /// The agent learning under `schedule`: iteratively, a PCA space starts in its
    /// first component. For an agent that has not trained yet; the full state has no
    /// components to add and stays fixed.
    pub fn with_schedule(mut self, schedule: Schedule) -> Agent {
        if schedule == Schedule::Iterative && matches!(self.space, Space::Pca { .. }) {
            self.stages = Some(Stages::default());
            self.encoder = self.space.encoder(1);
        }
        self
    }

    /// Components the agent learns in now.
    pub fn dims(&self) -> usize {
        self.stages.as_ref().map_or(self.space.dims(), Stages::dim)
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

    /// The action values of `f` without learning: tiles never seen count as zero (and
    /// under the iterative schedule, the frozen tables' values are added).
    pub fn values(&self, f: &Features) -> (Row, bool) {
        let mut q = self.frozen(f).unwrap_or([0.0; N_ACTIONS]);
        let visited = add_values(&self.encoder, &self.learner.table, f, &mut q);
        (q, visited)
    }

    /// What the frozen tables say of `f`; `None` under the fixed schedule.
    fn frozen(&self, f: &Features) -> Option<Row> {
        let stages = self.stages.as_ref()?;
        let mut q = [0.0; N_ACTIONS];
        for (encoder, table) in self.frozen_encoders.iter().zip(&stages.frozen) {
            add_values(encoder, table, f, &mut q);
        }
        Some(q)
    }

    /// [`Agent::frozen`], remembered for the stage.
    fn frozen_cached(&mut self, f: &Features) -> Option<Row> {
        self.stages.as_ref()?;
        if let Some(q) = self.frozen_values.get(&f.key()) {
            return Some(*q);
        }
        let q = self.frozen(f)?;
        if self.frozen_values.len() >= PROJECTED_CACHE {
            self.frozen_values.clear();
        }
        self.frozen_values.insert(f.key(), q);
        Some(q)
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
            Space::Pca { pca, .. } => {
                let mut y = vec![0.0; self.dims()];
                pca.linear(self.dims()).apply(f, &mut y);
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
            dims: self.dims() as u8,
        };
        if learn {
            self.curve.push(outcome.reward as f32);
            self.wins += outcome.win as u32;
            let (dims, k) = (self.dims(), self.space.dims());
            if let Some(stages) = &mut self.stages
                && dims < k
                && stages.rule.end_episode(dims)
            {
                self.move_up();
            }
        }
        outcome
    }

    /// Freeze the current table and start learning in one more component.
    fn move_up(&mut self) {
        let Some(stages) = &mut self.stages else {
            return;
        };
        stages.frozen.push(std::mem::take(&mut self.learner.table));
        stages.switches.push(self.curve.len() as u32);
        let dims = stages.dim();
        let encoder = std::mem::replace(&mut self.encoder, self.space.encoder(dims));
        self.frozen_encoders.push(encoder);
        // Both caches name rows of the old table, or its values.
        self.projected.clear();
        self.frozen_values.clear();
        self.last = None;
    }

    fn learn_episode(&mut self, env: &mut super::env::Env, f: Features) -> Step {
        let epsilon = self.learner.params.epsilon;
        let mut s = self.state(&f);
        let mut a = choose(&self.q(&s), epsilon, &mut self.rng).action;
        loop {
            let step = env.step(a);
            if step.done() {
                self.learn(&s, a, step.reward, None);
                self.learner.end_episode();
                return step;
            }
            let next = self.state(&step.features);
            let choice: Choice = choose(&self.q(&next), epsilon, &mut self.rng);
            self.learn(&s, a, step.reward, Some(choice));
            s = next;
            a = choice.action;
        }
    }

    fn state(&mut self, f: &Features) -> State {
        State {
            tiles: self.visit(f),
            frozen: self.frozen_cached(f),
        }
    }

    #[inline]
    fn q(&self, s: &State) -> Row {
        let mut q = self.learner.values(&s.tiles);
        if let Some(frozen) = &s.frozen {
            for (v, w) in q.iter_mut().zip(frozen) {
                *v += w;
            }
        }
        q
    }

    /// The update, and under the iterative schedule its count for the switch rule:
    /// whether the greedy action of `s` is the same after it.
    fn learn(&mut self, s: &State, a: usize, r: f64, next: Option<Choice>) {
        let Some(frozen) = s.frozen else {
            return self.learner.update(&s.tiles, a, r, next);
        };
        let before = first_best(&self.q(s));
        self.learner.update_with(&s.tiles, frozen[a], a, r, next);
        let unchanged = first_best(&self.q(s)) == before;
        if let Some(stages) = &mut self.stages {
            stages.rule.count(unchanged);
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
            stages: self.stages.as_ref().map(Stages::to_data),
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
        let stages = match file.stages {
            None => None,
            Some(data) => {
                let stages = Stages::from_data(data)
                    .ok_or_else(|| corrupted("a frozen table is inconsistent"))?;
                if !matches!(file.space, Space::Pca { .. }) || stages.dim() > file.space.dims() {
                    return Err(corrupted("its stages do not fit its state space"));
                }
                Some(stages)
            }
        };
        let dims = stages.as_ref().map_or(N_FEATURES, Stages::dim);
        Ok(Agent {
            encoder: file.space.encoder(dims),
            frozen_encoders: (1..dims).map(|d| file.space.encoder(d)).collect(),
            frozen_values: FxHashMap::default(),
            stages,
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

/// Add to `q` the values `table` holds for `f`'s tiles; whether every tile was there.
fn add_values(encoder: &Encoder, table: &QTable, f: &Features, q: &mut Row) -> bool {
    let mut keys = [0u64; MAX_TILINGS];
    let n = encoder.keys(f, &mut keys);
    let mut visited = true;
    for k in &keys[..n] {
        match table.find(*k) {
            Some(row) => {
                for (v, w) in q.iter_mut().zip(table.row(row)) {
                    *v += w;
                }
            }
            None => visited = false,
        }
    }
    visited
}

/// The first of the best actions (as Curran's rule compares them).
fn first_best(q: &Row) -> usize {
    (1..N_ACTIONS).fold(0, |best, a| if q[a] > q[best] { a } else { best })
}
