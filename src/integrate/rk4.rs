//! The classic fourth-order Runge–Kutta method.

use super::{Dynamics, Integrator, Kind, MethodInfo, Scheme, State};
use crate::Real;
use crate::error::Result;
use crate::system::Coordinates;

/// Classic Runge–Kutta, order 4, on the first-order form `(x, v)' = (v, a(t, x, v))`:
///
/// ```text
/// a₁ = a(t, x, v)
/// x₂ = x + h/2 v,    v₂ = v + h/2 a₁,   a₂ = a(t + h/2, x₂, v₂)
/// x₃ = x + h/2 v₂,   v₃ = v + h/2 a₂,   a₃ = a(t + h/2, x₃, v₃)
/// x₄ = x + h v₃,     v₄ = v + h a₃,     a₄ = a(t + h, x₄, v₄)
/// x ← x + h/6 (v + 2v₂ + 2v₃ + v₄),  v ← v + h/6 (a₁ + 2a₂ + 2a₃ + a₄)
/// ```
///
/// Order 4 with damping and time-dependent forcing (velocity-dependent forces are
/// part of the first-order form, nothing is assumed). Four evaluations a step: `a₁` is
/// the acceleration kept from the previous step, and the load is evaluated once per
/// distinct stage time ([`Forced`](super::Forced) keeps the last one). Stable for
/// `ω h < 2.78` on an undamped oscillator (with a slow amplitude decay).
///
/// # Examples
///
/// ```
/// use vibration::integrate::{Output, RungeKutta4, Simulation};
/// use vibration::prelude::*;
/// let s = MassSpringDamper::new(1.0, 0.4, 25.0)?;
/// let f = Harmonic::cosine(2.0, 4.5)?;
/// let exact = s.harmonic_response(f, 0.1, 0.0)?.at(20.0)?.x;
/// let err = |h: f64| -> Result<f64, VibrationError> {
///     let run = Simulation::new(&s, &f).initial(0.1, 0.0).span(0.0, 20.0)?.run(&RungeKutta4.with_step(h), Output::steps())?;
///     Ok((run.last().unwrap().x - exact).abs())
/// };
/// let ratio = err(0.005)? / err(0.0025)?;
/// assert!((ratio - 16.0).abs() < 1.6); // halving h divides the error by 2⁴
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct RungeKutta4;

/// Stage buffers of [`RungeKutta4`].
#[derive(Debug, Clone)]
pub struct Rk4Workspace<C> {
    xs: C,
    vs: C,
    a: C,
    dx: C,
    dv: C,
}

impl<T: Real> Scheme<T> for RungeKutta4 {
    fn info(&self) -> MethodInfo {
        MethodInfo {
            name: "RK4",
            order: 4,
            kind: Kind::Explicit,
            symplectic: false,
            takes_damping: true,
            evaluations_per_step: 4,
            algorithmic_acceleration: false,
        }
    }

    /// `|R(h λ)| ≤ 1`, `R(z) = 1 + z + z²/2 + z³/6 + z⁴/24`, for both eigenvalues λ of
    /// the mode: `ω h ≤ 2√2` undamped, `c h ≤ 2.785` on the real axis.
    fn stable_step(&self, omega: T, damping_rate: T) -> Option<T> {
        let p = [1.0, 1.0, 0.5, 1.0 / 6.0, 1.0 / 24.0];
        super::stability::runge_kutta_step(&p, omega, damping_rate)
    }
}

impl<T: Real, D: Dynamics<T>> Integrator<T, D> for RungeKutta4 {
    type Workspace = Rk4Workspace<D::Coords>;

    fn workspace(&self, d: &D, _h: T) -> Result<Self::Workspace> {
        let z = d.zero_coords();
        Ok(Rk4Workspace {
            xs: z.clone(),
            vs: z.clone(),
            a: z.clone(),
            dx: z.clone(),
            dv: z,
        })
    }

    #[cfg_attr(not(debug_assertions), inline(always))]
    fn advance(
        &self,
        d: &mut D,
        ws: &mut Self::Workspace,
        s: &mut State<T, D::Coords>,
        h: T,
        t1: T,
    ) {
        let half = T::lit(0.5) * h;
        let two = T::lit(2.0);
        let t = s.t;
        // Stage 2 from (v, a₁); dx, dv accumulate v + 2v₂ + 2v₃ + v₄ and a₁ + 2a₂ + …
        {
            let (x, v, a1) = (s.x.as_slice(), s.v.as_slice(), s.a.as_slice());
            let (xs, vs) = (ws.xs.as_mut_slice(), ws.vs.as_mut_slice());
            let (dx, dv) = (ws.dx.as_mut_slice(), ws.dv.as_mut_slice());
            for i in 0..x.len() {
                xs[i] = x[i] + half * v[i];
                vs[i] = v[i] + half * a1[i];
                dx[i] = v[i];
                dv[i] = a1[i];
            }
        }
        let tm = t + half;
        d.acceleration(tm, &ws.xs, &ws.vs, &mut ws.a);
        // Stage 3 from (v₂, a₂).
        {
            let (x, v) = (s.x.as_slice(), s.v.as_slice());
            let (xs, vs, a) = (ws.xs.as_mut_slice(), ws.vs.as_mut_slice(), ws.a.as_slice());
            let (dx, dv) = (ws.dx.as_mut_slice(), ws.dv.as_mut_slice());
            for i in 0..x.len() {
                let v2 = vs[i];
                dx[i] += two * v2;
                dv[i] += two * a[i];
                xs[i] = x[i] + half * v2;
                vs[i] = v[i] + half * a[i];
            }
        }
        d.acceleration(tm, &ws.xs, &ws.vs, &mut ws.a);
        // Stage 4 from (v₃, a₃).
        {
            let (x, v) = (s.x.as_slice(), s.v.as_slice());
            let (xs, vs, a) = (ws.xs.as_mut_slice(), ws.vs.as_mut_slice(), ws.a.as_slice());
            let (dx, dv) = (ws.dx.as_mut_slice(), ws.dv.as_mut_slice());
            for i in 0..x.len() {
                let v3 = vs[i];
                dx[i] += two * v3;
                dv[i] += two * a[i];
                xs[i] = x[i] + h * v3;
                vs[i] = v[i] + h * a[i];
            }
        }
        d.acceleration(t1, &ws.xs, &ws.vs, &mut ws.a);
        {
            let sixth = h / T::lit(6.0);
            let (x, v) = (s.x.as_mut_slice(), s.v.as_mut_slice());
            let (vs, a) = (ws.vs.as_slice(), ws.a.as_slice());
            let (dx, dv) = (ws.dx.as_slice(), ws.dv.as_slice());
            for i in 0..x.len() {
                x[i] += sixth * (dx[i] + vs[i]);
                v[i] += sixth * (dv[i] + a[i]);
            }
        }
        s.t = t1;
        d.acceleration(t1, &s.x, &s.v, &mut s.a);
    }
}
