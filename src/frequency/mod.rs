//! Frequency response through complex impedance, for any model of the crate.
//!
//! A harmonic input `F̂ e^{iωt}` drives a linear system into the steady state
//! `X̂ e^{iωt}`; the complex ratio of the two is the frequency response. One kernel,
//! `k − mω² + icω` (a matrix `K − ω²M + iωC` for n degrees of freedom), serves every
//! quantity here, from the same model that the closed forms of
//! [`analytic`](crate::analytic) evaluate in time.
//!
//! | what | where |
//! |---|---|
//! | receptance, mobility, accelerance, dynamic stiffness, impedance of one DOF | [`FrequencyResponse`] |
//! | magnitude (linear, dB), phase (rad, degrees) of any complex value | [`Polar`] |
//! | linear and logarithmic grids in rad/s or Hz | [`FrequencyGrid`] |
//! | the FRF matrix `(K − ω²M + iωC)⁻¹` of n degrees of freedom: entry, column, load vector, matrix | [`Frf`] |
//! | every peak of an FRF entry in a range, with its half-power band | [`Frf::peaks`], [`Peak`] |
//! | resonance frequencies (displacement, velocity, acceleration), peak, half-power points and bandwidth (exact and `2ζω₀`), phase at resonance | [`FrequencyResponse::displacement_resonance`], [`HalfPower`], … |
//! | transmissibility (base motion and force to the foundation), rotating unbalance, the quarter car's road response | [`FrequencyResponse::transmissibility`], [`FrequencyResponse::unbalance_ratio`], [`QuarterCar::road_response`](crate::QuarterCar::road_response) ([`RoadResponse`]) |
//! | circuits: current per volt, capacitor/inductor/resistor transfer functions, branch currents | [`SeriesRlc::capacitor_transfer`](crate::SeriesRlc::capacitor_transfer), … |
//! | the steady state `A cos ωt + B sin ωt` by undetermined coefficients | [`SteadyState`] |
//! | the steady state under a periodic input (a [`FourierSeries`](crate::forcing::FourierSeries): coefficients, samples, square, sawtooth, rectified sine) | [`PeriodicResponse`] |
//! | Bode and Nyquist data, phase unwrapping, sweeps into a buffer | [`Bode`], [`Nyquist`], [`unwrap_phase`], [`FrequencyResponse::magnitude_phase_into`] |
//!
//! Frequencies go in as a plain number in **rad/s**, a [`RadPerSec`](crate::units::RadPerSec)
//! or a [`Hertz`](crate::units::Hertz) (converted by `ω = 2π f`); they come out in rad/s.
//! The phase convention is that of the reference data and of the closed forms: a
//! quantity with complex amplitude `Z` is `Re(Z e^{iωt}) = |Z| cos(ωt + arg Z)`.
//!
//! # Examples
//!
//! ```
//! use vibration::frequency::{FrequencyResponse, Polar};
//! use vibration::units::Hertz;
//! use vibration::MassSpringDamper;
//!
//! // 1 kg on 39.48 N/m (f₀ = 1 Hz), 2 % damping: |H| at f₀ is Q/k = 25/k.
//! let s = MassSpringDamper::from_natural_frequency(1.0_f64, Hertz(1.0), 0.02)?;
//! let h = FrequencyResponse::new(&s)?.receptance(Hertz(1.0))?;
//! let k = 4.0 * std::f64::consts::PI.powi(2);
//! assert!((h.magnitude() * k - 25.0).abs() < 1e-12);
//! assert!((h.phase_deg() + 90.0).abs() < 1e-12);
//! # Ok::<(), vibration::VibrationError>(())
//! ```

mod circuit;
mod grid;
mod mdof;
mod peaks;
mod periodic;
mod polar;
mod resonance;
mod sdof;
mod steady;
mod sweep;
mod transmissibility;

pub use grid::FrequencyGrid;
pub use mdof::Frf;
pub use peaks::Peak;
pub use periodic::PeriodicResponse;
pub use polar::Polar;
pub use resonance::HalfPower;
pub use sdof::FrequencyResponse;
pub use steady::SteadyState;
pub use sweep::{Bode, Nyquist, unwrap_phase};
pub use transmissibility::RoadResponse;

pub(crate) use sdof::check_omega;
