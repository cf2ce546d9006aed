//! Every method of the run-time list (`Method::all`) against the closed forms, with
//! damping AND time-dependent forcing present, driven by the list so that a method
//! added to it is checked here with no new line: a fixed-step method's observed order
//! of convergence (halving h divides the error by 2^p) equals its declared `order()`,
//! and an adaptive method's error falls with the work as its order implies. Also the
//! energy behaviour of the symplectic methods over 10⁶ steps, static and run-time
//! dispatch identical, f32.

use vibration::forcing::{Harmonic, HarmonicRoad, RoadInput};
use vibration::integrate::{
    Control, Dynamics, ExplicitEuler, Forced, GeneralizedAlpha, HhtAlpha, Integrator, Method,
    Newmark, RungeKutta4, SemiImplicitEuler, Simulation, StateTransition, VelocityVerlet,
};
use vibration::integrate::{Fixed, Output};
use vibration::{
    ClosedForm, MassSpringDamper, QuarterCar, QuarterCarParameters, SecondOrderSystem,
    VibrationError,
};

type D<'a> = Forced<'a, f64, MassSpringDamper<f64>, Harmonic<f64>>;

/// The benchmark problem (damped), or its undamped twin: m = 1, k = 25 (ω₀ = 5 rad/s),
/// x0 = 0.1, v0 = 0, F = 2 cos 4.5t, to t = 10.
fn problem(c: f64) -> (MassSpringDamper<f64>, Harmonic<f64>) {
    (
        MassSpringDamper::new(1.0, c, 25.0).unwrap(),
        Harmonic::cosine(2.0, 4.5).unwrap(),
    )
}

const T_END: f64 = 10.0;

/// Error at T_END of a run of `method`: |x − x*| + |v − v*|/ω₀ (m), or the run's error.
fn end_error(method: &Method<f64>, c: f64) -> Result<f64, VibrationError> {
    let (s, f) = problem(c);
    let exact = s.harmonic_response(f, 0.1, 0.0).unwrap().at(T_END).unwrap();
    let run = Simulation::new(&s, &f)
        .initial(0.1, 0.0)
        .span(0.0, T_END)
        .unwrap()
        .run(method, Output::observe(&mut |_| Control::Continue))?;
    let end = run.last().unwrap();
    Ok((end.x - exact.x).abs() + (end.v - exact.v).abs() / 5.0)
}

/// A fixed-step method at any step `h` (s).
type AtStep = Box<dyn Fn(f64) -> Method<f64>>;

/// Every fixed-step method of `Method::all` (at its default parameters), then the
/// parameterisations the defaults do not cover: Newmark's linear acceleration, central
/// difference and a first-order (γ = 0.6) member, HHT-α at its strongest α = −⅓,
/// generalized-α at ρ∞ = 0, exact stepping with the zero-order hold.
fn fixed_step_methods() -> Vec<(String, AtStep)> {
    let list = Method::all(1.0, 1e-6, 1e-6).unwrap();
    let mut methods: Vec<(String, AtStep)> = (0..list.len())
        .filter(|&i| !list[i].is_adaptive())
        .map(|i| {
            let at: AtStep = Box::new(move |h| Method::all(h, 1e-6, 1e-6).unwrap().swap_remove(i));
            (list[i].name().to_string(), at)
        })
        .collect();
    let first_order = Newmark::new(0.3, 0.6).unwrap();
    let hht = HhtAlpha::new(-1.0 / 3.0).unwrap();
    let ga = GeneralizedAlpha::new(0.0).unwrap();
    let extra: [(&str, AtStep); 6] = [
        (
            "Newmark linear acceleration",
            Box::new(|h| Newmark::linear_acceleration().with_step(h).into()),
        ),
        (
            "Newmark central difference",
            Box::new(|h| Newmark::central_difference().with_step(h).into()),
        ),
        (
            "Newmark β = 0.3, γ = 0.6",
            Box::new(move |h| first_order.with_step(h).into()),
        ),
        ("HHT-α α = −1/3", Box::new(move |h| hht.with_step(h).into())),
        (
            "generalized-α ρ∞ = 0",
            Box::new(move |h| ga.with_step(h).into()),
        ),
        (
            "exact stepping, zero-order hold",
            Box::new(|h| StateTransition::zero_order_hold().with_step(h).into()),
        ),
    ];
    methods.extend(extra.into_iter().map(|(n, m)| (n.to_string(), m)));
    methods
}

/// The observed order of `method` on `problem(c)`: from h = 0.04 (ω₀ h = 0.2; halved
/// while the run is refused as unstable at that step), h is halved until two
/// successive estimates `log2(e(2h)/e(h))` agree within 0.02 (the error is in its
/// asymptotic range), at most 16 times and while the error stays above 1e-11 (far above
/// the rounding of the run, so that rounding does not pollute the ratio). Returns the
/// settled estimate with the (h, error) pairs, or the error of a method that refuses
/// the problem at every step (damping it does not take, a stability limit of 0).
fn observed_order(method: &AtStep, c: f64) -> Result<(f64, Vec<(f64, f64)>), VibrationError> {
    let mut h = 0.04;
    let mut errors: Vec<(f64, f64)> = Vec::new();
    let mut orders: Vec<f64> = Vec::new();
    for _ in 0..16 {
        match end_error(&method(h), c) {
            Err(VibrationError::UnstableStep { limit, .. }) if errors.is_empty() && limit > 0.0 => {
            }
            Err(e) => return Err(e),
            Ok(e) => {
                if let Some(&(_, prev)) = errors.last() {
                    orders.push((prev / e).log2());
                }
                errors.push((h, e));
                if let [.., a, b] = orders[..]
                    && (a - b).abs() <= 0.02
                {
                    return Ok((b, errors));
                }
                if e < 1e-11 {
                    break;
                }
            }
        }
        h /= 2.0;
    }
    panic!("the observed order did not settle: (h, error) {errors:?}, orders {orders:?}");
}

/// Every fixed-step method converges at its declared order, within 10 %, with damping
/// and forcing (c = 0.4, ζ = 0.04) and undamped but forced. A method that refuses the
/// problem says why: velocity Verlet refuses damping (`DampingNotSupported`), explicit
/// Euler is unstable at every step on the undamped oscillator (it grows by
/// e^{ω²h t/2}: `UnstableStep` with limit 0).
#[test]
fn observed_order_equals_declared_order() {
    let mut report = Vec::new();
    for (name, method) in fixed_step_methods() {
        let declared = method(1.0).order() as f64;
        for c in [0.4, 0.0] {
            match observed_order(&method, c) {
                Ok((p, errors)) => {
                    report.push(format!(
                        "{name} (c = {c}): order {p:.3} (declared {declared}) at h = {:e}, error {:e}",
                        errors.last().unwrap().0,
                        errors.last().unwrap().1
                    ));
                    assert!(
                        (p - declared).abs() <= 0.1 * declared,
                        "{name} (c = {c}): observed order {p:.3}, declared {declared}; (h, error) {errors:?}"
                    );
                }
                Err(VibrationError::DampingNotSupported { method }) if c > 0.0 => {
                    assert_eq!(method, "velocity Verlet", "{name}");
                    report.push(format!("{name} (c = {c}): refuses damping"));
                }
                Err(VibrationError::UnstableStep { limit, method, .. }) if c == 0.0 => {
                    assert_eq!((method, limit), ("explicit Euler", 0.0), "{name}");
                    report.push(format!("{name} (c = {c}): unstable at every step"));
                }
                Err(e) => panic!("{name} (c = {c}): {e}"),
            }
        }
    }
    println!("{}", report.join("\n"));
}

/// Every adaptive method of `Method::all`: over tolerances 1e-4 … 1e-10 (rtol = atol)
/// the error at T_END falls, and it falls with the work (the accepted steps N) as the
/// method's order p implies: the least-squares slope of log(error) against log(N) is
/// within 0.5 of −p, nearer p than p ± 1 (a fit over seven tolerances: the error the
/// step controller leaves varies from one tolerance to the next, so the slope of a
/// single pair is not a stable measure).
#[test]
fn adaptive_error_falls_with_the_work_as_the_order_implies() {
    let tols = [1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10];
    let mut report = Vec::new();
    for (i, m) in Method::all(1.0, 1e-6, 1e-6)
        .unwrap()
        .iter()
        .enumerate()
        .filter(|(_, m)| m.is_adaptive())
    {
        let (name, p) = (m.name(), m.order() as f64);
        for c in [0.4, 0.0] {
            let (s, f) = problem(c);
            let exact = s.harmonic_response(f, 0.1, 0.0).unwrap().at(T_END).unwrap();
            let points: Vec<(f64, f64)> = tols
                .iter()
                .map(|&tol| {
                    let m = Method::all(1.0, tol, tol).unwrap().swap_remove(i);
                    let run = Simulation::new(&s, &f)
                        .initial(0.1, 0.0)
                        .span(0.0, T_END)
                        .unwrap()
                        .run(&m, Output::observe(&mut |_| Control::Continue))
                        .unwrap();
                    let end = run.last().unwrap();
                    let e = (end.x - exact.x).abs() + (end.v - exact.v).abs() / 5.0;
                    ((run.stats().steps as f64).ln(), e.ln())
                })
                .collect();
            let n = points.len() as f64;
            let (mx, my) = points
                .iter()
                .fold((0.0, 0.0), |(a, b), (x, y)| (a + x / n, b + y / n));
            let slope = points.iter().map(|(x, y)| (x - mx) * (y - my)).sum::<f64>()
                / points.iter().map(|(x, _)| (x - mx).powi(2)).sum::<f64>();
            report.push(format!("{name} (c = {c}): slope {slope:.2} (order {p})"));
            assert!(
                points.first().unwrap().1 > points.last().unwrap().1,
                "{name} (c = {c}): the error does not fall: {points:?}"
            );
            assert!(
                (-slope - p).abs() <= 0.5,
                "{name} (c = {c}): log error against log steps has slope {slope:.3}, order {p}: {points:?}"
            );
        }
    }
    println!("{}", report.join("\n"));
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
