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
/// **Rigid-body modes.** A mode is rigid-body ([`is_rigid_body`](Self::is_rigid_body))
/// when its eigenvalue is zero up to the rounding of the eigen solver at the system's
/// scale: `|λ| ≤ √(128 n ε) ‖A_s‖_max`, `A_s` the state matrix of `(x, v/s)` with `s`
/// the larger of `√‖M⁻¹K‖_max` and `‖M⁻¹C‖_max` (so the test does not depend on the
/// units of time). An undamped rigid-body motion `x = a + bt` is a
/// double (defective) eigenvalue 0 of `A`, which rounding splits into a pair of size
/// `√(ε‖A‖)` (real or complex; one of them "unstable"); such eigenvalues are reported as
/// exactly `λ = 0` (so `ζ = 0`, `ωₙ = 0`), each member of the pair once, so an undamped
/// rigid-body mode appears twice and a damped one once (its velocity's decay
/// `λ = −c/m` is a separate, real and elastic, root). An elastic mode with
/// `ωₙ² ≲ ε ‖A‖` cannot be told from a rigid-body one in the state matrix;
/// [`Modes`](super::Modes) resolves it when `K` is positive definite.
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
/// let undamped = Modes::new(&sys)?;
/// for (c, w) in modes.iter().zip(undamped.frequencies()) {
///     assert!((c.natural_frequency().value() / w.value() - 1.0).abs() < 0.05);
///     assert!(c.damping_ratio() > 0.0 && c.damping_ratio() < 0.2);
/// }
/// let psi = modes[0].shape();
/// assert!(psi[1].im.abs() > 1e-3); // the two masses move out of phase by a bit
/// # Ok::<(), vibration::VibrationError>(())
/// ```
///
/// A free–free pair of masses: the rigid-body mode (twice, undamped) and one elastic mode.
///
/// ```
/// use vibration::modal::complex_modes;
/// use vibration::{ChainLink, MdofSystem};
/// let link = |k| ChainLink { mass: 1.0_f64, stiffness: k, damping: 0.0 };
/// let modes = complex_modes(&MdofSystem::chain(&[link(0.0), link(1.0)])?)?;
/// assert_eq!(modes.iter().filter(|c| c.is_rigid_body()).count(), 2);
/// assert!(modes.iter().all(|c| c.damping_ratio() >= 0.0));
/// let elastic = modes.iter().find(|c| !c.is_rigid_body()).unwrap();
/// assert!((elastic.natural_frequency().value() - 2f64.sqrt()).abs() < 1e-14);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct ComplexMode<T: Real> {
    eigenvalue: Complex<T>,
    shape: DVector<Complex<T>>,
    rigid: bool,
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

    /// Whether this is a rigid-body mode: `λ = 0` up to rounding (see [`ComplexMode`]);
    /// its eigenvalue is then reported as exactly 0.
    pub fn is_rigid_body(&self) -> bool {
        self.rigid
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
    let mut a = system.state_matrix()?;
    // The similar matrix of the state (x, v/s), s the system's rate (√‖M⁻¹K‖ or
    // ‖M⁻¹C‖, whichever is larger): its blocks are all of size s, so the Schur
    // iteration's rounding, and the rigid-body tolerance, are relative to the system's
    // own time scale, not to the 1 of the identity block. The eigenvalues and the
    // displacement rows of the eigenvectors are those of A.
    let block = |a: &nalgebra::DMatrix<T>, c0: usize| {
        let mut m = T::zero();
        for i in n..2 * n {
            for j in c0..c0 + n {
                m = m.max(a[(i, j)].abs());
            }
        }
        m
    };
    let rate = block(&a, 0).sqrt().max(block(&a, n));
    if rate.finite() && rate > T::zero() {
        for i in 0..n {
            for j in 0..n {
                a[(i, n + j)] *= rate;
                a[(n + i, j)] /= rate;
            }
        }
    }
    let scale = a.iter().fold(T::zero(), |s, x| s.max(x.abs()));
    let schur = nalgebra::Schur::try_new(a.clone(), T::epsilon(), 1000 * n + 1000).ok_or(
        VibrationError::NoConvergence {
            what: "Schur iteration of the state matrix",
        },
    )?;
    // Rigid-body eigenvalues: zero to the rounding of the Schur iteration, whose error
    // for the defective double 0 of x = a + bt is √ε ‖A_s‖; each is kept, as exactly 0.
    let zero = Complex::new(T::zero(), T::zero());
    // |λ| ≤ √(128 n ε) ‖A_s‖, compared without squares (no overflow).
    let rigid_tol = (T::lit(128.0 * n as f64) * T::epsilon()).sqrt() * scale;
    let rigid = |l: &Complex<T>| {
        let (a, b) = (l.re.abs(), l.im.abs());
        let big = a.max(b);
        big == T::zero() || {
            let r = a.min(b) / big;
            big <= rigid_tol && big * (T::one() + r * r).sqrt() <= rigid_tol
        }
    };
    let mut lambdas: Vec<(Complex<T>, bool)> = schur
        .complex_eigenvalues()
        .iter()
        .filter_map(|l| {
            if rigid(l) {
                Some((zero, true))
            } else if l.im >= T::zero() {
                Some((*l, false))
            } else {
                None
            }
        })
        .collect();
    lambdas.sort_by(|(x, _), (y, _)| {
        let (ax, ay) = (x.re.hypot(x.im), y.re.hypot(y.im));
        ax.partial_cmp(&ay)
            .unwrap_or(core::cmp::Ordering::Equal)
            .then(
                x.im.partial_cmp(&y.im)
                    .unwrap_or(core::cmp::Ordering::Equal),
            )
    });
    let ac = a.map(|x| Complex::new(x, T::zero()));
    let mut out = Vec::with_capacity(lambdas.len());
    for (lam, rigid) in lambdas {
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
            rigid,
        });
    }
    Ok(out)
}
