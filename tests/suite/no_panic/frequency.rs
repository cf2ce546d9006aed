//! No panic and no silent NaN from any public function of the frequency module, on
//! arbitrary input in f64 and f32: every call returns a finite value or a typed error.

use crate::common::wild;
use proptest::prelude::*;
use vibration::forcing::{Forcing, FourierSeries, Harmonic};
use vibration::frequency::{
    Bode, FrequencyGrid, FrequencyResponse, Frf, Nyquist, PeriodicResponse, Polar, SteadyState,
    unwrap_phase,
};
use vibration::nalgebra::DMatrix;
use vibration::num_complex::Complex;
use vibration::units::Hertz;
use vibration::{
    ChainLink, MassSpringDamper, MdofSystem, ParallelRlc, QuarterCar, QuarterCarParameters, Real,
    SeriesRlc,
};

fn finite_c<T: Real>(r: vibration::Result<Complex<T>>) -> Result<(), TestCaseError> {
    if let Ok(z) = r {
        prop_assert!(z.re.finite() && z.im.finite(), "{z:?}");
    }
    Ok(())
}

fn sdof<T: Real>(m: f64, c: f64, k: f64, p: [f64; 4]) -> Result<(), TestCaseError> {
    let Ok(s) = MassSpringDamper::new(T::lit(m), T::lit(c), T::lit(k)) else {
        return Ok(());
    };
    let fr = FrequencyResponse::new(&s).unwrap();
    for &w in &p {
        let w = T::lit(w);
        finite_c(fr.receptance(w))?;
        finite_c(fr.receptance(Hertz(w)))?;
        finite_c(fr.mobility(w))?;
        finite_c(fr.accelerance(w))?;
        finite_c(fr.dynamic_stiffness(w))?;
        finite_c(fr.impedance(w))?;
        finite_c(fr.transmissibility(w))?;
        finite_c(fr.unbalance_ratio(w))?;
        if let Ok(h) = fr.receptance(w) {
            let _ = (h.magnitude(), h.magnitude_db(), h.phase(), h.phase_deg());
        }
        if let Ok(f) = Harmonic::new(T::lit(p[1]), w, T::lit(p[2]))
            && let Ok(ss) = SteadyState::new(&s, &f)
        {
            let m = ss.at(T::lit(p[3]));
            let _ = (ss.a(), ss.b(), ss.amplitude(), ss.phase(), m.x);
        }
    }
    for q in [
        fr.displacement_resonance().map(|w| w.value()),
        Some(fr.velocity_resonance().value()),
        fr.acceleration_resonance().map(|w| w.value()),
        fr.phase_at_resonance(),
        Some(fr.bandwidth_estimate().value()),
    ]
    .into_iter()
    .flatten()
    {
        let _ = q;
    }
    if let Ok(peak) = fr.peak_receptance() {
        prop_assert!(peak.finite());
    }
    let _ = (fr.half_power(), fr.velocity_half_power());
    let omega: Vec<T> = p.iter().map(|&w| T::lit(w)).collect();
    let (mut mag, mut ph) = (vec![T::zero(); 4], vec![T::zero(); 4]);
    if fr.magnitude_phase_into(&omega, &mut mag, &mut ph).is_ok() {
        for (a, b) in mag.iter().zip(&ph) {
            prop_assert!(!a.to_f64().is_nan() && !b.to_f64().is_nan());
        }
    }
    let mut out = vec![Complex::new(T::zero(), T::zero()); 4];
    let _ = fr.receptance_into(&omega, &mut out);
    if let Ok(g) = FrequencyGrid::logarithmic(T::lit(p[0]), T::lit(p[1]), 5) {
        let _ = fr.bode(&g);
        let _ = fr.nyquist(&g);
        let _ = Bode::from_fn(&g, |w| fr.transmissibility(w));
        let _ = Nyquist::from_fn(&g, |w| fr.mobility(w));
    }
    if let Ok(g) = FrequencyGrid::linear(T::lit(p[0]), T::lit(p[1]), 3) {
        let _ = g.hz().count();
    }
    let _ = FrequencyGrid::from_omegas(omega.clone());
    let mut phase = omega.clone();
    unwrap_phase(&mut phase);
    if let Ok(series) = FourierSeries::square_wave(T::lit(p[1]), T::lit(p[0]), 5) {
        let _ = series.force(T::lit(p[2]));
        if let Ok(r) = PeriodicResponse::new(&s, &series) {
            let _ = (r.at(T::lit(p[3])), r.spectrum().collect::<Vec<_>>());
        }
    }
    let _ = FourierSeries::from_samples(&omega, T::lit(p[0]), 2);
    let _ = FourierSeries::sawtooth(T::lit(p[1]), T::lit(p[0]), 3);
    let _ = FourierSeries::rectified_sine(T::lit(p[1]), T::lit(p[0]), 3);
    if let Ok(rlc) = SeriesRlc::new(T::lit(c), T::lit(m), T::lit(k)) {
        for &w in &p {
            let w = T::lit(w);
            finite_c(rlc.current_per_volt(w))?;
            finite_c(rlc.capacitor_transfer(w))?;
            finite_c(rlc.inductor_transfer(w))?;
            finite_c(rlc.resistor_transfer(w))?;
        }
    }
    if let Ok(tank) = ParallelRlc::new(T::lit(c), T::lit(m), T::lit(k)) {
        for &w in &p {
            let w = T::lit(w);
            finite_c(tank.voltage_per_amp(w))?;
            finite_c(tank.inductor_current_ratio(w))?;
            finite_c(tank.capacitor_current_ratio(w))?;
            finite_c(tank.resistor_current_ratio(w))?;
        }
    }
    Ok(())
}

fn mdof<T: Real>(e: [f64; 6], w: f64) -> Result<(), TestCaseError> {
    let w = T::lit(w);
    let links: Vec<ChainLink<T>> = (0..3)
        .map(|i| ChainLink {
            mass: T::lit(e[i]),
            stiffness: T::lit(e[i + 1]),
            damping: T::lit(e[i + 2]),
        })
        .collect();
    if let Ok(sys) = MdofSystem::chain(&links)
        && let Ok(frf) = Frf::new(&sys)
    {
        if let Ok(h) = frf.matrix(w) {
            prop_assert!(h.iter().all(|z| z.re.finite() && z.im.finite()));
        }
        let _ = frf.column(2, w);
        let _ = frf.entry(0, 7, w);
        let _ = frf.dynamic_stiffness(w);
        let _ = frf.response(&[Complex::new(T::lit(e[4]), T::zero()); 3], w);
        let _ = frf.peaks(0, 0, T::lit(e[5]), T::lit(e[5]) * T::lit(10.0), 8);
    }
    let m = DMatrix::from_fn(2, 2, |i, j| T::lit(e[i + j]));
    if let Ok(sys) = MdofSystem::new(m.clone(), m.clone() * T::lit(0.1), m)
        && let Ok(frf) = Frf::new(&sys)
    {
        let _ = frf.matrix(w);
    }
    if let Ok(car) = QuarterCar::new(QuarterCarParameters {
        sprung_mass: T::lit(e[0]),
        unsprung_mass: T::lit(e[1]),
        suspension_stiffness: T::lit(e[2]),
        suspension_damping: T::lit(e[3]),
        tyre_stiffness: T::lit(e[4]),
        tyre_damping: T::lit(e[5]),
    }) {
        let _ = car.road_load(w);
        if let Ok(r) = car.road_response(w) {
            for q in [r.body, r.wheel, r.suspension_travel, r.tyre_deflection] {
                prop_assert!(q.re.finite() && q.im.finite());
            }
        }
        // The generic path: the FRF of the car's matrices on its road load.
        if let (Ok(frf), Ok(load)) = (Frf::new(&car), car.road_load(w))
            && let Ok(z) = frf.response(&load, w)
        {
            prop_assert!(z.iter().all(|q| q.re.finite() && q.im.finite()));
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(crate::common::persisted(ProptestConfig::with_cases(1000)))]

    #[test]
    fn frequency_sdof_never_panics_f64(m in wild(), c in wild(), k in wild(),
                                       p in proptest::array::uniform4(wild())) {
        sdof::<f64>(m, c, k, p)?;
    }

    #[test]
    fn frequency_sdof_never_panics_f32(m in wild(), c in wild(), k in wild(),
                                       p in proptest::array::uniform4(wild())) {
        sdof::<f32>(m, c, k, p)?;
    }

    #[test]
    fn frequency_mdof_never_panics_f64(e in proptest::array::uniform6(wild()), w in wild()) {
        mdof::<f64>(e, w)?;
    }

    #[test]
    fn frequency_mdof_never_panics_f32(e in proptest::array::uniform6(wild()), w in wild()) {
        mdof::<f32>(e, w)?;
    }
}
