//! Many-degree-of-freedom systems and their modal analysis: natural frequencies, mode
//! shapes, participation, complex modes and Rayleigh damping.

mod eigen;
mod graded;
mod mdof;
mod modes;
