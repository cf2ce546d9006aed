//! The discriminant of `m s² + c s + k`, scaled and formed with error-free products.

use crate::Real;

/// The discriminant of `m s² + c s + k`, computed on `(m, c, k)` scaled by a common power
/// of two `p ≈ 1/m` (exact), so that neither `c²` nor `4km` leaves the normal range for
/// any physically meaningful rates `c/m`, `k/m`, however small or large `m` is.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Discriminant<T> {
    /// `p·m ∈ [0.5, 4)`.
    pub m: T,
    /// `p·c`.
    pub c: T,
    /// `p²·(c² − 4km)`, nearly exactly (error-free products), so its sign and its value
    /// stay accurate when `c² ≈ 4km`.
    pub d: T,
}

impl<T: Real> Discriminant<T> {
    pub fn new(m: T, c: T, k: T) -> Self {
        // p = 2^{−e} in two halves, each representable even for subnormal m.
        let e = m.log2().floor();
        let e = if e.finite() { e.to_f64() as i32 } else { 0 };
        let p1 = T::lit(2.0).powi(-(e / 2));
        let p2 = T::lit(2.0).powi(-(e - e / 2));
        let (m, c, k) = (m * p1 * p2, c * p1 * p2, k * p1 * p2);
        let p1 = c * c;
        let e1 = c.mul_add(c, -p1);
        let k4 = k * T::lit(4.0);
        let p2 = k4 * m;
        let e2 = k4.mul_add(m, -p2);
        Self {
            m,
            c,
            d: (p1 - p2) + (e1 - e2),
        }
    }

    /// `γ² = σ² − ω₀² = (c² − 4km)/(4m²)`.
    pub fn gamma_squared(&self) -> T {
        let two_m = T::lit(2.0) * self.m;
        self.d / two_m / two_m
    }
}
