//! `impl_second_order_system!`: the [`SecondOrderSystem`](crate::SecondOrderSystem)
//! implementation of a one-degree-of-freedom model, written from its `m`, `c`, `k`.

/// Implements [`SecondOrderSystem`](crate::SecondOrderSystem) for a type that implements
/// [`ScalarSystem`](crate::ScalarSystem), from its `mass()`, `damping()` and
/// `stiffness()`: scalar coordinates, 1×1 matrices, the acceleration
/// `(f − c v − k x)/m`
/// (`(f − c v − k x)/m` where the row over- or underflows), the operators `m x`, `c v`, `k x`, `r/m`, the damping structure,
/// the energies and the natural frequency. Every model of the crate
/// with one degree of freedom uses it.
///
/// Two forms: `impl_second_order_system!(MyModel<T>)` for a type generic over
/// `T: Real`, and `impl_second_order_system!(MyModel, f64)` for a type with a fixed
/// scalar.
///
/// # Examples
///
/// Your own model, a pendulum linearised about its lowest point (`m = mℓ²`, `k = mgℓ`):
///
/// ```
/// use vibration::{analytic::FreeResponse, impl_second_order_system, ScalarSystem};
///
/// struct Pendulum {
///     mass: f64,   // kg
///     length: f64, // m
/// }
///
/// impl ScalarSystem<f64> for Pendulum {
///     fn mass(&self) -> f64 {
///         self.mass * self.length * self.length // moment of inertia, kg·m²
///     }
///     fn damping(&self) -> f64 {
///         0.0
///     }
///     fn stiffness(&self) -> f64 {
///         self.mass * 9.81 * self.length // N·m/rad
///     }
/// }
/// impl_second_order_system!(Pendulum, f64);
///
/// let p = Pendulum { mass: 2.0, length: 9.81 };
/// assert!((p.natural_frequency().value() - 1.0).abs() < 1e-15); // √(g/ℓ) rad/s
/// let swing = FreeResponse::new(&p, 0.1, 0.0)?; // 0.1 rad from rest
/// assert!((swing.at(std::f64::consts::PI)?.x + 0.1).abs() < 1e-15);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
///
/// And generic over the scalar:
///
/// ```
/// use vibration::{impl_second_order_system, Real, ScalarSystem, SecondOrderSystem};
///
/// struct Spring<T> {
///     k: T,
/// }
/// impl<T: Real> ScalarSystem<T> for Spring<T> {
///     fn mass(&self) -> T {
///         T::one()
///     }
///     fn damping(&self) -> T {
///         T::zero()
///     }
///     fn stiffness(&self) -> T {
///         self.k
///     }
/// }
/// impl_second_order_system!(Spring<T>);
///
/// assert_eq!(Spring { k: 4.0_f32 }.natural_frequencies()?[0].value(), 2.0);
/// assert_eq!(Spring { k: 9.0_f64 }.potential_energy(&1.0), 4.5);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[macro_export]
macro_rules! impl_second_order_system {
    ($ty:ident < $t:ident >) => {
        impl<$t: $crate::Real> $crate::SecondOrderSystem<$t> for $ty<$t> {
            $crate::__scalar_second_order_body!($t);
        }
    };
    ($ty:ty, $t:ty) => {
        impl $crate::SecondOrderSystem<$t> for $ty {
            $crate::__scalar_second_order_body!($t);
        }
    };
}

/// The body of [`impl_second_order_system!`]; not public API.
#[doc(hidden)]
#[macro_export]
macro_rules! __scalar_second_order_body {
    ($t:ty) => {
        $crate::__scalar_second_order_body!($t, |_: &Self| None);
    };
    ($t:ty, $row:expr) => {
        type Coords = $t;
        #[inline]
        fn dof(&self) -> usize {
            1
        }
        #[inline]
        fn zero_coords(&self) -> $t {
            <$t as $crate::Real>::lit(0.0)
        }
        fn mass_matrix(&self) -> $crate::nalgebra::DMatrix<$t> {
            $crate::nalgebra::DMatrix::from_element(1, 1, $crate::ScalarSystem::mass(self))
        }
        fn damping_matrix(&self) -> $crate::nalgebra::DMatrix<$t> {
            $crate::nalgebra::DMatrix::from_element(1, 1, $crate::ScalarSystem::damping(self))
        }
        fn stiffness_matrix(&self) -> $crate::nalgebra::DMatrix<$t> {
            $crate::nalgebra::DMatrix::from_element(1, 1, $crate::ScalarSystem::stiffness(self))
        }
        #[inline]
        fn acceleration(&self, x: &$t, v: &$t, f: &$t, a: &mut $t) {
            // By the state equations' row `[1/m, k/m, c/m]` where the model keeps one
            // (no division, and the velocity, which an integrator's stage has last,
            // last), else by the division.
            let row: Option<[$t; 3]> = ($row)(self);
            *a = match row {
                Some([inv_m, k_m, c_m]) => (*f * inv_m - k_m * *x) - c_m * *v,
                None => {
                    (*f - $crate::ScalarSystem::damping(self) * *v
                        - $crate::ScalarSystem::stiffness(self) * *x)
                        / $crate::ScalarSystem::mass(self)
                }
            };
        }
        #[inline]
        fn damping_structure(&self) -> $crate::system::DampingStructure<$t> {
            if $crate::ScalarSystem::damping(self) == <$t as $crate::Real>::lit(0.0) {
                $crate::system::DampingStructure::Undamped
            } else {
                $crate::system::DampingStructure::General
            }
        }
        #[inline]
        fn mul_mass(&self, x: &$t, out: &mut $t) {
            *out = $crate::ScalarSystem::mass(self) * *x;
        }
        #[inline]
        fn mul_damping(&self, v: &$t, out: &mut $t) {
            *out = $crate::ScalarSystem::damping(self) * *v;
        }
        #[inline]
        fn mul_stiffness(&self, x: &$t, out: &mut $t) {
            *out = $crate::ScalarSystem::stiffness(self) * *x;
        }
        #[inline]
        fn solve_mass(&self, r: &$t, out: &mut $t) {
            *out = *r / $crate::ScalarSystem::mass(self);
        }
        #[inline]
        fn kinetic_energy(&self, v: &$t) -> $t {
            <$t as $crate::Real>::lit(0.5) * $crate::ScalarSystem::mass(self) * *v * *v
        }
        #[inline]
        fn potential_energy(&self, x: &$t) -> $t {
            <$t as $crate::Real>::lit(0.5) * $crate::ScalarSystem::stiffness(self) * *x * *x
        }
        fn natural_frequencies(&self) -> $crate::Result<Vec<$crate::units::RadPerSec<$t>>> {
            Ok(vec![$crate::ScalarSystem::natural_frequency(self)])
        }
    };
}
