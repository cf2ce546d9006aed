#![allow(clippy::needless_range_loop)]
//! The plane finite-element assembly (`FrameModel`) against the other builders, closed
//! forms, invariances and its typed errors.

use vibration::modal::Modes;
use vibration::structures::{
    Beam, BeamProperties, BeamSupport, BuildingDamping, Direction, Dof, FrameModel, MassMatrix,
    Section, ShearBuilding,
};
use vibration::system::DampingStructure;
use vibration::{Real, SecondOrderSystem, VibrationError};

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

fn omega<S: SecondOrderSystem<f64>>(s: &S) -> Vec<f64> {
    s.natural_frequencies()
        .unwrap()
        .iter()
        .map(|w| w.value())
        .collect()
}

/// The steel column and beam sections of the frame tests and `tools/frame_reference.py`
/// (the beams carry 1000 kg/m of slab).
fn steel() -> (Section<f64>, Section<f64>) {
    let column = Section {
        youngs_modulus: 2e11,
        area: 1.2e-2,
        inertia: 2e-4,
        mass_per_length: 94.2,
    };
    let beam = Section {
        youngs_modulus: 2e11,
        area: 8e-3,
        inertia: 3e-4,
        mass_per_length: 1062.8,
    };
    (column, beam)
}

/// A cantilever of `parts` frame elements from the origin along the angle `alpha`.
fn cantilever<T: Real>(alpha: f64, parts: usize, mass: MassMatrix) -> FrameModel<T> {
    let s = Section {
        youngs_modulus: T::lit(2e11),
        area: T::lit(1e-2),
        inertia: T::lit(1e-4),
        mass_per_length: T::lit(78.5),
    };
    let mut m = FrameModel::new();
    let base = m.node(T::zero(), T::zero()).unwrap();
    let (x, y) = (3.0 * alpha.cos(), 3.0 * alpha.sin());
    let tip = m.node(T::lit(x), T::lit(y)).unwrap();
    m.fix(base, &Dof::ALL).unwrap();
    m.frame_subdivided(base, tip, s, mass, parts).unwrap();
    m
}

/// A line of beam elements is the `Beam` builder: the same matrices entry by entry (to
/// one rounding of each element sum) and the same frequencies (1e-12), for each support.
#[test]
fn beam_elements_are_the_beam_builder() {
    let p = BeamProperties {
        length: 30.0,
        flexural_rigidity: 1.5e9,
        mass_per_length: 2e3,
    };
    for (support, fix_end) in [
        (
            BeamSupport::SimplySupported,
            [&[Dof::Uy][..], &[Dof::Uy][..]],
        ),
        (BeamSupport::Cantilever, [&Dof::ALL[..], &[][..]]),
        (BeamSupport::Clamped, [&Dof::ALL[..], &Dof::ALL[..]]),
    ] {
        let elements = 12;
        let beam = Beam::new(p, support, elements).unwrap();
        let mut m = FrameModel::new();
        let nodes: Vec<_> = (0..=elements)
            .map(|i| m.node(30.0 * i as f64 / elements as f64, 0.0).unwrap())
            .collect();
        for w in nodes.windows(2) {
            m.beam(w[0], w[1], 1.5e9, 2e3, MassMatrix::Consistent)
                .unwrap();
        }
        m.fix(nodes[0], fix_end[0]).unwrap();
        m.fix(nodes[elements], fix_end[1]).unwrap();
        let fe = m.assemble().unwrap();
        let n = beam.dof();
        assert_eq!(fe.system().dof(), n, "{support:?}");
        let (a, b) = (beam.system(), fe.system());
        for i in 0..n {
            for j in 0..n {
                for (x, y) in [
                    (a.mass()[(i, j)], b.mass()[(i, j)]),
                    (a.stiffness()[(i, j)], b.stiffness()[(i, j)]),
                ] {
                    assert!(
                        (x - y).abs() <= 4.0 * f64::EPSILON * x.abs(),
                        "{support:?} ({i}, {j}): {x} vs {y}"
                    );
                }
            }
        }
        for (x, y) in omega(&beam).iter().zip(omega(&fe)) {
            assert!(rel(y, *x) < 1e-12, "{support:?}: {x} vs {y}");
        }
    }
}

/// A frame element's matrices are rotated to the global axes: the same cantilever
/// along 0°, 37°, 90° and 200° has the same frequencies (to 1e-11: the rotated entries
/// carry a rounding of `c` and `s` each, amplified by the ratio of axial to bending
/// stiffness, about 1e5·ε), in f64 and f32 (to 2e-3, the same ratio times ε₃₂), for
/// consistent and lumped mass.
#[test]
fn frequencies_do_not_depend_on_the_members_direction() {
    for mass in [MassMatrix::Consistent, MassMatrix::Lumped] {
        let reference = omega(&cantilever::<f64>(0.0, 6, mass).assemble().unwrap());
        assert_eq!(reference.len(), 18);
        for alpha in [37f64, 90.0, 200.0] {
            let w = omega(
                &cantilever::<f64>(alpha.to_radians(), 6, mass)
                    .assemble()
                    .unwrap(),
            );
            for j in 0..18 {
                assert!(
                    rel(w[j], reference[j]) < 1e-11,
                    "{mass:?} {alpha}° ω_{j}: {} vs {}",
                    w[j],
                    reference[j]
                );
            }
            let w32 = cantilever::<f32>(alpha.to_radians(), 6, mass)
                .assemble()
                .unwrap()
                .natural_frequencies()
                .unwrap();
            for j in 0..6 {
                let e = rel(w32[j].value() as f64, reference[j]);
                assert!(e < 2e-3, "f32 {mass:?} {alpha}° ω_{j}: rel {e:e}");
            }
        }
    }
}

/// The cantilever's bending frequencies converge from above to the continuous beam's
/// `(βⱼL)² √(EI/(ρA L⁴))` with the mesh, as `O(ℓ⁴)` for the consistent mass (16 and 32
/// elements: the error of mode 1 drops by 14–18×), and its first axial mode to
/// `(π/2) √(E/ρ)/L` as `O(ℓ²)`; the lumped mass converges from below in bending.
#[test]
fn a_cantilever_converges_to_the_continuous_beam() {
    let (ei, rho_a, l): (f64, f64, f64) = (2e11 * 1e-4, 78.5, 3.0);
    let scale = (ei / (rho_a * l.powi(4))).sqrt();
    let beta1 = BeamSupport::Cantilever.beta_l::<f64>(1).unwrap();
    let exact1 = beta1 * beta1 * scale;
    let axial = std::f64::consts::FRAC_PI_2 * (2e11 * 1e-2 / rho_a).sqrt() / l;
    let first = |parts: usize, mass: MassMatrix| {
        omega(&cantilever::<f64>(0.0, parts, mass).assemble().unwrap())
    };
    let (w16, w32) = (
        first(16, MassMatrix::Consistent),
        first(32, MassMatrix::Consistent),
    );
    let (e16, e32) = (w16[0] / exact1 - 1.0, w32[0] / exact1 - 1.0);
    assert!(e16 > 0.0 && e32 > 0.0, "{e16:e} {e32:e}");
    assert!((14.0..18.0).contains(&(e16 / e32)), "{e16:e} / {e32:e}");
    // The first axial mode: the frequency nearest the axial closed form.
    let nearest = |w: &[f64]| {
        w.iter()
            .copied()
            .min_by(|a, b| rel(*a, axial).total_cmp(&rel(*b, axial)))
            .unwrap()
    };
    let (a16, a32) = (nearest(&w16) / axial - 1.0, nearest(&w32) / axial - 1.0);
    assert!(
        a16 > 0.0 && a32 > 0.0 && (3.5..4.5).contains(&(a16 / a32)),
        "{a16:e} {a32:e}"
    );
    let lumped = first(32, MassMatrix::Lumped);
    assert!(
        lumped[0] < exact1 && exact1 / lumped[0] - 1.0 < 1e-3,
        "{} vs {exact1}",
        lumped[0]
    );
}

/// Storeys as springs and floors as point masses along x are the `ShearBuilding`
/// builder: the same frequencies (1e-13) and, with storey dashpots, the same damping
/// matrix; Rayleigh damping alone keeps its structure, with dashpots it is their sum.
#[test]
fn springs_and_masses_are_the_shear_building() {
    let (n, mass, k) = (6, 2e5, 2e8);
    let building = ShearBuilding::uniform(n, mass, k, BuildingDamping::None).unwrap();
    let mut m = FrameModel::new();
    let floors: Vec<_> = (0..n)
        .map(|i| m.node(0.0, 3.0 * (i + 1) as f64).unwrap())
        .collect();
    m.spring_to_ground(floors[0], Dof::Ux, k).unwrap();
    for i in 0..n {
        m.mass(floors[i], Dof::Ux, mass).unwrap();
        if i > 0 {
            m.spring(floors[i - 1], floors[i], Dof::Ux, k).unwrap();
        }
    }
    let fe = m.assemble().unwrap();
    assert_eq!(fe.system().dof(), n);
    for (x, y) in omega(&building).iter().zip(omega(&fe)) {
        assert!(rel(y, *x) < 1e-13, "{x} vs {y}");
    }
    let mut rayleigh = m.clone();
    rayleigh.rayleigh_damping(0.1, 1e-3).unwrap();
    let r = rayleigh.assemble().unwrap();
    assert_eq!(
        r.system().damping_structure(),
        DampingStructure::Rayleigh {
            alpha: 0.1,
            beta: 1e-3
        }
    );
    rayleigh.dashpot_to_ground(floors[0], Dof::Ux, 5e5).unwrap();
    let both = rayleigh.assemble().unwrap();
    assert_eq!(both.system().damping_structure(), DampingStructure::General);
    let c = both.system().damping();
    assert_eq!(c[(0, 0)], 5e5 + 0.1 * mass + 1e-3 * 2.0 * k);
    assert_eq!(c[(0, 1)], 1e-3 * -k);
}

/// The influence vector of a ground motion along x on a portal frame: the effective
/// masses of all modes sum to `ιᵀ M ι`, the mass that moves with the ground, to 1e-12.
#[test]
fn effective_masses_sum_to_the_moving_mass() {
    let (col, beam) = steel();
    let mut m = FrameModel::new();
    let (b0, b1) = (m.node(0.0, 0.0).unwrap(), m.node(6.0, 0.0).unwrap());
    let (t0, t1) = (m.node(0.0, 3.2).unwrap(), m.node(6.0, 3.2).unwrap());
    m.fix(b0, &Dof::ALL).unwrap();
    m.fix(b1, &Dof::ALL).unwrap();
    m.frame_subdivided(b0, t0, col, MassMatrix::Consistent, 4)
        .unwrap();
    m.frame_subdivided(b1, t1, col, MassMatrix::Consistent, 4)
        .unwrap();
    m.frame_subdivided(t0, t1, beam, MassMatrix::Consistent, 4)
        .unwrap();
    let fe = m.assemble().unwrap();
    let iota = fe.influence(Direction::X);
    let sys = fe.system();
    let mut mi = vec![0.0; iota.len()];
    sys.mass().mul_vec(&iota, &mut mi);
    let moving: f64 = iota.iter().zip(&mi).map(|(a, b)| a * b).sum();
    let modes = Modes::new(sys).unwrap();
    let total: f64 = modes.effective_mass(&iota).unwrap().iter().sum();
    assert!(rel(total, moving) < 1e-12, "{total} vs {moving}");
    // Beam mass 6 m × 1062.8 kg/m, plus the columns' above their base nodes.
    assert!(moving > 6.0 * 1062.8 && moving < 6.0 * 1062.8 + 2.0 * 3.2 * 94.2);
    assert!(
        fe.influence(Direction::Y)
            .iter()
            .zip(&iota)
            .all(|(y, x)| y * x == 0.0)
    );
}

/// A large frame is assembled sparse: 20 storeys × 6 bays, every member in 5 elements
/// (more than 3000 DOF) stores O(n) entries and steps in O(nnz) (a Newmark run).
#[test]
fn a_large_frame_is_stored_sparse() {
    use vibration::forcing::{AtDof, Step};
    use vibration::integrate::{Newmark, Output, Simulation};
    let (col, beam) = steel();
    let (storeys, bays) = (20, 6);
    let mut m = FrameModel::new();
    let grid: Vec<Vec<_>> = (0..=storeys)
        .map(|s| {
            (0..=bays)
                .map(|b| m.node(6.0 * b as f64, 3.2 * s as f64).unwrap())
                .collect()
        })
        .collect();
    for b in 0..=bays {
        m.fix(grid[0][b], &Dof::ALL).unwrap();
    }
    for s in 1..=storeys {
        for b in 0..=bays {
            m.frame_subdivided(grid[s - 1][b], grid[s][b], col, MassMatrix::Consistent, 5)
                .unwrap();
            if b > 0 {
                m.frame_subdivided(grid[s][b - 1], grid[s][b], beam, MassMatrix::Consistent, 5)
                    .unwrap();
            }
        }
    }
    m.rayleigh_damping(0.2, 1e-3).unwrap();
    let fe = m.assemble().unwrap();
    let n = fe.system().dof();
    assert!(n > 3000, "{n}");
    let stored = fe.system().stiffness().stored_entries();
    assert!(stored < 40 * n, "{stored} entries for {n} DOF");
    let top = fe.dof(grid[storeys][bays], Dof::Ux).unwrap();
    let push = AtDof::new(n, top, Step::constant(1e5).unwrap()).unwrap();
    let run = Simulation::new(fe.system(), &push)
        .span(0.0, 0.1)
        .unwrap()
        .run(
            &Newmark::average_acceleration().with_step(0.01),
            Output::end(),
        )
        .unwrap();
    assert!(run.last().unwrap().x[top] > 0.0);
}

/// Every constructor's typed errors.
#[test]
fn bad_models_are_typed_errors() {
    let s = Section {
        youngs_modulus: 2e11,
        area: 1e-2,
        inertia: 1e-4,
        mass_per_length: 78.5,
    };
    let mut m = FrameModel::<f64>::new();
    let (a, b) = (m.node(0.0, 0.0).unwrap(), m.node(1.0, 0.0).unwrap());
    let mut other = FrameModel::<f64>::new();
    for _ in 0..3 {
        other.node(0.0, 0.0).unwrap();
    }
    let foreign = other.node(5.0, 5.0).unwrap();
    assert!(matches!(
        m.node(f64::INFINITY, 0.0),
        Err(VibrationError::NonFinite { .. })
    ));
    assert!(matches!(
        m.frame(a, a, s, MassMatrix::Consistent),
        Err(VibrationError::NonPositive {
            name: "element length",
            ..
        })
    ));
    assert!(matches!(
        m.frame(a, foreign, s, MassMatrix::Consistent),
        Err(VibrationError::IndexOutOfRange { name: "node", .. })
    ));
    for bad in [
        Section {
            youngs_modulus: 0.0,
            ..s
        },
        Section { area: -1.0, ..s },
        Section {
            inertia: f64::NAN,
            ..s
        },
        Section {
            mass_per_length: -1.0,
            ..s
        },
    ] {
        assert!(
            m.frame(a, b, bad, MassMatrix::Consistent).is_err(),
            "{bad:?}"
        );
    }
    assert!(matches!(
        m.frame_subdivided(a, b, s, MassMatrix::Consistent, 0),
        Err(VibrationError::NonPositive { name: "parts", .. })
    ));
    assert!(matches!(
        m.spring(a, b, Dof::Ux, -1.0),
        Err(VibrationError::Negative { .. })
    ));
    assert!(matches!(
        m.mass(foreign, Dof::Ux, 1.0),
        Err(VibrationError::IndexOutOfRange { .. })
    ));
    assert!(matches!(
        m.rayleigh_damping(f64::NAN, 0.0),
        Err(VibrationError::NonFinite { .. })
    ));
    // Nothing reaches a DOF: empty.
    assert!(matches!(m.assemble(), Err(VibrationError::Empty { .. })));
    // A spring without mass: M is singular.
    m.spring_to_ground(a, Dof::Ux, 1.0).unwrap();
    assert!(matches!(
        m.assemble(),
        Err(VibrationError::NotPositiveDefinite { .. })
    ));
    // Everything fixed: empty.
    let mut fixed = FrameModel::<f64>::new();
    let (p, q) = (fixed.node(0.0, 0.0).unwrap(), fixed.node(0.0, 1.0).unwrap());
    fixed.frame(p, q, s, MassMatrix::Lumped).unwrap();
    fixed.fix(p, &Dof::ALL).unwrap();
    fixed.fix(q, &Dof::ALL).unwrap();
    assert!(matches!(
        fixed.assemble(),
        Err(VibrationError::Empty { .. })
    ));
}

/// The 3-storey, 2-bay steel frame of `tests/data/reference/frame_3x2_modes.json`
/// (columns on x = 0, 6, 12 m, floors every 3.2 m, each member in 4 frame elements,
/// consistent mass, fixed bases: 162 DOF), built as `tools/frame_reference.py` builds
/// it (exact decimal inputs in mpmath, `eigsy` at 40 digits; OpenSees'
/// `elasticBeamColumn -cMass` agrees with it to 3.6e-13, scipy's `eigh` to 2e-12): the
/// 10 lowest frequencies to 1e-13 relative (4.6e-14 here: the frame is graded,
/// λ_max/λ₁ ≈ 5.5e6, and the small path's compensated Rayleigh quotients keep the low
/// ones to a few ulps), and the effective mass fractions along x to 1e-12 absolute.
#[test]
fn a_three_storey_frame_against_mpmath_and_opensees() {
    let text = include_str!("../../data/reference/frame_3x2_modes.json");
    let data: serde_json::Value = serde_json::from_str(text).unwrap();
    let numbers = |key: &str| -> Vec<f64> {
        data[key]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| {
                x.as_str()
                    .map_or_else(|| x.as_f64().unwrap(), |s| s.parse().unwrap())
            })
            .collect()
    };
    let (reference, fractions) = (numbers("omega_rad_s"), numbers("effective_mass_fraction_x"));
    let (col, beam) = steel();
    let mut m = FrameModel::new();
    let grid: Vec<Vec<_>> = (0..=3)
        .map(|s| {
            (0..=2)
                .map(|b| m.node(6.0 * b as f64, 3.2 * s as f64).unwrap())
                .collect()
        })
        .collect();
    for b in 0..=2 {
        m.fix(grid[0][b], &Dof::ALL).unwrap();
    }
    for s in 1..=3 {
        for b in 0..=2 {
            m.frame_subdivided(grid[s - 1][b], grid[s][b], col, MassMatrix::Consistent, 4)
                .unwrap();
            if b > 0 {
                m.frame_subdivided(grid[s][b - 1], grid[s][b], beam, MassMatrix::Consistent, 4)
                    .unwrap();
            }
        }
    }
    let fe = m.assemble().unwrap();
    assert_eq!(fe.system().dof(), data["dof"].as_u64().unwrap() as usize);
    let modes = Modes::new(fe.system()).unwrap();
    let w = modes.frequencies();
    let mut worst = 0.0_f64;
    for j in 0..10 {
        worst = worst.max(rel(w[j].value(), reference[j]));
    }
    assert!(worst < 1e-13, "worst relative error {worst:e}");
    let got = modes
        .effective_mass_fraction(&fe.influence(Direction::X))
        .unwrap();
    for j in 0..10 {
        assert!(
            (got[j] - fractions[j]).abs() < 1e-12,
            "mode {j}: {} vs {}",
            got[j],
            fractions[j]
        );
    }
}
