//! Periodic forcing as a truncated Fourier series.

use super::Forcing;
use crate::Real;
use crate::error::{Result, VibrationError, finite, positive, representable};
use crate::numerics::scale::phase_sin_cos;
use crate::units::RadPerSec;
use num_complex::Complex;

/// A periodic input as a truncated Fourier series with fundamental `ω` (rad/s):
///
/// ```text
/// F(t) = F̄ + Σₙ₌₁ᴺ Re(Fₙ e^{inωt}) = F̄ + Σₙ |Fₙ| cos(nωt + arg Fₙ)
/// ```
///
/// with complex harmonic amplitudes `Fₙ` (the same phase convention as
/// [`Harmonic`](super::Harmonic): `Fₙ = F₀ e^{iφ}` is `F₀ cos(nωt + φ)`). Build it
/// from coefficients, from one period of samples, or as a square wave, sawtooth or
/// rectified sine. It is a [`Forcing`] (and so a one-degree-of-freedom
/// [`Load`](super::Load) for the integrators); [`PeriodicResponse`](crate::frequency::PeriodicResponse)
/// gives its steady state.
///
/// # Examples
///
/// ```
/// use vibration::forcing::Forcing;
/// use vibration::forcing::FourierSeries;
///
/// // A square wave of height 1 at 1 rad/s, to 2001 harmonics.
/// let sq = FourierSeries::square_wave(1.0_f64, 1.0, 2001)?;
/// assert!((sq.force(std::f64::consts::FRAC_PI_2) - 1.0).abs() < 1e-3);
/// assert!((sq.force(-std::f64::consts::FRAC_PI_2) + 1.0).abs() < 1e-3);
/// assert_eq!(sq.period(), std::f64::consts::TAU);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct FourierSeries<T> {
    omega: T,
    mean: T,
    /// `harmonics[n − 1] = Fₙ`.
    harmonics: Vec<Complex<T>>,
}

impl<T: Real> FourierSeries<T> {
    /// A series from its fundamental `omega` (> 0; rad/s or a unit type), mean `F̄` and
    /// harmonic amplitudes `harmonics[n − 1] = Fₙ`.
    ///
    /// # Errors
    ///
    /// [`NonPositive`](VibrationError::NonPositive) for ω ≤ 0,
    /// [`NonFinite`](VibrationError::NonFinite) for a NaN or infinite value,
    /// [`Overflow`](VibrationError::Overflow) if the highest harmonic `Nω` is not
    /// representable.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::forcing::{Forcing, FourierSeries};
    /// use vibration::num_complex::Complex;
    /// // 1 + 2 cos(3t) + sin(6t)  (sin = cos shifted by −π/2: amplitude −i)
    /// let f = FourierSeries::new(3.0_f64, 1.0, vec![Complex::new(2.0, 0.0), Complex::new(0.0, -1.0)])?;
    /// let t = 0.4;
    /// assert!((f.force(t) - (1.0 + 2.0 * (3.0 * t).cos() + (6.0 * t).sin())).abs() < 1e-15);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn new(
        omega: impl Into<RadPerSec<T>>,
        mean: T,
        harmonics: Vec<Complex<T>>,
    ) -> Result<Self> {
        let omega = positive("fundamental frequency", omega.into().value())?;
        representable(
            "highest harmonic frequency",
            T::lit(harmonics.len() as f64) * omega,
        )?;
        finite("mean", mean)?;
        for h in &harmonics {
            finite("harmonic amplitude", h.re)?;
            finite("harmonic amplitude", h.im)?;
        }
        Ok(Self {
            omega,
            mean,
            harmonics,
        })
    }

    /// The series of one period of equally spaced samples `samples[j] = F(j T/N)`,
    /// `j = 0 … N−1` (the sample at `t = T` is the next period's first and is not
    /// included), by the discrete Fourier transform, to `n_harmonics` harmonics (at most
    /// `N/2`, the Nyquist limit). With enough harmonics it interpolates the samples
    /// exactly (trigonometric interpolation).
    ///
    /// # Errors
    ///
    /// [`Empty`](VibrationError::Empty) for no samples; [`NonPositive`] for a period ≤ 0;
    /// [`InvalidRange`](VibrationError::InvalidRange) for more harmonics than `N/2`;
    /// [`NonFinite`](VibrationError::NonFinite).
    ///
    /// [`NonPositive`]: VibrationError::NonPositive
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::forcing::{Forcing, FourierSeries};
    /// let period = 2.0_f64;
    /// let n = 16;
    /// let f = |t: f64| 0.5 + (std::f64::consts::PI * t).cos() - 0.25 * (3.0 * std::f64::consts::PI * t).sin();
    /// let samples: Vec<f64> = (0..n).map(|j| f(j as f64 * period / n as f64)).collect();
    /// let s = FourierSeries::from_samples(&samples, period, 8)?;
    /// assert!((s.mean() - 0.5).abs() < 1e-15);
    /// assert!((s.force(0.3) - f(0.3)).abs() < 1e-14); // exact for a band-limited signal
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn from_samples(samples: &[T], period: T, n_harmonics: usize) -> Result<Self> {
        let n = samples.len();
        if n == 0 {
            return Err(VibrationError::Empty {
                name: "one period of samples",
            });
        }
        let period = positive("period", period)?;
        if n_harmonics > n / 2 {
            return Err(VibrationError::InvalidRange {
                name: "harmonics (at most N/2 for N samples)",
                from: n_harmonics as f64,
                to: (n / 2) as f64,
            });
        }
        for &x in samples {
            finite("sample", x)?;
        }
        let nn = T::lit(n as f64);
        let mean = samples.iter().fold(T::zero(), |s, &x| s + x) / nn;
        let mut harmonics = crate::numerics::alloc::with_capacity("harmonics", n_harmonics)?;
        for h in 1..=n_harmonics {
            let mut acc = Complex::new(T::zero(), T::zero());
            for (j, &x) in samples.iter().enumerate() {
                // Reduce h·j mod N first, so the angle stays in [0, 2π) exactly.
                let r = (h * j) % n;
                let ang = -T::two_pi() * T::lit(r as f64) / nn;
                let (s, c) = ang.sin_cos();
                acc += Complex::new(c * x, s * x);
            }
            // The Nyquist term (2h = N) is real and counted once.
            let scale = if 2 * h == n { T::one() } else { T::lit(2.0) };
            harmonics.push(acc * (scale / nn));
        }
        Self::new(T::two_pi() / period, mean, harmonics)
    }

    /// A square wave `±amplitude` (positive for the first half period, from t = 0) at
    /// fundamental `omega`, to `n_harmonics` harmonics: `(4A/π) Σ_{n odd} sin(nωt)/n`.
    /// The truncated series overshoots by about 9 % next to each jump (Gibbs).
    ///
    /// # Errors
    ///
    /// As [`new`](Self::new); [`TooLarge`](VibrationError::TooLarge) for more harmonics
    /// than memory holds.
    ///
    /// # Examples
    ///
    /// See [`FourierSeries`].
    pub fn square_wave(
        amplitude: T,
        omega: impl Into<RadPerSec<T>>,
        n_harmonics: usize,
    ) -> Result<Self> {
        let a = finite("amplitude", amplitude)?;
        let mut h = crate::numerics::alloc::with_capacity("harmonics", n_harmonics)?;
        h.extend((1..=n_harmonics).map(|n| {
            if n % 2 == 1 {
                Complex::new(T::zero(), -T::lit(4.0) * a / (T::pi() * T::lit(n as f64)))
            } else {
                Complex::new(T::zero(), T::zero())
            }
        }));
        Self::new(omega, T::zero(), h)
    }

    /// A sawtooth rising linearly from `−amplitude` to `amplitude` over each period and
    /// dropping back, centred so that it is 0 at t = 0: `(2A/π) Σ (−1)ⁿ⁺¹ sin(nωt)/n`.
    ///
    /// # Errors
    ///
    /// As [`new`](Self::new); [`TooLarge`](VibrationError::TooLarge) for more harmonics
    /// than memory holds.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::forcing::{Forcing, FourierSeries};
    /// let saw = FourierSeries::sawtooth(1.0_f64, 1.0, 4000)?;
    /// assert!((saw.force(1.0) - 1.0 / std::f64::consts::PI).abs() < 1e-3); // t/π
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn sawtooth(
        amplitude: T,
        omega: impl Into<RadPerSec<T>>,
        n_harmonics: usize,
    ) -> Result<Self> {
        let a = finite("amplitude", amplitude)?;
        let mut h = crate::numerics::alloc::with_capacity("harmonics", n_harmonics)?;
        h.extend((1..=n_harmonics).map(|n| {
            let sign = if n % 2 == 1 { T::one() } else { -T::one() };
            Complex::new(
                T::zero(),
                -sign * T::lit(2.0) * a / (T::pi() * T::lit(n as f64)),
            )
        }));
        Self::new(omega, T::zero(), h)
    }

    /// The full-wave rectified sine `|A sin(ω_s t)|` of a sine at `omega` (rad/s): its
    /// period is half the sine's, so the series' fundamental is `2ω_s`:
    /// `2A/π − (4A/π) Σ cos(2nω_s t)/(4n² − 1)`.
    ///
    /// # Errors
    ///
    /// As [`new`](Self::new); [`TooLarge`](VibrationError::TooLarge) for more harmonics
    /// than memory holds.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::forcing::{Forcing, FourierSeries};
    /// let r = FourierSeries::rectified_sine(1.0_f64, 1.0, 200)?;
    /// assert!((r.mean() - 2.0 / std::f64::consts::PI).abs() < 1e-15);
    /// assert!((r.force(1.0) - 1.0_f64.sin()).abs() < 1e-4);
    /// assert_eq!(r.fundamental().value(), 2.0);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn rectified_sine(
        amplitude: T,
        omega: impl Into<RadPerSec<T>>,
        n_harmonics: usize,
    ) -> Result<Self> {
        let a = finite("amplitude", amplitude)?;
        let w = positive("omega", omega.into().value())?;
        let mut h = crate::numerics::alloc::with_capacity("harmonics", n_harmonics)?;
        h.extend((1..=n_harmonics).map(|n| {
            let nn = T::lit(n as f64);
            Complex::new(
                -T::lit(4.0) * a / (T::pi() * (T::lit(4.0) * nn * nn - T::one())),
                T::zero(),
            )
        }));
        Self::new(T::lit(2.0) * w, T::lit(2.0) * a / T::pi(), h)
    }

    /// The fundamental angular frequency ω (rad/s).
    pub fn fundamental(&self) -> RadPerSec<T> {
        RadPerSec(self.omega)
    }

    /// The period `2π/ω` (s).
    pub fn period(&self) -> T {
        T::two_pi() / self.omega
    }

    /// The mean `F̄`.
    pub fn mean(&self) -> T {
        self.mean
    }

    /// The complex amplitudes `Fₙ`, `n = 1 … N` (index `n − 1`).
    pub fn harmonics(&self) -> &[Complex<T>] {
        &self.harmonics
    }
}

impl<T: Real> Forcing<T> for FourierSeries<T> {
    fn force(&self, t: T) -> T {
        // e^{inωt} by the recurrence e^{i(n+1)ωt} = e^{inωt} e^{iωt}, renormalised every
        // 64 steps from a direct evaluation so rounding does not accumulate.
        let (s, c) = phase_sin_cos(self.omega, t, T::zero(), T::zero());
        let step = Complex::new(c, s);
        let mut z = step;
        let mut sum = self.mean;
        for (i, h) in self.harmonics.iter().enumerate() {
            let n = i + 1;
            if n % 64 == 0 {
                let (s, c) = phase_sin_cos(T::lit(n as f64) * self.omega, t, T::zero(), T::zero());
                z = Complex::new(c, s);
            }
            sum += h.re * z.re - h.im * z.im;
            z *= step;
        }
        sum
    }
}
