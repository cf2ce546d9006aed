//! The fixed-step driver runs its steps in blocks (a finiteness check every 128 steps, a
//! progress report, the last step on its own): what the observer, the progress callback
//! and the result see must not depend on where the blocks end.

use std::cell::Cell;
use vibration::forcing::{self as fc, Harmonic, Step};
use vibration::integrate::{
    Control, Direction, DormandPrince54, DormandPrince853, Dynamics, Event, Forced,
    GeneralizedAlpha, Integrator, Newmark, RungeKutta4, Simulation, State, StateTransition,
};
use vibration::integrate::{Fixed, Output};
use vibration::{ChainLink, ClosedForm, MassSpringDamper, MdofSystem, VibrationError};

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

/// A named run that counts its evaluations.
type Case<'a> = (&'a str, Box<dyn Fn(&Cell<usize>) -> usize + 'a>);

/// The counted simulation of `stats_evaluations_match_the_calls`.
type CountedSim<'a> =
    Simulation<'a, f64, Counting<'a, Forced<'a, f64, MassSpringDamper<f64>, Harmonic<f64>>>>;

/// A Dynamics wrapper counting evaluations, against Stats::evaluations.
struct Counting<'a, D> {
    d: D,
    n: &'a Cell<usize>,
}

impl<D: Dynamics<f64>> Dynamics<f64> for Counting<'_, D> {
    type Coords = D::Coords;
    fn dof(&self) -> usize {
        self.d.dof()
    }
    fn zero_coords(&self) -> D::Coords {
        self.d.zero_coords()
    }
    fn acceleration(&mut self, t: f64, x: &D::Coords, v: &D::Coords, a: &mut D::Coords) {
        self.n.set(self.n.get() + 1);
        self.d.acceleration(t, x, v, a)
    }
    fn velocity_independent(&self) -> bool {
        self.d.velocity_independent()
    }
    fn next_discontinuity(&self, after: f64) -> Option<f64> {
        self.d.next_discontinuity(after)
    }
    fn energy(&self, x: &D::Coords, v: &D::Coords) -> f64 {
        self.d.energy(x, v)
    }
}

/// `Stats::evaluations` counts every call of the dynamics' acceleration: DOPRI5 on
/// steps, with a given initial step and on a grid, DOP853 on a grid and with events.
#[test]
fn stats_evaluations_match_the_calls() {
    let s = MassSpringDamper::new(1.0, 0.4, 25.0).unwrap();
    let f = Harmonic::cosine(2.0, 4.5).unwrap();
    let times: Vec<f64> = (0..=50).map(|i| 0.2 * i as f64).collect();
    let mut report = vec![];
    // The evaluations a run reports, with `n` counting the calls it makes.
    let run = |n: &Cell<usize>, method: &dyn Fn(&mut CountedSim<'_>) -> usize| {
        let d = Counting {
            d: Forced::new(&s, &f).unwrap(),
            n,
        };
        let mut sim = Simulation::from_dynamics(d)
            .initial(0.1, 0.0)
            .span(0.0, 10.0)
            .unwrap();
        method(&mut sim)
    };
    let evaluations = |r: vibration::Result<vibration::integrate::Trajectory<f64, f64>>| {
        r.unwrap().stats().evaluations
    };
    let ev = [Event::zero_crossing(0, Direction::Either)];
    let cases: Vec<Case<'_>> = vec![
        (
            "DP54 on steps",
            Box::new(|n| {
                run(n, &|sim| {
                    evaluations(sim.run(&crate::integrate::dopri5_at(1e-8), Output::steps()))
                })
            }),
        ),
        (
            "DP54 with_initial_step",
            Box::new(|n| {
                run(n, &|sim| {
                    let dp = crate::integrate::dopri5_at(1e-8)
                        .with_initial_step(1e-3)
                        .unwrap();
                    evaluations(sim.run(&dp, Output::steps()))
                })
            }),
        ),
        (
            "DP54 on grid",
            Box::new(|n| {
                run(n, &|sim| {
                    evaluations(sim.run(&crate::integrate::dopri5_at(1e-8), Output::at(&times)))
                })
            }),
        ),
        (
            "DOP853 on grid",
            Box::new(|n| {
                run(n, &|sim| {
                    evaluations(sim.run(&crate::integrate::dop853_at(1e-8), Output::at(&times)))
                })
            }),
        ),
        (
            "DOP853 events",
            Box::new(|n| {
                run(n, &|sim| {
                    let out = Output::steps().with_events(&ev);
                    evaluations(sim.run(&crate::integrate::dop853_at(1e-8), out))
                })
            }),
        ),
    ];
    let mut bad = false;
    for (name, c) in &cases {
        let n = Cell::new(0);
        let reported = c(&n);
        report.push(format!("{name}: reported {reported}, made {}", n.get()));
        bad |= reported != n.get();
    }
    println!("{}", report.join("\n"));
    assert!(!bad, "{}", report.join("; "));
}

/// Extreme spans and step bounds: spans at the ends of the f64 range, a negative
/// span, an empty span, step budgets of 0 and 1, h_min above the span, tolerances
/// below rounding and far above the response, a component tolerance of the wrong size,
/// invalid and underflowing fixed steps, and an output grid with duplicates at t0 and t1.
#[test]
fn extreme_spans_and_step_bounds() {
    let s = MassSpringDamper::new(1.0, 0.4, 25.0).unwrap();
    let f = Harmonic::cosine(2.0, 4.5).unwrap();
    let sim = |t0: f64, t1: f64| Simulation::new(&s, &f).initial(0.1, 0.0).span(t0, t1);
    // Times near the end of the range: the load cos(ω t) is finite there (its phase is
    // reduced modulo 2π), but a step of the adaptive size does not move t = −MAX, or
    // the step budget runs out before a step is taken.
    let r = sim(-f64::MAX, f64::MAX).unwrap().run(
        &crate::integrate::dopri5_at(1e-8).with_max_steps(1000),
        Output::steps(),
    );
    assert!(
        matches!(r, Err(VibrationError::StepSizeUnderflow { t, .. }) if t == -f64::MAX),
        "{:?}",
        r.err()
    );
    let r = sim(-f64::MAX, f64::MAX)
        .unwrap()
        .run(&RungeKutta4.with_step(1e300), Output::steps());
    assert!(
        matches!(r, Err(VibrationError::MaxStepsExceeded { .. })),
        "{:?}",
        r.err()
    );
    // (ω h = 5e307: past RK4's stability limit, refused before the load is evaluated.)
    let r = sim(1e308, 1.7e308)
        .unwrap()
        .run(&RungeKutta4.with_step(1e307), Output::steps());
    assert!(
        matches!(r, Err(VibrationError::UnstableStep { .. })),
        "{:?}",
        r.err()
    );
    let r = sim(-5.0, -4.0)
        .unwrap()
        .run(&crate::integrate::dopri5_at(1e-8), Output::steps())
        .unwrap();
    assert_eq!(r.last().unwrap().t, -4.0);
    let r = sim(1.0, 1.0)
        .unwrap()
        .run(&crate::integrate::dopri5_at(1e-8), Output::steps())
        .unwrap();
    assert_eq!((r.len(), r.stats().steps), (1, 0));
    for n in [0, 1] {
        let r = sim(0.0, 1.0).unwrap().run(
            &crate::integrate::dopri5_at(1e-8).with_max_steps(n),
            Output::steps(),
        );
        assert!(
            matches!(r, Err(VibrationError::MaxStepsExceeded { steps, .. }) if steps == n),
            "max_steps {n}: {:?}",
            r.err()
        );
    }
    // h_min above the span: the first step (the whole span) is rejected, and the next
    // would be below h_min.
    let r = sim(0.0, 1.0).unwrap().run(
        &crate::integrate::dopri5_at(1e-8)
            .with_step_bounds(10.0, 100.0)
            .unwrap(),
        Output::steps(),
    );
    assert!(
        matches!(r, Err(VibrationError::StepSizeUnderflow { t: 0.0, .. })),
        "{:?}",
        r.err()
    );
    // A relative tolerance below the rounding of f64 is refused up front.
    assert!(matches!(
        DormandPrince54::new(1e-300, 1e-300),
        Err(VibrationError::InvalidTolerance { name: "rtol", .. })
    ));
    // A huge tolerance: a handful of steps to the end, no failure.
    let tol = 1e300;
    let r = sim(0.0, 1.0)
        .unwrap()
        .run(&crate::integrate::dopri5_at(tol), Output::steps())
        .unwrap();
    assert!(
        r.last().unwrap().t == 1.0 && r.stats().steps < 20,
        "{:?}",
        r.stats()
    );
    let r = sim(0.0, 1.0)
        .unwrap()
        .run(&crate::integrate::dop853_at(tol), Output::steps())
        .unwrap();
    assert!(
        r.last().unwrap().t == 1.0 && r.stats().steps < 20,
        "{:?}",
        r.stats()
    );
    let r = sim(0.0, 1.0).unwrap().run(
        &crate::integrate::dopri5_at(1e-8)
            .with_component_atol(vec![1e-8])
            .unwrap(),
        Output::steps(),
    );
    assert_eq!(
        r.unwrap_err(),
        VibrationError::StateSize {
            expected: 2,
            got: 1
        }
    );
    for h in [f64::NAN, 0.0, f64::INFINITY] {
        let r = sim(0.0, 1.0)
            .unwrap()
            .run(&RungeKutta4.with_step(h), Output::steps());
        assert!(
            matches!(r, Err(VibrationError::InvalidStep { .. })),
            "h {h:e}: {:?}",
            r.err()
        );
    }
    for h in [5e-324, 1e-300] {
        let r = sim(0.0, 1.0)
            .unwrap()
            .run(&RungeKutta4.with_step(h), Output::steps());
        assert!(
            matches!(r, Err(VibrationError::StepSizeUnderflow { .. })),
            "h {h:e}: {:?}",
            r.err()
        );
    }
    // A step larger than the span: one step, shortened to end at t1 (and checked for
    // stability at that length: ω h = 0.5 here, 5 over [0, 1], which RK4 refuses).
    let r = sim(0.0, 0.1)
        .unwrap()
        .run(&RungeKutta4.with_step(1e300), Output::steps())
        .unwrap();
    assert_eq!((r.len(), r.last().unwrap().t), (2, 0.1));
    let r = sim(0.0, 1.0)
        .unwrap()
        .run(&RungeKutta4.with_step(1e300), Output::steps());
    assert!(
        matches!(r, Err(VibrationError::UnstableStep { h: 1.0, .. })),
        "{r:?}"
    );
    // f32 at rtol 1e-10 (below its rounding) is refused; at 1e-5 it runs in a few
    // hundred steps.
    assert!(matches!(
        DormandPrince853::new(1e-10_f32, 1e-10),
        Err(VibrationError::InvalidTolerance { name: "rtol", .. })
    ));
    let s32 = vibration::MassSpringDamper::<f32>::new(1.0_f32, 0.4, 25.0).unwrap();
    let f32_ = fc::Harmonic::<f32>::cosine(2.0_f32, 4.5).unwrap();
    let r = Simulation::new(&s32, &f32_)
        .initial(0.1, 0.0)
        .span(0.0, 10.0)
        .unwrap()
        .run(
            &DormandPrince853::new(1e-5_f32, 1e-5).unwrap(),
            Output::steps(),
        )
        .unwrap();
    assert!(r.stats().steps < 1000, "{:?}", r.stats());
    // grid with duplicates, times at t0 and t1
    let times = [0.0, 0.0, 0.5, 0.5, 1.0, 1.0];
    let r = sim(0.0, 1.0)
        .unwrap()
        .run(&crate::integrate::dop853_at(1e-10), Output::at(&times))
        .unwrap();
    let exact = s.harmonic_response(f, 0.1, 0.0).unwrap();
    assert_eq!(r.times(), &times);
    for (t, x) in r.times().iter().zip(r.displacements()) {
        assert!((x - exact.at(*t).unwrap().x).abs() < 1e-9);
    }
}

/// A trajectory that memory cannot hold is refused before the first step
/// (`TooLarge`), at once: 2⁵² steps of a 10-DOF chain and of one DOF.
#[test]
fn a_trajectory_too_large_for_memory_is_refused() {
    use vibration::integrate::Newmark;
    let link = ChainLink {
        mass: 1.0,
        stiffness: 1.0,
        damping: 0.0,
    };
    let chain = MdofSystem::chain(&[link; 10]).unwrap();
    let zero = fc::Influence::new(vec![0.0; 10], Step::constant(0.0).unwrap()).unwrap();
    // 2⁵² steps of 10 DOF: 2⁵² · (16 + 3 · 104) bytes, more than any address space.
    let start = std::time::Instant::now();
    let r = Simulation::new(&chain, &zero)
        .span(0.0, 2f64.powi(52) * 0.01)
        .unwrap()
        .max_steps(usize::MAX)
        .run(
            &Newmark::average_acceleration().with_step(0.01),
            Output::steps(),
        );
    assert!(
        matches!(
            r,
            Err(VibrationError::TooLarge {
                name: "trajectory",
                ..
            })
        ),
        "{r:?}"
    );
    assert!(start.elapsed().as_secs_f64() < 5.0);
    // The same for one DOF (no heap coordinates) and on an output grid.
    let s = MassSpringDamper::new(1.0, 0.0, 1.0).unwrap();
    let f = Step::constant(0.0).unwrap();
    let r = Simulation::new(&s, &f)
        .span(0.0, 2f64.powi(52) * 0.01)
        .unwrap()
        .max_steps(usize::MAX)
        .run(
            &Newmark::average_acceleration().with_step(0.01),
            Output::steps(),
        );
    assert!(
        matches!(
            r,
            Err(VibrationError::TooLarge {
                name: "trajectory",
                ..
            })
        ),
        "{r:?}"
    );
}
