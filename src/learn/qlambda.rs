//! Watkins' Q(λ) over a tabular (or tile-coded) state: eligibility traces that decay by
//! γλ after a greedy action and are cut after an exploratory one (agent-facts §1; Curran's
//! own trace code). A state is a set of active rows of the Q-table: one for a plain
//! table, one per tiling with tile coding, where a state's value is the sum over its tiles
//! and each tile learns at α/N.

use rand::{Rng, RngExt};

use super::actions::N_ACTIONS;
use super::prefetch::prefetch;
use super::qtable::{QTable, Row};

/// The most tilings a state can have: Curran's own tile-coded learners used 8 to 64.
pub const MAX_TILINGS: usize = 64;

/// How a visited state-action's trace is set.
#[derive(Copy, Clone, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum TraceKind {
    /// e ← e + 1 (Curran's code; the default).
    Accumulating,
    /// e ← 1.
    Replacing,
}

/// The learner's parameters; the defaults are the paper's.
#[derive(Copy, Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct QLambdaParams {
    pub alpha: f64,
    pub gamma: f64,
    pub lambda: f64,
    pub epsilon: f64,
    pub traces: TraceKind,
    /// Traces smaller than this are dropped.
    pub cutoff: f64,
}

impl QLambdaParams {
    /// What is out of range, each as (the configuration's name of the parameter, what is
    /// wrong); empty when every parameter can be learned with. The one place these
    /// ranges are written: the configuration, the command line and a loaded agent all
    /// check through it. A cutoff of 0 would keep every trace, making an episode's
    /// updates quadratic in its length.
    pub fn problems(&self) -> Vec<(&'static str, String)> {
        let mut out = Vec::new();
        let mut check = |name: &'static str, value: f64, low_open: bool, high_open: bool| {
            let above = if low_open { value > 0.0 } else { value >= 0.0 };
            let below = if high_open { value < 1.0 } else { value <= 1.0 };
            if !(above && below) {
                let (l, h) = (
                    if low_open { "(" } else { "[" },
                    if high_open { ")" } else { "]" },
                );
                out.push((name, format!("is {value}; it must be in {l}0, 1{h}")));
            }
        };
        check("alpha", self.alpha, true, false);
        check("gamma", self.gamma, false, false);
        check("lambda", self.lambda, false, false);
        check("epsilon", self.epsilon, false, false);
        check("trace_cutoff", self.cutoff, true, true);
        out
    }
}

impl Default for QLambdaParams {
    fn default() -> Self {
        QLambdaParams {
            alpha: 0.01,
            gamma: 0.9,
            lambda: 0.5,
            epsilon: 0.05,
            traces: TraceKind::Accumulating,
            cutoff: 0.01,
        }
    }
}

/// An action chosen in a state, whether it was a greedy one, and the state's best value.
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct Choice {
    pub action: usize,
    pub greedy: bool,
    pub best: f64,
}

/// Pick the greedy action of `q` (ties broken at random) or, with probability `epsilon`,
/// any action at random.
#[inline]
pub fn choose(q: &Row, epsilon: f64, rng: &mut impl Rng) -> Choice {
    // Without branches on the values, which follow no pattern a predictor could learn:
    // the best is the first of the largest, as a strict comparison keeps it (a NaN first
    // stays the best, alone).
    let best = q[1..].iter().fold(q[0], |b, &v| if v > b { v } else { b });
    let ties = q.iter().filter(|&&v| v == best).count().max(1);
    let first = q.iter().position(|&v| v == best).unwrap_or(0);
    if epsilon > 0.0 && rng.random_bool(epsilon) {
        let action = rng.random_range(0..N_ACTIONS);
        return Choice {
            action,
            greedy: q[action] == best,
            best,
        };
    }
    let action = if ties == 1 {
        first
    } else {
        // The n-th of the tied best actions, n drawn uniformly.
        let n = rng.random_range(0..ties);
        q.iter()
            .enumerate()
            .filter(|&(_, &v)| v == best)
            .nth(n)
            .map(|(i, _)| i)
            .expect("n counts tied actions")
    };
    Choice {
        action,
        greedy: true,
        best,
    }
}

/// A tile of a state that is not in the table (greedy play looks states up without
/// adding them): it adds nothing to the state's values.
pub const UNSEEN: u32 = u32::MAX;

/// A tile of a step whose trace was replaced by a later visit's (replacing traces).
const GONE: u32 = u32::MAX - 1;

/// The traces one step left: the tiles of the state it acted in and its action, their
/// common eligibility `e`, and what the TD errors since have added to each of those
/// tiles' values, not yet written into the table. Rows past `n` mean nothing.
#[derive(Clone, Debug)]
struct StepTrace {
    rows: [u32; MAX_TILINGS],
    n: u8,
    action: u8,
    /// Whether any row is `GONE` (only replacing traces make one), so that writing the
    /// default accumulating traces back checks no row.
    gone: bool,
    e: f64,
    pending: f64,
}

impl StepTrace {
    const EMPTY: StepTrace = StepTrace {
        rows: [GONE; MAX_TILINGS],
        n: 0,
        action: 0,
        gone: false,
        e: 0.0,
        pending: 0.0,
    };

    /// Write the step's pending part into its tiles.
    fn write(&self, table: &mut QTable) {
        let (a, rows) = (self.action as usize, &self.rows[..self.n as usize]);
        if self.gone {
            for &row in rows.iter().filter(|&&row| row != GONE) {
                table.row_mut(row)[a] += self.pending;
            }
        } else {
            for &row in rows {
                table.row_mut(row)[a] += self.pending;
            }
        }
    }

    /// How many of `rows` (a state's tiles, tiling by tiling) are this step's: rows of
    /// different tilings never coincide, so the tilings are compared lane by lane.
    #[inline(always)]
    fn shared(&self, rows: &[u32]) -> u32 {
        // Counted in 32-bit lanes, a vector compare and subtract per 8 tilings.
        self.rows[..rows.len()]
            .iter()
            .zip(rows)
            .map(|(a, b)| (a == b) as u32)
            .sum()
    }
}

/// Live steps, oldest first, in a ring whose slots are reused: a step is 280 bytes, and
/// filled in place it is never copied.
#[derive(Clone, Debug, Default)]
struct Steps {
    ring: Vec<StepTrace>,
    head: usize,
    len: usize,
}

impl Steps {
    #[inline(always)]
    fn slot(&self, i: usize) -> usize {
        (self.head + i) & (self.ring.len() - 1)
    }

    fn iter(&self) -> impl Iterator<Item = &StepTrace> {
        (0..self.len).map(|i| &self.ring[self.slot(i)])
    }

    fn for_each_mut(&mut self, mut f: impl FnMut(&mut StepTrace)) {
        for i in 0..self.len {
            let at = self.slot(i);
            f(&mut self.ring[at]);
        }
    }

    /// A new newest step, to fill in (its old contents are stale).
    fn push(&mut self) -> &mut StepTrace {
        if self.len == self.ring.len() {
            let mut ring: Vec<StepTrace> = self.iter().cloned().collect();
            ring.resize((self.ring.len() * 2).max(8), StepTrace::EMPTY);
            (self.ring, self.head) = (ring, 0);
        }
        let at = self.slot(self.len);
        self.len += 1;
        &mut self.ring[at]
    }

    fn front(&self) -> Option<&StepTrace> {
        (self.len > 0).then(|| &self.ring[self.head])
    }

    fn drop_front(&mut self) {
        self.head = self.slot(1);
        self.len -= 1;
    }
}

/// The learner: its table and its traces.
///
/// A trace is kept per step, not per (tile, action): every tile of a step starts at
/// e = 1 and fades by γλ with the rest, so one number is the eligibility of them all, and
/// one more, `pending`, what they have learned since. An update touches each live step
/// once instead of each of its tiles; a step's tiles are written into the table when its
/// trace fades below the cut-off or is cut, and reading a state's values adds the pending
/// part of the steps that share its tiles. Accumulating traces are the sum of the steps
/// that visited a (tile, action); each step's part is dropped below the cut-off on its
/// own (after ⌈log(cutoff)/log(γλ)⌉ updates: 6 at the paper's settings).
#[derive(Clone, Debug)]
pub struct QLambda {
    params: QLambdaParams,
    table: QTable,
    /// Live steps, oldest first: all fade at one rate, so they fall below the cut-off in
    /// the order they were made.
    steps: Steps,
}

impl QLambda {
    pub fn new(params: QLambdaParams, table: QTable) -> QLambda {
        QLambda {
            params,
            table,
            steps: Steps::default(),
        }
    }

    pub fn params(&self) -> &QLambdaParams {
        &self.params
    }

    /// The table. Between episodes it holds everything learned; during one, the live
    /// traces' pending part is not in it yet (`values` adds it).
    pub fn table(&self) -> &QTable {
        &self.table
    }

    /// The row of a tile's key, created on first sight.
    #[inline]
    pub fn row_of(&mut self, key: u64) -> u32 {
        self.table.row_of(key)
    }

    /// The table with every trace written into it, leaving this learner an empty one.
    pub fn take_table(&mut self) -> QTable {
        self.write_all();
        std::mem::take(&mut self.table)
    }

    /// Ask for a state's rows ahead of reading them: they are scattered over megabytes,
    /// and asked for at once their fetches overlap with each other and with whatever
    /// the caller does meanwhile.
    #[inline]
    pub fn fetch(&self, rows: &[u32]) {
        for &r in rows {
            if let Some(w) = self.table.get(r) {
                prefetch(w, size_of::<Row>());
            }
        }
    }

    /// A state's action values: the sum over its tiles (in tiling order; `UNSEEN` tiles
    /// add nothing), then the pending part of each live step, oldest first.
    #[inline]
    pub fn values(&self, rows: &[u32]) -> Row {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the processor has AVX2.
            return unsafe { self.values_avx2(rows) };
        }
        self.values_in_order(rows)
    }

    /// [`QLambda::values`] in 4-wide vectors: the same additions in the same order,
    /// element by element, so the same bits (Rust never fuses a multiply and an add).
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    unsafe fn values_avx2(&self, rows: &[u32]) -> Row {
        self.values_in_order(rows)
    }

    #[inline(always)]
    fn values_in_order(&self, rows: &[u32]) -> Row {
        let mut q = [0.0; N_ACTIONS];
        for &r in rows {
            if let Some(w) = self.table.get(r) {
                for (v, w) in q.iter_mut().zip(w) {
                    *v += w;
                }
            }
        }
        for st in self.steps.iter() {
            let shared = st.shared(rows);
            if shared > 0 {
                q[st.action as usize] += st.pending * shared as f64;
            }
        }
        q
    }

    /// `values(rows)[a]`, the same sums in the same order, without the other eleven.
    #[inline]
    pub fn value(&self, rows: &[u32], a: usize) -> f64 {
        let mut v = 0.0;
        for &r in rows {
            if let Some(w) = self.table.get(r) {
                v += w[a];
            }
        }
        for st in self.steps.iter().filter(|st| st.action as usize == a) {
            let shared = st.shared(rows);
            if shared > 0 {
                v += st.pending * shared as f64;
            }
        }
        v
    }

    /// Learn from taking `a` in the state of tiles `rows` for reward `r`. `outside` is what
    /// other (frozen) tables add to Q(s, a), as `next.best` includes theirs (0 without
    /// them). `next` is the action chosen in the next state, or `None` when the episode
    /// ended (nothing to bootstrap from).
    pub fn update(&mut self, rows: &[u32], outside: f64, a: usize, r: f64, next: Option<Choice>) {
        self.update_from(rows, outside + self.value(rows, a), a, r, next);
    }

    /// [`QLambda::update`] from Q(s, a) as read before it (`outside` included), for a
    /// caller that read it while other rows were on their way.
    pub fn update_from(&mut self, rows: &[u32], q_sa: f64, a: usize, r: f64, next: Option<Choice>) {
        debug_assert!(!rows.is_empty() && rows.len() <= MAX_TILINGS);
        let p = self.params;
        let delta = r + next.map_or(0.0, |c| p.gamma * c.best) - q_sa;
        if p.traces == TraceKind::Replacing {
            self.replace(rows, a);
        }
        let st = self.steps.push();
        st.rows[..rows.len()].copy_from_slice(rows);
        (st.n, st.action, st.gone) = (rows.len() as u8, a as u8, false);
        (st.e, st.pending) = (1.0, 0.0);
        // Each tile learns α/N of the error, N its state's tiles.
        let per_tile = p.alpha / rows.len() as f64 * delta;
        let decay = p.gamma * p.lambda;
        self.steps.for_each_mut(|st| {
            st.pending += per_tile * st.e;
            st.e *= decay;
        });
        match next {
            // After a greedy action the traces fade; faded ones are written and dropped.
            Some(c) if c.greedy => {
                while let Some(st) = self.steps.front().filter(|st| st.e < p.cutoff) {
                    st.write(&mut self.table);
                    self.steps.drop_front();
                }
            }
            // After an exploratory action (or the end) the past no longer leads here.
            _ => self.write_all(),
        }
    }

    /// Replacing traces: a (tile, action) visited again starts over at e = 1, so what
    /// older steps hold of it is written now and they let go of it.
    fn replace(&mut self, rows: &[u32], a: usize) {
        let table = &mut self.table;
        self.steps.for_each_mut(|st| {
            if st.action as usize != a {
                return;
            }
            for (mine, &row) in st.rows.iter_mut().zip(rows) {
                if *mine == row {
                    table.row_mut(row)[a] += st.pending;
                    *mine = GONE;
                    st.gone = true;
                }
            }
        });
    }

    fn write_all(&mut self) {
        while let Some(st) = self.steps.front() {
            st.write(&mut self.table);
            self.steps.drop_front();
        }
    }

    /// The episode is over: its traces are written and cleared.
    pub fn end_episode(&mut self) {
        self.write_all();
    }

    /// Steps whose traces are alive now.
    pub fn live_steps(&self) -> usize {
        self.steps.len
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    fn params(traces: TraceKind) -> QLambdaParams {
        QLambdaParams {
            alpha: 0.5,
            gamma: 0.9,
            lambda: 0.5,
            epsilon: 0.0,
            traces,
            cutoff: 0.01,
        }
    }

    fn learner(traces: TraceKind) -> QLambda {
        QLambda::new(params(traces), QTable::new())
    }

    fn greedy(q: &QLambda, s: &[u32]) -> Choice {
        let v = q.values(s);
        Choice {
            action: 2,
            greedy: true,
            best: v.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        }
    }

    /// A two-step chain: A —(a=2, r=0)→ B —(a=2, r=1)→ end, learned twice by hand.
    #[test]
    fn q_lambda_matches_hand_computed_values_on_a_chain() {
        let mut q = learner(TraceKind::Accumulating);
        let sa = [q.row_of(100)];
        let sb = [q.row_of(200)];
        // Episode 1. δ₁ = 0; then δ₂ = 1 reaches A through e = γλ = 0.45.
        let c = greedy(&q, &sb);
        q.update(&sa, 0.0, 2, 0.0, Some(c));
        q.update(&sb, 0.0, 2, 1.0, None);
        assert!((q.values(&sa)[2] - 0.225).abs() < 1e-7);
        assert!((q.values(&sb)[2] - 0.5).abs() < 1e-7);
        assert_eq!(q.live_steps(), 0, "traces end with the episode");
        // Episode 2. δ₁ = 0.9·0.5 − 0.225 = 0.225 → Q(A) = 0.3375;
        // δ₂ = 1 − 0.5 = 0.5 → Q(A) += 0.5·0.5·0.45, Q(B) += 0.25.
        let c = greedy(&q, &sb);
        q.update(&sa, 0.0, 2, 0.0, Some(c));
        assert!((q.values(&sa)[2] - 0.3375).abs() < 1e-7);
        q.update(&sb, 0.0, 2, 1.0, None);
        assert!((q.values(&sa)[2] - 0.45).abs() < 1e-7);
        assert!((q.values(&sb)[2] - 0.75).abs() < 1e-7);
        // The other actions never moved, and the table holds it all between episodes.
        assert_eq!(q.values(&sa)[0], 0.0);
        assert_eq!(q.table().row(sa[0])[2], q.values(&sa)[2]);
    }

    #[test]
    fn an_exploratory_action_cuts_the_traces() {
        let mut q = learner(TraceKind::Accumulating);
        let (sa, sb) = ([q.row_of(1)], [q.row_of(2)]);
        let explore = Choice {
            action: 5,
            greedy: false,
            best: 0.0,
        };
        q.update(&sa, 0.0, 2, 0.0, Some(explore));
        assert_eq!(q.live_steps(), 0);
        q.update(&sb, 0.0, 5, 1.0, None);
        assert_eq!(
            q.values(&sa)[2],
            0.0,
            "the reward does not flow back past exploration"
        );
        assert_eq!(q.values(&sb)[5], 0.5);
    }

    #[test]
    fn accumulating_traces_add_up_and_replacing_ones_reset() {
        for (kind, want) in [(TraceKind::Accumulating, 1.45), (TraceKind::Replacing, 1.0)] {
            let mut q = learner(kind);
            let s = [q.row_of(1)];
            let stay = Choice {
                action: 0,
                greedy: true,
                best: 0.0,
            };
            // Taking action 0 twice in the same state with no reward leaves e at
            // 1·γλ + 1 (accumulating) or 1 (replacing); a reward of 1 then shows e.
            q.update(&s, 0.0, 0, 0.0, Some(stay));
            let before = q.values(&s)[0];
            q.update(&s, 0.0, 0, 1.0 - before, None);
            let got = q.values(&s)[0] - before;
            assert!((got - 0.5 * 1.0 * want).abs() < 1e-6, "{kind:?}: {got}");
        }
    }

    #[test]
    fn traces_fade_below_the_cutoff_and_tiles_share_the_step() {
        let mut q = learner(TraceKind::Accumulating);
        let states: Vec<[u32; 1]> = (0..10).map(|k| [q.row_of(k)]).collect();
        let go = Choice {
            action: 1,
            greedy: true,
            best: 0.0,
        };
        for s in &states {
            q.update(s, 0.0, 1, 0.0, Some(go));
        }
        // Each update fades every trace by γλ = 0.45 once; 0.45ⁿ ≥ 0.01 only for n ≤ 5.
        assert_eq!(q.live_steps(), 5);

        let mut q = learner(TraceKind::Accumulating);
        let s = [q.row_of(1), q.row_of(2), q.row_of(3), q.row_of(4)];
        q.update(&s, 0.0, 3, 1.0, None);
        // Each of 4 tiles moves α/4·δ = 0.125; the state's value moves by α·δ.
        assert!((q.values(&s)[3] - 0.5).abs() < 1e-7);
        assert_eq!(q.table().row(s[0])[3], 0.125);
    }

    /// Q(λ) as written in the textbook, one trace per (tile, action) applied at once,
    /// but with each visit's part of a trace dropped on its own below the cut-off, as
    /// the lazy learner does. It must agree with the lazy learner to rounding.
    struct Direct {
        p: QLambdaParams,
        q: FxHashMap<(u32, usize), f64>,
        /// (tile, action, e) per visit.
        traces: Vec<(u32, usize, f64)>,
    }

    impl Direct {
        fn value(&self, rows: &[u32], a: usize) -> f64 {
            rows.iter()
                .map(|&r| self.q.get(&(r, a)).copied().unwrap_or(0.0))
                .sum()
        }

        fn update(&mut self, rows: &[u32], a: usize, r: f64, next: Option<Choice>) {
            let p = self.p;
            let delta = r + next.map_or(0.0, |c| p.gamma * c.best) - self.value(rows, a);
            if p.traces == TraceKind::Replacing {
                self.traces
                    .retain(|&(t, b, _)| !(b == a && rows.contains(&t)));
            }
            self.traces.extend(rows.iter().map(|&t| (t, a, 1.0)));
            let per_tile = p.alpha / rows.len() as f64 * delta;
            for (t, b, e) in &mut self.traces {
                *self.q.entry((*t, *b)).or_default() += per_tile * *e;
                *e *= p.gamma * p.lambda;
            }
            match next {
                Some(c) if c.greedy => self.traces.retain(|&(_, _, e)| e >= p.cutoff),
                _ => self.traces.clear(),
            }
        }
    }

    use rustc_hash::FxHashMap;

    #[test]
    fn lazy_traces_learn_what_traces_applied_at_once_learn() {
        for kind in [TraceKind::Accumulating, TraceKind::Replacing] {
            let mut rng = ChaCha8Rng::seed_from_u64(7);
            let p = QLambdaParams {
                alpha: 0.1,
                epsilon: 0.2,
                ..params(kind)
            };
            let mut lazy = QLambda::new(p, QTable::new());
            let mut direct = Direct {
                p,
                q: FxHashMap::default(),
                traces: Vec::new(),
            };
            // States of 4 tilings over 3 cells per tiling: neighbouring states share
            // tiles, and states and actions repeat, as in play.
            let state = |lazy: &mut QLambda, c: usize| -> Vec<u32> {
                (0..4)
                    .map(|t| lazy.row_of((t * 10 + (c + t) / 2 % 3) as u64))
                    .collect()
            };
            let mut s = state(&mut lazy, 0);
            let mut a = 0;
            for step in 0..3000 {
                let end = step % 97 == 96;
                let next_s = state(&mut lazy, rng.random_range(0..6));
                let choice = choose(&lazy.values(&next_s), p.epsilon, &mut rng);
                let r = rng.random_range(-1.0..1.0);
                let next = (!end).then_some(choice);
                lazy.update(&s, 0.0, a, r, next);
                direct.update(&s, a, r, next);
                for b in 0..N_ACTIONS {
                    let (x, y) = (lazy.values(&s)[b], direct.value(&s, b));
                    assert!((x - y).abs() < 1e-9, "{kind:?} step {step}: {x} vs {y}");
                }
                if end {
                    lazy.end_episode();
                }
                (s, a) = (next_s, choice.action);
            }
        }
    }

    #[test]
    fn unseen_tiles_add_nothing() {
        let mut q = learner(TraceKind::Accumulating);
        let s = [q.row_of(1), q.row_of(2)];
        q.update(&s, 0.0, 4, 1.0, None);
        let v = q.values(&[s[0], UNSEEN]);
        assert_eq!(v[4], q.table().row(s[0])[4]);
    }

    #[test]
    fn choices_break_ties_at_random_and_explore_at_epsilon() {
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let mut q = [0.0f64; N_ACTIONS];
        let mut seen = [0; N_ACTIONS];
        for _ in 0..1200 {
            seen[choose(&q, 0.0, &mut rng).action] += 1;
        }
        assert!(
            seen.iter().all(|&n| n > 50),
            "all tied actions come up: {seen:?}"
        );
        q[7] = 1.0;
        let c = choose(&q, 0.0, &mut rng);
        assert_eq!((c.action, c.greedy, c.best), (7, true, 1.0));
        let explored = (0..10_000)
            .filter(|_| choose(&q, 0.05, &mut rng).action != 7)
            .count();
        // ε = 0.05 picks among all 12, so 11/12 of explorations leave action 7.
        assert!((350..570).contains(&explored), "{explored}");
    }
}
