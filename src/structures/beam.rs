//! The Euler–Bernoulli beam by finite elements.

use super::{Dof, FrameModel};
use crate::error::{Result, VibrationError, positive, representable};
use crate::units::RadPerSec;
use crate::{MdofSystem, Real};

/// The properties of a uniform Euler–Bernoulli beam (a bridge deck, a floor joist, a
/// shaft in bending).
///
/// # Examples
///
/// ```
/// use vibration::structures::BeamProperties;
/// // A 30 m footbridge deck: EI = 1.5 GN·m², 2 t per metre.
/// let p = BeamProperties { length: 30.0_f64, flexural_rigidity: 1.5e9, mass_per_length: 2e3 };
/// assert_eq!(p.length, 30.0);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct BeamProperties<T> {
    /// The span L (m).
    pub length: T,
    /// The flexural rigidity EI (N·m²).
    pub flexural_rigidity: T,
    /// The mass per unit length ρA (kg/m).
    pub mass_per_length: T,
}

/// How a [`Beam`] is held at its ends (x = 0 and x = L).
///
/// `#[non_exhaustive]`: more support conditions may be added.
#[non_exhaustive]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BeamSupport {
    /// Pinned at both ends: `w = 0` at x = 0 and x = L (rotations free). `βⱼL = jπ`.
    SimplySupported,
    /// Clamped at x = 0 (`w = θ = 0`), free at x = L. `βⱼL` are the roots of
    /// `cos βL cosh βL = −1`: 1.8751, 4.6941, 7.8548, … → `(2j − 1)π/2`.
    Cantilever,
    /// Clamped at both ends. `βⱼL` are the roots of `cos βL cosh βL = 1` (other than
    /// 0): 4.7300, 7.8532, 10.9956, … → `(2j + 1)π/2`.
    Clamped,
}

impl BeamSupport {
    /// The dimensionless eigenvalue `βⱼL` of mode `j` (`j = 1, 2, …`) of the continuous
    /// beam: the natural frequencies are `ωⱼ = (βⱼL)² √(EI/(ρA L⁴))`. The transcendental
    /// roots are found by Newton's method on `cos x ± 1/cosh x` (no overflow), from the
    /// asymptotic root.
    ///
    /// # Errors
    ///
    /// [`NonPositive`](VibrationError::NonPositive) (`"mode number"`) for `j = 0`.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::structures::BeamSupport;
    /// let b: f64 = BeamSupport::Cantilever.beta_l(1)?;
    /// assert!((b - 1.875_104_068_711_961).abs() < 1e-14);
    /// let s: f64 = BeamSupport::SimplySupported.beta_l(2)?;
    /// assert_eq!(s, 2.0 * std::f64::consts::PI);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn beta_l<T: Real>(self, j: usize) -> Result<T> {
        if j == 0 {
            return Err(VibrationError::NonPositive {
                name: "mode number",
                value: 0.0,
            });
        }
        let jf = T::lit(j as f64);
        let (sign, start) = match self {
            BeamSupport::SimplySupported => return Ok(jf * T::pi()),
            BeamSupport::Cantilever => (T::one(), (jf - T::lit(0.5)) * T::pi()),
            BeamSupport::Clamped => (-T::one(), (jf + T::lit(0.5)) * T::pi()),
        };
        // g(x) = cos x + sign / cosh x, g'(x) = −sin x − sign tanh x / cosh x.
        let mut x = start;
        for _ in 0..60 {
            let ch = x.cosh();
            let g = x.cos() + sign / ch;
            let dg = -x.sin() - sign * x.tanh() / ch;
            let dx = g / dg;
            x -= dx;
            if dx.abs() <= T::epsilon() * x {
                break;
            }
        }
        Ok(x)
    }
}

/// An Euler–Bernoulli beam `EI w'''' + ρA ẅ = q(x, t)` discretised by `N` equal
/// Hermite-cubic elements of length `ℓ = L/N` with the **consistent** mass matrix. Each
/// node `i` (at `xᵢ = iℓ`, `i = 0 … N`) carries a deflection `wᵢ` (m) and a rotation
/// `θᵢ = ∂w/∂x` (rad); the supported ones are removed. Element matrices, in
/// `[w₁, θ₁, w₂, θ₂]`:
///
/// ```text
///            [ 12   6ℓ   −12   6ℓ ]               [ 156   22ℓ   54   −13ℓ ]
/// K = EI/ℓ³  [ 6ℓ  4ℓ²   −6ℓ  2ℓ² ]   M = ρAℓ/420 [ 22ℓ   4ℓ²  13ℓ   −3ℓ² ]
///            [−12  −6ℓ    12  −6ℓ ]               [ 54    13ℓ  156   −22ℓ ]
///            [ 6ℓ  2ℓ²   −6ℓ  4ℓ² ]               [−13ℓ  −3ℓ² −22ℓ    4ℓ² ]
/// ```
///
/// (N/m, N, N·m/rad for K; kg, kg·m, kg·m² for M). The element reproduces cubic
/// deflections exactly; its natural frequencies converge **from above** to the analytic
/// `ωⱼ = (βⱼL)² √(EI/(ρA L⁴))` ([`BeamSupport::beta_l`]) with relative error
/// `O(ℓ⁴)` (halving ℓ divides it by about 16), for modes well resolved by the mesh
/// (`j ≪ N`). Undamped unless [`with_rayleigh_damping`](Self::with_rayleigh_damping).
///
/// A `Beam` is a [`SecondOrderSystem`](crate::SecondOrderSystem): the frequency module
/// and `natural_frequencies` take it directly.
///
/// # Examples
///
/// ```
/// use vibration::structures::{Beam, BeamProperties, BeamSupport};
/// use vibration::SecondOrderSystem;
///
/// let deck = BeamProperties { length: 30.0_f64, flexural_rigidity: 1.5e9, mass_per_length: 2e3 };
/// let beam = Beam::new(deck, BeamSupport::SimplySupported, 20)?;
/// assert_eq!(beam.dof(), 2 * 21 - 2);
/// let w = beam.natural_frequencies()?;
/// let exact = beam.exact_frequencies(3)?;
/// for j in 0..3 {
///     let err = w[j].value() / exact[j].value() - 1.0;
///     assert!(err > 0.0 && err < 1e-4); // from above, O(ℓ⁴)
/// }
/// assert_eq!(beam.midspan_dof(), Some(19)); // node 10's deflection (θ₀, w₁, θ₁, … before it)
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone)]
pub struct Beam<T: Real> {
    system: MdofSystem<T>,
    properties: BeamProperties<T>,
    support: BeamSupport,
    elements: usize,
    /// Reduced index of each global DOF `[w₀, θ₀, w₁, θ₁, …]`, `None` if supported.
    map: Vec<Option<usize>>,
}

impl<T: Real> Beam<T> {
    /// A beam of `properties` on `support`, meshed with `elements` equal elements.
    ///
    /// # Errors
    ///
    /// [`NonPositive`](VibrationError::NonPositive) or
    /// [`NonFinite`](VibrationError::NonFinite) for a bad property;
    /// [`NonPositive`](VibrationError::NonPositive) (`"elements"`) for 0 elements;
    /// [`Overflow`](VibrationError::Overflow) if an element matrix overflows;
    /// [`TooLarge`](VibrationError::TooLarge) for more elements than memory holds; as
    /// [`MdofSystem::new`] for matrices that rounding left indefinite.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::structures::{Beam, BeamProperties, BeamSupport};
    /// use vibration::VibrationError;
    /// let p = BeamProperties { length: 2.0_f64, flexural_rigidity: 1.0, mass_per_length: 1.0 };
    /// assert!(matches!(
    ///     Beam::new(p, BeamSupport::Cantilever, 0),
    ///     Err(VibrationError::NonPositive { name: "elements", .. })
    /// ));
    /// let bad = BeamProperties { length: -2.0, ..p };
    /// assert!(matches!(
    ///     Beam::new(bad, BeamSupport::Cantilever, 4),
    ///     Err(VibrationError::NonPositive { name: "beam length", .. })
    /// ));
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn new(
        properties: BeamProperties<T>,
        support: BeamSupport,
        elements: usize,
    ) -> Result<Self> {
        let len = positive("beam length", properties.length)?;
        let ei = positive("flexural rigidity", properties.flexural_rigidity)?;
        let rho_a = positive("mass per length", properties.mass_per_length)?;
        if elements == 0 {
            return Err(VibrationError::NonPositive {
                name: "elements",
                value: 0.0,
            });
        }
        let too_big = VibrationError::TooLarge {
            name: "beam matrices",
            requested: usize::MAX,
        };
        let nodes = elements.checked_add(1).ok_or(too_big.clone())?;
        let total = nodes.checked_mul(2).ok_or(too_big.clone())?;
        // Each element's 16 entries of K and of M.
        let entries = elements.checked_mul(16).ok_or(too_big)?;
        // The beam as plane finite elements along x: bending-only elements, so the
        // system's DOF are each node's deflection and rotation, numbered node by node.
        let mut model = FrameModel::new();
        model.reserve(nodes, entries)?;
        let mut nodes = crate::numerics::alloc::with_capacity("beam nodes", nodes)?;
        for i in 0..=elements {
            nodes.push(model.node(len * T::lit(i as f64) / T::lit(elements as f64), T::zero())?);
        }
        let l = len / T::lit(elements as f64);
        for w in nodes.windows(2) {
            model.beam_along_x((w[0], w[1]), ei, rho_a, l)?;
        }
        let (first, last) = (nodes[0], nodes[elements]);
        match support {
            BeamSupport::SimplySupported => {
                model.fix(first, &[Dof::Uy])?;
                model.fix(last, &[Dof::Uy])?;
            }
            BeamSupport::Cantilever => model.fix(first, &Dof::ALL)?,
            BeamSupport::Clamped => {
                model.fix(first, &Dof::ALL)?;
                model.fix(last, &Dof::ALL)?;
            }
        }
        let frame = model.assemble()?;
        let mut map = crate::numerics::alloc::with_capacity("beam degrees of freedom", total)?;
        for g in 0..total {
            let dof = if g % 2 == 1 { Dof::Rz } else { Dof::Uy };
            map.push(frame.dof(nodes[g / 2], dof));
        }
        let system = frame.into_system();
        Ok(Self {
            system,
            properties,
            support,
            elements,
            map,
        })
    }

    /// Returns the beam with Rayleigh damping `C = αM + βK` (`alpha` in 1/s, `beta` in s).
    ///
    /// # Errors
    ///
    /// As [`MdofSystem::with_rayleigh_damping`].
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::structures::{Beam, BeamProperties, BeamSupport};
    /// let p = BeamProperties { length: 1.0_f64, flexural_rigidity: 1.0, mass_per_length: 1.0 };
    /// let b = Beam::new(p, BeamSupport::SimplySupported, 4)?.with_rayleigh_damping(0.1, 0.0)?;
    /// assert_eq!(b.system().damping()[(0, 0)], 0.1 * b.system().mass()[(0, 0)]);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn with_rayleigh_damping(self, alpha: T, beta: T) -> Result<Self> {
        Ok(Self {
            system: self.system.with_rayleigh_damping(alpha, beta)?,
            ..self
        })
    }

    /// The system `M x'' + C x' + K x = f` (reduced: supported DOFs removed).
    pub fn system(&self) -> &MdofSystem<T> {
        &self.system
    }

    /// The system, by value.
    pub fn into_system(self) -> MdofSystem<T> {
        self.system
    }

    /// The beam's properties.
    pub fn properties(&self) -> BeamProperties<T> {
        self.properties
    }

    /// The support conditions.
    pub fn support(&self) -> BeamSupport {
        self.support
    }

    /// The number of elements N.
    pub fn elements(&self) -> usize {
        self.elements
    }

    /// The position `xᵢ = i L/N` of node `i` (m).
    pub fn node_position(&self, node: usize) -> T {
        self.properties.length * T::lit(node as f64) / T::lit(self.elements as f64)
    }

    /// The coordinate index of the deflection `w` of node `node`, or `None` for a
    /// supported deflection or a node beyond `N`.
    pub fn deflection_dof(&self, node: usize) -> Option<usize> {
        self.map.get(2 * node).copied().flatten()
    }

    /// The coordinate index of the rotation `θ` of node `node`, or `None` if it is
    /// clamped or the node does not exist.
    pub fn rotation_dof(&self, node: usize) -> Option<usize> {
        self.map.get(2 * node + 1).copied().flatten()
    }

    /// The coordinate index of the midspan deflection, if there is a node at midspan
    /// (`N` even).
    pub fn midspan_dof(&self) -> Option<usize> {
        if self.elements.is_multiple_of(2) {
            self.deflection_dof(self.elements / 2)
        } else {
            None
        }
    }

    /// The first `count` natural frequencies of the continuous beam,
    /// `ωⱼ = (βⱼL)² √(EI/(ρA L⁴))` (rad/s), the values the mesh converges to.
    ///
    /// # Errors
    ///
    /// [`Overflow`](VibrationError::Overflow) if a frequency is not representable;
    /// [`TooLarge`](VibrationError::TooLarge) (`"beam natural frequencies"`) for a
    /// `count` that memory cannot hold, before any is computed.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::structures::{Beam, BeamProperties, BeamSupport};
    /// use vibration::VibrationError;
    /// let p = BeamProperties { length: 1.0_f64, flexural_rigidity: 1.0, mass_per_length: 1.0 };
    /// let beam = Beam::new(p, BeamSupport::SimplySupported, 2)?;
    /// let w = beam.exact_frequencies(2)?;
    /// assert_eq!(w[1].value(), (2.0 * std::f64::consts::PI).powi(2));
    /// assert!(matches!(
    ///     beam.exact_frequencies(usize::MAX),
    ///     Err(VibrationError::TooLarge { name: "beam natural frequencies", .. })
    /// ));
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn exact_frequencies(&self, count: usize) -> Result<Vec<RadPerSec<T>>> {
        let p = self.properties;
        let l2 = p.length * p.length;
        let scale = (p.flexural_rigidity / p.mass_per_length).sqrt() / l2;
        let mut w = crate::numerics::alloc::with_capacity("beam natural frequencies", count)?;
        for j in 1..=count {
            let b: T = self.support.beta_l(j)?;
            w.push(representable("beam natural frequency", b * b * scale).map(RadPerSec)?);
        }
        Ok(w)
    }
}

crate::structures::delegate_second_order!(Beam);
