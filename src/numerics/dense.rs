//! Dense symmetric decompositions at LAPACK speed, by faer: the Cholesky factor, the
//! triangular solves and the symmetric eigen-decomposition (blocked Householder
//! tridiagonalisation, divide and conquer), for the large dense eigen path.
//!
//! nalgebra matrices are column-major, as faer's, so the conversions are plain copies.

use crate::Real;
use faer::{Mat, MatRef, Side};
use nalgebra::DMatrix;

fn to_faer<T: Real>(a: &DMatrix<T>) -> MatRef<'_, T> {
    MatRef::from_column_major_slice(a.as_slice(), a.nrows(), a.ncols())
}

fn to_nalgebra<T: Real>(a: MatRef<'_, T>) -> DMatrix<T> {
    DMatrix::from_fn(a.nrows(), a.ncols(), |i, j| a[(i, j)])
}

/// The lower Cholesky factor `L` of a symmetric positive definite `a` (its lower
/// triangle read), `None` if `a` is not positive definite to working precision.
pub(crate) fn cholesky<T: Real>(a: &DMatrix<T>) -> Option<Mat<T>> {
    let n = a.nrows();
    if (0..n).all(|j| (j + 1..n).all(|i| a[(i, j)] == T::zero())) {
        let d: Vec<T> = (0..n).map(|i| a[(i, i)]).collect();
        return match d.iter().all(|&x| x > T::zero() && x.finite()) {
            true => Some(Mat::from_fn(n, n, |i, j| {
                if i == j { d[i].sqrt() } else { T::zero() }
            })),
            false => None,
        };
    }
    let llt = to_faer(a).llt(Side::Lower).ok()?;
    let l = llt.L().to_owned();
    let finite = (0..l.ncols()).all(|j| (j..l.nrows()).all(|i| l[(i, j)].finite()));
    finite.then_some(l)
}

/// `L⁻¹ A L⁻ᵀ` for a lower triangular `l` and a symmetric `a` (symmetrised); a
/// diagonal scaling when `l` is diagonal.
pub(crate) fn congruence<T: Real>(l: &Mat<T>, a: &DMatrix<T>) -> Mat<T> {
    let n = a.nrows();
    if (0..n).all(|j| (j + 1..n).all(|i| l[(i, j)] == T::zero())) {
        return Mat::from_fn(n, n, |i, j| {
            let (p, q) = if i >= j { (i, j) } else { (j, i) };
            a[(p, q)] / l[(p, p)] / l[(q, q)]
        });
    }
    let mut y = to_faer(a).to_owned();
    l.solve_lower_triangular_in_place(y.as_mut());
    let mut z = y.transpose().to_owned();
    l.solve_lower_triangular_in_place(z.as_mut());
    let half = T::lit(0.5);
    Mat::from_fn(n, n, |i, j| (z[(i, j)] + z[(j, i)]) * half)
}

/// `L⁻ᵀ Y` for a lower triangular `l`.
pub(crate) fn back_transform<T: Real>(l: &Mat<T>, y: MatRef<'_, T>) -> DMatrix<T> {
    let n = l.nrows();
    if (0..n).all(|j| (j + 1..n).all(|i| l[(i, j)] == T::zero())) {
        return DMatrix::from_fn(n, y.ncols(), |i, j| y[(i, j)] / l[(i, i)]);
    }
    let mut x = y.to_owned();
    l.transpose().solve_upper_triangular_in_place(x.as_mut());
    to_nalgebra(x.as_ref())
}

/// The eigenvalues of the symmetric `a`, ascending, and its orthonormal eigenvectors
/// (columns in the same order) when `vectors`; `None` if the iteration fails.
pub(crate) fn symmetric_eigen<T: Real>(
    a: &Mat<T>,
    vectors: bool,
) -> Option<(Vec<T>, Option<Mat<T>>)> {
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
