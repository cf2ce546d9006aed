//! The stiff adaptive method: Kennedy and Carpenter's `ESDIRK4(3)6L[2]SA` on
//! `M x'' + C x' + K x = f(t)`, with error control and dense output.
//!
//! The pair is the implicit part of `ARK4(3)6L[2]SA` (Kennedy & Carpenter, *Additive
//! Runge–Kutta schemes for convection–diffusion–reaction equations*, Appl. Numer. Math.
//! 44, 2003; SUNDIALS' `ARK436L2SA_DIRK_6_3_4`): six stages, the first explicit and the
//! other five with the same diagonal `γ = 1/4`; order 4, stage order 2, an embedded
//! solution of order 3; stiffly accurate (the last stage is the solution) and L-stable
//! (`|R(iy)| ≤ 1`, `R(∞) = 0`), so the modes far above the step's resolution are damped
//! out, not carried along. Why this pair rather than TR-BDF2 or Radau IIA(5): every
//! implicit stage solves with the one real matrix `M + γhC + γ²h²K`, symmetric positive
//! definite for the crate's systems, so one Cholesky factorisation per step size serves
//! all five stages of every step of that size (a step: five load evaluations, six solves
//! and twelve products by `M`, `C` or `K`, the error filter's included); Radau IIA(5)
//! (order 5, stage order 3) needs a real and a complex `n × n` factorisation per step
//! size, the complex one neither Hermitian nor available as a crate kernel; TR-BDF2 has
//! the same one-matrix structure but order 2, its steps for a tolerance `tol` shrinking
//! as `tol^{1/2}` rather than `tol^{1/4}`.
//!
//! A stage with `X̂ = xₙ + h Σⱼ aᵢⱼ Vⱼ`, `V̂ = vₙ + h Σⱼ aᵢⱼ Aⱼ` over the stages before it
//! solves
//!
//! ```text
//! (M + γhC + γ²h²K) Aᵢ = f(tₙ + cᵢh) − C V̂ − K (X̂ + γh V̂),   Vᵢ = V̂ + γh Aᵢ,   Xᵢ = X̂ + γh Vᵢ
//! ```
//!
//! so that `M Aᵢ + C Vᵢ + K Xᵢ = f(tᵢ)` holds exactly: the last stage's `A₆` is the
//! acceleration at the end of the step and the first stage of the next (no evaluation).
//!
//! The error estimate `e = h Σ (bⱼ − b̂ⱼ) (Vⱼ, Aⱼ)` is filtered as Hairer and Wanner do
//! for Radau5, `(I − γhJ)⁻¹ e` with `J` the Jacobian of `(x, v)' = (v, a)`: on the second-
//! order form `(M + γhC + γ²h²K) p_v = M e_v − γh K e_x`, `p_x = e_x + γh p_v` (one more
//! solve with the same factor). The embedded solution is not L-stable (`R̂(∞) = −3/20`),
//! so unfiltered its estimate on a mode with `|hλ| ≫ 1` is about `0.15 |yₙ|`
//! in that mode, while the propagated solution's error there is `O(|yₙ|/|hλ|)`: after a
//! jump of the load, or from a state off the stiff modes' equilibrium, the controller
//! would cut the step to resolve a transient the method damps out in one step. The
//! filter scales the estimate of such a mode by `1/|1 − γhλ|`, so that it falls as
//! `1/|hλ|` as the actual error does (about `0.6 |yₙ|/|hλ|` against the error's
//! `(28/3) |yₙ|/|hλ|` for real `hλ → −∞`), and leaves the estimate of the resolved modes
//! (`|hλ| ≪ 1`) as it was.
//!
//! The step-size controller is Radau5's, the standard `0.9 err^{−1/4}` and Gustafsson's
//! predictive factor (the smaller step of the two, within `[h/5, 8h]`), with the
//! proposal rounded down to the ladder of steps `2^{k/4}` s, and the factors of the last
//! few steps of the ladder kept (up to eight, and at most 2²² stored entries in all): a
//! proposal less than a rung above the current step keeps it, as Radau5 keeps `h` for
//! a ratio in `[1, 1.2]`, and a return to a recent rung costs no factorisation. Steps
//! that land on a discontinuity or the end of the span are off the ladder, one
//! factorisation each.
//!
//! Dense output is the quintic Hermite interpolant of `x`, `v`, `a` at both ends
//! (`dense::hermite`); where the step starts from an
//! acceleration this method did not produce (the first step, a restart after a jump of
//! the load) the quartic without it, since there `a` holds the stiff modes' transient,
//! which a polynomial in the step cannot follow.
//!
//! What the shared driver calls (crate-private): `EsdirkWorkspace::new`, then per step
//! `attempt`, `accept`, `next_step` and `dense`; `info` for the order and the costs,
//! `stable_step` (none). [`run_esdirk`] is this module's own loop, the test harness
//! until then.

use super::adaptive_method::ErrorScale;
use super::dense::hermite;
use super::embedded::{PairInfo, combine};
use super::factor::SpdFactor;
use super::{Control, Dynamics, LinearDynamics, State, axpy};
use crate::error::{Result, VibrationError};
use crate::system::Coordinates;
use crate::{Real, SecondOrderSystem};
use nalgebra::DMatrix;

/// The diagonal `γ`.
const GAMMA: f64 = 0.25;

/// The nodes `cᵢ`.
const C: [f64; 6] = [0.0, 0.5, 83.0 / 250.0, 31.0 / 50.0, 17.0 / 20.0, 1.0];

/// `aᵢⱼ` below the diagonal (`j < i`), row `i`.
const A: [[f64; 5]; 6] = [
    [0.0; 5],
    [0.25, 0.0, 0.0, 0.0, 0.0],
    [8611.0 / 62500.0, -1743.0 / 31250.0, 0.0, 0.0, 0.0],
    [
        5012029.0 / 34652500.0,
        -654441.0 / 2922500.0,
        174375.0 / 388108.0,
        0.0,
        0.0,
    ],
    [
        15267082809.0 / 155376265600.0,
        -71443401.0 / 120774400.0,
        730878875.0 / 902184768.0,
        2285395.0 / 8070912.0,
        0.0,
    ],
    [
        82889.0 / 524892.0,
        0.0,
        15625.0 / 83664.0,
        69875.0 / 102672.0,
        -2260.0 / 8211.0,
    ],
];

/// The weights `bⱼ`: the last row of `A` with `γ` (stiffly accurate).
const B: [f64; 6] = [A[5][0], A[5][1], A[5][2], A[5][3], A[5][4], GAMMA];

/// The embedded weights `b̂ⱼ` (order 3).
const B_HAT: [f64; 6] = [
    4586570599.0 / 29645900160.0,
    0.0,
    178811875.0 / 945068544.0,
    814220225.0 / 1159782912.0,
    -3700637.0 / 11593932.0,
    61727.0 / 225920.0,
];

/// The error weights `bⱼ − b̂ⱼ`.
const E: [f64; 6] = [
    B[0] - B_HAT[0],
    B[1] - B_HAT[1],
    B[2] - B_HAT[2],
    B[3] - B_HAT[3],
    B[4] - B_HAT[4],
    B[5] - B_HAT[5],
];

/// Radau5's safety factor.
const SAFE: f64 = 0.9;
/// The largest factor a step may shrink by in one go (`h/5`).
const MAX_SHRINK: f64 = 5.0;
/// The largest factor a step may grow by in one go (`8h`).
const MAX_GROWTH: f64 = 8.0;
/// Steps are `2^{k/RUNGS}` s: a quarter of an octave apart.
const RUNGS: f64 = 4.0;
/// At most this many factors are kept, ...
const MAX_CACHED: usize = 8;
/// ... and at most this many entries in all (at least two factors).
const CACHE_ENTRIES: usize = 1 << 22;

/// `h` rounded down to the ladder `2^{k/4}` (s); `h` itself if it is not a positive
/// finite number.
fn ladder<T: Real>(h: T) -> T {
    let hf = h.to_f64();
    if !(hf.is_finite() && hf > 0.0) {
        return h;
    }
    let k = (hf.log2() * RUNGS).floor();
    let mut r = T::lit((k / RUNGS).exp2());
    if r > h {
        // The rung rounded up past `h`: the one below.
        r = T::lit(((k - 1.0) / RUNGS).exp2());
    }
    if r > T::zero() { r } else { h }
}

/// What the pair is and costs: order 4 (3), five new load evaluations a step (stages 2
/// to 6; the first is the last of the step before), none for dense output.
pub(crate) fn info() -> PairInfo {
    PairInfo {
        name: "ESDIRK4(3)6L[2]SA",
        order: 4,
        embedded_orders: &[3],
        dense_order: 4,
        evaluations_per_step: 5,
        evaluations_per_rejection: 5,
        dense_evaluations: 0,
    }
}

/// The largest stable step on a linear mode: none (L-stable), for the driver's
/// stiffness count.
#[allow(dead_code)] // of the interface for the shared driver; the harness needs none
pub(crate) fn stable_step<T: Real>(omega: T, damping_rate: T) -> Option<T> {
    let _ = (omega, damping_rate);
    None
}

/// The system's matrices, the factors of `M + γhC + γ²h²K` for the last steps used,
/// the stages of the current step and the controller's memory. Allocates in
/// [`new`](Self::new) and at a factorisation, not per step.
#[derive(Debug, Clone)]
pub(crate) struct EsdirkWorkspace<T: Real, C> {
    m: DMatrix<T>,
    c: DMatrix<T>,
    k: DMatrix<T>,
    /// `M + γhC + γ²h²K`, formed in place before it is factored.
    eff: DMatrix<T>,
    /// The factors of the last steps, most recently used first, at most `cache`.
    factors: Vec<(T, SpdFactor<T>)>,
    cache: usize,
    factorizations: usize,
    damped: bool,
    filter: bool,
    /// Stage velocities `Vⱼ` and accelerations `Aⱼ`.
    vs: [C; 6],
    acc: [C; 6],
    xh: C,
    vh: C,
    r: C,
    tmp: C,
    /// The candidate end `X₆` (its `V₆`, `A₆` are the last stage's).
    x_end: C,
    /// The start of the last accepted step, for dense output.
    start: State<T, C>,
    /// The end of the last accepted step with its acceleration `A₆` (the left limit at
    /// a jump the step landed on, where the caller's state holds the value after it),
    /// for dense output and to tell a start from it apart from a restart.
    end: State<T, C>,
    has_end: bool,
    /// Whether the last accepted step started from this method's own acceleration.
    smooth_start: bool,
    scratch: State<T, C>,
    /// Gustafsson's memory: the last accepted step and its error (floored at 1e-2).
    h_acc: T,
    err_acc: T,
    accepted: usize,
    rejected_last: bool,
}

impl<T: Real, C: Coordinates<T>> EsdirkWorkspace<T, C> {
    /// A workspace for `d` (its matrices copied once); `filter` applies Hairer's
    /// `(I − γhJ)⁻¹` to the error estimate (see the module docs; on by default in the
    /// harness).
    pub(crate) fn new<D: LinearDynamics<T, Coords = C>>(d: &D, filter: bool) -> Self {
        let sys = d.system();
        let z = d.zero_coords();
        let six = || core::array::from_fn(|_| z.clone());
        let state = || State {
            t: T::zero(),
            x: z.clone(),
            v: z.clone(),
            a: z.clone(),
        };
        let m = sys.mass_matrix();
        let n = m.nrows().max(1);
        let cache = (CACHE_ENTRIES / n.saturating_mul(n)).clamp(2, MAX_CACHED);
        Self {
            eff: m.clone(),
            m,
            c: sys.damping_matrix(),
            k: sys.stiffness_matrix(),
            factors: Vec::with_capacity(cache),
            cache,
            factorizations: 0,
            damped: !sys.damping_structure().is_undamped(),
            filter,
            vs: six(),
            acc: six(),
            xh: z.clone(),
            vh: z.clone(),
            r: z.clone(),
            tmp: z.clone(),
            x_end: z.clone(),
            start: state(),
            end: state(),
            has_end: false,
            smooth_start: false,
            scratch: state(),
            h_acc: T::zero(),
            err_acc: T::one(),
            accepted: 0,
            rejected_last: false,
        }
    }

    /// The number of factorisations of `M + γhC + γ²h²K` made so far.
    pub(crate) fn factorizations(&self) -> usize {
        self.factorizations
    }

    /// Factors `M + γhC + γ²h²K` for the step `h`.
    fn refactor(&mut self, h: T) -> Result<()> {
        let gh = T::lit(GAMMA) * h;
        let gh2 = gh * gh;
        for ((e, &m), (&c, &k)) in self
            .eff
            .iter_mut()
            .zip(self.m.iter())
            .zip(self.c.iter().zip(self.k.iter()))
        {
            *e = m + gh * c + gh2 * k;
        }
        let f = SpdFactor::new(&self.eff, "ESDIRK iteration matrix")?;
        if self.factors.len() >= self.cache {
            self.factors.pop();
        }
        self.factors.insert(0, (h, f));
        self.factorizations += 1;
        Ok(())
    }

    /// Attempts a step of `h` from `s` (with `s.a = a(s.t, s.x, s.v)`), the last stage
    /// evaluated at `t_end` (`s.t + h`, or just below a jump the step lands on), and
    /// returns the scaled RMS norm of the error estimate (`+∞` if not finite): the step
    /// is accepted if it is ≤ 1. Factors the iteration matrix first unless a factor for
    /// this `h` is kept. The candidate end stays in the workspace.
    ///
    /// # Errors
    ///
    /// [`NotPositiveDefinite`](VibrationError::NotPositiveDefinite) if the iteration
    /// matrix cannot be factored (a system whose matrices are not what they claim, or
    /// entries that overflow at this `h`).
    pub(crate) fn attempt<D: LinearDynamics<T, Coords = C>>(
        &mut self,
        d: &mut D,
        s: &State<T, C>,
        h: T,
        t_end: T,
        scale: &ErrorScale<'_, T>,
    ) -> Result<T> {
        if let Some(i) = self.factors.iter().position(|f| f.0 == h) {
            if i > 0 {
                let f = self.factors.remove(i);
                self.factors.insert(0, f);
            }
        } else {
            self.refactor(h)?;
        }
        let Some((_, factor)) = self.factors.first() else {
            return Err(VibrationError::NotPositiveDefinite {
                name: "ESDIRK iteration matrix",
            });
        };
        let gh = T::lit(GAMMA) * h;
        let n = s.x.as_slice().len();
        self.vs[0].as_mut_slice().copy_from_slice(s.v.as_slice());
        self.acc[0].as_mut_slice().copy_from_slice(s.a.as_slice());
        for i in 1..6 {
            {
                let (x, v) = (s.x.as_slice(), s.v.as_slice());
                let (xh, vh) = (self.xh.as_mut_slice(), self.vh.as_mut_slice());
                let row = &A[i][..i];
                for j in 0..n {
                    vh[j] = v[j] + h * combine(row, &self.acc[..i], j);
                    // X̂ + γh V̂: what K multiplies.
                    xh[j] = x[j] + h * combine(row, &self.vs[..i], j) + gh * vh[j];
                }
            }
            let ti = if i == 5 {
                t_end
            } else {
                s.t + T::lit(C[i]) * h
            };
            d.load(ti, &mut self.r);
            let sys = d.system();
            if self.damped {
                sys.mul_damping(&self.vh, &mut self.tmp);
                axpy(self.r.as_mut_slice(), -T::one(), self.tmp.as_slice());
            }
            sys.mul_stiffness(&self.xh, &mut self.tmp);
            axpy(self.r.as_mut_slice(), -T::one(), self.tmp.as_slice());
            factor.solve(self.r.as_mut_slice());
            let (ai, vh, xh) = (self.r.as_slice(), self.vh.as_slice(), self.xh.as_slice());
            let vi = self.vs[i].as_mut_slice();
            for j in 0..n {
                vi[j] = vh[j] + gh * ai[j];
            }
            self.acc[i].as_mut_slice().copy_from_slice(ai);
            if i == 5 {
                // X₆ = X̂ + γh V₆ = (X̂ + γh V̂) + γ²h² A₆.
                let xe = self.x_end.as_mut_slice();
                for j in 0..n {
                    xe[j] = xh[j] + gh * gh * ai[j];
                }
            }
        }
        // The estimate e = h Σ (bⱼ − b̂ⱼ)(Vⱼ, Aⱼ), in (xh, vh).
        {
            let (ex, ev) = (self.xh.as_mut_slice(), self.vh.as_mut_slice());
            for j in 0..n {
                ex[j] = h * combine(&E, &self.vs, j);
                ev[j] = h * combine(&E, &self.acc, j);
            }
        }
        if self.filter {
            // (M + γhC + γ²h²K) p_v = M e_v − γh K e_x,  p_x = e_x + γh p_v.
            let sys = d.system();
            sys.mul_mass(&self.vh, &mut self.r);
            sys.mul_stiffness(&self.xh, &mut self.tmp);
            axpy(self.r.as_mut_slice(), -gh, self.tmp.as_slice());
            factor.solve(self.r.as_mut_slice());
            let (px, pv) = (self.xh.as_mut_slice(), self.vh.as_mut_slice());
            let r = self.r.as_slice();
            pv.copy_from_slice(r);
            axpy(px, gh, r);
        }
        let (px, pv) = (self.xh.as_slice(), self.vh.as_slice());
        let mut sum = T::zero();
        scale.for_each(0, s.x.as_slice(), self.x_end.as_slice(), |j, w| {
            sum += (px[j] * w) * (px[j] * w)
        });
        scale.for_each(n, s.v.as_slice(), self.vs[5].as_slice(), |j, w| {
            sum += (pv[j] * w) * (pv[j] * w)
        });
        let err = (sum / T::lit((2 * n) as f64)).sqrt();
        Ok(if err.finite() {
            err
        } else {
            T::lit(f64::INFINITY)
        })
    }

    /// Accepts the attempted step of `h`: `s.x`, `s.v` become its end and `s.a` the last
    /// stage's acceleration, `a(t_end, x, v)` (no evaluation). The caller sets `s.t`.
    /// The step's dense output becomes available through [`dense`](Self::dense).
    pub(crate) fn accept<D: LinearDynamics<T, Coords = C>>(
        &mut self,
        d: &mut D,
        s: &mut State<T, C>,
        h: T,
        t_end: T,
    ) {
        let _ = (d, h, t_end);
        self.smooth_start = self.has_end && s.a.as_slice() == self.end.a.as_slice();
        self.start.t = s.t;
        self.start.x.as_mut_slice().copy_from_slice(s.x.as_slice());
        self.start.v.as_mut_slice().copy_from_slice(s.v.as_slice());
        self.start.a.as_mut_slice().copy_from_slice(s.a.as_slice());
        s.x.as_mut_slice().copy_from_slice(self.x_end.as_slice());
        s.v.as_mut_slice().copy_from_slice(self.vs[5].as_slice());
        s.a.as_mut_slice().copy_from_slice(self.acc[5].as_slice());
        self.end
            .x
            .as_mut_slice()
            .copy_from_slice(self.x_end.as_slice());
        self.end
            .v
            .as_mut_slice()
            .copy_from_slice(self.vs[5].as_slice());
        self.end
            .a
            .as_mut_slice()
            .copy_from_slice(self.acc[5].as_slice());
        self.has_end = true;
    }

    /// The step-size controller: the next step after a step of `h` with error norm
    /// `err` (as [`attempt`](Self::attempt) returned it), `accepted` or not, before the
    /// caller's step bounds. Radau5's proposal `h/q`: `q = err^{1/4}/0.9`, on an accepted
    /// step the larger of that and Gustafsson's `(h_acc/h)(err²/err_acc)^{1/4}/0.9`
    /// (`h_acc`, `err_acc` those of the last accepted step), within `[1/8, 5]`, no growth
    /// right after a rejection; then rounded down to the ladder `2^{k/4}` s.
    pub(crate) fn next_step(&mut self, h: T, err: T, accepted: bool) -> T {
        let e = err.to_f64().max(1e-10);
        let bound = |q: f64| q.clamp(1.0 / MAX_GROWTH, MAX_SHRINK);
        let mut quot = bound(e.powf(0.25) / SAFE);
        if !accepted {
            self.rejected_last = true;
            return ladder(h / T::lit(quot));
        }
        if self.accepted > 0 {
            let h_ratio = (self.h_acc / h).to_f64();
            let gus = bound(h_ratio * (e * e / self.err_acc.to_f64()).powf(0.25) / SAFE);
            quot = quot.max(gus);
        }
        self.accepted += 1;
        self.h_acc = h;
        self.err_acc = T::lit(e.max(1e-2));
        let mut q = 1.0 / quot;
        if self.rejected_last {
            q = q.min(1.0);
        }
        self.rejected_last = false;
        ladder(h * T::lit(q))
    }

    /// The dense output of the last accepted step (which ended at `end.t`) at `t` in
    /// it: writes `x(t)`, `v(t)`. The quintic Hermite interpolant of the two ends, or the
    /// quartic without the start's acceleration for a step that started from one this
    /// method did not produce (see the module docs). The end's acceleration is the
    /// step's own (`end.a` may hold the value after a jump).
    pub(crate) fn dense<D: Dynamics<T, Coords = C>>(
        &mut self,
        d: &mut D,
        end: &State<T, C>,
        t: T,
        x: &mut C,
        v: &mut C,
    ) {
        let _ = d;
        self.end.t = end.t;
        interpolate(
            &self.start,
            &self.end,
            self.smooth_start,
            t,
            &mut self.scratch,
        );
        x.as_mut_slice().copy_from_slice(self.scratch.x.as_slice());
        v.as_mut_slice().copy_from_slice(self.scratch.v.as_slice());
    }

    /// The interpolant's acceleration at the time of the last [`dense`](Self::dense).
    fn dense_acceleration(&self) -> &C {
        &self.scratch.a
    }
}

/// The interpolant between the states `p` and `q` at `t ∈ [p.t, q.t]` into `out`: the
/// quintic Hermite one if `smooth`, else the quartic without `p.a`.
fn interpolate<T: Real, C: Coordinates<T>>(
    p: &State<T, C>,
    q: &State<T, C>,
    smooth: bool,
    t: T,
    out: &mut State<T, C>,
) {
    if smooth {
        hermite(p, q, t, out);
    } else {
        quartic(p, q, t, out);
    }
}

/// The quartic matching `x`, `v` at both ends and `a` at the end `q`, at `t ∈ [p.t, q.t]`
/// (into `out`, its acceleration too): `x(s) = x₀ + h v₀ s + α s² + β s³ + δ s⁴` with
/// `D = x₁ − x₀ − h v₀`, `E = h (v₁ − v₀)`, `G = h² a₁`: `α = 6D − 3E + G/2`,
/// `β = 5E − 8D − G`, `δ = (G + 6D − 4E)/2`.
fn quartic<T: Real, C: Coordinates<T>>(
    p: &State<T, C>,
    q: &State<T, C>,
    t: T,
    out: &mut State<T, C>,
) {
    let h = q.t - p.t;
    out.t = t;
    let (x0, v0, a0) = (p.x.as_slice(), p.v.as_slice(), p.a.as_slice());
    let (x1, v1, a1) = (q.x.as_slice(), q.v.as_slice(), q.a.as_slice());
    let (x, v, a) = (
        out.x.as_mut_slice(),
        out.v.as_mut_slice(),
        out.a.as_mut_slice(),
    );
    if h <= T::zero() || t <= p.t {
        x.copy_from_slice(x0);
        v.copy_from_slice(v0);
        a.copy_from_slice(a0);
        return;
    }
    if t >= q.t {
        x.copy_from_slice(x1);
        v.copy_from_slice(v1);
        a.copy_from_slice(a1);
        return;
    }
    let s = (t - p.t) / h;
    let l = T::lit;
    for i in 0..x0.len() {
        let dd = x1[i] - x0[i] - h * v0[i];
        let ee = h * (v1[i] - v0[i]);
        let g = h * h * a1[i];
        let alpha = l(6.0) * dd - l(3.0) * ee + l(0.5) * g;
        let beta = l(5.0) * ee - l(8.0) * dd - g;
        let delta = l(0.5) * (g + l(6.0) * dd - l(4.0) * ee);
        x[i] = x0[i] + s * (h * v0[i] + s * (alpha + s * (beta + s * delta)));
        v[i] = v0[i] + s * (l(2.0) * alpha + s * (l(3.0) * beta + s * l(4.0) * delta)) / h;
        a[i] = (l(2.0) * alpha + s * (l(6.0) * beta + s * l(12.0) * delta)) / (h * h);
    }
}

/// The settings of [`run_esdirk`], the module's own loop (test harness).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EsdirkOptions<T> {
    /// Relative tolerance.
    pub rtol: T,
    /// Absolute tolerance, in the units of each coordinate and velocity.
    pub atol: T,
    /// The first step (s); `None`: Hairer's estimate.
    pub h_initial: Option<T>,
    /// The largest step (s).
    pub h_max: T,
    /// The budget of steps, accepted and rejected.
    pub max_steps: usize,
    /// Hairer's filter on the error estimate (see the module docs).
    pub filter: bool,
    /// Fixed steps of this size (s), every one accepted, for convergence tests; `None`:
    /// adaptive.
    pub fixed_step: Option<T>,
}

impl<T: Real> EsdirkOptions<T> {
    /// Adaptive with `rtol` and `atol`, filtered, no step bound, 10⁷ steps.
    ///
    /// ```
    /// use vibration::integrate::esdirk::EsdirkOptions;
    /// let o = EsdirkOptions::new(1e-6_f64, 1e-9);
    /// assert!(o.filter && o.fixed_step.is_none());
    /// ```
    pub fn new(rtol: T, atol: T) -> Self {
        Self {
            rtol,
            atol,
            h_initial: None,
            h_max: T::lit(f64::INFINITY),
            max_steps: 10_000_000,
            filter: true,
            fixed_step: None,
        }
    }
}

/// The counts of a [`run_esdirk`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct EsdirkStats {
    /// Accepted steps.
    pub steps: usize,
    /// Rejected steps.
    pub rejected: usize,
    /// Factorisations of `M + γhC + γ²h²K`.
    pub factorizations: usize,
    /// Load evaluations (each with a product by `C` and `K`), the initial acceleration,
    /// the initial-step estimate and the restarts after jumps included.
    pub evaluations: usize,
}

/// The module's own adaptive loop over `[t0, t1]` from `(x0, v0)`: the test harness of
/// the stiff method, doing what the shared adaptive driver does (steps land on the
/// load's discontinuities and restart after its jumps, step budget, step bounds,
/// [`StepSizeUnderflow`](VibrationError::StepSizeUnderflow),
/// [`Diverged`](VibrationError::Diverged)). `sink` sees the initial state and every
/// accepted step's end, or, with `grid` (non-decreasing, within the span), the state at
/// each grid time (from the dense output, with the interpolant's acceleration: no
/// evaluation); it may stop the run.
///
/// # Errors
///
/// [`NonFinite`](VibrationError::NonFinite) for a bad span or initial state,
/// [`EndBeforeStart`](VibrationError::EndBeforeStart),
/// [`StateSize`](VibrationError::StateSize), [`InvalidTolerance`](VibrationError::InvalidTolerance)
/// (as [`Adaptive::new`](super::Adaptive::new)), [`InvalidStep`](VibrationError::InvalidStep)
/// for a bad fixed, initial or largest step, [`OutsideSpan`](VibrationError::OutsideSpan) or
/// [`UnsortedSamples`](VibrationError::UnsortedSamples) for a bad grid,
/// [`NotPositiveDefinite`](VibrationError::NotPositiveDefinite) from a factorisation, and
/// the run's errors above.
///
/// # Examples
///
/// ```
/// use vibration::integrate::esdirk::{run_esdirk, EsdirkOptions};
/// use vibration::integrate::Forced;
/// use vibration::prelude::*;
/// let s = MassSpringDamper::new(1.0, 0.4, 25.0)?;
/// let f = Harmonic::cosine(2.0, 4.5)?;
/// let mut d = Forced::new(&s, &f)?;
/// let mut last = 0.0;
/// let stats = run_esdirk(&mut d, &0.1, &0.0, 0.0, 10.0, &EsdirkOptions::new(1e-8, 1e-10), None, |st| {
///     last = st.x;
///     vibration::integrate::Control::Continue
/// })?;
/// let exact = s.harmonic_response(f, 0.1, 0.0)?.at(10.0)?.x;
/// assert!((last - exact).abs() < 1e-6 && stats.factorizations < stats.steps);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[allow(clippy::too_many_arguments)]
pub fn run_esdirk<T: Real, D: LinearDynamics<T>>(
    d: &mut D,
    x0: &D::Coords,
    v0: &D::Coords,
    t0: T,
    t1: T,
    options: &EsdirkOptions<T>,
    grid: Option<&[T]>,
    mut sink: impl FnMut(&State<T, D::Coords>) -> Control,
) -> Result<EsdirkStats> {
    crate::error::finite("t0", t0)?;
    crate::error::finite("t1", t1)?;
    if t1 < t0 {
        return Err(VibrationError::EndBeforeStart {
            t0: t0.to_f64(),
            t1: t1.to_f64(),
        });
    }
    let n = d.dof();
    for (name, c) in [("initial displacement", x0), ("initial velocity", v0)] {
        if c.as_slice().len() != n {
            return Err(VibrationError::StateSize {
                expected: n,
                got: c.as_slice().len(),
            });
        }
        for &x in c.as_slice() {
            crate::error::finite(name, x)?;
        }
    }
    if let Some(g) = grid {
        for (i, &t) in g.iter().enumerate() {
            crate::error::finite("output time", t)?;
            if t < t0 || t > t1 {
                return Err(VibrationError::OutsideSpan {
                    t: t.to_f64(),
                    t0: t0.to_f64(),
                    t1: t1.to_f64(),
                });
            }
            if i > 0 && t < g[i - 1] {
                return Err(VibrationError::UnsortedSamples {
                    index: i,
                    value: t.to_f64(),
                });
            }
        }
    }
    for h in [options.fixed_step, options.h_initial]
        .into_iter()
        .flatten()
    {
        if !(h.finite() && h > T::zero()) {
            return Err(VibrationError::InvalidStep { h: h.to_f64() });
        }
    }
    if options.h_max.partial_cmp(&T::zero()) != Some(core::cmp::Ordering::Greater) {
        return Err(VibrationError::InvalidStep {
            h: options.h_max.to_f64(),
        });
    }
    let settings = super::DormandPrince54::new(options.rtol, options.atol)?;
    let scale = settings.scale();
    let per_attempt = info().evaluations_per_step as usize;
    let mut ws = EsdirkWorkspace::new(d, options.filter);
    let mut s = State {
        t: t0,
        x: x0.clone(),
        v: v0.clone(),
        a: d.zero_coords(),
    };
    d.acceleration(t0, &s.x, &s.v, &mut s.a);
    let mut stats = EsdirkStats {
        evaluations: 1,
        ..EsdirkStats::default()
    };
    if !s.a.as_slice().iter().all(|x| x.finite()) {
        return Err(VibrationError::Diverged {
            t: t0.to_f64(),
            steps: 0,
        });
    }
    let mut cur = Cursor {
        next: 0,
        out: s.clone(),
    };
    if emit(&mut ws, d, &s, grid, &mut cur, &mut sink) == Control::Stop || t1 == t0 {
        return Ok(stats);
    }
    let mut h = match (options.fixed_step, options.h_initial) {
        (Some(h), _) | (None, Some(h)) => h,
        (None, None) => {
            stats.evaluations += 1;
            super::EmbeddedPair::initial_step(&super::Dopri5, &settings, d, &s, t1 - t0)
        }
    }
    .min(options.h_max);
    while s.t < t1 {
        if stats.steps + stats.rejected >= options.max_steps {
            return Err(VibrationError::MaxStepsExceeded {
                t: s.t.to_f64(),
                steps: stats.steps + stats.rejected,
            });
        }
        let (mut end, mut jump) = (t1, false);
        let next_jump = d.next_jump(s.t);
        if let Some(td) = crate::forcing::earliest(d.next_discontinuity(s.t), next_jump)
            && td <= t1
        {
            (end, jump) = (td, next_jump == Some(td));
        }
        let mut h_try = h;
        let landing = s.t + h_try * T::lit(1.01) >= end;
        if landing {
            h_try = end - s.t;
        }
        if s.t + h_try == s.t || h_try.partial_cmp(&T::zero()) != Some(core::cmp::Ordering::Greater)
        {
            return Err(VibrationError::StepSizeUnderflow {
                t: s.t.to_f64(),
                h: h_try.to_f64(),
            });
        }
        // Fixed steps end on the grid t₀ + k h where it is within rounding of the sum
        // of the steps (which drifts from it by an ulp a step).
        let t_new = match (landing, options.fixed_step) {
            (true, _) => end,
            (false, Some(hf)) => {
                let g = t0 + T::lit((stats.steps + 1) as f64) * hf;
                let sum = s.t + h_try;
                let near = (g - sum).abs() <= T::lit(1e-3) * hf;
                if near { g } else { sum }
            }
            (false, None) => s.t + h_try,
        };
        let t_end = if landing && jump {
            super::adaptive::left_of(end, s.t)
        } else {
            t_new
        };
        let err = ws.attempt(d, &s, h_try, t_end, &scale)?;
        stats.evaluations += per_attempt;
        if options.fixed_step.is_none() && err > T::one() {
            stats.rejected += 1;
            h = ws.next_step(h_try, err, false).min(options.h_max);
            continue;
        }
        ws.accept(d, &mut s, h_try, t_end);
        s.t = t_new;
        if landing && jump {
            d.acceleration_after_jump(s.t, s.t, &s.x, &s.v, &mut s.a);
            stats.evaluations += 1;
        }
        stats.steps += 1;
        if options.fixed_step.is_none() {
            h = ws.next_step(h_try, err, true).min(options.h_max);
        }
        let finite = |c: &D::Coords| c.as_slice().iter().all(|x| x.finite());
        if !(finite(&s.x) && finite(&s.v) && finite(&s.a)) {
            return Err(VibrationError::Diverged {
                t: s.t.to_f64(),
                steps: stats.steps,
            });
        }
        if emit(&mut ws, d, &s, grid, &mut cur, &mut sink) == Control::Stop {
            break;
        }
    }
    stats.factorizations = ws.factorizations();
    Ok(stats)
}

/// Where [`run_esdirk`]'s grid output is: the next grid time and the state written
/// there.
struct Cursor<T, C> {
    next: usize,
    out: State<T, C>,
}

/// The output of [`run_esdirk`] for the step that ended at `q`: `q` itself without a
/// grid; with one, the grid times in the step (from the dense output, with the
/// interpolant's acceleration) and those at `q.t`. Stops the run after the last grid
/// time.
fn emit<T: Real, D: LinearDynamics<T>>(
    ws: &mut EsdirkWorkspace<T, D::Coords>,
    d: &mut D,
    q: &State<T, D::Coords>,
    grid: Option<&[T]>,
    cur: &mut Cursor<T, D::Coords>,
    sink: &mut impl FnMut(&State<T, D::Coords>) -> Control,
) -> Control {
    let Some(g) = grid else {
        return sink(q);
    };
    while cur.next < g.len() && g[cur.next] < q.t {
        let out = &mut cur.out;
        out.t = g[cur.next];
        ws.dense(d, q, out.t, &mut out.x, &mut out.v);
        out.a
            .as_mut_slice()
            .copy_from_slice(ws.dense_acceleration().as_slice());
        cur.next += 1;
        if sink(out) == Control::Stop {
            return Control::Stop;
        }
    }
    while cur.next < g.len() && g[cur.next] == q.t {
        cur.next += 1;
        if sink(q) == Control::Stop {
            return Control::Stop;
        }
    }
    if cur.next < g.len() {
        Control::Continue
    } else {
        Control::Stop
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Exact rational arithmetic on i128 for the order conditions.
    #[derive(Debug, Clone, Copy, PartialEq)]
    struct Q(i128, i128);

    fn gcd(a: i128, b: i128) -> i128 {
        if b == 0 { a.abs() } else { gcd(b, a % b) }
    }
    impl Q {
        fn new(n: i128, d: i128) -> Q {
            let g = gcd(n, d).max(1) * d.signum();
            Q(n / g, d / g)
        }
        fn add(self, o: Q) -> Q {
            let g = gcd(self.1, o.1);
            Q::new(self.0 * (o.1 / g) + o.0 * (self.1 / g), self.1 / g * o.1)
        }
        fn mul(self, o: Q) -> Q {
            let (g1, g2) = (gcd(self.0, o.1).max(1), gcd(o.0, self.1).max(1));
            Q::new((self.0 / g1) * (o.0 / g2), (self.1 / g2) * (o.1 / g1))
        }
        fn f64(self) -> f64 {
            self.0 as f64 / self.1 as f64
        }
    }

    /// The published rationals (Kennedy & Carpenter 2003, Table 6 of the ARK4(3)6L[2]SA
    /// pair; SUNDIALS `ARK436L2SA_DIRK_6_3_4`).
    fn tableau() -> ([[Q; 6]; 6], [Q; 6], [Q; 6], [Q; 6]) {
        let z = Q(0, 1);
        let g = Q(1, 4);
        let a = [
            [z, z, z, z, z, z],
            [g, g, z, z, z, z],
            [Q(8611, 62500), Q(-1743, 31250), g, z, z, z],
            [
                Q(5012029, 34652500),
                Q(-654441, 2922500),
                Q(174375, 388108),
                g,
                z,
                z,
            ],
            [
                Q(15267082809, 155376265600),
                Q(-71443401, 120774400),
                Q(730878875, 902184768),
                Q(2285395, 8070912),
                g,
                z,
            ],
            [
                Q(82889, 524892),
                z,
                Q(15625, 83664),
                Q(69875, 102672),
                Q(-2260, 8211),
                g,
            ],
        ];
        let b = a[5];
        let bh = [
            Q(4586570599, 29645900160),
            z,
            Q(178811875, 945068544),
            Q(814220225, 1159782912),
            Q(-3700637, 11593932),
            Q(61727, 225920),
        ];
        let c = [z, Q(1, 2), Q(83, 250), Q(31, 50), Q(17, 20), Q(1, 1)];
        (a, b, bh, c)
    }

    #[test]
    fn constants_are_the_rationals() {
        let (a, b, bh, c) = tableau();
        for i in 0..6 {
            assert_eq!(C[i], c[i].f64());
            assert_eq!(B[i], b[i].f64());
            assert_eq!(B_HAT[i], bh[i].f64());
            assert_eq!(a[i][i].f64(), if i == 0 { 0.0 } else { GAMMA });
            for j in 0..i {
                assert_eq!(A[i][j], a[i][j].f64(), "a[{i}][{j}]");
            }
        }
    }

    /// The order conditions of the weights `w` up to order `p`, exactly: the eight
    /// trees of order ≤ 4, as `Σ` over the tableau in rationals.
    fn conditions(a: &[[Q; 6]; 6], w: &[Q; 6], c: &[Q; 6]) -> Vec<(u32, Q, Q)> {
        let sum = |f: &dyn Fn(usize) -> Q| (0..6).fold(Q(0, 1), |s, i| s.add(f(i)));
        let ac = |i: usize| sum(&|j| a[i][j].mul(c[j]));
        let ac2 = |i: usize| sum(&|j| a[i][j].mul(c[j]).mul(c[j]));
        let aac = |i: usize| sum(&|j| a[i][j].mul(ac(j)));
        vec![
            (1, sum(&|i| w[i]), Q(1, 1)),
            (2, sum(&|i| w[i].mul(c[i])), Q(1, 2)),
            (3, sum(&|i| w[i].mul(c[i]).mul(c[i])), Q(1, 3)),
            (3, sum(&|i| w[i].mul(ac(i))), Q(1, 6)),
            (4, sum(&|i| w[i].mul(c[i]).mul(c[i]).mul(c[i])), Q(1, 4)),
            (4, sum(&|i| w[i].mul(c[i]).mul(ac(i))), Q(1, 8)),
            (4, sum(&|i| w[i].mul(ac2(i))), Q(1, 12)),
            (4, sum(&|i| w[i].mul(aac(i))), Q(1, 24)),
        ]
    }

    #[test]
    fn tableau_satisfies_its_order_conditions() {
        let (a, b, bh, c) = tableau();
        // Row sums are the nodes; the last row is the weights (stiffly accurate).
        for i in 0..6 {
            let row = (0..6).fold(Q(0, 1), |s, j| s.add(a[i][j]));
            assert_eq!(row, c[i], "row {i}");
        }
        assert_eq!(a[5], b);
        // Order 4: all eight conditions exactly.
        for (p, got, want) in conditions(&a, &b, &c) {
            assert_eq!(got, want, "order-{p} condition of b");
        }
        // Embedded order 3: those of order ≤ 3 exactly, and not all of order 4.
        let emb = conditions(&a, &bh, &c);
        for &(p, got, want) in emb.iter().filter(|e| e.0 <= 3) {
            assert_eq!(got, want, "order-{p} condition of b̂");
        }
        assert!(emb.iter().filter(|e| e.0 == 4).any(|e| e.1 != e.2));
        // Stage order 2: Σⱼ aᵢⱼ cⱼ = cᵢ²/2 on every row, not Σⱼ aᵢⱼ cⱼ² = cᵢ³/3.
        let mut third = true;
        for i in 0..6 {
            let ac = (0..6).fold(Q(0, 1), |s, j| s.add(a[i][j].mul(c[j])));
            assert_eq!(ac, c[i].mul(c[i]).mul(Q(1, 2)), "stage order 2, row {i}");
            let ac2 = (0..6).fold(Q(0, 1), |s, j| s.add(a[i][j].mul(c[j]).mul(c[j])));
            third &= ac2 == c[i].mul(c[i]).mul(c[i]).mul(Q(1, 3));
        }
        assert!(!third, "stage order is 2, not 3");
    }

    /// The stage values `y = (I − zA)⁻¹ 1` of `y' = zy` from `y₀ = 1` (complex `z`), by
    /// forward substitution on the lower-triangular `I − zA`.
    fn stages(z: num_complex::Complex64) -> [num_complex::Complex64; 6] {
        let a = |i: usize, j: usize| match (i, j) {
            (0, _) => 0.0,
            _ if i == j => GAMMA,
            _ if j < i => A[i][j],
            _ => 0.0,
        };
        let mut y = [num_complex::Complex64::new(0.0, 0.0); 6];
        for i in 0..6 {
            let mut s = num_complex::Complex64::new(1.0, 0.0);
            for (j, yj) in y.iter().enumerate().take(i) {
                s += z * a(i, j) * yj;
            }
            y[i] = s / (1.0 - z * a(i, i));
        }
        y
    }

    /// `R(z) = 1 + z wᵀ y` for the weights `w`.
    fn stability(w: &[f64; 6], z: num_complex::Complex64) -> num_complex::Complex64 {
        let y = stages(z);
        1.0 + z * (0..6).map(|i| w[i] * y[i]).sum::<num_complex::Complex64>()
    }

    #[test]
    fn l_stable() {
        use num_complex::Complex64 as Z;
        // Stiffly accurate: R(z) is the last stage value, computed to a few ε absolute
        // (1 + z bᵀy cancels to about ε|z| for large |z|).
        for z in [Z::new(-3.0, 0.5), Z::new(0.2, -7.0)] {
            assert!((stages(z)[5] - stability(&B, z)).norm() < 1e-14);
        }
        // R(∞) = 0: R(z) = −28/(3z) (1 + O(1/z)) for large |z| (the closed form below),
        // and R̂(∞) = −3/20 (at z = −1e8 off by O(1/z), 1.2e-7).
        let big = Z::new(-1e6, 0.0);
        let r = stages(big)[5];
        assert!((r * big + 28.0 / 3.0).norm() < 1e-3, "{r}"); // O(1/z): 2.2e-4
        assert!(stages(Z::new(-1e15, 0.0))[5].norm() < 1e-14);
        let rh = stability(&B_HAT, Z::new(-1e8, 0.0));
        assert!((rh + 0.15).norm() < 1e-6, "{rh}");
        // |R(iy)| ≤ 1 on the imaginary axis, log-spaced from 1e-3 to 1e6, and the
        // closed form R = −4(7z⁴ + 8z³ − 96z² − 192z + 768)/(3(z − 4)⁵).
        for k in 0..=900 {
            let y = 10f64.powf(-3.0 + k as f64 / 100.0);
            let z = Z::new(0.0, y);
            let r = stages(z)[5];
            assert!(r.norm() <= 1.0 + 1e-15, "|R(i{y})| = {}", r.norm());
            let p = ((((7.0 * z + 8.0) * z - 96.0) * z - 192.0) * z + 768.0) * -4.0;
            let closed = p / (3.0 * (z - 4.0).powi(5));
            assert!((r - closed).norm() <= 1e-14, "{y}");
        }
        // Order 4 at 0: R(z) − eᶻ ≈ C z⁵; the ratio at z and z/2 is 2⁵.
        let d = |z: f64| stages(Z::new(z, 0.0))[5].re - z.exp();
        let ratio = d(0.02) / d(0.01);
        assert!((ratio - 32.0).abs() < 1.0, "{ratio}");
    }

    #[test]
    fn quartic_reproduces_a_quartic() {
        let x = |t: f64| 1.0 - 0.5 * t + 2.0 * t * t - 0.75 * t.powi(3) + 0.2 * t.powi(4);
        let v = |t: f64| -0.5 + 4.0 * t - 2.25 * t * t + 0.8 * t.powi(3);
        let a = |t: f64| 4.0 - 4.5 * t + 2.4 * t * t;
        let st = |t: f64| State {
            t,
            x: x(t),
            v: v(t),
            a: a(t),
        };
        let (p, q) = (st(0.4), st(1.3));
        let mut out = st(0.0);
        for i in 0..=10 {
            let t = 0.4 + 0.09 * i as f64;
            quartic(&p, &q, t, &mut out);
            assert_eq!(out.t, t);
            assert!((out.x - x(t)).abs() < 1e-14, "x at {t}");
            assert!((out.v - v(t)).abs() < 1e-13, "v at {t}");
            assert!((out.a - a(t)).abs() < 1e-12, "a at {t}");
        }
    }
}
