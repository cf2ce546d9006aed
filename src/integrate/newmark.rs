//! The Newmark-β family.

use super::alpha::{Alpha, AlphaWorkspace};
use super::{Integrator, Kind, LinearDynamics, MethodInfo, Scheme, State};
use crate::Real;
#[cfg(doc)]
use crate::VibrationError;
use crate::error::{Result, finite};

/// Newmark-β: the structural-dynamics standard,
///
/// ```text
/// x_{n+1} = x_n + h v_n + h² ((½ − β) a_n + β a_{n+1})
/// v_{n+1} = v_n + h ((1 − γ) a_n + γ a_{n+1})
/// M a_{n+1} + C v_{n+1} + K x_{n+1} = f(t_{n+1})
/// ```
///
/// solved for `a_{n+1}` with the effective matrix `M + γ h C + β h² K`, factored once
/// per step size (never per step). Second order for `γ = ½`, first order otherwise
/// (with numerical damping for `γ > ½`); unconditionally stable for
/// `2β ≥ γ ≥ ½`.
///
/// | constructor | β | γ | |
/// |---|---|---|---|
/// | [`average_acceleration`](Self::average_acceleration) | ¼ | ½ | unconditionally stable, no numerical damping: energy conserved exactly on an undamped linear system (the trapezoidal rule) |
/// | [`linear_acceleration`](Self::linear_acceleration) | ⅙ | ½ | stable for `ω h < 2√3 ≈ 3.46`, more accurate period |
/// | [`central_difference`](Self::central_difference) | 0 | ½ | stable for `ω h < 2`; velocity Verlet with the damping treated implicitly (order 2 with damping) |
/// | [`new`](Self::new) | any ≥ 0 | any ≥ 0 | |
///
/// Implemented for [`LinearDynamics`] (it needs the matrices it factors).
///
/// # Examples
///
/// ```
/// use vibration::integrate::{Newmark, Output, Simulation};
/// use vibration::prelude::*;
/// let s = MassSpringDamper::new(1.0, 0.0, 1e4)?; // ω = 100 rad/s
/// let f = Step::constant(0.0)?;
/// // ω h = 100: far beyond any explicit method's limit, and still bounded.
/// let run = Simulation::new(&s, &f).initial(1.0, 0.0).span(0.0, 1000.0)?.run(&Newmark::average_acceleration().with_step(1.0), Output::steps())?;
/// assert!(run.energies().iter().all(|e| (e - 5e3).abs() < 1e-9 * 5e3));
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Newmark<T> {
    beta: T,
    gamma: T,
}

impl<T: Real> Newmark<T> {
    /// Newmark with any `beta` (β ≥ 0) and `gamma` (γ ≥ 0).
    ///
    /// # Errors
    ///
    /// [`NonFinite`](VibrationError::NonFinite) or [`Negative`](VibrationError::Negative).
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::integrate::Newmark;
    /// assert!(Newmark::new(0.3_f64, 0.6).is_ok());
    /// assert!(Newmark::new(-0.1_f64, 0.5).is_err());
    /// ```
    pub fn new(beta: T, gamma: T) -> Result<Self> {
        let beta = crate::error::non_negative("Newmark beta", finite("Newmark beta", beta)?)?;
        let gamma = crate::error::non_negative("Newmark gamma", finite("Newmark gamma", gamma)?)?;
        Ok(Self { beta, gamma })
    }

    /// β = ¼, γ = ½: the average (constant) acceleration method.
    ///
    /// ```
    /// use vibration::integrate::Newmark;
    /// assert_eq!(Newmark::<f64>::average_acceleration().parameters(), (0.25, 0.5));
    /// ```
    pub fn average_acceleration() -> Self {
        Self {
            beta: T::lit(0.25),
            gamma: T::lit(0.5),
        }
    }

    /// β = ⅙, γ = ½: the linear acceleration method.
    ///
    /// ```
    /// use vibration::integrate::Newmark;
    /// assert_eq!(Newmark::<f64>::linear_acceleration().parameters().0, 1.0 / 6.0);
    /// ```
    pub fn linear_acceleration() -> Self {
        Self {
            beta: T::one() / T::lit(6.0),
            gamma: T::lit(0.5),
        }
    }

    /// β = 0, γ = ½: the central difference method.
    ///
    /// ```
    /// use vibration::integrate::Newmark;
    /// assert_eq!(Newmark::<f64>::central_difference().parameters(), (0.0, 0.5));
    /// ```
    pub fn central_difference() -> Self {
        Self {
            beta: T::zero(),
            gamma: T::lit(0.5),
        }
    }

    /// `(β, γ)`.
    ///
    /// ```
    /// use vibration::integrate::Newmark;
    /// assert_eq!(Newmark::new(0.3_f64, 0.6)?.parameters(), (0.3, 0.6));
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn parameters(&self) -> (T, T) {
        (self.beta, self.gamma)
    }

    fn core(&self) -> Alpha<T> {
        Alpha {
            am: T::zero(),
            af: T::zero(),
            beta: self.beta,
            gamma: self.gamma,
        }
    }
}

impl<T: Real> Scheme<T> for Newmark<T> {
    fn info(&self) -> MethodInfo {
        let half = T::lit(0.5);
        MethodInfo {
            name: "Newmark",
            order: if self.gamma == half { 2 } else { 1 },
            kind: Kind::Implicit,
            symplectic: self.gamma == half && self.beta == T::lit(0.25),
            takes_damping: true,
            evaluations_per_step: 1,
            algorithmic_acceleration: false,
        }
    }

    /// For `γ ≥ ½` and `2β < γ` (central difference, linear acceleration):
    /// `Ω_crit/ω` with `Ω_crit = (ζ(γ − ½) + √(γ/2 − β + ζ²(γ − ½)²))/(γ/2 − β)` and
    /// `ζ = c/(2ω)` (Hughes, *The Finite Element Method*, 1987, §9.1); none for
    /// `2β ≥ γ ≥ ½` (unconditionally stable). 0 for `γ < ½`: its negative numerical
    /// damping amplifies every undamped mode at every step (a run refuses it).
    fn stable_step(&self, omega: T, damping_rate: T) -> Option<T> {
        let (b, g, half) = (self.beta, self.gamma, T::lit(0.5));
        if g < half {
            return Some(T::zero());
        }
        let gap = g * half - b;
        if gap <= T::zero() || omega <= T::zero() {
            return None;
        }
        let zeta = damping_rate / (T::lit(2.0) * omega);
        let e = zeta * (g - half);
        Some((e + (gap + e * e).sqrt()) / gap / omega)
    }
}

impl<T: Real, D: LinearDynamics<T>> Integrator<T, D> for Newmark<T> {
    type Workspace = AlphaWorkspace<T, D::Coords>;

    fn workspace(&self, d: &D, h: T) -> Result<Self::Workspace> {
        self.core().workspace(d, h)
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
        ws.step::<false, D>(d, s, h, t1)
    }
}
