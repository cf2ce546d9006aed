//! Dense symmetric decompositions at LAPACK speed, by faer: the Cholesky factor, the
//! triangular solves and the symmetric eigen-decomposition (blocked Householder
//! tridiagonalisation, divide and conquer), for the large dense eigen path.
//!
//! nalgebra matrices are column-major, as faer's, so the conversions are plain copies.
//! Everything here is in `f64` (an `f32` problem is solved in `f64`, then rounded), so
//! that faer's generic code is compiled once.

use faer::{Mat, MatRef, Side};
use nalgebra::DMatrix;

type T = f64;

fn to_faer(a: &DMatrix<T>) -> MatRef<'_, T> {
    MatRef::from_column_major_slice(a.as_slice(), a.nrows(), a.ncols())
}

fn to_nalgebra(a: MatRef<'_, T>) -> DMatrix<T> {
    DMatrix::from_fn(a.nrows(), a.ncols(), |i, j| a[(i, j)])
}

/// The lower Cholesky factor `L` of a symmetric positive definite `a` (its lower
/// triangle read), `None` if `a` is not positive definite to working precision.
pub(crate) fn cholesky(a: &DMatrix<T>) -> Option<Mat<T>> {
    let n = a.nrows();
    if (0..n).all(|j| (j + 1..n).all(|i| a[(i, j)] == 0.0)) {
        let d: Vec<T> = (0..n).map(|i| a[(i, i)]).collect();
        return match d.iter().all(|&x| x > 0.0 && x.is_finite()) {
            true => Some(Mat::from_fn(
                n,
                n,
                |i, j| {
                    if i == j { d[i].sqrt() } else { 0.0 }
                },
            )),
            false => None,
        };
    }
    let llt = to_faer(a).llt(Side::Lower).ok()?;
    let l = llt.L().to_owned();
    let finite = (0..l.ncols()).all(|j| (j..l.nrows()).all(|i| l[(i, j)].is_finite()));
    finite.then_some(l)
}

/// `L⁻¹ A L⁻ᵀ` for a lower triangular `l` and a symmetric `a` (symmetrised); a
/// diagonal scaling when `l` is diagonal.
pub(crate) fn congruence(l: &Mat<T>, a: &DMatrix<T>) -> Mat<T> {
    let n = a.nrows();
    if (0..n).all(|j| (j + 1..n).all(|i| l[(i, j)] == 0.0)) {
        return Mat::from_fn(n, n, |i, j| {
            let (p, q) = if i >= j { (i, j) } else { (j, i) };
            a[(p, q)] / l[(p, p)] / l[(q, q)]
        });
    }
    let mut y = to_faer(a).to_owned();
    l.solve_lower_triangular_in_place(y.as_mut());
    let mut z = y.transpose().to_owned();
    l.solve_lower_triangular_in_place(z.as_mut());
    let half = 0.5;
    Mat::from_fn(n, n, |i, j| (z[(i, j)] + z[(j, i)]) * half)
}

/// `L⁻ᵀ Y` for a lower triangular `l`.
pub(crate) fn back_transform(l: &Mat<T>, y: MatRef<'_, T>) -> DMatrix<T> {
    let n = l.nrows();
    if (0..n).all(|j| (j + 1..n).all(|i| l[(i, j)] == 0.0)) {
        return DMatrix::from_fn(n, y.ncols(), |i, j| y[(i, j)] / l[(i, i)]);
    }
    let mut x = y.to_owned();
    l.transpose().solve_upper_triangular_in_place(x.as_mut());
    to_nalgebra(x.as_ref())
}

/// The eigenvalues of the symmetric `a`, ascending, and its orthonormal eigenvectors
/// (columns in the same order) when `vectors`; `None` if the iteration fails.
pub(crate) fn symmetric_eigen(a: &Mat<T>, vectors: bool) -> Option<(Vec<T>, Option<Mat<T>>)> {
    if vectors {
        let e = a.self_adjoint_eigen(Side::Lower).ok()?;
        let s = e.S();
        let values = (0..a.nrows()).map(|i| s[i]).collect();
        Some((values, Some(e.U().to_owned())))
    } else {
        a.self_adjoint_eigenvalues(Side::Lower)
            .ok()
            .map(|v| (v, None))
    }
}
