//! Every fixed-step method against the closed forms: error at the end below a stated
//! bound, and the observed order of convergence (halving h divides the error by about
//! 2^p, within 10 %) equal to the declared order, with damping AND time-dependent
//! forcing present; energy behaviour of the symplectic methods over 10⁶ steps; static
//! and run-time dispatch identical; f32.

use vibration::forcing::{Harmonic, HarmonicRoad, RoadInput};
use vibration::integrate::{
    Control, Dynamics, ExplicitEuler, Forced, GeneralizedAlpha, HhtAlpha, Integrator, Method,
    Newmark, RungeKutta4, SemiImplicitEuler, Simulation, VelocityVerlet,
};
use vibration::integrate::{Fixed, Output};
use vibration::{
    ClosedForm, MassSpringDamper, QuarterCar, QuarterCarParameters, SecondOrderSystem,
    VibrationError,
};

type D<'a> = Forced<'a, f64, MassSpringDamper<f64>, Harmonic<f64>>;

/// The benchmark problem (damped), or its undamped twin: x0 = 0.1, v0 = 0,
/// F = 2 cos 4.5t, to t = 10.
fn problem(c: f64) -> (MassSpringDamper<f64>, Harmonic<f64>) {
    (
        MassSpringDamper::new(1.0, c, 25.0).unwrap(),
        Harmonic::cosine(2.0, 4.5).unwrap(),
    )
}

const T_END: f64 = 10.0;

/// Error at T_END: |x − x*| + |v − v*|/ω₀ (m).
fn end_error<I: for<'a> Integrator<f64, D<'a>>>(method: &I, c: f64, h: f64) -> f64 {
    let (s, f) = problem(c);
    let exact = s.harmonic_response(f, 0.1, 0.0).unwrap().at(T_END).unwrap();
    let end_run = Simulation::new(&s, &f)
        .initial(0.1, 0.0)
        .span(0.0, T_END)
        .unwrap()
        .run(
            &Fixed::new(method, h),
            Output::observe(&mut |_| Control::Continue),
        )
        .unwrap();
    let (end, _) = (end_run.last().unwrap(), end_run.stats());
    (end.x - exact.x).abs() + (end.v - exact.v).abs() / 5.0
}

/// Observed order from the errors at h, h/2, h/4 (the finer pair), checked within
/// 10 % of `declared`, and the finest error checked against `bound`.
fn check_order<I: for<'a> Integrator<f64, D<'a>>>(method: &I, c: f64, h: f64, bound: f64) -> f64 {
    let declared = vibration::integrate::Scheme::<f64>::info(method).order as f64;
    let e: Vec<f64> = (0..3)
        .map(|k| end_error(method, c, h / f64::powi(2.0, k)))
        .collect();
    let p = (e[1] / e[2]).log2();
    let name = vibration::integrate::Scheme::<f64>::info(method).name;
    assert!(
        (p - declared).abs() <= 0.1 * declared,
        "{name} (c = {c}): observed order {p:.3}, declared {declared}; errors {e:?}"
    );
    assert!(
        e[2] < bound,
        "{name} (c = {c}): error {:e} above the bound {bound:e}",
        e[2]
    );
    p
}

#[test]
fn observed_order_with_damping_and_forcing() {
    // Bounds: the observed finest errors (at h/4) with about 2× headroom.
    check_order(&ExplicitEuler, 0.4, 2e-4, 1.6e-3); // observed 8.0e-4
    check_order(&SemiImplicitEuler, 0.4, 2e-3, 1.3e-3); // 6.2e-4
    check_order(&RungeKutta4, 0.4, 1e-2, 3e-9); // 1.4e-9
    // Undamped, still forced.
    check_order(&SemiImplicitEuler, 0.0, 2e-3, 4e-4); // 1.9e-4
    check_order(&VelocityVerlet, 0.0, 1e-2, 3e-4); // 1.5e-4
    check_order(&RungeKutta4, 0.0, 1e-2, 1e-8); // 4.5e-9
    // Explicit Euler on the undamped oscillator grows at every step size (by
    // e^{ω²h t/2}): the driver refuses it.
    let (s, f) = problem(0.0);
    let r = Simulation::new(&s, &f)
        .span(0.0, T_END)
        .unwrap()
        .run(&ExplicitEuler.with_step(2e-5), Output::steps());
    assert!(
        matches!(r, Err(VibrationError::UnstableStep { limit: 0.0, .. })),
        "{r:?}"
    );
}

#[test]
fn observed_order_newmark_family() {
    let avg = Newmark::average_acceleration();
    let lin = Newmark::linear_acceleration();
    let cd = Newmark::central_difference();
    let first = Newmark::new(0.3, 0.6).unwrap();
    let hht = HhtAlpha::new(-0.1).unwrap();
    let hht_max = HhtAlpha::new(-1.0 / 3.0).unwrap();
    let ga = GeneralizedAlpha::new(0.8).unwrap();
    let ga0 = GeneralizedAlpha::new(0.0).unwrap();
    // (method, h, bound damped, bound undamped): bounds are the observed finest errors
    // (at h/4) with about 2× headroom.
    type Check<'a> = &'a dyn Fn(f64, f64, f64) -> f64;
    let cases: [(Check, f64, f64, f64); 8] = [
        (&|c, h, b| check_order(&avg, c, h, b), 4e-3, 2.6e-5, 9e-5), // observed 1.3e-5, 4.5e-5
        (&|c, h, b| check_order(&lin, c, h, b), 4e-3, 1.3e-5, 4.5e-5), // 6.3e-6, 2.2e-5
        (&|c, h, b| check_order(&cd, c, h, b), 4e-3, 1.4e-5, 4.8e-5), // 7.0e-6, 2.4e-5
        (
            &|c, h, b| check_order(&first, c, h, b),
            4e-4,
            3.1e-4,
            1.1e-3,
        ), // 1.5e-4, 5.5e-4
        (&|c, h, b| check_order(&hht, c, h, b), 4e-3, 3.2e-5, 1.1e-4), // 1.6e-5, 5.7e-5
        (
            &|c, h, b| check_order(&hht_max, c, h, b),
            4e-3,
            3.9e-5,
            1.4e-4,
        ), // 1.9e-5, 6.8e-5
        (&|c, h, b| check_order(&ga, c, h, b), 4e-3, 2.7e-5, 9.5e-5), // 1.4e-5, 4.8e-5
        (&|c, h, b| check_order(&ga0, c, h, b), 4e-3, 1.4e-4, 5e-4), // 7.1e-5, 2.5e-4
    ];
    for (check, h, damped, undamped) in cases {
        check(0.4, h, damped);
        check(0.0, h, undamped);
    }
}

#[test]
fn verlet_refuses_damping_instead_of_losing_order() {
    let (s, f) = problem(0.4);
    let err = Simulation::new(&s, &f)
        .span(0.0, 1.0)
        .unwrap()
        .run(&VelocityVerlet.with_step(0.01), Output::steps())
        .unwrap_err();
    assert_eq!(
        err,
        VibrationError::DampingNotSupported {
            method: "velocity Verlet"
        }
    );
    let err = Simulation::new(&s, &f)
        .span(0.0, 1.0)
        .unwrap()
        .run(
            &Method::from(VelocityVerlet.with_step(0.01)),
            Output::steps(),
        )
        .unwrap_err();
    assert_eq!(
        err,
        VibrationError::DampingNotSupported {
            method: "velocity Verlet"
        }
    );
}

#[test]
fn static_and_dynamic_dispatch_are_identical() {
    let (s, f) = problem(0.4);
    let mut sim = Simulation::new(&s, &f)
        .initial(0.1, 0.0)
        .span(0.0, 3.0)
        .unwrap();
    let (u, g) = problem(0.0);
    let mut und = Simulation::new(&u, &g)
        .initial(0.1, 0.0)
        .span(0.0, 3.0)
        .unwrap();
    let pairs = [
        (
            sim.run(&ExplicitEuler.with_step(1e-3), Output::steps())
                .unwrap(),
            sim.run(
                &Method::from(ExplicitEuler.with_step(1e-3)),
                Output::steps(),
            )
            .unwrap(),
        ),
        (
            sim.run(&SemiImplicitEuler.with_step(1e-3), Output::steps())
                .unwrap(),
            sim.run(
                &Method::from(SemiImplicitEuler.with_step(1e-3)),
                Output::steps(),
            )
            .unwrap(),
        ),
        (
            sim.run(&RungeKutta4.with_step(1e-3), Output::steps())
                .unwrap(),
            sim.run(&Method::from(RungeKutta4.with_step(1e-3)), Output::steps())
                .unwrap(),
        ),
        (
            und.run(&VelocityVerlet.with_step(1e-3), Output::steps())
                .unwrap(),
            und.run(
                &Method::from(VelocityVerlet.with_step(1e-3)),
                Output::steps(),
            )
            .unwrap(),
        ),
    ];
    for (a, b) in pairs {
        assert_eq!(a, b);
    }
    let nm = Newmark::new(0.3, 0.6).unwrap();
    assert_eq!(
        sim.run(&Fixed::new(nm, 1e-3), Output::steps()).unwrap(),
        sim.run(&Method::from(nm.with_step(1e-3)), Output::steps())
            .unwrap()
    );
    let hht = HhtAlpha::new(-0.2).unwrap();
    assert_eq!(
        sim.run(&hht.with_step(1e-3), Output::steps()).unwrap(),
        sim.run(&Method::from(hht.with_step(1e-3)), Output::steps())
            .unwrap()
    );
    let ga = GeneralizedAlpha::new(0.5).unwrap();
    assert_eq!(
        sim.run(&ga.with_step(1e-3), Output::steps()).unwrap(),
        sim.run(&Method::from(ga.with_step(1e-3)), Output::steps())
            .unwrap()
    );
}

/// Max relative energy error over the first and the last 10⁵ of 10⁶ steps.
fn energy_band<I: for<'a> Integrator<f64, D<'a>>>(method: &I, h: f64) -> (f64, f64) {
    let s = MassSpringDamper::new(1.0, 0.0, 1.0).unwrap();
    let f = Harmonic::cosine(0.0, 0.0).unwrap();
    let e0 = 0.5;
    let (mut early, mut late, mut k) = (0.0_f64, 0.0_f64, 0usize);
    let n = 1_000_000;
    let stats_run = Simulation::new(&s, &f)
        .initial(1.0, 0.0)
        .span(0.0, h * n as f64)
        .unwrap()
        .run(
            &Fixed::new(method, h),
            Output::observe(&mut |st| {
                let de = ((0.5 * st.v * st.v + 0.5 * st.x * st.x) - e0).abs() / e0;
                if k < 100_000 {
                    early = early.max(de);
                } else if k >= n - 100_000 {
                    late = late.max(de);
                }
                k += 1;
                Control::Continue
            }),
        )
        .unwrap();
    let (_, stats) = (stats_run.last().unwrap(), stats_run.stats());
    assert_eq!(stats.steps, n);
    (early, late)
}

#[test]
fn symplectic_energy_bounded_over_a_million_steps() {
    let h = 0.05; // ω h = 0.05; 10⁶ steps ≈ 8000 periods
    let (early, late) = energy_band(&SemiImplicitEuler, h);
    assert!(
        late < 0.03 && late < 1.05 * early,
        "semi-implicit Euler: {early:e} → {late:e}"
    );
    let (early, late) = energy_band(&VelocityVerlet, h);
    assert!(
        late < 1e-3 && late < 1.05 * early,
        "velocity Verlet: {early:e} → {late:e}"
    );
    // RK4 is not symplectic: its energy drifts (decays) steadily.
    let (early, late) = energy_band(&RungeKutta4, h);
    assert!(
        late > 5.0 * early,
        "RK4 was expected to drift: {early:e} → {late:e}"
    );
}

#[test]
fn quarter_car_steady_state_equals_road_response() {
    let car = QuarterCar::new(QuarterCarParameters {
        sprung_mass: 300.0,
        unsprung_mass: 40.0,
        suspension_stiffness: 2e4,
        suspension_damping: 1.5e3,
        tyre_stiffness: 2e5,
        tyre_damping: 20.0,
    })
    .unwrap();
    let (z, w) = (0.01_f64, 12.0_f64);
    let road = RoadInput::new(&car, HarmonicRoad::new(z, w, 0.0).unwrap());
    let r = car.road_response(w).unwrap();
    // 12 s: the slowest mode (body, σ ≈ 2.4/s) has decayed by e^{−29}.
    let t1 = 12.0;
    let run = Simulation::new(&car, &road)
        .span(0.0, t1)
        .unwrap()
        .run(&RungeKutta4.with_step(5e-4), Output::at(&[t1 - 0.1, t1]))
        .unwrap();
    for (i, &t) in run.times().iter().enumerate() {
        let e = num_complex::Complex::from_polar(z, w * t);
        let (body, wheel) = ((r.body * e).re, (r.wheel * e).re);
        let (vb, vw) = (
            (r.body * e * num_complex::Complex::new(0.0, w)).re,
            (r.wheel * e * num_complex::Complex::new(0.0, w)).re,
        );
        let x = run.displacements()[i];
        let v = run.velocities()[i];
        // RK4 at h = 5e-4 (wheel hop ω₂ h ≈ 0.037) over 12 s: at h = 1e-3 the observed
        // errors were 1.3e-9 (x) and 1.6e-8 (v) of the amplitude, so about 16× less
        // here; the bound 1e-8 leaves headroom for the velocity.
        assert!(
            (x[0] - body).abs() < 1e-8 * z && (x[1] - wheel).abs() < 1e-8 * z,
            "t = {t}: {x:?} vs {body}, {wheel}"
        );
        assert!((v[0] - vb).abs() < 1e-8 * z * w && (v[1] - vw).abs() < 1e-8 * z * w);
    }
}

#[test]
fn f32_runs_at_f32_accuracy() {
    let s = MassSpringDamper::<f32>::new(1.0, 0.4, 25.0).unwrap();
    let f = Harmonic::cosine(2.0_f32, 4.5).unwrap();
    let exact = s.harmonic_response(f, 0.1, 0.0).unwrap().at(5.0).unwrap();
    let mut sim = Simulation::new(&s, &f)
        .initial(0.1, 0.0)
        .span(0.0, 5.0)
        .unwrap();
    for (m, tol) in [
        (Method::from(RungeKutta4.with_step(1e-2)), 1e-5),
        (Method::from(SemiImplicitEuler.with_step(1e-2)), 5e-3),
    ] {
        let run = sim.run(&m, Output::steps()).unwrap();
        assert!(
            (run.last().unwrap().x - exact.x).abs() < tol,
            "{m:?}: {} vs {}",
            run.last().unwrap().x,
            exact.x
        );
    }
    assert!(s.damping_structure() == vibration::system::DampingStructure::General);
    let d = Forced::new(&s, &f).unwrap();
    assert!(!d.velocity_independent());
}
