//! The scalar bound shared by every type in the crate.

use core::fmt::{Debug, Display, LowerExp};

/// A real floating-point scalar: implemented for [`f32`] and [`f64`], and only for them.
///
/// Every type of the crate is generic over `T: Real`, so one bound is all a user ever
/// writes. It builds on [`nalgebra::RealField`] (which brings `sqrt`, `exp`, `sin`, `cos`,
/// `atan2`, … and the matrix decompositions used by MDOF systems) and adds the few
/// helpers the crate needs to write constants and report errors.
///
/// The trait is **sealed**: its private supertrait is implemented for `f32` and `f64`
/// alone, so no other crate can implement `Real`. Use it as a bound; the crate's
/// tolerances and series thresholds are derived for these two formats, and methods may
/// be added to the trait without breaking code outside the crate.
///
/// # Examples
///
/// ```
/// use vibration::Real;
///
/// fn half<T: Real>(x: T) -> T {
///     x * T::lit(0.5)
/// }
/// assert_eq!(half(3.0_f64), 1.5);
/// assert_eq!(half(3.0_f32), 1.5);
/// assert_eq!(2.5_f32.to_f64(), 2.5);
/// ```
#[diagnostic::on_unimplemented(
    message = "`{Self}` is not a floating-point scalar: the crate computes in `f32` or `f64`",
    label = "expected `f64` or `f32` here",
    note = "write float literals (`20.0`, not `20`), or fix the type with `vibration::prelude` (f64 aliases) or a suffix (`20.0_f64`)"
)]
pub trait Real:
    sealed::Sealed + nalgebra::RealField + Copy + Debug + Display + LowerExp + Send + Sync + 'static
{
    /// Converts an `f64` literal to `Self` (rounding to nearest for `f32`).
    ///
    /// ```
    /// use vibration::Real;
    /// assert_eq!(f32::lit(0.1), 0.1_f32);
    /// ```
    fn lit(x: f64) -> Self;
    /// Converts `self` to `f64` exactly (used in error values and reports).
    ///
    /// ```
    /// use vibration::Real;
    /// assert_eq!(0.1_f32.to_f64(), 0.1_f32 as f64);
    /// ```
    fn to_f64(self) -> f64;
    /// The machine epsilon of the type (`2⁻⁵²` for `f64`, `2⁻²³` for `f32`).
    ///
    /// ```
    /// use vibration::Real;
    /// assert_eq!(<f64 as Real>::epsilon(), f64::EPSILON);
    /// ```
    fn epsilon() -> Self;
    /// The smallest positive normal value (`f64::MIN_POSITIVE`, `f32::MIN_POSITIVE`).
    ///
    /// ```
    /// use vibration::Real;
    /// assert_eq!(f32::min_positive(), f32::MIN_POSITIVE);
    /// ```
    fn min_positive() -> Self;
    /// `true` if `self` is neither infinite nor NaN.
    ///
    /// ```
    /// use vibration::Real;
    /// assert!(1e300_f64.finite() && !f64::NAN.finite() && !f32::INFINITY.finite());
    /// ```
    fn finite(self) -> bool;
}

mod sealed {
    /// The private supertrait of [`Real`](super::Real): only `f32` and `f64` have it.
    pub trait Sealed {}
    impl Sealed for f32 {}
    impl Sealed for f64 {}
}

macro_rules! impl_real {
    ($t:ty) => {
        impl Real for $t {
            #[inline(always)]
            fn lit(x: f64) -> Self {
                x as $t
            }
            #[inline(always)]
            fn to_f64(self) -> f64 {
                self as f64
            }
            #[inline(always)]
            fn epsilon() -> Self {
                <$t>::EPSILON
            }
            #[inline(always)]
            fn min_positive() -> Self {
                <$t>::MIN_POSITIVE
            }
            #[inline(always)]
            fn finite(self) -> bool {
                <$t>::is_finite(self)
            }
        }
    };
}

impl_real!(f32);
impl_real!(f64);
