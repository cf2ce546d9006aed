//! The Newmark family's stability and numerical dissipation, from the spectral radius
//! of its amplification matrix on the undamped oscillator: average acceleration keeps
//! |λ| = 1 at every ω h, HHT-α and generalized-α tend to the ρ∞ they promise, the linear
//! acceleration method loses stability past ω h = 2√3; and a long run at ω h = 100.

use nalgebra::Matrix3;
use vibration::MassSpringDamper;
use vibration::forcing::Step;
use vibration::integrate::{Fixed, Output};
use vibration::integrate::{
    Forced, GeneralizedAlpha, HhtAlpha, Integrator, Newmark, Simulation, State,
};

type D<'a> = Forced<'a, f64, MassSpringDamper<f64>, Step<f64>>;

/// Spectral radius of the one-step map (x, v, a) → (x, v, a) at ω h = `wh` (h = 1), in
/// the scaled variables (x, v/ω, a/ω²) so that its entries are O(1) (a similar
/// matrix: the same eigenvalues, computed without the (ω h)² spread of magnitudes).
fn radius<I: for<'a> Integrator<f64, D<'a>>>(method: &I, wh: f64) -> f64 {
    let s = MassSpringDamper::new(1.0, 0.0, wh * wh).unwrap();
    let f = Step::constant(0.0).unwrap();
    let mut d = Forced::new(&s, &f).unwrap();
    let mut ws = method.workspace(&d, 1.0).unwrap();
    let mut cols = [[0.0; 3]; 3];
    for (j, col) in cols.iter_mut().enumerate() {
        let e = |i: usize| if i == j { wh.powi(i as i32) } else { 0.0 };
        let mut st = State {
            t: 0.0,
            x: e(0),
            v: e(1),
            a: e(2),
        };
        method.step(&mut d, &mut ws, &mut st, 1.0);
        *col = [st.x, st.v / wh, st.a / (wh * wh)];
    }
    let a = Matrix3::from_fn(|i, j| cols[j][i]);
    a.complex_eigenvalues()
        .iter()
        .map(|l| l.norm())
        .fold(0.0, f64::max)
}

const SWEEP: [f64; 9] = [0.01, 0.1, 0.5, 1.0, 2.0, 5.0, 10.0, 100.0, 1e4];

/// "≤ 1" up to the rounding of the eigenvalue computation (the unit-modulus
/// eigenvalues of the neutral methods are computed to about 1e-13).
const UNIT: f64 = 1.0 + 1e-12;

#[test]
fn average_acceleration_is_neutral_at_every_step() {
    for wh in SWEEP {
        let r = radius(&Newmark::average_acceleration(), wh);
        assert!((r - 1.0).abs() < 1e-12, "ω h = {wh}: ρ = {r}");
    }
}

#[test]
fn linear_acceleration_is_conditionally_stable() {
    let lin = Newmark::linear_acceleration();
    for wh in [0.1, 1.0, 3.0, 3.46] {
        assert!(radius(&lin, wh) <= 1.0 + 1e-12, "ω h = {wh}");
    }
    assert!(radius(&lin, 3.47) > 1.0 && radius(&lin, 5.0) > 1.2);
    let cd = Newmark::central_difference();
    assert!(radius(&cd, 1.99) <= 1.0 + 1e-12 && radius(&cd, 2.01) > 1.0);
}

#[test]
fn hht_alpha_damps_high_frequencies_as_rho_says() {
    for alpha in [-0.05, -0.1, -0.2, -1.0 / 3.0] {
        let m = HhtAlpha::new(alpha).unwrap();
        let want = (1.0 + alpha) / (1.0 - alpha);
        for wh in SWEEP {
            let r = radius(&m, wh);
            assert!(r <= UNIT, "α = {alpha}, ω h = {wh}: ρ = {r} > 1");
        }
        // The limit is approached slowly (at ρ∞ the eigenvalues coalesce, so they move
        // like (ω h)^(−2/3)): 2e-3 away at ω h = 1e4, checked at 1e8.
        let r = radius(&m, 1e8);
        assert!(
            (r - want).abs() < 1e-4,
            "α = {alpha}: ρ(ω h = 1e8) = {r}, expected {want}"
        );
        // Low frequencies are barely touched (second order: 1 − ρ = O((ω h)³)).
        assert!(1.0 - radius(&m, 0.01) < 1e-6);
    }
}

#[test]
fn generalized_alpha_damps_high_frequencies_as_rho_says() {
    for rho in [0.0, 0.3, 0.5, 0.8, 1.0] {
        let m = GeneralizedAlpha::new(rho).unwrap();
        for wh in SWEEP {
            let r = radius(&m, wh);
            assert!(r <= UNIT, "ρ∞ = {rho}, ω h = {wh}: ρ = {r} > 1");
        }
        let r = radius(&m, 1e8); // as for HHT-α
        assert!((r - rho).abs() < 1e-4, "ρ∞ = {rho}: ρ(ω h = 1e8) = {r}");
        assert!(1.0 - radius(&m, 0.01) < 1e-6);
    }
}

#[test]
fn average_acceleration_bounded_at_omega_h_100() {
    // ω = 100 rad/s, h = 1 s: 10⁴ steps; the energy stays at its initial value.
    let s = MassSpringDamper::<f64>::new(1.0, 0.0, 1e4).unwrap();
    let f = Step::constant(0.0).unwrap();
    let run = Simulation::new(&s, &f)
        .initial(0.01, 1.0)
        .span(0.0, 1e4)
        .unwrap()
        .run(
            &Newmark::average_acceleration().with_step(1.0),
            Output::steps(),
        )
        .unwrap();
    let e0 = run.energies()[0];
    let worst = run
        .energies()
        .iter()
        .fold(0.0_f64, |m, e| m.max((e - e0).abs() / e0));
    assert!(worst < 1e-10, "energy error {worst:e}");
    assert!(run.displacements().iter().all(|x| x.abs() < 0.02));
}

/// The generalized-α recurrence (Chung–Hulbert) on one DOF, written out: with
/// `a₀ = (F₀ − c v₀ − k x₀)/m` once at the start and, every step,
/// `m((1−α_m) a₁ + α_m a₀) + c((1−α_f) v₁ + α_f v₀) + k((1−α_f) x₁ + α_f x₀) = (1−α_f) F₁ + α_f F₀`,
/// `x₁ = x₀ + h v₀ + h²((½−β) a₀ + β a₁)`, `v₁ = v₀ + h((1−γ) a₀ + γ a₁)`. Newmark is
/// `α_m = α_f = 0`, HHT-α is `α_m = 0, α_f = −α`. The algorithmic acceleration is
/// carried from step to step, never recomputed from equilibrium.
#[allow(clippy::too_many_arguments)]
fn recurrence(
    (m, c, k): (f64, f64, f64),
    (am, af, beta, gamma): (f64, f64, f64, f64),
    force: impl Fn(f64) -> f64,
    h: f64,
    steps: usize,
) -> Vec<(f64, f64)> {
    let (mut x, mut v) = (0.0, 0.0);
    let mut a = force(0.0) / m;
    let mut out = vec![(x, v)];
    for n in 0..steps {
        let (t0, t1) = (n as f64 * h, (n + 1) as f64 * h);
        let xp = x + h * v + h * h * (0.5 - beta) * a;
        let vp = v + h * (1.0 - gamma) * a;
        let rhs = (1.0 - af) * force(t1) + af * force(t0)
            - m * am * a
            - c * ((1.0 - af) * vp + af * v)
            - k * ((1.0 - af) * xp + af * x);
        let a1 =
            rhs / (m * (1.0 - am) + c * (1.0 - af) * gamma * h + k * (1.0 - af) * beta * h * h);
        x = xp + beta * h * h * a1;
        v = vp + gamma * h * a1;
        a = a1;
        out.push((x, v));
    }
    out
}

/// A sampled record's samples are kinks, not jumps: the α-methods run their own
/// recurrence across them (the driver once restarted them at every sample, 1.4 % of the
/// peak off for HHT-α with α = −0.1 on this record).
#[test]
fn alpha_methods_on_a_sampled_record_follow_their_recurrences() {
    use vibration::forcing::{Forcing, Sampled};
    let mut samples = [1.0; 21];
    samples[0] = 0.0;
    // Ground acceleration on m = 1: F = −m a_g.
    let f: Vec<f64> = samples.iter().map(|a| -a).collect();
    let rec = Sampled::uniform(0.0, 0.05, f).unwrap();
    let hht = HhtAlpha::new(-0.1).unwrap();
    let ga = GeneralizedAlpha::new(0.8).unwrap();
    let nm = Newmark::average_acceleration();
    let tp = 4.0 * std::f64::consts::PI * std::f64::consts::PI;
    for (m, c, k) in [(1.0, 0.0, tp), (1.0, 0.3, tp), (2.0, 1.0, 50.0)] {
        let sys = MassSpringDamper::new(m, c, k).unwrap();
        // At the record's own step and at half of it (between samples).
        for (h, steps) in [(0.05, 20), (0.025, 40)] {
            let mut sim = Simulation::new(&sys, &rec).span(0.0, 1.0).unwrap();
            let p = |a: f64| {
                let (am, af) = (0.0, -a);
                (am, af, (1.0 - a) * (1.0 - a) / 4.0, 0.5 - a)
            };
            let runs = [
                (
                    sim.run(&hht.with_step(h), Output::steps()).unwrap(),
                    p(-0.1),
                    "HHT-α",
                ),
                (
                    sim.run(&ga.with_step(h), Output::steps()).unwrap(),
                    ga.parameters(),
                    "generalized-α",
                ),
                (
                    sim.run(&Fixed::new(nm, h), Output::steps()).unwrap(),
                    (0.0, 0.0, 0.25, 0.5),
                    "Newmark",
                ),
            ];
            for (run, params, name) in runs {
                let want = recurrence((m, c, k), params, |t| rec.force(t), h, steps);
                assert_eq!(run.len(), want.len(), "{name}");
                let peak = want.iter().fold(0.0_f64, |p, w| p.max(w.0.abs()));
                let vpeak = want.iter().fold(0.0_f64, |p, w| p.max(w.1.abs()));
                for (i, w) in want.iter().enumerate() {
                    let (x, v) = (run.displacements()[i], run.velocities()[i]);
                    assert!(
                        (x - w.0).abs() <= 1e-12 * peak && (v - w.1).abs() <= 1e-12 * vpeak,
                        "{name} (m, c, k) = ({m}, {c}, {k}), h = {h}, step {i}: x {x} vs {}, v {v} vs {}",
                        w.0,
                        w.1
                    );
                }
            }
        }
    }
}

/// The same in f32, to its own precision.
#[test]
fn hht_on_a_sampled_record_in_f32() {
    use vibration::forcing::{Forcing, Sampled};
    let mut f = vec![-1.0_f32; 21];
    f[0] = 0.0;
    let rec = Sampled::uniform(0.0_f32, 0.05, f).unwrap();
    let sys = MassSpringDamper::<f32>::new(1.0, 0.0, 39.478_418).unwrap();
    let run = Simulation::new(&sys, &rec)
        .span(0.0, 1.0)
        .unwrap()
        .run(
            &Fixed::new(HhtAlpha::new(-0.1_f32).unwrap(), 0.05),
            Output::steps(),
        )
        .unwrap();
    let a = -0.1_f64;
    let p = (0.0, -a, (1.0 - a) * (1.0 - a) / 4.0, 0.5 - a);
    let want = recurrence(
        (1.0, 0.0, 39.478_418),
        p,
        |t| rec.force(t as f32) as f64,
        0.05,
        20,
    );
    let peak = want.iter().fold(0.0_f64, |p, w| p.max(w.0.abs()));
    for (i, w) in want.iter().enumerate() {
        // 20 steps of f32 arithmetic: a few hundred ulps of the peak.
        assert!(
            (run.displacements()[i] as f64 - w.0).abs() <= 1e-5 * peak,
            "step {i}"
        );
    }
}

/// A 5-storey Rayleigh-damped shear building under each reference ground-motion record
/// (`−M ι a_g`), stepped at the record's own interval: HHT-α and generalized-α follow
/// the matrix form of their recurrence (solved here with nalgebra's LU) to 1e-12 of
/// the peak storey displacement (the driver's restarts once put HHT-α 1.8–2.7 % of the
/// peak off on recorded earthquakes).
#[test]
fn alpha_methods_on_recorded_ground_motion_follow_their_recurrences() {
    use nalgebra::DVector;
    use vibration::SecondOrderSystem;
    use vibration::forcing::{Forcing, Influence, Sampled};
    use vibration::structures::{BuildingDamping, ShearBuilding};
    let path = format!(
        "{}/tests/data/reference/ground_motion_records.jsonl",
        env!("CARGO_MANIFEST_DIR")
    );
    let text = std::fs::read_to_string(path).unwrap();
    let building = ShearBuilding::uniform(
        5,
        2e5,
        1.5e8,
        BuildingDamping::Rayleigh {
            alpha: 0.4,
            beta: 2e-3,
        },
    )
    .unwrap();
    let sys = building.system();
    let (m, c, k) = (
        sys.mass_matrix(),
        sys.damping_matrix(),
        sys.stiffness_matrix(),
    );
    let iota = building.influence().clone();
    let mut checked = 0;
    for line in text.lines().filter(|l| !l.trim().is_empty()).take(3) {
        let row: serde_json::Value = serde_json::from_str(line).unwrap();
        let dt = row["dt"].as_f64().unwrap();
        let ag: Vec<f64> = row["samples"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .take(400)
            .collect();
        let rec = Sampled::uniform(0.0, dt, ag.clone()).unwrap();
        let load = Influence::ground_acceleration(sys, iota.as_slice(), rec.clone()).unwrap();
        let f = |t: f64| -(&m * &iota) * rec.force(t);
        let span = dt * (ag.len() - 1) as f64;
        let a = -0.1;
        let hht = HhtAlpha::new(a).unwrap();
        let ga = GeneralizedAlpha::new(0.7).unwrap();
        let cases = [
            (
                Simulation::new(sys, &load)
                    .span(0.0, span)
                    .unwrap()
                    .run(&hht.with_step(dt), Output::steps())
                    .unwrap(),
                (0.0, -a, (1.0 - a) * (1.0 - a) / 4.0, 0.5 - a),
            ),
            (
                Simulation::new(sys, &load)
                    .span(0.0, span)
                    .unwrap()
                    .run(&ga.with_step(dt), Output::steps())
                    .unwrap(),
                ga.parameters(),
            ),
        ];
        for (run, (am, af, beta, gamma)) in cases {
            let h = dt;
            let n = 5;
            let (mut x, mut v) = (DVector::zeros(n), DVector::zeros(n));
            let mut acc = m.clone().lu().solve(&f(0.0)).unwrap();
            let meff =
                &m * (1.0 - am) + &c * ((1.0 - af) * gamma * h) + &k * ((1.0 - af) * beta * h * h);
            let lu = meff.lu();
            let peak = (0..run.len())
                .map(|i| run.displacements()[i].amax())
                .fold(0.0, f64::max);
            for step in 0..ag.len() - 1 {
                let (t0, t1) = (step as f64 * h, (step + 1) as f64 * h);
                let xp = &x + &v * h + &acc * (h * h * (0.5 - beta));
                let vp = &v + &acc * (h * (1.0 - gamma));
                let rhs: DVector<f64> = f(t1) * (1.0 - af) + f(t0) * af
                    - &m * &acc * am
                    - &c * (&vp * (1.0 - af) + &v * af)
                    - &k * (&xp * (1.0 - af) + &x * af);
                let a1 = lu.solve(&rhs).unwrap();
                x = &xp + &a1 * (beta * h * h);
                v = &vp + &a1 * (gamma * h);
                acc = a1;
                let got = &run.displacements()[step + 1];
                let err = (got - &x).amax();
                assert!(
                    err <= 1e-12 * peak,
                    "{} step {step}: {err:e} of peak {peak:e}",
                    row["id"]
                );
            }
            checked += 1;
        }
    }
    assert!(checked >= 2);
}
