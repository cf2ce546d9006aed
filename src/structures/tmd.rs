//! Tuned mass dampers and Den Hartog's optimal tuning.

use crate::error::{Result, VibrationError, non_negative, positive, representable};
use crate::units::RadPerSec;
use crate::{MassSpringDamper, MdofSystem, Real, ScalarSystem};
use nalgebra::DMatrix;

/// Den Hartog's optimal tuning of a damped absorber on an undamped primary system under
/// harmonic force, for mass ratio `μ = m_d/m` (absorber mass over primary mass):
///
/// ```text
/// f = ω_d/ω_p = 1/(1 + μ)                (the two fixed points of the FRF equally high)
/// ζ_d = √(3μ / (8(1 + μ)³))              (the FRF flat at both fixed points, approx.)
/// peak |x_p| k_p / F₀ ≈ √(1 + 2/μ)        (the height of the fixed points)
/// ```
///
/// `ω_d = √(k_d/m_d)` and `ζ_d = c_d/(2 m_d ω_d)` are the absorber's own natural frequency
/// and damping ratio.
///
/// # Examples
///
/// ```
/// use vibration::structures::DenHartog;
/// let t = DenHartog::new(0.05_f64)?;
/// assert!((t.frequency_ratio() - 1.0 / 1.05).abs() < 1e-16);
/// assert!((t.damping_ratio() - (0.15_f64 / (8.0 * 1.05_f64.powi(3))).sqrt()).abs() < 1e-16);
/// assert!((t.peak_amplification() - 41.0_f64.sqrt()).abs() < 1e-14);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DenHartog<T> {
    mu: T,
}

impl<T: Real> DenHartog<T> {
    /// The optimal tuning for mass ratio `mass_ratio` (> 0; 0.01–0.1 in practice).
    ///
    /// # Errors
    ///
    /// [`NonPositive`](VibrationError::NonPositive) or
    /// [`NonFinite`](VibrationError::NonFinite) for a bad mass ratio.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::structures::DenHartog;
    /// assert!(DenHartog::new(0.0_f64).is_err());
    /// assert!(DenHartog::new(0.02_f64)?.frequency_ratio() < 1.0);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn new(mass_ratio: T) -> Result<Self> {
        Ok(Self {
            mu: positive("mass ratio", mass_ratio)?,
        })
    }

    /// The mass ratio μ.
    pub fn mass_ratio(&self) -> T {
        self.mu
    }

    /// The optimal frequency ratio `f = 1/(1 + μ)`.
    pub fn frequency_ratio(&self) -> T {
        T::one() / (T::one() + self.mu)
    }

    /// The optimal absorber damping ratio `ζ_d = √(3μ/(8(1 + μ)³))`.
    pub fn damping_ratio(&self) -> T {
        let p = T::one() + self.mu;
        (T::lit(3.0) * self.mu / (T::lit(8.0) * p * p * p)).sqrt()
    }

    /// The height of the fixed points, `√(1 + 2/μ)`, as a multiple of the static
    /// deflection `F₀/k_p`: the peak dynamic amplification of the optimally damped system.
    pub fn peak_amplification(&self) -> T {
        (T::one() + T::lit(2.0) / self.mu).sqrt()
    }
}

/// A tuned mass damper: a mass `m_d` (kg) on a spring `k_d` (N/m) and a dashpot `c_d`
/// (N·s/m) attached to one coordinate of a structure. Its own natural frequency is
/// `ω_d = √(k_d/m_d)` (rad/s) and damping ratio `ζ_d = c_d/(2√(k_d m_d))`.
///
/// Attached to coordinate `p` of a system `(M, C, K)` it adds one coordinate `d` (its
/// absolute displacement, or its displacement relative to the ground if the structure's
/// coordinates are, m) and the element
///
/// ```text
/// M_dd += m_d;   K_pp += k_d, K_dd += k_d, K_pd = K_dp −= k_d;   C alike with c_d.
/// ```
///
/// # Examples
///
/// ```
/// use vibration::structures::TunedMassDamper;
/// use vibration::{MassSpringDamper, SecondOrderSystem};
/// // A 1 t primary at 2 Hz with a 5 % Den Hartog damper.
/// let primary = MassSpringDamper::from_natural_frequency(1e3_f64, vibration::units::Hertz(2.0), 0.0)?;
/// let tmd = TunedMassDamper::den_hartog(0.05_f64, 1e3, vibration::units::Hertz(2.0))?;
/// assert!((tmd.mass() - 50.0).abs() < 1e-12);
/// let sys = tmd.attach_to_sdof(&primary)?;
/// assert_eq!(sys.dof(), 2);
/// // The damper splits the 2 Hz mode into two, either side of it.
/// let f = sys.natural_frequencies_hz()?;
/// assert!(f[0].value() < 2.0 && f[1].value() > 2.0);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TunedMassDamper<T> {
    mass: T,
    damping: T,
    stiffness: T,
}

impl<T: Real> TunedMassDamper<T> {
    /// A damper from its mass `m_d` (kg), damping `c_d` (N·s/m) and stiffness `k_d`
    /// (N/m): the order of [`MassSpringDamper::new`] and of `m x'' + c x' + k x`.
    ///
    /// # Errors
    ///
    /// [`NonPositive`](VibrationError::NonPositive) for `mass ≤ 0`,
    /// [`Negative`](VibrationError::Negative) for negative stiffness or damping,
    /// [`NonFinite`](VibrationError::NonFinite) for NaN or infinite input.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::structures::TunedMassDamper;
    /// let d = TunedMassDamper::new(10.0_f64, 20.0, 1000.0)?; // m_d, c_d, k_d
    /// assert_eq!(d.natural_frequency().value(), 10.0);
    /// assert!((d.damping_ratio() - 0.1).abs() < 1e-16);
    /// assert!(TunedMassDamper::new(0.0_f64, 1.0, 1.0).is_err());
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn new(mass: T, damping: T, stiffness: T) -> Result<Self> {
        Ok(Self {
            mass: positive("damper mass", mass)?,
            damping: non_negative("damper damping", damping)?,
            stiffness: non_negative("damper stiffness", stiffness)?,
        })
    }

    /// The Den Hartog damper ([`DenHartog`]) of mass ratio `mass_ratio` for a primary
    /// (mode) of mass `primary_mass` (kg; for a mode of a structure, its modal mass for a
    /// shape scaled to 1 at the attachment point) and natural frequency `primary_omega`
    /// (rad/s, [`RadPerSec`] or [`Hertz`](crate::units::Hertz)):
    /// `m_d = μ m`, `ω_d = f ω_p`, `k_d = m_d ω_d²`, `c_d = 2 ζ_d m_d ω_d`.
    ///
    /// # Errors
    ///
    /// As [`DenHartog::new`]; [`NonPositive`](VibrationError::NonPositive) or
    /// [`NonFinite`](VibrationError::NonFinite) for the primary's mass or frequency;
    /// [`Overflow`](VibrationError::Overflow) if a parameter is not representable.
    ///
    /// # Examples
    ///
    /// See [`TunedMassDamper`].
    pub fn den_hartog(
        mass_ratio: T,
        primary_mass: T,
        primary_omega: impl Into<RadPerSec<T>>,
    ) -> Result<Self> {
        let tuning = DenHartog::new(mass_ratio)?;
        let m = positive("primary mass", primary_mass)?;
        let wp = positive("primary natural frequency", primary_omega.into().value())?;
        let md = representable("damper mass", tuning.mass_ratio() * m)?;
        let wd = tuning.frequency_ratio() * wp;
        let kd = representable("damper stiffness", md * wd * wd)?;
        let cd = representable(
            "damper damping",
            T::lit(2.0) * tuning.damping_ratio() * md * wd,
        )?;
        Self::new(md, cd, kd)
    }

    /// The damper mass `m_d` (kg).
    pub fn mass(&self) -> T {
        self.mass
    }

    /// The damper damping `c_d` (N·s/m).
    pub fn damping(&self) -> T {
        self.damping
    }

    /// The damper stiffness `k_d` (N/m).
    pub fn stiffness(&self) -> T {
        self.stiffness
    }

    /// The damper's own natural frequency `√(k_d/m_d)`.
    pub fn natural_frequency(&self) -> RadPerSec<T> {
        RadPerSec((self.stiffness / self.mass).sqrt())
    }

    /// The damper's own damping ratio `c_d/(2√(k_d m_d))` (infinite for `k_d = 0`).
    pub fn damping_ratio(&self) -> T {
        self.damping / (T::lit(2.0) * (self.stiffness * self.mass).sqrt())
    }

    /// The 2-DOF system of this damper on the one-degree-of-freedom `primary`:
    /// coordinates `[x_p, x_d]` (m),
    ///
    /// ```text
    /// M = [m  0; 0 m_d],  C = [c + c_d  −c_d; −c_d  c_d],  K = [k + k_d  −k_d; −k_d  k_d]
    /// ```
    ///
    /// # Errors
    ///
    /// As [`MdofSystem::new`]; [`Overflow`](VibrationError::Overflow) if `k + k_d` or
    /// `c + c_d` overflows.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::structures::TunedMassDamper;
    /// use vibration::MassSpringDamper;
    /// let sys = TunedMassDamper::new(1.0_f64, 0.1, 2.0)?
    ///     .attach_to_sdof(&MassSpringDamper::new(10.0, 0.5, 20.0)?)?;
    /// assert_eq!(sys.stiffness()[(0, 0)], 22.0);
    /// assert_eq!(sys.damping()[(0, 1)], -0.1);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn attach_to_sdof(&self, primary: &MassSpringDamper<T>) -> Result<MdofSystem<T>> {
        let m = DMatrix::from_element(1, 1, primary.mass());
        let c = DMatrix::from_element(1, 1, primary.damping());
        let k = DMatrix::from_element(1, 1, primary.stiffness());
        let (m, c, k) = self.attach_matrices(&m, &c, &k, 0)?;
        MdofSystem::new(m, c, k)
    }

    /// `(M, C, K)` grown by one coordinate (the last) for this damper at coordinate `at`.
    pub(crate) fn attach_matrices(
        &self,
        m: &DMatrix<T>,
        c: &DMatrix<T>,
        k: &DMatrix<T>,
        at: usize,
    ) -> Result<(DMatrix<T>, DMatrix<T>, DMatrix<T>)> {
        let n = m.nrows();
        let grow = |a: &DMatrix<T>, d: T, diag: T, name| -> Result<DMatrix<T>> {
            let mut b = a.clone().resize(n + 1, n + 1, T::zero());
            b[(n, n)] += diag;
            if d != T::zero() {
                b[(at, at)] += d;
                b[(at, n)] -= d;
                b[(n, at)] -= d;
            }
            if b[(at, at)].finite() {
                Ok(b)
            } else {
                Err(VibrationError::Overflow { quantity: name })
            }
        };
        Ok((
            grow(m, T::zero(), self.mass, "mass matrix")?,
            grow(c, self.damping, self.damping, "damping matrix")?,
            grow(k, self.stiffness, self.stiffness, "stiffness matrix")?,
        ))
    }
}
