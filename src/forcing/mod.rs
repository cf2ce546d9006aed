//! Inputs: scalar forcings `F(t)` (harmonic, step, pulse, rotating unbalance at constant
//! speed or running up, swept sines, periodic inputs as Fourier series, sums, closures,
//! sampled tables) and loads `f(t)` for n degrees of freedom (a force at one
//! coordinate, an influence vector, ground acceleration, road profiles under a quarter
//! car).
//!
//! A [`Forcing`] is a scalar function of time in the units of the system's force (N for a
//! mass-spring-damper, V for a series RLC, …), evaluated without allocating. The closed
//! forms in [`analytic`](crate::analytic) take the specific types they have formulas for
//! ([`Harmonic`], [`Step`]).
//!
//! A [`Load`] writes the generalized force vector `f(t)` of `M x'' + C x' + K x = f(t)`
//! into a buffer, without allocating, and declares its discontinuities (a step's
//! switch-on, a pulse's edges, a table's knots, a bump's ends) so that adaptive
//! integrators stop on them. Every scalar input here is a one-degree-of-freedom load as
//! is; for more degrees of freedom:
//!
//! | load | `f(t)` |
//! |---|---|
//! | [`AtDof`] | `F(t)` at one coordinate, 0 elsewhere |
//! | [`Influence`] | `r F(t)` for a fixed vector `r`; ground acceleration `−M ι a_g(t)` |
//! | [`RoadInput`] | `[0, k_t z_r + c_t z_r']` for a quarter car on a [`RoadProfile`] ([`HarmonicRoad`], [`Bump`], [`SampledRoad`]) |
//! | [`Sum`] | `f₁(t) + f₂(t)` ([`Load::plus`]) |
//! | [`load_fn`] | any closure |
//!
//! ```
//! use vibration::forcing::{Forcing, Harmonic, Load, Step};
//! let f = Harmonic::cosine(2.0_f64, 3.0)?.plus(Step::new(1.0, 0.5)?); // F(t), a Sum
//! let mut buf = [0.0];
//! f.write(1.0, &mut buf); // the same input as a one-DOF load
//! assert_eq!(buf[0], f.force(1.0));
//! assert_eq!(Forcing::next_discontinuity(&f, 0.0), Some(0.5));
//! # Ok::<(), vibration::VibrationError>(())
//! ```

use crate::Real;

mod chirp;
mod fourier;
mod harmonic;
mod load;
mod pulse;
mod road;
mod sampled;
mod step;
mod unbalance;

pub use chirp::{Chirp, Sweep};
pub use fourier::FourierSeries;
pub use harmonic::Harmonic;
pub use load::{AtDof, Influence, Load, LoadFn, load_fn};
pub use pulse::{HalfSinePulse, RectangularPulse};
pub use road::{Bump, BumpShape, HarmonicRoad, RoadInput, RoadProfile, SampledRoad};
pub use sampled::Sampled;
pub use step::Step;
pub use unbalance::{RotatingUnbalance, RunUp};

/// A scalar input `F(t)`, with `t` in s.
///
/// Implemented by every type of this module and by references to them. Combine inputs
/// with [`Load::plus`] (every input of this module is a one-degree-of-freedom
/// [`Load`]), or as a [`Sum`].
///
/// # Examples
///
/// ```
/// use vibration::forcing::{Forcing, Harmonic, Load, Step};
///
/// let f = Harmonic::cosine(2.0, 3.0)?.plus(Step::new(1.0, 0.5)?);
/// assert_eq!(f.force(0.0), 2.0);
/// assert_eq!(f.force(1.0), 2.0 * 3.0_f64.cos() + 1.0);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
pub trait Forcing<T: Real> {
    /// The input at time `t` (s).
    ///
    /// ```
    /// use vibration::forcing::{Forcing, Step};
    /// assert_eq!(Step::new(2.0, 1.0)?.force(1.5), 2.0);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn force(&self, t: T) -> T;

    /// The first time strictly after `after` (s) at which the input or one of its
    /// derivatives jumps: a step's switch-on, a pulse's edges, a sampled table's knots.
    /// `None` if there is none (the default, right for smooth inputs).
    ///
    /// Adaptive integrators end a step exactly there instead of stepping over the jump
    /// (which would cost accuracy and many rejected steps). A closure from [`from_fn`]
    /// declares none.
    ///
    /// ```
    /// use vibration::forcing::{Forcing, RectangularPulse};
    /// let p = RectangularPulse::new(1.0_f64, 2.0, 0.5)?;
    /// assert_eq!(p.next_discontinuity(0.0), Some(2.0));
    /// assert_eq!(p.next_discontinuity(2.0), Some(2.5));
    /// assert_eq!(p.next_discontinuity(2.5), None);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn next_discontinuity(&self, after: T) -> Option<T> {
        let _ = after;
        None
    }

    /// The first time strictly after `after` (s) at which the input's **value** jumps
    /// (its left and right limits differ): one of the
    /// [`next_discontinuity`](Self::next_discontinuity) times, or `None`.
    ///
    /// The other declared times are kinks: the value is continuous and only a
    /// derivative jumps (the interior knots of a [`Sampled`] table). An integrator
    /// restarts its state only at a jump; across a kink a method's state carries on
    /// unchanged (restarting HHT-α at every sample of a record would make it another
    /// method). By default every declared discontinuity is a jump, which is right for
    /// a step, a pulse, the ends of a sweep; override it for an input with kinks.
    ///
    /// ```
    /// use vibration::forcing::{Forcing, Sampled, Step};
    /// // A record from 0 to 2 s: its knots are kinks, its end drops to 0 (a jump).
    /// let rec = Sampled::new(vec![0.0_f64, 1.0, 2.0], vec![0.0, 3.0, 1.0])?;
    /// assert_eq!(rec.next_discontinuity(0.0), Some(1.0));
    /// assert_eq!(rec.next_jump(0.0), Some(2.0));
    /// // Every declared time of a step is a jump.
    /// let s = Step::new(1.0_f64, 0.5)?;
    /// assert_eq!(s.next_jump(0.0), s.next_discontinuity(0.0));
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn next_jump(&self, after: T) -> Option<T> {
        self.next_discontinuity(after)
    }
}

impl<T: Real, F: Forcing<T> + ?Sized> Forcing<T> for &F {
    #[inline]
    fn force(&self, t: T) -> T {
        (**self).force(t)
    }
    #[inline]
    fn next_discontinuity(&self, after: T) -> Option<T> {
        (**self).next_discontinuity(after)
    }
    #[inline]
    fn next_jump(&self, after: T) -> Option<T> {
        (**self).next_jump(after)
    }
}

/// The sum of two inputs or two loads, made by [`Load::plus`] (or directly, as
/// `Sum(a, b)`): a [`Forcing`] `F₁(t) + F₂(t)` when both parts are forcings, a [`Load`]
/// `f₁(t) + f₂(t)` when both are loads (both must then fit the system:
/// [`Load::check_dof`] checks both). A sum of two forcings of your own is a
/// [`Forcing`]; [`AtDof::scalar`] makes it a load.
///
/// # Examples
///
/// ```
/// use vibration::forcing::{AtDof, Forcing, Load, Step, Sum};
/// let s = Sum(Step::constant(1.0)?, Step::constant(2.5)?);
/// assert_eq!(s.force(0.0), 3.5);
/// let two = AtDof::new(2, 1, Step::constant(1.0_f64)?)?.plus(AtDof::new(2, 0, Step::constant(2.0)?)?);
/// let mut f = [0.0; 2];
/// two.write(0.0, &mut f);
/// assert_eq!(f, [2.0, 1.0]);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sum<A, B>(pub A, pub B);

impl<T: Real, A: Forcing<T>, B: Forcing<T>> Forcing<T> for Sum<A, B> {
    #[inline]
    fn force(&self, t: T) -> T {
        self.0.force(t) + self.1.force(t)
    }

    fn next_discontinuity(&self, after: T) -> Option<T> {
        earliest(
            self.0.next_discontinuity(after),
            self.1.next_discontinuity(after),
        )
    }

    fn next_jump(&self, after: T) -> Option<T> {
        earliest(self.0.next_jump(after), self.1.next_jump(after))
    }
}

/// The earlier of two optional times.
pub(crate) fn earliest<T: Real>(a: Option<T>, b: Option<T>) -> Option<T> {
    match (a, b) {
        (Some(a), Some(b)) => Some(a.min(b)),
        (a, None) => a,
        (None, b) => b,
    }
}

/// An input given by a closure `Fn(T) -> T`, made by [`from_fn`].
///
/// # Examples
///
/// ```
/// use vibration::forcing::{from_fn, Forcing};
/// let ramp = from_fn(|t: f64| 2.0 * t);
/// assert_eq!(ramp.force(3.0), 6.0);
/// ```
#[derive(Clone, Copy)]
pub struct FromFn<F>(F);

impl<F> core::fmt::Debug for FromFn<F> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str("FromFn(..)")
    }
}

/// Wraps a closure `t ↦ F(t)` as a [`Forcing`].
///
/// ```
/// use vibration::forcing::{from_fn, Forcing};
/// let f = from_fn(|t: f32| t * t);
/// assert_eq!(f.force(2.0), 4.0);
/// ```
pub fn from_fn<T: Real, F: Fn(T) -> T>(f: F) -> FromFn<F> {
    FromFn(f)
}

impl<T: Real, F: Fn(T) -> T> Forcing<T> for FromFn<F> {
    #[inline]
    fn force(&self, t: T) -> T {
        (self.0)(t)
    }
}
