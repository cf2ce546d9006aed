//! Everything for the common case in one import: the traits, and every model, input and
//! response with the scalar fixed to `f64`.
//!
//! ```
//! use vibration::prelude::*;
//!
//! let s = MassSpringDamper::new(20.0, 1.6, 78.48)?; // kg, N·s/m, N/m: f64, no annotation
//! let (zeta, w) = (s.damping_ratio(), s.natural_frequency().value());
//! let t = 3.0;
//! let envelope = (-zeta * w * t).exp(); // plain f64 arithmetic on the results
//! assert!(envelope > 0.0 && envelope < 1.0);
//! # Ok::<(), VibrationError>(())
//! ```
//!
//! Why it exists: the types of the crate are generic over [`Real`] (`f32` or `f64`). With
//! the generic `vibration::MassSpringDamper`, `MassSpringDamper::new(20.0, 1.6, 78.48)`
//! leaves the float type open until something fixes it, and a method call on an
//! intermediate result such as `(zeta * w * t).exp()` then fails to compile with
//! "can't call method `exp` on ambiguous numeric type `{float}`". The aliases here fix the
//! type to `f64`, so literals and results are plain `f64` from the first line. For `f32`,
//! use the generic types (`vibration::MassSpringDamper::<f32>::new(…)`).
//!
//! One thing Rust does not allow: an integer literal where a float is expected
//! (`MassSpringDamper::new(20, 2, 80)` is a type error). Write `20.0`.

pub use crate::analytic::ClosedForm;
pub use crate::forcing::{Forcing, Load, RoadProfile};
pub use crate::system::DampingStructure;
pub use crate::units::{Hertz, RadPerSec, Rpm};
pub use crate::{DampingRegime, Real, Result, ScalarSystem, SecondOrderSystem, VibrationError};

/// [`crate::MassSpringDamper`] in `f64`.
pub type MassSpringDamper = crate::MassSpringDamper<f64>;
/// [`crate::SeriesRlc`] in `f64`.
pub type SeriesRlc = crate::SeriesRlc<f64>;
/// [`crate::ParallelRlc`] in `f64`.
pub type ParallelRlc = crate::ParallelRlc<f64>;
/// [`crate::BaseExcited`] in `f64`.
pub type BaseExcited = crate::BaseExcited<f64>;
/// [`crate::QuarterCar`] in `f64`.
pub type QuarterCar = crate::QuarterCar<f64>;
/// [`crate::QuarterCarParameters`] in `f64`.
pub type QuarterCarParameters = crate::QuarterCarParameters<f64>;
/// [`crate::MdofSystem`] in `f64`.
pub type MdofSystem = crate::MdofSystem<f64>;
/// [`crate::ChainLink`] in `f64`.
pub type ChainLink = crate::ChainLink<f64>;
/// [`crate::Motion`] in `f64`.
pub type Motion = crate::Motion<f64>;
/// [`crate::forcing::Harmonic`] in `f64`.
pub type Harmonic = crate::forcing::Harmonic<f64>;
/// [`crate::forcing::Step`] in `f64`.
pub type Step = crate::forcing::Step<f64>;
/// [`crate::forcing::RectangularPulse`] in `f64`.
pub type RectangularPulse = crate::forcing::RectangularPulse<f64>;
/// [`crate::forcing::HalfSinePulse`] in `f64`.
pub type HalfSinePulse = crate::forcing::HalfSinePulse<f64>;
/// [`crate::forcing::RotatingUnbalance`] in `f64`.
pub type RotatingUnbalance = crate::forcing::RotatingUnbalance<f64>;
/// [`crate::forcing::Sampled`] in `f64`.
pub type Sampled = crate::forcing::Sampled<f64>;
/// [`crate::analytic::FreeResponse`] in `f64`.
pub type FreeResponse = crate::analytic::FreeResponse<f64>;
/// [`crate::analytic::HarmonicResponse`] in `f64`.
pub type HarmonicResponse = crate::analytic::HarmonicResponse<f64>;
/// [`crate::analytic::StepResponse`] in `f64`.
pub type StepResponse = crate::analytic::StepResponse<f64>;
/// [`crate::analytic::ImpulseResponse`] in `f64`.
pub type ImpulseResponse = crate::analytic::ImpulseResponse<f64>;
/// [`crate::structures::ShearBuilding`] in `f64`.
pub type ShearBuilding = crate::structures::ShearBuilding<f64>;
/// [`crate::structures::Storey`] in `f64`.
pub type Storey = crate::structures::Storey<f64>;
/// [`crate::structures::BuildingDamping`] in `f64`.
pub type BuildingDamping = crate::structures::BuildingDamping<f64>;
/// [`crate::structures::Spring`] in `f64`.
pub type Spring = crate::structures::Spring<f64>;
/// [`crate::structures::TunedMassDamper`] in `f64`.
pub type TunedMassDamper = crate::structures::TunedMassDamper<f64>;
/// [`crate::structures::DenHartog`] in `f64`.
pub type DenHartog = crate::structures::DenHartog<f64>;
/// [`crate::structures::Beam`] in `f64`.
pub type Beam = crate::structures::Beam<f64>;
/// [`crate::structures::BeamProperties`] in `f64`.
pub type BeamProperties = crate::structures::BeamProperties<f64>;
pub use crate::structures::{BeamSupport, PeakSearch};
/// [`crate::structures::GroundMotion`] in `f64`.
pub type GroundMotion = crate::structures::GroundMotion<f64>;
/// [`crate::structures::NigamJennings`] in `f64`.
pub type NigamJennings = crate::structures::NigamJennings<f64>;
/// [`crate::structures::ResponseSpectrum`] in `f64`.
pub type ResponseSpectrum = crate::structures::ResponseSpectrum<f64>;
/// [`crate::structures::SpectralOrdinate`] in `f64`.
pub type SpectralOrdinate = crate::structures::SpectralOrdinate<f64>;
/// [`crate::structures::ResponseHistory`] in `f64`.
pub type ResponseHistory = crate::structures::ResponseHistory<f64>;
/// [`crate::forcing::FourierSeries`] in `f64`.
pub type FourierSeries = crate::forcing::FourierSeries<f64>;
/// [`crate::forcing::Chirp`] in `f64`.
pub type Chirp = crate::forcing::Chirp<f64>;
/// [`crate::forcing::RunUp`] in `f64`.
pub type RunUp = crate::forcing::RunUp<f64>;
/// [`crate::forcing::Bump`] in `f64`.
pub type Bump = crate::forcing::Bump<f64>;
/// [`crate::forcing::HarmonicRoad`] in `f64`.
pub type HarmonicRoad = crate::forcing::HarmonicRoad<f64>;
/// [`crate::forcing::SampledRoad`] in `f64`.
pub type SampledRoad = crate::forcing::SampledRoad<f64>;
/// [`crate::forcing::RoadInput`] in `f64`.
pub type RoadInput<R> = crate::forcing::RoadInput<f64, R>;
/// [`crate::forcing::Influence`] in `f64`.
pub type Influence<F> = crate::forcing::Influence<f64, F>;
pub use crate::forcing::{AtDof, BumpShape, Sum};
pub use crate::integrate::{
    Control, Direction, Dynamics, ExplicitEuler, Forced, Integrator, LinearDynamics, RungeKutta4,
    SemiImplicitEuler, Simulation, VelocityVerlet,
};
/// [`crate::integrate::Newmark`] in `f64`.
pub type Newmark = crate::integrate::Newmark<f64>;
/// [`crate::integrate::HhtAlpha`] in `f64`.
pub type HhtAlpha = crate::integrate::HhtAlpha<f64>;
/// [`crate::integrate::GeneralizedAlpha`] in `f64`.
pub type GeneralizedAlpha = crate::integrate::GeneralizedAlpha<f64>;
/// [`crate::integrate::StateTransition`] in `f64`.
pub type StateTransition = crate::integrate::StateTransition<f64>;
/// [`crate::integrate::DormandPrince54`] in `f64`.
pub type DormandPrince54 = crate::integrate::DormandPrince54<f64>;
/// [`crate::integrate::DormandPrince853`] in `f64`.
pub type DormandPrince853 = crate::integrate::DormandPrince853<f64>;
/// [`crate::integrate::Esdirk43`] in `f64`.
pub type Esdirk43 = crate::integrate::Esdirk43<f64>;
/// [`crate::integrate::Event`] in `f64`.
pub type Event<'a> = crate::integrate::Event<'a, f64>;
/// [`crate::integrate::Method`] in `f64`.
pub type Method = crate::integrate::Method<f64>;
/// [`crate::integrate::Trajectory`] in `f64`.
pub type Trajectory<C> = crate::integrate::Trajectory<f64, C>;
/// [`crate::integrate::State`] in `f64`.
pub type State<C> = crate::integrate::State<f64, C>;
