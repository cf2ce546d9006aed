use super::{DampingStructure, SecondOrderSystem};
use crate::Real;
use crate::error::{Result, VibrationError, non_negative, positive};
use crate::numerics::dynamic::{scaled_terms, split_omega, top_exponent};
use crate::numerics::scale::{exponent, ldexp};
use crate::units::RadPerSec;
use nalgebra::{DMatrix, Vector2};
use num_complex::Complex;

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
/// travel `zs − zu` (working space) and the tyre deflection `zu − zr` (road holding).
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

/// The steady response of a [`QuarterCar`] to the road `z_r(t) = Z_r cos ωt`, as complex
/// ratios to the road amplitude (dimensionless). Each quantity `q(t) = Re(Q Z_r e^{iωt})`
/// = `|Q| Z_r cos(ωt + arg Q)`: `|Q|` is the transmissibility, `arg Q` the phase (rad).
///
/// # Examples
///
/// ```
/// use vibration::QuarterCar;
/// let car = QuarterCar::new(vibration::QuarterCarParameters {
///     sprung_mass: 300.0_f64,
///     unsprung_mass: 40.0,
///     suspension_stiffness: 20_000.0,
///     suspension_damping: 1_500.0,
///     tyre_stiffness: 200_000.0,
///     tyre_damping: 0.0,
/// })?;
/// let slow = car.road_response(0.1)?; // a long gentle hill: everything follows the road
/// assert!((slow.body.norm() - 1.0).abs() < 1e-3);
/// assert!(slow.tyre_deflection.norm() < 1e-3);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RoadResponse<T> {
    /// Body displacement per road displacement, `Z_s/Z_r`.
    pub body: Complex<T>,
    /// Wheel displacement per road displacement, `Z_u/Z_r`.
    pub wheel: Complex<T>,
    /// Suspension travel per road displacement, `(Z_s − Z_u)/Z_r` (working space).
    pub suspension_travel: Complex<T>,
    /// Tyre deflection per road displacement, `(Z_u − Z_r)/Z_r` (road holding).
    pub tyre_deflection: Complex<T>,
}

impl<T: Real> QuarterCar<T> {
    /// The steady response to a harmonic road `z_r = Z_r cos ωt` at `omega` (**rad/s**,
    /// ≥ 0). With `s = ks + i cs ω`, `t = kt + i ct ω` and the determinant written without
    /// the `s²` cancellation, `D = s (t − (ms + mu) ω²) − ms ω² (t − mu ω²)`:
    ///
    /// ```text
    /// Z_s/Z_r = s t / D        Z_u/Z_r = (s − ms ω²) t / D
    /// (Z_s − Z_u)/Z_r = ms ω² t / D        (Z_u − Z_r)/Z_r = ω² (s (ms + mu) − ms mu ω²) / D
    /// ```
    ///
    /// The last two are formed directly, not as differences of the first two, so small
    /// travel and deflection keep their relative accuracy. Each part is accurate on its
    /// own (componentwise), not only the complex value as a whole: the imaginary parts,
    /// which for a lightly lagging response are far smaller than the real parts, are
    /// formed from closed expansions without cancellation (without tyre damping,
    /// `Im(Z_u/Z_r) = −kt cs ms² ω⁵/|D|²`). All six dynamic stiffnesses are scaled by one
    /// power of two before they are combined, so the result is the same for a car in any
    /// units (grams, tonnes) and nothing overflows while the answer is representable.
    ///
    /// # Errors
    ///
    /// [`NonFinite`](crate::VibrationError::NonFinite) or
    /// [`Negative`](crate::VibrationError::Negative) for a bad ω;
    /// [`Unbounded`](crate::VibrationError::Unbounded) at ω = 0 with `ks = 0` or `kt = 0`
    /// (a static road on a rigid-body mode: nothing holds the body or the whole car);
    /// [`UndampedResonance`](crate::VibrationError::UndampedResonance) when `D = 0` at
    /// ω > 0 (an undamped car driven exactly at a natural frequency);
    /// [`Overflow`](crate::VibrationError::Overflow) if a ratio is not representable.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{QuarterCar, VibrationError};
    /// let p = vibration::QuarterCarParameters {
    ///     sprung_mass: 300.0_f64,
    ///     unsprung_mass: 40.0,
    ///     suspension_stiffness: 20_000.0,
    ///     suspension_damping: 1_500.0,
    ///     tyre_stiffness: 200_000.0,
    ///     tyre_damping: 0.0,
    /// };
    /// let car = QuarterCar::new(p)?;
    /// let r = car.road_response(7.8)?; // near body bounce
    /// assert!(r.body.norm() > 2.0); // the body moves more than the road
    /// let diff = r.body - r.wheel - r.suspension_travel;
    /// assert!(diff.norm() < 1e-14);
    /// // The same car in grams: the same ratios.
    /// let grams = QuarterCar::new(vibration::QuarterCarParameters {
    ///     sprung_mass: 300e3,
    ///     unsprung_mass: 40e3,
    ///     suspension_stiffness: 20e6,
    ///     suspension_damping: 1.5e6,
    ///     tyre_stiffness: 200e6,
    ///     tyre_damping: 0.0,
    /// })?;
    /// assert!((grams.road_response(7.8)?.body - r.body).norm() < 1e-15);
    /// // No tyre spring: a static road has nothing to push against.
    /// let floating = QuarterCar::new(vibration::QuarterCarParameters { tyre_stiffness: 0.0, ..p })?;
    /// assert!(matches!(floating.road_response(0.0), Err(VibrationError::Unbounded { .. })));
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn road_response(&self, omega: impl Into<RadPerSec<T>>) -> Result<RoadResponse<T>> {
        let w = non_negative("omega", omega.into().value())?;
        let zero = Complex::new(T::zero(), T::zero());
        let one = Complex::new(T::one(), T::zero());
        if w == T::zero() {
            // A static road lifts the whole car; without one of the two springs nothing
            // holds the car (or the body) in place.
            if self.ks == T::zero() || self.kt == T::zero() {
                return Err(VibrationError::Unbounded {
                    quantity: "road response",
                });
            }
            return Ok(RoadResponse {
                body: one,
                wheel: one,
                suspension_travel: zero,
                tyre_deflection: zero,
            });
        }
        // The six terms of the two dynamic stiffnesses, ks, kt, a = ms ω², b = mu ω²,
        // σ = cs ω, τ = ct ω, scaled by the power of two of the largest (exact): the
        // ratios are unchanged and nothing over- or underflows.
        let ws = split_omega(w);
        let top = [
            top_exponent(self.ms, self.cs, self.ks, ws),
            top_exponent(self.mu, self.ct, self.kt, ws),
        ]
        .into_iter()
        .flatten()
        .max()
        .unwrap_or(0); // the masses are positive and ω > 0: never 0 terms
        let body = scaled_terms(self.ms, self.cs, self.ks, ws, top);
        let wheel = scaled_terms(self.mu, self.ct, self.kt, ws, top);
        let (ks, a, sg) = (body.k, body.inertia(), body.c);
        let (kt, b, ta) = (wheel.k, wheel.inertia(), wheel.c);
        // With s = ks + iσ, t = kt + iτ, q = s − a: D = q (t − b) − s a.
        let qr = ks - a;
        let pr = kt - b;
        let dr = qr * pr - ks * a - sg * ta;
        let di = qr * ta + sg * (pr - a);
        if dr == T::zero() && di == T::zero() {
            return Err(VibrationError::UndampedResonance { omega: w.to_f64() });
        }
        let h = dr.hypot(di);
        // Each ratio N/D = N·D̄/|D|². The real part Nr Dr + Ni Di is formed directly; the
        // imaginary part Ni Dr − Nr Di would cancel (for a lightly lagging response it is
        // far smaller than either product), so it is expanded and simplified by hand into
        // sums of same-sign products of the inputs and their differences ks − a, kt − b,
        // kt − a − b (exact in τ; for τ = 0 each is one product).
        let s2 = ks * ks + sg * sg; // |s|²
        let q2 = qr * qr + sg * sg; // |q|²
        let rs = ks * qr + sg * sg; // Re(s q̄)
        let rt = kt * pr + ta * ta; // Re(t (t̄ − b))
        let rt2 = kt * (pr - a) + ta * ta; // Re(t (t̄ − a − b))
        let ratio = |nr: T, ni: T, im: T| -> Result<Complex<T>> {
            let re = (nr * dr + ni * di) / h / h;
            let im = im / h / h;
            crate::error::representable("road response", re)?;
            crate::error::representable("road response", im)?;
            Ok(Complex::new(re, im))
        };
        let wheel_im = -(a * a * kt * sg) - ta * (b * q2 + a * rs);
        Ok(RoadResponse {
            body: ratio(
                ks * kt - sg * ta,
                ks * ta + sg * kt,
                -(a * sg * rt) - ta * (a * s2 + b * rs),
            )?,
            wheel: ratio(qr * kt - sg * ta, qr * ta + sg * kt, wheel_im)?,
            suspension_travel: ratio(a * kt, a * ta, -a * (sg * rt2 + ta * (ks * a + b * qr)))?,
            tyre_deflection: ratio(ks * (a + b) - a * b, sg * (a + b), wheel_im)?,
        })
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
