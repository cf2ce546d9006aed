//! Complex modes of a non-classically damped system, from the first-order eigenproblem.

use crate::error::{Result, VibrationError};
use crate::numerics::cdiv;
use crate::units::RadPerSec;
use crate::{Real, SecondOrderSystem};
use nalgebra::DVector;
use num_complex::Complex;

/// A complex mode: an eigenpair `(λ, ψ)` of the first-order form `y' = A y`,
/// `y = [x; v]`, `A = [[0, I], [−M⁻¹K, −M⁻¹C]]`, i.e. a solution `x(t) = Re(ψ e^{λt})` of
/// `M x'' + C x' + K x = 0` with `(λ²M + λC + K) ψ = 0`.
///
/// For an underdamped mode `λ = −ζωₙ ± iωₙ√(1 − ζ²)`: [`natural_frequency`](Self::natural_frequency)
/// `ωₙ = |λ|` (rad/s), [`damping_ratio`](Self::damping_ratio) `ζ = −Re λ/|λ|`,
/// [`damped_frequency`](Self::damped_frequency) `ω_d = Im λ`. Only the member with
/// `Im λ > 0` of each conjugate pair is kept; an overdamped mode gives two real
/// eigenvalues, each kept (`ω_d = 0`, `ζ ≥ 1` read from `−Re λ/|λ| = 1` is then the decay
/// rate's sign only: use [`eigenvalue`](Self::eigenvalue)). The shape `ψ` (the
/// displacement part of the eigenvector) is scaled so that its largest component is 1:
/// the phases of the other components are relative to it. Under classical damping every
/// component has the same phase and `ψ` is the real mode shape.
///
/// # Examples
///
/// ```
/// use vibration::modal::{complex_modes, Modes};
/// use vibration::nalgebra::dmatrix;
/// use vibration::MdofSystem;
/// // A damper on one mass only: not classical, so the modes are complex.
/// let sys = MdofSystem::new(
///     dmatrix![1.0_f64, 0.0; 0.0, 1.0],
///     dmatrix![0.4, 0.0; 0.0, 0.0],
///     dmatrix![2.0, -1.0; -1.0, 2.0],
/// )?;
/// let modes = complex_modes(&sys)?;
/// assert_eq!(modes.len(), 2);
/// let w = Modes::new(&sys)?.frequencies();
/// for (c, w) in modes.iter().zip(&w) {
///     assert!((c.natural_frequency().value() / w.value() - 1.0).abs() < 0.05);
///     assert!(c.damping_ratio() > 0.0 && c.damping_ratio() < 0.2);
/// }
/// let psi = modes[0].shape();
/// assert!(psi[1].im.abs() > 1e-3); // the two masses move out of phase by a bit
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct ComplexMode<T: Real> {
    eigenvalue: Complex<T>,
    shape: DVector<Complex<T>>,
}

impl<T: Real> ComplexMode<T> {
    /// The eigenvalue `λ` (1/s).
    pub fn eigenvalue(&self) -> Complex<T> {
        self.eigenvalue
    }

    /// The natural frequency `ωₙ = |λ|` (rad/s).
    pub fn natural_frequency(&self) -> RadPerSec<T> {
        RadPerSec(self.eigenvalue.re.hypot(self.eigenvalue.im))
    }

    /// The damped frequency `ω_d = Im λ` (rad/s), 0 for an overdamped (real) mode.
    pub fn damped_frequency(&self) -> RadPerSec<T> {
        RadPerSec(self.eigenvalue.im)
    }

    /// The damping ratio `ζ = −Re λ / |λ|` (1 for a real eigenvalue).
    pub fn damping_ratio(&self) -> T {
        let n = self.natural_frequency().value();
        if n == T::zero() {
            T::zero()
        } else {
            -self.eigenvalue.re / n
        }
    }

    /// The displacement shape `ψ`, largest component 1.
    pub fn shape(&self) -> &DVector<Complex<T>> {
        &self.shape
    }
}

/// The complex modes of `system`, ascending in `|λ|` (then `Im λ`): the eigenvalues of the
/// state matrix by a real Schur decomposition, each eigenvector by inverse iteration on
/// `A − λI` (complex LU). See [`ComplexMode`].
///
/// # Errors
///
/// As [`SecondOrderSystem::state_matrix`];
/// [`NoConvergence`](VibrationError::NoConvergence) if the Schur iteration fails.
///
/// # Examples
///
/// See [`ComplexMode`].
pub fn complex_modes<T: Real, S: SecondOrderSystem<T> + ?Sized>(
    system: &S,
) -> Result<Vec<ComplexMode<T>>> {
    let n = system.dof();
    let a = system.state_matrix()?;
    let scale = a.iter().fold(T::zero(), |s, x| s.max(x.abs()));
    let schur = nalgebra::Schur::try_new(a.clone(), T::epsilon(), 1000 * n + 1000).ok_or(
        VibrationError::NoConvergence {
            what: "Schur iteration of the state matrix",
        },
    )?;
    let mut lambdas: Vec<Complex<T>> = schur
        .complex_eigenvalues()
        .iter()
        .copied()
        .filter(|l| l.im >= T::zero())
        .collect();
    lambdas.sort_by(|x, y| {
        let (ax, ay) = (x.re.hypot(x.im), y.re.hypot(y.im));
        ax.partial_cmp(&ay)
            .unwrap_or(core::cmp::Ordering::Equal)
            .then(
                x.im.partial_cmp(&y.im)
                    .unwrap_or(core::cmp::Ordering::Equal),
            )
    });
    let zero = Complex::new(T::zero(), T::zero());
    let ac = a.map(|x| Complex::new(x, T::zero()));
    let mut out = Vec::with_capacity(lambdas.len());
    for lam in lambdas {
        // Inverse iteration with a shift a hair off λ, so A − μI is invertible.
        let off = (scale + lam.re.hypot(lam.im)) * T::lit(64.0) * T::epsilon();
        let mu = lam + Complex::new(off, off);
        let mut shifted = ac.clone();
        for i in 0..2 * n {
            shifted[(i, i)] -= mu;
        }
        let lu = shifted.lu();
        let mut y = DVector::from_fn(2 * n, |i, _| {
            Complex::new(
                T::one() + T::lit(0.1) * T::lit(i as f64),
                T::lit(0.01 * i as f64),
            )
        });
        for _ in 0..3 {
            y = lu.solve(&y).ok_or(VibrationError::NoConvergence {
                what: "inverse iteration of a complex mode",
            })?;
            let big = y
                .iter()
                .fold(T::zero(), |s, z| s.max(z.re.abs() + z.im.abs()));
            if !(big.finite() && big > T::zero()) {
                return Err(VibrationError::NoConvergence {
                    what: "inverse iteration of a complex mode",
                });
            }
            y /= Complex::new(big, T::zero());
        }
        let mut psi: DVector<Complex<T>> = y.rows(0, n).into_owned();
        let (mut imax, mut vmax) = (0, T::zero());
        for (i, z) in psi.iter().enumerate() {
            let a = z.re.hypot(z.im);
            if a > vmax * (T::one() + T::lit(64.0) * T::epsilon()) {
                imax = i;
                vmax = a;
            }
        }
        if vmax == T::zero() {
            psi = DVector::from_element(n, zero);
        } else {
            let pivot = psi[imax];
            psi = psi.map(|z| cdiv(z, pivot));
        }
        out.push(ComplexMode {
            eigenvalue: lam,
            shape: psi,
        });
    }
    Ok(out)
}
