#!/usr/bin/env python3
"""An independent check of tests/data/reference/cantilever_pulse.json: exact stepping at
30 digits, without the modal decomposition.

The state z = (x, v, s, c) of M x'' + C x' + K x = e_78 F0 s with the sine's exosystem
s' = W c, c' = -W s (s = sin W t, c = cos W t from s(0) = 0, c(0) = 1) is linear and
autonomous on the pulse; after it (x, v) is free. With mpmath's expm at 30 digits:
z(T) = expm(A T) z(0), then steps of expm(B h) to 0.01 s and on every 0.01 s to 0.5 s.
Prints the largest difference from the reference's tip deflection at those 51 times,
relative to the peak. Run after tools/cantilever_pulse_reference.py (its `assemble`).
"""

import json
import os
import sys
import time

import mpmath as mp

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cantilever_pulse_reference as ref  # noqa: E402

mp.mp.dps = 30


def main():
    t0 = time.time()
    data = json.load(open(ref.OUT))
    m, k = ref.assemble()
    n = len(m)
    M, K = mp.matrix(m), mp.matrix(k)
    alpha, beta = mp.mpf(data["alpha"]), mp.mpf(data["beta"])
    Minv = M ** -1
    MK, MC = Minv * K, Minv * (alpha * M + beta * K)
    W = mp.pi / mp.mpf(ref.T_PULSE)
    A = mp.zeros(2 * n + 2, 2 * n + 2)
    for i in range(n):
        A[i, n + i] = 1
        for j in range(n):
            A[n + i, j] = -MK[i, j]
            A[n + i, n + j] = -MC[i, j]
        A[n + i, 2 * n] = Minv[i, ref.TIP] * ref.F0
    A[2 * n, 2 * n + 1] = W
    A[2 * n + 1, 2 * n] = -W
    z = mp.zeros(2 * n + 2, 1)
    z[2 * n + 1] = 1
    zT = mp.expm(A * mp.mpf(ref.T_PULSE)) * z
    print(f"pulse: {time.time() - t0:.0f} s")
    B = A[0:2 * n, 0:2 * n]
    y = zT[0:2 * n, 0]
    first = mp.expm(B * (mp.mpf("0.01") - mp.mpf(ref.T_PULSE)))
    step = mp.expm(B * mp.mpf("0.01"))
    print(f"expm: {time.time() - t0:.0f} s")
    y = first * y
    worst = 0.0
    for j in range(1, 51):
        i = round(j * 0.01 / ref.DT)
        tk = data["times"][i]
        # The grid time is the double i * 1e-4, within an ulp of j/100: correct for the
        # difference with the velocity.
        x = y[ref.TIP] + y[n + ref.TIP] * (mp.mpf(tk) - mp.mpf(j) / 100)
        dev = abs(float(x) - data["tip"][i]) / abs(data["peak"])
        worst = max(worst, dev)
        y = step * y
    print(f"mp expm at 30 digits, 50 times: max |diff| / |peak| = {worst:.2e} ({time.time() - t0:.0f} s)")


if __name__ == "__main__":
    main()
