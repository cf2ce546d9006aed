use super::{DampingStructure, SecondOrderSystem};
use crate::Real;
use crate::error::{Result, VibrationError, non_negative, positive};
use crate::matrix::{SymmetricFactor, SymmetricMatrix};
use nalgebra::{DMatrix, DVector};
use std::borrow::Cow;

/// A general n-degree-of-freedom linear system `M x'' + C x' + K x = f(t)` from its
/// matrices: a building, a shaft, a chain of 100 masses.
///
/// `M` must be symmetric positive definite, `C` and `K` symmetric positive semidefinite,
/// all n×n. Symmetry and semidefiniteness are checked to within rounding: an entry may
/// differ from its transpose, and an eigenvalue may fall below zero, by at most
/// `16·n·ε·max|entry|` (ε the machine epsilon of `T`). Units are those of the coordinates: for displacements in m, `M` in
/// kg, `C` in N·s/m, `K` in N/m and `f` in N.
///
/// The matrices are held in the storage their structure fits (diagonal, banded, sparse
/// or dense; see [`matrix`](crate::matrix)), so a product costs O(nnz): a chain of 3000
/// masses holds 9000 numbers and steps in O(n). [`MdofSystem::new`] finds the structure
/// of dense matrices, [`MdofSystem::from_symmetric`] takes matrices already stored. The
/// Cholesky factor of `M` is computed once at construction (in the storage of `M`), so
/// [`acceleration`](SecondOrderSystem::acceleration) solves in place without allocating.
///
/// # Examples
///
/// ```
/// use vibration::{MdofSystem, SecondOrderSystem};
/// use nalgebra::{dmatrix, dvector, DVector};
///
/// let sys = MdofSystem::new(
///     dmatrix![2.0, 0.0; 0.0, 1.0],
///     dmatrix![0.1, 0.0; 0.0, 0.1],
///     dmatrix![6.0, -2.0; -2.0, 4.0],
/// )?;
/// let mut a = DVector::zeros(2);
/// sys.acceleration(&dvector![1.0, 0.0], &dvector![0.0, 0.0], &dvector![0.0, 0.0], &mut a);
/// assert!((a - dvector![-3.0, 2.0]).norm() < 1e-15);
/// assert_eq!(sys.natural_frequencies()?.len(), 2);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone)]
pub struct MdofSystem<T: Real> {
    m: SymmetricMatrix<T>,
    c: SymmetricMatrix<T>,
    k: SymmetricMatrix<T>,
    /// The Cholesky factor of `M`, in its storage (`None` for a diagonal `M`, which is
    /// its own: a solve divides).
    mass_factor: Option<SymmetricFactor<T>>,
    /// How `C` was built (Rayleigh coefficients are kept).
    structure: DampingStructure<T>,
    /// A chain's link stiffnesses (`K = Σᵢ kᵢ dᵢdᵢᵀ`, `dᵢ = eᵢ − eᵢ₋₁`), for
    /// [`SecondOrderSystem::stiffness_elements`].
    links: Option<Vec<T>>,
}

impl<T: Real> MdofSystem<T> {
    /// A system from its mass `m`, damping `c` and stiffness `k` matrices.
    ///
    /// # Errors
    ///
    /// - [`Empty`](VibrationError::Empty) for 0×0 matrices;
    /// - [`NotSquare`](VibrationError::NotSquare) if `M` is not square,
    ///   [`DimensionMismatch`](VibrationError::DimensionMismatch) if `C` or `K` is not the
    ///   size of `M`;
    /// - [`NonFinite`](VibrationError::NonFinite) for a NaN or infinite entry;
    /// - [`NotSymmetric`](VibrationError::NotSymmetric) beyond rounding;
    /// - [`NotPositiveDefinite`](VibrationError::NotPositiveDefinite) for `M`,
    ///   [`NotPositiveSemidefinite`](VibrationError::NotPositiveSemidefinite) for `C`, `K`.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{MdofSystem, VibrationError};
    /// use nalgebra::dmatrix;
    /// let m = dmatrix![1.0_f64, 0.0; 0.0, 1.0];
    /// let z = dmatrix![0.0, 0.0; 0.0, 0.0];
    /// let bad_k = dmatrix![1.0, 0.0; 0.0, -1.0];
    /// assert!(matches!(
    ///     MdofSystem::new(m.clone(), z.clone(), bad_k),
    ///     Err(VibrationError::NotPositiveSemidefinite { name: "stiffness matrix", .. })
    /// ));
    /// assert!(matches!(
    ///     MdofSystem::new(m, z, dmatrix![1.0, 2.0, 3.0]),
    ///     Err(VibrationError::DimensionMismatch { name: "stiffness matrix", .. })
    /// ));
    /// ```
    pub fn new(m: DMatrix<T>, c: DMatrix<T>, k: DMatrix<T>) -> Result<Self> {
        let n = m.nrows();
        if n == 0 || m.ncols() == 0 {
            return Err(VibrationError::Empty {
                name: "mass matrix",
            });
        }
        if m.ncols() != n {
            return Err(VibrationError::NotSquare {
                name: "mass matrix",
                rows: n,
                cols: m.ncols(),
            });
        }
        for (name, a) in [("damping matrix", &c), ("stiffness matrix", &k)] {
            check_size(name, a.nrows(), a.ncols(), n)?;
        }
        Self::from_symmetric(
            SymmetricMatrix::from_dense_named(m, "mass matrix")?,
            SymmetricMatrix::from_dense_named(c, "damping matrix")?,
            SymmetricMatrix::from_dense_named(k, "stiffness matrix")?,
        )
    }

    /// A system from its mass `m`, damping `c` and stiffness `k` matrices as stored (see
    /// [`matrix`](crate::matrix)): a finite-element model assembled by
    /// [`SymmetricMatrix::from_triplets`], a chain by [`SymmetricMatrix::tridiagonal`].
    /// Validation costs what the storage does: `M` is factored (in its storage) once,
    /// and `C`, `K` are proven semidefinite by diagonal dominance (O(nnz)) or, failing
    /// that, by a factorisation of `A/max|Aᵢⱼ| + 16 n ε I` in their storage.
    ///
    /// # Errors
    ///
    /// - [`DimensionMismatch`](VibrationError::DimensionMismatch) if `C` or `K` is not
    ///   the size of `M`;
    /// - [`NotPositiveDefinite`](VibrationError::NotPositiveDefinite) for `M`,
    ///   [`NotPositiveSemidefinite`](VibrationError::NotPositiveSemidefinite) for `C`, `K`
    ///   (the smallest eigenvalue is reported for n ≤ 500, NaN above);
    /// - [`TooLarge`](VibrationError::TooLarge) if the factor of `M` cannot be allocated.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::matrix::SymmetricMatrix;
    /// use vibration::{MdofSystem, SecondOrderSystem};
    /// use vibration::nalgebra::DVector;
    /// // A 10,000-mass chain: three diagonals, O(n) to build, store and step.
    /// let n = 10_000;
    /// let m = SymmetricMatrix::diagonal(vec![1.0_f64; n])?;
    /// let k = SymmetricMatrix::tridiagonal(vec![2e4; n], vec![-1e4; n - 1])?;
    /// let c = SymmetricMatrix::combination(&[(1e-3, &k)])?;
    /// let sys = MdofSystem::from_symmetric(m, c, k)?;
    /// let mut a = DVector::zeros(n);
    /// let x = DVector::from_fn(n, |i, _| if i == 0 { 1e-3 } else { 0.0 });
    /// sys.acceleration(&x, &DVector::zeros(n), &DVector::zeros(n), &mut a);
    /// assert_eq!((a[0], a[1], a[2]), (-20.0, 10.0, 0.0));
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn from_symmetric(
        m: SymmetricMatrix<T>,
        c: SymmetricMatrix<T>,
        k: SymmetricMatrix<T>,
    ) -> Result<Self> {
        let n = m.dim();
        for (name, a) in [("damping matrix", &c), ("stiffness matrix", &k)] {
            check_size(name, a.dim(), a.dim(), n)?;
        }
        let mass_factor = mass_factor(&m)?;
        check_semidefinite("damping matrix", &c)?;
        check_semidefinite("stiffness matrix", &k)?;
        let structure = structure_of(&c);
        Ok(Self {
            m,
            c,
            k,
            mass_factor,
            structure,
            links: None,
        })
    }

    /// A fixed–free chain of masses (a shear building, a train of cars against a wall),
    /// from its links, ground first: link `i` is mass `i` (kg) tied to mass `i − 1` by a
    /// spring (N/m) and a damper (N·s/m); link 0 ties mass 0 to the ground. Coordinates
    /// are the absolute displacements of the masses (m).
    ///
    /// ```text
    /// ground ─k₀,c₀─ m₀ ─k₁,c₁─ m₁ ─ … ─kₙ₋₁,cₙ₋₁─ mₙ₋₁
    /// ```
    ///
    /// # Errors
    ///
    /// [`Empty`](VibrationError::Empty) for no links,
    /// [`NonPositive`](VibrationError::NonPositive) for a mass ≤ 0,
    /// [`Negative`](VibrationError::Negative) for a negative stiffness or damping,
    /// [`NonFinite`](VibrationError::NonFinite) for NaN or infinite input,
    /// [`Overflow`](VibrationError::Overflow) if a diagonal sum `kᵢ + kᵢ₊₁` overflows,
    /// [`TooLarge`](VibrationError::TooLarge) if the three diagonals cannot be
    /// allocated.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{ChainLink, MdofSystem, SecondOrderSystem};
    /// // A three-storey shear building: 1 t floors, 2 MN/m storeys, 2 kN·s/m dampers.
    /// let storey = ChainLink { mass: 1e3, stiffness: 2e6, damping: 2e3 };
    /// let b = MdofSystem::chain(&[storey; 3])?;
    /// let k = b.stiffness();
    /// assert_eq!((k[(0, 0)], k[(0, 1)], k[(2, 2)]), (4e6, -2e6, 2e6));
    /// assert_eq!(b.natural_frequencies()?.len(), 3);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn chain(links: &[ChainLink<T>]) -> Result<Self> {
        let n = links.len();
        if n == 0 {
            return Err(VibrationError::Empty { name: "chain" });
        }
        // One pass: the checks (all at once, the first bad link reported after), the
        // mass diagonal and the bands of C and K (column j: the diagonal entry
        // eⱼ + eⱼ₊₁, then −eⱼ₊₁ below it); C and K are Σ eᵢ dᵢdᵢᵀ with every eᵢ ≥ 0,
        // semidefinite by construction.
        use crate::numerics::alloc::filled;
        let zero = T::zero();
        let mut mass = filled("chain mass matrix", n, zero)?;
        let mut springs = filled("chain springs", n, zero)?;
        let mut kb = filled("chain stiffness matrix", 2 * n, zero)?;
        let mut cb = filled("chain damping matrix", 2 * n, zero)?;
        let mut ok = true;
        for i in 0..n {
            let l = links[i];
            let next = links.get(i + 1).copied().unwrap_or(ChainLink {
                mass: T::one(),
                stiffness: zero,
                damping: zero,
            });
            ok &= l.mass > zero && l.mass.finite() && l.stiffness >= zero && l.damping >= zero;
            mass[i] = l.mass;
            springs[i] = l.stiffness;
            kb[2 * i] = l.stiffness + next.stiffness;
            kb[2 * i + 1] = -next.stiffness;
            cb[2 * i] = l.damping + next.damping;
            cb[2 * i + 1] = -next.damping;
        }
        if !ok {
            for l in links {
                positive("mass", l.mass)?;
                non_negative("stiffness", l.stiffness)?;
                non_negative("damping", l.damping)?;
            }
        }
        for (band, quantity) in [
            (&kb, "chain stiffness matrix"),
            (&cb, "chain damping matrix"),
        ] {
            if !band.iter().step_by(2).fold(true, |ok, x| ok & x.finite()) {
                return Err(VibrationError::Overflow { quantity });
            }
        }
        let c = SymmetricMatrix::from_band(n, 1, cb);
        let k = SymmetricMatrix::from_band(n, 1, kb);
        let m = SymmetricMatrix::from_diagonal(mass);
        let mass_factor = mass_factor(&m)?;
        let structure = structure_of(&c);
        Ok(Self {
            m,
            c,
            k,
            mass_factor,
            structure,
            links: Some(springs),
        })
    }

    /// Returns a copy with Rayleigh (proportional) damping `C = α M + β K`: `alpha` in
    /// 1/s, `beta` in s. Mode `j` then has damping ratio `ζⱼ = α/(2ωⱼ) + β ωⱼ/2`. The
    /// coefficients are kept: [`damping_structure`](SecondOrderSystem::damping_structure)
    /// reports them (or `Undamped` for α = β = 0).
    ///
    /// # Errors
    ///
    /// [`Negative`](VibrationError::Negative) or [`NonFinite`](VibrationError::NonFinite)
    /// for a bad coefficient; [`Overflow`](VibrationError::Overflow) if `C` overflows.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::MdofSystem;
    /// use vibration::ChainLink;
    /// let b = MdofSystem::chain(&[
    ///     ChainLink { mass: 2.0_f64, stiffness: 4.0, damping: 0.0 },
    ///     ChainLink { mass: 1.0, stiffness: 2.0, damping: 0.0 },
    /// ])?
    /// .with_rayleigh_damping(0.1, 0.01)?;
    /// assert!((b.damping()[(0, 0)] - (0.1 * 2.0 + 0.01 * 6.0)).abs() < 1e-15);
    /// assert!((b.damping()[(0, 1)] + 0.01 * 2.0).abs() < 1e-15);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn with_rayleigh_damping(self, alpha: T, beta: T) -> Result<Self> {
        let alpha = non_negative("Rayleigh alpha", alpha)?;
        let beta = non_negative("Rayleigh beta", beta)?;
        let c =
            SymmetricMatrix::combination(&[(alpha, &self.m), (beta, &self.k)]).map_err(|_| {
                VibrationError::Overflow {
                    quantity: "Rayleigh damping matrix",
                }
            })?;
        let structure = if alpha == T::zero() && beta == T::zero() {
            DampingStructure::Undamped
        } else {
            DampingStructure::Rayleigh { alpha, beta }
        };
        Ok(Self {
            c,
            structure,
            ..self
        })
    }

    /// The mass matrix `M`, as stored.
    ///
    /// ```
    /// use vibration::MdofSystem;
    /// use vibration::matrix::Storage;
    /// use nalgebra::DMatrix;
    /// let i = DMatrix::<f64>::identity(3, 3);
    /// let s = MdofSystem::new(i.clone(), i.clone() * 0.0, i.clone())?;
    /// assert_eq!(s.mass().storage(), Storage::Diagonal);
    /// assert_eq!(s.mass().to_dense()?, i);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn mass(&self) -> &SymmetricMatrix<T> {
        &self.m
    }

    /// The damping matrix `C`, as stored.
    ///
    /// ```
    /// use vibration::MdofSystem;
    /// use nalgebra::DMatrix;
    /// let i = DMatrix::<f64>::identity(3, 3);
    /// let s = MdofSystem::new(i.clone(), i.clone() * 0.5, i.clone())?;
    /// assert_eq!(s.damping()[(2, 2)], 0.5);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn damping(&self) -> &SymmetricMatrix<T> {
        &self.c
    }

    /// The stiffness matrix `K`, as stored.
    ///
    /// ```
    /// use vibration::MdofSystem;
    /// use nalgebra::DMatrix;
    /// let i = DMatrix::<f64>::identity(3, 3);
    /// let s = MdofSystem::new(i.clone(), i.clone() * 0.0, i.clone() * 4.0)?;
    /// assert_eq!(s.stiffness()[(0, 0)], 4.0);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn stiffness(&self) -> &SymmetricMatrix<T> {
        &self.k
    }

    /// A copy with the damping matrix `c` (checked as by [`MdofSystem::new`]), the rest
    /// (mass factor, a chain's links) kept.
    pub(crate) fn with_damping_matrix(self, c: SymmetricMatrix<T>) -> Result<Self> {
        check_size("damping matrix", c.dim(), c.dim(), self.dof())?;
        check_semidefinite("damping matrix", &c)?;
        let structure = structure_of(&c);
        Ok(Self {
            c,
            structure,
            ..self
        })
    }
}

/// One link of a [`MdofSystem::chain`]: a mass and the damper and spring that tie it to
/// the previous mass (or, for the first link, to the ground).
///
/// # Examples
///
/// ```
/// use vibration::{ChainLink, MdofSystem};
/// let links: Vec<ChainLink<f64>> = (0..10)
///     .map(|i| ChainLink { mass: 1.0, stiffness: 1000.0 - 50.0 * i as f64, damping: 0.5 })
///     .collect();
/// assert_eq!(MdofSystem::chain(&links)?.mass().dim(), 10);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ChainLink<T> {
    /// The mass (kg).
    pub mass: T,
    /// The damper to the previous mass or the ground (N·s/m).
    pub damping: T,
    /// The spring to the previous mass or the ground (N/m).
    pub stiffness: T,
}

/// The factor of `M`: `None` if `M` is diagonal (and positive, else an error).
fn mass_factor<T: Real>(m: &SymmetricMatrix<T>) -> Result<Option<SymmetricFactor<T>>> {
    match m.diagonal_entries() {
        Some(d) if d.iter().all(|&x| x > T::zero()) => Ok(None),
        Some(_) => Err(VibrationError::NotPositiveDefinite {
            name: "mass matrix",
        }),
        None => SymmetricFactor::new(m, "mass matrix").map(Some),
    }
}

impl<T: Real> MdofSystem<T> {
    /// `b ← M⁻¹ b`.
    #[inline]
    fn solve_mass_in_place(&self, b: &mut [T]) {
        match (&self.mass_factor, self.m.diagonal_entries()) {
            (Some(f), _) => f.solve(b),
            (None, Some(d)) => b.iter_mut().zip(d).for_each(|(x, &d)| *x /= d),
            (None, None) => unreachable!("a mass matrix without a factor is diagonal"),
        }
    }
}

/// A `rows × cols` matrix is `n × n`, or [`DimensionMismatch`](VibrationError::DimensionMismatch).
fn check_size(name: &'static str, rows: usize, cols: usize, n: usize) -> Result<()> {
    if rows != n || cols != n {
        return Err(VibrationError::DimensionMismatch {
            name,
            expected: n,
            rows,
            cols,
        });
    }
    Ok(())
}

/// `Undamped` for a zero damping matrix, else `General`.
fn structure_of<T: Real>(c: &SymmetricMatrix<T>) -> DampingStructure<T> {
    if c.is_zero() {
        DampingStructure::Undamped
    } else {
        DampingStructure::General
    }
}

/// Up to this dimension a matrix that is not semidefinite has its smallest eigenvalue
/// reported (a dense eigen-decomposition).
const EIGENVALUE_REPORT: usize = 500;

fn check_semidefinite<T: Real>(name: &'static str, a: &SymmetricMatrix<T>) -> Result<()> {
    if a.is_semidefinite() {
        return Ok(());
    }
    let n = a.dim();
    let min = match n <= EIGENVALUE_REPORT {
        true => a.to_dense().ok().and_then(|d| {
            nalgebra::SymmetricEigen::try_new(d, T::epsilon(), 1000 * n + 1000).map(|e| {
                e.eigenvalues
                    .iter()
                    .fold(T::lit(f64::INFINITY), |m, &x| m.min(x))
            })
        }),
        false => None,
    };
    Err(VibrationError::NotPositiveSemidefinite {
        name,
        min_eigenvalue: min.map_or(f64::NAN, |m| m.to_f64()),
    })
}

impl<T: Real> MdofSystem<T> {
    /// The dense copy of a matrix for the trait's dense accessors.
    fn dense(a: &SymmetricMatrix<T>) -> DMatrix<T> {
        match a.to_dense() {
            Ok(d) => d,
            Err(e) => {
                panic!("MdofSystem: {e}; use the matrix as stored (mass_storage and its siblings)")
            }
        }
    }
}

impl<T: Real> SecondOrderSystem<T> for MdofSystem<T> {
    type Coords = DVector<T>;

    fn dof(&self) -> usize {
        self.m.dim()
    }

    fn zero_coords(&self) -> DVector<T> {
        DVector::zeros(self.dof())
    }

    /// `M` as a dense matrix (n² entries).
    ///
    /// # Panics
    ///
    /// If the n² entries cannot be allocated (a system of 10⁵ degrees of freedom): read
    /// [`mass_storage`](SecondOrderSystem::mass_storage) or
    /// [`MdofSystem::mass`] instead. The same holds for the damping and stiffness.
    fn mass_matrix(&self) -> DMatrix<T> {
        Self::dense(&self.m)
    }

    fn damping_matrix(&self) -> DMatrix<T> {
        Self::dense(&self.c)
    }

    fn stiffness_matrix(&self) -> DMatrix<T> {
        Self::dense(&self.k)
    }

    /// `M` as stored: borrowed, no copy.
    fn mass_storage(&self) -> Result<Cow<'_, SymmetricMatrix<T>>> {
        Ok(Cow::Borrowed(&self.m))
    }

    /// `C` as stored: borrowed, no copy.
    fn damping_storage(&self) -> Result<Cow<'_, SymmetricMatrix<T>>> {
        Ok(Cow::Borrowed(&self.c))
    }

    /// `K` as stored: borrowed, no copy.
    fn stiffness_storage(&self) -> Result<Cow<'_, SymmetricMatrix<T>>> {
        Ok(Cow::Borrowed(&self.k))
    }

    fn stiffness_elements(&self) -> Option<(DMatrix<T>, Vec<T>)> {
        let links = self.links.as_ref()?;
        let n = links.len();
        // None when n × n entries cannot be allocated: the analyses then report
        // `TooLarge` for the dense matrices they form.
        let mut b = crate::numerics::alloc::zeros("chain incidence matrix", n, n).ok()?;
        for i in 0..n {
            b[(i, i)] = T::one();
            if i > 0 {
                b[(i - 1, i)] = -T::one();
            }
        }
        Some((b, links.clone()))
    }

    /// `a = M⁻¹ (f − C v − K x)` with two products in the storage of `C` and `K` (O(nnz))
    /// and the stored factor of `M`; no allocation.
    ///
    /// # Panics
    ///
    /// If a vector does not have `n` entries (see
    /// [`SecondOrderSystem::acceleration`]).
    ///
    /// ```
    /// use vibration::{MdofSystem, SecondOrderSystem};
    /// use nalgebra::{DMatrix, DVector};
    /// let i = DMatrix::<f64>::identity(2, 2);
    /// let s = MdofSystem::new(i.clone() * 2.0, i.clone() * 0.0, i.clone() * 8.0)?;
    /// let mut a = DVector::zeros(2);
    /// s.acceleration(&DVector::from_element(2, 1.0), &DVector::zeros(2), &DVector::zeros(2), &mut a);
    /// assert!((a - DVector::from_element(2, -4.0)).norm() < 1e-15);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn acceleration(&self, x: &DVector<T>, v: &DVector<T>, f: &DVector<T>, a: &mut DVector<T>) {
        let n = self.dof();
        assert!(
            x.len() == n && v.len() == n && f.len() == n && a.len() == n,
            "MdofSystem::acceleration: vectors must have {n} entries (x {}, v {}, f {}, a {})",
            x.len(),
            v.len(),
            f.len(),
            a.len()
        );
        a.copy_from(f);
        let one = T::one();
        self.c.mul_acc(one, a.as_mut_slice(), -one, v.as_slice());
        self.k.mul_acc(one, a.as_mut_slice(), -one, x.as_slice());
        self.solve_mass_in_place(a.as_mut_slice());
    }

    fn damping_structure(&self) -> DampingStructure<T> {
        self.structure
    }

    fn mul_mass(&self, x: &DVector<T>, out: &mut DVector<T>) {
        self.m.mul_vec(x.as_slice(), out.as_mut_slice());
    }

    fn mul_damping(&self, v: &DVector<T>, out: &mut DVector<T>) {
        self.c.mul_vec(v.as_slice(), out.as_mut_slice());
    }

    fn mul_stiffness(&self, x: &DVector<T>, out: &mut DVector<T>) {
        self.k.mul_vec(x.as_slice(), out.as_mut_slice());
    }

    /// The natural frequencies (rad/s), ascending. For a chain
    /// ([`MdofSystem::chain`]) whose links all have a spring, in O(n²) operations by dqds
    /// on the bidiagonal factor `M^{−½} B diag(√k)` of its `M^{−½} K M^{−½}`, each
    /// frequency accurate relative to itself however graded the chain; otherwise as
    /// [`SecondOrderSystem::natural_frequencies`] says.
    ///
    /// # Errors
    ///
    /// As [`SecondOrderSystem::natural_frequencies`].
    ///
    /// ```
    /// use vibration::{ChainLink, MdofSystem, SecondOrderSystem};
    /// // 1000 storeys: ω_j = 2√(k/m) sin((2j − 1)π/(2(2n + 1))).
    /// let n = 1000;
    /// let storey = ChainLink { mass: 1e3_f64, stiffness: 4e6, damping: 0.0 };
    /// let w = MdofSystem::chain(&vec![storey; n])?.natural_frequencies()?;
    /// let exact = 2.0 * (4e6_f64 / 1e3).sqrt() * (std::f64::consts::PI / (2.0 * (2 * n + 1) as f64)).sin();
    /// assert!((w[0].value() - exact).abs() < 1e-14 * exact);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    fn natural_frequencies(&self) -> Result<Vec<crate::units::RadPerSec<T>>> {
        if let (Some(links), Some(m)) = (&self.links, self.m.diagonal_entries())
            && let Some(w) = crate::numerics::dqds::chain_frequencies(m, links)
        {
            return Ok(w.into_iter().map(crate::units::RadPerSec).collect());
        }
        super::second_order::dense_natural_frequencies(self)
    }

    /// `M⁻¹ r` with the factor stored at construction; no allocation.
    fn solve_mass(&self, r: &DVector<T>, out: &mut DVector<T>) {
        let n = self.dof();
        assert!(
            r.len() == n && out.len() == n,
            "MdofSystem::solve_mass: vectors must have {n} entries (got {} and {})",
            r.len(),
            out.len()
        );
        out.copy_from(r);
        self.solve_mass_in_place(out.as_mut_slice());
    }

    /// `½ vᵀ M v` without allocating.
    fn kinetic_energy(&self, v: &DVector<T>) -> T {
        self.m.half_quadratic_form(v.as_slice())
    }

    /// `½ xᵀ K x` without allocating.
    fn potential_energy(&self, x: &DVector<T>) -> T {
        self.k.half_quadratic_form(x.as_slice())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::dmatrix;

    #[test]
    fn validation() {
        let i = DMatrix::<f64>::identity(2, 2);
        let z = DMatrix::<f64>::zeros(2, 2);
        assert!(matches!(
            MdofSystem::new(DMatrix::<f64>::zeros(0, 0), z.clone(), z.clone()),
            Err(VibrationError::Empty { .. })
        ));
        assert!(matches!(
            MdofSystem::new(DMatrix::<f64>::zeros(2, 3), z.clone(), z.clone()),
            Err(VibrationError::NotSquare { .. })
        ));
        assert!(matches!(
            MdofSystem::new(dmatrix![1.0, 0.5; 0.0, 1.0], z.clone(), z.clone()),
            Err(VibrationError::NotSymmetric {
                name: "mass matrix",
                row: 0,
                col: 1
            })
        ));
        assert!(matches!(
            MdofSystem::new(dmatrix![1.0, 0.0; 0.0, 0.0], z.clone(), z.clone()),
            Err(VibrationError::NotPositiveDefinite { .. })
        ));
        assert!(matches!(
            MdofSystem::new(i.clone(), dmatrix![1.0, 2.0; 2.0, 1.0], z.clone()),
            Err(VibrationError::NotPositiveSemidefinite {
                name: "damping matrix",
                ..
            })
        ));
        assert!(matches!(
            MdofSystem::new(i.clone(), z.clone(), dmatrix![f64::NAN, 0.0; 0.0, 1.0]),
            Err(VibrationError::NonFinite { .. })
        ));
        // A singular but semidefinite stiffness (a free-free chain) is accepted.
        assert!(MdofSystem::new(i, z, dmatrix![1.0, -1.0; -1.0, 1.0]).is_ok());
    }

    #[test]
    fn energy_and_acceleration() {
        let s = MdofSystem::new(
            dmatrix![2.0, 0.0; 0.0, 1.0],
            dmatrix![0.2, -0.1; -0.1, 0.1],
            dmatrix![3.0, -1.0; -1.0, 1.0],
        )
        .unwrap();
        let x = DVector::from_vec(vec![1.0, 2.0]);
        let v = DVector::from_vec(vec![0.5, -0.5]);
        assert_eq!(s.kinetic_energy(&v), 0.5 * (2.0 * 0.25 + 0.25));
        assert_eq!(s.potential_energy(&x), 0.5 * (3.0 - 4.0 + 4.0));
        let mut a = DVector::zeros(2);
        s.acceleration(&x, &v, &DVector::zeros(2), &mut a);
        let expect = -(s.mass_matrix().try_inverse().unwrap())
            * (s.damping_matrix() * &v + s.stiffness_matrix() * &x);
        assert!((a - expect).norm() < 1e-14);
    }
}
