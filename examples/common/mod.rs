//! Code the examples share.

use vibration::structures::GroundMotion;

/// Seeded white noise through a second-order soil filter (15 rad/s, ζ = 0.6), times the
/// envelope `(t/2)² e^{2 − t}` (peaks at 2 s), baseline-corrected, scaled to the peak
/// ground acceleration. Synthetic: it has the character of a record, not its history.
pub fn synthetic_record(n: usize, dt: f64, pga: f64, seed: u64) -> GroundMotion<f64> {
    let mut s = seed;
    let mut noise = || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((s >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    };
    let (wg, zg) = (15.0, 0.6);
    let (mut x, mut v) = (0.0, 0.0);
    let mut out = Vec::with_capacity(n);
    for i in 0..n {
        let t = i as f64 * dt;
        // Semi-implicit Euler of x'' + 2ζω x' + ω² x = w(t): the filter only shapes noise.
        let f = noise() / dt.sqrt();
        v += dt * (f - 2.0 * zg * wg * v - wg * wg * x);
        x += dt * v;
        let ground = -(2.0 * zg * wg * v + wg * wg * x); // the filter's absolute acceleration
        let env = (t / 2.0).powi(2) * (2.0 - t).exp();
        out.push(ground * env);
    }
    out[0] = 0.0;
    // Baseline correction: subtract c₀ + c₁t so that the ground ends at rest where it
    // started (final velocity and displacement 0), as processed records do.
    let total = (n - 1) as f64 * dt;
    let (mut v_end, mut d_end, mut vel) = (0.0, 0.0, 0.0);
    for i in 1..n {
        let dv = 0.5 * dt * (out[i - 1] + out[i]);
        d_end += dt * vel + 0.5 * dt * dv;
        vel += dv;
        v_end = vel;
    }
    // c₀T + c₁T²/2 = v_end,  c₀T²/2 + c₁T³/6 = d_end.
    let det = total * total.powi(3) / 6.0 - total.powi(2) / 2.0 * total.powi(2) / 2.0;
    let c0 = (v_end * total.powi(3) / 6.0 - total.powi(2) / 2.0 * d_end) / det;
    let c1 = (total * d_end - total.powi(2) / 2.0 * v_end) / det;
    for (i, a) in out.iter_mut().enumerate().skip(1) {
        *a -= c0 + c1 * i as f64 * dt;
    }
    let peak = out.iter().fold(0.0_f64, |m, &a| m.max(a.abs()));
    let samples = out.into_iter().map(|a| a * pga / peak).collect();
    GroundMotion::new(dt, samples).expect("a valid record")
}
