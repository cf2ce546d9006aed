//! The embedded Runge–Kutta pairs with a continuous extension that the adaptive driver
//! steps: the trait, and what a pair declares about itself.

use super::adaptive_method::ErrorScale;
use super::{Dynamics, State};
use crate::Real;
use crate::system::Coordinates;
use core::fmt::Debug;

pub(super) mod sealed {
    /// Only the crate's pairs implement [`EmbeddedPair`](super::EmbeddedPair).
    pub trait Sealed {}
}

/// What an embedded pair is and what it costs, from [`EmbeddedPair::info`].
///
/// # Examples
///
/// ```
/// use vibration::integrate::{Dop853, Dopri5, EmbeddedPair};
/// let (dp5, dop) = (EmbeddedPair::<f64>::info(&Dopri5), EmbeddedPair::<f64>::info(&Dop853));
/// assert_eq!((dp5.order, dp5.evaluations_per_step, dp5.dense_evaluations), (5, 6, 0));
/// assert_eq!((dop.order, dop.evaluations_per_step, dop.dense_evaluations), (8, 12, 3));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub struct PairInfo {
    /// Hairer's name of the code ("DOPRI5", "DOP853").
    pub name: &'static str,
    /// Order of the propagated solution.
    pub order: u32,
    /// Order of the embedded solution(s) the error estimate compares against.
    pub embedded_orders: &'static [u32],
    /// Order of the continuous extension (dense output).
    pub dense_order: u32,
    /// New evaluations of the right-hand side per accepted step (the first stage of a
    /// step is the last of the one before: FSAL).
    pub evaluations_per_step: u32,
    /// New evaluations per rejected step.
    pub evaluations_per_rejection: u32,
    /// Extra evaluations to build the dense output of a step, made only for a step that
    /// an output time or an event falls in.
    pub dense_evaluations: u32,
}

/// An embedded explicit Runge–Kutta pair with a continuous extension, on the first-order
/// form `y = (x, v)`, `y' = (v, a(t, x, v))`: what
/// [`Simulation::run`](super::Simulation::run) steps,
/// wrapped with its settings in an [`Adaptive`](super::Adaptive) method.
///
/// A step of the driver: [`attempt`](Self::attempt) a step of `h` from a state (the
/// stages, the candidate end and the scaled error norm); if the norm is ≤ 1,
/// [`accept`](Self::accept) it (the end becomes the state); in either case
/// [`next_step`](Self::next_step) proposes the next `h` from the norm (the
/// step-size controller). Between the start and end of the last accepted step,
/// [`dense`](Self::dense) evaluates the continuous extension (building it on first use).
/// Implemented by [`Dopri5`](super::Dopri5) and [`Dop853`](super::Dop853); sealed.
///
/// # Examples
///
/// Two steps by hand, and the dense output between them:
///
/// ```
/// use vibration::integrate::{Dop853, DormandPrince853, Dynamics, EmbeddedPair, Forced, State};
/// use vibration::prelude::*;
/// let s = MassSpringDamper::new(1.0, 0.0, 1.0)?; // x = cos t
/// let f = Step::constant(0.0)?;
/// let mut d = Forced::new(&s, &f)?;
/// let method = DormandPrince853::new(1e-12, 1e-12)?;
/// let mut ws = Dop853.workspace(&method, &d)?;
/// let mut st = State { t: 0.0, x: 1.0, v: 0.0, a: -1.0 };
/// let h = 0.1;
/// let err = Dop853.attempt(&method, &mut d, &mut ws, &st, h, h);
/// assert!(err < 1.0);
/// Dop853.accept(&mut d, &mut ws, &mut st, h, h);
/// st.t = h;
/// assert!((st.x - h.cos()).abs() < 1e-14 && (st.a + h.cos()).abs() < 1e-14);
/// let (mut x, mut v) = (0.0, 0.0);
/// Dop853.dense(&mut d, &mut ws, &st, 0.05, &mut x, &mut v);
/// assert!((x - 0.05_f64.cos()).abs() < 1e-13 && (v + 0.05_f64.sin()).abs() < 1e-13);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
pub trait EmbeddedPair<T: Real>: sealed::Sealed + Copy + Default + Debug + PartialEq {
    /// The stage buffers, the controller's memory and the dense-output coefficients of a
    /// run, made once (allocating only here).
    type Workspace<C: Coordinates<T>>: Clone + Debug;

    /// What the pair is and what it costs.
    fn info(&self) -> PairInfo;

    /// The largest stable step (s) of the pair's propagated solution on a linear mode
    /// of undamped natural frequency `omega` (rad/s) and damping rate `damping_rate`
    /// (1/s), as [`Scheme::stable_step`](super::Scheme::stable_step): where the
    /// step controller of a stiff run ends up, whatever the tolerance
    /// ([`Stats::stability_limited`](super::Stats::stability_limited) counts such
    /// steps). `None` by default.
    fn stable_step(&self, omega: T, damping_rate: T) -> Option<T> {
        let _ = (omega, damping_rate);
        None
    }

    /// A workspace for `dynamics` under the settings of `method`.
    ///
    /// # Errors
    ///
    /// [`StateSize`](crate::VibrationError::StateSize) if `method` has per-component
    /// tolerances and there are not `2n` of them.
    fn workspace<D: Dynamics<T>>(
        &self,
        method: &super::Adaptive<T, Self>,
        dynamics: &D,
    ) -> crate::Result<Self::Workspace<D::Coords>>;

    /// Hairer's automatic initial step from `s` (one explicit Euler step estimates the
    /// second derivative; the step makes the local error of the pair's order about
    /// `0.01`), or the method's own initial step, kept within its step bounds and at
    /// most `cap` (s). One evaluation of the right-hand side when it estimates.
    fn initial_step<D: Dynamics<T>>(
        &self,
        method: &super::Adaptive<T, Self>,
        dynamics: &mut D,
        s: &State<T, D::Coords>,
        cap: T,
    ) -> T {
        let h = match method.h_initial {
            Some(h) => h,
            None => initial_step(&method.scale(), self.info().order, dynamics, s, cap),
        };
        // Within the step bounds (an estimate below `h_min` is not a reason to fail at
        // t₀), and within the span.
        h.max(method.h_min).min(method.h_max).min(cap)
    }

    /// Attempts a step of `h` from `s` (with `s.a = a(s.t, s.x, s.v)`), the stages with
    /// node `c = 1` evaluated at `t_end` (`s.t + h`, or just below a discontinuity the step
    /// lands on), and returns the step's scaled RMS error norm, for every pair: the RMS
    /// over the `2n` components of the error estimate divided by `scᵢ = atolᵢ + rtol ·
    /// max(|yᵢ|, |ŷᵢ|)` (for DOP853, Hairer's combination of its fifth- and third-order
    /// estimates, an RMS norm of the same scale), `+∞` if not finite. The step is
    /// accepted if it is ≤ 1. The candidate end stays in the workspace.
    fn attempt<D: Dynamics<T>>(
        &self,
        method: &super::Adaptive<T, Self>,
        dynamics: &mut D,
        ws: &mut Self::Workspace<D::Coords>,
        s: &State<T, D::Coords>,
        h: T,
        t_end: T,
    ) -> T;

    /// Accepts the attempted step: `s.x`, `s.v` become the candidate end and `s.a` its
    /// acceleration evaluated at `t_end` (the last stage, or for DOP853 one more
    /// evaluation). The caller sets `s.t`. The step's dense output becomes available
    /// through [`dense`](Self::dense).
    fn accept<D: Dynamics<T>>(
        &self,
        dynamics: &mut D,
        ws: &mut Self::Workspace<D::Coords>,
        s: &mut State<T, D::Coords>,
        h: T,
        t_end: T,
    );

    /// The step-size controller: the next step after a step of `h` with error norm `err`
    /// (as [`attempt`](Self::attempt) returned it), `accepted` or not (before the
    /// method's maximum step is applied).
    fn next_step<C: Coordinates<T>>(
        &self,
        ws: &mut Self::Workspace<C>,
        h: T,
        err: T,
        accepted: bool,
    ) -> T;

    /// The continuous extension of the last accepted step (which ended at `end`) at `t`
    /// in it: writes `x(t)`, `v(t)`. Builds it on first use after
    /// [`accept`](Self::accept) (for DOP853, three more evaluations of the right-hand
    /// side).
    fn dense<D: Dynamics<T>>(
        &self,
        dynamics: &mut D,
        ws: &mut Self::Workspace<D::Coords>,
        end: &State<T, D::Coords>,
        t: T,
        x: &mut D::Coords,
        v: &mut D::Coords,
    );

    /// The evaluations of the right-hand side spent on dense output in this workspace.
    fn dense_evaluations_made<C: Coordinates<T>>(&self, ws: &Self::Workspace<C>) -> usize;
}

/// Hairer's initial step (`hinit` of DOPRI5 and DOP853) for a method of order `order`.
pub(super) fn initial_step<T: Real, D: Dynamics<T>>(
    scale: &ErrorScale<'_, T>,
    order: u32,
    d: &mut D,
    s: &State<T, D::Coords>,
    cap: T,
) -> T {
    let (x, v, a) = (s.x.as_slice(), s.v.as_slice(), s.a.as_slice());
    let d0 = scale.rms(x, v, x, v);
    let d1 = scale.rms(v, a, x, v);
    let h0 = if d0 < T::lit(1e-5) || d1 < T::lit(1e-5) {
        T::lit(1e-6)
    } else {
        T::lit(0.01) * d0 / d1
    }
    .min(cap);
    // One explicit Euler step for the second derivative.
    let (mut xs, mut vs, mut a1) = (s.x.clone(), s.v.clone(), s.a.clone());
    for i in 0..x.len() {
        xs.as_mut_slice()[i] = x[i] + h0 * v[i];
        vs.as_mut_slice()[i] = v[i] + h0 * a[i];
    }
    d.acceleration(s.t + h0, &xs, &vs, &mut a1);
    let (mut ex, mut ev) = (xs, vs.clone());
    for i in 0..x.len() {
        ex.as_mut_slice()[i] = (vs.as_slice()[i] - v[i]) / h0;
        ev.as_mut_slice()[i] = (a1.as_slice()[i] - a[i]) / h0;
    }
    let d2 = scale.rms(ex.as_slice(), ev.as_slice(), x, v);
    let m = d1.max(d2);
    let h1 = if m <= T::lit(1e-15) {
        (h0 * T::lit(1e-3)).max(T::lit(1e-6))
    } else {
        (T::lit(0.01) / m).powf(T::one() / T::lit(order as f64))
    };
    (T::lit(100.0) * h0).min(h1).min(cap)
}
