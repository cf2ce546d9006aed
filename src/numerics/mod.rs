//! Shared numerical kernels, below every model and analysis: exact power-of-two scaling
//! and overflow-free products, ratios and roots, error-free discriminants, overflow-free
//! complex division, the dynamic stiffness, scaled dense linear algebra (one SPD
//! factorisation), the exact one-step map of one degree of freedom, a coarse log₂/exp₂ for
//! step-size controllers.
//!
//! The layers read one way (see the crate docs): `numerics` is below every model and
//! analysis, and nothing here knows about a model.

pub(crate) mod alloc;
pub(crate) mod coarse;
mod complex;
pub(crate) mod dense;
mod discriminant;
pub(crate) mod dqds;
pub(crate) mod dynamic;
pub(crate) mod jacobi;
pub(crate) mod linalg;
pub(crate) mod roots;
pub(crate) mod scale;
pub(crate) mod transition;

pub(crate) use complex::cdiv;
pub(crate) use discriminant::Discriminant;
