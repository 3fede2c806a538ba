//! A learning agent: its state space (the full 9-variable state, a k-dimensional PCA
//! projection discretized, or the 9 scaled variables discretized alike), its Q(λ) learner and exploration stream, and what it has
//! learned so far. A saved agent holds everything needed to act and to go on training.

use std::path::Path;

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use super::actions::N_ACTIONS;
use super::agent_v5;
use super::discretize::{Discretization, Encoder};
use super::env::{EpisodeConfig, Step};
use super::features::{Features, N_FEATURES};
use super::iterative::{Schedule, Stages, StagesData};
use super::pca::Pca;
use super::qlambda::{Choice, MAX_TILINGS, QLambda, QLambdaParams, UNSEEN, choose};
use super::qtable::{QTable, QTableData, Row};
use super::state_cache::{StateCache, StateId};
use super::step_timing::{Lap, Part};
use crate::files::{self, FileError, Kind};

const KIND: Kind = Kind {
    tag: *b"AGNT",
    // 2: the reward's reading; 3: the episode stream; 4: action values in f64 (and all
    // three: two lines of work numbered 2 and 3 differently); 5: the iterative schedule;
    // 6: no visit counts in the tables (format 5 still loads: `agent_v5`); 7: the
    // identity space (a variant added at the end, so format 6 reads as 7 does).
    version: 7,
    name: "saved agent",
};

/// The first format whose agents load as the current one's.
const SAME_AS_CURRENT: u16 = 6;

/// The state an agent learns in.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum StateSpace {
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
    /// The 9 features centred and scaled as PCA's input is, kept whole: `scaled` is the
    /// fitted basis with identity directions ([`Pca::identity`]), binned over `ranges`
    /// as a projection is. Last, so that saves of the two spaces before it read as
    /// they did.
    Identity {
        scaled: Box<Pca>,
        ranges: Vec<(f64, f64)>,
        discretization: Discretization,
    },
}

impl StateSpace {
    /// A PCA space of `k` components, binned over the range `samples` span in it.
    pub fn pca(
        pca: Pca,
        k: usize,
        samples: &[[f64; N_FEATURES]],
        disc: Discretization,
    ) -> StateSpace {
        let k = k.clamp(1, N_FEATURES);
        let ranges = pca.ranges(samples, k);
        StateSpace::Pca {
            k,
            pca: Box::new(pca),
            ranges,
            discretization: disc,
        }
    }

    /// The 9 features scaled as `fitted` scales PCA's input, binned over the range
    /// `samples` span in each.
    pub fn identity(
        fitted: &Pca,
        samples: &[[f64; N_FEATURES]],
        disc: Discretization,
    ) -> StateSpace {
        let scaled = fitted.identity(samples);
        StateSpace::Identity {
            ranges: scaled.ranges(samples, N_FEATURES),
            scaled: Box::new(scaled),
            discretization: disc,
        }
    }

    /// The number of components, `"identity"` or `"full"`: as the space is chosen.
    pub fn label(&self) -> String {
        match self {
            StateSpace::Full => "full".into(),
            StateSpace::Pca { k, .. } => k.to_string(),
            StateSpace::Identity { .. } => "identity".into(),
        }
    }

    /// The space in a sentence: `k 4`, `identity` or `full`.
    pub fn phrase(&self) -> String {
        match self {
            StateSpace::Pca { k, .. } => format!("k {k}"),
            other => other.label(),
        }
    }

    /// What a discretized space bins; `None` for the exact table.
    pub fn binned(&self) -> Option<Binned<'_>> {
        match self {
            StateSpace::Full => None,
            StateSpace::Pca {
                pca,
                ranges,
                discretization,
                ..
            } => Some(Binned {
                basis: pca,
                ranges,
                discretization: *discretization,
            }),
            StateSpace::Identity {
                scaled,
                ranges,
                discretization,
            } => Some(Binned {
                basis: scaled,
                ranges,
                discretization: *discretization,
            }),
        }
    }

    /// The encoder of the space's first `dims` components (the full state has one).
    fn encoder(&self, dims: usize) -> Encoder {
        match self.binned() {
            None => Encoder::Full,
            Some(b) => {
                let dims = dims.min(b.ranges.len());
                Encoder::projected(&b.basis.linear(dims), &b.ranges[..dims], b.discretization)
            }
        }
    }

    /// How many numbers a state of the space has.
    pub fn dims(&self) -> usize {
        self.binned().map_or(N_FEATURES, |b| b.ranges.len())
    }
}

/// What a discretized space (a projection, or identity) bins.
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct Binned<'a> {
    /// The directions, first the kept ones, with the centring and scaling.
    pub basis: &'a Pca,
    /// Each kept direction's range over the demonstrations.
    pub ranges: &'a [(f64, f64)],
    pub discretization: Discretization,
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
    /// The projected (for identity, scaled) coordinates; empty for the full state.
    pub projected: Vec<f64>,
    /// The discrete cell (of the first tiling).
    pub cell: Vec<u32>,
    pub values: Row,
    /// Whether every tile of this state was seen in training.
    pub visited: bool,
}

/// A learning agent.
#[derive(Clone, Debug)]
pub struct Agent {
    space: StateSpace,
    /// The episodes it learns on.
    pub episode: EpisodeConfig,
    learner: QLambda,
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
    /// The states met in training: rows are never removed from the table, and frozen
    /// tables never change, so an entry stays true for the stage.
    states: StateCache,
    /// Under the iterative schedule (`None`: fixed), the frozen tables and the switch
    /// rule; the learner's own table is the current stage's.
    stages: Option<Stages>,
    /// The encoders of the frozen tables.
    frozen_encoders: Vec<Encoder>,
}

/// A saved agent, as it is written.
#[derive(serde::Serialize, serde::Deserialize)]
pub(super) struct AgentFile {
    pub space: StateSpace,
    pub episode: EpisodeConfig,
    pub params: QLambdaParams,
    pub table: QTableData,
    pub seed: u64,
    pub curve: Vec<f32>,
    pub wins: u32,
    pub rng: ChaCha8Rng,
    pub episode_stream: ChaCha8Rng,
    pub stages: Option<StagesData>,
}

impl Agent {
    pub fn new(
        space: StateSpace,
        params: QLambdaParams,
        episode: EpisodeConfig,
        seed: u64,
    ) -> Agent {
        let encoder = space.encoder(N_FEATURES);
        Agent {
            states: StateCache::new(encoder.tilings()),
            encoder,
            space,
            episode,
            learner: QLambda::new(params, QTable::new()),
            seed,
            curve: Vec::new(),
            wins: 0,
            episode_stream: ChaCha8Rng::seed_from_u64(seed.wrapping_mul(0x9e37_79b9_7f4a_7c15)),
            rng: ChaCha8Rng::seed_from_u64(seed ^ 0x5eed_a9e7),
            stages: None,
            frozen_encoders: Vec::new(),
        }
    }

    /// The agent learning under `schedule`: iteratively, a PCA space starts in its
    /// first component. For an agent that has not trained yet; the full state has no
    /// components to add and stays fixed.
    pub fn with_schedule(mut self, schedule: Schedule) -> Agent {
        if schedule == Schedule::Iterative && matches!(self.space, StateSpace::Pca { .. }) {
            self.stages = Some(Stages::default());
            self.encoder = self.space.encoder(1);
            self.states.clear(self.encoder.tilings());
        }
        self
    }

    /// The state space it learns in.
    pub fn space(&self) -> &StateSpace {
        &self.space
    }

    /// Its learner: the parameters, the table and the live traces.
    pub fn learner(&self) -> &QLambda {
        &self.learner
    }

    /// Under the iterative schedule, the frozen tables and the switch rule.
    pub fn stages(&self) -> Option<&Stages> {
        self.stages.as_ref()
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

    /// The state of `f` in training, creating rows for tiles seen for the first time.
    #[inline]
    fn state(&mut self, f: &Features) -> StateId {
        let (encoder, learner) = (&self.encoder, &mut self.learner);
        let frozen = self
            .stages
            .as_ref()
            .map(|stages| (&self.frozen_encoders, stages));
        self.states.get_or_make(f, |rows| {
            let mut keys = [0u64; MAX_TILINGS];
            let n = encoder.keys(f, &mut keys);
            debug_assert_eq!(n, rows.len());
            for (r, &k) in rows.iter_mut().zip(&keys[..n]) {
                *r = learner.row_of(k);
            }
            frozen.map(|(encoders, stages)| frozen_values(encoders, &stages.frozen, f))
        })
    }

    /// The action values of `f` without learning: tiles never seen count as zero (and
    /// under the iterative schedule, the frozen tables' values are added).
    pub fn values(&self, f: &Features) -> (Row, bool) {
        let mut keys = [0u64; MAX_TILINGS];
        let n = self.encoder.keys(f, &mut keys);
        let mut rows = [UNSEEN; MAX_TILINGS];
        for (r, &k) in rows.iter_mut().zip(&keys[..n]) {
            *r = self.learner.table().find(k).unwrap_or(UNSEEN);
        }
        let frozen = self
            .stages
            .as_ref()
            .map(|stages| frozen_values(&self.frozen_encoders, &stages.frozen, f));
        self.learner.fetch(&rows[..n]);
        let q = with_frozen(self.learner.values(&rows[..n]), frozen.as_ref());
        (q, rows[..n].iter().all(|&r| r != UNSEEN))
    }

    /// The greedy action for `f` (ties broken by the agent's stream).
    pub fn greedy(&mut self, f: &Features) -> usize {
        let (q, _) = self.values(f);
        choose(&q, 0.0, &mut self.rng).action
    }

    /// Everything the agent makes of `f`, for display.
    pub fn think(&self, f: &Features) -> Thought {
        let (values, visited) = self.values(f);
        let projected = match self.space.binned() {
            None => Vec::new(),
            Some(b) => {
                let mut y = vec![0.0; self.dims()];
                b.basis.linear(self.dims()).apply(f, &mut y);
                y
            }
        };
        Thought {
            projected,
            cell: self.encoder.cell(f),
            values,
            visited,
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
            states: self.learner.table().len() as u32,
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
        stages.frozen.push(self.learner.take_table());
        stages.switches.push(self.curve.len() as u32);
        let dims = stages.dim();
        let encoder = std::mem::replace(&mut self.encoder, self.space.encoder(dims));
        self.frozen_encoders.push(encoder);
        // The states name rows of the old table, and the frozen values changed.
        self.states.clear(self.encoder.tilings());
    }

    fn learn_episode(&mut self, env: &mut super::env::Env, f: Features) -> Step {
        let epsilon = self.learner.params().epsilon;
        self.states.trim();
        let mut s = self.state(&f);
        self.learner.fetch(self.states.rows(s));
        let mut a = choose(&self.q(s), epsilon, &mut self.rng).action;
        let mut lap = Lap::start();
        loop {
            let step = env.step(a);
            if step.done() {
                self.learn(s, self.q_sa(s, a), a, step.reward, None);
                self.learner.end_episode();
                return step;
            }
            lap.mark(Part::Engine);
            let next = self.state(&step.features);
            lap.mark(Part::State);
            // Q(s, a) is read while the next state's rows are on their way; when the
            // state stayed the same, it is one of that state's values. Nothing changes
            // between the two reads, so it is the same number either way.
            let q_sa = (next != s).then(|| {
                self.learner.fetch(self.states.rows(next));
                self.q_sa(s, a)
            });
            lap.mark(Part::Fetch);
            let q_next = self.q(next);
            lap.mark(Part::Values);
            let choice: Choice = choose(&q_next, epsilon, &mut self.rng);
            lap.mark(Part::Choose);
            self.learn(s, q_sa.unwrap_or(q_next[a]), a, step.reward, Some(choice));
            lap.mark(Part::Update);
            lap.step_done();
            s = next;
            a = choice.action;
        }
    }

    /// A training state's action values, summed as [`Agent::values`] sums them.
    #[inline]
    fn q(&self, s: StateId) -> Row {
        with_frozen(
            self.learner.values(self.states.rows(s)),
            self.states.frozen(s),
        )
    }

    /// `q(s)[a]`, the same sums, without the other actions.
    #[inline]
    fn q_sa(&self, s: StateId, a: usize) -> f64 {
        let outside = self.states.frozen(s).map_or(0.0, |frozen| frozen[a]);
        outside + self.learner.value(self.states.rows(s), a)
    }

    /// The update from Q(s, a) as read before it, and under the iterative schedule its
    /// count for the switch rule: whether the greedy action of `s` is the same after it.
    fn learn(&mut self, s: StateId, q_sa: f64, a: usize, r: f64, next: Option<Choice>) {
        if self.states.frozen(s).is_none() {
            return self
                .learner
                .update_from(self.states.rows(s), q_sa, a, r, next);
        }
        let before = first_best(&self.q(s));
        self.learner
            .update_from(self.states.rows(s), q_sa, a, r, next);
        let unchanged = first_best(&self.q(s)) == before;
        if let Some(stages) = &mut self.stages {
            stages.rule.count(unchanged);
        }
    }

    pub fn save(&self, path: &Path) -> Result<(), FileError> {
        let file = AgentFile {
            space: self.space.clone(),
            episode: self.episode.clone(),
            params: *self.learner.params(),
            table: self.learner.table().to_data(),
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
        let (_, file) = files::load_versions(path, KIND, agent_v5::VERSION, |version, body| {
            if version < SAME_AS_CURRENT {
                postcard::from_bytes::<agent_v5::AgentFileV5>(body).map(AgentFile::from)
            } else {
                postcard::from_bytes::<AgentFile>(body)
            }
        })?;
        let corrupted = |detail: &str| FileError::Corrupted {
            path: path.to_path_buf(),
            detail: detail.into(),
        };
        let table =
            QTable::from_data(file.table).ok_or_else(|| corrupted("its table is inconsistent"))?;
        if let Some((name, message)) = file.params.problems().into_iter().next() {
            return Err(corrupted(&format!("its learner's {name} {message}")));
        }
        let expected_dims = match &file.space {
            StateSpace::Pca { k, .. } => (1..=N_FEATURES).contains(k).then_some(*k),
            _ => Some(N_FEATURES),
        };
        if let Some(b) = file.space.binned()
            && (expected_dims != Some(b.ranges.len()) || b.discretization.problem().is_some())
        {
            return Err(corrupted("its state space is inconsistent"));
        }
        let stages = match file.stages {
            None => None,
            Some(data) => {
                let stages = Stages::from_data(data)
                    .ok_or_else(|| corrupted("a frozen table is inconsistent"))?;
                if !matches!(file.space, StateSpace::Pca { .. }) || stages.dim() > file.space.dims()
                {
                    return Err(corrupted("its stages do not fit its state space"));
                }
                Some(stages)
            }
        };
        let dims = stages.as_ref().map_or(N_FEATURES, Stages::dim);
        let encoder = file.space.encoder(dims);
        Ok(Agent {
            states: StateCache::new(encoder.tilings()),
            encoder,
            frozen_encoders: (1..dims).map(|d| file.space.encoder(d)).collect(),
            stages,
            space: file.space,
            episode: file.episode,
            learner: QLambda::new(file.params, table),
            seed: file.seed,
            curve: file.curve,
            wins: file.wins,
            rng: file.rng,
            episode_stream: file.episode_stream,
        })
    }
}

/// What the frozen tables (with their encoders) say of `f`: each one's tiles summed in
/// tiling order, table after table; tiles never seen count as zero.
fn frozen_values(encoders: &[Encoder], tables: &[QTable], f: &Features) -> Row {
    let mut q = [0.0; N_ACTIONS];
    let mut keys = [0u64; MAX_TILINGS];
    for (encoder, table) in encoders.iter().zip(tables) {
        let n = encoder.keys(f, &mut keys);
        for row in keys[..n].iter().filter_map(|&k| table.find(k)) {
            for (v, w) in q.iter_mut().zip(table.row(row)) {
                *v += w;
            }
        }
    }
    q
}

/// A state's action values: the current table's, plus the frozen tables' under the
/// iterative schedule. The one way they are added, for learning and for play alike.
#[inline(always)]
fn with_frozen(mut q: Row, frozen: Option<&Row>) -> Row {
    if let Some(frozen) = frozen {
        for (v, w) in q.iter_mut().zip(frozen) {
            *v += w;
        }
    }
    q
}

/// The first of the best actions (as Curran's rule compares them).
fn first_best(q: &Row) -> usize {
    (1..N_ACTIONS).fold(0, |best, a| if q[a] > q[best] { a } else { best })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::learn::env::Env;
    use crate::learn::iterative::Schedule;
    use crate::learn::pca::Scaling;
    use rand::RngExt;

    /// Samples spread over every feature's range, for a PCA to fit on.
    fn samples() -> Vec<[f64; N_FEATURES]> {
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        (0..400)
            .map(|_| crate::learn::features::FEATURE_MAX.map(|m| rng.random_range(0..=m) as f64))
            .collect()
    }

    /// Under the iterative schedule the values training acts on and those greedy play
    /// acts on are one sum: in a near-tie both pick the same action.
    #[test]
    fn training_and_play_add_the_frozen_tables_in_one_order() {
        let rows = samples();
        let pca = Pca::fit(&rows, Scaling::Standard).unwrap();
        let space = StateSpace::pca(pca, 3, &rows, Discretization::AUTHORS);
        let mut agent = Agent::new(space, QLambdaParams::default(), EpisodeConfig::default(), 1)
            .with_schedule(Schedule::Iterative);
        let mut env = Env::new(agent.episode.clone()).unwrap();
        for _ in 0..3 {
            agent.run_episode(&mut env, true);
        }
        agent.move_up();
        agent.run_episode(&mut env, true);
        assert_eq!(agent.dims(), 2);
        let (mut f, _) = env.reset(None);
        for _ in 0..200 {
            let id = agent.state(&f);
            let trained = agent.q(id);
            let (played, _) = agent.values(&f);
            assert_eq!(trained.map(f64::to_bits), played.map(f64::to_bits));
            let step = env.step(first_best(&played));
            if step.done() {
                break;
            }
            f = step.features;
        }
    }

    /// The identity space is the 9 features z-scored with the fit's mean and standard
    /// deviation, then binned exactly as a projection is: the same encoder as a k = 9
    /// projection whose directions are the features themselves, over the ranges the
    /// samples span.
    #[test]
    fn identity_is_the_scaled_state_discretized_as_a_projection_is() {
        let rows = samples();
        let pca = Pca::fit(&rows, Scaling::Standard).unwrap();
        let disc = Discretization::AUTHORS;
        let space = StateSpace::identity(&pca, &rows, disc);
        assert_eq!(
            (space.label(), space.dims()),
            ("identity".into(), N_FEATURES)
        );
        // Mean and sample standard deviation by hand, not from the fit.
        let n = rows.len() as f64;
        let mean: [f64; N_FEATURES] =
            std::array::from_fn(|j| rows.iter().map(|r| r[j]).sum::<f64>() / n);
        let sd: [f64; N_FEATURES] = std::array::from_fn(|j| {
            let sq: f64 = rows.iter().map(|r| (r[j] - mean[j]).powi(2)).sum();
            (sq / (n - 1.0)).sqrt()
        });
        let z = |x: &[f64; N_FEATURES]| -> [f64; N_FEATURES] {
            std::array::from_fn(|j| (x[j] - mean[j]) / sd[j])
        };
        let binned = space.binned().unwrap();
        let ranges = binned.ranges.to_vec();
        assert_eq!(binned.discretization, disc);
        for (j, &(lo, hi)) in ranges.iter().enumerate() {
            let (want_lo, want_hi) = rows
                .iter()
                .map(|r| z(r)[j])
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), v| {
                    (l.min(v), h.max(v))
                });
            assert!(
                (lo - want_lo).abs() < 1e-9 && (hi - want_hi).abs() < 1e-9,
                "{j}"
            );
        }
        // Tile coding the scaled state as every projection is.
        let as_projection = StateSpace::pca(pca.identity(&rows), N_FEATURES, &rows, disc);
        assert_eq!(space.encoder(N_FEATURES), as_projection.encoder(N_FEATURES));
        let agent = Agent::new(space, QLambdaParams::default(), EpisodeConfig::default(), 1);
        let nine = StateSpace::pca(pca.clone(), N_FEATURES, &rows, disc);
        let mut rotated = 0;
        for x in &rows[..50] {
            let f = Features(x.map(|v| v as u8));
            let thought = agent.think(&f);
            let want = z(x);
            for j in 0..N_FEATURES {
                assert!((thought.projected[j] - want[j]).abs() < 1e-9, "{j}");
                // The first tiling is not shifted: its cell is the bin the scaled value
                // falls in, the top of the range in the last one (unless a round-off
                // away from a bin's edge).
                let (lo, hi) = ranges[j];
                let u = (want[j] - lo) / ((hi - lo) / 10.0);
                if (u - u.round()).abs() > 1e-6 {
                    assert_eq!(thought.cell[j], (u.floor() as u32).min(10), "{j}");
                }
            }
            rotated += usize::from(nine.encoder(N_FEATURES).cell(&f) != thought.cell);
        }
        assert!(rotated > 0, "k = 9 is a rotation of it, other cells");
    }

    /// An identity agent saves and loads as the space it is.
    #[test]
    fn an_identity_agent_saves_and_loads() {
        let rows = samples();
        let pca = Pca::fit(&rows, Scaling::Range).unwrap();
        let space = StateSpace::identity(&pca, &rows, Discretization::Grid { bins: 4 });
        let mut agent = Agent::new(space, QLambdaParams::default(), EpisodeConfig::default(), 2);
        let mut env = Env::new(agent.episode.clone()).unwrap();
        agent.run_episode(&mut env, true);
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("identity.agent");
        agent.save(&path).unwrap();
        let back = Agent::load(&path).unwrap();
        assert_eq!(back.space, agent.space);
        assert_eq!(back.learner.table(), agent.learner.table());
        assert_eq!(back.encoder, agent.encoder);
        let StateSpace::Identity { scaled, .. } = &back.space else {
            panic!("{:?}", back.space.label());
        };
        assert_eq!((scaled.mean, scaled.scale), (pca.mean, pca.scale));
    }

    /// Agents saved in format 5 (their tables counted visits) and 6 (before the
    /// identity space) still load, play and save again.
    #[test]
    fn agents_of_formats_5_and_6_load() {
        for (file, episodes, space) in [
            ("format5-k2-100ep-s1.agent", 100, "2"),
            ("format6-k3-5ep-s1.agent", 5, "3"),
        ] {
            let path = Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("tests/fixtures/agents")
                .join(file);
            let agent = Agent::load(&path).unwrap();
            assert_eq!(
                (agent.episodes(), agent.space.label()),
                (episodes, space.into())
            );
            assert!(!agent.learner.table().is_empty());
            let played = crate::learn::train::evaluate(&agent, 1, 5).unwrap();
            assert!(played[0].ticks > 0);
            let dir = tempfile::tempdir().unwrap();
            let again = dir.path().join("again.agent");
            agent.save(&again).unwrap();
            let back = Agent::load(&again).unwrap();
            assert_eq!(back.learner.table(), agent.learner.table());
        }
    }
}
