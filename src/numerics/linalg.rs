//! Scaled dense linear algebra: nothing overflows for any representable input.

use super::scale::{even, ldexp, split};
use crate::Real;
use crate::error::{Result, VibrationError};
use nalgebra::DMatrix;

/// Largest absolute entry.
pub(crate) fn max_abs<T: Real>(a: &DMatrix<T>) -> T {
    a.iter().fold(T::zero(), |s, x| s.max(x.abs()))
}

/// Cholesky factor of `m / scale` (scaled so nothing overflows), `scale = max|mᵢⱼ|`.
pub(crate) fn factor_mass<T: Real>(
    m: &DMatrix<T>,
    scale: T,
) -> Result<nalgebra::Cholesky<T, nalgebra::Dyn>> {
    let not_pd = VibrationError::NotPositiveDefinite {
        name: "mass matrix",
    };
    if !scale.finite() || scale <= T::zero() {
        return Err(not_pd);
    }
    let chol = nalgebra::Cholesky::new(m / scale).ok_or(not_pd.clone())?;
    if chol.l_dirty().iter().all(|x| x.finite()) {
        Ok(chol)
    } else {
        Err(not_pd)
    }
}

/// The square roots `ω` of the eigenvalues of `K φ = ω² M φ` in ascending order
/// (negative eigenvalues, rounding of a semidefinite `K`, give 0), computed on copies of
/// `M` and `K` divided by their largest entries `s_M`, `s_K` (so the scaled matrices, and
/// hence the results, are the same bit for bit after a change of units by powers of
/// two), and rescaled once by `√(s_K/s_M)` formed on mantissas, so that no intermediate
/// overflows or underflows while the frequencies are representable.
pub(crate) fn generalized_frequencies<T: Real>(m: &DMatrix<T>, k: &DMatrix<T>) -> Result<Vec<T>> {
    let sm = max_abs(m);
    let chol = factor_mass(m, sm)?;
    Ok(generalized_eigen(&chol, sm, k)?.0)
}

/// The one eigen path of the crate: the frequencies `ω` (ascending, as
/// [`generalized_frequencies`]) and the `M`-orthonormal eigenvectors `Φ` (columns in the
/// same order, `Φᵀ M Φ = I`, the largest component of each positive) of `K φ = ω² M φ`,
/// given the Cholesky factor `L Lᵀ = M/s_M` of the scaled mass matrix (which an
/// `MdofSystem` holds).
pub(crate) fn generalized_eigen<T: Real>(
    chol: &nalgebra::Cholesky<T, nalgebra::Dyn>,
    sm: T,
    k: &DMatrix<T>,
) -> Result<(Vec<T>, DMatrix<T>)> {
    let n = k.nrows();
    let l = chol.l();
    let overflow = VibrationError::Overflow {
        quantity: "natural frequencies",
    };
    let sk = max_abs(k);
    let (omega, y) = if sk == T::zero() {
        (vec![T::zero(); n], DMatrix::identity(n, n))
    } else {
        // A = L⁻¹ K' L⁻ᵀ with K' = K/s_K, by two triangular solves.
        let y = l
            .solve_lower_triangular(&(k / sk))
            .ok_or(overflow.clone())?;
        let a = l
            .solve_lower_triangular(&y.transpose())
            .ok_or(overflow.clone())?;
        if !a.iter().all(|x| x.finite()) {
            return Err(overflow);
        }
        let a = (&a + a.transpose()) * T::lit(0.5);
        let eig = nalgebra::SymmetricEigen::try_new(a, T::epsilon(), 1000 * n + 1000).ok_or(
            VibrationError::NoConvergence {
                what: "symmetric eigenvalue iteration",
            },
        )?;
        // ω = √(λ'·s_K/s_M) with s_K/s_M = (mk/mm)·2^{ek − em}, the exponent made even.
        let ((mk, ek), (mm, em)) = (split(sk), split(sm));
        let (r, e) = even(mk / mm, ek - em);
        let w: Vec<T> = eig
            .eigenvalues
            .iter()
            .map(|&l| ldexp((l.max(T::zero()) * r).sqrt(), e / 2))
            .collect();
        if !w.iter().all(|x| x.finite()) {
            return Err(overflow);
        }
        (w, eig.eigenvectors)
    };
    // φ = L⁻ᵀ y / √s_M, so that φᵀ M φ = yᵀ y = 1 (√s_M on mantissas: no overflow).
    let phi = l.tr_solve_lower_triangular(&y).ok_or(overflow.clone())?;
    let (ms, es) = even(split(sm).0, split(sm).1);
    let inv_root = T::one() / ms.sqrt();
    let phi = phi.map(|x| ldexp(x * inv_root, -es / 2));
    if !phi.iter().all(|x| x.finite()) {
        return Err(VibrationError::Overflow {
            quantity: "mode shapes",
        });
    }
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&a, &b| {
        omega[a]
            .partial_cmp(&omega[b])
            .unwrap_or(core::cmp::Ordering::Equal)
    });
    let sorted: Vec<T> = order.iter().map(|&i| omega[i]).collect();
    let mut shapes = DMatrix::zeros(n, n);
    for (col, &i) in order.iter().enumerate() {
        // Sign convention: the largest component (the first of equal ones) is positive.
        let v = phi.column(i);
        let mut big = 0;
        for r in 0..n {
            if v[r].abs() > v[big].abs() * (T::one() + T::lit(64.0) * T::epsilon()) {
                big = r;
            }
        }
        let sign = if v[big] < T::zero() {
            -T::one()
        } else {
            T::one()
        };
        shapes.set_column(col, &(v * sign));
    }
    Ok((sorted, shapes))
}
