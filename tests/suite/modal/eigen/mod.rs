//! The two eigen paths of the natural frequencies: dqds for a chain (each frequency
//! accurate relative to itself, bit-for-bit invariant under a change of units by powers
//! of two) and the dense path beyond 256 degrees of freedom (faer, the low frequencies
//! refined by compensated Rayleigh quotients). References from mpmath
//! (`tools/eigen_reference.py`) or from the other path.

mod case320;
mod chains;
mod large;
mod reference;

use nalgebra::DMatrix;
use vibration::{ChainLink, MdofSystem, Real, SecondOrderSystem};

/// An undamped fixed–free chain of masses `m` and link springs `k` (ground first).
pub fn chain<T: Real>(m: &[T], k: &[T]) -> MdofSystem<T> {
    let links: Vec<_> = m
        .iter()
        .zip(k)
        .map(|(&mass, &stiffness)| ChainLink {
            mass,
            stiffness,
            damping: T::zero(),
        })
        .collect();
    MdofSystem::chain(&links).unwrap()
}

/// The chain's dense `M` and `K` (`Kᵢᵢ = kᵢ + kᵢ₊₁`, `Kᵢ,ᵢ₊₁ = −kᵢ₊₁`).
pub fn dense_chain(m: &[f64], k: &[f64]) -> (DMatrix<f64>, DMatrix<f64>) {
    let n = m.len();
    let mm = DMatrix::from_diagonal(&nalgebra::DVector::from_column_slice(m));
    let kk = DMatrix::from_fn(n, n, |i, j| {
        if i == j {
            k[i] + if i + 1 < n { k[i + 1] } else { 0.0 }
        } else if j == i + 1 {
            -k[j]
        } else if i == j + 1 {
            -k[i]
        } else {
            0.0
        }
    });
    (mm, kk)
}

/// The frequencies (rad/s) of `system`, as numbers.
pub fn omega<T: Real, S: SecondOrderSystem<T>>(system: &S) -> Vec<T> {
    system
        .natural_frequencies()
        .unwrap()
        .iter()
        .map(|w| w.value())
        .collect()
}

/// `|a − b| / |b|`.
pub fn rel(a: f64, b: f64) -> f64 {
    ((a - b) / b).abs()
}
