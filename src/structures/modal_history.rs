//! The time history of a classically damped structure under a sampled ground motion, by
//! modal superposition with every mode stepped exactly.

use super::{GroundMotion, NigamJennings};
use crate::Real;
use crate::error::{Result, VibrationError};
use crate::modal::ModalModel;
use nalgebra::DMatrix;

/// The relative displacements `u(t_k)` (m, one column per sample of `record`, one row
/// per coordinate) of `M u'' + C u' + K u = −M ι a_g(t)` from rest, with the ground
/// acceleration linear between samples, by superposition of the first `n_modes` modes:
///
/// ```text
/// u(t) = Σᵣ φᵣ Γᵣ Dᵣ(t),   Dᵣ'' + 2ζᵣωᵣ Dᵣ' + ωᵣ² Dᵣ = −a_g(t),   Γᵣ = φᵣᵀ M ι
/// ```
///
/// each `Dᵣ` by exact [`NigamJennings`] stepping (so the history is exact at the
/// samples for the piecewise-linear record, to rounding, when the damping is classical;
/// see [`ModalModel::is_classical`]). The static truncation error of the omitted modes
/// for the load pattern `M ι` is [`ModalModel::static_truncation_error`].
///
/// # Errors
///
/// [`LengthMismatch`](VibrationError::LengthMismatch) for an influence vector of the
/// wrong size; [`IndexOutOfRange`](VibrationError::IndexOutOfRange) for more modes
/// than the system has; [`NonPositive`](VibrationError::NonPositive) for a rigid-body
/// mode (ω = 0) among those kept; as [`NigamJennings::new`];
/// [`TooLarge`](VibrationError::TooLarge) (`"modal ground-motion history"`) for more
/// coordinates × samples than memory holds, before any step.
///
/// # Examples
///
/// ```
/// use vibration::modal::ModalModel;
/// use vibration::structures::{modal_ground_motion_history, BuildingDamping, GroundMotion, ShearBuilding};
/// let b = ShearBuilding::uniform(3, 1e5_f64, 1e8, BuildingDamping::Ratio(0.05))?;
/// let modal = ModalModel::new(&b)?;
/// // A constant 1 m/s² ground acceleration held for 20 s: the building settles to the
/// // static drift K⁻¹ M ι (in the −a_g direction).
/// let record = GroundMotion::new(0.01, vec![1.0; 2001])?;
/// let u = modal_ground_motion_history(&modal, b.influence().as_slice(), &record, 3)?;
/// let roof_static = -(3e5 + 2e5 + 1e5) / 1e8;
/// assert!((u[(2, 2000)] / roof_static - 1.0).abs() < 1e-3);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
pub fn modal_ground_motion_history<T: Real>(
    model: &ModalModel<T>,
    influence: &[T],
    record: &GroundMotion<T>,
    n_modes: usize,
) -> Result<DMatrix<T>> {
    let modes = model.modes();
    let n = modes.len();
    if n_modes > n {
        return Err(VibrationError::IndexOutOfRange {
            name: "number of modes",
            index: n_modes,
            len: n,
        });
    }
    let gamma = modes.participation(influence)?;
    let omega = modes.frequencies();
    let zeta = model.damping_ratios();
    let phi = modes.shapes();
    let a = record.samples();
    let mut u = crate::numerics::alloc::zeros("modal ground-motion history", n, a.len())?;
    for r in 0..n_modes {
        crate::error::positive("modal natural frequency", omega[r].value())?;
        let step = NigamJennings::new(omega[r], zeta[r], record.dt())?;
        let col = phi.column(r) * gamma[r];
        let (mut d, mut v) = (T::zero(), T::zero());
        for k in 1..a.len() {
            (d, v) = step.step(d, v, a[k - 1], a[k]);
            u.column_mut(k).axpy(d, &col, T::one());
        }
    }
    if u.iter().all(|x| x.finite()) {
        Ok(u)
    } else {
        Err(VibrationError::Overflow {
            quantity: "modal ground-motion history",
        })
    }
}
