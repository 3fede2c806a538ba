//! `java.util.Random`, bit for bit: the 48-bit linear congruential generator of the JDK
//! (same algorithm in every version up to at least 17, which the reference runs used).
//!
//! The level generator draws from four of these; porting it draw for draw is what makes a
//! seed give the same level as in the benchmark.

const MULTIPLIER: u64 = 0x5_DEEC_E66D;
const INCREMENT: u64 = 0xB;
const MASK: u64 = (1 << 48) - 1;

#[derive(Clone, Debug)]
pub struct JavaRandom {
    state: u64,
    /// The second value of the last polar-method pair, handed out by the next `next_gaussian`.
    spare_gaussian: Option<f64>,
}

impl JavaRandom {
    pub fn new(seed: i64) -> JavaRandom {
        let mut r = JavaRandom {
            state: 0,
            spare_gaussian: None,
        };
        r.set_seed(seed);
        r
    }

    /// Reset as `setSeed` does: the seed is scrambled and the cached Gaussian forgotten.
    pub fn set_seed(&mut self, seed: i64) {
        self.state = (seed as u64 ^ MULTIPLIER) & MASK;
        self.spare_gaussian = None;
    }

    /// The top `bits` (1..=32) of the next state, as a signed 32-bit value.
    fn next(&mut self, bits: u32) -> i32 {
        self.state = self.state.wrapping_mul(MULTIPLIER).wrapping_add(INCREMENT) & MASK;
        (self.state >> (48 - bits)) as u32 as i32
    }

    /// Uniform over all 2³² `i32` values.
    pub fn next_int(&mut self) -> i32 {
        self.next(32)
    }

    /// Uniform over `0..bound`. Like Java, a bound ≤ 0 is a caller bug.
    pub fn next_int_below(&mut self, bound: i32) -> i32 {
        assert!(bound > 0, "bound must be positive, got {bound}");
        if bound & bound.wrapping_neg() == bound {
            // A power of two: take the high bits, which are the better ones in an LCG.
            return ((bound as i64 * self.next(31) as i64) >> 31) as i32;
        }
        loop {
            let bits = self.next(31);
            let value = bits % bound;
            // Reject the last, incomplete block of `bound` values (Java detects it by the
            // sum overflowing).
            if bits.wrapping_sub(value).wrapping_add(bound - 1) >= 0 {
                return value;
            }
        }
    }

    pub fn next_boolean(&mut self) -> bool {
        self.next(1) != 0
    }

    /// Uniform over [0, 1) with 53 random bits.
    pub fn next_double(&mut self) -> f64 {
        let high = (self.next(26) as i64) << 27;
        let low = self.next(27) as i64;
        (high + low) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// Standard normal, by the polar method; values come in pairs and the second is cached.
    pub fn next_gaussian(&mut self) -> f64 {
        if let Some(spare) = self.spare_gaussian.take() {
            return spare;
        }
        loop {
            let v1 = 2.0 * self.next_double() - 1.0;
            let v2 = 2.0 * self.next_double() - 1.0;
            let s = v1 * v1 + v2 * v2;
            if s < 1.0 && s != 0.0 {
                let multiplier = (-2.0 * strict_ln(s) / s).sqrt();
                self.spare_gaussian = Some(v2 * multiplier);
                return v1 * multiplier;
            }
        }
    }
}

/// Natural logarithm as Java's `StrictMath.log` computes it (the fdlibm algorithm), for
/// positive normal `x`. The platform `ln` differs from it in the last bit for a few percent of
/// inputs, which would change the Gaussians and so where creatures are placed.
fn strict_ln(x: f64) -> f64 {
    const LN2_HI: f64 = f64::from_bits(0x3fe6_2e42_fee0_0000);
    const LN2_LO: f64 = f64::from_bits(0x3dea_39ef_3579_3c76);
    const LG: [f64; 7] = [
        f64::from_bits(0x3fe5_5555_5555_5593),
        f64::from_bits(0x3fd9_9999_9997_fa04),
        f64::from_bits(0x3fd2_4924_9422_9359),
        f64::from_bits(0x3fcc_71c5_1d8e_78af),
        f64::from_bits(0x3fc7_4664_96cb_03de),
        f64::from_bits(0x3fc3_9a09_d078_c69f),
        f64::from_bits(0x3fc2_f112_df3e_5244),
    ];
    debug_assert!(x.is_normal() && x > 0.0);
    let bits = x.to_bits();
    let high = (bits >> 32) as i32;
    let low = bits & 0xffff_ffff;
    // Split x = 2^k · m with m in [√2/2, √2).
    let mantissa_high = high & 0x000f_ffff;
    let up = (mantissa_high + 0x95f64) & 0x10_0000;
    let k = (high >> 20) - 1023 + (up >> 20);
    let m_high = (mantissa_high | (up ^ 0x3ff0_0000)) as u32 as u64;
    let f = f64::from_bits(m_high << 32 | low) - 1.0;
    let dk = k as f64;
    if (0x000f_ffff & (2 + mantissa_high)) < 3 {
        // |f| < 2^-20: a short series is exact enough.
        if f == 0.0 {
            return dk * LN2_HI + dk * LN2_LO;
        }
        let r = f * f * (0.5 - (1.0 / 3.0) * f);
        return if k == 0 {
            f - r
        } else {
            dk * LN2_HI - ((r - dk * LN2_LO) - f)
        };
    }
    let s = f / (2.0 + f);
    let z = s * s;
    let w = z * z;
    let t1 = w * (LG[1] + w * (LG[3] + w * LG[5]));
    let t2 = z * (LG[0] + w * (LG[2] + w * (LG[4] + w * LG[6])));
    let r = t2 + t1;
    if ((mantissa_high - 0x6147a) | (0x6b851 - mantissa_high)) > 0 {
        let hfsq = 0.5 * f * f;
        if k == 0 {
            f - (hfsq - s * (hfsq + r))
        } else {
            dk * LN2_HI - ((hfsq - (s * (hfsq + r) + dk * LN2_LO)) - f)
        }
    } else if k == 0 {
        f - s * (f - r)
    } else {
        dk * LN2_HI - ((s * (f - r) - dk * LN2_LO) - f)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    // Reference values printed by OpenJDK 17.0.15.

    #[test]
    fn single_draws_match_the_jdk() {
        assert_eq!(JavaRandom::new(42).next_int(), -1_170_105_035);
        assert_eq!(JavaRandom::new(42).next_int_below(10), 0);
        assert_eq!(JavaRandom::new(0).next_gaussian(), 0.802_533_063_739_030_5);
        assert_eq!(JavaRandom::new(1).next_int_below(100), 85);
    }

    #[test]
    fn a_mixed_sequence_matches_the_jdk() {
        let mut r = JavaRandom::new(-5);
        assert_eq!(r.next_int_below(16), 4);
        assert_eq!(r.next_int_below(7), 6);
        assert!(!r.next_boolean());
        assert_eq!(r.next_double(), 0.343_656_322_075_349);
        assert_eq!(r.next_gaussian(), 0.751_124_210_280_857_9);
        assert_eq!(r.next_gaussian(), -1.048_739_903_723_628_5);
        assert_eq!(r.next_gaussian(), -0.969_598_103_929_084_3);
        assert_eq!(r.next_int_below(1_000_000_007), 897_208_540);
        assert_eq!(r.next_int_below(i32::MAX), 563_232_475);
        assert_eq!(r.next_int(), 1_739_830_789);
    }

    #[test]
    fn setting_the_seed_drops_the_cached_gaussian() {
        let mut r = JavaRandom::new(0);
        r.next_gaussian();
        r.set_seed(0);
        assert_eq!(r.next_gaussian(), 0.802_533_063_739_030_5);
    }

    #[test]
    fn the_logarithm_is_the_jdk_strict_one() {
        // (x, StrictMath.log(x)) as raw bits, including the |x − 1| < 2^-20 and 2^k paths.
        let cases: [(u64, u64); 8] = [
            (0x3fe0_0000_0000_0000, 0xbfe6_2e42_fefa_39ef),
            (0x3fe6_6666_6666_6666, 0xbfd6_d3c3_24e1_3f50),
            (0x3fd3_3333_3333_3333, 0xbff3_4378_fcbd_a721),
            (0x39b4_484b_feeb_c2a0, 0xc051_44f6_9ff9_ffc4),
            (0x3fef_ffff_ff80_0000, 0xbe10_0000_0020_0000),
            (0x3fd0_0000_0000_1000, 0xbff6_2e42_fefa_29ef),
            (0x3fbf_9add_3739_635f, 0xc000_bc23_3add_5d72),
            (0x3fef_ff2e_48e8_a71e, 0xbf1a_3738_d2cf_1cc2),
        ];
        for (x, ln) in cases {
            assert_eq!(strict_ln(f64::from_bits(x)).to_bits(), ln, "ln of {x:#x}");
        }
    }

    /// The Java programs' checksum: h = h·31 + v over the values, in `long` arithmetic.
    fn checksum(values: impl Iterator<Item = i64>) -> i64 {
        values.fold(0, |h, v| h.wrapping_mul(31).wrapping_add(v))
    }

    #[test]
    fn a_long_run_of_gaussians_matches_the_jdk() {
        // Java: doubleToRawLongBits(nextGaussian()), 20 000 times from seed 123.
        // (The platform `ln` already fails this within the first 40 draws.)
        let mut r = JavaRandom::new(123);
        let bits = (0..20_000).map(|_| r.next_gaussian().to_bits() as i64);
        assert_eq!(checksum(bits), 2_601_436_279_838_100_718);
    }

    #[test]
    fn bounded_draws_over_many_bounds_match_the_jdk() {
        // Java: nextInt(1 + i % 1000), then nextInt(1 << (i % 31)), for i in 0..100 000.
        let mut r = JavaRandom::new(7);
        let draws = (0..100_000).flat_map(|i| {
            let a = r.next_int_below(1 + i % 1000);
            let b = r.next_int_below(1 << (i % 31));
            [a as i64, b as i64]
        });
        assert_eq!(checksum(draws), -3_200_099_264_023_737_981);
    }
}
