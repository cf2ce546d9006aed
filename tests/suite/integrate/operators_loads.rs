//! The trait's in-place operators agree with its matrices for every model (and for the
//! provided defaults), the damping structure is reported, and the n-DOF loads write what
//! they document and declare their discontinuities.

use nalgebra::{DMatrix, DVector, Vector2};
use vibration::forcing::{
    AtDof, Bump, Forcing, Harmonic, HarmonicRoad, Influence, Load, RectangularPulse, RoadInput,
    RoadProfile, Sampled, SampledRoad, Step, load_fn,
};
use vibration::integrate::{Output, RungeKutta4, Simulation};
use vibration::system::{Coordinates, DampingStructure};
use vibration::{
    BaseExcited, ChainLink, ClosedForm, MassSpringDamper, MdofSystem, ParallelRlc, QuarterCar,
    QuarterCarParameters, SecondOrderSystem, SeriesRlc, VibrationError,
};

fn car(ct: f64) -> QuarterCar<f64> {
    QuarterCar::new(QuarterCarParameters {
        sprung_mass: 300.0,
        unsprung_mass: 40.0,
        suspension_stiffness: 2e4,
        suspension_damping: 1.5e3,
        tyre_stiffness: 2e5,
        tyre_damping: ct,
    })
    .unwrap()
}

type Op<S> =
    fn(&S, &<S as SecondOrderSystem<f64>>::Coords, &mut <S as SecondOrderSystem<f64>>::Coords);

/// `M x`, `C x`, `K x`, `M⁻¹ (M x)` against the matrices, energies against `½ xᵀ A x`.
fn check_operators<S: SecondOrderSystem<f64>>(s: &S) {
    let n = s.dof();
    let mut x = s.zero_coords();
    for (i, xi) in x.as_mut_slice().iter_mut().enumerate() {
        *xi = 0.3 + 0.7 * i as f64 - 0.05 * (i * i) as f64;
    }
    let xd = DVector::from_column_slice(x.as_slice());
    let mut out = s.zero_coords();
    let ops: [(&str, Op<S>, DMatrix<f64>); 3] = [
        ("M", S::mul_mass, s.mass_matrix()),
        ("C", S::mul_damping, s.damping_matrix()),
        ("K", S::mul_stiffness, s.stiffness_matrix()),
    ];
    for (name, op, m) in ops {
        op(s, &x, &mut out);
        let want = &m * &xd;
        for i in 0..n {
            let tol = 1e-14 * (m.abs() * xd.abs())[i].max(1e-300);
            assert!(
                (out.as_slice()[i] - want[i]).abs() <= tol,
                "{name}·x entry {i}: {} vs {}",
                out.as_slice()[i],
                want[i]
            );
        }
    }
    let mut mx = s.zero_coords();
    s.mul_mass(&x, &mut mx);
    s.solve_mass(&mx, &mut out);
    for i in 0..n {
        assert!((out.as_slice()[i] - xd[i]).abs() <= 1e-13 * xd.amax());
    }
    let ke = 0.5 * xd.dot(&(s.mass_matrix() * &xd));
    let pe = 0.5 * xd.dot(&(s.stiffness_matrix() * &xd));
    assert!((s.kinetic_energy(&x) - ke).abs() <= 1e-14 * ke.abs());
    assert!((s.potential_energy(&x) - pe).abs() <= 1e-14 * pe.abs());
}

/// A user system that implements only the required methods: the defaults serve it.
struct Plain(MdofSystem<f64>);

impl SecondOrderSystem<f64> for Plain {
    type Coords = DVector<f64>;
    fn dof(&self) -> usize {
        self.0.dof()
    }
    fn zero_coords(&self) -> DVector<f64> {
        self.0.zero_coords()
    }
    fn mass_matrix(&self) -> DMatrix<f64> {
        self.0.mass_matrix()
    }
    fn damping_matrix(&self) -> DMatrix<f64> {
        self.0.damping_matrix()
    }
    fn stiffness_matrix(&self) -> DMatrix<f64> {
        self.0.stiffness_matrix()
    }
    fn acceleration(
        &self,
        x: &DVector<f64>,
        v: &DVector<f64>,
        f: &DVector<f64>,
        a: &mut DVector<f64>,
    ) {
        self.0.acceleration(x, v, f, a)
    }
}

fn full_mdof() -> MdofSystem<f64> {
    MdofSystem::new(
        nalgebra::dmatrix![4.0, 1.0, 0.0; 1.0, 3.0, 0.5; 0.0, 0.5, 2.0],
        nalgebra::dmatrix![0.3, -0.1, 0.0; -0.1, 0.2, 0.0; 0.0, 0.0, 0.1],
        nalgebra::dmatrix![50.0, -20.0, 0.0; -20.0, 40.0, -20.0; 0.0, -20.0, 20.0],
    )
    .unwrap()
}

#[test]
fn operators_match_matrices_for_every_model() {
    check_operators(&MassSpringDamper::new(2.0, 0.3, 50.0).unwrap());
    check_operators(&SeriesRlc::new(10.0, 1e-3, 1e-6).unwrap());
    check_operators(&ParallelRlc::new(10.0, 1e-3, 1e-6).unwrap());
    check_operators(&BaseExcited::<f64>::new(2.0, 0.3, 50.0).unwrap());
    check_operators(&car(0.0));
    check_operators(&car(80.0));
    check_operators(&full_mdof());
    check_operators(&Plain(full_mdof()));
    let chain = MdofSystem::chain(
        &[ChainLink {
            mass: 1.5,
            stiffness: 1e3,
            damping: 2.0,
        }; 20],
    )
    .unwrap();
    check_operators(&chain);
}

#[test]
fn input_matrix_is_zero_over_inverse_mass() {
    let s = full_mdof();
    let b = s.input_matrix().unwrap();
    assert_eq!((b.nrows(), b.ncols()), (6, 3));
    assert!(b.view((0, 0), (3, 3)).iter().all(|&x| x == 0.0));
    let prod = s.mass_matrix() * b.view((3, 0), (3, 3));
    assert!((prod - DMatrix::identity(3, 3)).amax() < 1e-14);
    let c = car(0.0).input_matrix().unwrap();
    assert_eq!(
        (c[(2, 0)], c[(3, 1)], c[(2, 1)]),
        (1.0 / 300.0, 1.0 / 40.0, 0.0)
    );
}

#[test]
fn damping_structure_is_reported() {
    let und = MassSpringDamper::new(1.0, 0.0, 1.0).unwrap();
    assert_eq!(und.damping_structure(), DampingStructure::Undamped);
    assert_eq!(
        MassSpringDamper::new(1.0, 0.1, 1.0)
            .unwrap()
            .damping_structure(),
        DampingStructure::General
    );
    assert_eq!(
        SeriesRlc::new(0.0, 1.0, 1.0).unwrap().damping_structure(),
        DampingStructure::Undamped
    );
    let lossless = QuarterCar::new(QuarterCarParameters {
        suspension_damping: 0.0,
        ..car(0.0).parameters()
    })
    .unwrap();
    assert!(lossless.damping_structure().is_undamped());
    assert_eq!(car(0.0).damping_structure(), DampingStructure::General);
    let chain = MdofSystem::chain(
        &[ChainLink {
            mass: 1.0,
            stiffness: 10.0,
            damping: 0.0,
        }; 4],
    )
    .unwrap();
    assert_eq!(chain.damping_structure(), DampingStructure::Undamped);
    assert_eq!(
        Plain(chain.clone()).damping_structure(),
        DampingStructure::Undamped
    );
    assert_eq!(
        Plain(full_mdof()).damping_structure(),
        DampingStructure::General
    );
    let r = chain.clone().with_rayleigh_damping(0.2, 0.01).unwrap();
    assert_eq!(
        r.damping_structure(),
        DampingStructure::Rayleigh {
            alpha: 0.2,
            beta: 0.01
        }
    );
    assert!(
        chain
            .with_rayleigh_damping(0.0, 0.0)
            .unwrap()
            .damping_structure()
            .is_undamped()
    );
    assert_eq!(full_mdof().damping_structure(), DampingStructure::General);
}

#[test]
fn scalar_inputs_are_one_dof_loads_with_their_discontinuities() {
    fn as_load<L: Load<f64>>(l: L, t: f64) -> f64 {
        let mut f = [0.0];
        l.write(t, &mut f);
        f[0]
    }
    let h = Harmonic::new(2.0, 3.0, 0.1).unwrap();
    assert_eq!(as_load(h, 0.7), h.force(0.7));
    #[allow(clippy::needless_borrows_for_generic_args)] // the impl for references is the point
    let by_ref = as_load(&h, 0.7);
    assert_eq!(by_ref, h.force(0.7));
    let p = RectangularPulse::new(1.0, 1.0, 0.5).unwrap();
    assert_eq!(Load::next_discontinuity(&p, 0.0), Some(1.0));
    assert_eq!(Load::next_discontinuity(&p, 1.2), Some(1.5));
    assert_eq!(Load::next_discontinuity(&p, 1.5), None);
    let table = Sampled::new(vec![0.0, 0.5, 2.0], vec![1.0, 2.0, 0.0]).unwrap();
    assert_eq!(Forcing::next_discontinuity(&table, -1.0), Some(0.0));
    assert_eq!(Forcing::next_discontinuity(&table, 0.0), Some(0.5));
    assert_eq!(Forcing::next_discontinuity(&table, 0.7), Some(2.0));
    assert_eq!(Forcing::next_discontinuity(&table, 2.0), None);
    let sum = Step::new(1.0, 3.0).unwrap().plus(p);
    assert_eq!(Forcing::next_discontinuity(&sum, 0.0), Some(1.0));
    assert_eq!(Forcing::next_discontinuity(&sum, 1.5), Some(3.0));
    assert_eq!(as_load(sum, 3.2), 1.0);
    assert_eq!(Forcing::next_discontinuity(&h, 0.0), None);
}

#[test]
fn n_dof_loads() {
    let chain = MdofSystem::chain(&[
        ChainLink {
            mass: 2.0,
            stiffness: 10.0,
            damping: 0.0,
        },
        ChainLink {
            mass: 3.0,
            stiffness: 10.0,
            damping: 0.0,
        },
    ])
    .unwrap();
    let quake =
        Influence::ground_acceleration(&chain, &[1.0, 1.0], Harmonic::cosine(4.0, 0.0).unwrap())
            .unwrap();
    let mut f = [1.0; 2];
    quake.write(0.3, &mut f);
    assert_eq!(f, [-8.0, -12.0]);
    assert_eq!(
        Influence::ground_acceleration(&chain, &[1.0], Step::constant(1.0).unwrap()),
        Err(VibrationError::LoadSize {
            expected: 2,
            got: 1
        })
    );
    let both = quake
        .clone()
        .plus(AtDof::new(2, 1, Step::new(5.0, 1.0).unwrap()).unwrap());
    both.write(2.0, &mut f);
    assert_eq!(f, [-8.0, -7.0]);
    assert_eq!(both.next_discontinuity(0.0), Some(1.0));
    assert!(both.check_dof(2).is_ok());
    let bad = quake.plus(AtDof::new(3, 0, Step::constant(1.0).unwrap()).unwrap());
    assert_eq!(
        bad.check_dof(2),
        Err(VibrationError::LoadSize {
            expected: 2,
            got: 3
        })
    );
    let closure = load_fn(2, |t: f64, f: &mut [f64]| f[1] += t);
    closure.write(4.0, &mut f);
    assert_eq!(f, [0.0, 4.0]);
}

#[test]
fn road_input_is_road_force_of_the_profile() {
    let c = car(75.0);
    let bump = Bump::half_sine(0.1, 0.5, 5.0)
        .unwrap()
        .starting_at(0.2)
        .unwrap();
    let road = RoadInput::new(&c, bump);
    for i in 0..400 {
        let t = i as f64 * 1e-3;
        let mut f = [0.0; 2];
        road.write(t, &mut f);
        let want = c.road_force(bump.height(t), bump.rate(t));
        assert_eq!(Vector2::new(f[0], f[1]), want, "t = {t}");
    }
    assert_eq!(road.next_discontinuity(0.0), Some(0.2));
    assert_eq!(road.next_discontinuity(0.2), Some(0.2 + 0.1));
    assert_eq!(road.next_discontinuity(0.31), None);
    // Rates are the derivatives of the heights (central differences).
    let cos = Bump::cosine(0.08, 0.4, 3.0).unwrap();
    let harm = HarmonicRoad::new(0.02, 9.0, 0.3).unwrap();
    let d = 1e-6;
    for i in 1..100 {
        let t = i as f64 * 1.3e-3;
        for (name, p) in [
            ("half-sine", &bump as &dyn RoadProfile<f64>),
            ("cosine", &cos),
            ("harmonic", &harm),
        ] {
            let fd = (p.height(t + d) - p.height(t - d)) / (2.0 * d);
            let on_edge = p.next_discontinuity(t - d).is_some_and(|e| e <= t + d);
            if !on_edge {
                assert!(
                    (fd - p.rate(t)).abs() < 1e-7 * (1.0 + p.rate(t).abs()),
                    "{name} at {t}"
                );
            }
        }
    }
    let sampled = SampledRoad::uniform(0.0_f64, 0.1, vec![0.0, 0.01, 0.03]).unwrap();
    assert!((sampled.rate(0.15) - 0.2).abs() < 1e-12);
    assert_eq!(sampled.rate(0.25), 0.0);
    assert_eq!(sampled.next_discontinuity(0.05), Some(0.1));
}

#[test]
fn loads_in_f32() {
    let h = Harmonic::cosine(2.0_f32, 1.0).unwrap();
    let l = AtDof::new(3, 1, h).unwrap();
    let mut f = [0.0_f32; 3];
    l.write(0.0, &mut f);
    assert_eq!(f, [0.0, 2.0, 0.0]);
    let b = Bump::half_sine(0.1_f32, 0.5, 5.0).unwrap();
    assert!((b.height(0.05) - 0.1).abs() < 1e-6);
}

#[test]
fn swept_inputs_integrate_their_phase_exactly() {
    use vibration::forcing::{Chirp, RunUp, Sweep};
    // The phase against a fine Simpson integral of the instantaneous frequency.
    let simpson = |f: &dyn Fn(f64) -> f64, a: f64, b: f64| {
        let n = 20_000;
        let h = (b - a) / n as f64;
        let mut s = f(a) + f(b);
        for i in 1..n {
            s += f(a + i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 };
        }
        s * h / 3.0
    };
    for sweep in [Sweep::Linear, Sweep::Exponential] {
        let c = Chirp::new(sweep, 1.5_f64, 2.0, 60.0, 0.5, 8.0).unwrap();
        for t in [0.5_f64, 1.0, 3.7, 8.5, 10.0] {
            let want = simpson(&|s| c.omega_at(s), 0.5, t.min(8.5)) + 60.0 * (t - 8.5).max(0.0);
            assert!(
                (c.phase_at(t) - want).abs() < 1e-10 * want.max(1.0),
                "{sweep:?} at {t}: {} vs {want}",
                c.phase_at(t)
            );
        }
        assert_eq!(Forcing::next_discontinuity(&c, 0.0), Some(0.5));
        assert_eq!(Forcing::next_discontinuity(&c, 0.5), Some(8.5));
        assert_eq!(c.force(0.4), 0.0);
        assert_eq!(c.force(0.5), 1.5);
        let mut f = [0.0];
        c.write(3.0, &mut f); // a chirp is a one-DOF load
        assert_eq!(f[0], c.force(3.0));
    }
    // Exponential sweep with r → 1 is the harmonic phase, without cancellation.
    let flat = Chirp::exponential(1.0_f64, 3.0, 3.0 * (1.0 + 1e-13), 0.0, 1.0).unwrap();
    // (The frequency rises by 3e-13 over the sweep: the phase exceeds 2.1 by ~7e-14;
    // the textbook (r^s − 1)/ln r would be off by ~1e-3 here.)
    assert!((flat.phase_at(0.7) - 2.1).abs() < 2e-13);
    let drum = RunUp::linear(0.5_f64, 0.25, 10.0, 130.0, 1.0, 12.0).unwrap();
    for t in [0.0_f64, 1.0, 4.2, 13.0, 20.0] {
        let want = 10.0 * (t - 1.0).min(0.0) + simpson(&|s| drum.omega_at(s), 1.0, t.max(1.0));
        assert!(
            (drum.angle_at(t) - want).abs() < 1e-9 * want.abs().max(1.0),
            "t = {t}"
        );
        // F = mₑ e (ω² cos θ + ω' sin θ): the second derivative of mₑ e cos θ, negated.
        let d = 1e-4;
        let x = |s: f64| 0.125 * drum.angle_at(s).cos();
        let fd = -(x(t + d) - 2.0 * x(t) + x(t - d)) / (d * d);
        if (t - 1.0).abs() > d && (t - 13.0).abs() > d {
            assert!(
                (drum.force(t) - fd).abs() < 1e-3 * drum.force(t).abs().max(1.0),
                "t = {t}: {} vs {fd}",
                drum.force(t)
            );
        }
    }
    assert_eq!(Forcing::next_discontinuity(&drum, 2.0), Some(13.0));
}

/// Which declared discontinuities are jumps of the load (where integrators restart) and
/// which are kinks, through every wrapper.
#[test]
fn loads_tell_jumps_from_kinks() {
    use vibration::forcing::{AtDof, Bump, Forcing, Load, RoadInput, Sampled, SampledRoad, Step};
    use vibration::{QuarterCar, QuarterCarParameters};
    // A record that does not start at 0: a jump at its first sample and its last.
    let rec = Sampled::new(vec![1.0_f64, 2.0, 3.0], vec![4.0, 5.0, 6.0]).unwrap();
    assert_eq!(Forcing::next_jump(&rec, 0.0), Some(1.0));
    assert_eq!(Forcing::next_jump(&rec, 1.0), Some(3.0));
    assert_eq!(Forcing::next_jump(&rec, 3.0), None);
    assert_eq!(Forcing::next_discontinuity(&rec, 1.0), Some(2.0));
    // Sums: the earliest jump of either part; a smooth or kinked part adds none.
    let sum = rec.clone().plus(Step::new(1.0, 2.5).unwrap());
    assert_eq!(Forcing::next_jump(&sum, 1.0), Some(2.5));
    let at = AtDof::new(2, 1, rec.clone()).unwrap();
    let both = at
        .clone()
        .plus(AtDof::new(2, 0, Step::new(1.0, 2.5).unwrap()).unwrap());
    assert_eq!(Load::next_jump(&at, 1.0), Some(3.0));
    assert_eq!(both.next_jump(1.0), Some(2.5));
    assert_eq!(Load::next_jump(&&both, 1.0), Some(2.5)); // through a reference
    // A quarter car: the bump's and the sampled road's knots are kinks of k_t z_r; with
    // tyre damping, c_t z_r' jumps at the half-sine's edges and the road's knots.
    let p = |ct: f64| QuarterCarParameters {
        sprung_mass: 300.0,
        unsprung_mass: 40.0,
        suspension_stiffness: 2e4,
        suspension_damping: 1.5e3,
        tyre_stiffness: 2e5,
        tyre_damping: ct,
    };
    let (dry, damped) = (
        QuarterCar::new(p(0.0)).unwrap(),
        QuarterCar::new(p(50.0)).unwrap(),
    );
    let bump = Bump::half_sine(0.05, 0.5, 5.0).unwrap();
    assert_eq!(RoadInput::new(&dry, bump).next_jump(-1.0), None);
    assert_eq!(RoadInput::new(&damped, bump).next_jump(-1.0), Some(0.0));
    let cos = Bump::cosine(0.05, 0.5, 5.0).unwrap();
    assert_eq!(RoadInput::new(&damped, cos).next_jump(-1.0), None);
    let road = SampledRoad::new(vec![0.0, 0.1, 0.2], vec![0.0, 0.01, 0.0]).unwrap();
    assert_eq!(RoadInput::new(&dry, road.clone()).next_jump(0.0), None);
    assert_eq!(RoadInput::new(&damped, road).next_jump(0.0), Some(0.1));
}

/// Issue 14 item 12: constructors refuse inputs whose derived quantities are not
/// representable (before: accepted, then an infinite phase, rate or force).
#[test]
fn swept_and_road_inputs_validate_derived_quantities() {
    use vibration::forcing::{Chirp, RunUp};
    let overflow =
        |r: Result<(), VibrationError>| matches!(r, Err(VibrationError::Overflow { .. }));
    // The phase (ω₀ + ω₁)T/2 = 5e599 of this sweep (phase_at(1e300) = ∞, force NaN).
    assert!(overflow(
        Chirp::linear(1.0_f64, 0.0, 1e300, 0.0, 1e300).map(|_| ())
    ));
    assert!(overflow(
        Chirp::exponential(1.0_f64, 1.0, 1e300, 0.0, 1e300).map(|_| ())
    ));
    // The end time start + T = 2e308.
    assert!(overflow(
        Chirp::linear(1.0_f64, 0.0, 1.0, 1e308, 1e308).map(|_| ())
    ));
    // ω' = 1e150/5e-324 = ∞.
    assert!(overflow(
        RunUp::linear(1.0_f64, 1.0, 0.0, 1e150, 0.0, 5e-324).map(|_| ())
    ));
    // The angle over the ramp, (ω₀ + ω₁)T/2 = 1e310.
    assert!(overflow(
        RunUp::linear(1.0_f64, 1.0, 1e10, 1e10, 0.0, 1e300).map(|_| ())
    ));
    // A segment 5e-324 s long rising by 1 m: rate ∞.
    assert!(overflow(
        SampledRoad::new(vec![0.0_f64, 5e-324], vec![0.0, 1.0]).map(|_| ())
    ));
    assert!(overflow(
        SampledRoad::uniform(0.0_f64, 5e-324, vec![0.0, 1.0]).map(|_| ())
    ));
    // Height differences beyond the range: 1e308 − (−1e308).
    assert!(overflow(
        SampledRoad::uniform(0.0_f64, 1.0, vec![1e308, -1e308]).map(|_| ())
    ));
    // A bump whose rate amplitude hπV/L overflows, or whose end time does.
    assert!(overflow(Bump::half_sine(1e300_f64, 1e-10, 1.0).map(|_| ())));
    assert!(overflow(
        Bump::half_sine(0.1_f64, 1e308, 1.0)
            .and_then(|b| b.starting_at(1e308))
            .map(|_| ())
    ));
    // A harmonic road whose rate amplitude Zω overflows.
    assert!(overflow(
        HarmonicRoad::new(1e300_f64, 1e10, 0.0).map(|_| ())
    ));
    // Ordinary inputs are unchanged.
    assert!(Chirp::linear(1.0_f64, 0.0, 100.0, 0.0, 10.0).is_ok());
    assert!(RunUp::linear(0.5_f64, 0.25, 0.0, 130.0, 1.0, 12.0).is_ok());
    assert!(SampledRoad::uniform(0.0_f64, 1e-3, vec![0.0, 0.01, 0.0]).is_ok());
}

/// Far from the start the phase of a harmonic or swept input leaves the range of `T`;
/// the force is then that of the phase reduced modulo 2π (before: cos(∞) = NaN).
#[test]
fn phases_beyond_the_range_are_reduced() {
    use vibration::forcing::RunUp;
    let h = Harmonic::new(2.0_f64, 10.0, 0.3).unwrap();
    let f = h.force(1e308);
    assert!(f.is_finite() && f.abs() <= 2.0, "{f}");
    let r = RunUp::linear(0.5_f64, 0.25, 10.0, 20.0, 0.0, 1.0).unwrap();
    for t in [1e308, -1e308] {
        let f = r.force(t);
        assert!(
            f.is_finite() && f.abs() <= 0.125 * 400.0 * (1.0 + 1e-15),
            "{t}: {f}"
        );
    }
    let road = HarmonicRoad::new(0.01_f64, 10.0, 0.0).unwrap();
    assert!(road.height(1e308).is_finite() && road.rate(-1e308).is_finite());
    // Where the phase is representable, the values are those of cos(ωt + φ) as before.
    assert_eq!(h.force(0.7), 2.0 * (10.0_f64 * 0.7 + 0.3).cos());
}

/// The scalar acceleration where `k/m = 2⁻¹¹⁰⁰` underflows to exactly 0 (neither
/// subnormal nor infinite once rounded) keeps the spring: the division
/// `(f − c v − k x)/m` gives the exact `−2⁻⁹⁰⁰`, where a product with the rounded ratio
/// `k/m` would drop the spring. The same in f32 with numbers of a less exotic size.
#[test]
fn an_acceleration_whose_k_over_m_underflows_keeps_the_spring() {
    let (m, k) = (2f64.powi(600), 2f64.powi(-500)); // both normal, k/m = 2^-1100
    let s = MassSpringDamper::new(m, 0.0, k).unwrap();
    let x = 2f64.powi(200);
    let mut a = 0.0;
    s.acceleration(&x, &0.0, &0.0, &mut a);
    assert_eq!(a, -(2f64.powi(-900)));

    // The same in f32, with numbers of a less exotic size.
    let s = MassSpringDamper::new(1e30_f32, 0.0, 1e-20).unwrap(); // k/m = 1e-50 -> 0
    let mut a = 0.0_f32;
    s.acceleration(&1e25, &0.0, &0.0, &mut a);
    let exact = -(1e-20_f32 as f64 * 1e25_f32 as f64 / 1e30_f32 as f64);
    assert!(((a as f64 - exact) / exact).abs() < 1e-6, "{a} vs {exact}");
}

/// The consequence in a run: the system `m = 2⁶⁰⁰, k = 2⁻⁵⁰⁰` (ω₀ = 2⁻⁵⁵⁰ rad/s) over half
/// a period goes from x₀ to −x₀, in the closed form and in RK4 (a run that dropped the
/// spring would leave x at x₀).
#[test]
fn a_slow_heavy_oscillator_still_oscillates() {
    let (m, k) = (2f64.powi(600), 2f64.powi(-500));
    let s = MassSpringDamper::new(m, 0.0, k).unwrap();
    let f = Step::constant(0.0).unwrap();
    let half = std::f64::consts::PI * 2f64.powi(550);
    let x0 = 2f64.powi(200);
    let run = Simulation::new(&s, &f)
        .initial(x0, 0.0)
        .span(0.0, half)
        .unwrap()
        .run(&RungeKutta4.with_step(half / 1000.0), Output::steps())
        .unwrap();
    let closed = s.free_response(x0, 0.0).unwrap().at(half).unwrap().x;
    assert!((closed / x0 + 1.0).abs() < 1e-12, "closed form {closed:e}");
    assert!(
        (run.last().unwrap().x / x0 + 1.0).abs() < 1e-9,
        "RK4 x(T)/x0 = {}",
        run.last().unwrap().x / x0
    );
}
