//! Many-degree-of-freedom systems against closed forms: a uniform 100-mass chain, the
//! quarter car written as a chain, energies and the state-space matrix.

use nalgebra::{DVector, Vector2};
use vibration::{
    ChainLink, MdofSystem, QuarterCar, QuarterCarParameters, Real, SecondOrderSystem,
    VibrationError,
};

/// Chain links from parallel columns (test shorthand).
fn links<T: Real>(m: &[T], k: &[T], c: &[T]) -> Vec<ChainLink<T>> {
    assert!(m.len() == k.len() && k.len() == c.len());
    (0..m.len())
        .map(|i| ChainLink {
            mass: m[i],
            stiffness: k[i],
            damping: c[i],
        })
        .collect()
}

/// A uniform fixed–free chain of n masses m and springs k has
/// `ω_j = 2√(k/m) sin((2j − 1)π / (2(2n + 1)))`, j = 1..n.
///
/// The symmetric eigenvalue solver is backward stable: each `ω_j²` is exact for a matrix
/// within `O(n·u)·‖A‖` of `A`, so the test bounds `|ω_j² − exact|` by `16·n·u·‖A‖`,
/// `‖A‖ ≤ 4k/m`. That is 1e-12 relative for the top modes and looser for the lowest
/// (λ₁/λ_max ≈ 1.5e-5 here); from the chain's springs (one-sided Jacobi) each `ω_j` is
/// moreover within `64 n u` of itself.
#[test]
fn uniform_chain_of_100_matches_closed_form() {
    let (n, m, k) = (100usize, 2.0_f64, 5.0e4);
    let sys = MdofSystem::chain(&links(&vec![m; n], &vec![k; n], &vec![0.0; n])).unwrap();
    let w = sys.natural_frequencies().unwrap();
    assert_eq!(w.len(), n);
    let norm = 4.0 * k / m;
    let tol = 16.0 * n as f64 * f64::EPSILON * norm;
    let (mut worst, mut worst_rel) = (0.0_f64, 0.0_f64);
    for (j, wj) in w.iter().enumerate() {
        let angle = (2 * j + 1) as f64 * std::f64::consts::PI / (2.0 * (2 * n + 1) as f64);
        let exact = 2.0 * (k / m).sqrt() * angle.sin();
        let err = (wj.value().powi(2) - exact * exact).abs();
        worst = worst.max(err / norm);
        assert!(err <= tol, "mode {j}: ω² error {err:e} > {tol:e}");
        // From the chain's springs each ω is also accurate relative to itself.
        let rel = (wj.value() / exact - 1.0).abs();
        worst_rel = worst_rel.max(rel);
        assert!(
            rel <= 64.0 * n as f64 * f64::EPSILON,
            "mode {j}: ω relative error {rel:e}"
        );
    }
    println!("100-mass chain: worst |ω² − exact| / ‖A‖ = {worst:.2e}, relative ω {worst_rel:.2e}");
    // Hz is ω/2π.
    let hz = sys.natural_frequencies_hz().unwrap();
    assert!((hz[5].value() * std::f64::consts::TAU - w[5].value()).abs() <= 1e-15 * w[5].value());
}

/// The quarter car is the chain ground–kt–mu–ks–ms (coordinates reversed).
#[test]
fn quarter_car_is_a_two_mass_chain() {
    let (ms, mu, ks, cs, kt, ct): (f64, f64, f64, f64, f64, f64) =
        (320.0, 42.0, 21_000.0, 1_700.0, 185_000.0, 60.0);
    let car = QuarterCar::new(QuarterCarParameters {
        sprung_mass: ms,
        unsprung_mass: mu,
        suspension_stiffness: ks,
        suspension_damping: cs,
        tyre_stiffness: kt,
        tyre_damping: ct,
    })
    .unwrap();
    let chain = MdofSystem::chain(&links(&[mu, ms], &[kt, ks], &[ct, cs])).unwrap();
    let (a, b) = (
        car.natural_frequencies().unwrap(),
        chain.natural_frequencies().unwrap(),
    );
    for i in 0..2 {
        assert!((a[i].value() - b[i].value()).abs() <= 4.0 * f64::EPSILON * a[i].value());
    }
    // Same acceleration for the same state and road input.
    let (zs, zu, vs, vu, zr, vr) = (0.01, -0.004, 0.2, -0.5, 0.003, 0.1);
    let mut a_car = Vector2::zeros();
    car.acceleration(
        &Vector2::new(zs, zu),
        &Vector2::new(vs, vu),
        &car.road_force(zr, vr),
        &mut a_car,
    );
    let mut a_chain = DVector::zeros(2);
    chain.acceleration(
        &DVector::from_vec(vec![zu, zs]),
        &DVector::from_vec(vec![vu, vs]),
        &DVector::from_vec(vec![kt * zr + ct * vr, 0.0]),
        &mut a_chain,
    );
    assert!((a_car[0] - a_chain[1]).abs() <= 1e-13 * a_car[0].abs());
    assert!((a_car[1] - a_chain[0]).abs() <= 1e-13 * a_car[1].abs());
    // And the same energy.
    let e_car = car.energy(&Vector2::new(zs, zu), &Vector2::new(vs, vu));
    let e_chain = chain.energy(
        &DVector::from_vec(vec![zu, zs]),
        &DVector::from_vec(vec![vu, vs]),
    );
    assert!((e_car - e_chain).abs() <= 1e-14 * e_car);
}

#[test]
fn chain_energy_is_the_sum_over_springs() {
    let m = [1.0_f64, 2.0, 3.0];
    let k = [10.0, 20.0, 30.0];
    let s = MdofSystem::chain(&links(&m, &k, &[0.1; 3])).unwrap();
    let x = DVector::from_vec(vec![0.1, -0.2, 0.4]);
    let v = DVector::from_vec(vec![1.0, 0.5, -0.5]);
    let pe = 0.5 * (k[0] * 0.1f64.powi(2) + k[1] * 0.3f64.powi(2) + k[2] * 0.6f64.powi(2));
    let ke = 0.5 * (m[0] * 1.0 + m[1] * 0.25 + m[2] * 0.25);
    assert!((s.potential_energy(&x) - pe).abs() < 1e-15);
    assert!((s.kinetic_energy(&v) - ke).abs() < 1e-15);
    assert!((s.energy(&x, &v) - pe - ke).abs() < 1e-15);
}

/// `A [x; v] = [v; a]` with `a` from the allocation-free acceleration.
#[test]
fn state_matrix_agrees_with_acceleration() {
    let s = MdofSystem::chain(&links(
        &[1.0, 2.0, 3.0],
        &[10.0, 20.0, 30.0],
        &[0.1, 0.2, 0.3],
    ))
    .unwrap()
    .with_rayleigh_damping(0.05, 0.002)
    .unwrap();
    let a = s.state_matrix().unwrap();
    let x = DVector::from_vec(vec![0.1, -0.2, 0.4]);
    let v = DVector::from_vec(vec![1.0, 0.5, -0.5]);
    let mut y = DVector::zeros(6);
    y.rows_mut(0, 3).copy_from(&x);
    y.rows_mut(3, 3).copy_from(&v);
    let dy = &a * &y;
    let mut acc = DVector::zeros(3);
    s.acceleration(&x, &v, &DVector::zeros(3), &mut acc);
    assert!((dy.rows(0, 3) - &v).norm() < 1e-15);
    assert!((dy.rows(3, 3) - acc).norm() < 1e-13);
}

#[test]
fn chain_validation() {
    assert!(matches!(
        MdofSystem::<f64>::chain(&links(&[], &[], &[])),
        Err(VibrationError::Empty { .. })
    ));
    assert!(matches!(
        MdofSystem::chain(&links(&[1.0, 1e308], &[1e308, 1e308], &[0.0, 0.0])),
        Err(VibrationError::Overflow {
            quantity: "chain stiffness matrix"
        })
    ));
    assert!(matches!(
        MdofSystem::chain(&links(&[1.0, 0.0], &[1.0, 1.0], &[0.0, 0.0])),
        Err(VibrationError::NonPositive { name: "mass", .. })
    ));
    assert!(matches!(
        MdofSystem::chain(&links(&[1.0], &[1.0], &[f64::NAN])),
        Err(VibrationError::NonFinite {
            name: "damping",
            ..
        })
    ));
    let s = MdofSystem::chain(&links(&[1.0], &[1.0], &[0.0])).unwrap();
    assert!(matches!(
        s.clone().with_rayleigh_damping(-1.0, 0.0),
        Err(VibrationError::Negative { .. })
    ));
    assert!(matches!(
        s.with_rayleigh_damping(f64::MAX, f64::MAX),
        Err(VibrationError::Overflow { .. })
    ));
}

/// f32 works through the same code.
#[test]
fn chain_f32() {
    let s = MdofSystem::<f32>::chain(&links(&[1.0, 1.0], &[1.0, 1.0], &[0.0, 0.0])).unwrap();
    let w = s.natural_frequencies().unwrap();
    // ω² = (3 ∓ √5)/2.
    assert!((w[0].value().powi(2) - (3.0 - 5f32.sqrt()) / 2.0).abs() < 1e-6);
    assert!((w[1].value().powi(2) - (3.0 + 5f32.sqrt()) / 2.0).abs() < 1e-6);
}

/// A mis-sized `DVector` is a programming error: a clear panic, never a partial result.
#[test]
#[should_panic(expected = "vectors must have 2 entries")]
fn mis_sized_coordinates_panic_clearly() {
    let s = MdofSystem::chain(&links(&[1.0, 1.0], &[1.0, 1.0], &[0.0, 0.0])).unwrap();
    let mut a = DVector::zeros(2);
    s.acceleration(
        &DVector::zeros(3),
        &DVector::zeros(2),
        &DVector::zeros(2),
        &mut a,
    );
}

/// The exact `κ₁(Z) = ‖Z‖₁‖Z⁻¹‖₁` from a dense inverse (test oracle).
fn exact_condition(frf: &vibration::frequency::Frf<f64>, w: f64) -> f64 {
    let z = frf.dynamic_stiffness(w).unwrap();
    let inv = z.clone().try_inverse().unwrap();
    let n1 = |a: &nalgebra::DMatrix<nalgebra::Complex<f64>>| {
        (0..a.ncols())
            .map(|j| a.column(j).iter().map(|v| v.norm()).sum::<f64>())
            .fold(0.0, f64::max)
    };
    n1(&z) * n1(&inv)
}

/// Issue 14 item 10: `Frf::condition_estimate` against the exact `κ₁(Z(ω))` for a
/// banded chain and a dense system, at frequencies across the modes. Hager–Higham is a
/// lower bound that is exact for most matrices; the test asks for `[κ/3, κ(1 + 1e-12)]`
/// and reports the worst ratio. Near a mode with ζ = 4e-8 it passes 1/ε: the response
/// has no correct digit, which the estimate now says.
#[test]
fn condition_estimate_of_the_dynamic_stiffness() {
    use vibration::frequency::Frf;
    use vibration::modal::Modes;
    let chain = MdofSystem::chain(&links(
        &[1.0, 2.0, 1.5, 3.0, 1.0, 2.5, 1.0, 2.0],
        &[3.0e3, 1.0e3, 2.0e3, 5.0e2, 4.0e3, 1.0e3, 2.0e3, 7.0e2],
        &[0.5, 0.1, 0.3, 0.2, 0.1, 0.4, 0.2, 0.3],
    ))
    .unwrap();
    let n = 6;
    let a = nalgebra::DMatrix::from_fn(n, n, |i, j| ((i * 7 + j * 3) % 5) as f64 - 2.0);
    let m = &a * a.transpose() + nalgebra::DMatrix::identity(n, n) * 3.0;
    let k = a.transpose() * &a * 40.0 + nalgebra::DMatrix::identity(n, n) * 5.0;
    let dense = MdofSystem::new(m.clone(), &m * 0.02 + &k * 0.001, k).unwrap();
    let (mut lo, mut hi) = (f64::INFINITY, 0.0_f64);
    for sys in [&chain, &dense] {
        let frf = Frf::new(sys).unwrap();
        let top = Modes::new(sys)
            .unwrap()
            .frequencies()
            .last()
            .unwrap()
            .value();
        for s in 0..40 {
            let w = top * 1.2 * s as f64 / 39.0;
            let (est, exact) = (frf.condition_estimate(w).unwrap(), exact_condition(&frf, w));
            lo = lo.min(est / exact);
            hi = hi.max(est / exact);
            assert!(
                est >= exact / 3.0 && est <= exact * (1.0 + 1e-12),
                "ω = {w}: {est} vs {exact}"
            );
        }
    }
    println!("condition estimate / exact κ₁: [{lo:.3}, {hi:.3}]");
    // ζ = 4e-8 in every mode of a 20-mass chain whose first ten springs are 1e8 and the
    // others 1 (ω_max²/ω₁² ≈ 1e10): at ω₁ the estimate passes 1/ε.
    let k: Vec<f64> = (0..20).map(|i| if i < 10 { 1e8 } else { 1.0 }).collect();
    let sys = MdofSystem::chain(&links(&[1.0; 20], &k, &[0.0; 20]))
        .unwrap()
        .with_modal_damping(&[4e-8; 20])
        .unwrap();
    let frf = Frf::new(&sys).unwrap();
    let w1 = Modes::new(&sys).unwrap().frequencies()[0].value();
    let at_mode = frf.condition_estimate(w1).unwrap();
    println!("κ₁ at a ζ = 4e-8 mode: {at_mode:.2e}");
    assert!(at_mode > 1.0 / f64::EPSILON, "{at_mode:e}");
    assert!(frf.condition_estimate(0.0).unwrap() < 1e12);
    // A singular Z (a free–free chain at ω = 0) gives +∞, not an error.
    let free = MdofSystem::chain(&links(&[1.0, 1.0], &[0.0, 1.0], &[0.0, 0.0])).unwrap();
    assert_eq!(
        Frf::new(&free).unwrap().condition_estimate(0.0).unwrap(),
        f64::INFINITY
    );
    assert!(
        Frf::new(&free)
            .unwrap()
            .condition_estimate(f64::NAN)
            .is_err()
    );
}
