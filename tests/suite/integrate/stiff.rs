//! The stiff adaptive method, [`Esdirk43`] (ESDIRK4(3)6L[2]SA), on the one driver: the
//! closed form of one degree of freedom (every step and a grid), events, a stiff two-mode
//! chain against exact stepping, the loads' jumps and kinks, budgets and typed errors,
//! f32 past its precision, and the 80-DOF cantilever of the target against its 50-digit
//! reference (`tests/data/reference/cantilever_pulse.json`). (The scheme's order
//! conditions, stability function, fixed-step order, dense output's order and error
//! filter are unit tests of `src/integrate/esdirk.rs`; its allocation-free steps are
//! checked with every method in `tests/no_alloc`.)

use nalgebra::DVector;
use vibration::forcing::{AtDof, HalfSinePulse, Load, Step};
use vibration::integrate::{
    Control, Direction, DormandPrince54, Esdirk43, Event, Newmark, Output, Simulation,
    StateTransition, Stats,
};
use vibration::modal::Rayleigh;
use vibration::structures::{Beam, BeamProperties, BeamSupport};
use vibration::{
    ChainLink, ClosedForm, MassSpringDamper, MdofSystem, Real, SecondOrderSystem, VibrationError,
};

/// The damped, harmonically forced oscillator of the crate's integrator tests, from
/// `x = 0.1`: the largest error over every step end and over a grid of 0.01 s, relative
/// to the amplitude (about 0.1), against the closed form.
fn sdof_errors<T: Real>(rtol: T, atol: T) -> (f64, f64, Stats) {
    let s = MassSpringDamper::new(T::one(), T::lit(0.4), T::lit(25.0)).unwrap();
    let f = vibration::forcing::Harmonic::cosine(T::lit(2.0), T::lit(4.5)).unwrap();
    let exact = s.harmonic_response(f, T::lit(0.1), T::zero()).unwrap();
    let method = Esdirk43::new(rtol, atol).unwrap();
    let err = |t: &[T], x: &[T]| {
        t.iter()
            .zip(x)
            .map(|(t, x)| (x.to_f64() - exact.at(*t).unwrap().x.to_f64()).abs() / 0.1)
            .fold(0.0, f64::max)
    };
    let mut sim = Simulation::new(&s, &f)
        .initial(T::lit(0.1), T::zero())
        .span(T::zero(), T::lit(10.0))
        .unwrap();
    let steps = sim.run(&method, Output::steps()).unwrap();
    let grid: Vec<T> = (0..=1000).map(|k| T::lit(k as f64 * 0.01)).collect();
    let dense = sim.run(&method, Output::at(&grid)).unwrap();
    assert_eq!(dense.len(), grid.len());
    let st = steps.stats();
    (
        err(steps.times(), steps.displacements()),
        err(dense.times(), dense.displacements()),
        st,
    )
}

/// Every step end and every dense output within about 110 rtol of the amplitude of the
/// closed form, at every tolerance (the control is of the error per step: over 10 s the
/// run takes 220 to 7000 steps, and the global error is that multiple of rtol from 1e-4
/// to 1e-12, so it falls in proportion to the tolerance); the f32 run at 1e-5 (≥ 10 ε of
/// f32) alike. Few factorisations (the ladder of steps keeps them), six solves an
/// attempt and two more a rejection (its rounding check), five load evaluations an attempt besides the initial acceleration and the
/// initial-step estimate.
#[test]
fn one_degree_of_freedom_matches_the_closed_form() {
    let mut last = f64::NAN;
    for rtol in [1e-6, 1e-8, 1e-10] {
        let (e_steps, e_dense, stats) = sdof_errors(rtol, rtol * 1e-2);
        println!("f64 rtol {rtol:e}: steps {e_steps:.2e}, grid {e_dense:.2e}, {stats:?}");
        assert!(e_steps < 150.0 * rtol && e_dense < 150.0 * rtol);
        assert!(stats.factorizations * 20 < stats.steps);
        let attempts = stats.steps + stats.rejected;
        assert_eq!(stats.linear_solves, 6 * attempts + 2 * stats.rejected);
        assert_eq!(stats.evaluations, 2 + 5 * attempts);
        assert_eq!(stats.stability_limited, 0);
        if last.is_finite() {
            let ratio = last / e_steps;
            assert!(ratio > 50.0 && ratio < 200.0, "{ratio}"); // tolerance proportionality
        }
        last = e_steps;
    }
    let (e_steps, e_dense, stats) = sdof_errors(1e-5_f32, 1e-7);
    println!("f32 rtol 1e-5: steps {e_steps:.2e}, grid {e_dense:.2e}, {stats:?}");
    assert!(e_steps < 150.0 * 1e-5 && e_dense < 150.0 * 1e-5);
}

/// Events through the shared recorder, located on the dense output: the zero
/// crossings of the free decay `x = e^{−ζωt}(…)` of the oscillator within 1e-6 s of the
/// closed form's (the interpolant's error at rtol 1e-10), a terminal peak ending the
/// run there; an observer stops the run; the run-time `Method` is the same method bit
/// for bit.
#[test]
fn events_observer_and_the_method_list() {
    let s = MassSpringDamper::new(1.0, 0.4, 25.0).unwrap();
    let f = Step::constant(0.0).unwrap();
    let exact = s.free_response(0.1, 0.0).unwrap();
    let mut sim = Simulation::new(&s, &f)
        .initial(0.1, 0.0)
        .span(0.0, 5.0)
        .unwrap();
    let m = Esdirk43::new(1e-10, 1e-12).unwrap();
    let ev = [Event::zero_crossing(0, Direction::Either)];
    let run = sim.run(&m, Output::steps().with_events(&ev)).unwrap();
    // x = 0.1 e^{−0.2 t} (cos ω_d t + (0.2/ω_d) sin ω_d t): zeros where tan ω_d t = −ω_d/0.2.
    let wd = (25.0_f64 - 0.04).sqrt();
    let first = (std::f64::consts::PI - (wd / 0.2).atan()) / wd;
    let zeros: Vec<f64> = (0..)
        .map(|k| first + k as f64 * std::f64::consts::PI / wd)
        .take_while(|&t| t <= 5.0)
        .collect();
    let hits = run.events();
    assert_eq!(hits.len(), zeros.len());
    for (k, (h, &te)) in hits.iter().zip(&zeros).enumerate() {
        assert!(
            (h.state.t - te).abs() < 1e-6,
            "crossing {k}: {} vs {te}",
            h.state.t
        );
        assert!(exact.at(h.state.t).unwrap().x.abs() < 1e-7);
    }
    let peak = [Event::peak(0).terminal()];
    let run = sim.run(&m, Output::steps().with_events(&peak)).unwrap();
    let end = run.last().unwrap();
    // The first maximum after t = 0: v = 0 at ω_d t = π (a minimum), 2π (a maximum).
    assert!(run.stats().stopped && (end.t - 2.0 * std::f64::consts::PI / wd).abs() < 1e-6);
    let mut seen = 0;
    let run = sim
        .run(
            &m,
            Output::observe(&mut |st| {
                seen += 1;
                if st.t > 1.0 {
                    Control::Stop
                } else {
                    Control::Continue
                }
            }),
        )
        .unwrap();
    assert!(run.stats().stopped && run.last().unwrap().t > 1.0 && seen > 2);
    let by_name =
        vibration::integrate::Method::by_name("esdirk4(3)6l[2]sa", 1.0, 1e-10, 1e-12).unwrap();
    assert!(by_name.is_adaptive() && by_name.order() == 4);
    let a = sim.run(&by_name, Output::steps()).unwrap();
    let b = sim.run(&m, Output::steps()).unwrap();
    assert_eq!(a.last(), b.last());
    assert_eq!(a.stats(), b.stats());
}

/// A slow mode (ω ≈ 10 rad/s, ζ ≈ 0.01) swinging at 0.1 m and a stiff, well-damped one
/// (a spring of `k` N/m to a 10 g mass, ζ ≈ 0.5: for `k = 1e8`, ω ≈ 1e5 rad/s); at
/// 0.5 s a pair of opposite forces `±force` across the stiff spring switches on (its rest
/// length changes by `force/k`, the slow mode's equilibrium does not). Exact stepping
/// (zero-order hold, the jump on its grid) is the reference.
fn two_mode<T: Real>(k: T, force: T) -> (MdofSystem<T>, impl Load<T> + Clone) {
    let links = [
        ChainLink {
            mass: T::one(),
            stiffness: T::lit(100.0),
            damping: T::lit(0.2),
        },
        ChainLink {
            mass: T::lit(1e-2),
            stiffness: k,
            damping: (k * T::lit(1e-2)).sqrt(),
        },
    ];
    let sys = MdofSystem::chain(&links).unwrap();
    let on = T::lit(0.5);
    let f = AtDof::new(2, 1, Step::new(force, on).unwrap())
        .unwrap()
        .plus(AtDof::new(2, 0, Step::new(-force, on).unwrap()).unwrap());
    (sys, f)
}

/// The largest error on a 1 ms grid over [0, 1] s (x and v/ω₁, relative to the 0.1 m
/// amplitude) against the f64 reference, the counts, and the steps in (0.5, 0.6) s.
fn two_mode_run<T: Real>(
    k: f64,
    force: f64,
    rtol: T,
) -> Result<(f64, Stats, usize), VibrationError> {
    let (sys, f) = two_mode(k, force);
    let grid: Vec<f64> = (0..=1000).map(|k| k as f64 * 1e-3).collect();
    let exact = Simulation::new(&sys, &f)
        .initial(DVector::from_element(2, 0.1), DVector::zeros(2))
        .span(0.0, 1.0)
        .unwrap()
        .run(
            &StateTransition::zero_order_hold().with_step(1e-4),
            Output::at(&grid),
        )
        .unwrap();
    let (sys, f) = two_mode(T::lit(k), T::lit(force));
    let grid: Vec<T> = grid.iter().map(|&t| T::lit(t)).collect();
    let method = Esdirk43::new(rtol, rtol * T::lit(1e-3))?;
    let mut sim = Simulation::new(&sys, &f)
        .initial(DVector::from_element(2, T::lit(0.1)), DVector::zeros(2))
        .span(T::zero(), T::one())?;
    let out = sim.run(&method, Output::at(&grid))?;
    let mut worst = 0.0_f64;
    for i in 0..out.len() {
        let (x, v) = (&out.displacements()[i], &out.velocities()[i]);
        let (ex, ev) = (&exact.displacements()[i], &exact.velocities()[i]);
        for j in 0..2 {
            worst = worst
                .max((x[j].to_f64() - ex[j]).abs())
                .max((v[j].to_f64() - ev[j]).abs() / 10.0);
        }
    }
    let ends = sim.run(&method, Output::steps())?;
    let after = ends
        .times()
        .iter()
        .filter(|&&t| t > T::lit(0.5) && t < T::lit(0.6))
        .count();
    Ok((worst / 0.1, out.stats(), after))
}

/// Within the tolerance's reach on both modes (the global error over 1.6 slow periods
/// is 15 to 35 rtol of the amplitude, the most at 1e-4, in the dense output over its
/// longest steps); at rtol 1e-4 the run steps over the stiff mode's transient after the
/// jump (the filtered estimate: see the unit tests of the filter) with at most two
/// rejections. f32 at rtol 1e-4 on a stiff spring of 1e6 N/m (ω ≈ 1e4 rad/s, |hλ| ≈
/// 100 at the slow mode's steps) alike.
#[test]
fn stiff_two_mode_chain() {
    for rtol in [1e-4, 1e-6] {
        let (e, st, after) = two_mode_run(1e8, 1e3, rtol).unwrap();
        println!("rtol {rtol:e}: {e:.2e} {st:?}, {after} steps in (0.5, 0.6)");
        assert!(e < 50.0 * rtol);
        if rtol == 1e-4 {
            assert!(after <= 2 && st.rejected <= 2, "{st:?}");
        }
    }
    let (e, stats, _) = two_mode_run(1e6, 10.0, 1e-4_f32).unwrap();
    println!("f32: {e:.2e} {stats:?}");
    assert!(e < 50.0 * 1e-4);
}

/// f32 past its precision is a typed error, not a result: on the 1e8 N/m spring the
/// force of one ulp of x = 0.1 across it (0.75 N) moves the 10 g mass's velocity by
/// 75 m/s² of noise, far above the tolerance's reach, and the filtered estimate of the
/// stiff mode does not fall as the step does (`1/|γhλ|`): the run reports
/// `ToleranceBelowRounding` (stepping on, it took 15,547 steps and ended 18 % off). At
/// 1e7 N/m and rtol 1e-5 alike; at rtol 1e-4 on 1e7 N/m and on 1e6 N/m it runs, within
/// 50 rtol of exact stepping (the bound of the f64 runs above).
#[test]
fn f32_past_its_precision_is_an_error() {
    for (k, force, rtol) in [(1e8, 1e3, 1e-4_f32), (1e8, 1e3, 1e-3), (1e7, 1e2, 1e-5)] {
        let r = two_mode_run(k, force, rtol);
        assert!(
            matches!(r, Err(VibrationError::ToleranceBelowRounding { .. })),
            "k = {k:e}, rtol = {rtol:e}: {r:?}"
        );
    }
    for (k, force, rtol) in [(1e7, 1e2, 1e-4_f32), (1e6, 10.0, 1e-4)] {
        let (e, stats, _) = two_mode_run(k, force, rtol).unwrap();
        println!("f32 k = {k:e}, rtol {rtol:e}: {e:.2e} {stats:?}");
        assert!(e < 50.0 * rtol as f64, "{e}");
    }
    // f64 on the stiffest spring runs to its tolerance (above).
    assert!(two_mode_run(1e8, 1e3, 1e-6_f64).is_ok());
}

/// Steps land on the load's declared times: a rectangular pulse's edges (jumps: the run
/// restarts after each, one evaluation more) and a half-sine pulse's ends (kinks: no
/// restart), and the response is within 100 rtol of the static deflection 0.08 m (as
/// the global error of a smooth run, see above: no loss at the discontinuities) of the
/// closed form (two step responses for the rectangle) and of exact stepping (the
/// harmonic hold, exact for the half-sine).
#[test]
fn steps_land_on_jumps_and_kinks() {
    let s = MassSpringDamper::new(1.0_f64, 0.4, 25.0).unwrap();
    let m = Esdirk43::new(1e-9, 1e-11).unwrap();
    let edges = (1.0, 1.5);
    // Rectangle of 2 N on [1, 1.5) s: x = u(t − 1) − u(t − 1.5) with the step response u.
    let rect = vibration::forcing::RectangularPulse::new(2.0, edges.0, 0.5).unwrap();
    let up = s.step_response(Step::new(2.0, edges.0).unwrap()).unwrap();
    let down = s.step_response(Step::new(2.0, edges.1).unwrap()).unwrap();
    let run = Simulation::new(&s, &rect)
        .span(0.0, 4.0)
        .unwrap()
        .run(&m, Output::steps())
        .unwrap();
    for e in [edges.0, edges.1] {
        assert!(run.times().contains(&e), "no step ends at {e}");
    }
    let stats = run.stats();
    let attempts = stats.steps + stats.rejected;
    // The initial acceleration, the initial-step estimate, five a stage set, two restarts.
    assert_eq!(stats.evaluations, 2 + 5 * attempts + 2);
    let worst = run
        .times()
        .iter()
        .zip(run.displacements())
        .map(|(t, x)| (x - (up.at(*t).unwrap().x - down.at(*t).unwrap().x)).abs())
        .fold(0.0, f64::max);
    println!("rectangle: {stats:?}, largest error {worst:.2e} (static 0.08)");
    assert!(worst < 100.0 * 1e-9 * 0.08);
    // Half-sine of 2 N on [1, 1.5] s: its ends are kinks.
    let hs = HalfSinePulse::new(2.0, edges.0, 0.5).unwrap();
    let mut sim = Simulation::new(&s, &hs).span(0.0, 4.0).unwrap();
    let run = sim.run(&m, Output::steps()).unwrap();
    for e in [edges.0, edges.1] {
        assert!(run.times().contains(&e), "no step ends at {e}");
    }
    let stats = run.stats();
    assert_eq!(stats.evaluations, 2 + 5 * (stats.steps + stats.rejected));
    // The reference: exact stepping with the harmonic hold (exact for a sine) on the
    // pulse, then free vibration, at steps of 1/128 s (the ends on the grid).
    let hold = StateTransition::harmonic_hold(std::f64::consts::PI / 0.5).unwrap();
    let exact = sim
        .run(&hold.with_step(1.0 / 128.0), Output::at(run.times()))
        .unwrap();
    let worst = run
        .displacements()
        .iter()
        .zip(exact.displacements())
        .map(|(x, e)| (x - e).abs())
        .fold(0.0, f64::max);
    println!("half-sine: {stats:?}, largest error {worst:.2e}");
    assert!(worst < 100.0 * 1e-9 * 0.08);
    // f32 at rtol 1e-5: the steps land on the edges (the f32 times of 1 and 1.5), the
    // response within 150 rtol of the static deflection of the f64 closed form.
    let s32 = MassSpringDamper::new(1.0_f32, 0.4, 25.0).unwrap();
    let rect32 = vibration::forcing::RectangularPulse::new(2.0_f32, 1.0, 0.5).unwrap();
    let run = Simulation::new(&s32, &rect32)
        .span(0.0, 4.0)
        .unwrap()
        .run(&Esdirk43::new(1e-5_f32, 1e-7).unwrap(), Output::steps())
        .unwrap();
    for e in [1.0_f32, 1.5] {
        assert!(run.times().contains(&e), "f32: no step ends at {e}");
    }
    let worst = run
        .times()
        .iter()
        .zip(run.displacements())
        .map(|(&t, &x)| {
            let t = t as f64;
            (x as f64 - (up.at(t).unwrap().x - down.at(t).unwrap().x)).abs()
        })
        .fold(0.0, f64::max);
    println!(
        "f32 rectangle: {:?}, largest error {worst:.2e}",
        run.stats()
    );
    assert!(worst < 150.0 * 1e-5 * 0.08);
}

/// The run's budgets and bounds are the shared adaptive ones, and what goes wrong is a
/// typed error: the method's step budget and the simulation's, a minimum step the
/// tolerance needs to go below, per-component tolerances of the wrong length.
#[test]
fn budgets_and_typed_errors() {
    let s = MassSpringDamper::new(1.0, 0.4, 25.0).unwrap();
    let f = vibration::forcing::Harmonic::cosine(2.0, 4.5).unwrap();
    let mut sim = Simulation::new(&s, &f).span(0.0, 10.0).unwrap();
    let m = Esdirk43::new(1e-10, 1e-12).unwrap();
    let e = sim
        .run(&m.clone().with_max_steps(10), Output::steps())
        .unwrap_err();
    assert!(
        matches!(e, VibrationError::MaxStepsExceeded { steps: 10, .. }),
        "{e:?}"
    );
    let mut capped = Simulation::new(&s, &f)
        .span(0.0, 10.0)
        .unwrap()
        .max_steps(7);
    let e = capped.run(&m, Output::steps()).unwrap_err();
    assert!(
        matches!(e, VibrationError::MaxStepsExceeded { steps: 7, .. }),
        "{e:?}"
    );
    let bounded = m.clone().with_step_bounds(0.5, 1.0).unwrap();
    let e = sim.run(&bounded, Output::steps()).unwrap_err();
    assert!(
        matches!(e, VibrationError::StepSizeUnderflow { .. }),
        "{e:?}"
    );
    let per = m.clone().with_component_atol(vec![1e-9; 3]).unwrap();
    let e = sim.run(&per, Output::steps()).unwrap_err();
    assert_eq!(
        e,
        VibrationError::StateSize {
            expected: 2,
            got: 3
        }
    );
}

/// The target's reference, from `tools/cantilever_pulse_reference.py`.
struct Reference {
    alpha: f64,
    beta: f64,
    omega: Vec<f64>,
    peak: f64,
    times: Vec<f64>,
    tip: Vec<f64>,
}

fn reference() -> Reference {
    let path = format!(
        "{}/tests/data/reference/cantilever_pulse.json",
        env!("CARGO_MANIFEST_DIR")
    );
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    let list = |k: &str| -> Vec<f64> {
        v[k].as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect()
    };
    Reference {
        alpha: v["alpha"].as_f64().unwrap(),
        beta: v["beta"].as_f64().unwrap(),
        omega: list("omega"),
        peak: v["peak"].as_f64().unwrap(),
        times: list("times"),
        tip: list("tip"),
    }
}

/// The 80-DOF cantilever of the target: steel, 1 m, a 20 × 20 mm section (EI = 2800 N·m²,
/// ρA = 3.14 kg/m), 40 Hermite elements, Rayleigh damping `alpha M + beta K`; the tip
/// deflection's index; the 500 N, 1 ms half-sine pulse there.
#[allow(clippy::approx_constant)] // ρA = 7850 kg/m³ · 4e-4 m² = 3.14 kg/m, not π
fn cantilever(alpha: f64, beta: f64) -> (Beam<f64>, usize, AtDof<HalfSinePulse<f64>>) {
    let p = BeamProperties {
        length: 1.0,
        flexural_rigidity: 2800.0,
        mass_per_length: 3.14,
    };
    let beam = Beam::new(p, BeamSupport::Cantilever, 40)
        .unwrap()
        .with_rayleigh_damping(alpha, beta)
        .unwrap();
    let tip = beam.deflection_dof(40).unwrap();
    let load = AtDof::new(80, tip, HalfSinePulse::new(500.0, 0.0, 1e-3).unwrap()).unwrap();
    (beam, tip, load)
}

/// The target's settings: rtol 1e-6 and atol 1e-9 (m, rad, m/s and rad/s alike: 2.4e-7
/// of the peak tip deflection, 4e-3 m).
fn target_method() -> Esdirk43<f64> {
    Esdirk43::new(1e-6, 1e-9).unwrap()
}

/// The steps fixed-step `Newmark::average_acceleration` needs to meet 1e-5 of the peak
/// over the 0.5 s on the same grid (h = 1e-4/2ᵏ s, halved until it does: h = 1.5625e-6 s,
/// see `cantilever_comparison`).
const NEWMARK_STEPS: usize = 320_000;

/// The target's run over `[0, t1]`: the largest tip deflection error on the reference's
/// grid there, relative to the peak, and the counts. Checks first that the problem is the
/// reference's: the crate's first four frequencies are the reference's, and its Rayleigh
/// fit at 1 % on modes 1 and 2 gives the reference's α, β (the reference is exact for
/// those two doubles).
fn cantilever_target(t1: f64) -> (f64, Stats) {
    let r = reference();
    let (beam, tip, load) = cantilever(r.alpha, r.beta);
    let w = cantilever(0.0, 0.0).0.natural_frequencies().unwrap();
    for (w, r) in w.iter().zip(&r.omega) {
        assert!((w.value() / r - 1.0).abs() < 1e-12);
    }
    let fit = Rayleigh::fit(w[0], 0.01, w[1], 0.01).unwrap();
    assert!((fit.alpha / r.alpha - 1.0).abs() < 1e-12);
    assert!((fit.beta / r.beta - 1.0).abs() < 1e-12);
    let n = r.times.iter().filter(|&&t| t <= t1).count();
    let grid = &r.times[..n];
    let out = Simulation::new(beam.system(), &load)
        .span(0.0, t1)
        .unwrap()
        .run(&target_method(), Output::at(grid))
        .unwrap();
    assert_eq!(out.len(), n);
    let worst = out
        .displacements()
        .iter()
        .zip(&r.tip)
        .map(|(x, e)| (x[tip] - e).abs())
        .fold(0.0, f64::max);
    (worst / r.peak.abs(), out.stats())
}

/// The target: the 40-element cantilever under the tip pulse, 0.5 s, at rtol 1e-6: the
/// tip deflection within 1e-5 of its peak of the 50-digit reference at every 0.1 ms, in
/// fewer steps than fixed-step Newmark needs for that. Ignored in a debug build (the
/// system's dense products in unoptimised nalgebra are slow there): it runs in release (`cargo test --release --test suite integrate::stiff::`); in debug the first 50 ms (the
/// pulse, the peak at 12 ms and three periods of mode 1) run below.
#[test]
#[cfg_attr(debug_assertions, ignore = "slow in debug: run in release")]
fn cantilever_tip_pulse_meets_the_target() {
    let (worst, stats) = cantilever_target(0.5);
    println!("ESDIRK4(3) at rtol 1e-6 over 0.5 s: {stats:?}, max error / peak {worst:.2e}");
    assert!(worst < 1e-5);
    assert!(stats.steps < NEWMARK_STEPS, "{} steps", stats.steps);
    assert!(stats.factorizations * 10 < stats.steps);
}

/// The target's first 50 ms: the same bound on the error (the reference is the same),
/// in a debug build too.
#[test]
fn cantilever_tip_pulse_first_50_ms() {
    let (worst, stats) = cantilever_target(0.05);
    println!("ESDIRK4(3) at rtol 1e-6 over 0.05 s: {stats:?}, max error / peak {worst:.2e}");
    assert!(worst < 1e-5);
}

/// The thread's CPU time (s), from `/proc/thread-self/schedstat` (Linux).
fn cpu_time() -> f64 {
    std::fs::read_to_string("/proc/thread-self/schedstat")
        .ok()
        .and_then(|s| s.split_whitespace().next()?.parse::<f64>().ok())
        .map_or(f64::NAN, |ns| ns * 1e-9)
}

/// The comparison of the closing note (run in release: `cargo test --release --test
/// integrate stiff::cantilever_comparison -- --ignored --nocapture`): ESDIRK4(3) at three
/// tolerances, fixed-step Newmark (average acceleration, h halved from 1e-4 s until the
/// tip is within 1e-5 of the peak) and DP5(4) at the target's tolerances over the first
/// 0.01 s.
#[test]
#[ignore = "a comparison, to run in release mode"]
fn cantilever_comparison() {
    let r = reference();
    let (beam, tip, load) = cantilever(r.alpha, r.beta);
    let error = |xs: &[DVector<f64>]| {
        xs.iter()
            .zip(&r.tip)
            .map(|(x, e)| (x[tip] - e).abs())
            .fold(0.0, f64::max)
            / r.peak.abs()
    };
    println!(
        "| method | steps | rejected | factorisations | solves | load evaluations | max error / peak | CPU s |"
    );
    println!("|---|---|---|---|---|---|---|---|");
    let mut sim = Simulation::new(beam.system(), &load)
        .span(0.0, 0.5)
        .unwrap();
    for (name, m) in [
        ("ESDIRK4(3) rtol 1e-6 atol 1e-9", target_method()),
        (
            "ESDIRK4(3) rtol 1e-7 atol 1e-10",
            Esdirk43::new(1e-7, 1e-10).unwrap(),
        ),
        (
            "ESDIRK4(3) rtol 1e-8 atol 1e-11",
            Esdirk43::new(1e-8, 1e-11).unwrap(),
        ),
    ] {
        let c = cpu_time();
        let out = sim.run(&m, Output::at(&r.times)).unwrap();
        let cpu = cpu_time() - c;
        let e = error(out.displacements());
        let st = out.stats();
        println!(
            "| {name} | {} | {} | {} | {} | {} | {e:.2e} | {cpu:.3} |",
            st.steps, st.rejected, st.factorizations, st.linear_solves, st.evaluations
        );
    }
    let mut h = 1e-4;
    loop {
        let c = cpu_time();
        let nm = sim
            .run(
                &Newmark::average_acceleration().with_step(h),
                Output::at(&r.times),
            )
            .unwrap();
        let cpu = cpu_time() - c;
        let e = error(nm.displacements());
        let st = nm.stats();
        println!(
            "| Newmark h = {h:e} | {} | 0 | 1 | {} | {} | {e:.2e} | {cpu:.3} |",
            st.steps, st.steps, st.evaluations
        );
        if e < 1e-5 {
            break;
        }
        h /= 2.0;
    }
    let span = 0.01;
    let n = r.times.iter().filter(|&&t| t <= span).count();
    let mut short = Simulation::new(beam.system(), &load)
        .span(0.0, span)
        .unwrap();
    for (name, st, e, cpu) in [
        {
            let c = cpu_time();
            let dp5 = short
                .run(
                    &DormandPrince54::new(1e-6, 1e-9).unwrap(),
                    Output::at(&r.times[..n]),
                )
                .unwrap();
            (
                "DP5(4) rtol 1e-6 atol 1e-9",
                dp5.stats(),
                error(dp5.displacements()),
                cpu_time() - c,
            )
        },
        {
            let c = cpu_time();
            let es = short
                .run(&target_method(), Output::at(&r.times[..n]))
                .unwrap();
            (
                "ESDIRK4(3) rtol 1e-6 atol 1e-9",
                es.stats(),
                error(es.displacements()),
                cpu_time() - c,
            )
        },
    ] {
        println!(
            "| {name}, 0.01 s only | {} | {} | {} | {} | {} | {e:.2e} (to 0.01 s) | {cpu:.3} |",
            st.steps, st.rejected, st.factorizations, st.linear_solves, st.evaluations
        );
    }
}

/// Writes the target's M, C, K (and the tip index, α, β) to `target/stiff/cantilever.json`
/// (`cargo test --test suite integrate::stiff::export_cantilever_matrices -- --ignored`)
/// for `tools/cantilever_scipy.py` and the reference script's check of its assembly.
#[test]
#[ignore = "writes a file for the Python scripts"]
fn export_cantilever_matrices() {
    let r = reference();
    let (beam, tip, _) = cantilever(r.alpha, r.beta);
    let rows = |m: &nalgebra::DMatrix<f64>| -> Vec<Vec<f64>> {
        (0..m.nrows())
            .map(|i| m.row(i).iter().copied().collect())
            .collect()
    };
    let sys = beam.system();
    let json = serde_json::json!({
        "mass": rows(&sys.mass_matrix()),
        "damping": rows(&sys.damping_matrix()),
        "stiffness": rows(&sys.stiffness_matrix()),
        "tip_dof": tip,
        "alpha": r.alpha,
        "beta": r.beta,
    });
    let dir = format!("{}/target/stiff", env!("CARGO_MANIFEST_DIR"));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(format!("{dir}/cantilever.json"), json.to_string()).unwrap();
}
