//! A rectangular pulse.

use super::Forcing;
use crate::Real;
#[cfg(doc)]
use crate::VibrationError;
use crate::error::{Result, finite, non_negative};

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
