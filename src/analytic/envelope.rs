//! The exponential envelope of a decaying oscillation.

use super::{FreeResponse, Roots, StepResponse, check_time};
use crate::Real;
#[cfg(doc)]
use crate::VibrationError;
use crate::error::{Result, representable};
use crate::units::RadPerSec;

/// The envelope `E(t) = A e^{−σ(t − t₀)}` of an underdamped transient
/// `u(t) = A e^{−σ(t − t₀)} cos(ω_d (t − t₀) − θ)`, for `t ≥ t₀`.
///
/// * For a [free response](FreeResponse) `u = x`, `t₀ = 0` and
///   `A = √(x₀² + ((v₀ + σx₀)/ω_d)²)`, `θ = atan2((v₀ + σx₀)/ω_d, x₀)`.
/// * For a [step response](StepResponse) `u = x − x_ss` (the transient about the final
///   value `x_ss = F₀/k`), `t₀` is the step's start, `A = |x_ss|/√(1 − ζ²)` and
///   `θ = atan2(−ζ x_ss/√(1 − ζ²), −x_ss)`. Before `t₀` the envelope is the constant `A`
///   (the transient there is `−x_ss`, and `|x_ss| ≤ A`).
///
/// **What it is:** `|u(t)| ≤ E(t)` for every `t`, with equality exactly at the
/// [touching times](Envelope::touching_time) `t₀ + (θ + nπ)/ω_d`, where the cosine is ±1.
/// These are **not** the peaks of `u`: the peaks are where `u' = 0`, earlier by
/// `arctan(σ/ω_d)/ω_d`, and a peak lies below the envelope at the same instant by the
/// factor `√(1 − ζ²)` (they coincide only when undamped). Its decay rate `σ = ζω₀` is that
/// of successive peaks too (the logarithmic decrement per period is `2πσ/ω_d`).
///
/// It exists only for `0 ≤ ζ < 1`: a critically or overdamped response does not oscillate
/// (it crosses zero at most once) and has no such form, so the constructors return `None`.
/// Near ζ → 1⁻ it stays a true bound but becomes a loose one (`A` grows like
/// `1/√(1 − ζ²)`). Units: `A` in those of `x` (m), `σ` in 1/s, `θ` in rad, times in s.
///
/// # Examples
///
/// ```
/// use vibration::{MassSpringDamper, ClosedForm, ScalarSystem};
/// let s = MassSpringDamper::from_damping_ratio(1.0_f64, 1.0, 0.1)?;
/// let r = s.free_response(1.0, 0.0)?;
/// let env = r.envelope()?.expect("underdamped");
/// assert!((env.amplitude() - 1.0 / 0.99_f64.sqrt()).abs() < 1e-15);
/// for i in 0..1000 {
///     let t = 0.01 * i as f64;
///     assert!(r.at(t)?.x.abs() <= env.at(t)? * (1.0 + 1e-15));
/// }
/// let t1 = env.touching_time(1)?;
/// assert!((r.at(t1)?.x.abs() - env.at(t1)?).abs() < 1e-15);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Envelope<T> {
    amplitude: T,
    decay_rate: T,
    damped_frequency: T,
    phase: T,
    start: T,
}

impl<T: Real> Envelope<T> {
    /// The envelope of the free motion from `(x0, v0)` at `start`, or `None` unless
    /// underdamped.
    fn new(roots: &Roots<T>, x0: T, v0: T, start: T) -> Result<Option<Self>> {
        if !roots.oscillates() {
            return Ok(None);
        }
        // `v0` and the rates are in the normalised units of `Roots`; their ratio `b` is
        // dimensionless, and the rates are turned into 1/s for the envelope.
        let wd = roots.gamma;
        let b = (v0 + roots.sigma * x0) / wd;
        let b = representable("envelope amplitude", b)?;
        let amplitude = representable("envelope amplitude", x0.hypot(b))?;
        Ok(Some(Self {
            amplitude,
            decay_rate: representable("decay rate", roots.physical_rate(roots.sigma))?,
            damped_frequency: representable("damped natural frequency", roots.physical_rate(wd))?,
            phase: b.atan2(x0),
            start,
        }))
    }

    /// `E(t) = A e^{−σ(t − t₀)}` at `t ≥ 0` (s); `A` for `t ≤ t₀`.
    ///
    /// # Errors
    ///
    /// [`NonFinite`](VibrationError::NonFinite) or [`Negative`](VibrationError::Negative)
    /// for a bad `t`.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{MassSpringDamper, ClosedForm, ScalarSystem};
    /// let s = MassSpringDamper::new(1.0_f64, 0.2, 1.0)?; // σ = 0.1 1/s
    /// let env = s.free_response(2.0, 0.0)?.envelope()?.unwrap();
    /// let e = env.at(10.0)?;
    /// assert!((e - env.amplitude() * (-1.0_f64).exp()).abs() < 1e-15);
    /// assert!(env.at(-1.0).is_err());
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn at(&self, t: T) -> Result<T> {
        let tau = check_time(t)? - self.start;
        if tau <= T::zero() {
            return Ok(self.amplitude);
        }
        Ok(self.amplitude * (-self.decay_rate * tau).exp())
    }

    /// The `n`-th time (n = 0, 1, …) at or after `t₀` at which the transient touches the
    /// envelope, `|u(t)| = E(t)`: `t₀ + (θ + kπ)/ω_d` for the `n`-th integer `k` with
    /// `θ + kπ ≥ 0`.
    ///
    /// # Errors
    ///
    /// [`Overflow`](VibrationError::Overflow) if the time is not representable.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{MassSpringDamper, ClosedForm, ScalarSystem};
    /// // Undamped from x₀ = 0, v₀ = 1: x = sin t, touching |x| = 1 at π/2, 3π/2, …
    /// let env = MassSpringDamper::new(1.0_f64, 0.0, 1.0)?.free_response(0.0, 1.0)?.envelope()?.unwrap();
    /// assert!((env.touching_time(0)? - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
    /// assert!((env.touching_time(1)? - 1.5 * std::f64::consts::PI).abs() < 1e-15);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn touching_time(&self, n: usize) -> Result<T> {
        let k = T::lit(n as f64)
            + if self.phase < T::zero() {
                T::one()
            } else {
                T::zero()
            };
        let t = self.start + (self.phase + k * T::pi()) / self.damped_frequency;
        representable("touching time", t)
    }

    /// The amplitude `A` at `t₀`, in the units of the response.
    pub fn amplitude(&self) -> T {
        self.amplitude
    }

    /// The decay rate `σ = c/2m = ζω₀`, in 1/s.
    pub fn decay_rate(&self) -> T {
        self.decay_rate
    }

    /// The damped natural frequency `ω_d` of the oscillation under the envelope.
    pub fn damped_frequency(&self) -> RadPerSec<T> {
        RadPerSec(self.damped_frequency)
    }

    /// The phase `θ` (rad, in `(−π, π]`) in `u = A e^{−σ(t − t₀)} cos(ω_d(t − t₀) − θ)`.
    pub fn phase(&self) -> T {
        self.phase
    }

    /// The time origin `t₀` (s): 0 for a free response, the step's start for a step.
    pub fn start(&self) -> T {
        self.start
    }
}

impl<T: Real> FreeResponse<T> {
    /// The envelope `A e^{−σt}` of this free response if it oscillates (`0 ≤ ζ < 1`),
    /// `None` if it is critically or overdamped. See [`Envelope`] for what it is exactly.
    ///
    /// # Errors
    ///
    /// [`Overflow`](VibrationError::Overflow) if the amplitude is not representable.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{MassSpringDamper, ClosedForm, ScalarSystem};
    /// let s = MassSpringDamper::new(1.0_f64, 0.0, 4.0)?;
    /// let env = s.free_response(3.0, 8.0)?.envelope()?.unwrap();
    /// assert_eq!(env.amplitude(), 5.0); // √(3² + (8/2)²)
    /// assert!(MassSpringDamper::new(1.0_f64, 5.0, 4.0)?.free_response(1.0, 0.0)?.envelope()?.is_none());
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn envelope(&self) -> Result<Option<Envelope<T>>> {
        Envelope::new(&self.roots, self.x0, self.v0, T::zero())
    }
}

impl<T: Real> StepResponse<T> {
    /// The envelope `A e^{−σ(t − t₀)}` of the transient `x − x_ss` about the final value,
    /// `A = |x_ss|/√(1 − ζ²)`, if the response oscillates (`0 ≤ ζ < 1`), else `None`. See
    /// [`Envelope`] for what it is exactly.
    ///
    /// # Errors
    ///
    /// [`Overflow`](VibrationError::Overflow) if `x_ss` or the amplitude is not
    /// representable.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{forcing::Step, MassSpringDamper, ClosedForm, ScalarSystem};
    /// let s = MassSpringDamper::from_damping_ratio(1.0_f64, 1.0, 0.6)?;
    /// let r = s.step_response(Step::new(1.0, 2.0)?)?;
    /// let env = r.transient_envelope()?.unwrap();
    /// assert!((env.amplitude() - 1.25).abs() < 1e-15); // 1/√(1 − 0.36)
    /// assert_eq!(env.start(), 2.0);
    /// let t = 3.7;
    /// assert!((r.at(t)?.x - 1.0).abs() <= env.at(t)?);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn transient_envelope(&self) -> Result<Option<Envelope<T>>> {
        if !self.roots.oscillates() {
            return Ok(None);
        }
        // Underdamped implies k > 0, so x_ss exists (or overflows).
        let x_ss = self.static_deflection()?;
        Envelope::new(&self.roots, -x_ss, T::zero(), self.step.start())
    }
}
