use super::*;
use nalgebra::{DMatrix, DVector};

/// A deterministic pseudo-random number in [−0.5, 0.5).
fn rnd(s: &mut u64) -> f64 {
    *s ^= *s << 13;
    *s ^= *s >> 7;
    *s ^= *s << 17;
    (*s >> 11) as f64 / (1u64 << 53) as f64 - 0.5
}

/// A random SPD matrix with the sparsity of `pattern(i, j)` (diagonally dominant).
fn spd(n: usize, seed: u64, pattern: impl Fn(usize, usize) -> bool) -> DMatrix<f64> {
    let mut s = seed;
    let mut a = DMatrix::zeros(n, n);
    for j in 0..n {
        for i in j + 1..n {
            if pattern(i, j) {
                let v = rnd(&mut s);
                a[(i, j)] = v;
                a[(j, i)] = v;
            }
        }
    }
    for i in 0..n {
        let off: f64 = (0..n).filter(|&j| j != i).map(|j| a[(i, j)].abs()).sum();
        a[(i, i)] = off + 0.5 + rnd(&mut s).abs();
    }
    a
}

fn triplets(a: &DMatrix<f64>) -> Vec<(usize, usize, f64)> {
    let mut t = Vec::new();
    for j in 0..a.ncols() {
        for i in 0..a.nrows() {
            if a[(i, j)] != 0.0 {
                t.push((i, j, a[(i, j)]));
            }
        }
    }
    t
}

fn rel(a: &[f64], b: &[f64]) -> f64 {
    let d = a
        .iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max);
    d / b.iter().fold(0.0_f64, |m, x| m.max(x.abs()))
}

#[test]
fn storage_is_chosen_from_the_structure() {
    let band = spd(30, 1, |i, j| i - j <= 2);
    let s = SymmetricMatrix::from_dense(band.clone()).unwrap();
    assert_eq!(s.storage(), Storage::Banded { bandwidth: 2 });
    assert_eq!(
        SymmetricMatrix::from_triplets(30, &triplets(&band))
            .unwrap()
            .storage(),
        Storage::Banded { bandwidth: 2 }
    );
    // A far corner entry makes the band wide and mostly empty: sparse, or dense.
    let arrow = spd(30, 2, |i, j| i - j == 1 || j == 0);
    let s = SymmetricMatrix::from_triplets(30, &triplets(&arrow)).unwrap();
    assert_eq!(
        s.storage(),
        Storage::Sparse {
            nonzeros: 30 + 29 + 28
        }
    );
    assert_eq!(s.bandwidth(), 29);
    assert_eq!(
        SymmetricMatrix::from_dense(arrow.clone())
            .unwrap()
            .storage(),
        Storage::Dense
    );
    assert_eq!(s.to_dense().unwrap(), arrow);
    for i in 0..30 {
        for j in 0..30 {
            assert_eq!(s[(i, j)], arrow[(i, j)]);
        }
    }
}

#[test]
fn products_match_dense_in_every_storage() {
    let n = 40;
    let mut seed = 7;
    let x: Vec<f64> = (0..n).map(|_| rnd(&mut seed)).collect();
    let cases = [
        spd(n, 3, |_, _| false),
        spd(n, 4, |i, j| i - j == 1),
        spd(n, 5, |i, j| i - j <= 4),
        spd(n, 6, |i, j| (i * 7 + j * 3) % 11 == 0),
        spd(n, 8, |_, _| true),
    ];
    for a in &cases {
        let dense_y = a * DVector::from_column_slice(&x);
        for s in [
            SymmetricMatrix::from_dense(a.clone()).unwrap(),
            SymmetricMatrix::from_triplets(n, &triplets(a)).unwrap(),
        ] {
            let mut y = vec![1.0; n];
            s.mul_vec(&x, &mut y);
            assert!(rel(&y, dense_y.as_slice()) < 1e-15, "{:?}", s.storage());
            let mut r = vec![0.5; n];
            s.mul_acc(2.0, &mut r, -1.0, &x);
            let expect: Vec<f64> = dense_y.iter().map(|v| 1.0 - v).collect();
            assert!(rel(&r, &expect) < 1e-15);
            let q = s.half_quadratic_form(&x);
            let qd = 0.5 * DVector::from_column_slice(&x).dot(&dense_y);
            assert!((q - qd).abs() < 1e-14 * qd.abs());
        }
    }
}

#[test]
fn factor_solves_in_every_storage() {
    let n = 60;
    let mut seed = 11;
    let b: Vec<f64> = (0..n).map(|_| rnd(&mut seed)).collect();
    let cases = [
        spd(n, 3, |_, _| false),
        spd(n, 4, |i, j| i - j == 1),
        spd(n, 5, |i, j| i - j <= 5),
        // A scrambled band: reverse Cuthill–McKee finds the band again.
        spd(n, 6, |i, j| {
            let p = |k: usize| (k * 37) % 61 % 60;
            p(i).abs_diff(p(j)) <= 2
        }),
        spd(n, 9, |_, _| true),
    ];
    for a in &cases {
        let exact = a
            .clone()
            .cholesky()
            .unwrap()
            .solve(&DVector::from_column_slice(&b));
        for s in [
            SymmetricMatrix::from_dense(a.clone()).unwrap(),
            SymmetricMatrix::from_triplets(n, &triplets(a)).unwrap(),
        ] {
            let f = SymmetricFactor::new(&s, "test").unwrap();
            let mut x = b.clone();
            f.solve(&mut x);
            assert!(rel(&x, exact.as_slice()) < 1e-13, "{:?}", s.storage());
        }
    }
}

#[test]
fn reordering_shrinks_a_scrambled_band() {
    let n = 200;
    let p = |k: usize| (k * 89) % 200;
    let a = spd(n, 3, |i, j| p(i).abs_diff(p(j)) <= 1);
    let s = SymmetricMatrix::from_triplets(n, &triplets(&a)).unwrap();
    assert!(matches!(s.storage(), Storage::Sparse { .. }));
    let f = SymmetricFactor::new(&s, "test").unwrap();
    // A path graph reordered is tridiagonal: 2n − 1 entries in the factor.
    assert_eq!(f.stored_entries(), 2 * n - 1);
}

#[test]
fn indefinite_and_semidefinite() {
    let k = SymmetricMatrix::tridiagonal(vec![1.0, 2.0, 1.0], vec![-1.0, -1.0]).unwrap();
    assert!(k.is_semidefinite());
    let bad = SymmetricMatrix::tridiagonal(vec![1.0, -0.5, 1.0], vec![0.1, 0.1]).unwrap();
    assert!(!bad.is_semidefinite());
    assert!(matches!(
        SymmetricFactor::new(&bad, "bad"),
        Err(VibrationError::NotPositiveDefinite { name: "bad" })
    ));
    // Not diagonally dominant, yet semidefinite: the shifted factorisation proves it.
    let v = [1.0, 2.0, -3.0, 0.5];
    let mut t = Vec::new();
    for i in 0..4 {
        for j in 0..4 {
            t.push((i, j, v[i] * v[j]));
        }
    }
    let rank_one = SymmetricMatrix::from_triplets(4, &t).unwrap();
    assert!(rank_one.is_semidefinite());
    assert!(
        !SymmetricMatrix::diagonal(vec![1.0, -1e-3])
            .unwrap()
            .is_semidefinite()
    );
    assert!(
        SymmetricMatrix::diagonal(vec![0.0, 0.0])
            .unwrap()
            .is_semidefinite()
    );
}

#[test]
fn pencil_combines_and_refactors() {
    let n = 50;
    let m = SymmetricMatrix::diagonal((0..n).map(|i| 1.0 + i as f64 * 0.01).collect()).unwrap();
    let c = SymmetricMatrix::from_triplets(n, &triplets(&spd(n, 2, |i, j| i - j == 3))).unwrap();
    let k = SymmetricMatrix::from_dense(spd(n, 3, |i, j| i - j == 1)).unwrap();
    let mut p = Pencil::new(&m, &c, &k).unwrap();
    let mut f = p.factor(1.0, 0.1, 0.01, "e").unwrap();
    let mut seed = 5;
    let b: Vec<f64> = (0..n).map(|_| rnd(&mut seed)).collect();
    for (a1, a2, a3) in [(1.0, 0.1, 0.01), (0.5, 2.0, 3.0)] {
        p.refactor(a1, a2, a3, &mut f, "e").unwrap();
        let e =
            m.to_dense().unwrap() * a1 + c.to_dense().unwrap() * a2 + k.to_dense().unwrap() * a3;
        let exact = e.cholesky().unwrap().solve(&DVector::from_column_slice(&b));
        let mut x = b.clone();
        f.solve(&mut x);
        assert!(rel(&x, exact.as_slice()) < 1e-13);
    }
}

#[test]
fn constructors_reject_bad_input() {
    assert!(matches!(
        SymmetricMatrix::<f64>::diagonal(vec![]),
        Err(VibrationError::Empty { .. })
    ));
    assert!(matches!(
        SymmetricMatrix::diagonal(vec![1.0, f64::NAN]),
        Err(VibrationError::NonFinite { .. })
    ));
    assert!(matches!(
        SymmetricMatrix::tridiagonal(vec![1.0, 2.0], vec![]),
        Err(VibrationError::LengthMismatch { .. })
    ));
    assert!(matches!(
        SymmetricMatrix::from_triplets(2, &[(2, 0, 1.0)]),
        Err(VibrationError::IndexOutOfRange { index: 2, .. })
    ));
    assert!(matches!(
        SymmetricMatrix::from_triplets(2, &[(0, 0, f64::MAX), (0, 0, f64::MAX)]),
        Err(VibrationError::NonFinite { .. })
    ));
    assert!(matches!(
        SymmetricMatrix::from_dense(DMatrix::from_row_slice(2, 2, &[1.0, 2.0, 2.5, 1.0])),
        Err(VibrationError::NotSymmetric { .. })
    ));
    let a = SymmetricMatrix::diagonal(vec![1.0; 2]).unwrap();
    let b = SymmetricMatrix::diagonal(vec![1.0; 3]).unwrap();
    assert!(matches!(
        SymmetricMatrix::combination(&[(1.0, &a), (1.0, &b)]),
        Err(VibrationError::DimensionMismatch { .. })
    ));
    let big = SymmetricMatrix::diagonal(vec![f64::MAX; 2]).unwrap();
    assert!(matches!(
        SymmetricMatrix::combination(&[(2.0, &big)]),
        Err(VibrationError::Overflow { .. })
    ));
}

#[test]
fn single_precision() {
    let k = SymmetricMatrix::tridiagonal(vec![2.0_f32; 20], vec![-1.0; 19]).unwrap();
    let f = SymmetricFactor::new(&k, "k").unwrap();
    let mut x = vec![1.0_f32; 20];
    f.solve(&mut x);
    let mut y = vec![0.0_f32; 20];
    k.mul_vec(&x, &mut y);
    assert!(y.iter().all(|v| (v - 1.0).abs() < 1e-4));
}
