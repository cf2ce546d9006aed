//! Storage, reading and products of `SymmetricMatrix` against nalgebra dense arithmetic,
//! on random patterns assembled from split triplets, from dense matrices and from
//! diagonals; and linear combinations of mixed storages.
//!
//! Reading (`get`, indexing, `to_dense`, `max_abs`) is exact: the stored values are the
//! sums `from_triplets` forms, which the reference forms in the same order.
//!
//! Products are checked componentwise against the f64 product of the same (exactly
//! converted) values: component `i` of `β y + α A x` is a sum of at most n + 1 terms,
//! each with at most two roundings (`a x`, then `α (a x)`, or `β y`), so its error is at
//! most `γ_{n+3} Sᵢ`, `Sᵢ = |β||yᵢ| + |α| (|A||x|)ᵢ`, `γ_k = k ε / (1 − k ε)` (Higham,
//! Accuracy and Stability, §3.1), whatever order the storage sums in. The reference has
//! its own `γ_{n+3}` in f64's ε, so the bound is `(γ_{n+3}(ε_T) + γ_{n+3}(ε_f64)) Sᵢ`.

use crate::common::persisted;
use crate::matrix::random::{self, Pattern, Rng};
use nalgebra::{DMatrix, DVector};
use proptest::prelude::*;
use vibration::Real;
use vibration::matrix::{Storage, SymmetricMatrix};

pub fn gamma(k: usize, eps: f64) -> f64 {
    let k = k as f64;
    k * eps / (1.0 - k * eps)
}

/// The storage `from_triplets` documents for a matrix of half-bandwidth `w` with `nz`
/// nonzeros in its strict lower triangle: diagonal when `w = 0`, banded when the band
/// is narrower than the matrix (`w + 1 < n`) and `(w + 1) n` is at most twice the
/// stored entries (`n + nz`, the diagonal always stored), sparse otherwise.
pub fn triplet_storage(n: usize, w: usize, nz: usize) -> Storage {
    let stored = n + nz;
    if w == 0 {
        Storage::Diagonal
    } else if (w + 1) * n <= 2 * stored && w + 1 < n {
        Storage::Banded { bandwidth: w }
    } else {
        Storage::Sparse { nonzeros: stored }
    }
}

/// The storage `from_dense` chooses for the same structure: that of `from_triplets`
/// with dense in place of sparse.
pub fn dense_storage(n: usize, w: usize, nz: usize) -> Storage {
    match triplet_storage(n, w, nz) {
        Storage::Sparse { .. } => Storage::Dense,
        s => s,
    }
}

fn entries(s: Storage, n: usize) -> usize {
    match s {
        Storage::Diagonal => n,
        Storage::Banded { bandwidth } => (bandwidth + 1) * n,
        Storage::Sparse { nonzeros } => nonzeros,
        Storage::Dense => n * n,
    }
}

/// Every read of `m` equals `r` exactly, and the stored counts agree with `storage()`.
fn check_reads<T: Real>(m: &SymmetricMatrix<T>, r: &DMatrix<T>) -> Result<(), TestCaseError> {
    let n = r.nrows();
    prop_assert_eq!(m.dim(), n);
    for i in 0..n {
        for j in 0..n {
            prop_assert_eq!(m.get(i, j), r[(i, j)], "({}, {})", i, j);
            prop_assert_eq!(m[(i, j)], r[(i, j)]);
        }
    }
    prop_assert_eq!(&m.to_dense().unwrap(), r);
    let max = r.iter().fold(T::zero(), |s, x| s.max(x.abs()));
    prop_assert_eq!(m.max_abs(), max);
    prop_assert_eq!(m.is_zero(), max == T::zero());
    prop_assert_eq!(m.bandwidth(), random::structure(r).0);
    prop_assert_eq!(m.stored_entries(), entries(m.storage(), n));
    Ok(())
}

/// A random vector of `n` entries `±10^e`, `e` uniform in `[−spread, spread]`.
fn vector<T: Real>(n: usize, spread: f64, rng: &mut Rng) -> Vec<T> {
    (0..n)
        .map(|_| T::lit(rng.sym() * 10f64.powf(spread * rng.sym())))
        .collect()
}

/// `mul_vec` and `mul_acc` (β = 0 over NaN, β = 1, another β) against the f64 reference
/// within the bound of the module docs.
pub fn check_products<T: Real>(
    m: &SymmetricMatrix<T>,
    r: &DMatrix<T>,
    rng: &mut Rng,
) -> Result<(), TestCaseError> {
    let n = r.nrows();
    let rw = random::wide(r);
    let bound = gamma(n + 3, random::eps::<T>()) + gamma(n + 3, f64::EPSILON);
    let x: Vec<T> = vector(n, 4.0, rng);
    let y0: Vec<T> = vector(n, 4.0, rng);
    let nan = T::lit(f64::NAN);
    let alpha = T::lit(rng.sym() * 3.0);
    let beta = T::lit(rng.sym() * 3.0);
    // (β, α, y before): β = 0 over NaN (mul_vec first), β = 1 (r − K x and α), another.
    let cases = [
        (T::zero(), T::one(), vec![nan; n]),
        (T::zero(), alpha, vec![nan; n]),
        (T::one(), -T::one(), y0.clone()),
        (T::one(), alpha, y0.clone()),
        (beta, alpha, y0.clone()),
    ];
    let xw = DVector::from_iterator(n, x.iter().map(|v| v.to_f64()));
    let ax = &rw * &xw;
    let abs_ax = rw.abs() * xw.abs();
    for (k, (b, a, y_in)) in cases.into_iter().enumerate() {
        let mut y = y_in.clone();
        if k == 0 {
            m.mul_vec(&x, &mut y);
        } else {
            m.mul_acc(b, &mut y, a, &x);
        }
        let (bw, aw) = (b.to_f64(), a.to_f64());
        for i in 0..n {
            let yi = if b == T::zero() {
                0.0
            } else {
                y_in[i].to_f64()
            };
            let want = bw * yi + aw * ax[i];
            let tol = bound * (bw.abs() * yi.abs() + aw.abs() * abs_ax[i]);
            let got = y[i].to_f64();
            prop_assert!(
                (got - want).abs() <= tol,
                "case {k} (β {bw}, α {aw}), row {i} of {n}, {:?}: got {got:e}, want {want:e}, tol {tol:e}",
                m.storage()
            );
        }
    }
    Ok(())
}

/// From split triplets, from the dense sum, and (for a band or the diagonal) from its
/// diagonals: the documented storage, exact reads, bounded products.
fn assembled<T: Real>(
    pattern: Pattern,
    n: usize,
    spread: f64,
    seed: u64,
) -> Result<(), TestCaseError> {
    let mut rng = Rng::new(seed);
    let a: DMatrix<T> = random::cast(&random::symmetric(pattern, n, spread, &mut rng));
    let (t, r) = random::triplets(&a, &mut rng);
    let (w, nz) = random::structure(&r);

    let m = SymmetricMatrix::from_triplets(n, &t).unwrap();
    prop_assert_eq!(m.storage(), triplet_storage(n, w, nz));
    check_reads(&m, &r)?;
    check_products(&m, &r, &mut rng)?;

    let d = SymmetricMatrix::from_dense(r.clone()).unwrap();
    prop_assert_eq!(d.storage(), dense_storage(n, w, nz));
    check_reads(&d, &r)?;
    check_products(&d, &r, &mut rng)?;

    // An upper triangle off by a relative 2ε (within the documented 16 n ε max|a|):
    // accepted, and the lower triangle is the matrix.
    let mut skew = r.clone();
    for j in 0..n {
        for i in 0..j {
            skew[(i, j)] *= T::one() + T::lit(2.0) * <T as Real>::epsilon();
        }
    }
    let s = SymmetricMatrix::from_dense(skew).unwrap();
    prop_assert_eq!(s.storage(), d.storage());
    check_reads(&s, &r)?;

    // The diagonals of the band (the main one first), through `banded`, `tridiagonal`
    // and `diagonal`.
    let diagonals: Vec<Vec<T>> = (0..=w)
        .map(|k| (0..n - k).map(|j| r[(j + k, j)]).collect())
        .collect();
    let b = SymmetricMatrix::banded(&diagonals).unwrap();
    let banded = match w {
        0 => Storage::Diagonal,
        _ => Storage::Banded { bandwidth: w },
    };
    prop_assert_eq!(b.storage(), banded);
    check_reads(&b, &r)?;
    check_products(&b, &r, &mut rng)?;
    if w <= 1 {
        let off = if w == 1 {
            diagonals[1].clone()
        } else {
            vec![T::zero(); n - 1]
        };
        let tri = SymmetricMatrix::tridiagonal(diagonals[0].clone(), off).unwrap();
        let want = if n == 1 {
            Storage::Diagonal
        } else {
            Storage::Banded { bandwidth: 1 }
        };
        prop_assert_eq!(tri.storage(), want);
        check_reads(&tri, &r)?;
        check_products(&tri, &r, &mut rng)?;
    }
    if w == 0 {
        let diag = SymmetricMatrix::diagonal(diagonals[0].clone()).unwrap();
        prop_assert_eq!(diag.storage(), Storage::Diagonal);
        check_reads(&diag, &r)?;
        check_products(&diag, &r, &mut rng)?;
    }
    Ok(())
}

/// One term of a combination: a random matrix on a random pattern, stored by a random
/// constructor.
fn term<T: Real>(n: usize, rng: &mut Rng) -> (SymmetricMatrix<T>, DMatrix<T>) {
    let pattern = random::PATTERNS[rng.below(random::PATTERNS.len())];
    let a: DMatrix<T> = random::cast(&random::symmetric(pattern, n, 3.0, rng));
    match rng.below(3) {
        0 => {
            let (t, r) = random::triplets(&a, rng);
            (SymmetricMatrix::from_triplets(n, &t).unwrap(), r)
        }
        1 => (SymmetricMatrix::from_dense(a.clone()).unwrap(), a),
        _ => {
            let w = random::structure(&a).0;
            let diagonals: Vec<Vec<T>> = (0..=w)
                .map(|k| (0..n - k).map(|j| a[(j + k, j)]).collect())
                .collect();
            (SymmetricMatrix::banded(&diagonals).unwrap(), a)
        }
    }
}

/// `Σ cₖ Aₖ` of mixed storages: the documented storage of the union, entries within
/// `γ_{K+1}` (one product and at most K additions per entry) of `Σ |cₖ| |Aₖ|` of the
/// f64 sum (plus that sum's own f64 rounding), and products as for any matrix.
fn combined<T: Real>(n: usize, terms: usize, seed: u64) -> Result<(), TestCaseError> {
    let mut rng = Rng::new(seed);
    let mut mats = Vec::new();
    for _ in 0..terms {
        let c = match rng.below(4) {
            0 => T::zero(),
            1 => T::one(),
            _ => T::lit(rng.sym() * 10f64.powf(2.0 * rng.sym())),
        };
        let (m, r) = term::<T>(n, &mut rng);
        mats.push((c, m, r));
    }
    let refs: Vec<(T, &SymmetricMatrix<T>)> = mats.iter().map(|(c, m, _)| (*c, m)).collect();
    let e = SymmetricMatrix::combination(&refs).unwrap();
    let storages: Vec<Storage> = mats.iter().map(|(_, m, _)| m.storage()).collect();
    let want = if storages.iter().all(|s| *s == Storage::Diagonal) {
        Some(Storage::Diagonal)
    } else if storages.contains(&Storage::Dense) {
        Some(Storage::Dense)
    } else if storages
        .iter()
        .all(|s| !matches!(s, Storage::Sparse { .. }))
    {
        let w = storages
            .iter()
            .map(|s| match s {
                Storage::Banded { bandwidth } => *bandwidth,
                _ => 0,
            })
            .max()
            .unwrap();
        Some(Storage::Banded { bandwidth: w })
    } else {
        None
    };
    match want {
        Some(s) => prop_assert_eq!(e.storage(), s, "{:?}", storages),
        None => prop_assert!(
            matches!(e.storage(), Storage::Sparse { .. }),
            "{:?} of {:?}",
            e.storage(),
            storages
        ),
    }
    prop_assert_eq!(e.stored_entries(), entries(e.storage(), n));
    let mut sum = DMatrix::<f64>::zeros(n, n);
    let mut abs = DMatrix::<f64>::zeros(n, n);
    for (c, _, r) in &mats {
        let (c, r) = (c.to_f64(), random::wide(r));
        sum += &r * c;
        abs += r.abs() * c.abs();
    }
    let bound = gamma(terms + 1, random::eps::<T>()) + gamma(terms + 1, f64::EPSILON);
    let got = e.to_dense().unwrap();
    for i in 0..n {
        for j in 0..n {
            let g = got[(i, j)].to_f64();
            prop_assert!(
                (g - sum[(i, j)]).abs() <= bound * abs[(i, j)],
                "({i}, {j}): {g:e} vs {:e}",
                sum[(i, j)]
            );
            prop_assert_eq!(got[(i, j)], e.get(i, j));
        }
    }
    check_products(&e, &got, &mut rng)?;
    Ok(())
}

proptest! {
    #![proptest_config(persisted(ProptestConfig::with_cases(96)))]

    #[test]
    fn assembled_matrices_read_and_multiply_as_dense_f64(
        pattern in random::any_pattern(),
        n in 1..=60usize,
        spread in prop::sample::select(&[0.0, 3.0, 8.0][..]),
        seed in any::<u64>(),
    ) {
        assembled::<f64>(pattern, n, spread, seed)?;
    }

    #[test]
    fn assembled_matrices_read_and_multiply_as_dense_f32(
        pattern in random::any_pattern(),
        n in 1..=60usize,
        spread in prop::sample::select(&[0.0, 3.0][..]),
        seed in any::<u64>(),
    ) {
        assembled::<f32>(pattern, n, spread, seed)?;
    }

    #[test]
    fn combinations_of_mixed_storages_equal_the_dense_combination(
        n in 1..=30usize,
        terms in 1..=4usize,
        seed in any::<u64>(),
    ) {
        combined::<f64>(n, terms, seed)?;
        combined::<f32>(n, terms, seed)?;
    }
}

/// Small dimensions where every storage meets its edge: n = 1 (a band has no room), n =
/// 2 (a full band is the whole matrix), each pattern.
#[test]
fn every_pattern_at_the_smallest_dimensions() {
    for n in 1..=3 {
        for pattern in random::PATTERNS {
            for seed in 0..8 {
                assembled::<f64>(pattern, n, 3.0, seed).unwrap();
                assembled::<f32>(pattern, n, 3.0, seed).unwrap();
            }
        }
    }
}
