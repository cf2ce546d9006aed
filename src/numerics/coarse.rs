//! Coarse base-2 logarithm and exponential, for a step-size controller.
//!
//! A controller multiplies the step by a factor such as `0.9 · err^{−0.17}` that is a
//! heuristic to begin with (a safety factor, clamps); it needs a fraction of a percent,
//! not 16 digits. The factor is on the critical path of the whole run (every stage of
//! the next step waits for the new step): these take a handful of instructions each
//! (the exponent bits and a quadratic in the mantissa or fraction), and no call.

/// `log₂ x` to within 0.0077 (absolute), for any `x`: below `f64::MIN_POSITIVE`
/// (including 0 and negative numbers) as at `MIN_POSITIVE`, `+∞` as at `f64::MAX`, NaN
/// as a value beyond it (about 1024.6). Exact at powers of two; continuous.
#[inline(always)]
pub(crate) fn log2(x: f64) -> f64 {
    let x = x.clamp(f64::MIN_POSITIVE, f64::MAX);
    let bits = x.to_bits();
    let e = ((bits >> 52) & 0x7ff) as i64 - 1023;
    // The mantissa as 1 + u, u in [0, 1): log₂(1 + u) ≈ u (a − (a − 1) u), exact at
    // both ends, `a` the minimax choice.
    let u = f64::from_bits((bits & 0x000f_ffff_ffff_ffff) | 0x3ff0_0000_0000_0000) - 1.0;
    const A: f64 = 1.3466;
    e as f64 + u * (A - (A - 1.0) * u)
}

/// `2^y` to within 0.27 % (relative), for `|y| ≤ 1000` (the caller's range; outside
/// it the result is wrong, not unsafe). Exact at integers; continuous.
#[inline(always)]
pub(crate) fn exp2(y: f64) -> f64 {
    debug_assert!(y.abs() <= 1000.0, "coarse::exp2({y})");
    // No clamp, and f from `floor` directly, not from the integer k: either would put
    // instructions on the controller's critical path.
    let fl = y.floor();
    let f = y - fl;
    let k = (fl as i64).clamp(-1022, 1023);
    // 2^f ≈ 1 + f (b + (1 − b) f) on [0, 1), exact at both ends, `b` the minimax choice.
    const B: f64 = 0.6602;
    let p = 1.0 + f * (B + (1.0 - B) * f);
    p * f64::from_bits(((k + 1023) as u64) << 52)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A dense sweep over many decades, with the exact values from libm.
    fn sweep() -> impl Iterator<Item = f64> {
        (0..=200_000).map(|i| 10f64.powf(-300.0 + 600.0 * i as f64 / 200_000.0))
    }

    #[test]
    fn log2_is_within_its_bound_and_exact_at_powers_of_two() {
        let worst = sweep()
            .map(|x| (log2(x) - x.log2()).abs())
            .fold(0.0, f64::max);
        assert!(worst <= 0.0077, "{worst}");
        assert!(worst >= 0.007, "the bound is tight: {worst}");
        for k in -1022..=1023 {
            let x = 2f64.powi(k);
            assert_eq!(log2(x), k as f64);
        }
    }

    #[test]
    fn log2_takes_any_input() {
        assert_eq!(log2(0.0), -1022.0);
        assert_eq!(log2(-3.0), -1022.0);
        assert_eq!(log2(5e-324), -1022.0);
        let top = log2(f64::MAX);
        assert!((top - 1024.0).abs() < 0.01);
        assert_eq!(log2(f64::INFINITY), top);
        assert!(log2(f64::NAN) > top && log2(f64::NAN) < 1025.0);
    }

    #[test]
    fn exp2_is_within_its_bound_and_exact_at_integers() {
        let worst = (0..=400_000)
            .map(|i| -100.0 + 200.0 * i as f64 / 400_000.0)
            .map(|y: f64| (exp2(y) / y.exp2() - 1.0).abs())
            .fold(0.0, f64::max);
        assert!(worst <= 0.0027, "{worst}");
        assert!(worst >= 0.0025, "the bound is tight: {worst}");
        for k in -1000..=1000 {
            assert_eq!(exp2(k as f64), 2f64.powi(k));
        }
        // Continuous across an integer.
        let below = exp2(3.0 - 1e-12);
        assert!((below / 8.0 - 1.0).abs() < 1e-11);
    }

    #[test]
    fn exp2_at_the_ends_of_its_range() {
        assert_eq!(exp2(1000.0), 2f64.powi(1000));
        assert_eq!(exp2(-1000.0), 2f64.powi(-1000));
        assert!((exp2(999.5) / 2f64.powf(999.5) - 1.0).abs() < 0.0027);
    }
}
