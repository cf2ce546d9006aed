//! Reproducers from the review of 01c1ef8..223132e. Each test asserts the behaviour of
//! the parent commit 01c1ef8 (where it passes) and failed at 223132e: the two on
//! `acceleration_row` until it refused a ratio that underflowed to 0, the two on exact
//! stepping's carried end load until only `Integrator::advance_in_run` (the drivers'
//! call) carries it and `advance` (stepping by hand) evaluates both loads.

use vibration::forcing::Step;
use vibration::integrate::{
    Control, Dynamics, Forced, Integrator, LinearDynamics, RungeKutta4, Simulation, State,
    StateTransition,
};
use vibration::integrate::{Fixed, Output};
use vibration::{ClosedForm, MassSpringDamper, SecondOrderSystem};

/// `acceleration_row` accepts a ratio that underflowed to exactly 0: `k/m = 2⁻¹¹⁰⁰` is
/// neither subnormal nor infinite once rounded (it is 0), so the row is `Some` and the
/// spring drops out of the acceleration. The division `(f − c v − k x)/m` (the parent's
/// `r · (1/m)`) gives the exact `−2⁻⁹⁰⁰` here.
#[test]
fn a_ratio_that_underflows_to_zero_is_not_a_row_entry() {
    let (m, k) = (2f64.powi(600), 2f64.powi(-500)); // both normal, k/m = 2^-1100
    let s = MassSpringDamper::new(m, 0.0, k).unwrap();
    let x = 2f64.powi(200);
    let mut a = 0.0;
    s.acceleration(&x, &0.0, &0.0, &mut a);
    assert_eq!(a, -(2f64.powi(-900)));

    // The same in f32, with numbers of a less exotic size.
    let s = MassSpringDamper::new(1e30_f32, 0.0, 1e-20).unwrap(); // k/m = 1e-50 -> 0
    let mut a = 0.0_f32;
    s.acceleration(&1e25, &0.0, &0.0, &mut a);
    let exact = -(1e-20_f32 as f64 * 1e25_f32 as f64 / 1e30_f32 as f64);
    assert!(((a as f64 - exact) / exact).abs() < 1e-6, "{a} vs {exact}");
}

/// The consequence in a run: the system `m = 2⁶⁰⁰, k = 2⁻⁵⁰⁰` (ω₀ = 2⁻⁵⁵⁰ rad/s) over half
/// a period goes from x₀ to −x₀ (the closed form says so too); RK4 at 223132e sees no
/// spring and leaves x at x₀.
#[test]
fn a_slow_heavy_oscillator_still_oscillates() {
    let (m, k) = (2f64.powi(600), 2f64.powi(-500));
    let s = MassSpringDamper::new(m, 0.0, k).unwrap();
    let f = Step::constant(0.0).unwrap();
    let half = std::f64::consts::PI * 2f64.powi(550);
    let x0 = 2f64.powi(200);
    let run = Simulation::new(&s, &f)
        .initial(x0, 0.0)
        .span(0.0, half)
        .unwrap()
        .run(&RungeKutta4.with_step(half / 1000.0), Output::steps())
        .unwrap();
    let closed = s.free_response(x0, 0.0).unwrap().at(half).unwrap().x;
    assert!((closed / x0 + 1.0).abs() < 1e-12, "closed form {closed:e}");
    assert!(
        (run.last().unwrap().x / x0 + 1.0).abs() < 1e-9,
        "RK4 x(T)/x0 = {}",
        run.last().unwrap().x / x0
    );
}

/// A plant under a digital controller, the zero-order hold's own use case ("a digital
/// controller's output"), written as a `LinearDynamics` whose load is the held command.
/// Stepped by hand, setting the command before each step: at 01c1ef8 each step read its
/// start load, so the new command acted on the step it was set for; at 223132e the step
/// starts from the end load it kept from the step before, so every command acts one step
/// late (with the zero-order hold the end load has no weight: it is not used at all).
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
/// does not depend on the load). At 223132e the first step of the second phase starts
/// from the first phase's end load (0), not from the second load's value at 0.5.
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

/// Sanity check of the driver (passes at both commits): the driver's exact stepping
/// agrees with a hand loop that makes a fresh workspace for every step, so the carried
/// end load is right inside `Simulation`, landing steps included.
#[test]
fn the_driver_is_not_affected() {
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
