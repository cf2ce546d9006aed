//! The generalized symmetric eigenproblem `K φ = λ M φ` with its eigenvectors, on scaled
//! copies of `M` and `K` so that nothing overflows for any representable input.

use crate::Real;
use crate::error::{Result, VibrationError};
use crate::numerics::linalg::{factor_mass, max_abs};
use nalgebra::{Cholesky, DMatrix, Dyn};

/// Eigenvalues `λ₁ ≤ λ₂ ≤ …` of `K φ = λ M φ` and `M`-orthonormal eigenvectors (columns,
/// `Φᵀ M Φ = I`), given the Cholesky factor `L Lᵀ = M / sm` of the scaled mass matrix.
pub(crate) fn generalized_eigen<T: Real>(
    chol: &Cholesky<T, Dyn>,
    sm: T,
    k: &DMatrix<T>,
) -> Result<(Vec<T>, DMatrix<T>)> {
    let n = k.nrows();
    let l = chol.l();
    let overflow = VibrationError::Overflow { quantity: "modes" };
    let sk = max_abs(k);
    let (values, y) = if sk == T::zero() {
        (vec![T::zero(); n], DMatrix::identity(n, n))
    } else {
        // A = L⁻¹ (K/sk) L⁻ᵀ by two triangular solves, symmetrised.
        let a = l
            .solve_lower_triangular(&(k / sk))
            .ok_or(overflow.clone())?;
        let a = l
            .solve_lower_triangular(&a.transpose())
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
        let ratio = sk / sm;
        (
            eig.eigenvalues
                .iter()
                .map(|&v| v * ratio)
                .collect::<Vec<T>>(),
            eig.eigenvectors,
        )
    };
    if !values.iter().all(|x| x.finite()) {
        return Err(VibrationError::Overflow {
            quantity: "natural frequencies",
        });
    }
    // φ = L⁻ᵀ y / √sm, so that φᵀ M φ = yᵀ y = 1.
    let phi = l.tr_solve_lower_triangular(&y).ok_or(overflow.clone())? / sm.sqrt();
    if !phi.iter().all(|x| x.finite()) {
        return Err(overflow);
    }
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&a, &b| {
        values[a]
            .partial_cmp(&values[b])
            .unwrap_or(core::cmp::Ordering::Equal)
    });
    let sorted: Vec<T> = order.iter().map(|&i| values[i]).collect();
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

/// As [`generalized_eigen`], factoring `M` here.
pub(crate) fn generalized_eigen_of<T: Real>(
    m: &DMatrix<T>,
    k: &DMatrix<T>,
) -> Result<(Vec<T>, DMatrix<T>)> {
    let sm = max_abs(m);
    let chol = factor_mass(m, sm)?;
    generalized_eigen(&chol, sm, k)
}
