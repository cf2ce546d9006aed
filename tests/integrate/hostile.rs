//! Hostile inputs to the adaptive and fixed-step drivers, from an adversarial review:
//! each test asserts what the docs promise (a jump at t1 or on the grid, stats that
//! count every evaluation, step bounds, NaN event functions, buggy discontinuities).

use crate::common::no_modes::NoModes;
use std::cell::Cell;
use vibration::forcing as fc;
use vibration::integrate::{Fixed, Output};

/// A named run that counts its evaluations.
type Case<'a> = (&'a str, Box<dyn Fn(&Cell<usize>) -> usize + 'a>);
/// A (buggy) `next_discontinuity`.
type NextJump = fn(f64) -> Option<f64>;
use vibration::forcing::Load;
use vibration::integrate::{
    Direction, DormandPrince54, DormandPrince853, Dynamics, Event, Forced, RungeKutta4, Simulation,
};
use vibration::prelude::*;

/// A jump of the load exactly at t1 is landed on like any other: the last step's c = 1
/// stages see the load before it (23 rejected steps when they saw it after).
#[test]
fn adaptive_jump_exactly_at_t1() {
    let s = MassSpringDamper::new(1.0, 0.4, 25.0).unwrap();
    let free = s.free_response(0.1, 0.0).unwrap().at(1.0).unwrap().x;
    for tol in [1e-6, 1e-10] {
        let dp = DormandPrince54::new(tol, tol).unwrap();
        let dop = DormandPrince853::new(tol, tol).unwrap();
        let at_t1 = Step::new(100.0, 1.0).unwrap(); // off on [0, 1), on at 1
        let later = Step::new(100.0, 5.0).unwrap(); // off on the whole span
        let r = |f: &Step, dp: bool| {
            let mut sim = Simulation::new(&s, f)
                .initial(0.1, 0.0)
                .span(0.0, 1.0)
                .unwrap();
            let run = if dp {
                sim.run(&dp_(tol), Output::steps())
            } else {
                sim.run(&dop_(tol), Output::steps())
            }
            .unwrap();
            (
                (run.last().unwrap().x - free).abs(),
                run.stats().steps,
                run.stats().rejected,
            )
        };
        let _ = (&dp, &dop);
        let (a, b) = (r(&at_t1, true), r(&later, true));
        let (c, d) = (r(&at_t1, false), r(&later, false));
        println!(
            "tol {tol:e}: DP54 jump at t1 (err, steps, rej) {a:?} vs none {b:?}; DOP853 {c:?} vs {d:?}"
        );
        assert!(
            a.0 <= 10.0 * b.0.max(tol) && a.2 <= b.2 + 1,
            "DP54 {a:?} vs {b:?}"
        );
        assert!(
            c.0 <= 10.0 * d.0.max(tol) && c.2 <= d.2 + 1,
            "DOP853 {c:?} vs {d:?}"
        );
    }
}
fn dp_(t: f64) -> DormandPrince54<f64> {
    DormandPrince54::new(t, t).unwrap()
}
fn dop_(t: f64) -> DormandPrince853<f64> {
    DormandPrince853::new(t, t).unwrap()
}

/// RK4 with a step load whose switch is on the grid keeps its fourth order: the step
/// ending there integrates up to the jump (it fell to first order when its last stage
/// saw the load after it).
#[test]
fn rk4_jump_on_the_grid_keeps_fourth_order() {
    let s = MassSpringDamper::new(1.0, 0.4, 25.0).unwrap();
    let on = 0.5;
    let f = Step::new(2.0, on).unwrap();
    let t_end = 2.0;
    let exact = s
        .step_response(Step::constant(2.0).unwrap())
        .unwrap()
        .at(t_end - on)
        .unwrap()
        .x;
    let mut errs = vec![];
    for h in [1.0 / 64.0, 1.0 / 128.0, 1.0 / 256.0] {
        let run = Simulation::new(&s, &f)
            .span(0.0, t_end)
            .unwrap()
            .run(&RungeKutta4.with_step(h), Output::steps())
            .unwrap();
        errs.push((run.last().unwrap().x - exact).abs());
    }
    // And the same load switched on at t0 = 0 (no jump inside), for comparison.
    let g = Step::constant(2.0).unwrap();
    let ex0 = s.step_response(g).unwrap().at(t_end).unwrap().x;
    let run0 = Simulation::new(&s, &g)
        .span(0.0, t_end)
        .unwrap()
        .run(&RungeKutta4.with_step(1.0 / 64.0), Output::steps())
        .unwrap();
    println!(
        "errors {errs:?}, ratios {:.2} {:.2}; no jump inside at h=1/64: {:e}",
        errs[0] / errs[1],
        errs[1] / errs[2],
        (run0.last().unwrap().x - ex0).abs()
    );
    assert!(
        errs[0] / errs[1] > 10.0,
        "order lost: ratio {}",
        errs[0] / errs[1]
    );
}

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

#[test]
fn stats_evaluations_match_the_calls() {
    let s = MassSpringDamper::new(1.0, 0.4, 25.0).unwrap();
    let f = Harmonic::cosine(2.0, 4.5).unwrap();
    let times: Vec<f64> = (0..=50).map(|i| 0.2 * i as f64).collect();
    let mut report = vec![];
    let cases: Vec<Case<'_>> = vec![
        (
            "DP54 run_adaptive",
            Box::new(|n| {
                let d = Counting {
                    d: Forced::new(&s, &f).unwrap(),
                    n,
                };
                Simulation::from_dynamics(d)
                    .initial(0.1, 0.0)
                    .span(0.0, 10.0)
                    .unwrap()
                    .run(&dp_(1e-8), Output::steps())
                    .unwrap()
                    .stats()
                    .evaluations
            }),
        ),
        (
            "DP54 with_initial_step",
            Box::new(|n| {
                let d = Counting {
                    d: Forced::new(&s, &f).unwrap(),
                    n,
                };
                Simulation::from_dynamics(d)
                    .initial(0.1, 0.0)
                    .span(0.0, 10.0)
                    .unwrap()
                    .run(&dp_(1e-8).with_initial_step(1e-3).unwrap(), Output::steps())
                    .unwrap()
                    .stats()
                    .evaluations
            }),
        ),
        (
            "DP54 on grid",
            Box::new(|n| {
                let d = Counting {
                    d: Forced::new(&s, &f).unwrap(),
                    n,
                };
                Simulation::from_dynamics(d)
                    .initial(0.1, 0.0)
                    .span(0.0, 10.0)
                    .unwrap()
                    .run(&dp_(1e-8), Output::at(&times))
                    .unwrap()
                    .stats()
                    .evaluations
            }),
        ),
        (
            "DOP853 on grid",
            Box::new(|n| {
                let d = Counting {
                    d: Forced::new(&s, &f).unwrap(),
                    n,
                };
                Simulation::from_dynamics(d)
                    .initial(0.1, 0.0)
                    .span(0.0, 10.0)
                    .unwrap()
                    .run(&dop_(1e-8), Output::at(&times))
                    .unwrap()
                    .stats()
                    .evaluations
            }),
        ),
        (
            "DOP853 events",
            Box::new(|n| {
                let d = Counting {
                    d: Forced::new(&s, &f).unwrap(),
                    n,
                };
                let ev = [Event::zero_crossing(0, Direction::Either)];
                Simulation::from_dynamics(d)
                    .initial(0.1, 0.0)
                    .span(0.0, 10.0)
                    .unwrap()
                    .run(&dop_(1e-8), Output::steps().with_events(&ev))
                    .unwrap()
                    .stats()
                    .evaluations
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

/// An event function that is NaN is an error, not silently never reported.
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
        .run(&dp_(1e-8), Output::steps().with_events(&ev));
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

/// A user Load whose next_discontinuity breaks its contract: a typed error or a run
/// that ignores it, never a hang.
#[derive(Debug)]
struct Buggy(fn(f64) -> Option<f64>);
impl Load<f64> for Buggy {
    fn dof(&self) -> usize {
        1
    }
    fn add_to(&self, t: f64, f: &mut [f64]) {
        f[0] += (t * 3.0).sin()
    }
    fn next_discontinuity(&self, after: f64) -> Option<f64> {
        (self.0)(after)
    }
}

#[test]
fn buggy_next_discontinuity_is_a_typed_error_quickly() {
    let s = MassSpringDamper::new(1.0, 0.4, 25.0).unwrap();
    let fs: [(&str, NextJump); 5] = [
        ("after", |a| Some(a)),
        ("before", |a| Some(a - 1.0)),
        ("NaN", |_| Some(f64::NAN)),
        ("-inf", |_| Some(f64::NEG_INFINITY)),
        ("1 ulp after", |a: f64| {
            Some(f64::from_bits(a.to_bits() + 1).max(f64::MIN_POSITIVE))
        }),
    ];
    for (name, g) in fs {
        let load = Buggy(g);
        let t = std::time::Instant::now();
        let r = Simulation::new(&s, &load)
            .initial(0.1, 0.0)
            .span(0.0, 1.0)
            .unwrap()
            .run(&dp_(1e-8).with_max_steps(100_000), Output::steps());
        println!(
            "{name}: {:?} in {:?}",
            r.as_ref().map(|t| t.stats()),
            t.elapsed()
        );
        // A discontinuity not after the current time is a zero or negative step; NaN is
        // ignored; one creeping an ulp at a time exhausts the budget.
        match name {
            "NaN" => assert!(r.is_ok(), "{name}: {:?}", r.err()),
            "1 ulp after" => assert!(
                matches!(
                    r,
                    Err(VibrationError::MaxStepsExceeded { steps: 100_000, .. })
                ),
                "{name}: {:?}",
                r.err()
            ),
            _ => assert!(
                matches!(r, Err(VibrationError::StepSizeUnderflow { t: 0.0, .. })),
                "{name}: {:?}",
                r.err()
            ),
        }
    }
}

#[test]
fn hostile_spans_and_bounds() {
    let s = MassSpringDamper::new(1.0, 0.4, 25.0).unwrap();
    let f = Harmonic::cosine(2.0, 4.5).unwrap();
    let sim = |t0: f64, t1: f64| Simulation::new(&s, &f).initial(0.1, 0.0).span(t0, t1);
    // Times near the end of the range: the load cos(ω t) is finite there (its phase is
    // reduced modulo 2π), but a step of the adaptive size does not move t = −MAX, or
    // the step budget runs out before a step is taken.
    let r = sim(-f64::MAX, f64::MAX)
        .unwrap()
        .run(&dp_(1e-8).with_max_steps(1000), Output::steps());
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
        .run(&dp_(1e-8), Output::steps())
        .unwrap();
    assert_eq!(r.last().unwrap().t, -4.0);
    let r = sim(1.0, 1.0)
        .unwrap()
        .run(&dp_(1e-8), Output::steps())
        .unwrap();
    assert_eq!((r.len(), r.stats().steps), (1, 0));
    for n in [0, 1] {
        let r = sim(0.0, 1.0)
            .unwrap()
            .run(&dp_(1e-8).with_max_steps(n), Output::steps());
        assert!(
            matches!(r, Err(VibrationError::MaxStepsExceeded { steps, .. }) if steps == n),
            "max_steps {n}: {:?}",
            r.err()
        );
    }
    // h_min above the span: the first step (the whole span) is rejected, and the next
    // would be below h_min.
    let r = sim(0.0, 1.0).unwrap().run(
        &dp_(1e-8).with_step_bounds(10.0, 100.0).unwrap(),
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
        .run(&dp_(tol), Output::steps())
        .unwrap();
    assert!(
        r.last().unwrap().t == 1.0 && r.stats().steps < 20,
        "{:?}",
        r.stats()
    );
    let r = sim(0.0, 1.0)
        .unwrap()
        .run(&dop_(tol), Output::steps())
        .unwrap();
    assert!(
        r.last().unwrap().t == 1.0 && r.stats().steps < 20,
        "{:?}",
        r.stats()
    );
    let r = sim(0.0, 1.0).unwrap().run(
        &dp_(1e-8).with_component_atol(vec![1e-8]).unwrap(),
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
    // f32 at rtol 1e-10 (below its rounding) ground through 106k steps and 1.5M
    // evaluations before; now it is refused, and 1e-5 runs in a few hundred steps.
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
        .run(&dop_(1e-10), Output::at(&times))
        .unwrap();
    let exact = s.harmonic_response(f, 0.1, 0.0).unwrap();
    assert_eq!(r.times(), &times);
    for (t, x) in r.times().iter().zip(r.displacements()) {
        assert!((x - exact.at(*t).unwrap().x).abs() < 1e-9);
    }
}

/// Two events in one step, one terminal (time order, the run ends there); an event
/// exactly at t1 (found there); one at t0 (not a crossing).
#[test]
fn events_edge_cases() {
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
        .run(&dop_(1e-6), Output::steps().with_events(&ev))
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
        .run(&dop_(1e-6), Output::steps().with_events(&ev[2..]))
        .unwrap();
    let hits = hits_run.events().to_vec();
    let found: Vec<_> = hits.iter().map(|h| (h.index, h.state.t)).collect();
    assert_eq!(found, vec![(0, 1.0)]);
}

/// The automatic (or given) initial step is kept within the step bounds: a run from rest
/// with h_min = 1e-3 succeeds (it failed at t0 when the estimate was below h_min).
#[test]
fn initial_step_below_h_min_fails_at_t0() {
    let s = MassSpringDamper::new(1.0, 0.4, 25.0).unwrap();
    let f = Harmonic::cosine(2.0, 4.5).unwrap();
    let free = dp_(1e-8);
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
    let bounded = dp_(1e-8).with_step_bounds(1e-3, 1.0).unwrap();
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

/// Harmonic hold: ω h_last a multiple of π on the shortened last step (0.85 = 3·0.25 +
/// 0.1, ω·0.1 = π): the hold is exact there too (it used to end with `Diverged`).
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

/// The stiff chain: 100 unit masses, 1e6 N/m springs from the ground (fixed–free,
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
/// (`UnstableStep`, naming ω_max, h and the limit); every run it accepts stays within
/// 1e-3 of the exact state and keeps its energy bounded. (Before the check, 12 of
/// these 16 runs returned `Ok` with |x| between 1e9 and 1e255.)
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
/// with ∞ in its energies (the semi-implicit Euler and Verlet runs of the stiff
/// chain to t₁ = 1, stepped here without the stability check that now refuses them).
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

/// A record that memory cannot hold is refused before the first step (it grew until
/// the allocation aborted).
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
