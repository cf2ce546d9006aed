//! The [`SecondOrderSystem`] trait and the models that implement it.
//!
//! Every model in the crate is a linear second-order system
//!
//! ```text
//! M x'' + C x' + K x = f(t)
//! ```
//!
//! with a mass matrix `M` (symmetric positive definite), a damping matrix `C` and a
//! stiffness matrix `K` (symmetric positive semidefinite), generalized coordinates `x` and
//! a generalized force `f(t)`. One-degree-of-freedom models additionally implement
//! [`ScalarSystem`], which gives plain-number access to `m`, `c`, `k` and every derived
//! quantity (natural frequency, damping ratio, Q, …).
//!
//! | model | coordinate | `m` | `c` | `k` | force |
//! |---|---|---|---|---|---|
//! | [`MassSpringDamper`] | displacement (m) | mass (kg) | damping (N·s/m) | stiffness (N/m) | force (N) |
//! | [`SeriesRlc`] | charge (C) | inductance L (H) | resistance R (Ω) | 1/C (1/F) | voltage (V) |
//! | [`ParallelRlc`] | flux linkage (Wb) | capacitance C (F) | conductance 1/R (S) | 1/L (1/H) | current (A) |
//! | [`BaseExcited`] | absolute displacement (m) | mass (kg) | damping (N·s/m) | stiffness (N/m) | `c y' + k y` (N) |
//! | [`QuarterCar`] | body and wheel displacement (m) | 2×2 | 2×2 | 2×2 | road input |
//! | [`MdofSystem`] | any | n×n | n×n | n×n | any |

mod base_excited;
mod coordinates;
mod mass_spring;
mod mdof;
mod quarter_car;
mod rlc;
mod scalar;
mod scalar_macro;
mod second_order;

pub use base_excited::BaseExcited;
pub use coordinates::Coordinates;
pub use mass_spring::MassSpringDamper;
pub use mdof::{ChainLink, MdofSystem};
pub use quarter_car::{QuarterCar, QuarterCarParameters};
pub use rlc::{ParallelRlc, ParallelRlcState, SeriesRlc, SeriesRlcState};
pub use scalar::{DampingRegime, ScalarSystem};
pub use second_order::{DampingStructure, SecondOrderSystem};
pub(crate) use second_order::{UndampedModes, is_rigid_body, undamped_modes};
