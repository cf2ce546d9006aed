//! Swept-sine (chirp) forcing with the phase integrated exactly.

use super::Forcing;
use crate::Real;
use crate::error::{Result, finite, non_negative, positive, representable};
use crate::units::RadPerSec;

/// How the frequency of a [`Chirp`] moves from its start to its end value.
///
/// # Examples
///
/// ```
/// use vibration::forcing::{Chirp, Sweep};
/// let c = Chirp::new(Sweep::Exponential, 1.0_f64, 1.0, 100.0, 0.0, 10.0)?;
/// assert!((c.omega_at(5.0) - 10.0).abs() < 1e-12); // the geometric mean halfway
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Sweep {
    /// `ω(τ) = ω₀ + (ω₁ − ω₀) τ/T`: the same time at every frequency step.
    Linear,
    /// `ω(τ) = ω₀ (ω₁/ω₀)^{τ/T}`: the same time per octave (both ends > 0).
    Exponential,
}

/// A swept sine `F(t) = F₀ cos φ(t)` during `start ≤ t ≤ start + duration`, 0
/// outside, whose instantaneous frequency `φ'(t) = ω(t)` (rad/s) moves from `ω₀` to `ω₁`
/// ([`Sweep`]). The phase is the exact integral of `ω` (with `τ = t − start`, `T` the
/// duration, `r = ω₁/ω₀`):
///
/// ```text
/// linear:       φ(τ) = ω₀ τ + (ω₁ − ω₀) τ²/(2T)
/// exponential:  φ(τ) = ω₀ T (r^{τ/T} − 1)/ln r     (→ ω₀ τ as r → 1, without cancellation)
/// ```
///
/// not a sum of `ω Δt` that drifts. Its two ends are declared discontinuities.
///
/// # Examples
///
/// ```
/// use vibration::forcing::{Chirp, Forcing};
/// let c = Chirp::linear(2.0_f64, 1.0, 21.0, 0.0, 10.0)?; // 1 → 21 rad/s over 10 s
/// assert_eq!(c.omega_at(5.0), 11.0);
/// assert!((c.phase_at(10.0) - 110.0).abs() < 1e-12); // the mean frequency × T
/// assert_eq!(c.force(0.0), 2.0);
/// assert_eq!(c.force(10.5), 0.0);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Chirp<T> {
    sweep: Sweep,
    amplitude: T,
    w0: T,
    w1: T,
    start: T,
    duration: T,
    /// `ln(ω₁/ω₀)` for the exponential sweep.
    log_ratio: T,
}

impl<T: Real> Chirp<T> {
    /// A sweep of amplitude `amplitude` from `omega_start` to `omega_end` (plain
    /// numbers in rad/s, or [`Hertz`](crate::units::Hertz)), from `start` (s) for
    /// `duration` (s).
    ///
    /// # Errors
    ///
    /// [`NonFinite`](VibrationError::NonFinite), [`Negative`](VibrationError::Negative)
    /// for a negative frequency, [`NonPositive`](VibrationError::NonPositive) for a
    /// duration ≤ 0 or, for the exponential sweep, a frequency of 0;
    /// [`Overflow`](VibrationError::Overflow) if the ratio `ln(ω₁/ω₀)`, the end time
    /// `start + duration` or the phase over the sweep `φ(T)` is not representable (the
    /// phase: beyond half the largest finite value), so that the force is finite at
    /// every finite `t`.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::forcing::{Chirp, Sweep};
    /// assert!(Chirp::new(Sweep::Exponential, 1.0_f64, 0.0, 10.0, 0.0, 1.0).is_err());
    /// assert!(Chirp::new(Sweep::Linear, 1.0_f64, 0.0, 10.0, 0.0, 0.0).is_err());
    /// // A phase of (ω₀ + ω₁)T/2 = 5e599 rad over the sweep is not representable.
    /// assert!(Chirp::new(Sweep::Linear, 1.0_f64, 0.0, 1e300, 0.0, 1e300).is_err());
    /// ```
    pub fn new(
        sweep: Sweep,
        amplitude: T,
        omega_start: impl Into<RadPerSec<T>>,
        omega_end: impl Into<RadPerSec<T>>,
        start: T,
        duration: T,
    ) -> Result<Self> {
        let amplitude = finite("amplitude", amplitude)?;
        let (w0, w1) = match sweep {
            Sweep::Linear => (
                non_negative("omega start", omega_start.into().value())?,
                non_negative("omega end", omega_end.into().value())?,
            ),
            Sweep::Exponential => (
                positive("omega start", omega_start.into().value())?,
                positive("omega end", omega_end.into().value())?,
            ),
        };
        let log_ratio = match sweep {
            Sweep::Linear => T::zero(),
            Sweep::Exponential => (w1 / w0).ln(),
        };
        crate::error::representable("sweep ratio", log_ratio)?;
        let start = finite("start time", start)?;
        let duration = positive("duration", duration)?;
        representable("sweep end time", start + duration)?;
        let chirp = Self {
            sweep,
            amplitude,
            w0,
            w1,
            start,
            duration,
            log_ratio,
        };
        // φ(τ) increases with τ: the phase at the end bounds every phase of the sweep,
        // and half the range leaves room for the rounding of each evaluation.
        representable("sweep phase", T::lit(2.0) * chirp.sweep_phase(duration))?;
        Ok(chirp)
    }

    /// A linear sweep (see [`new`](Self::new)).
    ///
    /// # Errors
    ///
    /// As [`new`](Self::new).
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::forcing::Chirp;
    /// assert_eq!(Chirp::linear(1.0_f64, 0.0, 10.0, 0.0, 2.0)?.omega_at(1.0), 5.0);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn linear(
        amplitude: T,
        omega_start: impl Into<RadPerSec<T>>,
        omega_end: impl Into<RadPerSec<T>>,
        start: T,
        duration: T,
    ) -> Result<Self> {
        Self::new(
            Sweep::Linear,
            amplitude,
            omega_start,
            omega_end,
            start,
            duration,
        )
    }

    /// An exponential sweep (see [`new`](Self::new)).
    ///
    /// # Errors
    ///
    /// As [`new`](Self::new).
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::forcing::Chirp;
    /// let c = Chirp::exponential(1.0_f64, 1.0, 4.0, 0.0, 2.0)?;
    /// assert!((c.omega_at(1.0) - 2.0).abs() < 1e-15);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn exponential(
        amplitude: T,
        omega_start: impl Into<RadPerSec<T>>,
        omega_end: impl Into<RadPerSec<T>>,
        start: T,
        duration: T,
    ) -> Result<Self> {
        Self::new(
            Sweep::Exponential,
            amplitude,
            omega_start,
            omega_end,
            start,
            duration,
        )
    }

    /// `τ/T` clamped to the sweep.
    fn progress(&self, t: T) -> T {
        ((t - self.start) / self.duration)
            .max(T::zero())
            .min(T::one())
    }

    /// The instantaneous frequency `ω(t)` in rad/s (its end values outside the sweep).
    ///
    /// ```
    /// use vibration::forcing::Chirp;
    /// let c = Chirp::linear(1.0_f64, 2.0, 4.0, 1.0, 1.0)?;
    /// assert_eq!((c.omega_at(0.0), c.omega_at(1.5), c.omega_at(9.0)), (2.0, 3.0, 4.0));
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn omega_at(&self, t: T) -> T {
        let s = self.progress(t);
        match self.sweep {
            Sweep::Linear => self.w0 + (self.w1 - self.w0) * s,
            // Between ω₀ and ω₁ also where the rounding of exp would leave that interval
            // (an end frequency next to the largest finite value).
            Sweep::Exponential => (self.w0 * (self.log_ratio * s).exp())
                .max(self.w0.min(self.w1))
                .min(self.w0.max(self.w1)),
        }
    }

    /// The phase `φ(t)` in rad (0 at the start; see the type's formulas; continued at
    /// the end frequency after the sweep, where it grows as `ω₁(t − t_end)` without
    /// bound: +∞ once that leaves the range of `T`; the force is 0 there).
    ///
    /// ```
    /// use vibration::forcing::Chirp;
    /// let c = Chirp::exponential(1.0_f64, 2.0, 2.0 * (1.0 + 1e-12), 0.0, 1.0)?; // r → 1
    /// assert!((c.phase_at(0.5) - 1.0).abs() < 1e-12);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn phase_at(&self, t: T) -> T {
        let tau = (t - self.start).max(T::zero());
        let within = tau.min(self.duration);
        let after = tau - within;
        // ω₁ = 0 adds no phase after the sweep, however long after (also for an
        // infinite `after`, where 0·∞ would be NaN).
        let continued = if self.w1 == T::zero() {
            T::zero()
        } else {
            self.w1 * after
        };
        self.sweep_phase(within) + continued
    }

    /// The phase `φ(τ)` at `0 ≤ τ ≤ T` into the sweep, formed so that no intermediate
    /// exceeds `max(φ(τ), τ)`: representable whenever `φ(T)` is.
    fn sweep_phase(&self, tau: T) -> T {
        let s = tau / self.duration;
        match self.sweep {
            // τ times the mean frequency over [0, τ], ω₀ + (ω₁ − ω₀) s/2.
            Sweep::Linear => tau * (self.w0 + (self.w1 - self.w0) * (s * T::lit(0.5))),
            Sweep::Exponential => {
                // ω₀ T (e^{λ s} − 1)/λ with λ = ln r, as ω₀ τ · expm1(x)/x with x = λ s:
                // accurate for every x (expm1 has no cancellation; x = 0 is the removable
                // singularity, value 1). The product is ordered so that its partial
                // product stays below φ(τ) (g > 1) or τ (g ≤ 1).
                let x = self.log_ratio * s;
                let g = if x == T::zero() {
                    T::one()
                } else {
                    x.exp_m1() / x
                };
                if g > T::one() {
                    self.w0 * tau * g
                } else {
                    self.w0 * (tau * g)
                }
            }
        }
    }
}

impl<T: Real> Forcing<T> for Chirp<T> {
    #[inline]
    fn force(&self, t: T) -> T {
        let tau = t - self.start;
        if tau >= T::zero() && tau <= self.duration {
            self.amplitude * self.phase_at(t).cos()
        } else {
            T::zero()
        }
    }

    /// The start and the end of the sweep.
    fn next_discontinuity(&self, after: T) -> Option<T> {
        let end = self.start + self.duration;
        [self.start, end].into_iter().find(|&e| e > after)
    }
}

#[cfg(doc)]
use crate::VibrationError;
