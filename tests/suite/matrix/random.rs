//! Random symmetric matrices of chosen sparsity patterns, the triplets that assemble
//! them (each entry split into pieces, positions repeated, zeros given explicitly), and
//! the dense reference they must equal.

use nalgebra::DMatrix;
use proptest::prelude::*;
use vibration::Real;

/// SplitMix64: a small deterministic source, seeded by proptest.
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Self {
        Self(seed)
    }

    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1).
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform in [−1, 1).
    pub fn sym(&mut self) -> f64 {
        2.0 * self.unit() - 1.0
    }

    /// Uniform in `0..k` (`k ≥ 1`).
    pub fn below(&mut self, k: usize) -> usize {
        (self.next_u64() % k as u64) as usize
    }

    pub fn chance(&mut self, p: f64) -> bool {
        self.unit() < p
    }

    /// A random permutation of `0..n`: `p[old] = new`.
    pub fn permutation(&mut self, n: usize) -> Vec<usize> {
        let mut p: Vec<usize> = (0..n).collect();
        for i in (1..n).rev() {
            p.swap(i, self.below(i + 1));
        }
        p
    }

    pub fn shuffle<X>(&mut self, v: &mut [X]) {
        for i in (1..v.len()).rev() {
            v.swap(i, self.below(i + 1));
        }
    }
}

/// The sparsity patterns the tests draw from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Pattern {
    /// Nothing off the diagonal.
    Diagonal,
    /// A band of half-width 1 to 4, partly filled.
    Band,
    /// A band under a random permutation of the indices (wide in the natural order,
    /// narrow after reverse Cuthill–McKee).
    ScrambledBand,
    /// Each lower position with probability about 3/n.
    RandomSparse,
    /// The last row and column full (an arrow pointing down: minimal envelope as given).
    Arrow,
    /// A star graph whose hub is a random index (the first row full when it is 0).
    Star,
    /// Every position.
    Dense,
    /// Disconnected dense or tridiagonal blocks of 1 to 8 indices, scrambled.
    Blocks,
}

pub const PATTERNS: [Pattern; 8] = [
    Pattern::Diagonal,
    Pattern::Band,
    Pattern::ScrambledBand,
    Pattern::RandomSparse,
    Pattern::Arrow,
    Pattern::Star,
    Pattern::Dense,
    Pattern::Blocks,
];

pub fn any_pattern() -> impl Strategy<Value = Pattern> {
    proptest::sample::select(&PATTERNS[..])
}

/// The sparse patterns, whose natural storage is sparse for n large enough.
pub fn sparse_pattern() -> impl Strategy<Value = Pattern> {
    proptest::sample::select(
        &[
            Pattern::ScrambledBand,
            Pattern::RandomSparse,
            Pattern::Star,
            Pattern::Blocks,
        ][..],
    )
}

/// The strictly lower positions `(i, j)`, `i > j`, of `pattern` for dimension `n`
/// (each once).
pub fn positions(pattern: Pattern, n: usize, rng: &mut Rng) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let lower = |a: usize, b: usize| if a > b { (a, b) } else { (b, a) };
    match pattern {
        Pattern::Diagonal => {}
        Pattern::Band | Pattern::ScrambledBand => {
            if n > 1 {
                let w = 1 + rng.below(4.min(n - 1));
                let p = match pattern {
                    Pattern::Band => (0..n).collect(),
                    _ => rng.permutation(n),
                };
                for j in 0..n {
                    for i in j + 1..n.min(j + w + 1) {
                        // The first subdiagonal always, so that the graph is connected.
                        if i == j + 1 || rng.chance(0.6) {
                            out.push(lower(p[i], p[j]));
                        }
                    }
                }
            }
        }
        Pattern::RandomSparse => {
            let p = (3.0 / n as f64).min(1.0);
            for j in 0..n {
                for i in j + 1..n {
                    if rng.chance(p) {
                        out.push((i, j));
                    }
                }
            }
        }
        Pattern::Arrow => out.extend((0..n.saturating_sub(1)).map(|j| (n - 1, j))),
        Pattern::Star => {
            let hub = if rng.chance(0.5) { 0 } else { rng.below(n) };
            out.extend((0..n).filter(|&j| j != hub).map(|j| lower(hub, j)));
        }
        Pattern::Dense => {
            for j in 0..n {
                out.extend((j + 1..n).map(|i| (i, j)));
            }
        }
        Pattern::Blocks => {
            let p = rng.permutation(n);
            let mut begin = 0;
            while begin < n {
                let size = (1 + rng.below(8)).min(n - begin);
                let dense = rng.chance(0.5);
                for j in begin..begin + size {
                    for i in j + 1..begin + size {
                        if dense || i == j + 1 {
                            out.push(lower(p[i], p[j]));
                        }
                    }
                }
                begin += size;
            }
        }
    }
    out
}

/// A random symmetric matrix on `pattern`: off-diagonal entries `±10^e`, `e` uniform in
/// `[−spread, spread]`, diagonal entries alike (one in ten zero).
pub fn symmetric(pattern: Pattern, n: usize, spread: f64, rng: &mut Rng) -> DMatrix<f64> {
    let mut a = DMatrix::zeros(n, n);
    let value = |rng: &mut Rng| rng.sym().signum() * 10f64.powf(spread * rng.sym());
    for i in 0..n {
        if !rng.chance(0.1) {
            a[(i, i)] = value(rng);
        }
    }
    for (i, j) in positions(pattern, n, rng) {
        let v = value(rng);
        a[(i, j)] = v;
        a[(j, i)] = v;
    }
    a
}

/// A symmetric positive definite matrix on `pattern` of 2-norm condition number at most
/// about `kappa` (≥ 1), not diagonally dominant in general, times `10^scale`: the random
/// symmetric `B` (entries in [−1, 1]) shifted along the diagonal, `B + (s − l) I` with
/// `[l, u]` the Gershgorin interval of `B` and `s = (u − l)/(κ − 1)` (so that the
/// eigenvalues lie in `[s, s + u − l]`).
pub fn spd(pattern: Pattern, n: usize, kappa: f64, scale: f64, rng: &mut Rng) -> DMatrix<f64> {
    let mut b = DMatrix::zeros(n, n);
    for i in 0..n {
        b[(i, i)] = rng.sym();
    }
    for (i, j) in positions(pattern, n, rng) {
        let v = rng.sym();
        b[(i, j)] = v;
        b[(j, i)] = v;
    }
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for i in 0..n {
        let r: f64 = (0..n).filter(|&j| j != i).map(|j| b[(i, j)].abs()).sum();
        lo = lo.min(b[(i, i)] - r);
        hi = hi.max(b[(i, i)] + r);
    }
    let s = if hi - lo > 1e-3 && kappa > 1.0 {
        (hi - lo) / (kappa - 1.0)
    } else {
        1.0
    };
    for i in 0..n {
        b[(i, i)] += s - lo;
    }
    b * 10f64.powf(scale)
}

/// The triplets of `a` (in `T`), assembled as a finite-element code might: every entry
/// (each triangle separately) split into one to three pieces that sum to it, the
/// positions of structural zeros given as `0` or as a pair `u, −u`, the whole list
/// shuffled. Returns the triplets and the matrix they assemble to: the lower triangle
/// summed in the order given (as `from_triplets` sums), mirrored.
#[allow(clippy::type_complexity)]
pub fn triplets<T: Real>(a: &DMatrix<T>, rng: &mut Rng) -> (Vec<(usize, usize, T)>, DMatrix<T>) {
    let n = a.nrows();
    let mut t = Vec::new();
    for j in 0..n {
        for i in 0..n {
            let v = a[(i, j)];
            if v != T::zero() {
                let pieces = 1 + rng.below(3);
                let mut rest = v;
                for _ in 1..pieces {
                    let p = v * T::lit(rng.sym());
                    t.push((i, j, p));
                    rest -= p;
                }
                t.push((i, j, rest));
            } else if i != j && rng.chance(0.02) {
                // A structural zero at a position of either triangle.
                if rng.chance(0.5) {
                    t.push((i, j, T::zero()));
                } else {
                    let u = T::lit(rng.sym());
                    t.extend([(i, j, u), (i, j, -u)]);
                }
            }
        }
    }
    rng.shuffle(&mut t);
    let mut sum = DMatrix::zeros(n, n);
    for &(i, j, v) in &t {
        if i >= j {
            sum[(i, j)] += v;
        }
    }
    for j in 0..n {
        for i in j + 1..n {
            sum[(j, i)] = sum[(i, j)];
        }
    }
    (t, sum)
}

/// `a` converted to `T` (rounded to nearest for f32).
pub fn cast<T: Real>(a: &DMatrix<f64>) -> DMatrix<T> {
    a.map(T::lit)
}

/// `a` converted to f64 (exact).
pub fn wide<T: Real>(a: &DMatrix<T>) -> DMatrix<f64> {
    a.map(|x| x.to_f64())
}

/// The half-bandwidth of the nonzeros of `a` and the number of nonzeros of its strict
/// lower triangle.
pub fn structure<T: Real>(a: &DMatrix<T>) -> (usize, usize) {
    let n = a.nrows();
    let (mut w, mut nz) = (0, 0);
    for j in 0..n {
        for i in j + 1..n {
            if a[(i, j)] != T::zero() {
                w = w.max(i - j);
                nz += 1;
            }
        }
    }
    (w, nz)
}

/// The machine epsilon of `T`, in f64.
pub fn eps<T: Real>() -> f64 {
    <T as Real>::epsilon().to_f64()
}
