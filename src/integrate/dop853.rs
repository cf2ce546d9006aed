//! Hairer's DOP853: the Dormand–Prince 8(5,3) pair with its seventh-order continuous
//! extension.

use super::embedded::{EmbeddedPair, PairInfo, combine, sealed};
use super::{Adaptive, Dynamics, State};
use crate::Real;
use crate::system::Coordinates;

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

/// The Dormand–Prince 8(5,3) pair of Hairer's DOP853: the [`EmbeddedPair`] of
/// [`DormandPrince853`].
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

// Hairer's dop853.f coefficients as published (30 digits; the compiler rounds them).
// Checked in the tests below: each cᵢ is the sum of its row of A, the weights satisfy
// the quadrature conditions to order 8, the error weights annihilate cᵏ for k ≤ 4, and
// the third-order weights integrate cᵏ exactly for k ≤ 2.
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
    /// The coupling coefficients `aᵢⱼ` (row 13: the weights `bⱼ` of the eighth-order solution).
    pub(super) const A: [[f64; 15]; 16] = [
        [
            0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        ],
        [
            5.26001519587677318785587544488e-2,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
        ],
        [
            1.97250569845378994544595329183e-2,
            5.91751709536136983633785987549e-2,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
        ],
        [
            2.95875854768068491816892993775e-2,
            0.0,
            8.87627564304205475450678981324e-2,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
        ],
        [
            2.41365134159266685502369798665e-1,
            0.0,
            -8.84549479328286085344864962717e-1,
            9.24834003261792003115737966543e-1,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
        ],
        [
            3.7037037037037037037037037037e-2,
            0.0,
            0.0,
            1.70828608729473871279604482173e-1,
            1.25467687566822425016691814123e-1,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
        ],
        [
            3.7109375e-2,
            0.0,
            0.0,
            1.70252211019544039314978060272e-1,
            6.02165389804559606850219397283e-2,
            -1.7578125e-2,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
        ],
        [
            3.70920001185047927108779319836e-2,
            0.0,
            0.0,
            1.70383925712239993810214054705e-1,
            1.07262030446373284651809199168e-1,
            -1.53194377486244017527936158236e-2,
            8.27378916381402288758473766002e-3,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
        ],
        [
            6.24110958716075717114429577812e-1,
            0.0,
            0.0,
            -3.36089262944694129406857109825e0,
            -8.68219346841726006818189891453e-1,
            2.75920996994467083049415600797e1,
            2.01540675504778934086186788979e1,
            -4.34898841810699588477366255144e1,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
        ],
        [
            4.77662536438264365890433908527e-1,
            0.0,
            0.0,
            -2.48811461997166764192642586468e0,
            -5.90290826836842996371446475743e-1,
            2.12300514481811942347288949897e1,
            1.52792336328824235832596922938e1,
            -3.32882109689848629194453265587e1,
            -2.03312017085086261358222928593e-2,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
        ],
        [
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
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
        ],
        [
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
            0.0,
            0.0,
            0.0,
            0.0,
        ],
        [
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
            0.0,
            0.0,
            0.0,
        ],
        [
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
            0.0,
            0.0,
        ],
        [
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
            0.0,
        ],
        [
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
    /// The third-order embedded weights on stages 1, 9 and 12 (`bhh`).
    pub(super) const BHH: [f64; 3] = [
        0.244094488188976377952755905512e+00,
        0.733846688281611857341361741547e+00,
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
use coefficients::{A, BHH, C, DD, ER};

/// The 16 stages (x and v parts), the candidate end, the controller's memory and the
/// dense output of a DOP853 run.
#[derive(Debug, Clone)]
pub struct Dop853Workspace<T, C> {
    kx: [C; 16],
    kv: [C; 16],
    xs: C,
    vs: C,
    /// The candidate end; after [`EmbeddedPair::accept`], the start of the step.
    xn: C,
    vn: C,
    /// Dense output: `y(θ) = r₀ + θ(r₁ + θ₁(r₂ + θ(r₃ + θ₁(r₄ + θ(r₅ + θ₁(r₆ + θ r₇))))))`,
    /// `θ₁ = 1 − θ`, x then v.
    rx: [C; 8],
    rv: [C; 8],
    dense_ready: bool,
    dense_evaluations: usize,
    t_old: T,
    h_old: T,
    rejected: bool,
    /// Spare buffers the start of the step is moved into while the dense stages run
    /// (made with the workspace, so that building the dense output allocates nothing).
    spare: Option<(C, C)>,
}

impl<T: Real> EmbeddedPair<T> for Dop853 {
    type Workspace<C: Coordinates<T>> = Dop853Workspace<T, C>;

    /// From the stability polynomial of the twelve stages (row 13 of `A` holds the
    /// weights): `c h ≤ 6.39` on the real axis, `ω h ≤ 5.96` on an undamped mode.
    fn stable_step(&self, omega: T, damping_rate: T) -> Option<T> {
        use coefficients::A;
        let p = super::stability::explicit_polynomial(12, |i, j| A[i][j], |j| A[12][j]);
        super::stability::runge_kutta_step(&p, omega, damping_rate)
    }

    fn info(&self) -> PairInfo {
        PairInfo {
            name: "DOP853",
            order: 8,
            embedded_orders: &[5, 3],
            dense_order: 7,
            evaluations_per_step: 12,
            evaluations_per_rejection: 11,
            dense_evaluations: 3,
        }
    }

    fn workspace<D: Dynamics<T>>(
        &self,
        method: &Adaptive<T, Self>,
        d: &D,
    ) -> crate::Result<Dop853Workspace<T, D::Coords>> {
        method.scale().check(d.dof())?;
        let z = d.zero_coords();
        Ok(Dop853Workspace {
            kx: core::array::from_fn(|_| z.clone()),
            kv: core::array::from_fn(|_| z.clone()),
            xs: z.clone(),
            vs: z.clone(),
            xn: z.clone(),
            vn: z.clone(),
            rx: core::array::from_fn(|_| z.clone()),
            rv: core::array::from_fn(|_| z.clone()),
            dense_ready: false,
            dense_evaluations: 0,
            t_old: T::zero(),
            h_old: T::zero(),
            rejected: false,
            spare: Some((z.clone(), z)),
        })
    }

    fn attempt<D: Dynamics<T>>(
        &self,
        method: &Adaptive<T, Self>,
        d: &mut D,
        ws: &mut Dop853Workspace<T, D::Coords>,
        s: &State<T, D::Coords>,
        h: T,
        t_end: T,
    ) -> T {
        let n = s.x.as_slice().len();
        ws.kx[0].as_mut_slice().copy_from_slice(s.v.as_slice());
        ws.kv[0].as_mut_slice().copy_from_slice(s.a.as_slice());
        let (x, v, t) = (s.x.as_slice(), s.v.as_slice(), s.t);
        stage::<T, D, 1>(d, ws, x, v, t, h, t_end);
        stage::<T, D, 2>(d, ws, x, v, t, h, t_end);
        stage::<T, D, 3>(d, ws, x, v, t, h, t_end);
        stage::<T, D, 4>(d, ws, x, v, t, h, t_end);
        stage::<T, D, 5>(d, ws, x, v, t, h, t_end);
        stage::<T, D, 6>(d, ws, x, v, t, h, t_end);
        stage::<T, D, 7>(d, ws, x, v, t, h, t_end);
        stage::<T, D, 8>(d, ws, x, v, t, h, t_end);
        stage::<T, D, 9>(d, ws, x, v, t, h, t_end);
        stage::<T, D, 10>(d, ws, x, v, t, h, t_end);
        stage::<T, D, 11>(d, ws, x, v, t, h, t_end);
        // The eighth-order solution (row 13 of A holds the weights bⱼ) and the two error
        // estimates e₅ = Σ erⱼ kⱼ and e₃ = Σ bⱼ kⱼ − (bhh₁ k₁ + bhh₂ k₉ + bhh₃ k₁₂), one half
        // of the state at a time (e₅, e₃ in the stage scratch), weighted and summed.
        let scale = method.scale();
        let (mut err5, mut err3) = (T::zero(), T::zero());
        for half in 0..2 {
            let (k, y, yn) = if half == 0 {
                (&ws.kx, x, ws.xn.as_mut_slice())
            } else {
                (&ws.kv, v, ws.vn.as_mut_slice())
            };
            let (e5, e3) = (ws.xs.as_mut_slice(), ws.vs.as_mut_slice());
            for i in 0..n {
                let (sb, s5) = (combine(&A[12][..12], k, i), combine(&ER[..12], k, i));
                yn[i] = y[i] + h * sb;
                e5[i] = s5;
                e3[i] = sb
                    - T::lit(BHH[0]) * k[0].as_slice()[i]
                    - T::lit(BHH[1]) * k[8].as_slice()[i]
                    - T::lit(BHH[2]) * k[11].as_slice()[i];
            }
            scale.for_each(half * n, y, yn, |i, w| {
                let (a, b) = (e5[i] * w, e3[i] * w);
                err5 += a * a;
                err3 += b * b;
            });
        }
        let mut deno = err5 + T::lit(0.01) * err3;
        if deno.partial_cmp(&T::zero()) != Some(core::cmp::Ordering::Greater) {
            deno = T::one();
        }
        let err = h.abs() * err5 / (T::lit((2 * n) as f64) * deno).sqrt();
        if err.finite() {
            err
        } else {
            T::lit(f64::INFINITY)
        }
    }

    fn accept<D: Dynamics<T>>(
        &self,
        d: &mut D,
        ws: &mut Dop853Workspace<T, D::Coords>,
        s: &mut State<T, D::Coords>,
        h: T,
        t_end: T,
    ) {
        // Stage 13: the acceleration at the end, the first stage of the next step.
        d.acceleration(t_end, &ws.xn, &ws.vn, &mut ws.kv[12]);
        ws.kx[12].as_mut_slice().copy_from_slice(ws.vn.as_slice());
        // The end becomes the state, the start stays in xn, vn for the dense output.
        core::mem::swap(&mut s.x, &mut ws.xn);
        core::mem::swap(&mut s.v, &mut ws.vn);
        s.a.as_mut_slice().copy_from_slice(ws.kv[12].as_slice());
        ws.t_old = s.t;
        ws.h_old = h;
        ws.dense_ready = false;
    }

    /// Hairer's DOP853 controller with its defaults: `h / clamp(err^{1/8} / 0.9, 1/6,
    /// 1/0.333)` (β = 0: no PI term; `err^{1/8}` by three square roots), after a
    /// rejection no larger than the rejected step; for a rejected step
    /// `h / min(1/0.333, err^{1/8} / 0.9)`.
    fn next_step<C: Coordinates<T>>(
        &self,
        ws: &mut Dop853Workspace<T, C>,
        h: T,
        err: T,
        accepted: bool,
    ) -> T {
        let (safe, facc1, facc2) = (T::lit(0.9), T::lit(1.0 / 0.333), T::lit(1.0 / 6.0));
        let fac11 = err.sqrt().sqrt().sqrt();
        if accepted {
            let fac = (fac11 / safe).min(facc1).max(facc2);
            let mut h_new = h / fac;
            if ws.rejected {
                h_new = h_new.min(h);
            }
            ws.rejected = false;
            h_new
        } else {
            ws.rejected = true;
            h / facc1.min(fac11 / safe)
        }
    }

    fn dense<D: Dynamics<T>>(
        &self,
        d: &mut D,
        ws: &mut Dop853Workspace<T, D::Coords>,
        end: &State<T, D::Coords>,
        t: T,
        x: &mut D::Coords,
        v: &mut D::Coords,
    ) {
        if !ws.dense_ready {
            prepare_dense(d, ws, end);
        }
        let th = (t - ws.t_old) / ws.h_old;
        let th1 = T::one() - th;
        let eval = |r: &[D::Coords; 8], i: usize| {
            let r = |k: usize| r[k].as_slice()[i];
            r(0) + th
                * (r(1)
                    + th1
                        * (r(2)
                            + th * (r(3) + th1 * (r(4) + th * (r(5) + th1 * (r(6) + th * r(7)))))))
        };
        for i in 0..x.as_slice().len() {
            x.as_mut_slice()[i] = eval(&ws.rx, i);
            v.as_mut_slice()[i] = eval(&ws.rv, i);
        }
    }

    fn dense_evaluations_made<C: Coordinates<T>>(&self, ws: &Dop853Workspace<T, C>) -> usize {
        ws.dense_evaluations
    }
}

/// The three extra stages and the coefficients of the continuous extension of the last
/// accepted step, from its start (in `xn`, `vn`) to `end`.
fn prepare_dense<T: Real, D: Dynamics<T>>(
    d: &mut D,
    ws: &mut Dop853Workspace<T, D::Coords>,
    end: &State<T, D::Coords>,
) {
    let (t, h) = (ws.t_old, ws.h_old);
    // Move the start out of the workspace (into the spare buffers' place) for the
    // stages, which borrow the workspace, and back after.
    let (mut x0, mut v0) = match ws.spare.take() {
        Some(p) => p,
        None => (ws.xn.clone(), ws.vn.clone()),
    };
    core::mem::swap(&mut ws.xn, &mut x0);
    core::mem::swap(&mut ws.vn, &mut v0);
    {
        let (x, v) = (x0.as_slice(), v0.as_slice());
        stage::<T, D, 13>(d, ws, x, v, t, h, t + h);
        stage::<T, D, 14>(d, ws, x, v, t, h, t + h);
        stage::<T, D, 15>(d, ws, x, v, t, h, t + h);
        ws.dense_evaluations += 3;
        fill(&ws.kx, &mut ws.rx, x, end.x.as_slice(), h);
        fill(&ws.kv, &mut ws.rv, v, end.v.as_slice(), h);
    }
    core::mem::swap(&mut ws.xn, &mut x0);
    core::mem::swap(&mut ws.vn, &mut v0);
    ws.spare = Some((x0, v0));
    ws.dense_ready = true;
}

/// Hairer's `cont` for one half of the state.
fn fill<T: Real, C: Coordinates<T>>(k: &[C; 16], r: &mut [C; 8], y0: &[T], y1: &[T], h: T) {
    for i in 0..y0.len() {
        let ydiff = y1[i] - y0[i];
        let bspl = h * k[0].as_slice()[i] - ydiff;
        r[0].as_mut_slice()[i] = y0[i];
        r[1].as_mut_slice()[i] = ydiff;
        r[2].as_mut_slice()[i] = bspl;
        r[3].as_mut_slice()[i] = ydiff - h * k[12].as_slice()[i] - bspl;
        for (row, dd) in DD.iter().enumerate() {
            r[4 + row].as_mut_slice()[i] = h * combine(dd, k, i);
        }
    }
}

/// Stage `S` (0-based) of a step from `(x, v)` at `t`: `y_S = y + h Σ_{j<S} a_{Sj} k_j`,
/// `k_S = (v_S, a(t + c_S h, y_S))`, the stages with `c = 1` (11 and 12) at `t_end`.
#[inline(always)]
fn stage<T: Real, D: Dynamics<T>, const S: usize>(
    d: &mut D,
    ws: &mut Dop853Workspace<T, D::Coords>,
    x: &[T],
    v: &[T],
    t: T,
    h: T,
    t_end: T,
) {
    {
        let (xs, vs) = (ws.xs.as_mut_slice(), ws.vs.as_mut_slice());
        for i in 0..x.len() {
            xs[i] = x[i] + h * combine(&A[S][..S], &ws.kx, i);
            vs[i] = v[i] + h * combine(&A[S][..S], &ws.kv, i);
        }
    }
    ws.kx[S].as_mut_slice().copy_from_slice(ws.vs.as_slice());
    let ts = if S == 11 || S == 12 {
        t_end
    } else {
        t + T::lit(C[S]) * h
    };
    d.acceleration(ts, &ws.xs, &ws.vs, &mut ws.kv[S]);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nodes_are_the_row_sums() {
        // Exact in the published digits (to 6e-29); in f64 to the rounding of the sum,
        // a few ulps of Σ|aᵢⱼ| (row 9 has entries of 40).
        for (i, row) in A.iter().enumerate() {
            let sum: f64 = row.iter().sum();
            let size: f64 = row.iter().map(|a| a.abs()).sum();
            let tol = 4.0 * f64::EPSILON * size;
            assert!(
                (sum - C[i]).abs() <= tol,
                "row {}: {sum} vs {}",
                i + 1,
                C[i]
            );
        }
    }

    #[test]
    fn weights_satisfy_the_order_conditions() {
        let b = &A[12];
        let c = &C[..15];
        let dot = |w: &[f64], k: i32| -> f64 { w.iter().zip(c).map(|(w, c)| w * c.powi(k)).sum() };
        // Quadrature to order 8: Σ bᵢ cᵢᵏ = 1/(k+1), k ≤ 7 (and not for k = 8).
        for k in 0..8 {
            assert!((dot(b, k) - 1.0 / (k + 1) as f64).abs() < 1e-14, "b c^{k}");
        }
        assert!((dot(b, 8) - 1.0 / 9.0).abs() > 1e-6);
        // Σ bᵢ aᵢⱼ cⱼᵏ = 1/((k+1)(k+2)), k ≤ 6.
        for k in 0..7 {
            let s: f64 = (0..15)
                .map(|i| b[i] * (0..15).map(|j| A[i][j] * C[j].powi(k)).sum::<f64>())
                .sum();
            assert!(
                (s - 1.0 / ((k + 1) * (k + 2)) as f64).abs() < 1e-14,
                "b A c^{k}"
            );
        }
        // The fifth-order error weights annihilate cᵏ, k ≤ 4, and not k = 5.
        for k in 0..5 {
            assert!(dot(&ER, k).abs() < 1e-14, "er c^{k}");
        }
        assert!(dot(&ER, 5).abs() > 1e-4);
        // The third-order weights on stages 1, 9, 12.
        let mut bhh = [0.0; 15];
        (bhh[0], bhh[8], bhh[11]) = (BHH[0], BHH[1], BHH[2]);
        for k in 0..3 {
            assert!(
                (dot(&bhh, k) - 1.0 / (k + 1) as f64).abs() < 1e-15,
                "bhh c^{k}"
            );
        }
        assert!((dot(&bhh, 3) - 0.25).abs() > 1e-3);
    }
}
