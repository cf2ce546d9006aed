use super::{DampingStructure, SecondOrderSystem};
use crate::Real;
#[cfg(doc)]
use crate::VibrationError;
use crate::error::{Result, non_negative, positive};
use crate::numerics::scale::{exponent, ldexp};
use crate::units::RadPerSec;
use nalgebra::{DMatrix, Vector2};

/// The 2-DOF quarter-car model of a vehicle suspension over a road.
///
/// ```text
/// ms zs'' + cs (zs' − zu') + ks (zs − zu)                               = 0
/// mu zu'' + cs (zu' − zs') + ks (zu − zs) + ct (zu' − zr') + kt (zu − zr) = 0
/// ```
///
/// | parameter | meaning | unit |
/// |---|---|---|
/// | `ms` | sprung mass (a quarter of the body) | kg |
/// | `mu` | unsprung mass (wheel, hub, brake) | kg |
/// | `ks`, `cs` | suspension spring and damper | N/m, N·s/m |
/// | `kt`, `ct` | tyre stiffness and (optional, default 0) tyre damping | N/m, N·s/m |
/// | `zs`, `zu` | body and wheel displacement from static equilibrium, up | m |
/// | `zr(t)` | road displacement under the tyre, up | m |
///
/// The coordinates are `[zs, zu]` (a [`Vector2`]). The road enters as the generalized
/// force [`road_force`](Self::road_force) `= [0, kt zr + ct zr']`. The quantities a
/// suspension engineer watches are the body and wheel displacements, the suspension
/// travel `zs − zu` (working space) and the tyre deflection `zu − zr` (road holding);
/// their steady responses to a harmonic road are
/// [`road_response`](Self::road_response) (in [`frequency`](crate::frequency)).
///
/// # Examples
///
/// ```
/// use vibration::{QuarterCar, SecondOrderSystem};
///
/// let car = QuarterCar::new(vibration::QuarterCarParameters {
///     sprung_mass: 300.0_f64,
///     unsprung_mass: 40.0,
///     suspension_stiffness: 20_000.0,
///     suspension_damping: 1_500.0,
///     tyre_stiffness: 200_000.0,
///     tyre_damping: 0.0,
/// })?;
/// let w = car.natural_frequencies()?; // rad/s: body bounce and wheel hop
/// assert!((w[0].to_hz().value() - 1.23).abs() < 0.01);
/// assert!((w[1].to_hz().value() - 11.8).abs() < 0.1);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct QuarterCar<T> {
    ms: T,
    mu: T,
    ks: T,
    cs: T,
    kt: T,
    ct: T,
}

/// The six numbers of a [`QuarterCar`], each named at the call site.
///
/// `tyre_damping` is usually 0 (a tyre is a stiff, lightly damped spring), so
/// `..Default::default()` can fill it; every other field must be given.
///
/// # Examples
///
/// ```
/// use vibration::{QuarterCar, QuarterCarParameters};
/// let car = QuarterCar::new(QuarterCarParameters {
///     sprung_mass: 300.0_f64,
///     unsprung_mass: 40.0,
///     suspension_stiffness: 20_000.0,
///     suspension_damping: 1_500.0,
///     tyre_stiffness: 200_000.0,
///     ..Default::default() // tyre_damping: 0
/// })?;
/// assert_eq!(car.parameters().tyre_damping, 0.0);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct QuarterCarParameters<T> {
    /// Sprung mass `ms`: a quarter of the body (kg).
    pub sprung_mass: T,
    /// Unsprung mass `mu`: wheel, hub, brake (kg).
    pub unsprung_mass: T,
    /// Suspension spring `ks` (N/m).
    pub suspension_stiffness: T,
    /// Suspension damper `cs` (N·s/m).
    pub suspension_damping: T,
    /// Tyre stiffness `kt` (N/m).
    pub tyre_stiffness: T,
    /// Tyre damping `ct` (N·s/m), usually 0.
    pub tyre_damping: T,
}

impl<T: Real> QuarterCar<T> {
    /// A quarter car from its [`QuarterCarParameters`].
    ///
    /// # Errors
    ///
    /// [`NonFinite`](VibrationError::NonFinite) for NaN or infinite input,
    /// [`NonPositive`](VibrationError::NonPositive) for a mass `≤ 0`,
    /// [`Negative`](VibrationError::Negative) for a negative stiffness or damping; the
    /// error names the field.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{QuarterCar, QuarterCarParameters, VibrationError};
    /// let p = QuarterCarParameters {
    ///     sprung_mass: 300.0_f64,
    ///     unsprung_mass: -40.0,
    ///     suspension_stiffness: 2e4,
    ///     suspension_damping: 1.5e3,
    ///     tyre_stiffness: 2e5,
    ///     tyre_damping: 0.0,
    /// };
    /// assert!(matches!(
    ///     QuarterCar::new(p),
    ///     Err(VibrationError::NonPositive { name: "unsprung mass", .. })
    /// ));
    /// ```
    pub fn new(p: QuarterCarParameters<T>) -> Result<Self> {
        Ok(Self {
            ms: positive("sprung mass", p.sprung_mass)?,
            mu: positive("unsprung mass", p.unsprung_mass)?,
            ks: non_negative("suspension stiffness", p.suspension_stiffness)?,
            cs: non_negative("suspension damping", p.suspension_damping)?,
            kt: non_negative("tyre stiffness", p.tyre_stiffness)?,
            ct: non_negative("tyre damping", p.tyre_damping)?,
        })
    }

    /// The parameters the car was built from.
    pub fn parameters(&self) -> QuarterCarParameters<T> {
        QuarterCarParameters {
            sprung_mass: self.ms,
            unsprung_mass: self.mu,
            suspension_stiffness: self.ks,
            suspension_damping: self.cs,
            tyre_stiffness: self.kt,
            tyre_damping: self.ct,
        }
    }

    /// The generalized force `[0, kt zr + ct zr']` (N) that a road displacement `zr` (m)
    /// rising at `zr_rate` (m/s) applies through the tyre.
    ///
    /// ```
    /// # let car = vibration::QuarterCar::new(vibration::QuarterCarParameters {
    /// #     sprung_mass: 300.0_f64, unsprung_mass: 40.0, suspension_stiffness: 2e4,
    /// #     suspension_damping: 1.5e3, tyre_stiffness: 2e5, tyre_damping: 0.0 })?;
    /// let f = car.road_force(0.01, 0.0);
    /// assert_eq!((f[0], f[1]), (0.0, 2_000.0));
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn road_force(&self, zr: T, zr_rate: T) -> Vector2<T> {
        Vector2::new(T::zero(), self.kt * zr + self.ct * zr_rate)
    }

    /// Suspension travel `zs − zu` (m) of a state `z = [zs, zu]`: positive in extension.
    ///
    /// ```
    /// # let car = vibration::QuarterCar::new(vibration::QuarterCarParameters {
    /// #     sprung_mass: 300.0_f64, unsprung_mass: 40.0, suspension_stiffness: 2e4,
    /// #     suspension_damping: 1.5e3, tyre_stiffness: 2e5, tyre_damping: 0.0 })?;
    /// use nalgebra::Vector2;
    /// assert_eq!(car.suspension_travel(&Vector2::new(0.5, 0.25)), 0.25);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn suspension_travel(&self, z: &Vector2<T>) -> T {
        z[0] - z[1]
    }

    /// Tyre deflection `zu − zr` (m) for wheel state `z = [zs, zu]` and road `zr` (m):
    /// negative when the tyre is compressed.
    ///
    /// ```
    /// # let car = vibration::QuarterCar::new(vibration::QuarterCarParameters {
    /// #     sprung_mass: 300.0_f64, unsprung_mass: 40.0, suspension_stiffness: 2e4,
    /// #     suspension_damping: 1.5e3, tyre_stiffness: 2e5, tyre_damping: 0.0 })?;
    /// use nalgebra::Vector2;
    /// assert_eq!(car.tyre_deflection(&Vector2::new(0.5, 0.25), 0.375), -0.125);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn tyre_deflection(&self, z: &Vector2<T>, zr: T) -> T {
        z[1] - zr
    }
}

impl<T: Real> SecondOrderSystem<T> for QuarterCar<T> {
    type Coords = Vector2<T>;

    fn dof(&self) -> usize {
        2
    }

    fn zero_coords(&self) -> Vector2<T> {
        Vector2::zeros()
    }

    fn mass_matrix(&self) -> DMatrix<T> {
        DMatrix::from_row_slice(2, 2, &[self.ms, T::zero(), T::zero(), self.mu])
    }

    fn damping_matrix(&self) -> DMatrix<T> {
        DMatrix::from_row_slice(2, 2, &[self.cs, -self.cs, -self.cs, self.cs + self.ct])
    }

    fn stiffness_matrix(&self) -> DMatrix<T> {
        DMatrix::from_row_slice(2, 2, &[self.ks, -self.ks, -self.ks, self.ks + self.kt])
    }

    #[inline]
    fn acceleration(&self, x: &Vector2<T>, v: &Vector2<T>, f: &Vector2<T>, a: &mut Vector2<T>) {
        let susp = self.ks * (x[0] - x[1]) + self.cs * (v[0] - v[1]);
        let tyre = self.kt * x[1] + self.ct * v[1];
        a[0] = (f[0] - susp) / self.ms;
        a[1] = (f[1] + susp - tyre) / self.mu;
    }

    fn damping_structure(&self) -> DampingStructure<T> {
        if self.cs == T::zero() && self.ct == T::zero() {
            DampingStructure::Undamped
        } else {
            DampingStructure::General
        }
    }

    #[inline]
    fn mul_mass(&self, x: &Vector2<T>, out: &mut Vector2<T>) {
        *out = Vector2::new(self.ms * x[0], self.mu * x[1]);
    }

    #[inline]
    fn mul_damping(&self, v: &Vector2<T>, out: &mut Vector2<T>) {
        let d = self.cs * (v[0] - v[1]);
        *out = Vector2::new(d, self.ct * v[1] - d);
    }

    #[inline]
    fn mul_stiffness(&self, x: &Vector2<T>, out: &mut Vector2<T>) {
        let d = self.ks * (x[0] - x[1]);
        *out = Vector2::new(d, self.kt * x[1] - d);
    }

    #[inline]
    fn solve_mass(&self, r: &Vector2<T>, out: &mut Vector2<T>) {
        *out = Vector2::new(r[0] / self.ms, r[1] / self.mu);
    }

    /// The body-bounce and wheel-hop frequencies in rad/s, in closed form: the roots of
    /// `ms mu ω⁴ − (ms (ks + kt) + mu ks) ω² + ks kt = 0`, evaluated without
    /// cancellation (the discriminant is written as a sum of squares and the smaller
    /// root as a product quotient), on masses and stiffnesses scaled by powers of two so
    /// that no product over- or underflows at any scale.
    ///
    /// ```
    /// use vibration::{QuarterCar, SecondOrderSystem};
    /// // Without a tyre spring the wheel and body move together: one zero frequency.
    /// let w = QuarterCar::new(vibration::QuarterCarParameters {
    ///     sprung_mass: 300.0,
    ///     unsprung_mass: 40.0,
    ///     suspension_stiffness: 2e4,
    ///     suspension_damping: 1.5e3,
    ///     tyre_stiffness: 0.0,
    ///     tyre_damping: 0.0,
    /// })?
    /// .natural_frequencies()?;
    /// assert_eq!(w[0].value(), 0.0);
    /// assert!((w[1].value() - (2e4 * (1.0 / 300.0 + 1.0 / 40.0_f64)).sqrt()).abs() < 1e-12);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn natural_frequencies(&self) -> Result<Vec<RadPerSec<T>>> {
        // Masses and stiffnesses each scaled by the power of two of the larger (exact):
        // ω² scales by 2^{ek − em}, and no product below over- or underflows.
        let em = exponent(self.ms.max(self.mu));
        let ek = exponent(self.ks.max(self.kt));
        let (ms, mu) = (ldexp(self.ms, -em), ldexp(self.mu, -em));
        let (ks, kt) = (ldexp(self.ks, -ek), ldexp(self.kt, -ek));
        let b = ms * (ks + kt) + mu * ks;
        let s = ms * (ks + kt) - mu * ks;
        let disc = s * s + T::lit(4.0) * ms * mu * ks * ks;
        let two_a = T::lit(2.0) * ms * mu;
        let w2_hi = (b + disc.sqrt()) / two_a;
        let w2_lo = if w2_hi > T::zero() {
            (ks * kt) / (ms * mu * w2_hi)
        } else {
            T::zero()
        };
        let root = |w2: T| {
            let (w2, e) = crate::numerics::scale::even(w2, ek - em);
            crate::error::representable("natural frequency", ldexp(w2.sqrt(), e / 2))
        };
        Ok(vec![RadPerSec(root(w2_lo)?), RadPerSec(root(w2_hi)?)])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quarter_car_closed_form_matches_generic_eigen() {
        let car = QuarterCar::<f64>::new(QuarterCarParameters {
            sprung_mass: 320.0,
            unsprung_mass: 45.0,
            suspension_stiffness: 22_000.0,
            suspension_damping: 1_800.0,
            tyre_stiffness: 190_000.0,
            tyre_damping: 0.0,
        })
        .unwrap();
        let closed = car.natural_frequencies().unwrap();
        let generic = crate::MdofSystem::new(
            car.mass_matrix(),
            car.damping_matrix(),
            car.stiffness_matrix(),
        )
        .unwrap()
        .natural_frequencies()
        .unwrap();
        for (a, b) in closed.iter().zip(&generic) {
            assert!((a.0 - b.0).abs() <= 1e-13 * b.0, "{a:?} vs {b:?}");
        }
    }

    #[test]
    fn quarter_car_acceleration_matches_matrices() {
        let car = QuarterCar::<f64>::new(QuarterCarParameters {
            sprung_mass: 300.0,
            unsprung_mass: 40.0,
            suspension_stiffness: 2e4,
            suspension_damping: 1.5e3,
            tyre_stiffness: 2e5,
            tyre_damping: 50.0,
        })
        .unwrap();
        let x = Vector2::new(0.01, -0.02);
        let v = Vector2::new(0.3, 0.1);
        let f = car.road_force(0.005, 0.2);
        let mut a = Vector2::zeros();
        car.acceleration(&x, &v, &f, &mut a);
        let m = car.mass_matrix();
        let rhs = nalgebra::DVector::from_column_slice(f.as_slice())
            - car.damping_matrix() * nalgebra::DVector::from_column_slice(v.as_slice())
            - car.stiffness_matrix() * nalgebra::DVector::from_column_slice(x.as_slice());
        for i in 0..2 {
            assert!((a[i] - rhs[i] / m[(i, i)]).abs() < 1e-12 * rhs[i].abs().max(1.0));
        }
    }
}
