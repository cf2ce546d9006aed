//! Shared strategies and configuration for the property tests, and the readers of the
//! reference data.

#![allow(dead_code)]

use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;

pub mod no_modes;
pub mod reference;

/// `config` with its failures persisted beside the test's source file, in
/// `tests/<area>/<file>.proptest-regressions`, whose cases every run replays first.
/// Proptest's default (`SourceParallel`) takes the directory holding `main.rs` for the
/// source root and would write every area's `<file>.rs` to one
/// `tests/proptest-regressions/<file>.txt`.
pub fn persisted(config: ProptestConfig) -> ProptestConfig {
    ProptestConfig {
        failure_persistence: Some(Box::new(FileFailurePersistence::WithSource(
            "proptest-regressions",
        ))),
        ..config
    }
}

/// Any f64, with the awkward ones (for f64 and for f32) much more likely than uniform
/// sampling would make them.
pub fn wild() -> impl Strategy<Value = f64> {
    prop_oneof![
        Just(f64::NAN),
        Just(f64::INFINITY),
        Just(f64::NEG_INFINITY),
        Just(0.0),
        Just(-0.0),
        Just(f64::MIN_POSITIVE / 4.0), // subnormal
        Just(5e-324),
        Just(1e300),
        Just(-1e300),
        Just(f64::MAX),
        Just(3.0e38), // near f32::MAX
        Just(1e-40),  // subnormal in f32
        Just(1e-45),
        Just(1.0),
        Just(-1.0),
        any::<f64>(),
        -1e3..1e3f64,
        (-300.0..300.0f64).prop_map(|e| 10f64.powf(e)),
    ]
}
