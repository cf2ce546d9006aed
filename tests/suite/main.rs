//! The integration tests, in one binary (one build of the crate's generic code for all
//! of them): each module is one area of the crate. `cargo test --test suite integrate::`
//! runs one area. The allocation-counting tests (`tests/no_alloc`) have their own
//! binary, since they install a global allocator.
#[path = "../common/mod.rs"]
mod common;
mod frequency;
mod integrate;
mod matrix;
mod modal;
mod no_panic;
mod sdof;
mod structures;
