//! Elastic response spectra of a sampled ground acceleration.

use super::{GroundMotion, NigamJennings};
use crate::Real;
use crate::error::{Result, VibrationError, non_negative, positive};
use crate::numerics::alloc;

/// Where the peaks of a response are looked for.
///
/// The response itself is always exact (the [`NigamJennings`] map of the piecewise-linear
/// record); only the instants at which it is inspected differ.
///
/// * [`Samples`](Self::Samples) (the default): the peaks over the sample instants
///   `t_k = k·dt`, the definition of most published spectra and of the crate's reference
///   data. When the period spans only a few samples (`T ≲ 10·dt`), the true peak usually
///   falls between samples and is missed: at `T = 2·dt` the sampled PSA can be tens of
///   percent low, which is why published tools disagree near PGA.
/// * [`Subdivided`](Self::Subdivided): also at `factor − 1` equally spaced instants
///   inside each interval, each evaluated **exactly** from the state at the left sample
///   (the input is the same straight line, so nothing is approximated and no rounding
///   accumulates). The peak found is within `O((dt/factor)²)` of the true continuous
///   peak, and never below the sampled one.
///
/// # Examples
///
/// ```
/// use vibration::structures::{GroundMotion, PeakSearch, ResponseSpectrum};
/// let a: Vec<f64> = (0..400).map(|k| (0.3 * k as f64).sin()).collect();
/// let g = GroundMotion::new(0.01, a)?;
/// let at = ResponseSpectrum::new(&g, &[0.03], &[0.05])?;
/// let fine =
///     ResponseSpectrum::with_peak_search(&g, &[0.03], &[0.05], PeakSearch::Subdivided { factor: 16 })?;
/// assert!(fine.get(0, 0).unwrap().sd >= at.get(0, 0).unwrap().sd);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[non_exhaustive]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum PeakSearch {
    /// Peaks over the sample instants only.
    #[default]
    Samples,
    /// Peaks over the samples and `factor − 1` exact interior instants per interval
    /// (`1 ≤ factor ≤` [`MAX_FACTOR`](Self::MAX_FACTOR); 1 is [`Samples`](Self::Samples)).
    Subdivided {
        /// Instants per sample interval.
        factor: usize,
    },
}

impl PeakSearch {
    /// The largest subdivision factor accepted.
    pub const MAX_FACTOR: usize = 1 << 16;

    fn factor(self) -> Result<usize> {
        match self {
            PeakSearch::Samples => Ok(1),
            PeakSearch::Subdivided { factor: 0 } => Err(VibrationError::NonPositive {
                name: "subdivision factor",
                value: 0.0,
            }),
            PeakSearch::Subdivided { factor } if factor > Self::MAX_FACTOR => {
                Err(VibrationError::OutOfRange {
                    name: "subdivision factor",
                    value: factor as f64,
                    range: "[1, 65536]",
                })
            }
            PeakSearch::Subdivided { factor } => Ok(factor),
        }
    }
}

/// One point of an elastic response spectrum: the peaks of the response of
/// `u'' + 2ζω u' + ω² u = −a_g(t)` from rest, `ω = 2π/T`.
///
/// | field | meaning | unit |
/// |---|---|---|
/// | `period` | `T` | s |
/// | `damping_ratio` | `ζ` | – |
/// | `sd` | `S_d = max |u|`, peak relative displacement | m |
/// | `psv` | pseudo-velocity `ω S_d` | m/s |
/// | `psa` | pseudo-acceleration `ω² S_d` | m/s² |
/// | `paa` | peak absolute acceleration `max |u'' + a_g| = max |2ζω u' + ω² u|` | m/s² |
/// | `time_sd`, `time_paa` | when the peaks occur (first occurrence) | s |
///
/// The maxima are over the instants chosen by [`PeakSearch`].
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct SpectralOrdinate<T> {
    /// The period T (s).
    pub period: T,
    /// The damping ratio ζ.
    pub damping_ratio: T,
    /// Peak relative displacement S_d (m).
    pub sd: T,
    /// Pseudo-velocity ω S_d (m/s).
    pub psv: T,
    /// Pseudo-acceleration ω² S_d (m/s²).
    pub psa: T,
    /// Peak absolute acceleration (m/s²).
    pub paa: T,
    /// The time of the displacement peak (s).
    pub time_sd: T,
    /// The time of the absolute-acceleration peak (s).
    pub time_paa: T,
}

/// The response of one oscillator to a record, at the instants of a [`PeakSearch`]
/// (`t_i = i·dt`, with `dt` the record's interval divided by the subdivision factor):
/// the time history behind a [`SpectralOrdinate`].
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct ResponseHistory<T> {
    /// The interval between the instants (s).
    pub dt: T,
    /// Relative displacement u (m).
    pub displacement: Vec<T>,
    /// Relative velocity u' (m/s).
    pub velocity: Vec<T>,
    /// Absolute acceleration u'' + a_g (m/s²).
    pub absolute_acceleration: Vec<T>,
}

/// The elastic response spectrum of a [`GroundMotion`]: one [`SpectralOrdinate`] per
/// period and damping ratio, each from the exact [`NigamJennings`] stepping of the
/// piecewise-linear record from rest (coefficients computed once per `(T, ζ)`, then
/// one 2×2 update per sample), with the peaks over the instants of a [`PeakSearch`].
///
/// Periods in s (`T > 0`); damping ratios `ζ ≥ 0`, including `ζ ≥ 1`.
///
/// # Examples
///
/// ```
/// use vibration::structures::{GroundMotion, ResponseSpectrum};
///
/// // Two seconds of a 2 Hz ground shake at 0.1 g.
/// let dt = 0.005_f64;
/// let a: Vec<f64> = (0..=400)
///     .map(|k| 0.981 * (2.0 * std::f64::consts::TAU * k as f64 * dt).sin())
///     .collect();
/// let g = GroundMotion::new(dt, a)?;
/// let s = ResponseSpectrum::new(&g, &[0.1, 0.5, 2.0], &[0.0, 0.05])?;
/// let resonant = s.get(1, 1).unwrap(); // T = 0.5 s, ζ = 5 %
/// assert_eq!(resonant.period, 0.5);
/// assert!(resonant.psa > 3.0 * g.peak_acceleration()); // resonance builds up
/// assert!((resonant.psv - resonant.sd * std::f64::consts::TAU / 0.5).abs() < 1e-15);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct ResponseSpectrum<T> {
    periods: Vec<T>,
    damping_ratios: Vec<T>,
    ordinates: Vec<SpectralOrdinate<T>>,
    search: PeakSearch,
}

impl<T: Real> ResponseSpectrum<T> {
    /// The spectrum of `record` at every `period` (s) and damping ratio, peaks over the
    /// sample instants ([`PeakSearch::Samples`]).
    ///
    /// # Errors
    ///
    /// [`Empty`](VibrationError::Empty) (`"periods"`, `"damping ratios"`) for an empty
    /// list; [`NonPositive`](VibrationError::NonPositive) or
    /// [`NonFinite`](VibrationError::NonFinite) (`"period"`) for a bad period;
    /// [`Negative`](VibrationError::Negative) or `NonFinite` (`"damping ratio"`);
    /// [`Overflow`](VibrationError::Overflow) for a period so short that `(2π/T)²`
    /// overflows; [`TooLarge`](VibrationError::TooLarge) (`"spectral ordinates"`) for
    /// more periods × damping ratios than memory holds (`requested: usize::MAX` if the
    /// product overflows), before any ordinate is computed.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::structures::{GroundMotion, ResponseSpectrum};
    /// use vibration::VibrationError;
    /// let g = GroundMotion::new(0.01_f64, vec![0.0, 1.0, 0.0])?;
    /// assert!(matches!(
    ///     ResponseSpectrum::new(&g, &[0.5, 0.0], &[0.05]),
    ///     Err(VibrationError::NonPositive { name: "period", .. })
    /// ));
    /// assert!(matches!(
    ///     ResponseSpectrum::new(&g, &[], &[0.05]),
    ///     Err(VibrationError::Empty { name: "periods" })
    /// ));
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn new(record: &GroundMotion<T>, periods: &[T], damping_ratios: &[T]) -> Result<Self> {
        Self::with_peak_search(record, periods, damping_ratios, PeakSearch::Samples)
    }

    /// As [`new`](Self::new), with the peaks looked for where `search` says.
    ///
    /// # Errors
    ///
    /// As [`new`](Self::new), and [`NonPositive`](VibrationError::NonPositive)
    /// (`"subdivision factor"`) for `Subdivided { factor: 0 }`,
    /// [`OutOfRange`](VibrationError::OutOfRange) above [`PeakSearch::MAX_FACTOR`].
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::structures::{GroundMotion, PeakSearch, ResponseSpectrum};
    /// // A triangular acceleration pulse, and an oscillator whose period is two samples.
    /// let g = GroundMotion::new(0.01_f64, vec![0.0, 1.0, 0.0, 0.0, 0.0, 0.0])?;
    /// let coarse = ResponseSpectrum::new(&g, &[0.02], &[0.0])?;
    /// let fine = ResponseSpectrum::with_peak_search(
    ///     &g, &[0.02], &[0.0], PeakSearch::Subdivided { factor: 50 })?;
    /// // The samples see the free vibration at one phase only: 34 % below its amplitude.
    /// let (c, f) = (coarse.get(0, 0).unwrap().sd, fine.get(0, 0).unwrap().sd);
    /// assert!(f > 1.5 * c);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn with_peak_search(
        record: &GroundMotion<T>,
        periods: &[T],
        damping_ratios: &[T],
        search: PeakSearch,
    ) -> Result<Self> {
        check_lists(periods, damping_ratios)?;
        let count = alloc::count("spectral ordinates", periods.len(), damping_ratios.len())?;
        let mut ordinates = alloc::with_capacity("spectral ordinates", count)?;
        for &t in periods {
            for &z in damping_ratios {
                ordinates.push(spectral_ordinate(record, t, z, search)?);
            }
        }
        Ok(Self {
            periods: periods.to_vec(),
            damping_ratios: damping_ratios.to_vec(),
            ordinates,
            search,
        })
    }

    /// The periods (s).
    pub fn periods(&self) -> &[T] {
        &self.periods
    }

    /// The damping ratios.
    pub fn damping_ratios(&self) -> &[T] {
        &self.damping_ratios
    }

    /// Where the peaks were looked for.
    pub fn peak_search(&self) -> PeakSearch {
        self.search
    }

    /// Every ordinate, period-major: index `i·(number of ratios) + j` for period `i`
    /// and damping ratio `j`.
    pub fn ordinates(&self) -> &[SpectralOrdinate<T>] {
        &self.ordinates
    }

    /// The ordinate at period index `i` and damping-ratio index `j`, if both exist.
    pub fn get(&self, i: usize, j: usize) -> Option<&SpectralOrdinate<T>> {
        let nz = self.damping_ratios.len();
        (i < self.periods.len() && j < nz).then(|| &self.ordinates[i * nz + j])
    }

    /// The spectrum curve for damping-ratio index `j`: one ordinate per period, in the
    /// order of [`periods`](Self::periods) (empty if `j` is out of range).
    ///
    /// ```
    /// use vibration::structures::{GroundMotion, ResponseSpectrum};
    /// let g = GroundMotion::new(0.01_f64, vec![0.0, 1.0, -1.0, 0.0])?;
    /// let s = ResponseSpectrum::new(&g, &[0.1, 0.2, 0.3], &[0.02, 0.05])?;
    /// let psa: Vec<f64> = s.curve(1).map(|o| o.psa).collect();
    /// assert_eq!(psa.len(), 3);
    /// assert_eq!(s.curve(2).count(), 0);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn curve(&self, j: usize) -> impl Iterator<Item = &SpectralOrdinate<T>> + '_ {
        let nz = self.damping_ratios.len();
        let ok = j < nz;
        self.ordinates
            .iter()
            .skip(j)
            .step_by(nz)
            .take(if ok { self.periods.len() } else { 0 })
    }
}

fn check_lists<T: Real>(periods: &[T], damping_ratios: &[T]) -> Result<()> {
    if periods.is_empty() {
        return Err(VibrationError::Empty { name: "periods" });
    }
    if damping_ratios.is_empty() {
        return Err(VibrationError::Empty {
            name: "damping ratios",
        });
    }
    for &t in periods {
        positive("period", t)?;
    }
    for &z in damping_ratios {
        non_negative("damping ratio", z)?;
    }
    Ok(())
}

/// The validated oscillator `(ω, ζ)` of `period` and `zeta`, and the subdivision factor
/// of `search`.
fn oscillator<T: Real>(period: T, zeta: T, search: PeakSearch) -> Result<(T, T, usize)> {
    let period = positive("period", period)?;
    let zeta = non_negative("damping ratio", zeta)?;
    let factor = search.factor()?;
    let omega = T::two_pi() / period;
    if !omega.finite() {
        return Err(VibrationError::Overflow {
            quantity: "ω = 2π/T",
        });
    }
    Ok((omega, zeta, factor))
}

/// The steppers for one oscillator: the full interval, and the partial ones
/// `j·dt/factor`, `j = 1 … factor−1`.
fn steppers<T: Real>(
    record: &GroundMotion<T>,
    period: T,
    zeta: T,
    search: PeakSearch,
) -> Result<(NigamJennings<T>, Vec<NigamJennings<T>>, usize)> {
    let (omega, zeta, factor) = oscillator(period, zeta, search)?;
    let dt = record.dt();
    let full = NigamJennings::new(omega, zeta, dt)?;
    let mut partial = alloc::with_capacity("subdivision steppers", factor - 1)?;
    for j in 1..factor {
        let h = dt * T::lit(j as f64) / T::lit(factor as f64);
        partial.push(NigamJennings::new(omega, zeta, h)?);
    }
    Ok((full, partial, factor))
}

/// Drives one oscillator through the record from rest, calling `visit(index, u, v)` at
/// every instant of the search (index in units of `dt/factor`).
fn drive<T: Real>(
    record: &GroundMotion<T>,
    full: &NigamJennings<T>,
    partial: &[NigamJennings<T>],
    mut visit: impl FnMut(usize, T, T),
) {
    let factor = partial.len() + 1;
    let a = record.samples();
    let (mut u, mut v) = (T::zero(), T::zero());
    visit(0, u, v);
    let inv = T::one() / T::lit(factor as f64);
    for (k, w) in a.windows(2).enumerate() {
        let (a0, a1) = (w[0], w[1]);
        for (j, s) in partial.iter().enumerate() {
            let frac = T::lit((j + 1) as f64) * inv;
            let aj = a0 + (a1 - a0) * frac;
            let (uj, vj) = s.step(u, v, a0, aj);
            visit(k * factor + j + 1, uj, vj);
        }
        (u, v) = full.step(u, v, a0, a1);
        visit((k + 1) * factor, u, v);
    }
}

/// One spectral ordinate: the peaks of the oscillator of period `period` (s) and damping
/// ratio `zeta` under `record`, over the instants of `search`.
///
/// # Errors
///
/// As [`ResponseSpectrum::with_peak_search`].
///
/// # Examples
///
/// ```
/// use vibration::structures::{spectral_ordinate, GroundMotion, PeakSearch};
/// // A very long period: the mass stays put, S_d is the peak ground displacement
/// // (to O((ωt)²) = 4e-8 here, undamped).
/// let g = GroundMotion::new(0.01_f64, (0..300).map(|k| (0.05 * k as f64).sin()).collect())?;
/// let o = spectral_ordinate(&g, 1e5, 0.0, PeakSearch::Samples)?;
/// assert!((o.sd / g.peak_displacement() - 1.0).abs() < 4e-8);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
pub fn spectral_ordinate<T: Real>(
    record: &GroundMotion<T>,
    period: T,
    zeta: T,
    search: PeakSearch,
) -> Result<SpectralOrdinate<T>> {
    let (full, partial, factor) = steppers(record, period, zeta, search)?;
    let (mut sd, mut isd) = (T::zero(), 0usize);
    let (mut paa, mut ipaa) = (T::zero(), 0usize);
    let mut finite = true;
    let (w2, cw) = (
        full.omega().value() * full.omega().value(),
        T::lit(2.0) * zeta * full.omega().value(),
    );
    drive(record, &full, &partial, |i, u, v| {
        let au = u.abs();
        if au > sd {
            sd = au;
            isd = i;
        }
        let aa = (cw * v + w2 * u).abs();
        finite &= au.finite() && aa.finite();
        if aa > paa {
            paa = aa;
            ipaa = i;
        }
    });
    let omega = full.omega().value();
    let h = record.dt() / T::lit(factor as f64);
    let o = SpectralOrdinate {
        period,
        damping_ratio: zeta,
        sd,
        psv: omega * sd,
        psa: w2 * sd,
        paa,
        time_sd: h * T::lit(isd as f64),
        time_paa: h * T::lit(ipaa as f64),
    };
    if !(finite && o.sd.finite() && o.psa.finite() && o.paa.finite()) {
        return Err(VibrationError::Overflow {
            quantity: "response spectrum",
        });
    }
    Ok(o)
}

/// The time history behind a spectral ordinate: relative displacement, relative velocity
/// and absolute acceleration of the oscillator of period `period` (s) and damping ratio
/// `zeta` under `record`, from rest, at the instants of `search`.
///
/// # Errors
///
/// As [`spectral_ordinate`]; [`Overflow`](VibrationError::Overflow) if the response is
/// not representable; [`TooLarge`](VibrationError::TooLarge) (`"response history"`)
/// for more instants `(N − 1)·factor + 1` than memory holds (`requested: usize::MAX`
/// if the count overflows), before any step.
///
/// # Examples
///
/// ```
/// use vibration::structures::{response_history, spectral_ordinate, GroundMotion, PeakSearch};
/// let g = GroundMotion::new(0.02_f64, (0..200).map(|k| (0.2 * k as f64).cos()).collect())?;
/// let h = response_history(&g, 0.6, 0.05, PeakSearch::Samples)?;
/// let o = spectral_ordinate(&g, 0.6, 0.05, PeakSearch::Samples)?;
/// let peak = h.displacement.iter().fold(0.0_f64, |m, u| m.max(u.abs()));
/// assert_eq!(peak, o.sd);
/// assert_eq!(h.displacement.len(), 200);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
pub fn response_history<T: Real>(
    record: &GroundMotion<T>,
    period: T,
    zeta: T,
    search: PeakSearch,
) -> Result<ResponseHistory<T>> {
    let (_, _, factor) = oscillator(period, zeta, search)?;
    let name = "response history";
    let n = alloc::count(name, record.len() - 1, factor)?
        .checked_add(1)
        .ok_or(VibrationError::TooLarge {
            name,
            requested: usize::MAX,
        })?;
    let mut h = ResponseHistory {
        dt: record.dt() / T::lit(factor as f64),
        displacement: alloc::with_capacity(name, n)?,
        velocity: alloc::with_capacity(name, n)?,
        absolute_acceleration: alloc::with_capacity(name, n)?,
    };
    let (full, partial, _) = steppers(record, period, zeta, search)?;
    drive(record, &full, &partial, |_, u, v| {
        h.displacement.push(u);
        h.velocity.push(v);
        h.absolute_acceleration
            .push(full.absolute_acceleration(u, v));
    });
    let ok = h
        .displacement
        .iter()
        .chain(&h.velocity)
        .chain(&h.absolute_acceleration)
        .all(|x| x.finite());
    if !ok {
        return Err(VibrationError::Overflow {
            quantity: "response history",
        });
    }
    Ok(h)
}
