//! Scaled dense linear algebra: nothing overflows for any representable input.

use super::scale::{even, ldexp, split};
use crate::Real;
use crate::error::{Result, VibrationError};
use nalgebra::{DMatrix, DVectorViewMut};

/// From this many unknowns on, [`SpdFactor::solve`] hands the substitutions to nalgebra.
const SMALL: usize = 16;

/// Largest absolute entry.
pub(crate) fn max_abs<T: Real>(a: &DMatrix<T>) -> T {
    a.iter().fold(T::zero(), |s, x| s.max(x.abs()))
}

/// The one scaled Cholesky factorisation of a symmetric positive definite matrix:
/// `A = s L Lᵀ` with `s = max |Aᵢⱼ|`, so that the factorisation cannot overflow for any
/// representable `A`. [`solve`](Self::solve) works in place on a slice without
/// allocating (the step of an implicit integrator, the acceleration of an
/// [`MdofSystem`](crate::MdofSystem)); [`lower`](Self::lower),
/// [`unit_solve`](Self::unit_solve) and [`unit_inverse`](Self::unit_inverse) serve the
/// matrix work on `A/s = L Lᵀ` (the eigen path, `M⁻¹K`).
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct SpdFactor<T> {
    /// `L`, lower triangular (zero above the diagonal), `L Lᵀ = A/s`.
    l: DMatrix<T>,
    scale: T,
}

impl<T: Real> SpdFactor<T> {
    /// Factors `a` (square, symmetric: only its lower triangle is read).
    ///
    /// # Errors
    ///
    /// [`NotPositiveDefinite`](VibrationError::NotPositiveDefinite) (with `name`) if `a`
    /// is zero, not finite, or not positive definite to working precision.
    pub(crate) fn new(a: &DMatrix<T>, name: &'static str) -> Result<Self> {
        Self::in_place(a.clone(), name)
    }

    /// [`new`](Self::new) in the storage of `a`, which becomes the factor's: no
    /// allocation ([`into_storage`](Self::into_storage) hands it back).
    pub(crate) fn in_place(mut a: DMatrix<T>, name: &'static str) -> Result<Self> {
        let err = VibrationError::NotPositiveDefinite { name };
        let scale = max_abs(&a);
        if !(scale.finite() && scale > T::zero()) {
            return Err(err);
        }
        a /= scale;
        let l = nalgebra::Cholesky::new(a).ok_or(err.clone())?.unpack();
        if l.iter().all(|x| x.finite()) {
            Ok(Self { l, scale })
        } else {
            Err(err)
        }
    }

    /// Factors `a` (of this factor's dimension) in this factor's storage: no
    /// allocation. On an error the factor is left unusable.
    pub(crate) fn refactor(&mut self, a: &DMatrix<T>, name: &'static str) -> Result<()> {
        let mut l = core::mem::replace(&mut self.l, DMatrix::zeros(0, 0));
        l.copy_from(a);
        *self = Self::in_place(l, name)?;
        Ok(())
    }

    /// `s = max |Aᵢⱼ|`.
    pub(crate) fn scale(&self) -> T {
        self.scale
    }

    /// `L` of `L Lᵀ = A/s`.
    pub(crate) fn lower(&self) -> &DMatrix<T> {
        &self.l
    }

    /// `b ← A⁻¹ b`, in place, without allocating (`b` has the dimension of `A`).
    ///
    /// Below [`SMALL`] unknowns by substitution loops written for a handful of them (row
    /// by row, each unknown's sum in one accumulator); from there on by nalgebra's
    /// triangular solves on the same `L`, whose column sweeps and unrolled sums are the
    /// faster for more unknowns. Both are the usual backward-stable substitutions.
    #[inline]
    pub(crate) fn solve(&self, b: &mut [T]) {
        let n = b.len();
        if n == 1 {
            let l = self.l[(0, 0)];
            b[0] = b[0] / (l * l) / self.scale;
            return;
        }
        if n < SMALL {
            self.substitute(b);
        } else {
            let mut v = DVectorViewMut::from_slice(b, n);
            self.l.solve_lower_triangular_unchecked_mut(&mut v);
            self.l.tr_solve_lower_triangular_unchecked_mut(&mut v);
        }
        for x in b.iter_mut() {
            *x /= self.scale;
        }
    }

    /// `(L Lᵀ)⁻¹ B = s A⁻¹ B`.
    pub(crate) fn unit_solve(&self, b: &DMatrix<T>) -> DMatrix<T> {
        let mut x = b.clone();
        self.l.solve_lower_triangular_unchecked_mut(&mut x);
        self.l.tr_solve_lower_triangular_unchecked_mut(&mut x);
        x
    }

    /// `(L Lᵀ)⁻¹ = s A⁻¹`.
    pub(crate) fn unit_inverse(&self) -> DMatrix<T> {
        let n = self.l.nrows();
        self.unit_solve(&DMatrix::identity(n, n))
    }

    /// `b ← (L Lᵀ)⁻¹ b` by forward and back substitution, each unknown from its row
    /// (`L` is column-major: `L[i, j]` at `j n + i`).
    #[inline]
    fn substitute(&self, b: &mut [T]) {
        let n = b.len();
        let l = self.l.as_slice();
        for i in 0..n {
            let mut s = b[i];
            for j in 0..i {
                s -= l[j * n + i] * b[j];
            }
            b[i] = s / l[i * n + i];
        }
        for i in (0..n).rev() {
            let mut s = b[i];
            for j in i + 1..n {
                s -= l[i * n + j] * b[j];
            }
            b[i] = s / l[i * n + i];
        }
    }
}

/// The square roots `ω` of the eigenvalues of `K φ = ω² M φ` in ascending order, as
/// [`eigen_pair`] computes them (without the shapes).
pub(crate) fn generalized_frequencies<T: Real>(
    m: &DMatrix<T>,
    k: &DMatrix<T>,
    elements: Option<(&DMatrix<T>, &[T])>,
) -> Result<Vec<T>> {
    Ok(eigen_pair(m, k, elements, false)?.omega)
}

/// Up to this many degrees of freedom the eigen path is [`generalized_eigen`]'s (each
/// frequency relatively accurate for a positive definite `K`); beyond, [`large_eigen`]'s
/// (faer's dense decompositions).
pub(crate) const DENSE_LIMIT: usize = 256;

/// The frequencies and (if `vectors`) the M-orthonormal shapes of `K φ = ω² M φ`, by
/// the path for the size (see [`DENSE_LIMIT`]); without `vectors` on the large path the
/// shapes are a 0 × 0 matrix.
pub(crate) fn eigen_pair<T: Real>(
    m: &DMatrix<T>,
    k: &DMatrix<T>,
    elements: Option<(&DMatrix<T>, &[T])>,
    vectors: bool,
) -> Result<Eigen<T>> {
    if m.nrows() <= DENSE_LIMIT {
        let mass = SpdFactor::new(m, "mass matrix")?;
        return generalized_eigen(&mass, m, k, elements);
    }
    large_eigen(m, k, elements, vectors)
}

/// Below this fraction of the largest, an eigenvalue of the large path is refined (see
/// [`large_eigen`]).
const REFINE_BELOW: f64 = 1e-3;

/// The eigen path beyond [`DENSE_LIMIT`] degrees of freedom, on faer's blocked
/// decompositions: with `M' = M 2^{−e_M}` and `K' = K 2^{−s}` (the exact power-of-two
/// scaling of [`generalized_eigen`]), `M' = L Lᵀ` (`L` diagonal for a diagonal `M`), the
/// eigenvalues `λ'` and vectors `Y` of `L⁻¹ K' L⁻ᵀ`, `φ = L⁻ᵀ Y 2^{−e_M/2}` and
/// `ω = √λ' 2^h`.
///
/// Those eigenvalues carry errors of a few `ε λ'_max`, large relative to the lowest
/// ones, so every `λ'` below `REFINE_BELOW · λ'_max` is refined by the Rayleigh quotient
/// `ψᵀK'ψ / ψᵀM'ψ` of its shape `ψ = L⁻ᵀ y` in compensated arithmetic (`ψᵀK'ψ` as
/// `Σ kⱼ (bⱼᵀψ)²` from the model's `elements` when it has them), whose error is of
/// second order in the shape's (the shapes are computed for that when they were not
/// asked for).
fn large_eigen<T: Real>(
    m: &DMatrix<T>,
    k: &DMatrix<T>,
    elements: Option<(&DMatrix<T>, &[T])>,
    vectors: bool,
) -> Result<Eigen<T>> {
    let wide = |a: &DMatrix<T>| a.map(|x| x.to_f64());
    let b = elements.map(|(b, e)| (wide(b), e.iter().map(|x| x.to_f64()).collect::<Vec<_>>()));
    let e = large_eigen_f64(
        &wide(m),
        &wide(k),
        b.as_ref().map(|(b, e)| (b, e.as_slice())),
        vectors,
    )?;
    let omega: Vec<T> = e.omega.iter().map(|&w| T::lit(w)).collect();
    let shapes = e.shapes.map(T::lit);
    if !omega.iter().all(|x| x.finite()) {
        return Err(VibrationError::Overflow {
            quantity: "natural frequencies",
        });
    }
    if !shapes.iter().all(|x| x.finite()) {
        return Err(VibrationError::Overflow {
            quantity: "mode shapes",
        });
    }
    Ok(Eigen {
        omega,
        shapes,
        relative: false,
    })
}

/// The nonzero entries `(row, value)` of each column of `a`, in row order.
fn nonzero_columns(a: &DMatrix<f64>) -> Vec<Vec<(usize, f64)>> {
    a.column_iter()
        .map(|c| {
            c.iter()
                .enumerate()
                .filter(|(_, x)| **x != 0.0)
                .map(|(i, &x)| (i, x))
                .collect()
        })
        .collect()
}

/// [`jacobi::quadratic_form`](super::jacobi::quadratic_form) of the symmetric matrix
/// whose columns (rows) are `columns` ([`nonzero_columns`]): the same compensated sums.
fn sparse_quadratic_form(columns: &[Vec<(usize, f64)>], v: &[f64]) -> f64 {
    super::jacobi::dot2(
        columns
            .iter()
            .zip(v)
            .map(|(col, &vi)| (vi, super::jacobi::dot2(col.iter().map(|&(r, x)| (x, v[r]))))),
    )
}

/// [`large_eigen`] in `f64`: compiled once.
fn large_eigen_f64(
    m: &DMatrix<f64>,
    k: &DMatrix<f64>,
    elements: Option<(&DMatrix<f64>, &[f64])>,
    vectors: bool,
) -> Result<Eigen<f64>> {
    type T = f64;
    let n = m.nrows();
    let overflow = VibrationError::Overflow {
        quantity: "natural frequencies",
    };
    let not_pd = VibrationError::NotPositiveDefinite {
        name: "mass matrix",
    };
    let (sm, sk) = (max_abs(m), max_abs(k));
    if !(sm.finite() && sm > 0.0) {
        return Err(not_pd);
    }
    let em = split(sm).1;
    let (h, s) = if sk == 0.0 {
        (0, em)
    } else {
        let h = (split(sk).1 - em).div_euclid(2);
        (h, em + 2 * h)
    };
    let ms = m.map(|x| ldexp(x, -em));
    let ks = k.map(|x| ldexp(x, -s));
    let l = super::dense::cholesky(&ms).ok_or(not_pd)?;
    let a = super::dense::congruence(&l, &ks);
    if !(0..n).all(|j| (0..n).all(|i| a[(i, j)].finite())) {
        return Err(overflow);
    }
    let no_convergence = VibrationError::NoConvergence {
        what: "symmetric eigenvalue iteration",
    };
    let (mut lam, mut y) =
        super::dense::symmetric_eigen(&a, vectors).ok_or(no_convergence.clone())?;
    let threshold = (REFINE_BELOW) * lam[n - 1];
    if y.is_none() && lam[0] < threshold {
        // Low eigenvalues to refine: their shapes are needed.
        (lam, y) = super::dense::symmetric_eigen(&a, true).ok_or(no_convergence)?;
    }
    let psi = y.map(|y| super::dense::back_transform(&l, y.as_ref()));
    let elements = elements.filter(|(b, e)| b.nrows() == n && b.ncols() == e.len());
    if let Some(psi) = &psi {
        // The nonzero entries by columns, once: each refinement then costs O(nnz), with
        // the same compensated sums over the same terms as the dense forms.
        let refined = lam.iter().take_while(|l| **l < threshold).count();
        let (kc, mc) = (nonzero_columns(&ks), nonzero_columns(&ms));
        let bc = elements.map(|(b, e)| (nonzero_columns(b), e));
        for (j, l) in lam.iter_mut().enumerate().take(refined) {
            let v: Vec<T> = psi.column(j).iter().copied().collect();
            // ψᵀK'ψ: from the elements, a sum of nonnegative terms kⱼ(bⱼᵀψ)² (no
            // cancellation, and the soft elements the assembled K rounds away kept).
            let num = match &bc {
                Some((b, e)) => b
                    .iter()
                    .zip(e.iter())
                    .map(|(bj, &kj)| {
                        let d = super::jacobi::dot2(bj.iter().map(|&(i, b)| (b, v[i])));
                        ldexp(kj, -s) * d * d
                    })
                    .fold(0.0, |a, x| a + x),
                None => sparse_quadratic_form(&kc, &v),
            };
            let q = num / sparse_quadratic_form(&mc, &v);
            if q.finite() {
                *l = q.max(0.0);
            }
        }
    }
    // The refined values may reorder close neighbours: ascending again, the shapes with
    // them.
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&a, &b| lam[a].total_cmp(&lam[b]));
    if order.iter().enumerate().any(|(i, &j)| i != j) {
        lam = order.iter().map(|&j| lam[j]).collect();
    }
    let psi = psi
        .filter(|_| vectors)
        .map(|p| DMatrix::from_fn(n, n, |i, c| p[(i, order[c])]));
    let omega: Vec<T> = lam.iter().map(|&l| ldexp(l.max(0.0).sqrt(), h)).collect();
    if !omega.iter().all(|x| x.finite()) {
        return Err(overflow);
    }
    let shapes = match psi {
        Some(psi) => {
            // φ = ψ 2^{−e_M/2} (an odd e_M: √2 into the mantissa), φᵀ M φ = 1.
            let (ms, es) = even(1.0_f64, em);
            let inv_root = 1.0 / ms.sqrt();
            let phi = psi.map(|x| ldexp(x * inv_root, -es / 2));
            if !phi.iter().all(|x| x.finite()) {
                return Err(VibrationError::Overflow {
                    quantity: "mode shapes",
                });
            }
            with_sign_convention(phi)
        }
        None => DMatrix::zeros(0, 0),
    };
    Ok(Eigen {
        omega,
        shapes,
        relative: false,
    })
}

/// Each column with its largest component (the first of equal ones) positive.
fn with_sign_convention<T: Real>(mut phi: DMatrix<T>) -> DMatrix<T> {
    let n = phi.nrows();
    for mut v in phi.column_iter_mut() {
        let mut big = 0;
        for r in 0..n {
            if v[r].abs() > v[big].abs() * (T::one() + T::lit(64.0) * T::epsilon()) {
                big = r;
            }
        }
        if v[big] < T::zero() {
            v.neg_mut();
        }
    }
    phi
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
/// component of each positive) of `K φ = ω² M φ`, given the factor `L Lᵀ = M/s_M` of the
/// mass matrix.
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
    mass: &SpdFactor<T>,
    m: &DMatrix<T>,
    k: &DMatrix<T>,
    elements: Option<(&DMatrix<T>, &[T])>,
) -> Result<Eigen<T>> {
    let n = k.nrows();
    let (l, sm) = (mass.lower(), mass.scale());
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
        let relative = match relative_eigen(l, sm, m, &ks, elements, s) {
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

#[cfg(test)]
mod tests {
    use super::*;

    /// A fixed–free chain: diagonal M, tridiagonal K, with the links' incidence.
    fn chain(m: &[f64], k: &[f64]) -> (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>) {
        let n = m.len();
        let b = DMatrix::from_fn(n, n, |i, j| match (i, j) {
            _ if i == j => 1.0,
            _ if j == i + 1 => -1.0,
            _ => 0.0,
        });
        let kd = DMatrix::from_diagonal(&nalgebra::DVector::from_column_slice(k));
        let kk = &b * kd * b.transpose();
        (
            DMatrix::from_diagonal(&nalgebra::DVector::from_column_slice(m)),
            kk,
            b,
        )
    }

    /// The large (faer) path against the closed form of a uniform fixed–free chain,
    /// `ω_j = 2√(k/m) sin((2j − 1)π/(2(2n + 1)))` (κ = ω_max²/ω_min² = 2.4e4: the lowest
    /// frequencies are the refined ones, each within 5e-14 of itself), and against the
    /// relatively accurate small path on a graded chain (stiffnesses over six decades,
    /// κ = 1.4e10) with values only, which refines its lowest too: both within 1e-13.
    #[test]
    fn the_large_path_agrees_with_closed_forms_and_the_small_path() {
        let n = 120;
        let (m, k, _) = chain(&vec![2.0; n], &vec![5e3; n]);
        let e = large_eigen(&m, &k, None, true).unwrap();
        let mut worst: f64 = 0.0;
        for (j, w) in e.omega.iter().enumerate() {
            let exact = 2.0
                * (2.5e3_f64).sqrt()
                * ((2 * j + 1) as f64 * std::f64::consts::PI / (2 * (2 * n + 1)) as f64).sin();
            worst = worst.max((w - exact).abs() / exact);
        }
        assert!(worst < 5e-14, "worst relative error {worst:e}");
        // M-orthonormal shapes that solve K φ = ω² M φ.
        let phi = &e.shapes;
        let gram = phi.transpose() * &m * phi;
        assert!((gram - DMatrix::identity(n, n)).amax() < 1e-12);
        let w2 = DMatrix::from_diagonal(&nalgebra::DVector::from_iterator(
            n,
            e.omega.iter().map(|w| w * w),
        ));
        let residual = &k * phi - &m * phi * w2;
        assert!(
            residual.amax() < 1e-9 * 1e4,
            "residual {:e}",
            residual.amax()
        );
        // A graded chain (stiffnesses over six decades) on both paths.
        let n = 120;
        let links: Vec<f64> = (0..n)
            .map(|i| 10f64.powf(6.0 * i as f64 / n as f64))
            .collect();
        let masses: Vec<f64> = (0..n).map(|i| 1.0 + (i % 7) as f64).collect();
        let (m, k, b) = chain(&masses, &links);
        let large = large_eigen(&m, &k, Some((&b, &links)), false)
            .unwrap()
            .omega;
        let factor = SpdFactor::new(&m, "mass").unwrap();
        let small = generalized_eigen(&factor, &m, &k, Some((&b, &links))).unwrap();
        assert!(small.relative);
        for (a, b) in large.iter().zip(&small.omega) {
            assert!((a - b).abs() <= 1e-13 * b, "{a} vs {b}");
        }
    }

    #[test]
    fn spd_factor_solves_at_any_scale() {
        let a = nalgebra::dmatrix![4.0, 1.0, 0.5; 1.0, 3.0, 0.2; 0.5, 0.2, 2.0] * 1e200;
        let f = SpdFactor::new(&a, "test").unwrap();
        assert_eq!(f.scale(), 4e200);
        let x = nalgebra::dvector![1.0, -2.0, 3.0];
        let mut b: Vec<f64> = (&a * &x).iter().copied().collect();
        f.solve(&mut b);
        for i in 0..3 {
            assert!((b[i] - x[i]).abs() < 1e-14 * 3.0);
        }
        let one = SpdFactor::new(&DMatrix::from_element(1, 1, 4.0), "one").unwrap();
        let mut b = [2.0];
        one.solve(&mut b);
        assert_eq!(b, [0.5]);
        let indefinite = SpdFactor::new(&nalgebra::dmatrix![1.0, 2.0; 2.0, 1.0], "indefinite");
        assert_eq!(
            indefinite.err(),
            Some(VibrationError::NotPositiveDefinite { name: "indefinite" })
        );
        assert!(SpdFactor::new(&DMatrix::<f64>::zeros(2, 2), "zero").is_err());
        assert!(SpdFactor::new(&DMatrix::from_element(1, 1, f64::INFINITY), "inf").is_err());
    }

    #[test]
    fn both_substitution_paths_solve() {
        // A banded SPD matrix on each side of SMALL: the slice solve (hand loops below,
        // nalgebra from SMALL on) against the matrix solve and the residual.
        for n in [SMALL - 1, SMALL, 3 * SMALL] {
            let a = DMatrix::from_fn(n, n, |i, j| match i.abs_diff(j) {
                0 => 4.0 + i as f64,
                1 => -1.0,
                2 => 0.25,
                _ => 0.0,
            }) * 1e-300;
            let f = SpdFactor::new(&a, "banded").unwrap();
            let x: Vec<f64> = (0..n).map(|i| (i as f64 * 0.7).sin()).collect();
            let mut b: Vec<f64> = (&a * nalgebra::DVector::from_column_slice(&x))
                .iter()
                .copied()
                .collect();
            let rhs = DMatrix::from_column_slice(n, 1, &b);
            f.solve(&mut b);
            let via_matrix = f.unit_solve(&rhs) / f.scale();
            for i in 0..n {
                assert!((b[i] - x[i]).abs() < 1e-14, "n = {n}, x[{i}]");
                assert!(
                    (b[i] - via_matrix[i]).abs() < 1e-15,
                    "n = {n}, paths at {i}"
                );
            }
        }
    }
}
