#![allow(clippy::excessive_precision)]
//! Strongly graded systems (entries over hundreds of orders of magnitude, soft springs
//! beside stiff ones): relatively accurate modes from the element path, the rigid-body
//! classification, complex modes under a change of units, `Rayleigh::fit` at close
//! frequencies, effective masses at a subnormal ω². The cases still open are
//! `#[ignore]`, each with the reason; the timing comparison with nalgebra's symmetric
//! eigensolver is `#[ignore]` too.
//! References: mpmath at 200 digits on the exact f64 entries, or closed forms stated at
//! each test.
use nalgebra::DMatrix;
use vibration::modal::{Modes, Rayleigh, complex_modes};
use vibration::{ChainLink, MassSpringDamper, MdofSystem, SecondOrderSystem};

fn chain(m: &[f64], k: &[f64]) -> MdofSystem<f64> {
    let links: Vec<_> = m
        .iter()
        .zip(k)
        .map(|(&mass, &stiffness)| ChainLink {
            mass,
            stiffness,
            damping: 0.0,
        })
        .collect();
    MdofSystem::chain(&links).unwrap()
}

fn from_mk(m: DMatrix<f64>, k: DMatrix<f64>) -> MdofSystem<f64> {
    let n = m.nrows();
    MdofSystem::new(m, DMatrix::zeros(n, n), k).unwrap()
}

fn rel(a: f64, b: f64) -> f64 {
    ((a - b) / b).abs()
}

/// Two unit masses, ground spring k₁, coupling k₂ ≫ k₁: λ₁ = 2k₁k₂/(k₁+2k₂+√((k₁+2k₂)²−4k₁k₂))
/// = k₁/2 to far below one ulp when k₁/k₂ < 1e-300. The element path scales each kⱼ by
/// 2^(−s) (s from max|K|) before its square root: k₁·2^(−s) underflows to 0 (the column
/// then counts as "zero element", the QR path runs and returns ω₁ = 0, classed rigid) or
/// to a subnormal (its square root keeps ~10 bits).
#[test]
#[ignore = "known defect: an element's scaled stiffness underflows to 0 (k = 1e-305 next to 1e30) and the mode is taken as rigid"]
fn element_scaling_keeps_a_soft_spring_beside_a_stiff_one() {
    // k₁ 2^-s → 0: ω₁ = 0 and "rigid body" for a fully elastic chain.
    let s = chain(&[1.0, 1.0], &[1e-305, 1e30]);
    let m = Modes::new(&s).unwrap();
    let w1 = m.frequencies()[0].value();
    let want = (0.5e-305f64).sqrt();
    assert!(
        !m.is_rigid_body(0).unwrap() && rel(w1, want) < 1e-14,
        "k = [1e-305, 1e30]: ω₁ = {w1:e} (rigid {:?}), want {want:e}",
        m.is_rigid_body(0)
    );
    // Heavy masses: ω₁ = √(k₁/(2m)) = 7.07e-301 is a normal number.
    let s = chain(&[1e300, 1e300], &[1e-300, 1e300]);
    let w1 = s.natural_frequencies().unwrap()[0].value();
    let want = (0.5e-300f64).sqrt() * 1e-150;
    assert!(
        rel(w1, want) < 1e-14,
        "m = 1e300: ω₁ = {w1:e}, want {want:e}"
    );
}

#[test]
#[ignore = "known defect: an element's scaled stiffness lands in the subnormals (k = 1e-290 next to 1e30) and its square root keeps ~10 bits"]
fn element_scaling_keeps_the_digits_of_a_subnormal_scaled_spring() {
    // k₁ 2^-s lands in the subnormals: no fallback, ω₁ silently off.
    let s = chain(&[1.0, 1.0], &[1e-290, 1e30]);
    let w1 = Modes::new(&s).unwrap().frequencies()[0].value();
    let want = (0.5e-290f64).sqrt();
    assert!(
        rel(w1, want) < 1e-14,
        "ω₁ = {w1:e}, want {want:e}, rel {:.1e}",
        rel(w1, want)
    );
}

/// K = D A D, A = 0.7 I + 0.3 11ᵀ (κ(A) ≈ 2.5), D = diag(10^(−8i)), i = 0..4, M = I: positive
/// definite, every eigenvalue determined to a few ε relative to itself by the stored
/// entries (Demmel–Veselić). The Jacobi path is refused because λ₁/λ_max ≈ 8e-65 is below
/// the floor (n ε)² on the Rayleigh quotients, so the QR path runs: ω₁ = 1.2326e-32
/// against 9.0029e-33 (37 %), and four elastic modes are `is_rigid_body`, although its
/// doc says "When K is positive definite no mode is rigid-body".
#[test]
#[ignore = "known defect: a graded positive definite K given without elements falls to the QR path through the Rayleigh-quotient floor"]
fn graded_pd_stiffness_without_elements_keeps_its_low_mode() {
    let n = 5;
    let d: Vec<f64> = (0..n).map(|i| 10f64.powi(-8 * i as i32)).collect();
    let k = DMatrix::from_fn(n, n, |i, j| (if i == j { 1.0 } else { 0.3 }) * d[i] * d[j]);
    let modes = Modes::new(&from_mk(DMatrix::identity(n, n), k)).unwrap();
    // mpmath, 200 digits, on the stored entries.
    let reference = [
        9.002923501782482151e-33,
        9.1172912644052358744e-25,
        9.2819096178451418329e-17,
        9.5393920141694570168e-9,
        1.0000000000000000045,
    ];
    let w = modes.frequencies();
    let rigid: Vec<bool> = (0..n).map(|j| modes.is_rigid_body(j).unwrap()).collect();
    for j in 0..n {
        assert!(
            rel(w[j].value(), reference[j]) < 1e-12 && !rigid[j],
            "mode {j}: ω = {:e} vs {:e}, rigid flags {rigid:?}",
            w[j].value(),
            reference[j]
        );
    }
}

/// A one-DOF oscillator m = 1, k = 1e-20 (ω = 1e-10 rad/s; the same system as m = k = 1
/// with time in units of 1e10 s) has two elastic complex modes λ = ±1e-10 i, to 1e-10
/// relative, not two rigid-body modes λ = 0: the rigid-body test must be relative to the
/// system's own time scale, not absolute in the state matrix (whose ‖A‖ ≥ 1 from its
/// identity block). Same with damping (m = 1, c = 1e-12, k = 1e-14).
#[test]
fn complex_modes_of_a_soft_sdof_are_elastic() {
    for (c, k) in [(0.0, 1e-20), (1e-12, 1e-14)] {
        let s = MassSpringDamper::new(1.0f64, c, k).unwrap();
        let cm = complex_modes(&s).unwrap();
        let wn = k.sqrt();
        assert!(
            cm.iter().all(|m| !m.is_rigid_body())
                && cm
                    .iter()
                    .all(|m| rel(m.natural_frequency().value(), wn) < 1e-10),
            "c = {c:e}, k = {k:e}: {:?}",
            cm.iter()
                .map(|m| (m.is_rigid_body(), m.eigenvalue()))
                .collect::<Vec<_>>()
        );
    }
}

/// Equal targets ζ₁ = ζ₂ = ζ at close frequencies: exactly α = 2ζω₁ω₂/(ω₁+ω₂),
/// β = 2ζ/(ω₁+ω₂), to 1e-12 in f64 at ω₂ = 1 + 1e-10 and 1 + 2ε, and to 1e-5 in f32 at
/// 1 + ε₃₂. Forming ζ₁ − ζ₂r with r = ω₁/ω₂ rounded cancels to the rounding of ζ₂r
/// (relative error ≈ ε/(1 − r): 25 % at 1 + ε); (ζ₁ − ζ₂) + ζ₂(1 − r) with the exact
/// 1 − r = (ω₂ − ω₁)/ω₂ does not.
#[test]
fn rayleigh_fit_at_close_frequencies_does_not_cancel() {
    let z = 0.05f64;
    for w2 in [1.0 + 1e-10, 1.0 + 2.0 * f64::EPSILON] {
        let r = Rayleigh::fit(1.0, z, w2, z).unwrap();
        let (a, b) = (2.0 * z * w2 / (1.0 + w2), 2.0 * z / (1.0 + w2));
        assert!(
            rel(r.alpha, a) < 1e-12 && rel(r.beta, b) < 1e-12,
            "f64 ω₂ = {w2:e}: α = {:e}, β = {:e}; want {a:e}, {b:e} (rel {:.1e})",
            r.alpha,
            r.beta,
            rel(r.alpha, a)
        );
    }
    let (w1, w2, z) = (1.0f32, 1.0f32 + f32::EPSILON, 0.05f32);
    let r = Rayleigh::fit(w1, z, w2, z).unwrap();
    let (w1d, w2d, zd) = (w1 as f64, w2 as f64, z as f64);
    let (a, b) = (2.0 * zd * w1d * w2d / (w1d + w2d), 2.0 * zd / (w1d + w2d));
    assert!(
        rel(r.alpha as f64, a) < 1e-5 && rel(r.beta as f64, b) < 1e-5,
        "f32: α = {}, β = {}; want {a}, {b}",
        r.alpha,
        r.beta
    );
}

/// Effective masses scale exactly with the masses and not at all with a common factor of
/// the springs (φ√m and Γ²/m are invariant). Three-mass chain, m = 1e20, k = 1e-295 (every
/// input and ω ≈ 3e-158 normal, ω² ≈ 1e-315 subnormal): mode 2's effective-mass fraction
/// is 1.7e-10 off the unit chain's; with k = 1e-320, 6e-4 off. Mechanism: `participation`
/// takes φᵀ(Kι)/ω² for the upper modes with ω² stored as ω·ω and K ι unscaled, both in the
/// subnormal range.
#[test]
#[ignore = "known defect: Γ = φᵀ(Kι)/ω² with ω² subnormal loses digits"]
fn effective_masses_at_a_subnormal_omega_squared() {
    let unit = Modes::new(&chain(&[1.0; 3], &[1.0; 3]))
        .unwrap()
        .effective_mass_fraction(&[1.0; 3])
        .unwrap();
    for (m, k) in [(1e20, 1e-295), (1.0, 1e-320)] {
        let f = Modes::new(&chain(&[m; 3], &[k; 3]))
            .unwrap()
            .effective_mass_fraction(&[1.0; 3])
            .unwrap();
        for j in 0..3 {
            assert!(
                rel(f[j], unit[j]) < 1e-12,
                "m = {m:e}, k = {k:e}, mode {j}: fraction {:e} vs {:e}",
                f[j],
                unit[j]
            );
        }
    }
}

/// One rigid-body mode plus a soft spring: masses 1, links k = [0, k₂, 1, 1] (the chain is
/// free at the ground; its elements are known, the rigid mode is exactly 1). The zero
/// element sends the whole problem to the QR path (error ε ω_max²), so the soft elastic
/// mode is only absolutely accurate: k₂ = 1e-10, ω₂ = 1.1547005383471765e-5 (mpmath) is
/// returned 1.6e-7 off; k₂ = 1e-14, ω₂ = 1.1547005383792483e-7 is 1.1e-4 off and
/// `is_rigid_body(1)` is true. Documented for K singular, but the soft mode is
/// well determined by the elements (deflating the known null vector, or Jacobi on the
/// n − 1 nonzero elements, would keep it).
#[test]
#[ignore = "known defect: a free–free chain (K singular) takes the QR path, absolutely accurate only, though its elements determine the soft mode"]
fn free_free_chain_soft_mode_relatively_accurate() {
    for (k2, want) in [
        (1e-10, 1.1547005383471765351e-5),
        (1e-14, 1.1547005383792483208e-7),
    ] {
        let m = Modes::new(&chain(&[1.0; 4], &[0.0, k2, 1.0, 1.0])).unwrap();
        let w = m.frequencies()[1].value();
        assert!(
            m.is_rigid_body(0).unwrap() && !m.is_rigid_body(1).unwrap() && rel(w, want) < 1e-12,
            "k₂ = {k2:e}: ω₂ = {w:e} vs {want:e} (rel {:.1e}), rigid(1) = {:?}",
            rel(w, want),
            m.is_rigid_body(1)
        );
    }
}

/// A 3-mass chain with ζ ≈ 0.2–0.9 at m = 10^(−e) kg, k = 10^e N/m, c = 1 N·s/m is the
/// m = k = c = 1 chain with time in units of 10^(−e) s: its eigenvalues are exactly 10^e
/// times the unit chain's, its damping ratios the same. `complex_modes` follows to 1e-10
/// (frequencies relative, damping ratios absolute) at e = 5 and 10, rigid-body modes
/// included (the free–free version, k₁ = 0), although the unbalanced state matrix
/// [[0, I], [−M⁻¹K, −M⁻¹C]] has entries 1 and 10^(2e).
#[test]
fn complex_modes_are_invariant_under_a_change_of_time_unit() {
    let build = |e: i32, k0: f64| {
        let (m, k) = (10f64.powi(-e), 10f64.powi(e));
        let links = [
            ChainLink {
                mass: m,
                stiffness: k * k0,
                damping: k0,
            },
            ChainLink {
                mass: m,
                stiffness: k,
                damping: 1.0,
            },
            ChainLink {
                mass: m,
                stiffness: k,
                damping: 1.0,
            },
        ];
        MdofSystem::chain(&links).unwrap()
    };
    for k0 in [1.0, 0.0] {
        let unit: Vec<(bool, f64, f64)> = complex_modes(&build(0, k0))
            .unwrap()
            .iter()
            .map(|c| {
                (
                    c.is_rigid_body(),
                    c.natural_frequency().value(),
                    c.damping_ratio(),
                )
            })
            .collect();
        for e in [5, 10] {
            let got: Vec<(bool, f64, f64)> = complex_modes(&build(e, k0))
                .unwrap()
                .iter()
                .map(|c| {
                    (
                        c.is_rigid_body(),
                        c.natural_frequency().value() / 10f64.powi(e),
                        c.damping_ratio(),
                    )
                })
                .collect();
            let ok = got.len() == unit.len()
                && got.iter().zip(&unit).all(|(g, u)| {
                    g.0 == u.0
                        && (g.1 - u.1).abs() <= 1e-10 * u.1.max(1e-300)
                        && (g.2 - u.2).abs() <= 1e-10
                });
            assert!(
                ok,
                "k₁ factor {k0}, e = {e}: got (rigid, ω/10^e, ζ) {got:?}\n want {unit:?}"
            );
        }
    }
}

/// Graded chains against 50-digit references: a soft top link (ω₁ = 1.0000e-8) is
/// elastic; modal or Rayleigh damping keeps the links (the same ω₁ bit for bit); a
/// free–free damped pair has two rigid-body λ = 0.
#[test]
fn graded_chains_with_and_without_damping() {
    let ones = |n| vec![1.0; n];
    // Contrast at the top: the last link 1e-16, ω₁ = 1.0000e-8 (mpmath 9.9999999999999999e-9…).
    let mut k = ones(10);
    k[9] = 1e-16;
    let m = Modes::new(&chain(&ones(10), &k)).unwrap();
    assert!(!m.is_rigid_body(0).unwrap());
    // With damping added the links are kept: the same ω₁ bit for bit.
    let mut k = ones(6);
    k[0] = 1e-16;
    let c = chain(&ones(6), &k);
    let w0 = Modes::new(&c).unwrap().frequencies()[0].value();
    let a = Modes::new(&c.clone().with_modal_damping(&[0.02; 6]).unwrap())
        .unwrap()
        .frequencies()[0]
        .value();
    let b = Modes::new(&c.with_rayleigh_damping(0.0, 1e-3).unwrap())
        .unwrap()
        .frequencies()[0]
        .value();
    assert!(w0 == a && w0 == b);
    // Free–free damped pair: two rigid-body λ = 0, the elastic mode exact.
    let links = [
        ChainLink {
            mass: 1e-6,
            stiffness: 0.0,
            damping: 0.0,
        },
        ChainLink {
            mass: 1e-6,
            stiffness: 1e6,
            damping: 1e-2,
        },
    ];
    let cm = complex_modes(&MdofSystem::chain(&links).unwrap()).unwrap();
    assert_eq!(cm.iter().filter(|c| c.is_rigid_body()).count(), 2);
}

/// Timing (release, `--ignored --nocapture`): Modes::new against nalgebra's
/// SymmetricEigen (a QR path) on the same matrices.
#[test]
#[ignore]
fn bench_modes_vs_symmetric_eigen() {
    use std::time::Instant;
    for n in [100usize, 400] {
        let mut k = vec![1.0; n];
        k[0] = 1e-12;
        let c = chain(&vec![1.0; n], &k);
        let dense = from_mk(c.mass_matrix(), c.stiffness_matrix());
        let reps = if n == 100 { 5 } else { 1 };
        let t = Instant::now();
        for _ in 0..reps {
            std::hint::black_box(Modes::new(&c).unwrap());
        }
        let t_chain = t.elapsed().as_secs_f64() / reps as f64;
        let t = Instant::now();
        for _ in 0..reps {
            std::hint::black_box(Modes::new(&dense).unwrap());
        }
        let t_dense = t.elapsed().as_secs_f64() / reps as f64;
        let t = Instant::now();
        for _ in 0..reps {
            let l = c.mass_matrix().cholesky().unwrap().l();
            let y = l.solve_lower_triangular(&c.stiffness_matrix()).unwrap();
            let a = l.solve_lower_triangular(&y.transpose()).unwrap();
            std::hint::black_box(nalgebra::SymmetricEigen::new((&a + a.transpose()) * 0.5));
        }
        let t_qr = t.elapsed().as_secs_f64() / reps as f64;
        println!(
            "n={n}: chain {t_chain:.4}s ({:.1}x), dense-K {t_dense:.4}s ({:.1}x), SymmetricEigen {t_qr:.4}s",
            t_chain / t_qr,
            t_dense / t_qr
        );
    }
}
