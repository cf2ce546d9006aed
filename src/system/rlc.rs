use super::{ScalarSystem, scalar_second_order_system};
use crate::Real;
use crate::error::{Result, positive, representable};
use crate::units::RadPerSec;
use num_complex::Complex;

/// A series RLC circuit driven by a voltage source: `L q'' + R q' + q/C = V(t)`.
///
/// The coordinate is the capacitor charge `q` (C); its rate is the loop current
/// `i = q'` (A). The mechanical analogy, in one place:
///
/// | circuit | unit | plays |
/// |---|---|---|
/// | inductance `L` | H | mass `m` |
/// | resistance `R` | Ω | damping `c` |
/// | elastance `1/C` | 1/F | stiffness `k` |
/// | source voltage `V(t)` | V | force `F(t)` |
/// | charge `q` | C | displacement `x` |
/// | current `i` | A | velocity `v` |
///
/// so `Z = R + i(ωL − 1/(ωC))` is the mechanical impedance `c + i(ωm − k/ω)` term by term,
/// and every [`ScalarSystem`] quantity and every closed form applies unchanged. The
/// electrical names read as a circuit engineer expects: resonant frequency
/// `ω_r = 1/√(LC)`, quality factor `Q = (1/R)√(L/C)`, bandwidth `R/L`.
///
/// # Examples
///
/// ```
/// use vibration::SeriesRlc;
///
/// let rlc = SeriesRlc::new(10e-3_f64, 5.0, 1e-6)?; // 10 mH, 5 Ω, 1 µF
/// assert!((rlc.resonant_frequency().value() - 10_000.0).abs() < 1e-9); // rad/s
/// assert!((rlc.quality_factor() - 20.0).abs() < 1e-12);
/// assert_eq!(rlc.bandwidth().value(), 500.0); // rad/s
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SeriesRlc<T> {
    l: T,
    r: T,
    c: T,
    elastance: T,
}

impl<T: Real> SeriesRlc<T> {
    /// A circuit from inductance `l` (H), resistance `r` (Ω) and capacitance `c` (F), in
    /// the order of the analogous `(m, c, k)`.
    ///
    /// # Errors
    ///
    /// [`NonFinite`](crate::VibrationError::NonFinite) for NaN or infinite input,
    /// [`NonPositive`](crate::VibrationError::NonPositive) for `L ≤ 0` or `C ≤ 0`,
    /// [`Negative`](crate::VibrationError::Negative) for `R < 0`,
    /// [`Overflow`](crate::VibrationError::Overflow) if `1/C` overflows.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{SeriesRlc, VibrationError};
    /// assert!(SeriesRlc::new(1e-3, 0.0, 1e-9).is_ok()); // an ideal LC tank
    /// assert_eq!(
    ///     SeriesRlc::new(1e-3, 1.0, 0.0),
    ///     Err(VibrationError::NonPositive { name: "capacitance", value: 0.0 })
    /// );
    /// ```
    pub fn new(l: T, r: T, c: T) -> Result<Self> {
        let l = positive("inductance", l)?;
        let r = crate::error::non_negative("resistance", r)?;
        let c = positive("capacitance", c)?;
        let elastance = representable("elastance 1/C", T::one() / c)?;
        Ok(Self { l, r, c, elastance })
    }

    /// Inductance `L` in H.
    ///
    /// ```
    /// assert_eq!(vibration::SeriesRlc::new(2e-3, 1.0, 1e-6)?.inductance(), 2e-3);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn inductance(&self) -> T {
        self.l
    }

    /// Resistance `R` in Ω.
    ///
    /// ```
    /// assert_eq!(vibration::SeriesRlc::new(2e-3, 1.5, 1e-6)?.resistance(), 1.5);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn resistance(&self) -> T {
        self.r
    }

    /// Capacitance `C` in F.
    ///
    /// ```
    /// assert_eq!(vibration::SeriesRlc::new(2e-3, 1.5, 1e-6)?.capacitance(), 1e-6);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn capacitance(&self) -> T {
        self.c
    }

    /// Resonant angular frequency `ω_r = 1/√(LC)` in rad/s, where the impedance is purely
    /// resistive and the current peaks.
    ///
    /// ```
    /// let rlc = vibration::SeriesRlc::new(1.0_f64, 1.0, 0.25)?;
    /// assert_eq!(rlc.resonant_frequency().value(), 2.0);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn resonant_frequency(&self) -> RadPerSec<T> {
        RadPerSec(inverse_sqrt_product(self.l, self.c))
    }

    /// Quality factor `Q = (1/R)·√(L/C) = ω_r L / R` (`+∞` for `R = 0`).
    ///
    /// ```
    /// let rlc = vibration::SeriesRlc::new(1.0_f64, 0.5, 0.25)?;
    /// assert_eq!(rlc.quality_factor(), 4.0);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn quality_factor(&self) -> T {
        (self.l / self.c).sqrt() / self.r
    }

    /// Half-power bandwidth `Δω = ω_hi − ω_lo = R/L` in rad/s.
    ///
    /// ```
    /// let rlc = vibration::SeriesRlc::new(2.0_f64, 0.5, 0.25)?;
    /// assert_eq!(rlc.bandwidth().value(), 0.25);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn bandwidth(&self) -> RadPerSec<T> {
        RadPerSec(self.r / self.l)
    }

    /// The half-power angular frequencies `(ω_lo, ω_hi)` in rad/s, where
    /// `|I|² = |I(ω_r)|²/2`: `ω_hi = R/2L + √((R/2L)² + ω_r²)` and `ω_lo = ω_r²/ω_hi`
    /// (the stable form: no cancellation at low Q). `ω_lo·ω_hi = ω_r²` and
    /// `ω_hi − ω_lo = R/L`.
    ///
    /// ```
    /// let rlc = vibration::SeriesRlc::new(1.0_f64, 1.5, 0.5)?; // R/2L = 0.75, ω_r² = 2
    /// let (lo, hi) = rlc.half_power_frequencies();
    /// assert_eq!(hi.value(), 0.75 + 2.5625_f64.sqrt());
    /// assert!((hi.value() - lo.value() - 1.5).abs() < 1e-15);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn half_power_frequencies(&self) -> (RadPerSec<T>, RadPerSec<T>) {
        let a = self.r / self.l * T::lit(0.5);
        let wr = self.resonant_frequency().0;
        if a == T::zero() || !wr.finite() {
            // R = 0: the band collapses onto the resonance; or ω_r itself overflows
            // (and with it both edges).
            return (RadPerSec(wr), RadPerSec(wr));
        }
        let hi = a + a.hypot(wr);
        if hi.finite() {
            return (RadPerSec(wr / hi * wr), RadPerSec(hi));
        }
        // R/2L overflows: ω_hi is beyond range; ω_lo = ω_r²/ω_hi = 2/(R C s) with
        // s = 1 + √(1 + 4Q²), since (2Q)² = (ω_r/a)².
        let q = self.quality_factor();
        let s = T::one() + (T::one() + T::lit(4.0) * q * q).sqrt();
        (
            RadPerSec(T::lit(2.0) / (self.r * self.c) / s),
            RadPerSec(hi),
        )
    }

    /// Complex impedance `Z(ω) = R + i(ωL − 1/(ωC))` in Ω at angular frequency `omega`
    /// (**rad/s**).
    ///
    /// # Errors
    ///
    /// [`NonPositive`](crate::VibrationError::NonPositive) for `ω ≤ 0` (a capacitor
    /// blocks DC: the impedance is infinite), `NonFinite` for NaN or infinite ω.
    ///
    /// # Examples
    ///
    /// ```
    /// let rlc = vibration::SeriesRlc::new(1.0_f64, 3.0, 0.25)?;
    /// let z = rlc.impedance(2.0)?; // at resonance
    /// assert_eq!((z.re, z.im), (3.0, 0.0));
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn impedance(&self, omega: T) -> Result<Complex<T>> {
        let w = positive("omega", omega)?;
        let x = w * self.l - T::one() / (w * self.c);
        Ok(Complex::new(self.r, representable("reactance", x)?))
    }
}

/// `1/√(l c)`, correctly rounded in the common case and free of overflow and underflow
/// of the product otherwise.
fn inverse_sqrt_product<T: Real>(l: T, c: T) -> T {
    let lc = l * c;
    if lc.finite() && lc >= T::min_positive() {
        T::one() / lc.sqrt()
    } else {
        T::one() / l.sqrt() / c.sqrt()
    }
}

impl<T: Real> ScalarSystem<T> for SeriesRlc<T> {
    #[inline]
    fn mass(&self) -> T {
        self.l
    }
    #[inline]
    fn damping(&self) -> T {
        self.r
    }
    #[inline]
    fn stiffness(&self) -> T {
        self.elastance
    }
}

scalar_second_order_system!(SeriesRlc);

/// A parallel RLC circuit driven by a current source:
/// `C φ'' + φ'/R + φ/L = I(t)`.
///
/// The coordinate is the flux linkage `φ` (Wb = V·s) of the inductor; its rate is the
/// common node voltage `v = φ'` (V). The analogy (the dual of [`SeriesRlc`]):
///
/// | circuit | unit | plays |
/// |---|---|---|
/// | capacitance `C` | F | mass `m` |
/// | conductance `1/R` | S | damping `c` |
/// | inverse inductance `1/L` | 1/H | stiffness `k` |
/// | source current `I(t)` | A | force `F(t)` |
///
/// Resonance at `ω_r = 1/√(LC)`, quality factor `Q = R √(C/L)`, bandwidth `1/(RC)`.
///
/// # Examples
///
/// ```
/// use vibration::{ParallelRlc, ScalarSystem};
///
/// let tank = ParallelRlc::new(1_000.0_f64, 1e-3, 1e-6)?; // 1 kΩ, 1 mH, 1 µF
/// assert!((tank.resonant_frequency().value() - 31_622.776_601_683_792).abs() < 1e-9);
/// assert!((tank.quality_factor() - 31.622_776_601_683_79).abs() < 1e-12);
/// assert!((tank.natural_frequency().value() - tank.resonant_frequency().value()).abs() < 1e-9);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ParallelRlc<T> {
    r: T,
    l: T,
    c: T,
    conductance: T,
    inv_l: T,
}

impl<T: Real> ParallelRlc<T> {
    /// A circuit from resistance `r` (Ω), inductance `l` (H) and capacitance `c` (F).
    ///
    /// # Errors
    ///
    /// [`NonFinite`](crate::VibrationError::NonFinite) for NaN or infinite input,
    /// [`NonPositive`](crate::VibrationError::NonPositive) for `R ≤ 0`, `L ≤ 0` or
    /// `C ≤ 0`, [`Overflow`](crate::VibrationError::Overflow) if `1/R` or `1/L`
    /// overflows.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{ParallelRlc, VibrationError};
    /// assert!(matches!(
    ///     ParallelRlc::new(0.0_f64, 1e-3, 1e-6),
    ///     Err(VibrationError::NonPositive { name: "resistance", .. })
    /// ));
    /// ```
    pub fn new(r: T, l: T, c: T) -> Result<Self> {
        let r = positive("resistance", r)?;
        let l = positive("inductance", l)?;
        let c = positive("capacitance", c)?;
        let conductance = representable("conductance 1/R", T::one() / r)?;
        let inv_l = representable("inverse inductance 1/L", T::one() / l)?;
        Ok(Self {
            r,
            l,
            c,
            conductance,
            inv_l,
        })
    }

    /// Resistance `R` in Ω.
    ///
    /// ```
    /// assert_eq!(vibration::ParallelRlc::new(50.0_f64, 1e-3, 1e-6)?.resistance(), 50.0);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn resistance(&self) -> T {
        self.r
    }

    /// Inductance `L` in H.
    ///
    /// ```
    /// assert_eq!(vibration::ParallelRlc::new(50.0_f64, 1e-3, 1e-6)?.inductance(), 1e-3);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn inductance(&self) -> T {
        self.l
    }

    /// Capacitance `C` in F.
    ///
    /// ```
    /// assert_eq!(vibration::ParallelRlc::new(50.0_f64, 1e-3, 1e-6)?.capacitance(), 1e-6);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn capacitance(&self) -> T {
        self.c
    }

    /// Resonant angular frequency `ω_r = 1/√(LC)` in rad/s.
    ///
    /// ```
    /// let p = vibration::ParallelRlc::new(1.0_f64, 0.25, 1.0)?;
    /// assert_eq!(p.resonant_frequency().value(), 2.0);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn resonant_frequency(&self) -> RadPerSec<T> {
        RadPerSec(inverse_sqrt_product(self.l, self.c))
    }

    /// Quality factor `Q = R √(C/L)`.
    ///
    /// ```
    /// let p = vibration::ParallelRlc::new(3.0_f64, 0.25, 1.0)?;
    /// assert_eq!(p.quality_factor(), 6.0);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn quality_factor(&self) -> T {
        self.r * (self.c / self.l).sqrt()
    }

    /// Half-power bandwidth `Δω = 1/(RC)` in rad/s.
    ///
    /// ```
    /// let p = vibration::ParallelRlc::new(4.0_f64, 0.25, 0.5)?;
    /// assert_eq!(p.bandwidth().value(), 0.5);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn bandwidth(&self) -> RadPerSec<T> {
        RadPerSec(T::one() / (self.r * self.c))
    }

    /// Complex admittance `Y(ω) = 1/R + i(ωC − 1/(ωL))` in S at `omega` (**rad/s**);
    /// the node voltage phasor is `I/Y`.
    ///
    /// # Errors
    ///
    /// [`NonPositive`](crate::VibrationError::NonPositive) for `ω ≤ 0` (an inductor
    /// shorts DC), `NonFinite` for NaN or infinite ω.
    ///
    /// # Examples
    ///
    /// ```
    /// let p = vibration::ParallelRlc::new(4.0_f64, 0.25, 1.0)?;
    /// let y = p.admittance(2.0)?; // at resonance
    /// assert_eq!((y.re, y.im), (0.25, 0.0));
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn admittance(&self, omega: T) -> Result<Complex<T>> {
        let w = positive("omega", omega)?;
        let b = w * self.c - T::one() / (w * self.l);
        Ok(Complex::new(
            self.conductance,
            representable("susceptance", b)?,
        ))
    }
}

impl<T: Real> ScalarSystem<T> for ParallelRlc<T> {
    #[inline]
    fn mass(&self) -> T {
        self.c
    }
    #[inline]
    fn damping(&self) -> T {
        self.conductance
    }
    #[inline]
    fn stiffness(&self) -> T {
        self.inv_l
    }
}

scalar_second_order_system!(ParallelRlc);
