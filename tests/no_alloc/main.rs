//! The hot paths allocate nothing per time or frequency point, watched by the counting
//! global allocator of `../common/counting_alloc.rs` (the binary's one global allocator).
//! It counts per thread, so the tests of this binary run concurrently without disturbing
//! each other's counts.

#[path = "../common/counting_alloc.rs"]
mod counting_alloc;

mod adaptive;
mod frequency;
mod memory;
mod time_domain;
