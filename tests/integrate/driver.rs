//! The fixed-step driver runs its steps in blocks (a finiteness check every 32 steps, a
//! progress report, the last step on its own): what the observer, the progress callback
//! and the result see must not depend on where the blocks end.

use vibration::forcing::{Harmonic, Step};
use vibration::integrate::{
    Control, Dynamics, Forced, GeneralizedAlpha, Integrator, Newmark, RungeKutta4, Simulation,
    State, StateTransition,
};
use vibration::integrate::{Fixed, Output};
use vibration::{ClosedForm, MassSpringDamper, VibrationError};

const H: f64 = 0.01;
// Not a multiple of 32: the last block is short, and the last step is shortened.
const T1: f64 = 1.005;
const STEPS: usize = 101;

fn system() -> MassSpringDamper<f64> {
    MassSpringDamper::new(1.0, 0.4, 25.0).unwrap()
}

/// The states of a run stepped by hand with `advance` on the grid times `k h` (the last
/// step to T1), beside the driver's: bit for bit the same, at every step.
fn hand_states<I>(method: &I, f: &Harmonic<f64>) -> Vec<State<f64, f64>>
where
    I: for<'a> Integrator<f64, Forced<'a, f64, MassSpringDamper<f64>, Harmonic<f64>>>,
{
    let s = system();
    let mut d = Forced::new(&s, f).unwrap();
    let mut ws = method.workspace(&d, H).unwrap();
    let mut st = State {
        t: 0.0,
        x: 0.1,
        v: 0.0,
        a: 0.0,
    };
    d.acceleration(0.0, &st.x, &st.v, &mut st.a);
    let mut out = vec![st.clone()];
    for k in 0..STEPS {
        let (h, t1) = if k + 1 == STEPS {
            (T1 - st.t, T1)
        } else {
            (H, (k + 1) as f64 * H)
        };
        method.advance(&mut d, &mut ws, &mut st, h, t1);
        out.push(st.clone());
    }
    out
}

fn driver_states<I>(method: &I, f: &Harmonic<f64>) -> Vec<State<f64, f64>>
where
    I: for<'a> Integrator<f64, Forced<'a, f64, MassSpringDamper<f64>, Harmonic<f64>>>,
{
    let s = system();
    let mut seen = Vec::new();
    let last_run = Simulation::new(&s, f)
        .initial(0.1, 0.0)
        .span(0.0, T1)
        .unwrap()
        .run(
            &Fixed::new(method, H),
            Output::observe(&mut |st| {
                seen.push(st.clone());
                Control::Continue
            }),
        )
        .unwrap();
    let (last, stats) = (last_run.last().unwrap(), last_run.stats());
    assert_eq!(stats.steps, STEPS);
    assert!(!stats.stopped);
    assert_eq!(&last, seen.last().unwrap());
    seen
}

#[test]
fn every_step_is_the_hand_stepped_one() {
    let f = Harmonic::cosine(2.0, 4.5).unwrap();
    assert_eq!(
        driver_states(&RungeKutta4, &f),
        hand_states(&RungeKutta4, &f)
    );
    let nm = Newmark::average_acceleration();
    assert_eq!(driver_states(&nm, &f), hand_states(&nm, &f));
    let exact = StateTransition::harmonic_hold(4.5).unwrap();
    assert_eq!(driver_states(&exact, &f), hand_states(&exact, &f));
}

#[test]
fn alpha_methods_hand_out_the_true_acceleration_at_every_step() {
    let s = system();
    let f = Harmonic::cosine(2.0, 4.5).unwrap();
    let ga = GeneralizedAlpha::new(0.8).unwrap();
    let mut d = Forced::new(&s, &f).unwrap();
    let mut seen = 0;
    Simulation::new(&s, &f)
        .initial(0.1, 0.0)
        .span(0.0, T1)
        .unwrap()
        .run(
            &ga.with_step(H),
            Output::observe(&mut |st| {
                let mut a = 0.0;
                d.acceleration(st.t, &st.x, &st.v, &mut a);
                assert_eq!(st.a, a, "at t = {}", st.t);
                seen += 1;
                Control::Continue
            }),
        )
        .unwrap();
    assert_eq!(seen, STEPS + 1);
}

/// Stopping after step j (on both sides of every block edge, and at the end): the run
/// returns that state, counts j steps and says it stopped unless j is the last.
#[test]
fn a_stop_at_any_step_returns_that_step() {
    let s = system();
    let f = Harmonic::cosine(2.0, 4.5).unwrap();
    let all = hand_states(&RungeKutta4, &f);
    for j in [0, 1, 2, 30, 31, 32, 33, 63, 64, 65, 96, 99, 100, 101] {
        let mut calls = 0;
        let last_run = Simulation::new(&s, &f)
            .initial(0.1, 0.0)
            .span(0.0, T1)
            .unwrap()
            .run(
                &RungeKutta4.with_step(H),
                Output::observe(&mut |_| {
                    calls += 1;
                    match calls > j {
                        true => Control::Stop,
                        false => Control::Continue,
                    }
                }),
            )
            .unwrap();
        let (last, stats) = (last_run.last().unwrap(), last_run.stats());
        assert_eq!(calls, j + 1, "stop after step {j}");
        assert_eq!(stats.steps, j, "stop after step {j}");
        assert_eq!(stats.stopped, j < STEPS, "stop after step {j}");
        assert_eq!(stats.evaluations, 1 + 4 * j, "stop after step {j}");
        assert_eq!(last, all[j], "stop after step {j}");
    }
}

/// Progress every `every` steps and at the last, each report before the observer sees
/// that step.
#[test]
fn progress_reports_come_on_time_and_before_the_observer() {
    let s = system();
    let f = Harmonic::cosine(2.0, 4.5).unwrap();
    for every in [1, 3, 31, 32, 33, 100, 101, 1000] {
        let log = std::cell::RefCell::new(Vec::new());
        let stats_run = Simulation::new(&s, &f)
            .initial(0.1, 0.0)
            .span(0.0, T1)
            .unwrap()
            .on_progress(every, |p| log.borrow_mut().push(("progress", p.steps)))
            .run(
                &RungeKutta4.with_step(H),
                Output::observe(&mut |_| {
                    let k = log.borrow().iter().filter(|e| e.0 == "observer").count();
                    log.borrow_mut().push(("observer", k));
                    Control::Continue
                }),
            )
            .unwrap();
        let (_, stats) = (stats_run.last().unwrap(), stats_run.stats());
        assert_eq!(stats.steps, STEPS);
        let mut want = vec![("observer", 0)];
        for k in 1..=STEPS {
            if k % every == 0 || k == STEPS {
                want.push(("progress", k));
            }
            want.push(("observer", k));
        }
        assert_eq!(log.into_inner(), want, "every {every}");
    }
}

/// A step load switched on at a grid time inside a block and at a block edge: each
/// landing restarts the acceleration once (one more evaluation), and the counts add up.
#[test]
fn restarts_at_jumps_are_counted_wherever_the_block_ends() {
    let s = system();
    for on in [0.2, 0.32, 0.33, 0.64] {
        let f = Step::new(1.0, on).unwrap();
        let run = Simulation::new(&s, &f)
            .span(0.0, 1.0)
            .unwrap()
            .run(&RungeKutta4.with_step(H), Output::steps())
            .unwrap();
        let st = run.stats();
        assert_eq!(st.steps, 100, "switch-on at {on}");
        assert_eq!(st.evaluations, 1 + 4 * 100 + 1, "switch-on at {on}");
        // Exact for a constant load after the switch-on, within RK4's accuracy here.
        let exact = s.step_response(Step::constant(1.0).unwrap()).unwrap();
        let x = run.last().unwrap().x;
        let want = exact.at(1.0 - on).unwrap().x;
        assert!((x - want).abs() < 1e-6, "switch-on at {on}: {x} vs {want}");
    }
}

/// The budget is at most 2⁵³ steps (the grid's step count is an exact f64), whatever
/// `max_steps` says.
#[test]
fn more_than_two_to_the_53_steps_are_refused() {
    let s = system();
    let f = Step::constant(1.0).unwrap();
    let err = Simulation::new(&s, &f)
        .span(0.0, 1e10)
        .unwrap()
        .max_steps(usize::MAX)
        .run(&RungeKutta4.with_step(1e-6), Output::steps())
        .unwrap_err();
    assert!(
        matches!(err, VibrationError::MaxStepsExceeded { steps, .. } if steps as u64 == 1 << 53),
        "{err:?}"
    );
}

/// Exact stepping evaluates the load once a step (each step's end load is the next
/// step's start), for one DOF and for n: one evaluation at t0 and one per step.
#[test]
fn exact_stepping_evaluates_the_load_once_a_step() {
    use std::cell::Cell;
    use vibration::forcing::load_fn;
    use vibration::{ChainLink, MdofSystem};
    let calls = Cell::new(0usize);
    let one = system();
    let f1 = load_fn(1, |t: f64, f: &mut [f64]| {
        calls.set(calls.get() + 1);
        f[0] += (4.5 * t).cos();
    });
    let exact = StateTransition::first_order_hold();
    Simulation::new(&one, &f1)
        .span(0.0, T1)
        .unwrap()
        .run(
            &exact.with_step(H),
            Output::observe(&mut |_| Control::Continue),
        )
        .unwrap();
    assert_eq!(calls.get(), 1 + STEPS, "one DOF");
    calls.set(0);
    let link = ChainLink {
        mass: 1.0,
        stiffness: 25.0,
        damping: 0.4,
    };
    let chain = MdofSystem::chain(&[link; 3]).unwrap();
    let f3 = load_fn(3, |t: f64, f: &mut [f64]| {
        calls.set(calls.get() + 1);
        f[2] += (4.5 * t).cos();
    });
    Simulation::new(&chain, &f3)
        .span(0.0, T1)
        .unwrap()
        .run(
            &exact.with_step(H),
            Output::observe(&mut |_| Control::Continue),
        )
        .unwrap();
    assert_eq!(calls.get(), 1 + STEPS, "three DOF");
}
