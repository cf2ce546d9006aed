use super::Coordinates;
use crate::Real;
use crate::error::{Result, VibrationError};
use crate::matrix::SymmetricMatrix;
use crate::numerics::linalg::{SpdFactor, generalized_frequencies, max_abs};
use crate::units::{Hertz, RadPerSec};
use nalgebra::DMatrix;
use std::borrow::Cow;

#[cfg(doc)]
use super::ScalarSystem;

/// A linear second-order system `M x'' + C x' + K x = f(t)`.
///
/// This is the one description of a model that every analysis takes: its natural
/// frequencies, energies, operators (`M·x`, `C·x`, `K·x`, `M⁻¹·r`) and state-space
/// matrices feed the frequency response ([`frequency::Frf`](crate::frequency::Frf)),
/// modal analysis ([`modal`](crate::modal)) and the time integrators
/// ([`integrate`](crate::integrate)), and (through [`ScalarSystem`](crate::ScalarSystem),
/// for one degree of freedom) the closed forms of [`analytic`](crate::analytic). Implementors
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

    /// `M` in the storage it has (diagonal, banded, sparse or dense: see
    /// [`matrix`](crate::matrix)), which the analyses read so that they cost what the
    /// structure does: a step of a chain O(n), not O(n²).
    ///
    /// The default stores [`mass_matrix`](Self::mass_matrix) as
    /// [`SymmetricMatrix::from_dense`] does (it allocates; the analyses call it once, at
    /// set-up); [`MdofSystem`](crate::MdofSystem) lends the matrix it holds.
    ///
    /// # Errors
    ///
    /// As [`SymmetricMatrix::from_dense`]: only for a user implementation whose matrix
    /// is not finite or not symmetric.
    ///
    /// ```
    /// use vibration::{ChainLink, MdofSystem, SecondOrderSystem};
    /// use vibration::matrix::Storage;
    /// let link = ChainLink { mass: 1.0_f64, stiffness: 4.0, damping: 0.1 };
    /// let chain = MdofSystem::chain(&[link; 3000])?;
    /// assert_eq!(chain.mass_storage()?.storage(), Storage::Diagonal);
    /// assert_eq!(chain.stiffness_storage()?.storage(), Storage::Banded { bandwidth: 1 });
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn mass_storage(&self) -> Result<Cow<'_, SymmetricMatrix<T>>> {
        SymmetricMatrix::from_dense_named(self.mass_matrix(), "mass matrix").map(Cow::Owned)
    }

    /// `C` in the storage it has; see [`mass_storage`](Self::mass_storage).
    ///
    /// # Errors
    ///
    /// As [`mass_storage`](Self::mass_storage).
    fn damping_storage(&self) -> Result<Cow<'_, SymmetricMatrix<T>>> {
        SymmetricMatrix::from_dense_named(self.damping_matrix(), "damping matrix").map(Cow::Owned)
    }

    /// `K` in the storage it has; see [`mass_storage`](Self::mass_storage).
    ///
    /// # Errors
    ///
    /// As [`mass_storage`](Self::mass_storage).
    fn stiffness_storage(&self) -> Result<Cow<'_, SymmetricMatrix<T>>> {
        SymmetricMatrix::from_dense_named(self.stiffness_matrix(), "stiffness matrix")
            .map(Cow::Owned)
    }

    /// The stiffness matrix as the model's elements give it, `K = B diag(k) Bᵀ`: the
    /// incidence `B` (n × p, column `j` the deformation of element `j` per unit
    /// displacement of each coordinate) and the element stiffnesses `k` (p, ≥ 0, the
    /// stiffness unit), or `None` (the default) when the model has only its assembled
    /// `K`. Modal analysis ([`natural_frequencies`](Self::natural_frequencies),
    /// [`Modes`](crate::modal::Modes)) computes from n such elements each frequency to a
    /// few ε relative to itself, even where the assembled `K` rounds a soft element away
    /// (a 1e-16 N/m spring beside 1 N/m ones). A chain
    /// ([`MdofSystem::chain`](crate::MdofSystem::chain)) gives one per link:
    /// `bᵢ = eᵢ − eᵢ₋₁`, `kᵢ` its spring.
    ///
    /// ```
    /// use vibration::{ChainLink, MdofSystem, SecondOrderSystem};
    /// let link = ChainLink { mass: 1.0_f64, stiffness: 4.0, damping: 0.0 };
    /// let (b, k) = MdofSystem::chain(&[link; 2])?.stiffness_elements().unwrap();
    /// assert_eq!(k, vec![4.0, 4.0]);
    /// let kd = vibration::nalgebra::DMatrix::from_diagonal(&k.into());
    /// assert_eq!(&b * kd * b.transpose(), vibration::nalgebra::dmatrix![8.0, -4.0; -4.0, 4.0]);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn stiffness_elements(&self) -> Option<(DMatrix<T>, Vec<T>)> {
        None
    }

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

    /// How the damping matrix is built: [`DampingStructure::Undamped`] (`C = 0`),
    /// [`DampingStructure::Rayleigh`] (`C = α M + β K` with α, β kept) or
    /// [`DampingStructure::General`].
    ///
    /// Integrators ask this to decide whether a method that assumes a
    /// velocity-independent force (velocity Verlet) may run. The default inspects
    /// [`damping_matrix`](Self::damping_matrix) once (it allocates; call it at set-up,
    /// not per step); the models answer from their parameters.
    ///
    /// ```
    /// use vibration::{MassSpringDamper, SecondOrderSystem};
    /// use vibration::system::DampingStructure;
    /// let s = MassSpringDamper::new(1.0_f64, 0.0, 4.0)?;
    /// assert_eq!(s.damping_structure(), DampingStructure::Undamped);
    /// assert!(!s.with_damping(0.1)?.damping_structure().is_undamped());
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn damping_structure(&self) -> DampingStructure<T> {
        if self.damping_matrix().iter().all(|c| *c == T::zero()) {
            DampingStructure::Undamped
        } else {
            DampingStructure::General
        }
    }

    /// Writes `M x` into `out`.
    ///
    /// The default forms [`mass_matrix`](Self::mass_matrix) (it allocates); every model
    /// of the crate overrides it with an allocation-free product. Panics only for
    /// `DVector` coordinates of the wrong length, as [`acceleration`](Self::acceleration).
    ///
    /// ```
    /// use vibration::{QuarterCar, QuarterCarParameters, SecondOrderSystem};
    /// use nalgebra::Vector2;
    /// # let car = QuarterCar::new(QuarterCarParameters { sprung_mass: 300.0, unsprung_mass: 40.0, suspension_stiffness: 2e4, suspension_damping: 1.5e3, tyre_stiffness: 2e5, tyre_damping: 0.0 })?;
    /// let mut out = Vector2::zeros();
    /// car.mul_mass(&Vector2::new(1.0, 2.0), &mut out);
    /// assert_eq!(out, Vector2::new(300.0, 80.0));
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn mul_mass(&self, x: &Self::Coords, out: &mut Self::Coords) {
        mat_vec(&self.mass_matrix(), x.as_slice(), out.as_mut_slice());
    }

    /// Writes `C v` into `out` (allocation-free in every model of the crate; the default
    /// forms [`damping_matrix`](Self::damping_matrix)). Panics as
    /// [`mul_mass`](Self::mul_mass).
    ///
    /// ```
    /// use vibration::{QuarterCar, QuarterCarParameters, SecondOrderSystem};
    /// use nalgebra::Vector2;
    /// # let car = QuarterCar::new(QuarterCarParameters { sprung_mass: 300.0, unsprung_mass: 40.0, suspension_stiffness: 2e4, suspension_damping: 1.5e3, tyre_stiffness: 2e5, tyre_damping: 0.0 })?;
    /// let mut out = Vector2::zeros();
    /// car.mul_damping(&Vector2::new(1.0, 0.0), &mut out);
    /// assert_eq!(out, Vector2::new(1.5e3, -1.5e3));
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn mul_damping(&self, v: &Self::Coords, out: &mut Self::Coords) {
        mat_vec(&self.damping_matrix(), v.as_slice(), out.as_mut_slice());
    }

    /// Writes `K x` into `out` (allocation-free in every model of the crate; the default
    /// forms [`stiffness_matrix`](Self::stiffness_matrix)). Panics as
    /// [`mul_mass`](Self::mul_mass).
    ///
    /// ```
    /// use vibration::{MassSpringDamper, SecondOrderSystem};
    /// let s = MassSpringDamper::new(2.0_f64, 0.5, 8.0)?;
    /// let mut out = 0.0;
    /// s.mul_stiffness(&0.25, &mut out);
    /// assert_eq!(out, 2.0);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn mul_stiffness(&self, x: &Self::Coords, out: &mut Self::Coords) {
        mat_vec(&self.stiffness_matrix(), x.as_slice(), out.as_mut_slice());
    }

    /// Writes `M⁻¹ r` into `out`.
    ///
    /// The models solve with what they hold (a division for one degree of freedom or a
    /// diagonal mass, the stored Cholesky factor of [`MdofSystem`](crate::MdofSystem)),
    /// without allocating. The default factors [`mass_matrix`](Self::mass_matrix) on
    /// every call (it allocates) and writes NaN if that matrix is not positive definite
    /// (possible only for an invalid user implementation). Panics as
    /// [`mul_mass`](Self::mul_mass).
    ///
    /// ```
    /// use vibration::{MdofSystem, SecondOrderSystem};
    /// use nalgebra::{dmatrix, dvector, DVector};
    /// let sys = MdofSystem::new(
    ///     dmatrix![2.0, 1.0; 1.0, 2.0],
    ///     dmatrix![0.0, 0.0; 0.0, 0.0],
    ///     dmatrix![1.0, 0.0; 0.0, 1.0],
    /// )?;
    /// let mut x = DVector::zeros(2);
    /// sys.solve_mass(&dvector![3.0, 3.0], &mut x); // M x = r
    /// assert!((x - dvector![1.0, 1.0]).norm() < 1e-15);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn solve_mass(&self, r: &Self::Coords, out: &mut Self::Coords) {
        let m = self.mass_matrix();
        let out = out.as_mut_slice();
        let r = r.as_slice();
        assert!(
            r.len() == m.nrows() && out.len() == m.nrows(),
            "solve_mass: coordinates have {} and {} entries, the system {}",
            r.len(),
            out.len(),
            m.nrows()
        );
        match SpdFactor::new(&m, "mass matrix") {
            Ok(factor) => {
                out.copy_from_slice(r);
                factor.solve(out);
            }
            Err(_) => out.iter_mut().for_each(|o| *o = T::lit(f64::NAN)),
        }
    }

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
        let mut mv = self.zero_coords();
        self.mul_mass(v, &mut mv);
        T::lit(0.5) * dot(v.as_slice(), mv.as_slice())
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
        let mut kx = self.zero_coords();
        self.mul_stiffness(x, &mut kx);
        T::lit(0.5) * dot(x.as_slice(), kx.as_slice())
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
        let m = self.mass_storage()?.to_dense()?;
        let factor = SpdFactor::new(&m, "mass matrix")?;
        let sm = factor.scale();
        let solve = |a: DMatrix<T>| -> Result<DMatrix<T>> {
            let sa = max_abs(&a);
            if sa == T::zero() {
                return Ok(a);
            }
            let mut x = factor.unit_solve(&(a / sa));
            x *= sa / sm;
            match x.iter().all(|v| v.finite()) {
                true => Ok(x),
                false => Err(VibrationError::Overflow {
                    quantity: "state matrix",
                }),
            }
        };
        let mk = solve(self.stiffness_storage()?.to_dense()?)?;
        let mc = solve(self.damping_storage()?.to_dense()?)?;
        let mut a = crate::numerics::alloc::zeros("state matrix", 2 * n, 2 * n)?;
        for i in 0..n {
            a[(i, n + i)] = T::one();
            for j in 0..n {
                a[(n + i, j)] = -mk[(i, j)];
                a[(n + i, n + j)] = -mc[(i, j)];
            }
        }
        Ok(a)
    }

    /// The input matrix `B` (2n×n) of `y' = A y + B f` with `y = [x; v]`:
    /// `B = [0; M⁻¹]`, so that the load `f` enters the velocity rows.
    ///
    /// # Errors
    ///
    /// As [`state_matrix`](Self::state_matrix).
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{MassSpringDamper, SecondOrderSystem};
    /// let b = MassSpringDamper::new(4.0_f64, 1.0, 8.0)?.input_matrix()?;
    /// assert_eq!((b.nrows(), b.ncols()), (2, 1));
    /// assert_eq!((b[(0, 0)], b[(1, 0)]), (0.0, 0.25)); // 1/m
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn input_matrix(&self) -> Result<DMatrix<T>> {
        let n = self.dof();
        let m = self.mass_storage()?.to_dense()?;
        let factor = SpdFactor::new(&m, "mass matrix")?;
        let mut inv = factor.unit_inverse();
        inv.unscale_mut(factor.scale());
        if !inv.iter().all(|v| v.finite()) {
            return Err(VibrationError::Overflow {
                quantity: "input matrix",
            });
        }
        let mut b = DMatrix::zeros(2 * n, n);
        b.view_mut((n, 0), (n, n)).copy_from(&inv);
        Ok(b)
    }

    /// The undamped natural frequencies `ω₁ ≤ ω₂ ≤ …` in **rad/s**: the square roots of
    /// the eigenvalues of the generalized problem `K φ = ω² M φ`.
    ///
    /// The generic implementation factors `M = L Lᵀ` and takes the eigenvalues of
    /// `L⁻¹ K L⁻ᵀ` by the path of [`Modes`](crate::modal::Modes) (the same numbers), so
    /// the result does not depend on the units beyond its exponent and nothing overflows
    /// while the frequencies are representable; models with a closed form override it.
    /// Up to 256 degrees of freedom each frequency is accurate relative to itself when
    /// `K` is positive definite (from the [`stiffness_elements`](Self::stiffness_elements)
    /// if the model has them); beyond, faer's blocked decompositions give every frequency
    /// to a few `ε ω_max` and those below `0.03 ω_max` are refined by Rayleigh quotients
    /// of their shapes in compensated arithmetic (from the elements when given), to a
    /// few ε relative for well separated ones. A chain
    /// ([`MdofSystem::chain`](crate::MdofSystem::chain)) takes dqds at any size: O(n²),
    /// each frequency relatively accurate.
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
        dense_natural_frequencies(self)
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

/// The default [`SecondOrderSystem::natural_frequencies`]: the dense eigen path on the
/// system's matrices and elements.
pub(crate) fn dense_natural_frequencies<T: Real, S: SecondOrderSystem<T> + ?Sized>(
    s: &S,
) -> Result<Vec<RadPerSec<T>>> {
    Ok(generalized_frequencies(
        &s.mass_storage()?.to_dense()?,
        &s.stiffness_storage()?.to_dense()?,
        s.stiffness_elements()
            .as_ref()
            .map(|(b, k)| (b, k.as_slice())),
    )?
    .into_iter()
    .map(RadPerSec)
    .collect())
}

/// The undamped modes of a system: what [`Modes::new`](crate::modal::Modes::new) holds
/// and exact stepping in modal coordinates uses.
pub(crate) struct UndampedModes<T: Real> {
    /// ω (rad/s), ascending.
    pub(crate) omega: Vec<T>,
    /// The M-orthonormal shapes, one column a mode.
    pub(crate) shapes: DMatrix<T>,
    /// Whether the frequencies are relatively accurate (`K` positive definite).
    pub(crate) relative: bool,
    /// The system's stiffness elements `B`, `k`, if it gives them.
    pub(crate) elements: Option<(DMatrix<T>, Vec<T>)>,
}

/// Whether mode `j` of `omega` (ascending, the frequencies of an `n`-DOF system) is a
/// rigid-body mode: `K` is not known positive definite (`relative` false) and
/// `ωⱼ ≤ √(64 n ε) ω_max`, the size rounding gives a zero eigenvalue on the dense paths.
pub(crate) fn is_rigid_body<T: Real>(omega: &[T], j: usize, relative: bool) -> bool {
    if relative {
        return false;
    }
    let top = omega.iter().fold(T::zero(), |a, b| a.max(*b));
    let tol = (T::lit(64.0 * omega.len() as f64) * T::epsilon()).sqrt();
    omega[j] <= tol * top
}

/// The undamped modes of `s`: the one eigen path (the frequencies of
/// [`dense_natural_frequencies`], with shapes); for a chain (its elements a chain's
/// incidence, a diagonal `M`) the frequencies of the chain path (dqds), with those
/// shapes.
pub(crate) fn undamped_modes<T: Real, S: SecondOrderSystem<T> + ?Sized>(
    s: &S,
) -> Result<UndampedModes<T>> {
    let mass = s.mass_storage()?.to_dense()?;
    let stiffness = s.stiffness_storage()?.to_dense()?;
    let elements = s.stiffness_elements();
    let eig = crate::numerics::linalg::eigen_pair(
        &mass,
        &stiffness,
        elements.as_ref().map(|(b, k)| (b, k.as_slice())),
        true,
    )?;
    let mut omega = eig.omega;
    if let Some((b, k)) = &elements
        && (0..mass.nrows()).all(|j| (0..mass.nrows()).all(|i| i == j || mass[(i, j)] == T::zero()))
        && crate::numerics::dqds::is_chain_incidence(b)
    {
        let m: Vec<T> = (0..mass.nrows()).map(|i| mass[(i, i)]).collect();
        if let Some(w) = crate::numerics::dqds::chain_frequencies(&m, k) {
            omega = w;
        }
    }
    Ok(UndampedModes {
        omega,
        shapes: eig.shapes,
        relative: eig.relative,
        elements,
    })
}

/// `out = A x` without allocating.
pub(crate) fn mat_vec<T: Real>(a: &DMatrix<T>, x: &[T], out: &mut [T]) {
    let n = a.nrows();
    assert!(
        a.ncols() == n && x.len() == n && out.len() == n,
        "operator: coordinates have {} and {} entries, the system {n}",
        x.len(),
        out.len()
    );
    out.iter_mut().for_each(|o| *o = T::zero());
    for j in 0..n {
        let xj = x[j];
        for i in 0..n {
            out[i] += a[(i, j)] * xj;
        }
    }
}

/// `xᵀ y`.
pub(crate) fn dot<T: Real>(x: &[T], y: &[T]) -> T {
    x.iter().zip(y).fold(T::zero(), |s, (a, b)| s + *a * *b)
}

/// How a system's damping matrix `C` is built, from
/// [`SecondOrderSystem::damping_structure`].
///
/// # Examples
///
/// ```
/// use vibration::system::DampingStructure;
/// use vibration::{ChainLink, MdofSystem, SecondOrderSystem};
/// let b = MdofSystem::chain(&[ChainLink { mass: 1.0_f64, stiffness: 4.0, damping: 0.0 }; 3])?;
/// assert_eq!(b.damping_structure(), DampingStructure::Undamped);
/// let r = b.with_rayleigh_damping(0.1, 0.002)?;
/// assert_eq!(r.damping_structure(), DampingStructure::Rayleigh { alpha: 0.1, beta: 0.002 });
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum DampingStructure<T> {
    /// `C = 0`: the force does not depend on the velocity.
    Undamped,
    /// Proportional damping `C = α M + β K` (α in 1/s, β in s); the modes of the
    /// undamped system decouple it.
    Rayleigh {
        /// Mass coefficient α (1/s).
        alpha: T,
        /// Stiffness coefficient β (s).
        beta: T,
    },
    /// Any other (nonzero) damping matrix.
    General,
}

impl<T> DampingStructure<T> {
    /// `true` for [`DampingStructure::Undamped`] (`C = 0`).
    ///
    /// ```
    /// use vibration::system::DampingStructure;
    /// assert!(DampingStructure::<f64>::Undamped.is_undamped());
    /// assert!(!DampingStructure::<f64>::General.is_undamped());
    /// ```
    pub fn is_undamped(&self) -> bool {
        matches!(self, DampingStructure::Undamped)
    }
}
