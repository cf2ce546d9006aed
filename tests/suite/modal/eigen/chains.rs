#![allow(clippy::needless_range_loop)]

//! Random chains: dqds against the dense (one-sided Jacobi) path of the same matrices,
//! single against double precision, and a change of units by powers of two.
use super::{chain, dense_chain, omega, rel};
use crate::common;
use nalgebra::DMatrix;
use proptest::prelude::*;
use vibration::MdofSystem;
use vibration::modal::Modes;

/// `10^u` for `u` uniform in `[lo, hi]`, rounded to an 11-bit significand: the sum of
/// two such numbers within a ratio of 2^40 (1e12 ≈ 2^39.9) is exact in f64, so the
/// assembled `Kᵢᵢ = kᵢ + kᵢ₊₁` is exactly `B diag(k) Bᵀ` and both paths solve the same
/// problem.
fn log_uniform(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
    (lo..=hi).prop_map(|u| {
        let x = 10f64.powf(u);
        let e = x.log2().floor() as i32;
        let scale = 2f64.powi(10 - e);
        (x * scale).round() / scale
    })
}

fn links(max: usize) -> impl Strategy<Value = (Vec<f64>, Vec<f64>)> {
    (1..=max).prop_flat_map(|n| {
        (
            prop::collection::vec(log_uniform(-6.0, 6.0), n),
            prop::collection::vec(log_uniform(-6.0, 6.0), n),
        )
    })
}

/// Ascending, positive and finite.
fn well_formed(w: &[f64]) -> bool {
    w.iter().all(|x| x.is_finite() && *x > 0.0) && w.windows(2).all(|p| p[0] <= p[1])
}

proptest! {
    #![proptest_config(common::persisted(ProptestConfig::with_cases(12)))]

    /// The dense path on `MdofSystem::new` (not a chain, so no elements: `K` is
    /// factored by Cholesky, orthogonalised by one-sided Jacobi, each λ replaced by its
    /// compensated Rayleigh quotient) works from the assembled entries of `K`, whose
    /// componentwise perturbations of relative size ε move `ωⱼ` by up to `½ ε κⱼ`
    /// relative, `κⱼ = |φⱼ|ᵀ|K||φⱼ| / ωⱼ²` (`φⱼ` M-normalised): the graded chains here
    /// reach `κ` of 1e4 and more (a soft spring beside stiff ones, `|K|` far above `K`
    /// along the soft mode). The bound is `64 n ε (1 + κⱼ)`, mode by mode, with `κⱼ`
    /// from the chain's shapes (`Modes::new`, dqds' frequencies).
    #[test]
    fn dqds_agrees_with_the_dense_path((m, k) in links(80)) {
        let n = m.len();
        let sys = chain(&m, &k);
        let w = omega(&sys);
        prop_assert!(well_formed(&w), "{w:?}");
        prop_assert_eq!(w.len(), n);
        let (mm, kk) = dense_chain(&m, &k);
        let abs_k = kk.abs();
        let dense = omega(&MdofSystem::new(mm, DMatrix::zeros(n, n), kk).unwrap());
        let shapes = Modes::new(&sys).unwrap();
        for j in 0..n {
            let phi = shapes.shape(j).unwrap().abs();
            let kappa = (phi.transpose() * &abs_k * &phi)[(0, 0)] / (w[j] * w[j]);
            let tol = 64.0 * n as f64 * f64::EPSILON * (1.0 + kappa);
            prop_assert!(
                rel(w[j], dense[j]) <= tol,
                "n {n}, ω_{j}: dqds {:e}, dense {:e} (rel {:.1e}, κ {kappa:.1e})",
                w[j], dense[j], rel(w[j], dense[j])
            );
        }
    }

    /// Full 53-bit inputs over 24 decades, n up to 256 (beyond, see
    /// `a_graded_chain_of_320_against_its_reference`): never a panic, always n frequencies
    /// ascending, positive, finite.
    #[test]
    fn dqds_is_well_formed_on_any_graded_chain(
        (m, k) in (1usize..=256).prop_flat_map(|n| (
            prop::collection::vec((-12.0..12.0f64).prop_map(|u| 10f64.powf(u)), n),
            prop::collection::vec((-12.0..12.0f64).prop_map(|u| 10f64.powf(u)), n),
        ))
    ) {
        let w = omega(&chain(&m, &k));
        prop_assert_eq!(w.len(), m.len());
        prop_assert!(well_formed(&w), "{w:?}");
    }

    /// f32 against f64 on the same (f32) inputs: each f32 frequency within `64 n ε₃₂`
    /// of the f64 one, relative to itself (dqds' bound in f32, the f64 result exact
    /// by comparison).
    #[test]
    fn single_precision_is_relatively_accurate(
        (m, k) in (1usize..=80).prop_flat_map(|n| (
            prop::collection::vec((-6.0..6.0f64).prop_map(|u| 10f64.powf(u) as f32), n),
            prop::collection::vec((-6.0..6.0f64).prop_map(|u| 10f64.powf(u) as f32), n),
        ))
    ) {
        let n = m.len();
        let w32 = omega(&chain(&m, &k));
        let m64: Vec<f64> = m.iter().map(|&x| x as f64).collect();
        let k64: Vec<f64> = k.iter().map(|&x| x as f64).collect();
        let w64 = omega(&chain(&m64, &k64));
        let tol = 64.0 * n as f64 * f32::EPSILON as f64;
        for j in 0..n {
            let e = rel(w32[j] as f64, w64[j]);
            prop_assert!(e <= tol, "n {n}, ω_{j}: f32 {:e}, f64 {:e} (rel {e:.1e})", w32[j], w64[j]);
        }
    }

    /// Masses × 2^a, springs × 2^b: ω × 2^((b − a)/2). Bit for bit when b − a is even
    /// (the qd array is the same up to an even power of two, which the path scales out
    /// exactly); when it is odd, both are relatively accurate, so within twice dqds'
    /// bound `64 n ε`.
    #[test]
    fn units_by_powers_of_two((m, k) in links(60), a in -200i32..200, b in -200i32..200) {
        let n = m.len();
        let w = omega(&chain(&m, &k));
        let ms: Vec<f64> = m.iter().map(|x| x * 2f64.powi(a)).collect();
        let ks: Vec<f64> = k.iter().map(|x| x * 2f64.powi(b)).collect();
        let ws = omega(&chain(&ms, &ks));
        let d = b - a;
        if d % 2 == 0 {
            let f = 2f64.powi(d / 2);
            let want: Vec<f64> = w.iter().map(|x| x * f).collect();
            prop_assert_eq!(ws, want, "a {} b {}", a, b);
        } else {
            let f = 2f64.powi(d.div_euclid(2)) * std::f64::consts::SQRT_2;
            let tol = 128.0 * n as f64 * f64::EPSILON;
            for j in 0..n {
                let e = rel(ws[j], w[j] * f);
                prop_assert!(e <= tol, "a {a} b {b} ω_{j}: rel {e:.1e}");
            }
        }
    }
}

/// 320 links over 24 decades (`case320`): dqds answers (its array splits where a
/// coupling underflows, so the blocks converge on their own), every frequency relative
/// to itself within `64 n ε` of the reference (bisection at 70 digits), ω from 3.0e-13
/// to 2.7e11 rad/s.
#[test]
fn a_graded_chain_of_320_against_its_reference() {
    use super::case320::{K, M, W};
    let w = omega(&chain(M, K));
    assert_eq!(w.len(), 320);
    let tol = 64.0 * 320.0 * f64::EPSILON;
    for j in 0..320 {
        let e = rel(w[j], W[j]);
        assert!(e <= tol, "ω_{j}: {:e} vs {:e} (rel {e:.1e})", w[j], W[j]);
    }
}

/// The case `single_precision_is_relatively_accurate` shrank to (f32 inputs, mostly unit
/// masses and springs): ω₃ in f64 is 1.326481525922764e-4 (mpmath on the same inputs,
/// `tools/eigen_reference.py`'s `chain_omega`: 1.32648152592e-4); f32 gives
/// 1.3251555e-4, 1.0e-3 relative, against a bound of `64 n ε₃₂` = 4.2e-4.
#[test]
fn single_precision_graded_chain_of_55() {
    let mut m = [1.0_f32; 55];
    for (i, x) in [
        (19, 61251.348),
        (27, 4679.7305),
        (30, 2327.1943),
        (44, 0.0009021767),
        (49, 577011.06),
        (52, 303304.6),
        (54, 2.5920508e-5),
    ] {
        m[i] = x;
    }
    let mut k = [1.0_f32; 55];
    for (i, x) in [
        (0, 1.3137884e-6),
        (1, 2.2893526e-6),
        (20, 3.191099e-5),
        (35, 1.6251446e-6),
        (51, 0.0035225498),
        (54, 6402.8315),
    ] {
        k[i] = x;
    }
    let w32 = omega(&chain(&m, &k));
    let m64: Vec<f64> = m.iter().map(|&x| x as f64).collect();
    let k64: Vec<f64> = k.iter().map(|&x| x as f64).collect();
    let w64 = omega(&chain(&m64, &k64));
    assert!(rel(w64[3], 1.32648152592e-4) < 1e-11);
    let tol = 64.0 * 55.0 * f32::EPSILON as f64;
    for j in 0..55 {
        let e = rel(w32[j] as f64, w64[j]);
        assert!(
            e <= tol,
            "ω_{j}: f32 {:e}, f64 {:e} (rel {e:.1e})",
            w32[j],
            w64[j]
        );
    }
}
