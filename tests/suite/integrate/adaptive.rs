//! Dormand–Prince 5(4) against the closed forms: the error scales with the tolerance
//! over 1e-4 … 1e-12, the dense output matches between steps, events are located to
//! 1e-10 in t, declared discontinuities are stepped onto, bad input is a typed error.

use crate::integrate::stability::diag_system;
use vibration::forcing::{self as fc, Harmonic, Step, from_fn};
use vibration::integrate::{Direction, DormandPrince54, Event, Output, Simulation};
use vibration::{ChainLink, ClosedForm, MassSpringDamper, MdofSystem, VibrationError};

fn benchmark() -> (MassSpringDamper<f64>, Harmonic<f64>) {
    (
        MassSpringDamper::new(1.0, 0.4, 25.0).unwrap(),
        Harmonic::cosine(2.0, 4.5).unwrap(),
    )
}

#[test]
fn error_scales_with_the_tolerance() {
    let (s, f) = benchmark();
    let exact = s.harmonic_response(f, 0.1, 0.0).unwrap().at(20.0).unwrap();
    let mut last = f64::INFINITY;
    for k in [4, 6, 8, 10, 12] {
        let tol = 10f64.powi(-k);
        let dp = DormandPrince54::new(tol, tol).unwrap();
        let run = Simulation::new(&s, &f)
            .initial(0.1, 0.0)
            .span(0.0, 20.0)
            .unwrap()
            .run(&dp, Output::steps())
            .unwrap();
        let e =
            (run.last().unwrap().x - exact.x).abs() + (run.last().unwrap().v - exact.v).abs() / 5.0;
        // The response is O(0.5 m); the global error stays within 30 tol of it, and
        // falls by at least 10× for every 100× on the tolerance.
        assert!(e < 30.0 * tol, "tol {tol:e}: error {e:e}");
        assert!(e < last / 10.0, "tol {tol:e}: error {e:e} after {last:e}");
        last = e;
    }
}

#[test]
fn dense_output_between_steps() {
    let (s, f) = benchmark();
    let exact = s.harmonic_response(f, 0.1, 0.0).unwrap();
    for tol in [1e-6, 1e-9] {
        let dp = DormandPrince54::new(tol, tol).unwrap();
        let times: Vec<f64> = (0..=2000)
            .map(|i| 0.01 * i as f64 + 1e-3 * (i % 7) as f64)
            .filter(|&t| t <= 20.0)
            .collect();
        let run = Simulation::new(&s, &f)
            .initial(0.1, 0.0)
            .span(0.0, 20.0)
            .unwrap()
            .run(&dp, Output::at(&times))
            .unwrap();
        assert_eq!(run.len(), times.len());
        if tol == 1e-6 {
            assert!(
                run.stats().steps < times.len() / 5,
                "most outputs fall between steps"
            );
        }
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
        assert!(
            worst < 30.0 * tol,
            "tol {tol:e}: dense output error {worst:e}"
        );
    }
}

#[test]
fn events_located_to_1e10() {
    // x = 0.3 cos(2t): zero crossings at (2k + 1)π/4, peaks at kπ.
    let s = MassSpringDamper::new(1.0, 0.0, 4.0).unwrap();
    let f = Step::constant(0.0).unwrap();
    let dp = DormandPrince54::new(1e-11, 1e-12).unwrap();
    let events = [
        Event::zero_crossing(0, Direction::Either),
        Event::peak(0),
        Event::threshold(0, 0.15, Direction::Rising),
    ];
    let hits_run = Simulation::new(&s, &f)
        .initial(0.3, 0.0)
        .span(0.0, 10.0)
        .unwrap()
        .run(&dp, Output::steps().with_events(&events))
        .unwrap();
    let hits = hits_run.events().to_vec();
    let pi = std::f64::consts::PI;
    let (mut zeros, mut peaks, mut rises) = (0, 0, 0);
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
                (rises as f64) * pi - pi / 6.0
            } // cos 2t = ½ rising: 2t = 2kπ − π/3
        };
        assert!(
            (t - want).abs() < 1e-10,
            "event {} at {t}, expected {want}",
            h.index
        );
    }
    assert_eq!((zeros, peaks, rises), (6, 3, 3));
    // Terminal: the run ends at the event.
    let stop = [Event::threshold(0, -0.2, Direction::Falling).terminal()];
    let run = Simulation::new(&s, &f)
        .initial(0.3, 0.0)
        .span(0.0, 10.0)
        .unwrap()
        .run(&dp, Output::steps().with_events(&stop))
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
fn steps_land_on_declared_discontinuities() {
    let s = MassSpringDamper::new(1.0, 0.4, 25.0).unwrap();
    let (t_on, f0) = (1.2345_f64, 3.0_f64);
    let step = Step::new(f0, t_on).unwrap();
    let dp = DormandPrince54::new(1e-10, 1e-10).unwrap();
    let run = Simulation::new(&s, &step)
        .span(0.0, 5.0)
        .unwrap()
        .run(&dp, Output::steps())
        .unwrap();
    assert!(run.times().contains(&t_on), "a step ends at the switch-on");
    // The closed form: the response to a step at t_on is the unit step response shifted.
    let unit = s.step_response(Step::constant(f0).unwrap()).unwrap();
    let want = unit.at(5.0 - t_on).unwrap().x;
    assert!(
        (run.last().unwrap().x - want).abs() < 1e-9,
        "{} vs {want}",
        run.last().unwrap().x
    );
    // The same input as an opaque closure: the integrator must find the jump itself.
    let blind = from_fn(|t: f64| if t >= t_on { f0 } else { 0.0 });
    let blind_run = Simulation::new(&s, &blind)
        .span(0.0, 5.0)
        .unwrap()
        .run(&dp, Output::steps())
        .unwrap();
    assert!(
        run.stats().rejected + 3 <= blind_run.stats().rejected,
        "{:?} vs {:?}",
        run.stats(),
        blind_run.stats()
    );
}

#[test]
fn bad_input_is_a_typed_error() {
    let (s, f) = benchmark();
    for (r, a) in [
        (0.0, 1e-6),
        (1e-6, -1.0),
        (f64::NAN, 1e-6),
        (1e-6, f64::INFINITY),
    ] {
        assert!(matches!(
            DormandPrince54::new(r, a),
            Err(VibrationError::InvalidTolerance { .. })
        ));
    }
    let dp = DormandPrince54::new(1e-12, 1e-12)
        .unwrap()
        .with_max_steps(50);
    let err = Simulation::new(&s, &f)
        .span(0.0, 100.0)
        .unwrap()
        .run(&dp, Output::steps())
        .unwrap_err();
    assert!(
        matches!(err, VibrationError::MaxStepsExceeded { steps: 50, t } if t > 0.0 && t < 100.0)
    );
    let dp = DormandPrince54::new(1e-12, 1e-12)
        .unwrap()
        .with_step_bounds(0.1, 1.0)
        .unwrap();
    let err = Simulation::new(&s, &f)
        .span(0.0, 100.0)
        .unwrap()
        .run(&dp, Output::steps())
        .unwrap_err();
    assert!(matches!(err, VibrationError::StepSizeUnderflow { t, .. } if t >= 0.0));
    let dp = DormandPrince54::new(1e-6, 1e-6)
        .unwrap()
        .with_component_atol(vec![1e-6; 3])
        .unwrap();
    let err = Simulation::new(&s, &f)
        .span(0.0, 1.0)
        .unwrap()
        .run(&dp, Output::steps())
        .unwrap_err();
    assert_eq!(
        err,
        VibrationError::StateSize {
            expected: 2,
            got: 3
        }
    );
    assert!(matches!(
        Simulation::new(&s, &f).span(0.0, 1.0).unwrap().run(
            &DormandPrince54::new(1e-6, 1e-6).unwrap(),
            Output::at(&[2.0])
        ),
        Err(VibrationError::OutsideSpan { .. })
    ));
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
    let dp = DormandPrince54::new(1e-5_f32, 1e-6).unwrap();
    let run = Simulation::new(&s, &f)
        .initial(0.1, 0.0)
        .span(0.0, 10.0)
        .unwrap()
        .run(&dp, Output::steps())
        .unwrap();
    assert!(
        (run.last().unwrap().x - exact).abs() < 1e-4,
        "{} vs {exact}",
        run.last().unwrap().x
    );
    let (s, f) = benchmark();
    let loose_v = DormandPrince54::new(1e-9, 1e-9)
        .unwrap()
        .with_component_atol(vec![1e-9, 1e-3])
        .unwrap();
    let tight = DormandPrince54::new(1e-9, 1e-9).unwrap();
    let a = Simulation::new(&s, &f)
        .span(0.0, 10.0)
        .unwrap()
        .run(&loose_v, Output::steps())
        .unwrap()
        .stats();
    let b = Simulation::new(&s, &f)
        .span(0.0, 10.0)
        .unwrap()
        .run(&tight, Output::steps())
        .unwrap()
        .stats();
    assert!(a.steps <= b.steps, "{a:?} vs {b:?}");
}

/// A sign change that comes and goes within one step is found: `sin(200 t)` on a slow
/// system has 63 zeros in (0, 1], each located to a few ulps of t, by both pairs (the
/// step's ends alone found 1 of them); the default 10 points find more than the ends.
#[test]
fn events_between_the_ends_of_a_step() {
    use vibration::integrate::{Direction, DormandPrince853, Event};
    let s = MassSpringDamper::new(1.0, 0.0, 1.0).unwrap();
    let f = Step::constant(0.0).unwrap();
    // The steps here are about 0.1 s long, the zeros 0.0157 s apart: 100 interior
    // points check every 1 ms.
    let fast = |dir| {
        Event::new(|t: f64, _: &[f64], _: &[f64]| (200.0 * t).sin(), dir).with_interior_points(100)
    };
    let mut sim = Simulation::new(&s, &f)
        .initial(1.0, 0.0)
        .span(0.0, 1.0)
        .unwrap();
    let dp = DormandPrince54::new(1e-8, 1e-8).unwrap();
    let dop = DormandPrince853::new(1e-8, 1e-8).unwrap();
    let runs = [
        sim.run(
            &dp,
            Output::steps().with_events(&[fast(Direction::Either), fast(Direction::Rising)]),
        ),
        sim.run(
            &dop,
            Output::steps().with_events(&[fast(Direction::Either), fast(Direction::Rising)]),
        ),
    ];
    for r in runs {
        let run = r.unwrap();
        let hits = run.events().to_vec();
        assert!(run.stats().steps < 40, "steps {}", run.stats().steps);
        let either: Vec<f64> = hits
            .iter()
            .filter(|h| h.index == 0)
            .map(|h| h.state.t)
            .collect();
        let rising: Vec<f64> = hits
            .iter()
            .filter(|h| h.index == 1)
            .map(|h| h.state.t)
            .collect();
        assert_eq!(either.len(), 63);
        for (k, t) in either.iter().enumerate() {
            let want = (k + 1) as f64 * std::f64::consts::PI / 200.0;
            assert!((t - want).abs() < 1e-14, "zero {k}: {t} vs {want}");
        }
        // Rising: sin(200 t) rises through 0 at t = 2kπ/200.
        assert_eq!(rising.len(), 31);
        assert!(
            rising
                .iter()
                .zip(either.iter().skip(1).step_by(2))
                .all(|(a, b)| a == b)
        );
        // In time order.
        assert!(hits.windows(2).all(|w| w[0].state.t <= w[1].state.t));
    }
    let g = |t: f64, _: &[f64], _: &[f64]| (200.0 * t).sin();
    let mut count = |e: Event<'_, f64>| {
        sim.run(&dp, Output::steps().with_events(&[e]))
            .unwrap()
            .events()
            .len()
    };
    let (ends, default) = (
        count(Event::new(g, Direction::Either).with_interior_points(0)),
        count(Event::new(g, Direction::Either)),
    );
    assert!(ends < 15 && default > ends, "{ends} {default}");
}

/// The pairs' stable steps from their stability polynomials, and a stiff run flagged
/// in its stats (a 1000 rad/s mode the load barely excites pins DP5(4) at its limit).
#[test]
fn stiff_runs_are_flagged() {
    use vibration::integrate::{Dop853, Dopri5, DormandPrince853, EmbeddedPair};
    let dp_w = <Dopri5 as EmbeddedPair<f64>>::stable_step(&Dopri5, 1.0, 0.0).unwrap();
    let dp_c = <Dopri5 as EmbeddedPair<f64>>::stable_step(&Dopri5, 0.0, 1.0).unwrap();
    let dop_w = <Dop853 as EmbeddedPair<f64>>::stable_step(&Dop853, 1.0, 0.0).unwrap();
    let dop_c = <Dop853 as EmbeddedPair<f64>>::stable_step(&Dop853, 0.0, 1.0).unwrap();
    // DOPRI5 (R(z) = Σ_{k≤5} zᵏ/k! + z⁶/600): −3.3066 on the real axis; on the
    // imaginary axis |R(iy)| passes 1 at y = 0.9972 (|R(i)| − 1 = 1.4e-6, numpy).
    // DOP853: −6.39 on the real axis, ±5.96 on the imaginary one.
    assert!(
        (dp_c - 3.306_568).abs() < 1e-6 && (dp_w - 0.997_189).abs() < 1e-6,
        "{dp_w} {dp_c}"
    );
    assert!(
        (dop_c - 6.3937).abs() < 1e-3 && (dop_w - 5.9604).abs() < 1e-3,
        "{dop_w} {dop_c}"
    );
    let links = [
        ChainLink {
            mass: 1.0,
            stiffness: 1.0,
            damping: 0.0,
        },
        ChainLink {
            mass: 0.01,
            stiffness: 1e4,
            damping: 0.0,
        },
    ];
    let chain = MdofSystem::chain(&links).unwrap();
    let f = vibration::forcing::AtDof::new(2, 0, Harmonic::cosine(1.0, 0.5).unwrap()).unwrap();
    let mut sim = Simulation::new(&chain, &f).span(0.0, 5.0).unwrap();
    for run in [
        sim.run(&DormandPrince54::new(1e-5, 1e-5).unwrap(), Output::steps())
            .unwrap(),
        sim.run(&DormandPrince853::new(1e-5, 1e-5).unwrap(), Output::steps())
            .unwrap(),
    ] {
        let st = run.stats();
        assert!(
            st.stiff() && st.stability_limited > st.steps * 3 / 4,
            "{st:?}"
        );
    }
    // A non-stiff run is not flagged.
    let s = MassSpringDamper::new(1.0, 0.4, 25.0).unwrap();
    let g = Harmonic::cosine(2.0, 4.5).unwrap();
    let run = Simulation::new(&s, &g)
        .span(0.0, 10.0)
        .unwrap()
        .run(&DormandPrince54::new(1e-8, 1e-8).unwrap(), Output::steps())
        .unwrap();
    assert_eq!(run.stats().stability_limited, 0);
}

/// An event function that turns NaN is an error, not an event never reported.
#[test]
fn nan_event_function_is_an_error() {
    let s = MassSpringDamper::new(1.0, 0.4, 25.0).unwrap();
    let f = Harmonic::cosine(2.0, 4.5).unwrap();
    let ev = [Event::new(
        |t: f64, x: &[f64], _: &[f64]| if t > 1.0 { f64::NAN } else { x[0] },
        Direction::Either,
    )];
    let r = Simulation::new(&s, &f)
        .initial(0.1, 0.0)
        .span(0.0, 10.0)
        .unwrap()
        .run(
            &crate::integrate::dopri5_at(1e-8),
            Output::steps().with_events(&ev),
        );
    match &r {
        Ok(run) => println!(
            "Ok with {} hits (all before t = 1: {})",
            run.events().len(),
            run.events().iter().all(|h| h.state.t <= 1.0)
        ),
        Err(e) => println!("Err {e:?}"),
    }
    assert!(r.is_err(), "a NaN event function was silently ignored");
}

/// Two events in one step, one terminal (time order, the run ends there); an event
/// exactly at t1 (found there); one at t0 (not a crossing).
#[test]
fn events_in_one_step_at_t1_and_at_t0() {
    let s = MassSpringDamper::new(1.0, 0.4, 25.0).unwrap();
    let f = Harmonic::cosine(2.0, 4.5).unwrap();
    let mut sim = Simulation::new(&s, &f)
        .initial(0.1, 0.0)
        .span(0.0, 1.0)
        .unwrap();
    let ev = [
        Event::new(
            |t: f64, _: &[f64], _: &[f64]| t - 0.50000001,
            Direction::Rising,
        )
        .terminal(),
        Event::new(|t: f64, _: &[f64], _: &[f64]| t - 0.5, Direction::Rising),
        Event::new(|t: f64, _: &[f64], _: &[f64]| t - 1.0, Direction::Rising),
        Event::new(|t: f64, _: &[f64], _: &[f64]| t, Direction::Rising),
    ];
    let run = sim
        .run(
            &crate::integrate::dop853_at(1e-6),
            Output::steps().with_events(&ev),
        )
        .unwrap();
    let hits = run.events().to_vec();
    for h in &hits {
        println!("event {} at {:.17}", h.index, h.state.t);
    }
    println!(
        "last t {} stopped {}",
        run.last().unwrap().t,
        run.stats().stopped
    );
    assert_eq!(hits.iter().map(|h| h.index).collect::<Vec<_>>(), vec![1, 0]);
    assert!(run.stats().stopped && (run.last().unwrap().t - 0.50000001).abs() < 1e-12);
    let hits_run = sim
        .run(
            &crate::integrate::dop853_at(1e-6),
            Output::steps().with_events(&ev[2..]),
        )
        .unwrap();
    let hits = hits_run.events().to_vec();
    let found: Vec<_> = hits.iter().map(|h| (h.index, h.state.t)).collect();
    assert_eq!(found, vec![(0, 1.0)]);
}

/// The automatic (or given) initial step is kept within the step bounds: a run from rest
/// whose unbounded first step is below 1e-3 succeeds with h_min = 1e-3.
#[test]
fn the_initial_step_is_kept_within_the_step_bounds() {
    let s = MassSpringDamper::new(1.0, 0.4, 25.0).unwrap();
    let f = Harmonic::cosine(2.0, 4.5).unwrap();
    let free = crate::integrate::dopri5_at(1e-8);
    let run = Simulation::new(&s, &f)
        .span(0.0, 10.0)
        .unwrap()
        .run(&free, Output::steps())
        .unwrap();
    let hmin_seen = run
        .times()
        .windows(2)
        .map(|w| w[1] - w[0])
        .fold(f64::MAX, f64::min);
    let bounded = crate::integrate::dopri5_at(1e-8)
        .with_step_bounds(1e-3, 1.0)
        .unwrap();
    let r = Simulation::new(&s, &f)
        .span(0.0, 10.0)
        .unwrap()
        .run(&bounded, Output::steps());
    println!(
        "first step unbounded {:e}, smallest step {hmin_seen:e}; with h_min 1e-3: {:?}",
        run.times()[1],
        r.as_ref().map(|r| r.stats()).err()
    );
    assert!(r.is_ok());
}

/// A run held back by the fastest damping rate counts as stability-limited, not only
/// one held back by the highest undamped mode: a large damper on a soft DOF (c = 1e5,
/// λ ≈ −1e5) pins DOPRI5 at h ≈ 3.3e-5 (tens of thousands of steps for 1 s, where half
/// the stable step of the ω = 100 mode is 5e-3), and the run is flagged `stiff()`.
#[test]
fn a_run_stiff_through_its_damping_is_flagged_stiff() {
    let sys = diag_system(&[1e4, 1.0], &[0.0, 1e5]);
    let f = fc::Influence::new(vec![1.0, 1.0], Harmonic::cosine(1.0, 0.5).unwrap()).unwrap();
    let dp = vibration::integrate::DormandPrince54::new(1e-5, 1e-5).unwrap();
    let run = Simulation::new(&sys, &f)
        .span(0.0, 1.0)
        .unwrap()
        .run(&dp, Output::steps())
        .unwrap();
    let st = run.stats();
    // Stability-limited by construction: an accuracy-limited run of this smooth
    // response takes a few hundred steps.
    assert!(st.steps > 10_000, "{st:?}");
    assert!(
        st.stiff(),
        "{} steps, {} counted limited: {st:?}",
        st.steps,
        st.stability_limited
    );
}

/// The converse: an undamped SDOF at a loose tolerance takes accuracy-limited steps
/// longer than half of DOPRI5's stable step (ω h ≤ 0.997), and is not flagged stiff; a
/// single-mode problem cannot be stiff (an implicit method needs the same steps for the
/// same accuracy).
#[test]
fn a_one_mode_run_at_loose_tolerance_is_not_stiff() {
    let s = MassSpringDamper::new(1.0, 0.0, 1.0).unwrap();
    let f = Harmonic::cosine(1.0, 0.3).unwrap();
    let dp = vibration::integrate::DormandPrince54::new(1e-3, 1e-3).unwrap();
    let run = Simulation::new(&s, &f)
        .initial(1.0, 0.0)
        .span(0.0, 100.0)
        .unwrap()
        .run(&dp, Output::steps())
        .unwrap();
    let st = run.stats();
    assert!(!st.stiff(), "{st:?}");
}

/// `with_interior_points(usize::MAX)` is refused (or clamped) with an error, or runs and
/// finds every crossing; it does not panic or overflow the count of checked points (which
/// would skip every check).
#[test]
fn interior_points_at_usize_max_is_not_a_panic() {
    use vibration::integrate::{Direction, DormandPrince54, Event, Output};
    let s = MassSpringDamper::new(1.0, 0.0, 1.0).unwrap();
    let f = Step::constant(0.0).unwrap();
    let dp = DormandPrince54::new(1e-8, 1e-8).unwrap();
    let r = std::panic::catch_unwind(|| {
        let e = [Event::zero_crossing(0, Direction::Either).with_interior_points(usize::MAX)];
        Simulation::new(&s, &f)
            .initial(1.0, 0.0)
            .span(0.0, 10.0)
            .unwrap()
            .run(&dp, Output::steps().with_events(&e))
            .map(|run| run.events().len())
    });
    match r {
        Err(_) => panic!("panicked"),
        Ok(Ok(n)) => assert_eq!(n, 3, "x = cos t crosses 0 three times in [0, 10]"),
        Ok(Err(_)) => {}
    }
}

/// A NaN of the event function met while *locating* a zero (not at a checked point) is
/// reported (`NonFinite`, as a NaN at a checked point is) or avoided (the true zero), not
/// taken as "the other sign" by the root search and returned as the zero. Here g = x − 0.5
/// except NaN within 1e-7 of the level (narrower than the checked points' spacing, so only
/// the location meets it).
#[test]
fn a_nan_met_while_locating_an_event_is_reported() {
    use vibration::integrate::{Direction, DormandPrince54, Event};
    let s = MassSpringDamper::new(1.0, 0.0, 1.0).unwrap();
    let f = Step::constant(0.0).unwrap();
    let dp = DormandPrince54::new(1e-10, 1e-10).unwrap();
    let g = |_t: f64, x: &[f64], _v: &[f64]| {
        let d = x[0] - 0.5;
        if d.abs() < 1e-7 && d.abs() > 0.0 {
            f64::NAN
        } else {
            d
        }
    };
    let e = [Event::new(g, Direction::Falling).terminal()];
    let r = Simulation::new(&s, &f)
        .initial(1.0, 0.0)
        .span(0.0, 2.0)
        .unwrap()
        .run(&dp, Output::steps().with_events(&e));
    match r {
        Err(VibrationError::NonFinite { .. }) => eprintln!("NonFinite"),
        Err(e) => panic!("{e}"),
        Ok(run) => {
            let h = &run.events()[0].state;
            eprintln!("hit at {} x-0.5 = {:e}", h.t, h.x - 0.5);
            let exact = std::f64::consts::FRAC_PI_3;
            assert!(
                (h.t - exact).abs() < 1e-9,
                "Ok: event 'located' at t = {} (x − 0.5 = {:e}), the zero is at {exact}",
                h.t,
                h.x - 0.5
            );
        }
    }
}
