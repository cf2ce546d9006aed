use super::second_order::quadratic_form;
use super::{DampingStructure, SecondOrderSystem};
use crate::Real;
use crate::error::{Result, VibrationError, non_negative, positive};
use crate::numerics::linalg::{SpdFactor, max_abs};
use nalgebra::{Cholesky, DMatrix, DVector};

/// A general n-degree-of-freedom linear system `M x'' + C x' + K x = f(t)` from its
/// matrices: a building, a shaft, a chain of 100 masses.
///
/// `M` must be symmetric positive definite, `C` and `K` symmetric positive semidefinite,
/// all n×n. Symmetry and semidefiniteness are checked to within rounding: an entry may
/// differ from its transpose, and an eigenvalue may fall below zero, by at most
/// `16·n·ε·max|entry|` (ε the machine epsilon of `T`). Units are those of the coordinates: for displacements in m, `M` in
/// kg, `C` in N·s/m, `K` in N/m and `f` in N.
///
/// The Cholesky factor of `M` is computed once at construction, so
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
    m: DMatrix<T>,
    c: DMatrix<T>,
    k: DMatrix<T>,
    /// The scaled Cholesky factor of `M`.
    mass_factor: SpdFactor<T>,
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
            check_size(name, a, n)?;
        }
        for (name, a) in [
            ("mass matrix", &m),
            ("damping matrix", &c),
            ("stiffness matrix", &k),
        ] {
            check_finite_symmetric(name, a)?;
        }
        let mass_factor = SpdFactor::new(&m, "mass matrix")?;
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
    /// [`TooLarge`](VibrationError::TooLarge) if the `n × n` matrices cannot be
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
        for l in links {
            positive("mass", l.mass)?;
            non_negative("stiffness", l.stiffness)?;
            non_negative("damping", l.damping)?;
        }
        let tridiagonal = |e: &dyn Fn(&ChainLink<T>) -> T, name| {
            let mut a = crate::numerics::alloc::zeros(name, n, n)?;
            for i in 0..n {
                let next = if i + 1 < n {
                    e(&links[i + 1])
                } else {
                    T::zero()
                };
                a[(i, i)] = e(&links[i]) + next;
                if i + 1 < n {
                    a[(i, i + 1)] = -next;
                    a[(i + 1, i)] = -next;
                }
            }
            match a.iter().all(|x| x.finite()) {
                true => Ok(a),
                false => Err(VibrationError::Overflow { quantity: name }),
            }
        };
        // The n × n matrices through a fallible allocation: a chain of 10⁵ links asks
        // for 80 GB a matrix, which is an error to report, not an abort.
        let c = tridiagonal(&|l| l.damping, "chain damping matrix")?;
        let k = tridiagonal(&|l| l.stiffness, "chain stiffness matrix")?;
        let mut m = crate::numerics::alloc::zeros("chain mass matrix", n, n)?;
        for (i, l) in links.iter().enumerate() {
            m[(i, i)] = l.mass;
        }
        let mut sys = Self::new(m, c, k)?;
        sys.links = Some(links.iter().map(|l| l.stiffness).collect());
        Ok(sys)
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
        let c = &self.m * alpha + &self.k * beta;
        if !c.iter().all(|x| x.finite()) {
            return Err(VibrationError::Overflow {
                quantity: "Rayleigh damping matrix",
            });
        }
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

    /// The mass matrix `M`.
    ///
    /// ```
    /// use vibration::MdofSystem;
    /// use nalgebra::DMatrix;
    /// let i = DMatrix::<f64>::identity(3, 3);
    /// let s = MdofSystem::new(i.clone(), i.clone() * 0.0, i.clone())?;
    /// assert_eq!(s.mass(), &i);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn mass(&self) -> &DMatrix<T> {
        &self.m
    }

    /// The damping matrix `C`.
    ///
    /// ```
    /// use vibration::MdofSystem;
    /// use nalgebra::DMatrix;
    /// let i = DMatrix::<f64>::identity(3, 3);
    /// let s = MdofSystem::new(i.clone(), i.clone() * 0.5, i.clone())?;
    /// assert_eq!(s.damping()[(2, 2)], 0.5);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn damping(&self) -> &DMatrix<T> {
        &self.c
    }

    /// The stiffness matrix `K`.
    ///
    /// ```
    /// use vibration::MdofSystem;
    /// use nalgebra::DMatrix;
    /// let i = DMatrix::<f64>::identity(3, 3);
    /// let s = MdofSystem::new(i.clone(), i.clone() * 0.0, i.clone() * 4.0)?;
    /// assert_eq!(s.stiffness()[(0, 0)], 4.0);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn stiffness(&self) -> &DMatrix<T> {
        &self.k
    }

    /// A copy with the damping matrix `c` (checked as by [`MdofSystem::new`]), the rest
    /// (mass factor, a chain's links) kept.
    pub(crate) fn with_damping_matrix(self, c: DMatrix<T>) -> Result<Self> {
        check_size("damping matrix", &c, self.dof())?;
        check_finite_symmetric("damping matrix", &c)?;
        check_semidefinite("damping matrix", &c)?;
        let structure = structure_of(&c);
        Ok(Self {
            c,
            structure,
            ..self
        })
    }
}

impl<T: Real> MdofSystem<T> {
    fn check_len(&self, what: &str, a: usize, b: usize) {
        let n = self.dof();
        assert!(
            a == n && b == n,
            "MdofSystem::{what}: vectors must have {n} entries (got {a} and {b})"
        );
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
/// assert_eq!(MdofSystem::chain(&links)?.mass().nrows(), 10);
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

/// The tolerance for "equal within rounding" in an n×n matrix with largest entry `scale`.
fn rounding<T: Real>(n: usize, scale: T) -> T {
    T::lit(16.0 * n as f64) * T::epsilon() * scale
}

/// `a` is `n × n`, or [`DimensionMismatch`](VibrationError::DimensionMismatch).
fn check_size<T: Real>(name: &'static str, a: &DMatrix<T>, n: usize) -> Result<()> {
    if a.nrows() != n || a.ncols() != n {
        return Err(VibrationError::DimensionMismatch {
            name,
            expected: n,
            rows: a.nrows(),
            cols: a.ncols(),
        });
    }
    Ok(())
}

/// `Undamped` for a zero damping matrix, else `General`.
fn structure_of<T: Real>(c: &DMatrix<T>) -> DampingStructure<T> {
    if c.iter().all(|x| *x == T::zero()) {
        DampingStructure::Undamped
    } else {
        DampingStructure::General
    }
}

fn check_finite_symmetric<T: Real>(name: &'static str, a: &DMatrix<T>) -> Result<()> {
    if let Some(bad) = a.iter().find(|x| !x.finite()) {
        return Err(VibrationError::NonFinite {
            name,
            value: bad.to_f64(),
        });
    }
    let tol = rounding(a.nrows(), max_abs(a));
    for j in 0..a.ncols() {
        for i in 0..j {
            if (a[(i, j)] - a[(j, i)]).abs() > tol {
                return Err(VibrationError::NotSymmetric {
                    name,
                    row: i,
                    col: j,
                });
            }
        }
    }
    Ok(())
}

fn check_semidefinite<T: Real>(name: &'static str, a: &DMatrix<T>) -> Result<()> {
    let n = a.nrows();
    let scale = max_abs(a);
    if scale == T::zero() {
        return Ok(());
    }
    // Work on A / max|Aᵢⱼ| (entries in [−1, 1]): nothing can overflow.
    // A + δI is positive definite for every A that is semidefinite within rounding.
    let unit = a / scale;
    let shifted = &unit + DMatrix::identity(n, n) * rounding(n, T::one());
    if Cholesky::new(shifted).is_some() {
        return Ok(());
    }
    let sym = (&unit + unit.transpose()) * T::lit(0.5);
    let min = nalgebra::SymmetricEigen::try_new(sym, T::epsilon(), 1000 * n + 1000)
        .map(|e| e.eigenvalues.iter().fold(T::one(), |m, &x| m.min(x)) * scale);
    Err(VibrationError::NotPositiveSemidefinite {
        name,
        min_eigenvalue: min.map_or(f64::NAN, |m| m.to_f64()),
    })
}

impl<T: Real> SecondOrderSystem<T> for MdofSystem<T> {
    type Coords = DVector<T>;

    fn dof(&self) -> usize {
        self.m.nrows()
    }

    fn zero_coords(&self) -> DVector<T> {
        DVector::zeros(self.dof())
    }

    fn mass_matrix(&self) -> DMatrix<T> {
        self.m.clone()
    }

    fn damping_matrix(&self) -> DMatrix<T> {
        self.c.clone()
    }

    fn stiffness_matrix(&self) -> DMatrix<T> {
        self.k.clone()
    }

    fn stiffness_elements(&self) -> Option<(DMatrix<T>, Vec<T>)> {
        let links = self.links.as_ref()?;
        let n = links.len();
        let mut b = DMatrix::zeros(n, n);
        for i in 0..n {
            b[(i, i)] = T::one();
            if i > 0 {
                b[(i - 1, i)] = -T::one();
            }
        }
        Some((b, links.clone()))
    }

    /// `a = M⁻¹ (f − C v − K x)` with two matrix–vector products and the stored Cholesky
    /// factor; no allocation.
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
        a.gemv(-T::one(), &self.c, v, T::one());
        a.gemv(-T::one(), &self.k, x, T::one());
        self.mass_factor.solve(a.as_mut_slice());
    }

    fn damping_structure(&self) -> DampingStructure<T> {
        self.structure
    }

    fn mul_mass(&self, x: &DVector<T>, out: &mut DVector<T>) {
        self.check_len("mul_mass", x.len(), out.len());
        out.gemv(T::one(), &self.m, x, T::zero());
    }

    fn mul_damping(&self, v: &DVector<T>, out: &mut DVector<T>) {
        self.check_len("mul_damping", v.len(), out.len());
        out.gemv(T::one(), &self.c, v, T::zero());
    }

    fn mul_stiffness(&self, x: &DVector<T>, out: &mut DVector<T>) {
        self.check_len("mul_stiffness", x.len(), out.len());
        out.gemv(T::one(), &self.k, x, T::zero());
    }

    /// `M⁻¹ r` with the Cholesky factor stored at construction; no allocation.
    fn solve_mass(&self, r: &DVector<T>, out: &mut DVector<T>) {
        self.check_len("solve_mass", r.len(), out.len());
        out.copy_from(r);
        self.mass_factor.solve(out.as_mut_slice());
    }

    /// `½ vᵀ M v` without allocating.
    fn kinetic_energy(&self, v: &DVector<T>) -> T {
        quadratic_form(&self.m, v.as_slice())
    }

    /// `½ xᵀ K x` without allocating.
    fn potential_energy(&self, x: &DVector<T>) -> T {
        quadratic_form(&self.k, x.as_slice())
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
        let expect =
            -(s.mass().clone().try_inverse().unwrap()) * (s.damping() * &v + s.stiffness() * &x);
        assert!((a - expect).norm() < 1e-14);
    }
}
