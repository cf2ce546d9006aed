//! Frequency newtypes: angular frequency in rad/s, cyclic frequency in Hz and rotational
//! speed in rpm never mix silently.
//!
//! Every frequency that comes **out** of the crate carries its unit in its type
//! ([`RadPerSec`] or [`Hertz`]). Every function that takes a frequency **in** accepts
//! `impl Into<RadPerSec<T>>`:
//!
//! | argument | read as |
//! |---|---|
//! | a plain number `4.5` | rad/s (as the parameter's name `omega` says) |
//! | [`RadPerSec`]`(4.5)`, or a value returned by the crate | rad/s |
//! | [`Hertz`]`(50.0)`, [`Hertz::from_khz`], [`Hertz::from_mhz`] | Hz, converted by `ω = 2π f` |
//! | [`Rpm`]`(1200.0)` | revolutions per minute, converted by `ω = 2π n / 60` |
//!
//! so a frequency computed by the crate goes straight back in, and a number in Hz or rpm
//! cannot be mistaken for rad/s.
//!
//! ```
//! use vibration::forcing::Harmonic;
//! use vibration::units::{Hertz, Rpm};
//! use vibration::{MassSpringDamper, ScalarSystem};
//!
//! let s = MassSpringDamper::new(2.0_f64, 0.8, 50.0)?;
//! let at_resonance = Harmonic::cosine(15.0, s.natural_frequency())?; // RadPerSec in
//! assert_eq!(at_resonance.omega(), 5.0);
//! let plain = Harmonic::cosine(2.0, 4.5)?; // a plain number is rad/s
//! assert_eq!(plain.omega(), 4.5);
//! let mains = Harmonic::cosine(325.0, Hertz(50.0))?; // Hz, converted explicitly
//! assert_eq!(mains.omega(), 100.0 * std::f64::consts::PI);
//! let drum = Harmonic::cosine(1.0, Rpm(600.0))?; // 600 rpm = 10 rev/s
//! assert_eq!(drum.omega(), 20.0 * std::f64::consts::PI);
//! # Ok::<(), vibration::VibrationError>(())
//! ```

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

/// A rotational speed n in **revolutions per minute** (rpm), `ω = 2π n / 60` rad/s: the
/// unit of rotating machines (a washing machine drum, a motor, a rotor).
///
/// # Examples
///
/// ```
/// use vibration::units::{RadPerSec, Rpm};
///
/// let spin = Rpm(1200.0_f64);
/// assert_eq!(spin.to_hz().value(), 20.0); // rev/s
/// assert!((spin.to_rad_per_sec().value() - 125.663_706_143_591_72).abs() < 1e-12);
/// assert!((RadPerSec(spin.to_rad_per_sec().value()).to_rpm().value() - 1200.0).abs() < 1e-12);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, PartialOrd, Default)]
pub struct Rpm<T>(pub T);

impl<T: Real> Rpm<T> {
    /// The value in rpm.
    #[inline]
    pub fn value(self) -> T {
        self.0
    }

    /// Converts to rad/s: `ω = 2π n / 60`.
    ///
    /// ```
    /// use vibration::units::Rpm;
    /// assert_eq!(Rpm(60.0_f64).to_rad_per_sec().value(), std::f64::consts::TAU);
    /// ```
    #[inline]
    pub fn to_rad_per_sec(self) -> RadPerSec<T> {
        self.to_hz().to_rad_per_sec()
    }

    /// Converts to Hz (revolutions per second): `f = n / 60`.
    ///
    /// ```
    /// use vibration::units::Rpm;
    /// assert_eq!(Rpm(90.0_f64).to_hz().value(), 1.5);
    /// ```
    #[inline]
    pub fn to_hz(self) -> Hertz<T> {
        Hertz(self.0 / T::lit(60.0))
    }
}

impl<T: Real> RadPerSec<T> {
    /// Converts to rpm: `n = 60 ω / 2π`.
    ///
    /// ```
    /// use vibration::units::RadPerSec;
    /// assert_eq!(RadPerSec(std::f64::consts::TAU).to_rpm().value(), 60.0);
    /// ```
    #[inline]
    pub fn to_rpm(self) -> Rpm<T> {
        Rpm(self.to_hz().0 * T::lit(60.0))
    }
}

impl<T: Real> Hertz<T> {
    /// A frequency given in **kHz**: `Hertz::from_khz(10.0)` is 10 000 Hz.
    ///
    /// ```
    /// use vibration::units::Hertz;
    /// assert_eq!(Hertz::from_khz(10.0_f64).value(), 10_000.0);
    /// ```
    #[inline]
    pub fn from_khz(khz: T) -> Self {
        Hertz(khz * T::lit(1e3))
    }

    /// A frequency given in **MHz**: `Hertz::from_mhz(1.0)` is 10⁶ Hz.
    ///
    /// ```
    /// use vibration::units::Hertz;
    /// assert_eq!(Hertz::from_mhz(1.5_f64).value(), 1.5e6);
    /// ```
    #[inline]
    pub fn from_mhz(mhz: T) -> Self {
        Hertz(mhz * T::lit(1e6))
    }

    /// The value in kHz.
    ///
    /// ```
    /// use vibration::units::Hertz;
    /// assert_eq!(Hertz(2_500.0_f64).to_khz(), 2.5);
    /// ```
    #[inline]
    pub fn to_khz(self) -> T {
        self.0 / T::lit(1e3)
    }

    /// The value in MHz.
    ///
    /// ```
    /// use vibration::units::Hertz;
    /// assert_eq!(Hertz(2.5e6_f64).to_mhz(), 2.5);
    /// ```
    #[inline]
    pub fn to_mhz(self) -> T {
        self.0 / T::lit(1e6)
    }
}

/// A plain number given where a frequency is expected is an angular frequency in rad/s.
impl<T: Real> From<T> for RadPerSec<T> {
    #[inline]
    fn from(omega: T) -> Self {
        RadPerSec(omega)
    }
}

impl<T: Real> From<Rpm<T>> for RadPerSec<T> {
    #[inline]
    fn from(n: Rpm<T>) -> Self {
        n.to_rad_per_sec()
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
