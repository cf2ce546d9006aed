//! Undamped modes `K φ = ω² M φ`: frequencies, mass-normalised shapes, participation and
//! effective modal mass.

use crate::error::{Result, VibrationError};
use crate::matrix::SymmetricMatrix;
use crate::numerics::jacobi::dot2;
use crate::units::{Hertz, RadPerSec};
use crate::{Real, SecondOrderSystem};
use nalgebra::{DMatrix, DVector, DVectorView};

/// The undamped modes of a system: the solutions of the generalized symmetric
/// eigenproblem
///
/// ```text
/// K φⱼ = ωⱼ² M φⱼ,    ω₁ ≤ ω₂ ≤ … (rad/s),    Φᵀ M Φ = I,    Φᵀ K Φ = diag(ωⱼ²)
/// ```
///
/// computed as the symmetric eigenproblem of `L⁻¹ K L⁻ᵀ` with `M = L Lᵀ` (both scaled,
/// the frequencies rescaled once on mantissas, so nothing overflows): the same path, and
/// the same frequencies bit for bit, as [`SecondOrderSystem::natural_frequencies`].
///
/// # Accuracy
///
/// - **`K` positive definite** (no rigid-body mode): the eigenvalues come from one-sided
///   Jacobi on `L⁻¹ G`, `K = G Gᵀ`, with `G = B diag(√k)` from the model's
///   [`stiffness_elements`](SecondOrderSystem::stiffness_elements) (a chain's springs)
///   or else the Cholesky factor of `K`, followed in the latter case by the Rayleigh quotient
///   `φᵀKφ/φᵀMφ` of the stored matrices in compensated arithmetic. Each `ωⱼ` is then
///   accurate relative to itself, not to `ω_max`: within 64 n ε of the 50-digit values
///   for every mode of a chain whose ground spring is 1e-16 of the others, and for the
///   first modes of a 40-element cantilever (`ω_max²/ω₁² ≈ 7e8`; a dense QR solver's
///   error there is `ε ω_max²`). In f32 a 16-element cantilever's `ω₁` is within 5.1e-5
///   of the f64 modes of the same matrices (`64 n ε₃₂` is the bound tested). One-sided
///   Jacobi costs a multiple of the QR solver's O(n³) (several sweeps over the n²/2
///   column pairs).
/// - **`K` singular** (rigid-body modes; without elements, also a `K` whose smallest
///   Rayleigh quotient is below `(n ε)² ω_max²`): the tridiagonal QR eigen solver, accurate to a
///   multiple of `ε ω_max²` in `ω²`; [`is_rigid_body`](Self::is_rigid_body) tells which
///   modes are zero to that rounding.
///
/// The shapes `φⱼ` are
/// **mass-normalised** (`φⱼᵀ M φⱼ = 1`, so the modal mass is 1 and the modal stiffness
/// `ωⱼ²`) with the sign convention that the component of largest magnitude is positive.
/// Units: `φ` in (coordinate unit)/√(mass unit), e.g. 1/√kg for displacements in m.
///
/// For an influence vector `ι` (the displacement of every coordinate for a unit
/// displacement of the ground, all ones for a shear building), the participation factor
/// is `Γⱼ = φⱼᵀ M ι` (√kg), the effective modal mass `Γⱼ²` (kg), and the effective masses
/// sum to the total mass along `ι`, `ιᵀ M ι`.
///
/// # Examples
///
/// ```
/// use vibration::modal::Modes;
/// use vibration::{ChainLink, MdofSystem};
///
/// // A 3-storey shear building, 1 t floors, 2 MN/m storeys.
/// let storey = ChainLink { mass: 1e3_f64, stiffness: 2e6, damping: 0.0 };
/// let b = MdofSystem::chain(&[storey; 3])?;
/// let modes = Modes::new(&b)?;
/// let w = modes.frequencies();
/// assert!(w[0].value() < w[1].value() && w[1].value() < w[2].value());
/// // The 90 % rule: how many modes carry 90 % of the mass along the ground motion.
/// let iota = [1.0; 3];
/// let fractions = modes.cumulative_effective_mass_fraction(&iota)?;
/// assert!(fractions[0] > 0.9 && (fractions[2] - 1.0).abs() < 1e-12);
/// assert_eq!(modes.modes_for_mass_fraction(&iota, 0.9)?, 1);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Modes<T: Real> {
    omega: Vec<RadPerSec<T>>,
    /// `ω²` (may be +∞ where ω is representable but its square is not).
    omega2: Vec<T>,
    shapes: DMatrix<T>,
    /// `M` and `K` as the system stores them.
    mass: SymmetricMatrix<T>,
    /// Whether the frequencies are relatively accurate (`K` positive definite).
    relative: bool,
    stiffness: SymmetricMatrix<T>,
    /// The model's stiffness elements `B`, `k` (`K = B diag(k) Bᵀ`), if it gives them.
    elements: Option<(DMatrix<T>, Vec<T>)>,
}

impl<T: Real> Modes<T> {
    /// The modes of `system` (its mass and stiffness matrices).
    ///
    /// # Errors
    ///
    /// [`NotPositiveDefinite`](VibrationError::NotPositiveDefinite) if `M` cannot be
    /// factored (only for a user implementation of [`SecondOrderSystem`]);
    /// [`Overflow`](VibrationError::Overflow);
    /// [`NoConvergence`](VibrationError::NoConvergence).
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{modal::Modes, MassSpringDamper};
    /// let m = Modes::new(&MassSpringDamper::new(4.0_f64, 0.0, 16.0)?)?;
    /// assert_eq!(m.frequencies()[0].value(), 2.0);
    /// assert_eq!(m.shape(0)?[0], 0.5); // 1/√m
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn new<S: SecondOrderSystem<T> + ?Sized>(system: &S) -> Result<Self> {
        let m = crate::system::undamped_modes(system)?;
        let omega2 = m.omega.iter().map(|&w| w * w).collect();
        Ok(Self {
            omega: m.omega.into_iter().map(RadPerSec).collect(),
            omega2,
            shapes: m.shapes,
            mass: system.mass_storage()?.into_owned(),
            relative: m.relative,
            stiffness: system.stiffness_storage()?.into_owned(),
            elements: m.elements,
        })
    }

    /// The number of modes (degrees of freedom).
    pub fn len(&self) -> usize {
        self.omega.len()
    }

    /// Always `false`: a system has at least one mode.
    pub fn is_empty(&self) -> bool {
        self.omega.is_empty()
    }

    /// The natural frequencies `ωⱼ` in rad/s, ascending.
    pub fn frequencies(&self) -> &[RadPerSec<T>] {
        &self.omega
    }

    /// The natural frequencies `fⱼ = ωⱼ/2π` in Hz, ascending, converted as they are read.
    ///
    /// ```
    /// use vibration::{modal::Modes, MassSpringDamper};
    /// let m = Modes::new(&MassSpringDamper::new(1.0_f64, 0.0, 16.0 * std::f64::consts::PI.powi(2))?)?;
    /// let hz: Vec<f64> = m.frequencies_hz().map(|f| f.value()).collect();
    /// assert!((hz[0] - 2.0).abs() < 1e-15);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn frequencies_hz(
        &self,
    ) -> impl ExactSizeIterator<Item = Hertz<T>> + DoubleEndedIterator + Clone + '_ {
        self.omega.iter().map(|w| w.to_hz())
    }

    /// Whether mode `j` (0-based) is a rigid-body mode: `ωⱼ = 0` up to the rounding of
    /// the eigen solver, i.e. `K` is singular (no positive definite factorisation) and
    /// `ωⱼ² ≤ 64 n ε ω_max²`. When `K` is positive definite no mode is rigid-body, however
    /// small its frequency (each is then accurate relative to itself, see [`Modes`]).
    ///
    /// # Errors
    ///
    /// [`IndexOutOfRange`](VibrationError::IndexOutOfRange) for `j ≥ n`.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{modal::Modes, ChainLink, MdofSystem};
    /// let link = |k| ChainLink { mass: 1.0_f64, stiffness: k, damping: 0.0 };
    /// // Free–free: a rigid-body mode and ω = √2.
    /// let free = Modes::new(&MdofSystem::chain(&[link(0.0), link(1.0)])?)?;
    /// assert!(free.is_rigid_body(0)? && !free.is_rigid_body(1)?);
    /// // A ground spring 1e-16 of the other: ω₁ ≈ 7.1e-9 rad/s, elastic.
    /// let soft = Modes::new(&MdofSystem::chain(&[link(1e-16), link(1.0)])?)?;
    /// assert!(!soft.is_rigid_body(0)?);
    /// assert!((soft.frequencies()[0].value() / 0.5e-16_f64.sqrt() - 1.0).abs() < 1e-8);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn is_rigid_body(&self, j: usize) -> Result<bool> {
        self.check(j)?;
        let omega: Vec<T> = self.omega.iter().map(|w| w.value()).collect();
        Ok(crate::system::is_rigid_body(&omega, j, self.relative))
    }

    /// The eigenvalues `ωⱼ²` (rad²/s²): the modal stiffnesses of the mass-normalised
    /// shapes (+∞ where `ωⱼ` is representable and its square is not).
    pub fn eigenvalues(&self) -> &[T] {
        &self.omega2
    }

    /// The mass-normalised shapes as the columns of `Φ` (n×n).
    pub fn shapes(&self) -> &DMatrix<T> {
        &self.shapes
    }

    /// Shape `j` (0-based), mass-normalised: column `j` of [`shapes`](Self::shapes), as
    /// a view (`.into_owned()` copies it).
    ///
    /// # Errors
    ///
    /// [`IndexOutOfRange`](VibrationError::IndexOutOfRange) for `j ≥ n`.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{modal::Modes, ChainLink, MdofSystem};
    /// let link = ChainLink { mass: 1.0_f64, stiffness: 1.0, damping: 0.0 };
    /// let modes = Modes::new(&MdofSystem::chain(&[link; 2])?)?;
    /// let phi = modes.shape(0)?;
    /// assert!(phi[0] > 0.0 && phi[1] > phi[0]); // the first mode: both move one way
    /// assert!(modes.shape(2).is_err());
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn shape(&self, j: usize) -> Result<DVectorView<'_, T>> {
        self.check(j)?;
        Ok(self.shapes.column(j))
    }

    /// The generalized (modal) mass `φ̂ⱼᵀ M φ̂ⱼ` and stiffness `φ̂ⱼᵀ K φ̂ⱼ = ωⱼ² φ̂ⱼᵀ M φ̂ⱼ`
    /// of shape `j` scaled to a largest component of 1 (`φ̂ⱼ = φⱼ / max|φⱼ|`), the
    /// normalisation of hand calculations; for the mass-normalised shapes they are 1 and
    /// `ωⱼ²`.
    ///
    /// # Errors
    ///
    /// [`IndexOutOfRange`](VibrationError::IndexOutOfRange) for `j ≥ n`.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{modal::Modes, MassSpringDamper};
    /// let m = Modes::new(&MassSpringDamper::new(4.0_f64, 0.0, 16.0)?)?;
    /// assert_eq!(m.modal_mass_and_stiffness(0)?, (4.0, 16.0));
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn modal_mass_and_stiffness(&self, j: usize) -> Result<(T, T)> {
        self.check(j)?;
        let v = self.shapes.column(j);
        let big = v.iter().fold(T::zero(), |s, x| s.max(x.abs()));
        let mj = T::one() / (big * big);
        Ok((mj, mj * self.omega2[j]))
    }

    /// The participation factors `Γⱼ = φⱼᵀ M ι` (√(mass unit)) for the influence vector
    /// `iota`.
    ///
    /// Each is accurate relative to itself where the shapes allow it, not only relative
    /// to `√(ιᵀMι)`: a high mode's `φⱼᵀ M ι` is a sum that cancels to a tiny value, so for
    /// the modes above the `|Γ|`-weighted mean eigenvalue `λ̄ = Σ λᵣ|Γᵣ| / Σ|Γᵣ|` it is
    /// computed as `φⱼᵀ (K ι) / ωⱼ²` (the same number in exact arithmetic, since
    /// `K φⱼ = ωⱼ² M φⱼ`), whose error from the other modes' content in `φⱼ` is weighted by
    /// `ωᵣ²/ωⱼ²` instead of 1. `K ι` comes from the model's
    /// [`stiffness_elements`](SecondOrderSystem::stiffness_elements) if it has them (a
    /// shear building's `K ι = k₁ e₁` exactly), and every sum is compensated.
    ///
    /// # Errors
    ///
    /// [`LengthMismatch`](VibrationError::LengthMismatch) if `iota` does not have `n`
    /// entries; [`NonFinite`](VibrationError::NonFinite).
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{modal::Modes, MassSpringDamper};
    /// let m = Modes::new(&MassSpringDamper::new(4.0_f64, 0.0, 16.0)?)?;
    /// assert_eq!(m.participation(&[1.0])?, vec![2.0]); // √m
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn participation(&self, iota: &[T]) -> Result<Vec<T>> {
        let mi = self.mass_times(iota)?;
        let n = self.len();
        let phi = &self.shapes;
        let along = |v: &[T], j: usize| dot2((0..n).map(|i| (phi[(i, j)], v[i])));
        let by_mass: Vec<T> = (0..n).map(|j| along(mi.as_slice(), j)).collect();
        // K ι, from the elements (B (k ∘ Bᵀι)) or the stored K.
        let ki: Vec<T> = match &self.elements {
            Some((b, k)) => {
                let d: Vec<T> = (0..b.ncols())
                    .map(|c| k[c] * dot2((0..n).map(|r| (b[(r, c)], iota[r]))))
                    .collect();
                (0..n)
                    .map(|r| dot2((0..b.ncols()).map(|c| (b[(r, c)], d[c]))))
                    .collect()
            }
            None => compensated_product(&self.stiffness, iota),
        };
        let (mut num, mut den) = (T::zero(), T::zero());
        for (g, &l) in by_mass.iter().zip(&self.omega2) {
            num += l * g.abs();
            den += g.abs();
        }
        let mean = num / den;
        Ok((0..n)
            .map(|j| {
                let l = self.omega2[j];
                let by_stiffness = along(&ki, j) / l;
                if l > mean && l.finite() && by_stiffness.finite() && mean.finite() {
                    by_stiffness
                } else {
                    by_mass[j]
                }
            })
            .collect())
    }

    /// The effective modal masses `Γⱼ²` (mass unit) for `iota`; they sum to `ιᵀ M ι`.
    ///
    /// # Errors
    ///
    /// As [`participation`](Self::participation).
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{modal::Modes, ChainLink, MdofSystem};
    /// let b = MdofSystem::chain(&[
    ///     ChainLink { mass: 2.0_f64, stiffness: 3.0, damping: 0.0 },
    ///     ChainLink { mass: 1.0, stiffness: 1.0, damping: 0.0 },
    /// ])?;
    /// let e = Modes::new(&b)?.effective_mass(&[1.0, 1.0])?;
    /// assert!((e[0] + e[1] - 3.0).abs() < 1e-14); // the total mass
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn effective_mass(&self, iota: &[T]) -> Result<Vec<T>> {
        Ok(self
            .participation(iota)?
            .into_iter()
            .map(|g| g * g)
            .collect())
    }

    /// The effective-mass fraction of each mode, `Γⱼ² / (ιᵀ M ι)` (dimensionless; they
    /// sum to 1), each accurate relative to itself as [`participation`](Self::participation).
    ///
    /// # Errors
    ///
    /// As [`cumulative_effective_mass_fraction`](Self::cumulative_effective_mass_fraction).
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{modal::Modes, ChainLink, MdofSystem};
    /// let storey = ChainLink { mass: 1e3_f64, stiffness: 2e6, damping: 0.0 };
    /// let modes = Modes::new(&MdofSystem::chain(&[storey; 3])?)?;
    /// let f = modes.effective_mass_fraction(&[1.0; 3])?;
    /// assert!(f[0] > 0.9 && f[2] < 0.02);
    /// assert!((f.iter().sum::<f64>() - 1.0).abs() < 1e-14);
    /// let cumulative = modes.cumulative_effective_mass_fraction(&[1.0; 3])?;
    /// assert!((cumulative[1] - (f[0] + f[1])).abs() < 1e-15);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn effective_mass_fraction(&self, iota: &[T]) -> Result<Vec<T>> {
        let total = self.total_mass(iota)?;
        Ok(self
            .effective_mass(iota)?
            .into_iter()
            .map(|e| e / total)
            .collect())
    }

    /// The cumulative effective-mass fractions `Σ_{r ≤ j} Γᵣ² / (ιᵀ M ι)`, ascending to 1:
    /// the "90 % rule" of building codes asks for enough modes to pass 0.9.
    ///
    /// # Errors
    ///
    /// As [`participation`](Self::participation), and
    /// [`NonPositive`](VibrationError::NonPositive) if `ιᵀ M ι = 0` (a zero influence
    /// vector).
    ///
    /// # Examples
    ///
    /// See [`Modes`].
    pub fn cumulative_effective_mass_fraction(&self, iota: &[T]) -> Result<Vec<T>> {
        let total = self.total_mass(iota)?;
        let mut acc = T::zero();
        Ok(self
            .effective_mass(iota)?
            .into_iter()
            .map(|e| {
                acc += e;
                acc / total
            })
            .collect())
    }

    /// The smallest number of modes whose cumulative effective-mass fraction reaches
    /// `fraction` (e.g. 0.9).
    ///
    /// # Errors
    ///
    /// As [`cumulative_effective_mass_fraction`](Self::cumulative_effective_mass_fraction);
    /// [`InvalidRange`](VibrationError::InvalidRange) for a fraction outside (0, 1].
    ///
    /// # Examples
    ///
    /// See [`Modes`].
    pub fn modes_for_mass_fraction(&self, iota: &[T], fraction: T) -> Result<usize> {
        if !(fraction > T::zero() && fraction <= T::one()) {
            return Err(VibrationError::InvalidRange {
                name: "effective-mass fraction (0, 1]",
                from: fraction.to_f64(),
                to: 1.0,
            });
        }
        let f = self.cumulative_effective_mass_fraction(iota)?;
        // Rounding can leave the full sum a few ulps under 1.
        let target = fraction * (T::one() - T::lit(16.0 * self.len() as f64) * T::epsilon());
        Ok(f.iter()
            .position(|&x| x >= target)
            .map_or(self.len(), |i| i + 1))
    }

    /// The mass matrix the modes were computed with, as the system stores it.
    pub(crate) fn mass(&self) -> &SymmetricMatrix<T> {
        &self.mass
    }

    fn check(&self, j: usize) -> Result<()> {
        if j < self.len() {
            Ok(())
        } else {
            Err(VibrationError::IndexOutOfRange {
                name: "mode",
                index: j,
                len: self.len(),
            })
        }
    }

    /// `ιᵀ M ι`, checked positive.
    fn total_mass(&self, iota: &[T]) -> Result<T> {
        let mi = self.mass_times(iota)?;
        let total = dot2(iota.iter().copied().zip(mi.iter().copied()));
        crate::error::positive("total mass along the influence vector", total)
    }

    fn mass_times(&self, iota: &[T]) -> Result<DVector<T>> {
        if iota.len() != self.len() {
            return Err(VibrationError::LengthMismatch {
                name: "influence vector",
                left: self.len(),
                right: iota.len(),
            });
        }
        for &x in iota {
            crate::error::finite("influence vector", x)?;
        }
        Ok(DVector::from_vec(compensated_product(&self.mass, iota)))
    }
}

/// `A x` with each row's sum compensated ([`dot2`] over the row's stored entries in
/// column order, as over the dense row: the zeros add nothing), in O(nnz).
fn compensated_product<T: Real>(a: &SymmetricMatrix<T>, x: &[T]) -> Vec<T> {
    let mut rows: Vec<Vec<(usize, T)>> = vec![Vec::new(); a.dim()];
    a.for_each_lower(|i, j, v| {
        rows[i].push((j, v));
        if i != j {
            rows[j].push((i, v));
        }
    });
    rows.into_iter()
        .map(|mut row| {
            row.sort_unstable_by_key(|e| e.0);
            dot2(row.into_iter().map(|(c, v)| (v, x[c])))
        })
        .collect()
}
