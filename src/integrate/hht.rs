//! The Hilber–Hughes–Taylor α method.

use super::alpha::{Alpha, AlphaWorkspace};
use super::{Integrator, Kind, LinearDynamics, MethodInfo, Scheme, State};
use crate::Real;
use crate::error::{Result, VibrationError, finite};

/// HHT-α (Hilber, Hughes and Taylor 1977): Newmark with the elastic, damping and
/// external forces evaluated at `t_{n+1+α}`,
///
/// ```text
/// M a_{n+1} + (1 + α)(C v_{n+1} + K x_{n+1}) − α (C v_n + K x_n) = (1 + α) f_{n+1} − α f_n
/// ```
///
/// with `α ∈ [−⅓, 0]`, `β = (1 − α)²/4`, `γ = ½ − α`: second order, unconditionally
/// stable, and dissipative at high frequency: the spectral radius of the amplification
/// matrix tends to `ρ∞ = (1 + α)/(1 − α)` as `ω h → ∞` (so spurious high modes of a
/// stiff model die out while the low modes are barely touched). `α = 0` is Newmark's
/// average acceleration. The effective matrix is factored once per step size.
///
/// # Examples
///
/// ```
/// use vibration::integrate::HhtAlpha;
/// let m = HhtAlpha::new(-0.3_f64)?;
/// assert!((m.high_frequency_radius() - 0.7 / 1.3).abs() < 1e-15);
/// assert!(HhtAlpha::new(-0.5_f64).is_err());
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HhtAlpha<T> {
    alpha: T,
}

impl<T: Real> Default for HhtAlpha<T> {
    /// `α = −0.1` (`ρ∞ ≈ 0.82`): mild high-frequency dissipation.
    ///
    /// ```
    /// use vibration::integrate::HhtAlpha;
    /// assert_eq!(HhtAlpha::<f64>::default(), HhtAlpha::new(-0.1)?);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn default() -> Self {
        Self {
            alpha: T::lit(-0.1),
        }
    }
}

impl<T: Real> HhtAlpha<T> {
    /// HHT with `alpha` in `[−⅓, 0]`.
    ///
    /// # Errors
    ///
    /// [`NonFinite`](VibrationError::NonFinite), or
    /// [`OutOfRange`](VibrationError::OutOfRange) outside `[−⅓, 0]`.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::integrate::HhtAlpha;
    /// assert!(HhtAlpha::new(0.1_f64).is_err());
    /// assert_eq!(HhtAlpha::new(-0.1_f64)?.alpha(), -0.1);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn new(alpha: T) -> Result<Self> {
        let alpha = finite("HHT alpha", alpha)?;
        let lo = -T::one() / T::lit(3.0);
        if alpha < lo || alpha > T::zero() {
            return Err(VibrationError::OutOfRange {
                name: "HHT alpha",
                value: alpha.to_f64(),
                range: "[−1/3, 0]",
            });
        }
        Ok(Self { alpha })
    }

    /// α.
    pub fn alpha(&self) -> T {
        self.alpha
    }

    /// `ρ∞ = (1 + α)/(1 − α)`, the spectral radius as `ω h → ∞`.
    pub fn high_frequency_radius(&self) -> T {
        (T::one() + self.alpha) / (T::one() - self.alpha)
    }

    fn core(&self) -> Alpha<T> {
        let a = self.alpha;
        let one = T::one();
        Alpha {
            am: T::zero(),
            af: -a,
            beta: (one - a) * (one - a) * T::lit(0.25),
            gamma: T::lit(0.5) - a,
        }
    }
}

impl<T: Real> Scheme<T> for HhtAlpha<T> {
    fn info(&self) -> MethodInfo {
        MethodInfo {
            name: "HHT-α",
            order: 2,
            kind: Kind::Implicit,
            symplectic: false,
            takes_damping: true,
            evaluations_per_step: 1,
            algorithmic_acceleration: true,
        }
    }
}

impl<T: Real, D: LinearDynamics<T>> Integrator<T, D> for HhtAlpha<T> {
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
