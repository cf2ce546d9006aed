//! The scaled SPD factor of the implicit methods, `numerics::linalg::SpdFactor`.

pub(crate) use crate::numerics::linalg::SpdFactor;
