//! The stiff adaptive method [`Esdirk43`]: Kennedy and Carpenter's `ESDIRK4(3)6L[2]SA`
//! on `M x'' + C x' + K x = f(t)`, its workspace, error estimate, controller and dense
//! output, stepped by the shared adaptive driver (`adaptive.rs`).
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
//! The system is linear, so each stage is one solve with the factor: there is no Newton
//! iteration to converge.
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

use super::adaptive::{HalfStable, Stepper, solve_adaptive};
use super::adaptive_method::{Adaptive, ErrorScale};
use super::dense::hermite;
use super::driver::solve::Solve;
use super::embedded::PairInfo;
use super::output::Recorder;
use super::tableau::combine;
use super::{LinearDynamics, Simulation, State, Stats, axpy};
use crate::error::{Result, VibrationError};
use crate::matrix::{Pencil, SymmetricFactor};
use crate::system::Coordinates;
use crate::{Real, SecondOrderSystem};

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

/// Adaptive `ESDIRK4(3)6L[2]SA` (Kennedy & Carpenter) on a linear system
/// `M x'' + C x' + K x = f(t)` (x in the system's coordinates, t in s): the crate's
/// stiff adaptive method, for models whose highest modes are far above those of
/// interest (a finite-element beam or frame, a chain with a stiff link) and which are
/// to be integrated to a tolerance, with dense output, events and the load's
/// discontinuities, at steps set by accuracy rather than by the stiffest mode.
///
/// The scheme is the implicit part of `ARK4(3)6L[2]SA` (Kennedy & Carpenter, *Additive
/// Runge–Kutta schemes for convection–diffusion–reaction equations*, Appl. Numer. Math.
/// 44, 2003; SUNDIALS' `ARK436L2SA_DIRK_6_3_4`): an explicit first stage and five
/// implicit stages with the same diagonal `γ = 1/4`; order 4 with an embedded solution
/// of order 3, stage order 2, stiffly accurate (the last stage is the solution) and
/// L-stable (`|R(iy)| ≤ 1`, `R(∞) = 0`), so modes far above the step's resolution are
/// damped out in a step, not carried along. Each implicit stage solves one linear
/// system with the matrix `M + γhC + γ²h²K`, symmetric positive definite for the
/// crate's systems; it is factored (scaled Cholesky) once per step size and reused for
/// every stage of every step of that size: the step sizes are kept on a ladder
/// `2^{k/4}` s and the factors of the last few rungs kept, so a run factors a few
/// dozen times in thousands of steps ([`Stats::factorizations`],
/// [`Stats::linear_solves`]). A step costs five load evaluations and six solves.
///
/// Why this scheme: TR-BDF2 has the same one-real-matrix structure but order 2, so its
/// steps for a tolerance `tol` shrink as `tol^{1/2}` rather than `tol^{1/4}`; Radau
/// IIA(5) (order 5, stage order 3) needs a real and a complex `n × n` factorisation per
/// step size, the complex one neither Hermitian nor positive definite.
///
/// The settings are those of every [`Adaptive`] method: relative and absolute
/// tolerances (the error of a step measured as for
/// [`DormandPrince54`](super::DormandPrince54), on the `2n` displacements and
/// velocities, after the stiff modes' part of the estimate is filtered out as in
/// Hairer's Radau5), step bounds, an initial step and a step budget. Steps end on the
/// load's declared discontinuities and restart after its jumps. Between steps the
/// dense output is the quintic Hermite interpolant of the step's ends (the quartic,
/// without the start's acceleration, on a step that starts from an acceleration the
/// method did not produce: the first one and a restart after a jump); its
/// acceleration is the interpolant's, not `a(t, x, v)` of the interpolated state, which
/// the stiffest mode's `ω²` would multiply the interpolation error by. Runs through
/// [`Simulation::run`](super::Simulation::run) on a [`LinearDynamics`] (the dynamics
/// of a system under a load).
///
/// # Examples
///
/// A slow mode (ω ≈ 10 rad/s) and a stiff, well-damped one (a 10 g mass on 1e8 N/m,
/// ω ≈ 1e5 rad/s), under a step load: an explicit method is held to steps of about
/// 1e-5 s by the stiff mode; this one follows the slow mode.
///
/// ```
/// use vibration::forcing::AtDof;
/// use vibration::integrate::{Esdirk43, Output, Simulation, StateTransition};
/// use vibration::prelude::*;
/// let links = [
///     ChainLink { mass: 1.0, stiffness: 100.0, damping: 0.2 },
///     ChainLink { mass: 0.01, stiffness: 1e8, damping: 1e3 },
/// ];
/// let chain = MdofSystem::chain(&links)?;
/// let f = AtDof::new(2, 1, Step::constant(10.0)?)?; // 10 N on the small mass
/// let mut sim = Simulation::new(&chain, &f).span(0.0, 2.0)?;
/// let times = [0.5, 1.0, 1.5, 2.0];
/// let run = sim.run(&Esdirk43::new(1e-8, 1e-11)?, Output::at(&times))?;
/// let exact = sim.run(&StateTransition::zero_order_hold().with_step(1e-3), Output::at(&times))?;
/// for (x, e) in run.displacements().iter().zip(exact.displacements()) {
///     assert!((x - e).norm() < 1e-7); // m, of a swing up to 0.25 m
/// }
/// let st = run.stats();
/// assert!(st.steps < 2_000 && st.factorizations < 50); // 2 s at 1e-5 s would be 200,000
/// # Ok::<(), vibration::VibrationError>(())
/// ```
pub type Esdirk43<T> = Adaptive<T, Esdirk436>;

/// The `ESDIRK4(3)6L[2]SA` pair of [`Esdirk43`]: six stages, order 4 (3), L-stable,
/// stiffly accurate. Its stability region holds the whole left half-plane: no stable
/// step ([`Stats::stability_limited`] is 0).
///
/// # Examples
///
/// ```
/// use vibration::integrate::Esdirk436;
/// let info = Esdirk436::default().info();
/// assert_eq!((info.name, info.order, info.embedded_orders), ("ESDIRK4(3)6L[2]SA", 4, &[3][..]));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Esdirk436 {
    /// Hairer's filter `(I − γhJ)⁻¹` on the error estimate (on outside this module's
    /// tests).
    filter: bool,
}

impl Default for Esdirk436 {
    fn default() -> Self {
        Self { filter: true }
    }
}

impl Esdirk436 {
    /// What the pair is and what it costs: order 4 (3), five new load evaluations a
    /// step and a rejection (stages 2 to 6; the first is the last of the step before),
    /// none for dense output.
    pub fn info(&self) -> PairInfo {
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
}

impl<T: Real, D: LinearDynamics<T>> Stepper<T, D> for Esdirk436 {
    type Ws = EsdirkWorkspace<T, D::Coords>;
    fn pair_info(&self) -> PairInfo {
        self.info()
    }
    fn make_workspace(&self, m: &Adaptive<T, Self>, d: &D) -> Result<Self::Ws> {
        m.scale().check(d.dof())?;
        EsdirkWorkspace::new(d, self.filter)
    }
    fn first_step(&self, m: &Adaptive<T, Self>, d: &mut D, s: &State<T, D::Coords>, cap: T) -> T {
        let h = match m.h_initial {
            Some(h) => h,
            None => super::embedded::initial_step(&m.scale(), 5, d, s, cap),
        };
        h.max(m.h_min).min(m.h_max).min(cap)
    }
    fn try_step(
        &self,
        m: &Adaptive<T, Self>,
        d: &mut D,
        ws: &mut Self::Ws,
        s: &State<T, D::Coords>,
        h: T,
        t_end: T,
    ) -> Result<T> {
        ws.attempt(d, s, h, t_end, &m.scale())
    }
    fn take_step(&self, d: &mut D, ws: &mut Self::Ws, s: &mut State<T, D::Coords>, h: T, t_end: T) {
        ws.accept(d, s, h, t_end)
    }
    fn propose(&self, ws: &mut Self::Ws, h: T, err: T, accepted: bool) -> T {
        ws.next_step(h, err, accepted)
    }
    fn interpolate(
        &self,
        d: &mut D,
        ws: &mut Self::Ws,
        end: &State<T, D::Coords>,
        t: T,
        out: &mut State<T, D::Coords>,
        with_a: bool,
    ) -> usize {
        let _ = (d, with_a);
        ws.dense(end, t, out);
        0
    }
    fn half_stable(&self, d: &D) -> HalfStable<T> {
        let _ = d;
        HalfStable::none()
    }
    fn limited(&self, limit: &mut HalfStable<T>, h: T) -> bool {
        let _ = (limit, h);
        false
    }
    fn count(&self, ws: &Self::Ws, stats: &mut Stats) {
        stats.factorizations += ws.factorizations;
        stats.linear_solves += ws.solves;
    }
}

impl<T: Real, D: LinearDynamics<T>> Solve<T, D> for Adaptive<T, Esdirk436> {
    fn solve(
        &self,
        sim: &mut Simulation<'_, T, D>,
        rec: &mut Recorder<'_, T, D::Coords>,
    ) -> Result<Stats> {
        solve_adaptive(self, sim, rec)
    }
}

/// The system's matrices, the factors of `M + γhC + γ²h²K` for the last steps used,
/// the stages of the current step and the controller's memory. Allocates in
/// [`new`](Self::new) and at a factorisation, not per step.
#[derive(Debug, Clone)]
pub(crate) struct EsdirkWorkspace<T: Real, C> {
    /// `M`, `C`, `K` in the storage of their sum.
    pencil: Pencil<T>,
    /// Factors not yet in use (with `factors`, as many as are kept), made with the
    /// workspace so that no factorisation allocates.
    spare: Vec<SymmetricFactor<T>>,
    /// The factors of the last steps, most recently used first.
    factors: Vec<(T, SymmetricFactor<T>)>,
    factorizations: usize,
    /// Solves with a factor (the stages' and the error filter's).
    solves: usize,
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
    /// The step and the rounding part of the estimate of the last rejection of the
    /// current step whose estimate was mostly rounding.
    noisy: Option<(T, T)>,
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
    pub(crate) fn new<D: LinearDynamics<T, Coords = C>>(d: &D, filter: bool) -> Result<Self> {
        let sys = d.system();
        let z = d.zero_coords();
        let six = || core::array::from_fn(|_| z.clone());
        let state = || State {
            t: T::zero(),
            x: z.clone(),
            v: z.clone(),
            a: z.clone(),
        };
        let mut pencil = Pencil::new(
            &*sys.mass_storage()?,
            &*sys.damping_storage()?,
            &*sys.stiffness_storage()?,
        )?;
        // The factors are made in the storage of M + C + K, M's own to begin with.
        let first = pencil.factor(T::one(), T::zero(), T::zero(), "mass matrix")?;
        let cache = (CACHE_ENTRIES / first.stored_entries().max(1)).clamp(2, MAX_CACHED);
        Ok(Self {
            spare: vec![first; cache],
            pencil,
            factors: Vec::with_capacity(cache),
            factorizations: 0,
            solves: 0,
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
            noisy: None,
            h_acc: T::zero(),
            err_acc: T::one(),
            accepted: 0,
            rejected_last: false,
        })
    }

    /// Factors `M + γhC + γ²h²K` for the step `h`, in a spare factor or in that of the
    /// least recently used step once `cache` are kept (no allocation).
    fn refactor(&mut self, h: T) -> Result<()> {
        let mut f = match self.spare.pop() {
            Some(f) => f,
            None => match self.factors.pop() {
                Some((_, f)) => f,
                None => {
                    return Err(VibrationError::NotPositiveDefinite {
                        name: "ESDIRK iteration matrix",
                    });
                }
            },
        };
        let gh = T::lit(GAMMA) * h;
        self.pencil
            .refactor(T::one(), gh, gh * gh, &mut f, "ESDIRK iteration matrix")?;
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
            self.solves += 1;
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
            let sys = d.system();
            filter(
                sys,
                factor,
                gh,
                (&mut self.xh, &mut self.vh),
                (&mut self.r, &mut self.tmp),
            );
            self.solves += 1;
        }
        let err = self.norm(s, scale);
        if !err.finite() {
            return Ok(T::lit(f64::INFINITY));
        }
        if err > T::one() {
            // A rejection: how much of the estimate is rounding. The last stage's
            // residual f − M A₆ − C V₆ − K X₆ in working precision is the rounding of
            // its solve (algebraically zero); through the factor it is the noise of a
            // stage's acceleration, and `h Σ |bⱼ − b̂ⱼ|` times that (`γh` times more for
            // the displacements), filtered as the estimate is, bounds the estimate's
            // share of it.
            d.load(t_end, &mut self.r);
            let sys = d.system();
            sys.mul_mass(&self.acc[5], &mut self.tmp);
            axpy(self.r.as_mut_slice(), -T::one(), self.tmp.as_slice());
            if self.damped {
                sys.mul_damping(&self.vs[5], &mut self.tmp);
                axpy(self.r.as_mut_slice(), -T::one(), self.tmp.as_slice());
            }
            sys.mul_stiffness(&self.x_end, &mut self.tmp);
            axpy(self.r.as_mut_slice(), -T::one(), self.tmp.as_slice());
            factor.solve(self.r.as_mut_slice());
            self.solves += 1;
            let weight = h * T::lit(E.iter().map(|e| e.abs()).sum::<f64>());
            let (nx, nv, r) = (
                self.xh.as_mut_slice(),
                self.vh.as_mut_slice(),
                self.r.as_slice(),
            );
            for j in 0..n {
                nv[j] = weight * r[j].abs();
                nx[j] = gh * nv[j];
            }
            if self.filter {
                filter(
                    sys,
                    factor,
                    gh,
                    (&mut self.xh, &mut self.vh),
                    (&mut self.r, &mut self.tmp),
                );
                self.solves += 1;
            }
            let noise = self.norm(s, scale);
            if noise.partial_cmp(&(T::lit(0.5) * err)) == Some(core::cmp::Ordering::Less) {
                self.noisy = None;
            } else {
                // Rounding is half the estimate or more. Shrinking the step reduces it
                // on the modes the step resolves; on the stiff ones the filter's
                // `1/|γhλ|` makes it grow instead: rounding that did not fall with the
                // step since the last rejection of this step will not.
                if let Some((h_prev, noise_prev)) = self.noisy
                    && h < h_prev
                    && noise >= noise_prev
                {
                    return Err(VibrationError::ToleranceBelowRounding {
                        t: s.t.to_f64(),
                        h: h.to_f64(),
                    });
                }
                self.noisy = Some((h, noise));
            }
        }
        Ok(err)
    }

    /// The scaled RMS norm of `(xh, vh)` for a step from `s` to the candidate end.
    fn norm(&self, s: &State<T, C>, scale: &ErrorScale<'_, T>) -> T {
        let n = s.x.as_slice().len();
        let (px, pv) = (self.xh.as_slice(), self.vh.as_slice());
        let mut sum = T::zero();
        scale.for_each(0, s.x.as_slice(), self.x_end.as_slice(), |j, w| {
            sum += (px[j] * w) * (px[j] * w)
        });
        scale.for_each(n, s.v.as_slice(), self.vs[5].as_slice(), |j, w| {
            sum += (pv[j] * w) * (pv[j] * w)
        });
        (sum / T::lit((2 * n) as f64)).sqrt()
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
        self.noisy = None;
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
    /// it, into `out` (`t`, `x`, `v` and the interpolant's `a`): the quintic Hermite
    /// interpolant of the two ends, or the quartic without the start's acceleration for
    /// a step that started from one this method did not produce (see the module docs).
    /// The end's acceleration is the step's own (`end.a` may hold the value after a
    /// jump).
    pub(crate) fn dense(&mut self, end: &State<T, C>, t: T, out: &mut State<T, C>) {
        self.end.t = end.t;
        interpolate(&self.start, &self.end, self.smooth_start, t, out);
    }
}

/// Hairer's filter on the estimate `(ex, ev)`: `(M + γhC + γ²h²K) p_v = M e_v − γh K e_x`,
/// `p_x = e_x + γh p_v`, in place (one solve with `factor`; `r`, `tmp` scratch).
fn filter<T: Real, S: SecondOrderSystem<T>>(
    sys: &S,
    factor: &SymmetricFactor<T>,
    gh: T,
    (ex, ev): (&mut S::Coords, &mut S::Coords),
    (r, tmp): (&mut S::Coords, &mut S::Coords),
) {
    sys.mul_mass(ev, r);
    sys.mul_stiffness(ex, tmp);
    axpy(r.as_mut_slice(), -gh, tmp.as_slice());
    factor.solve(r.as_mut_slice());
    let r = r.as_slice();
    ev.as_mut_slice().copy_from_slice(r);
    axpy(ex.as_mut_slice(), gh, r);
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

    use crate::forcing::{AtDof, Harmonic, Load, Step};
    use crate::integrate::{Forced, Output, Simulation, StateTransition};
    use crate::{ChainLink, MassSpringDamper, MdofSystem};
    use nalgebra::DVector;

    /// `n` fixed steps of `h` by hand on the grid `k h` (each step's end stage at the
    /// grid time, as the driver hands a step's end on) of the damped oscillator of the
    /// integrator tests under its harmonic load, from `x = 0.1`; every step accepted.
    /// Returns the end, the workspace, and (for dense output) the states after each step.
    fn fixed_steps<T: Real>(h: T, n: usize) -> (State<T, T>, usize, Vec<f64>) {
        let s = MassSpringDamper::new(T::one(), T::lit(0.4), T::lit(25.0)).unwrap();
        let f = Harmonic::cosine(T::lit(2.0), T::lit(4.5)).unwrap();
        let mut d = Forced::new(&s, &f).unwrap();
        let m = Esdirk43::new(T::lit(1e-4), T::lit(1e-4)).unwrap();
        let mut ws = EsdirkWorkspace::new(&d, true).unwrap();
        let mut st = State {
            t: T::zero(),
            x: T::lit(0.1),
            v: T::zero(),
            a: T::zero(),
        };
        crate::integrate::Dynamics::acceleration(&mut d, st.t, &st.x, &st.v, &mut st.a);
        let mut dense = Vec::new();
        for k in 0..n {
            let t1 = T::lit((k + 1) as f64) * h;
            ws.attempt(&mut d, &st, h, t1, &m.scale()).unwrap();
            ws.accept(&mut d, &mut st, h, t1);
            st.t = t1;
            // The dense output at 0.37 of the step.
            let mut out = st.clone();
            ws.dense(&st, t1 - T::lit(0.63) * h, &mut out);
            dense.push(out.x.to_f64());
            dense.push(out.v.to_f64());
        }
        (st, ws.factorizations, dense)
    }

    /// The state at `t` of the oscillator from `x = 0.1` under the harmonic load, by exact
    /// stepping with the harmonic hold (exact for it, to rounding).
    fn exact_at(s: &MassSpringDamper<f64>, f: Harmonic<f64>, t: f64) -> State<f64, f64> {
        let hold = StateTransition::harmonic_hold(4.5).unwrap();
        let run = Simulation::new(s, &f)
            .initial(0.1, 0.0)
            .span(0.0, t)
            .unwrap()
            .run(&hold.with_step(1e-3), Output::at(&[t]))
            .unwrap();
        run.last().unwrap()
    }

    /// The error at 5 s of fixed steps `h` against the f64 exact solution: `x`, and `x` and
    /// `v/5` together; one factorisation for the whole run.
    fn fixed_step_error<T: Real>(h: T) -> (f64, f64) {
        let s64 = MassSpringDamper::new(1.0, 0.4, 25.0).unwrap();
        let f64_ = Harmonic::cosine(2.0, 4.5).unwrap();
        let exact = exact_at(&s64, f64_, 5.0);
        let n = (5.0 / h.to_f64()).round() as usize;
        let (st, factorizations, _) = fixed_steps(h, n);
        assert_eq!(factorizations, 1);
        let ex = (st.x.to_f64() - exact.x).abs();
        (ex, ex.max((st.v.to_f64() - exact.v).abs() / 5.0))
    }

    /// At fixed steps the error at the end falls as `h⁴`: halving divides it by 16 (the
    /// observed order within 0.1 of 4 once `ω h ≤ 0.25`); in f32 within 0.2 of 4 over one
    /// halving, 0.1 → 0.05 s (x errors 1e-4 → 6e-6, far above the f32 floor of about
    /// 5e-7 that the smaller steps reach).
    #[test]
    fn fourth_order_at_fixed_steps() {
        let e: Vec<f64> = [0.05, 0.025, 0.0125, 0.00625]
            .iter()
            .map(|&h| fixed_step_error(h).1)
            .collect();
        for w in e.windows(2) {
            let order = (w[0] / w[1]).log2();
            assert!((order - 4.0).abs() < 0.1, "{order}: {e:?}");
        }
        let (e1, e2) = (fixed_step_error(0.1_f32).0, fixed_step_error(0.05_f32).0);
        let order = (e1 / e2).log2();
        assert!((order - 4.0).abs() < 0.2, "f32: {order} ({e1:e} → {e2:e})");
    }

    /// The dense output inside a step from an exact state: `x` has the local error of
    /// the step's end, `O(h⁵)` (halving `h` divides it by 32 or more: observed order ≥
    /// 4.9), `v` one order less, `O(h⁴)` (the derivative of an interpolant through ends
    /// that carry the step's `O(h⁵)` error: observed ≥ 3.9), both below the global error
    /// `O(h⁴)`. The first step (the quartic interpolant, without the start's
    /// acceleration) and the second (the quintic) alike.
    #[test]
    fn dense_output_has_the_local_order() {
        let s = MassSpringDamper::new(1.0, 0.4, 25.0).unwrap();
        let f = Harmonic::cosine(2.0, 4.5).unwrap();
        let err = |h: f64, k: usize| {
            let (_, _, dense) = fixed_steps(h, 2);
            let e = exact_at(&s, f, (k as f64 + 0.37) * h);
            ((dense[2 * k] - e.x).abs(), (dense[2 * k + 1] - e.v).abs())
        };
        for k in [0, 1] {
            let e: Vec<(f64, f64)> = [0.02, 0.01, 0.005].iter().map(|&h| err(h, k)).collect();
            for w in e.windows(2) {
                let (px, pv) = ((w[0].0 / w[1].0).log2(), (w[0].1 / w[1].1).log2());
                assert!(px > 4.9 && pv > 3.9, "step {}: {px} {pv}", k + 1);
            }
        }
    }

    /// The stiff two-mode chain of `tests/suite/integrate/stiff.rs`: a slow mode (ω ≈ 10
    /// rad/s) swinging at 0.1 m and a stiff, well-damped one (1e8 N/m to 10 g, ω ≈ 1e5
    /// rad/s); at 0.5 s a pair of opposite forces of 1000 N across the stiff spring
    /// switches on (its rest length changes by 1e-5 m, 100 times the tolerance there).
    fn two_mode() -> (MdofSystem<f64>, impl Load<f64>) {
        let links = [
            ChainLink {
                mass: 1.0,
                stiffness: 100.0,
                damping: 0.2,
            },
            ChainLink {
                mass: 1e-2,
                stiffness: 1e8,
                damping: 1e3,
            },
        ];
        let f = AtDof::new(2, 1, Step::new(1e3, 0.5).unwrap())
            .unwrap()
            .plus(AtDof::new(2, 0, Step::new(-1e3, 0.5).unwrap()).unwrap());
        (MdofSystem::chain(&links).unwrap(), f)
    }

    /// The filter is what lets the step go on over the stiff mode's transient: the
    /// unfiltered estimate of the first step after the jump is about `0.15 |Δ|` in that
    /// mode (`R̂(∞) = −3/20`) for the jump `Δ` of its rest length, the filtered one about
    /// `0.6 |Δ|/|hλ|`. At rtol 1e-4 filtered the run steps over the jump with no more
    /// than two rejections and steps in (0.5, 0.6) s; unfiltered it resolves the
    /// transient with a dozen rejected and as many more steps. Both within 50 rtol of
    /// exact stepping on a 1 ms grid (x and v/10, relative to the 0.1 m amplitude).
    #[test]
    fn the_error_filter_steps_over_stiff_transients() {
        let (sys, f) = two_mode();
        let x0 = DVector::from_element(2, 0.1);
        let mut sim = Simulation::new(&sys, &f)
            .initial(x0, DVector::zeros(2))
            .span(0.0, 1.0)
            .unwrap();
        let grid: Vec<f64> = (0..=1000).map(|k| k as f64 * 1e-3).collect();
        let exact = sim
            .run(
                &StateTransition::zero_order_hold().with_step(1e-4),
                Output::at(&grid),
            )
            .unwrap();
        let rtol = 1e-4;
        let filtered = Esdirk43::new(rtol, rtol * 1e-3).unwrap();
        let mut unfiltered = filtered.clone();
        unfiltered.pair.filter = false;
        let mut counts = Vec::new();
        for m in [&filtered, &unfiltered] {
            let out = sim.run(m, Output::at(&grid)).unwrap();
            let mut worst = 0.0_f64;
            for i in 0..out.len() {
                let (x, v) = (&out.displacements()[i], &out.velocities()[i]);
                let (ex, ev) = (&exact.displacements()[i], &exact.velocities()[i]);
                worst = worst.max((x - ex).amax()).max((v - ev).amax() / 10.0);
            }
            assert!(worst / 0.1 < 50.0 * rtol, "{}", worst / 0.1);
            let ends = sim.run(m, Output::steps()).unwrap();
            let after = ends.times().iter().filter(|&&t| t > 0.5 && t < 0.6).count();
            counts.push((after, ends.stats().rejected));
        }
        let [(on_after, on_rej), (off_after, off_rej)] = counts[..] else {
            unreachable!()
        };
        assert!(on_after <= 2 && on_rej <= 2, "{counts:?}");
        assert!(off_after >= 10 && off_rej >= 10, "{counts:?}");
    }
}
