//! The eigenvalues of `G Gᵀ` for an upper bidiagonal `G` with positive entries, each to
//! high relative accuracy, by the differential quotient-difference algorithm with shifts
//! (dqds; Fernando & Parlett 1994, Parlett & Marques 2000), in O(n²) operations.
//!
//! A fixed–free chain of masses `mᵢ` and links `kᵢ` has `K = B diag(k) Bᵀ` (`bᵢ = eᵢ −
//! eᵢ₋₁`) and a diagonal `M`, so its `ω²` are the eigenvalues of `G Gᵀ` with
//! `G = M^{−½} B diag(√k)`: diagonal `√(kᵢ/mᵢ)`, superdiagonal `−√(kᵢ₊₁/mᵢ)`. dqds works
//! on the squares, the qd array `qᵢ = kᵢ/mᵢ`, `eᵢ = kᵢ₊₁/mᵢ`, each one rounding from the
//! model's numbers; every step of it keeps every quantity positive, which is why each
//! eigenvalue comes out accurate relative to itself, however graded the chain.

use crate::Real;

/// The fraction of the Newton step taken as the next shift: Newton overshoots the
/// smallest eigenvalue on the concave pivot function, by a second-order amount.
const DAMPING: f64 = 0.9999;

/// One dqds transform of the active array `q[..n]`, `e[..n − 1]` with shift `tau`
/// (through the buffers `qn`, `en`, copied back on success). On success, the last
/// pivot `f(τ)` (the new array's bottom `q`) and its derivative `f'(τ) < 0` in the
/// shift; `None` (the array unchanged) if a new `q` is not positive: the shift was not
/// below the smallest eigenvalue.
fn transform<T: Real>(
    q: &mut [T],
    e: &mut [T],
    qn: &mut [T],
    en: &mut [T],
    tau: T,
) -> Option<(T, T)> {
    let n = q.len();
    let mut d = q[0] - tau;
    let mut dd = -T::one();
    for k in 0..n - 1 {
        let qk = d + e[k];
        if qk <= T::zero() || !qk.finite() {
            return None;
        }
        let t = q[k + 1] / qk;
        qn[k] = qk;
        en[k] = e[k] * t;
        // d' = d t − τ: its derivative in τ, with t' = −t dd / q̂.
        let dt = -t * dd / qk;
        dd = dd * t + d * dt - T::one();
        d = d * t - tau;
    }
    if d < T::zero() || !d.finite() {
        return None;
    }
    qn[n - 1] = d;
    q.copy_from_slice(&qn[..n]);
    e.copy_from_slice(&en[..n - 1]);
    Some((d, dd))
}

/// The eigenvalues of `G Gᵀ`, ascending, for the qd array `q` (n positive entries, the
/// squared diagonal of `G`) and `e` (n − 1 positive entries, the squared superdiagonal);
/// `None` if an entry is not positive and finite or the iteration does not converge.
pub(crate) fn eigenvalues<T: Real>(mut q: Vec<T>, mut e: Vec<T>) -> Option<Vec<T>> {
    let n = q.len();
    if n == 0 || e.len() + 1 != n {
        return None;
    }
    let positive = |x: &T| *x > T::zero() && x.finite();
    if !q.iter().all(positive) || !e.iter().all(positive) {
        return None;
    }
    let eps = T::epsilon();
    let tol2 = eps * eps;
    let (mut qn, mut en) = (vec![T::zero(); n], vec![T::zero(); n]);
    let mut out = Vec::with_capacity(n);
    // The shifts so far: every eigenvalue of the bottom block is σ plus one of its
    // array's.
    let mut sigma = T::zero();
    // The next shift (a Newton step of the last transform), none after a deflation.
    let mut step: Option<T> = None;
    // The array splits where a coupling `eᵢ` is negligible against both its rows; the
    // iteration works on the bottom block `start..active`, the blocks above wait with
    // the σ they had when they split off (their start and σ, bottom-most last).
    let mut start = 0;
    let mut above: Vec<(usize, T)> = Vec::new();
    let mut active = n;
    let mut budget = 60 * n + 100;
    while active > 0 {
        if active == start {
            // The bottom block is done: the one above it is next.
            (start, sigma) = above.pop()?;
            step = None;
            continue;
        }
        if active - start == 1 {
            out.push(sigma + q[start]);
            active -= 1;
            step = None;
            continue;
        }
        let last = active - 1;
        let bottom = e[last - 1];
        // The bottom coupling is negligible against the eigenvalue it would move.
        if bottom <= tol2 * (sigma + q[last]) || bottom <= tol2 * q[last - 1] {
            out.push(sigma + q[last]);
            active -= 1;
            step = None;
            continue;
        }
        if let Some(i) = (start..last - 1).rfind(|&i| e[i] <= tol2 * q[i].min(q[i + 1])) {
            above.push((start, sigma));
            (start, step) = (i + 1, None);
            continue;
        }
        if budget == 0 {
            return None;
        }
        budget -= 1;
        // The shift: a damped Newton step on the last pivot f(σ) (the bottom `q` of the
        // block shifted by σ, zero at its smallest eigenvalue) from the last transform,
        // or zero after a deflation; the step is halved on every failure and zero after
        // a few, which cannot fail.
        let (qa, ea) = (&mut q[start..active], &mut e[start..active - 1]);
        let mut tau = step.take().unwrap_or(T::zero());
        let mut tries = 0;
        loop {
            if let Some((f, fp)) = transform(qa, ea, &mut qn, &mut en, tau) {
                sigma += tau;
                let newton = -f / fp;
                step = (newton.finite() && newton > T::zero()).then(|| newton * T::lit(DAMPING));
                break;
            }
            tries += 1;
            tau = if tries < 4 {
                tau * T::lit(0.5)
            } else {
                T::zero()
            };
            if tries > 4 {
                return None;
            }
        }
    }
    out.sort_by(|a, b| a.partial_cmp(b).unwrap_or(core::cmp::Ordering::Equal));
    out.iter().all(|x| x.finite()).then_some(out)
}

/// The natural frequencies `ω` (ascending) of a fixed–free chain of masses `m` and link
/// springs `k` (`K = B diag(k) Bᵀ`, `bᵢ = eᵢ − eᵢ₋₁`), each accurate relative to
/// itself; `None` if a spring is zero (a free part), a ratio `kᵢ/mⱼ` is not a positive
/// finite number, or the iteration does not converge (the caller's general path then
/// answers).
pub(crate) fn chain_frequencies<T: Real>(m: &[T], k: &[T]) -> Option<Vec<T>> {
    // In f64 for either scalar (an f32 chain's frequencies to f64's accuracy, rounded).
    let (m64, k64): (Vec<f64>, Vec<f64>) = (
        m.iter().map(|x| x.to_f64()).collect(),
        k.iter().map(|x| x.to_f64()).collect(),
    );
    let w: Vec<T> = chain_frequencies_f64(&m64, &k64)?
        .into_iter()
        .map(T::lit)
        .collect();
    w.iter().all(|x| x.finite()).then_some(w)
}

/// [`chain_frequencies`] in `f64`.
fn chain_frequencies_f64(m: &[f64], k: &[f64]) -> Option<Vec<f64>> {
    type T = f64;
    let n = m.len();
    if n == 0 || k.len() != n {
        return None;
    }
    let mut q: Vec<T> = (0..n).map(|i| k[i] / m[i]).collect();
    let mut e: Vec<T> = (1..n).map(|i| k[i] / m[i - 1]).collect();
    // The array scaled by an even power of two to a largest entry in [1, 4): exact, so
    // the frequencies of a model in other units (by powers of two) are the same bit for
    // bit, and the products of the iteration do not underflow.
    let top = q.iter().chain(&e).fold(0.0, |a: T, &b| a.max(b));
    let (_, ex) = super::scale::split(top);
    let s = ex - ex.rem_euclid(2);
    for x in q.iter_mut().chain(e.iter_mut()) {
        *x = super::scale::ldexp(*x, -s);
    }
    let w: Vec<T> = eigenvalues(q, e)?
        .into_iter()
        .map(|l| super::scale::ldexp(l.sqrt(), s / 2))
        .collect();
    w.iter().all(|x| x.finite()).then_some(w)
}

/// Whether `b` (n × n) is a chain's incidence: `bᵢᵢ = 1`, `bᵢ₋₁,ᵢ = −1`, zero elsewhere.
pub(crate) fn is_chain_incidence<T: Real>(b: &nalgebra::DMatrix<T>) -> bool {
    let n = b.nrows();
    b.ncols() == n
        && (0..n).all(|j| {
            (0..n).all(|i| {
                let expect = if i == j {
                    T::one()
                } else if i + 1 == j {
                    -T::one()
                } else {
                    T::zero()
                };
                b[(i, j)] == expect
            })
        })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn uniform_chain_matches_the_closed_form_to_a_few_ulps() {
        // Unit masses and springs: q = 1, e = 1; ω_j² = 4 sin²((2j − 1)π/(2(2n + 1))).
        for n in [1usize, 2, 3, 10, 200, 1000] {
            let w2 = eigenvalues(vec![1.0_f64; n], vec![1.0; n - 1]).unwrap();
            for (j, &l) in w2.iter().enumerate() {
                let s =
                    ((2 * j + 1) as f64 * std::f64::consts::PI / (2 * (2 * n + 1)) as f64).sin();
                let exact = 4.0 * s * s;
                assert!(
                    (l - exact).abs() <= 64.0 * f64::EPSILON * exact,
                    "n {n} j {j}: {l} vs {exact}"
                );
            }
        }
    }

    #[test]
    fn single_precision_and_extreme_scales() {
        let n = 50;
        let w = chain_frequencies(&vec![1.0_f32; n], &vec![1.0; n]).unwrap();
        let w64 = chain_frequencies(&vec![1.0_f64; n], &vec![1.0; n]).unwrap();
        for (a, b) in w.iter().zip(&w64) {
            assert!((*a as f64 - b).abs() <= 64.0 * f32::EPSILON as f64 * b);
        }
        // Units by a power of two: the same frequencies bit for bit, times 2^±100.
        let scaled =
            chain_frequencies(&vec![2f64.powi(-100); n], &vec![2f64.powi(100); n]).unwrap();
        for (a, b) in scaled.iter().zip(&w64) {
            assert_eq!(*a, b * 2f64.powi(100));
        }
    }

    #[test]
    fn bad_input_is_none() {
        assert!(eigenvalues(vec![1.0_f64, 0.0], vec![1.0]).is_none());
        assert!(eigenvalues(vec![1.0_f64, 1.0], vec![f64::NAN]).is_none());
        assert!(eigenvalues(Vec::<f64>::new(), vec![]).is_none());
    }
}
