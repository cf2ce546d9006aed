//! Structures speed:
//!
//! * the elastic response spectrum of a 40 s record sampled at 100 Hz (4 001 samples) for
//!   100 log-spaced periods in [0.02, 10] s × 3 damping ratios: 300 exact Nigam–Jennings
//!   runs, coefficients once per (T, ζ), peaks at the samples;
//! * the same with the peaks searched between samples (`Subdivided { factor: 4 }`);
//! * the eigen-decomposition (`natural_frequencies`) of a 200-mass chain and of a
//!   200-element simply supported beam (398 DOFs).
//!
//! Quote medians: the machine is noisy.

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
    grp.finish();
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
