//! Sweeps over a frequency grid: Bode and Nyquist data, phase unwrapping, and a form that
//! writes into the caller's buffers.

use super::polar::degrees;
use super::{FrequencyGrid, FrequencyResponse, Polar, check_omega};
use crate::Real;
use crate::error::{Result, VibrationError};
use crate::numerics::dynamic::dynamic_stiffness;
use crate::units::RadPerSec;
use num_complex::Complex;

/// Bode data: magnitude and phase of a complex response against frequency, as named
/// columns of equal length.
///
/// `phase` is **unwrapped** along the sweep (no 2π jumps; it starts in `(−π, π]`), so a
/// multi-mode response's phase keeps falling past −π as it does physically.
///
/// # Examples
///
/// ```
/// use vibration::frequency::{FrequencyGrid, FrequencyResponse};
/// use vibration::MassSpringDamper;
///
/// let s = MassSpringDamper::new(1.0_f64, 0.1, 1.0)?; // ω₀ = 1 rad/s, ζ = 0.05
/// let grid = FrequencyGrid::logarithmic(0.01, 100.0, 401)?;
/// let bode = FrequencyResponse::new(&s)?.bode(&grid)?;
/// assert!((bode.magnitude_db[0] - 0.0).abs() < 1e-3); // 1/k = 1: 0 dB at low frequency
/// assert!((bode.magnitude_db[200] - 20.0).abs() < 1e-9); // Q = 10 at ω₀: +20 dB
/// assert!((bode.phase_deg[200] + 90.0).abs() < 1e-12);
/// assert!(bode.phase_deg[400] < -179.0);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct Bode<T> {
    /// Angular frequency ω (rad/s).
    pub omega: Vec<T>,
    /// `|H|` in the units of the response.
    pub magnitude: Vec<T>,
    /// `20 log₁₀ |H|` (dB).
    pub magnitude_db: Vec<T>,
    /// `arg H` (rad), unwrapped along the sweep.
    pub phase: Vec<T>,
    /// `arg H` (degrees), unwrapped along the sweep.
    pub phase_deg: Vec<T>,
}

impl<T: Real> Bode<T> {
    /// Bode data of any complex response `h(ω)` (ω in rad/s) over `grid`: receptance,
    /// an FRF entry, a transmissibility, a circuit transfer function.
    ///
    /// # Errors
    ///
    /// The first error `h` returns.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::frequency::{Bode, FrequencyGrid};
    /// use vibration::SeriesRlc;
    /// let rlc = SeriesRlc::new(10.0_f64, 1e-3, 1e-6)?;
    /// let grid = FrequencyGrid::logarithmic(1e3, 1e5, 201)?;
    /// let z = Bode::from_fn(&grid, |w| rlc.impedance(w))?;
    /// let (i, min) = z.magnitude.iter().enumerate().fold((0, f64::MAX), |b, (i, &m)| {
    ///     if m < b.1 { (i, m) } else { b }
    /// });
    /// assert!((min - 10.0).abs() < 1e-9 && i == 150); // |Z| = R at ω_r = 10^4.5 rad/s
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn from_fn(
        grid: &FrequencyGrid<T>,
        mut h: impl FnMut(T) -> Result<Complex<T>>,
    ) -> Result<Self> {
        let n = grid.len();
        let mut out = Self {
            omega: grid.omega().to_vec(),
            magnitude: Vec::with_capacity(n),
            magnitude_db: Vec::with_capacity(n),
            phase: Vec::with_capacity(n),
            phase_deg: Vec::with_capacity(n),
        };
        for &w in grid.omega() {
            let v = h(w)?;
            out.magnitude.push(v.magnitude());
            out.magnitude_db.push(v.magnitude_db());
            out.phase.push(v.phase());
        }
        unwrap_phase(&mut out.phase);
        out.phase_deg = out.phase.iter().map(|&p| degrees(p)).collect();
        Ok(out)
    }

    /// The frequencies in Hz, `f = ω/2π`, converted as they are read (as
    /// [`FrequencyGrid::hz`]).
    ///
    /// ```
    /// use vibration::frequency::{Bode, FrequencyGrid};
    /// use vibration::{num_complex::Complex, units::Hertz};
    /// let grid = FrequencyGrid::linear(Hertz(1.0_f64), Hertz(3.0), 3)?;
    /// let bode = Bode::from_fn(&grid, |_| Ok(Complex::new(1.0, 0.0)))?;
    /// let hz: Vec<f64> = bode.hz().collect();
    /// assert!((hz[2] - 3.0).abs() < 1e-15);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn hz(&self) -> impl ExactSizeIterator<Item = T> + DoubleEndedIterator + Clone + '_ {
        self.omega.iter().map(|&w| RadPerSec(w).to_hz().value())
    }
}

/// Nyquist data: the real and imaginary parts of a complex response against frequency.
///
/// # Examples
///
/// ```
/// use vibration::frequency::{FrequencyGrid, FrequencyResponse, Nyquist};
/// use vibration::MassSpringDamper;
/// let h = FrequencyResponse::new(&MassSpringDamper::new(1.0_f64, 0.5, 1.0)?)?;
/// let grid = FrequencyGrid::linear(0.0, 2.0, 3)?;
/// let n = Nyquist::from_fn(&grid, |w| h.receptance(w))?;
/// assert_eq!((n.re[1], n.im[1]), (0.0, -2.0)); // −i/(cω₀) at ω₀ = 1
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct Nyquist<T> {
    /// Angular frequency ω (rad/s).
    pub omega: Vec<T>,
    /// `Re H`.
    pub re: Vec<T>,
    /// `Im H`.
    pub im: Vec<T>,
}

impl<T: Real> Nyquist<T> {
    /// Nyquist data of any complex response `h(ω)` over `grid`.
    ///
    /// # Errors
    ///
    /// The first error `h` returns.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::frequency::{FrequencyGrid, Nyquist};
    /// use vibration::num_complex::Complex;
    /// let grid = FrequencyGrid::linear(1.0_f64, 2.0, 2)?;
    /// let n = Nyquist::from_fn(&grid, |w| Ok(Complex::new(w, -w)))?;
    /// assert_eq!(n.im, vec![-1.0, -2.0]);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn from_fn(
        grid: &FrequencyGrid<T>,
        mut h: impl FnMut(T) -> Result<Complex<T>>,
    ) -> Result<Self> {
        let mut re = Vec::with_capacity(grid.len());
        let mut im = Vec::with_capacity(grid.len());
        for &w in grid.omega() {
            let v = h(w)?;
            re.push(v.re);
            im.push(v.im);
        }
        Ok(Self {
            omega: grid.omega().to_vec(),
            re,
            im,
        })
    }
}

/// Removes the jumps of more than π between neighbouring phases (rad) by adding
/// multiples of 2π, in place, so the phase of a sweep is continuous. The first value is
/// kept.
///
/// # Examples
///
/// ```
/// use vibration::frequency::unwrap_phase;
/// use std::f64::consts::PI;
/// let mut p = vec![-0.9 * PI, -0.99 * PI, 0.98 * PI, 0.9 * PI]; // wrapped at −π
/// unwrap_phase(&mut p);
/// assert!((p[2] + 1.02 * PI).abs() < 1e-12 && (p[3] + 1.1 * PI).abs() < 1e-12);
/// ```
pub fn unwrap_phase<T: Real>(phase: &mut [T]) {
    let two_pi = T::two_pi();
    let mut offset = T::zero();
    for i in 1..phase.len() {
        let raw_prev = phase[i - 1] - offset;
        let d = phase[i] - raw_prev;
        if d > T::pi() {
            offset -= two_pi * ((d + T::pi()) / two_pi).floor();
        } else if d < -T::pi() {
            offset += two_pi * ((-d + T::pi()) / two_pi).floor();
        }
        phase[i] += offset;
    }
}

impl<T: Real> FrequencyResponse<T> {
    /// Bode data of the receptance `H = X/F` over `grid` (magnitude in m/N).
    ///
    /// # Errors
    ///
    /// As [`receptance`](Self::receptance) at any grid point.
    ///
    /// # Examples
    ///
    /// See [`Bode`].
    pub fn bode(&self, grid: &FrequencyGrid<T>) -> Result<Bode<T>> {
        Bode::from_fn(grid, |w| self.receptance_at(w))
    }

    /// Nyquist data of the receptance over `grid`.
    ///
    /// # Errors
    ///
    /// As [`receptance`](Self::receptance) at any grid point.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::frequency::{FrequencyGrid, FrequencyResponse};
    /// use vibration::MassSpringDamper;
    /// let h = FrequencyResponse::new(&MassSpringDamper::new(1.0_f64, 0.5, 1.0)?)?;
    /// let n = h.nyquist(&FrequencyGrid::logarithmic(0.01, 100.0, 101)?)?;
    /// assert!(n.im.iter().all(|&im| im <= 0.0)); // a passive system never leads
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn nyquist(&self, grid: &FrequencyGrid<T>) -> Result<Nyquist<T>> {
        Nyquist::from_fn(grid, |w| self.receptance_at(w))
    }

    /// The receptance magnitude `|H|` (m/N) and phase `arg H ∈ [−π, 0]` (rad, not
    /// unwrapped: the receptance of one degree of freedom never leaves that range) at
    /// each `omega[i]` (rad/s), written into `magnitude[i]` and `phase[i]`. No
    /// allocation: this is the kernel of a large sweep.
    ///
    /// Where `|1/H|²` is a normal number the point takes a fast path with the plain form
    /// of the dynamic stiffness kernel, `1/√((k − mω²)² + (cω)²)` and `−atan2(cω, k − mω²)`
    /// (no `mul_add`, a library call on the default x86-64 target); it is backward stable
    /// (the roundings are relative perturbations of `m` and `ω` of one unit roundoff) and
    /// agrees with [`receptance`](Self::receptance) to a few ulps times the conditioning
    /// of `k − mω²`. Every other point goes through the scaled kernel.
    ///
    /// # Errors
    ///
    /// [`LengthMismatch`](VibrationError::LengthMismatch) if the three slices differ in
    /// length; as [`receptance`](Self::receptance) at the first bad point (the buffers
    /// are then filled up to it).
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{frequency::FrequencyResponse, MassSpringDamper};
    /// let h = FrequencyResponse::new(&MassSpringDamper::new(1.0_f64, 0.2, 4.0)?)?;
    /// let omega = [0.0, 2.0, 1e3];
    /// let (mut mag, mut phase) = ([0.0; 3], [0.0; 3]);
    /// h.magnitude_phase_into(&omega, &mut mag, &mut phase)?;
    /// assert_eq!((mag[0], phase[0]), (0.25, 0.0));
    /// assert_eq!((mag[1], phase[1]), (2.5, -std::f64::consts::FRAC_PI_2));
    /// assert!((mag[2] - 1e-6).abs() < 1e-11 && phase[2] < -3.14);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn magnitude_phase_into(
        &self,
        omega: &[T],
        magnitude: &mut [T],
        phase: &mut [T],
    ) -> Result<()> {
        if magnitude.len() != omega.len() || phase.len() != omega.len() {
            return Err(VibrationError::LengthMismatch {
                name: "sweep buffers (omega, magnitude, phase)",
                left: omega.len(),
                right: magnitude.len().min(phase.len()),
            });
        }
        let (m, c, k) = self.parameters();
        let (lo, hi) = (T::min_positive(), T::max_value().unwrap_or(T::one()));
        for ((&w, mag), ph) in omega.iter().zip(magnitude.iter_mut()).zip(phase.iter_mut()) {
            let Complex { re, im } = dynamic_stiffness(m, c, k, w);
            let n2 = re * re + im * im;
            // One test covers a bad ω (NaN, ∞ or negative ω gives n2 NaN/∞ or fails the
            // sign test) and |1/H|² outside the normal range; both go the careful way.
            if n2 >= lo && n2 <= hi && w >= T::zero() {
                *mag = T::one() / n2.sqrt();
                *ph = -(im.atan2(re));
            } else {
                let w = check_omega(w)?;
                let d = self.scaled(w)?.value();
                *mag = self.receptance_at(w)?.magnitude();
                *ph = -(d.im.atan2(d.re));
            }
        }
        Ok(())
    }

    /// The receptance at each `omega[i]` (rad/s), written into `out[i]`. No allocation.
    ///
    /// # Errors
    ///
    /// [`LengthMismatch`](VibrationError::LengthMismatch); as
    /// [`receptance`](Self::receptance) at the first bad point.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{frequency::FrequencyResponse, MassSpringDamper};
    /// use vibration::num_complex::Complex;
    /// let h = FrequencyResponse::new(&MassSpringDamper::new(1.0_f64, 0.0, 1.0)?)?;
    /// let mut out = [Complex::new(0.0, 0.0); 2];
    /// h.receptance_into(&[0.0, 2.0], &mut out)?;
    /// assert_eq!(out[1].re, -1.0 / 3.0);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn receptance_into(&self, omega: &[T], out: &mut [Complex<T>]) -> Result<()> {
        if out.len() != omega.len() {
            return Err(VibrationError::LengthMismatch {
                name: "sweep buffers (omega, out)",
                left: omega.len(),
                right: out.len(),
            });
        }
        for (&w, o) in omega.iter().zip(out.iter_mut()) {
            *o = self.receptance_at(check_omega(w)?)?;
        }
        Ok(())
    }
}
