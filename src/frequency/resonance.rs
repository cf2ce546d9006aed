//! Resonance metrics of one degree of freedom, exact from the physical parameters.

use super::FrequencyResponse;
use crate::Real;
use crate::error::{Result, VibrationError};
use crate::units::RadPerSec;

/// The half-power (−3 dB) band of a response peak: the frequencies on either side of it
/// where the magnitude has fallen to `max/√2`. The one band type of the crate: the
/// displacement and velocity bands of one degree of freedom
/// ([`FrequencyResponse::half_power`], [`FrequencyResponse::velocity_half_power`]), a
/// series circuit's ([`SeriesRlc::half_power_frequencies`](crate::SeriesRlc::half_power_frequencies))
/// and each peak of an FRF entry ([`Peak`](super::Peak)).
///
/// # Examples
///
/// ```
/// use vibration::{frequency::FrequencyResponse, MassSpringDamper};
/// let h = FrequencyResponse::new(&MassSpringDamper::new(1.0_f64, 0.02, 1.0)?)?; // ζ = 0.01
/// let band = h.half_power().unwrap();
/// let (lo, hi) = (band.lower.unwrap().value(), band.upper.unwrap().value());
/// assert!(lo < 1.0 && 1.0 < hi);
/// // The exact bandwidth and the textbook 2ζω₀ differ at second order in ζ.
/// assert!((band.bandwidth().unwrap().value() - 0.02).abs() < 1e-5);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct HalfPower<T> {
    /// The lower half-power frequency (rad/s); `None` where the magnitude does not fall
    /// that far below the peak: for one degree of freedom, when `|H|` at ω = 0 is
    /// already below `max/√2` (the peak is too broad to have a lower edge); for a peak of
    /// an FRF entry, also when it does not before the previous minimum (overlapping
    /// modes) or the start of the range searched.
    pub lower: Option<RadPerSec<T>>,
    /// The upper half-power frequency (rad/s); `None` for a peak of an FRF entry whose
    /// magnitude does not fall that far before the next minimum or the end of the range.
    pub upper: Option<RadPerSec<T>>,
}

impl<T: Real> HalfPower<T> {
    /// The exact half-power bandwidth `ω_upper − ω_lower` (rad/s), `None` without both
    /// edges.
    ///
    /// ```
    /// use vibration::{frequency::FrequencyResponse, MassSpringDamper};
    /// let h = FrequencyResponse::new(&MassSpringDamper::new(1.0_f64, 1.5, 2.0)?)?;
    /// assert!((h.velocity_half_power().unwrap().bandwidth().unwrap().value() - 1.5).abs() < 1e-15);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn bandwidth(&self) -> Option<RadPerSec<T>> {
        match (self.lower, self.upper) {
            (Some(lo), Some(hi)) => Some(RadPerSec(hi.value() - lo.value())),
            _ => None,
        }
    }
}

impl<T: Real> FrequencyResponse<T> {
    /// The **displacement** resonance frequency `ω₀√(1 − 2ζ²)` (rad/s), where the
    /// receptance `|H|` peaks; `None` for `ζ ≥ 1/√2`, where `|H|` falls monotonically from
    /// its static value `1/k` (no peak).
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{frequency::FrequencyResponse, MassSpringDamper};
    /// let h = FrequencyResponse::new(&MassSpringDamper::new(1.0_f64, 1.0, 4.0)?)?; // ζ = 1/4
    /// let wr = h.displacement_resonance().unwrap().value();
    /// assert!((wr - 2.0 * (1.0 - 2.0 / 16.0_f64).sqrt()).abs() < 1e-15);
    /// assert!(FrequencyResponse::new(&MassSpringDamper::new(1.0_f64, 3.0, 4.0)?)?
    ///     .displacement_resonance()
    ///     .is_none());
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn displacement_resonance(&self) -> Option<RadPerSec<T>> {
        let (z, w0) = self.ratio_and_frequency();
        let u = T::one() - T::lit(2.0) * z * z;
        (u > T::zero()).then(|| RadPerSec(w0 * u.sqrt()))
    }

    /// The **velocity** resonance frequency `ω₀` (rad/s), where the mobility `|iωH|` peaks
    /// (for every damping) and the phase of `H` is exactly −π/2.
    pub fn velocity_resonance(&self) -> RadPerSec<T> {
        RadPerSec(self.ratio_and_frequency().1)
    }

    /// The **acceleration** resonance frequency `ω₀/√(1 − 2ζ²)` (rad/s), where the
    /// accelerance `|ω²H|` peaks; `None` for `ζ ≥ 1/√2` (it rises monotonically to `1/m`).
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{frequency::FrequencyResponse, MassSpringDamper};
    /// let h = FrequencyResponse::new(&MassSpringDamper::new(1.0_f64, 1.0, 4.0)?)?;
    /// let (d, a) = (h.displacement_resonance().unwrap(), h.acceleration_resonance().unwrap());
    /// assert!((d.value() * a.value() - 4.0).abs() < 1e-14); // their product is ω₀²
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn acceleration_resonance(&self) -> Option<RadPerSec<T>> {
        let (z, w0) = self.ratio_and_frequency();
        let u = T::one() - T::lit(2.0) * z * z;
        (u > T::zero()).then(|| RadPerSec(w0 / u.sqrt()))
    }

    /// The largest receptance magnitude `max |H|` (m/N): `1/(2kζ√(1 − ζ²))` at the
    /// displacement resonance for `ζ < 1/√2`, the static `1/k` for `ζ ≥ 1/√2`.
    ///
    /// # Errors
    ///
    /// [`UndampedResonance`](VibrationError::UndampedResonance) for `c = 0` (the peak is
    /// infinite); [`Unbounded`](VibrationError::Unbounded) for `k = 0` (a free mass:
    /// `|H| = 1/(ω√(m²ω² + c²))` grows without bound as ω → 0).
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{frequency::FrequencyResponse, MassSpringDamper};
    /// let h = FrequencyResponse::new(&MassSpringDamper::new(1.0_f64, 0.2, 4.0)?)?; // ζ = 0.05
    /// let peak = h.peak_receptance()?;
    /// let at_peak = h.receptance(h.displacement_resonance().unwrap())?.norm();
    /// assert!((peak - at_peak).abs() < 1e-14 * peak);
    /// assert!(peak > h.receptance(2.0)?.norm()); // a little above |H(ω₀)| = 2.5
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn peak_receptance(&self) -> Result<T> {
        let (_, c, k) = self.parameters();
        if k == T::zero() {
            return Err(VibrationError::Unbounded {
                quantity: "peak receptance of a free mass",
            });
        }
        if c == T::zero() {
            return Err(VibrationError::UndampedResonance {
                omega: self.ratio_and_frequency().1.to_f64(),
            });
        }
        let (z, _) = self.ratio_and_frequency();
        let u = T::one() - T::lit(2.0) * z * z;
        let peak = if u > T::zero() {
            T::one() / (T::lit(2.0) * k * z * (T::one() - z * z).sqrt())
        } else {
            T::one() / k
        };
        crate::error::representable("peak receptance", peak)
    }

    /// The half-power points of the receptance peak: `|H| = max|H|/√2` at
    /// `ω² = ω₀² [(1 − 2ζ²) ± 2ζ√(1 − ζ²)]` (exact roots), for `ζ < 1/√2`; `None` without a
    /// peak (`ζ ≥ 1/√2`) or for `c = 0` (an infinitely sharp peak: both edges at ω₀).
    ///
    /// The exact bandwidth ([`HalfPower::bandwidth`]) is `2ζω₀` only to first order in
    /// ζ; [`bandwidth_estimate`](Self::bandwidth_estimate) is that textbook value. (The
    /// *velocity* response's half-power points, [`velocity_half_power`](Self::velocity_half_power),
    /// are exactly `2ζω₀` apart.)
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{frequency::FrequencyResponse, MassSpringDamper};
    /// let h = FrequencyResponse::new(&MassSpringDamper::new(1.0_f64, 0.4, 4.0)?)?; // ζ = 0.1
    /// let hp = h.half_power().unwrap();
    /// let peak = h.peak_receptance()?;
    /// for w in [hp.lower.unwrap(), hp.upper.unwrap()] {
    ///     let ratio = h.receptance(w)?.norm() / peak;
    ///     assert!((ratio - 0.5_f64.sqrt()).abs() < 1e-14);
    /// }
    /// let exact = hp.bandwidth().unwrap().value();
    /// let textbook = h.bandwidth_estimate().value(); // 2ζω₀ = 0.4
    /// assert!((exact - textbook).abs() / textbook < 0.02); // close, not equal
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn half_power(&self) -> Option<HalfPower<T>> {
        let (z, w0) = self.ratio_and_frequency();
        let (_, c, k) = self.parameters();
        let u = T::one() - T::lit(2.0) * z * z;
        if u.partial_cmp(&T::zero()) != Some(core::cmp::Ordering::Greater)
            || c == T::zero()
            || k == T::zero()
        {
            return None;
        }
        let s = T::lit(2.0) * z * (T::one() - z * z).sqrt();
        let hi = u + s;
        let lo = u - s;
        Some(HalfPower {
            lower: (lo > T::zero()).then(|| RadPerSec(w0 * lo.sqrt())),
            upper: Some(RadPerSec(w0 * hi.sqrt())),
        })
    }

    /// The textbook estimate of the half-power bandwidth, `2ζω₀ = c/m` (rad/s): exact for
    /// the velocity response, first-order in ζ for the displacement response.
    pub fn bandwidth_estimate(&self) -> RadPerSec<T> {
        let (z, w0) = self.ratio_and_frequency();
        RadPerSec(T::lit(2.0) * z * w0)
    }

    /// The half-power points of the **velocity** response (mobility, or the current of a
    /// series RLC): `ω = ∓σ + √(σ² + ω₀²)` with the decay rate `σ = c/2m` (rounded once),
    /// exactly `2σ = 2ζω₀` apart and with `ω_lower ω_upper = ω₀²` (the lower edge is formed
    /// as `ω₀²/ω_upper`, without cancellation; where `ω_upper` overflows, as
    /// `(k/c)/(½ + √(¼ + km/c²))` for heavy damping, whose lower edge tends to `k/c`, and
    /// as `ω₀/(ζ + √(1 + ζ²))` otherwise). Both edges are always there, never NaN. `None`
    /// for `c = 0` (the band collapses onto ω₀) or `k = 0` (no resonance).
    ///
    /// A series RLC of R = f64::MAX Ω, L = 5e-324 H and C = 2e-308 F has ω₀ and σ beyond
    /// the range, and its lower edge `1/RC = 0.28 rad/s`:
    ///
    /// ```
    /// let rlc = vibration::SeriesRlc::new(f64::MAX, 5e-324, 2e-308)?;
    /// let lo = rlc.half_power_frequencies().lower.unwrap().value();
    /// assert!((lo - 1.0 / (f64::MAX * 2e-308)).abs() < 1e-15 * lo);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{frequency::FrequencyResponse, MassSpringDamper};
    /// let h = FrequencyResponse::new(&MassSpringDamper::new(1.0_f64, 1.5, 2.0)?)?;
    /// let hp = h.velocity_half_power().unwrap();
    /// assert!((hp.bandwidth().unwrap().value() - 1.5).abs() < 1e-15); // c/m exactly
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn velocity_half_power(&self) -> Option<HalfPower<T>> {
        let (z, w0) = self.ratio_and_frequency();
        let (m, c, k) = self.parameters();
        if c == T::zero() || k == T::zero() {
            return None;
        }
        let sigma = self.decay_rate();
        let hi = sigma + sigma.hypot(w0);
        // σ (or ω_upper, or ω₀ itself) beyond the range: ω₀²/ω_upper in the parameters,
        // `(k/c)/(½ + √(¼ + km/c²))` where the damping is heavy (its limit k/c), else
        // through ζ = σ/ω₀.
        let r = k.sqrt() * m.sqrt() / c;
        let half = T::lit(0.5);
        let lo = match (hi.finite(), r <= T::one()) {
            (true, _) => w0 / hi * w0,
            (false, true) => k / c / (half + half.hypot(r)),
            (false, false) => w0 / (z + z.hypot(T::one())),
        };
        Some(HalfPower {
            lower: Some(RadPerSec(lo)),
            upper: Some(RadPerSec(hi)),
        })
    }

    /// The phase of `H` at the displacement resonance (rad): `−atan2(√(1 − 2ζ²), ζ)`,
    /// between −π/2 (ζ → 0) and 0 (ζ → 1/√2); `None` without a peak. At the
    /// velocity resonance ω₀ the phase is exactly −π/2 for every ζ.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{frequency::{FrequencyResponse, Polar}, MassSpringDamper};
    /// let h = FrequencyResponse::new(&MassSpringDamper::new(1.0_f64, 0.6, 1.0)?)?;
    /// let at_peak = h.receptance(h.displacement_resonance().unwrap())?.phase();
    /// assert!((h.phase_at_resonance().unwrap() - at_peak).abs() < 1e-15);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn phase_at_resonance(&self) -> Option<T> {
        let (z, _) = self.ratio_and_frequency();
        let u = T::one() - T::lit(2.0) * z * z;
        // At r² = 1 − 2ζ²: 1/H ∝ (1 − r²) + 2iζr = 2ζ² + 2iζ√u.
        (u > T::zero()).then(|| -(u.sqrt()).atan2(z))
    }
}
