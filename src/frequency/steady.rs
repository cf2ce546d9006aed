//! The steady state of a harmonically forced system by the method of undetermined
//! coefficients.

use super::FrequencyResponse;
use crate::error::{Result, representable};
use crate::forcing::Harmonic;
use crate::numerics::scale::phase_sin_cos;
use crate::{Motion, Real, ScalarSystem};
use num_complex::Complex;

/// The periodic steady state of `m x'' + c x' + k x = F₀ cos(ωt + φ)`, in the form the
/// method of undetermined coefficients gives it:
///
/// ```text
/// x_ss(t) = A cos ωt + B sin ωt = X cos(ωt + θ)
/// ```
///
/// Writing the force as `P cos ωt + Q sin ωt` (`P = F₀ cos φ`, `Q = −F₀ sin φ`),
/// substituting `x = A cos ωt + B sin ωt` and matching the cos and sin coefficients gives
/// two linear equations,
///
/// ```text
/// (k − mω²) A + cω B = P
/// −cω A + (k − mω²) B = Q
/// ```
///
/// whose solution is `A − iB = H(ω)(P − iQ) = H F₀ e^{iφ}` with the receptance
/// `H = 1/(k − mω² + icω)`. So `X = |H| |F₀|` and `θ = φ + arg H` (+π for `F₀ < 0`). The
/// coefficients are computed from that complex product (the nearly exact `k − mω²` of
/// [`FrequencyResponse`]), which is the same solution without forming the 2×2 system.
///
/// # Examples
///
/// ```
/// use vibration::frequency::SteadyState;
/// use vibration::{forcing::Harmonic, MassSpringDamper};
///
/// // 1 kg, c = 2 N·s/m, k = 5 N/m, F = 10 cos 1t: 4A + 2B = 10, −2A + 4B = 0.
/// let s = MassSpringDamper::new(1.0_f64, 2.0, 5.0)?;
/// let ss = SteadyState::new(&s, &Harmonic::cosine(10.0, 1.0)?)?;
/// assert!((ss.a() - 2.0).abs() < 1e-15 && (ss.b() - 1.0).abs() < 1e-15);
/// assert!((ss.amplitude() - 5.0_f64.sqrt()).abs() < 1e-15);
/// let t = 0.7;
/// assert!((ss.at(t).x - (2.0 * t.cos() + t.sin())).abs() < 1e-15);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SteadyState<T> {
    /// `A − iB`, so that `x_ss = Re((A − iB) e^{iωt})`.
    amp: Complex<T>,
    /// `[iωH, −ω²H]·F₀e^{iφ}`, each from its own kernel (right also where `H`
    /// underflows or `ω²` overflows).
    rates: [Complex<T>; 2],
    omega: T,
}

impl<T: Real> SteadyState<T> {
    /// The steady state of `system` under `force`.
    ///
    /// # Errors
    ///
    /// [`UndampedResonance`](crate::VibrationError::UndampedResonance) for `c = 0` at
    /// `ω = ω₀`; [`Unbounded`](crate::VibrationError::Unbounded) for a static load on a
    /// system without spring; [`Overflow`](crate::VibrationError::Overflow) if the
    /// displacement, velocity or acceleration amplitude is not representable.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::frequency::SteadyState;
    /// use vibration::{forcing::Harmonic, MassSpringDamper};
    /// let s = MassSpringDamper::new(1.0_f64, 0.0, 1.0)?;
    /// assert!(SteadyState::new(&s, &Harmonic::cosine(1.0, 1.0)?).is_err());
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn new<S: ScalarSystem<T> + ?Sized>(system: &S, force: &Harmonic<T>) -> Result<Self> {
        let fr = FrequencyResponse::new(system)?;
        let w = force.omega();
        let h = fr.receptance(w)?;
        let phi = force.phase();
        let f = Complex::new(phi.cos(), phi.sin()) * force.amplitude();
        let checked = |quantity: &'static str, z: Complex<T>| -> Result<Complex<T>> {
            representable(quantity, z.re)?;
            representable(quantity, z.im)?;
            Ok(z)
        };
        let amp = checked("steady-state amplitude", h * f)?;
        let rates = [
            checked("steady-state velocity", fr.mobility(w)? * f)?,
            checked("steady-state acceleration", fr.accelerance(w)? * f)?,
        ];
        Ok(Self {
            amp,
            rates,
            omega: w,
        })
    }

    /// The cosine coefficient `A` (units of x).
    pub fn a(&self) -> T {
        self.amp.re
    }

    /// The sine coefficient `B` (units of x).
    pub fn b(&self) -> T {
        -self.amp.im
    }

    /// The amplitude `X = √(A² + B²)`.
    pub fn amplitude(&self) -> T {
        self.amp.re.hypot(self.amp.im)
    }

    /// The phase `θ` (rad, in `(−π, π]`) of `x_ss = X cos(ωt + θ)`.
    pub fn phase(&self) -> T {
        self.amp.im.atan2(self.amp.re)
    }

    /// The complex amplitude `A − iB`: `x_ss(t) = Re((A − iB) e^{iωt})`.
    pub fn complex_amplitude(&self) -> Complex<T> {
        self.amp
    }

    /// The steady motion at time `t` (s): `x = Re(X e^{iωt})`, `v = x' = Re(iωX e^{iωt})`,
    /// `a = −ω² x`, with `iωX` and `−ω²X` from the mobility and accelerance (so `v` and
    /// `a` are right also where `X` underflows, far above resonance). Where `ωt` is
    /// beyond the range of `T`, the phase is reduced modulo 2π.
    ///
    /// ```
    /// use vibration::{forcing::Harmonic, frequency::SteadyState, MassSpringDamper};
    /// let s = MassSpringDamper::new(1.0_f64, 0.0, 4.0)?;
    /// let ss = SteadyState::new(&s, &Harmonic::cosine(3.0, 1.0)?)?;
    /// assert_eq!(ss.at(0.0).x, 1.0); // F₀/(k − mω²)
    /// assert_eq!(ss.at(0.0).a, -1.0); // −ω² x
    /// // Far above resonance only the mass counts: a = F₀/m cos ωt, though X underflows.
    /// let far = SteadyState::new(&s, &Harmonic::cosine(3.0, 1e200)?)?;
    /// assert_eq!(far.at(0.0).x, 0.0);
    /// assert!((far.at(0.0).a - 3.0).abs() < 1e-15);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn at(&self, t: T) -> Motion<T> {
        let (s, c) = phase_sin_cos(self.omega, t, T::zero(), T::zero());
        let z = Complex::new(c, s);
        Motion {
            x: (self.amp * z).re,
            v: (self.rates[0] * z).re,
            a: (self.rates[1] * z).re,
        }
    }
}
