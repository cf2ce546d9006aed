//! The n-storey shear building.

use super::TunedMassDamper;
use crate::error::{Result, VibrationError};
use crate::{ChainLink, MdofSystem, Real};

#[cfg(doc)]
use crate::SecondOrderSystem;
use nalgebra::DVector;

/// One storey of a [`ShearBuilding`]: the floor mass (kg) and the lateral stiffness of
/// the columns below it (N/m, the storey shear per unit inter-storey drift).
///
/// # Examples
///
/// ```
/// use vibration::structures::Storey;
/// let s = Storey { mass: 2.5e5_f64, stiffness: 1.2e8 };
/// assert_eq!(s.mass, 2.5e5);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Storey<T> {
    /// The floor mass (kg).
    pub mass: T,
    /// The storey stiffness to the floor below, or to the ground for the first storey (N/m).
    pub stiffness: T,
}

/// The damping of a [`ShearBuilding`].
///
/// `#[non_exhaustive]`: more models may be added.
///
/// # Examples
///
/// ```
/// use vibration::modal::Modes;
/// use vibration::structures::{BuildingDamping, ShearBuilding};
/// use vibration::SecondOrderSystem;
/// let d = BuildingDamping::Rayleigh { alpha: 0.3_f64, beta: 0.002 };
/// assert_ne!(d, BuildingDamping::None);
/// // 5 % in every mode, the usual design assumption:
/// let b = ShearBuilding::uniform(6, 1e5_f64, 1e8, BuildingDamping::Ratio(0.05))?;
/// let z = Modes::new(&b)?.damping_ratios(&b.damping_matrix())?;
/// assert!(z.iter().all(|&z| (z - 0.05).abs() < 1e-12));
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[non_exhaustive]
#[derive(Debug, Clone, PartialEq)]
pub enum BuildingDamping<T> {
    /// No damping, `C = 0`.
    None,
    /// Rayleigh damping `C = α M + β K`: `alpha` in 1/s, `beta` in s; mode `j` gets
    /// `ζⱼ = α/(2ωⱼ) + βωⱼ/2`.
    Rayleigh {
        /// The mass-proportional coefficient α (1/s).
        alpha: T,
        /// The stiffness-proportional coefficient β (s).
        beta: T,
    },
    /// The same damping ratio ζ in every mode (modal damping,
    /// [`MdofSystem::with_modal_damping`]).
    Ratio(T),
    /// A damping ratio per mode, lowest mode first; one for every storey.
    ModalRatios(Vec<T>),
}

/// A fixed-base shear building of `n` storeys: rigid floors that move only
/// horizontally, massless columns that bend in double curvature. Coordinates are the
/// floor displacements relative to the ground, from the first floor up (m):
///
/// ```text
/// M = diag(m₁ … mₙ)                                              (kg)
/// K = tridiag(−kᵢ, kᵢ + kᵢ₊₁, −kᵢ₊₁),  kₙ₊₁ = 0                   (N/m)
/// C from BuildingDamping                                          (N·s/m)
///
/// M u'' + C u' + K u = −M ι a_g(t),   ι = (1, 1, …, 1)ᵀ
/// ```
///
/// The influence vector `ι` couples the ground acceleration `a_g` (m/s²) into every
/// coordinate: each floor (and an attached damper) moves with the ground as a rigid body.
/// A `ShearBuilding` is a [`SecondOrderSystem`] (its matrices are those of
/// [`system`](Self::system)), so the frequency module and `natural_frequencies` take it
/// directly.
///
/// # Examples
///
/// ```
/// use vibration::structures::{BuildingDamping, ShearBuilding, Storey};
/// use vibration::SecondOrderSystem;
///
/// // Three storeys, heavier at the bottom, 2 % Rayleigh-like damping.
/// let b = ShearBuilding::new(
///     &[
///         Storey { mass: 3e5, stiffness: 3e8 },
///         Storey { mass: 2e5, stiffness: 2e8 },
///         Storey { mass: 1e5, stiffness: 1e8 },
///     ],
///     BuildingDamping::Rayleigh { alpha: 0.5, beta: 1e-3 },
/// )?;
/// assert_eq!(b.total_mass(), 6e5);
/// assert_eq!(b.influence().len(), 3);
/// let k = b.stiffness_matrix();
/// assert_eq!((k[(0, 0)], k[(0, 1)], k[(2, 2)]), (5e8, -2e8, 1e8));
/// assert_eq!(b.natural_frequencies()?.len(), 3);
/// // The effective earthquake load −M ι a_g for a_g = 2 m/s².
/// assert_eq!(b.earthquake_load(2.0)[0], -6e5);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone)]
pub struct ShearBuilding<T: Real> {
    system: MdofSystem<T>,
    influence: DVector<T>,
    storeys: usize,
    dampers: Vec<usize>,
}

impl<T: Real> ShearBuilding<T> {
    /// A building from its storeys, ground first, and its damping.
    ///
    /// # Errors
    ///
    /// [`Empty`](VibrationError::Empty) for no storeys;
    /// [`NonPositive`](VibrationError::NonPositive) for a mass ≤ 0;
    /// [`Negative`](VibrationError::Negative) for a negative stiffness, Rayleigh
    /// coefficient or damping ratio; [`LengthMismatch`](VibrationError::LengthMismatch)
    /// unless there is one modal ratio per storey;
    /// [`NonFinite`](VibrationError::NonFinite) for NaN or infinite input;
    /// [`Overflow`](VibrationError::Overflow) if a matrix entry overflows.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::structures::{BuildingDamping, ShearBuilding, Storey};
    /// use vibration::VibrationError;
    /// assert!(matches!(
    ///     ShearBuilding::<f64>::new(&[], BuildingDamping::None),
    ///     Err(VibrationError::Empty { .. })
    /// ));
    /// let bad = Storey { mass: 1e5, stiffness: -1.0 };
    /// assert!(matches!(
    ///     ShearBuilding::new(&[bad], BuildingDamping::None),
    ///     Err(VibrationError::Negative { name: "stiffness", .. })
    /// ));
    /// ```
    pub fn new(storeys: &[Storey<T>], damping: BuildingDamping<T>) -> Result<Self> {
        if storeys.is_empty() {
            return Err(VibrationError::Empty { name: "storeys" });
        }
        let links: Vec<ChainLink<T>> = storeys
            .iter()
            .map(|s| ChainLink {
                mass: s.mass,
                stiffness: s.stiffness,
                damping: T::zero(),
            })
            .collect();
        let chain = MdofSystem::chain(&links)?;
        let system = match damping {
            BuildingDamping::None => chain,
            BuildingDamping::Rayleigh { alpha, beta } => {
                chain.with_rayleigh_damping(alpha, beta)?
            }
            BuildingDamping::Ratio(z) => {
                let n = storeys.len();
                chain.with_modal_damping(&vec![z; n])?
            }
            BuildingDamping::ModalRatios(z) => chain.with_modal_damping(&z)?,
        };
        let n = storeys.len();
        Ok(Self {
            system,
            influence: DVector::from_element(n, T::one()),
            storeys: n,
            dampers: Vec::new(),
        })
    }

    /// `n` identical storeys of floor mass `mass` (kg) and storey stiffness `stiffness`
    /// (N/m).
    ///
    /// # Errors
    ///
    /// As [`new`](Self::new); [`TooLarge`](VibrationError::TooLarge) for an `n` that
    /// memory cannot hold.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::structures::{BuildingDamping, ShearBuilding};
    /// use vibration::SecondOrderSystem;
    /// let b = ShearBuilding::uniform(10, 1e5_f64, 1e8, BuildingDamping::None)?;
    /// // Fixed–free chain: ωⱼ = 2√(k/m) sin((2j−1)π/(2(2n+1))).
    /// let w1 = 2.0 * (1e3_f64).sqrt() * (std::f64::consts::PI / 42.0).sin();
    /// assert!((b.natural_frequencies()?[0].value() - w1).abs() < 1e-12 * w1);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn uniform(n: usize, mass: T, stiffness: T, damping: BuildingDamping<T>) -> Result<Self> {
        let storeys = crate::numerics::alloc::filled("storeys", n, Storey { mass, stiffness })?;
        Self::new(&storeys, damping)
    }

    /// The building with a [`TunedMassDamper`] on floor `floor` (0 = first floor,
    /// `storeys() − 1` = roof). The damper becomes the last coordinate (its displacement
    /// relative to the ground), with influence 1; the building's own damping matrix is
    /// kept as it is (a Rayleigh `C` is not recomputed with the damper's mass).
    ///
    /// # Errors
    ///
    /// [`IndexOutOfRange`](VibrationError::IndexOutOfRange) (`"floor"`) if there is no
    /// such floor; [`Overflow`](VibrationError::Overflow) if an entry overflows.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::structures::{BuildingDamping, ShearBuilding, TunedMassDamper};
    /// use vibration::SecondOrderSystem;
    /// let b = ShearBuilding::uniform(4, 1e5_f64, 1e8, BuildingDamping::None)?;
    /// let tmd = TunedMassDamper::new(5e3, 1e4, 1e6)?;
    /// let with = b.with_tuned_mass_damper(3, tmd)?;
    /// assert_eq!((with.dof(), with.storeys(), with.dampers()), (5, 4, &[4][..]));
    /// assert_eq!(with.total_mass(), 4.05e5);
    /// assert!(b.with_tuned_mass_damper(4, tmd).is_err());
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn with_tuned_mass_damper(&self, floor: usize, tmd: TunedMassDamper<T>) -> Result<Self> {
        if floor >= self.storeys {
            return Err(VibrationError::IndexOutOfRange {
                name: "floor",
                index: floor,
                len: self.storeys,
            });
        }
        let s = &self.system;
        let (m, c, k) = tmd.attach_matrices(
            &s.mass().to_dense()?,
            &s.damping().to_dense()?,
            &s.stiffness().to_dense()?,
            floor,
        )?;
        let n = m.nrows();
        let mut dampers = self.dampers.clone();
        dampers.push(n - 1);
        Ok(Self {
            system: MdofSystem::new(m, c, k)?,
            influence: DVector::from_element(n, T::one()),
            storeys: self.storeys,
            dampers,
        })
    }

    /// The system `M u'' + C u' + K u = f`.
    pub fn system(&self) -> &MdofSystem<T> {
        &self.system
    }

    /// The system, by value.
    pub fn into_system(self) -> MdofSystem<T> {
        self.system
    }

    /// The ground-motion influence vector `ι` (all ones).
    pub fn influence(&self) -> &DVector<T> {
        &self.influence
    }

    /// The number of storeys (floors), without dampers.
    pub fn storeys(&self) -> usize {
        self.storeys
    }

    /// The coordinates of the attached dampers, in the order they were attached.
    pub fn dampers(&self) -> &[usize] {
        &self.dampers
    }

    /// The total mass `ιᵀ M ι` (kg), dampers included.
    pub fn total_mass(&self) -> T {
        let m = self.system.mass();
        (0..m.dim()).fold(T::zero(), |s, i| s + m[(i, i)])
    }

    /// The effective earthquake load `−M ι a_g` (N) for a ground acceleration `a_g`
    /// (m/s²).
    pub fn earthquake_load(&self, ground_acceleration: T) -> DVector<T> {
        let mut f = DVector::zeros(self.influence.len());
        self.system
            .mass()
            .mul_vec(self.influence.as_slice(), f.as_mut_slice());
        -f * ground_acceleration
    }
}

crate::structures::delegate_second_order!(ShearBuilding);
