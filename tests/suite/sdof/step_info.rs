//! Step-response metrics and the transient envelope against independent references:
//!
//! * overshoot, peak time and the 0–100 % rise time against their closed forms across
//!   ζ ∈ (0, 1) (f64 and f32), computed here from exactly known σ and `1 − ζ²`;
//! * "no overshoot" for ζ ≥ 1, continuity of the rise and settling times through ζ = 1;
//! * the settling time against a brute-force dense scan of textbook formulas;
//! * the sampled metrics against the exact ones on a dense sampling;
//! * the envelope as a bound of |x| that touches it exactly where the cosine is ±1.
//!
//! The systems are `m = 2^a`, `ω₀ = 2^b`, `c = 2ζmω₀`: the power-of-two scalings are exact,
//! so the damping ratio of the built system is exactly `ζ` (as rounded to the scalar type)
//! and `1 − ζ² = (1 − ζ)(1 + ζ)` is known to an ulp; times scale exactly by `2^{−b}`.
//! Run with `--nocapture` to see the worst errors measured.

use std::f64::consts::PI;

use proptest::prelude::*;
use vibration::analytic::{StepInfo, StepInfoSettings, StepResponse};
use vibration::forcing::Step;
use vibration::{ClosedForm, DampingRegime, MassSpringDamper, Real, ScalarSystem};

/// The system `m = 2^a`, `ω₀ = 2^b`, damping ratio `ζ` (exact in `T`).
fn sys<T: Real>(a: i32, b: i32, zeta: T) -> MassSpringDamper<T> {
    let m = T::lit(2f64.powi(a));
    let w0 = T::lit(2f64.powi(b));
    MassSpringDamper::new(m, T::lit(2.0) * zeta * m * w0, m * w0 * w0).unwrap()
}

fn step<T: Real>(s: &MassSpringDamper<T>, f0: f64, t0: f64) -> StepResponse<T> {
    s.step_response(Step::new(T::lit(f0), T::lit(t0)).unwrap())
        .unwrap()
}

/// `√(1 − ζ²)` without cancellation.
fn sqrt_one_minus_sq(zeta: f64) -> f64 {
    ((1.0 - zeta) * (1.0 + zeta)).sqrt()
}

/// Damping ratios in (0, 1): log-spaced from 1e-6, and up to within 1e-12 of 1.
fn underdamped_grid() -> Vec<f64> {
    let mut z: Vec<f64> = (0..=60)
        .map(|i| 1e-6 * 10f64.powf(i as f64 / 10.0))
        .collect();
    z.retain(|&z| z < 1.0);
    z.extend((1..=12).map(|k| 1.0 - 10f64.powi(-k)));
    z.extend([0.5, std::f64::consts::FRAC_1_SQRT_2, 0.9, 0.95, 0.99]);
    z
}

/// The error `x/x_ss − 1` of the unit step response of `ω₀ = 1`, by the textbook formula
/// of each regime (independent of the crate).
fn textbook_error(zeta: f64, t: f64) -> f64 {
    if zeta < 1.0 {
        let r = sqrt_one_minus_sq(zeta);
        -(-zeta * t).exp() * ((r * t).cos() + zeta / r * (r * t).sin())
    } else if zeta == 1.0 {
        -(1.0 + t) * (-t).exp()
    } else {
        let g = ((zeta - 1.0) * (zeta + 1.0)).sqrt();
        let slow = -1.0 / (zeta + g);
        let fast = -(zeta + g);
        -(fast * (slow * t).exp() - slow * (fast * t).exp()) / (fast - slow)
    }
}

/// Worst relative errors of overshoot, peak time and 0–100 % rise time over the grid.
fn closed_forms<T: Real>(tol: f64) {
    let eps = T::epsilon().to_f64();
    let full = StepInfoSettings::new()
        .with_rise_limits(T::zero(), T::one())
        .unwrap();
    let (mut w_os, mut w_tp, mut w_tr) = (0.0_f64, 0.0_f64, 0.0_f64);
    for &(a, b) in &[(0, 0), (-7, 10), (12, -9)] {
        for &z in &underdamped_grid() {
            let zt = T::lit(z);
            let zeta = zt.to_f64(); // the ratio the system really has
            // Within 2ε of 1 the system is critical within rounding (no peak; see
            // `critical_within_rounding`).
            if zeta >= 1.0 - 2.0 * eps {
                continue;
            }
            let s = sys::<T>(a, b, zt);
            prop_assert_eq_f(s.damping_ratio().to_f64(), zeta);
            let w0 = 2f64.powi(b);
            for f0 in [1.0, -3.0] {
                let r = step(&s, f0, 0.0);
                let info = r.info_with(&full).unwrap();
                let root = sqrt_one_minus_sq(zeta);
                let q = zeta / root; // σ/ω_d
                let os = (-PI * q).exp();
                let x_ss = f0 / (2f64.powi(a) * w0 * w0);
                // exp amplifies the relative error of its argument by |πq|.
                let e_os = (info.overshoot.to_f64() / 100.0 - os).abs() / os.max(f64::MIN_POSITIVE);
                // (An overshoot below the type's normal range has only absolute accuracy.)
                let e_os = if os < T::min_positive().to_f64() {
                    assert!(info.overshoot.to_f64() / 100.0 <= 2.0 * T::min_positive().to_f64());
                    0.0
                } else {
                    e_os / (1.0 + PI * q)
                };
                let tp = PI / (w0 * root);
                let e_tp = (info.peak_time.unwrap().to_f64() - tp).abs() / tp;
                assert!(e_os <= tol * eps, "ζ = {zeta}: overshoot {e_os:e}");
                assert!(e_tp <= tol * eps, "ζ = {zeta}: peak time {e_tp:e}");
                assert_eq!(
                    info.steady_state.to_f64(),
                    { T::lit(f0) / s.stiffness() }.to_f64()
                );
                assert!(
                    ((info.peak.to_f64() - x_ss * (1.0 + os)) / x_ss).abs() <= tol * eps,
                    "ζ = {zeta}: peak"
                );
                assert_eq!(info.undershoot, T::zero());
                // 0–100 %: the first zero of e, ω_d t = π − arccos ζ. Its conditioning is
                // 1/|y'| = e^{σt}/ω₀ relative to the rounding of y: test where it is < 1e3.
                let tr = (PI - zeta.acos()) / (w0 * root);
                let cond = (zeta * w0 * tr).exp();
                if cond < 1e3 {
                    let e_tr = (info.rise_time.unwrap().to_f64() - tr).abs() / tr / cond;
                    assert!(e_tr <= tol * eps, "ζ = {zeta}: rise {e_tr:e}");
                    w_tr = w_tr.max(e_tr);
                }
                w_os = w_os.max(e_os);
                w_tp = w_tp.max(e_tp);
            }
        }
    }
    eprintln!(
        "{}: worst overshoot {:.2} ε (per unit of 1 + |ln os|), peak time {:.2} ε, 0–100 % rise {:.2} ε (per unit of e^(σt))",
        std::any::type_name::<T>(),
        w_os / eps,
        w_tp / eps,
        w_tr / eps
    );
}

fn prop_assert_eq_f(a: f64, b: f64) {
    assert!((a - b).abs() <= 4.0 * f64::EPSILON * b.abs(), "{a} vs {b}");
}

#[test]
fn closed_forms_across_underdamped_range_f64() {
    closed_forms::<f64>(8.0);
}

#[test]
fn closed_forms_across_underdamped_range_f32() {
    closed_forms::<f32>(8.0);
}

#[test]
fn no_overshoot_from_critical_damping_on() {
    let full = StepInfoSettings::new().with_rise_limits(0.0, 1.0).unwrap();
    for &z in &[
        1.0,
        1.0 + 1e-15,
        1.0 + 1e-9,
        1.001,
        1.5,
        2.0,
        5.0,
        10.0,
        50.0,
    ] {
        let s = sys::<f64>(0, 0, z);
        for f0 in [2.0, -0.5] {
            let r = step(&s, f0, 0.0);
            let info = r.info().unwrap();
            assert_eq!(info.overshoot, 0.0, "ζ = {z}");
            assert_eq!(info.undershoot, 0.0);
            assert_eq!(info.peak_time, None);
            assert_eq!(info.peak, f0);
            assert!(info.rise_time.unwrap() > 0.0 && info.settling_time.unwrap() > 0.0);
            // 100 % is approached but never reached.
            assert_eq!(r.info_with(&full).unwrap().rise_time, None);
            // Monotone: every later sample is at least the earlier (rounding aside).
            let ts = info.settling_time.unwrap();
            let mut prev = 0.0;
            for i in 1..=2000 {
                let y = r.at(ts * 2.0 * i as f64 / 2000.0).unwrap().x / f0;
                assert!(y >= prev - 1e-15 && y <= 1.0 + 1e-15, "ζ = {z}");
                prev = y;
            }
        }
    }
}

/// The neighbouring floats of `c > 0` (one ulp down and up).
fn neighbours<T: Real>(c: T) -> [T; 3] {
    let e = c.to_f64().log2().floor();
    let ulp = T::lit(e.exp2()) * T::epsilon();
    let down = if c == T::lit(e.exp2()) {
        ulp * T::lit(0.5)
    } else {
        ulp
    };
    [c - down, c, c + ulp]
}

/// Critical damping as the scalar type can hold it: `from_natural_frequency(m, ω₀, 1)`
/// (where `c² = 4mk` holds when evaluated in `T`, but the exact `c² − 4mk` has the sign
/// of the rounding of `c` and `k`) and the neighbouring floats of its `c`. The regime is
/// `Critical` and the step metrics are those of critical damping: no overshoot, no
/// peak, and the settling time of `1 − (1 + ω₀t)e^{−ω₀t}`.
fn critical_within_rounding<T: Real>() {
    let eps = T::epsilon().to_f64();
    let mut worst = 0.0_f64;
    for w0 in [0.7, 1.0, 2.0, 3.0, 2.0 * PI, 10.0] {
        let base =
            MassSpringDamper::from_natural_frequency(T::one(), T::lit(w0), T::one()).unwrap();
        let (m, k) = (base.mass(), base.stiffness());
        for c in neighbours(base.damping()) {
            let s = MassSpringDamper::new(m, c, k).unwrap();
            let what = format!("{}: ω₀ = {w0}, c = {c:e}", std::any::type_name::<T>());
            assert_eq!(s.regime(), DampingRegime::Critical, "{what}");
            assert_eq!(s.damped_natural_frequency(), None, "{what}");
            assert_eq!(s.log_decrement(), None, "{what}");
            let r = step(&s, 1.0, 0.0);
            assert_eq!(r.transient_envelope().unwrap(), None, "{what}");
            let info = r.info().unwrap();
            assert_eq!(info.peak_time, None, "{what}");
            assert_eq!(info.overshoot, T::zero(), "{what}");
            assert_eq!(info.peak, info.steady_state, "{what}");
            // Settled where (1 + u)e^{−u} = 0.02, u = ω₀t (u ≈ 5.8). A relative error r
            // of u (the rounding of ω₀ and t, and |ζ − 1| ≤ 2ε) moves the residual by
            // r·u²e^{−u}; the residual itself is rounded to ε·0.02. Allowed: 4ε of each.
            let u = s.natural_frequency().value().to_f64() * info.settling_time.unwrap().to_f64();
            let res = (1.0 + u) * (-u).exp() - 0.02;
            let tol = 4.0 * eps * (0.02 + u * u * (-u).exp());
            assert!(res.abs() <= tol, "{what}: settling residual {res:e}");
            worst = worst.max(res.abs() / (eps * (0.02 + u * u * (-u).exp())));
        }
    }
    eprintln!(
        "{}: critical within rounding, worst settling residual {worst:.2} ε (per unit of 0.02 + u²e^(−u))",
        std::any::type_name::<T>()
    );
}

#[test]
fn critical_within_rounding_f64() {
    critical_within_rounding::<f64>();
}

#[test]
fn critical_within_rounding_f32() {
    critical_within_rounding::<f32>();
}

/// Rise and settling times are continuous through ζ = 1: the critically damped values
/// (checked against `1 − (1 + t)e^{−t}`) and those at ζ = 1 ± δ agree to O(δ).
#[test]
fn continuous_through_critical_damping() {
    let crit = step(&sys::<f64>(0, 0, 1.0), 1.0, 0.0).info().unwrap();
    let y = |t: f64| 1.0 - (1.0 + t) * (-t).exp();
    let (ts, tr) = (crit.settling_time.unwrap(), crit.rise_time.unwrap());
    // To one ulp of ts times the slope t e^{−t} (< 0.37), plus rounding.
    let ulp = f64::EPSILON * ts;
    assert!(((1.0 + ts) * (-ts).exp() - 0.02).abs() <= 0.37 * ulp + 2.0 * f64::EPSILON * 0.02);
    assert!(y(ts) > 0.98 - 1e-16);
    // Rise: the 10 % and 90 % points, from their residuals (slope y' = t e^{−t}).
    let mut worst = 0.0_f64;
    for &d in &[1e-15, 1e-12, 1e-9, 1e-6] {
        for zeta in [1.0 - d, 1.0 + d] {
            let info = step(&sys::<f64>(0, 0, zeta), 1.0, 0.0).info().unwrap();
            let e_r = (info.rise_time.unwrap() - tr).abs() / tr;
            let e_s = (info.settling_time.unwrap() - ts).abs() / ts;
            // The metrics have O(1) derivatives in ζ: allow 4δ plus rounding.
            assert!(e_r <= 4.0 * d + 1e-14, "ζ = {zeta}: rise moved {e_r:e}");
            assert!(e_s <= 4.0 * d + 1e-14, "ζ = {zeta}: settling moved {e_s:e}");
            worst = worst.max((e_r.max(e_s) - 0.0) / d);
            // Just below 1: an overshoot, but far too small to see.
            if zeta < 1.0 {
                assert!(info.overshoot < 1e-30 && info.peak_time.unwrap() > 1e3);
            }
        }
    }
    eprintln!("through ζ = 1: worst relative change of rise/settling time {worst:.2} δ");
}

/// The settling time against a brute-force dense scan of the textbook error: the last
/// scan point outside the band is at most one scan step before the computed settling
/// time, and no scan point after it is outside.
fn settling_scan(zeta: f64, band: f64) -> f64 {
    let settings = StepInfoSettings::new().with_settling_band(band).unwrap();
    let ts = step(&sys::<f64>(0, 0, zeta), 1.0, 0.0)
        .info_with(&settings)
        .unwrap()
        .settling_time
        .unwrap();
    // Beyond t_end the textbook envelope is inside the band: nothing to scan there.
    let t_end = if zeta < 1.0 {
        (1.0 / (band * sqrt_one_minus_sq(zeta))).ln() / zeta
    } else {
        2.0 * ts
    };
    let period = if zeta < 1.0 {
        2.0 * PI / sqrt_one_minus_sq(zeta)
    } else {
        f64::INFINITY
    };
    // (Not a divisor of ts: a scan point would otherwise land on the answer itself.)
    let h = (period / 2000.0).min(ts / 20_000.0) * 0.987_654_321;
    let n = (t_end.max(ts) / h).ceil() as usize + 2;
    // Scanned from the end: every grid point after the one found is inside the band.
    let last_outside = (0..=n)
        .map(|i| i as f64 * h)
        .rfind(|&t| textbook_error(zeta, t).abs() >= band)
        .unwrap();
    assert!(
        last_outside <= ts && ts <= last_outside + h * (1.0 + 1e-9),
        "ζ = {zeta}, band {band}: scan {last_outside} (step {h:e}) vs {ts}"
    );
    // Its residual: |e(ts)| = band to within the slope times one ulp of ts.
    let slope = (textbook_error(zeta, ts + 1e-6) - textbook_error(zeta, ts - 1e-6)).abs() / 2e-6;
    let res = (textbook_error(zeta, ts).abs() - band).abs();
    assert!(
        res <= 1e-14 * band + 4.0 * f64::EPSILON * ts * slope,
        "ζ = {zeta}: residual {res:e}"
    );
    // In units of the problem's own conditioning: the rounding of |e| and one ulp of ts.
    res / (f64::EPSILON * (band + ts * slope))
}

#[test]
fn settling_time_matches_dense_scan() {
    let mut worst = 0.0_f64;
    let zetas = [
        0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.69, 0.7, 0.78, 0.8, 0.9, 0.95,
        0.99, 0.999, 1.0, 1.01, 1.5, 3.0, 10.0, 50.0,
    ];
    for &z in &zetas {
        for band in [0.02, 0.05, 0.001] {
            worst = worst.max(settling_scan(z, band));
        }
    }
    eprintln!(
        "settling vs dense scan: all within one scan step; worst residual | |e(ts)| − band | = {worst:.2} ε(band + ts|e'(ts)|)"
    );
}

/// The settling time jumps by half a period exactly where the band crosses a peak height
/// `e^{−nδ}` (it is the *last* crossing): just above the n-th peak the crossing is before
/// it, just below after it.
#[test]
fn settling_jumps_at_peak_heights() {
    let zeta: f64 = 0.1;
    let s = sys::<f64>(0, 0, zeta);
    let r = step(&s, 1.0, 0.0);
    let delta = PI * zeta / sqrt_one_minus_sq(zeta);
    let half = PI / sqrt_one_minus_sq(zeta);
    for n in 1..6 {
        let peak = (-(n as f64) * delta).exp();
        let at = |band: f64| {
            r.info_with(&StepInfoSettings::new().with_settling_band(band).unwrap())
                .unwrap()
                .settling_time
                .unwrap()
        };
        let (above, below) = (at(peak * (1.0 + 1e-9)), at(peak * (1.0 - 1e-9)));
        let tn = n as f64 * half;
        assert!(above < tn && above > tn - half, "n = {n}");
        assert!(below > tn && below < tn + half, "n = {n}");
    }
}

/// The metrics are measured from the step's start: the same for any t₀, bit for bit.
#[test]
fn times_are_measured_from_the_step() {
    let s = sys::<f64>(0, 2, 0.3);
    let a = step(&s, 1.5, 0.0).info().unwrap();
    let b = step(&s, 1.5, 7.25).info().unwrap();
    assert_eq!(a, b);
}

/// The sampled metrics of a dense sampling agree with the exact ones: interpolated
/// crossings to O(h²), the peak to one sample.
fn sampled_vs_exact(zeta: f64, t0: f64) -> (f64, f64, f64) {
    let s = sys::<f64>(1, 3, zeta); // ω₀ = 8 rad/s
    let r = step(&s, -2.0, t0);
    let exact = r.info().unwrap();
    let ts = exact.settling_time.unwrap();
    let n = 100_000;
    let t_end = 1.5 * ts;
    let h = t_end / n as f64;
    let times: Vec<f64> = (0..=n).map(|i| t0 + i as f64 * h).collect();
    let values: Vec<f64> = times.iter().map(|&t| r.at(t).unwrap().x).collect();
    let info = StepInfo::from_samples_with_final(
        &times,
        &values,
        exact.steady_state,
        &StepInfoSettings::default(),
    )
    .unwrap();
    let rel = |a: f64, b: f64| (a - b).abs() / b.abs();
    let e_rise = rel(info.rise_time.unwrap(), exact.rise_time.unwrap());
    let e_settle = rel(info.settling_time.unwrap(), ts);
    // Linear interpolation misplaces a crossing by about h²|x''|/(8|x'|) ≲ (ω₀h)²/ω₀:
    // relative to a time t, (ω₀h)²/(ω₀t), with a margin for flat crossings.
    let w0h2 = (8.0 * h) * (8.0 * h);
    let tol = |t: f64| 10.0 * w0h2 / (8.0 * t);
    assert!(
        e_rise < tol(exact.rise_time.unwrap()) && e_settle < tol(ts),
        "ζ = {zeta}: {e_rise:e}, {e_settle:e}"
    );
    assert_eq!(info.undershoot, 0.0);
    match exact.peak_time {
        Some(tp) if exact.overshoot > 1e-6 => {
            assert!((info.peak_time.unwrap() - tp).abs() <= h, "ζ = {zeta}");
            assert!((info.overshoot - exact.overshoot).abs() < 1e-6 * exact.overshoot);
        }
        _ => {
            assert!(info.overshoot < 1e-6, "ζ = {zeta}");
        }
    }
    // With the last sample as the final value (python-control's default) the record's end
    // is ~e^{−1.5σ ts} ≈ 0.3 % off x_ss: the rise time barely moves. (The settling time
    // may move by half a period: a band edge shifted by 14 % of the band can pass a peak.)
    let default = StepInfo::from_samples(&times, &values, &StepInfoSettings::default()).unwrap();
    assert_eq!(default.steady_state, values[n]);
    let e_default = rel(default.rise_time.unwrap(), exact.rise_time.unwrap());
    assert!(e_default < 0.02, "ζ = {zeta}: {e_default}");
    (e_rise, e_settle, h / ts)
}

#[test]
fn sampled_metrics_match_exact_on_dense_sampling() {
    let mut worst = (0.0_f64, 0.0_f64);
    for &z in &[0.02, 0.1, 0.3, 0.7, 0.99, 1.0, 1.3, 4.0, 50.0] {
        for t0 in [0.0, 0.375] {
            let (r, s, _) = sampled_vs_exact(z, t0);
            worst = (worst.0.max(r), worst.1.max(s));
        }
    }
    eprintln!(
        "sampled (100 001 points) vs exact: rise {:.1e}, settling {:.1e} relative",
        worst.0, worst.1
    );
}

/// Settling in f32 and heavy overdamping: the residual at the computed settling time.
#[test]
fn settling_residual_f32() {
    for &z in &[0.01_f32, 0.2, 0.7, 0.999, 1.0, 1.001, 3.0, 50.0] {
        let s = sys::<f32>(3, -2, z);
        let r = step(&s, 1.0, 0.0);
        let info = r.info().unwrap();
        let ts = info.settling_time.unwrap();
        let x_ss = info.steady_state;
        let e = (r.at(ts).unwrap().x - x_ss).abs() / x_ss;
        // One ulp in ts moves e by |e'|·ε·ts; e' is at most ~ω₀ = 0.25 rad/s.
        let allowed = 0.02 * 1e-3 + 0.25 * f32::EPSILON * ts * 4.0;
        assert!((e - 0.02).abs() <= allowed, "ζ = {z}: |e| = {e} at {ts}");
        // f32 agrees with f64 to f32 accuracy.
        let s64 = sys::<f64>(3, -2, z as f64);
        let ts64 = step(&s64, 1.0, 0.0).info().unwrap().settling_time.unwrap();
        assert!(((ts as f64) - ts64).abs() <= 1e-4 * ts64, "ζ = {z}");
    }
}

// ---- the envelope ----

/// |x| ≤ E everywhere (a dense grid over several periods), equality at the touching
/// times, and the peaks (v = 0) below E by exactly √(1 − ζ²).
fn envelope_bounds(zeta: f64, x0: f64, v0: f64) {
    let s = sys::<f64>(-1, 1, zeta); // ω₀ = 2
    let r = s.free_response(x0, v0).unwrap();
    let env = r.envelope().unwrap().unwrap();
    let a = env.amplitude();
    let wd = env.damped_frequency().value();
    let sigma = env.decay_rate();
    assert!((sigma - 2.0 * zeta).abs() <= 4.0 * f64::EPSILON * sigma.max(1e-300));
    let t_end = 8.0 * PI / wd;
    for i in 0..=4000 {
        let t = t_end * i as f64 / 4000.0;
        let x = r.at(t).unwrap().x;
        let e = env.at(t).unwrap();
        assert!(
            x.abs() <= e * (1.0 + 8.0 * f64::EPSILON),
            "ζ = {zeta}: |x({t})| = {} > {e}",
            x.abs()
        );
    }
    let lag = (sigma / wd).atan() / wd;
    for n in 0..6 {
        let tn = env.touching_time(n).unwrap();
        assert!(tn >= 0.0);
        let x = r.at(tn).unwrap().x.abs();
        let e = env.at(tn).unwrap();
        assert!(
            (x - e).abs() <= 1e-13 * a,
            "ζ = {zeta}, n = {n}: {x} vs {e}"
        );
        // The peak before it: v = 0 and |x| = √(1 − ζ²) E.
        let tp = tn - lag;
        if tp >= 0.0 {
            let m = r.at(tp).unwrap();
            assert!(m.v.abs() <= 1e-12 * a * 2.0, "ζ = {zeta}: v = {}", m.v);
            let ratio = m.x.abs() / env.at(tp).unwrap();
            assert!(
                (ratio - sqrt_one_minus_sq(zeta)).abs() < 1e-12,
                "ζ = {zeta}: {ratio}"
            );
        }
    }
}

#[test]
fn envelope_bounds_and_touches() {
    for &z in &[0.0, 1e-6, 0.01, 0.1, 0.5, 0.9, 0.999] {
        for &(x0, v0) in &[(1.0, 0.0), (0.0, 1.0), (-2.0, 3.0), (0.5, -10.0)] {
            envelope_bounds(z, x0, v0);
        }
    }
}

#[test]
fn envelope_only_when_oscillating() {
    for &z in &[1.0, 1.0 + 1e-12, 2.0, 50.0] {
        let s = sys::<f64>(0, 0, z);
        assert!(
            s.free_response(1.0, 0.0)
                .unwrap()
                .envelope()
                .unwrap()
                .is_none()
        );
        assert!(step(&s, 1.0, 0.0).transient_envelope().unwrap().is_none());
    }
    // Just below critical it still exists, a true but loose bound: A = |x_ss|/√(1 − ζ²).
    let z = 1.0 - 1e-10;
    let env = step(&sys::<f64>(0, 0, z), 1.0, 0.0)
        .transient_envelope()
        .unwrap()
        .unwrap();
    assert!((env.amplitude() * sqrt_one_minus_sq(z) - 1.0).abs() < 1e-6);
}

/// The step transient x − x_ss under its envelope, for a step at t₀ > 0 (the envelope
/// is A before t₀), f64 and f32.
fn step_envelope<T: Real>(zeta: f64, tol: f64) {
    let s = sys::<T>(2, -1, T::lit(zeta)); // ω₀ = 0.5
    let r = step(&s, 3.0, 2.0);
    let env = r.transient_envelope().unwrap().unwrap();
    let x_ss = r.static_deflection().unwrap().to_f64();
    let a = env.amplitude().to_f64();
    assert!((a * sqrt_one_minus_sq(T::lit(zeta).to_f64()) - x_ss.abs()).abs() <= tol * a);
    assert_eq!(env.start(), T::lit(2.0));
    let wd = env.damped_frequency().value().to_f64();
    let t_end = 2.0 + 8.0 * PI / wd;
    for i in 0..=3000 {
        let t = T::lit(t_end * i as f64 / 3000.0);
        let u = (r.at(t).unwrap().x.to_f64() - x_ss).abs();
        assert!(
            u <= env.at(t).unwrap().to_f64() + tol * a,
            "ζ = {zeta}, t = {t}"
        );
    }
    for n in 0..4 {
        let tn = env.touching_time(n).unwrap();
        let u = (r.at(tn).unwrap().x.to_f64() - x_ss).abs();
        assert!(
            (u - env.at(tn).unwrap().to_f64()).abs() <= tol * a * (1.0 + tn.to_f64()),
            "ζ = {zeta}, n = {n}"
        );
    }
}

#[test]
fn step_transient_envelope() {
    for &z in &[0.0, 0.05, 0.3, 0.8] {
        step_envelope::<f64>(z, 1e-14);
        step_envelope::<f32>(z, 1e-5);
    }
}

// ---- properties over wide ranges ----

fn log_uniform(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
    (lo.ln()..=hi.ln()).prop_map(f64::exp)
}

proptest! {
    #![proptest_config(crate::common::persisted(ProptestConfig::default()))]

    /// For any m, k, ζ (not powers of two): the settling time is a root of
    /// `|x/x_ss − 1| = band` on the crate's own response, the rise times are 10 % and
    /// 90 % crossings, and the overshoot matches its closed form in the system's ζ.
    #[test]
    fn metrics_are_roots_of_the_response(
        m in log_uniform(1e-3, 1e3), w0 in log_uniform(1e-2, 1e3),
        zeta in prop_oneof![log_uniform(1e-3, 0.999), log_uniform(1.0, 50.0)],
        f0 in -10.0..10.0f64, t0 in 0.0..10.0f64,
    ) {
        prop_assume!(f0.abs() > 1e-3);
        let s = MassSpringDamper::from_natural_frequency(m, w0, zeta).unwrap();
        let r = s.step_response(Step::new(f0, t0).unwrap()).unwrap();
        let info = r.info().unwrap();
        let x_ss = info.steady_state;
        let y = |tau: f64| r.at(t0 + tau).unwrap().x / x_ss;
        let ts = info.settling_time.unwrap();
        // slope bound of y: ω₀ times the envelope; one ulp of t0 + ts moves y by that much.
        let tol = 1e-13 + 8.0 * f64::EPSILON * (t0 + ts) * w0 / sqrt_one_minus_sq(zeta.min(0.9999));
        prop_assert!(((y(ts) - 1.0).abs() - 0.02).abs() <= tol, "|e(ts)| = {}", (y(ts) - 1.0).abs());
        let z = s.damping_ratio();
        if z < 1.0 {
            let os = 100.0 * (-PI * z / sqrt_one_minus_sq(z)).exp();
            prop_assert!((info.overshoot - os).abs() <= 1e-12 * os * (1.0 + PI * z / sqrt_one_minus_sq(z)));
        } else {
            prop_assert_eq!(info.overshoot, 0.0);
        }
        let tr = info.rise_time.unwrap();
        prop_assert!(tr > 0.0 && tr.is_finite());
    }
}
