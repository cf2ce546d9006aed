use super::ScalarSystem;
use crate::error::{Result, non_negative, positive, representable};
use crate::units::RadPerSec;
use crate::{Motion, Real};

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
/// let rlc = SeriesRlc::new(5.0_f64, 10e-3, 1e-6)?; // R = 5 Ω, L = 10 mH, C = 1 µF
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
    /// A circuit from resistance `r` (Ω), inductance `l` (H) and capacitance `c` (F), in
    /// the order of the name R, L, C (the same order as [`ParallelRlc::new`]).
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
    /// assert!(SeriesRlc::new(0.0, 1e-3, 1e-9).is_ok()); // R = 0: an ideal LC circuit
    /// assert_eq!(
    ///     SeriesRlc::new(1.0, 1e-3, 0.0),
    ///     Err(VibrationError::NonPositive { name: "capacitance", value: 0.0 })
    /// );
    /// ```
    pub fn new(r: T, l: T, c: T) -> Result<Self> {
        let r = non_negative("resistance", r)?;
        let l = positive("inductance", l)?;
        let c = positive("capacitance", c)?;
        let elastance = representable("elastance 1/C", T::one() / c)?;
        Ok(Self { l, r, c, elastance })
    }

    /// A lossless (R = 0) LC circuit from inductance `l` (H) and capacitance `c` (F).
    ///
    /// # Errors
    ///
    /// As [`new`](Self::new).
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::SeriesRlc;
    /// let lc = SeriesRlc::lossless(1.0_f64, 0.25)?;
    /// assert_eq!(lc.resonant_frequency().value(), 2.0);
    /// assert!(lc.quality_factor().is_infinite());
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn lossless(l: T, c: T) -> Result<Self> {
        Self::new(T::zero(), l, c)
    }

    /// A circuit tuned to resonate at `omega_r` from resistance `r` (Ω) and inductance
    /// `l` (H): `C = 1/(L ω_r²)`. `omega_r` is a plain number in **rad/s**, a
    /// [`RadPerSec`], or a [`Hertz`](crate::units::Hertz) (e.g. `Hertz::from_mhz(1.0)`),
    /// converted by `ω = 2π f`.
    ///
    /// # Errors
    ///
    /// As [`new`](Self::new); [`NonPositive`](crate::VibrationError::NonPositive) for
    /// `ω_r ≤ 0`; [`Overflow`](crate::VibrationError::Overflow) if `C` is not
    /// representable.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{units::Hertz, SeriesRlc};
    /// // A radio front end: 240 µH tuned to 1 MHz needs C ≈ 105.5 pF.
    /// let tuner = SeriesRlc::tuned(10.0_f64, 240e-6, Hertz::from_mhz(1.0))?;
    /// assert!((tuner.capacitance() - 105.543e-12).abs() < 1e-15);
    /// assert!((tuner.resonant_frequency().to_hz().to_mhz() - 1.0).abs() < 1e-15);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn tuned(r: T, l: T, omega_r: impl Into<RadPerSec<T>>) -> Result<Self> {
        let l = positive("inductance", l)?;
        let w = positive("resonant frequency", omega_r.into().value())?;
        // 1/(L ω²) as (1/(ω√L))², so neither L ω² nor its reciprocal leaves the range
        // while C itself is representable.
        let c = representable("capacitance", (T::one() / (w * l.sqrt())).powi(2))?;
        Self::new(r, l, c)
    }

    /// Inductance `L` in H.
    pub fn inductance(&self) -> T {
        self.l
    }

    /// Resistance `R` in Ω.
    pub fn resistance(&self) -> T {
        self.r
    }

    /// Capacitance `C` in F.
    pub fn capacitance(&self) -> T {
        self.c
    }

    /// The capacitor voltage `v_C = q / C` (V) of a charge `q` (C).
    ///
    /// ```
    /// let rlc = vibration::SeriesRlc::new(1.0_f64, 1e-3, 1e-6)?;
    /// assert_eq!(rlc.capacitor_voltage(2e-6), 2.0);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn capacitor_voltage(&self, q: T) -> T {
        q * self.elastance
    }

    /// The circuit quantities of a response at one instant: the [`Motion`] of the charge
    /// coordinate (`x = q` in C, `v = i` in A, `a = di/dt` in A/s, as returned by every
    /// closed form) read in circuit terms.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{forcing::Step, ClosedForm, ScalarSystem, SeriesRlc};
    /// // A 12 V step into 10 Ω, 1 mH, 10 µF.
    /// let rlc = SeriesRlc::new(10.0_f64, 1e-3, 10e-6)?;
    /// let r = rlc.step_response(Step::constant(12.0)?)?;
    /// let now = rlc.circuit_state(&r.at(1e-4)?);
    /// // Kirchhoff's voltage law: the three drops add up to the source.
    /// let sum = now.inductor_voltage + now.resistor_voltage + now.capacitor_voltage;
    /// assert!((sum - 12.0).abs() < 1e-12);
    /// // Long after the step the capacitor holds the source voltage and no current flows.
    /// let late = rlc.circuit_state(&r.at(0.1)?);
    /// assert!((late.capacitor_voltage - 12.0).abs() < 1e-12);
    /// assert!(late.current.abs() < 1e-12);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn circuit_state(&self, motion: &Motion<T>) -> SeriesRlcState<T> {
        SeriesRlcState {
            charge: motion.x,
            current: motion.v,
            capacitor_voltage: self.capacitor_voltage(motion.x),
            resistor_voltage: self.r * motion.v,
            inductor_voltage: self.l * motion.a,
        }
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

    /// Quality factor `Q = (1/R)·√(L/C) = ω_r L / R` (`+∞` for `R = 0`): the same value,
    /// to the bit, as [`ScalarSystem::quality_factor`] (`√(km)/c` with `m = L`, `c = R`,
    /// `k = 1/C`), which it calls, so it is right at any scale of R, L and C.
    ///
    /// ```
    /// use vibration::{ScalarSystem, SeriesRlc};
    /// let rlc = SeriesRlc::new(0.5_f64, 1.0, 0.25)?;
    /// assert_eq!(rlc.quality_factor(), 4.0);
    /// assert_eq!(rlc.quality_factor(), ScalarSystem::quality_factor(&rlc));
    /// // L/C = 1e-400 underflows, Q = 1e100 does not.
    /// assert_eq!(SeriesRlc::new(1e-300_f64, 1e-200, 1e200)?.quality_factor(), 1e100);
    /// assert!(SeriesRlc::new(0.0_f64, 5e-324, 1e100)?.quality_factor().is_infinite());
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn quality_factor(&self) -> T {
        ScalarSystem::quality_factor(self)
    }

    /// Half-power bandwidth `Δω = ω_hi − ω_lo = R/L` in rad/s.
    ///
    /// ```
    /// let rlc = vibration::SeriesRlc::new(0.5_f64, 2.0, 0.25)?;
    /// assert_eq!(rlc.bandwidth().value(), 0.25);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn bandwidth(&self) -> RadPerSec<T> {
        RadPerSec(self.r / self.l)
    }
}

/// The quantities of a [`SeriesRlc`] at one instant, from
/// [`SeriesRlc::circuit_state`]. By Kirchhoff's voltage law
/// `inductor_voltage + resistor_voltage + capacitor_voltage` is the source voltage.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct SeriesRlcState<T> {
    /// Capacitor charge `q` (C).
    pub charge: T,
    /// Loop current `i = q'` (A).
    pub current: T,
    /// Capacitor voltage `v_C = q/C` (V).
    pub capacitor_voltage: T,
    /// Resistor voltage `v_R = R i` (V).
    pub resistor_voltage: T,
    /// Inductor voltage `v_L = L di/dt` (V).
    pub inductor_voltage: T,
}

/// The quantities of a [`ParallelRlc`] at one instant, from
/// [`ParallelRlc::circuit_state`]. By Kirchhoff's current law
/// `capacitor_current + resistor_current + inductor_current` is the source current.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct ParallelRlcState<T> {
    /// Inductor flux linkage `φ` (Wb).
    pub flux: T,
    /// Node voltage `v = φ'` (V), common to the three branches.
    pub voltage: T,
    /// Capacitor current `i_C = C dv/dt` (A).
    pub capacitor_current: T,
    /// Resistor current `i_R = v/R` (A).
    pub resistor_current: T,
    /// Inductor current `i_L = φ/L` (A).
    pub inductor_current: T,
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

crate::impl_second_order_system!(SeriesRlc<T>);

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
/// let tank = ParallelRlc::new(1_000.0_f64, 1e-3, 1e-6)?; // R = 1 kΩ, L = 1 mH, C = 1 µF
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
    /// A circuit from resistance `r` (Ω), inductance `l` (H) and capacitance `c` (F), in
    /// the order of the name R, L, C (the same order as [`SeriesRlc::new`]). For the
    /// ideal tank without a resistor (R → ∞) use [`lossless`](Self::lossless).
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

    /// The ideal LC tank: inductance `l` (H) and capacitance `c` (F) in parallel with no
    /// resistor (R → ∞, conductance 0), so it rings forever at `1/√(LC)`.
    /// [`resistance`](Self::resistance) is `+∞`.
    ///
    /// # Errors
    ///
    /// As [`new`](Self::new) for `l` and `c`.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{DampingRegime, ParallelRlc, ScalarSystem};
    /// let tank = ParallelRlc::lossless(0.25_f64, 1.0)?;
    /// assert_eq!(tank.regime(), DampingRegime::Undamped);
    /// assert_eq!(tank.resonant_frequency().value(), 2.0);
    /// assert!(tank.resistance().is_infinite() && tank.quality_factor().is_infinite());
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn lossless(l: T, c: T) -> Result<Self> {
        let mut tank = Self::new(T::one(), l, c)?;
        tank.r = T::one() / T::zero();
        tank.conductance = T::zero();
        Ok(tank)
    }

    /// Resistance `R` in Ω (`+∞` for a [`lossless`](Self::lossless) tank).
    pub fn resistance(&self) -> T {
        self.r
    }

    /// Inductance `L` in H.
    pub fn inductance(&self) -> T {
        self.l
    }

    /// Capacitance `C` in F.
    pub fn capacitance(&self) -> T {
        self.c
    }

    /// The circuit quantities of a response at one instant: the [`Motion`] of the flux
    /// coordinate (`x = φ` in Wb, `v = φ' = v` in V, `a = dv/dt` in V/s) read in circuit
    /// terms.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{forcing::Step, ParallelRlc, ClosedForm, ScalarSystem};
    /// // A 1 mA current step into 1 kΩ ∥ 10 mH ∥ 1 µF.
    /// let tank = ParallelRlc::new(1e3_f64, 10e-3, 1e-6)?;
    /// let r = tank.step_response(Step::constant(1e-3)?)?;
    /// let now = tank.circuit_state(&r.at(2e-4)?);
    /// // Kirchhoff's current law: the branch currents add up to the source.
    /// let sum = now.capacitor_current + now.resistor_current + now.inductor_current;
    /// assert!((sum - 1e-3).abs() < 1e-15);
    /// // In the end the inductor carries all of it and the voltage is gone.
    /// let late = tank.circuit_state(&r.at(1.0)?);
    /// assert!((late.inductor_current - 1e-3).abs() < 1e-15 && late.voltage.abs() < 1e-15);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn circuit_state(&self, motion: &Motion<T>) -> ParallelRlcState<T> {
        ParallelRlcState {
            flux: motion.x,
            voltage: motion.v,
            capacitor_current: self.c * motion.a,
            resistor_current: self.conductance * motion.v,
            inductor_current: self.inv_l * motion.x,
        }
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

    /// Quality factor `Q = R √(C/L)` (`+∞` for a lossless tank, whose conductance is
    /// 0): the same value, to the bit, as [`ScalarSystem::quality_factor`], which it
    /// calls, so it is right at any scale of R, L and C.
    ///
    /// ```
    /// let p = vibration::ParallelRlc::new(3.0_f64, 0.25, 1.0)?;
    /// assert_eq!(p.quality_factor(), 6.0);
    /// assert!(vibration::ParallelRlc::lossless(0.25_f64, 1.0)?.quality_factor().is_infinite());
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn quality_factor(&self) -> T {
        ScalarSystem::quality_factor(self)
    }

    /// Half-power bandwidth `Δω = 1/(RC)` in rad/s.
    ///
    /// ```
    /// let p = vibration::ParallelRlc::new(4.0_f64, 0.25, 0.5)?;
    /// assert_eq!(p.bandwidth().value(), 0.5);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn bandwidth(&self) -> RadPerSec<T> {
        RadPerSec(self.conductance / self.c)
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

crate::impl_second_order_system!(ParallelRlc<T>);
