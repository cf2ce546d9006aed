//! Every fixed-step method on one problem, the benchmark: m = 1 kg, c = 0.4 N·s/m,
//! k = 25 N/m, F = 2 cos(4.5 t) N, x0 = 0.1 m, v0 = 0, t ∈ [0, 200] s; against the
//! closed form. Prints, per method: declared and observed order (from h = h and h/2 over
//! 10 s, h = 0.01, or 2e-4 for the first-order methods), the error at t = 200 s with h = 1e-3, steps, evaluations and wall
//! time per step (a rough single run; the criterion benches give the real numbers).
//!
//! Run with `cargo run --release --example methods`.

use std::time::Instant;
use vibration::integrate::{Control, Forced, Integrator, Method, Simulation, StateTransition};
use vibration::prelude::*;

type D<'a> = Forced<'a, f64, MassSpringDamper, Harmonic>;

fn end_error<I: for<'a> Integrator<f64, D<'a>>>(
    m: &I,
    s: &MassSpringDamper,
    f: &Harmonic,
    t1: f64,
    h: f64,
) -> Result<(f64, usize, usize, f64), VibrationError> {
    let exact = s.harmonic_response(*f, 0.1, 0.0)?.at(t1)?.x;
    let start = Instant::now();
    let (end, stats) = Simulation::new(s, f)
        .initial(0.1, 0.0)
        .span(0.0, t1)?
        .run_with(m, h, |_| Control::Continue)?;
    let ns = start.elapsed().as_nanos() as f64 / stats.steps as f64;
    Ok(((end.x - exact).abs(), stats.steps, stats.evaluations, ns))
}

fn main() -> Result<(), VibrationError> {
    let s = MassSpringDamper::new(1.0, 0.4, 25.0)?;
    let f = Harmonic::cosine(2.0, 4.5)?;
    println!(
        "{:<28} {:>8} {:>9} {:>12} {:>8} {:>8} {:>8}",
        "method", "declared", "observed", "error@200s", "steps", "evals", "ns/step"
    );
    let mut methods: Vec<Method> = Method::all().to_vec();
    methods.push(Method::StateTransition(StateTransition::harmonic_hold(
        4.5,
    )?));
    for m in methods {
        let info = <Method as Integrator<f64, D>>::info(&m);
        // First-order methods need small steps to be in their asymptotic range.
        let h = if info.order == 1 { 2e-4 } else { 1e-2 };
        let observed = match (
            end_error(&m, &s, &f, 10.0, h),
            end_error(&m, &s, &f, 10.0, h / 2.0),
        ) {
            (Ok(a), Ok(b)) if b.0 > 1e-14 => format!("{:.2}", (a.0 / b.0).log2()),
            (Ok(_), Ok(_)) => "exact".to_string(),
            _ => "-".to_string(),
        };
        match end_error(&m, &s, &f, 200.0, 1e-3) {
            Ok((e, steps, evals, ns)) => println!(
                "{:<28} {:>8} {:>9} {:>12.2e} {:>8} {:>8} {:>8.1}",
                info.name, info.order, observed, e, steps, evals, ns
            ),
            Err(err) => println!("{:<28} {:>8} {:>9} {err}", info.name, info.order, observed),
        }
    }
    Ok(())
}
