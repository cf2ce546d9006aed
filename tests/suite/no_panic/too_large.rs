//! Sizes that cannot be allocated are typed errors, not aborts: a grid of `usize::MAX`
//! points, as many harmonics, a building or a chain of `usize::MAX` storeys, a beam
//! whose matrices would not fit in the address space, response spectra and histories
//! over more instants than memory holds, more exact beam frequencies than it holds.

use vibration::forcing::FourierSeries;
use vibration::frequency::{FrequencyGrid, Frf};
use vibration::structures::{
    Beam, BeamProperties, BeamSupport, BuildingDamping, GroundMotion, PeakSearch, ResponseSpectrum,
    ShearBuilding, modal_ground_motion_history, response_history, uniform_fixed_fixed_chain,
};
use vibration::{MassSpringDamper, VibrationError};

fn too_large<T: std::fmt::Debug>(r: Result<T, VibrationError>) -> bool {
    matches!(r, Err(VibrationError::TooLarge { .. }))
}

#[test]
fn grids_and_series() {
    assert!(too_large(FrequencyGrid::linear(0.0_f64, 1.0, usize::MAX)));
    assert!(too_large(FrequencyGrid::logarithmic(
        1.0_f64,
        10.0,
        usize::MAX
    )));
    assert!(too_large(FourierSeries::square_wave(
        1.0_f64,
        1.0,
        usize::MAX
    )));
    assert!(too_large(FourierSeries::sawtooth(1.0_f64, 1.0, usize::MAX)));
    assert!(too_large(FourierSeries::rectified_sine(
        1.0_f64,
        1.0,
        usize::MAX
    )));
    let s = MassSpringDamper::new(1.0_f64, 0.1, 1.0).unwrap();
    let frf = Frf::new(&s).unwrap();
    assert!(too_large(frf.peaks(0, 0, 0.1, 10.0, usize::MAX)));
}

#[test]
fn structures() {
    assert!(too_large(ShearBuilding::uniform(
        usize::MAX,
        1.0_f64,
        1.0,
        BuildingDamping::None
    )));
    assert!(too_large(uniform_fixed_fixed_chain(
        usize::MAX,
        1.0_f64,
        0.0,
        1.0
    )));
    let p = BeamProperties {
        length: 1.0_f64,
        flexural_rigidity: 1.0,
        mass_per_length: 1.0,
    };
    // 2³¹ elements: 2³² degrees of freedom, whose 2³⁵ matrix entries (768 GB) no
    // machine holds.
    assert!(too_large(Beam::new(p, BeamSupport::Cantilever, 1 << 31)));
    assert_eq!(
        Beam::new(p, BeamSupport::Cantilever, usize::MAX).unwrap_err(),
        VibrationError::TooLarge {
            name: "beam matrices",
            requested: usize::MAX
        }
    );
}

// The sizes below are counts of entries that fit in a 64-bit `usize` but whose bytes no
// machine holds (hundreds of GB to TB); each call must refuse them before any stepping.

#[test]
#[cfg(target_pointer_width = "64")]
fn response_history_of_too_many_instants() {
    // (2²⁰ − 1)·65536 + 1 ≈ 6.9·10¹⁰ instants: three vectors of 550 GB (f64), 275 GB (f32).
    let n = 1 << 20;
    let requested = (n - 1) * PeakSearch::MAX_FACTOR + 1;
    let search = PeakSearch::Subdivided {
        factor: PeakSearch::MAX_FACTOR,
    };
    let g = GroundMotion::new(0.01_f64, vec![0.0; n]).unwrap();
    assert_eq!(
        response_history(&g, 1.0, 0.05, search).unwrap_err(),
        VibrationError::TooLarge {
            name: "response history",
            requested
        }
    );
    let g = GroundMotion::new(0.01_f32, vec![0.0; n]).unwrap();
    assert_eq!(
        response_history(&g, 1.0, 0.05, search).unwrap_err(),
        VibrationError::TooLarge {
            name: "response history",
            requested
        }
    );
}

#[test]
#[cfg(target_pointer_width = "64")]
fn spectrum_of_too_many_ordinates() {
    // 10⁵ periods × 10⁵ damping ratios = 10¹⁰ ordinates of 64 bytes (f64): 640 GB.
    let g = GroundMotion::new(0.01_f64, vec![0.0, 1.0, 0.0]).unwrap();
    let periods = vec![1.0_f64; 100_000];
    let ratios = vec![0.05_f64; 100_000];
    assert_eq!(
        ResponseSpectrum::new(&g, &periods, &ratios).unwrap_err(),
        VibrationError::TooLarge {
            name: "spectral ordinates",
            requested: 10_000_000_000
        }
    );
}

#[test]
#[cfg(target_pointer_width = "64")]
fn too_many_exact_beam_frequencies() {
    let p = BeamProperties {
        length: 1.0_f64,
        flexural_rigidity: 1.0,
        mass_per_length: 1.0,
    };
    let beam = Beam::new(p, BeamSupport::Cantilever, 2).unwrap();
    // 10¹² frequencies of 8 bytes: 8 TB.
    assert_eq!(
        beam.exact_frequencies(1_000_000_000_000).unwrap_err(),
        VibrationError::TooLarge {
            name: "beam natural frequencies",
            requested: 1_000_000_000_000
        }
    );
    let p = BeamProperties {
        length: 1.0_f32,
        flexural_rigidity: 1.0,
        mass_per_length: 1.0,
    };
    let beam = Beam::new(p, BeamSupport::SimplySupported, 2).unwrap();
    assert!(too_large(beam.exact_frequencies(usize::MAX)));
}

#[test]
#[cfg(target_pointer_width = "64")]
#[ignore = "the 400-DOF modal model takes about a minute in a debug build"]
fn modal_history_of_too_many_entries() {
    // 400 coordinates × 2²⁴ samples = 6.7·10⁹ displacements of 8 bytes: 54 GB.
    let b = ShearBuilding::uniform(400, 1.0_f64, 1e4, BuildingDamping::Ratio(0.05)).unwrap();
    let model = vibration::modal::ModalModel::new(&b).unwrap();
    let n = 1 << 24;
    let g = GroundMotion::new(0.01_f64, vec![0.0; n]).unwrap();
    assert_eq!(
        modal_ground_motion_history(&model, b.influence().as_slice(), &g, 1).unwrap_err(),
        VibrationError::TooLarge {
            name: "modal ground-motion history",
            requested: 400 * n
        }
    );
}
