use super::Coordinates;
use crate::Real;
use crate::error::{Result, VibrationError};
use crate::numerics::linalg::{factor_mass, generalized_frequencies, max_abs};
use crate::units::{Hertz, RadPerSec};
use nalgebra::DMatrix;

#[cfg(doc)]
use super::ScalarSystem;

/// A linear second-order system `M x'' + C x' + K x = f(t)`.
///
/// This is the one description of a model that generic code takes: today its natural
/// frequencies, energies and state-space matrix, and (through [`ScalarSystem`](crate::ScalarSystem), for one
/// degree of freedom) the closed forms of [`analytic`](crate::analytic). Implementors
/// supply the three matrices and an allocation-free
/// [`acceleration`](Self::acceleration); everything else is provided. A one-degree-of-
/// freedom model can get the whole implementation from its `m`, `c`, `k` with
/// [`impl_second_order_system!`](crate::impl_second_order_system).
///
/// Units are those of the model (see the [module table](crate::system)); for a mechanical system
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
/// let car = QuarterCar::new(vibration::QuarterCarParameters {
///     sprung_mass: 300.0,
///     unsprung_mass: 40.0,
///     suspension_stiffness: 20_000.0,
///     suspension_damping: 1_500.0,
///     tyre_stiffness: 200_000.0,
///     tyre_damping: 0.0,
/// })?;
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
    /// # let car = QuarterCar::new(vibration::QuarterCarParameters { sprung_mass: 300.0, unsprung_mass: 40.0, suspension_stiffness: 2e4, suspension_damping: 1.5e3, tyre_stiffness: 2e5, tyre_damping: 0.0 })?;
    /// assert_eq!(car.dof(), 2);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn dof(&self) -> usize;

    /// A coordinate value of the right size with every entry zero.
    ///
    /// ```
    /// use vibration::{QuarterCar, SecondOrderSystem};
    /// # let car = QuarterCar::new(vibration::QuarterCarParameters { sprung_mass: 300.0, unsprung_mass: 40.0, suspension_stiffness: 2e4, suspension_damping: 1.5e3, tyre_stiffness: 2e5, tyre_damping: 0.0 })?;
    /// assert_eq!(car.zero_coords(), nalgebra::Vector2::new(0.0, 0.0));
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn zero_coords(&self) -> Self::Coords;

    /// The mass matrix `M` (n×n, symmetric positive definite).
    ///
    /// ```
    /// use vibration::{QuarterCar, SecondOrderSystem};
    /// # let car = QuarterCar::new(vibration::QuarterCarParameters { sprung_mass: 300.0, unsprung_mass: 40.0, suspension_stiffness: 2e4, suspension_damping: 1.5e3, tyre_stiffness: 2e5, tyre_damping: 0.0 })?;
    /// let m = car.mass_matrix();
    /// assert_eq!((m[(0, 0)], m[(1, 1)], m[(0, 1)]), (300.0, 40.0, 0.0));
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn mass_matrix(&self) -> DMatrix<T>;

    /// The damping matrix `C` (n×n, symmetric positive semidefinite).
    ///
    /// ```
    /// use vibration::{QuarterCar, SecondOrderSystem};
    /// # let car = QuarterCar::new(vibration::QuarterCarParameters { sprung_mass: 300.0, unsprung_mass: 40.0, suspension_stiffness: 2e4, suspension_damping: 1.5e3, tyre_stiffness: 2e5, tyre_damping: 0.0 })?;
    /// let c = car.damping_matrix();
    /// assert_eq!((c[(0, 0)], c[(0, 1)]), (1.5e3, -1.5e3));
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn damping_matrix(&self) -> DMatrix<T>;

    /// The stiffness matrix `K` (n×n, symmetric positive semidefinite).
    ///
    /// ```
    /// use vibration::{QuarterCar, SecondOrderSystem};
    /// # let car = QuarterCar::new(vibration::QuarterCarParameters { sprung_mass: 300.0, unsprung_mass: 40.0, suspension_stiffness: 2e4, suspension_damping: 1.5e3, tyre_stiffness: 2e5, tyre_damping: 0.0 })?;
    /// let k = car.stiffness_matrix();
    /// assert_eq!((k[(0, 0)], k[(1, 1)]), (2e4, 2.2e5));
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn stiffness_matrix(&self) -> DMatrix<T>;

    /// Writes the acceleration `a = M⁻¹ (f − C v − K x)` into `a`, without allocating.
    ///
    /// This is the right-hand side `x'' = a(x, v, f)` of the equation of motion, the one
    /// function a time-stepping method needs from the system.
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
    /// of `L⁻¹ K L⁻ᵀ`, on `M` and `K` scaled by powers of two (exact), so the result does
    /// not depend on the units beyond its exponent and nothing overflows while the
    /// frequencies are representable; models with a closed form override it.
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
            generalized_frequencies(&self.mass_matrix(), &self.stiffness_matrix())?
                .into_iter()
                .map(RadPerSec)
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
