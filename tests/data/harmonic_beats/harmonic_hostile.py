# Beat-node and other hostile points for HarmonicResponse::at, 60 digits (mpmath),
# reusing tests/data/harmonic_sweep/generate.py. Run: python3 harmonic_hostile.py > harmonic_hostile.jsonl
import json, sys, math
import os
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'harmonic_sweep'))
import mpmath as mp
from generate import response
mp.mp.dps = 60
cases = []
# beat nodes, light damping
for zeta in (1e-9, 1e-6):
    for j in (1, 2, 3):
        m, k = 1.0, 1.0
        c = 2*zeta
        w = 1.01
        t = float(200*mp.pi*j)
        cases.append((m, c, k, 1.0, w, 0.0, 0.0, 0.0, t))
# near the boundary, moderate case
m, k, c = 1.5, 13.5, 2*0.01*1.5*3.0
w = 1.1*3.0
sig = c/(2*m); wd = math.sqrt(k/m - sig*sig)
dmin = min(math.hypot(sig, w-wd), math.hypot(sig, w+wd), 2*wd)
frm = 4/dmin
for f in (1-1e-12, 1+1e-12, 0.999, 1.001):
    cases.append((m, c, k, 1.7, w, 0.3, 0.1, -0.2, frm*f))
# huge t
cases.append((1.0, 2e-3, 1.0, 1.0, 1.5, 0.0, 0.0, 0.0, 1e15))
cases.append((1.0, 2e-3, 1.0, 1.0, 1.5, 0.0, 0.0, 0.0, 1e6+0.123))
for p in cases:
    q = [mp.mpf(v) for v in p]
    y = response(*q)
    sens = [0,0,0]
    for i in range(9):
        if q[i] == 0: continue
        h = abs(q[i])*mp.mpf(10)**-25
        def at(dv, i=i):
            r = list(q); r[i] += dv; return response(*r)
        hi, lo = at(h), at(-h)
        for n in range(3):
            sens[n] += abs(q[i]*(hi[n]-lo[n])/(2*h))
    print(json.dumps(dict(zip(["m","c","k","F0","omega","phi","x0","v0","t"], p), x=float(y[0]), v=float(y[1]), a=float(y[2]), S_x=float(sens[0]), S_v=float(sens[1]), S_a=float(sens[2]))))
