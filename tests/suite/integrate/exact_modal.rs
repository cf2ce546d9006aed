//! Exact stepping in modal coordinates (the path of classically damped systems of more
//! than one DOF) against oracles that do not share its modes: the rigid-body motion of
//! the centre of mass, harmonic steady states from the complex impedance (`Frf`), the
//! closed forms of decoupled oscillators (`MassSpringDamper`), static equilibria, and
//! exact stepping at another step size. Rigid-body modes, repeated frequencies, graded
//! systems, nearly classical damping, f32, huge ω h, the harmonic hold at multiples of π,
//! output between steps, events and non-finite loads.

use nalgebra::{DMatrix, DVector, dmatrix};
use num_complex::Complex;
use std::borrow::Cow;
use std::cell::Cell;
use vibration::analytic::ClosedForm;
use vibration::forcing::{AtDof, Harmonic, Load, Step, load_fn};
use vibration::frequency::Frf;
use vibration::integrate::{Direction, Event, Output, Simulation, StateTransition, Trajectory};
use vibration::matrix::SymmetricMatrix;
use vibration::system::DampingStructure;
use vibration::{
    ChainLink, MassSpringDamper, MdofSystem, QuarterCar, QuarterCarParameters, SecondOrderSystem,
    VibrationError,
};

/// A system that forwards everything to an `MdofSystem` and counts the calls of
/// `state_matrix`, which only the dense (non-modal) transition makes: which path a run
/// took, through the public API.
struct Probe {
    s: MdofSystem<f64>,
    dense: Cell<usize>,
}

impl Probe {
    fn new(s: MdofSystem<f64>) -> Self {
        Self {
            s,
            dense: Cell::new(0),
        }
    }

    /// Whether the runs since the last call took the dense path (and resets the count).
    fn took_dense_path(&self) -> bool {
        self.dense.replace(0) > 0
    }
}

impl SecondOrderSystem<f64> for Probe {
    type Coords = DVector<f64>;
    fn dof(&self) -> usize {
        self.s.dof()
    }
    fn zero_coords(&self) -> DVector<f64> {
        self.s.zero_coords()
    }
    fn mass_matrix(&self) -> DMatrix<f64> {
        self.s.mass_matrix()
    }
    fn damping_matrix(&self) -> DMatrix<f64> {
        self.s.damping_matrix()
    }
    fn stiffness_matrix(&self) -> DMatrix<f64> {
        self.s.stiffness_matrix()
    }
    fn mass_storage(&self) -> vibration::Result<Cow<'_, SymmetricMatrix<f64>>> {
        self.s.mass_storage()
    }
    fn damping_storage(&self) -> vibration::Result<Cow<'_, SymmetricMatrix<f64>>> {
        self.s.damping_storage()
    }
    fn stiffness_storage(&self) -> vibration::Result<Cow<'_, SymmetricMatrix<f64>>> {
        self.s.stiffness_storage()
    }
    fn stiffness_elements(&self) -> Option<(DMatrix<f64>, Vec<f64>)> {
        self.s.stiffness_elements()
    }
    fn damping_structure(&self) -> DampingStructure<f64> {
        self.s.damping_structure()
    }
    fn acceleration(
        &self,
        x: &DVector<f64>,
        v: &DVector<f64>,
        f: &DVector<f64>,
        a: &mut DVector<f64>,
    ) {
        self.s.acceleration(x, v, f, a)
    }
    fn state_matrix(&self) -> vibration::Result<DMatrix<f64>> {
        self.dense.set(self.dense.get() + 1);
        self.s.state_matrix()
    }
}

/// The steady state `x(t) = Re(X e^{iωt})`, `X = H(ω) F`, of `sys` under `2 cos ωt` at
/// DOF `j`, from the complex impedance (`Frf`, a direct complex solve: no modes).
struct SteadyState {
    w: f64,
    /// The velocity's errors are compared as `v/vw` (ω unless set).
    vw: f64,
    x: DVector<Complex<f64>>,
    load: AtDof<Harmonic<f64>>,
}

impl SteadyState {
    fn new<S: SecondOrderSystem<f64> + ?Sized>(sys: &S, j: usize, w: f64) -> Self {
        let x = Frf::new(sys).unwrap().column(j, w).unwrap() * Complex::from(2.0);
        let load = AtDof::new(sys.dof(), j, Harmonic::cosine(2.0, w).unwrap()).unwrap();
        Self { w, vw: w, x, load }
    }

    /// `(x, v)` at `t`.
    fn at(&self, t: f64) -> (DVector<f64>, DVector<f64>) {
        let e = Complex::from_polar(1.0, self.w * t);
        let z = self.x.map(|xi| xi * e);
        (z.map(|zi| zi.re), z.map(|zi| -self.w * zi.im))
    }

    /// `max |Xᵢ|`, the response's scale.
    fn scale(&self) -> f64 {
        self.x.iter().fold(0.0_f64, |s, z| s.max(z.norm()))
    }

    /// The worst error of `run` (x, and v/ω or v/vw) relative to the scale.
    fn error(&self, run: &Trajectory<f64, DVector<f64>>) -> f64 {
        let mut worst = 0.0_f64;
        for i in 0..run.len() {
            let st = run.state(i).unwrap();
            let (x, v) = self.at(st.t);
            worst = worst
                .max((&st.x - x).amax())
                .max((&st.v - v).amax() / self.vw);
        }
        worst / self.scale()
    }

    /// Exact stepping with the harmonic hold at ω, steps of `h` over `[0, t1]`, started on
    /// the steady state: its worst error at every step and at `times`.
    fn run_error<S: SecondOrderSystem<f64, Coords = DVector<f64>>>(
        &self,
        sys: &S,
        h: f64,
        t1: f64,
        times: &[f64],
    ) -> f64 {
        let (x0, v0) = self.at(0.0);
        let method = StateTransition::harmonic_hold(self.w).unwrap().with_step(h);
        let mut sim = Simulation::new(sys, &self.load)
            .initial(x0, v0)
            .span(0.0, t1)
            .unwrap();
        let steps = sim.run(&method, Output::steps()).unwrap();
        assert!(steps.last().unwrap().t == t1);
        let mut worst = self.error(&steps);
        if !times.is_empty() {
            let between = sim.run(&method, Output::at(times)).unwrap();
            assert_eq!(between.times(), times);
            worst = worst.max(self.error(&between));
        }
        worst
    }
}

/// The stiffness matrix of a free–free chain of springs `ks` (n = ks.len() + 1), assembled.
fn free_free_stiffness(ks: &[f64]) -> DMatrix<f64> {
    let n = ks.len() + 1;
    let mut k = DMatrix::zeros(n, n);
    for (i, &s) in ks.iter().enumerate() {
        k[(i, i)] += s;
        k[(i + 1, i + 1)] += s;
        k[(i, i + 1)] -= s;
        k[(i + 1, i)] -= s;
    }
    k
}

/// `Σ mᵢ xᵢ / Σ mᵢ`.
fn centre(masses: &[f64], x: &DVector<f64>) -> f64 {
    x.iter().zip(masses).map(|(x, m)| x * m).sum::<f64>() / masses.iter().sum::<f64>()
}

/// Rigid-body modes (ω = 0) of a free–free chain (`MdofSystem::chain` with no ground
/// spring, whose frequencies come from its springs: the rigid-body one exactly 0),
/// undamped, with Rayleigh damping (the rigid-body mode damped by α) and with dashpots
/// beside the springs (`C = 0.01 K`, found classical; the rigid-body mode undamped),
/// under a constant force at one end from a moving start. The centre of mass `u` obeys
/// `u'' + a u' = F/Σm` exactly (`1ᵀK = 0`; `a` = α or 0): at every one of 100 steps of
/// 0.5 s it equals that closed form to 1e-13 of its scale (each step rounds the
/// projection on the modes and the sum back, a few ε; the error accumulates over the
/// steps), and the whole state equals exact stepping at h/7 (the zero-order hold is
/// exact for a constant load at any step size) to 1e-12 of the response's scale.
#[test]
fn rigid_body_modes_of_a_free_free_chain_are_exact() {
    let n = 6;
    let masses: Vec<f64> = (0..n).map(|i| 1.0 + 0.37 * i as f64).collect();
    let links = |c: f64| -> Vec<ChainLink<f64>> {
        (0..n)
            .map(|i| {
                let k = if i == 0 { 0.0 } else { 4.0 + i as f64 };
                ChainLink {
                    mass: masses[i],
                    stiffness: k,
                    damping: c * k,
                }
            })
            .collect()
    };
    let free = MdofSystem::chain(&links(0.0)).unwrap();
    let alpha = 0.2;
    let systems = [
        (free.clone(), 0.0),
        (free.with_rayleigh_damping(alpha, 0.01).unwrap(), alpha),
        (MdofSystem::chain(&links(0.01)).unwrap(), 0.0),
    ];
    let force = 1.5;
    let load = AtDof::new(n, 0, Step::constant(force).unwrap()).unwrap();
    let x0 = DVector::from_fn(n, |i, _| 0.01 * i as f64);
    let v0 = DVector::from_element(n, 0.3);
    let (h, t1) = (0.5, 50.0);
    for (k, (sys, a)) in systems.iter().enumerate() {
        assert_eq!(
            vibration::modal::Modes::new(sys).unwrap().frequencies()[0].value(),
            0.0
        );
        let g = force / masses.iter().sum::<f64>();
        let (u0, w0) = (centre(&masses, &x0), centre(&masses, &v0));
        let u = |t: f64| match *a {
            0.0 => u0 + w0 * t + 0.5 * g * t * t,
            a => u0 + g * t / a - (w0 - g / a) * (-a * t).exp_m1() / a,
        };
        let mut sim = Simulation::new(sys, &load)
            .initial(x0.clone(), v0.clone())
            .span(0.0, t1)
            .unwrap();
        let zoh = StateTransition::zero_order_hold();
        let coarse = sim.run(&zoh.with_step(h), Output::steps()).unwrap();
        let fine = sim.run(&zoh.with_step(h / 7.0), Output::end()).unwrap();
        let scale = u(t1).abs();
        let mut worst = 0.0_f64;
        for i in 0..coarse.len() {
            let st = coarse.state(i).unwrap();
            worst = worst.max((centre(&masses, &st.x) - u(st.t)).abs() / scale);
        }
        assert!(worst < 1e-13, "system {k}: centre of mass off by {worst:e}");
        let (a, b) = (coarse.last().unwrap(), fine.last().unwrap());
        let e = (&a.x - &b.x).amax() / a.x.amax();
        assert!(e < 1e-12, "system {k}: h and h/7 differ by {e:e}");
    }
}

/// BUG: a free–free chain of 5 masses whose stiffness matrix is given assembled
/// (`MdofSystem::new`; springs 3, 1, 4 and 1.5 N/m, so that every row of K sums to
/// exactly 0: K is exactly singular). The eigen solver returns the rigid-body mode at
/// ω₀ = 1.3e-8 rad/s (rounding, `√ε ω_max`: `Modes::is_rigid_body` calls it rigid), and
/// the modal step treats it as a spring: the centre of mass under a constant force drifts
/// from `F t²/(2Σm)` by the relative `ω₀² t²/12`, 1.3e-11 at t = 1000 s (100 steps), 1.3e-9
/// at t = 10⁴ s (the same chain built by `MdofSystem::chain` has ω₀ = 0 and is exact to
/// rounding, as above). Expected: 1e-13 (100 steps, as above).
#[test]
fn rigid_body_mode_of_an_assembled_singular_stiffness_is_exact() {
    let ks = [3.0, 1.0, 4.0, 1.5];
    let masses = [1.8, 0.6, 2.8, 1.1, 3.4];
    let n = masses.len();
    let k = free_free_stiffness(&ks);
    assert!((0..n).all(|i| k.row(i).sum() == 0.0));
    let m = DMatrix::from_diagonal(&DVector::from_column_slice(&masses));
    let sys = MdofSystem::new(m, DMatrix::zeros(n, n), k).unwrap();
    let modes = vibration::modal::Modes::new(&sys).unwrap();
    assert!(modes.is_rigid_body(0).unwrap());
    let force = 1.0;
    let load = AtDof::new(n, 0, Step::constant(force).unwrap()).unwrap();
    let t1 = 1000.0;
    let end = Simulation::new(&sys, &load)
        .span(0.0, t1)
        .unwrap()
        .run(
            &StateTransition::zero_order_hold().with_step(10.0),
            Output::end(),
        )
        .unwrap()
        .last()
        .unwrap();
    let want = force * t1 * t1 / (2.0 * masses.iter().sum::<f64>());
    let e = (centre(&masses, &end.x) - want).abs() / want;
    assert!(
        e < 1e-13,
        "ω₀ = {:e} rad/s: centre of mass off by {e:e}",
        modes.frequencies()[0].value()
    );
}

/// The ring of `n` equal masses `m` and springs `k` (a closed chain, free: one
/// rigid-body mode, the frequencies `2√(k/m) sin(πj/n)`, each twice (j and n − j) but
/// that of j = n/2).
fn ring(n: usize, m: f64, k: f64, c: impl Fn(&DMatrix<f64>) -> DMatrix<f64>) -> MdofSystem<f64> {
    let mut kk = DMatrix::zeros(n, n);
    for i in 0..n {
        let j = (i + 1) % n;
        kk[(i, i)] += k;
        kk[(j, j)] += k;
        kk[(i, j)] -= k;
        kk[(j, i)] -= k;
    }
    let mm = DMatrix::identity(n, n) * m;
    MdofSystem::new(mm, c(&kk), kk).unwrap()
}

/// Repeated frequencies with classical damping that is not Rayleigh's: a ring of 8
/// masses (the rigid-body mode, three double frequencies and a single one) with
/// `C = γ K M⁻¹ K` (a function of `M⁻¹K`: it damps every basis of a double frequency's
/// plane alike, classical whatever shapes the eigen solver picks; the modal path), and
/// two identical 3-mass chains, their DOFs interleaved, damped `0.02 K` and `0.05 K`
/// (each chain's; `C M⁻¹ K` symmetric, but `C` diagonal only in the bases that keep the
/// chains apart, which a double frequency leaves the eigen solver free not to pick: the
/// run may take either path). Each follows the harmonic steady state from `Frf`, at
/// every step and between steps, at ω h = 0.6 and 2.1 (the quarter-period sample), to
/// 1e-12 of its amplitude (30 exact steps, each rounding a few ε).
#[test]
fn repeated_frequencies_with_classical_non_rayleigh_damping() {
    let ring = Probe::new(ring(8, 1.5, 40.0, |k| k * k * (1e-3 / 1.5)));
    // Chain s (s = 0, 1) on DOFs s, s + 2, s + 4, fixed–free: spring i between DOF
    // i − 1 of the chain (the ground for i = 0) and DOF i, with a dashpot β_s kᵢ.
    let n = 6;
    let (mut m, mut k, mut c) = (
        DMatrix::zeros(n, n),
        DMatrix::zeros(n, n),
        DMatrix::zeros(n, n),
    );
    let chain = [(1.0, 30.0), (1.4, 20.0), (0.8, 25.0)];
    for (s, beta) in [(0, 0.02), (1, 0.05)] {
        let dof = |i: usize| 2 * i + s;
        for (i, &(mi, ki)) in chain.iter().enumerate() {
            let b = dof(i);
            m[(b, b)] = mi;
            let mut add = |p: usize, q: usize, v: f64| {
                k[(p, q)] += v;
                c[(p, q)] += v * beta;
            };
            add(b, b, ki);
            if i > 0 {
                let a = dof(i - 1);
                add(a, a, ki);
                add(a, b, -ki);
                add(b, a, -ki);
            }
        }
    }
    let twins = Probe::new(MdofSystem::new(m, c, k).unwrap());
    let w_twins = twins.s.natural_frequencies().unwrap();
    assert!((w_twins[0].value() - w_twins[1].value()).abs() < 1e-12 * w_twins[0].value());
    for (name, sys, dense) in [("ring", &ring, Some(false)), ("twins", &twins, None)] {
        let w = 3.0;
        let steady = SteadyState::new(sys, 0, w);
        for theta in [0.6, 2.1] {
            let h = theta / w;
            let e = steady.run_error(sys, h, 30.0 * h, &[0.37 * h, 7.7 * h, 29.99 * h]);
            let took = sys.took_dense_path();
            assert!(
                e < 1e-12,
                "{name}, ω h = {theta}: {e:e} (dense path: {took})"
            );
            if let Some(d) = dense {
                assert_eq!(took, d, "{name}: dense path");
            }
        }
    }
}

/// Damping that couples two modes of one frequency: two unit masses on springs of 4 N/m,
/// a dashpot `b` between them besides 0.1 N·s/m each to the ground. `C M⁻¹ K = 4 C` is
/// symmetric (classical in exact arithmetic: the modes `x₁ ± x₂` diagonalise it), but the
/// eigen solver's shapes of the double frequency need not be those. Whichever path it
/// takes, the response is the closed forms of the two decoupled oscillators
/// `u'' + c u' + 4u = (f₁ ± f₂)/2` in `u = (x₁ ± x₂)/2` (`c` = 0.1 and 0.1 + 2b), to
/// 1e-13 of its scale over 40 exact steps (zero-order hold, a constant load, from a
/// moving start), for a large `b` (0.05) and one below rounding (1e-17, which a modal
/// step may drop).
#[test]
fn damping_that_couples_two_equal_frequency_modes() {
    for b in [0.05, 1e-17] {
        let c = dmatrix![0.1 + b, -b; -b, 0.1 + b];
        let sys = Probe::new(
            MdofSystem::new(
                dmatrix![1.0, 0.0; 0.0, 1.0],
                c,
                dmatrix![4.0, 0.0; 0.0, 4.0],
            )
            .unwrap(),
        );
        let (f1, f2) = (1.0, -0.25);
        let load = AtDof::new(2, 0, Step::constant(f1).unwrap())
            .unwrap()
            .plus(AtDof::new(2, 1, Step::constant(f2).unwrap()).unwrap());
        let (x0, v0) = (dmatrix![0.1; -0.3], dmatrix![0.2; 0.05]);
        let (x0, v0) = (x0.column(0).into_owned(), v0.column(0).into_owned());
        let run = Simulation::new(&sys, &load)
            .initial(x0.clone(), v0.clone())
            .span(0.0, 20.0)
            .unwrap()
            .run(
                &StateTransition::zero_order_hold().with_step(0.5),
                Output::steps(),
            )
            .unwrap();
        // u = (x₁ + x₂)/2 with damping 0.1, w = (x₁ − x₂)/2 with 0.1 + 2b.
        let mode = |sign: f64, c: f64| {
            let s = MassSpringDamper::new(1.0, c, 4.0).unwrap();
            let free = s
                .free_response((x0[0] + sign * x0[1]) / 2.0, (v0[0] + sign * v0[1]) / 2.0)
                .unwrap();
            let step = s
                .step_response(Step::constant((f1 + sign * f2) / 2.0).unwrap())
                .unwrap();
            move |t: f64| free.at(t).unwrap().x + step.at(t).unwrap().x
        };
        let (u, w) = (mode(1.0, 0.1), mode(-1.0, 0.1 + 2.0 * b));
        let mut worst = 0.0_f64;
        for i in 0..run.len() {
            let st = run.state(i).unwrap();
            let (ui, wi) = (u(st.t), w(st.t));
            worst = worst
                .max((st.x[0] - (ui + wi)).abs())
                .max((st.x[1] - (ui - wi)).abs());
        }
        let scale = run
            .displacements()
            .iter()
            .fold(0.0_f64, |s, x| s.max(x.amax()));
        let took = sys.took_dense_path();
        assert!(
            worst < 1e-13 * scale,
            "b = {b}: {:e} (dense path: {took})",
            worst / scale
        );
    }
}

/// A fixed–free chain of 12 links, masses `10^{−a t}` kg and springs `1e3·10^{−b t}`
/// N/m (`t = i/11` along the chain), dashpots `c kᵢ`.
fn graded_chain(a: f64, b: f64, c: f64) -> (MdofSystem<f64>, Vec<ChainLink<f64>>) {
    let n = 12;
    let links: Vec<ChainLink<f64>> = (0..n)
        .map(|i| {
            let t = i as f64 / (n - 1) as f64;
            let k = 1e3 * 10f64.powf(-b * t);
            ChainLink {
                mass: 10f64.powf(-a * t),
                stiffness: k,
                damping: c * k,
            }
        })
        .collect();
    (MdofSystem::chain(&links).unwrap(), links)
}

/// Graded chains (masses over 6 decades, springs over 6, both, and against each other:
/// ω from 2.6e-5 to 3.7e4 rad/s), whose modes' small components are inaccurate relative
/// to themselves, undamped, Rayleigh-damped and with dashpots `1e-4 kᵢ` (found
/// classical): started at the static equilibrium under a constant tip force
/// (`xᵢ = Σ_{l≤i} F/k_l`, independent of the modes), exact stepping (zero-order hold)
/// stays there to 1e-12 of it over 100 steps at h = 1e-3, 1 and 100 s (each step
/// projects on the modes and sums back, a few ε, amplified where the M-orthonormal
/// shapes mix DOFs of very different mass); and the Rayleigh-damped ones follow the
/// harmonic steady state from `Frf` near their first mode to 1e-12 of its amplitude over
/// 100 steps at ω h = 0.3 and 3.
#[test]
fn graded_systems_step_exactly_in_modal_coordinates() {
    for (a, b) in [(6.0, 0.0), (0.0, 6.0), (6.0, 6.0), (-6.0, 6.0)] {
        let (chain, links) = graded_chain(a, b, 0.0);
        let n = links.len();
        let systems = [
            chain.clone(),
            chain.clone().with_rayleigh_damping(0.1, 1e-4).unwrap(),
            graded_chain(a, b, 1e-4).0,
        ];
        let force = 1.0;
        let mut x0 = DVector::zeros(n);
        let mut acc = 0.0;
        for i in 0..n {
            acc += force / links[i].stiffness;
            x0[i] = acc;
        }
        let load = AtDof::new(n, n - 1, Step::constant(force).unwrap()).unwrap();
        for (j, sys) in systems.iter().enumerate() {
            for h in [1e-3, 1.0, 100.0] {
                let run = Simulation::new(sys, &load)
                    .initial(x0.clone(), DVector::zeros(n))
                    .span(0.0, 100.0 * h)
                    .unwrap()
                    .run(
                        &StateTransition::zero_order_hold().with_step(h),
                        Output::steps(),
                    )
                    .unwrap();
                let drift = run
                    .displacements()
                    .iter()
                    .fold(0.0_f64, |s, x| s.max((x - &x0).amax()));
                let e = drift / x0.amax();
                assert!(
                    e < 1e-12,
                    "masses 1e-{a}, springs 1e-{b}, system {j}, h {h}: {e:e}"
                );
            }
        }
        let sys = &systems[1];
        let w = 1.1 * sys.natural_frequencies().unwrap()[0].value();
        let steady = SteadyState::new(sys, n - 1, w);
        for theta in [0.3, 3.0] {
            let h = theta / w;
            let e = steady.run_error(sys, h, 100.0 * h, &[]);
            assert!(
                e < 1e-12,
                "masses 1e-{a}, springs 1e-{b}, ω h = {theta}: {e:e}"
            );
        }
    }
}

/// A chain of 6 (masses 1 to 2.5 kg, springs 100 to 150 N/m), its lumped (diagonal) and
/// a consistent (tridiagonal) mass, damped `C = 1e-3 K + δ·0.2·D` with `D` a unit
/// dashpot between the first two masses (non-proportional, about δ of `‖C‖`):
/// - δ = 1e-10, far above rounding, is not classical: the dense path (which the run
///   must take: a modal step would drop it);
/// - δ = 1e-14, at rounding, may be taken as classical (the consistent mass takes the
///   modal path) and dropped;
///
/// either way the run follows the harmonic steady state from `Frf` at the first
/// resonance (lightly damped, where the damping matters most) to 1e-12 of its amplitude
/// over 100 steps at ω h = 0.3.
#[test]
fn nearly_classical_damping_is_not_dropped() {
    let n = 6;
    let links: Vec<ChainLink<f64>> = (0..n)
        .map(|i| ChainLink {
            mass: 1.0 + 0.3 * i as f64,
            stiffness: 100.0 + 10.0 * i as f64,
            damping: 0.0,
        })
        .collect();
    let chain = MdofSystem::chain(&links).unwrap();
    let (lumped, k) = (chain.mass_matrix(), chain.stiffness_matrix());
    let mut consistent = lumped.clone();
    for i in 0..n - 1 {
        consistent[(i, i + 1)] = 0.1;
        consistent[(i + 1, i)] = 0.1;
    }
    let mut d = DMatrix::zeros(n, n);
    d[(0, 0)] = 1.0;
    d[(1, 1)] = 1.0;
    d[(0, 1)] = -1.0;
    d[(1, 0)] = -1.0;
    for (name, m) in [("lumped", &lumped), ("consistent", &consistent)] {
        for delta in [1e-10, 1e-14] {
            let c = &k * 1e-3 + &d * (delta * 0.2);
            let sys = Probe::new(MdofSystem::new(m.clone(), c, k.clone()).unwrap());
            let w = sys.natural_frequencies().unwrap()[0].value();
            let steady = SteadyState::new(&sys, n - 1, w);
            let h = 0.3 / w;
            let e = steady.run_error(&sys, h, 100.0 * h, &[]);
            let dense = sys.took_dense_path();
            assert!(
                e < 1e-12,
                "{name}, δ = {delta:e}: {e:e} (dense path: {dense})"
            );
            if delta == 1e-10 {
                assert!(
                    dense,
                    "{name}: a 1e-10 non-proportional part taken as classical"
                );
            }
        }
    }
}

/// A normwise mode-by-mode test of classical damping (`C φⱼ = cⱼ M φⱼ` within
/// `64 n ε (‖C‖∞ + |cⱼ| ‖M‖∞) ‖φⱼ‖∞`) cannot see a dashpot at the soft end of a graded
/// system far above rounding there (`‖C‖∞` is the stiff end's), so a general C with a
/// non-diagonal M is taken as not classical and runs on the dense path. A chain of 8
/// unit masses on springs from 1e3 down to 1e-6 N/m (consistent, tridiagonal mass 0.1
/// off the diagonal, so the entrywise test of a diagonal M is not used), `C = K` plus a
/// dashpot between the last two masses of 1e-4 times the last link's damping (1e-10
/// N·s/m): the modal path would drop the dashpot's coupling of the two lowest modes and
/// miss the harmonic steady state from `Frf` at the second frequency by 5.2e-8 of its
/// amplitude (DOP853 at 1e-13 follows it to 1e-13). The dense path keeps it; its
/// exponential is accurate normwise, which on these nine decades is 3.3e-10 of the
/// amplitude (4e-10 with a dashpot 1e-2 of the link's): the bound is 5e-9, ten times
/// under the dropped coupling's error.
#[test]
fn nearly_classical_damping_of_a_graded_system_is_not_dropped() {
    let n = 8;
    let links: Vec<ChainLink<f64>> = (0..n)
        .map(|i| ChainLink {
            mass: 1.0,
            stiffness: 1e3 * 10f64.powf(-9.0 * i as f64 / (n - 1) as f64),
            damping: 0.0,
        })
        .collect();
    let chain = MdofSystem::chain(&links).unwrap();
    let (mut m, k) = (chain.mass_matrix(), chain.stiffness_matrix());
    for i in 0..n - 1 {
        m[(i, i + 1)] = 0.1;
        m[(i + 1, i)] = 0.1;
    }
    let d = 1e-4 * links[n - 1].stiffness;
    let mut c = k.clone();
    c[(n - 2, n - 2)] += d;
    c[(n - 1, n - 1)] += d;
    c[(n - 2, n - 1)] -= d;
    c[(n - 1, n - 2)] -= d;
    let sys = Probe::new(MdofSystem::new(m, c, k).unwrap());
    let w = sys.natural_frequencies().unwrap()[1].value();
    let steady = SteadyState::new(&sys, n - 1, w);
    let h = 0.3 / w;
    let e = steady.run_error(&sys, h, 100.0 * h, &[]);
    assert!(
        sys.took_dense_path(),
        "a non-diagonal M with a general C taken as classical"
    );
    assert!(e < 5e-9, "{e:e}");
}

/// A fixed–free chain of `n` links (masses 1 + 0.3 i kg, springs 60 + 15 i N/m) with
/// Rayleigh damping (α, β): the modal path, declared.
fn rayleigh_chain<T: vibration::Real>(n: usize, alpha: f64, beta: f64) -> MdofSystem<T> {
    let links: Vec<ChainLink<T>> = (0..n)
        .map(|i| ChainLink {
            mass: T::lit(1.0 + 0.3 * i as f64),
            stiffness: T::lit(60.0 + 15.0 * i as f64),
            damping: T::lit(0.0),
        })
        .collect();
    MdofSystem::chain(&links)
        .unwrap()
        .with_rayleigh_damping(T::lit(alpha), T::lit(beta))
        .unwrap()
}

/// f32 systems on the modal path (generic `Real`): a Rayleigh-damped chain of 8 under a
/// constant tip force (zero-order hold, exact for it) at ω_max h ≈ 1.5 and, with a stiff
/// first link (1e9 N/m), at ω_max h ≈ 3.2e3, against exact stepping in f64 of the same
/// (f32-rounded) system: every step of 100 to 1e-5 of the response's scale (each step
/// rounds at a few f32 ulps, 6e-8, in the projection on 8 modes and back; 100 steps).
#[test]
fn f32_systems_step_exactly_in_modal_coordinates() {
    let n = 8;
    for stiff in [None, Some(1e9)] {
        // The links in f32, widened.
        let links: Vec<ChainLink<f64>> = (0..n)
            .map(|i| ChainLink {
                mass: ((1.0 + 0.3 * i as f64) as f32) as f64,
                stiffness: match (i, stiff) {
                    (0, Some(k)) => k,
                    _ => ((60.0 + 15.0 * i as f64) as f32) as f64,
                },
                damping: 0.0,
            })
            .collect();
        let s64 = MdofSystem::chain(&links)
            .unwrap()
            .with_rayleigh_damping(0.1_f32 as f64, 1e-3_f32 as f64)
            .unwrap();
        let links32: Vec<ChainLink<f32>> = links
            .iter()
            .map(|l| ChainLink {
                mass: l.mass as f32,
                stiffness: l.stiffness as f32,
                damping: 0.0,
            })
            .collect();
        let s32 = MdofSystem::chain(&links32)
            .unwrap()
            .with_rayleigh_damping(0.1_f32, 1e-3_f32)
            .unwrap();
        let h = 0.1;
        let r64 = Simulation::new(
            &s64,
            &AtDof::new(n, n - 1, Step::constant(5.0).unwrap()).unwrap(),
        )
        .span(0.0, 100.0 * h)
        .unwrap()
        .run(
            &StateTransition::zero_order_hold().with_step(h),
            Output::steps(),
        )
        .unwrap();
        let load32 = AtDof::new(n, n - 1, Step::constant(5.0_f32).unwrap()).unwrap();
        let r32 = Simulation::new(&s32, &load32)
            .span(0.0, 100.0 * h as f32)
            .unwrap()
            .run(
                &StateTransition::zero_order_hold().with_step(h as f32),
                Output::steps(),
            )
            .unwrap();
        assert_eq!(r32.len(), r64.len());
        let scale = r64
            .displacements()
            .iter()
            .fold(0.0_f64, |s, x| s.max(x.amax()));
        let mut worst = 0.0_f64;
        for (a, b) in r32.displacements().iter().zip(r64.displacements()) {
            worst = worst.max((a.map(|x| x as f64) - b).amax());
        }
        assert!(
            worst < 1e-5 * scale,
            "stiff link {stiff:?}: {:e}",
            worst / scale
        );
    }
}

/// Huge ω h on the modal path: a chain whose first link is 1e12 N/m (ω_max ≈ 1e6
/// rad/s) stepped at h = 1 s (ω_max h ≈ 1e6), undamped and Rayleigh-damped (the stiff
/// mode at ζ ≈ 1e-8 and ≈ 50): from the static equilibrium under a constant force it
/// stays there (zero-order hold) to 1e-12 over 100 steps; and with the harmonic hold at
/// ω = 0.5 (ω h = 0.5) it follows the harmonic steady state from `Frf` to 1e-12 of its
/// amplitude over 100 steps (x, and v/ω_max: the start's rounding alone sets the stiff
/// mode going at `ε |X|`, its velocity `ε ω_max |X|`, 4e-10 of `ω |X|`).
#[test]
fn huge_omega_h_on_the_modal_path() {
    let links = [(1.0, 1e12), (2.0, 3.0), (1.5, 2.0)].map(|(m, k)| ChainLink {
        mass: m,
        stiffness: k,
        damping: 0.0,
    });
    let chain = MdofSystem::chain(&links).unwrap();
    let wmax = chain.natural_frequencies().unwrap()[2].value();
    assert!(wmax > 9e5);
    for sys in [
        chain.clone(),
        chain.clone().with_rayleigh_damping(0.02, 0.0).unwrap(),
        chain.clone().with_rayleigh_damping(0.02, 1e-4).unwrap(),
    ] {
        let force = 2.0;
        let x0 = DVector::from_vec(vec![
            force / 1e12,
            force / 1e12 + force / 3.0,
            force / 1e12 + force / 3.0 + force / 2.0,
        ]);
        let load = AtDof::new(3, 2, Step::constant(force).unwrap()).unwrap();
        let run = Simulation::new(&sys, &load)
            .initial(x0.clone(), DVector::zeros(3))
            .span(0.0, 100.0)
            .unwrap()
            .run(
                &StateTransition::zero_order_hold().with_step(1.0),
                Output::steps(),
            )
            .unwrap();
        let drift = run
            .displacements()
            .iter()
            .fold(0.0_f64, |s, x| s.max((x - &x0).amax()));
        assert!(
            drift < 1e-12 * x0.amax(),
            "{:?}: {:e}",
            sys.damping_structure(),
            drift / x0.amax()
        );
        let mut steady = SteadyState::new(&sys, 2, 0.5);
        steady.vw = wmax;
        let e = steady.run_error(&sys, 1.0, 100.0, &[0.3, 50.5, 99.99]);
        assert!(
            e < 1e-12,
            "{:?}: steady state {e:e}",
            sys.damping_structure()
        );
    }
}

/// The harmonic hold on the modal path at ω h a multiple of π (where the hold's two
/// samples coincide up to sign and the quarter-period sample determines the sinusoid),
/// next to it, and on a shortened last step of ω h = π (span 0.85 = 3 × 0.25 + 0.1 at
/// ω = 10π): a Rayleigh-damped chain of 4 under `2 cos ωt` follows the harmonic steady
/// state from `Frf`, at every step and at times between steps (a partial step of ω τ =
/// π, and inside the last step), to 1e-12 of its amplitude (up to 30 steps).
#[test]
fn harmonic_hold_at_multiples_of_pi_on_the_modal_path() {
    let pi = std::f64::consts::PI;
    let sys = Probe::new(rayleigh_chain(4, 0.1, 0.01));
    for (w, h, t1) in [
        (3.0, pi / 3.0, 10.0 * pi / 3.0),
        (3.0, 2.0 * pi / 3.0, 20.0 * pi / 3.0),
        (3.0, (pi - 2e-8) / 3.0, 30.0 * (pi - 2e-8) / 3.0),
        (3.0, (pi + 1e-9) / 3.0, 30.0 * (pi + 1e-9) / 3.0),
        (10.0 * pi, 0.25, 0.85),
    ] {
        let steady = SteadyState::new(&sys, 3, w);
        // Inside a step, a partial step of ω τ = π, and inside the last step.
        let mut times = vec![0.3 * h, 1.77 * h, h + pi / w, t1 - 1e-3 * h];
        times.sort_by(f64::total_cmp);
        let e = steady.run_error(&sys, h, t1, &times);
        assert!(e < 1e-12, "ω h = {}: {e:e}", w * h);
    }
    assert!(!sys.took_dense_path());
}

/// Output between steps and events on the modal path: a Rayleigh-damped chain of 5 on
/// the harmonic steady state (from `Frf`) under `2 cos 3t` at its tip, steps of ω h =
/// 0.6 and 2.1 (then a partial step longer than a quarter period samples the load a
/// quarter period in). Every zero of `x₀` (`|X₀| cos(ωt + arg X₀) = 0`, closed form) and
/// every peak of `x₂` is found, at its closed-form time to `1e-12 · max|X|/(ω|Xᵢ|)` s
/// (the state is exact to ~1e-13 of `max|X|`, and `x` crosses at speed `ω|Xᵢ|`), with the
/// state there on the steady state to 1e-12; the steps themselves are bit for bit those
/// of a run without events; a terminal event ends the run at the first zero.
#[test]
fn output_between_steps_and_events_on_the_modal_path() {
    let sys = Probe::new(rayleigh_chain(5, 0.1, 0.01));
    let w = 3.0;
    let steady = SteadyState::new(&sys, 4, w);
    let (x0, v0) = steady.at(0.0);
    let t1 = 6.0;
    let zeros = |i: usize, offset: f64| -> Vec<f64> {
        // ωt + arg Xᵢ = offset + kπ (mod 2π handled by k).
        let phase = steady.x[i].arg();
        (-2..10)
            .map(|k| (offset + k as f64 * std::f64::consts::PI - phase) / w)
            .filter(|&t| t > 0.0 && t <= t1)
            .collect()
    };
    let crossings = zeros(0, std::f64::consts::FRAC_PI_2);
    // Peaks: v₂ ∝ −sin(ωt + arg X₂) falls through 0 where ωt + arg X₂ = 2πk.
    let peaks: Vec<f64> = zeros(2, 0.0)
        .into_iter()
        .filter(|&t| (w * t + steady.x[2].arg()).cos() > 0.0)
        .collect();
    let events = [Event::zero_crossing(0, Direction::Either), Event::peak(2)];
    for theta in [0.6, 2.1] {
        let h = theta / w;
        let method = StateTransition::harmonic_hold(w).unwrap().with_step(h);
        let mut sim = Simulation::new(&sys, &steady.load)
            .initial(x0.clone(), v0.clone())
            .span(0.0, t1)
            .unwrap();
        let plain = sim.run(&method, Output::steps()).unwrap();
        let run = sim
            .run(&method, Output::steps().with_events(&events))
            .unwrap();
        assert_eq!(run.displacements(), plain.displacements());
        assert_eq!(run.velocities(), plain.velocities());
        for (k, want) in [(0, &crossings), (1, &peaks)] {
            let hits: Vec<_> = run.events().iter().filter(|e| e.index == k).collect();
            assert_eq!(hits.len(), want.len(), "ω h = {theta}, event {k}");
            let i = [0, 2][k];
            let tol = 1e-12 * steady.scale() / (w * steady.x[i].norm());
            for (hit, &t) in hits.iter().zip(want.iter()) {
                assert!(
                    (hit.state.t - t).abs() < tol,
                    "ω h = {theta}, event {k}: at {} vs {t}",
                    hit.state.t
                );
                let (x, _) = steady.at(hit.state.t);
                let e = (&hit.state.x - x).amax() / steady.scale();
                assert!(e < 1e-12, "ω h = {theta}, event {k} at {t}: state {e:e}");
            }
        }
        let first = [Event::zero_crossing(0, Direction::Either).terminal()];
        let stopped = sim
            .run(&method, Output::steps().with_events(&first))
            .unwrap();
        let last = stopped.last().unwrap();
        assert!((last.t - crossings[0]).abs() < 1e-12 * steady.scale() / (w * steady.x[0].norm()));
        assert_eq!(stopped.events()[0].state, last);
    }
    assert!(!sys.took_dense_path());
}

/// Non-finite loads on the modal path end the run with a typed error, never a panic or
/// an `Ok` with NaN in it: NaN or ∞ from t = 0.3 (every hold, every output), and NaN
/// only between two steps (0.31 < t < 0.32, steps of 0.05) where only an output time
/// between steps (0.315), an event's search, or the harmonic hold's sample a quarter
/// period into a long step (ω = 100 rad/s: 0.3 + π/200) reads it; a run that never
/// reads it is `Ok` and finite.
#[test]
fn non_finite_loads_on_the_modal_path_are_errors() {
    let sys = rayleigh_chain::<f64>(4, 0.1, 0.01);
    let bad = |from: f64, to: f64, value: f64| {
        load_fn(4, move |t: f64, f: &mut [f64]| {
            f[3] += if t > from && t < to { value } else { 1.0 };
        })
    };
    let holds = [
        StateTransition::zero_order_hold(),
        StateTransition::first_order_hold(),
        StateTransition::harmonic_hold(3.0).unwrap(),
        StateTransition::harmonic_hold(100.0).unwrap(),
    ];
    let events = [Event::new(
        |t: f64, _: &[f64], _: &[f64]| (t - 0.3149).sin(),
        Direction::Either,
    )];
    for (from, to, value) in [
        (0.3, f64::INFINITY, f64::NAN),
        (0.3, f64::INFINITY, f64::INFINITY),
        (0.3, f64::INFINITY, f64::NEG_INFINITY),
        (0.31, 0.32, f64::NAN),
    ] {
        let load = bad(from, to, value);
        let mut sim = Simulation::new(&sys, &load).span(0.0, 1.0).unwrap();
        for (j, m) in holds.into_iter().enumerate() {
            let method = m.with_step(0.05);
            let quarter = j == 3;
            let between_only = to < 1.0;
            let outputs = [
                ("steps", Output::steps()),
                ("end", Output::end()),
                ("at", Output::at(&[0.1, 0.315, 0.9])),
                ("events", Output::steps().with_events(&events)),
            ];
            for (name, out) in outputs {
                let r = sim.run(&method, out);
                let reads_between = name == "at" || name == "events" || quarter;
                if between_only && !reads_between {
                    let run = r.unwrap();
                    assert!(
                        run.displacements()
                            .iter()
                            .all(|x| x.iter().all(|v| v.is_finite()))
                    );
                    continue;
                }
                match r {
                    Err(VibrationError::Diverged { .. } | VibrationError::Overflow { .. }) => {}
                    Err(VibrationError::NonFinite { .. }) => {}
                    other => panic!("{m:?}, {name}, load {value} in ({from}, {to}): {other:?}"),
                }
            }
        }
    }
}

/// `TooManyDegreesOfFreedom` is for non-classical damping beyond `MAX_DOF`: a 401-link
/// chain with equal dashpots on unequal springs (not proportional; found so on the
/// entries of its diagonal M, before any eigen-decomposition) is refused at once, with
/// the limit; a chain with dashpots proportional to its springs takes the modal path,
/// the one of classical systems of any size (60 masses here: beyond 256 DOF the eigen
/// decomposition takes a path too slow for a debug build), and steps a constant tip
/// force exactly (h and h/7 agree to 1e-12 of the response's scale).
#[test]
fn too_many_degrees_of_freedom_only_for_non_classical_damping() {
    let limit = StateTransition::<f64>::MAX_DOF;
    let n = limit + 1;
    let links: Vec<ChainLink<f64>> = (0..n)
        .map(|i| ChainLink {
            mass: 1.0,
            stiffness: 1e3 + i as f64,
            damping: 0.5,
        })
        .collect();
    let chain = MdofSystem::chain(&links).unwrap();
    let load = AtDof::new(n, n - 1, Step::constant(1.0).unwrap()).unwrap();
    let start = std::time::Instant::now();
    let e = Simulation::new(&chain, &load)
        .span(0.0, 1.0)
        .unwrap()
        .run(
            &StateTransition::zero_order_hold().with_step(0.1),
            Output::end(),
        )
        .unwrap_err();
    assert!(start.elapsed().as_secs_f64() < 1.0, "{:?}", start.elapsed());
    assert!(
        matches!(
            e,
            VibrationError::TooManyDegreesOfFreedom { dof, limit: l, .. } if dof == n && l == limit
        ),
        "{e:?}"
    );
    let n = 60;
    let links: Vec<ChainLink<f64>> = (0..n)
        .map(|i| {
            let k = 1e3 + 10.0 * i as f64;
            ChainLink {
                mass: 1.0 + 0.01 * i as f64,
                stiffness: k,
                damping: 2e-3 * k,
            }
        })
        .collect();
    let chain = Probe::new(MdofSystem::chain(&links).unwrap());
    let load = AtDof::new(n, n - 1, Step::constant(10.0).unwrap()).unwrap();
    let mut sim = Simulation::new(&chain, &load).span(0.0, 1.4).unwrap();
    let zoh = StateTransition::zero_order_hold();
    let a = sim
        .run(&zoh.with_step(0.1), Output::end())
        .unwrap()
        .last()
        .unwrap();
    let b = sim
        .run(&zoh.with_step(0.1 / 7.0), Output::end())
        .unwrap()
        .last()
        .unwrap();
    assert!(
        (&a.x - &b.x).amax() < 1e-12 * a.x.amax(),
        "{:e}",
        (&a.x - &b.x).amax() / a.x.amax()
    );
    assert!(!chain.took_dense_path());
}

/// Static (`SVector`) coordinates on the modal path: a quarter car whose tyre damping is
/// proportional to its suspension's (`c_t/k_t = c_s/k_s`, so `C = β K`, found classical)
/// under a harmonic force on the unsprung mass follows the steady state from `Frf` to
/// 1e-12 of its amplitude (100 steps at ω h = 0.5 and 2.5), and equals the same system
/// as an `MdofSystem` in `DVector` coordinates (the modal path) to 1e-15 of it.
#[test]
fn static_coordinates_on_the_modal_path() {
    use nalgebra::Vector2;
    let beta = 0.075;
    let car = QuarterCar::new(QuarterCarParameters {
        sprung_mass: 300.0,
        unsprung_mass: 40.0,
        suspension_stiffness: 2e4,
        suspension_damping: 2e4 * beta,
        tyre_stiffness: 2e5,
        tyre_damping: 2e5 * beta,
    })
    .unwrap();
    let mdof = Probe::new(
        MdofSystem::new(
            car.mass_matrix(),
            car.damping_matrix(),
            car.stiffness_matrix(),
        )
        .unwrap(),
    );
    let w = 12.0;
    let steady = SteadyState::new(&mdof, 1, w);
    let (x0, v0) = steady.at(0.0);
    for theta in [0.5, 2.5] {
        let h = theta / w;
        let method = StateTransition::harmonic_hold(w).unwrap().with_step(h);
        let run = Simulation::new(&car, &steady.load)
            .initial(Vector2::new(x0[0], x0[1]), Vector2::new(v0[0], v0[1]))
            .span(0.0, 100.0 * h)
            .unwrap()
            .run(&method, Output::steps())
            .unwrap();
        let dynamic = Simulation::new(&mdof, &steady.load)
            .initial(x0.clone(), v0.clone())
            .span(0.0, 100.0 * h)
            .unwrap()
            .run(&method, Output::steps())
            .unwrap();
        let mut worst = (0.0_f64, 0.0_f64);
        for i in 0..run.len() {
            let (a, b) = (run.state(i).unwrap(), dynamic.state(i).unwrap());
            let (x, _) = steady.at(a.t);
            worst.0 = worst
                .0
                .max((a.x[0] - x[0]).abs())
                .max((a.x[1] - x[1]).abs());
            worst.1 = worst
                .1
                .max((a.x[0] - b.x[0]).abs())
                .max((a.x[1] - b.x[1]).abs());
        }
        let scale = steady.scale();
        assert!(
            worst.0 < 1e-12 * scale,
            "ω h = {theta}: {:e}",
            worst.0 / scale
        );
        assert!(
            worst.1 < 1e-15 * scale,
            "ω h = {theta}: vs DVector {:e}",
            worst.1 / scale
        );
    }
    assert!(!mdof.took_dense_path());
}

/// A jump of the load at a grid time on the modal path: a force switched on at 0.32 s
/// with steps of 0.04 (the step to 0.32 ends just below the jump, a step size of its
/// own, and the next starts from the load after it), first-order hold, on a
/// Rayleigh-damped chain of 5 from a moving start, equals the modal closed form of
/// `ModalModel` (free response plus the delayed step response, all modes) at every step
/// to 1e-12 of the response's scale (50 steps).
#[test]
fn a_jump_at_a_grid_time_on_the_modal_path() {
    use vibration::modal::ModalModel;
    let n = 5;
    let sys = rayleigh_chain::<f64>(n, 0.1, 0.01);
    let step = Step::new(2.0, 0.32).unwrap();
    let load = AtDof::new(n, n - 1, step).unwrap();
    let mut p = vec![0.0; n];
    p[n - 1] = 1.0;
    let model = ModalModel::new(&sys).unwrap();
    let forced = model.step_response(&p, step, n).unwrap();
    let x0 = DVector::from_fn(n, |i, _| 0.01 * (i as f64 - 2.0));
    let v0 = DVector::from_fn(n, |i, _| 0.05 * i as f64);
    // The free response: the harmonic response to a force of amplitude 0.
    let nothing = Harmonic::new(0.0, 1.0, 0.0).unwrap();
    let free = model
        .harmonic_response(&p, nothing, x0.as_slice(), v0.as_slice(), n)
        .unwrap();
    let run = Simulation::new(&sys, &load)
        .initial(x0, v0)
        .span(0.0, 2.0)
        .unwrap()
        .run(
            &StateTransition::first_order_hold().with_step(0.04),
            Output::steps(),
        )
        .unwrap();
    let mut worst = 0.0_f64;
    let mut scale = 0.0_f64;
    for i in 0..run.len() {
        let st = run.state(i).unwrap();
        let want = free.at(st.t).unwrap() + forced.at(st.t).unwrap();
        scale = scale.max(want.amax());
        worst = worst.max((&st.x - want).amax());
    }
    assert!(worst < 1e-12 * scale, "{:e}", worst / scale);
}
