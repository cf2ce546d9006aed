//! The Newmark family's stability and numerical dissipation, from the spectral radius
//! of its amplification matrix on the undamped oscillator: average acceleration keeps
//! |λ| = 1 at every ω h, HHT-α and generalized-α tend to the ρ∞ they promise, the linear
//! acceleration method loses stability past ω h = 2√3; and a long run at ω h = 100.

use nalgebra::Matrix3;
use vibration::MassSpringDamper;
use vibration::forcing::Step;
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
        .run(&Newmark::average_acceleration(), 1.0)
        .unwrap();
    let e0 = run.energies()[0];
    let worst = run
        .energies()
        .iter()
        .fold(0.0_f64, |m, e| m.max((e - e0).abs() / e0));
    assert!(worst < 1e-10, "energy error {worst:e}");
    assert!(run.displacements().iter().all(|x| x.abs() < 0.02));
}
