//! Modal analysis against the independent 50-digit shear-building data (every row:
//! frequencies, participation, effective masses), against exact chain results, and by
//! properties over random systems.

use serde_json::Value;
use vibration::modal::{Modes, Rayleigh, is_classically_damped};
use vibration::nalgebra::DMatrix;
use vibration::{ChainLink, MdofSystem, Real, SecondOrderSystem};

fn rows(file: &str) -> Vec<Value> {
    let path = format!("{}/tests/data/reference/{file}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    text.lines()
        .filter(|l| !l.trim().is_empty())
        .map(|l| serde_json::from_str(l).expect("valid JSON line"))
        .collect()
}

fn list(row: &Value, key: &str) -> Vec<f64> {
    row[key]
        .as_array()
        .unwrap_or_else(|| panic!("{key}"))
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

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
        let hz = modes.frequencies_hz();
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
        (2usize..=12).prop_flat_map(|n| {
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
            sys.mass().map(|x| x.to_f64()),
            sys.stiffness().map(|x| x.to_f64()),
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
        #![proptest_config(ProptestConfig::with_cases(64))]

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
