//! The periodic steady state of a one-degree-of-freedom system under a Fourier series
//! input, as a sum over harmonics.

use super::FrequencyResponse;
#[cfg(doc)]
use crate::VibrationError;
use crate::error::{Result, representable};
use crate::forcing::FourierSeries;
use crate::numerics::scale::phase_sin_cos;
use crate::{Motion, Real, ScalarSystem};
use num_complex::Complex;

/// The periodic steady state of a one-degree-of-freedom system under a
/// [`FourierSeries`] input: each harmonic passes through the receptance at its own
/// frequency,
///
/// ```text
/// x_ss(t) = F̄/k + Σₙ Re(H(nω) Fₙ e^{inωt})
/// ```
///
/// # Examples
///
/// ```
/// use vibration::forcing::FourierSeries;
/// use vibration::frequency::PeriodicResponse;
/// use vibration::MassSpringDamper;
///
/// // A square wave at a third of the natural frequency: its 3rd harmonic resonates.
/// let s = MassSpringDamper::new(1.0_f64, 0.05, 9.0)?; // ω₀ = 3 rad/s, ζ ≈ 0.008
/// let sq = FourierSeries::square_wave(1.0, 1.0, 51)?;
/// let r = PeriodicResponse::new(&s, &sq)?;
/// let spectrum: Vec<(f64, f64, f64)> = r.spectrum().collect();
/// let (w3, amp3, _) = spectrum[2];
/// assert_eq!(w3, 3.0);
/// assert!(amp3 > 10.0 * spectrum[0].1); // the resonant harmonic dominates
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct PeriodicResponse<T> {
    omega: T,
    mean: T,
    /// `[Xₙ, Vₙ, Aₙ] = [H(nω), iω H(nω), −ω² H(nω)]·Fₙ`, each from its own kernel (so
    /// that `Vₙ` and `Aₙ` are right also where `H` underflows or `ω²` overflows).
    amplitudes: Vec<[Complex<T>; 3]>,
}

impl<T: Real> PeriodicResponse<T> {
    /// The steady state of `system` under `input`.
    ///
    /// # Errors
    ///
    /// [`Unbounded`](VibrationError::Unbounded) for a non-zero mean on a system without
    /// spring; [`UndampedResonance`](VibrationError::UndampedResonance) if an undamped
    /// system's ω₀ is exactly a harmonic with a non-zero amplitude;
    /// [`NonFinite`](VibrationError::NonFinite) if a harmonic `nω` overflows;
    /// [`Overflow`](VibrationError::Overflow) if the displacement, velocity or
    /// acceleration is not representable: when the sum of the amplitudes `|F̄/k| +
    /// Σ|Xₙ|` (or `Σ|Vₙ|`, `Σ|Aₙ|`, a bound of `|x(t)|`, `|v(t)|`, `|a(t)|`) exceeds half
    /// the largest finite value, so that [`at`](Self::at) never overflows;
    /// [`TooLarge`](VibrationError::TooLarge) if the amplitudes cannot be allocated.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::forcing::FourierSeries;
    /// use vibration::frequency::PeriodicResponse;
    /// use vibration::num_complex::Complex;
    /// use vibration::MassSpringDamper;
    /// let s = MassSpringDamper::new(1.0_f64, 0.0, 4.0)?;
    /// let f = FourierSeries::square_wave(1.0, 2.0, 3)?; // harmonic 1 at ω₀
    /// assert!(PeriodicResponse::new(&s, &f).is_err());
    /// // Far above resonance only the mass counts: a = F/m cos ωt, although H(ω) ≈
    /// // −1/(mω²) = −1e-400 underflows to 0 and ω² = 1e400 overflows.
    /// let s = MassSpringDamper::new(1.0_f64, 0.1, 4.0)?;
    /// let f = FourierSeries::new(1e200, 0.0, vec![Complex::new(1.0, 0.0)])?;
    /// let x = PeriodicResponse::new(&s, &f)?.at(1.0);
    /// assert_eq!(x.x, 0.0);
    /// assert!((x.a - 1e200_f64.cos()).abs() < 1e-15);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn new<S: ScalarSystem<T> + ?Sized>(system: &S, input: &FourierSeries<T>) -> Result<Self> {
        let h = FrequencyResponse::new(system)?;
        let mean = if input.mean() == T::zero() {
            T::zero()
        } else {
            representable(
                "mean displacement",
                h.receptance(T::zero())?.re * input.mean(),
            )?
        };
        let zero = Complex::new(T::zero(), T::zero());
        let mut amplitudes =
            crate::numerics::alloc::with_capacity("harmonics", input.harmonics().len())?;
        // Σ(|re| + |im|) of each of X, V, A: bounds of |x(t) − F̄/k|, |v(t)|, |a(t)|.
        let mut bound = [T::zero(); 3];
        for (i, f) in input.harmonics().iter().enumerate() {
            if f.re == T::zero() && f.im == T::zero() {
                amplitudes.push([zero; 3]);
                continue;
            }
            let w = T::lit((i + 1) as f64) * input.fundamental().value();
            let term = [
                h.receptance(w)? * *f,
                h.mobility(w)? * *f,
                h.accelerance(w)? * *f,
            ];
            for (b, z) in bound.iter_mut().zip(&term) {
                *b += z.re.abs() + z.im.abs();
            }
            amplitudes.push(term);
        }
        // Every partial sum of `at` is within (1 + ε)^{N+2} < 2 of these bounds.
        let two = T::lit(2.0);
        representable("periodic displacement", two * (bound[0] + mean.abs()))?;
        representable("periodic velocity", two * bound[1])?;
        representable("periodic acceleration", two * bound[2])?;
        Ok(Self {
            omega: input.fundamental().value(),
            mean,
            amplitudes,
        })
    }

    /// The steady motion at time `t` (s): the sum of the harmonic steady states,
    /// `x = F̄/k + Σ Re(Xₙ e^{inωt})`, `v = Σ Re(Vₙ e^{inωt})`, `a = Σ Re(Aₙ e^{inωt})`
    /// (each phase `nωt` reduced modulo 2π where it is beyond the range of `T`).
    ///
    /// ```
    /// use vibration::forcing::FourierSeries;
    /// use vibration::frequency::PeriodicResponse;
    /// use vibration::num_complex::Complex;
    /// use vibration::MassSpringDamper;
    /// let s = MassSpringDamper::new(1.0_f64, 0.0, 4.0)?;
    /// let f = FourierSeries::new(1.0, 8.0, vec![Complex::new(3.0, 0.0)])?; // 8 + 3 cos t
    /// let x = PeriodicResponse::new(&s, &f)?.at(0.0);
    /// assert_eq!(x.x, 2.0 + 1.0); // 8/k + 3/(k − ω²)
    /// assert_eq!(x.a, -1.0); // −ω² · 3/(k − ω²)
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn at(&self, t: T) -> Motion<T> {
        let mut m = Motion {
            x: self.mean,
            v: T::zero(),
            a: T::zero(),
        };
        for (i, [x, v, a]) in self.amplitudes.iter().enumerate() {
            let w = T::lit((i + 1) as f64) * self.omega;
            let (s, c) = phase_sin_cos(w, t, T::zero(), T::zero());
            let z = Complex::new(c, s);
            m.x += (*x * z).re;
            m.v += (*v * z).re;
            m.a += (*a * z).re;
        }
        m
    }

    /// The response spectrum `(nω in rad/s, |Xₙ|, arg Xₙ in rad)` for `n = 1 … N`,
    /// computed as it is read; the mean `F̄/k` is [`mean`](Self::mean).
    pub fn spectrum(
        &self,
    ) -> impl ExactSizeIterator<Item = (T, T, T)> + DoubleEndedIterator + Clone + '_ {
        self.amplitudes.iter().enumerate().map(|(i, [x, ..])| {
            (
                T::lit((i + 1) as f64) * self.omega,
                x.re.hypot(x.im),
                x.im.atan2(x.re),
            )
        })
    }

    /// The mean displacement `F̄/k`.
    pub fn mean(&self) -> T {
        self.mean
    }
}
