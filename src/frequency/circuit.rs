//! RLC circuits in circuit terms: the impedance and current per volt, the voltage
//! transfer functions of the series circuit, the admittance and branch currents of the
//! parallel one. Thin callers of the one
//! kernel [`FrequencyResponse`].

use super::{FrequencyResponse, HalfPower};
use crate::error::Result;
use crate::units::RadPerSec;
use crate::{ParallelRlc, Real, SeriesRlc};
use num_complex::Complex;

impl<T: Real> SeriesRlc<T> {
    /// The half-power band of the current: the angular frequencies (rad/s) where
    /// `|I|² = |I(ω_r)|²/2`, `ω_hi = R/2L + √((R/2L)² + ω_r²)` and `ω_lo = ω_r²/ω_hi` (the
    /// stable form: no cancellation at low Q), `ω_lo·ω_hi = ω_r²` and `ω_hi − ω_lo = R/L`:
    /// the [`velocity_half_power`](FrequencyResponse::velocity_half_power) of the charge
    /// coordinate. Both edges are always there; for `R = 0` the band collapses onto `ω_r`.
    ///
    /// ```
    /// let rlc = vibration::SeriesRlc::new(1.5_f64, 1.0, 0.5)?; // R/2L = 0.75, ω_r² = 2
    /// let band = rlc.half_power_frequencies();
    /// let (lo, hi) = (band.lower.unwrap().value(), band.upper.unwrap().value());
    /// assert!((hi - (0.75 + 2.5625_f64.sqrt())).abs() < 1e-15);
    /// assert!((hi - lo - 1.5).abs() < 1e-15);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn half_power_frequencies(&self) -> HalfPower<T> {
        match FrequencyResponse::new(self)
            .ok()
            .and_then(|h| h.velocity_half_power())
        {
            Some(band) => band,
            None => {
                let wr = Some(self.resonant_frequency());
                HalfPower {
                    lower: wr,
                    upper: wr,
                }
            }
        }
    }

    /// Complex impedance `Z(ω) = R + i(ωL − 1/(ωC))` in Ω at angular frequency `omega`
    /// (a plain number in **rad/s**, a [`RadPerSec`], or a
    /// [`Hertz`](crate::units::Hertz) converted by `ω = 2π f`).
    ///
    /// # Errors
    ///
    /// [`NonPositive`](crate::VibrationError::NonPositive) for `ω ≤ 0` (a capacitor
    /// blocks DC: the impedance is infinite), `NonFinite` for NaN or infinite ω.
    ///
    /// # Examples
    ///
    /// ```
    /// let rlc = vibration::SeriesRlc::new(3.0_f64, 1.0, 0.25)?;
    /// let z = rlc.impedance(2.0)?; // at resonance
    /// assert_eq!((z.re, z.im), (3.0, 0.0));
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn impedance(&self, omega: impl Into<RadPerSec<T>>) -> Result<Complex<T>> {
        // The mechanical impedance c + i(mω − k/ω) of (m, c, k) = (L, R, 1/C): one kernel.
        FrequencyResponse::new(self)?.impedance(omega)
    }

    /// The current per volt of source, `I/V = 1/Z` (S), at `omega` (a plain number in
    /// **rad/s**, a [`RadPerSec`] or a [`Hertz`](crate::units::Hertz)): the mobility of
    /// the charge coordinate. 0 at ω = 0 (the capacitor blocks DC); `1/R` at resonance.
    ///
    /// # Errors
    ///
    /// [`NonFinite`](crate::VibrationError::NonFinite) or
    /// [`Negative`](crate::VibrationError::Negative) for a bad ω;
    /// [`UndampedResonance`](crate::VibrationError::UndampedResonance) for `R = 0` at
    /// `ω_r` (the current is unbounded).
    ///
    /// # Examples
    ///
    /// ```
    /// let rlc = vibration::SeriesRlc::new(5.0_f64, 1.0, 0.25)?; // ω_r = 2 rad/s
    /// let i = rlc.current_per_volt(2.0)?;
    /// assert_eq!((i.re, i.im), (0.2, 0.0));
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn current_per_volt(&self, omega: impl Into<RadPerSec<T>>) -> Result<Complex<T>> {
        FrequencyResponse::new(self)?.mobility(omega)
    }

    /// The capacitor voltage per source voltage, `V_C/V = 1/(1 − ω²LC + iωRC)`: the
    /// **low-pass** output of the series circuit (1 at DC, `−iQ` at `ω_r`, falling as
    /// `1/(ω²LC)` above).
    ///
    /// # Errors
    ///
    /// As [`current_per_volt`](Self::current_per_volt).
    ///
    /// # Examples
    ///
    /// ```
    /// let rlc = vibration::SeriesRlc::new(0.5_f64, 1.0, 0.25)?; // Q = 4
    /// assert_eq!(rlc.capacitor_transfer(0.0)?.re, 1.0);
    /// let at_res = rlc.capacitor_transfer(2.0)?;
    /// assert!((at_res.im + 4.0).abs() < 1e-15 && at_res.re.abs() < 1e-15);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn capacitor_transfer(&self, omega: impl Into<RadPerSec<T>>) -> Result<Complex<T>> {
        let h = FrequencyResponse::new(self)?.receptance(omega)?; // q/V (C/V)
        Ok(h * crate::ScalarSystem::stiffness(self))
    }

    /// The inductor voltage per source voltage, `V_L/V = −ω²LC/(1 − ω²LC + iωRC)`: the
    /// **high-pass** output (0 at DC, 1 far above `ω_r`).
    ///
    /// # Errors
    ///
    /// As [`current_per_volt`](Self::current_per_volt).
    ///
    /// # Examples
    ///
    /// ```
    /// let rlc = vibration::SeriesRlc::new(0.5_f64, 1.0, 0.25)?;
    /// assert!((rlc.inductor_transfer(1e4)?.re - 1.0).abs() < 1e-7);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn inductor_transfer(&self, omega: impl Into<RadPerSec<T>>) -> Result<Complex<T>> {
        let a = FrequencyResponse::new(self)?.accelerance(omega)?; // (di/dt)/V
        Ok(a * self.inductance())
    }

    /// The resistor voltage per source voltage, `V_R/V = iωRC/(1 − ω²LC + iωRC)`: the
    /// **band-pass** output (exactly 1 at `ω_r`, half-power points `ω_lo`, `ω_hi`). The
    /// three transfer functions add up to 1 (Kirchhoff's voltage law).
    ///
    /// # Errors
    ///
    /// As [`current_per_volt`](Self::current_per_volt).
    ///
    /// # Examples
    ///
    /// ```
    /// let rlc = vibration::SeriesRlc::new(0.5_f64, 1.0, 0.25)?;
    /// let w = 1.3;
    /// let sum = rlc.capacitor_transfer(w)? + rlc.inductor_transfer(w)? + rlc.resistor_transfer(w)?;
    /// assert!((sum.re - 1.0).abs() < 1e-15 && sum.im.abs() < 1e-15);
    /// assert_eq!(rlc.resistor_transfer(2.0)?.re, 1.0);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn resistor_transfer(&self, omega: impl Into<RadPerSec<T>>) -> Result<Complex<T>> {
        Ok(self.current_per_volt(omega)? * self.resistance())
    }
}

impl<T: Real> ParallelRlc<T> {
    /// Complex admittance `Y(ω) = 1/R + i(ωC − 1/(ωL))` in S at `omega` (a plain number in
    /// **rad/s**, a [`RadPerSec`] or a [`Hertz`](crate::units::Hertz)); the node voltage
    /// phasor is `I/Y`.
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
    pub fn admittance(&self, omega: impl Into<RadPerSec<T>>) -> Result<Complex<T>> {
        // The mechanical impedance c + i(mω − k/ω) of (m, c, k) = (C, 1/R, 1/L).
        FrequencyResponse::new(self)?.impedance(omega)
    }

    /// The node voltage per source current, `V/I = 1/Y` (Ω), at `omega` (rad/s, or a unit
    /// type): `R` at resonance, 0 at DC (the inductor shorts it).
    ///
    /// # Errors
    ///
    /// As [`SeriesRlc::current_per_volt`]; a lossless tank at `ω_r` is
    /// [`UndampedResonance`](crate::VibrationError::UndampedResonance).
    ///
    /// # Examples
    ///
    /// ```
    /// let tank = vibration::ParallelRlc::new(50.0_f64, 0.25, 1.0)?; // ω_r = 2 rad/s
    /// assert!((tank.voltage_per_amp(2.0)?.re - 50.0).abs() < 1e-12);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn voltage_per_amp(&self, omega: impl Into<RadPerSec<T>>) -> Result<Complex<T>> {
        FrequencyResponse::new(self)?.mobility(omega)
    }

    /// The inductor current per source current, `I_L/I` (low-pass; 1 at DC).
    ///
    /// # Errors
    ///
    /// As [`voltage_per_amp`](Self::voltage_per_amp).
    ///
    /// # Examples
    ///
    /// ```
    /// let tank = vibration::ParallelRlc::new(50.0_f64, 0.25, 1.0)?;
    /// let w = 0.7;
    /// let sum = tank.inductor_current_ratio(w)? + tank.capacitor_current_ratio(w)?
    ///     + tank.resistor_current_ratio(w)?;
    /// assert!((sum.re - 1.0).abs() < 1e-15 && sum.im.abs() < 1e-15); // Kirchhoff's current law
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn inductor_current_ratio(&self, omega: impl Into<RadPerSec<T>>) -> Result<Complex<T>> {
        let h = FrequencyResponse::new(self)?.receptance(omega)?; // flux per amp (H)
        Ok(h * crate::ScalarSystem::stiffness(self))
    }

    /// The capacitor current per source current, `I_C/I` (high-pass; 1 far above `ω_r`).
    ///
    /// # Errors
    ///
    /// As [`voltage_per_amp`](Self::voltage_per_amp).
    ///
    /// # Examples
    ///
    /// ```
    /// let tank = vibration::ParallelRlc::new(50.0_f64, 0.25, 1.0)?;
    /// assert!((tank.capacitor_current_ratio(1e4)?.re - 1.0).abs() < 1e-7);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn capacitor_current_ratio(&self, omega: impl Into<RadPerSec<T>>) -> Result<Complex<T>> {
        let a = FrequencyResponse::new(self)?.accelerance(omega)?;
        Ok(a * self.capacitance())
    }

    /// The resistor current per source current, `I_R/I` (band-pass; exactly 1 at `ω_r`).
    ///
    /// # Errors
    ///
    /// As [`voltage_per_amp`](Self::voltage_per_amp).
    ///
    /// # Examples
    ///
    /// ```
    /// let tank = vibration::ParallelRlc::new(50.0_f64, 0.25, 1.0)?;
    /// assert!((tank.resistor_current_ratio(2.0)?.re - 1.0).abs() < 1e-14);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn resistor_current_ratio(&self, omega: impl Into<RadPerSec<T>>) -> Result<Complex<T>> {
        Ok(self.voltage_per_amp(omega)? * crate::ScalarSystem::damping(self))
    }
}
