//! The Dormand–Prince 5(4) pair (Hairer's DOPRI5) with its continuous extension.

use super::Adaptive;
use super::embedded::sealed;
use super::tableau::{Controller, LowOrderEstimate, Powers, Tableau};
use core::fmt::Debug;

/// Adaptive Dormand–Prince 5(4) (Hairer's DOPRI5) on the first-order form
/// `(x, v)' = (v, a(t, x, v))`: seven stages, the last one the first of the next step
/// (FSAL), a fourth-order embedded solution for the error estimate, PI step-size
/// control, automatic initial step, and a fourth-order continuous extension for output
/// and events between steps.
///
/// The error of a step is the RMS over all `2n` components of
/// `errᵢ / (atolᵢ + rtol · max(|yᵢ|, |ŷᵢ|))`; a step is accepted when it is ≤ 1. The
/// step then changes by `0.9 · err^{−0.17} · err_prev^{0.04}` (clamped to [0.2, 10]),
/// Gustafsson's PI controller as in DOPRI5, with the factor's powers computed to 0.3 %
/// (a coarse log₂ and exp₂, not libm's: the controller is on the critical path of
/// every step, and the factor is a heuristic to begin with), so the step sequence
/// differs slightly from DOPRI5's. Steps end exactly at the load's declared
/// discontinuities ([`Load::next_discontinuity`](crate::forcing::Load::next_discontinuity)),
/// so a step load or the end of a bump costs no rejected steps, and restart (the
/// acceleration evaluated after it) only at a jump
/// ([`Load::next_jump`](crate::forcing::Load::next_jump)), not at a kink.
///
/// The settings (tolerances, step bounds, budget) are those of every [`Adaptive`]
/// method; the pair is [`Dopri5`]. Runs through
/// [`Simulation::run`](super::Simulation::run).
///
/// # Examples
///
/// ```
/// use vibration::integrate::{DormandPrince54, Output, Simulation};
/// use vibration::prelude::*;
/// let s = MassSpringDamper::new(1.0, 0.4, 25.0)?;
/// let f = Harmonic::cosine(2.0, 4.5)?;
/// let dp = DormandPrince54::new(1e-10, 1e-10)?;
/// let run = Simulation::new(&s, &f).initial(0.1, 0.0).span(0.0, 20.0)?.run(&dp, Output::steps())?;
/// let exact = s.harmonic_response(f, 0.1, 0.0)?.at(20.0)?.x;
/// assert!((run.last().unwrap().x - exact).abs() < 1e-9);
/// assert!(run.stats().steps < 3000);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
pub type DormandPrince54<T> = Adaptive<T, Dopri5>;

/// The Dormand–Prince 5(4) pair of Hairer's DOPRI5: the
/// [`EmbeddedPair`](super::EmbeddedPair) of [`DormandPrince54`], as constant data
/// driving the crate's one explicit-pair stepper.
///
/// Its stable step (from the stability polynomial of its six stages):
/// `c h ≤ 3.307` on the real axis, `ω h ≤ 0.997` on an undamped mode (the region
/// leaves the imaginary axis there).
///
/// # Examples
///
/// ```
/// use vibration::integrate::{Dopri5, EmbeddedPair};
/// assert_eq!(EmbeddedPair::<f64>::info(&Dopri5).name, "DOPRI5");
/// ```
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Hash)]
pub struct Dopri5;

impl sealed::Sealed for Dopri5 {}

super::tableau::embedded_pair!(Dopri5);

// Hairer's DOPRI5 coefficients.
impl Tableau for Dopri5 {
    const NAME: &'static str = "DOPRI5";
    const ORDER: u32 = 5;
    const EMBEDDED_ORDERS: &'static [u32] = &[4];
    const DENSE_ORDER: u32 = 4;
    const C: &'static [f64] = &[0.0, 0.2, 0.3, 0.8, 8.0 / 9.0, 1.0, 1.0];
    const A: &'static [&'static [f64]] = &[
        &[],
        &[0.2],
        &[3.0 / 40.0, 9.0 / 40.0],
        &[44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0],
        &[
            19372.0 / 6561.0,
            -25360.0 / 2187.0,
            64448.0 / 6561.0,
            -212.0 / 729.0,
        ],
        &[
            9017.0 / 3168.0,
            -355.0 / 33.0,
            46732.0 / 5247.0,
            49.0 / 176.0,
            -5103.0 / 18656.0,
        ],
        &[
            35.0 / 384.0,
            0.0,
            500.0 / 1113.0,
            125.0 / 192.0,
            -2187.0 / 6784.0,
            11.0 / 84.0,
        ],
    ];
    const STEP_STAGES: usize = 7;
    const LAST: usize = 6;
    const ERROR: &'static [f64] = &[
        71.0 / 57600.0,
        0.0,
        -71.0 / 16695.0,
        71.0 / 1920.0,
        -17253.0 / 339200.0,
        22.0 / 525.0,
        -1.0 / 40.0,
    ];
    const LOW_ORDER: Option<LowOrderEstimate> = None;
    const DENSE: &'static [&'static [f64]] = &[&[
        -12715105075.0 / 11282082432.0,
        0.0,
        87487479700.0 / 32700410799.0,
        -10690763975.0 / 1880347072.0,
        701980252875.0 / 199316789632.0,
        -1453857185.0 / 822651844.0,
        69997945.0 / 29380423.0,
    ]];
    // Gustafsson's PI controller with DOPRI5's defaults (β = 0.04, α = 1/5 − 0.75 β).
    const CONTROLLER: Controller = Controller {
        safety: 0.9,
        alpha: 0.17,
        beta: 0.04,
        prev_floor: 1e-4,
        min_factor: 0.2,
        max_factor: 10.0,
        hold_after_rejection: false,
        // Coarse: six evaluations a step leave the controller a visible part of a small
        // system's run.
        powers: Powers::Coarse,
    };
    type Stages<X: Clone + Debug> = [X; 7];
    type Dense<X: Clone + Debug> = [X; 5];
}
