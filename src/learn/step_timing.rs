//! Where a training step's time goes. Built with the `step-timing` feature, the training
//! loop reads the processor's time-stamp counter between the parts of a step and adds
//! the cycles up here (over every thread that trains), and `mario-pca bench` reports
//! them per step. Without the feature nothing is read and every call here compiles to
//! nothing. The only clock the learning layer reads, and only in that build; it changes
//! no result.

/// The parts of a training step, in the order the loop runs them.
#[derive(Copy, Clone, Debug)]
pub enum Part {
    /// The engine's tick and the features.
    Engine,
    /// The next state: the state cache, and for a state met for the first time its keys
    /// and rows.
    State,
    /// Asking for the next state's rows, and reading Q(s, a) meanwhile.
    Fetch,
    /// The next state's action values.
    Values,
    /// Choosing the next action.
    Choose,
    /// The Q(λ) update.
    Update,
}

pub const PARTS: usize = Part::Update as usize + 1;

/// Cycles spent in each part since the last [`take`], and the steps timed.
#[derive(Copy, Clone, Debug)]
pub struct Cycles {
    pub parts: [u64; PARTS],
    pub steps: u64,
}

#[cfg(feature = "step-timing")]
mod counters {
    use std::sync::atomic::{AtomicU64, Ordering::Relaxed};

    use super::{Cycles, PARTS, Part};

    #[cfg(not(target_arch = "x86_64"))]
    compile_error!("step-timing reads the x86-64 time-stamp counter");

    static CYCLES: [AtomicU64; PARTS] = [const { AtomicU64::new(0) }; PARTS];
    static STEPS: AtomicU64 = AtomicU64::new(0);

    /// The time-stamp counter.
    pub fn now() -> u64 {
        // SAFETY: reading the time-stamp counter has no preconditions on x86-64.
        unsafe { std::arch::x86_64::_rdtsc() }
    }

    /// A step being timed: the counter when its current part began.
    pub struct Lap(u64);

    impl Lap {
        pub fn start() -> Lap {
            Lap(now())
        }

        /// The part that has just ended.
        pub fn mark(&mut self, part: Part) {
            let t = now();
            CYCLES[part as usize].fetch_add(t - self.0, Relaxed);
            self.0 = t;
        }

        /// The step is over. An episode's last step, which ends in the engine part, is
        /// neither marked nor counted.
        pub fn step_done(&self) {
            STEPS.fetch_add(1, Relaxed);
        }
    }

    pub fn take() -> Option<Cycles> {
        Some(Cycles {
            parts: std::array::from_fn(|i| CYCLES[i].swap(0, Relaxed)),
            steps: STEPS.swap(0, Relaxed),
        })
    }
}

#[cfg(not(feature = "step-timing"))]
mod counters {
    use super::{Cycles, Part};

    pub struct Lap;

    impl Lap {
        #[inline(always)]
        pub fn start() -> Lap {
            Lap
        }

        #[inline(always)]
        pub fn mark(&mut self, _: Part) {}

        #[inline(always)]
        pub fn step_done(&self) {}
    }

    pub fn take() -> Option<Cycles> {
        None
    }

    pub fn now() -> u64 {
        0
    }
}

pub use counters::{Lap, now, take};
