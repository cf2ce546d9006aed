//! Time integration speed against hand-written loops and the `ode_solvers` crate, side by
//! side in one run, on one problem: m = 1, c = 0.4, k = 25,
//! F = 2 cos(4.5 t), x0 = 0.1, v0 = 0, t ∈ [0, 200]; and the quarter car on a harmonic
//! road, 10 s at h = 1e-4, for every fixed-step method. Quote medians and ratios: the
//! machine is noisy (2 shared cores).

mod common;

use common::interleaved;
use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use std::time::Duration;
use vibration::forcing::{Harmonic, HarmonicRoad, RoadInput};
use vibration::integrate::{
    Control, ExplicitEuler, Fixed, GeneralizedAlpha, HhtAlpha, Method, Newmark, Output,
    RungeKutta4, SemiImplicitEuler, Simulation, Solver, StateTransition,
};
use vibration::{MassSpringDamper, QuarterCar, QuarterCarParameters};

const M: f64 = 1.0;
const C: f64 = 0.4;
const K: f64 = 25.0;
const F0: f64 = 2.0;
const W: f64 = 4.5;
const X0: f64 = 0.1;
const T1: f64 = 200.0;
const H: f64 = 1e-3;
const STEPS: usize = 200_000;

fn problem() -> (MassSpringDamper<f64>, Harmonic<f64>) {
    (
        MassSpringDamper::new(M, C, K).unwrap(),
        Harmonic::cosine(F0, W).unwrap(),
    )
}

/// The final displacement of a run on the benchmark problem, nothing recorded.
fn run_to_end<S>(method: &S) -> f64
where
    S: for<'a> Solver<
            f64,
            vibration::integrate::Forced<'a, f64, MassSpringDamper<f64>, Harmonic<f64>>,
        >,
{
    let (s, f) = problem();
    let end = Simulation::new(&s, &f)
        .initial(X0, 0.0)
        .span(0.0, T1)
        .unwrap()
        .run(method, Output::end())
        .unwrap();
    end.displacements()[0]
}

/// Plain-f64 RK4 on (x, v), the forcing evaluated once per distinct stage time.
fn hand_rk4(h: f64, n: usize) -> f64 {
    let (mut x, mut v) = (X0, 0.0);
    let acc = |f: f64, x: f64, v: f64| (f - C * v - K * x) / M;
    for k in 0..n {
        let t = k as f64 * h;
        let (f0, fm, f1) = (
            F0 * (W * t).cos(),
            F0 * (W * (t + 0.5 * h)).cos(),
            F0 * (W * (t + h)).cos(),
        );
        let a1 = acc(f0, x, v);
        let (x2, v2) = (x + 0.5 * h * v, v + 0.5 * h * a1);
        let a2 = acc(fm, x2, v2);
        let (x3, v3) = (x + 0.5 * h * v2, v + 0.5 * h * a2);
        let a3 = acc(fm, x3, v3);
        let (x4, v4) = (x + h * v3, v + h * a3);
        let a4 = acc(f1, x4, v4);
        x += h / 6.0 * (v + 2.0 * v2 + 2.0 * v3 + v4);
        v += h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
    }
    x
}

/// Plain-f64 Newmark average acceleration (β = ¼, γ = ½) on (x, v, a): the effective
/// mass `m + γ h c + β h² k` divided once, the forcing evaluated once a step.
fn hand_newmark(h: f64, n: usize) -> f64 {
    let (beta, gamma) = (0.25, 0.5);
    let inv = 1.0 / (M + gamma * h * C + beta * h * h * K);
    let (mut x, mut v) = (X0, 0.0);
    let mut a = (F0 - C * v - K * x) / M;
    for k in 0..n {
        let t1 = (k + 1) as f64 * h;
        let xt = x + h * v + h * h * (0.5 - beta) * a;
        let vt = v + h * (1.0 - gamma) * a;
        a = (F0 * (W * t1).cos() - C * vt - K * xt) * inv;
        x = xt + beta * h * h * a;
        v = vt + gamma * h * a;
    }
    x
}

struct Oscillator;

impl ode_solvers::System<f64, ode_solvers::Vector2<f64>> for Oscillator {
    fn system(&self, t: f64, y: &ode_solvers::Vector2<f64>, dy: &mut ode_solvers::Vector2<f64>) {
        dy[0] = y[1];
        dy[1] = (F0 * (W * t).cos() - C * y[1] - K * y[0]) / M;
    }
}

fn ode_solvers_rk4(h: f64) -> f64 {
    let mut s = ode_solvers::Rk4::new(Oscillator, 0.0, ode_solvers::Vector2::new(X0, 0.0), T1, h);
    s.integrate().unwrap();
    s.y_out().last().unwrap()[0]
}

/// A hand-written 2×2 state-transition loop with the same harmonic hold as
/// `StateTransition::harmonic_hold` (Φ, G₀, G₁ precomputed; the forcing evaluated once
/// a step).
fn hand_exact(h: f64, n: usize, phi: [[f64; 2]; 2], g0: [f64; 2], g1: [f64; 2]) -> f64 {
    let (sn, cs) = (W * h).sin_cos();
    let (mut x, mut v, mut f0) = (X0, 0.0, F0);
    for k in 0..n {
        let f1 = F0 * (W * ((k + 1) as f64 * h)).cos();
        let q = (f1 - f0 * cs) / sn;
        let xn = phi[0][0] * x + phi[0][1] * v + g0[0] * f0 + g1[0] * q;
        v = phi[1][0] * x + phi[1][1] * v + g0[1] * f0 + g1[1] * q;
        x = xn;
        f0 = f1;
    }
    x
}

/// Φ, G₀, G₁ of the harmonic hold for the benchmark problem (Van Loan).
fn hold_matrices(h: f64) -> ([[f64; 2]; 2], [f64; 2], [f64; 2]) {
    let z = vibration::nalgebra::Matrix4::new(
        0.0,
        h,
        0.0,
        0.0,
        -K / M * h,
        -C / M * h,
        h / M,
        0.0,
        0.0,
        0.0,
        0.0,
        W * h,
        0.0,
        0.0,
        -W * h,
        0.0,
    );
    let e = z.exp();
    (
        [[e[(0, 0)], e[(0, 1)]], [e[(1, 0)], e[(1, 1)]]],
        [e[(0, 2)], e[(1, 2)]],
        [e[(0, 3)], e[(1, 3)]],
    )
}

fn configure(g: &mut criterion::BenchmarkGroup<'_, criterion::measurement::WallTime>) {
    g.sample_size(15);
    g.warm_up_time(Duration::from_millis(500));
    g.measurement_time(Duration::from_secs(3));
}

fn rk4(c: &mut Criterion) {
    let mut g = c.benchmark_group("rk4_benchmark_problem_200k_steps");
    configure(&mut g);
    g.bench_function("vibration_static", |b| {
        b.iter(|| run_to_end(&Fixed::new(RungeKutta4, black_box(H))))
    });
    g.bench_function("vibration_method_enum", |b| {
        b.iter(|| run_to_end(&Method::from(RungeKutta4.with_step(black_box(H)))))
    });
    g.bench_function("vibration_recorded_every_step", |b| {
        let (s, f) = problem();
        b.iter(|| {
            let run = Simulation::new(&s, &f)
                .initial(X0, 0.0)
                .span(0.0, T1)
                .unwrap()
                .run(&RungeKutta4.with_step(black_box(H)), Output::steps())
                .unwrap();
            run.last().unwrap().x
        })
    });
    g.bench_function("hand_loop_f64", |b| {
        b.iter(|| hand_rk4(black_box(H), STEPS))
    });
    g.bench_function("ode_solvers_rk4_recorded", |b| {
        b.iter(|| ode_solvers_rk4(black_box(H)))
    });
    g.finish();
}

fn exact(c: &mut Criterion) {
    let mut g = c.benchmark_group("exact_benchmark_problem_200k_steps");
    configure(&mut g);
    let m = StateTransition::harmonic_hold(W).unwrap();
    g.bench_function("vibration_harmonic_hold", |b| {
        b.iter(|| run_to_end(&Fixed::new(m, black_box(H))))
    });
    let (phi, g0, g1) = hold_matrices(H);
    g.bench_function("hand_loop_2x2", |b| {
        b.iter(|| hand_exact(black_box(H), STEPS, phi, g0, g1))
    });
    g.finish();
}

/// Every fixed-step method on the benchmark problem at h = 1e-3 (velocity Verlet
/// refuses the damped problem), beside the two hand loops: the ns/step column of the
/// methods table.
fn every_method(c: &mut Criterion) {
    let mut g = c.benchmark_group("every_method_benchmark_problem_200k_steps");
    configure(&mut g);
    g.bench_function("explicit_euler", |b| {
        b.iter(|| run_to_end(&Fixed::new(ExplicitEuler, black_box(H))))
    });
    g.bench_function("semi_implicit_euler", |b| {
        b.iter(|| run_to_end(&Fixed::new(SemiImplicitEuler, black_box(H))))
    });
    g.bench_function("rk4", |b| {
        b.iter(|| run_to_end(&Fixed::new(RungeKutta4, black_box(H))))
    });
    let newmark = Newmark::average_acceleration();
    g.bench_function("newmark_average_acceleration", |b| {
        b.iter(|| run_to_end(&Fixed::new(newmark, black_box(H))))
    });
    let hht = HhtAlpha::new(-0.1).unwrap();
    g.bench_function("hht_alpha_-0.1", |b| {
        b.iter(|| run_to_end(&Fixed::new(hht, black_box(H))))
    });
    let ga = GeneralizedAlpha::new(0.8).unwrap();
    g.bench_function("generalized_alpha_0.8", |b| {
        b.iter(|| run_to_end(&Fixed::new(ga, black_box(H))))
    });
    let foh = StateTransition::first_order_hold();
    g.bench_function("exact_first_order_hold", |b| {
        b.iter(|| run_to_end(&Fixed::new(foh, black_box(H))))
    });
    let harmonic = StateTransition::harmonic_hold(W).unwrap();
    g.bench_function("exact_harmonic_hold", |b| {
        b.iter(|| run_to_end(&Fixed::new(harmonic, black_box(H))))
    });
    g.bench_function("hand_loop_rk4", |b| {
        b.iter(|| hand_rk4(black_box(H), STEPS))
    });
    let (phi, g0, g1) = hold_matrices(H);
    g.bench_function("hand_loop_2x2_harmonic_hold", |b| {
        b.iter(|| hand_exact(black_box(H), STEPS, phi, g0, g1))
    });
    g.finish();
}

fn quarter_car(c: &mut Criterion) {
    let car = QuarterCar::new(QuarterCarParameters {
        sprung_mass: 300.0,
        unsprung_mass: 40.0,
        suspension_stiffness: 2e4,
        suspension_damping: 1.5e3,
        tyre_stiffness: 2e5,
        tyre_damping: 0.0,
    })
    .unwrap();
    let road = RoadInput::new(&car, HarmonicRoad::new(0.01, 12.0, 0.0).unwrap());
    let mut g = c.benchmark_group("quarter_car_harmonic_road_10s_h1e-4_100k_steps");
    configure(&mut g);
    let mut run = |name: &str, m: &Method<f64>| {
        g.bench_function(name, |b| {
            b.iter(|| {
                let end = Simulation::new(&car, &road)
                    .span(0.0, 10.0)
                    .unwrap()
                    .run(m, Output::observe(&mut |_| Control::Continue))
                    .unwrap();
                end.displacements()[0][0]
            })
        });
    };
    run("explicit_euler", &ExplicitEuler.with_step(1e-4).into());
    run(
        "semi_implicit_euler",
        &SemiImplicitEuler.with_step(1e-4).into(),
    );
    run("rk4", &RungeKutta4.with_step(1e-4).into());
    run(
        "newmark_average_acceleration",
        &Newmark::average_acceleration().with_step(1e-4).into(),
    );
    run(
        "hht_alpha_-0.1",
        &HhtAlpha::new(-0.1).unwrap().with_step(1e-4).into(),
    );
    run(
        "generalized_alpha_0.8",
        &GeneralizedAlpha::new(0.8).unwrap().with_step(1e-4).into(),
    );
    run(
        "exact_first_order_hold",
        &StateTransition::first_order_hold().with_step(1e-4).into(),
    );
    g.finish();
    // The static types, for the two cheapest, to show the enum costs nothing here.
    let mut g = c.benchmark_group("quarter_car_static_types");
    configure(&mut g);
    g.bench_function("rk4_static", |b| {
        b.iter(|| {
            let end = Simulation::new(&car, &road)
                .span(0.0, 10.0)
                .unwrap()
                .run(
                    &RungeKutta4.with_step(black_box(1e-4)),
                    Output::observe(&mut |_| Control::Continue),
                )
                .unwrap();
            end.displacements()[0][0]
        })
    });
    g.bench_function("semi_implicit_euler_static", |b| {
        b.iter(|| {
            let end = Simulation::new(&car, &road)
                .span(0.0, 10.0)
                .unwrap()
                .run(
                    &SemiImplicitEuler.with_step(black_box(1e-4)),
                    Output::observe(&mut |_| Control::Continue),
                )
                .unwrap();
            end.displacements()[0][0]
        })
    });
    g.bench_function("explicit_euler_static", |b| {
        b.iter(|| {
            let end = Simulation::new(&car, &road)
                .span(0.0, 10.0)
                .unwrap()
                .run(
                    &ExplicitEuler.with_step(black_box(1e-4)),
                    Output::observe(&mut |_| Control::Continue),
                )
                .unwrap();
            end.displacements()[0][0]
        })
    });
    g.finish();
}

/// ode_solvers' Dopri5 with its default parameters, recording every accepted step
/// (its dense output loops forever with dx = 0 and runs out of memory with dx = T1).
fn ode_solvers_dopri5(tol: f64) -> (f64, ode_solvers::dop_shared::Stats) {
    let mut s = ode_solvers::Dopri5::from_param(
        Oscillator,
        0.0,
        T1,
        0.0,
        ode_solvers::Vector2::new(X0, 0.0),
        tol,
        tol,
        0.9,
        0.04,
        0.2,
        10.0,
        T1,
        0.0,
        1_000_000,
        1000,
        ode_solvers::OutputType::Sparse,
    );
    let stats = s.integrate().unwrap();
    (s.y_out().last().unwrap()[0], stats)
}

/// ode_solvers' Dop853 with Hairer's defaults, recording every accepted step. Its stage
/// nodes c₁₂ and c₁₃ are 0 instead of 1, so on this time-dependent forcing its answer is
/// wrong (error about 2e-5 at tol 1e-8) and it takes ~400× the steps; its stiffness
/// detection (which then fires) is off here.
fn ode_solvers_dop853(tol: f64) -> (f64, ode_solvers::dop_shared::Stats) {
    let mut s = ode_solvers::Dop853::from_param(
        Oscillator,
        0.0,
        T1,
        0.0,
        ode_solvers::Vector2::new(X0, 0.0),
        tol,
        tol,
        0.9,
        0.0,
        0.333,
        6.0,
        T1,
        0.0,
        100_000_000,
        u32::MAX,
        ode_solvers::OutputType::Sparse,
    );
    let stats = s.integrate().unwrap();
    (s.y_out().last().unwrap()[0], stats)
}

fn dopri5(c: &mut Criterion) {
    use vibration::ClosedForm;
    use vibration::integrate::{DormandPrince54, DormandPrince853, Output};
    let (s, f) = problem();
    let exact = s.harmonic_response(f, X0, 0.0).unwrap().at(T1).unwrap().x;
    for tol in [1e-8, 1e-10] {
        let dp = DormandPrince54::new(tol, tol).unwrap();
        let dop = DormandPrince853::new(tol, tol).unwrap();
        // Steps, evaluations and end errors, once, beside the timings.
        let run = |name: &str, r: vibration::integrate::Trajectory<f64, f64>| {
            let st = r.stats();
            eprintln!(
                "tol {tol:e} {name}: {} steps, {} rejected, {} evaluations, error {:.2e}",
                st.steps,
                st.rejected,
                st.evaluations,
                (r.last().unwrap().x - exact).abs()
            );
        };
        let sim = || {
            Simulation::new(&s, &f)
                .initial(X0, 0.0)
                .span(0.0, T1)
                .unwrap()
        };
        run("vibration DP54", sim().run(&dp, Output::steps()).unwrap());
        run(
            "vibration DOP853",
            sim().run(&dop, Output::steps()).unwrap(),
        );
        let (x, st) = ode_solvers_dopri5(tol);
        eprintln!(
            "tol {tol:e} ode_solvers Dopri5: {st:?}, error {:.2e}",
            (x - exact).abs()
        );
        if tol == 1e-8 {
            let (x, st) = ode_solvers_dop853(tol);
            eprintln!(
                "tol {tol:e} ode_solvers Dop853: {st:?}, error {:.2e}",
                (x - exact).abs()
            );
        }
        let mut g = c.benchmark_group(format!("dopri5_benchmark_problem_tol_{tol:e}"));
        configure(&mut g);
        g.bench_function("vibration_final_only", |b| {
            b.iter(|| {
                sim()
                    .run(black_box(&dp), Output::end())
                    .unwrap()
                    .last()
                    .unwrap()
                    .x
            })
        });
        g.bench_function("vibration_recorded_every_step", |b| {
            b.iter(|| {
                sim()
                    .run(black_box(&dp), Output::steps())
                    .unwrap()
                    .last()
                    .unwrap()
                    .x
            })
        });
        g.bench_function("ode_solvers_dopri5_recorded", |b| {
            b.iter(|| ode_solvers_dopri5(black_box(tol)).0)
        });
        g.bench_function("vibration_dop853_final_only", |b| {
            b.iter(|| {
                sim()
                    .run(black_box(&dop), Output::end())
                    .unwrap()
                    .last()
                    .unwrap()
                    .x
            })
        });
        g.bench_function("vibration_dop853_recorded_every_step", |b| {
            b.iter(|| {
                sim()
                    .run(black_box(&dop), Output::steps())
                    .unwrap()
                    .last()
                    .unwrap()
                    .x
            })
        });
        if tol == 1e-8 {
            // 7 million evaluations a run (72 million at 1e-10: not timed).
            g.bench_function("ode_solvers_dop853_recorded", |b| {
                b.iter(|| ode_solvers_dop853(black_box(tol)).0)
            });
        }
        g.finish();
    }
}

/// The ratios to quote, each timed in alternation with its baseline (see
/// `common::interleaved`): the ratio printed is the one to quote; the separate groups
/// above give the absolute times.
fn ratios(c: &mut Criterion) {
    use vibration::integrate::DormandPrince54;
    let mut g = c.benchmark_group("interleaved_ratios");
    configure(&mut g);
    interleaved(
        &mut g,
        "rk4_vs_hand_loop",
        || run_to_end(&Fixed::new(RungeKutta4, black_box(H))),
        || hand_rk4(black_box(H), STEPS),
    );
    interleaved(
        &mut g,
        "rk4_vs_ode_solvers_rk4",
        || run_to_end(&Fixed::new(RungeKutta4, black_box(H))),
        || ode_solvers_rk4(black_box(H)),
    );
    interleaved(
        &mut g,
        "newmark_vs_hand_loop",
        || run_to_end(&Newmark::average_acceleration().with_step(black_box(H))),
        || hand_newmark(black_box(H), STEPS),
    );
    let m = StateTransition::harmonic_hold(W).unwrap();
    let (phi, g0, g1) = hold_matrices(H);
    interleaved(
        &mut g,
        "exact_harmonic_hold_vs_hand_loop_2x2",
        || run_to_end(&Fixed::new(m, black_box(H))),
        || hand_exact(black_box(H), STEPS, phi, g0, g1),
    );
    let (s, f) = problem();
    let sim = || {
        Simulation::new(&s, &f)
            .initial(X0, 0.0)
            .span(0.0, T1)
            .unwrap()
    };
    for tol in [1e-8, 1e-10] {
        let dp = DormandPrince54::new(tol, tol).unwrap();
        interleaved(
            &mut g,
            &format!("dopri5_final_only_vs_ode_solvers_tol_{tol:e}"),
            || {
                sim()
                    .run(black_box(&dp), Output::end())
                    .unwrap()
                    .last()
                    .unwrap()
                    .x
            },
            || ode_solvers_dopri5(black_box(tol)).0,
        );
        interleaved(
            &mut g,
            &format!("dopri5_recorded_vs_ode_solvers_tol_{tol:e}"),
            || {
                sim()
                    .run(black_box(&dp), Output::steps())
                    .unwrap()
                    .last()
                    .unwrap()
                    .x
            },
            || ode_solvers_dopri5(black_box(tol)).0,
        );
    }
    g.finish();
}

/// The multi-DOF case of the adaptive pairs: a fixed–fixed chain of 20 unit masses tied by
/// springs of 100 N/m and dampers of 0.2 N·s/m, driven at the first mass by
/// `F0 cos(W t)`, from rest, t ∈ [0, 20].
const CHAIN_N: usize = 20;
const CHAIN_T1: f64 = 20.0;

struct Chain;

impl ode_solvers::System<f64, ode_solvers::SVector<f64, 40>> for Chain {
    fn system(
        &self,
        t: f64,
        y: &ode_solvers::SVector<f64, 40>,
        dy: &mut ode_solvers::SVector<f64, 40>,
    ) {
        let (k, c, n) = (100.0, 0.2, CHAIN_N);
        for i in 0..n {
            let (xl, vl) = if i > 0 {
                (y[i - 1], y[n + i - 1])
            } else {
                (0.0, 0.0)
            };
            let (xr, vr) = if i + 1 < n {
                (y[i + 1], y[n + i + 1])
            } else {
                (0.0, 0.0)
            };
            let f = if i == 0 { F0 * (W * t).cos() } else { 0.0 };
            dy[i] = y[n + i];
            dy[n + i] = f - k * (2.0 * y[i] - xl - xr) - c * (2.0 * y[n + i] - vl - vr);
        }
    }
}

/// ode_solvers' Dopri5 on the chain with its default parameters.
fn ode_solvers_chain(tol: f64) -> f64 {
    let mut s = ode_solvers::Dopri5::from_param(
        Chain,
        0.0,
        CHAIN_T1,
        CHAIN_T1,
        ode_solvers::SVector::<f64, 40>::zeros(),
        tol,
        tol,
        0.9,
        0.04,
        0.2,
        10.0,
        CHAIN_T1,
        0.0,
        10_000_000,
        1000,
        ode_solvers::OutputType::Sparse,
    );
    s.integrate().unwrap();
    s.y_out().last().unwrap()[0]
}

type ChainDynamics<'a> = vibration::integrate::Forced<
    'a,
    f64,
    vibration::MdofSystem<f64>,
    vibration::forcing::AtDof<Harmonic<f64>>,
>;

/// The chain as the crate's own dynamics (`Forced`, the same evaluations as a run of
/// ours), for ode_solvers: the ratio then measures the integrators alone.
struct ChainForced<'a> {
    /// The dynamics and its x, v, a buffers.
    d: std::cell::RefCell<(ChainDynamics<'a>, [nalgebra::DVector<f64>; 3])>,
}

impl ode_solvers::System<f64, ode_solvers::SVector<f64, 40>> for ChainForced<'_> {
    fn system(
        &self,
        t: f64,
        y: &ode_solvers::SVector<f64, 40>,
        dy: &mut ode_solvers::SVector<f64, 40>,
    ) {
        use vibration::integrate::Dynamics;
        let n = CHAIN_N;
        let (d, [x, v, a]) = &mut *self.d.borrow_mut();
        x.as_mut_slice().copy_from_slice(&y.as_slice()[..n]);
        v.as_mut_slice().copy_from_slice(&y.as_slice()[n..]);
        d.acceleration(t, x, v, a);
        dy.as_mut_slice()[..n].copy_from_slice(v.as_slice());
        dy.as_mut_slice()[n..].copy_from_slice(a.as_slice());
    }
}

/// ode_solvers' Dopri5 on the crate's dynamics of the chain.
fn ode_solvers_chain_forced<'a>(
    chain: &'a vibration::MdofSystem<f64>,
    load: &'a vibration::forcing::AtDof<Harmonic<f64>>,
    tol: f64,
) -> f64 {
    let z = || nalgebra::DVector::zeros(CHAIN_N);
    let sys = ChainForced {
        d: std::cell::RefCell::new((
            vibration::integrate::Forced::new(chain, load).unwrap(),
            [z(), z(), z()],
        )),
    };
    let mut s = ode_solvers::Dopri5::from_param(
        sys,
        0.0,
        CHAIN_T1,
        CHAIN_T1,
        ode_solvers::SVector::<f64, 40>::zeros(),
        tol,
        tol,
        0.9,
        0.04,
        0.2,
        10.0,
        CHAIN_T1,
        0.0,
        10_000_000,
        1000,
        ode_solvers::OutputType::Sparse,
    );
    s.integrate().unwrap();
    s.y_out().last().unwrap()[0]
}

/// Both pairs on the benchmark problem and on the chain, each interleaved with
/// ode_solvers' Dopri5 at the same tolerance (a fixed baseline for DOP853 too).
fn pairs(c: &mut Criterion) {
    use vibration::integrate::{DormandPrince54, DormandPrince853};
    let mut g = c.benchmark_group("interleaved_pairs");
    configure(&mut g);
    let (s, f) = problem();
    let sim = || {
        Simulation::new(&s, &f)
            .initial(X0, 0.0)
            .span(0.0, T1)
            .unwrap()
    };
    for tol in [1e-8, 1e-10] {
        let dop = DormandPrince853::new(tol, tol).unwrap();
        interleaved(
            &mut g,
            &format!("dop853_final_only_vs_ode_solvers_dopri5_tol_{tol:e}"),
            || {
                sim()
                    .run(black_box(&dop), Output::end())
                    .unwrap()
                    .last()
                    .unwrap()
                    .x
            },
            || ode_solvers_dopri5(black_box(tol)).0,
        );
    }
    let chain = vibration::structures::uniform_fixed_fixed_chain(CHAIN_N, 1.0, 0.2, 100.0).unwrap();
    let load = vibration::forcing::AtDof::new(CHAIN_N, 0, f).unwrap();
    let sim = || Simulation::new(&chain, &load).span(0.0, CHAIN_T1).unwrap();
    let tol = 1e-8;
    let dp = DormandPrince54::new(tol, tol).unwrap();
    let dop = DormandPrince853::new(tol, tol).unwrap();
    for (name, r) in [
        ("DP54", sim().run(&dp, Output::steps()).unwrap()),
        ("DOP853", sim().run(&dop, Output::steps()).unwrap()),
    ] {
        eprintln!("chain{CHAIN_N} tol {tol:e} {name}: {:?}", r.stats());
    }
    interleaved(
        &mut g,
        &format!("dopri5_chain{CHAIN_N}_final_only_vs_ode_solvers_tol_{tol:e}"),
        || {
            sim()
                .run(black_box(&dp), Output::end())
                .unwrap()
                .last()
                .unwrap()
                .x[0]
        },
        || ode_solvers_chain(black_box(tol)),
    );
    interleaved(
        &mut g,
        &format!("dopri5_chain{CHAIN_N}_final_only_vs_ode_solvers_same_dynamics_tol_{tol:e}"),
        || {
            sim()
                .run(black_box(&dp), Output::end())
                .unwrap()
                .last()
                .unwrap()
                .x[0]
        },
        || ode_solvers_chain_forced(&chain, &load, black_box(tol)),
    );
    interleaved(
        &mut g,
        &format!("dop853_chain{CHAIN_N}_final_only_vs_ode_solvers_dopri5_tol_{tol:e}"),
        || {
            sim()
                .run(black_box(&dop), Output::end())
                .unwrap()
                .last()
                .unwrap()
                .x[0]
        },
        || ode_solvers_chain(black_box(tol)),
    );
    g.finish();
}

criterion_group!(
    benches,
    rk4,
    exact,
    every_method,
    quarter_car,
    dopri5,
    ratios,
    pairs
);

criterion_main!(benches);
