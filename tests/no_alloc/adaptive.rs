//! The adaptive pairs' hot path allocates nothing with `DVector` coordinates (an MDOF
//! chain), dense output included: the workspace is "made once (allocating only here)".
//! (DOP853's dense output cloned the step's start, 2 allocations a build, until the
//! workspace kept spare buffers.)
use crate::counting_alloc::allocations_during;
use nalgebra::DVector;
use vibration::forcing::{AtDof, Harmonic};
use vibration::integrate::{
    Dop853, Dopri5, DormandPrince54, DormandPrince853, Dynamics, EmbeddedPair, Forced, State,
};
use vibration::system::{ChainLink, MdofSystem};

#[test]
fn adaptive_pairs_hand_stepped_with_dense_output() {
    let chain = MdofSystem::chain(
        &[ChainLink {
            mass: 1.0,
            stiffness: 10.0,
            damping: 0.1,
        }; 3],
    )
    .unwrap();
    let load = AtDof::new(3, 0, Harmonic::cosine(1.0, 2.0).unwrap()).unwrap();
    let mut d = Forced::new(&chain, &load).unwrap();
    let z = d.zero_coords();
    let mut st = State {
        t: 0.0,
        x: DVector::from_element(3, 0.1),
        v: z.clone(),
        a: z.clone(),
    };
    d.acceleration(0.0, &st.x, &st.v, &mut st.a);
    let (mut x, mut v) = (z.clone(), z.clone());
    let h = 1e-2;
    // DOP853
    let m = DormandPrince853::new(1e-9, 1e-9).unwrap();
    let mut ws = Dop853.workspace(&m, &d).unwrap();
    let mut s1 = st.clone();
    let mut counts = [0usize; 3];
    for _ in 0..10 {
        counts[0] += allocations_during(|| {
            let _ = Dop853.attempt(&m, &mut d, &mut ws, &s1, h, s1.t + h);
            let te = s1.t + h;
            Dop853.accept(&mut d, &mut ws, &mut s1, h, te);
        });
        s1.t += h;
        counts[1] += allocations_during(|| {
            Dop853.dense(&mut d, &mut ws, &s1, s1.t - 0.5 * h, &mut x, &mut v)
        });
    }
    // DOPRI5
    let m5 = DormandPrince54::new(1e-9, 1e-9).unwrap();
    let mut ws5 = Dopri5.workspace(&m5, &d).unwrap();
    let mut s2 = st.clone();
    for _ in 0..10 {
        counts[2] += allocations_during(|| {
            let _ = Dopri5.attempt(&m5, &mut d, &mut ws5, &s2, h, s2.t + h);
            let te = s2.t + h;
            Dopri5.accept(&mut d, &mut ws5, &mut s2, h, te);
            s2.t += h;
            Dopri5.dense(&mut d, &mut ws5, &s2, s2.t - 0.5 * h, &mut x, &mut v);
        });
    }
    println!(
        "DOP853 steps: {} allocations, DOP853 dense builds: {}, DOPRI5 steps+dense: {}",
        counts[0], counts[1], counts[2]
    );
    assert_eq!(counts, [0, 0, 0]);
}
