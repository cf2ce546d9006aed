//! The discriminant of `m s² + c s + k`, and the scale-free quantities built on it, formed
//! on power-of-two mantissas with error-free products.

use super::scale::{even, exponent, ldexp, pow2, split};
use crate::Real;

/// `c² − 4km` for `m > 0`, `c, k ≥ 0`, held as `d·2^{2e}`.
///
/// `m`, `c` and `k` are split into mantissas in `[1, 2)` and exponents (exact), so no
/// product over- or underflows for any finite input; `c²` and `4km` are then compared
/// with error-free products, so the **sign of `d` is exact** (an exactly critical system
/// is recognised at any scale) and its value accurate also when `c² ≈ 4km`. When one of
/// the two terms is below `2^{−2p}` of the other (`p` the precision of `T`) it cannot
/// change `d` in `T` and is dropped.
///
/// The derived quantities (ζ, Q, γ, …) are formed from the mantissas and rescaled once,
/// so they are correct for every input whose answer is representable, and bit for bit
/// the straightforward formula wherever that formula does not over- or underflow.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Discriminant<T> {
    /// `(c² − 4km)·2^{−2e}`; its sign is the sign of `c² − 4km`.
    pub d: T,
    /// The exponent of `d` (see above).
    pub e: i32,
    /// `|c² − 4km| ≤ 2ε(c² + 4km)`: a relative change of at most one ε in each of `m`,
    /// `c`, `k` makes the system exactly critical (see [`critical`](Self::critical)).
    critical: bool,
    /// `c = mc·2^{ec}`.
    mc: T,
    ec: i32,
    /// `m = mm·2^{em}`.
    mm: T,
    em: i32,
    /// `√(km) = root·2^{h}` (`root = 0` when `k = 0`).
    root: T,
    h: i32,
}

impl<T: Real> Discriminant<T> {
    pub fn new(m: T, c: T, k: T) -> Self {
        let (mc, ec) = split(c);
        let (mm, em) = split(m);
        let (mk, ek) = split(k);
        let digits = 1 - exponent(T::epsilon());
        if k == T::zero() {
            return Self {
                d: mc * mc,
                e: ec,
                critical: false,
                mc,
                ec,
                mm,
                em,
                root: T::zero(),
                h: 0,
            };
        }
        // km = mm2·mk·2^{2h} with an even exponent, so that √(km) = √(mm2·mk)·2^h.
        let (mm2, e2) = even(mm, em + ek);
        let h = e2 / 2;
        let root = (mm2 * mk).sqrt();
        let k4 = T::lit(4.0) * mk;
        let delta = ec - h;
        let mut critical = false;
        let d = if c == T::zero() || delta < -digits {
            -(k4 * mm2)
        } else if delta > digits {
            return Self {
                d: mc * mc,
                e: ec,
                critical: false,
                mc,
                ec,
                mm,
                em,
                root,
                h,
            };
        } else {
            let c1 = mc * pow2::<T>(delta);
            let p1 = c1 * c1;
            let e1 = c1.mul_add(c1, -p1);
            let p2 = k4 * mm2;
            let e2 = k4.mul_add(mm2, -p2);
            let d = (p1 - p2) + (e1 - e2);
            critical = d.abs() <= T::lit(2.0) * T::epsilon() * (p1 + p2);
            d
        };
        Self {
            d,
            e: h,
            critical,
            mc,
            ec,
            mm,
            em,
            root,
            h,
        }
    }

    /// `true` if the system is critically damped to within the rounding of its
    /// parameters: `|c² − 4km| ≤ 2ε(c² + 4km)` (ε of `T`), so that a relative change of
    /// at most ε in each of `m`, `c` and `k` makes `c² = 4km` exact; then `|ζ − 1| ≲ 2ε`.
    /// The exact sign of `d` there is the sign of the rounding of the parameters.
    pub fn critical(&self) -> bool {
        self.critical
    }

    /// `true` if the system oscillates beyond the rounding of its parameters: `d < 0`
    /// and not [`critical`](Self::critical).
    pub fn oscillates(&self) -> bool {
        self.d < T::zero() && !self.critical
    }

    /// `γ = √|c² − 4km| / 2m` (the damped natural frequency when `d < 0`, the hyperbolic
    /// rate when `d > 0`), rounded once into `T` (∞ if it overflows).
    pub fn gamma(&self) -> T {
        ldexp(
            self.d.abs().sqrt() / (T::lit(2.0) * self.mm),
            self.e - self.em,
        )
    }

    /// `ζ = c / 2√(km)`; `+∞` for `k = 0 < c`, 0 for `c = 0`.
    pub fn damping_ratio(&self) -> T {
        if self.mc == T::zero() {
            return T::zero();
        }
        if self.root == T::zero() {
            return T::one() / T::zero();
        }
        ldexp(self.mc / (T::lit(2.0) * self.root), self.ec - self.h)
    }

    /// `Q = √(km) / c`; `+∞` for `c = 0`, 0 for `k = 0 < c`.
    pub fn quality_factor(&self) -> T {
        if self.mc == T::zero() {
            return T::one() / T::zero();
        }
        ldexp(self.root / self.mc, self.h - self.ec)
    }

    /// `δ = 2πc / √(4km − c²)` (meaningful for `d < 0`).
    pub fn log_decrement(&self) -> T {
        ldexp(T::two_pi() * self.mc / (-self.d).sqrt(), self.ec - self.e)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sign_is_exact_at_every_scale() {
        for &s in &[1.0_f64, 1e-300, 1e300, 5e-324 * 4.0, 2.0_f64.powi(-1000)] {
            // c² = 4km exactly: (m, c, k) = (s, 2s, s) scaled by a power of two or not.
            let d = Discriminant::new(s, 2.0 * s, s);
            assert_eq!(d.d, 0.0, "s = {s}");
        }
        assert!(Discriminant::new(1.0_f64, 1e160, 1.0).d > 0.0);
        assert!(Discriminant::new(1.0_f64, 1.4e154, 1.0).d > 0.0);
        assert!(Discriminant::new(2.2250738585072014e-308_f64, 5e-324, 3.0).d < 0.0);
        assert!(Discriminant::new(1.0_f64, 2.0 + 4.0 * f64::EPSILON, 1.0).d > 0.0);
        assert!(Discriminant::new(1.0_f64, 2.0 - 2.0 * f64::EPSILON, 1.0).d < 0.0);
    }

    #[test]
    fn derived_quantities() {
        let d = Discriminant::new(1e155_f64, 1e155, 1e155);
        assert_eq!(d.damping_ratio(), 0.5);
        assert_eq!(d.quality_factor(), 1.0);
        let d = Discriminant::new(1.0_f64, 2.0, 5.0);
        assert_eq!(d.gamma(), 2.0);
        let d = Discriminant::new(1.0_f64, 1e160, 1.0);
        assert_eq!(d.gamma(), 5e159);
    }
}
