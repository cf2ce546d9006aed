#!/usr/bin/env python3
"""scipy's stiff solvers on the target problem of tests/suite/integrate/stiff.rs, for comparison.

The 80-DOF cantilever under the 1 ms, 500 N half-sine tip pulse (see
tools/cantilever_pulse_reference.py): M, K assembled as `Beam::new` does (checked against
the crate's export `target/stiff/cantilever.json` when it exists: `cargo test --test suite integrate::stiff::export_cantilever_matrices
-- --ignored`), C = alpha M + beta K with the reference's
alpha, beta. As a first-order system y = (x, v), y' = A y + b F(t) with the constant
Jacobian A given to the solver. `solve_ivp` with Radau and BDF at rtol 1e-6, atol 1e-9
(the crate's test's settings), over [0, 1e-3] and [1e-3, 0.5] (the pulse's kinks are step
ends, as the crate's method lands on them) and, for comparison, over [0, 0.5] in one go;
the tip deflection from the dense output on the reference's 0.1 ms grid against the
50-digit reference. Prints one table row per run: steps, nfev, njev, nlu, max error /
peak, CPU time (process time, s).

Run: python3 tools/cantilever_scipy.py (numpy, scipy).
"""

import json
import os
import sys
import time

import numpy as np
from scipy.integrate import solve_ivp

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cantilever_pulse_reference as ref  # noqa: E402


def main():
    data = json.load(open(ref.OUT))
    m, k = ref.assemble()
    if os.path.exists(ref.EXPORT):
        ex = json.load(open(ref.EXPORT))
        same = ex["mass"] == m and ex["stiffness"] == k
        print(f"M, K identical to the crate's export: {same}")
        C_crate = np.array(ex["damping"])
    else:
        C_crate = None
    M, K = np.array(m), np.array(k)
    alpha, beta = data["alpha"], data["beta"]
    C = alpha * M + beta * K
    if C_crate is not None:
        print(f"C vs the crate's: max |diff| / max |C| = {np.abs(C - C_crate).max() / np.abs(C).max():.1e}")
    n = M.shape[0]
    Minv = np.linalg.inv(M)
    A = np.zeros((2 * n, 2 * n))
    A[:n, n:] = np.eye(n)
    A[n:, :n] = -Minv @ K
    A[n:, n:] = -Minv @ C
    b = np.zeros(2 * n)
    b[n:] = Minv[:, ref.TIP]
    W = np.pi / ref.T_PULSE

    def force(t):
        return ref.F0 * np.sin(W * t) if 0.0 < t < ref.T_PULSE else 0.0

    def rhs(t, y):
        return A @ y + b * force(t)

    times = np.array(data["times"])
    tip_ref = np.array(data["tip"])
    peak = abs(data["peak"])
    print("| method | steps | nfev | njev | nlu | max error / peak | CPU s |")
    print("|---|---|---|---|---|---|---|")
    for method in ["Radau", "BDF"]:
        for pieces in ([(0.0, ref.T_PULSE), (ref.T_PULSE, 0.5)], [(0.0, 0.5)]):
            y = np.zeros(2 * n)
            steps = nfev = njev = nlu = 0
            x = np.empty_like(times)
            c0 = time.process_time()
            for (a, bnd) in pieces:
                sol = solve_ivp(rhs, (a, bnd), y, method=method, rtol=1e-6, atol=1e-9,
                                jac=A, dense_output=True)
                assert sol.success, sol.message
                steps += len(sol.t) - 1
                nfev += sol.nfev
                njev += sol.njev
                nlu += sol.nlu
                sel = (times >= a) & (times <= bnd)
                x[sel] = sol.sol(times[sel])[ref.TIP]
                y = sol.y[:, -1]
            cpu = time.process_time() - c0
            err = np.abs(x - tip_ref).max() / peak
            label = f"scipy {method}" + (", pieces at the kinks" if len(pieces) == 2 else ", one piece")
            print(f"| {label} | {steps} | {nfev} | {njev} | {nlu} | {err:.2e} | {cpu:.1f} |")


if __name__ == "__main__":
    main()
