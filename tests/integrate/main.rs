//! The time integrators (fixed-step, adaptive, implicit and exact stepping), their
//! driver, and the operators and loads they evaluate.

#[path = "../common/mod.rs"]
mod common;

mod adaptive;
mod bump;
mod discontinuity;
mod dop853;
mod driver;
mod exact;
mod hostile;
mod implicit;
mod operators_loads;
mod order;
mod regressions;
mod review_findings;
mod review_integrate;
mod stiff;
