//! An adaptive method: an embedded pair with its tolerances, step bounds and budget.

use crate::Real;
use crate::error::{Result, VibrationError};

/// An adaptive embedded Runge–Kutta method: the pair `P` (the explicit
/// [`Dopri5`](super::Dopri5) or [`Dop853`](super::Dop853), or the implicit
/// [`Esdirk436`](super::Esdirk436)) with the settings every pair shares: relative and
/// absolute tolerances (scalar or one per component), step bounds, an initial step and
/// a step budget. (The builders take any `P`; only the crate's pairs run.)
///
/// Use it through its names, [`DormandPrince54`](super::DormandPrince54),
/// [`DormandPrince853`](super::DormandPrince853) and [`Esdirk43`](super::Esdirk43), and
/// run it with [`Simulation::run`](super::Simulation::run).
///
/// The error of a step is measured against `scᵢ = atolᵢ + rtol · max(|yᵢ|, |ŷᵢ|)` over all
/// `2n` components (the `n` displacements, then the `n` velocities) of the start `y` and
/// the end `ŷ` of the step; a step is accepted when its scaled RMS error is ≤ 1.
///
/// # Examples
///
/// The same settings, either pair:
///
/// ```
/// use vibration::integrate::{DormandPrince54, DormandPrince853, Output, Simulation};
/// use vibration::prelude::*;
/// let s = MassSpringDamper::new(1.0, 0.4, 25.0)?;
/// let f = Harmonic::cosine(2.0, 4.5)?;
/// let exact = s.harmonic_response(f, 0.1, 0.0)?.at(20.0)?.x;
/// let mut sim = Simulation::new(&s, &f).initial(0.1, 0.0).span(0.0, 20.0)?;
/// let a = sim.run(&DormandPrince54::new(1e-10, 1e-10)?.with_max_steps(10_000), Output::steps())?;
/// let b = sim.run(&DormandPrince853::new(1e-10, 1e-10)?.with_max_steps(10_000), Output::steps())?;
/// assert!((a.last().unwrap().x - exact).abs() < 1e-9 && (b.last().unwrap().x - exact).abs() < 1e-9);
/// assert!(b.stats().steps < a.stats().steps / 2); // eighth order: far longer steps
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Adaptive<T, P> {
    pub(super) rtol: T,
    pub(super) atol: T,
    pub(super) atol_components: Option<Vec<T>>,
    pub(super) h_min: T,
    pub(super) h_max: T,
    pub(super) h_initial: Option<T>,
    pub(super) max_steps: usize,
    pub(super) pair: P,
}

fn tolerance<T: Real>(name: &'static str, value: T) -> Result<T> {
    if value.finite() && value > T::zero() {
        Ok(value)
    } else {
        Err(VibrationError::InvalidTolerance {
            name,
            value: value.to_f64(),
        })
    }
}

impl<T: Real, P: Default> Adaptive<T, P> {
    /// With relative tolerance `rtol` and absolute tolerance `atol` (in the units of
    /// each coordinate and velocity), no minimum step, no maximum step, an automatic
    /// initial step and a budget of 10⁷ steps.
    ///
    /// # Errors
    ///
    /// [`InvalidTolerance`](VibrationError::InvalidTolerance) for a tolerance ≤ 0, NaN
    /// or infinite, and for `rtol < 10 ε` of `T` (2.2e-15 in f64, 1.2e-6 in f32): no
    /// step meets a relative error below the rounding of the sum that forms it, and the
    /// run would grind through rejected steps to the budget.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{integrate::{DormandPrince54, DormandPrince853}, VibrationError};
    /// assert!(DormandPrince54::new(1e-8_f64, 1e-8).is_ok());
    /// assert!(DormandPrince853::new(1e-10_f32, 1e-6).is_err()); // below f32's rounding
    /// assert_eq!(
    ///     DormandPrince54::new(0.0_f64, 1e-8),
    ///     Err(VibrationError::InvalidTolerance { name: "rtol", value: 0.0 })
    /// );
    /// assert!(matches!(
    ///     DormandPrince853::new(1e-4_f32, f32::NAN),
    ///     Err(VibrationError::InvalidTolerance { name: "atol", value }) if value.is_nan()
    /// ));
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn new(rtol: T, atol: T) -> Result<Self> {
        let rtol = tolerance("rtol", rtol)?;
        if rtol < T::lit(10.0) * T::epsilon() {
            return Err(VibrationError::InvalidTolerance {
                name: "rtol",
                value: rtol.to_f64(),
            });
        }
        Ok(Self {
            rtol,
            atol: tolerance("atol", atol)?,
            atol_components: None,
            h_min: T::zero(),
            h_max: T::lit(f64::INFINITY),
            h_initial: None,
            max_steps: 10_000_000,
            pair: P::default(),
        })
    }

    /// Returns a copy with one absolute tolerance per component: the `n` displacements
    /// first, then the `n` velocities (`2n` entries).
    ///
    /// # Errors
    ///
    /// [`InvalidTolerance`](VibrationError::InvalidTolerance) for an entry ≤ 0 or NaN
    /// (a run reports [`StateSize`](VibrationError::StateSize) if there are not `2n`).
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::integrate::{DormandPrince54, DormandPrince853};
    /// let dp = DormandPrince54::new(1e-8_f64, 1e-8)?.with_component_atol(vec![1e-10, 1e-6])?;
    /// assert!(DormandPrince54::new(1e-8_f64, 1e-8)?.with_component_atol(vec![-1.0]).is_err());
    /// assert!(DormandPrince853::new(1e-8_f64, 1e-8)?.with_component_atol(vec![0.0]).is_err());
    /// # let _ = dp;
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn with_component_atol(mut self, atol: Vec<T>) -> Result<Self> {
        for &a in &atol {
            tolerance("atol", a)?;
        }
        self.atol_components = Some(atol);
        Ok(self)
    }

    /// Returns a copy with step bounds: a step below `h_min` (s, ≥ 0) is an error,
    /// none exceeds `h_max` (s, > 0).
    ///
    /// # Errors
    ///
    /// [`InvalidStep`](VibrationError::InvalidStep) for a negative or NaN `h_min`, or
    /// an `h_max` that is not positive or below `h_min`.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::integrate::{DormandPrince54, DormandPrince853};
    /// assert!(DormandPrince54::new(1e-8_f64, 1e-8)?.with_step_bounds(1e-9, 0.1).is_ok());
    /// assert!(DormandPrince54::new(1e-8_f64, 1e-8)?.with_step_bounds(0.2, 0.1).is_err());
    /// assert!(DormandPrince853::new(1e-8_f64, 1e-8)?.with_step_bounds(f64::NAN, 0.1).is_err());
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn with_step_bounds(mut self, h_min: T, h_max: T) -> Result<Self> {
        if h_min.partial_cmp(&T::zero()).is_none_or(|o| o.is_lt()) || !h_min.finite() {
            return Err(VibrationError::InvalidStep { h: h_min.to_f64() });
        }
        if h_max.partial_cmp(&T::zero()) != Some(core::cmp::Ordering::Greater) || h_max < h_min {
            return Err(VibrationError::InvalidStep { h: h_max.to_f64() });
        }
        self.h_min = h_min;
        self.h_max = h_max;
        Ok(self)
    }

    /// Returns a copy that starts with step `h` (s) instead of choosing one.
    ///
    /// # Errors
    ///
    /// [`InvalidStep`](VibrationError::InvalidStep) for `h ≤ 0`, NaN or infinite.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::integrate::{DormandPrince54, DormandPrince853};
    /// assert!(DormandPrince54::new(1e-8_f64, 1e-8)?.with_initial_step(-1.0).is_err());
    /// assert!(DormandPrince853::new(1e-8_f64, 1e-8)?.with_initial_step(1e-3).is_ok());
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn with_initial_step(mut self, h: T) -> Result<Self> {
        if !(h.finite() && h > T::zero()) {
            return Err(VibrationError::InvalidStep { h: h.to_f64() });
        }
        self.h_initial = Some(h);
        Ok(self)
    }

    /// Returns a copy with a budget of `n` steps (accepted and rejected).
    ///
    /// ```
    /// use vibration::integrate::{DormandPrince54, DormandPrince853, Output, Simulation};
    /// use vibration::prelude::*;
    /// let s = MassSpringDamper::new(1.0, 0.4, 25.0)?;
    /// let f = Harmonic::cosine(2.0, 4.5)?;
    /// let dp = DormandPrince54::new(1e-12, 1e-12)?.with_max_steps(10);
    /// let err = Simulation::new(&s, &f).span(0.0, 100.0)?.run(&dp, Output::steps()).unwrap_err();
    /// assert!(matches!(err, VibrationError::MaxStepsExceeded { steps: 10, .. }));
    /// let dop = DormandPrince853::new(1e-12, 1e-12)?.with_max_steps(10);
    /// let err = Simulation::new(&s, &f).span(0.0, 100.0)?.run(&dop, Output::steps()).unwrap_err();
    /// assert!(matches!(err, VibrationError::MaxStepsExceeded { steps: 10, .. }));
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn with_max_steps(mut self, n: usize) -> Self {
        self.max_steps = n;
        self
    }

    /// The pair.
    ///
    /// ```
    /// use vibration::integrate::{DormandPrince853, EmbeddedPair};
    /// let dop = DormandPrince853::new(1e-8_f64, 1e-8)?;
    /// assert_eq!(EmbeddedPair::<f64>::info(dop.pair()).order, 8);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn pair(&self) -> &P {
        &self.pair
    }
}

impl<T: Real, P> Adaptive<T, P> {
    /// The error scale of these settings.
    pub(super) fn scale(&self) -> ErrorScale<'_, T> {
        ErrorScale {
            rtol: self.rtol,
            atol: self.atol,
            atol_components: self.atol_components.as_deref(),
        }
    }
}

/// The weights of the error norm: `1/scᵢ` with `scᵢ = atolᵢ + rtol · max(|yᵢ|, |ŷᵢ|)`.
#[derive(Debug, Clone, Copy)]
pub struct ErrorScale<'a, T> {
    rtol: T,
    atol: T,
    atol_components: Option<&'a [T]>,
}

impl<T: Real> ErrorScale<'_, T> {
    /// Calls `f(i, 1/scᵢ)` for every component `i` of one half of the state (`offset` 0
    /// for the displacements, `n` for the velocities), `y0` the start and `y1` the end of
    /// the step. The branch on per-component tolerances is outside the loop.
    #[inline(always)]
    pub(super) fn for_each(&self, offset: usize, y0: &[T], y1: &[T], mut f: impl FnMut(usize, T)) {
        let (rtol, one) = (self.rtol, T::one());
        match self.atol_components {
            None => {
                for i in 0..y0.len() {
                    f(i, one / (self.atol + rtol * y0[i].abs().max(y1[i].abs())));
                }
            }
            Some(a) => {
                let a = &a[offset..offset + y0.len()];
                for i in 0..y0.len() {
                    f(i, one / (a[i] + rtol * y0[i].abs().max(y1[i].abs())));
                }
            }
        }
    }

    /// The RMS of `(ex, ev)` weighted against the state `(x, v)` alone.
    pub(super) fn rms(&self, ex: &[T], ev: &[T], x: &[T], v: &[T]) -> T {
        let n = x.len();
        let mut sum = T::zero();
        self.for_each(0, x, x, |i, w| sum += (ex[i] * w) * (ex[i] * w));
        self.for_each(n, v, v, |i, w| sum += (ev[i] * w) * (ev[i] * w));
        (sum / T::lit((2 * n) as f64)).sqrt()
    }

    /// Checks per-component tolerances against `2 dof` components.
    pub(super) fn check(&self, dof: usize) -> Result<()> {
        match self.atol_components {
            Some(a) if a.len() != 2 * dof => Err(VibrationError::StateSize {
                expected: 2 * dof,
                got: a.len(),
            }),
            _ => Ok(()),
        }
    }
}
