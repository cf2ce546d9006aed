//! Builders for common structures, and earthquake response spectra.
//!
//! | builder | model | returns |
//! |---|---|---|
//! | [`fixed_fixed_chain`], [`uniform_fixed_fixed_chain`] | masses between two walls | [`MdofSystem`] |
//! | [`MdofSystem::chain`] (in [`system`](crate::system)) | fixed–free chain | [`MdofSystem`] |
//! | [`ShearBuilding`] ([`Storey`], [`BuildingDamping`]) | n-storey shear building, influence vector ι | wraps an [`MdofSystem`] |
//! | [`TunedMassDamper`], [`DenHartog`] | absorber on a 1-DOF primary or on a floor, optimal tuning | [`MdofSystem`], [`ShearBuilding`] |
//! | [`Beam`] ([`BeamProperties`], [`BeamSupport`]) | Euler–Bernoulli beam, Hermite cubic elements, consistent mass | wraps an [`MdofSystem`] |
//! | [`FrameModel`] ([`Node`], [`Dof`], [`Section`], [`MassMatrix`]) | plane finite elements: frame, bar and beam elements, springs, dashpots, point masses, supports, Rayleigh damping | [`FrameSystem`] (sparse, with its DOF numbering and influence vectors ([`Direction`])) |
//!
//! [`ShearBuilding`], [`Beam`] and [`FrameSystem`] are [`SecondOrderSystem`]s themselves (delegating to
//! their [`MdofSystem`]), so `natural_frequencies()` and
//! [`Frf`](crate::frequency::Frf) take them directly.
//!
//! | spectra | what |
//! |---|---|
//! | [`GroundMotion`] | a uniformly sampled ground acceleration, piecewise linear between samples; a [`Forcing`](crate::forcing::Forcing) kept as a [`Sampled`](crate::forcing::Sampled) table |
//! | [`NigamJennings`] | the exact one-step map of an oscillator under that input |
//! | [`ResponseSpectrum`], [`spectral_ordinate`], [`SpectralOrdinate`] | `S_d`, PSV, PSA, peak absolute acceleration over periods × damping ratios |
//! | [`response_history`], [`ResponseHistory`] | the time history behind an ordinate |
//! | [`PeakSearch`] | peaks at the samples (the usual definition) or also between them |
//! | [`srss`], [`cqc`], [`cqc_correlation`] | modal combination of peak responses |
//! | [`modal_ground_motion_history`] | a structure's history under a record, every mode stepped exactly |
//!
//! # Examples
//!
//! A five-storey building, its fundamental period, and the spectral displacement it
//! would see in a short record:
//!
//! ```
//! use vibration::structures::{BuildingDamping, GroundMotion, ResponseSpectrum, ShearBuilding};
//! use vibration::SecondOrderSystem;
//!
//! let b = ShearBuilding::uniform(5, 2e5_f64, 2e8, BuildingDamping::None)?;
//! let t1 = 1.0 / b.natural_frequencies_hz()?[0].value(); // s
//! // Fixed–free chain: ω₁ = 2√(k/m) sin(π/22) = 9.0 rad/s, T₁ = 0.70 s.
//! assert!((t1 - 0.698).abs() < 1e-3);
//! let dt = 0.01;
//! let a: Vec<f64> = (0..1000).map(|k| 2.0 * (9.0 * k as f64 * dt).sin()).collect();
//! let g = GroundMotion::new(dt, a)?;
//! let s = ResponseSpectrum::new(&g, &[t1], &[0.05])?;
//! assert!(s.get(0, 0).unwrap().sd > 0.0);
//! # Ok::<(), vibration::VibrationError>(())
//! ```

mod beam;
mod chain;
mod combination;
mod frame;
mod ground_motion;
mod modal_history;
mod nigam_jennings;
mod shear_building;
mod spectrum;
mod tmd;

pub use beam::{Beam, BeamProperties, BeamSupport};
pub use chain::{Spring, fixed_fixed_chain, uniform_fixed_fixed_chain};
pub use combination::{cqc, cqc_correlation, srss};
pub use frame::{Direction, Dof, FrameModel, FrameSystem, MassMatrix, Node, Section};
pub use ground_motion::GroundMotion;
pub use modal_history::modal_ground_motion_history;
pub use nigam_jennings::NigamJennings;
pub use shear_building::{BuildingDamping, ShearBuilding, Storey};
pub use spectrum::{
    PeakSearch, ResponseHistory, ResponseSpectrum, SpectralOrdinate, response_history,
    spectral_ordinate,
};
pub use tmd::{DenHartog, TunedMassDamper};

#[cfg(doc)]
use crate::{MdofSystem, SecondOrderSystem};

/// `SecondOrderSystem` for a wrapper with a `system: MdofSystem<T>` field.
macro_rules! delegate_second_order {
    ($ty:ident) => {
        impl<T: $crate::Real> $crate::SecondOrderSystem<T> for $ty<T> {
            type Coords = nalgebra::DVector<T>;

            fn dof(&self) -> usize {
                self.system.dof()
            }

            fn zero_coords(&self) -> nalgebra::DVector<T> {
                self.system.zero_coords()
            }

            fn mass_matrix(&self) -> nalgebra::DMatrix<T> {
                self.system.mass_matrix()
            }

            fn damping_matrix(&self) -> nalgebra::DMatrix<T> {
                self.system.damping_matrix()
            }

            fn stiffness_matrix(&self) -> nalgebra::DMatrix<T> {
                self.system.stiffness_matrix()
            }

            fn mass_storage(
                &self,
            ) -> $crate::Result<std::borrow::Cow<'_, $crate::matrix::SymmetricMatrix<T>>> {
                self.system.mass_storage()
            }

            fn damping_storage(
                &self,
            ) -> $crate::Result<std::borrow::Cow<'_, $crate::matrix::SymmetricMatrix<T>>> {
                self.system.damping_storage()
            }

            fn stiffness_storage(
                &self,
            ) -> $crate::Result<std::borrow::Cow<'_, $crate::matrix::SymmetricMatrix<T>>> {
                self.system.stiffness_storage()
            }

            fn stiffness_elements(&self) -> Option<(nalgebra::DMatrix<T>, Vec<T>)> {
                self.system.stiffness_elements()
            }

            fn damping_structure(&self) -> $crate::system::DampingStructure<T> {
                self.system.damping_structure()
            }

            fn mul_mass(&self, x: &nalgebra::DVector<T>, out: &mut nalgebra::DVector<T>) {
                self.system.mul_mass(x, out)
            }

            fn mul_damping(&self, v: &nalgebra::DVector<T>, out: &mut nalgebra::DVector<T>) {
                self.system.mul_damping(v, out)
            }

            fn mul_stiffness(&self, x: &nalgebra::DVector<T>, out: &mut nalgebra::DVector<T>) {
                self.system.mul_stiffness(x, out)
            }

            fn solve_mass(&self, r: &nalgebra::DVector<T>, out: &mut nalgebra::DVector<T>) {
                self.system.solve_mass(r, out)
            }

            fn natural_frequencies(&self) -> $crate::Result<Vec<$crate::units::RadPerSec<T>>> {
                self.system.natural_frequencies()
            }

            /// As [`MdofSystem`](crate::MdofSystem)'s: no allocation; panics for vectors
            /// of the wrong length.
            fn acceleration(
                &self,
                x: &nalgebra::DVector<T>,
                v: &nalgebra::DVector<T>,
                f: &nalgebra::DVector<T>,
                a: &mut nalgebra::DVector<T>,
            ) {
                self.system.acceleration(x, v, f, a)
            }

            fn kinetic_energy(&self, v: &nalgebra::DVector<T>) -> T {
                self.system.kinetic_energy(v)
            }

            fn potential_energy(&self, x: &nalgebra::DVector<T>) -> T {
                self.system.potential_energy(x)
            }
        }
    };
}
pub(crate) use delegate_second_order;
