//! Magnitude, decibels and phase of a complex frequency response.

use crate::Real;
use num_complex::Complex;

/// Polar reading of a complex response value `H = |H| e^{i arg H}`: magnitude (linear and
/// dB), phase (rad and degrees). Implemented for [`Complex`]; the real and imaginary
/// parts are its `re` and `im` fields.
///
/// The phase branch is `(−π, π]` (that of `atan2`). A receptance `H = 1/(k − mω² + icω)`
/// has `arg H ∈ [−π, 0]`: 0 at ω = 0, −π/2 at ω₀, towards −π above resonance (exactly −π
/// for an undamped system, which the branch reports as −π since `atan2(−0, −x) = −π`).
/// Along a sweep, [`unwrap_phase`](super::unwrap_phase) removes the 2π jumps.
///
/// # Examples
///
/// ```
/// use vibration::frequency::Polar;
/// use vibration::num_complex::Complex;
///
/// let h = Complex::new(0.0_f64, -0.5); // a response lagging by 90°
/// assert_eq!(h.magnitude(), 0.5);
/// assert!((h.magnitude_db() + 6.020_599_913_279_624).abs() < 1e-14);
/// assert_eq!(h.phase(), -std::f64::consts::FRAC_PI_2);
/// assert_eq!(h.phase_deg(), -90.0);
/// ```
pub trait Polar<T> {
    /// `|H|`, without overflow or underflow of `re² + im²`.
    fn magnitude(&self) -> T;
    /// `20 log₁₀ |H|` in dB (−∞ for H = 0).
    fn magnitude_db(&self) -> T;
    /// `arg H` in rad, in `(−π, π]`.
    fn phase(&self) -> T;
    /// `arg H` in degrees, in `(−180, 180]`.
    fn phase_deg(&self) -> T;
}

impl<T: Real> Polar<T> for Complex<T> {
    #[inline]
    fn magnitude(&self) -> T {
        self.re.hypot(self.im)
    }
    #[inline]
    fn magnitude_db(&self) -> T {
        T::lit(20.0) * self.magnitude().log10()
    }
    #[inline]
    fn phase(&self) -> T {
        self.im.atan2(self.re)
    }
    #[inline]
    fn phase_deg(&self) -> T {
        degrees(self.phase())
    }
}

/// Radians to degrees, `x · 180/π`, exact at the quarter turns (±π/2 → ±90, π → 180).
#[inline]
pub(crate) fn degrees<T: Real>(x: T) -> T {
    x * T::lit(180.0) / T::pi()
}
