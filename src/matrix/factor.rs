//! The Cholesky factorisation of a symmetric positive definite [`SymmetricMatrix`] in
//! the storage it has: a division for a diagonal matrix, an envelope (skyline) factor for
//! a banded or sparse one (a sparse one reordered by reverse Cuthill–McKee when that
//! shrinks the envelope), the scaled dense factor otherwise.
//!
//! The envelope of row `i` runs from its first nonzero column `fᵢ` to the diagonal, and
//! Cholesky fills nothing outside it, so a band of width `w` costs `O(n w²)` to factor
//! and `O(n w)` to solve. All of them factor `A/s`, `s = max|Aᵢⱼ|`, so that nothing
//! overflows for any representable `A`.

use super::{Repr, SymmetricMatrix};
use crate::Real;
use crate::error::{Result, VibrationError};
use crate::numerics::alloc;
use crate::numerics::linalg::SpdFactor;

/// `A = s L Lᵀ` (or `P A Pᵀ = s L Lᵀ`) in the storage of `A`; see the module docs.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum SymmetricFactor<T> {
    /// The diagonal itself: the solve divides.
    Diagonal(Vec<T>),
    Envelope(Envelope<T>),
    Dense(SpdFactor<T>),
}

/// The envelope Cholesky factor `L Lᵀ = P A Pᵀ / s`: row `i` of `L` holds columns
/// `first[i]..=i` at `l[start[i]..start[i + 1]]`, the diagonal last.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Envelope<T> {
    first: Vec<usize>,
    start: Vec<usize>,
    l: Vec<T>,
    scale: T,
    /// The reordering as its cycles (fixed points left out), each listed from its first
    /// index: `P b` moves `b[c₁]` to `c₀`, `b[c₂]` to `c₁`, …, `b[c₀]` to the last.
    cycles: Vec<usize>,
    cycle_start: Vec<usize>,
    /// `new[i]`: the row of `P A Pᵀ` of row `i` of `A`.
    new: Vec<usize>,
}

impl<T: Real> SymmetricFactor<T> {
    /// Factors `a`.
    ///
    /// # Errors
    ///
    /// [`NotPositiveDefinite`](VibrationError::NotPositiveDefinite) (with `name`) if `a`
    /// is zero or not positive definite to working precision,
    /// [`TooLarge`](VibrationError::TooLarge) if the factor cannot be allocated.
    pub(crate) fn new(a: &SymmetricMatrix<T>, name: &'static str) -> Result<Self> {
        Self::shifted(a, T::zero(), name)
    }

    /// Factors `A/s + δ I`, `s = max|Aᵢⱼ|` (`δ = 0`: [`new`](Self::new)).
    pub(crate) fn shifted(a: &SymmetricMatrix<T>, delta: T, name: &'static str) -> Result<Self> {
        let err = VibrationError::NotPositiveDefinite { name };
        let scale = a.max_abs();
        if !(scale.finite() && scale > T::zero()) {
            return Err(err);
        }
        match a.repr() {
            Repr::Diagonal(d) => {
                if delta != T::zero() {
                    let ok = d.iter().all(|&x| x / scale + delta > T::zero());
                    return if ok {
                        Ok(Self::Diagonal(d.clone()))
                    } else {
                        Err(err)
                    };
                }
                match d.iter().all(|&x| x > T::zero()) {
                    true => Ok(Self::Diagonal(d.clone())),
                    false => Err(err),
                }
            }
            Repr::Dense(m) => {
                let n = m.nrows();
                let shifted = if delta == T::zero() {
                    m.clone()
                } else {
                    m / scale + nalgebra::DMatrix::identity(n, n) * delta
                };
                SpdFactor::in_place(shifted, name).map(Self::Dense)
            }
            Repr::Banded { .. } | Repr::Sparse { .. } => {
                let mut f = Envelope::symbolic(a)?;
                f.numeric(a, delta, name)?;
                Ok(Self::Envelope(f))
            }
        }
    }

    /// Factors `a`, which has the structure (storage and pattern) of the matrix this was
    /// the factor of, in this factor's storage: no allocation for a diagonal or
    /// envelope factor. On an error the factor is left unusable.
    pub(crate) fn refactor(&mut self, a: &SymmetricMatrix<T>, name: &'static str) -> Result<()> {
        let err = VibrationError::NotPositiveDefinite { name };
        match (self, a.repr()) {
            (Self::Diagonal(d), Repr::Diagonal(a)) => {
                d.copy_from_slice(a);
                match d.iter().all(|&x| x > T::zero() && x.finite()) {
                    true => Ok(()),
                    false => Err(err),
                }
            }
            (Self::Envelope(f), Repr::Banded { .. } | Repr::Sparse { .. }) => {
                f.numeric(a, T::zero(), name)
            }
            (Self::Dense(f), Repr::Dense(a)) => f.refactor(a, name),
            (this, _) => {
                *this = Self::new(a, name)?;
                Ok(())
            }
        }
    }

    /// `b ← A⁻¹ b` in place, without allocating.
    #[inline]
    pub(crate) fn solve(&self, b: &mut [T]) {
        match self {
            Self::Diagonal(d) => {
                for (x, &d) in b.iter_mut().zip(d) {
                    *x /= d;
                }
            }
            Self::Envelope(f) => f.solve(b),
            Self::Dense(f) => f.solve(b),
        }
    }

    /// The number of entries the factor holds.
    pub(crate) fn stored_entries(&self) -> usize {
        match self {
            Self::Diagonal(d) => d.len(),
            Self::Envelope(f) => f.l.len(),
            Self::Dense(f) => f.lower().len(),
        }
    }
}

/// The lower-triangle pattern of `a` as columns of rows (`i ≥ j`): every stored position
/// (zeros in a band or a sparse pattern included, so that a matrix of the same structure
/// with other values fits the factor), the diagonal included.
fn lower_pattern<T: Real>(a: &SymmetricMatrix<T>) -> Result<Vec<Vec<usize>>> {
    let n = a.dim();
    let mut cols: Vec<Vec<usize>> = Vec::new();
    cols.try_reserve_exact(n)
        .map_err(|_| VibrationError::TooLarge {
            name: "matrix pattern",
            requested: n,
        })?;
    cols.resize(n, Vec::new());
    a.for_each_lower(|i, j, _| cols[j].push(i));
    Ok(cols)
}

/// The reverse Cuthill–McKee ordering of the graph of a symmetric pattern (`cols[j]`: the
/// rows `i ≥ j` of column `j`), each connected component from a pseudo-peripheral node
/// (George–Liu): `order[k]` is the old index of new index `k`.
fn reverse_cuthill_mckee(cols: &[Vec<usize>]) -> Vec<usize> {
    let n = cols.len();
    let mut adj: Vec<Vec<usize>> = vec![Vec::new(); n];
    for (j, rows) in cols.iter().enumerate() {
        for &i in rows {
            if i != j {
                adj[i].push(j);
                adj[j].push(i);
            }
        }
    }
    for a in &mut adj {
        a.sort_unstable_by_key(|&v| v);
    }
    let degree: Vec<usize> = adj.iter().map(Vec::len).collect();
    let mut order = Vec::with_capacity(n);
    let mut placed = vec![false; n];
    let mut level = vec![usize::MAX; n];
    // A breadth-first search from `root` over unplaced nodes: the nodes of the last
    // level and the number of levels (`level` is left marked).
    let bfs = |root: usize, level: &mut Vec<usize>, placed: &[bool]| -> (Vec<usize>, usize) {
        let mut queue = vec![root];
        let mut seen = vec![root];
        level[root] = 0;
        let mut head = 0;
        let mut depth = 0;
        while head < queue.len() {
            let v = queue[head];
            head += 1;
            depth = depth.max(level[v]);
            for &w in &adj[v] {
                if !placed[w] && level[w] == usize::MAX {
                    level[w] = level[v] + 1;
                    queue.push(w);
                    seen.push(w);
                }
            }
        }
        let last = queue
            .iter()
            .copied()
            .filter(|&v| level[v] == depth)
            .collect();
        for v in seen {
            level[v] = usize::MAX;
        }
        (last, depth)
    };
    for seed in 0..n {
        if placed[seed] {
            continue;
        }
        // George–Liu: move to a node of least degree in the last level while that
        // deepens the level structure.
        let mut root = seed;
        let (mut last, mut depth) = bfs(root, &mut level, &placed);
        while let Some(&candidate) = last.iter().min_by_key(|&&v| degree[v]) {
            let (next_last, next_depth) = bfs(candidate, &mut level, &placed);
            if next_depth <= depth {
                break;
            }
            (root, last, depth) = (candidate, next_last, next_depth);
        }
        // Cuthill–McKee from the root: neighbours by increasing degree.
        let begin = order.len();
        order.push(root);
        placed[root] = true;
        let mut head = begin;
        let mut next = Vec::new();
        while head < order.len() {
            let v = order[head];
            head += 1;
            next.clear();
            next.extend(adj[v].iter().copied().filter(|&w| !placed[w]));
            next.sort_by_key(|&w| degree[w]);
            for &w in &next {
                placed[w] = true;
                order.push(w);
            }
        }
    }
    order.reverse();
    order
}

/// An ordering of the coordinates that narrows the band of the union of `matrices`
/// (their stored positions) by reverse Cuthill–McKee, when it does: `order[k]` the old
/// index of new index `k`, and the half-bandwidth under it; `None` when the natural
/// order's band is as narrow.
pub(crate) fn band_reducing_order<T: Real>(
    matrices: &[&SymmetricMatrix<T>],
) -> Option<(Vec<usize>, usize)> {
    let n = matrices.first()?.dim();
    let mut cols: Vec<Vec<usize>> = vec![Vec::new(); n];
    for a in matrices {
        a.for_each_lower(|i, j, v| {
            if i == j || v != T::zero() {
                cols[j].push(i);
            }
        });
    }
    for c in &mut cols {
        c.sort_unstable();
        c.dedup();
    }
    let width = |new: &dyn Fn(usize) -> usize| {
        cols.iter()
            .enumerate()
            .flat_map(|(j, rows)| rows.iter().map(move |&i| (i, j)))
            .map(|(i, j)| new(i).abs_diff(new(j)))
            .max()
            .unwrap_or(0)
    };
    let natural = width(&|i| i);
    let order = reverse_cuthill_mckee(&cols);
    let mut new = vec![0; n];
    for (k, &old) in order.iter().enumerate() {
        new[old] = k;
    }
    let reordered = width(&|i| new[i]);
    (reordered < natural).then_some((order, reordered))
}

/// The envelope size `Σᵢ (i − fᵢ + 1)` of the pattern under `new` (old → new index),
/// with the first columns `first`.
fn envelope(cols: &[Vec<usize>], new: &[usize]) -> (usize, Vec<usize>) {
    let n = cols.len();
    let mut first: Vec<usize> = (0..n).collect();
    for (j, rows) in cols.iter().enumerate() {
        for &i in rows {
            let (a, b) = (new[i], new[j]);
            let (row, col) = if a >= b { (a, b) } else { (b, a) };
            first[row] = first[row].min(col);
        }
    }
    let size = first.iter().enumerate().map(|(i, &f)| i - f + 1).sum();
    (size, first)
}

impl<T: Real> Envelope<T> {
    /// The structure of the factor of `a` (banded or sparse): the ordering and the
    /// envelope, with room for the values.
    fn symbolic(a: &SymmetricMatrix<T>) -> Result<Self> {
        let n = a.dim();
        let cols = lower_pattern(a)?;
        let natural: Vec<usize> = (0..n).collect();
        let (size, first) = envelope(&cols, &natural);
        let (new, first) = match a.repr() {
            Repr::Sparse { .. } => {
                let order = reverse_cuthill_mckee(&cols);
                let mut new = vec![0; n];
                for (k, &old) in order.iter().enumerate() {
                    new[old] = k;
                }
                let (reordered, first_reordered) = envelope(&cols, &new);
                if reordered < size {
                    (new, first_reordered)
                } else {
                    (natural, first)
                }
            }
            _ => (natural, first),
        };
        let mut start = Vec::with_capacity(n + 1);
        let mut total = 0usize;
        for (i, &f) in first.iter().enumerate() {
            start.push(total);
            total += i - f + 1;
        }
        start.push(total);
        let l = alloc::filled("envelope Cholesky factor", total, T::zero())?;
        // The cycles of the permutation `P b = b[order]`.
        let mut order = vec![0; n];
        for (old, &k) in new.iter().enumerate() {
            order[k] = old;
        }
        let (mut cycles, mut cycle_start) = (Vec::new(), Vec::new());
        let mut seen = vec![false; n];
        for c0 in 0..n {
            if seen[c0] || order[c0] == c0 {
                continue;
            }
            cycle_start.push(cycles.len());
            let mut c = c0;
            while !seen[c] {
                seen[c] = true;
                cycles.push(c);
                c = order[c];
            }
        }
        cycle_start.push(cycles.len());
        Ok(Self {
            first,
            start,
            l,
            scale: T::one(),
            cycles,
            cycle_start,
            new,
        })
    }

    /// Factors `A/s + δ I` into the structure (`a` has the pattern it was made for).
    fn numeric(&mut self, a: &SymmetricMatrix<T>, delta: T, name: &'static str) -> Result<()> {
        let err = VibrationError::NotPositiveDefinite { name };
        let scale = a.max_abs();
        if !(scale.finite() && scale > T::zero()) {
            return Err(err);
        }
        self.scale = scale;
        self.l.iter_mut().for_each(|x| *x = T::zero());
        let (first, start, new) = (&self.first, &self.start, &self.new);
        let l = &mut self.l;
        a.for_each_lower(|i, j, v| {
            let (p, q) = (new[i], new[j]);
            let (row, col) = if p >= q { (p, q) } else { (q, p) };
            l[start[row] + col - first[row]] = v / scale;
        });
        let n = a.dim();
        for i in 0..n {
            let fi = first[i];
            let row = start[i];
            for j in fi..i {
                let fj = first[j];
                let lo = fi.max(fj);
                let (ri, rj) = (row + lo - fi, start[j] + lo - fj);
                let len = j - lo;
                let dot = dot(&l[ri..ri + len], &l[rj..rj + len]);
                let djj = l[start[j + 1] - 1];
                let pos = row + j - fi;
                l[pos] = (l[pos] - dot) / djj;
            }
            let diag = start[i + 1] - 1;
            let d = l[diag] + delta - dot(&l[row..diag], &l[row..diag]);
            if !(d > T::zero() && d.finite()) {
                return Err(err);
            }
            l[diag] = d.sqrt();
        }
        Ok(())
    }

    /// `b ← A⁻¹ b` in place.
    #[inline]
    fn solve(&self, b: &mut [T]) {
        let n = self.first.len();
        assert_eq!(b.len(), n, "factor solve: vector of the wrong length");
        // b ← P b.
        for c in self.cycle_start.windows(2) {
            let cyc = &self.cycles[c[0]..c[1]];
            let t = b[cyc[0]];
            for k in 1..cyc.len() {
                b[cyc[k - 1]] = b[cyc[k]];
            }
            b[cyc[cyc.len() - 1]] = t;
        }
        let l = &self.l;
        for i in 0..n {
            let (fi, row, diag) = (self.first[i], self.start[i], self.start[i + 1] - 1);
            b[i] = (b[i] - dot(&l[row..diag], &b[fi..i])) / l[diag];
        }
        for i in (0..n).rev() {
            let (fi, row, diag) = (self.first[i], self.start[i], self.start[i + 1] - 1);
            let x = b[i] / l[diag];
            b[i] = x;
            for (bc, &lc) in b[fi..i].iter_mut().zip(&l[row..diag]) {
                *bc -= lc * x;
            }
        }
        // b ← Pᵀ b, then the scale.
        for c in self.cycle_start.windows(2) {
            let cyc = &self.cycles[c[0]..c[1]];
            let last = cyc.len() - 1;
            let t = b[cyc[last]];
            for k in (1..=last).rev() {
                b[cyc[k]] = b[cyc[k - 1]];
            }
            b[cyc[0]] = t;
        }
        let s = self.scale;
        for x in b.iter_mut() {
            *x /= s;
        }
    }
}

#[inline]
fn dot<T: Real>(a: &[T], b: &[T]) -> T {
    let mut s = T::zero();
    for (&x, &y) in a.iter().zip(b) {
        s += x * y;
    }
    s
}
