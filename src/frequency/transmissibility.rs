//! Transmissibility: base excitation (absolute and relative motion), force to the
//! foundation, rotating unbalance, and the quarter car's road response through the
//! generic FRF.

use super::{FrequencyResponse, Frf, check_omega};
use crate::error::Result;
use crate::numerics::cdiv;
use crate::system::RoadResponse;
use crate::units::RadPerSec;
use crate::{QuarterCar, Real};
use num_complex::Complex;

impl<T: Real> FrequencyResponse<T> {
    /// The transmissibility `T(ω) = (k + icω)/(k − mω² + icω)` (dimensionless), which is
    /// two things at once for one degree of freedom:
    ///
    /// * the **displacement transmissibility** of base excitation, `X/Y` for a base
    ///   moving as `Y e^{iωt}` (a seat on a vibrating floor);
    /// * the **force transmissibility** `F_T/F` of a machine on mounts: the force that
    ///   spring and damper pass to the foundation, `(k + icω)X`, per applied force.
    ///
    /// Both equal `1 + mω²H`; the form used here has no cancellation above resonance,
    /// where `|T| ≪ 1`. `|T| = 1` at `ω = √2 ω₀` for every ζ; isolation (`|T| < 1`) only
    /// above it.
    ///
    /// # Errors
    ///
    /// As [`receptance`](Self::receptance).
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{frequency::FrequencyResponse, MassSpringDamper};
    /// let h = FrequencyResponse::new(&MassSpringDamper::new(1.0_f64, 0.3, 1.0)?)?;
    /// let t = h.transmissibility(2.0_f64.sqrt())?;
    /// assert!((t.norm() - 1.0).abs() < 1e-15); // the crossover
    /// assert!(h.transmissibility(10.0)?.norm() < 0.1); // isolation well above it
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn transmissibility(&self, omega: impl Into<RadPerSec<T>>) -> Result<Complex<T>> {
        let w = check_omega(omega.into().value())?;
        // (k + icω)/(k − mω² + icω) with numerator and denominator scaled alike.
        let terms = self.scaled(w)?;
        let num = Complex::new(terms.k, terms.c);
        let t = cdiv(num, terms.value());
        crate::error::representable("transmissibility", t.re)?;
        crate::error::representable("transmissibility", t.im)?;
        Ok(t)
    }

    /// The **relative-motion transmissibility** of base excitation,
    ///
    /// ```text
    /// Z/Y = (X − Y)/Y = mω²/(k − mω² + icω) = mω² H(ω)     (dimensionless)
    /// ```
    ///
    /// for a base moving as `Y e^{iωt}` and the mass as `X e^{iωt}`: the deflection
    /// `Z = X − Y` of spring and damper (the rattle space of a mount, the stroke of a
    /// seat suspension), `m z'' + c z' + k z = −m y''`. Its magnitude is
    /// `r²/√((1 − r²)² + (2ζr)²)` with `r = ω/ω₀`: `≈ r²` well below resonance, `1/(2ζ)` at
    /// `ω₀`, → 1 far above (the mass stands still, the base moves under it).
    ///
    /// It is `T − 1` ([`transmissibility`](Self::transmissibility)), computed here
    /// directly as `mω²H`: where `T ≈ 1` (ω ≪ ω₀, `|T| → 1`) forming `T − 1` would cancel
    /// all but `|Z/Y|` of the digits. The same complex number is the dimensionless
    /// unbalance response [`unbalance_ratio`](Self::unbalance_ratio).
    ///
    /// # Errors
    ///
    /// As [`receptance`](Self::receptance), except that ω = 0 gives 0;
    /// [`Overflow`](crate::VibrationError::Overflow) if not representable.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{frequency::FrequencyResponse, MassSpringDamper};
    /// let h = FrequencyResponse::new(&MassSpringDamper::new(1.0_f64, 0.3, 1.0)?)?;
    /// // Well below resonance the mount barely deflects: |Z/Y| ≈ r² = 1e-12.
    /// let z = h.relative_transmissibility(1e-6)?;
    /// assert!((z.re - 1.0000000000009099e-12).abs() < 1e-27);
    /// // T − 1 keeps only 1e-12 of its digits there.
    /// let naive = h.transmissibility(1e-6)? - 1.0;
    /// assert!((naive.norm() - z.norm()).abs() > 1e-20);
    /// assert_eq!(h.relative_transmissibility(1.0)?.im, -1.0 / 0.3); // 1/(2ζ) at ω₀
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn relative_transmissibility(&self, omega: impl Into<RadPerSec<T>>) -> Result<Complex<T>> {
        self.inertial_ratio(
            check_omega(omega.into().value())?,
            "relative transmissibility",
        )
    }

    /// The response to a rotating unbalance `mₑ e ω² cos ωt` as the dimensionless ratio
    /// `m X/(mₑ e) = mω² H` (complex; its magnitude is `r²/√((1 − r²)² + (2ζr)²)` with
    /// `r = ω/ω₀`), where `m` is the total mass of the machine including `mₑ` (see
    /// [`RotatingUnbalance`](crate::forcing::RotatingUnbalance)). It tends to 1 far above
    /// resonance: the frame then whirls opposite the unbalance about their common centre
    /// of mass. The force sent through the mounts is `mₑ e ω² |T(ω)|`, with
    /// [`transmissibility`](Self::transmissibility). The same number is the
    /// relative-motion transmissibility of base excitation,
    /// [`relative_transmissibility`](Self::relative_transmissibility).
    ///
    /// # Errors
    ///
    /// As [`relative_transmissibility`](Self::relative_transmissibility).
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{frequency::FrequencyResponse, MassSpringDamper};
    /// let drum = FrequencyResponse::new(&MassSpringDamper::new(60.5_f64, 300.0, 40e3)?)?;
    /// let fast = drum.unbalance_ratio(125.66)?; // 1200 rpm, far above resonance
    /// assert!((fast.norm() - 1.0).abs() < 0.05);
    /// assert_eq!(fast, drum.relative_transmissibility(125.66)?);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn unbalance_ratio(&self, omega: impl Into<RadPerSec<T>>) -> Result<Complex<T>> {
        self.inertial_ratio(check_omega(omega.into().value())?, "unbalance ratio")
    }

    /// `mω²/(k − mω² + icω)` at a checked `w ≥ 0`, numerator and denominator scaled
    /// alike (no `T − 1`, no overflow of `mω²`).
    fn inertial_ratio(&self, w: T, quantity: &'static str) -> Result<Complex<T>> {
        if w == T::zero() {
            return Ok(Complex::new(T::zero(), T::zero()));
        }
        let t = self.scaled(w)?;
        let r = cdiv(Complex::new(t.inertia(), T::zero()), t.value());
        crate::error::representable(quantity, r.re)?;
        crate::error::representable(quantity, r.im)?;
        Ok(r)
    }
}

impl<T: Real> QuarterCar<T> {
    /// The generalized load amplitude per unit road amplitude at `omega`, `[0, kt + i ct ω]`
    /// (N/m): the road input of the quarter car as a load vector for [`Frf::response`].
    ///
    /// # Errors
    ///
    /// [`NonFinite`](crate::VibrationError::NonFinite) or
    /// [`Negative`](crate::VibrationError::Negative) for a bad ω.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{QuarterCar, QuarterCarParameters};
    /// let car = QuarterCar::new(QuarterCarParameters {
    ///     sprung_mass: 300.0_f64, unsprung_mass: 40.0, suspension_stiffness: 2e4,
    ///     suspension_damping: 1.5e3, tyre_stiffness: 2e5, tyre_damping: 100.0,
    /// })?;
    /// let f = car.road_load(3.0)?;
    /// assert_eq!((f[1].re, f[1].im), (2e5, 300.0));
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn road_load(&self, omega: impl Into<RadPerSec<T>>) -> Result<[Complex<T>; 2]> {
        let w = check_omega(omega.into().value())?;
        let p = self.parameters();
        Ok([
            Complex::new(T::zero(), T::zero()),
            Complex::new(p.tyre_stiffness, p.tyre_damping * w),
        ])
    }
}

/// The quarter car's steady response to a harmonic road through the **generic** path:
/// `[Z_s, Z_u] = H(ω)·road_load(ω)` with the car's own matrices, then the travel
/// `Z_s − Z_u` and tyre deflection `Z_u − 1` as differences. It equals
/// [`QuarterCar::road_response`] (the closed form, which forms travel and deflection
/// without cancellation and stays the more accurate oracle) to rounding of the
/// normwise size of the response.
///
/// # Errors
///
/// As [`Frf::response`].
///
/// # Examples
///
/// ```
/// use vibration::frequency::road_response;
/// use vibration::{QuarterCar, QuarterCarParameters};
/// let car = QuarterCar::new(QuarterCarParameters {
///     sprung_mass: 300.0_f64, unsprung_mass: 40.0, suspension_stiffness: 2e4,
///     suspension_damping: 1.5e3, tyre_stiffness: 2e5, tyre_damping: 0.0,
/// })?;
/// let (generic, closed) = (road_response(&car, 8.0)?, car.road_response(8.0)?);
/// assert!((generic.body - closed.body).norm() < 1e-14 * closed.body.norm());
/// # Ok::<(), vibration::VibrationError>(())
/// ```
pub fn road_response<T: Real>(
    car: &QuarterCar<T>,
    omega: impl Into<RadPerSec<T>>,
) -> Result<RoadResponse<T>> {
    let w = check_omega(omega.into().value())?;
    let z = Frf::new(car)?.response(&car.road_load(w)?, w)?;
    let one = Complex::new(T::one(), T::zero());
    Ok(RoadResponse {
        body: z[0],
        wheel: z[1],
        suspension_travel: z[0] - z[1],
        tyre_deflection: z[1] - one,
    })
}
