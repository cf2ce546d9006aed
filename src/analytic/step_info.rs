//! Step-response metrics, as control engineers know them (python-control's `step_info`
//! is the reference point): rise time, peak time and value, overshoot and undershoot,
//! settling time and steady-state value.
//!
//! Two ways in:
//!
//! * [`StepResponse::info`] / [`StepResponse::info_with`]: **exact** for a
//!   one-degree-of-freedom system. Overshoot and peak time are closed forms; the rise and
//!   settling times are roots of the closed-form response, located by bisection to the
//!   last bit inside brackets derived analytically (never by sampling).
//! * [`StepInfo::from_samples`] / [`StepInfo::from_samples_with_final`]: **any sampled
//!   record** (a measurement, or the output of an integrator), with crossings located by
//!   linear interpolation between samples.
//!
//! The method and its accuracy are described on [`StepInfo`].

use super::StepResponse;
use crate::error::{Result, finite};
use crate::numerics::roots::expand;
use crate::{Real, VibrationError};

/// The settings of the step metrics: the settling band and the rise-time limits.
///
/// The default is python-control's: a band of 2 % of the steady-state value and a rise
/// time from 10 % to 90 % of it.
///
/// # Examples
///
/// ```
/// use vibration::analytic::StepInfoSettings;
/// let s = StepInfoSettings::new().with_settling_band(0.05)?.with_rise_limits(0.0, 1.0)?;
/// assert_eq!((s.settling_band(), s.rise_limits()), (0.05, (0.0, 1.0)));
/// assert_eq!(StepInfoSettings::<f64>::default().settling_band(), 0.02);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepInfoSettings<T> {
    settling_band: T,
    rise_limits: (T, T),
}

impl<T: Real> Default for StepInfoSettings<T> {
    fn default() -> Self {
        Self {
            settling_band: T::lit(0.02),
            rise_limits: (T::lit(0.1), T::lit(0.9)),
        }
    }
}

impl<T: Real> StepInfoSettings<T> {
    /// The default settings: a 2 % band, rise time from 10 % to 90 %.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::analytic::StepInfoSettings;
    /// assert_eq!(StepInfoSettings::<f32>::new().rise_limits(), (0.1, 0.9));
    /// ```
    pub fn new() -> Self {
        Self::default()
    }

    /// The same settings with the settling band `band`, a fraction of the steady-state
    /// value (0.02 for 2 %): the response has settled once `|x − x_ss| < band·|x_ss|` for
    /// good.
    ///
    /// # Errors
    ///
    /// [`NonFinite`](VibrationError::NonFinite) for NaN or infinite `band`;
    /// [`OutOfRange`](VibrationError::OutOfRange) unless `0 < band < 1`.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{analytic::StepInfoSettings, VibrationError};
    /// assert_eq!(StepInfoSettings::new().with_settling_band(0.05)?.settling_band(), 0.05);
    /// assert!(matches!(
    ///     StepInfoSettings::new().with_settling_band(0.0),
    ///     Err(VibrationError::OutOfRange { .. })
    /// ));
    /// assert!(StepInfoSettings::new().with_settling_band(1.0).is_err());
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn with_settling_band(self, band: T) -> Result<Self> {
        let band = finite("settling band", band)?;
        if !(band > T::zero() && band < T::one()) {
            return Err(VibrationError::OutOfRange {
                name: "settling band",
                value: band.to_f64(),
                range: "(0, 1)",
            });
        }
        Ok(Self {
            settling_band: band,
            ..self
        })
    }

    /// The same settings with the rise time measured from `lower` to `upper`, fractions of
    /// the steady-state value (0.1 and 0.9 for 10 %–90 %; 0 and 1 for the 0–100 % rise
    /// time of underdamped systems).
    ///
    /// # Errors
    ///
    /// [`NonFinite`](VibrationError::NonFinite) for NaN or infinite limits;
    /// [`OutOfRange`](VibrationError::OutOfRange) unless `0 ≤ lower < upper ≤ 1`.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::analytic::StepInfoSettings;
    /// let s = StepInfoSettings::new().with_rise_limits(0.05, 0.95)?;
    /// assert_eq!(s.rise_limits(), (0.05, 0.95));
    /// assert!(StepInfoSettings::new().with_rise_limits(0.9, 0.1).is_err());
    /// assert!(StepInfoSettings::new().with_rise_limits(-0.1, 0.9).is_err());
    /// assert!(StepInfoSettings::new().with_rise_limits(0.1, 1.5).is_err());
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn with_rise_limits(self, lower: T, upper: T) -> Result<Self> {
        let lower = finite("lower rise-time limit", lower)?;
        let upper = finite("upper rise-time limit", upper)?;
        if !(lower >= T::zero() && lower < T::one()) {
            return Err(VibrationError::OutOfRange {
                name: "lower rise-time limit",
                value: lower.to_f64(),
                range: "[0, 1)",
            });
        }
        if !(upper > lower && upper <= T::one()) {
            return Err(VibrationError::OutOfRange {
                name: "upper rise-time limit",
                value: upper.to_f64(),
                range: "(lower limit, 1]",
            });
        }
        Ok(Self {
            rise_limits: (lower, upper),
            ..self
        })
    }

    /// The settling band, a fraction of the steady-state value.
    pub fn settling_band(&self) -> T {
        self.settling_band
    }

    /// The rise-time limits `(lower, upper)`, fractions of the steady-state value.
    pub fn rise_limits(&self) -> (T, T) {
        self.rise_limits
    }
}

/// The step-response metrics of one response to one step.
///
/// Times are in s and **measured from the instant of the step** (`t₀` of the
/// [`Step`](crate::forcing::Step); the first sample of a record), so they describe the
/// system, not the clock; for a step at `t = 0` they are the absolute times, as in
/// python-control. Values are in the units of the response (m for a mass-spring-damper).
/// "Up" means towards the steady-state value `x_ss`, so a negative step is measured the
/// same way as a positive one.
///
/// | field | definition |
/// |---|---|
/// | `rise_time` | from the first time `x` reaches `lower·x_ss` to the first time it reaches `upper·x_ss` |
/// | `peak_time` | the time of the largest excursion beyond `x_ss`; `None` if `x` never exceeds it |
/// | `peak` | the largest value (towards `x_ss`) that `x` reaches, or approaches without overshoot |
/// | `overshoot` | `100 (peak − x_ss)/x_ss` %, 0 without overshoot |
/// | `undershoot` | `100 max(−x/x_ss)` %: the largest excursion the wrong way, 0 if none |
/// | `settling_time` | the last time `|x − x_ss| = band·|x_ss|`; `None` if the response never settles |
/// | `steady_state` | `x_ss`: `F₀/k` exactly, or the final value of a record |
///
/// Departures from python-control, each deliberate: `peak` is signed (python-control
/// reports `|peak|`); `peak_time` is `None` rather than the time of the largest sample
/// when there is no overshoot (exactly, a response without overshoot approaches `x_ss` and
/// never peaks); sampled crossings are interpolated linearly between samples rather than
/// snapped to the next sample; a time that does not exist is `None`, not NaN.
///
/// # How the exact metrics are found
///
/// Write `y(τ) = x/x_ss` for the response as a fraction of its final value and
/// `e(τ) = y − 1` for its error, `τ` the time since the step. With `σ = c/2m`,
/// `ω_d = √(ω₀² − σ²)` and `δ = σπ/ω_d`:
///
/// * Underdamped, `e(τ) = −e^{−στ}(cos ω_dτ + (σ/ω_d) sin ω_dτ)` and `y' ∝ e^{−στ} sin ω_dτ`,
///   so `e` is monotone between its extrema `τₙ = nπ/ω_d`, where `|e(τₙ)| = e^{−nδ}`.
///   The overshoot `e^{−δ} = exp(−ζπ/√(1−ζ²))` is computed from `σ` and `ω_d` (both
///   accurate through ζ → 0 and ζ → 1), the peak time is `π/ω_d`. A rise crossing lies in
///   `[0, π/ω_d]`, where `y` increases. The last extremum outside the band `b` is
///   `n* = ⌊ln(1/b)/δ⌋`; the settling time, the last crossing of `|e| = b`, is the unique
///   one in `[τ_{n*}, τ_{n*+1}]`.
/// * Critically and overdamped, `y` increases monotonically to 1 and never overshoots;
///   each crossing is bracketed by doubling from the slow time constant `1/|λ_slow|`.
///
/// The same functions of `τ` are evaluated on both sides of ζ = 1 (`y` by the step
/// response's divided difference, accurate for small `τ`; `e` as a free response, accurate
/// for large `τ`), so the rise and settling times are continuous through critical
/// damping; the peak time, which tends to infinity as ζ → 1⁻, is `None` from ζ = 1 on,
/// where ζ = 1 means critical to within the rounding of `m`, `c`, `k`, as for
/// [`regime`](crate::ScalarSystem::regime) (`|ζ − 1| ≲ 2ε`; the sign of `c² − 4km` there
/// is that of the rounding, and so would be a peak at `π/ω_d`).
/// The settling time is ill-conditioned only where the band equals a peak height
/// `e^{−nδ}` exactly: there it jumps by half a period, as the definition says it must.
///
/// Accuracy (`tests/step_info.rs`, f64 and f32, ζ from 1e-6 to 1 − 1e-12): overshoot and
/// peak time within about 1 ε of their closed forms (the overshoot per unit of its
/// exponent `1 + ζπ/√(1−ζ²)`, which `exp` amplifies); each crossing to within one ulp of
/// its time, that is a residual `|e(t_s)| − b` within ε(b + t_s|e'(t_s)|). A crossing
/// where the response is flat is as ill-conditioned as it is anywhere: the 0–100 % rise
/// time near ζ → 1, where `y − 1 ≈ e^{−σt}` underflows long before the crossing, is only
/// as good as `e^{σt}ε` relative.
///
/// # Examples
///
/// ```
/// use vibration::{forcing::Step, MassSpringDamper, ClosedForm, ScalarSystem};
///
/// let s = MassSpringDamper::from_damping_ratio(1.0_f64, 100.0, 0.2)?; // ω₀ = 10 rad/s
/// let info = s.step_response(Step::constant(50.0)?)?.info()?;
/// let zeta = 0.2_f64;
/// let wd = 10.0 * (1.0 - zeta * zeta).sqrt();
/// let os = (-zeta * std::f64::consts::PI / (1.0 - zeta * zeta).sqrt()).exp();
/// assert!((info.overshoot - 100.0 * os).abs() < 1e-12);
/// assert!((info.peak_time.unwrap() - std::f64::consts::PI / wd).abs() < 1e-15);
/// assert!((info.peak - 0.5 * (1.0 + os)).abs() < 1e-15);
/// assert_eq!(info.steady_state, 0.5);
/// assert!(info.settling_time.unwrap() > 0.0);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct StepInfo<T> {
    /// Rise time between the two [rise limits](StepInfoSettings::rise_limits), in s;
    /// `None` if the upper limit is never reached (a critically or overdamped response
    /// with an upper limit of 100 %, or a record that stops short).
    pub rise_time: Option<T>,
    /// Time of the peak, in s since the step; `None` without overshoot.
    pub peak_time: Option<T>,
    /// The peak value, in the units of the response (signed, like `steady_state`).
    pub peak: T,
    /// Overshoot, in % of the steady-state value.
    pub overshoot: T,
    /// Undershoot, in % of the steady-state value (always 0 for the exact SDOF response,
    /// which starts from rest and never moves away from `x_ss`).
    pub undershoot: T,
    /// Settling time to the [band](StepInfoSettings::settling_band), in s since the step;
    /// `None` for an undamped system (which oscillates for ever) or a record that is still
    /// outside the band at its last sample.
    pub settling_time: Option<T>,
    /// The steady-state value, in the units of the response.
    pub steady_state: T,
}

impl<T: Real> StepInfo<T> {
    /// The step metrics of a sampled response to a step at `times[0]`, with the final
    /// sample as the steady-state value (as python-control does). The record is taken to
    /// start from rest at 0; crossings are interpolated linearly between samples, and the
    /// peak is the largest sample.
    ///
    /// # Errors
    ///
    /// [`Empty`](VibrationError::Empty) for no samples;
    /// [`LengthMismatch`](VibrationError::LengthMismatch) if `times` and `values` differ in
    /// length; [`NonFinite`](VibrationError::NonFinite) for a NaN or infinite sample;
    /// [`UnsortedSamples`](VibrationError::UnsortedSamples) unless the times increase
    /// strictly; [`ZeroSteadyState`](VibrationError::ZeroSteadyState) if the final value is
    /// 0; [`Overflow`](VibrationError::Overflow) if a metric is not representable.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::analytic::{StepInfo, StepInfoSettings};
    /// let t = [0.0_f64, 1.0, 2.0, 3.0, 4.0];
    /// let x = [0.0, 2.0, 2.4, 1.9, 2.0];
    /// let info = StepInfo::from_samples(&t, &x, &StepInfoSettings::default())?;
    /// assert_eq!(info.steady_state, 2.0);
    /// assert!((info.overshoot - 20.0).abs() < 1e-12);
    /// assert_eq!((info.peak, info.peak_time), (2.4, Some(2.0)));
    /// assert!((info.rise_time.unwrap() - 0.8).abs() < 1e-12); // 0.1 s → 0.9 s, interpolated
    /// // last outside the 2 % band at t = 3 (1.9); crosses 1.96 on the way to 2.0 at 3.6 s
    /// assert!((info.settling_time.unwrap() - 3.6).abs() < 1e-12);
    /// assert!(StepInfo::from_samples(&t, &x[..4], &StepInfoSettings::default()).is_err());
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn from_samples(times: &[T], values: &[T], settings: &StepInfoSettings<T>) -> Result<Self> {
        check_samples(times, values)?;
        let last = values[values.len() - 1];
        sampled(times, values, last, settings)
    }

    /// As [`from_samples`](Self::from_samples), with a given steady-state value
    /// `final_value` (python-control's `yfinal`), for a record that stops before the
    /// response has settled.
    ///
    /// # Errors
    ///
    /// As [`from_samples`](Self::from_samples), and
    /// [`NonFinite`](VibrationError::NonFinite) or
    /// [`ZeroSteadyState`](VibrationError::ZeroSteadyState) for a bad `final_value`.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::analytic::{StepInfo, StepInfoSettings};
    /// let (t, x) = ([0.0, 1.0, 2.0], [0.0, 0.5, 0.8]);
    /// let info = StepInfo::from_samples_with_final(&t, &x, 1.0, &StepInfoSettings::default())?;
    /// assert_eq!(info.rise_time, None); // 90 % is never reached in this record
    /// assert_eq!(info.settling_time, None); // and it has not settled yet
    /// assert_eq!((info.peak, info.peak_time, info.overshoot), (0.8, None, 0.0));
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn from_samples_with_final(
        times: &[T],
        values: &[T],
        final_value: T,
        settings: &StepInfoSettings<T>,
    ) -> Result<Self> {
        check_samples(times, values)?;
        sampled(times, values, finite("final value", final_value)?, settings)
    }

    /// Typed error instead of a silent overflow or NaN.
    fn checked(self) -> Result<Self> {
        let ok = |x: T| x.finite();
        let ok_opt = |x: Option<T>| x.is_none_or(ok);
        if ok_opt(self.rise_time)
            && ok_opt(self.peak_time)
            && ok_opt(self.settling_time)
            && ok(self.peak)
            && ok(self.overshoot)
            && ok(self.undershoot)
            && ok(self.steady_state)
        {
            Ok(self)
        } else {
            Err(VibrationError::Overflow {
                quantity: "step metrics",
            })
        }
    }
}

/// # Step-response metrics
impl<T: Real> StepResponse<T> {
    /// The exact step metrics with the default settings (2 % band, 10 %–90 % rise time);
    /// see [`info_with`](Self::info_with).
    ///
    /// # Errors
    ///
    /// As [`info_with`](Self::info_with).
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{forcing::Step, MassSpringDamper, ClosedForm, ScalarSystem};
    /// // Critically damped, ω₀ = 1 rad/s: no overshoot, no peak.
    /// let r = MassSpringDamper::new(1.0_f64, 2.0, 1.0)?.step_response(Step::constant(1.0)?)?;
    /// let info = r.info()?;
    /// assert_eq!((info.overshoot, info.peak_time, info.peak), (0.0, None, 1.0));
    /// // settled: 1 − (1 + t)e^{−t} = 0.98
    /// let ts = info.settling_time.unwrap();
    /// assert!(((1.0 + ts) * (-ts).exp() - 0.02).abs() < 1e-16);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn info(&self) -> Result<StepInfo<T>> {
        self.info_with(&StepInfoSettings::default())
    }

    /// The exact step metrics with `settings`: overshoot `100 e^{−σπ/ω_d}` %, peak time
    /// `π/ω_d`, and the rise and settling times as roots of the closed form (see
    /// [`StepInfo`](StepInfo#how-the-exact-metrics-are-found)). Times are measured from
    /// the step's start `t₀`.
    ///
    /// An undamped system has a steady-state value `F₀/k` (the centre of its oscillation),
    /// 100 % overshoot and no settling time (`None`).
    ///
    /// # Errors
    ///
    /// [`Unbounded`](VibrationError::Unbounded) for `k = 0` (no spring: no steady state);
    /// [`ZeroSteadyState`](VibrationError::ZeroSteadyState) for a zero step;
    /// [`Overflow`](VibrationError::Overflow) if a metric is not representable.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{analytic::StepInfoSettings, forcing::Step, MassSpringDamper, ClosedForm, ScalarSystem};
    /// let s = MassSpringDamper::from_damping_ratio(1.0_f64, 1.0, 0.5)?; // ω₀ = 1 rad/s
    /// let r = s.step_response(Step::new(-2.0, 3.0)?)?; // −2 N from t₀ = 3 s
    /// // 0–100 % rise time of an underdamped system: (π − arccos ζ)/ω_d.
    /// let info = r.info_with(&StepInfoSettings::new().with_rise_limits(0.0, 1.0)?)?;
    /// let wd = 0.75_f64.sqrt();
    /// let exact = (std::f64::consts::PI - 0.5_f64.acos()) / wd;
    /// assert!((info.rise_time.unwrap() - exact).abs() < 1e-14);
    /// assert_eq!(info.steady_state, -2.0);
    /// assert!(info.peak < -2.0); // overshoot is towards x_ss
    /// let free_mass = MassSpringDamper::new(1.0_f64, 1.0, 0.0)?;
    /// assert!(free_mass.step_response(Step::constant(1.0)?)?.info().is_err());
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn info_with(&self, settings: &StepInfoSettings<T>) -> Result<StepInfo<T>> {
        if self.step.amplitude() == T::zero() {
            return Err(VibrationError::ZeroSteadyState {
                name: "step response",
            });
        }
        let x_ss = self.static_deflection()?;
        let r = &self.roots;
        // Everything below is in the normalised time of `Roots` (an exact power of two
        // times the physical time, so the roots are found at the same bits); the times
        // are turned back into seconds at the end.
        let fraction = |tau: T| r.step_fraction(&self.forced, tau);
        let error = |tau: T| r.basis(tau).motion(-T::one(), T::zero()).x;
        let overflow = VibrationError::Overflow {
            quantity: "step metrics",
        };
        if !(r.sigma.finite() && r.w0sq.finite() && r.gamma2.finite() && r.gamma.finite()) {
            return Err(overflow);
        }
        // Critical within rounding counts as critical: its exact γ'² < 0 is the rounding
        // of m, c, k, and its "peak" (at π/ω_d, of height e^{−σπ/ω_d}) is that rounding's.
        let underdamped = r.oscillates();
        // The peak (underdamped) or the slow time constant: the scale of every bracket.
        let (half_period, overshoot, slow) = if underdamped {
            let half = T::pi() / r.gamma;
            (half, (-(T::pi() * (r.sigma / r.gamma))).exp(), T::zero())
        } else {
            // k > 0 here (k = 0 is Unbounded above), so the slow root is negative.
            (T::zero(), T::zero(), T::one() / -r.lam1.re)
        };

        // First time y(τ) reaches `level` (y increases until the first peak).
        let reach = |level: T| -> Result<Option<T>> {
            if level <= T::zero() {
                return Ok(Some(T::zero()));
            }
            let below = |tau: T| fraction(tau) < level;
            let (lo, hi) = if underdamped {
                (T::zero(), half_period)
            } else if level >= T::one() {
                return Ok(None);
            } else {
                expand(slow, below).ok_or(overflow.clone())?
            };
            Ok(Some(boundary(lo, hi, below)))
        };
        let (lower, upper) = settings.rise_limits();
        let rise_time = match (reach(lower)?, reach(upper)?) {
            (Some(a), Some(b)) if fraction(a).finite() && fraction(b).finite() => Some(b - a),
            (Some(_), Some(_)) => return Err(overflow),
            _ => None,
        };

        let band = settings.settling_band();
        let outside = |tau: T| error(tau).abs() >= band;
        let settling_time = if r.sigma == T::zero() {
            None
        } else if underdamped {
            // Peak n (at nπ/ω_d, height e^{−nδ}) is outside the band iff nδ ≤ ln(1/b).
            let delta = T::pi() * (r.sigma / r.gamma);
            let limit = -band.ln();
            let mut n = (limit / delta).floor();
            if !n.finite() {
                return Err(overflow);
            }
            if (n + T::one()) * delta <= limit {
                n += T::one();
            }
            if n > T::zero() && n * delta > limit {
                n -= T::one();
            }
            let lo = n * half_period;
            let hi = (n + T::one()) * half_period;
            Some(boundary(lo, hi, outside))
        } else {
            let (lo, hi) = expand(slow, outside).ok_or(overflow.clone())?;
            Some(boundary(lo, hi, outside))
        };
        // A root located on values that overflowed would be silently wrong.
        if settling_time.is_some_and(|t| !error(t).finite()) {
            return Err(overflow);
        }

        let seconds = |t: T| r.physical_time(t);
        StepInfo {
            rise_time: rise_time.map(seconds),
            peak_time: underdamped.then_some(seconds(half_period)),
            peak: x_ss + x_ss * overshoot,
            overshoot: T::lit(100.0) * overshoot,
            undershoot: T::zero(),
            settling_time: settling_time.map(seconds),
            steady_state: x_ss,
        }
        .checked()
    }
}

/// The boundary of `{τ : inside(τ)}` in `[lo, hi]` to adjacent floats
/// ([`roots::boundary`](crate::numerics::roots::boundary) of an infallible predicate).
fn boundary<T: Real>(lo: T, hi: T, inside: impl Fn(T) -> bool) -> T {
    let Ok(t) =
        crate::numerics::roots::boundary(lo, hi, |t| Ok::<_, core::convert::Infallible>(inside(t)));
    t
}

/// Validates a record: non-empty, equal lengths, finite, strictly increasing times.
fn check_samples<T: Real>(times: &[T], values: &[T]) -> Result<()> {
    if times.len() != values.len() {
        return Err(VibrationError::LengthMismatch {
            name: "step samples (times vs values)",
            left: times.len(),
            right: values.len(),
        });
    }
    if times.is_empty() {
        return Err(VibrationError::Empty {
            name: "step samples",
        });
    }
    for (i, (&t, &x)) in times.iter().zip(values).enumerate() {
        finite("sample time", t)?;
        finite("sample value", x)?;
        if i > 0 && t <= times[i - 1] {
            return Err(VibrationError::UnsortedSamples {
                index: i,
                value: t.to_f64(),
            });
        }
    }
    Ok(())
}

/// The metrics of a validated record with steady-state value `y_ss`.
fn sampled<T: Real>(
    times: &[T],
    values: &[T],
    y_ss: T,
    settings: &StepInfoSettings<T>,
) -> Result<StepInfo<T>> {
    if y_ss == T::zero() {
        return Err(VibrationError::ZeroSteadyState { name: "samples" });
    }
    let t0 = times[0];
    let rel = |i: usize| times[i] - t0;
    let u = |i: usize| values[i] / y_ss;
    let n = values.len();

    // First time u reaches `level`, interpolated linearly.
    let reach = |level: T| -> Option<T> {
        let i = (0..n).find(|&i| u(i) >= level)?;
        if i == 0 {
            return Some(T::zero());
        }
        let (ua, ub) = (u(i - 1), u(i));
        let w = (level - ua) / (ub - ua);
        Some(rel(i - 1) + w * (times[i] - times[i - 1]))
    };
    let (lower, upper) = settings.rise_limits();
    let rise_time = match (reach(lower), reach(upper)) {
        (Some(a), Some(b)) => Some(b - a),
        _ => None,
    };

    // Peak: the largest u (first of equals); undershoot: the smallest.
    let mut imax = 0;
    let mut umin = u(0);
    for i in 1..n {
        if u(i) > u(imax) {
            imax = i;
        }
        umin = umin.min(u(i));
    }
    let excess = u(imax) - T::one();
    let overshoot = if excess > T::zero() {
        T::lit(100.0) * excess
    } else {
        T::zero()
    };
    let undershoot = if umin < T::zero() {
        T::lit(-100.0) * umin
    } else {
        T::zero()
    };

    // Settling: after the last sample outside the band, interpolate the crossing of the
    // linear interpolant with the band edge on that sample's side.
    let band = settings.settling_band();
    let err = |i: usize| u(i) - T::one();
    let settling_time = match (0..n).rev().find(|&i| err(i).abs() >= band) {
        None => Some(T::zero()),
        Some(j) if j + 1 == n => None,
        Some(j) => {
            let (ea, eb) = (err(j), err(j + 1));
            let edge = if ea > T::zero() { band } else { -band };
            let w = (ea - edge) / (ea - eb);
            Some(rel(j) + w * (times[j + 1] - times[j]))
        }
    };

    StepInfo {
        rise_time,
        peak_time: (excess > T::zero()).then(|| rel(imax)),
        peak: values[imax],
        overshoot,
        undershoot,
        settling_time,
        steady_state: y_ss,
    }
    .checked()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::MassSpringDamper;
    use crate::analytic::ClosedForm;
    use crate::forcing::Step;

    fn settings() -> StepInfoSettings<f64> {
        StepInfoSettings::default()
    }

    #[test]
    fn settings_are_validated() {
        let s = settings();
        for bad in [0.0, -0.1, 1.0, 2.0] {
            assert!(
                matches!(
                    s.with_settling_band(bad),
                    Err(VibrationError::OutOfRange {
                        name: "settling band",
                        ..
                    })
                ),
                "{bad}"
            );
        }
        assert!(matches!(
            s.with_settling_band(f64::NAN),
            Err(VibrationError::NonFinite { .. })
        ));
        assert!(s.with_settling_band(1e-12).is_ok());
        for (lo, hi, which) in [
            (-0.1, 0.9, "lower rise-time limit"),
            (1.0, 1.0, "lower rise-time limit"),
            (0.5, 0.5, "upper rise-time limit"),
            (0.5, 0.4, "upper rise-time limit"),
            (0.1, 1.0 + 1e-15, "upper rise-time limit"),
        ] {
            match s.with_rise_limits(lo, hi) {
                Err(VibrationError::OutOfRange { name, .. }) => assert_eq!(name, which),
                other => panic!("({lo}, {hi}) gave {other:?}"),
            }
        }
        assert!(matches!(
            s.with_rise_limits(0.1, f64::INFINITY),
            Err(VibrationError::NonFinite { .. })
        ));
        assert_eq!(
            s.with_rise_limits(0.0, 1.0).unwrap().rise_limits(),
            (0.0, 1.0)
        );
        // A failed builder step leaves nothing half-set: the original is unchanged.
        assert_eq!(s, settings());
    }

    #[test]
    fn samples_are_validated() {
        let s = settings();
        let e = |t: &[f64], x: &[f64]| StepInfo::from_samples(t, x, &s).unwrap_err();
        assert!(matches!(e(&[], &[]), VibrationError::Empty { .. }));
        assert!(matches!(
            e(&[0.0, 1.0], &[1.0]),
            VibrationError::LengthMismatch {
                left: 2,
                right: 1,
                ..
            }
        ));
        assert!(matches!(
            e(&[0.0, 1.0, 1.0], &[0.0, 1.0, 1.0]),
            VibrationError::UnsortedSamples { index: 2, .. }
        ));
        assert!(matches!(
            e(&[0.0, f64::NAN], &[0.0, 1.0]),
            VibrationError::NonFinite {
                name: "sample time",
                ..
            }
        ));
        assert!(matches!(
            e(&[0.0, 1.0], &[f64::INFINITY, 1.0]),
            VibrationError::NonFinite {
                name: "sample value",
                ..
            }
        ));
        assert!(matches!(
            e(&[0.0, 1.0], &[1.0, 0.0]),
            VibrationError::ZeroSteadyState { .. }
        ));
        assert!(matches!(
            StepInfo::from_samples_with_final(&[0.0], &[1.0], f64::NAN, &s),
            Err(VibrationError::NonFinite { .. })
        ));
        // Times spanning more than f64::MAX: the metrics are not representable.
        assert!(matches!(
            e(&[-1e308, 1e308], &[0.0, 1.0]),
            VibrationError::Overflow { .. }
        ));
    }

    #[test]
    fn sampled_edge_cases() {
        let s = settings();
        // One sample: already there.
        let one = StepInfo::from_samples(&[5.0], &[2.0], &s).unwrap();
        assert_eq!(one.rise_time, Some(0.0));
        assert_eq!(one.settling_time, Some(0.0));
        assert_eq!((one.peak, one.peak_time, one.overshoot), (2.0, None, 0.0));
        // Negative step with an undershoot (a non-minimum-phase record), times from t[0].
        let t = [10.0, 11.0, 12.0, 13.0];
        let x = [0.0, 0.5, -1.5, -1.0];
        let info = StepInfo::from_samples(&t, &x, &s).unwrap();
        assert_eq!(info.steady_state, -1.0);
        assert!((info.undershoot - 50.0).abs() < 1e-12);
        assert!((info.overshoot - 50.0).abs() < 1e-12);
        assert_eq!((info.peak, info.peak_time), (-1.5, Some(2.0)));
        // Settling: err = 0.5 at t = 12 (rel 2), 0 at rel 3: crossing 0.02 at 2 + 0.96.
        assert!((info.settling_time.unwrap() - 2.96).abs() < 1e-12);
    }

    #[test]
    fn exact_error_cases() {
        let s = MassSpringDamper::new(1.0_f64, 0.5, 2.0).unwrap();
        let zero = s.step_response(Step::constant(0.0).unwrap()).unwrap();
        assert!(matches!(
            zero.info(),
            Err(VibrationError::ZeroSteadyState { .. })
        ));
        let rigid = MassSpringDamper::new(1.0_f64, 0.5, 0.0).unwrap();
        let r = rigid.step_response(Step::constant(1.0).unwrap()).unwrap();
        assert!(matches!(r.info(), Err(VibrationError::Unbounded { .. })));
        // Undamped: never settles, 100 % overshoot.
        let undamped = MassSpringDamper::new(1.0_f64, 0.0, 4.0).unwrap();
        let info = undamped
            .step_response(Step::constant(4.0).unwrap())
            .unwrap()
            .info()
            .unwrap();
        assert_eq!(info.settling_time, None);
        assert_eq!(info.overshoot, 100.0);
        assert_eq!(info.peak, 2.0);
        assert!((info.peak_time.unwrap() - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
    }
}
