//! Memory that grows with the structure, not with its square: a 3000-mass chain, its
//! FRF and a Newmark and an RK4 run (their workspaces, set-up and stability check
//! included) hold at most 10 MB at once; dense matrices would take 72 MB each.

use crate::counting_alloc::peak_bytes_during;
use vibration::forcing::{AtDof, Harmonic};
use vibration::frequency::Frf;
use vibration::integrate::{Fixed, Newmark, Output, RungeKutta4, Simulation};
use vibration::{ChainLink, MdofSystem};

#[test]
fn a_3000_mass_chain_and_its_analyses_hold_under_10_mb() {
    let n = 3000;
    let link = ChainLink {
        mass: 1.0_f64,
        stiffness: 1e4,
        damping: 1.0,
    };
    let (peak, x) = peak_bytes_during(|| {
        let sys = MdofSystem::chain(&vec![link; n]).unwrap();
        let frf = Frf::new(&sys).unwrap();
        let f = AtDof::new(n, n - 1, Harmonic::cosine(1.0, 5.0).unwrap()).unwrap();
        let sim = || Simulation::new(&sys, &f).span(0.0, 0.01).unwrap();
        let newmark = sim()
            .run(
                &Newmark::average_acceleration().with_step(1e-3),
                Output::end(),
            )
            .unwrap();
        let rk4 = sim()
            .run(&Fixed::new(RungeKutta4, 1e-3), Output::end())
            .unwrap();
        let h = frf.column(n - 1, 5.0).unwrap();
        (newmark.displacements()[0][n - 1] - rk4.displacements()[0][n - 1]).abs() + h[0].re
    });
    assert!(x.is_finite());
    assert!(peak <= 10 << 20, "peak {peak} bytes");
    eprintln!(
        "3000-mass chain, Frf, Newmark and RK4 runs: peak {:.2} MB",
        peak as f64 / 1e6
    );
}

/// A 10⁵-mass chain is built and its FRF column found in O(n); an analysis that still
/// forms dense n × n matrices (80 GB each) says so with `TooLarge`, it does not abort.
/// (The chain's `natural_frequencies` need no dense matrix: O(n²) time, O(n) memory.)
#[test]
fn dense_analyses_of_a_huge_chain_are_too_large_not_an_abort() {
    use vibration::{SecondOrderSystem, VibrationError};
    let n = 100_000;
    let link = ChainLink {
        mass: 1.0_f64,
        stiffness: 1e4,
        damping: 1.0,
    };
    let sys = MdofSystem::chain(&vec![link; n]).unwrap();
    let h = Frf::new(&sys).unwrap().column(n - 1, 5.0).unwrap();
    assert!(h[n - 1].re.is_finite());
    let too_large =
        |r: Result<(), VibrationError>| matches!(r, Err(VibrationError::TooLarge { .. }));
    assert!(too_large(sys.state_matrix().map(drop)));
    assert!(too_large(vibration::modal::Modes::new(&sys).map(drop)));
}
