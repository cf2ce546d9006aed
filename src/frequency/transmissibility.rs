//! Transmissibility: base excitation (absolute and relative motion), force to the
//! foundation, rotating unbalance, and the quarter car's road response (in closed form,
//! and its road input as a load for the generic FRF).

#[cfg(doc)]
use super::Frf;
use super::{FrequencyResponse, check_omega};
use crate::error::{Result, VibrationError, non_negative};
use crate::numerics::cdiv;
use crate::numerics::dynamic::{scaled_terms, split_omega, top_exponent};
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
#[non_exhaustive]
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
        let p = self.parameters();
        let (ms, mu, ks, kt) = (
            p.sprung_mass,
            p.unsprung_mass,
            p.suspension_stiffness,
            p.tyre_stiffness,
        );
        let (cs, ct) = (p.suspension_damping, p.tyre_damping);
        let zero = Complex::new(T::zero(), T::zero());
        let one = Complex::new(T::one(), T::zero());
        if w == T::zero() {
            // A static road lifts the whole car; without one of the two springs nothing
            // holds the car (or the body) in place.
            if ks == T::zero() || kt == T::zero() {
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
        let top = [top_exponent(ms, cs, ks, ws), top_exponent(mu, ct, kt, ws)]
            .into_iter()
            .flatten()
            .max()
            .unwrap_or(0); // the masses are positive and ω > 0: never 0 terms
        let body = scaled_terms(ms, cs, ks, ws, top);
        let wheel = scaled_terms(mu, ct, kt, ws, top);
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
