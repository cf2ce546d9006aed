//! Properties of the closed forms over wide, log-uniform parameter ranges, for f64 and
//! f32: initial conditions, the ODE itself (residual from the analytic derivatives),
//! continuity through ζ = 1 and through ω = ω₀, linearity and superposition, and the
//! mechanical–electrical analogy.
//!
//! Tolerances are multiples of the scalar's epsilon `ε`; each states why.

use proptest::prelude::*;
use vibration::analytic::Motion;
use vibration::forcing::{Harmonic, Step};
use vibration::{ClosedForm, MassSpringDamper, ParallelRlc, Real, ScalarSystem, SeriesRlc};

/// Log-uniform in `[lo, hi]`.
fn log_uniform(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
    (lo.ln()..=hi.ln()).prop_map(f64::exp)
}

/// Damping ratios from 0 to 50, dense near 1 (including within 1e-12..1e-6 of 1, and 1).
fn zeta() -> impl Strategy<Value = f64> {
    prop_oneof![
        Just(0.0),
        Just(1.0),
        log_uniform(1e-6, 50.0),
        (log_uniform(1e-12, 1e-6), any::<bool>()).prop_map(|(d, up)| if up {
            1.0 + d
        } else {
            1.0 - d
        }),
    ]
}

/// Dimensionless time τ = ω₀ t: 0, short, and up to 1000 periods.
fn tau() -> impl Strategy<Value = f64> {
    prop_oneof![
        Just(0.0),
        log_uniform(1e-4, 2.0 * std::f64::consts::PI * 1e3)
    ]
}

fn state() -> impl Strategy<Value = (f64, f64)> {
    (-10.0..10.0f64, -10.0..10.0f64)
}

#[derive(Debug, Clone, Copy)]
struct Params {
    m: f64,
    w0: f64,
    zeta: f64,
}

fn params() -> impl Strategy<Value = Params> {
    (log_uniform(1e-3, 1e3), log_uniform(0.1, 1e3), zeta()).prop_map(|(m, w0, zeta)| Params {
        m,
        w0,
        zeta,
    })
}

fn sys<T: Real>(p: Params) -> MassSpringDamper<T> {
    MassSpringDamper::from_natural_frequency(T::lit(p.m), T::lit(p.w0), T::lit(p.zeta)).unwrap()
}

fn eps<T: Real>() -> f64 {
    T::epsilon().to_f64()
}

/// `|m a + c v + k x − F| / (m|a| + c|v| + k|x| + |F| + floor)`.
///
/// `floor = (m + c + k)·MIN_POSITIVE`: a decayed state below the normal range of `T`
/// (e^{−σt} < 1e-308 for f64) has only absolute precision, one subnormal ulp.
fn residual<T: Real>(s: &MassSpringDamper<T>, mo: Motion<T>, force: f64) -> f64 {
    residual_with(s, mo, force, 0.0)
}

/// As [`residual`], with `extra` added to the size of the terms.
fn residual_with<T: Real>(s: &MassSpringDamper<T>, mo: Motion<T>, force: f64, extra: f64) -> f64 {
    let (m, c, k) = (
        s.mass().to_f64(),
        s.damping().to_f64(),
        s.stiffness().to_f64(),
    );
    let (x, v, a) = (mo.x.to_f64(), mo.v.to_f64(), mo.a.to_f64());
    let tiny = T::min_positive().to_f64();
    let terms =
        (m * a).abs() + (c * v).abs() + (k * x).abs() + force.abs() + extra + (m + c + k) * tiny;
    // Among subnormals this f64 sum itself rounds to multiples of the smallest one,
    // 4.9e-324 (half of it at each of its three products and three sums): that much of
    // the residual is the test's arithmetic, not the response's.
    let own = 4.0 * f64::from_bits(1);
    ((m * a + c * v + k * x - force).abs() - own).max(0.0) / terms
}

/// The size of the ODE's terms for the two basis solutions that a free response from
/// `(x0, v0)` superposes: `Σ |x0|·T(u₁) + |v0|·T(u₂)` with `u₁` from (1, 0), `u₂` from
/// (0, 1) and `T(u) = m|a| + c|v| + k|x|`. Rounding in the superposition is relative to
/// this, not to the (possibly much smaller) result: initial data near the slow
/// eigendirection (`v0 ≈ −σ x0` at critical damping) cancel to leave a small state.
fn basis_terms<T: Real>(s: &MassSpringDamper<T>, x0: f64, v0: f64, t: T) -> f64 {
    let (m, c, k) = (
        s.mass().to_f64(),
        s.damping().to_f64(),
        s.stiffness().to_f64(),
    );
    let size =
        |u: Motion<T>| m * u.a.to_f64().abs() + c * u.v.to_f64().abs() + k * u.x.to_f64().abs();
    let u1 = s.free_response(T::one(), T::zero()).unwrap().at(t).unwrap();
    let u2 = s.free_response(T::zero(), T::one()).unwrap().at(t).unwrap();
    x0.abs() * size(u1) + v0.abs() * size(u2)
}

fn initial_conditions<T: Real>(p: Params, x0: f64, v0: f64) -> Result<(), TestCaseError> {
    let s = sys::<T>(p);
    let mo = s
        .free_response(T::lit(x0), T::lit(v0))
        .unwrap()
        .at(T::zero())
        .unwrap();
    prop_assert_eq!(mo.x, T::lit(x0));
    prop_assert_eq!(mo.v, T::lit(v0));
    let f = Harmonic::new(T::lit(2.0), T::lit(p.w0 * 0.7), T::lit(0.4)).unwrap();
    let mo = s
        .harmonic_response(f, T::lit(x0), T::lit(v0))
        .unwrap()
        .at(T::zero())
        .unwrap();
    prop_assert_eq!(mo.x, T::lit(x0));
    prop_assert_eq!(mo.v, T::lit(v0));
    let st = s
        .step_response(Step::constant(T::lit(3.0)).unwrap())
        .unwrap()
        .at(T::zero())
        .unwrap();
    prop_assert_eq!((st.x, st.v), (T::zero(), T::zero()));
    // At t = 0⁺ a step gives a = F₀/m exactly as the ODE says.
    prop_assert!(residual(&s, st, 3.0) <= 4.0 * eps::<T>());
    Ok(())
}

/// The residual of the ODE is a few ε of the size of its terms (including the basis
/// terms the free part superposes, see [`basis_terms`]). The only growth with
/// time is the rounding of the phase `ωt + φ` of the forcing, evaluated here by the test
/// as `F₀ cos(ωt + φ)` and inside the crate as `Re(F₀ e^{iφ} e^{iωt})`: an absolute phase
/// difference of about ε·ωt, hence the `(1 + ωt)` factor.
fn ode<T: Real>(
    p: Params,
    x0: f64,
    v0: f64,
    tau: f64,
    r: f64,
    phi: f64,
) -> Result<(), TestCaseError> {
    let s = sys::<T>(p);
    let t = T::lit(tau / p.w0);
    let free = s
        .free_response(T::lit(x0), T::lit(v0))
        .unwrap()
        .at(t)
        .unwrap();
    let basis = basis_terms(&s, x0, v0, t);
    let res = residual_with(&s, free, 0.0, basis);
    prop_assert!(
        res <= 64.0 * eps::<T>(),
        "free residual {res:e} for {p:?}, τ = {tau}"
    );

    let w = T::lit(p.w0 * r);
    let f = Harmonic::new(T::lit(5.0), w, T::lit(phi)).unwrap();
    let mo = s
        .harmonic_response(f, T::lit(x0), T::lit(v0))
        .unwrap()
        .at(t)
        .unwrap();
    let force = 5.0 * (w.to_f64() * t.to_f64() + T::lit(phi).to_f64()).cos();
    let res = residual_with(&s, mo, force, basis);
    let allowed = 64.0 * eps::<T>() * (1.0 + w.to_f64() * t.to_f64());
    prop_assert!(
        res <= allowed,
        "harmonic residual {res:e} > {allowed:e} for {p:?}, τ = {tau}, r = {r}"
    );
    Ok(())
}

/// `|x(c₀ + h) − 2x(c₀) + x(c₀ − h)|` at `c₀ = 2√(km)` (critical, to rounding), relative
/// to the state scale, with `h` a power of two near `δ·c₀`, so that `c₀ ± h` are exact
/// and the three systems differ by exactly ±h (no input rounding enters the difference).
/// The exact second difference is `δ² x_ζζ`; x is analytic in ζ (a function of σ and γ²)
/// with `|x_ζζ| ≲ (1 + τ)⁴ · scale`, so for `δ ≤ 1e-8` (f64) and `τ ≤ 10` it is below
/// 2e-12. The rounding part is a few ε per evaluation of the superposed terms, so the
/// scale includes them, `e^{−τ}(1 + τ)(|x₀| + |v₀|/ω₀)`, not only the state itself: the
/// terms `x₀(1 + σt)` and `v₀ t` can cancel (a regression case, checked with mpmath:
/// x(t) = −3.2e-5 from terms of ±5.8e-3, a 180-fold cancellation; the errors of 44–128
/// ulps of x(t) are about one ulp of the terms, and the problem's condition number there
/// is about 370). On that case the scale grows 175-fold (7.1e-5 to 1.24e-2): the bound
/// is the terms' rounding, not a tighter one that the state alone would suggest. A
/// formula that loses
/// `log10(1/√|ζ² − 1|)` digits (the two-exponential form) fails this by orders of
/// magnitude.
fn continuity_zeta<T: Real>(
    p: Params,
    x0: f64,
    v0: f64,
    tau: f64,
    delta: f64,
) -> Result<(), TestCaseError> {
    let m = T::lit(p.m);
    let k = m * T::lit(p.w0) * T::lit(p.w0);
    let c0 = T::lit(2.0) * (k * m).sqrt();
    let h = T::lit(2.0).powi((c0.to_f64() * delta).log2().floor() as i32);
    let (lo_c, hi_c) = (c0 - h, c0 + h);
    prop_assume!(hi_c - c0 == h && c0 - lo_c == h);
    let delta = (h / c0).to_f64();
    let at = |c: T| {
        let s = MassSpringDamper::new(m, c, k).unwrap();
        s.free_response(T::lit(x0), T::lit(v0))
            .unwrap()
            .at(T::lit(tau / p.w0))
            .unwrap()
    };
    let (lo, mid, hi) = (at(lo_c), at(c0), at(hi_c));
    let terms = (-tau).exp() * (1.0 + tau) * (x0.abs() + v0.abs() / p.w0);
    let scale = mid.x.to_f64().abs() + mid.v.to_f64().abs() / p.w0 + terms + 1e-300;
    let second = (hi.x.to_f64() - 2.0 * mid.x.to_f64() + lo.x.to_f64()).abs() / scale;
    let allowed = 64.0 * eps::<T>() + delta * delta * (1.0 + tau).powi(4);
    prop_assert!(
        second <= allowed,
        "ζ second difference {second:e} > {allowed:e} (δ = {delta:e}, τ = {tau})"
    );
    // And the one-sided differences are first order in δ.
    let first = (hi.x.to_f64() - lo.x.to_f64()).abs() / scale;
    prop_assert!(first <= 64.0 * eps::<T>() + 2.0 * delta * (1.0 + tau).powi(3));
    Ok(())
}

/// The forced response is continuous through ω = ω₀ for any damping including none; the
/// second difference in ω (relative to the response scale `F₀ t/(2mω₀)` at resonance) is
/// `δ² ∂²x/∂r²`, bounded by `(1 + τ)²` for `τ ≤ 50`, plus rounding. The textbook undamped
/// formula `F₀(cos ωt − cos ω₀t)/(m(ω₀² − ω²))` loses `log10(1/δ)` digits here.
fn continuity_omega<T: Real>(p: Params, tau: f64, delta: f64) -> Result<(), TestCaseError> {
    let s = sys::<T>(p);
    let t = T::lit(tau / p.w0);
    let at = |r: f64| {
        let f = Harmonic::cosine(T::one(), T::lit(p.w0 * r)).unwrap();
        s.harmonic_response(f, T::zero(), T::zero())
            .unwrap()
            .at(t)
            .unwrap()
            .x
            .to_f64()
    };
    let (lo, mid, hi) = (at(1.0 - delta), at(1.0), at(1.0 + delta));
    let scale = (tau / p.w0) / (2.0 * p.m * p.w0) + 1.0 / (p.m * p.w0 * p.w0);
    let second = (hi - 2.0 * mid + lo).abs() / scale;
    let allowed = 64.0 * eps::<T>() * (1.0 + tau) + delta * delta * (1.0 + tau).powi(2) * 4.0;
    prop_assert!(
        second <= allowed,
        "ω second difference {second:e} > {allowed:e} (δ = {delta:e}, τ = {tau}, {p:?})"
    );
    Ok(())
}

/// Linearity. (1) The response to `cos(ωt + φ)` is `cos φ·x_cos − sin φ·x_sin`; (2) the
/// total response is transient + steady state (two different evaluation paths); (3) a
/// step response is `(F₀/k)(1 − u₁(t))` with `u₁` the free response from (1, 0).
/// The comparisons are relative to the size of the superposed terms (that is what
/// superposition can promise), a few ε times `(1 + (ω + ω₀)t)` for phase rounding.
fn linearity<T: Real>(p: Params, tau: f64, r: f64, phi: f64) -> Result<(), TestCaseError> {
    let s = sys::<T>(p);
    let t = T::lit(tau / p.w0);
    let w = T::lit(p.w0 * r);
    let x_of = |phase: f64| {
        let f = Harmonic::new(T::one(), w, T::lit(phase)).unwrap();
        s.harmonic_response(f, T::zero(), T::zero())
            .unwrap()
            .at(t)
            .unwrap()
            .x
            .to_f64()
    };
    let phi_t = T::lit(phi).to_f64();
    let sin_phase = -T::frac_pi_2().to_f64();
    let (xc, xs, xp) = (x_of(0.0), x_of(sin_phase), x_of(phi_t));
    // cos(ωt + φ) = cos φ·cos ωt − sin φ·sin ωt, and x_sin answers cos(ωt − π/2).
    let combo = phi_t.cos() * xc - phi_t.sin() * xs;
    let size = xc.abs() + xs.abs() + 1e-300;
    // The responses from rest hold the free oscillation at ω₀ too, whose phase ω₀t
    // rounds as the forcing's ωt does.
    let allowed = 64.0 * eps::<T>() * (1.0 + (w.to_f64() + p.w0) * t.to_f64());
    prop_assert!(
        (xp - combo).abs() <= allowed * size,
        "phase superposition {xp:e} vs {combo:e}"
    );

    let f = Harmonic::new(T::lit(2.0), w, T::lit(phi)).unwrap();
    let h = s.harmonic_response(f, T::lit(0.3), T::lit(-0.2)).unwrap();
    if let (Ok(tr), Ok(ss)) = (h.transient(t), h.steady_state(t)) {
        let total = h.at(t).unwrap();
        // The steady state's amplitude, not its value: near a zero of its cosine the
        // phase's rounding still moves it by ε·ωt times the amplitude.
        let amplitude = h.steady_amplitude().map_or(0.0, |a| a.to_f64());
        let size = tr.x.to_f64().abs() + ss.x.to_f64().abs() + amplitude;
        let allowed = 64.0 * eps::<T>() * (1.0 + (w.to_f64() + p.w0) * t.to_f64());
        prop_assert!(((tr.x + ss.x) - total.x).to_f64().abs() <= allowed * size + 1e-300);
    }

    let f0 = T::lit(3.0);
    let step = s
        .step_response(Step::constant(f0).unwrap())
        .unwrap()
        .at(t)
        .unwrap();
    let u1 = s.free_response(T::one(), T::zero()).unwrap().at(t).unwrap();
    let xs = (f0 / s.stiffness()).to_f64();
    let expect = xs * (1.0 - u1.x.to_f64());
    prop_assert!(
        (step.x.to_f64() - expect).abs() <= 64.0 * eps::<T>() * xs * (1.0 + tau),
        "step {:e} vs (F0/k)(1 - u1) {expect:e}",
        step.x.to_f64()
    );
    Ok(())
}

/// A series RLC with `L = m`, `R = c`, `C = 1/k` and a parallel RLC with `C = m`,
/// `R = 1/c`, `L = 1/k` are the same system: their `(m, c, k)` are the mechanical ones
/// to within the rounding of `1/(1/x)` (2 ulp), and with the same `(m, c, k)` every
/// closed form gives bit-identical numbers, because there is one implementation.
fn analogy<T: Real>(p: Params, x0: f64, v0: f64, tau: f64, r: f64) -> Result<(), TestCaseError> {
    prop_assume!(p.zeta > 0.0);
    let s = sys::<T>(p);
    let (m, c, k) = (s.mass(), s.damping(), s.stiffness());
    let series = SeriesRlc::new(c, m, T::one() / k).unwrap();
    let parallel = ParallelRlc::new(T::one() / c, T::one() / k, m).unwrap();
    let ulp2 = T::lit(2.0) * T::epsilon();
    for (name, sm, sc, sk) in [
        (
            "series",
            series.mass(),
            series.damping(),
            series.stiffness(),
        ),
        (
            "parallel",
            parallel.mass(),
            parallel.damping(),
            parallel.stiffness(),
        ),
    ] {
        prop_assert!((sm - m).abs() <= ulp2 * m, "{name} m");
        prop_assert!((sc - c).abs() <= ulp2 * c, "{name} c");
        prop_assert!((sk - k).abs() <= ulp2 * k, "{name} k");
    }
    let t = T::lit(tau / p.w0);
    let (x0, v0) = (T::lit(x0), T::lit(v0));
    let force = Harmonic::new(T::lit(2.0), T::lit(p.w0 * r), T::lit(0.3)).unwrap();
    let same = |a: Motion<T>, b: Motion<T>| a == b;
    let twin_s =
        MassSpringDamper::new(series.mass(), series.damping(), series.stiffness()).unwrap();
    let twin_p =
        MassSpringDamper::new(parallel.mass(), parallel.damping(), parallel.stiffness()).unwrap();
    prop_assert!(same(
        series.free_response(x0, v0).unwrap().at(t).unwrap(),
        twin_s.free_response(x0, v0).unwrap().at(t).unwrap()
    ));
    prop_assert!(same(
        parallel.free_response(x0, v0).unwrap().at(t).unwrap(),
        twin_p.free_response(x0, v0).unwrap().at(t).unwrap()
    ));
    prop_assert!(same(
        series
            .harmonic_response(force, x0, v0)
            .unwrap()
            .at(t)
            .unwrap(),
        twin_s
            .harmonic_response(force, x0, v0)
            .unwrap()
            .at(t)
            .unwrap()
    ));
    prop_assert!(same(
        parallel
            .harmonic_response(force, x0, v0)
            .unwrap()
            .at(t)
            .unwrap(),
        twin_p
            .harmonic_response(force, x0, v0)
            .unwrap()
            .at(t)
            .unwrap()
    ));
    // The electrical Q is the mechanical one.
    prop_assert!(
        ((series.quality_factor() - s.quality_factor()) / s.quality_factor()).abs()
            <= T::lit(4.0) * T::epsilon()
    );
    prop_assert!(
        ((parallel.quality_factor() - s.quality_factor()) / s.quality_factor()).abs()
            <= T::lit(4.0) * T::epsilon()
    );
    Ok(())
}

proptest! {
    #![proptest_config(crate::common::persisted(ProptestConfig::with_cases(512)))]

    #[test]
    fn initial_conditions_f64(p in params(), (x0, v0) in state()) {
        initial_conditions::<f64>(p, x0, v0)?;
    }

    #[test]
    fn initial_conditions_f32(p in params(), (x0, v0) in state()) {
        initial_conditions::<f32>(p, x0, v0)?;
    }

    #[test]
    fn ode_residual_f64(p in params(), (x0, v0) in state(), tau in tau(),
                        r in prop_oneof![Just(1.0), Just(0.0), log_uniform(1e-2, 1e2)],
                        phi in -3.2..3.2f64) {
        ode::<f64>(p, x0, v0, tau, r, phi)?;
    }

    #[test]
    fn ode_residual_f32(p in params(), (x0, v0) in state(), tau in tau(),
                        r in prop_oneof![Just(1.0), Just(0.0), log_uniform(1e-2, 1e2)],
                        phi in -3.2..3.2f64) {
        ode::<f32>(p, x0, v0, tau, r, phi)?;
    }

    #[test]
    fn continuous_through_critical_damping_f64(p in params(), (x0, v0) in state(),
                                               tau in log_uniform(1e-3, 10.0),
                                               delta in log_uniform(1e-12, 1e-8)) {
        continuity_zeta::<f64>(p, x0, v0, tau, delta)?;
    }

    #[test]
    fn continuous_through_critical_damping_f32(p in params(), (x0, v0) in state(),
                                               tau in log_uniform(1e-3, 10.0),
                                               delta in log_uniform(1e-5, 1e-4)) {
        continuity_zeta::<f32>(p, x0, v0, tau, delta)?;
    }

    #[test]
    fn continuous_through_resonance_f64(p in params(), tau in log_uniform(1e-3, 50.0),
                                        delta in log_uniform(1e-12, 1e-6)) {
        continuity_omega::<f64>(Params { zeta: p.zeta.min(1e-3) * (p.zeta < 1.0) as u8 as f64, ..p }, tau, delta)?;
    }

    #[test]
    fn continuous_through_resonance_f32(p in params(), tau in log_uniform(1e-3, 50.0),
                                        delta in log_uniform(1e-4, 1e-3)) {
        continuity_omega::<f32>(Params { zeta: p.zeta.min(1e-3) * (p.zeta < 1.0) as u8 as f64, ..p }, tau, delta)?;
    }

    #[test]
    fn linearity_f64(p in params(), tau in tau(), r in log_uniform(1e-2, 1e2), phi in -3.2..3.2f64) {
        linearity::<f64>(p, tau, r, phi)?;
    }

    #[test]
    fn linearity_f32(p in params(), tau in tau(), r in log_uniform(1e-2, 1e2), phi in -3.2..3.2f64) {
        linearity::<f32>(p, tau, r, phi)?;
    }

    #[test]
    fn rlc_analogy_f64(p in params(), (x0, v0) in state(), tau in tau(), r in log_uniform(1e-2, 1e2)) {
        analogy::<f64>(p, x0, v0, tau, r)?;
    }

    #[test]
    fn rlc_analogy_f32(p in params(), (x0, v0) in state(), tau in tau(), r in log_uniform(1e-2, 1e2)) {
        analogy::<f32>(p, x0, v0, tau, r)?;
    }
}
