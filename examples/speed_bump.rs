//! A quarter car over a speed bump: ms = 300 kg, mu = 40 kg, ks = 20 kN/m,
//! cs = 1.5 kN·s/m, kt = 200 kN/m, over a half-sine bump 0.1 m high and 0.5 m long at
//! 10, 20 and 40 km/h. Prints the peak body acceleration, the peak suspension travel
//! and the moment the tyre would leave the road (its dynamic extension exceeding the
//! static compression under the car's weight: an event located on the dense output),
//! and writes an SVG plot of the body acceleration.
//!
//! Run with `cargo run --release --example speed_bump [plot.svg]`; the plot in the
//! README is `assets/speed_bump.svg`.

use vibration::forcing::{Bump, RoadInput, RoadProfile};
use vibration::integrate::{Direction, DormandPrince54, Event, Output, Simulation};
use vibration::prelude::{QuarterCar, QuarterCarParameters, VibrationError};

const G: f64 = 9.81;

fn main() -> Result<(), VibrationError> {
    let p = QuarterCarParameters {
        sprung_mass: 300.0,
        unsprung_mass: 40.0,
        suspension_stiffness: 20e3,
        suspension_damping: 1.5e3,
        tyre_stiffness: 200e3,
        tyre_damping: 0.0,
    };
    let car = QuarterCar::new(p)?;
    // Coordinates are measured from static equilibrium, where the tyre is compressed
    // by the weight of the car: it leaves the road when zu − zr exceeds that.
    let static_compression = (p.sprung_mass + p.unsprung_mass) * G / p.tyre_stiffness;
    let dp = DormandPrince54::new(1e-10, 1e-12)?;
    let (t_start, t1) = (0.2, 2.0);
    let times: Vec<f64> = (0..=2000).map(|i| t1 * i as f64 / 2000.0).collect();
    println!("speed    peak body acc.   peak travel   tyre leaves the road");
    let mut curves = Vec::new();
    for kmh in [10.0, 20.0, 40.0] {
        let bump = Bump::half_sine(0.1, 0.5, kmh / 3.6)?.starting_at(t_start)?;
        let road = RoadInput::new(&car, bump);
        let mut sim = Simulation::new(&car, &road).span(0.0, t1)?;
        let run = sim.run(&dp, Output::at(&times))?;
        let acc: Vec<f64> = run.accelerations().iter().map(|a| a[0]).collect();
        let peak_acc = acc.iter().fold(0.0_f64, |m, a| m.max(a.abs()));
        let peak_travel = run
            .displacements()
            .iter()
            .fold(0.0_f64, |m, z| m.max((z[0] - z[1]).abs()));
        let lift = [Event::new(
            move |t, x: &[f64], _v: &[f64]| x[1] - bump.height(t) - static_compression,
            Direction::Rising,
        )];
        let lifted = sim.run(&dp, Output::steps().with_events(&lift))?;
        let hits = lifted.events();
        let lift_off = match hits.first() {
            Some(h) => format!(
                "at t = {:.4} s ({:.1} ms after the bump starts)",
                h.state.t,
                1e3 * (h.state.t - t_start)
            ),
            None => "never".to_string(),
        };
        println!(
            "{kmh:>3} km/h   {:>8.2} m/s² ({:.2} g)   {:>6.1} mm   {lift_off}",
            peak_acc,
            peak_acc / G,
            1e3 * peak_travel
        );
        curves.push((kmh, acc));
    }
    if let Some(path) = std::env::args().nth(1) {
        std::fs::write(&path, svg(&times, &curves)).map_err(|_| VibrationError::Overflow {
            quantity: "SVG file",
        })?;
        println!("plot written to {path}");
    }
    Ok(())
}

/// A line plot of the body acceleration, as plain SVG.
fn svg(times: &[f64], curves: &[(f64, Vec<f64>)]) -> String {
    let (w, h, left, right, top, bottom) = (720.0, 400.0, 70.0, 20.0, 30.0, 50.0);
    let (t_max, a_max) = (
        times[times.len() - 1],
        curves
            .iter()
            .flat_map(|c| c.1.iter())
            .fold(0.0_f64, |m, a| m.max(a.abs())),
    );
    let a_max = (a_max / 5.0).ceil() * 5.0;
    let x = |t: f64| left + (w - left - right) * t / t_max;
    let y = |a: f64| top + (h - top - bottom) * (0.5 - 0.5 * a / a_max);
    let mut s = format!(
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" font-family="sans-serif" font-size="12">
<rect width="100%" height="100%" fill="white"/>
<text x="{}" y="18" text-anchor="middle" font-size="14">Quarter car over a 0.1 m × 0.5 m half-sine bump: body acceleration</text>
"#,
        w / 2.0
    );
    for k in -2..=2 {
        let a = a_max * k as f64 / 2.0;
        s += &format!(
            r##"<line x1="{left}" x2="{}" y1="{y:.1}" y2="{y:.1}" stroke="#ddd"/><text x="{}" y="{:.1}" text-anchor="end">{a:.0}</text>
"##,
            w - right,
            left - 6.0,
            y(a) + 4.0,
            y = y(a)
        );
    }
    for k in 0..=10 {
        let t = t_max * k as f64 / 10.0;
        s += &format!(
            r##"<line x1="{xx:.1}" x2="{xx:.1}" y1="{top}" y2="{}" stroke="#eee"/><text x="{xx:.1}" y="{}" text-anchor="middle">{t:.1}</text>
"##,
            h - bottom,
            h - bottom + 16.0,
            xx = x(t)
        );
    }
    s += &format!(
        r#"<text x="{}" y="{}" text-anchor="middle">time (s)</text>
<text x="16" y="{}" transform="rotate(-90 16 {})" text-anchor="middle">body acceleration (m/s²)</text>
"#,
        (w + left) / 2.0,
        h - 12.0,
        h / 2.0,
        h / 2.0
    );
    let colours = ["#1f77b4", "#ff7f0e", "#d62728"];
    for (i, (kmh, a)) in curves.iter().enumerate() {
        let pts: Vec<String> = times
            .iter()
            .zip(a)
            .map(|(&t, &a)| format!("{:.1},{:.1}", x(t), y(a)))
            .collect();
        let (c, lx, ly) = (
            colours[i % 3],
            w - right - 110.0,
            top + 16.0 + 18.0 * i as f64,
        );
        s += &format!(
            "<polyline fill=\"none\" stroke=\"{c}\" stroke-width=\"1.5\" points=\"{}\"/>\n\
             <line x1=\"{lx}\" x2=\"{}\" y1=\"{ly}\" y2=\"{ly}\" stroke=\"{c}\" stroke-width=\"2\"/>\
             <text x=\"{}\" y=\"{}\">{kmh} km/h</text>\n",
            pts.join(" "),
            lx + 20.0,
            lx + 26.0,
            ly + 4.0
        );
    }
    s + "</svg>\n"
}
