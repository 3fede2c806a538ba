//! Principal component analysis of the 9 state features (the paper's §3): fit a basis on
//! demonstrated states, then project each tick's features onto its first k components.
//!
//! The basis is reproducible: components are sorted by variance (ties by the order the
//! eigensolver returns them), and each is signed so its largest loading is positive.

use std::path::Path;

use nalgebra::{DMatrix, SymmetricEigen};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::files::{self, FileError, Kind};
use crate::learn::discretize::Linear;
use crate::learn::features::N_FEATURES;

const N: usize = N_FEATURES;

const KIND: Kind = Kind {
    tag: *b"PCA ",
    version: 1,
    name: "PCA basis",
};

/// How each feature is scaled after centring, before the covariance is taken.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Scaling {
    /// Divide by the standard deviation (z-scores), as Curran's libpca `do_normalize`.
    #[default]
    Standard,
    /// Divide by the range, max − min.
    Range,
    /// Centre only.
    None,
}

impl Scaling {
    pub const ALL: [Scaling; 3] = [Scaling::Standard, Scaling::Range, Scaling::None];

    pub fn name(self) -> &'static str {
        match self {
            Scaling::Standard => "standard",
            Scaling::Range => "range",
            Scaling::None => "none",
        }
    }

    pub fn parse(s: &str) -> Option<Scaling> {
        Scaling::ALL.into_iter().find(|m| m.name() == s)
    }
}

/// Which directions a space projects on.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Projection {
    /// The principal components, in order of variance.
    #[default]
    Pca,
    /// Random orthonormal directions in the same scaled space (Liu et al.'s compressive
    /// reinforcement learning), drawn from the trial's seed.
    Random,
}

/// Why a basis could not be fitted.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum PcaError {
    #[error("PCA needs at least 2 samples, got {0}")]
    TooFewSamples(usize),
    #[error("sample {0} holds a value that is not a finite number")]
    NotFinite(usize),
}

/// A fitted basis.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Pca {
    pub scaling: Scaling,
    pub mean: [f64; N],
    /// What each centred feature is divided by (1 for a feature that never changes).
    pub scale: [f64; N],
    /// Row i is component i, in order of decreasing variance.
    pub components: [[f64; N]; N],
    /// The variance along each component (the covariance's eigenvalues).
    pub variances: [f64; N],
    /// How many samples it was fitted on.
    pub samples: usize,
    /// What the samples were (a demonstration set's name, file names); empty if unknown.
    pub source: String,
}

impl Pca {
    /// Fit on `samples` (one row of features each): centre, scale, and take the
    /// eigenvectors of the sample covariance (divided by n − 1).
    pub fn fit(samples: &[[f64; N]], scaling: Scaling) -> Result<Pca, PcaError> {
        let n = samples.len();
        if n < 2 {
            return Err(PcaError::TooFewSamples(n));
        }
        if let Some(i) = samples
            .iter()
            .position(|r| r.iter().any(|v| !v.is_finite()))
        {
            return Err(PcaError::NotFinite(i));
        }
        let (mean, scale, constant) = centre_and_scale(samples, scaling);
        let mut components = [[0.0; N]; N];
        let mut variances = [0.0; N];
        for (i, (variance, v)) in principal_axes(samples, &mean, &scale, &constant)
            .into_iter()
            .enumerate()
        {
            variances[i] = variance;
            // Signed so the largest loading (the first of equals) is positive.
            let top = (1..N).fold(0, |t, j| if v[j].abs() > v[t].abs() { j } else { t });
            let sign = if v[top] < 0.0 { -1.0 } else { 1.0 };
            components[i] = v.map(|x| x * sign);
        }
        Ok(Pca {
            scaling,
            mean,
            scale,
            components,
            variances,
            samples: n,
            source: String::new(),
        })
    }

    /// The share of the total variance each component carries (all 0 if there is none).
    pub fn explained_ratio(&self) -> [f64; N] {
        let total: f64 = self.variances.iter().sum();
        if total > 0.0 {
            self.variances.map(|v| v / total)
        } else {
            [0.0; N]
        }
    }

    /// The first `k` (at most 9) components as one affine map of the raw features, the
    /// centring and scaling folded in. The one projection: training (folded once more
    /// with the bins, `discretize.rs`), the agent's view and the numpy test all run it.
    pub fn linear(&self, k: usize) -> Linear {
        let rows: Vec<[f64; N]> = self.components[..k.min(N)]
            .iter()
            .map(|w| std::array::from_fn(|j| w[j] / self.scale[j]))
            .collect();
        let offsets = rows
            .iter()
            .map(|r| -r.iter().zip(&self.mean).map(|(w, m)| w * m).sum::<f64>())
            .collect();
        Linear { rows, offsets }
    }

    /// The smallest and largest value of each of the first `k` coordinates over
    /// `samples` (`(+∞, −∞)` each if there are none).
    pub fn ranges(&self, samples: &[[f64; N]], k: usize) -> Vec<(f64, f64)> {
        let linear = self.linear(k);
        let mut range = vec![(f64::INFINITY, f64::NEG_INFINITY); linear.k()];
        let mut out = [0.0; N];
        for x in samples {
            linear.apply_row(x, &mut out[..linear.k()]);
            for (r, &v) in range.iter_mut().zip(&out) {
                *r = (r.0.min(v), r.1.max(v));
            }
        }
        range
    }

    /// The same centring and scaling with random orthonormal directions in place of the
    /// principal components, drawn from `seed` (Gaussian vectors, orthonormalized in
    /// order, so the first k of them are k random directions); each direction's variance
    /// over `samples`, for display.
    pub fn random_directions(&self, samples: &[[f64; N]], seed: u64) -> Pca {
        let mut rng = ChaCha8Rng::seed_from_u64(seed ^ 0x007a_6d0d_1ec7);
        let mut components = [[0.0; N]; N];
        let mut i = 0;
        while i < N {
            let mut v: [f64; N] = std::array::from_fn(|_| gaussian(&mut rng));
            for done in &components[..i] {
                let dot: f64 = v.iter().zip(done).map(|(a, b)| a * b).sum();
                for (x, d) in v.iter_mut().zip(done) {
                    *x -= dot * d;
                }
            }
            let norm = v.iter().map(|x| x * x).sum::<f64>().sqrt();
            // A draw (almost) in the span of the others is drawn again.
            if norm > 1e-6 {
                components[i] = v.map(|x| x / norm);
                i += 1;
            }
        }
        let source = format!("random directions (seed {seed}), scaled as {}", self.source);
        self.with_directions(components, samples, source)
    }

    /// The same centring and scaling with the identity for directions: direction i is
    /// feature i, scaled (z-scored under [`Scaling::Standard`]) and nothing else; each
    /// one's variance over `samples`, for display.
    pub fn identity(&self, samples: &[[f64; N]]) -> Pca {
        let components = std::array::from_fn(|i| std::array::from_fn(|j| f64::from(i == j)));
        let source = format!("the 9 variables, scaled as {}", self.source);
        self.with_directions(components, samples, source)
    }

    /// This centring and scaling with `components` for directions, and each one's
    /// variance over `samples`.
    fn with_directions(
        &self,
        components: [[f64; N]; N],
        samples: &[[f64; N]],
        source: String,
    ) -> Pca {
        let mut out = Pca {
            components,
            variances: [0.0; N],
            source,
            ..self.clone()
        };
        let linear = out.linear(N);
        let n = samples.len().max(2) as f64;
        let mut y = [0.0; N];
        for x in samples {
            linear.apply_row(x, &mut y);
            for (v, yi) in out.variances.iter_mut().zip(y) {
                *v += yi * yi / (n - 1.0);
            }
        }
        out
    }

    pub fn save(&self, path: &Path) -> Result<(), FileError> {
        files::save(path, KIND, self)
    }

    pub fn load(path: &Path) -> Result<Pca, FileError> {
        files::load(path, KIND).map(|(_, pca)| pca)
    }
}

/// A standard normal draw (Box–Muller).
fn gaussian(rng: &mut ChaCha8Rng) -> f64 {
    let u: f64 = 1.0 - rng.random::<f64>();
    let v: f64 = rng.random();
    (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()
}

/// Each feature's mean and scale, and whether it never changes. A constant feature is
/// centred exactly (its mean is its value, so no round-off is left to divide by a zero
/// spread) and left unscaled.
fn centre_and_scale(samples: &[[f64; N]], scaling: Scaling) -> ([f64; N], [f64; N], [bool; N]) {
    let (mut lo, mut hi, mut sum) = ([f64::INFINITY; N], [f64::NEG_INFINITY; N], [0.0; N]);
    for row in samples {
        for j in 0..N {
            lo[j] = lo[j].min(row[j]);
            hi[j] = hi[j].max(row[j]);
            sum[j] += row[j];
        }
    }
    let n = samples.len() as f64;
    let constant: [bool; N] = std::array::from_fn(|j| lo[j] == hi[j]);
    let mean: [f64; N] = std::array::from_fn(|j| if constant[j] { lo[j] } else { sum[j] / n });
    let mut scale = match scaling {
        Scaling::Standard => {
            let mut sq = [0.0; N];
            for row in samples {
                for j in 0..N {
                    sq[j] += (row[j] - mean[j]).powi(2);
                }
            }
            sq.map(|s| (s / (n - 1.0)).sqrt())
        }
        Scaling::Range => std::array::from_fn(|j| hi[j] - lo[j]),
        Scaling::None => [1.0; N],
    };
    for j in 0..N {
        if constant[j] {
            scale[j] = 1.0;
        }
    }
    (mean, scale, constant)
}

/// The eigenpairs (variance, unit vector) of the scaled samples' covariance, by
/// decreasing variance. Only the features that vary enter the eigenproblem; each
/// constant one gets its own axis with exactly zero variance, last, so no round-off of
/// theirs reaches the other components.
fn principal_axes(
    samples: &[[f64; N]],
    mean: &[f64; N],
    scale: &[f64; N],
    constant: &[bool; N],
) -> Vec<(f64, [f64; N])> {
    let live: Vec<usize> = (0..N).filter(|&j| !constant[j]).collect();
    let m = live.len();
    let mut cov = DMatrix::<f64>::zeros(m, m);
    let mut z = [0.0; N];
    for row in samples {
        for (z, &j) in z.iter_mut().zip(&live) {
            *z = (row[j] - mean[j]) / scale[j];
        }
        for a in 0..m {
            for b in a..m {
                cov[(a, b)] += z[a] * z[b];
            }
        }
    }
    let n = samples.len() as f64;
    for a in 0..m {
        for b in a..m {
            cov[(a, b)] /= n - 1.0;
            cov[(b, a)] = cov[(a, b)];
        }
    }
    let mut axes: Vec<(f64, [f64; N])> = Vec::with_capacity(N);
    if m > 0 {
        let eigen = SymmetricEigen::new(cov);
        for c in 0..m {
            let mut v = [0.0; N];
            for (a, &j) in live.iter().enumerate() {
                v[j] = eigen.eigenvectors[(a, c)];
            }
            // Round-off can leave a zero eigenvalue slightly negative.
            axes.push((eigen.eigenvalues[c].max(0.0), v));
        }
    }
    // A stable sort keeps equal variances in the solver's (deterministic) order.
    axes.sort_by(|a, b| b.0.total_cmp(&a.0));
    axes.extend((0..N).filter(|&j| constant[j]).map(|j| {
        let mut v = [0.0; N];
        v[j] = 1.0;
        (0.0, v)
    }));
    axes
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn random_directions_are_orthonormal_and_seeded_and_both_they_and_identity_keep_the_scaling() {
        let samples: Vec<[f64; N]> = (0..50)
            .map(|i| std::array::from_fn(|j| ((i * (j + 3)) % 7) as f64 + j as f64))
            .collect();
        let pca = Pca::fit(&samples, Scaling::Standard).unwrap();
        let a = pca.random_directions(&samples, 1);
        for i in 0..N {
            for j in 0..N {
                let dot: f64 = (0..N)
                    .map(|c| a.components[i][c] * a.components[j][c])
                    .sum();
                let want = if i == j { 1.0 } else { 0.0 };
                assert!((dot - want).abs() < 1e-9, "({i}, {j}): {dot}");
            }
        }
        assert_eq!((a.mean, a.scale), (pca.mean, pca.scale));
        assert_eq!(a, pca.random_directions(&samples, 1), "the seed fixes them");
        let b = pca.random_directions(&samples, 2);
        assert_ne!(a.components, b.components);
        assert_ne!(a.components, pca.components);
        // z-scored features: the total variance is the same along any orthonormal basis.
        let total = |p: &Pca| p.variances.iter().sum::<f64>();
        assert!((total(&a) - total(&pca)).abs() < 1e-6 * total(&pca));
        // The identity directions: each feature z-scored, variance 1 (0 if constant).
        let identity = pca.identity(&samples);
        assert_eq!((identity.mean, identity.scale), (pca.mean, pca.scale));
        for (j, v) in identity.variances.iter().enumerate() {
            let constant = samples.iter().all(|r| r[j] == samples[0][j]);
            let want = if constant { 0.0 } else { 1.0 };
            assert!((v - want).abs() < 1e-9, "{j}: {v}");
        }
    }
}
