//! A washing-machine drum run up through its critical speed: 60.5 kg vibrating mass
//! (drum and unbalance) on 40 kN/m mounts with 5 % damping, a 0.5 kg unbalance at
//! 0.25 m, the drum ramped from rest to 1200 rpm in 20 s. The peaks of the
//! displacement (events on the Dormand–Prince dense output) show the resonance passage:
//! its height and speed against the steady-state resonance of a slow run-up.
//!
//! Run with `cargo run --release --example spin_up`.

use vibration::forcing::RunUp;
use vibration::integrate::{DormandPrince54, Event, Output, Simulation};
use vibration::prelude::{MassSpringDamper, ScalarSystem, VibrationError};
use vibration::units::Rpm;

fn main() -> Result<(), VibrationError> {
    let (mass, me, e) = (60.5, 0.5, 0.25);
    let drum = MassSpringDamper::from_damping_ratio(mass, 40e3, 0.05)?;
    let critical_rpm = drum.natural_frequency().value() * 60.0 / std::f64::consts::TAU;
    let spin = RunUp::linear(me, e, 0.0, Rpm(1200.0), 0.0, 20.0)?;
    let dp = DormandPrince54::new(1e-9, 1e-12)?;
    let run = Simulation::new(&drum, &spin)
        .span(0.0, 25.0)?
        .run(&dp, Output::steps().with_events(&[Event::peak(0)]))?;
    let peaks = run.events();
    let rpm = |t: f64| spin.omega_at(t) * 60.0 / std::f64::consts::TAU;
    let top = peaks
        .iter()
        .max_by(|a, b| a.state.x.total_cmp(&b.state.x))
        .ok_or(VibrationError::NoConvergence {
            what: "no peak found",
        })?;
    println!("critical speed: {critical_rpm:.1} rpm");
    println!(
        "largest displacement peak: {:.2} mm at t = {:.3} s, {:.1} rpm",
        1e3 * top.state.x,
        top.state.t,
        rpm(top.state.t)
    );
    println!(
        "steady-state resonance (a slow run-up): mₑe/(2ζM) = {:.2} mm; far above it: mₑe/M = {:.2} mm",
        1e3 * me * e / (2.0 * 0.05 * mass),
        1e3 * me * e / mass
    );
    let last = peaks.last().map_or(0.0, |p| p.state.x);
    println!(
        "at 1200 rpm: {:.2} mm ({} peaks recorded)",
        1e3 * last,
        peaks.len()
    );
    Ok(())
}
