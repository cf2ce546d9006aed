//! Modal analysis: the undamped modes `K φ = ω² M φ`, damping models, complex modes of
//! non-classically damped systems, and modal superposition of frequency and time
//! responses.
//!
//! | what | where |
//! |---|---|
//! | natural frequencies (rad/s, Hz; each relatively accurate when `K` is positive definite), mass-normalised shapes, modal mass and stiffness, participation, effective masses and their per-mode and cumulative fractions, the 90 % rule, rigid-body modes | [`Modes`] |
//! | complex modes of non-classical damping: eigenvalue, natural and damped frequency, damping ratio, complex shape, rigid-body classification | [`complex_modes`], [`ComplexMode`] |
//! | modal superposition: FRF entry/column/matrix from N modes with residual flexibility, harmonic and step time responses from modal closed forms, the truncation error | [`ModalModel`], [`ModalResponse`], [`Residual`] |
//! | Rayleigh damping fitted to two ratios, modal damping, modal damping ratios, the classical-damping test | [`Rayleigh`], [`Modes::damping_matrix`], [`MdofSystem::with_modal_damping`](crate::MdofSystem::with_modal_damping), [`is_classically_damped`] |
//!
//! # Examples
//!
//! ```
//! use vibration::modal::Modes;
//! use vibration::{ChainLink, MdofSystem};
//!
//! let link = ChainLink { mass: 1.0_f64, stiffness: 1.0, damping: 0.0 };
//! let modes = Modes::new(&MdofSystem::chain(&[link; 4])?)?;
//! // Φᵀ K Φ = diag(ω²) and Φᵀ M Φ = I.
//! let phi = modes.shapes();
//! let k = MdofSystem::chain(&[link; 4])?.stiffness().to_dense()?;
//! let d = phi.transpose() * k * phi;
//! assert!((d[(1, 1)] - modes.eigenvalues()[1]).abs() < 1e-14);
//! assert!(d[(0, 1)].abs() < 1e-14);
//! # Ok::<(), vibration::VibrationError>(())
//! ```

mod complex;
mod damping;
mod modes;
mod superposition;

pub use complex::{ComplexMode, complex_modes};
pub use damping::{Rayleigh, is_classically_damped};
pub use modes::Modes;
pub use superposition::{ModalModel, ModalResponse, Residual};
