#![allow(clippy::needless_range_loop)]
#![allow(clippy::excessive_precision)]
//! Graded chains against mpmath: `tools/eigen_reference.py` draws the masses and
//! springs (printed here with `repr`, so exactly the f64 it used) and computes ω from
//! the tridiagonal `M^{−½} K M^{−½}` of the exact entries by `mpmath.eigsy` at 80 digits
//! (printed to 25).
use super::{chain, omega, rel};
use vibration::SecondOrderSystem;
use vibration::modal::Modes;
use vibration::structures::{BuildingDamping, ShearBuilding, Storey};

struct Case {
    m: &'static [f64],
    k: &'static [f64],
    w: &'static [f64],
}

const CASES: [Case; 5] = [
    Case {
        m: &[
            0.005104802268488711,
            0.3322211522072247,
            51.26887231515857,
            3.1964538668227536,
            131.2967081724512,
            0.349761242826879,
            0.016320398670017656,
            0.4047586986590911,
        ],
        k: &[
            6.365738776303467e-06,
            2.40691676517523e-11,
            1000000.0,
            11763.759700571412,
            1e-12,
            0.017640933840445,
            1.140728256964214e-06,
            2.0291796697192e-10,
        ],
        w: &[
            8.523478080865304223806602e-8,
            6.766034965654553409291724e-7,
            2.242281225117448173747782e-5,
            8.361366642227577449962864e-3,
            3.531309357414520200050217e-2,
            2.248881744894057398628787e-1,
            6.251580872152007127290777e+1,
            1.740560148709925244293695e+3,
        ],
    },
    Case {
        m: &[
            252.74363703790607,
            1.230754133207515,
            0.07197843622960615,
            13.499063679937041,
            0.0028419424071179232,
            182.91087617812164,
            8.054608021985008,
            0.03622444297655776,
            0.30241101109441737,
            3.0455171604766633,
        ],
        k: &[
            1e-12,
            0.00020770413179735188,
            0.033060374526869864,
            0.00037803802511084675,
            3.230775872020353e-07,
            3.8144749075776444e-11,
            1000000.0,
            0.2896360722722229,
            0.056681694502002854,
            1.982650369886973e-05,
        ],
        w: &[
            4.642104824536315668609309e-8,
            5.834233438181859779133852e-7,
            2.571175586043255769011767e-3,
            3.170413454878980046755797e-3,
            1.066396553361409386143683e-2,
            2.157238655244462355910695e-2,
            3.956863240990328375104351e-1,
            7.008177959146867652859092e-1,
            3.097221142934685586245141,
            3.600273772375757960225726e+2,
        ],
    },
    Case {
        m: &[
            6.791190448511989,
            0.05569421832160715,
            6.32755432030074,
            0.004345591497121194,
            0.07606370217536373,
            42.61433814780006,
            0.0024490225317999907,
            0.023150882461626596,
            4.316929572633832,
            0.6509612280642757,
            1.6438176539088722,
            411.64458966543253,
        ],
        k: &[
            4.7177874619859385e-11,
            1000000.0,
            1e-12,
            0.00494919743577853,
            2.6938127940510676e-08,
            9.764887647704246e-08,
            37.46716928744952,
            0.13645863125337698,
            1312.9274422374037,
            0.0006346454760187026,
            130.18344311781922,
            9.078773738183448e-06,
        ],
        w: &[
            4.577563068125497255073009e-8,
            2.652640980983109218575606e-6,
            5.80711431487972350282697e-5,
            4.515774579680209815563545e-4,
            1.280859368226233738135357e-3,
            1.710933998653091250947186e-2,
            1.861399631241402151122645e-1,
            1.067562230203796421432921,
            1.670876928218572375281745e+1,
            1.239169633608094493770313e+2,
            2.387923194942491380710928e+2,
            4.254695606885250586913455e+3,
        ],
    },
    // A 1e-16 N/m spring in the middle of 1 N/m ones, unit masses.
    Case {
        m: &[1.0; 9],
        k: &[1.0, 1.0, 1.0, 1.0, 1e-16, 1.0, 1.0, 1.0, 1.0],
        w: &[
            4.472135954999578183324229e-9,
            3.472963553338607597603478e-1,
            6.180339887498948774750967e-1,
            1.000000000000000016666667,
            1.175570504584946269472576,
            1.532088886237956076397706,
            1.618033988749894852475097,
            1.879385241571816769491387,
            1.902113032590307145236936,
        ],
    },
    // The 1e-16 N/m spring at the ground.
    Case {
        m: &[1.0; 9],
        k: &[1e-16, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0],
        w: &[
            3.333333333333332878743225e-9,
            3.472963553338607287318905e-1,
            6.840402866513374804314451e-1,
            1.000000000000000008333333,
            1.285575219373078657717155,
            1.532088886237956073401246,
            1.732050807568877295131197,
            1.879385241571816768799803,
            1.969615506024416118903591,
        ],
    },
];

/// `64 n ε` relative, for each frequency: dqds computes every eigenvalue of `G Gᵀ` to
/// a small multiple of `n ε` relative to itself (Parlett & Marques 2000), from a qd
/// array one rounding from the model's numbers.
#[test]
fn graded_chains_are_relatively_accurate_in_every_frequency() {
    for (c, case) in CASES.iter().enumerate() {
        let n = case.m.len();
        let tol = 64.0 * n as f64 * f64::EPSILON;
        let w = omega(&chain(case.m, case.k));
        assert_eq!(w.len(), n);
        for (j, (&got, &want)) in w.iter().zip(case.w).enumerate() {
            let e = rel(got, want);
            assert!(
                e <= tol,
                "chain {c}, ω_{j}: {got:e} vs {want:e} (rel {e:.1e})"
            );
        }
        // A change of path must not change the answer: the shear building of the same
        // storeys and the modes of the chain give the same frequencies bit for bit.
        let storeys: Vec<_> = case
            .m
            .iter()
            .zip(case.k)
            .map(|(&mass, &stiffness)| Storey { mass, stiffness })
            .collect();
        let b = ShearBuilding::new(&storeys, BuildingDamping::None).unwrap();
        assert_eq!(omega(b.system()), w, "chain {c}: ShearBuilding");
        let modes = Modes::new(&chain(case.m, case.k)).unwrap();
        let wm: Vec<f64> = modes.frequencies().iter().map(|x| x.value()).collect();
        assert_eq!(wm, w, "chain {c}: Modes::new");
    }
}

/// With Rayleigh damping the frequencies are those of the undamped chain (the links
/// are kept by `with_rayleigh_damping`).
#[test]
fn damping_does_not_change_the_chain_frequencies() {
    let case = &CASES[2];
    let w = omega(&chain(case.m, case.k));
    let damped = chain(case.m, case.k)
        .with_rayleigh_damping(0.1, 1e-3)
        .unwrap();
    assert_eq!(omega(&damped), w);
    assert_eq!(damped.natural_frequencies().unwrap().len(), case.m.len());
}

/// A zero link (a free part above it): the dense path answers, with a zero frequency
/// for the rigid mode and the rest those of the remaining chain.
#[test]
fn a_zero_link_takes_the_general_path() {
    // Masses 2, 3 ride on mass 1 through k = 2 N/m; link 1 is absent: the lower mass is
    // on its own (ω² = 4/1), the upper pair is free (0 and ω² = 2(1/2 + 1/3)).
    let w: Vec<f64> = omega(&chain(&[1.0, 2.0, 3.0], &[4.0, 0.0, 2.0]));
    let want = [0.0, 2.0, (2.0_f64 * (0.5 + 1.0 / 3.0)).sqrt()];
    let mut want = want.to_vec();
    want.sort_by(|a, b| a.partial_cmp(b).unwrap());
    assert_eq!(w.len(), 3);
    assert!(w[0].abs() <= 1e-7, "rigid mode: {:e}", w[0]);
    for j in 1..3 {
        assert!(
            rel(w[j], want[j]) <= 1e-13,
            "ω_{j}: {} vs {}",
            w[j],
            want[j]
        );
    }
}
