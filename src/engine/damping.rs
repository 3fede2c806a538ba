//! Damping a speed, `v *= c`, without the processor's slow path for tiny numbers.
//!
//! A creature or Mario standing on the ground keeps the vertical speed it landed with and
//! has it multiplied by 0.85 every tick. It shrinks into the subnormal range (below
//! `f32::MIN_POSITIVE`) and stays there: 3 · 2^-149 times 0.85 rounds back to itself. x86
//! processors multiply subnormals in microcode, some 40 ns a multiplication on this
//! project's machines, and in the benchmark one creature-tick in ten carries such a
//! speed. [`damp`] gives the same bits as the hardware multiplication, computing tiny
//! operands with integers instead.

/// What every sideways speed keeps from one tick to the next (Mario's and the sprites').
pub(crate) const INERTIA: f32 = 0.89;

/// `v * c`, rounded as `f32` multiplication rounds it, for a factor `c` in [0.5, 1).
#[inline(always)]
pub(crate) fn damp(v: f32, c: f32) -> f32 {
    // Exponent field 2 or more: |v| ≥ 2^-125, so |v · c| ≥ 2^-126 and nothing is subnormal.
    if v.to_bits() & 0x7fff_ffff >= 0x0100_0000 {
        v * c
    } else {
        damp_tiny(v, c)
    }
}

/// `v * c` for |v| < 2^-125. Then v = m · 2^-149 with m < 2^24 the bits below the sign
/// (subnormal or in the lowest exponent alike), and c = k · 2^-24 with k its 24-bit
/// significand; the product m · k is rounded to a multiple of 2^24, ties to even. The
/// result's bits below the sign are the rounded multiple, whichever side of
/// `f32::MIN_POSITIVE` it falls.
#[inline]
fn damp_tiny(v: f32, c: f32) -> f32 {
    debug_assert!((0.5..1.0).contains(&c));
    let bits = v.to_bits();
    let m = u64::from(bits & 0x7fff_ffff);
    let k = u64::from((c.to_bits() & 0x007f_ffff) | 0x0080_0000);
    let product = m * k;
    let (whole, rest) = (product >> 24, product & 0xff_ffff);
    const HALF: u64 = 1 << 23;
    let round_up = rest > HALF || (rest == HALF && whole & 1 == 1);
    f32::from_bits((bits & 0x8000_0000) | (whole + round_up as u64) as u32)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn same(v: f32, c: f32) {
        let (got, want) = (damp(v, c), v * c);
        assert_eq!(
            got.to_bits(),
            want.to_bits(),
            "{v:e} * {c}: {got:e}, not {want:e}"
        );
    }

    #[test]
    fn matches_hardware_multiplication_below_and_around_the_normal_range() {
        for c in [0.85, 0.89, 0.95, 0.5, 0.999_999_94] {
            // Every 61st bit pattern below 2^-124, both signs, with the edges.
            for m in (0..0x0180_0000u32).step_by(61).chain([
                1,
                2,
                3,
                0x007f_ffff,
                0x0080_0000,
                0x00ff_ffff,
                0x0100_0000,
            ]) {
                same(f32::from_bits(m), c);
                same(f32::from_bits(m | 0x8000_0000), c);
            }
        }
    }

    #[test]
    fn matches_on_ordinary_speeds_and_special_values() {
        for v in [
            0.0,
            -0.0,
            1.7,
            -10.0,
            3.0e-38,
            f32::MAX,
            f32::INFINITY,
            -f32::INFINITY,
        ] {
            same(v, 0.85);
        }
        assert!(damp(f32::NAN, 0.85).is_nan());
    }

    #[test]
    fn a_resting_speed_settles_on_a_subnormal_as_in_hardware() {
        let (mut fast, mut hardware) = (2.0f32, 2.0f32);
        for _ in 0..1000 {
            fast = damp(fast, 0.85);
            hardware *= 0.85;
            assert_eq!(fast.to_bits(), hardware.to_bits());
        }
        // 3 · 2^-149 times 0.85 rounds back to itself: the speed never reaches zero, so a
        // creature standing still multiplies a subnormal on every tick it stands.
        assert!(fast.is_subnormal());
        assert_eq!(damp(fast, 0.85), fast);
    }
}
