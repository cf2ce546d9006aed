//! Peaks of an FRF entry `|H_ij(ω)|` in a frequency range, with their half-power bands.

use super::{FrequencyGrid, Frf, HalfPower, Polar};
use crate::Real;
use crate::error::Result;
use crate::numerics::roots::{boundary, golden_max};
use crate::units::RadPerSec;

/// A peak of `|H_ij(ω)|`: its frequency, height and half-power (−3 dB) band.
///
/// # Examples
///
/// See [`Frf::peaks`].
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct Peak<T> {
    /// The frequency of the maximum (rad/s).
    pub omega: RadPerSec<T>,
    /// `|H_ij|` at the maximum.
    pub magnitude: T,
    /// Where `|H_ij|` first falls to `magnitude/√2` on either side (rad/s): an edge is
    /// `None` if it does not before the neighbouring minimum (overlapping modes) or the
    /// end of the range.
    pub half_power: HalfPower<T>,
}

impl<T: Real> Frf<T> {
    /// Every local maximum of `|H_ij(ω)|` in `[from, to]` (rad/s or a unit type, `from > 0`),
    /// ascending in frequency: located on a logarithmic grid of `points` frequencies,
    /// each refined by golden-section search to a relative width of 1e-12 (of ω, on
    /// `ln ω`), and its half-power edges by bisection to the same width. A peak at an end
    /// of the range is reported only if it is a maximum inside.
    ///
    /// The grid must resolve the peaks: two modes closer than the grid spacing merge into
    /// one. Light damping needs more points (the width of a peak is about `2ζω`).
    ///
    /// # Errors
    ///
    /// As [`FrequencyGrid::logarithmic`] and [`entry`](Self::entry) (an undamped system
    /// hits `UndampedResonance` if a grid point lands on a natural frequency).
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{frequency::Frf, ChainLink, MdofSystem, SecondOrderSystem};
    /// // Two masses on two springs, 1 % stiffness-proportional damping.
    /// let sys = MdofSystem::chain(&[
    ///     ChainLink { mass: 1.0_f64, stiffness: 1000.0, damping: 0.0 },
    ///     ChainLink { mass: 1.0, stiffness: 1000.0, damping: 0.0 },
    /// ])?
    /// .with_rayleigh_damping(0.0, 2e-4)?;
    /// let frf = Frf::new(&sys)?;
    /// let peaks = frf.peaks(1, 1, 1.0, 200.0, 400)?;
    /// let w = sys.natural_frequencies()?;
    /// assert_eq!(peaks.len(), 2);
    /// for (p, wn) in peaks.iter().zip(&w) {
    ///     assert!((p.omega.value() / wn.value() - 1.0).abs() < 1e-3); // light damping
    ///     assert!(p.half_power.bandwidth().is_some());
    /// }
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn peaks(
        &self,
        i: usize,
        j: usize,
        from: impl Into<RadPerSec<T>>,
        to: impl Into<RadPerSec<T>>,
        points: usize,
    ) -> Result<Vec<Peak<T>>> {
        let grid = FrequencyGrid::logarithmic(from, to, points.max(3))?;
        let w = grid.omega();
        let mut mag = Vec::with_capacity(w.len());
        for &wk in w {
            mag.push(self.entry(i, j, wk)?.magnitude());
        }
        // |H| as a function of s = ln ω, for the 1-D searches.
        let f = |s: T| -> Result<T> { Ok(self.entry(i, j, s.exp())?.magnitude()) };
        let mut peaks = Vec::new();
        for k in 1..w.len() - 1 {
            if !(mag[k] >= mag[k - 1] && mag[k] > mag[k + 1]) {
                continue;
            }
            let (s, peak) = golden_max(&f, w[k - 1].ln(), w[k + 1].ln())?;
            let level = peak / T::lit(2.0).sqrt();
            // Lower edge: walk down the grid to the previous local minimum.
            let mut lower = None;
            let mut m = k;
            while m > 0 && mag[m - 1] <= mag[m] {
                m -= 1;
                if mag[m] < level {
                    lower = Some(RadPerSec(crossing(&f, w[m].ln(), s, level)?.exp()));
                    break;
                }
            }
            let mut upper = None;
            let mut m = k;
            while m + 1 < w.len() && mag[m + 1] <= mag[m] {
                m += 1;
                if mag[m] < level {
                    upper = Some(RadPerSec(crossing(&f, s, w[m].ln(), level)?.exp()));
                    break;
                }
            }
            peaks.push(Peak {
                omega: RadPerSec(s.exp()),
                magnitude: peak,
                half_power: HalfPower { lower, upper },
            });
        }
        Ok(peaks)
    }
}

/// The crossing of `f = level` in `[a, b]` where `f − level` changes sign, to adjacent
/// floats.
fn crossing<T: Real>(f: &impl Fn(T) -> Result<T>, a: T, b: T, level: T) -> Result<T> {
    let below = f(a)? < level;
    boundary(a, b, |x| Ok((f(x)? < level) == below))
}
