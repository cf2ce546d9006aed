//! Hostile inputs to the adaptive and fixed-step drivers, from an adversarial review:
//! each test asserts what the docs promise (a jump at t1 or on the grid, stats that
//! count every evaluation, step bounds, NaN event functions, buggy discontinuities).
use std::cell::Cell;
use vibration::forcing as fc;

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
                sim.run_adaptive(&dp_(tol))
            } else {
                sim.run_adaptive(&dop_(tol))
            }
            .unwrap();
            (
                (run.last().x - free).abs(),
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
            .run(&RungeKutta4, h)
            .unwrap();
        errs.push((run.last().x - exact).abs());
    }
    // And the same load switched on at t0 = 0 (no jump inside), for comparison.
    let g = Step::constant(2.0).unwrap();
    let ex0 = s.step_response(g).unwrap().at(t_end).unwrap().x;
    let run0 = Simulation::new(&s, &g)
        .span(0.0, t_end)
        .unwrap()
        .run(&RungeKutta4, 1.0 / 64.0)
        .unwrap();
    println!(
        "errors {errs:?}, ratios {:.2} {:.2}; no jump inside at h=1/64: {:e}",
        errs[0] / errs[1],
        errs[1] / errs[2],
        (run0.last().x - ex0).abs()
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
                    .run_adaptive(&dp_(1e-8))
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
                    .run_adaptive(&dp_(1e-8).with_initial_step(1e-3).unwrap())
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
                    .run_adaptive_on_grid(&dp_(1e-8), &times)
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
                    .run_adaptive_on_grid(&dop_(1e-8), &times)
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
                    .run_adaptive_with_events(&dop_(1e-8), &ev)
                    .unwrap()
                    .0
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
        .run_adaptive_with_events(&dp_(1e-8), &ev);
    match &r {
        Ok((_, hits)) => println!(
            "Ok with {} hits (all before t = 1: {})",
            hits.len(),
            hits.iter().all(|h| h.state.t <= 1.0)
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
            .run_adaptive(&dp_(1e-8).with_max_steps(100_000));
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
    // Times near the end of the range: the load cos(ω t) is NaN there (reported as
    // divergence at the start), or the step budget runs out before a step is taken.
    let r = sim(-f64::MAX, f64::MAX)
        .unwrap()
        .run_adaptive(&dp_(1e-8).with_max_steps(1000));
    assert!(
        matches!(r, Err(VibrationError::Diverged { steps: 0, .. })),
        "{:?}",
        r.err()
    );
    let r = sim(-f64::MAX, f64::MAX).unwrap().run(&RungeKutta4, 1e300);
    assert!(
        matches!(r, Err(VibrationError::MaxStepsExceeded { .. })),
        "{:?}",
        r.err()
    );
    let r = sim(1e308, 1.7e308).unwrap().run(&RungeKutta4, 1e307);
    assert!(
        matches!(r, Err(VibrationError::Diverged { steps: 0, .. })),
        "{:?}",
        r.err()
    );
    let r = sim(-5.0, -4.0).unwrap().run_adaptive(&dp_(1e-8)).unwrap();
    assert_eq!(r.last().t, -4.0);
    let r = sim(1.0, 1.0).unwrap().run_adaptive(&dp_(1e-8)).unwrap();
    assert_eq!((r.len(), r.stats().steps), (1, 0));
    for n in [0, 1] {
        let r = sim(0.0, 1.0)
            .unwrap()
            .run_adaptive(&dp_(1e-8).with_max_steps(n));
        assert!(
            matches!(r, Err(VibrationError::MaxStepsExceeded { steps, .. }) if steps == n),
            "max_steps {n}: {:?}",
            r.err()
        );
    }
    // h_min above the span: the first step (the whole span) is rejected, and the next
    // would be below h_min.
    let r = sim(0.0, 1.0)
        .unwrap()
        .run_adaptive(&dp_(1e-8).with_step_bounds(10.0, 100.0).unwrap());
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
    let r = sim(0.0, 1.0).unwrap().run_adaptive(&dp_(tol)).unwrap();
    assert!(r.last().t == 1.0 && r.stats().steps < 20, "{:?}", r.stats());
    let r = sim(0.0, 1.0).unwrap().run_adaptive(&dop_(tol)).unwrap();
    assert!(r.last().t == 1.0 && r.stats().steps < 20, "{:?}", r.stats());
    let r = sim(0.0, 1.0)
        .unwrap()
        .run_adaptive(&dp_(1e-8).with_component_atol(vec![1e-8]).unwrap());
    assert_eq!(
        r.unwrap_err(),
        VibrationError::StateSize {
            expected: 2,
            got: 1
        }
    );
    for h in [f64::NAN, 0.0, f64::INFINITY] {
        let r = sim(0.0, 1.0).unwrap().run(&RungeKutta4, h);
        assert!(
            matches!(r, Err(VibrationError::InvalidStep { .. })),
            "h {h:e}: {:?}",
            r.err()
        );
    }
    for h in [5e-324, 1e-300] {
        let r = sim(0.0, 1.0).unwrap().run(&RungeKutta4, h);
        assert!(
            matches!(r, Err(VibrationError::StepSizeUnderflow { .. })),
            "h {h:e}: {:?}",
            r.err()
        );
    }
    // A step larger than the span: one step, shortened to end at t1.
    let r = sim(0.0, 1.0).unwrap().run(&RungeKutta4, 1e300).unwrap();
    assert_eq!((r.len(), r.last().t), (2, 1.0));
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
        .run_adaptive(&DormandPrince853::new(1e-5_f32, 1e-5).unwrap())
        .unwrap();
    assert!(r.stats().steps < 1000, "{:?}", r.stats());
    // grid with duplicates, times at t0 and t1
    let times = [0.0, 0.0, 0.5, 0.5, 1.0, 1.0];
    let r = sim(0.0, 1.0)
        .unwrap()
        .run_adaptive_on_grid(&dop_(1e-10), &times)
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
    let (run, hits) = sim.run_adaptive_with_events(&dop_(1e-6), &ev).unwrap();
    for h in &hits {
        println!("event {} at {:.17}", h.index, h.state.t);
    }
    println!("last t {} stopped {}", run.last().t, run.stats().stopped);
    assert_eq!(hits.iter().map(|h| h.index).collect::<Vec<_>>(), vec![1, 0]);
    assert!(run.stats().stopped && (run.last().t - 0.50000001).abs() < 1e-12);
    let (_, hits) = sim.run_adaptive_with_events(&dop_(1e-6), &ev[2..]).unwrap();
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
        .run_adaptive(&free)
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
        .run_adaptive(&bounded);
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
    use vibration::integrate::StateTransition;
    let s = MassSpringDamper::new(1.0, 0.4, 25.0).unwrap();
    let w = 10.0 * std::f64::consts::PI;
    let f = Harmonic::cosine(1.0, w).unwrap();
    let st = StateTransition::harmonic_hold(w).unwrap();
    let r = Simulation::new(&s, &f)
        .span(0.0, 0.85)
        .unwrap()
        .run(&st, 0.25)
        .unwrap()
        .last();
    let exact = s.harmonic_response(f, 0.0, 0.0).unwrap().at(0.85).unwrap();
    assert!(
        r.t == 0.85 && (r.x - exact.x).abs() < 1e-15,
        "{r:?} vs {exact:?}"
    );
}
