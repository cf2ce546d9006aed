//! A 20-storey, 6-bay steel moment frame in an earthquake, modelled by plane finite
//! elements: more than 3000 degrees of freedom.
//!
//! 1. The model (`FrameModel`): steel columns and beams (the beams carry the floor
//!    slab's mass), every member in 5 frame elements with consistent mass, fixed bases.
//!    Its size and how its matrices are stored.
//! 2. The modes: the lowest frequencies and their effective masses along x (the 90 %
//!    rule); Rayleigh damping of 5 % at modes 1 and 3.
//! 3. A time history under a synthetic accelerogram (seeded, shaped and baseline
//!    corrected; the same generator as the `earthquake` example), by Newmark's average
//!    acceleration at the record's 0.01 s: the peak drift of every storey (at the
//!    left column line) and the peak base shear `ιᵀ K u`.
//! 4. The response-spectrum estimate of the same peaks: each mode's spectral
//!    displacement and pseudo-acceleration at its damping, combined by CQC.
//! 5. An SVG plot of both drift profiles, `assets/frame_earthquake_drifts.svg`.
//!
//! Each stage prints its wall time. Run with `cargo run --release --example
//! frame_earthquake` (an unoptimised build takes minutes for the modes).

use plotters::prelude::*;
use std::time::Instant;
use vibration::forcing::{Influence, Sampled};
use vibration::integrate::{Control, Newmark, Output, Simulation};
use vibration::modal::Modes;
use vibration::prelude::*;
use vibration::structures::{
    Direction, Dof, FrameModel, FrameSystem, MassMatrix, Node, ResponseSpectrum, Section, cqc,
};

mod common;
use common::synthetic_record;

type Run = std::result::Result<(), Box<dyn std::error::Error>>;

const STOREYS: usize = 20;
const BAYS: usize = 6;
const STOREY_HEIGHT: f64 = 3.2; // m
const BAY_WIDTH: f64 = 6.0; // m
const PARTS: usize = 5;

/// The frame (with Rayleigh damping `α, β` if given) and its grid of member-end nodes,
/// `grid[storey][column line]`.
fn frame(rayleigh: Option<(f64, f64)>) -> vibration::Result<(FrameSystem<f64>, Vec<Vec<Node>>)> {
    // Columns: E = 200 GPa, A = 12 000 mm², I = 2e-4 m⁴, 94.2 kg/m. Beams: A = 8000 mm²,
    // I = 3e-4 m⁴, steel plus 1000 kg/m of slab.
    let column = Section {
        youngs_modulus: 2e11,
        area: 1.2e-2,
        inertia: 2e-4,
        mass_per_length: 94.2,
    };
    let beam = Section {
        youngs_modulus: 2e11,
        area: 8e-3,
        inertia: 3e-4,
        mass_per_length: 1062.8,
    };
    let mut m = FrameModel::new();
    let mut grid = Vec::new();
    for s in 0..=STOREYS {
        let row = (0..=BAYS)
            .map(|b| m.node(BAY_WIDTH * b as f64, STOREY_HEIGHT * s as f64))
            .collect::<vibration::Result<Vec<_>>>()?;
        grid.push(row);
    }
    for &base in &grid[0] {
        m.fix(base, &Dof::ALL)?;
    }
    for s in 1..=STOREYS {
        for b in 0..=BAYS {
            m.frame_subdivided(
                grid[s - 1][b],
                grid[s][b],
                column,
                MassMatrix::Consistent,
                PARTS,
            )?;
            if b > 0 {
                m.frame_subdivided(
                    grid[s][b - 1],
                    grid[s][b],
                    beam,
                    MassMatrix::Consistent,
                    PARTS,
                )?;
            }
        }
    }
    if let Some((alpha, beta)) = rayleigh {
        m.rayleigh_damping(alpha, beta)?;
    }
    Ok((m.assemble()?, grid))
}

fn main() -> Run {
    // 1. The model.
    let clock = Instant::now();
    let (undamped, grid) = frame(None)?;
    let n = undamped.system().dof();
    println!(
        "{STOREYS}-storey, {BAYS}-bay frame: {} nodes, {n} DOF; K stored as {:?} ({} entries, {:.2} MB), assembled in {:.3} s",
        undamped.nodes(),
        undamped.system().stiffness().storage(),
        undamped.system().stiffness().stored_entries(),
        undamped.system().stiffness().stored_entries() as f64 * 8e-6,
        clock.elapsed().as_secs_f64()
    );

    // 2. The modes (all of them, by the dense symmetric eigen path).
    let clock = Instant::now();
    let modes = Modes::new(undamped.system())?;
    let w = modes.frequencies();
    let iota = undamped.influence(Direction::X);
    let eff = modes.effective_mass(&iota)?;
    let cum = modes.cumulative_effective_mass_fraction(&iota)?;
    let gamma = modes.participation(&iota)?;
    println!("modes in {:.1} s", clock.elapsed().as_secs_f64());
    println!(
        "{:>5} {:>9} {:>8} {:>12} {:>9}",
        "mode", "f (Hz)", "T (s)", "M_eff,x (t)", "Σ"
    );
    for j in 0..10 {
        println!(
            "{:>5} {:>9.4} {:>8.3} {:>12.1} {:>7.1} %",
            j + 1,
            w[j].to_hz().value(),
            w[j].period(),
            eff[j] / 1e3,
            100.0 * cum[j]
        );
    }
    let kept = modes.modes_for_mass_fraction(&iota, 0.9)?.max(10);
    println!(
        "modes for 90 % of the moving mass: {}",
        modes.modes_for_mass_fraction(&iota, 0.9)?
    );

    // 5 % at modes 1 and 3: ζ(ω) = α/(2ω) + βω/2.
    let (w1, w3) = (w[0].value(), w[2].value());
    let (alpha, beta) = (2.0 * 0.05 * w1 * w3 / (w1 + w3), 2.0 * 0.05 / (w1 + w3));
    let zeta: Vec<f64> = w
        .iter()
        .map(|w| alpha / (2.0 * w.value()) + beta * w.value() / 2.0)
        .collect();
    let (damped, _) = frame(Some((alpha, beta)))?;
    let sys = damped.system();

    // 3. The time history.
    let record = synthetic_record(2001, 0.01, 3.0, 7);
    println!(
        "\nsynthetic record: {} samples at {} s, PGA {:.2} m/s²",
        record.len(),
        record.dt(),
        record.peak_acceleration()
    );
    let ag = Sampled::uniform(0.0, record.dt(), record.samples().to_vec())?;
    let load = Influence::ground_acceleration(sys, &iota, ag)?;
    // The left column line's floor DOF, and K ι for the base shear ιᵀ K u.
    let floor: Vec<usize> = (0..=STOREYS)
        .map(|s| damped.dof(grid[s][0], Dof::Ux).unwrap_or(usize::MAX))
        .collect();
    let mut k_iota = vec![0.0; n];
    sys.stiffness().mul_vec(&iota, &mut k_iota);
    let mut peak_drift = [0.0_f64; STOREYS];
    let mut peak_shear = 0.0_f64;
    let mut observer = |s: &vibration::integrate::State<f64, vibration::nalgebra::DVector<f64>>| {
        let ux = |storey: usize| match storey {
            0 => 0.0,
            _ => s.x[floor[storey]],
        };
        for (storey, d) in peak_drift.iter_mut().enumerate() {
            *d = d.max(((ux(storey + 1) - ux(storey)) / STOREY_HEIGHT).abs());
        }
        let v: f64 = k_iota.iter().zip(s.x.iter()).map(|(a, b)| a * b).sum();
        peak_shear = peak_shear.max(v.abs());
        Control::Continue
    };
    let clock = Instant::now();
    let run = Simulation::new(sys, &load)
        .span(0.0, record.duration())?
        .run(
            &Newmark::average_acceleration().with_step(record.dt()),
            Output::observe(&mut observer),
        )?;
    println!(
        "Newmark, {} steps of {} s on {n} DOF: {:.2} s",
        run.stats().steps,
        record.dt(),
        clock.elapsed().as_secs_f64()
    );

    // 4. Response spectrum + CQC over the kept modes, each at its own damping ratio.
    let clock = Instant::now();
    let periods: Vec<f64> = w[..kept].iter().map(|w| w.period()).collect();
    let spectrum = ResponseSpectrum::new(&record, &periods, &zeta[..kept])?;
    let ordinate = |r: usize| spectrum.get(r, r).expect("computed");
    let phi = modes.shapes();
    let shape = |storey: usize, r: usize| match storey {
        0 => 0.0,
        _ => phi[(floor[storey], r)],
    };
    let mut rs_drift = [0.0_f64; STOREYS];
    for (storey, d) in rs_drift.iter_mut().enumerate() {
        let per_mode: Vec<f64> = (0..kept)
            .map(|r| {
                gamma[r] * ordinate(r).sd * (shape(storey + 1, r) - shape(storey, r))
                    / STOREY_HEIGHT
            })
            .collect();
        *d = cqc(&per_mode, &w[..kept], &zeta[..kept])?;
    }
    let shears: Vec<f64> = (0..kept).map(|r| eff[r] * ordinate(r).psa).collect();
    let rs_shear = cqc(&shears, &w[..kept], &zeta[..kept])?;
    println!(
        "spectrum and CQC over {kept} modes: {:.3} s",
        clock.elapsed().as_secs_f64()
    );

    println!(
        "\n{:>8} {:>18} {:>18}",
        "storey", "drift, history (%)", "drift, RS+CQC (%)"
    );
    for s in (0..STOREYS).rev().step_by(3) {
        println!(
            "{:>8} {:>18.3} {:>18.3}",
            s + 1,
            100.0 * peak_drift[s],
            100.0 * rs_drift[s]
        );
    }
    // The mass that moves with the ground along x: ιᵀ M ι, the sum of all effective masses.
    let moving: f64 = eff.iter().sum();
    println!(
        "peak base shear: history {:.0} kN, RS+CQC {:.0} kN ({:.1} % and {:.1} % of the moving weight {:.0} kN)",
        peak_shear / 1e3,
        rs_shear / 1e3,
        100.0 * peak_shear / (moving * 9.81),
        100.0 * rs_shear / (moving * 9.81),
        moving * 9.81 / 1e3
    );
    let worst = |d: &[f64]| d.iter().fold(0.0_f64, |m, x| m.max(*x));
    assert!(worst(&peak_drift) > 0.0 && worst(&rs_drift) > 0.0);
    assert!(
        (0.5..2.0).contains(&(rs_shear / peak_shear)),
        "RS+CQC and history disagree beyond an estimate"
    );

    // 5. The plot.
    drift_plot(&peak_drift, &rs_drift)?;
    Ok(())
}

fn drift_plot(history: &[f64], spectrum: &[f64]) -> Run {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/assets");
    std::fs::create_dir_all(dir)?;
    let path = format!("{dir}/frame_earthquake_drifts.svg");
    let top = history
        .iter()
        .chain(spectrum)
        .fold(0.0_f64, |m, x| m.max(*x))
        * 100.0;
    let root = SVGBackend::new(&path, (560, 620)).into_drawing_area();
    root.fill(&WHITE)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(
            "Peak inter-storey drift, 20-storey frame",
            ("sans-serif", 20),
        )
        .margin(10)
        .x_label_area_size(35)
        .y_label_area_size(45)
        .build_cartesian_2d(0.0..1.15 * top, 0.0..STOREYS as f64 + 0.5)?;
    chart
        .configure_mesh()
        .x_desc("drift ratio (%)")
        .y_desc("storey")
        .draw()?;
    for (name, data, c) in [
        ("time history (Newmark)", history, RGBColor(31, 119, 180)),
        ("response spectrum + CQC", spectrum, RGBColor(214, 39, 40)),
    ] {
        // A step profile: each storey's drift over its height.
        let points: Vec<(f64, f64)> = data
            .iter()
            .enumerate()
            .flat_map(|(s, d)| [(100.0 * d, s as f64), (100.0 * d, s as f64 + 1.0)])
            .collect();
        chart
            .draw_series(LineSeries::new(points, c.stroke_width(2)))?
            .label(name)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2)));
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .border_style(BLACK)
        .background_style(WHITE.mix(0.8))
        .draw()?;
    root.present()?;
    println!("plot: {path}");
    Ok(())
}
