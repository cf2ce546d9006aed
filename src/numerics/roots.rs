//! One-dimensional searches shared by the analyses: bisection of a predicate to
//! adjacent floating-point numbers, bracketing by doubling, and golden-section search
//! for the maximum of a unimodal function.

use crate::Real;

/// Enough bisections to reach adjacent floats from any finite bracket of `f64`.
pub(crate) const MAX_BISECTIONS: usize = 2200;

/// The boundary of `{τ : inside(τ)}` in `[lo, hi]`, given `inside(lo)` and
/// `!inside(hi)` and a single change in between: bisection to adjacent floating-point
/// numbers (about `log₂(hi/τ*) + 53` steps in f64; the midpoint `lo + (hi − lo)/2`
/// cannot overflow). Returns the first point found outside. An error from `inside`
/// ends the search.
pub(crate) fn boundary<T: Real, E>(
    mut lo: T,
    mut hi: T,
    mut inside: impl FnMut(T) -> Result<bool, E>,
) -> Result<T, E> {
    for _ in 0..MAX_BISECTIONS {
        let mid = lo + (hi - lo) * T::lit(0.5);
        if !(mid > lo && mid < hi) {
            break;
        }
        if inside(mid)? {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Ok(hi)
}

/// A bracket `[lo, hi]` with `inside(lo)` (or `lo = 0`) and `!inside(hi)`, by doubling
/// from `scale`; `None` if the times overflow first.
pub(crate) fn expand<T: Real>(scale: T, inside: impl Fn(T) -> bool) -> Option<(T, T)> {
    if !(scale > T::zero() && scale.finite()) {
        return None;
    }
    let mut lo = T::zero();
    let mut hi = scale;
    for _ in 0..MAX_BISECTIONS {
        if !hi.finite() {
            return None;
        }
        if !inside(hi) {
            return Some((lo, hi));
        }
        lo = hi;
        hi *= T::lit(2.0);
    }
    None
}

/// The maximum `(x, f(x))` of a unimodal `f` on `[a, b]` by golden-section search, to
/// `10⁻¹²·(1 + max(|a|, |b|))` in x (the maximum's value is then exact to rounding: it
/// is flat there). An error from `f` ends the search.
pub(crate) fn golden_max<T: Real, E>(
    f: &impl Fn(T) -> Result<T, E>,
    mut a: T,
    mut b: T,
) -> Result<(T, T), E> {
    let g = T::lit(0.618_033_988_749_894_9);
    let mut x1 = b - g * (b - a);
    let mut x2 = a + g * (b - a);
    let (mut f1, mut f2) = (f(x1)?, f(x2)?);
    let tol = T::lit(1e-12);
    for _ in 0..200 {
        if (b - a).abs() <= tol * (T::one() + a.abs().max(b.abs())) {
            break;
        }
        if f1 < f2 {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + g * (b - a);
            f2 = f(x2)?;
        } else {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - g * (b - a);
            f1 = f(x1)?;
        }
    }
    Ok(if f1 > f2 { (x1, f1) } else { (x2, f2) })
}

#[cfg(test)]
mod tests {
    use super::*;
    use core::convert::Infallible;

    #[test]
    fn bisection_reaches_adjacent_floats() {
        let Ok(root) = boundary(0.0_f64, 1e300, |t| {
            Ok::<_, Infallible>(t < std::f64::consts::E)
        });
        assert_eq!(root, std::f64::consts::E);
        let (lo, hi) = expand(1e-3_f64, |t| t < 5.0).unwrap();
        assert!(lo < 5.0 && hi >= 5.0);
        assert_eq!(expand(0.0_f64, |_| true), None);
        assert_eq!(expand(1.0_f64, |_| true), None); // overflows
        // An error from the predicate ends the search.
        assert_eq!(
            boundary(0.0_f64, 1.0, |t| if t < 0.3 { Ok(true) } else { Err(t) }),
            Err(0.5)
        );
    }

    #[test]
    fn golden_section_finds_the_maximum() {
        let f = |x: f64| Ok::<_, Infallible>(-(x - 0.7) * (x - 0.7));
        let Ok((x, fx)) = golden_max(&f, 0.0, 2.0);
        assert!((x - 0.7).abs() < 1e-6, "{x}");
        assert!(fx <= 0.0 && fx > -1e-12);
    }
}

/// A zero of `g` in `[ta, tb]`, given `g(ta) = ga` and `g(tb) = gb` of opposite signs
/// (or `gb = 0`), by the Illinois method (regula falsi that halves the weight of an
/// endpoint kept twice; bisection where the secant leaves the bracket), to `tol` in `t`
/// or an exact zero. Returns the last point of the bracket on `gb`'s side, so a zero
/// crossing in a given direction is reported at or just after the sign change. An
/// error from `g` ends the search.
pub(crate) fn illinois<T: Real, E>(
    mut g: impl FnMut(T) -> Result<T, E>,
    (mut ta, mut ga): (T, T),
    (mut tb, mut gb): (T, T),
    tol: T,
) -> Result<T, E> {
    let mut side = 0i8;
    for _ in 0..200 {
        if (tb - ta).abs() <= tol || gb == T::zero() {
            return Ok(tb);
        }
        let mut t = (ta * gb - tb * ga) / (gb - ga);
        if !(t > ta.min(tb) && t < ta.max(tb)) {
            t = (ta + tb) * T::lit(0.5);
        }
        let gt = g(t)?;
        if gt == T::zero() {
            return Ok(t);
        }
        if (gt > T::zero()) == (gb > T::zero()) {
            (tb, gb) = (t, gt);
            if side == -1 {
                ga *= T::lit(0.5);
            }
            side = -1;
        } else {
            (ta, ga) = (t, gt);
            if side == 1 {
                gb *= T::lit(0.5);
            }
            side = 1;
        }
    }
    Ok(tb)
}

#[cfg(test)]
mod illinois_tests {
    use super::illinois;

    #[test]
    fn finds_a_root_to_the_tolerance_from_gb_side() {
        let g = |t: f64| Ok::<_, ()>(t * t - 2.0);
        let r = illinois(g, (1.0, -1.0), (2.0, 2.0), 1e-15).unwrap();
        assert!((r - 2f64.sqrt()).abs() <= 4e-15);
        assert!(r * r - 2.0 >= -1e-15);
        // A root at the end of the bracket.
        assert_eq!(
            illinois(g, (0.0, -2.0), (2f64.sqrt(), 0.0), 1e-15),
            Ok(2f64.sqrt())
        );
        // An error from g ends the search.
        assert_eq!(
            illinois(|_| Err::<f64, _>(7), (0.0, -1.0), (1.0, 1.0), 1e-12),
            Err(7)
        );
    }
}
