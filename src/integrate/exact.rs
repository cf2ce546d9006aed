//! Exact stepping of linear time-invariant systems by the state-transition matrix.

use super::{Integrator, Kind, LinearDynamics, MethodInfo, Scheme, State};
use crate::error::{Result, VibrationError, finite, positive};
use crate::numerics::transition::{self, Input};
use crate::system::Coordinates;
use crate::system::DampingStructure;
use crate::{Real, SecondOrderSystem};
use nalgebra::DMatrix;
use std::sync::Arc;

/// How the load is assumed to vary over a step of [`StateTransition`].
///
/// # Examples
///
/// ```
/// use vibration::integrate::Hold;
/// assert_ne!(Hold::<f64>::Zero, Hold::FirstOrder);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum Hold<T> {
    /// Zero-order hold: `f(t) = f(tₙ)` over the step. Exact for piecewise-constant
    /// inputs (steps, pulses, a digital controller's output); first order otherwise.
    Zero,
    /// First-order hold: `f` linear between `f(tₙ)` and `f(tₙ₊₁)`. Exact for
    /// piecewise-linear inputs (a sampled table such as an accelerogram, stepped at
    /// its sample times); second order otherwise.
    FirstOrder,
    /// Harmonic hold at ω (rad/s): `f(tₙ + s) = P cos ωs + Q sin ωs` with `P = f(tₙ)`,
    /// and `Q` from `f(tₙ₊₁)` on a step with `ω h ≤ π/2`, or `Q = f(tₙ + π/(2ω))` (the
    /// load a quarter period into the step, one more evaluation a step) on a longer
    /// one, so that the two samples determine the sinusoid well at every step size
    /// (`ω h` a multiple of π included). Exact for inputs that are sinusoids at ω (any
    /// amplitude and phase, or zero) on every step: a harmonic load, a half-sine bump
    /// stepped to its end; second order otherwise.
    Harmonic {
        /// The angular frequency ω in rad/s.
        omega: T,
    },
}

/// Exact stepping of `y' = A y + B f(t)`, `y = [x; v]`, for a linear time-invariant
/// system: the state-transition matrix `Φ = e^{A h}` and the input integrals are
/// computed once per step size, as one exponential of the augmented matrix (Van Loan;
/// nalgebra's scaling and squaring with a Padé approximant; for one degree of freedom
/// the one-DOF kernel that the response spectra's Nigam–Jennings recurrence uses, series
/// and doubling without cancellation):
///
/// ```text
///           ⎡ A h   B h   0  ⎤          ⎡ Φ  G₀  G₁ ⎤
/// Z h  =    ⎢  0     0    S  ⎥,  e^{Zh} = ⎢ 0   ·   · ⎥,   y_{n+1} = Φ yₙ + G₀ f(tₙ) + G₁ q
///           ⎣  0    −S'   0  ⎦          ⎣ 0   ·   · ⎦
/// ```
///
/// with `S = I, S' = 0, q = f(tₙ₊₁) − f(tₙ)` for the first-order hold; for the harmonic
/// hold with `θ = ω h ≤ π/2`, `S = I, S' = θ² I, q = (f(tₙ₊₁) − f(tₙ) cos θ)/sinc θ`
/// (`sinc θ = sin θ/θ ∈ [2/π, 1]`: `G₁` integrates against `sin(ωs)/θ`, the first-order
/// hold's `s/h` at θ = 0), and for `θ > π/2`, `S = S' = θ I, q = f(tₙ + π/(2ω))`; no `G₁`
/// for the zero-order hold (see [`Hold`]). No factor grows as `ω h` nears a multiple of
/// π: the harmonic hold is exact at every step size. Within its hold's class of inputs the
/// result is exact to rounding at any step size: the steps need not resolve the
/// system's frequencies, only the input. It needs `A` and `B` ([`state_matrix`] and
/// [`input_matrix`]), so it is implemented for [`LinearDynamics`]; a step costs two
/// dense products (`2n × 2n` and `2n × n`); for one degree of freedom in scalar (or
/// `SVector<T, 1>`) coordinates, a written-out 2×2 product, with the acceleration from
/// the state equations' row `a = −(k/m) x − (c/m) v + f/m` (a one-DOF system in
/// `DVector` coordinates takes the dense path). A step reads the load at its start and
/// its end: once a step in a run, since [`Forced`](super::Forced) keeps the load of the
/// last time asked for (the end of one step is the start of the next); the harmonic
/// hold on a step longer than a quarter period reads it once more, a quarter period into
/// the step (which [`MethodInfo::evaluations_per_step`] and the run's statistics do not
/// count).
///
/// **Classical damping** (declared, [`DampingStructure::Undamped`] or
/// [`DampingStructure::Rayleigh`], or found for a diagonal `M`: `C M⁻¹ K` symmetric on
/// the stored entries; a general `C` with a non-diagonal `M` is taken as not classical)
/// decouples the step: the
/// undamped modes (`M`-orthonormal `φⱼ`, once per run, whatever the step size) and each
/// mode's `qⱼ'' + cⱼ qⱼ' + ωⱼ² qⱼ = φⱼᵀ f` stepped exactly by the one-DOF kernel
/// above; a step projects `x`, `v` and the loads on the modes and sums them back, `O(n²)`
/// (no `4n × 4n` exponential, and a new step size costs `O(n)` one-DOF transitions), at
/// any size: a 1000-DOF chain sets up in well under a second (optimised build). Other
/// damping takes the dense exponential above, `O(n³)` in time and `O(n²)` in memory for
/// each step size: systems of more than [`MAX_DOF`](Self::MAX_DOF) degrees of freedom
/// are refused.
///
/// [`state_matrix`]: crate::SecondOrderSystem::state_matrix
/// [`input_matrix`]: crate::SecondOrderSystem::input_matrix
///
/// # Examples
///
/// ```
/// use vibration::integrate::{Output, Simulation, StateTransition};
/// use vibration::prelude::*;
/// let s = MassSpringDamper::new(1.0, 0.4, 25.0)?;
/// let f = Step::constant(2.0)?;
/// // Steps of 0.5 s (ω h = 2.5): exact for a constant load.
/// let run = Simulation::new(&s, &f).initial(0.1, 0.0).span(0.0, 20.0)?.run(&StateTransition::zero_order_hold().with_step(0.5), Output::steps())?;
/// let free = s.free_response(0.1, 0.0)?.at(20.0)?.x;
/// let step = s.step_response(f)?.at(20.0)?.x;
/// assert!((run.last().unwrap().x - (free + step)).abs() < 1e-14);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StateTransition<T> {
    hold: Hold<T>,
}

impl<T: Real> StateTransition<T> {
    /// The most degrees of freedom exact stepping accepts for a system whose damping is
    /// not classical (classically damped systems step in modal coordinates at any size;
    /// see [`StateTransition`]). Its set-up exponentiates a dense matrix of `3n`
    /// (zero-order hold) or `4n` rows (the other holds) for a system of `n` degrees of
    /// freedom, `O(n³)` in time and `O(n²)` in memory, once per step size (again for a
    /// shortened last step, and in [`Output::at`](super::Output::at) for each output
    /// time between steps); a larger system is refused with
    /// [`TooManyDegreesOfFreedom`](VibrationError::TooManyDegreesOfFreedom). For one, use
    /// an implicit method ([`Newmark`](super::Newmark), [`HhtAlpha`](super::HhtAlpha)),
    /// which factors an `n × n` matrix, or modal superposition
    /// ([`ModalModel`](crate::modal::ModalModel)).
    ///
    /// ```
    /// use vibration::integrate::StateTransition;
    /// assert_eq!(StateTransition::<f64>::MAX_DOF, 400);
    /// ```
    pub const MAX_DOF: usize = 400;

    /// Exact stepping with a zero-order hold ([`Hold::Zero`]).
    ///
    /// ```
    /// use vibration::integrate::{Hold, StateTransition};
    /// assert_eq!(StateTransition::<f64>::zero_order_hold().hold(), Hold::Zero);
    /// ```
    pub fn zero_order_hold() -> Self {
        Self { hold: Hold::Zero }
    }

    /// Exact stepping with a first-order hold ([`Hold::FirstOrder`]).
    ///
    /// ```
    /// use vibration::integrate::{Hold, StateTransition};
    /// assert_eq!(StateTransition::<f64>::first_order_hold().hold(), Hold::FirstOrder);
    /// ```
    pub fn first_order_hold() -> Self {
        Self {
            hold: Hold::FirstOrder,
        }
    }

    /// Exact stepping with a harmonic hold at `omega` ([`Hold::Harmonic`]; a plain
    /// number in rad/s, or a [`Hertz`](crate::units::Hertz)).
    ///
    /// # Errors
    ///
    /// [`NonFinite`](VibrationError::NonFinite) or
    /// [`NonPositive`](VibrationError::NonPositive) for ω.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::integrate::StateTransition;
    /// assert!(StateTransition::harmonic_hold(0.0_f64).is_err());
    /// assert!(StateTransition::harmonic_hold(3.0_f64).is_ok());
    /// ```
    pub fn harmonic_hold(omega: impl Into<crate::units::RadPerSec<T>>) -> Result<Self> {
        let omega = positive("hold omega", finite("hold omega", omega.into().value())?)?;
        Ok(Self {
            hold: Hold::Harmonic { omega },
        })
    }

    /// The hold.
    pub fn hold(&self) -> Hold<T> {
        self.hold
    }

    /// The method's name, by its hold.
    fn name(&self) -> &'static str {
        match self.hold {
            Hold::Zero => "exact (zero-order hold)",
            Hold::FirstOrder => "exact (first-order hold)",
            Hold::Harmonic { .. } => "exact (harmonic hold)",
        }
    }

    /// Recomputes the matrices for a new step size (the shortened last step), once. A
    /// failure (only for an invalid user system, or an overflow) leaves NaN, reported by
    /// the driver as divergence. Out of line: the step itself stays small.
    #[cold]
    #[inline(never)]
    fn refactor<S: SecondOrderSystem<T>>(&self, s: &S, m: &mut Transition<T>, h: T) {
        let done = match m.basis.clone() {
            // The modes do not depend on h: only their 2×2 transitions are made again.
            Some(basis) => {
                m.quarter = self.quarter(h);
                self.modal_steps(&basis, h, &mut m.modes)
            }
            None => self.matrices(s, h).map(|new| *m = new),
        };
        m.h = h;
        if done.is_err() {
            m.phi.iter_mut().for_each(|x| *x = T::lit(f64::NAN));
            m.sdof = [T::lit(f64::NAN); 11];
            m.modes.iter_mut().for_each(|x| *x = [T::lit(f64::NAN); 11]);
        }
    }

    /// The transition for step `h`: for one degree of freedom through the one-DOF
    /// kernel; for a classically damped system, the modes and each mode's one-DOF
    /// transition; otherwise Φ, G₀' and G₁' (row-major) through a dense exponential.
    fn matrices<S: SecondOrderSystem<T>>(&self, s: &S, h: T) -> Result<Transition<T>> {
        let n = s.dof();
        if n > 1
            && let Some(basis) = ModalBasis::new(s)?
        {
            let mut modes = Vec::new();
            modes
                .try_reserve_exact(n)
                .map_err(|_| VibrationError::TooLarge {
                    name: "modal transitions",
                    requested: n,
                })?;
            let basis = Arc::new(basis);
            self.modal_steps(&basis, h, &mut modes)?;
            return Ok(Transition {
                h,
                phi: Vec::new(),
                g0: Vec::new(),
                g1: Vec::new(),
                sdof: [T::lit(f64::NAN); 11],
                quarter: self.quarter(h),
                basis: Some(basis),
                modes,
            });
        }
        if n > Self::MAX_DOF {
            return Err(VibrationError::TooManyDegreesOfFreedom {
                method: self.name(),
                dof: n,
                limit: Self::MAX_DOF,
                instead: "an implicit method (Newmark, HHT-α) or modal superposition (ModalModel); exact stepping of a larger system needs classical damping",
            });
        }
        let a = s.state_matrix()?;
        let b = s.input_matrix()?;
        let (ea, eb) = (|i, j| a[(i, j)], |i, j| b[(i, j)]);
        if n == 1 {
            // The acceleration row `a = −(k/m) x − (c/m) v + f/m`.
            return self.sdof_transition([a[(1, 0)], a[(1, 1)], b[(1, 0)]], h, true);
        }
        let size = match self.hold {
            Hold::Zero => 3 * n,
            _ => 4 * n,
        };
        let e = self.exponential(size, n, ea, eb, h)?;
        Ok(e.transition(self.hold, h))
    }

    /// Each mode's one-DOF transition for step `h` (the arrays of `Transition::sdof`)
    /// into `out`, in place (no allocation once `out` holds one per mode).
    fn modal_steps(&self, basis: &ModalBasis<T>, h: T, out: &mut Vec<[T; 11]>) -> Result<()> {
        out.clear();
        for &row in &basis.rows {
            out.push(self.sdof_transition(row, h, false)?.sdof);
        }
        Ok(())
    }

    /// The offset `π/(2ω)` of the harmonic hold's second sample on a step `h` longer
    /// than a quarter period (NaN otherwise: the second sample is the end load).
    fn quarter(&self, h: T) -> T {
        let half_pi = T::lit(core::f64::consts::FRAC_PI_2);
        match self.hold {
            Hold::Harmonic { omega } if omega * h > half_pi => half_pi / omega,
            _ => T::lit(f64::NAN),
        }
    }

    /// The one-DOF transition for step `h` from the acceleration row
    /// `(−k/m, −c/m, 1/m)`, by the one-DOF kernel ([`numerics::transition`]): its weights
    /// of the input `F/m` times `1/m` are `G₀'` and `G₁'`, the hold already folded in
    /// (`dense`: with the row-major matrices of the n-DOF step as well).
    ///
    /// [`numerics::transition`]: crate::numerics::transition
    fn sdof_transition(&self, row: [T; 3], h: T, dense: bool) -> Result<Transition<T>> {
        let [ax, av, af] = row;
        let overflow = VibrationError::Overflow {
            quantity: "state-transition matrix",
        };
        if !(ax.finite() && av.finite() && af.finite() && h.finite()) {
            return Err(overflow);
        }
        let input = match self.hold {
            Hold::Zero => Input::Constant,
            Hold::FirstOrder => Input::Linear,
            Hold::Harmonic { omega } => Input::Harmonic { omega },
        };
        let quarter = self.quarter(h);
        let st = transition::step(ax, av, h, input);
        let [p0, p1, p2, p3] = st.p;
        let [g0x, g0v] = [st.g0[0] * af, st.g0[1] * af];
        let [g1x, g1v] = [st.g1[0] * af, st.g1[1] * af];
        let sdof = [p0, p1, p2, p3, g0x, g0v, g1x, g1v, ax, av, af];
        if !sdof.iter().all(|x| x.finite()) {
            return Err(overflow);
        }
        let (phi, g0, g1) = match dense {
            true => (
                st.p.to_vec(),
                vec![g0x, g0v],
                match self.hold {
                    Hold::Zero => Vec::new(),
                    _ => vec![g1x, g1v],
                },
            ),
            false => (Vec::new(), Vec::new(), Vec::new()),
        };
        Ok(Transition {
            h,
            phi,
            g0,
            g1,
            sdof,
            quarter,
            basis: None,
            modes: Vec::new(),
        })
    }

    /// The exponential of the augmented matrix `Z h` (see [`StateTransition`]) of the
    /// system `y' = A y + B f` (entries `a(i, j)` of the `2n × 2n` A, `b(i, j)` of the
    /// `2n × n` B) for step `h`, balanced, with the hold's oscillator block: for the
    /// first-order hold and the harmonic hold with `θ = ω h ≤ π/2`, `p' = q, q' = −θ² p`
    /// (the columns are the integrals against `cos ωs` and `sin(ωs)/θ`, the first-order
    /// hold's `1` and `s/h` at θ = 0); for `θ > π/2`, `p' = θ q, q' = −θ p` (against
    /// `cos ωs` and `sin ωs`).
    fn exponential(
        &self,
        size: usize,
        n: usize,
        a: impl Fn(usize, usize) -> T,
        b: impl Fn(usize, usize) -> T,
        h: T,
    ) -> Result<Exponential<T>> {
        // Balance: y = D y', D = diag(I, w I) with w ≈ the largest frequency, and
        // f = r f' with r = w² / max|M⁻¹|, so that every block of the augmented matrix
        // is of size w h. Unbalanced (entries of k/m next to 1/m), its exponential would
        // lose the small blocks to rounding: in f32, all of them at ω h ≈ 10.
        let maxabs = |f: &dyn Fn(usize, usize) -> T, r0: usize, c0: usize| {
            let mut m = T::zero();
            for i in r0..r0 + n {
                for j in c0..c0 + n {
                    m = m.max(f(i, j).abs());
                }
            }
            m
        };
        let wk = maxabs(&a, n, 0).sqrt();
        let wc = maxabs(&a, n, n);
        let w = match wk.max(wc) {
            w if w > T::zero() && w.finite() => w,
            _ => T::one(),
        };
        let minv = maxabs(&b, n, 0);
        let r = match w * w / minv {
            r if r > T::zero() && r.finite() => r,
            _ => T::one(),
        };
        let row_scale = |i: usize| if i < n { T::one() } else { w };
        let mut z = DMatrix::<T>::zeros(size, size);
        for i in 0..2 * n {
            for j in 0..2 * n {
                z[(i, j)] = a(i, j) * row_scale(j) / row_scale(i) * h;
            }
            for j in 0..n {
                z[(i, 2 * n + j)] = b(i, j) * r / row_scale(i) * h;
            }
        }
        let (p, q) = (2 * n, 3 * n);
        let (mut fold, mut quarter) = ((T::zero(), T::zero()), T::lit(f64::NAN));
        match self.hold {
            Hold::Zero => {}
            Hold::FirstOrder => {
                fold = (T::one(), T::one());
                for i in 0..n {
                    z[(p + i, q + i)] = T::one();
                }
            }
            Hold::Harmonic { omega } => {
                let theta = omega * h;
                if theta <= T::lit(core::f64::consts::FRAC_PI_2) {
                    // f(tₙ + s) = f₀ cos ωs + Q' sin(ωs)/θ through f₀ and f₁:
                    // Q' = (f₁ − f₀ cos θ)/sinc θ, with sinc θ = sin θ/θ ∈ [2/π, 1].
                    let (sn, cs) = theta.sin_cos();
                    let sinc = match theta > T::zero() {
                        true => sn / theta,
                        false => T::one(),
                    };
                    fold = (cs / sinc, T::one() / sinc);
                    for i in 0..n {
                        z[(p + i, q + i)] = T::one();
                        z[(q + i, p + i)] = -theta * theta;
                    }
                } else {
                    // f(tₙ + s) = f₀ cos ωs + f(tₙ + π/2ω) sin ωs.
                    fold = (T::zero(), T::one());
                    quarter = T::lit(core::f64::consts::FRAC_PI_2) / omega;
                    for i in 0..n {
                        z[(p + i, q + i)] = theta;
                        z[(q + i, p + i)] = -theta;
                    }
                }
            }
        }
        // Scale so that ‖Z h‖₁ ≤ 16 before nalgebra's exponential and square back here:
        // nalgebra picks its number of squarings from norms of powers of the matrix (up
        // to the 10th), which overflow (and then never end) for a large ‖Z h‖, in f32
        // already at about 10⁴. Below 16 (16¹⁰ ≈ 1e12) it chooses its own, optimal
        // count; the count here is bounded by the exponent range.
        let size = z.nrows();
        let norm = (0..size).fold(T::zero(), |m, i| {
            m.max(z.column(i).iter().fold(T::zero(), |s, x| s + x.abs()))
        });
        if !norm.finite() {
            return Err(VibrationError::Overflow {
                quantity: "state-transition matrix",
            });
        }
        let (mut squarings, mut scaled) = (0u32, norm);
        while scaled > T::lit(16.0) {
            scaled *= T::lit(0.5);
            squarings += 1;
        }
        let mut e = (z * T::lit(0.5).powi(squarings as i32)).exp();
        for _ in 0..squarings {
            e = &e * &e;
            if !e.iter().all(|x| x.finite()) {
                break;
            }
        }
        if !e.iter().all(|x| x.finite()) {
            return Err(VibrationError::Overflow {
                quantity: "state-transition matrix",
            });
        }
        Ok(Exponential {
            e,
            n,
            w,
            r,
            fold,
            quarter,
        })
    }
}

/// The exponential of the balanced augmented matrix, with what undoes the balancing
/// and folds the hold in.
struct Exponential<T: Real> {
    e: DMatrix<T>,
    n: usize,
    /// The balancing: `y = diag(I, w I) y'`, `f = r f'`.
    w: T,
    r: T,
    /// `(c₀, c₁)`: `G₀' = G₀ − c₀ G₁`, `G₁' = c₁ G₁`.
    fold: (T, T),
    /// The quarter period `π/(2ω)` whose load G₁' multiplies (NaN: G₁' multiplies the
    /// end load).
    quarter: T,
}

impl<T: Real> Exponential<T> {
    /// Entry `(i, j)` of Φ (`block` 0), G₀' (1) or G₁' (2), unbalanced: `Φ = D Φ' D⁻¹`,
    /// `G = D G' / r`, with the hold folded in so that a step is
    /// `y₁ = Φ y₀ + G₀' f(tₙ) + G₁' f₁` (`f₁` the end load, or the load a quarter period
    /// into the step): with `q = f₁ − f₀` (first order) `G₀' = G₀ − G₁`, `G₁' = G₁`;
    /// with `Q' = (f₁ − f₀ cos θ)/sinc θ` (harmonic, θ ≤ π/2) `G₀' = G₀ − G₁ cos θ/sinc θ`,
    /// `G₁' = G₁/sinc θ`; for θ > π/2, `G₀' = G₀`, `G₁' = G₁`.
    fn entry(&self, block: usize, i: usize, j: usize) -> T {
        let n = self.n;
        let rs = |i: usize| if i < n { T::one() } else { self.w };
        let (c0, c1) = self.fold;
        let g1 = || match c1 == T::zero() {
            true => T::zero(),
            false => self.e[(i, 3 * n + j)],
        };
        match block {
            0 => self.e[(i, j)] * rs(i) / rs(j),
            1 => (self.e[(i, 2 * n + j)] - c0 * g1()) * rs(i) / self.r,
            _ => c1 * g1() * rs(i) / self.r,
        }
    }

    /// The transition for step `h` of n degrees of freedom: the row-major matrices of
    /// the dense step.
    fn transition(&self, hold: Hold<T>, h: T) -> Transition<T> {
        let n = self.n;
        let block = |k: usize, cols: usize| {
            let mut out = Vec::with_capacity(2 * n * cols);
            for i in 0..2 * n {
                for j in 0..cols {
                    out.push(self.entry(k, i, j));
                }
            }
            out
        };
        Transition {
            h,
            phi: block(0, 2 * n),
            g0: block(1, n),
            g1: match hold {
                Hold::Zero => Vec::new(),
                _ => block(2, n),
            },
            sdof: [T::lit(f64::NAN); 11],
            quarter: self.quarter,
            basis: None,
            modes: Vec::new(),
        }
    }
}

#[derive(Debug, Clone)]
struct Transition<T> {
    h: T,
    /// Φ, row-major (2n × 2n).
    phi: Vec<T>,
    /// G₀' and G₁' (2n × n, row-major; G₁' empty for the zero-order hold), the hold
    /// folded in.
    g0: Vec<T>,
    g1: Vec<T>,
    /// One degree of freedom: Φ, G₀', G₁' (zero for the zero-order hold) and the
    /// acceleration row (−k/m, −c/m, 1/m) in one array (NaN for more degrees of
    /// freedom).
    sdof: [T; 11],
    /// The harmonic hold on a step longer than a quarter period: the offset `π/(2ω)` of
    /// the load that G₁' multiplies (NaN otherwise: G₁' multiplies the end load).
    quarter: T,
    /// A classically damped system's modes (then Φ, G₀' and G₁' are empty), shared by
    /// the transitions of every step size.
    basis: Option<Arc<ModalBasis<T>>>,
    /// With `basis`: each mode's one-DOF transition (as `sdof`) for step `h`.
    modes: Vec<[T; 11]>,
}

/// The undamped modes of a classically damped system of `n > 1` degrees of freedom, in
/// which its exact step decouples: mode `j`'s coordinate `qⱼ = φⱼᵀ M x` obeys
/// `qⱼ'' = −ωⱼ² qⱼ − cⱼ qⱼ' + φⱼᵀ f` (`cⱼ = φⱼᵀ C φⱼ = 2ζⱼωⱼ`), stepped by the one-DOF
/// kernel, and `x = Σⱼ φⱼ qⱼ`. Independent of the step size.
#[derive(Debug)]
struct ModalBasis<T> {
    n: usize,
    /// The M-orthonormal shapes, column-major (mode `j` at `j n..(j + 1) n`).
    phi: Vec<T>,
    /// `M Φ`, column-major: `qⱼ = (M φⱼ)ᵀ x`.
    psi: Vec<T>,
    /// Each mode's acceleration row `(−ωⱼ², −cⱼ, 1)`.
    rows: Vec<[T; 3]>,
}

impl<T: Real> ModalBasis<T> {
    /// The modes of `s` (n > 1) if its damping is classical: declared so
    /// ([`DampingStructure::Undamped`], [`DampingStructure::Rayleigh`], whose `cⱼ = α +
    /// β ωⱼ²` is taken as is), or found so for a diagonal M, by `C M⁻¹ K` symmetric on
    /// the stored entries ([`commutes`]) and each computed mode one of C (`cⱼ = φⱼᵀ C
    /// φⱼ`, see below); `None` otherwise. The modes are [`Modes::new`](crate::modal::Modes::new)'s.
    fn new<S: SecondOrderSystem<T> + ?Sized>(s: &S) -> Result<Option<Self>> {
        let n = s.dof();
        let structure = s.damping_structure();
        let (m, c) = (s.mass_storage()?, s.damping_storage()?);
        // General damping is classical if `C M⁻¹ K` is symmetric, checked on the stored
        // entries (before any eigen-decomposition) for a diagonal M. With another M it is
        // taken as not classical: a residual test on the computed modes cannot tell a
        // small dashpot from rounding on a graded system.
        if matches!(structure, DampingStructure::General) {
            match m.diagonal_entries() {
                Some(d) if commutes(&c, d, s.stiffness_storage()?.as_ref())? => {}
                _ => return Ok(None),
            }
        }
        let crate::system::UndampedModes {
            omega,
            shapes,
            relative,
            ..
        } = crate::system::undamped_modes(s)?;
        let buffer = |name| {
            let mut v = Vec::new();
            v.try_reserve_exact(n * n)
                .map_err(|_| VibrationError::TooLarge {
                    name,
                    requested: n.saturating_mul(n),
                })?;
            Ok::<_, VibrationError>(v)
        };
        let phi: Vec<T> = shapes.data.into();
        let mut psi = buffer("mass times mode shapes")?;
        psi.resize(n * n, T::zero());
        for (shape, out) in phi.chunks_exact(n).zip(psi.chunks_exact_mut(n)) {
            m.mul_vec(shape, out);
        }
        // A rigid-body mode's rounding-level ω is zero (as `Modes::is_rigid_body` says):
        // left at ε-size, it would add a spurious `ω² t²` to the drift of a free body.
        let w2: Vec<T> = (0..n)
            .map(
                |j| match crate::system::is_rigid_body(&omega, j, relative) {
                    true => T::zero(),
                    false => omega[j] * omega[j],
                },
            )
            .collect();
        let rows: Vec<[T; 3]> = match structure {
            DampingStructure::Undamped => w2.iter().map(|&l| [-l, T::zero(), T::one()]).collect(),
            DampingStructure::Rayleigh { alpha, beta } => w2
                .iter()
                .map(|&l| [-l, -(alpha + beta * l), T::one()])
                .collect(),
            // Found classical on the entries (a diagonal M): cⱼ = φⱼᵀ C φⱼ, each mode
            // checked to be one of C as well, `C φⱼ = cⱼ M φⱼ` within `64 n ε (‖C‖∞ +
            // |cⱼ| ‖M‖∞) ‖φⱼ‖∞`: where frequencies repeat, the computed modes are any basis
            // of their space, which need not be one that diagonalises C.
            DampingStructure::General => {
                let (norm_c, norm_m) = (row_norm(&c), row_norm(&m));
                let tol = T::lit(64.0 * n as f64) * T::epsilon();
                let mut cphi = vec![T::zero(); n];
                let mut rows = Vec::with_capacity(n);
                for j in 0..n {
                    let (shape, mshape) = (&phi[j * n..(j + 1) * n], &psi[j * n..(j + 1) * n]);
                    c.mul_vec(shape, &mut cphi);
                    let cj = dot(shape, &cphi);
                    let residual = cphi
                        .iter()
                        .zip(mshape)
                        .fold(T::zero(), |r, (a, b)| r.max((*a - cj * *b).abs()));
                    let size = shape.iter().fold(T::zero(), |r, x| r.max(x.abs()));
                    // (NaN anywhere: not classical.)
                    let bound = tol * (norm_c + cj.abs() * norm_m) * size;
                    if residual.partial_cmp(&bound).is_none_or(|o| o.is_gt()) {
                        return Ok(None);
                    }
                    rows.push([-w2[j], -cj, T::one()]);
                }
                rows
            }
        };
        Ok(Some(Self { n, phi, psi, rows }))
    }
}

/// Whether `P = C D⁻¹ K` (`D` the diagonal `d`) is symmetric, `|pᵢⱼ − pⱼᵢ| ≤ 16 w ε
/// (|C| D⁻¹ |K|)ᵢⱼ` (`w` the most entries of a row of C), which for symmetric C and K is
/// `C M⁻¹ K = K M⁻¹ C`: the modes of `(K, M)` then diagonalise C. From the stored entries
/// by rows (sparse products, `O(Σᵢ Σ_{k ∈ row i of C} |row k of K|)`).
fn commutes<T: Real>(
    c: &crate::matrix::SymmetricMatrix<T>,
    d: &[T],
    k: &crate::matrix::SymmetricMatrix<T>,
) -> Result<bool> {
    let n = d.len();
    let (cr, kr) = (rows(c), rows(k));
    let width = cr.iter().map(Vec::len).max().unwrap_or(0);
    let tol = T::lit(16.0 * width.max(1) as f64) * T::epsilon();
    // Row i of P (and of |C| D⁻¹ |K|), sorted by column.
    let mut p: Vec<Vec<(usize, T, T)>> = Vec::new();
    p.try_reserve_exact(n)
        .map_err(|_| VibrationError::TooLarge {
            name: "damping check",
            requested: n,
        })?;
    let (mut acc, mut abs, mut seen) = (vec![T::zero(); n], vec![T::zero(); n], vec![false; n]);
    let mut touched = Vec::new();
    for row in &cr {
        for &(kk, cik) in row {
            for &(j, kkj) in &kr[kk] {
                let t = cik * kkj / d[kk];
                acc[j] += t;
                abs[j] += t.abs();
                if !seen[j] {
                    seen[j] = true;
                    touched.push(j);
                }
            }
        }
        touched.sort_unstable();
        p.push(touched.iter().map(|&j| (j, acc[j], abs[j])).collect());
        for &j in &touched {
            (acc[j], abs[j], seen[j]) = (T::zero(), T::zero(), false);
        }
        touched.clear();
    }
    let at = |i: usize, j: usize| match p[i].binary_search_by(|e| e.0.cmp(&j)) {
        Ok(e) => (p[i][e].1, p[i][e].2),
        Err(_) => (T::zero(), T::zero()),
    };
    // Every stored pᵢⱼ against pⱼᵢ (zero where row j does not reach column i).
    Ok((0..n).all(|i| {
        p[i].iter().filter(|e| e.0 != i).all(|&(j, pij, aij)| {
            let (pji, aji) = at(j, i);
            (pij - pji).abs() <= tol * aij.max(aji)
        })
    }))
}

/// The entries of the symmetric `a` by rows, both triangles: row `i` as `(j, aᵢⱼ)`.
fn rows<T: Real>(a: &crate::matrix::SymmetricMatrix<T>) -> Vec<Vec<(usize, T)>> {
    let mut out = vec![Vec::new(); a.dim()];
    a.for_each_lower(|i, j, v| {
        if v != T::zero() {
            out[i].push((j, v));
            if i != j {
                out[j].push((i, v));
            }
        }
    });
    out
}

/// `‖A‖∞`, the largest row sum of `|aᵢⱼ|`.
fn row_norm<T: Real>(a: &crate::matrix::SymmetricMatrix<T>) -> T {
    let mut sums = vec![T::zero(); a.dim()];
    a.for_each_lower(|i, j, v| {
        sums[i] += v.abs();
        if i != j {
            sums[j] += v.abs();
        }
    });
    sums.into_iter().fold(T::zero(), |r, x| r.max(x))
}

/// `aᵀ b`.
#[inline(always)]
fn dot<T: Real>(a: &[T], b: &[T]) -> T {
    a.iter().zip(b).fold(T::zero(), |s, (p, q)| s + *p * *q)
}

/// The matrices and buffers of [`StateTransition`] for the step it was made for.
#[derive(Debug, Clone)]
pub struct TransitionWorkspace<T, C> {
    m: Transition<T>,
    f0: C,
    f1: C,
    /// The load a quarter period into the step (see `Transition::quarter`).
    fq: C,
    y: Vec<T>,
    /// The modal transitions of a partial step (dense output), apart from the run's.
    partial: Vec<[T; 11]>,
}

impl<T: Real, C: Coordinates<T>> TransitionWorkspace<T, C> {
    /// The workspace of transition `m` for coordinates like `z` (zero).
    fn new(m: Transition<T>, z: C) -> Result<Self> {
        let mut partial = Vec::new();
        partial
            .try_reserve_exact(m.modes.len())
            .map_err(|_| VibrationError::TooLarge {
                name: "modal transitions",
                requested: m.modes.len(),
            })?;
        let y = vec![T::zero(); 2 * z.as_slice().len()];
        Ok(Self {
            m,
            f0: z.clone(),
            f1: z.clone(),
            fq: z,
            y,
            partial,
        })
    }
}

impl<T: Real> Scheme<T> for StateTransition<T> {
    fn info(&self) -> MethodInfo {
        MethodInfo {
            name: self.name(),
            order: match self.hold {
                Hold::Zero => 1,
                _ => 2,
            },
            kind: Kind::Exact,
            symplectic: false,
            takes_damping: true,
            evaluations_per_step: 1,
            algorithmic_acceleration: false,
        }
    }
}

impl<T: Real, D: LinearDynamics<T>> Integrator<T, D> for StateTransition<T> {
    type Workspace = TransitionWorkspace<T, D::Coords>;

    /// The transition for steps of `h` and the load buffers.
    ///
    /// # Errors
    ///
    /// [`TooManyDegreesOfFreedom`](VibrationError::TooManyDegreesOfFreedom) for more
    /// than [`MAX_DOF`](StateTransition::MAX_DOF) degrees of freedom (before any work);
    /// [`Overflow`](VibrationError::Overflow) if the transition is not representable;
    /// an error of the system's [`state_matrix`](crate::SecondOrderSystem::state_matrix)
    /// or [`input_matrix`](crate::SecondOrderSystem::input_matrix).
    fn workspace(&self, d: &D, h: T) -> Result<Self::Workspace> {
        TransitionWorkspace::new(self.matrices(d.system(), h)?, d.zero_coords())
    }

    // Small (the n-DOF product and the refactor are out of line): always inlined into
    // the driver's loop, so that a one-DOF step has no call and no spills.
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn advance(
        &self,
        d: &mut D,
        ws: &mut Self::Workspace,
        s: &mut State<T, D::Coords>,
        h: T,
        t1: T,
    ) {
        if h != ws.m.h {
            self.refactor(d.system(), &mut ws.m, h);
        }
        let quarter = ws.m.quarter.finite();
        if <D::Coords as Coordinates<T>>::LEN == Some(1) {
            // One degree of freedom (known from the type, no branch), the common case:
            // the 2×2 product written out, and the acceleration from its row of the
            // state equations (no division). The loads go to copies on the stack (one
            // number each, no allocation), which the compiler keeps in registers, not
            // to the workspace. In time order, so that a load that keeps the last
            // time's value (`Forced`) holds the end load for the next step's start.
            let (mut l0, mut lq, mut l1) = (ws.f0.clone(), ws.fq.clone(), ws.f1.clone());
            d.load(s.t, &mut l0);
            if quarter {
                d.load(s.t + ws.m.quarter, &mut lq);
            }
            d.load(t1, &mut l1);
            let (f0, f1) = (l0.as_slice()[0], l1.as_slice()[0]);
            // The load that G₁' multiplies: the end load, or the load a quarter period
            // into a long step of the harmonic hold.
            let fg = if quarter { lq.as_slice()[0] } else { f1 };
            // (Read after the load: read before, they would be kept across its call.)
            let (x, v) = (s.x.as_slice()[0], s.v.as_slice()[0]);
            let (x1, v1, a1) = sdof_update(&ws.m.sdof, x, v, f0, fg, f1);
            s.x.as_mut_slice()[0] = x1;
            s.v.as_mut_slice()[0] = v1;
            s.a.as_mut_slice()[0] = a1;
            s.t = t1;
        } else {
            d.load(s.t, &mut ws.f0);
            if quarter {
                d.load(s.t + ws.m.quarter, &mut ws.fq);
            }
            d.load(t1, &mut ws.f1);
            dense_step(ws, quarter, &mut s.x, &mut s.v);
            s.t = t1;
            // From the end load already at hand (not `d.acceleration`, which would
            // evaluate it again).
            d.system().acceleration(&s.x, &s.v, &ws.f1, &mut s.a);
        }
    }

    /// An exact partial step of `t − p.t` from `p`, with the hold over that step: exact,
    /// as the steps are, for the hold's class of inputs. It needs its own transition
    /// (the workspace's, for the run's step, is not touched): for one degree of freedom
    /// in scalar (or `SVector<T, 1>`) coordinates the one-DOF kernel, with no
    /// allocation; for a classically damped system the run's modes with each mode's
    /// one-DOF transition for `t − p.t`, `O(n²)` and no allocation; otherwise the `3n`-
    /// or `4n`-square exponential of a step, `O(n³)` for each output time.
    ///
    /// # Errors
    ///
    /// As [`workspace`](Integrator::workspace) for a step of `t − p.t`.
    fn dense_output(
        &self,
        d: &mut D,
        ws: &mut Self::Workspace,
        p: &State<T, D::Coords>,
        _q: &State<T, D::Coords>,
        t: T,
        out: &mut State<T, D::Coords>,
    ) -> Result<()> {
        self.partial_step(d, ws, p, t, out)
    }
}

impl<T: Real> StateTransition<T> {
    /// The exact step from `p` to `t` (see [`Integrator::dense_output`]).
    fn partial_step<D: LinearDynamics<T>>(
        &self,
        d: &mut D,
        ws: &mut TransitionWorkspace<T, D::Coords>,
        p: &State<T, D::Coords>,
        t: T,
        out: &mut State<T, D::Coords>,
    ) -> Result<()> {
        let tau = t - p.t;
        out.t = t;
        out.x.as_mut_slice().copy_from_slice(p.x.as_slice());
        out.v.as_mut_slice().copy_from_slice(p.v.as_slice());
        if <D::Coords as Coordinates<T>>::LEN == Some(1) {
            // The acceleration row (−k/m, −c/m, 1/m) from the system's operator at unit
            // x, v and f (allocation-free, where `state_matrix` is not).
            let sys = d.system();
            let unit = |one: bool| {
                let mut c = sys.zero_coords();
                c.as_mut_slice()[0] = if one { T::one() } else { T::zero() };
                c
            };
            let mut acc = sys.zero_coords();
            let mut row = [T::zero(); 3];
            for (k, r) in row.iter_mut().enumerate() {
                sys.acceleration(&unit(k == 0), &unit(k == 1), &unit(k == 2), &mut acc);
                *r = acc.as_slice()[0];
            }
            let m = self.sdof_transition(row, tau, false)?;
            let (mut f0, mut f1) = (sys.zero_coords(), sys.zero_coords());
            d.load(p.t, &mut f0);
            d.load(t, &mut f1);
            let (f0, f1) = (f0.as_slice()[0], f1.as_slice()[0]);
            let fg = match m.quarter.finite() {
                false => f1,
                true => {
                    let mut fq = d.zero_coords();
                    d.load(p.t + m.quarter, &mut fq);
                    fq.as_slice()[0]
                }
            };
            let (x1, v1, a1) = sdof_update(
                &m.sdof,
                out.x.as_slice()[0],
                out.v.as_slice()[0],
                f0,
                fg,
                f1,
            );
            out.x.as_mut_slice()[0] = x1;
            out.v.as_mut_slice()[0] = v1;
            out.a.as_mut_slice()[0] = a1;
        } else if let Some(basis) = ws.m.basis.clone() {
            // The run's modes, each mode's transition for τ in the workspace's spare
            // array (the run's own are untouched).
            self.modal_steps(&basis, tau, &mut ws.partial)?;
            let quarter = self.quarter(tau);
            d.load(p.t, &mut ws.f0);
            if quarter.finite() {
                d.load(p.t + quarter, &mut ws.fq);
            }
            d.load(t, &mut ws.f1);
            let fg = match quarter.finite() {
                true => ws.fq.as_slice(),
                false => ws.f1.as_slice(),
            };
            modal_step(
                &basis,
                &ws.partial,
                ws.f0.as_slice(),
                fg,
                out.x.as_mut_slice(),
                out.v.as_mut_slice(),
                &mut ws.y,
            );
            d.system().acceleration(&out.x, &out.v, &ws.f1, &mut out.a);
        } else {
            let z = d.zero_coords();
            let mut ws = TransitionWorkspace::new(self.matrices(d.system(), tau)?, z)?;
            d.load(p.t, &mut ws.f0);
            d.load(t, &mut ws.f1);
            let quarter = ws.m.quarter.finite();
            if quarter {
                d.load(p.t + ws.m.quarter, &mut ws.fq);
            }
            dense_step(&mut ws, quarter, &mut out.x, &mut out.v);
            d.system().acceleration(&out.x, &out.v, &ws.f1, &mut out.a);
        }
        Ok(())
    }
}

/// The one-DOF step from `(x, v)` with the array of `Transition::sdof`: the start load
/// `f0`, the load `fg` that G₁' multiplies and the end load `f1` (for the acceleration).
#[inline(always)]
fn sdof_update<T: Real>(m: &[T; 11], x: T, v: T, f0: T, fg: T, f1: T) -> (T, T, T) {
    let [p0, p1, p2, p3, g0x, g0v, g1x, g1v, ax, av, af] = *m;
    let x1 = p0 * x + p1 * v + g0x * f0 + g1x * fg;
    let v1 = p2 * x + p3 * v + g0v * f0 + g1v * fg;
    (x1, v1, ax * x1 + av * v1 + af * f1)
}

/// `y ← Φ y + G₀' f₀ + G₁' f₁` (`f₁` the end load, or with `quarter` the load a quarter
/// period into the step) for n degrees of freedom (out of line: the one-DOF step
/// stays small enough to inline into the driver's loop).
#[inline(never)]
fn dense_step<T: Real, C: Coordinates<T>>(
    ws: &mut TransitionWorkspace<T, C>,
    quarter: bool,
    x: &mut C,
    v: &mut C,
) {
    if let Some(basis) = &ws.m.basis {
        let fg = match quarter {
            true => ws.fq.as_slice(),
            false => ws.f1.as_slice(),
        };
        let (x, v) = (x.as_mut_slice(), v.as_mut_slice());
        modal_step(basis, &ws.m.modes, ws.f0.as_slice(), fg, x, v, &mut ws.y);
        return;
    }
    let n = x.as_slice().len();
    {
        let (x, v) = (x.as_slice(), v.as_slice());
        let f0 = ws.f0.as_slice();
        // What G₁' multiplies (see `Transition::quarter`).
        let f1 = match quarter {
            true => ws.fq.as_slice(),
            false => ws.f1.as_slice(),
        };
        let m = &ws.m;
        let rows = m.phi.chunks_exact(2 * n).zip(m.g0.chunks_exact(n));
        for (i, (row, g0)) in rows.enumerate() {
            let (px, pv) = row.split_at(n);
            let mut acc = dot(px, x) + dot(pv, v) + dot(g0, f0);
            if !m.g1.is_empty() {
                acc += dot(&m.g1[i * n..(i + 1) * n], f1);
            }
            ws.y[i] = acc;
        }
    }
    x.as_mut_slice().copy_from_slice(&ws.y[..n]);
    v.as_mut_slice().copy_from_slice(&ws.y[n..]);
}

/// The exact step in modal coordinates (see [`ModalBasis`]) with each mode's transition
/// in `modes`: `qⱼ = (Mφⱼ)ᵀ x` and `qⱼ' = (Mφⱼ)ᵀ v`, the mode's step with the modal loads
/// `φⱼᵀ f₀` and `φⱼᵀ f_g` (`f_g` what G₁' multiplies), then `x = Σ φⱼ qⱼ`, `v = Σ φⱼ qⱼ'`;
/// `y` (2n) holds the new modal state. `O(n²)`, in two passes over the shapes.
#[inline(never)]
fn modal_step<T: Real>(
    basis: &ModalBasis<T>,
    modes: &[[T; 11]],
    f0: &[T],
    fg: &[T],
    x: &mut [T],
    v: &mut [T],
    y: &mut [T],
) {
    let n = basis.n;
    let (q1, r1) = y.split_at_mut(n);
    let columns = basis.phi.chunks_exact(n).zip(basis.psi.chunks_exact(n));
    for (j, ((shape, mshape), m)) in columns.zip(modes).enumerate() {
        let (mut q, mut r, mut p0, mut pg) = (T::zero(), T::zero(), T::zero(), T::zero());
        for i in 0..n {
            q += mshape[i] * x[i];
            r += mshape[i] * v[i];
            p0 += shape[i] * f0[i];
            pg += shape[i] * fg[i];
        }
        let (qn, rn, _) = sdof_update(m, q, r, p0, pg, T::zero());
        q1[j] = qn;
        r1[j] = rn;
    }
    x.fill(T::zero());
    v.fill(T::zero());
    for (j, shape) in basis.phi.chunks_exact(n).enumerate() {
        let (q, r) = (q1[j], r1[j]);
        for i in 0..n {
            x[i] += shape[i] * q;
            v[i] += shape[i] * r;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{ChainLink, MdofSystem};
    use nalgebra::dmatrix;

    /// Which damping takes the modal path: declared (Rayleigh), found on the entries
    /// (diagonal M, `C = 0.01 K`); not a dashpot between two masses only, with either M,
    /// nor a plain `C = 0.2 M + 0.01 K` with a consistent M (not checked on the entries,
    /// so not taken as classical); in f64 and f32.
    #[test]
    fn classical_damping_is_recognised() {
        fn check<T: Real>() {
            let t = |x: f64| T::lit(x);
            let diagonal =
                dmatrix![t(1.0), t(0.0), t(0.0); t(0.0), t(2.0), t(0.0); t(0.0), t(0.0), t(1.5)];
            let consistent =
                dmatrix![t(1.0), t(0.2), t(0.0); t(0.2), t(2.0), t(0.3); t(0.0), t(0.3), t(1.5)];
            let k = dmatrix![t(30.0), t(-10.0), t(0.0); t(-10.0), t(25.0), t(-15.0); t(0.0), t(-15.0), t(15.0)];
            let dashpot =
                dmatrix![t(0.3), t(-0.3), t(0.0); t(-0.3), t(0.3), t(0.0); t(0.0), t(0.0), t(0.0)];
            let modal = |m: &DMatrix<T>, c: DMatrix<T>| {
                let sys = MdofSystem::new(m.clone(), c, k.clone()).unwrap();
                ModalBasis::new(&sys).unwrap().is_some()
            };
            assert!(modal(&diagonal, &k * t(0.01)));
            assert!(!modal(&consistent, &consistent * t(0.2) + &k * t(0.01)));
            assert!(!modal(&diagonal, dashpot.clone()));
            assert!(!modal(&consistent, dashpot));
            let link = ChainLink {
                mass: t(1.0),
                stiffness: t(4.0),
                damping: t(0.0),
            };
            let chain = MdofSystem::chain(&[link; 5])
                .unwrap()
                .with_rayleigh_damping(t(0.1), t(0.01))
                .unwrap();
            let basis = ModalBasis::new(&chain).unwrap().unwrap();
            // cⱼ = α + β ωⱼ², taken as declared.
            for row in &basis.rows {
                assert_eq!(row[1], -(t(0.1) + t(0.01) * -row[0]));
            }
        }
        check::<f64>();
        check::<f32>();
    }
}
