//! Scale: the multi-DOF paths as the structure grows, on the fixed–free chain of unit
//! masses (1 kg) tied by springs of 10⁴ N/m and dampers of 1 N·s/m, driven at its tip by
//! `cos(5 t)` N, n = 100, 300, 1000, 3000.
//!
//! - Construction of the chain against a plain copy of its three diagonals.
//! - An RK4 step against a hand-written O(n) RK4 loop, a Newmark step against a hand
//!   Newmark loop with a tridiagonal LDLᵀ factor, interleaved (ratios of medians).
//! - The n-series of the time per step of every fixed-step method and of the stiff
//!   adaptive method, and its fitted exponent (time ∝ n^p).
//!
//! Steps are `h = 1e-3` s; a run takes `STEP_BUDGET / n` steps (its set-up, the
//! stability check included, is part of the time).

mod common;

use common::interleaved;
use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use std::time::{Duration, Instant};
use vibration::forcing::{AtDof, Harmonic};
use vibration::integrate::{
    Esdirk43, Fixed, GeneralizedAlpha, HhtAlpha, Newmark, Output, RungeKutta4, SemiImplicitEuler,
    Simulation, Solver,
};
use vibration::{ChainLink, MdofSystem};

const SIZES: [usize; 4] = [100, 300, 1000, 3000];
const H: f64 = 1e-3;
const STEP_BUDGET: usize = 1_000_000;
const MASS: f64 = 1.0;
const STIFFNESS: f64 = 1e4;
const DAMPING: f64 = 1.0;
const W: f64 = 5.0;

fn links(n: usize) -> Vec<ChainLink<f64>> {
    vec![
        ChainLink {
            mass: MASS,
            stiffness: STIFFNESS,
            damping: DAMPING,
        };
        n
    ]
}

fn steps(n: usize) -> usize {
    (STEP_BUDGET / n).max(20)
}

type Load = AtDof<Harmonic<f64>>;

fn load(n: usize) -> Load {
    AtDof::new(n, n - 1, Harmonic::cosine(1.0, W).unwrap()).unwrap()
}

/// The tip displacement over `steps` steps of `h` (the span of so many), and the number
/// of steps the method took (accepted, for an adaptive one).
fn run_counted<S>(sys: &MdofSystem<f64>, f: &Load, method: &S, steps: usize) -> (f64, usize)
where
    S: for<'a> Solver<f64, vibration::integrate::Forced<'a, f64, MdofSystem<f64>, Load>>,
{
    let n = sys.mass().dim();
    let end = Simulation::new(sys, f)
        .span(0.0, H * steps as f64)
        .unwrap()
        .run(method, Output::end())
        .unwrap();
    (end.displacements()[0][n - 1], end.stats().steps)
}

fn run<S>(sys: &MdofSystem<f64>, f: &Load, method: &S, steps: usize) -> f64
where
    S: for<'a> Solver<f64, vibration::integrate::Forced<'a, f64, MdofSystem<f64>, Load>>,
{
    run_counted(sys, f, method, steps).0
}

/// `out = f − C v − K x` over `m` for the chain (all links alike), then `/ m`.
#[inline(always)]
fn chain_acc(x: &[f64], v: &[f64], tip_force: f64, out: &mut [f64]) {
    let n = x.len();
    for i in 0..n {
        let (xl, vl) = if i > 0 {
            (x[i - 1], v[i - 1])
        } else {
            (0.0, 0.0)
        };
        let mut f = -STIFFNESS * (x[i] - xl) - DAMPING * (v[i] - vl);
        if i + 1 < n {
            f += STIFFNESS * (x[i + 1] - x[i]) + DAMPING * (v[i + 1] - v[i]);
        } else {
            f += tip_force;
        }
        out[i] = f / MASS;
    }
}

/// Hand RK4 on the chain, O(n) per stage, preallocated.
fn hand_rk4(n: usize, steps: usize) -> f64 {
    let (mut x, mut v) = (vec![0.0; n], vec![0.0; n]);
    let mut k = [(); 4].map(|_| (vec![0.0; n], vec![0.0; n]));
    let (mut xs, mut vs) = (vec![0.0; n], vec![0.0; n]);
    let mut t = 0.0;
    for _ in 0..steps {
        let f0 = (W * t).cos();
        let fh = (W * (t + 0.5 * H)).cos();
        let f1 = (W * (t + H)).cos();
        for (s, (c, f)) in [(0.0, f0), (0.5, fh), (0.5, fh), (1.0, f1)]
            .iter()
            .enumerate()
        {
            if s == 0 {
                xs.copy_from_slice(&x);
                vs.copy_from_slice(&v);
            } else {
                let (kx, kv) = &k[s - 1];
                for i in 0..n {
                    xs[i] = x[i] + c * H * kx[i];
                    vs[i] = v[i] + c * H * kv[i];
                }
            }
            let (kx, kv) = &mut k[s];
            kx.copy_from_slice(&vs);
            chain_acc(&xs, &vs, *f, kv);
        }
        for i in 0..n {
            x[i] += H / 6.0 * (k[0].0[i] + 2.0 * k[1].0[i] + 2.0 * k[2].0[i] + k[3].0[i]);
            v[i] += H / 6.0 * (k[0].1[i] + 2.0 * k[1].1[i] + 2.0 * k[2].1[i] + k[3].1[i]);
        }
        t += H;
    }
    x[n - 1]
}

/// Hand Newmark (average acceleration) on the chain: `M_eff = M + γhC + βh²K` tridiagonal,
/// factored once as `L D Lᵀ`; per step a tridiagonal product and two substitutions.
fn hand_newmark(n: usize, steps: usize) -> f64 {
    let (beta, gamma) = (0.25, 0.5);
    let e = gamma * H * DAMPING + beta * H * H * STIFFNESS;
    // M_eff: diagonal MASS + 2e (the last MASS + e), off-diagonal −e.
    let diag = |i: usize| MASS + if i + 1 < n { 2.0 * e } else { e };
    let (mut d, mut l) = (vec![0.0; n], vec![0.0; n]);
    d[0] = diag(0);
    for i in 1..n {
        l[i] = -e / d[i - 1];
        d[i] = diag(i) - l[i] * l[i] * d[i - 1];
    }
    let (mut x, mut v, mut a) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    let (mut xt, mut vt, mut r) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    chain_acc(&x, &v, 1.0, &mut a);
    let mut t = 0.0;
    for _ in 0..steps {
        t += H;
        for i in 0..n {
            xt[i] = x[i] + H * v[i] + H * H * (0.5 - beta) * a[i];
            vt[i] = v[i] + H * (1.0 - gamma) * a[i];
        }
        // r = f − C ṽ − K x̃ (= M a of the predictors).
        chain_acc(&xt, &vt, (W * t).cos(), &mut r);
        for i in 1..n {
            r[i] -= l[i] * r[i - 1];
        }
        r[n - 1] /= d[n - 1];
        for i in (0..n - 1).rev() {
            r[i] = r[i] / d[i] - l[i + 1] * r[i + 1];
        }
        for i in 0..n {
            x[i] = xt[i] + beta * H * H * r[i];
            v[i] = vt[i] + gamma * H * r[i];
            a[i] = r[i];
        }
    }
    x[n - 1]
}

fn configure(g: &mut criterion::BenchmarkGroup<'_, criterion::measurement::WallTime>) {
    g.sample_size(10)
        .warm_up_time(Duration::from_millis(300))
        .measurement_time(Duration::from_secs(2));
}

/// The construction and step ratios, interleaved.
fn ratios(c: &mut Criterion) {
    let mut g = c.benchmark_group("scale");
    configure(&mut g);
    for n in SIZES {
        let l = links(n);
        interleaved(
            &mut g,
            &format!("chain_construction_vs_copy_of_three_diagonals_n{n}"),
            || MdofSystem::chain(black_box(&l)).unwrap().mass().dim(),
            || {
                let d: [Vec<f64>; 3] = [
                    l.iter().map(|l| l.mass).collect(),
                    l.iter().map(|l| l.stiffness).collect(),
                    l.iter().map(|l| l.damping).collect(),
                ];
                black_box(d)[0].len()
            },
        );
        let sys = MdofSystem::chain(&l).unwrap();
        let f = load(n);
        let s = steps(n);
        let rk4 = Fixed::new(RungeKutta4, H);
        interleaved(
            &mut g,
            &format!("rk4_vs_hand_loop_n{n}"),
            || run(&sys, &f, black_box(&rk4), s),
            || hand_rk4(n, black_box(s)),
        );
        let newmark = Newmark::average_acceleration().with_step(H);
        interleaved(
            &mut g,
            &format!("newmark_vs_hand_tridiagonal_ldlt_loop_n{n}"),
            || run(&sys, &f, black_box(&newmark), s),
            || hand_newmark(n, black_box(s)),
        );
    }
    g.finish();
}

/// The median time per step taken of `f(steps)` over five runs (s).
fn per_step(f: impl Fn(usize) -> (f64, usize), steps: usize) -> f64 {
    let mut t: Vec<f64> = (0..5)
        .map(|_| {
            let start = Instant::now();
            let (x, taken) = f(steps);
            black_box(x);
            start.elapsed().as_secs_f64() / taken.max(1) as f64
        })
        .collect();
    t.sort_by(f64::total_cmp);
    t[2]
}

/// The n-series of every method's time per step and the fitted exponent.
fn series(c: &mut Criterion) {
    // A table printed once, not a criterion measurement (filtered like one).
    let filter: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| !a.starts_with('-'))
        .collect();
    if !filter.iter().all(|f| "scale_series".contains(f.as_str())) {
        return;
    }
    let _ = c;
    type Run = Box<dyn Fn(&MdofSystem<f64>, &Load, usize) -> (f64, usize)>;
    let rows: Vec<(&str, Run)> = vec![
        (
            "RK4",
            Box::new(|s, f, k| run_counted(s, f, &Fixed::new(RungeKutta4, H), k)),
        ),
        (
            "semi-implicit Euler",
            Box::new(|s, f, k| run_counted(s, f, &Fixed::new(SemiImplicitEuler, H), k)),
        ),
        (
            "Newmark",
            Box::new(|s, f, k| run_counted(s, f, &Newmark::average_acceleration().with_step(H), k)),
        ),
        (
            "HHT-α",
            Box::new(|s, f, k| run_counted(s, f, &HhtAlpha::default().with_step(H), k)),
        ),
        (
            "generalized-α",
            Box::new(|s, f, k| {
                run_counted(s, f, &GeneralizedAlpha::new(0.8).unwrap().with_step(H), k)
            }),
        ),
        (
            "ESDIRK4(3) (per accepted step)",
            Box::new(|s, f, k| run_counted(s, f, &Esdirk43::new(1e-6, 1e-9).unwrap(), k)),
        ),
    ];
    eprintln!("scale_series: time per step (µs) on the fixed–free chain, h = {H} s");
    eprint!("{:<32}", "method");
    for n in SIZES {
        eprint!("{:>12}", format!("n = {n}"));
    }
    eprintln!("{:>10}", "n^p");
    for (name, f) in &rows {
        eprint!("{name:<32}");
        let mut pts = Vec::new();
        for n in SIZES {
            let sys = MdofSystem::chain(&links(n)).unwrap();
            let l = load(n);
            let t = per_step(|k| f(&sys, &l, k), steps(n));
            eprint!("{:>12.3}", t * 1e6);
            pts.push(((n as f64).ln(), t.ln()));
        }
        let mx = pts.iter().map(|p| p.0).sum::<f64>() / pts.len() as f64;
        let my = pts.iter().map(|p| p.1).sum::<f64>() / pts.len() as f64;
        let p = pts.iter().map(|q| (q.0 - mx) * (q.1 - my)).sum::<f64>()
            / pts.iter().map(|q| (q.0 - mx).powi(2)).sum::<f64>();
        eprintln!("{p:>10.2}");
    }
}

/// A deterministic pseudo-random number in [−0.5, 0.5) (xorshift).
fn rnd(s: &mut u64) -> f64 {
    *s ^= *s << 13;
    *s ^= *s >> 7;
    *s ^= *s << 17;
    (*s >> 11) as f64 / (1u64 << 53) as f64 - 0.5
}

/// A dense symmetric positive definite `R Rᵀ / n + shift I` of a random `R`.
fn random_spd(n: usize, shift: f64, seed: u64) -> vibration::nalgebra::DMatrix<f64> {
    let mut s = seed;
    let r = vibration::nalgebra::DMatrix::from_fn(n, n, |_, _| rnd(&mut s));
    &r * r.transpose() / n as f64 + vibration::nalgebra::DMatrix::identity(n, n) * shift
}

/// The median wall time of `f` over `runs` runs (s).
fn median_time<R>(runs: usize, f: impl Fn() -> R) -> f64 {
    let mut t: Vec<f64> = (0..runs)
        .map(|_| {
            let start = Instant::now();
            black_box(f());
            start.elapsed().as_secs_f64()
        })
        .collect();
    t.sort_by(f64::total_cmp);
    t[runs / 2]
}

/// Dense symmetric-definite eigen at n = 1000 (random K, M) and the frequencies of a
/// 1000-mass chain: medians printed for `tools/eigen_vs_scipy.py`, which times scipy on
/// the same matrices (written to `target/scale_eigen_{k,m}.f64`, column-major, when
/// `VIBRATION_EIGEN_DUMP` is set).
fn eigen(c: &mut Criterion) {
    use vibration::SecondOrderSystem;
    let filter: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| !a.starts_with('-'))
        .collect();
    if !filter.iter().all(|f| "scale_eigen".contains(f.as_str())) {
        return;
    }
    let _ = c;
    let n = 1000;
    let k = random_spd(n, 0.1, 1);
    let m = random_spd(n, 1.0, 2);
    if std::env::var_os("VIBRATION_EIGEN_DUMP").is_some() {
        for (name, a) in [("k", &k), ("m", &m)] {
            let bytes: Vec<u8> = a.iter().flat_map(|x| x.to_le_bytes()).collect();
            std::fs::write(format!("target/scale_eigen_{name}.f64"), bytes).unwrap();
        }
    }
    let zero = vibration::nalgebra::DMatrix::zeros(n, n);
    let sys = MdofSystem::new(m, zero, k).unwrap();
    let values = median_time(5, || sys.natural_frequencies().unwrap()[0].value());
    let vectors = median_time(5, || vibration::modal::Modes::new(&sys).unwrap().len());
    let chain = MdofSystem::chain(&links(n)).unwrap();
    let chain_values = median_time(5, || chain.natural_frequencies().unwrap()[0].value());
    eprintln!(
        "scale_eigen: n = {n}, random dense K, M: natural_frequencies {:.1} ms, Modes::new {:.1} ms; \
         {n}-mass chain natural_frequencies {:.1} ms",
        values * 1e3,
        vectors * 1e3,
        chain_values * 1e3
    );
}

/// Exact stepping of the (classically damped) chain in modal coordinates: the set-up
/// (the modes and one step) and the time per step, medians of 3, at n = 100 … 1000
/// (3000 takes a quarter of a minute a run: `scale_exact_3000` in the filter adds it).
fn exact(c: &mut Criterion) {
    use vibration::integrate::StateTransition;
    let filter: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| !a.starts_with('-'))
        .collect();
    if !filter
        .iter()
        .all(|f| "scale_exact_3000".contains(f.as_str()))
    {
        return;
    }
    let _ = c;
    let big = filter.iter().any(|f| f == "scale_exact_3000");
    let method = StateTransition::zero_order_hold().with_step(0.01);
    eprintln!("scale_exact: exact stepping (zero-order hold, h = 0.01 s) of the chain");
    eprintln!("{:>8} {:>12} {:>14}", "n", "set-up (s)", "a step (ms)");
    for n in [100, 300, 1000, 3000] {
        if n == 3000 && !big {
            continue;
        }
        let sys = MdofSystem::chain(&links(n)).unwrap();
        let f = load(n);
        let steps = 100;
        let timed = |k: usize| {
            median_time(3, || {
                Simulation::new(&sys, &f)
                    .span(0.0, 0.01 * k as f64)
                    .unwrap()
                    .run(&method, Output::end())
                    .unwrap()
                    .len()
            })
        };
        let (one, many) = (timed(1), timed(steps + 1));
        eprintln!(
            "{n:>8} {one:>12.3} {:>14.3}",
            (many - one) / steps as f64 * 1e3
        );
    }
}

criterion_group!(benches, ratios, series, eigen, exact);
criterion_main!(benches);
