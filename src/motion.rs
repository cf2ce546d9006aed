//! The state of one degree of freedom at one instant.

use crate::Real;
use crate::error::Result;

/// Displacement, velocity and acceleration of one degree of freedom at one instant.
///
/// In the units of the system's coordinate: m, m/s and m/s² for a mass-spring-damper;
/// C, A and A/s for a series RLC.
///
/// # Examples
///
/// ```
/// use vibration::{Motion, MassSpringDamper, ClosedForm, ScalarSystem};
/// let s = MassSpringDamper::new(1.0_f64, 0.0, 1.0)?;
/// let m: Motion<f64> = s.free_response(1.0, 0.0)?.at(0.0)?;
/// assert_eq!((m.x, m.v, m.a), (1.0, 0.0, -1.0));
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Motion<T> {
    /// Displacement `x`.
    pub x: T,
    /// Velocity `v = x'`.
    pub v: T,
    /// Acceleration `a = x''`.
    pub a: T,
}

impl<T: Real> Motion<T> {
    pub(crate) fn zero() -> Self {
        Self {
            x: T::zero(),
            v: T::zero(),
            a: T::zero(),
        }
    }

    /// Typed error instead of a silent overflow or NaN.
    pub(crate) fn checked(self) -> Result<Self> {
        crate::error::representable("displacement", self.x)?;
        crate::error::representable("velocity", self.v)?;
        crate::error::representable("acceleration", self.a)?;
        Ok(self)
    }
}
