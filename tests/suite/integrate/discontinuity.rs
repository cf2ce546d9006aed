//! Steps that land on a declared discontinuity of the load. Loads are right-continuous
//! (a `Step` is F₀ at its start time), so the stages of a landing step that sit at its
//! end (DOPRI5's c = 1 stages 6 and 7, DOP853's 12 and 13) must see the load just
//! before the jump (the step integrates the interval before it: DOPRI5's b₆ ≠ 0), and
//! the next step must start from the acceleration after it. Checked against the closed
//! form (a step load mid-span), exact stepping (a rectangular pulse, zero-order hold on
//! a grid through both edges) and the 50-digit quarter-car bump rows, with the rejected
//! steps counted.

use vibration::forcing::{self as fc, Bump, Load, RectangularPulse, RoadInput, Step};
use vibration::integrate::{
    Adaptive, DormandPrince54, DormandPrince853, EmbeddedPair, Newmark, Output, RungeKutta4,
    Simulation, StateTransition,
};
use vibration::{ClosedForm, MassSpringDamper, QuarterCar, QuarterCarParameters, VibrationError};

fn both(tol: f64) -> (DormandPrince54<f64>, DormandPrince853<f64>) {
    (
        DormandPrince54::new(tol, tol).unwrap(),
        DormandPrince853::new(tol, tol).unwrap(),
    )
}

/// A step load switching on at a time that is not a float-friendly number.
fn step_case<P: EmbeddedPair<f64>>(m: &Adaptive<f64, P>, tol: f64) -> (f64, usize, usize) {
    let s = MassSpringDamper::new(1.0, 0.4, 25.0).unwrap();
    let (t_on, f0) = (1.2345_f64, 3.0_f64);
    let step = Step::new(f0, t_on).unwrap();
    let unit = s.step_response(Step::constant(f0).unwrap()).unwrap();
    // From rest at x = 0.02 (a free response before the jump), so the steps before it
    // are not trivially exact.
    let free = s.free_response(0.02, 0.0).unwrap();
    let run = Simulation::new(&s, &step)
        .initial(0.02, 0.0)
        .span(0.0, 5.0)
        .unwrap()
        .run(m, Output::steps())
        .unwrap();
    let k = run
        .times()
        .iter()
        .position(|&t| t == t_on)
        .expect("a step ends at t_on");
    // The acceleration recorded at t_on is the one after the jump.
    let at = free.at(t_on).unwrap();
    let a_after = f0 - 0.4 * at.v - 25.0 * at.x;
    assert!(
        (run.accelerations()[k] - a_after).abs() < 1e3 * tol,
        "{}",
        run.accelerations()[k]
    );
    let worst = run
        .times()
        .iter()
        .zip(run.displacements())
        .map(|(&t, &x)| {
            let want = free.at(t).unwrap().x
                + if t >= t_on {
                    unit.at(t - t_on).unwrap().x
                } else {
                    0.0
                };
            (x - want).abs()
        })
        .fold(0.0, f64::max);
    (worst, run.stats().steps, run.stats().rejected)
}

#[test]
fn a_step_load_mid_span() {
    for tol in [1e-8, 1e-12] {
        let (dp, dop) = both(tol);
        let (e5, n5, r5) = step_case(&dp, tol);
        let (e8, n8, r8) = step_case(&dop, tol);
        println!(
            "step, tol {tol:e}: DP54 error {e5:.2e} ({n5} steps, {r5} rejected); DOP853 {e8:.2e} ({n8}, {r8})"
        );
        // The response is O(0.1) m; observed 0.2 … 1.3 tol.
        assert!(
            e5 < 3.0 * tol && e8 < 3.0 * tol,
            "tol {tol:e}: {e5:e}, {e8:e}"
        );
        assert!(r5 <= 6 && r8 <= 10, "rejected {r5}, {r8}");
    }
}

#[test]
fn a_rectangular_pulse_against_exact_stepping() {
    // Both edges on the grid of h = 1/64: the zero-order hold is exact there (to the
    // rounding of 320 steps, ~1e-15).
    let s = MassSpringDamper::new(1.0, 0.4, 25.0).unwrap();
    let pulse = RectangularPulse::new(3.0, 0.75, 1.25).unwrap();
    let zoh = Simulation::new(&s, &pulse)
        .initial(0.02, 0.0)
        .span(0.0, 5.0)
        .unwrap()
        .run(
            &StateTransition::zero_order_hold().with_step(1.0 / 64.0),
            Output::steps(),
        )
        .unwrap();
    for tol in [1e-8, 1e-12] {
        let (dp, dop) = both(tol);
        let mut sim = Simulation::new(&s, &pulse)
            .initial(0.02, 0.0)
            .span(0.0, 5.0)
            .unwrap();
        let grid = zoh.times().to_vec();
        for (name, run) in [
            ("DP54", sim.run(&dp, Output::at(&grid)).unwrap()),
            ("DOP853", sim.run(&dop, Output::at(&grid)).unwrap()),
        ] {
            let worst = run
                .displacements()
                .iter()
                .zip(zoh.displacements())
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
            println!(
                "pulse, tol {tol:e}: {name} worst error {worst:.2e}, {:?}",
                run.stats()
            );
            assert!(worst < 3.0 * tol, "{name} tol {tol:e}: {worst:e}");
            assert!(run.stats().rejected <= 10, "{name}: {:?}", run.stats());
        }
    }
}

#[test]
fn a_half_sine_bump_on_the_quarter_car() {
    // The bump's end is where the road's slope (so the tyre force's rate) jumps; with a
    // tyre damper the force itself jumps there. Against a reference run of DOP853 at
    // 1e-13 that is split at the bump's end by hand (two spans).
    let car = QuarterCar::new(QuarterCarParameters {
        sprung_mass: 300.0,
        unsprung_mass: 40.0,
        suspension_stiffness: 2e4,
        suspension_damping: 1.5e3,
        tyre_stiffness: 2e5,
        tyre_damping: 200.0,
    })
    .unwrap();
    let bump = Bump::half_sine(0.05, 0.5, 3.3).unwrap(); // 0.5 m at 3.3 m/s: ends at 0.1515… s
    let road = RoadInput::new(&car, bump);
    let end = 0.5 / 3.3;
    let tight = DormandPrince853::new(1e-13, 1e-15).unwrap();
    let first = Simulation::new(&car, &road)
        .span(0.0, end)
        .unwrap()
        .run(&tight, Output::steps())
        .unwrap();
    let (x1, v1) = (first.last().unwrap().x, first.last().unwrap().v);
    let second = Simulation::new(&car, &road)
        .initial(x1, v1)
        .span(end, 1.0)
        .unwrap()
        .run(&tight, Output::at(&[1.0]))
        .unwrap();
    let want = second.last().unwrap().x;
    for tol in [1e-8, 1e-11] {
        let (dp, dop) = both(tol);
        let mut sim = Simulation::new(&car, &road).span(0.0, 1.0).unwrap();
        for (name, run) in [
            ("DP54", sim.run(&dp, Output::steps()).unwrap()),
            ("DOP853", sim.run(&dop, Output::steps()).unwrap()),
        ] {
            assert!(
                run.times().contains(&end),
                "{name}: a step ends at the bump's end"
            );
            let e = (run.last().unwrap().x - want).abs().max();
            println!(
                "bump, tol {tol:e}: {name} error {:.2e} m, {:?}",
                e,
                run.stats()
            );
            assert!(e < 3.0 * tol * 0.05, "{name} tol {tol:e}: {e:e}");
        }
    }
}

/// A jump of the load exactly at t1 is landed on like any other: the last step's c = 1
/// stages see the load before it, so the run is as accurate as one with no jump in the
/// span, with at most one more rejected step (DOPRI5 and DOP853 at two tolerances).
#[test]
fn an_adaptive_run_with_a_jump_exactly_at_t1_sees_the_load_before_it() {
    let s = MassSpringDamper::<f64>::new(1.0, 0.4, 25.0).unwrap();
    let free = s.free_response(0.1, 0.0).unwrap().at(1.0).unwrap().x;
    for tol in [1e-6, 1e-10] {
        let at_t1 = Step::new(100.0, 1.0).unwrap(); // off on [0, 1), on at 1
        let later = Step::new(100.0, 5.0).unwrap(); // off on the whole span
        let r = |f: &Step<f64>, dp: bool| {
            let mut sim = Simulation::new(&s, f)
                .initial(0.1, 0.0)
                .span(0.0, 1.0)
                .unwrap();
            let run = if dp {
                sim.run(&crate::integrate::dopri5_at(tol), Output::steps())
            } else {
                sim.run(&crate::integrate::dop853_at(tol), Output::steps())
            }
            .unwrap();
            (
                (run.last().unwrap().x - free).abs(),
                run.stats().steps,
                run.stats().rejected,
            )
        };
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

/// RK4 with a step load whose switch is on the grid keeps its fourth order: the step
/// ending there integrates up to the jump with the load before it (the error falls more
/// than tenfold when h halves).
#[test]
fn rk4_jump_on_the_grid_keeps_fourth_order() {
    let s = MassSpringDamper::<f64>::new(1.0, 0.4, 25.0).unwrap();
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

/// A (buggy) `next_discontinuity`.
type NextJump = fn(f64) -> Option<f64>;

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

/// A user `Load` whose `next_discontinuity` breaks its contract (a time not after the
/// current one, NaN, −∞, one creeping an ulp at a time) gives a typed error or a run that
/// ignores it, never a hang.
#[test]
fn a_next_discontinuity_that_breaks_its_contract_is_a_typed_error() {
    let s = MassSpringDamper::<f64>::new(1.0, 0.4, 25.0).unwrap();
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
            .run(
                &crate::integrate::dopri5_at(1e-8).with_max_steps(100_000),
                Output::steps(),
            );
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

/// A step load switched on at a grid time, `6 · 0.1 = 0.6000000000000001`, stepped
/// exactly with a zero-order hold (exact for a piecewise-constant load whose jumps are on
/// the grid). Step 5 ends at `0.5 + 0.1 = 0.6`, one ulp before the switch, where the load
/// is off; the step starting at the grid time sees the load on (the driver passes the grid
/// time to the step, and the load cache compares times exactly), so every point is within
/// 1e-13 of the step response (x(0.7) = 9.66e-3, not 0).
#[test]
fn a_jump_on_the_grid_is_seen_by_the_step_that_starts_there() {
    let s = MassSpringDamper::<f64>::new(1.0, 0.4, 25.0).unwrap();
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

/// A jump 1 ulp *after* a grid time is landed on like one at it. With h = 0.03 from 0
/// the grid time 11·0.03 = 0.32999999999999996 is one ulp below a step load's switch-on
/// at 0.33: the step ending there sees the load off, and the next step must start from the
/// acceleration after the jump (RK4 and Newmark drop in order if it starts from the one
/// before). The two loads' exact responses differ by ~1e-16, so the two runs must agree
/// to within 10 times RK4's (Newmark's) own error.
#[test]
fn a_jump_one_ulp_after_a_grid_time_is_landed_on() {
    let s = MassSpringDamper::<f64>::new(1.0, 0.4, 25.0).unwrap();
    let grid: f64 = 0.03 * 11.0;
    assert!(grid < 0.33 && grid.next_up() == 0.33);
    let on_grid = Step::new(25.0, grid).unwrap();
    let after = Step::new(25.0, 0.33).unwrap();
    let exact = s.step_response(Step::constant(25.0).unwrap()).unwrap();
    let x_exact = exact.at(3.0 - grid).unwrap().x;
    for (name, m) in [
        (
            "RK4",
            vibration::integrate::Method::by_name("RK4", 0.03, 1e-6, 1e-6).unwrap(),
        ),
        (
            "Newmark",
            Newmark::average_acceleration().with_step(0.03).into(),
        ),
    ] {
        let r = |f: &Step<f64>| {
            Simulation::new(&s, f)
                .span(0.0, 3.0)
                .unwrap()
                .run(&m, Output::steps())
                .unwrap()
                .last()
                .unwrap()
                .x
        };
        let (a, b) = (r(&on_grid), r(&after));
        let err_on_grid = (a - x_exact).abs();
        assert!(
            (a - b).abs() < 10.0 * err_on_grid + 1e-12,
            "{name}: jump on the grid {a} (error {err_on_grid:e}), 1 ulp after it {b} (differs by {:e})",
            (a - b).abs()
        );
    }
}

/// A jump at t = 0 near a grid time from a negative t0 is landed on: from t0 = −0.3
/// with h = 0.025 the grid time −0.3 + 12·0.025 is 5.6e-17, not 0, so "within 4 ulps of
/// its grid time" must not be relative to the grid time itself. The same run from
/// t0 = −0.1 (grid time −0.1 + 4·0.025 = 0 exactly) lands on it. Both start at rest with
/// the load off, so both have the same exact solution up to ~1e-16 at t = 3, and RK4 from
/// −0.3 must be as accurate as from −0.1.
#[test]
fn a_jump_at_t_zero_on_a_grid_from_negative_t0_is_landed_on() {
    let s = MassSpringDamper::<f64>::new(1.0, 0.4, 25.0).unwrap();
    let f = Step::new(25.0, 0.0).unwrap();
    let exact = s
        .step_response(Step::constant(25.0).unwrap())
        .unwrap()
        .at(3.0)
        .unwrap()
        .x;
    let run = |t0: f64| {
        Simulation::new(&s, &f)
            .span(t0, 3.0)
            .unwrap()
            .run(&RungeKutta4.with_step(0.025), Output::steps())
            .unwrap()
            .last()
            .unwrap()
            .x
    };
    let (a, b) = (run(-0.1), run(-0.3));
    let (ea, eb) = ((a - exact).abs(), (b - exact).abs());
    assert!(
        eb < 4.0 * ea + 1e-12,
        "from −0.1 (grid time 0): error {ea:e}; from −0.3 (grid time 5.6e-17): error {eb:e}"
    );
}

/// A record that ends at a nonzero value jumps to 0 *after* its last sample: its value
/// at the jump time is the left value (`force(t_last) = values[n−1]`), where a [`Step`]
/// has its right value (`force(t_on) = F`). The landing step's restart must take the load
/// after the jump, not the record's last value. The same load as a sum of two steps (on
/// at 0, off at 1) has the same exact solution (they differ at the one point t = 1): RK4,
/// Newmark and HHT-α are as accurate on the record as on the two steps.
#[test]
fn a_record_that_ends_nonzero_restarts_after_its_end() {
    let s = MassSpringDamper::<f64>::new(1.0, 0.4, 25.0).unwrap();
    let rec = fc::Sampled::new(vec![0.0, 1.0], vec![25.0, 25.0]).unwrap();
    assert_eq!(fc::Forcing::next_jump(&rec, 0.5), Some(1.0));
    let steps = Step::new(25.0, 0.0)
        .unwrap()
        .plus(Step::new(-25.0, 1.0).unwrap());
    let mut bad = Vec::new();
    for (name, m) in [
        (
            "RK4",
            vibration::integrate::Method::from(RungeKutta4.with_step(0.01)),
        ),
        (
            "Newmark",
            Newmark::average_acceleration().with_step(0.01).into(),
        ),
        (
            "HHT",
            vibration::integrate::HhtAlpha::new(-0.1)
                .unwrap()
                .with_step(0.01)
                .into(),
        ),
    ] {
        let a = Simulation::new(&s, &rec)
            .span(0.0, 3.0)
            .unwrap()
            .run(&m, Output::steps())
            .unwrap()
            .last()
            .unwrap()
            .x;
        let b = Simulation::new(&s, &steps)
            .span(0.0, 3.0)
            .unwrap()
            .run(&m, Output::steps())
            .unwrap()
            .last()
            .unwrap()
            .x;
        // The exact response: the step response minus the step response delayed by 1.
        let sr = s.step_response(Step::constant(25.0).unwrap()).unwrap();
        let exact = sr.at(3.0).unwrap().x - sr.at(2.0).unwrap().x;
        let (ea, eb) = ((a - exact).abs(), (b - exact).abs());
        if ea > 4.0 * eb + 1e-13 {
            bad.push(format!(
                "{name}: record error {ea:e}, the same load as two steps {eb:e}"
            ));
        }
    }
    assert!(bad.is_empty(), "{bad:#?}");
}

/// The adaptive driver's restart after a record's nonzero end takes the load after the
/// jump too: DOPRI5 on the record is as accurate as on the same load as two steps, with at
/// most two more rejected steps.
#[test]
fn adaptive_restart_after_a_record_that_ends_nonzero() {
    let s = MassSpringDamper::<f64>::new(1.0, 0.4, 25.0).unwrap();
    let rec = fc::Sampled::new(vec![0.0, 1.0], vec![25.0, 25.0]).unwrap();
    let steps = Step::new(25.0, 0.0)
        .unwrap()
        .plus(Step::new(-25.0, 1.0).unwrap());
    let dp = vibration::integrate::DormandPrince54::new(1e-9, 1e-9).unwrap();
    let a = Simulation::new(&s, &rec)
        .span(0.0, 3.0)
        .unwrap()
        .run(&dp, Output::steps())
        .unwrap();
    let b = Simulation::new(&s, &steps)
        .span(0.0, 3.0)
        .unwrap()
        .run(&dp, Output::steps())
        .unwrap();
    let sr = s.step_response(Step::constant(25.0).unwrap()).unwrap();
    let exact = sr.at(3.0).unwrap().x - sr.at(2.0).unwrap().x;
    let (ea, eb) = (
        (a.last().unwrap().x - exact).abs(),
        (b.last().unwrap().x - exact).abs(),
    );
    let (ra, rb) = (a.stats().rejected, b.stats().rejected);
    assert!(
        ea < 4.0 * eb + 1e-12 && ra <= rb + 2,
        "record: error {ea:e}, {ra} rejected; two steps: error {eb:e}, {rb} rejected"
    );
}
