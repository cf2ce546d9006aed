//! Symmetric matrices stored in the structure they have: diagonal, banded, sparse, dense.
//!
//! A model's `M`, `C` and `K` are symmetric, and those of real structures are mostly
//! zeros: a lumped mass is diagonal, a chain or a shear building tridiagonal, a beam
//! banded, a frame sparse. [`SymmetricMatrix`] keeps only the lower triangle of the
//! storage that fits, so that a product `A x` costs O(nnz), a factorisation O(nnz · width)
//! and a 3000-DOF chain holds kilobytes, not megabytes. Every analysis reads a model's
//! matrices in this form
//! ([`SecondOrderSystem::mass_storage`](crate::SecondOrderSystem::mass_storage) and its
//! siblings), so it works on every storage.
//!
//! | storage | holds | `A x` | made by |
//! |---|---|---|---|
//! | [`Storage::Diagonal`] | n | O(n) | [`SymmetricMatrix::diagonal`] |
//! | [`Storage::Banded`] | (w + 1) n | O(w n) | [`SymmetricMatrix::tridiagonal`], [`SymmetricMatrix::banded`] |
//! | [`Storage::Sparse`] | nnz of the lower triangle | O(nnz) | [`SymmetricMatrix::from_triplets`] |
//! | [`Storage::Dense`] | n² | O(n²) | [`SymmetricMatrix::from_dense`] |
//!
//! [`from_triplets`](SymmetricMatrix::from_triplets) and
//! [`from_dense`](SymmetricMatrix::from_dense) choose the storage themselves: diagonal
//! when nothing is off the diagonal; banded when the band is narrower than the matrix
//! and holds at most twice the entries a sparse lower triangle would (its nonzeros and
//! every diagonal entry); sparse (from triplets) or dense (from a dense matrix)
//! otherwise.
//!
//! # Examples
//!
//! ```
//! use vibration::matrix::{Storage, SymmetricMatrix};
//! // The stiffness of three unit springs in a fixed–free chain.
//! let k = SymmetricMatrix::tridiagonal(vec![2.0_f64, 2.0, 1.0], vec![-1.0, -1.0])?;
//! assert_eq!(k.storage(), Storage::Banded { bandwidth: 1 });
//! let mut f = [0.0; 3];
//! k.mul_vec(&[1.0, 2.0, 3.0], &mut f);
//! assert_eq!(f, [0.0, 0.0, 1.0]);
//! assert_eq!(k[(1, 0)], -1.0);
//! assert_eq!(k[(0, 2)], 0.0);
//! # Ok::<(), vibration::VibrationError>(())
//! ```

mod factor;
mod pencil;

pub(crate) use factor::{SymmetricFactor, band_reducing_order};
pub(crate) use pencil::Pencil;

use crate::Real;
use crate::error::{Result, VibrationError};
use crate::numerics::alloc;
use nalgebra::DMatrix;

/// How a [`SymmetricMatrix`] is stored (its lower triangle).
///
/// ```
/// use vibration::matrix::{Storage, SymmetricMatrix};
/// let m = SymmetricMatrix::diagonal(vec![1.0_f64, 2.0])?;
/// assert_eq!(m.storage(), Storage::Diagonal);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Storage {
    /// The diagonal only: n entries.
    Diagonal,
    /// The diagonal and `bandwidth` subdiagonals: `(bandwidth + 1) n` entries.
    Banded {
        /// The number of subdiagonals kept (1 for a tridiagonal matrix).
        bandwidth: usize,
    },
    /// The nonzero entries of the lower triangle by columns (compressed sparse columns),
    /// the diagonal always kept.
    Sparse {
        /// The number of entries stored.
        nonzeros: usize,
    },
    /// All n² entries.
    Dense,
}

/// A real symmetric n × n matrix `A = Aᵀ` in the storage that fits its structure (see the
/// [module docs](self)): the entries of its lower triangle, in the unit of the quantity
/// it holds (kg, N·s/m, N/m for a model's `M`, `C`, `K`).
///
/// Built by a validating constructor (finite entries, symmetric within rounding), read
/// by [`get`](Self::get) or indexing (`a[(i, j)]`, either triangle, zero outside the
/// structure), multiplied by [`mul_vec`](Self::mul_vec) without allocating, combined by
/// [`combination`](Self::combination).
///
/// # Examples
///
/// ```
/// use vibration::matrix::{Storage, SymmetricMatrix};
/// // Two beam-like blocks coupled at one coordinate, entries of the full matrix.
/// let a = SymmetricMatrix::from_triplets(4, &[
///     (0, 0, 4.0_f64), (1, 1, 4.0), (2, 2, 4.0), (3, 3, 4.0),
///     (0, 3, 1.0), (3, 0, 1.0),
/// ])?;
/// assert_eq!(a.storage(), Storage::Sparse { nonzeros: 5 });
/// let mut y = [0.0; 4];
/// a.mul_vec(&[1.0, 0.0, 0.0, 1.0], &mut y);
/// assert_eq!(y, [5.0, 0.0, 0.0, 5.0]);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct SymmetricMatrix<T> {
    n: usize,
    repr: Repr<T>,
    /// The value read outside the structure (a reference for `Index`).
    zero: T,
}

#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Repr<T> {
    Diagonal(Vec<T>),
    /// Column `j` holds `A[j..=j + w, j]` at `j (w + 1)…`: entry `(i, j)`, `j ≤ i ≤ j + w`,
    /// at `j (w + 1) + i − j` (zero past the last row).
    Banded {
        width: usize,
        band: Vec<T>,
    },
    /// The lower triangle by columns: column `j` holds rows `rows[start[j]..start[j + 1]]`
    /// (ascending, the first `j` itself) with `values` alongside.
    Sparse {
        start: Vec<usize>,
        rows: Vec<usize>,
        values: Vec<T>,
    },
    Dense(DMatrix<T>),
}

/// The tolerance for "equal within rounding" in an n × n matrix of largest entry `scale`.
pub(crate) fn rounding<T: Real>(n: usize, scale: T) -> T {
    T::lit(16.0 * n as f64) * T::epsilon() * scale
}

fn finite<T: Real>(name: &'static str, values: &[T]) -> Result<()> {
    match values.iter().find(|x| !x.finite()) {
        Some(bad) => Err(VibrationError::NonFinite {
            name,
            value: bad.to_f64(),
        }),
        None => Ok(()),
    }
}

impl<T: Real> SymmetricMatrix<T> {
    const NAME: &'static str = "symmetric matrix";

    fn with(n: usize, repr: Repr<T>) -> Self {
        Self {
            n,
            repr,
            zero: T::zero(),
        }
    }

    pub(crate) fn repr(&self) -> &Repr<T> {
        &self.repr
    }

    /// The diagonal matrix `diag(d)`: a lumped mass matrix, a set of uncoupled springs.
    ///
    /// # Errors
    ///
    /// [`Empty`](VibrationError::Empty) for no entries,
    /// [`NonFinite`](VibrationError::NonFinite) for a NaN or infinite one.
    ///
    /// ```
    /// use vibration::matrix::SymmetricMatrix;
    /// let m = SymmetricMatrix::diagonal(vec![2.0_f64, 3.0])?;
    /// assert_eq!((m[(1, 1)], m[(0, 1)]), (3.0, 0.0));
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn diagonal(d: Vec<T>) -> Result<Self> {
        if d.is_empty() {
            return Err(VibrationError::Empty { name: Self::NAME });
        }
        finite(Self::NAME, &d)?;
        Ok(Self::with(d.len(), Repr::Diagonal(d)))
    }

    /// The symmetric tridiagonal matrix with diagonal `diag` (n entries) and
    /// sub- and superdiagonal `off` (n − 1 entries, `off[i]` at `(i + 1, i)` and
    /// `(i, i + 1)`): a chain, a shear building.
    ///
    /// # Errors
    ///
    /// [`Empty`](VibrationError::Empty) for an empty diagonal,
    /// [`LengthMismatch`](VibrationError::LengthMismatch) if `off` does not have n − 1
    /// entries, [`NonFinite`](VibrationError::NonFinite) for a NaN or infinite entry.
    ///
    /// ```
    /// use vibration::matrix::SymmetricMatrix;
    /// let k = SymmetricMatrix::tridiagonal(vec![2.0_f64, 1.0], vec![-1.0])?;
    /// assert_eq!(k.to_dense()?, vibration::nalgebra::dmatrix![2.0, -1.0; -1.0, 1.0]);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn tridiagonal(diag: Vec<T>, off: Vec<T>) -> Result<Self> {
        if diag.is_empty() {
            return Err(VibrationError::Empty { name: Self::NAME });
        }
        Self::banded(&[diag, off])
    }

    /// The symmetric banded matrix from its diagonals, main first: `diagonals[k]` is the
    /// `k`-th subdiagonal (n − k entries, `diagonals[k][j]` at `(j + k, j)` and
    /// `(j, j + k)`).
    ///
    /// # Errors
    ///
    /// [`Empty`](VibrationError::Empty) for no (or an empty) main diagonal,
    /// [`LengthMismatch`](VibrationError::LengthMismatch) if diagonal `k` does not have
    /// n − k entries (diagonals past the (n − 1)-th must be empty),
    /// [`NonFinite`](VibrationError::NonFinite) for a NaN or infinite entry,
    /// [`TooLarge`](VibrationError::TooLarge) if the band cannot be allocated.
    ///
    /// ```
    /// use vibration::matrix::{Storage, SymmetricMatrix};
    /// // The pentadiagonal stiffness of a beam's finite differences.
    /// let n = 5;
    /// let k = SymmetricMatrix::banded(&[vec![6.0_f64; n], vec![-4.0; n - 1], vec![1.0; n - 2]])?;
    /// assert_eq!(k.storage(), Storage::Banded { bandwidth: 2 });
    /// assert_eq!((k[(2, 0)], k[(0, 2)], k[(3, 0)]), (1.0, 1.0, 0.0));
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn banded(diagonals: &[Vec<T>]) -> Result<Self> {
        let n = diagonals.first().map_or(0, Vec::len);
        if n == 0 {
            return Err(VibrationError::Empty { name: Self::NAME });
        }
        // Diagonals past the last subdiagonal (k ≥ n) must be empty, and are dropped.
        let kept = diagonals.len().min(n);
        if diagonals[kept..].iter().any(|d| !d.is_empty()) {
            return Err(VibrationError::LengthMismatch {
                name: "diagonals of a banded matrix",
                left: 0,
                right: diagonals[kept..].iter().map(Vec::len).max().unwrap_or(0),
            });
        }
        let diagonals = &diagonals[..kept];
        for (k, d) in diagonals.iter().enumerate() {
            if d.len() != n - k {
                return Err(VibrationError::LengthMismatch {
                    name: "diagonals of a banded matrix",
                    left: n.saturating_sub(k),
                    right: d.len(),
                });
            }
            finite(Self::NAME, d)?;
        }
        let width = diagonals.len() - 1;
        if width == 0 {
            return Ok(Self::with(n, Repr::Diagonal(diagonals[0].clone())));
        }
        let len = alloc::count("band of a banded matrix", width + 1, n)?;
        let mut band = alloc::filled("band of a banded matrix", len, T::zero())?;
        for (k, d) in diagonals.iter().enumerate() {
            for (j, &v) in d.iter().enumerate() {
                band[j * (width + 1) + k] = v;
            }
        }
        Ok(Self::with(n, Repr::Banded { width, band }))
    }

    /// The matrix with the entries `(row, col, value)` of the full matrix, duplicates
    /// summed (as finite-element assembly adds element matrices): both `(i, j)` and
    /// `(j, i)` are given for an off-diagonal entry, and they must agree. The storage is
    /// chosen from the structure (see the [module docs](self)).
    ///
    /// # Errors
    ///
    /// [`Empty`](VibrationError::Empty) for `n = 0`,
    /// [`IndexOutOfRange`](VibrationError::IndexOutOfRange) for an index ≥ n,
    /// [`NonFinite`](VibrationError::NonFinite) for a NaN or infinite value or sum,
    /// [`NotSymmetric`](VibrationError::NotSymmetric) if the sums at `(i, j)` and
    /// `(j, i)` differ by more than rounding (`16 n ε max|Aᵢⱼ|`),
    /// [`TooLarge`](VibrationError::TooLarge) if the storage cannot be allocated.
    ///
    /// ```
    /// use vibration::matrix::{Storage, SymmetricMatrix};
    /// use vibration::VibrationError;
    /// // Two springs of 3 N/m in series, assembled element by element.
    /// let mut t = Vec::new();
    /// for (a, b) in [(0, 1), (1, 2)] {
    ///     t.extend([(a, a, 3.0_f64), (b, b, 3.0), (a, b, -3.0), (b, a, -3.0)]);
    /// }
    /// let k = SymmetricMatrix::from_triplets(3, &t)?;
    /// assert_eq!(k.storage(), Storage::Banded { bandwidth: 1 });
    /// assert_eq!((k[(1, 1)], k[(2, 1)]), (6.0, -3.0));
    /// assert!(matches!(
    ///     SymmetricMatrix::from_triplets(2, &[(0, 1, 1.0_f64)]),
    ///     Err(VibrationError::NotSymmetric { row: 0, col: 1, .. })
    /// ));
    /// # Ok::<(), VibrationError>(())
    /// ```
    pub fn from_triplets(n: usize, triplets: &[(usize, usize, T)]) -> Result<Self> {
        if n == 0 {
            return Err(VibrationError::Empty { name: Self::NAME });
        }
        let mut lower = alloc::with_capacity("sparse matrix entries", triplets.len())?;
        let mut upper = alloc::with_capacity("sparse matrix entries", triplets.len())?;
        for &(i, j, v) in triplets {
            for index in [i, j] {
                if index >= n {
                    return Err(VibrationError::IndexOutOfRange {
                        name: "sparse matrix entry",
                        index,
                        len: n,
                    });
                }
            }
            if !v.finite() {
                return Err(VibrationError::NonFinite {
                    name: Self::NAME,
                    value: v.to_f64(),
                });
            }
            if i >= j {
                lower.push((j, i, v));
            }
            if i <= j {
                upper.push((i, j, v));
            }
        }
        let lower = compress(n, lower)?;
        let upper = compress(n, upper)?;
        let scale = lower.2.iter().fold(T::zero(), |s, x| s.max(x.abs()));
        let tol = rounding(n, scale);
        // Both are the lower triangle by columns (the upper one transposed): compare
        // them position by position, an entry missing on one side being zero.
        for j in 0..n {
            let (a, b) = (lower.0[j]..lower.0[j + 1], upper.0[j]..upper.0[j + 1]);
            let (mut p, mut q) = (a.start, b.start);
            while p < a.end || q < b.end {
                let rp = if p < a.end { lower.1[p] } else { usize::MAX };
                let rq = if q < b.end { upper.1[q] } else { usize::MAX };
                let row = rp.min(rq);
                let x = if rp == row { lower.2[p] } else { T::zero() };
                let y = if rq == row { upper.2[q] } else { T::zero() };
                if (x - y).abs() > tol {
                    return Err(VibrationError::NotSymmetric {
                        name: Self::NAME,
                        row: j,
                        col: row,
                    });
                }
                p += usize::from(rp == row);
                q += usize::from(rq == row);
            }
        }
        let (start, rows, values) = lower;
        Self::from_lower_columns(n, start, rows, values)
    }

    /// The diagonal matrix of `d` (nonempty, finite entries).
    pub(crate) fn from_diagonal(d: Vec<T>) -> Self {
        debug_assert!(!d.is_empty());
        Self::with(d.len(), Repr::Diagonal(d))
    }

    /// The banded matrix of half-bandwidth `width ≥ 1` from its band in storage order
    /// (see [`Repr::Banded`]; `(width + 1) n` finite entries, zeros past the last row).
    pub(crate) fn from_band(n: usize, width: usize, band: Vec<T>) -> Self {
        debug_assert!(width >= 1 && band.len() == (width + 1) * n);
        Self::with(n, Repr::Banded { width, band })
    }

    /// The matrix from its lower triangle by columns (as [`Repr::Sparse`], entries
    /// finite, the diagonal first in each column), in the storage that fits.
    pub(crate) fn from_lower_columns(
        n: usize,
        start: Vec<usize>,
        rows: Vec<usize>,
        values: Vec<T>,
    ) -> Result<Self> {
        finite(Self::NAME, &values)?;
        let mut width = 0;
        for j in 0..n {
            if let Some(&last) = rows[start[j]..start[j + 1]].last() {
                width = width.max(last - j);
            }
        }
        let stored = rows.len();
        if width == 0 {
            let d = (0..n).map(|j| values[start[j]]).collect();
            return Ok(Self::with(n, Repr::Diagonal(d)));
        }
        if (width + 1).saturating_mul(n) <= 2 * stored && width + 1 < n {
            let len = alloc::count("band of a banded matrix", width + 1, n)?;
            let mut band = alloc::filled("band of a banded matrix", len, T::zero())?;
            for j in 0..n {
                for p in start[j]..start[j + 1] {
                    band[j * (width + 1) + rows[p] - j] = values[p];
                }
            }
            return Ok(Self::with(n, Repr::Banded { width, band }));
        }
        Ok(Self::with(
            n,
            Repr::Sparse {
                start,
                rows,
                values,
            },
        ))
    }

    /// The matrix with the entries of `a`, in the storage its structure fits (the rule of
    /// [`from_triplets`](Self::from_triplets), with dense in place of sparse).
    ///
    /// # Errors
    ///
    /// [`Empty`](VibrationError::Empty) for a 0 × 0 matrix,
    /// [`NotSquare`](VibrationError::NotSquare),
    /// [`NonFinite`](VibrationError::NonFinite) for a NaN or infinite entry,
    /// [`NotSymmetric`](VibrationError::NotSymmetric) if an entry differs from its
    /// transpose by more than rounding (`16 n ε max|Aᵢⱼ|`); the lower triangle is kept.
    ///
    /// ```
    /// use vibration::matrix::{Storage, SymmetricMatrix};
    /// use vibration::nalgebra::dmatrix;
    /// let a = SymmetricMatrix::from_dense(dmatrix![2.0_f64, 1.0, 1.0; 1.0, 2.0, 1.0; 1.0, 1.0, 2.0])?;
    /// assert_eq!(a.storage(), Storage::Dense);
    /// let d = SymmetricMatrix::from_dense(dmatrix![2.0_f64, 0.0; 0.0, 5.0])?;
    /// assert_eq!(d.storage(), Storage::Diagonal);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn from_dense(a: DMatrix<T>) -> Result<Self> {
        Self::from_dense_named(a, Self::NAME)
    }

    /// [`from_dense`](Self::from_dense) with the name the errors give.
    pub(crate) fn from_dense_named(a: DMatrix<T>, name: &'static str) -> Result<Self> {
        let n = a.nrows();
        if n == 0 || a.ncols() == 0 {
            return Err(VibrationError::Empty { name });
        }
        if a.ncols() != n {
            return Err(VibrationError::NotSquare {
                name,
                rows: n,
                cols: a.ncols(),
            });
        }
        finite(name, a.as_slice())?;
        let tol = rounding(n, a.iter().fold(T::zero(), |s, x| s.max(x.abs())));
        let (mut width, mut nonzeros) = (0, 0);
        for j in 0..n {
            for i in j..n {
                if a[(i, j)] != T::zero() {
                    width = width.max(i - j);
                    nonzeros += 1;
                }
                if i > j && (a[(i, j)] - a[(j, i)]).abs() > tol {
                    return Err(VibrationError::NotSymmetric {
                        name,
                        row: j,
                        col: i,
                    });
                }
            }
        }
        if width == 0 {
            return Ok(Self::with(
                n,
                Repr::Diagonal(a.diagonal().as_slice().to_vec()),
            ));
        }
        // The rule of `from_lower_columns`, which stores every diagonal entry.
        let stored = nonzeros + (0..n).filter(|&i| a[(i, i)] == T::zero()).count();
        if (width + 1) * n <= 2 * stored && width + 1 < n {
            let mut band = vec![T::zero(); (width + 1) * n];
            for j in 0..n {
                for i in j..n.min(j + width + 1) {
                    band[j * (width + 1) + i - j] = a[(i, j)];
                }
            }
            return Ok(Self::with(n, Repr::Banded { width, band }));
        }
        // The lower triangle is the matrix: mirror it so that both triangles agree.
        let mut a = a;
        for j in 0..n {
            for i in j + 1..n {
                a[(j, i)] = a[(i, j)];
            }
        }
        Ok(Self::with(n, Repr::Dense(a)))
    }

    /// The dimension n.
    pub fn dim(&self) -> usize {
        self.n
    }

    /// How the matrix is stored.
    pub fn storage(&self) -> Storage {
        match &self.repr {
            Repr::Diagonal(_) => Storage::Diagonal,
            Repr::Banded { width, .. } => Storage::Banded { bandwidth: *width },
            Repr::Sparse { rows, .. } => Storage::Sparse {
                nonzeros: rows.len(),
            },
            Repr::Dense(_) => Storage::Dense,
        }
    }

    /// The number of entries stored (of the lower triangle, zeros inside a band
    /// included): the memory the matrix holds, in entries.
    ///
    /// ```
    /// use vibration::matrix::SymmetricMatrix;
    /// let k = SymmetricMatrix::tridiagonal(vec![2.0_f64; 1000], vec![-1.0; 999])?;
    /// assert_eq!(k.stored_entries(), 2000);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn stored_entries(&self) -> usize {
        match &self.repr {
            Repr::Diagonal(d) => d.len(),
            Repr::Banded { band, .. } => band.len(),
            Repr::Sparse { values, .. } => values.len(),
            Repr::Dense(a) => a.len(),
        }
    }

    /// The half-bandwidth `w`: the largest `i − j` of a nonzero entry `(i, j)` (0 for a
    /// diagonal matrix, 1 for a tridiagonal one).
    ///
    /// ```
    /// use vibration::matrix::SymmetricMatrix;
    /// let a = SymmetricMatrix::from_triplets(3, &[(0, 0, 1.0_f64), (2, 0, 0.5), (0, 2, 0.5)])?;
    /// assert_eq!(a.bandwidth(), 2);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn bandwidth(&self) -> usize {
        let mut w = 0;
        self.for_each_lower(|i, j, v| {
            if v != T::zero() {
                w = w.max(i - j);
            }
        });
        w
    }

    /// Calls `f(i, j, a_ij)` for every stored entry of the lower triangle (`i ≥ j`), column
    /// by column.
    pub(crate) fn for_each_lower(&self, mut f: impl FnMut(usize, usize, T)) {
        let n = self.n;
        match &self.repr {
            Repr::Diagonal(d) => d.iter().enumerate().for_each(|(j, &v)| f(j, j, v)),
            Repr::Banded { width, band } => {
                for j in 0..n {
                    for i in j..n.min(j + width + 1) {
                        f(i, j, band[j * (width + 1) + i - j]);
                    }
                }
            }
            Repr::Sparse {
                start,
                rows,
                values,
            } => {
                for j in 0..n {
                    for p in start[j]..start[j + 1] {
                        f(rows[p], j, values[p]);
                    }
                }
            }
            Repr::Dense(a) => {
                for j in 0..n {
                    for i in j..n {
                        f(i, j, a[(i, j)]);
                    }
                }
            }
        }
    }

    /// The entry `A[i, j]` (= `A[j, i]`), zero outside the structure.
    ///
    /// # Panics
    ///
    /// If `i` or `j` is not below n.
    ///
    /// ```
    /// use vibration::matrix::SymmetricMatrix;
    /// let k = SymmetricMatrix::tridiagonal(vec![2.0_f64; 3], vec![-1.0; 2])?;
    /// assert_eq!((k.get(0, 1), k.get(1, 0), k.get(2, 0)), (-1.0, -1.0, 0.0));
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn get(&self, i: usize, j: usize) -> T {
        *self.entry(i, j)
    }

    fn entry(&self, i: usize, j: usize) -> &T {
        let n = self.n;
        assert!(
            i < n && j < n,
            "SymmetricMatrix: index ({i}, {j}) out of range for dimension {n}"
        );
        let (i, j) = if i >= j { (i, j) } else { (j, i) };
        match &self.repr {
            Repr::Diagonal(d) if i == j => &d[i],
            Repr::Diagonal(_) => &self.zero,
            Repr::Banded { width, band } if i - j <= *width => &band[j * (width + 1) + i - j],
            Repr::Banded { .. } => &self.zero,
            Repr::Sparse {
                start,
                rows,
                values,
            } => match rows[start[j]..start[j + 1]].binary_search(&i) {
                Ok(p) => &values[start[j] + p],
                Err(_) => &self.zero,
            },
            Repr::Dense(a) => &a[(i, j)],
        }
    }

    /// The dense matrix of a dense storage (both triangles; `None` for another).
    pub(crate) fn dense_entries(&self) -> Option<&DMatrix<T>> {
        match &self.repr {
            Repr::Dense(a) => Some(a),
            _ => None,
        }
    }

    /// The entries of a diagonal matrix (`None` for another storage).
    pub(crate) fn diagonal_entries(&self) -> Option<&[T]> {
        match &self.repr {
            Repr::Diagonal(d) => Some(d),
            _ => None,
        }
    }

    /// The largest absolute entry.
    ///
    /// ```
    /// use vibration::matrix::SymmetricMatrix;
    /// let k = SymmetricMatrix::tridiagonal(vec![2.0_f64; 3], vec![-3.0; 2])?;
    /// assert_eq!(k.max_abs(), 3.0);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn max_abs(&self) -> T {
        let values: &[T] = match &self.repr {
            Repr::Diagonal(d) => d,
            Repr::Banded { band, .. } => band,
            Repr::Sparse { values, .. } => values,
            Repr::Dense(a) => a.as_slice(),
        };
        values.iter().fold(T::zero(), |s, x| s.max(x.abs()))
    }

    /// Whether every entry is zero.
    pub fn is_zero(&self) -> bool {
        self.max_abs() == T::zero()
    }

    /// `y = A x`, without allocating, in O(stored entries).
    ///
    /// # Panics
    ///
    /// If `x` or `y` does not have n entries.
    ///
    /// ```
    /// use vibration::matrix::SymmetricMatrix;
    /// let m = SymmetricMatrix::diagonal(vec![2.0_f64, 3.0])?;
    /// let mut y = [0.0; 2];
    /// m.mul_vec(&[1.0, 1.0], &mut y);
    /// assert_eq!(y, [2.0, 3.0]);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn mul_vec(&self, x: &[T], y: &mut [T]) {
        self.mul_acc(T::zero(), y, T::one(), x);
    }

    /// `y ← β y + α A x`, without allocating (`β = 0` overwrites `y`, NaN in it
    /// included).
    ///
    /// # Panics
    ///
    /// If `x` or `y` does not have n entries.
    ///
    /// ```
    /// use vibration::matrix::SymmetricMatrix;
    /// let k = SymmetricMatrix::tridiagonal(vec![2.0_f64, 1.0], vec![-1.0])?;
    /// let mut r = [1.0, 1.0];
    /// k.mul_acc(1.0, &mut r, -1.0, &[1.0, 0.0]); // r − K x
    /// assert_eq!(r, [-1.0, 2.0]);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    #[inline]
    pub fn mul_acc(&self, beta: T, y: &mut [T], alpha: T, x: &[T]) {
        let n = self.n;
        assert!(
            x.len() == n && y.len() == n,
            "SymmetricMatrix::mul_acc: vectors must have {n} entries (got {} and {})",
            x.len(),
            y.len()
        );
        if beta == T::zero() {
            y.iter_mut().for_each(|v| *v = T::zero());
        } else if beta != T::one() {
            y.iter_mut().for_each(|v| *v *= beta);
        }
        match &self.repr {
            Repr::Diagonal(d) => {
                for ((y, &d), &x) in y.iter_mut().zip(d).zip(x) {
                    *y += alpha * (d * x);
                }
            }
            Repr::Banded { width: 1, band } => tridiagonal_acc(band, y, alpha, x),
            Repr::Banded { width, band } => {
                let w = *width;
                for j in 0..n {
                    let col = &band[j * (w + 1)..(j + 1) * (w + 1)];
                    let xj = x[j];
                    let mut s = col[0] * xj;
                    let end = n.min(j + w + 1);
                    for (i, &a) in (j + 1..end).zip(&col[1..]) {
                        y[i] += alpha * (a * xj);
                        s += a * x[i];
                    }
                    y[j] += alpha * s;
                }
            }
            Repr::Sparse {
                start,
                rows,
                values,
            } => {
                for j in 0..n {
                    let xj = x[j];
                    let (p0, p1) = (start[j], start[j + 1]);
                    let mut s = values[p0] * xj;
                    for (&i, &a) in rows[p0 + 1..p1].iter().zip(&values[p0 + 1..p1]) {
                        y[i] += alpha * (a * xj);
                        s += a * x[i];
                    }
                    y[j] += alpha * s;
                }
            }
            Repr::Dense(a) => {
                let mut yv = nalgebra::DVectorViewMut::from_slice(y, n);
                let xv = nalgebra::DVectorView::from_slice(x, n);
                yv.gemv(alpha, a, &xv, T::one());
            }
        }
    }

    /// `½ xᵀ A x` (the energy of a mass or stiffness matrix), without allocating.
    ///
    /// # Panics
    ///
    /// If `x` does not have n entries.
    pub(crate) fn half_quadratic_form(&self, x: &[T]) -> T {
        let n = self.n;
        assert!(
            x.len() == n,
            "SymmetricMatrix: vector must have {n} entries (got {})",
            x.len()
        );
        let mut s = T::zero();
        let two = T::lit(2.0);
        self.for_each_lower(|i, j, v| {
            let term = v * x[i] * x[j];
            s += if i == j { term } else { two * term };
        });
        T::lit(0.5) * s
    }

    /// The dense n × n matrix.
    ///
    /// # Errors
    ///
    /// [`TooLarge`](VibrationError::TooLarge) if n² entries cannot be allocated.
    ///
    /// ```
    /// use vibration::matrix::SymmetricMatrix;
    /// let m = SymmetricMatrix::diagonal(vec![1.0_f64, 2.0])?;
    /// assert_eq!(m.to_dense()?, vibration::nalgebra::dmatrix![1.0, 0.0; 0.0, 2.0]);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn to_dense(&self) -> Result<DMatrix<T>> {
        if let Repr::Dense(a) = &self.repr {
            return Ok(a.clone());
        }
        let mut a = alloc::zeros("dense copy of a symmetric matrix", self.n, self.n)?;
        self.for_each_lower(|i, j, v| {
            a[(i, j)] = v;
            a[(j, i)] = v;
        });
        Ok(a)
    }

    /// The linear combination `Σ cₖ Aₖ` of matrices of one dimension, in the storage of
    /// their union: diagonal if all are, banded with the widest band if all are banded
    /// or diagonal, dense if one is dense, sparse otherwise. (Newmark's effective
    /// stiffness `M + γh C + βh² K` is one.)
    ///
    /// # Errors
    ///
    /// [`Empty`](VibrationError::Empty) for no terms,
    /// [`DimensionMismatch`](VibrationError::DimensionMismatch) for matrices of
    /// different dimensions, [`NonFinite`](VibrationError::NonFinite) for a NaN or
    /// infinite coefficient, [`Overflow`](VibrationError::Overflow) if an entry of the
    /// sum overflows, [`TooLarge`](VibrationError::TooLarge) if it cannot be allocated.
    ///
    /// ```
    /// use vibration::matrix::{Storage, SymmetricMatrix};
    /// let m = SymmetricMatrix::diagonal(vec![1.0_f64; 3])?;
    /// let k = SymmetricMatrix::tridiagonal(vec![2.0; 3], vec![-1.0; 2])?;
    /// let e = SymmetricMatrix::combination(&[(1.0, &m), (0.25, &k)])?;
    /// assert_eq!(e.storage(), Storage::Banded { bandwidth: 1 });
    /// assert_eq!((e[(0, 0)], e[(1, 0)]), (1.5, -0.25));
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn combination(terms: &[(T, &SymmetricMatrix<T>)]) -> Result<Self> {
        let Some(&(_, first)) = terms.first() else {
            return Err(VibrationError::Empty {
                name: "linear combination",
            });
        };
        let n = first.n;
        for &(c, a) in terms {
            if a.n != n {
                return Err(VibrationError::DimensionMismatch {
                    name: "matrix of a linear combination",
                    expected: n,
                    rows: a.n,
                    cols: a.n,
                });
            }
            if !c.finite() {
                return Err(VibrationError::NonFinite {
                    name: "coefficient of a linear combination",
                    value: c.to_f64(),
                });
            }
        }
        let overflow = VibrationError::Overflow {
            quantity: "linear combination of matrices",
        };
        let kinds = terms.iter().map(|(_, a)| &a.repr);
        let result = if kinds.clone().all(|r| matches!(r, Repr::Diagonal(_))) {
            let mut d = alloc::filled("diagonal of a combination", n, T::zero())?;
            for &(c, a) in terms {
                a.for_each_lower(|i, _, v| d[i] += c * v);
            }
            Self::with(n, Repr::Diagonal(d))
        } else if kinds.clone().any(|r| matches!(r, Repr::Dense(_))) {
            let mut d = alloc::zeros("dense combination", n, n)?;
            for &(c, a) in terms {
                a.for_each_lower(|i, j, v| {
                    d[(i, j)] += c * v;
                    if i != j {
                        d[(j, i)] += c * v;
                    }
                });
            }
            Self::with(n, Repr::Dense(d))
        } else if kinds.clone().all(|r| !matches!(r, Repr::Sparse { .. })) {
            let width = terms
                .iter()
                .map(|(_, a)| match &a.repr {
                    Repr::Banded { width, .. } => *width,
                    _ => 0,
                })
                .max()
                .unwrap_or(0);
            let len = alloc::count("band of a combination", width + 1, n)?;
            let mut band = alloc::filled("band of a combination", len, T::zero())?;
            for &(c, a) in terms {
                a.for_each_lower(|i, j, v| band[j * (width + 1) + i - j] += c * v);
            }
            Self::with(n, Repr::Banded { width, band })
        } else {
            let count = terms.iter().map(|(_, a)| a.stored_entries()).sum();
            let mut entries = alloc::with_capacity("entries of a combination", count)?;
            for &(c, a) in terms {
                a.for_each_lower(|i, j, v| entries.push((j, i, c * v)));
            }
            let (start, rows, values) = compress(n, entries).map_err(|e| match e {
                VibrationError::NonFinite { .. } => overflow.clone(),
                e => e,
            })?;
            Self::with(
                n,
                Repr::Sparse {
                    start,
                    rows,
                    values,
                },
            )
        };
        // Every entry, not the largest: ∞ − ∞ is a NaN that `max` would pass over.
        let mut finite = true;
        result.for_each_lower(|_, _, v| finite &= v.finite());
        if finite { Ok(result) } else { Err(overflow) }
    }

    /// Whether `A` is positive semidefinite to within rounding, by the cheapest proof
    /// that holds: a nonnegative, diagonally dominant matrix (Gershgorin, O(nnz)) is;
    /// otherwise `A / max|Aᵢⱼ| + 16 n ε I` must have a Cholesky factorisation (in the
    /// storage of `A`).
    pub(crate) fn is_semidefinite(&self) -> bool {
        let scale = self.max_abs();
        if scale == T::zero() {
            return true;
        }
        let n = self.n;
        let tol = rounding(n, scale);
        // Row i's diagonal less the absolute off-diagonal entries of its row.
        let mut margin = vec![T::zero(); n];
        self.for_each_lower(|i, j, v| {
            if i == j {
                margin[i] += v;
            } else {
                margin[i] -= v.abs();
                margin[j] -= v.abs();
            }
        });
        if margin.iter().all(|&d| d + tol >= T::zero()) {
            return true;
        }
        SymmetricFactor::shifted(self, rounding(n, T::one()), "semidefinite check").is_ok()
    }
}

impl<T: Real> core::ops::Index<(usize, usize)> for SymmetricMatrix<T> {
    type Output = T;

    /// `a[(i, j)]`, as [`get`](SymmetricMatrix::get).
    fn index(&self, (i, j): (usize, usize)) -> &T {
        self.entry(i, j)
    }
}

/// `y += α A x` for a tridiagonal band (`band[2j]` the diagonal, `band[2j + 1]` the entry
/// below it).
#[inline]
fn tridiagonal_acc<T: Real>(band: &[T], y: &mut [T], alpha: T, x: &[T]) {
    let n = x.len();
    if n == 1 {
        y[0] += alpha * (band[0] * x[0]);
        return;
    }
    y[0] += alpha * (band[0] * x[0] + band[1] * x[1]);
    for i in 1..n - 1 {
        let s = band[2 * i - 1] * x[i - 1] + band[2 * i] * x[i] + band[2 * i + 1] * x[i + 1];
        y[i] += alpha * s;
    }
    let i = n - 1;
    y[i] += alpha * (band[2 * i - 1] * x[i - 1] + band[2 * i] * x[i]);
}

/// Lower-triangle entries `(col, row, value)` (row ≥ col), in any order, duplicates
/// allowed, compressed by columns: rows ascending, duplicates summed in the order given,
/// off-diagonal sums of zero dropped, the diagonal present (zero if absent) and first.
#[allow(clippy::type_complexity)]
fn compress<T: Real>(
    n: usize,
    mut entries: Vec<(usize, usize, T)>,
) -> Result<(Vec<usize>, Vec<usize>, Vec<T>)> {
    entries
        .try_reserve_exact(n)
        .map_err(|_| VibrationError::TooLarge {
            name: "sparse matrix entries",
            requested: entries.len().saturating_add(n),
        })?;
    entries.extend((0..n).map(|j| (j, j, T::zero())));
    entries.sort_by_key(|&(j, i, _)| (j, i));
    let mut start = alloc::with_capacity("sparse matrix columns", n + 1)?;
    let mut rows = alloc::with_capacity("sparse matrix rows", entries.len())?;
    let mut values = alloc::with_capacity("sparse matrix values", entries.len())?;
    let mut k = 0;
    for j in 0..n {
        start.push(rows.len());
        while k < entries.len() && entries[k].0 == j {
            let i = entries[k].1;
            let mut v = T::zero();
            while k < entries.len() && entries[k].0 == j && entries[k].1 == i {
                v += entries[k].2;
                k += 1;
            }
            if i == j || v != T::zero() {
                rows.push(i);
                values.push(v);
            }
        }
    }
    start.push(rows.len());
    if let Some(bad) = values.iter().find(|x| !x.finite()) {
        return Err(VibrationError::NonFinite {
            name: "sum of sparse matrix entries",
            value: bad.to_f64(),
        });
    }
    Ok((start, rows, values))
}

#[cfg(test)]
mod tests;
