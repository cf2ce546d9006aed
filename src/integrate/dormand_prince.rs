//! The adaptive Dormand–Prince 5(4) method with its continuous extension.

use super::{Dynamics, State};
use crate::Real;
use crate::error::{Result, VibrationError};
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
/// Gustafsson's PI controller as in DOPRI5. Steps end exactly at the load's declared
/// discontinuities ([`Load::next_discontinuity`](crate::forcing::Load::next_discontinuity)),
/// so a step load or the end of a bump costs no rejected steps.
///
/// Runs through [`Simulation::run_adaptive`](super::Simulation::run_adaptive) and its
/// siblings.
///
/// # Examples
///
/// ```
/// use vibration::integrate::{DormandPrince54, Simulation};
/// use vibration::prelude::*;
/// let s = MassSpringDamper::new(1.0, 0.4, 25.0)?;
/// let f = Harmonic::cosine(2.0, 4.5)?;
/// let dp = DormandPrince54::new(1e-10, 1e-10)?;
/// let run = Simulation::new(&s, &f).initial(0.1, 0.0).span(0.0, 20.0)?.run_adaptive(&dp)?;
/// let exact = s.harmonic_response(f, 0.1, 0.0)?.at(20.0)?.x;
/// assert!((run.last().x - exact).abs() < 1e-9);
/// assert!(run.stats().steps < 3000);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct DormandPrince54<T> {
    pub(super) rtol: T,
    pub(super) atol: T,
    pub(super) atol_components: Option<Vec<T>>,
    pub(super) h_min: T,
    pub(super) h_max: T,
    pub(super) h_initial: Option<T>,
    pub(super) max_steps: usize,
}

fn tolerance<T: Real>(name: &'static str, value: T) -> Result<T> {
    if value.finite() && value > T::zero() {
        Ok(value)
    } else {
        Err(VibrationError::InvalidTolerance {
            name,
            value: value.to_f64(),
        })
    }
}

impl<T: Real> DormandPrince54<T> {
    /// With relative tolerance `rtol` and absolute tolerance `atol` (in the units of
    /// each coordinate and velocity), no minimum step, no maximum step, an automatic
    /// initial step and a budget of 10⁷ steps.
    ///
    /// # Errors
    ///
    /// [`InvalidTolerance`](VibrationError::InvalidTolerance) for a tolerance ≤ 0, NaN
    /// or infinite.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{integrate::DormandPrince54, VibrationError};
    /// assert!(DormandPrince54::new(1e-8_f64, 1e-8).is_ok());
    /// assert_eq!(
    ///     DormandPrince54::new(0.0_f64, 1e-8),
    ///     Err(VibrationError::InvalidTolerance { name: "rtol", value: 0.0 })
    /// );
    /// ```
    pub fn new(rtol: T, atol: T) -> Result<Self> {
        Ok(Self {
            rtol: tolerance("rtol", rtol)?,
            atol: tolerance("atol", atol)?,
            atol_components: None,
            h_min: T::zero(),
            h_max: T::lit(f64::INFINITY),
            h_initial: None,
            max_steps: 10_000_000,
        })
    }

    /// Returns a copy with one absolute tolerance per component: the `n` displacements
    /// first, then the `n` velocities (`2n` entries).
    ///
    /// # Errors
    ///
    /// [`InvalidTolerance`](VibrationError::InvalidTolerance) for an entry ≤ 0 or NaN
    /// (a run reports [`StateSize`](VibrationError::StateSize) if there are not `2n`).
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::integrate::DormandPrince54;
    /// let dp = DormandPrince54::new(1e-8_f64, 1e-8)?.with_component_atol(vec![1e-10, 1e-6])?;
    /// assert!(DormandPrince54::new(1e-8_f64, 1e-8)?.with_component_atol(vec![-1.0]).is_err());
    /// # let _ = dp;
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn with_component_atol(mut self, atol: Vec<T>) -> Result<Self> {
        for &a in &atol {
            tolerance("atol", a)?;
        }
        self.atol_components = Some(atol);
        Ok(self)
    }

    /// Returns a copy with step bounds: a step below `h_min` (s, ≥ 0) is an error,
    /// none exceeds `h_max` (s, > 0).
    ///
    /// # Errors
    ///
    /// [`InvalidStep`](VibrationError::InvalidStep) for a negative or NaN `h_min`, or
    /// an `h_max` that is not positive or below `h_min`.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::integrate::DormandPrince54;
    /// assert!(DormandPrince54::new(1e-8_f64, 1e-8)?.with_step_bounds(1e-9, 0.1).is_ok());
    /// assert!(DormandPrince54::new(1e-8_f64, 1e-8)?.with_step_bounds(0.2, 0.1).is_err());
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn with_step_bounds(mut self, h_min: T, h_max: T) -> Result<Self> {
        if h_min.partial_cmp(&T::zero()).is_none_or(|o| o.is_lt()) || !h_min.finite() {
            return Err(VibrationError::InvalidStep { h: h_min.to_f64() });
        }
        if h_max.partial_cmp(&T::zero()) != Some(core::cmp::Ordering::Greater) || h_max < h_min {
            return Err(VibrationError::InvalidStep { h: h_max.to_f64() });
        }
        self.h_min = h_min;
        self.h_max = h_max;
        Ok(self)
    }

    /// Returns a copy that starts with step `h` (s) instead of choosing one.
    ///
    /// # Errors
    ///
    /// [`InvalidStep`](VibrationError::InvalidStep) for `h ≤ 0`, NaN or infinite.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::integrate::DormandPrince54;
    /// assert!(DormandPrince54::new(1e-8_f64, 1e-8)?.with_initial_step(-1.0).is_err());
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn with_initial_step(mut self, h: T) -> Result<Self> {
        if !(h.finite() && h > T::zero()) {
            return Err(VibrationError::InvalidStep { h: h.to_f64() });
        }
        self.h_initial = Some(h);
        Ok(self)
    }

    /// Returns a copy with a budget of `n` steps (accepted and rejected).
    ///
    /// ```
    /// use vibration::integrate::{DormandPrince54, Simulation};
    /// use vibration::prelude::*;
    /// let s = MassSpringDamper::new(1.0, 0.4, 25.0)?;
    /// let f = Harmonic::cosine(2.0, 4.5)?;
    /// let dp = DormandPrince54::new(1e-12, 1e-12)?.with_max_steps(10);
    /// let err = Simulation::new(&s, &f).span(0.0, 100.0)?.run_adaptive(&dp).unwrap_err();
    /// assert!(matches!(err, VibrationError::MaxStepsExceeded { steps: 10, .. }));
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn with_max_steps(mut self, n: usize) -> Self {
        self.max_steps = n;
        self
    }
}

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

/// The stages of the current step and its dense-output polynomial.
#[derive(Debug, Clone)]
pub(super) struct Dp5Workspace<T, C> {
    kx: [C; 7],
    kv: [C; 7],
    xs: C,
    vs: C,
    /// Candidate end state.
    pub(super) xn: C,
    pub(super) vn: C,
    /// Dense output: `y(θ) = r₁ + θ(r₂ + (1−θ)(r₃ + θ(r₄ + (1−θ) r₅)))`, x then v.
    rx: [C; 5],
    rv: [C; 5],
    pub(super) t_old: T,
    pub(super) h_old: T,
    pub(super) err_prev: T,
    /// `err_prev^β`.
    pub(super) err_prev_beta: T,
}

impl<T: Real> DormandPrince54<T> {
    pub(super) fn workspace<D: Dynamics<T>>(&self, d: &D) -> Result<Dp5Workspace<T, D::Coords>> {
        if let Some(a) = &self.atol_components
            && a.len() != 2 * d.dof()
        {
            return Err(VibrationError::StateSize {
                expected: 2 * d.dof(),
                got: a.len(),
            });
        }
        let z = d.zero_coords();
        let seven = || core::array::from_fn(|_| z.clone());
        let five = || core::array::from_fn(|_| z.clone());
        Ok(Dp5Workspace {
            kx: seven(),
            kv: seven(),
            xs: z.clone(),
            vs: z.clone(),
            xn: z.clone(),
            vn: z.clone(),
            rx: five(),
            rv: five(),
            t_old: T::zero(),
            h_old: T::zero(),
            err_prev: T::lit(1e-4),
            err_prev_beta: T::lit(1e-4).powf(T::lit(0.04)),
        })
    }

    fn atol_of(&self, i: usize) -> T {
        match &self.atol_components {
            Some(a) => a[i],
            None => self.atol,
        }
    }

    /// Scaled RMS norm of `(ex, ev)` against `y` (and `yn` if given).
    fn norm(&self, ex: &[T], ev: &[T], x: &[T], v: &[T], yn: Option<(&[T], &[T])>) -> T {
        let n = x.len();
        let mut sum = T::zero();
        let mut add = |idx: usize, e: T, y: T, y1: Option<T>| {
            let mag = y1.map_or(y.abs(), |y1| y.abs().max(y1.abs()));
            let r = e / (self.atol_of(idx) + self.rtol * mag);
            sum += r * r;
        };
        for i in 0..n {
            add(i, ex[i], x[i], yn.map(|p| p.0[i]));
            add(n + i, ev[i], v[i], yn.map(|p| p.1[i]));
        }
        (sum / T::lit((2 * n) as f64)).sqrt()
    }

    /// Hairer's initial step.
    pub(super) fn initial_step<D: Dynamics<T>>(
        &self,
        d: &mut D,
        ws: &mut Dp5Workspace<T, D::Coords>,
        s: &State<T, D::Coords>,
        span: T,
    ) -> T {
        if let Some(h) = self.h_initial {
            return h.min(span);
        }
        let (x, v, a) = (s.x.as_slice(), s.v.as_slice(), s.a.as_slice());
        let d0 = self.norm(x, v, x, v, None);
        let d1 = self.norm(v, a, x, v, None);
        let h0 = if d0 < T::lit(1e-5) || d1 < T::lit(1e-5) {
            T::lit(1e-6)
        } else {
            T::lit(0.01) * d0 / d1
        }
        .min(span);
        // One explicit Euler step for the second derivative.
        {
            let (xs, vs) = (ws.xs.as_mut_slice(), ws.vs.as_mut_slice());
            for i in 0..x.len() {
                xs[i] = x[i] + h0 * v[i];
                vs[i] = v[i] + h0 * a[i];
            }
        }
        d.acceleration(s.t + h0, &ws.xs, &ws.vs, &mut ws.kv[1]);
        let mut ex = ws.xn.clone();
        let mut ev = ws.vn.clone();
        for i in 0..x.len() {
            ex.as_mut_slice()[i] = (ws.vs.as_slice()[i] - v[i]) / h0;
            ev.as_mut_slice()[i] = (ws.kv[1].as_slice()[i] - a[i]) / h0;
        }
        let d2 = self.norm(ex.as_slice(), ev.as_slice(), x, v, None);
        let m = d1.max(d2);
        let h1 = if m <= T::lit(1e-15) {
            (h0 * T::lit(1e-3)).max(T::lit(1e-6))
        } else {
            (T::lit(0.01) / m).powf(T::lit(0.2))
        };
        (T::lit(100.0) * h0).min(h1).min(span).min(self.h_max)
    }

    /// Attempts a step of `h` from `s`; returns the error norm. The candidate end state
    /// is left in `ws.xn`, `ws.vn`, its acceleration in `ws.kv[6]`.
    pub(super) fn attempt<D: Dynamics<T>>(
        &self,
        d: &mut D,
        ws: &mut Dp5Workspace<T, D::Coords>,
        s: &State<T, D::Coords>,
        h: T,
    ) -> T {
        let n = s.x.as_slice().len();
        ws.kx[0].as_mut_slice().copy_from_slice(s.v.as_slice());
        ws.kv[0].as_mut_slice().copy_from_slice(s.a.as_slice());
        // One call a stage, each with its row of the tableau as constants (fully
        // unrolled by the compiler).
        stage::<T, D, 1>(d, ws, s, h);
        stage::<T, D, 2>(d, ws, s, h);
        stage::<T, D, 3>(d, ws, s, h);
        stage::<T, D, 4>(d, ws, s, h);
        stage::<T, D, 5>(d, ws, s, h);
        stage::<T, D, 6>(d, ws, s, h);
        ws.xn.as_mut_slice().copy_from_slice(ws.xs.as_slice());
        ws.vn.as_mut_slice().copy_from_slice(ws.vs.as_slice());
        // Error estimate h Σ eⱼ kⱼ, into the stage buffers xs, vs (free now).
        {
            let (ex, ev) = (ws.xs.as_mut_slice(), ws.vs.as_mut_slice());
            for i in 0..n {
                let (mut sx, mut sv) = (T::zero(), T::zero());
                for (j, &ej) in E.iter().enumerate() {
                    if ej != 0.0 {
                        sx += T::lit(ej) * ws.kx[j].as_slice()[i];
                        sv += T::lit(ej) * ws.kv[j].as_slice()[i];
                    }
                }
                ex[i] = h * sx;
                ev[i] = h * sv;
            }
        }
        let err = self.norm(
            ws.xs.as_slice(),
            ws.vs.as_slice(),
            s.x.as_slice(),
            s.v.as_slice(),
            Some((ws.xn.as_slice(), ws.vn.as_slice())),
        );
        if err.finite() {
            err
        } else {
            T::lit(f64::INFINITY)
        }
    }

    /// The next step from the error of this one (Gustafsson's PI, as DOPRI5); for a
    /// rejected step (err > 1), a smaller one without the integral term.
    pub(super) fn next_step<C: Coordinates<T>>(
        &self,
        ws: &mut Dp5Workspace<T, C>,
        h: T,
        err: T,
        accepted: bool,
    ) -> T {
        let (beta, expo) = (T::lit(0.04), T::lit(0.2 - 0.04 * 0.75));
        let safe = T::lit(0.9);
        // err^0.17 and (for the next step) err^0.04 from one logarithm.
        let e = err.max(T::lit(1e-10));
        let fac11 = (expo * e.ln()).exp();
        if accepted {
            let fac = (fac11 / ws.err_prev_beta / safe)
                .max(T::lit(0.1))
                .min(T::lit(5.0));
            ws.err_prev = err.max(T::lit(1e-4));
            ws.err_prev_beta = (beta * ws.err_prev.ln()).exp();
            (h / fac).min(self.h_max)
        } else {
            h / (fac11 / safe).min(T::lit(5.0))
        }
    }

    /// Builds the dense-output coefficients of the accepted step `[t, t + h]` from the
    /// start `(s_x, s_v)` and the candidate end.
    pub(super) fn prepare_dense<C: Coordinates<T>>(
        ws: &mut Dp5Workspace<T, C>,
        s_x: &[T],
        s_v: &[T],
        t: T,
        h: T,
    ) {
        fill(&ws.kx, &mut ws.rx, s_x, ws.xn.as_slice(), h);
        fill(&ws.kv, &mut ws.rv, s_v, ws.vn.as_slice(), h);
        ws.t_old = t;
        ws.h_old = h;
    }

    /// Dense output at `t` in the last accepted step: writes `x(t)`, `v(t)`.
    pub(super) fn dense<C: Coordinates<T>>(ws: &Dp5Workspace<T, C>, t: T, x: &mut C, v: &mut C) {
        let th = (t - ws.t_old) / ws.h_old;
        let th1 = T::one() - th;
        let eval = |r: &[C; 5], i: usize| {
            let r = |k: usize| r[k].as_slice()[i];
            r(0) + th * (r(1) + th1 * (r(2) + th * (r(3) + th1 * r(4))))
        };
        for i in 0..x.as_slice().len() {
            x.as_mut_slice()[i] = eval(&ws.rx, i);
            v.as_mut_slice()[i] = eval(&ws.rv, i);
        }
    }
}

/// Hairer's `rcont` for one half of the state.
fn fill<T: Real, C: Coordinates<T>>(k: &[C; 7], r: &mut [C; 5], y0: &[T], y1: &[T], h: T) {
    for i in 0..y0.len() {
        let ydiff = y1[i] - y0[i];
        let bspl = h * k[0].as_slice()[i] - ydiff;
        let mut dsum = T::zero();
        for j in 0..7 {
            if D[j] != 0.0 {
                dsum += T::lit(D[j]) * k[j].as_slice()[i];
            }
        }
        r[0].as_mut_slice()[i] = y0[i];
        r[1].as_mut_slice()[i] = ydiff;
        r[2].as_mut_slice()[i] = bspl;
        r[3].as_mut_slice()[i] = ydiff - h * k[6].as_slice()[i] - bspl;
        r[4].as_mut_slice()[i] = h * dsum;
    }
}

impl<T: Real, C: Coordinates<T>> Dp5Workspace<T, C> {
    /// The acceleration at the candidate end (the FSAL stage).
    pub(super) fn kv_last(&self) -> &[T] {
        self.kv[6].as_slice()
    }
}

/// Stage `S` of a step: `y_S = y + h Σ_{j<S} a_{Sj} k_j`, `k_S = (v_S, a(t + c_S h, y_S))`.
#[inline(always)]
fn stage<T: Real, D: Dynamics<T>, const S: usize>(
    d: &mut D,
    ws: &mut Dp5Workspace<T, D::Coords>,
    s: &State<T, D::Coords>,
    h: T,
) {
    {
        let (x, v) = (s.x.as_slice(), s.v.as_slice());
        let (xs, vs) = (ws.xs.as_mut_slice(), ws.vs.as_mut_slice());
        for i in 0..x.len() {
            let (mut sx, mut sv) = (T::zero(), T::zero());
            for (j, &aj) in A[S][..S].iter().enumerate() {
                if aj != 0.0 {
                    sx += T::lit(aj) * ws.kx[j].as_slice()[i];
                    sv += T::lit(aj) * ws.kv[j].as_slice()[i];
                }
            }
            xs[i] = x[i] + h * sx;
            vs[i] = v[i] + h * sv;
        }
    }
    ws.kx[S].as_mut_slice().copy_from_slice(ws.vs.as_slice());
    let ts = if S >= 5 {
        s.t + h
    } else {
        s.t + T::lit(C[S]) * h
    };
    d.acceleration(ts, &ws.xs, &ws.vs, &mut ws.kv[S]);
}
