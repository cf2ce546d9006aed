//! The structure builders (chains, shear buildings, beams, tuned mass dampers) and
//! earthquake response spectra.

mod builders;
mod frame;
mod spectrum;
