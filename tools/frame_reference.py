#!/usr/bin/env python3
"""Reference natural frequencies of a 2-D steel moment frame (3 storeys x 2 bays), from
three independent builds of the same Euler-Bernoulli frame model with consistent mass.

The model (SI units; the decimal numbers below are exact):

* Column lines at x = 0, 6, 12 m; levels at y = 0 (base), 3.2, 6.4, 9.6 m.
* Columns (between consecutive levels on each column line): E = 2.0e11 Pa,
  A = 1.2e-2 m^2, I = 2.0e-4 m^4, mass per length 94.2 kg/m.
* Beams (between consecutive column lines at y = 3.2, 6.4, 9.6): E = 2.0e11 Pa,
  A = 8.0e-3 m^2, I = 3.0e-4 m^4, mass per length 1062.8 kg/m.
* Every member is cut into 4 equal elements (3 interior nodes per member, at
  x_i + k (x_j - x_i) / 4, k = 1, 2, 3); member-end nodes are shared (rigid joints).
* The 3 base nodes are fixed in ux, uy, rz; every other DOF is free. No damping.
* Element: the standard 6x6 2-D frame element in local (u1, v1, th1, u2, v2, th2):
  axial EA/L [[1, -1], [-1, 1]]; bending EI/L^3 [[12, 6L, -12, 6L], [6L, 4L^2, -6L, 2L^2],
  [-12, -6L, 12, -6L], [6L, 2L^2, -6L, 4L^2]]; consistent mass: axial m L/6 [[2, 1], [1, 2]],
  bending m L/420 [[156, 22L, 54, -13L], [22L, 4L^2, 13L, -3L^2], [54, 13L, 156, -22L],
  [-13L, -3L^2, -22L, 4L^2]] (m = mass per length); to global by T^T k T with the member
  angle (c = dx/L, s = dy/L; node block [[c, s, 0], [-s, c, 0], [0, 0, 1]]).

Node numbering (it does not change the frequencies): column line c = 0, 1, 2 in turn, its
13 nodes bottom to top (level nodes at positions 0, 4, 8, 12); then the beams floor by floor
(y = 3.2, 6.4, 9.6), bay by bay left to right, each beam's 3 interior nodes left to right.
57 nodes, 60 elements; the free DOFs are (ux, uy, rz) of every node but the 3 base nodes,
in node order: 54 * 3 = 162.

Three builds:

(a) OpenSeesPy: elasticBeamColumn elements with '-cMass', geomTransf Linear, fix(node, 1, 1, 1),
    eigen('-fullGenLapack', 10); omega = sqrt(lambda).
(b) numpy assembly in doubles of the inputs' nearest doubles, scipy.linalg.eigh(K, M). The
    Rayleigh quotients of its vectors with the same double K, M, evaluated in mpmath, are
    recorded too: they separate the double assembly from the double eigensolver's rounding.
(c) the same assembly in mpmath at 40 digits from the exact decimal inputs; M = L L^T
    (mp.cholesky), mp.eigsy(L^-1 K L^-T), the 10 lowest omega to 30 significant digits. Each of
    the 10 is checked by an LDL^T inertia count of K - lambda (1 -+ 1e-32) M (Sylvester), and
    the first-order shift of each lambda when every input is rounded to its double
    (phi^T (dK - lambda dM) phi, phi mass-normalised) is recorded.

Effective modal mass fraction along X (from (c), and from (b) as a check): r = 1 on every
free ux DOF, 0 elsewhere; Gamma_j = phi_j^T M r with phi_j^T M phi_j = 1; fraction
Gamma_j^2 / (r^T M r), where r^T M r is the free-DOF mass along X (the sum over all 162
modes is 1).

Writes tests/data/reference/frame_3x2_modes.json. Run: python3 tools/frame_reference.py
(numpy, scipy, mpmath with gmpy2; openseespy optional).
"""

import json
import os
import sys
import time

import mpmath as mp
import numpy as np
import scipy
import scipy.linalg

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT = os.path.join(ROOT, "tests", "data", "reference", "frame_3x2_modes.json")

# Exact decimal inputs, as strings (mpmath reads them exactly; float() rounds them once).
X_LINES = ["0", "6", "12"]
LEVELS = ["0", "3.2", "6.4", "9.6"]
COLUMN = {"E": "2.0e11", "A": "1.2e-2", "I": "2.0e-4", "mass_per_length": "94.2"}
BEAM = {"E": "2.0e11", "A": "8.0e-3", "I": "3.0e-4", "mass_per_length": "1062.8"}
DIV = 4
N_MODES = 10
DPS = 40
DIGITS = 30


def mesh(num):
    """Nodes (x, y), elements (i, j, section), fixed nodes; `num` converts a decimal string
    (mp.mpf for exact, float for doubles). Interior nodes at xi + k (xj - xi) / DIV in the
    number type's own arithmetic."""
    nodes = []
    level_node = {}  # (column line, level) -> node index
    elements = []
    for c, xs in enumerate(X_LINES):
        x = num(xs)
        for lev in range(len(LEVELS) - 1):
            y0, y1 = num(LEVELS[lev]), num(LEVELS[lev + 1])
            if lev == 0:
                level_node[(c, 0)] = len(nodes)
                nodes.append((x, y0))
            start = level_node[(c, lev)]
            prev = start
            for k in range(1, DIV + 1):
                if k < DIV:
                    y = y0 + k * (y1 - y0) / DIV
                else:
                    y = y1
                idx = len(nodes)
                nodes.append((x, y))
                elements.append((prev, idx, "column"))
                prev = idx
            level_node[(c, lev + 1)] = prev
    for lev in range(1, len(LEVELS)):
        for bay in range(len(X_LINES) - 1):
            a, b = level_node[(bay, lev)], level_node[(bay + 1, lev)]
            (x0, y), (x1, _) = nodes[a], nodes[b]
            prev = a
            for k in range(1, DIV + 1):
                if k < DIV:
                    idx = len(nodes)
                    nodes.append((x0 + k * (x1 - x0) / DIV, y))
                else:
                    idx = b
                elements.append((prev, idx, "beam"))
                prev = idx
    fixed = [level_node[(c, 0)] for c in range(len(X_LINES))]
    return nodes, elements, fixed


def dof_map(n_nodes, fixed):
    """Global DOF 3 node + d -> free index, or None when fixed."""
    index = [None] * (3 * n_nodes)
    n = 0
    for node in range(n_nodes):
        if node in fixed:
            continue
        for d in range(3):
            index[3 * node + d] = n
            n += 1
    return index, n


def element_matrices(xi, yi, xj, yj, E, A, I, m, sqrt, zero, one):
    """Global 6x6 stiffness and consistent mass of one frame element (lists of lists)."""
    dx, dy = xj - xi, yj - yi
    L = sqrt(dx * dx + dy * dy)
    c, s = dx / L, dy / L
    ea = E * A / L
    ei = E * I / (L * L * L)
    k = [[zero] * 6 for _ in range(6)]
    k[0][0] = k[3][3] = ea
    k[0][3] = k[3][0] = -ea
    bend_k = [[12, 6 * L, -12, 6 * L], [6 * L, 4 * L * L, -6 * L, 2 * L * L],
              [-12, -6 * L, 12, -6 * L], [6 * L, 2 * L * L, -6 * L, 4 * L * L]]
    ma = m * L / 6
    mb = m * L / 420
    me = [[zero] * 6 for _ in range(6)]
    me[0][0] = me[3][3] = 2 * ma
    me[0][3] = me[3][0] = ma
    bend_m = [[156, 22 * L, 54, -13 * L], [22 * L, 4 * L * L, 13 * L, -3 * L * L],
              [54, 13 * L, 156, -22 * L], [-13 * L, -3 * L * L, -22 * L, 4 * L * L]]
    bdofs = [1, 2, 4, 5]
    for a in range(4):
        for b in range(4):
            k[bdofs[a]][bdofs[b]] = ei * bend_k[a][b]
            me[bdofs[a]][bdofs[b]] = mb * bend_m[a][b]
    T = [[zero] * 6 for _ in range(6)]
    for o in (0, 3):
        T[o][o] = c
        T[o][o + 1] = s
        T[o + 1][o] = -s
        T[o + 1][o + 1] = c
        T[o + 2][o + 2] = one

    def rotate(loc):  # T^T loc T
        lt = [[sum(loc[p][q] * T[q][b] for q in range(6)) for b in range(6)] for p in range(6)]
        return [[sum(T[p][a] * lt[p][b] for p in range(6)) for b in range(6)] for a in range(6)]

    return rotate(k), rotate(me)


def assemble(num, sqrt):
    """Free-DOF K and M (lists of lists) in the number type of `num`."""
    nodes, elements, fixed = mesh(num)
    index, n = dof_map(len(nodes), fixed)
    zero, one = num("0"), num("1")
    K = [[zero] * n for _ in range(n)]
    M = [[zero] * n for _ in range(n)]
    for i, j, sec in elements:
        p = COLUMN if sec == "column" else BEAM
        (xi, yi), (xj, yj) = nodes[i], nodes[j]
        ke, me = element_matrices(xi, yi, xj, yj, num(p["E"]), num(p["A"]), num(p["I"]),
                                  num(p["mass_per_length"]), sqrt, zero, one)
        g = [3 * i + d for d in range(3)] + [3 * j + d for d in range(3)]
        for a in range(6):
            r = index[g[a]]
            if r is None:
                continue
            for b in range(6):
                q = index[g[b]]
                if q is None:
                    continue
                K[r][q] += ke[a][b]
                M[r][q] += me[a][b]
    ux = [index[3 * v] for v in range(len(nodes)) if index[3 * v] is not None]
    return K, M, n, nodes, elements, fixed, ux


# ---------------------------------------------------------------- (a) OpenSeesPy

def load_opensees():
    """Import openseespy. The Linux wheel's bundled liblapack.so.3 needs libblas.so.3, which
    it ships beside itself in openseespylinux/lib but does not find there (that library has
    no RUNPATH); loading it first with RTLD_GLOBAL satisfies the dependency."""
    import ctypes
    import importlib.util
    try:
        spec = importlib.util.find_spec("openseespylinux")
        if spec is not None and spec.submodule_search_locations:
            blas = os.path.join(list(spec.submodule_search_locations)[0], "lib", "libblas.so.3")
            if os.path.exists(blas):
                ctypes.CDLL(blas, mode=ctypes.RTLD_GLOBAL)
        import openseespy.opensees as ops
        return ops, None
    except Exception as e:  # reported, the other two builds go on
        return None, f"{type(e).__name__}: {e}"


def opensees_omegas(ops):
    nodes, elements, fixed = mesh(float)
    ops.wipe()
    ops.model("basic", "-ndm", 2, "-ndf", 3)
    for v, (x, y) in enumerate(nodes):
        ops.node(v + 1, x, y)
    for v in fixed:
        ops.fix(v + 1, 1, 1, 1)
    ops.geomTransf("Linear", 1)
    for tag, (i, j, sec) in enumerate(elements, start=1):
        p = COLUMN if sec == "column" else BEAM
        ops.element("elasticBeamColumn", tag, i + 1, j + 1, float(p["A"]), float(p["E"]),
                    float(p["I"]), 1, "-mass", float(p["mass_per_length"]), "-cMass")
    lam = ops.eigen("-fullGenLapack", N_MODES)
    ops.wipe()
    return [float(np.sqrt(x)) for x in lam]


# ---------------------------------------------------------------- (b) numpy / scipy

def scipy_modes():
    K, M, n, _, _, _, ux = assemble(float, np.sqrt)
    K, M = np.array(K), np.array(M)
    assert np.array_equal(K, K.T) and np.array_equal(M, M.T)
    w2, phi = scipy.linalg.eigh(K, M)
    r = np.zeros(n)
    r[ux] = 1.0
    gamma = phi.T @ (M @ r)
    frac = gamma ** 2 / (r @ M @ r)
    return np.sqrt(w2[:N_MODES]), frac[:N_MODES], float(frac.sum()), K, M, phi[:, :N_MODES]


def rayleigh_omegas(K, M, phi):
    """omega from the Rayleigh quotient of scipy's vectors with the double matrices, evaluated
    in mpmath: its error is the square of the vectors', so it separates the double assembly's
    own omegas from the dense double eigensolver's rounding."""
    mp.mp.dps = DPS
    Km, Mm = mp.matrix(K.tolist()), mp.matrix(M.tolist())
    out = []
    for j in range(phi.shape[1]):
        v = mp.matrix(phi[:, j].tolist())
        out.append(mp.sqrt((v.T * Km * v)[0] / (v.T * Mm * v)[0]))
    return out


# ---------------------------------------------------------------- (c) mpmath

def ldl_negatives(A):
    """Number of negative pivots of LDL^T (no pivoting) of the symmetric list-of-lists A
    (a copy's lower triangle is overwritten)."""
    n = len(A)
    a = [row[:] for row in A]
    neg = 0
    for k in range(n):
        d = a[k][k]
        if d == 0:
            raise ZeroDivisionError("zero pivot")
        if d < 0:
            neg += 1
        for i in range(k + 1, n):
            f = a[i][k] / d
            if f == 0:
                continue
            ri = a[i]
            for j in range(k + 1, i + 1):
                ajk = a[j][k]
                if ajk:
                    ri[j] -= f * ajk
    return neg


def ldl_count(K, M, lam):
    """Eigenvalues of K x = lambda M x below lam, by Sylvester's inertia of K - lam M."""
    n = len(K)
    A = [[K[i][j] - lam * M[i][j] for j in range(n)] for i in range(n)]
    return ldl_negatives(A)


def mpmath_modes():
    mp.mp.dps = DPS
    K, M, n, _, _, _, ux = assemble(mp.mpf, mp.sqrt)
    Km, Mm = mp.matrix(K), mp.matrix(M)
    L = mp.cholesky(Mm)
    Li = mp.inverse(L)
    A = Li * Km * Li.T
    A = (A + A.T) / 2
    w2, Q = mp.eigsy(A)
    order = sorted(range(n), key=lambda j: w2[j])
    Phi = Li.T * Q
    lams = [w2[j] for j in order[:N_MODES]]
    omegas = [mp.sqrt(x) for x in lams]
    r = mp.matrix(n, 1)
    for i in ux:
        r[i] = 1
    Mr = Mm * r
    total = (r.T * Mr)[0]
    fracs, all_sum = [], mp.mpf(0)
    for rank, j in enumerate(order):
        g = sum(Phi[i, j] * Mr[i] for i in range(n))
        f = g * g / total
        all_sum += f
        if rank < N_MODES:
            fracs.append(f)
    vecs = [[Phi[i, j] for i in range(n)] for j in order[:N_MODES]]
    return K, M, lams, omegas, fracs, all_sum, vecs


def double_input_shift(lams, vecs):
    """First-order relative shift of each lambda when every input (and the interior nodes'
    coordinates) is the double arithmetic's instead of the exact decimal's."""
    Kx, Mx, *_ = assemble(mp.mpf, mp.sqrt)
    Kd, Md, *_ = assemble(float, np.sqrt)
    n = len(Kx)
    out = []
    for lam, v in zip(lams, vecs):
        s = mp.mpf(0)
        for i in range(n):
            if v[i] == 0:
                continue
            acc = mp.mpf(0)
            for j in range(n):
                dk = mp.mpf(Kd[i][j]) - Kx[i][j]
                dm = mp.mpf(Md[i][j]) - Mx[i][j]
                if dk or dm:
                    acc += (dk - lam * dm) * v[j]
            s += v[i] * acc
        out.append(s / lam)
    return out


def main():
    timing = {}
    nodes, elements, fixed = mesh(float)
    n_dof = (len(nodes) - len(fixed)) * 3
    print(f"nodes {len(nodes)}, elements {len(elements)}, fixed {len(fixed)}, free DOF {n_dof}")

    ops, why = load_opensees()
    os_omega, os_version = None, None
    if ops is None:
        print(f"(a) OpenSeesPy unavailable: {why}")
    else:
        t0 = time.time()
        os_omega = opensees_omegas(ops)
        timing["opensees_s"] = time.time() - t0
        os_version = ops.version()
        print(f"(a) OpenSees {os_version}: {timing['opensees_s']:.3f} s")

    t0 = time.time()
    sc_omega, sc_frac, sc_frac_sum, Kd, Md, sc_phi = scipy_modes()
    timing["scipy_s"] = time.time() - t0
    print(f"(b) scipy {scipy.__version__}: {timing['scipy_s']:.3f} s")

    t0, c0 = time.time(), time.process_time()
    K, M, lams, omegas, fracs, frac_sum, vecs = mpmath_modes()
    timing["mpmath_eigsy_s"] = time.time() - t0
    timing["mpmath_eigsy_cpu_s"] = time.process_time() - c0
    print(f"(c) mpmath {mp.__version__} eigsy at {DPS} digits: {timing['mpmath_eigsy_s']:.1f} s wall, "
          f"{timing['mpmath_eigsy_cpu_s']:.1f} s CPU")
    assert len(K) == n_dof

    t0 = time.time()
    delta = mp.mpf("1e-32")
    for k, lam in enumerate(lams):
        below = ldl_count(K, M, lam * (1 - delta))
        above = ldl_count(K, M, lam * (1 + delta))
        assert below == k and above == k + 1, (k, below, above)
    timing["sturm_check_s"] = time.time() - t0
    print(f"(c) inertia check of the 10 lambdas at relative 1e-32: {timing['sturm_check_s']:.1f} s")

    t0 = time.time()
    shift = double_input_shift(lams, vecs)
    timing["double_shift_s"] = time.time() - t0

    ref = [float(w) for w in omegas]

    def maxrel(a, b):
        return max(abs(x - y) / abs(y) for x, y in zip(a, b))

    def maxrel_mp(a):
        return float(max(abs(mp.mpf(x) - w) / w for x, w in zip(a, omegas)))

    rq = rayleigh_omegas(Kd, Md, sc_phi)
    diffs = {"scipy_vs_mpmath": maxrel_mp(sc_omega), "scipy_rayleigh_vs_mpmath": maxrel_mp(rq)}
    if os_omega is not None:
        diffs["opensees_vs_mpmath"] = maxrel_mp(os_omega)
        diffs["opensees_vs_scipy"] = maxrel(os_omega, sc_omega)
    diffs["effective_mass_fraction_abs_scipy_vs_mpmath"] = float(
        max(abs(mp.mpf(x) - f) for x, f in zip(sc_frac, fracs)))
    per_mode = {"scipy_vs_mpmath": [float(abs(mp.mpf(x) - w) / w) for x, w in zip(sc_omega, omegas)]}
    if os_omega is not None:
        per_mode["opensees_vs_mpmath"] = [float(abs(mp.mpf(x) - w) / w)
                                          for x, w in zip(os_omega, omegas)]
    for k, v in diffs.items():
        print(f"max relative difference {k}: {v:.3e}")
    print("omega (rad/s):")
    for w in omegas:
        print("  " + mp.nstr(w, DIGITS))
    print("max first-order relative shift of lambda from double inputs:",
          f"{float(max(abs(s) for s in shift)):.2e}")

    data = {
        "model": {
            "description": "2-D steel moment frame, 3 storeys x 2 bays, Euler-Bernoulli frame "
                           "elements with consistent mass (axial and bending), no damping",
            "units": "SI (m, Pa, m^2, m^4, kg/m); omega in rad/s",
            "column_lines_x_m": X_LINES,
            "levels_y_m": LEVELS,
            "columns": COLUMN,
            "beams": BEAM,
            "elements_per_member": DIV,
            "mesh_rule": "every member (column between consecutive levels on a column line; "
                         "beam between consecutive column lines at y = 3.2, 6.4, 9.6) cut into "
                         "4 equal elements, interior nodes at x_i + k (x_j - x_i)/4, k = 1..3; "
                         "member-end nodes shared (rigid joints)",
            "supports": "the 3 base nodes (y = 0) fixed in ux, uy, rz; every other DOF free",
            "node_numbering": "column lines x = 0, 6, 12 in turn, 13 nodes each bottom to top; "
                              "then beams floor by floor (y = 3.2, 6.4, 9.6), bay by bay left "
                              "to right, 3 interior nodes each left to right; free DOFs "
                              "(ux, uy, rz) per node in node order",
            "element_stiffness_local": "(u1,v1,th1,u2,v2,th2): axial EA/L [[1,-1],[-1,1]]; "
                                       "bending EI/L^3 [[12,6L,-12,6L],[6L,4L^2,-6L,2L^2],"
                                       "[-12,-6L,12,-6L],[6L,2L^2,-6L,4L^2]]",
            "element_mass_local": "axial m L/6 [[2,1],[1,2]]; bending m L/420 [[156,22L,54,-13L],"
                                  "[22L,4L^2,13L,-3L^2],[54,13L,156,-22L],[-13L,-3L^2,-22L,4L^2]]",
            "rotation": "T^T k T, node block [[c,s,0],[-s,c,0],[0,0,1]], c = dx/L, s = dy/L",
            "nodes": len(nodes),
            "elements": len(elements),
            "inputs": "the decimal numbers above are exact for omega_rad_s",
        },
        "dof": n_dof,
        "omega_rad_s": [mp.nstr(w, DIGITS, min_fixed=-1, max_fixed=-1) for w in omegas],
        "opensees_omega": os_omega,
        "scipy_omega": [float(w) for w in sc_omega],
        "scipy_rayleigh_omega": [mp.nstr(w, 20) for w in rq],
        "scipy_rayleigh_note": "sqrt of phi^T K phi / phi^T M phi with scipy's vectors and the "
                               "double-assembled K, M, evaluated at 40 digits",
        "method_c": "eigsy",
        "method_c_detail": f"mpmath {mp.__version__} at mp.dps = {DPS}: M = L L^T (cholesky), "
                           "eigsy(L^-1 K L^-T); each lambda checked by LDL^T inertia of "
                           "K - lambda (1 -+ 1e-32) M",
        "effective_mass_fraction_x": [mp.nstr(f, 20) for f in fracs],
        "effective_mass_fraction_x_source": "(c): Gamma_j^2 / (r^T M r), r = 1 on free ux DOFs, "
                                            "phi_j mass-normalised; sum over all "
                                            f"{n_dof} modes = {mp.nstr(frac_sum, 25)}",
        "double_input_lambda_shift_max_rel": float(max(abs(s) for s in shift)),
        "double_input_note": "first-order relative change of each lambda when every input and "
                             "interior-node coordinate is the double (computed in double "
                             "arithmetic) instead of the exact decimal",
        "max_rel_diff": diffs,
        "rel_diff_per_mode": per_mode,
        "versions": {"opensees": os_version, "numpy": np.__version__, "scipy": scipy.__version__,
                     "mpmath": mp.__version__, "python": sys.version.split()[0]},
        "opensees_unavailable": why,
        "timing_s": {k: round(v, 3) for k, v in timing.items()},
    }
    os.makedirs(os.path.dirname(OUT), exist_ok=True)
    with open(OUT, "w") as f:
        json.dump(data, f, indent=1)
        f.write("\n")
    print(f"wrote {OUT}")


if __name__ == "__main__":
    main()
