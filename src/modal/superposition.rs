//! Modal superposition: frequency responses as sums over modes (truncated, with a
//! residual-flexibility correction) and time responses in decoupled modal coordinates.

// Modes are indexed across several parallel arrays (shapes, eigenvalues, ratios, loads).
#![allow(clippy::needless_range_loop)]

use super::Modes;
use crate::analytic::{HarmonicResponse, StepResponse};
use crate::error::{Result, VibrationError, finite};
use crate::forcing::{Harmonic, Step};
use crate::numerics::dynamic::dynamic_stiffness;
use crate::numerics::linalg::SpdFactor;
use crate::units::RadPerSec;
use crate::{MassSpringDamper, Real, SecondOrderSystem};
use nalgebra::{DMatrix, DVector};
use num_complex::Complex;

/// What a truncated modal sum of [`ModalModel`] does with the modes it leaves out.
///
/// `#[non_exhaustive]`: more corrections may be added.
///
/// # Examples
///
/// ```
/// use vibration::modal::{ModalModel, Residual};
/// use vibration::{ChainLink, MdofSystem};
/// let link = ChainLink { mass: 1.0_f64, stiffness: 4.0, damping: 0.0 };
/// let modal = ModalModel::new(&MdofSystem::chain(&[link; 2])?)?;
/// // One mode of two, at ω = 0: the static residual makes the truncated sum exact.
/// let plain = modal.frf_entry(1, 1, 0.0, 1, Residual::Omitted)?;
/// let fixed = modal.frf_entry(1, 1, 0.0, 1, Residual::Static)?;
/// assert!((fixed.re - 0.5).abs() < 1e-15 && plain.re < 0.5);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[non_exhaustive]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Residual {
    /// Left out: the plain sum over the kept modes (the mode-displacement method).
    Omitted,
    /// Their static flexibility added back, `K⁻¹ − Σ_{r ≤ N} φᵣφᵣᵀ/ωᵣ²` (the
    /// residual-flexibility or static correction): exact at ω = 0, accurate well below
    /// `ω_{N+1}`. An error ([`Unbounded`](VibrationError::Unbounded)) for a singular `K`.
    Static,
}

/// A system in modal coordinates: its undamped modes and the damping ratio of each,
/// `ζⱼ = φⱼᵀ C φⱼ/(2ωⱼ)`. Under classical damping (see
/// [`is_classically_damped`](super::is_classically_damped)) the modal equations
///
/// ```text
/// qⱼ'' + 2ζⱼωⱼ qⱼ' + ωⱼ² qⱼ = φⱼᵀ f(t),    x = Σⱼ φⱼ qⱼ
/// ```
///
/// decouple exactly and every result here equals the direct one to rounding; otherwise
/// the off-diagonal modal damping is dropped (the usual approximation, stated, not
/// hidden: [`is_classical`](Self::is_classical) reports it).
///
/// Truncating to the first `N` modes omits the static flexibility of the others; the
/// **residual-flexibility** correction adds it back,
/// `R = K⁻¹ − Σ_{r ≤ N} φᵣφᵣᵀ/ωᵣ²`, exact at ω = 0 and accurate well below `ω_{N+1}`.
///
/// # Examples
///
/// ```
/// use vibration::frequency::Frf;
/// use vibration::modal::{ModalModel, Residual};
/// use vibration::{ChainLink, MdofSystem};
/// let link = ChainLink { mass: 1.0_f64, stiffness: 1000.0, damping: 0.0 };
/// let sys = MdofSystem::chain(&[link; 20])?.with_rayleigh_damping(0.0, 0.01)?;
/// let modal = ModalModel::new(&sys)?;
/// assert!(modal.is_classical());
/// let (w, n) = (3.0, 20);
/// let direct = Frf::new(&sys)?.entry(19, 19, w)?;
/// let all = modal.frf_entry(19, 19, w, n, Residual::Omitted)?;
/// assert!((all - direct).norm() < 1e-11 * direct.norm());
/// // Five modes and the static residual of the fifteen others:
/// let five = modal.frf_entry(19, 19, w, 5, Residual::Static)?;
/// assert!((five - direct).norm() < 1e-3 * direct.norm());
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct ModalModel<T: Real> {
    modes: Modes<T>,
    zeta: Vec<T>,
    classical: bool,
    /// `K⁻¹`, if `K` is invertible (for the residual flexibility).
    flexibility: Option<DMatrix<T>>,
}

impl<T: Real> ModalModel<T> {
    /// The modal model of `system`.
    ///
    /// # Errors
    ///
    /// As [`Modes::new`].
    ///
    /// # Examples
    ///
    /// See [`ModalModel`].
    pub fn new<S: SecondOrderSystem<T> + ?Sized>(system: &S) -> Result<Self> {
        let modes = Modes::new(system)?;
        let zeta = modes.damping_ratios(&system.damping_storage()?.to_dense()?)?;
        let classical = super::is_classically_damped(system)?;
        let flexibility =
            SpdFactor::new(&system.stiffness_storage()?.to_dense()?, "stiffness matrix")
                .ok()
                .map(|f| f.unit_inverse().unscale(f.scale()))
                .filter(|f| f.iter().all(|x| x.finite()));
        Ok(Self {
            modes,
            zeta,
            classical,
            flexibility,
        })
    }

    /// The undamped modes.
    pub fn modes(&self) -> &Modes<T> {
        &self.modes
    }

    /// The modal damping ratios `ζⱼ`.
    pub fn damping_ratios(&self) -> &[T] {
        &self.zeta
    }

    /// Whether the damping is classical (the modal equations decouple exactly).
    pub fn is_classical(&self) -> bool {
        self.classical
    }

    /// Column `j` of the FRF `H(ω)` from the first `n_modes` modes (all: `n`):
    /// `H_ij = Σᵣ φᵢᵣ φⱼᵣ/(ωᵣ² − ω² + 2iζᵣωᵣω)`, plus the residual flexibility of the
    /// omitted modes for [`Residual::Static`].
    ///
    /// **Accuracy: normwise, not componentwise.** The sum runs over terms as large as the
    /// largest `|H|`, so every entry carries an absolute error of a few `n ε max|H|` (from
    /// the shapes and the rounding of the sum), on top of the truncation error: an entry
    /// much smaller than that (the far end of a chain with a 1e8 stiffness contrast, 4e-90
    /// of a 3e-8 peak) comes out as rounding. The direct [`Frf`](crate::frequency::Frf)
    /// is backward stable and, for such a banded system, gets the tiny entry to itself;
    /// [`Frf::condition_estimate`](crate::frequency::Frf::condition_estimate) says how
    /// many digits any method can have at `ω`.
    ///
    /// # Errors
    ///
    /// [`IndexOutOfRange`](VibrationError::IndexOutOfRange) for `j ≥ n` or
    /// `n_modes > n`; [`NonFinite`](VibrationError::NonFinite) or
    /// [`Negative`](VibrationError::Negative) for a bad ω;
    /// [`UndampedResonance`](VibrationError::UndampedResonance) at the frequency of an
    /// undamped mode; [`Unbounded`](VibrationError::Unbounded) if the residual is asked
    /// for with a singular `K` (a rigid-body mode has no static flexibility).
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::modal::{ModalModel, Residual};
    /// use vibration::{ChainLink, MdofSystem};
    /// let link = ChainLink { mass: 1.0_f64, stiffness: 4.0, damping: 0.0 };
    /// let modal = ModalModel::new(&MdofSystem::chain(&[link; 2])?)?;
    /// let x = modal.frf_column(1, 0.0, 2, Residual::Omitted)?; // static: the tip moves 2/4, the middle 1/4
    /// assert!((x[1].re - 0.5).abs() < 1e-15 && (x[0].re - 0.25).abs() < 1e-15);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn frf_column(
        &self,
        j: usize,
        omega: impl Into<RadPerSec<T>>,
        n_modes: usize,
        residual: Residual,
    ) -> Result<DVector<Complex<T>>> {
        let n = self.modes.len();
        if j >= n {
            return Err(VibrationError::IndexOutOfRange {
                name: "load coordinate",
                index: j,
                len: n,
            });
        }
        // A unit load at j: the modal loads are the j-th components of the shapes.
        let w = crate::frequency::check_omega(omega.into().value())?;
        self.check_modes(n_modes)?;
        let phi = self.modes.shapes();
        let modal_load = |r: usize| phi[(j, r)];
        let mut x = self.superpose(modal_load, w, n_modes)?;
        if residual == Residual::Static && n_modes < n {
            let flex = self.flexibility.as_ref().ok_or(VibrationError::Unbounded {
                quantity: "residual flexibility with a rigid-body mode",
            })?;
            let mut rp: DVector<T> = flex.column(j).into_owned();
            let lam = self.modes.eigenvalues();
            for r in 0..n_modes {
                rp.axpy(-phi[(j, r)] / lam[r], &phi.column(r), T::one());
            }
            for i in 0..n {
                x[i].re += rp[i];
            }
        }
        finite_response(x)
    }

    /// `Σ_{r<N} φᵣ qᵣ` with `qᵣ = pᵣ/(ωᵣ² − ω² + 2iζᵣωᵣω)` for the modal loads `pᵣ`.
    fn superpose(
        &self,
        modal_load: impl Fn(usize) -> T,
        w: T,
        n_modes: usize,
    ) -> Result<DVector<Complex<T>>> {
        let n = self.modes.len();
        let phi = self.modes.shapes();
        let lam = self.modes.eigenvalues();
        let mut q_re = DVector::zeros(n_modes);
        let mut q_im = DVector::zeros(n_modes);
        for r in 0..n_modes {
            let pr = modal_load(r);
            // The modal dynamic stiffness ωᵣ² − ω² + 2iζᵣωᵣω (unit modal mass).
            let wr = lam[r].sqrt();
            let d = dynamic_stiffness(T::one(), T::lit(2.0) * self.zeta[r] * wr, lam[r], w);
            if d.re == T::zero() && d.im == T::zero() {
                if pr == T::zero() {
                    continue;
                }
                return Err(if w == T::zero() {
                    VibrationError::Unbounded {
                        quantity: "static response of a rigid-body mode",
                    }
                } else {
                    VibrationError::UndampedResonance { omega: w.to_f64() }
                });
            }
            let q = crate::numerics::cdiv(Complex::new(pr, T::zero()), d);
            q_re[r] = q.re;
            q_im[r] = q.im;
        }
        let basis = phi.columns(0, n_modes);
        let (x_re, x_im) = (basis * &q_re, basis * &q_im);
        Ok(DVector::from_fn(n, |i, _| Complex::new(x_re[i], x_im[i])))
    }

    /// `H_ij(ω)` from the first `n_modes` modes (see [`frf_column`](Self::frf_column)):
    /// accurate normwise, to a few `n ε max|H|`, not relative to a tiny `H_ij` itself (see
    /// there).
    ///
    /// # Errors
    ///
    /// As [`frf_column`](Self::frf_column), and for `i ≥ n`.
    ///
    /// # Examples
    ///
    /// See [`ModalModel`].
    pub fn frf_entry(
        &self,
        i: usize,
        j: usize,
        omega: impl Into<RadPerSec<T>>,
        n_modes: usize,
        residual: Residual,
    ) -> Result<Complex<T>> {
        let n = self.modes.len();
        if i >= n {
            return Err(VibrationError::IndexOutOfRange {
                name: "response coordinate",
                index: i,
                len: n,
            });
        }
        Ok(self.frf_column(j, omega, n_modes, residual)?[i])
    }

    /// The full FRF matrix from the first `n_modes` modes.
    ///
    /// # Errors
    ///
    /// As [`frf_column`](Self::frf_column).
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::modal::{ModalModel, Residual};
    /// use vibration::{ChainLink, MdofSystem};
    /// let link = ChainLink { mass: 1.0_f64, stiffness: 4.0, damping: 0.1 };
    /// let modal = ModalModel::new(&MdofSystem::chain(&[link; 3])?.with_rayleigh_damping(0.0, 0.01)?)?;
    /// let h = modal.frf_matrix(1.0, 3, Residual::Omitted)?;
    /// assert!((h[(0, 2)] - h[(2, 0)]).norm() < 1e-15); // reciprocity
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn frf_matrix(
        &self,
        omega: impl Into<RadPerSec<T>>,
        n_modes: usize,
        residual: Residual,
    ) -> Result<DMatrix<Complex<T>>> {
        let w = omega.into().value();
        let n = self.modes.len();
        let mut h = DMatrix::from_element(n, n, Complex::new(T::zero(), T::zero()));
        for j in 0..n {
            h.set_column(j, &self.frf_column(j, w, n_modes, residual)?);
        }
        Ok(h)
    }

    /// The steady displacement amplitudes `x̂ = H(ω) p` for a real load pattern `p`
    /// (force amplitudes, in phase), from the first `n_modes` modes: `x̂ = Φ q̂` with
    /// `q̂ᵣ = φᵣᵀ p/(ωᵣ² − ω² + 2iζᵣωᵣω)`.
    ///
    /// # Errors
    ///
    /// [`LengthMismatch`](VibrationError::LengthMismatch) for a load of the wrong size;
    /// as [`frf_column`](Self::frf_column).
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::modal::{ModalModel, Residual};
    /// use vibration::{ChainLink, MdofSystem};
    /// let link = ChainLink { mass: 1.0_f64, stiffness: 4.0, damping: 0.0 };
    /// let modal = ModalModel::new(&MdofSystem::chain(&[link])?)?;
    /// assert_eq!(modal.frf_response(&[3.0], 1.0, 1, Residual::Omitted)?[0].re, 1.0); // 3/(4 − 1)
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn frf_response(
        &self,
        load: &[T],
        omega: impl Into<RadPerSec<T>>,
        n_modes: usize,
        residual: Residual,
    ) -> Result<DVector<Complex<T>>> {
        let w = crate::frequency::check_omega(omega.into().value())?;
        let n = self.modes.len();
        self.check_modes(n_modes)?;
        let p = self.load(load)?;
        let phi = self.modes.shapes();
        let modal: Vec<T> = (0..n_modes).map(|r| phi.column(r).dot(&p)).collect();
        let mut x = self.superpose(|r| modal[r], w, n_modes)?;
        if residual == Residual::Static && n_modes < n {
            let flex = self.flexibility.as_ref().ok_or(VibrationError::Unbounded {
                quantity: "residual flexibility with a rigid-body mode",
            })?;
            // R p = K⁻¹ p − Σ_{r < N} φᵣ (φᵣᵀ p)/ωᵣ².
            let lam = self.modes.eigenvalues();
            let mut rp = flex * &p;
            for r in 0..n_modes {
                rp.axpy(-modal[r] / lam[r], &phi.column(r), T::one());
            }
            for i in 0..n {
                x[i].re += rp[i];
            }
        }
        finite_response(x)
    }

    /// The relative error of the static response to the load pattern `p` when only the
    /// first `n_modes` modes are kept, `‖K⁻¹p − Σ_{r<N} φᵣφᵣᵀp/ωᵣ²‖ / ‖K⁻¹p‖`: the
    /// truncation error a modal time response carries (the residual-flexibility
    /// correction removes exactly this part of the frequency response).
    ///
    /// # Errors
    ///
    /// [`Unbounded`](VibrationError::Unbounded) with a singular `K`; as
    /// [`frf_response`](Self::frf_response).
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::modal::{ModalModel, Residual};
    /// use vibration::{ChainLink, MdofSystem};
    /// let link = ChainLink { mass: 1.0_f64, stiffness: 1.0, damping: 0.0 };
    /// let modal = ModalModel::new(&MdofSystem::chain(&[link; 10])?)?;
    /// let tip = {
    ///     let mut p = [0.0; 10];
    ///     p[9] = 1.0;
    ///     p
    /// };
    /// let e1 = modal.static_truncation_error(&tip, 1)?;
    /// let e3 = modal.static_truncation_error(&tip, 3)?;
    /// assert!(e3 < e1 && e1 < 0.2 && modal.static_truncation_error(&tip, 10)? < 1e-13);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn static_truncation_error(&self, load: &[T], n_modes: usize) -> Result<T> {
        self.check_modes(n_modes)?;
        let p = self.load(load)?;
        let flex = self.flexibility.as_ref().ok_or(VibrationError::Unbounded {
            quantity: "static response with a rigid-body mode",
        })?;
        let full = flex * &p;
        let mut part = DVector::zeros(p.len());
        let phi = self.modes.shapes();
        let lam = self.modes.eigenvalues();
        for r in 0..n_modes {
            let pr = phi.column(r).dot(&p);
            part.axpy(pr / lam[r], &phi.column(r), T::one());
        }
        let norm = full.norm();
        if norm == T::zero() {
            return Ok(T::zero());
        }
        Ok((full - part).norm() / norm)
    }

    /// The response to the load `p · F(t)` with the harmonic `F` (a spatial pattern `p`
    /// times one time function) from the displacement `x0` and velocity `v0`, by modal
    /// superposition of the first `n_modes` modes, each by its exact closed form
    /// ([`HarmonicResponse`]): `qᵣ(0) = φᵣᵀ M x₀`, `qᵣ'(0) = φᵣᵀ M v₀`.
    ///
    /// # Errors
    ///
    /// [`LengthMismatch`](VibrationError::LengthMismatch) for vectors of the wrong size;
    /// as [`HarmonicResponse::new`].
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::forcing::Harmonic;
    /// use vibration::frequency::Frf;
    /// use vibration::modal::{ModalModel, Residual};
    /// use vibration::{ChainLink, MdofSystem};
    /// let link = ChainLink { mass: 1.0_f64, stiffness: 100.0, damping: 0.0 };
    /// let sys = MdofSystem::chain(&[link; 4])?.with_rayleigh_damping(0.5, 0.0)?;
    /// let modal = ModalModel::new(&sys)?;
    /// let p = [0.0, 0.0, 0.0, 1.0];
    /// let r = modal.harmonic_response(&p, Harmonic::cosine(1.0, 3.0)?, &[0.0; 4], &[0.0; 4], 4)?;
    /// // After the transient (σ = 0.25/s) the tip follows Re(H x̂ e^{iωt}).
    /// let t = 200.0_f64;
    /// let steady = Frf::new(&sys)?.entry(3, 3, 3.0)?;
    /// let expect = (steady * vibration::num_complex::Complex::new((3.0 * t).cos(), (3.0 * t).sin())).re;
    /// assert!((r.at(t)?[3] - expect).abs() < 1e-12);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn harmonic_response(
        &self,
        load: &[T],
        force: Harmonic<T>,
        x0: &[T],
        v0: &[T],
        n_modes: usize,
    ) -> Result<ModalResponse<T>> {
        let (p, q0, dq0) = self.project(load, x0, v0, n_modes)?;
        let mut modes = Vec::with_capacity(n_modes);
        for r in 0..n_modes {
            let s = self.modal_oscillator(r)?;
            let f = Harmonic::new(force.amplitude() * p[r], force.omega(), force.phase())?;
            modes.push(ModeResponse::Harmonic(HarmonicResponse::new(
                &s, f, q0[r], dq0[r],
            )?));
        }
        Ok(ModalResponse {
            shapes: self.modes.shapes().columns(0, n_modes).into_owned(),
            modes,
        })
    }

    /// The response from rest to the load `p · F(t)` with the step `F`, by modal
    /// superposition of the first `n_modes` modes, each by its exact closed form
    /// ([`StepResponse`]).
    ///
    /// # Errors
    ///
    /// As [`harmonic_response`](Self::harmonic_response) and [`StepResponse::new`].
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::forcing::Step;
    /// use vibration::modal::{ModalModel, Residual};
    /// use vibration::{ChainLink, MdofSystem};
    /// let link = ChainLink { mass: 1.0_f64, stiffness: 1.0, damping: 0.0 };
    /// let sys = MdofSystem::chain(&[link; 3])?.with_rayleigh_damping(0.3, 0.1)?;
    /// let r = ModalModel::new(&sys)?.step_response(&[0.0, 0.0, 1.0], Step::constant(1.0)?, 3)?;
    /// let late = r.at(500.0)?; // settled: K⁻¹ p = [1, 2, 3]
    /// assert!((late[2] - 3.0).abs() < 1e-10 && (late[0] - 1.0).abs() < 1e-10);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn step_response(
        &self,
        load: &[T],
        step: Step<T>,
        n_modes: usize,
    ) -> Result<ModalResponse<T>> {
        let n = self.modes.len();
        let zeros = vec![T::zero(); n];
        let (p, _, _) = self.project(load, &zeros, &zeros, n_modes)?;
        let mut modes = Vec::with_capacity(n_modes);
        for r in 0..n_modes {
            let s = self.modal_oscillator(r)?;
            let f = Step::new(step.amplitude() * p[r], step.start())?;
            modes.push(ModeResponse::Step(StepResponse::new(&s, f)?));
        }
        Ok(ModalResponse {
            shapes: self.modes.shapes().columns(0, n_modes).into_owned(),
            modes,
        })
    }

    /// Mode `r` as a unit-mass oscillator `q'' + 2ζω q' + ω² q`.
    fn modal_oscillator(&self, r: usize) -> Result<MassSpringDamper<T>> {
        let lam = self.modes.eigenvalues()[r];
        let wr = lam.sqrt();
        let c = T::lit(2.0) * self.zeta[r] * wr;
        let c = if c.finite() { c } else { T::zero() };
        MassSpringDamper::new(T::one(), c, lam)
    }

    fn check_modes(&self, n_modes: usize) -> Result<()> {
        let n = self.modes.len();
        if n_modes > n {
            return Err(VibrationError::IndexOutOfRange {
                name: "number of modes",
                index: n_modes,
                len: n,
            });
        }
        Ok(())
    }

    fn load(&self, load: &[T]) -> Result<DVector<T>> {
        let n = self.modes.len();
        if load.len() != n {
            return Err(VibrationError::LengthMismatch {
                name: "load vector",
                left: n,
                right: load.len(),
            });
        }
        for &x in load {
            finite("load", x)?;
        }
        Ok(DVector::from_column_slice(load))
    }

    /// Modal load `Φᵀ p` and initial modal state `Φᵀ M x₀`, `Φᵀ M v₀`.
    fn project(
        &self,
        load: &[T],
        x0: &[T],
        v0: &[T],
        n_modes: usize,
    ) -> Result<(Vec<T>, Vec<T>, Vec<T>)> {
        self.check_modes(n_modes)?;
        let p = self.load(load)?;
        let n = self.modes.len();
        for (name, v) in [("x0", x0), ("v0", v0)] {
            if v.len() != n {
                return Err(VibrationError::LengthMismatch {
                    name,
                    left: n,
                    right: v.len(),
                });
            }
            for &x in v {
                finite(name, x)?;
            }
        }
        let m = self.modes.mass();
        let (mut mx, mut mv) = (DVector::zeros(n), DVector::zeros(n));
        m.mul_vec(x0, mx.as_mut_slice());
        m.mul_vec(v0, mv.as_mut_slice());
        let phi = self.modes.shapes();
        let mut out = (Vec::new(), Vec::new(), Vec::new());
        for r in 0..n_modes {
            let col = phi.column(r);
            out.0.push(col.dot(&p));
            out.1.push(col.dot(&mx));
            out.2.push(col.dot(&mv));
        }
        Ok(out)
    }
}

fn finite_response<T: Real>(x: DVector<Complex<T>>) -> Result<DVector<Complex<T>>> {
    if x.iter().all(|z| z.re.finite() && z.im.finite()) {
        Ok(x)
    } else {
        Err(VibrationError::Overflow {
            quantity: "modal frequency response",
        })
    }
}

#[derive(Debug, Clone, PartialEq)]
enum ModeResponse<T> {
    Harmonic(HarmonicResponse<T>),
    Step(StepResponse<T>),
}

/// A time response assembled from modal closed forms: `x(t) = Σᵣ φᵣ qᵣ(t)` over the
/// modes kept. Made by [`ModalModel::harmonic_response`] and
/// [`ModalModel::step_response`].
///
/// # Examples
///
/// See [`ModalModel::step_response`].
#[derive(Debug, Clone, PartialEq)]
pub struct ModalResponse<T: Real> {
    shapes: DMatrix<T>,
    modes: Vec<ModeResponse<T>>,
}

impl<T: Real> ModalResponse<T> {
    /// The displacements `x(t)` at `t ≥ 0` (s).
    ///
    /// # Errors
    ///
    /// As the modal closed forms' `at` (a bad or negative `t`, overflow).
    ///
    /// # Examples
    ///
    /// See [`ModalModel::harmonic_response`].
    pub fn at(&self, t: T) -> Result<DVector<T>> {
        let q = self.modal_coordinates(t)?;
        Ok(&self.shapes * DVector::from_iterator(q.len(), q.iter().map(|m| m.x)))
    }

    /// The velocities `x'(t)` at `t ≥ 0` (s).
    ///
    /// # Errors
    ///
    /// As [`at`](Self::at).
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::forcing::Step;
    /// use vibration::modal::{ModalModel, Residual};
    /// use vibration::{ChainLink, MdofSystem};
    /// let link = ChainLink { mass: 1.0_f64, stiffness: 1.0, damping: 0.0 };
    /// let r = ModalModel::new(&MdofSystem::chain(&[link; 2])?)?
    ///     .step_response(&[1.0, 0.0], Step::constant(1.0)?, 2)?;
    /// assert_eq!(r.velocity_at(0.0)?.norm(), 0.0); // from rest
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn velocity_at(&self, t: T) -> Result<DVector<T>> {
        let q = self.modal_coordinates(t)?;
        Ok(&self.shapes * DVector::from_iterator(q.len(), q.iter().map(|m| m.v)))
    }

    /// The modal coordinates `qᵣ(t)` (with their rates) at `t ≥ 0`.
    ///
    /// # Errors
    ///
    /// As [`at`](Self::at).
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::forcing::Step;
    /// use vibration::modal::{ModalModel, Residual};
    /// use vibration::{ChainLink, MdofSystem};
    /// let link = ChainLink { mass: 1.0_f64, stiffness: 1.0, damping: 0.0 };
    /// let r = ModalModel::new(&MdofSystem::chain(&[link; 3])?)?
    ///     .step_response(&[1.0, 1.0, 1.0], Step::constant(1.0)?, 2)?;
    /// assert_eq!(r.modal_coordinates(1.0)?.len(), 2); // two modes kept
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn modal_coordinates(&self, t: T) -> Result<Vec<crate::Motion<T>>> {
        self.modes
            .iter()
            .map(|m| match m {
                ModeResponse::Harmonic(h) => h.at(t),
                ModeResponse::Step(s) => s.at(t),
            })
            .collect()
    }
}
