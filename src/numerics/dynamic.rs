//! The one kernel of every frequency response: the dynamic stiffness `k − mω² + icω` of
//! one degree of freedom, scaled by an exact power of two.

use super::scale::{exponent, ldexp, split};
use crate::Real;
use num_complex::Complex;

/// Why `k − mω² + icω` has no inverse.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Singular {
    /// ω = 0 and k = 0: a static load on a free mass.
    Unbounded,
    /// c = 0 and k = mω², ω > 0: undamped resonance.
    Resonance,
}

/// The dynamic stiffness scaled to mantissa size, `(k − mω² + icω)·2^{−top}`, and `top`:
/// the power of two of its largest term, applied exactly, so that neither the quotient
/// `1/(…)` nor its phase suffers a spurious overflow or underflow anywhere in the
/// floating-point range. Where nothing overflows it is bit for bit the unscaled
/// `(−mω)·ω + k` (one fused multiply-add) and `cω`, scaled. Inputs: `m > 0`, `c, k ≥ 0`,
/// `ω ≥ 0`, finite.
#[inline]
pub(crate) fn scaled_dynamic_stiffness<T: Real>(
    m: T,
    c: T,
    k: T,
    w: T,
) -> Result<(Complex<T>, i32), Singular> {
    let (mw, ew) = if w == T::zero() {
        (T::zero(), 0)
    } else {
        split(w)
    };
    let mut top = i32::MIN;
    if k > T::zero() {
        top = exponent(k);
    }
    if w > T::zero() {
        top = top.max(exponent(m) + 2 * ew);
        if c > T::zero() {
            top = top.max(exponent(c) + ew);
        }
    }
    if top == i32::MIN {
        return Err(Singular::Unbounded);
    }
    let d = if w == T::zero() {
        Complex::new(ldexp(k, -top), T::zero())
    } else {
        Complex::new(
            (-(ldexp(m, 2 * ew - top) * mw)).mul_add(mw, ldexp(k, -top)),
            ldexp(c, ew - top) * mw,
        )
    };
    if d.re == T::zero() && d.im == T::zero() {
        return Err(Singular::Resonance);
    }
    Ok((d, top))
}
