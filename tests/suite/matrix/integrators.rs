//! The implicit integrators on every storage: one random system run three ways, whose
//! trajectories must agree to 1e-12 of their amplitude.
//!
//! - A: `MdofSystem::new` of the dense matrices, which stores the chain-like `K` (and a
//!   tridiagonal `M`) banded;
//! - B: the same system with its coordinates permuted and one spring of 1e-300 N/m
//!   between the first and last permuted coordinates, from `from_triplets` copies
//!   (sparse: the far entry defeats the band; reordered by reverse Cuthill–McKee);
//! - C: B's matrices dense, through `MdofSystem::new` (dense: the band is the whole
//!   matrix).
//!
//! The 1e-300 spring changes `K` by 1e-300 relative to entries of 1e2 to 1e3: nothing
//! at 1e-12. The runs differ otherwise only in the order of rounding of the products
//! and of the factorisations of well-conditioned effective matrices (`M + βh²K` with
//! `βh²‖K‖ ≤ 0.1 ‖M‖`-ish, κ below about 10), about n ε a step, carried by methods whose
//! amplification is at most 1: with n ≤ 15 and 200 steps, at most 200 · 15 · 10 ε ≈ 7e-12
//! if every rounding added in the same direction, and about √200 of one step's in
//! practice.

use crate::common::persisted;
use crate::matrix::random::Rng;
use nalgebra::{DMatrix, DVector};
use proptest::prelude::*;
use vibration::forcing::{Harmonic, Influence};
use vibration::integrate::{
    Esdirk43, Fixed, Forced, HhtAlpha, Newmark, Output, Simulation, Solver,
};
use vibration::matrix::{Storage, SymmetricMatrix};
use vibration::{MdofSystem, SecondOrderSystem};

type Load = Influence<f64, Harmonic<f64>>;

struct Model {
    m: DMatrix<f64>,
    c: DMatrix<f64>,
    k: DMatrix<f64>,
    x0: DVector<f64>,
    v0: DVector<f64>,
    load: Vec<f64>,
}

/// A chain of masses (diagonal or tridiagonal `M`), springs to the next and (sometimes)
/// the second-next mass and one to the ground, damping zero, Rayleigh or a second
/// network of dashpots.
fn model(n: usize, rng: &mut Rng) -> Model {
    let mut m = DMatrix::zeros(n, n);
    let coupled = rng.chance(0.5);
    for i in 0..n {
        m[(i, i)] = 1.0 + rng.unit();
        if coupled && i > 0 {
            let v = 0.2 * rng.sym();
            m[(i, i - 1)] = v;
            m[(i - 1, i)] = v;
        }
    }
    let network = |rng: &mut Rng, lo: f64, hi: f64| {
        let mut k = DMatrix::zeros(n, n);
        let spring = |k: &mut DMatrix<f64>, i: usize, j: usize, s: f64| {
            k[(i, i)] += s;
            k[(j, j)] += s;
            k[(i, j)] -= s;
            k[(j, i)] -= s;
        };
        k[(0, 0)] += lo + (hi - lo) * rng.unit();
        for i in 1..n {
            spring(&mut k, i, i - 1, lo + (hi - lo) * rng.unit());
            if i > 1 && rng.chance(0.3) {
                spring(&mut k, i, i - 2, lo + (hi - lo) * rng.unit());
            }
        }
        k
    };
    let k = network(rng, 1e2, 1e3);
    let c = match rng.below(3) {
        0 => DMatrix::zeros(n, n),
        1 => &m * 0.1 + &k * 1e-3,
        _ => network(rng, 0.1, 2.0),
    };
    let v = |rng: &mut Rng| DVector::from_fn(n, |_, _| 1e-2 * rng.sym());
    Model {
        x0: v(rng),
        v0: v(rng),
        load: (0..n).map(|_| rng.sym()).collect(),
        m,
        c,
        k,
    }
}

/// `a` with its coordinates renumbered: `p[old] = new`.
fn permute(a: &DMatrix<f64>, p: &[usize]) -> DMatrix<f64> {
    let n = a.nrows();
    let mut b = DMatrix::zeros(n, n);
    for i in 0..n {
        for j in 0..n {
            b[(p[i], p[j])] = a[(i, j)];
        }
    }
    b
}

fn permute_vec(v: &[f64], p: &[usize]) -> Vec<f64> {
    let mut w = vec![0.0; v.len()];
    for (i, &x) in v.iter().enumerate() {
        w[p[i]] = x;
    }
    w
}

fn triplets(a: &DMatrix<f64>) -> SymmetricMatrix<f64> {
    let n = a.nrows();
    let mut t = Vec::new();
    for j in 0..n {
        for i in 0..n {
            if a[(i, j)] != 0.0 {
                t.push((i, j, a[(i, j)]));
            }
        }
    }
    SymmetricMatrix::from_triplets(n, &t).unwrap()
}

/// The displacements of `sys` under `load` from `(x0, v0)` over 2 s.
fn run<S: for<'a> Solver<f64, Forced<'a, f64, MdofSystem<f64>, Load>>>(
    sys: &MdofSystem<f64>,
    x0: &DVector<f64>,
    v0: &DVector<f64>,
    load: &Load,
    method: &S,
    output: Output<'_, f64, DVector<f64>>,
) -> (Vec<f64>, Vec<DVector<f64>>) {
    let mut sim = Simulation::new(sys, load)
        .initial(x0.clone(), v0.clone())
        .span(0.0, 2.0)
        .unwrap();
    let traj = sim.run(method, output).unwrap();
    (traj.times().to_vec(), traj.displacements().to_vec())
}

fn agree(n: usize, seed: u64) -> Result<(), TestCaseError> {
    let mut rng = Rng::new(seed);
    let md = model(n, &mut rng);
    let p = rng.permutation(n);
    let (mp, cp, mut kp) = (permute(&md.m, &p), permute(&md.c, &p), permute(&md.k, &p));
    let tiny = 1e-300;
    kp[(n - 1, 0)] -= tiny;
    kp[(0, n - 1)] -= tiny;
    kp[(0, 0)] += tiny;
    kp[(n - 1, n - 1)] += tiny;

    let a = MdofSystem::new(md.m.clone(), md.c.clone(), md.k.clone()).unwrap();
    prop_assert!(
        matches!(a.stiffness().storage(), Storage::Banded { .. }),
        "{:?}",
        a.stiffness().storage()
    );
    let b = MdofSystem::from_symmetric(triplets(&mp), triplets(&cp), triplets(&kp)).unwrap();
    prop_assert!(
        matches!(b.stiffness().storage(), Storage::Sparse { .. }),
        "{:?}",
        b.stiffness().storage()
    );
    let c = MdofSystem::new(mp.clone(), cp.clone(), kp.clone()).unwrap();
    prop_assert_eq!(c.stiffness().storage(), Storage::Dense);
    prop_assert_eq!(b.dof(), n);

    let omega = 1.0 + 20.0 * rng.unit();
    let load_a = Influence::new(md.load.clone(), Harmonic::cosine(1.0, omega).unwrap()).unwrap();
    let load_p = Influence::new(
        permute_vec(&md.load, &p),
        Harmonic::cosine(1.0, omega).unwrap(),
    )
    .unwrap();
    let (x0p, v0p) = (
        DVector::from_vec(permute_vec(md.x0.as_slice(), &p)),
        DVector::from_vec(permute_vec(md.v0.as_slice(), &p)),
    );

    let h = 0.01;
    let grid: Vec<f64> = (0..=100).map(|i| 0.02 * i as f64).collect();
    let esdirk = Esdirk43::new(1e-8, 1e-10).unwrap();
    let newmark = Fixed::new(Newmark::average_acceleration(), h);
    let hht = Fixed::new(HhtAlpha::new(-0.1).unwrap(), h);
    type Runs = (Vec<f64>, Vec<DVector<f64>>);
    let all =
        |sys: &MdofSystem<f64>, x0: &DVector<f64>, v0: &DVector<f64>, l: &Load| -> [Runs; 3] {
            [
                run(sys, x0, v0, l, &newmark, Output::steps()),
                run(sys, x0, v0, l, &hht, Output::steps()),
                run(sys, x0, v0, l, &esdirk, Output::at(&grid)),
            ]
        };
    let ra = all(&a, &md.x0, &md.v0, &load_a);
    for (name, sys) in [("sparse", &b), ("dense", &c)] {
        let rb = all(sys, &x0p, &v0p, &load_p);
        for (method, (ta, xa), (tb, xb)) in [
            ("Newmark", &ra[0], &rb[0]),
            ("HHT-α", &ra[1], &rb[1]),
            ("Esdirk43", &ra[2], &rb[2]),
        ] {
            prop_assert_eq!(ta.len(), tb.len());
            let amplitude = xa.iter().map(|x| x.amax()).fold(0.0, f64::max);
            let mut worst: f64 = 0.0;
            for ((t1, x1), (t2, x2)) in ta.iter().zip(xa).zip(tb.iter().zip(xb)) {
                prop_assert!((t1 - t2).abs() <= 1e-12 * t1.abs().max(1.0));
                for i in 0..n {
                    worst = worst.max((x1[i] - x2[p[i]]).abs());
                }
            }
            prop_assert!(
                worst <= 1e-12 * amplitude,
                "{method} on the {name} copy, n {n}: {:e} of the amplitude",
                worst / amplitude
            );
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(persisted(ProptestConfig::with_cases(6)))]

    #[test]
    fn newmark_hht_and_esdirk_agree_across_storages(n in 6..=15usize, seed in any::<u64>()) {
        agree(n, seed)?;
    }
}
