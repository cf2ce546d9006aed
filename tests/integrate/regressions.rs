//! Regressions of the time integrators found in use.

use crate::common::no_modes::NoModes;

use vibration::forcing::Sampled;
use vibration::integrate::{Output, Simulation, StateTransition};
use vibration::prelude::*;
use vibration::structures::{GroundMotion, PeakSearch, response_history};

/// A sampled record stepped exactly with a first-order hold, to the end of the record:
/// the last step must evaluate the load at the last sample, not one ulp past it (where
/// the record is silent). Here `t₁₉₉₉ + h = 20.000000000000004 > 20`, which made the
/// last point wrong by 1.5e-3 relative before the driver ended the step exactly at t1.
/// The oracle is the exact Nigam–Jennings recurrence of the structures module.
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

/// A step load switched on at a grid time, `6 · 0.1 = 0.6000000000000001`, stepped
/// exactly with a zero-order hold (exact for a piecewise-constant load whose jumps are
/// on the grid). Step 5 ends at `0.5 + 0.1 = 0.6`, one ulp before the switch: a method
/// that evaluated the load at `tₖ + h` saw the load off there, and the load cache (then
/// tolerant of 2 ulps) handed that value on to the step starting at the grid time, so
/// the whole step [0.6, 0.7] ran unforced (x(0.7) = 0 instead of 9.66e-3) before the
/// driver passed the grid time to the step and the cache compared times exactly.
#[test]
fn a_jump_on_the_grid_is_seen_by_the_step_that_starts_there() {
    let s = MassSpringDamper::new(1.0, 0.4, 25.0).unwrap();
    let h = 0.1;
    let on = 6.0 * h;
    assert!(
        5.0 * h + h < on,
        "the case needs t₅ + h one ulp short of the switch"
    );
    let f = Step::new(2.0, on).unwrap();
    let run = Simulation::new(&s, &f)
        .initial(0.0, 0.0)
        .span(0.0, 3.0)
        .unwrap()
        .run(
            &StateTransition::zero_order_hold().with_step(h),
            Output::steps(),
        )
        .unwrap();
    let exact = s.step_response(f).unwrap();
    let scale = 2.0 / 25.0;
    for (t, x) in run.times().iter().zip(run.displacements()) {
        let e = exact.at(*t).unwrap().x;
        assert!((x - e).abs() <= 1e-13 * scale, "t = {t}: {x} vs {e}");
    }
}

/// The driver checks finiteness in batches of 32 steps (a check on every step's
/// result cost a third of a one-DOF step) and then finds the first non-finite step by
/// stepping again from the last checked state: the error names exactly the step a
/// hand-driven loop sees diverge, here explicit Euler at ω h = 10 (growth ≈ 10 a step).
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
        steps % 32 != 0,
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
