//! Inputs `F(t)`: harmonic, step, pulse, rotating unbalance, sums, closures and sampled
//! tables.
//!
//! A [`Forcing`] is a scalar function of time in the units of the system's force (N for a
//! mass-spring-damper, V for a series RLC, …), evaluated without allocating. The closed
//! forms in [`analytic`](crate::analytic) take the specific types they have formulas for
//! ([`Harmonic`], [`Step`]); any `Forcing` can be evaluated at any `t` and fed to
//! [`SecondOrderSystem::acceleration`](crate::SecondOrderSystem::acceleration) in your own
//! time-stepping loop.

use crate::Real;
use crate::error::{Result, VibrationError, finite, non_negative};
use crate::units::RadPerSec;
#[cfg(doc)]
use crate::units::{Hertz, Rpm};

/// A scalar input `F(t)`, with `t` in s.
///
/// Implemented by every type of this module and by references to them. Combine inputs
/// with [`Forcing::plus`].
///
/// # Examples
///
/// ```
/// use vibration::forcing::{Forcing, Harmonic, Step};
///
/// let f = Harmonic::cosine(2.0, 3.0)?.plus(Step::new(1.0, 0.5)?);
/// assert_eq!(f.force(0.0), 2.0);
/// assert_eq!(f.force(1.0), 2.0 * 3.0_f64.cos() + 1.0);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
pub trait Forcing<T: Real> {
    /// The input at time `t` (s).
    ///
    /// ```
    /// use vibration::forcing::{Forcing, Step};
    /// assert_eq!(Step::new(2.0, 1.0)?.force(1.5), 2.0);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn force(&self, t: T) -> T;

    /// The sum `self + other`.
    ///
    /// ```
    /// use vibration::forcing::{Forcing, Step};
    /// let f = Step::constant(1.0)?.plus(Step::constant(2.0)?);
    /// assert_eq!(f.force(10.0), 3.0);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn plus<G: Forcing<T>>(self, other: G) -> Sum<Self, G>
    where
        Self: Sized,
    {
        Sum(self, other)
    }
}

impl<T: Real, F: Forcing<T> + ?Sized> Forcing<T> for &F {
    #[inline]
    fn force(&self, t: T) -> T {
        (**self).force(t)
    }
}

/// Harmonic forcing `F(t) = F₀ cos(ω t + φ)`.
///
/// `amplitude` F₀ in force units, `omega` ω in **rad/s**, `phase` φ in rad. The sine form
/// `F₀ sin ωt` is φ = −π/2 ([`Harmonic::sine`]).
///
/// # Examples
///
/// ```
/// use vibration::forcing::{Forcing, Harmonic};
/// let f = Harmonic::new(3.0, 2.0, 0.5)?;
/// assert_eq!(f.force(1.0), 3.0 * 2.5_f64.cos());
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Harmonic<T> {
    amplitude: T,
    omega: T,
    phase: T,
}

impl<T: Real> Harmonic<T> {
    /// `F₀ cos(ω t + φ)` from amplitude F₀, angular frequency ω (≥ 0; ω = 0 is the static
    /// load `F₀ cos φ`) and phase φ (rad). `omega` is a plain number in **rad/s**, a
    /// [`RadPerSec`], or a [`Hertz`] / [`Rpm`] converted to rad/s (see [`units`](crate::units)).
    ///
    /// # Errors
    ///
    /// [`NonFinite`](VibrationError::NonFinite) for NaN or infinite input,
    /// [`Negative`](VibrationError::Negative) for ω < 0.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::forcing::Harmonic;
    /// use vibration::units::Hertz;
    /// let mains = Harmonic::new(325.0, Hertz(50.0), 0.0)?; // 230 V rms at 50 Hz
    /// assert!((mains.omega() - 100.0 * std::f64::consts::PI).abs() < 1e-12);
    /// assert!(Harmonic::new(1.0, -1.0, 0.0).is_err());
    /// assert!(Harmonic::new(1.0, 0.0, f64::NAN).is_err());
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn new(amplitude: T, omega: impl Into<RadPerSec<T>>, phase: T) -> Result<Self> {
        Ok(Self {
            amplitude: finite("amplitude", amplitude)?,
            omega: non_negative("omega", omega.into().value())?,
            phase: finite("phase", phase)?,
        })
    }

    /// `F₀ cos ωt` (`omega` as in [`new`](Self::new)).
    ///
    /// # Errors
    ///
    /// As [`new`](Self::new).
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::forcing::{Forcing, Harmonic};
    /// assert_eq!(Harmonic::cosine(2.0, 1.0)?.force(0.0), 2.0);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn cosine(amplitude: T, omega: impl Into<RadPerSec<T>>) -> Result<Self> {
        Self::new(amplitude, omega, T::zero())
    }

    /// `F₀ sin ωt`, stored as φ = −π/2 rounded to the scalar type (`omega` as in
    /// [`new`](Self::new)).
    ///
    /// # Errors
    ///
    /// As [`new`](Self::new).
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::forcing::{Forcing, Harmonic};
    /// let f = Harmonic::sine(2.0, 1.0)?;
    /// assert!((f.force(std::f64::consts::FRAC_PI_2) - 2.0).abs() < 1e-15);
    /// assert_eq!(f.phase(), -std::f64::consts::FRAC_PI_2);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn sine(amplitude: T, omega: impl Into<RadPerSec<T>>) -> Result<Self> {
        Self::new(amplitude, omega, -T::frac_pi_2())
    }

    /// Amplitude F₀.
    ///
    /// ```
    /// assert_eq!(vibration::forcing::Harmonic::cosine(2.0, 1.0)?.amplitude(), 2.0);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn amplitude(&self) -> T {
        self.amplitude
    }

    /// Angular frequency ω in **rad/s**.
    ///
    /// ```
    /// assert_eq!(vibration::forcing::Harmonic::cosine(2.0, 1.5)?.omega(), 1.5);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn omega(&self) -> T {
        self.omega
    }

    /// Phase φ in rad.
    ///
    /// ```
    /// assert_eq!(vibration::forcing::Harmonic::new(2.0, 1.5, 0.25)?.phase(), 0.25);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn phase(&self) -> T {
        self.phase
    }
}

impl<T: Real> Forcing<T> for Harmonic<T> {
    #[inline]
    fn force(&self, t: T) -> T {
        self.amplitude * (self.omega * t + self.phase).cos()
    }
}

/// A step `F(t) = F₀` for `t ≥ t₀` and 0 before; with `t₀ = 0` a constant load.
///
/// # Examples
///
/// ```
/// use vibration::forcing::{Forcing, Step};
/// let f = Step::new(5.0, 1.0)?;
/// assert_eq!((f.force(0.999), f.force(1.0)), (0.0, 5.0));
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Step<T> {
    amplitude: T,
    start: T,
}

impl<T: Real> Step<T> {
    /// A step of height `amplitude` switched on at `start` (s).
    ///
    /// # Errors
    ///
    /// [`NonFinite`](VibrationError::NonFinite) for NaN or infinite input.
    ///
    /// # Examples
    ///
    /// ```
    /// assert!(vibration::forcing::Step::new(1.0, f64::INFINITY).is_err());
    /// ```
    pub fn new(amplitude: T, start: T) -> Result<Self> {
        Ok(Self {
            amplitude: finite("amplitude", amplitude)?,
            start: finite("start time", start)?,
        })
    }

    /// A constant load `F₀` for all `t ≥ 0`.
    ///
    /// # Errors
    ///
    /// [`NonFinite`](VibrationError::NonFinite) for NaN or infinite input.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::forcing::{Forcing, Step};
    /// assert_eq!(Step::constant(2.0)?.force(1e9), 2.0);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn constant(amplitude: T) -> Result<Self> {
        Self::new(amplitude, T::zero())
    }

    /// Step height F₀.
    ///
    /// ```
    /// assert_eq!(vibration::forcing::Step::constant(2.0)?.amplitude(), 2.0);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn amplitude(&self) -> T {
        self.amplitude
    }

    /// Switch-on time t₀ in s.
    ///
    /// ```
    /// assert_eq!(vibration::forcing::Step::new(2.0, 0.5)?.start(), 0.5);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn start(&self) -> T {
        self.start
    }
}

impl<T: Real> Forcing<T> for Step<T> {
    #[inline]
    fn force(&self, t: T) -> T {
        if t >= self.start {
            self.amplitude
        } else {
            T::zero()
        }
    }
}

/// A rectangular pulse: `F₀` for `t₀ ≤ t < t₀ + duration`, 0 otherwise.
///
/// # Examples
///
/// ```
/// use vibration::forcing::{Forcing, RectangularPulse};
/// let p = RectangularPulse::new(10.0, 1.0, 0.5)?;
/// assert_eq!((p.force(0.9), p.force(1.0), p.force(1.4), p.force(1.5)), (0.0, 10.0, 10.0, 0.0));
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RectangularPulse<T> {
    amplitude: T,
    start: T,
    duration: T,
}

impl<T: Real> RectangularPulse<T> {
    /// A pulse of height `amplitude` from `start` (s) lasting `duration` (s).
    ///
    /// # Errors
    ///
    /// [`NonFinite`](VibrationError::NonFinite) for NaN or infinite input,
    /// [`Negative`](VibrationError::Negative) for a negative duration.
    ///
    /// # Examples
    ///
    /// ```
    /// assert!(vibration::forcing::RectangularPulse::new(1.0, 0.0, -1.0).is_err());
    /// ```
    pub fn new(amplitude: T, start: T, duration: T) -> Result<Self> {
        Ok(Self {
            amplitude: finite("amplitude", amplitude)?,
            start: finite("start time", start)?,
            duration: non_negative("duration", duration)?,
        })
    }

    /// The impulse `F₀ · duration` delivered by the pulse (N·s for a force).
    ///
    /// ```
    /// let p = vibration::forcing::RectangularPulse::new(10.0, 1.0, 0.5)?;
    /// assert_eq!(p.impulse(), 5.0);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn impulse(&self) -> T {
        self.amplitude * self.duration
    }
}

impl<T: Real> Forcing<T> for RectangularPulse<T> {
    #[inline]
    fn force(&self, t: T) -> T {
        if t >= self.start && t - self.start < self.duration {
            self.amplitude
        } else {
            T::zero()
        }
    }
}

/// The force of a rotating unbalance (a washing machine drum, an unbalanced rotor):
/// `F(t) = mₑ e ω² cos(ω t + φ)`.
///
/// `unbalance_mass` mₑ in kg, `eccentricity` e in m, `omega` ω in **rad/s** (or [`Rpm`],
/// [`Hertz`]), `phase` φ in rad. The amplitude grows with ω², which is why an unbalanced
/// machine shakes hardest at high speed above resonance.
///
/// **Which mass goes into the system.** The standard model is
/// `M x'' + c x' + k x = mₑ e ω² cos(ωt + φ)` where `M` is the **total** vibrating mass of
/// the machine, *including* the unbalance mass `mₑ` (it moves with the frame and also
/// whirls about it). Build the system with `M`, not `M − mₑ`: for a 60 kg drum with a
/// 0.5 kg unbalance on 40 kN/m mounts the critical speed `√(k/M)` is 245.5 rpm with
/// M = 60.5 kg, and 246.6 rpm if the unbalance were left out.
///
/// # Examples
///
/// ```
/// use vibration::forcing::{Forcing, RotatingUnbalance};
/// let drum = RotatingUnbalance::new(0.5, 0.2, 100.0, 0.0)?; // 0.5 kg at 0.2 m, 100 rad/s
/// assert_eq!(drum.amplitude(), 1_000.0); // N
/// assert_eq!(drum.force(0.0), 1_000.0);
/// assert_eq!(drum.as_harmonic().omega(), 100.0);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RotatingUnbalance<T> {
    harmonic: Harmonic<T>,
}

impl<T: Real> RotatingUnbalance<T> {
    /// An unbalance mₑ (kg) at radius e (m) spinning at ω (a plain number in **rad/s**, or
    /// [`Rpm`], [`Hertz`]) with phase φ (rad).
    ///
    /// # Errors
    ///
    /// [`NonFinite`](VibrationError::NonFinite), [`Negative`](VibrationError::Negative)
    /// for mₑ, e or ω below zero, [`Overflow`](VibrationError::Overflow) if mₑ e ω²
    /// overflows.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::forcing::RotatingUnbalance;
    /// use vibration::units::Rpm;
    /// let spin = RotatingUnbalance::new(0.5, 0.25, Rpm(1200.0), 0.0)?;
    /// assert!((spin.amplitude() - 0.5 * 0.25 * (40.0 * std::f64::consts::PI).powi(2)).abs() < 1e-9);
    /// assert!(RotatingUnbalance::new(-0.5, 0.2, 100.0, 0.0).is_err());
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn new(
        unbalance_mass: T,
        eccentricity: T,
        omega: impl Into<RadPerSec<T>>,
        phase: T,
    ) -> Result<Self> {
        let me = non_negative("unbalance mass", unbalance_mass)?;
        let e = non_negative("eccentricity", eccentricity)?;
        let w = non_negative("omega", omega.into().value())?;
        let amplitude = crate::error::representable("unbalance force", me * e * w * w)?;
        Ok(Self {
            harmonic: Harmonic::new(amplitude, w, phase)?,
        })
    }

    /// Force amplitude mₑ e ω² (N).
    ///
    /// ```
    /// let u = vibration::forcing::RotatingUnbalance::new(1.0, 0.01, 10.0, 0.0)?;
    /// assert_eq!(u.amplitude(), 1.0);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn amplitude(&self) -> T {
        self.harmonic.amplitude
    }

    /// The same force as a [`Harmonic`], for the closed forms.
    ///
    /// ```
    /// let u = vibration::forcing::RotatingUnbalance::new(1.0, 0.01, 10.0, 0.0)?;
    /// assert_eq!(u.as_harmonic().amplitude(), 1.0);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn as_harmonic(&self) -> Harmonic<T> {
        self.harmonic
    }
}

impl<T: Real> Forcing<T> for RotatingUnbalance<T> {
    #[inline]
    fn force(&self, t: T) -> T {
        self.harmonic.force(t)
    }
}

/// The sum of two inputs, made by [`Forcing::plus`].
///
/// # Examples
///
/// ```
/// use vibration::forcing::{Forcing, Step, Sum};
/// let s = Sum(Step::constant(1.0)?, Step::constant(2.5)?);
/// assert_eq!(s.force(0.0), 3.5);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sum<A, B>(pub A, pub B);

impl<T: Real, A: Forcing<T>, B: Forcing<T>> Forcing<T> for Sum<A, B> {
    #[inline]
    fn force(&self, t: T) -> T {
        self.0.force(t) + self.1.force(t)
    }
}

/// An input given by a closure `Fn(T) -> T`, made by [`from_fn`].
///
/// # Examples
///
/// ```
/// use vibration::forcing::{from_fn, Forcing};
/// let ramp = from_fn(|t: f64| 2.0 * t);
/// assert_eq!(ramp.force(3.0), 6.0);
/// ```
#[derive(Clone, Copy)]
pub struct FromFn<F>(F);

impl<F> core::fmt::Debug for FromFn<F> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str("FromFn(..)")
    }
}

/// Wraps a closure `t ↦ F(t)` as a [`Forcing`].
///
/// ```
/// use vibration::forcing::{from_fn, Forcing};
/// let f = from_fn(|t: f32| t * t);
/// assert_eq!(f.force(2.0), 4.0);
/// ```
pub fn from_fn<T: Real, F: Fn(T) -> T>(f: F) -> FromFn<F> {
    FromFn(f)
}

impl<T: Real, F: Fn(T) -> T> Forcing<T> for FromFn<F> {
    #[inline]
    fn force(&self, t: T) -> T {
        (self.0)(t)
    }
}

/// A sampled signal with linear interpolation between samples: a measured force, or an
/// earthquake accelerogram turned into the effective force `−m·a_g(t)`.
///
/// Between samples the value is interpolated linearly; before the first sample and after
/// the last one it is 0 (the record is silent outside its window). Lookup is a binary
/// search: O(log n), no allocation.
///
/// # Examples
///
/// ```
/// use vibration::forcing::{Forcing, Sampled};
/// let f = Sampled::new(vec![0.0_f64, 1.0, 3.0], vec![0.0, 2.0, -2.0])?;
/// assert_eq!(f.force(0.5), 1.0);
/// assert_eq!(f.force(2.0), 0.0);
/// assert_eq!(f.force(3.0), -2.0);
/// assert_eq!(f.force(3.5), 0.0);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Sampled<T> {
    times: Vec<T>,
    values: Vec<T>,
}

impl<T: Real> Sampled<T> {
    /// A table from sample `times` (s, strictly increasing) and `values`.
    ///
    /// # Errors
    ///
    /// [`Empty`](VibrationError::Empty) for no samples,
    /// [`LengthMismatch`](VibrationError::LengthMismatch) if the lengths differ,
    /// [`NonFinite`](VibrationError::NonFinite) for a NaN or infinite entry,
    /// [`UnsortedSamples`](VibrationError::UnsortedSamples) if the times are not strictly
    /// increasing.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{forcing::Sampled, VibrationError};
    /// assert_eq!(
    ///     Sampled::new(vec![0.0_f64, 2.0, 1.0], vec![0.0; 3]),
    ///     Err(VibrationError::UnsortedSamples { index: 2, value: 1.0 })
    /// );
    /// ```
    pub fn new(times: Vec<T>, values: Vec<T>) -> Result<Self> {
        if times.is_empty() {
            return Err(VibrationError::Empty {
                name: "sample table",
            });
        }
        if times.len() != values.len() {
            return Err(VibrationError::LengthMismatch {
                name: "sample table",
                left: times.len(),
                right: values.len(),
            });
        }
        for (i, (&t, &v)) in times.iter().zip(&values).enumerate() {
            finite("sample time", t)?;
            finite("sample value", v)?;
            if i > 0 && t <= times[i - 1] {
                return Err(VibrationError::UnsortedSamples {
                    index: i,
                    value: t.to_f64(),
                });
            }
        }
        Ok(Self { times, values })
    }

    /// A table of `values` sampled every `dt` seconds from `start`.
    ///
    /// # Errors
    ///
    /// [`NonPositive`](VibrationError::NonPositive) for `dt ≤ 0`, and as
    /// [`new`](Self::new).
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::forcing::{Forcing, Sampled};
    /// let g = Sampled::uniform(0.0_f64, 0.01, vec![0.0, 1.0, 0.0])?;
    /// assert!((g.force(0.005) - 0.5).abs() < 1e-15);
    /// assert_eq!(g.duration(), 0.02);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn uniform(start: T, dt: T, values: Vec<T>) -> Result<Self> {
        let start = finite("start time", start)?;
        let dt = crate::error::positive("dt", dt)?;
        let times = (0..values.len())
            .map(|i| start + dt * T::lit(i as f64))
            .collect();
        Self::new(times, values)
    }

    /// Time span from the first to the last sample, in s.
    ///
    /// ```
    /// let s = vibration::forcing::Sampled::new(vec![1.0_f64, 4.0], vec![0.0, 0.0])?;
    /// assert_eq!(s.duration(), 3.0);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn duration(&self) -> T {
        self.times[self.times.len() - 1] - self.times[0]
    }

    /// The sample times (s).
    ///
    /// ```
    /// let s = vibration::forcing::Sampled::new(vec![1.0_f64, 4.0], vec![0.0, 0.0])?;
    /// assert_eq!(s.times(), &[1.0, 4.0]);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn times(&self) -> &[T] {
        &self.times
    }

    /// The sample values.
    ///
    /// ```
    /// let s = vibration::forcing::Sampled::new(vec![1.0_f64, 4.0], vec![5.0, 6.0])?;
    /// assert_eq!(s.values(), &[5.0, 6.0]);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn values(&self) -> &[T] {
        &self.values
    }
}

impl<T: Real> Forcing<T> for Sampled<T> {
    fn force(&self, t: T) -> T {
        let n = self.times.len();
        // `t` is NaN, or outside the record.
        if !(t >= self.times[0] && t <= self.times[n - 1]) {
            return T::zero();
        }
        // First index whose time is > t; 1 ≤ i ≤ n here.
        let i = self.times.partition_point(|&s| s <= t);
        if i == n {
            return self.values[n - 1];
        }
        let (t0, t1) = (self.times[i - 1], self.times[i]);
        let (v0, v1) = (self.values[i - 1], self.values[i]);
        let mut w = (t - t0) / (t1 - t0);
        if !w.finite() {
            // Samples near ±f64::MAX: the differences overflow, their halves do not.
            let h = T::lit(0.5);
            w = (t * h - t0 * h) / (t1 * h - t0 * h);
        }
        let dv = v1 - v0;
        if dv.finite() {
            v0 + dv * w
        } else {
            v0 * (T::one() - w) + v1 * w
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sampled_edges() {
        let one = Sampled::new(vec![1.0], vec![7.0]).unwrap();
        assert_eq!(one.force(1.0), 7.0);
        assert_eq!(one.force(0.0), 0.0);
        assert_eq!(one.force(f64::NAN), 0.0);
        assert!(matches!(
            Sampled::<f64>::new(vec![], vec![]),
            Err(VibrationError::Empty { .. })
        ));
        assert!(matches!(
            Sampled::new(vec![0.0, 1.0], vec![1.0]),
            Err(VibrationError::LengthMismatch { .. })
        ));
        assert!(matches!(
            Sampled::uniform(0.0, 0.0, vec![1.0]),
            Err(VibrationError::NonPositive { .. })
        ));
        let s = Sampled::new(vec![0.0, 1.0, 2.0], vec![0.0, 10.0, 20.0]).unwrap();
        for i in 0..=200 {
            let t = i as f64 * 0.01;
            assert!((s.force(t) - 10.0 * t).abs() < 1e-12);
        }
    }

    #[test]
    fn shorthand_constructors_validate() {
        assert!(Harmonic::cosine(f64::NAN, 1.0).is_err());
        assert!(Harmonic::sine(1.0, -1.0).is_err());
        assert!(Step::constant(f32::INFINITY).is_err());
    }
}
