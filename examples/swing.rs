//! Pushing a swing: a mass-spring-damper driven near and at its natural frequency.
//!
//! A child on a swing is (for small angles) a mass on a spring: `m x'' + c x' + k x = F(t)`
//! with `k = m g / L`. Push in time with the swing and each push adds to the motion; push
//! at the wrong rhythm and the pushes fight the swing. This example prints
//!
//! 1. the swing's natural frequency, damping ratio and Q;
//! 2. the build-up when pushed exactly at resonance, split into transient and steady state;
//! 3. an undamped swing at resonance, whose amplitude grows without bound (F₀t/2mω₀);
//! 4. beats when the pushes are 5 % too slow;
//! 5. the steady amplitude against driving frequency (the resonance curve).
//!
//! Run with `cargo run --example swing`.

use vibration::prelude::*;

fn main() -> Result<()> {
    let g = 9.81; // m/s²
    let length = 2.5; // m, rope length
    let m = 25.0; // kg, child and seat
    let k = m * g / length; // N/m, the pendulum's equivalent stiffness
    let zeta = 0.02; // light air and pivot damping
    let swing = MassSpringDamper::from_natural_frequency(m, (k / m).sqrt(), zeta)?;
    let w0 = swing.natural_frequency();
    println!(
        "The swing: m = {m} kg, k = {k:.2} N/m, c = {:.3} N·s/m",
        swing.damping()
    );
    println!(
        "  natural frequency ω₀ = {:.4} rad/s = {:.4} Hz (period {:.3} s)",
        w0.value(),
        swing.natural_frequency_hz().value(),
        w0.period()
    );
    println!(
        "  damping ratio ζ = {}, Q = {:.1}, log decrement δ = {:.4}",
        swing.damping_ratio(),
        swing.quality_factor(),
        swing.log_decrement().unwrap_or(f64::NAN)
    );

    // 2. Pushed at resonance with a 2 N push, from rest.
    let f0 = 2.0; // N: small pushes keep the swing angle small (≈ x / L rad)
    let push = Harmonic::cosine(f0, w0.value())?;
    let r = swing.harmonic_response(push, 0.0, 0.0)?;
    let amp = r.steady_amplitude()?;
    println!("\nPushed at ω = ω₀ with F₀ = {f0} N: steady amplitude F₀/(cω₀) = {amp:.4} m");
    println!(
        "{:>8} {:>11} {:>11} {:>11}",
        "t (s)", "total x", "steady x", "transient"
    );
    for i in 0..=10 {
        let t = 20.0 * i as f64;
        let (total, steady, transient) = (r.at(t)?, r.steady_state(t)?, r.transient(t)?);
        println!(
            "{t:>8.1} {:>11.5} {:>11.5} {:>11.5}",
            total.x, steady.x, transient.x
        );
    }

    // 3. Undamped swing at exact resonance: no steady state, linear growth.
    let ideal = swing.with_damping(0.0)?;
    let r = ideal.harmonic_response(push, 0.0, 0.0)?;
    match r.steady_amplitude() {
        Err(e) => println!("\nUndamped, pushed at ω₀: {e}"),
        // ω₀ = √(k/m) is rounded, so k − mω₀² is a rounding residual, not exactly 0.
        Ok(a) => println!("\nUndamped, pushed at ω₀: steady amplitude {a:.1e} m, i.e. none"),
    }
    println!("{:>8} {:>11} {:>14}", "t (s)", "x", "F₀t/(2mω₀)");
    for i in 0..=5 {
        let t = 2.0 * std::f64::consts::PI / w0.value() * (10.0 * i as f64 + 0.25);
        let envelope = f0 * t / (2.0 * m * w0.value());
        println!("{t:>8.2} {:>11.5} {:>14.5}", r.at(t)?.x, envelope);
    }

    // 4. Pushing 5 % too slow: beats with period 2π/|ω₀ − ω|.
    let slow = Harmonic::cosine(f0, 0.95 * w0.value())?;
    let r = ideal.harmonic_response(slow, 0.0, 0.0)?;
    let beat = 2.0 * std::f64::consts::PI / (0.05 * w0.value());
    println!("\nUndamped, pushed at 0.95 ω₀: beats every {beat:.1} s");
    for i in 0..=8 {
        let t = beat * i as f64 / 8.0;
        println!("{t:>8.2} s {:>10.5} m", r.at(t)?.x);
    }

    // 5. The resonance curve: amplitude and phase lag against driving frequency.
    println!("\nSteady amplitude against driving frequency (ζ = {zeta}):");
    println!(
        "{:>7} {:>9} {:>10} {:>8}",
        "ω/ω₀", "ω (Hz)", "amp (m)", "lag (°)"
    );
    for i in 0..=20 {
        let ratio = 0.5 + 0.05 * i as f64;
        let force = Harmonic::cosine(f0, ratio * w0.value())?;
        let r = swing.harmonic_response(force, 0.0, 0.0)?;
        let a = r.steady_amplitude()?;
        let bar = "#".repeat((a / amp * 50.0).round() as usize);
        println!(
            "{ratio:>7.2} {:>9.4} {a:>10.5} {:>8.1} {bar}",
            ratio * swing.natural_frequency_hz().value(),
            -r.steady_phase()?.to_degrees()
        );
    }
    Ok(())
}
