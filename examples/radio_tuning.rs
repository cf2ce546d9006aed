//! Tuning a radio: a series RLC with a 240 µH coil tuned to a station at 1 MHz.
//!
//! The capacitor is chosen so that the circuit resonates at 1 MHz; the coil's resistance
//! sets Q and with it the bandwidth. The current (the voltage across the resistor, the
//! band-pass output) of a neighbouring station 10 kHz or 100 kHz away is attenuated by
//! the ratio printed in dB. Run with `cargo run --example radio_tuning`.

use vibration::frequency::FrequencyResponse;
use vibration::frequency::Polar;
use vibration::prelude::*;

fn main() -> Result<()> {
    let l = 240e-6; // H
    let r = 15.0; // Ω, the coil's resistance
    let station = Hertz::from_mhz(1.0);
    let tuner = SeriesRlc::tuned(r, l, station)?;
    println!("L = {:.0} µH, R = {r} Ω", l * 1e6);
    println!(
        "C = {:.2} pF tunes it to {:.6} MHz",
        tuner.capacitance() * 1e12,
        tuner.resonant_frequency().to_hz().to_mhz()
    );
    let q = tuner.quality_factor();
    let fr = FrequencyResponse::new(&tuner)?;
    let band = fr.velocity_half_power().expect("R > 0");
    let (lo, hi) = (
        band.lower.expect("exists").to_hz(),
        band.upper.expect("exists").to_hz(),
    );
    println!("Q = {q:.1}");
    println!(
        "bandwidth (−3 dB) = {:.2} kHz, from {:.3} kHz to {:.3} kHz",
        hi.to_khz() - lo.to_khz(),
        lo.to_khz(),
        hi.to_khz()
    );
    println!("\nresponse to a station offset from 1 MHz (resistor voltage per source volt):");
    println!("{:>12} {:>12} {:>12}", "offset", "|V_R/V|", "attenuation");
    for offset_khz in [-100.0, -10.0, 0.0, 10.0, 100.0] {
        let f = Hertz::from_khz(1000.0 + offset_khz);
        let g = tuner.resistor_transfer(f)?;
        println!(
            "{:>9} kHz {:>12.5} {:>9.2} dB",
            offset_khz,
            g.magnitude(),
            g.magnitude_db()
        );
    }
    let near = tuner
        .resistor_transfer(Hertz::from_khz(1010.0))?
        .magnitude_db();
    let far = tuner
        .resistor_transfer(Hertz::from_khz(1100.0))?
        .magnitude_db();
    assert!(near < -3.0 && far < near);
    Ok(())
}
