//! A uniformly sampled ground acceleration (an accelerogram).

use crate::Real;
use crate::error::{Result, VibrationError, finite, positive};
use crate::forcing::{Forcing, Sampled};

/// A ground acceleration `a_g(t)` (m/s²) sampled at `t_k = k·dt`, `k = 0 … N−1`, and
/// **piecewise linear between the samples** (first-order hold): the input definition
/// of every response spectrum in this crate, and the one the exact
/// [`NigamJennings`](super::NigamJennings) stepping integrates without error.
///
/// The samples are kept as a uniformly sampled [`Sampled`] table
/// ([`as_sampled`](Self::as_sampled), [`Sampled::from`]), and the record is a
/// [`Forcing`]: `a_g(t)` at any `t`, linear between the samples and 0 outside
/// `[0, (N−1)·dt]`, with every sample declared as a
/// [`next_discontinuity`](Forcing::next_discontinuity) (a kink of the hold). So the
/// same value drives the spectra and every integrator, through
/// [`Influence::ground_acceleration`](crate::forcing::Influence::ground_acceleration)
/// (`f = −M ι a_g(t)`) or any other load wrapper.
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
/// assert_eq!(g.integrate_velocity(), vec![0.0, 0.5, 1.0, 1.5, 2.0]);
/// assert_eq!(g.peak_displacement(), 2.0);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
///
/// One record for the spectrum and for a time integration: the oscillator of the
/// spectral ordinate `T = 0.5 s`, `ζ = 5 %` (`m = 1`, `u'' + 2ζω u' + ω² u = −a_g`),
/// stepped exactly with a first-order hold, gives the [`response_history`] at every
/// sample.
///
/// [`response_history`]: super::response_history
///
/// ```
/// use vibration::forcing::{Forcing, Influence};
/// use vibration::integrate::{Output, Simulation, StateTransition};
/// use vibration::structures::{response_history, GroundMotion, PeakSearch};
/// use vibration::MassSpringDamper;
///
/// let dt = 0.01_f64;
/// let a: Vec<f64> = (0..400).map(|k| 2.0 * (9.0 * k as f64 * dt).sin()).collect();
/// let g = GroundMotion::new(dt, a)?;
/// assert_eq!(g.force(0.015), 0.5 * (g.samples()[1] + g.samples()[2])); // between samples
///
/// let (period, zeta) = (0.5, 0.05);
/// let w = std::f64::consts::TAU / period;
/// let s = MassSpringDamper::new(1.0, 2.0 * zeta * w, w * w)?;
/// let load = Influence::ground_acceleration(&s, &[1.0], &g)?; // −m a_g(t)
/// let run = Simulation::new(&s, &load)
///     .span(0.0, g.duration())?
///     .run(&StateTransition::first_order_hold().with_step(dt), Output::steps())?;
/// let h = response_history(&g, period, zeta, PeakSearch::Samples)?;
/// let peak = h.displacement.iter().fold(0.0_f64, |m, u| m.max(u.abs()));
/// assert_eq!(run.displacements().len(), h.displacement.len());
/// for (x, u) in run.displacements().iter().zip(&h.displacement) {
///     assert!((x - u).abs() < 1e-12 * peak);
/// }
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct GroundMotion<T> {
    dt: T,
    /// The samples at `k·dt` (`Sampled::uniform` from 0).
    record: Sampled<T>,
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
    /// `(N−1)·dt` is not representable;
    /// [`UnsortedSamples`](VibrationError::UnsortedSamples) if two sample times `k·dt`
    /// round to the same value (more than 2²⁴ samples in `f32`).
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
        crate::error::representable("record duration", dt * T::lit((samples.len() - 1) as f64))?;
        let record = Sampled::uniform(T::zero(), dt, samples)?;
        Ok(Self { dt, record })
    }

    /// The sample interval (s).
    pub fn dt(&self) -> T {
        self.dt
    }

    /// The samples `a_g(t_k)` (m/s²).
    pub fn samples(&self) -> &[T] {
        self.record.values()
    }

    /// The record as a sampled table: times `k·dt` (s), values `a_g(t_k)` (m/s²).
    ///
    /// ```
    /// use vibration::forcing::Sampled;
    /// use vibration::structures::GroundMotion;
    /// let g = GroundMotion::new(0.5_f64, vec![0.0, 1.0, -1.0])?;
    /// assert_eq!(g.as_sampled().times(), &[0.0, 0.5, 1.0]);
    /// assert_eq!(g.as_sampled(), &Sampled::uniform(0.0, 0.5, vec![0.0, 1.0, -1.0])?);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn as_sampled(&self) -> &Sampled<T> {
        &self.record
    }

    /// The number of samples N.
    pub fn len(&self) -> usize {
        self.samples().len()
    }

    /// Always `false`: a record has at least one sample.
    pub fn is_empty(&self) -> bool {
        false
    }

    /// The duration `(N−1)·dt` (s).
    pub fn duration(&self) -> T {
        self.record.duration()
    }

    /// The sample times `t_k = k·dt` (s).
    pub fn times(&self) -> &[T] {
        self.record.times()
    }

    /// The peak ground acceleration `max_k |a_g(t_k)|` (PGA, m/s²); with the
    /// first-order hold this is also the peak over all t.
    pub fn peak_acceleration(&self) -> T {
        self.samples().iter().fold(T::zero(), |m, a| m.max(a.abs()))
    }

    /// Integrates the record once: the ground velocity at the samples (m/s), from rest,
    /// exact for the hold. Computed (and allocated) on every call.
    ///
    /// ```
    /// use vibration::structures::GroundMotion;
    /// let g = GroundMotion::new(1.0_f64, vec![0.0, 2.0, 0.0])?;
    /// assert_eq!(g.integrate_velocity(), vec![0.0, 1.0, 2.0]);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn integrate_velocity(&self) -> Vec<T> {
        self.integrate().0
    }

    /// Integrates the record twice: the ground displacement at the samples (m), from
    /// rest, exact for the hold. Computed (and allocated) on every call.
    ///
    /// ```
    /// use vibration::structures::GroundMotion;
    /// let g = GroundMotion::new(1.0_f64, vec![0.0, 6.0])?; // a = 6t: d = t³
    /// assert_eq!(g.integrate_displacement(), vec![0.0, 1.0]);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn integrate_displacement(&self) -> Vec<T> {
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
        let n = self.len();
        let h = self.dt;
        let (mut v, mut d) = (Vec::with_capacity(n), Vec::with_capacity(n));
        let (mut vk, mut dk) = (T::zero(), T::zero());
        v.push(vk);
        d.push(dk);
        for w in self.samples().windows(2) {
            let (a0, a1) = (w[0], w[1]);
            dk += h * vk + h * h * (T::lit(2.0) * a0 + a1) / T::lit(6.0);
            vk += h * (a0 + a1) * T::lit(0.5);
            v.push(vk);
            d.push(dk);
        }
        (v, d)
    }
}

/// `a_g(t)` (m/s²), linear between the samples and 0 outside the record, as the
/// [`Sampled`] table it is kept as.
impl<T: Real> Forcing<T> for GroundMotion<T> {
    /// ```
    /// use vibration::forcing::Forcing;
    /// use vibration::structures::GroundMotion;
    /// let g = GroundMotion::new(0.1_f64, vec![0.0, 2.0, -2.0])?;
    /// assert!((g.force(0.05) - 1.0).abs() < 1e-15);
    /// assert_eq!(g.force(0.2), -2.0);
    /// assert_eq!(g.force(0.3), 0.0); // after the record
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    #[inline]
    fn force(&self, t: T) -> T {
        self.record.force(t)
    }

    /// The next sample time after `after`, as the [`Sampled`] table declares it.
    ///
    /// ```
    /// use vibration::forcing::Forcing;
    /// use vibration::structures::GroundMotion;
    /// let g = GroundMotion::new(0.5_f64, vec![0.0, 1.0, 0.0])?;
    /// assert_eq!(g.next_discontinuity(0.2), Some(0.5));
    /// assert_eq!(g.next_discontinuity(1.0), None);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn next_discontinuity(&self, after: T) -> Option<T> {
        self.record.next_discontinuity(after)
    }

    /// The ends of the record where it is not 0 (its samples are kinks).
    ///
    /// ```
    /// use vibration::forcing::Forcing;
    /// use vibration::structures::GroundMotion;
    /// let g = GroundMotion::new(0.5_f64, vec![0.0, 1.0, 2.0])?;
    /// assert_eq!(g.next_jump(0.0), Some(1.0)); // it ends at 2 m/s²
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn next_jump(&self, after: T) -> Option<T> {
        self.record.next_jump(after)
    }
}

impl<T> From<GroundMotion<T>> for Sampled<T> {
    /// The record's table: times `k·dt` (s), values `a_g(t_k)` (m/s²).
    fn from(g: GroundMotion<T>) -> Self {
        g.record
    }
}
