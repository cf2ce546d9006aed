use super::kernel::Forced;
use super::{Motion, Roots, check_time};
use crate::error::{Result, VibrationError, finite, representable};
use crate::forcing::Harmonic;
use crate::numerics::cdiv;
use crate::numerics::dynamic::{Singular, scaled_dynamic_stiffness};
use crate::numerics::scale::{ldexp, split};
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
/// Where the forcing node `iω` and the roots are close on the scale of `1/t` (near
/// resonance, near critical damping, small t), the total response does not add a steady
/// state to a transient that cancel it: it is evaluated as a divided difference (see
/// [the module](super)), so it stays accurate as ω → ω₀ for any damping, where `|H|`
/// grows without bound. Where every node separation `δ` has `δt ≥ 4` (underdamped, with
/// a steady state) the cheaper textbook sum
/// `X cos ωt + Y sin ωt + e^{−σt}(A cos ω_d t + B sin ω_d t)`, coefficients formed once,
/// is used instead, at no cost in accuracy, unless its two parts cancel at that instant
/// (near a beat node of a lightly damped, detuned system), which it checks until the
/// transient has decayed below an eighth of the steady state.
///
/// # Examples
///
/// ```
/// use vibration::{forcing::Harmonic, MassSpringDamper, ClosedForm, ScalarSystem};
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
    /// `e^{iφ}`, and `F₀/m` in the normalised units of [`Roots`]: the complex input of
    /// the unit forced response is `rotor·drive`.
    rotor: Complex<T>,
    drive: T,
    /// The divided-difference evaluator at the nodes `iω, λ₁, λ₂`.
    forced: Forced<T>,
    /// The periodic steady state, or why there is none.
    steady: core::result::Result<Steady<T>, NoSteady>,
    /// The textbook superposition, for the times where it is as accurate.
    textbook: Textbook<T>,
}

/// How far apart the nodes `iω, λ₁, λ₂` must be, in units of `1/t`, for the textbook
/// superposition to be used (see [`Textbook`]).
const SEPARATION: f64 = 4.0;

/// How much larger than the result (in `|x| + |v| + |a|`, normalised units) the steady
/// and transient parts may be for the textbook sum to be used (see
/// [`Textbook::motion`]).
const CANCELLATION: f64 = 4.0;

/// The textbook superposition, in the normalised units of [`Roots`] (time `t' = t·2^r`):
///
/// `x = X cos ω't' + Y sin ω't' + e^{−σ't'}(A cos ω_d't' + B sin ω_d't')`,
///
/// with `X + iY` from the steady state and `(A, B)` from its transient, so that its
/// velocity and acceleration are the same sums with coefficients formed once.
///
/// # When it is used: `t' ≥ from`
///
/// The forced response from rest is the divided difference `f[iω, λ₁, λ₂]` of `e^{zt}`,
/// and the superposition is its partial-fraction expansion
/// `Σᵢ e^{zᵢt}/Πⱼ(zᵢ − zⱼ)`: its rounding error is `u` times the size of those terms,
/// whereas the divided difference itself is at most `t²/2` (Hermite–Genocchi) and the
/// accurate form errs by `u` times that (or times its first differences, each at most
/// `t`). If every node separation `δ = |zᵢ − zⱼ|` satisfies `δt ≥ θ`, each term is at
/// most `1/θ` (one close pair, `(t/θ)/δ_far`) or `1/θ²` (two) times the accurate form's
/// own intermediate sizes, so the superposition errs by at most about as much: the
/// switch costs no accuracy. Below `θ/δ` the terms grow like `1/(δt)` and `1/(δt)²` over
/// the response (the near-resonance and near-critical cancellations), and the divided
/// difference is used. `θ` = [`SEPARATION`]; `from = θ/δ_min` is worked out once, from
/// the normalised nodes, so the choice is the same bit for bit under a change of units
/// by powers of two. Only underdamped systems (`γ² < 0`) with a steady state use it; the
/// nodes are never compared for equality.
///
/// The separation bounds the terms by the accurate form's intermediate sizes, not by
/// the result: where the steady state and the transient cancel at an instant (the beat
/// nodes of a lightly damped, detuned system) the sum still loses `u` times the parts.
/// So until `settled`, where the transient's envelope is below an eighth of the steady
/// amplitude and no such cancellation can happen, [`motion`](Self::motion) compares
/// the parts with the result and declines.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Textbook<T> {
    /// Normalised time from which the superposition is used (NaN: never, as no `t`
    /// compares `≥` to it).
    from: T,
    /// ω', ω_d', σ'.
    w: T,
    wd: T,
    /// Steady state: `x = xc cos + xs sin`, `v' = w(xs cos − xc sin)`, `a' = −w² x`.
    xc: T,
    xs: T,
    /// `w·xc`, `w·xs`, `w²`.
    wxc: T,
    wxs: T,
    w2: T,
    /// Transient `e^{−σ't'}(cos, sin)` coefficients of x, v' and a'.
    tx: (T, T),
    tv: (T, T),
    ta: (T, T),
    /// −σ'.
    neg_sigma: T,
    /// Normalised time (≥ `from`) after which the transient's envelope is below 1/8
    /// of the steady amplitude in x, v and a: no cancellation is possible, the
    /// cancellation check is skipped (+∞ if the steady state has a zero amplitude).
    settled: T,
}

impl<T: Real> Textbook<T> {
    /// The superposition that is never used.
    fn never() -> Self {
        let z = T::zero();
        Self {
            from: T::lit(f64::NAN),
            w: z,
            wd: z,
            xc: z,
            xs: z,
            wxc: z,
            wxs: z,
            w2: z,
            tx: (z, z),
            tv: (z, z),
            ta: (z, z),
            neg_sigma: z,
            settled: T::lit(f64::NAN),
        }
    }

    /// The coefficients for `roots`, steady state `steady` and normalised forcing
    /// frequency `w`, or [`never`](Self::never) where the form does not apply or a
    /// coefficient is not a comfortably normal number (the scaling identities must
    /// hold exactly on this path too).
    fn new(roots: &Roots<T>, steady: &core::result::Result<Steady<T>, NoSteady>, w: T) -> Self {
        let Ok(st) = steady else {
            return Self::never();
        };
        if !roots.underdamped() {
            return Self::never();
        }
        let (sigma, wd) = (roots.sigma, roots.gamma);
        let d1 = sigma.hypot(w - wd);
        let d2 = sigma.hypot(w + wd);
        let d12 = T::lit(2.0) * wd;
        let dmin = d1.min(d2).min(d12);
        let from = T::lit(SEPARATION) / dmin;
        let p = Complex::new(ldexp(st.amp.re, st.shift), ldexp(st.amp.im, st.shift));
        let (xc, xs) = (p.re, -p.im);
        let (a, vt) = st.transient0;
        let b = (vt + sigma * a) / wd;
        let rate = |(c, s): (T, T)| (s * wd - sigma * c, -(c * wd) - sigma * s);
        let tx = (a, b);
        let tv = rate(tx);
        let ta = rate(tv);
        let t = Self {
            from,
            w,
            wd,
            xc,
            xs,
            wxc: w * xc,
            wxs: w * xs,
            w2: w * w,
            tx,
            tv,
            ta,
            neg_sigma: -sigma,
            settled: T::lit(f64::INFINITY),
        };
        // |transient| ≤ e^{−σt}·hypot(c, s) exactly; below steady/8 from
        // t = ln(8·hypot/steady)/σ on.
        let amp = xc.hypot(xs);
        let pairs = [
            (tx.0.hypot(tx.1), amp),
            (tv.0.hypot(tv.1), w * amp),
            (ta.0.hypot(ta.1), w * w * amp),
        ];
        let mut settled = from;
        for (tr, ss) in pairs {
            settled = settled.max((T::lit(8.0) * tr / ss).ln() / sigma);
        }
        let t = Self {
            settled: if settled.finite() { settled } else { t.settled },
            ..t
        };
        // Every coefficient exactly 0 or a normal number, so that a change of units by
        // powers of two scales each coefficient exactly (a subnormal or overflowed one
        // would not).
        let ok = |x: T| x == T::zero() || (x.finite() && x.abs() >= T::min_positive());
        let all = [xc, xs, t.wxc, t.wxs, tx.0, tx.1, tv.0, tv.1, ta.0, ta.1];
        if from.finite() && all.iter().all(|&x| ok(x)) && (t.w2 == T::zero() || ok(t.w2)) {
            t
        } else {
            Self::never()
        }
    }

    /// The motion at normalised time `t ≥ from`, in normalised units, or `None` where
    /// the steady and transient parts cancel.
    ///
    /// The sum's rounding is `u` times the parts' size, and near a beat node of a
    /// lightly damped, detuned system (`x`, `v` and `a` all small at once, the parts
    /// not) that is far more than the divided difference loses: the nodes' separation
    /// cannot see this, the parts can, at the cost of a few absolute values.
    #[inline]
    fn motion(&self, t: T) -> Option<Motion<T>> {
        let (m, parts) = self.sum(t);
        let size = m.x.abs() + m.v.abs() + m.a.abs();
        (parts <= T::lit(CANCELLATION) * size).then_some(m)
    }

    /// The superposition at normalised time `t`, and the size of its parts
    /// (`Σ |steady| + |transient|` over x, v, a).
    #[inline]
    fn sum(&self, t: T) -> (Motion<T>, T) {
        let (s1, c1) = (self.w * t).sin_cos();
        let (s2, c2) = (self.wd * t).sin_cos();
        let e = (self.neg_sigma * t).exp();
        let x_ss = self.xc * c1 + self.xs * s1;
        let (ec, es) = (e * c2, e * s2);
        let (v_ss, a_ss) = (self.wxs * c1 - self.wxc * s1, -(self.w2 * x_ss));
        let x_tr = self.tx.0 * ec + self.tx.1 * es;
        let v_tr = self.tv.0 * ec + self.tv.1 * es;
        let a_tr = self.ta.0 * ec + self.ta.1 * es;
        let parts = x_ss.abs() + x_tr.abs() + v_ss.abs() + v_tr.abs() + a_ss.abs() + a_tr.abs();
        let m = Motion {
            x: x_ss + x_tr,
            v: v_ss + v_tr,
            a: a_ss + a_tr,
        };
        (m, parts)
    }
}

/// Why a harmonic response has no periodic steady state.
#[derive(Debug, Clone, Copy, PartialEq)]
enum NoSteady {
    /// `c = 0` and `k = mω²`, ω > 0.
    Resonance,
    /// ω = 0 and `k = 0`: a static load on a free mass.
    Unbounded,
}

/// The steady state, worked out once per response.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Steady<T> {
    /// `H F₀ e^{iφ} = amp·2^{shift}`, the complex amplitude: `x_ss(t) = Re(H F₀ e^{i(ωt+φ)})`.
    /// `amp` is formed on mantissas, so it neither overflows nor underflows.
    amp: Complex<T>,
    shift: i32,
    /// `ω = w·2^{ew}`, `w ∈ [1, 2)` (`w = 0` for ω = 0).
    w: T,
    ew: i32,
    /// `φ + arg H` (+π for `F₀ < 0`), wrapped to `(−π, π]`.
    phase: T,
    /// The transient's initial state `(x₀ − x_ss(0), v₀ − v_ss(0))`, normalised velocity.
    transient0: (T, T),
}

/// The steady state of `m x'' + c x' + k x = F₀ cos(ωt + φ)`, formed on mantissas and
/// exponents: `1/H = k − mω² + icω` comes scaled by the power of two of its largest term
/// from the one dynamic-stiffness kernel the frequency module uses too, so neither the
/// phase nor the amplitude suffers a spurious overflow or underflow; the amplitude is
/// rescaled once at the end (to 0 if it underflows).
fn steady_state<T: Real>(
    roots: &Roots<T>,
    f0: T,
    w: T,
    phi: T,
    x0: T,
    v0: T,
) -> core::result::Result<Steady<T>, NoSteady> {
    let t = scaled_dynamic_stiffness(roots.m, roots.c, roots.k, w).map_err(|e| match e {
        Singular::Unbounded => NoSteady::Unbounded,
        Singular::Resonance => NoSteady::Resonance,
    })?;
    let d = t.value();
    let (re, im, top) = (d.re, d.im, t.top);
    let (mw, ew) = (t.mw, t.ew);
    let (mf, ef) = split(f0);
    let rotor = Complex::new(phi.cos(), phi.sin());
    // Smith's division keeps H F₀ e^{iφ} free of spurious overflow or underflow of |1/H|².
    let amp = cdiv(rotor * mf, Complex::new(re, im));
    let shift = ef - top;
    let mut phase = phi - im.atan2(re);
    if f0 < T::zero() {
        phase += T::pi();
    }
    let xss0 = ldexp(amp.re, shift);
    let vss0 = -ldexp(mw * amp.im, shift + ew);
    Ok(Steady {
        amp,
        shift,
        w: mw,
        ew,
        phase: wrap_phase(phase),
        transient0: (x0 - xss0, roots.velocity(v0 - vss0)),
    })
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
        let steady = steady_state(&roots, f0, w, phi, x0, v0);
        Ok(Self {
            forced: roots.forced(w),
            rotor: Complex::new(phi.cos(), phi.sin()),
            drive: roots.acceleration_of(f0),
            textbook: Textbook::new(&roots, &steady, roots.rate(w)),
            steady,
            x0,
            v0: roots.velocity(v0),
            roots,
            force,
        })
    }

    /// The forcing this response was built for.
    ///
    /// ```
    /// use vibration::{forcing::Harmonic, MassSpringDamper, ClosedForm, ScalarSystem};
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
    /// use vibration::{forcing::Harmonic, MassSpringDamper, ClosedForm, ScalarSystem};
    /// // Undamped, ω = ω₀/2, from rest: x = F₀/(k − mω²)·(cos ωt − cos ω₀t).
    /// let s = MassSpringDamper::new(1.0_f64, 0.0, 4.0)?;
    /// let r = s.harmonic_response(Harmonic::cosine(3.0, 1.0)?, 0.0, 0.0)?;
    /// let t = 2.5_f64;
    /// assert!((r.at(t)?.x - (t.cos() - (2.0 * t).cos())).abs() < 1e-15);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn at(&self, t: T) -> Result<Motion<T>> {
        let t = self.roots.time(check_time(t)?);
        if t >= self.textbook.settled && t.finite() {
            return self.roots.physical(self.textbook.sum(t).0).checked();
        }
        if t >= self.textbook.from
            && t.finite()
            && let Some(m) = self.textbook.motion(t)
        {
            return self.roots.physical(m).checked();
        }
        self.accurate(t)
    }

    /// The divided-difference form at normalised time `t`, accurate for every ω.
    fn accurate(&self, t: T) -> Result<Motion<T>> {
        let basis = self.roots.basis(t);
        let free = basis.motion(self.x0, self.v0);
        let [y, dy, ddy] = self.roots.forced_unit(&self.forced, &basis, t, self.drive);
        let re = |z: Complex<T>| (self.rotor * z).re;
        self.roots
            .physical(Motion {
                x: free.x + re(y),
                v: free.v + re(dy),
                a: free.a + re(ddy),
            })
            .checked()
    }

    /// The periodic steady state `x_ss(t) = Re(H F₀ e^{i(ωt + φ)})` at time `t` (s), with
    /// `v_ss = x_ss'` and `a_ss = −ω² x_ss`. Any finite `t` is accepted.
    ///
    /// # Errors
    ///
    /// [`UndampedResonance`](VibrationError::UndampedResonance) when `c = 0` and
    /// `k = mω²`, ω > 0 (no periodic solution exists);
    /// [`Unbounded`](VibrationError::Unbounded) for a static load (ω = 0) on a system
    /// without a spring (`k = 0`, damped or not: the mass drifts for as long as the load
    /// acts); [`NonFinite`](VibrationError::NonFinite) for a bad `t`;
    /// [`Overflow`](VibrationError::Overflow) if not representable.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{forcing::Harmonic, MassSpringDamper, ClosedForm, ScalarSystem};
    /// let s = MassSpringDamper::new(1.0_f64, 0.0, 4.0)?;
    /// let r = s.harmonic_response(Harmonic::cosine(3.0, 1.0)?, 0.0, 0.0)?;
    /// assert_eq!(r.steady_state(0.0)?.x, 1.0); // F₀/(k − mω²)
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn steady_state(&self, t: T) -> Result<Motion<T>> {
        let t = finite("t", t)?;
        let s = self.steady()?;
        let w = self.force.omega();
        let z = s.amp * Complex::new((w * t).cos(), (w * t).sin());
        Motion {
            x: ldexp(z.re, s.shift),
            v: ldexp(-s.w * z.im, s.shift + s.ew),
            a: ldexp(-s.w * s.w * z.re, s.shift + 2 * s.ew),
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
    /// use vibration::{forcing::Harmonic, MassSpringDamper, ClosedForm, ScalarSystem};
    /// let s = MassSpringDamper::new(2.0_f64, 0.6, 8.0)?;
    /// let r = s.harmonic_response(Harmonic::new(1.0, 1.5, 0.3)?, 0.1, -0.2)?;
    /// let t = 3.0;
    /// let sum = r.transient(t)?.x + r.steady_state(t)?.x;
    /// assert!((sum - r.at(t)?.x).abs() < 1e-15);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn transient(&self, t: T) -> Result<Motion<T>> {
        let t = self.roots.time(check_time(t)?);
        let (x0, v0) = self.steady()?.transient0;
        self.roots
            .physical(self.roots.basis(t).motion(x0, v0))
            .checked()
    }

    /// Steady-state amplitude `|H| |F₀|` (units of `x`), formed on mantissas: an
    /// amplitude below the range of `T` is returned as the 0 (or subnormal) it rounds
    /// to, not as an error.
    ///
    /// # Errors
    ///
    /// [`UndampedResonance`](VibrationError::UndampedResonance) when `c = 0` and
    /// `k = mω²`, ω > 0; [`Unbounded`](VibrationError::Unbounded) for ω = 0 and `k = 0`;
    /// [`Overflow`](VibrationError::Overflow) if the amplitude is beyond the range.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{forcing::Harmonic, MassSpringDamper, ClosedForm, ScalarSystem, VibrationError};
    /// // Static load: the amplitude is F₀/k.
    /// let r = MassSpringDamper::new(1.0_f64, 0.3, 5.0)?
    ///     .harmonic_response(Harmonic::cosine(2.0, 0.0)?, 0.0, 0.0)?;
    /// assert_eq!(r.steady_amplitude()?, 0.4);
    /// // A static load on a free (damped) mass has no bounded steady state.
    /// let free = MassSpringDamper::new(1.0_f64, 0.5, 0.0)?
    ///     .harmonic_response(Harmonic::cosine(1.0, 0.0)?, 0.0, 0.0)?;
    /// assert!(matches!(free.steady_amplitude(), Err(VibrationError::Unbounded { .. })));
    /// // |H| = 1e-600 underflows: the amplitude is 0, a value.
    /// let stiff = MassSpringDamper::new(1e-10_f64, 1e300, 0.0)?
    ///     .harmonic_response(Harmonic::cosine(1.0, 1e300)?, 0.0, 0.0)?;
    /// assert_eq!(stiff.steady_amplitude()?, 0.0);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn steady_amplitude(&self) -> Result<T> {
        let s = self.steady()?;
        representable(
            "steady-state amplitude",
            ldexp(s.amp.re.hypot(s.amp.im), s.shift),
        )
    }

    /// Steady-state phase `φ + arg H` in rad, wrapped to `(−π, π]`: the response is
    /// `|H| F₀ cos(ωt + phase)`. `arg H ∈ [−π, 0]` is the lag behind the force (−π/2 at
    /// resonance; −π above resonance for an undamped system). A negative `F₀` adds π.
    ///
    /// `arg H` is taken from `1/H` scaled by a power of two (exact), so it is right also
    /// when `mω²` or `cω` is beyond the range of `T`.
    ///
    /// # Errors
    ///
    /// [`UndampedResonance`](VibrationError::UndampedResonance) when `c = 0` and
    /// `k = mω²`, ω > 0; [`Unbounded`](VibrationError::Unbounded) for ω = 0 and `k = 0`.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{forcing::Harmonic, MassSpringDamper, ClosedForm, ScalarSystem};
    /// let s = MassSpringDamper::new(1.0_f64, 0.0, 1.0)?;
    /// let above = s.harmonic_response(Harmonic::cosine(1.0, 3.0)?, 0.0, 0.0)?;
    /// assert_eq!(above.steady_phase()?, std::f64::consts::PI); // −π wrapped to π
    /// // cω = 1e600 and mω² = 1e590: the lag is π/2 + 1e-10.
    /// let stiff = MassSpringDamper::new(1e-10_f64, 1e300, 0.0)?
    ///     .harmonic_response(Harmonic::cosine(1.0, 1e300)?, 0.0, 0.0)?;
    /// assert!((stiff.steady_phase()? + std::f64::consts::FRAC_PI_2 + 1e-10).abs() < 1e-16);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn steady_phase(&self) -> Result<T> {
        Ok(self.steady()?.phase)
    }

    fn steady(&self) -> Result<Steady<T>> {
        self.steady.map_err(|why| match why {
            NoSteady::Resonance => VibrationError::UndampedResonance {
                omega: self.force.omega().to_f64(),
            },
            NoSteady::Unbounded => VibrationError::Unbounded {
                quantity: "steady state",
            },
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

#[cfg(test)]
mod tests {
    //! The switch between the textbook superposition and the divided difference, against
    //! the independent 60-digit oracle `tests/data/harmonic_sweep/oracle.jsonl` (see the
    //! script beside it): 77 underdamped cases, ζ from 1e-6 to 0.99, ω/ω₀ from 0.1 to 10
    //! with 1 ± 1e-6 and 1 ± 1e-3, 24 times each from 1e-3 to 3000 periods, so every case
    //! has points on both sides of `from`.
    //!
    //! Errors are measured in units of `u·(scale + S)`, the reference data's own model of
    //! an error that costs no accuracy (their strict gate is 16 of these units), with `scale` the energy norm of the state (`ω₀·` it for v,
    //! `(k|x| + c|v| + |F|)/m` for a) and `S = Σ_p |p ∂y/∂p|` over the nine inputs (the
    //! effect of rounding each input by `u`, inherent to any form), both from the
    //! oracle. Both forms are evaluated at every point. Where it is used, the textbook form
    //! must stay within 2 units (it reaches 0.9; the divided difference reaches 6.7 at the
    //! same points), and the divided difference within 16 where it is used. Below the
    //! switch the textbook error grows like `(from/t)²` (worst per decade of `t/from`,
    //! f64: 0.23 in `[0.1, 1)`, 1.4·16 in `[0.01, 0.1)`, 1e6·16 at `1e-9`): it must fail
    //! the 16-unit gate there, or the criterion would not be needed, and a switch 10×
    //! earlier (θ = 0.4) fails the 2-unit gate.
    use super::*;
    use crate::MassSpringDamper;
    use serde_json::Value;

    fn rows() -> Vec<Value> {
        let path = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/tests/data/harmonic_sweep/oracle.jsonl"
        );
        let text = std::fs::read_to_string(path).expect("oracle data");
        let rows: Vec<Value> = text
            .lines()
            .map(|l| serde_json::from_str(l).expect("JSON line"))
            .collect();
        assert_eq!(rows.len(), 7 * 11 * 24);
        rows
    }

    fn num(row: &Value, key: &str) -> f64 {
        row[key].as_f64().expect(key)
    }

    /// Worst error / gate, with where.
    #[derive(Default)]
    struct Worst(f64, String);

    impl Worst {
        fn add(&mut self, r: f64, at: impl FnOnce() -> String) {
            if r > self.0 || r.is_nan() {
                *self = Worst(r, at());
            }
        }
    }

    fn sweep<T: Real>() {
        let u = T::epsilon().to_f64() / 2.0;
        let (mut fast, mut slow) = (0, 0);
        let (mut tb_fast, mut acc_fast) = (Worst::default(), Worst::default());
        let (mut tb_slow, mut acc_slow) = (Worst::default(), Worst::default());
        for row in rows() {
            let p = |k: &str| T::lit(num(&row, k));
            let s = MassSpringDamper::new(p("m"), p("c"), p("k")).unwrap();
            let force = Harmonic::new(p("F0"), p("omega"), p("phi")).unwrap();
            let r = HarmonicResponse::new(&s, force, p("x0"), p("v0")).unwrap();
            let t = p("t");
            let tn = r.roots.time(t);
            assert!(
                r.textbook.from.finite(),
                "every case is underdamped and damped"
            );
            let acc = r.accurate(tn).unwrap();
            let tb = r.roots.physical(r.textbook.sum(tn).0);
            let on_fast = tn >= r.textbook.settled
                || (tn >= r.textbook.from && r.textbook.motion(tn).is_some());
            // `at` dispatches on the criterion, bit for bit.
            assert_eq!(r.at(t).unwrap(), if on_fast { tb } else { acc });
            let (x, v, a) = (num(&row, "x"), num(&row, "v"), num(&row, "a"));
            let (m, c, k) = (num(&row, "m"), num(&row, "c"), num(&row, "k"));
            let w0 = (k / m).sqrt();
            let force_now =
                num(&row, "F0") * (num(&row, "omega") * num(&row, "t") + num(&row, "phi")).cos();
            let scale = x.hypot(v / w0);
            let scales = [
                scale,
                w0 * scale,
                (k * x.abs() + c * v.abs() + force_now.abs()) / m,
            ];
            let sens = [num(&row, "S_x"), num(&row, "S_v"), num(&row, "S_a")];
            let exact = [x, v, a];
            let ratio = |mo: Motion<T>| {
                let got = [mo.x.to_f64(), mo.v.to_f64(), mo.a.to_f64()];
                (0..3)
                    .map(|i| (got[i] - exact[i]).abs() / (u * (scales[i] + sens[i])))
                    .fold(0.0, f64::max)
            };
            let (rt, ra) = (ratio(tb), ratio(acc));
            let at = || {
                let dt = r.textbook.from.to_f64();
                format!(
                    "ζ {} r {} t {:.4e} (t'/from {:.3e})",
                    num(&row, "zeta_nom"),
                    num(&row, "r_nom"),
                    num(&row, "t"),
                    tn.to_f64() / dt
                )
            };
            if on_fast {
                fast += 1;
                tb_fast.add(rt, at);
                acc_fast.add(ra, at);
            } else {
                slow += 1;
                tb_slow.add(rt, at);
                acc_slow.add(ra, at);
            }
        }
        let name = core::any::type_name::<T>();
        for (what, w) in [
            ("textbook, where used", &tb_fast),
            ("divided difference, same points", &acc_fast),
            ("divided difference, where used", &acc_slow),
            ("textbook, where not used", &tb_slow),
        ] {
            println!(
                "{name} {what}: worst err/(u(scale + S)) {:.3} at {}",
                w.0, w.1
            );
        }
        println!("{name}: {fast} points on the textbook side, {slow} on the other");
        assert!(fast > 300 && slow > 300, "both sides are exercised");
        assert!(tb_fast.0 <= 2.0, "textbook where used: {}", tb_fast.1);
        assert!(
            acc_slow.0 <= 16.0,
            "divided difference where used: {}",
            acc_slow.1
        );
        assert!(
            tb_slow.0 > 16.0,
            "the textbook form never fails below the switch: the criterion is not needed"
        );
    }

    #[test]
    fn textbook_switch_costs_no_accuracy_f64() {
        sweep::<f64>();
    }

    #[test]
    fn textbook_switch_costs_no_accuracy_f32() {
        sweep::<f32>();
    }
}
