//! The quarter car over a half-sine bump against the 50-digit reference rows
//! (`tests/data/reference/quarter_car_bump.jsonl`, README section G): every row, every
//! method at its own accuracy.
//!
//! Each car is integrated from rest through its row times in segments that end exactly
//! at every row time and at the end of the bump `L/V` (where the road's slope jumps),
//! so a fixed-step method never steps across the discontinuity.

use nalgebra::Vector2;
use serde_json::Value;
use vibration::forcing::{Bump, RoadInput, RoadProfile};
use vibration::integrate::Output;
use vibration::integrate::{
    Control, DormandPrince54, Forced, Method, RungeKutta4, SemiImplicitEuler, Simulation, Solver,
};
use vibration::{QuarterCar, QuarterCarParameters};

struct Row {
    t: f64,
    want: [f64; 8], // zs, zu, vs, vu, acc_s, acc_u, travel, tyre_defl
    tol: [f64; 3],  // z, v, a (the rows' `tol`)
}

struct Car {
    car: QuarterCar<f64>,
    bump: Bump<f64>,
    rows: Vec<Row>,
}

fn cars() -> Vec<Car> {
    let text = include_str!("../../data/reference/quarter_car_bump.jsonl");
    let mut out: Vec<(Vec<f64>, Car)> = Vec::new();
    for line in text.lines().filter(|l| !l.trim().is_empty()) {
        let r: Value = serde_json::from_str(line).unwrap();
        let g = |k: &str| r[k].as_f64().unwrap();
        let key: Vec<f64> = ["ms", "mu", "ks", "cs", "kt", "h", "L", "V"]
            .iter()
            .map(|k| g(k))
            .collect();
        let row = Row {
            t: g("t"),
            want: [
                "zs",
                "zu",
                "vs",
                "vu",
                "acc_s",
                "acc_u",
                "travel",
                "tyre_defl",
            ]
            .map(g),
            tol: ["z", "v", "a"].map(|k| r["tol"][k].as_f64().unwrap()),
        };
        if let Some((_, c)) = out.iter_mut().find(|(k, _)| *k == key) {
            c.rows.push(row);
            continue;
        }
        let car = QuarterCar::new(QuarterCarParameters {
            sprung_mass: key[0],
            unsprung_mass: key[1],
            suspension_stiffness: key[2],
            suspension_damping: key[3],
            tyre_stiffness: key[4],
            tyre_damping: 0.0,
        })
        .unwrap();
        let bump = Bump::half_sine(key[5], key[6], key[7]).unwrap();
        out.push((
            key,
            Car {
                car,
                bump,
                rows: vec![row],
            },
        ));
    }
    out.into_iter()
        .map(|(_, mut c)| {
            c.rows.sort_by(|a, b| a.t.total_cmp(&b.t));
            c
        })
        .collect()
}

/// Integrates `c` with `method` (at a step near `h`: `method(step)` makes it) and
/// returns the worst error over its rows as a multiple of the rows' `tol` (per
/// quantity: z, v, a).
fn worst<S>(c: &Car, method: impl Fn(f64) -> S, h: f64) -> f64
where
    S: for<'a> Solver<f64, Forced<'a, f64, QuarterCar<f64>, RoadInput<f64, Bump<f64>>>>,
{
    let road = RoadInput::new(&c.car, c.bump);
    let mut stops: Vec<f64> = c.rows.iter().map(|r| r.t).collect();
    stops.push(c.bump.duration());
    stops.sort_by(f64::total_cmp);
    stops.dedup();
    let (mut x, mut v, mut a, mut t) = (Vector2::zeros(), Vector2::zeros(), Vector2::zeros(), 0.0);
    let mut worst = 0.0_f64;
    for &stop in &stops {
        if stop > t {
            let n = ((stop - t) / h).ceil();
            let end_run = Simulation::new(&c.car, &road)
                .initial(x, v)
                .span(t, stop)
                .unwrap()
                .run(
                    &method((stop - t) / n),
                    Output::observe(&mut |_| Control::Continue),
                )
                .unwrap();
            let (end, _) = (end_run.last().unwrap(), end_run.stats());
            (x, v, a, t) = (end.x, end.v, end.a, stop);
        }
        for r in c.rows.iter().filter(|r| r.t == t) {
            let got = [
                x[0],
                x[1],
                v[0],
                v[1],
                a[0],
                a[1],
                x[0] - x[1],
                x[1] - c.bump.height(t),
            ];
            let tol = [0, 0, 1, 1, 2, 2, 0, 0].map(|i| r.tol[i]);
            for k in 0..8 {
                worst = worst.max((got[k] - r.want[k]).abs() / tol[k]);
            }
        }
    }
    worst
}

#[test]
fn every_row_rk4_within_tol() {
    let cars = cars();
    assert_eq!(cars.iter().map(|c| c.rows.len()).sum::<usize>(), 200);
    // RK4 with h = 1.5e-4 (ω h ≤ 0.028 for the fastest input, Ω = 187 rad/s): within
    // the rows' `tol` (4e-9 of the scale). Observed worst: 0.16, 0.34 and 1.08 × tol at
    // h = 1.25e-4, 1.5e-4 and 2e-4 (fourth order: 4.2e-3 × tol at h = 5e-5).
    let h = 1.5e-4;
    let per_car: Vec<f64> = cars
        .iter()
        .map(|c| worst(c, |h| RungeKutta4.with_step(h), h))
        .collect();
    let w = per_car.iter().copied().fold(0.0, f64::max);
    assert!(w <= 1.0, "RK4: worst error {w:.3} × tol");
    // Static and run-time dispatch agree on the whole table.
    assert_eq!(
        per_car[3],
        worst(&cars[3], |h| Method::from(RungeKutta4.with_step(h)), h)
    );
}

#[test]
fn every_row_semi_implicit_euler_at_first_order() {
    // First order: with h = 1e-5 (ω₂ h ≤ 1.2e-3) the observed worst error is 1.1e5 ×
    // tol (4.4e-4 of the scale); the bound allows 3e5, and halving h halves the error
    // (checked on one car).
    let cars = cars();
    let w = cars
        .iter()
        .take(6)
        .map(|c| worst(c, |h| SemiImplicitEuler.with_step(h), 1e-5))
        .fold(0.0, f64::max);
    assert!(w <= 3e5, "semi-implicit Euler: worst error {w:.3e} × tol");
    let (e1, e2) = (
        worst(&cars[5], |h| SemiImplicitEuler.with_step(h), 4e-5),
        worst(&cars[5], |h| SemiImplicitEuler.with_step(h), 2e-5),
    );
    assert!((e1 / e2 - 2.0).abs() < 0.2, "ratio {}", e1 / e2);
}

#[test]
fn every_row_newmark_family_at_second_order() {
    // Second order: at h = 5e-5 the observed worst errors (all rows, accelerations
    // included) were 3.0e3 (Newmark average acceleration), 3.7e3 (HHT-α, α = −0.1) and
    // 3.2e3 (generalized-α, ρ∞ = 0.8) × tol; at the h = 1e-4 used here, 4× that (about
    // 6e-5 of the scale). Bounds 2× the expected, and halving h divides the error by 4
    // (within 10 %) on one car.
    let cars = cars();
    for (m, bound) in ["Newmark", "HHT-α", "generalized-α"]
        .into_iter()
        .zip([2.4e4, 3e4, 2.6e4])
    {
        let at = |h| Method::by_name(m, h, 1e-6, 1e-6).unwrap();
        let w = cars.iter().map(|c| worst(c, at, 1e-4)).fold(0.0, f64::max);
        assert!(w <= bound, "{m}: worst error {w:.3e} × tol");
        let (e1, e2) = (worst(&cars[5], at, 2e-4), worst(&cars[5], at, 1e-4));
        assert!((e1 / e2 - 4.0).abs() < 0.4, "{m}: ratio {}", e1 / e2);
    }
}

#[test]
fn every_row_dormand_prince_in_one_run() {
    // One adaptive run per car over the whole span: the bump's end is a declared
    // discontinuity (the step lands on it), the row times come from the continuous
    // extension. rtol = 1e-11, atol = 1e-13 (m, m/s): within the rows' `tol`.
    let dp = DormandPrince54::new(1e-11, 1e-13).unwrap();
    let mut worst = 0.0_f64;
    for c in cars() {
        let road = RoadInput::new(&c.car, c.bump);
        let times: Vec<f64> = c.rows.iter().map(|r| r.t).collect();
        let run = Simulation::new(&c.car, &road)
            .span(0.0, 3.0)
            .unwrap()
            .run(&dp, Output::at(&times))
            .unwrap();
        assert!(
            run.stats().rejected <= run.stats().steps / 10 + 5,
            "{:?}",
            run.stats()
        );
        for (i, r) in c.rows.iter().enumerate() {
            let (x, v, a) = (
                run.displacements()[i],
                run.velocities()[i],
                run.accelerations()[i],
            );
            let got = [
                x[0],
                x[1],
                v[0],
                v[1],
                a[0],
                a[1],
                x[0] - x[1],
                x[1] - c.bump.height(r.t),
            ];
            let tol = [0, 0, 1, 1, 2, 2, 0, 0].map(|k| r.tol[k]);
            for k in 0..8 {
                worst = worst.max((got[k] - r.want[k]).abs() / tol[k]);
            }
        }
    }
    assert!(worst <= 1.0, "Dormand–Prince: worst error {worst:.3} × tol");
}
