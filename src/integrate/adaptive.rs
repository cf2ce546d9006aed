//! The adaptive driver: steps of any adaptive method (an explicit [`EmbeddedPair`] or
//! the implicit [`Esdirk436`](super::Esdirk436)), discontinuities, dense output,
//! events.

use super::driver::solve::Solve;
use super::embedded::{EmbeddedPair, PairInfo};
use super::output::Recorder;
use super::{Adaptive, Control, Dynamics, Progress, Simulation, State, Stats, left_of};
use crate::Real;
use crate::error::{Result, VibrationError};
use crate::system::Coordinates;

/// What the adaptive loop steps (crate-internal): the explicit pairs through their
/// [`EmbeddedPair`] methods, and the implicit pair on [`LinearDynamics`](super::LinearDynamics).
pub(super) trait Stepper<T: Real, D: Dynamics<T>>: Sized {
    /// The run's buffers.
    type Ws;
    /// What the pair is and costs.
    fn pair_info(&self) -> PairInfo;
    /// A workspace for `d` under the settings of `m`.
    fn make_workspace(&self, m: &Adaptive<T, Self>, d: &D) -> Result<Self::Ws>;
    /// The first step from `s`, at most `cap` (s).
    fn first_step(&self, m: &Adaptive<T, Self>, d: &mut D, s: &State<T, D::Coords>, cap: T) -> T;
    /// Attempts a step of `h` (the stages at the end at `t_end`): its scaled error norm.
    fn try_step(
        &self,
        m: &Adaptive<T, Self>,
        d: &mut D,
        ws: &mut Self::Ws,
        s: &State<T, D::Coords>,
        h: T,
        t_end: T,
    ) -> Result<T>;
    /// Accepts the attempted step (the caller sets `s.t`).
    fn take_step(&self, d: &mut D, ws: &mut Self::Ws, s: &mut State<T, D::Coords>, h: T, t_end: T);
    /// The controller's next step.
    fn propose(&self, ws: &mut Self::Ws, h: T, err: T, accepted: bool) -> T;
    /// The dense output of the last accepted step (ending at `end`) at `t` into `out`:
    /// `x`, `v`, and `a` when `with_a`. Returns the evaluations it made.
    fn interpolate(
        &self,
        d: &mut D,
        ws: &mut Self::Ws,
        end: &State<T, D::Coords>,
        t: T,
        out: &mut State<T, D::Coords>,
        with_a: bool,
    ) -> usize;
    /// Half the pair's stable step on `d`'s modes, to be worked out when a step
    /// reaches its floor (see [`HalfStable`]).
    fn half_stable(&self, d: &D) -> HalfStable<T>;
    /// Whether the accepted step `h` is at least half the stable step of `limit`.
    fn limited(&self, limit: &mut HalfStable<T>, h: T) -> bool;
    /// Adds the workspace's own counts (dense evaluations, factorisations, solves).
    fn count(&self, ws: &Self::Ws, stats: &mut Stats);
}

impl<T: Real, D: Dynamics<T>, P: EmbeddedPair<T>> Stepper<T, D> for P {
    type Ws = P::Workspace<D::Coords>;
    #[inline(always)]
    fn pair_info(&self) -> PairInfo {
        self.info()
    }
    #[inline(always)]
    fn make_workspace(&self, m: &Adaptive<T, Self>, d: &D) -> Result<Self::Ws> {
        self.workspace(m, d)
    }
    #[inline(always)]
    fn first_step(&self, m: &Adaptive<T, Self>, d: &mut D, s: &State<T, D::Coords>, cap: T) -> T {
        self.initial_step(m, d, s, cap)
    }
    #[inline(always)]
    fn try_step(
        &self,
        m: &Adaptive<T, Self>,
        d: &mut D,
        ws: &mut Self::Ws,
        s: &State<T, D::Coords>,
        h: T,
        t_end: T,
    ) -> Result<T> {
        Ok(self.attempt(m, d, ws, s, h, t_end))
    }
    #[inline(always)]
    fn take_step(&self, d: &mut D, ws: &mut Self::Ws, s: &mut State<T, D::Coords>, h: T, t_end: T) {
        self.accept(d, ws, s, h, t_end)
    }
    #[inline(always)]
    fn propose(&self, ws: &mut Self::Ws, h: T, err: T, accepted: bool) -> T {
        self.next_step(ws, h, err, accepted)
    }
    #[inline(always)]
    fn interpolate(
        &self,
        d: &mut D,
        ws: &mut Self::Ws,
        end: &State<T, D::Coords>,
        t: T,
        out: &mut State<T, D::Coords>,
        with_a: bool,
    ) -> usize {
        self.dense(d, ws, end, t, &mut out.x, &mut out.v);
        if with_a {
            d.acceleration(t, &out.x, &out.v, &mut out.a);
        }
        usize::from(with_a)
    }
    fn half_stable(&self, d: &D) -> HalfStable<T> {
        HalfStable::new(d, self.stable_step(T::one(), T::zero()))
    }
    #[inline(always)]
    fn limited(&self, limit: &mut HalfStable<T>, h: T) -> bool {
        h >= limit.floor && limit.reached(h, |w, c| self.stable_step(w, c))
    }
    fn count(&self, ws: &Self::Ws, stats: &mut Stats) {
        stats.evaluations += self.dense_evaluations_made(ws);
    }
}

impl<T: Real, D: Dynamics<T>, P: EmbeddedPair<T>> Solve<T, D> for Adaptive<T, P> {
    fn solve(
        &self,
        sim: &mut Simulation<'_, T, D>,
        rec: &mut Recorder<'_, T, D::Coords>,
    ) -> Result<Stats> {
        solve_adaptive(self, sim, rec)
    }
}

/// A run of the adaptive method `m` into the recorder.
pub(super) fn solve_adaptive<T: Real, D: Dynamics<T>, P: Stepper<T, D>>(
    m: &Adaptive<T, P>,
    sim: &mut Simulation<'_, T, D>,
    rec: &mut Recorder<'_, T, D::Coords>,
) -> Result<Stats> {
    let pair = &m.pair;
    let mut dense_evaluations = 0;
    let mut stats = sim.drive_adaptive(m, |d, ws, t_old, s| {
        let r = match t_old {
            None => rec.start(d, s),
            Some(t_old) => rec.step(d, t_old, s, |d, t, out, with_a| {
                dense_evaluations += pair.interpolate(d, ws, s, t, out, with_a);
                Ok(())
            }),
        };
        r.unwrap_or_else(|e| rec.fail(e))
    })?;
    stats.stopped = rec.stopped_before(sim.t1);
    stats.evaluations += dense_evaluations;
    Ok(stats)
}

/// The next step of an adaptive run from `t` with the proposed size `h`: clipped to
/// `t1` and to the load's next discontinuity without leaving a sliver (a step lands on
/// every kink and jump of the load; a jump at `t1` itself too).
struct Planned<T> {
    /// The step's size.
    h: T,
    /// Its end time.
    t_new: T,
    /// The time its end stages see: just below a jump the step lands on, else `t_new`.
    t_end: T,
    /// Whether it lands on a jump (the run restarts there).
    jump: bool,
}

fn plan_step<T: Real, D: Dynamics<T>>(d: &D, t: T, t1: T, h: T, h_min: T) -> Result<Planned<T>> {
    let (mut end, mut jump) = (t1, false);
    let next_jump = d.next_jump(t);
    let td = crate::forcing::earliest(d.next_discontinuity(t), next_jump);
    if let Some(td) = td
        && td <= t1
    {
        (end, jump) = (td, next_jump == Some(td));
    }
    let landing = t + h * T::lit(1.01) >= end;
    let h = if landing { end - t } else { h };
    if h < h_min && !(landing && end == t1)
        || t + h == t
        || h.partial_cmp(&T::zero()) != Some(core::cmp::Ordering::Greater)
    {
        return Err(VibrationError::StepSizeUnderflow {
            t: t.to_f64(),
            h: h.to_f64(),
        });
    }
    let t_new = if landing { end } else { t + h };
    let jump = landing && jump;
    // The stages at the end of a step onto a jump integrate the interval before it:
    // they see the load just below the jump.
    let t_end = if jump { left_of(end, t) } else { t_new };
    Ok(Planned {
        h,
        t_new,
        t_end,
        jump,
    })
}

impl<T: Real, D: Dynamics<T>> Simulation<'_, T, D> {
    /// The adaptive loop. `sink` sees the initial state (`None`) and every accepted step
    /// (`Some(t_old)`: the step from `t_old`, whose dense output the pair's workspace
    /// holds); it answers whether to go on.
    fn drive_adaptive<P: Stepper<T, D>>(
        &mut self,
        m: &Adaptive<T, P>,
        mut sink: impl FnMut(&mut D, &mut P::Ws, Option<T>, &State<T, D::Coords>) -> Control,
    ) -> Result<Stats> {
        self.validate_initial()?;
        let pair = &m.pair;
        let mut ws = pair.make_workspace(m, &self.dynamics)?;
        let info = pair.pair_info();
        let (per_attempt, per_accept) = (
            info.evaluations_per_rejection as usize,
            (info.evaluations_per_step - info.evaluations_per_rejection) as usize,
        );
        let (t0, t1) = (self.t0, self.t1);
        let d = &mut self.dynamics;
        let mut s = State {
            t: t0,
            x: self.x0.clone(),
            v: self.v0.clone(),
            a: d.zero_coords(),
        };
        d.acceleration(t0, &s.x, &s.v, &mut s.a);
        let mut stats = Stats {
            evaluations: 1,
            ..Stats::default()
        };
        if !s.a.as_slice().iter().all(|x| x.finite()) {
            return Err(VibrationError::Diverged {
                t: t0.to_f64(),
                steps: 0,
            });
        }
        let mut half_stable = pair.half_stable(d);
        if sink(d, &mut ws, None, &s) == Control::Stop || t1 == t0 {
            return Ok(stats);
        }
        let mut h = pair.first_step(m, d, &s, t1 - t0);
        stats.evaluations += usize::from(m.h_initial.is_none());
        // The method's budget and the simulation's, whichever is smaller.
        let budget = m.max_steps.min(self.max_steps);
        while s.t < t1 {
            if stats.steps + stats.rejected >= budget {
                return Err(VibrationError::MaxStepsExceeded {
                    t: s.t.to_f64(),
                    steps: stats.steps + stats.rejected,
                });
            }
            let step = plan_step(d, s.t, t1, h, m.h_min)?;
            let err = pair.try_step(m, d, &mut ws, &s, step.h, step.t_end)?;
            stats.evaluations += per_attempt;
            if err > T::one() {
                stats.rejected += 1;
                h = pair.propose(&mut ws, step.h, err, false).min(m.h_max);
                continue;
            }
            pair.take_step(d, &mut ws, &mut s, step.h, step.t_end);
            stats.evaluations += per_accept;
            let t_old = s.t;
            s.t = step.t_new;
            if step.jump {
                // Across a jump of the load: restart from its value after the jump.
                d.acceleration_after_jump(s.t, s.t, &s.x, &s.v, &mut s.a);
                stats.evaluations += 1;
            }
            stats.steps += 1;
            stats.stability_limited += usize::from(pair.limited(&mut half_stable, step.h));
            h = pair.propose(&mut ws, step.h, err, true).min(m.h_max);
            if !super::finite(&s) {
                return Err(VibrationError::Diverged {
                    t: s.t.to_f64(),
                    steps: stats.steps,
                });
            }
            let stop = sink(d, &mut ws, Some(t_old), &s) == Control::Stop;
            if let Some((every, f)) = &mut self.progress
                && (stats.steps.is_multiple_of(*every) || stop || s.t >= t1)
            {
                f(&Progress {
                    t: s.t,
                    t0,
                    t1,
                    steps: stats.steps,
                });
            }
            if stop {
                break;
            }
        }
        pair.count(&ws, &mut stats);
        Ok(stats)
    }
}

/// Half the pair's stable step on the system's modes: longer accepted steps are counted
/// as limited by stability, where the modes' rates spread over a decade or more (a
/// problem with one time scale is not stiff, whatever its step); ∞ otherwise.
///
/// The scan of the modes' box for the smallest stable step runs once, and only when an
/// accepted step reaches `floor`, a lower bound of the half step that needs no scan:
/// half the pair's stable step on the imaginary axis (`radius`, its boundary's nearest
/// point to 0 in the left half-plane for both pairs, checked in the tableau tests) over
/// the fastest rate `max(ω_max, c_max)` the box allows. Runs whose steps stay below it,
/// the usual case, pay for the box's Lanczos bounds alone. For a count against a factor
/// of two, the scan samples the box's far edges more coarsely than the fixed-step check
/// (17 damping rates at `ω_max`; the frequencies' ends and middle at `c_max`).
pub(super) struct HalfStable<T> {
    /// No step shorter than this is limited.
    floor: T,
    bound: Option<super::stability::ModeBound<T>>,
    /// Half the smallest stable step of the box, once worked out.
    value: Option<T>,
}

impl<T: Real> HalfStable<T> {
    /// For the modes of `d`, with `radius` the pair's stable step on `λ = ±i` (`None`:
    /// no limit).
    pub(super) fn new<D: Dynamics<T>>(d: &D, radius: Option<T>) -> Self {
        let bound = radius.and_then(|_| {
            d.mode_bound()
                .filter(|b| super::stability::rate_spread(b) >= T::lit(10.0))
        });
        let floor = match (&bound, radius) {
            (Some(b), Some(r)) => T::lit(0.5) * r / b.omega.max(b.max_damping_rate),
            _ => T::lit(f64::INFINITY),
        };
        Self {
            floor: if floor >= T::zero() { floor } else { T::zero() },
            bound,
            value: None,
        }
    }

    /// No limit (an implicit method).
    pub(super) fn none() -> Self {
        Self {
            floor: T::lit(f64::INFINITY),
            bound: None,
            value: None,
        }
    }

    /// Whether `h` (at least the floor) reaches half the smallest stable step, by
    /// `stable_step(ω, c)` over the box (worked out on the first call).
    fn reached(&mut self, h: T, stable_step: impl Fn(T, T) -> Option<T>) -> bool {
        let bound = &self.bound;
        let half = *self.value.get_or_insert_with(|| {
            bound
                .as_ref()
                .and_then(|b| super::stability::smallest_limit_on(b, &stable_step, (3, 17)))
                .map_or(T::lit(f64::INFINITY), |(h, _, _)| h * T::lit(0.5))
        });
        h >= half
    }
}
