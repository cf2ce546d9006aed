//! The one-degree-of-freedom frequency response `H(iω) = 1/(k − mω² + icω)` and its
//! relatives, for any [`ScalarSystem`].

use crate::error::{Result, VibrationError, non_negative, positive};
use crate::numerics::cdiv;
use crate::numerics::dynamic::{ScaledTerms, Singular, scaled_dynamic_stiffness};
use crate::numerics::scale::{exponent, ldexp};
use crate::units::RadPerSec;
use crate::{Real, ScalarSystem};
use num_complex::Complex;

/// The frequency response of a one-degree-of-freedom system `m x'' + c x' + k x = F`
/// to `F = F̂ e^{iωt}`, steady state `x = X̂ e^{iωt}`:
///
/// | quantity | formula | unit (mechanical) |
/// |---|---|---|
/// | [`receptance`](Self::receptance) `H = X/F` | `1/(k − mω² + icω)` | m/N |
/// | [`mobility`](Self::mobility) `V/F` | `iω H` | m/(N·s) |
/// | [`accelerance`](Self::accelerance) `A/F` | `−ω² H` | m/(N·s²) |
/// | [`dynamic_stiffness`](Self::dynamic_stiffness) `F/X` | `1/H = k − mω² + icω` | N/m |
/// | [`impedance`](Self::impedance) `F/V` | `1/(iωH) = c + i(mω − k/ω)` | N·s/m |
///
/// `ω` is a plain number in **rad/s**, a [`RadPerSec`], or a [`Hertz`](crate::units::Hertz)
/// / [`Rpm`](crate::units::Rpm) converted by `ω = 2π f`. For a [`SeriesRlc`](crate::SeriesRlc)
/// (m = L, c = R, k = 1/C, x = charge) the impedance is the electrical `Z = R + i(ωL −
/// 1/(ωC))` and the mobility the current per volt.
///
/// Every quantity comes from one kernel, shared with the closed forms of
/// [`analytic`](crate::analytic): `k − mω² + icω` scaled by the power of two of its
/// largest term (exact), with `k − mω²` in one fused multiply-add, then Smith's division.
/// So each of the real and imaginary parts is accurate to a few ulps of its own
/// sensitivity to the inputs, and nothing overflows or underflows anywhere in the
/// floating-point range while the answer is representable (an answer below the range is
/// 0). The sweep [`magnitude_phase_into`](Self::magnitude_phase_into) takes a fast path
/// with plain products where nothing can overflow (see there).
///
/// # Examples
///
/// ```
/// use vibration::frequency::{FrequencyResponse, Polar};
/// use vibration::MassSpringDamper;
///
/// let s = MassSpringDamper::new(1.0_f64, 0.2, 4.0)?; // ω₀ = 2 rad/s, ζ = 0.05
/// let h = FrequencyResponse::new(&s)?;
/// assert_eq!(h.receptance(0.0)?.re, 0.25); // static: 1/k
/// let at_w0 = h.receptance(2.0)?; // resonance: −i/(cω₀)
/// assert_eq!((at_w0.re, at_w0.im), (0.0, -2.5));
/// assert_eq!(at_w0.phase(), -std::f64::consts::FRAC_PI_2);
/// assert_eq!(h.impedance(2.0)?.re, 0.2); // purely resistive at ω₀
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrequencyResponse<T> {
    m: T,
    c: T,
    k: T,
    /// ζ, ω₀ (rad/s) and the decay rate `c/2m` (1/s) as the system reports them, for
    /// the resonance metrics.
    zeta: T,
    omega0: T,
    sigma: T,
}

impl<T: Real> FrequencyResponse<T> {
    /// The frequency response of `system`.
    ///
    /// # Errors
    ///
    /// A parameter error if `system` reports an invalid `m`, `c` or `k` (only possible
    /// for a user implementation of [`ScalarSystem`]).
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{frequency::FrequencyResponse, SeriesRlc};
    /// let rlc = SeriesRlc::new(3.0_f64, 1.0, 0.25)?;
    /// let z = FrequencyResponse::new(&rlc)?.impedance(2.0)?;
    /// assert_eq!(z, rlc.impedance(2.0)?); // the same Z = R + i(ωL − 1/(ωC))
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn new<S: ScalarSystem<T> + ?Sized>(system: &S) -> Result<Self> {
        Ok(Self {
            m: positive("mass", system.mass())?,
            c: non_negative("damping", system.damping())?,
            k: non_negative("stiffness", system.stiffness())?,
            zeta: system.damping_ratio(),
            omega0: system.natural_frequency().value(),
            sigma: system.decay_rate(),
        })
    }

    /// The dynamic stiffness `1/H = k − mω² + icω` (N/m) at `omega`.
    ///
    /// # Errors
    ///
    /// [`NonFinite`](VibrationError::NonFinite) or [`Negative`](VibrationError::Negative)
    /// for a bad ω; [`Overflow`](VibrationError::Overflow) if the value is not
    /// representable.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{frequency::FrequencyResponse, MassSpringDamper};
    /// let d = FrequencyResponse::new(&MassSpringDamper::new(2.0_f64, 0.5, 8.0)?)?
    ///     .dynamic_stiffness(3.0)?;
    /// assert_eq!((d.re, d.im), (8.0 - 18.0, 1.5));
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn dynamic_stiffness(&self, omega: impl Into<RadPerSec<T>>) -> Result<Complex<T>> {
        let w = check_omega(omega.into().value())?;
        match scaled_dynamic_stiffness(self.m, self.c, self.k, w) {
            Ok(t) => scaled_back("dynamic stiffness", t.value(), t.top),
            // k − mω² + icω is exactly 0 here.
            Err(_) => Ok(Complex::new(T::zero(), T::zero())),
        }
    }

    /// The receptance (compliance) `H = X/F = 1/(k − mω² + icω)` (m/N) at `omega`.
    ///
    /// # Errors
    ///
    /// [`NonFinite`](VibrationError::NonFinite) or [`Negative`](VibrationError::Negative)
    /// for a bad ω; [`UndampedResonance`](VibrationError::UndampedResonance) for an
    /// undamped system exactly at ω₀ (the response is unbounded);
    /// [`Unbounded`](VibrationError::Unbounded) at ω = 0 with `k = 0` (a rigid-body mode
    /// under a static load).
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{frequency::FrequencyResponse, MassSpringDamper, VibrationError};
    /// let h = FrequencyResponse::new(&MassSpringDamper::new(1.0_f64, 0.0, 4.0)?)?;
    /// assert_eq!(h.receptance(1.0)?.re, 1.0 / 3.0); // below ω₀: in phase
    /// assert_eq!(h.receptance(4.0)?.re, -1.0 / 12.0); // above: in antiphase
    /// assert!(matches!(h.receptance(2.0), Err(VibrationError::UndampedResonance { .. })));
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn receptance(&self, omega: impl Into<RadPerSec<T>>) -> Result<Complex<T>> {
        let w = check_omega(omega.into().value())?;
        self.receptance_at(w)
    }

    /// The mobility `V/F = iω H` (m/(N·s)); for a series RLC, the current per volt.
    ///
    /// # Errors
    ///
    /// As [`receptance`](Self::receptance), except that ω = 0 is a value: 0 with a
    /// spring (a static load moves nothing), `1/c` without one (a damper under a constant
    /// force moves at constant speed); only a free undamped mass is
    /// [`Unbounded`](VibrationError::Unbounded).
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{frequency::FrequencyResponse, MassSpringDamper};
    /// let y = FrequencyResponse::new(&MassSpringDamper::new(1.0_f64, 0.5, 4.0)?)?.mobility(2.0)?;
    /// assert_eq!((y.re, y.im), (2.0, 0.0)); // 1/c at resonance
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn mobility(&self, omega: impl Into<RadPerSec<T>>) -> Result<Complex<T>> {
        let w = check_omega(omega.into().value())?;
        if self.k == T::zero() {
            // iω/(icω − mω²) = 1/(c + imω): finite at ω = 0 (a damper carries a constant
            // force at constant speed) unless the mass is free and undamped.
            return inverse_scaled("mobility", Complex::new(self.c, self.m * w));
        }
        if w == T::zero() {
            return Ok(Complex::new(T::zero(), T::zero()));
        }
        let t = self.scaled(w)?;
        let v = cdiv(Complex::new(T::zero(), t.mw), t.value());
        scaled_back("mobility", v, t.ew - t.top)
    }

    /// The accelerance (inertance) `A/F = −ω² H` (m/(N·s²)).
    ///
    /// # Errors
    ///
    /// As [`receptance`](Self::receptance), except that ω = 0 gives 0 unless the system
    /// is a free undamped mass.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{frequency::FrequencyResponse, MassSpringDamper};
    /// let h = FrequencyResponse::new(&MassSpringDamper::new(2.0_f64, 0.1, 8.0)?)?;
    /// let far = h.accelerance(1e4)?; // far above resonance only the mass counts: 1/m
    /// assert!((far.re - 0.5).abs() < 1e-7); // 1/m + O(k/(m²ω²))
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn accelerance(&self, omega: impl Into<RadPerSec<T>>) -> Result<Complex<T>> {
        let w = check_omega(omega.into().value())?;
        if self.k == T::zero() {
            if self.c == T::zero() {
                // A free mass: −ω²/(−mω²) = 1/m at every ω.
                return crate::error::representable("accelerance", T::one() / self.m)
                    .map(|a| Complex::new(a, T::zero()));
            }
            // −ω²/(icω − mω²) = ω/(mω − ic).
            let z = inverse_scaled("accelerance", Complex::new(self.m * w, -self.c))?;
            let a = z * w;
            crate::error::representable("accelerance", a.re)?;
            crate::error::representable("accelerance", a.im)?;
            return Ok(a);
        }
        if w == T::zero() {
            return Ok(Complex::new(T::zero(), T::zero()));
        }
        let t = self.scaled(w)?;
        let a = cdiv(Complex::new(-(t.mw * t.mw), T::zero()), t.value());
        scaled_back("accelerance", a, 2 * t.ew - t.top)
    }

    /// The mechanical impedance `F/V = 1/(iωH) = c + i(mω − k/ω)` (N·s/m); for a series
    /// RLC the electrical impedance `Z` (Ω).
    ///
    /// # Errors
    ///
    /// [`NonPositive`](VibrationError::NonPositive) for ω ≤ 0 when `k > 0` (a spring
    /// makes the impedance infinite at DC); [`NonFinite`](VibrationError::NonFinite);
    /// [`Overflow`](VibrationError::Overflow) if not representable.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{frequency::FrequencyResponse, MassSpringDamper};
    /// let z = FrequencyResponse::new(&MassSpringDamper::new(1.0_f64, 0.3, 4.0)?)?.impedance(4.0)?;
    /// assert_eq!((z.re, z.im), (0.3, 4.0 - 1.0));
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn impedance(&self, omega: impl Into<RadPerSec<T>>) -> Result<Complex<T>> {
        let w = omega.into().value();
        let w = if self.k == T::zero() {
            check_omega(w)?
        } else {
            positive("omega", w)?
        };
        if w == T::zero() {
            return Ok(Complex::new(self.c, T::zero())); // k = 0 here
        }
        // (k − mω² + icω)/(iω) = c + i(mω − k/ω), from the scaled kernel.
        match scaled_dynamic_stiffness(self.m, self.c, self.k, w) {
            Ok(t) => {
                let (d, mw) = (t.value(), t.mw);
                scaled_back(
                    "impedance",
                    Complex::new(d.im / mw, -d.re / mw),
                    t.top - t.ew,
                )
            }
            Err(_) => Ok(Complex::new(T::zero(), T::zero())),
        }
    }

    /// Receptance at a checked `w ≥ 0`.
    #[inline]
    pub(crate) fn receptance_at(&self, w: T) -> Result<Complex<T>> {
        let t = self.scaled(w)?;
        scaled_back(
            "receptance",
            cdiv(Complex::new(T::one(), T::zero()), t.value()),
            -t.top,
        )
    }

    /// The scaled kernel's terms of `(k − mω² + icω)·2^{−top}` at a checked `w ≥ 0`,
    /// with the typed error of a singular point.
    #[inline]
    pub(crate) fn scaled(&self, w: T) -> Result<ScaledTerms<T>> {
        scaled_dynamic_stiffness(self.m, self.c, self.k, w).map_err(|e| match e {
            Singular::Unbounded => VibrationError::Unbounded {
                quantity: "receptance at ω = 0",
            },
            Singular::Resonance => VibrationError::UndampedResonance { omega: w.to_f64() },
        })
    }

    /// `(m, c, k)`.
    pub(crate) fn parameters(&self) -> (T, T, T) {
        (self.m, self.c, self.k)
    }

    /// `(ζ, ω₀)`.
    pub(crate) fn ratio_and_frequency(&self) -> (T, T) {
        (self.zeta, self.omega0)
    }

    /// The decay rate `σ = c/2m` (1/s).
    pub(crate) fn decay_rate(&self) -> T {
        self.sigma
    }
}

/// Validates an angular frequency: finite and ≥ 0.
pub(crate) fn check_omega<T: Real>(w: T) -> Result<T> {
    non_negative("omega", w) // NonFinite first, then Negative
}

/// `z·2^{shift}` with a typed error when that is not representable (an underflow to 0
/// is a value).
#[inline]
fn scaled_back<T: Real>(quantity: &'static str, z: Complex<T>, shift: i32) -> Result<Complex<T>> {
    let r = Complex::new(ldexp(z.re, shift), ldexp(z.im, shift));
    if r.re.finite() && r.im.finite() {
        Ok(r)
    } else {
        Err(VibrationError::Overflow { quantity })
    }
}

/// `1/z` scaled by the power of two of its larger part.
fn inverse_scaled<T: Real>(quantity: &'static str, z: Complex<T>) -> Result<Complex<T>> {
    let big = z.re.abs().max(z.im.abs());
    if big == T::zero() {
        return Err(VibrationError::Unbounded { quantity });
    }
    let e = exponent(big);
    let zs = Complex::new(ldexp(z.re, -e), ldexp(z.im, -e));
    scaled_back(quantity, cdiv(Complex::new(T::one(), T::zero()), zs), -e)
}
