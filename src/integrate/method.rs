//! The run-time choice of method.

use super::explicit_euler::EulerWorkspace;
use super::rk4::Rk4Workspace;
use super::velocity_verlet::VerletWorkspace;
use super::{
    Dynamics, ExplicitEuler, Integrator, MethodInfo, RungeKutta4, SemiImplicitEuler, State,
    VelocityVerlet,
};
use crate::Real;
use crate::error::Result;

/// Any fixed-step method, chosen at run time (from a configuration file, a command
/// line, a loop over methods).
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
/// let chosen: Method = "RK4".parse()?;
/// let a = sim.run(&chosen, 1e-3)?;
/// let b = sim.run(&RungeKutta4, 1e-3)?;
/// assert_eq!(a.last().x, b.last().x); // identical
/// for m in Method::ALL {
///     let _ = sim.run(&m, 1e-3); // every method (velocity Verlet refuses the damper)
/// }
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Method {
    /// [`ExplicitEuler`].
    ExplicitEuler,
    /// [`SemiImplicitEuler`].
    SemiImplicitEuler,
    /// [`VelocityVerlet`].
    VelocityVerlet,
    /// [`RungeKutta4`].
    RungeKutta4,
}

impl Method {
    /// Every method, in order of increasing order.
    pub const ALL: [Method; 4] = [
        Method::ExplicitEuler,
        Method::SemiImplicitEuler,
        Method::VelocityVerlet,
        Method::RungeKutta4,
    ];

    /// The name the method is parsed from (its [`MethodInfo::name`]).
    ///
    /// ```
    /// use vibration::integrate::Method;
    /// assert_eq!(Method::VelocityVerlet.name(), "velocity Verlet");
    /// assert_eq!(Method::VelocityVerlet.name().parse::<Method>()?, Method::VelocityVerlet);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn name(&self) -> &'static str {
        match self {
            Method::ExplicitEuler => "explicit Euler",
            Method::SemiImplicitEuler => "semi-implicit Euler",
            Method::VelocityVerlet => "velocity Verlet",
            Method::RungeKutta4 => "RK4",
        }
    }
}

impl core::str::FromStr for Method {
    type Err = crate::VibrationError;

    /// Parses a [`Method::name`] (case-insensitive).
    fn from_str(s: &str) -> Result<Self> {
        Method::ALL
            .into_iter()
            .find(|m| m.name().eq_ignore_ascii_case(s.trim()))
            .ok_or(crate::VibrationError::UnknownMethod)
    }
}

/// The workspace of a [`Method`]: that of the chosen method.
#[derive(Debug, Clone)]
#[non_exhaustive]
pub enum MethodWorkspace<C> {
    /// Of [`ExplicitEuler`].
    ExplicitEuler(EulerWorkspace<C>),
    /// Of [`SemiImplicitEuler`].
    SemiImplicitEuler,
    /// Of [`VelocityVerlet`].
    VelocityVerlet(VerletWorkspace<C>),
    /// Of [`RungeKutta4`].
    RungeKutta4(Rk4Workspace<C>),
}

impl<T: Real, D: Dynamics<T>> Integrator<T, D> for Method {
    type Workspace = MethodWorkspace<D::Coords>;

    fn info(&self) -> MethodInfo {
        match self {
            Method::ExplicitEuler => <ExplicitEuler as Integrator<T, D>>::info(&ExplicitEuler),
            Method::SemiImplicitEuler => {
                <SemiImplicitEuler as Integrator<T, D>>::info(&SemiImplicitEuler)
            }
            Method::VelocityVerlet => <VelocityVerlet as Integrator<T, D>>::info(&VelocityVerlet),
            Method::RungeKutta4 => <RungeKutta4 as Integrator<T, D>>::info(&RungeKutta4),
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
        })
    }

    #[inline]
    fn step(&self, d: &mut D, ws: &mut Self::Workspace, s: &mut State<T, D::Coords>, h: T) {
        match ws {
            MethodWorkspace::ExplicitEuler(w) => ExplicitEuler.step(d, w, s, h),
            MethodWorkspace::SemiImplicitEuler => SemiImplicitEuler.step(d, &mut (), s, h),
            MethodWorkspace::VelocityVerlet(w) => VelocityVerlet.step(d, w, s, h),
            MethodWorkspace::RungeKutta4(w) => RungeKutta4.step(d, w, s, h),
        }
    }
}
