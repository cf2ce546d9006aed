//! Every constructor of `SymmetricMatrix`, `combination` and `MdofSystem::from_symmetric`
//! reject bad input with the documented typed error, never a panic and never a
//! non-finite matrix returned as `Ok`; semidefinite matrices that diagonal dominance
//! cannot prove are accepted.

use crate::common::persisted;
use crate::matrix::random::Rng;
use nalgebra::{DMatrix, dmatrix};
use proptest::prelude::*;
use vibration::matrix::{Storage, SymmetricMatrix};
use vibration::{MdofSystem, Real, VibrationError as E};

type M = SymmetricMatrix<f64>;

fn lengths<T: Real>() {
    let one = T::one();
    let nan = T::lit(f64::NAN);
    let inf = T::lit(f64::INFINITY);
    assert!(matches!(
        SymmetricMatrix::<T>::diagonal(vec![]),
        Err(E::Empty { .. })
    ));
    for bad in [nan, inf, -inf] {
        assert!(matches!(
            SymmetricMatrix::diagonal(vec![one, bad]),
            Err(E::NonFinite { .. })
        ));
        assert!(matches!(
            SymmetricMatrix::tridiagonal(vec![one; 3], vec![one, bad]),
            Err(E::NonFinite { .. })
        ));
        assert!(matches!(
            SymmetricMatrix::banded(&[vec![one; 3], vec![one; 2], vec![bad]]),
            Err(E::NonFinite { .. })
        ));
    }
    assert!(matches!(
        SymmetricMatrix::<T>::tridiagonal(vec![], vec![]),
        Err(E::Empty { .. })
    ));
    assert!(matches!(
        SymmetricMatrix::<T>::tridiagonal(vec![], vec![one]),
        Err(E::Empty { .. })
    ));
    for off in [0, 1, 3, 4] {
        assert!(
            matches!(
                SymmetricMatrix::tridiagonal(vec![one; 3], vec![one; off]),
                Err(E::LengthMismatch { .. })
            ),
            "{off} off-diagonal entries for 3 diagonal ones"
        );
    }
    // n = 1: the off-diagonal must be empty.
    assert_eq!(
        SymmetricMatrix::tridiagonal(vec![one], vec![])
            .unwrap()
            .storage(),
        Storage::Diagonal
    );
    assert!(matches!(
        SymmetricMatrix::tridiagonal(vec![one], vec![one]),
        Err(E::LengthMismatch { .. })
    ));
    assert!(matches!(
        SymmetricMatrix::<T>::banded(&[]),
        Err(E::Empty { .. })
    ));
    assert!(matches!(
        SymmetricMatrix::<T>::banded(&[vec![]]),
        Err(E::Empty { .. })
    ));
    assert!(matches!(
        SymmetricMatrix::<T>::banded(&[vec![], vec![one]]),
        Err(E::Empty { .. })
    ));
    assert!(matches!(
        SymmetricMatrix::banded(&[vec![one; 3], vec![one; 2], vec![one; 2]]),
        Err(E::LengthMismatch { .. })
    ));
    assert!(matches!(
        SymmetricMatrix::banded(&[vec![one; 3], vec![one; 3]]),
        Err(E::LengthMismatch { .. })
    ));
    // Diagonals past the last subdiagonal: empty ones are dropped, others rejected.
    let b = SymmetricMatrix::banded(&[vec![one; 2], vec![one], vec![], vec![]]).unwrap();
    assert_eq!(b.storage(), Storage::Banded { bandwidth: 1 });
    assert!(matches!(
        SymmetricMatrix::banded(&[vec![one; 2], vec![one], vec![one]]),
        Err(E::LengthMismatch { .. })
    ));
}

#[test]
fn diagonals_of_the_wrong_length_or_not_finite() {
    lengths::<f64>();
    lengths::<f32>();
}

fn triplet_errors<T: Real>() {
    let one = T::one();
    let big = T::max_value().unwrap();
    assert!(matches!(
        SymmetricMatrix::<T>::from_triplets(0, &[]),
        Err(E::Empty { .. })
    ));
    assert!(matches!(
        SymmetricMatrix::from_triplets(0, &[(0, 0, one)]),
        Err(E::Empty { .. })
    ));
    for (i, j) in [(3, 0), (0, 3), (3, 3), (usize::MAX, 1)] {
        assert_eq!(
            SymmetricMatrix::from_triplets(3, &[(0, 0, one), (i, j, one)]),
            Err(E::IndexOutOfRange {
                name: "sparse matrix entry",
                index: i.max(j),
                len: 3
            }),
            "({i}, {j})"
        );
    }
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        assert!(matches!(
            SymmetricMatrix::from_triplets(2, &[(1, 0, T::lit(bad)), (0, 1, T::lit(bad))]),
            Err(E::NonFinite { .. })
        ));
    }
    // Sums that overflow, on the diagonal and off it (both triangles alike).
    assert!(matches!(
        SymmetricMatrix::from_triplets(2, &[(1, 1, big), (1, 1, big)]),
        Err(E::NonFinite { .. })
    ));
    assert!(matches!(
        SymmetricMatrix::from_triplets(2, &[(1, 0, big), (0, 1, big), (1, 0, big), (0, 1, big)]),
        Err(E::NonFinite { .. })
    ));
    // A sum that passes through the largest finite value and comes back is finite.
    let back = SymmetricMatrix::from_triplets(1, &[(0, 0, big), (0, 0, -big), (0, 0, one)]);
    assert_eq!(back.unwrap().get(0, 0), one);
    // Asymmetry: one triangle only, and values beyond rounding (16 n ε max|a|).
    assert_eq!(
        SymmetricMatrix::from_triplets(3, &[(2, 0, one)]),
        Err(E::NotSymmetric {
            name: "symmetric matrix",
            row: 0,
            col: 2
        })
    );
    assert_eq!(
        SymmetricMatrix::from_triplets(3, &[(0, 2, one)]),
        Err(E::NotSymmetric {
            name: "symmetric matrix",
            row: 0,
            col: 2
        })
    );
    let eps = <T as Real>::epsilon();
    let n = T::lit(3.0);
    let within = one + T::lit(8.0) * n * eps;
    let beyond = one + T::lit(64.0) * n * eps;
    assert!(SymmetricMatrix::from_triplets(3, &[(2, 1, one), (1, 2, within)]).is_ok());
    assert!(matches!(
        SymmetricMatrix::from_triplets(3, &[(2, 1, one), (1, 2, beyond)]),
        Err(E::NotSymmetric { row: 1, col: 2, .. })
    ));
    // Pieces of one side summing to the other's value within rounding.
    let third = T::lit(1.0 / 3.0);
    let t = [(1, 0, third), (1, 0, third), (1, 0, third), (0, 1, one)];
    assert!(SymmetricMatrix::from_triplets(2, &t).is_ok());
    // A dimension whose index arrays cannot be allocated.
    assert!(matches!(
        SymmetricMatrix::<T>::from_triplets(usize::MAX, &[]),
        Err(E::TooLarge { .. })
    ));
    assert!(matches!(
        SymmetricMatrix::<T>::from_triplets(usize::MAX / 16, &[]),
        Err(E::TooLarge { .. })
    ));
}

#[test]
fn triplets_out_of_range_not_finite_asymmetric_or_overflowing() {
    triplet_errors::<f64>();
    triplet_errors::<f32>();
}

#[test]
fn dense_matrices_empty_not_square_not_finite_or_asymmetric() {
    for (r, c) in [(0, 0), (0, 3), (3, 0)] {
        assert!(matches!(
            M::from_dense(DMatrix::zeros(r, c)),
            Err(E::Empty { .. })
        ));
    }
    assert_eq!(
        M::from_dense(DMatrix::zeros(2, 3)),
        Err(E::NotSquare {
            name: "symmetric matrix",
            rows: 2,
            cols: 3
        })
    );
    for bad in [f64::NAN, f64::INFINITY] {
        let mut a = DMatrix::identity(3, 3);
        a[(2, 1)] = bad;
        assert!(matches!(M::from_dense(a), Err(E::NonFinite { .. })));
    }
    let a = dmatrix![1.0, 0.5, 0.0; 0.0, 1.0, 0.0; 0.0, 0.0, 1.0];
    assert_eq!(
        M::from_dense(a),
        Err(E::NotSymmetric {
            name: "symmetric matrix",
            row: 0,
            col: 1
        })
    );
    let a = dmatrix![1.0, 0.0, 0.0; 0.0, 1.0, 0.0; 0.0, 1e-3, 1.0];
    assert!(matches!(
        M::from_dense(a),
        Err(E::NotSymmetric { row: 1, col: 2, .. })
    ));
}

#[test]
fn combination_errors() {
    let d = M::diagonal(vec![1.0; 3]).unwrap();
    let d4 = M::diagonal(vec![1.0; 4]).unwrap();
    assert!(matches!(M::combination(&[]), Err(E::Empty { .. })));
    assert_eq!(
        M::combination(&[(1.0, &d), (1.0, &d4)]),
        Err(E::DimensionMismatch {
            name: "matrix of a linear combination",
            expected: 3,
            rows: 4,
            cols: 4
        })
    );
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        assert!(matches!(
            M::combination(&[(1.0, &d), (bad, &d)]),
            Err(E::NonFinite { .. })
        ));
    }
    // A coefficient of zero on a finite matrix: zero, not NaN.
    let z = M::combination(&[(0.0, &d)]).unwrap();
    assert!(z.is_zero());
}

/// A matrix of `storage` with every entry of the lower pattern `value` (n = 8).
fn of_storage(storage: usize, value: f64) -> M {
    let n = 8;
    match storage {
        0 => M::diagonal(vec![value; n]).unwrap(),
        1 => M::tridiagonal(vec![value; n], vec![value; n - 1]).unwrap(),
        2 => M::from_triplets(
            n,
            &[(0, 0, value), (7, 7, value), (7, 0, value), (0, 7, value)],
        )
        .unwrap(),
        _ => M::from_dense(DMatrix::from_element(n, n, value)).unwrap(),
    }
}

/// A sum whose entries exceed the largest finite value: `Overflow`, in the diagonal,
/// banded and dense storages (the sparse one: below).
#[test]
fn combination_overflow_in_every_storage() {
    for s in [0, 1, 3] {
        let a = of_storage(s, f64::MAX);
        assert_eq!(a.storage() == Storage::Dense, s == 3);
        for terms in [&[(2.0, &a)][..], &[(1.0, &a), (1.0, &a)][..]] {
            assert_eq!(
                M::combination(terms),
                Err(E::Overflow {
                    quantity: "linear combination of matrices"
                }),
                "{:?}",
                a.storage()
            );
        }
    }
}

#[test]
fn combination_overflow_of_sparse_matrices_is_overflow() {
    let a = of_storage(2, f64::MAX);
    assert!(matches!(a.storage(), Storage::Sparse { .. }));
    assert_eq!(
        M::combination(&[(1.0, &a), (1.0, &a)]),
        Err(E::Overflow {
            quantity: "linear combination of matrices"
        })
    );
}

/// Terms that overflow to +∞ and −∞ in one entry make NaN, which `max_abs` must not
/// skip: an `Overflow`, never an `Ok` holding NaN.
#[test]
fn combination_overflowing_both_ways_is_an_error() {
    let mut wrong = Vec::new();
    for s in 0..4 {
        let a = of_storage(s, f64::MAX);
        let r = M::combination(&[(2.0, &a), (-2.0, &a)]);
        if !matches!(r, Err(E::Overflow { .. })) {
            wrong.push((a.storage(), r.map(|m| m.get(0, 0))));
        }
    }
    assert!(wrong.is_empty(), "{wrong:?}");
}

/// The combination (through a random set of terms) never holds a NaN or an infinity
/// when it is `Ok`, and the errors are the documented ones.
fn combination_is_finite_or_an_error(seed: u64) -> Result<(), TestCaseError> {
    let mut rng = Rng::new(seed);
    let mut mats = Vec::new();
    for _ in 0..1 + rng.below(3) {
        let storage = rng.below(4);
        let value = [f64::MAX, -f64::MAX, 1e300, 1.0][rng.below(4)];
        mats.push((
            [2.0, -2.0, 1.0, 1e10, 0.5][rng.below(5)],
            of_storage(storage, value),
        ));
    }
    let terms: Vec<(f64, &M)> = mats.iter().map(|(c, m)| (*c, m)).collect();
    match M::combination(&terms) {
        Ok(m) => {
            let d = m.to_dense().unwrap();
            prop_assert!(d.iter().all(|x| x.is_finite()), "{:?} gave {}", terms, d);
        }
        Err(E::Overflow { .. }) => {}
        Err(e) => prop_assert!(false, "{e:?}"),
    }
    Ok(())
}

proptest! {
    #![proptest_config(persisted(ProptestConfig::with_cases(64)))]

    /// Arbitrary triplets (indices up to n + 1, values of every kind): an error of the
    /// documented kinds or a finite, symmetric matrix; never a panic.
    #[test]
    fn arbitrary_triplets_give_a_typed_error_or_a_finite_matrix(
        n in 0..6usize,
        t in prop::collection::vec(
            (0..8usize, 0..8usize, crate::common::wild()),
            0..12,
        ),
    ) {
        match M::from_triplets(n, &t) {
            Ok(m) => {
                let d = m.to_dense().unwrap();
                prop_assert!(d.iter().all(|x| x.is_finite()));
                prop_assert_eq!(&d, &d.transpose());
            }
            Err(
                E::Empty { .. }
                | E::IndexOutOfRange { .. }
                | E::NonFinite { .. }
                | E::NotSymmetric { .. },
            ) => {}
            Err(e) => prop_assert!(false, "{e:?}"),
        }
    }

    #[test]
    fn combinations_of_huge_matrices_are_finite_or_overflow(seed in any::<u64>()) {
        combination_is_finite_or_an_error(seed)?;
    }
}

fn zero(n: usize) -> M {
    M::from_triplets(n, &[]).unwrap()
}

/// `a` stored by `how`: 0 triplets (diagonal, banded or sparse by structure), 1 dense.
fn store(a: &DMatrix<f64>, how: usize) -> M {
    let n = a.nrows();
    match how {
        0 => {
            let mut t = Vec::new();
            for j in 0..n {
                for i in 0..n {
                    if a[(i, j)] != 0.0 {
                        t.push((i, j, a[(i, j)]));
                    }
                }
            }
            M::from_triplets(n, &t).unwrap()
        }
        _ => M::from_dense(a.clone()).unwrap(),
    }
}

/// Indefinite matrices in every storage: the mass is not positive definite, the
/// damping and stiffness not semidefinite (with the smallest eigenvalue reported).
#[test]
fn indefinite_matrices_in_every_storage() {
    let n = 12;
    let eye = M::diagonal(vec![1.0; n]).unwrap();
    let mut cases: Vec<DMatrix<f64>> = Vec::new();
    // Diagonal with a negative entry; with a zero one (not definite, but semidefinite).
    let mut d = DMatrix::identity(n, n);
    d[(5, 5)] = -1e-3;
    cases.push(d);
    // Tridiagonal, with an eigenvalue below zero: 2 on the diagonal, −1.2 beside it.
    let mut t = DMatrix::zeros(n, n);
    for i in 0..n {
        t[(i, i)] = 2.0;
        if i > 0 {
            t[(i, i - 1)] = -1.2;
            t[(i - 1, i)] = -1.2;
        }
    }
    cases.push(t);
    // Sparse: a far pair (0, 11) whose 2 × 2 block is indefinite, the rest identity.
    let mut s = DMatrix::identity(n, n);
    s[(0, 11)] = 1.5;
    s[(11, 0)] = 1.5;
    cases.push(s);
    // Dense: all ones less a little (rank one, shifted below zero past rounding).
    cases.push(DMatrix::from_element(n, n, 1.0) - DMatrix::identity(n, n) * 1e-9);
    for a in &cases {
        let lo = a.clone().symmetric_eigen().eigenvalues.min();
        assert!(lo < 0.0);
        for how in 0..2 {
            let m = store(a, how);
            let storage = m.storage();
            assert_eq!(
                MdofSystem::from_symmetric(m.clone(), zero(n), zero(n)).err(),
                Some(E::NotPositiveDefinite {
                    name: "mass matrix"
                }),
                "{storage:?}"
            );
            for (name, c, k) in [
                ("damping matrix", m.clone(), zero(n)),
                ("stiffness matrix", zero(n), m.clone()),
            ] {
                match MdofSystem::from_symmetric(eye.clone(), c, k) {
                    Err(E::NotPositiveSemidefinite {
                        name: got,
                        min_eigenvalue,
                    }) => {
                        assert_eq!(got, name);
                        assert!(
                            (min_eigenvalue - lo).abs() <= 1e-12 * a.amax(),
                            "{storage:?}: {min_eigenvalue} vs {lo}"
                        );
                    }
                    r => panic!("{name} {storage:?}: {:?}", r.map(|_| ())),
                }
            }
        }
    }
    // Zero and semidefinite masses in every storage: not positive definite.
    for a in [DMatrix::zeros(n, n), DMatrix::from_element(n, n, 1.0)] {
        for how in 0..2 {
            let m = store(&a, how);
            let r = MdofSystem::from_symmetric(m, zero(n), zero(n));
            assert!(matches!(r, Err(E::NotPositiveDefinite { .. })), "{a}");
        }
    }
    let mut diag = vec![1.0; n];
    diag[3] = 0.0;
    let r = MdofSystem::from_symmetric(M::diagonal(diag).unwrap(), zero(n), zero(n));
    assert!(matches!(r, Err(E::NotPositiveDefinite { .. })));
}

/// `v vᵀ` (rank one), `B Bᵀ` (rank two) and Laplacians: semidefinite, not diagonally
/// dominant (the first two), accepted as damping and stiffness in every storage; also
/// when shifted below zero by a quarter of the documented rounding allowance
/// (`16 n ε max|a|`), and rejected when shifted by four times it.
fn semidefinite_case(n: usize, seed: u64) -> Result<(), TestCaseError> {
    let mut rng = Rng::new(seed);
    let eye = M::diagonal(vec![1.0; n]).unwrap();
    // The support of the vectors: contiguous (a band), scattered (sparse), or all.
    let support: Vec<usize> = match rng.below(3) {
        0 => {
            let len = 1 + rng.below(3.min(n));
            let start = rng.below(n - len + 1);
            (start..start + len).collect()
        }
        1 => (0..n).filter(|_| rng.chance(0.3)).collect(),
        _ => (0..n).collect(),
    };
    let rank = 1 + rng.below(2);
    let mut b = DMatrix::zeros(n, rank);
    for &i in &support {
        for r in 0..rank {
            b[(i, r)] = rng.sym() * 10f64.powf(2.0 * rng.sym());
        }
    }
    let k = &b * b.transpose();
    let k = (&k + k.transpose()) * 0.5;
    if k.amax() == 0.0 {
        return Ok(());
    }
    let allowance = 16.0 * n as f64 * f64::EPSILON * k.amax();
    for shift in [0.0, 0.25 * allowance, 4.0 * allowance] {
        let a = &k - DMatrix::identity(n, n) * shift;
        // Accepted when no eigenvalue is below −allowance / 4, rejected when one is
        // below −2 allowance (the shift leaves k's positive eigenvalues positive).
        let lo = a.clone().symmetric_eigen().eigenvalues.min();
        let accepted = if lo >= -0.25 * allowance - 1e-15 * k.amax() {
            true
        } else if lo < -2.0 * allowance {
            false
        } else {
            continue;
        };
        for how in 0..2 {
            let m = store(&a, how);
            let storage = m.storage();
            let as_k = MdofSystem::from_symmetric(eye.clone(), zero(n), m.clone());
            let as_c = MdofSystem::from_symmetric(eye.clone(), m, zero(n));
            for (what, r) in [("stiffness", as_k), ("damping", as_c)] {
                match accepted {
                    true => prop_assert!(
                        r.is_ok(),
                        "{what} {storage:?}, rank {rank}, shift {shift:e}, λmin {lo:e}: {:?}",
                        r.err()
                    ),
                    false => prop_assert!(
                        matches!(r, Err(E::NotPositiveSemidefinite { .. })),
                        "{what} {storage:?}, shift {shift:e}, λmin {lo:e}: {:?}",
                        r.map(|_| ())
                    ),
                }
            }
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(persisted(ProptestConfig::with_cases(48)))]

    #[test]
    fn semidefinite_but_not_dominant_is_accepted(n in 1..=40usize, seed in any::<u64>()) {
        semidefinite_case(n, seed)?;
    }
}

#[test]
fn sizes_mismatched() {
    let m = M::diagonal(vec![1.0; 3]).unwrap();
    for (c, k, name, dim) in [
        (zero(4), zero(3), "damping matrix", 4),
        (zero(3), zero(2), "stiffness matrix", 2),
    ] {
        assert_eq!(
            MdofSystem::from_symmetric(m.clone(), c, k).err(),
            Some(E::DimensionMismatch {
                name,
                expected: 3,
                rows: dim,
                cols: dim,
            })
        );
    }
    let i = DMatrix::<f64>::identity(3, 3);
    assert!(matches!(
        MdofSystem::new(DMatrix::zeros(3, 2), i.clone(), i.clone()),
        Err(E::NotSquare {
            name: "mass matrix",
            ..
        })
    ));
    assert!(matches!(
        MdofSystem::new(i.clone(), DMatrix::identity(2, 2), i.clone()),
        Err(E::DimensionMismatch {
            name: "damping matrix",
            ..
        })
    ));
    assert!(matches!(
        MdofSystem::new(i.clone(), i.clone(), DMatrix::zeros(3, 4)),
        Err(E::DimensionMismatch {
            name: "stiffness matrix",
            ..
        })
    ));
    assert!(matches!(
        MdofSystem::new(DMatrix::<f64>::zeros(0, 0), i.clone(), i.clone()),
        Err(E::Empty { .. })
    ));
    let mut nan = i.clone();
    nan[(1, 2)] = f64::NAN;
    assert!(matches!(
        MdofSystem::new(i.clone(), i.clone(), nan),
        Err(E::NonFinite { .. })
    ));
    let mut skew = i.clone();
    skew[(0, 2)] = 0.1;
    assert!(matches!(
        MdofSystem::new(i.clone(), skew, i.clone()),
        Err(E::NotSymmetric {
            name: "damping matrix",
            ..
        })
    ));
}

/// f32: the rank-one stiffness accepted, an indefinite mass rejected, in every storage.
#[test]
fn single_precision_definiteness() {
    let n = 9;
    let v: Vec<f32> = (0..n).map(|i| (i as f32 * 0.9).sin() + 0.05).collect();
    let k = DMatrix::<f32>::from_fn(n, n, |i, j| v[i] * v[j]);
    let eye = SymmetricMatrix::<f32>::diagonal(vec![1.0; n]).unwrap();
    let z = SymmetricMatrix::<f32>::from_triplets(n, &[]).unwrap();
    let ks = SymmetricMatrix::from_dense(k.clone()).unwrap();
    assert!(MdofSystem::from_symmetric(eye.clone(), z.clone(), ks).is_ok());
    let mut t = DMatrix::<f32>::identity(n, n);
    t[(0, 8)] = 1.5;
    t[(8, 0)] = 1.5;
    let mut trip = Vec::new();
    for j in 0..n {
        for i in 0..n {
            if t[(i, j)] != 0.0 {
                trip.push((i, j, t[(i, j)]));
            }
        }
    }
    let ms = SymmetricMatrix::from_triplets(n, &trip).unwrap();
    assert!(matches!(ms.storage(), Storage::Sparse { .. }));
    assert!(matches!(
        MdofSystem::from_symmetric(ms, z.clone(), z),
        Err(E::NotPositiveDefinite { .. })
    ));
}
