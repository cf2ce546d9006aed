//! A 10-storey building in an earthquake, with and without a tuned mass damper on the
//! roof.
//!
//! 1. The building: frequencies, participation and effective masses (the 90 % rule).
//! 2. A harmonic ground motion at the first natural frequency: the steady roof drift
//!    from the frequency module, with and without the damper.
//! 3. A sampled accelerogram-like record — **synthetic**: seeded white noise through a
//!    Kanai–Tajimi-like soil filter, shaped by an envelope, scaled to a peak ground
//!    acceleration of 3 m/s². Peak roof displacement and base shear by (a) the exact
//!    modal time history (each mode stepped exactly with the piecewise-linear record,
//!    the Nigam–Jennings recurrence) and (b) the response spectrum with CQC; the building
//!    with the damper (non-classically damped) by the integrators' exact
//!    state-transition stepping (first-order hold).
//! 4. An SVG plot of the roof FRF with and without the damper, `assets/earthquake_roof_frf.svg`.
//!
//! Run with `cargo run --example earthquake`.

use plotters::prelude::*;
use vibration::forcing::Influence;
use vibration::frequency::{FrequencyGrid, Frf, Polar};
use vibration::integrate::{Output, Simulation, StateTransition};
use vibration::modal::Modes;
use vibration::nalgebra::DVector;
use vibration::prelude::*;
use vibration::structures::{
    BuildingDamping, GroundMotion, PeakSearch, ResponseSpectrum, ShearBuilding, TunedMassDamper,
    cqc, response_history,
};

mod common;
use common::synthetic_record;

type Run = std::result::Result<(), Box<dyn std::error::Error>>;

const STOREYS: usize = 10;

fn main() -> Run {
    // 300 t floors, 400 MN/m storeys, 5 % damping in every mode.
    let building = ShearBuilding::uniform(STOREYS, 3e5, 4e8, BuildingDamping::Ratio(0.05))?;
    let modes = Modes::new(&building)?;
    let w = modes.frequencies();
    let iota = vec![1.0; STOREYS];
    let gamma = modes.participation(&iota)?;
    let eff = modes.effective_mass(&iota)?;
    let cum = modes.cumulative_effective_mass_fraction(&iota)?;
    println!(
        "10-storey shear building, total mass {:.0} t",
        building.total_mass() / 1e3
    );
    println!(
        "{:>5} {:>9} {:>8} {:>10} {:>12} {:>10}",
        "mode", "f (Hz)", "T (s)", "Γ (√kg)", "M_eff (t)", "Σ M_eff"
    );
    for j in 0..4 {
        println!(
            "{:>5} {:>9.3} {:>8.3} {:>10.1} {:>12.1} {:>9.1} %",
            j + 1,
            w[j].to_hz().value(),
            w[j].period(),
            gamma[j],
            eff[j] / 1e3,
            100.0 * cum[j]
        );
    }
    println!(
        "modes for 90 % of the mass: {}",
        modes.modes_for_mass_fraction(&iota, 0.9)?
    );

    // The damper: 5 % of the first mode's modal mass with the roof component scaled to 1.
    let roof = STOREYS - 1;
    let phi1 = modes.shape(0)?;
    let modal_mass = 1.0 / (phi1[roof] * phi1[roof]); // φ̂ = φ/φ_roof: m̂ = 1/φ_roof²
    let tmd = TunedMassDamper::den_hartog(0.05, modal_mass, w[0])?;
    let with = building.with_tuned_mass_damper(roof, tmd)?;
    println!(
        "\ntuned mass damper on the roof: {:.1} t, f = {:.3} Hz, ζ = {:.3}",
        tmd.mass() / 1e3,
        tmd.natural_frequency().to_hz().value(),
        tmd.damping_ratio()
    );

    // 2. Harmonic ground motion a_g = A cos(ω₁ t): load −M ι A, roof drift amplitude.
    let a = 1.0; // m/s²
    let bare = Frf::new(&building)?;
    let damped = Frf::new(&with)?;
    let load = |sys: &ShearBuilding<f64>| -> Vec<Complex> {
        sys.earthquake_load(a)
            .iter()
            .map(|&f| Complex::new(f, 0.0))
            .collect()
    };
    let x_bare = bare.response(&load(&building), w[0])?[roof].magnitude();
    let x_tmd = damped.response(&load(&with), w[0])?[roof].magnitude();
    println!(
        "\nharmonic ground motion 1 m/s² at f₁: steady roof drift {:.1} mm without, {:.1} mm with the damper ({:.0} % less)",
        x_bare * 1e3,
        x_tmd * 1e3,
        100.0 * (1.0 - x_tmd / x_bare)
    );

    // 3. The synthetic record.
    let record = synthetic_record(2001, 0.01, 3.0, 7);
    println!(
        "\nsynthetic record: {} samples at {} s, PGA {:.2} m/s², PGD {:.3} m",
        record.len(),
        record.dt(),
        record.peak_acceleration(),
        record.peak_displacement()
    );
    // (a) Exact modal time history: qᵣ = Γᵣ uᵣ with uᵣ'' + 2ζωuᵣ' + ω²uᵣ = −a_g.
    let zeta = modes.damping_ratios(&building.damping_matrix())?;
    let phi = modes.shapes();
    let k1 = 4e8;
    let mut roof_t = vec![0.0; record.len()];
    let mut first_t = vec![0.0; record.len()];
    for r in 0..STOREYS {
        let h = response_history(&record, w[r].period(), zeta[r], PeakSearch::Samples)?;
        for (i, &u) in h.displacement.iter().enumerate() {
            roof_t[i] += phi[(roof, r)] * gamma[r] * u;
            first_t[i] += phi[(0, r)] * gamma[r] * u;
        }
    }
    let peak = |v: &[f64]| v.iter().fold(0.0_f64, |m, &x| m.max(x.abs()));
    let (roof_th, shear_th) = (peak(&roof_t), k1 * peak(&first_t));
    // (b) Response spectrum + CQC: roof φ Γ S_d, base shear M_eff S_a per mode.
    let periods: Vec<f64> = w.iter().map(|w| w.period()).collect();
    let spectrum = ResponseSpectrum::new(&record, &periods, &[0.05])?;
    let (mut roof_modes, mut shear_modes) = (Vec::new(), Vec::new());
    for r in 0..STOREYS {
        let o = spectrum.get(r, 0).expect("computed");
        roof_modes.push(phi[(roof, r)] * gamma[r] * o.sd);
        shear_modes.push(eff[r] * o.psa);
    }
    let roof_rs = cqc(&roof_modes, w, &zeta)?;
    let shear_rs = cqc(&shear_modes, w, &zeta)?;
    println!("{:>34} {:>14} {:>16}", "", "roof drift", "base shear");
    println!(
        "{:>34} {:>11.1} mm {:>13.0} kN",
        "time history (exact, 10 modes)",
        roof_th * 1e3,
        shear_th / 1e3
    );
    println!(
        "{:>34} {:>11.1} mm {:>13.0} kN",
        "response spectrum + CQC",
        roof_rs * 1e3,
        shear_rs / 1e3
    );

    // With the damper: not classically damped, so exact state-space stepping of the
    // piecewise-linear record instead of modes. Checked on the bare building first.
    let (roof_ss, _) = state_space_history(&building, &record)?;
    let agree = roof_ss
        .iter()
        .zip(&roof_t)
        .fold(0.0_f64, |m, (a, b)| m.max((a - b).abs()))
        / roof_th;
    let (roof_d, first_d) = state_space_history(&with, &record)?;
    println!(
        "{:>34} {:>11.1} mm {:>13.0} kN   (bare building by the same stepping: {:.1e} from the modal history)",
        "time history with the damper",
        peak(&roof_d) * 1e3,
        k1 * peak(&first_d) / 1e3,
        agree
    );

    assert!(
        agree < 1e-9,
        "state-space and modal histories disagree: {agree:e}"
    );
    assert!(x_tmd < 0.5 * x_bare);

    // 4. The roof FRF, with and without the damper.
    roof_frf_plot(&bare, &damped, &building, &with, w[0].to_hz().value())?;
    Ok(())
}

/// Roof and first-floor displacement histories of `M u'' + C u' + K u = −M ι a_g` by the
/// integrators' exact state-transition stepping with a first-order hold: exact for the
/// record, which is linear between its samples, at the samples' own step.
fn state_space_history(
    sys: &ShearBuilding<f64>,
    record: &GroundMotion<f64>,
) -> std::result::Result<(Vec<f64>, Vec<f64>), Box<dyn std::error::Error>> {
    let ag = Sampled::uniform(0.0, record.dt(), record.samples().to_vec())?;
    let load = Influence::ground_acceleration(sys, sys.influence().as_slice(), ag)?;
    let n = sys.dof();
    let run = Simulation::new(sys, &load)
        .initial(DVector::zeros(n), DVector::zeros(n))
        .span(0.0, record.duration())?
        .run(
            &StateTransition::first_order_hold().with_step(record.dt()),
            Output::steps(),
        )?;
    let roof = STOREYS - 1;
    let roof_t = run.displacements().iter().map(|x| x[roof]).collect();
    let first_t = run.displacements().iter().map(|x| x[0]).collect();
    Ok((roof_t, first_t))
}

fn roof_frf_plot(
    bare: &Frf<f64>,
    damped: &Frf<f64>,
    building: &ShearBuilding<f64>,
    with: &ShearBuilding<f64>,
    f1: f64,
) -> Run {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/assets");
    std::fs::create_dir_all(dir)?;
    let path = format!("{dir}/earthquake_roof_frf.svg");
    let grid = FrequencyGrid::logarithmic(Hertz(0.1 * f1), Hertz(8.0 * f1), 1200)?;
    let roof = STOREYS - 1;
    let curve = |frf: &Frf<f64>,
                 sys: &ShearBuilding<f64>|
     -> std::result::Result<Vec<(f64, f64)>, VibrationError> {
        let load: Vec<Complex> = sys
            .earthquake_load(1.0)
            .iter()
            .map(|&f| Complex::new(f, 0.0))
            .collect();
        grid.omega()
            .iter()
            .map(|&w| {
                Ok((
                    w / std::f64::consts::TAU,
                    frf.response(&load, w)?[roof].magnitude() * 1e3,
                ))
            })
            .collect()
    };
    let (a, b) = (curve(bare, building)?, curve(damped, with)?);
    let top = a.iter().chain(&b).fold(0.0_f64, |m, p| m.max(p.1));
    let root = SVGBackend::new(&path, (900, 420)).into_drawing_area();
    root.fill(&WHITE)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(
            "Roof drift per 1 m/s² of ground acceleration",
            ("sans-serif", 20),
        )
        .margin(10)
        .x_label_area_size(35)
        .y_label_area_size(60)
        .build_cartesian_2d(
            (0.1 * f1..8.0 * f1).log_scale(),
            (1e-4 * top..1.5 * top).log_scale(),
        )?;
    chart
        .configure_mesh()
        .x_desc("f (Hz)")
        .y_desc("mm")
        .x_labels(8)
        .x_label_formatter(&|x| format!("{x:.2}"))
        .y_label_formatter(&|y| format!("{y:.3}"))
        .draw()?;
    for (name, data, c) in [
        ("without damper", &a, RGBColor(31, 119, 180)),
        ("with tuned mass damper", &b, RGBColor(214, 39, 40)),
    ] {
        chart
            .draw_series(LineSeries::new(data.iter().copied(), c.stroke_width(2)))?
            .label(name)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2)));
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()?;
    root.present()?;
    println!("\nwrote {path}");
    Ok(())
}

/// The complex type of the re-export, spelled once.
type Complex = vibration::num_complex::Complex<f64>;
