//! Closed-form evaluation speed against hand-written textbook loops, side by side in one
//! run. The baselines are the formulas a user would write for the *easy* regime
//! (underdamped two-term sinusoid, superposition of transient and steady state); they are
//! not accurate near ζ = 1 or ω = ω₀, which is the point of the crate's forms, so the
//! ratio is the price of that accuracy. Quote medians and ratios: the machine is noisy.

mod common;

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use vibration::forcing::{Harmonic, Step};
use vibration::{ClosedForm, MassSpringDamper};

const N: usize = 10_000;

fn times() -> Vec<f64> {
    (0..N).map(|i| i as f64 * 1e-3).collect()
}

/// Sums `f(t)` over the time points, with `t` hidden from the optimiser.
#[inline(always)]
fn sweep(ts: &[f64], mut f: impl FnMut(f64) -> f64) -> f64 {
    ts.iter().map(|&t| f(black_box(t))).sum()
}

fn free(c: &mut Criterion) {
    let (m, cc, k, x0, v0) = (2.0, 0.6, 800.0, 0.01, 0.3);
    let s = MassSpringDamper::new(m, cc, k).unwrap();
    let r = s.free_response(x0, v0).unwrap();
    let ts = times();
    let mut g = c.benchmark_group("free_response_10k_points");
    g.bench_function("vibration", |b| {
        b.iter(|| sweep(&ts, |t| r.at(t).unwrap().x))
    });
    g.bench_function("textbook_underdamped_loop", |b| {
        let sigma = cc / (2.0 * m);
        let wd = (k / m - sigma * sigma).sqrt();
        b.iter(|| {
            sweep(&ts, |t| {
                let (sn, cs) = (wd * t).sin_cos();
                (-sigma * t).exp() * (x0 * cs + (v0 + sigma * x0) / wd * sn)
            })
        })
    });
    g.finish();
}

fn harmonic(c: &mut Criterion) {
    let (m, cc, k, f0, w) = (2.0, 0.6, 800.0, 5.0, 19.0);
    let s = MassSpringDamper::new(m, cc, k).unwrap();
    let r = s
        .harmonic_response(Harmonic::cosine(f0, w).unwrap(), 0.0, 0.0)
        .unwrap();
    let ts = times();
    let mut g = c.benchmark_group("harmonic_response_10k_points");
    g.bench_function("vibration", |b| {
        b.iter(|| sweep(&ts, |t| r.at(t).unwrap().x))
    });
    g.bench_function("textbook_superposition_loop", |b| {
        // x = X cos(ωt − θ) + e^{−σt}(A cos ω_d t + B sin ω_d t), A and B from rest.
        let sigma = cc / (2.0 * m);
        let wd = (k / m - sigma * sigma).sqrt();
        let (re, im) = (k - m * w * w, cc * w);
        let den = re * re + im * im;
        let (hr, hi) = (f0 * re / den, -f0 * im / den);
        let a = -hr;
        let bb = (w * hi - sigma * a) / wd;
        b.iter(|| {
            sweep(&ts, |t| {
                let (s1, c1) = (w * t).sin_cos();
                let (s2, c2) = (wd * t).sin_cos();
                hr * c1 - hi * s1 + (-sigma * t).exp() * (a * c2 + bb * s2)
            })
        })
    });
    g.finish();
}

/// The closed-form timing problem: m = 1, c = 0.4, k = 25, F = 2 cos(4.5 t), x₀ = 0.1,
/// v₀ = 0, at 200 001 points t ∈ [0, 200] (ζ = 0.04, ω/ω₀ = 0.9: well-separated nodes),
/// against the textbook superposition with its four coefficients computed once.
fn harmonic_forced_from_x0(c: &mut Criterion) {
    let (m, cc, k, f0, w, x0, v0): (f64, f64, f64, f64, f64, f64, f64) =
        (1.0, 0.4, 25.0, 2.0, 4.5, 0.1, 0.0);
    let s = MassSpringDamper::new(m, cc, k).unwrap();
    let r = s
        .harmonic_response(Harmonic::cosine(f0, w).unwrap(), x0, v0)
        .unwrap();
    let ts: Vec<f64> = (0..=200_000).map(|i| i as f64 * 1e-3).collect();
    // x = e^{−σt}(A cos ω_d t + B sin ω_d t) + X cos ωt + Y sin ωt.
    let sigma = cc / (2.0 * m);
    let wd = (k / m - sigma * sigma).sqrt();
    let (re, im) = (k - m * w * w, cc * w);
    let den = re * re + im * im;
    let (xc, ys) = (f0 * re / den, f0 * im / den);
    let a = x0 - xc;
    let bb = (v0 - w * ys + sigma * a) / wd;
    let textbook = || {
        sweep(&ts, |t| {
            let (s1, c1) = (w * t).sin_cos();
            let (s2, c2) = (wd * t).sin_cos();
            (-sigma * t).exp() * (a * c2 + bb * s2) + xc * c1 + ys * s1
        })
    };
    let ours = || sweep(&ts, |t| r.at(t).unwrap().x);
    let mut g = c.benchmark_group("harmonic_response_200k_points");
    g.bench_function("vibration", |b| b.iter(ours));
    g.bench_function("textbook_superposition_loop", |b| b.iter(textbook));
    // The ratio to quote: both timed in alternation (see `common::interleaved`).
    common::interleaved(&mut g, "vibration_vs_textbook_interleaved", ours, textbook);
    g.finish();
}

fn step(c: &mut Criterion) {
    let s = MassSpringDamper::new(1.0, 2.0 * 20.0 * 1.000_001, 400.0).unwrap();
    let r = s.step_response(Step::constant(1.0).unwrap()).unwrap();
    let ts = times();
    c.bench_function("step_response_10k_points/vibration_near_critical", |b| {
        b.iter(|| sweep(&ts, |t| r.at(t).unwrap().x))
    });
}

/// The exact step metrics (three bisected roots) against the sampled ones on a
/// 10 000-point record of the same response.
fn step_info(c: &mut Criterion) {
    use vibration::analytic::{StepInfo, StepInfoSettings};
    let mut g = c.benchmark_group("step_info");
    for zeta in [0.05, 1.0, 10.0] {
        let s = MassSpringDamper::from_damping_ratio(1.0, 400.0, zeta).unwrap();
        let r = s.step_response(Step::constant(1.0).unwrap()).unwrap();
        g.bench_function(format!("exact_zeta_{zeta}"), |b| {
            b.iter(|| black_box(&r).info().unwrap())
        });
    }
    let s = MassSpringDamper::from_damping_ratio(1.0, 400.0, 0.05).unwrap();
    let r = s.step_response(Step::constant(1.0).unwrap()).unwrap();
    let ts: Vec<f64> = (0..N).map(|i| i as f64 * 5e-4).collect();
    let xs: Vec<f64> = ts.iter().map(|&t| r.at(t).unwrap().x).collect();
    let set = StepInfoSettings::default();
    g.bench_function("from_samples_10k_zeta_0.05", |b| {
        b.iter(|| StepInfo::from_samples(black_box(&ts), black_box(&xs), &set).unwrap())
    });
}

criterion_group!(
    benches,
    free,
    harmonic,
    harmonic_forced_from_x0,
    step,
    step_info
);
criterion_main!(benches);
