//! The recorded result of a run.

use super::State;
use super::events::EventHit;
use crate::Real;
use crate::error::{Result, VibrationError};

/// Counts of a run.
///
/// # Examples
///
/// ```
/// use vibration::integrate::{Output, RungeKutta4, Simulation};
/// use vibration::prelude::*;
/// let s = MassSpringDamper::new(1.0, 0.1, 4.0)?;
/// let f = Step::constant(1.0)?;
/// let run = Simulation::new(&s, &f).span(0.0, 1.0)?.run(&RungeKutta4.with_step(0.01), Output::steps())?;
/// assert_eq!(run.stats().steps, 100);
/// assert_eq!(run.stats().evaluations, 1 + 4 * 100);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[non_exhaustive]
pub struct Stats {
    /// Accepted steps.
    pub steps: usize,
    /// Rejected steps (adaptive methods; 0 for fixed steps).
    pub rejected: usize,
    /// Evaluations of the acceleration (including the initial one).
    pub evaluations: usize,
    /// Whether an observer stopped the run before the end of the span.
    pub stopped: bool,
    /// Accepted steps of an adaptive method at least half as long as the pair's stable
    /// step on the system's modes ([`EmbeddedPair::stable_step`](super::EmbeddedPair::stable_step)),
    /// counted where the modes' rates `|λ|` spread over at least a decade: where
    /// stability, not accuracy, sets the step (a problem with one time scale is not
    /// stiff, however long its steps). When most steps are (see
    /// [`stiff`](Self::stiff)) the problem is stiff for an explicit method: an implicit
    /// one (Newmark, HHT-α) at a step set by accuracy takes far fewer. 0 for fixed steps
    /// and for dynamics that declare no modes.
    pub stability_limited: usize,
    /// Factorisations of the iteration matrix `M + γhC + γ²h²K` of
    /// [`Esdirk43`](super::Esdirk43) (one per step size not kept from an earlier step);
    /// 0 for the other methods.
    pub factorizations: usize,
    /// Linear solves with a factored iteration matrix by [`Esdirk43`](super::Esdirk43):
    /// one per implicit stage (five a step, rejected steps included), one for the
    /// error estimate's filter, and two more on a rejected step (the estimate's
    /// rounding check). The stages of a linear system need no Newton
    /// iteration: each is one solve. 0 for the other methods.
    pub linear_solves: usize,
}

impl Stats {
    /// Whether most accepted steps were limited by stability rather than accuracy
    /// (see [`stability_limited`](Self::stability_limited)): the run was stiff.
    ///
    /// ```
    /// use vibration::integrate::{DormandPrince54, Output, Simulation};
    /// use vibration::prelude::*;
    /// // A slow mode driven gently and a fast, well-damped one: DP5(4) at its stability
    /// // limit on the fast mode for the whole run.
    /// let links = [ChainLink { mass: 1.0, stiffness: 1.0, damping: 0.0 }, ChainLink { mass: 0.01, stiffness: 1e4, damping: 0.0 }];
    /// let chain = MdofSystem::chain(&links)?; // ω ≈ 0.7 and 1000 rad/s
    /// let f = vibration::forcing::AtDof::new(2, 0, Harmonic::cosine(1.0, 0.5)?)?;
    /// let dp = DormandPrince54::new(1e-5, 1e-5)?;
    /// let run = Simulation::new(&chain, &f).span(0.0, 5.0)?.run(&dp, Output::steps())?;
    /// assert!(run.stats().stiff());
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn stiff(&self) -> bool {
        self.steps > 0 && 2 * self.stability_limited > self.steps
    }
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
/// use vibration::integrate::{Output, RungeKutta4, Simulation};
/// use vibration::prelude::*;
/// let s = MassSpringDamper::new(1.0, 0.0, 1.0)?;
/// let f = Step::constant(0.0)?;
/// let run = Simulation::new(&s, &f).initial(1.0, 0.0).span(0.0, 1.0)?.run(&RungeKutta4.with_step(0.1), Output::steps())?;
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
    pub(super) events: Vec<EventHit<T, C>>,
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
            events: Vec::new(),
        }
    }

    /// An empty trajectory with room for `n` states of `dof` coordinates each, or
    /// [`TooLarge`](VibrationError::TooLarge) if memory cannot hold them: the bytes of
    /// the whole record (the coordinates' heap storage included) are asked for once
    /// and the five columns reserved, so that a run whose record cannot fit fails
    /// before its first step rather than aborting in
    /// the middle (as far as the allocator can tell: the whole record's size is asked
    /// for once).
    pub(super) fn try_with_capacity(n: usize, dof: usize) -> Result<Self> {
        let too_large = || VibrationError::TooLarge {
            name: "trajectory",
            requested: n,
        };
        let (t, c) = (core::mem::size_of::<T>(), core::mem::size_of::<C>());
        // Bytes a state takes: t and the energy, x, v and a, and the coordinates' heap
        // storage where `C` is not `dof` scalars inline (a `DVector`).
        let heap = if dof * t != c { 3 * dof * t } else { 0 };
        let total = n.checked_mul(2 * t + 3 * c + heap).ok_or_else(too_large)?;
        let mut probe: Vec<u8> = Vec::new();
        probe.try_reserve_exact(total).map_err(|_| too_large())?;
        drop(probe);
        let mut out = Self::with_capacity(0);
        out.reserve(n).map_err(|_| too_large())?;
        Ok(out)
    }

    /// Room for `more` states beyond the current length, or an error (nothing is
    /// aborted).
    pub(super) fn reserve(&mut self, more: usize) -> core::result::Result<(), ()> {
        let e = |_| ();
        self.t.try_reserve_exact(more).map_err(e)?;
        self.x.try_reserve_exact(more).map_err(e)?;
        self.v.try_reserve_exact(more).map_err(e)?;
        self.a.try_reserve_exact(more).map_err(e)?;
        self.energy.try_reserve_exact(more).map_err(e)
    }

    /// Makes room for one more state, doubling the columns when full (for runs whose
    /// length is not known in advance); `false` if memory cannot hold them.
    pub(super) fn grow(&mut self) -> bool {
        let len = self.t.len();
        len < self.t.capacity() || self.reserve(len.max(64)).is_ok()
    }

    /// The first recorded state whose energy is not finite, as
    /// [`Diverged`](VibrationError::Diverged) ([`Overflow`](VibrationError::Overflow)
    /// for the initial state's): the state itself may stay finite while
    /// the energy `½ vᵀ M v + ½ xᵀ K x` overflows (at |x| near the square root of the
    /// largest float). A model that defines no energy (NaN from the start, the default
    /// of [`Dynamics::energy`](super::Dynamics::energy)) is not checked.
    pub(super) fn check_energies(&self) -> Result<()> {
        if self.energy.first().is_none_or(|e| e.to_f64().is_nan()) {
            return Ok(());
        }
        match self.energy.iter().position(|e| !e.finite()) {
            // The initial state's energy: not representable, nothing diverged.
            Some(0) => Err(VibrationError::Overflow { quantity: "energy" }),
            Some(i) => Err(VibrationError::Diverged {
                t: self.t[i].to_f64(),
                steps: i,
            }),
            None => Ok(()),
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
    /// use vibration::integrate::{Output, RungeKutta4, Simulation};
    /// use vibration::prelude::*;
    /// let s = MassSpringDamper::new(1.0, 0.0, 1.0)?;
    /// let f = Step::constant(0.0)?;
    /// let run = Simulation::new(&s, &f).initial(1.0, 0.0).span(0.0, 1.0)?.run(&RungeKutta4.with_step(0.5), Output::steps())?;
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

    /// The last output state (the end of the run, or the last output time); `None` for
    /// an empty trajectory (a run with no output times).
    ///
    /// ```
    /// use vibration::integrate::{Output, RungeKutta4, Simulation};
    /// use vibration::prelude::*;
    /// let s = MassSpringDamper::new(1.0, 0.0, 1.0)?;
    /// let f = Step::constant(0.0)?;
    /// let mut sim = Simulation::new(&s, &f).initial(1.0, 0.0).span(0.0, 1.0)?;
    /// let rk4 = RungeKutta4.with_step(0.5);
    /// assert_eq!(sim.run(&rk4, Output::steps())?.last().map(|s| s.t), Some(1.0));
    /// assert!(sim.run(&rk4, Output::at(&[]))?.last().is_none());
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn last(&self) -> Option<State<T, C>> {
        self.state(self.len().checked_sub(1)?)
    }

    /// The events that happened, in time order (see [`Event`](super::Event)); a
    /// terminal one ends the run and is the last.
    pub fn events(&self) -> &[EventHit<T, C>] {
        &self.events
    }

    /// Replaces the last state (or records the first), its energy to be filled in.
    pub(super) fn set_last(&mut self, s: &State<T, C>)
    where
        C: crate::system::Coordinates<T>,
    {
        match self.t.last_mut() {
            None => self.push_state(s),
            Some(t) => {
                *t = s.t;
                let i = self.x.len() - 1;
                self.x[i].as_mut_slice().copy_from_slice(s.x.as_slice());
                self.v[i].as_mut_slice().copy_from_slice(s.v.as_slice());
                self.a[i].as_mut_slice().copy_from_slice(s.a.as_slice());
            }
        }
    }
}
