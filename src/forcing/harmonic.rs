//! Harmonic forcing.

use super::Forcing;
use crate::error::{Result, finite, non_negative, representable};
use crate::numerics::scale::phase_sin_cos;
use crate::units::RadPerSec;
use crate::{BaseExcited, Real, ScalarSystem};
#[cfg(doc)]
use crate::{
    VibrationError,
    units::{Hertz, Rpm},
};

/// Harmonic forcing `F(t) = F₀ cos(ω t + φ)`.
///
/// `amplitude` F₀ in force units, `omega` ω in **rad/s**, `phase` φ in rad. The sine form
/// `F₀ sin ωt` is φ = −π/2 ([`Harmonic::sine`]).
///
/// # Examples
///
/// ```
/// use vibration::forcing::{Forcing, Harmonic};
/// let f = Harmonic::new(3.0, 2.0, 0.5)?;
/// assert_eq!(f.force(1.0), 3.0 * 2.5_f64.cos());
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Harmonic<T> {
    pub(super) amplitude: T,
    pub(super) omega: T,
    pub(super) phase: T,
}

impl<T: Real> Harmonic<T> {
    /// `F₀ cos(ω t + φ)` from amplitude F₀, angular frequency ω (≥ 0; ω = 0 is the static
    /// load `F₀ cos φ`) and phase φ (rad). `omega` is a plain number in **rad/s**, a
    /// [`RadPerSec`], or a [`Hertz`] / [`Rpm`] converted to rad/s (see [`units`](crate::units)).
    ///
    /// # Errors
    ///
    /// [`NonFinite`](VibrationError::NonFinite) for NaN or infinite input,
    /// [`Negative`](VibrationError::Negative) for ω < 0.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::forcing::Harmonic;
    /// use vibration::units::Hertz;
    /// let mains = Harmonic::new(325.0, Hertz(50.0), 0.0)?; // 230 V rms at 50 Hz
    /// assert!((mains.omega() - 100.0 * std::f64::consts::PI).abs() < 1e-12);
    /// assert!(Harmonic::new(1.0, -1.0, 0.0).is_err());
    /// assert!(Harmonic::new(1.0, 0.0, f64::NAN).is_err());
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn new(amplitude: T, omega: impl Into<RadPerSec<T>>, phase: T) -> Result<Self> {
        Ok(Self {
            amplitude: finite("amplitude", amplitude)?,
            omega: non_negative("omega", omega.into().value())?,
            phase: finite("phase", phase)?,
        })
    }

    /// `F₀ cos ωt` (`omega` as in [`new`](Self::new)).
    ///
    /// # Errors
    ///
    /// As [`new`](Self::new).
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::forcing::{Forcing, Harmonic};
    /// assert_eq!(Harmonic::cosine(2.0, 1.0)?.force(0.0), 2.0);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn cosine(amplitude: T, omega: impl Into<RadPerSec<T>>) -> Result<Self> {
        Self::new(amplitude, omega, T::zero())
    }

    /// `F₀ sin ωt`, stored as φ = −π/2 rounded to the scalar type (`omega` as in
    /// [`new`](Self::new)).
    ///
    /// # Errors
    ///
    /// As [`new`](Self::new).
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::forcing::{Forcing, Harmonic};
    /// let f = Harmonic::sine(2.0, 1.0)?;
    /// assert!((f.force(std::f64::consts::FRAC_PI_2) - 2.0).abs() < 1e-15);
    /// assert_eq!(f.phase(), -std::f64::consts::FRAC_PI_2);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn sine(amplitude: T, omega: impl Into<RadPerSec<T>>) -> Result<Self> {
        Self::new(amplitude, omega, -T::frac_pi_2())
    }

    /// Amplitude F₀.
    ///
    /// ```
    /// assert_eq!(vibration::forcing::Harmonic::cosine(2.0, 1.0)?.amplitude(), 2.0);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn amplitude(&self) -> T {
        self.amplitude
    }

    /// Angular frequency ω in **rad/s**.
    ///
    /// ```
    /// assert_eq!(vibration::forcing::Harmonic::cosine(2.0, 1.5)?.omega(), 1.5);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn omega(&self) -> T {
        self.omega
    }

    /// Phase φ in rad.
    ///
    /// ```
    /// assert_eq!(vibration::forcing::Harmonic::new(2.0, 1.5, 0.25)?.phase(), 0.25);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn phase(&self) -> T {
        self.phase
    }
}

impl<T: Real> BaseExcited<T> {
    /// The force `c y' + k y` for the harmonic base motion `y(t) = Y cos(ωt)`, as a
    /// [`Harmonic`]: amplitude `Y |k + icω|` (N) and phase
    /// `atan2(cω, k)` (rad). Driving the system with it gives the absolute motion, whose
    /// steady state is `|T| Y cos(ωt + arg T)` with the transmissibility
    /// `T = (k + icω)/(k − mω² + icω)`.
    ///
    /// `amplitude` Y in m, `omega` ω a plain number in **rad/s**, a
    /// [`RadPerSec`] or a [`Hertz`].
    ///
    /// # Errors
    ///
    /// [`NonFinite`](crate::VibrationError::NonFinite) or
    /// [`Negative`](crate::VibrationError::Negative) (ω < 0);
    /// [`Overflow`](crate::VibrationError::Overflow) if the amplitude overflows.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{BaseExcited, ClosedForm, ScalarSystem};
    /// // Undamped, driven at ω = √2·ω₀: the classic crossover where |T| = 1.
    /// let s = BaseExcited::new(1.0, 0.0, 1.0)?;
    /// let f = s.harmonic_base_force(0.01, 2.0_f64.sqrt())?;
    /// let r = s.harmonic_response(f, 0.0, 0.0)?;
    /// assert!((r.steady_amplitude()? - 0.01).abs() < 1e-16);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn harmonic_base_force(
        &self,
        amplitude: T,
        omega: impl Into<RadPerSec<T>>,
    ) -> Result<Harmonic<T>> {
        let y = finite("amplitude", amplitude)?;
        let w = non_negative("omega", omega.into().value())?;
        let (c, k) = (self.damping(), self.stiffness());
        let cw = c * w;
        let f0 = representable("base force amplitude", y * k.hypot(cw))?;
        Harmonic::new(f0, w, cw.atan2(k))
    }
}

impl<T: Real> Forcing<T> for Harmonic<T> {
    #[inline]
    fn force(&self, t: T) -> T {
        self.amplitude * phase_sin_cos(self.omega, t, T::zero(), self.phase).1
    }
}
