//! Exact stepping of a one-degree-of-freedom oscillator under a piecewise-linear
//! (first-order-hold) ground acceleration: the Nigam–Jennings recurrence.

use crate::Real;
use crate::error::{Result, VibrationError, non_negative, positive};
use crate::units::RadPerSec;

/// The exact one-step map of `u'' + 2ζω u' + ω² u = −a_g(t)` over a step `h` during
/// which `a_g` varies linearly from `a₀` to `a₁` (first-order hold): the Nigam–Jennings
/// recurrence.
///
/// ```text
/// [u₁]   [p₁₁ p₁₂] [u₀]   [q₁₀]      [q₁₁]
/// [v₁] = [p₂₁ p₂₂] [v₀] + [q₂₀] a₀ + [q₂₁] a₁
///
/// P = e^{hA},  A = [0 1; −ω² −2ζω],  b = [0; 1]
/// q₀ = −(1/h) ∫₀ʰ e^{Aτ} b τ dτ,     q₁ = −(1/h) ∫₀ʰ e^{Aτ} b (h − τ) dτ
/// ```
///
/// `u` is the displacement relative to the ground (m), `v = u'` (m/s), `a_g` the ground
/// acceleration (m/s²), `ω` in rad/s, `h` in s. The map is exact: stepping a sampled
/// record reproduces the true continuous response at the samples, with no
/// discretisation error, only rounding.
///
/// # How the coefficients are computed
///
/// Not by the textbook closed forms, which divide by the damped frequency
/// `ω_d = ω√(1 − ζ²)` (singular at ζ = 1) and lose digits to cancellation when `ωh` is
/// small (`(1 − cos ωh)/ω²` loses `2·log₁₀(1/ωh)` digits: four at `T = 10 s`,
/// `h = 0.01 s`). Instead the four matrix functions are evaluated as one exponential
/// of the augmented system by **scaling and squaring**: the step is halved `s` times
/// until `ρ = ωh(1 + 2ζ)/2ˢ ≤ 1/2`, the power series of `P`, `∫e^{Aτ}b`, `∫e^{Aτ}bτ`
/// and `∫e^{Aτ}b(h−τ)` are summed there (terms `≤ ρⁿ/n!`, every entry dominated by its
/// leading term, so no cancellation), and the step is doubled back `s` times with the
/// exact identities, written for `E = P − I` (the analogue of `expm1`, so that a slowly
/// decaying direction keeps its relative accuracy instead of doubling its error at each
/// squaring)
///
/// ```text
/// E(2τ) = 2E + E²,  Ψ(2τ) = 2Ψ + EΨ,  J(2τ) = 2J + τΨ + EJ,  K(2τ) = 2K + τΨ + E(K + τΨ)
/// ```
///
/// (`Ψ = ∫₀^τ e^{As}b ds`, `J = ∫₀^τ e^{As}b(τ−s) ds`, `K = ∫₀^τ e^{As}b s ds`), sums
/// dominated by their leading positive terms. Nothing depends on
/// whether the system is under-, critically or over-damped, so the coefficients are
/// continuous and accurate through ζ = 1, and ζ > 1 is supported too. Small `ωh` (long
/// periods) needs no squaring at all and keeps full relative accuracy.
///
/// # Examples
///
/// ```
/// use vibration::structures::NigamJennings;
///
/// // A constant ground acceleration of −1 m/s² held for one step from rest: the
/// // relative displacement is the step response (1 − cos ωh)/ω² (undamped).
/// let (omega, h) = (2.0_f64, 0.1);
/// let s = NigamJennings::new(omega, 0.0, h)?;
/// let (u, v) = s.step(0.0, 0.0, -1.0, -1.0);
/// let exact = (1.0 - (omega * h).cos()) / (omega * omega);
/// assert!((u - exact).abs() < 1e-16 * exact.abs().max(1e-300) * 10.0);
/// assert!((v - (omega * h).sin() / omega).abs() < 1e-16);
/// # Ok::<(), vibration::VibrationError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NigamJennings<T> {
    omega: T,
    zeta: T,
    dt: T,
    /// `P = e^{hA}`, row-major.
    p: [T; 4],
    /// Weights of `a₀`: `[q₁₀, q₂₀]`.
    q0: [T; 2],
    /// Weights of `a₁`: `[q₁₁, q₂₁]`.
    q1: [T; 2],
}

impl<T: Real> NigamJennings<T> {
    /// The exact step of length `dt` (s) for the oscillator of natural frequency `omega`
    /// (a plain number in **rad/s**, a [`RadPerSec`] or a [`Hertz`](crate::units::Hertz))
    /// and damping ratio `zeta` (any ζ ≥ 0, including ζ ≥ 1).
    ///
    /// # Errors
    ///
    /// [`NonFinite`](VibrationError::NonFinite) for NaN or infinite input,
    /// [`NonPositive`](VibrationError::NonPositive) for `omega ≤ 0` or `dt ≤ 0`,
    /// [`Negative`](VibrationError::Negative) for `zeta < 0`,
    /// [`Overflow`](VibrationError::Overflow) if `ω²` or `ω·dt` is not representable.
    ///
    /// # Examples
    ///
    /// ```
    /// use vibration::structures::NigamJennings;
    /// use vibration::units::Hertz;
    /// use vibration::VibrationError;
    /// let s = NigamJennings::new(Hertz(2.0_f64), 0.05, 0.01)?;
    /// assert!((s.omega().value() - 4.0 * std::f64::consts::PI).abs() < 1e-15);
    /// assert!(matches!(
    ///     NigamJennings::new(1.0_f64, 0.05, 0.0),
    ///     Err(VibrationError::NonPositive { name: "dt", .. })
    /// ));
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    pub fn new(omega: impl Into<RadPerSec<T>>, zeta: T, dt: T) -> Result<Self> {
        let omega = positive("omega", omega.into().value())?;
        let zeta = non_negative("damping ratio", zeta)?;
        let dt = positive("dt", dt)?;
        let overflow = VibrationError::Overflow {
            quantity: "oscillator step coefficients",
        };
        let w2 = omega * omega;
        let rho = omega * dt * (T::one() + T::lit(2.0) * zeta);
        if !w2.finite() || !rho.finite() || !(T::lit(2.0) * zeta * omega).finite() {
            return Err(overflow);
        }
        let (p, q0, q1) = coefficients(omega, zeta, dt);
        if !p.iter().chain(&q0).chain(&q1).all(|x| x.finite()) {
            return Err(overflow);
        }
        Ok(Self {
            omega,
            zeta,
            dt,
            p,
            q0,
            q1,
        })
    }

    /// The natural frequency ω.
    pub fn omega(&self) -> RadPerSec<T> {
        RadPerSec(self.omega)
    }

    /// The damping ratio ζ.
    pub fn damping_ratio(&self) -> T {
        self.zeta
    }

    /// The step length h (s).
    pub fn dt(&self) -> T {
        self.dt
    }

    /// The state-transition matrix `P = e^{hA}` as `[[p₁₁, p₁₂], [p₂₁, p₂₂]]`.
    pub fn transition(&self) -> [[T; 2]; 2] {
        [[self.p[0], self.p[1]], [self.p[2], self.p[3]]]
    }

    /// The input weights `(q₀, q₁)` of `a₀` and `a₁`, each as `[on u, on v]`.
    pub fn input_weights(&self) -> ([T; 2], [T; 2]) {
        (self.q0, self.q1)
    }

    /// One exact step: the state `(u₁, v₁)` one `dt` after `(u0, v0)` (m, m/s), the ground
    /// acceleration going linearly from `a0` to `a1` (m/s²). No allocation, no check.
    ///
    /// ```
    /// use vibration::structures::NigamJennings;
    /// let s = NigamJennings::new(10.0_f64, 0.02, 0.01)?;
    /// assert_eq!(s.step(0.0, 0.0, 0.0, 0.0), (0.0, 0.0)); // rest stays rest
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    #[inline(always)]
    pub fn step(&self, u0: T, v0: T, a0: T, a1: T) -> (T, T) {
        let p = &self.p;
        (
            p[0] * u0 + p[1] * v0 + self.q0[0] * a0 + self.q1[0] * a1,
            p[2] * u0 + p[3] * v0 + self.q0[1] * a0 + self.q1[1] * a1,
        )
    }

    /// The absolute acceleration `u'' + a_g = −(2ζω v + ω² u)` (m/s²) of the state `(u, v)`.
    ///
    /// ```
    /// use vibration::structures::NigamJennings;
    /// let s = NigamJennings::new(2.0_f64, 0.25, 0.01)?;
    /// assert_eq!(s.absolute_acceleration(1.0, 1.0), -(4.0 + 1.0));
    /// # Ok::<(), vibration::VibrationError>(())
    /// ```
    #[inline(always)]
    pub fn absolute_acceleration(&self, u: T, v: T) -> T {
        -(T::lit(2.0) * self.zeta * self.omega * v + self.omega * self.omega * u)
    }
}

/// `P`, `q₀`, `q₁` by scaling and squaring (see [`NigamJennings`]).
#[allow(clippy::type_complexity)]
fn coefficients<T: Real>(omega: T, zeta: T, h: T) -> ([T; 4], [T; 2], [T; 2]) {
    let two = T::lit(2.0);
    let rho = omega * h * (T::one() + two * zeta);
    let half = T::lit(0.5);
    let mut s = 0u32;
    let mut tau = h;
    let mut r = rho;
    while r > half && s < 2000 {
        r *= half;
        tau *= half;
        s += 1;
    }
    // A = [0 1; −ω² −2ζω].
    let (a21, a22) = (-omega * omega, -two * zeta * omega);
    let apply = |x: [T; 2]| [x[1], a21 * x[0] + a22 * x[1]];
    // Series at τ: P = Σ (τA)ⁿ/n!, Ψ = Σ τⁿ⁺¹ Aⁿb/(n+1)!, J = Σ τⁿ⁺² Aⁿb/(n+2)!,
    // K = Σ τⁿ⁺² Aⁿb/(n!(n+2)).
    let terms = 30;
    // Columns of P: Aⁿ e₁ and Aⁿ e₂ scaled by τⁿ/n!.
    let mut c1 = [T::one(), T::zero()];
    let mut c2 = [T::zero(), T::one()];
    // E = P − I, row-major: squaring E rather than P keeps the relative accuracy of
    // slowly decaying directions (a slow overdamped root), which P² would double at
    // every squaring.
    let mut p = [T::zero(); 4];
    // bn = τⁿ Aⁿ b / n!.
    let mut bn = [T::zero(), T::one()];
    let mut psi = [T::zero(); 2];
    let mut jj = [T::zero(); 2];
    let mut kk = [T::zero(); 2];
    for n in 0..terms {
        let nf = T::lit(n as f64);
        // Accumulate the integrals with the current bn = τⁿAⁿb/n!.
        let f_psi = tau / (nf + T::one());
        let f_j = tau * tau / ((nf + T::one()) * (nf + two));
        let f_k = tau * tau / (nf + two);
        for i in 0..2 {
            psi[i] += bn[i] * f_psi;
            jj[i] += bn[i] * f_j;
            kk[i] += bn[i] * f_k;
        }
        // Next powers.
        let next = T::lit((n + 1) as f64);
        let scale = tau / next;
        let a1 = apply(c1);
        let a2 = apply(c2);
        c1 = [a1[0] * scale, a1[1] * scale];
        c2 = [a2[0] * scale, a2[1] * scale];
        p[0] += c1[0];
        p[2] += c1[1];
        p[1] += c2[0];
        p[3] += c2[1];
        let ab = apply(bn);
        bn = [ab[0] * scale, ab[1] * scale];
    }
    // Double back s times, with P = I + E:
    //   E(2τ) = 2E + E²,  Ψ(2τ) = 2Ψ + EΨ,  J(2τ) = 2J + τΨ + EJ,
    //   K(2τ) = 2K + τΨ + E(K + τΨ).
    let mul = |e: &[T; 4], x: [T; 2]| [e[0] * x[0] + e[1] * x[1], e[2] * x[0] + e[3] * x[1]];
    for _ in 0..s {
        let kt = [kk[0] + tau * psi[0], kk[1] + tau * psi[1]];
        let ek = mul(&p, kt);
        let ej = mul(&p, jj);
        let epsi = mul(&p, psi);
        for i in 0..2 {
            kk[i] = kk[i] + kt[i] + ek[i];
            jj[i] = two * jj[i] + tau * psi[i] + ej[i];
            psi[i] = two * psi[i] + epsi[i];
        }
        p = [
            two * p[0] + (p[0] * p[0] + p[1] * p[2]),
            two * p[1] + (p[0] * p[1] + p[1] * p[3]),
            two * p[2] + (p[2] * p[0] + p[3] * p[2]),
            two * p[3] + (p[2] * p[1] + p[3] * p[3]),
        ];
        tau *= two;
    }
    p[0] += T::one();
    p[3] += T::one();
    // y₁ = P y₀ − (K/h) a₀ − (J/h) a₁.
    let q0 = [-kk[0] / h, -kk[1] / h];
    let q1 = [-jj[0] / h, -jj[1] / h];
    (p, q0, q1)
}

#[cfg(test)]
#[allow(clippy::needless_range_loop)]
mod tests {
    use super::*;

    /// Closed forms for the undamped oscillator (f64, for ωh not small).
    fn undamped(w: f64, h: f64) -> ([f64; 4], [f64; 2], [f64; 2]) {
        let (c, s) = ((w * h).cos(), (w * h).sin());
        let p = [c, s / w, -w * s, c];
        // Ψ = [(1 − c)/ω², s/ω]; J = [(h − s/ω)/ω², (1 − c)/ω²]; K = hΨ − J.
        let psi = [(1.0 - c) / (w * w), s / w];
        let j = [(h - s / w) / (w * w), (1.0 - c) / (w * w)];
        let k = [h * psi[0] - j[0], h * psi[1] - j[1]];
        (p, [-k[0] / h, -k[1] / h], [-j[0] / h, -j[1] / h])
    }

    #[test]
    fn matches_undamped_closed_form() {
        for &(w, h) in &[
            (1.0, 1.0),
            (2.0 * std::f64::consts::PI / 0.02, 0.01),
            (7.0, 0.3),
        ] {
            let s = NigamJennings::new(w, 0.0, h).unwrap();
            let (p, q0, q1) = undamped(w, h);
            for i in 0..4 {
                let scale = [1.0, 1.0 / w, w, 1.0][i];
                assert!((s.p[i] - p[i]).abs() < 1e-14 * scale, "{w} {h} p{i}");
            }
            for i in 0..2 {
                let scale = h * [1.0 / w.max(1.0 / h), 1.0][i].max(h);
                assert!((s.q0[i] - q0[i]).abs() < 1e-14 * scale.max(1e-300));
                assert!((s.q1[i] - q1[i]).abs() < 1e-14 * scale.max(1e-300));
            }
        }
    }

    #[test]
    fn critical_damping_closed_form_and_continuity() {
        // ζ = 1: P = e^{−ωh} [[1 + ωh, h], [−ω²h, 1 − ωh]], Ψ = [(1 − e^{−ωh}(1 + ωh))/ω², h e^{−ωh}].
        let (w, h) = (30.0_f64, 0.01);
        let at = |z: f64| NigamJennings::new(w, z, h).unwrap();
        let b = at(1.0);
        let e = (-w * h).exp();
        let p = [e * (1.0 + w * h), e * h, -w * w * h * e, e * (1.0 - w * h)];
        let scale = [1.0, 1.0 / w, w, 1.0];
        for i in 0..4 {
            assert!((b.p[i] - p[i]).abs() <= 4e-16 * scale[i], "p{i}");
        }
        let psi = [(1.0 - e * (1.0 + w * h)) / (w * w), h * e];
        assert!((-(b.q0[0] + b.q1[0]) - psi[0]).abs() <= 1e-14 * psi[0]);
        assert!((-(b.q0[1] + b.q1[1]) - psi[1]).abs() <= 1e-15 * psi[1]);
        // Continuous through ζ = 1: a change of 1e-9 in ζ moves P by O(1e-9), no jump.
        let (a, c) = (at(1.0 - 1e-9), at(1.0 + 1e-9));
        for i in 0..4 {
            assert!((a.p[i] - b.p[i]).abs() <= 1e-8 * scale[i]);
            assert!((c.p[i] - b.p[i]).abs() <= 1e-8 * scale[i]);
            let (d1, d2) = (b.p[i] - a.p[i], c.p[i] - b.p[i]);
            assert!(
                (d1 - d2).abs() <= 1e-3 * d1.abs() + 1e-15 * scale[i],
                "smooth p{i}"
            );
        }
    }

    #[test]
    fn rejects_bad_input() {
        assert!(NigamJennings::new(f64::NAN, 0.0, 0.1).is_err());
        assert!(NigamJennings::new(1.0, -0.1, 0.1).is_err());
        assert!(NigamJennings::new(1.0, 0.1, -0.1).is_err());
        assert!(matches!(
            NigamJennings::new(1e200, 0.1, 0.1),
            Err(VibrationError::Overflow { .. })
        ));
        assert!(NigamJennings::new(1.0_f32, 50.0, 1e30).is_ok());
    }
}
