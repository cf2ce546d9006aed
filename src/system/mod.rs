//! The [`SecondOrderSystem`] trait and the models that implement it.
//!
//! Every model in the crate is a linear second-order system
//!
//! ```text
//! M x'' + C x' + K x = f(t)
//! ```
//!
//! with a mass matrix `M` (symmetric positive definite), a damping matrix `C` and a
//! stiffness matrix `K` (symmetric positive semidefinite), generalized coordinates `x` and
//! a generalized force `f(t)`. One-degree-of-freedom models additionally implement
//! [`ScalarSystem`], which gives plain-number access to `m`, `c`, `k` and every derived
//! quantity (natural frequency, damping ratio, Q, …).
//!
//! | model | coordinate | `m` | `c` | `k` | force |
//! |---|---|---|---|---|---|
//! | [`MassSpringDamper`] | displacement (m) | mass (kg) | damping (N·s/m) | stiffness (N/m) | force (N) |
//! | [`SeriesRlc`] | charge (C) | inductance L (H) | resistance R (Ω) | 1/C (1/F) | voltage (V) |
//! | [`ParallelRlc`] | flux linkage (Wb) | capacitance C (F) | conductance 1/R (S) | 1/L (1/H) | current (A) |
//! | [`BaseExcited`] | absolute displacement (m) | mass (kg) | damping (N·s/m) | stiffness (N/m) | `c y' + k y` (N) |
//! | [`QuarterCar`] | body and wheel displacement (m) | 2×2 | 2×2 | 2×2 | road input |
//! | [`MdofSystem`] | any | n×n | n×n | n×n | any |

mod mass_spring;
mod mdof;
mod rlc;
mod suspension;

pub use mass_spring::MassSpringDamper;
pub use mdof::MdofSystem;
pub use rlc::{ParallelRlc, SeriesRlc};
pub use suspension::{BaseExcited, QuarterCar, RoadResponse};

use crate::Real;
use crate::error::{Result, VibrationError};
use crate::units::{Hertz, RadPerSec};
use nalgebra::{DMatrix, DVector, SVector};

/// Generalized coordinates of a system: a scalar for one degree of freedom, a static
/// vector (`SVector<T, N>`) when the size is known at compile time, a `DVector<T>`
/// otherwise.
///
/// Integrators and other generic code read and write coordinates through slices, so one
/// algorithm serves every size without allocating.
///
/// # Examples
///
/// ```
/// use vibration::system::Coordinates;
/// use nalgebra::Vector2;
///
/// let mut x = Vector2::new(1.0_f64, 2.0);
/// x.as_mut_slice()[1] = 5.0;
/// assert_eq!(Coordinates::as_slice(&x), &[1.0, 5.0]);
/// assert_eq!(Coordinates::<f64>::as_slice(&3.0_f64), &[3.0]);
/// ```
pub trait Coordinates<T>: Clone + core::fmt::Debug {
    /// The coordinates as a slice, one entry per degree of freedom.
    ///
    /// ```
    /// use vibration::system::Coordinates;
    /// let x = nalgebra::DVector::from_vec(vec![1.0_f64, 2.0, 3.0]);
    /// assert_eq!(Coordinates::as_slice(&x).len(), 3);
    /// ```
    fn as_slice(&self) -> &[T];
    /// The coordinates as a mutable slice.
    ///
    /// ```
    /// use vibration::system::Coordinates;
    /// let mut x = 1.0_f64;
    /// Coordinates::<f64>::as_mut_slice(&mut x)[0] = 4.0;
    /// assert_eq!(x, 4.0);
    /// ```
    fn as_mut_slice(&mut self) -> &mut [T];
}

macro_rules! scalar_coordinates {
    ($t:ty) => {
        impl Coordinates<$t> for $t {
            #[inline]
            fn as_slice(&self) -> &[$t] {
                core::slice::from_ref(self)
            }
            #[inline]
            fn as_mut_slice(&mut self) -> &mut [$t] {
                core::slice::from_mut(self)
            }
        }
    };
}
scalar_coordinates!(f32);
scalar_coordinates!(f64);

impl<T: Real, const N: usize> Coordinates<T> for SVector<T, N> {
    #[inline]
    fn as_slice(&self) -> &[T] {
        nalgebra::Matrix::as_slice(self)
    }
    #[inline]
    fn as_mut_slice(&mut self) -> &mut [T] {
        nalgebra::Matrix::as_mut_slice(self)
    }
}

impl<T: Real> Coordinates<T> for DVector<T> {
    #[inline]
    fn as_slice(&self) -> &[T] {
        nalgebra::Matrix::as_slice(self)
    }
    #[inline]
    fn as_mut_slice(&mut self) -> &mut [T] {
        nalgebra::Matrix::as_mut_slice(self)
    }
}

/// A linear second-order system `M x'' + C x' + K x = f(t)`.
///
/// This is the one description of a model that every part of the crate takes: the closed
/// forms (through [`ScalarSystem`]), frequency responses, modal analysis and time
/// integrators. Implementors supply the three matrices and an allocation-free
/// [`acceleration`](Self::acceleration); everything else is provided.
///
/// Units are those of the model (see the [module table](self)); for a mechanical system
/// `M` is in kg, `C` in N·s/m, `K` in N/m.
///
/// # Examples
///
/// ```
/// use vibration::{MassSpringDamper, QuarterCar, SecondOrderSystem};
///
/// // The same generic code serves one degree of freedom and two.
/// fn lowest_frequency<S: SecondOrderSystem<f64>>(s: &S) -> f64 {
///     s.natural_frequencies().unwrap()[0].value()
/// }
/// let oscillator = MassSpringDamper::new(1.0_f64, 0.2, 4.0)?;
/// assert_eq!(lowest_frequency(&oscillator), 2.0);
/// let car = QuarterCar::new(300.0_f64, 40.0, 20_000.0, 1_500.0, 200_000.0)?;
/// assert!((lowest_frequency(&car) - 7.78).abs() < 0.01);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
pub trait SecondOrderSystem<T: Real> {
    /// The generalized coordinates: `T`, `SVector<T, N>` or `DVector<T>`.
    type Coords: Coordinates<T>;

    /// Number of degrees of freedom `n`.
    ///
    /// ```
    /// use vibration::{QuarterCar, SecondOrderSystem};
    /// assert_eq!(QuarterCar::new(300.0, 40.0, 2e4, 1.5e3, 2e5)?.dof(), 2);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn dof(&self) -> usize;

    /// A coordinate value of the right size with every entry zero.
    ///
    /// ```
    /// use vibration::{QuarterCar, SecondOrderSystem};
    /// let car = QuarterCar::new(300.0, 40.0, 2e4, 1.5e3, 2e5)?;
    /// assert_eq!(car.zero_coords(), nalgebra::Vector2::new(0.0, 0.0));
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn zero_coords(&self) -> Self::Coords;

    /// The mass matrix `M` (n×n, symmetric positive definite).
    ///
    /// ```
    /// use vibration::{QuarterCar, SecondOrderSystem};
    /// let m = QuarterCar::new(300.0, 40.0, 2e4, 1.5e3, 2e5)?.mass_matrix();
    /// assert_eq!((m[(0, 0)], m[(1, 1)], m[(0, 1)]), (300.0, 40.0, 0.0));
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn mass_matrix(&self) -> DMatrix<T>;

    /// The damping matrix `C` (n×n, symmetric positive semidefinite).
    ///
    /// ```
    /// use vibration::{QuarterCar, SecondOrderSystem};
    /// let c = QuarterCar::new(300.0, 40.0, 2e4, 1.5e3, 2e5)?.damping_matrix();
    /// assert_eq!((c[(0, 0)], c[(0, 1)]), (1.5e3, -1.5e3));
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn damping_matrix(&self) -> DMatrix<T>;

    /// The stiffness matrix `K` (n×n, symmetric positive semidefinite).
    ///
    /// ```
    /// use vibration::{QuarterCar, SecondOrderSystem};
    /// let k = QuarterCar::new(300.0, 40.0, 2e4, 1.5e3, 2e5)?.stiffness_matrix();
    /// assert_eq!((k[(0, 0)], k[(1, 1)]), (2e4, 2.2e5));
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn stiffness_matrix(&self) -> DMatrix<T>;

    /// Writes the acceleration `a = M⁻¹ (f − C v − K x)` into `a`, without allocating.
    ///
    /// This is the right-hand side every time integrator calls once or more per step.
    ///
    /// # Panics
    ///
    /// Only for dynamically sized coordinates (`DVector`) whose length is not
    /// [`dof`](Self::dof), a programming error like a nalgebra dimension mismatch. Scalar
    /// and static coordinates cannot be mis-sized. Make buffers with
    /// [`zero_coords`](Self::zero_coords).
    ///
    /// ```
    /// use vibration::{MassSpringDamper, SecondOrderSystem};
    /// let s = MassSpringDamper::new(2.0, 1.0, 8.0)?;
    /// let mut a = 0.0;
    /// s.acceleration(&1.0, &2.0, &4.0, &mut a); // (4 − 1·2 − 8·1)/2
    /// assert_eq!(a, -3.0);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn acceleration(
        &self,
        x: &Self::Coords,
        v: &Self::Coords,
        f: &Self::Coords,
        a: &mut Self::Coords,
    );

    /// Kinetic energy `½ vᵀ M v` of a velocity `v` (J for mechanical systems).
    ///
    /// Panics only for `DVector` coordinates of the wrong length, as
    /// [`acceleration`](Self::acceleration).
    ///
    /// ```
    /// use vibration::{MassSpringDamper, SecondOrderSystem};
    /// let s = MassSpringDamper::new(2.0_f64, 0.0, 8.0)?;
    /// assert_eq!(s.kinetic_energy(&3.0), 9.0);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn kinetic_energy(&self, v: &Self::Coords) -> T {
        quadratic_form(&self.mass_matrix(), v.as_slice())
    }

    /// Potential (strain) energy `½ xᵀ K x` of a displacement `x`.
    ///
    /// Panics only for `DVector` coordinates of the wrong length, as
    /// [`acceleration`](Self::acceleration).
    ///
    /// ```
    /// use vibration::{MassSpringDamper, SecondOrderSystem};
    /// let s = MassSpringDamper::new(2.0_f64, 0.0, 8.0)?;
    /// assert_eq!(s.potential_energy(&0.5), 1.0);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn potential_energy(&self, x: &Self::Coords) -> T {
        quadratic_form(&self.stiffness_matrix(), x.as_slice())
    }

    /// Total mechanical energy `½ vᵀ M v + ½ xᵀ K x` of the state `(x, v)`.
    ///
    /// Panics only for `DVector` coordinates of the wrong length, as
    /// [`acceleration`](Self::acceleration).
    ///
    /// ```
    /// use vibration::{MassSpringDamper, SecondOrderSystem};
    /// let s = MassSpringDamper::new(2.0_f64, 0.0, 8.0)?;
    /// assert_eq!(s.energy(&0.5, &3.0), 10.0);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn energy(&self, x: &Self::Coords, v: &Self::Coords) -> T {
        self.kinetic_energy(v) + self.potential_energy(x)
    }

    /// The first-order state-space matrix `A` (2n×2n) of `y' = A y + B f` with
    /// `y = [x; v]`:
    ///
    /// ```text
    /// A = [   0        I    ]
    ///     [ −M⁻¹K   −M⁻¹C   ]
    /// ```
    ///
    /// # Errors
    ///
    /// [`VibrationError::NotPositiveDefinite`] if `M` cannot be factored (only possible
    /// for a user implementation that returns an invalid mass matrix).
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{MassSpringDamper, SecondOrderSystem};
    /// let a = MassSpringDamper::new(2.0_f64, 1.0, 8.0)?.state_matrix()?;
    /// assert_eq!(a[(0, 1)], 1.0);
    /// assert!((a[(1, 0)] + 4.0).abs() < 1e-15); // −k/m
    /// assert_eq!(a[(0, 0)], 0.0);
    /// assert!((a[(1, 1)] + 0.5).abs() < 1e-15); // −c/m
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn state_matrix(&self) -> Result<DMatrix<T>> {
        let n = self.dof();
        let m = self.mass_matrix();
        let sm = max_abs(&m);
        let chol = factor_mass(&m, sm)?;
        let solve = |a: DMatrix<T>| -> Result<DMatrix<T>> {
            let sa = max_abs(&a);
            if sa == T::zero() {
                return Ok(a);
            }
            let mut x = chol.solve(&(a / sa));
            x *= sa / sm;
            match x.iter().all(|v| v.finite()) {
                true => Ok(x),
                false => Err(VibrationError::Overflow {
                    quantity: "state matrix",
                }),
            }
        };
        let mk = solve(self.stiffness_matrix())?;
        let mc = solve(self.damping_matrix())?;
        let mut a = DMatrix::zeros(2 * n, 2 * n);
        for i in 0..n {
            a[(i, n + i)] = T::one();
            for j in 0..n {
                a[(n + i, j)] = -mk[(i, j)];
                a[(n + i, n + j)] = -mc[(i, j)];
            }
        }
        Ok(a)
    }

    /// The undamped natural frequencies `ω₁ ≤ ω₂ ≤ …` in **rad/s**: the square roots of
    /// the eigenvalues of the generalized problem `K φ = ω² M φ`.
    ///
    /// The generic implementation factors `M = L Lᵀ` and takes the symmetric eigenvalues
    /// of `L⁻¹ K L⁻ᵀ`; models with a closed form override it.
    ///
    /// # Errors
    ///
    /// [`VibrationError::NotPositiveDefinite`] if `M` cannot be factored;
    /// [`VibrationError::Overflow`] if `M` is so ill-conditioned that `L⁻¹ K L⁻ᵀ`
    /// overflows; [`VibrationError::NoConvergence`] if the eigenvalue iteration fails.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{MdofSystem, SecondOrderSystem};
    /// use nalgebra::dmatrix;
    ///
    /// // Two unit masses, three unit springs (wall–m–m–wall): ω = 1 and √3 rad/s.
    /// let sys = MdofSystem::new(
    ///     dmatrix![1.0_f64, 0.0; 0.0, 1.0],
    ///     dmatrix![0.0, 0.0; 0.0, 0.0],
    ///     dmatrix![2.0, -1.0; -1.0, 2.0],
    /// )?;
    /// let w = sys.natural_frequencies()?;
    /// assert!((w[0].value() - 1.0).abs() < 1e-14);
    /// assert!((w[1].value() - 3f64.sqrt()).abs() < 1e-14);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn natural_frequencies(&self) -> Result<Vec<RadPerSec<T>>> {
        Ok(
            generalized_eigenvalues(&self.mass_matrix(), &self.stiffness_matrix())?
                .into_iter()
                .map(|l| RadPerSec(l.max(T::zero()).sqrt()))
                .collect(),
        )
    }

    /// The undamped natural frequencies in **Hz**, `fᵢ = ωᵢ / 2π`, ascending.
    ///
    /// # Errors
    ///
    /// As [`natural_frequencies`](Self::natural_frequencies).
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{MassSpringDamper, SecondOrderSystem};
    /// let s = MassSpringDamper::new(1.0_f64, 0.0, (2.0 * std::f64::consts::PI).powi(2))?;
    /// assert!((s.natural_frequencies_hz()?[0].value() - 1.0).abs() < 1e-15);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn natural_frequencies_hz(&self) -> Result<Vec<Hertz<T>>> {
        Ok(self
            .natural_frequencies()?
            .into_iter()
            .map(RadPerSec::to_hz)
            .collect())
    }
}

/// Largest absolute entry.
pub(crate) fn max_abs<T: Real>(a: &DMatrix<T>) -> T {
    a.iter().fold(T::zero(), |s, x| s.max(x.abs()))
}

/// Cholesky factor of `m / scale` (scaled so nothing overflows), `scale = max|mᵢⱼ|`.
pub(crate) fn factor_mass<T: Real>(
    m: &DMatrix<T>,
    scale: T,
) -> Result<nalgebra::Cholesky<T, nalgebra::Dyn>> {
    let not_pd = VibrationError::NotPositiveDefinite {
        name: "mass matrix",
    };
    if !scale.finite() || scale <= T::zero() {
        return Err(not_pd);
    }
    let chol = nalgebra::Cholesky::new(m / scale).ok_or(not_pd.clone())?;
    if chol.l_dirty().iter().all(|x| x.finite()) {
        Ok(chol)
    } else {
        Err(not_pd)
    }
}

/// Eigenvalues of `K φ = λ M φ` in ascending order, computed on scaled copies of `M`
/// and `K` so that no intermediate overflows for any representable input.
pub(crate) fn generalized_eigenvalues<T: Real>(m: &DMatrix<T>, k: &DMatrix<T>) -> Result<Vec<T>> {
    let n = m.nrows();
    let sm = max_abs(m);
    let chol = factor_mass(m, sm)?;
    let sk = max_abs(k);
    if sk == T::zero() {
        return Ok(vec![T::zero(); n]);
    }
    let l = chol.l();
    let overflow = VibrationError::Overflow {
        quantity: "natural frequencies",
    };
    // A = L⁻¹ K' L⁻ᵀ with K' = K/sk, by two triangular solves.
    let y = l
        .solve_lower_triangular(&(k / sk))
        .ok_or(overflow.clone())?;
    let a = l
        .solve_lower_triangular(&y.transpose())
        .ok_or(overflow.clone())?;
    if !a.iter().all(|x| x.finite()) {
        return Err(overflow);
    }
    let a = (&a + a.transpose()) * T::lit(0.5);
    let eig = nalgebra::SymmetricEigen::try_new(a, T::epsilon(), 1000 * n + 1000).ok_or(
        VibrationError::NoConvergence {
            what: "symmetric eigenvalue iteration",
        },
    )?;
    let ratio = sk / sm;
    let mut w: Vec<T> = eig.eigenvalues.iter().map(|&l| l * ratio).collect();
    if !w.iter().all(|x| x.finite()) {
        return Err(VibrationError::Overflow {
            quantity: "natural frequencies",
        });
    }
    w.sort_by(|a, b| a.partial_cmp(b).unwrap_or(core::cmp::Ordering::Equal));
    Ok(w)
}

/// `½ xᵀ A x` without allocating.
fn quadratic_form<T: Real>(a: &DMatrix<T>, x: &[T]) -> T {
    let n = x.len();
    assert!(
        a.nrows() == n && a.ncols() == n,
        "energy: coordinates have {n} entries, the system {}",
        a.nrows()
    );
    let mut s = T::zero();
    for j in 0..n {
        let mut col = T::zero();
        for i in 0..n {
            col += a[(i, j)] * x[i];
        }
        s += col * x[j];
    }
    s * T::lit(0.5)
}

/// The damping regime of a one-degree-of-freedom system, decided from the sign of
/// `c² − 4 k m`.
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
    /// `0 < c² < 4km` (0 < ζ < 1): decaying oscillation at ω_d.
    Underdamped,
    /// `c² = 4km` exactly (ζ = 1): fastest return without oscillation.
    Critical,
    /// `c² > 4km` (ζ > 1): return without oscillation, two real decay rates.
    Overdamped,
}

/// The discriminant of `m s² + c s + k`, computed on `(m, c, k)` scaled by a common power
/// of two `p ≈ 1/m` (exact), so that neither `c²` nor `4km` leaves the normal range for
/// any physically meaningful rates `c/m`, `k/m`, however small or large `m` is.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Discriminant<T> {
    /// `p·m ∈ [0.5, 4)`.
    pub m: T,
    /// `p·c`.
    pub c: T,
    /// `p²·(c² − 4km)`, nearly exactly (error-free products), so its sign and its value
    /// stay accurate when `c² ≈ 4km`.
    pub d: T,
}

impl<T: Real> Discriminant<T> {
    pub fn new(m: T, c: T, k: T) -> Self {
        // p = 2^{−e} in two halves, each representable even for subnormal m.
        let e = m.log2().floor();
        let e = if e.finite() { e.to_f64() as i32 } else { 0 };
        let p1 = T::lit(2.0).powi(-(e / 2));
        let p2 = T::lit(2.0).powi(-(e - e / 2));
        let (m, c, k) = (m * p1 * p2, c * p1 * p2, k * p1 * p2);
        let p1 = c * c;
        let e1 = c.mul_add(c, -p1);
        let k4 = k * T::lit(4.0);
        let p2 = k4 * m;
        let e2 = k4.mul_add(m, -p2);
        Self {
            m,
            c,
            d: (p1 - p2) + (e1 - e2),
        }
    }

    /// `γ² = σ² − ω₀² = (c² − 4km)/(4m²)`.
    pub fn gamma_squared(&self) -> T {
        let two_m = T::lit(2.0) * self.m;
        self.d / two_m / two_m
    }
}

/// A one-degree-of-freedom system `m x'' + c x' + k x = f(t)` with scalar access to its
/// parameters and derived quantities.
///
/// Implementors supply `m`, `c`, `k`; the rest is provided. The closed-form responses in
/// [`analytic`](crate::analytic) take any `ScalarSystem`, so a mass-spring-damper, an RLC
/// circuit and a base-excited suspension share one implementation of the physics.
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
///     Box::new(SeriesRlc::new(1.0, 0.1, 1.0)?), // the same oscillator, as a circuit
/// ];
/// let x: Vec<f64> = models
///     .iter()
///     .map(|m| FreeResponse::new(m.as_ref(), 1.0, 0.0)?.at(2.0).map(|s| s.x))
///     .collect::<Result<_, _>>()?;
/// assert_eq!(x[0], x[1]);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
pub trait ScalarSystem<T: Real>: SecondOrderSystem<T, Coords = T> {
    /// The inertia `m` (mass, inductance, capacitance, … see the [module table](self)).
    ///
    /// ```
    /// use vibration::{ScalarSystem, SeriesRlc};
    /// assert_eq!(SeriesRlc::new(2e-3, 1.0, 1e-6)?.mass(), 2e-3); // L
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
    /// assert_eq!(SeriesRlc::new(1e-3, 1.0, 0.25)?.stiffness(), 4.0); // 1/C
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn stiffness(&self) -> T;

    /// Undamped natural frequency `ω₀ = √(k/m)` in rad/s.
    ///
    /// ```
    /// use vibration::{MassSpringDamper, ScalarSystem};
    /// assert_eq!(MassSpringDamper::new(2.0_f64, 0.0, 18.0)?.natural_frequency().value(), 3.0);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn natural_frequency(&self) -> RadPerSec<T> {
        RadPerSec((self.stiffness() / self.mass()).sqrt())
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

    /// Damping ratio `ζ = c / (2√(km))` (dimensionless). With no spring (`k = 0`) it is
    /// `+∞` if `c > 0` and 0 if `c = 0`.
    ///
    /// ```
    /// use vibration::{MassSpringDamper, ScalarSystem};
    /// assert_eq!(MassSpringDamper::new(1.0_f64, 1.0, 1.0)?.damping_ratio(), 0.5);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn damping_ratio(&self) -> T {
        if self.damping() == T::zero() {
            return T::zero();
        }
        self.damping() / self.critical_damping()
    }

    /// Critical damping `c_c = 2√(km)`, in the units of `c`.
    ///
    /// ```
    /// use vibration::{MassSpringDamper, ScalarSystem};
    /// assert_eq!(MassSpringDamper::new(4.0_f64, 0.0, 9.0)?.critical_damping(), 12.0);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn critical_damping(&self) -> T {
        T::lit(2.0) * (self.stiffness() * self.mass()).sqrt()
    }

    /// Exponential decay rate of the envelope `σ = c / 2m`, in 1/s.
    ///
    /// ```
    /// use vibration::{MassSpringDamper, ScalarSystem};
    /// assert_eq!(MassSpringDamper::new(2.0_f64, 1.0, 9.0)?.decay_rate(), 0.25);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn decay_rate(&self) -> T {
        self.damping() / (T::lit(2.0) * self.mass())
    }

    /// Damped natural frequency `ω_d = √(k/m − (c/2m)²)` in rad/s, or `None` when the
    /// system does not oscillate (critical or overdamped).
    ///
    /// Computed from `4km − c²` evaluated with error-free products, so it stays accurate
    /// as ζ → 1.
    ///
    /// ```
    /// use vibration::{MassSpringDamper, ScalarSystem};
    /// let s = MassSpringDamper::new(1.0_f64, 2.0, 5.0)?;
    /// assert_eq!(s.damped_natural_frequency().unwrap().value(), 2.0);
    /// assert!(MassSpringDamper::new(1.0_f64, 2.0, 1.0)?.damped_natural_frequency().is_none());
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn damped_natural_frequency(&self) -> Option<RadPerSec<T>> {
        let d = Discriminant::new(self.mass(), self.damping(), self.stiffness());
        (d.d < T::zero()).then(|| RadPerSec((-d.gamma_squared()).sqrt()))
    }

    /// The damping regime, decided from the sign of `c² − 4km` (computed with
    /// error-free products, so exactly critical parameters are recognised).
    ///
    /// ```
    /// use vibration::{DampingRegime, MassSpringDamper, ScalarSystem};
    /// let s = MassSpringDamper::from_natural_frequency(1.0_f64, 10.0, 1.0)?;
    /// assert_eq!(s.regime(), DampingRegime::Critical);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn regime(&self) -> DampingRegime {
        if self.damping() == T::zero() {
            return DampingRegime::Undamped;
        }
        let d = Discriminant::new(self.mass(), self.damping(), self.stiffness()).d;
        if d < T::zero() {
            DampingRegime::Underdamped
        } else if d > T::zero() {
            DampingRegime::Overdamped
        } else {
            DampingRegime::Critical
        }
    }

    /// Quality factor `Q = √(km) / c = 1/(2ζ)`; `+∞` for an undamped system.
    ///
    /// ```
    /// use vibration::{MassSpringDamper, ScalarSystem};
    /// assert_eq!(MassSpringDamper::new(1.0_f64, 0.5, 4.0)?.quality_factor(), 4.0);
    /// assert!(MassSpringDamper::new(1.0_f64, 0.0, 4.0)?.quality_factor().is_infinite());
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn quality_factor(&self) -> T {
        if self.damping() == T::zero() {
            return T::one() / T::zero(); // +∞: an undamped resonator
        }
        (self.stiffness() * self.mass()).sqrt() / self.damping()
    }

    /// Logarithmic decrement `δ = ln(x_n / x_{n+1}) = 2πζ/√(1 − ζ²) = 2π σ / ω_d`, the
    /// log of the ratio of successive peaks; `None` when the system does not oscillate.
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
        let d = Discriminant::new(self.mass(), self.damping(), self.stiffness());
        (d.d < T::zero()).then(|| T::two_pi() * d.c / (-d.d).sqrt())
    }

    /// The closed-form free response from `x(0) = x0`, `v(0) = v0`; see
    /// [`FreeResponse`](crate::analytic::FreeResponse).
    ///
    /// # Errors
    ///
    /// As [`FreeResponse::new`](crate::analytic::FreeResponse::new).
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{MassSpringDamper, ScalarSystem};
    /// let x = MassSpringDamper::new(1.0_f64, 0.0, 1.0)?.free_response(1.0, 0.0)?.at(2.0)?.x;
    /// assert_eq!(x, 2.0_f64.cos());
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn free_response(&self, x0: T, v0: T) -> Result<crate::analytic::FreeResponse<T>>
    where
        Self: Sized,
    {
        crate::analytic::FreeResponse::new(self, x0, v0)
    }

    /// The closed-form response to `F₀ cos(ωt + φ)` from `x(0) = x0`, `v(0) = v0`; see
    /// [`HarmonicResponse`](crate::analytic::HarmonicResponse).
    ///
    /// # Errors
    ///
    /// As [`HarmonicResponse::new`](crate::analytic::HarmonicResponse::new).
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{forcing::Harmonic, MassSpringDamper, ScalarSystem};
    /// let s = MassSpringDamper::new(1.0_f64, 0.0, 1.0)?;
    /// let r = s.harmonic_response(Harmonic::cosine(1.0, 2.0)?, 0.0, 0.0)?;
    /// assert!((r.steady_amplitude()? - 1.0 / 3.0).abs() < 1e-16);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn harmonic_response(
        &self,
        force: crate::forcing::Harmonic<T>,
        x0: T,
        v0: T,
    ) -> Result<crate::analytic::HarmonicResponse<T>>
    where
        Self: Sized,
    {
        crate::analytic::HarmonicResponse::new(self, force, x0, v0)
    }

    /// The closed-form response from rest to a step; see
    /// [`StepResponse`](crate::analytic::StepResponse).
    ///
    /// # Errors
    ///
    /// As [`StepResponse::new`](crate::analytic::StepResponse::new).
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{forcing::Step, MassSpringDamper, ScalarSystem};
    /// let r = MassSpringDamper::new(1.0_f64, 5.0, 4.0)?.step_response(Step::constant(8.0)?)?;
    /// assert!((r.at(100.0)?.x - 2.0).abs() < 1e-14);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn step_response(
        &self,
        step: crate::forcing::Step<T>,
    ) -> Result<crate::analytic::StepResponse<T>>
    where
        Self: Sized,
    {
        crate::analytic::StepResponse::new(self, step)
    }

    /// The closed-form response from rest to an impulse `impulse` (N·s) at `time` (s);
    /// see [`ImpulseResponse`](crate::analytic::ImpulseResponse).
    ///
    /// # Errors
    ///
    /// As [`ImpulseResponse::new`](crate::analytic::ImpulseResponse::new).
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{MassSpringDamper, ScalarSystem};
    /// let h = MassSpringDamper::new(1.0_f64, 0.0, 1.0)?.impulse_response(1.0, 0.0)?;
    /// assert_eq!(h.at(0.0)?.v, 1.0);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn impulse_response(&self, impulse: T, time: T) -> Result<crate::analytic::ImpulseResponse<T>>
    where
        Self: Sized,
    {
        crate::analytic::ImpulseResponse::new(self, impulse, time)
    }
}

/// Implements [`SecondOrderSystem`] for a type that implements [`ScalarSystem`].
macro_rules! scalar_second_order_system {
    ($ty:ident) => {
        impl<T: $crate::Real> $crate::SecondOrderSystem<T> for $ty<T> {
            type Coords = T;
            #[inline]
            fn dof(&self) -> usize {
                1
            }
            #[inline]
            fn zero_coords(&self) -> T {
                T::zero()
            }
            fn mass_matrix(&self) -> nalgebra::DMatrix<T> {
                nalgebra::DMatrix::from_element(1, 1, $crate::ScalarSystem::mass(self))
            }
            fn damping_matrix(&self) -> nalgebra::DMatrix<T> {
                nalgebra::DMatrix::from_element(1, 1, $crate::ScalarSystem::damping(self))
            }
            fn stiffness_matrix(&self) -> nalgebra::DMatrix<T> {
                nalgebra::DMatrix::from_element(1, 1, $crate::ScalarSystem::stiffness(self))
            }
            #[inline]
            fn acceleration(&self, x: &T, v: &T, f: &T, a: &mut T) {
                use $crate::ScalarSystem;
                *a = (*f - self.damping() * *v - self.stiffness() * *x) / self.mass();
            }
            #[inline]
            fn kinetic_energy(&self, v: &T) -> T {
                T::lit(0.5) * $crate::ScalarSystem::mass(self) * *v * *v
            }
            #[inline]
            fn potential_energy(&self, x: &T) -> T {
                T::lit(0.5) * $crate::ScalarSystem::stiffness(self) * *x * *x
            }
            fn natural_frequencies(&self) -> $crate::Result<Vec<$crate::units::RadPerSec<T>>> {
                Ok(vec![$crate::ScalarSystem::natural_frequency(self)])
            }
        }
    };
}
pub(crate) use scalar_second_order_system;
