//! Steps that land on a declared discontinuity of the load. Loads are right-continuous
//! (a `Step` is F₀ at its start time), so the stages of a landing step that sit at its
//! end (DOPRI5's c = 1 stages 6 and 7, DOP853's 12 and 13) must see the load just
//! before the jump (the step integrates the interval before it: DOPRI5's b₆ ≠ 0), and
//! the next step must start from the acceleration after it. Checked against the closed
//! form (a step load mid-span), exact stepping (a rectangular pulse, zero-order hold on
//! a grid through both edges) and the 50-digit quarter-car bump rows, with the rejected
//! steps counted.

use vibration::forcing::{Bump, RectangularPulse, RoadInput, Step};
use vibration::integrate::Output;
use vibration::integrate::{
    Adaptive, DormandPrince54, DormandPrince853, EmbeddedPair, Simulation, StateTransition,
};
use vibration::{ClosedForm, MassSpringDamper, QuarterCar, QuarterCarParameters};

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
