//! A footbridge deck swaying under a harmonic load: a simply supported Euler–Bernoulli
//! beam by finite elements, its natural frequencies against the analytic
//! `ωⱼ = (jπ)² √(EI/(ρA L⁴))`, and the midspan frequency response to a force at
//! midspan near the first mode (a crowd walking in step, a gusting wind). Then the same
//! deck in 2000 elements (4000 DOF): its banded frequency response, each frequency in
//! O(n), finds the resonances without an eigen-decomposition.
//!
//! Run with `cargo run --release --example bridge` (the fine deck's sweep takes about a
//! second optimised, ten in an unoptimised build).

use vibration::frequency::Frf;
use vibration::structures::{Beam, BeamProperties, BeamSupport};
use vibration::units::Hertz;
use vibration::{Result, SecondOrderSystem};

fn main() -> Result<()> {
    // A 30 m steel–concrete footbridge: EI = 1.5 GN·m², 2 t per metre of deck.
    let deck = BeamProperties {
        length: 30.0_f64,
        flexural_rigidity: 1.5e9,
        mass_per_length: 2.0e3,
    };
    let elements = 20;
    let beam = Beam::new(deck, BeamSupport::SimplySupported, elements)?;
    let fe = beam.natural_frequencies()?;
    let exact = beam.exact_frequencies(5)?;
    println!(
        "simply supported deck, L = 30 m, {elements} Hermite cubic elements ({} DOFs)",
        beam.dof()
    );
    println!(
        "{:>5} {:>12} {:>12} {:>12}",
        "mode", "FE (Hz)", "exact (Hz)", "rel. error"
    );
    for j in 0..5 {
        let (a, b) = (fe[j].to_hz().value(), exact[j].to_hz().value());
        println!("{:>5} {a:>12.6} {b:>12.6} {:>12.2e}", j + 1, a / b - 1.0);
    }

    // 1 % damping in modes 1 and 3 (Rayleigh: ζ = α/2ω + βω/2 at both).
    let (w1, w3) = (fe[0].value(), fe[2].value());
    let zeta = 0.01;
    let beta = 2.0 * zeta / (w1 + w3);
    let alpha = 2.0 * zeta * w1 * w3 / (w1 + w3);
    let beam = beam.with_rayleigh_damping(alpha, beta)?;
    let mid = beam.midspan_dof().expect("an even mesh has a midspan node");
    let frf = Frf::new(&beam)?;

    println!(
        "\nmidspan receptance per kN at midspan (Rayleigh α = {alpha:.4} 1/s, β = {beta:.3e} s):"
    );
    println!("{:>9} {:>14} {:>10}", "f (Hz)", "|x| (mm/kN)", "phase (°)");
    let f1 = fe[0].to_hz().value();
    for r in [
        0.5, 0.8, 0.9, 0.95, 0.98, 0.99, 1.0, 1.01, 1.02, 1.05, 1.1, 1.5, 2.0,
    ] {
        let h = frf.entry(mid, mid, Hertz(r * f1))?;
        println!(
            "{:>9.4} {:>14.4} {:>10.1}",
            r * f1,
            h.norm() * 1e3 * 1e3,
            h.arg().to_degrees()
        );
    }
    let peaks = frf.peaks(mid, mid, 0.5 * w1, 30.0 * w1, 2000)?;
    println!("\nmidspan FRF peaks (the even modes have a node at midspan and do not show):");
    for p in &peaks {
        let f = p.omega.to_hz().value();
        let z = p
            .half_power
            .bandwidth()
            .map(|b| b.value() / (2.0 * p.omega.value()));
        println!(
            "  {f:8.4} Hz  |H| = {:.4e} m/N  half-power ζ ≈ {}",
            p.magnitude,
            z.map_or("–".to_string(), |z| format!("{z:.4}"))
        );
    }

    // A 1 kN load at 0.98 f₁: the steady midspan amplitude, and the static deflection
    // under the same load, F L³/(48 EI).
    let h = frf.entry(mid, mid, Hertz(0.98 * f1))?;
    let static_mid = 1e3 * 30f64.powi(3) / (48.0 * 1.5e9);
    println!(
        "\n1 kN at {:.3} Hz: midspan amplitude {:.2} mm ({:.0}× the static {:.3} mm)",
        0.98 * f1,
        h.norm() * 1e3 * 1e3,
        h.norm() * 1e3 / static_mid,
        static_mid * 1e3
    );
    let h0 = frf.entry(mid, mid, 0.0)?;
    assert!(
        (h0.re * 1e3 / static_mid - 1.0).abs() < 1e-9,
        "FE reproduces FL³/48EI"
    );
    assert!((fe[0].value() / exact[0].value() - 1.0).abs() < 1e-5);

    // The deck in 2000 elements, with the same damping: the FRF is banded (a pivoted
    // band LU per frequency), so its peaks come at O(n) a frequency.
    let clock = std::time::Instant::now();
    let fine =
        Beam::new(deck, BeamSupport::SimplySupported, 2000)?.with_rayleigh_damping(alpha, beta)?;
    let fine_frf = Frf::new(&fine)?;
    let built = clock.elapsed().as_secs_f64();
    let fine_mid = fine.midspan_dof().expect("an even mesh has a midspan node");
    let clock = std::time::Instant::now();
    let points = 400;
    let fine_peaks = fine_frf.peaks(fine_mid, fine_mid, 0.5 * w1, 30.0 * w1, points)?;
    let swept = clock.elapsed().as_secs_f64();
    println!(
        "
the deck in 2000 elements ({} DOF, band {}): built in {built:.3} s, {points} frequencies swept in {swept:.2} s",
        fine.dof(),
        fine_frf.bandwidth()
    );
    println!(
        "{:>5} {:>14} {:>14} {:>14}",
        "mode", "20 el. (Hz)", "2000 el. (Hz)", "exact (Hz)"
    );
    for (k, p) in fine_peaks.iter().enumerate().take(3) {
        // The odd modes (1, 3, 5) show at midspan.
        let j = 2 * k;
        let coarse = peaks.get(k).map_or(f64::NAN, |q| q.omega.to_hz().value());
        println!(
            "{:>5} {coarse:>14.6} {:>14.6} {:>14.6}",
            j + 1,
            p.omega.to_hz().value(),
            exact[j].to_hz().value()
        );
    }
    // A peak of the damped receptance lies within about ζ² of ωₙ, and the sweep's grid
    // resolves it to about 1e-4.
    let first = fine_peaks[0].omega.value() / exact[0].value() - 1.0;
    assert!(
        first.abs() < 1e-3,
        "the fine mesh's first resonance: {first:e}"
    );
    Ok(())
}
