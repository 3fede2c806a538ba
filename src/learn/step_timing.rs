//! Where a training step's time goes. Built with the `step-timing` feature, the training
//! loop reads the processor's time-stamp counter between the parts of a step and adds
//! the cycles up here (over every thread that trains), and `mario-pca bench` reports
//! them per step. Without the feature nothing is read and every call here compiles to
//! nothing. The only clock the learning layer reads (the counter, and once the system
//! clock to learn the counter's rate), and only in that build; it changes no result.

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

/// Each part's key in `bench --json` and its name in `bench`'s report, in [`Part`]'s order.
pub const NAMES: [(&str, &str); PARTS] = [
    ("engine", "engine and features"),
    ("state", "next state"),
    ("fetch", "fetch, Q(s, a)"),
    ("values", "next values"),
    ("choose", "choose"),
    ("update", "update"),
];

/// Nanoseconds a step in each part, in [`Part`]'s order, the counter's own reads included.
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct StepParts(pub [f64; PARTS]);

impl serde::Serialize for StepParts {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_map(NAMES.iter().map(|&(key, _)| key).zip(self.0))
    }
}

#[cfg(feature = "step-timing")]
mod counters {
    use std::sync::OnceLock;
    use std::sync::atomic::{AtomicU64, Ordering::Relaxed};
    use std::time::{Duration, Instant};

    use super::{PARTS, Part, StepParts};

    #[cfg(not(target_arch = "x86_64"))]
    compile_error!("step-timing reads the x86-64 time-stamp counter");

    static CYCLES: [AtomicU64; PARTS] = [const { AtomicU64::new(0) }; PARTS];
    static STEPS: AtomicU64 = AtomicU64::new(0);

    /// The time-stamp counter.
    fn now() -> u64 {
        // SAFETY: reading the time-stamp counter has no preconditions on x86-64.
        unsafe { std::arch::x86_64::_rdtsc() }
    }

    /// Counter ticks a nanosecond, measured once, over a tenth of a second.
    fn ticks_per_ns() -> f64 {
        static RATE: OnceLock<f64> = OnceLock::new();
        *RATE.get_or_init(|| {
            let (clock, start) = (Instant::now(), now());
            std::thread::sleep(Duration::from_millis(100));
            (now() - start) as f64 / clock.elapsed().as_nanos() as f64
        })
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

    /// Where the steps timed since the last call went; the counters start again at 0.
    pub fn take() -> Option<StepParts> {
        let per_step = ticks_per_ns() * STEPS.swap(0, Relaxed).max(1) as f64;
        Some(StepParts(std::array::from_fn(|i| {
            CYCLES[i].swap(0, Relaxed) as f64 / per_step
        })))
    }
}

#[cfg(not(feature = "step-timing"))]
mod counters {
    use super::{Part, StepParts};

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

    pub fn take() -> Option<StepParts> {
        None
    }
}

pub use counters::{Lap, take};

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn step_parts_are_named_in_the_order_the_loop_runs_them() {
        let json = serde_json::to_string(&StepParts([1.0, 2.0, 3.0, 4.0, 5.0, 6.5])).unwrap();
        assert_eq!(
            json,
            r#"{"engine":1.0,"state":2.0,"fetch":3.0,"values":4.0,"choose":5.0,"update":6.5}"#
        );
        assert_eq!(NAMES[Part::Values as usize].1, "next values");
    }
}
