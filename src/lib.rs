//! # vibration
//!
//! Linear vibration in pure Rust: forced oscillations `m x'' + c x' + k x = F(t)` and
//! their many-degree-of-freedom form `M x'' + C x' + K x = f(t)`, for mechanical
//! oscillators, RLC circuits, vehicle suspensions and structures, with closed-form
//! responses that stay accurate to the last digits through critical damping, through
//! resonance and over many periods.
//!
//! ```
//! use vibration::prelude::*;
//!
//! // A 2 kg mass on a 50 N/m spring with a light damper (ζ = 0.04).
//! let s = MassSpringDamper::new(2.0, 0.8, 50.0)?;
//! assert_eq!(s.natural_frequency().value(), 5.0); // rad/s
//!
//! // Driven at resonance from rest: the response builds up to F₀/(c ω₀) = 2.5 m.
//! let r = s.harmonic_response(Harmonic::cosine(10.0, s.natural_frequency())?, 0.0, 0.0)?;
//! assert!((r.steady_amplitude()? - 2.5).abs() < 1e-15);
//! let late = r.at(200.0)?; // after ~40 time constants the transient is gone
//! assert!((late.x - r.steady_state(200.0)?.x).abs() < 1e-12);
//! # Ok::<(), vibration::VibrationError>(())
//! ```
//!
//! ## The pieces
//!
//! - [`SecondOrderSystem`]: the one description of a model (`M`, `C`, `K`, an
//!   allocation-free acceleration, energy, state-space matrix, natural frequencies).
//!   [`ScalarSystem`] adds plain-number access for one degree of freedom: natural
//!   frequency (rad/s and Hz), damping ratio, damped frequency, regime, Q, logarithmic
//!   decrement, critical damping; [`impl_second_order_system!`] turns your own `m`, `c`, `k`
//!   into a full model.
//! - Matrices ([`matrix`]): [`SymmetricMatrix`](matrix::SymmetricMatrix), a model's
//!   `M`, `C` or `K` stored as its structure fits (diagonal, banded, sparse, dense), so
//!   that every multi-DOF analysis costs O(nnz): a chain of 3000 masses steps in O(n).
//! - Models ([`system`]): [`MassSpringDamper`], [`SeriesRlc`] and [`ParallelRlc`] (with
//!   their circuit quantities), [`BaseExcited`], the 2-DOF [`QuarterCar`] and the general
//!   [`MdofSystem`] (or a chain of [`ChainLink`]s).
//! - Inputs ([`forcing`]): harmonic, step, rectangular pulse, rotating unbalance,
//!   Fourier series, sums, closures and sampled tables (accelerograms); loads for n degrees of freedom (a
//!   force at one coordinate, influence vectors and ground acceleration, road profiles
//!   under a quarter car), each declaring its discontinuities.
//! - Closed forms ([`analytic`]): free, harmonic (total, transient, steady state), step
//!   and impulse responses of any [`ScalarSystem`] (methods of it through [`ClosedForm`]),
//!   step-response metrics and envelopes.
//! - Frequency response ([`frequency`]): receptance and its relatives, the FRF matrix of
//!   any system, Bode and Nyquist data, resonance metrics, transmissibility, circuit
//!   transfer functions, the steady state under periodic forcing.
//! - Modal analysis ([`modal`]): modes, participation, effective masses, damping
//!   models, complex modes, modal superposition.
//! - Structures ([`structures`]): fixed–fixed chains, shear buildings with their
//!   ground-motion influence vector, tuned mass dampers with Den Hartog's tuning,
//!   Euler–Bernoulli beams by finite elements; earthquake response spectra (exact
//!   Nigam–Jennings stepping of the sampled record) and SRSS/CQC modal combination.
//! - Units ([`units`]): [`RadPerSec`](units::RadPerSec), [`Hertz`](units::Hertz) and
//!   [`Rpm`](units::Rpm) never mix silently; every function that takes a frequency
//!   accepts any of them (a plain number is rad/s).
//! - Time integration ([`integrate`]): any system under any [`Load`](forcing::Load) on
//!   explicit Euler, semi-implicit Euler, velocity Verlet, RK4, Newmark-β, HHT-α,
//!   generalized-α, exact state-transition stepping and the adaptive Dormand–Prince
//!   pairs 5(4) and 8(5,3) with dense output and events, statically dispatched or
//!   chosen at run time ([`Method`](integrate::Method)), with a
//!   [`Trajectory`](integrate::Trajectory) of displacements, velocities, accelerations
//!   and energies; a step past a method's stability limit is refused before the run,
//!   and the module docs say which method suits which problem.
//! - Errors: every constructor validates and returns [`Result`]; see [`VibrationError`].
//!
//! ## Layers
//!
//! The modules build on each other in one order, and each names only those below it:
//!
//! ```text
//! real, error, units, Motion → numerics → matrix → system → forcing
//!     → { analytic, frequency, integrate } → modal → structures
//! ```
//!
//! `numerics` holds the kernels, one of each (scaling, discriminant, the dynamic stiffness
//! `k − mω² + icω`, 1-D searches, the scaled SPD factorisation, the exact one-step map of
//! one degree of freedom) and knows no model; `matrix` stores and factors symmetric
//! matrices in their structure; `system` knows the models and no input;
//! `forcing` the inputs. The three analyses of one model (closed forms, frequency
//! response, time integration) stand side by side and do not name each other; modal
//! analysis uses them, and structures use everything. A method that answers an
//! analysis' question about a model lives with the analysis (`SeriesRlc::impedance` in
//! `frequency`, the response constructors of [`ClosedForm`] in `analytic`). Inside
//! `integrate` the files name each other without a cycle (the methods below the drivers,
//! the drivers below the method list). Unit tests read the sources and check both.
//!
//! ## Scalars: `f64` by `prelude`, or generic
//!
//! Everything is generic over [`Real`], implemented for `f32` and `f64`. The
//! [`prelude`] fixes the scalar to `f64`, so float literals need no annotation; the
//! generic types take either:
//!
//! ```
//! use vibration::{MassSpringDamper, ScalarSystem};
//! let s = MassSpringDamper::<f32>::from_natural_frequency(1.0, 10.0, 0.1)?;
//! assert!((s.damping() - 2.0).abs() < 1e-6);
//! # Ok::<(), vibration::VibrationError>(())
//! ```
//!
//! ## nalgebra and num-complex
//!
//! Matrices ([`MdofSystem`]) are [`nalgebra`] types and complex values
//! ([`SeriesRlc::impedance`]) are [`num_complex`] types. Both crates are re-exported, so
//! you need no dependency of your own:
//!
//! ```
//! use vibration::nalgebra::{dmatrix, DMatrix};
//! use vibration::{MdofSystem, SecondOrderSystem};
//!
//! let m = DMatrix::<f64>::identity(2, 2);
//! let k = dmatrix![2.0, -1.0; -1.0, 2.0];
//! let sys = MdofSystem::new(m, DMatrix::zeros(2, 2), k)?;
//! assert!((sys.natural_frequencies()?[1].value() - 3f64.sqrt()).abs() < 1e-14);
//! # Ok::<(), vibration::VibrationError>(())
//! ```
//!
//! If your crate depends on nalgebra itself, it must be the same version as this crate's
//! (0.35); with another (say 0.34), `MdofSystem::new(m, c, k)` fails to compile with
//! "expected `Matrix<…>`, found a different `Matrix<…>`" / "multiple different versions
//! of crate `nalgebra`". Fix it by using `vibration::nalgebra`, or by matching the
//! version in your `Cargo.toml`.

#![deny(missing_docs)]
#![forbid(unsafe_code)]
#![cfg_attr(docsrs, feature(doc_cfg))]

pub mod analytic;
mod error;
pub mod forcing;
pub mod frequency;
pub mod integrate;
#[cfg(test)]
mod layers;
pub mod matrix;
pub mod modal;
mod motion;
mod numerics;
pub mod prelude;
mod real;
pub mod structures;
pub mod system;
pub mod units;

pub use analytic::ClosedForm;
pub use error::{Result, VibrationError};

/// The linear-algebra crate of the public API (`MdofSystem` takes and returns its
/// matrices), re-exported so that your matrices are the same type as the crate's: use
/// `vibration::nalgebra` instead of a direct dependency, or depend on the same version.
pub use nalgebra;
/// The complex-number crate of the public API (impedances, frequency responses),
/// re-exported for the same reason as [`nalgebra`].
pub use num_complex;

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
