//! The crate's one error type.

use thiserror::Error;

/// Everything that can go wrong in `vibration`.
///
/// Every constructor and every function that takes user input returns
/// [`Result<_, VibrationError>`](crate::Result); public functions never panic on bad
/// input. Values are reported as `f64` whatever the scalar type.
///
/// # Examples
///
/// ```
/// use vibration::{MassSpringDamper, VibrationError};
///
/// let err = MassSpringDamper::new(-1.0_f64, 0.1, 4.0).unwrap_err();
/// assert_eq!(err, VibrationError::NonPositive { name: "mass", value: -1.0 });
/// assert!(err.to_string().contains("mass"));
/// ```
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum VibrationError {
    /// A parameter is NaN or infinite.
    #[error("{name} must be finite, got {value}")]
    NonFinite {
        /// Which parameter.
        name: &'static str,
        /// The offending value.
        value: f64,
    },
    /// A parameter that must be strictly positive (mass, inductance, capacitance, …) is not.
    #[error("{name} must be positive, got {value}")]
    NonPositive {
        /// Which parameter.
        name: &'static str,
        /// The offending value.
        value: f64,
    },
    /// A parameter that must be zero or positive (damping, stiffness, time, …) is negative.
    #[error("{name} must not be negative, got {value}")]
    Negative {
        /// Which parameter.
        name: &'static str,
        /// The offending value.
        value: f64,
    },
    /// A matrix is not square.
    #[error("{name} must be square, got {rows}×{cols}")]
    NotSquare {
        /// Which matrix.
        name: &'static str,
        /// Its number of rows.
        rows: usize,
        /// Its number of columns.
        cols: usize,
    },
    /// Two matrices or vectors that must have the same size do not.
    #[error("{name} must be {expected}×{expected}, got {rows}×{cols}")]
    DimensionMismatch {
        /// Which matrix or vector.
        name: &'static str,
        /// The required size.
        expected: usize,
        /// Its number of rows.
        rows: usize,
        /// Its number of columns.
        cols: usize,
    },
    /// A system matrix is empty (zero degrees of freedom).
    #[error("{name} must have at least one row")]
    Empty {
        /// Which matrix or table.
        name: &'static str,
    },
    /// A matrix that must be symmetric is not (beyond rounding).
    #[error("{name} must be symmetric: entry ({row}, {col}) differs from its transpose")]
    NotSymmetric {
        /// Which matrix.
        name: &'static str,
        /// Row of the first offending entry.
        row: usize,
        /// Column of the first offending entry.
        col: usize,
    },
    /// A matrix that must be positive definite (the mass matrix) is not.
    #[error("{name} must be positive definite")]
    NotPositiveDefinite {
        /// Which matrix.
        name: &'static str,
    },
    /// A matrix that must be positive semidefinite (damping, stiffness) has a negative
    /// eigenvalue beyond rounding.
    #[error("{name} must be positive semidefinite, smallest eigenvalue is {min_eigenvalue}")]
    NotPositiveSemidefinite {
        /// Which matrix.
        name: &'static str,
        /// Its smallest eigenvalue.
        min_eigenvalue: f64,
    },
    /// A parameter lies outside the interval it must lie in (a settling band in (0, 1),
    /// rise-time limits in [0, 1], ρ∞ in [0, 1], HHT α in [−1/3, 0]).
    #[error("{name} must lie in {range}, got {value}")]
    OutOfRange {
        /// Which parameter.
        name: &'static str,
        /// The offending value.
        value: f64,
        /// The allowed interval, in interval notation (`"(0, 1)"`, `"(lower limit, 1]"`).
        range: &'static str,
    },
    /// Step-response metrics are fractions of the steady-state value, and it is zero (a
    /// zero step, or a sampled record whose final value is 0): none of them is defined.
    #[error("{name}: the steady-state value is zero, so step metrics are undefined")]
    ZeroSteadyState {
        /// What was being measured (`"step response"`, `"samples"`).
        name: &'static str,
    },
    /// The sample times of a table are not strictly increasing.
    #[error("sample times must be strictly increasing, but t[{index}] = {value} is not")]
    UnsortedSamples {
        /// Index of the first sample that is not after its predecessor.
        index: usize,
        /// Its time, in s.
        value: f64,
    },
    /// A range `[from, to]` (a frequency grid, a search interval) is reversed or empty.
    #[error("{name}: the range from {from} to {to} is empty or reversed")]
    InvalidRange {
        /// Which range.
        name: &'static str,
        /// Its start.
        from: f64,
        /// Its end.
        to: f64,
    },
    /// An index (a degree of freedom, a component) is out of range.
    #[error("{name} index {index} is out of range for length {len}")]
    IndexOutOfRange {
        /// Which index.
        name: &'static str,
        /// The offending index.
        index: usize,
        /// The number of degrees of freedom.
        len: usize,
    },
    /// Two sequences that must have the same length do not.
    #[error("{name}: lengths differ ({left} vs {right})")]
    LengthMismatch {
        /// What was being built.
        name: &'static str,
        /// The first length.
        left: usize,
        /// The second length.
        right: usize,
    },
    /// An undamped system driven exactly at its natural frequency has no periodic steady
    /// state: the response grows linearly with time (use the total response instead).
    #[error("undamped system driven at its natural frequency {omega} rad/s has no steady state")]
    UndampedResonance {
        /// The driving angular frequency, in rad/s.
        omega: f64,
    },
    /// The asked-for quantity grows without bound: a static (ω = 0) load on a system with
    /// a rigid-body mode (no spring holds it, `k = 0`), whose displacement drifts for as
    /// long as the load acts, damped or not.
    #[error(
        "{quantity} is unbounded: a static load on a system with a rigid-body (zero-stiffness) mode"
    )]
    Unbounded {
        /// Which result.
        quantity: &'static str,
    },
    /// An iterative algorithm (the symmetric eigenvalue iteration) did not converge.
    #[error("{what} did not converge")]
    NoConvergence {
        /// Which algorithm.
        what: &'static str,
    },
    /// A load does not fit the system: it is made for `got` degrees of freedom, the
    /// system has `expected`.
    #[error("the load has {got} entries, the system {expected} degrees of freedom")]
    LoadSize {
        /// The system's number of degrees of freedom.
        expected: usize,
        /// The load's.
        got: usize,
    },
    /// A time step is zero, negative, NaN or infinite.
    #[error("the time step must be positive and finite, got {h}")]
    InvalidStep {
        /// The offending step (s).
        h: f64,
    },
    /// The end of an integration span is before its start.
    #[error("the span ends at {t1} s, before its start {t0} s")]
    EndBeforeStart {
        /// Start (s).
        t0: f64,
        /// End (s).
        t1: f64,
    },
    /// The step budget of an integration ran out (for a fixed-step method: would run
    /// out, checked before the first step).
    #[error("step budget of {steps} steps exhausted at t = {t} s")]
    MaxStepsExceeded {
        /// The time reached when the budget ran out (s).
        t: f64,
        /// The number of steps taken (the budget).
        steps: usize,
    },
    /// The step size fell below the resolution of the time variable (`t + h == t`), or
    /// below the minimum step of an adaptive method.
    #[error("step size {h} s underflows at t = {t} s")]
    StepSizeUnderflow {
        /// The time (s).
        t: f64,
        /// The step (s).
        h: f64,
    },
    /// An adaptive method's error estimate at `t` is mostly rounding: at this precision
    /// the problem's conditioning (a stiff spring between large displacements, whose
    /// force is the small difference of large ones) leaves a noise in each step that
    /// the tolerance does not clear, so no step size meets it as the method's order
    /// promises. Loosen the tolerances, or compute in `f64`.
    #[error(
        "at t = {t} s (step {h} s) rounding is half the error estimate or more: the tolerance is below what this precision resolves for the problem; loosen it or use f64"
    )]
    ToleranceBelowRounding {
        /// The time (s).
        t: f64,
        /// The step attempted (s).
        h: f64,
    },
    /// A method that assumes a velocity-independent force (velocity Verlet) was given a
    /// damped system: rather than silently dropping to order 1, it refuses.
    #[error("{method} needs a velocity-independent force, but the system is damped")]
    DampingNotSupported {
        /// The method.
        method: &'static str,
    },
    /// A fixed step past the method's stability limit on a mode the system can have
    /// (checked before the first step, see
    /// [`Scheme::stable_step`](crate::integrate::Scheme::stable_step)): the run
    /// would grow without bound. Take `h` below `limit`, or an unconditionally stable
    /// method (Newmark's average acceleration, HHT-α, generalized-α, exact stepping).
    #[error(
        "{method} is unstable at h = {h} s for the mode ω = {omega} rad/s (damping rate {damping_rate} 1/s): its stable step is h ≤ {limit} s; take a smaller step or an unconditionally stable method (Newmark average acceleration, HHT-α, generalized-α)"
    )]
    UnstableStep {
        /// The method.
        method: &'static str,
        /// The step asked for (s).
        h: f64,
        /// The largest stable step for that mode (s).
        limit: f64,
        /// The mode's undamped natural frequency (rad/s), an estimate of the system's
        /// highest.
        omega: f64,
        /// The mode's damping rate `c/m = 2 ζ ω` (1/s).
        damping_rate: f64,
    },
    /// A system too large for a method to handle in reasonable time: exact stepping
    /// ([`StateTransition`](crate::integrate::StateTransition)) exponentiates a dense
    /// matrix of `3n` or `4n` rows, `O(n³)`, and refuses more than
    /// [`StateTransition::MAX_DOF`](crate::integrate::StateTransition::MAX_DOF)
    /// degrees of freedom.
    #[error("{method} handles at most {limit} degrees of freedom, got {dof}: use {instead}")]
    TooManyDegreesOfFreedom {
        /// The method.
        method: &'static str,
        /// The system's number of degrees of freedom.
        dof: usize,
        /// The most the method accepts.
        limit: usize,
        /// What to use instead.
        instead: &'static str,
    },
    /// The numerical solution became infinite or NaN (an unstable method or step, such
    /// as explicit Euler on an undamped system, or ω h beyond a stability limit).
    #[error("the solution diverged (infinite or NaN) at t = {t} s after {steps} steps")]
    Diverged {
        /// The time (s).
        t: f64,
        /// Steps taken.
        steps: usize,
    },
    /// An initial state does not have one entry per degree of freedom.
    #[error("the initial state has {got} entries, the system {expected} degrees of freedom")]
    StateSize {
        /// The system's number of degrees of freedom.
        expected: usize,
        /// The state's.
        got: usize,
    },
    /// An output time lies outside the integration span.
    #[error("output time {t} s is outside the span [{t0}, {t1}] s")]
    OutsideSpan {
        /// The output time (s).
        t: f64,
        /// Start of the span (s).
        t0: f64,
        /// End of the span (s).
        t1: f64,
    },
    /// A tolerance of an adaptive method is zero, negative, NaN or infinite.
    #[error("{name} must be positive and finite, got {value}")]
    InvalidTolerance {
        /// Which tolerance.
        name: &'static str,
        /// The offending value.
        value: f64,
    },
    /// A method name that [`Method`](crate::integrate::Method) does not know.
    #[error("unknown integration method")]
    UnknownMethod,
    /// A result overflowed or became NaN although every input was valid (for example
    /// parameters near `1e300`).
    #[error("{quantity} is not representable (overflow) for these inputs")]
    Overflow {
        /// Which result.
        quantity: &'static str,
    },
    /// A size asked for (grid points, harmonics, degrees of freedom) needs more memory
    /// than can be allocated: `requested` entries of `name` (`usize::MAX` if the count
    /// itself overflows).
    #[error("{name}: {requested} entries cannot be allocated")]
    TooLarge {
        /// What was being made.
        name: &'static str,
        /// The number of entries asked for.
        requested: usize,
    },
}

/// `Result` with [`VibrationError`] as its error type.
pub type Result<T, E = VibrationError> = core::result::Result<T, E>;

use crate::Real;

/// Checks that `value` is finite.
pub(crate) fn finite<T: Real>(name: &'static str, value: T) -> Result<T> {
    if value.finite() {
        Ok(value)
    } else {
        Err(VibrationError::NonFinite {
            name,
            value: value.to_f64(),
        })
    }
}

/// Checks that `value` is finite and strictly positive.
pub(crate) fn positive<T: Real>(name: &'static str, value: T) -> Result<T> {
    finite(name, value)?;
    if value > T::zero() {
        Ok(value)
    } else {
        Err(VibrationError::NonPositive {
            name,
            value: value.to_f64(),
        })
    }
}

/// Checks that `value` is finite and zero or positive.
pub(crate) fn non_negative<T: Real>(name: &'static str, value: T) -> Result<T> {
    finite(name, value)?;
    if value >= T::zero() {
        Ok(value)
    } else {
        Err(VibrationError::Negative {
            name,
            value: value.to_f64(),
        })
    }
}

/// Checks that a computed result is finite.
pub(crate) fn representable<T: Real>(quantity: &'static str, value: T) -> Result<T> {
    if value.finite() {
        Ok(value)
    } else {
        Err(VibrationError::Overflow { quantity })
    }
}
