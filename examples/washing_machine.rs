//! A washing machine spinning up: a 60 kg drum on four mounts, an unbalanced load of
//! 0.5 kg at 0.25 m, spin speed from 0 to 1200 rpm.
//!
//! The unbalance `mₑ e ω²` grows with the square of the speed. Below the critical speed
//! the drum follows the force; through it the amplitude peaks (at the *acceleration*
//! resonance `ω₀/√(1 − 2ζ²)`, since the response is `mω²H`); far above it the drum whirls
//! with an amplitude set only by the mass ratio, `mₑ e / M`, and the force sent to the
//! floor, after a minimum, grows again through the dampers. Run with
//! `cargo run --example washing_machine`.

use vibration::frequency::{FrequencyResponse, Polar};
use vibration::prelude::*;

fn main() -> Result<()> {
    let drum = 60.0; // kg
    let (me, e) = (0.5, 0.25); // kg, m
    let total = drum + me; // the unbalance moves with the drum: M includes it
    let k = 40_000.0; // N/m, four mounts together
    let zeta = 0.1;
    let machine = MassSpringDamper::from_damping_ratio(total, k, zeta)?;
    let critical = machine.natural_frequency();
    println!(
        "M = {total} kg, k = {k} N/m, c = {:.1} N·s/m (ζ = {zeta})",
        machine.damping()
    );
    println!(
        "critical speed: {:.1} rpm ({:.3} Hz, {:.2} rad/s)",
        critical.to_rpm().value(),
        critical.to_hz().value(),
        critical.value()
    );
    let fr = FrequencyResponse::new(&machine)?;
    println!(
        "\n{:>8} {:>14} {:>16} {:>14}",
        "rpm", "drum X (mm)", "unbalance F (N)", "floor F (N)"
    );
    let mut peak: (f64, f64) = (0.0, 0.0);
    for i in 0..=24 {
        let rpm = 50.0 * i as f64;
        let w = Rpm(rpm).to_rad_per_sec();
        let force = RotatingUnbalance::new(me, e, w, 0.0)?.amplitude();
        // m X/(mₑ e) = mω²H, and the floor force is the unbalance force times |T|.
        let x = fr.unbalance_ratio(w)?.magnitude() * me * e / total;
        let floor = force * fr.transmissibility(w)?.magnitude();
        if x > peak.1 {
            peak = (rpm, x);
        }
        println!("{rpm:>8.0} {:>14.3} {force:>16.1} {floor:>14.1}", x * 1e3);
    }
    let worst = fr.acceleration_resonance().expect("ζ < 1/√2");
    let x_max = fr.unbalance_ratio(worst)?.magnitude() * me * e / total;
    println!(
        "\nlargest amplitude on the grid: {:.2} mm at {:.0} rpm; exactly: {:.2} mm at {:.1} rpm",
        peak.1 * 1e3,
        peak.0,
        x_max * 1e3,
        worst.to_rpm().value()
    );
    println!(
        "far above resonance the amplitude tends to mₑe/M = {:.2} mm",
        me * e / total * 1e3
    );
    assert!(x_max >= peak.1 && (peak.0 - worst.to_rpm().value()).abs() <= 25.0);
    Ok(())
}
