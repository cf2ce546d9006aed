//! # vibration
//!
//! Linear vibration in pure Rust: forced oscillations `m x'' + c x' + k x = F(t)` and
//! their many-degree-of-freedom form `M x'' + C x' + K x = f(t)`, for mechanical
//! oscillators, RLC circuits, vehicle suspensions and structures, with closed-form
//! responses that stay accurate to the last digits through critical damping, through
//! resonance and over many periods.
//!
//! ```
//! use vibration::{forcing::Harmonic, MassSpringDamper, ScalarSystem};
//!
//! // A 2 kg mass on a 50 N/m spring with a light damper (ζ = 0.04).
//! let s = MassSpringDamper::new(2.0_f64, 0.8, 50.0)?;
//! assert_eq!(s.natural_frequency().value(), 5.0); // rad/s
//!
//! // Driven at resonance from rest: the response builds up to F₀/(c ω₀) = 2.5 m.
//! let r = s.harmonic_response(Harmonic::cosine(10.0, 5.0)?, 0.0, 0.0)?;
//! assert!((r.steady_amplitude()? - 2.5).abs() < 1e-15);
//! let late = r.at(200.0)?; // after ~40 time constants the transient is gone
//! assert!((late.x - r.steady_state(200.0)?.x).abs() < 1e-12);
//! # Ok::<(), vibration::VibrationError>(())
//! ```
//!
//! ## The pieces
//!
//! - [`SecondOrderSystem`]: the one description of a model (`M`, `C`, `K`, an
//!   allocation-free acceleration, energy, state-space matrix, natural frequencies) that
//!   every analysis takes. [`ScalarSystem`] adds plain-number access for one degree of
//!   freedom: natural frequency (rad/s and Hz), damping ratio, damped frequency, regime,
//!   Q, logarithmic decrement, critical damping.
//! - Models ([`system`]): [`MassSpringDamper`], [`SeriesRlc`], [`ParallelRlc`],
//!   [`BaseExcited`], the 2-DOF [`QuarterCar`] and the general [`MdofSystem`].
//! - Inputs ([`forcing`]): harmonic, step, rectangular pulse, rotating unbalance, sums,
//!   closures and sampled tables (accelerograms).
//! - Closed forms ([`analytic`]): free, harmonic (total, transient, steady state), step
//!   and impulse responses of any [`ScalarSystem`].
//! - Units ([`units`]): [`RadPerSec`](units::RadPerSec) and [`Hertz`](units::Hertz) never
//!   mix silently.
//! - Errors: every constructor validates and returns [`Result`]; see [`VibrationError`].
//!
//! ## Scalars
//!
//! Everything is generic over [`Real`], implemented for `f32` and `f64`.
//!
//! ```
//! use vibration::{MassSpringDamper, ScalarSystem};
//! let s = MassSpringDamper::<f32>::from_natural_frequency(1.0, 10.0, 0.1)?;
//! assert!((s.damping() - 2.0).abs() < 1e-6);
//! # Ok::<(), vibration::VibrationError>(())
//! ```

#![deny(missing_docs)]
#![forbid(unsafe_code)]
#![cfg_attr(docsrs, feature(doc_cfg))]

pub mod analytic;
mod error;
pub mod forcing;
mod motion;
mod numerics;
mod real;
pub mod system;
pub mod units;

pub use error::{Result, VibrationError};

/// The README's examples are doc tests too.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;
pub use motion::Motion;
pub use real::Real;
pub use system::{
    BaseExcited, ChainLink, DampingRegime, MassSpringDamper, MdofSystem, ParallelRlc, QuarterCar,
    QuarterCarParameters, ScalarSystem, SecondOrderSystem, SeriesRlc,
};
