//! Fallible allocation for sizes that come from the caller: a grid of `n` points, `n`
//! harmonics, an `n × n` matrix. An impossible size is a typed error
//! ([`TooLarge`](crate::VibrationError::TooLarge)), not an abort.

use crate::Real;
use crate::error::{Result, VibrationError};
use nalgebra::DMatrix;

/// An empty vector with room for `len` entries.
pub(crate) fn with_capacity<E>(name: &'static str, len: usize) -> Result<Vec<E>> {
    let mut v = Vec::new();
    v.try_reserve_exact(len)
        .map_err(|_| VibrationError::TooLarge {
            name,
            requested: len,
        })?;
    Ok(v)
}

/// `len` copies of `value`.
pub(crate) fn filled<E: Clone>(name: &'static str, len: usize, value: E) -> Result<Vec<E>> {
    let mut v = with_capacity(name, len)?;
    v.resize(len, value);
    Ok(v)
}

/// The number of entries `rows · cols` of a table of `name`; `TooLarge` with
/// `requested: usize::MAX` if the product overflows `usize`.
pub(crate) fn count(name: &'static str, rows: usize, cols: usize) -> Result<usize> {
    rows.checked_mul(cols).ok_or(VibrationError::TooLarge {
        name,
        requested: usize::MAX,
    })
}

/// A `rows × cols` matrix of zeros.
pub(crate) fn zeros<T: Real>(name: &'static str, rows: usize, cols: usize) -> Result<DMatrix<T>> {
    let len = count(name, rows, cols)?;
    Ok(DMatrix::from_vec(rows, cols, filled(name, len, T::zero())?))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn impossible_sizes_are_errors() {
        assert_eq!(
            with_capacity::<f64>("grid", usize::MAX).unwrap_err(),
            VibrationError::TooLarge {
                name: "grid",
                requested: usize::MAX
            }
        );
        // 2⁶⁰ f64 = 8 EiB: more than any address space.
        assert!(filled("x", 1 << 60, 0.0_f64).is_err());
        assert_eq!(
            zeros::<f64>("m", 1 << 33, 1 << 33).unwrap_err(),
            VibrationError::TooLarge {
                name: "m",
                requested: usize::MAX
            }
        );
        assert!(zeros::<f64>("m", 1 << 25, 1 << 25).is_err());
        assert_eq!(count("c", 1 << 20, 3), Ok(3 << 20));
        assert_eq!(
            count("c", usize::MAX / 2 + 1, 2),
            Err(VibrationError::TooLarge {
                name: "c",
                requested: usize::MAX
            })
        );
        let m = zeros::<f64>("m", 2, 3).unwrap();
        assert_eq!((m.nrows(), m.ncols()), (2, 3));
        assert!(m.iter().all(|&x| x == 0.0));
    }
}
