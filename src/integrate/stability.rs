//! Stability limits of the conditionally stable methods, checked before the first step.
//!
//! For a linear system every mode `x'' + c x' + ω² x = 0` is stepped by a method's
//! amplification matrix, which grows without bound once `h` passes a limit that depends
//! on the method, `ω` and `c` alone. The modes lie in a box of `(ω, c)` found from the
//! system's operators by Lanczos iteration on the pencils `(K, M)` and `(C, M)`
//! ([`ModeBound`]); a step past the method's smallest limit over the box is refused with
//! [`UnstableStep`](VibrationError::UnstableStep) instead of being run into a blown-up
//! state that stays finite for a long time.

use super::{Dynamics, Integrator};
use crate::error::{Result, VibrationError};
use crate::matrix::{Storage, SymmetricMatrix};
use crate::system::Coordinates;
use crate::{Real, SecondOrderSystem};
use num_complex::Complex;

/// Where the modes of a linear system lie: every eigenvalue λ of
/// `(λ² M + λ C + K) φ = 0` is a root of `λ² + c λ + ω² = 0` with
/// `ω² = φ*Kφ/φ*Mφ ∈ [min_omega², omega²]` and `c = φ*Cφ/φ*Mφ ∈ [min_damping_rate,
/// max_damping_rate]` (the Rayleigh quotients of its shape), so a method stable on every
/// mode `(ω, c)` of this box is stable on the system. From [`Dynamics::mode_bound`].
///
/// For one degree of freedom the box is the mode itself.
///
/// # Examples
///
/// ```
/// use vibration::integrate::{Dynamics, Forced};
/// use vibration::prelude::*;
/// let s = MassSpringDamper::new(1.0, 0.4, 25.0)?;
/// let f = Step::constant(0.0)?;
/// let b = Forced::new(&s, &f)?.mode_bound().unwrap();
/// assert!((b.omega - 5.0).abs() < 1e-14 && (b.min_omega - 5.0).abs() < 1e-14); // rad/s
/// assert!((b.max_damping_rate - 0.4).abs() < 1e-14); // c/m, 1/s
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModeBound<T> {
    /// The highest undamped natural frequency `ω_max` (rad/s): the largest eigenvalue
    /// of `K φ = ω² M φ`, from Lanczos iteration (to rounding for up to 200 degrees of
    /// freedom; beyond, the largest Ritz value plus its residual bound, an estimate that
    /// can miss a mode nearly orthogonal to the start vector).
    pub omega: T,
    /// The lowest undamped natural frequency (rad/s), or a lower bound of it (0 beyond
    /// 200 degrees of freedom).
    pub min_omega: T,
    /// The largest damping rate, the largest eigenvalue of `C φ = c M φ` (1/s).
    pub max_damping_rate: T,
    /// The smallest damping rate (1/s), or a lower bound of it (0 beyond 200 degrees of
    /// freedom): 0 if any mode is undamped.
    pub min_damping_rate: T,
}

/// The box of [`ModeBound`] from the system's operators `K·x`, `C·x`, `M·x` and `M⁻¹·r`:
/// Lanczos on `(K, M)` and `(C, M)`. `None` if the system's operators give a non-finite
/// value.
pub(crate) fn mode_bound<T: Real, S: SecondOrderSystem<T>>(s: &S) -> Option<ModeBound<T>> {
    let large = s.dof() > MAX_STEPS;
    let k_bound = large.then(|| {
        s.stiffness_storage()
            .ok()
            .and_then(|k| gershgorin_bound(s, &k))
    });
    let (w2_min, w2_max) = extremes(s, k_bound.flatten(), |s, x, out| s.mul_stiffness(x, out))?;
    let (c_min, c_max) = if s.damping_structure().is_undamped() {
        (T::zero(), T::zero())
    } else {
        let c_bound = large.then(|| {
            s.damping_storage()
                .ok()
                .and_then(|c| gershgorin_bound(s, &c))
        });
        extremes(s, c_bound.flatten(), |s, x, out| s.mul_damping(x, out))?
    };
    let b = ModeBound {
        omega: w2_max.max(T::zero()).sqrt(),
        min_omega: w2_min.max(T::zero()).sqrt(),
        max_damping_rate: c_max.max(T::zero()),
        min_damping_rate: c_min.max(T::zero()),
    };
    let ok = [b.omega, b.min_omega, b.max_damping_rate, b.min_damping_rate]
        .iter()
        .all(|x| x.finite());
    ok.then_some(b)
}

/// The smallest of `limit(ω, c)` over the box of `b`: safe for every mode, and for
/// more than one degree of freedom conservative where the modes differ in damping (the
/// highest frequency is taken with the lowest damping rate, which bounds explicit
/// Euler's `c/ω²` far below that of any real mode of, say, a quarter car), with the mode
/// where it is smallest. `None` if `limit` has none anywhere.
///
/// A method's limit depends on `(h ω, h c)` alone, so `limit(s ω, s c) = limit(ω, c)/s`:
/// along a ray from the origin of the `(ω, c)` plane the limit falls, and the smallest
/// over the box lies on its far edges, `ω = ω_max` and `c = c_max`, where every ray
/// through the box leaves it. These are sampled: 65 damping rates on the first and 33
/// frequencies on the second, their ends included.
pub(crate) fn smallest_limit<T: Real>(
    b: &ModeBound<T>,
    limit: impl Fn(T, T) -> Option<T>,
) -> Option<(T, T, T)> {
    smallest_limit_on(b, limit, (33, 65))
}

/// [`smallest_limit`] on `grid_w` frequencies along `c = c_max` and `grid_c` damping
/// rates along `ω = ω_max` (each at least 2).
pub(crate) fn smallest_limit_on<T: Real>(
    b: &ModeBound<T>,
    limit: impl Fn(T, T) -> Option<T>,
    (grid_w, grid_c): (usize, usize),
) -> Option<(T, T, T)> {
    let lerp = |lo: T, hi: T, i: usize, n: usize| {
        if i + 1 == n {
            hi
        } else {
            lo + (hi - lo) * T::lit(i as f64 / (n - 1) as f64)
        }
    };
    // One point where an edge is one (a single degree of freedom is a point).
    let nw = if b.min_omega == b.omega { 1 } else { grid_w };
    let nc = if b.min_damping_rate == b.max_damping_rate {
        1
    } else {
        grid_c
    };
    let (top, right) = (
        (0..nc).map(|j| (b.omega, lerp(b.min_damping_rate, b.max_damping_rate, j, nc))),
        // (Without the corner `(ω_max, c_max)`, the top edge's last point.)
        (0..nw - 1).map(|i| (lerp(b.min_omega, b.omega, i, nw), b.max_damping_rate)),
    );
    let mut best: Option<(T, T, T)> = None;
    for (w, c) in top.chain(right) {
        // (On a tie, the higher mode: the one a user would look for.)
        if let Some(h) = limit(w, c)
            && best.is_none_or(|(bh, bw, _)| h < bh || h == bh && w >= bw)
        {
            best = Some((h, w, c));
        }
    }
    best
}

/// The ratio of the fastest to the slowest decay or oscillation rate `|λ|` the box of
/// `b` allows (∞ if the slowest can be 0): a problem can be stiff only where it is large.
pub(crate) fn rate_spread<T: Real>(b: &ModeBound<T>) -> T {
    let (w, c) = (b.min_omega, b.max_damping_rate);
    let fastest = b.omega.max(c);
    let slowest = if c * c > T::lit(4.0) * w * w {
        // The slow root of λ² + c λ + w² = 0, without cancellation.
        T::lit(2.0) * w * w / (c + (c * c - T::lit(4.0) * w * w).sqrt())
    } else {
        w
    };
    if slowest > T::zero() {
        fastest / slowest
    } else {
        T::lit(f64::INFINITY)
    }
}

/// Refuses `h` if it is past `method`'s stability limit on some mode of `dynamics`
/// (when the method has a limit and the dynamics know their modes).
pub(crate) fn check<T: Real, D: Dynamics<T>, I: Integrator<T, D>>(
    method: &I,
    dynamics: &D,
    h: T,
) -> Result<()> {
    // Unconditionally stable methods (and nonlinear dynamics) need no estimate.
    if method.stable_step(T::one(), T::one()).is_none()
        && method.stable_step(T::one(), T::zero()).is_none()
    {
        return Ok(());
    }
    let Some(b) = dynamics.mode_bound() else {
        return Ok(());
    };
    if let Some((limit, omega, c)) = smallest_limit(&b, |w, c| method.stable_step(w, c))
        && h > limit
    {
        return Err(VibrationError::UnstableStep {
            method: method.info().name,
            h: h.to_f64(),
            limit: limit.to_f64(),
            omega: omega.to_f64(),
            damping_rate: c.to_f64(),
        });
    }
    Ok(())
}

/// The largest stable step of an explicit Runge–Kutta method with stability
/// polynomial `R(z) = Σ coefficients[k] zᵏ` on the mode `x'' + c x' + ω² x = 0`,
/// whose first-order eigenvalues are `λ = (−c ± √(c² − 4ω²))/2`: the smallest
/// `h` at which `|R(h λ)|` passes 1 for either. `None` for a mode at rest (`ω = c = 0`).
pub(crate) fn runge_kutta_step<T: Real>(coefficients: &[f64], omega: T, c: T) -> Option<T> {
    let (w, c) = (omega.to_f64(), c.to_f64());
    let disc = c * c - 4.0 * w * w;
    // The two eigenvalues are conjugate (`|R(z̄)| = |R(z)|`: one ray serves both) or
    // real and negative (one ray, −1, and the larger modulus).
    let (u, r) = if disc < 0.0 {
        let l = Complex::new(-0.5 * c, 0.5 * (-disc).sqrt());
        let r = l.norm();
        (l / r, r)
    } else {
        (Complex::new(-1.0, 0.0), 0.5 * (c + disc.sqrt()))
    };
    let limit = if r > 0.0 {
        ray_radius(coefficients, u) / r
    } else {
        f64::INFINITY
    };
    limit.is_finite().then(|| T::lit(limit))
}

/// The most stages [`explicit_polynomial`] takes.
const MAX_STAGES: usize = 16;

/// The stability polynomial `R(z) = 1 + Σₖ (bᵀ A^{k−1} 1) zᵏ` of an explicit
/// Runge–Kutta method of `stages` stages (at most 16), coupling coefficients `a(i, j)`
/// (`j < i`) and weights `b(j)`: its coefficients, constant term first, in a fixed
/// array (no allocation: a run's stability count may need it mid-run).
pub(crate) fn explicit_polynomial(
    stages: usize,
    a: impl Fn(usize, usize) -> f64,
    b: impl Fn(usize) -> f64,
) -> Polynomial {
    assert!(stages <= MAX_STAGES, "{stages} stages");
    let mut out = Polynomial {
        c: [0.0; MAX_STAGES + 1],
        len: stages + 1,
    };
    out.c[0] = 1.0;
    let mut v = [1.0; MAX_STAGES];
    for k in 1..=stages {
        out.c[k] = (0..stages).map(|j| b(j) * v[j]).sum();
        let mut next = [0.0; MAX_STAGES];
        for (i, n) in next.iter_mut().enumerate().take(stages) {
            *n = (0..i).map(|j| a(i, j) * v[j]).sum();
        }
        v = next;
    }
    out
}

/// The coefficients of a stability polynomial, constant term first.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Polynomial {
    c: [f64; MAX_STAGES + 1],
    len: usize,
}

impl core::ops::Deref for Polynomial {
    type Target = [f64];
    fn deref(&self) -> &[f64] {
        &self.c[..self.len]
    }
}

/// The distance from 0 along the unit direction `u` to the first point where
/// `|R(z)| > 1`: scanned in steps of 1/64 (up to 16 + 1/64; ∞ if none), then bisected to
/// adjacent floats.
fn ray_radius(coefficients: &[f64], u: Complex<f64>) -> f64 {
    const STEP: f64 = 1.0 / 64.0;
    const LAST: usize = 1025;
    // `R(0) = 1` does not grow; the scan's points are `k/64`, four at a time.
    let mut k = 0;
    let (mut lo, mut hi) = 'scan: loop {
        let r = [1, 2, 3, 4].map(|i| (k + i) as f64 * STEP);
        let g = norms(coefficients, r.map(|r| u * r));
        for i in 0..4 {
            if g[i] > 1.0 {
                break 'scan ((k + i) as f64 * STEP, r[i]);
            }
            if k + i + 1 >= LAST {
                return f64::INFINITY;
            }
        }
        k += 4;
    };
    // Three points a time while they split the bracket, then halves.
    loop {
        let d = hi - lo;
        let m = [lo + d * 0.25, lo + d * 0.5, lo + d * 0.75];
        if !(lo < m[0] && m[0] < m[1] && m[1] < m[2] && m[2] < hi) {
            break;
        }
        let g = norms(coefficients, m.map(|r| u * r));
        (lo, hi) = match g.iter().position(|&g| g > 1.0) {
            Some(0) => (lo, m[0]),
            Some(i) => (m[i - 1], m[i]),
            None => (m[2], hi),
        };
    }
    loop {
        let mid = lo + (hi - lo) * 0.5;
        if mid <= lo || mid >= hi {
            return lo;
        }
        if norms(coefficients, [u * mid])[0] > 1.0 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
}

/// `|R(z)|²` at `N` points, `R(z) = Σ coefficients[k] zᵏ` by Horner's rule (`N`
/// independent chains, evaluated together).
#[inline(always)]
fn norms<const N: usize>(coefficients: &[f64], z: [Complex<f64>; N]) -> [f64; N] {
    let mut p = [Complex::new(0.0, 0.0); N];
    for &a in coefficients.iter().rev() {
        for (p, z) in p.iter_mut().zip(&z) {
            *p = *p * z + a;
        }
    }
    p.map(|p| p.norm_sqr())
}

/// `xᵀ y`.
fn dot<T: Real, C: Coordinates<T>>(x: &C, y: &C) -> T {
    x.as_slice()
        .iter()
        .zip(y.as_slice())
        .fold(T::zero(), |s, (&a, &b)| s + a * b)
}

/// `y += s x`.
fn axpy<T: Real, C: Coordinates<T>>(y: &mut C, s: T, x: &C) {
    super::axpy(y.as_mut_slice(), s, x.as_slice());
}

/// The smallest and largest eigenvalues of `A φ = μ M φ` (`A` = K or C, applied by
/// `apply`), by Lanczos in the M-inner product with full reorthogonalisation.
///
/// For `n ≤ MAX_STEPS` the iteration runs until the Krylov space is invariant (the
/// whole space, for a start with a component along every eigenvector), so both are the
/// eigenvalues to rounding: the lower is returned less `64 ε μ_max`, the upper plus as
/// much (for more than one degree of freedom). Beyond, it runs until the largest Ritz value's residual bound is within 1e-4
/// of it (or `MAX_STEPS`), and returns 0 and that Ritz value plus its residual bound
/// `|β_m s_m|`.
fn extremes<T: Real, S: SecondOrderSystem<T>>(
    s: &S,
    bound: Option<T>,
    apply: impl Fn(&S, &S::Coords, &mut S::Coords),
) -> Option<(T, T)> {
    let n = s.dof();
    if n > MAX_STEPS {
        return largest(s, bound, apply).map(|upper| (T::zero(), upper));
    }
    let max = n.min(MAX_STEPS);
    let mut q: Vec<S::Coords> = Vec::with_capacity(max);
    let mut mq: Vec<S::Coords> = Vec::with_capacity(max);
    let mut next = start(s);
    let (mut w, mut aw) = (s.zero_coords(), s.zero_coords());
    let (mut alpha, mut beta): (Vec<T>, Vec<T>) = (Vec::new(), Vec::new());
    // The M-norm of the direction after the last basis vector (0: an invariant space).
    let residual = loop {
        // Orthogonalised twice against the basis (full reorthogonalisation), then
        // normalised in M.
        for _ in 0..2 {
            for (qi, mqi) in q.iter().zip(&mq) {
                let c = dot(mqi, &next);
                axpy(&mut next, -c, qi);
            }
        }
        s.mul_mass(&next, &mut w);
        let norm = dot(&next, &w).sqrt();
        if !norm.finite() {
            return None;
        }
        if alpha.is_empty() {
            if norm == T::zero() {
                return None;
            }
        } else {
            let scale = alpha.iter().fold(T::zero(), |m, a| m.max(a.abs()));
            if norm <= T::lit(64.0) * T::epsilon() * scale || alpha.len() == n {
                break T::zero();
            }
            let test = n > MAX_STEPS && alpha.len() >= MIN_STEPS && alpha.len().is_multiple_of(8);
            if alpha.len() == max || test && converged(&alpha, &beta, norm) {
                break norm;
            }
            beta.push(norm);
        }
        let inv = T::one() / norm;
        next.as_mut_slice().iter_mut().for_each(|x| *x *= inv);
        w.as_mut_slice().iter_mut().for_each(|x| *x *= inv);
        apply(s, &next, &mut aw);
        alpha.push(dot(&next, &aw));
        // The next direction is M⁻¹ A q (the reorthogonalisation removes α q, β q_prev
        // and the rest).
        let mut d = s.zero_coords();
        s.solve_mass(&aw, &mut d);
        q.push(core::mem::replace(&mut next, d));
        mq.push(w.clone());
    };
    let (theta, _, upper) = ritz(&alpha, &beta, residual);
    // (One degree of freedom: the Rayleigh quotient is the eigenvalue, to rounding.)
    let margin = if n == 1 {
        T::zero()
    } else {
        T::lit(64.0) * T::epsilon() * theta.abs()
    };
    let lower = if residual == T::zero() {
        smallest(&alpha, &beta) - margin
    } else {
        T::zero()
    };
    let upper = upper + margin;
    (upper.finite() && lower.finite()).then_some((lower.max(T::zero()), upper))
}

/// Gershgorin's upper bound on the eigenvalues of `A φ = μ M φ` for a diagonal `M`
/// (those of `M^{−½} A M^{−½}`): `maxᵢ Σⱼ |aᵢⱼ| / √(mᵢ mⱼ)`, O(nnz). `None` for another
/// `M` or a bound that is not finite.
fn gershgorin_bound<T: Real, S: SecondOrderSystem<T>>(s: &S, a: &SymmetricMatrix<T>) -> Option<T> {
    let m = s.mass_storage().ok()?;
    if m.storage() != Storage::Diagonal {
        return None;
    }
    let root: Vec<T> = (0..m.dim()).map(|i| m.get(i, i).sqrt()).collect();
    let mut row = vec![T::zero(); root.len()];
    a.for_each_lower(|i, j, v| {
        let x = v.abs() / root[i] / root[j];
        row[i] += x;
        if i != j {
            row[j] += x;
        }
    });
    let g = row.iter().fold(T::zero(), |g, &r| g.max(r));
    g.finite().then_some(g)
}

/// A start with every sign pattern present: a fixed pseudo-random vector.
fn start<T: Real, S: SecondOrderSystem<T>>(s: &S) -> S::Coords {
    let mut next = s.zero_coords();
    let mut seed: u64 = 0x9E37_79B9_7F4A_7C15;
    for x in next.as_mut_slice() {
        seed = seed
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        *x = T::lit((seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5);
    }
    next
}

/// The estimate of the largest eigenvalue of `A φ = μ M φ` for more than `MAX_STEPS`
/// degrees of freedom: the largest Ritz value of Lanczos in the M-inner product plus its
/// residual bound `|β_m s_m|`, once that is within 1e-4 of it (or after
/// `LARGE_MAX_STEPS`), plus `64 ε` of it; or the upper bound `bound` (Gershgorin's, for
/// a diagonal `M`) as soon as a Ritz value, which is below the largest eigenvalue, is
/// within 1e-4 of it.
///
/// The three-term recurrence (each direction orthogonalised against the last two only)
/// keeps six vectors and costs one product with `A` and `M` and one solve with `M` a
/// step: O(nnz) a step, O(n) memory. The loss of orthogonality it allows only repeats
/// converged Ritz values; it never moves the largest beyond the spectrum.
fn largest<T: Real, S: SecondOrderSystem<T>>(
    s: &S,
    bound: Option<T>,
    apply: impl Fn(&S, &S::Coords, &mut S::Coords),
) -> Option<T> {
    let mut q = start(s);
    let mut mq = s.zero_coords();
    s.mul_mass(&q, &mut mq);
    let norm = dot(&q, &mq).sqrt();
    if !(norm.finite() && norm > T::zero()) {
        return None;
    }
    let inv = T::one() / norm;
    q.as_mut_slice().iter_mut().for_each(|x| *x *= inv);
    mq.as_mut_slice().iter_mut().for_each(|x| *x *= inv);
    let (mut prev, mut aq, mut d) = (s.zero_coords(), s.zero_coords(), s.zero_coords());
    let (mut alpha, mut beta): (Vec<T>, Vec<T>) = (Vec::new(), Vec::new());
    let residual = loop {
        apply(s, &q, &mut aq);
        let a = dot(&q, &aq);
        alpha.push(a);
        s.solve_mass(&aq, &mut d);
        axpy(&mut d, -a, &q);
        if let Some(&b) = beta.last() {
            axpy(&mut d, -b, &prev);
        }
        // Once more against q, in M: the recurrence's own rounding.
        let c = dot(&mq, &d);
        axpy(&mut d, -c, &q);
        s.mul_mass(&d, &mut aq);
        let b = dot(&d, &aq).sqrt();
        if !b.finite() {
            return None;
        }
        let scale = alpha.iter().fold(T::zero(), |m, a| m.max(a.abs()));
        if b <= T::lit(64.0) * T::epsilon() * scale {
            break T::zero();
        }
        let m = alpha.len();
        if m >= MIN_STEPS && m.is_multiple_of(8) {
            let (theta, _, upper) = ritz(&alpha, &beta, b);
            let tol = T::lit(1e-4) * theta.abs();
            if let Some(g) = bound.filter(|&g| g - theta <= tol) {
                return Some(g);
            }
            if upper - theta <= tol {
                break b;
            }
        }
        if m == LARGE_MAX_STEPS {
            break b;
        }
        beta.push(b);
        let inv = T::one() / b;
        core::mem::swap(&mut prev, &mut q);
        core::mem::swap(&mut q, &mut d);
        q.as_mut_slice().iter_mut().for_each(|x| *x *= inv);
        core::mem::swap(&mut mq, &mut aq);
        mq.as_mut_slice().iter_mut().for_each(|x| *x *= inv);
    };
    let (theta, _, upper) = ritz(&alpha, &beta, residual);
    let upper = upper + T::lit(64.0) * T::epsilon() * theta.abs();
    let upper = bound.map_or(upper, |g| upper.min(g));
    upper.finite().then_some(upper)
}

/// The smallest eigenvalue of the symmetric tridiagonal matrix (diagonal `alpha`,
/// off-diagonal `beta`), by Sturm bisection to adjacent floats.
fn smallest<T: Real>(alpha: &[T], beta: &[T]) -> T {
    let (lo, hi) = gershgorin(alpha, beta);
    bisect(alpha, beta, lo, hi, |count| count >= 1)
}

/// Lanczos steps: at most (the Krylov space is the whole space for `n ≤ 200`), and at
/// least before the convergence test.
const MAX_STEPS: usize = 200;
const MIN_STEPS: usize = 16;
/// Lanczos steps at most for more than `MAX_STEPS` degrees of freedom.
const LARGE_MAX_STEPS: usize = 400;

/// The largest eigenvalue `θ` of the Lanczos matrix `T` (diagonal `alpha`,
/// off-diagonal `beta`), its unit eigenvector `s`, and the upper estimate
/// `θ + |β_m s_m|` for the residual norm `β_m` of the next direction. `θ` by Sturm
/// bisection to adjacent floats, `s` by inverse iteration with the shift just above
/// `θ` (where `σ I − T` is positive definite, so elimination without pivoting is
/// stable): `O(m)` work a bisection step.
fn ritz<T: Real>(alpha: &[T], beta: &[T], residual: T) -> (T, Vec<T>, T) {
    let m = alpha.len();
    let (lo, hi) = gershgorin(alpha, beta);
    let theta = bisect(alpha, beta, lo, hi, |count| count == m);
    // Inverse iteration on σ I − T, σ a little above θ.
    let sigma = theta + T::lit(8.0) * T::epsilon() * (theta.abs() + T::min_positive());
    let mut v = vec![T::one(); m];
    let (mut diag, mut rhs) = (vec![T::zero(); m], vec![T::zero(); m]);
    for _ in 0..3 {
        // Forward elimination of (σ I − T) y = v, then back substitution.
        for i in 0..m {
            let b = if i > 0 { -beta[i - 1] } else { T::zero() };
            let (dp, rp) = if i > 0 {
                (diag[i - 1], rhs[i - 1])
            } else {
                (T::one(), T::zero())
            };
            let l = if i > 0 { b / dp } else { T::zero() };
            diag[i] = sigma - alpha[i] - l * b;
            rhs[i] = v[i] - l * rp;
        }
        for i in (0..m).rev() {
            let next = if i + 1 < m {
                -beta[i] * v[i + 1]
            } else {
                T::zero()
            };
            v[i] = (rhs[i] - next) / diag[i];
        }
        let norm = v.iter().fold(T::zero(), |s, &x| s + x * x).sqrt();
        if !(norm.finite() && norm > T::zero()) {
            // σ I − T singular to working precision: v is then the eigenvector already.
            v.iter_mut().for_each(|x| *x = T::zero());
            v[m - 1] = T::one();
            break;
        }
        v.iter_mut().for_each(|x| *x /= norm);
    }
    let bound = theta + (residual * v[m - 1]).abs();
    (theta, v, bound)
}

/// An interval holding every eigenvalue of the symmetric tridiagonal matrix (Gershgorin).
fn gershgorin<T: Real>(alpha: &[T], beta: &[T]) -> (T, T) {
    let off = |i: usize| beta.get(i).map_or(T::zero(), |b| b.abs());
    let (mut lo, mut hi) = (T::lit(f64::INFINITY), T::lit(f64::NEG_INFINITY));
    for (i, &a) in alpha.iter().enumerate() {
        let r = off(i) + if i > 0 { off(i - 1) } else { T::zero() };
        lo = lo.min(a - r);
        hi = hi.max(a + r);
    }
    (lo, hi)
}

/// The point of `[lo, hi]` where `done(the number of eigenvalues below it)` turns true,
/// to adjacent floats (Sturm sequence of `T − x I`).
fn bisect<T: Real>(
    alpha: &[T],
    beta: &[T],
    mut lo: T,
    mut hi: T,
    done: impl Fn(usize) -> bool,
) -> T {
    let below = |x: T| {
        let mut count = 0;
        let mut d = T::one();
        for i in 0..alpha.len() {
            let b2 = if i > 0 {
                beta[i - 1] * beta[i - 1]
            } else {
                T::zero()
            };
            d = alpha[i] - x - if i > 0 { b2 / d } else { T::zero() };
            if d == T::zero() {
                d = -T::epsilon() * (x.abs() + T::min_positive());
            }
            if d < T::zero() {
                count += 1;
            }
        }
        count
    };
    loop {
        let mid = lo + (hi - lo) * T::lit(0.5);
        if mid <= lo || mid >= hi {
            return hi;
        }
        if done(below(mid)) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
}

/// Whether the largest Ritz value's residual bound, for the residual norm `norm` of
/// the next direction, is within 1e-4 of it (relative; 5e-5 on ω).
fn converged<T: Real>(alpha: &[T], beta: &[T], norm: T) -> bool {
    let (theta, _, bound) = ritz(alpha, beta, norm);
    bound - theta <= T::lit(1e-4) * theta.abs()
}

#[cfg(test)]
mod tests {
    use super::*;

    const RK4: [f64; 5] = [1.0, 1.0, 0.5, 1.0 / 6.0, 1.0 / 24.0];

    #[test]
    fn ritz_of_the_second_difference_matrix() {
        // tridiag(−1, 2, −1) of size m: λ_j = 2 − 2 cos(jπ/(m+1)), eigenvectors
        // √(2/(m+1)) sin(k j π/(m+1)).
        for m in [1usize, 2, 7, 40] {
            let (alpha, beta) = (vec![2.0_f64; m], vec![-1.0; m - 1]);
            let (theta, v, bound) = ritz(&alpha, &beta, 0.5);
            let a = core::f64::consts::PI * m as f64 / (m + 1) as f64;
            assert!(
                (theta - (2.0 - 2.0 * a.cos())).abs() < 4e-16 * 4.0,
                "{m}: {theta}"
            );
            let last = (2.0 / (m + 1) as f64).sqrt() * (a * m as f64).sin();
            assert!(
                (v[m - 1].abs() - last.abs()).abs() < 1e-13,
                "{m}: {} vs {last}",
                v[m - 1]
            );
            assert!((bound - theta - 0.5 * last.abs()).abs() < 1e-13);
        }
    }

    #[test]
    fn polynomial_of_rk4_from_its_tableau() {
        let a = [
            [0.0; 4],
            [0.5, 0.0, 0.0, 0.0],
            [0.0, 0.5, 0.0, 0.0],
            [0.0, 0.0, 1.0, 0.0],
        ];
        let b = [1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0];
        let p = explicit_polynomial(4, |i, j| a[i][j], |j| b[j]);
        for (x, y) in p.iter().zip(RK4) {
            assert!((x - y).abs() <= 2.0 * f64::EPSILON, "{p:?}");
        }
    }

    /// The far edges hold the smallest limit of the whole box: RK4's limit (whose
    /// radius varies with the direction of `hλ`, 2.62 to 2.96) over a 65 × 65 grid of
    /// each box is not below the edges' sampled minimum by more than the sampling
    /// between edge points (1e-3), and the limit is homogeneous of degree −1 (the
    /// premise, to rounding).
    #[test]
    fn the_smallest_limit_is_on_the_far_edges() {
        let limit = |w: f64, c: f64| runge_kutta_step(&RK4, w, c);
        for (w, c, s) in [(3.0, 0.4, 7.5), (10.0, 25.0, 0.01), (0.0, 2.0, 3.0)] {
            let (a, b) = (limit(w, c).unwrap(), limit(s * w, s * c).unwrap() * s);
            assert!((a - b).abs() <= 1e-14 * a, "{a} vs {b}");
        }
        for (w0, w1, c0, c1) in [
            (1.0, 10.0, 0.0, 3.0),
            (2.0, 70.0, 0.5, 120.0),
            (0.0, 5.0, 0.0, 40.0),
            (9.8, 10.0, 0.0, 3.2),
        ] {
            let b = ModeBound {
                omega: w1,
                min_omega: w0,
                max_damping_rate: c1,
                min_damping_rate: c0,
            };
            let (edges, w, c) = smallest_limit(&b, limit).unwrap();
            assert!(w == w1 || c == c1, "({w}, {c}) is not on a far edge");
            let mut inside = f64::INFINITY;
            for i in 0..65 {
                for j in 0..65 {
                    let (fi, fj) = (i as f64 / 64.0, j as f64 / 64.0);
                    if let Some(h) = limit(w0 + (w1 - w0) * fi, c0 + (c1 - c0) * fj) {
                        inside = inside.min(h);
                    }
                }
            }
            assert!(edges <= inside * (1.0 + 1e-3), "{edges} vs {inside}");
        }
    }

    #[test]
    fn runge_kutta_limits() {
        // RK4 on an undamped mode: ω h < 2√2, to the last digits.
        let h = runge_kutta_step(&RK4, 1.0_f64, 0.0).unwrap();
        assert!((h - 8f64.sqrt()).abs() < 1e-14, "{h}");
        // On the real axis (c ≫ ω): |h λ| < 2.785 29.
        let h = runge_kutta_step(&RK4, 0.0_f64, 1.0).unwrap();
        assert!((h - 2.785_293_563_405_282).abs() < 1e-12, "{h}");
        // Explicit Euler's polynomial: h < c/ω² for an underdamped mode (the closed form
        // its `stable_step` uses).
        let ee = [1.0, 1.0];
        let h = runge_kutta_step(&ee, 10.0_f64, 0.4).unwrap();
        assert!((h - 0.004).abs() < 1e-15, "{h}");
        assert_eq!(runge_kutta_step(&ee, 0.0_f64, 0.0), None);
    }
}
