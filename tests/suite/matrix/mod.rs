//! The symmetric matrices of `vibration::matrix` attacked through the public API: random
//! patterns (diagonal, band, scrambled band, random sparse, arrow, star, dense,
//! disconnected blocks; n from 1 to 60) assembled from split, repeated and shuffled
//! triplets and from dense matrices, read and multiplied against nalgebra's dense
//! arithmetic; combinations of mixed storages; mass solves and accelerations through
//! `MdofSystem::from_symmetric` against a dense Cholesky solve; the implicit integrators
//! on banded, sparse (reordered) and dense copies of one system; and every constructor's
//! typed errors. In f64 and f32.

mod errors;
mod integrators;
mod products;
mod random;
mod solves;
