//! Modal analysis against the independent 50-digit shear-building data (every row:
//! frequencies, participation, effective masses), against exact chain results, and by
//! properties over random systems.

// Modes are indexed across parallel arrays (shapes, eigenvalues, reference columns).
#![allow(clippy::needless_range_loop)]

use crate::common::reference::{list, rows};
use serde_json::Value;
use vibration::modal::{Modes, Rayleigh, Residual, is_classically_damped};
use vibration::nalgebra::DMatrix;
use vibration::{ChainLink, MdofSystem, Real, SecondOrderSystem};

fn building<T: Real>(row: &Value) -> MdofSystem<T> {
    let m = list(row, "floor_masses");
    let k = list(row, "storey_stiffness");
    let links: Vec<ChainLink<T>> = m
        .iter()
        .zip(&k)
        .map(|(&m, &k)| ChainLink {
            mass: T::lit(m),
            stiffness: T::lit(k),
            damping: T::zero(),
        })
        .collect();
    MdofSystem::chain(&links).expect("valid row")
}

/// Every shear-building row. f64 at `tol_strict`: each `ω_j` to `omega_rel` (= 64 n u)
/// relative, each effective mass and fraction to `effective_mass_rel` relative to the
/// total mass (the README's 1e-10; a small mode's Γ² is an absolute quantity of the
/// eigenvector, whose error is relative to the whole mass), `|Γ_j|` to the same relative
/// to `√(total mass)`. f32: the same model at f32 precision, `64 n u₃₂` and `1e-10 ·
/// u₃₂/u₆₄`-scaled, i.e. `4e3·n·u₃₂` for the masses (an eigenvector's error grows with
/// `1/gap`, which these unequal floors keep moderate).
fn shear_buildings<T: Real>() {
    let f64_run = T::epsilon().to_f64() == f64::EPSILON;
    let (mut worst_w, mut worst_e) = (0.0_f64, 0.0_f64);
    let mut checked = 0;
    let rows = rows("shear_building.jsonl");
    assert_eq!(rows.len(), 40, "every row");
    for row in &rows {
        let n = row["n"].as_u64().unwrap() as usize;
        let sys = building::<T>(row);
        let modes = Modes::new(&sys).expect("modes");
        let total = row["total_mass"].as_f64().unwrap();
        let (tol_w, tol_e) = if f64_run {
            (
                row["tol_strict"]["omega_rel"].as_f64().unwrap(),
                row["tol_strict"]["effective_mass_rel"].as_f64().unwrap(),
            )
        } else {
            let u = f32::EPSILON as f64 / 2.0;
            (64.0 * n as f64 * u, 4e3 * n as f64 * u)
        };
        let w = modes.frequencies();
        let hz: Vec<_> = modes.frequencies_hz().collect();
        let iota = vec![T::one(); n];
        let gamma = modes.participation(&iota).unwrap();
        let eff = modes.effective_mass(&iota).unwrap();
        let frac = modes.cumulative_effective_mass_fraction(&iota).unwrap();
        let (rw, rhz, rg, re, rf) = (
            list(row, "omega"),
            list(row, "freq_hz"),
            list(row, "participation_abs"),
            list(row, "effective_mass"),
            list(row, "effective_mass_fraction"),
        );
        let mut cum = 0.0;
        for j in 0..n {
            let ew = (w[j].value().to_f64() - rw[j]).abs() / rw[j];
            let ehz = (hz[j].value().to_f64() - rhz[j]).abs() / rhz[j];
            worst_w = worst_w.max(ew / tol_w).max(ehz / tol_w);
            assert!(
                ew <= tol_w && ehz <= tol_w,
                "{} mode {j}: ω {} vs {}",
                row["id"],
                w[j].value(),
                rw[j]
            );
            let eg = (gamma[j].to_f64().abs() - rg[j]).abs() / total.sqrt();
            let ee = (eff[j].to_f64() - re[j]).abs() / total;
            cum += rf[j];
            let ef = (frac[j].to_f64() - cum).abs();
            worst_e = worst_e.max(eg / tol_e).max(ee / tol_e).max(ef / tol_e);
            assert!(
                eg <= tol_e,
                "{} mode {j}: |Γ| {} vs {}",
                row["id"],
                gamma[j],
                rg[j]
            );
            assert!(
                ee <= tol_e,
                "{} mode {j}: Γ² {} vs {}",
                row["id"],
                eff[j],
                re[j]
            );
            assert!(ef <= tol_e, "{} mode {j}: cumulative fraction", row["id"]);
            checked += 1;
        }
    }
    println!(
        "shear buildings ({}): {checked} modes, worst ω err/tol {worst_w:.3e}, worst effective-mass err/tol {worst_e:.3e}",
        if f64_run { "f64" } else { "f32" }
    );
}

#[test]
fn shear_building_rows_f64() {
    shear_buildings::<f64>();
}

#[test]
fn shear_building_rows_f32() {
    shear_buildings::<f32>();
}

/// Fixed–free uniform chain: `ω_j = 2√(k/m) sin((2j − 1)π/(2(2n + 1)))`, and the shapes
/// `φ_j(i) ∝ sin(i θ_j)`, `θ_j = (2j − 1)π/(2n + 1)`.
#[test]
fn uniform_chain_modes_match_closed_form() {
    let (n, m, k) = (30usize, 2.0_f64, 800.0);
    let link = ChainLink {
        mass: m,
        stiffness: k,
        damping: 0.0,
    };
    let sys = MdofSystem::chain(&vec![link; n]).unwrap();
    let modes = Modes::new(&sys).unwrap();
    for j in 0..n {
        let theta = (2 * j + 1) as f64 * std::f64::consts::PI / (2 * n + 1) as f64;
        let exact = 2.0 * (k / m).sqrt() * (theta / 2.0).sin();
        let w = modes.frequencies()[j].value();
        assert!(
            (w - exact).abs() <= 64.0 * n as f64 * f64::EPSILON * 2.0 * (k / m).sqrt(),
            "mode {j}"
        );
        // Shape: normalise the closed form to φᵀMφ = 1 and the largest component > 0.
        let raw: Vec<f64> = (1..=n).map(|i| (i as f64 * theta).sin()).collect();
        let norm = (m * raw.iter().map(|x| x * x).sum::<f64>()).sqrt();
        let big = raw
            .iter()
            .fold(0.0_f64, |b, &x| if x.abs() > b.abs() { x } else { b });
        let sign = big.signum();
        let phi = modes.shape(j).unwrap();
        for i in 0..n {
            let e = sign * raw[i] / norm;
            // Well-separated eigenvalues (gap ≈ ‖A‖/n²): the shape to n²·u relative.
            assert!(
                (phi[i] - e).abs() <= 1e-11 / m.sqrt(),
                "mode {j}, dof {i}: {} vs {e}",
                phi[i]
            );
        }
    }
}

mod properties {
    use super::*;
    use proptest::prelude::*;

    /// A random SPD M and PSD K of size n (K = BᵀB with B possibly rank-deficient), and
    /// a Rayleigh damping.
    fn system() -> impl Strategy<Value = (usize, Vec<f64>, Vec<f64>, f64, f64)> {
        (2usize..=50).prop_flat_map(|n| {
            (
                Just(n),
                proptest::collection::vec(-1.0..1.0f64, n * n),
                proptest::collection::vec(-1.0..1.0f64, n * n),
                0.0..0.5f64,
                0.0..0.05f64,
            )
        })
    }

    fn build<T: Real>(n: usize, a: &[f64], b: &[f64], alpha: f64, beta: f64) -> MdofSystem<T> {
        let a = DMatrix::from_row_slice(n, n, a);
        let b = DMatrix::from_row_slice(n, n, b);
        let m = &a * a.transpose() + DMatrix::identity(n, n) * (n as f64);
        let k = b.transpose() * &b * 10.0;
        let cast = |x: DMatrix<f64>| x.map(T::lit);
        MdofSystem::new(cast(m), DMatrix::zeros(n, n), cast(k))
            .unwrap()
            .with_rayleigh_damping(T::lit(alpha), T::lit(beta))
            .unwrap()
    }

    fn check<T: Real>(
        n: usize,
        a: &[f64],
        b: &[f64],
        alpha: f64,
        beta: f64,
    ) -> Result<(), TestCaseError> {
        let sys = build::<T>(n, a, b, alpha, beta);
        let modes = Modes::new(&sys).unwrap();
        let (m, k) = (
            sys.mass_matrix().map(|x| x.to_f64()),
            sys.stiffness_matrix().map(|x| x.to_f64()),
        );
        let phi = modes.shapes().map(|x| x.to_f64());
        let lam: Vec<f64> = modes.eigenvalues().iter().map(|x| x.to_f64()).collect();
        let u = T::epsilon().to_f64();
        let scale = k.norm() / m.norm() + lam.iter().fold(0.0_f64, |s, &l| s.max(l));
        // Residual K φ − λ M φ, relative to (‖K‖ + λ‖M‖)‖φ‖.
        for j in 0..n {
            let p = phi.column(j);
            let r = &k * p - &m * p * lam[j];
            let tol = 64.0 * n as f64 * u * (k.norm() + lam[j] * m.norm()) * p.norm();
            prop_assert!(r.norm() <= tol, "residual {:e} > {tol:e}", r.norm());
        }
        // Φᵀ M Φ = I, Φᵀ K Φ = diag(λ).
        let g = phi.transpose() * &m * &phi;
        let d = phi.transpose() * &k * &phi;
        for i in 0..n {
            for j in 0..n {
                let e = if i == j { 1.0 } else { 0.0 };
                prop_assert!(
                    (g[(i, j)] - e).abs() <= 64.0 * n as f64 * u * 10.0,
                    "M-orthonormality"
                );
                let e = if i == j { lam[i] } else { 0.0 };
                prop_assert!(
                    (d[(i, j)] - e).abs() <= 64.0 * n as f64 * u * 10.0 * scale,
                    "K-diagonal"
                );
            }
        }
        // Effective masses sum to the total mass along ι.
        let iota = vec![T::one(); n];
        let total: f64 = m.iter().sum();
        let eff: f64 = modes
            .effective_mass(&iota)
            .unwrap()
            .iter()
            .map(|x| x.to_f64())
            .sum();
        prop_assert!((eff - total).abs() <= 64.0 * n as f64 * u * total);
        // The modal FRF equals the direct one (classical damping, all modes) to 1e-9,
        // at a frequency between the first two modes.
        if T::epsilon().to_f64() == f64::EPSILON && lam[0] > 0.0 {
            let sys64 = build::<f64>(n, a, b, alpha, beta);
            let modal = vibration::modal::ModalModel::new(&sys64).unwrap();
            let w = if n > 1 {
                (lam[0].sqrt() + lam[1].sqrt()) / 2.0
            } else {
                lam[0].sqrt() * 0.5
            };
            if let Ok(direct) = vibration::frequency::Frf::new(&sys64)
                .unwrap()
                .column(n - 1, w)
            {
                let m = modal.frf_column(n - 1, w, n, Residual::Omitted).unwrap();
                prop_assert!(
                    (&m - &direct).norm() <= 1e-9 * direct.norm(),
                    "modal vs direct FRF"
                );
            }
        }
        // Rayleigh damping is classical, and its modal ratios are α/2ω + βω/2.
        prop_assert!(is_classically_damped(&sys).unwrap());
        let z = modes.damping_ratios(&sys.damping_matrix()).unwrap();
        for (j, w) in modes.frequencies().iter().enumerate() {
            let w = w.value().to_f64();
            if w > 1e-3 * scale.sqrt() {
                let exact = alpha / (2.0 * w) + beta * w / 2.0;
                prop_assert!(
                    (z[j].to_f64() - exact).abs()
                        <= 1e3 * n as f64 * u * (exact + scale.sqrt() * beta),
                    "ζ_{j}"
                );
            }
        }
        Ok(())
    }

    proptest! {
        #![proptest_config(crate::common::persisted(ProptestConfig::with_cases(24)))]

        #[test]
        fn modes_properties_f64((n, a, b, alpha, beta) in system()) {
            check::<f64>(n, &a, &b, alpha, beta)?;
        }

        #[test]
        fn modes_properties_f32((n, a, b, alpha, beta) in system()) {
            check::<f32>(n, &a, &b, alpha, beta)?;
        }

        /// The Rayleigh fit reproduces its two targets.
        #[test]
        fn rayleigh_fit_reproduces_targets(w1 in 0.1..10.0f64, ratio in 1.5..100.0f64, z1 in 0.001..0.2f64, zr in 0.7..1.4f64) {
            let w2 = w1 * ratio;
            let z2 = z1 * zr;
            if let Ok(r) = Rayleigh::fit(w1, z1, w2, z2) {
                prop_assert!((r.damping_ratio(w1) - z1).abs() <= 1e-14 * z1 * ratio);
                prop_assert!((r.damping_ratio(w2) - z2).abs() <= 1e-14 * z2 * ratio);
            }
        }
    }
}

#[test]
fn bad_input_is_a_typed_error() {
    let link = ChainLink {
        mass: 1.0,
        stiffness: 1.0,
        damping: 0.0,
    };
    let modes = Modes::new(&MdofSystem::chain(&[link; 3]).unwrap()).unwrap();
    assert!(modes.participation(&[1.0, 1.0]).is_err());
    assert!(modes.participation(&[1.0, f64::NAN, 1.0]).is_err());
    assert!(modes.cumulative_effective_mass_fraction(&[0.0; 3]).is_err());
    assert!(modes.modes_for_mass_fraction(&[1.0; 3], 1.5).is_err());
    assert!(modes.modes_for_mass_fraction(&[1.0; 3], f64::NAN).is_err());
    assert!(modes.damping_matrix(&[0.05; 2]).is_err());
    assert!(modes.damping_matrix(&[0.05, -0.01, 0.05]).is_err());
    assert!(modes.damping_ratios(&DMatrix::zeros(2, 2)).is_err());
    assert!(modes.shape(3).is_err());
    assert!(Rayleigh::fit(0.0, 0.05, 1.0, 0.05).is_err());
    assert!(Rayleigh::fit(1.0, f64::NAN, 2.0, 0.05).is_err());
}

/// A random classically damped system (SPD M, PD K, Rayleigh C) of size n.
fn random_system(n: usize, seed: u64) -> MdofSystem<f64> {
    let mut s = seed;
    let mut next = || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((s >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    };
    let a = DMatrix::from_fn(n, n, |_, _| next());
    let b = DMatrix::from_fn(n, n, |_, _| next());
    let m = &a * a.transpose() + DMatrix::identity(n, n) * (n as f64);
    let k = b.transpose() * &b * 50.0 + DMatrix::identity(n, n);
    MdofSystem::new(m, DMatrix::zeros(n, n), k)
        .unwrap()
        .with_rayleigh_damping(0.05, 0.002)
        .unwrap()
}

/// The modal FRF equals the direct FRF of the frequency module to 1e-9 relative under
/// classical damping (all modes), for random systems up to n = 50 over a frequency range
/// spanning every mode.
#[test]
fn modal_frf_equals_direct_frf() {
    use vibration::frequency::Frf;
    let mut worst = 0.0_f64;
    for (n, seed) in [(2, 1), (5, 2), (12, 3), (30, 4), (50, 5)] {
        let sys = random_system(n, seed);
        let modal = vibration::modal::ModalModel::new(&sys).unwrap();
        assert!(modal.is_classical());
        let frf = Frf::new(&sys).unwrap();
        let w = modal.modes().frequencies();
        let (lo, hi) = (w[0].value() * 0.3, w[n - 1].value() * 2.0);
        for i in 0..40 {
            let om = lo * (hi / lo).powf(i as f64 / 39.0);
            let j = (i * 7) % n;
            let direct = frf.column(j, om).unwrap();
            let modal_col = modal.frf_column(j, om, n, Residual::Omitted).unwrap();
            let rel = (&modal_col - &direct).norm() / direct.norm();
            worst = worst.max(rel);
            assert!(rel < 1e-9, "n = {n}, ω = {om}: {rel:e}");
        }
    }
    println!("modal vs direct FRF (classical, all modes): worst relative difference {worst:.2e}");
}

/// Complex modes of a classically damped system are its real modes with their ζ:
/// `|λ| = ω_j`, `−Re λ/|λ| = ζ_j`, and the complex shape is the real shape (max-1 scaled).
#[test]
fn complex_modes_of_classical_damping_are_real_modes() {
    let sys = random_system(8, 11);
    let modes = Modes::new(&sys).unwrap();
    let zeta = modes.damping_ratios(&sys.damping_matrix()).unwrap();
    let cm = vibration::modal::complex_modes(&sys).unwrap();
    assert_eq!(cm.len(), 8);
    for (j, c) in cm.iter().enumerate() {
        let w = modes.frequencies()[j].value();
        assert!(
            (c.natural_frequency().value() - w).abs() <= 1e-12 * w,
            "mode {j}"
        );
        assert!(
            (c.damping_ratio() - zeta[j]).abs() <= 1e-11,
            "mode {j}: ζ {} vs {}",
            c.damping_ratio(),
            zeta[j]
        );
        let phi = modes.shape(j).unwrap();
        let big = phi
            .iter()
            .fold(0.0_f64, |b, &x| if x.abs() > b.abs() { x } else { b });
        for i in 0..8 {
            let e = phi[i] / big;
            assert!(
                (c.shape()[i].re - e).abs() < 1e-9 && c.shape()[i].im.abs() < 1e-9,
                "mode {j} dof {i}"
            );
        }
    }
}

/// A non-classically damped system: the complex eigenvalues satisfy the quadratic
/// eigenproblem `(λ²M + λC + K)ψ = 0` to rounding.
#[test]
fn complex_modes_solve_the_quadratic_eigenproblem() {
    use vibration::num_complex::Complex;
    let n = 6;
    let base = random_system(n, 21);
    let mut c = DMatrix::zeros(n, n);
    c[(0, 0)] = 3.0; // one strong damper: far from classical
    c[(2, 2)] = 0.5;
    let sys = MdofSystem::new(
        base.mass_matrix().clone(),
        c,
        base.stiffness_matrix().clone(),
    )
    .unwrap();
    assert!(!is_classically_damped(&sys).unwrap());
    let cm = vibration::modal::complex_modes(&sys).unwrap();
    assert!(!cm.is_empty());
    let cc = |a: &DMatrix<f64>| a.map(|x| Complex::new(x, 0.0));
    let (m, cd, k) = (
        cc(&sys.mass_matrix()),
        cc(&sys.damping_matrix()),
        cc(&sys.stiffness_matrix()),
    );
    for mode in &cm {
        let l = mode.eigenvalue();
        let q = &m * (l * l) + &cd * l + &k;
        let r = &q * mode.shape();
        let size =
            (m.norm() * l.norm_sqr() + cd.norm() * l.norm() + k.norm()) * mode.shape().norm();
        assert!(
            r.norm() <= 1e-11 * size,
            "λ = {l}: residual {:e}",
            r.norm() / size
        );
    }
}

/// Modal time responses against an independent oracle: the matrix exponential of the
/// state-space system augmented with the harmonic exosystem (the reference data's
/// method), for a step and a harmonic load with initial conditions.
#[test]
fn modal_time_response_matches_state_space_exponential() {
    use vibration::forcing::Harmonic;
    let n = 5;
    let sys = random_system(n, 31);
    let modal = vibration::modal::ModalModel::new(&sys).unwrap();
    let p: Vec<f64> = (0..n)
        .map(|i| if i == n - 1 { 2.0 } else { 0.3 * i as f64 })
        .collect();
    let x0: Vec<f64> = (0..n).map(|i| 0.01 * i as f64).collect();
    let v0: Vec<f64> = (0..n).map(|i| -0.02 * i as f64).collect();
    let (w, phase) = (1.7, 0.4);
    let r = modal
        .harmonic_response(&p, Harmonic::new(1.5, w, phase).unwrap(), &x0, &v0, n)
        .unwrap();
    // y' = A y + B·p·1.5·cos(ωt + φ), the cos/sin of the phase as two more states.
    let a = sys.state_matrix().unwrap();
    let minv = sys.mass_matrix().clone().try_inverse().unwrap();
    let bp = &minv * vibration::nalgebra::DVector::from_column_slice(&p) * 1.5;
    let mut aug = DMatrix::zeros(2 * n + 2, 2 * n + 2);
    aug.view_mut((0, 0), (2 * n, 2 * n)).copy_from(&a);
    for i in 0..n {
        aug[(n + i, 2 * n)] = bp[i];
    }
    aug[(2 * n, 2 * n + 1)] = -w;
    aug[(2 * n + 1, 2 * n)] = w;
    let mut y0 = vibration::nalgebra::DVector::zeros(2 * n + 2);
    for i in 0..n {
        y0[i] = x0[i];
        y0[n + i] = v0[i];
    }
    y0[2 * n] = phase.cos();
    y0[2 * n + 1] = phase.sin();
    let mut worst = 0.0_f64;
    for t in [0.0, 0.3, 1.0, 4.0, 11.0] {
        let y = (&aug * t).exp() * &y0;
        let x = r.at(t).unwrap();
        let scale = y.rows(0, n).norm().max(1e-3);
        for i in 0..n {
            worst = worst.max((x[i] - y[i]).abs() / scale);
            assert!(
                (x[i] - y[i]).abs() <= 1e-10 * scale,
                "t = {t}, dof {i}: {} vs {}",
                x[i],
                y[i]
            );
        }
    }
    println!("modal harmonic response vs state-space exponential: worst {worst:.2e}");
}

#[test]
fn residual_flexibility_improves_truncation() {
    use vibration::frequency::Frf;
    let link = ChainLink {
        mass: 1.0,
        stiffness: 1000.0,
        damping: 0.0,
    };
    let sys = MdofSystem::chain(&vec![link; 40])
        .unwrap()
        .with_rayleigh_damping(0.0, 0.01)
        .unwrap();
    let modal = vibration::modal::ModalModel::new(&sys).unwrap();
    let frf = Frf::new(&sys).unwrap();
    let w = modal.modes().frequencies()[2].value() * 0.8; // between modes 2 and 3
    let direct = frf.entry(39, 10, w).unwrap();
    let plain = modal.frf_entry(39, 10, w, 5, Residual::Omitted).unwrap();
    let corrected = modal.frf_entry(39, 10, w, 5, Residual::Static).unwrap();
    let (e_plain, e_corr) = (
        (plain - direct).norm() / direct.norm(),
        (corrected - direct).norm() / direct.norm(),
    );
    println!(
        "5 of 40 modes at 0.8 ω₃: error {e_plain:.2e} plain, {e_corr:.2e} with residual flexibility"
    );
    // The 35 omitted modes start just above ω₅, so their static flexibility is only part
    // of their contribution at 0.8 ω₃: a sixfold improvement here (measured 3.0e-2 →
    // 4.9e-3); it becomes exact as ω → 0.
    assert!(e_corr < 0.25 * e_plain);
    // At ω = 0 the corrected sum is exact.
    let (s0, d0) = (
        modal.frf_entry(39, 10, 0.0, 5, Residual::Static).unwrap(),
        frf.entry(39, 10, 0.0).unwrap(),
    );
    assert!((s0 - d0).norm() < 1e-12 * d0.norm());
}

/// The modal ground-motion history of a classically damped building against exact
/// state-space stepping of the same piecewise-linear record (one augmented matrix
/// exponential for the transition and the first-order-hold input terms).
#[test]
fn modal_ground_motion_history_matches_state_space_stepping() {
    use vibration::structures::{
        BuildingDamping, GroundMotion, ShearBuilding, modal_ground_motion_history,
    };
    let b = ShearBuilding::new(
        &[
            vibration::structures::Storey {
                mass: 4e5,
                stiffness: 5e8,
            },
            vibration::structures::Storey {
                mass: 3e5,
                stiffness: 4e8,
            },
            vibration::structures::Storey {
                mass: 3e5,
                stiffness: 3e8,
            },
            vibration::structures::Storey {
                mass: 2e5,
                stiffness: 2e8,
            },
        ],
        BuildingDamping::Ratio(0.04),
    )
    .unwrap();
    let samples: Vec<f64> = (0..801)
        .map(|i| (0.07 * i as f64).sin() * (-(i as f64) / 300.0).exp() * 2.0)
        .collect();
    let record = GroundMotion::new(0.005, samples.clone()).unwrap();
    let modal = vibration::modal::ModalModel::new(&b).unwrap();
    let u = modal_ground_motion_history(&modal, b.influence().as_slice(), &record, 4).unwrap();
    let a = b.state_matrix().unwrap();
    let (n2, n, h) = (8, 4, 0.005);
    let mut aug = DMatrix::zeros(n2 + 2, n2 + 2);
    aug.view_mut((0, 0), (n2, n2)).copy_from(&(&a * h));
    for i in 0..n {
        aug[(n + i, n2)] = -h;
    }
    aug[(n2, n2 + 1)] = 1.0;
    let e = aug.exp();
    let (phi, g1, g2) = (
        e.view((0, 0), (n2, n2)).into_owned(),
        e.view((0, n2), (n2, 1)).into_owned(),
        e.view((0, n2 + 1), (n2, 1)).into_owned(),
    );
    let mut y = vibration::nalgebra::DVector::zeros(n2);
    let mut worst = 0.0_f64;
    let scale = u.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    for k in 1..samples.len() {
        y = &phi * &y + &g1 * samples[k - 1] + &g2 * (samples[k] - samples[k - 1]);
        for i in 0..n {
            worst = worst.max((u[(i, k)] - y[i]).abs() / scale);
        }
    }
    println!("modal ground-motion history vs state-space stepping: worst {worst:.2e} of the peak");
    assert!(worst < 1e-10);
    // One mode of four: the static truncation error says how much is missing.
    let m_iota: Vec<f64> = (b.system().mass_matrix() * b.influence())
        .iter()
        .copied()
        .collect();
    let e1 = modal.static_truncation_error(&m_iota, 1).unwrap();
    assert!(e1 > 0.0 && e1 < 0.2);
}

/// Issue 14 item 4: the fit of two frequencies 1e355 apart. `(ω₂ − ω₁)(ω₂ + ω₁)`
/// overflowed and both coefficients came back as 0. The exact coefficients are
/// `α = 2ω₁(ζ₁ − ζ₂ r)/(1 − r²)`, `β = 2(ζ₂ − ζ₁ r)/(ω₂(1 − r²))` with `r = ω₁/ω₂`,
/// which underflows to 0 here, so `α = 2ζ₁ω₁` and `β = 2ζ₂/ω₂` to rounding.
#[test]
fn rayleigh_fit_of_frequencies_far_apart() {
    for (w1, w2) in [(1e-200_f64, 1e155), (1e-300, 1e300), (1e155, 1e-200)] {
        let r = Rayleigh::fit(w1, 0.05, w2, 0.05).unwrap();
        let (lo, hi) = (w1.min(w2), w1.max(w2));
        assert!(
            (r.alpha / (0.1 * lo) - 1.0).abs() < 1e-15,
            "{w1} {w2}: {r:?}"
        );
        assert!(
            (r.beta / (0.1 / hi) - 1.0).abs() < 1e-15,
            "{w1} {w2}: {r:?}"
        );
        assert!((r.damping_ratio(w1) / 0.05 - 1.0).abs() < 1e-15);
        assert!((r.damping_ratio(w2) / 0.05 - 1.0).abs() < 1e-15);
    }
    // f32: 1e-20 and 1e20 (the squares overflow f32 too).
    let r = Rayleigh::fit(1e-20_f32, 0.05, 1e20, 0.05).unwrap();
    assert!((r.alpha / 1e-21 - 1.0).abs() < 1e-6 && (r.beta / 1e-21 - 1.0).abs() < 1e-6);
    // A target needing α < 0 is refused even when r underflows: ζ₁ = 0, ζ₂ > 0.
    assert!(Rayleigh::fit(1e-300, 0.0, 1e300, 0.05).is_err());
    assert!(Rayleigh::fit(1e-300, 0.05, 1e300, 0.0).is_err());
}

/// Ten unit masses on unit springs whose ground spring is `k₁`.
fn graded_chain(k1: f64) -> MdofSystem<f64> {
    let links: Vec<ChainLink<f64>> = (0..10)
        .map(|i| ChainLink {
            mass: 1.0,
            stiffness: if i == 0 { k1 } else { 1.0 },
            damping: 0.0,
        })
        .collect();
    MdofSystem::chain(&links).unwrap()
}

/// `ω_j` and `Γ_j²` (ι = ones) of [`graded_chain`], computed with mpmath at 50 digits
/// (`mp.eigsy` of `M^{-1/2} K M^{-1/2}` assembled from the exact link stiffnesses),
/// rounded to 20 digits.
// The 20 mpmath digits as computed (one of them is √2 to 1e-16: k₁ = 1e-16 barely moves it).
#[allow(clippy::excessive_precision, clippy::approx_constant)]
const GRADED_CHAINS: [(f64, [f64; 10], [f64; 10]); 3] = [
    (
        1e-16,
        [
            3.1622776601683788483e-9,
            0.3128689300804617692,
            0.61803398874989486284,
            0.90798099947909359186,
            1.1755705045849462639,
            1.4142135623730950523,
            1.6180339887498948503,
            1.7820130483767357259,
            1.9021130325903071447,
            1.9753766811902754525,
        ],
        [
            10.0,
            2.0361984462251339273e-31,
            1.2399186938124420826e-32,
            2.3360639191954180224e-33,
            6.8541019662496847298e-34,
            2.5000000000000000955e-34,
            1.0081306187557833932e-34,
            4.0877093314045647047e-35,
            1.4589803375031546259e-35,
            3.2143649770524733569e-36,
        ],
    ),
    (
        1e-12,
        [
            3.1622776601638730545e-7,
            0.31286893008077353896,
            0.61803398875004120075,
            0.90798099947918101806,
            1.1755705045850019342,
            1.4142135623731304041,
            1.6180339887499162008,
            1.7820130483767472907,
            1.9021130325903121645,
            1.9753766811902766912,
        ],
        [
            10.0,
            2.0361984462168720014e-23,
            1.2399186938121209566e-24,
            2.3360639191964540136e-25,
            6.8541019662544012386e-26,
            2.5000000000019998994e-26,
            1.0081306187566493095e-26,
            4.087709331408212823e-27,
            1.4589803375044847984e-27,
            3.214364977055436274e-28,
        ],
    ),
    (
        1e-8,
        [
            0.000031622776151059233239,
            0.3128689331984710996,
            0.61803399021342034307,
            0.90798100035344296875,
            1.1755705051417044429,
            1.4142135627266484409,
            1.6180339889634203407,
            1.782013048492395582,
            1.9021130326405099984,
            1.975376681202663845,
        ],
        [
            9.9999999999999978055,
            2.0361983635975819724e-15,
            1.239918690600841815e-16,
            2.3360639295563286351e-17,
            6.8541020134193815248e-18,
            2.5000000200000001627e-18,
            1.0081306274157967741e-18,
            4.0877093678893318442e-19,
            1.4589803508061870083e-19,
            3.214365006684556603e-20,
        ],
    ),
];

/// Issue 14 item 9: a soft ground spring below stiff ones. The assembled `K` rounds
/// `k₁ + 1` (to 1 for k₁ = 1e-16: ω₁ came back exactly 0; k₁ = 1e-12 lost 3.7e-5 and
/// k₁ = 1e-8 7.3e-8 on ω₁). From the chain's factor every `ω_j` is within 64 n ε of the
/// 50-digit value and every effective mass within 64 n ε of its own value (the smallest
/// is 3e-37 of the total).
#[test]
fn graded_chain_modes_are_relatively_accurate() {
    let tol = 64.0 * 10.0 * f64::EPSILON;
    let mut worst = (0.0_f64, 0.0_f64);
    for (k1, omega, eff) in GRADED_CHAINS {
        let sys = graded_chain(k1);
        let modes = Modes::new(&sys).unwrap();
        let w = modes.frequencies();
        let natural = sys.natural_frequencies().unwrap();
        let e = modes.effective_mass(&[1.0; 10]).unwrap();
        let frac = modes.effective_mass_fraction(&[1.0; 10]).unwrap();
        for j in 0..10 {
            assert_eq!(w[j], natural[j], "k₁ = {k1}: Modes and natural_frequencies");
            let ew = (w[j].value() - omega[j]).abs() / omega[j];
            let ee = (e[j] - eff[j]).abs() / eff[j];
            let ef = (frac[j] - eff[j] / 10.0).abs() / (eff[j] / 10.0);
            worst = (worst.0.max(ew), worst.1.max(ee).max(ef));
            assert!(
                ew <= tol,
                "k₁ = {k1} mode {j}: ω {} vs {}",
                w[j].value(),
                omega[j]
            );
            assert!(
                ee <= tol && ef <= tol,
                "k₁ = {k1} mode {j}: Γ² {} vs {}",
                e[j],
                eff[j]
            );
        }
    }
    println!(
        "graded chains: worst ω rel {:.2e}, worst Γ² rel {:.2e}",
        worst.0, worst.1
    );
    // f32: the same chains (k₁ rounded to f32 moves ω₁ by < 1e-8 relative), every ω
    // within 64 n ε₃₂.
    for (k1, omega, _) in GRADED_CHAINS {
        let links: Vec<ChainLink<f32>> = (0..10)
            .map(|i| ChainLink {
                mass: 1.0,
                stiffness: if i == 0 { k1 as f32 } else { 1.0 },
                damping: 0.0,
            })
            .collect();
        let w = Modes::new(&MdofSystem::chain(&links).unwrap())
            .unwrap()
            .frequencies()
            .to_vec();
        for j in 0..10 {
            let e = (w[j].value() as f64 - omega[j]).abs() / omega[j];
            assert!(
                e <= 64.0 * 10.0 * f32::EPSILON as f64,
                "f32 k₁ = {k1} mode {j}: {e:e}"
            );
        }
    }
    // Downstream, the soft mode is elastic: the modal ground-motion history takes it
    // (it refused ω₁ = 0 as a rigid-body mode).
    use vibration::structures::{GroundMotion, modal_ground_motion_history};
    let sys = graded_chain(1e-16).with_modal_damping(&[0.05; 10]).unwrap();
    let model = vibration::modal::ModalModel::new(&sys).unwrap();
    let record = GroundMotion::new(0.01, vec![0.0, 1.0, 0.0, -1.0, 0.0]).unwrap();
    assert!(modal_ground_motion_history(&model, &[1.0; 10], &record, 10).is_ok());
}

/// The 40-element cantilever of [`Beam`](vibration::structures::Beam) (L = EI = ρA = 1):
/// `ω₁..ω₄` of its assembled matrices, from mpmath at 50 digits (`mp.eigsy` of
/// `L⁻¹ K L⁻ᵀ`, `M = L Lᵀ` by `mp.cholesky`, the matrices assembled in Python in the same
/// floating-point operations as `Beam::new`), rounded to 20 digits; `λmax/λmin ≈ 7.4e8`.
#[allow(clippy::excessive_precision)] // the 20 mpmath digits, as computed
const CANTILEVER_40: [f64; 4] = [
    3.516015280289178609,
    22.034494463398377533,
    61.697277974198162727,
    120.90239360261237629,
];

fn cantilever<T: Real>(elements: usize) -> MdofSystem<T> {
    use vibration::structures::{Beam, BeamProperties, BeamSupport};
    let p = BeamProperties {
        length: T::one(),
        flexural_rigidity: T::one(),
        mass_per_length: T::one(),
    };
    Beam::new(p, BeamSupport::Cantilever, elements)
        .unwrap()
        .into_system()
}

/// Issue 14 item 9: the low modes of a fine mesh. The tridiagonal QR solver's error is
/// `ε ω_max²`, 7.4e8 times `ε ω₁²` here (mode 1 lost ~1e-9); now each of the first four
/// is within 64 n ε relative. f32: a 16-element cantilever (1.3 % off on ω₁ before,
/// 5.1e-5 now) against the f64 modes of the same f32 matrices, within 64 n ε₃₂.
#[test]
fn cantilever_low_modes_are_relatively_accurate() {
    let sys = cantilever::<f64>(40);
    let w = Modes::new(&sys).unwrap().frequencies().to_vec();
    let tol = 64.0 * 80.0 * f64::EPSILON;
    for j in 0..4 {
        let e = (w[j].value() - CANTILEVER_40[j]).abs() / CANTILEVER_40[j];
        println!("cantilever 40 mode {j}: rel err {e:.2e}");
        assert!(
            e <= tol,
            "mode {j}: ω {} vs {}",
            w[j].value(),
            CANTILEVER_40[j]
        );
    }
    let s32 = cantilever::<f32>(16);
    let w32 = Modes::new(&s32).unwrap().frequencies().to_vec();
    let s64 = MdofSystem::new(
        s32.mass_matrix().map(|x| x as f64),
        DMatrix::zeros(32, 32),
        s32.stiffness_matrix().map(|x| x as f64),
    )
    .unwrap();
    let w64 = Modes::new(&s64).unwrap().frequencies().to_vec();
    for j in 0..4 {
        let e = (w32[j].value() as f64 - w64[j].value()).abs() / w64[j].value();
        println!("cantilever 16 f32 mode {j}: rel err {e:.2e}");
        assert!(e <= 64.0 * 32.0 * f32::EPSILON as f64, "f32 mode {j}");
    }
}

/// Issue 14 item 9: each effective mass (and the new per-mode fraction) relative to its
/// own 50-digit value on every shear-building row, not only relative to the total mass
/// (a mode with 1.5e-12 of the total lost 3.5e-10 of itself). The bound is what the
/// shapes allow: `8 n ε · max(1, max|φⱼ|/|φⱼ(ground floor)|) / min(1, relgapⱼ)`, with
/// `Γⱼ = φⱼ(0) k₁/ωⱼ²` for a high mode (its error the ground-floor component's, which is
/// normwise) and an eigenvector's error growing as `1/relgap`; measured ≤ 1.8 of
/// `n ε ·` that factor over the 40 rows, whose smallest fraction is 6e-19.
#[test]
fn effective_masses_are_accurate_relative_to_themselves() {
    let mut worst = 0.0_f64;
    for row in &rows("shear_building.jsonl") {
        let n = row["n"].as_u64().unwrap() as usize;
        let modes = Modes::new(&building::<f64>(row)).unwrap();
        let iota = vec![1.0; n];
        let eff = modes.effective_mass(&iota).unwrap();
        let frac = modes.effective_mass_fraction(&iota).unwrap();
        let (re, rf) = (
            list(row, "effective_mass"),
            list(row, "effective_mass_fraction"),
        );
        let w: Vec<f64> = modes.frequencies().iter().map(|w| w.value()).collect();
        for j in 0..n {
            let phi = modes.shape(j).unwrap();
            let spread = (phi.amax() / phi[0].abs()).max(1.0);
            let below = if j > 0 { w[j] / w[j - 1] - 1.0 } else { 1.0 };
            let above = if j + 1 < n {
                w[j + 1] / w[j] - 1.0
            } else {
                1.0
            };
            let scale = n as f64 * f64::EPSILON * spread / below.min(above).min(1.0);
            let (ee, ef) = (
                (eff[j] - re[j]).abs() / re[j],
                (frac[j] - rf[j]).abs() / rf[j],
            );
            worst = worst.max(ee / scale).max(ef / scale);
            assert!(
                ee <= 8.0 * scale && ef <= 8.0 * scale,
                "{} mode {j}: Γ² {} vs {} ({ee:.2e}, bound {:.2e})",
                row["id"],
                eff[j],
                re[j],
                8.0 * scale
            );
        }
    }
    println!("shear buildings: worst Γ² error relative to itself, over n ε·factor: {worst:.2}");
}

/// A free–free chain of three masses (no ground spring) at the scale (m, k), with mass-
/// proportional damping `C = αM`.
fn free_free(m: f64, k: f64, alpha: f64) -> MdofSystem<f64> {
    let links: Vec<ChainLink<f64>> = (0..3)
        .map(|i| ChainLink {
            mass: m,
            stiffness: if i == 0 { 0.0 } else { k },
            damping: 0.0,
        })
        .collect();
    MdofSystem::chain(&links)
        .unwrap()
        .with_rayleigh_damping(alpha, 0.0)
        .unwrap()
}

/// Issue 14 item 6: the rigid-body mode of a free–free system. Undamped, the state
/// matrix has the double eigenvalue 0 (`x = a + bt`), which the Schur iteration returned
/// as ±1.1e-16: one "mode" with ζ = −1, an unstable one. Now both are classified as
/// rigid-body (λ = 0 exactly, ζ = 0) at every scale, the elastic modes are not, and no
/// mode has ζ < 0. Damped (`C = αM`), the rigid-body mode is λ = 0 beside the decay
/// λ = −α of its velocity, an elastic (overdamped, ζ = 1) root. The undamped `Modes`
/// flag the same mode.
#[test]
fn rigid_body_modes_are_classified() {
    use vibration::modal::complex_modes;
    for (m, k) in [(1.0, 1.0), (1e3, 2e6), (1.0, 1e-6), (1e-2, 1e5), (7.0, 3.0)] {
        let cm = complex_modes(&free_free(m, k, 0.0)).unwrap();
        let rigid: Vec<_> = cm.iter().filter(|c| c.is_rigid_body()).collect();
        assert_eq!(rigid.len(), 2, "(m, k) = ({m}, {k}): {cm:?}");
        for c in &rigid {
            assert_eq!(c.eigenvalue().norm(), 0.0);
            assert_eq!(c.damping_ratio(), 0.0);
            // The shape is the rigid translation.
            for z in c.shape().iter() {
                assert!(
                    (z.re - 1.0).abs() < 1e-6 && z.im.abs() < 1e-6,
                    "{:?}",
                    c.shape()
                );
            }
        }
        let elastic: Vec<_> = cm.iter().filter(|c| !c.is_rigid_body()).collect();
        assert_eq!(elastic.len(), 2, "(m, k) = ({m}, {k})");
        for c in &elastic {
            // An undamped elastic mode's Re λ is rounding of either sign, |ζ| a multiple
            // of ε‖A‖/|λ|²; only a rigid-body mode was −1.
            assert!(
                c.damping_ratio().abs() <= 1e-12,
                "(m, k) = ({m}, {k}): {c:?}"
            );
        }
        let w = (k / m).sqrt();
        // A sanity check: the state-space Schur iteration is accurate in absolute terms
        // of its unbalanced A only (ω₁ measured 2e-10 off at (1e-2, 1e5), ‖A‖ = 2e7).
        let e = (elastic[0].natural_frequency().value() / w - 1.0).abs();
        assert!(e < 1e-8, "(m, k) = ({m}, {k}): {e:e}");
        let modes = Modes::new(&free_free(m, k, 0.0)).unwrap();
        assert!(modes.is_rigid_body(0).unwrap());
        assert!(!modes.is_rigid_body(1).unwrap() && !modes.is_rigid_body(2).unwrap());
        assert!(modes.is_rigid_body(3).is_err());
        // Damped: the rigid-body λ = 0 and the velocity decay λ = −α.
        let alpha = 0.1 * w;
        let cm = complex_modes(&free_free(m, k, alpha)).unwrap();
        assert_eq!(cm.iter().filter(|c| c.is_rigid_body()).count(), 1, "{cm:?}");
        assert!(cm.iter().all(|c| c.damping_ratio() >= -1e-12), "{cm:?}");
        assert!(
            cm.iter()
                .any(|c| (c.eigenvalue().re / -alpha - 1.0).abs() < 1e-8 && !c.is_rigid_body())
        );
    }
    // Free–free systems given by their matrices, whose Cholesky factorisation may
    // succeed by rounding (entries not exact in binary): still rigid-body.
    for k in [0.1, 0.3, 0.7, 1.1, 3.3, 7e-3, 0.123456789] {
        let kk = DMatrix::from_row_slice(3, 3, &[k, -k, 0.0, -k, 2.0 * k, -k, 0.0, -k, k]);
        let mm =
            DMatrix::from_diagonal(&vibration::nalgebra::DVector::from_vec(vec![1.3, 0.7, 2.9]));
        let sys = MdofSystem::new(mm, DMatrix::zeros(3, 3), kk).unwrap();
        let modes = Modes::new(&sys).unwrap();
        assert!(
            modes.is_rigid_body(0).unwrap(),
            "k = {k}: {:?}",
            modes.frequencies()
        );
        assert!(!modes.is_rigid_body(1).unwrap());
    }
    // A chain whose soft spring is 1e-16 of the others is not rigid: ω₁ = 3.16e-9.
    let modes = Modes::new(&graded_chain(1e-16)).unwrap();
    assert!(!modes.is_rigid_body(0).unwrap());
}

/// Issue 14 item 10: a tiny FRF entry. Twenty unit masses, the first ten springs 1e8 and
/// the others 1, `C = 1e-6 K`, at ω = 12247 rad/s: `H₁₉,₀` is 4.3e-90, computed with
/// mpmath at 60 digits (`mp.lu_solve` of `Z(ω)` assembled from the exact links). The
/// banded direct solve gets it to 1e-12 relative; the modal sum is accurate normwise
/// only, to a few `n ε max|H|` (it came back as 1e-33-sized rounding), as its docs say.
#[test]
#[allow(clippy::excessive_precision)] // the 20 mpmath digits, as computed
fn modal_frf_is_normwise_accurate_the_direct_one_here_componentwise() {
    use vibration::frequency::Frf;
    use vibration::modal::ModalModel;
    use vibration::num_complex::Complex;
    let links: Vec<ChainLink<f64>> = (0..20)
        .map(|i| ChainLink {
            mass: 1.0,
            stiffness: if i < 10 { 1e8 } else { 1.0 },
            damping: 0.0,
        })
        .collect();
    let sys = MdofSystem::chain(&links)
        .unwrap()
        .with_rayleigh_damping(0.0, 1e-6)
        .unwrap();
    let w = 12247.0;
    let exact = Complex::new(4.3331113095032665689e-90, -8.6942841937312869537e-91);
    let frf = Frf::new(&sys).unwrap();
    let direct = frf.entry(19, 0, w).unwrap();
    assert!((direct - exact).norm() <= 1e-12 * exact.norm(), "{direct}");
    let h = frf.matrix(w).unwrap();
    let big = h.iter().fold(0.0_f64, |b, z| b.max(z.norm()));
    let modal = ModalModel::new(&sys)
        .unwrap()
        .frf_entry(19, 0, w, 20, Residual::Omitted)
        .unwrap();
    let err = (modal - exact).norm();
    println!(
        "modal H(19,0) = {modal:e}: error / max|H| = {:.2e}",
        err / big
    );
    assert!(err <= 64.0 * 20.0 * f64::EPSILON * big, "{modal}");
}
