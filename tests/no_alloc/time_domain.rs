//! The one-degree-of-freedom paths allocate nothing per time point: a counting global
//! allocator watches `at(t)` on every closed form, the scalar `acceleration`, and the
//! MDOF `acceleration` (which solves with the stored factor in place); the operators
//! (`M·x`, `C·x`, `K·x`, `M⁻¹·r`), energies and loads of the quarter car and
//! `MdofSystem` allocate nothing either; nor do exact stepping's outputs between steps.

use crate::counting_alloc::allocations_during;

use nalgebra::{DMatrix, DVector, Vector2};
use vibration::forcing::{
    AtDof, Bump, Forcing, Harmonic, Influence, Load, RoadInput, Sampled, SampledRoad, Step,
};
use vibration::{
    ClosedForm, MassSpringDamper, MdofSystem, QuarterCar, QuarterCarParameters, SecondOrderSystem,
};

/// Every operator and the energies, once each.
fn operators<S: SecondOrderSystem<f64>>(s: &S, x: &S::Coords, out: &mut S::Coords) -> f64 {
    let mut sum = 0.0;
    s.mul_mass(x, out);
    sum += out.as_slice()[0];
    s.mul_damping(x, out);
    sum += out.as_slice()[0];
    s.mul_stiffness(x, out);
    sum += out.as_slice()[0];
    s.solve_mass(x, out);
    sum += out.as_slice()[0];
    sum + s.energy(x, x) + s.kinetic_energy(x) + s.potential_energy(x)
}
use vibration::system::Coordinates;

#[test]
fn hot_paths_do_not_allocate() {
    // The counter sees allocations (so a zero below means something).
    assert_eq!(
        allocations_during(|| drop(std::hint::black_box(vec![1u8]))),
        1
    );
    let systems = [
        MassSpringDamper::new(2.0, 0.0, 8.0).unwrap(),
        MassSpringDamper::new(2.0, 0.4, 8.0).unwrap(),
        MassSpringDamper::new(2.0, 8.0, 8.0).unwrap(),
        MassSpringDamper::new(2.0, 400.0, 8.0).unwrap(),
    ];
    let ts: Vec<f64> = (0..2000).map(|i| i as f64 * 0.01).collect();
    let table = Sampled::uniform(0.0, 0.5, vec![0.0, 1.0, -1.0, 0.5]).unwrap();
    for s in &systems {
        let free = s.free_response(0.1, -0.2).unwrap();
        let harm = s
            .harmonic_response(Harmonic::new(3.0, 2.5, 0.3).unwrap(), 0.1, 0.0)
            .unwrap();
        let step = s.step_response(Step::new(1.0, 0.5).unwrap()).unwrap();
        let imp = s.impulse_response(1.0, 0.0).unwrap();
        let mut sum = 0.0;
        let n = allocations_during(|| {
            for &t in &ts {
                sum += free.at(t).unwrap().x;
                sum += harm.at(t).unwrap().x + harm.steady_state(t).unwrap().v;
                sum += harm.transient(t).unwrap().a;
                sum += step.at(t).unwrap().x + imp.at(t).unwrap().v;
                let mut a = 0.0;
                s.acceleration(&0.1, &t, &table.force(t), &mut a);
                sum += a + s.energy(&t, &0.5);
            }
        });
        assert_eq!(n, 0, "allocations in the scalar hot path of {s:?}");
        assert!(sum.is_finite());
    }

    let n = 50;
    let k = DMatrix::from_fn(n, n, |i, j| match i.abs_diff(j) {
        0 => 2.0,
        1 => -1.0,
        _ => 0.0,
    });
    let sys = MdofSystem::new(DMatrix::identity(n, n), &k * 0.01, k).unwrap();
    let (x, v, f) = (
        DVector::from_element(n, 0.1),
        DVector::from_element(n, -0.1),
        DVector::from_element(n, 1.0),
    );
    let mut a = DVector::<f64>::zeros(n);
    let count = allocations_during(|| {
        for _ in 0..100 {
            sys.acceleration(&x, &v, &f, &mut a);
        }
    });
    assert_eq!(count, 0, "allocations in MdofSystem::acceleration");
    assert!(a.iter().all(|x: &f64| x.is_finite()));

    // Operators and energies: MdofSystem (dense and Rayleigh), the quarter car, SDOF.
    let rayleigh = sys.clone().with_rayleigh_damping(0.1, 0.01).unwrap();
    let car = QuarterCar::new(QuarterCarParameters {
        sprung_mass: 300.0,
        unsprung_mass: 40.0,
        suspension_stiffness: 2e4,
        suspension_damping: 1.5e3,
        tyre_stiffness: 2e5,
        tyre_damping: 10.0,
    })
    .unwrap();
    let sdof = MassSpringDamper::new(2.0, 0.4, 8.0).unwrap();
    // A wrapper of an MdofSystem (the structures' models forward every operator).
    let building = vibration::structures::ShearBuilding::uniform(
        n,
        1e3,
        2e6,
        vibration::structures::BuildingDamping::Rayleigh {
            alpha: 0.1,
            beta: 1e-3,
        },
    )
    .unwrap();
    let quake = Influence::ground_acceleration(&sys, &vec![1.0; n], table.clone()).unwrap();
    let tip = AtDof::new(n, n - 1, Harmonic::cosine(1.0, 3.0).unwrap()).unwrap();
    let loads = quake.plus(tip);
    let bump = RoadInput::new(&car, Bump::half_sine(0.1, 0.5, 5.0).unwrap());
    let rough = RoadInput::new(
        &car,
        SampledRoad::uniform(0.0, 0.01, vec![0.0, 0.01, -0.005, 0.0]).unwrap(),
    );
    let mut out = DVector::zeros(n);
    let (mut f2, mut out2) = (Vector2::zeros(), Vector2::zeros());
    let mut fd = DVector::zeros(n);
    let mut sum = 0.0;
    let count = allocations_during(|| {
        for i in 0..100 {
            let t = i as f64 * 0.003;
            sum += operators(&sys, &x, &mut out) + operators(&rayleigh, &v, &mut out);
            sum += operators(&building, &x, &mut out);
            let _ = building.damping_structure();
            sum += operators(&car, &Vector2::new(0.01, t), &mut out2);
            let mut o = 0.0;
            sum += operators(&sdof, &t, &mut o);
            loads.write(t, fd.as_mut_slice());
            sum += fd[0] + fd[n - 1];
            bump.write(t, f2.as_mut_slice());
            rough.add_to(t, f2.as_mut_slice());
            sum += f2[1];
            sum += loads.next_discontinuity(t).unwrap_or(0.0);
            sum += bump.next_discontinuity(t).unwrap_or(0.0);
            let _ = sys.damping_structure();
            let _ = car.damping_structure();
        }
    });
    assert_eq!(count, 0, "allocations in the operators, energies or loads");
    assert!(sum.is_finite());

    // The integrators: a run allocates its workspace (and the implicit methods their
    // factor) once; the count does not grow with the number of steps.
    // Every method of the list, the adaptive pairs too.
    use vibration::integrate::{Control, Method, Output, Simulation, Solver};
    fn per_run<D, S>(sim: &mut Simulation<'_, f64, D>, m: &S, steps: usize) -> usize
    where
        D: vibration::integrate::Dynamics<f64>,
        S: Solver<f64, D>,
    {
        allocations_during(|| {
            let mut stop = |s: &vibration::integrate::State<f64, D::Coords>| match s.t
                >= steps as f64 * 1e-4 - 1e-9
            {
                true => Control::Stop,
                false => Control::Continue,
            };
            sim.run(m, Output::observe(&mut stop)).unwrap();
        })
    }
    let mut chain_sim = Simulation::new(&rayleigh, &loads).span(0.0, 1.0).unwrap();
    let mut car_sim = Simulation::new(&car, &bump).span(0.0, 1.0).unwrap();
    let mut sdof_sim = Simulation::new(&sdof, &table).span(0.0, 1.0).unwrap();
    let undamped = MassSpringDamper::new(1.0, 0.0, 4.0).unwrap();
    let mut verlet_sim = Simulation::new(&undamped, &table).span(0.0, 1.0).unwrap();
    for m in Method::<f64>::all(1e-4, 1e-6, 1e-6).unwrap() {
        if m.name() != "velocity Verlet" {
            let (few, many) = (
                per_run(&mut chain_sim, &m, 10),
                per_run(&mut chain_sim, &m, 1000),
            );
            assert_eq!(
                few, many,
                "{m:?} on MdofSystem: allocations grow with the steps"
            );
            // (Explicit Euler is refused on the quarter car: the check takes the wheel
            // hop's frequency with the body mode's damping rate, a conservative box.)
            if m.name() != "explicit Euler" {
                let (few, many) = (
                    per_run(&mut car_sim, &m, 10),
                    per_run(&mut car_sim, &m, 1000),
                );
                assert_eq!(few, many, "{m:?} on QuarterCar");
            }
            let (few, many) = (
                per_run(&mut sdof_sim, &m, 10),
                per_run(&mut sdof_sim, &m, 1000),
            );
            assert_eq!(few, many, "{m:?} on MassSpringDamper");
        }
        // (Explicit Euler is refused on an undamped system: unstable at every step.)
        if m.name() == "explicit Euler" {
            continue;
        }
        let (few, many) = (
            per_run(&mut verlet_sim, &m, 10),
            per_run(&mut verlet_sim, &m, 1000),
        );
        assert_eq!(few, many, "{m:?} on an undamped MassSpringDamper");
    }
    // Exact stepping on a grid of output times: each output between steps is an exact
    // partial step with its own (stack) transition; the count does not grow with the
    // number of output times (long harmonic-hold steps use the quarter-period sample).
    use vibration::integrate::StateTransition;
    let harmonic = Harmonic::new(1.0, 3.0, 0.2).unwrap();
    let mut grid_sim = Simulation::new(&sdof, &harmonic).span(0.0, 3.0).unwrap();
    for (m, h) in [
        (StateTransition::zero_order_hold(), 0.1),
        (StateTransition::first_order_hold(), 0.1),
        (StateTransition::harmonic_hold(3.0).unwrap(), 0.1),
        (StateTransition::harmonic_hold(3.0).unwrap(), 0.6),
    ] {
        let grid = |k: usize| -> Vec<f64> { (1..=k).map(|i| i as f64 * 2.99 / k as f64).collect() };
        let (few, many) = (grid(10), grid(1000));
        let mut count = |times: &[f64]| {
            allocations_during(|| {
                let r = grid_sim.run(&m.with_step(h), Output::at(times)).unwrap();
                assert_eq!(r.len(), times.len());
            })
        };
        let (a, b) = (count(&few), count(&many));
        assert_eq!(a, b, "{m:?}, h = {h}: run_on_grid");
    }
    // Exact stepping in modal coordinates (the Rayleigh-damped chain): the steps, the
    // shortened last step and the partial steps between them reuse the run's modes and
    // buffers: six times the steps allocate nothing more, and each output time only the
    // three vectors (x, v, a) the trajectory stores for it.
    for m in [
        StateTransition::zero_order_hold(),
        StateTransition::harmonic_hold(3.0).unwrap(),
    ] {
        let runs = |t1: f64, k: usize| {
            let times: Vec<f64> = (1..=k).map(|i| i as f64 * t1 / (k + 1) as f64).collect();
            let mut sim = Simulation::new(&rayleigh, &loads).span(0.0, t1).unwrap();
            allocations_during(|| {
                let r = sim.run(&m.with_step(0.07), Output::at(&times)).unwrap();
                assert_eq!(r.len(), k);
            })
        };
        let (few, many) = (runs(0.5, 10), runs(0.5, 100));
        assert_eq!(few, runs(3.0, 10), "{m:?}: steps in modal coordinates");
        assert_eq!(many, runs(3.0, 100), "{m:?}: steps in modal coordinates");
        assert_eq!(
            many - few,
            3 * 90,
            "{m:?}: partial steps in modal coordinates"
        );
    }
    // Dormand–Prince: an adaptive run to one output time allocates the same over 0.5 s
    // as over 3 s (six times the steps).
    use vibration::integrate::DormandPrince54;
    let dp = DormandPrince54::new(1e-9, 1e-9).unwrap();
    let adaptive = |t1: f64| {
        let mut chain_sim = Simulation::new(&rayleigh, &loads).span(0.0, t1).unwrap();
        let mut car_sim = Simulation::new(&car, &bump).span(0.0, t1).unwrap();
        let a = allocations_during(|| {
            let r = chain_sim.run(&dp, Output::at(&[t1])).unwrap();
            assert!(r.stats().steps > 5);
        });
        let b = allocations_during(|| {
            car_sim.run(&dp, Output::at(&[t1])).unwrap();
        });
        (a, b)
    };
    assert_eq!(
        adaptive(0.5),
        adaptive(3.0),
        "Dormand–Prince allocations grow with the steps"
    );
}
