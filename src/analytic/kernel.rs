//! The numerical core of the closed forms: the characteristic roots of
//! `m s² + c s + k = 0`, the two free-response basis functions, and divided differences
//! of `z ↦ e^{zt}`, each evaluated in a form that stays accurate through ζ = 1, through
//! ω = ω₀ and for heavy overdamping.
//!
//! # How the forms are chosen
//!
//! * Free response: `x = x₀ E + (v₀ + σ x₀) F` with `E = e^{−σt} C(t)`, `F = e^{−σt} S(t)`,
//!   where `C = cosh γt` or `cos ω_d t` and `S = sinh(γt)/γ` or `sin(ω_d t)/ω_d` are
//!   entire functions of `γ²t²` (series near 0), so the formula is continuous through
//!   ζ = 1 with no snapping. For overdamped systems with `γt > 1` the exponentials would
//!   overflow before they cancel, so the modal form `A_s e^{λ_s t} + A_f e^{λ_f t}` is used
//!   there, with the slow root `λ_s = −ω₀²/(σ + γ)` (no cancellation).
//! * Forced response from rest to `e^{iωt}`: `y(t) = f[iω, λ₁, λ₂] / m`, the second divided
//!   difference of `f(z) = e^{zt}` at the forcing node and the two roots. It is evaluated
//!   by a Taylor series when all nodes lie within `0.5/t` of each other and otherwise by
//!   the recurrence over the two most separated nodes, each first difference written as
//!   `t e^{bt} φ₁((a − b)t)` with `φ₁(z) = (e^z − 1)/z`. Coincident nodes (critical
//!   damping, undamped resonance) are ordinary points of these formulas: the secular
//!   `t sin(ω₀t)/(2mω₀)` falls out with no special case.

use crate::error::{Result, non_negative, positive};
use crate::numerics::scale::{exponent, exponent_range, ldexp, pow2, split};
use crate::numerics::{Discriminant, cdiv};
use crate::{Motion, Real};
use num_complex::Complex;

/// Checks an evaluation time: finite and not negative.
pub(crate) fn check_time<T: Real>(t: T) -> Result<T> {
    non_negative("t", t)
}

/// The characteristic roots of `m s² + c s + k = 0` and the data derived from them.
///
/// Everything is held for the system **normalised** by exact powers of two: the mass by
/// its binary exponent (`m' ∈ [1, 2)`), and time by `2^r`, a power of two near `1/ω₀`
/// (near `1/σ` when `k = 0`), so that `ω₀' = ω₀·2^{−r} ∈ [0.7, 2)` and every rate of the
/// normalised system is representable whenever the damping ratio is. Physical time and
/// velocity convert with [`time`](Self::time) and [`physical`](Self::physical). A change
/// of units by powers of two (mass, force, time) therefore leaves the normalised system,
/// and hence every result, unchanged bit for bit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Roots<T> {
    /// The physical parameters.
    pub m: T,
    pub c: T,
    pub k: T,
    /// `2^r`: normalised time is `t·2^r`, physical velocity `v'·2^r`.
    time: T,
    /// `2^{−r}`.
    inv_time: T,
    /// `−(binary exponent of m) − 2r`: a force `F` is `F·2^{shift}/m'` in normalised
    /// units of acceleration.
    force_shift: i32,
    /// The normalised mass `m' ∈ [1, 2)`.
    mass: T,
    /// σ' = c'/2m'.
    pub(super) sigma: T,
    /// ω₀'² = k'/m'.
    pub(super) w0sq: T,
    /// γ'² = σ'² − ω₀'² (negative when underdamped), from the exact discriminant; used
    /// only for its sign.
    pub(super) gamma2: T,
    /// γ' = √|γ'²| (ω_d' when underdamped).
    pub(super) gamma: T,
    /// `±γ'` with the sign of γ'²: `γ'² = signed_gamma·γ'` without overflow.
    signed_gamma: T,
    /// Underdamped beyond the rounding of `m`, `c`, `k` (not critical within rounding).
    oscillates: bool,
    /// Roots: λ₁ = −σ + iγ, λ₂ = −σ − iγ (underdamped), or slow and fast real roots.
    pub lam1: Complex<T>,
    pub lam2: Complex<T>,
    /// Overdamped: `λ_fast/2γ` and `1/2γ` (modal coefficients formed without overflow).
    rho_fast: T,
    inv_two_gamma: T,
}

impl<T: Real> Roots<T> {
    pub fn new(m: T, c: T, k: T) -> Result<Self> {
        let m = positive("mass", m)?;
        let c = non_negative("damping", c)?;
        let k = non_negative("stiffness", k)?;
        let (mass, em) = split(m);
        let (lo, hi) = exponent_range::<T>();
        let r = if k > T::zero() {
            (exponent(k) - em).div_euclid(2)
        } else if c > T::zero() {
            exponent(c) - em
        } else {
            0
        };
        let r = r.clamp(lo + 2, hi - 2);
        let cn = ldexp(c, -em - r);
        let kn = ldexp(k, -em - 2 * r);
        let sigma = cn / (T::lit(2.0) * mass);
        let w0sq = kn / mass;
        let disc = Discriminant::new(mass, cn, kn);
        let gamma2 = disc.d;
        let gamma = disc.gamma();
        let signed_gamma = if gamma2 > T::zero() { gamma } else { -gamma };
        let (mut rho_fast, mut inv_two_gamma) = (T::zero(), T::zero());
        let (lam1, lam2) = if gamma2 > T::zero() {
            let fast = sigma + gamma;
            // λ_slow = −ω₀²/(σ + γ) (no cancellation), also when σ + γ overflows.
            let slow = if fast.finite() {
                w0sq / fast
            } else {
                (w0sq / sigma) / (T::one() + gamma / sigma)
            };
            rho_fast = -(T::lit(0.5) + T::lit(0.5) * (sigma / gamma));
            inv_two_gamma = T::lit(0.5) / gamma;
            (
                Complex::new(-slow, T::zero()),
                Complex::new(-fast, T::zero()),
            )
        } else {
            (Complex::new(-sigma, gamma), Complex::new(-sigma, -gamma))
        };
        Ok(Self {
            m,
            c,
            k,
            time: pow2(r),
            inv_time: pow2(-r),
            force_shift: -em - 2 * r,
            mass,
            sigma,
            w0sq,
            gamma2,
            gamma,
            signed_gamma,
            oscillates: disc.oscillates(),
            lam1,
            lam2,
            rho_fast,
            inv_two_gamma,
        })
    }

    /// `true` if `γ² < 0` exactly (0 ≤ ζ < 1): the choice of formulas.
    #[inline]
    pub fn underdamped(&self) -> bool {
        self.gamma2 < T::zero()
    }

    /// `true` if the system oscillates beyond the rounding of its parameters (its
    /// [`regime`](crate::ScalarSystem::regime) is undamped or underdamped): the
    /// classification of the metrics (peak, envelope). A system critical within
    /// rounding is [`underdamped`](Self::underdamped) by the exact sign but does not
    /// oscillate: its `ω_d` is the rounding of `m`, `c`, `k`.
    #[inline]
    pub fn oscillates(&self) -> bool {
        self.oscillates
    }

    /// A normalised rate (1/time: σ', γ', a root) in physical units, 1/s: `r·2^r`.
    #[inline]
    pub fn physical_rate(&self, r: T) -> T {
        r * self.time
    }

    /// A physical rate (1/s: ω, σ) in normalised units: `r·2^{−r}`.
    #[inline]
    pub fn rate(&self, r: T) -> T {
        r * self.inv_time
    }

    /// A normalised time in physical units, s: `t'·2^{−r}`.
    #[inline]
    pub fn physical_time(&self, t: T) -> T {
        t * self.inv_time
    }

    /// Normalised time `t·2^r` of a physical time `t`.
    #[inline]
    pub fn time(&self, t: T) -> T {
        t * self.time
    }

    /// Normalised velocity `v·2^{−r}` of a physical velocity `v`.
    #[inline]
    pub fn velocity(&self, v: T) -> T {
        v * self.inv_time
    }

    /// A force `F` as a normalised acceleration `F/m` (in units of `2^{2r}`), rounded
    /// once: also when `F/m` itself would over- or underflow.
    #[inline]
    pub fn acceleration_of(&self, f: T) -> T {
        let (mf, ef) = split(f);
        ldexp(mf / self.mass, ef + self.force_shift)
    }

    /// An impulse `I` as a normalised velocity `I/m` (in units of `2^r`).
    #[inline]
    pub fn velocity_of(&self, impulse: T) -> T {
        let (mi, ei) = split(impulse);
        ldexp(mi / self.mass, ei + self.force_shift + exponent(self.time))
    }

    /// The physical motion of a normalised one: `v = v'·2^r`, `a = a'·2^{2r}`.
    #[inline]
    pub fn physical(&self, m: Motion<T>) -> Motion<T> {
        Motion {
            x: m.x,
            v: m.v * self.time,
            a: m.a * self.time * self.time,
        }
    }

    /// The two free-response basis functions at normalised time `t ≥ 0`, evaluated
    /// once and combined for any (normalised) initial state with [`Basis::motion`].
    #[inline]
    pub fn basis(&self, t: T) -> Basis<T> {
        let y = self.gamma * t;
        if self.gamma2 > T::zero() && y > T::one() {
            // Modal form: two decaying exponentials, neither of which can overflow.
            Basis::Modal {
                slow: self.lam1.re,
                fast: self.lam2.re,
                rho_fast: self.rho_fast,
                inv_two_gamma: self.inv_two_gamma,
                es: (self.lam1.re * t).exp(),
                ef: (self.lam2.re * t).exp(),
            }
        } else {
            let (ch, sh) = cosh_sinhc(self.gamma2 > T::zero(), y);
            let decay = (-self.sigma * t).exp();
            Basis::Oscillatory {
                sigma: self.sigma,
                w0sq: self.w0sq,
                gamma: self.gamma,
                signed_gamma: self.signed_gamma,
                e: decay * ch,
                f: decay * t * sh,
            }
        }
    }

    /// The divided-difference evaluator for the forced response to `e^{iωt}` (ω in
    /// physical units).
    pub fn forced(&self, omega: T) -> Forced<T> {
        Forced::new(
            Complex::new(T::zero(), self.rate(omega)),
            self.lam1,
            self.lam2,
        )
    }

    /// The step response from rest as a fraction of its final value,
    /// `x k/F₀ = ω₀'² f[0, λ₁', λ₂'](t')`, at normalised time `t'`, for `forced` built by
    /// `self.forced(0)`: full relative accuracy also for small `t'`, where it is
    /// `≈ ω₀'²t'²/2`.
    #[inline]
    pub fn step_fraction(&self, forced: &Forced<T>, t: T) -> T {
        self.w0sq * forced.eval(t, T::one()).re
    }

    /// The forced response from rest to the complex input `m·s·e^{iωt}` in normalised
    /// units: `s·(y, y', y'')` with `y = f[iω, λ₁, λ₂]`, given the free basis at the same
    /// normalised `t`. The real scale `s` is applied before the small-`t` factor `t²`
    /// can underflow.
    #[inline]
    pub fn forced_unit(&self, forced: &Forced<T>, basis: &Basis<T>, t: T, s: T) -> [Complex<T>; 3] {
        let y = forced.eval(t, s);
        // Leibniz: (z g)[iω, λ₁, λ₂] = iω g[iω, λ₁, λ₂] + g[λ₁, λ₂], and g[λ₁, λ₂] for
        // g = e^{zt}, z e^{zt} is the free response from (0, 1) and its derivative.
        let unit = basis.motion(T::zero(), s);
        let node = forced.node;
        let dy = node * y + Complex::new(unit.x, T::zero());
        let ddy = node * dy + Complex::new(unit.v, T::zero());
        [y, dy, ddy]
    }
}

/// The free-response basis at one instant: `E = e^{−σt} C(t)` and `F = e^{−σt} S(t)`, or
/// the two modal exponentials of a strongly overdamped system.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Basis<T> {
    Oscillatory {
        sigma: T,
        w0sq: T,
        gamma: T,
        signed_gamma: T,
        e: T,
        f: T,
    },
    Modal {
        slow: T,
        fast: T,
        rho_fast: T,
        inv_two_gamma: T,
        es: T,
        ef: T,
    },
}

impl<T: Real> Basis<T> {
    /// The free motion from `(x0, v0)`.
    #[inline]
    pub fn motion(&self, x0: T, v0: T) -> Motion<T> {
        match *self {
            Basis::Oscillatory {
                sigma,
                w0sq,
                gamma,
                signed_gamma,
                e,
                f,
            } => {
                let w = w0sq * x0 + sigma * v0;
                // (v0 γ² + σ w)·f with γ² = signed_gamma·γ, grouped so that nothing
                // overflows for a very large damping ratio at small t (f ≤ t ≤ 1/γ).
                let wf = w * f;
                Motion {
                    x: x0 * e + (v0 + sigma * x0) * f,
                    v: v0 * e - wf,
                    a: -(sigma * v0 + w) * e + v0 * (signed_gamma * (gamma * f)) + sigma * wf,
                }
            }
            Basis::Modal {
                slow,
                fast,
                rho_fast,
                inv_two_gamma,
                es,
                ef,
            } => {
                // x = A_s e^{λ_s t} + A_f e^{λ_f t}, A_s = (v0 − λ_f x0)/2γ,
                // A_f = (λ_s x0 − v0)/2γ; λ_f/2γ is formed once, so λ_f A_f never
                // overflows when λ_f does not.
                let xs = (v0 * inv_two_gamma - rho_fast * x0) * es;
                let g = slow * x0 - v0;
                let vs = slow * xs;
                let vf = rho_fast * g * ef;
                Motion {
                    x: xs + g * inv_two_gamma * ef,
                    v: vs + vf,
                    a: slow * vs + fast * vf,
                }
            }
        }
    }
}

/// `(cosh y, sinh(y)/y)` for `hyperbolic`, else `(cos y, sin(y)/y)`, `y ≥ 0`; a series near
/// `y = 0`, so both are smooth functions of `±y²` through 0.
fn cosh_sinhc<T: Real>(hyperbolic: bool, y: T) -> (T, T) {
    if y < T::lit(0.03) {
        let q = if hyperbolic { y * y } else { -(y * y) };
        // Σ qⁿ/(2n)! and Σ qⁿ/(2n+1)!, truncated where qⁿ/(2n)! < 1e-22.
        let ch = T::one()
            + q * (T::lit(1.0 / 2.0)
                + q * (T::lit(1.0 / 24.0) + q * (T::lit(1.0 / 720.0) + q * T::lit(1.0 / 40320.0))));
        let sh = T::one()
            + q * (T::lit(1.0 / 6.0)
                + q * (T::lit(1.0 / 120.0)
                    + q * (T::lit(1.0 / 5040.0) + q * T::lit(1.0 / 362_880.0))));
        (ch, sh)
    } else if hyperbolic {
        (y.cosh(), y.sinh() / y)
    } else {
        (y.cos(), y.sin() / y)
    }
}

#[inline]
fn cexp<T: Real>(z: Complex<T>) -> Complex<T> {
    let r = z.re.exp();
    let (s, c) = z.im.sin_cos();
    Complex::new(r * c, r * s)
}

/// `e^z − 1`, accurate for small `|z|`, from one `expm1` and one half-angle `sin_cos`:
/// `cos y − 1 = −2 sin²(y/2)`, `sin y = 2 sin(y/2) cos(y/2)`.
#[inline]
fn cexpm1<T: Real>(z: Complex<T>) -> Complex<T> {
    let (s, c) = (z.im * T::lit(0.5)).sin_cos();
    let em1 = z.re.exp_m1();
    let two_s2 = T::lit(2.0) * s * s;
    Complex::new(
        em1 * (T::one() - two_s2) - two_s2,
        (em1 + T::one()) * (T::lit(2.0) * s * c),
    )
}

/// `φ₁(z) = (e^z − 1)/z`, entire, with `φ₁(0) = 1`.
#[inline]
fn phi1<T: Real>(z: Complex<T>) -> Complex<T> {
    if z.re.abs().max(z.im.abs()) < T::lit(1e-3) {
        // Σ zⁿ/(n+1)!, truncated at |z|⁶/7! < 2e-22.
        let one = Complex::new(T::one(), T::zero());
        let c = |x: f64| Complex::new(T::lit(x), T::zero());
        one + z
            * (c(1.0 / 2.0)
                + z * (c(1.0 / 6.0)
                    + z * (c(1.0 / 24.0) + z * (c(1.0 / 120.0) + z * c(1.0 / 720.0)))))
    } else {
        cdiv(cexpm1(z), z)
    }
}

/// First divided difference `f[a, b] = (e^{at} − e^{bt})/(a − b)`, also for `a = b`
/// (`t e^{at}`). The exponential is taken at the node with the larger real part, so
/// nothing overflows when both real parts are ≤ 0.
#[inline]
fn divided_difference_1<T: Real>(a: Complex<T>, b: Complex<T>, t: T) -> Complex<T> {
    let (hi, lo) = if a.re >= b.re { (a, b) } else { (b, a) };
    cexp(hi * t) * phi1((lo - hi) * t) * t
}

/// Second divided difference `f[a, b, c]` of `f(z) = e^{zt}` at fixed nodes (real parts
/// ≤ 0, possibly coincident), as a function of `t`. The node geometry (spread, most
/// separated pair) is worked out once.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Forced<T> {
    /// The forcing node `iω`.
    node: Complex<T>,
    /// Nodes reordered so that `(p, q)` is the most separated pair.
    r: Complex<T>,
    p: Complex<T>,
    q: Complex<T>,
    /// `max |nodeᵢ − nodeⱼ|`.
    spread: T,
}

impl<T: Real> Forced<T> {
    fn new(node: Complex<T>, l1: Complex<T>, l2: Complex<T>) -> Self {
        let (a, b, c) = (node, l1, l2);
        let dab = (a - b).norm_sqr();
        let dac = (a - c).norm_sqr();
        let dbc = (b - c).norm_sqr();
        let (r, p, q) = if dbc >= dab && dbc >= dac {
            (a, b, c)
        } else if dac >= dab {
            (b, a, c)
        } else {
            (c, a, b)
        };
        Self {
            node,
            r,
            p,
            q,
            spread: dab.max(dac).max(dbc).sqrt(),
        }
    }

    /// `s·f[iω, λ₁, λ₂](t)`, with the real scale `s` applied where it keeps the small-t
    /// value `s t²/2` from underflowing while it is representable.
    #[inline]
    fn eval(&self, t: T, s: T) -> Complex<T> {
        if self.spread * t <= T::lit(0.5) {
            dd2_series(self.r, self.p, self.q, t, s)
        } else {
            dd2_recurrence(self.r, self.p, self.q, t) * s
        }
    }
}

#[cfg(test)]
fn divided_difference_2(a: Complex<f64>, b: Complex<f64>, c: Complex<f64>, t: f64) -> Complex<f64> {
    Forced::new(a, b, c).eval(t, 1.0)
}

/// `s·f[a, b, c] = e^{at} (s t²) Σ_j h_j(B, G)/(j+2)!` with `B = (b−a)t`, `G = (c−a)t` and
/// `h_j` the complete homogeneous symmetric polynomial of degree j. For `|B|, |G| ≤ 0.5`,
/// 18 terms reach 1e-21 relative. `s t²` is formed as `(s t) t`, never as `s (t t)`: `t²`
/// underflows for `t < 1e-154` although `s t²` may be a normal number, whereas `s t`
/// underflows only when `s t²` is below the range as well (for `t ≤ 1`), and one fixed
/// order keeps the result exactly proportional to `s`.
fn dd2_series<T: Real>(a: Complex<T>, b: Complex<T>, c: Complex<T>, t: T, s: T) -> Complex<T> {
    let bb = (b - a) * t;
    let gg = (c - a) * t;
    let mut h = Complex::new(T::one(), T::zero());
    let mut gpow = h;
    let mut fact = T::lit(2.0);
    let mut sum = h * (T::one() / fact);
    for j in 1..18 {
        gpow *= gg;
        h = bb * h + gpow;
        fact *= T::lit((j + 2) as f64);
        sum += h * (T::one() / fact);
    }
    cexp(a * t) * sum * ((s * t) * t)
}

/// `f[r, p, q] = (f[r, p] − f[r, q])/(p − q)`, for `(p, q)` the most separated pair.
/// `e^{rt}` is shared by both first differences whenever `r` has the larger real part.
#[inline]
fn dd2_recurrence<T: Real>(r: Complex<T>, p: Complex<T>, q: Complex<T>, t: T) -> Complex<T> {
    let er = cexp(r * t);
    let first = |o: Complex<T>| {
        if r.re >= o.re {
            er * phi1((o - r) * t) * t
        } else {
            divided_difference_1(r, o, t)
        }
    };
    cdiv(first(p) - first(q), p - q)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn c(re: f64, im: f64) -> Complex<f64> {
        Complex::new(re, im)
    }

    fn cabs(z: Complex<f64>) -> f64 {
        z.re.hypot(z.im)
    }

    #[test]
    fn divided_differences_match_definitions() {
        let t = 1.7;
        let f = |z: Complex<f64>| cexp(z * t);
        let (a, b, cc) = (c(0.0, 2.0), c(-0.3, 1.1), c(-0.3, -1.1));
        let d1 = (f(a) - f(b)) / (a - b);
        assert!(cabs(divided_difference_1(a, b, t) - d1) < 1e-15);
        let d2 = ((f(a) - f(b)) / (a - b) - (f(a) - f(cc)) / (a - cc)) / (b - cc);
        assert!(cabs(divided_difference_2(a, b, cc, t) - d2) < 1e-15);
        // Confluent limits: f[a,a] = t e^{at}, f[a,a,a] = t² e^{at}/2.
        assert!(cabs(divided_difference_1(b, b, t) - f(b) * t) < 1e-15);
        assert!(cabs(divided_difference_2(b, b, b, t) - f(b) * (t * t / 2.0)) < 1e-15);
        // The series and the recurrence agree where they meet (spread·t = 0.5).
        let t = 0.5 / cabs(b - cc);
        let s = dd2_series(a, b, cc, t, 1.0);
        let r = dd2_recurrence(a, b, cc, t); // (b, cc) is the most separated pair
        // The recurrence divides a difference by the spread: about 1/(spread·t) = 2 times
        // the rounding of its two terms, a few ulp in all.
        assert!(cabs(s - r) < 2e-15 * cabs(s), "{s} vs {r}");
    }

    /// φ₁ on both sides of its series threshold (|Re|, |Im| < 1e-3), against closed
    /// forms that share no code with it: real z gives expm1(z)/z; imaginary z = iy gives
    /// sin(y)/y + i·2 sin²(y/2)/y.
    #[test]
    fn phi1_matches_independent_forms_across_threshold() {
        for &y in &[1e-9_f64, 0.5e-3, 0.999e-3, 1.001e-3, 2e-3, 0.3, 5.0] {
            for &x in &[y, -y] {
                let exact = x.exp_m1() / x;
                let p = phi1(c(x, 0.0));
                assert!(
                    (p.re - exact).abs() <= 2.0 * f64::EPSILON * exact,
                    "x = {x}"
                );
                assert_eq!(p.im, 0.0);
            }
            let half = (y / 2.0).sin();
            let exact = c(y.sin() / y, 2.0 * half * half / y);
            let p = phi1(c(0.0, y));
            assert!(
                cabs(p - exact) <= 2.0 * f64::EPSILON * cabs(exact),
                "y = {y}"
            );
        }
        assert_eq!(phi1(c(0.0, 0.0)), c(1.0, 0.0));
    }
}
