//! A car driving over a wavy road: the quarter-car model.
//!
//! Prints the body-bounce and wheel-hop frequencies, then, for a sinusoidal road
//! (`z_r = Z_r cos ωt`, the wavelength λ driven at speed V gives ω = 2πV/λ), the body
//! and wheel transmissibility, the suspension working space and the tyre deflection
//! against frequency: ride comfort wants a small body response, road holding a small
//! tyre deflection, and the damper trades bounce control against isolation.
//!
//! Run with `cargo run --example suspension`.

use vibration::units::Hertz;
use vibration::{QuarterCar, QuarterCarParameters, Result, SecondOrderSystem};

fn main() -> Result<()> {
    // A quarter of a mid-size car.
    let params = QuarterCarParameters {
        sprung_mass: 300.0,             // kg
        unsprung_mass: 40.0,            // kg
        suspension_stiffness: 20_000.0, // N/m
        suspension_damping: 1_500.0,    // N·s/m
        tyre_stiffness: 200_000.0,      // N/m
        tyre_damping: 0.0,
    };
    let car = QuarterCar::new(params)?;
    let w = car.natural_frequencies()?;
    println!(
        "body bounce {:.3} Hz, wheel hop {:.2} Hz",
        w[0].to_hz().value(),
        w[1].to_hz().value()
    );

    println!("\nper 1 cm of road amplitude:");
    println!(
        "{:>8} {:>9} {:>10} {:>10} {:>12} {:>10}",
        "f (Hz)", "ω (rad/s)", "body (cm)", "wheel (cm)", "travel (cm)", "tyre (cm)"
    );
    for i in 0..=24 {
        let hz = 0.25 * 1.25f64.powi(i);
        let omega = 2.0 * std::f64::consts::PI * hz;
        let r = car.road_response(Hertz(hz))?;
        println!(
            "{hz:>8.3} {omega:>9.2} {:>10.4} {:>10.4} {:>12.4} {:>10.4}",
            r.body.norm(),
            r.wheel.norm(),
            r.suspension_travel.norm(),
            r.tyre_deflection.norm()
        );
    }

    // The damper trade-off: more damping tames the bounce resonance but passes more of
    // the road to the body in the isolation range between the two resonances.
    println!("\ndamper trade-off (body per cm of road):");
    println!("{:>14} {:>12} {:>12}", "cs (N·s/m)", "at bounce", "at 4 Hz");
    let isolation = Hertz(4.0);
    for cs in [500.0, 1_500.0, 3_000.0, 6_000.0] {
        let c = QuarterCar::new(QuarterCarParameters {
            suspension_damping: cs,
            ..params
        })?;
        let bounce = c.road_response(c.natural_frequencies()?[0])?.body.norm();
        let iso = c.road_response(isolation)?.body.norm();
        println!("{cs:>14} {bounce:>12.3} {iso:>12.3}");
    }
    Ok(())
}
