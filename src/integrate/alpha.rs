//! The one-step core of the Newmark family: generalized-α with parameters
//! `(α_m, α_f, β, γ)`; Newmark is `α_m = α_f = 0`, HHT-α is `α_m = 0`.

use super::{LinearDynamics, State, axpy};
use crate::error::Result;
use crate::matrix::{SymmetricFactor, SymmetricMatrix};
use crate::system::Coordinates;
use crate::{Real, SecondOrderSystem};

/// The parameters. One step is
///
/// ```text
/// x̃ = x + h v + h² (½ − β) a,   ṽ = v + h (1 − γ) a
/// M_eff a₁ = f_α − α_m M a − C ((1 − α_f) ṽ + α_f v) − K ((1 − α_f) x̃ + α_f x)
/// x₁ = x̃ + β h² a₁,   v₁ = ṽ + γ h a₁
/// ```
///
/// with `f_α = (1 − α_f) f(t + h) + α_f f(t)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Alpha<T> {
    pub(crate) am: T,
    pub(crate) af: T,
    pub(crate) beta: T,
    pub(crate) gamma: T,
}

/// Buffers and the effective-matrix factor of a Newmark-family method, for the step
/// `h` it was factored for.
#[derive(Debug, Clone)]
pub struct AlphaWorkspace<T, C> {
    params: Alpha<T>,
    h: T,
    factor: SymmetricFactor<T>,
    /// One degree of freedom in scalar (or `SVector<T, 1>`) coordinates: `[m, c, k,
    /// 1/m_eff]`, the step written out in scalars (NaN for more degrees of freedom).
    sdof: [T; 4],
    xt: C,
    vt: C,
    r: C,
    tmp: C,
    out: C,
}

impl<T: Real> Alpha<T> {
    /// `M_eff = (1 − α_m) M + (1 − α_f) γ h C + (1 − α_f) β h² K`, factored.
    /// In the storage of `M + C + K`.
    fn factor<S: SecondOrderSystem<T>>(&self, s: &S, h: T) -> Result<SymmetricFactor<T>> {
        let one = T::one();
        let (m, c, k) = (
            s.mass_storage()?,
            s.damping_storage()?,
            s.stiffness_storage()?,
        );
        let eff = SymmetricMatrix::combination(&[
            (one - self.am, &m),
            ((one - self.af) * self.gamma * h, &c),
            ((one - self.af) * self.beta * h * h, &k),
        ])?;
        SymmetricFactor::new(&eff, "effective stiffness matrix")
    }

    /// `[m, c, k, 1/m_eff]` of a one-DOF system at step `h` (see `AlphaWorkspace::sdof`).
    fn sdof<S: SecondOrderSystem<T>>(&self, s: &S, h: T) -> [T; 4] {
        if <S::Coords as Coordinates<T>>::LEN != Some(1) {
            return [T::lit(f64::NAN); 4];
        }
        let one = T::one();
        let (m, c, k) = (
            s.mass_matrix()[(0, 0)],
            s.damping_matrix()[(0, 0)],
            s.stiffness_matrix()[(0, 0)],
        );
        let meff = m * (one - self.am)
            + c * ((one - self.af) * self.gamma * h)
            + k * ((one - self.af) * self.beta * h * h);
        [m, c, k, one / meff]
    }

    pub(crate) fn workspace<D: LinearDynamics<T>>(
        &self,
        d: &D,
        h: T,
    ) -> Result<AlphaWorkspace<T, D::Coords>> {
        let z = d.zero_coords();
        Ok(AlphaWorkspace {
            params: *self,
            h,
            factor: self.factor(d.system(), h)?,
            sdof: self.sdof(d.system(), h),
            xt: z.clone(),
            vt: z.clone(),
            r: z.clone(),
            tmp: z.clone(),
            out: z,
        })
    }
}

impl<T: Real, C: Coordinates<T>> AlphaWorkspace<T, C> {
    /// One step of `h` to `t1` with the parameters the workspace was made for (see
    /// [`Alpha`]). `ALPHA`: whether `α_m` or `α_f` may be nonzero (false for Newmark's
    /// parameters, whose one-DOF step then has no terms in them).
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub(crate) fn step<const ALPHA: bool, D: LinearDynamics<T, Coords = C>>(
        &mut self,
        d: &mut D,
        s: &mut State<T, C>,
        h: T,
        t1: T,
    ) {
        if h != self.h {
            self.refactor(d, s, h);
        }
        if C::LEN == Some(1) {
            // One degree of freedom (known from the type, no branch).
            self.sdof_step::<ALPHA, D>(d, s, h, t1);
        } else {
            self.dense_step(d, s, h, t1);
        }
    }

    /// A new step size (the shortened last step): factors once for it. A failure is
    /// impossible for a validated system (M_eff is M plus semidefinite terms); for an
    /// invalid user system the NaN it leaves is reported as divergence.
    #[cold]
    #[inline(never)]
    fn refactor<D: LinearDynamics<T, Coords = C>>(&mut self, d: &D, s: &mut State<T, C>, h: T) {
        let p = self.params;
        self.sdof = p.sdof(d.system(), h);
        match p.factor(d.system(), h) {
            Ok(f) => self.factor = f,
            Err(_) => {
                s.x.as_mut_slice()
                    .iter_mut()
                    .for_each(|x| *x = T::lit(f64::NAN))
            }
        }
        self.h = h;
    }

    /// The step on one degree of freedom: the recurrence in scalars, with the reciprocal
    /// of the effective mass (no division in the step's chain of dependent operations).
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn sdof_step<const ALPHA: bool, D: LinearDynamics<T, Coords = C>>(
        &mut self,
        d: &mut D,
        s: &mut State<T, C>,
        h: T,
        t1: T,
    ) {
        let ws = self;
        let Alpha {
            am,
            af,
            beta,
            gamma,
        } = ws.params;
        let (one, hh) = (T::one(), h * h);
        // The loads first, then the state and the constants (read after the load's
        // call, they are not kept across it). f(t) first: it is the load the previous
        // step ended with, still cached. Into copies on the stack (one number each, no
        // allocation), which the compiler keeps in registers, not into the workspace.
        let alpha = ALPHA && af != T::zero();
        let (mut f0, mut f1) = (ws.tmp.clone(), ws.r.clone());
        if alpha {
            d.load(s.t, &mut f0);
        }
        d.load(t1, &mut f1);
        let [m, c, k, inv_meff] = ws.sdof;
        let (x, v, a) = (s.x.as_slice()[0], s.v.as_slice()[0], s.a.as_slice()[0]);
        let xt = x + h * v + hh * (T::lit(0.5) - beta) * a;
        let vt = v + h * (one - gamma) * a;
        let (mut r, xa, va) = if alpha {
            let r = (one - af) * f1.as_slice()[0] + af * f0.as_slice()[0];
            (r, (one - af) * xt + af * x, (one - af) * vt + af * v)
        } else {
            (f1.as_slice()[0], xt, vt)
        };
        if ALPHA && am != T::zero() {
            r -= am * (m * a);
        }
        let a1 = (r - c * va - k * xa) * inv_meff;
        s.x.as_mut_slice()[0] = xt + beta * hh * a1;
        s.v.as_mut_slice()[0] = vt + gamma * h * a1;
        s.a.as_mut_slice()[0] = a1;
        s.t = t1;
    }

    /// The step on n degrees of freedom (out of line: the one-DOF step stays small
    /// enough to inline into the driver's loop).
    #[inline(never)]
    fn dense_step<D: LinearDynamics<T, Coords = C>>(
        &mut self,
        d: &mut D,
        s: &mut State<T, C>,
        h: T,
        t1: T,
    ) {
        let ws = self;
        let Alpha {
            am,
            af,
            beta,
            gamma,
        } = ws.params;
        let (one, hh) = (T::one(), h * h);
        // Predictors.
        {
            let (x, v, a) = (s.x.as_slice(), s.v.as_slice(), s.a.as_slice());
            let (xt, vt) = (ws.xt.as_mut_slice(), ws.vt.as_mut_slice());
            let cx = hh * (T::lit(0.5) - beta);
            let cv = h * (one - gamma);
            for i in 0..x.len() {
                xt[i] = x[i] + h * v[i] + cx * a[i];
                vt[i] = v[i] + cv * a[i];
            }
        }
        // Right-hand side r = f_α − α_m M a − C ṽ_α − K x̃_α.
        if af != T::zero() {
            // f(t) first: it is the load the previous step ended with, still cached.
            d.load(s.t, &mut ws.tmp);
            d.load(t1, &mut ws.r);
            let r = ws.r.as_mut_slice();
            for (ri, fi) in r.iter_mut().zip(ws.tmp.as_slice()) {
                *ri = (one - af) * *ri + af * *fi;
            }
        } else {
            d.load(t1, &mut ws.r);
        }
        let sys = d.system();
        if am != T::zero() {
            sys.mul_mass(&s.a, &mut ws.out);
            axpy(ws.r.as_mut_slice(), -am, ws.out.as_slice());
        }
        // The blends (1 − α_f) ṽ + α_f v and (1 − α_f) x̃ + α_f x are ṽ and x̃ for α_f = 0.
        let v_alpha = if af == T::zero() {
            &ws.vt
        } else {
            blend(
                ws.tmp.as_mut_slice(),
                one - af,
                ws.vt.as_slice(),
                af,
                s.v.as_slice(),
            );
            &ws.tmp
        };
        sys.mul_damping(v_alpha, &mut ws.out);
        axpy(ws.r.as_mut_slice(), -one, ws.out.as_slice());
        let x_alpha = if af == T::zero() {
            &ws.xt
        } else {
            blend(
                ws.tmp.as_mut_slice(),
                one - af,
                ws.xt.as_slice(),
                af,
                s.x.as_slice(),
            );
            &ws.tmp
        };
        sys.mul_stiffness(x_alpha, &mut ws.out);
        axpy(ws.r.as_mut_slice(), -one, ws.out.as_slice());
        ws.factor.solve(ws.r.as_mut_slice());
        // Correctors.
        {
            let (xt, vt, a1) = (ws.xt.as_slice(), ws.vt.as_slice(), ws.r.as_slice());
            let (x, v, a) = (s.x.as_mut_slice(), s.v.as_mut_slice(), s.a.as_mut_slice());
            let (bx, gv) = (beta * hh, gamma * h);
            for i in 0..x.len() {
                x[i] = xt[i] + bx * a1[i];
                v[i] = vt[i] + gv * a1[i];
                a[i] = a1[i];
            }
        }
        s.t = t1;
    }
}

/// `out = p a + q b`.
#[inline(always)]
fn blend<T: Real>(out: &mut [T], p: T, a: &[T], q: T, b: &[T]) {
    for i in 0..out.len() {
        out[i] = p * a[i] + q * b[i];
    }
}
