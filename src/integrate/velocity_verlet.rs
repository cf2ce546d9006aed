//! The velocity Verlet (Störmer–Verlet) method.

use super::{Dynamics, Integrator, Kind, MethodInfo, Scheme, State, axpy};
use crate::Real;
use crate::error::{Result, VibrationError};
use crate::system::Coordinates;

/// Velocity Verlet, order 2, symplectic, one evaluation a step:
///
/// ```text
/// x_{n+1} = x_n + h v_n + h²/2 a_n
/// a_{n+1} = a(t_{n+1}, x_{n+1})
/// v_{n+1} = v_n + h/2 (a_n + a_{n+1})
/// ```
///
/// It assumes a **velocity-independent** force: with damping, `a_{n+1}` would need the
/// unknown `v_{n+1}`, and the usual shortcut (the old or a half-step velocity) silently
/// drops the method to order 1. So it refuses a damped system with
/// [`DampingNotSupported`](VibrationError::DampingNotSupported). For damped systems use
/// [`RungeKutta4`](super::RungeKutta4) or an implicit method of the Newmark family.
/// Stable for `ω h < 2`; the energy error of an undamped oscillator stays bounded at
/// `O(h²)` for any number of steps.
///
/// # Examples
///
/// ```
/// use vibration::integrate::{Output, Simulation, VelocityVerlet};
/// use vibration::prelude::*;
/// let f = Step::constant(0.0)?;
/// let undamped = MassSpringDamper::new(1.0, 0.0, 1.0)?;
/// let run = Simulation::new(&undamped, &f).initial(1.0, 0.0).span(0.0, 10.0)?.run(&VelocityVerlet.with_step(1e-3), Output::steps())?;
/// assert!((run.last().unwrap().x - 10.0_f64.cos()).abs() < 1e-6);
///
/// let damped = MassSpringDamper::new(1.0, 0.1, 1.0)?;
/// let err = Simulation::new(&damped, &f).span(0.0, 1.0)?.run(&VelocityVerlet.with_step(1e-3), Output::steps()).unwrap_err();
/// assert_eq!(err, VibrationError::DampingNotSupported { method: "velocity Verlet" });
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct VelocityVerlet;

/// Buffers of [`VelocityVerlet`].
#[derive(Debug, Clone)]
pub struct VerletWorkspace<C> {
    pub(super) a: C,
}

impl<T: Real> Scheme<T> for VelocityVerlet {
    fn info(&self) -> MethodInfo {
        MethodInfo {
            name: "velocity Verlet",
            order: 2,
            kind: Kind::Explicit,
            symplectic: true,
            takes_damping: false,
            evaluations_per_step: 1,
            algorithmic_acceleration: false,
        }
    }

    /// `ω h ≤ 2` (the method takes no damping).
    fn stable_step(&self, omega: T, _damping_rate: T) -> Option<T> {
        (omega > T::zero()).then(|| T::lit(2.0) / omega)
    }
}

impl<T: Real, D: Dynamics<T>> Integrator<T, D> for VelocityVerlet {
    type Workspace = VerletWorkspace<D::Coords>;

    fn workspace(&self, d: &D, _h: T) -> Result<Self::Workspace> {
        if !d.velocity_independent() {
            return Err(VibrationError::DampingNotSupported {
                method: "velocity Verlet",
            });
        }
        Ok(VerletWorkspace { a: d.zero_coords() })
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
        let half = T::lit(0.5) * h;
        let x = s.x.as_mut_slice();
        axpy(x, h, s.v.as_slice());
        axpy(x, half * h, s.a.as_slice());
        s.t = t1;
        d.acceleration(s.t, &s.x, &s.v, &mut ws.a);
        let v = s.v.as_mut_slice();
        axpy(v, half, s.a.as_slice());
        axpy(v, half, ws.a.as_slice());
        core::mem::swap(&mut s.a, &mut ws.a);
    }
}
