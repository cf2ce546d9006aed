//! No panic and no silent NaN from the modal module on arbitrary input (f64 and f32).

use crate::common::wild;
use proptest::prelude::*;
use vibration::forcing::{Harmonic, Step};
use vibration::modal::{
    ModalModel, Modes, Rayleigh, Residual, complex_modes, is_classically_damped,
};
use vibration::nalgebra::DMatrix;
use vibration::{ChainLink, MdofSystem, Real, SecondOrderSystem};

fn modal<T: Real>(e: [f64; 6], w: f64) -> Result<(), TestCaseError> {
    let links: Vec<ChainLink<T>> = (0..3)
        .map(|i| ChainLink {
            mass: T::lit(e[i]),
            stiffness: T::lit(e[i + 1]),
            damping: T::lit(e[i + 2]),
        })
        .collect();
    let m = DMatrix::from_fn(2, 2, |i, j| T::lit(e[i + 2 * j]));
    let systems: Vec<MdofSystem<T>> = [
        MdofSystem::chain(&links).ok(),
        MdofSystem::new(m.clone(), m.clone() * T::lit(0.1), m).ok(),
    ]
    .into_iter()
    .flatten()
    .collect();
    for sys in systems {
        let n = sys.mass_matrix().nrows();
        let _ = is_classically_damped(&sys);
        let _ = complex_modes(&sys);
        let _ = sys.clone().with_modal_damping(&vec![T::lit(e[5]); n]);
        if let Ok(modes) = Modes::new(&sys) {
            for w in modes.frequencies() {
                prop_assert!(!w.value().to_f64().is_nan());
            }
            let iota = vec![T::lit(e[4]); n];
            let _ = modes.participation(&iota);
            let _ = modes.effective_mass(&iota);
            let _ = modes.cumulative_effective_mass_fraction(&iota);
            let _ = modes.modes_for_mass_fraction(&iota, T::lit(e[0]));
            let _ = modes.damping_matrix(&vec![T::lit(e[1]); n]);
            let _ = modes.damping_ratios(&sys.damping_matrix());
            let _ = modes.modal_mass_and_stiffness(0);
            let _ = modes.shape(n);
        }
        if let Ok(mm) = ModalModel::new(&sys) {
            let w = T::lit(w);
            let load = vec![T::lit(e[3]); n];
            for k in [0, 1, n, n + 1] {
                if let Ok(h) = mm.frf_column(0, w, k, Residual::Static) {
                    prop_assert!(h.iter().all(|z| z.re.finite() && z.im.finite()));
                }
                let _ = mm.frf_entry(0, 1, w, k, Residual::Omitted);
                let _ = mm.frf_response(&load, w, k, Residual::Static);
                let _ = mm.static_truncation_error(&load, k);
            }
            let _ = mm.frf_matrix(w, n, Residual::Omitted);
            if let Ok(record) =
                vibration::structures::GroundMotion::new(T::lit(e[2]), vec![T::lit(e[3]); 5])
            {
                for k in [0, n, n + 1] {
                    if let Ok(u) =
                        vibration::structures::modal_ground_motion_history(&mm, &load, &record, k)
                    {
                        prop_assert!(u.iter().all(|x| x.finite()));
                    }
                }
            }
            if let Ok(f) = Harmonic::new(T::lit(e[0]), w, T::zero())
                && let Ok(r) = mm.harmonic_response(&load, f, &load, &load, n)
            {
                let _ = r.at(T::lit(e[1]));
                let _ = r.velocity_at(T::lit(e[2]));
            }
            if let Ok(s) = Step::new(T::lit(e[0]), T::lit(e[1]))
                && let Ok(r) = mm.step_response(&load, s, n)
            {
                let _ = r.modal_coordinates(T::lit(e[2]));
            }
        }
    }
    let _ = Rayleigh::fit(T::lit(e[0]), T::lit(e[1]), T::lit(e[2]), T::lit(e[3]));
    Ok(())
}

/// Mostly hostile values, but often enough a valid system to reach every function.
fn value() -> impl Strategy<Value = f64> {
    prop_oneof![wild(), 0.1..100.0f64]
}

proptest! {
    #![proptest_config(crate::common::persisted(ProptestConfig::with_cases(500)))]

    #[test]
    fn modal_never_panics_f64(e in proptest::array::uniform6(value()), w in value()) {
        modal::<f64>(e, w)?;
    }

    #[test]
    fn modal_never_panics_f32(e in proptest::array::uniform6(value()), w in value()) {
        modal::<f32>(e, w)?;
    }
}
