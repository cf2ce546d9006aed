//! One-degree-of-freedom closed forms (free, harmonic, step and impulse responses, their
//! derived quantities and step metrics) against independent references.

mod extreme;
mod harmonic_beats;
mod properties;
mod reference;
mod scaling;
mod step_info;
