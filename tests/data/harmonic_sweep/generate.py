#!/usr/bin/env python3
"""Oracle for the textbook/divided-difference switch of HarmonicResponse::at.

m x'' + c x' + k x = F0 cos(w t + phi), x(0) = x0, v(0) = v0, underdamped (0 < zeta < 1).
Every printed input is a double; the outputs are computed from those exact doubles at
60 significant digits from the closed form (partial fractions of the forced response
plus the free response), where cancellation costs nothing, and cross-checked on every
tenth row against mpmath's expm of the 4x4 plant + exosystem matrix (as the reference
data in ../reference/ are made). Each row also holds S_y = sum_p |p dy/dp| over the nine
inputs p (central differences at 60 digits): rounding every input by u moves y by u*S_y.

Run: python3 generate.py > oracle.jsonl   (mpmath 1.3)
"""
import json
import mpmath as mp

mp.mp.dps = 60

ZETAS = [1e-6, 1e-4, 1e-2, 0.1, 0.5, 0.9, 0.99]
RATIOS = [0.1, 0.5, 0.9, 1 - 1e-3, 1 - 1e-6, 1.0, 1 + 1e-6, 1 + 1e-3, 1.1, 2.0, 10.0]
POINTS = 24  # per case, log-uniform from 1e-3 to 3000 periods of the natural frequency


def response(m, c, k, f0, w, phi, x0, v0, t):
    """(x, v, a) at 60 digits."""
    sigma = c / (2 * m)
    wd = mp.sqrt(k / m - sigma**2)
    l1 = mp.mpc(-sigma, wd)
    l2 = mp.mpc(-sigma, -wd)
    a = mp.mpc(0, w)
    d = f0 / m * mp.expj(phi)

    def forced(n):
        # n-th derivative of f[a, l1, l2] (response from rest to d e^{iwt}), by partial fractions
        s = 0
        for z, o1, o2 in ((a, l1, l2), (l1, a, l2), (l2, a, l1)):
            s += z**n * mp.exp(z * t) / ((z - o1) * (z - o2))
        return mp.re(d * s)

    def free(n):
        # free response from (x0, v0): A e^{l1 t} + conj
        amp = (v0 - l2 * x0) / (l1 - l2)
        return mp.re(2 * amp * l1**n * mp.exp(l1 * t))

    return [forced(n) + free(n) for n in range(3)]


def expm_check(m, c, k, f0, w, phi, x0, v0, t):
    M = mp.matrix([[0, 1, 0, 0], [-k / m, -c / m, 1 / m, 0], [0, 0, 0, -w], [0, 0, w, 0]])
    y0 = mp.matrix([x0, v0, f0 * mp.cos(phi), f0 * mp.sin(phi)])
    E = mp.expm(M * t)
    y = E * y0
    acc = E * (M * y0)
    return [y[0], y[1], acc[1]]


def main():
    m, w0 = 1.5, 3.0  # not powers of two: the normalisation is exercised
    k = m * w0 * w0
    f0, phi = 1.7, 0.3
    row_no = 0
    for zi, zeta in enumerate(ZETAS):
        c = 2 * zeta * m * w0
        for ri, r in enumerate(RATIOS):
            w = r * w0
            x0, v0 = ((0.1, -0.2), (0.0, 0.0))[(zi + ri) % 2]
            for j in range(POINTS):
                periods = 10 ** (-3 + (mp.log10(3000) + 3) * mp.mpf(j) / (POINTS - 1))
                t = float(periods * 2 * mp.pi / w0)
                p = [mp.mpf(q) for q in (m, c, k, f0, w, phi, x0, v0, t)]
                y = response(*p)
                sens = [0, 0, 0]
                for i in range(9):
                    if p[i] == 0:
                        continue
                    h = abs(p[i]) * mp.mpf(10) ** -25

                    def at(dv, i=i):
                        q = list(p)
                        q[i] += dv
                        return response(*q)

                    hi, lo = at(h), at(-h)
                    for n in range(3):
                        sens[n] += abs(p[i] * (hi[n] - lo[n]) / (2 * h))
                if row_no % 10 == 0:
                    e = expm_check(*p)
                    scale = max(abs(v) for v in y) + 1
                    assert max(abs(e[n] - y[n]) for n in range(3)) < mp.mpf(10) ** -40 * scale, row_no
                print(json.dumps({
                    "m": m, "c": c, "k": k, "F0": f0, "omega": w, "phi": phi,
                    "x0": x0, "v0": v0, "t": t, "zeta_nom": zeta, "r_nom": r,
                    "x": float(y[0]), "v": float(y[1]), "a": float(y[2]),
                    "S_x": float(sens[0]), "S_v": float(sens[1]), "S_a": float(sens[2]),
                }))
                row_no += 1


if __name__ == "__main__":
    main()
