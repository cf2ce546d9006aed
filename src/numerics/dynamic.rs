//! The one kernel of every frequency response: the dynamic stiffness `k − mω² + icω` of
//! one degree of freedom (or one entry of `K − ω²M + iωC`), in two forms.
//!
//! - [`dynamic_stiffness`]: plain products, `(k − (mω)ω, cω)`, for the fast path of a
//!   sweep and the entries of a matrix (off-diagonal entries may be negative). Backward
//!   stable: its roundings are relative perturbations of `m` and `ω` of one unit
//!   roundoff.
//! - [`scaled_dynamic_stiffness`] (and, for several degrees of freedom scaled together,
//!   [`top_exponent`] with [`scaled_terms`]): the same terms scaled by the power of two of
//!   the largest, exactly, so that nothing overflows or underflows anywhere in the
//!   floating-point range, with `k − mω²` in one fused multiply-add.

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

/// `k − mω² + icω` with plain products, `k − (mω)ω` and `cω`: the fast form (see the
/// module docs). Any signs; no scaling.
#[inline(always)]
pub(crate) fn dynamic_stiffness<T: Real>(m: T, c: T, k: T, w: T) -> Complex<T> {
    Complex::new(k - m * w * w, c * w)
}

/// `ω ≥ 0` as a mantissa and an exponent, `ω = mw·2^{ew}` (`(0, 0)` for ω = 0).
#[inline]
pub(crate) fn split_omega<T: Real>(w: T) -> (T, i32) {
    if w == T::zero() {
        (T::zero(), 0)
    } else {
        split(w)
    }
}

/// The power of two of the largest of the terms `|k|`, `mω²`, `|c|ω` (from `ω`'s
/// [`split_omega`]), `None` if all are 0: the scale of [`scaled_terms`]. For several
/// degrees of freedom scaled together, take the largest over them.
#[inline]
pub(crate) fn top_exponent<T: Real>(m: T, c: T, k: T, (mw, ew): (T, i32)) -> Option<i32> {
    let mut top = None;
    let mut at_least = |e: i32| top = Some(top.map_or(e, |t: i32| t.max(e)));
    if k != T::zero() {
        at_least(exponent(k));
    }
    if mw > T::zero() {
        if m != T::zero() {
            at_least(exponent(m) + 2 * ew);
        }
        if c != T::zero() {
            at_least(exponent(c) + ew);
        }
    }
    top
}

/// The terms of `k − mω² + icω` scaled by `2^{−top}` (exactly, but for the two products
/// by `mw`): `k' = k 2^{−top}`, `m' = m 2^{2ew − top}·mw` and `c' = c 2^{ew − top}·mw`, so
/// that `mω² 2^{−top} = m'·mw` and `cω 2^{−top} = c'`, with `ω = mw·2^{ew}`.
#[derive(Debug, Clone, Copy)]
pub(crate) struct ScaledTerms<T> {
    /// `k 2^{−top}`.
    pub(crate) k: T,
    /// `m 2^{2ew − top}·mw`: times [`mw`](Self::mw), the inertia term.
    pub(crate) m: T,
    /// `cω 2^{−top}`.
    pub(crate) c: T,
    /// `ω = mw·2^{ew}`.
    pub(crate) mw: T,
    /// The exponent of ω.
    pub(crate) ew: i32,
    /// The scale: every term is divided by `2^{top}`.
    pub(crate) top: i32,
}

impl<T: Real> ScaledTerms<T> {
    /// `mω² 2^{−top}`.
    #[inline]
    pub(crate) fn inertia(&self) -> T {
        self.m * self.mw
    }

    /// `(k − mω² + icω) 2^{−top}`, the real part in one fused multiply-add.
    #[inline]
    pub(crate) fn value(&self) -> Complex<T> {
        Complex::new((-self.m).mul_add(self.mw, self.k), self.c)
    }
}

/// The scaled terms (see [`ScaledTerms`]) of `k − mω² + icω` for `ω = mw·2^{ew}` and the
/// scale `2^{top}`.
#[inline]
pub(crate) fn scaled_terms<T: Real>(
    m: T,
    c: T,
    k: T,
    (mw, ew): (T, i32),
    top: i32,
) -> ScaledTerms<T> {
    // At ω = 0 the inertia and damping terms are 0 exactly (m or c may be far above the
    // scale of k, and ∞·0 is no number).
    let (m, c) = if mw == T::zero() {
        (T::zero(), T::zero())
    } else {
        (ldexp(m, 2 * ew - top) * mw, ldexp(c, ew - top) * mw)
    };
    ScaledTerms {
        k: ldexp(k, -top),
        m,
        c,
        mw,
        ew,
        top,
    }
}

/// The dynamic stiffness scaled to mantissa size: its terms (see [`ScaledTerms`]) divided
/// by `2^{top}`, the power of two of the largest, exactly, so that neither the quotient
/// `1/(…)` nor its phase suffers a spurious overflow or underflow anywhere in the
/// floating-point range. Where nothing overflows its [`value`](ScaledTerms::value) is bit
/// for bit the unscaled `(−mω)·ω + k` (one fused multiply-add) and `cω`, scaled. Inputs:
/// `m > 0`, `c, k ≥ 0`, `ω ≥ 0`, finite.
#[inline]
pub(crate) fn scaled_dynamic_stiffness<T: Real>(
    m: T,
    c: T,
    k: T,
    w: T,
) -> Result<ScaledTerms<T>, Singular> {
    let w = split_omega(w);
    let top = top_exponent(m, c, k, w).ok_or(Singular::Unbounded)?;
    let t = scaled_terms(m, c, k, w, top);
    let d = t.value();
    if d.re == T::zero() && d.im == T::zero() {
        return Err(Singular::Resonance);
    }
    Ok(t)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scaled_equals_plain_where_nothing_overflows() {
        for &(m, c, k, w) in &[
            (1.0_f64, 0.1, 1.0, 0.7),
            (2.0, 0.0, 8.0, 2.0),
            (3.0, 0.5, 0.0, 1e-3),
            (1.5, 2.5, 4.0, 0.0),
        ] {
            let plain = Complex::new((-(m * w)).mul_add(w, k), c * w);
            match scaled_dynamic_stiffness(m, c, k, w) {
                Ok(t) => {
                    let d = t.value();
                    assert_eq!(ldexp(d.re, t.top), plain.re, "{m} {c} {k} {w}");
                    assert_eq!(ldexp(d.im, t.top), plain.im);
                }
                Err(e) => assert_eq!((e, plain), (Singular::Resonance, Complex::new(0.0, 0.0))),
            }
            let d = dynamic_stiffness(m, c, k, w);
            assert!((d - plain).norm() <= 4.0 * f64::EPSILON * (k + m * w * w + c * w));
        }
        // Beyond the range of the plain form: m ω² = 1e400.
        let t = scaled_dynamic_stiffness(1e100_f64, 0.0, 0.0, 1e150).unwrap();
        let d = t.value();
        assert!(d.re < 0.0 && d.im == 0.0);
        assert!((d.re.abs().log2() + f64::from(t.top) - 400.0 * 10f64.log2()).abs() < 1e-12);
        // Static, with a mass and a damper far above the spring's scale.
        let t = scaled_dynamic_stiffness(f64::MAX, 1e300, 1e-300, 0.0).unwrap();
        assert_eq!(
            (t.value(), t.inertia()),
            (Complex::new(ldexp(1e-300, -t.top), 0.0), 0.0)
        );
        let singular = |m, c, k, w| scaled_dynamic_stiffness(m, c, k, w).err();
        assert_eq!(singular(1.0_f64, 0.0, 0.0, 0.0), Some(Singular::Unbounded));
        assert_eq!(singular(1.0_f64, 0.0, 4.0, 2.0), Some(Singular::Resonance));
    }

    #[test]
    fn shared_scale_of_several_terms() {
        // Two oscillators scaled by the larger top: the ratios are those of the values.
        let w = split_omega(3.0_f64);
        let (a, b) = ((1.0, 0.2, 4.0), (1e-3, 1e-4, 2e-3));
        let top = top_exponent(a.0, a.1, a.2, w)
            .unwrap()
            .max(top_exponent(b.0, b.1, b.2, w).unwrap());
        let (ta, tb) = (
            scaled_terms(a.0, a.1, a.2, w, top),
            scaled_terms(b.0, b.1, b.2, w, top),
        );
        let (da, db) = (ta.value(), tb.value());
        let exact = |(m, c, k): (f64, f64, f64)| Complex::new(k - 9.0 * m, 3.0 * c);
        let r = da / db;
        let want = exact(a) / exact(b);
        assert!((r - want).norm() < 1e-14 * want.norm());
        assert_eq!(ta.inertia(), ldexp(9.0, -top));
        assert_eq!(top_exponent(0.0_f64, 0.0, 0.0, w), None);
    }
}
