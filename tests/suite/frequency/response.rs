//! The frequency module against the independent 50-digit reference data (every row of
//! `receptance`, `rlc`, `base_excitation` and `quarter_car`, through the module's own
//! public functions), against the model-specific closed forms (generic vs specific), and
//! against the 100-mass chain's modal closed form.
//!
//! f64 is checked at each row's `tol_strict` (absolute, per the data's README: the `H`
//! key applies to re, im and abs). Receptance is also checked **componentwise**: the real
//! and the imaginary part each against `8u·(S + |part|)`, where `S = Σ_p |p ∂part/∂p|`
//! over the inputs `p = m, c, k, ω` is the part's own first-order sensitivity to input
//! rounding (computed here from `∂H/∂p = −H² ∂D/∂p`, `D = k − mω² + icω`). That bound
//! is what an algorithm with a componentwise-accurate `D` and a relative-accurate
//! division can meet: the kernel forms `k − mω²` nearly exactly and Smith's division
//! gives `Re H = D_re/|D|²`, `Im H = −D_im/|D|²` to a few ulps each.
//!
//! f32 is checked with the same error model at f32 precision: `64·u₃₂·(1 + cond)·scale`,
//! where `cond` is the row's own condition number (the max over its outputs of
//! `S_y/scale_y`) and `scale` the row's magnitude for that output (`|H|`, `|Z|`, …); the
//! factor 64 covers the few roundings of the evaluation and the `(1 + ...)` the input
//! rounding the row's `cond` measures. Each test prints its worst error / tolerance.

use crate::common::reference::{lit, num};
use serde_json::Value;
use std::f64::consts::PI;
use vibration::forcing::{FourierSeries, Harmonic};
use vibration::frequency::{
    FrequencyGrid, FrequencyResponse, Frf, PeriodicResponse, Polar, SteadyState,
};
use vibration::nalgebra::DMatrix;
use vibration::num_complex::Complex;
use vibration::{
    ChainLink, ClosedForm, MassSpringDamper, MdofSystem, QuarterCar, QuarterCarParameters, Real,
    ScalarSystem, SecondOrderSystem, SeriesRlc, VibrationError,
};

/// Every row of a 300-row reference file (the count checked: no row skipped).
fn rows(file: &str) -> Vec<Value> {
    let rows = crate::common::reference::rows(file);
    assert_eq!(rows.len(), 300, "{file}: every row is checked");
    rows
}

const U64: f64 = f64::EPSILON / 2.0;
const U32: f64 = f32::EPSILON as f64 / 2.0;

/// Collects checks and reports the worst error as a fraction of its tolerance.
struct Gate {
    name: String,
    checked: usize,
    worst: (f64, String),
    failures: Vec<String>,
}

impl Gate {
    fn new(name: impl Into<String>) -> Self {
        Self {
            name: name.into(),
            checked: 0,
            worst: (0.0, String::new()),
            failures: Vec::new(),
        }
    }

    fn check(&mut self, row: &Value, what: &str, lib: f64, reference: f64, tol: f64, phase: bool) {
        let mut err = (lib - reference).abs();
        if phase {
            let d = (lib - reference).rem_euclid(2.0 * PI);
            err = d.min(2.0 * PI - d);
        }
        self.checked += 1;
        let ratio = err / tol;
        let id = row["id"].as_str().unwrap_or("?");
        if ratio.is_nan() || ratio > 1.0 {
            self.failures.push(format!(
                "{id} [{}] {what}: lib {lib:e} ref {reference:e} err {err:e} tol {tol:e}",
                row["tag"].as_str().unwrap_or("")
            ));
        }
        if ratio > self.worst.0 || ratio.is_nan() {
            self.worst = (ratio, format!("{id} {what}"));
        }
    }

    fn fail(&mut self, row: &Value, what: String) {
        self.failures.push(format!("{}: {what}", row["id"]));
    }

    fn finish(self) {
        println!(
            "{}: {} values, worst err/tol {:.3e} ({})",
            self.name, self.checked, self.worst.0, self.worst.1
        );
        assert!(
            self.failures.is_empty(),
            "{}: {} failures:\n{}",
            self.name,
            self.failures.len(),
            self.failures.join("\n")
        );
    }
}

#[derive(Clone, Copy, PartialEq, Debug)]
enum Precision {
    F64,
    F32,
}

fn precision<T: Real>() -> Precision {
    if T::epsilon().to_f64() == f64::EPSILON {
        Precision::F64
    } else {
        Precision::F32
    }
}

/// The gate for output `key` (tolerance key `tol_key`) of magnitude `scale`.
fn tol<T: Real>(row: &Value, tol_key: &str, scale: f64) -> f64 {
    match precision::<T>() {
        Precision::F64 => row["tol_strict"][tol_key].as_f64().expect("tol_strict"),
        Precision::F32 => {
            let cond = row["cond"].as_f64().unwrap_or(1.0);
            64.0 * U32 * (1.0 + cond) * scale + f32::MIN_POSITIVE as f64
        }
    }
}

fn receptance<T: Real>() {
    let mut g = Gate::new(format!("receptance {:?}", precision::<T>()));
    let mut gc = Gate::new(format!("receptance componentwise {:?}", precision::<T>()));
    for row in rows("receptance.jsonl") {
        let s = MassSpringDamper::<T>::new(lit(&row, "m"), lit(&row, "c"), lit(&row, "k"))
            .expect("valid row");
        let h = match FrequencyResponse::new(&s)
            .expect("valid")
            .receptance(lit::<T>(&row, "omega"))
        {
            Ok(h) => h,
            Err(e) => {
                g.fail(&row, format!("error {e}"));
                continue;
            }
        };
        let habs = num(&row, "H_abs");
        let (re, im) = (h.re.to_f64(), h.im.to_f64());
        g.check(
            &row,
            "H_re",
            re,
            num(&row, "H_re"),
            tol::<T>(&row, "H", habs),
            false,
        );
        g.check(
            &row,
            "H_im",
            im,
            num(&row, "H_im"),
            tol::<T>(&row, "H", habs),
            false,
        );
        let abs = h.magnitude().to_f64();
        g.check(&row, "H_abs", abs, habs, tol::<T>(&row, "H", habs), false);
        let arg = h.phase().to_f64();
        g.check(
            &row,
            "H_arg",
            arg,
            num(&row, "H_arg"),
            tol::<T>(&row, "H_arg", 1.0),
            true,
        );
        if precision::<T>() == Precision::F64 {
            // Componentwise: each part against its own sensitivity.
            let (m, c, k, w) = (
                num(&row, "m"),
                num(&row, "c"),
                num(&row, "k"),
                num(&row, "omega"),
            );
            let hh = Complex::new(num(&row, "H_re"), num(&row, "H_im"));
            let h2 = hh * hh;
            let dd = [
                (m, Complex::new(-w * w, 0.0)),
                (c, Complex::new(0.0, w)),
                (k, Complex::new(1.0, 0.0)),
                (w, Complex::new(-2.0 * m * w, c)),
            ];
            let (mut s_re, mut s_im) = (0.0, 0.0);
            for (p, d) in dd {
                let dh = -h2 * d;
                s_re += (p * dh.re).abs();
                s_im += (p * dh.im).abs();
            }
            let ref_re = num(&row, "H_re");
            let ref_im = num(&row, "H_im");
            gc.check(
                &row,
                "Re H",
                re,
                ref_re,
                8.0 * U64 * (s_re + ref_re.abs()) + f64::MIN_POSITIVE,
                false,
            );
            gc.check(
                &row,
                "Im H",
                im,
                ref_im,
                8.0 * U64 * (s_im + ref_im.abs()) + f64::MIN_POSITIVE,
                false,
            );
        }
    }
    g.finish();
    if precision::<T>() == Precision::F64 {
        gc.finish();
    }
}

#[test]
fn receptance_rows_f64() {
    receptance::<f64>();
}

#[test]
fn receptance_rows_f32() {
    receptance::<f32>();
}

/// Series RLC rows in circuit terms: impedance, current, resonance, Q, half-power band,
/// all through the frequency module (`FrequencyResponse` of the circuit and the
/// circuit transfer functions).
fn rlc<T: Real>() {
    let mut g = Gate::new(format!("rlc {:?}", precision::<T>()));
    for row in rows("rlc.jsonl") {
        let circuit =
            SeriesRlc::<T>::new(lit(&row, "R"), lit(&row, "L"), lit(&row, "C")).expect("valid row");
        let fr = FrequencyResponse::new(&circuit).expect("valid");
        let w: T = lit(&row, "omega");
        let z = fr.impedance(w).expect("ω > 0");
        let zabs = num(&row, "Z_abs");
        g.check(
            &row,
            "Z_re",
            z.re.to_f64(),
            num(&row, "Z_re"),
            tol::<T>(&row, "Z", zabs),
            false,
        );
        g.check(
            &row,
            "Z_im",
            z.im.to_f64(),
            num(&row, "Z_im"),
            tol::<T>(&row, "Z", zabs),
            false,
        );
        g.check(
            &row,
            "Z_abs",
            z.magnitude().to_f64(),
            zabs,
            tol::<T>(&row, "Z", zabs),
            false,
        );
        g.check(
            &row,
            "Z_arg",
            z.phase().to_f64(),
            num(&row, "Z_arg"),
            tol::<T>(&row, "Z_arg", 1.0),
            true,
        );
        let i = circuit.current_per_volt(w).expect("valid") * lit::<T>(&row, "V0");
        let iamp = num(&row, "I_amp");
        g.check(
            &row,
            "I_re",
            i.re.to_f64(),
            num(&row, "I_re"),
            tol::<T>(&row, "I", iamp),
            false,
        );
        g.check(
            &row,
            "I_im",
            i.im.to_f64(),
            num(&row, "I_im"),
            tol::<T>(&row, "I", iamp),
            false,
        );
        g.check(
            &row,
            "I_amp",
            i.magnitude().to_f64(),
            iamp,
            tol::<T>(&row, "I", iamp),
            false,
        );
        g.check(
            &row,
            "I_phase",
            i.phase().to_f64(),
            num(&row, "I_phase"),
            tol::<T>(&row, "I_phase", 1.0),
            true,
        );
        let wr = num(&row, "omega_res");
        g.check(
            &row,
            "omega_res",
            fr.velocity_resonance().value().to_f64(),
            wr,
            tol::<T>(&row, "omega_res", wr),
            false,
        );
        let q = num(&row, "Q");
        g.check(
            &row,
            "Q",
            circuit.quality_factor().to_f64(),
            q,
            tol::<T>(&row, "Q", q),
            false,
        );
        let hp = fr.velocity_half_power().expect("R > 0");
        let (lo, hi) = (num(&row, "omega_lo"), num(&row, "omega_hi"));
        g.check(
            &row,
            "omega_lo",
            hp.lower.unwrap().value().to_f64(),
            lo,
            tol::<T>(&row, "omega_lo", lo),
            false,
        );
        g.check(
            &row,
            "omega_hi",
            hp.upper.unwrap().value().to_f64(),
            hi,
            tol::<T>(&row, "omega_hi", hi),
            false,
        );
        let bw = num(&row, "bandwidth");
        g.check(
            &row,
            "bandwidth",
            fr.bandwidth_estimate().value().to_f64(),
            bw,
            tol::<T>(&row, "bandwidth", bw),
            false,
        );
    }
    g.finish();
}

#[test]
fn rlc_rows_f64() {
    rlc::<f64>();
}

#[test]
fn rlc_rows_f32() {
    rlc::<f32>();
}

fn base_excitation<T: Real>() {
    let mut g = Gate::new(format!("base_excitation {:?}", precision::<T>()));
    for row in rows("base_excitation.jsonl") {
        let s = MassSpringDamper::<T>::new(lit(&row, "m"), lit(&row, "c"), lit(&row, "k"))
            .expect("valid row");
        let fr = FrequencyResponse::new(&s).expect("valid");
        let w: T = lit(&row, "omega");
        let t = match fr.transmissibility(w) {
            Ok(t) => t,
            Err(e) => {
                g.fail(&row, format!("error {e}"));
                continue;
            }
        };
        let tabs = num(&row, "T_abs");
        g.check(
            &row,
            "T_re",
            t.re.to_f64(),
            num(&row, "T_re"),
            tol::<T>(&row, "T", tabs),
            false,
        );
        g.check(
            &row,
            "T_im",
            t.im.to_f64(),
            num(&row, "T_im"),
            tol::<T>(&row, "T", tabs),
            false,
        );
        g.check(
            &row,
            "T_abs",
            t.magnitude().to_f64(),
            tabs,
            tol::<T>(&row, "T", tabs),
            false,
        );
        g.check(
            &row,
            "T_arg",
            t.phase().to_f64(),
            num(&row, "T_arg"),
            tol::<T>(&row, "T_arg", 1.0),
            true,
        );
        // |X − Y|/|Y| = |T − 1| = |mω²H|: the unbalance ratio, formed without the
        // cancellation of T − 1.
        let rel = num(&row, "rel_abs");
        let r = fr.unbalance_ratio(w).expect("valid").magnitude().to_f64();
        g.check(&row, "rel_abs", r, rel, tol::<T>(&row, "rel", rel), false);
    }
    g.finish();
}

#[test]
fn base_excitation_rows_f64() {
    base_excitation::<f64>();
}

#[test]
fn base_excitation_rows_f32() {
    base_excitation::<f32>();
}

fn car<T: Real>(row: &Value) -> QuarterCar<T> {
    QuarterCar::new(QuarterCarParameters {
        sprung_mass: lit(row, "ms"),
        unsprung_mass: lit(row, "mu"),
        suspension_stiffness: lit(row, "ks"),
        suspension_damping: lit(row, "cs"),
        tyre_stiffness: lit(row, "kt"),
        tyre_damping: T::zero(),
    })
    .expect("valid row")
}

/// The fields of `frequency::RoadResponse` (which is `#[non_exhaustive]`), as the generic path forms them.
struct GenericRoad<T> {
    body: Complex<T>,
    wheel: Complex<T>,
    suspension_travel: Complex<T>,
    tyre_deflection: Complex<T>,
}

/// The quarter car's road response through the generic path: `[Z_s, Z_u] = H(ω)·road_load(ω)`
/// with the car's own matrices, then the travel `Z_s − Z_u` and tyre deflection `Z_u − 1`
/// as differences (the closed form `QuarterCar::road_response` is its oracle).
fn road_response<T: Real>(car: &QuarterCar<T>, w: T) -> vibration::Result<GenericRoad<T>> {
    let z = Frf::new(car)?.response(&car.road_load(w)?, w)?;
    let one = Complex::new(T::one(), T::zero());
    Ok(GenericRoad {
        body: z[0],
        wheel: z[1],
        suspension_travel: z[0] - z[1],
        tyre_deflection: z[1] - one,
    })
}

/// The quarter car through the generic path (`Frf` of the car's matrices with its road
/// load). Body and wheel meet `tol_strict`. Travel and tyre deflection are differences
/// of the two here (the closed form `QuarterCar::road_response` forms them directly), so
/// they inherit the absolute errors of both terms: the gates of `Zs` and `Zu` plus one
/// rounding of `|Zs| + |Zu| + 1` are added to theirs, stated here rather than hidden.
fn quarter_car<T: Real>() {
    let mut g = Gate::new(format!("quarter_car (generic path) {:?}", precision::<T>()));
    let u = match precision::<T>() {
        Precision::F64 => U64,
        Precision::F32 => U32,
    };
    for row in rows("quarter_car.jsonl") {
        let r = match road_response(&car::<T>(&row), lit::<T>(&row, "omega")) {
            Ok(r) => r,
            Err(e) => {
                g.fail(&row, format!("error {e}"));
                continue;
            }
        };
        for (q, name, key) in [(r.body, "Zs", "Zs"), (r.wheel, "Zu", "Zu")] {
            let abs = num(&row, &format!("{name}_abs"));
            g.check(
                &row,
                &format!("{name}_re"),
                q.re.to_f64(),
                num(&row, &format!("{name}_re")),
                tol::<T>(&row, key, abs),
                false,
            );
            g.check(
                &row,
                &format!("{name}_im"),
                q.im.to_f64(),
                num(&row, &format!("{name}_im")),
                tol::<T>(&row, key, abs),
                false,
            );
            g.check(
                &row,
                &format!("{name}_abs"),
                q.magnitude().to_f64(),
                abs,
                tol::<T>(&row, key, abs),
                false,
            );
        }
        // A difference inherits the absolute errors of both terms (and one rounding).
        let extra = tol::<T>(&row, "Zs", num(&row, "Zs_abs"))
            + tol::<T>(&row, "Zu", num(&row, "Zu_abs"))
            + u * (num(&row, "Zs_abs") + num(&row, "Zu_abs") + 1.0);
        let defl = num(&row, "defl_abs");
        g.check(
            &row,
            "defl_abs",
            r.suspension_travel.magnitude().to_f64(),
            defl,
            tol::<T>(&row, "defl", defl) + extra,
            false,
        );
        let tyre = num(&row, "tyre_abs");
        g.check(
            &row,
            "tyre_abs",
            r.tyre_deflection.magnitude().to_f64(),
            tyre,
            tol::<T>(&row, "tyre", tyre) + extra,
            false,
        );
    }
    g.finish();
}

#[test]
fn quarter_car_rows_generic_f64() {
    quarter_car::<f64>();
}

#[test]
fn quarter_car_rows_generic_f32() {
    quarter_car::<f32>();
}

/// Generic vs specific: a 1-DOF `MdofSystem` built from a mass-spring-damper's (m, c, k)
/// has the SDOF receptance; the quarter car's generic FRF equals its closed form.
#[test]
fn generic_frf_equals_specific_forms() {
    let mut worst = 0.0_f64;
    for (m, c, k) in [
        (1.0, 0.1, 4.0),
        (3.5, 0.0, 2.0),
        (0.01, 5.0, 1e4),
        (2.0, 40.0, 3.0),
    ] {
        let s = MassSpringDamper::new(m, c, k).unwrap();
        let mdof = MdofSystem::new(
            DMatrix::from_element(1, 1, m),
            DMatrix::from_element(1, 1, c),
            DMatrix::from_element(1, 1, k),
        )
        .unwrap();
        let (fr, frf) = (
            FrequencyResponse::new(&s).unwrap(),
            Frf::new(&mdof).unwrap(),
        );
        for w in [0.0, 0.3, 1.0, 1.9, 2.1, 7.0, 1e3] {
            if c == 0.0 && m * w * w == k {
                continue;
            }
            let (a, b) = (fr.receptance(w).unwrap(), frf.entry(0, 0, w).unwrap());
            let rel = (a - b).norm() / a.norm();
            // The MDOF path forms k − mω² with plain products, the SDOF kernel with one
            // fused multiply-add: they differ by a rounding of mω², amplified by
            // (k + mω²)/|k − mω² + icω| next to resonance.
            let d = Complex::new(k - m * w * w, c * w).norm();
            let cond = 1.0 + (k + m * w * w) / d;
            worst = worst.max(rel / cond);
            assert!(
                rel <= 2.0 * f64::EPSILON * cond,
                "(m, c, k) = {:?}, ω = {w}: {a} vs {b}",
                (m, c, k)
            );
        }
    }
    let car = QuarterCar::new(QuarterCarParameters {
        sprung_mass: 320.0,
        unsprung_mass: 45.0,
        suspension_stiffness: 22e3,
        suspension_damping: 1.8e3,
        tyre_stiffness: 190e3,
        tyre_damping: 80.0,
    })
    .unwrap();
    let mut worst_car = 0.0_f64;
    for i in 0..200 {
        let w = 0.1 * 1.05_f64.powi(i);
        let (a, b) = (
            road_response(&car, w).unwrap(),
            car.road_response(w).unwrap(),
        );
        for (x, y) in [(a.body, b.body), (a.wheel, b.wheel)] {
            let rel = (x - y).norm() / y.norm();
            worst_car = worst_car.max(rel);
            assert!(rel < 1e-14, "ω = {w}: {x} vs {y}");
        }
        let size = b.body.norm() + b.wheel.norm() + 1.0;
        assert!((a.suspension_travel - b.suspension_travel).norm() < 1e-14 * size);
        assert!((a.tyre_deflection - b.tyre_deflection).norm() < 1e-14 * size);
    }
    println!("1-DOF MDOF vs SDOF receptance: worst relative difference / conditioning {worst:.2e}");
    println!("quarter car generic vs closed form: worst relative difference {worst_car:.2e}");
}

/// The 100-mass fixed–free chain (unit masses, springs 1000, C = 0.01 K): its tip FRF
/// has the modal closed form `H_nn = Σ_j φ_j(n)²/(λ_j − ω² + i ω 0.01 λ_j)` with
/// `φ_j(i) ∝ sin(i θ_j)`, `θ_j = (2j − 1)π/201`, `λ_j = 4k sin²(θ_j/2)`, normalised to
/// `Σ_i φ_j(i)² = 1`. Both the banded and the dense solve meet it to 1e-10 relative over
/// [0.1, 100] rad/s (the closed form itself sums 100 terms of both signs, rounding at a
/// few 1e-14 of the largest term, which bounds what can be asked).
#[test]
fn chain_of_100_tip_frf_matches_modal_closed_form() {
    let n = 100;
    let k = 1000.0;
    let link = ChainLink {
        mass: 1.0,
        stiffness: k,
        damping: 0.0,
    };
    let sys = MdofSystem::chain(&vec![link; n])
        .unwrap()
        .with_rayleigh_damping(0.0, 0.01)
        .unwrap();
    let frf = Frf::new(&sys).unwrap();
    assert!(frf.is_tridiagonal());
    let modes: Vec<(f64, f64)> = (1..=n)
        .map(|j| {
            let theta = (2 * j - 1) as f64 * PI / (2 * n + 1) as f64;
            let lambda = 4.0 * k * (theta / 2.0).sin().powi(2);
            let norm: f64 = (1..=n).map(|i| (i as f64 * theta).sin().powi(2)).sum();
            let tip = (n as f64 * theta).sin();
            (lambda, tip * tip / norm)
        })
        .collect();
    let grid = FrequencyGrid::logarithmic(0.1, 100.0, 200).unwrap();
    let (mut worst_banded, mut worst_dense, mut worst_mutual) = (0.0_f64, 0.0_f64, 0.0_f64);
    // The banded path against the closed form at all 200 frequencies; the dense LU, the
    // independent baseline at O(n³) a frequency, at every 8th of them (25, across the
    // whole band).
    for (i, &w) in grid.omega().iter().enumerate() {
        let exact: Complex<f64> = modes
            .iter()
            .map(|&(l, phi2)| Complex::new(phi2, 0.0) / Complex::new(l - w * w, w * 0.01 * l))
            .sum();
        let banded = frf.entry(n - 1, n - 1, w).unwrap();
        let rb = (banded - exact).norm() / exact.norm();
        worst_banded = worst_banded.max(rb);
        assert!(rb < 1e-10, "ω = {w}: banded {banded} vs {exact}");
        if i % 8 != 0 {
            continue;
        }
        let dense = dense_tip(&sys, w);
        let rd = (dense - exact).norm() / exact.norm();
        worst_dense = worst_dense.max(rd);
        assert!(rd < 1e-10, "ω = {w}: dense {dense} vs {exact}");
        // Banded and dense agree to 1e-12 relative where Z is well conditioned; next to
        // a lightly damped mode both are backward stable and differ by up to u·κ(Z),
        // κ(Z) = max|μ_j|/min|μ_j| with μ_j = λ_j − ω² + iω·0.01λ_j the eigenvalues of
        // the normal matrix Z (M = I).
        let mu = |l: f64| Complex::new(l - w * w, w * 0.01 * l).norm();
        let kappa = modes.iter().map(|&(l, _)| mu(l)).fold(0.0, f64::max)
            / modes.iter().map(|&(l, _)| mu(l)).fold(f64::MAX, f64::min);
        let gate = (1e-12_f64).max(4.0 * f64::EPSILON * kappa) * exact.norm();
        worst_mutual = worst_mutual.max((banded - dense).norm() / gate);
        assert!(
            (banded - dense).norm() <= gate,
            "ω = {w}: banded {banded} dense {dense} exact {exact}, κ = {kappa:e}"
        );
    }
    println!(
        "100-mass chain tip FRF vs modal closed form: banded {worst_banded:.2e}, dense {worst_dense:.2e}; banded vs dense / gate {worst_mutual:.2e}"
    );
}

/// The tip entry through a dense LU (nalgebra), as the independent baseline.
fn dense_tip(sys: &MdofSystem<f64>, w: f64) -> Complex<f64> {
    let n = sys.dof();
    let z = DMatrix::from_fn(n, n, |i, j| {
        Complex::new(
            sys.stiffness()[(i, j)] - w * w * sys.mass()[(i, j)],
            w * sys.damping()[(i, j)],
        )
    });
    let mut b = vibration::nalgebra::DVector::from_element(n, Complex::new(0.0, 0.0));
    b[n - 1] = Complex::new(1.0, 0.0);
    z.lu().solve(&b).unwrap()[n - 1]
}

/// The steady state from the frequency module equals the closed-form steady state of
/// `HarmonicResponse` at any t, and (for damped systems) the total response long after
/// the transient has died.
#[test]
fn steady_state_matches_closed_form() {
    for (m, c, k, f0, w, phi) in [
        (1.0, 0.2, 4.0, 1.0, 2.0, 0.0),
        (2.0, 0.0, 3.0, -2.0, 0.5, 0.7),
        (0.5, 3.0, 8.0, 1.5, 9.0, -1.2),
    ] {
        let s = MassSpringDamper::<f64>::new(m, c, k).unwrap();
        let force = Harmonic::new(f0, w, phi).unwrap();
        let ss = SteadyState::new(&s, &force).unwrap();
        let r = s.harmonic_response(force, 0.0, 0.0).unwrap();
        assert!(
            (ss.amplitude() - r.steady_amplitude().unwrap()).abs()
                <= 4.0 * f64::EPSILON * ss.amplitude()
        );
        for t in [-3.0, 0.0, 0.37, 12.0, 1e3] {
            let (a, b) = (ss.at(t), r.steady_state(t).unwrap());
            let scale = ss.amplitude();
            assert!(
                (a.x - b.x).abs() <= 1e-13 * scale * (1.0 + (w * t).abs()),
                "t = {t}"
            );
            assert!(
                (a.v - b.v).abs() <= 1e-13 * scale * w * (1.0 + (w * t).abs()),
                "t = {t}"
            );
            // A cos ωt + B sin ωt.
            let ab = ss.a() * (w * t).cos() + ss.b() * (w * t).sin();
            assert!((ab - a.x).abs() <= 1e-14 * scale * (1.0 + (w * t).abs()));
        }
    }
}

/// A periodic input's steady state is the sum of its harmonics' steady states, and the
/// total closed-form response to the same harmonics converges to it.
#[test]
fn periodic_steady_state_is_sum_of_harmonic_pieces() {
    let s = MassSpringDamper::new(1.0, 0.4, 9.0).unwrap();
    let sq = FourierSeries::square_wave(2.0, 1.3, 15).unwrap();
    let p = PeriodicResponse::new(&s, &sq).unwrap();
    let t = 80.0; // 12 time constants 1/σ = 5 s: e^{−16} ≈ 1e-7 of the transient is left
    let mut total = 0.0;
    for (i, f) in sq.harmonics().iter().enumerate() {
        if f.norm() == 0.0 {
            continue;
        }
        let h = Harmonic::new(f.norm(), (i + 1) as f64 * 1.3, f.arg()).unwrap();
        total += s.harmonic_response(h, 0.0, 0.0).unwrap().at(t).unwrap().x;
    }
    let x = p.at(t).x;
    assert!(
        (x - total).abs() < 1e-6 * x.abs().max(0.1),
        "{x} vs {total}"
    );
    // And exactly against the sum of steady states.
    let mut steady = 0.0;
    for (i, f) in sq.harmonics().iter().enumerate() {
        if f.norm() == 0.0 {
            continue;
        }
        let h = Harmonic::new(f.norm(), (i + 1) as f64 * 1.3, f.arg()).unwrap();
        steady += SteadyState::new(&s, &h).unwrap().at(t).x;
    }
    assert!((x - steady).abs() < 1e-13, "{x} vs {steady}");
}

#[test]
fn bad_input_is_a_typed_error() {
    let s = MassSpringDamper::new(1.0, 0.0, 4.0).unwrap();
    let fr = FrequencyResponse::new(&s).unwrap();
    assert!(matches!(
        fr.receptance(-1.0),
        Err(VibrationError::Negative { .. })
    ));
    assert!(matches!(
        fr.receptance(f64::NAN),
        Err(VibrationError::NonFinite { .. })
    ));
    assert!(matches!(
        fr.receptance(f64::INFINITY),
        Err(VibrationError::NonFinite { .. })
    ));
    assert!(matches!(
        fr.receptance(2.0),
        Err(VibrationError::UndampedResonance { .. })
    ));
    assert!(matches!(
        fr.impedance(0.0),
        Err(VibrationError::NonPositive { .. })
    ));
    let free = FrequencyResponse::new(&MassSpringDamper::new(1.0, 0.5, 0.0).unwrap()).unwrap();
    assert!(matches!(
        free.receptance(0.0),
        Err(VibrationError::Unbounded { .. })
    ));
    // A free mass on a damper under a constant force moves at constant speed F/c.
    assert_eq!(free.mobility(0.0).unwrap(), Complex::new(2.0, 0.0));
    assert!(matches!(
        FrequencyGrid::<f64>::linear(0.0, 1.0, 0),
        Err(VibrationError::Empty { .. })
    ));
    assert!(matches!(
        FrequencyGrid::<f64>::linear(1.0, 1.0, 5),
        Err(VibrationError::InvalidRange { .. })
    ));
    assert!(matches!(
        FrequencyGrid::<f64>::linear(2.0, 1.0, 5),
        Err(VibrationError::InvalidRange { .. })
    ));
    assert!(matches!(
        FrequencyGrid::<f64>::logarithmic(-1.0, 1.0, 5),
        Err(VibrationError::NonPositive { .. })
    ));
    assert!(matches!(
        FrequencyGrid::<f64>::linear(f64::NAN, 1.0, 5),
        Err(VibrationError::NonFinite { .. })
    ));
    assert_eq!(
        FrequencyGrid::<f64>::linear(1.0, 1.0, 1).unwrap().omega(),
        &[1.0]
    );
    // Undamped MDOF exactly at a natural frequency: singular K − ω²M.
    let sys = MdofSystem::chain(&[ChainLink {
        mass: 1.0,
        stiffness: 4.0,
        damping: 0.0,
    }])
    .unwrap();
    assert!(matches!(
        Frf::new(&sys).unwrap().column(0, 2.0),
        Err(VibrationError::UndampedResonance { .. })
    ));
    let frf = Frf::new(&sys).unwrap();
    assert!(matches!(
        frf.column(1, 1.0),
        Err(VibrationError::IndexOutOfRange { .. })
    ));
    assert!(matches!(
        frf.entry(3, 0, 1.0),
        Err(VibrationError::IndexOutOfRange { .. })
    ));
    assert!(matches!(
        frf.response(&[], 1.0),
        Err(VibrationError::LengthMismatch { .. })
    ));
    let (mut a, mut b) = ([0.0; 2], [0.0; 3]);
    assert!(matches!(
        fr.magnitude_phase_into(&[1.0, 3.0], &mut a, &mut b),
        Err(VibrationError::LengthMismatch { .. })
    ));
    assert!(FourierSeries::from_samples(&[1.0, 2.0, 3.0], 1.0, 2).is_err());
    assert!(FourierSeries::<f64>::from_samples(&[], 1.0, 0).is_err());
    assert!(FourierSeries::square_wave(1.0, 0.0, 3).is_err());
}

/// The banded solve against an independent dense LU of `Z(ω)` on a banded system, and the
/// dense path (taken for a full matrix) checked by `Z H = I`; both give a symmetric `H`.
#[test]
fn dense_and_banded_paths_agree() {
    let m = DMatrix::from_row_slice(3, 3, &[2.0, 0.1, 0.0, 0.1, 1.0, 0.2, 0.0, 0.2, 1.5]);
    let k = DMatrix::from_row_slice(3, 3, &[3.0, -1.0, 0.0, -1.0, 2.0, -1.0, 0.0, -1.0, 1.0]);
    let c = &k * 0.02;
    let banded = Frf::new(&MdofSystem::new(m.clone(), c.clone(), k.clone()).unwrap()).unwrap();
    assert!(banded.is_tridiagonal());
    let mut m_full = m.clone();
    m_full[(0, 2)] = 0.01;
    m_full[(2, 0)] = 0.01;
    let full = Frf::new(&MdofSystem::new(m_full, c, k).unwrap()).unwrap();
    assert!(!full.is_tridiagonal());
    for frf in [&banded, &full] {
        for w in [0.0, 0.5, 1.1, 2.0, 30.0] {
            let h = frf.matrix(w).unwrap();
            let z = frf.dynamic_stiffness(w).unwrap();
            // For the banded system this compares the O(n) solve with a dense inverse;
            // for the full one `matrix` *is* that inverse, so there the independent
            // checks are Z·H = I and reciprocity below, and the columns from `column`.
            let reference = z.clone().lu().try_inverse().unwrap();
            for j in 0..3 {
                let col = frf.column(j, w).unwrap();
                assert!(
                    (&col - h.column(j)).norm() <= 1e-13 * reference.norm(),
                    "ω = {w}"
                );
            }
            assert!(
                (&h - &reference).norm() <= 1e-13 * reference.norm(),
                "ω = {w}"
            );
            let id = &z * &h;
            for i in 0..3 {
                for j in 0..3 {
                    let e = if i == j { 1.0 } else { 0.0 };
                    assert!(
                        (id[(i, j)] - Complex::new(e, 0.0)).norm() < 1e-13,
                        "ω = {w}"
                    );
                    assert!((h[(i, j)] - h[(j, i)]).norm() < 1e-14 * h.norm());
                }
            }
        }
    }
}

mod properties {
    use super::*;
    use proptest::prelude::*;

    fn log_uniform(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
        (lo.ln()..hi.ln()).prop_map(f64::exp)
    }

    /// (m, ζ, ω₀) over wide ranges, and a frequency ratio.
    fn system() -> impl Strategy<Value = (f64, f64, f64, f64)> {
        (
            log_uniform(1e-3, 1e3),
            log_uniform(1e-4, 0.69),
            log_uniform(1e-2, 1e3),
            log_uniform(1e-2, 1e2),
        )
    }

    fn check<T: Real>(m: f64, zeta: f64, w0: f64, r: f64) -> Result<(), TestCaseError> {
        let s = MassSpringDamper::<T>::from_natural_frequency(T::lit(m), T::lit(w0), T::lit(zeta))
            .unwrap();
        let fr = FrequencyResponse::new(&s).unwrap();
        let u = T::epsilon().to_f64();
        let w = T::lit(w0 * r);
        // H · (1/H) = 1.
        let h = fr.receptance(w).unwrap();
        let d = fr.dynamic_stiffness(w).unwrap();
        let one = h * d;
        prop_assert!((one.re.to_f64() - 1.0).abs() < 8.0 * u && one.im.to_f64().abs() < 8.0 * u);
        // The phase at ω₀ is −π/2.
        let p = fr
            .receptance(s.natural_frequency())
            .unwrap()
            .phase()
            .to_f64();
        prop_assert!(
            (p + PI / 2.0).abs() < 8.0 * u * (1.0 + 1.0 / zeta),
            "phase {p}"
        );
        // The peak is a maximum, at the displacement resonance, with the stated height.
        let wr = fr.displacement_resonance().unwrap().value();
        let peak = fr.peak_receptance().unwrap().to_f64();
        let at = fr.receptance(wr).unwrap().magnitude().to_f64();
        prop_assert!((at - peak).abs() <= 64.0 * u * peak, "{at} vs {peak}");
        for f in [0.9, 0.99, 0.999, 1.001, 1.01, 1.1] {
            let near = fr.receptance(wr * T::lit(f)).unwrap().magnitude().to_f64();
            prop_assert!(
                near <= peak * (1.0 + 64.0 * u),
                "not a maximum at {f}: {near} > {peak}"
            );
        }
        // The half-power points have |H| = peak/√2 and bracket the peak.
        let hp = fr.half_power().unwrap();
        for edge in [hp.lower, hp.upper].into_iter().flatten() {
            let ratio = fr.receptance(edge).unwrap().magnitude().to_f64() / peak;
            // At an edge |H| changes by about 1/ζ per relative change of ω, so an edge
            // frequency accurate to a few ulps gives the level to a few ulps over ζ.
            prop_assert!(
                (ratio - 0.5f64.sqrt()).abs() < 16.0 * u * (1.0 + 1.0 / zeta),
                "ratio {ratio}"
            );
        }
        if let Some(lo) = hp.lower {
            prop_assert!(lo.value() < wr && wr < hp.upper.unwrap().value());
        }
        // The RLC quantities equal the mechanical ones under L↔m, R↔c, 1/C↔k.
        let rlc = SeriesRlc::new(s.damping(), s.mass(), T::one() / s.stiffness()).unwrap();
        let fe = FrequencyResponse::new(&rlc).unwrap();
        let (zm, ze) = (fr.impedance(w).unwrap(), rlc.impedance(w).unwrap());
        // The reactance mω − k/ω cancels near resonance: its rounding is relative to
        // the two terms, not to |Z|.
        let wf = w.to_f64();
        let terms = m * wf + s.stiffness().to_f64() / wf;
        prop_assert!(
            (zm - ze).magnitude().to_f64() <= 16.0 * u * (zm.magnitude().to_f64() + terms)
        );
        let (ym, ye) = (fr.mobility(w).unwrap(), fe.mobility(w).unwrap());
        // The same arithmetic on (L, R, 1/C) = (m, c, k), with 1/(1/k) ≠ k by an ulp.
        let d = fr.dynamic_stiffness(w).unwrap().magnitude().to_f64();
        let sens_y = 1.0 + (s.stiffness().to_f64() + m * wf * wf) / d;
        prop_assert!((ym - ye).magnitude().to_f64() <= 16.0 * u * sens_y * ym.magnitude().to_f64());
        // The steady state from the frequency module equals the closed form's.
        let force = Harmonic::new(T::one(), w, T::lit(0.3)).unwrap();
        let ss = SteadyState::new(&s, &force).unwrap();
        let r = s.harmonic_response(force, T::zero(), T::zero()).unwrap();
        let t = T::lit(1.7) / s.natural_frequency().value();
        let (a, b) = (ss.at(t).x.to_f64(), r.steady_state(t).unwrap().x.to_f64());
        // Both are backward stable; next to resonance H is sensitive to the rounding of
        // k − mω² by (k + mω²)/|1/H| (the closed form rounds it differently).
        let d = fr.dynamic_stiffness(w).unwrap().magnitude().to_f64();
        let kk = s.stiffness().to_f64();
        let sens = 1.0 + (kk + m * wf * wf) / d;
        prop_assert!((a - b).abs() <= 16.0 * u * sens * ss.amplitude().to_f64());
        Ok(())
    }

    proptest! {
        #![proptest_config(crate::common::persisted(ProptestConfig::with_cases(300)))]

        #[test]
        fn frequency_properties_f64((m, z, w0, r) in system()) {
            check::<f64>(m, z, w0, r)?;
        }

        #[test]
        fn frequency_properties_f32((m, z, w0, r) in system()) {
            check::<f32>(m, z, w0, r)?;
        }
    }
}

/// For one degree of freedom the displacement transmissibility of base excitation and
/// the force transmissibility of a machine on mounts are the same number: checked here
/// through two independent time-domain routes (the closed-form steady states), not the
/// formula `transmissibility` uses.
#[test]
fn displacement_and_force_transmissibility_coincide() {
    use vibration::BaseExcited;
    for (m, c, k, w) in [
        (1.0, 0.3, 1.0, 0.5),
        (2.0, 1.0, 50.0, 7.0),
        (10.0, 0.0, 1e3, 3.0),
        (1.0, 5.0, 4.0, 2.0),
    ] {
        let t = FrequencyResponse::new(&MassSpringDamper::new(m, c, k).unwrap())
            .unwrap()
            .transmissibility(w)
            .unwrap();
        // Base motion Y = 1 cm: the absolute motion's steady amplitude over Y.
        let base = BaseExcited::new(m, c, k).unwrap();
        let y = 0.01;
        let drive = base.harmonic_base_force(y, w).unwrap();
        let x = base.harmonic_response(drive, 0.0, 0.0).unwrap();
        let displacement = x.steady_amplitude().unwrap() / y;
        // Force F = 1 N on the machine: spring and damper pass k x + c v to the floor.
        let machine = MassSpringDamper::new(m, c, k).unwrap();
        let r = machine
            .harmonic_response(Harmonic::cosine(1.0, w).unwrap(), 0.0, 0.0)
            .unwrap();
        let (a, b) = (
            r.steady_state(0.0).unwrap(),
            r.steady_state(0.5 * PI / w).unwrap(),
        );
        // Transmitted force k x + c v at two quarter-period-apart instants gives its amplitude.
        let (f1, f2) = (k * a.x + c * a.v, k * b.x + c * b.v);
        let force = f1.hypot(f2);
        assert!(
            (displacement - t.norm()).abs() <= 1e-14 * t.norm(),
            "{displacement} vs {}",
            t.norm()
        );
        assert!(
            (force - t.norm()).abs() <= 1e-14 * t.norm(),
            "{force} vs {}",
            t.norm()
        );
    }
}

/// The frequency module against the time domain: a square-wave Fourier series
/// integrated by RK4 long enough for the transient to die equals the periodic steady
/// state summed over its harmonics. RK4 at h = 1e-3 on this smooth (truncated) input has
/// a global error of order (ωh)⁴ ≈ 1e-10 of the response; the transient is down to
/// e^{−σt} = e^{−24} ≈ 4e-11 at t = 60 s.
#[test]
fn periodic_steady_state_matches_time_integration() {
    use vibration::integrate::{Output, RungeKutta4, Simulation};
    let s = MassSpringDamper::new(1.0, 0.8, 16.0).unwrap();
    let sq = FourierSeries::square_wave(1.5, 1.1, 9).unwrap();
    let steady = PeriodicResponse::new(&s, &sq).unwrap();
    let run = Simulation::new(&s, &sq)
        .initial(0.0, 0.0)
        .span(0.0, 60.0)
        .unwrap()
        .run(&RungeKutta4.with_step(1e-3), Output::steps())
        .unwrap();
    let x = run.last().unwrap().x;
    let e = steady.at(60.0).x;
    let scale = steady.spectrum().map(|s| s.1).sum::<f64>();
    println!(
        "periodic steady state vs RK4 at t = 60 s: {:.2e} of the response",
        (x - e).abs() / scale
    );
    assert!((x - e).abs() < 1e-8 * scale, "{x} vs {e}");
}

/// Issue 14 item 11: far above resonance the velocity and acceleration of the periodic
/// steady state are those of the mobility `iωH` and the accelerance `−ω²H`, also where
/// `H` underflows to 0 and `ω²` overflows (before: `a = 0·∞ = NaN`). Checked against
/// `FrequencyResponse::{mobility, accelerance}` at the same phase `nωt`, to rounding of
/// the final sum (a few ulps of each term).
#[test]
fn periodic_motion_far_above_resonance() {
    let s = MassSpringDamper::new(1.0, 0.1, 4.0).unwrap();
    let h = FrequencyResponse::new(&s).unwrap();
    for (w, n) in [(1e200, 1), (1e170, 3), (1e100, 2), (3.0, 4)] {
        let coeffs: Vec<_> = (0..n).map(|i| Complex::new(1.0, 0.5 * i as f64)).collect();
        let f = FourierSeries::new(w, 0.0, coeffs.clone()).unwrap();
        let p = PeriodicResponse::new(&s, &f).unwrap();
        for t in [0.0, 1.0, 0.3] {
            let m = p.at(t);
            let (mut x, mut v, mut a) = (0.0, 0.0, 0.0);
            let (mut sx, mut sv, mut sa) = (0.0, 0.0, 0.0);
            for (i, c) in coeffs.iter().enumerate() {
                let wn = (i + 1) as f64 * w;
                let (sn, cs) = (wn * t).sin_cos();
                let z = Complex::new(cs, sn) * *c;
                let (hx, hv, ha) = (
                    h.receptance(wn).unwrap() * z,
                    h.mobility(wn).unwrap() * z,
                    h.accelerance(wn).unwrap() * z,
                );
                x += hx.re;
                v += hv.re;
                a += ha.re;
                sx += hx.norm();
                sv += hv.norm();
                sa += ha.norm();
            }
            let what = format!("ω = {w:e}, {n} harmonics, t = {t}");
            assert!(
                m.x.is_finite() && m.v.is_finite() && m.a.is_finite(),
                "{what}: {m:?}"
            );
            let tol = |s: f64| 8.0 * f64::EPSILON * s;
            assert!((m.x - x).abs() <= tol(sx), "{what}: x {} vs {x}", m.x);
            assert!((m.v - v).abs() <= tol(sv), "{what}: v {} vs {v}", m.v);
            assert!((m.a - a).abs() <= tol(sa), "{what}: a {} vs {a}", m.a);
        }
    }
    // The mass alone counts far above resonance: a = F/m cos ωt to O(k/(mω²)).
    let f = FourierSeries::new(1e200, 0.0, vec![Complex::new(1.0, 0.0)]).unwrap();
    let a = PeriodicResponse::new(&s, &f).unwrap().at(1.0).a;
    assert!(
        (a - (1e200_f64).cos()).abs() <= 2.0 * f64::EPSILON,
        "a = {a}"
    );
}

/// A steady state whose acceleration (or displacement, velocity) is not representable
/// is a typed error at construction, not an `at` that returns infinities.
#[test]
fn periodic_response_overflow_is_typed() {
    let s = MassSpringDamper::new(1e-10, 0.0, 1.0).unwrap();
    // |A| ≈ F/m = 1e310 far above resonance.
    let f = FourierSeries::new(1e10, 0.0, vec![Complex::new(1e300, 0.0)]).unwrap();
    assert!(matches!(
        PeriodicResponse::new(&s, &f),
        Err(VibrationError::Overflow { .. })
    ));
    // Each term representable, their sum is not: 1e308 + 1e308.
    let s = MassSpringDamper::new(1e-300, 0.0, 1e-300).unwrap(); // ω₀ = 1 rad/s
    let f = FourierSeries::new(
        1e10,
        0.0,
        vec![Complex::new(1e8, 0.0), Complex::new(1e8, 0.0)],
    )
    .unwrap();
    assert!(matches!(
        PeriodicResponse::new(&s, &f),
        Err(VibrationError::Overflow { .. })
    ));
}

/// Issue 14 item 18: the relative-motion transmissibility `(X − Y)/Y = mω²/(k − mω² +
/// icω)` of base excitation against 50-digit values (mpmath, printed to 20 digits:
/// `z = M*W**2/(K - M*W**2 + 1j*C*W)` at `mp.dps = 50` on the f64 inputs below), near
/// `|T| = 1` (at `√2 ω₀`, and as `ω → 0`, where `T → 1` and `T − 1` cancels), at
/// resonance and far above. Normwise within 4ε of `|Z/Y|`; `T − 1` is shown to lose
/// digits where `T ≈ 1`.
#[test]
#[allow(clippy::excessive_precision)] // the reference values keep their 20 digits
fn relative_transmissibility_against_50_digits() {
    #[rustfmt::skip]
    let rows: [(f64, f64, f64, f64, f64, f64); 7] = [
        (1.0, 0.3, 1.0, std::f64::consts::SQRT_2, -1.694915254237288029, -0.7190916418846243818), // |T| = 1
        (2.0, 0.01, 50.0, 5.0 * std::f64::consts::SQRT_2, -1.9999960000079998362, -0.0028284214679032538273), // |T| = 1
        (1.0, 0.3, 1.0, 1e-06, 1.0000000000009099095e-12, -3.0000000000057294817e-19), // |T| = 1
        (3.0, 0.05, 7.0, 0.001, 4.2857161222311077694e-7, -3.0612271135481258753e-12), // |T| = 1
        (1.0, 0.3, 1.0, 1.0, 0.0, -3.3333333333333334567), // |T| = 3.48
        (60.5, 300.0, 40000.0, 125.66, -1.0419331217902193873, -0.04291257344994729175), // |T| = 0.06
        (1.0, 0.3, 1.0, 1000.0, -1.0000009100007381005, -0.00030000057300079441984), // |T| = 3e-4
    ];
    let mut worst = 0.0_f64;
    for (m, c, k, w, re, im) in rows {
        let h = FrequencyResponse::new(&MassSpringDamper::new(m, c, k).unwrap()).unwrap();
        let z = h.relative_transmissibility(w).unwrap();
        let exact = Complex::new(re, im);
        let err = (z - exact).norm() / exact.norm() / f64::EPSILON;
        assert!(err <= 4.0, "ω = {w}: {z} vs {exact} ({err:.2} ε)");
        worst = worst.max(err);
        // The same number as the unbalance ratio, bit for bit.
        assert_eq!(z, h.unbalance_ratio(w).unwrap());
    }
    // Where T ≈ 1, T − 1 has lost most digits (here 1e-12 of 1 are left).
    let h = FrequencyResponse::new(&MassSpringDamper::new(1.0, 0.3, 1.0).unwrap()).unwrap();
    let naive = h.transmissibility(1e-6).unwrap() - Complex::new(1.0, 0.0);
    let exact = Complex::new(1.0000000000009099095e-12, -3.0000000000057294817e-19);
    assert!((naive - exact).norm() / exact.norm() > 1e-6);
    println!("relative transmissibility vs 50 digits: worst {worst:.2} ε");
}

/// The harmonic steady state far above resonance: `v = −ω Im(X z)` and
/// `a = −ω² Re(X z)` from an `X = H F` that underflows while `ω²` overflows would give
/// `a = NaN` at ω = 1e200; the velocity and acceleration come from the mobility and
/// accelerance, as for `PeriodicResponse`. At a time so late that `ωt` overflows, the
/// phase is reduced modulo 2π, for both.
#[test]
fn harmonic_steady_state_far_above_resonance_and_late() {
    let s = MassSpringDamper::new(1.0, 0.1, 4.0).unwrap();
    let h = FrequencyResponse::new(&s).unwrap();
    for w in [1e200_f64, 1e170, 3.0] {
        let f = Harmonic::new(1.0, w, 0.25).unwrap();
        let st = SteadyState::new(&s, &f).unwrap();
        let z = Complex::new(0.25_f64.cos(), 0.25_f64.sin());
        for t in [0.0_f64, 1.0] {
            let m = st.at(t);
            let e = Complex::new((w * t).cos(), (w * t).sin()) * z;
            let (x, v, a) = (
                (h.receptance(w).unwrap() * e).re,
                (h.mobility(w).unwrap() * e).re,
                (h.accelerance(w).unwrap() * e).re,
            );
            let tol = |q: Complex<f64>| 4.0 * f64::EPSILON * q.norm();
            assert!(
                (m.x - x).abs() <= tol(h.receptance(w).unwrap()),
                "ω = {w:e}: x {m:?}"
            );
            assert!(
                (m.v - v).abs() <= tol(h.mobility(w).unwrap()),
                "ω = {w:e}: v {m:?}"
            );
            assert!(
                (m.a - a).abs() <= tol(h.accelerance(w).unwrap()),
                "ω = {w:e}: a {m:?}"
            );
        }
    }
    let f = Harmonic::new(1.0, 10.0, 0.0).unwrap();
    let m = SteadyState::new(&s, &f).unwrap().at(1e308);
    assert!(
        m.x.is_finite() && m.v.is_finite() && m.a.is_finite(),
        "{m:?}"
    );
    let sq = FourierSeries::square_wave(1.0, 10.0, 5).unwrap();
    let m = PeriodicResponse::new(&s, &sq).unwrap().at(1e308);
    assert!(
        m.x.is_finite() && m.v.is_finite() && m.a.is_finite(),
        "{m:?}"
    );
    use vibration::forcing::Forcing;
    assert!(sq.force(1e308).is_finite() && sq.force(-1e308).is_finite());
    // A series whose highest harmonic Nω overflows is refused (its force would be NaN
    // where the recurrence is renormalised at n = 64).
    let many = vec![Complex::new(1.0, 0.0); 64];
    assert!(matches!(
        FourierSeries::new(1e307, 0.0, many.clone()),
        Err(VibrationError::Overflow { .. })
    ));
    assert!(
        FourierSeries::new(1e300_f64, 0.0, many)
            .unwrap()
            .force(1e-300)
            .is_finite()
    );
}

/// A steel cantilever of 40 Hermite elements (n = 80, half-bandwidth 3) with Rayleigh
/// damping `0.5 M + 2e-5 K`.
fn damped_cantilever() -> vibration::structures::Beam<f64> {
    use vibration::structures::{Beam, BeamProperties, BeamSupport};
    let props = BeamProperties {
        length: 1.0,
        flexural_rigidity: 2800.0,
        mass_per_length: 3.2,
    };
    Beam::new(props, BeamSupport::Cantilever, 40)
        .unwrap()
        .with_rayleigh_damping(0.5, 2e-5)
        .unwrap()
}

/// The pivoted banded LU (half-bandwidth 3, a 40-element Hermite cantilever with 2 %
/// Rayleigh damping, n = 80) against an independent dense LU of `Z(ω)`, off resonance
/// and within 1 % of the first two modes: each column's residual is of rounding size
/// (`16 n ε ‖Z‖ ‖x‖`: backward stable), the columns agree to `64 n ε κ₁(Z)` of their
/// size (the forward bound of two backward-stable solves, κ₁ from the condition
/// estimate, 6e6–1e10 here), and H is symmetric to the same bound.
#[test]
fn banded_lu_of_a_beam_agrees_with_dense_lu() {
    let beam = damped_cantilever();
    let frf = Frf::new(&beam).unwrap();
    assert_eq!(frf.bandwidth(), 3);
    assert!(!frf.is_tridiagonal());
    let w1 = beam.natural_frequencies().unwrap()[0].value();
    let w2 = beam.natural_frequencies().unwrap()[1].value();
    let n = 80;
    for w in [0.0, 0.3 * w1, 0.99 * w1, w1, 1.01 * w2, 10.0 * w2] {
        let z = frf.dynamic_stiffness(w).unwrap();
        let lu = z.clone().lu();
        let kappa = frf.condition_estimate(w).unwrap();
        for j in [0, 41, 78] {
            let col = frf.column(j, w).unwrap();
            let mut e = vibration::nalgebra::DVector::from_element(n, Complex::new(0.0, 0.0));
            e[j] = Complex::new(1.0, 0.0);
            let reference = lu.solve(&e).unwrap();
            let bound = 64.0 * n as f64 * f64::EPSILON * kappa * reference.norm();
            assert!(
                (&col - &reference).norm() <= bound,
                "ω = {w}, column {j}: {:e} > {bound:e}",
                (&col - &reference).norm()
            );
            // Backward stable: a residual of rounding size against ‖Z‖‖x‖.
            let residual = (&z * &col - &e).norm();
            assert!(
                residual <= 16.0 * n as f64 * f64::EPSILON * z.norm() * col.norm(),
                "ω = {w}, column {j}: residual {residual:e}"
            );
            let row = frf.column(78, w).unwrap();
            assert!((col[78] - row[j]).norm() <= bound, "reciprocity at ω = {w}");
        }
    }
}

/// A sparse model whose coordinates are scrambled (the cantilever above, numbered by a
/// permutation): reverse Cuthill–McKee finds a narrow band again, and the banded LU in
/// that order gives, coordinate for coordinate, the natural-order beam's FRF column to
/// `64 n ε κ₁(Z)` of its size, with a residual of rounding size.
#[test]
fn a_scrambled_sparse_model_is_solved_in_a_narrow_band() {
    use vibration::SecondOrderSystem;
    use vibration::matrix::{Storage, SymmetricMatrix};
    let beam = damped_cantilever();
    let n = 80;
    let p = |i: usize| (i * 37) % n; // a permutation: gcd(37, 80) = 1
    let scramble = |a: DMatrix<f64>| {
        let mut t = Vec::new();
        for i in 0..n {
            for j in 0..n {
                if a[(i, j)] != 0.0 {
                    t.push((p(i), p(j), a[(i, j)]));
                }
            }
        }
        SymmetricMatrix::from_triplets(n, &t).unwrap()
    };
    let (m, c, k) = (
        scramble(beam.mass_matrix()),
        scramble(beam.damping_matrix()),
        scramble(beam.stiffness_matrix()),
    );
    assert!(matches!(k.storage(), Storage::Sparse { .. }));
    let sys = MdofSystem::from_symmetric(m, c, k).unwrap();
    let frf = Frf::new(&sys).unwrap();
    assert!(frf.bandwidth() <= 6, "bandwidth {}", frf.bandwidth());
    let natural = Frf::new(&beam).unwrap();
    let w1 = beam.natural_frequencies().unwrap()[0].value();
    for w in [0.3 * w1, 0.99 * w1, 20.0 * w1] {
        let kappa = natural.condition_estimate(w).unwrap();
        let scrambled_kappa = frf.condition_estimate(w).unwrap();
        // Both estimates are lower bounds of κ₁(Z), which the order does not change;
        // Hager–Higham's iteration from another start may stop at another one.
        assert!(
            scrambled_kappa <= 3.0 * kappa && kappa <= 3.0 * scrambled_kappa,
            "{scrambled_kappa} vs {kappa}"
        );
        for j in [0, 41, 78] {
            let reference = natural.column(j, w).unwrap();
            let col = frf.column(p(j), w).unwrap();
            let bound = 64.0 * n as f64 * f64::EPSILON * kappa * reference.norm();
            for i in 0..n {
                assert!(
                    (col[p(i)] - reference[i]).norm() <= bound,
                    "ω = {w}, entry ({i}, {j})"
                );
            }
            let z = frf.dynamic_stiffness(w).unwrap();
            let mut e = vibration::nalgebra::DVector::from_element(n, Complex::new(0.0, 0.0));
            e[p(j)] = Complex::new(1.0, 0.0);
            let residual = (&z * &col - &e).norm();
            assert!(residual <= 16.0 * n as f64 * f64::EPSILON * z.norm() * col.norm());
        }
    }
}
