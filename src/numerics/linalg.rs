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

/// The square roots `ω` of the eigenvalues of `K φ = ω² M φ` in ascending order, as
/// [`generalized_eigen`] computes them (without the shapes' sort-order bookkeeping).
pub(crate) fn generalized_frequencies<T: Real>(
    m: &DMatrix<T>,
    k: &DMatrix<T>,
    elements: Option<(&DMatrix<T>, &[T])>,
) -> Result<Vec<T>> {
    let sm = max_abs(m);
    let chol = factor_mass(m, sm)?;
    Ok(generalized_eigen(&chol, sm, m, k, elements)?.omega)
}

/// The result of [`generalized_eigen`].
pub(crate) struct Eigen<T> {
    /// `ω`, ascending.
    pub(crate) omega: Vec<T>,
    /// `Φ`, `M`-orthonormal, the columns in the order of `omega`.
    pub(crate) shapes: DMatrix<T>,
    /// Whether the relatively accurate path was taken (`K` positive definite).
    pub(crate) relative: bool,
}

/// The one eigen path of the crate: the frequencies `ω` (ascending) and the
/// `M`-orthonormal eigenvectors `Φ` (columns in the same order, `Φᵀ M Φ = I`, the largest
/// component of each positive) of `K φ = ω² M φ`, given the Cholesky factor
/// `L Lᵀ = M/s_M` of the scaled mass matrix (which an `MdofSystem` holds).
///
/// `K` is scaled by the power of two `2^s`, `s = e_M + 2h` (`s_M = m_M 2^{e_M}`, `h` half
/// the exponent of `max|K|/2^{e_M}`), exactly, and the frequencies are `ω = √(λ'/m_M)·2^h`,
/// so nothing overflows or underflows while the frequencies are representable and a
/// change of units by powers of two (of `M` and `K` together, or of `K` by an even power)
/// gives the same results bit for bit up to the exact power of two.
///
/// - **`K` positive definite** (the model's `elements` `B`, `k`, `K = B diag(k) Bᵀ`, n of
///   them and none zero, or else the Cholesky factor of `K`): `W = L⁻¹ G'`, `G'` the
///   columns `bⱼ √(kⱼ 2^{−s})` (or the Cholesky factor of `K 2^{−s}`), is orthogonalised
///   by one-sided Jacobi ([`super::jacobi`]), `λ'ⱼ = ‖wⱼ‖²`, each to a small multiple of ε
///   relative to itself for a factor graded by columns.
///   Without elements each `λ'ⱼ` is then replaced by the Rayleigh quotient
///   `φⱼᵀKφⱼ/φⱼᵀMφⱼ` of the stored matrices in compensated arithmetic, which removes the
///   error of the Cholesky factorisation of `K` (second order in the shape's error); a
///   quotient ≤ `(n ε)² ω_max²` is a null vector's (the factorisation succeeded by
///   rounding on a singular `K`) and the next path is taken.
/// - **Otherwise** (rigid-body modes, `K` semidefinite): the symmetric tridiagonal QR
///   eigen solver on `L⁻¹ K' L⁻ᵀ`, whose errors are a multiple of `ε ω_max²` (negative
///   eigenvalues, rounding of a semidefinite `K`, give 0).
pub(crate) fn generalized_eigen<T: Real>(
    chol: &nalgebra::Cholesky<T, nalgebra::Dyn>,
    sm: T,
    m: &DMatrix<T>,
    k: &DMatrix<T>,
    elements: Option<(&DMatrix<T>, &[T])>,
) -> Result<Eigen<T>> {
    let n = k.nrows();
    let l = chol.l();
    let overflow = VibrationError::Overflow {
        quantity: "natural frequencies",
    };
    let sk = max_abs(k);
    let (omega, y, relative) = if sk == T::zero() {
        (vec![T::zero(); n], DMatrix::identity(n, n), false)
    } else {
        // K' = K·2^{−s}, s = e_M + 2h, exact: max|K'| ∈ [1, 4)·2^{e(s_K) − e_M − 2h}.
        let em = split(sm).1;
        let h = (split(sk).1 - em).div_euclid(2);
        let s = em + 2 * h;
        let ks = k.map(|x| ldexp(x, -s));
        let inv_mm = T::one() / split(sm).0;
        let rescale = move |l: T| ldexp((l.max(T::zero()) * inv_mm).sqrt(), h);
        let relative = match relative_eigen(&l, sm, m, &ks, elements, s) {
            Some((lam, y)) => {
                let w: Vec<T> = lam.into_iter().map(&rescale).collect();
                Some((w, y))
            }
            None => None,
        };
        match relative {
            Some((w, y)) => (w, y, true),
            None => {
                // A = L⁻¹ K' L⁻ᵀ by two triangular solves.
                let y = l.solve_lower_triangular(&ks).ok_or(overflow.clone())?;
                let a = l
                    .solve_lower_triangular(&y.transpose())
                    .ok_or(overflow.clone())?;
                if !a.iter().all(|x| x.finite()) {
                    return Err(overflow);
                }
                let a = (&a + a.transpose()) * T::lit(0.5);
                let eig = nalgebra::SymmetricEigen::try_new(a, T::epsilon(), 1000 * n + 1000)
                    .ok_or(VibrationError::NoConvergence {
                        what: "symmetric eigenvalue iteration",
                    })?;
                let w: Vec<T> = eig.eigenvalues.iter().map(|&l| rescale(l)).collect();
                (w, eig.eigenvectors, false)
            }
        }
    };
    if !omega.iter().all(|x| x.finite()) {
        return Err(overflow);
    }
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
    Ok(Eigen {
        omega: sorted,
        shapes,
        relative,
    })
}

/// The eigenvalues `λ'` of `L⁻¹ K' L⁻ᵀ` and its orthonormal eigenvectors by one-sided
/// Jacobi on `W = L⁻¹ G'` (see [`generalized_eigen`]); `None` when `K` is not positive
/// definite (a zero element, or no Cholesky factor) or the iteration fails, for the
/// caller's fallback.
fn relative_eigen<T: Real>(
    l: &DMatrix<T>,
    sm: T,
    m: &DMatrix<T>,
    ks: &DMatrix<T>,
    elements: Option<(&DMatrix<T>, &[T])>,
    s: i32,
) -> Option<(Vec<T>, DMatrix<T>)> {
    let n = ks.nrows();
    let elements = elements.filter(|(b, k)| b.nrows() == n && b.ncols() == n && k.len() == n);
    let given = elements.is_some();
    let g = match elements {
        Some((b, k)) => {
            let mut g = b.clone();
            for (j, &kj) in k.iter().enumerate() {
                g.column_mut(j).scale_mut(ldexp(kj, -s).sqrt());
            }
            g
        }
        None => ks.clone().cholesky()?.l(),
    };
    if (0..n).any(|j| g.column(j).iter().all(|&x| x == T::zero())) {
        return None;
    }
    let mut w = l.solve_lower_triangular(&g)?;
    if !w.iter().all(|x| x.finite()) || !super::jacobi::orthogonalize_columns(&mut w) {
        return None;
    }
    let mut lam = Vec::with_capacity(n);
    for j in 0..n {
        let norm = w.column(j).norm();
        if !(norm.finite() && norm > T::zero()) {
            return None;
        }
        w.column_mut(j).unscale_mut(norm);
        lam.push(norm * norm);
    }
    if !given {
        // The Rayleigh quotients of the stored matrices: ψ = L⁻ᵀ y with ψᵀ(M/s_M)ψ = 1.
        // A quotient below (n ε)² of the largest eigenvalue (or ≤ 0) is that of a null
        // vector of the stored K, whose computed shape is off by O(n ε): K is
        // semidefinite, the Cholesky factorisation succeeded by rounding, and the
        // caller's rigid-body path takes over.
        let psi = l.tr_solve_lower_triangular(&w)?;
        let top = lam.iter().fold(T::zero(), |a, &b| a.max(b));
        let ne = T::lit(n as f64) * T::epsilon();
        let floor = ne * ne * top;
        for (j, l) in lam.iter_mut().enumerate() {
            let v: Vec<T> = psi.column(j).iter().copied().collect();
            let num = super::jacobi::quadratic_form(ks, &v);
            let den = super::jacobi::quadratic_form(m, &v) / sm;
            let q = num / den;
            if !(q.finite() && q > floor) {
                return None;
            }
            *l = q;
        }
    }
    Some((lam, w))
}
