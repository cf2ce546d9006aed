use super::kernel::Forced;
use super::{Motion, Roots, check_time};
use crate::error::{Result, finite, non_negative};
use crate::forcing::Step;
use crate::{Real, ScalarSystem};

/// The response from rest to a step `F(t) = F₀` for `t ≥ t₀` (0 before):
///
/// ```text
/// x(t) = (F₀/k) [1 − e^{−στ}(C(τ) + σ S(τ))],   τ = t − t₀
/// ```
///
/// (with `C`, `S` as in [`FreeResponse`](super::FreeResponse)), evaluated as
/// `F₀ f[0, λ₁, λ₂](τ)/m`, so the small-τ behaviour `x ≈ F₀τ²/2m` keeps full relative
/// accuracy and nothing cancels near ζ = 1 or overflows at ζ = 50. The velocity is exactly
/// `F₀/m` times the unit impulse response. Units: `F₀` in N, `x` in m, `t` in s.
///
/// # Examples
///
/// ```
/// use vibration::{forcing::Step, MassSpringDamper, ClosedForm, ScalarSystem};
///
/// let s = MassSpringDamper::new(1.0_f64, 2.0, 1.0)?; // critically damped
/// let r = s.step_response(Step::constant(3.0)?)?;
/// let t = 2.0_f64;
/// let exact = 3.0 * (1.0 - (1.0 + t) * (-t).exp());
/// assert!((r.at(t)?.x - exact).abs() < 1e-15);
/// assert_eq!(r.static_deflection()?, 3.0); // F₀/k
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepResponse<T> {
    pub(super) roots: Roots<T>,
    pub(super) forced: Forced<T>,
    pub(super) step: Step<T>,
    /// `F₀/m` in the normalised units of [`Roots`].
    pub(super) drive: T,
}

impl<T: Real> StepResponse<T> {
    /// The step response of `system` to `step`, from rest.
    ///
    /// The system is at rest at t = 0 and stays there until the step starts at `t₀ ≥ 0`.
    ///
    /// # Errors
    ///
    /// [`Negative`](crate::VibrationError::Negative) for a step that starts before
    /// t = 0 (the response starts from rest at t = 0); a parameter error for an invalid
    /// user [`ScalarSystem`] or a non-finite step.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{analytic::StepResponse, forcing::Step, MassSpringDamper};
    /// let s = MassSpringDamper::new(1.0_f64, 0.5, 2.0)?;
    /// let r = StepResponse::new(&s, Step::new(1.0, 1.0)?)?;
    /// assert_eq!(r.at(0.5)?.x, 0.0); // before the step: at rest
    /// assert!(StepResponse::new(&s, Step::new(1.0, -1.0)?).is_err());
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn new<S: ScalarSystem<T> + ?Sized>(system: &S, step: Step<T>) -> Result<Self> {
        finite("amplitude", step.amplitude())?;
        non_negative("step start", step.start())?;
        let roots = Roots::new(system.mass(), system.damping(), system.stiffness())?;
        Ok(Self {
            forced: roots.forced(T::zero()),
            drive: roots.acceleration_of(step.amplitude()),
            roots,
            step,
        })
    }

    /// The static deflection `F₀/k` the response settles to (for a series RLC, the final
    /// charge `C V₀`).
    ///
    /// # Errors
    ///
    /// [`Unbounded`](crate::VibrationError::Unbounded) for `k = 0` and `F₀ ≠ 0` (no
    /// spring: the mass drifts for ever); [`Overflow`](crate::VibrationError::Overflow)
    /// if `F₀/k` is not representable.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{forcing::Step, MassSpringDamper, ClosedForm, ScalarSystem, VibrationError};
    /// let r = MassSpringDamper::new(1.0_f64, 0.5, 4.0)?.step_response(Step::constant(2.0)?)?;
    /// assert_eq!(r.static_deflection()?, 0.5);
    /// let free_mass = MassSpringDamper::new(1.0_f64, 0.5, 0.0)?;
    /// assert!(matches!(
    ///     free_mass.step_response(Step::constant(2.0)?)?.static_deflection(),
    ///     Err(VibrationError::Unbounded { .. })
    /// ));
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn static_deflection(&self) -> Result<T> {
        let f0 = self.step.amplitude();
        if f0 == T::zero() {
            return Ok(T::zero());
        }
        if self.roots.k == T::zero() {
            return Err(crate::VibrationError::Unbounded {
                quantity: "static deflection",
            });
        }
        crate::error::representable("static deflection", f0 / self.roots.k)
    }

    /// Displacement, velocity and acceleration at time `t ≥ 0` (s); zero (rest) for
    /// `t < t₀`.
    ///
    /// # Errors
    ///
    /// [`NonFinite`](crate::VibrationError::NonFinite) or
    /// [`Negative`](crate::VibrationError::Negative) for a bad `t`;
    /// [`Overflow`](crate::VibrationError::Overflow) if not representable.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{forcing::Step, MassSpringDamper, ClosedForm, ScalarSystem};
    /// let s = MassSpringDamper::new(2.0_f64, 0.0, 8.0)?;
    /// let r = s.step_response(Step::constant(1.0)?)?;
    /// let m = r.at(1e-6)?;
    /// assert!((m.x / (0.25e-12) - 1.0).abs() < 1e-10); // F₀t²/2m
    /// // t² = 1e-324 underflows, F₀t²/2m = 5e-295 does not: no digit is lost.
    /// let big = MassSpringDamper::new(1.0_f64, 0.0, 1.0)?.step_response(Step::constant(1e30)?)?;
    /// assert!((big.at(1e-162)?.x / 5e-295 - 1.0).abs() < 1e-15);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn at(&self, t: T) -> Result<Motion<T>> {
        let t = check_time(t)?;
        if t < self.step.start() {
            return Ok(Motion::zero());
        }
        let tau = self.roots.time(t - self.step.start());
        let basis = self.roots.basis(tau);
        let [y, dy, ddy] = self
            .roots
            .forced_unit(&self.forced, &basis, tau, self.drive);
        self.roots
            .physical(Motion {
                x: y.re,
                v: dy.re,
                a: ddy.re,
            })
            .checked()
    }
}

/// The response from rest to an impulse `I δ(t − t₀)` (I in N·s): the system leaves
/// `t₀` with velocity `I/m` and moves freely,
///
/// ```text
/// x(t) = (I/m) e^{−στ} S(τ),   τ = t − t₀ ≥ 0
/// ```
///
/// zero before `t₀`. With `I = 1` this is the impulse response function `h(t)`.
///
/// # Examples
///
/// ```
/// use vibration::{MassSpringDamper, ClosedForm, ScalarSystem};
/// let s = MassSpringDamper::new(1.0_f64, 0.0, 1.0)?;
/// let h = s.impulse_response(2.0, 0.0)?;
/// assert!((h.at(1.0)?.x - 2.0 * 1.0_f64.sin()).abs() < 1e-15);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ImpulseResponse<T> {
    roots: Roots<T>,
    impulse: T,
    time: T,
    /// `I/m` in the normalised units of [`Roots`].
    velocity: T,
}

impl<T: Real> ImpulseResponse<T> {
    /// The response of `system` to an impulse `impulse` (N·s) applied at `time ≥ 0` (s);
    /// the system is at rest from t = 0 until then.
    ///
    /// # Errors
    ///
    /// [`NonFinite`](crate::VibrationError::NonFinite) for NaN or infinite input;
    /// [`Negative`](crate::VibrationError::Negative) for `time < 0`; a parameter error
    /// for an invalid user [`ScalarSystem`].
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{analytic::ImpulseResponse, MassSpringDamper};
    /// let s = MassSpringDamper::new(1.0_f64, 0.0, 1.0)?;
    /// assert!(ImpulseResponse::new(&s, 1.0, f64::NAN).is_err());
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn new<S: ScalarSystem<T> + ?Sized>(system: &S, impulse: T, time: T) -> Result<Self> {
        let roots = Roots::new(system.mass(), system.damping(), system.stiffness())?;
        let impulse = finite("impulse", impulse)?;
        Ok(Self {
            velocity: roots.velocity_of(impulse),
            roots,
            impulse,
            time: non_negative("impulse time", time)?,
        })
    }

    /// Displacement, velocity and acceleration at time `t ≥ 0` (s); zero (rest) before
    /// the impulse.
    ///
    /// # Errors
    ///
    /// [`NonFinite`](crate::VibrationError::NonFinite) or
    /// [`Negative`](crate::VibrationError::Negative) for a bad `t`;
    /// [`Overflow`](crate::VibrationError::Overflow) if not representable.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{MassSpringDamper, ClosedForm, ScalarSystem};
    /// let s = MassSpringDamper::new(2.0_f64, 0.0, 2.0)?;
    /// let h = s.impulse_response(4.0, 1.0)?;
    /// assert_eq!(h.at(0.5)?.x, 0.0);
    /// assert_eq!(h.at(1.0)?.v, 2.0); // I/m
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn at(&self, t: T) -> Result<Motion<T>> {
        let t = check_time(t)?;
        if t < self.time {
            return Ok(Motion::zero());
        }
        let tau = self.roots.time(t - self.time);
        self.roots
            .physical(self.roots.basis(tau).motion(T::zero(), self.velocity))
            .checked()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::MassSpringDamper;

    #[test]
    fn impulse_is_derivative_of_step() {
        // h(t) = (1/F₀)·d/dt x_step(t); our step velocity is F₀/m·(impulse response·m).
        for &c in &[0.0_f64, 0.3, 2.0, 2.0 + 1e-9, 7.0] {
            let s = MassSpringDamper::<f64>::new(1.0, c, 1.0).unwrap();
            let step = StepResponse::new(&s, Step::constant(1.0).unwrap()).unwrap();
            let imp = ImpulseResponse::new(&s, 1.0, 0.0).unwrap();
            for &t in &[0.0, 1e-3, 0.5, 3.0, 40.0] {
                let (a, b) = (step.at(t).unwrap(), imp.at(t).unwrap());
                assert!(
                    (a.v - b.x).abs() <= 1e-15 * b.x.abs().max(1e-300) + 1e-300,
                    "c={c} t={t}"
                );
                assert!(
                    (a.a - b.v).abs() <= 1e-14 * b.v.abs().max(1e-12),
                    "c={c} t={t}"
                );
            }
        }
    }
}
