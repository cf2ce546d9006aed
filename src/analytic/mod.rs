//! Closed-form responses of a one-degree-of-freedom system `m x'' + c x' + k x = F(t)`:
//! the oracle that every numerical method of the crate is checked against.
//!
//! | response | type | from |
//! |---|---|---|
//! | free, every regime | [`FreeResponse`] | [`ClosedForm::free_response`] |
//! | harmonic `F₀ cos(ωt + φ)`, total / transient / steady state | [`HarmonicResponse`] | [`ClosedForm::harmonic_response`] |
//! | step `F₀` from `t₀`, from rest | [`StepResponse`] | [`ClosedForm::step_response`] |
//! | impulse `I δ(t − t₀)`, from rest | [`ImpulseResponse`] | [`ClosedForm::impulse_response`] |
//!
//! [`ClosedForm`] is implemented for every [`ScalarSystem`]: it makes each constructor a
//! method of the model (`s.harmonic_response(..)`); the prelude brings it into scope.
//!
//! | derived from a response | type | from |
//! |---|---|---|
//! | step metrics: rise, peak, overshoot, settling, steady state | [`StepInfo`] ([`StepInfoSettings`]) | [`StepResponse::info`], [`StepInfo::from_samples`] |
//! | envelope `A e^{−σt}` of a decaying oscillation | [`Envelope`] | [`FreeResponse::envelope`], [`StepResponse::transient_envelope`] |
//!
//! Each is built once (validating its input and precomputing the roots) and evaluated
//! with `at(t)`, which returns a [`Motion`] (displacement, velocity and acceleration, the
//! acceleration from the analytic second derivative) without allocating.
//!
//! # Time
//!
//! One rule for every response: it starts at **t = 0** from its initial state (rest, for
//! the step and impulse responses), so `at(t)` and `transient(t)` take `t ≥ 0` and return
//! [`Negative`](crate::VibrationError::Negative) for `t < 0`. A step or an impulse may act
//! later (`t₀ ≥ 0`); until then the system is at rest. Only the periodic steady state
//! ([`HarmonicResponse::steady_state`]), which does not depend on the initial state,
//! accepts any finite `t`.
//!
//! # Accuracy
//!
//! The formulas are chosen to keep full f64 accuracy where the textbook ones lose it:
//!
//! * **through critical damping** (ζ = 1 ± 1e-9 and exactly 1): no branch on `ζ == 1`, no
//!   snapping; the free response uses `cosh`/`sinh(x)/x` factors with a series at 0;
//! * **through resonance** (ω → ω₀, also undamped): the forced response is a divided
//!   difference of `e^{zt}`, so the secular `F₀ t sin(ω₀t)/(2mω₀)` is its ordinary value at
//!   ω = ω₀;
//! * **heavy overdamping** (ζ = 50, long t): no `e^{+…}` that overflows before it cancels,
//!   and the slow root is computed as `−ω₀²/(σ + γ)`;
//! * **small t**: the forced part is a Taylor series in `t`, scaled by `F₀/m` before the
//!   factor `t²` can underflow, so `x ≈ F₀t²/2m` keeps its relative accuracy down to
//!   where the value itself underflows;
//! * **any units**: the roots are computed for the system normalised by exact powers of
//!   two (mass by its binary exponent, time by a power of two near `1/ω₀`), so `k/m`,
//!   `c²` or `ω₀²` never over- or underflow on the way while the answer is
//!   representable, and a change of units by powers of two (mass, force, time,
//!   amplitude) changes the results by exactly the corresponding power of two
//!   (`tests/scaling.rs`). [`Overflow`](crate::VibrationError::Overflow) means that the
//!   displacement, velocity or acceleration itself is beyond the range of `T` (or, for
//!   damping ratios beyond about `1e300`, a rate of the normalised system is); a value
//!   below the range is returned as the 0 (or subnormal) it rounds to.
//!
//! They agree with independent 50-digit reference data within each row's strict
//! tolerance (see `tests/reference.rs`).
//!
//! # Examples
//!
//! Pushing a swing exactly at its natural frequency: the amplitude grows linearly.
//!
//! ```
//! use vibration::{analytic::ClosedForm, forcing::Harmonic, MassSpringDamper};
//!
//! let swing = MassSpringDamper::new(1.0_f64, 0.0, 4.0)?; // ω₀ = 2 rad/s, undamped
//! let push = Harmonic::cosine(1.0, 2.0)?;
//! let r = swing.harmonic_response(push, 0.0, 0.0)?;
//! let t = 100.0_f64;
//! let secular = t * (2.0 * t).sin() / (2.0 * 2.0); // F₀ t sin(ω₀t)/(2mω₀)
//! assert!((r.at(t)?.x - secular).abs() < 1e-12 * t);
//! assert!(r.steady_amplitude().is_err()); // no periodic steady state exists
//! # Ok::<(), vibration::VibrationError>(())
//! ```

mod closed_form;
mod envelope;
mod free;
mod harmonic;
mod kernel;
mod step;
mod step_info;

pub use crate::Motion;
pub use closed_form::ClosedForm;
pub use envelope::Envelope;
pub use free::FreeResponse;
pub use harmonic::HarmonicResponse;
pub use step::{ImpulseResponse, StepResponse};
pub use step_info::{StepInfo, StepInfoSettings};

pub(crate) use kernel::{Roots, check_time};

#[cfg(doc)]
use crate::ScalarSystem;
