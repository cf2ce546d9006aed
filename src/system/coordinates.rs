use crate::Real;
use nalgebra::{DVector, SVector};

/// Generalized coordinates of a system: a scalar for one degree of freedom, a static
/// vector (`SVector<T, N>`) when the size is known at compile time, a `DVector<T>`
/// otherwise.
///
/// Integrators and other generic code read and write coordinates through slices, so one
/// algorithm serves every size without allocating.
///
/// # Examples
///
/// ```
/// use vibration::system::Coordinates;
/// use nalgebra::Vector2;
///
/// let mut x = Vector2::new(1.0_f64, 2.0);
/// x.as_mut_slice()[1] = 5.0;
/// assert_eq!(Coordinates::as_slice(&x), &[1.0, 5.0]);
/// assert_eq!(Coordinates::<f64>::as_slice(&3.0_f64), &[3.0]);
/// ```
pub trait Coordinates<T>: Clone + core::fmt::Debug {
    /// The number of coordinates, where the type fixes it (`Some(1)` for a scalar,
    /// `Some(N)` for `SVector<T, N>`), `None` where a value decides (`DVector<T>`, and
    /// by default). Generic code may pick a path by it at compile time; every value's
    /// slice must then have this length.
    ///
    /// ```
    /// use vibration::system::Coordinates;
    /// assert_eq!(<f64 as Coordinates<f64>>::LEN, Some(1));
    /// assert_eq!(<nalgebra::Vector2<f64> as Coordinates<f64>>::LEN, Some(2));
    /// assert_eq!(<nalgebra::DVector<f64> as Coordinates<f64>>::LEN, None);
    /// ```
    const LEN: Option<usize> = None;

    /// The coordinates as a slice, one entry per degree of freedom.
    ///
    /// ```
    /// use vibration::system::Coordinates;
    /// let x = nalgebra::DVector::from_vec(vec![1.0_f64, 2.0, 3.0]);
    /// assert_eq!(Coordinates::as_slice(&x).len(), 3);
    /// ```
    fn as_slice(&self) -> &[T];
    /// The coordinates as a mutable slice.
    ///
    /// ```
    /// use vibration::system::Coordinates;
    /// let mut x = 1.0_f64;
    /// Coordinates::<f64>::as_mut_slice(&mut x)[0] = 4.0;
    /// assert_eq!(x, 4.0);
    /// ```
    fn as_mut_slice(&mut self) -> &mut [T];
}

impl<T: Real> Coordinates<T> for T {
    const LEN: Option<usize> = Some(1);
    #[inline]
    fn as_slice(&self) -> &[T] {
        core::slice::from_ref(self)
    }
    #[inline]
    fn as_mut_slice(&mut self) -> &mut [T] {
        core::slice::from_mut(self)
    }
}

impl<T: Real, const N: usize> Coordinates<T> for SVector<T, N> {
    const LEN: Option<usize> = Some(N);
    #[inline]
    fn as_slice(&self) -> &[T] {
        nalgebra::Matrix::as_slice(self)
    }
    #[inline]
    fn as_mut_slice(&mut self) -> &mut [T] {
        nalgebra::Matrix::as_mut_slice(self)
    }
}

impl<T: Real> Coordinates<T> for DVector<T> {
    #[inline]
    fn as_slice(&self) -> &[T] {
        nalgebra::Matrix::as_slice(self)
    }
    #[inline]
    fn as_mut_slice(&mut self) -> &mut [T] {
        nalgebra::Matrix::as_mut_slice(self)
    }
}
