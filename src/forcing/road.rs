//! Road profiles `z_r(t)` and the load they put on a [`QuarterCar`] through its tyre.

use super::{Load, Sampled};
#[cfg(doc)]
use crate::VibrationError;
use crate::error::{Result, finite, non_negative, positive, representable};
use crate::numerics::scale::phase_sin_cos;
use crate::units::{Hertz, RadPerSec};
use crate::{QuarterCar, Real};

/// A road height under the tyre as a function of time: `z_r(t)` (m) and its rate
/// `z_r'(t)` (m/s), for a car driving over it (time `t` in s).
///
/// # Examples
///
/// ```
/// use vibration::forcing::{Bump, RoadProfile};
/// let b = Bump::half_sine(0.1_f64, 0.5, 5.0)?; // 0.1 m high, 0.5 m long, at 5 m/s
/// assert_eq!(b.duration(), 0.1);
/// assert!((b.height(0.05) - 0.1).abs() < 1e-15); // the top, halfway over
/// assert!(b.rate(0.05).abs() < 1e-15);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
pub trait RoadProfile<T: Real> {
    /// Road height `z_r(t)` in m.
    ///
    /// ```
    /// use vibration::forcing::{HarmonicRoad, RoadProfile};
    /// assert_eq!(HarmonicRoad::new(0.02_f64, 3.0, 0.0)?.height(0.0), 0.02);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn height(&self, t: T) -> T;
    /// Rate of rise `z_r'(t)` in m/s.
    ///
    /// ```
    /// use vibration::forcing::{HarmonicRoad, RoadProfile};
    /// assert_eq!(HarmonicRoad::new(0.02_f64, 3.0, 0.0)?.rate(0.0), 0.0);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn rate(&self, t: T) -> T;
    /// The first time strictly after `after` where `z_r` or a derivative jumps (the
    /// edges of a bump, the knots of a sampled profile); `None` if none.
    ///
    /// ```
    /// use vibration::forcing::{Bump, RoadProfile};
    /// let b = Bump::half_sine(0.1_f64, 0.5, 5.0)?;
    /// assert_eq!(b.next_discontinuity(-1.0), Some(0.0));
    /// assert_eq!(b.next_discontinuity(0.0), Some(0.1));
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn next_discontinuity(&self, after: T) -> Option<T> {
        let _ = after;
        None
    }
    /// The first of the [`next_discontinuity`](Self::next_discontinuity) times after
    /// `after` at which the height itself jumps (a step in the road); the others are
    /// kinks of the height. By default every declared time.
    ///
    /// ```
    /// use vibration::forcing::{Bump, RoadProfile};
    /// let b = Bump::half_sine(0.1_f64, 0.5, 5.0)?;
    /// assert_eq!(b.next_jump(-1.0), None); // the height is continuous at both edges
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn next_jump(&self, after: T) -> Option<T> {
        self.next_discontinuity(after)
    }
    /// The first of the [`next_discontinuity`](Self::next_discontinuity) times after
    /// `after` at which the height or the rate `z_r'` jumps (what a damped tyre feels as
    /// a jump of its force). By default every declared time.
    ///
    /// ```
    /// use vibration::forcing::{Bump, RoadProfile};
    /// let b = Bump::half_sine(0.1_f64, 0.5, 5.0)?;
    /// assert_eq!(b.next_rate_jump(-1.0), Some(0.0)); // the slope jumps at the edges
    /// assert_eq!(Bump::cosine(0.1_f64, 0.5, 5.0)?.next_rate_jump(-1.0), None);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn next_rate_jump(&self, after: T) -> Option<T> {
        self.next_discontinuity(after)
    }
}

/// A harmonic road `z_r(t) = Z cos(ω t + φ)`: amplitude `Z` in m, ω in **rad/s**, φ in
/// rad. A sinusoidal surface of wavelength λ driven at speed V has `ω = 2π V/λ`
/// ([`from_wavelength`](Self::from_wavelength)).
///
/// # Examples
///
/// ```
/// use vibration::forcing::{HarmonicRoad, RoadProfile};
/// let r = HarmonicRoad::from_wavelength(0.01_f64, 2.0, 10.0)?; // λ = 2 m at 10 m/s
/// assert!((r.omega() - 10.0 * std::f64::consts::PI).abs() < 1e-12);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HarmonicRoad<T> {
    amplitude: T,
    omega: T,
    phase: T,
}

impl<T: Real> HarmonicRoad<T> {
    /// `Z cos(ω t + φ)` (Z in m, `omega` a plain number in rad/s or a
    /// [`Hertz`](crate::units::Hertz), φ in rad).
    ///
    /// # Errors
    ///
    /// [`NonFinite`](VibrationError::NonFinite), [`Negative`](VibrationError::Negative)
    /// for ω < 0, [`Overflow`](VibrationError::Overflow) if the rate amplitude `Zω` is
    /// not representable.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::forcing::HarmonicRoad;
    /// assert!(HarmonicRoad::new(0.01_f64, -1.0, 0.0).is_err());
    /// assert!(HarmonicRoad::new(1e300_f64, 1e10, 0.0).is_err()); // Zω = 1e310 m/s
    /// ```
    pub fn new(amplitude: T, omega: impl Into<RadPerSec<T>>, phase: T) -> Result<Self> {
        let amplitude = finite("road amplitude", amplitude)?;
        let omega = non_negative("omega", omega.into().value())?;
        representable("road rate amplitude", amplitude * omega)?;
        Ok(Self {
            amplitude,
            omega,
            phase: finite("phase", phase)?,
        })
    }

    /// A sinusoidal surface of amplitude `amplitude` (m) and wavelength `wavelength`
    /// (m) driven over at `speed` (m/s): `ω = 2π V/λ`, `φ = 0`.
    ///
    /// # Errors
    ///
    /// [`NonPositive`](VibrationError::NonPositive) for a wavelength ≤ 0,
    /// [`Negative`](VibrationError::Negative) for a negative speed, and as
    /// [`new`](Self::new).
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::forcing::HarmonicRoad;
    /// assert!(HarmonicRoad::from_wavelength(0.01_f64, 0.0, 10.0).is_err());
    /// ```
    pub fn from_wavelength(amplitude: T, wavelength: T, speed: T) -> Result<Self> {
        let l = positive("wavelength", wavelength)?;
        let v = non_negative("speed", speed)?;
        Self::new(amplitude, T::two_pi() * v / l, T::zero())
    }

    /// Angular frequency ω in **rad/s**.
    ///
    /// ```
    /// use vibration::forcing::HarmonicRoad;
    /// assert_eq!(HarmonicRoad::new(0.01_f64, 3.0, 0.0)?.omega(), 3.0);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn omega(&self) -> T {
        self.omega
    }

    /// Amplitude Z in m.
    ///
    /// ```
    /// use vibration::forcing::HarmonicRoad;
    /// assert_eq!(HarmonicRoad::new(0.01_f64, 3.0, 0.0)?.amplitude(), 0.01);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn amplitude(&self) -> T {
        self.amplitude
    }
}

impl<T: Real> RoadProfile<T> for HarmonicRoad<T> {
    #[inline]
    fn height(&self, t: T) -> T {
        self.amplitude * phase_sin_cos(self.omega, t, T::zero(), self.phase).1
    }
    #[inline]
    fn rate(&self, t: T) -> T {
        -self.amplitude * self.omega * phase_sin_cos(self.omega, t, T::zero(), self.phase).0
    }
}

/// The shape of a [`Bump`].
///
/// # Examples
///
/// ```
/// use vibration::forcing::{Bump, BumpShape};
/// assert_eq!(Bump::cosine(0.1_f64, 0.5, 5.0)?.shape(), BumpShape::Cosine);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum BumpShape {
    /// `h sin(π s/L)` over the length: the height is continuous, the slope jumps at
    /// both ends.
    HalfSine,
    /// `h (1 − cos(2π s/L))/2` (a haversine): height and slope are continuous, the
    /// curvature jumps at both ends.
    Cosine,
}

/// A speed bump of height `h` (m) and length `L` (m) crossed at speed `V` (m/s),
/// starting at time `t₀` (s): with `τ = t − t₀` and duration `T = L/V`,
///
/// ```text
/// half-sine: z_r = h sin(π τ/T)             for 0 ≤ τ ≤ T, 0 otherwise
/// cosine:    z_r = h (1 − cos(2π τ/T))/2   for 0 ≤ τ ≤ T, 0 otherwise
/// ```
///
/// It declares its two edges as discontinuities. (For a speed in km/h divide by 3.6.)
///
/// # Examples
///
/// ```
/// use vibration::forcing::{Bump, RoadProfile};
/// let b = Bump::half_sine(0.1_f64, 0.5, 20.0 / 3.6)?.starting_at(1.0)?; // 20 km/h
/// assert!((b.duration() - 0.09).abs() < 1e-15);
/// assert_eq!(b.height(0.99), 0.0);
/// assert!((b.height(1.045) - 0.1).abs() < 1e-12);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bump<T> {
    height: T,
    duration: T,
    /// π/T (rad/s).
    omega: T,
    start: T,
    shape: BumpShape,
}

impl<T: Real> Bump<T> {
    /// A bump of `shape`, height `height` (m), length `length` (m), crossed at `speed`
    /// (m/s) from `t = 0`.
    ///
    /// # Errors
    ///
    /// [`NonFinite`](VibrationError::NonFinite) for NaN or infinite input,
    /// [`NonPositive`](VibrationError::NonPositive) for a length or speed ≤ 0,
    /// [`Overflow`](VibrationError::Overflow) if `L/V`, `πV/L` or the rate amplitude
    /// `hπV/L` is not representable (or `L/V` or `πV/L` underflows to 0).
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::forcing::{Bump, BumpShape};
    /// assert!(Bump::new(BumpShape::HalfSine, 0.1_f64, 0.5, 0.0).is_err());
    /// assert!(Bump::new(BumpShape::Cosine, 0.1_f64, 0.5, 2.0).is_ok());
    /// ```
    pub fn new(shape: BumpShape, height: T, length: T, speed: T) -> Result<Self> {
        let height = finite("bump height", height)?;
        let length = positive("bump length", length)?;
        let speed = positive("speed", speed)?;
        let duration = representable("bump duration", length / speed)?;
        let omega = representable("bump frequency", T::pi() * speed / length)?;
        if duration == T::zero() || omega == T::zero() {
            return Err(crate::VibrationError::Overflow {
                quantity: "bump duration",
            });
        }
        // The rate is at most hω (half-sine) or hω (cosine: hω sin 2ωτ).
        representable("bump rate amplitude", height * omega)?;
        Ok(Self {
            height,
            duration,
            omega,
            start: T::zero(),
            shape,
        })
    }

    /// A half-sine bump (see [`new`](Self::new)).
    ///
    /// # Errors
    ///
    /// As [`new`](Self::new).
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::forcing::{Bump, RoadProfile};
    /// let b = Bump::half_sine(0.1_f64, 0.5, 10.0)?;
    /// assert!((b.rate(0.0) - 0.1 * std::f64::consts::PI * 10.0 / 0.5).abs() < 1e-12);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn half_sine(height: T, length: T, speed: T) -> Result<Self> {
        Self::new(BumpShape::HalfSine, height, length, speed)
    }

    /// A cosine (haversine) bump (see [`new`](Self::new)).
    ///
    /// # Errors
    ///
    /// As [`new`](Self::new).
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::forcing::{Bump, RoadProfile};
    /// let b = Bump::cosine(0.1_f64, 0.5, 10.0)?;
    /// assert_eq!(b.rate(0.0), 0.0); // a smooth start
    /// assert!((b.height(0.025) - 0.1).abs() < 1e-15);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn cosine(height: T, length: T, speed: T) -> Result<Self> {
        Self::new(BumpShape::Cosine, height, length, speed)
    }

    /// Returns a copy that reaches the bump at `start` (s).
    ///
    /// # Errors
    ///
    /// [`NonFinite`](VibrationError::NonFinite) for NaN or infinite `start`,
    /// [`Overflow`](VibrationError::Overflow) if the end time `start + L/V` is not
    /// representable.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::forcing::{Bump, RoadProfile};
    /// let b = Bump::half_sine(0.1_f64, 0.5, 10.0)?.starting_at(2.0)?;
    /// assert_eq!(b.next_discontinuity(0.0), Some(2.0));
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn starting_at(self, start: T) -> Result<Self> {
        let start = finite("bump start", start)?;
        representable("bump end time", start + self.duration)?;
        Ok(Self { start, ..self })
    }

    /// Time `L/V` (s) the tyre takes to cross the bump.
    ///
    /// ```
    /// use vibration::forcing::Bump;
    /// assert_eq!(Bump::half_sine(0.1_f64, 0.5, 10.0)?.duration(), 0.05);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn duration(&self) -> T {
        self.duration
    }

    /// The angular frequency `ω = π/T = πV/L` (rad/s) of the bump's half sine: the
    /// half-sine bump is `h sin(ωτ)`, the cosine bump `h sin²(ωτ) = h(1 − cos 2ωτ)/2`,
    /// `0 ≤ τ ≤ T` (the cosine bump's profile oscillates at `2ω`).
    ///
    /// ```
    /// use vibration::forcing::Bump;
    /// let b = Bump::half_sine(0.1_f64, 0.5, 10.0)?; // T = 0.05 s
    /// assert!((b.omega() - std::f64::consts::PI / 0.05).abs() < 1e-12); // 20π rad/s
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn omega(&self) -> T {
        self.omega
    }

    /// The frequency of the bump's half sine in Hz, `f = ω/2π = V/(2L) = 1/(2T)`
    /// (see [`omega`](Self::omega)).
    ///
    /// ```
    /// use vibration::forcing::Bump;
    /// let b = Bump::half_sine(0.1_f64, 0.5, 10.0)?; // T = 0.05 s
    /// assert!((b.hz().value() - 10.0).abs() < 1e-12);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn hz(&self) -> Hertz<T> {
        RadPerSec(self.omega).to_hz()
    }

    /// The shape.
    ///
    /// ```
    /// use vibration::forcing::{Bump, BumpShape};
    /// assert_eq!(Bump::half_sine(0.1_f64, 0.5, 10.0)?.shape(), BumpShape::HalfSine);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn shape(&self) -> BumpShape {
        self.shape
    }

    /// Time since the start, if on the bump: `start ≤ t < start + duration`, the two
    /// declared discontinuities, so that the profile is right-continuous at both (an
    /// adaptive step that lands on the end restarts with the rate after it, 0).
    #[inline]
    fn on(&self, t: T) -> Option<T> {
        (t >= self.start && t < self.start + self.duration).then_some(t - self.start)
    }
}

impl<T: Real> RoadProfile<T> for Bump<T> {
    #[inline]
    fn height(&self, t: T) -> T {
        match (self.on(t), self.shape) {
            (None, _) => T::zero(),
            (Some(tau), BumpShape::HalfSine) => self.height * (self.omega * tau).sin(),
            (Some(tau), BumpShape::Cosine) => {
                // (1 − cos 2θ)/2 = sin²θ, without cancellation near the edges.
                let s = (self.omega * tau).sin();
                self.height * s * s
            }
        }
    }
    #[inline]
    fn rate(&self, t: T) -> T {
        match (self.on(t), self.shape) {
            (None, _) => T::zero(),
            (Some(tau), BumpShape::HalfSine) => self.height * self.omega * (self.omega * tau).cos(),
            (Some(tau), BumpShape::Cosine) => {
                self.height * self.omega * (T::lit(2.0) * self.omega * tau).sin()
            }
        }
    }
    fn next_discontinuity(&self, after: T) -> Option<T> {
        let end = self.start + self.duration;
        [self.start, end].into_iter().find(|&e| e > after)
    }
    /// None: both shapes start and end at height 0.
    fn next_jump(&self, _after: T) -> Option<T> {
        None
    }
    /// The edges of a half-sine (its slope jumps there); none for the cosine shape.
    fn next_rate_jump(&self, after: T) -> Option<T> {
        match self.shape {
            BumpShape::HalfSine => self.next_discontinuity(after),
            BumpShape::Cosine => None,
        }
    }
}

/// A measured road profile: heights `z_r` (m) sampled in time, interpolated linearly
/// (the rate is the slope of the current segment), 0 outside the record. Every sample
/// is a declared discontinuity (of the rate).
///
/// # Examples
///
/// ```
/// use vibration::forcing::{RoadProfile, SampledRoad};
/// let r = SampledRoad::uniform(0.0_f64, 0.1, vec![0.0, 0.01, 0.0])?;
/// assert!((r.height(0.05) - 0.005).abs() < 1e-15);
/// assert!((r.rate(0.05) - 0.1).abs() < 1e-14);
/// assert!((r.rate(0.15) + 0.1).abs() < 1e-14);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct SampledRoad<T> {
    table: Sampled<T>,
}

impl<T: Real> SampledRoad<T> {
    /// A profile from sample `times` (s, strictly increasing) and `heights` (m).
    ///
    /// # Errors
    ///
    /// As [`Sampled::new`]; [`Overflow`](VibrationError::Overflow) if the slope (the
    /// rate, m/s) of a segment is not representable.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::forcing::SampledRoad;
    /// assert!(SampledRoad::new(vec![0.0_f64, 0.0], vec![0.0, 1.0]).is_err());
    /// ```
    pub fn new(times: Vec<T>, heights: Vec<T>) -> Result<Self> {
        Self::checked(Sampled::new(times, heights)?)
    }

    /// A profile of `heights` (m) sampled every `dt` s from `start`.
    ///
    /// # Errors
    ///
    /// As [`Sampled::uniform`]; [`Overflow`](VibrationError::Overflow) if the slope (the
    /// rate, m/s) of a segment is not representable.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::forcing::SampledRoad;
    /// assert!(SampledRoad::uniform(0.0_f64, -0.1, vec![0.0, 1.0]).is_err());
    /// assert!(SampledRoad::uniform(0.0_f64, 5e-324, vec![0.0, 1.0]).is_err()); // 2e323 m/s
    /// ```
    pub fn uniform(start: T, dt: T, heights: Vec<T>) -> Result<Self> {
        Self::checked(Sampled::uniform(start, dt, heights)?)
    }

    /// The profile of a validated table whose every segment slope (the rate) is
    /// representable.
    fn checked(table: Sampled<T>) -> Result<Self> {
        let (ts, zs) = (table.times(), table.values());
        for i in 1..ts.len() {
            representable("road rate", slope(ts, zs, i))?;
        }
        Ok(Self { table })
    }
}

/// The slope of segment `i` (from sample `i − 1` to `i`).
#[inline]
fn slope<T: Real>(ts: &[T], zs: &[T], i: usize) -> T {
    (zs[i] - zs[i - 1]) / (ts[i] - ts[i - 1])
}

impl<T: Real> RoadProfile<T> for SampledRoad<T> {
    fn height(&self, t: T) -> T {
        super::Forcing::force(&self.table, t)
    }
    fn rate(&self, t: T) -> T {
        let (ts, zs) = (self.table.times(), self.table.values());
        let n = ts.len();
        if !(t >= ts[0] && t < ts[n - 1]) {
            return T::zero();
        }
        let i = ts.partition_point(|&s| s <= t);
        slope(ts, zs, i)
    }
    fn next_discontinuity(&self, after: T) -> Option<T> {
        super::Forcing::next_discontinuity(&self.table, after)
    }
    /// The ends of the record where its height is not 0.
    fn next_jump(&self, after: T) -> Option<T> {
        super::Forcing::next_jump(&self.table, after)
    }
}

/// The load of a road profile on a [`QuarterCar`] through its tyre:
/// `f(t) = [0, k_t z_r(t) + c_t z_r'(t)]` (N), as
/// [`QuarterCar::road_force`] for every `t`.
///
/// # Examples
///
/// ```
/// use vibration::forcing::{Bump, Load, RoadInput};
/// use vibration::{QuarterCar, QuarterCarParameters};
/// let car = QuarterCar::new(QuarterCarParameters {
///     sprung_mass: 300.0_f64, unsprung_mass: 40.0, suspension_stiffness: 2e4,
///     suspension_damping: 1.5e3, tyre_stiffness: 2e5, tyre_damping: 0.0,
/// })?;
/// let road = RoadInput::new(&car, Bump::half_sine(0.1, 0.5, 5.0)?);
/// let mut f = [0.0; 2];
/// road.write(0.05, &mut f); // on top of the bump
/// assert_eq!(f[0], 0.0);
/// assert!((f[1] - 2e4).abs() < 1e-9); // k_t · 0.1 m
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct RoadInput<T, R> {
    profile: R,
    kt: T,
    ct: T,
}

impl<T: Real, R: RoadProfile<T>> RoadInput<T, R> {
    /// The road `profile` under the tyre of `car` (its tyre stiffness and damping).
    ///
    /// ```
    /// use vibration::forcing::{HarmonicRoad, Load, RoadInput};
    /// # let car = vibration::QuarterCar::new(vibration::QuarterCarParameters { sprung_mass: 300.0_f64, unsprung_mass: 40.0, suspension_stiffness: 2e4, suspension_damping: 1.5e3, tyre_stiffness: 2e5, tyre_damping: 0.0 })?;
    /// let road = RoadInput::new(&car, HarmonicRoad::new(0.01, 5.0, 0.0)?);
    /// assert_eq!(road.dof(), 2);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn new(car: &QuarterCar<T>, profile: R) -> Self {
        let p = car.parameters();
        Self {
            profile,
            kt: p.tyre_stiffness,
            ct: p.tyre_damping,
        }
    }

    /// The road profile.
    ///
    /// ```
    /// use vibration::forcing::{HarmonicRoad, RoadInput};
    /// # let car = vibration::QuarterCar::new(vibration::QuarterCarParameters { sprung_mass: 300.0_f64, unsprung_mass: 40.0, suspension_stiffness: 2e4, suspension_damping: 1.5e3, tyre_stiffness: 2e5, tyre_damping: 0.0 })?;
    /// let road = RoadInput::new(&car, HarmonicRoad::new(0.01, 5.0, 0.0)?);
    /// assert_eq!(road.profile().omega(), 5.0);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn profile(&self) -> &R {
        &self.profile
    }
}

impl<T: Real, R: RoadProfile<T>> Load<T> for RoadInput<T, R> {
    fn dof(&self) -> usize {
        2
    }
    #[inline]
    fn add_to(&self, t: T, f: &mut [T]) {
        let z = self.kt * self.profile.height(t);
        f[1] += if self.ct == T::zero() {
            z
        } else {
            z + self.ct * self.profile.rate(t)
        };
    }
    fn next_discontinuity(&self, after: T) -> Option<T> {
        self.profile.next_discontinuity(after)
    }
    /// Where the height jumps, and with tyre damping also where the rate jumps.
    fn next_jump(&self, after: T) -> Option<T> {
        if self.ct == T::zero() {
            self.profile.next_jump(after)
        } else {
            self.profile.next_rate_jump(after)
        }
    }
}
