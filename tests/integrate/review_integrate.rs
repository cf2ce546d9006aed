//! Reproducers from the adversarial review of the integrate/forcing reliability fixes
//! (e4b0a7f..7cabc96). Each test asserts what the docs promise and fails on 7cabc96.
#![allow(clippy::type_complexity)]

use nalgebra::{DMatrix, DVector};
use vibration::forcing as fc;
use vibration::integrate::{
    ExplicitEuler, Integrator, Newmark, RungeKutta4, SemiImplicitEuler, Simulation,
};
use vibration::integrate::{Fixed, Output};
use vibration::prelude::*;

type Zero = fc::Influence<f64, Step>;

fn diag_system(k: &[f64], c: &[f64]) -> MdofSystem {
    let n = k.len();
    MdofSystem::new(
        DMatrix::identity(n, n),
        DMatrix::from_diagonal(&DVector::from_column_slice(c)),
        DMatrix::from_diagonal(&DVector::from_column_slice(k)),
    )
    .unwrap()
}

fn zero(n: usize) -> Zero {
    fc::Influence::new(vec![0.0; n], Step::constant(0.0).unwrap()).unwrap()
}

/// A free, damped (or undamped) linear system cannot grow: every accepted run must keep
/// |x| bounded by its initial amplitude (times a margin for the transient exchange
/// between x and v). Returns the growth factor of an accepted run, or `None` if refused.
fn growth<I>(sys: &MdofSystem, method: &I, h: f64, t1: f64) -> Option<f64>
where
    I: for<'a> Integrator<f64, vibration::integrate::Forced<'a, f64, MdofSystem, Zero>>,
{
    let n = sys.dof();
    let f = zero(n);
    let x0 = DVector::from_element(n, 1.0);
    let r = Simulation::new(sys, &f)
        .initial(x0, DVector::zeros(n))
        .span(0.0, t1)
        .unwrap()
        .run(&Fixed::new(method, h), Output::steps());
    match r {
        Err(VibrationError::UnstableStep { .. }) => None,
        // Ran into overflow: accepted, and blown up.
        Err(VibrationError::Diverged { .. }) => Some(f64::INFINITY),
        Err(e) => panic!("{e}"),
        Ok(run) => Some(
            run.displacements()
                .iter()
                .map(|x| x.amax())
                .fold(0.0_f64, f64::max),
        ),
    }
}

/// Explicit Euler's limit `c/ω²` is checked on the highest mode only (and on the
/// fastest damping rate at ω = 0). A lower mode with less damping has a smaller limit:
/// here mode 1 (ω = 1, undamped) is unstable at every h, yet h = 0.05 is accepted
/// (top mode ω = 10, c = 10: limit 0.1) and |x| grows e^10-fold over 400 s.
#[test]
fn explicit_euler_lower_lightly_damped_mode_is_checked() {
    let sys = diag_system(&[1.0, 100.0], &[0.0, 10.0]);
    let g = growth(&sys, &ExplicitEuler, 0.05, 400.0);
    assert!(g.is_none_or(|g| g < 2.0), "accepted, |x| grew to {g:?}");
}

/// Semi-implicit Euler's limit `4/(c + √(c² + 4ω²))` decreases in both ω and c: mode
/// (ω = 9, c = 10) has limit 0.1308 while the checks on (ω_max = 10, c = 0) and
/// (0, c_max = 10) give 0.2. h = 0.15 is accepted; the amplification matrix of mode 2
/// has spectral radius 1.63.
#[test]
fn semi_implicit_euler_checks_every_mode_not_two_corners() {
    let sys = diag_system(&[100.0, 81.0], &[0.0, 10.0]);
    let g = growth(&sys, &SemiImplicitEuler, 0.15, 30.0);
    assert!(g.is_none_or(|g| g < 2.0), "accepted, |x| grew to {g:?}");
}

/// RK4's stable radius depends on the direction of hλ (2.62 to 2.96): the top mode
/// (ω = 10, ζ = 0.157) allows ω h < 2.958, an undamped mode at ω = 9.8 only
/// ω h < 2.8284. h = 0.292 is accepted; the undamped mode grows.
#[test]
fn rk4_checks_a_slightly_lower_undamped_mode() {
    let c_top = 2.0 * 0.157 * 10.0;
    let sys = diag_system(&[100.0, 9.8 * 9.8], &[c_top, 0.0]);
    let g = growth(&sys, &RungeKutta4, 0.292, 400.0);
    assert!(g.is_none_or(|g| g < 2.0), "accepted, |x| grew to {g:?}");
}

/// Newmark with γ > ½, β < γ/2: Hughes' Ω_crit grows with ζ, so a heavily damped top
/// mode allows a larger step than an undamped mode just below it. β = 0, γ = 0.6:
/// top (ω = 10, c = 20) limit 0.2189, mode (ω = 9.5, c = 0) limit 0.1922; h = 0.2 is
/// accepted (spectral radius 1.56 on the lower mode).
#[test]
fn newmark_conditional_checks_lower_undamped_mode() {
    let sys = diag_system(&[100.0, 9.5 * 9.5], &[20.0, 0.0]);
    let nm = Newmark::new(0.0, 0.6).unwrap();
    let g = growth(&sys, &nm, 0.2, 40.0);
    assert!(g.is_none_or(|g| g < 2.0), "accepted, |x| grew to {g:?}");
}

/// Newmark with γ < ½ is unstable at every step size on an undamped mode (spectral
/// radius 1 + O((½ − γ) ω²h²)), but `stable_step` returns `None` for γ < ½, which the
/// check reads as "unconditionally stable": the run is accepted and grows.
#[test]
fn newmark_gamma_below_half_is_not_unconditionally_stable() {
    let s = MassSpringDamper::new(1.0, 0.0, 1.0).unwrap();
    let f = Step::constant(0.0).unwrap();
    let nm = Newmark::new(0.25, 0.4).unwrap();
    let r = Simulation::new(&s, &f)
        .initial(1.0, 0.0)
        .span(0.0, 2000.0)
        .unwrap()
        .run(&Fixed::new(nm, 0.5), Output::steps());
    match r {
        Err(VibrationError::UnstableStep { .. }) => {}
        Err(e) => panic!("accepted, then {e}"),
        Ok(run) => {
            let g = run
                .displacements()
                .iter()
                .fold(0.0_f64, |m, x| m.max(x.abs()));
            assert!(g < 2.0, "accepted, |x| grew to {g}");
        }
    }
}

/// A jump 1 ulp *after* a grid time is not landed on: `landing_step` treats a jump
/// within 4 ulps of the step's end only when it is at or before the end
/// (`*jump > tk1` takes the plain step). With h = 0.03 from 0 the grid time
/// 11·0.03 = 0.32999999999999996 is one ulp below a step load's switch-on at 0.33:
/// the step ending there sees the load off (right), but the next step starts with
/// the acceleration of the load before the jump and crosses it, and RK4 (and Newmark)
/// drop in order. The two loads' exact responses differ by ~1e-16; RK4's differ by
/// far more than RK4's own error.
#[test]
fn a_jump_one_ulp_after_a_grid_time_is_landed_on() {
    let s = MassSpringDamper::new(1.0, 0.4, 25.0).unwrap();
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
        let r = |f: &Step| {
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

/// `stability_limited` compares each step with half the pair's stable step on the
/// highest *undamped* mode `(ω_max, its damping rate)` only, not on the fastest damping
/// rate (which the fixed-step check does use). A system whose stiffness comes from a
/// large damper (c = 1e5 on a soft DOF, λ ≈ −1e5) pins DOPRI5 at h ≈ 3.3e-5 for the
/// whole run — tens of thousands of steps for 1 s — yet no step counts as limited
/// (half the stable step of the ω = 100 mode is 5e-3) and `stiff()` is false.
#[test]
fn a_run_stiff_through_its_damping_is_flagged_stiff() {
    let sys = diag_system(&[1e4, 1.0], &[0.0, 1e5]);
    let f = fc::Influence::new(vec![1.0, 1.0], Harmonic::cosine(1.0, 0.5).unwrap()).unwrap();
    let dp = vibration::integrate::DormandPrince54::new(1e-5, 1e-5).unwrap();
    let run = Simulation::new(&sys, &f)
        .span(0.0, 1.0)
        .unwrap()
        .run(&dp, Output::steps())
        .unwrap();
    let st = run.stats();
    // Stability-limited by construction: an accuracy-limited run of this smooth
    // response takes a few hundred steps.
    assert!(st.steps > 10_000, "{st:?}");
    assert!(
        st.stiff(),
        "{} steps, {} counted limited: {st:?}",
        st.steps,
        st.stability_limited
    );
}

/// The converse: an undamped SDOF at a loose tolerance takes accuracy-limited steps
/// longer than half of DOPRI5's stable step (ω h ≤ 0.997) and is flagged stiff; a
/// single-mode problem cannot be stiff (an implicit method needs the same steps for
/// the same accuracy).
#[test]
fn a_one_mode_run_at_loose_tolerance_is_not_stiff() {
    let s = MassSpringDamper::new(1.0, 0.0, 1.0).unwrap();
    let f = Harmonic::cosine(1.0, 0.3).unwrap();
    let dp = vibration::integrate::DormandPrince54::new(1e-3, 1e-3).unwrap();
    let run = Simulation::new(&s, &f)
        .initial(1.0, 0.0)
        .span(0.0, 100.0)
        .unwrap()
        .run(&dp, Output::steps())
        .unwrap();
    let st = run.stats();
    assert!(!st.stiff(), "{st:?}");
}

/// `with_interior_points(usize::MAX)` is accepted, and the event loop's
/// `for j in 1..=m + 1` overflows: a panic in debug builds (in release `m + 1` wraps to
/// 0, the loop is empty and no event is ever checked: every crossing silently missed).
/// It should be refused (or clamped) with an error, not a panic.
#[test]
fn interior_points_at_usize_max_is_not_a_panic() {
    use vibration::integrate::{Direction, DormandPrince54, Event, Output};
    let s = MassSpringDamper::new(1.0, 0.0, 1.0).unwrap();
    let f = Step::constant(0.0).unwrap();
    let dp = DormandPrince54::new(1e-8, 1e-8).unwrap();
    let r = std::panic::catch_unwind(|| {
        let e = [Event::zero_crossing(0, Direction::Either).with_interior_points(usize::MAX)];
        Simulation::new(&s, &f)
            .initial(1.0, 0.0)
            .span(0.0, 10.0)
            .unwrap()
            .run(&dp, Output::steps().with_events(&e))
            .map(|run| run.events().len())
    });
    match r {
        Err(_) => panic!("panicked"),
        Ok(Ok(n)) => assert_eq!(n, 3, "x = cos t crosses 0 three times in [0, 10]"),
        Ok(Err(_)) => {}
    }
}

/// A NaN of the event function met while *locating* a zero (not at a checked point) is
/// neither reported nor avoided: the Illinois iteration takes NaN as "the other sign",
/// bisects towards the finite end and returns it as the zero. Here g = x − 0.5 except
/// NaN within 1e-7 of the level (narrower than the checked points' spacing, so only
/// the location meets it); the run returns Ok with a "zero" where g = 1e-7,
/// not within 4 ulps of t as documented — it should be `NonFinite` (as a NaN at a
/// checked point is) or the true zero.
#[test]
fn a_nan_met_while_locating_an_event_is_reported() {
    use vibration::integrate::{Direction, DormandPrince54, Event};
    let s = MassSpringDamper::new(1.0, 0.0, 1.0).unwrap();
    let f = Step::constant(0.0).unwrap();
    let dp = DormandPrince54::new(1e-10, 1e-10).unwrap();
    let g = |_t: f64, x: &[f64], _v: &[f64]| {
        let d = x[0] - 0.5;
        if d.abs() < 1e-7 && d.abs() > 0.0 {
            f64::NAN
        } else {
            d
        }
    };
    let e = [Event::new(g, Direction::Falling).terminal()];
    let r = Simulation::new(&s, &f)
        .initial(1.0, 0.0)
        .span(0.0, 2.0)
        .unwrap()
        .run(&dp, Output::steps().with_events(&e));
    match r {
        Err(VibrationError::NonFinite { .. }) => eprintln!("NonFinite"),
        Err(e) => panic!("{e}"),
        Ok(run) => {
            let h = &run.events()[0].state;
            eprintln!("hit at {} x-0.5 = {:e}", h.t, h.x - 0.5);
            let exact = std::f64::consts::FRAC_PI_3;
            assert!(
                (h.t - exact).abs() < 1e-9,
                "Ok: event 'located' at t = {} (x − 0.5 = {:e}), the zero is at {exact}",
                h.t,
                h.x - 0.5
            );
        }
    }
}

/// The Lanczos estimate of ω_max is documented as exact for n ≤ 200 and otherwise an
/// upper estimate ("the Ritz value plus its residual bound"), but the iteration stops at
/// its convergence test (every 8 steps from 16) for any n, and the residual bound only
/// says *some* eigenvalue is near the Ritz value, not that none is above it. The start
/// vector is a fixed pseudo-random vector; a top mode nearly orthogonal to it (here on
/// the DOF where its entry is smallest, 9.6e-5, with the rest of the spectrum uniform on
/// [0, 1] below it) is missed: with n = 136 the iteration stops after 40 steps on the
/// second eigenvalue (ω² ≈ 0.9926 against 1.001), and RK4 0.2 % past its true limit
/// 2√2/ω_max is accepted; the top mode grows (|R| = 1.014 a step).
#[test]
fn the_highest_mode_estimate_is_not_below_the_highest_mode() {
    use vibration::integrate::{Dynamics, Forced};
    let n = 136;
    // The driver's start vector (stability.rs, `top`).
    let mut seed: u64 = 0x9E37_79B9_7F4A_7C15;
    let start: Vec<f64> = (0..n)
        .map(|_| {
            seed = seed
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        })
        .collect();
    let j = (0..n)
        .min_by(|&a, &b| start[a].abs().total_cmp(&start[b].abs()))
        .unwrap();
    let mut k: Vec<f64> = (0..n).map(|i| i as f64 / (n - 1) as f64).collect();
    k.swap(j, n - 1);
    k[j] = 1.001; // the top mode, on DOF j
    let sys = diag_system(&k, &vec![0.0; n]);
    let f = zero(n);
    let b = Forced::new(&sys, &f).unwrap().mode_bound().unwrap();
    let w_max = 1.001_f64.sqrt();
    // The RK4 step past the true limit by 0.2 %, inside the estimated one.
    let h = 8f64.sqrt() / w_max * (1.0 + 2e-3);
    let z = vibration::num_complex::Complex::new(0.0, w_max * h);
    let r = 1.0 + z + z * z / 2.0 + z * z * z / 6.0 + z * z * z * z / 24.0;
    assert!(r.norm() > 1.01);
    let g = growth(&sys, &RungeKutta4, h, 1000.0 * h);
    assert!(
        b.omega >= w_max && g.is_none_or(|g| g < 2.0),
        "estimated ω_max = {} < true {w_max}; RK4 at h = {h} (|R| = {}) accepted, |x| grew to {g:?}",
        b.omega,
        r.norm(),
    );
}

/// The second check, on the fastest damping rate as a mode `(ω = 0, c = c_max)`, treats
/// `c_max` as an eigenvalue of the first-order system; the real eigenvalues of a mode
/// are `(−c ± √(c² − 4ω²))/2`, at most `c` in size and only `c/2` at critical damping.
/// A critically damped SDOF (m = 1, c = 2, k = 1: λ = −1, twice) is stable for explicit
/// Euler up to h = 2 and RK4 up to h = 2.785, and the first check says so; the second
/// refuses explicit Euler from h = 1 and RK4 from h = 1.39 — stable runs refused by a
/// factor of 2, far beyond "within 1e-4 of the limit".
#[test]
fn a_critically_damped_mode_is_not_refused_at_half_its_limit() {
    let s = MassSpringDamper::new(1.0, 2.0, 1.0).unwrap();
    let f = Step::constant(1.0).unwrap();
    let mut sim = Simulation::new(&s, &f)
        .initial(1.0, 0.0)
        .span(0.0, 150.0)
        .unwrap();
    let ee = sim.run(&ExplicitEuler.with_step(1.5), Output::steps());
    let rk = sim.run(&RungeKutta4.with_step(2.5), Output::steps());
    for (name, r) in [("explicit Euler at h = 1.5", ee), ("RK4 at h = 2.5", rk)] {
        match r {
            Ok(run) => {
                // Stable: settles on the static deflection 1.
                assert!(
                    (run.last().unwrap().x - 1.0).abs() < 1e-6,
                    "{name}: {}",
                    run.last().unwrap().x
                );
            }
            Err(e) => panic!("{name} refused: {e}"),
        }
    }
}

/// The "within 4 ulps of its grid time" test of a jump at a step's end is relative to
/// the grid time itself, so it fails near t = 0: from t0 = −0.3 with h = 0.025 the grid
/// time −0.3 + 12·0.025 is 5.6e-17, not 0, and a step load switched on at t = 0 is
/// taken as inside the step (no landing, no restart: RK4's last stage sees the load
/// on). The same run from t0 = −0.1 (grid time −0.1 + 4·0.025 = 0 exactly) lands on it. Both start at rest with the load off, so both have the same
/// exact solution up to ~1e-16 at t = 3; RK4 from −0.3 is off by far more than its own
/// error.
#[test]
fn a_jump_at_t_zero_on_a_grid_from_negative_t0_is_landed_on() {
    let s = MassSpringDamper::new(1.0, 0.4, 25.0).unwrap();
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

/// A repeated highest frequency (two identical storeys, towers, blades) with different
/// damping: Lanczos returns one Ritz vector of the double eigenvalue, a mix of the two
/// modes, and `damping_rate` is the mix's average rate, not the smaller one that limits
/// explicit Euler (`c/ω²`). Here ω = 10 twice, c = 1 and 0.01: limit 1e-4, but h = 1e-3
/// is accepted and the lightly damped copy grows (|1 + hλ|² = 1 + 9e-5 a step).
#[test]
fn a_repeated_top_frequency_is_checked_with_its_least_damped_mode() {
    let sys = diag_system(&[100.0, 100.0], &[1.0, 0.01]);
    let g = growth(&sys, &ExplicitEuler, 1e-3, 200.0);
    assert!(g.is_none_or(|g| g < 2.0), "accepted, |x| grew to {g:?}");
}

/// A record that ends at a nonzero value jumps to 0 *after* its last sample: its value
/// at the jump time is the left value (`force(t_last) = values[n−1]`), where a
/// [`Step`] has its right value (`force(t_on) = F`). The landing step's restart
/// evaluates the acceleration at the jump time itself, so after a record's end it gets
/// the record's last value back — no restart — and the next step starts from the load
/// before the jump. The same load as a sum of two steps (on at 0, off at 1) is landed on
/// correctly. Both have the same exact solution (they differ at the one point t = 1).
#[test]
fn a_record_that_ends_nonzero_restarts_after_its_end() {
    let s = MassSpringDamper::new(1.0, 0.4, 25.0).unwrap();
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
        let _ = name;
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

/// The adaptive driver's restart after a record's nonzero end has the same flaw
/// (`d.acceleration(end)` gives the record's last value back): the step after the end
/// starts from the load before the jump, and the error control pays for it.
#[test]
fn adaptive_restart_after_a_record_that_ends_nonzero() {
    let s = MassSpringDamper::new(1.0, 0.4, 25.0).unwrap();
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
