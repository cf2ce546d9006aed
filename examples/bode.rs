//! Bode plots as SVG: the mass-spring-damper family (ζ = 0.05 … 1) and the quarter car's
//! body and wheel transmissibility, written to `assets/` (shown in the README).
//!
//! Run with `cargo run --example bode`. Plotting uses `plotters` with only its SVG backend
//! (pure Rust, no system fonts).

use plotters::prelude::*;
use vibration::frequency::FrequencyResponse;
use vibration::frequency::{Bode, FrequencyGrid};
use vibration::prelude::*;

type Plot = std::result::Result<(), Box<dyn std::error::Error>>;

fn main() -> Plot {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/assets");
    std::fs::create_dir_all(dir)?;
    sdof_family(&format!("{dir}/bode_sdof.svg"))?;
    quarter_car(&format!("{dir}/bode_quarter_car.svg"))?;
    println!("wrote {dir}/bode_sdof.svg and {dir}/bode_quarter_car.svg");
    Ok(())
}

const COLOURS: [RGBColor; 5] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
];

/// |H|·k in dB and the phase of H, against ω/ω₀, for ζ ∈ {0.05, 0.1, 0.2, 0.5, 1}.
fn sdof_family(path: &str) -> Plot {
    let grid = FrequencyGrid::logarithmic(0.1, 10.0, 600)?;
    let zetas = [0.05, 0.1, 0.2, 0.5, 1.0];
    let mut curves = Vec::new();
    for &z in &zetas {
        // m = 1 kg, ω₀ = 1 rad/s, k = 1 N/m: ω is the frequency ratio and |H| = k|H|.
        let s = MassSpringDamper::from_natural_frequency(1.0, 1.0, z)?;
        curves.push((z, FrequencyResponse::new(&s)?.bode(&grid)?));
    }
    let root = SVGBackend::new(path, (900, 700)).into_drawing_area();
    root.fill(&WHITE)?;
    let (top, bottom) = root.split_vertically(380);
    let mut mag = ChartBuilder::on(&top)
        .caption(
            "Mass-spring-damper: dynamic amplification k|H|",
            ("sans-serif", 20),
        )
        .margin(10)
        .x_label_area_size(30)
        .y_label_area_size(55)
        .build_cartesian_2d((0.1f64..10.0).log_scale(), -45.0f64..25.0)?;
    mag.configure_mesh().x_desc("ω/ω₀").y_desc("dB").draw()?;
    for (i, (z, b)) in curves.iter().enumerate() {
        let c = COLOURS[i];
        mag.draw_series(LineSeries::new(
            b.omega.iter().zip(&b.magnitude_db).map(|(&w, &m)| (w, m)),
            c.stroke_width(2),
        ))?
        .label(format!("ζ = {z}"))
        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2)));
    }
    mag.configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()?;
    let mut ph = ChartBuilder::on(&bottom)
        .caption("Phase of H", ("sans-serif", 20))
        .margin(10)
        .x_label_area_size(35)
        .y_label_area_size(55)
        .build_cartesian_2d((0.1f64..10.0).log_scale(), -180.0f64..0.0)?;
    ph.configure_mesh()
        .x_desc("ω/ω₀")
        .y_desc("degrees")
        .draw()?;
    for (i, (_, b)) in curves.iter().enumerate() {
        ph.draw_series(LineSeries::new(
            b.omega.iter().zip(&b.phase_deg).map(|(&w, &p)| (w, p)),
            COLOURS[i].stroke_width(2),
        ))?;
    }
    root.present()?;
    Ok(())
}

/// Body and wheel displacement per road displacement of the quarter car, against Hz.
fn quarter_car(path: &str) -> Plot {
    let car = QuarterCar::new(QuarterCarParameters {
        sprung_mass: 300.0,
        unsprung_mass: 40.0,
        suspension_stiffness: 20_000.0,
        suspension_damping: 1_500.0,
        tyre_stiffness: 200_000.0,
        tyre_damping: 0.0,
    })?;
    let grid = FrequencyGrid::logarithmic(Hertz(0.1), Hertz(50.0), 800)?;
    let body = Bode::from_fn(&grid, |w| Ok(car.road_response(w)?.body))?;
    let wheel = Bode::from_fn(&grid, |w| Ok(car.road_response(w)?.wheel))?;
    let hz: Vec<f64> = body.hz().collect();
    let root = SVGBackend::new(path, (900, 420)).into_drawing_area();
    root.fill(&WHITE)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(
            "Quarter car: transmissibility from the road",
            ("sans-serif", 20),
        )
        .margin(10)
        .x_label_area_size(35)
        .y_label_area_size(55)
        .build_cartesian_2d((0.1f64..50.0).log_scale(), -60.0f64..15.0)?;
    chart
        .configure_mesh()
        .x_desc("f (Hz)")
        .y_desc("dB")
        .draw()?;
    for (name, b, c) in [
        ("body zs/zr", &body, COLOURS[0]),
        ("wheel zu/zr", &wheel, COLOURS[3]),
    ] {
        chart
            .draw_series(LineSeries::new(
                hz.iter().zip(&b.magnitude_db).map(|(&f, &m)| (f, m)),
                c.stroke_width(2),
            ))?
            .label(name)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2)));
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()?;
    root.present()?;
    Ok(())
}
