//! Sizes that cannot be allocated are typed errors, not aborts: a grid of `usize::MAX`
//! points, as many harmonics, a building or a chain of `usize::MAX` storeys, a beam
//! whose matrices would not fit in the address space.

use vibration::frequency::{FourierSeries, FrequencyGrid, Frf};
use vibration::structures::{
    Beam, BeamProperties, BeamSupport, BuildingDamping, ShearBuilding, uniform_fixed_fixed_chain,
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
        1.0,
        0.0
    )));
    let p = BeamProperties {
        length: 1.0_f64,
        flexural_rigidity: 1.0,
        mass_per_length: 1.0,
    };
    // 2³¹ elements: 2³² degrees of freedom, whose n × n matrices overflow the count.
    assert!(too_large(Beam::new(p, BeamSupport::Cantilever, 1 << 31)));
    assert_eq!(
        Beam::new(p, BeamSupport::Cantilever, usize::MAX).unwrap_err(),
        VibrationError::TooLarge {
            name: "beam matrices",
            requested: usize::MAX
        }
    );
}
