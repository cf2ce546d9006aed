//! A dense symmetric positive definite factor that solves on slices without allocating.

use crate::Real;
use crate::error::{Result, VibrationError};
use nalgebra::DMatrix;

/// `A = s L Lᵀ` with `s = max |Aᵢⱼ|` (so the factorization cannot overflow), `L`
/// stored row-major; [`solve`](Self::solve) works in place on a slice.
#[derive(Debug, Clone)]
pub(crate) struct SpdFactor<T> {
    n: usize,
    l: Vec<T>,
    scale: T,
}

impl<T: Real> SpdFactor<T> {
    /// Factors `a`.
    pub(crate) fn new(a: &DMatrix<T>, name: &'static str) -> Result<Self> {
        let n = a.nrows();
        let scale = a.iter().fold(T::zero(), |m, x| m.max(x.abs()));
        let err = VibrationError::NotPositiveDefinite { name };
        if !(scale.finite() && scale > T::zero()) {
            return Err(err);
        }
        let chol = nalgebra::Cholesky::new(a / scale).ok_or(err.clone())?;
        let lm = chol.l();
        let mut l = vec![T::zero(); n * n];
        for i in 0..n {
            for j in 0..=i {
                l[i * n + j] = lm[(i, j)];
            }
        }
        if !l.iter().all(|x| x.finite()) {
            return Err(err);
        }
        Ok(Self { n, l, scale })
    }

    /// `b ← A⁻¹ b`.
    #[inline]
    pub(crate) fn solve(&self, b: &mut [T]) {
        let (n, l) = (self.n, &self.l);
        if n == 1 {
            b[0] = b[0] / (l[0] * l[0]) / self.scale;
            return;
        }
        for i in 0..n {
            let mut s = b[i];
            for j in 0..i {
                s -= l[i * n + j] * b[j];
            }
            b[i] = s / l[i * n + i];
        }
        for i in (0..n).rev() {
            let mut s = b[i];
            for j in i + 1..n {
                s -= l[j * n + i] * b[j];
            }
            b[i] = s / l[i * n + i];
        }
        for x in b.iter_mut() {
            *x /= self.scale;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_spd_systems() {
        let a = nalgebra::dmatrix![4.0, 1.0, 0.5; 1.0, 3.0, 0.2; 0.5, 0.2, 2.0] * 1e200;
        let f = SpdFactor::new(&a, "test").unwrap();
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
        assert!(SpdFactor::new(&nalgebra::dmatrix![1.0, 2.0; 2.0, 1.0], "indefinite").is_err());
        assert!(SpdFactor::new(&DMatrix::<f64>::zeros(2, 2), "zero").is_err());
    }
}
