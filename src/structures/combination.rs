//! Modal combination of peak responses: SRSS and CQC.
//!
//! A response spectrum gives the peak of each mode; the modes peak at different times, so
//! the peak of their sum is estimated from the modal peaks `Rᵢ` (signed: participation
//! times shape times spectral value, in any unit, the same for every mode):
//!
//! ```text
//! SRSS:  R = √(Σᵢ Rᵢ²)
//! CQC:   R = √(Σᵢ Σⱼ ρᵢⱼ Rᵢ Rⱼ)
//! ```
//!
//! SRSS assumes the modes uncorrelated and overestimates or underestimates when natural
//! frequencies are close (a tuned mass damper, a symmetric building); CQC uses the
//! Der Kiureghian (1981) correlation of white-noise responses,
//!
//! ```text
//! ρᵢⱼ = 8√(ζᵢζⱼ) (ζᵢ + r ζⱼ) r^{3/2} / ((1 − r²)² + 4ζᵢζⱼ r (1 + r²) + 4(ζᵢ² + ζⱼ²) r²),
//! r = ωⱼ/ωᵢ,
//! ```
//!
//! which for equal damping is `8ζ²(1 + r) r^{3/2} / ((1 − r²)² + 4ζ² r (1 + r)²)`.
//!
//! The functions take plain slices (modal peaks, natural frequencies, damping ratios),
//! so any modal analysis can feed them.

use crate::Real;
use crate::error::{Result, VibrationError, finite, non_negative, positive};
use crate::units::RadPerSec;

/// The square root of the sum of squares `√(Σ Rᵢ²)` of modal peak values, computed
/// without overflow or underflow for any finite input.
///
/// # Errors
///
/// [`Empty`](VibrationError::Empty) for no values; [`NonFinite`](VibrationError::NonFinite)
/// (`"modal peak"`) for a NaN or infinite value; [`Overflow`](VibrationError::Overflow)
/// if the result is not representable.
///
/// # Examples
///
/// ```
/// use vibration::structures::srss;
/// assert_eq!(srss(&[3.0_f64, -4.0])?, 5.0);
/// let big = srss(&[3e200_f64, 4e200])?; // no overflow in the squares
/// assert!((big / 5e200 - 1.0).abs() < 1e-15);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
pub fn srss<T: Real>(peaks: &[T]) -> Result<T> {
    if peaks.is_empty() {
        return Err(VibrationError::Empty {
            name: "modal peaks",
        });
    }
    let scale = max_abs_finite(peaks)?;
    if scale == T::zero() {
        return Ok(T::zero());
    }
    let s = peaks.iter().fold(T::zero(), |s, &r| {
        let x = r / scale;
        s + x * x
    });
    crate::error::representable("SRSS combination", s.sqrt() * scale)
}

/// The Der Kiureghian CQC correlation coefficient `ρᵢⱼ` of mode `i` (natural frequency
/// `omega_i`, damping ratio `zeta_i`) and mode `j` (`omega_j`, `zeta_j`): each mode's
/// pair together, frequency first, as in [`Rayleigh::fit`](crate::modal::Rayleigh::fit).
/// The frequencies are plain numbers in **rad/s**, [`RadPerSec`] or
/// [`Hertz`](crate::units::Hertz); only their ratio matters.
///
/// ```text
/// ρᵢⱼ = 8√(ζᵢζⱼ) (ζᵢ + r ζⱼ) r^{3/2} / ((1 − r²)² + 4ζᵢζⱼ r (1 + r²) + 4(ζᵢ² + ζⱼ²) r²),
/// r = ωⱼ/ωᵢ    (equal damping: 8ζ²(1 + r) r^{3/2} / ((1 − r²)² + 4ζ² r (1 + r)²))
/// ```
///
/// `ρ = 1` for equal frequencies and equal damping (also undamped), `0 ≤ ρ ≤ 1`,
/// symmetric in `i, j`.
///
/// # Errors
///
/// [`NonPositive`](VibrationError::NonPositive) or
/// [`NonFinite`](VibrationError::NonFinite) for a frequency; [`Negative`](VibrationError::Negative)
/// or `NonFinite` for a damping ratio.
///
/// # Examples
///
/// ```
/// use vibration::structures::cqc_correlation;
/// // 5 % damping, frequencies 10 % apart: strongly correlated.
/// let rho = cqc_correlation(10.0_f64, 0.05, 11.0, 0.05)?; // (ωᵢ, ζᵢ), (ωⱼ, ζⱼ)
/// let r = 1.1_f64;
/// let z = 0.05_f64;
/// let equal = 8.0 * z * z * (1.0 + r) * r.powf(1.5)
///     / ((1.0 - r * r).powi(2) + 4.0 * z * z * r * (1.0 + r).powi(2));
/// assert!((rho - equal).abs() < 1e-15);
/// assert!(rho > 0.5 && rho < 1.0);
/// // Well-separated modes hardly correlate.
/// assert!(cqc_correlation(10.0_f64, 0.05, 30.0, 0.05)? < 0.01);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
pub fn cqc_correlation<T: Real>(
    omega_i: impl Into<RadPerSec<T>>,
    zeta_i: T,
    omega_j: impl Into<RadPerSec<T>>,
    zeta_j: T,
) -> Result<T> {
    let wi = positive("natural frequency", omega_i.into().value())?;
    let wj = positive("natural frequency", omega_j.into().value())?;
    let zi = non_negative("damping ratio", zeta_i)?;
    let zj = non_negative("damping ratio", zeta_j)?;
    Ok(correlation(wi, wj, zi, zj))
}

/// `ρᵢⱼ` for validated input; evaluated with `r ≤ 1` (swapping the modes, the formula is
/// symmetric) so nothing overflows, and `(1 − r²)` as `(1 − r)(1 + r)`.
fn correlation<T: Real>(wi: T, wj: T, zi: T, zj: T) -> T {
    let (wi, wj, zi, zj) = if wj <= wi {
        (wi, wj, zi, zj)
    } else {
        (wj, wi, zj, zi)
    };
    let r = wj / wi;
    if r == T::one() && zi == zj {
        return T::one();
    }
    let four = T::lit(4.0);
    let d = (T::one() - r) * (T::one() + r);
    let num = T::lit(8.0) * (zi * zj).sqrt() * (zi + r * zj) * r * r.sqrt();
    let den = d * d + four * zi * zj * r * (T::one() + r * r) + four * (zi * zi + zj * zj) * r * r;
    if den == T::zero() {
        // Only possible for r = 1 with both ratios 0 (handled above) or underflow.
        return T::zero();
    }
    (num / den).min(T::one())
}

/// The complete quadratic combination `√(Σᵢ Σⱼ ρᵢⱼ Rᵢ Rⱼ)` of signed modal peaks `peaks`,
/// with natural frequencies `omegas` (plain numbers in rad/s, or [`RadPerSec`] values
/// as returned by `natural_frequencies()`) and damping ratios `damping_ratios`, one of
/// each per mode, and [`cqc_correlation`] as `ρᵢⱼ`. For well-separated modes it tends
/// to [`srss`]; for two identical modes it is `|R₁ + R₂|`.
///
/// # Errors
///
/// [`Empty`](VibrationError::Empty) for no modes;
/// [`LengthMismatch`](VibrationError::LengthMismatch) (`"natural frequencies"`,
/// `"damping ratios"`) if the slices differ in length; as [`srss`] and
/// [`cqc_correlation`] for bad values.
///
/// # Examples
///
/// ```
/// use vibration::structures::{cqc, srss};
/// let (peaks, zeta) = ([1.0_f64, -0.8], [0.05, 0.05]);
/// // Far apart: CQC ≈ SRSS.
/// let far = cqc(&peaks, &[1.0, 10.0], &zeta)?;
/// assert!((far / srss(&peaks)? - 1.0).abs() < 1e-3);
/// // Coincident: the peaks add algebraically.
/// let same = cqc(&peaks, &[5.0, 5.0], &zeta)?;
/// assert!((same - 0.2).abs() < 1e-15);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
pub fn cqc<T: Real, W: Into<RadPerSec<T>> + Copy>(
    peaks: &[T],
    omegas: &[W],
    damping_ratios: &[T],
) -> Result<T> {
    let n = peaks.len();
    if n == 0 {
        return Err(VibrationError::Empty {
            name: "modal peaks",
        });
    }
    for (name, len) in [
        ("natural frequencies", omegas.len()),
        ("damping ratios", damping_ratios.len()),
    ] {
        if len != n {
            return Err(VibrationError::LengthMismatch {
                name,
                left: n,
                right: len,
            });
        }
    }
    let scale = max_abs_finite(peaks)?;
    let w: Vec<T> = omegas
        .iter()
        .map(|&w| positive("natural frequency", w.into().value()))
        .collect::<Result<_>>()?;
    for &z in damping_ratios {
        non_negative("damping ratio", z)?;
    }
    if scale == T::zero() {
        return Ok(T::zero());
    }
    let mut s = T::zero();
    for i in 0..n {
        let ri = peaks[i] / scale;
        s += ri * ri;
        for j in i + 1..n {
            let rho = correlation(w[i], w[j], damping_ratios[i], damping_ratios[j]);
            s += T::lit(2.0) * rho * ri * (peaks[j] / scale);
        }
    }
    crate::error::representable("CQC combination", s.max(T::zero()).sqrt() * scale)
}

fn max_abs_finite<T: Real>(peaks: &[T]) -> Result<T> {
    let mut m = T::zero();
    for &r in peaks {
        m = m.max(finite("modal peak", r)?.abs());
    }
    Ok(m)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn correlation_properties() {
        for &(a, b, za, zb) in &[
            (1.0, 2.0, 0.05, 0.02),
            (3.0, 3.3, 0.0, 0.1),
            (1.0, 1.0, 0.02, 0.08),
            (1e-3, 1e3, 0.5, 0.5),
        ] {
            let r1: f64 = cqc_correlation(a, za, b, zb).unwrap();
            let r2 = cqc_correlation(b, zb, a, za).unwrap();
            assert!((r1 - r2).abs() <= 1e-15 * r1.max(1e-300), "{a} {b}");
            assert!((0.0..=1.0).contains(&r1));
        }
        assert_eq!(cqc_correlation(2.0, 0.0, 2.0, 0.0).unwrap(), 1.0);
        assert_eq!(cqc_correlation(2.0, 0.0, 3.0, 0.0).unwrap(), 0.0);
        assert!(cqc_correlation(0.0, 0.0, 3.0, 0.0).is_err());
        assert!(cqc(&[1.0], &[1.0, 2.0], &[0.05]).is_err());
        assert!(cqc(&[1.0, 2.0], &[1.0, 2.0], &[0.05]).is_err());
        assert!(srss::<f64>(&[]).is_err());
    }
}
