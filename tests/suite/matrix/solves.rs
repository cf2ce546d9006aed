//! `M⁻¹ r` and the acceleration through the public path (`MdofSystem::from_symmetric`,
//! then `SecondOrderSystem::solve_mass` and `acceleration`) on random SPD mass matrices in
//! every storage, against nalgebra's dense Cholesky in f64.
//!
//! The bound is Higham's for a Cholesky solve (Accuracy and Stability, Thm 10.4): the
//! computed `x̂` solves `(A + ΔA) x̂ = b` with `|ΔA| ≤ γ_{3n+1} |R̂ᵀ||R̂|`, whatever the
//! order of the sums, so also for a permuted (reverse Cuthill–McKee) envelope factor;
//! and `‖|R̂ᵀ||R̂|‖₂ ≤ ‖R̂‖_F² = tr(A)` (to first order), which is computable. The
//! factors divide `A` by `s = max|aᵢⱼ|` first (`|E| ≤ ε|A|`, `‖E‖₂ ≤ ε‖A‖_F`) and the
//! solution by `s` last (a relative `ε`). So, with `η = γ_{3n+1} tr(A)/‖A‖₂ +
//! ε ‖A‖_F/‖A‖₂` and `κ = κ₂(A)` (from the f64 eigenvalues of the stored matrix), the
//! relative 2-norm error of each solve is at most `κη/(1 − κη) + ε`: the test allows
//! that of the solve under test (in `T`'s ε) plus that of the reference (in f64's).
//!
//! The residual `‖r − M x̂‖₂ ≤ (η + ε) ‖M‖₂ ‖x̂‖₂` is checked as well: the same
//! backward error, free of κ.
//!
//! The acceleration `M⁻¹ (f − C v − K x)` adds the rounding of the right-hand side:
//! component `i` is a sum of at most 2n + 1 terms with at most two roundings each
//! (γ_{2n+3}, see `products`), a perturbation `Δr` that moves the solution by at most
//! `‖M⁻¹‖₂ ‖Δr‖₂`.

use crate::common::persisted;
use crate::matrix::products::gamma;
use crate::matrix::random::{self, Pattern, Rng};
use nalgebra::{DMatrix, DVector};
use proptest::prelude::*;
use vibration::matrix::{Storage, SymmetricMatrix};
use vibration::{MdofSystem, Real, SecondOrderSystem};

/// The extreme eigenvalues of `a` (f64, symmetric).
fn extremes(a: &DMatrix<f64>) -> (f64, f64) {
    let e = a.clone().symmetric_eigen().eigenvalues;
    (e.min(), e.max())
}

/// The backward error `η` of the module docs for `a` of largest eigenvalue `hi`.
fn eta(a: &DMatrix<f64>, hi: f64, eps: f64) -> f64 {
    gamma(3 * a.nrows() + 1, eps) * a.trace() / hi + eps * a.norm() / hi
}

/// `κη/(1 − κη) + ε` of the module docs for `a` (f64) of extreme eigenvalues `(lo, hi)`
/// in precision `eps`.
fn solve_bound(a: &DMatrix<f64>, (lo, hi): (f64, f64), eps: f64) -> f64 {
    assert!(lo > 0.0, "the generated matrix is positive definite");
    let kappa = hi / lo;
    let ke = kappa * eta(a, hi, eps);
    assert!(ke < 0.5, "κ η = {ke:e}: the bound says nothing");
    ke / (1.0 - ke) + eps
}

/// A stored SPD matrix on `pattern`, by a constructor that gives `storage` its chance:
/// split triplets (diagonal, banded or sparse by structure), the dense matrix (dense or
/// banded) or the band's diagonals.
fn stored<T: Real>(
    pattern: Pattern,
    n: usize,
    kappa: f64,
    how: usize,
    rng: &mut Rng,
) -> SymmetricMatrix<T> {
    let scale = 6.0 * rng.sym();
    let a: DMatrix<T> = random::cast(&random::spd(pattern, n, kappa, scale, rng));
    match how {
        0 => {
            let (t, _) = random::triplets(&a, rng);
            SymmetricMatrix::from_triplets(n, &t).unwrap()
        }
        1 => SymmetricMatrix::from_dense(a).unwrap(),
        _ => {
            let w = random::structure(&a).0;
            let diagonals: Vec<Vec<T>> = (0..=w)
                .map(|k| (0..n - k).map(|j| a[(j + k, j)]).collect())
                .collect();
            SymmetricMatrix::banded(&diagonals).unwrap()
        }
    }
}

fn rel(a: &DVector<f64>, b: &DVector<f64>) -> f64 {
    (a - b).norm() / b.norm()
}

fn widen<T: Real>(v: &DVector<T>) -> DVector<f64> {
    v.map(|x| x.to_f64())
}

/// One system: `solve_mass` and `acceleration` against the dense f64 reference.
fn solves<T: Real>(
    pattern: Pattern,
    n: usize,
    kappa: f64,
    how: usize,
    seed: u64,
) -> Result<Storage, TestCaseError> {
    let mut rng = Rng::new(seed);
    let m: SymmetricMatrix<T> = stored(pattern, n, kappa, how, &mut rng);
    let storage = m.storage();
    let k: SymmetricMatrix<T> = stored(random::PATTERNS[rng.below(8)], n, 1e3, 0, &mut rng);
    let c: SymmetricMatrix<T> = if rng.chance(0.5) {
        SymmetricMatrix::from_triplets(n, &[]).unwrap()
    } else {
        stored(random::PATTERNS[rng.below(8)], n, 10.0, 1, &mut rng)
    };
    let (md, cd, kd) = (
        random::wide(&m.to_dense().unwrap()),
        random::wide(&c.to_dense().unwrap()),
        random::wide(&k.to_dense().unwrap()),
    );
    let sys = MdofSystem::from_symmetric(m, c, k).unwrap();
    prop_assert_eq!(sys.mass().storage(), storage);
    let chol = md.clone().cholesky().unwrap();
    let (lo, hi) = extremes(&md);
    let kappa = hi / lo;
    let own = solve_bound(&md, (lo, hi), random::eps::<T>());
    let tol = own + solve_bound(&md, (lo, hi), f64::EPSILON);

    let v = |rng: &mut Rng| -> DVector<T> {
        DVector::from_fn(n, |_, _| T::lit(rng.sym() * 10f64.powf(2.0 * rng.sym())))
    };
    let r = v(&mut rng);
    let mut out = DVector::from_element(n, T::lit(f64::NAN));
    sys.solve_mass(&r, &mut out);
    let want = chol.solve(&widen(&r));
    let e = rel(&widen(&out), &want);
    prop_assert!(
        e <= tol,
        "solve_mass, {storage:?}, n {n}, κ {kappa:e}: error {e:e} > {tol:e}"
    );
    // The residual, free of κ: ‖r − M x̂‖ ≤ (η + ε) ‖M‖₂ ‖x̂‖ (the backward error and the
    // final division by s), plus the f64 rounding of the residual itself.
    let xw = widen(&out);
    let residual = (widen(&r) - &md * &xw).norm();
    let allowed = (eta(&md, hi, random::eps::<T>()) + random::eps::<T>()) * hi * xw.norm()
        + gamma(n + 1, f64::EPSILON) * (md.abs() * xw.abs()).norm();
    prop_assert!(
        residual <= allowed,
        "solve_mass residual, {storage:?}, n {n}: {residual:e} > {allowed:e}"
    );

    let (x, vel, f) = (v(&mut rng), v(&mut rng), v(&mut rng));
    let mut a = DVector::from_element(n, T::lit(f64::NAN));
    sys.acceleration(&x, &vel, &f, &mut a);
    let (xw, vw, fw) = (widen(&x), widen(&vel), widen(&f));
    let rhs = &fw - &cd * &vw - &kd * &xw;
    let size = fw.abs() + cd.abs() * vw.abs() + kd.abs() * xw.abs();
    let want = chol.solve(&rhs);
    let rounding =
        (gamma(2 * n + 3, random::eps::<T>()) + gamma(2 * n + 3, f64::EPSILON)) * size.norm() / lo;
    let err = (widen(&a) - &want).norm();
    let allowed = tol * want.norm() * (1.0 + tol) + rounding * (1.0 + own);
    prop_assert!(
        err <= allowed,
        "acceleration, {storage:?}, n {n}: error {err:e} > {allowed:e}"
    );
    Ok(storage)
}

proptest! {
    #![proptest_config(persisted(ProptestConfig::with_cases(64)))]

    #[test]
    fn mass_solves_agree_with_dense_cholesky_f64(
        pattern in random::any_pattern(),
        n in 1..=60usize,
        kappa in prop::sample::select(&[1.0, 1e2, 1e4][..]),
        how in 0..3usize,
        seed in any::<u64>(),
    ) {
        solves::<f64>(pattern, n, kappa, how, seed)?;
    }

    #[test]
    fn mass_solves_agree_with_dense_cholesky_f32(
        pattern in random::any_pattern(),
        n in 1..=40usize,
        kappa in prop::sample::select(&[1.0, 10.0, 100.0][..]),
        how in 0..3usize,
        seed in any::<u64>(),
    ) {
        solves::<f32>(pattern, n, kappa, how, seed)?;
    }

}

proptest! {
    #![proptest_config(persisted(ProptestConfig::with_cases(24)))]

    /// Patterns whose natural order is far from their envelope's best: the sparse
    /// storage, reordered by reverse Cuthill–McKee.
    #[test]
    fn reordered_sparse_mass_solves(
        pattern in random::sparse_pattern(),
        n in 8..=60usize,
        kappa in prop::sample::select(&[1.0, 1e2, 1e4][..]),
        seed in any::<u64>(),
    ) {
        solves::<f64>(pattern, n, kappa, 0, seed)?;
        solves::<f32>(pattern, n.min(40), kappa.min(100.0), 0, seed)?;
    }
}

/// Every storage is reached, and n = 1, 2 in each pattern and constructor.
#[test]
fn every_storage_and_the_smallest_dimensions() {
    let mut seen = [false; 4];
    for n in [1, 2, 3, 12, 30] {
        for pattern in random::PATTERNS {
            for how in 0..3 {
                for seed in 0..2 {
                    let s = solves::<f64>(pattern, n, 1e2, how, seed).unwrap();
                    solves::<f32>(pattern, n, 10.0, how, seed).unwrap();
                    seen[match s {
                        Storage::Diagonal => 0,
                        Storage::Banded { .. } => 1,
                        Storage::Sparse { .. } => 2,
                        Storage::Dense => 3,
                    }] = true;
                }
            }
        }
    }
    assert_eq!(seen, [true; 4]);
}

/// A star graph's hub first: natural order fills every row of the envelope; reordered,
/// the envelope is 3n. Also the hub last (already minimal, kept), and two disconnected
/// stars. Solved to the bound of the module docs.
#[test]
fn star_graphs_and_disconnected_components() {
    for n in [2, 3, 9, 50] {
        for hub in [0, n - 1, n / 2] {
            let mut t = Vec::new();
            for j in 0..n {
                t.push((j, j, 4.0 + j as f64));
                if j != hub {
                    t.extend([(hub, j, -1.0), (j, hub, -1.0)]);
                }
            }
            t.push((hub, hub, n as f64));
            check_star(n, &t);
        }
        // Two stars, interleaved (hubs 0 and 1, leaves alternating).
        if n >= 4 {
            let mut t = Vec::new();
            for j in 0..n {
                t.push((j, j, 3.0 + (j % 5) as f64));
                let hub = j % 2;
                if j > 1 {
                    t.extend([(hub, j, 0.5), (j, hub, 0.5)]);
                }
            }
            for hub in 0..2 {
                t.push((hub, hub, n as f64));
            }
            check_star(n, &t);
        }
    }
}

fn check_star(n: usize, t: &[(usize, usize, f64)]) {
    let m = SymmetricMatrix::from_triplets(n, t).unwrap();
    let md = m.to_dense().unwrap();
    let k = SymmetricMatrix::diagonal(vec![1.0; n]).unwrap();
    let z = SymmetricMatrix::from_triplets(n, &[]).unwrap();
    let sys = MdofSystem::from_symmetric(m, z, k).unwrap();
    let r = DVector::from_fn(n, |i, _| (i as f64 * 0.7).sin() + 0.1);
    let mut out = DVector::zeros(n);
    sys.solve_mass(&r, &mut out);
    let want = md.clone().cholesky().unwrap().solve(&r);
    let tol = 2.0 * solve_bound(&md, extremes(&md), f64::EPSILON);
    assert!(
        rel(&out, &want) <= tol,
        "n {n}: {:e} > {tol:e}",
        rel(&out, &want)
    );
}
