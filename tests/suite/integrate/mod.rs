//! The time integrators (fixed-step, adaptive, implicit and exact stepping), their
//! driver, and the operators and loads they evaluate.

mod adaptive;
mod bump;
mod discontinuity;
mod dop853;
mod driver;
mod exact;
mod exact_modal;
mod implicit;
mod operators_loads;
mod order;
mod stability;
mod stiff;

use vibration::integrate::{DormandPrince54, DormandPrince853};

/// DOPRI5 at `rtol = atol = tol`.
fn dopri5_at(tol: f64) -> DormandPrince54<f64> {
    DormandPrince54::new(tol, tol).unwrap()
}

/// DOP853 at `rtol = atol = tol`.
fn dop853_at(tol: f64) -> DormandPrince853<f64> {
    DormandPrince853::new(tol, tol).unwrap()
}
