//! Frequency grids: linear and logarithmic, given in rad/s or Hz.

use crate::Real;
use crate::error::{Result, VibrationError, finite, positive};
#[cfg(doc)]
use crate::units::Hertz;
use crate::units::RadPerSec;

/// A list of angular frequencies (stored in **rad/s**, ascending) to sweep a response
/// over. Build it from either end given in rad/s (a plain number or [`RadPerSec`]) or in
/// Hz ([`Hertz`], converted by `ω = 2π f`); read it back in either unit.
///
/// # Examples
///
/// ```
/// use vibration::frequency::FrequencyGrid;
/// use vibration::units::Hertz;
///
/// let g = FrequencyGrid::logarithmic(0.1_f64, 100.0, 4)?; // rad/s, 4 points, 1 per decade
/// assert_eq!(g.len(), 4);
/// assert!((g.omega()[1] - 1.0).abs() < 1e-15 && g.omega()[3] == 100.0);
///
/// let h = FrequencyGrid::linear(Hertz(1.0_f64), Hertz(3.0), 3)?; // 1, 2, 3 Hz
/// let hz: Vec<f64> = h.hz().collect();
/// assert!((hz[1] - 2.0).abs() < 1e-15);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct FrequencyGrid<T> {
    omega: Vec<T>,
}

impl<T: Real> FrequencyGrid<T> {
    /// `n` evenly spaced frequencies from `from` to `to` inclusive (`n = 1` gives `[from]`).
    ///
    /// # Errors
    ///
    /// [`Empty`](VibrationError::Empty) for `n = 0`;
    /// [`NonFinite`](VibrationError::NonFinite) for a NaN or infinite end;
    /// [`Negative`](VibrationError::Negative) for `from < 0`;
    /// [`InvalidRange`](VibrationError::InvalidRange) for `to < from`, or `to = from`
    /// with `n > 1` (an empty range); [`TooLarge`](VibrationError::TooLarge) for more
    /// points than memory holds.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{frequency::FrequencyGrid, VibrationError};
    /// assert_eq!(FrequencyGrid::linear(0.0_f64, 2.0, 5)?.omega(), &[0.0, 0.5, 1.0, 1.5, 2.0]);
    /// assert!(matches!(
    ///     FrequencyGrid::linear(2.0_f64, 1.0, 5),
    ///     Err(VibrationError::InvalidRange { .. })
    /// ));
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn linear(
        from: impl Into<RadPerSec<T>>,
        to: impl Into<RadPerSec<T>>,
        n: usize,
    ) -> Result<Self> {
        let (a, b) = range(from.into().value(), to.into().value(), n)?;
        crate::error::non_negative("grid start", a)?;
        let last = T::lit((n.max(2) - 1) as f64);
        let mut omega = crate::numerics::alloc::with_capacity("frequency grid", n)?;
        omega.extend((0..n).map(|i| {
            if i + 1 == n && n > 1 {
                return b;
            }
            // a + (b − a)·i/(n − 1) written as a convex combination: no overflow of
            // b − a near the top of the range, exact ends.
            let w = T::lit(i as f64) / last;
            a * (T::one() - w) + b * w
        }));
        Ok(Self { omega })
    }

    /// `n` logarithmically spaced frequencies from `from` to `to` inclusive (a constant
    /// ratio between neighbours), the grid of a Bode plot.
    ///
    /// # Errors
    ///
    /// As [`linear`](Self::linear), and [`NonPositive`](VibrationError::NonPositive) for
    /// `from ≤ 0` (a logarithmic grid cannot reach 0).
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{frequency::FrequencyGrid, VibrationError};
    /// let g = FrequencyGrid::logarithmic(1.0_f64, 1000.0, 7)?;
    /// assert!((g.omega()[2] - 10.0).abs() < 1e-13);
    /// assert!(matches!(
    ///     FrequencyGrid::logarithmic(0.0_f64, 10.0, 3),
    ///     Err(VibrationError::NonPositive { .. })
    /// ));
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn logarithmic(
        from: impl Into<RadPerSec<T>>,
        to: impl Into<RadPerSec<T>>,
        n: usize,
    ) -> Result<Self> {
        let (a, b) = range(from.into().value(), to.into().value(), n)?;
        positive("grid start", a)?;
        let (la, lb) = (a.ln(), b.ln());
        let last = T::lit((n.max(2) - 1) as f64);
        let mut omega = crate::numerics::alloc::with_capacity("frequency grid", n)?;
        omega.extend((0..n).map(|i| {
            if i == 0 {
                a
            } else if i + 1 == n {
                b
            } else {
                let w = T::lit(i as f64) / last;
                (la * (T::one() - w) + lb * w).exp()
            }
        }));
        Ok(Self { omega })
    }

    /// A grid from given angular frequencies (rad/s), which must be finite, non-negative
    /// and strictly increasing.
    ///
    /// # Errors
    ///
    /// [`Empty`](VibrationError::Empty), [`NonFinite`](VibrationError::NonFinite),
    /// [`Negative`](VibrationError::Negative),
    /// [`UnsortedSamples`](VibrationError::UnsortedSamples).
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::frequency::FrequencyGrid;
    /// let g = FrequencyGrid::from_omegas(vec![1.0_f64, 2.0, 5.0])?;
    /// assert_eq!(g.len(), 3);
    /// assert!(FrequencyGrid::from_omegas(vec![2.0_f64, 1.0]).is_err());
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn from_omegas(omega: Vec<T>) -> Result<Self> {
        if omega.is_empty() {
            return Err(VibrationError::Empty {
                name: "frequency grid",
            });
        }
        for (i, &w) in omega.iter().enumerate() {
            crate::error::non_negative("omega", w)?;
            if i > 0 && w <= omega[i - 1] {
                return Err(VibrationError::UnsortedSamples {
                    index: i,
                    value: w.to_f64(),
                });
            }
        }
        Ok(Self { omega })
    }

    /// The angular frequencies in rad/s.
    pub fn omega(&self) -> &[T] {
        &self.omega
    }

    /// The frequencies in Hz, `f = ω/2π`.
    pub fn hz(&self) -> impl ExactSizeIterator<Item = T> + DoubleEndedIterator + Clone + '_ {
        self.omega.iter().map(|&w| RadPerSec(w).to_hz().value())
    }

    /// The number of frequencies.
    pub fn len(&self) -> usize {
        self.omega.len()
    }

    /// Always `false`: a grid has at least one frequency.
    pub fn is_empty(&self) -> bool {
        self.omega.is_empty()
    }
}

fn range<T: Real>(a: T, b: T, n: usize) -> Result<(T, T)> {
    if n == 0 {
        return Err(VibrationError::Empty {
            name: "frequency grid",
        });
    }
    let a = finite("grid start", a)?;
    let b = finite("grid end", b)?;
    if b < a || (b == a && n > 1) {
        return Err(VibrationError::InvalidRange {
            name: "frequency grid",
            from: a.to_f64(),
            to: b.to_f64(),
        });
    }
    Ok((a, b))
}
