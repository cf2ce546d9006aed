use super::{MassSpringDamper, ScalarSystem};
use crate::Real;
use crate::error::Result;

/// A 1-DOF base-excited system (a seat, an instrument on a vibrating floor, the single
/// mass model of a suspension):
///
/// ```text
/// m x'' + c (x' − y') + k (x − y) = 0   ⇔   m x'' + c x' + k x = c y' + k y
/// ```
///
/// `x` is the absolute displacement of the mass (m) and `y(t)` the base displacement (m);
/// `m` in kg, `c` in N·s/m, `k` in N/m. It is a [`ScalarSystem`] driven by the force
/// [`base_force`](Self::base_force) `= c y' + k y`, so every closed form applies; for a
/// harmonic base motion that force is
/// [`harmonic_base_force`](Self::harmonic_base_force) (in [`forcing`](crate::forcing),
/// where the inputs live).
///
/// # Examples
///
/// ```
/// use vibration::{BaseExcited, ScalarSystem};
/// let seat = BaseExcited::new(80.0_f64, 400.0, 32_000.0)?;
/// assert_eq!(seat.natural_frequency().value(), 20.0);
/// assert_eq!(seat.base_force(0.01, 0.5), 400.0 * 0.5 + 32_000.0 * 0.01);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BaseExcited<T> {
    /// The same `(m, c, k)`; only the way the input enters differs.
    inner: MassSpringDamper<T>,
}

impl<T: Real> BaseExcited<T> {
    /// A base-excited system from mass `m` (kg), damping `c` (N·s/m), stiffness `k` (N/m).
    ///
    /// # Errors
    ///
    /// As [`MassSpringDamper::new`](crate::MassSpringDamper::new).
    ///
    /// # Examples
    ///
    /// ```
    /// assert!(vibration::BaseExcited::new(1.0_f64, 0.1, f64::NAN).is_err());
    /// ```
    pub fn new(m: T, c: T, k: T) -> Result<Self> {
        Ok(Self {
            inner: MassSpringDamper::new(m, c, k)?,
        })
    }

    /// The force `c y' + k y` (N) that base displacement `y` (m) moving at `y_rate` (m/s)
    /// transmits to the mass.
    ///
    /// ```
    /// let s = vibration::BaseExcited::new(1.0_f64, 2.0, 3.0)?;
    /// assert_eq!(s.base_force(1.0, 1.0), 5.0);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn base_force(&self, y: T, y_rate: T) -> T {
        self.damping() * y_rate + self.stiffness() * y
    }
}

impl<T: Real> ScalarSystem<T> for BaseExcited<T> {
    #[inline]
    fn mass(&self) -> T {
        self.inner.mass()
    }
    #[inline]
    fn damping(&self) -> T {
        self.inner.damping()
    }
    #[inline]
    fn stiffness(&self) -> T {
        self.inner.stiffness()
    }
}

crate::impl_second_order_system!(BaseExcited<T>);
