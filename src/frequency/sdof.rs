//! The one-degree-of-freedom frequency response `H(iω) = 1/(k − mω² + icω)` and its
//! relatives, for any [`ScalarSystem`].

use crate::error::{Result, VibrationError, finite, non_negative, positive};
use crate::numerics::cdiv;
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
/// `k − mω²` is formed backward stably (its rounding is a relative perturbation of `m`
/// or `ω` of one unit roundoff, inside the problem's own conditioning even next to
/// resonance), and the division is Smith's and scaled, so each of `Re H` and `Im H` is
/// accurate to a few ulps of its own sensitivity to the inputs, and nothing overflows or
/// underflows while the answer is representable.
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
    /// ζ and ω₀ (rad/s) as the system reports them, for the resonance metrics.
    zeta: T,
    omega0: T,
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
        let d = dynamic_stiffness(self.m, self.c, self.k, w);
        crate::error::representable("dynamic stiffness", d.re)?;
        crate::error::representable("dynamic stiffness", d.im)?;
        Ok(d)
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
    /// As [`receptance`](Self::receptance), except that ω = 0 gives 0 (a static load
    /// moves nothing) even with `k = 0` while `c > 0`.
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
        if w == T::zero() {
            return match self.k == T::zero() && self.c == T::zero() {
                true => Err(VibrationError::Unbounded {
                    quantity: "mobility of a free mass at ω = 0",
                }),
                false => Ok(Complex::new(T::zero(), T::zero())),
            };
        }
        // iω/(k − mω² + icω) = 1/(c + i(mω − k/ω)) = 1/impedance.
        let z = impedance(self.m, self.c, self.k, w);
        inverse("mobility", z, w)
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
        if w == T::zero() {
            return self.mobility(w);
        }
        // −ω²/(k − mω² + icω) = 1/(−m + k/ω² − ic/ω) = iω · mobility.
        let v = self.mobility(w)?;
        let a = Complex::new(-w * v.im, w * v.re);
        crate::error::representable("accelerance", a.re)?;
        crate::error::representable("accelerance", a.im)?;
        Ok(a)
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
        let z = impedance(self.m, self.c, self.k, w);
        crate::error::representable("impedance", z.im)?;
        Ok(z)
    }

    /// Receptance at a checked `w ≥ 0`.
    #[inline]
    pub(crate) fn receptance_at(&self, w: T) -> Result<Complex<T>> {
        let d = dynamic_stiffness(self.m, self.c, self.k, w);
        if d.re == T::zero() && d.im == T::zero() {
            return Err(match w == T::zero() {
                true => VibrationError::Unbounded {
                    quantity: "receptance at ω = 0",
                },
                false => VibrationError::UndampedResonance { omega: w.to_f64() },
            });
        }
        inverse("receptance", d, w)
    }

    /// `(m, c, k)`.
    pub(crate) fn parameters(&self) -> (T, T, T) {
        (self.m, self.c, self.k)
    }

    /// `(ζ, ω₀)`.
    pub(crate) fn ratio_and_frequency(&self) -> (T, T) {
        (self.zeta, self.omega0)
    }
}

/// Validates an angular frequency: finite and ≥ 0.
pub(crate) fn check_omega<T: Real>(w: T) -> Result<T> {
    finite("omega", w)?;
    non_negative("omega", w)
}

/// `k − mω² + icω`, as `k − (mω)ω`: backward stable (each rounding is a relative
/// perturbation of `m` or `ω` by at most one unit roundoff, which is within the
/// conditioning of the result even next to resonance, where `k − mω²` is the difference
/// of two nearly equal numbers). Plain products rather than fused multiply-adds: on the
/// default x86-64 target `mul_add` is a library call, several times slower than the rest
/// of a sweep point. Falls back to a form scaled by an exact power of two when an
/// intermediate overflows.
#[inline]
pub(crate) fn dynamic_stiffness<T: Real>(m: T, c: T, k: T, w: T) -> Complex<T> {
    let re = k - m * w * w;
    let im = c * w;
    if re.finite() && im.finite() {
        return Complex::new(re, im);
    }
    // m·ω or m·ω² overflowed: evaluate with (m, c, k) scaled by 2⁻⁶⁰⁰, then scale back
    // (the result is then ±∞ only if it truly is not representable).
    let s = T::lit(2.0).powi(-600);
    let (m, c, k) = (m * s, c * s, k * s);
    let re = k - m * w * w;
    let back = T::lit(2.0).powi(300);
    Complex::new(re * back * back, c * w * back * back)
}

/// One entry `K_ij − ω² M_ij + iω C_ij` of a dynamic stiffness matrix, where the entries
/// may be negative (off-diagonal couplings): the same formula, no rescue.
#[inline]
pub(crate) fn dynamic_stiffness_entry<T: Real>(m: T, c: T, k: T, w: T) -> Complex<T> {
    Complex::new(k - m * w * w, c * w)
}

/// `c + i(mω − k/ω)` for `ω > 0`, `mω − k/ω` as `(mω² − k)/ω`.
#[inline]
fn impedance<T: Real>(m: T, c: T, k: T, w: T) -> Complex<T> {
    if w == T::zero() {
        return Complex::new(c, T::zero());
    }
    let d = dynamic_stiffness(m, c, k, w);
    let x = -d.re / w;
    let x = if x.finite() {
        x
    } else {
        -(d.re / T::lit(2.0)) / w * T::lit(2.0)
    };
    Complex::new(c, x)
}

/// `1/z` with a typed error when the result is not representable. `z ≠ 0`.
#[inline]
fn inverse<T: Real>(quantity: &'static str, z: Complex<T>, _w: T) -> Result<Complex<T>> {
    let one = Complex::new(T::one(), T::zero());
    let mut h = cdiv(one, z);
    if !(h.re.finite() && h.im.finite()) {
        // |z| overflowed inside Smith's division or z is tiny: scale z by 2^±e first.
        let big = z.re.abs().max(z.im.abs());
        let e = big.log2().floor();
        let e = if e.finite() { e.to_f64() as i32 } else { 0 };
        let (s1, s2) = (T::lit(2.0).powi(-(e / 2)), T::lit(2.0).powi(-(e - e / 2)));
        let zs = Complex::new(z.re * s1 * s2, z.im * s1 * s2);
        h = cdiv(one, zs);
        h = Complex::new(h.re * s1 * s2, h.im * s1 * s2);
    }
    if h.re.finite() && h.im.finite() {
        Ok(h)
    } else {
        Err(VibrationError::Overflow { quantity })
    }
}
