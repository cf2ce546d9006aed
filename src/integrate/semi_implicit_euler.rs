//! The semi-implicit (symplectic) Euler method.

use super::{Dynamics, Integrator, Kind, MethodInfo, Scheme, State, axpy};
use crate::Real;
use crate::error::Result;
use crate::system::Coordinates;

/// Semi-implicit (symplectic) Euler, order 1: `v ← v + h a(t, x, v)`, then
/// `x ← x + h v` with the **new** velocity.
///
/// As cheap as explicit Euler (one evaluation a step) but, on an undamped system,
/// symplectic: the energy error stays bounded (it oscillates at `O(h)`) for any number
/// of steps while `ω h < 2`. It takes damped systems (at order 1, like any use of it).
///
/// # Examples
///
/// ```
/// use vibration::integrate::{Output, SemiImplicitEuler, Simulation};
/// use vibration::prelude::*;
/// let s = MassSpringDamper::new(1.0, 0.0, 1.0)?;
/// let f = Step::constant(0.0)?;
/// let run = Simulation::new(&s, &f).initial(1.0, 0.0).span(0.0, 1000.0)?.run(&SemiImplicitEuler.with_step(0.01), Output::steps())?;
/// let worst = run.energies().iter().fold(0.0_f64, |m, e| m.max((e - 0.5).abs()));
/// assert!(worst < 0.01); // bounded, no drift over 160 periods
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct SemiImplicitEuler;

impl<T: Real> Scheme<T> for SemiImplicitEuler {
    fn info(&self) -> MethodInfo {
        MethodInfo {
            name: "semi-implicit Euler",
            order: 1,
            kind: Kind::Explicit,
            symplectic: true,
            takes_damping: true,
            evaluations_per_step: 1,
            algorithmic_acceleration: false,
        }
    }

    /// `h ≤ 4/(c + √(c² + 4ω²))`: where the one-step matrix of the mode (trace
    /// `2 − h²ω² − h c`, determinant `1 − h c`) keeps both eigenvalues in the unit
    /// disc; `2/ω` undamped.
    fn stable_step(&self, omega: T, damping_rate: T) -> Option<T> {
        let (w, c) = (omega, damping_rate);
        let d = c + (c * c + T::lit(4.0) * w * w).sqrt();
        (d > T::zero()).then(|| T::lit(4.0) / d)
    }
}

impl<T: Real, D: Dynamics<T>> Integrator<T, D> for SemiImplicitEuler {
    type Workspace = ();

    fn workspace(&self, _d: &D, _h: T) -> Result<()> {
        Ok(())
    }

    #[inline]
    fn advance(&self, d: &mut D, _ws: &mut (), s: &mut State<T, D::Coords>, h: T, t1: T) {
        axpy(s.v.as_mut_slice(), h, s.a.as_slice());
        axpy(s.x.as_mut_slice(), h, s.v.as_slice());
        s.t = t1;
        d.acceleration(s.t, &s.x, &s.v, &mut s.a);
    }
}
