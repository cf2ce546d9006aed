//! The adaptive driver: steps of any [`EmbeddedPair`], discontinuities, dense output,
//! events.

use super::embedded::EmbeddedPair;
use super::events::{Event, EventHit};
use super::{Adaptive, Control, Dynamics, Simulation, State, Stats, Trajectory};
use crate::Real;
use crate::error::{Result, VibrationError};
use crate::system::Coordinates;

/// A trajectory and the events that happened.
type EventRun<T, C> = (Trajectory<T, C>, Vec<EventHit<T, C>>);
/// The counts, the last state and the events of an adaptive run.
type Finished<T, C> = (Stats, State<T, C>, Vec<EventHit<T, C>>);

impl<'p, T: Real, D: Dynamics<T>> Simulation<'p, T, D> {
    /// Runs an adaptive method ([`DormandPrince54`](super::DormandPrince54),
    /// [`DormandPrince853`](super::DormandPrince853)) over the span, recording every
    /// accepted step. Steps end exactly at the load's discontinuities: the stages of such
    /// a step that sit at its end see the load just before the jump (8 ulps of `t`
    /// below it), and the next step starts from the acceleration after it.
    ///
    /// # Errors
    ///
    /// [`MaxStepsExceeded`](VibrationError::MaxStepsExceeded) when the step budget runs
    /// out, [`StepSizeUnderflow`](VibrationError::StepSizeUnderflow) when the step falls
    /// below the method's minimum or the resolution of `t` (both carry `t` and the
    /// count), [`Diverged`](VibrationError::Diverged), a bad initial state or span (as
    /// [`run`](Self::run)), [`StateSize`](VibrationError::StateSize) for per-component
    /// tolerances of the wrong length.
    ///
    /// # Examples
    ///
    /// See [`DormandPrince54`](super::DormandPrince54) and
    /// [`DormandPrince853`](super::DormandPrince853).
    pub fn run_adaptive<P: EmbeddedPair<T>>(
        &mut self,
        method: &Adaptive<T, P>,
    ) -> Result<Trajectory<T, D::Coords>> {
        let mut out = Trajectory::with_capacity(0);
        let mut full = false;
        let (stats, _, _) = self.drive_adaptive(method, &[], |_, _, s| {
            if !out.grow() {
                full = true;
                return Control::Stop;
            }
            out.push_state(s);
            Control::Continue
        })?;
        if full {
            return Err(VibrationError::TooLarge {
                name: "trajectory",
                requested: out.len().saturating_add(1),
            });
        }
        out.fill_energies(|x, v| self.dynamics.energy(x, v));
        out.check_energies()?;
        out.stats = stats;
        Ok(out)
    }

    /// Runs an adaptive method, recording at the given output `times` (non-decreasing,
    /// within the span) from its continuous extension (fourth order for DOPRI5, seventh
    /// for DOP853; accurate to about the tolerance), the acceleration evaluated there.
    /// The dense output of a step is built only if an output time falls inside it.
    ///
    /// # Errors
    ///
    /// As [`run_adaptive`](Self::run_adaptive), and
    /// [`UnsortedSamples`](VibrationError::UnsortedSamples) or
    /// [`OutsideSpan`](VibrationError::OutsideSpan) for bad output times.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::integrate::{DormandPrince54, Simulation};
    /// use vibration::prelude::*;
    /// let s = MassSpringDamper::new(1.0, 0.4, 25.0)?;
    /// let f = Harmonic::cosine(2.0, 4.5)?;
    /// let dp = DormandPrince54::new(1e-9, 1e-9)?;
    /// let times: Vec<f64> = (0..=100).map(|i| 0.1 * i as f64).collect();
    /// let run = Simulation::new(&s, &f).initial(0.1, 0.0).span(0.0, 10.0)?.run_adaptive_on_grid(&dp, &times)?;
    /// let exact = s.harmonic_response(f, 0.1, 0.0)?;
    /// for (t, x) in run.times().iter().zip(run.displacements()) {
    ///     assert!((x - exact.at(*t)?.x).abs() < 1e-8);
    /// }
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn run_adaptive_on_grid<P: EmbeddedPair<T>>(
        &mut self,
        method: &Adaptive<T, P>,
        times: &[T],
    ) -> Result<Trajectory<T, D::Coords>> {
        self.check_times(times)?;
        let mut out = Trajectory::try_with_capacity(times.len(), self.dynamics.dof())?;
        let z = self.dynamics.zero_coords();
        let mut tmp = State {
            t: T::zero(),
            x: z.clone(),
            v: z.clone(),
            a: z,
        };
        let mut next = 0;
        let mut first = true;
        let mut interpolated = 0;
        let (stats, _, _) = self.drive_adaptive(method, &[], |d, ws, s| {
            // Most steps hold no output time: return at once, without the call below
            // (a small closure is inlined into the loop, a large one was not).
            if !first && next < times.len() && times[next] > s.t {
                return Control::Continue;
            }
            let mut at = GridOutputs {
                times,
                next: &mut next,
                first: &mut first,
                interpolated: &mut interpolated,
                out: &mut out,
                tmp: &mut tmp,
            };
            at.emit(&method.pair, d, ws, s)
        })?;
        out.check_energies()?;
        out.stats = Stats {
            stopped: false,
            evaluations: stats.evaluations + interpolated,
            ..stats
        };
        Ok(out)
    }

    /// Runs an adaptive method with `events`, recording every accepted
    /// step; returns the trajectory (ending at a terminal event, if one occurs) and the
    /// events that happened, in time order.
    ///
    /// # Errors
    ///
    /// As [`run_adaptive`](Self::run_adaptive).
    ///
    /// # Examples
    ///
    /// See [`Event`].
    pub fn run_adaptive_with_events<P: EmbeddedPair<T>>(
        &mut self,
        method: &Adaptive<T, P>,
        events: &[Event<'_, T>],
    ) -> Result<EventRun<T, D::Coords>> {
        let mut out = Trajectory::with_capacity(0);
        let mut full = false;
        let (stats, _, hits) = self.drive_adaptive(method, events, |_, _, s| {
            if !out.grow() {
                full = true;
                return Control::Stop;
            }
            out.push_state(s);
            Control::Continue
        })?;
        if full {
            return Err(VibrationError::TooLarge {
                name: "trajectory",
                requested: out.len().saturating_add(1),
            });
        }
        out.fill_energies(|x, v| self.dynamics.energy(x, v));
        out.check_energies()?;
        out.stats = stats;
        Ok((out, hits))
    }

    pub(super) fn check_times(&self, times: &[T]) -> Result<()> {
        for (i, &t) in times.iter().enumerate() {
            crate::error::finite("output time", t)?;
            if t < self.t0 || t > self.t1 {
                return Err(VibrationError::OutsideSpan {
                    t: t.to_f64(),
                    t0: self.t0.to_f64(),
                    t1: self.t1.to_f64(),
                });
            }
            if i > 0 && t < times[i - 1] {
                return Err(VibrationError::UnsortedSamples {
                    index: i,
                    value: t.to_f64(),
                });
            }
        }
        Ok(())
    }

    /// The adaptive loop. `sink` sees the initial state and every accepted step (with
    /// the dense output of that step available through the workspace), and an event
    /// state that ends the run.
    fn drive_adaptive<P: EmbeddedPair<T>>(
        &mut self,
        m: &Adaptive<T, P>,
        events: &[Event<'_, T>],
        mut sink: impl FnMut(&mut D, &mut P::Workspace<D::Coords>, &State<T, D::Coords>) -> Control,
    ) -> Result<Finished<T, D::Coords>> {
        self.validate_initial()?;
        let pair = m.pair;
        let mut ws = pair.workspace(m, &self.dynamics)?;
        let info = pair.info();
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
        // Half the pair's stable step on the system's modes: longer accepted steps are
        // counted as limited by stability, where the modes' rates spread over a decade
        // or more (a problem with one time scale is not stiff, whatever its step).
        let half_stable = d
            .mode_bound()
            .filter(|b| super::stability::rate_spread(b) >= T::lit(10.0))
            .and_then(|b| super::stability::smallest_limit(&b, |w, c| pair.stable_step(w, c)))
            .map_or(T::lit(f64::INFINITY), |(h, _, _)| h * T::lit(0.5));
        if !s.a.as_slice().iter().all(|x| x.finite()) {
            return Err(VibrationError::Diverged {
                t: t0.to_f64(),
                steps: 0,
            });
        }
        let mut hits = Vec::new();
        if sink(d, &mut ws, &s) == Control::Stop || t1 == t0 {
            stats.stopped = t1 > t0;
            return Ok((stats, s, hits));
        }
        let mut h = pair.initial_step(m, d, &s, t1 - t0);
        stats.evaluations += usize::from(m.h_initial.is_none());
        let mut g_old: Vec<T> = events.iter().map(|e| e.value(&s)).collect();
        if let Some(g) = g_old.iter().find(|g| !g.finite()) {
            return Err(VibrationError::NonFinite {
                name: "event function",
                value: g.to_f64(),
            });
        }
        let z = d.zero_coords();
        let mut probe = State {
            t: t0,
            x: z.clone(),
            v: z.clone(),
            a: z,
        };
        while s.t < t1 {
            if stats.steps + stats.rejected >= m.max_steps {
                return Err(VibrationError::MaxStepsExceeded {
                    t: s.t.to_f64(),
                    steps: stats.steps + stats.rejected,
                });
            }
            // Clip to the end and to the next discontinuity (without leaving a sliver):
            // a step lands on every kink and jump of the load, and restarts only at a
            // jump. (A jump at t1 itself too: the last step integrates up to it.)
            let (mut end, mut jump) = (t1, false);
            let next_jump = d.next_jump(s.t);
            let td = crate::forcing::earliest(d.next_discontinuity(s.t), next_jump);
            if let Some(td) = td
                && td <= t1
            {
                (end, jump) = (td, next_jump == Some(td));
            }
            let mut h_try = h;
            let landing = s.t + h_try * T::lit(1.01) >= end;
            if landing {
                h_try = end - s.t;
            }
            if h_try < m.h_min && !(landing && end == t1)
                || s.t + h_try == s.t
                || h_try.partial_cmp(&T::zero()) != Some(core::cmp::Ordering::Greater)
            {
                return Err(VibrationError::StepSizeUnderflow {
                    t: s.t.to_f64(),
                    h: h_try.to_f64(),
                });
            }
            let t_new = if landing { end } else { s.t + h_try };
            // The stages at the end of a step onto a jump integrate the interval before
            // it: they see the load just below the jump.
            let t_end = if landing && jump {
                left_of(end, s.t)
            } else {
                t_new
            };
            let err = pair.attempt(m, d, &mut ws, &s, h_try, t_end);
            stats.evaluations += per_attempt;
            if err > T::one() {
                stats.rejected += 1;
                h = pair.next_step(&mut ws, h_try, err, false).min(m.h_max);
                continue;
            }
            // Accepted.
            pair.accept(d, &mut ws, &mut s, h_try, t_end);
            stats.evaluations += per_accept;
            let t_old = s.t;
            s.t = t_new;
            if landing && jump {
                // Across a jump of the load: restart from its value after the jump.
                d.acceleration_after_jump(s.t, s.t, &s.x, &s.v, &mut s.a);
                stats.evaluations += 1;
            }
            stats.steps += 1;
            stats.stability_limited += usize::from(h_try >= half_stable);
            h = pair.next_step(&mut ws, h_try, err, true).min(m.h_max);
            if !super::driver::finite(&s) {
                return Err(VibrationError::Diverged {
                    t: s.t.to_f64(),
                    steps: stats.steps,
                });
            }
            if !events.is_empty() {
                // Events in (t_old, s.t].
                let first_hit = hits.len();
                for (k, e) in events.iter().enumerate() {
                    let g1 = e.value(&s);
                    if !g1.finite() {
                        return Err(VibrationError::NonFinite {
                            name: "event function",
                            value: g1.to_f64(),
                        });
                    }
                    // The sign at the step's interior points and its end, in order:
                    // every sign change between two of them is located.
                    let (mut ta, mut ga) = (t_old, g_old[k]);
                    let m = e.interior;
                    for j in 1..=m + 1 {
                        let (tb, gb) = if j == m + 1 {
                            (s.t, g1)
                        } else {
                            let frac = T::lit(j as f64 / (m + 1) as f64);
                            let tb = t_old + (s.t - t_old) * frac;
                            pair.dense(d, &mut ws, &s, tb, &mut probe.x, &mut probe.v);
                            probe.t = tb;
                            let gb = e.value(&probe);
                            if !gb.finite() {
                                return Err(VibrationError::NonFinite {
                                    name: "event function",
                                    value: gb.to_f64(),
                                });
                            }
                            (tb, gb)
                        };
                        if e.crosses(ga, gb) {
                            let te =
                                locate(e, &pair, d, &mut ws, &s, &mut probe, (ta, ga), (tb, gb))?;
                            probe.t = te;
                            d.acceleration(te, &probe.x, &probe.v, &mut probe.a);
                            stats.evaluations += 1;
                            hits.push(EventHit {
                                index: k,
                                state: probe.clone(),
                            });
                        }
                        (ta, ga) = (tb, gb);
                    }
                    g_old[k] = g1;
                }
                hits[first_hit..].sort_by(|a, b| {
                    a.state
                        .t
                        .partial_cmp(&b.state.t)
                        .unwrap_or(core::cmp::Ordering::Equal)
                });
                if let Some(pos) = hits[first_hit..]
                    .iter()
                    .position(|h| events[h.index].terminal)
                {
                    hits.truncate(first_hit + pos + 1);
                    let end_state = hits[first_hit + pos].state.clone();
                    // The sink sees the event state (the step's dense output still holds).
                    stats.evaluations += pair.dense_evaluations_made(&ws);
                    let _ = sink(d, &mut ws, &end_state);
                    stats.stopped = true;
                    return Ok((stats, end_state, hits));
                }
            }
            if sink(d, &mut ws, &s) == Control::Stop {
                stats.stopped = s.t < t1;
                break;
            }
        }
        stats.evaluations += pair.dense_evaluations_made(&ws);
        Ok((stats, s, hits))
    }
}

/// A time just below the discontinuity `end` (8 ulps of it, so that no load cache keyed
/// on nearby times can mistake it for `end`), or `end` itself for a step too short to
/// hold it.
pub(super) fn left_of<T: Real>(end: T, start: T) -> T {
    let tl = end - (T::lit(8.0) * T::epsilon() * end.abs()).max(T::min_positive());
    if tl > start { tl } else { end }
}

/// A time just after the jump `t` (8 ulps of it): where a load that keeps its value
/// before a jump at the jump itself (a sampled record at its last sample) has the value
/// after it.
pub(super) fn right_of<T: Real>(t: T) -> T {
    t + (T::lit(8.0) * T::epsilon() * t.abs()).max(T::min_positive())
}

/// The zero of `e` in `[ta, tb]` (inside the step that ends at `end`; `ga` and `gb`
/// differ in sign) by the Illinois method on the dense output, to 4 ulps of t. Leaves
/// the state at the zero in `probe`; an event function that is not finite there is
/// [`NonFinite`](VibrationError::NonFinite).
#[allow(clippy::too_many_arguments)]
fn locate<T: Real, D: Dynamics<T>, P: EmbeddedPair<T>>(
    e: &Event<'_, T>,
    pair: &P,
    d: &mut D,
    ws: &mut P::Workspace<D::Coords>,
    end: &State<T, D::Coords>,
    probe: &mut State<T, D::Coords>,
    (mut ta, mut ga): (T, T),
    (mut tb, mut gb): (T, T),
) -> Result<T> {
    let tol = T::lit(4.0) * T::epsilon() * ta.abs().max(tb.abs()).max(T::min_positive());
    let mut side = 0i8;
    let mut t = tb;
    for _ in 0..200 {
        if (tb - ta).abs() <= tol || gb == T::zero() {
            t = tb;
            break;
        }
        // Illinois: regula falsi, halving the weight of an endpoint kept twice.
        t = (ta * gb - tb * ga) / (gb - ga);
        if !(t > ta.min(tb) && t < ta.max(tb)) {
            t = (ta + tb) * T::lit(0.5);
        }
        pair.dense(d, ws, end, t, &mut probe.x, &mut probe.v);
        probe.t = t;
        let g = e.value(probe);
        if !g.finite() {
            return Err(VibrationError::NonFinite {
                name: "event function",
                value: g.to_f64(),
            });
        }
        if g == T::zero() {
            break;
        }
        if (g > T::zero()) == (gb > T::zero()) {
            tb = t;
            gb = g;
            if side == -1 {
                ga *= T::lit(0.5);
            }
            side = -1;
        } else {
            ta = t;
            ga = g;
            if side == 1 {
                gb *= T::lit(0.5);
            }
            side = 1;
        }
        t = tb;
    }
    pair.dense(d, ws, end, t, &mut probe.x, &mut probe.v);
    Ok(t)
}

/// The output state of [`Simulation::run_adaptive_on_grid`] between the sink's calls.
struct GridOutputs<'g, T: Real, C> {
    times: &'g [T],
    next: &'g mut usize,
    first: &'g mut bool,
    interpolated: &'g mut usize,
    out: &'g mut Trajectory<T, C>,
    tmp: &'g mut State<T, C>,
}

impl<T: Real, C: Coordinates<T>> GridOutputs<'_, T, C> {
    /// Records the output times in the accepted step that ends at `s` (from the dense
    /// output, the acceleration evaluated there) and those equal to `s.t`; stops the
    /// run after the last one.
    #[inline(never)]
    fn emit<D: Dynamics<T, Coords = C>, P: EmbeddedPair<T>>(
        &mut self,
        pair: &P,
        d: &mut D,
        ws: &mut P::Workspace<C>,
        s: &State<T, C>,
    ) -> Control {
        let times = self.times;
        if !*self.first {
            while *self.next < times.len() && times[*self.next] < s.t {
                let tmp = &mut *self.tmp;
                pair.dense(d, ws, s, times[*self.next], &mut tmp.x, &mut tmp.v);
                tmp.t = times[*self.next];
                d.acceleration(tmp.t, &tmp.x, &tmp.v, &mut tmp.a);
                *self.interpolated += 1;
                self.out.push(tmp, d.energy(&tmp.x, &tmp.v));
                *self.next += 1;
            }
        }
        *self.first = false;
        while *self.next < times.len() && times[*self.next] == s.t {
            self.out.push(s, d.energy(&s.x, &s.v));
            *self.next += 1;
        }
        match *self.next < times.len() {
            true => Control::Continue,
            false => Control::Stop,
        }
    }
}
