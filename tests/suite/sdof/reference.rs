//! Every row of the independent 50-digit reference data (`tests/data/reference/`, see
//! its README) against the closed forms, at each row's **strict** tolerance
//! (`1e-12·scale + 16u·(S + P)`) for f64.
//!
//! f32 is checked against the same rows with the same tolerance model at f32 precision:
//! `64·u₃₂·scale + 16·u₃₂·(S + P)`, plus an absolute floor of the smallest normal f32
//! (1.2e-38): many decaying rows hold values near 1e-85, which f32 cannot represent.
//! `scale` is read from the row's own fields (`scale_x`, `scale_v`, `scale_a`; the
//! magnitude `|y|` of a frequency-domain value; 1 rad for a phase, as the data README
//! defines it), and `S + P` from the row's `tol_strict` with that scale. The README's
//! tolerance model is then checked against the row's other tolerance `tol` (to 1e-12
//! relative), so data regenerated with other constants fails loudly here instead of
//! being checked against a wrongly recovered tolerance.
//!
//! Complex outputs (receptance, transmissibility, impedance, current, quarter-car
//! ratios) are also checked **componentwise**, real and imaginary part each against its
//! own conditioning: `|y_lib − y_ref| ≤ 16·u·(S_c + |y_c|)` (+ the f32 floor), with
//! `S_c = Σ_p |p ∂y_c/∂p|` over the row's inputs `p`, computed here from the analytic
//! log-derivatives. `u·S_c` bounds the effect of rounding each input by `u` (so a
//! result correct for inputs perturbed by a few ulps passes), and `u·|y_c|` a few
//! roundings of the component itself; 16 leaves room for the handful of operations of
//! each formula. A normwise tolerance would let a tiny imaginary part be wrong in every
//! digit.
//!
//! Each test prints the worst error per case (as a fraction of the tolerance, and
//! relative to the row's scale) so that the numbers can be quoted.

use num_complex::Complex;
use serde_json::Value;
use std::f64::consts::PI;
use vibration::forcing::{Harmonic, Step};
use vibration::{
    BaseExcited, ClosedForm, MassSpringDamper, QuarterCar, QuarterCarParameters, Real,
    ScalarSystem, SecondOrderSystem, SeriesRlc,
};
use vibration::{VibrationError, analytic::Motion};

const U64: f64 = f64::EPSILON / 2.0;
const U32: f64 = f32::EPSILON as f64 / 2.0;

fn rows(file: &str) -> Vec<Value> {
    let path = format!("{}/tests/data/reference/{file}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let rows: Vec<Value> = text
        .lines()
        .filter(|l| !l.trim().is_empty())
        .map(|l| serde_json::from_str(l).expect("valid JSON line"))
        .collect();
    assert_eq!(rows.len(), 300, "{file}: every row is checked");
    rows
}

fn num(row: &Value, key: &str) -> f64 {
    row[key]
        .as_f64()
        .unwrap_or_else(|| panic!("{}: {key} missing", row["id"]))
}

fn lit<T: Real>(row: &Value, key: &str) -> T {
    T::lit(num(row, key))
}

/// Which precision a run is for.
#[derive(Clone, Copy, PartialEq, Debug)]
enum Precision {
    F64,
    F32,
}

struct Checker {
    case: &'static str,
    precision: Precision,
    checked: usize,
    worst_ratio: (f64, String),
    worst_rel: (f64, String),
    /// Worst `err / (scale · max(1, cond))`: the error beyond the row's own conditioning.
    worst_conditioned: (f64, String),
    /// Worst componentwise `err/tol` of a complex output's real or imaginary part.
    worst_component: (f64, String),
    failures: Vec<String>,
    /// Which subset of the case's rows this is ("" for all).
    label: &'static str,
    /// An extra, separately justified allowance for the next check (0 by default).
    extra: f64,
}

impl Checker {
    fn new(case: &'static str, precision: Precision) -> Self {
        Self {
            case,
            precision,
            checked: 0,
            worst_ratio: (0.0, String::new()),
            worst_rel: (0.0, String::new()),
            worst_conditioned: (0.0, String::new()),
            worst_component: (0.0, String::new()),
            failures: Vec::new(),
            label: "",
            extra: 0.0,
        }
    }

    /// The gate for `key` in `row`.
    fn tolerance(&self, row: &Value, key: &str) -> f64 {
        let strict = row["tol_strict"][key].as_f64().expect("tol_strict");
        match self.precision {
            Precision::F64 => strict,
            Precision::F32 => {
                let scale = scale_of(row, key);
                let sp = strict_sp(row, key, scale);
                64.0 * U32 * scale + 16.0 * U32 * sp + f32::MIN_POSITIVE as f64
            }
        }
    }

    /// Compares one component of a complex output against its own conditioning `s`
    /// (see the module docs).
    fn component(&mut self, row: &Value, key: &str, lib: f64, s: f64) {
        let id = row["id"].as_str().unwrap_or("?").to_string();
        let reference = num(row, key);
        let (u, floor) = match self.precision {
            Precision::F64 => (U64, 0.0),
            Precision::F32 => (U32, f32::MIN_POSITIVE as f64),
        };
        let tol = 16.0 * u * (s + reference.abs()) + floor;
        let err = (lib - reference).abs();
        self.checked += 1;
        let ratio = if err == 0.0 { 0.0 } else { err / tol };
        if ratio.is_nan() || ratio > 1.0 {
            self.failures.push(format!(
                "{id} [{}] {key} (componentwise): lib {lib:e} ref {reference:e} err {err:e} tol {tol:e}",
                row["tag"].as_str().unwrap_or("")
            ));
        }
        if ratio > self.worst_component.0 || ratio.is_nan() {
            self.worst_component = (ratio, format!("{id} {key}"));
        }
    }

    /// Compares one output; `scale` is the row's scale for the relative error report.
    fn check(&mut self, row: &Value, key: &str, tol_key: &str, lib: f64, scale: f64, phase: bool) {
        let id = row["id"].as_str().unwrap_or("?").to_string();
        let reference = num(row, key);
        let mut err = (lib - reference).abs();
        if phase {
            let d = (lib - reference).rem_euclid(2.0 * PI);
            err = d.min(2.0 * PI - d);
        }
        let tol = self.tolerance(row, tol_key) + self.extra;
        self.checked += 1;
        let ratio = err / tol;
        if ratio.is_nan() || ratio > 1.0 {
            self.failures.push(format!(
                "{id} [{}] {key}: lib {lib:e} ref {reference:e} err {err:e} tol {tol:e}",
                row["tag"].as_str().unwrap_or("")
            ));
        }
        if ratio > self.worst_ratio.0 || ratio.is_nan() {
            self.worst_ratio = (ratio, format!("{id} {key}"));
        }
        let rel = if scale > 0.0 { err / scale } else { err };
        // Relative errors are reported only where the scalar type has full precision:
        // decayed rows near 1e-45 are subnormal (or zero) in f32.
        let representable = match self.precision {
            Precision::F64 => true,
            Precision::F32 => scale >= 1e-30,
        };
        if representable && rel > self.worst_rel.0 {
            self.worst_rel = (rel, format!("{id} {key}"));
        }
        let cond = row["cond"].as_f64().unwrap_or(1.0).max(1.0);
        if representable && rel / cond > self.worst_conditioned.0 {
            self.worst_conditioned = (rel / cond, format!("{id} {key}"));
        }
    }

    fn labelled(mut self, label: &'static str) -> Self {
        self.label = label;
        self
    }

    fn fail(&mut self, row: &Value, what: String) {
        self.failures.push(format!("{}: {what}", row["id"]));
    }

    fn finish(self) {
        if self.checked == 0 && !self.label.is_empty() {
            return; // this case has no rows in the subset
        }
        println!(
            "{:>14} {:?}{}: {} values, worst err/tol {:.3e} ({}), worst relative error {:.3e} ({}), \
             worst relative error / cond {:.3e} ({}){}",
            self.case,
            self.precision,
            if self.label.is_empty() {
                String::new()
            } else {
                format!(" [{}]", self.label)
            },
            self.checked,
            self.worst_ratio.0,
            self.worst_ratio.1,
            self.worst_rel.0,
            self.worst_rel.1,
            self.worst_conditioned.0,
            self.worst_conditioned.1,
            if self.worst_component.1.is_empty() {
                String::new()
            } else {
                format!(
                    ", worst componentwise err/tol {:.3e} ({})",
                    self.worst_component.0, self.worst_component.1
                )
            }
        );
        assert!(
            self.failures.is_empty(),
            "{} {:?}: {} failures:\n{}",
            self.case,
            self.precision,
            self.failures.len(),
            self.failures.join("\n")
        );
    }
}

/// The README's tolerance model: `tol = 1e-9·scale + 64u(S+P)`,
/// `tol_strict = 1e-12·scale + 16u(S+P)`.
const TOL_REL: f64 = 1e-9;
const STRICT_REL: f64 = 1e-12;

/// `scale_y` of a tolerance key, read from the row's fields as the data README defines
/// it: the row's scale for time responses, `|y|` for a frequency-domain value, 1 rad for
/// a phase.
fn scale_of(row: &Value, key: &str) -> f64 {
    let field = match key {
        "x" => "scale_x",
        "v" => "scale_v",
        "a" => "scale_a",
        "Zs_arg" | "Zu_arg" | "Z_arg" | "I_phase" | "H_arg" | "T_arg" | "xss_phase" => {
            return 1.0;
        }
        "Zs" => "Zs_abs",
        "Zu" => "Zu_abs",
        "defl" => "defl_abs",
        "tyre" => "tyre_abs",
        "Z" => "Z_abs",
        "I" => "I_amp",
        "H" => "H_abs",
        "T" => "T_abs",
        "rel" => "rel_abs",
        other => other, // xss_amp, omega_n1, Q, omega_res, …: the value itself
    };
    num(row, field).abs()
}

/// `S + P` of `key` from the row's strict tolerance and its scale, after checking that
/// the README's model reproduces the row's other tolerance as well.
fn strict_sp(row: &Value, key: &str, scale: f64) -> f64 {
    let strict = row["tol_strict"][key].as_f64().expect("tol_strict");
    let loose = row["tol"][key].as_f64().expect("tol");
    let sp = ((strict - STRICT_REL * scale) / (16.0 * U64)).max(0.0);
    let predicted = TOL_REL * scale + 64.0 * U64 * sp;
    assert!(
        (predicted - loose).abs() <= 1e-12 * loose,
        "{} {key}: the tolerance model of the data README does not reproduce tol \
         ({predicted:e} vs {loose:e}): regenerated data? update TOL_REL/STRICT_REL",
        row["id"]
    );
    sp
}

/// `(S_re, S_im)`: `Σ_p |Re(p ∂y/∂p)|` and `Σ_p |Im(p ∂y/∂p)|` from the log-derivatives
/// `p ∂y/∂p` of a complex output over each input `p`.
fn sensitivity(derivatives: &[Complex<f64>]) -> (f64, f64) {
    derivatives
        .iter()
        .fold((0.0, 0.0), |(a, b), d| (a + d.re.abs(), b + d.im.abs()))
}

fn c64(re: f64, im: f64) -> Complex<f64> {
    Complex::new(re, im)
}

fn f<T: Real>(x: T) -> f64 {
    x.to_f64()
}

fn check_motion<T: Real>(c: &mut Checker, row: &Value, m: Motion<T>) {
    c.check(row, "x", "x", f(m.x), num(row, "scale_x"), false);
    c.check(row, "v", "v", f(m.v), num(row, "scale_v"), false);
    c.check(row, "a", "a", f(m.a), num(row, "scale_a"), false);
}

/// The rows that exercise the two classic traps, tracked again on their own so that the
/// worst case near each can be quoted: |ζ − 1| ≤ 1e-6, and ω/ω₀ ∈ {0.99, 1, 1.01}.
struct Traps {
    critical: Checker,
    resonance: Checker,
}

impl Traps {
    fn new(case: &'static str, precision: Precision) -> Self {
        Self {
            critical: Checker::new(case, precision).labelled("near ζ = 1"),
            resonance: Checker::new(case, precision).labelled("near ω = ω₀"),
        }
    }

    fn motion<T: Real>(&mut self, row: &Value, m: Motion<T>) {
        let zeta = row["zeta_nom"].as_f64().unwrap_or(0.0);
        if (zeta - 1.0).abs() <= 1.000_000_1e-6 {
            check_motion(&mut self.critical, row, m);
        }
        let r = row["r_nom"].as_f64().unwrap_or(0.0);
        if (r - 1.0).abs() <= 0.010_000_1 {
            check_motion(&mut self.resonance, row, m);
        }
    }

    fn finish(self) {
        self.critical.finish();
        self.resonance.finish();
    }
}

fn system<T: Real>(row: &Value) -> MassSpringDamper<T> {
    MassSpringDamper::new(lit(row, "m"), lit(row, "c"), lit(row, "k")).expect("valid row")
}

fn free<T: Real>(precision: Precision) {
    let mut c = Checker::new("sdof_free", precision);
    let mut traps = Traps::new("sdof_free", precision);
    for row in rows("sdof_free.jsonl") {
        let s = system::<T>(&row);
        match s
            .free_response(lit(&row, "x0"), lit(&row, "v0"))
            .and_then(|r| r.at(lit(&row, "t")))
        {
            Ok(m) => {
                check_motion(&mut c, &row, m);
                traps.motion(&row, m);
            }
            Err(e) => c.fail(&row, format!("error {e}")),
        }
    }
    c.finish();
    traps.finish();
}

fn harmonic<T: Real>(precision: Precision) {
    let mut c = Checker::new("sdof_harmonic", precision);
    let mut traps = Traps::new("sdof_harmonic", precision);
    for row in rows("sdof_harmonic.jsonl") {
        let s = system::<T>(&row);
        let force = Harmonic::new(lit(&row, "F0"), lit::<T>(&row, "omega"), lit(&row, "phi"))
            .expect("valid forcing");
        let r = match s.harmonic_response(force, lit(&row, "x0"), lit(&row, "v0")) {
            Ok(r) => r,
            Err(e) => {
                c.fail(&row, format!("error {e}"));
                continue;
            }
        };
        match r.at(lit(&row, "t")) {
            Ok(m) => {
                check_motion(&mut c, &row, m);
                traps.motion(&row, m);
            }
            Err(e) => c.fail(&row, format!("error {e}")),
        }
        if row["xss_amp"].is_null() {
            // Exact undamped resonance: no steady state, and the crate must say so.
            if precision == Precision::F64 {
                let exact = matches!(
                    r.steady_amplitude(),
                    Err(VibrationError::UndampedResonance { .. })
                ) && matches!(
                    r.steady_phase(),
                    Err(VibrationError::UndampedResonance { .. })
                );
                if !exact {
                    c.fail(&row, "expected UndampedResonance".into());
                }
                c.checked += 1;
            }
            continue;
        }
        match (r.steady_amplitude(), r.steady_phase()) {
            (Ok(amp), Ok(ph)) => {
                let scale = num(&row, "xss_amp");
                // The row tolerances are first order in the input rounding. At resonance
                // with ζ = 1e-6 the amplitude F0/|k − mω² + icω| is stationary in k and m,
                // so rounding the inputs to f32 moves it at second order:
                // δ|H|/|H| ≈ ½ (δ(k − mω²)/|1/H|)², with δ(k − mω²) ≤ 4u₃₂(k + mω²).
                // That term is below 1e-20 for f64 and is added for f32 only.
                c.extra = if precision == Precision::F32 {
                    let (m, k, cc, w) = (
                        num(&row, "m"),
                        num(&row, "k"),
                        num(&row, "c"),
                        num(&row, "omega"),
                    );
                    let d = 4.0 * U32 * (k + m * w * w) / (k - m * w * w).hypot(cc * w);
                    0.5 * d * d * scale
                } else {
                    0.0
                };
                c.check(&row, "xss_amp", "xss_amp", f(amp), scale, false);
                c.extra = 0.0;
                c.check(&row, "xss_phase", "xss_phase", f(ph), 1.0, true);
            }
            // In f32 a near-resonant undamped row can round to exact resonance.
            (Err(VibrationError::UndampedResonance { .. }), _) if precision == Precision::F32 => {}
            (a, p) => c.fail(&row, format!("steady state: {a:?} {p:?}")),
        }
    }
    c.finish();
    traps.finish();
}

fn step<T: Real>(precision: Precision) {
    let mut c = Checker::new("step", precision);
    let mut traps = Traps::new("step", precision);
    for row in rows("step.jsonl") {
        let s = system::<T>(&row);
        let r = s
            .step_response(Step::constant(lit(&row, "F0")).expect("finite"))
            .expect("valid");
        match r.at(lit(&row, "t")) {
            Ok(m) => {
                check_motion(&mut c, &row, m);
                traps.motion(&row, m);
            }
            Err(e) => c.fail(&row, format!("error {e}")),
        }
        let xs = num(&row, "x_static");
        // x_static = F0/k is one correctly rounded division: exact to 1/2 ulp.
        let lib = f(r.static_deflection().expect("k > 0 in every row"));
        let ulp = match precision {
            Precision::F64 => U64,
            Precision::F32 => 3.0 * U32,
        };
        c.checked += 1;
        if (lib - xs).abs() > ulp * xs.abs() {
            c.fail(&row, format!("x_static {lib:e} vs {xs:e}"));
        }
    }
    c.finish();
    traps.finish();
}

fn quarter_car<T: Real>(precision: Precision) {
    let mut c = Checker::new("quarter_car", precision);
    for row in rows("quarter_car.jsonl") {
        let car = QuarterCar::<T>::new(QuarterCarParameters {
            sprung_mass: lit(&row, "ms"),
            unsprung_mass: lit(&row, "mu"),
            suspension_stiffness: lit(&row, "ks"),
            suspension_damping: lit(&row, "cs"),
            tyre_stiffness: lit(&row, "kt"),
            tyre_damping: T::zero(),
        })
        .expect("valid row");
        let w = car.natural_frequencies().expect("frequencies");
        let (w1, w2) = (num(&row, "omega_n1"), num(&row, "omega_n2"));
        c.check(&row, "omega_n1", "omega_n1", f(w[0].value()), w1, false);
        c.check(&row, "omega_n2", "omega_n2", f(w[1].value()), w2, false);
        let r = match car.road_response(lit::<T>(&row, "omega")) {
            Ok(r) => r,
            Err(e) => {
                c.fail(&row, format!("road response: {e}"));
                continue;
            }
        };
        for (name, z) in [("Zs", r.body), ("Zu", r.wheel)] {
            let (re, im) = (f(z.re), f(z.im));
            let abs = num(&row, &format!("{name}_abs"));
            c.check(&row, &format!("{name}_re"), name, re, abs, false);
            c.check(&row, &format!("{name}_im"), name, im, abs, false);
            c.check(&row, &format!("{name}_abs"), name, re.hypot(im), abs, false);
            c.check(
                &row,
                &format!("{name}_arg"),
                &format!("{name}_arg"),
                im.atan2(re),
                1.0,
                true,
            );
        }
        // Componentwise: with s = ks + i cs ω, a = ms ω², b = mu ω²,
        // D = s (kt − a − b) − a (kt − b), Zs = s kt/D, Zu = (s − a) kt/D, and
        // p ∂(N/D)/∂p = (p ∂N/∂p − (N/D) p ∂D/∂p)/D for p = ms, mu, ks, cs, kt, ω.
        let (ms, mu, ks, cs, kt, w) = (
            num(&row, "ms"),
            num(&row, "mu"),
            num(&row, "ks"),
            num(&row, "cs"),
            num(&row, "kt"),
            num(&row, "omega"),
        );
        let (a, b) = (ms * w * w, mu * w * w);
        let sv = c64(ks, cs * w);
        let icw = c64(0.0, cs * w);
        let dd = sv * (kt - a - b) - a * (kt - b);
        let d_d = [
            -(sv + kt - b) * a,
            -(sv - a) * b,
            c64(ks * (kt - a - b), 0.0),
            icw * (kt - a - b),
            (sv - a) * kt,
            icw * (kt - a - b) - sv * (2.0 * (a + b)) - 2.0 * a * kt + 4.0 * a * b,
        ];
        let zero = c64(0.0, 0.0);
        let n_s = [zero, zero, c64(ks * kt, 0.0), icw * kt, sv * kt, icw * kt];
        let n_u = [
            c64(-a * kt, 0.0),
            zero,
            c64(ks * kt, 0.0),
            icw * kt,
            (sv - a) * kt,
            (icw - 2.0 * a) * kt,
        ];
        for (name, z, n, dn) in [
            ("Zs", r.body, sv * kt, n_s),
            ("Zu", r.wheel, (sv - a) * kt, n_u),
        ] {
            let q = n / dd;
            let d: Vec<Complex<f64>> = (0..6).map(|i| (dn[i] - q * d_d[i]) / dd).collect();
            let (sre, sim) = sensitivity(&d);
            c.component(&row, &format!("{name}_re"), f(z.re), sre);
            c.component(&row, &format!("{name}_im"), f(z.im), sim);
        }
        let defl = f(r.suspension_travel.re).hypot(f(r.suspension_travel.im));
        c.check(&row, "defl_abs", "defl", defl, num(&row, "defl_abs"), false);
        let tyre = f(r.tyre_deflection.re).hypot(f(r.tyre_deflection.im));
        c.check(&row, "tyre_abs", "tyre", tyre, num(&row, "tyre_abs"), false);
    }
    c.finish();
}

fn rlc<T: Real>(precision: Precision) {
    let mut c = Checker::new("rlc", precision);
    for row in rows("rlc.jsonl") {
        let circuit =
            SeriesRlc::<T>::new(lit(&row, "R"), lit(&row, "L"), lit(&row, "C")).expect("valid row");
        let z = circuit.impedance(lit::<T>(&row, "omega")).expect("ω > 0");
        let zabs = num(&row, "Z_abs");
        c.check(&row, "Z_re", "Z", f(z.re), zabs, false);
        c.check(&row, "Z_im", "Z", f(z.im), zabs, false);
        c.check(&row, "Z_abs", "Z", f(z.re.hypot(z.im)), zabs, false);
        c.check(&row, "Z_arg", "Z_arg", f(z.im.atan2(z.re)), 1.0, true);
        let w = circuit.resonant_frequency().value();
        c.check(
            &row,
            "omega_res",
            "omega_res",
            f(w),
            num(&row, "omega_res"),
            false,
        );
        c.check(
            &row,
            "Q",
            "Q",
            f(circuit.quality_factor()),
            num(&row, "Q"),
            false,
        );
        let bw = circuit.bandwidth().value();
        c.check(
            &row,
            "bandwidth",
            "bandwidth",
            f(bw),
            num(&row, "bandwidth"),
            false,
        );
        let band = circuit.half_power_frequencies();
        let (lo, hi) = (
            band.lower.expect("both edges"),
            band.upper.expect("both edges"),
        );
        c.check(
            &row,
            "omega_lo",
            "omega_lo",
            f(lo.value()),
            num(&row, "omega_lo"),
            false,
        );
        c.check(
            &row,
            "omega_hi",
            "omega_hi",
            f(hi.value()),
            num(&row, "omega_hi"),
            false,
        );
        // The loop current is the charge's velocity: its phasor is iω·(charge phasor),
        // from the same steady state as any mass-spring-damper.
        let drive = Harmonic::cosine(lit(&row, "V0"), lit::<T>(&row, "omega")).expect("valid");
        let r = circuit
            .harmonic_response(drive, T::zero(), T::zero())
            .expect("valid");
        // Componentwise: Z = R + i(ωL − 1/(ωC)) with p ∂Z/∂p = R; iωL; i/(ωC);
        // i(ωL + 1/(ωC)) for p = R, L, C, ω; the current I = V0/Z has
        // p ∂I/∂p = −I·(p ∂Z/∂p)/Z and V0 ∂I/∂V0 = I. The current phasor is iω times the
        // charge phasor of the steady state: I_re = v_ss(0), I_im = ω x_ss(0).
        let (rr, ll, cc, v0, w) = (
            num(&row, "R"),
            num(&row, "L"),
            num(&row, "C"),
            num(&row, "V0"),
            num(&row, "omega"),
        );
        let zz = c64(rr, w * ll - 1.0 / (w * cc));
        let dz = [
            c64(rr, 0.0),
            c64(0.0, w * ll),
            c64(0.0, 1.0 / (w * cc)),
            c64(0.0, w * ll + 1.0 / (w * cc)),
        ];
        let (_, sim) = sensitivity(&dz);
        c.component(&row, "Z_re", f(z.re), rr);
        c.component(&row, "Z_im", f(z.im), sim);
        let ii = v0 / zz;
        let mut di: Vec<Complex<f64>> = dz.iter().map(|d| -ii * d / zz).collect();
        di.push(ii);
        let (sre, sim) = sensitivity(&di);
        match r.steady_state(T::zero()) {
            Ok(ss) => {
                c.component(&row, "I_re", f(ss.v), sre);
                c.component(&row, "I_im", f(ss.x) * w, sim);
            }
            Err(e) => c.fail(&row, format!("current phasor: {e}")),
        }
        match (r.steady_amplitude(), r.steady_phase()) {
            (Ok(q), Ok(phase)) => {
                let i_amp = f(q) * num(&row, "omega");
                let i_phase = f(phase) + std::f64::consts::FRAC_PI_2;
                let ref_amp = num(&row, "I_amp");
                c.check(&row, "I_amp", "I", i_amp, ref_amp, false);
                c.check(&row, "I_phase", "I_phase", i_phase, 1.0, true);
                c.check(&row, "I_re", "I", i_amp * i_phase.cos(), ref_amp, false);
                c.check(&row, "I_im", "I", i_amp * i_phase.sin(), ref_amp, false);
            }
            (a, p) => c.fail(&row, format!("current: {a:?} {p:?}")),
        }
        // The same circuit through the mechanical analogy: Q and ω₀ agree.
        let q_trait = ScalarSystem::quality_factor(&circuit);
        c.check(&row, "Q", "Q", f(q_trait), num(&row, "Q"), false);
    }
    c.finish();
}

/// Receptance `H = 1/(k − mω² + icω)` through the steady state of a unit force:
/// amplitude `|H|`, phase `arg H`.
fn receptance<T: Real>(precision: Precision) {
    let mut c = Checker::new("receptance", precision);
    for row in rows("receptance.jsonl") {
        let s = system::<T>(&row);
        let force = Harmonic::cosine(T::one(), lit::<T>(&row, "omega")).expect("valid");
        let r = s
            .harmonic_response(force, T::zero(), T::zero())
            .expect("valid");
        let (amp, phase) = match (r.steady_amplitude(), r.steady_phase()) {
            (Ok(a), Ok(p)) => (f(a), f(p)),
            (Err(VibrationError::UndampedResonance { .. }), _) if precision == Precision::F32 => {
                continue;
            }
            (a, p) => {
                c.fail(&row, format!("{a:?} {p:?}"));
                continue;
            }
        };
        let habs = num(&row, "H_abs");
        c.check(&row, "H_abs", "H", amp, habs, false);
        c.check(&row, "H_arg", "H_arg", phase, 1.0, true);
        c.check(&row, "H_re", "H", amp * phase.cos(), habs, false);
        c.check(&row, "H_im", "H", amp * phase.sin(), habs, false);
        // Componentwise, from the complex amplitude of the steady state: x_ss(0) = Re H,
        // v_ss(0) = −ω Im H. With B = 1/H = k − mω² + icω, p ∂H/∂p = −H (p ∂B/∂p)/B and
        // p ∂B/∂p = k; −mω²; icω; −2mω² + icω for p = k, m, c, ω.
        let (m, cc, k, w) = (
            num(&row, "m"),
            num(&row, "c"),
            num(&row, "k"),
            num(&row, "omega"),
        );
        let bb = c64(k - m * w * w, cc * w);
        let hh = 1.0 / bb;
        let db = [
            c64(k, 0.0),
            c64(-m * w * w, 0.0),
            c64(0.0, cc * w),
            c64(-2.0 * m * w * w, cc * w),
        ];
        let dh: Vec<Complex<f64>> = db.iter().map(|d| -hh * d / bb).collect();
        let (sre, sim) = sensitivity(&dh);
        let ss = r.steady_state(T::zero()).expect("steady state exists");
        c.component(&row, "H_re", f(ss.x), sre);
        c.component(&row, "H_im", -f(ss.v) / w, sim);
    }
    c.finish();
}

/// Base-excitation transmissibility `T = (k + icω)/(k − mω² + icω)` through the steady
/// state of [`BaseExcited::harmonic_base_force`] with unit base amplitude.
fn base_excitation<T: Real>(precision: Precision) {
    let mut c = Checker::new("base_excitation", precision);
    for row in rows("base_excitation.jsonl") {
        let s =
            BaseExcited::<T>::new(lit(&row, "m"), lit(&row, "c"), lit(&row, "k")).expect("valid");
        let force = s
            .harmonic_base_force(T::one(), lit::<T>(&row, "omega"))
            .expect("valid");
        let r = s
            .harmonic_response(force, T::zero(), T::zero())
            .expect("valid");
        let (amp, phase) = match (r.steady_amplitude(), r.steady_phase()) {
            (Ok(a), Ok(p)) => (f(a), f(p)),
            (a, p) => {
                c.fail(&row, format!("{a:?} {p:?}"));
                continue;
            }
        };
        let tabs = num(&row, "T_abs");
        c.check(&row, "T_abs", "T", amp, tabs, false);
        c.check(&row, "T_arg", "T_arg", phase, 1.0, true);
        c.check(&row, "T_re", "T", amp * phase.cos(), tabs, false);
        c.check(&row, "T_im", "T", amp * phase.sin(), tabs, false);
        // The relative motion z = x − y obeys m z'' + c z' + k z = −m y'' = mω² Y cos ωt,
        // so its steady state (unit Y) gives rel_abs = |X − Y|/|Y| directly, and
        // Im T = Im(Z/Y) without the cancellation of Im((k + icω)/(k − mω² + icω)) for a
        // lightly lagging T. Re T is x_ss(0) of the base-force response itself (1 + Re Z
        // would cancel where T is small, above resonance).
        let (m, cc, k, w) = (
            num(&row, "m"),
            num(&row, "c"),
            num(&row, "k"),
            num(&row, "omega"),
        );
        let (mt, wt) = (lit::<T>(&row, "m"), lit::<T>(&row, "omega"));
        let rel = Harmonic::cosine(mt * wt * wt, wt)
            .and_then(|f| s.harmonic_response(f, T::zero(), T::zero()))
            .and_then(|r| Ok((r.steady_amplitude()?, r.steady_state(T::zero())?)));
        match rel {
            Ok((rel_amp, ss)) => {
                let rel_ref = num(&row, "rel_abs");
                c.check(&row, "rel_abs", "rel", f(rel_amp), rel_ref, false);
                // T = A/B, A = k + icω, B = k − mω² + icω:
                // p ∂T/∂p = T (p ∂A/∂p / A − p ∂B/∂p / B) for p = k, m, c, ω.
                let aa = c64(k, cc * w);
                let bb = c64(k - m * w * w, cc * w);
                let tt = aa / bb;
                let da = [
                    c64(k, 0.0),
                    c64(0.0, 0.0),
                    c64(0.0, cc * w),
                    c64(0.0, cc * w),
                ];
                let db = [
                    c64(k, 0.0),
                    c64(-m * w * w, 0.0),
                    c64(0.0, cc * w),
                    c64(-2.0 * m * w * w, cc * w),
                ];
                let dt: Vec<Complex<f64>> =
                    (0..4).map(|i| tt * (da[i] / aa - db[i] / bb)).collect();
                let (sre, sim) = sensitivity(&dt);
                match r.steady_state(T::zero()) {
                    Ok(direct) => c.component(&row, "T_re", f(direct.x), sre),
                    Err(e) => c.fail(&row, format!("steady state: {e}")),
                }
                c.component(&row, "T_im", -f(ss.v) / w, sim);
            }
            Err(e) => c.fail(&row, format!("relative motion: {e}")),
        }
    }
    c.finish();
}

#[test]
fn receptance_f64() {
    receptance::<f64>(Precision::F64);
}
#[test]
fn receptance_f32() {
    receptance::<f32>(Precision::F32);
}
#[test]
fn base_excitation_f64() {
    base_excitation::<f64>(Precision::F64);
}
#[test]
fn base_excitation_f32() {
    base_excitation::<f32>(Precision::F32);
}

#[test]
fn sdof_free_f64() {
    free::<f64>(Precision::F64);
}
#[test]
fn sdof_free_f32() {
    free::<f32>(Precision::F32);
}
#[test]
fn sdof_harmonic_f64() {
    harmonic::<f64>(Precision::F64);
}
#[test]
fn sdof_harmonic_f32() {
    harmonic::<f32>(Precision::F32);
}
#[test]
fn step_f64() {
    step::<f64>(Precision::F64);
}
#[test]
fn step_f32() {
    step::<f32>(Precision::F32);
}
#[test]
fn quarter_car_f64() {
    quarter_car::<f64>(Precision::F64);
}
#[test]
fn quarter_car_f32() {
    quarter_car::<f32>(Precision::F32);
}
#[test]
fn rlc_f64() {
    rlc::<f64>(Precision::F64);
}
#[test]
fn rlc_f32() {
    rlc::<f32>(Precision::F32);
}
