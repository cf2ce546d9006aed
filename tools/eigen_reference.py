#!/usr/bin/env python3
"""References for tests/eigen: the natural frequencies of the chains there, from the
exact f64 inputs, in mpmath (printed as Rust literals).

Graded chains: mpmath.eigsy at 80 digits on T = M^-1/2 K M^-1/2 (tridiagonal,
K = B diag(k) B^T exact in mpf). The 300-DOF uniform chain with one extra spring
between masses 149 and 151: bisection at 60 digits on the inertia of K - lambda M
(banded LDL^T without pivoting, Sylvester's law), for the lowest and highest few.
"""
import random
import mpmath as mp


def graded_chains():
    rnd = random.Random(20240601)
    chains = []
    for n in (8, 10, 12):
        m = [float(10.0 ** rnd.uniform(-3, 3)) for _ in range(n)]
        k = [float(10.0 ** rnd.uniform(-12, 6)) for _ in range(n)]
        # The extremes present in every chain.
        k[rnd.randrange(n)] = 1e-12
        k[rnd.randrange(n)] = 1e6
        chains.append((m, k))
    # A 1e-16 N/m spring beside 1 N/m ones, unit masses.
    k = [1.0] * 9
    k[4] = 1e-16
    chains.append(([1.0] * 9, k))
    # The soft spring at the ground.
    k = [1.0] * 9
    k[0] = 1e-16
    chains.append(([1.0] * 9, k))
    return chains


def chain_omega(m, k):
    n = len(m)
    mp.mp.dps = 80
    M = [mp.mpf(x) for x in m]
    K = [mp.mpf(x) for x in k]
    T = mp.zeros(n, n)
    for i in range(n):
        d = K[i] + (K[i + 1] if i + 1 < n else 0)
        T[i, i] = d / M[i]
        if i + 1 < n:
            T[i, i + 1] = T[i + 1, i] = -K[i + 1] / mp.sqrt(M[i] * M[i + 1])
    ev = mp.eigsy(T, eigvals_only=True)
    return sorted(mp.sqrt(x) for x in ev)


def coupled_chain(n=300, a=149, b=151, extra=0.5):
    """Unit masses, unit links, one extra spring `extra` between masses a and b."""
    mp.mp.dps = 60
    K = [[mp.mpf(0)] * n for _ in range(n)]
    for i in range(n):
        K[i][i] += 1
        if i > 0:
            K[i - 1][i - 1] += 1
            K[i - 1][i] -= 1
            K[i][i - 1] -= 1
    e = mp.mpf(extra)
    K[a][a] += e
    K[b][b] += e
    K[a][b] -= e
    K[b][a] -= e
    return K


def below(K, lam, w=2):
    """The number of eigenvalues of K - lam I below 0 (banded LDL^T, half-band w)."""
    n = len(K)
    A = [row[:] for row in K]
    for i in range(n):
        A[i][i] -= lam
    count = 0
    for j in range(n):
        d = A[j][j]
        if d == 0:
            d = mp.mpf(10) ** (-mp.mp.dps)
        if d < 0:
            count += 1
        for i in range(j + 1, min(n, j + w + 1)):
            f = A[i][j] / d
            for c in range(j + 1, min(n, j + w + 1)):
                A[i][c] -= f * A[j][c]
    return count


def eig_by_bisection(K, idx, lo, hi):
    lo, hi = mp.mpf(lo), mp.mpf(hi)
    while hi - lo > hi * mp.mpf(10) ** (-40):
        mid = (lo + hi) / 2
        if below(K, mid) > idx:
            hi = mid
        else:
            lo = mid
    return (lo + hi) / 2


def main():
    for c, (m, k) in enumerate(graded_chains()):
        w = chain_omega(m, k)
        print(f"// chain {c}")
        print("m:", ", ".join(repr(x) for x in m))
        print("k:", ", ".join(repr(x) for x in k))
        print("w:", ", ".join(mp.nstr(x, 25, min_fixed=1, max_fixed=0) for x in w))
    K = coupled_chain()
    n = len(K)
    out = []
    for j in list(range(8)) + [n - 2, n - 1]:
        lam = eig_by_bisection(K, j, 0, 6)
        out.append(mp.nstr(mp.sqrt(lam), 25, min_fixed=1, max_fixed=0))
    print("coupled300 (j = 0..7, n-2, n-1):", ", ".join(out))


if __name__ == "__main__":
    main()
