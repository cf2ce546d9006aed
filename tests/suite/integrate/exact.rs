//! Exact stepping (the state-transition matrix) against the closed forms over 10⁵
//! steps, exactness of the first-order hold for a piecewise-linear input, every
//! `quarter_car_bump` row within its `tol_strict`, and a 100-DOF chain on which the
//! other methods converge to it.

use nalgebra::{DVector, Vector2};
use serde_json::Value;
use vibration::forcing::{AtDof, Bump, Harmonic, RoadInput, RoadProfile, Sampled, Step};
use vibration::integrate::{
    Control, Dynamics, Fixed, Forced, Integrator, LinearDynamics, Method, Newmark, Output,
    RungeKutta4, Simulation, State, StateTransition,
};
use vibration::structures::{GroundMotion, PeakSearch, response_history};
use vibration::{
    ChainLink, ClosedForm, MassSpringDamper, MdofSystem, QuarterCar, QuarterCarParameters,
    SecondOrderSystem, VibrationError,
};

#[test]
fn closed_forms_to_1e12_over_1e5_steps() {
    let s = MassSpringDamper::new(1.0, 0.1, 25.0).unwrap(); // ζ = 0.01: the transient lives
    let (x0, v0, h, n) = (0.1, 0.3, 1e-3, 100_000);
    let free = s.free_response(x0, v0).unwrap();
    // A constant load: the zero- and first-order holds are exact.
    let f = Step::constant(2.0).unwrap();
    let step = s.step_response(f).unwrap();
    for m in [
        StateTransition::zero_order_hold(),
        StateTransition::first_order_hold(),
    ] {
        let mut worst = 0.0_f64;
        let end_run = Simulation::new(&s, &f)
            .initial(x0, v0)
            .span(0.0, h * n as f64)
            .unwrap()
            .run(
                &Fixed::new(m, h),
                Output::observe(&mut |st| {
                    let (a, b) = (free.at(st.t).unwrap(), step.at(st.t).unwrap());
                    worst = worst
                        .max((st.x - a.x - b.x).abs())
                        .max((st.v - a.v - b.v).abs() / 5.0);
                    Control::Continue
                }),
            )
            .unwrap();
        let (end, stats) = (end_run.last().unwrap(), end_run.stats());
        assert_eq!(stats.steps, n);
        assert!(end.t == 100.0);
        // Relative to the response scale (0.1 m): 1e-12.
        assert!(worst < 1e-13, "{m:?}: worst error {worst:e} (scale 0.1)");
    }
    // A harmonic load: the harmonic hold at its frequency is exact.
    let g = Harmonic::new(2.0, 4.5, 0.3).unwrap();
    let exact = s.harmonic_response(g, x0, v0).unwrap();
    let m = StateTransition::harmonic_hold(4.5).unwrap();
    let mut worst = 0.0_f64;
    Simulation::new(&s, &g)
        .initial(x0, v0)
        .span(0.0, h * n as f64)
        .unwrap()
        .run(
            &Fixed::new(m, h),
            Output::observe(&mut |st| {
                let e = exact.at(st.t).unwrap();
                worst = worst.max((st.x - e.x).abs()).max((st.v - e.v).abs() / 5.0);
                Control::Continue
            }),
        )
        .unwrap();
    // Scale: the resonant steady amplitude, 2/|25 − 20.25 + 0.45i| ≈ 0.42 m.
    assert!(worst < 4e-13, "harmonic hold: worst error {worst:e}");
}

#[test]
fn static_and_dynamic_dispatch_identical() {
    let car = QuarterCar::new(QuarterCarParameters {
        sprung_mass: 300.0,
        unsprung_mass: 40.0,
        suspension_stiffness: 2e4,
        suspension_damping: 1.5e3,
        tyre_stiffness: 2e5,
        tyre_damping: 30.0,
    })
    .unwrap();
    let road = RoadInput::new(&car, Bump::cosine(0.05, 0.5, 4.0).unwrap());
    let mut sim = Simulation::new(&car, &road).span(0.0, 1.0).unwrap();
    for m in [
        StateTransition::zero_order_hold(),
        StateTransition::first_order_hold(),
        StateTransition::harmonic_hold(3.0).unwrap(),
    ] {
        assert_eq!(
            sim.run(&Fixed::new(m, 1e-3), Output::steps()).unwrap(),
            sim.run(&Method::from(m.with_step(1e-3)), Output::steps())
                .unwrap()
        );
    }
    // f32: exact stepping of a constant load at f32 accuracy.
    let s = MassSpringDamper::<f32>::new(1.0, 0.4, 25.0).unwrap();
    let f = Step::constant(2.0_f32).unwrap();
    let run = Simulation::new(&s, &f)
        .span(0.0, 10.0)
        .unwrap()
        .run(
            &StateTransition::zero_order_hold().with_step(0.01),
            Output::steps(),
        )
        .unwrap();
    let want = s.step_response(f).unwrap().at(10.0).unwrap().x;
    assert!(
        (run.last().unwrap().x - want).abs() < 1e-5 * 0.08,
        "{} vs {want}",
        run.last().unwrap().x
    );
}

#[test]
fn huge_omega_h_neither_hangs_nor_overflows_silently() {
    // ω h = 10⁵ in f32 and 10⁹ in f64 (nalgebra's exponential alone would loop
    // forever here: its power-norm estimates overflow).
    let s = MassSpringDamper::<f32>::new(1.0, 1e5, 1e10).unwrap(); // ζ = 0.5
    let f = Step::constant(1e10_f32).unwrap();
    let r = Simulation::new(&s, &f).span(0.0, 2.0).unwrap().run(
        &StateTransition::first_order_hold().with_step(1.0),
        Output::steps(),
    );
    let end = r.unwrap().last().unwrap();
    assert!((end.x - 1.0).abs() < 1e-3, "{}", end.x); // damped to the static deflection
    let s = MassSpringDamper::<f64>::new(1.0, 1e3, 1e18).unwrap();
    let f = Step::constant(1e18).unwrap();
    let end = Simulation::new(&s, &f)
        .span(0.0, 10.0)
        .unwrap()
        .run(
            &StateTransition::zero_order_hold().with_step(1.0),
            Output::steps(),
        )
        .unwrap()
        .last()
        .unwrap();
    assert!((end.x - 1.0).abs() < 1e-9, "{}", end.x);
}

#[test]
fn first_order_hold_is_exact_for_piecewise_linear_input() {
    let s = MassSpringDamper::new(2.0, 0.3, 80.0).unwrap();
    let table = Sampled::uniform(
        0.0,
        0.05,
        vec![0.0, 3.0, -1.0, 2.5, 2.5, 0.0, -4.0, 1.0, 0.0],
    )
    .unwrap();
    let t1 = 0.4; // the record's end
    let run = |m: &StateTransition<f64>, h: f64| {
        Simulation::new(&s, &table)
            .span(0.0, t1)
            .unwrap()
            .run(&Fixed::new(m, h), Output::steps())
            .unwrap()
            .last()
            .unwrap()
    };
    let foh = StateTransition::first_order_hold();
    let (coarse, fine) = (run(&foh, 0.05), run(&foh, 0.05 / 7.0));
    assert!(
        (coarse.x - fine.x).abs() < 1e-15 && (coarse.v - fine.v).abs() < 1e-14,
        "{coarse:?} vs {fine:?}"
    );
    // RK4 on the same grid of knots, h = 0.05/500: 4th order on each linear piece.
    let rk = Simulation::new(&s, &table)
        .span(0.0, t1)
        .unwrap()
        .run(&RungeKutta4.with_step(1e-4), Output::steps())
        .unwrap()
        .last()
        .unwrap();
    assert!((coarse.x - rk.x).abs() < 1e-13, "{} vs {}", coarse.x, rk.x);
    // The zero-order hold is not exact here.
    let zoh = run(&StateTransition::zero_order_hold(), 0.05);
    assert!((zoh.x - fine.x).abs() > 1e-4);
}

#[test]
fn quarter_car_bump_rows_within_tol_strict() {
    let text = include_str!("../../data/reference/quarter_car_bump.jsonl");
    let mut cars: Vec<(Vec<f64>, Vec<Value>)> = Vec::new();
    for line in text.lines().filter(|l| !l.trim().is_empty()) {
        let r: Value = serde_json::from_str(line).unwrap();
        let key: Vec<f64> = ["ms", "mu", "ks", "cs", "kt", "h", "L", "V"]
            .iter()
            .map(|k| r[*k].as_f64().unwrap())
            .collect();
        match cars.iter_mut().find(|(k, _)| *k == key) {
            Some((_, rows)) => rows.push(r),
            None => cars.push((key, vec![r])),
        }
    }
    let mut checked = 0;
    let mut worst = 0.0_f64;
    for (k, mut rows) in cars {
        rows.sort_by(|a, b| {
            a["t"]
                .as_f64()
                .unwrap()
                .total_cmp(&b["t"].as_f64().unwrap())
        });
        let car = QuarterCar::new(QuarterCarParameters {
            sprung_mass: k[0],
            unsprung_mass: k[1],
            suspension_stiffness: k[2],
            suspension_damping: k[3],
            tyre_stiffness: k[4],
            tyre_damping: 0.0,
        })
        .unwrap();
        let bump = Bump::half_sine(k[5], k[6], k[7]).unwrap();
        let road = RoadInput::new(&car, bump);
        // The road is a sinusoid at Ω = πV/L on the bump and 0 after it: the harmonic
        // hold at Ω is exact on every step that does not straddle the bump's end.
        let exact = StateTransition::harmonic_hold(std::f64::consts::PI * k[7] / k[6]).unwrap();
        let mut stops: Vec<f64> = rows.iter().map(|r| r["t"].as_f64().unwrap()).collect();
        stops.push(bump.duration());
        stops.sort_by(f64::total_cmp);
        stops.dedup();
        let (mut x, mut v, mut a, mut t) =
            (Vector2::zeros(), Vector2::zeros(), Vector2::zeros(), 0.0);
        for stop in stops {
            if stop > t {
                let n = ((stop - t) / 1e-3).ceil();
                let end_run = Simulation::new(&car, &road)
                    .initial(x, v)
                    .span(t, stop)
                    .unwrap()
                    .run(
                        &exact.with_step((stop - t) / n),
                        Output::observe(&mut |_| Control::Continue),
                    )
                    .unwrap();
                let (end, _) = (end_run.last().unwrap(), end_run.stats());
                (x, v, a, t) = (end.x, end.v, end.a, stop);
            }
            for r in rows.iter().filter(|r| r["t"].as_f64().unwrap() == t) {
                let g = |key: &str| r[key].as_f64().unwrap();
                let tol = |key: &str| r["tol_strict"][key].as_f64().unwrap();
                let got = [
                    (x[0], "zs", "z"),
                    (x[1], "zu", "z"),
                    (v[0], "vs", "v"),
                    (v[1], "vu", "v"),
                    (a[0], "acc_s", "a"),
                    (a[1], "acc_u", "a"),
                    (x[0] - x[1], "travel", "z"),
                    (x[1] - bump.height(t), "tyre_defl", "z"),
                ];
                for (value, key, kind) in got {
                    let e = (value - g(key)).abs() / tol(kind);
                    worst = worst.max(e);
                    assert!(
                        e <= 1.0,
                        "{}: {key} = {value} vs {} (tol_strict {})",
                        r["id"],
                        g(key),
                        tol(kind)
                    );
                }
                checked += 1;
            }
        }
    }
    assert_eq!(checked, 200);
    eprintln!("exact stepping, quarter_car_bump: worst error {worst:.3} × tol_strict");
}

#[test]
fn chain_of_100_under_a_tip_force_equals_exact_stepping() {
    let links: Vec<ChainLink<f64>> = (0..100)
        .map(|i| ChainLink {
            mass: 1.0 + 0.01 * i as f64,
            stiffness: 2e3,
            damping: 1.0,
        })
        .collect();
    let chain = MdofSystem::chain(&links).unwrap();
    let tip = AtDof::new(100, 99, Step::constant(10.0).unwrap()).unwrap();
    let t1 = 1.0;
    let exact = Simulation::new(&chain, &tip)
        .span(0.0, t1)
        .unwrap()
        .run(
            &StateTransition::zero_order_hold().with_step(0.05),
            Output::steps(),
        )
        .unwrap()
        .last()
        .unwrap();
    let scale = exact.x.amax();
    assert!(scale > 1e-3);
    // ω_max ≈ 2√(k/m) ≈ 89 rad/s: RK4 at h = 2e-3 (ω h ≈ 0.18) and Newmark at h = 1e-3.
    let rk = Simulation::new(&chain, &tip)
        .span(0.0, t1)
        .unwrap()
        .run(&RungeKutta4.with_step(2e-3), Output::steps())
        .unwrap()
        .last()
        .unwrap();
    let err = |x: &DVector<f64>| (x - &exact.x).amax() / scale;
    assert!(err(&rk.x) < 1e-7, "RK4: {:e}", err(&rk.x));
    let nm = Simulation::new(&chain, &tip)
        .span(0.0, t1)
        .unwrap()
        .run(
            &Newmark::average_acceleration().with_step(1e-3),
            Output::steps(),
        )
        .unwrap()
        .last()
        .unwrap();
    assert!(err(&nm.x) < 2e-2, "Newmark: {:e}", err(&nm.x));
}

/// The worst error of a harmonic-hold run (every step, x and v/ω₀) against the closed
/// form, relative to the response's scale (its largest |x| and |v|/ω₀).
fn harmonic_hold_error(w: f64, h: f64, t1: f64) -> Result<f64, VibrationError> {
    let s = MassSpringDamper::new(1.0, 0.4, 25.0).unwrap(); // ω₀ = 5, ζ = 0.04
    let f = Harmonic::new(2.0, w, 0.3).unwrap();
    let exact = s.harmonic_response(f, 0.1, -0.2).unwrap();
    let run = Simulation::new(&s, &f)
        .initial(0.1, -0.2)
        .span(0.0, t1)
        .unwrap()
        .run(
            &Fixed::new(StateTransition::harmonic_hold(w).unwrap(), h),
            Output::steps(),
        )?;
    let (mut worst, mut scale) = (0.0_f64, 0.0_f64);
    for i in 0..run.len() {
        let st = run.state(i).unwrap();
        let e = exact.at(st.t).unwrap();
        scale = scale.max(e.x.abs()).max(e.v.abs() / 5.0);
        worst = worst.max((st.x - e.x).abs()).max((st.v - e.v).abs() / 5.0);
    }
    assert!(run.last().unwrap().t == t1);
    Ok(worst / scale)
}

/// The harmonic hold is exact at every step size: through ω h → π, at ω h = π and 2π
/// exactly (in floating point), just past π, and on a shortened last step of 5e-9 s
/// (ω h = 7.5e-9).
#[test]
fn harmonic_hold_exact_through_multiples_of_pi() {
    let pi = std::f64::consts::PI;
    let mut errors = Vec::new();
    for (w, theta, steps) in [
        (3.0, pi - 2e-8, 20),
        (pi, pi, 20),
        (3.0, pi + 1e-9, 20),
        (2.0 * pi, 2.0 * pi, 20),
        (3.0, 0.3, 20),
    ] {
        let h = theta / w;
        errors.push((theta, harmonic_hold_error(w, h, h * steps as f64)));
    }
    // A last step of 5e-9 s after ten of 0.1 s (ω h = 0.15): 7.5e-9 rad.
    errors.push((7.5e-9, harmonic_hold_error(1.5, 0.1, 1.0 + 5e-9)));
    for (theta, err) in errors {
        // 20 steps (11 for the last case), each exact to rounding.
        assert!(
            matches!(err, Ok(e) if e < 1e-13),
            "ω h = {theta}: relative error {err:?}"
        );
    }
}

/// The dense (n-DOF) path of the harmonic hold, on two uncoupled oscillators under the
/// same sinusoid (each one's closed form is the oracle), through ω h = π, and in f32.
#[test]
fn harmonic_hold_exact_through_pi_on_the_dense_path_and_in_f32() {
    use nalgebra::DMatrix;
    use vibration::forcing::Load;
    let pi = std::f64::consts::PI;
    let (m, c, k) = ([1.0, 2.0], [0.4, 0.3], [25.0, 8.0]);
    let diag = |d: [f64; 2]| DMatrix::from_diagonal(&DVector::from_column_slice(&d));
    let sys = MdofSystem::new(diag(m), diag(c), diag(k)).unwrap();
    let w = 3.0;
    let f = Harmonic::new(2.0, w, 0.3).unwrap();
    let load = AtDof::new(2, 0, f)
        .unwrap()
        .plus(AtDof::new(2, 1, f).unwrap());
    let hold = StateTransition::harmonic_hold(w).unwrap();
    let (x0, v0) = (
        DVector::from_vec(vec![0.1, -0.05]),
        DVector::from_vec(vec![-0.2, 0.1]),
    );
    for theta in [pi - 2e-8, pi, pi + 1e-9, 2.0 * pi, 0.3] {
        let h = theta / w;
        let run = Simulation::new(&sys, &load)
            .initial(x0.clone(), v0.clone())
            .span(0.0, 20.0 * h)
            .unwrap()
            .run(&Fixed::new(hold, h), Output::steps())
            .unwrap();
        for j in 0..2 {
            let one = MassSpringDamper::new(m[j], c[j], k[j]).unwrap();
            let exact = one.harmonic_response(f, x0[j], v0[j]).unwrap();
            let (mut worst, mut scale) = (0.0_f64, 0.0_f64);
            for i in 0..run.len() {
                let st = run.state(i).unwrap();
                let e = exact.at(st.t).unwrap();
                scale = scale.max(e.x.abs());
                worst = worst.max((st.x[j] - e.x).abs());
            }
            // 20 steps, each exact to rounding.
            assert!(
                worst < 1e-13 * scale,
                "ω h = {theta}, DOF {j}: {:e}",
                worst / scale
            );
        }
    }
    // f32 at ω h = π (f32's π) and on a short last step, against the f64 closed form of
    // the same (f32-rounded) problem.
    let s = MassSpringDamper::<f32>::new(1.0, 0.4, 25.0).unwrap();
    let w32 = std::f32::consts::PI;
    let f = Harmonic::new(2.0_f32, w32, 0.3).unwrap();
    let s64 = MassSpringDamper::new(1.0, 0.4, 25.0).unwrap();
    let f64_load = Harmonic::new(2.0, w32 as f64, 0.3_f32 as f64).unwrap();
    let exact = s64
        .harmonic_response(f64_load, 0.1_f32 as f64, -0.2_f32 as f64)
        .unwrap();
    let hold = StateTransition::harmonic_hold(w32).unwrap();
    for (h, t1) in [(1.0_f32, 20.0_f32), (0.1, 2.0 + 1e-4)] {
        let run = Simulation::new(&s, &f)
            .initial(0.1, -0.2)
            .span(0.0, t1)
            .unwrap()
            .run(&Fixed::new(hold, h), Output::steps())
            .unwrap();
        let (mut worst, mut scale) = (0.0_f64, 0.0_f64);
        for i in 0..run.len() {
            let st = run.state(i).unwrap();
            let e = exact.at(st.t as f64).unwrap();
            scale = scale.max(e.x.abs());
            worst = worst.max((st.x as f64 - e.x).abs());
        }
        // f32: the load's own phase ω t (up to 63 rad) is rounded by up to 4e-6 rad, and
        // each of up to 21 steps adds a few ulps (1.2e-7).
        assert!(worst < 1e-5 * scale, "f32, h = {h}: {:e}", worst / scale);
    }
}

/// `run_on_grid` with exact stepping: an output time between two steps is an exact
/// partial step, so that arbitrary output times agree with the closed forms as the
/// steps do; the steps are those of `run` (an output at a step time is that step's state,
/// bit for bit, before and after outputs between steps).
#[test]
fn run_on_grid_exact_between_steps() {
    let s = MassSpringDamper::new(1.0, 0.4, 25.0).unwrap(); // ω₀ = 5
    let (x0, v0) = (0.1, -0.2);
    // Output times off the step grid, two inside one step, and step times.
    let times = [0.0, 0.13, 0.5, 0.77, 0.91, 2.0, 3.3337, 7.25, 9.999, 10.0];
    let max_err = |got: &vibration::integrate::Trajectory<f64, f64>,
                   want: &dyn Fn(f64) -> (f64, f64)| {
        let mut worst = 0.0_f64;
        for i in 0..got.len() {
            let st = got.state(i).unwrap();
            let (x, v) = want(st.t);
            worst = worst.max((st.x - x).abs()).max((st.v - v).abs() / 5.0);
        }
        worst
    };
    // A constant load with both polynomial holds, at ω₀ h = 2.5.
    let f = Step::constant(2.0).unwrap();
    let (free, step) = (
        s.free_response(x0, v0).unwrap(),
        s.step_response(f).unwrap(),
    );
    let want = |t: f64| {
        let (a, b) = (free.at(t).unwrap(), step.at(t).unwrap());
        (a.x + b.x, a.v + b.v)
    };
    let mut sim = Simulation::new(&s, &f)
        .initial(x0, v0)
        .span(0.0, 10.0)
        .unwrap();
    for m in [
        StateTransition::zero_order_hold(),
        StateTransition::first_order_hold(),
    ] {
        let grid = sim.run(&Fixed::new(m, 0.5), Output::at(&times)).unwrap();
        assert_eq!(grid.times(), &times);
        let err = max_err(&grid, &want);
        // Relative to the response's scale (0.1 m).
        assert!(err < 1e-14, "{m:?}: {err:e}");
        // The steps are those of `run`.
        let every = sim.run(&Fixed::new(m, 0.5), Output::steps()).unwrap();
        for (i, &t) in times.iter().enumerate() {
            if let Some(k) = every.times().iter().position(|&s| s == t) {
                assert_eq!(grid.state(i), every.state(k), "{m:?} at {t}");
            }
        }
    }
    // A harmonic load: the harmonic hold on long steps (ω h = 1.8 > π/2, the quarter
    // sample) and short ones (ω h = 0.45).
    let g = Harmonic::new(2.0, 4.5, 0.3).unwrap();
    let exact = s.harmonic_response(g, x0, v0).unwrap();
    let want = |t: f64| {
        let e = exact.at(t).unwrap();
        (e.x, e.v)
    };
    let hold = StateTransition::harmonic_hold(4.5).unwrap();
    let mut sim = Simulation::new(&s, &g)
        .initial(x0, v0)
        .span(0.0, 10.0)
        .unwrap();
    for h in [0.4, 0.1] {
        let grid = sim.run(&Fixed::new(hold, h), Output::at(&times)).unwrap();
        let err = max_err(&grid, &want);
        // Scale: the resonant amplitude ≈ 0.42 m.
        assert!(err < 1e-14, "harmonic hold, h = {h}: {err:e}");
    }
    // A sampled record with the first-order hold stepped at its samples: the oracle is
    // the same run split by hand at each output time.
    let table = Sampled::uniform(
        0.0,
        0.05,
        vec![0.0, 3.0, -1.0, 2.5, 2.5, 0.0, -4.0, 1.0, 0.0],
    )
    .unwrap();
    let foh = StateTransition::first_order_hold();
    let out = [0.013, 0.05, 0.0731, 0.2, 0.2999, 0.37];
    let grid = Simulation::new(&s, &table)
        .initial(x0, v0)
        .span(0.0, 0.4)
        .unwrap()
        .run(&Fixed::new(foh, 0.05), Output::at(&out))
        .unwrap();
    for (i, &t) in out.iter().enumerate() {
        let knot = (t / 0.05).floor() * 0.05;
        let before = Simulation::new(&s, &table)
            .initial(x0, v0)
            .span(0.0, knot)
            .unwrap()
            .run(&Fixed::new(foh, 0.05), Output::steps())
            .unwrap()
            .last()
            .unwrap();
        let split = Simulation::new(&s, &table)
            .initial(before.x, before.v)
            .span(knot, t)
            .unwrap()
            .run(&Fixed::new(foh, 0.05), Output::steps())
            .unwrap()
            .last()
            .unwrap();
        let got = grid.state(i).unwrap();
        assert!(
            (got.x - split.x).abs() < 1e-15 && (got.v - split.v).abs() < 1e-13,
            "t = {t}: {got:?} vs {split:?}"
        );
    }
}

/// The dense path of the partial step: two uncoupled oscillators under one sinusoid,
/// each against its closed form at output times between long steps.
#[test]
fn run_on_grid_exact_between_steps_on_the_dense_path() {
    use nalgebra::DMatrix;
    use vibration::forcing::Load;
    let (m, c, k) = ([1.0, 2.0], [0.4, 0.3], [25.0, 8.0]);
    let diag = |d: [f64; 2]| DMatrix::from_diagonal(&DVector::from_column_slice(&d));
    let sys = MdofSystem::new(diag(m), diag(c), diag(k)).unwrap();
    let f = Harmonic::new(2.0, 3.0, 0.3).unwrap();
    let load = AtDof::new(2, 0, f)
        .unwrap()
        .plus(AtDof::new(2, 1, f).unwrap());
    let (x0, v0) = (
        DVector::from_vec(vec![0.1, -0.05]),
        DVector::from_vec(vec![-0.2, 0.1]),
    );
    let times = [0.13, 0.77, 3.3337, 7.25, 9.999];
    for hold in [
        StateTransition::harmonic_hold(3.0).unwrap(),
        StateTransition::zero_order_hold(),
    ] {
        let grid = Simulation::new(&sys, &load)
            .initial(x0.clone(), v0.clone())
            .span(0.0, 10.0)
            .unwrap()
            .run(&Fixed::new(hold, 0.7), Output::at(&times)) // ω h = 2.1
            .unwrap();
        for j in 0..2 {
            let one = MassSpringDamper::new(m[j], c[j], k[j]).unwrap();
            let exact = one.harmonic_response(f, x0[j], v0[j]).unwrap();
            let mut worst = 0.0_f64;
            for i in 0..grid.len() {
                let st = grid.state(i).unwrap();
                worst = worst.max((st.x[j] - exact.at(st.t).unwrap().x).abs());
            }
            match hold.hold() {
                // Scale: the amplitudes, about 0.1 m.
                vibration::integrate::Hold::Harmonic { .. } => {
                    assert!(worst < 1e-14, "DOF {j}: {worst:e}")
                }
                // Not exact for a sinusoid: the check can fail.
                _ => assert!(worst > 1e-3, "DOF {j}: {worst:e}"),
            }
        }
    }
}

/// `n` unit masses on grounded springs `kᵢ = 1 + i/n`, each with a dashpot of 0.1 to
/// ground and one more of 0.05 between masses 0 and 1: non-classical damping
/// (`C M⁻¹ K` is not symmetric, `c₀₁ k₁ ≠ c₁₀ k₀`). Without the set-up checks of
/// `MdofSystem`.
struct NonClassical(usize);

impl NonClassical {
    fn k(&self, i: usize) -> f64 {
        1.0 + i as f64 / self.0 as f64
    }
}

impl vibration::SecondOrderSystem<f64> for NonClassical {
    type Coords = DVector<f64>;
    fn dof(&self) -> usize {
        self.0
    }
    fn zero_coords(&self) -> DVector<f64> {
        DVector::zeros(self.0)
    }
    fn mass_matrix(&self) -> nalgebra::DMatrix<f64> {
        nalgebra::DMatrix::identity(self.0, self.0)
    }
    fn damping_matrix(&self) -> nalgebra::DMatrix<f64> {
        let mut c = nalgebra::DMatrix::identity(self.0, self.0) * 0.1;
        c[(0, 0)] += 0.05;
        c[(1, 1)] += 0.05;
        c[(0, 1)] = -0.05;
        c[(1, 0)] = -0.05;
        c
    }
    fn stiffness_matrix(&self) -> nalgebra::DMatrix<f64> {
        nalgebra::DMatrix::from_diagonal(&DVector::from_fn(self.0, |i, _| self.k(i)))
    }
    fn acceleration(
        &self,
        x: &DVector<f64>,
        v: &DVector<f64>,
        f: &DVector<f64>,
        a: &mut DVector<f64>,
    ) {
        for i in 0..self.0 {
            a[i] = f[i] - 0.1 * v[i] - self.k(i) * x[i];
        }
        let d = 0.05 * (v[0] - v[1]);
        a[0] -= d;
        a[1] += d;
    }
}

/// Exact stepping refuses, at once and with a typed error naming the alternatives, a
/// non-classically damped system larger than `StateTransition::MAX_DOF`, whose dense
/// transition it cannot compute in reasonable time (1000 DOF, and one DOF past the
/// limit): with a diagonal M the damping is found non-classical on the stored entries,
/// before any eigen-decomposition (which would take minutes in a debug build), in well
/// under a second a run.
#[test]
fn exact_stepping_refuses_non_classical_systems_beyond_its_limit() {
    let limit = StateTransition::<f64>::MAX_DOF;
    for n in [1000, limit + 1] {
        let sys = NonClassical(n);
        let tip = AtDof::new(n, n - 1, Step::constant(10.0).unwrap()).unwrap();
        let mut sim = Simulation::new(&sys, &tip).span(0.0, 0.5).unwrap();
        for m in [
            StateTransition::zero_order_hold(),
            StateTransition::first_order_hold(),
            StateTransition::harmonic_hold(3.0).unwrap(),
        ] {
            for r in [
                timed(|| sim.run(&Fixed::new(m, 0.05), Output::steps())),
                timed(|| sim.run(&Method::from(m.with_step(0.05)), Output::steps())),
            ] {
                let e = r.unwrap_err();
                assert!(e.to_string().contains("Newmark"), "{e}");
                match e {
                    VibrationError::TooManyDegreesOfFreedom { dof, limit: l, .. } => {
                        assert_eq!((dof, l), (n, limit))
                    }
                    e => panic!("{e:?}"),
                }
            }
        }
    }
}

/// `f()`, asserted to take less than a second.
fn timed<R>(f: impl FnOnce() -> R) -> R {
    let start = std::time::Instant::now();
    let r = f();
    assert!(start.elapsed().as_secs_f64() < 1.0, "{:?}", start.elapsed());
    r
}

/// A classically damped chain (120 links; masses and springs graded over a decade,
/// dashpots `cᵢ = 2e-3 kᵢ`, so `C = 2e-3 K`, found classical on its entries) steps
/// exactly in modal coordinates, the path of any classically damped system of more than
/// one DOF, `MAX_DOF` or not: under a step at the tip (zero-order hold, exact for it)
/// every DOF at every step of 0.05 s, and between steps (`Output::at`), equals the modal
/// closed form of `ModalModel::step_response` (all modes) to 1e-12 of the response's
/// scale.
#[test]
fn a_classically_damped_chain_steps_in_modal_coordinates() {
    use vibration::modal::ModalModel;
    let n = 120;
    let links: Vec<ChainLink<f64>> = (0..n)
        .map(|i| {
            let k = 1e3 * 10f64.powf(i as f64 / n as f64);
            ChainLink {
                mass: 1.0 + 9.0 * ((i * 7) % 11) as f64 / 10.0,
                stiffness: k,
                damping: 2e-3 * k,
            }
        })
        .collect();
    let chain = MdofSystem::chain(&links).unwrap();
    let step = Step::constant(10.0).unwrap();
    let tip = AtDof::new(n, n - 1, step).unwrap();
    let mut load = vec![0.0; n];
    load[n - 1] = 1.0;
    let closed = ModalModel::new(&chain)
        .unwrap()
        .step_response(&load, step, n)
        .unwrap();
    let times: Vec<f64> = (1..40).map(|i| 0.0371 * i as f64).collect();
    let method = StateTransition::zero_order_hold().with_step(0.05);
    let mut sim = Simulation::new(&chain, &tip).span(0.0, 1.5).unwrap();
    let steps = sim.run(&method, Output::steps()).unwrap();
    let between = sim.run(&method, Output::at(&times)).unwrap();
    let scale = closed.at(1.5).unwrap().amax();
    assert!(scale > 1e-3);
    let mut worst = 0.0_f64;
    for run in [&steps, &between] {
        for i in 0..run.len() {
            let st = run.state(i).unwrap();
            worst = worst.max((&st.x - closed.at(st.t).unwrap()).amax() / scale);
        }
    }
    assert!(worst < 1e-12, "worst {worst:e}");
}

/// The worst error, every step and between steps, of exact stepping with the harmonic
/// hold at ω = 3 rad/s (steps of `h`) of `sys` under `2 cos 3t` at its last DOF, started
/// on the steady state `x(t) = Re(X e^{iωt})`, `X = H(ω) F` from the complex impedance
/// (`Frf`), which it then follows exactly: relative to `max |Xᵢ|` (x, and v/ω).
fn steady_state_error(sys: &MdofSystem<f64>, h: f64) -> f64 {
    use vibration::frequency::Frf;
    let (n, w) = (sys.dof(), 3.0);
    let f = Harmonic::cosine(2.0, w).unwrap();
    let load = AtDof::new(n, n - 1, f).unwrap();
    let x = Frf::new(sys).unwrap().column(n - 1, w).unwrap() * num_complex::Complex::from(2.0);
    let at = |t: f64| {
        let e = num_complex::Complex::from_polar(1.0, w * t);
        let z = x.map(|xi| xi * e);
        (z.map(|zi| zi.re), z.map(|zi| -w * zi.im))
    };
    let (x0, v0) = at(0.0);
    let scale = x.iter().fold(0.0_f64, |s, z| s.max(z.norm()));
    let times = [0.13, 0.77, 3.3337, 7.25];
    let method = StateTransition::harmonic_hold(w).unwrap().with_step(h);
    let mut sim = Simulation::new(sys, &load)
        .initial(x0, v0)
        .span(0.0, 8.0)
        .unwrap();
    let mut worst = 0.0_f64;
    for out in [Output::steps(), Output::at(&times)] {
        let run = sim.run(&method, out).unwrap();
        for i in 0..run.len() {
            let st = run.state(i).unwrap();
            let (xe, ve) = at(st.t);
            worst = worst.max((&st.x - xe).amax().max((&st.v - ve).amax() / w) / scale);
        }
    }
    worst
}

/// Exact stepping of three-mass systems on each of its paths follows a harmonic steady
/// state from the complex impedance to 1e-13 of its amplitude, at ω h = 0.6 and 2.1:
/// - the dense transition: a dashpot between the first two masses only (non-classical);
/// - the dense transition again: a consistent (non-diagonal) M with `C = 0.2 M + 0.01 K`
///   given as a plain matrix (classical, but not found so on the entries);
/// - modal coordinates, found classical on the entries (`C M⁻¹ K` symmetric): the
///   diagonal M with `C = 0.01 K`.
#[test]
fn every_path_follows_a_steady_state_exactly() {
    use nalgebra::{DMatrix, dmatrix};
    let diagonal = DMatrix::from_diagonal(&DVector::from_vec(vec![1.0, 2.0, 1.5]));
    let consistent = dmatrix![1.0, 0.2, 0.0; 0.2, 2.0, 0.3; 0.0, 0.3, 1.5];
    let k = dmatrix![30.0, -10.0, 0.0; -10.0, 25.0, -15.0; 0.0, -15.0, 15.0];
    let dashpot = dmatrix![0.3, -0.3, 0.0; -0.3, 0.3, 0.0; 0.0, 0.0, 0.0];
    let systems = [
        (diagonal.clone(), dashpot),
        (consistent.clone(), &consistent * 0.2 + &k * 0.01),
        (diagonal, &k * 0.01),
    ];
    for (i, (m, c)) in systems.into_iter().enumerate() {
        let sys = MdofSystem::new(m, c, k.clone()).unwrap();
        for h in [0.2, 0.7] {
            let e = steady_state_error(&sys, h);
            assert!(e < 1e-13, "system {i}, h {h}: {e:e}");
        }
    }
}

/// Harmonic hold: ω h_last a multiple of π on the shortened last step (0.85 = 3·0.25 +
/// 0.1, ω·0.1 = π): the hold is exact there too (to 1e-15, not `Diverged`).
#[test]
fn harmonic_hold_last_step_multiple_of_pi() {
    use vibration::integrate::{Fixed, Output, StateTransition};
    let s = MassSpringDamper::new(1.0, 0.4, 25.0).unwrap();
    let w = 10.0 * std::f64::consts::PI;
    let f = Harmonic::cosine(1.0, w).unwrap();
    let st = StateTransition::harmonic_hold(w).unwrap();
    let r = Simulation::new(&s, &f)
        .span(0.0, 0.85)
        .unwrap()
        .run(&Fixed::new(st, 0.25), Output::steps())
        .unwrap()
        .last()
        .unwrap();
    let exact = s.harmonic_response(f, 0.0, 0.0).unwrap().at(0.85).unwrap();
    assert!(
        r.t == 0.85 && (r.x - exact.x).abs() < 1e-15,
        "{r:?} vs {exact:?}"
    );
}

/// A sampled record stepped exactly with a first-order hold, to the end of the record:
/// the last step must evaluate the load at the last sample, not one ulp past it (where
/// the record is silent). Here `t₁₉₉₉ + h = 20.000000000000004 > 20`, so the driver must
/// end the last step exactly at t1; an evaluation past the record puts the last point off
/// by 1.5e-3 relative. The oracle is the exact Nigam–Jennings recurrence of the
/// structures module.
#[test]
fn exact_stepping_reaches_the_last_sample_of_a_record() {
    let s = MassSpringDamper::new(1.0, 0.4, 25.0).unwrap();
    let samples: Vec<f64> = (0..2001).map(|i| (i as f64 * 0.037).sin() + 0.3).collect();
    let record = GroundMotion::new(0.01, samples.clone()).unwrap();
    let nj = response_history(
        &record,
        std::f64::consts::TAU / 5.0,
        0.04,
        PeakSearch::Samples,
    )
    .unwrap();
    // u'' + 2ζω u' + ω² u = −a_g: the force on a unit mass is −a_g.
    let load = Sampled::uniform(0.0, 0.01, samples.iter().map(|a| -a).collect()).unwrap();
    let run = Simulation::new(&s, &load)
        .initial(0.0, 0.0)
        .span(0.0, record.duration())
        .unwrap()
        .run(
            &StateTransition::first_order_hold().with_step(0.01),
            Output::steps(),
        )
        .unwrap();
    let x = run.displacements();
    assert_eq!(x.len(), nj.displacement.len());
    let scale = nj.displacement.iter().fold(0.0_f64, |m, u| m.max(u.abs()));
    for (i, (a, b)) in x.iter().zip(&nj.displacement).enumerate() {
        assert!((a - b).abs() <= 1e-12 * scale, "sample {i}: {a} vs {b}");
    }
}

/// A plant under a digital controller, the zero-order hold's own use case ("a digital
/// controller's output"), written as a `LinearDynamics` whose load is the held command.
struct Plant<'a> {
    system: &'a MassSpringDamper<f64>,
    command: f64,
}

impl Dynamics<f64> for Plant<'_> {
    type Coords = f64;
    fn dof(&self) -> usize {
        1
    }
    fn zero_coords(&self) -> f64 {
        0.0
    }
    fn acceleration(&mut self, _t: f64, x: &f64, v: &f64, a: &mut f64) {
        self.system.acceleration(x, v, &self.command, a);
    }
    fn velocity_independent(&self) -> bool {
        false
    }
}

impl LinearDynamics<f64> for Plant<'_> {
    type System = MassSpringDamper<f64>;
    fn system(&self) -> &MassSpringDamper<f64> {
        self.system
    }
    fn load(&mut self, _t: f64, f: &mut f64) {
        *f = self.command;
    }
}

/// Stepped by hand (`Integrator::advance`), setting the command before each step, each
/// step reads its start load, so the new command acts on the step it is set for: one
/// workspace for the run gives the same states as a fresh workspace for every step (a
/// step that started from an end load kept from the step before would act every command
/// one step late).
#[test]
fn a_held_command_acts_on_the_step_it_is_set_for() {
    let s = MassSpringDamper::new(1.0, 0.2, 4.0).unwrap();
    let zoh = StateTransition::zero_order_hold();
    let h = 0.05;
    // The command sequence of a proportional-derivative controller, stepped twice: with
    // one workspace for the run, and with a fresh workspace for every step (nothing
    // carried between steps: the exact zero-order hold of each command).
    let run = |fresh_each_step: bool| {
        let mut d = Plant {
            system: &s,
            command: 0.0,
        };
        let mut ws = zoh.workspace(&d, h).unwrap();
        let mut st = State {
            t: 0.0,
            x: 1.0,
            v: 0.0,
            a: 0.0,
        };
        d.acceleration(0.0, &st.x, &st.v, &mut st.a);
        let mut xs = Vec::new();
        for k in 0..40 {
            d.command = -8.0 * st.x - 2.0 * st.v;
            if fresh_each_step {
                ws = zoh.workspace(&d, h).unwrap();
            }
            zoh.advance(&mut d, &mut ws, &mut st, h, (k + 1) as f64 * h);
            xs.push(st.x);
        }
        xs
    };
    let (kept, fresh) = (run(false), run(true));
    for (k, (a, b)) in kept.iter().zip(&fresh).enumerate() {
        assert!(
            (a - b).abs() <= 1e-14 * b.abs().max(1e-3),
            "step {k}: {a} with the run's workspace, {b} with a fresh one"
        );
    }
}

/// The same with the crate's own `Forced`: a run stepped by hand in two phases with two
/// loads (nothing, then a constant force from t = 0.5), one workspace for both (its type
/// does not depend on the load). The first step of the second phase starts from the
/// second load's value at 0.5, not from the first phase's end load (0): both runs end on
/// the step response to 4 N from t = 0.5, to 1e-14.
#[test]
fn a_workspace_does_not_carry_a_load_across_dynamics() {
    let s = MassSpringDamper::new(1.0, 0.2, 4.0).unwrap();
    let (off, on) = (Step::constant(0.0).unwrap(), Step::constant(4.0).unwrap());
    let zoh = StateTransition::zero_order_hold();
    let h = 0.05;
    let phases = |reuse: bool| {
        let mut d1 = Forced::new(&s, &off).unwrap();
        let mut d2 = Forced::new(&s, &on).unwrap();
        let mut ws = zoh.workspace(&d1, h).unwrap();
        let mut st = State {
            t: 0.0,
            x: 0.0,
            v: 0.0,
            a: 0.0,
        };
        for k in 0..10 {
            zoh.advance(&mut d1, &mut ws, &mut st, h, (k + 1) as f64 * h);
        }
        if !reuse {
            ws = zoh.workspace(&d2, h).unwrap();
        }
        for k in 10..20 {
            zoh.advance(&mut d2, &mut ws, &mut st, h, (k + 1) as f64 * h);
        }
        st.x
    };
    let (reused, fresh) = (phases(true), phases(false));
    // The exact answer: the step response to 4 N from t = 0.5, at t = 1.
    let exact = s.step_response(on).unwrap().at(0.5).unwrap().x;
    assert!((fresh - exact).abs() < 1e-14, "{fresh} vs {exact}");
    assert!(
        (reused - exact).abs() < 1e-14,
        "reused workspace: {reused}, exact {exact}"
    );
}

/// The driver's exact stepping (which carries each step's end load to the next step)
/// agrees with the closed forms, landing steps included: a first-order hold over a step
/// load switched on at 0.32, with a free response from x₀ = 0.1, to 1e-13 at t = 1.
#[test]
fn the_driver_carries_the_end_load_between_exact_steps() {
    let s = MassSpringDamper::new(1.0, 0.4, 25.0).unwrap();
    let f = Step::new(1.0, 0.32).unwrap();
    let foh = StateTransition::first_order_hold();
    let last_run = Simulation::new(&s, &f)
        .initial(0.1, 0.0)
        .span(0.0, 1.0)
        .unwrap()
        .run(
            &Fixed::new(foh, 0.01),
            Output::observe(&mut |_| Control::Continue),
        )
        .unwrap();
    let (last, _) = (last_run.last().unwrap(), last_run.stats());
    let exact_free: f64 = s.free_response(0.1, 0.0).unwrap().at(1.0).unwrap().x;
    let exact_step = s
        .step_response(Step::constant(1.0).unwrap())
        .unwrap()
        .at(1.0 - 0.32)
        .unwrap()
        .x;
    assert!((last.x - (exact_free + exact_step)).abs() < 1e-13);
}
