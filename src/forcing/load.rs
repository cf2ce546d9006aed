//! Loads for n degrees of freedom: the generalized force vector `f(t)` of
//! `M x'' + C x' + K x = f(t)`.

use super::{Forcing, Sum, earliest};
use crate::error::{Result, VibrationError, finite};
use crate::{Real, SecondOrderSystem};

/// A load `f(t)` on an n-degree-of-freedom system: writes the generalized force vector
/// into a buffer without allocating, and declares the times at which it jumps.
///
/// Every scalar input of this module is a one-degree-of-freedom `Load` as is, so a
/// [`MassSpringDamper`](crate::MassSpringDamper) runs with a [`Harmonic`](super::Harmonic)
/// directly. For more degrees of freedom: [`AtDof`] (a scalar force at one coordinate),
/// [`Influence`] (a scalar times a fixed vector, including ground acceleration
/// `f = −M ι a_g(t)`), [`RoadInput`](super::RoadInput) (the quarter car on a road
/// profile), [`Sum`] (sums, with [`Load::plus`]) and [`load_fn`] (a closure).
///
/// The one required method accumulates (`f += f(t)`), so sums need no scratch buffer;
/// [`write`](Self::write) overwrites.
///
/// # Examples
///
/// ```
/// use vibration::forcing::{AtDof, Harmonic, Load, Step};
///
/// // A 3-DOF system: a step at DOF 0 and a harmonic force at DOF 2.
/// let f = AtDof::new(3, 0, Step::new(2.0_f64, 1.0)?)?.plus(AtDof::new(3, 2, Harmonic::cosine(1.0, 3.0)?)?);
/// let mut buf = [9.0; 3];
/// f.write(1.5, &mut buf);
/// assert_eq!(buf, [2.0, 0.0, (4.5_f64).cos()]);
/// assert_eq!(f.next_discontinuity(0.0), Some(1.0)); // the step's switch-on
/// assert!(f.check_dof(3).is_ok() && f.check_dof(2).is_err());
/// # Ok::<(), vibration::VibrationError>(())
/// ```
pub trait Load<T: Real> {
    /// The number of degrees of freedom the load is made for.
    ///
    /// ```
    /// use vibration::forcing::{Harmonic, Load};
    /// assert_eq!(Load::<f64>::dof(&Harmonic::cosine(1.0, 2.0)?), 1);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn dof(&self) -> usize;

    /// Adds `f(t)` (t in s) to `f`, entry by entry, without allocating.
    ///
    /// `f` must have [`dof`](Self::dof) entries (checked once by the integrators with
    /// [`check_dof`](Self::check_dof); indexing panics otherwise).
    ///
    /// ```
    /// use vibration::forcing::{Load, Step};
    /// let mut f = [1.0_f64];
    /// Step::constant(2.0)?.add_to(0.0, &mut f);
    /// assert_eq!(f, [3.0]);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn add_to(&self, t: T, f: &mut [T]);

    /// Writes `f(t)` into `f` (overwriting it).
    ///
    /// ```
    /// use vibration::forcing::{Load, Step};
    /// let mut f = [1.0_f64];
    /// Step::constant(2.0)?.write(0.0, &mut f);
    /// assert_eq!(f, [2.0]);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn write(&self, t: T, f: &mut [T]) {
        f.iter_mut().for_each(|x| *x = T::zero());
        self.add_to(t, f);
    }

    /// The first time strictly after `after` (s) at which the load or one of its
    /// derivatives jumps (see [`Forcing::next_discontinuity`]); `None` if none.
    /// Adaptive integrators end a step exactly there.
    ///
    /// ```
    /// use vibration::forcing::{Load, Step};
    /// assert_eq!(Load::next_discontinuity(&Step::new(1.0_f64, 0.5)?, 0.0), Some(0.5));
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn next_discontinuity(&self, after: T) -> Option<T> {
        let _ = after;
        None
    }

    /// The first time strictly after `after` (s) at which the load's value jumps: one of
    /// the [`next_discontinuity`](Self::next_discontinuity) times, the others being
    /// kinks (see [`Forcing::next_jump`]). Integrators restart their state only here.
    /// By default every declared discontinuity is a jump.
    ///
    /// ```
    /// use vibration::forcing::{Influence, Load, Sampled};
    /// // A ground acceleration record on two storeys: its samples are kinks.
    /// let ag = Sampled::new(vec![0.0_f64, 0.5, 1.0], vec![0.0, 2.0, 0.0])?;
    /// let f = Influence::new(vec![-1.0, -1.0], ag)?;
    /// assert_eq!(f.next_discontinuity(0.0), Some(0.5));
    /// assert_eq!(f.next_jump(0.0), None); // it starts and ends at 0
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn next_jump(&self, after: T) -> Option<T> {
        self.next_discontinuity(after)
    }

    /// Checks that the load fits a system with `n` degrees of freedom.
    ///
    /// # Errors
    ///
    /// [`VibrationError::LoadSize`] if it does not (for a [`Sum`], if either part
    /// does not).
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{forcing::{Load, Step}, VibrationError};
    /// let f = Step::constant(1.0_f64)?;
    /// assert_eq!(f.check_dof(2), Err(VibrationError::LoadSize { expected: 2, got: 1 }));
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn check_dof(&self, n: usize) -> Result<()> {
        match self.dof() == n {
            true => Ok(()),
            false => Err(VibrationError::LoadSize {
                expected: n,
                got: self.dof(),
            }),
        }
    }

    /// The sum `self + other`: of two loads (`f = f₁ + f₂`), and of two scalar inputs
    /// (`F = F₁ + F₂`, a [`Forcing`] too). See [`Sum`].
    ///
    /// ```
    /// use vibration::forcing::{AtDof, Forcing, Load, Step};
    /// let f = AtDof::new(2, 0, Step::constant(1.0_f64)?)?.plus(AtDof::new(2, 0, Step::constant(2.0)?)?);
    /// let mut buf = [0.0; 2];
    /// f.write(0.0, &mut buf);
    /// assert_eq!(buf, [3.0, 0.0]);
    /// let g = Step::constant(1.0_f64)?.plus(Step::constant(2.0)?);
    /// assert_eq!(g.force(10.0), 3.0);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn plus<B: Load<T>>(self, other: B) -> Sum<Self, B>
    where
        Self: Sized,
    {
        Sum(self, other)
    }
}

/// The scalar inputs of this module are loads on one degree of freedom, as they are.
/// (A [`Forcing`] of your own becomes one with [`AtDof::scalar`].)
macro_rules! scalar_load {
    ($($ty:ty => [$($g:ident $(: $b:path)?),*]);* $(;)?) => {$(
        impl<T: Real, $($g $(: $b)?),*> Load<T> for $ty {
            #[inline]
            fn dof(&self) -> usize {
                1
            }
            #[inline]
            fn add_to(&self, t: T, f: &mut [T]) {
                f[0] += Forcing::force(self, t);
            }
            #[inline]
            fn write(&self, t: T, f: &mut [T]) {
                f[0] = Forcing::force(self, t);
            }
            #[inline]
            fn next_discontinuity(&self, after: T) -> Option<T> {
                Forcing::next_discontinuity(self, after)
            }
            #[inline]
            fn next_jump(&self, after: T) -> Option<T> {
                Forcing::next_jump(self, after)
            }
        }
    )*};
}

scalar_load! {
    super::Harmonic<T> => [];
    super::Step<T> => [];
    super::RectangularPulse<T> => [];
    super::HalfSinePulse<T> => [];
    super::RotatingUnbalance<T> => [];
    super::RunUp<T> => [];
    super::Chirp<T> => [];
    super::Sampled<T> => [];
    super::FromFn<G> => [G: Fn(T) -> T];
    super::FourierSeries<T> => [];
}

impl<T: Real, L: Load<T> + ?Sized> Load<T> for &L {
    #[inline]
    fn dof(&self) -> usize {
        (**self).dof()
    }
    #[inline]
    fn add_to(&self, t: T, f: &mut [T]) {
        (**self).add_to(t, f)
    }
    #[inline]
    fn next_discontinuity(&self, after: T) -> Option<T> {
        (**self).next_discontinuity(after)
    }
    #[inline]
    fn next_jump(&self, after: T) -> Option<T> {
        (**self).next_jump(after)
    }
    fn check_dof(&self, n: usize) -> Result<()> {
        (**self).check_dof(n)
    }
}

/// A scalar [`Forcing`] acting on one coordinate of an n-degree-of-freedom system:
/// `fᵢ(t) = F(t)` for `i = index`, 0 elsewhere.
///
/// # Examples
///
/// ```
/// use vibration::forcing::{AtDof, Load, Step};
/// let tip = AtDof::new(100, 99, Step::constant(5.0_f64)?)?; // a force at the tip of a 100-mass chain
/// let mut f = vec![0.0; 100];
/// tip.write(1.0, &mut f);
/// assert_eq!((f[99], f[0]), (5.0, 0.0));
/// assert!(AtDof::new(100, 100, Step::constant(5.0_f64)?).is_err());
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AtDof<F> {
    forcing: F,
    index: usize,
    dof: usize,
}

impl<F> AtDof<F> {
    /// `forcing` at coordinate `index` (0-based) of a system with `dof` degrees of
    /// freedom: where the load acts first, what it is last, as in [`Influence::new`] and
    /// [`load_fn`]. Swapping `dof` and `index` is always an error (then `index ≥ dof`).
    ///
    /// # Errors
    ///
    /// [`VibrationError::IndexOutOfRange`] if `index ≥ dof`.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{forcing::{AtDof, Harmonic}, VibrationError};
    /// let f = Harmonic::cosine(1.0_f64, 2.0)?;
    /// assert!(AtDof::new(2, 1, f).is_ok());
    /// assert_eq!(AtDof::new(2, 2, f), Err(VibrationError::IndexOutOfRange { name: "load index", index: 2, len: 2 }));
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn new(dof: usize, index: usize, forcing: F) -> Result<Self> {
        if index >= dof {
            return Err(VibrationError::IndexOutOfRange {
                name: "load index",
                index,
                len: dof,
            });
        }
        Ok(Self {
            forcing,
            index,
            dof,
        })
    }

    /// `forcing` on a one-degree-of-freedom system: how a [`Forcing`] of your own
    /// becomes a [`Load`] (the crate's own inputs are loads already).
    ///
    /// ```
    /// use vibration::forcing::{AtDof, Forcing, Load};
    /// struct Ramp;
    /// impl Forcing<f64> for Ramp {
    ///     fn force(&self, t: f64) -> f64 { 2.0 * t }
    /// }
    /// let mut f = [0.0];
    /// AtDof::scalar(Ramp).write(1.5, &mut f);
    /// assert_eq!(f, [3.0]);
    /// ```
    pub fn scalar(forcing: F) -> Self {
        Self {
            forcing,
            index: 0,
            dof: 1,
        }
    }
}

impl<T: Real, F: Forcing<T>> Load<T> for AtDof<F> {
    fn dof(&self) -> usize {
        self.dof
    }
    #[inline]
    fn add_to(&self, t: T, f: &mut [T]) {
        f[self.index] += self.forcing.force(t);
    }
    fn next_discontinuity(&self, after: T) -> Option<T> {
        self.forcing.next_discontinuity(after)
    }
    fn next_jump(&self, after: T) -> Option<T> {
        self.forcing.next_jump(after)
    }
}

/// A scalar [`Forcing`] times a fixed influence vector: `f(t) = r F(t)`, made with the
/// vector (where) first and the forcing (what) last, as [`AtDof::new`].
///
/// The form of every load with one time history and a fixed spatial pattern: a force
/// distributed over several masses, or a structure on a shaking floor, whose relative
/// displacements obey `M x'' + C x' + K x = −M ι a_g(t)` with the ground acceleration
/// `a_g` (m/s²) and the influence vector ι (1 for every coordinate that moves with the
/// ground): see [`Influence::ground_acceleration`].
///
/// # Examples
///
/// ```
/// use vibration::forcing::{Harmonic, Influence, Load};
/// let f = Influence::new(vec![1.0_f64, -2.0], Harmonic::cosine(3.0, 0.0)?)?;
/// let mut buf = [0.0; 2];
/// f.write(0.0, &mut buf);
/// assert_eq!(buf, [3.0, -6.0]);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Influence<T, F> {
    vector: Vec<T>,
    forcing: F,
}

impl<T: Real, F: Forcing<T>> Influence<T, F> {
    /// `f(t) = vector · forcing(t)`.
    ///
    /// # Errors
    ///
    /// [`Empty`](VibrationError::Empty) for an empty vector,
    /// [`NonFinite`](VibrationError::NonFinite) for a NaN or infinite entry.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::forcing::{Influence, Step};
    /// assert!(Influence::new(vec![f64::NAN], Step::constant(1.0)?).is_err());
    /// assert!(Influence::new(Vec::<f64>::new(), Step::constant(1.0)?).is_err());
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn new(vector: Vec<T>, forcing: F) -> Result<Self> {
        if vector.is_empty() {
            return Err(VibrationError::Empty {
                name: "influence vector",
            });
        }
        for &r in &vector {
            finite("influence vector", r)?;
        }
        Ok(Self { vector, forcing })
    }

    /// The effective earthquake load `f(t) = −M ι a_g(t)` of a structure whose
    /// coordinates are displacements relative to the ground; `ground_acceleration` is
    /// `a_g(t)` in m/s² (a [`Sampled`](super::Sampled) accelerogram, say), `iota` the
    /// influence vector (one entry per coordinate: 1 for a coordinate parallel to the
    /// ground motion, 0 for one orthogonal to it). `M ι` is formed once, with the
    /// system's allocation-free [`mul_mass`](SecondOrderSystem::mul_mass).
    ///
    /// # Errors
    ///
    /// [`LoadSize`](VibrationError::LoadSize) if `iota` does not have one entry per
    /// degree of freedom; [`NonFinite`](VibrationError::NonFinite) for a NaN entry;
    /// [`Overflow`](VibrationError::Overflow) if `M ι` overflows.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::forcing::{Influence, Load, Step};
    /// use vibration::{ChainLink, MdofSystem};
    /// let building = MdofSystem::chain(&[ChainLink { mass: 2e3_f64, stiffness: 1e6, damping: 1e3 }; 3])?;
    /// let quake = Influence::ground_acceleration(&building, &[1.0; 3], Step::constant(0.5)?)?;
    /// let mut f = [0.0; 3];
    /// quake.write(0.0, &mut f);
    /// assert_eq!(f, [-1e3; 3]); // −m a_g on every floor
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn ground_acceleration<S: SecondOrderSystem<T>>(
        system: &S,
        iota: &[T],
        ground_acceleration: F,
    ) -> Result<Self> {
        let n = system.dof();
        if iota.len() != n {
            return Err(VibrationError::LoadSize {
                expected: n,
                got: iota.len(),
            });
        }
        for &r in iota {
            finite("influence vector", r)?;
        }
        let mut i = system.zero_coords();
        i.as_mut_slice().copy_from_slice(iota);
        let mut mi = system.zero_coords();
        system.mul_mass(&i, &mut mi);
        let vector: Vec<T> = mi.as_slice().iter().map(|&x| -x).collect();
        for &r in &vector {
            crate::error::representable("ground load M ι", r)?;
        }
        Self::new(vector, ground_acceleration)
    }

    /// The influence vector `r` of `f(t) = r F(t)`.
    ///
    /// ```
    /// use vibration::forcing::{Influence, Step};
    /// let f = Influence::new(vec![1.0_f64, 2.0], Step::constant(1.0)?)?;
    /// assert_eq!(f.vector(), &[1.0, 2.0]);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn vector(&self) -> &[T] {
        &self.vector
    }
}

use crate::system::Coordinates;

impl<T: Real, F: Forcing<T>> Load<T> for Influence<T, F> {
    fn dof(&self) -> usize {
        self.vector.len()
    }
    #[inline]
    fn add_to(&self, t: T, f: &mut [T]) {
        let s = self.forcing.force(t);
        for (fi, ri) in f.iter_mut().zip(&self.vector) {
            *fi += *ri * s;
        }
    }
    fn next_discontinuity(&self, after: T) -> Option<T> {
        self.forcing.next_discontinuity(after)
    }
    fn next_jump(&self, after: T) -> Option<T> {
        self.forcing.next_jump(after)
    }
}

/// A sum of two loads is a load (see [`Sum`]).
impl<T: Real, A: Load<T>, B: Load<T>> Load<T> for Sum<A, B> {
    fn dof(&self) -> usize {
        self.0.dof()
    }
    #[inline]
    fn add_to(&self, t: T, f: &mut [T]) {
        self.0.add_to(t, f);
        self.1.add_to(t, f);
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
    fn check_dof(&self, n: usize) -> Result<()> {
        self.0.check_dof(n)?;
        self.1.check_dof(n)
    }
}

/// A load given by a closure that **adds** `f(t)` to its buffer, made by [`load_fn`].
///
/// # Examples
///
/// ```
/// use vibration::forcing::{load_fn, Load};
/// let f = load_fn(2, |t: f64, f: &mut [f64]| {
///     f[0] += t;
///     f[1] -= t;
/// });
/// let mut buf = [0.0; 2];
/// f.write(3.0, &mut buf);
/// assert_eq!(buf, [3.0, -3.0]);
/// ```
#[derive(Clone, Copy)]
pub struct LoadFn<F> {
    dof: usize,
    f: F,
}

impl<F> core::fmt::Debug for LoadFn<F> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write!(f, "LoadFn {{ dof: {}, .. }}", self.dof)
    }
}

/// Wraps a closure `(t, f) ↦ f += f(t)` as a [`Load`] on `dof` degrees of freedom. The
/// buffer may already hold other loads' contributions: add to it (`f[i] += …`), do not
/// overwrite it. The closure declares no discontinuities.
///
/// ```
/// use vibration::forcing::{load_fn, Load};
/// let wind = load_fn(3, |t: f64, f: &mut [f64]| f.iter_mut().for_each(|x| *x += t.sin()));
/// assert_eq!(wind.dof(), 3);
/// ```
pub fn load_fn<T: Real, F: Fn(T, &mut [T])>(dof: usize, f: F) -> LoadFn<F> {
    LoadFn { dof, f }
}

impl<T: Real, F: Fn(T, &mut [T])> Load<T> for LoadFn<F> {
    fn dof(&self) -> usize {
        self.dof
    }
    #[inline]
    fn add_to(&self, t: T, f: &mut [T]) {
        (self.f)(t, f)
    }
}
