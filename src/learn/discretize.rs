//! From features to table keys. The full-state baseline keys on the 9 raw integers. A
//! PCA state is the k projected coordinates cut into B bins per component over the range
//! the demonstrations span (values outside clamp to the end bins), or, as an option, tile
//! coded: N grids, each shifted by a fraction of a bin, whose tiles are summed.

use super::features::{Features, N_FEATURES};
use super::qlambda::MAX_TILINGS;

/// How projected coordinates become discrete. In configuration files it reads
/// `{ kind = "grid", bins = 10 }` or `{ kind = "tiles", tilings = 8, bins = 10 }`; binary
/// saves store it as (bins, tilings), since postcard cannot read tagged enums.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Discretization {
    /// One grid of `bins` per component.
    Grid { bins: u32 },
    /// `tilings` grids of `bins` per component, each offset by a fraction of a bin.
    Tiles { tilings: u32, bins: u32 },
}

impl Default for Discretization {
    fn default() -> Self {
        Discretization::Grid { bins: 10 }
    }
}

/// The human-readable form.
#[derive(serde::Serialize, serde::Deserialize)]
#[serde(tag = "kind", rename_all = "lowercase", deny_unknown_fields)]
enum Tagged {
    Grid { bins: u32 },
    Tiles { tilings: u32, bins: u32 },
}

impl serde::Serialize for Discretization {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        if s.is_human_readable() {
            match *self {
                Discretization::Grid { bins } => Tagged::Grid { bins },
                Discretization::Tiles { tilings, bins } => Tagged::Tiles { tilings, bins },
            }
            .serialize(s)
        } else {
            (self.bins(), self.tilings() as u32).serialize(s)
        }
    }
}

impl<'de> serde::Deserialize<'de> for Discretization {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        if d.is_human_readable() {
            Ok(match Tagged::deserialize(d)? {
                Tagged::Grid { bins } => Discretization::Grid { bins },
                Tagged::Tiles { tilings, bins } => Discretization::Tiles { tilings, bins },
            })
        } else {
            let (bins, tilings) = <(u32, u32)>::deserialize(d)?;
            Ok(Discretization::from_counts(bins, tilings))
        }
    }
}

impl Discretization {
    /// The reading closest to the authors' own code (agent-facts §2): hashed tile coding,
    /// 32 tilings (their most common number), each component cut into 10 intervals of
    /// its range (their code of 2015).
    pub const AUTHORS: Discretization = Discretization::Tiles {
        tilings: 32,
        bins: 10,
    };

    /// `bins` per component in `tilings` grids: one tiling is a plain grid. The one place
    /// that says so, for saves and for the command line.
    pub fn from_counts(bins: u32, tilings: u32) -> Discretization {
        match tilings {
            1 => Discretization::Grid { bins },
            tilings => Discretization::Tiles { tilings, bins },
        }
    }

    pub fn tilings(&self) -> usize {
        match self {
            Discretization::Grid { .. } => 1,
            Discretization::Tiles { tilings, .. } => *tilings as usize,
        }
    }

    pub fn bins(&self) -> u32 {
        match self {
            Discretization::Grid { bins } | Discretization::Tiles { bins, .. } => *bins,
        }
    }

    /// Why these settings cannot work, if they cannot.
    pub fn problem(&self) -> Option<String> {
        if self.bins() == 0 {
            return Some("bins must be at least 1".into());
        }
        let t = self.tilings();
        if t == 0 || t > MAX_TILINGS {
            return Some(format!("tilings must be 1 to {MAX_TILINGS}, not {t}"));
        }
        None
    }
}

/// An affine map from the 9 features to k coordinates: `y = rows · x + offsets`.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Linear {
    pub rows: Vec<[f64; N_FEATURES]>,
    pub offsets: Vec<f64>,
}

impl Linear {
    pub fn k(&self) -> usize {
        self.rows.len()
    }

    #[inline]
    pub fn apply(&self, f: &Features, out: &mut [f64]) {
        self.apply_row(&f.as_f64(), out);
    }

    /// [`Linear::apply`] for a row of numbers.
    #[inline]
    pub fn apply_row(&self, x: &[f64; N_FEATURES], out: &mut [f64]) {
        for ((o, row), c) in out.iter_mut().zip(&self.rows).zip(&self.offsets) {
            *o = row.iter().zip(x).map(|(w, v)| w * v).sum::<f64>() + c;
        }
    }
}

/// Turns features into the keys of the table rows that make up their state.
#[derive(Clone, Debug, PartialEq)]
pub enum Encoder {
    Full,
    Projected(Projected),
}

/// The projection folded with the bin scaling: `u = rows · x + offsets` is in bin units
/// (0 at the low end of the demonstrations' range, `bins` at the high end).
#[derive(Clone, Debug, PartialEq)]
pub struct Projected {
    to_bins: Linear,
    bins: u32,
    tilings: usize,
    /// Tiling t's shift in component i, at `i * tilings + t`, in bins: a component's
    /// shifts side by side, so that its bins in every tiling are found together.
    shifts: Vec<f64>,
    /// Where each tiling's key starts: `mix(t + 1)`.
    seeds: Vec<u64>,
}

impl Encoder {
    /// An encoder for coordinates `linear` (k of them), binned over `ranges` (the low and
    /// high ends of each coordinate over the demonstrations).
    pub fn projected(linear: &Linear, ranges: &[(f64, f64)], disc: Discretization) -> Encoder {
        assert_eq!(linear.k(), ranges.len());
        let bins = disc.bins().max(1);
        let mut to_bins = Linear {
            rows: Vec::with_capacity(linear.k()),
            offsets: Vec::with_capacity(linear.k()),
        };
        for ((row, c), &(lo, hi)) in linear.rows.iter().zip(&linear.offsets).zip(ranges) {
            let width = (hi - lo) / bins as f64;
            if !(width.is_finite() && width > 0.0) {
                // A coordinate the demonstrations never vary: one bin.
                to_bins.rows.push([0.0; N_FEATURES]);
                to_bins.offsets.push(0.0);
            } else {
                to_bins.rows.push(row.map(|w| w / width));
                to_bins.offsets.push((c - lo) / width);
            }
        }
        let tilings = disc.tilings().clamp(1, MAX_TILINGS);
        // Tiling t is shifted by t·(2i+1)/N of a bin in component i, Sutton's asymmetric
        // offsets (N the tilings; none for a plain grid).
        let shifts = (0..N_FEATURES)
            .flat_map(|i| {
                (0..tilings).map(move |t| ((t * (2 * i + 1)) % tilings) as f64 / tilings as f64)
            })
            .collect();
        Encoder::Projected(Projected {
            to_bins,
            bins,
            tilings,
            shifts,
            seeds: (0..tilings).map(|t| mix(t as u64 + 1)).collect(),
        })
    }

    /// How many keys (tiles) a state has.
    pub fn tilings(&self) -> usize {
        match self {
            Encoder::Full => 1,
            Encoder::Projected(p) => p.tilings,
        }
    }

    /// Write the keys of `f`'s tiles into `out`; returns how many.
    #[inline]
    pub fn keys(&self, f: &Features, out: &mut [u64; MAX_TILINGS]) -> usize {
        match self {
            Encoder::Full => {
                out[0] = f.key();
                1
            }
            Encoder::Projected(p) => {
                let mut u = [0.0; N_FEATURES];
                let k = p.to_bins.k();
                p.to_bins.apply(f, &mut u[..k]);
                // Tiling t's key is mix(t + 1) mixed with its bin in each component in
                // turn; built component by component, all tilings at once.
                let keys = &mut out[..p.tilings];
                keys.copy_from_slice(&p.seeds);
                let mut bins = [0u32; MAX_TILINGS];
                for (i, &ui) in u[..k].iter().enumerate() {
                    p.bins_of(ui, i, &mut bins[..keys.len()]);
                    for (h, &b) in keys.iter_mut().zip(&bins) {
                        *h = mix(*h ^ b as u64);
                    }
                }
                p.tilings
            }
        }
    }

    /// The cell of the first tiling, per component, for display.
    pub fn cell(&self, f: &Features) -> Vec<u32> {
        match self {
            Encoder::Full => f.0.iter().map(|&v| v as u32).collect(),
            Encoder::Projected(p) => {
                let k = p.to_bins.k();
                let mut u = [0.0; N_FEATURES];
                p.to_bins.apply(f, &mut u[..k]);
                (0..k).map(|i| p.bin(u[i], 0, i)).collect()
            }
        }
    }
}

impl Projected {
    /// The bin of coordinate `i` (in bin units) in tiling `t`; a shifted grid has one
    /// more bin so that the whole range stays covered. The conversion to an integer is
    /// the floor clamped at 0: it truncates, and saturates below 0 and for NaN.
    #[inline(always)]
    fn bin(&self, u: f64, t: usize, i: usize) -> u32 {
        if self.tilings == 1 {
            return (u as u32).min(self.bins - 1);
        }
        clamped(u + self.shifts[i * self.tilings + t], self.bins)
    }

    /// [`Projected::bin`] of coordinate `i` in every tiling, into `out`.
    #[inline(always)]
    fn bins_of(&self, u: f64, i: usize, out: &mut [u32]) {
        if self.tilings == 1 {
            out[0] = self.bin(u, 0, i);
            return;
        }
        let shifts = &self.shifts[i * self.tilings..(i + 1) * self.tilings];
        for (b, &shift) in out.iter_mut().zip(shifts) {
            *b = clamped(u + shift, self.bins);
        }
    }
}

/// `(x as u32).min(top)`, clamped as a float first so that a vector of them converts
/// at once: NaN and everything below 0 give 0, everything from `top` up gives `top`.
#[inline(always)]
fn clamped(x: f64, top: u32) -> u32 {
    x.max(0.0).min(top as f64) as u32
}

/// A 64-bit mixer (SplitMix64's finalizer) to combine bin indices into one key.
#[inline(always)]
fn mix(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9e37_79b9_7f4a_7c15);
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// One coordinate: the value of feature 3 (direction), ranging 0..=8 in the demos.
    fn direction_only(disc: Discretization) -> Encoder {
        let mut row = [0.0; N_FEATURES];
        row[3] = 1.0;
        let linear = Linear {
            rows: vec![row],
            offsets: vec![0.0],
        };
        Encoder::projected(&linear, &[(0.0, 8.0)], disc)
    }

    fn with_direction(d: u8) -> Features {
        let mut f = Features::default();
        f.0[3] = d;
        f
    }

    #[test]
    fn a_grid_cuts_the_demonstrated_range_into_bins_and_clamps() {
        let e = direction_only(Discretization::Grid { bins: 4 });
        let cells: Vec<u32> = (0..=8).map(|d| e.cell(&with_direction(d))[0]).collect();
        assert_eq!(
            cells,
            vec![0, 0, 1, 1, 2, 2, 3, 3, 3],
            "the top value clamps into bin 3"
        );
        let mut keys = [0; MAX_TILINGS];
        let key = |d| {
            let mut k = [0; MAX_TILINGS];
            e.keys(&with_direction(d), &mut k);
            k[0]
        };
        assert_eq!(key(0), key(1));
        assert_ne!(key(1), key(2));
        assert_eq!(e.keys(&with_direction(20), &mut keys), 1);
        assert_eq!(keys[0], key(8), "beyond the range clamps to the end bin");
    }

    proptest::proptest! {
        /// A bin is the floor of the shifted coordinate, clamped to the grid, whatever the
        /// coordinate: below the range, beyond it, infinite or NaN.
        #[test]
        fn a_bin_is_the_clamped_floor_of_the_shifted_coordinate(
            u in proptest::prop_oneof![
                -20.0f64..20.0,
                proptest::num::f64::ANY,
                proptest::sample::select(vec![-1.0, -0.0, 0.0, 0.5, 1.0, 9.0, 10.0, 11.0]),
            ],
            tilings in proptest::sample::select(vec![1usize, 3, 32, 64]),
            t in 0usize..64,
            i in 0usize..N_FEATURES,
        ) {
            let t = t % tilings;
            let disc = Discretization::from_counts(10, tilings as u32);
            let Encoder::Projected(p) = direction_only(disc) else { unreachable!() };
            let shift = ((t * (2 * i + 1)) % tilings) as f64 / tilings as f64;
            let top = if tilings == 1 { 9 } else { 10 };
            let want = ((u + shift).floor().max(0.0) as u32).min(top);
            proptest::prop_assert_eq!(p.bin(u, t, i), want);
        }

        /// Keys built component by component are each tiling's own chain: mix(t + 1),
        /// then mixed with its bin in each component in turn (the keys of every saved
        /// table).
        #[test]
        fn a_key_chains_its_tilings_bins(
            features in proptest::array::uniform9(0u8..=255),
            weights in proptest::collection::vec(-3.0f64..3.0, N_FEATURES * N_FEATURES),
            k in 1usize..=N_FEATURES,
            tilings in proptest::sample::select(vec![1usize, 3, 32, 64]),
        ) {
            let linear = Linear {
                rows: (0..k)
                    .map(|c| std::array::from_fn(|i| weights[c * N_FEATURES + i]))
                    .collect(),
                offsets: vec![0.5; k],
            };
            let ranges = vec![(-40.0, 60.0); k];
            let disc = Discretization::from_counts(10, tilings as u32);
            let e = Encoder::projected(&linear, &ranges, disc);
            let Encoder::Projected(p) = &e else { unreachable!() };
            let f = Features(features);
            let mut u = [0.0; N_FEATURES];
            p.to_bins.apply(&f, &mut u[..k]);
            let mut keys = [0; MAX_TILINGS];
            proptest::prop_assert_eq!(e.keys(&f, &mut keys), tilings);
            for (t, &key) in keys[..tilings].iter().enumerate() {
                let want = (0..k).fold(mix(t as u64 + 1), |h, i| mix(h ^ p.bin(u[i], t, i) as u64));
                proptest::prop_assert_eq!(key, want, "tiling {}", t);
            }
        }
    }

    #[test]
    fn tilings_are_offset_so_neighbours_share_some_tiles() {
        let e = direction_only(Discretization::Tiles {
            tilings: 4,
            bins: 2,
        });
        let keys = |d| {
            let mut k = [0; MAX_TILINGS];
            assert_eq!(e.keys(&with_direction(d), &mut k), 4);
            k
        };
        let (a, b, far) = (keys(3), keys(4), keys(8));
        let shared =
            |x: [u64; MAX_TILINGS], y: [u64; MAX_TILINGS]| (0..4).filter(|&t| x[t] == y[t]).count();
        assert!(shared(a, b) > 0 && shared(a, b) < 4, "{}", shared(a, b));
        assert_eq!(shared(a, far), 0);
        assert_eq!(shared(a, keys(3)), 4);
    }

    #[test]
    fn one_tiling_is_a_grid_and_more_are_tiles() {
        assert_eq!(
            Discretization::from_counts(7, 1),
            Discretization::Grid { bins: 7 }
        );
        assert_eq!(
            Discretization::from_counts(10, 32),
            Discretization::Tiles {
                tilings: 32,
                bins: 10
            }
        );
    }

    #[test]
    fn it_reads_as_a_tagged_table_and_saves_as_two_numbers() {
        let d: Discretization = toml::from_str("kind = \"tiles\"\ntilings = 8\nbins = 4").unwrap();
        assert_eq!(
            d,
            Discretization::Tiles {
                tilings: 8,
                bins: 4
            }
        );
        assert!(toml::from_str::<Discretization>("kind = \"grid\"\nbins = 4\nextra = 1").is_err());
        for d in [
            Discretization::Grid { bins: 7 },
            Discretization::Tiles {
                tilings: 3,
                bins: 5,
            },
        ] {
            let bytes = postcard::to_allocvec(&d).unwrap();
            assert_eq!(postcard::from_bytes::<Discretization>(&bytes).unwrap(), d);
            let text = toml::to_string(&d).unwrap();
            assert_eq!(toml::from_str::<Discretization>(&text).unwrap(), d);
        }
    }

    #[test]
    fn a_constant_coordinate_is_one_bin_and_the_full_state_keys_on_raw_values() {
        let linear = Linear {
            rows: vec![[1.0; N_FEATURES]],
            offsets: vec![0.0],
        };
        let e = Encoder::projected(&linear, &[(5.0, 5.0)], Discretization::default());
        assert_eq!(e.cell(&with_direction(7)), vec![0]);
        let mut k = [0; MAX_TILINGS];
        assert_eq!(Encoder::Full.keys(&with_direction(7), &mut k), 1);
        assert_eq!(k[0], with_direction(7).key());
        assert!(
            Discretization::Tiles {
                tilings: 0,
                bins: 3
            }
            .problem()
            .is_some()
        );
        assert!(Discretization::Grid { bins: 0 }.problem().is_some());
        assert!(Discretization::default().problem().is_none());
    }
}
