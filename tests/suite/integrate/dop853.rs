//! DOP853 (`DormandPrince853`) against the closed forms on the benchmark problem with
//! its time-dependent forcing: the end error scales with the tolerance over
//! 1e-4 … 1e-13, the seventh-order dense output matches between steps, events are
//! located to 1e-10 in t, declared discontinuities (a step load, a half-sine bump) are
//! stepped onto, f32 runs, bad settings are typed errors. With `--nocapture` it prints
//! the error-vs-tolerance table and ode_solvers' Dop853 on the same problem.

use serde_json::Value;
use vibration::forcing::{Bump, Harmonic, RoadInput, Step};
use vibration::integrate::Output;
use vibration::integrate::{
    Direction, Dop853, DormandPrince54, DormandPrince853, EmbeddedPair, Event, Simulation,
};
use vibration::{ClosedForm, MassSpringDamper, QuarterCar, QuarterCarParameters, VibrationError};

fn benchmark() -> (MassSpringDamper<f64>, Harmonic<f64>) {
    (
        MassSpringDamper::new(1.0, 0.4, 25.0).unwrap(),
        Harmonic::cosine(2.0, 4.5).unwrap(),
    )
}

/// |x − x_exact| + |v − v_exact|/ω₀ at the end of a DOP853 run of the benchmark problem
/// over [0, t1], and the run's counts.
fn end_error(tol: f64, t1: f64) -> (f64, vibration::integrate::Stats) {
    let (s, f) = benchmark();
    let exact = s.harmonic_response(f, 0.1, 0.0).unwrap().at(t1).unwrap();
    let run = Simulation::new(&s, &f)
        .initial(0.1, 0.0)
        .span(0.0, t1)
        .unwrap()
        .run(&DormandPrince853::new(tol, tol).unwrap(), Output::steps())
        .unwrap();
    let e = (run.last().unwrap().x - exact.x).abs() + (run.last().unwrap().v - exact.v).abs() / 5.0;
    (e, run.stats())
}

#[test]
fn error_scales_with_the_tolerance() {
    // The response is O(0.1) m; observed over [0, 20] s: error/tol between 0.3 and 0.9
    // for 1e-5 … 1e-12, 0.7 at 1e-4, and 1e-13 reaches the rounding floor (a few
    // 1e-14 after ~500 steps). The bound 3 tol (10 tol at 1e-13) leaves room for
    // platform rounding, not for a lost order: a wrong node (as in ode_solvers) is off
    // by 2e3 × tol and more.
    let mut errors = Vec::new();
    println!(
        "DOP853, benchmark problem, [0, 20] s: tol, error, error/tol, steps, rejected, evaluations"
    );
    for k in 4..=13 {
        let tol = 10f64.powi(-k);
        let (e, st) = end_error(tol, 20.0);
        println!(
            "{tol:.0e}  {e:.2e}  {:.2}  {}  {}  {}",
            e / tol,
            st.steps,
            st.rejected,
            st.evaluations
        );
        let bound = if k == 13 { 10.0 } else { 3.0 };
        assert!(e < bound * tol, "tol {tol:e}: error {e:e}");
        // Every accepted step costs 12 evaluations, a rejected one 11, plus the initial
        // acceleration and the initial-step probe: no dense output was needed.
        assert_eq!(st.evaluations, 2 + 12 * st.steps + 11 * st.rejected);
        errors.push(e);
    }
    // Proportional: 100× on the tolerance divides the error by at least 30 (observed
    // 60 … 200) down to 1e-12.
    for w in errors[..errors.len() - 1].windows(3) {
        assert!(w[0] / w[2] > 30.0, "{w:?}");
    }
}

#[test]
fn fewer_evaluations_than_dp54_at_tight_tolerances() {
    let (s, f) = benchmark();
    let exact = s
        .harmonic_response(f, 0.1, 0.0)
        .unwrap()
        .at(200.0)
        .unwrap()
        .x;
    for tol in [1e-8, 1e-10] {
        let mut sim = Simulation::new(&s, &f)
            .initial(0.1, 0.0)
            .span(0.0, 200.0)
            .unwrap();
        let a = sim
            .run(&DormandPrince54::new(tol, tol).unwrap(), Output::steps())
            .unwrap();
        let b = sim
            .run(&DormandPrince853::new(tol, tol).unwrap(), Output::steps())
            .unwrap();
        let (ea, eb) = (
            (a.last().unwrap().x - exact).abs(),
            (b.last().unwrap().x - exact).abs(),
        );
        println!(
            "tol {tol:e}, [0, 200] s: DP54 {:?} error {ea:.2e}; DOP853 {:?} error {eb:.2e}",
            a.stats(),
            b.stats()
        );
        // Observed: 3.3× (1e-8) and 4.7× (1e-10) fewer evaluations, at a smaller error.
        assert!(3 * b.stats().evaluations < a.stats().evaluations);
        assert!(eb < ea && eb < 2.0 * tol);
    }
}

/// ode_solvers' Dop853 on the same problem, for the record: printed, not asserted (its
/// stage nodes c₁₂ = c₁₃ = 0 instead of 1 make it wrong on time-dependent forcing).
#[test]
fn ode_solvers_dop853_for_comparison() {
    struct Oscillator;
    impl ode_solvers::System<f64, ode_solvers::Vector2<f64>> for Oscillator {
        fn system(
            &self,
            t: f64,
            y: &ode_solvers::Vector2<f64>,
            dy: &mut ode_solvers::Vector2<f64>,
        ) {
            dy[0] = y[1];
            dy[1] = 2.0 * (4.5 * t).cos() - 0.4 * y[1] - 25.0 * y[0];
        }
    }
    let (s, f) = benchmark();
    let exact = s.harmonic_response(f, 0.1, 0.0).unwrap().at(20.0).unwrap();
    for tol in [1e-6, 1e-8] {
        let mut o = ode_solvers::Dop853::from_param(
            Oscillator,
            0.0,
            20.0,
            0.0,
            ode_solvers::Vector2::new(0.1, 0.0),
            tol,
            tol,
            0.9,
            0.0,
            0.333,
            6.0,
            20.0,
            0.0,
            10_000_000,
            u32::MAX, // its stiffness detection fires on this problem otherwise
            ode_solvers::OutputType::Sparse,
        );
        let theirs = o.integrate().map(|st| {
            (
                format!("{st:?}"),
                (o.y_out().last().unwrap()[0] - exact.x).abs(),
            )
        });
        let (ours, st) = end_error(tol, 20.0);
        println!(
            "tol {tol:e}, [0, 20] s: ode_solvers Dop853 {theirs:?}; ours error {ours:.2e} {st:?}"
        );
        assert!(ours < 3.0 * tol);
    }
}

#[test]
fn dense_output_between_steps() {
    let (s, f) = benchmark();
    let exact = s.harmonic_response(f, 0.1, 0.0).unwrap();
    for tol in [1e-6, 1e-9, 1e-12] {
        let dop = DormandPrince853::new(tol, tol).unwrap();
        let times: Vec<f64> = (0..=2000)
            .map(|i| 0.01 * i as f64 + 1e-3 * (i % 7) as f64)
            .filter(|&t| t <= 20.0)
            .collect();
        let run = Simulation::new(&s, &f)
            .initial(0.1, 0.0)
            .span(0.0, 20.0)
            .unwrap()
            .run(&dop, Output::at(&times))
            .unwrap();
        assert_eq!(run.len(), times.len());
        let st = run.stats();
        if tol > 1e-10 {
            assert!(
                st.steps < times.len() / 5,
                "most outputs fall between steps"
            );
        }
        // The three dense stages only for the steps an output falls in (here all of
        // them but none of the rejected attempts), and one acceleration per output time
        // between steps (every one but those that coincide with a step's end: at most
        // one a step, and t = 0).
        let base = 2 + 12 * st.steps + 11 * st.rejected;
        let between = (times.len() - st.steps - 1)..=times.len();
        let dense = st.evaluations - base;
        assert!(
            (1..=3 * st.steps).any(|k| dense.checked_sub(k).is_some_and(|e| between.contains(&e))),
            "{st:?}"
        );
        let worst = run
            .times()
            .iter()
            .zip(run.displacements())
            .zip(run.velocities())
            .map(|((&t, x), v)| {
                let e = exact.at(t).unwrap();
                (x - e.x).abs().max((v - e.v).abs() / 5.0)
            })
            .fold(0.0, f64::max);
        // Observed worst (between steps, over 2000 points): 0.5, 0.6 and 1.5 × tol.
        println!(
            "tol {tol:e}: dense output worst error {worst:.2e} ({:.2} tol), {st:?}",
            worst / tol
        );
        assert!(
            worst < 5.0 * tol,
            "tol {tol:e}: dense output error {worst:e}"
        );
    }
}

#[test]
fn dense_output_is_seventh_order() {
    // One step of h from x = cos t: the dense output's error at θ = 0.37 falls as h⁸
    // (local error of a seventh-order continuous extension): halving h divides it by
    // ~256. Two fixed-size steps through the pair by hand.
    use vibration::integrate::{Forced, State};
    let s = MassSpringDamper::new(1.0, 0.0, 1.0).unwrap();
    let f = Step::constant(0.0).unwrap();
    let method = DormandPrince853::new(1.0, 1.0).unwrap();
    let err = |h: f64| {
        let mut d = Forced::new(&s, &f).unwrap();
        let mut ws = Dop853.workspace(&method, &d).unwrap();
        let mut st = State {
            t: 0.0,
            x: 1.0,
            v: 0.0,
            a: -1.0,
        };
        Dop853.attempt(&method, &mut d, &mut ws, &st, h, h);
        Dop853.accept(&mut d, &mut ws, &mut st, h, h);
        st.t = h;
        let (mut x, mut v) = (0.0, 0.0);
        let t = 0.37 * h;
        Dop853.dense(&mut d, &mut ws, &st, t, &mut x, &mut v);
        (x - t.cos()).abs().max((v + t.sin()).abs())
    };
    let (e1, e2) = (err(0.8), err(0.4));
    println!(
        "dense local error h = 0.8: {e1:.3e}, h = 0.4: {e2:.3e}, ratio {:.1}",
        e1 / e2
    );
    assert!(e1 / e2 > 180.0 && e1 / e2 < 360.0, "ratio {}", e1 / e2);
}

#[test]
fn events_located_to_1e10() {
    // x = 0.3 cos(2t): zero crossings at (2k + 1)π/4, peaks at kπ.
    let s = MassSpringDamper::new(1.0, 0.0, 4.0).unwrap();
    let f = Step::constant(0.0).unwrap();
    let dop = DormandPrince853::new(1e-11, 1e-12).unwrap();
    let events = [
        Event::zero_crossing(0, Direction::Either),
        Event::peak(0),
        Event::threshold(0, 0.15, Direction::Rising),
    ];
    let hits_run = Simulation::new(&s, &f)
        .initial(0.3, 0.0)
        .span(0.0, 10.0)
        .unwrap()
        .run(&dop, Output::steps().with_events(&events))
        .unwrap();
    let hits = hits_run.events().to_vec();
    let pi = std::f64::consts::PI;
    let (mut zeros, mut peaks, mut rises, mut worst) = (0, 0, 0, 0.0_f64);
    for h in &hits {
        let t = h.state.t;
        let want = match h.index {
            0 => {
                zeros += 1;
                (2.0 * (zeros as f64) - 1.0) * pi / 4.0
            }
            1 => {
                peaks += 1;
                peaks as f64 * pi
            }
            _ => {
                rises += 1;
                (rises as f64) * pi - pi / 6.0 // cos 2t = ½ rising: 2t = 2kπ − π/3
            }
        };
        worst = worst.max((t - want).abs());
        assert!(
            (t - want).abs() < 1e-10,
            "event {} at {t}, expected {want}",
            h.index
        );
    }
    println!("DOP853 events: worst location error {worst:.2e} s");
    assert_eq!((zeros, peaks, rises), (6, 3, 3));
    // Terminal: the run ends at the event.
    let stop = [Event::threshold(0, -0.2, Direction::Falling).terminal()];
    let run = Simulation::new(&s, &f)
        .initial(0.3, 0.0)
        .span(0.0, 10.0)
        .unwrap()
        .run(&dop, Output::steps().with_events(&stop))
        .unwrap();
    let hits = run.events().to_vec();
    let want = (-2.0_f64 / 3.0).acos() / 2.0;
    assert_eq!(hits.len(), 1);
    assert!(
        (run.last().unwrap().t - want).abs() < 1e-10 && (run.last().unwrap().x + 0.2).abs() < 1e-11
    );
    assert!(run.stats().stopped);
}

#[test]
fn a_step_load_mid_span() {
    let s = MassSpringDamper::new(1.0, 0.4, 25.0).unwrap();
    let (t_on, f0) = (1.2345_f64, 3.0_f64);
    let step = Step::new(f0, t_on).unwrap();
    let unit = s.step_response(Step::constant(f0).unwrap()).unwrap();
    for tol in [1e-8, 1e-12] {
        let run = Simulation::new(&s, &step)
            .span(0.0, 5.0)
            .unwrap()
            .run(&DormandPrince853::new(tol, tol).unwrap(), Output::steps())
            .unwrap();
        let k = run
            .times()
            .iter()
            .position(|&t| t == t_on)
            .expect("a step ends at t_on");
        // The recorded acceleration there is the one after the jump: F₀/m at rest.
        assert!((run.accelerations()[k] - f0).abs() < 1e-9);
        let worst = run
            .times()
            .iter()
            .zip(run.displacements())
            .filter(|(t, _)| **t > t_on)
            .map(|(&t, &x)| (x - unit.at(t - t_on).unwrap().x).abs())
            .fold(0.0, f64::max);
        println!(
            "step load, tol {tol:e}: worst error {worst:.2e}, {:?}",
            run.stats()
        );
        // The step response is O(0.12) m: observed 0.1 … 0.6 tol.
        assert!(worst < 3.0 * tol, "tol {tol:e}: {worst:e}");
    }
}

struct Row {
    t: f64,
    want: [f64; 4], // zs, zu, vs, vu
    tol: [f64; 2],  // z, v
}

/// A car, its bump and its reference rows.
type Car = (QuarterCar<f64>, Bump<f64>, Vec<Row>);

/// The quarter cars of `tests/data/reference/quarter_car_bump.jsonl` (50-digit rows).
fn bump_cars() -> Vec<Car> {
    let text = include_str!("../../data/reference/quarter_car_bump.jsonl");
    let mut out: Vec<(Vec<f64>, Car)> = Vec::new();
    for line in text.lines().filter(|l| !l.trim().is_empty()) {
        let r: Value = serde_json::from_str(line).unwrap();
        let g = |k: &str| r[k].as_f64().unwrap();
        let key: Vec<f64> = ["ms", "mu", "ks", "cs", "kt", "h", "L", "V"]
            .map(g)
            .to_vec();
        let row = Row {
            t: g("t"),
            want: ["zs", "zu", "vs", "vu"].map(g),
            tol: ["z", "v"].map(|k| r["tol"][k].as_f64().unwrap()),
        };
        if let Some((_, c)) = out.iter_mut().find(|c| c.0 == key) {
            c.2.push(row);
            continue;
        }
        let car = QuarterCar::new(QuarterCarParameters {
            sprung_mass: key[0],
            unsprung_mass: key[1],
            suspension_stiffness: key[2],
            suspension_damping: key[3],
            tyre_stiffness: key[4],
            tyre_damping: 0.0,
        })
        .unwrap();
        let bump = Bump::half_sine(key[5], key[6], key[7]).unwrap();
        out.push((key, (car, bump, vec![row])));
    }
    out.into_iter()
        .map(|(_, (c, b, mut rows))| {
            rows.sort_by(|a, b| a.t.total_cmp(&b.t));
            (c, b, rows)
        })
        .collect()
}

#[test]
fn a_half_sine_bump_against_the_reference_rows() {
    // One run per car; the bump's end (where the road's slope jumps) is a declared
    // discontinuity, the rows come from the dense output. rtol = 1e-11, atol = 1e-13
    // (m, m/s): within the rows' own tolerances.
    let dop = DormandPrince853::new(1e-11, 1e-13).unwrap();
    let mut worst = 0.0_f64;
    for (car, bump, rows) in bump_cars() {
        let road = RoadInput::new(&car, bump);
        let times: Vec<f64> = rows.iter().map(|r| r.t).collect();
        let run = Simulation::new(&car, &road)
            .span(0.0, 3.0)
            .unwrap()
            .run(&dop, Output::at(&times))
            .unwrap();
        // DOP853's controller (growth up to 6×, no PI term) rejects more than DOPRI5's:
        // observed up to 55 of 421 steps here, as on smooth problems at loose
        // tolerances (29 of 87 on the benchmark problem at 1e-6).
        assert!(
            run.stats().rejected <= run.stats().steps / 5 + 5,
            "{:?}",
            run.stats()
        );
        for (i, r) in rows.iter().enumerate() {
            let (x, v) = (run.displacements()[i], run.velocities()[i]);
            let got = [x[0], x[1], v[0], v[1]];
            for (k, (g, w)) in got.iter().zip(r.want).enumerate() {
                worst = worst.max((g - w).abs() / r.tol[k / 2]);
            }
        }
    }
    println!("DOP853 on the bump rows: worst error {worst:.3} × tol");
    assert!(worst <= 1.0, "worst error {worst:.3} × tol");
}

#[test]
fn f32_and_component_tolerances() {
    let s = MassSpringDamper::<f32>::new(1.0, 0.4, 25.0).unwrap();
    let f = Harmonic::cosine(2.0_f32, 4.5).unwrap();
    let exact = s
        .harmonic_response(f, 0.1, 0.0)
        .unwrap()
        .at(10.0)
        .unwrap()
        .x;
    let run = Simulation::new(&s, &f)
        .initial(0.1, 0.0)
        .span(0.0, 10.0)
        .unwrap()
        .run(
            &DormandPrince853::new(1e-5_f32, 1e-6).unwrap(),
            Output::steps(),
        )
        .unwrap();
    // f32: rounding of ~100 steps at ε = 1.2e-7 on a response of 0.1: a few 1e-6.
    assert!(
        (run.last().unwrap().x - exact).abs() < 2e-5,
        "{} vs {exact}",
        run.last().unwrap().x
    );
    let (s, f) = benchmark();
    let loose_v = DormandPrince853::new(1e-9, 1e-9)
        .unwrap()
        .with_component_atol(vec![1e-9, 1e-3])
        .unwrap();
    let tight = DormandPrince853::new(1e-9, 1e-9).unwrap();
    let mut sim = Simulation::new(&s, &f).span(0.0, 10.0).unwrap();
    let a = sim.run(&loose_v, Output::steps()).unwrap().stats();
    let b = sim.run(&tight, Output::steps()).unwrap().stats();
    assert!(a.steps < b.steps, "{a:?} vs {b:?}");
}

#[test]
fn bad_settings_are_typed_errors() {
    let (s, f) = benchmark();
    for (r, a) in [
        (0.0, 1e-6),
        (1e-6, -1.0),
        (f64::NAN, 1e-6),
        (1e-6, f64::INFINITY),
    ] {
        assert!(matches!(
            DormandPrince853::new(r, a),
            Err(VibrationError::InvalidTolerance { .. })
        ));
    }
    let base = || DormandPrince853::new(1e-12, 1e-12).unwrap();
    assert!(matches!(
        base().with_step_bounds(-1.0, 1.0),
        Err(VibrationError::InvalidStep { .. })
    ));
    assert!(matches!(
        base().with_initial_step(0.0),
        Err(VibrationError::InvalidStep { .. })
    ));
    let mut sim = Simulation::new(&s, &f).span(0.0, 100.0).unwrap();
    let err = sim
        .run(&base().with_max_steps(50), Output::steps())
        .unwrap_err();
    assert!(
        matches!(err, VibrationError::MaxStepsExceeded { steps: 50, t } if t > 0.0 && t < 100.0),
        "{err:?}"
    );
    let err = sim
        .run(&base().with_step_bounds(1.0, 2.0).unwrap(), Output::steps())
        .unwrap_err();
    assert!(
        matches!(err, VibrationError::StepSizeUnderflow { t, .. } if t >= 0.0),
        "{err:?}"
    );
    let err = sim
        .run(
            &base().with_component_atol(vec![1e-6; 3]).unwrap(),
            Output::steps(),
        )
        .unwrap_err();
    assert_eq!(
        err,
        VibrationError::StateSize {
            expected: 2,
            got: 3
        }
    );
    assert!(matches!(
        sim.run(&base(), Output::at(&[200.0])),
        Err(VibrationError::OutsideSpan { .. })
    ));
    // A step bound is honoured.
    let run = Simulation::new(&s, &f)
        .span(0.0, 10.0)
        .unwrap()
        .run(
            &base().with_step_bounds(0.0, 0.01).unwrap(),
            Output::steps(),
        )
        .unwrap();
    assert!(run.times().windows(2).all(|w| w[1] - w[0] <= 0.01 + 1e-15));
}
