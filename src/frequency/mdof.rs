//! The FRF matrix `H(ω) = (K − ω²M + iωC)⁻¹` of any system, by a direct complex solve:
//! dense LU, a pivoted banded LU in O(n w²) for banded systems (beams), or an O(n)
//! pivoted tridiagonal solve for chains and shear buildings.

use super::check_omega;
use crate::error::{Result, VibrationError};
use crate::matrix::SymmetricMatrix;
use crate::numerics::cdiv;
use crate::units::RadPerSec;
use crate::{Real, SecondOrderSystem};
use nalgebra::{DMatrix, DVector};
use num_complex::Complex;

/// The frequency-response function of an n-degree-of-freedom system
/// `M x'' + C x' + K x = f̂ e^{iωt}`: the steady amplitude is `x̂ = H(ω) f̂` with
///
/// ```text
/// H(ω) = Z(ω)⁻¹,   Z(ω) = K − ω²M + iωC   (the dynamic stiffness matrix)
/// ```
///
/// `H_ij` is the displacement of coordinate `i` per unit force at coordinate `j` (m/N
/// for a mechanical system). Built once from any [`SecondOrderSystem`] (its matrices are
/// copied in their storage, O(nnz)); each evaluation assembles `Z` and solves. When `M`,
/// `C` and `K` are all tridiagonal (a chain, a shear building, the quarter car) the solve
/// is an O(n) pivoted tridiagonal LU (LAPACK's `gtsv` scheme); when they are banded with
/// a half-bandwidth `w` (a beam: 3), a pivoted banded LU in O(n w²) (`gbsv`'s scheme;
/// sparse matrices first reordered by reverse Cuthill–McKee when that narrows the band);
/// otherwise a dense O(n³) LU. All are backward stable;
/// [`is_tridiagonal`](Self::is_tridiagonal) and [`bandwidth`](Self::bandwidth) say
/// which is used.
///
/// `omega` is a plain number in **rad/s**, a [`RadPerSec`] or a
/// [`Hertz`](crate::units::Hertz).
///
/// # Accuracy
///
/// The dense (LU with partial pivoting) and banded (pivoted `gtsv`) solves are backward
/// stable: the computed `x̂` solves `(Z + δZ) x̂ = f̂` with `‖δZ‖ ≲ n ε ‖Z‖`, so its error
/// is **normwise**, at most about `κ₁(Z) n ε ‖x̂‖` with the condition number
/// [`condition_estimate`](Self::condition_estimate) gives. That bound is all that holds
/// in general: an entry far below the largest (a force felt ten soft springs away,
/// 1e-90 of the peak) is not guaranteed digits of its own, although the banded solve of
/// a chain often gets one to itself (a 4e-90 entry to 1e-12). Modal superposition ([`ModalModel`](crate::modal::ModalModel)) is
/// normwise by nature, relative to `max|H|`. Near a mode with ζ = 4e-8 of a system with
/// `ω_max²/ω₁² ≈ 1e10`, `κ₁` is 3e17: no method (this one, modal sums, LAPACK through
/// numpy) has a correct digit there, and `condition_estimate` says so.
///
/// # Examples
///
/// ```
/// use vibration::frequency::Frf;
/// use vibration::nalgebra::dmatrix;
/// use vibration::MdofSystem;
///
/// // Two unit masses between walls, unit springs, light damping.
/// let sys = MdofSystem::new(
///     dmatrix![1.0_f64, 0.0; 0.0, 1.0],
///     dmatrix![0.02, -0.01; -0.01, 0.02],
///     dmatrix![2.0, -1.0; -1.0, 2.0],
/// )?;
/// let frf = Frf::new(&sys)?;
/// let h = frf.matrix(0.0)?; // static: K⁻¹ = [[2, 1], [1, 2]]/3
/// assert!((h[(0, 1)].re - 1.0 / 3.0).abs() < 1e-15);
/// // Reciprocity: H is symmetric.
/// let h = frf.matrix(1.3)?;
/// assert!((h[(0, 1)] - h[(1, 0)]).norm() < 1e-15 * h[(0, 1)].norm());
/// assert_eq!(frf.entry(1, 0, 1.3)?, frf.column(0, 1.3)?[1]);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Frf<T: Real> {
    m: SymmetricMatrix<T>,
    c: SymmetricMatrix<T>,
    k: SymmetricMatrix<T>,
    tridiagonal: bool,
    /// The half-bandwidth `w` of `Z` when a banded solve (O(n w²)) is used: `2 ≤ w` and
    /// the band `3w + 1` narrower than the matrix.
    band: Option<usize>,
    /// The coordinates' order for the banded solve, `order[k]` the coordinate of row
    /// `k` (reverse Cuthill–McKee for sparse matrices; empty for the natural order).
    order: Vec<usize>,
}

impl<T: Real> Frf<T> {
    /// The FRF of `system`.
    ///
    /// # Errors
    ///
    /// [`NonFinite`](VibrationError::NonFinite) or
    /// [`NotSymmetric`](VibrationError::NotSymmetric) if a matrix is not finite or not
    /// symmetric (only possible for a user implementation of [`SecondOrderSystem`]).
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{frequency::Frf, ChainLink, MdofSystem};
    /// let link = ChainLink { mass: 1.0_f64, stiffness: 1000.0, damping: 1.0 };
    /// let frf = Frf::new(&MdofSystem::chain(&[link; 50])?)?;
    /// assert!(frf.is_tridiagonal());
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn new<S: SecondOrderSystem<T> + ?Sized>(system: &S) -> Result<Self> {
        // The matrices as stored (finite and symmetric by construction).
        let (m, c, k) = (
            system.mass_storage()?.into_owned(),
            system.damping_storage()?.into_owned(),
            system.stiffness_storage()?.into_owned(),
        );
        let mut width = [&m, &c, &k]
            .iter()
            .map(|a| a.bandwidth())
            .max()
            .unwrap_or(0);
        let tridiagonal = width <= 1;
        let sparse = [&m, &c, &k]
            .iter()
            .any(|a| matches!(a.storage(), crate::matrix::Storage::Sparse { .. }));
        let mut order = Vec::new();
        if !tridiagonal
            && sparse
            && let Some((o, w)) = crate::matrix::band_reducing_order(&[&m, &c, &k])
        {
            (order, width) = (o, w);
        }
        let band = (width >= 2 && 3 * width + 1 < m.dim()).then_some(width);
        if band.is_none() {
            order.clear();
        }
        Ok(Self {
            m,
            c,
            k,
            tridiagonal,
            band,
            order,
        })
    }

    /// The number of degrees of freedom n.
    pub fn dof(&self) -> usize {
        self.m.dim()
    }

    /// Whether the banded O(n) solve is used (`M`, `C`, `K` all tridiagonal).
    pub fn is_tridiagonal(&self) -> bool {
        self.tridiagonal
    }

    /// The half-bandwidth `w` of `Z(ω)` (the largest `|i − j|` of a nonzero entry of `M`,
    /// `C` or `K`; for sparse matrices, under the reverse Cuthill–McKee ordering when it
    /// narrows the band): a band of `w ≥ 2` narrower than the matrix is solved by a
    /// pivoted banded LU in O(n w²) a frequency, a tridiagonal one in O(n), others
    /// densely.
    ///
    /// ```
    /// use vibration::frequency::Frf;
    /// use vibration::structures::{Beam, BeamProperties, BeamSupport};
    /// // 40 Hermite elements: two DOF a node, a half-bandwidth of 3.
    /// let props = BeamProperties { length: 1.0, flexural_rigidity: 2800.0, mass_per_length: 3.2 };
    /// let beam = Beam::new(props, BeamSupport::Cantilever, 40)?;
    /// assert_eq!(Frf::new(&beam)?.bandwidth(), 3);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn bandwidth(&self) -> usize {
        self.band
            .unwrap_or(if self.tridiagonal { 1 } else { self.dof() - 1 })
    }

    /// The dynamic stiffness matrix `Z(ω) = K − ω²M + iωC` (N/m).
    ///
    /// # Errors
    ///
    /// [`NonFinite`](VibrationError::NonFinite) or [`Negative`](VibrationError::Negative)
    /// for a bad ω; [`Overflow`](VibrationError::Overflow) if an entry overflows.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{frequency::Frf, MassSpringDamper};
    /// let z = Frf::new(&MassSpringDamper::new(2.0_f64, 0.5, 8.0)?)?.dynamic_stiffness(1.0)?;
    /// assert_eq!((z[(0, 0)].re, z[(0, 0)].im), (6.0, 0.5));
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn dynamic_stiffness(&self, omega: impl Into<RadPerSec<T>>) -> Result<DMatrix<Complex<T>>> {
        let w = check_omega(omega.into().value())?;
        let n = self.dof();
        let mut z = DMatrix::from_element(n, n, Complex::new(T::zero(), T::zero()));
        for j in 0..n {
            for i in 0..n {
                z[(i, j)] = self.z_entry(i, j, w)?;
            }
        }
        Ok(z)
    }

    /// The full FRF matrix `H(ω)` (n×n).
    ///
    /// # Errors
    ///
    /// As [`dynamic_stiffness`](Self::dynamic_stiffness), and
    /// [`UndampedResonance`](VibrationError::UndampedResonance) if `Z(ω)` is singular (an
    /// undamped system exactly at a natural frequency, or a rigid-body mode at ω = 0).
    ///
    /// # Examples
    ///
    /// See [`Frf`].
    pub fn matrix(&self, omega: impl Into<RadPerSec<T>>) -> Result<DMatrix<Complex<T>>> {
        let w = check_omega(omega.into().value())?;
        let n = self.dof();
        if self.tridiagonal || self.band.is_some() {
            // n banded solves, O(n) or O(n w²) each.
            let mut h = DMatrix::from_element(n, n, Complex::new(T::zero(), T::zero()));
            for j in 0..n {
                let col = self.column(j, w)?;
                h.set_column(j, &col);
            }
            return Ok(h);
        }
        // Dense: one LU of Z for all n right-hand sides.
        let z = self.dynamic_stiffness(w)?;
        let h = z
            .lu()
            .try_inverse()
            .ok_or(VibrationError::UndampedResonance { omega: w.to_f64() })?;
        if h.iter().all(|v| v.re.finite() && v.im.finite()) {
            Ok(h)
        } else {
            Err(VibrationError::Overflow {
                quantity: "frequency response",
            })
        }
    }

    /// Column `j` of `H(ω)`: the displacements of every coordinate per unit force at
    /// coordinate `j`.
    ///
    /// # Errors
    ///
    /// [`IndexOutOfRange`](VibrationError::IndexOutOfRange) for `j ≥ n`; as
    /// [`matrix`](Self::matrix).
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{frequency::Frf, ChainLink, MdofSystem};
    /// // Static tip load on two unit springs in series: the tip moves 2, the middle 1.
    /// let link = ChainLink { mass: 1.0_f64, stiffness: 1.0, damping: 0.1 };
    /// let frf = Frf::new(&MdofSystem::chain(&[link; 2])?)?;
    /// let x = frf.column(1, 0.0)?;
    /// assert!((x[0].re - 1.0).abs() < 1e-15 && (x[1].re - 2.0).abs() < 1e-15);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn column(&self, j: usize, omega: impl Into<RadPerSec<T>>) -> Result<DVector<Complex<T>>> {
        let n = self.dof();
        if j >= n {
            return Err(VibrationError::IndexOutOfRange {
                name: "load coordinate",
                index: j,
                len: n,
            });
        }
        let mut f = vec![Complex::new(T::zero(), T::zero()); n];
        f[j] = Complex::new(T::one(), T::zero());
        self.response(&f, omega)
    }

    /// The entry `H_ij(ω)`: displacement at `i` per unit force at `j`.
    ///
    /// # Errors
    ///
    /// [`IndexOutOfRange`](VibrationError::IndexOutOfRange) for `i` or `j ≥ n`; as
    /// [`matrix`](Self::matrix).
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::{frequency::{Frf, FrequencyResponse}, MassSpringDamper};
    /// // One degree of freedom: the 1×1 FRF is the receptance.
    /// let s = MassSpringDamper::new(1.0_f64, 0.3, 2.0)?;
    /// let (a, b) = (Frf::new(&s)?.entry(0, 0, 1.1)?, FrequencyResponse::new(&s)?.receptance(1.1)?);
    /// assert!((a - b).norm() <= 1e-16 * b.norm());
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn entry(&self, i: usize, j: usize, omega: impl Into<RadPerSec<T>>) -> Result<Complex<T>> {
        let n = self.dof();
        if i >= n {
            return Err(VibrationError::IndexOutOfRange {
                name: "response coordinate",
                index: i,
                len: n,
            });
        }
        Ok(self.column(j, omega)?[i])
    }

    /// The steady complex displacements `x̂ = H(ω) f̂` for the complex load amplitudes
    /// `load` (one per coordinate): a force pattern, an influence vector, a road input.
    ///
    /// # Errors
    ///
    /// [`LengthMismatch`](VibrationError::LengthMismatch) if `load.len() ≠ n`;
    /// [`NonFinite`](VibrationError::NonFinite) for a non-finite load; as
    /// [`matrix`](Self::matrix).
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::frequency::Frf;
    /// use vibration::num_complex::Complex;
    /// use vibration::{ChainLink, MdofSystem};
    /// let link = ChainLink { mass: 1.0_f64, stiffness: 4.0, damping: 0.0 };
    /// let frf = Frf::new(&MdofSystem::chain(&[link])?)?;
    /// let x = frf.response(&[Complex::new(3.0, 0.0)], 1.0)?; // 3/(4 − 1)
    /// assert_eq!(x[0].re, 1.0);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn response(
        &self,
        load: &[Complex<T>],
        omega: impl Into<RadPerSec<T>>,
    ) -> Result<DVector<Complex<T>>> {
        let w = check_omega(omega.into().value())?;
        let n = self.dof();
        if load.len() != n {
            return Err(VibrationError::LengthMismatch {
                name: "load vector",
                left: n,
                right: load.len(),
            });
        }
        for f in load {
            crate::error::finite("load", f.re)?;
            crate::error::finite("load", f.im)?;
        }
        let x = if self.tridiagonal {
            self.solve_tridiagonal(load, w, false)?
        } else if let Some(width) = self.band {
            self.solve_banded(load, w, width)?
        } else {
            self.solve_dense(load, w)?
        };
        for v in x.iter() {
            if !(v.re.finite() && v.im.finite()) {
                return Err(VibrationError::Overflow {
                    quantity: "frequency response",
                });
            }
        }
        Ok(x)
    }

    /// An estimate of the 1-norm condition number `κ₁(Z(ω)) = ‖Z‖₁ ‖Z⁻¹‖₁` of the
    /// dynamic stiffness (dimensionless), by Hager's and Higham's estimator (LAPACK's
    /// `zlacn2`: a few solves with `Z` and `Zᴴ`, banded O(n) each for a chain, one LU of
    /// `Z` and one of `Zᵀ` otherwise). The estimate is a lower bound of `κ₁`, in
    /// practice equal to it or within a factor of 3; +∞ if `Z(ω)` is singular or
    /// `‖Z⁻¹‖₁` overflows.
    ///
    /// It says how many digits [`matrix`](Self::matrix), [`column`](Self::column),
    /// [`entry`](Self::entry) and [`response`](Self::response) can have: their solves are
    /// backward stable, so the error of a response `x̂` is at most about
    /// `κ₁ · n ε · ‖x̂‖₁` (normwise, relative to the largest component). Near a lightly
    /// damped mode `κ₁ ≈ ω_max²/(2ζωⱼ²)`-ish grows as `1/ζ`; once it passes `1/ε` no
    /// digit of the response is reliable, whichever method computes it.
    ///
    /// # Errors
    ///
    /// As [`dynamic_stiffness`](Self::dynamic_stiffness).
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::frequency::Frf;
    /// use vibration::modal::Modes;
    /// use vibration::{ChainLink, MdofSystem};
    /// let link = ChainLink { mass: 1.0_f64, stiffness: 1.0, damping: 0.0 };
    /// let sys = MdofSystem::chain(&[link; 5])?.with_modal_damping(&[4e-8; 5])?;
    /// let frf = Frf::new(&sys)?;
    /// assert!(frf.condition_estimate(1.0)? < 100.0); // between modes: well conditioned
    /// let w2 = Modes::new(&sys)?.frequencies()[1];
    /// assert!(frf.condition_estimate(w2)? > 1e7); // at a mode: κ ≈ 1/(2ζ)
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn condition_estimate(&self, omega: impl Into<RadPerSec<T>>) -> Result<T> {
        let w = check_omega(omega.into().value())?;
        let n = self.dof();
        let abs = |z: Complex<T>| z.re.hypot(z.im);
        let mut norm = T::zero();
        // Over the band in the solve's order (‖Z‖₁ does not depend on the order).
        let old = |k: usize| {
            if self.order.is_empty() {
                k
            } else {
                self.order[k]
            }
        };
        let width = self.bandwidth();
        for j in 0..n {
            let mut col = T::zero();
            for i in j.saturating_sub(width)..=(j + width).min(n - 1) {
                col += abs(self.z_entry(old(i), old(j), w)?);
            }
            norm = norm.max(col);
        }
        let infinite = T::one() / T::zero();
        // The dense factorisations of Z and Zᵀ, once.
        let dense = if self.tridiagonal || self.band.is_some() {
            None
        } else {
            let z = self.dynamic_stiffness(w)?;
            Some((z.transpose().lu(), z.lu()))
        };
        let zero = Complex::new(T::zero(), T::zero());
        // Z⁻¹ x (or Z⁻ᴴ x = conj(Z⁻ᵀ conj x)); None if Z is singular or the solve
        // overflows.
        let solve = |x: &[Complex<T>], adjoint: bool| -> Option<DVector<Complex<T>>> {
            let b: Vec<Complex<T>> = if adjoint {
                x.iter().map(|z| z.conj()).collect()
            } else {
                x.to_vec()
            };
            let y = match &dense {
                Some((zt, z)) => {
                    let f = if adjoint { zt } else { z };
                    f.solve(&DVector::from_vec(b))?
                }
                // Z is complex symmetric: Zᵀ = Z for the banded solve.
                None => match self.band {
                    Some(width) => self.solve_banded(&b, w, width).ok()?,
                    None => self.solve_tridiagonal(&b, w, adjoint).ok()?,
                },
            };
            if !y.iter().all(|v| v.re.finite() && v.im.finite()) {
                return None;
            }
            Some(if adjoint { y.map(|z| z.conj()) } else { y })
        };
        let norm1 = |y: &DVector<Complex<T>>| y.iter().fold(T::zero(), |s, &z| s + abs(z));
        let inv_n = T::one() / T::lit(n as f64);
        let mut x = vec![Complex::new(inv_n, T::zero()); n];
        let mut est = T::zero();
        let mut last = usize::MAX;
        for iter in 0..5 {
            let Some(y) = solve(&x, false) else {
                return Ok(infinite);
            };
            let e = norm1(&y);
            if iter > 0 && e <= est {
                break;
            }
            est = e;
            let xi: Vec<Complex<T>> = y
                .iter()
                .map(|&z| {
                    let a = abs(z);
                    if a == T::zero() {
                        Complex::new(T::one(), T::zero())
                    } else {
                        Complex::new(z.re / a, z.im / a)
                    }
                })
                .collect();
            let Some(g) = solve(&xi, true) else {
                return Ok(infinite);
            };
            let j = (0..n).fold(0, |b, i| if abs(g[i]) > abs(g[b]) { i } else { b });
            if j == last {
                break;
            }
            last = j;
            x.iter_mut().for_each(|v| *v = zero);
            x[j] = Complex::new(T::one(), T::zero());
        }
        // Higham's safeguard: x_i = ±(1 + i/(n − 1)), alternating.
        let alt: Vec<Complex<T>> = (0..n)
            .map(|i| {
                let mag = T::one() + T::lit(i as f64) / T::lit((n.max(2) - 1) as f64);
                Complex::new(if i % 2 == 0 { mag } else { -mag }, T::zero())
            })
            .collect();
        let Some(y) = solve(&alt, false) else {
            return Ok(infinite);
        };
        let e = T::lit(2.0) * norm1(&y) / T::lit(3.0 * n as f64);
        Ok(norm * est.max(e))
    }

    /// The dense solve, for any structure (the baseline the banded solve is checked
    /// against).
    pub(crate) fn solve_dense(&self, load: &[Complex<T>], w: T) -> Result<DVector<Complex<T>>> {
        let z = match (
            self.m.dense_entries(),
            self.c.dense_entries(),
            self.k.dense_entries(),
        ) {
            // All three dense: Z from their entries in storage order, in one pass.
            (Some(m), Some(c), Some(k)) => {
                let n = self.dof();
                let zero = Complex::new(T::zero(), T::zero());
                let mut z = DMatrix::from_element(n, n, zero);
                let zs = z.as_mut_slice();
                for (((zv, &m), &c), &k) in zs
                    .iter_mut()
                    .zip(m.as_slice())
                    .zip(c.as_slice())
                    .zip(k.as_slice())
                {
                    *zv = crate::numerics::dynamic::dynamic_stiffness(m, c, k, w);
                }
                if !zs.iter().all(|v| v.re.finite() && v.im.finite()) {
                    return Err(VibrationError::Overflow {
                        quantity: "dynamic stiffness matrix",
                    });
                }
                z
            }
            _ => self.dynamic_stiffness(w)?,
        };
        let b = DVector::from_column_slice(load);
        z.lu()
            .solve(&b)
            .ok_or(VibrationError::UndampedResonance { omega: w.to_f64() })
    }

    /// `Z(ω) x = load` by Gaussian elimination with partial pivoting on the band of
    /// half-width `width` (LAPACK's `gbsv` scheme): row `i` is kept over columns
    /// `i − w ..= i + 2w`, room for the fill the row interchanges bring. O(n w²).
    fn solve_banded(&self, load: &[Complex<T>], w: T, width: usize) -> Result<DVector<Complex<T>>> {
        let n = self.dof();
        let span = 3 * width + 1;
        let zero = Complex::new(T::zero(), T::zero());
        let mut a = crate::numerics::alloc::filled("banded dynamic stiffness", n * span, zero)?;
        // Entry (i, col) at i·span + col − (i − width), for i − width ≤ col ≤ i + 2·width.
        let at = |i: usize, col: usize| i * span + col + width - i;
        let old = |k: usize| {
            if self.order.is_empty() {
                k
            } else {
                self.order[k]
            }
        };
        for i in 0..n {
            for col in i.saturating_sub(width)..=(i + width).min(n - 1) {
                a[at(i, col)] = self.z_entry(old(i), old(col), w)?;
            }
        }
        let mut b: Vec<Complex<T>> = (0..n).map(|k| load[old(k)]).collect();
        let singular = VibrationError::UndampedResonance { omega: w.to_f64() };
        let norm1 = |z: Complex<T>| z.re.abs() + z.im.abs();
        for j in 0..n {
            let last_row = (j + width).min(n - 1);
            let last_col = (j + 2 * width).min(n - 1);
            let p = (j..=last_row).fold(j, |p, r| {
                if norm1(a[at(r, j)]) > norm1(a[at(p, j)]) {
                    r
                } else {
                    p
                }
            });
            if norm1(a[at(p, j)]) == T::zero() {
                return Err(singular);
            }
            if p != j {
                for col in j..=last_col {
                    a.swap(at(j, col), at(p, col));
                }
                b.swap(j, p);
            }
            let pivot = a[at(j, j)];
            for r in j + 1..=last_row {
                let f = cdiv(a[at(r, j)], pivot);
                if f == zero {
                    continue;
                }
                for col in j + 1..=last_col {
                    let v = a[at(j, col)];
                    a[at(r, col)] -= f * v;
                }
                let bj = b[j];
                b[r] -= f * bj;
            }
        }
        for i in (0..n).rev() {
            let mut s = b[i];
            for col in i + 1..=(i + 2 * width).min(n - 1) {
                s -= a[at(i, col)] * b[col];
            }
            b[i] = cdiv(s, a[at(i, i)]);
        }
        let mut x = DVector::from_element(n, zero);
        for (k, v) in b.into_iter().enumerate() {
            x[old(k)] = v;
        }
        Ok(x)
    }

    /// The banded solve of `Z x = load` (or `Zᵀ x = load` if `transpose`).
    fn solve_tridiagonal(
        &self,
        load: &[Complex<T>],
        w: T,
        transpose: bool,
    ) -> Result<DVector<Complex<T>>> {
        let n = self.dof();
        let zero = Complex::new(T::zero(), T::zero());
        // Sub-, main and super-diagonal, and the second super-diagonal that pivoting fills.
        let mut dl = vec![zero; n.saturating_sub(1)];
        let mut d = vec![zero; n];
        let mut du = vec![zero; n.saturating_sub(1)];
        let mut du2 = vec![zero; n.saturating_sub(2)];
        for i in 0..n {
            d[i] = self.z_entry(i, i, w)?;
            if i + 1 < n {
                dl[i] = self.z_entry(i + 1, i, w)?;
                du[i] = self.z_entry(i, i + 1, w)?;
                if transpose {
                    core::mem::swap(&mut dl[i], &mut du[i]);
                }
            }
        }
        let mut b: Vec<Complex<T>> = load.to_vec();
        let singular = VibrationError::UndampedResonance { omega: w.to_f64() };
        let norm1 = |z: Complex<T>| z.re.abs() + z.im.abs();
        // Gaussian elimination with partial pivoting on the tridiagonal band (gtsv).
        for i in 0..n.saturating_sub(1) {
            if norm1(d[i]) >= norm1(dl[i]) {
                // No row interchange.
                if norm1(d[i]) == T::zero() {
                    return Err(singular);
                }
                let f = cdiv(dl[i], d[i]);
                d[i + 1] -= f * du[i];
                b[i + 1] = b[i + 1] - f * b[i];
                if i + 2 < n {
                    du2[i] = zero;
                }
                dl[i] = f;
            } else {
                // Interchange rows i and i + 1.
                let f = cdiv(d[i], dl[i]);
                d[i] = dl[i];
                let tmp = d[i + 1];
                d[i + 1] = du[i] - f * tmp;
                du[i] = tmp;
                if i + 2 < n {
                    du2[i] = du[i + 1];
                    du[i + 1] = -(f * du2[i]);
                }
                let bi = b[i];
                b[i] = b[i + 1];
                b[i + 1] = bi - f * b[i];
                dl[i] = f;
            }
        }
        if norm1(d[n - 1]) == T::zero() {
            return Err(singular);
        }
        // Back substitution with the upper band (d, du, du2).
        let mut x = b;
        x[n - 1] = cdiv(x[n - 1], d[n - 1]);
        if n >= 2 {
            x[n - 2] = cdiv(x[n - 2] - du[n - 2] * x[n - 1], d[n - 2]);
        }
        for i in (0..n.saturating_sub(2)).rev() {
            x[i] = cdiv(x[i] - du[i] * x[i + 1] - du2[i] * x[i + 2], d[i]);
        }
        Ok(DVector::from_vec(x))
    }

    /// `Z_ij = K_ij − ω² M_ij + iω C_ij`.
    #[inline]
    fn z_entry(&self, i: usize, j: usize, w: T) -> Result<Complex<T>> {
        let z = crate::numerics::dynamic::dynamic_stiffness(
            self.m[(i, j)],
            self.c[(i, j)],
            self.k[(i, j)],
            w,
        );
        if z.re.finite() && z.im.finite() {
            Ok(z)
        } else {
            Err(VibrationError::Overflow {
                quantity: "dynamic stiffness matrix",
            })
        }
    }
}
