//! The Dormand–Prince 5(4) pair (Hairer's DOPRI5) with its continuous extension.

use super::embedded::{EmbeddedPair, PairInfo, combine, sealed};
use super::{Adaptive, Dynamics, State};
use crate::Real;
use crate::numerics::coarse;
use crate::system::Coordinates;

/// Adaptive Dormand–Prince 5(4) (Hairer's DOPRI5) on the first-order form
/// `(x, v)' = (v, a(t, x, v))`: seven stages, the last one the first of the next step
/// (FSAL), a fourth-order embedded solution for the error estimate, PI step-size
/// control, automatic initial step, and a fourth-order continuous extension for output
/// and events between steps.
///
/// The error of a step is the RMS over all `2n` components of
/// `errᵢ / (atolᵢ + rtol · max(|yᵢ|, |ŷᵢ|))`; a step is accepted when it is ≤ 1. The
/// step then changes by `0.9 · err^{−0.17} · err_prev^{0.04}` (clamped to [0.2, 10]),
/// Gustafsson's PI controller as in DOPRI5, with the factor's powers computed to 0.3 %
/// (a coarse log₂ and exp₂, not libm's: for one degree of freedom those were 18 % of the
/// run; the step sequence differs from DOPRI5's by a fraction of a percent, 9,331 steps
/// instead of 9,296 on the crate's benchmark problem at 1e-8, with a slightly smaller
/// error). Steps end exactly at the load's declared
/// discontinuities ([`Load::next_discontinuity`](crate::forcing::Load::next_discontinuity)),
/// so a step load or the end of a bump costs no rejected steps, and restart (the
/// acceleration evaluated after it) only at a jump
/// ([`Load::next_jump`](crate::forcing::Load::next_jump)), not at a kink.
///
/// The settings (tolerances, step bounds, budget) are those of every [`Adaptive`]
/// method; the pair is [`Dopri5`]. Runs through
/// [`Simulation::run`](super::Simulation::run).
///
/// # Examples
///
/// ```
/// use vibration::integrate::{DormandPrince54, Output, Simulation};
/// use vibration::prelude::*;
/// let s = MassSpringDamper::new(1.0, 0.4, 25.0)?;
/// let f = Harmonic::cosine(2.0, 4.5)?;
/// let dp = DormandPrince54::new(1e-10, 1e-10)?;
/// let run = Simulation::new(&s, &f).initial(0.1, 0.0).span(0.0, 20.0)?.run(&dp, Output::steps())?;
/// let exact = s.harmonic_response(f, 0.1, 0.0)?.at(20.0)?.x;
/// assert!((run.last().unwrap().x - exact).abs() < 1e-9);
/// assert!(run.stats().steps < 3000);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
pub type DormandPrince54<T> = Adaptive<T, Dopri5>;

/// The Dormand–Prince 5(4) pair of Hairer's DOPRI5: the [`EmbeddedPair`] of
/// [`DormandPrince54`].
///
/// # Examples
///
/// ```
/// use vibration::integrate::{Dopri5, EmbeddedPair};
/// assert_eq!(EmbeddedPair::<f64>::info(&Dopri5).name, "DOPRI5");
/// ```
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Hash)]
pub struct Dopri5;

impl sealed::Sealed for Dopri5 {}

/// `log₂ 1e-4`: DOPRI5's floor of the previous error.
const LG_1E_4: f64 = -13.287_712_379_549_449;

// Hairer's DOPRI5 coefficients.
const C: [f64; 7] = [0.0, 0.2, 0.3, 0.8, 8.0 / 9.0, 1.0, 1.0];
const A: [[f64; 6]; 7] = [
    [0.0; 6],
    [0.2, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [
        19372.0 / 6561.0,
        -25360.0 / 2187.0,
        64448.0 / 6561.0,
        -212.0 / 729.0,
        0.0,
        0.0,
    ],
    [
        9017.0 / 3168.0,
        -355.0 / 33.0,
        46732.0 / 5247.0,
        49.0 / 176.0,
        -5103.0 / 18656.0,
        0.0,
    ],
    [
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ],
];
const E: [f64; 7] = [
    71.0 / 57600.0,
    0.0,
    -71.0 / 16695.0,
    71.0 / 1920.0,
    -17253.0 / 339200.0,
    22.0 / 525.0,
    -1.0 / 40.0,
];
const D: [f64; 7] = [
    -12715105075.0 / 11282082432.0,
    0.0,
    87487479700.0 / 32700410799.0,
    -10690763975.0 / 1880347072.0,
    701980252875.0 / 199316789632.0,
    -1453857185.0 / 822651844.0,
    69997945.0 / 29380423.0,
];

/// The stages of the current step, the controller's memory and the dense output.
#[derive(Debug, Clone)]
pub struct Dopri5Workspace<T, C> {
    kx: [C; 7],
    kv: [C; 7],
    xs: C,
    vs: C,
    /// The candidate end; after [`EmbeddedPair::accept`], the start of the step.
    xn: C,
    vn: C,
    /// Dense output: `y(θ) = r₁ + θ(r₂ + (1−θ)(r₃ + θ(r₄ + (1−θ) r₅)))`, x then v.
    rx: [C; 5],
    rv: [C; 5],
    dense_ready: bool,
    t_old: T,
    h_old: T,
    /// `log₂ max(err_prev, 1e-4)` (coarse).
    lg_err_prev: T,
}

impl<T: Real> EmbeddedPair<T> for Dopri5 {
    type Workspace<C: Coordinates<T>> = Dopri5Workspace<T, C>;

    /// From the stability polynomial of the six stages (row 7 of `A` holds the
    /// weights): `c h ≤ 3.307` on the real axis, `ω h ≤ 0.997` on an undamped mode
    /// (the region leaves the imaginary axis there).
    fn stable_step(&self, omega: T, damping_rate: T) -> Option<T> {
        let p = super::stability::explicit_polynomial(6, |i, j| A[i][j], |j| A[6][j]);
        super::stability::runge_kutta_step(&p, omega, damping_rate)
    }

    fn info(&self) -> PairInfo {
        PairInfo {
            name: "DOPRI5",
            order: 5,
            embedded_orders: &[4],
            dense_order: 4,
            evaluations_per_step: 6,
            evaluations_per_rejection: 6,
            dense_evaluations: 0,
        }
    }

    fn workspace<D: Dynamics<T>>(
        &self,
        method: &Adaptive<T, Self>,
        d: &D,
    ) -> crate::Result<Dopri5Workspace<T, D::Coords>> {
        method.scale().check(d.dof())?;
        let z = d.zero_coords();
        let seven = || core::array::from_fn(|_| z.clone());
        let five = || core::array::from_fn(|_| z.clone());
        Ok(Dopri5Workspace {
            kx: seven(),
            kv: seven(),
            xs: z.clone(),
            vs: z.clone(),
            xn: z.clone(),
            vn: z.clone(),
            rx: five(),
            rv: five(),
            dense_ready: false,
            t_old: T::zero(),
            h_old: T::zero(),
            lg_err_prev: T::lit(LG_1E_4),
        })
    }

    fn attempt<D: Dynamics<T>>(
        &self,
        method: &Adaptive<T, Self>,
        d: &mut D,
        ws: &mut Dopri5Workspace<T, D::Coords>,
        s: &State<T, D::Coords>,
        h: T,
        t_end: T,
    ) -> T {
        let n = s.x.as_slice().len();
        ws.kx[0].as_mut_slice().copy_from_slice(s.v.as_slice());
        ws.kv[0].as_mut_slice().copy_from_slice(s.a.as_slice());
        // One call a stage, each with its row of the tableau as constants (fully
        // unrolled by the compiler).
        stage::<T, D, 1>(d, ws, s, h, t_end);
        stage::<T, D, 2>(d, ws, s, h, t_end);
        stage::<T, D, 3>(d, ws, s, h, t_end);
        stage::<T, D, 4>(d, ws, s, h, t_end);
        stage::<T, D, 5>(d, ws, s, h, t_end);
        stage::<T, D, 6>(d, ws, s, h, t_end);
        ws.xn.as_mut_slice().copy_from_slice(ws.xs.as_slice());
        ws.vn.as_mut_slice().copy_from_slice(ws.vs.as_slice());
        // Error estimate h Σ eⱼ kⱼ, weighted, squared and summed.
        let e = |k: &[D::Coords; 7], i: usize| h * combine(&E, k, i);
        let scale = method.scale();
        let mut sum = T::zero();
        scale.for_each(0, s.x.as_slice(), ws.xn.as_slice(), |i, w| {
            let r = e(&ws.kx, i) * w;
            sum += r * r;
        });
        scale.for_each(n, s.v.as_slice(), ws.vn.as_slice(), |i, w| {
            let r = e(&ws.kv, i) * w;
            sum += r * r;
        });
        // The squared RMS norm: `err² ≤ 1` accepts the same steps as `err ≤ 1`, and the
        // controller takes half its logarithm; a square root less on the critical path
        // (2 % of the run's time).
        let err = sum * T::lit(0.5 / n as f64);
        if err.finite() {
            err
        } else {
            T::lit(f64::INFINITY)
        }
    }

    fn accept<D: Dynamics<T>>(
        &self,
        _d: &mut D,
        ws: &mut Dopri5Workspace<T, D::Coords>,
        s: &mut State<T, D::Coords>,
        h: T,
        _t_end: T,
    ) {
        // The end becomes the state, the start stays in xn, vn for the dense output.
        core::mem::swap(&mut s.x, &mut ws.xn);
        core::mem::swap(&mut s.v, &mut ws.vn);
        s.a.as_mut_slice().copy_from_slice(ws.kv[6].as_slice());
        ws.t_old = s.t;
        ws.h_old = h;
        ws.dense_ready = false;
    }

    /// Gustafsson's PI controller as DOPRI5: `h · 0.9 · err^{−0.17} · err_prev^{0.04}`,
    /// the powers to 0.3 % (`err` comes squared from [`attempt`](EmbeddedPair::attempt));
    /// for a rejected step (err > 1), a smaller one without the integral term.
    fn next_step<C: Coordinates<T>>(
        &self,
        ws: &mut Dopri5Workspace<T, C>,
        h: T,
        err: T,
        accepted: bool,
    ) -> T {
        // The new step is on the critical path of the whole run (every stage of the
        // next step waits for it): h times `0.9 · err^{−0.17} · err_prev^{0.04}`,
        // clamped to [0.2, 10] (DOPRI5's `h / clamp(err^{0.17} err_prev^{−0.04} / 0.9,
        // 0.1, 5)`), formed without a division and with a coarse log₂ and exp₂
        // (`numerics::coarse`: the factor to 0.3 %, where libm's `ln` and `exp` were
        // 18 % of a one-DOF run). `err` is the squared norm; both are floored as
        // DOPRI5 does (err at 1e-10, err_prev at 1e-4).
        let lg_e = 0.5 * coarse::log2(err.to_f64().max(1e-20));
        let factor = if accepted {
            let g = 0.9 * coarse::exp2(0.04 * ws.lg_err_prev.to_f64() - 0.17 * lg_e);
            ws.lg_err_prev = T::lit(lg_e.max(LG_1E_4));
            g.clamp(0.2, 10.0)
        } else {
            (0.9 * coarse::exp2(-0.17 * lg_e)).max(0.2)
        };
        h * T::lit(factor)
    }

    fn dense<D: Dynamics<T>>(
        &self,
        _d: &mut D,
        ws: &mut Dopri5Workspace<T, D::Coords>,
        end: &State<T, D::Coords>,
        t: T,
        x: &mut D::Coords,
        v: &mut D::Coords,
    ) {
        if !ws.dense_ready {
            let h = ws.h_old;
            fill(&ws.kx, &mut ws.rx, ws.xn.as_slice(), end.x.as_slice(), h);
            fill(&ws.kv, &mut ws.rv, ws.vn.as_slice(), end.v.as_slice(), h);
            ws.dense_ready = true;
        }
        let th = (t - ws.t_old) / ws.h_old;
        let th1 = T::one() - th;
        let eval = |r: &[D::Coords; 5], i: usize| {
            let r = |k: usize| r[k].as_slice()[i];
            r(0) + th * (r(1) + th1 * (r(2) + th * (r(3) + th1 * r(4))))
        };
        for i in 0..x.as_slice().len() {
            x.as_mut_slice()[i] = eval(&ws.rx, i);
            v.as_mut_slice()[i] = eval(&ws.rv, i);
        }
    }

    fn dense_evaluations_made<C: Coordinates<T>>(&self, _ws: &Dopri5Workspace<T, C>) -> usize {
        0
    }
}

/// Hairer's `rcont` for one half of the state.
fn fill<T: Real, C: Coordinates<T>>(k: &[C; 7], r: &mut [C; 5], y0: &[T], y1: &[T], h: T) {
    for i in 0..y0.len() {
        let ydiff = y1[i] - y0[i];
        let bspl = h * k[0].as_slice()[i] - ydiff;
        let dsum = combine(&D, k, i);
        r[0].as_mut_slice()[i] = y0[i];
        r[1].as_mut_slice()[i] = ydiff;
        r[2].as_mut_slice()[i] = bspl;
        r[3].as_mut_slice()[i] = ydiff - h * k[6].as_slice()[i] - bspl;
        r[4].as_mut_slice()[i] = h * dsum;
    }
}

/// Stage `S` of a step: `y_S = y + h Σ_{j<S} a_{Sj} k_j`, `k_S = (v_S, a(t + c_S h, y_S))`,
/// the stages with `c = 1` (S ≥ 5) at `t_end`.
#[inline(always)]
fn stage<T: Real, D: Dynamics<T>, const S: usize>(
    d: &mut D,
    ws: &mut Dopri5Workspace<T, D::Coords>,
    s: &State<T, D::Coords>,
    h: T,
    t_end: T,
) {
    {
        let (x, v) = (s.x.as_slice(), s.v.as_slice());
        let (xs, vs) = (ws.xs.as_mut_slice(), ws.vs.as_mut_slice());
        for i in 0..x.len() {
            xs[i] = x[i] + h * combine(&A[S][..S], &ws.kx, i);
            vs[i] = v[i] + h * combine(&A[S][..S], &ws.kv, i);
        }
    }
    ws.kx[S].as_mut_slice().copy_from_slice(ws.vs.as_slice());
    let ts = if S >= 5 {
        t_end
    } else {
        s.t + T::lit(C[S]) * h
    };
    d.acceleration(ts, &ws.xs, &ws.vs, &mut ws.kv[S]);
}
