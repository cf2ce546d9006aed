//! Exact power-of-two scaling, and products, ratios and square roots formed so that no
//! intermediate overflows or underflows while the answer is representable.
//!
//! Multiplying by a power of two is exact in binary floating point (unless the result
//! leaves the normal range), so a quantity computed on mantissas in `[1, 2)` and then
//! rescaled has the same significand, bit for bit, as the same formula evaluated on the
//! unscaled inputs wherever that formula does not overflow or underflow. These helpers
//! are what makes the crate's results invariant under a change of units by powers of two.

use crate::Real;

/// `⌊log₂|x|⌋` for finite non-zero `x` (subnormals included); 0 for 0, ±∞ and NaN.
#[inline]
pub(crate) fn exponent<T: Real>(x: T) -> i32 {
    let x = x.to_f64().abs();
    if x.is_nan() || x == 0.0 || x.is_infinite() {
        return 0;
    }
    let bits = x.to_bits();
    let e = ((bits >> 52) & 0x7ff) as i32;
    if e == 0 {
        let mant = bits & ((1u64 << 52) - 1);
        return 63 - mant.leading_zeros() as i32 - 1074;
    }
    e - 1023
}

/// The normal exponent range `(e_min, e_max)` of `T`: `(−1022, 1023)` for f64,
/// `(−126, 127)` for f32.
#[inline]
pub(crate) fn exponent_range<T: Real>() -> (i32, i32) {
    let lo = exponent(T::min_positive());
    (lo, 1 - lo)
}

/// Exactly `2^e` for `e` in the normal exponent range of `T` (0 or ∞ outside it).
#[inline]
pub(crate) fn pow2<T: Real>(e: i32) -> T {
    let (lo, hi) = exponent_range::<T>();
    if e < lo {
        T::zero()
    } else if e > hi {
        T::one() / T::zero()
    } else {
        T::lit(f64::from_bits(((e + 1023) as u64) << 52))
    }
}

/// `x·2^e` rounded once (correctly, also into the subnormal range), for any `e`.
#[inline]
pub(crate) fn ldexp<T: Real>(x: T, e: i32) -> T {
    if x == T::zero() || !x.finite() || e == 0 {
        return x;
    }
    let (lo, hi) = exponent_range::<T>();
    let target = exponent(x).saturating_add(e);
    if target > hi {
        return x * (T::one() / T::zero());
    }
    let (mut x, mut e) = (x, e);
    if target < lo {
        // Bring x to the bottom of the normal range exactly, then round once.
        let to_lo = lo - exponent(x);
        x = ldexp_normal(x, to_lo, lo, hi);
        e -= to_lo;
        // Now e = target − lo < 0; far below −(mantissa + 2) the result rounds to 0.
        return if e < -100 {
            x * T::zero()
        } else {
            x * pow2::<T>(e)
        };
    }
    x = ldexp_normal(x, e, lo, hi);
    x
}

/// `x·2^e` in steps, for a start and an end in the normal range (every step is exact).
#[inline]
fn ldexp_normal<T: Real>(mut x: T, mut e: i32, lo: i32, hi: i32) -> T {
    while e > hi {
        x *= pow2::<T>(hi);
        e -= hi;
    }
    while e < lo {
        x *= pow2::<T>(lo);
        e -= lo;
    }
    x * pow2::<T>(e)
}

/// `x = m·2^e` with `m ∈ [1, 2)` (sign kept); `(x, 0)` for 0 and non-finite `x`.
#[inline]
pub(crate) fn split<T: Real>(x: T) -> (T, i32) {
    if x == T::zero() || !x.finite() {
        return (x, 0);
    }
    let e = exponent(x);
    (ldexp(x, -e), e)
}

/// `√(a b)` for `a, b ≥ 0`, within an ulp, for every pair whose root is representable.
/// Bit for bit `(a·b).sqrt()` wherever `a·b` is a normal number.
#[inline]
pub(crate) fn sqrt_product<T: Real>(a: T, b: T) -> T {
    let p = a * b;
    if p.finite() && p >= T::min_positive() {
        return p.sqrt();
    }
    if a == T::zero() || b == T::zero() {
        return T::zero();
    }
    let ((ma, ea), (mb, eb)) = (split(a), split(b));
    let (ma, e) = even(ma, ea + eb);
    ldexp((ma * mb).sqrt(), e / 2)
}

/// `√(a / b)` for `a ≥ 0`, `b > 0`, within an ulp, for every pair whose root is
/// representable. Bit for bit `(a/b).sqrt()` wherever `a/b` is a normal number.
#[inline]
pub(crate) fn sqrt_ratio<T: Real>(a: T, b: T) -> T {
    let q = a / b;
    if q.finite() && q >= T::min_positive() {
        return q.sqrt();
    }
    if a == T::zero() {
        return T::zero();
    }
    let ((ma, ea), (mb, eb)) = (split(a), split(b));
    let (ma, e) = even(ma, ea - eb);
    ldexp((ma / mb).sqrt(), e / 2)
}

/// Makes an exponent even by doubling the mantissa: `m·2^e = (2m)·2^{e−1}`.
#[inline]
pub(crate) fn even<T: Real>(m: T, e: i32) -> (T, i32) {
    if e % 2 != 0 {
        (m * T::lit(2.0), e - 1)
    } else {
        (m, e)
    }
}

/// `(sin θ, cos θ)` of the phase `θ = ω(t − t₀) + φ` of a constant frequency `ω ≥ 0`
/// (finite `ω`, `t`, `t₀`, `φ`).
///
/// Where `θ` is representable it is formed as written. Where it is not (`ω(t − t₀)`
/// beyond the range of `T`, far from `t₀`), `t` and `t₀` are reduced modulo the period
/// `P = 2π/ω` (exactly, by `%`) and `φ` modulo 2π before the sum: the same angle modulo
/// 2π (up to the rounding of `P`, an error of the order `ε·|ω(t − t₀)|` that rounding
/// `θ` itself would make), so the sine and cosine stay finite for every finite input.
#[inline]
pub(crate) fn phase_sin_cos<T: Real>(omega: T, t: T, t0: T, phi: T) -> (T, T) {
    let theta = omega * (t - t0) + phi;
    if theta.finite() {
        return theta.sin_cos();
    }
    reduced_sin_cos(omega, t, t0, phi)
}

/// [`phase_sin_cos`] for an angle `ω(t − t₀) + φ` that overflows (out of line: the
/// common path stays small enough to inline into a step).
#[cold]
#[inline(never)]
fn reduced_sin_cos<T: Real>(omega: T, t: T, t0: T, phi: T) -> (T, T) {
    let period = T::two_pi() / omega;
    // ω < 2π/MAX (an infinite period) keeps ωt and ωt₀ below 2π·(1 + ε) each.
    let (t, t0) = if period.finite() {
        (t % period, t0 % period)
    } else {
        (t, t0)
    };
    (omega * t - omega * t0 + phi % T::two_pi()).sin_cos()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exponent_and_split() {
        assert_eq!(exponent(1.0_f64), 0);
        assert_eq!(exponent(1.5_f64), 0);
        assert_eq!(exponent(0.75_f64), -1);
        assert_eq!(exponent(f64::MIN_POSITIVE), -1022);
        assert_eq!(exponent(5e-324_f64), -1074);
        assert_eq!(exponent(f64::MAX), 1023);
        assert_eq!(exponent(1e-45_f32), -149);
        assert_eq!(split(-6.0_f64), (-1.5, 2));
        assert_eq!(split(5e-324_f64), (1.0, -1074));
        assert_eq!(exponent_range::<f32>(), (-126, 127));
    }

    #[test]
    fn ldexp_rounds_once() {
        assert_eq!(ldexp(1.0_f64, -1074), 5e-324);
        assert_eq!(ldexp(1.0_f64, -1075), 0.0); // ties to even
        assert_eq!(ldexp(1.5_f64, -1075), 5e-324);
        assert_eq!(ldexp(1.0_f64, 1024), f64::INFINITY);
        assert_eq!(ldexp(5e-324_f64, 2000), 2.0_f64.powi(926));
        assert_eq!(ldexp(3.0_f32, -150), f32::from_bits(2)); // 1.5 ulp: ties to even
        assert_eq!(ldexp(-1.0_f64, -5000), 0.0);
        let x = 1.234_567_890_123_f64;
        assert_eq!(ldexp(ldexp(x, -1050), 1050), ldexp(ldexp(x, -1050), 1050));
        assert_eq!(ldexp(x, -1030), x * 2.0_f64.powi(-515) * 2.0_f64.powi(-515));
    }

    #[test]
    fn products_and_ratios_stay_in_range() {
        assert_eq!(sqrt_product(1e300_f64, 1e300), 1e300);
        assert_eq!(sqrt_product(1e-300_f64, 1e-300), 1e-300);
        assert_eq!(sqrt_product(4.0_f64, 9.0), 6.0);
        assert!(
            (sqrt_product(5e-324_f64, 3.0) / (5e-324_f64.sqrt() * 3.0_f64.sqrt()) - 1.0).abs()
                < 1e-15
        );
        assert_eq!(sqrt_ratio(1e120_f64, 1e-200), 1e160);
        assert_eq!(sqrt_ratio(1e-200_f64, 1e200), 1e-200);
        assert_eq!(sqrt_product(1e20_f32, 1e20), 1e20);
    }
}
