//! The structure builders (chains, shear buildings, beams, tuned mass dampers) and
//! earthquake response spectra.

#[path = "../common/mod.rs"]
mod common;

mod builders;
mod spectrum;
