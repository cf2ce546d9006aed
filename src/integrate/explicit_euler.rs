//! The explicit (forward) Euler method.

use super::{Dynamics, Integrator, Kind, MethodInfo, Scheme, State, axpy};
use crate::Real;
use crate::error::Result;
use crate::system::Coordinates;

/// Explicit Euler, order 1: `x ← x + h v`, `v ← v + h a(t, x, v)`.
///
/// **For teaching only.** On an undamped oscillator its amplification factor is
/// `|1 + i ω h| = √(1 + ω²h²) > 1` for every `h`: the amplitude grows without bound,
/// whatever the step, and a run refuses it
/// ([`UnstableStep`](crate::VibrationError::UnstableStep)). With damping it is stable
/// for `h ≤ c/ω²` (per unit mass). Use [`SemiImplicitEuler`](super::SemiImplicitEuler)
/// (the same cost, symplectic) or a higher-order method.
///
/// # Examples
///
/// ```
/// use vibration::integrate::{ExplicitEuler, Output, Simulation};
/// use vibration::prelude::*;
/// let f = Step::constant(0.0)?;
/// let undamped = MassSpringDamper::new(1.0, 0.0, 1.0)?;
/// let r = Simulation::new(&undamped, &f).initial(1.0, 0.0).span(0.0, 100.0)?.run(&ExplicitEuler.with_step(0.01), Output::steps());
/// assert!(matches!(r, Err(VibrationError::UnstableStep { limit: 0.0, .. })));
/// // ζ = 0.05, ω = 1: stable for h ≤ c/ω² = 0.1, and first order.
/// let s = MassSpringDamper::new(1.0, 0.1, 1.0)?;
/// let run = Simulation::new(&s, &f).initial(1.0, 0.0).span(0.0, 10.0)?.run(&ExplicitEuler.with_step(1e-3), Output::steps())?;
/// let exact = s.free_response(1.0, 0.0)?.at(10.0)?.x;
/// assert!((run.last().unwrap().x - exact).abs() < 3e-3);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct ExplicitEuler;

/// Buffers of [`ExplicitEuler`].
#[derive(Debug, Clone)]
pub struct EulerWorkspace<C> {
    pub(super) x: C,
}

impl<T: Real> Scheme<T> for ExplicitEuler {
    fn info(&self) -> MethodInfo {
        MethodInfo {
            name: "explicit Euler",
            order: 1,
            kind: Kind::Explicit,
            symplectic: false,
            takes_damping: true,
            evaluations_per_step: 1,
            algorithmic_acceleration: false,
        }
    }

    /// `|1 + h λ| ≤ 1` for both eigenvalues λ of the mode: `h ≤ c/ω²` when
    /// underdamped, never on an undamped mode.
    fn stable_step(&self, omega: T, damping_rate: T) -> Option<T> {
        let (w, c) = (omega, damping_rate);
        let disc = c * c - T::lit(4.0) * w * w;
        if disc < T::zero() {
            // |1 + h λ|² = 1 − h c + h² ω².
            Some(c / (w * w))
        } else {
            // Real λ: h |λ|max ≤ 2.
            let d = c + disc.sqrt();
            (d > T::zero()).then(|| T::lit(4.0) / d)
        }
    }
}

impl<T: Real, D: Dynamics<T>> Integrator<T, D> for ExplicitEuler {
    type Workspace = EulerWorkspace<D::Coords>;

    fn workspace(&self, d: &D, _h: T) -> Result<Self::Workspace> {
        Ok(EulerWorkspace { x: d.zero_coords() })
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
        // x_{n+1} = x + h v (old v), v_{n+1} = v + h a.
        let xn = ws.x.as_mut_slice();
        xn.copy_from_slice(s.x.as_slice());
        axpy(xn, h, s.v.as_slice());
        axpy(s.v.as_mut_slice(), h, s.a.as_slice());
        core::mem::swap(&mut s.x, &mut ws.x);
        s.t = t1;
        d.acceleration(s.t, &s.x, &s.v, &mut s.a);
    }
}
