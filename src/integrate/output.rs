//! What a run records ([`Output`]), and the recorder every driver feeds: output at
//! every step, on a grid or to an observer, and the events located on the method's
//! dense output.

use super::events::{Event, EventHit};
use super::{Dynamics, State, Trajectory};
use crate::Real;
use crate::error::{Result, VibrationError};
use crate::system::Coordinates;

/// What an observer tells the driver after each step.
///
/// # Examples
///
/// ```
/// use vibration::integrate::Control;
/// assert_ne!(Control::Continue, Control::Stop);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Control {
    /// Go on.
    Continue,
    /// End the run here (the result reports [`Stats::stopped`](super::Stats::stopped)).
    Stop,
}

/// What [`Simulation::run`](super::Simulation::run) records: the states at every step,
/// at given times, the last one only, or handed to an observer, and the [`Event`]s to
/// locate.
///
/// # Examples
///
/// ```
/// use vibration::integrate::{Control, Event, Output, RungeKutta4, Simulation};
/// use vibration::prelude::*;
/// let s = MassSpringDamper::new(1.0, 0.2, 4.0)?;
/// let f = Step::constant(4.0)?;
/// let mut sim = Simulation::new(&s, &f).span(0.0, 1.0)?;
/// let rk4 = RungeKutta4.with_step(0.01);
///
/// assert_eq!(sim.run(&rk4, Output::steps())?.len(), 101);
/// assert_eq!(sim.run(&rk4, Output::at(&[0.25, 0.5]))?.times(), &[0.25, 0.5]);
/// let mut fastest = 0.0_f64;
/// let last = sim.run(&rk4, Output::observe(&mut |st| {
///     fastest = fastest.max(st.v.abs());
///     Control::Continue
/// }))?;
/// assert_eq!(last.len(), 1); // the final state only
/// assert!(fastest > 1.0);
///
/// // The first peak of the step response, located on RK4's interpolant.
/// let peak = [Event::peak(0).terminal()];
/// let mut longer = Simulation::new(&s, &f).span(0.0, 5.0)?;
/// let run = longer.run(&rk4, Output::steps().with_events(&peak))?;
/// let t_peak = run.events()[0].state.t;
/// let wd = s.damped_natural_frequency().unwrap().value(); // the first peak at π/ω_d
/// assert!((t_peak - std::f64::consts::PI / wd).abs() < 1e-8);
/// assert_eq!(run.last().unwrap().t, t_peak); // a terminal event ends the run
/// # Ok::<(), vibration::VibrationError>(())
/// ```
pub struct Output<'o, T, C> {
    sink: Sink<'o, T, C>,
    events: &'o [Event<'o, T>],
}

impl<'o, T, C> Output<'o, T, C> {
    /// The initial state and every step's.
    pub fn steps() -> Self {
        Self {
            sink: Sink::Steps,
            events: &[],
        }
    }

    /// The states at `times` (s, non-decreasing, within the span): a step's own state
    /// where a time is a step's end, else the method's dense output inside the step
    /// that holds it (the acceleration evaluated there).
    pub fn at(times: &'o [T]) -> Self {
        Self {
            sink: Sink::At { times, next: 0 },
            events: &[],
        }
    }

    /// The state at the end of the run only: at the span's end, or where a terminal
    /// event stopped it. The cheapest output, for a final value.
    ///
    /// ```
    /// use vibration::integrate::{Output, RungeKutta4, Simulation};
    /// use vibration::prelude::*;
    /// let s = MassSpringDamper::new(1.0, 0.0, 1.0)?;
    /// let f = Step::constant(0.0)?;
    /// let run = Simulation::new(&s, &f)
    ///     .initial(1.0, 0.0)
    ///     .span(0.0, std::f64::consts::TAU)?
    ///     .run(&RungeKutta4.with_step(1e-3), Output::end())?;
    /// assert_eq!(run.len(), 1);
    /// assert!((run.last().unwrap().x - 1.0).abs() < 1e-12); // one period: back to the start
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn end() -> Self {
        Self {
            sink: Sink::End,
            events: &[],
        }
    }

    /// Every state (the initial one and every step's) handed to `observer`, which may
    /// stop the run; only the last state is recorded.
    pub fn observe(observer: &'o mut dyn FnMut(&State<T, C>) -> Control) -> Self {
        Self {
            sink: Sink::Observe(observer),
            events: &[],
        }
    }

    /// Also locates `events` on the method's dense output (reported in
    /// [`Trajectory::events`]); a terminal one ends the run there, its state the last
    /// recorded (for [`steps`](Self::steps), [`end`](Self::end) and
    /// [`observe`](Self::observe)).
    pub fn with_events(mut self, events: &'o [Event<'o, T>]) -> Self {
        self.events = events;
        self
    }
}

impl<T, C> core::fmt::Debug for Output<'_, T, C> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        let kind = match &self.sink {
            Sink::Steps => "steps".to_string(),
            Sink::At { times, .. } => format!("at {} times", times.len()),
            Sink::Observe(_) => "observer".to_string(),
            Sink::End => "end".to_string(),
        };
        f.debug_struct("Output")
            .field("output", &kind)
            .field("events", &self.events.len())
            .finish()
    }
}

/// An observer of the states of a run.
type Observer<'o, T, C> = dyn FnMut(&State<T, C>) -> Control + 'o;

/// Where the recorder's outputs go.
enum Sink<'o, T, C> {
    Steps,
    At { times: &'o [T], next: usize },
    Observe(&'o mut dyn FnMut(&State<T, C>) -> Control),
    End,
}

/// The recorder the drivers feed: the output, the events and their locations, and the
/// trajectory being built. A driver calls [`start`](Self::start) with the initial state
/// and [`step`](Self::step) after every accepted step with the step's dense output;
/// both answer whether to go on.
pub struct Recorder<'o, T: Real, C> {
    sink: Sink<'o, T, C>,
    events: &'o [Event<'o, T>],
    /// Each event's value at the last step's end.
    g_old: Vec<T>,
    pub(super) trajectory: Trajectory<T, C>,
    hits: Vec<EventHit<T, C>>,
    probe: Option<State<T, C>>,
    /// The time at which a terminal event or the observer ended the run.
    stopped_at: Option<T>,
    /// Whether the outputs are all made (a grid's last time): the run may end.
    pub(super) done: bool,
    /// The error that ended the run from inside a driver's callback.
    error: Option<VibrationError>,
}

impl<'o, T: Real, C: Coordinates<T>> Recorder<'o, T, C> {
    /// A recorder for `output` over `[t0, t1]`.
    pub(super) fn new(output: Output<'o, T, C>, (t0, t1): (T, T)) -> Result<Self> {
        let Output { sink, events } = output;
        if let Sink::At { times, .. } = &sink {
            check_times(times, t0, t1)?;
        }
        let trajectory = match &sink {
            Sink::At { times, .. } => Trajectory::try_with_capacity(times.len(), 0)?,
            _ => Trajectory::with_capacity(0),
        };
        Ok(Self {
            sink,
            events,
            g_old: Vec::new(),
            trajectory,
            hits: Vec::new(),
            probe: None,
            stopped_at: None,
            done: false,
            error: None,
        })
    }

    /// Whether the run records every step and watches no event: the driver's plain
    /// loop, which pushes each state itself.
    pub(super) fn plain_steps(&self) -> bool {
        matches!(self.sink, Sink::Steps) && self.events.is_empty()
    }

    /// The observer, when the run hands every state to one and watches no event: the
    /// driver's plain loop calls it itself (then [`observed`](Self::observed)).
    pub(super) fn plain_observer(&mut self) -> Option<&mut Observer<'o, T, C>> {
        match (&mut self.sink, self.events.is_empty()) {
            (Sink::Observe(f), true) => Some(&mut **f),
            _ => None,
        }
    }

    /// Whether the run records its last state only and watches no event: the driver's
    /// plain loop, with nothing done between the steps (then [`observed`](Self::observed)).
    pub(super) fn plain_end(&self) -> bool {
        matches!(self.sink, Sink::End) && self.events.is_empty()
    }

    /// The end of a run of [`plain_observer`](Self::plain_observer) or
    /// [`plain_end`](Self::plain_end): its last state, and
    /// whether the observer stopped it there.
    pub(super) fn observed(&mut self, last: &State<T, C>, stopped: bool) {
        self.trajectory.set_last(last);
        if stopped {
            self.stopped_at = Some(last.t);
        }
    }

    /// Room for `n` states of `dof` coordinates in the trajectory, when every step is
    /// recorded and the count is known (a fixed-step run).
    pub(super) fn reserve_steps(&mut self, n: usize, dof: usize) -> Result<()> {
        if matches!(self.sink, Sink::Steps) {
            self.trajectory = Trajectory::try_with_capacity(n, dof)?;
        }
        Ok(())
    }

    /// Records the state in the plain loop of [`plain_steps`](Self::plain_steps).
    #[inline(always)]
    pub(super) fn push_plain(&mut self, s: &State<T, C>) {
        self.trajectory.push_state(s);
    }

    /// Keeps the error that ends a run from inside a driver's callback; returns
    /// [`Control::Stop`].
    pub(super) fn fail(&mut self, e: VibrationError) -> Control {
        self.error = Some(e);
        Control::Stop
    }

    /// The initial state.
    pub(super) fn start<D: Dynamics<T, Coords = C>>(
        &mut self,
        d: &mut D,
        s: &State<T, C>,
    ) -> Result<Control> {
        self.g_old.clear();
        for e in self.events {
            self.g_old.push(event_value(e, s)?);
        }
        self.probe =
            (!self.events.is_empty() || matches!(self.sink, Sink::At { .. })).then(|| s.clone());
        self.emit(d, s)
    }

    /// The step from `t_old` to `s.t`, with `dense(d, t, out, with_a)` writing the
    /// state at `t` inside it (`x` and `v`; `a` too when `with_a`). Locates the events in `(t_old, s.t]`, makes
    /// the outputs in it, and ends the run at a terminal event.
    #[inline]
    pub(super) fn step<D: Dynamics<T, Coords = C>>(
        &mut self,
        d: &mut D,
        t_old: T,
        s: &State<T, C>,
        dense: impl FnMut(&mut D, T, &mut State<T, C>, bool) -> Result<()>,
    ) -> Result<Control> {
        // Nothing inside the step to locate or output: the step's end is all.
        if self.events.is_empty() && !matches!(self.sink, Sink::At { .. }) {
            return self.emit(d, s);
        }
        self.step_inside(d, t_old, s, dense)
    }

    /// [`step`](Self::step) with events to locate or outputs inside the step.
    fn step_inside<D: Dynamics<T, Coords = C>>(
        &mut self,
        d: &mut D,
        t_old: T,
        s: &State<T, C>,
        mut dense: impl FnMut(&mut D, T, &mut State<T, C>, bool) -> Result<()>,
    ) -> Result<Control> {
        let mut end = None;
        if !self.events.is_empty() {
            end = self.locate_events(d, t_old, s, &mut dense)?;
        }
        let (t_end, state) = match end {
            Some(i) => (self.hits[i].state.t, None),
            None => (s.t, Some(s)),
        };
        // Outputs strictly inside the step (before a terminal event).
        if let Sink::At { times, next } = &mut self.sink {
            let probe = self.probe.as_mut().expect("made at the start for a grid");
            while *next < times.len() && times[*next] < t_end && times[*next] > t_old {
                let t = times[*next];
                dense(d, t, probe, true)?;
                probe.t = t;
                check_finite(probe)?;
                push_with_energy(&mut self.trajectory, d, probe);
                *next += 1;
            }
        }
        match (end, state) {
            (Some(i), _) => {
                let e = self.hits[i].state.clone();
                match &mut self.sink {
                    Sink::Steps => self.record(&e)?,
                    Sink::Observe(f) => {
                        let _ = f(&e);
                        self.trajectory.set_last(&e);
                    }
                    Sink::End => self.trajectory.set_last(&e),
                    Sink::At { .. } => {}
                }
                self.stopped_at = Some(e.t);
                Ok(Control::Stop)
            }
            (None, Some(s)) => self.emit(d, s),
            (None, None) => unreachable!("a step's end or its terminal event"),
        }
    }

    /// Hands on the state at the end of a step (or the initial one).
    #[inline]
    fn emit<D: Dynamics<T, Coords = C>>(&mut self, d: &mut D, s: &State<T, C>) -> Result<Control> {
        match &mut self.sink {
            Sink::Steps => {
                self.record(s)?;
                Ok(Control::Continue)
            }
            Sink::At { times, next } => {
                while *next < times.len() && times[*next] == s.t {
                    push_with_energy(&mut self.trajectory, d, s);
                    *next += 1;
                }
                if *next == times.len() {
                    self.done = true;
                    return Ok(Control::Stop);
                }
                Ok(Control::Continue)
            }
            Sink::Observe(f) => {
                let c = f(s);
                self.trajectory.set_last(s);
                if c == Control::Stop {
                    self.stopped_at = Some(s.t);
                }
                Ok(c)
            }
            Sink::End => {
                self.trajectory.set_last(s);
                Ok(Control::Continue)
            }
        }
    }

    /// Appends `s` (energies are filled in at the end).
    fn record(&mut self, s: &State<T, C>) -> Result<()> {
        if !self.trajectory.grow() {
            return Err(VibrationError::TooLarge {
                name: "trajectory",
                requested: self.trajectory.len().saturating_add(1),
            });
        }
        self.trajectory.push_state(s);
        Ok(())
    }

    /// The events in `(t_old, s.t]`: each event's sign at the step's interior points and
    /// its end, every sign change located on the dense output, the hits in time order.
    /// Returns the index (in `hits`) of the first terminal one.
    fn locate_events<D: Dynamics<T, Coords = C>>(
        &mut self,
        d: &mut D,
        t_old: T,
        s: &State<T, C>,
        dense: &mut impl FnMut(&mut D, T, &mut State<T, C>, bool) -> Result<()>,
    ) -> Result<Option<usize>> {
        let first_hit = self.hits.len();
        let probe = self.probe.as_mut().expect("made at the start for events");
        for (k, e) in self.events.iter().enumerate() {
            let g1 = event_value(e, s)?;
            let (mut ta, mut ga) = (t_old, self.g_old[k]);
            let m = e.interior;
            for j in 1..=m + 1 {
                let (tb, gb) = if j == m + 1 {
                    (s.t, g1)
                } else {
                    let tb = t_old + (s.t - t_old) * T::lit(j as f64 / (m + 1) as f64);
                    dense(d, tb, probe, false)?;
                    probe.t = tb;
                    (tb, event_value(e, probe)?)
                };
                if e.crosses(ga, gb) {
                    let tol =
                        T::lit(4.0) * T::epsilon() * ta.abs().max(tb.abs()).max(T::min_positive());
                    let mut at = |t: T| -> Result<T> {
                        dense(d, t, probe, false)?;
                        probe.t = t;
                        event_value(e, probe)
                    };
                    let te = crate::numerics::roots::illinois(&mut at, (ta, ga), (tb, gb), tol)?;
                    if te == s.t {
                        self.hits.push(EventHit {
                            index: k,
                            state: s.clone(),
                        });
                    } else {
                        dense(d, te, probe, true)?;
                        probe.t = te;
                        check_finite(probe)?;
                        self.hits.push(EventHit {
                            index: k,
                            state: probe.clone(),
                        });
                    }
                }
                (ta, ga) = (tb, gb);
            }
            self.g_old[k] = g1;
        }
        let new = &mut self.hits[first_hit..];
        new.sort_by(|a, b| {
            a.state
                .t
                .partial_cmp(&b.state.t)
                .unwrap_or(core::cmp::Ordering::Equal)
        });
        let terminal = new.iter().position(|h| self.events[h.index].terminal);
        Ok(terminal.map(|p| {
            self.hits.truncate(first_hit + p + 1);
            first_hit + p
        }))
    }

    /// Whether a terminal event or the observer ended the run before `t1`.
    pub(super) fn stopped_before(&self, t1: T) -> bool {
        self.stopped_at.is_some_and(|t| t < t1)
    }

    /// The trajectory and the events, with the energies of every-step and observer
    /// outputs filled in; the error kept by [`fail`](Self::fail), if any.
    pub(super) fn finish<D: Dynamics<T, Coords = C>>(mut self, d: &D) -> Result<Trajectory<T, C>> {
        if let Some(e) = self.error.take() {
            return Err(e);
        }
        if !matches!(self.sink, Sink::At { .. }) {
            self.trajectory.fill_energies(|x, v| d.energy(x, v));
        }
        self.trajectory.check_energies()?;
        self.trajectory.events = self.hits;
        Ok(self.trajectory)
    }
}

fn push_with_energy<T: Real, D: Dynamics<T>>(
    out: &mut Trajectory<T, D::Coords>,
    d: &D,
    s: &State<T, D::Coords>,
) {
    out.push(s, d.energy(&s.x, &s.v));
}

/// An event function's value at `s`, which must be finite.
fn event_value<T: Real, C: Coordinates<T>>(e: &Event<'_, T>, s: &State<T, C>) -> Result<T> {
    let g = e.value(s);
    if g.finite() {
        Ok(g)
    } else {
        Err(VibrationError::NonFinite {
            name: "event function",
            value: g.to_f64(),
        })
    }
}

/// An output between steps (on the grid, or at an event) must be finite.
fn check_finite<T: Real, C: Coordinates<T>>(s: &State<T, C>) -> Result<()> {
    match super::finite(s) {
        true => Ok(()),
        false => Err(VibrationError::Overflow {
            quantity: "output between steps",
        }),
    }
}

/// Output times: finite, non-decreasing, within `[t0, t1]`.
fn check_times<T: Real>(times: &[T], t0: T, t1: T) -> Result<()> {
    for (i, &t) in times.iter().enumerate() {
        crate::error::finite("output time", t)?;
        if t < t0 || t > t1 {
            return Err(VibrationError::OutsideSpan {
                t: t.to_f64(),
                t0: t0.to_f64(),
                t1: t1.to_f64(),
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

#[cfg(test)]
mod tests {
    use super::super::{
        Control, DormandPrince54, Event, Method, Newmark, Output, RungeKutta4, Simulation,
    };
    use crate::forcing::{Harmonic, Step};
    use crate::{MassSpringDamper, ScalarSystem};

    /// `Output::end` records exactly the last state `Output::steps` does, for every
    /// method of the list (fixed-step and adaptive), and refuses what it refuses.
    #[test]
    fn end_is_the_last_step() {
        let s = MassSpringDamper::new(1.0, 0.3, 9.0).unwrap();
        let f = Harmonic::cosine(2.0, 2.5).unwrap();
        let mut sim = Simulation::new(&s, &f)
            .initial(0.1, -0.2)
            .span(0.0, 3.0)
            .unwrap();
        for m in Method::all(1e-3, 1e-8, 1e-10).unwrap() {
            let (all, end) = match (sim.run(&m, Output::steps()), sim.run(&m, Output::end())) {
                (Ok(all), Ok(end)) => (all, end),
                // Refused alike (velocity Verlet refuses damping).
                (Err(a), Err(b)) => {
                    assert_eq!(a, b);
                    continue;
                }
                (a, b) => panic!("{}: {:?} vs {:?}", m.name(), a.err(), b.err()),
            };
            assert_eq!(end.len(), 1, "{}", m.name());
            assert_eq!(end.last(), all.last(), "{}", m.name());
            assert_eq!(end.stats().steps, all.stats().steps, "{}", m.name());
            assert!(!end.stats().stopped);
        }
    }

    /// A run the observer stops reports its progress at the stop, as one that ends at
    /// t1 does at t1: fixed-step and adaptive alike.
    #[test]
    fn progress_reports_the_last_state() {
        let s = MassSpringDamper::new(1.0, 0.2, 4.0).unwrap();
        let f = Step::constant(4.0).unwrap();
        let rk4 = RungeKutta4.with_step(0.01);
        let dp = DormandPrince54::new(1e-8, 1e-8).unwrap();
        for m in [Method::from(rk4), Method::from(dp)] {
            let mut last = None;
            let mut stop = |st: &super::super::State<f64, f64>| match st.t >= 1.0 {
                true => Control::Stop,
                false => Control::Continue,
            };
            let run = Simulation::new(&s, &f)
                .span(0.0, 5.0)
                .unwrap()
                .on_progress(1000, |p| last = Some((p.t, p.steps)))
                .run(&m, Output::observe(&mut stop))
                .unwrap();
            let end = run.last().unwrap();
            assert!(run.stats().stopped, "{}", m.name());
            assert_eq!(last, Some((end.t, run.stats().steps)), "{}", m.name());
        }
    }

    /// With a terminal event the last state is the event's (the run stops there), on a
    /// fixed-step method's interpolant and on a pair's continuous extension alike.
    #[test]
    fn end_stops_at_a_terminal_event() {
        let s = MassSpringDamper::new(1.0, 0.2, 4.0).unwrap();
        let f = Step::constant(4.0).unwrap();
        let mut sim = Simulation::new(&s, &f).span(0.0, 5.0).unwrap();
        let peak = [Event::peak(0).terminal()];
        let wd = s.damped_natural_frequency().unwrap().value();
        let t_peak = core::f64::consts::PI / wd;
        let rk4 = RungeKutta4.with_step(0.01);
        let nm = Newmark::average_acceleration().with_step(0.01);
        let dp = DormandPrince54::new(1e-10, 1e-12).unwrap();
        let runs = [
            sim.run(&rk4, Output::end().with_events(&peak)).unwrap(),
            sim.run(&nm, Output::end().with_events(&peak)).unwrap(),
            sim.run(&dp, Output::end().with_events(&peak)).unwrap(),
        ];
        for (run, tol) in runs.iter().zip([1e-8, 1e-3, 1e-8]) {
            assert_eq!(run.len(), 1);
            assert_eq!(run.events().len(), 1);
            let last = run.last().unwrap();
            assert_eq!(last.t, run.events()[0].state.t);
            assert!((last.t - t_peak).abs() < tol, "{} vs {t_peak}", last.t);
            assert!(run.stats().stopped);
        }
    }
}
