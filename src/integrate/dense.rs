//! Dense output between steps: quintic Hermite interpolation of `(x, v, a)`.

use super::State;
use crate::Real;
use crate::system::Coordinates;

/// Writes `x(t)`, `v(t)`, `a(t)` at `t ∈ [p.t, q.t]` from the two end states by
/// quintic Hermite interpolation: the unique quintic matching `x`, `v`, `a` at both
/// ends. The local error is `O(h⁶)` in `x`, `O(h⁵)` in `v`: below the global error of
/// every fixed-step method of the crate.
pub(crate) fn hermite<T: Real, C: Coordinates<T>>(
    p: &State<T, C>,
    q: &State<T, C>,
    t: T,
    out: &mut State<T, C>,
) {
    let h = q.t - p.t;
    let s = if h > T::zero() {
        (t - p.t) / h
    } else {
        T::one()
    };
    let l = T::lit;
    let (s2, s3) = (s * s, s * s * s);
    let (s4, s5) = (s3 * s, s3 * s2);
    // Basis (and its first two derivatives in s) for x0, v0, a0, x1, v1, a1.
    let b = [
        T::one() - l(10.0) * s3 + l(15.0) * s4 - l(6.0) * s5,
        s - l(6.0) * s3 + l(8.0) * s4 - l(3.0) * s5,
        l(0.5) * s2 - l(1.5) * s3 + l(1.5) * s4 - l(0.5) * s5,
        l(10.0) * s3 - l(15.0) * s4 + l(6.0) * s5,
        -l(4.0) * s3 + l(7.0) * s4 - l(3.0) * s5,
        l(0.5) * s3 - s4 + l(0.5) * s5,
    ];
    let d1 = [
        -l(30.0) * s2 + l(60.0) * s3 - l(30.0) * s4,
        T::one() - l(18.0) * s2 + l(32.0) * s3 - l(15.0) * s4,
        s - l(4.5) * s2 + l(6.0) * s3 - l(2.5) * s4,
        l(30.0) * s2 - l(60.0) * s3 + l(30.0) * s4,
        -l(12.0) * s2 + l(28.0) * s3 - l(15.0) * s4,
        l(1.5) * s2 - l(4.0) * s3 + l(2.5) * s4,
    ];
    let d2 = [
        -l(60.0) * s + l(180.0) * s2 - l(120.0) * s3,
        -l(36.0) * s + l(96.0) * s2 - l(60.0) * s3,
        T::one() - l(9.0) * s + l(18.0) * s2 - l(10.0) * s3,
        l(60.0) * s - l(180.0) * s2 + l(120.0) * s3,
        -l(24.0) * s + l(84.0) * s2 - l(60.0) * s3,
        l(3.0) * s - l(12.0) * s2 + l(10.0) * s3,
    ];
    let hh = h * h;
    let (x0, v0, a0) = (p.x.as_slice(), p.v.as_slice(), p.a.as_slice());
    let (x1, v1, a1) = (q.x.as_slice(), q.v.as_slice(), q.a.as_slice());
    out.t = t;
    if s <= T::zero() {
        out.x.as_mut_slice().copy_from_slice(p.x.as_slice());
        out.v.as_mut_slice().copy_from_slice(p.v.as_slice());
        out.a.as_mut_slice().copy_from_slice(p.a.as_slice());
        return;
    }
    if h == T::zero() || s >= T::one() {
        out.x.as_mut_slice().copy_from_slice(x1);
        out.v.as_mut_slice().copy_from_slice(v1);
        out.a.as_mut_slice().copy_from_slice(a1);
        return;
    }
    let terms = |c: &[T; 6], i: usize| {
        c[0] * x0[i]
            + c[3] * x1[i]
            + h * (c[1] * v0[i] + c[4] * v1[i])
            + hh * (c[2] * a0[i] + c[5] * a1[i])
    };
    for i in 0..x0.len() {
        out.x.as_mut_slice()[i] = terms(&b, i);
        out.v.as_mut_slice()[i] = terms(&d1, i) / h;
        out.a.as_mut_slice()[i] = terms(&d2, i) / h / h;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reproduces_a_quintic_exactly() {
        let x =
            |t: f64| 1.0 + 2.0 * t - t * t + 0.5 * t.powi(3) - 0.25 * t.powi(4) + 0.1 * t.powi(5);
        let v = |t: f64| 2.0 - 2.0 * t + 1.5 * t * t - t.powi(3) + 0.5 * t.powi(4);
        let a = |t: f64| -2.0 + 3.0 * t - 3.0 * t * t + 2.0 * t.powi(3);
        let st = |t: f64| State {
            t,
            x: x(t),
            v: v(t),
            a: a(t),
        };
        let (p, q) = (st(0.3), st(1.1));
        let mut out = st(0.0);
        for i in 0..=10 {
            let t = 0.3 + 0.08 * i as f64;
            hermite(&p, &q, t, &mut out);
            assert!((out.x - x(t)).abs() < 1e-14, "x at {t}");
            assert!((out.v - v(t)).abs() < 1e-13, "v at {t}");
            assert!((out.a - a(t)).abs() < 1e-12, "a at {t}");
        }
    }
}
