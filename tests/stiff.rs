//! The stiff adaptive method, ESDIRK4(3)6L[2]SA (`integrate::esdirk`), through its test
//! harness `run_esdirk` (a `#[doc(hidden)]` function until the shared driver runs it):
//! the closed form of one degree of freedom, fourth order at fixed steps, the dense
//! output's order, a stiff two-mode chain (with and without the error filter), the
//! loads' jumps and kinks, no allocation per step, and the 80-DOF cantilever of the
//! target against its 50-digit reference (`tests/data/reference/cantilever_pulse.json`).

#[path = "common/counting_alloc.rs"]
mod counting_alloc;

use counting_alloc::allocations_during;
use nalgebra::DVector;
use vibration::forcing::{AtDof, HalfSinePulse, Load, Step};
use vibration::integrate::esdirk::{EsdirkOptions, EsdirkStats, run_esdirk};
use vibration::integrate::{
    Control, DormandPrince54, Forced, LinearDynamics, Newmark, Simulation, StateTransition,
};
use vibration::modal::Rayleigh;
use vibration::structures::{Beam, BeamProperties, BeamSupport};
use vibration::{ChainLink, MassSpringDamper, MdofSystem, Real, ScalarSystem, SecondOrderSystem};

/// A run: the states it reports (on `grid`, or every step without one) and the counts.
#[allow(clippy::type_complexity)]
fn run<T: Real, D: LinearDynamics<T>>(
    d: &mut D,
    x0: &D::Coords,
    v0: &D::Coords,
    span: (T, T),
    options: &EsdirkOptions<T>,
    grid: Option<&[T]>,
) -> (Vec<(T, D::Coords, D::Coords)>, EsdirkStats) {
    let mut out = Vec::new();
    let stats = run_esdirk(d, x0, v0, span.0, span.1, options, grid, |s| {
        out.push((s.t, s.x.clone(), s.v.clone()));
        Control::Continue
    })
    .unwrap();
    (out, stats)
}

/// The damped, harmonically forced oscillator of the crate's integrator tests, from
/// `x = 0.1`: the largest error over every step end and over a grid of 0.01 s, relative
/// to the amplitude (about 0.1), against the closed form.
fn sdof_errors<T: Real>(rtol: T, atol: T) -> (f64, f64, EsdirkStats) {
    let s = MassSpringDamper::new(T::one(), T::lit(0.4), T::lit(25.0)).unwrap();
    let f = vibration::forcing::Harmonic::cosine(T::lit(2.0), T::lit(4.5)).unwrap();
    let exact = s.harmonic_response(f, T::lit(0.1), T::zero()).unwrap();
    let opts = EsdirkOptions::new(rtol, atol);
    let err = |out: &[(T, T, T)]| {
        out.iter()
            .map(|(t, x, _)| (x.to_f64() - exact.at(*t).unwrap().x.to_f64()).abs() / 0.1)
            .fold(0.0, f64::max)
    };
    let mut d = Forced::new(&s, &f).unwrap();
    let (steps, stats) = run(
        &mut d,
        &T::lit(0.1),
        &T::zero(),
        (T::zero(), T::lit(10.0)),
        &opts,
        None,
    );
    let grid: Vec<T> = (0..=1000).map(|k| T::lit(k as f64 * 0.01)).collect();
    let mut d = Forced::new(&s, &f).unwrap();
    let (dense, _) = run(
        &mut d,
        &T::lit(0.1),
        &T::zero(),
        (T::zero(), T::lit(10.0)),
        &opts,
        Some(&grid),
    );
    assert_eq!(dense.len(), grid.len());
    (err(&steps), err(&dense), stats)
}

/// Every step end and every dense output within about 110 rtol of the amplitude of the
/// closed form, at every tolerance (the control is of the error per step: over 10 s the
/// run takes 220 to 7000 steps, and the global error is that multiple of rtol from 1e-4
/// to 1e-12, so it falls in proportion to the tolerance); the f32 run at 1e-5 (≥ 10 ε of
/// f32) alike. Few factorisations (the ladder of steps keeps them).
#[test]
fn one_degree_of_freedom_matches_the_closed_form() {
    let mut last = f64::NAN;
    for rtol in [1e-6, 1e-8, 1e-10] {
        let (e_steps, e_dense, stats) = sdof_errors(rtol, rtol * 1e-2);
        println!("f64 rtol {rtol:e}: steps {e_steps:.2e}, grid {e_dense:.2e}, {stats:?}");
        assert!(e_steps < 150.0 * rtol && e_dense < 150.0 * rtol);
        assert!(stats.factorizations * 20 < stats.steps);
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

/// The error at 5 s of fixed steps `h` against the f64 closed form: `x`, and `x` and
/// `v/5` together; the number of factorisations checked (one, and one more for the last
/// step, which lands on 5 s and may differ from `h` by rounding).
fn fixed_step_error<T: Real>(h: T) -> (f64, f64) {
    let s64 = MassSpringDamper::new(1.0, 0.4, 25.0).unwrap();
    let f64_ = vibration::forcing::Harmonic::cosine(2.0, 4.5).unwrap();
    let exact = s64
        .harmonic_response(f64_, 0.1, 0.0)
        .unwrap()
        .at(5.0)
        .unwrap();
    let s = MassSpringDamper::new(T::one(), T::lit(0.4), T::lit(25.0)).unwrap();
    let f = vibration::forcing::Harmonic::cosine(T::lit(2.0), T::lit(4.5)).unwrap();
    let opts = EsdirkOptions {
        fixed_step: Some(h),
        ..EsdirkOptions::new(T::lit(1e-4), T::lit(1e-4))
    };
    let mut d = Forced::new(&s, &f).unwrap();
    let span = (T::zero(), T::lit(5.0));
    let (out, stats) = run(&mut d, &T::lit(0.1), &T::zero(), span, &opts, None);
    assert!(stats.factorizations <= 2, "{stats:?}");
    let (_, x, v) = out[out.len() - 1];
    let ex = (x.to_f64() - exact.x).abs();
    (ex, ex.max((v.to_f64() - exact.v).abs() / 5.0))
}

/// At fixed steps the error at the end falls as `h⁴`: halving divides it by 16 (the
/// observed order within 0.1 of 4 once `ω h ≤ 0.25`); in f32 within 0.2 of 4 over one
/// halving, 0.1 → 0.05 s (x errors 1e-4 → 6e-6, far above the run's f32 floor of about
/// 5e-7 that the smaller steps reach).
#[test]
fn fourth_order_at_fixed_steps() {
    let e: Vec<f64> = [0.05, 0.025, 0.0125, 0.00625]
        .iter()
        .map(|&h| fixed_step_error(h).1)
        .collect();
    for w in e.windows(2) {
        let order = (w[0] / w[1]).log2();
        println!("f64: errors {:.3e} → {:.3e}: order {order:.3}", w[0], w[1]);
        assert!((order - 4.0).abs() < 0.1, "{order}");
    }
    let (e1, e2) = (fixed_step_error(0.1_f32).0, fixed_step_error(0.05_f32).0);
    let order = (e1 / e2).log2();
    println!("f32: x errors {e1:.3e} → {e2:.3e}: order {order:.3}");
    assert!((order - 4.0).abs() < 0.2, "{order}");
}

/// The dense output inside one step from an exact state: `x` has the local error of
/// the step's end, `O(h⁵)` (halving `h` divides it by 32 or more: observed order ≥ 4.9),
/// `v` one order less, `O(h⁴)` (the derivative of an interpolant through ends that carry
/// the step's `O(h⁵)` error: observed ≥ 3.9), both below the global error `O(h⁴)`. The
/// first step (the quartic interpolant, without the start's acceleration) and the
/// second (the quintic) alike.
#[test]
fn dense_output_has_the_local_order() {
    let s = MassSpringDamper::new(1.0, 0.4, 25.0).unwrap();
    let f = vibration::forcing::Harmonic::cosine(2.0, 4.5).unwrap();
    let exact = s.harmonic_response(f, 0.1, 0.0).unwrap();
    let err = |h: f64, k: f64| {
        let opts = EsdirkOptions {
            fixed_step: Some(h),
            ..EsdirkOptions::new(1e-6, 1e-6)
        };
        let t = (k + 0.37) * h;
        let mut d = Forced::new(&s, &f).unwrap();
        let (out, _) = run(&mut d, &0.1, &0.0, (0.0, 2.0 * h), &opts, Some(&[t]));
        let e = exact.at(t).unwrap();
        ((out[0].1 - e.x).abs(), (out[0].2 - e.v).abs())
    };
    for k in [0.0, 1.0] {
        let e: Vec<(f64, f64)> = [0.02, 0.01, 0.005].iter().map(|&h| err(h, k)).collect();
        for w in e.windows(2) {
            let (px, pv) = ((w[0].0 / w[1].0).log2(), (w[0].1 / w[1].1).log2());
            println!(
                "step {}: x {:.2e} → {:.2e} (order {px:.2}), v {:.2e} → {:.2e} (order {pv:.2})",
                k + 1.0,
                w[0].0,
                w[1].0,
                w[0].1,
                w[1].1
            );
            assert!(px > 4.9 && pv > 3.9, "{px} {pv}");
        }
    }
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
    let f = AtDof::new(Step::new(force, on).unwrap(), 1, 2)
        .unwrap()
        .and(AtDof::new(Step::new(-force, on).unwrap(), 0, 2).unwrap());
    (sys, f)
}

/// The largest error on a 1 ms grid over [0, 1] s (x and v/ω₁, relative to the 0.1 m
/// amplitude) against the f64 reference, the counts, and the steps in (0.5, 0.6) s.
fn two_mode_run<T: Real>(k: f64, force: f64, rtol: T, filter: bool) -> (f64, EsdirkStats, usize) {
    let (sys, f) = two_mode(k, force);
    let grid: Vec<f64> = (0..=1000).map(|k| k as f64 * 1e-3).collect();
    let exact = Simulation::new(&sys, &f)
        .initial(DVector::from_element(2, 0.1), DVector::zeros(2))
        .span(0.0, 1.0)
        .unwrap()
        .run_on_grid(&StateTransition::zero_order_hold(), 1e-4, &grid)
        .unwrap();
    let (sys, f) = two_mode(T::lit(k), T::lit(force));
    let grid: Vec<T> = grid.iter().map(|&t| T::lit(t)).collect();
    let x0 = DVector::from_element(2, T::lit(0.1));
    let z = DVector::zeros(2);
    let opts = EsdirkOptions {
        filter,
        ..EsdirkOptions::new(rtol, rtol * T::lit(1e-3))
    };
    let mut d = Forced::new(&sys, &f).unwrap();
    let (out, stats) = run(&mut d, &x0, &z, (T::zero(), T::one()), &opts, Some(&grid));
    let mut worst = 0.0_f64;
    for (i, (_, x, v)) in out.iter().enumerate() {
        let (ex, ev) = (&exact.displacements()[i], &exact.velocities()[i]);
        for j in 0..2 {
            worst = worst
                .max((x[j].to_f64() - ex[j]).abs())
                .max((v[j].to_f64() - ev[j]).abs() / 10.0);
        }
    }
    let mut d = Forced::new(&sys, &f).unwrap();
    let (ends, _) = run(&mut d, &x0, &z, (T::zero(), T::one()), &opts, None);
    let after = ends
        .iter()
        .filter(|e| e.0 > T::lit(0.5) && e.0 < T::lit(0.6))
        .count();
    (worst / 0.1, stats, after)
}

/// Within the tolerance's reach on both modes (the global error over 1.6 slow periods
/// is 15 to 35 rtol of the amplitude, filtered or not, the most at 1e-4, in the dense
/// output over its longest steps), and the filter is what lets the
/// step go on over the stiff mode's transient: the unfiltered estimate of the first
/// step after the jump is about `0.15 |Δ|` in that mode (`R̂(∞) = −3/20`) for a jump
/// `Δ = F/k` of its rest length 100 times the tolerance there, the filtered one about
/// `0.6 |Δ|/|hλ|`. At rtol 1e-4 filtered the run steps over the jump with no rejection;
/// unfiltered it resolves the transient with a dozen rejected and as many more steps.
#[test]
fn stiff_two_mode_chain_and_the_filter() {
    for rtol in [1e-4, 1e-6] {
        let (e_on, on, after_on) = two_mode_run(1e8, 1e3, rtol, true);
        let (e_off, off, after_off) = two_mode_run(1e8, 1e3, rtol, false);
        println!("rtol {rtol:e}: filtered {e_on:.2e} {on:?}, {after_on} steps in (0.5, 0.6)");
        println!("rtol {rtol:e}: unfiltered {e_off:.2e} {off:?}, {after_off} steps in (0.5, 0.6)");
        assert!(e_on < 50.0 * rtol && e_off < 50.0 * rtol);
        if rtol == 1e-4 {
            assert!(after_on <= 2 && on.rejected <= 2, "{on:?}");
            assert!(after_off >= 10 && off.rejected >= 10, "{off:?}");
        }
    }
    // f32 at rtol 1e-4 on a stiff spring of 1e6 N/m (ω ≈ 1e4 rad/s, |hλ| ≈ 100 at the
    // slow mode's steps). With 1e8 N/m the force of one ulp of x = 0.1 across the spring
    // (0.75 N) moves the stiff mode's velocity by 7e-4 m/s, far above the tolerance: the
    // estimate sees rounding, and f32 cannot run that problem at 1e-4.
    let (e, stats, _) = two_mode_run(1e6, 10.0, 1e-4_f32, true);
    println!("f32: {e:.2e} {stats:?}");
    assert!(e < 50.0 * 1e-4);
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
    let opts = EsdirkOptions::new(1e-9, 1e-11);
    let edges = (1.0, 1.5);
    // Rectangle of 2 N on [1, 1.5) s: x = u(t − 1) − u(t − 1.5) with the step response u.
    let rect = vibration::forcing::RectangularPulse::new(2.0, edges.0, 0.5).unwrap();
    let up = s.step_response(Step::new(2.0, edges.0).unwrap()).unwrap();
    let down = s.step_response(Step::new(2.0, edges.1).unwrap()).unwrap();
    let mut d = Forced::new(&s, &rect).unwrap();
    let (ends, stats) = run(&mut d, &0.0, &0.0, (0.0, 4.0), &opts, None);
    for e in [edges.0, edges.1] {
        assert!(ends.iter().any(|p| p.0 == e), "no step ends at {e}");
    }
    let attempts = stats.steps + stats.rejected;
    // The initial acceleration, the initial-step estimate, five a stage set, two restarts.
    assert_eq!(stats.evaluations, 2 + 5 * attempts + 2);
    let worst = ends
        .iter()
        .map(|(t, x, _)| (x - (up.at(*t).unwrap().x - down.at(*t).unwrap().x)).abs())
        .fold(0.0, f64::max);
    println!("rectangle: {stats:?}, largest error {worst:.2e} (static 0.08)");
    assert!(worst < 100.0 * 1e-9 * 0.08);
    // Half-sine of 2 N on [1, 1.5] s: its ends are kinks.
    let hs = HalfSinePulse::new(2.0, edges.0, 0.5).unwrap();
    let mut d = Forced::new(&s, &hs).unwrap();
    let (ends, stats) = run(&mut d, &0.0, &0.0, (0.0, 4.0), &opts, None);
    for e in [edges.0, edges.1] {
        assert!(ends.iter().any(|p| p.0 == e), "no step ends at {e}");
    }
    assert_eq!(stats.evaluations, 2 + 5 * (stats.steps + stats.rejected));
    // The reference: exact stepping with the harmonic hold (exact for a sine) on the
    // pulse, then free vibration, at steps of 1/128 s (the ends on the grid).
    let h = 1.0 / 128.0;
    let grid: Vec<f64> = ends.iter().map(|p| p.0).collect();
    let exact = Simulation::new(&s, &hs)
        .span(0.0, 4.0)
        .unwrap()
        .run_on_grid(
            &StateTransition::harmonic_hold(std::f64::consts::PI / 0.5).unwrap(),
            h,
            &grid,
        )
        .unwrap();
    let worst = ends
        .iter()
        .zip(exact.displacements())
        .map(|(p, x)| (p.1 - x).abs())
        .fold(0.0, f64::max);
    println!("half-sine: {stats:?}, largest error {worst:.2e}");
    assert!(worst < 100.0 * 1e-9 * 0.08);
    // f32 at rtol 1e-5: the steps land on the edges (the f32 times of 1 and 1.5), the
    // response within 150 rtol of the static deflection of the f64 closed form.
    let s32 = MassSpringDamper::new(1.0_f32, 0.4, 25.0).unwrap();
    let rect32 = vibration::forcing::RectangularPulse::new(2.0_f32, 1.0, 0.5).unwrap();
    let mut d = Forced::new(&s32, &rect32).unwrap();
    let opts = EsdirkOptions::new(1e-5_f32, 1e-7);
    let (ends, stats) = run(&mut d, &0.0, &0.0, (0.0, 4.0), &opts, None);
    for e in [1.0_f32, 1.5] {
        assert!(ends.iter().any(|p| p.0 == e), "f32: no step ends at {e}");
    }
    let worst = ends
        .iter()
        .map(|&(t, x, _)| {
            let t = t as f64;
            (x as f64 - (up.at(t).unwrap().x - down.at(t).unwrap().x)).abs()
        })
        .fold(0.0, f64::max);
    println!("f32 rectangle: {stats:?}, largest error {worst:.2e}");
    assert!(worst < 150.0 * 1e-5 * 0.08);
}

/// No allocation per step: at fixed steps (one factorisation) a run of 10 s allocates
/// what a run of 1 s does (the set-up), the grid output included; adaptive, every
/// allocation besides the set-up is one of a factorisation's (a factor kept for a rung
/// of the ladder is reused without one).
#[test]
fn no_allocation_per_step() {
    let (sys, f) = two_mode(1e6, 10.0);
    let x0 = DVector::from_element(2, 0.1);
    let z = DVector::zeros(2);
    let count = |span: f64, opts: &EsdirkOptions<f64>| {
        let grid: Vec<f64> = (0..=100).map(|k| span * k as f64 / 100.0).collect();
        let mut d = Forced::new(&sys, &f).unwrap();
        let mut stats = EsdirkStats::default();
        let mut sum = 0.0;
        let n = allocations_during(|| {
            stats = run_esdirk(&mut d, &x0, &z, 0.0, span, opts, Some(&grid), |s| {
                sum += s.x[0];
                Control::Continue
            })
            .unwrap();
        });
        assert!(sum.is_finite());
        (n, stats)
    };
    let fixed = EsdirkOptions {
        fixed_step: Some(1.0 / 64.0),
        ..EsdirkOptions::new(1e-6, 1e-9)
    };
    let (a1, s1) = count(1.0, &fixed);
    let (a10, s10) = count(10.0, &fixed);
    println!(
        "fixed: {a1} allocations in {} steps, {a10} in {}",
        s1.steps, s10.steps
    );
    assert_eq!((s1.factorizations, s10.factorizations), (1, 1));
    assert_eq!(a1, a10);
    // A factorisation allocates the scaled copy, the factor and its row-major store;
    // the rest is the set-up, the same for any span.
    let per_factor = 3;
    let adaptive = EsdirkOptions::new(1e-6, 1e-9);
    let mut setups = Vec::new();
    for span in [1.0, 10.0] {
        let (a, st) = count(span, &adaptive);
        println!("adaptive, {span} s: {a} allocations, {st:?}");
        setups.push(a - per_factor * st.factorizations);
    }
    assert_eq!(setups[0], setups[1]);
    assert!(setups[0] >= a1 - per_factor);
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
    let load = AtDof::new(HalfSinePulse::new(500.0, 0.0, 1e-3).unwrap(), tip, 80).unwrap();
    (beam, tip, load)
}

/// The target's settings: rtol 1e-6 and atol 1e-9 (m, rad, m/s and rad/s alike: 2.4e-7
/// of the peak tip deflection, 4e-3 m).
fn target_options() -> EsdirkOptions<f64> {
    EsdirkOptions::new(1e-6, 1e-9)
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
fn cantilever_target(t1: f64) -> (f64, EsdirkStats) {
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
    let z = DVector::zeros(80);
    let mut d = Forced::new(beam.system(), &load).unwrap();
    let grid = &r.times[..n];
    let (out, stats) = run(&mut d, &z, &z, (0.0, t1), &target_options(), Some(grid));
    assert_eq!(out.len(), n);
    let worst = out
        .iter()
        .zip(&r.tip)
        .map(|(o, x)| (o.1[tip] - x).abs())
        .fold(0.0, f64::max);
    (worst / r.peak.abs(), stats)
}

/// The target: the 40-element cantilever under the tip pulse, 0.5 s, at rtol 1e-6: the
/// tip deflection within 1e-5 of its peak of the 50-digit reference at every 0.1 ms, in
/// fewer steps than fixed-step Newmark needs for that. About 12 s of CPU in a debug build
/// (the system's dense products in unoptimised nalgebra), under one in release: it runs
/// in release (`cargo test --release --test stiff`); in debug the first 50 ms (the
/// pulse, the peak at 12 ms and three periods of mode 1) run below.
#[test]
#[cfg_attr(debug_assertions, ignore = "12 s in debug: run in release")]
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
/// stiff -- --ignored --nocapture`): ESDIRK4(3), fixed-step Newmark (average
/// acceleration, h halved from 1e-4 s until the tip is within 1e-5 of the peak) and
/// DP5(4) at the same tolerances over the first 0.01 s.
#[test]
#[ignore = "a comparison in release mode, about a minute"]
fn cantilever_comparison() {
    let r = reference();
    let (beam, tip, load) = cantilever(r.alpha, r.beta);
    let z = DVector::zeros(80);
    let error = |xs: &mut dyn Iterator<Item = f64>| {
        xs.zip(&r.tip)
            .map(|(x, e)| (x - e).abs())
            .fold(0.0, f64::max)
            / r.peak.abs()
    };
    println!(
        "| method | steps | rejected | factorisations | load evaluations | max error / peak | CPU s |"
    );
    println!("|---|---|---|---|---|---|---|");
    for (name, opts) in [
        ("ESDIRK4(3) rtol 1e-6 atol 1e-9", target_options()),
        (
            "ESDIRK4(3) unfiltered",
            EsdirkOptions {
                filter: false,
                ..target_options()
            },
        ),
        (
            "ESDIRK4(3) rtol 1e-7 atol 1e-10",
            EsdirkOptions::new(1e-7, 1e-10),
        ),
        (
            "ESDIRK4(3) rtol 1e-8 atol 1e-11",
            EsdirkOptions::new(1e-8, 1e-11),
        ),
    ] {
        let mut d = Forced::new(beam.system(), &load).unwrap();
        let c = cpu_time();
        let (out, st) = run(&mut d, &z, &z, (0.0, 0.5), &opts, Some(&r.times));
        let cpu = cpu_time() - c;
        let e = error(&mut out.iter().map(|o| o.1[tip]));
        println!(
            "| {name} | {} | {} | {} | {} | {e:.2e} | {cpu:.3} |",
            st.steps, st.rejected, st.factorizations, st.evaluations
        );
    }
    let mut h = 1e-4;
    loop {
        let c = cpu_time();
        let nm = Simulation::new(beam.system(), &load)
            .span(0.0, 0.5)
            .unwrap()
            .run_on_grid(&Newmark::average_acceleration(), h, &r.times)
            .unwrap();
        let cpu = cpu_time() - c;
        let e = error(&mut nm.displacements().iter().map(|x| x[tip]));
        let st = nm.stats();
        println!(
            "| Newmark h = {h:e} | {} | 0 | 1 | {} | {e:.2e} | {cpu:.3} |",
            st.steps, st.evaluations
        );
        if e < 1e-5 {
            break;
        }
        h /= 2.0;
    }
    let span = 0.01;
    let n = r.times.iter().filter(|&&t| t <= span).count();
    let dp = DormandPrince54::new(1e-6, 1e-9).unwrap();
    let c = cpu_time();
    let dp5 = Simulation::new(beam.system(), &load)
        .span(0.0, span)
        .unwrap()
        .run_adaptive_on_grid(&dp, &r.times[..n])
        .unwrap();
    let cpu = cpu_time() - c;
    let e = error(&mut dp5.displacements().iter().map(|x| x[tip]));
    let st = dp5.stats();
    println!(
        "| DP5(4) rtol 1e-6 atol 1e-9, 0.01 s only | {} | {} | 0 | {} | {e:.2e} (to 0.01 s) | {cpu:.3} |",
        st.steps, st.rejected, st.evaluations
    );
    let mut d = Forced::new(beam.system(), &load).unwrap();
    let c = cpu_time();
    let (out, st) = run(
        &mut d,
        &z,
        &z,
        (0.0, span),
        &target_options(),
        Some(&r.times[..n]),
    );
    let cpu = cpu_time() - c;
    let e = error(&mut out.iter().map(|o| o.1[tip]));
    println!(
        "| ESDIRK4(3), 0.01 s only | {} | {} | {} | {} | {e:.2e} (to 0.01 s) | {cpu:.3} |",
        st.steps, st.rejected, st.factorizations, st.evaluations
    );
}

/// Writes the target's M, C, K (and the tip index, α, β) to `target/stiff/cantilever.json`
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
