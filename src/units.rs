//! Frequency newtypes: angular frequency in rad/s and cyclic frequency in Hz never mix
//! silently.
//!
//! Every frequency that crosses the API either carries one of these types or says its
//! unit in its name (`omega` is rad/s, `hz` is Hz).

use crate::Real;

/// An angular frequency ω in **rad/s**.
///
/// # Examples
///
/// ```
/// use vibration::units::{Hertz, RadPerSec};
///
/// let w = RadPerSec(2.0 * std::f64::consts::PI);
/// assert!((w.to_hz().0 - 1.0).abs() < 1e-15);
/// assert_eq!(RadPerSec::from(Hertz(0.5_f64)).value(), std::f64::consts::PI);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, PartialOrd, Default)]
pub struct RadPerSec<T>(pub T);

/// A cyclic frequency f in **Hz** (cycles per second), `f = ω / 2π`.
///
/// # Examples
///
/// ```
/// use vibration::units::Hertz;
///
/// let f = Hertz(50.0_f64);
/// assert!((f.to_rad_per_sec().0 - 314.159_265_358_979_3).abs() < 1e-12);
/// assert_eq!(f.period(), 0.02);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, PartialOrd, Default)]
pub struct Hertz<T>(pub T);

impl<T: Real> RadPerSec<T> {
    /// The value in rad/s.
    ///
    /// ```
    /// assert_eq!(vibration::units::RadPerSec(3.0_f32).value(), 3.0);
    /// ```
    #[inline]
    pub fn value(self) -> T {
        self.0
    }

    /// Converts to Hz: `f = ω / 2π`.
    ///
    /// ```
    /// use vibration::units::RadPerSec;
    /// assert_eq!(RadPerSec(std::f64::consts::TAU).to_hz().0, 1.0);
    /// ```
    #[inline]
    pub fn to_hz(self) -> Hertz<T> {
        Hertz(self.0 / T::two_pi())
    }

    /// The period `T = 2π / ω`, in s (infinite for ω = 0).
    ///
    /// ```
    /// use vibration::units::RadPerSec;
    /// assert_eq!(RadPerSec(std::f64::consts::PI).period(), 2.0);
    /// ```
    #[inline]
    pub fn period(self) -> T {
        T::two_pi() / self.0
    }
}

impl<T: Real> Hertz<T> {
    /// The value in Hz.
    ///
    /// ```
    /// assert_eq!(vibration::units::Hertz(60.0_f64).value(), 60.0);
    /// ```
    #[inline]
    pub fn value(self) -> T {
        self.0
    }

    /// Converts to rad/s: `ω = 2π f`.
    ///
    /// ```
    /// use vibration::units::Hertz;
    /// assert_eq!(Hertz(1.0_f64).to_rad_per_sec().0, std::f64::consts::TAU);
    /// ```
    #[inline]
    pub fn to_rad_per_sec(self) -> RadPerSec<T> {
        RadPerSec(self.0 * T::two_pi())
    }

    /// The period `T = 1 / f`, in s (infinite for f = 0).
    ///
    /// ```
    /// use vibration::units::Hertz;
    /// assert_eq!(Hertz(4.0_f64).period(), 0.25);
    /// ```
    #[inline]
    pub fn period(self) -> T {
        T::one() / self.0
    }
}

impl<T: Real> From<Hertz<T>> for RadPerSec<T> {
    fn from(f: Hertz<T>) -> Self {
        f.to_rad_per_sec()
    }
}

impl<T: Real> From<RadPerSec<T>> for Hertz<T> {
    fn from(w: RadPerSec<T>) -> Self {
        w.to_hz()
    }
}
