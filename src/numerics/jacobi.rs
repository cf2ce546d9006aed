//! One-sided (Hestenes) Jacobi orthogonalisation, the relatively accurate symmetric
//! eigen solver of a matrix given by a factor, and compensated dot products.
//!
//! For `A = W Wᵀ` the column rotations `W ← W J` leave `A` unchanged; once every pair of
//! columns is orthogonal, the columns are `wⱼ = σⱼ uⱼ` with `A uⱼ = σⱼ² uⱼ`. Unlike a
//! tridiagonal QR solver, whose eigenvalue errors are a multiple of `ε‖A‖`, the error of
//! each `σⱼ²` is a multiple of `ε σⱼ²` times the condition number of `W` with its
//! columns scaled to unit norm (Demmel & Veselić, SIAM J. Matrix Anal. Appl. 13, 1992),
//! so a factor graded by columns (a chain's `√kᵢ`) keeps its small eigenvalues.

use crate::Real;
use nalgebra::DMatrix;

/// Rotates the columns of `w` until every pair `(p, q)` satisfies
/// `|w_pᵀ w_q| ≤ n ε ‖w_p‖ ‖w_q‖`. Returns `false` if that is not reached in 80 sweeps
/// or a norm is not finite.
pub(crate) fn orthogonalize_columns<T: Real>(w: &mut DMatrix<T>) -> bool {
    let (rows, n) = w.shape();
    let tol = T::lit(n.max(1) as f64) * T::epsilon();
    // Column-major storage: column j is data[j·rows .. (j + 1)·rows].
    let data = w.as_mut_slice();
    // The squared column norms, summed afresh from each column as it is rotated.
    let mut norms: Vec<T> = (0..n)
        .map(|j| {
            data[j * rows..(j + 1) * rows]
                .iter()
                .fold(T::zero(), |s, &x| s + x * x)
        })
        .collect();
    if !norms.iter().all(|x| x.finite()) {
        return false;
    }
    for _ in 0..80 {
        let mut rotated = false;
        for p in 0..n {
            for q in p + 1..n {
                let (head, tail) = data.split_at_mut(q * rows);
                let (x, y) = (&mut head[p * rows..(p + 1) * rows], &mut tail[..rows]);
                let (a, b) = (norms[p], norms[q]);
                let c = x
                    .iter()
                    .zip(y.iter())
                    .fold(T::zero(), |s, (&xi, &yi)| s + xi * yi);
                if !c.finite() {
                    return false;
                }
                if c.abs() <= tol * a.sqrt() * b.sqrt() {
                    continue;
                }
                rotated = true;
                // The rotation that zeroes w_pᵀ w_q: t = tan θ, the smaller root of
                // t² + 2ζt − 1 = 0 with ζ = (b − a)/(2c).
                let zeta = (b - a) / (T::lit(2.0) * c);
                let t = if zeta >= T::zero() {
                    T::one() / (zeta + T::one().hypot(zeta))
                } else {
                    -T::one() / (-zeta + T::one().hypot(zeta))
                };
                let cs = T::one() / T::one().hypot(t);
                let sn = cs * t;
                let (mut na, mut nb) = (T::zero(), T::zero());
                for (xi, yi) in x.iter_mut().zip(y.iter_mut()) {
                    let (u, v) = (*xi, *yi);
                    *xi = cs * u - sn * v;
                    *yi = sn * u + cs * v;
                    na += *xi * *xi;
                    nb += *yi * *yi;
                }
                norms[p] = na;
                norms[q] = nb;
            }
        }
        if !rotated {
            return true;
        }
    }
    false
}

/// `s = a + b` and its rounding error `e` (`a + b = s + e` exactly).
#[inline]
fn two_sum<T: Real>(a: T, b: T) -> (T, T) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

/// `Σ xᵢ yᵢ` as accurate as if computed in twice the working precision, then rounded
/// (Ogita, Rump & Oishi's `Dot2`, with the exact products from a fused multiply–add).
pub(crate) fn dot2<T: Real>(terms: impl Iterator<Item = (T, T)>) -> T {
    let (mut s, mut c) = (T::zero(), T::zero());
    for (x, y) in terms {
        let p = x * y;
        let ep = x.mul_add(y, -p);
        let (t, es) = two_sum(s, p);
        s = t;
        c += ep + es;
    }
    s + c
}

/// The quadratic form `vᵀ A v` of a symmetric `A` with compensated sums: each `(A v)ᵢ`
/// by [`dot2`] (over column `i`, contiguous, which equals row `i`; zero entries, which
/// add nothing, skipped), then the outer sum by [`dot2`], so that a form much smaller
/// than `|v|ᵀ|A||v|` (a low mode's `φᵀKφ`) keeps its digits.
pub(crate) fn quadratic_form<T: Real>(a: &DMatrix<T>, v: &[T]) -> T {
    let n = v.len();
    dot2((0..n).map(|i| {
        let col = a.column(i);
        let row = dot2(
            col.iter()
                .zip(v)
                .filter(|(x, _)| **x != T::zero())
                .map(|(&x, &y)| (x, y)),
        );
        (v[i], row)
    }))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dot2_keeps_a_cancelled_sum() {
        // (1 + 2⁻³⁰)² − 1 − 2⁻²⁹ = 2⁻⁶⁰: lost by a plain sum, kept by dot2.
        let x = 1.0 + 2f64.powi(-30);
        let terms = [(x, x), (-1.0, 1.0), (-(2f64.powi(-29)), 1.0)];
        assert_eq!(dot2(terms.into_iter()), 2f64.powi(-60));
        let plain: f64 = terms.iter().map(|(a, b)| a * b).sum();
        assert_ne!(plain, 2f64.powi(-60));
    }

    #[test]
    fn jacobi_orthogonalises_a_graded_factor() {
        // W = B diag(1, 1e-10), B = [[1, 0.5], [0, 1]]: W Wᵀ has det 1e-20 and trace
        // 1 + 1.25e-20, so eigenvalues 1 and 1e-20 (each to 1e-20 relative).
        let mut w = DMatrix::from_row_slice(2, 2, &[1.0_f64, 0.5e-10, 0.0, 1e-10]);
        assert!(orthogonalize_columns(&mut w));
        let mut n: Vec<f64> = (0..2).map(|j| w.column(j).norm_squared()).collect();
        n.sort_by(f64::total_cmp);
        assert!((n[0] / 1e-20 - 1.0).abs() < 1e-15 && (n[1] - 1.0).abs() < 1e-15);
    }
}
