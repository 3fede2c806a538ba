//! The claims' tests as p-values, and Holm's correction of a family of them.
//!
//! Each test of `claims.rs` asks where a paired difference's 95 % percentile bootstrap
//! interval lies ([`Test`]). Its p-value is read off the same resamples
//! (`paired::resampled_means`, one seed): twice the share of the [`RESAMPLES`] resampled
//! means on the wrong side of the test's bound — at or above it for "below", at or
//! under it for "above", and for "within ±m" the larger of the shares beyond −m and
//! beyond +m (two one-sided tests) — capped at 1. Doubling makes it two-sided, as the
//! interval is: `p ≤ 0.05` exactly when the interval test passes, since each end of the
//! interval has 2.5 % of the resamples beyond it. A p of 0 means no resample of
//! `RESAMPLES` lay on the wrong side (p < 2 / `RESAMPLES`).

use crate::experiment::paired::{HIGH_INDEX, Interval, LOW_INDEX, RESAMPLES, resampled_means};

/// The family-wise error rate Holm's correction holds the claims' tests to.
pub const ALPHA: f64 = 0.05;

/// What a test asks of a mean paired difference.
#[derive(Copy, Clone, Debug, PartialEq)]
pub enum Test {
    /// Its interval lies wholly under the bound.
    Below(f64),
    /// Wholly over it.
    Above(f64),
    /// Wholly within ± the margin (an equivalence test).
    Within(f64),
}

impl Test {
    /// Whether the 95 % interval passes.
    pub fn passes(self, i: &Interval) -> bool {
        match self {
            Test::Below(c) => i.high < c,
            Test::Above(c) => i.low > c,
            Test::Within(m) => i.low >= -m && i.high <= m,
        }
    }

    /// The test's p-value on the per-trial differences `d` (see the module's comment).
    pub fn p_value(self, d: &[f64]) -> f64 {
        let means = resampled_means(d);
        let count = |f: &dyn Fn(f64) -> bool| means.iter().filter(|&&m| f(m)).count();
        let wrong = match self {
            Test::Below(c) => count(&|m| m >= c),
            Test::Above(c) => count(&|m| m <= c),
            Test::Within(w) => count(&|m| m < -w).max(count(&|m| m > w)),
        };
        (2.0 * wrong as f64 / RESAMPLES as f64).min(1.0)
    }

    /// The test in words, for a table.
    pub fn describe(self) -> String {
        match self {
            Test::Below(c) => format!("< {c:.0}"),
            Test::Above(c) => format!("> {c:.0}"),
            Test::Within(m) => format!("within ±{m:.0}"),
        }
    }
}

// The p-value's "2.5 % beyond each end" holds for the interval's ends as indexed.
const _: () = assert!(LOW_INDEX == RESAMPLES / 40 && HIGH_INDEX == RESAMPLES - RESAMPLES / 40 - 1);

/// One test's p-value after Holm's correction, and whether it is rejected at `alpha`.
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct Adjusted {
    pub p: f64,
    pub reject: bool,
}

/// Holm's step-down correction of a family of p-values, in their order: sorted from
/// the smallest, the i-th (from 0) of m is multiplied by m − i, each adjusted p is the
/// largest of those up to it (capped at 1), and a test is rejected when its adjusted p
/// is at most `alpha`. This holds the chance of rejecting any true null hypothesis of
/// the family to `alpha`, whatever their dependence.
pub fn holm(p: &[f64], alpha: f64) -> Vec<Adjusted> {
    let m = p.len();
    let mut order: Vec<usize> = (0..m).collect();
    order.sort_by(|&a, &b| p[a].total_cmp(&p[b]));
    let mut adjusted = vec![
        Adjusted {
            p: 1.0,
            reject: false
        };
        m
    ];
    let mut running: f64 = 0.0;
    for (i, &j) in order.iter().enumerate() {
        running = running.max(((m - i) as f64 * p[j]).min(1.0));
        adjusted[j] = Adjusted {
            p: running,
            reject: running <= alpha,
        };
    }
    adjusted
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiment::paired::bootstrap;

    #[test]
    fn holm_by_hand() {
        // Sorted: 0.005 × 4 = 0.02, 0.01 × 3 = 0.03, 0.03 × 2 = 0.06, 0.04 × 1 = 0.04,
        // which the step-down raises to 0.06. At 0.05: the two smallest are rejected.
        let a = holm(&[0.01, 0.04, 0.03, 0.005], 0.05);
        let p: Vec<f64> = a.iter().map(|a| a.p).collect();
        let expected = [0.03, 0.06, 0.06, 0.02];
        for (got, want) in p.iter().zip(expected) {
            assert!((got - want).abs() < 1e-12, "{p:?}");
        }
        let reject: Vec<bool> = a.iter().map(|a| a.reject).collect();
        assert_eq!(reject, [true, false, false, true]);
        // Uncorrected, all four would pass at 0.05; one test alone is its own p.
        assert_eq!(holm(&[0.04], 0.05)[0].p, 0.04);
        assert_eq!(holm(&[0.5, 0.9], 0.05)[1].p, 1.0, "capped at 1");
        assert!(holm(&[], 0.05).is_empty());
    }

    #[test]
    fn a_p_value_is_at_most_alpha_exactly_when_the_interval_test_passes() {
        // Differences straddling a bound by more and less: each test's p decides as its
        // interval does.
        let samples: [&[f64]; 4] = [
            &[1.0, 2.0, 3.0, 4.0, 5.0],
            &[-1.0, 2.0, 3.0, -4.0, 5.0, 0.5],
            &[-3.0, -2.0, -2.5, -0.1, 0.2, -1.0, -2.0],
            &[0.1, -0.2, 0.15, 0.05, -0.1],
        ];
        for d in samples {
            let i = bootstrap(d);
            for test in [
                Test::Below(0.0),
                Test::Above(0.0),
                Test::Above(1.0),
                Test::Within(0.3),
                Test::Within(3.0),
            ] {
                let p = test.p_value(d);
                assert!((0.0..=1.0).contains(&p));
                assert_eq!(
                    p <= ALPHA,
                    test.passes(&i),
                    "{test:?} on {d:?}: p {p}, {i:?}"
                );
            }
        }
        // All resamples above 0: "above 0" has p 0, "below 0" p 1.
        let d = [1.0, 2.0, 3.0];
        assert_eq!(Test::Above(0.0).p_value(&d), 0.0);
        assert_eq!(Test::Below(0.0).p_value(&d), 1.0);
    }
}
