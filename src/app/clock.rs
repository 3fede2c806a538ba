//! Real-time pacing of the simulation: a fixed step with bounded catch-up.
//!
//! The world only knows ticks; this maps wall time to them. After a stall (a slow
//! frame, a suspended process) at most [`MAX_CATCH_UP`] ticks are played at once and
//! the rest are dropped, so the game slows down rather than racing ahead.

use std::time::{Duration, Instant};

/// Ticks per second of real time at 1× speed, the benchmark's display rate.
pub const TICKS_PER_SECOND: f64 = 24.0;
/// Most ticks played for one wake-up.
pub const MAX_CATCH_UP: u32 = 4;

/// The speeds offered, slowest first.
pub const SPEEDS: [f64; 7] = [0.25, 0.5, 0.75, 1.0, 1.25, 1.5, 2.0];
/// Index of 1× in [`SPEEDS`].
pub const NORMAL_SPEED: usize = 3;

#[derive(Clone, Debug)]
pub struct TickClock {
    period: Duration,
    next: Instant,
}

impl TickClock {
    /// A clock whose first tick is due one period after `now`.
    pub fn new(speed: f64, now: Instant) -> TickClock {
        let period = period_at(speed);
        TickClock {
            period,
            next: now + period,
        }
    }

    /// Change the speed; the next tick is due one new period from `now`.
    pub fn set_speed(&mut self, speed: f64, now: Instant) {
        self.period = period_at(speed);
        self.next = now + self.period;
    }

    /// Start counting afresh from `now` (after a pause).
    pub fn restart(&mut self, now: Instant) {
        self.next = now + self.period;
    }

    /// How many ticks to play at `now`.
    pub fn due(&mut self, now: Instant) -> u32 {
        let mut n = 0;
        while now >= self.next && n < MAX_CATCH_UP {
            self.next += self.period;
            n += 1;
        }
        if now >= self.next {
            // Too far behind: drop the backlog.
            self.next = now + self.period;
        }
        n
    }

    /// How long until the next tick is due.
    pub fn until_next(&self, now: Instant) -> Duration {
        self.next.saturating_duration_since(now)
    }
}

fn period_at(speed: f64) -> Duration {
    Duration::from_secs_f64(1.0 / (TICKS_PER_SECOND * speed))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_follow_wall_time_and_a_stall_is_not_replayed_in_full() {
        let t0 = Instant::now();
        let mut clock = TickClock::new(1.0, t0);
        assert_eq!(clock.due(t0), 0);
        assert_eq!(clock.due(t0 + Duration::from_millis(42)), 1);
        assert_eq!(clock.due(t0 + Duration::from_millis(1000)), MAX_CATCH_UP);
        // The backlog was dropped: the next tick is a period away.
        let after = t0 + Duration::from_millis(1000);
        assert!(clock.until_next(after) <= Duration::from_millis(42));
        assert_eq!(clock.due(after + Duration::from_millis(10)), 0);
    }

    #[test]
    fn a_second_at_double_speed_is_48_ticks() {
        let t0 = Instant::now();
        let mut clock = TickClock::new(2.0, t0);
        let ticks: u32 = (1..=100)
            .map(|i| clock.due(t0 + Duration::from_millis(10 * i)))
            .sum();
        assert_eq!(ticks, 48);
    }
}
