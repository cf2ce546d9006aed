//! Explicit Runge–Kutta pairs as constant data ([`Tableau`]), and the one stepper that
//! runs every such pair as an [`EmbeddedPair`](super::EmbeddedPair): its workspace,
//! stages, error norm, acceptance, continuous extension and step-size controller.
//!
//! Every coefficient is an associated constant and every stage is its own
//! monomorphised call (`stage::<S>`), so after inlining each `aᵢⱼ`, `bⱼ` and `eⱼ` is a
//! compile-time constant: the loops over a row unroll and the zero entries drop out.

use super::embedded::{PairInfo, sealed};
use super::{Adaptive, Dynamics, State};
use crate::Real;
use crate::numerics::coarse;
use crate::system::Coordinates;
use core::fmt::Debug;

/// The most stages a tableau may have (the stage calls are unrolled up to it).
const MAX_STAGES: usize = 16;

/// A fixed-size array of buffers in a pair's workspace (`[X; N]`, `N` set by the
/// tableau).
pub trait Buffers<X>: AsRef<[X]> + AsMut<[X]> + Clone + Debug {
    /// `N` copies of `x`.
    fn filled(x: &X) -> Self;
}

impl<X: Clone + Debug, const N: usize> Buffers<X> for [X; N] {
    fn filled(x: &X) -> Self {
        core::array::from_fn(|_| x.clone())
    }
}

/// A second, lower-order embedded solution `y + h Σ b̂ⱼ kⱼ` combined with the main
/// estimate as in Hairer's DOP853: with `e = Σ eⱼ kⱼ` the main estimate and
/// `ê = Σ (bⱼ − b̂ⱼ) kⱼ`, both scaled by `scᵢ`, and `‖·‖²` sums of squares over the
/// `N = 2n` components, `err = |h| ‖e‖² / √(N (‖e‖² + weight · ‖ê‖²))`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LowOrderEstimate {
    /// The weights `b̂ⱼ` over the stages of a step.
    pub weights: &'static [f64],
    /// Its weight in the combined norm.
    pub weight: f64,
}

/// A step-size controller as constants: after an accepted step with error norm `err`,
/// the next step is `h · clamp(safety · err^{−alpha} · err_prev^{beta}, min_factor,
/// max_factor)` (`err_prev` the norm of the accepted step before, at least
/// `prev_floor`: Gustafsson's PI controller, or the plain one for `beta = 0`); after a
/// rejected one, `h · max(min_factor, safety · err^{−alpha})`. With
/// `hold_after_rejection`, the step after a rejection is no longer than the one that
/// was accepted.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Controller {
    /// The safety factor.
    pub safety: f64,
    /// The exponent of the error (`1/(q + 1)` for an estimate of order `q`, less
    /// `0.75 beta` with the PI term).
    pub alpha: f64,
    /// The exponent of the previous error (0: no PI term).
    pub beta: f64,
    /// The floor of the previous error.
    pub prev_floor: f64,
    /// The smallest factor a step changes by.
    pub min_factor: f64,
    /// The largest factor a step changes by.
    pub max_factor: f64,
    /// Whether a step accepted right after a rejection keeps the next step from
    /// growing.
    pub hold_after_rejection: bool,
    /// How the powers are computed.
    pub powers: Powers,
}

/// How a [`Controller`] computes `err^{−alpha} · err_prev^{beta}`: as
/// `2^(beta log₂ err_prev − alpha log₂ err)` with libm's or the coarse (to 0.3 %)
/// logarithm and exponential.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Powers {
    /// `f64::log2` and `f64::exp2`.
    Libm,
    /// `numerics::coarse::{log2, exp2}`.
    Coarse,
}

impl Powers {
    #[inline(always)]
    fn log2(self, x: f64) -> f64 {
        match self {
            Powers::Libm => x.log2(),
            Powers::Coarse => coarse::log2(x),
        }
    }

    #[inline(always)]
    fn exp2(self, y: f64) -> f64 {
        match self {
            Powers::Libm => y.exp2(),
            Powers::Coarse => coarse::exp2(y),
        }
    }
}

/// The error norm below which a controller's factor is at its maximum whatever the
/// constants of the crate's pairs (checked in the tests): the norm is floored there, so
/// that its logarithm stays in the range of the coarse `exp2`.
const ERR_FLOOR: f64 = 1e-10;

/// An explicit Runge–Kutta pair with a continuous extension, as constant data: the
/// Butcher tableau (`c`, `A`, the solution's weights `b` as the row of `A` of the
/// stage at the end of the step, FSAL), the error weights, the dense-output
/// coefficients in Hairer's nested form and the step-size controller. A type that
/// implements it becomes an [`EmbeddedPair`](super::EmbeddedPair) by
/// `embedded_pair!(Type)`, whose methods are the one stepper of this module.
///
/// Stage `i` is `kᵢ = f(t + cᵢ h, y + h Σ_{j<i} aᵢⱼ kⱼ)` on `y = (x, v)`,
/// `f = (v, a(t, x, v))`; stage 0 is the derivative at the start of the step (the
/// FSAL stage of the step before). The stages `0 … STEP_STAGES − 1` are those of an
/// attempt; stage [`LAST`](Self::LAST) has `c = 1` and the weights `b` as its row: its
/// state is the solution and its derivative the next step's stage 0. The stages after
/// it (to `C.len()`) are made only for dense output.
pub trait Tableau: sealed::Sealed + Copy + Default + Debug + PartialEq + 'static {
    /// Hairer's name of the code.
    const NAME: &'static str;
    /// Order of the propagated solution.
    const ORDER: u32;
    /// Orders of the embedded solutions of the error estimate.
    const EMBEDDED_ORDERS: &'static [u32];
    /// Order of the continuous extension.
    const DENSE_ORDER: u32;
    /// The nodes `cᵢ` of every stage.
    const C: &'static [f64];
    /// The rows `aᵢⱼ`, `j < i` (row `i` has `i` entries).
    const A: &'static [&'static [f64]];
    /// The stages of an attempt (stage 0 included).
    const STEP_STAGES: usize;
    /// The stage at the end of the step (`c = 1`, row `b`): the last stage of an
    /// attempt (`STEP_STAGES − 1`, the error estimate uses its derivative) or the one
    /// after (`STEP_STAGES`, evaluated when the step is accepted).
    const LAST: usize;
    /// The weights `eⱼ` of the main error estimate `h Σ eⱼ kⱼ` (stages of an attempt).
    const ERROR: &'static [f64];
    /// A second, lower-order estimate combined with the main one, if any.
    const LOW_ORDER: Option<LowOrderEstimate>;
    /// The rows `dᵣ` (over all stages) of the dense output's coefficients after the
    /// four of the cubic Hermite part: `y(t + θh) = r₀ + θ(r₁ + θ₁(r₂ + θ(r₃ + θ₁(r₄ +
    /// θ(r₅ + …)))))`, `θ₁ = 1 − θ`, with `r₀ = y₀`, `r₁ = y₁ − y₀`, `r₂ = h k₀ − r₁`,
    /// `r₃ = r₁ − h k_LAST − r₂` and `r₄₊ᵣ = h Σ dᵣⱼ kⱼ`.
    const DENSE: &'static [&'static [f64]];
    /// The step-size controller.
    const CONTROLLER: Controller;
    /// `[X; C.len()]`: the stages' buffers.
    type Stages<X: Clone + Debug>: Buffers<X>;
    /// `[X; DENSE.len() + 4]`: the dense output's coefficients.
    type Dense<X: Clone + Debug>: Buffers<X>;
}

/// The stages of a step (x and v parts) and the state a stage is evaluated at (also
/// the error estimates' scratch).
#[derive(Debug, Clone)]
pub struct StageBuffers<C: Clone + Debug, P: Tableau> {
    kx: P::Stages<C>,
    kv: P::Stages<C>,
    xs: C,
    vs: C,
}

/// The stages, the candidate end, the controller's memory and the dense output of a
/// run of the pair `P`.
#[derive(Debug, Clone)]
pub struct PairWorkspace<T, C: Clone + Debug, P: Tableau> {
    k: StageBuffers<C, P>,
    /// The candidate end; after [`accept`](super::EmbeddedPair::accept), the start of
    /// the step.
    xn: C,
    vn: C,
    /// The dense output's coefficients (x then v).
    rx: P::Dense<C>,
    rv: P::Dense<C>,
    dense_ready: bool,
    dense_evaluations: usize,
    t_old: T,
    h_old: T,
    /// `log₂ max(err_prev, prev_floor)`.
    lg_err_prev: f64,
    rejected: bool,
}

/// Implements [`EmbeddedPair`](super::EmbeddedPair) for the [`Tableau`] `$pair` by the
/// stepper of this module (one line in the pair's file).
macro_rules! embedded_pair {
    ($pair:ty) => {
        impl<T: $crate::Real> $crate::integrate::EmbeddedPair<T> for $pair {
            type Workspace<C: $crate::system::Coordinates<T>> =
                $crate::integrate::tableau::PairWorkspace<T, C, $pair>;

            fn info(&self) -> $crate::integrate::PairInfo {
                $crate::integrate::tableau::info::<$pair>()
            }

            fn stable_step(&self, omega: T, damping_rate: T) -> Option<T> {
                $crate::integrate::tableau::stable_step::<T, $pair>(omega, damping_rate)
            }

            fn workspace<D: $crate::integrate::Dynamics<T>>(
                &self,
                method: &$crate::integrate::Adaptive<T, $pair>,
                dynamics: &D,
            ) -> $crate::Result<Self::Workspace<D::Coords>> {
                $crate::integrate::tableau::workspace(method, dynamics)
            }

            fn attempt<D: $crate::integrate::Dynamics<T>>(
                &self,
                method: &$crate::integrate::Adaptive<T, $pair>,
                dynamics: &mut D,
                ws: &mut Self::Workspace<D::Coords>,
                s: &$crate::integrate::State<T, D::Coords>,
                h: T,
                t_end: T,
            ) -> T {
                $crate::integrate::tableau::attempt(method, dynamics, ws, s, h, t_end)
            }

            fn accept<D: $crate::integrate::Dynamics<T>>(
                &self,
                dynamics: &mut D,
                ws: &mut Self::Workspace<D::Coords>,
                s: &mut $crate::integrate::State<T, D::Coords>,
                h: T,
                t_end: T,
            ) {
                $crate::integrate::tableau::accept(dynamics, ws, s, h, t_end)
            }

            fn next_step<C: $crate::system::Coordinates<T>>(
                &self,
                ws: &mut Self::Workspace<C>,
                h: T,
                err: T,
                accepted: bool,
            ) -> T {
                $crate::integrate::tableau::next_step(ws, h, err, accepted)
            }

            fn dense<D: $crate::integrate::Dynamics<T>>(
                &self,
                dynamics: &mut D,
                ws: &mut Self::Workspace<D::Coords>,
                end: &$crate::integrate::State<T, D::Coords>,
                t: T,
                x: &mut D::Coords,
                v: &mut D::Coords,
            ) {
                $crate::integrate::tableau::dense(dynamics, ws, end, t, x, v)
            }

            fn dense_evaluations_made<C: $crate::system::Coordinates<T>>(
                &self,
                ws: &Self::Workspace<C>,
            ) -> usize {
                $crate::integrate::tableau::dense_evaluations_made(ws)
            }
        }
    };
}
pub(super) use embedded_pair;

// The one stepper: what the `EmbeddedPair` methods of every tableau call.
/// [`EmbeddedPair::info`](super::EmbeddedPair::info): from the tableau's counts.
pub(super) fn info<P: Tableau>() -> PairInfo {
    let per_rejection = (P::STEP_STAGES - 1) as u32;
    PairInfo {
        name: P::NAME,
        order: P::ORDER,
        embedded_orders: P::EMBEDDED_ORDERS,
        dense_order: P::DENSE_ORDER,
        evaluations_per_step: per_rejection + u32::from(P::LAST == P::STEP_STAGES),
        evaluations_per_rejection: per_rejection,
        dense_evaluations: (P::C.len() - P::LAST - 1) as u32,
    }
}

/// [`EmbeddedPair::stable_step`](super::EmbeddedPair::stable_step): from the stability
/// polynomial of the stages of a step, the row of the stage at its end as the weights.
pub(super) fn stable_step<T: Real, P: Tableau>(omega: T, damping_rate: T) -> Option<T> {
    let p = super::stability::explicit_polynomial(P::LAST, |i, j| P::A[i][j], |j| P::A[P::LAST][j]);
    super::stability::runge_kutta_step(&p, omega, damping_rate)
}

/// [`EmbeddedPair::workspace`](super::EmbeddedPair::workspace).
pub(super) fn workspace<T: Real, D: Dynamics<T>, P: Tableau>(
    method: &Adaptive<T, P>,
    d: &D,
) -> crate::Result<PairWorkspace<T, D::Coords, P>> {
    method.scale().check(d.dof())?;
    let z = d.zero_coords();
    Ok(PairWorkspace {
        k: StageBuffers {
            kx: Buffers::filled(&z),
            kv: Buffers::filled(&z),
            xs: z.clone(),
            vs: z.clone(),
        },
        xn: z.clone(),
        vn: z.clone(),
        rx: Buffers::filled(&z),
        rv: Buffers::filled(&z),
        dense_ready: false,
        dense_evaluations: 0,
        t_old: T::zero(),
        h_old: T::zero(),
        lg_err_prev: P::CONTROLLER.prev_floor.log2(),
        rejected: false,
    })
}

/// [`EmbeddedPair::attempt`](super::EmbeddedPair::attempt): the stages of a step, its
/// solution and its error norm.
pub(super) fn attempt<T: Real, D: Dynamics<T>, P: Tableau>(
    method: &Adaptive<T, P>,
    d: &mut D,
    ws: &mut PairWorkspace<T, D::Coords, P>,
    s: &State<T, D::Coords>,
    h: T,
    t_end: T,
) -> T {
    const {
        assert!(P::LAST == P::STEP_STAGES || P::LAST + 1 == P::STEP_STAGES);
        assert!(P::LOW_ORDER.is_none() || P::LAST == P::STEP_STAGES);
    };
    let n = s.x.as_slice().len();
    let k = &mut ws.k;
    k.kx.as_mut()[0]
        .as_mut_slice()
        .copy_from_slice(s.v.as_slice());
    k.kv.as_mut()[0]
        .as_mut_slice()
        .copy_from_slice(s.a.as_slice());
    let (x, v) = (s.x.as_slice(), s.v.as_slice());
    stages::<T, D, P>(1, P::STEP_STAGES, d, k, x, v, s.t, h, t_end);
    let scale = method.scale();
    // The sums of the squared scaled estimates: the main one and the low-order one.
    let (mut s5, mut s3) = (T::zero(), T::zero());
    if P::LAST < P::STEP_STAGES {
        // The solution is the state of the last stage.
        core::mem::swap(&mut ws.xn, &mut k.xs);
        core::mem::swap(&mut ws.vn, &mut k.vs);
        let (kx, kv) = (k.kx.as_ref(), k.kv.as_ref());
        scale.for_each(0, x, ws.xn.as_slice(), |i, w| {
            let r = combine(P::ERROR, kx, i) * w;
            s5 += r * r;
        });
        scale.for_each(n, v, ws.vn.as_slice(), |i, w| {
            let r = combine(P::ERROR, kv, i) * w;
            s5 += r * r;
        });
    } else {
        // The solution `y + h Σ bⱼ kⱼ` and the estimates, one half of the state at a
        // time (the estimates in the stage scratch), weighted and summed.
        for half in 0..2 {
            let (kk, y, yn) = if half == 0 {
                (k.kx.as_ref(), x, ws.xn.as_mut_slice())
            } else {
                (k.kv.as_ref(), v, ws.vn.as_mut_slice())
            };
            let (e5, e3) = (k.xs.as_mut_slice(), k.vs.as_mut_slice());
            for i in 0..n {
                let sb = combine(P::A[P::LAST], kk, i);
                yn[i] = y[i] + h * sb;
                e5[i] = combine(P::ERROR, kk, i);
                if let Some(low) = P::LOW_ORDER {
                    e3[i] = minus_each(sb, low.weights, kk, i);
                }
            }
            scale.for_each(half * n, y, yn, |i, w| {
                let a = e5[i] * w;
                s5 += a * a;
                if P::LOW_ORDER.is_some() {
                    let b = e3[i] * w;
                    s3 += b * b;
                }
            });
        }
    }
    let err = match P::LOW_ORDER {
        None => (s5 * (h * h * T::lit(1.0 / (2 * n) as f64))).sqrt(),
        Some(low) => {
            let mut deno = s5 + T::lit(low.weight) * s3;
            if deno.partial_cmp(&T::zero()) != Some(core::cmp::Ordering::Greater) {
                deno = T::one();
            }
            h.abs() * s5 / (T::lit((2 * n) as f64) * deno).sqrt()
        }
    };
    if err.finite() {
        err
    } else {
        T::lit(f64::INFINITY)
    }
}

/// [`EmbeddedPair::accept`](super::EmbeddedPair::accept).
pub(super) fn accept<T: Real, D: Dynamics<T>, P: Tableau>(
    d: &mut D,
    ws: &mut PairWorkspace<T, D::Coords, P>,
    s: &mut State<T, D::Coords>,
    h: T,
    t_end: T,
) {
    let k = &mut ws.k;
    if P::LAST == P::STEP_STAGES {
        // The stage at the end, the first of the next step.
        d.acceleration(t_end, &ws.xn, &ws.vn, &mut k.kv.as_mut()[P::LAST]);
        k.kx.as_mut()[P::LAST]
            .as_mut_slice()
            .copy_from_slice(ws.vn.as_slice());
    }
    // The end becomes the state, the start stays in xn, vn for the dense output.
    core::mem::swap(&mut s.x, &mut ws.xn);
    core::mem::swap(&mut s.v, &mut ws.vn);
    s.a.as_mut_slice()
        .copy_from_slice(k.kv.as_ref()[P::LAST].as_slice());
    ws.t_old = s.t;
    ws.h_old = h;
    ws.dense_ready = false;
}

/// [`EmbeddedPair::next_step`](super::EmbeddedPair::next_step): the tableau's
/// [`Controller`].
pub(super) fn next_step<T: Real, C: Coordinates<T>, P: Tableau>(
    ws: &mut PairWorkspace<T, C, P>,
    h: T,
    err: T,
    accepted: bool,
) -> T {
    // The new step is on the critical path of the whole run (every stage of the
    // next step waits for it): the factor is formed without a division.
    let c = P::CONTROLLER;
    let lg_e = c.powers.log2(err.to_f64().max(ERR_FLOOR));
    let factor = if accepted {
        let g = c.safety * c.powers.exp2(c.beta * ws.lg_err_prev - c.alpha * lg_e);
        if c.beta != 0.0 {
            ws.lg_err_prev = lg_e.max(c.prev_floor.log2());
        }
        let mut g = g.clamp(c.min_factor, c.max_factor);
        if c.hold_after_rejection && ws.rejected {
            g = g.min(1.0);
        }
        ws.rejected = false;
        g
    } else {
        ws.rejected = true;
        (c.safety * c.powers.exp2(-c.alpha * lg_e)).max(c.min_factor)
    };
    h * T::lit(factor)
}

/// [`EmbeddedPair::dense`](super::EmbeddedPair::dense): the dense stages and
/// coefficients on first use after an accepted step, then the nested form at `t`.
pub(super) fn dense<T: Real, D: Dynamics<T>, P: Tableau>(
    d: &mut D,
    ws: &mut PairWorkspace<T, D::Coords, P>,
    end: &State<T, D::Coords>,
    t: T,
    x: &mut D::Coords,
    v: &mut D::Coords,
) {
    if !ws.dense_ready {
        let (t0, h) = (ws.t_old, ws.h_old);
        let (x0, v0) = (ws.xn.as_slice(), ws.vn.as_slice());
        let extra = P::C.len() - P::LAST - 1;
        if extra > 0 {
            stages::<T, D, P>(P::LAST + 1, P::C.len(), d, &mut ws.k, x0, v0, t0, h, t0 + h);
            ws.dense_evaluations += extra;
        }
        fill::<T, D::Coords, P>(ws.k.kx.as_ref(), ws.rx.as_mut(), x0, end.x.as_slice(), h);
        fill::<T, D::Coords, P>(ws.k.kv.as_ref(), ws.rv.as_mut(), v0, end.v.as_slice(), h);
        ws.dense_ready = true;
    }
    let th = (t - ws.t_old) / ws.h_old;
    let th1 = T::one() - th;
    let (rx, rv) = (ws.rx.as_ref(), ws.rv.as_ref());
    for i in 0..x.as_slice().len() {
        x.as_mut_slice()[i] = nested(rx, i, th, th1);
        v.as_mut_slice()[i] = nested(rv, i, th, th1);
    }
}

/// [`EmbeddedPair::dense_evaluations_made`](super::EmbeddedPair::dense_evaluations_made).
pub(super) fn dense_evaluations_made<T: Real, C: Coordinates<T>, P: Tableau>(
    ws: &PairWorkspace<T, C, P>,
) -> usize {
    ws.dense_evaluations
}

/// The stages `lo … hi − 1` of a step from `(x, v)` at `t`, one monomorphised call
/// each (dead calls past `hi` fold away).
#[allow(clippy::too_many_arguments)]
#[cfg_attr(not(debug_assertions), inline(always))]
fn stages<T: Real, D: Dynamics<T>, P: Tableau>(
    lo: usize,
    hi: usize,
    d: &mut D,
    k: &mut StageBuffers<D::Coords, P>,
    x: &[T],
    v: &[T],
    t: T,
    h: T,
    t_end: T,
) {
    const { assert!(P::C.len() <= MAX_STAGES) };
    macro_rules! each {
        ($($s:literal)*) => {
            $(
                if lo <= $s && $s < hi {
                    stage::<T, D, P, $s>(d, k, x, v, t, h, t_end);
                }
            )*
        };
    }
    each!(1 2 3 4 5 6 7 8 9 10 11 12 13 14 15);
}

/// Stage `S` of a step from `(x, v)` at `t`: `y_S = y + h Σ_{j<S} a_{Sj} k_j`,
/// `k_S = (v_S, a(t + c_S h, y_S))`, a stage with `c = 1` at `t_end` (`t + h`, or just
/// below a discontinuity the step lands on).
#[cfg_attr(not(debug_assertions), inline(always))]
fn stage<T: Real, D: Dynamics<T>, P: Tableau, const S: usize>(
    d: &mut D,
    k: &mut StageBuffers<D::Coords, P>,
    x: &[T],
    v: &[T],
    t: T,
    h: T,
    t_end: T,
) {
    let row = P::A[S];
    {
        let (kx, kv) = (k.kx.as_ref(), k.kv.as_ref());
        let (xs, vs) = (k.xs.as_mut_slice(), k.vs.as_mut_slice());
        for i in 0..x.len() {
            xs[i] = x[i] + h * combine(row, kx, i);
            vs[i] = v[i] + h * combine(row, kv, i);
        }
    }
    k.kx.as_mut()[S]
        .as_mut_slice()
        .copy_from_slice(k.vs.as_slice());
    let ts = if P::C[S] == 1.0 {
        t_end
    } else {
        t + T::lit(P::C[S]) * h
    };
    d.acceleration(ts, &k.xs, &k.vs, &mut k.kv.as_mut()[S]);
}

/// The dense output's coefficients (Hairer's `rcont`/`cont`) for one half of the state,
/// from the start `y0` and the end `y1` of a step of `h`.
fn fill<T: Real, C: Coordinates<T>, P: Tableau>(k: &[C], r: &mut [C], y0: &[T], y1: &[T], h: T) {
    for i in 0..y0.len() {
        let ydiff = y1[i] - y0[i];
        let bspl = h * k[0].as_slice()[i] - ydiff;
        r[0].as_mut_slice()[i] = y0[i];
        r[1].as_mut_slice()[i] = ydiff;
        r[2].as_mut_slice()[i] = bspl;
        r[3].as_mut_slice()[i] = ydiff - h * k[P::LAST].as_slice()[i] - bspl;
        for (row, dd) in P::DENSE.iter().enumerate() {
            r[4 + row].as_mut_slice()[i] = h * combine(dd, k, i);
        }
    }
}

/// `r₀ + θ(r₁ + θ₁(r₂ + θ(r₃ + …)))` at component `i`: the factor before `rⱼ` is `θ`
/// for odd `j`, `θ₁` for even.
#[inline(always)]
fn nested<T: Real, C: Coordinates<T>>(r: &[C], i: usize, th: T, th1: T) -> T {
    let last = r.len() - 1;
    let mut acc = r[last].as_slice()[i];
    for j in (1..last).rev() {
        let f = if (j + 1) % 2 == 1 { th } else { th1 };
        acc = r[j].as_slice()[i] + f * acc;
    }
    r[0].as_slice()[i] + th * acc
}

/// `Σⱼ cⱼ kⱼ[i]` over the nonzero tableau entries `cⱼ` (constants: the loop unrolls and
/// the zeros drop out), summed from the first term on, not from 0: `0 + x` is not `x`
/// for `x = −0`, so the compiler keeps a zero start as one more addition on each stage's
/// critical path. 0 if every `cⱼ` is.
#[inline(always)]
pub(super) fn combine<T: Real, C: Coordinates<T>>(c: &[f64], k: &[C], i: usize) -> T {
    let mut sum = None;
    for (j, &cj) in c.iter().enumerate() {
        if cj != 0.0 {
            let term = T::lit(cj) * k[j].as_slice()[i];
            sum = Some(match sum {
                Some(s) => s + term,
                None => term,
            });
        }
    }
    sum.unwrap_or(T::zero())
}

/// `s − Σⱼ cⱼ kⱼ[i]`, one nonzero term after the other.
#[inline(always)]
fn minus_each<T: Real, C: Coordinates<T>>(s: T, c: &[f64], k: &[C], i: usize) -> T {
    let mut s = s;
    for (j, &cj) in c.iter().enumerate() {
        if cj != 0.0 {
            s -= T::lit(cj) * k[j].as_slice()[i];
        }
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::integrate::{Dop853, Dopri5};

    /// The rooted trees up to order `max`, each as its order, density `γ` and children
    /// (indices into the list, earlier trees), in order of increasing order: 1, 1, 2, 4,
    /// 9, 20, 48, 115, 286 of orders 1 … 9.
    fn trees(max: usize) -> Vec<(usize, f64, Vec<usize>)> {
        let mut out: Vec<(usize, f64, Vec<usize>)> = vec![(1, 1.0, vec![])];
        for order in 2..=max {
            // Multisets of earlier trees (non-increasing indices) of total order − 1.
            let known = out.len();
            let mut stack: Vec<(usize, usize, Vec<usize>)> = vec![(order - 1, known, vec![])];
            while let Some((left, below, kids)) = stack.pop() {
                if left == 0 {
                    let gamma = order as f64 * kids.iter().map(|&k| out[k].1).product::<f64>();
                    out.push((order, gamma, kids));
                    continue;
                }
                for (k, tree) in out.iter().enumerate().take(below) {
                    if tree.0 <= left {
                        let mut more = kids.clone();
                        more.push(k);
                        stack.push((left - tree.0, k + 1, more));
                    }
                }
            }
        }
        out
    }

    /// The internal elementary weights `Φᵢ(t)` of every tree over the stages of `P`, and
    /// the same with `|aᵢⱼ|` (for the rounding bound).
    fn weights<P: Tableau>(trees: &[(usize, f64, Vec<usize>)]) -> Vec<(Vec<f64>, Vec<f64>)> {
        let s = P::C.len();
        let mut phi: Vec<(Vec<f64>, Vec<f64>)> = Vec::new();
        for (_, _, kids) in trees {
            let (mut p, mut q) = (vec![1.0; s], vec![1.0; s]);
            for &k in kids {
                for i in 0..s {
                    let row = P::A[i];
                    p[i] *= (0..i).map(|j| row[j] * phi[k].0[j]).sum::<f64>();
                    q[i] *= (0..i).map(|j| row[j].abs() * phi[k].1[j]).sum::<f64>();
                }
            }
            phi.push((p, q));
        }
        phi
    }

    /// The largest `|Σ wᵢ Φᵢ(t) − want(t)| / bound(t)` over the trees of order ≤ `order`
    /// and the largest `|Σ wᵢ Φᵢ(t) − want(t)|` over those of order `order + 1`: the
    /// first ≤ 1 and the second far above the bound if `w` has order `order`. The bound
    /// is that of rounding in f64: `Φᵢ(t)` nests `|t| − 1` sums of at most `s` terms
    /// and the weights one more, so the computed sum is within `2 |t| s ε Σ |wᵢ| Φ̄ᵢ(t)`
    /// (`Φ̄` from `|aᵢⱼ|`) of the exact one for the stored coefficients, each within
    /// `ε/2` of the published value (30 digits for DOP853, exact fractions for DOPRI5).
    fn residuals(
        trees: &[(usize, f64, Vec<usize>)],
        phi: &[(Vec<f64>, Vec<f64>)],
        w: &[f64],
        want: impl Fn(usize, f64) -> f64,
        order: usize,
    ) -> (f64, f64) {
        let s = w.len();
        let (mut within, mut next) = (0.0_f64, 0.0_f64);
        for ((t_order, gamma, _), (p, q)) in trees.iter().zip(phi) {
            let sum: f64 = (0..s).map(|i| w[i] * p[i]).sum();
            let size: f64 = (0..s).map(|i| w[i].abs() * q[i]).sum();
            let r = (sum - want(*t_order, *gamma)).abs();
            if *t_order <= order {
                let bound = 2.0 * (*t_order * s) as f64 * f64::EPSILON * size.max(1.0);
                within = within.max(r / bound);
            } else if *t_order == order + 1 {
                next = next.max(r);
            }
        }
        (within, next)
    }

    /// `w` over all stages of `P` (zeros past its length).
    fn padded<P: Tableau>(w: &[f64]) -> Vec<f64> {
        let mut out = vec![0.0; P::C.len()];
        out[..w.len()].copy_from_slice(w);
        out
    }

    fn check<P: Tableau>() {
        let name = P::NAME;
        let s = P::C.len();
        // The shape: ragged rows, buffers to match, the stage at the end.
        assert_eq!(P::A.len(), s, "{name}");
        for (i, row) in P::A.iter().enumerate() {
            assert_eq!(row.len(), i, "{name} row {i}");
        }
        assert!(s <= MAX_STAGES);
        assert_eq!(P::C[P::LAST], 1.0, "{name}");
        assert_eq!(P::ERROR.len(), P::STEP_STAGES, "{name}");
        if let Some(low) = P::LOW_ORDER {
            assert_eq!(low.weights.len(), P::STEP_STAGES, "{name}");
        }
        for d in P::DENSE {
            assert_eq!(d.len(), s, "{name}");
        }
        assert_eq!(P::Stages::<f64>::filled(&0.0).as_ref().len(), s, "{name}");
        assert_eq!(
            P::Dense::<f64>::filled(&0.0).as_ref().len(),
            P::DENSE.len() + 4,
            "{name}"
        );
        // The nodes are the row sums, to the rounding of the sum (a few ulps of
        // Σ|aᵢⱼ|; DOP853's rows hold entries up to 43).
        for (i, row) in P::A.iter().enumerate() {
            let sum: f64 = row.iter().sum();
            let size: f64 = row.iter().map(|a| a.abs()).sum();
            assert!(
                (sum - P::C[i]).abs() <= 4.0 * f64::EPSILON * size,
                "{name} row {i}: {sum} vs {}",
                P::C[i]
            );
        }
        let order = P::ORDER as usize;
        let dense_order = P::DENSE_ORDER as usize;
        let t = trees(order + 1);
        let phi = weights::<P>(&t);
        let exact = |_: usize, gamma: f64| 1.0 / gamma;
        // The solution's weights: every condition to the order, not all of the next.
        let b = padded::<P>(P::A[P::LAST]);
        let (within, next) = residuals(&t, &phi, &b, exact, order);
        assert!(within <= 1.0, "{name} b: {within} × the rounding bound");
        assert!(next > 1e-6, "{name} b: order {} too: {next}", order + 1);
        // The main error weights eⱼ = bⱼ − b̂ⱼ: b̂ has the first embedded order, so e
        // annihilates every elementary weight to that order.
        let q = P::EMBEDDED_ORDERS[0] as usize;
        let e = padded::<P>(P::ERROR);
        let (within, next) = residuals(&t, &phi, &e, |_, _| 0.0, q);
        assert!(within <= 1.0, "{name} e: {within} × the rounding bound");
        assert!(next > 1e-6, "{name} e: order {} too: {next}", q + 1);
        // The low-order embedded weights, of the second embedded order.
        match P::LOW_ORDER {
            Some(low) => {
                let q = P::EMBEDDED_ORDERS[1] as usize;
                let w = padded::<P>(low.weights);
                let (within, next) = residuals(&t, &phi, &w, exact, q);
                assert!(within <= 1.0, "{name} b̂: {within} × the rounding bound");
                assert!(next > 1e-6, "{name} b̂: order {} too: {next}", q + 1);
            }
            None => assert_eq!(P::EMBEDDED_ORDERS.len(), 1, "{name}"),
        }
        // The continuous extension: y(θ) = y₀ + h Σ bᵢ(θ) kᵢ with bᵢ(θ) = Σₘ pₘ(θ) wₘᵢ,
        // pₘ = θ^⌈m/2⌉ θ₁^⌊m/2⌋, w₁ = b, w₂ = e₀ − b, w₃ = 2b − e₀ − e_LAST, w₄₊ᵣ = dᵣ,
        // has the dense order at every θ: Σ bᵢ(θ) Φᵢ(t) = θ^|t| / γ(t).
        let mut rows = vec![b.clone(), b.clone(), b.clone()];
        for i in 0..s {
            let (e0, el) = (f64::from(i == 0), f64::from(i == P::LAST));
            rows[1][i] = e0 - b[i];
            rows[2][i] = 2.0 * b[i] - e0 - el;
        }
        rows.extend(P::DENSE.iter().map(|d| d.to_vec()));
        let mut next_worst = 0.0_f64;
        for th in [0.1_f64, 0.25, 0.5, 0.7, 0.9, 1.0] {
            let bth: Vec<f64> = (0..s)
                .map(|i| {
                    (1..=rows.len())
                        .map(|m| {
                            let p = th.powi(m.div_ceil(2) as i32) * (1.0 - th).powi((m / 2) as i32);
                            p * rows[m - 1][i]
                        })
                        .sum()
                })
                .collect();
            let want = |o: usize, gamma: f64| th.powi(o as i32) / gamma;
            let (within, next) = residuals(&t, &phi, &bth, want, dense_order);
            // The dense weights hold entries of 500 (DOP853): their own rounding, one
            // sum of `rows.len()` products more, is inside the same bound.
            assert!(
                within <= 1.0,
                "{name} θ = {th}: {within} × the rounding bound"
            );
            next_worst = next_worst.max(next);
        }
        assert!(
            next_worst > 1e-6,
            "{name} dense output: order {} too: {next_worst}",
            dense_order + 1
        );
    }

    #[test]
    fn dopri5_satisfies_its_order_conditions() {
        check::<Dopri5>();
    }

    #[test]
    fn dop853_satisfies_its_order_conditions() {
        check::<Dop853>();
    }

    #[test]
    fn the_tree_counts_are_right() {
        let t = trees(9);
        let counts: Vec<usize> = (1..=9)
            .map(|o| t.iter().filter(|t| t.0 == o).count())
            .collect();
        assert_eq!(counts, [1, 1, 2, 4, 9, 20, 48, 115, 286]);
        // γ of the tall tree of order 4 is 4·3·2·1, of the bushy one 4.
        let g4: Vec<f64> = t.iter().filter(|t| t.0 == 4).map(|t| t.1).collect();
        assert!(g4.contains(&24.0) && g4.contains(&4.0));
    }

    /// The exponent of a coarse controller stays in the range of `coarse::exp2` for any
    /// error norm (floored as `next_step` floors it, `+∞` included) and any previous one.
    #[test]
    fn the_coarse_exponent_stays_in_range() {
        for c in [Dopri5::CONTROLLER, Dop853::CONTROLLER] {
            if c.powers != Powers::Coarse {
                continue;
            }
            let (lo, hi) = (coarse::log2(ERR_FLOOR), coarse::log2(f64::INFINITY));
            let prev_lo = c.prev_floor.log2();
            for (p, e) in [(prev_lo, lo), (prev_lo, hi), (hi, lo), (hi, hi)] {
                for y in [c.beta * p - c.alpha * e, -c.alpha * e] {
                    assert!(y.abs() <= 1000.0, "{c:?}: {y}");
                    assert!(coarse::exp2(y).is_finite() && coarse::exp2(y) > 0.0);
                }
            }
        }
    }

    /// The error floor never changes a step: below it every controller's factor is at
    /// its maximum already, whatever the previous error.
    #[test]
    fn the_error_floor_is_below_every_controllers_clamp() {
        for c in [Dopri5::CONTROLLER, Dop853::CONTROLLER] {
            let g = c.safety * ERR_FLOOR.powf(-c.alpha) * c.prev_floor.powf(c.beta);
            assert!(g > 1.5 * c.max_factor, "{c:?}: {g}");
        }
    }

    /// The floor of the adaptive driver's stability count (`adaptive::HalfStable`): on
    /// every damped mode the pair's stable step is at least its stable step on the
    /// imaginary axis over the mode's fastest rate `max(ω, c)`, i.e. no direction of the
    /// left half-plane leaves the stability region nearer to 0 than the imaginary axis.
    #[test]
    fn the_imaginary_axis_is_nearest_the_stability_boundary() {
        fn check<P: crate::integrate::EmbeddedPair<f64>>(pair: P) {
            let r = pair.stable_step(1.0, 0.0).expect("a limit");
            assert!(r > 0.5, "{r}");
            for i in 0..=4000 {
                // c/ω from 0 to 1e4, log-spaced past 1e-3.
                let c = if i == 0 {
                    0.0
                } else {
                    1e-3 * 10f64.powf(7.0 * i as f64 / 4000.0)
                };
                let h = pair.stable_step(1.0, c).expect("a limit");
                assert!(h >= r / c.max(1.0), "c = {c}: {h} < {}", r / c.max(1.0));
            }
        }
        check(Dopri5);
        check(Dop853);
    }
}
