//! The force of a rotating unbalance, at constant speed or running up.

use super::{Forcing, Harmonic};
use crate::Real;
use crate::error::{Result, non_negative, representable};
use crate::numerics::scale::phase_sin_cos;
use crate::units::RadPerSec;
#[cfg(doc)]
use crate::{
    VibrationError,
    units::{Hertz, Rpm},
};

/// The force of a rotating unbalance (a washing machine drum, an unbalanced rotor):
/// `F(t) = mₑ e ω² cos(ω t + φ)`.
///
/// `unbalance_mass` mₑ in kg, `eccentricity` e in m, `omega` ω in **rad/s** (or [`Rpm`],
/// [`Hertz`]), `phase` φ in rad. The amplitude grows with ω², which is why an unbalanced
/// machine shakes hardest at high speed above resonance.
///
/// **Which mass goes into the system.** The standard model is
/// `M x'' + c x' + k x = mₑ e ω² cos(ωt + φ)` where `M` is the **total** vibrating mass of
/// the machine, *including* the unbalance mass `mₑ` (it moves with the frame and also
/// whirls about it). Build the system with `M`, not `M − mₑ`: for a 60 kg drum with a
/// 0.5 kg unbalance on 40 kN/m mounts the critical speed `√(k/M)` is 245.5 rpm with
/// M = 60.5 kg, and 246.6 rpm if the unbalance were left out.
///
/// # Examples
///
/// ```
/// use vibration::forcing::{Forcing, RotatingUnbalance};
/// let drum = RotatingUnbalance::new(0.5, 0.2, 100.0, 0.0)?; // 0.5 kg at 0.2 m, 100 rad/s
/// assert_eq!(drum.amplitude(), 1_000.0); // N
/// assert_eq!(drum.force(0.0), 1_000.0);
/// assert_eq!(drum.as_harmonic().omega(), 100.0);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RotatingUnbalance<T> {
    harmonic: Harmonic<T>,
}

impl<T: Real> RotatingUnbalance<T> {
    /// An unbalance mₑ (kg) at radius e (m) spinning at ω (a plain number in **rad/s**, or
    /// [`Rpm`], [`Hertz`]) with phase φ (rad).
    ///
    /// # Errors
    ///
    /// [`NonFinite`](VibrationError::NonFinite), [`Negative`](VibrationError::Negative)
    /// for mₑ, e or ω below zero, [`Overflow`](VibrationError::Overflow) if mₑ e ω²
    /// overflows.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::forcing::RotatingUnbalance;
    /// use vibration::units::Rpm;
    /// let spin = RotatingUnbalance::new(0.5, 0.25, Rpm(1200.0), 0.0)?;
    /// assert!((spin.amplitude() - 0.5 * 0.25 * (40.0 * std::f64::consts::PI).powi(2)).abs() < 1e-9);
    /// assert!(RotatingUnbalance::new(-0.5, 0.2, 100.0, 0.0).is_err());
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn new(
        unbalance_mass: T,
        eccentricity: T,
        omega: impl Into<RadPerSec<T>>,
        phase: T,
    ) -> Result<Self> {
        let me = non_negative("unbalance mass", unbalance_mass)?;
        let e = non_negative("eccentricity", eccentricity)?;
        let w = non_negative("omega", omega.into().value())?;
        let amplitude = crate::error::representable("unbalance force", me * e * w * w)?;
        Ok(Self {
            harmonic: Harmonic::new(amplitude, w, phase)?,
        })
    }

    /// Force amplitude mₑ e ω² (N).
    ///
    /// ```
    /// let u = vibration::forcing::RotatingUnbalance::new(1.0, 0.01, 10.0, 0.0)?;
    /// assert_eq!(u.amplitude(), 1.0);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn amplitude(&self) -> T {
        self.harmonic.amplitude
    }

    /// The same force as a [`Harmonic`], for the closed forms.
    ///
    /// ```
    /// let u = vibration::forcing::RotatingUnbalance::new(1.0, 0.01, 10.0, 0.0)?;
    /// assert_eq!(u.as_harmonic().amplitude(), 1.0);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn as_harmonic(&self) -> Harmonic<T> {
        self.harmonic
    }
}

impl<T: Real> Forcing<T> for RotatingUnbalance<T> {
    #[inline]
    fn force(&self, t: T) -> T {
        self.harmonic.force(t)
    }
}

/// The force of a rotating unbalance whose speed ramps linearly (a drum or rotor
/// running up or down): `ω(t)` goes from `ω₀` to `ω₁` over `start ≤ t ≤ start +
/// duration`, constant before and after, and with the rotation angle `θ(t) = ∫ω` (exact,
/// `θ = 0` at `start`)
///
/// ```text
/// F(t) = mₑ e (ω² cos θ + ω' sin θ)
/// ```
///
/// — the inertial reaction of the unbalance `mₑ` at radius `e` along the measured axis,
/// including the tangential term of the angular acceleration `ω'` (rad/s²). Build the
/// system with the total vibrating mass (see [`RotatingUnbalance`]). The ends of the
/// ramp (where `ω'` jumps) are declared discontinuities.
///
/// # Examples
///
/// ```
/// use vibration::forcing::{Forcing, RunUp};
/// use vibration::units::Rpm;
/// // 0.5 kg at 0.25 m, from 0 to 1200 rpm in 20 s.
/// let drum = RunUp::linear(0.5_f64, 0.25, 0.0, Rpm(1200.0), 0.0, 20.0)?;
/// assert!((drum.omega_at(10.0) - 20.0 * std::f64::consts::PI).abs() < 1e-12); // 600 rpm
/// let w = drum.omega_at(25.0);
/// assert!((drum.force(25.0).abs() - 0.5 * 0.25 * w * w * drum.angle_at(25.0).cos().abs()).abs() < 1e-9);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunUp<T> {
    me_e: T,
    w0: T,
    w1: T,
    start: T,
    duration: T,
}

impl<T: Real> RunUp<T> {
    /// An unbalance `unbalance_mass` (kg) at `eccentricity` (m) whose speed ramps from
    /// `omega_start` to `omega_end` (rad/s, or [`Rpm`]/[`Hertz`]) over `duration` (s)
    /// from `start` (s).
    ///
    /// # Errors
    ///
    /// [`NonFinite`](VibrationError::NonFinite), [`Negative`](VibrationError::Negative)
    /// for a negative mass, radius or speed, [`NonPositive`](VibrationError::NonPositive)
    /// for a duration ≤ 0, [`Overflow`](VibrationError::Overflow) if `mₑ e`, the angular
    /// acceleration `(ω₁ − ω₀)/T`, the end time `start + duration`, the force bound
    /// `mₑ e (max ω² + |ω'|)` or the angle over the ramp `(ω₀ + ω₁)T/2` is not
    /// representable (the last two: beyond half the largest finite value), so that the
    /// force is finite at every finite `t`.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::forcing::RunUp;
    /// assert!(RunUp::linear(0.5_f64, 0.25, 0.0, 100.0, 0.0, 0.0).is_err());
    /// assert!(RunUp::linear(-0.5_f64, 0.25, 0.0, 100.0, 0.0, 1.0).is_err());
    /// // ω' = 1e150 / 5e-324 s is not representable.
    /// assert!(RunUp::linear(1.0_f64, 1.0, 0.0, 1e150, 0.0, 5e-324).is_err());
    /// ```
    pub fn linear(
        unbalance_mass: T,
        eccentricity: T,
        omega_start: impl Into<RadPerSec<T>>,
        omega_end: impl Into<RadPerSec<T>>,
        start: T,
        duration: T,
    ) -> Result<Self> {
        let me = non_negative("unbalance mass", unbalance_mass)?;
        let e = non_negative("eccentricity", eccentricity)?;
        let w0 = non_negative("omega start", omega_start.into().value())?;
        let w1 = non_negative("omega end", omega_end.into().value())?;
        let start = crate::error::finite("start time", start)?;
        let duration = crate::error::positive("duration", duration)?;
        let me_e = representable("unbalance moment", me * e)?;
        let alpha = representable("angular acceleration", (w1 - w0) / duration)?;
        let wm = w0.max(w1);
        // |F| ≤ mₑe(ω² + |ω'|); half the range leaves room for the rounding of `force`.
        let two = T::lit(2.0);
        representable("unbalance force", two * (me_e * (wm * wm + alpha.abs())))?;
        representable("ramp end time", start + duration)?;
        let run_up = Self {
            me_e,
            w0,
            w1,
            start,
            duration,
        };
        // θ increases over the ramp: its value at the end bounds the angle on the ramp.
        representable("run-up angle", two * run_up.ramp_angle(duration))?;
        Ok(run_up)
    }

    /// The speed `ω(t)` in rad/s.
    pub fn omega_at(&self, t: T) -> T {
        let s = ((t - self.start) / self.duration)
            .max(T::zero())
            .min(T::one());
        self.w0 + (self.w1 - self.w0) * s
    }

    /// The angular acceleration `ω'(t)` in rad/s² (0 outside the ramp).
    pub fn angular_acceleration_at(&self, t: T) -> T {
        let tau = t - self.start;
        if tau >= T::zero() && tau < self.duration {
            (self.w1 - self.w0) / self.duration
        } else {
            T::zero()
        }
    }

    /// The rotation angle `θ(t) = ∫ω dt` in rad, 0 at the start of the ramp (negative
    /// before it), integrated exactly. Before and after the ramp it grows as `ω₀τ` and
    /// `ω₁(τ − T)` without bound: ±∞ once that leaves the range of `T` (the
    /// [`force`](Forcing::force) reduces the angle modulo 2π and stays finite).
    pub fn angle_at(&self, t: T) -> T {
        let tau = t - self.start;
        if tau <= T::zero() {
            return self.w0 * tau;
        }
        let within = tau.min(self.duration);
        let after = if self.w1 == T::zero() {
            T::zero()
        } else {
            self.w1 * (tau - within)
        };
        self.ramp_angle(within) + after
    }

    /// The angle `θ(τ)` at `0 ≤ τ ≤ T` into the ramp, `τ` times the mean speed over
    /// `[0, τ]`: no intermediate exceeds `θ(τ)`.
    fn ramp_angle(&self, tau: T) -> T {
        let s = tau / self.duration;
        tau * (self.w0 + (self.w1 - self.w0) * (s * T::lit(0.5)))
    }

    /// `(sin θ, cos θ)` at `t`, with the constant-speed parts reduced modulo 2π where
    /// their angle leaves the range of `T`.
    fn angle_sin_cos(&self, t: T) -> (T, T) {
        let end = self.start + self.duration;
        if t <= self.start {
            phase_sin_cos(self.w0, t, self.start, T::zero())
        } else if t <= end {
            self.ramp_angle(t - self.start).sin_cos()
        } else {
            let at_end = self.ramp_angle(self.duration) % T::two_pi();
            phase_sin_cos(self.w1, t, end, at_end)
        }
    }
}

impl<T: Real> Forcing<T> for RunUp<T> {
    #[inline]
    fn force(&self, t: T) -> T {
        let w = self.omega_at(t);
        let (s, c) = self.angle_sin_cos(t);
        self.me_e * (w * w * c + self.angular_acceleration_at(t) * s)
    }

    /// The two ends of the ramp.
    fn next_discontinuity(&self, after: T) -> Option<T> {
        let end = self.start + self.duration;
        [self.start, end].into_iter().find(|&e| e > after)
    }
}
