//! The one-degree-of-freedom frequency paths allocate nothing per frequency point: the
//! single-point functions and the sweeps into caller buffers, watched by a counting
//! global allocator (`../common/counting_alloc.rs`, which counts per thread).

use crate::counting_alloc::allocations_during;
use std::hint::black_box;
use vibration::forcing::Harmonic;
use vibration::frequency::{FrequencyResponse, Polar, SteadyState};
use vibration::num_complex::Complex;
use vibration::units::Hertz;
use vibration::{MassSpringDamper, SeriesRlc};

#[test]
fn frequency_hot_paths_do_not_allocate() {
    // The counter sees allocations (so a zero below means something).
    assert_eq!(allocations_during(|| drop(black_box(vec![1u8]))), 1);
    let s = MassSpringDamper::new(2.0, 0.4, 8.0).unwrap();
    let rlc = SeriesRlc::new(1.0, 1e-3, 1e-6).unwrap();
    let omega: Vec<f64> = (0..4000).map(|i| 0.01 * 1.002_f64.powi(i)).collect();
    let (mut mag, mut ph) = (vec![0.0; omega.len()], vec![0.0; omega.len()]);
    let mut out = vec![Complex::new(0.0, 0.0); omega.len()];
    let fr = FrequencyResponse::new(&s).unwrap();
    let n = allocations_during(|| {
        let mut acc = 0.0;
        for &w in &omega {
            let h = fr.receptance(w).unwrap();
            acc += h.magnitude() + h.phase_deg() + h.magnitude_db();
            acc += fr.mobility(w).unwrap().re + fr.accelerance(w).unwrap().re;
            acc += fr.dynamic_stiffness(w).unwrap().re + fr.impedance(w).unwrap().im;
            acc += fr.transmissibility(Hertz(w)).unwrap().re + fr.unbalance_ratio(w).unwrap().re;
            acc += rlc.capacitor_transfer(w).unwrap().re + rlc.current_per_volt(w).unwrap().im;
            let ss = SteadyState::new(&s, &Harmonic::cosine(1.0, w).unwrap()).unwrap();
            acc += ss.at(w).x;
        }
        fr.magnitude_phase_into(&omega, &mut mag, &mut ph).unwrap();
        fr.receptance_into(&omega, &mut out).unwrap();
        black_box(acc);
    });
    assert_eq!(n, 0, "{n} allocations in the frequency hot paths");
}
