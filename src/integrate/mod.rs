//! Time integration of `x'' = a(t, x, v)`: any [`SecondOrderSystem`] under any
//! [`Load`], on any method, with the same driver.
//!
//! ```
//! use vibration::integrate::{DormandPrince54, Output, RungeKutta4, Simulation};
//! use vibration::prelude::*;
//!
//! let s = MassSpringDamper::new(1.0, 0.4, 25.0)?;
//! let f = Harmonic::cosine(2.0, 4.5)?;
//! let mut sim = Simulation::new(&s, &f).initial(0.1, 0.0).span(0.0, 10.0)?;
//! let run = sim.run(&RungeKutta4.with_step(1e-3), Output::steps())?;
//! let exact = s.harmonic_response(f, 0.1, 0.0)?.at(10.0)?;
//! assert!((run.last().unwrap().x - exact.x).abs() < 1e-10); // RK4 at h = 1e-3: fourth order
//!
//! // The same run, adaptive, at ten output times.
//! let times: Vec<f64> = (1..=10).map(f64::from).collect();
//! let dp = sim.run(&DormandPrince54::new(1e-10, 1e-10)?, Output::at(&times))?;
//! assert!((dp.last().unwrap().x - exact.x).abs() < 1e-9);
//! # Ok::<(), vibration::VibrationError>(())
//! ```
//!
//! ## The pieces
//!
//! - [`Dynamics`]: what a method steps, `x'' = a(t, x, v)` with an allocation-free
//!   acceleration. [`Forced`] makes one from a linear system and a load; a nonlinear
//!   model (a pendulum at large amplitude) implements it directly and runs on every
//!   explicit method. [`LinearDynamics`] adds what the implicit methods factor (the
//!   system's matrices and operators, and the load alone).
//! - [`Integrator`]: one step of one fixed-step method (one method a file), and its
//!   interpolant between steps. Each is a [`Scheme`]: it declares its [`MethodInfo`]
//!   (order, kind, whether it takes damping) and its stable step. The trait is generic
//!   over the dynamics, so the hot loop is monomorphised. [`EmbeddedPair`]: an adaptive
//!   pair with its error estimate and continuous extension.
//! - The method with its step control, what a run takes ([`Solver`]): [`Fixed`] (a
//!   fixed-step method at its step: `RungeKutta4.with_step(1e-3)`), [`Adaptive`] (a
//!   pair at its tolerances: `DormandPrince54::new(rtol, atol)`, `Esdirk43::new(rtol,
//!   atol)`), or [`Method`], the
//!   run-time choice among all of them (an enum made from one list, the same numbers).
//! - [`Simulation`]: the problem (dynamics, initial state, span) and its one driver,
//!   [`run`](Simulation::run)`(&method, output)`. The [`Output`] is every step, a grid
//!   of output times (the method's dense output between steps: an interpolant, exact
//!   partial steps for [`StateTransition`], a pair's continuous extension), or an
//!   observer that may stop the run; with [`Event`]s for every method, located on the
//!   same dense output. Progress as a callback. The result is a [`Trajectory`] (with
//!   its [`Stats`] and the events that happened).
//!
//! ## Methods
//!
//! | method | order | kind | stable step (a mode ω, damping rate c) | damping |
//! |---|---|---|---|---|
//! | [`ExplicitEuler`] | 1 | explicit: teaching only | `h ≤ c/ω²`; never undamped | yes |
//! | [`SemiImplicitEuler`] | 1 | explicit, symplectic when undamped | `h ≤ 4/(c + √(c² + 4ω²))` | yes |
//! | [`VelocityVerlet`] | 2 | explicit, symplectic | `ω h ≤ 2` | refuses a damped system ([`DampingNotSupported`](crate::VibrationError::DampingNotSupported)) |
//! | [`RungeKutta4`] | 4 | explicit | `ω h ≤ 2√2` undamped, `c h ≤ 2.785` | yes |
//! | [`Newmark`] (β, γ) | 2 for γ = ½, else 1 | implicit; average acceleration energy-conserving | any for `2β ≥ γ ≥ ½`; central difference `ω h ≤ 2` | yes |
//! | [`HhtAlpha`] (α ∈ [−⅓, 0]) | 2 | implicit, high-frequency dissipation `ρ∞ = (1+α)/(1−α)` | any | yes |
//! | [`GeneralizedAlpha`] (ρ∞ ∈ [0, 1]) | 2 | implicit, high-frequency radius ρ∞ | any | yes |
//! | [`StateTransition`] ([`Hold`]) | exact for held inputs; else 1, 2, 2 | exact (`e^{A h}`); classical damping in modal coordinates at any size, other damping at most [`StateTransition::MAX_DOF`] DOF | any | yes |
//! | [`DormandPrince54`] | 5 (4) | adaptive explicit, dense output, events | `c h ≤ 3.31`, `ω h ≤ 0.997` undamped | yes |
//! | [`DormandPrince853`] | 8 (5, 3) | adaptive explicit, dense output, events | `c h ≤ 6.39`, `ω h ≤ 5.96` undamped | yes |
//! | [`Esdirk43`] (`ESDIRK4(3)6L[2]SA`) | 4 (3) | adaptive implicit (L-stable, stage order 2), linear systems, dense output, events | any | yes |
//!
//! Every fixed-step run checks its step against the method's stable step on every
//! mode the system can have before the first step ([`Scheme::stable_step`] over the
//! box of [`Dynamics::mode_bound`]) and refuses one past it
//! ([`UnstableStep`](crate::VibrationError::UnstableStep)). An adaptive run counts its
//! steps pinned near its pair's stable step ([`Stats::stability_limited`],
//! [`Stats::stiff`]).
//!
//! [`DormandPrince54`] is adaptive (order 5, embedded 4; PI step-size control,
//! scalar or per-component tolerances, automatic initial step, minimum step, step
//! budget), steps onto the load's declared discontinuities, and has a continuous
//! extension: output on any grid ([`Output::at`]) and [`Event`]s (zero crossings,
//! peaks, thresholds, any `g(t, x, v)`; terminal or not) checked at interior points of
//! every step and located on it to a few ulps of t ([`Output::with_events`]).
//! [`DormandPrince853`] (order 8, a 7th-order continuous extension) runs with the same
//! settings ([`Adaptive`]); at tight tolerances it needs a fraction of the evaluations.
//! Both are [`EmbeddedPair`]s. [`Esdirk43`] is the stiff adaptive method with the same
//! settings and outputs: an L-stable implicit pair on a linear system
//! `M x'' + C x' + K x = f(t)`, one factorisation of `M + γhC + γ²h²K` per step size
//! kept across steps ([`Stats::factorizations`], [`Stats::linear_solves`]).
//!
//! [`StateTransition`] steps a linear time-invariant system exactly (its
//! state-transition matrix `e^{A h}`, once per step size) for inputs held constant,
//! linear or sinusoidal over each step ([`Hold`]): exact at any step size for those
//! inputs, orders 1, 2 and 2 otherwise; on an output grid it lands on every output time
//! with an exact partial step.
//!
//! ## Which method for which problem
//!
//! | problem | method | why |
//! |---|---|---|
//! | a linear system under a sampled record (an accelerogram), a step, a pulse or a harmonic load | [`StateTransition`] (first-order, zero-order or harmonic hold) | exact at any step for those inputs; up to a few hundred DOF |
//! | a finite-element model (beams, frames, a fine chain): stiff, its highest modes far above those of interest | [`Newmark::average_acceleration`], [`HhtAlpha`] or [`GeneralizedAlpha`], `h` set by the modes you read | unconditionally stable: the step follows the physics, not ω_max (an explicit method, adaptive or not, needs `h ≲ 3/ω_max`, and a fine mesh's ω_max is orders of magnitude above the modes you read); HHT-α and generalized-α damp the spurious high modes |
//! | a stiff linear model (a finite-element beam, a chain with a stiff link) to a tolerance, with events or dense output | [`Esdirk43`] | L-stable: its steps follow the modes being resolved, not ω_max, with error control (an explicit pair is held to `h ≲ 3/ω_max`; fixed-step Newmark needs a step small enough for the tolerance everywhere) |
//! | a smooth, non-stiff problem, to a tolerance, with events or dense output | [`DormandPrince54`]; [`DormandPrince853`] for tolerances below about 1e-8 | error control, events located to ulps; check [`Stats::stiff`] afterwards |
//! | a long undamped run where energy must not drift | [`VelocityVerlet`], [`SemiImplicitEuler`] or [`Newmark::average_acceleration`] | symplectic or energy-conserving: bounded energy error over any number of periods |
//! | a nonlinear model ([`Dynamics`] of your own) | [`RungeKutta4`] at a small step, or an adaptive pair | the implicit methods need a linear system; no stability check is made for dynamics that declare no [`mode_bound`](Dynamics::mode_bound) |
//!
//! The implicit methods factor their effective matrix once per step size (a dense
//! Cholesky factor, solved in place), never per step, and otherwise use the system's
//! allocation-free operators `M·x`, `C·x`, `K·x`.
//!
//! ## What "order" means here
//!
//! The global error at a fixed end time falls as `h^p`: halving the step divides it by
//! `2^p`. The tests check this for every method with damping **and** time-dependent
//! forcing present (`tests/suite/integrate/order.rs`), where a method built for
//! `x'' = f(x)` would silently drop to order 1.
//!
//! Fixed-step methods step on the grid `t₀ + k h` (the last step shortened to end at
//! `t₁`) and cannot stop inside a step: choose `h` so that the grid hits a load's
//! discontinuities. A declared jump on the grid (within 4 ulps of a grid time) is
//! integrated up to, not across: the step that ends there sees the load just before
//! it, and the next starts from the value after it, so the method keeps its order. A
//! kink (a sampled record's samples: the value is continuous, a derivative jumps, see
//! [`Load::next_jump`]) needs no restart: every method's state, HHT-α's and
//! generalized-α's algorithmic acceleration too, carries across it unchanged.

mod adaptive;
mod adaptive_method;
mod alpha;
mod dense;
mod dop853;
mod dormand_prince;
mod driver;
mod embedded;
mod esdirk;
mod events;
mod exact;
mod explicit_euler;
mod generalized_alpha;
mod hht;
mod method;
mod newmark;
mod output;
mod rk4;
mod semi_implicit_euler;
mod stability;
mod tableau;
mod trajectory;
mod velocity_verlet;

pub use adaptive_method::Adaptive;
pub use dop853::{Dop853, DormandPrince853};
pub use dormand_prince::{Dopri5, DormandPrince54};
pub use driver::{Fixed, Progress, Simulation, Solver};
pub use embedded::{EmbeddedPair, PairInfo};
pub use esdirk::{Esdirk43, Esdirk436};
pub use events::{Direction, Event, EventHit};
pub use exact::{Hold, StateTransition, TransitionWorkspace};
pub use explicit_euler::ExplicitEuler;
pub use generalized_alpha::GeneralizedAlpha;
pub use hht::HhtAlpha;
pub use method::Method;
pub use newmark::Newmark;
pub use output::{Control, Output};
pub use rk4::RungeKutta4;
pub use semi_implicit_euler::SemiImplicitEuler;
pub use stability::ModeBound;
pub use trajectory::{Stats, Trajectory};
pub use velocity_verlet::VelocityVerlet;

use crate::error::Result;
use crate::forcing::Load;
use crate::system::Coordinates;
use crate::{Real, SecondOrderSystem};

/// A second-order initial-value problem `x'' = a(t, x, v)`: what an [`Integrator`]
/// steps.
///
/// The explicit methods need nothing but [`acceleration`](Self::acceleration), so a
/// nonlinear model implements this trait and runs on them as a linear one does.
/// [`Forced`] is the implementation for a [`SecondOrderSystem`] under a [`Load`].
///
/// # Examples
///
/// A pendulum at large amplitude, `θ'' = −(g/ℓ) sin θ`:
///
/// ```
/// use vibration::integrate::{Dynamics, Output, RungeKutta4, Simulation};
///
/// struct Pendulum { g_over_l: f64 }
/// impl Dynamics<f64> for Pendulum {
///     type Coords = f64;
///     fn dof(&self) -> usize { 1 }
///     fn zero_coords(&self) -> f64 { 0.0 }
///     fn acceleration(&mut self, _t: f64, x: &f64, _v: &f64, a: &mut f64) {
///         *a = -self.g_over_l * x.sin();
///     }
///     fn velocity_independent(&self) -> bool { true }
///     fn energy(&self, x: &f64, v: &f64) -> f64 { 0.5 * v * v + self.g_over_l * (1.0 - x.cos()) }
/// }
///
/// let run = Simulation::from_dynamics(Pendulum { g_over_l: 1.0 })
///     .initial(2.0, 0.0) // 2 rad: far from linear
///     .span(0.0, 10.0)?
///     .run(&RungeKutta4.with_step(1e-3), Output::steps())?;
/// let e = run.energies();
/// assert!((e[e.len() - 1] - e[0]).abs() < 1e-10);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
pub trait Dynamics<T: Real> {
    /// The coordinates (`T`, `SVector<T, N>` or `DVector<T>`).
    type Coords: Coordinates<T>;

    /// Number of degrees of freedom.
    fn dof(&self) -> usize;

    /// A coordinate value of the right size, every entry zero.
    fn zero_coords(&self) -> Self::Coords;

    /// Writes the acceleration `a(t, x, v)` into `a`, without allocating. (`&mut self`
    /// lets an implementation keep scratch space, such as the load vector.)
    fn acceleration(&mut self, t: T, x: &Self::Coords, v: &Self::Coords, a: &mut Self::Coords);

    /// `true` if the acceleration does not depend on the velocity (an undamped
    /// system): what [`VelocityVerlet`] requires.
    fn velocity_independent(&self) -> bool;

    /// The first time strictly after `after` at which the right-hand side jumps (see
    /// [`Load::next_discontinuity`]); `None` by default.
    fn next_discontinuity(&self, after: T) -> Option<T> {
        let _ = after;
        None
    }

    /// The first of the [`next_discontinuity`](Self::next_discontinuity) times after
    /// `after` at which the right-hand side's value jumps (see [`Load::next_jump`]); the
    /// others are kinks, across which a method's state carries on unchanged. By default
    /// every declared discontinuity.
    fn next_jump(&self, after: T) -> Option<T> {
        self.next_discontinuity(after)
    }

    /// Writes into `a` the acceleration at `t` (s) for a method restarting there after
    /// a jump of the right-hand side at `jump` (`t` itself, or within rounding of it):
    /// with the right-hand side's value just after the jump, whichever side of it `t`
    /// is. From then on the right-hand side at `t` is that value (for [`Forced`], its
    /// load at `t` too), so a method reading it again at the step's start sees the same.
    /// By default the acceleration at a time just after both `t` and `jump`.
    fn acceleration_after_jump(
        &mut self,
        t: T,
        jump: T,
        x: &Self::Coords,
        v: &Self::Coords,
        a: &mut Self::Coords,
    ) {
        self.acceleration(right_of(t.max(jump)), x, v, a)
    }

    /// The box of modes of the linearised dynamics (see [`ModeBound`]), for the
    /// stability check of the conditionally stable methods
    /// ([`Scheme::stable_step`]); `None` (no check) by default, as for a nonlinear
    /// model. [`Forced`] estimates it from the system's operators.
    fn mode_bound(&self) -> Option<ModeBound<T>> {
        None
    }

    /// The mechanical energy of the state `(x, v)`, recorded in the [`Trajectory`]
    /// (NaN by default, for models that do not define one).
    fn energy(&self, x: &Self::Coords, v: &Self::Coords) -> T {
        let _ = (x, v);
        T::lit(f64::NAN)
    }
}

/// A linear [`Dynamics`] `M x'' + C x' + K x = f(t)`: what the implicit methods (the
/// Newmark family) need besides the acceleration: the system (its matrices, factored
/// once per step size, and its operators) and the load alone.
pub trait LinearDynamics<T: Real>: Dynamics<T> {
    /// The system.
    type System: SecondOrderSystem<T, Coords = Self::Coords>;
    /// The system `M x'' + C x' + K x`.
    fn system(&self) -> &Self::System;
    /// Writes the load `f(t)` into `f`. Within a run it must be a function of `t` (the
    /// drivers assume it: a diverged run is stepped again to find the first non-finite
    /// step). A load that changes between steps (a controller's command) is stepped
    /// by hand with [`Integrator::advance`], with dynamics that evaluate it afresh at
    /// every call ([`Forced`] keeps the value of the last time asked for).
    fn load(&mut self, t: T, f: &mut Self::Coords);
}

/// A [`SecondOrderSystem`] under a [`Load`]: the [`Dynamics`]
/// `a = M⁻¹ (f(t) − C v − K x)`.
///
/// It keeps the load vector of the last time it was asked for, so the stages of a
/// method that share a time (RK4's two midpoint stages, the end of one step and the
/// start of the next: the drivers hand the same value on) evaluate the load once. Only
/// the same time counts: a time an ulp away may be on the other side of a jump.
///
/// # Examples
///
/// ```
/// use vibration::integrate::{Dynamics, Forced};
/// use vibration::prelude::*;
/// let s = MassSpringDamper::new(2.0, 1.0, 8.0)?;
/// let f = Step::constant(4.0)?;
/// let mut d = Forced::new(&s, &f)?;
/// let mut a = 0.0;
/// d.acceleration(0.0, &1.0, &2.0, &mut a); // (4 − 1·2 − 8·1)/2
/// assert_eq!(a, -3.0);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone)]
pub struct Forced<'a, T: Real, S: SecondOrderSystem<T>, L> {
    system: &'a S,
    load: &'a L,
    f: S::Coords,
    /// The time of `f` (NaN: none yet).
    tf: T,
    undamped: bool,
}

impl<'a, T: Real, S: SecondOrderSystem<T>, L: Load<T>> Forced<'a, T, S, L> {
    /// `system` under `load`.
    ///
    /// # Errors
    ///
    /// [`LoadSize`](crate::VibrationError::LoadSize) if the load does not have one
    /// entry per degree of freedom.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::integrate::Forced;
    /// use vibration::prelude::*;
    /// let car = QuarterCar::new(QuarterCarParameters { sprung_mass: 300.0, unsprung_mass: 40.0, suspension_stiffness: 2e4, suspension_damping: 1.5e3, tyre_stiffness: 2e5, tyre_damping: 0.0 })?;
    /// let scalar = Step::constant(1.0)?; // one entry: does not fit two DOF
    /// assert_eq!(Forced::new(&car, &scalar).unwrap_err(), VibrationError::LoadSize { expected: 2, got: 1 });
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn new(system: &'a S, load: &'a L) -> Result<Self> {
        load.check_dof(system.dof())?;
        Ok(Self {
            system,
            load,
            f: system.zero_coords(),
            tf: T::lit(f64::NAN),
            undamped: system.damping_structure().is_undamped(),
        })
    }

    /// Evaluates the load at `t` unless it holds it for that instant already. Only the
    /// same time counts: a time one ulp away may be on the other side of a jump. (The
    /// drivers hand a step's end time on as the next step's start, so the stages that
    /// share a time share it exactly.)
    #[inline]
    fn refresh(&mut self, t: T) {
        if t != self.tf {
            self.load.write(t, self.f.as_mut_slice());
            self.tf = t;
        }
    }
}

impl<T: Real, S: SecondOrderSystem<T>, L: Load<T>> Dynamics<T> for Forced<'_, T, S, L> {
    type Coords = S::Coords;
    #[inline]
    fn dof(&self) -> usize {
        self.system.dof()
    }
    #[inline]
    fn zero_coords(&self) -> S::Coords {
        self.system.zero_coords()
    }
    #[inline]
    fn acceleration(&mut self, t: T, x: &S::Coords, v: &S::Coords, a: &mut S::Coords) {
        self.refresh(t);
        self.system.acceleration(x, v, &self.f, a);
    }
    fn velocity_independent(&self) -> bool {
        self.undamped
    }
    fn next_discontinuity(&self, after: T) -> Option<T> {
        self.load.next_discontinuity(after)
    }
    fn next_jump(&self, after: T) -> Option<T> {
        self.load.next_jump(after)
    }
    fn mode_bound(&self) -> Option<ModeBound<T>> {
        stability::mode_bound(self.system)
    }
    /// The load just after the jump, kept as the load at `t`.
    fn acceleration_after_jump(
        &mut self,
        t: T,
        jump: T,
        x: &S::Coords,
        v: &S::Coords,
        a: &mut S::Coords,
    ) {
        self.load
            .write(right_of(t.max(jump)), self.f.as_mut_slice());
        self.tf = t;
        self.system.acceleration(x, v, &self.f, a);
    }
    fn energy(&self, x: &S::Coords, v: &S::Coords) -> T {
        self.system.energy(x, v)
    }
}

impl<T: Real, S: SecondOrderSystem<T>, L: Load<T>> LinearDynamics<T> for Forced<'_, T, S, L> {
    type System = S;
    fn system(&self) -> &S {
        self.system
    }
    #[inline]
    fn load(&mut self, t: T, f: &mut S::Coords) {
        self.refresh(t);
        f.as_mut_slice().copy_from_slice(self.f.as_slice());
    }
}

/// The state of a run at one instant: time `t` (s), displacements `x`, velocities `v`
/// and the accelerations `a = a(t, x, v)` (inside the α-methods' steps, their
/// algorithmic acceleration; see [`MethodInfo::algorithmic_acceleration`]).
///
/// # Examples
///
/// ```
/// use vibration::integrate::State;
/// let s = State { t: 0.0, x: 1.0_f64, v: 0.0, a: -4.0 };
/// assert_eq!(s.x, 1.0);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct State<T, C> {
    /// Time (s).
    pub t: T,
    /// Displacements.
    pub x: C,
    /// Velocities.
    pub v: C,
    /// Accelerations.
    pub a: C,
}

/// How a method works.
///
/// # Examples
///
/// ```
/// use vibration::integrate::{Kind, MethodInfo};
/// let i = MethodInfo {
///     name: "RK4",
///     order: 4,
///     kind: Kind::Explicit,
///     symplectic: false,
///     takes_damping: true,
///     evaluations_per_step: 4,
///     algorithmic_acceleration: false,
/// };
/// assert_eq!(i.kind, Kind::Explicit);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Kind {
    /// Needs only the acceleration.
    Explicit,
    /// Solves with a matrix factored once per step size.
    Implicit,
    /// Exact for a class of inputs (the state-transition matrix of a linear
    /// time-invariant system).
    Exact,
}

/// What a method declares about itself, from [`Scheme::info`].
///
/// # Examples
///
/// ```
/// use vibration::integrate::{RungeKutta4, Scheme, VelocityVerlet};
/// assert_eq!(Scheme::<f64>::info(&RungeKutta4).order, 4);
/// assert!(!Scheme::<f64>::info(&VelocityVerlet).takes_damping);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct MethodInfo {
    /// A short name ("RK4", "velocity Verlet", …).
    pub name: &'static str,
    /// The order of the global error.
    pub order: u32,
    /// Explicit or implicit.
    pub kind: Kind,
    /// Symplectic (no energy drift) on an undamped system.
    pub symplectic: bool,
    /// Whether it accepts a velocity-dependent (damped) system. A method that does not
    /// refuses one with [`DampingNotSupported`](crate::VibrationError::DampingNotSupported)
    /// rather than silently losing order.
    pub takes_damping: bool,
    /// Right-hand-side evaluations per step (of the acceleration; for the implicit
    /// methods, of the load with the operator products).
    pub evaluations_per_step: u32,
    /// `true` if the acceleration the method carries from step to step is its own
    /// algorithmic one (HHT-α, generalized-α: it balances the forces at
    /// `t_{n+1−α}`, so it is only a first-order approximation of `a(t_{n+1})`). The
    /// driver then records and interpolates with the true `a(t, x, v)` instead, at one
    /// evaluation per output.
    pub algorithmic_acceleration: bool,
}

/// What a method is, whatever it steps: its [`MethodInfo`] and its stability limit. Every
/// [`Integrator`] is one.
///
/// # Examples
///
/// ```
/// use vibration::integrate::{RungeKutta4, Scheme, VelocityVerlet};
/// assert_eq!(Scheme::<f64>::info(&RungeKutta4).order, 4);
/// assert!(!Scheme::<f64>::info(&VelocityVerlet).takes_damping);
/// ```
pub trait Scheme<T: Real> {
    /// What the method is and can do.
    fn info(&self) -> MethodInfo;

    /// The largest stable step (s) on a linear mode `x'' + c x' + ω² x = 0` of
    /// undamped natural frequency `omega` (rad/s) and damping rate `damping_rate`
    /// (`c = 2 ζ ω`, 1/s): past it the method's solution of that mode grows without
    /// bound. `None` if the method is stable at every step (the default).
    ///
    /// Every run of [`Simulation`] takes the smallest of it over the box of modes the
    /// system can have ([`Dynamics::mode_bound`]: frequencies up to the highest,
    /// damping rates between the lowest and the highest) before the first step and
    /// refuses a step past it with [`UnstableStep`](crate::VibrationError::UnstableStep).
    /// The box is exact to rounding for one degree of freedom and found by Lanczos for
    /// more (to rounding up to 200 degrees of freedom, to about 1e-4 beyond); for modes
    /// with different damping it is conservative (explicit Euler on a quarter car is
    /// refused at steps its real modes would take). (Stepping by hand
    /// with [`Integrator::advance`] is not checked: the spectral radius of a
    /// method past its limit is for you to study.)
    ///
    /// | method | stable step |
    /// |---|---|
    /// | explicit Euler | `h ≤ c/ω²` for `c < 2ω` (never on an undamped mode) |
    /// | semi-implicit Euler | `h ≤ 4/(c + √(c² + 4ω²))` (`2/ω` undamped) |
    /// | velocity Verlet, central difference | `h ≤ 2/ω` |
    /// | RK4 | `\|R(hλ)\| ≤ 1` for `λ = (−c ± √(c² − 4ω²))/2`: `2√2/ω` undamped, `2.785/c` on the real axis |
    /// | Newmark, `β < γ/2` | `Ω_crit/ω` with `Ω_crit = (ζ(γ − ½) + √(γ/2 − β + ζ²(γ − ½)²))/(γ/2 − β)` |
    /// | Newmark `2β ≥ γ ≥ ½`, HHT-α, generalized-α, exact stepping | none |
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::integrate::{RungeKutta4, Scheme};
    /// let h: f64 = RungeKutta4.stable_step(100.0, 0.0).unwrap();
    /// assert!((h - 8f64.sqrt() / 100.0).abs() < 1e-15); // ω h < 2√2
    /// ```
    fn stable_step(&self, omega: T, damping_rate: T) -> Option<T> {
        let _ = (omega, damping_rate);
        None
    }
}

/// One step of one integration method, for dynamics `D`.
///
/// The trait is generic over the dynamics so that the driver's loop is monomorphised:
/// no dynamic dispatch per step. Explicit methods implement it for every
/// [`Dynamics`]; implicit ones for [`LinearDynamics`]. A method is stateless
/// configuration; what it keeps between steps (stage buffers, the factored matrix)
/// lives in its [`Workspace`](Self::Workspace), made once per run.
///
/// # Examples
///
/// Stepping by hand:
///
/// ```
/// use vibration::integrate::{Dynamics, Forced, Integrator, SemiImplicitEuler, State};
/// use vibration::prelude::*;
/// let s = MassSpringDamper::new(1.0, 0.0, 1.0)?;
/// let f = Step::constant(0.0)?;
/// let mut d = Forced::new(&s, &f)?;
/// let mut ws = SemiImplicitEuler.workspace(&d, 1e-3)?;
/// let mut st = State { t: 0.0, x: 1.0, v: 0.0, a: -1.0 };
/// for _ in 0..1000 {
///     SemiImplicitEuler.step(&mut d, &mut ws, &mut st, 1e-3);
/// }
/// assert!((st.x - 1.0_f64.cos()).abs() < 1e-3);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
pub trait Integrator<T: Real, D: Dynamics<T>>: Scheme<T> {
    /// The method's buffers (and factored matrices), made once per run.
    type Workspace;

    /// Checks that the method can run `dynamics` and makes its workspace for steps of
    /// size `h` (allocating and factoring here, not in [`step`](Self::step)).
    ///
    /// # Errors
    ///
    /// [`DampingNotSupported`](crate::VibrationError::DampingNotSupported) for a method
    /// that needs a velocity-independent force given a damped system; for implicit
    /// methods, an error from factoring the effective matrix.
    fn workspace(&self, dynamics: &D, h: T) -> Result<Self::Workspace>;

    /// Advances `state` by a step of `h` (> 0) from `state.t` to `t1`, where `t1` is
    /// `state.t + h` up to a rounding: on return `state` holds `t1`, `x`, `v` and
    /// `a = a(t1, x, v)`; the load is evaluated at `t1` itself. Allocation-free (an
    /// implicit method re-factors, once, when `h` differs from the step it last
    /// factored for).
    ///
    /// The driver passes the grid time `t₀ + (k + 1) h` as `t1`, which `tₖ + h` can
    /// miss by an ulp, so that the load is evaluated at the grid's own times; for a
    /// step that ends on a declared jump of the load it passes a time just below the
    /// jump, and the next step starts from the load after it.
    ///
    /// # Examples
    ///
    /// Ten steps of 0.1 s, each ending exactly on the grid time `k · 0.1` (which adding
    /// the steps up can miss by an ulp):
    ///
    /// ```
    /// use vibration::integrate::{Dynamics, Forced, Integrator, RungeKutta4, State};
    /// use vibration::prelude::*;
    /// let s = MassSpringDamper::new(1.0, 0.4, 25.0)?;
    /// let f = Harmonic::cosine(2.0, 4.5)?;
    /// let mut d = Forced::new(&s, &f)?;
    /// let mut ws = RungeKutta4.workspace(&d, 0.1)?;
    /// let mut st = State { t: 0.0, x: 0.1, v: 0.0, a: 0.0 };
    /// d.acceleration(0.0, &st.x, &st.v, &mut st.a);
    /// for k in 1..=10 {
    ///     RungeKutta4.advance(&mut d, &mut ws, &mut st, 0.1, k as f64 * 0.1);
    ///     assert_eq!(st.t, k as f64 * 0.1);
    /// }
    /// let exact = s.harmonic_response(f, 0.1, 0.0)?.at(1.0)?.x;
    /// assert!((st.x - exact).abs() < 1e-4); // RK4 at ω h = 0.5
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn advance(
        &self,
        dynamics: &mut D,
        ws: &mut Self::Workspace,
        state: &mut State<T, D::Coords>,
        h: T,
        t1: T,
    );

    /// Advances `state` by `h` (> 0): [`advance`](Self::advance) to `state.t + h`.
    #[inline]
    fn step(
        &self,
        dynamics: &mut D,
        ws: &mut Self::Workspace,
        state: &mut State<T, D::Coords>,
        h: T,
    ) {
        let t1 = state.t + h;
        self.advance(dynamics, ws, state, h, t1);
    }

    /// Writes into `out` the state at `t` strictly between two consecutive states `p`
    /// and `q` of a run of this method (`p.t < t < q.t`): the output of
    /// [`Output::at`] between steps, and where events are located. By default the
    /// quintic Hermite interpolant of `x`, `v`, `a` at both ends (local error `O(h⁶)` in
    /// `x`, `O(h⁵)` in `v`); [`StateTransition`] replaces it with an exact partial step
    /// of `t − p.t` from `p`, which leaves `q` unused and reuses what its workspace holds
    /// independent of the step size (the modes of a classically damped system). The
    /// workspace is the run's: a method may use its scratch, but leaves it fit for the
    /// run's next step.
    ///
    /// # Errors
    ///
    /// None by default; a method that steps (exact stepping) reports what its step would.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::integrate::{Dynamics, Forced, Integrator, RungeKutta4, State};
    /// use vibration::prelude::*;
    /// let s = MassSpringDamper::new(1.0, 0.0, 1.0)?;
    /// let f = Step::constant(0.0)?;
    /// let mut d = Forced::new(&s, &f)?;
    /// // x = t² on [0, 1] (x'' = 2): the interpolant is exact for it.
    /// let p = State { t: 0.0, x: 0.0, v: 0.0, a: 2.0 };
    /// let q = State { t: 1.0, x: 1.0, v: 2.0, a: 2.0 };
    /// let mut out = p.clone();
    /// let mut ws = RungeKutta4.workspace(&d, 1.0)?;
    /// RungeKutta4.dense_output(&mut d, &mut ws, &p, &q, 0.5, &mut out)?;
    /// assert_eq!((out.t, out.x, out.v), (0.5, 0.25, 1.0));
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn dense_output(
        &self,
        dynamics: &mut D,
        ws: &mut Self::Workspace,
        p: &State<T, D::Coords>,
        q: &State<T, D::Coords>,
        t: T,
        out: &mut State<T, D::Coords>,
    ) -> Result<()> {
        let _ = (dynamics, ws);
        dense::hermite(p, q, t, out);
        Ok(())
    }
}

impl<T: Real, S: Scheme<T> + ?Sized> Scheme<T> for &S {
    fn info(&self) -> MethodInfo {
        (**self).info()
    }
    fn stable_step(&self, omega: T, damping_rate: T) -> Option<T> {
        (**self).stable_step(omega, damping_rate)
    }
}

/// A reference to a method is the method (so that generic code holding `&I` can make a
/// [`Fixed`] of it).
impl<T: Real, D: Dynamics<T>, I: Integrator<T, D> + ?Sized> Integrator<T, D> for &I {
    type Workspace = I::Workspace;
    fn workspace(&self, dynamics: &D, h: T) -> Result<Self::Workspace> {
        (**self).workspace(dynamics, h)
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn advance(
        &self,
        dynamics: &mut D,
        ws: &mut Self::Workspace,
        state: &mut State<T, D::Coords>,
        h: T,
        t1: T,
    ) {
        (**self).advance(dynamics, ws, state, h, t1)
    }
    fn dense_output(
        &self,
        dynamics: &mut D,
        ws: &mut Self::Workspace,
        p: &State<T, D::Coords>,
        q: &State<T, D::Coords>,
        t: T,
        out: &mut State<T, D::Coords>,
    ) -> Result<()> {
        (**self).dense_output(dynamics, ws, p, q, t, out)
    }
}

/// `y += s x`, entry by entry.
#[inline(always)]
pub(crate) fn axpy<T: Real>(y: &mut [T], s: T, x: &[T]) {
    for (yi, xi) in y.iter_mut().zip(x) {
        *yi += s * *xi;
    }
}

/// Whether every entry of the state is finite.
pub(super) fn finite<T: Real, C: Coordinates<T>>(s: &State<T, C>) -> bool {
    let ok = |c: &C| c.as_slice().iter().all(|x| x.finite());
    ok(&s.x) && ok(&s.v) && ok(&s.a)
}

/// Copies `from` into `to` without allocating.
pub(super) fn copy_state<T: Real, C: Coordinates<T>>(from: &State<T, C>, to: &mut State<T, C>) {
    to.t = from.t;
    to.x.as_mut_slice().copy_from_slice(from.x.as_slice());
    to.v.as_mut_slice().copy_from_slice(from.v.as_slice());
    to.a.as_mut_slice().copy_from_slice(from.a.as_slice());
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
