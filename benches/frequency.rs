//! Frequency-response speed, side by side in one run with hand-written baselines:
//!
//! * a one-DOF receptance sweep, 1 000 000 log-spaced points in [0.01, 100] rad/s,
//!   magnitude and phase into the caller's buffers, against a plain f64 loop over the
//!   same formula (`1/√((k − mω²)² + (cω)²)`, `−atan2(cω, k − mω²)`), also timed in
//!   alternation with it (the ratio to quote);
//! * the quarter car's transmissibility through the generic FRF (`Frf::new` and
//!   `response` to the road load per point) against its closed form `road_response`,
//!   100 000 points;
//! * one FRF column of the 100-mass chain at 1 000 frequencies: the O(n) banded solve
//!   and modal superposition (all 100 modes) against a dense nalgebra LU per frequency.
//!
//! Quote medians and ratios: the machine is noisy.

mod common;

use criterion::{Criterion, criterion_group, criterion_main};
use std::cell::RefCell;
use std::hint::black_box;
use vibration::frequency::{FrequencyGrid, FrequencyResponse, Frf};
use vibration::modal::Residual;
use vibration::nalgebra::{DMatrix, DVector};
use vibration::num_complex::Complex;
use vibration::{ChainLink, MassSpringDamper, MdofSystem, QuarterCar, QuarterCarParameters};

/// The baseline: `1/√((k − mω²)² + (cω)²)` and `−atan2(cω, k − mω²)` in a plain loop.
#[inline(always)]
fn hand_sweep(omega: &[f64], mag: &mut [f64], ph: &mut [f64], (m, cc, k): (f64, f64, f64)) {
    for ((&w, mg), p) in omega.iter().zip(mag.iter_mut()).zip(ph.iter_mut()) {
        let re = k - m * w * w;
        let im = cc * w;
        *mg = 1.0 / (re * re + im * im).sqrt();
        *p = -im.atan2(re);
    }
}

fn sdof_sweep(c: &mut Criterion) {
    let n = 1_000_000;
    let omega = FrequencyGrid::logarithmic(0.01, 100.0, n)
        .unwrap()
        .omega()
        .to_vec();
    let (m, cc, k) = (1.0_f64, 0.1, 1.0);
    let fr = FrequencyResponse::new(&MassSpringDamper::new(m, cc, k).unwrap()).unwrap();
    let (mut mag, mut ph) = (vec![0.0; n], vec![0.0; n]);
    let mut g = c.benchmark_group("sdof_receptance_sweep_1M");
    g.sample_size(20);
    g.bench_function("vibration_magnitude_phase_into", |b| {
        b.iter(|| {
            fr.magnitude_phase_into(black_box(&omega), &mut mag, &mut ph)
                .unwrap();
            black_box(mag[n / 2] + ph[n / 2])
        })
    });
    g.bench_function("hand_loop_f64", |b| {
        b.iter(|| {
            hand_sweep(black_box(&omega), &mut mag, &mut ph, (m, cc, k));
            black_box(mag[n / 2] + ph[n / 2])
        })
    });
    // The ratio to quote: both timed in alternation (see `common::interleaved`).
    let ours_buf = RefCell::new((vec![0.0; n], vec![0.0; n]));
    let hand_buf = RefCell::new((vec![0.0; n], vec![0.0; n]));
    common::interleaved(
        &mut g,
        "sweep_vs_hand_loop_interleaved",
        || {
            let (mag, ph) = &mut *ours_buf.borrow_mut();
            fr.magnitude_phase_into(black_box(&omega), mag, ph).unwrap();
            mag[n / 2] + ph[n / 2]
        },
        || {
            let (mag, ph) = &mut *hand_buf.borrow_mut();
            hand_sweep(black_box(&omega), mag, ph, (m, cc, k));
            mag[n / 2] + ph[n / 2]
        },
    );
    g.finish();
}

fn quarter_car_sweep(c: &mut Criterion) {
    let car = QuarterCar::new(QuarterCarParameters {
        sprung_mass: 300.0,
        unsprung_mass: 40.0,
        suspension_stiffness: 20e3,
        suspension_damping: 1.5e3,
        tyre_stiffness: 200e3,
        tyre_damping: 0.0,
    })
    .unwrap();
    let omega = FrequencyGrid::logarithmic(0.1, 500.0, 100_000)
        .unwrap()
        .omega()
        .to_vec();
    let mut g = c.benchmark_group("quarter_car_transmissibility_100k");
    g.sample_size(10);
    g.bench_function("generic_frf", |b| {
        b.iter(|| {
            omega
                .iter()
                .map(|&w| {
                    let w = black_box(w);
                    let z = Frf::new(&car).unwrap();
                    z.response(&car.road_load(w).unwrap(), w).unwrap()[0].norm()
                })
                .sum::<f64>()
        })
    });
    g.bench_function("closed_form_road_response", |b| {
        b.iter(|| {
            omega
                .iter()
                .map(|&w| car.road_response(black_box(w)).unwrap().body.norm())
                .sum::<f64>()
        })
    });
    g.finish();
}

fn chain_column(c: &mut Criterion) {
    let n = 100;
    let link = ChainLink {
        mass: 1.0,
        stiffness: 1000.0,
        damping: 0.0,
    };
    let sys = MdofSystem::chain(&vec![link; n])
        .unwrap()
        .with_rayleigh_damping(0.0, 0.01)
        .unwrap();
    let frf = Frf::new(&sys).unwrap();
    let omega = FrequencyGrid::logarithmic(0.1, 100.0, 1000)
        .unwrap()
        .omega()
        .to_vec();
    let mut g = c.benchmark_group("chain100_frf_column_1000_freqs");
    g.sample_size(10);
    g.bench_function("banded_frf_column", |b| {
        b.iter(|| {
            omega
                .iter()
                .map(|&w| frf.column(n - 1, black_box(w)).unwrap()[n - 1].norm())
                .sum::<f64>()
        })
    });
    let modal = vibration::modal::ModalModel::new(&sys).unwrap();
    g.bench_function("modal_superposition_all_modes", |b| {
        b.iter(|| {
            omega
                .iter()
                .map(|&w| {
                    modal
                        .frf_column(n - 1, black_box(w), n, Residual::Omitted)
                        .unwrap()[n - 1]
                        .norm()
                })
                .sum::<f64>()
        })
    });
    g.bench_function("dense_nalgebra_lu", |b| {
        let (mm, cm, km) = (sys.mass(), sys.damping(), sys.stiffness());
        b.iter(|| {
            omega
                .iter()
                .map(|&w| {
                    let w = black_box(w);
                    let z = DMatrix::from_fn(n, n, |i, j| {
                        Complex::new(km[(i, j)] - w * w * mm[(i, j)], w * cm[(i, j)])
                    });
                    let mut rhs = DVector::from_element(n, Complex::new(0.0, 0.0));
                    rhs[n - 1] = Complex::new(1.0, 0.0);
                    z.lu().solve(&rhs).unwrap()[n - 1].norm()
                })
                .sum::<f64>()
        })
    });
    g.finish();
}

criterion_group!(benches, sdof_sweep, quarter_car_sweep, chain_column);
criterion_main!(benches);
