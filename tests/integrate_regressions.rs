//! Regressions of the time integrators found in use.

use vibration::forcing::Sampled;
use vibration::integrate::{Simulation, StateTransition};
use vibration::prelude::*;
use vibration::structures::{GroundMotion, PeakSearch, response_history};

/// A sampled record stepped exactly with a first-order hold, to the end of the record:
/// the last step must evaluate the load at the last sample, not one ulp past it (where
/// the record is silent). Here `t₁₉₉₉ + h = 20.000000000000004 > 20`, which made the
/// last point wrong by 1.5e-3 relative before the driver ended the step exactly at t1.
/// The oracle is the exact Nigam–Jennings recurrence of the structures module.
#[test]
fn exact_stepping_reaches_the_last_sample_of_a_record() {
    let s = MassSpringDamper::new(1.0, 0.4, 25.0).unwrap();
    let samples: Vec<f64> = (0..2001).map(|i| (i as f64 * 0.037).sin() + 0.3).collect();
    let record = GroundMotion::new(0.01, samples.clone()).unwrap();
    let nj = response_history(
        &record,
        std::f64::consts::TAU / 5.0,
        0.04,
        PeakSearch::Samples,
    )
    .unwrap();
    // u'' + 2ζω u' + ω² u = −a_g: the force on a unit mass is −a_g.
    let load = Sampled::uniform(0.0, 0.01, samples.iter().map(|a| -a).collect()).unwrap();
    let run = Simulation::new(&s, &load)
        .initial(0.0, 0.0)
        .span(0.0, record.duration())
        .unwrap()
        .run(&StateTransition::first_order_hold(), 0.01)
        .unwrap();
    let x = run.displacements();
    assert_eq!(x.len(), nj.displacement.len());
    let scale = nj.displacement.iter().fold(0.0_f64, |m, u| m.max(u.abs()));
    for (i, (a, b)) in x.iter().zip(&nj.displacement).enumerate() {
        assert!((a - b).abs() <= 1e-12 * scale, "sample {i}: {a} vs {b}");
    }
}
