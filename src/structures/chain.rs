//! Spring–mass chains held at both ends.

use crate::error::{Result, VibrationError, non_negative};
use crate::matrix::SymmetricMatrix;
use crate::{ChainLink, MdofSystem, Real};

/// A spring and a dashpot in parallel, with no mass: damping (N·s/m) and stiffness (N/m).
///
/// # Examples
///
/// ```
/// use vibration::structures::Spring;
/// let s = Spring { stiffness: 1e3_f64, damping: 2.0 };
/// assert_eq!(s.stiffness, 1e3);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Spring<T> {
    /// Viscous damping (N·s/m).
    pub damping: T,
    /// Stiffness (N/m).
    pub stiffness: T,
}

/// A fixed–fixed chain: the links of [`MdofSystem::chain`] (mass `i` tied to mass
/// `i − 1`, link 0 to the left wall) plus `far_wall`, the spring that ties the last mass
/// to the right wall. Coordinates are the displacements of the masses (m).
///
/// ```text
/// wall ─k₀,c₀─ m₀ ─k₁,c₁─ m₁ ─ … ─ mₙ₋₁ ─k_wall,c_wall─ wall
///
/// K = tridiag(−kᵢ, kᵢ + kᵢ₊₁, −kᵢ₊₁),  kₙ = k_wall   (C alike),  M = diag(mᵢ)
/// ```
///
/// For `n` equal masses `m` and `n + 1` equal springs `k` the natural frequencies are
/// `ωⱼ = 2√(k/m) sin(jπ/(2(n+1)))`, `j = 1 … n` (rad/s).
///
/// # Errors
///
/// As [`MdofSystem::chain`] for the links; [`Negative`](VibrationError::Negative) or
/// [`NonFinite`](VibrationError::NonFinite) for the far wall's spring;
/// [`Overflow`](VibrationError::Overflow) if `kₙ₋₁ + k_wall` overflows.
///
/// # Examples
///
/// ```
/// use vibration::structures::{fixed_fixed_chain, Spring};
/// use vibration::{ChainLink, SecondOrderSystem};
/// let link = ChainLink { mass: 2.0_f64, stiffness: 800.0, damping: 0.0 };
/// let chain = fixed_fixed_chain(&[link; 5], Spring { stiffness: 800.0, damping: 0.0 })?;
/// let w = chain.natural_frequencies()?;
/// for (j, wj) in w.iter().enumerate() {
///     let exact = 2.0 * 20.0 * ((j + 1) as f64 * std::f64::consts::PI / 12.0).sin();
///     assert!((wj.value() - exact).abs() < 1e-12 * exact);
/// }
/// # Ok::<(), vibration::VibrationError>(())
/// ```
pub fn fixed_fixed_chain<T: Real>(
    links: &[ChainLink<T>],
    far_wall: Spring<T>,
) -> Result<MdofSystem<T>> {
    let kw = non_negative("stiffness", far_wall.stiffness)?;
    let cw = non_negative("damping", far_wall.damping)?;
    let free = MdofSystem::chain(links)?;
    let n = links.len();
    // The wall's spring and damper on the last diagonal entry.
    let last = |v: T| {
        let mut d = vec![T::zero(); n];
        d[n - 1] = v;
        SymmetricMatrix::diagonal(d)
    };
    let one = T::one();
    let overflow = |quantity| move |_| VibrationError::Overflow { quantity };
    let k = SymmetricMatrix::combination(&[(one, free.stiffness()), (one, &last(kw)?)])
        .map_err(overflow("chain stiffness matrix"))?;
    let c = SymmetricMatrix::combination(&[(one, free.damping()), (one, &last(cw)?)])
        .map_err(overflow("chain damping matrix"))?;
    MdofSystem::from_symmetric(free.mass().clone(), c, k)
}

/// `n` equal masses `mass` (kg) between two walls, tied by `n + 1` equal dampers
/// `damping` (N·s/m) and springs `stiffness` (N/m): the fixed–fixed chain of
/// [`fixed_fixed_chain`] with every link alike. The numbers come in the order of
/// [`MassSpringDamper::new`](crate::MassSpringDamper::new): mass, damping, stiffness.
///
/// # Errors
///
/// [`Empty`](VibrationError::Empty) for `n = 0`; as [`fixed_fixed_chain`];
/// [`TooLarge`](VibrationError::TooLarge) for an `n` that memory cannot hold.
///
/// # Examples
///
/// ```
/// use vibration::structures::uniform_fixed_fixed_chain;
/// use vibration::SecondOrderSystem;
/// let c = uniform_fixed_fixed_chain(2, 1.0_f64, 0.0, 1.0)?; // m, c, k
/// let w = c.natural_frequencies()?; // 1 and √3 rad/s
/// assert!((w[1].value() - 3f64.sqrt()).abs() < 1e-15);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
pub fn uniform_fixed_fixed_chain<T: Real>(
    n: usize,
    mass: T,
    damping: T,
    stiffness: T,
) -> Result<MdofSystem<T>> {
    let link = ChainLink {
        mass,
        damping,
        stiffness,
    };
    let links = crate::numerics::alloc::filled("chain links", n, link)?;
    fixed_fixed_chain(&links, Spring { stiffness, damping })
}
