use super::kernel::Forced;
use super::{Motion, Roots, check_time};
use crate::error::{Result, VibrationError, finite, representable};
use crate::forcing::Harmonic;
use crate::numerics::cdiv;
use crate::{Real, ScalarSystem};
use num_complex::Complex;

/// The response of `m x'' + c x' + k x = F₀ cos(ωt + φ)` from `x(0) = x₀`, `v(0) = v₀`.
///
/// * [`at`](Self::at): the total response, valid for every ω including exact undamped
///   resonance (where it is the secular `F₀ t sin(ω₀t + φ)/(2mω₀)` plus the free part);
/// * [`steady_state`](Self::steady_state): the periodic particular solution
///   `x_ss(t) = |H| F₀ cos(ωt + φ + arg H)` with the receptance
///   `H(iω) = 1/(k − mω² + icω)` (m/N for a mechanical system);
/// * [`transient`](Self::transient): the free response that, added to the steady state,
///   meets the initial conditions (`at = transient + steady_state`);
/// * [`steady_amplitude`](Self::steady_amplitude) and
///   [`steady_phase`](Self::steady_phase).
///
/// The total response does not subtract the steady state from the transient: it is
/// evaluated as a divided difference (see [the module](super)), so it stays accurate as
/// ω → ω₀ for any damping, where `|H|` grows without bound.
///
/// # Examples
///
/// ```
/// use vibration::{forcing::Harmonic, MassSpringDamper, ScalarSystem};
///
/// let s = MassSpringDamper::new(1.0_f64, 0.2, 4.0)?; // ζ = 0.05
/// let r = s.harmonic_response(Harmonic::cosine(1.0, 2.0)?, 0.0, 0.0)?;
/// // At resonance the steady amplitude is F₀/(cω₀) and the phase lag is 90°.
/// assert!((r.steady_amplitude()? - 2.5).abs() < 1e-15);
/// assert!((r.steady_phase()? + std::f64::consts::FRAC_PI_2).abs() < 1e-15);
/// // Long after the transient has died, the total is the steady state.
/// let (total, steady) = (r.at(400.0)?, r.steady_state(400.0)?);
/// assert!((total.x - steady.x).abs() < 1e-15);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HarmonicResponse<T> {
    roots: Roots<T>,
    force: Harmonic<T>,
    x0: T,
    v0: T,
    /// `F₀ e^{iφ} / m`, the complex input of the unit forced response.
    drive: Complex<T>,
    /// The divided-difference evaluator at the nodes `iω, λ₁, λ₂`.
    forced: Forced<T>,
    /// The periodic steady state, if one exists (not at exact undamped resonance).
    steady: Option<Steady<T>>,
}

/// The steady state, worked out once per response.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Steady<T> {
    /// `H F₀ e^{iφ}`, the complex amplitude: `x_ss(t) = Re(amp e^{iωt})`.
    amp: Complex<T>,
    /// `φ + arg H` (+π for `F₀ < 0`), wrapped to `(−π, π]`.
    phase: T,
    /// The transient's initial state `(x₀ − x_ss(0), v₀ − v_ss(0))`.
    transient0: (T, T),
}

impl<T: Real> HarmonicResponse<T> {
    /// The response of `system` to `force` from displacement `x0` and velocity `v0`.
    ///
    /// # Errors
    ///
    /// [`NonFinite`](VibrationError::NonFinite) for NaN or infinite `x0`, `v0`; a
    /// parameter error for an invalid user [`ScalarSystem`].
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{analytic::HarmonicResponse, forcing::Harmonic, MassSpringDamper};
    /// let s = MassSpringDamper::new(1.0_f64, 0.1, 1.0)?;
    /// let f = Harmonic::sine(1.0, 0.5)?;
    /// assert!(HarmonicResponse::new(&s, f, 0.0, f64::INFINITY).is_err());
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn new<S: ScalarSystem<T> + ?Sized>(
        system: &S,
        force: Harmonic<T>,
        x0: T,
        v0: T,
    ) -> Result<Self> {
        let roots = Roots::new(system.mass(), system.damping(), system.stiffness())?;
        let (f0, w, phi) = (
            finite("amplitude", force.amplitude())?,
            finite("omega", force.omega())?,
            finite("phase", force.phase())?,
        );
        let (x0, v0) = (finite("x0", x0)?, finite("v0", v0)?);
        let rotor = Complex::new(phi.cos(), phi.sin());
        let drive = rotor * (f0 / roots.m);
        // 1/H = (k − mω²) + icω; Smith's division keeps H F₀ e^{iφ} free of spurious
        // overflow or underflow of |1/H|².
        let re = (-roots.m * w).mul_add(w, roots.k);
        let im = roots.c * w;
        let steady = (re != T::zero() || im != T::zero()).then(|| {
            let amp = cdiv(rotor * f0, Complex::new(re, im));
            let mut phase = phi - im.atan2(re);
            if f0 < T::zero() {
                phase += T::pi();
            }
            Steady {
                amp,
                phase: wrap_phase(phase),
                transient0: (x0 - amp.re, v0 + w * amp.im),
            }
        });
        Ok(Self {
            forced: roots.forced(w),
            roots,
            force,
            x0,
            v0,
            drive,
            steady,
        })
    }

    /// The forcing this response was built for.
    ///
    /// ```
    /// use vibration::{forcing::Harmonic, MassSpringDamper, ScalarSystem};
    /// let f = Harmonic::cosine(2.0, 3.0)?;
    /// let r = MassSpringDamper::new(1.0_f64, 0.1, 1.0)?.harmonic_response(f, 0.0, 0.0)?;
    /// assert_eq!(r.forcing(), f);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn forcing(&self) -> Harmonic<T> {
        self.force
    }

    /// Total response at time `t` (s): free response plus forced response from rest.
    ///
    /// # Errors
    ///
    /// [`NonFinite`](VibrationError::NonFinite) or [`Negative`](VibrationError::Negative)
    /// for a bad `t`; [`Overflow`](VibrationError::Overflow) if the result is not
    /// representable.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{forcing::Harmonic, MassSpringDamper, ScalarSystem};
    /// // Undamped, ω = ω₀/2, from rest: x = F₀/(k − mω²)·(cos ωt − cos ω₀t).
    /// let s = MassSpringDamper::new(1.0_f64, 0.0, 4.0)?;
    /// let r = s.harmonic_response(Harmonic::cosine(3.0, 1.0)?, 0.0, 0.0)?;
    /// let t = 2.5_f64;
    /// assert!((r.at(t)?.x - (t.cos() - (2.0 * t).cos())).abs() < 1e-15);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn at(&self, t: T) -> Result<Motion<T>> {
        let t = check_time(t)?;
        let basis = self.roots.basis(t);
        let free = basis.motion(self.x0, self.v0);
        let [y, dy, ddy] = self.roots.forced_unit(&self.forced, &basis, t);
        let re = |z: Complex<T>| (self.drive * z).re;
        Motion {
            x: free.x + re(y),
            v: free.v + re(dy),
            a: free.a + re(ddy),
        }
        .checked()
    }

    /// The periodic steady state `x_ss(t) = Re(H F₀ e^{i(ωt + φ)})` at time `t` (s), with
    /// `v_ss = x_ss'` and `a_ss = −ω² x_ss`. Any finite `t` is accepted.
    ///
    /// # Errors
    ///
    /// [`UndampedResonance`](VibrationError::UndampedResonance) when `c = 0` and
    /// `k = mω²` (no periodic solution exists);
    /// [`NonFinite`](VibrationError::NonFinite) for a bad `t`;
    /// [`Overflow`](VibrationError::Overflow) if not representable.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{forcing::Harmonic, MassSpringDamper, ScalarSystem};
    /// let s = MassSpringDamper::new(1.0_f64, 0.0, 4.0)?;
    /// let r = s.harmonic_response(Harmonic::cosine(3.0, 1.0)?, 0.0, 0.0)?;
    /// assert_eq!(r.steady_state(0.0)?.x, 1.0); // F₀/(k − mω²)
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn steady_state(&self, t: T) -> Result<Motion<T>> {
        let t = finite("t", t)?;
        let s = self.steady()?.amp;
        let w = self.force.omega();
        let z = s * Complex::new((w * t).cos(), (w * t).sin());
        Motion {
            x: z.re,
            v: -w * z.im,
            a: -w * w * z.re,
        }
        .checked()
    }

    /// The transient `x(t) − x_ss(t)`: the free response from
    /// `(x₀ − x_ss(0), v₀ − v_ss(0))`, at time `t ≥ 0` (s).
    ///
    /// # Errors
    ///
    /// As [`steady_state`](Self::steady_state) and [`at`](Self::at).
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{forcing::Harmonic, MassSpringDamper, ScalarSystem};
    /// let s = MassSpringDamper::new(2.0_f64, 0.6, 8.0)?;
    /// let r = s.harmonic_response(Harmonic::new(1.0, 1.5, 0.3)?, 0.1, -0.2)?;
    /// let t = 3.0;
    /// let sum = r.transient(t)?.x + r.steady_state(t)?.x;
    /// assert!((sum - r.at(t)?.x).abs() < 1e-15);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn transient(&self, t: T) -> Result<Motion<T>> {
        let t = check_time(t)?;
        let (x0, v0) = self.steady()?.transient0;
        self.roots.free(x0, v0, t).checked()
    }

    /// Steady-state amplitude `|H| |F₀|` (units of `x`).
    ///
    /// # Errors
    ///
    /// [`UndampedResonance`](VibrationError::UndampedResonance) when `c = 0` and
    /// `k = mω²`; [`Overflow`](VibrationError::Overflow) if not representable.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{forcing::Harmonic, MassSpringDamper, ScalarSystem};
    /// // Static load: the amplitude is F₀/k.
    /// let r = MassSpringDamper::new(1.0_f64, 0.3, 5.0)?
    ///     .harmonic_response(Harmonic::cosine(2.0, 0.0)?, 0.0, 0.0)?;
    /// assert_eq!(r.steady_amplitude()?, 0.4);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn steady_amplitude(&self) -> Result<T> {
        let s = self.steady()?.amp;
        representable("steady-state amplitude", s.re.hypot(s.im))
    }

    /// Steady-state phase `φ + arg H` in rad, wrapped to `(−π, π]`: the response is
    /// `|H| F₀ cos(ωt + phase)`. `arg H ∈ [−π, 0]` is the lag behind the force (−π/2 at
    /// resonance; −π above resonance for an undamped system). A negative `F₀` adds π.
    ///
    /// # Errors
    ///
    /// [`UndampedResonance`](VibrationError::UndampedResonance) when `c = 0` and
    /// `k = mω²`.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{forcing::Harmonic, MassSpringDamper, ScalarSystem};
    /// let s = MassSpringDamper::new(1.0_f64, 0.0, 1.0)?;
    /// let above = s.harmonic_response(Harmonic::cosine(1.0, 3.0)?, 0.0, 0.0)?;
    /// assert_eq!(above.steady_phase()?, std::f64::consts::PI); // −π wrapped to π
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn steady_phase(&self) -> Result<T> {
        Ok(self.steady()?.phase)
    }

    fn steady(&self) -> Result<Steady<T>> {
        self.steady.ok_or(VibrationError::UndampedResonance {
            omega: self.force.omega().to_f64(),
        })
    }
}

/// Wraps an angle to `(−π, π]`.
pub(crate) fn wrap_phase<T: Real>(phase: T) -> T {
    let two_pi = T::two_pi();
    let mut p = phase - two_pi * (phase / two_pi).round();
    if p <= -T::pi() {
        p += two_pi;
    } else if p > T::pi() {
        p -= two_pi;
    }
    p
}
