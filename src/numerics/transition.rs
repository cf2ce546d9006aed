//! The exact one-step map of one degree of freedom under an input held in one of three
//! ways over the step: the one kernel of exact stepping (the Nigam–Jennings recurrence of
//! the response spectra, the one-DOF path of exact state-transition stepping).
//!
//! For `x' = v`, `v' = a₂₁ x + a₂₂ v + f(t)`, i.e. `y' = A y + e₂ f` with
//! `A = [0 1; a₂₁ a₂₂]` (a system `m x'' + c x' + k x = F` has `a₂₁ = −k/m`,
//! `a₂₂ = −c/m`, `f = F/m`), a step `h` from `y₀ = (x₀, v₀)` ends at
//!
//! ```text
//! y₁ = P y₀ + g₀ f₀ + g₁ f₁,    P = e^{Ah},    y₁ = P y₀ + ∫₀ʰ e^{Aσ} e₂ f(t₀ + h − σ) dσ
//! ```
//!
//! with the input over the step ([`Input`]) and the two samples `f₀`, `f₁` that fix it:
//!
//! | input | `f(t₀ + s)` | `f₀`, `f₁` | `g₀`, `g₁` |
//! |---|---|---|---|
//! | constant | `f₀` | `f(t₀)`, — | `Ψ = ∫ e^{Aσ}e₂ dσ`, 0 |
//! | linear | `f₀ + (f₁ − f₀) s/h` | `f(t₀)`, `f(t₀ + h)` | `K/h = ∫ e^{Aσ}e₂ σ/h`, `J/h = ∫ e^{Aσ}e₂ (h − σ)/h` |
//! | harmonic at ν, `θ = νh ≤ π/2` | `A cos νs + B sin νs` | `f(t₀)`, `f(t₀ + h)` | `S_b/sin θ`, `S_f/sin θ` |
//! | harmonic at ν, `θ > π/2` | `f₀ cos νs + f₁ sin νs` | `f(t₀)`, `f(t₀ + π/2ν)` | `C_f`, `S_f` |
//!
//! (integrals over `σ ∈ [0, h]`; `S_b = ∫ e^{Aσ}e₂ sin νσ`, `C_f`, `S_f = ∫ e^{Aσ}e₂ cos,
//! sin ν(h − σ)`; the harmonic weights for θ ≤ π/2 follow from
//! `cos νs − cot θ sin νs = sin ν(h − s)/sin θ`, and tend to the linear ones as ν → 0).
//!
//! # Method
//!
//! Scaling and squaring without a matrix exponential routine and without cancellation
//! (the method of [`NigamJennings`](crate::structures::NigamJennings), extended to the
//! other inputs): the step is halved `s` times until `ρ = (√|a₂₁| + |a₂₂| + ν) τ ≤ ½`;
//! there `E = P − I` and every integral are summed as power series in `τA` (each weight
//! `w(σ)` through its moments `∫₀^τ (σ/τ)ⁿ w(σ) dσ`, in closed form for the polynomials
//! and as fast series in `ντ ≤ ½` for the sinusoids), every entry dominated by its
//! leading term; then the step is doubled back `s` times by the exact identities for
//! `P(2τ) = P(τ)²` and for each integral split at `τ` (with `c = cos ντ`, `s = sin ντ`):
//!
//! ```text
//! Ψ' = Ψ + PΨ       J' = J + τΨ + PJ       K' = K + P(K + τΨ)
//! C_b' = C_b + P(c C_b − s S_b)    S_b' = S_b + P(c S_b + s C_b)
//! C_f' = c C_f − s S_f + P C_f     S_f' = c S_f + s C_f + P S_f
//! ```
//!
//! While the slowest direction of `A` has decayed by less than half over `τ`, the
//! doubling works on `E = P − I` (`E' = 2E + E²`, and `P y = y + E y` above): there
//! `P ≈ I`, and `E` keeps the relative accuracy of a slowly decaying direction (a slow
//! overdamped root, a long period), which squaring `P` would double at every step. From
//! there on it squares `P` itself: after a strongly damped step `P ≪ I`, whose relative
//! accuracy `I + E` would lose. Nothing depends on the damping regime, so the map is
//! continuous and accurate through critical damping, and a short step (`ρ ≤ ½` already)
//! needs no squaring at all.

use crate::Real;

/// The input over a step (see the [module docs](self)).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Input<T> {
    /// `f = f₀` over the step (zero-order hold).
    Constant,
    /// `f` linear from `f₀` to `f₁` (first-order hold).
    Linear,
    /// `f` a sinusoid at `omega` (rad/s, > 0) through two samples.
    Harmonic {
        /// The input's angular frequency ν.
        omega: T,
    },
}

/// The map `y₁ = P y₀ + g₀ f₀ + g₁ f₁` of one step (see the [module docs](self)).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Step<T> {
    /// `P = e^{Ah}`, row-major.
    pub(crate) p: [T; 4],
    /// The weights `[on x, on v]` of the first sample.
    pub(crate) g0: [T; 2],
    /// The weights of the second sample (0 for [`Input::Constant`]).
    pub(crate) g1: [T; 2],
}

/// Number of terms of the power series at `ρ ≤ ½` (the last, `ρ³⁰/30!`, is below `1e-41`).
const TERMS: usize = 30;
/// Number of terms of the moment series of the sinusoids at `ντ ≤ ½`.
const TRIG_TERMS: usize = 16;

/// The exact step `h > 0` of `y' = A y + e₂ f`, `A = [0 1; a21 a22]`, for the `input`.
/// Inputs finite (`ρ = (√|a21| + |a22| + ν) h` finite); the result is finite wherever the
/// exact one is representable.
pub(crate) fn step<T: Real>(a21: T, a22: T, h: T, input: Input<T>) -> Step<T> {
    let (one, two, half) = (T::one(), T::lit(2.0), T::lit(0.5));
    let (input, nu) = match input {
        // A sinusoid at ν → 0 through the two samples is the linear input.
        Input::Harmonic { omega } if omega == T::zero() => (Input::Linear, T::zero()),
        Input::Harmonic { omega } => (input, omega.abs()),
        _ => (input, T::zero()),
    };
    let rate = a21.abs().sqrt() + a22.abs();
    let (mut tau, mut r, mut phi, mut squarings) = (h, rate * h, nu * h, 0u32);
    while (r > half || phi > T::lit(2.0)) && squarings < 2100 {
        r *= half;
        phi *= half;
        tau *= half;
        squarings += 1;
    }
    let apply = |x: [T; 2]| [x[1], a21 * x[0] + a22 * x[1]];
    let mul = |e: &[T; 4], x: [T; 2]| [e[0] * x[0] + e[1] * x[1], e[2] * x[0] + e[3] * x[1]];
    let axpy = |a: T, x: [T; 2], y: [T; 2]| [a * x[0] + y[0], a * x[1] + y[1]];

    // The series at τ. c1, c2: the columns τⁿAⁿe₁/n!, τⁿAⁿe₂/n! (the second is also the
    // term of every input integral, e₂ being the input direction).
    let mut c1 = [one, T::zero()];
    let mut c2 = [T::zero(), one];
    let mut e = [T::zero(); 4];
    // Ψ, K, J (linear input) or C_b, S_b, C_f, S_f (harmonic): Σ c2(n)·μₙ(w).
    let mut q = [[T::zero(); 2]; 4];
    for n in 0..TERMS {
        let moments = moments(n, tau, phi, input);
        for (qi, &mu) in q.iter_mut().zip(&moments) {
            *qi = axpy(mu, c2, *qi);
        }
        let scale = tau / T::lit((n + 1) as f64);
        let (a1, a2) = (apply(c1), apply(c2));
        c1 = [a1[0] * scale, a1[1] * scale];
        c2 = [a2[0] * scale, a2[1] * scale];
        e = [e[0] + c1[0], e[1] + c2[0], e[2] + c1[1], e[3] + c2[1]];
    }

    // Double back: in E = P − I while the slowest direction has not decayed (there P
    // ≈ I and E keeps what P would round away), then in P itself (where P ≪ I, as after
    // a strongly damped step, P keeps the relative accuracy that I + E would lose).
    let slow = slowest_rate(a21, a22);
    let mut in_e = true;
    for _ in 0..squarings {
        if in_e && slow * tau >= T::lit(core::f64::consts::LN_2) {
            e = [e[0] + one, e[1], e[2], e[3] + one];
            in_e = false;
        }
        // `x + P y` in either form.
        let plus_p = |x: [T; 2], y: [T; 2]| match in_e {
            true => axpy(one, x, axpy(one, y, mul(&e, y))),
            false => axpy(one, x, mul(&e, y)),
        };
        match input {
            Input::Constant | Input::Linear => {
                // Ψ' = Ψ + PΨ, J' = J + τΨ + PJ, K' = K + P(K + τΨ); in E as
                // 2Ψ + EΨ, (2J + τΨ) + EJ, (K + (K + τΨ)) + E(K + τΨ).
                let [psi, k, j] = [q[0], q[1], q[2]];
                let kt = axpy(tau, psi, k);
                let (epsi, ek, ej) = (mul(&e, psi), mul(&e, kt), mul(&e, j));
                for i in 0..2 {
                    if in_e {
                        q[0][i] = two * psi[i] + epsi[i];
                        q[1][i] = k[i] + kt[i] + ek[i];
                        q[2][i] = two * j[i] + tau * psi[i] + ej[i];
                    } else {
                        q[0][i] = psi[i] + epsi[i];
                        q[1][i] = k[i] + ek[i];
                        q[2][i] = j[i] + tau * psi[i] + ej[i];
                    }
                }
            }
            Input::Harmonic { .. } => {
                let (s, c) = (nu * tau).sin_cos();
                let [cb, sb, cf, sf] = q;
                let lin =
                    |a: T, x: [T; 2], b: T, y: [T; 2]| [a * x[0] + b * y[0], a * x[1] + b * y[1]];
                q[0] = plus_p(cb, lin(c, cb, -s, sb));
                q[1] = plus_p(sb, lin(c, sb, s, cb));
                q[2] = plus_p(lin(c, cf, -s, sf), cf);
                q[3] = plus_p(lin(c, sf, s, cf), sf);
            }
        }
        e = match in_e {
            true => [
                two * e[0] + (e[0] * e[0] + e[1] * e[2]),
                two * e[1] + (e[0] * e[1] + e[1] * e[3]),
                two * e[2] + (e[2] * e[0] + e[3] * e[2]),
                two * e[3] + (e[2] * e[1] + e[3] * e[3]),
            ],
            false => [
                e[0] * e[0] + e[1] * e[2],
                e[0] * e[1] + e[1] * e[3],
                e[2] * e[0] + e[3] * e[2],
                e[2] * e[1] + e[3] * e[3],
            ],
        };
        tau *= two;
    }
    let p = match in_e {
        true => [e[0] + one, e[1], e[2], e[3] + one],
        false => e,
    };
    let (g0, g1) = match input {
        Input::Constant => (q[0], [T::zero(); 2]),
        Input::Linear => ([q[1][0] / h, q[1][1] / h], [q[2][0] / h, q[2][1] / h]),
        Input::Harmonic { .. } => {
            let theta = nu * h;
            if theta <= T::lit(core::f64::consts::FRAC_PI_2) {
                let st = theta.sin();
                ([q[1][0] / st, q[1][1] / st], [q[3][0] / st, q[3][1] / st])
            } else {
                (q[2], q[3])
            }
        }
    };
    Step { p, g0, g1 }
}

/// The decay rate of the slowest direction of `A = [0 1; a21 a22]`, `−max Re λ` (0 with
/// a direction that does not decay): `|a22|/2` for complex roots, else the smaller root
/// `2|a21|/(|a22| + √(a22² + 4a21))` (no cancellation), on values scaled by the larger of
/// `|a22|` and `√|a21|` so that nothing overflows.
fn slowest_rate<T: Real>(a21: T, a22: T) -> T {
    let scale = a22.abs().max(a21.abs().sqrt());
    if scale == T::zero() || !scale.finite() {
        return T::zero();
    }
    let (b, c) = (a22.abs() / scale, a21 / scale / scale);
    let disc = b * b + T::lit(4.0) * c;
    if disc < T::zero() {
        scale * b * T::lit(0.5)
    } else {
        scale * T::lit(2.0) * c.abs() / (b + disc.sqrt())
    }
}

/// The moments `μₙ(w) = ∫₀^τ (σ/τ)ⁿ w(σ) dσ` of the weights of `input` (`φ = ντ ≤ ½`):
/// `[1]` (constant); `[1, σ, τ − σ]` (linear); `[cos νσ, sin νσ, cos ν(τ − σ),
/// sin ν(τ − σ)]` (harmonic), each series summed from its smallest term.
fn moments<T: Real>(n: usize, tau: T, phi: T, input: Input<T>) -> [T; 4] {
    let nf = T::lit(n as f64);
    let one = T::one();
    match input {
        Input::Constant => [tau / (nf + one), T::zero(), T::zero(), T::zero()],
        Input::Linear => {
            let two = T::lit(2.0);
            [
                tau / (nf + one),
                tau * tau / (nf + two),
                tau * tau / ((nf + one) * (nf + two)),
                T::zero(),
            ]
        }
        Input::Harmonic { .. } => {
            // Term k of each: (−1)^k φ^{2k}/(2k)! · 1/(n + 2k + 1) (cos νσ),
            // (−1)^k φ^{2k+1}/(2k+1)! · 1/(n + 2k + 2) (sin νσ), and with the Beta
            // integrals ∫ uⁿ(1 − u)^m du = n! m!/(n + m + 1)!: (−1)^k φ^{2k} n!/(n + 2k + 1)!
            // (cos ν(τ − σ)), (−1)^k φ^{2k+1} n!/(n + 2k + 2)! (sin ν(τ − σ)).
            let mut terms = [[T::zero(); TRIG_TERMS]; 4];
            let (mut power, mut taylor) = (one, one); // φ^j and φ^j/j!
            let mut beta = one; // n!/(n + j + 1)!
            for j in 0..2 * TRIG_TERMS {
                let next = nf + T::lit((j + 1) as f64);
                beta /= next;
                let (k, odd) = (j / 2, j % 2);
                let sign = if k % 2 == 0 { one } else { -one };
                terms[odd][k] = sign * taylor / next;
                terms[2 + odd][k] = sign * power * beta;
                power *= phi;
                taylor = taylor * phi / T::lit((j + 1) as f64);
            }
            terms.map(|t| tau * t.iter().rev().fold(T::zero(), |s, &x| s + x))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn num(v: &serde_json::Value) -> f64 {
        v.as_str()
            .expect("a decimal string")
            .parse()
            .expect("a number")
    }

    fn nums(v: &serde_json::Value) -> Vec<f64> {
        v.as_array().expect("an array").iter().map(num).collect()
    }

    /// `(componentwise, normwise)` error of `x` against `r` on the balanced scale
    /// `y = diag(1, ω) y'` (`size`: what makes the entries of one size, `P₁₂ω`, `P₂₁/ω`,
    /// `g·(ω², ω)`): the largest relative error over the entries at least 1e-8 of the
    /// largest, and the largest error over all relative to the largest.
    fn errors(x: &[f64], r: &[f64], size: &[f64]) -> (f64, f64) {
        let top = r
            .iter()
            .zip(size)
            .map(|(r, s)| (r * s).abs())
            .fold(0.0, f64::max);
        let mut out = (0.0_f64, 0.0_f64);
        for ((x, r), s) in x.iter().zip(r).zip(size) {
            let d = (x - r).abs() * s;
            out.1 = out.1.max(if top > 0.0 { d / top } else { d });
            if (r * s).abs() >= 1e-8 * top {
                out.0 = out.0.max(d / (r * s).abs());
            }
        }
        out
    }

    /// Every input against the 60/90-digit mpmath maps of `tests/data/transition`
    /// (ζ ∈ {0, 0.02, 1, 5}, ωh ∈ {1e-6, 0.1, 1, 10, 100}, ω ∈ {1, 40}; harmonic inputs
    /// at ν/ω ∈ {½, 1, 3}, so θ = νh on both sides of π/2).
    ///
    /// Steps up to ωh = 1 (no squaring, or two): every entry to 32 ε of itself (measured
    /// at most 31 ε, on an entry of P at ζ = 5 that is 1e-2 of its row) and 4 ε
    /// normwise. Longer steps: normwise to 64 (ωh + θ) ε. The map is as sensitive as that
    /// to its inputs (a relative change ε of A or ν moves e^{Ah} and the sinusoid's phase
    /// by about (ωh + θ) ε), and the squarings that reach it carry their rounding up by
    /// the same factor; entries far below their group's largest (a strongly damped
    /// step's P, the decayed velocity weight) have only that absolute accuracy (measured
    /// at most 4571 ε normwise, for P of the critically damped step ωh = 100, whose
    /// entries are e^{−100}·O(100)).
    #[test]
    fn matches_the_reference_maps() {
        let text = include_str!("../../tests/data/transition/transition.jsonl");
        let mut worst = std::collections::BTreeMap::new();
        let mut failures = Vec::new();
        for line in text.lines() {
            let row: serde_json::Value = serde_json::from_str(line).expect("a JSON row");
            let (zeta, w, h, nu) = (
                num(&row["zeta"]),
                num(&row["omega"]),
                num(&row["h"]),
                num(&row["nu"]),
            );
            let hold = row["hold"].as_str().expect("a hold").to_string();
            let input = match hold.as_str() {
                "zero" => Input::Constant,
                "first" => Input::Linear,
                _ => Input::Harmonic { omega: nu },
            };
            let s = step(-(w * w), -2.0 * zeta * w, h, input);
            let parts = [
                errors(&s.p, &nums(&row["p"]), &[1.0, w, 1.0 / w, 1.0]),
                errors(&s.g0, &nums(&row["g0"]), &[w * w, w]),
                errors(&s.g1, &nums(&row["g1"]), &[w * w, w]),
            ];
            let eps = f64::EPSILON;
            let (wh, theta) = (w * h, nu * h);
            for (i, (c, n)) in parts.iter().enumerate() {
                let fine = match wh <= 1.0 {
                    true => *c <= 32.0 * eps && *n <= 4.0 * eps,
                    false => *n <= 64.0 * (wh + theta) * eps,
                };
                if !fine {
                    failures.push(format!(
                        "ζ {zeta} ωh {wh} ω {w} {hold} ν {nu}: part {i}: {:.1} ε componentwise, {:.1} ε normwise",
                        c / eps,
                        n / eps
                    ));
                }
                let key = if hold == "harmonic" {
                    format!("harmonic ν/ω = {}", nu / w)
                } else {
                    hold.clone()
                };
                let e = worst.entry(key).or_insert([0.0_f64; 6]);
                e[2 * i] = e[2 * i].max(c / eps);
                e[2 * i + 1] = e[2 * i + 1].max(n / eps);
            }
        }
        for (k, e) in worst {
            println!(
                "{k}: worst error / ε (componentwise, normwise): P {:.1}, {:.1}; g0 {:.1}, {:.1}; g1 {:.1}, {:.1}",
                e[0], e[1], e[2], e[3], e[4], e[5]
            );
        }
        assert!(failures.is_empty(), "{}", failures.join("\n"));
    }
}
