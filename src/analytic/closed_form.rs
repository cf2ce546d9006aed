//! [`ClosedForm`]: the closed-form responses as methods of every [`ScalarSystem`].

use super::{FreeResponse, HarmonicResponse, ImpulseResponse, StepResponse};
use crate::error::Result;
use crate::forcing::{Harmonic, Step};
use crate::{Real, ScalarSystem};

/// The closed-form responses of a one-degree-of-freedom system, as methods: implemented
/// for every [`ScalarSystem`] (including `dyn ScalarSystem<T>`), so that
/// `system.harmonic_response(..)` reads as a question to the model. Each method is the
/// constructor of its response type ([`FreeResponse::new`], …) and nothing more.
///
/// Bring it into scope with `use vibration::prelude::*` or
/// `use vibration::analytic::ClosedForm`.
///
/// # Examples
///
/// ```
/// use vibration::analytic::ClosedForm;
/// use vibration::{forcing::Step, MassSpringDamper, ScalarSystem};
///
/// let s = MassSpringDamper::new(1.0_f64, 5.0, 4.0)?;
/// let free = s.free_response(1.0, 0.0)?;
/// let step = s.step_response(Step::constant(8.0)?)?;
/// assert!((step.at(100.0)?.x - 2.0).abs() < 1e-14); // F₀/k
/// assert!(free.at(100.0)?.x.abs() < 1e-14);
/// // Any ScalarSystem, also behind a trait object.
/// let boxed: Box<dyn ScalarSystem<f64>> = Box::new(s);
/// assert_eq!(boxed.free_response(1.0, 0.0)?.at(0.5)?, free.at(0.5)?);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
pub trait ClosedForm<T: Real>: ScalarSystem<T> {
    /// The closed-form free response from `x(0) = x0`, `v(0) = v0`; see
    /// [`FreeResponse`].
    ///
    /// # Errors
    ///
    /// As [`FreeResponse::new`].
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{analytic::ClosedForm, MassSpringDamper};
    /// let x = MassSpringDamper::new(1.0_f64, 0.0, 1.0)?.free_response(1.0, 0.0)?.at(2.0)?.x;
    /// assert_eq!(x, 2.0_f64.cos());
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn free_response(&self, x0: T, v0: T) -> Result<FreeResponse<T>> {
        FreeResponse::new(self, x0, v0)
    }

    /// The closed-form response to `F₀ cos(ωt + φ)` from `x(0) = x0`, `v(0) = v0`; see
    /// [`HarmonicResponse`].
    ///
    /// # Errors
    ///
    /// As [`HarmonicResponse::new`].
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{analytic::ClosedForm, forcing::Harmonic, MassSpringDamper};
    /// let s = MassSpringDamper::new(1.0_f64, 0.0, 1.0)?;
    /// let r = s.harmonic_response(Harmonic::cosine(1.0, 2.0)?, 0.0, 0.0)?;
    /// assert!((r.steady_amplitude()? - 1.0 / 3.0).abs() < 1e-16);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn harmonic_response(&self, force: Harmonic<T>, x0: T, v0: T) -> Result<HarmonicResponse<T>> {
        HarmonicResponse::new(self, force, x0, v0)
    }

    /// The closed-form response from rest to a step; see [`StepResponse`].
    ///
    /// # Errors
    ///
    /// As [`StepResponse::new`].
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{analytic::ClosedForm, forcing::Step, MassSpringDamper};
    /// let r = MassSpringDamper::new(1.0_f64, 5.0, 4.0)?.step_response(Step::constant(8.0)?)?;
    /// assert!((r.at(100.0)?.x - 2.0).abs() < 1e-14);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn step_response(&self, step: Step<T>) -> Result<StepResponse<T>> {
        StepResponse::new(self, step)
    }

    /// The closed-form response from rest to an impulse `impulse` (N·s) at `time` (s);
    /// see [`ImpulseResponse`].
    ///
    /// # Errors
    ///
    /// As [`ImpulseResponse::new`].
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{analytic::ClosedForm, MassSpringDamper};
    /// let h = MassSpringDamper::new(1.0_f64, 0.0, 1.0)?.impulse_response(1.0, 0.0)?;
    /// assert_eq!(h.at(0.0)?.v, 1.0);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn impulse_response(&self, impulse: T, time: T) -> Result<ImpulseResponse<T>> {
        ImpulseResponse::new(self, impulse, time)
    }
}

impl<T: Real, S: ScalarSystem<T> + ?Sized> ClosedForm<T> for S {}
