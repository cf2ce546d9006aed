//! Earthquake response spectra: every `response_spectrum` row of the 50-digit reference
//! data (`tests/data/reference/`, sections I and J of its README) within its strict
//! tolerance in f64 and within a stated f32 tolerance; the exact step coefficients
//! against the crate's SDOF closed forms; the single-harmonic record against the closed
//! form; the short- and long-period limits; the peak-search refinement; SRSS and CQC;
//! one record as the input of the spectrum and of the integrators.

use crate::common::reference::{num, rows};
use std::collections::HashMap;
use std::f64::consts::PI;
use vibration::analytic::HarmonicResponse;
use vibration::forcing::{Forcing, Harmonic, Influence, Sampled, Step};
use vibration::integrate::{HhtAlpha, Output, RungeKutta4, Simulation, StateTransition};
use vibration::modal::ModalModel;
use vibration::structures::{
    BuildingDamping, GroundMotion, NigamJennings, PeakSearch, ResponseSpectrum, ShearBuilding, cqc,
    cqc_correlation, modal_ground_motion_history, response_history, spectral_ordinate, srss,
};
use vibration::{BaseExcited, ClosedForm, MassSpringDamper, Real};

const U64: f64 = f64::EPSILON / 2.0;
const U32: f64 = f32::EPSILON as f64 / 2.0;

fn records<T: Real>() -> HashMap<String, GroundMotion<T>> {
    rows("ground_motion_records.jsonl")
        .iter()
        .map(|r| {
            let samples: Vec<T> = r["samples"]
                .as_array()
                .unwrap()
                .iter()
                .map(|x| T::lit(x.as_f64().unwrap()))
                .collect();
            let id = r["id"].as_str().unwrap().to_string();
            (
                id,
                GroundMotion::new(T::lit(num(r, "dt")), samples).unwrap(),
            )
        })
        .collect()
}

/// Every row: `Sd` and `PAA` against `tol_strict` (f64), PSV and PSA as `ω·Sd`, `ω²·Sd`
/// with the rounding of ω = 2π/T added.
#[test]
fn every_reference_row_f64_strict() {
    let recs = records::<f64>();
    let rows = rows("response_spectrum.jsonl");
    assert_eq!(rows.len(), 240, "every row is checked");
    let mut worst = (0.0_f64, String::new());
    let mut worst_rel = 0.0_f64;
    let mut sample_index_agree = 0;
    for row in &rows {
        let rec = &recs[row["record"].as_str().unwrap()];
        let (t, z) = (num(row, "T"), num(row, "zeta"));
        let o = spectral_ordinate(rec, t, z, PeakSearch::Samples).unwrap();
        let w = 2.0 * PI / t;
        let tol = &row["tol_strict"];
        let (tsd, tpaa) = (tol["Sd"].as_f64().unwrap(), tol["PAA"].as_f64().unwrap());
        let checks = [
            ("Sd", o.sd, num(row, "Sd"), tsd),
            ("PAA", o.paa, num(row, "PAA"), tpaa),
            (
                "PSV",
                o.psv,
                num(row, "PSV"),
                w * tsd + 4.0 * U64 * num(row, "PSV"),
            ),
            (
                "PSA",
                o.psa,
                num(row, "PSA"),
                w * w * tsd + 6.0 * U64 * num(row, "PSA"),
            ),
        ];
        for (key, got, want, tol) in checks {
            let err = (got - want).abs();
            assert!(
                err <= tol,
                "{} {key}: got {got:e}, want {want:e}, err {err:e} > tol {tol:e}",
                row["id"]
            );
            if err / tol > worst.0 {
                worst = (err / tol, format!("{} {key}", row["id"]));
            }
            worst_rel = worst_rel.max(err / want.abs());
        }
        let k_sd = num(row, "k_Sd");
        if (o.time_sd / rec.dt() - k_sd).abs() < 0.5 {
            sample_index_agree += 1;
        }
    }
    println!(
        "response_spectrum f64: 240 rows, worst err/tol_strict = {:.3} ({}), worst relative error {:.2e}, peak sample index agrees on {sample_index_agree}/240",
        worst.0, worst.1, worst_rel
    );
    assert!(sample_index_agree >= 235);
}

/// f32: the same rows at `64·u₃₂·(value + sens) + 2·N·u₃₂·value`, with `sens = sens_Sd` (or
/// `sens_PAA`), the row's own conditioning, and `N = 2000` steps. Justification: rounding
/// the samples to f32 perturbs the peak by up to `u₃₂·sens` (that is what `sens`
/// measures), and ω = 2π/T and the step coefficients carry a few u₃₂ each (the first
/// term, generously). The second term is systematic: the transition matrix is rounded
/// once, so the modulus of its eigenvalues is off by up to about u₃₂, and the same
/// matrix is applied N times — an undamped response (ζ = 0 rows) grows or decays by up
/// to `N·u₃₂` relative over the record (measured: 0.10·N·u₃₂ beyond the first term, on the worst row;
/// 0.43 before the transition matrix was formed as I + E, see `NigamJennings`). The same
/// mechanism in f64 is `2000·u₆₄ ≈ 2e-13`, inside `tol_strict`.
#[test]
fn every_reference_row_f32() {
    let recs = records::<f32>();
    let rows = rows("response_spectrum.jsonl");
    let mut worst = (0.0_f64, String::new());
    let mut drift = 0.0_f64;
    for row in &rows {
        let rec = &recs[row["record"].as_str().unwrap()];
        let (t, z) = (num(row, "T") as f32, num(row, "zeta") as f32);
        let o = spectral_ordinate(rec, t, z, PeakSearch::Samples).unwrap();
        for (key, got, sens) in [
            ("Sd", o.sd as f64, num(row, "sens_Sd")),
            ("PAA", o.paa as f64, num(row, "sens_PAA")),
        ] {
            let want = num(row, key);
            let tol = 64.0 * U32 * (want.abs() + sens) + 2.0 * 2000.0 * U32 * want.abs();
            let err = (got - want).abs();
            assert!(err <= tol, "{} {key} f32: err {err:e} > {tol:e}", row["id"]);
            drift =
                drift.max((err - 16.0 * U32 * (want.abs() + sens)) / (2000.0 * U32 * want.abs()));
            if err / tol > worst.0 {
                worst = (err / tol, format!("{} {key}", row["id"]));
            }
        }
    }
    println!(
        "response_spectrum f32: worst err/tol = {:.3} ({}); beyond 16·u₃₂·(value + sens), at most {drift:.2}·N·u₃₂·value",
        worst.0, worst.1
    );
}

/// The four step coefficients of every regime against the crate's SDOF closed forms:
/// the transition matrix is the free response from unit initial states, and `q₀ + q₁`
/// is minus the response to a unit step force (`m = 1`, `c = 2ζω`, `k = ω²`). Covers
/// small `ωh` (where textbook coefficients cancel), ζ = 1 ± 1e-9 and exactly 1, and
/// heavy overdamping.
#[test]
fn step_coefficients_match_closed_forms() {
    let mut worst = 0.0_f64;
    for &w in &[1e-4_f64, 0.01, 0.2 * PI, 2.0 * PI, 100.0, 314.0] {
        for &z in &[0.0_f64, 0.02, 0.2, 1.0 - 1e-9, 1.0, 1.0 + 1e-9, 2.0, 50.0] {
            for &h in &[1e-3_f64, 0.01, 0.05] {
                let s = NigamJennings::new(w, z, h).unwrap();
                let sys = MassSpringDamper::new(1.0, 2.0 * z * w, w * w).unwrap();
                let p = s.transition();
                let from_u = sys.free_response(1.0, 0.0).unwrap().at(h).unwrap();
                let from_v = sys.free_response(0.0, 1.0).unwrap().at(h).unwrap();
                let step = sys
                    .step_response(Step::new(1.0, 0.0).unwrap())
                    .unwrap()
                    .at(h)
                    .unwrap();
                let (q0, q1) = s.input_weights();
                // Transition entries relative to their natural scale (entries of e^{hA} are
                // bounded by about 1 in the units [u, v/ω]: what an error does to the
                // state); the input weights relative to min(static scale, small-step
                // scale): `1/ω²` or `h²` for u, `1/ω` or `h` for v — for small ωh that is
                // full relative accuracy, where textbook forms lose 2·log₁₀(1/ωh) digits.
                let cmp = [
                    (p[0][0], from_u.x, 1.0),
                    (p[1][0], from_u.v, w),
                    (p[0][1], from_v.x, 1.0 / w),
                    (p[1][1], from_v.v, 1.0),
                    (-(q0[0] + q1[0]), step.x, (1.0 / (w * w)).min(h * h)),
                    (-(q0[1] + q1[1]), step.v, (1.0 / w).min(h)),
                ];
                for (i, (got, want, scale)) in cmp.into_iter().enumerate() {
                    let e = (got - want).abs() / scale;
                    worst = worst.max(e);
                    assert!(
                        e < 2e-14,
                        "ω {w} ζ {z} h {h} entry {i}: {got:e} vs {want:e}"
                    );
                }
            }
        }
    }
    println!("step coefficients vs closed forms: worst scaled error {worst:.2e}");
}

/// A record of one harmonic: `a_g = A cos(Ωt)` sampled and held linearly. The response at
/// the samples equals the closed form (`HarmonicResponse` of `u'' + 2ζωu' + ω²u =
/// −A cos Ωt` from rest) up to the error of the hold itself, `|a_g − FOH| ≤ AΩ²dt²/8`,
/// propagated through `∫|g| ≤ t/ω` — so the error must fall as dt², which is checked —
/// and the peak absolute acceleration equals that of `BaseExcited` with
/// `y = −(A/Ω²) cos Ωt`.
#[test]
fn harmonic_record_equals_closed_form() {
    let (amp, big_w) = (2.0_f64, 2.0 * PI * 1.5);
    let (period, zeta) = (0.8_f64, 0.05);
    let w = 2.0 * PI / period;
    let dur = 8.0;
    let mut errors = Vec::new();
    for &dt in &[0.004, 0.002, 0.001] {
        let n = (dur / dt) as usize + 1;
        let a: Vec<f64> = (0..n)
            .map(|k| amp * (big_w * k as f64 * dt).cos())
            .collect();
        let g = GroundMotion::new(dt, a).unwrap();
        let o = spectral_ordinate(&g, period, zeta, PeakSearch::Samples).unwrap();
        // Closed form: unit mass, force −A cos Ωt.
        let sys = MassSpringDamper::new(1.0, 2.0 * zeta * w, w * w).unwrap();
        let r =
            HarmonicResponse::new(&sys, Harmonic::cosine(-amp, big_w).unwrap(), 0.0, 0.0).unwrap();
        // Absolute motion: base y = −(A/Ω²) cos Ωt, from x(0) = y(0), x'(0) = 0.
        let y0 = -amp / (big_w * big_w);
        let base = BaseExcited::new(1.0, 2.0 * zeta * w, w * w).unwrap();
        let f = base.harmonic_base_force(y0, big_w).unwrap();
        let abs = base.harmonic_response(f, y0, 0.0).unwrap();
        let (mut sd, mut paa) = (0.0_f64, 0.0_f64);
        for k in 0..n {
            let t = k as f64 * dt;
            sd = sd.max(r.at(t).unwrap().x.abs());
            paa = paa.max(abs.at(t).unwrap().a.abs());
        }
        let bound = amp * big_w * big_w * dt * dt / 8.0 * dur / w;
        assert!((o.sd - sd).abs() <= bound, "dt {dt}: {} vs {sd}", o.sd);
        assert!(
            (o.paa - paa).abs() <= bound * w * w * 2.0,
            "dt {dt}: {} vs {paa}",
            o.paa
        );
        errors.push((o.sd - sd).abs() / sd);
    }
    let rate1 = (errors[0] / errors[1]).log2();
    let rate2 = (errors[1] / errors[2]).log2();
    println!(
        "harmonic record: Sd relative error {errors:?}, observed orders {rate1:.2} {rate2:.2}"
    );
    assert!((rate1 - 2.0).abs() < 0.3 && (rate2 - 2.0).abs() < 0.3);
}

/// Short periods: the oscillator follows the ground, `PSA → PGA` and `PAA → PGA`. Long
/// periods: the mass stays still, `u = −d_g`, `S_d → PGD`.
#[test]
fn short_and_long_period_limits() {
    let recs = records::<f64>();
    for (id, g) in &recs {
        let pga = g.peak_acceleration();
        let pgd = g.peak_displacement();
        // T = 1e-4 s ≪ dt = 0.01 s: quasi-static, u ≈ −a_g/ω² − 2ζ a_g'/ω³; the
        // kinks of the piecewise-linear input excite free vibration of relative size
        // ~ |Δa|/(ω dt PGA) ≈ 1e-3 that 5 % damping removes within a step.
        let short = spectral_ordinate(g, 1e-4, 0.05, PeakSearch::Samples).unwrap();
        assert!(
            (short.psa / pga - 1.0).abs() < 2e-3,
            "{id}: PSA {} PGA {pga}",
            short.psa
        );
        assert!(
            (short.paa / pga - 1.0).abs() < 2e-3,
            "{id}: PAA {} PGA {pga}",
            short.paa
        );
        // T = 1e6 s: ωt ≤ 1.3e-4 over the 20 s record; undamped, u = −d_g (1 + O((ωt)²));
        // damped, the first-order term 2ζωt (1.3e-5 at ζ = 0.05) remains.
        let long = spectral_ordinate(g, 1e6, 0.0, PeakSearch::Samples).unwrap();
        assert!(
            (long.sd / pgd - 1.0).abs() < 1e-7,
            "{id}: Sd {} PGD {pgd}",
            long.sd
        );
        let damped = spectral_ordinate(g, 1e6, 0.05, PeakSearch::Samples).unwrap();
        assert!((damped.sd / pgd - 1.0).abs() < 2.0 * 0.05 * 2.0 * PI / 1e6 * 20.0);
        println!(
            "{id}: PGA {pga:.4} m/s², PSA(1e-4 s)/PGA − 1 = {:.1e}; PGD {pgd:.4} m, Sd(1e6 s)/PGD − 1 = {:.1e}",
            short.psa / pga - 1.0,
            long.sd / pgd - 1.0
        );
    }
}

/// The refinement between samples: it never lowers a peak; at periods of a few samples it
/// raises PSA by percents (the gap between published tools), at long periods it changes
/// nothing that matters; and it converges as (dt/factor)².
#[test]
fn peak_search_refinement_effect() {
    let recs = records::<f64>();
    let g = &recs["public-noise"];
    let periods = [0.02, 0.05, 0.1, 1.0];
    let at = ResponseSpectrum::new(g, &periods, &[0.05]).unwrap();
    let mut prev: Option<Vec<f64>> = None;
    let mut diffs = Vec::new();
    for factor in [4usize, 16, 64] {
        let fine = ResponseSpectrum::with_peak_search(
            g,
            &periods,
            &[0.05],
            PeakSearch::Subdivided { factor },
        )
        .unwrap();
        let sd: Vec<f64> = fine.curve(0).map(|o| o.sd).collect();
        for (a, b) in at.curve(0).zip(fine.curve(0)) {
            assert!(b.sd >= a.sd && b.paa >= a.paa);
        }
        if let Some(p) = prev {
            diffs.push((sd[0] - p[0]).abs() / sd[0]);
        }
        prev = Some(sd);
    }
    let fine = ResponseSpectrum::with_peak_search(
        g,
        &periods,
        &[0.05],
        PeakSearch::Subdivided { factor: 64 },
    )
    .unwrap();
    for (a, b) in at.curve(0).zip(fine.curve(0)) {
        println!(
            "T = {:>5} s: PSA at samples {:.5}, between samples {:.5} (+{:.2} %)",
            a.period,
            a.psa,
            b.psa,
            100.0 * (b.psa / a.psa - 1.0)
        );
    }
    let short = (at.get(0, 0).unwrap().psa, fine.get(0, 0).unwrap().psa);
    let long = (at.get(3, 0).unwrap().psa, fine.get(3, 0).unwrap().psa);
    assert!(long.1 / long.0 - 1.0 < 1e-3);
    assert!(short.1 >= short.0);
    // 4 → 16 → 64: the change shrinks like factor⁻² (×16), allow ≥ ×4.
    assert!(diffs[1] <= diffs[0] / 4.0 + 1e-15, "{diffs:?}");
    // The history behind an ordinate peaks at the ordinate, at the reported time.
    let h = response_history(g, 0.5, 0.05, PeakSearch::Samples).unwrap();
    let o = spectral_ordinate(g, 0.5, 0.05, PeakSearch::Samples).unwrap();
    let k = (o.time_sd / h.dt).round() as usize;
    assert_eq!(h.displacement[k].abs(), o.sd);
    assert_eq!(h.displacement.len(), g.len());
}

#[test]
fn srss_and_cqc() {
    // Equal-damping CQC coefficient against the published closed form, by hand.
    let (z, r) = (0.05_f64, 0.8_f64);
    let rho = cqc_correlation(1.0, z, r, z).unwrap();
    let hand = 8.0 * z * z * (1.0 + r) * r.powf(1.5)
        / ((1.0 - r * r).powi(2) + 4.0 * z * z * r * (1.0 + r).powi(2));
    assert!((rho - hand).abs() < 1e-15);
    // Unequal damping: the general form, by hand.
    let (zi, zj) = (0.02_f64, 0.1_f64);
    let rho = cqc_correlation(1.0, zi, r, zj).unwrap();
    let hand = 8.0 * (zi * zj).sqrt() * (zi + r * zj) * r.powf(1.5)
        / ((1.0 - r * r).powi(2)
            + 4.0 * zi * zj * r * (1.0 + r * r)
            + 4.0 * (zi * zi + zj * zj) * r * r);
    assert!((rho - hand).abs() < 1e-15);
    // Three modes: CQC = √(RᵀρR) computed directly.
    let peaks = [0.1_f64, -0.04, 0.01];
    let w = [5.0_f64, 6.0, 30.0];
    let zs = [0.05_f64, 0.03, 0.05];
    let mut s = 0.0_f64;
    for i in 0..3 {
        for j in 0..3 {
            s += cqc_correlation(w[i], zs[i], w[j], zs[j]).unwrap() * peaks[i] * peaks[j];
        }
    }
    assert!((cqc(&peaks, &w, &zs).unwrap() - s.sqrt()).abs() < 1e-16);
    assert!((srss(&peaks).unwrap() - (0.0117_f64).sqrt()).abs() < 1e-16);
    // RadPerSec values (as natural_frequencies() returns them) go straight in.
    let wr: Vec<vibration::units::RadPerSec<f64>> =
        w.iter().map(|&x| vibration::units::RadPerSec(x)).collect();
    assert_eq!(
        cqc(&peaks, &wr, &zs).unwrap(),
        cqc(&peaks, &w, &zs).unwrap()
    );
}

/// A record of 600 samples, dt = 0.01 s: two sines, 0.3 g peak.
fn two_sines<T: Real>() -> GroundMotion<T> {
    let dt = 0.01;
    let a = (0..600)
        .map(|k| {
            let t = k as f64 * dt;
            T::lit(2.0 * (9.0 * t).sin() + 1.0 * (23.0 * t + 0.4).cos())
        })
        .collect();
    GroundMotion::new(T::lit(dt), a).unwrap()
}

fn record_is_a_forcing<T: Real>() {
    let g = two_sines::<T>();
    let a = g.samples();
    let dt = g.dt();
    // Linear between the samples, the samples at the samples, 0 outside the record.
    for k in [0, 1, 17, 300, 598] {
        let tk = dt * T::lit(k as f64);
        assert_eq!(g.force(tk), a[k]);
        for theta in [0.25, 0.5, 0.9] {
            let th = T::lit(theta);
            let want = a[k] + (a[k + 1] - a[k]) * th;
            let got = g.force(tk + dt * th);
            // The time t_k + θ·dt rounds (one ulp of t), and w = (t − t_k)/dt with it.
            let tol =
                T::lit(8.0) * T::epsilon() * (a[k].abs() + a[k + 1].abs()) * T::lit(k as f64 + 1.0);
            assert!(
                (got - want).abs() <= tol,
                "k {k} θ {theta}: {got:?} vs {want:?}"
            );
        }
        assert_eq!(g.next_discontinuity(tk), Some(dt * T::lit((k + 1) as f64)));
    }
    assert_eq!(g.force(g.duration()), a[599]);
    assert_eq!(g.force(g.duration() * T::lit(1.01)), T::zero());
    assert_eq!(g.force(-dt), T::zero());
    assert_eq!(g.next_discontinuity(g.duration()), None);
    // The table it is kept as, and back.
    let table = Sampled::uniform(T::zero(), dt, a.to_vec()).unwrap();
    assert_eq!(g.as_sampled(), &table);
    assert_eq!(Sampled::from(g.clone()), table);
    assert_eq!(g.times(), table.times());
}

#[test]
fn ground_motion_is_a_forcing() {
    record_is_a_forcing::<f64>();
    record_is_a_forcing::<f32>();
}

#[test]
fn one_record_drives_the_spectrum_and_the_integrators() {
    let g = two_sines::<f64>();
    let dt = g.dt();
    // One oscillator: the spectrum's exact history against exact state-transition
    // stepping of u'' + 2ζω u' + ω² u = −a_g (m = 1) under the same record.
    let (period, zeta) = (0.7, 0.05);
    let w = 2.0 * PI / period;
    let s = MassSpringDamper::new(1.0, 2.0 * zeta * w, w * w).unwrap();
    let load = Influence::ground_acceleration(&s, &[1.0], &g).unwrap();
    let run = Simulation::new(&s, &load)
        .span(0.0, g.duration())
        .unwrap()
        .run(
            &StateTransition::first_order_hold().with_step(dt),
            Output::steps(),
        )
        .unwrap();
    let h = response_history(&g, period, zeta, PeakSearch::Samples).unwrap();
    let peak = h.displacement.iter().fold(0.0_f64, |m, u| m.max(u.abs()));
    assert_eq!(run.displacements().len(), g.len());
    let err = run
        .displacements()
        .iter()
        .zip(&h.displacement)
        .fold(0.0_f64, |m, (x, u)| m.max((x - u).abs()));
    eprintln!("SDOF exact vs Nigam-Jennings: {:e} of the peak", err / peak);
    assert!(err <= 1e-12 * peak, "{err:e} vs peak {peak:e}");
    // RK4 at dt/10 stops on every sample (the declared kinks); the bound is its own
    // truncation error at ωh ≈ 0.09, fourth order on each linear piece, not rounding.
    let rk = Simulation::new(&s, &load)
        .span(0.0, g.duration())
        .unwrap()
        .run(&RungeKutta4.with_step(dt / 10.0), Output::steps())
        .unwrap();
    let last = rk.last().unwrap().x;
    let rel = (last - h.displacement[599]).abs() / peak;
    eprintln!("SDOF RK4 dt/10 vs Nigam-Jennings at the end: {rel:e} of the peak");
    assert!(rel < 1e-8, "{rel:e}");

    // A three-storey building, classically damped: the integrators' exact stepping of
    // −M ι a_g(t) against the modal history with every mode stepped exactly.
    let b = ShearBuilding::uniform(3, 1e5_f64, 1e8, BuildingDamping::Ratio(0.05)).unwrap();
    let iota = b.influence().as_slice().to_vec();
    let load = Influence::ground_acceleration(&b, &iota, &g).unwrap();
    let run = Simulation::new(&b, &load)
        .initial(
            vibration::nalgebra::DVector::zeros(3),
            vibration::nalgebra::DVector::zeros(3),
        )
        .span(0.0, g.duration())
        .unwrap()
        .run(
            &StateTransition::first_order_hold().with_step(dt),
            Output::steps(),
        )
        .unwrap();
    let modal = ModalModel::new(&b).unwrap();
    let u = modal_ground_motion_history(&modal, &iota, &g, 3).unwrap();
    let peak = u.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    let mut err = 0.0_f64;
    for (k, x) in run.displacements().iter().enumerate() {
        for i in 0..3 {
            err = err.max((x[i] - u[(i, k)]).abs());
        }
    }
    eprintln!(
        "MDOF exact vs modal Nigam-Jennings: {:e} of the peak",
        err / peak
    );
    assert!(err <= 1e-12 * peak, "{err:e} vs peak {peak:e}");
}

#[test]
fn record_and_its_table_are_the_same_input() {
    // Declared knots, kinks and jumps included: a method that restarts its state at a
    // jump (HHT-α) follows the record and its table step for step.
    let g = two_sines::<f64>();
    let s = MassSpringDamper::new(1.0, 0.4, 80.0).unwrap();
    let hht = HhtAlpha::new(-0.1).unwrap();
    let record = Influence::ground_acceleration(&s, &[1.0], &g).unwrap();
    let table = Influence::ground_acceleration(&s, &[1.0], g.as_sampled()).unwrap();
    let by_record = Simulation::new(&s, &record)
        .span(0.0, g.duration())
        .unwrap()
        .run(&hht.with_step(0.003), Output::steps())
        .unwrap();
    let by_table = Simulation::new(&s, &table)
        .span(0.0, g.duration())
        .unwrap()
        .run(&hht.with_step(0.003), Output::steps())
        .unwrap();
    assert_eq!(by_record.displacements(), by_table.displacements());
    assert_eq!(by_record.velocities(), by_table.velocities());
    for t in g.times() {
        let after = t - 0.001;
        assert_eq!(
            g.next_discontinuity(after),
            g.as_sampled().next_discontinuity(after)
        );
    }
}
