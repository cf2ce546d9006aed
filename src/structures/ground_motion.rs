//! A uniformly sampled ground acceleration (an accelerogram).

use crate::Real;
use crate::error::{Result, VibrationError, finite, positive};

/// A ground acceleration `a_g(t)` (m/s²) sampled at `t_k = k·dt`, `k = 0 … N−1`, and
/// **piecewise linear between the samples** (first-order hold): the input definition
/// of every response spectrum in this crate, and the one the exact
/// [`NigamJennings`](super::NigamJennings) stepping integrates without error.
///
/// The ground velocity and displacement from rest follow from the same hold, exactly:
///
/// ```text
/// v_g(t_{k+1}) = v_g(t_k) + dt (a_k + a_{k+1})/2
/// d_g(t_{k+1}) = d_g(t_k) + dt v_g(t_k) + dt² (2a_k + a_{k+1})/6
/// ```
///
/// # Examples
///
/// ```
/// use vibration::structures::GroundMotion;
///
/// // A constant 1 m/s² for 2 s: v = t, d = t²/2, exactly at the samples.
/// let g = GroundMotion::new(0.5_f64, vec![1.0; 5])?;
/// assert_eq!(g.duration(), 2.0);
/// assert_eq!(g.peak_acceleration(), 1.0);
/// assert_eq!(g.velocity(), vec![0.0, 0.5, 1.0, 1.5, 2.0]);
/// assert_eq!(g.peak_displacement(), 2.0);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct GroundMotion<T> {
    dt: T,
    samples: Vec<T>,
}

impl<T: Real> GroundMotion<T> {
    /// A record from its sample interval `dt` (s) and its samples (m/s²), the first at
    /// t = 0.
    ///
    /// # Errors
    ///
    /// [`NonPositive`](VibrationError::NonPositive) or
    /// [`NonFinite`](VibrationError::NonFinite) for a bad `dt`;
    /// [`Empty`](VibrationError::Empty) for no samples;
    /// [`NonFinite`](VibrationError::NonFinite) (`name: "ground acceleration"`) for a NaN
    /// or infinite sample; [`Overflow`](VibrationError::Overflow) if the duration
    /// `(N−1)·dt` is not representable.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::structures::GroundMotion;
    /// use vibration::VibrationError;
    /// assert!(matches!(
    ///     GroundMotion::new(0.01_f64, vec![]),
    ///     Err(VibrationError::Empty { name: "ground acceleration" })
    /// ));
    /// assert!(matches!(
    ///     GroundMotion::new(0.01_f64, vec![0.0, f64::NAN]),
    ///     Err(VibrationError::NonFinite { name: "ground acceleration", .. })
    /// ));
    /// ```
    pub fn new(dt: T, samples: Vec<T>) -> Result<Self> {
        let dt = positive("dt", dt)?;
        if samples.is_empty() {
            return Err(VibrationError::Empty {
                name: "ground acceleration",
            });
        }
        for &a in &samples {
            finite("ground acceleration", a)?;
        }
        let g = Self { dt, samples };
        crate::error::representable("record duration", g.duration())?;
        Ok(g)
    }

    /// The sample interval (s).
    pub fn dt(&self) -> T {
        self.dt
    }

    /// The samples `a_g(t_k)` (m/s²).
    pub fn samples(&self) -> &[T] {
        &self.samples
    }

    /// The number of samples N.
    pub fn len(&self) -> usize {
        self.samples.len()
    }

    /// Always `false`: a record has at least one sample.
    pub fn is_empty(&self) -> bool {
        false
    }

    /// The duration `(N−1)·dt` (s).
    pub fn duration(&self) -> T {
        self.dt * T::lit((self.samples.len() - 1) as f64)
    }

    /// The sample times `t_k = k·dt` (s).
    pub fn times(&self) -> Vec<T> {
        (0..self.samples.len())
            .map(|k| self.dt * T::lit(k as f64))
            .collect()
    }

    /// The peak ground acceleration `max_k |a_g(t_k)|` (PGA, m/s²); with the
    /// first-order hold this is also the peak over all t.
    pub fn peak_acceleration(&self) -> T {
        self.samples.iter().fold(T::zero(), |m, a| m.max(a.abs()))
    }

    /// The ground velocity at the samples (m/s), from rest, exact for the hold.
    ///
    /// ```
    /// use vibration::structures::GroundMotion;
    /// let g = GroundMotion::new(1.0_f64, vec![0.0, 2.0, 0.0])?;
    /// assert_eq!(g.velocity(), vec![0.0, 1.0, 2.0]);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn velocity(&self) -> Vec<T> {
        self.integrate().0
    }

    /// The ground displacement at the samples (m), from rest, exact for the hold.
    ///
    /// ```
    /// use vibration::structures::GroundMotion;
    /// let g = GroundMotion::new(1.0_f64, vec![0.0, 6.0])?; // a = 6t: d = t³
    /// assert_eq!(g.displacement(), vec![0.0, 1.0]);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn displacement(&self) -> Vec<T> {
        self.integrate().1
    }

    /// The peak ground displacement `max_k |d_g(t_k)|` (PGD, m) over the samples.
    pub fn peak_displacement(&self) -> T {
        self.integrate()
            .1
            .iter()
            .fold(T::zero(), |m, d| m.max(d.abs()))
    }

    fn integrate(&self) -> (Vec<T>, Vec<T>) {
        let n = self.samples.len();
        let h = self.dt;
        let (mut v, mut d) = (Vec::with_capacity(n), Vec::with_capacity(n));
        let (mut vk, mut dk) = (T::zero(), T::zero());
        v.push(vk);
        d.push(dk);
        for w in self.samples.windows(2) {
            let (a0, a1) = (w[0], w[1]);
            dk += h * vk + h * h * (T::lit(2.0) * a0 + a1) / T::lit(6.0);
            vk += h * (a0 + a1) * T::lit(0.5);
            v.push(vk);
            d.push(dk);
        }
        (v, d)
    }
}
