//! A sampled table with linear interpolation.

use super::Forcing;
use crate::Real;
use crate::error::{Result, VibrationError, finite};

/// A sampled signal with linear interpolation between samples: a measured force, or an
/// earthquake accelerogram turned into the effective force `−m·a_g(t)`.
///
/// Between samples the value is interpolated linearly; before the first sample and after
/// the last one it is 0 (the record is silent outside its window). Lookup starts at the
/// sample a uniform spacing predicts and widens from there by doubling steps: O(1) for
/// uniformly spaced samples (as from [`uniform`](Self::uniform)), O(log n) at worst, no
/// allocation.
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

    /// The index of the first sample time after `t`, `times.partition_point(|&s| s <= t)`,
    /// searched from the index `(n − 1)(t − t₀)/(t_last − t₀)` that uniform spacing
    /// predicts, widening by doubling steps to a bracket, then bisecting it.
    fn locate(&self, t: T) -> usize {
        let ts = &self.times;
        let n = ts.len();
        let x = (t - ts[0]) / (ts[n - 1] - ts[0]) * T::lit((n - 1) as f64);
        // One sample (0/0), `t` before the record or NaN, or a span that overflows.
        if !(x >= T::zero() && x.finite()) {
            return ts.partition_point(|&s| s <= t);
        }
        let guess = (x.to_f64() as usize).min(n - 1);
        let mut step = 1;
        if ts[guess] <= t {
            // Every time up to `lo` is ≤ t.
            let mut lo = guess + 1;
            loop {
                let probe = lo + step - 1;
                if probe >= n {
                    return lo + ts[lo..].partition_point(|&s| s <= t);
                }
                if ts[probe] > t {
                    return lo + ts[lo..probe].partition_point(|&s| s <= t);
                }
                lo = probe + 1;
                step *= 2;
            }
        } else {
            // Every time from `hi` on is > t.
            let mut hi = guess;
            loop {
                if step > hi {
                    return ts[..hi].partition_point(|&s| s <= t);
                }
                let probe = hi - step;
                if ts[probe] <= t {
                    return probe + 1 + ts[probe + 1..hi].partition_point(|&s| s <= t);
                }
                hi = probe;
                step *= 2;
            }
        }
    }
}

impl<T: Real> Forcing<T> for Sampled<T> {
    /// The first sample time after `after` (the interpolant has a kink at every
    /// sample, and jumps to 0 at both ends of the record).
    fn next_discontinuity(&self, after: T) -> Option<T> {
        let i = self.times.partition_point(|&s| s <= after);
        self.times.get(i).copied()
    }

    /// The ends of the record where its value is not 0: the table is continuous at its
    /// interior samples (kinks) and drops to 0 outside `[t_first, t_last]`.
    fn next_jump(&self, after: T) -> Option<T> {
        let n = self.times.len();
        let ends = [
            (self.times[0], self.values[0]),
            (self.times[n - 1], self.values[n - 1]),
        ];
        ends.into_iter()
            .find(|&(t, v)| t > after && v != T::zero())
            .map(|(t, _)| t)
    }

    fn force(&self, t: T) -> T {
        let n = self.times.len();
        // `t` is NaN, or outside the record.
        if !(t >= self.times[0] && t <= self.times[n - 1]) {
            return T::zero();
        }
        // First index whose time is > t; 1 ≤ i ≤ n here.
        let i = self.locate(t);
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
    use crate::forcing::{Harmonic, Step};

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
    fn locate_is_the_partition_point() {
        let geometric: Vec<f64> = (0..300).map(|i| 1.05_f64.powi(i) - 1.0).collect();
        let clustered: Vec<f64> = (0..300)
            .map(|i| {
                if i < 290 {
                    i as f64 * 1e-6
                } else {
                    (i - 289) as f64
                }
            })
            .collect();
        let tables = [
            Sampled::uniform(0.0, 0.01, vec![1.0; 1000]).unwrap(),
            Sampled::uniform(-3.0, 0.37, vec![1.0; 7]).unwrap(),
            Sampled::new(geometric.clone(), vec![0.0; 300]).unwrap(),
            Sampled::new(geometric.iter().map(|t| -t).rev().collect(), vec![0.0; 300]).unwrap(),
            Sampled::new(clustered, vec![0.0; 300]).unwrap(),
            Sampled::new(vec![2.0], vec![1.0]).unwrap(),
            Sampled::new(vec![-f64::MAX, 0.0, f64::MAX], vec![0.0; 3]).unwrap(),
        ];
        for s in &tables {
            let ts = s.times();
            let (a, b) = (ts[0], ts[ts.len() - 1]);
            let mut probes: Vec<f64> = ts.to_vec();
            probes.extend(ts.iter().map(|&t| t.next_up()));
            probes.extend(ts.iter().map(|&t| t.next_down()));
            probes.extend((0..=997).map(|i| a + (b - a) * (i as f64 / 997.0)));
            for t in probes.into_iter().filter(|t| *t >= a && *t <= b) {
                assert_eq!(
                    s.locate(t),
                    ts.partition_point(|&x| x <= t),
                    "t = {t:e} in {a:e}..{b:e}"
                );
            }
        }
        let f32_table = Sampled::uniform(0.0_f32, 0.1, vec![1.0; 50]).unwrap();
        for i in 0..=490 {
            let t = i as f32 * 0.01;
            let ts = f32_table.times();
            assert_eq!(f32_table.locate(t), ts.partition_point(|&x| x <= t));
        }
    }

    #[test]
    fn shorthand_constructors_validate() {
        assert!(Harmonic::cosine(f64::NAN, 1.0).is_err());
        assert!(Harmonic::sine(1.0, -1.0).is_err());
        assert!(Step::constant(f32::INFINITY).is_err());
    }
}
