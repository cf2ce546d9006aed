use super::SecondOrderSystem;
use crate::Real;
use crate::numerics::Discriminant;
use crate::numerics::scale::{sqrt_product, sqrt_ratio};
use crate::units::{Hertz, RadPerSec};

/// The damping regime of a one-degree-of-freedom system, decided from the sign of
/// `c² − 4 k m` (critical within the rounding of the parameters).
///
/// # Examples
///
/// ```
/// use vibration::{DampingRegime, MassSpringDamper, ScalarSystem};
/// assert_eq!(MassSpringDamper::new(1.0_f64, 0.0, 1.0)?.regime(), DampingRegime::Undamped);
/// assert_eq!(MassSpringDamper::new(1.0_f64, 1.0, 1.0)?.regime(), DampingRegime::Underdamped);
/// assert_eq!(MassSpringDamper::new(1.0_f64, 2.0, 1.0)?.regime(), DampingRegime::Critical);
/// assert_eq!(MassSpringDamper::new(1.0_f64, 3.0, 1.0)?.regime(), DampingRegime::Overdamped);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum DampingRegime {
    /// `c = 0`: the system oscillates forever at ω₀.
    Undamped,
    /// `0 < c² < 4km` (0 < ζ < 1) beyond rounding: decaying oscillation at ω_d.
    Underdamped,
    /// `c² = 4km` to within the rounding of `m`, `c`, `k` (ζ = 1; see
    /// [`ScalarSystem::regime`]): fastest return without oscillation.
    Critical,
    /// `c² > 4km` (ζ > 1): return without oscillation, two real decay rates.
    Overdamped,
}

/// A one-degree-of-freedom system `m x'' + c x' + k x = f(t)` with scalar access to its
/// parameters and derived quantities.
///
/// Implementors supply `m`, `c`, `k`; the rest is provided, and
/// [`impl_second_order_system!`](crate::impl_second_order_system) writes the
/// [`SecondOrderSystem`] implementation from them. The closed-form responses in
/// [`analytic`](crate::analytic) take any `ScalarSystem` (and
/// [`ClosedForm`](crate::analytic::ClosedForm) makes them its methods,
/// `s.harmonic_response(..)`), so a mass-spring-damper, an RLC circuit and a base-excited
/// suspension share one implementation of the physics.
///
/// With `ω₀ = √(k/m)` and `ζ = c / (2√(km))`:
///
/// | quantity | formula | unit |
/// |---|---|---|
/// | natural frequency | `ω₀` | rad/s |
/// | damping ratio | `ζ` | 1 |
/// | damped natural frequency | `ω_d = ω₀ √(1 − ζ²)` | rad/s |
/// | critical damping | `c_c = 2√(km)` | units of `c` |
/// | decay rate | `σ = c / 2m` | 1/s |
/// | quality factor | `Q = √(km)/c = 1/(2ζ)` | 1 |
/// | logarithmic decrement | `δ = 2πζ/√(1 − ζ²)` | 1 |
///
/// Every derived quantity is right for **every finite input**, in any units: products
/// such as `km` and `c²` are formed on power-of-two mantissas (exact) with error-free
/// products where they are compared, so nothing overflows or underflows on the way while
/// the answer is representable (an answer beyond the range is ±∞ or 0, as IEEE rounding
/// gives it), and scaling `m`, `c`, `k` by powers of two changes each result by exactly
/// the corresponding power of two.
///
/// # Examples
///
/// ```
/// use vibration::{MassSpringDamper, ScalarSystem};
/// let s = MassSpringDamper::new(1.0_f64, 0.4, 4.0)?;
/// assert_eq!(s.natural_frequency().value(), 2.0);
/// assert_eq!(s.damping_ratio(), 0.1);
/// assert!((s.quality_factor() - 5.0).abs() < 1e-15);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
///
/// The trait is object safe, so different models can share a collection and the closed
/// forms (which accept `?Sized` systems):
///
/// ```
/// use vibration::{analytic::FreeResponse, MassSpringDamper, ScalarSystem, SeriesRlc};
/// let models: Vec<Box<dyn ScalarSystem<f64>>> = vec![
///     Box::new(MassSpringDamper::new(1.0, 0.1, 1.0)?),
///     Box::new(SeriesRlc::new(0.1, 1.0, 1.0)?), // the same oscillator, as a circuit
/// ];
/// let x: Vec<f64> = models
///     .iter()
///     .map(|m| FreeResponse::new(m.as_ref(), 1.0, 0.0)?.at(2.0).map(|s| s.x))
///     .collect::<Result<_, _>>()?;
/// assert_eq!(x[0], x[1]);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
pub trait ScalarSystem<T: Real>: SecondOrderSystem<T, Coords = T> {
    /// The inertia `m` (mass, inductance, capacitance, … see the [module table](crate::system)).
    ///
    /// ```
    /// use vibration::{ScalarSystem, SeriesRlc};
    /// assert_eq!(SeriesRlc::new(1.0, 2e-3, 1e-6)?.mass(), 2e-3); // L
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn mass(&self) -> T;
    /// The damping `c` (damping coefficient, resistance, conductance, …).
    ///
    /// ```
    /// use vibration::{ParallelRlc, ScalarSystem};
    /// assert_eq!(ParallelRlc::new(4.0, 1e-3, 1e-6)?.damping(), 0.25); // 1/R
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn damping(&self) -> T;
    /// The stiffness `k` (spring constant, inverse capacitance, inverse inductance, …).
    ///
    /// ```
    /// use vibration::{ScalarSystem, SeriesRlc};
    /// assert_eq!(SeriesRlc::new(1.0, 1e-3, 0.25)?.stiffness(), 4.0); // 1/C
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn stiffness(&self) -> T;

    /// Undamped natural frequency `ω₀ = √(k/m)` in rad/s, also when `k/m` itself
    /// would over- or underflow.
    ///
    /// ```
    /// use vibration::{MassSpringDamper, ScalarSystem};
    /// assert_eq!(MassSpringDamper::new(2.0_f64, 0.0, 18.0)?.natural_frequency().value(), 3.0);
    /// // k/m = 1e320 is beyond f64, ω₀ = 1e160 is not.
    /// let w = MassSpringDamper::new(1e-200_f64, 0.0, 1e120)?.natural_frequency().value();
    /// assert!((w / 1e160 - 1.0).abs() < 1e-15);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn natural_frequency(&self) -> RadPerSec<T> {
        RadPerSec(sqrt_ratio(self.stiffness(), self.mass()))
    }

    /// Undamped natural frequency `f₀ = ω₀ / 2π` in Hz.
    ///
    /// ```
    /// use vibration::{MassSpringDamper, ScalarSystem};
    /// let s = MassSpringDamper::new(1.0_f64, 0.0, std::f64::consts::TAU.powi(2))?;
    /// assert!((s.natural_frequency_hz().value() - 1.0).abs() < 1e-15);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn natural_frequency_hz(&self) -> Hertz<T> {
        self.natural_frequency().to_hz()
    }

    /// Damping ratio `ζ = c / (2√(km))` (dimensionless), at any scale of the
    /// parameters. With no spring (`k = 0`) it is `+∞` if `c > 0` and 0 if `c = 0`.
    ///
    /// ```
    /// use vibration::{MassSpringDamper, ScalarSystem};
    /// assert_eq!(MassSpringDamper::new(1.0_f64, 1.0, 1.0)?.damping_ratio(), 0.5);
    /// // km = 1e310 overflows, and 1e-320 underflows: ζ does not care.
    /// assert_eq!(MassSpringDamper::new(1e155_f64, 1e155, 1e155)?.damping_ratio(), 0.5);
    /// assert_eq!(MassSpringDamper::new(1e-160_f64, 1e-160, 1e-160)?.damping_ratio(), 0.5);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn damping_ratio(&self) -> T {
        discriminant(self).damping_ratio()
    }

    /// Critical damping `c_c = 2√(km)`, in the units of `c`, also when `km` itself
    /// would over- or underflow.
    ///
    /// ```
    /// use vibration::{MassSpringDamper, ScalarSystem};
    /// assert_eq!(MassSpringDamper::new(4.0_f64, 0.0, 9.0)?.critical_damping(), 12.0);
    /// assert_eq!(MassSpringDamper::new(1e155_f64, 0.0, 1e155)?.critical_damping(), 2e155);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn critical_damping(&self) -> T {
        T::lit(2.0) * sqrt_product(self.stiffness(), self.mass())
    }

    /// Exponential decay rate of the envelope `σ = c / 2m`, in 1/s (rounded once, also
    /// when `2m` would overflow).
    ///
    /// ```
    /// use vibration::{MassSpringDamper, ScalarSystem};
    /// assert_eq!(MassSpringDamper::new(2.0_f64, 1.0, 9.0)?.decay_rate(), 0.25);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn decay_rate(&self) -> T {
        let (c, m) = (self.damping(), self.mass());
        if c >= T::lit(2.0) * T::min_positive() {
            (c * T::lit(0.5)) / m // exact halving: one rounding, and 2m cannot overflow
        } else {
            c / (T::lit(2.0) * m)
        }
    }

    /// Damped natural frequency `ω_d = √(k/m − (c/2m)²)` in rad/s, or `None` when the
    /// system does not oscillate (critical, also within rounding, or overdamped: see
    /// [`regime`](Self::regime)).
    ///
    /// Computed from `4km − c²` evaluated with error-free products on power-of-two
    /// mantissas, so it stays accurate as ζ → 1 and at any scale of `m`, `c`, `k`.
    ///
    /// ```
    /// use vibration::{MassSpringDamper, ScalarSystem};
    /// let s = MassSpringDamper::new(1.0_f64, 2.0, 5.0)?;
    /// assert_eq!(s.damped_natural_frequency().unwrap().value(), 2.0);
    /// assert!(MassSpringDamper::new(1.0_f64, 2.0, 1.0)?.damped_natural_frequency().is_none());
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn damped_natural_frequency(&self) -> Option<RadPerSec<T>> {
        let d = discriminant(self);
        d.oscillates().then(|| RadPerSec(d.gamma()))
    }

    /// The damping regime, decided from `c² − 4km` computed on power-of-two mantissas
    /// with error-free products (so `c²` or `4km` never overflows, whatever the scale).
    /// It is [`Critical`](DampingRegime::Critical) when `|c² − 4km| ≤ 2ε(c² + 4km)` (ε of
    /// `T`, that is `|ζ − 1| ≲ 2ε`): a relative change of at most ε in each of `m`, `c`,
    /// `k` makes the system exactly critical, so the sign of `c² − 4km` there is the sign
    /// of the rounding of the parameters (`from_natural_frequency(m, ω₀, 1.0)`, whose
    /// `c` and `k` are each within two roundings of exact, is critical wherever they are
    /// normal numbers).
    ///
    /// ```
    /// use vibration::{DampingRegime, MassSpringDamper, ScalarSystem};
    /// let s = MassSpringDamper::from_natural_frequency(1.0_f64, 10.0, 1.0)?;
    /// assert_eq!(s.regime(), DampingRegime::Critical);
    /// // c = 4π and k = 4π² rounded: c² − 4mk < 0 exactly, but only by their rounding.
    /// let s = MassSpringDamper::from_natural_frequency(1.0_f64, std::f64::consts::TAU, 1.0)?;
    /// assert_eq!(s.regime(), DampingRegime::Critical);
    /// assert!(s.damped_natural_frequency().is_none());
    /// // c² = 1e320 is beyond f64, but the system is plainly overdamped.
    /// let heavy = MassSpringDamper::new(1.0_f64, 1e160, 1.0)?;
    /// assert_eq!(heavy.regime(), DampingRegime::Overdamped);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn regime(&self) -> DampingRegime {
        if self.damping() == T::zero() {
            return DampingRegime::Undamped;
        }
        let d = discriminant(self);
        if d.critical() {
            DampingRegime::Critical
        } else if d.d < T::zero() {
            DampingRegime::Underdamped
        } else {
            DampingRegime::Overdamped
        }
    }

    /// Quality factor `Q = √(km) / c = 1/(2ζ)` at any scale of the parameters; `+∞` for
    /// an undamped system, 0 for a damped one without a spring.
    ///
    /// ```
    /// use vibration::{MassSpringDamper, ScalarSystem};
    /// assert_eq!(MassSpringDamper::new(1.0_f64, 0.5, 4.0)?.quality_factor(), 4.0);
    /// assert!(MassSpringDamper::new(1.0_f64, 0.0, 4.0)?.quality_factor().is_infinite());
    /// assert_eq!(MassSpringDamper::new(1e-162_f64, 1e-170, 1e-162)?.quality_factor(), 1e8);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn quality_factor(&self) -> T {
        discriminant(self).quality_factor()
    }

    /// Logarithmic decrement `δ = ln(x_n / x_{n+1}) = 2πζ/√(1 − ζ²) = 2π σ / ω_d`, the
    /// log of the ratio of successive peaks; `None` when the system does not oscillate
    /// (as for [`damped_natural_frequency`](Self::damped_natural_frequency)).
    ///
    /// ```
    /// use vibration::{MassSpringDamper, ScalarSystem};
    /// let s = MassSpringDamper::new(1.0_f64, 2.0, 5.0)?; // σ = 1, ω_d = 2
    /// assert!((s.log_decrement().unwrap() - std::f64::consts::PI).abs() < 1e-15);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn log_decrement(&self) -> Option<T> {
        // 2πσ/ω_d = 2πc/√(4km − c²): scale-free, and accurate as ζ → 1 because the
        // discriminant is evaluated with error-free products.
        let d = discriminant(self);
        d.oscillates().then(|| d.log_decrement())
    }
}

/// The scaled discriminant of `m s² + c s + k` of a system.
fn discriminant<T: Real, S: ScalarSystem<T> + ?Sized>(s: &S) -> Discriminant<T> {
    Discriminant::new(s.mass(), s.damping(), s.stiffness())
}

/// `[1/m, k/m, c/m]`, the row of the state equations `a = f/m − (k/m) x − (c/m) v`;
/// `None` if one of them is infinite, NaN, subnormal or 0 from a nonzero `k` or `c` (an
/// underflow: those would lose digits, or the whole term, that the division keeps).
pub(crate) fn acceleration_row<T: Real>(m: T, c: T, k: T) -> Option<[T; 3]> {
    let inv_m = T::one() / m;
    let row = [inv_m, k * inv_m, c * inv_m];
    let fine = |x: T, of: T| {
        (x == T::zero() && of == T::zero()) || (x.finite() && x.abs() >= T::min_positive())
    };
    let of = [T::one(), k, c];
    row.iter()
        .zip(of)
        .all(|(&x, of)| fine(x, of))
        .then_some(row)
}
