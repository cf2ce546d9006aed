//! Every method on one problem: m = 1 kg, c = 0.4 N·s/m, k = 25 N/m, F = 2 cos(4.5 t) N,
//! x0 = 0.1 m, v0 = 0, t ∈ [0, 200] s; against the closed form. Prints, per method:
//! declared and observed order (fixed-step methods: from h and h/2 over 10 s, h = 0.01,
//! or 2e-4 for the first-order methods), the error at t = 200 s (fixed step h = 1e-3;
//! adaptive at rtol = atol = 1e-8), steps, evaluations and wall time per step (a rough
//! single run; the criterion benches give the real numbers); then the adaptive pairs
//! against `ode_solvers` at two tolerances.
//!
//! Run with `cargo run --release --example methods`.

use std::time::Instant;
use vibration::integrate::{Adaptive, EmbeddedPair, Method, Output, Simulation};
use vibration::prelude::*;

/// The error at `t1` of `m`, its steps, evaluations and nanoseconds per step.
fn end_error(
    m: &Method,
    s: &MassSpringDamper,
    f: &Harmonic,
    t1: f64,
) -> Result<(f64, usize, usize, f64), VibrationError> {
    let exact = s.harmonic_response(*f, 0.1, 0.0)?.at(t1)?.x;
    let start = Instant::now();
    let end = Simulation::new(s, f)
        .initial(0.1, 0.0)
        .span(0.0, t1)?
        .run(m, Output::end())?;
    let stats = end.stats();
    let ns = start.elapsed().as_nanos() as f64 / stats.steps as f64;
    let x = end.displacements()[0];
    Ok(((x - exact).abs(), stats.steps, stats.evaluations, ns))
}

fn main() -> Result<(), VibrationError> {
    let s = MassSpringDamper::new(1.0, 0.4, 25.0)?;
    let f = Harmonic::cosine(2.0, 4.5)?;
    println!(
        "{:<28} {:>8} {:>9} {:>12} {:>8} {:>8} {:>8}",
        "method", "declared", "observed", "error@200s", "steps", "evals", "ns/step"
    );
    let (rtol, atol) = (1e-8, 1e-8);
    let mut names: Vec<String> = Method::<f64>::names().map(String::from).collect();
    names.push("exact, harmonic hold".into());
    for name in &names {
        let at = |h: f64| -> Result<Method, VibrationError> {
            match name.as_str() {
                "exact, harmonic hold" => {
                    Ok(vibration::integrate::StateTransition::harmonic_hold(4.5)?
                        .with_step(h)
                        .into())
                }
                n => Method::by_name(n, h, rtol, atol),
            }
        };
        let m = at(1e-3)?;
        // First-order methods need small steps to be in their asymptotic range.
        let h = if m.order() == 1 { 2e-4 } else { 1e-2 };
        let observed = match (
            end_error(&at(h)?, &s, &f, 10.0),
            end_error(&at(h / 2.0)?, &s, &f, 10.0),
        ) {
            _ if m.is_adaptive() => "-".to_string(),
            (Ok(a), Ok(b)) if b.0 > 1e-14 => format!("{:.2}", (a.0 / b.0).log2()),
            (Ok(_), Ok(_)) => "exact".to_string(),
            _ => "-".to_string(),
        };
        match end_error(&m, &s, &f, 200.0) {
            Ok((e, steps, evals, ns)) => println!(
                "{:<28} {:>8} {:>9} {:>12.2e} {:>8} {:>8} {:>8.1}",
                name,
                m.order(),
                observed,
                e,
                steps,
                evals,
                ns
            ),
            Err(err) => println!("{:<28} {:>8} {:>9} {err}", name, m.order(), observed),
        }
    }
    adaptive(&s, &f)?;
    Ok(())
}

struct Oscillator;

impl ode_solvers::System<f64, ode_solvers::Vector2<f64>> for Oscillator {
    fn system(&self, t: f64, y: &ode_solvers::Vector2<f64>, dy: &mut ode_solvers::Vector2<f64>) {
        dy[0] = y[1];
        dy[1] = 2.0 * (4.5 * t).cos() - 0.4 * y[1] - 25.0 * y[0];
    }
}

/// One of the crate's adaptive methods on this example's problem: a row of the table.
fn ours<P: EmbeddedPair<f64>>(
    s: &MassSpringDamper,
    f: &Harmonic,
    name: &str,
    method: &Adaptive<f64, P>,
    (tol, exact): (f64, f64),
) -> Result<(), VibrationError> {
    let start = Instant::now();
    let run = Simulation::new(s, f)
        .initial(0.1, 0.0)
        .span(0.0, 200.0)?
        .run(method, Output::at(&[200.0]))?;
    let st = run.stats();
    let ns = start.elapsed().as_nanos() as f64 / st.steps as f64;
    println!(
        "{:<28} {:>8.0e} {:>9} {:>9} {:>12.2e} {:>10.1}",
        name,
        tol,
        st.steps,
        st.evaluations,
        (run.displacements()[0] - exact).abs(),
        ns
    );
    Ok(())
}

/// Dormand–Prince here and in `ode_solvers` (a dev-dependency, for comparison) at the
/// same tolerances: accepted steps, evaluations, error at 200 s; and ode_solvers' DOP853.
fn adaptive(s: &MassSpringDamper, f: &Harmonic) -> Result<(), VibrationError> {
    use vibration::integrate::{DormandPrince54, DormandPrince853};
    let exact = s.harmonic_response(*f, 0.1, 0.0)?.at(200.0)?.x;
    println!();
    println!(
        "{:<28} {:>8} {:>9} {:>9} {:>12} {:>10}",
        "adaptive", "tol", "accepted", "evals", "error@200s", "ns/step"
    );
    for tol in [1e-8, 1e-10] {
        ours(
            s,
            f,
            "vibration DormandPrince54",
            &DormandPrince54::new(tol, tol)?,
            (tol, exact),
        )?;
        ours(
            s,
            f,
            "vibration DormandPrince853",
            &DormandPrince853::new(tol, tol)?,
            (tol, exact),
        )?;
        let y0 = ode_solvers::Vector2::new(0.1, 0.0);
        let start = Instant::now();
        // Its defaults, with the output at every accepted step (its dense output with
        // dx = 0 never ends, and with dx = 200 it returns a wrong end value).
        let mut d5 = ode_solvers::Dopri5::from_param(
            Oscillator,
            0.0,
            200.0,
            0.0,
            y0,
            tol,
            tol,
            0.9,
            0.04,
            0.2,
            10.0,
            200.0,
            0.0,
            1_000_000,
            1000,
            ode_solvers::OutputType::Sparse,
        );
        let r5 = d5.integrate();
        let ns = start.elapsed().as_nanos() as f64;
        match r5 {
            Ok(st) => {
                let e = (d5.y_out().last().map_or(f64::NAN, |y| y[0]) - exact).abs();
                println!(
                    "{:<28} {:>8.0e} {:>9} {:>9} {:>12.2e} {:>10.1}",
                    "ode_solvers Dopri5",
                    tol,
                    st.accepted_steps,
                    st.num_eval,
                    e,
                    ns / st.accepted_steps as f64
                );
            }
            Err(e) => println!("ode_solvers Dopri5: {e:?}"),
        }
        let start = Instant::now();
        let mut d8 = ode_solvers::Dop853::from_param(
            Oscillator,
            0.0,
            200.0,
            0.0,
            y0,
            tol,
            tol,
            0.9,
            0.0,
            0.333,
            6.0,
            200.0,
            0.0,
            1_000_000,
            1000,
            ode_solvers::OutputType::Sparse,
        );
        let r8 = d8.integrate();
        let ns = start.elapsed().as_nanos() as f64;
        match r8 {
            Ok(st) => {
                let e = (d8.y_out().last().map_or(f64::NAN, |y| y[0]) - exact).abs();
                println!(
                    "{:<28} {:>8.0e} {:>9} {:>9} {:>12.2e} {:>10.1}",
                    "ode_solvers Dop853",
                    tol,
                    st.accepted_steps,
                    st.num_eval,
                    e,
                    ns / st.accepted_steps as f64
                );
            }
            Err(e) => println!("ode_solvers Dop853: {e:?}"),
        }
    }
    Ok(())
}
