//! The run-time choice of method.

use super::alpha::AlphaWorkspace;
use super::exact::TransitionWorkspace;
use super::explicit_euler::EulerWorkspace;
use super::rk4::Rk4Workspace;
use super::velocity_verlet::VerletWorkspace;
use super::{
    ExplicitEuler, GeneralizedAlpha, HhtAlpha, Integrator, LinearDynamics, MethodInfo, Newmark,
    RungeKutta4, SemiImplicitEuler, State, StateTransition, VelocityVerlet,
};
use crate::Real;
use crate::error::Result;

/// Any fixed-step method, chosen at run time (from a configuration file, a command
/// line, a loop over methods), for a [`LinearDynamics`] (the implicit variants factor
/// its matrices; for a nonlinear [`Dynamics`](super::Dynamics), use the explicit
/// method types directly).
///
/// It implements [`Integrator`] by delegating to the chosen method's own code, so it
/// gives the same numbers, bit for bit, as the static type; the cost is one `match`
/// per step, no dynamic dispatch.
///
/// # Examples
///
/// ```
/// use vibration::integrate::{Method, RungeKutta4, Simulation};
/// use vibration::prelude::*;
/// let s = MassSpringDamper::new(1.0, 0.4, 25.0)?;
/// let f = Harmonic::cosine(2.0, 4.5)?;
/// let mut sim = Simulation::new(&s, &f).initial(0.1, 0.0).span(0.0, 5.0)?;
/// let chosen: Method<f64> = "RK4".parse()?;
/// let a = sim.run(&chosen, 1e-3)?;
/// let b = sim.run(&RungeKutta4, 1e-3)?;
/// assert_eq!(a.last().x, b.last().x); // identical
/// for m in Method::all() {
///     let _ = sim.run(&m, 1e-3); // every method (velocity Verlet refuses the damper)
/// }
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum Method<T = f64> {
    /// [`ExplicitEuler`].
    ExplicitEuler,
    /// [`SemiImplicitEuler`].
    SemiImplicitEuler,
    /// [`VelocityVerlet`].
    VelocityVerlet,
    /// [`RungeKutta4`].
    RungeKutta4,
    /// [`Newmark`] with its β, γ.
    Newmark(Newmark<T>),
    /// [`HhtAlpha`].
    HhtAlpha(HhtAlpha<T>),
    /// [`GeneralizedAlpha`].
    GeneralizedAlpha(GeneralizedAlpha<T>),
    /// [`StateTransition`] (exact stepping) with its hold.
    StateTransition(StateTransition<T>),
}

impl<T: Real> Method<T> {
    /// Every method with its default parameters, explicit first: Newmark average
    /// acceleration, HHT-α with α = −0.1, generalized-α with ρ∞ = 0.8, exact stepping
    /// with a first-order hold.
    ///
    /// ```
    /// use vibration::integrate::Method;
    /// assert_eq!(Method::<f64>::all().len(), 8);
    /// ```
    pub fn all() -> [Method<T>; 8] {
        [
            Method::ExplicitEuler,
            Method::SemiImplicitEuler,
            Method::VelocityVerlet,
            Method::RungeKutta4,
            Method::Newmark(Newmark::average_acceleration()),
            Method::HhtAlpha(HhtAlpha::new(T::lit(-0.1)).expect("α = −0.1 is in range")),
            Method::GeneralizedAlpha(
                GeneralizedAlpha::new(T::lit(0.8)).expect("ρ∞ = 0.8 is in range"),
            ),
            Method::StateTransition(StateTransition::first_order_hold()),
        ]
    }

    /// The name the method is parsed from (its [`MethodInfo::name`]).
    ///
    /// ```
    /// use vibration::integrate::Method;
    /// assert_eq!(Method::<f64>::VelocityVerlet.name(), "velocity Verlet");
    /// let parsed: Method<f64> = Method::<f64>::VelocityVerlet.name().parse()?;
    /// assert_eq!(parsed, Method::VelocityVerlet);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn name(&self) -> &'static str {
        match self {
            Method::ExplicitEuler => "explicit Euler",
            Method::SemiImplicitEuler => "semi-implicit Euler",
            Method::VelocityVerlet => "velocity Verlet",
            Method::RungeKutta4 => "RK4",
            Method::Newmark(_) => "Newmark",
            Method::HhtAlpha(_) => "HHT-α",
            Method::GeneralizedAlpha(_) => "generalized-α",
            Method::StateTransition(_) => "exact",
        }
    }
}

impl<T: Real> core::str::FromStr for Method<T> {
    type Err = crate::VibrationError;

    /// Parses a [`Method::name`] (case-insensitive; the parametrised methods get the
    /// defaults of [`Method::all`]).
    fn from_str(s: &str) -> Result<Self> {
        Method::all()
            .into_iter()
            .find(|m| m.name().eq_ignore_ascii_case(s.trim()))
            .ok_or(crate::VibrationError::UnknownMethod)
    }
}

/// The workspace of a [`Method`]: that of the chosen method.
#[derive(Debug, Clone)]
#[non_exhaustive]
pub enum MethodWorkspace<T, C> {
    /// Of [`ExplicitEuler`].
    ExplicitEuler(EulerWorkspace<C>),
    /// Of [`SemiImplicitEuler`].
    SemiImplicitEuler,
    /// Of [`VelocityVerlet`].
    VelocityVerlet(VerletWorkspace<C>),
    /// Of [`RungeKutta4`].
    RungeKutta4(Rk4Workspace<C>),
    /// Of the Newmark family.
    Alpha(AlphaWorkspace<T, C>),
    /// Of [`StateTransition`].
    StateTransition(TransitionWorkspace<T, C>, StateTransition<T>),
}

impl<T: Real, D: LinearDynamics<T>> Integrator<T, D> for Method<T> {
    type Workspace = MethodWorkspace<T, D::Coords>;

    fn info(&self) -> MethodInfo {
        match self {
            Method::ExplicitEuler => <ExplicitEuler as Integrator<T, D>>::info(&ExplicitEuler),
            Method::SemiImplicitEuler => {
                <SemiImplicitEuler as Integrator<T, D>>::info(&SemiImplicitEuler)
            }
            Method::VelocityVerlet => <VelocityVerlet as Integrator<T, D>>::info(&VelocityVerlet),
            Method::RungeKutta4 => <RungeKutta4 as Integrator<T, D>>::info(&RungeKutta4),
            Method::Newmark(m) => <Newmark<T> as Integrator<T, D>>::info(m),
            Method::HhtAlpha(m) => <HhtAlpha<T> as Integrator<T, D>>::info(m),
            Method::GeneralizedAlpha(m) => <GeneralizedAlpha<T> as Integrator<T, D>>::info(m),
            Method::StateTransition(m) => <StateTransition<T> as Integrator<T, D>>::info(m),
        }
    }

    fn stable_step(&self, omega: T, c: T) -> Option<T> {
        match self {
            Method::ExplicitEuler => Integrator::<T, D>::stable_step(&ExplicitEuler, omega, c),
            Method::SemiImplicitEuler => {
                Integrator::<T, D>::stable_step(&SemiImplicitEuler, omega, c)
            }
            Method::VelocityVerlet => Integrator::<T, D>::stable_step(&VelocityVerlet, omega, c),
            Method::RungeKutta4 => Integrator::<T, D>::stable_step(&RungeKutta4, omega, c),
            Method::Newmark(m) => Integrator::<T, D>::stable_step(m, omega, c),
            Method::HhtAlpha(m) => Integrator::<T, D>::stable_step(m, omega, c),
            Method::GeneralizedAlpha(m) => Integrator::<T, D>::stable_step(m, omega, c),
            Method::StateTransition(m) => Integrator::<T, D>::stable_step(m, omega, c),
        }
    }

    fn workspace(&self, d: &D, h: T) -> Result<Self::Workspace> {
        Ok(match self {
            Method::ExplicitEuler => MethodWorkspace::ExplicitEuler(ExplicitEuler.workspace(d, h)?),
            Method::SemiImplicitEuler => {
                Integrator::<T, D>::workspace(&SemiImplicitEuler, d, h)?;
                MethodWorkspace::SemiImplicitEuler
            }
            Method::VelocityVerlet => {
                MethodWorkspace::VelocityVerlet(VelocityVerlet.workspace(d, h)?)
            }
            Method::RungeKutta4 => MethodWorkspace::RungeKutta4(RungeKutta4.workspace(d, h)?),
            Method::Newmark(m) => MethodWorkspace::Alpha(m.workspace(d, h)?),
            Method::HhtAlpha(m) => MethodWorkspace::Alpha(m.workspace(d, h)?),
            Method::GeneralizedAlpha(m) => MethodWorkspace::Alpha(m.workspace(d, h)?),
            Method::StateTransition(m) => MethodWorkspace::StateTransition(m.workspace(d, h)?, *m),
        })
    }

    #[inline]
    fn advance(
        &self,
        d: &mut D,
        ws: &mut Self::Workspace,
        s: &mut State<T, D::Coords>,
        h: T,
        t1: T,
    ) {
        match ws {
            MethodWorkspace::ExplicitEuler(w) => ExplicitEuler.advance(d, w, s, h, t1),
            MethodWorkspace::SemiImplicitEuler => SemiImplicitEuler.advance(d, &mut (), s, h, t1),
            MethodWorkspace::VelocityVerlet(w) => VelocityVerlet.advance(d, w, s, h, t1),
            MethodWorkspace::RungeKutta4(w) => RungeKutta4.advance(d, w, s, h, t1),
            // The workspace carries the parameters it was made (and factored) for.
            MethodWorkspace::Alpha(w) => w.step(d, s, h, t1),
            MethodWorkspace::StateTransition(w, m) => m.advance(d, w, s, h, t1),
        }
    }

    fn advance_in_run(
        &self,
        d: &mut D,
        ws: &mut Self::Workspace,
        s: &mut State<T, D::Coords>,
        h: T,
        t1: T,
    ) {
        match ws {
            MethodWorkspace::StateTransition(w, m) => m.advance_in_run(d, w, s, h, t1),
            _ => self.advance(d, ws, s, h, t1),
        }
    }
}
