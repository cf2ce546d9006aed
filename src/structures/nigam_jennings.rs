//! Exact stepping of a one-degree-of-freedom oscillator under a piecewise-linear
//! (first-order-hold) ground acceleration: the Nigam–Jennings recurrence.

use crate::Real;
use crate::error::{Result, VibrationError, non_negative, positive};
use crate::numerics::transition::{self, Input};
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
/// `h = 0.01 s`). They come from the crate's one kernel of exact one-step maps (the one
/// exact stepping uses), by **scaling and squaring** of power series: the step is
/// halved until `ωh(1 + 2ζ)/2ˢ ≤ 1/2`, the series of `P − I` and of the three input
/// integrals are summed there (every entry dominated by its leading term, so no
/// cancellation), and the step is doubled back by exact identities, on `P − I` while the
/// slowest direction has not decayed (so that a slowly decaying direction keeps its
/// relative accuracy) and on `P` after (so that a strongly damped step keeps it).
/// Nothing depends on whether the system is under-, critically or over-damped, so the
/// coefficients are continuous and accurate through ζ = 1, and ζ > 1 is supported too.
/// Small `ωh` (long periods) needs no squaring at all and keeps full relative accuracy.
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

/// `P`, `q₀`, `q₁` from the one-degree-of-freedom transition kernel with a linear input
/// (`f = −a_g`).
#[allow(clippy::type_complexity)]
fn coefficients<T: Real>(omega: T, zeta: T, h: T) -> ([T; 4], [T; 2], [T; 2]) {
    let a22 = -(T::lit(2.0) * zeta * omega);
    let s = transition::step(-(omega * omega), a22, h, Input::Linear);
    (s.p, s.g0.map(|g| -g), s.g1.map(|g| -g))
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
    fn strongly_damped_long_step_keeps_relative_accuracy() {
        // ζ = 1, ωh = 100: every entry of P is e^{−100}·O(100); P − I would keep none of
        // them (each is 1e-42 of the identity it is the difference from). The double root
        // makes this the worst conditioned map of the kernel's reference test (4570 ε
        // there): 1e-11 relative.
        let (w, h) = (2.0_f64, 50.0);
        let s = NigamJennings::new(w, 1.0, h).unwrap();
        let e = (-w * h).exp();
        let p = [e * (1.0 + w * h), e * h, -w * w * h * e, e * (1.0 - w * h)];
        let t = s.transition();
        for (i, (&got, &want)) in [t[0][0], t[0][1], t[1][0], t[1][1]]
            .iter()
            .zip(&p)
            .enumerate()
        {
            assert!(
                (got - want).abs() <= 1e-11 * want.abs(),
                "p{i}: {got:e} vs {want:e}"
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
