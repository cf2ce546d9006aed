//! Damping models in modal terms: Rayleigh damping fitted to two target ratios, modal
//! damping (a ratio per mode), and the test for classical damping.

use super::Modes;
use crate::error::{Result, VibrationError, non_negative, positive};
use crate::numerics::linalg::max_abs;
use crate::numerics::scale::split;
use crate::units::RadPerSec;
use crate::{MdofSystem, Real, SecondOrderSystem};
use nalgebra::DMatrix;

/// Rayleigh (proportional) damping `C = αM + βK`, under which mode `j` has the damping
/// ratio `ζⱼ = α/(2ωⱼ) + βωⱼ/2`. `alpha` in 1/s, `beta` in s.
///
/// # Examples
///
/// ```
/// use vibration::modal::Rayleigh;
/// // 5 % at 2 rad/s and at 20 rad/s.
/// let r = Rayleigh::fit(2.0_f64, 0.05, 20.0, 0.05)?;
/// assert!((r.damping_ratio(2.0) - 0.05).abs() < 1e-15);
/// assert!((r.damping_ratio(20.0) - 0.05).abs() < 1e-15);
/// assert!(r.damping_ratio(6.3) < 0.05); // lighter in between, heavier outside
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rayleigh<T> {
    /// The mass-proportional coefficient α (1/s).
    pub alpha: T,
    /// The stiffness-proportional coefficient β (s).
    pub beta: T,
}

impl<T: Real> Rayleigh<T> {
    /// The α, β that give damping ratio `zeta1` at `omega1` and `zeta2` at `omega2`
    /// (rad/s or a unit type):
    ///
    /// ```text
    /// α = 2ω₁ω₂ (ζ₁ω₂ − ζ₂ω₁)/(ω₂² − ω₁²),    β = 2 (ζ₂ω₂ − ζ₁ω₁)/(ω₂² − ω₁²)
    /// ```
    ///
    /// evaluated in terms of `r = ω₁/ω₂` (the squares are never formed), so any two
    /// representable frequencies whose α and β are representable give them, e.g.
    /// `ω = 1e-300` and `1e300` rad/s.
    ///
    /// # Errors
    ///
    /// [`NonPositive`](VibrationError::NonPositive) for a frequency ≤ 0,
    /// [`Negative`](VibrationError::Negative) for a negative ratio,
    /// [`InvalidRange`](VibrationError::InvalidRange) for equal frequencies, and
    /// [`Negative`](VibrationError::Negative) naming α or β when the targets need a
    /// negative coefficient (a damping matrix that is not positive semidefinite: ζ₂/ζ₁
    /// outside `[ω₁/ω₂, ω₂/ω₁]`).
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::modal::Rayleigh;
    /// assert!(Rayleigh::fit(1.0_f64, 0.02, 1.0, 0.05).is_err()); // same frequency
    /// assert!(Rayleigh::fit(1.0_f64, 0.01, 10.0, 0.5).is_err()); // would need α < 0
    /// ```
    pub fn fit(
        omega1: impl Into<RadPerSec<T>>,
        zeta1: T,
        omega2: impl Into<RadPerSec<T>>,
        zeta2: T,
    ) -> Result<Self> {
        let w1 = positive("omega1", omega1.into().value())?;
        let w2 = positive("omega2", omega2.into().value())?;
        let z1 = non_negative("zeta1", zeta1)?;
        let z2 = non_negative("zeta2", zeta2)?;
        if w1 == w2 {
            return Err(VibrationError::InvalidRange {
                name: "Rayleigh fit frequencies",
                from: w1.to_f64(),
                to: w2.to_f64(),
            });
        }
        // With ω₁ < ω₂ (the formulas are symmetric in the two targets) and r = ω₁/ω₂,
        // ω₂² − ω₁² = ω₂² (1 − r)(1 + r) cancels against the ω₂ factors of the numerators:
        // α = 2ω₁(ζ₁ − ζ₂r)/((1 − r)(1 + r)), β = 2(ζ₂ − ζ₁r)/((1 − r)(1 + r))/ω₂, so no
        // intermediate overflows or underflows while α and β are representable.
        // 1 − r = (ω₂ − ω₁)/ω₂ keeps the exact difference of close frequencies.
        let (w1, z1, w2, z2) = if w1 < w2 {
            (w1, z1, w2, z2)
        } else {
            (w2, z2, w1, z1)
        };
        let r = w1 / w2;
        let g = (w2 - w1) / w2;
        let d = g * (T::one() + r);
        let two = T::lit(2.0);
        // The signs of ζ₁ω₂ − ζ₂ω₁ and ζ₂ω₂ − ζ₁ω₁ from the exact products (r may have
        // underflowed): a target that needs a negative coefficient is refused.
        let needs_negative = |name: &'static str, value: T| {
            Err(VibrationError::Negative {
                name,
                value: value.to_f64(),
            })
        };
        // ζ₁ − ζ₂ r = (ζ₁ − ζ₂) + ζ₂ (1 − r), without the cancellation of ζ₂ r against
        // ζ₁ at close frequencies (and the same for β).
        let mut alpha = w1 * (two * ((z1 - z2) + z2 * g) / d);
        let mut beta = two * ((z2 - z1) + z1 * g) / d / w2;
        if product_less(z1, w2, z2, w1) {
            return needs_negative("Rayleigh alpha", alpha.min(-T::min_positive()));
        }
        if product_less(z2, w2, z1, w1) {
            return needs_negative("Rayleigh beta", beta.min(-T::min_positive()));
        }
        alpha = alpha.max(T::zero());
        beta = beta.max(T::zero());
        let r = Self {
            alpha: crate::error::representable("Rayleigh alpha", alpha)?,
            beta: crate::error::representable("Rayleigh beta", beta)?,
        };
        Ok(r)
    }

    /// The damping ratio `α/(2ω) + βω/2` at `omega` (rad/s or a unit type).
    pub fn damping_ratio(&self, omega: impl Into<RadPerSec<T>>) -> T {
        let w = omega.into().value();
        self.alpha / (T::lit(2.0) * w) + self.beta * w * T::lit(0.5)
    }
}

/// `a·b < c·d` for finite `a, b, c, d ≥ 0`, from mantissas and exponents (no product
/// overflows or underflows).
fn product_less<T: Real>(a: T, b: T, c: T, d: T) -> bool {
    if c == T::zero() || d == T::zero() {
        return false;
    }
    if a == T::zero() || b == T::zero() {
        return true;
    }
    let normal = |x: T, y: T| {
        let ((mx, ex), (my, ey)) = (split(x), split(y));
        let m = mx * my;
        if m >= T::lit(2.0) {
            (ex + ey + 1, m * T::lit(0.5))
        } else {
            (ex + ey, m)
        }
    };
    normal(a, b) < normal(c, d)
}

impl<T: Real> Modes<T> {
    /// The damping matrix with damping ratio `zetas[j]` in mode `j` and the modes'
    /// frequencies: `C = M Φ diag(2ζⱼωⱼ) Φᵀ M`, classical by construction. Give a ratio
    /// for every mode (a shorter list leaves the higher modes undamped only if you pad it
    /// with zeros yourself: the lengths must match).
    ///
    /// # Errors
    ///
    /// [`LengthMismatch`](VibrationError::LengthMismatch) unless there is one ratio per
    /// mode; [`Negative`](VibrationError::Negative) or
    /// [`NonFinite`](VibrationError::NonFinite) for a bad ratio.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::modal::Modes;
    /// use vibration::{ChainLink, MdofSystem};
    /// let link = ChainLink { mass: 1.0_f64, stiffness: 100.0, damping: 0.0 };
    /// let sys = MdofSystem::chain(&[link; 3])?;
    /// let modes = Modes::new(&sys)?;
    /// let c = modes.damping_matrix(&[0.02, 0.03, 0.05])?;
    /// // In modal coordinates C is diagonal with 2ζω.
    /// let d = modes.shapes().transpose() * &c * modes.shapes();
    /// let w = modes.frequencies();
    /// assert!((d[(1, 1)] - 2.0 * 0.03 * w[1].value()).abs() < 1e-13);
    /// assert!(d[(0, 2)].abs() < 1e-13);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn damping_matrix(&self, zetas: &[T]) -> Result<DMatrix<T>> {
        let n = self.len();
        if zetas.len() != n {
            return Err(VibrationError::LengthMismatch {
                name: "modal damping ratios",
                left: n,
                right: zetas.len(),
            });
        }
        let phi = self.shapes();
        let mut mphi = DMatrix::zeros(n, phi.ncols());
        for j in 0..phi.ncols() {
            self.mass()
                .mul_vec(phi.column(j).as_slice(), mphi.column_mut(j).as_mut_slice());
        }
        let mut scaled = mphi.clone();
        for (j, (&z, w)) in zetas.iter().zip(self.frequencies()).enumerate() {
            let z = non_negative("modal damping ratio", z)?;
            let f = T::lit(2.0) * z * w.value();
            scaled.column_mut(j).scale_mut(f);
        }
        let c = &scaled * mphi.transpose();
        let c = (&c + c.transpose()) * T::lit(0.5);
        if c.iter().all(|x| x.finite()) {
            Ok(c)
        } else {
            Err(VibrationError::Overflow {
                quantity: "modal damping matrix",
            })
        }
    }

    /// The damping ratio of each mode under the damping matrix `c`:
    /// `ζⱼ = φⱼᵀ C φⱼ / (2ωⱼ)` (the diagonal of `C` in modal coordinates; exact for
    /// classical damping, the usual approximation otherwise). A rigid-body mode (ω = 0)
    /// with damping gets `+∞`, without damping 0.
    ///
    /// # Errors
    ///
    /// [`DimensionMismatch`](VibrationError::DimensionMismatch) if `c` is not n×n.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::modal::Modes;
    /// use vibration::{ChainLink, MdofSystem, SecondOrderSystem};
    /// let link = ChainLink { mass: 1.0_f64, stiffness: 100.0, damping: 0.0 };
    /// let sys = MdofSystem::chain(&[link; 3])?.with_rayleigh_damping(0.0, 0.002)?;
    /// let modes = Modes::new(&sys)?;
    /// let z = modes.damping_ratios(&sys.damping_matrix())?;
    /// let w = modes.frequencies();
    /// assert!((z[2] - 0.001 * w[2].value()).abs() < 1e-15); // βω/2
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn damping_ratios(&self, c: &DMatrix<T>) -> Result<Vec<T>> {
        let n = self.len();
        if c.nrows() != n || c.ncols() != n {
            return Err(VibrationError::DimensionMismatch {
                name: "damping matrix",
                expected: n,
                rows: c.nrows(),
                cols: c.ncols(),
            });
        }
        let w = self.frequencies();
        Ok((0..n)
            .map(|j| {
                let phi = self.shapes().column(j);
                let cj = phi.dot(&(c * phi));
                if w[j].value() == T::zero() {
                    if cj == T::zero() {
                        T::zero()
                    } else {
                        T::one() / T::zero()
                    }
                } else {
                    cj / (T::lit(2.0) * w[j].value())
                }
            })
            .collect())
    }
}

/// Whether the damping of `system` is **classical** (proportional): `C M⁻¹ K = K M⁻¹ C`
/// to rounding, the condition under which the undamped modes also decouple the damped
/// equations. The commutator is compared with `32 n ε ‖C‖‖M⁻¹‖‖K‖` (max-norms of the
/// scaled matrices), so that a Rayleigh or modal damping matrix built in floating point
/// passes and a damper between two floors of unequal mass does not.
///
/// # Errors
///
/// [`NotPositiveDefinite`](VibrationError::NotPositiveDefinite) if `M` cannot be factored.
///
/// # Examples
///
/// ```
/// use vibration::modal::is_classically_damped;
/// use vibration::nalgebra::dmatrix;
/// use vibration::{ChainLink, MdofSystem};
/// let link = ChainLink { mass: 1.0_f64, stiffness: 100.0, damping: 0.0 };
/// let rayleigh = MdofSystem::chain(&[link; 3])?.with_rayleigh_damping(0.1, 0.002)?;
/// assert!(is_classically_damped(&rayleigh)?);
/// let one_damper = MdofSystem::new(
///     dmatrix![1.0, 0.0; 0.0, 2.0],
///     dmatrix![0.5, 0.0; 0.0, 0.0], // a damper on the first mass only
///     dmatrix![2.0, -1.0; -1.0, 1.0],
/// )?;
/// assert!(!is_classically_damped(&one_damper)?);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
pub fn is_classically_damped<T: Real, S: SecondOrderSystem<T> + ?Sized>(
    system: &S,
) -> Result<bool> {
    let (m, c, k) = (
        system.mass_storage()?.to_dense()?,
        system.damping_storage()?.to_dense()?,
        system.stiffness_storage()?.to_dense()?,
    );
    let n = m.nrows();
    let (sc, sk) = (max_abs(&c), max_abs(&k));
    if sc == T::zero() || sk == T::zero() {
        return Ok(true);
    }
    let (c, k) = (c / sc, k / sk);
    let factor = crate::numerics::linalg::SpdFactor::new(&m, "mass matrix")?;
    // M⁻¹ K and M⁻¹ C of the scaled matrices (M/s = L Lᵀ), then the commutator.
    let mk = factor.unit_solve(&k);
    let mc = factor.unit_solve(&c);
    let comm = &c * &mk - &k * &mc;
    let minv = max_abs(&factor.unit_inverse());
    let tol = T::lit(32.0 * n as f64) * T::epsilon() * minv * T::lit(n as f64);
    Ok(max_abs(&comm) <= tol)
}

impl<T: Real> MdofSystem<T> {
    /// Returns a copy with **modal damping**: damping ratio `zetas[j]` in undamped mode
    /// `j`, `C = M Φ diag(2ζⱼωⱼ) Φᵀ M` (classical by construction; the usual way to give a
    /// building 5 % in every mode).
    ///
    /// # Errors
    ///
    /// As [`Modes::new`] and [`Modes::damping_matrix`].
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::modal::Modes;
    /// use vibration::{ChainLink, MdofSystem, SecondOrderSystem};
    /// let link = ChainLink { mass: 1e3_f64, stiffness: 2e6, damping: 0.0 };
    /// let b = MdofSystem::chain(&[link; 5])?.with_modal_damping(&[0.05; 5])?;
    /// let z = Modes::new(&b)?.damping_ratios(&b.damping_matrix())?;
    /// assert!(z.iter().all(|&z| (z - 0.05).abs() < 1e-12));
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn with_modal_damping(self, zetas: &[T]) -> Result<Self> {
        let c = Modes::new(&self)?.damping_matrix(zetas)?;
        self.with_damping_matrix(crate::matrix::SymmetricMatrix::from_dense_named(
            c,
            "damping matrix",
        )?)
    }
}
