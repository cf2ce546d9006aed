//! Structures speed:
//!
//! * the elastic response spectrum of a 40 s record sampled at 100 Hz (4 001 samples) for
//!   100 log-spaced periods in [0.02, 10] s × 3 damping ratios: 300 exact Nigam–Jennings
//!   runs, coefficients once per (T, ζ), peaks at the samples;
//! * the same with the peaks searched between samples (`Subdivided { factor: 4 }`);
//! * the spectrum at the samples against a hand Nigam–Jennings loop (the textbook
//!   coefficients from `e^{−ζωΔt}`, `sin ω_dΔt`, `cos ω_dΔt`, then the recurrence with the
//!   same peaks), timed in alternation (`common::interleaved`): the ratio to quote;
//! * the eigen-decomposition (`natural_frequencies`) of a 200-mass chain and of a
//!   200-element simply supported beam (398 DOFs).
//!
//! Quote medians: the machine is noisy.

mod common;

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use vibration::structures::{
    Beam, BeamProperties, BeamSupport, GroundMotion, PeakSearch, ResponseSpectrum,
};
use vibration::{ChainLink, MdofSystem, SecondOrderSystem};

/// A seeded accelerogram-like record: a sum of enveloped sines with pseudo-random
/// frequencies and phases (a linear congruential generator, so the bench is reproducible).
fn record() -> GroundMotion<f64> {
    let dt = 0.01;
    let n = 4001;
    let mut seed: u64 = 0x2545F4914F6CDD1D;
    let mut next = || {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    let comps: Vec<(f64, f64)> = (0..30)
        .map(|_| (0.3 + 12.0 * next(), std::f64::consts::TAU * next()))
        .collect();
    let a = (0..n)
        .map(|k| {
            let t = k as f64 * dt;
            let env = (t / 4.0).powi(2) * (2.0 * (1.0 - t / 4.0)).exp();
            env * comps
                .iter()
                .map(|&(f, p)| (std::f64::consts::TAU * f * t + p).sin())
                .sum::<f64>()
                * 0.2
        })
        .collect();
    GroundMotion::new(dt, a).unwrap()
}

fn spectrum(c: &mut Criterion) {
    let g = record();
    let periods: Vec<f64> = (0..100)
        .map(|i| 0.02 * (500f64).powf(i as f64 / 99.0))
        .collect();
    let zetas = [0.02, 0.05, 0.1];
    let mut grp = c.benchmark_group("response_spectrum_40s_100Hz_100T_3zeta");
    grp.sample_size(20);
    grp.bench_function("at_samples", |b| {
        b.iter(|| black_box(ResponseSpectrum::new(black_box(&g), &periods, &zetas).unwrap()))
    });
    grp.bench_function("subdivided_4", |b| {
        b.iter(|| {
            black_box(
                ResponseSpectrum::with_peak_search(
                    black_box(&g),
                    &periods,
                    &zetas,
                    PeakSearch::Subdivided { factor: 4 },
                )
                .unwrap(),
            )
        })
    });
    let hand = || hand_spectrum(black_box(&g), &periods, &zetas);
    let ours = ResponseSpectrum::new(&g, &periods, &zetas).unwrap();
    for (o, (sd, paa)) in ours.ordinates().iter().zip(hand()) {
        assert!((o.sd - sd).abs() <= 1e-8 * sd, "{} vs {sd}", o.sd);
        assert!((o.paa - paa).abs() <= 1e-8 * paa, "{} vs {paa}", o.paa);
    }
    common::interleaved(
        &mut grp,
        "at_samples_vs_hand_nigam_jennings_interleaved",
        || {
            black_box(ResponseSpectrum::new(black_box(&g), &periods, &zetas).unwrap())
                .ordinates()
                .len()
        },
        || black_box(hand()).len(),
    );
    grp.finish();
}

/// The textbook Nigam–Jennings spectrum (underdamped oscillators only): for each period
/// (outer) and damping ratio (inner), `u'' + 2ζωu' + ω²u = −a_g` stepped exactly under
/// the linearly interpolated record, `(u, v) ← A (u, v) + B (a₀, a₁)` with `A` from the
/// free response and `B` from the linear particular solution; the peaks of `|u|` (Sd)
/// and of the absolute acceleration `|2ζωv + ω²u|` (PAA).
fn hand_spectrum(g: &GroundMotion<f64>, periods: &[f64], zetas: &[f64]) -> Vec<(f64, f64)> {
    let (dt, a) = (g.dt(), g.samples());
    let mut out = Vec::with_capacity(periods.len() * zetas.len());
    for &t in periods {
        for &z in zetas {
            let w = std::f64::consts::TAU / t;
            let wd = w * (1.0 - z * z).sqrt();
            let (e, (s, c)) = ((-z * w * dt).exp(), (wd * dt).sin_cos());
            let a11 = e * (c + z * w / wd * s);
            let a12 = e * s / wd;
            let a21 = -w * w / wd * e * s;
            let a22 = e * (c - z * w / wd * s);
            // u_p = α + βt for the load −(a₀ + (a₁ − a₀) t/Δt): α, β linear in a₀, a₁.
            let (al0, al1) = (
                -1.0 / (w * w) - 2.0 * z / (w * w * w * dt),
                2.0 * z / (w * w * w * dt),
            );
            let (be0, be1) = (1.0 / (w * w * dt), -1.0 / (w * w * dt));
            let b11 = (1.0 - a11) * al0 + (dt - a12) * be0;
            let b12 = (1.0 - a11) * al1 + (dt - a12) * be1;
            let b21 = -a21 * al0 + (1.0 - a22) * be0;
            let b22 = -a21 * al1 + (1.0 - a22) * be1;
            let (mut u, mut v, mut sd, mut paa) = (0.0_f64, 0.0_f64, 0.0_f64, 0.0_f64);
            for p in a.windows(2) {
                let (a0, a1) = (p[0], p[1]);
                (u, v) = (
                    a11 * u + a12 * v + b11 * a0 + b12 * a1,
                    a21 * u + a22 * v + b21 * a0 + b22 * a1,
                );
                sd = sd.max(u.abs());
                paa = paa.max((2.0 * z * w * v + w * w * u).abs());
            }
            out.push((sd, paa));
        }
    }
    out
}

fn eigen(c: &mut Criterion) {
    let link = ChainLink {
        mass: 1.0,
        stiffness: 1000.0,
        damping: 0.0,
    };
    let chain = MdofSystem::chain(&[link; 200]).unwrap();
    let deck = BeamProperties {
        length: 30.0,
        flexural_rigidity: 1.5e9,
        mass_per_length: 2e3,
    };
    let beam = Beam::new(deck, BeamSupport::SimplySupported, 200).unwrap();
    let mut grp = c.benchmark_group("natural_frequencies");
    grp.sample_size(10);
    grp.bench_function("chain_200_dof", |b| {
        b.iter(|| black_box(black_box(&chain).natural_frequencies().unwrap()))
    });
    grp.bench_function("beam_200_elements_398_dof", |b| {
        b.iter(|| black_box(black_box(&beam).natural_frequencies().unwrap()))
    });
    grp.finish();
}

criterion_group!(benches, spectrum, eigen);
criterion_main!(benches);
