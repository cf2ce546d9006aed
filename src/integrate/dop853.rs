//! Hairer's DOP853: the Dormand–Prince 8(5,3) pair with its seventh-order continuous
//! extension.

use super::Adaptive;
use super::embedded::sealed;
use super::tableau::{Controller, LowOrderEstimate, Powers, Tableau};
use core::fmt::Debug;

/// Adaptive Dormand–Prince 8(5,3) (Hairer's DOP853) on the first-order form
/// `(x, v)' = (v, a(t, x, v))`: twelve stages and one more at the end of an accepted
/// step (the first of the next: FSAL), so 12 evaluations of the acceleration a step (11
/// for a rejected one); an eighth-order solution with Hairer's combined error estimate
/// from a fifth- and a third-order embedded solution; automatic initial step; and a
/// seventh-order continuous extension from three more stages, evaluated only for a
/// step that an output time or an event falls in.
///
/// With `e₅` and `e₃` the two error estimates scaled by `scᵢ = atolᵢ + rtol ·
/// max(|yᵢ|, |ŷᵢ|)` (all `2n` components), the error norm is
/// `err = Σe₅² / √(N (Σe₅² + 0.01 Σe₃²))` (`N = 2n`), a step is accepted when it is ≤ 1,
/// and the next step is `h · clamp(0.9 · err^{−1/8}, 1/3, 6)` (Hairer's defaults: safety
/// 0.9, fac1 = 0.333, fac2 = 6, no PI term), never larger than a rejected one just
/// before it. Steps end exactly at the load's declared discontinuities, as for
/// [`DormandPrince54`](super::DormandPrince54).
///
/// At the same tolerance it takes far fewer, longer steps than DOPRI5: the method for
/// tight tolerances (1e-9 and below) and long spans.
///
/// # Examples
///
/// The benchmark problem with its time-dependent forcing, against the closed form:
///
/// ```
/// use vibration::integrate::{DormandPrince853, Output, Simulation};
/// use vibration::prelude::*;
/// let s = MassSpringDamper::new(1.0, 0.4, 25.0)?;
/// let f = Harmonic::cosine(2.0, 4.5)?;
/// let dop = DormandPrince853::new(1e-12, 1e-12)?;
/// let run = Simulation::new(&s, &f).initial(0.1, 0.0).span(0.0, 20.0)?.run(&dop, Output::steps())?;
/// let exact = s.harmonic_response(f, 0.1, 0.0)?.at(20.0)?.x;
/// assert!((run.last().unwrap().x - exact).abs() < 1e-11);
/// assert!(run.stats().steps < 1000);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
pub type DormandPrince853<T> = Adaptive<T, Dop853>;

/// The Dormand–Prince 8(5,3) pair of Hairer's DOP853: the
/// [`EmbeddedPair`](super::EmbeddedPair) of [`DormandPrince853`], as constant data
/// driving the crate's one explicit-pair stepper.
///
/// Its stable step (from the stability polynomial of its twelve stages):
/// `c h ≤ 6.39` on the real axis, `ω h ≤ 5.96` on an undamped mode.
///
/// # Examples
///
/// ```
/// use vibration::integrate::{Dop853, EmbeddedPair};
/// let info = EmbeddedPair::<f64>::info(&Dop853);
/// assert_eq!((info.name, info.order, info.dense_order), ("DOP853", 8, 7));
/// ```
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Hash)]
pub struct Dop853;

impl sealed::Sealed for Dop853 {}

super::tableau::embedded_pair!(Dop853);

// Hairer's dop853.f coefficients as published (30 digits; the compiler rounds them).
// Their order conditions are checked from this data in the tests of `tableau`.
#[allow(clippy::excessive_precision, clippy::unreadable_literal)]
mod coefficients {
    /// The nodes `cᵢ` of the 16 stages (12 of the step, the FSAL stage 13 at the end,
    /// 14–16 for the dense output).
    pub(super) const C: [f64; 16] = [
        0.0,
        0.526001519587677318785587544488e-01,
        0.789002279381515978178381316732e-01,
        0.118350341907227396726757197510e+00,
        0.281649658092772603273242802490e+00,
        0.333333333333333333333333333333e+00,
        0.25e+00,
        0.307692307692307692307692307692e+00,
        0.651282051282051282051282051282e+00,
        0.6e+00,
        0.857142857142857142857142857142e+00,
        1.0,
        1.0,
        0.1e+00,
        0.2e+00,
        0.777777777777777777777777777778e+00,
    ];
    /// The coupling coefficients `aᵢⱼ`, `j < i` (row 13: the weights `bⱼ` of the
    /// eighth-order solution).
    pub(super) const A: [&[f64]; 16] = [
        &[],
        &[5.26001519587677318785587544488e-2],
        &[
            1.97250569845378994544595329183e-2,
            5.91751709536136983633785987549e-2,
        ],
        &[
            2.95875854768068491816892993775e-2,
            0.0,
            8.87627564304205475450678981324e-2,
        ],
        &[
            2.41365134159266685502369798665e-1,
            0.0,
            -8.84549479328286085344864962717e-1,
            9.24834003261792003115737966543e-1,
        ],
        &[
            3.7037037037037037037037037037e-2,
            0.0,
            0.0,
            1.70828608729473871279604482173e-1,
            1.25467687566822425016691814123e-1,
        ],
        &[
            3.7109375e-2,
            0.0,
            0.0,
            1.70252211019544039314978060272e-1,
            6.02165389804559606850219397283e-2,
            -1.7578125e-2,
        ],
        &[
            3.70920001185047927108779319836e-2,
            0.0,
            0.0,
            1.70383925712239993810214054705e-1,
            1.07262030446373284651809199168e-1,
            -1.53194377486244017527936158236e-2,
            8.27378916381402288758473766002e-3,
        ],
        &[
            6.24110958716075717114429577812e-1,
            0.0,
            0.0,
            -3.36089262944694129406857109825e0,
            -8.68219346841726006818189891453e-1,
            2.75920996994467083049415600797e1,
            2.01540675504778934086186788979e1,
            -4.34898841810699588477366255144e1,
        ],
        &[
            4.77662536438264365890433908527e-1,
            0.0,
            0.0,
            -2.48811461997166764192642586468e0,
            -5.90290826836842996371446475743e-1,
            2.12300514481811942347288949897e1,
            1.52792336328824235832596922938e1,
            -3.32882109689848629194453265587e1,
            -2.03312017085086261358222928593e-2,
        ],
        &[
            -9.3714243008598732571704021658e-1,
            0.0,
            0.0,
            5.18637242884406370830023853209e0,
            1.09143734899672957818500254654e0,
            -8.14978701074692612513997267357e0,
            -1.85200656599969598641566180701e1,
            2.27394870993505042818970056734e1,
            2.49360555267965238987089396762e0,
            -3.0467644718982195003823669022e0,
        ],
        &[
            2.27331014751653820792359768449e0,
            0.0,
            0.0,
            -1.05344954667372501984066689879e1,
            -2.00087205822486249909675718444e0,
            -1.79589318631187989172765950534e1,
            2.79488845294199600508499808837e1,
            -2.85899827713502369474065508674e0,
            -8.87285693353062954433549289258e0,
            1.23605671757943030647266201528e1,
            6.43392746015763530355970484046e-1,
        ],
        &[
            5.42937341165687622380535766363e-2,
            0.0,
            0.0,
            0.0,
            0.0,
            4.45031289275240888144113950566e0,
            1.89151789931450038304281599044e0,
            -5.8012039600105847814672114227e0,
            3.1116436695781989440891606237e-1,
            -1.52160949662516078556178806805e-1,
            2.01365400804030348374776537501e-1,
            4.47106157277725905176885569043e-2,
        ],
        &[
            5.61675022830479523392909219681e-2,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            2.53500210216624811088794765333e-1,
            -2.46239037470802489917441475441e-1,
            -1.24191423263816360469010140626e-1,
            1.5329179827876569731206322685e-1,
            8.20105229563468988491666602057e-3,
            7.56789766054569976138603589584e-3,
            -8.298e-3,
        ],
        &[
            3.18346481635021405060768473261e-2,
            0.0,
            0.0,
            0.0,
            0.0,
            2.83009096723667755288322961402e-2,
            5.35419883074385676223797384372e-2,
            -5.49237485713909884646569340306e-2,
            0.0,
            0.0,
            -1.08347328697249322858509316994e-4,
            3.82571090835658412954920192323e-4,
            -3.40465008687404560802977114492e-4,
            1.41312443674632500278074618366e-1,
        ],
        &[
            -4.28896301583791923408573538692e-1,
            0.0,
            0.0,
            0.0,
            0.0,
            -4.69762141536116384314449447206e0,
            7.68342119606259904184240953878e0,
            4.06898981839711007970213554331e0,
            3.56727187455281109270669543021e-1,
            0.0,
            0.0,
            0.0,
            -1.39902416515901462129418009734e-3,
            2.9475147891527723389556272149e0,
            -9.15095847217987001081870187138e0,
        ],
    ];
    /// The fifth-order error estimate `Σ erⱼ kⱼ` (stages 1–12).
    pub(super) const ER: [f64; 12] = [
        0.1312004499419488073250102996e-01,
        0.0,
        0.0,
        0.0,
        0.0,
        -0.1225156446376204440720569753e+01,
        -0.4957589496572501915214079952e+00,
        0.1664377182454986536961530415e+01,
        -0.3503288487499736816886487290e+00,
        0.3341791187130174790297318841e+00,
        0.8192320648511571246570742613e-01,
        -0.2235530786388629525884427845e-01,
    ];
    /// The third-order embedded weights `bhh` (on stages 1, 9 and 12).
    pub(super) const BHH: [f64; 12] = [
        0.244094488188976377952755905512e+00,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.733846688281611857341361741547e+00,
        0.0,
        0.0,
        0.220588235294117647058823529412e-01,
    ];
    /// The dense-output coefficients `d₄…d₇` over the 16 stages.
    pub(super) const DD: [[f64; 16]; 4] = [
        [
            -0.84289382761090128651353491142e+01,
            0.0,
            0.0,
            0.0,
            0.0,
            0.56671495351937776962531783590e+00,
            -0.30689499459498916912797304727e+01,
            0.23846676565120698287728149680e+01,
            0.21170345824450282767155149946e+01,
            -0.87139158377797299206789907490e+00,
            0.22404374302607882758541771650e+01,
            0.63157877876946881815570249290e+00,
            -0.88990336451333310820698117400e-01,
            0.18148505520854727256656404962e+02,
            -0.91946323924783554000451984436e+01,
            -0.44360363875948939664310572000e+01,
        ],
        [
            0.10427508642579134603413151009e+02,
            0.0,
            0.0,
            0.0,
            0.0,
            0.24228349177525818288430175319e+03,
            0.16520045171727028198505394887e+03,
            -0.37454675472269020279518312152e+03,
            -0.22113666853125306036270938578e+02,
            0.77334326684722638389603898808e+01,
            -0.30674084731089398182061213626e+02,
            -0.93321305264302278729567221706e+01,
            0.15697238121770843886131091075e+02,
            -0.31139403219565177677282850411e+02,
            -0.93529243588444783865713862664e+01,
            0.35816841486394083752465898540e+02,
        ],
        [
            0.19985053242002433820987653617e+02,
            0.0,
            0.0,
            0.0,
            0.0,
            -0.38703730874935176555105901742e+03,
            -0.18917813819516756882830838328e+03,
            0.52780815920542364900561016686e+03,
            -0.11573902539959630126141871134e+02,
            0.68812326946963000169666922661e+01,
            -0.10006050966910838403183860980e+01,
            0.77771377980534432092869265740e+00,
            -0.27782057523535084065932004339e+01,
            -0.60196695231264120758267380846e+02,
            0.84320405506677161018159903784e+02,
            0.11992291136182789328035130030e+02,
        ],
        [
            -0.25693933462703749003312586129e+02,
            0.0,
            0.0,
            0.0,
            0.0,
            -0.15418974869023643374053993627e+03,
            -0.23152937917604549567536039109e+03,
            0.35763911791061412378285349910e+03,
            0.93405324183624310003907691704e+02,
            -0.37458323136451633156875139351e+02,
            0.10409964950896230045147246184e+03,
            0.29840293426660503123344363579e+02,
            -0.43533456590011143754432175058e+02,
            0.96324553959188282948394950600e+02,
            -0.39177261675615439165231486172e+02,
            -0.14972683625798562581422125276e+03,
        ],
    ];
}

impl Tableau for Dop853 {
    const NAME: &'static str = "DOP853";
    const ORDER: u32 = 8;
    const EMBEDDED_ORDERS: &'static [u32] = &[5, 3];
    const DENSE_ORDER: u32 = 7;
    const C: &'static [f64] = &coefficients::C;
    const A: &'static [&'static [f64]] = &coefficients::A;
    const STEP_STAGES: usize = 12;
    const LAST: usize = 12;
    const ERROR: &'static [f64] = &coefficients::ER;
    const LOW_ORDER: Option<LowOrderEstimate> = Some(LowOrderEstimate {
        weights: &coefficients::BHH,
        weight: 0.01,
    });
    const DENSE: &'static [&'static [f64]] = &[
        &coefficients::DD[0],
        &coefficients::DD[1],
        &coefficients::DD[2],
        &coefficients::DD[3],
    ];
    // Hairer's defaults: safety 0.9, fac1 = 0.333, fac2 = 6, β = 0 (no PI term).
    const CONTROLLER: Controller = Controller {
        safety: 0.9,
        alpha: 1.0 / 8.0,
        beta: 0.0,
        prev_floor: 1e-4,
        min_factor: 0.333,
        max_factor: 6.0,
        hold_after_rejection: true,
        // libm's: twelve evaluations a step hide the controller, and the steps stay
        // those of Hairer's code.
        powers: Powers::Libm,
    };
    type Stages<X: Clone + Debug> = [X; 16];
    type Dense<X: Clone + Debug> = [X; 8];
}
