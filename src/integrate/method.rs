//! The run-time choice of method: one list of every method the crate has, from which
//! the [`Method`] enum, its dispatch and its names are made.

use super::driver::solve::Solve;
use super::embedded::{EmbeddedPair, PairInfo};
use super::output::Recorder;
use super::{
    Adaptive, Dop853, Dopri5, Esdirk436, ExplicitEuler, Fixed, GeneralizedAlpha, HhtAlpha,
    LinearDynamics, Newmark, RungeKutta4, Scheme, SemiImplicitEuler, Simulation, StateTransition,
    Stats, VelocityVerlet,
};
use crate::Real;
use crate::error::{Result, VibrationError};

/// What the method list reads of an adaptive pair: its [`PairInfo`].
trait Pair<T> {
    fn pair_info(&self) -> PairInfo;
}

impl<T: Real, P: EmbeddedPair<T>> Pair<T> for P {
    fn pair_info(&self) -> PairInfo {
        self.info()
    }
}

impl<T: Real> Pair<T> for Esdirk436 {
    fn pair_info(&self) -> PairInfo {
        self.info()
    }
}

/// The methods: fixed-step ones (`Variant: type = its default`) and adaptive ones
/// (`Variant: type`, at the given tolerances). Everything else in this file, and the
/// `with_step` of each fixed-step type, is made from this list.
macro_rules! methods {
    (
        fixed { $( $fv:ident : $fty:ty = $fdef:expr ),* $(,)? }
        adaptive { $( $av:ident : $pty:ty ),* $(,)? }
    ) => {
        /// Any method of the crate with its step control, chosen at run time (from a
        /// configuration file, a command line, a loop over methods), for a
        /// [`LinearDynamics`] (the implicit variants factor its matrices; for a
        /// nonlinear [`Dynamics`](super::Dynamics), use the explicit method types
        /// directly).
        ///
        /// It runs the chosen method's own code, so it gives the same numbers, bit for
        /// bit, as the static type; the cost is one `match` per run.
        ///
        /// # Examples
        ///
        /// ```
        /// use vibration::integrate::{Method, Output, RungeKutta4, Simulation};
        /// use vibration::prelude::*;
        /// let s = MassSpringDamper::new(1.0, 0.4, 25.0)?;
        /// let f = Harmonic::cosine(2.0, 4.5)?;
        /// let mut sim = Simulation::new(&s, &f).initial(0.1, 0.0).span(0.0, 5.0)?;
        /// let chosen = Method::by_name("RK4", 1e-3, 1e-9, 1e-9)?;
        /// let a = sim.run(&chosen, Output::steps())?;
        /// let b = sim.run(&RungeKutta4.with_step(1e-3), Output::steps())?;
        /// assert_eq!(a.last(), b.last()); // identical
        /// for m in Method::all(1e-3, 1e-9, 1e-9)? {
        ///     let _ = sim.run(&m, Output::steps()); // every method (velocity Verlet refuses the damper)
        /// }
        /// # Ok::<(), vibration::VibrationError>(())
        /// ```
        #[derive(Debug, Clone, PartialEq)]
        #[non_exhaustive]
        pub enum Method<T = f64> {
            $(
                #[doc = concat!("[`", stringify!($fv), "`] at its step.")]
                $fv(Fixed<T, $fty>),
            )*
            $(
                #[doc = concat!("[`", stringify!($av), "`](super::", stringify!($av), ") at its tolerances.")]
                $av(Adaptive<T, $pty>),
            )*
        }

        impl<T: Real> Method<T> {
            /// Every method's name, in the order of [`all`](Self::all): what
            /// [`by_name`](Self::by_name) takes and [`name`](Self::name) gives.
            ///
            /// ```
            /// use vibration::integrate::Method;
            /// assert!(Method::<f64>::names().any(|n| n == "DOP853"));
            /// ```
            pub fn names() -> impl Iterator<Item = &'static str> {
                [
                    $( <$fty as Scheme<T>>::info(&$fdef).name, )*
                    $( Pair::<T>::pair_info(&<$pty>::default()).name, )*
                ]
                .into_iter()
            }

            /// Every method with its default parameters (Newmark's average
            /// acceleration, HHT-α at α = −0.1, generalized-α at ρ∞ = 0.8, exact
            /// stepping with the first-order hold): the fixed-step ones at step `h`
            /// (s), the adaptive ones at tolerances `rtol`, `atol`.
            ///
            /// # Errors
            ///
            /// [`InvalidTolerance`](VibrationError::InvalidTolerance) for bad
            /// tolerances (the step is checked by a run).
            ///
            /// # Examples
            ///
            /// See [`Method`].
            pub fn all(h: T, rtol: T, atol: T) -> Result<Vec<Method<T>>> {
                Ok(vec![
                    $( Method::$fv(Fixed::new($fdef, h)), )*
                    $( Method::$av(Adaptive::<T, $pty>::new(rtol, atol)?), )*
                ])
            }

            /// The method called `name` (case and surrounding space ignored; see
            /// [`names`](Self::names)) with its default parameters, as
            /// [`all`](Self::all) makes it.
            ///
            /// # Errors
            ///
            /// [`UnknownMethod`](VibrationError::UnknownMethod) for a name that is not
            /// one of [`names`](Self::names); as [`all`](Self::all).
            ///
            /// # Examples
            ///
            /// ```
            /// use vibration::integrate::Method;
            /// let m = Method::by_name(" dopri5 ", 1e-3, 1e-8, 1e-10)?;
            /// assert_eq!(m.name(), "DOPRI5");
            /// assert!(Method::by_name("Euler-Cromer", 1e-3, 1e-8, 1e-10).is_err());
            /// # Ok::<(), vibration::VibrationError>(())
            /// ```
            pub fn by_name(name: &str, h: T, rtol: T, atol: T) -> Result<Method<T>> {
                let name = name.trim();
                $(
                    if <$fty as Scheme<T>>::info(&$fdef).name.eq_ignore_ascii_case(name) {
                        return Ok(Method::$fv(Fixed::new($fdef, h)));
                    }
                )*
                $(
                    if Pair::<T>::pair_info(&<$pty>::default()).name.eq_ignore_ascii_case(name) {
                        return Ok(Method::$av(Adaptive::<T, $pty>::new(rtol, atol)?));
                    }
                )*
                Err(VibrationError::UnknownMethod)
            }

            /// The method's name ("RK4", "Newmark", "DOPRI5", …).
            pub fn name(&self) -> &'static str {
                match self {
                    $( Method::$fv(m) => Scheme::<T>::info(m.method()).name, )*
                    $( Method::$av(m) => Pair::<T>::pair_info(m.pair()).name, )*
                }
            }

            /// The order of the method's global error.
            pub fn order(&self) -> u32 {
                match self {
                    $( Method::$fv(m) => Scheme::<T>::info(m.method()).order, )*
                    $( Method::$av(m) => Pair::<T>::pair_info(m.pair()).order, )*
                }
            }

            /// Whether the method chooses its own steps.
            pub fn is_adaptive(&self) -> bool {
                match self {
                    $( Method::$fv(_) => false, )*
                    $( Method::$av(_) => true, )*
                }
            }
        }

        $(
            impl<T> From<Fixed<T, $fty>> for Method<T> {
                fn from(m: Fixed<T, $fty>) -> Self {
                    Method::$fv(m)
                }
            }
        )*
        $(
            impl<T> From<Adaptive<T, $pty>> for Method<T> {
                fn from(m: Adaptive<T, $pty>) -> Self {
                    Method::$av(m)
                }
            }
        )*

        impl<T: Real, D: LinearDynamics<T>> Solve<T, D> for Method<T> {
            fn solve(
                &self,
                sim: &mut Simulation<'_, T, D>,
                rec: &mut Recorder<'_, T, D::Coords>,
            ) -> Result<Stats> {
                match self {
                    $( Method::$fv(m) => m.solve(sim, rec), )*
                    $( Method::$av(m) => m.solve(sim, rec), )*
                }
            }
        }
    };
}

methods! {
    fixed {
        ExplicitEuler: ExplicitEuler = ExplicitEuler,
        SemiImplicitEuler: SemiImplicitEuler = SemiImplicitEuler,
        VelocityVerlet: VelocityVerlet = VelocityVerlet,
        RungeKutta4: RungeKutta4 = RungeKutta4,
        Newmark: Newmark<T> = Newmark::<T>::average_acceleration(),
        HhtAlpha: HhtAlpha<T> = HhtAlpha::<T>::default(),
        GeneralizedAlpha: GeneralizedAlpha<T> = GeneralizedAlpha::<T>::default(),
        StateTransition: StateTransition<T> = StateTransition::<T>::first_order_hold(),
    }
    adaptive {
        DormandPrince54: Dopri5,
        DormandPrince853: Dop853,
        Esdirk43: Esdirk436,
    }
}

/// `with_step` for each fixed-step method of the crate.
macro_rules! with_step {
    ($($ty:ident),*) => {$(
        impl $ty {
            #[doc = concat!("[`", stringify!($ty), "`] at step `h` (s): what [`Simulation::run`] takes.")]
            ///
            /// ```
            /// use vibration::integrate::*;
            #[doc = concat!("assert_eq!(", stringify!($ty), ".with_step(0.01).step(), 0.01);")]
            /// ```
            pub fn with_step<T: Real>(self, h: T) -> Fixed<T, Self> {
                Fixed::new(self, h)
            }
        }
    )*};
    ($($ty:ident<T>),*) => {$(
        impl<T: Real> $ty<T> {
            #[doc = concat!("This method at step `h` (s): what [`Simulation::run`] takes.")]
            pub fn with_step(self, h: T) -> Fixed<T, Self> {
                Fixed::new(self, h)
            }
        }
    )*};
}

with_step!(
    ExplicitEuler,
    SemiImplicitEuler,
    VelocityVerlet,
    RungeKutta4
);
with_step!(
    Newmark<T>,
    HhtAlpha<T>,
    GeneralizedAlpha<T>,
    StateTransition<T>
);
