//! Linear combinations `a M + b C + c K` of a model's three matrices, made and factored
//! for many coefficients without allocating: the implicit methods' effective stiffness
//! at each step size.

use super::{Repr, SymmetricFactor, SymmetricMatrix};
use crate::Real;
use crate::error::Result;

/// `M`, `C`, `K` in one storage and pattern (that of their sum), so that a combination
/// is one pass over three value arrays.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Pencil<T> {
    terms: [SymmetricMatrix<T>; 3],
    /// The last combination made (its values overwritten by each).
    work: SymmetricMatrix<T>,
}

/// The values of a matrix in its storage order.
fn values<T>(a: &SymmetricMatrix<T>) -> &[T] {
    match &a.repr {
        Repr::Diagonal(d) => d,
        Repr::Banded { band, .. } => band,
        Repr::Sparse { values, .. } => values,
        Repr::Dense(m) => m.as_slice(),
    }
}

fn values_mut<T>(a: &mut SymmetricMatrix<T>) -> &mut [T] {
    match &mut a.repr {
        Repr::Diagonal(d) => d,
        Repr::Banded { band, .. } => band,
        Repr::Sparse { values, .. } => values,
        Repr::Dense(m) => m.as_mut_slice(),
    }
}

impl<T: Real> Pencil<T> {
    /// The pencil of `m`, `c`, `k` (one dimension).
    ///
    /// # Errors
    ///
    /// As [`SymmetricMatrix::combination`].
    pub(crate) fn new(
        m: &SymmetricMatrix<T>,
        c: &SymmetricMatrix<T>,
        k: &SymmetricMatrix<T>,
    ) -> Result<Self> {
        let one = T::one();
        // The union structure: the sum with coefficients that cancel nothing.
        let mut work = SymmetricMatrix::combination(&[(one, m), (one, c), (one, k)])?;
        // Every stored position of the union is kept, zeros included.
        if let Repr::Sparse { .. } = work.repr {
            work = union_pattern(m, c, k)?;
        }
        let aligned = |a: &SymmetricMatrix<T>| -> SymmetricMatrix<T> {
            let mut t = work.clone();
            values_mut(&mut t).iter_mut().for_each(|v| *v = T::zero());
            scatter(a, &mut t);
            t
        };
        Ok(Self {
            terms: [aligned(m), aligned(c), aligned(k)],
            work,
        })
    }

    /// `a M + b C + c K` (in the pencil's storage; the reference is to its buffer).
    pub(crate) fn combine(&mut self, a: T, b: T, c: T) -> &SymmetricMatrix<T> {
        let [m, d, k] = &self.terms;
        let (m, d, k) = (values(m), values(d), values(k));
        for (((w, &m), &d), &k) in values_mut(&mut self.work).iter_mut().zip(m).zip(d).zip(k) {
            *w = a * m + b * d + c * k;
        }
        &self.work
    }

    /// The factor of `a M + b C + c K`.
    pub(crate) fn factor(
        &mut self,
        a: T,
        b: T,
        c: T,
        name: &'static str,
    ) -> Result<SymmetricFactor<T>> {
        SymmetricFactor::new(self.combine(a, b, c), name)
    }

    /// `a M + b C + c K` factored into `f`, a factor this pencil made: no allocation.
    pub(crate) fn refactor(
        &mut self,
        a: T,
        b: T,
        c: T,
        f: &mut SymmetricFactor<T>,
        name: &'static str,
    ) -> Result<()> {
        self.combine(a, b, c);
        f.refactor(&self.work, name)
    }
}

/// The sparse matrix with every position stored in `m`, `c` or `k`, zero-valued.
fn union_pattern<T: Real>(
    m: &SymmetricMatrix<T>,
    c: &SymmetricMatrix<T>,
    k: &SymmetricMatrix<T>,
) -> Result<SymmetricMatrix<T>> {
    let n = m.dim();
    let mut cols: Vec<Vec<usize>> = vec![Vec::new(); n];
    for a in [m, c, k] {
        a.for_each_lower(|i, j, _| cols[j].push(i));
    }
    let mut start = Vec::with_capacity(n + 1);
    let mut rows = Vec::new();
    for (j, col) in cols.iter_mut().enumerate() {
        col.push(j);
        col.sort_unstable();
        col.dedup();
        start.push(rows.len());
        rows.extend_from_slice(col);
    }
    start.push(rows.len());
    let values = vec![T::zero(); rows.len()];
    Ok(SymmetricMatrix::with(
        n,
        Repr::Sparse {
            start,
            rows,
            values,
        },
    ))
}

/// Adds the entries of `a` into `t`, whose structure holds every position of `a`.
fn scatter<T: Real>(a: &SymmetricMatrix<T>, t: &mut SymmetricMatrix<T>) {
    match &mut t.repr {
        Repr::Diagonal(d) => a.for_each_lower(|i, _, v| d[i] += v),
        Repr::Banded { width, band } => {
            let w = *width;
            a.for_each_lower(|i, j, v| band[j * (w + 1) + i - j] += v);
        }
        Repr::Sparse {
            start,
            rows,
            values,
        } => a.for_each_lower(|i, j, v| {
            let col = &rows[start[j]..start[j + 1]];
            let p = col
                .binary_search(&i)
                .expect("the union holds every position");
            values[start[j] + p] += v;
        }),
        Repr::Dense(d) => a.for_each_lower(|i, j, v| {
            d[(i, j)] += v;
            if i != j {
                d[(j, i)] += v;
            }
        }),
    }
}
