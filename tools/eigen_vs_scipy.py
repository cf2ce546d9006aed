#!/usr/bin/env python3
"""scipy's timings for the `scale_eigen` bench (benches/scale.rs), on the same matrices.

Run the bench first with VIBRATION_EIGEN_DUMP=1 (it writes target/scale_eigen_{k,m}.f64,
column-major), then this script from the crate's root; single-threaded BLAS, as the
crate runs. Prints the median CPU time of 5 runs of scipy.linalg.eigh(K, M) with and
without vectors, and of eigh_tridiagonal for the bench's 1000-mass chain (unit masses,
1e4 N/m springs; M = I, so its K is the tridiagonal matrix itself).
"""

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import time

import numpy as np
import scipy.linalg as sl


def median(f, runs=5):
    t = []
    for _ in range(runs):
        s = time.process_time()
        f()
        t.append(time.process_time() - s)
    return sorted(t)[runs // 2]


n = 1000
k = np.fromfile("target/scale_eigen_k.f64").reshape((n, n), order="F")
m = np.fromfile("target/scale_eigen_m.f64").reshape((n, n), order="F")
values = median(lambda: sl.eigh(k, m, eigvals_only=True))
vectors = median(lambda: sl.eigh(k, m))
d = np.full(n, 2e4)
d[-1] = 1e4
e = np.full(n - 1, -1e4)
chain = median(lambda: sl.eigh_tridiagonal(d, e, eigvals_only=True))
print(
    f"scipy: n = {n}, random dense K, M: eigh values {values * 1e3:.1f} ms, "
    f"values and vectors {vectors * 1e3:.1f} ms; {n}-mass chain eigh_tridiagonal {chain * 1e3:.1f} ms"
)
