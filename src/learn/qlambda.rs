//! Watkins' Q(λ) over a tabular (or tile-coded) state: eligibility traces that decay by
//! γλ after a greedy action and are cut after an exploratory one (agent-facts §1; Curran's
//! own trace code). A state is a set of active rows of the Q-table: one for a plain
//! table, one per tiling with tile coding, where a state's value is the sum over its tiles
//! and each tile learns at α/N.

use rand::{Rng, RngExt};

use super::actions::N_ACTIONS;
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

/// A state's active rows.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub struct Tiles {
    rows: [u32; MAX_TILINGS],
    n: u8,
}

impl Tiles {
    pub fn one(row: u32) -> Tiles {
        let mut rows = [0; MAX_TILINGS];
        rows[0] = row;
        Tiles { rows, n: 1 }
    }

    pub fn from_rows(rows_in: &[u32]) -> Tiles {
        assert!(!rows_in.is_empty() && rows_in.len() <= MAX_TILINGS);
        let mut rows = [0; MAX_TILINGS];
        rows[..rows_in.len()].copy_from_slice(rows_in);
        Tiles {
            rows,
            n: rows_in.len() as u8,
        }
    }

    #[inline(always)]
    pub fn rows(&self) -> &[u32] {
        &self.rows[..self.n as usize]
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
    let (mut best, mut first, mut ties) = (q[0], 0, 1);
    for (i, &v) in q.iter().enumerate().skip(1) {
        if v > best {
            (best, first, ties) = (v, i, 1);
        } else if v == best {
            ties += 1;
        }
    }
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

/// One eligibility trace: a row, an action, its weight.
#[derive(Copy, Clone, Debug, PartialEq)]
struct Trace {
    row: u32,
    action: u8,
    e: f64,
}

#[inline(always)]
fn slot(row: u32, action: u8) -> usize {
    row as usize * N_ACTIONS + action as usize
}

/// The learner: its table and its traces.
#[derive(Clone, Debug)]
pub struct QLambda {
    pub params: QLambdaParams,
    pub table: QTable,
    traces: Vec<Trace>,
    /// Where the trace of (row, action) is in `traces`, plus one (0: none), at
    /// `row · N_ACTIONS + action`: with many tilings a state has many traces, and finding
    /// each of its tiles' by a scan of all of them would cost tilings² a step.
    slots: Vec<u32>,
}

impl QLambda {
    pub fn new(params: QLambdaParams, table: QTable) -> QLambda {
        QLambda {
            params,
            table,
            traces: Vec::with_capacity(64),
            slots: Vec::new(),
        }
    }

    /// A state's action values: the sum over its tiles.
    #[inline]
    pub fn values(&self, s: &Tiles) -> Row {
        let rows = s.rows();
        let mut q = *self.table.row(rows[0]);
        for &r in &rows[1..] {
            for (v, w) in q.iter_mut().zip(self.table.row(r)) {
                *v += w;
            }
        }
        q
    }

    /// Q(s, a) alone: the same sum as `values(s)[a]`, in the same order, without the
    /// other eleven (with 32 tilings, 32 additions instead of 384).
    #[inline]
    fn value(&self, s: &Tiles, a: usize) -> f64 {
        let rows = s.rows();
        let mut v = self.table.row(rows[0])[a];
        for &r in &rows[1..] {
            v += self.table.row(r)[a];
        }
        v
    }

    /// Learn from taking `a` in `s` for reward `r`. `next` is the next state and the
    /// action chosen there, or `None` when the episode ended (nothing to bootstrap from).
    pub fn update(&mut self, s: &Tiles, a: usize, r: f64, next: Option<Choice>) {
        self.update_from(s, self.value(s, a), a, r, next);
    }

    /// [`QLambda::update`] where part of Q(s, a) lies outside this table: `frozen` is
    /// what other (frozen) tables add to it, as `next.best` includes theirs.
    pub fn update_with(&mut self, s: &Tiles, frozen: f64, a: usize, r: f64, next: Option<Choice>) {
        self.update_from(s, frozen + self.value(s, a), a, r, next);
    }

    fn update_from(&mut self, s: &Tiles, q_sa: f64, a: usize, r: f64, next: Option<Choice>) {
        let p = self.params;
        let target = r + next.map_or(0.0, |c| p.gamma * c.best);
        let delta = target - q_sa;
        if self.slots.len() < self.table.len() * N_ACTIONS {
            self.slots.resize(self.table.len() * N_ACTIONS, 0);
        }
        for &row in s.rows() {
            let slot = slot(row, a as u8);
            match self.slots[slot] {
                0 => {
                    self.traces.push(Trace {
                        row,
                        action: a as u8,
                        e: 1.0,
                    });
                    self.slots[slot] = self.traces.len() as u32;
                }
                i => {
                    let t = &mut self.traces[i as usize - 1];
                    t.e = match p.traces {
                        TraceKind::Accumulating => t.e + 1.0,
                        TraceKind::Replacing => 1.0,
                    }
                }
            }
        }
        let step = p.alpha / s.rows().len() as f64 * delta;
        match next {
            // After a greedy action the traces fade; small ones are dropped. One pass
            // updates and fades each trace. Every (row, action) has one trace, so the
            // table's additions do not depend on the traces' order, and a dropped trace
            // is replaced by the last one (two index writes, not a shift of all after it).
            Some(c) if c.greedy => {
                let (decay, cutoff) = (p.gamma * p.lambda, p.cutoff);
                let mut i = 0;
                while i < self.traces.len() {
                    let t = &mut self.traces[i];
                    self.table.row_mut(t.row)[t.action as usize] += step * t.e;
                    t.e *= decay;
                    if t.e >= cutoff {
                        i += 1;
                        continue;
                    }
                    let gone = self.traces.swap_remove(i);
                    self.slots[slot(gone.row, gone.action)] = 0;
                    if let Some(moved) = self.traces.get(i) {
                        self.slots[slot(moved.row, moved.action)] = i as u32 + 1;
                    }
                }
            }
            // After an exploratory action (or the end) the past no longer leads here.
            _ => {
                for t in &self.traces {
                    self.table.row_mut(t.row)[t.action as usize] += step * t.e;
                }
                self.clear_traces();
            }
        }
    }

    fn clear_traces(&mut self) {
        for t in &self.traces {
            self.slots[slot(t.row, t.action)] = 0;
        }
        self.traces.clear();
    }

    pub fn end_episode(&mut self) {
        self.clear_traces();
    }

    /// Traces alive now.
    pub fn active_traces(&self) -> usize {
        self.traces.len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    fn learner(traces: TraceKind) -> QLambda {
        let params = QLambdaParams {
            alpha: 0.5,
            gamma: 0.9,
            lambda: 0.5,
            epsilon: 0.0,
            traces,
            cutoff: 0.01,
        };
        QLambda::new(params, QTable::new())
    }

    fn greedy(q: &QLambda, s: &Tiles) -> Choice {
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
        let a_row = q.table.visit(100);
        let b_row = q.table.visit(200);
        let (sa, sb) = (Tiles::one(a_row), Tiles::one(b_row));
        // Episode 1. δ₁ = 0; then δ₂ = 1 reaches A through e = γλ = 0.45.
        let c = greedy(&q, &sb);
        q.update(&sa, 2, 0.0, Some(c));
        q.update(&sb, 2, 1.0, None);
        assert!((q.values(&sa)[2] - 0.225).abs() < 1e-7);
        assert!((q.values(&sb)[2] - 0.5).abs() < 1e-7);
        assert_eq!(q.active_traces(), 0, "traces end with the episode");
        // Episode 2. δ₁ = 0.9·0.5 − 0.225 = 0.225 → Q(A) = 0.3375;
        // δ₂ = 1 − 0.5 = 0.5 → Q(A) += 0.5·0.5·0.45, Q(B) += 0.25.
        let c = greedy(&q, &sb);
        q.update(&sa, 2, 0.0, Some(c));
        assert!((q.values(&sa)[2] - 0.3375).abs() < 1e-7);
        q.update(&sb, 2, 1.0, None);
        assert!((q.values(&sa)[2] - 0.45).abs() < 1e-7);
        assert!((q.values(&sb)[2] - 0.75).abs() < 1e-7);
        // The other actions never moved.
        assert_eq!(q.values(&sa)[0], 0.0);
    }

    #[test]
    fn an_exploratory_action_cuts_the_traces() {
        let mut q = learner(TraceKind::Accumulating);
        let (sa, sb) = (Tiles::one(q.table.visit(1)), Tiles::one(q.table.visit(2)));
        let explore = Choice {
            action: 5,
            greedy: false,
            best: 0.0,
        };
        q.update(&sa, 2, 0.0, Some(explore));
        assert_eq!(q.active_traces(), 0);
        q.update(&sb, 5, 1.0, None);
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
            let s = Tiles::one(q.table.visit(1));
            let stay = Choice {
                action: 0,
                greedy: true,
                best: 0.0,
            };
            // Taking action 0 twice in the same state with no reward leaves e at
            // 1·γλ + 1 (accumulating) or 1 (replacing); a reward of 1 then shows e.
            q.update(&s, 0, 0.0, Some(stay));
            let before = q.values(&s)[0];
            q.update(&s, 0, 1.0 - before, None);
            let got = q.values(&s)[0] - before;
            assert!((got - 0.5 * 1.0 * want).abs() < 1e-6, "{kind:?}: {got}");
        }
    }

    #[test]
    fn traces_fade_below_the_cutoff_and_tiles_share_the_step() {
        let mut q = learner(TraceKind::Accumulating);
        let states: Vec<Tiles> = (0..10).map(|k| Tiles::one(q.table.visit(k))).collect();
        let go = Choice {
            action: 1,
            greedy: true,
            best: 0.0,
        };
        for s in &states {
            q.update(s, 1, 0.0, Some(go));
        }
        // Each update decays every trace by γλ = 0.45 once; 0.45ⁿ ≥ 0.01 only for n ≤ 5.
        assert_eq!(q.active_traces(), 5);

        let mut q = learner(TraceKind::Accumulating);
        let rows = [
            q.table.visit(1),
            q.table.visit(2),
            q.table.visit(3),
            q.table.visit(4),
        ];
        let s = Tiles::from_rows(&rows);
        q.update(&s, 3, 1.0, None);
        // Each of 4 tiles moves α/4·δ = 0.125; the state's value moves by α·δ.
        assert!((q.values(&s)[3] - 0.5).abs() < 1e-7);
        assert_eq!(q.table.row(rows[0])[3], 0.125);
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
