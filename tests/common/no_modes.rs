//! Dynamics that hide a linear system's modes, as a nonlinear model does: no stability
//! check runs on them.

use vibration::integrate::Dynamics;

/// Dynamics `D` with its acceleration and energy, but no
/// [`mode_bound`](Dynamics::mode_bound).
pub struct NoModes<D>(pub D);

impl<D: Dynamics<f64>> Dynamics<f64> for NoModes<D> {
    type Coords = D::Coords;
    fn dof(&self) -> usize {
        self.0.dof()
    }
    fn zero_coords(&self) -> D::Coords {
        self.0.zero_coords()
    }
    fn acceleration(&mut self, t: f64, x: &D::Coords, v: &D::Coords, a: &mut D::Coords) {
        self.0.acceleration(t, x, v, a)
    }
    fn velocity_independent(&self) -> bool {
        self.0.velocity_independent()
    }
    fn energy(&self, x: &D::Coords, v: &D::Coords) -> f64 {
        self.0.energy(x, v)
    }
}
