//! The recorded result of a run.

use super::State;
use crate::Real;

/// Counts of a run.
///
/// # Examples
///
/// ```
/// use vibration::integrate::{RungeKutta4, Simulation};
/// use vibration::prelude::*;
/// let s = MassSpringDamper::new(1.0, 0.1, 4.0)?;
/// let f = Step::constant(1.0)?;
/// let run = Simulation::new(&s, &f).span(0.0, 1.0)?.run(&RungeKutta4, 0.01)?;
/// assert_eq!(run.stats().steps, 100);
/// assert_eq!(run.stats().evaluations, 1 + 4 * 100);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Stats {
    /// Accepted steps.
    pub steps: usize,
    /// Rejected steps (adaptive methods; 0 for fixed steps).
    pub rejected: usize,
    /// Evaluations of the acceleration (including the initial one).
    pub evaluations: usize,
    /// Whether an observer stopped the run before the end of the span.
    pub stopped: bool,
}

/// A recorded run: times (s), displacements, velocities, accelerations and energies at
/// every output point, and the [`Stats`].
///
/// For one degree of freedom the coordinates are plain numbers, so
/// `displacements()` is a `&[f64]`; for more, one `Vector2`/`DVector` per point.
///
/// # Examples
///
/// ```
/// use vibration::integrate::{RungeKutta4, Simulation};
/// use vibration::prelude::*;
/// let s = MassSpringDamper::new(1.0, 0.0, 1.0)?;
/// let f = Step::constant(0.0)?;
/// let run = Simulation::new(&s, &f).initial(1.0, 0.0).span(0.0, 1.0)?.run(&RungeKutta4, 0.1)?;
/// assert_eq!(run.len(), 11); // t = 0, 0.1, …, 1
/// assert_eq!(run.times()[10], 1.0);
/// assert!((run.displacements()[10] - 1.0_f64.cos()).abs() < 1e-6);
/// assert!((run.velocities()[10] + 1.0_f64.sin()).abs() < 1e-6);
/// assert!((run.accelerations()[10] + 1.0_f64.cos()).abs() < 1e-6);
/// assert!((run.energies()[10] - 0.5).abs() < 1e-6);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Trajectory<T, C> {
    pub(super) t: Vec<T>,
    pub(super) x: Vec<C>,
    pub(super) v: Vec<C>,
    pub(super) a: Vec<C>,
    pub(super) energy: Vec<T>,
    pub(super) stats: Stats,
}

impl<T: Real, C: Clone> Trajectory<T, C> {
    pub(super) fn with_capacity(n: usize) -> Self {
        Self {
            t: Vec::with_capacity(n),
            x: Vec::with_capacity(n),
            v: Vec::with_capacity(n),
            a: Vec::with_capacity(n),
            energy: Vec::with_capacity(n),
            stats: Stats::default(),
        }
    }

    /// Records a state without its energy, which [`fill_energies`](Self::fill_energies)
    /// then computes for every state at once, out of the run's loop.
    #[inline]
    pub(super) fn push_state(&mut self, s: &State<T, C>) {
        self.t.push(s.t);
        self.x.push(s.x.clone());
        self.v.push(s.v.clone());
        self.a.push(s.a.clone());
    }

    /// The energies of the states recorded by [`push_state`](Self::push_state).
    pub(super) fn fill_energies(&mut self, energy: impl Fn(&C, &C) -> T) {
        self.energy.clear();
        self.energy.reserve_exact(self.x.len());
        let e = self.x.iter().zip(&self.v).map(|(x, v)| energy(x, v));
        self.energy.extend(e);
    }

    pub(super) fn push(&mut self, s: &State<T, C>, energy: T) {
        self.t.push(s.t);
        self.x.push(s.x.clone());
        self.v.push(s.v.clone());
        self.a.push(s.a.clone());
        self.energy.push(energy);
    }

    /// Number of output points.
    pub fn len(&self) -> usize {
        self.t.len()
    }

    /// `true` if there is no output point (an empty output grid).
    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }

    /// Output times (s).
    pub fn times(&self) -> &[T] {
        &self.t
    }

    /// Displacements at the output times.
    pub fn displacements(&self) -> &[C] {
        &self.x
    }

    /// Velocities at the output times.
    pub fn velocities(&self) -> &[C] {
        &self.v
    }

    /// Accelerations at the output times.
    pub fn accelerations(&self) -> &[C] {
        &self.a
    }

    /// Mechanical energies `½ vᵀ M v + ½ xᵀ K x` at the output times (J for a
    /// mechanical system).
    pub fn energies(&self) -> &[T] {
        &self.energy
    }

    /// The counts of the run.
    pub fn stats(&self) -> Stats {
        self.stats
    }

    /// The state at output point `i`, if there is one.
    ///
    /// ```
    /// use vibration::integrate::{RungeKutta4, Simulation};
    /// use vibration::prelude::*;
    /// let s = MassSpringDamper::new(1.0, 0.0, 1.0)?;
    /// let f = Step::constant(0.0)?;
    /// let run = Simulation::new(&s, &f).initial(1.0, 0.0).span(0.0, 1.0)?.run(&RungeKutta4, 0.5)?;
    /// assert_eq!(run.state(0).unwrap().x, 1.0);
    /// assert!(run.state(3).is_none());
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn state(&self, i: usize) -> Option<State<T, C>> {
        (i < self.len()).then(|| State {
            t: self.t[i],
            x: self.x[i].clone(),
            v: self.v[i].clone(),
            a: self.a[i].clone(),
        })
    }

    /// The last output state (the end of the run, or the last grid point).
    ///
    /// # Panics
    ///
    /// If the trajectory is empty, which only a run on an empty output grid produces.
    pub fn last(&self) -> State<T, C> {
        self.state(self.len() - 1)
            .expect("an empty trajectory (empty output grid) has no last state")
    }
}
