//! Neither adaptive method panics or returns a non-finite state on arbitrary systems,
//! loads, spans, tolerances and settings: every run is `Err(VibrationError)` or a
//! trajectory of finite states. DOPRI5 and DOP853 through the same generic driver, f32
//! and f64, with a small step budget.

use crate::common::wild;
use proptest::prelude::*;
use vibration::forcing::{Bump, Harmonic, RectangularPulse, RoadInput};
use vibration::integrate::Output;
use vibration::integrate::{
    Adaptive, Direction, DormandPrince54, DormandPrince853, EmbeddedPair, Event, Simulation,
    Trajectory,
};
use vibration::{MassSpringDamper, QuarterCar, QuarterCarParameters, Real};

fn finite<T: Real, C: vibration::system::Coordinates<T>>(
    r: vibration::Result<Trajectory<T, C>>,
) -> Result<(), TestCaseError> {
    if let Ok(r) = r {
        for i in 0..r.len() {
            let s = r.state(i).unwrap();
            let all = |c: &C| c.as_slice().iter().all(|x| x.finite());
            prop_assert!(s.t.finite() && all(&s.x) && all(&s.v) && all(&s.a));
        }
    }
    Ok(())
}

fn runs<T: Real, P: EmbeddedPair<T>>(m: Adaptive<T, P>, p: [T; 8]) -> Result<(), TestCaseError> {
    let [mass, c, k, h, t0, t1, x0, v0] = p;
    let m = m.with_max_steps(200);
    // Settings from the wild values: errors, not panics.
    let m = m
        .clone()
        .with_step_bounds(h.abs() * T::lit(1e-3), h.abs())
        .unwrap_or(m);
    let m = m.clone().with_initial_step(v0.abs()).unwrap_or(m);
    if let Ok(s) = MassSpringDamper::new(mass, c, k) {
        if let Ok(f) = Harmonic::new(x0, v0, T::zero())
            && let Ok(mut sim) = Simulation::new(&s, &f).initial(x0, v0).span(t0, t1)
        {
            finite(sim.run(&m, Output::steps()))?;
            finite(sim.run(&m, Output::at(&[t0, x0, t1])))?;
            let ev = [
                Event::zero_crossing(0, Direction::Either),
                Event::peak(0).terminal(),
            ];
            if let Ok(r) = sim.run(&m, Output::steps().with_events(&ev)) {
                finite(Ok(r))?;
            }
            let bad = m.clone().with_component_atol(vec![T::one(); 3]);
            if let Ok(bad) = bad {
                prop_assert!(sim.run(&bad, Output::steps()).is_err());
            }
        }
        if let Ok(pulse) = RectangularPulse::new(v0, x0, h.abs())
            && let Ok(mut sim) = Simulation::new(&s, &pulse).span(t0, t1)
        {
            finite(sim.run(&m, Output::steps()))?;
        }
    }
    if let Ok(car) = QuarterCar::new(QuarterCarParameters {
        sprung_mass: mass,
        unsprung_mass: k,
        suspension_stiffness: c,
        suspension_damping: v0,
        tyre_stiffness: k,
        tyre_damping: c,
    }) && let Ok(b) = Bump::half_sine(x0, mass, k)
    {
        let road = RoadInput::new(&car, b);
        if let Ok(mut sim) = Simulation::new(&car, &road).span(t0, t1) {
            finite(sim.run(&m, Output::steps()))?;
        }
    }
    Ok(())
}

fn both<T: Real>(p: [f64; 8]) -> Result<(), TestCaseError> {
    let p = p.map(T::lit);
    let (rtol, atol) = (p[3].abs(), p[6].abs());
    if let Ok(m) = DormandPrince54::new(rtol, atol) {
        runs(m, p)?;
    }
    if let Ok(m) = DormandPrince853::new(rtol, atol) {
        runs(m, p)?;
    }
    Ok(())
}

proptest! {
    #![proptest_config(crate::common::persisted(ProptestConfig::with_cases(256)))]
    #[test]
    fn adaptive_never_panics_f64(p in proptest::array::uniform8(wild())) {
        both::<f64>(p)?;
    }
    #[test]
    fn adaptive_never_panics_f32(p in proptest::array::uniform8(wild())) {
        both::<f32>(p)?;
    }
}
