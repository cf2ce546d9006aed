//! Shared numerical kernels, below every model and analysis: error-free discriminants,
//! overflow-free complex division, scaled dense linear algebra.
//!
//! The layers read one way: `numerics` → `system` → `analytic` (and the analyses built on
//! them). Nothing here knows about a model.

mod complex;
mod discriminant;
pub(crate) mod linalg;

pub(crate) use complex::cdiv;
pub(crate) use discriminant::Discriminant;
