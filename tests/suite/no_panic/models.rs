//! No public constructor, closed form or derived quantity panics on arbitrary input, and
//! none returns a silent NaN: every call gives `Err(VibrationError)` or a value that is
//! not NaN (an infinity is allowed only where it is the documented answer, such as the
//! Q of an undamped system). Step metrics and envelopes promise more: finite values, and
//! times that are finite and not negative, or `None`.

use crate::common::wild;
use nalgebra::{DMatrix, DVector, Vector2};
use proptest::prelude::*;
use vibration::forcing::{Forcing, Harmonic, RectangularPulse, RotatingUnbalance, Sampled, Step};
use vibration::units::{Hertz, Rpm};
use vibration::{
    BaseExcited, ClosedForm, MassSpringDamper, MdofSystem, ParallelRlc, QuarterCar,
    QuarterCarParameters, Real, ScalarSystem, SecondOrderSystem, SeriesRlc,
    analytic::{Envelope, Motion, StepInfo, StepInfoSettings},
};

fn ok_motion<T: Real>(m: vibration::Result<Motion<T>>) -> Result<(), TestCaseError> {
    if let Ok(m) = m {
        prop_assert!(m.x.finite() && m.v.finite() && m.a.finite(), "{m:?}");
    }
    Ok(())
}

/// Step metrics: every value and every time that exists is finite.
fn ok_info<T: Real>(i: vibration::Result<StepInfo<T>>) -> Result<(), TestCaseError> {
    if let Ok(i) = i {
        for q in [i.peak, i.overshoot, i.undershoot, i.steady_state] {
            prop_assert!(q.finite(), "{i:?}");
        }
        for q in [i.rise_time, i.peak_time, i.settling_time]
            .into_iter()
            .flatten()
        {
            prop_assert!(q.finite() && q >= T::zero(), "{i:?}");
        }
    }
    Ok(())
}

/// Settings from arbitrary numbers (usually invalid, sometimes not).
fn settings<T: Real>(band: T, lo: T, hi: T) -> vibration::Result<StepInfoSettings<T>> {
    StepInfoSettings::new()
        .with_settling_band(band)?
        .with_rise_limits(lo, hi)
}

fn ok_envelope<T: Real>(e: &Envelope<T>, t: T) -> Result<(), TestCaseError> {
    for q in [e.amplitude(), e.decay_rate(), e.phase(), e.start()] {
        prop_assert!(q.finite());
    }
    not_nan(e.damped_frequency().value())?;
    if let Ok(x) = e.at(t) {
        prop_assert!(x.finite());
    }
    for n in [0, 1, usize::MAX] {
        if let Ok(x) = e.touching_time(n) {
            prop_assert!(x.finite());
        }
    }
    Ok(())
}

fn not_nan<T: Real>(x: T) -> Result<(), TestCaseError> {
    prop_assert!(!x.to_f64().is_nan(), "NaN result");
    Ok(())
}

fn scalar_system<T: Real, S: ScalarSystem<T>>(s: &S, p: [f64; 6]) -> Result<(), TestCaseError> {
    let [x0, v0, t, f0, w, phi] = p.map(T::lit);
    for (i, q) in [
        s.natural_frequency().value(),
        s.natural_frequency_hz().value(),
        s.damping_ratio(),
        s.critical_damping(),
        s.decay_rate(),
        s.quality_factor(),
    ]
    .into_iter()
    .enumerate()
    {
        prop_assert!(!q.to_f64().is_nan(), "derived quantity {i} is NaN");
    }
    if let Some(wd) = s.damped_natural_frequency() {
        not_nan(wd.value())?;
    }
    if let Some(d) = s.log_decrement() {
        not_nan(d)?;
    }
    let _ = s.regime();
    // Coordinates are not validated (they are the integrators' hot path): only finite,
    // moderate ones promise a number.
    let moderate = |x: T| x.to_f64().abs() < 1e15;
    if moderate(x0) && moderate(v0) && moderate(s.mass()) && moderate(s.stiffness()) {
        not_nan(s.energy(&x0, &v0))?;
    }
    let mut a = T::zero();
    s.acceleration(&x0, &v0, &f0, &mut a);
    let _ = s.state_matrix();
    if let Ok(w) = s.natural_frequencies() {
        for w in w {
            not_nan(w.value())?;
        }
    }
    if let Ok(r) = s.free_response(x0, v0) {
        ok_motion(r.at(t))?;
    }
    if let Ok(force) = Harmonic::new(f0, w, phi)
        && let Ok(r) = s.harmonic_response(force, x0, v0)
    {
        ok_motion(r.at(t))?;
        ok_motion(r.transient(t))?;
        ok_motion(r.steady_state(t))?;
        if let Ok(a) = r.steady_amplitude() {
            not_nan(a)?;
        }
        if let Ok(p) = r.steady_phase() {
            prop_assert!(p.finite());
        }
    }
    if let Ok(step) = Step::new(f0, phi)
        && let Ok(r) = s.step_response(step)
    {
        ok_motion(r.at(t))?;
        ok_info(r.info())?;
        if let Ok(settings) = settings(x0, v0, w) {
            ok_info(r.info_with(&settings))?;
        }
        if let Ok(Some(e)) = r.transient_envelope() {
            ok_envelope(&e, t)?;
        }
    }
    if let Ok(r) = s.free_response(x0, v0)
        && let Ok(Some(e)) = r.envelope()
    {
        ok_envelope(&e, t)?;
    }
    if let Ok(r) = s.impulse_response(f0, phi) {
        ok_motion(r.at(t))?;
    }
    Ok(())
}

/// Every scalar model and derived quantity, in the precision `T`.
fn scalar_models<T: Real>(m: f64, c: f64, k: f64, p: [f64; 6]) -> Result<(), TestCaseError> {
    let (m, c, k) = (T::lit(m), T::lit(c), T::lit(k));
    if let Ok(s) = MassSpringDamper::new(m, c, k) {
        scalar_system(&s, p)?;
        let _ = s.with_damping(T::lit(p[0]));
    }
    if let Ok(s) = MassSpringDamper::from_natural_frequency(m, c, k) {
        scalar_system(&s, p)?;
    }
    if let Ok(s) = MassSpringDamper::from_natural_frequency(m, Hertz(c), k) {
        scalar_system(&s, p)?;
    }
    if let Ok(s) = MassSpringDamper::from_damping_ratio(m, k, c) {
        scalar_system(&s, p)?;
    }
    if let Ok(s) = SeriesRlc::lossless(m, k) {
        scalar_system(&s, p)?;
    }
    if let Ok(s) = ParallelRlc::lossless(m, k) {
        scalar_system(&s, p)?;
        let st = s.circuit_state(&Motion {
            x: T::lit(p[0]),
            v: T::lit(p[1]),
            a: T::lit(p[2]),
        });
        // A user-made Motion with NaN in it gives NaN back; no panic is the property here.
        let _ = st.inductor_current;
    }
    if let Ok(s) = SeriesRlc::tuned(m, c, T::lit(p[5])) {
        scalar_system(&s, p)?;
        let _ = s.circuit_state(&Motion {
            x: T::lit(p[0]),
            v: T::lit(p[1]),
            a: T::lit(p[2]),
        });
        let _ = s.capacitor_voltage(T::lit(p[3]));
    }
    if let Ok(s) = SeriesRlc::tuned(m, c, Hertz(T::lit(p[5]))) {
        scalar_system(&s, p)?;
    }
    if let Ok(s) = SeriesRlc::new(m, c, k) {
        scalar_system(&s, p)?;
        not_nan(s.resonant_frequency().value())?;
        not_nan(s.bandwidth().value())?;
        let band = s.half_power_frequencies();
        for edge in [band.lower, band.upper] {
            prop_assert!(edge.is_some());
            not_nan(edge.map_or(0.0, |e| e.value().to_f64()))?;
        }
        if let Ok(z) = s.impedance(T::lit(p[4])) {
            prop_assert!(z.re.finite() && z.im.finite());
        }
        if let Ok(z) = s.impedance(Hertz::from_mhz(T::lit(p[4]))) {
            prop_assert!(z.re.finite() && z.im.finite());
        }
    }
    if let Ok(s) = ParallelRlc::new(m, c, k) {
        scalar_system(&s, p)?;
        not_nan(s.resonant_frequency().value())?;
        if let Ok(y) = s.admittance(Rpm(T::lit(p[4]))) {
            prop_assert!(y.re.finite() && y.im.finite());
        }
    }
    if let Ok(s) = BaseExcited::new(m, c, k) {
        scalar_system(&s, p)?;
        if let Ok(f) = s.harmonic_base_force(T::lit(p[0]), T::lit(p[4])) {
            not_nan(f.amplitude())?;
        }
    }
    Ok(())
}

/// Integration never panics or hangs on any input: a run returns `Err` (a typed
/// error) or a trajectory whose every value is finite. The step budget (300 steps)
/// bounds the work per case.
fn integrators<T: Real>(p: [f64; 8]) -> Result<(), TestCaseError> {
    use vibration::forcing::{AtDof, Bump, RoadInput};
    use vibration::integrate::{Control, Method, Output, Simulation};
    let [m, c, k, h, t0, t1, x0, v0] = p.map(T::lit);
    let finite_run = |r: vibration::Result<vibration::integrate::Trajectory<T, T>>| {
        if let Ok(r) = r {
            for i in 0..r.len() {
                let s = r.state(i).unwrap();
                prop_assert!(s.x.finite() && s.v.finite() && s.a.finite() && s.t.finite());
            }
        }
        Ok(())
    };
    if let Ok(s) = MassSpringDamper::new(m, c, k)
        && let Ok(f) = Harmonic::new(x0, v0, T::zero())
    {
        if let Ok(sim) = Simulation::new(&s, &f).initial(x0, v0).span(t0, t1) {
            let mut sim = sim.max_steps(300);
            let ev = [
                vibration::integrate::Event::zero_crossing(
                    0,
                    vibration::integrate::Direction::Either,
                ),
                vibration::integrate::Event::peak(0).terminal(),
            ];
            for method in Method::all(h, T::lit(1e-4), T::lit(1e-6)).unwrap() {
                finite_run(sim.run(&method, Output::steps()))?;
                finite_run(sim.run(&method, Output::at(&[t0, x0, t1])))?;
                finite_run(sim.run(&method, Output::steps().with_events(&ev)))?;
                let _ = sim.run(&method, Output::observe(&mut |_| Control::Stop));
            }
        }
        // Adaptive: arbitrary tolerances, a small budget.
        if let Ok(dp) = vibration::integrate::DormandPrince54::new(h, x0.abs()) {
            let dp = dp.with_max_steps(300);
            if let Ok(mut sim) = Simulation::new(&s, &f).initial(x0, v0).span(t0, t1) {
                finite_run(sim.run(&dp, Output::steps()))?;
                finite_run(sim.run(&dp, Output::at(&[t0, x0, t1])))?;
                let ev = [vibration::integrate::Event::zero_crossing(
                    0,
                    vibration::integrate::Direction::Either,
                )];
                let _ = sim.run(&dp, Output::steps().with_events(&ev));
            }
        }
        // A load of the wrong size is an error, not a panic.
        let two = AtDof::new(2, 1, f).unwrap();
        prop_assert!(Simulation::new(&s, &two).span(T::zero(), T::one()).is_err());
    }
    if let Ok(car) = QuarterCar::new(QuarterCarParameters {
        sprung_mass: m,
        unsprung_mass: k,
        suspension_stiffness: c,
        suspension_damping: v0,
        tyre_stiffness: k,
        tyre_damping: c,
    }) && let Ok(b) = Bump::half_sine(x0, m, k)
    {
        let road = RoadInput::new(&car, b);
        if let Ok(sim) = Simulation::new(&car, &road).span(t0, t1) {
            let mut sim = sim.max_steps(300);
            for method in Method::all(h, T::lit(1e-4), T::lit(1e-6)).unwrap() {
                if let Ok(r) = sim.run(&method, Output::steps()) {
                    let st = r.last().unwrap();
                    prop_assert!(st.x.iter().chain(st.v.iter()).all(|x| x.finite()));
                }
            }
        }
    }
    Ok(())
}

proptest! {
    // Fewer cases than the closed forms: each runs every method (up to 300 steps).
    #![proptest_config(crate::common::persisted(ProptestConfig::with_cases(500)))]

    #[test]
    fn integrators_never_panic_f64(p in proptest::array::uniform8(wild())) {
        integrators::<f64>(p)?;
    }

    #[test]
    fn integrators_never_panic_f32(p in proptest::array::uniform8(wild())) {
        integrators::<f32>(p)?;
    }
}

proptest! {
    #![proptest_config(crate::common::persisted(ProptestConfig::with_cases(2000)))]

    #[test]
    fn scalar_models_never_panic_f64(m in wild(), c in wild(), k in wild(),
                                     p in proptest::array::uniform6(wild())) {
        scalar_models::<f64>(m, c, k, p)?;
    }

    #[test]
    fn scalar_models_never_panic_f32(m in wild(), c in wild(), k in wild(),
                                     p in proptest::array::uniform6(wild())) {
        scalar_models::<f32>(m, c, k, p)?;
    }

    #[test]
    fn quarter_car_never_panics(v in proptest::array::uniform6(wild()), z in proptest::array::uniform2(wild())) {
        if let Ok(car) = QuarterCar::new(QuarterCarParameters {
            sprung_mass: v[0],
            unsprung_mass: v[1],
            suspension_stiffness: v[2],
            suspension_damping: v[3],
            tyre_stiffness: v[4],
            tyre_damping: v[5],
        }) {
            if let Ok(w) = car.natural_frequencies() {
                for w in w {
                    not_nan(w.value())?;
                }
            }
            if let Ok(r) = car.road_response(z[0]) {
                for q in [r.body, r.wheel, r.suspension_travel, r.tyre_deflection] {
                    prop_assert!(q.re.is_finite() && q.im.is_finite());
                }
            }
            let x = Vector2::new(z[0], z[1]);
            let mut a = Vector2::zeros();
            car.acceleration(&x, &x, &car.road_force(z[0], z[1]), &mut a);
            let _ = car.state_matrix();
            let _ = (car.suspension_travel(&x), car.tyre_deflection(&x, z[1]));
        }
    }

    #[test]
    fn mdof_never_panics(e in proptest::collection::vec(wild(), 12), n in 1usize..3,
                         symmetric in proptest::array::uniform3(any::<bool>())) {
        let take = |o: usize| {
            let mut a = DMatrix::from_fn(n, n, |i, j| e[(o + i * 2 + j) % 12]);
            if symmetric[o / 4] {
                // Half the draws are made symmetric so that the deeper checks run.
                a = (&a + a.transpose()) * 0.5;
            }
            a
        };
        if let Ok(s) = MdofSystem::new(take(0), take(4), take(8)) {
            if let Ok(w) = s.natural_frequencies() {
                for w in w {
                    not_nan(w.value())?;
                }
            }
            let _ = s.state_matrix();
            let x = DVector::from_element(n, e[0]);
            let mut a = DVector::zeros(n);
            s.acceleration(&x, &x, &x, &mut a);
        }
        let _ = MdofSystem::new(take(0), take(4), DMatrix::zeros(n + 1, n));
    }

    #[test]
    fn step_metrics_from_samples_never_panic(
        t in proptest::collection::vec(wild(), 0..8),
        x in proptest::collection::vec(wild(), 0..8),
        p in proptest::array::uniform4(wild()),
        sort in any::<bool>(),
    ) {
        let mut t = t;
        if sort {
            // Half the draws are made valid (finite, increasing) so that the metrics run.
            t.retain(|v| v.is_finite());
            t.sort_by(f64::total_cmp);
            t.dedup();
        }
        let x: Vec<f64> = x.into_iter().take(t.len()).collect();
        let set = settings(p[0], p[1], p[2]).unwrap_or_default();
        ok_info(StepInfo::from_samples(&t, &x, &set))?;
        ok_info(StepInfo::from_samples_with_final(&t, &x, p[3], &set))?;
        let (t32, x32): (Vec<f32>, Vec<f32>) =
            (t.iter().map(|&v| v as f32).collect(), x.iter().map(|&v| v as f32).collect());
        ok_info(StepInfo::from_samples(&t32, &x32, &StepInfoSettings::default()))?;
    }

    #[test]
    fn forcing_never_panics(v in proptest::array::uniform4(wild()), t in wild(),
                            samples in proptest::collection::vec(wild(), 0..6)) {
        if let Ok(f) = Harmonic::new(v[0], v[1], v[2]) { let _ = f.force(t); }
        let _ = (Harmonic::cosine(v[0], v[1]), Harmonic::sine(v[0], v[1]));
        if let Ok(f) = Harmonic::new(v[0], Hertz(v[1]), v[2]) { let _ = f.force(t); }
        if let Ok(f) = Harmonic::new(v[0], Rpm(v[1]), v[2]) { let _ = f.force(t); }
        if let Ok(f) = Harmonic::cosine(v[0], Hertz::from_khz(v[1])) { let _ = f.force(t); }
        if let Ok(f) = Step::new(v[0], v[1]) { let _ = f.force(t); }
        if let Ok(f) = RectangularPulse::new(v[0], v[1], v[2]) { let _ = (f.force(t), f.impulse()); }
        if let Ok(f) = RotatingUnbalance::new(v[0], v[1], v[2], v[3]) {
            prop_assert!(!f.force(0.0).is_nan());
        }
        let half = samples.len() / 2;
        if let Ok(f) = Sampled::new(samples[..half].to_vec(), samples[half..2 * half].to_vec()) {
            prop_assert!(!f.force(t).is_nan());
        }
        if let Ok(f) = Sampled::uniform(v[0], v[1], samples.clone()) {
            prop_assert!(!f.force(t).is_nan());
        }
        // Swept and switched inputs, road profiles: no panic (finite values at every
        // finite t: `constructed_inputs_are_finite_*`).
        use vibration::forcing::{Bump, Chirp, HarmonicRoad, RoadProfile, RunUp, Sweep};
        for sweep in [Sweep::Linear, Sweep::Exponential] {
            if let Ok(c) = Chirp::new(sweep, v[0], v[1], v[2], v[3], t) {
                let _ = (c.force(t), c.omega_at(v[0]), c.phase_at(v[1]));
                let _ = Forcing::next_discontinuity(&c, t);
            }
        }
        if let Ok(r) = RunUp::linear(v[0], v[1], v[2], v[3], t, v[0]) {
            let _ = (r.force(t), r.angle_at(v[1]), r.angular_acceleration_at(t));
        }
        if let Ok(b) = Bump::half_sine(v[0], v[1], v[2]).and_then(|b| b.starting_at(v[3])) {
            let _ = (b.height(t), b.rate(t), b.next_discontinuity(t));
        }
        if let Ok(r) = HarmonicRoad::new(v[0], v[1], v[2]) {
            let _ = (r.height(t), r.rate(t));
        }
    }
}

/// Any f64 of either sign, log-uniform over the whole range (subnormals included), or 0.
fn wide() -> impl Strategy<Value = f64> {
    prop_oneof![
        1 => Just(0.0),
        2 => wild(),
        8 => (any::<bool>(), -323.0..308.25f64)
            .prop_map(|(neg, e)| if neg { -(10f64.powf(e)) } else { 10f64.powf(e) }),
    ]
}

/// Issue 14 item 12: an input that a constructor accepts has a finite force (height,
/// rate) at every finite t: its derived quantities (phase, angular acceleration,
/// segment slopes, end time) are validated at construction, and phases that leave the
/// range of `T` far from the start are reduced modulo 2π.
fn constructed_inputs_are_finite<T: Real>(v: [f64; 6], t: f64) -> Result<(), TestCaseError> {
    use vibration::forcing::{Bump, Chirp, HarmonicRoad, RoadProfile, RunUp, SampledRoad, Sweep};
    let [a, b, c, d, e, f] = v.map(T::lit);
    let t = T::lit(t);
    let times = |start: T, duration: T| {
        let h = T::lit(0.5);
        [
            t,
            start,
            start + duration * h,
            start + duration * T::lit(0.999),
            start + duration,
            T::lit(1e300),
            T::lit(-1e300),
            T::lit(3e38),
            T::lit(-3e38),
            T::zero(),
        ]
        .into_iter()
        .filter(|s| s.finite())
    };
    for sweep in [Sweep::Linear, Sweep::Exponential] {
        if let Ok(ch) = Chirp::new(sweep, a, b, c, d, e) {
            for s in times(d, e) {
                prop_assert!(
                    ch.force(s).finite(),
                    "{sweep:?} chirp {v:?} at {s}: {}",
                    ch.force(s)
                );
                prop_assert!(ch.omega_at(s).finite());
            }
            if let Some(end) = Forcing::next_discontinuity(&ch, d) {
                prop_assert!(end.finite());
            }
        }
    }
    if let Ok(r) = RunUp::linear(a, b, c, d, e, f) {
        for s in times(e, f) {
            prop_assert!(r.force(s).finite(), "run-up {v:?} at {s}: {}", r.force(s));
            prop_assert!(r.omega_at(s).finite() && r.angular_acceleration_at(s).finite());
        }
        if let Some(end) = Forcing::next_discontinuity(&r, e) {
            prop_assert!(end.finite());
        }
    }
    if let Ok(h) = Harmonic::new(a, b, c) {
        for s in times(d, e) {
            prop_assert!(h.force(s).finite(), "harmonic {v:?} at {s}: {}", h.force(s));
        }
    }
    if let Ok(u) = RotatingUnbalance::new(a, b, c, d) {
        for s in times(e, f) {
            prop_assert!(u.force(s).finite());
        }
    }
    if let Ok(r) = HarmonicRoad::new(a, b, c) {
        for s in times(d, e) {
            prop_assert!(
                r.height(s).finite() && r.rate(s).finite(),
                "harmonic road {v:?} at {s}"
            );
        }
    }
    if let Ok(bump) = Bump::half_sine(a, b, c).and_then(|bump| bump.starting_at(d)) {
        for s in times(d, bump.duration()) {
            prop_assert!(
                bump.height(s).finite() && bump.rate(s).finite(),
                "bump {v:?} at {s}"
            );
        }
        if let Some(end) = bump.next_discontinuity(d) {
            prop_assert!(end.finite());
        }
    }
    if let Ok(road) = SampledRoad::uniform(a, b, vec![c, d, e, f]) {
        for s in times(a, b * T::lit(3.0)) {
            prop_assert!(
                road.height(s).finite() && road.rate(s).finite(),
                "road {v:?} at {s}"
            );
        }
    }
    if let Ok(road) = SampledRoad::new(vec![a, b, c], vec![d, e, f]) {
        for s in times(a, c - a) {
            prop_assert!(
                road.height(s).finite() && road.rate(s).finite(),
                "road {v:?} at {s}"
            );
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(crate::common::persisted(ProptestConfig::default()))]

    #[test]
    fn constructed_inputs_are_finite_f64(v in proptest::array::uniform6(wide()), t in wide()) {
        constructed_inputs_are_finite::<f64>(v, t)?;
    }

    #[test]
    fn constructed_inputs_are_finite_f32(v in proptest::array::uniform6(wide()), t in wide()) {
        constructed_inputs_are_finite::<f32>(v, t)?;
    }
}
