//! Events: functions `g(t, x, v)` whose zeros an adaptive run locates on its dense
//! output.

use super::State;
use crate::Real;

/// Which sign changes of an event function count.
///
/// # Examples
///
/// ```
/// use vibration::integrate::Direction;
/// assert_ne!(Direction::Rising, Direction::Falling);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Direction {
    /// From negative to non-negative.
    Rising,
    /// From positive to non-positive.
    Falling,
    /// Either.
    Either,
}

type EventFn<'a, T> = Box<dyn Fn(T, &[T], &[T]) -> T + 'a>;

/// An event: a function `g(t, x, v)` (t in s, x and v as slices) whose zeros are
/// located between steps on the dense output by the Illinois method (to about 4 ulps
/// of t), filtered by [`Direction`], and either recorded or, if
/// [`terminal`](Self::terminal), ending the run there.
///
/// Built-ins: [`zero_crossing`](Self::zero_crossing) of a displacement,
/// [`peak`](Self::peak) (a maximum: the velocity falls through 0) and
/// [`threshold`](Self::threshold).
///
/// # Examples
///
/// ```
/// use vibration::integrate::{Direction, DormandPrince54, Event, Output, RungeKutta4, Simulation};
/// use vibration::prelude::*;
/// let s = MassSpringDamper::new(1.0, 0.0, 1.0)?; // x = cos t
/// let f = Step::constant(0.0)?;
/// let dp = DormandPrince54::new(1e-10, 1e-10)?;
/// let events = [Event::zero_crossing(0, Direction::Falling), Event::peak(0)];
/// let mut sim = Simulation::new(&s, &f).initial(1.0, 0.0).span(0.0, 7.0)?;
/// let run = sim.run(&dp, Output::steps().with_events(&events))?;
/// let hits = run.events();
/// assert_eq!(hits.len(), 2); // x falls through 0 at π/2; the peak at 2π
/// assert!((hits[0].state.t - std::f64::consts::FRAC_PI_2).abs() < 1e-10);
/// assert!((hits[1].state.t - std::f64::consts::TAU).abs() < 1e-9);
///
/// // Every method locates events, a fixed-step one on its interpolant (for RK4 at
/// // h = 0.01, the quintic Hermite interpolant of its steps).
/// let rk4 = sim.run(&RungeKutta4.with_step(0.01), Output::steps().with_events(&events))?;
/// assert!((rk4.events()[1].state.t - std::f64::consts::TAU).abs() < 1e-8);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
pub struct Event<'a, T> {
    pub(super) g: EventFn<'a, T>,
    pub(super) direction: Direction,
    pub(super) terminal: bool,
    pub(super) interior: usize,
}

/// The interior points of a step at which an event's sign is checked by default.
const INTERIOR_POINTS: usize = 10;
/// The most interior points a step checks (a larger request is this many).
const MAX_INTERIOR_POINTS: usize = 1 << 16;

impl<T> core::fmt::Debug for Event<'_, T> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("Event")
            .field("direction", &self.direction)
            .field("terminal", &self.terminal)
            .field("interior", &self.interior)
            .finish_non_exhaustive()
    }
}

impl<'a, T: Real> Event<'a, T> {
    /// An event on `g(t, x, v) = 0`, crossing in `direction`, not terminal.
    ///
    /// ```
    /// use vibration::integrate::{Direction, Event};
    /// // The tyre of a quarter car leaves the road when its compression exceeds the static one.
    /// let lift_off = Event::new(|_t: f64, x: &[f64], _v: &[f64]| x[1] - 0.015, Direction::Rising).terminal();
    /// # let _ = lift_off;
    /// ```
    pub fn new(g: impl Fn(T, &[T], &[T]) -> T + 'a, direction: Direction) -> Self {
        Self {
            g: Box::new(g),
            direction,
            terminal: false,
            interior: INTERIOR_POINTS,
        }
    }

    /// Returns a copy that checks the sign of `g` at `n` equally spaced interior points
    /// of every step (on the dense output) as well as at its ends; 10 by default, as
    /// DifferentialEquations.jl's `interp_points`, and at most 2¹⁶.
    ///
    /// Every sign change between two consecutive checked points is found and located;
    /// two zeros closer together than the spacing `h/(n + 1)` (a sign change that comes
    /// and goes between two checked points) can be missed, and `n = 0` checks the
    /// step's ends only (SciPy's `solve_ivp` does that). Each point costs one
    /// evaluation of the dense output and one of `g` (DOP853 builds its continuous
    /// extension once per step, three more evaluations of the dynamics).
    ///
    /// ```
    /// use vibration::integrate::{Direction, DormandPrince54, Event, Output, Simulation};
    /// use vibration::prelude::*;
    /// // A slow system (steps of about 0.1 s) and a fast event: sin(200 t) has 63
    /// // zeros in (0, 1], 0.0157 s apart.
    /// let s = MassSpringDamper::new(1.0, 0.0, 1.0)?;
    /// let f = Step::constant(0.0)?;
    /// let dp = DormandPrince54::new(1e-8, 1e-8)?;
    /// let fast = |n| Event::new(|t: f64, _: &[f64], _: &[f64]| (200.0 * t).sin(), Direction::Either).with_interior_points(n);
    /// let mut sim = Simulation::new(&s, &f).initial(1.0, 0.0).span(0.0, 1.0)?;
    /// let checked = sim.run(&dp, Output::steps().with_events(&[fast(100)]))?;
    /// assert_eq!(checked.events().len(), 63);
    /// let ends_only = sim.run(&dp, Output::steps().with_events(&[fast(0)]))?;
    /// assert!(ends_only.events().len() < 63); // most zeros come and go within a step
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn with_interior_points(mut self, n: usize) -> Self {
        self.interior = n.min(MAX_INTERIOR_POINTS);
        self
    }

    /// Returns a copy that ends the run at its first occurrence.
    pub fn terminal(mut self) -> Self {
        self.terminal = true;
        self
    }

    /// Displacement `i` crossing zero in `direction`.
    pub fn zero_crossing(i: usize, direction: Direction) -> Self {
        Self::new(
            move |_, x, _| x.get(i).copied().unwrap_or(T::zero()),
            direction,
        )
    }

    /// A maximum of displacement `i`: its velocity falls through zero.
    pub fn peak(i: usize) -> Self {
        Self::new(
            move |_, _, v| v.get(i).copied().unwrap_or(T::zero()),
            Direction::Falling,
        )
    }

    /// Displacement `i` crossing `level` in `direction`.
    pub fn threshold(i: usize, level: T, direction: Direction) -> Self {
        Self::new(
            move |_, x, _| x.get(i).map_or(T::zero(), |&x| x - level),
            direction,
        )
    }

    pub(super) fn value(&self, s: &State<T, impl crate::system::Coordinates<T>>) -> T {
        (self.g)(s.t, s.x.as_slice(), s.v.as_slice())
    }

    pub(super) fn crosses(&self, g0: T, g1: T) -> bool {
        let rising = g0 < T::zero() && g1 >= T::zero();
        let falling = g0 > T::zero() && g1 <= T::zero();
        match self.direction {
            Direction::Rising => rising,
            Direction::Falling => falling,
            Direction::Either => rising || falling,
        }
    }
}

/// An event that happened: which one (its index in the list given to the run) and the
/// state at that instant.
///
/// # Examples
///
/// See [`Event`].
#[derive(Debug, Clone, PartialEq)]
pub struct EventHit<T, C> {
    /// Index of the event in the list given to the run.
    pub index: usize,
    /// The state at the event.
    pub state: State<T, C>,
}
