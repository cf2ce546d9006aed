//! The driver: from `t0` to `t1`, with output at every step, on a grid, or to an
//! observer.
//!
//! The step functions of the loop (the loop variants here, each method's `advance`, the
//! α-methods' and the pairs' stages) are forced inline in builds without debug
//! assertions only: a debug build calls them, where forcing would copy each method's
//! step into every loop variant for every system and output a program runs.

use super::output::{Output, Recorder};
use super::{Control, Dynamics, Forced, Integrator, State, Stats, Trajectory, copy_state, finite};
use crate::error::{Result, VibrationError};
use crate::forcing::Load;
use crate::system::Coordinates;
use crate::{Real, SecondOrderSystem};

/// Progress of a long run, passed to the callback of
/// [`Simulation::on_progress`].
///
/// # Examples
///
/// ```
/// use vibration::integrate::Progress;
/// let p = Progress { t: 2.5, t0: 0.0, t1: 10.0, steps: 250 };
/// assert_eq!(p.fraction(), 0.25);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Progress<T> {
    /// Time reached (s).
    pub t: T,
    /// Start of the span (s).
    pub t0: T,
    /// End of the span (s).
    pub t1: T,
    /// Steps taken.
    pub steps: usize,
}

impl<T: Real> Progress<T> {
    /// The fraction of the span done, in `[0, 1]`.
    pub fn fraction(&self) -> T {
        if self.t1 > self.t0 {
            (self.t - self.t0) / (self.t1 - self.t0)
        } else {
            T::one()
        }
    }
}

type ProgressFn<'p, T> = Box<dyn FnMut(&Progress<T>) + 'p>;

/// An initial-value problem ready to run on any [`Integrator`]: dynamics, initial state
/// (at rest unless [`initial`](Self::initial) is given) and span.
///
/// # Examples
///
/// The same problem on three methods, with the output at every step, on a grid, and to
/// an observer that stops at the first peak:
///
/// ```
/// use vibration::integrate::{Control, Output, RungeKutta4, SemiImplicitEuler, Simulation};
/// use vibration::prelude::*;
/// let s = MassSpringDamper::new(1.0, 0.2, 4.0)?;
/// let f = Step::constant(4.0)?; // static deflection 1 m
/// let mut sim = Simulation::new(&s, &f).span(0.0, 20.0)?;
///
/// let every = sim.run(&RungeKutta4.with_step(0.01), Output::steps())?;
/// assert_eq!(every.len(), 2001);
/// let grid = sim.run(&RungeKutta4.with_step(0.01), Output::at(&[5.0, 10.0, 15.005]))?;
/// let exact = s.step_response(f)?;
/// // Between steps (15.005 is mid-step), at RK4's own accuracy for h = 0.01.
/// assert!((grid.displacements()[2] - exact.at(15.005)?.x).abs() < 2e-8);
///
/// let mut peak = 0.0;
/// let out = sim.run(&SemiImplicitEuler.with_step(1e-4), Output::observe(&mut |st| {
///     if st.v < 0.0 { peak = st.x; Control::Stop } else { Control::Continue }
/// }))?;
/// let end = out.last().unwrap(); // an observer's run records its last state
/// assert!(out.stats().stopped && (peak - exact.at(end.t)?.x).abs() < 1e-3);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
pub struct Simulation<'p, T: Real, D: Dynamics<T>> {
    pub(super) dynamics: D,
    pub(super) check: Result<()>,
    pub(super) x0: D::Coords,
    pub(super) v0: D::Coords,
    pub(super) t0: T,
    pub(super) t1: T,
    pub(super) max_steps: usize,
    pub(super) progress: Option<(usize, ProgressFn<'p, T>)>,
}

impl<T: Real, D: Dynamics<T> + core::fmt::Debug> core::fmt::Debug for Simulation<'_, T, D> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("Simulation")
            .field("dynamics", &self.dynamics)
            .field("x0", &self.x0)
            .field("v0", &self.v0)
            .field("t0", &self.t0)
            .field("t1", &self.t1)
            .field("max_steps", &self.max_steps)
            .finish_non_exhaustive()
    }
}

/// The default step budget.
const MAX_STEPS: usize = 100_000_000;

impl<'a, T: Real, S: SecondOrderSystem<T>, L: Load<T>> Simulation<'a, T, Forced<'a, T, S, L>> {
    /// `system` under `load`, from rest, over an empty span (set it with
    /// [`span`](Self::span)).
    ///
    /// A load of the wrong size is reported by [`span`](Self::span) and by every run
    /// ([`LoadSize`](VibrationError::LoadSize)).
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::integrate::Simulation;
    /// use vibration::prelude::*;
    /// let chain = MdofSystem::chain(&[ChainLink { mass: 1.0, stiffness: 1.0, damping: 0.0 }; 3])?;
    /// let f = Step::constant(1.0)?; // one entry for three DOF
    /// let err = Simulation::new(&chain, &f).span(0.0, 1.0).unwrap_err();
    /// assert_eq!(err, VibrationError::LoadSize { expected: 3, got: 1 });
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn new(system: &'a S, load: &'a L) -> Self {
        let check = load.check_dof(system.dof());
        let dynamics = Forced {
            system,
            load,
            f: system.zero_coords(),
            tf: T::lit(f64::NAN),
            undamped: system.damping_structure().is_undamped(),
        };
        Self::build(dynamics, check)
    }
}

impl<'p, T: Real, D: Dynamics<T>> Simulation<'p, T, D> {
    /// Any [`Dynamics`] (a nonlinear model of your own), from rest, over an empty span.
    ///
    /// # Examples
    ///
    /// See [`Dynamics`].
    pub fn from_dynamics(dynamics: D) -> Self {
        Self::build(dynamics, Ok(()))
    }

    fn build(dynamics: D, check: Result<()>) -> Self {
        let z = dynamics.zero_coords();
        Self {
            x0: z.clone(),
            v0: z,
            dynamics,
            check,
            t0: T::zero(),
            t1: T::zero(),
            max_steps: MAX_STEPS,
            progress: None,
        }
    }

    /// Sets the initial displacements `x0` and velocities `v0` (validated by the runs:
    /// finite, one entry per degree of freedom).
    ///
    /// ```
    /// use vibration::integrate::{Output, RungeKutta4, Simulation};
    /// use vibration::prelude::*;
    /// let s = MassSpringDamper::new(1.0, 0.0, 1.0)?;
    /// let f = Step::constant(0.0)?;
    /// let run = Simulation::new(&s, &f).initial(0.0, 1.0).span(0.0, 0.0)?.run(&RungeKutta4.with_step(0.1), Output::steps())?;
    /// assert_eq!((run.last().unwrap().x, run.last().unwrap().v), (0.0, 1.0));
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn initial(mut self, x0: D::Coords, v0: D::Coords) -> Self {
        self.x0 = x0;
        self.v0 = v0;
        self
    }

    /// Sets the span `[t0, t1]` (s).
    ///
    /// # Errors
    ///
    /// [`NonFinite`](VibrationError::NonFinite) for NaN or infinite times,
    /// [`EndBeforeStart`](VibrationError::EndBeforeStart) for `t1 < t0`, and a load of
    /// the wrong size ([`LoadSize`](VibrationError::LoadSize)).
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::integrate::Simulation;
    /// use vibration::prelude::*;
    /// let s = MassSpringDamper::new(1.0, 0.0, 1.0)?;
    /// let f = Step::constant(0.0)?;
    /// let err = Simulation::new(&s, &f).span(1.0, 0.0).unwrap_err();
    /// assert_eq!(err, VibrationError::EndBeforeStart { t0: 1.0, t1: 0.0 });
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn span(mut self, t0: T, t1: T) -> Result<Self> {
        self.t0 = t0;
        self.t1 = t1;
        self.validate_span()?;
        Ok(self)
    }

    /// Sets the step budget (default 10⁸; at most 2⁵³ whatever `n` is, so that every
    /// grid time `t₀ + k h` has an exact step count `k`).
    ///
    /// ```
    /// use vibration::integrate::{Output, RungeKutta4, Simulation};
    /// use vibration::prelude::*;
    /// let s = MassSpringDamper::new(1.0, 0.0, 1.0)?;
    /// let f = Step::constant(0.0)?;
    /// let err = Simulation::new(&s, &f).span(0.0, 1.0)?.max_steps(10).run(&RungeKutta4.with_step(0.01), Output::steps()).unwrap_err();
    /// assert!(matches!(err, VibrationError::MaxStepsExceeded { steps: 10, .. }));
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn max_steps(mut self, n: usize) -> Self {
        self.max_steps = n;
        self
    }

    /// Calls `callback` every `every` steps (at least 1; accepted steps of an adaptive
    /// method) and after the last with the [`Progress`] of the run: for a progress bar
    /// or a log line.
    ///
    /// ```
    /// use vibration::integrate::{Output, RungeKutta4, Simulation};
    /// use vibration::prelude::*;
    /// let s = MassSpringDamper::new(1.0, 0.0, 1.0)?;
    /// let f = Step::constant(0.0)?;
    /// let mut seen = Vec::new();
    /// Simulation::new(&s, &f)
    ///     .span(0.0, 1.0)?
    ///     .on_progress(250, |p| seen.push(p.fraction()))
    ///     .run(&RungeKutta4.with_step(1e-3), Output::steps())?;
    /// assert_eq!(seen, vec![0.25, 0.5, 0.75, 1.0]);
    ///
    /// // An adaptive run: every 100 accepted steps, and at the end.
    /// let (mut reports, mut last) = (0, 0.0);
    /// let dp = vibration::integrate::DormandPrince54::new(1e-10, 1e-10)?;
    /// let run = Simulation::new(&s, &f)
    ///     .initial(1.0, 0.0)
    ///     .span(0.0, 10.0)?
    ///     .on_progress(100, |p| (reports, last) = (reports + 1, p.fraction()))
    ///     .run(&dp, Output::end())?;
    /// assert_eq!(last, 1.0);
    /// assert_eq!(reports, run.stats().steps.div_ceil(100));
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn on_progress(mut self, every: usize, callback: impl FnMut(&Progress<T>) + 'p) -> Self {
        self.progress = Some((every.max(1), Box::new(callback)));
        self
    }

    /// The dynamics being integrated.
    pub fn dynamics(&self) -> &D {
        &self.dynamics
    }

    pub(super) fn validate_span(&self) -> Result<()> {
        self.check.clone()?;
        crate::error::finite("t0", self.t0)?;
        crate::error::finite("t1", self.t1)?;
        if self.t1 < self.t0 {
            return Err(VibrationError::EndBeforeStart {
                t0: self.t0.to_f64(),
                t1: self.t1.to_f64(),
            });
        }
        Ok(())
    }

    /// Runs `method` (a fixed-step method at its step, [`Fixed`], an adaptive one at
    /// its tolerances, [`Adaptive`](super::Adaptive), or the run-time choice
    /// [`Method`](super::Method)) over the span, recording `output` (every step, given
    /// times, or an observer; and events).
    ///
    /// # Errors
    ///
    /// For every method: a bad span or initial state
    /// ([`StateSize`](VibrationError::StateSize),
    /// [`NonFinite`](VibrationError::NonFinite), as [`span`](Self::span));
    /// [`Diverged`](VibrationError::Diverged) if the state or its energy becomes
    /// infinite; [`TooLarge`](VibrationError::TooLarge) if memory cannot hold the
    /// recorded trajectory; for [`Output::at`],
    /// [`UnsortedSamples`](VibrationError::UnsortedSamples) or
    /// [`OutsideSpan`](VibrationError::OutsideSpan) for bad output times;
    /// [`Overflow`](VibrationError::Overflow) if an output between steps (on the grid or
    /// at an event) overflows; a
    /// [`NonFinite`](VibrationError::NonFinite) event function; the method's own
    /// refusal (such as [`DampingNotSupported`](VibrationError::DampingNotSupported)).
    ///
    /// Fixed step: [`InvalidStep`](VibrationError::InvalidStep) for `h ≤ 0`, NaN or
    /// infinite; [`StepSizeUnderflow`](VibrationError::StepSizeUnderflow) if `h` is
    /// below the resolution of `t`; [`MaxStepsExceeded`](VibrationError::MaxStepsExceeded)
    /// if the span needs more steps than the budget;
    /// [`UnstableStep`](VibrationError::UnstableStep) if `h` is past the method's
    /// stability limit on a mode of the system ([`Scheme::stable_step`](super::Scheme::stable_step)), checked
    /// before the first step.
    ///
    /// Adaptive: [`MaxStepsExceeded`](VibrationError::MaxStepsExceeded) when the step
    /// budget runs out, [`StepSizeUnderflow`](VibrationError::StepSizeUnderflow) when
    /// the step falls below the method's minimum or the resolution of `t` (both carry
    /// `t` and the count), [`StateSize`](VibrationError::StateSize) for per-component
    /// tolerances of the wrong length.
    ///
    /// # Examples
    ///
    /// See [`Simulation`] and [`Output`].
    pub fn run<S: Solver<T, D>>(
        &mut self,
        method: &S,
        output: Output<'_, T, D::Coords>,
    ) -> Result<Trajectory<T, D::Coords>> {
        self.validate_span()?;
        let mut rec = Recorder::new(output, (self.t0, self.t1))?;
        let stats = method.solve(self, &mut rec)?;
        let mut out = rec.finish(&self.dynamics)?;
        out.stats = stats;
        Ok(out)
    }

    /// Validates the span and the initial state.
    pub(super) fn validate_initial(&self) -> Result<()> {
        self.validate_span()?;
        let n = self.dynamics.dof();
        for (name, c) in [
            ("initial displacement", &self.x0),
            ("initial velocity", &self.v0),
        ] {
            let s = c.as_slice();
            if s.len() != n {
                return Err(VibrationError::StateSize {
                    expected: n,
                    got: s.len(),
                });
            }
            for &x in s {
                crate::error::finite(name, x)?;
            }
        }
        Ok(())
    }

    /// Validates and returns the number of steps.
    pub(super) fn plan(&self, h: T) -> Result<usize> {
        self.validate_initial()?;
        if !(h.finite() && h > T::zero()) {
            return Err(VibrationError::InvalidStep { h: h.to_f64() });
        }
        let span = self.t1 - self.t0;
        if span == T::zero() {
            return Ok(0);
        }
        let tmax = self.t0.abs().max(self.t1.abs());
        if tmax + h == tmax {
            return Err(VibrationError::StepSizeUnderflow {
                t: self.t0.to_f64(),
                h: h.to_f64(),
            });
        }
        let r = (span / h).to_f64();
        let k = r.round();
        let steps = if (r - k).abs() <= 1e-9 * k.max(1.0) {
            k
        } else {
            r.ceil()
        }
        .max(1.0);
        // The budget, and at most 2⁵³ steps (the grid's step count is an exact f64).
        // (Through u64: `1 << 53` does not fit a 32-bit usize.)
        let budget = (self.max_steps as u64).min(1 << 53) as usize;
        if steps > budget as f64 {
            return Err(VibrationError::MaxStepsExceeded {
                t: (self.t0 + h * T::lit(budget as f64)).to_f64(),
                steps: budget,
            });
        }
        Ok(steps as usize)
    }

    /// The fixed-step loop: `n` steps of `h` on the grid `t0 + k h`, the last one ending
    /// exactly at `t1`. `sink` sees the initial state and every step.
    pub(super) fn drive<I: Integrator<T, D>>(
        &mut self,
        method: &I,
        h: T,
        n: usize,
        mut sink: impl FnMut(&mut D, &mut I::Workspace, &State<T, D::Coords>) -> Control,
    ) -> Result<(Stats, State<T, D::Coords>)> {
        let (mut run, mut stats) = self.start(method, h, n)?;
        let d = &mut self.dynamics;
        let ws = run.ws.as_mut().expect("made by `start`");
        if sink(d, ws, &run.s) == Control::Stop {
            stats.stopped = n > 0;
            return Ok((stats, run.s));
        }
        let every = self.progress.as_ref().map_or(usize::MAX, |p| p.0);
        let per_step = {
            let info = method.info();
            info.evaluations_per_step as usize + usize::from(info.algorithmic_acceleration)
        };
        // The last state known finite, and the steps taken to it.
        let mut checkpoint = (0, run.s.clone());
        // The steps run in blocks that end at a finiteness check (every 128 steps), a
        // progress report or the last step; inside a block a step is the method's step
        // and the observer, nothing else (see `Run::block`). A non-finite displacement
        // or velocity stays non-finite (every method's update carries x and v on, and
        // NaN or ∞ times anything is not finite), so none is missed between checks; the
        // first non-finite step is then found exactly by stepping again from the last
        // checked state. (An observer may have seen up to 127 states past it. The
        // α-methods' shown state, whose true acceleration is not carried on, is checked
        // at every step.)
        let mut k = 0;
        while k < n {
            let (end, stop) = if k + 1 == n {
                run.last(d)
            } else {
                let next_report = (k / every).saturating_add(1).saturating_mul(every);
                let end = ((k | 127) + 1).min(n - 1).min(next_report);
                run.block(d, (k, end), &mut sink)
            };
            k = end;
            stats.steps = k;
            stats.evaluations = 1 + k * per_step + run.restarts;
            let last = k == n;
            if !stop {
                // (A stopped block's last state was shown already.)
                shown_state(d, &run.s, &mut run.shown);
            }
            let check = stop || last || k & 127 == 0 || run.shown.is_some();
            if check && !run.finite() {
                let found = (run.s.t, k);
                return Err(replay(method, d, checkpoint, run.grid, found));
            }
            if let Some((every, f)) = &mut self.progress
                && (k.is_multiple_of(*every) || last || stop)
            {
                f(&Progress {
                    t: run.s.t,
                    t0: self.t0,
                    t1: self.t1,
                    steps: k,
                });
            }
            if stop {
                // The observer stopped the run inside the block.
                stats.stopped = true;
                break;
            }
            if k & 127 == 0 {
                checkpoint.0 = k;
                copy_state(&run.s, &mut checkpoint.1);
            }
            let ws = run
                .ws
                .as_mut()
                .expect("the workspace is back after every block");
            if sink(d, ws, run.shown.as_ref().unwrap_or(&run.s)) == Control::Stop {
                if !run.finite() {
                    let found = (run.s.t, k);
                    return Err(replay(method, d, checkpoint, run.grid, found));
                }
                stats.stopped = !last;
                break;
            }
        }
        Ok((stats, run.shown.unwrap_or(run.s)))
    }

    /// The run before its first step: the stability check, the method's workspace and
    /// the initial state with its acceleration (an error if it is not finite).
    fn start<'m, I: Integrator<T, D>>(
        &mut self,
        method: &'m I,
        h: T,
        n: usize,
    ) -> Result<(Run<'m, T, D, I>, Stats)> {
        // A step longer than the span is one step of the span's length.
        let span = self.t1 - self.t0;
        let h_first = if n == 1 { h.min(span) } else { h };
        if n > 0 {
            // The longest step of the run: the last one may be a little longer than `h`
            // (a span within 1e-9 of a whole number of steps is not given a sliver).
            // (Beyond the rounding of `span − (n − 1) h`.)
            let last = span - h * T::lit((n - 1) as f64);
            let longer = last > h + T::lit(4.0) * T::epsilon() * span.abs();
            super::stability::check(method, &self.dynamics, if longer { last } else { h_first })?;
        }
        let ws = method.workspace(&self.dynamics, h_first)?;
        let d = &mut self.dynamics;
        let mut s = State {
            t: self.t0,
            x: self.x0.clone(),
            v: self.v0.clone(),
            a: d.zero_coords(),
        };
        d.acceleration(s.t, &s.x, &s.v, &mut s.a);
        if !finite(&s) {
            return Err(VibrationError::Diverged {
                t: s.t.to_f64(),
                steps: 0,
            });
        }
        let (t0, t1) = (self.t0, self.t1);
        let run = Run {
            method,
            ws: Some(ws),
            shown: method.info().algorithmic_acceleration.then(|| s.clone()),
            spare: Some(s.clone()),
            s,
            grid: (t0, t1, h, n),
            jump: Jump::new(d, t0, (t0, t1, h)),
            restarts: 0,
        };
        let stats = Stats {
            evaluations: 1,
            ..Stats::default()
        };
        Ok((run, stats))
    }
}

/// The step `k` of `n` on the grid of `[t0, t1]` with step `h`, from `t` (= tₖ): its
/// size and its end time (see [`interior`] and [`final_step`]).
#[inline(always)]
fn grid<T: Real>(t0: T, t1: T, h: T, k: usize, n: usize, t: T) -> (T, T) {
    if k + 1 == n {
        final_step(t1, h, t)
    } else {
        interior(t0, h, k)
    }
}

/// Step k (not the last) ends at the grid time t₀ + (k + 1) h, handed to the method so
/// that it evaluates the load there, not at the rounded `tₖ + h`: a jump on the grid (a
/// step load's start, a sampled record's end) is then on the same side for both steps
/// that meet there. (`k + 1 ≤ 2⁵³`, see `plan`: the conversion is through `i64`, one
/// instruction on x86-64 where `usize` takes five.)
#[inline(always)]
fn interior<T: Real>(t0: T, h: T, k: usize) -> (T, T) {
    (h, t0 + h * T::lit((k + 1) as i64 as f64))
}

/// The last step, from `t` to `t1`: `t1 − t` is exact (Sterbenz); `h` itself when it
/// lands on t1 already, so that an exact or implicit method need not refactor for a
/// step that differs in the last bit.
#[inline(always)]
fn final_step<T: Real>(t1: T, h: T, t: T) -> (T, T) {
    (if t + h == t1 { h } else { t1 - t }, t1)
}

/// The moving parts of a fixed-step run, between the blocks of [`Run::block`].
struct Run<'m, T: Real, D: Dynamics<T>, I: Integrator<T, D>> {
    method: &'m I,
    /// The method's workspace: always there between blocks (a block moves it into a
    /// local of its own, see `Run::steps`).
    ws: Option<I::Workspace>,
    s: State<T, D::Coords>,
    /// Storage a block swaps with `s` for the same reason.
    spare: Option<State<T, D::Coords>>,
    /// For the α-methods: the state handed out, with the true acceleration.
    shown: Option<State<T, D::Coords>>,
    /// `(t0, t1, h, n)`.
    grid: (T, T, T, usize),
    /// The load's next declared discontinuity.
    jump: Jump<T>,
    /// Restarts at jumps (one more evaluation each).
    restarts: usize,
}

impl<T: Real, D: Dynamics<T>, I: Integrator<T, D>> Run<'_, T, D, I> {
    /// The steps `k0..end` (not the run's last) as [`steps`](Self::steps), without a
    /// check for the load's jumps if none is left (`next_jump` found none after some
    /// time: there is none later either), as for a harmonic load from the start. One
    /// loop per case, so that a one-DOF step carries no branch on either (it pays on one
    /// DOF, not on many).
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn block(
        &mut self,
        d: &mut D,
        range: (usize, usize),
        sink: &mut impl FnMut(&mut D, &mut I::Workspace, &State<T, D::Coords>) -> Control,
    ) -> (usize, bool) {
        match (self.jump.at.finite(), self.shown.is_some()) {
            (true, true) => self.steps::<true, true>(d, range, sink),
            (true, false) => self.steps::<true, false>(d, range, sink),
            (false, true) => self.steps::<false, true>(d, range, sink),
            (false, false) => self.steps::<false, false>(d, range, sink),
        }
    }

    /// The steps `k0..end` of the grid's interior, the observer after each but the
    /// block's last (the caller checks finiteness and reports progress first). Returns
    /// the steps taken and whether the observer stopped the run. `JUMPS`: whether a
    /// step may reach a jump of the load; `SHOWN`: whether the observer is handed a copy
    /// with the true acceleration (the α-methods).
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn steps<const JUMPS: bool, const SHOWN: bool>(
        &mut self,
        d: &mut D,
        (k0, end): (usize, usize),
        sink: &mut impl FnMut(&mut D, &mut I::Workspace, &State<T, D::Coords>) -> Control,
    ) -> (usize, bool) {
        let Run {
            method,
            ws: run_ws,
            s: run_s,
            spare,
            shown,
            grid: (t0, _, h, _),
            jump,
            restarts,
        } = self;
        let (t0, h) = (*t0, *h);
        // The block steps a state and a workspace of its own (moved or swapped in and
        // out, no copy of the coordinates' storage), whose addresses nothing outside the
        // loop holds: the compiler may keep them in registers.
        let mut ws = run_ws
            .take()
            .expect("the workspace is back after every block");
        let mut st = spare.take().unwrap_or_else(|| run_s.clone());
        core::mem::swap(&mut st, run_s);
        let (ws_l, s) = (&mut ws, &mut st);
        let done = 'block: {
            for k in k0..end - 1 {
                let step = interior(t0, h, k);
                *restarts +=
                    usize::from(grid_step::<_, _, _, JUMPS>(*method, d, ws_l, s, step, jump));
                let out = match SHOWN {
                    true => {
                        // The true acceleration is not carried on, so it may overflow at
                        // one step alone: checked at every step (before the observer sees
                        // it), and the run ends there, as if stopped, for the caller's
                        // check.
                        let out = shown_state(d, s, shown);
                        if !finite(out) {
                            break 'block (k + 1, true);
                        }
                        out
                    }
                    false => &*s,
                };
                if sink(d, ws_l, out) == Control::Stop {
                    break 'block (k + 1, true);
                }
            }
            let step = interior(t0, h, end - 1);
            *restarts += usize::from(grid_step::<_, _, _, JUMPS>(*method, d, ws_l, s, step, jump));
            (end, false)
        };
        core::mem::swap(&mut st, run_s);
        *spare = Some(st);
        *run_ws = Some(ws);
        done
    }

    /// Whether the state, and the state shown with the true acceleration, are finite.
    fn finite(&self) -> bool {
        finite(&self.s) && self.shown.as_ref().is_none_or(finite)
    }

    /// The run's last step, to `t1`. Returns the steps taken (all) and `false`.
    fn last(&mut self, d: &mut D) -> (usize, bool) {
        let (_, t1, h, n) = self.grid;
        let step = final_step(t1, h, self.s.t);
        let (s, jump) = (&mut self.s, &mut self.jump);
        let ws = self
            .ws
            .as_mut()
            .expect("the workspace is back after every block");
        self.restarts += usize::from(step_on_grid(self.method, d, ws, s, step, jump));
        (n, false)
    }
}

/// The state handed to the observer: the step's state, or for the α-methods (whose
/// state carries the algorithmic acceleration) a copy with the true acceleration.
#[cfg_attr(not(debug_assertions), inline(always))]
fn shown_state<'s, T: Real, D: Dynamics<T>>(
    d: &mut D,
    s: &'s State<T, D::Coords>,
    shown: &'s mut Option<State<T, D::Coords>>,
) -> &'s State<T, D::Coords> {
    match shown {
        Some(o) => {
            copy_state(s, o);
            d.acceleration(o.t, &o.x, &o.v, &mut o.a);
            &*o
        }
        None => s,
    }
}

/// The load's next declared jump after `t` (∞ if none, or if the load declares one
/// that is not after `t`). A fixed step passes over kinks as over any other time: it
/// cannot end at one unless the grid does, and the state carries across it.
fn next_jump<T: Real, D: Dynamics<T>>(d: &D, t: T) -> T {
    match d.next_jump(t) {
        Some(td) if td > t => td,
        _ => T::lit(f64::INFINITY),
    }
}

/// The load's next declared jump `at` (∞ if none) and how close to a grid time counts
/// as on it: `tol = 4 ε (|t₀| + |t₁| + h)`, the rounding of the grid times
/// `t₀ + k h` (relative to the grid's scale, so that a jump at t = 0 on a grid from
/// t₀ < 0 is on it too).
#[derive(Clone, Copy)]
struct Jump<T> {
    at: T,
    tol: T,
}

impl<T: Real> Jump<T> {
    fn new<D: Dynamics<T>>(d: &D, t: T, (t0, t1, h): (T, T, T)) -> Self {
        Self {
            at: next_jump(d, t),
            tol: T::lit(4.0) * T::epsilon() * (t0.abs() + t1.abs() + h),
        }
    }
}

/// One step of the grid, `(hk, tk1)` from [`grid`] (or [`interior`] and [`final_step`]).
/// A declared jump of the load at the step's end (within `jump.tol` of its grid time,
/// on either side) is integrated up to, not across: the
/// step's end stages see the load just before it, and the state at the grid time
/// restarts with the acceleration after it (returns `true`: one more evaluation).
/// Without this, RK4, Newmark and the first-order hold dropped to first order on a step
/// load switched on at a grid time. `jump` is the next declared discontinuity, kept up
/// to date.
#[cfg_attr(not(debug_assertions), inline(always))]
fn step_on_grid<T: Real, D: Dynamics<T>, I: Integrator<T, D>>(
    method: &I,
    d: &mut D,
    ws: &mut I::Workspace,
    s: &mut State<T, D::Coords>,
    (hk, tk1): (T, T),
    jump: &mut Jump<T>,
) -> bool {
    if jump.at > tk1 + jump.tol {
        method.advance(d, ws, s, hk, tk1);
        return false;
    }
    landing_step(method, d, ws, s, hk, tk1, jump)
}

/// [`step_on_grid`], or without the check for a jump (`JUMPS` false: none is left).
#[cfg_attr(not(debug_assertions), inline(always))]
fn grid_step<T: Real, D: Dynamics<T>, I: Integrator<T, D>, const JUMPS: bool>(
    method: &I,
    d: &mut D,
    ws: &mut I::Workspace,
    s: &mut State<T, D::Coords>,
    (hk, tk1): (T, T),
    jump: &mut Jump<T>,
) -> bool {
    if JUMPS {
        step_on_grid(method, d, ws, s, (hk, tk1), jump)
    } else {
        method.advance(d, ws, s, hk, tk1);
        false
    }
}

/// The step of [`step_on_grid`] that reaches (or passes) the next jump: out of line, to
/// keep the common step small (jumps are rare: a sampled record's samples are kinks,
/// not jumps, and never come here).
#[inline(never)]
fn landing_step<T: Real, D: Dynamics<T>, I: Integrator<T, D>>(
    method: &I,
    d: &mut D,
    ws: &mut I::Workspace,
    s: &mut State<T, D::Coords>,
    hk: T,
    tk1: T,
    jump: &mut Jump<T>,
) -> bool {
    let at = jump.at;
    let at_end = (tk1 - at).abs() <= jump.tol;
    if at_end {
        // The stages end just below the jump and the grid time, whichever is first (the
        // end time differs from the grid time, so exact stepping reads the start load of
        // the next step afresh instead of carrying the load before the jump).
        let before = super::left_of(tk1.min(at), s.t);
        method.advance(d, ws, s, hk, before);
        s.t = tk1;
        d.acceleration_after_jump(tk1, at, &s.x, &s.v, &mut s.a);
    } else {
        // Inside the step: a fixed step cannot stop there (choose h so that the grid
        // hits it).
        method.advance(d, ws, s, hk, tk1);
    }
    jump.at = next_jump(d, tk1.max(at));
    at_end
}

/// Steps again from the last state known finite, checking every step (with the true
/// acceleration, for the α-methods), and reports the first one that is not: the steps
/// are deterministic (the load is a function of t), so this is the step at which the
/// run diverged.
#[cold]
fn replay<T: Real, D: Dynamics<T>, I: Integrator<T, D>>(
    method: &I,
    d: &mut D,
    (from, mut s): (usize, State<T, D::Coords>),
    (t0, t1, h, n): (T, T, T, usize),
    found: (T, usize),
) -> VibrationError {
    let diverged = VibrationError::Diverged {
        t: found.0.to_f64(),
        steps: found.1,
    };
    // A workspace of its own: the run's is not handed out of the loop that owns it.
    let Ok(ws) = &mut method.workspace(d, if n == 1 { h.min(t1 - t0) } else { h }) else {
        return diverged;
    };
    let mut jump = Jump::new(d, s.t, (t0, t1, h));
    let mut shown = method.info().algorithmic_acceleration.then(|| s.clone());
    for k in from..n {
        let step = grid(t0, t1, h, k, n, s.t);
        step_on_grid(method, d, ws, &mut s, step, &mut jump);
        let out = shown_state(d, &s, &mut shown);
        if !(finite(&s) && finite(out)) {
            return VibrationError::Diverged {
                t: s.t.to_f64(),
                steps: k + 1,
            };
        }
    }
    // Only for dynamics whose acceleration is not a function of (t, x, v) alone: where
    // the run found the state non-finite.
    diverged
}

/// A fixed-step method with its step `h` (s): what [`Simulation::run`] takes for
/// one. Made by each method's `with_step` or by [`Fixed::new`] for a method of your own.
///
/// # Examples
///
/// ```
/// use vibration::integrate::{Fixed, Output, RungeKutta4, Simulation};
/// use vibration::prelude::*;
/// let s = MassSpringDamper::new(1.0, 0.0, 1.0)?;
/// let f = Step::constant(0.0)?;
/// let rk4 = Fixed::new(RungeKutta4, 0.1);
/// assert_eq!(rk4, RungeKutta4.with_step(0.1));
/// let run = Simulation::new(&s, &f).initial(1.0, 0.0).span(0.0, 1.0)?.run(&rk4, Output::steps())?;
/// assert_eq!(run.len(), 11);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fixed<T, I> {
    method: I,
    h: T,
}

impl<T: Real, I> Fixed<T, I> {
    /// `method` at step `h` (s; validated by the run:
    /// [`InvalidStep`](VibrationError::InvalidStep) unless finite and positive).
    pub fn new(method: I, h: T) -> Self {
        Self { method, h }
    }

    /// The method.
    pub fn method(&self) -> &I {
        &self.method
    }

    /// The step (s).
    pub fn step(&self) -> T {
        self.h
    }
}

pub(super) mod solve {
    use super::super::output::Recorder;
    use super::super::{Dynamics, Simulation, Stats};
    use crate::Real;
    use crate::error::Result;

    /// How a method runs: the driver it takes (crate-internal).
    pub trait Solve<T: Real, D: Dynamics<T>> {
        /// Runs the simulation's span into the recorder.
        fn solve(
            &self,
            sim: &mut Simulation<'_, T, D>,
            rec: &mut Recorder<'_, T, D::Coords>,
        ) -> Result<Stats>;
    }
}

/// A method ready to run with its step control: [`Fixed`] (a fixed-step method at its
/// step), [`Adaptive`](super::Adaptive) (an embedded pair at its tolerances) and the
/// run-time choice [`Method`](super::Method); what [`Simulation::run`] takes. (Sealed:
/// a method of your own implements [`Integrator`] and runs as [`Fixed`].)
pub trait Solver<T: Real, D: Dynamics<T>>: solve::Solve<T, D> {}

impl<T: Real, D: Dynamics<T>, S: solve::Solve<T, D>> Solver<T, D> for S {}

impl<T: Real, D: Dynamics<T>, I: Integrator<T, D>> solve::Solve<T, D> for Fixed<T, I> {
    fn solve(
        &self,
        sim: &mut Simulation<'_, T, D>,
        rec: &mut Recorder<'_, T, D::Coords>,
    ) -> Result<Stats> {
        let (method, h) = (&self.method, self.h);
        let n = sim.plan(h)?;
        if rec.plain_steps() {
            let len = n.checked_add(1).ok_or(VibrationError::TooLarge {
                name: "trajectory",
                requested: usize::MAX,
            })?;
            rec.reserve_steps(len, sim.dynamics.dof())?;
            let (stats, _) = sim.drive(method, h, n, |_, _, s| {
                rec.push_plain(s);
                Control::Continue
            })?;
            return Ok(stats);
        }
        if rec.plain_end() {
            let (stats, last) = sim.drive(method, h, n, |_, _, _| Control::Continue)?;
            rec.observed(&last, false);
            return Ok(stats);
        }
        if let Some(observer) = rec.plain_observer() {
            let (stats, last) = sim.drive(method, h, n, |_, _, s| observer(s))?;
            rec.observed(&last, stats.stopped);
            return Ok(stats);
        }
        // The state before each step, for the dense output inside it.
        let mut prev: Option<State<T, D::Coords>> = None;
        let (mut stats, _) = sim.drive(method, h, n, |d, ws, s| {
            let r = match &prev {
                None => rec.start(d, s),
                Some(p) => rec.step(d, p.t, s, |d, t, out, _| {
                    method.dense_output(d, ws, p, s, t, out)
                }),
            };
            match &mut prev {
                Some(p) => copy_state(s, p),
                None => prev = Some(s.clone()),
            }
            r.unwrap_or_else(|e| rec.fail(e))
        })?;
        stats.stopped = rec.stopped_before(sim.t1);
        Ok(stats)
    }
}
