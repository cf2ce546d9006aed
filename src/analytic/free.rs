use super::{Motion, Roots, check_time};
use crate::error::{Result, finite};
use crate::{Real, ScalarSystem};

/// The free response of `m x'' + c x' + k x = 0` from `x(0) = x₀`, `v(0) = v₀`, in every
/// damping regime:
///
/// ```text
/// x(t) = e^{−σt} [ x₀ C(t) + (v₀ + σ x₀) S(t) ]
/// C = cos ω_d t, S = sin(ω_d t)/ω_d   (ζ < 1)
/// C = 1,         S = t                (ζ = 1)
/// C = cosh γt,   S = sinh(γt)/γ       (ζ > 1)
/// ```
///
/// with `σ = c/2m`, `ω_d = γ = √|σ² − ω₀²|`; evaluated as one continuous function of the
/// parameters (see [the module](super)). Units: those of `x₀` (m), `v₀` (m/s), `t` (s).
///
/// # Examples
///
/// ```
/// use vibration::{MassSpringDamper, ClosedForm, ScalarSystem};
///
/// // Critically damped (c² = 4km exactly) and a hair either side: one smooth curve.
/// let t = 0.7;
/// let at = |c: f64| {
///     MassSpringDamper::new(1.0_f64, c, 1.0)?.free_response(1.0, 0.0)?.at(t).map(|m| m.x)
/// };
/// let critical = (1.0 + t) * (-t as f64).exp();
/// assert!((at(2.0)? - critical).abs() < 1e-16);
/// assert!((at(2.0 + 2e-9)? - critical).abs() < 1e-9);
/// assert!((at(2.0 - 2e-9)? - critical).abs() < 1e-9);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FreeResponse<T> {
    pub(super) roots: Roots<T>,
    pub(super) x0: T,
    /// `v₀` in the normalised units of [`Roots`].
    pub(super) v0: T,
}

impl<T: Real> FreeResponse<T> {
    /// The free response of `system` from displacement `x0` and velocity `v0`.
    ///
    /// # Errors
    ///
    /// [`NonFinite`](crate::VibrationError::NonFinite) for NaN or infinite `x0`, `v0`;
    /// a parameter error if `system` reports invalid `m`, `c`, `k` (only possible for a
    /// user implementation of [`ScalarSystem`]).
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{analytic::FreeResponse, MassSpringDamper};
    /// let s = MassSpringDamper::new(1.0_f64, 0.0, 1.0)?;
    /// assert!(FreeResponse::new(&s, f64::NAN, 0.0).is_err());
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn new<S: ScalarSystem<T> + ?Sized>(system: &S, x0: T, v0: T) -> Result<Self> {
        let roots = Roots::new(system.mass(), system.damping(), system.stiffness())?;
        Ok(Self {
            x0: finite("x0", x0)?,
            v0: roots.velocity(finite("v0", v0)?),
            roots,
        })
    }

    /// Displacement, velocity and acceleration at time `t` (s).
    ///
    /// # Errors
    ///
    /// [`NonFinite`](crate::VibrationError::NonFinite) or
    /// [`Negative`](crate::VibrationError::Negative) for a bad `t`;
    /// [`Overflow`](crate::VibrationError::Overflow) if the result is not representable.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{MassSpringDamper, ClosedForm, ScalarSystem};
    /// // ζ = 5e159: c² and the fast rate's square are far beyond f64; x is not.
    /// let heavy = MassSpringDamper::new(1.0_f64, 1e160, 1.0)?;
    /// assert_eq!(heavy.free_response(1.0, 0.0)?.at(1.0)?.x, 1.0);
    /// let s = MassSpringDamper::new(1.0_f64, 0.0, 4.0)?;
    /// let m = s.free_response(0.0, 2.0)?.at(1.0)?;
    /// assert!((m.x - 2.0_f64.sin()).abs() < 1e-15);
    /// assert!((m.v - 2.0 * 2.0_f64.cos()).abs() < 1e-15);
    /// assert!(s.free_response(0.0, 2.0)?.at(-1.0).is_err());
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn at(&self, t: T) -> Result<Motion<T>> {
        let t = check_time(t)?;
        let basis = self.roots.basis(self.roots.time(t));
        self.roots
            .physical(basis.motion(self.x0, self.v0))
            .checked()
    }
}
