//! Shared strategies for the property tests.

#![allow(dead_code)]

use proptest::prelude::*;

pub mod no_modes;
pub mod reference;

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
