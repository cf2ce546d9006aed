//! The generalized-α method of Chung and Hulbert.

use super::alpha::{Alpha, AlphaWorkspace};
use super::{Integrator, Kind, LinearDynamics, MethodInfo, Scheme, State};
use crate::Real;
use crate::error::{Result, VibrationError, finite};

/// Generalized-α (Chung and Hulbert 1993), by its high-frequency spectral radius
/// `ρ∞ ∈ [0, 1]`:
///
/// ```text
/// M a_{n+1−α_m} + C v_{n+1−α_f} + K x_{n+1−α_f} = f(t_{n+1−α_f})
/// α_m = (2ρ∞ − 1)/(ρ∞ + 1),  α_f = ρ∞/(ρ∞ + 1),  γ = ½ − α_m + α_f,  β = ¼ (1 − α_m + α_f)²
/// ```
///
/// (`y_{n+1−α} = (1 − α) y_{n+1} + α y_n`, the Newmark update for `x`, `v`). Second
/// order, unconditionally stable, with the least low-frequency dissipation for a given
/// high-frequency one: the spectral radius of the amplification matrix tends to `ρ∞` as
/// `ω h → ∞`. `ρ∞ = 1` is the average acceleration method; `ρ∞ = 0` annihilates the
/// highest modes in one step. The effective matrix is factored once per step size.
/// The accelerations it carries are its algorithmic ones (second-order accurate).
///
/// # Examples
///
/// ```
/// use vibration::integrate::{GeneralizedAlpha, Output, Simulation};
/// use vibration::prelude::*;
/// let s = MassSpringDamper::new(1.0, 0.4, 25.0)?;
/// let f = Harmonic::cosine(2.0, 4.5)?;
/// let exact = s.harmonic_response(f, 0.1, 0.0)?.at(10.0)?.x;
/// let run = Simulation::new(&s, &f).initial(0.1, 0.0).span(0.0, 10.0)?.run(&GeneralizedAlpha::new(0.8)?.with_step(1e-3), Output::steps())?;
/// assert!((run.last().unwrap().x - exact).abs() < 1e-5);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GeneralizedAlpha<T> {
    rho: T,
}

impl<T: Real> Default for GeneralizedAlpha<T> {
    /// `ρ∞ = 0.8`: mild high-frequency dissipation.
    ///
    /// ```
    /// use vibration::integrate::GeneralizedAlpha;
    /// assert_eq!(GeneralizedAlpha::<f64>::default(), GeneralizedAlpha::new(0.8)?);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn default() -> Self {
        Self { rho: T::lit(0.8) }
    }
}

impl<T: Real> GeneralizedAlpha<T> {
    /// Generalized-α with high-frequency spectral radius `rho_inf` in `[0, 1]`.
    ///
    /// # Errors
    ///
    /// [`NonFinite`](VibrationError::NonFinite), or
    /// [`OutOfRange`](VibrationError::OutOfRange) outside `[0, 1]`.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::integrate::GeneralizedAlpha;
    /// assert!(GeneralizedAlpha::new(1.5_f64).is_err());
    /// let (am, af, beta, gamma) = GeneralizedAlpha::new(1.0_f64)?.parameters();
    /// assert_eq!((am, af, beta, gamma), (0.5, 0.5, 0.25, 0.5));
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn new(rho_inf: T) -> Result<Self> {
        let rho = finite("rho_inf", rho_inf)?;
        if rho < T::zero() || rho > T::one() {
            return Err(VibrationError::OutOfRange {
                name: "rho_inf",
                value: rho.to_f64(),
                range: "[0, 1]",
            });
        }
        Ok(Self { rho })
    }

    /// `ρ∞`.
    pub fn rho_inf(&self) -> T {
        self.rho
    }

    /// `(α_m, α_f, β, γ)`.
    pub fn parameters(&self) -> (T, T, T, T) {
        let c = self.core();
        (c.am, c.af, c.beta, c.gamma)
    }

    fn core(&self) -> Alpha<T> {
        let (r, one) = (self.rho, T::one());
        let am = (T::lit(2.0) * r - one) / (r + one);
        let af = r / (r + one);
        let g = one - am + af;
        Alpha {
            am,
            af,
            beta: g * g * T::lit(0.25),
            gamma: T::lit(0.5) - am + af,
        }
    }
}

impl<T: Real> Scheme<T> for GeneralizedAlpha<T> {
    fn info(&self) -> MethodInfo {
        MethodInfo {
            name: "generalized-α",
            order: 2,
            kind: Kind::Implicit,
            symplectic: false,
            takes_damping: true,
            evaluations_per_step: 1,
            algorithmic_acceleration: true,
        }
    }
}

impl<T: Real, D: LinearDynamics<T>> Integrator<T, D> for GeneralizedAlpha<T> {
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
        ws.step::<true, D>(d, s, h, t1)
    }
}
