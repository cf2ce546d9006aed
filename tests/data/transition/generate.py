#!/usr/bin/env python3
"""Reference one-step maps of x' = v, v' = -w^2 x - 2 zeta w v + f(t) over a step h.

For every (zeta, w h, w, hold) the exact map y1 = P y0 + g0 f0 + g1 f1, y = (x, v), with
the input over the step

  zero:      f(t0 + s) = f0                                (g1 = 0)
  first:     f linear from f0 to f1 = f(t0 + h)
  harmonic:  f(t0 + s) = A cos(nu s) + B sin(nu s) through f0 = f(t0) and
             f1 = f(t0 + h) for theta = nu h <= pi/2, or f1 = f(t0 + pi/(2 nu)) above,

computed as the exponential of the augmented (Van Loan) matrix in mpmath at 60 digits,
checked against a second evaluation at 90 digits (the script stops if they differ beyond
1e-40 relative to the entry, or to 1e-20 of the largest entry of its group for an entry
that vanishes in exact arithmetic, such as P22 at zeta = w h = 1, whose value here is
rounding noise of the 90-digit evaluation). Independent of the crate: no series, no squaring of our own.

Output: transition.jsonl, one row per case, every number as a decimal string of 20
significant digits (f64 parses to the nearest double).
"""
import json
import mpmath as mp


def maps(zeta, w, h, hold, nu, dps):
    """The map for the double inputs zeta, w, h, nu, taken exactly."""
    mp.mp.dps = dps
    zeta, w, h, nu = mp.mpf(zeta), mp.mpf(w), mp.mpf(h), mp.mpf(nu)
    a21, a22 = -w * w, -2 * zeta * w
    if hold == "zero":
        z = mp.matrix([[0, 1, 0], [a21, a22, 1], [0, 0, 0]])
        e = mp.expm(z * h)
        p = [e[0, 0], e[0, 1], e[1, 0], e[1, 1]]
        return p, [e[0, 2], e[1, 2]], [mp.mpf(0), mp.mpf(0)]
    if hold == "first":
        # input states (f, f'): columns give Psi = int e^{A s} b ds and
        # J = int e^{A (h - s)} b s ds; f = f0 + (f1 - f0) s / h.
        z = mp.matrix([[0, 1, 0, 0], [a21, a22, 1, 0], [0, 0, 0, 1], [0, 0, 0, 0]])
        e = mp.expm(z * h)
        p = [e[0, 0], e[0, 1], e[1, 0], e[1, 1]]
        psi = [e[0, 2], e[1, 2]]
        j = [e[0, 3] / h, e[1, 3] / h]
        return p, [psi[0] - j[0], psi[1] - j[1]], j
    # harmonic: input states (p, q), p' = nu q, q' = -nu p, f = p:
    # columns C = int e^{A(h-s)} b cos(nu s) ds, S = int e^{A(h-s)} b sin(nu s) ds.
    z = mp.matrix([[0, 1, 0, 0], [a21, a22, 1, 0], [0, 0, 0, nu], [0, 0, -nu, 0]])
    e = mp.expm(z * h)
    p = [e[0, 0], e[0, 1], e[1, 0], e[1, 1]]
    c = [e[0, 2], e[1, 2]]
    s = [e[0, 3], e[1, 3]]
    theta = nu * h
    if theta <= mp.pi / 2:
        # f = f0 cos + Q sin with Q = (f1 - f0 cos theta) / sin theta
        ct, st = mp.cos(theta), mp.sin(theta)
        g1 = [s[0] / st, s[1] / st]
        g0 = [c[0] - s[0] * ct / st, c[1] - s[1] * ct / st]
        return p, g0, g1
    return p, c, s


def main():
    rows = []
    # The inputs are doubles (as the crate sees them): h = (w h) / w and nu = ratio * w
    # rounded in double precision, then taken exactly.
    for w in [1.0, 40.0]:
        for zeta in [0.0, 0.02, 1.0, 5.0]:
            for wh in [1e-6, 0.1, 1.0, 10.0, 100.0]:
                h = wh / w
                for hold, ratio in [("zero", 0.0), ("first", 0.0), ("harmonic", 0.5), ("harmonic", 1.0), ("harmonic", 3.0)]:
                    nu = ratio * w
                    lo = maps(zeta, w, h, hold, nu, 60)
                    hi = maps(zeta, w, h, hold, nu, 90)
                    mp.mp.dps = 90
                    for ga, gb in zip(lo, hi):
                        # Relative to the group's largest entry: an entry that is 0 in
                        # exact arithmetic (P22 at zeta = w h = 1) is rounding noise.
                        top = max(abs(x) for x in gb)
                        for a, b in zip(ga, gb):
                            if abs(a - b) > mp.mpf("1e-40") * max(abs(b), top * mp.mpf("1e-20")):
                                raise SystemExit(f"precision: {zeta} {wh} {w} {hold} {ratio}: {a} vs {b}")
                    p, g0, g1 = hi
                    f = lambda x: mp.nstr(x, 20, min_fixed=1, max_fixed=0)
                    rows.append({
                        "zeta": repr(zeta), "omega": repr(w), "omega_h": repr(wh), "h": repr(h),
                        "hold": hold, "nu": repr(nu), "p": [f(x) for x in p],
                        "g0": [f(x) for x in g0], "g1": [f(x) for x in g1],
                    })
    with open("transition.jsonl", "w") as out:
        for r in rows:
            out.write(json.dumps(r) + "\n")
    print(len(rows), "rows")


if __name__ == "__main__":
    main()
