//! The structure builders against exact results: fixed–fixed and fixed–free chains, the
//! shear-building reference rows (natural frequencies), Euler–Bernoulli beam elements
//! converging at their known rate O(ℓ⁴), and Den Hartog's tuned mass damper.

use serde_json::Value;
use std::f64::consts::PI;
use vibration::frequency::Frf;
use vibration::structures::{
    Beam, BeamProperties, BeamSupport, BuildingDamping, DenHartog, ShearBuilding, Spring, Storey,
    TunedMassDamper, fixed_fixed_chain, uniform_fixed_fixed_chain,
};
use vibration::{ChainLink, MassSpringDamper, Real, SecondOrderSystem};

fn chains<T: Real>(tol: f64) {
    for &n in &[1usize, 2, 7, 40] {
        let (m, k) = (T::lit(2.5), T::lit(4.0e3));
        let w = uniform_fixed_fixed_chain(n, m, T::zero(), k)
            .unwrap()
            .natural_frequencies()
            .unwrap();
        let free = ShearBuilding::uniform(n, m, k, BuildingDamping::None)
            .unwrap()
            .natural_frequencies()
            .unwrap();
        let w0 = (4.0e3_f64 / 2.5).sqrt();
        for j in 1..=n {
            let exact = 2.0 * w0 * (j as f64 * PI / (2.0 * (n + 1) as f64)).sin();
            let got = w[j - 1].value().to_f64();
            assert!(
                (got / exact - 1.0).abs() < tol,
                "fixed–fixed n {n} j {j}: {got} vs {exact}"
            );
            let exact = 2.0 * w0 * ((2 * j - 1) as f64 * PI / (2.0 * (2 * n + 1) as f64)).sin();
            let got = free[j - 1].value().to_f64();
            assert!(
                (got / exact - 1.0).abs() < tol,
                "fixed–free n {n} j {j}: {got} vs {exact}"
            );
        }
    }
}

/// `ωⱼ = 2√(k/m) sin(jπ/(2(n+1)))` (fixed–fixed) and `2√(k/m) sin((2j−1)π/(2(2n+1)))`
/// (fixed–free), up to n = 40: a backward-stable symmetric eigensolver gives
/// `O(n·u·ω_max)` absolute, so relative `64·n·u·ω_max/ω₁ ≈ 64·n²·u`: 1e-10 (f64) and
/// 2e-3 (f32) cover n = 40.
#[test]
fn chain_frequencies_exact() {
    chains::<f64>(1e-10);
    chains::<f32>(2e-3);
}

#[test]
fn fixed_fixed_chain_matrices_and_errors() {
    let l = ChainLink {
        mass: 1.0,
        stiffness: 3.0,
        damping: 0.1,
    };
    let c = fixed_fixed_chain(
        &[l, l],
        Spring {
            stiffness: 5.0,
            damping: 0.2,
        },
    )
    .unwrap();
    assert_eq!(c.stiffness()[(1, 1)], 8.0);
    assert_eq!(c.damping()[(1, 1)], 0.30000000000000004);
    assert_eq!(c.stiffness()[(0, 1)], -3.0);
    assert!(
        fixed_fixed_chain(
            &[],
            Spring {
                stiffness: 1.0,
                damping: 0.0
            }
        )
        .is_err()
    );
    assert!(
        fixed_fixed_chain(
            &[l],
            Spring {
                stiffness: -1.0,
                damping: 0.0
            }
        )
        .is_err()
    );
}

/// Every shear-building reference row: natural frequencies of the builder within the
/// row's `tol_strict.omega_rel` (64·n·u) relative to the largest frequency.
#[test]
fn shear_building_reference_frequencies() {
    let path = format!(
        "{}/tests/data/reference/shear_building.jsonl",
        env!("CARGO_MANIFEST_DIR")
    );
    let text = std::fs::read_to_string(path).unwrap();
    let mut worst = 0.0_f64;
    let mut count = 0;
    for line in text.lines().filter(|l| !l.trim().is_empty()) {
        let row: Value = serde_json::from_str(line).unwrap();
        let get = |k: &str| -> Vec<f64> {
            row[k]
                .as_array()
                .unwrap()
                .iter()
                .map(|x| x.as_f64().unwrap())
                .collect()
        };
        let (m, k, omega) = (get("floor_masses"), get("storey_stiffness"), get("omega"));
        let storeys: Vec<Storey<f64>> = m
            .iter()
            .zip(&k)
            .map(|(&mass, &stiffness)| Storey { mass, stiffness })
            .collect();
        let b = ShearBuilding::new(&storeys, BuildingDamping::None).unwrap();
        assert_eq!(b.total_mass(), row["total_mass"].as_f64().unwrap());
        let w = b.natural_frequencies().unwrap();
        let tol = row["tol_strict"]["omega_rel"].as_f64().unwrap();
        let wmax = omega.last().copied().unwrap();
        for (got, want) in w.iter().zip(&omega) {
            let e = (got.value() - want).abs() / wmax;
            assert!(
                e <= tol,
                "{}: {} vs {want}: {e:e} > {tol:e}",
                row["id"],
                got.value()
            );
            worst = worst.max(e / tol);
        }
        count += 1;
    }
    println!("shear_building: {count} rows, worst frequency err/tol_strict {worst:.3}");
    assert_eq!(count, 40);
}

fn beam_errors(support: BeamSupport, meshes: &[usize], modes: usize) -> Vec<Vec<f64>> {
    let p = BeamProperties {
        length: 30.0_f64,
        flexural_rigidity: 1.5e9,
        mass_per_length: 2e3,
    };
    meshes
        .iter()
        .map(|&n| {
            let b = Beam::new(p, support, n).unwrap();
            let w = b.natural_frequencies().unwrap();
            let exact = b.exact_frequencies(modes).unwrap();
            (0..modes)
                .map(|j| w[j].value() / exact[j].value() - 1.0)
                .collect()
        })
        .collect()
}

/// Hermite cubic elements with consistent mass: frequencies converge from above with
/// relative error O(ℓ⁴), so halving ℓ divides the error by 16 (observed order in
/// [3.8, 4.2] once the mode is resolved, `j ≤ N/4`).
#[test]
#[allow(clippy::needless_range_loop)]
fn beam_converges_at_fourth_order() {
    for support in [
        BeamSupport::SimplySupported,
        BeamSupport::Cantilever,
        BeamSupport::Clamped,
    ] {
        let meshes = [8, 16, 32];
        let e = beam_errors(support, &meshes, 3);
        for j in 0..3 {
            for ei in &e {
                assert!(ei[j] > 0.0, "{support:?} mode {}: from above", j + 1);
            }
            let rates: Vec<f64> = (0..meshes.len() - 1)
                .map(|i| (e[i][j] / e[i + 1][j]).log2())
                .collect();
            println!(
                "{support:?} mode {}: rel. errors {:.2e} {:.2e} {:.2e}, observed orders {:.3} {:.3}",
                j + 1,
                e[0][j],
                e[1][j],
                e[2][j],
                rates[0],
                rates[1]
            );
            assert!(
                (rates[1] - 4.0).abs() < 0.2,
                "{support:?} mode {}: {rates:?}",
                j + 1
            );
        }
    }
    // f32: the same mesh as in f64, up to the eigensolver's accuracy. A backward-stable
    // symmetric eigensolver errs by about u·λ_max in every eigenvalue, so the lowest
    // frequency's relative error is about ½·u·(ω_max/ω₁)²: for a fine beam mesh that is
    // large in f32 (16 elements: (ω_max/ω₁)² ≈ 2e6, so a few percent), which is the
    // conditioning of the problem, not of the element (measured 1.3e-2 at 16 elements).
    // Checked at u₃₂·(ω_max/ω₁)² (measured: about 0.12 of it) on coarse meshes.
    for &ne in &[4usize, 8] {
        let p32 = BeamProperties {
            length: 2.0_f32,
            flexural_rigidity: 50.0,
            mass_per_length: 3.0,
        };
        let p64 = BeamProperties {
            length: 2.0_f64,
            flexural_rigidity: 50.0,
            mass_per_length: 3.0,
        };
        let w32 = Beam::new(p32, BeamSupport::Cantilever, ne)
            .unwrap()
            .natural_frequencies()
            .unwrap();
        let w64 = Beam::new(p64, BeamSupport::Cantilever, ne)
            .unwrap()
            .natural_frequencies()
            .unwrap();
        let spread = (w64[w64.len() - 1].value() / w64[0].value()).powi(2);
        let tol = (f32::EPSILON as f64 / 2.0) * spread;
        let err = (w32[0].value() as f64 / w64[0].value() - 1.0).abs();
        println!(
            "f32 cantilever, {ne} elements: first-frequency error {err:.1e}, (ω_max/ω₁)² = {spread:.1e}, tol {tol:.1e}"
        );
        assert!(err < tol);
    }
}

#[test]
fn beam_support_roots() {
    // Published βL to 13 digits (Blevins, Formulas for Natural Frequency and Mode Shape).
    let cant = [
        1.875104068712,
        4.694091132974,
        7.854757438238,
        10.995540734875,
    ];
    let clamped = [4.730040744863, 7.853204624096, 10.995607838002];
    for (j, &b) in cant.iter().enumerate() {
        let got: f64 = BeamSupport::Cantilever.beta_l(j + 1).unwrap();
        assert!((got - b).abs() < 1e-11, "{got}");
    }
    for (j, &b) in clamped.iter().enumerate() {
        let got: f64 = BeamSupport::Clamped.beta_l(j + 1).unwrap();
        assert!((got - b).abs() < 1e-11, "{got}");
    }
    // High modes: cos x cosh x = −1 at (2j−1)π/2 to rounding.
    let b40: f64 = BeamSupport::Cantilever.beta_l(40).unwrap();
    assert!((b40 - 39.5 * PI).abs() < 1e-12);
}

/// Den Hartog: with the optimal frequency ratio and damping, the primary's receptance has
/// two nearly equal peaks close to the fixed-point height `√(1 + 2/μ)·F₀/k`, far below
/// the undamped primary's resonance, and a mistuned damper breaks the balance.
#[test]
fn den_hartog_balances_the_two_peaks() {
    let (m, k) = (1.0e3_f64, 4.0e5);
    let primary = MassSpringDamper::new(m, 0.0, k).unwrap();
    let wp = (k / m).sqrt();
    for &mu in &[0.02, 0.05, 0.1] {
        let tmd = TunedMassDamper::den_hartog(mu, m, wp).unwrap();
        let sys = tmd.attach_to_sdof(&primary).unwrap();
        let frf = Frf::new(&sys).unwrap();
        let peaks = frf.peaks(0, 0, 0.5 * wp, 1.5 * wp, 2000).unwrap();
        assert_eq!(peaks.len(), 2, "μ {mu}");
        let (h1, h2) = (peaks[0].magnitude * k, peaks[1].magnitude * k);
        let fixed = DenHartog::new(mu).unwrap().peak_amplification();
        println!(
            "μ = {mu}: peaks {h1:.3} and {h2:.3} × static, fixed points {fixed:.3}, ratio {:.4}",
            h1 / h2
        );
        // Den Hartog's ζ is the average of the two ratios that make each fixed point a
        // maximum, so the peaks differ slightly (by ~1–3 % here) and exceed the fixed points a little.
        assert!((h1 / h2 - 1.0).abs() < 0.05, "μ {mu}");
        assert!(h1.max(h2) > fixed && h1.max(h2) < 1.05 * fixed, "μ {mu}");
        // Mistuned by 10 % in frequency: the peaks lose their balance and the worst one
        // rises well above the optimum.
        let bad = TunedMassDamper::new(tmd.mass(), tmd.damping(), tmd.stiffness() * 1.21).unwrap();
        let frf = Frf::new(&bad.attach_to_sdof(&primary).unwrap()).unwrap();
        let p = frf.peaks(0, 0, 0.5 * wp, 1.5 * wp, 2000).unwrap();
        let worst = p.iter().fold(0.0_f64, |m, q| m.max(q.magnitude * k));
        assert!(worst > 1.2 * h1.max(h2), "mistuned μ {mu}: {worst}");
    }
}

/// A damper on the roof of a building: one more coordinate, influence 1, total mass
/// grown by the damper, and a fundamental mode split in two around the tuned frequency.
#[test]
fn damper_on_a_building_floor() {
    let b = ShearBuilding::uniform(
        10,
        2e5_f64,
        3e8,
        BuildingDamping::Rayleigh {
            alpha: 0.2,
            beta: 2e-3,
        },
    )
    .unwrap();
    let w = b.natural_frequencies().unwrap();
    // First-mode mass for a shape scaled to 1 at the roof, from the exact chain mode
    // φᵢ = sin((2·1−1)π(i+1)/(2n+1)) normalised at the roof.
    let n = 10usize;
    let phi: Vec<f64> = (1..=n)
        .map(|i| ((i as f64) * PI / (2 * n + 1) as f64).sin())
        .collect();
    let roof = phi[n - 1];
    let modal_mass: f64 = phi.iter().map(|p| 2e5 * (p / roof).powi(2)).sum();
    let tmd = TunedMassDamper::den_hartog(0.03, modal_mass, w[0]).unwrap();
    let with = b.with_tuned_mass_damper(n - 1, tmd).unwrap();
    assert_eq!(with.dof(), 11);
    assert_eq!(with.influence().len(), 11);
    assert!((with.total_mass() - (2e6 + tmd.mass())).abs() < 1e-6);
    let w2 = with.natural_frequencies().unwrap();
    assert!(w2[0].value() < w[0].value() && w2[1].value() > w[0].value());
    assert!(w2[1].value() < w[1].value());
    // The earthquake load includes the damper's mass.
    assert_eq!(with.earthquake_load(1.0)[10], -tmd.mass());
}
