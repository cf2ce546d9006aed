"""Reference natural frequencies of tests/suite/modal/eigen/case320.rs (a fixed-free chain,
320 links over 24 decades): each eigenvalue of the tridiagonal M^-1/2 K M^-1/2, from
the exact f64 inputs at 70 digits, by bisection on its logarithm with a Sturm count
(an independent method from the crate's dqds); prints the W array of case320.rs."""
import re, mpmath as mp
s=open('tests/suite/modal/eigen/case320.rs').read()
def arr(name):
    body=re.search(r'pub const %s: &\[f64\] = &\[(.*?)\];'%name, s, re.S).group(1)
    return [float(x) for x in re.findall(r'[-0-9.eE+]+', body)]
m=arr('M'); k=arr('K'); n=len(m); assert len(k)==n, (n,len(k))
mp.mp.dps=70
M=[mp.mpf(x) for x in m]; K=[mp.mpf(x) for x in k]
d=[(K[i]+(K[i+1] if i+1<n else 0))/M[i] for i in range(n)]
o2=[K[i+1]**2/(M[i]*M[i+1]) for i in range(n-1)]  # squared offdiagonal
def count(x):  # eigenvalues < x
    c=0; p=d[0]-x
    if p<0: c+=1
    for i in range(1,n):
        if p==0: p=mp.mpf(10)**-300
        p=d[i]-x-o2[i-1]/p
        if p<0: c+=1
    return c
# bracket
lo=mp.mpf(10)**-80; hi=max(d)*4
res=[]
for j in range(n):
    a,b=mp.log(lo),mp.log(hi)
    for _ in range(200):
        c=(a+b)/2
        if count(mp.exp(c))>j: b=c
        else: a=c
        if b-a < mp.mpf(10)**-30: break
    res.append(mp.sqrt(mp.exp((a+b)/2)))
print("/// The natural frequencies (rad/s), ascending: `tools/case320_reference.py`.")
print("pub const W: &[f64] = &[")
for w in res:
    print("    " + mp.nstr(w, 25, min_fixed=1, max_fixed=0) + ",")
print("];")
