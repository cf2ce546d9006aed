//! A step (switched-on constant) load.

use super::Forcing;
use crate::Real;
#[cfg(doc)]
use crate::VibrationError;
use crate::error::{Result, finite};

/// A step `F(t) = F₀` for `t ≥ t₀` and 0 before; with `t₀ = 0` a constant load.
///
/// # Examples
///
/// ```
/// use vibration::forcing::{Forcing, Step};
/// let f = Step::new(5.0, 1.0)?;
/// assert_eq!((f.force(0.999), f.force(1.0)), (0.0, 5.0));
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Step<T> {
    amplitude: T,
    start: T,
}

impl<T: Real> Step<T> {
    /// A step of height `amplitude` switched on at `start` (s).
    ///
    /// # Errors
    ///
    /// [`NonFinite`](VibrationError::NonFinite) for NaN or infinite input.
    ///
    /// # Examples
    ///
    /// ```
    /// assert!(vibration::forcing::Step::new(1.0, f64::INFINITY).is_err());
    /// ```
    pub fn new(amplitude: T, start: T) -> Result<Self> {
        Ok(Self {
            amplitude: finite("amplitude", amplitude)?,
            start: finite("start time", start)?,
        })
    }

    /// A constant load `F₀` for all `t ≥ 0`.
    ///
    /// # Errors
    ///
    /// [`NonFinite`](VibrationError::NonFinite) for NaN or infinite input.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::forcing::{Forcing, Step};
    /// assert_eq!(Step::constant(2.0)?.force(1e9), 2.0);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn constant(amplitude: T) -> Result<Self> {
        Self::new(amplitude, T::zero())
    }

    /// Step height F₀.
    ///
    /// ```
    /// assert_eq!(vibration::forcing::Step::constant(2.0)?.amplitude(), 2.0);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn amplitude(&self) -> T {
        self.amplitude
    }

    /// Switch-on time t₀ in s.
    ///
    /// ```
    /// assert_eq!(vibration::forcing::Step::new(2.0, 0.5)?.start(), 0.5);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn start(&self) -> T {
        self.start
    }
}

impl<T: Real> Forcing<T> for Step<T> {
    #[inline]
    fn force(&self, t: T) -> T {
        if t >= self.start {
            self.amplitude
        } else {
            T::zero()
        }
    }

    /// The switch-on time, if it is after `after`.
    fn next_discontinuity(&self, after: T) -> Option<T> {
        (self.start > after).then_some(self.start)
    }
}
