#!/usr/bin/env python3
"""Reference tip displacement of the 80-DOF cantilever under a half-sine tip pulse.

The problem (tests/suite/integrate/stiff.rs builds the same one with the crate):

* `structures::Beam`, `BeamSupport::Cantilever`, 40 Hermite-cubic elements with the
  consistent mass matrix; a steel bar 1 m long with a 20 x 20 mm section:
  EI = 210 GPa * (0.02^4 / 12) m^4 = 2800 N m^2, rho A = 7850 kg/m^3 * 4e-4 m^2 = 3.14 kg/m.
  The DOFs are [w1, th1, w2, th2, ..., w40, th40]; the tip deflection is DOF 78.
* Rayleigh damping C = alpha M + beta K with 1 % on modes 1 and 2:
  alpha = 2 zeta w1 w2 / (w1 + w2), beta = 2 zeta / (w1 + w2).
* f(t) = F(t) e_78 with the half-sine pulse F = 500 sin(pi t / 1e-3) N for 0 <= t <= 1e-3 s,
  0 after; from rest; 0 <= t <= 0.5 s.

Method (independent of the crate's integrators): modal superposition in closed form at
50 significant digits with mpmath.

1. M and K are assembled in IEEE double arithmetic in the same operations, in the same
   order, as `Beam::new` (so they are the crate's matrices bit for bit; checked against
   an export from the crate when `target/stiff/cantilever.json` exists). From there on
   every value is a 50-digit mpmath number and the doubles are exact inputs.
2. K phi = w^2 M phi: M = L L^T (mp.cholesky), mp.eigsy(L^-1 K L^-T), phi = L^-T Q
   (mass-normalised). alpha and beta are fitted at 50 digits and rounded to doubles; the
   reference is exact for those two doubles (the test uses them): zeta_j = alpha/(2 w_j) +
   beta w_j / 2 exactly, since C is then exactly alpha M + beta K.
3. Each modal equation q'' + 2 zeta w q' + w^2 q = phi_j[78] F(t) from rest is solved in
   closed form: on the pulse, the particular solution Im(e^{i W t} / (w^2 - W^2 + 2 i zeta w W))
   (W = pi/T) plus the two exponentials e^{r t}, r = -zeta w +- w sqrt(zeta^2 - 1) (complex
   sqrt: under- and overdamped modes alike; no mode is within 1e-3 of critical), fitted to
   rest; after it, the two exponentials from the state at T.
4. x_78(t) = sum_j phi_j[78] q_j(t) on the grid t_k = k * 1e-4 (the double k*1e-4), k = 0..5000,
   rounded to double. The peak |x_78| is located by mp.findroot on the velocity.

Check: double-precision exact stepping on the grid (scipy.linalg.expm over 0.1 ms of the
162-state system with the sine's two-state exosystem on the pulse, of the 160-state one
after it); the largest difference relative to the peak is printed and stored
(`check_stepping`: the doubles' propagation error over 5000 steps). A 30-digit check
without the modal decomposition: tools/cantilever_pulse_check.py.

Writes tests/data/reference/cantilever_pulse.json. Run: python3 tools/cantilever_pulse_reference.py
(some minutes; mpmath, gmpy2 for speed, numpy, scipy).
"""

import json
import os
import sys
import time

import mpmath as mp

mp.mp.dps = 50

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT = os.path.join(ROOT, "tests", "data", "reference", "cantilever_pulse.json")
EXPORT = os.path.join(ROOT, "target", "stiff", "cantilever.json")

LENGTH, EI, RHO_A, ELEMENTS = 1.0, 2800.0, 3.14, 40
ZETA = mp.mpf("0.01")
F0, T_PULSE = 500.0, 1e-3
DT, N_OUT = 1e-4, 5000
TIP = 2 * (ELEMENTS - 1)


def assemble():
    """M, K as `Beam::new` forms them, in doubles, in the same order of operations."""
    n = 2 * ELEMENTS
    l = LENGTH / float(ELEMENTS)
    kf = EI / (l * l * l)
    mf = RHO_A * l / 420.0
    ke = [[12.0, 6.0, -12.0, 6.0], [6.0, 4.0, -6.0, 2.0], [-12.0, -6.0, 12.0, -6.0], [6.0, 2.0, -6.0, 4.0]]
    me = [[156.0, 22.0, 54.0, -13.0], [22.0, 4.0, 13.0, -3.0], [54.0, 13.0, 156.0, -22.0], [-13.0, -3.0, -22.0, 4.0]]

    def lp(a, b):
        p = (a % 2) + (b % 2)
        return 1.0 if p == 0 else (l if p == 1 else l * l)

    def index(g):  # cantilever: node 0 (globals 0 and 1) clamped
        return None if g < 2 else g - 2

    k = [[0.0] * n for _ in range(n)]
    m = [[0.0] * n for _ in range(n)]
    for e in range(ELEMENTS):
        dofs = [2 * e, 2 * e + 1, 2 * e + 2, 2 * e + 3]
        for a in range(4):
            i = index(dofs[a])
            if i is None:
                continue
            for b in range(4):
                j = index(dofs[b])
                if j is None:
                    continue
                k[i][j] += kf * ke[a][b] * lp(a, b)
                m[i][j] += mf * me[a][b] * lp(a, b)
    return m, k


def modes(m, k):
    n = len(m)
    M = mp.matrix(m)
    K = mp.matrix(k)
    L = mp.cholesky(M)
    Li = L ** -1
    A = Li * K * Li.T
    A = (A + A.T) / 2
    w2, Q = mp.eigsy(A)
    order = sorted(range(n), key=lambda j: w2[j])
    Phi = Li.T * Q
    omegas = [mp.sqrt(w2[j]) for j in order]
    tips = [Phi[TIP, j] for j in order]
    return omegas, tips


def modal_response(omega, zeta, p):
    """q(t) of q'' + 2 zeta omega q' + omega^2 q = p sin(W t) on [0, T], free after; rest."""
    W = mp.pi / mp.mpf(T_PULSE)
    T = mp.mpf(T_PULSE)
    c = 2 * zeta * omega
    H = p / (omega ** 2 - W ** 2 + 1j * c * W)
    s = mp.sqrt(mp.mpc(zeta ** 2 - 1))
    r1, r2 = -zeta * omega + omega * s, -zeta * omega - omega * s
    assert abs(r1 - r2) > mp.mpf("1e-3") * abs(r1), "near-critical mode"

    def fit(u0, u1):
        return (u1 - r2 * u0) / (r1 - r2), (r1 * u0 - u1) / (r1 - r2)

    # Rest at 0: the homogeneous part cancels the particular one's state.
    qp0, qp1 = mp.im(H), mp.im(1j * W * H)
    a1, b1 = fit(-qp0, -qp1)

    def on_pulse(t):
        e = mp.expj(W * t)
        x = mp.im(H * e) + mp.re(a1 * mp.exp(r1 * t) + b1 * mp.exp(r2 * t))
        v = mp.im(1j * W * H * e) + mp.re(a1 * r1 * mp.exp(r1 * t) + b1 * r2 * mp.exp(r2 * t))
        return x, v

    xT, vT = on_pulse(T)
    a2, b2 = fit(xT, vT)

    def q(t):
        if t <= T:
            return on_pulse(t)
        u = t - T
        e1, e2 = mp.exp(r1 * u), mp.exp(r2 * u)
        return mp.re(a2 * e1 + b2 * e2), mp.re(a2 * r1 * e1 + b2 * r2 * e2)

    return q


def stepping_check(m, k, alpha, beta):
    """Double-precision exact stepping of the same problem on the output grid: the state
    with the sine's exosystem propagated by expm of the 162-state matrix over 0.1 ms on the
    pulse (ten steps), then by expm of the 160-state one; the tip at every grid time."""
    import numpy as np
    from scipy.linalg import expm, solve

    M, K = np.array(m), np.array(k)
    C = alpha * M + beta * K
    n = M.shape[0]
    W = np.pi / T_PULSE
    A = np.zeros((2 * n + 2, 2 * n + 2))
    A[:n, n:2 * n] = np.eye(n)
    A[n:2 * n, :n] = -solve(M, K)
    A[n:2 * n, n:2 * n] = -solve(M, C)
    e = np.zeros(n)
    e[TIP] = F0
    A[n:2 * n, 2 * n] = solve(M, e)  # force = F0 * s
    A[2 * n, 2 * n + 1] = W  # s' = W c
    A[2 * n + 1, 2 * n] = -W  # c' = -W s
    z = np.zeros(2 * n + 2)
    z[2 * n + 1] = 1.0  # s(0) = 0, c(0) = 1
    pulse_steps = round(T_PULSE / DT)
    P = expm(A * DT)
    out = [z[TIP]]
    for _ in range(pulse_steps):
        z = P @ z
        out.append(z[TIP])
    Q = expm(A[:2 * n, :2 * n] * DT)
    y = z[:2 * n]
    for _ in range(pulse_steps, N_OUT):
        y = Q @ y
        out.append(y[TIP])
    return out


def main():
    t0 = time.time()
    m, k = assemble()
    if os.path.exists(EXPORT):
        ex = json.load(open(EXPORT))
        same = ex["mass"] == m and ex["stiffness"] == k
        print(f"crate export {EXPORT}: M, K identical bit for bit: {same}")
        if not same:
            sys.exit("the assembled matrices differ from the crate's")
    omegas, tips = modes(m, k)
    w1, w2 = omegas[0], omegas[1]
    alpha = float(2 * ZETA * w1 * w2 / (w1 + w2))
    beta = float(2 * ZETA / (w1 + w2))
    A, B = mp.mpf(alpha), mp.mpf(beta)
    zetas = [A / (2 * w) + B * w / 2 for w in omegas]
    print(f"modes: {time.time() - t0:.1f} s; w1..w4 = {[mp.nstr(w, 17) for w in omegas[:4]]}")
    print(f"w_max = {mp.nstr(omegas[-1], 6)}, zeta range {mp.nstr(min(zetas), 4)} .. {mp.nstr(max(zetas), 4)}")
    qs = [modal_response(w, z, p * F0) for w, z, p in zip(omegas, zetas, tips)]

    def tip(t):
        x = v = mp.mpf(0)
        for p, q in zip(tips, qs):
            xq, vq = q(t)
            x += p * xq
            v += p * vq
        return x, v

    times = [kk * DT for kk in range(N_OUT + 1)]
    xs = []
    for t in times:
        xs.append(tip(mp.mpf(t))[0])
    print(f"grid: {time.time() - t0:.1f} s")
    i = max(range(len(xs)), key=lambda j: abs(xs[j]))
    tp = mp.findroot(lambda t: tip(t)[1], (mp.mpf(times[i - 1]), mp.mpf(times[i + 1])), solver="anderson")
    xp = tip(tp)[0]
    print(f"peak {mp.nstr(xp, 17)} m at t = {mp.nstr(tp, 17)} s (grid max {mp.nstr(xs[i], 10)} at {times[i]})")
    chk = stepping_check(m, k, alpha, beta)
    dev = max(abs(float(x) - c) for x, c in zip(xs, chk)) / abs(float(xp))
    print(f"double-precision exact stepping: max |diff| / |peak| = {dev:.2e}")
    data = {
        "description": "Tip deflection (DOF 78, m) of the 40-element Hermite cantilever "
        "(L = 1 m, EI = 2800 N m^2, rho A = 3.14 kg/m; Rayleigh damping alpha M + beta K, "
        "1 % on modes 1 and 2) under a 500 N, 1 ms half-sine pulse at the tip from rest; "
        "modal superposition in closed form at 50 digits (tools/cantilever_pulse_reference.py)",
        "length": LENGTH,
        "flexural_rigidity": EI,
        "mass_per_length": RHO_A,
        "elements": ELEMENTS,
        "tip_dof": TIP,
        "zeta": 0.01,
        "alpha": alpha,
        "beta": beta,
        "amplitude": F0,
        "duration": T_PULSE,
        "omega": [float(w) for w in omegas[:4]],
        "omega_max": float(omegas[-1]),
        "peak": float(xp),
        "peak_time": float(tp),
        "dt": DT,
        "times": times,
        "tip": [float(x) for x in xs],
        "check_stepping": dev,
    }
    with open(OUT, "w") as f:
        json.dump(data, f, separators=(",", ":"))
        f.write("\n")
    print(f"wrote {OUT} in {time.time() - t0:.1f} s")


if __name__ == "__main__":
    main()
