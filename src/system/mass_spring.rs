use super::ScalarSystem;
use crate::Real;
use crate::error::{Result, non_negative, positive};
use crate::units::RadPerSec;

/// A mass on a spring with a viscous damper: `m x'' + c x' + k x = F(t)`.
///
/// | parameter | meaning | unit |
/// |---|---|---|
/// | `m` | mass | kg |
/// | `c` | viscous damping coefficient | N·s/m |
/// | `k` | spring stiffness | N/m |
/// | `x` | displacement from static equilibrium, positive along `F` | m |
/// | `F` | applied force | N |
///
/// Derived quantities (natural frequency in rad/s and Hz, damping ratio, Q, …) come from
/// [`ScalarSystem`]; closed-form responses from [`analytic`](crate::analytic).
///
/// # Examples
///
/// ```
/// use vibration::{MassSpringDamper, ScalarSystem};
///
/// let s = MassSpringDamper::new(2.0_f64, 0.8, 50.0)?; // kg, N·s/m, N/m
/// assert_eq!(s.natural_frequency().value(), 5.0); // rad/s
/// assert!((s.damping_ratio() - 0.04).abs() < 1e-16);
///
/// // The same system from its natural frequency (rad/s) and damping ratio, or from its
/// // spring and damping ratio:
/// let t = MassSpringDamper::from_natural_frequency(2.0_f64, 5.0, 0.04)?;
/// assert_eq!(t.stiffness(), 50.0);
/// let u = MassSpringDamper::from_damping_ratio(2.0_f64, 50.0, 0.04)?;
/// assert_eq!(u.damping(), 0.8);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MassSpringDamper<T> {
    m: T,
    c: T,
    k: T,
    /// `[1/m, k/m, c/m]`, kept for the acceleration `(f/m − (k/m) x) − (c/m) v`: an
    /// integrator's stages multiply by it, and the velocity, which each stage has last,
    /// meets one multiplication and one subtraction; `None` where one of them over- or
    /// underflows (the acceleration then divides by `m`).
    row: Option<[T; 3]>,
}

impl<T: Real> MassSpringDamper<T> {
    /// A system from mass `m` (kg), damping `c` (N·s/m) and stiffness `k` (N/m).
    ///
    /// # Errors
    ///
    /// [`NonFinite`](crate::VibrationError::NonFinite) for NaN or infinite input,
    /// [`NonPositive`](crate::VibrationError::NonPositive) for `m ≤ 0`,
    /// [`Negative`](crate::VibrationError::Negative) for `c < 0` or `k < 0`.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{MassSpringDamper, VibrationError};
    /// assert!(MassSpringDamper::new(1.0_f64, 0.0, 1.0).is_ok());
    /// assert_eq!(
    ///     MassSpringDamper::new(1.0_f64, -0.1, 1.0),
    ///     Err(VibrationError::Negative { name: "damping", value: -0.1 })
    /// );
    /// assert!(matches!(
    ///     MassSpringDamper::new(f64::NAN, 0.0, 1.0),
    ///     Err(VibrationError::NonFinite { name: "mass", .. })
    /// ));
    /// ```
    pub fn new(m: T, c: T, k: T) -> Result<Self> {
        let m = positive("mass", m)?;
        let (c, k) = (non_negative("damping", c)?, non_negative("stiffness", k)?);
        Ok(Self {
            m,
            c,
            k,
            row: super::scalar::acceleration_row(m, c, k),
        })
    }

    /// A system from mass `m` (kg), undamped natural frequency `omega0` and damping ratio
    /// `zeta`: `k = m ω₀²`, `c = 2 ζ m ω₀`. `omega0` is a plain number in **rad/s**, a
    /// [`RadPerSec`], or a [`Hertz`](crate::units::Hertz) converted by `ω₀ = 2π f₀`.
    ///
    /// # Errors
    ///
    /// As [`new`](Self::new), for `m`, `omega0` (must not be negative) and `zeta`
    /// (must not be negative), and [`Overflow`](crate::VibrationError::Overflow) if
    /// `k` or `c` is not representable.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{MassSpringDamper, ScalarSystem};
    /// use vibration::units::Hertz;
    /// let s = MassSpringDamper::from_natural_frequency(0.5_f64, 4.0, 0.25)?;
    /// assert_eq!((s.mass(), s.damping(), s.stiffness()), (0.5, 1.0, 8.0));
    /// let one_hz = MassSpringDamper::from_natural_frequency(1.0_f64, Hertz(1.0), 0.0)?;
    /// assert!((one_hz.natural_frequency_hz().value() - 1.0).abs() < 1e-15);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn from_natural_frequency(m: T, omega0: impl Into<RadPerSec<T>>, zeta: T) -> Result<Self> {
        let m = positive("mass", m)?;
        let w = non_negative("natural frequency", omega0.into().value())?;
        let z = non_negative("damping ratio", zeta)?;
        let k = crate::error::representable("stiffness", m * w * w)?;
        let c = crate::error::representable("damping", T::lit(2.0) * z * m * w)?;
        Self::new(m, c, k)
    }

    /// A system from mass `m` (kg), stiffness `k` (N/m) and damping ratio `zeta`:
    /// `c = 2 ζ √(k m)`. The form for "this spring, this mass, 5 % damping".
    ///
    /// # Errors
    ///
    /// As [`new`](Self::new) for `m`, `k` and `zeta` (must not be negative), and
    /// [`Overflow`](crate::VibrationError::Overflow) if `c` is not representable.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{MassSpringDamper, ScalarSystem};
    /// let s = MassSpringDamper::from_damping_ratio(4.0_f64, 100.0, 0.05)?;
    /// assert_eq!(s.damping(), 2.0); // 2 · 0.05 · √400
    /// assert!((s.damping_ratio() - 0.05).abs() < 1e-17);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn from_damping_ratio(m: T, k: T, zeta: T) -> Result<Self> {
        let m = positive("mass", m)?;
        let k = non_negative("stiffness", k)?;
        let z = non_negative("damping ratio", zeta)?;
        // √(km), correctly rounded while km is a normal number, else as √k·√m so that
        // the product never overflows or underflows.
        let km = k * m;
        let root = if km.finite() && km >= T::min_positive() {
            km.sqrt()
        } else {
            k.sqrt() * m.sqrt()
        };
        let c = crate::error::representable("damping", T::lit(2.0) * z * root)?;
        Self::new(m, c, k)
    }

    /// Returns a copy with damping `c` (N·s/m).
    ///
    /// # Errors
    ///
    /// As [`new`](Self::new) for `c`.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{MassSpringDamper, ScalarSystem};
    /// let s = MassSpringDamper::new(1.0_f64, 0.0, 1.0)?.with_damping(0.3)?;
    /// assert_eq!(s.damping(), 0.3);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn with_damping(self, c: T) -> Result<Self> {
        Self::new(self.m, c, self.k)
    }
}

impl<T: Real> ScalarSystem<T> for MassSpringDamper<T> {
    #[inline]
    fn mass(&self) -> T {
        self.m
    }
    #[inline]
    fn damping(&self) -> T {
        self.c
    }
    #[inline]
    fn stiffness(&self) -> T {
        self.k
    }
}

impl<T: Real> crate::SecondOrderSystem<T> for MassSpringDamper<T> {
    crate::__scalar_second_order_body!(T, |s: &Self| s.row);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::VibrationError;

    #[test]
    fn rejects_bad_parameters() {
        assert!(matches!(
            MassSpringDamper::new(0.0, 1.0, 1.0),
            Err(VibrationError::NonPositive { name: "mass", .. })
        ));
        assert!(matches!(
            MassSpringDamper::new(1.0, 1.0, -1.0),
            Err(VibrationError::Negative {
                name: "stiffness",
                ..
            })
        ));
        assert!(matches!(
            MassSpringDamper::new(1.0, f64::INFINITY, 1.0),
            Err(VibrationError::NonFinite {
                name: "damping",
                ..
            })
        ));
        assert!(matches!(
            MassSpringDamper::from_natural_frequency(1e300, 1e300, 1.0),
            Err(VibrationError::Overflow { .. })
        ));
        assert!(matches!(
            MassSpringDamper::from_natural_frequency(1.0_f32, 1.0, -0.5),
            Err(VibrationError::Negative {
                name: "damping ratio",
                ..
            })
        ));
    }
}
