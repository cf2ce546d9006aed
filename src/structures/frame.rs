//! Finite-element assembly of plane structures: nodes with three degrees of freedom
//! each, elements, supports by elimination, and the sparse system they make.

// Element matrices are small fixed arrays indexed by their local DOF.
#![allow(clippy::needless_range_loop)]

use crate::error::{Result, VibrationError, finite, non_negative, positive, representable};
use crate::matrix::SymmetricMatrix;
use crate::{MdofSystem, Real, SecondOrderSystem};

/// A degree of freedom of a node of a [`FrameModel`]: the displacements along the global
/// x and y axes (m) and the rotation about z (rad, counter-clockwise).
///
/// # Examples
///
/// ```
/// use vibration::structures::Dof;
/// assert_eq!(Dof::ALL, [Dof::Ux, Dof::Uy, Dof::Rz]);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Dof {
    /// The displacement along x (m).
    Ux,
    /// The displacement along y (m).
    Uy,
    /// The rotation about z (rad).
    Rz,
}

impl Dof {
    /// The three, in the order the assembly numbers them at each node.
    pub const ALL: [Dof; 3] = [Dof::Ux, Dof::Uy, Dof::Rz];

    /// The offset of the DOF in its node's three.
    fn offset(self) -> usize {
        match self {
            Dof::Ux => 0,
            Dof::Uy => 1,
            Dof::Rz => 2,
        }
    }
}

/// A direction of rigid ground translation, for [`FrameSystem::influence`].
///
/// # Examples
///
/// ```
/// use vibration::structures::Direction;
/// assert_ne!(Direction::X, Direction::Y);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Direction {
    /// Along the global x axis (horizontal).
    X,
    /// Along the global y axis (vertical).
    Y,
}

/// A node of a [`FrameModel`], as [`FrameModel::node`] returns it.
///
/// # Examples
///
/// ```
/// use vibration::structures::FrameModel;
/// let mut m = FrameModel::<f64>::new();
/// let a = m.node(0.0, 0.0)?;
/// let b = m.node(1.0, 0.0)?;
/// assert_eq!((a.index(), b.index()), (0, 1));
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Node(usize);

impl Node {
    /// The node's index, in the order the nodes were made.
    pub fn index(self) -> usize {
        self.0
    }
}

/// The cross-section and material of a frame element (uniform along it).
///
/// # Examples
///
/// ```
/// use vibration::structures::Section;
/// // A steel I-section: E = 200 GPa, A = 12 000 mm², I = 2e-4 m⁴, 94.2 kg/m.
/// let s = Section { youngs_modulus: 2e11_f64, area: 1.2e-2, inertia: 2e-4, mass_per_length: 94.2 };
/// assert_eq!(s.area, 1.2e-2);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Section<T> {
    /// Young's modulus E (Pa).
    pub youngs_modulus: T,
    /// The cross-section area A (m²).
    pub area: T,
    /// The second moment of area I about the bending axis (m⁴).
    pub inertia: T,
    /// The mass per unit length (kg/m): ρA, plus any mass the member carries (a slab).
    pub mass_per_length: T,
}

/// How an element's distributed mass enters the mass matrix.
///
/// # Examples
///
/// ```
/// use vibration::structures::MassMatrix;
/// assert_ne!(MassMatrix::Consistent, MassMatrix::Lumped);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum MassMatrix {
    /// The consistent mass of the element's shape functions (linear axially, cubic
    /// Hermite in bending): `ρAℓ/6 [2 1; 1 2]` axially, `ρAℓ/420 [156 22ℓ 54 −13ℓ; …]` in
    /// bending, as `elasticBeamColumn -cMass` in OpenSees. Frequencies converge from
    /// above.
    Consistent,
    /// A diagonal mass: `ρAℓ/2` on each end's translations and, for elements with
    /// rotations, `ρAℓ³/78` on each end's rotation (the consistent diagonal scaled to
    /// the element's mass, HRZ lumping), so that `M` stays positive definite.
    Lumped,
}

/// A plane (2-D) finite-element model: nodes in the x–y plane with three degrees of
/// freedom each ([`Dof`]: `uₓ`, `u_y` in m, `θ_z` in rad), elements, point masses,
/// springs and dashpots, and supports, assembled ([`assemble`](Self::assemble)) into
/// `M x'' + C x' + K x = f` over the free degrees of freedom, stored sparse
/// ([`SymmetricMatrix::from_triplets`]): a frame of 3000 DOF holds a few tens of
/// thousands of numbers, and every analysis of the crate takes it.
///
/// Elements, each between two distinct nodes, in the global axes by the member's
/// direction (`c = cos α`, `s = sin α`):
///
/// | element | stiffness | DOF it touches |
/// |---|---|---|
/// | [`frame`](Self::frame) | axial `EA/ℓ` and Euler–Bernoulli bending `EI/ℓ³ [12 6ℓ −12 6ℓ; 6ℓ 4ℓ² −6ℓ 2ℓ²; …]` | all six |
/// | [`bar`](Self::bar) | axial `EA/ℓ` only (a truss member, pinned ends) | the four translations |
/// | [`beam`](Self::beam) | bending `EI/ℓ³ […]` only, across the member | the transverse translation and rotation of each end |
/// | [`spring`](Self::spring), [`spring_to_ground`](Self::spring_to_ground) | `k` between two nodes' same DOF, or to ground | one or two |
/// | [`dashpot`](Self::dashpot), [`dashpot_to_ground`](Self::dashpot_to_ground) | damping `c` likewise | one or two |
/// | [`mass`](Self::mass) | a point mass (kg) or rotary inertia (kg·m²) on one DOF | one |
///
/// A degree of freedom is in the system if it is not fixed ([`fix`](Self::fix)) and
/// some element or mass reaches it (a truss node's rotation is left out); the system
/// numbers them node by node, `uₓ, u_y, θ_z` at each ([`FrameSystem::dof`]).
///
/// # Examples
///
/// A steel cantilever column, 3 m, in 8 frame elements: its first bending frequency
/// against `ω₁ = (1.8751)² √(EI/(ρA L⁴))`.
///
/// ```
/// use vibration::structures::{Direction, Dof, FrameModel, MassMatrix, Section};
/// use vibration::SecondOrderSystem;
/// let s = Section { youngs_modulus: 2e11_f64, area: 1e-2, inertia: 1e-4, mass_per_length: 78.5 };
/// let mut m = FrameModel::new();
/// let base = m.node(0.0, 0.0)?;
/// let top = m.node(0.0, 3.0)?;
/// m.fix(base, &Dof::ALL)?;
/// m.frame_subdivided(base, top, s, MassMatrix::Consistent, 8)?;
/// let frame = m.assemble()?;
/// assert_eq!(frame.system().dof(), 8 * 3);
/// let w1 = frame.system().natural_frequencies()?[0].value();
/// let exact = 1.875_104_068_711_961_f64.powi(2) * (2e11 * 1e-4 / (78.5 * 3.0_f64.powi(4))).sqrt();
/// assert!(w1 > exact && w1 / exact - 1.0 < 1e-5); // from above
/// // The tip's horizontal DOF, and the influence of a ground motion along x.
/// let tip = frame.dof(top, Dof::Ux).unwrap();
/// assert_eq!(frame.influence(Direction::X)[tip], 1.0);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, Default)]
pub struct FrameModel<T: Real> {
    nodes: Vec<[T; 2]>,
    fixed: Vec<[bool; 3]>,
    /// Full-matrix entries `(i, j, v)` over the global DOF `3 node + offset`.
    k: Vec<(usize, usize, T)>,
    m: Vec<(usize, usize, T)>,
    c: Vec<(usize, usize, T)>,
    rayleigh: Option<(T, T)>,
}

impl<T: Real> FrameModel<T> {
    /// An empty model.
    ///
    /// ```
    /// use vibration::structures::FrameModel;
    /// assert_eq!(FrameModel::<f64>::new().nodes(), 0);
    /// ```
    pub fn new() -> Self {
        Self {
            nodes: Vec::new(),
            fixed: Vec::new(),
            k: Vec::new(),
            m: Vec::new(),
            c: Vec::new(),
            rayleigh: None,
        }
    }

    /// Reserves room for `nodes` more nodes and `entries` more entries of each of `K`
    /// and `M`, all at once (a model that memory cannot hold fails here, before it is
    /// built).
    pub(crate) fn reserve(&mut self, nodes: usize, entries: usize) -> Result<()> {
        let fail = |_| too_large("frame model");
        self.nodes.try_reserve_exact(nodes).map_err(fail)?;
        self.fixed.try_reserve_exact(nodes).map_err(fail)?;
        self.k.try_reserve_exact(entries).map_err(fail)?;
        self.m.try_reserve_exact(entries).map_err(fail)?;
        Ok(())
    }

    /// The number of nodes.
    pub fn nodes(&self) -> usize {
        self.nodes.len()
    }

    /// The position `(x, y)` (m) of `node`.
    ///
    /// # Errors
    ///
    /// [`IndexOutOfRange`](VibrationError::IndexOutOfRange) for a node of another model.
    ///
    /// ```
    /// use vibration::structures::FrameModel;
    /// let mut m = FrameModel::new();
    /// let a = m.node(2.0_f64, 3.0)?;
    /// assert_eq!(m.position(a)?, (2.0, 3.0));
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn position(&self, node: Node) -> Result<(T, T)> {
        let [x, y] = self.check(node)?;
        Ok((x, y))
    }

    /// A new node at `(x, y)` (m), free in its three DOF.
    ///
    /// # Errors
    ///
    /// [`NonFinite`](VibrationError::NonFinite) for a coordinate.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::structures::FrameModel;
    /// let mut m = FrameModel::new();
    /// assert!(m.node(f64::NAN, 0.0).is_err());
    /// assert_eq!(m.node(1.0, 2.0)?.index(), 0);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn node(&mut self, x: T, y: T) -> Result<Node> {
        let (x, y) = (finite("node x", x)?, finite("node y", y)?);
        self.nodes
            .try_reserve(1)
            .map_err(|_| too_large("frame nodes"))?;
        self.fixed
            .try_reserve(1)
            .map_err(|_| too_large("frame nodes"))?;
        self.nodes.push([x, y]);
        self.fixed.push([false; 3]);
        Ok(Node(self.nodes.len() - 1))
    }

    /// Fixes the `dofs` of `node` (a support: they are eliminated from the system).
    ///
    /// # Errors
    ///
    /// [`IndexOutOfRange`](VibrationError::IndexOutOfRange) for a node of another model.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::structures::{Dof, FrameModel};
    /// let mut m = FrameModel::<f64>::new();
    /// let pin = m.node(0.0, 0.0)?;
    /// m.fix(pin, &[Dof::Ux, Dof::Uy])?; // a pin: the rotation stays free
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn fix(&mut self, node: Node, dofs: &[Dof]) -> Result<()> {
        self.check(node)?;
        for d in dofs {
            self.fixed[node.0][d.offset()] = true;
        }
        Ok(())
    }

    /// A frame element from `a` to `b`: axial and Euler–Bernoulli bending stiffness of
    /// `section`, and its mass by `mass` (see [`FrameModel`]).
    ///
    /// # Errors
    ///
    /// [`NonPositive`](VibrationError::NonPositive) or
    /// [`NonFinite`](VibrationError::NonFinite) for E, A or I,
    /// [`Negative`](VibrationError::Negative) for the mass per length;
    /// [`NonPositive`](VibrationError::NonPositive) (`"element length"`) for coincident
    /// nodes; [`IndexOutOfRange`](VibrationError::IndexOutOfRange) for a node of another
    /// model; [`Overflow`](VibrationError::Overflow) if an entry is not representable.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::structures::{FrameModel, MassMatrix, Section};
    /// let s = Section { youngs_modulus: 2e11_f64, area: 1e-2, inertia: 1e-4, mass_per_length: 78.5 };
    /// let mut m = FrameModel::new();
    /// let (a, b) = (m.node(0.0, 0.0)?, m.node(3.0, 4.0)?);
    /// m.frame(a, b, s, MassMatrix::Consistent)?;
    /// assert!(m.frame(a, a, s, MassMatrix::Consistent).is_err());
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn frame(&mut self, a: Node, b: Node, section: Section<T>, mass: MassMatrix) -> Result<()> {
        let e = positive("Young's modulus", section.youngs_modulus)?;
        let area = positive("section area", section.area)?;
        let inertia = positive("second moment of area", section.inertia)?;
        let rho = non_negative("mass per length", section.mass_per_length)?;
        let g = self.geometry(a, b)?;
        let l = g.length;
        let (ea, ei) = (e * area / l, e * inertia / (l * l * l));
        let mut kl = [[T::zero(); 6]; 6];
        // Axial (local u at 0 and 3).
        pair(&mut kl, (0, 3), ea, -ea);
        bending(&mut kl, ei, l, [1, 2, 4, 5]);
        let ml = match mass {
            MassMatrix::Consistent => {
                let mut ml = [[T::zero(); 6]; 6];
                let axial = rho * l / T::lit(6.0);
                pair(&mut ml, (0, 3), axial * T::lit(2.0), axial);
                consistent_bending(&mut ml, rho * l / T::lit(420.0), l, [1, 2, 4, 5]);
                ml
            }
            MassMatrix::Lumped => lumped(rho * l, l, true),
        };
        self.add_element(a, b, &g, &kl, &ml)
    }

    /// `parts` frame elements from `a` to `b` (equal lengths, `parts − 1` new nodes
    /// between them, rigidly joined), as [`frame`](Self::frame); returns the nodes along
    /// the member, `a` first and `b` last.
    ///
    /// # Errors
    ///
    /// As [`frame`](Self::frame); [`NonPositive`](VibrationError::NonPositive)
    /// (`"parts"`) for 0 parts.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::structures::{FrameModel, MassMatrix, Section};
    /// let s = Section { youngs_modulus: 2e11_f64, area: 1e-2, inertia: 1e-4, mass_per_length: 78.5 };
    /// let mut m = FrameModel::new();
    /// let (a, b) = (m.node(0.0, 0.0)?, m.node(6.0, 0.0)?);
    /// let along = m.frame_subdivided(a, b, s, MassMatrix::Consistent, 4)?;
    /// assert_eq!(along.len(), 5);
    /// assert_eq!(m.position(along[1])?, (1.5, 0.0));
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn frame_subdivided(
        &mut self,
        a: Node,
        b: Node,
        section: Section<T>,
        mass: MassMatrix,
        parts: usize,
    ) -> Result<Vec<Node>> {
        if parts == 0 {
            return Err(VibrationError::NonPositive {
                name: "parts",
                value: 0.0,
            });
        }
        let ([xa, ya], [xb, yb]) = (self.check(a)?, self.check(b)?);
        let mut along = Vec::new();
        along
            .try_reserve_exact(parts + 1)
            .map_err(|_| too_large("member nodes"))?;
        along.push(a);
        for i in 1..parts {
            let t = T::lit(i as f64) / T::lit(parts as f64);
            along.push(self.node(xa + (xb - xa) * t, ya + (yb - ya) * t)?);
        }
        along.push(b);
        for w in along.windows(2) {
            self.frame(w[0], w[1], section, mass)?;
        }
        Ok(along)
    }

    /// A bar (truss member, pinned at both ends) from `a` to `b`: axial stiffness
    /// `EA/ℓ` (`axial_rigidity` EA in N), mass `mass_per_length` (kg/m) on the ends'
    /// translations (consistent: `ρAℓ/6 [2 1; 1 2]` along and across the bar).
    ///
    /// # Errors
    ///
    /// As [`frame`](Self::frame).
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::structures::{Dof, FrameModel, MassMatrix};
    /// use vibration::SecondOrderSystem;
    /// // A bar on two pins, the far one free along x: one axial mode.
    /// let mut m = FrameModel::new();
    /// let (a, b) = (m.node(0.0_f64, 0.0)?, m.node(2.0, 0.0)?);
    /// m.fix(a, &[Dof::Ux, Dof::Uy])?;
    /// m.fix(b, &[Dof::Uy])?;
    /// m.bar(a, b, 4e6, 3.0, MassMatrix::Lumped)?;
    /// let s = m.assemble()?;
    /// assert_eq!(s.system().dof(), 1); // u_x of b (no rotations in a truss)
    /// let w = s.system().natural_frequencies()?[0].value(); // √(k/m) = √(2e6/3)
    /// assert!((w - (2e6_f64 / 3.0).sqrt()).abs() < 1e-9 * w);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn bar(
        &mut self,
        a: Node,
        b: Node,
        axial_rigidity: T,
        mass_per_length: T,
        mass: MassMatrix,
    ) -> Result<()> {
        let ea = positive("axial rigidity", axial_rigidity)?;
        let rho = non_negative("mass per length", mass_per_length)?;
        let g = self.geometry(a, b)?;
        let l = g.length;
        let mut kl = [[T::zero(); 6]; 6];
        pair(&mut kl, (0, 3), ea / l, -ea / l);
        let ml = match mass {
            MassMatrix::Consistent => {
                let mut ml = [[T::zero(); 6]; 6];
                let q = rho * l / T::lit(6.0);
                // Along (local u) and across (local v) the bar.
                pair(&mut ml, (0, 3), q * T::lit(2.0), q);
                pair(&mut ml, (1, 4), q * T::lit(2.0), q);
                ml
            }
            MassMatrix::Lumped => lumped(rho * l, l, false),
        };
        self.add_element(a, b, &g, &kl, &ml)
    }

    /// An Euler–Bernoulli beam element from `a` to `b`, bending only: stiffness of
    /// `flexural_rigidity` EI (N·m²) across the member and mass `mass_per_length`
    /// (kg/m) on the ends' transverse translations and rotations (as the bending part of
    /// [`frame`](Self::frame)); no axial stiffness or mass, so a straight line of beams
    /// along x has only `u_y` and `θ_z` in the system.
    ///
    /// # Errors
    ///
    /// As [`frame`](Self::frame).
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::structures::{Dof, FrameModel, MassMatrix};
    /// let mut m = FrameModel::new();
    /// let (a, b) = (m.node(0.0_f64, 0.0)?, m.node(1.0, 0.0)?);
    /// m.fix(a, &Dof::ALL)?;
    /// m.beam(a, b, 1.0, 1.0, MassMatrix::Consistent)?;
    /// let s = m.assemble()?;
    /// assert_eq!(s.dof(b, Dof::Ux), None);
    /// assert_eq!((s.dof(b, Dof::Uy), s.dof(b, Dof::Rz)), (Some(0), Some(1)));
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn beam(
        &mut self,
        a: Node,
        b: Node,
        flexural_rigidity: T,
        mass_per_length: T,
        mass: MassMatrix,
    ) -> Result<()> {
        let g = self.geometry(a, b)?;
        self.beam_with(a, b, flexural_rigidity, mass_per_length, mass, g)
    }

    /// [`beam`](Self::beam) along +x with the element length `length` as given: the
    /// elements of a uniform mesh all `L/N` long, not the differences of its rounded node
    /// coordinates.
    pub(crate) fn beam_along_x(
        &mut self,
        (a, b): (Node, Node),
        flexural_rigidity: T,
        mass_per_length: T,
        length: T,
    ) -> Result<()> {
        self.check(a)?;
        self.check(b)?;
        let g = Geometry {
            length: positive("element length", length)?,
            c: T::one(),
            s: T::zero(),
        };
        self.beam_with(
            a,
            b,
            flexural_rigidity,
            mass_per_length,
            MassMatrix::Consistent,
            g,
        )
    }

    /// [`beam`](Self::beam) with the member's geometry `g`.
    fn beam_with(
        &mut self,
        a: Node,
        b: Node,
        flexural_rigidity: T,
        mass_per_length: T,
        mass: MassMatrix,
        g: Geometry<T>,
    ) -> Result<()> {
        let ei = positive("flexural rigidity", flexural_rigidity)?;
        let rho = non_negative("mass per length", mass_per_length)?;
        let l = g.length;
        let mut kl = [[T::zero(); 6]; 6];
        bending(&mut kl, ei / (l * l * l), l, [1, 2, 4, 5]);
        let ml = match mass {
            MassMatrix::Consistent => {
                let mut ml = [[T::zero(); 6]; 6];
                consistent_bending(&mut ml, rho * l / T::lit(420.0), l, [1, 2, 4, 5]);
                ml
            }
            MassMatrix::Lumped => {
                let mut ml = lumped(rho * l, l, true);
                // Bending only: no mass along the member.
                ml[0][0] = T::zero();
                ml[3][3] = T::zero();
                ml
            }
        };
        self.add_element(a, b, &g, &kl, &ml)
    }

    /// A spring of stiffness `k` (N/m, or N·m/rad for [`Dof::Rz`]) between DOF `dof` of
    /// nodes `a` and `b`.
    ///
    /// # Errors
    ///
    /// [`Negative`](VibrationError::Negative) or [`NonFinite`](VibrationError::NonFinite)
    /// for `k`; [`IndexOutOfRange`](VibrationError::IndexOutOfRange) for a node of another
    /// model.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::structures::{Dof, FrameModel};
    /// use vibration::SecondOrderSystem;
    /// // Two masses on springs, as a chain: x₀ grounded by k, x₁ on x₀ by k.
    /// let mut m = FrameModel::new();
    /// let (a, b) = (m.node(0.0_f64, 0.0)?, m.node(1.0, 0.0)?);
    /// m.spring_to_ground(a, Dof::Ux, 4.0)?;
    /// m.spring(a, b, Dof::Ux, 4.0)?;
    /// m.mass(a, Dof::Ux, 1.0)?;
    /// m.mass(b, Dof::Ux, 1.0)?;
    /// let s = m.assemble()?;
    /// assert_eq!(s.system().stiffness()[(0, 0)], 8.0);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn spring(&mut self, a: Node, b: Node, dof: Dof, k: T) -> Result<()> {
        let k = non_negative("spring stiffness", k)?;
        self.check(a)?;
        self.check(b)?;
        let (i, j) = (global(a, dof), global(b, dof));
        push_pair(&mut self.k, i, Some(j), k)
    }

    /// A spring of stiffness `k` from DOF `dof` of `node` to ground.
    ///
    /// # Errors
    ///
    /// As [`spring`](Self::spring).
    ///
    /// # Examples
    ///
    /// See [`spring`](Self::spring).
    pub fn spring_to_ground(&mut self, node: Node, dof: Dof, k: T) -> Result<()> {
        let k = non_negative("spring stiffness", k)?;
        self.check(node)?;
        push_pair(&mut self.k, global(node, dof), None, k)
    }

    /// A dashpot of coefficient `c` (N·s/m, or N·m·s/rad) between DOF `dof` of nodes
    /// `a` and `b`.
    ///
    /// # Errors
    ///
    /// As [`spring`](Self::spring), for `c`.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::structures::{Dof, FrameModel};
    /// let mut m = FrameModel::new();
    /// let (a, b) = (m.node(0.0_f64, 0.0)?, m.node(1.0, 0.0)?);
    /// m.spring_to_ground(a, Dof::Ux, 4.0)?;
    /// m.spring(a, b, Dof::Ux, 4.0)?;
    /// m.dashpot(a, b, Dof::Ux, 0.5)?;
    /// m.mass(a, Dof::Ux, 1.0)?;
    /// m.mass(b, Dof::Ux, 1.0)?;
    /// let s = m.assemble()?;
    /// assert_eq!(s.system().damping()[(0, 1)], -0.5);
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn dashpot(&mut self, a: Node, b: Node, dof: Dof, c: T) -> Result<()> {
        let c = non_negative("dashpot coefficient", c)?;
        self.check(a)?;
        self.check(b)?;
        let (i, j) = (global(a, dof), global(b, dof));
        push_pair(&mut self.c, i, Some(j), c)
    }

    /// A dashpot of coefficient `c` from DOF `dof` of `node` to ground.
    ///
    /// # Errors
    ///
    /// As [`spring`](Self::spring), for `c`.
    ///
    /// # Examples
    ///
    /// See [`dashpot`](Self::dashpot).
    pub fn dashpot_to_ground(&mut self, node: Node, dof: Dof, c: T) -> Result<()> {
        let c = non_negative("dashpot coefficient", c)?;
        self.check(node)?;
        push_pair(&mut self.c, global(node, dof), None, c)
    }

    /// A point mass `m` (kg, on [`Dof::Ux`] or [`Dof::Uy`]) or rotary inertia (kg·m², on
    /// [`Dof::Rz`]) at `node`; a mass that moves in both directions is two calls.
    ///
    /// # Errors
    ///
    /// As [`spring`](Self::spring), for `m`.
    ///
    /// # Examples
    ///
    /// See [`spring`](Self::spring).
    pub fn mass(&mut self, node: Node, dof: Dof, m: T) -> Result<()> {
        let m = non_negative("point mass", m)?;
        self.check(node)?;
        let i = global(node, dof);
        push(&mut self.m, i, i, m)
    }

    /// Rayleigh damping `C = αM + βK` (`alpha` in 1/s, `beta` in s) added, at assembly,
    /// to the dashpots' (replacing any earlier call's).
    ///
    /// # Errors
    ///
    /// [`Negative`](VibrationError::Negative) or [`NonFinite`](VibrationError::NonFinite).
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::structures::{Dof, FrameModel};
    /// use vibration::system::DampingStructure;
    /// use vibration::SecondOrderSystem;
    /// let mut m = FrameModel::new();
    /// let a = m.node(0.0_f64, 0.0)?;
    /// m.spring_to_ground(a, Dof::Ux, 4.0)?;
    /// m.mass(a, Dof::Ux, 1.0)?;
    /// m.rayleigh_damping(0.2, 0.01)?;
    /// let s = m.assemble()?;
    /// assert_eq!(s.system().damping_structure(), DampingStructure::Rayleigh { alpha: 0.2, beta: 0.01 });
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn rayleigh_damping(&mut self, alpha: T, beta: T) -> Result<()> {
        let alpha = non_negative("Rayleigh alpha", alpha)?;
        let beta = non_negative("Rayleigh beta", beta)?;
        self.rayleigh = Some((alpha, beta));
        Ok(())
    }

    /// The system over the free degrees of freedom that an element or mass reaches,
    /// numbered node by node (`uₓ, u_y, θ_z`), its matrices assembled from the element
    /// entries (duplicates summed) in sparse or banded storage: `O(entries)` time and
    /// memory, checked as [`MdofSystem::from_symmetric`] checks them. With dashpots and
    /// Rayleigh damping both, `C` is their sum (a general damping matrix).
    ///
    /// # Errors
    ///
    /// [`Empty`](VibrationError::Empty) if no degree of freedom is left;
    /// [`NotPositiveDefinite`](VibrationError::NotPositiveDefinite) (`"mass matrix"`)
    /// if a free DOF has stiffness but no mass; [`TooLarge`](VibrationError::TooLarge);
    /// [`Overflow`](VibrationError::Overflow); as [`MdofSystem::from_symmetric`].
    ///
    /// # Examples
    ///
    /// See [`FrameModel`].
    pub fn assemble(&self) -> Result<FrameSystem<T>> {
        let total = self
            .nodes
            .len()
            .checked_mul(3)
            .ok_or(too_large("frame DOF"))?;
        let mut reached = vec![false; total];
        for &(i, j, v) in self.k.iter().chain(&self.m).chain(&self.c) {
            if i == j && v != T::zero() {
                reached[i] = true;
            }
        }
        let mut map = Vec::new();
        map.try_reserve_exact(total)
            .map_err(|_| too_large("frame DOF"))?;
        let mut n = 0;
        for (g, &r) in reached.iter().enumerate() {
            if r && !self.fixed[g / 3][g % 3] {
                map.push(Some(n));
                n += 1;
            } else {
                map.push(None);
            }
        }
        if n == 0 {
            return Err(VibrationError::Empty {
                name: "frame degrees of freedom",
            });
        }
        let reduce = |entries: &[(usize, usize, T)]| -> Result<SymmetricMatrix<T>> {
            let mut kept = Vec::new();
            kept.try_reserve_exact(entries.len())
                .map_err(|_| too_large("frame matrix entries"))?;
            kept.extend(
                entries
                    .iter()
                    .filter_map(|&(i, j, v)| match (map[i], map[j]) {
                        (Some(a), Some(b)) => Some((a, b, v)),
                        _ => None,
                    }),
            );
            SymmetricMatrix::from_triplets(n, &kept)
        };
        let (m, k, dashpots) = (reduce(&self.m)?, reduce(&self.k)?, reduce(&self.c)?);
        let system = match self.rayleigh {
            Some((alpha, beta)) if dashpots.is_zero() => {
                MdofSystem::from_symmetric(m, dashpots, k)?.with_rayleigh_damping(alpha, beta)?
            }
            Some((alpha, beta)) => {
                let c =
                    SymmetricMatrix::combination(&[(T::one(), &dashpots), (alpha, &m), (beta, &k)])
                        .map_err(|_| VibrationError::Overflow {
                            quantity: "frame damping matrix",
                        })?;
                MdofSystem::from_symmetric(m, c, k)?
            }
            None => MdofSystem::from_symmetric(m, dashpots, k)?,
        };
        Ok(FrameSystem {
            system,
            map,
            nodes: self.nodes.clone(),
        })
    }

    /// The node's coordinates, or an error for a node of another model.
    fn check(&self, node: Node) -> Result<[T; 2]> {
        self.nodes
            .get(node.0)
            .copied()
            .ok_or(VibrationError::IndexOutOfRange {
                name: "node",
                index: node.0,
                len: self.nodes.len(),
            })
    }

    /// The length and direction cosines of the member `a → b`.
    fn geometry(&self, a: Node, b: Node) -> Result<Geometry<T>> {
        let ([xa, ya], [xb, yb]) = (self.check(a)?, self.check(b)?);
        let (dx, dy) = (xb - xa, yb - ya);
        let length = representable("element length", dx.hypot(dy))?;
        let length = positive("element length", length)?;
        Ok(Geometry {
            length,
            c: dx / length,
            s: dy / length,
        })
    }

    /// Adds the element of local stiffness `kl` and mass `ml` (over `u₁ v₁ θ₁ u₂ v₂ θ₂`,
    /// local axes) between `a` and `b`, rotated to the global axes: `Tᵀ A T`. Entries
    /// that are exactly zero are not stored.
    fn add_element(
        &mut self,
        a: Node,
        b: Node,
        g: &Geometry<T>,
        kl: &[[T; 6]; 6],
        ml: &[[T; 6]; 6],
    ) -> Result<()> {
        let (kg, mg) = (g.rotate(kl), g.rotate(ml));
        let dofs = [
            3 * a.0,
            3 * a.0 + 1,
            3 * a.0 + 2,
            3 * b.0,
            3 * b.0 + 1,
            3 * b.0 + 2,
        ];
        if !(kg.iter().flatten().all(|x| x.finite()) && mg.iter().flatten().all(|x| x.finite())) {
            return Err(VibrationError::Overflow {
                quantity: "frame element matrix",
            });
        }
        for (p, &i) in dofs.iter().enumerate() {
            for (q, &j) in dofs.iter().enumerate() {
                push(&mut self.k, i, j, kg[p][q])?;
                push(&mut self.m, i, j, mg[p][q])?;
            }
        }
        Ok(())
    }
}

/// A member's length and direction cosines.
struct Geometry<T> {
    length: T,
    c: T,
    s: T,
}

impl<T: Real> Geometry<T> {
    /// `Tᵀ A T` for `T = diag(R, R)`, `R = [c s 0; −s c 0; 0 0 1]` (global to local).
    fn rotate(&self, a: &[[T; 6]; 6]) -> [[T; 6]; 6] {
        let (c, s) = (self.c, self.s);
        // Row p of T: local component p in global components.
        let mut t = [[T::zero(); 6]; 6];
        for base in [0, 3] {
            t[base][base] = c;
            t[base][base + 1] = s;
            t[base + 1][base] = -s;
            t[base + 1][base + 1] = c;
            t[base + 2][base + 2] = T::one();
        }
        let mut at = [[T::zero(); 6]; 6];
        for p in 0..6 {
            for q in 0..6 {
                at[p][q] = (0..6).fold(T::zero(), |acc, r| acc + a[p][r] * t[r][q]);
            }
        }
        let mut out = [[T::zero(); 6]; 6];
        for p in 0..6 {
            for q in 0..6 {
                out[p][q] = (0..6).fold(T::zero(), |acc, r| acc + t[r][p] * at[r][q]);
            }
        }
        // Exactly symmetric (the two triangles round alike).
        for p in 0..6 {
            for q in 0..p {
                out[q][p] = out[p][q];
            }
        }
        out
    }
}

/// Sets `[d o; o d]` at local indices `(p, r)`.
fn pair<T: Real>(a: &mut [[T; 6]; 6], (p, r): (usize, usize), d: T, o: T) {
    a[p][p] = d;
    a[r][r] = d;
    a[p][r] = o;
    a[r][p] = o;
}

/// Adds `f [12 6ℓ −12 6ℓ; 6ℓ 4ℓ² −6ℓ 2ℓ²; −12 −6ℓ 12 −6ℓ; 6ℓ 2ℓ² −6ℓ 4ℓ²]` (`f = EI/ℓ³`)
/// at local indices `at` (`v₁ θ₁ v₂ θ₂`).
fn bending<T: Real>(a: &mut [[T; 6]; 6], f: T, l: T, at: [usize; 4]) {
    let e = [
        [12.0, 6.0, -12.0, 6.0],
        [6.0, 4.0, -6.0, 2.0],
        [-12.0, -6.0, 12.0, -6.0],
        [6.0, 2.0, -6.0, 4.0],
    ];
    hermite(a, f, l, at, &e);
}

/// Adds `f [156 22ℓ 54 −13ℓ; 22ℓ 4ℓ² 13ℓ −3ℓ²; 54 13ℓ 156 −22ℓ; −13ℓ −3ℓ² −22ℓ 4ℓ²]`
/// (`f = ρAℓ/420`) at local indices `at`.
fn consistent_bending<T: Real>(a: &mut [[T; 6]; 6], f: T, l: T, at: [usize; 4]) {
    let e = [
        [156.0, 22.0, 54.0, -13.0],
        [22.0, 4.0, 13.0, -3.0],
        [54.0, 13.0, 156.0, -22.0],
        [-13.0, -3.0, -22.0, 4.0],
    ];
    hermite(a, f, l, at, &e);
}

/// Adds `f eₚq ℓ^(rotations among p, q)`: a Hermite element matrix's powers of ℓ.
fn hermite<T: Real>(a: &mut [[T; 6]; 6], f: T, l: T, at: [usize; 4], e: &[[f64; 4]; 4]) {
    for p in 0..4 {
        for q in 0..4 {
            let power = match (p % 2) + (q % 2) {
                0 => T::one(),
                1 => l,
                _ => l * l,
            };
            a[at[p]][at[q]] += f * T::lit(e[p][q]) * power;
        }
    }
}

/// The lumped (HRZ) mass of an element of mass `total` and length `l`: half on each
/// end's translations, and `total ℓ²/78` on each rotation if `rotations`.
fn lumped<T: Real>(total: T, l: T, rotations: bool) -> [[T; 6]; 6] {
    let mut m = [[T::zero(); 6]; 6];
    let half = total / T::lit(2.0);
    for i in [0, 1, 3, 4] {
        m[i][i] = half;
    }
    if rotations {
        let r = total * l * l / T::lit(78.0);
        m[2][2] = r;
        m[5][5] = r;
    }
    m
}

/// The global index of `dof` at `node`.
fn global(node: Node, dof: Dof) -> usize {
    3 * node.0 + dof.offset()
}

/// Appends the entry `(i, j, v)` unless `v` is zero.
fn push<T: Real>(to: &mut Vec<(usize, usize, T)>, i: usize, j: usize, v: T) -> Result<()> {
    if v != T::zero() {
        to.try_reserve(1)
            .map_err(|_| too_large("frame matrix entries"))?;
        to.push((i, j, v));
    }
    Ok(())
}

/// Appends `v [1 −1; −1 1]` between `i` and `j`, or `v` at `(i, i)` to ground.
fn push_pair<T: Real>(
    to: &mut Vec<(usize, usize, T)>,
    i: usize,
    j: Option<usize>,
    v: T,
) -> Result<()> {
    push(to, i, i, v)?;
    if let Some(j) = j {
        push(to, j, j, v)?;
        push(to, i, j, -v)?;
        push(to, j, i, -v)?;
    }
    Ok(())
}

fn too_large(name: &'static str) -> VibrationError {
    VibrationError::TooLarge {
        name,
        requested: usize::MAX,
    }
}

/// An assembled [`FrameModel`]: its system and the numbering of its degrees of freedom.
///
/// A `FrameSystem` is a [`SecondOrderSystem`](crate::SecondOrderSystem) (delegating to
/// its [`MdofSystem`]): every analysis takes it directly.
///
/// # Examples
///
/// See [`FrameModel`].
#[derive(Debug, Clone)]
pub struct FrameSystem<T: Real> {
    system: MdofSystem<T>,
    /// The system index of each global DOF `3 node + offset`, `None` if not in it.
    map: Vec<Option<usize>>,
    nodes: Vec<[T; 2]>,
}

impl<T: Real> FrameSystem<T> {
    /// The system `M x'' + C x' + K x = f` over the free degrees of freedom.
    pub fn system(&self) -> &MdofSystem<T> {
        &self.system
    }

    /// The system, by value.
    pub fn into_system(self) -> MdofSystem<T> {
        self.system
    }

    /// The system index of `dof` at `node`, `None` if it is fixed or nothing reaches it.
    ///
    /// ```
    /// use vibration::structures::{Dof, FrameModel};
    /// let mut m = FrameModel::new();
    /// let a = m.node(0.0_f64, 0.0)?;
    /// m.spring_to_ground(a, Dof::Uy, 1.0)?;
    /// m.mass(a, Dof::Uy, 1.0)?;
    /// let s = m.assemble()?;
    /// assert_eq!((s.dof(a, Dof::Ux), s.dof(a, Dof::Uy)), (None, Some(0)));
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn dof(&self, node: Node, dof: Dof) -> Option<usize> {
        self.map.get(global(node, dof)).copied().flatten()
    }

    /// The number of nodes of the model.
    pub fn nodes(&self) -> usize {
        self.nodes.len()
    }

    /// The position `(x, y)` (m) of `node`, `None` for a node of another model.
    pub fn position(&self, node: Node) -> Option<(T, T)> {
        self.nodes.get(node.0).map(|&[x, y]| (x, y))
    }

    /// The influence vector `ι` of a rigid ground translation along `direction`: 1 at
    /// every system DOF of that translation, 0 elsewhere (rotations included), so that
    /// the ground acceleration `a_g` loads the structure with `−M ι a_g`
    /// ([`Influence::ground_acceleration`](crate::forcing::Influence::ground_acceleration)).
    /// A rigid translation moves every node so, whatever the elements.
    ///
    /// # Examples
    ///
    /// See [`FrameModel`].
    pub fn influence(&self, direction: Direction) -> Vec<T> {
        let offset = match direction {
            Direction::X => 0,
            Direction::Y => 1,
        };
        let mut iota = vec![T::zero(); self.system.dof()];
        for (g, slot) in self.map.iter().enumerate() {
            if let Some(i) = slot
                && g % 3 == offset
            {
                iota[*i] = T::one();
            }
        }
        iota
    }
}

crate::structures::delegate_second_order!(FrameSystem);
