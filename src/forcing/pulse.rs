//! Pulses: rectangular and half-sine.

use super::Forcing;
use crate::Real;
#[cfg(doc)]
use crate::VibrationError;
use crate::error::{Result, finite, non_negative, positive};

/// A rectangular pulse: `F₀` for `t₀ ≤ t < t₀ + duration`, 0 otherwise.
///
/// # Examples
///
/// ```
/// use vibration::forcing::{Forcing, RectangularPulse};
/// let p = RectangularPulse::new(10.0, 1.0, 0.5)?;
/// assert_eq!((p.force(0.9), p.force(1.0), p.force(1.4), p.force(1.5)), (0.0, 10.0, 10.0, 0.0));
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RectangularPulse<T> {
    amplitude: T,
    start: T,
    duration: T,
}

impl<T: Real> RectangularPulse<T> {
    /// A pulse of height `amplitude` from `start` (s) lasting `duration` (s).
    ///
    /// # Errors
    ///
    /// [`NonFinite`](VibrationError::NonFinite) for NaN or infinite input,
    /// [`Negative`](VibrationError::Negative) for a negative duration.
    ///
    /// # Examples
    ///
    /// ```
    /// assert!(vibration::forcing::RectangularPulse::new(1.0, 0.0, -1.0).is_err());
    /// ```
    pub fn new(amplitude: T, start: T, duration: T) -> Result<Self> {
        Ok(Self {
            amplitude: finite("amplitude", amplitude)?,
            start: finite("start time", start)?,
            duration: non_negative("duration", duration)?,
        })
    }

    /// The impulse `F₀ · duration` delivered by the pulse (N·s for a force).
    ///
    /// ```
    /// let p = vibration::forcing::RectangularPulse::new(10.0, 1.0, 0.5)?;
    /// assert_eq!(p.impulse(), 5.0);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn impulse(&self) -> T {
        self.amplitude * self.duration
    }
}

impl<T: Real> Forcing<T> for RectangularPulse<T> {
    #[inline]
    fn force(&self, t: T) -> T {
        if t >= self.start && t - self.start < self.duration {
            self.amplitude
        } else {
            T::zero()
        }
    }

    /// The two edges `t₀` and `t₀ + duration`, whichever comes first after `after`.
    fn next_discontinuity(&self, after: T) -> Option<T> {
        let end = self.start + self.duration;
        [self.start, end].into_iter().find(|&e| e > after)
    }
}

/// A half-sine pulse: `F₀ sin(π (t − t₀)/duration)` for `t₀ ≤ t ≤ t₀ + duration`, 0
/// otherwise: an impact or a hammer blow of peak `F₀` lasting `duration`.
///
/// The force is continuous; its first derivative jumps at both ends (`±π F₀/duration`).
/// Those two times are its declared discontinuities (adaptive integrators end a step
/// on them), and they are kinks, not jumps: [`next_jump`](Forcing::next_jump) is `None`,
/// so no integrator restarts its state there.
///
/// # Examples
///
/// ```
/// use vibration::forcing::{Forcing, HalfSinePulse};
/// let p = HalfSinePulse::new(500.0, 0.25, 0.5)?;
/// assert_eq!((p.force(0.0), p.force(0.5), p.force(0.75)), (0.0, 500.0, 0.0)); // the peak at mid-pulse
/// assert!((p.force(0.375) - 500.0 * (0.25 * std::f64::consts::PI).sin()).abs() < 1e-12);
/// assert_eq!((p.next_discontinuity(0.0), p.next_discontinuity(0.25)), (Some(0.25), Some(0.75)));
/// assert_eq!(p.next_jump(0.0), None); // both ends are kinks
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HalfSinePulse<T> {
    amplitude: T,
    start: T,
    duration: T,
}

impl<T: Real> HalfSinePulse<T> {
    /// A pulse of peak `amplitude` from `start` (s) lasting `duration` (s).
    ///
    /// # Errors
    ///
    /// [`NonFinite`](VibrationError::NonFinite) for NaN or infinite input or an end time
    /// `start + duration` that overflows, [`NonPositive`](VibrationError::NonPositive)
    /// for a duration ≤ 0.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{forcing::HalfSinePulse, VibrationError};
    /// assert!(HalfSinePulse::new(500.0_f64, 0.0, 1e-3).is_ok());
    /// assert_eq!(
    ///     HalfSinePulse::new(500.0_f64, 0.0, 0.0),
    ///     Err(VibrationError::NonPositive { name: "duration", value: 0.0 })
    /// );
    /// assert!(HalfSinePulse::new(1.0_f64, f64::MAX, f64::MAX).is_err()); // the end overflows
    /// ```
    pub fn new(amplitude: T, start: T, duration: T) -> Result<Self> {
        let amplitude = finite("amplitude", amplitude)?;
        let start = finite("start time", start)?;
        let duration = positive("duration", duration)?;
        finite("pulse end time", start + duration)?;
        Ok(Self {
            amplitude,
            start,
            duration,
        })
    }

    /// The impulse `2 F₀ duration/π` delivered by the pulse (N·s for a force).
    ///
    /// ```
    /// let p = vibration::forcing::HalfSinePulse::new(500.0, 0.0, 1e-3)?;
    /// assert!((p.impulse() - 1.0 / std::f64::consts::PI).abs() < 1e-15);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn impulse(&self) -> T {
        T::lit(2.0) * self.amplitude * self.duration / T::pi()
    }
}

impl<T: Real> Forcing<T> for HalfSinePulse<T> {
    #[inline]
    fn force(&self, t: T) -> T {
        let s = (t - self.start) / self.duration;
        if s > T::zero() && s < T::one() {
            self.amplitude * (T::pi() * s).sin()
        } else {
            T::zero()
        }
    }

    /// The two ends `t₀` and `t₀ + duration` (kinks), whichever comes first after
    /// `after`.
    fn next_discontinuity(&self, after: T) -> Option<T> {
        let end = self.start + self.duration;
        [self.start, end].into_iter().find(|&e| e > after)
    }

    /// None: the force is continuous at both ends.
    fn next_jump(&self, after: T) -> Option<T> {
        let _ = after;
        None
    }
}
