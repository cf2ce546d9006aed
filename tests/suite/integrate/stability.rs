//! The stability checks of the explicit and conditionally stable methods: a run past
//! its method's stable step on any mode (the highest one, a lower lightly damped one, a
//! repeated top frequency, a mode the Lanczos start vector barely sees) is refused with
//! `UnstableStep` before its first step, a stable run is not refused (a critically
//! damped mode at half its limit), and a run that does diverge (through dynamics that
//! declare no modes) is `Diverged` at the exact step, infinite energies included.
#![allow(clippy::type_complexity)]

use crate::common::no_modes::NoModes;
use nalgebra::{DMatrix, DVector};
use vibration::forcing as fc;
use vibration::integrate::{Control, Fixed, GeneralizedAlpha, HhtAlpha, Method, Output};
use vibration::integrate::{
    ExplicitEuler, Forced, Integrator, Newmark, RungeKutta4, SemiImplicitEuler, Simulation,
};
use vibration::prelude::*;

/// A stiff chain: 100 unit masses, 1e6 N/m springs from the ground (fixed–free,
/// ω_max ≈ 2000 rad/s), x₀ = i/n, from rest.
fn stiff_chain() -> MdofSystem {
    let link = ChainLink {
        mass: 1.0,
        stiffness: 1e6,
        damping: 0.0,
    };
    MdofSystem::chain(&[link; 100]).unwrap()
}

/// The exact free response of an undamped system with M = I: `V cos(√Λ t) Vᵀ x₀`.
fn free_identity_mass(
    sys: &MdofSystem,
    x0: &nalgebra::DVector<f64>,
    t: f64,
) -> nalgebra::DVector<f64> {
    let e = sys.stiffness_matrix().symmetric_eigen();
    let c = e.eigenvectors.transpose() * x0;
    let c = nalgebra::DVector::from_fn(c.len(), |i, _| c[i] * (e.eigenvalues[i].sqrt() * t).cos());
    &e.eigenvectors * c
}

/// An explicit run past its stability limit is refused before its first step
/// (`UnstableStep`, naming ω_max, h and the limit): 12 of these 16 runs (four methods at
/// four steps on the stiff chain); every run it accepts stays within 1e-3 of the exact
/// state or keeps its energy bounded.
#[test]
fn explicit_runs_past_their_stability_limit_are_refused() {
    use vibration::integrate::{ExplicitEuler, Integrator, SemiImplicitEuler, VelocityVerlet};
    let sys = stiff_chain();
    let n = 100;
    let x0 = nalgebra::DVector::from_fn(n, |i, _| (i + 1) as f64 / n as f64);
    let zero = fc::Influence::new(vec![0.0; n], Step::constant(0.0).unwrap()).unwrap();
    let exact = free_identity_mass(&sys, &x0, 0.1);
    let e0 = sys.energy(&x0, &nalgebra::DVector::zeros(n));
    let w_max = sys
        .stiffness_matrix()
        .symmetric_eigen()
        .eigenvalues
        .max()
        .sqrt();
    assert!((w_max - 2000.0).abs() < 1.0);
    type D<'a> = Forced<'a, f64, MdofSystem, fc::Influence<f64, Step>>;
    fn run<I: for<'a> Integrator<f64, D<'a>>>(
        sys: &MdofSystem,
        load: &fc::Influence<f64, Step>,
        x0: &nalgebra::DVector<f64>,
        m: &I,
        h: f64,
    ) -> Result<vibration::integrate::Trajectory<f64, nalgebra::DVector<f64>>, VibrationError> {
        Simulation::new(sys, load)
            .initial(x0.clone(), nalgebra::DVector::zeros(x0.len()))
            .span(0.0, 0.1)?
            .run(&Fixed::new(m, h), Output::steps())
    }
    // The undamped limits: explicit Euler never, semi-implicit Euler and Verlet ω h ≤ 2,
    // RK4 ω h ≤ 2√2.
    let limits = [
        ("explicit Euler", 0.0),
        ("semi-implicit Euler", 2.0 / w_max),
        ("velocity Verlet", 2.0 / w_max),
        ("RK4", 8f64.sqrt() / w_max),
    ];
    let mut refused = 0;
    for h in [0.01, 0.002, 0.0011, 0.0005] {
        let results = [
            run(&sys, &zero, &x0, &ExplicitEuler, h),
            run(&sys, &zero, &x0, &SemiImplicitEuler, h),
            run(&sys, &zero, &x0, &VelocityVerlet, h),
            run(&sys, &zero, &x0, &RungeKutta4, h),
        ];
        for (r, (name, limit)) in results.into_iter().zip(limits) {
            match r {
                Err(VibrationError::UnstableStep {
                    method,
                    h: hh,
                    limit: l,
                    omega,
                    ..
                }) => {
                    assert_eq!((method, hh), (name, h));
                    assert!(h > limit, "{name} refused h = {h} below its limit {limit}");
                    // The estimate of ω_max is from above, within 1e-4 here.
                    assert!(
                        omega >= w_max * (1.0 - 1e-12) && omega < w_max * 1.0001,
                        "{omega} vs {w_max}"
                    );
                    assert!(
                        l <= limit * (1.0 + 1e-12) && l >= limit * 0.9999,
                        "{l} vs {limit}"
                    );
                    refused += 1;
                }
                Err(e) => panic!("{name} at h = {h}: {e}"),
                Ok(run) => {
                    assert!(h <= limit, "{name} ran at h = {h} past its limit {limit}");
                    let x = run.last().unwrap().x;
                    let err = (&x - &exact).norm() / exact.norm();
                    let emax = run.energies().iter().fold(0.0_f64, |m, &e| m.max(e));
                    assert!(
                        err < 1e-3 || emax < 2.0 * e0,
                        "{name} at h = {h}: error {err}, energy {emax} vs {e0}"
                    );
                }
            }
        }
    }
    assert_eq!(refused, 4 + 3 + 3 + 2);
}

/// The limits themselves, one DOF: exact values of ω and c from the system.
#[test]
fn stability_limits_on_one_dof() {
    use vibration::integrate::{ExplicitEuler, SemiImplicitEuler};
    let f = Step::constant(1.0).unwrap();
    // ω = 10, c/m = 0.4 (ζ = 0.02): explicit Euler h ≤ c/ω² = 0.004.
    let s = MassSpringDamper::new(2.0, 0.8, 200.0).unwrap();
    let mut sim = Simulation::new(&s, &f).span(0.0, 1.0).unwrap();
    assert!(
        sim.run(&ExplicitEuler.with_step(0.0039), Output::steps())
            .is_ok()
    );
    match sim.run(&ExplicitEuler.with_step(0.0041), Output::steps()) {
        Err(VibrationError::UnstableStep {
            limit,
            omega,
            damping_rate,
            ..
        }) => {
            assert!((limit - 0.004).abs() < 1e-15 && (omega - 10.0).abs() < 1e-13);
            assert!((damping_rate - 0.4).abs() < 1e-15);
        }
        r => panic!("{r:?}"),
    }
    // Semi-implicit Euler: h ≤ 4/(c + √(c² + 4ω²)).
    let lim = 4.0 / (0.4 + (0.16_f64 + 400.0).sqrt());
    assert!(
        sim.run(&SemiImplicitEuler.with_step(lim * 0.999), Output::steps())
            .is_ok()
    );
    assert!(matches!(
        sim.run(&SemiImplicitEuler.with_step(lim * 1.001), Output::steps()),
        Err(VibrationError::UnstableStep { .. })
    ));
    // A heavily overdamped one (c/m = 1e4, ω = 1): RK4 is limited by the damping rate,
    // h ≤ 2.785/1e4.
    let od = MassSpringDamper::new(1.0, 1e4, 1.0).unwrap();
    let mut sim = Simulation::new(&od, &f).span(0.0, 0.01).unwrap();
    assert!(
        sim.run(&RungeKutta4.with_step(2.7e-4), Output::steps())
            .is_ok()
    );
    assert!(matches!(
        sim.run(&RungeKutta4.with_step(2.9e-4), Output::steps()),
        Err(VibrationError::UnstableStep { .. })
    ));
    // Central difference (Newmark β = 0, γ = ½): ω h ≤ 2 whatever the damping.
    let cd = vibration::integrate::Newmark::central_difference();
    let mut sim = Simulation::new(&s, &f).span(0.0, 1.0).unwrap();
    assert!(sim.run(&Fixed::new(cd, 0.199), Output::steps()).is_ok());
    assert!(matches!(
        sim.run(&Fixed::new(cd, 0.201), Output::steps()),
        Err(VibrationError::UnstableStep { .. })
    ));
    // Unconditionally stable methods are never refused.
    assert!(
        sim.run(
            &Fixed::new(vibration::integrate::Newmark::average_acceleration(), 10.0),
            Output::steps()
        )
        .is_ok()
    );
    // In f32 too.
    let s32 = vibration::MassSpringDamper::<f32>::new(1.0, 0.0, 100.0).unwrap();
    let f32s = fc::Step::constant(1.0_f32).unwrap();
    let mut sim = Simulation::new(&s32, &f32s).span(0.0, 1.0).unwrap();
    assert!(
        sim.run(&RungeKutta4.with_step(0.28), Output::steps())
            .is_ok()
    );
    assert!(matches!(
        sim.run(&RungeKutta4.with_step(0.29), Output::steps()),
        Err(VibrationError::UnstableStep { .. })
    ));
    let _ = <RungeKutta4 as vibration::integrate::Scheme<f64>>::stable_step;
}

/// A run whose energy overflows while the state stays finite is `Diverged`, not `Ok`
/// with ∞ in its energies: semi-implicit Euler and Verlet on the stiff chain to t₁ = 1
/// past their limits, stepped through dynamics that declare no modes (so no stability
/// check refuses them); and an initial state whose energy overflows is `Overflow`.
#[test]
fn infinite_energies_are_divergence() {
    use vibration::integrate::{SemiImplicitEuler, VelocityVerlet};
    let sys = stiff_chain();
    let n = 100;
    let x0 = nalgebra::DVector::from_fn(n, |i, _| (i + 1) as f64 / n as f64);
    let zero = fc::Influence::new(vec![0.0; n], Step::constant(0.0).unwrap()).unwrap();
    let sim = || {
        Simulation::from_dynamics(NoModes(Forced::new(&sys, &zero).unwrap()))
            .initial(x0.clone(), nalgebra::DVector::zeros(n))
            .span(0.0, 1.0)
            .unwrap()
    };
    for h in [0.0011, 0.002] {
        for r in [
            sim().run(&SemiImplicitEuler.with_step(h), Output::steps()),
            sim().run(&VelocityVerlet.with_step(h), Output::steps()),
        ] {
            match r {
                Err(VibrationError::Diverged { steps, .. }) => assert!(steps > 0),
                Err(e) => panic!("h = {h}: {e}"),
                Ok(run) => panic!(
                    "h = {h}: Ok, last energy {:e}",
                    run.energies()[run.len() - 1]
                ),
            }
        }
    }
    // An initial state whose energy is not representable: ½ k x² = ½ 1e300 · 1e20.
    let big = MassSpringDamper::new(1e300, 0.0, 1e300).unwrap();
    let f = Step::constant(0.0).unwrap();
    let r = Simulation::new(&big, &f)
        .initial(1e10, 0.0)
        .span(0.0, 1.0)
        .unwrap()
        .run(&RungeKutta4.with_step(0.01), Output::steps());
    assert_eq!(
        r.unwrap_err(),
        VibrationError::Overflow { quantity: "energy" }
    );
}

/// The α-methods hand out the true acceleration `(f − c v − k x)/m`, which their state
/// does not carry on, so it can overflow for a few steps alone: a mass of 1e-300 under a
/// 1e9 N half-sine pulse over steps 40–50 (x ≈ f/k, quasi-static, and |k x|/m past the
/// largest f64 while |x| > 1.8e8). The run is a divergence at the first such step, not a
/// trajectory with ∞ in it, and no observer sees that state.
#[test]
fn alpha_methods_true_acceleration_overflow_is_divergence() {
    let s = MassSpringDamper::new(1e-300, 0.0, 1.0).unwrap();
    let pulse = fc::HalfSinePulse::new(1e9, 0.040, 0.010).unwrap();
    for method in [
        Method::from(HhtAlpha::new(-0.1).unwrap().with_step(1e-3)),
        Method::from(GeneralizedAlpha::new(0.8).unwrap().with_step(1e-3)),
    ] {
        let sim = || Simulation::new(&s, &pulse).span(0.0, 0.1).unwrap();
        let mut seen_infinite = false;
        let observed = sim().run(
            &method,
            Output::observe(&mut |st| {
                seen_infinite |= !st.a.is_finite();
                Control::Continue
            }),
        );
        assert!(!seen_infinite);
        for r in [observed, sim().run(&method, Output::steps())] {
            match r {
                // sin(π (t − 0.04)/0.01) = 0.18 at t = 0.0406: the first step past 1.8e8 N.
                Err(VibrationError::Diverged { steps, t }) => {
                    assert_eq!(steps, 41, "{}", method.name());
                    assert!((t - 0.041).abs() < 1e-12);
                }
                r => panic!("{}: {r:?}", method.name()),
            }
        }
    }
}

/// A state located at an event is made from the dense output with the acceleration of
/// its `(t, x, v)`, which can overflow where the steps' own states do not: a mass of
/// 5.6e-309 on a unit spring, held at x = 3e38 by a 3e38 N load, where one rounding of x
/// is an acceleration past the largest f64. The run is an `Overflow`, not an event state
/// with −∞ in it.
#[test]
fn an_event_state_that_overflows_is_an_error() {
    use vibration::integrate::{Direction, Event};
    let s = MassSpringDamper::new(5.562684646268003e-309, 0.0, 1.0).unwrap();
    let f = Harmonic::new(3e38, 1.0, 0.0).unwrap();
    let ev = [
        Event::peak(0).terminal(),
        Event::zero_crossing(0, Direction::Either),
    ];
    let r = Simulation::new(&s, &f)
        .initial(3e38, 1.0)
        .span(-7.378558071965504e-302, 0.0)
        .unwrap()
        .max_steps(300)
        .run(
            &vibration::integrate::Esdirk43::new(1e-4, 1e-6).unwrap(),
            Output::steps().with_events(&ev),
        );
    match r {
        Err(VibrationError::Overflow { .. }) => {}
        r => panic!("{r:?}"),
    }
}

/// The driver checks finiteness in batches of 128 steps and then finds the first
/// non-finite step by stepping again from the last checked state: the error names exactly
/// the step a hand-driven loop sees diverge, here explicit Euler at ω h = 10 (growth ≈ 10
/// a step), at a step inside a batch. With the system's modes declared, the same run is
/// refused up front (`UnstableStep`).
#[test]
fn divergence_is_reported_at_the_exact_step() {
    use vibration::integrate::{Dynamics, ExplicitEuler, Forced, Integrator, State};
    let s = MassSpringDamper::new(1.0, 0.0, 1e6).unwrap();
    let f = Step::constant(0.0).unwrap();
    let h = 0.01;
    let mut d = Forced::new(&s, &f).unwrap();
    let mut ws = ExplicitEuler.workspace(&d, h).unwrap();
    let mut st = State {
        t: 0.0,
        x: 1.0,
        v: 0.0,
        a: 0.0,
    };
    d.acceleration(0.0, &st.x, &st.v, &mut st.a);
    let mut first = None;
    for k in 0..10_000 {
        let t1 = (k + 1) as f64 * h;
        ExplicitEuler.advance(&mut d, &mut ws, &mut st, h, t1);
        if !(st.x.is_finite() && st.v.is_finite() && st.a.is_finite()) {
            first = Some((k + 1, t1));
            break;
        }
    }
    let (steps, t) = first.unwrap();
    assert!(
        steps % 128 != 0,
        "the case should fall inside a batch: {steps}"
    );
    // The run refuses this step outright (explicit Euler is unstable on an undamped
    // mode at any h); through dynamics that declare no modes (as a nonlinear model's)
    // it is stepped, and its divergence found at the exact step.
    let sim = |d| {
        Simulation::from_dynamics(d)
            .initial(1.0, 0.0)
            .span(0.0, 100.0)
            .unwrap()
    };
    let err = sim(NoModes(Forced::new(&s, &f).unwrap()))
        .run(&ExplicitEuler.with_step(h), Output::steps())
        .unwrap_err();
    assert_eq!(err, VibrationError::Diverged { t, steps });
    let err = Simulation::new(&s, &f)
        .span(0.0, 100.0)
        .unwrap()
        .run(&ExplicitEuler.with_step(h), Output::steps());
    assert!(matches!(err, Err(VibrationError::UnstableStep { .. })));
}

type Zero = fc::Influence<f64, Step>;

pub(crate) fn diag_system(k: &[f64], c: &[f64]) -> MdofSystem {
    let n = k.len();
    MdofSystem::new(
        DMatrix::identity(n, n),
        DMatrix::from_diagonal(&DVector::from_column_slice(c)),
        DMatrix::from_diagonal(&DVector::from_column_slice(k)),
    )
    .unwrap()
}

fn zero(n: usize) -> Zero {
    fc::Influence::new(vec![0.0; n], Step::constant(0.0).unwrap()).unwrap()
}

/// A free, damped (or undamped) linear system cannot grow: every accepted run must keep
/// |x| bounded by its initial amplitude (times a margin for the transient exchange
/// between x and v). Returns the growth factor of an accepted run, or `None` if refused.
fn growth<I>(sys: &MdofSystem, method: &I, h: f64, t1: f64) -> Option<f64>
where
    I: for<'a> Integrator<f64, vibration::integrate::Forced<'a, f64, MdofSystem, Zero>>,
{
    let n = sys.dof();
    let f = zero(n);
    let x0 = DVector::from_element(n, 1.0);
    let r = Simulation::new(sys, &f)
        .initial(x0, DVector::zeros(n))
        .span(0.0, t1)
        .unwrap()
        .run(&Fixed::new(method, h), Output::steps());
    match r {
        Err(VibrationError::UnstableStep { .. }) => None,
        // Ran into overflow: accepted, and blown up.
        Err(VibrationError::Diverged { .. }) => Some(f64::INFINITY),
        Err(e) => panic!("{e}"),
        Ok(run) => Some(
            run.displacements()
                .iter()
                .map(|x| x.amax())
                .fold(0.0_f64, f64::max),
        ),
    }
}

/// Explicit Euler's limit `c/ω²` holds on every mode, not only the highest one (and
/// the fastest damping rate at ω = 0). A lower mode with less damping has a smaller limit:
/// here mode 1 (ω = 1, undamped) is unstable at every h, while the top mode (ω = 10,
/// c = 10) allows h ≤ 0.1; at h = 0.05 the run is refused (or does not grow), where an
/// accepted run would grow |x| e^10-fold over 400 s.
#[test]
fn explicit_euler_lower_lightly_damped_mode_is_checked() {
    let sys = diag_system(&[1.0, 100.0], &[0.0, 10.0]);
    let g = growth(&sys, &ExplicitEuler, 0.05, 400.0);
    assert!(g.is_none_or(|g| g < 2.0), "accepted, |x| grew to {g:?}");
}

/// Semi-implicit Euler's limit `4/(c + √(c² + 4ω²))` decreases in both ω and c, so it
/// is checked on every mode, not on the two corners: mode (ω = 9, c = 10) has limit 0.1308
/// while (ω_max = 10, c = 0) and (0, c_max = 10) give 0.2. At h = 0.15 (spectral radius
/// 1.63 on mode 2) the run is refused or does not grow.
#[test]
fn semi_implicit_euler_checks_every_mode_not_two_corners() {
    let sys = diag_system(&[100.0, 81.0], &[0.0, 10.0]);
    let g = growth(&sys, &SemiImplicitEuler, 0.15, 30.0);
    assert!(g.is_none_or(|g| g < 2.0), "accepted, |x| grew to {g:?}");
}

/// RK4's stable radius depends on the direction of hλ (2.62 to 2.96): the top mode
/// (ω = 10, ζ = 0.157) allows ω h < 2.958, an undamped mode at ω = 9.8 only
/// ω h < 2.8284. At h = 0.292 (past the lower mode's limit) the run is refused or does
/// not grow.
#[test]
fn rk4_checks_a_slightly_lower_undamped_mode() {
    let c_top = 2.0 * 0.157 * 10.0;
    let sys = diag_system(&[100.0, 9.8 * 9.8], &[c_top, 0.0]);
    let g = growth(&sys, &RungeKutta4, 0.292, 400.0);
    assert!(g.is_none_or(|g| g < 2.0), "accepted, |x| grew to {g:?}");
}

/// Newmark with γ > ½, β < γ/2: Hughes' Ω_crit grows with ζ, so a heavily damped top
/// mode allows a larger step than an undamped mode just below it. β = 0, γ = 0.6: top
/// (ω = 10, c = 20) limit 0.2189, mode (ω = 9.5, c = 0) limit 0.1922; at h = 0.2
/// (spectral radius 1.56 on the lower mode) the run is refused or does not grow.
#[test]
fn newmark_conditional_checks_lower_undamped_mode() {
    let sys = diag_system(&[100.0, 9.5 * 9.5], &[20.0, 0.0]);
    let nm = Newmark::new(0.0, 0.6).unwrap();
    let g = growth(&sys, &nm, 0.2, 40.0);
    assert!(g.is_none_or(|g| g < 2.0), "accepted, |x| grew to {g:?}");
}

/// Newmark with γ < ½ is unstable at every step size on an undamped mode (spectral
/// radius 1 + O((½ − γ) ω²h²)): it is not taken as unconditionally stable, so the run is
/// refused or does not grow.
#[test]
fn newmark_gamma_below_half_is_not_unconditionally_stable() {
    let s = MassSpringDamper::new(1.0, 0.0, 1.0).unwrap();
    let f = Step::constant(0.0).unwrap();
    let nm = Newmark::new(0.25, 0.4).unwrap();
    let r = Simulation::new(&s, &f)
        .initial(1.0, 0.0)
        .span(0.0, 2000.0)
        .unwrap()
        .run(&Fixed::new(nm, 0.5), Output::steps());
    match r {
        Err(VibrationError::UnstableStep { .. }) => {}
        Err(e) => panic!("accepted, then {e}"),
        Ok(run) => {
            let g = run
                .displacements()
                .iter()
                .fold(0.0_f64, |m, x| m.max(x.abs()));
            assert!(g < 2.0, "accepted, |x| grew to {g}");
        }
    }
}

/// The estimate of ω_max is from above even for a top mode nearly orthogonal to the
/// Lanczos start vector (a fixed pseudo-random vector): here the top mode sits on the DOF
/// where the start vector's entry is smallest (9.6e-5), with the rest of the spectrum
/// uniform on [0, 1] below it and n = 136, where a Lanczos iteration that stops at its
/// convergence test settles on the second eigenvalue (ω² ≈ 0.9926 against 1.001). The
/// estimate is at least the true ω_max, and RK4 0.2 % past its true limit 2√2/ω_max
/// (|R| = 1.014 a step on the top mode) is refused or does not grow.
#[test]
fn the_highest_mode_estimate_is_not_below_the_highest_mode() {
    use vibration::integrate::{Dynamics, Forced};
    let n = 136;
    // The driver's start vector (stability.rs, `top`).
    let mut seed: u64 = 0x9E37_79B9_7F4A_7C15;
    let start: Vec<f64> = (0..n)
        .map(|_| {
            seed = seed
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        })
        .collect();
    let j = (0..n)
        .min_by(|&a, &b| start[a].abs().total_cmp(&start[b].abs()))
        .unwrap();
    let mut k: Vec<f64> = (0..n).map(|i| i as f64 / (n - 1) as f64).collect();
    k.swap(j, n - 1);
    k[j] = 1.001; // the top mode, on DOF j
    let sys = diag_system(&k, &vec![0.0; n]);
    let f = zero(n);
    let b = Forced::new(&sys, &f).unwrap().mode_bound().unwrap();
    let w_max = 1.001_f64.sqrt();
    // The RK4 step past the true limit by 0.2 %, inside the estimated one.
    let h = 8f64.sqrt() / w_max * (1.0 + 2e-3);
    let z = vibration::num_complex::Complex::new(0.0, w_max * h);
    let r = 1.0 + z + z * z / 2.0 + z * z * z / 6.0 + z * z * z * z / 24.0;
    assert!(r.norm() > 1.01);
    let g = growth(&sys, &RungeKutta4, h, 1000.0 * h);
    assert!(
        b.omega >= w_max && g.is_none_or(|g| g < 2.0),
        "estimated ω_max = {} < true {w_max}; RK4 at h = {h} (|R| = {}) accepted, |x| grew to {g:?}",
        b.omega,
        r.norm(),
    );
}

/// The check on the fastest damping rate uses the real eigenvalues of a mode,
/// `(−c ± √(c² − 4ω²))/2` (at most `c` in size, `c/2` at critical damping), not `c_max`
/// itself. A critically damped SDOF (m = 1, c = 2, k = 1: λ = −1, twice) is stable for
/// explicit Euler up to h = 2 and RK4 up to h = 2.785: explicit Euler at h = 1.5 and RK4
/// at h = 2.5 run, and settle on the static deflection.
#[test]
fn a_critically_damped_mode_is_not_refused_at_half_its_limit() {
    let s = MassSpringDamper::new(1.0, 2.0, 1.0).unwrap();
    let f = Step::constant(1.0).unwrap();
    let mut sim = Simulation::new(&s, &f)
        .initial(1.0, 0.0)
        .span(0.0, 150.0)
        .unwrap();
    let ee = sim.run(&ExplicitEuler.with_step(1.5), Output::steps());
    let rk = sim.run(&RungeKutta4.with_step(2.5), Output::steps());
    for (name, r) in [("explicit Euler at h = 1.5", ee), ("RK4 at h = 2.5", rk)] {
        match r {
            Ok(run) => {
                // Stable: settles on the static deflection 1.
                assert!(
                    (run.last().unwrap().x - 1.0).abs() < 1e-6,
                    "{name}: {}",
                    run.last().unwrap().x
                );
            }
            Err(e) => panic!("{name} refused: {e}"),
        }
    }
}

/// A repeated highest frequency (two identical storeys, towers, blades) with different
/// damping is checked with the least damped of its modes (which limits explicit Euler,
/// `c/ω²`), not with the average rate of a Ritz vector that mixes them. Here ω = 10
/// twice, c = 1 and 0.01: limit 1e-4; at h = 1e-3 (|1 + hλ|² = 1 + 9e-5 a step on the
/// lightly damped copy) the run is refused or does not grow.
#[test]
fn a_repeated_top_frequency_is_checked_with_its_least_damped_mode() {
    let sys = diag_system(&[100.0, 100.0], &[1.0, 0.01]);
    let g = growth(&sys, &ExplicitEuler, 1e-3, 200.0);
    assert!(g.is_none_or(|g| g < 2.0), "accepted, |x| grew to {g:?}");
}

/// Beyond 200 degrees of freedom the highest frequency comes from the three-term
/// Lanczos iteration capped by Gershgorin's bound (diagonal `M`): on a 1000-mass
/// fixed–free chain (ω_max = 2√(k/m) sin((2n − 1)π/(2(2n + 1))), the top of a cluster of
/// close frequencies) the estimate is at least the true ω_max and within 1e-4 of it, so
/// RK4 0.1 % past its true limit 2√2/ω_max is refused and 0.1 % inside it runs.
#[test]
fn a_large_chain_is_checked_against_its_true_highest_frequency() {
    use vibration::integrate::Dynamics;
    let n = 1000;
    let link = ChainLink {
        mass: 2.0,
        stiffness: 5e3,
        damping: 0.0,
    };
    let sys = MdofSystem::chain(&vec![link; n]).unwrap();
    let f = zero(n);
    let w_max = 2.0
        * (link.stiffness / link.mass).sqrt()
        * ((2 * n - 1) as f64 * std::f64::consts::PI / (2 * (2 * n + 1)) as f64).sin();
    let b = Forced::new(&sys, &f).unwrap().mode_bound().unwrap();
    assert!(
        b.omega >= w_max && b.omega <= w_max * (1.0 + 1e-4),
        "estimate {} vs ω_max {w_max}",
        b.omega
    );
    // RK4's undamped limit: |R(iy)| = 1 at y = 2√2.
    let limit = 8f64.sqrt() / w_max;
    let run = |h: f64| {
        Simulation::new(&sys, &f)
            .span(0.0, 20.0 * h)
            .unwrap()
            .run(&RungeKutta4.with_step(h), Output::end())
    };
    assert!(matches!(
        run(limit * 1.001),
        Err(VibrationError::UnstableStep { .. })
    ));
    assert!(run(limit * 0.999).is_ok());
}
