//! The force of a rotating unbalance at constant speed.

use super::{Forcing, Harmonic};
use crate::Real;
use crate::error::{Result, non_negative};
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
