//! Exact scaling identities over the whole exponent range.
//!
//! Multiplying by a power of two is exact in binary floating point, so a change of units
//! by powers of two is an oracle that needs no high precision: the exact answer changes
//! by a known power of two, and a correct implementation must follow it to a few ulps (or
//! return the same typed error on both sides). Three identities, for every closed form
//! and derived quantity of the scalar models, for `SeriesRlc`/`ParallelRlc`, `QuarterCar`
//! (natural frequencies and `road_response`) and `MdofSystem` natural frequencies:
//!
//! * **mass** (a change of the mass unit): `(m, c, k, F₀, I)·2^a` leaves `x, v, a(t)`
//!   unchanged, and every derived quantity but `c_c` (which scales by `2^a`);
//! * **time** (a change of the time unit): `(m, c, k, F₀, I, v₀, ω, t₀) →
//!   (m, 2^{−b}c, 2^{−2b}k, 2^{−2b}F₀, 2^{−b}I, 2^{−b}v₀, 2^{−b}ω, 2^b t₀)` makes the
//!   new `x(2^b t)` equal to the old `x(t)` (velocities by `2^{−b}`, accelerations by
//!   `2^{−2b}`, rates by `2^{−b}`);
//! * **amplitude**: `(x₀, v₀, F₀, I)·2^d` scales every response by `2^d`.
//!
//! The exponents cover the range in which every scaled input stays a normal number:
//! f64 `a ∈ [−1000, 1000]`, `b ∈ [−490, 490]`, `d ∈ [−700, 700]`; f32 `a ∈ [−110, 110]`,
//! `b ∈ [−50, 50]`, `d ∈ [−80, 80]` (base parameters log-uniform in `[1e-4, 1e4]`,
//! `[1e-2, 1e2]` for f32, so damping ratios from about 1e-8 to 1e8, with undamped,
//! spring-less and exactly critical systems mixed in). The deviation is measured in ulps
//! of the expected (unscaled, then exactly rescaled) value; the worst per identity is
//! printed so that it can be quoted.
//!
//! The sample is drawn from a fixed seed (override with `SCALING_SEED=<u64>` to explore).

use nalgebra::DMatrix;
use vibration::forcing::{Harmonic, Step};
use vibration::{
    ChainLink, ClosedForm, MassSpringDamper, MdofSystem, ParallelRlc, QuarterCar,
    QuarterCarParameters, Real, ScalarSystem, SecondOrderSystem, SeriesRlc, VibrationError,
};

/// SplitMix64: a small, deterministic generator.
struct Rng(u64);

impl Rng {
    fn new(salt: u64) -> Self {
        let seed = std::env::var("SCALING_SEED")
            .ok()
            .and_then(|s| s.parse().ok())
            .unwrap_or(0x5ca1_ab1e_u64);
        Rng(seed ^ salt.wrapping_mul(0x9e37_79b9_7f4a_7c15))
    }
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
    /// Log-uniform in `[lo, hi]`.
    fn log(&mut self, lo: f64, hi: f64) -> f64 {
        (lo.ln() + (hi.ln() - lo.ln()) * self.unit()).exp()
    }
    fn int(&mut self, lo: i32, hi: i32) -> i32 {
        lo + (self.next() % (hi - lo + 1) as u64) as i32
    }
    fn chance(&mut self, p: f64) -> bool {
        self.unit() < p
    }
}

/// Exactly `2^e` in f64 for `e ≥ −1074`.
fn two(e: i32) -> f64 {
    if e >= -1022 {
        f64::from_bits(((e + 1023) as u64) << 52)
    } else {
        f64::from_bits(1u64 << (e + 1074))
    }
}

/// `x·2^e` in f64, exactly (the values here stay in range).
fn sc(x: f64, e: i32) -> f64 {
    let h = e / 2;
    x * two(h) * two(e - h)
}

/// The precision of `T`: (significand bits, minimum normal exponent).
fn precision<T: Real>() -> (i32, i32) {
    if T::epsilon().to_f64() == f64::EPSILON {
        (53, -1022)
    } else {
        (24, -126)
    }
}

/// The ulp of `x` in the precision of `T`.
fn ulp<T: Real>(x: f64) -> f64 {
    let (p, emin) = precision::<T>();
    let e = if x == 0.0 {
        emin
    } else {
        (x.abs().log2().floor() as i32).max(emin)
    };
    two(e - p + 1)
}

/// "f64" or "f32".
fn tag<T: Real>() -> &'static str {
    if precision::<T>().0 == 53 {
        "f64"
    } else {
        "f32"
    }
}

/// The exponent of case `i` in `[−r, r]`: the two ends of the range first, then random.
fn exponent(g: &mut Rng, i: usize, r: i32) -> i32 {
    match i {
        0 => -r,
        1 => r,
        _ => g.int(-r, r),
    }
}

/// A named record of the worst deviation of one identity.
struct Worst {
    name: String,
    range: String,
    ulps: f64,
    at: String,
    compared: usize,
    skipped: usize,
    same_error: usize,
}

impl Worst {
    /// The record of identity `what` in the precision of `T`, over exponents
    /// `letter ∈ [−r, r]`.
    fn new<T: Real>(what: &str, letter: char, r: i32) -> Self {
        Self {
            name: format!("{} {what}", tag::<T>()),
            range: format!("{letter} ∈ [−{r}, {r}]"),
            ulps: 0.0,
            at: String::new(),
            compared: 0,
            skipped: 0,
            same_error: 0,
        }
    }

    /// `lhs` (computed on scaled inputs) against `rhs·2^shift` (computed on the unscaled).
    fn compare<T: Real>(
        &mut self,
        what: &str,
        lhs: Result<T, VibrationError>,
        rhs: Result<T, VibrationError>,
        shift: i32,
        case: &dyn Fn() -> String,
    ) {
        match (lhs, rhs) {
            (Ok(l), Ok(r)) => {
                let expected = sc(r.to_f64(), shift);
                let (_, emin) = precision::<T>();
                let max = if emin == -1022 {
                    f64::MAX
                } else {
                    f32::MAX as f64
                };
                // The rescaled value must be representable exactly in T to be an oracle.
                if expected != 0.0 && (expected.abs() < two(emin) || expected.abs() > max) {
                    self.skipped += 1;
                    return;
                }
                let l = l.to_f64();
                self.compared += 1;
                let d = if l == expected {
                    0.0
                } else if l.is_nan()
                    || expected.is_nan()
                    || l.is_infinite()
                    || expected.is_infinite()
                {
                    f64::INFINITY
                } else {
                    (l - expected).abs() / ulp::<T>(expected)
                };
                if d > self.ulps {
                    self.ulps = d;
                    self.at = format!("{what}: {l:e} vs {expected:e} at {}", case());
                }
            }
            (Err(a), Err(b)) => {
                assert_eq!(
                    a,
                    b,
                    "{}: {what}: different errors at {}",
                    self.name,
                    case()
                );
                self.same_error += 1;
            }
            (l, r) => panic!("{}: {what}: {l:?} vs {r:?} at {}", self.name, case()),
        }
    }

    /// The identity check: every output computed on inputs scaled by `2^exponent`
    /// (`scaled`) against the same output computed on the unscaled inputs (`base`)
    /// times `2^(power·exponent)`, where `power = dims[scaling]` is the output's power of
    /// the scaling applied.
    fn identity<T: Real, const N: usize>(
        &mut self,
        scaled: Vec<Output<T, N>>,
        base: &[Output<T, N>],
        scaling: usize,
        exponent: i32,
        case: &dyn Fn() -> String,
    ) {
        assert_eq!(scaled.len(), base.len(), "{}", self.name);
        for ((name, dims, l), (_, _, r)) in scaled.into_iter().zip(base.iter().cloned()) {
            self.compare(name, l, r, dims[scaling] * exponent, case);
        }
    }

    fn finish(self, max_ulps: f64) {
        println!(
            "{:>34} {}: worst {:.2} ulp over {} values ({} same typed error, {} skipped){}",
            self.name,
            self.range,
            self.ulps,
            self.compared,
            self.same_error,
            self.skipped,
            if self.at.is_empty() {
                String::new()
            } else {
                format!(" [{}]", self.at)
            }
        );
        assert!(self.compared > 0);
        assert!(
            self.ulps <= max_ulps,
            "{}: {} ulp > {max_ulps}: {}",
            self.name,
            self.ulps,
            self.at
        );
    }
}

/// The inputs of one scalar case (physical values, in f64).
#[derive(Debug, Clone, Copy)]
struct Case {
    m: f64,
    c: f64,
    k: f64,
    x0: f64,
    v0: f64,
    f0: f64,
    w: f64,
    phi: f64,
    t: f64,
    t0: f64,
    imp: f64,
}

impl Case {
    fn draw(g: &mut Rng, lo: f64, hi: f64) -> Self {
        let m = g.log(lo, hi);
        let mut c = g.log(lo, hi);
        let mut k = g.log(lo, hi);
        if g.chance(0.1) {
            c = 0.0;
        } else if g.chance(0.05) {
            k = 0.0;
        } else if g.chance(0.08) {
            // Exactly critical: short mantissas make c² = 4km exact.
            let mm = (g.int(1, 31) as f64) * two(g.int(-4, 0));
            let ww = (g.int(1, 31) as f64) * two(g.int(-4, 0));
            return Self::with_mck(g, mm, 2.0 * mm * ww, mm * ww * ww, lo, hi);
        }
        Self::with_mck(g, m, c, k, lo, hi)
    }

    fn with_mck(g: &mut Rng, m: f64, c: f64, k: f64, lo: f64, hi: f64) -> Self {
        let w0 = if k > 0.0 { (k / m).sqrt() } else { c / m + 1.0 };
        Self {
            m,
            c,
            k,
            x0: if g.chance(0.1) {
                0.0
            } else {
                g.log(lo, hi) * if g.chance(0.5) { -1.0 } else { 1.0 }
            },
            v0: g.log(lo, hi) * if g.chance(0.5) { -1.0 } else { 1.0 },
            f0: g.log(lo, hi),
            w: if g.chance(0.05) {
                0.0
            } else {
                w0 * g.log(0.1, 10.0)
            },
            phi: g.unit() * 6.0 - 3.0,
            t: g.log(1e-2, 30.0) / w0,
            t0: if g.chance(0.5) {
                0.0
            } else {
                g.log(1e-2, 1.0) / w0
            },
            imp: g.log(lo, hi),
        }
    }

    fn mass(self, a: i32) -> Self {
        Self {
            m: sc(self.m, a),
            c: sc(self.c, a),
            k: sc(self.k, a),
            f0: sc(self.f0, a),
            imp: sc(self.imp, a),
            ..self
        }
    }

    fn time(self, b: i32) -> Self {
        Self {
            c: sc(self.c, -b),
            k: sc(self.k, -2 * b),
            f0: sc(self.f0, -2 * b),
            imp: sc(self.imp, -b),
            v0: sc(self.v0, -b),
            w: sc(self.w, -b),
            t: sc(self.t, b),
            t0: sc(self.t0, b),
            ..self
        }
    }

    fn amplitude(self, d: i32) -> Self {
        Self {
            x0: sc(self.x0, d),
            v0: sc(self.v0, d),
            f0: sc(self.f0, d),
            imp: sc(self.imp, d),
            ..self
        }
    }
}

type Out<T> = Result<T, VibrationError>;

/// One output of a model: its name, its dimensions (the powers of the scalings that
/// multiply it), its value.
type Output<T, const N: usize> = (&'static str, [i32; N], Out<T>);

/// Every response output of a case, with its dimensions (mass, time, amplitude) as the
/// powers of the three scalings that multiply it.
fn responses<T: Real>(p: &Case) -> Vec<Output<T, 3>> {
    let l = T::lit;
    let s = MassSpringDamper::new(l(p.m), l(p.c), l(p.k)).unwrap();
    let mut out = Vec::new();
    let mut motion = |name: [&'static str; 3], m: Out<vibration::Motion<T>>| {
        out.push((name[0], [0, 0, 1], m.clone().map(|m| m.x)));
        out.push((name[1], [0, -1, 1], m.clone().map(|m| m.v)));
        out.push((name[2], [0, -2, 1], m.map(|m| m.a)));
    };
    let free = s.free_response(l(p.x0), l(p.v0)).unwrap();
    motion(["free x", "free v", "free a"], free.at(l(p.t)));
    let h = s
        .harmonic_response(
            Harmonic::new(l(p.f0), l(p.w), l(p.phi)).unwrap(),
            l(p.x0),
            l(p.v0),
        )
        .unwrap();
    motion(["harmonic x", "harmonic v", "harmonic a"], h.at(l(p.t)));
    motion(
        ["transient x", "transient v", "transient a"],
        h.transient(l(p.t)),
    );
    motion(["steady x", "steady v", "steady a"], h.steady_state(l(p.t)));
    let step = s
        .step_response(Step::new(l(p.f0), l(p.t0)).unwrap())
        .unwrap();
    motion(["step x", "step v", "step a"], step.at(l(p.t) + l(p.t0)));
    let imp = s.impulse_response(l(p.imp), l(p.t0)).unwrap();
    motion(
        ["impulse x", "impulse v", "impulse a"],
        imp.at(l(p.t) + l(p.t0)),
    );
    out.push(("steady amplitude", [0, 0, 1], h.steady_amplitude()));
    out.push(("steady phase", [0, 0, 0], h.steady_phase()));
    out.push(("static deflection", [0, 0, 1], step.static_deflection()));
    out
}

/// Every derived quantity, with its dimensions (mass, time).
fn derived<T: Real, S: ScalarSystem<T>>(s: &S) -> Vec<Output<T, 2>> {
    let none = || VibrationError::Overflow {
        quantity: "no oscillation (None)",
    };
    vec![
        ("ω₀", [0, -1], Ok(s.natural_frequency().value())),
        ("ζ", [0, 0], Ok(s.damping_ratio())),
        ("c_c", [1, -1], Ok(s.critical_damping())),
        ("σ", [0, -1], Ok(s.decay_rate())),
        ("Q", [0, 0], Ok(s.quality_factor())),
        (
            "ω_d",
            [0, -1],
            s.damped_natural_frequency()
                .map(|w| w.value())
                .ok_or_else(none),
        ),
        ("δ", [0, 0], s.log_decrement().ok_or_else(none)),
        ("regime", [0, 0], Ok(T::lit(s.regime() as u8 as f64))),
    ]
}

fn scalar_identities<T: Real>(
    cases: usize,
    lo: f64,
    hi: f64,
    ra: i32,
    rb: i32,
    rd: i32,
    max_ulps: f64,
) {
    let mut g = Rng::new(precision::<T>().0 as u64);
    let mut mass = Worst::new::<T>("mass 2^a, responses", 'a', ra);
    let mut time = Worst::new::<T>("time 2^b, responses", 'b', rb);
    let mut amp = Worst::new::<T>("amplitude 2^d, responses", 'd', rd);
    let mut dmass = Worst::new::<T>("mass 2^a, derived", 'a', ra);
    let mut dtime = Worst::new::<T>("time 2^b, derived", 'b', rb);
    for i in 0..cases {
        let p = Case::draw(&mut g, lo, hi);
        let (a, b, d) = (
            exponent(&mut g, i, ra),
            exponent(&mut g, i, rb),
            exponent(&mut g, i, rd),
        );
        let case = || format!("{p:?}, exponents a = {a}, b = {b}, d = {d}");
        let base = responses::<T>(&p);
        mass.identity(responses::<T>(&p.mass(a)), &base, 0, a, &case);
        time.identity(responses::<T>(&p.time(b)), &base, 1, b, &case);
        amp.identity(responses::<T>(&p.amplitude(d)), &base, 2, d, &case);
        let sys = |p: &Case| MassSpringDamper::new(T::lit(p.m), T::lit(p.c), T::lit(p.k)).unwrap();
        let base = derived(&sys(&p));
        dmass.identity(derived(&sys(&p.mass(a))), &base, 0, a, &case);
        dtime.identity(derived(&sys(&p.time(b))), &base, 1, b, &case);
    }
    for w in [mass, time, amp, dmass, dtime] {
        w.finish(max_ulps);
    }
}

#[test]
fn scalar_scaling_f64() {
    scalar_identities::<f64>(4000, 1e-4, 1e4, 1000, 490, 700, 4.0);
}

#[test]
fn scalar_scaling_f32() {
    scalar_identities::<f32>(4000, 1e-2, 1e2, 110, 50, 80, 4.0);
}

/// RLC circuits: an impedance scaling (R, L)·2^a, C·2^{−a} for the series circuit and
/// C·2^a, (R, L)·2^{−a} for the parallel one (the analogue of the mass scaling: every
/// rate and ratio unchanged, c_c = 2√(L/C) scaled by 2^a), and a time scaling (series:
/// R·2^{−b}, C·2^{2b}; parallel: R·2^{b}, L·2^{2b}).
fn rlc_identities<T: Real>(cases: usize, lo: f64, hi: f64, ra: i32, rb: i32, max_ulps: f64) {
    let mut g = Rng::new(7 + precision::<T>().0 as u64);
    let mut ws = Worst::new::<T>("RLC impedance 2^a", 'a', ra);
    let mut wt = Worst::new::<T>("RLC time 2^b", 'b', rb);
    let l = T::lit;
    // Dimensions: (impedance, time), as `derived` gives them.
    let series = |r: f64, ll: f64, c: f64| -> Vec<Output<T, 2>> {
        let s = SeriesRlc::new(l(r), l(ll), l(c)).unwrap();
        let band = s.half_power_frequencies();
        let (lo, hi) = (
            band.lower.expect("both edges"),
            band.upper.expect("both edges"),
        );
        let mut v = vec![
            ("series Q", [0, 0], Ok(s.quality_factor())),
            ("series ω_r", [0, -1], Ok(s.resonant_frequency().value())),
            ("series bandwidth", [0, -1], Ok(s.bandwidth().value())),
            ("series ω_lo", [0, -1], Ok(lo.value())),
            ("series ω_hi", [0, -1], Ok(hi.value())),
        ];
        v.extend(derived(&s));
        v
    };
    let parallel = |r: f64, ll: f64, c: f64| -> Vec<Output<T, 2>> {
        let s = ParallelRlc::new(l(r), l(ll), l(c)).unwrap();
        let mut v = vec![
            ("parallel Q", [0, 0], Ok(s.quality_factor())),
            ("parallel ω_r", [0, -1], Ok(s.resonant_frequency().value())),
            ("parallel bandwidth", [0, -1], Ok(s.bandwidth().value())),
        ];
        v.extend(derived(&s));
        v
    };
    for i in 0..cases {
        let (r, ll, c) = (g.log(lo, hi), g.log(lo, hi), g.log(lo, hi));
        let (a, b) = (exponent(&mut g, i, ra), exponent(&mut g, i, rb));
        let case = || format!("(R, L, C) = ({r:e}, {ll:e}, {c:e}), a = {a}, b = {b}");
        let base = series(r, ll, c);
        ws.identity(series(sc(r, a), sc(ll, a), sc(c, -a)), &base, 0, a, &case);
        wt.identity(series(sc(r, -b), ll, sc(c, 2 * b)), &base, 1, b, &case);
        let base = parallel(r, ll, c);
        ws.identity(
            parallel(sc(r, -a), sc(ll, -a), sc(c, a)),
            &base,
            0,
            a,
            &case,
        );
        wt.identity(parallel(sc(r, b), sc(ll, 2 * b), c), &base, 1, b, &case);
    }
    ws.finish(max_ulps);
    wt.finish(max_ulps);
}

#[test]
fn rlc_scaling_f64() {
    rlc_identities::<f64>(2000, 1e-4, 1e4, 1000, 490, 4.0);
}

#[test]
fn rlc_scaling_f32() {
    rlc_identities::<f32>(2000, 1e-2, 1e2, 110, 50, 4.0);
}

/// Quarter car: every parameter ·2^a changes nothing; (ks, kt)·2^{−2b}, (cs, ct)·2^{−b},
/// ω·2^{−b} scale the natural frequencies by 2^{−b} and leave `road_response` unchanged.
/// MDOF chains: masses and stiffnesses ·2^a change nothing, stiffnesses ·2^{−2b} scale
/// the natural frequencies by 2^{−b}.
fn multi_dof_identities<T: Real>(cases: usize, lo: f64, hi: f64, ra: i32, rb: i32, max_ulps: f64) {
    let mut g = Rng::new(11 + precision::<T>().0 as u64);
    let mut qa = Worst::new::<T>("quarter car mass 2^a", 'a', ra);
    let mut qb = Worst::new::<T>("quarter car time 2^b", 'b', rb);
    let mut ma = Worst::new::<T>("MDOF chain mass 2^a", 'a', ra);
    let mut mb = Worst::new::<T>("MDOF chain time 2^b", 'b', rb);
    let l = T::lit;
    // Dimensions: (mass, time).
    let car = |p: [f64; 6], w: f64| -> Vec<Output<T, 2>> {
        let car = QuarterCar::new(QuarterCarParameters {
            sprung_mass: l(p[0]),
            unsprung_mass: l(p[1]),
            suspension_stiffness: l(p[2]),
            suspension_damping: l(p[3]),
            tyre_stiffness: l(p[4]),
            tyre_damping: l(p[5]),
        })
        .unwrap();
        let mut v: Vec<Output<T, 2>> = Vec::new();
        match car.natural_frequencies() {
            Ok(f) => {
                v.push(("ω₁", [0, -1], Ok(f[0].value())));
                v.push(("ω₂", [0, -1], Ok(f[1].value())));
            }
            Err(e) => {
                v.push(("ω₁", [0, -1], Err(e.clone())));
                v.push(("ω₂", [0, -1], Err(e)));
            }
        }
        let r = car.road_response(l(w));
        for (name, part) in [
            ("body re", 0usize),
            ("body im", 1),
            ("wheel re", 2),
            ("wheel im", 3),
            ("travel re", 4),
            ("travel im", 5),
            ("tyre re", 6),
            ("tyre im", 7),
        ] {
            let x = r.clone().map(|r| {
                let z = [r.body, r.wheel, r.suspension_travel, r.tyre_deflection][part / 2];
                if part % 2 == 0 { z.re } else { z.im }
            });
            v.push((name, [0, 0], x));
        }
        v
    };
    for i in 0..cases {
        let mut p = [0.0; 6];
        for x in &mut p {
            *x = g.log(lo, hi);
        }
        if g.chance(0.3) {
            p[5] = 0.0; // no tyre damping, as in most cars
        }
        if g.chance(0.1) {
            p[3] = 0.0;
        }
        let w = if g.chance(0.05) { 0.0 } else { g.log(lo, hi) };
        let (a, b) = (exponent(&mut g, i, ra), exponent(&mut g, i, rb));
        let case = || format!("{p:?}, ω = {w:e}, a = {a}, b = {b}");
        let base = car(p, w);
        qa.identity(car(p.map(|x| sc(x, a)), w), &base, 0, a, &case);
        let q = [
            p[0],
            p[1],
            sc(p[2], -2 * b),
            sc(p[3], -b),
            sc(p[4], -2 * b),
            sc(p[5], -b),
        ];
        qb.identity(car(q, sc(w, -b)), &base, 1, b, &case);
        // A chain of 2 to 6 masses.
        let n = 2 + (i % 5);
        let links: Vec<(f64, f64)> = (0..n).map(|_| (g.log(lo, hi), g.log(lo, hi))).collect();
        let freqs = |s: i32, kscale: i32| -> Vec<Output<T, 2>> {
            let chain: Vec<ChainLink<T>> = links
                .iter()
                .map(|&(m, k)| ChainLink {
                    mass: l(sc(m, s)),
                    stiffness: l(sc(k, s + kscale)),
                    damping: T::zero(),
                })
                .collect();
            match MdofSystem::chain(&chain).and_then(|c| c.natural_frequencies()) {
                Ok(f) => f
                    .into_iter()
                    .map(|w| ("ω", [0, -1], Ok(w.value())))
                    .collect(),
                Err(e) => vec![("ω", [0, -1], Err(e)); n],
            }
        };
        let base = freqs(0, 0);
        let case = || format!("chain {links:?}, a = {a}, b = {b}");
        ma.identity(freqs(a, 0), &base, 0, a, &case);
        mb.identity(freqs(0, -2 * b), &base, 1, b, &case);
    }
    // The generic eigen-solver path must also serve a matrix system built directly.
    let m = DMatrix::from_row_slice(2, 2, &[l(2.0), T::zero(), T::zero(), l(1.0)]);
    let k = DMatrix::from_row_slice(2, 2, &[l(6.0), l(-2.0), l(-2.0), l(4.0)]);
    let f = |s: i32| -> Vec<Output<T, 2>> {
        let p = T::lit(two(s));
        MdofSystem::new(&m * p, &m * T::zero(), &k * p)
            .unwrap()
            .natural_frequencies()
            .unwrap()
            .into_iter()
            .map(|w| ("ω (matrix)", [0, -1], Ok(w.value())))
            .collect()
    };
    ma.identity(f(ra), &f(0), 0, ra, &|| "diag(2, 1)".into());
    for w in [qa, qb, ma, mb] {
        w.finish(max_ulps);
    }
}

#[test]
fn multi_dof_scaling_f64() {
    multi_dof_identities::<f64>(1000, 1e-4, 1e4, 1000, 490, 4.0);
}

#[test]
fn multi_dof_scaling_f32() {
    multi_dof_identities::<f32>(1000, 1e-2, 1e2, 110, 50, 4.0);
}
