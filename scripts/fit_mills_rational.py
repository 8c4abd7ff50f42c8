#!/usr/bin/env python3
"""Fits the rational approximation of the Mills ratio M(x) = Q(x) / phi(x) on [0, 9.5] used by the
batch exact kernel (collision/src/batch_risk_kernel.h): weighted linear least squares of
P(x) - M(x) Q(x) on Chebyshev points, reweighted by 1 / (M Q) (Sanathanan-Koerner iterations), in
40-digit mpmath arithmetic; prints the worst relative error on a 2001-point grid and the
coefficients (lowest degree first). Usage: scripts/fit_mills_rational.py 6 7
"""
import mpmath as mp, sys
mp.mp.dps = 40
X = mp.mpf('9.5')
def M(x): return mp.sqrt(mp.pi/2)*mp.erfc(x/mp.sqrt(2))*mp.exp(x*x/2)
def fit(m, n, N=260, iters=6):
    xs=[X/2*(1-mp.cos(mp.pi*(k+0.5)/N)) for k in range(N)]
    ms=[M(x) for x in xs]
    w=[1/mm for mm in ms]
    for it in range(iters):
        A=mp.matrix(N, m+1+n); b=mp.matrix(N,1)
        for i,(x,mm) in enumerate(zip(xs,ms)):
            for j in range(m+1): A[i,j]=w[i]*x**j
            for j in range(1,n+1): A[i,m+j]=-w[i]*mm*x**j
            b[i]=w[i]*mm
        sol,res=mp.qr_solve(A,b)
        p=[sol[j] for j in range(m+1)]; q=[mp.mpf(1)]+[sol[m+j] for j in range(1,n+1)]
        w=[1/(mm*abs(mp.polyval(q[::-1],x))) for x,mm in zip(xs,ms)]
    # check
    worst=0
    for k in range(2001):
        x=X*k/2000
        r=mp.polyval(p[::-1],x)/mp.polyval(q[::-1],x)
        worst=max(worst,abs(r/M(x)-1))
    return p,q,worst
m=int(sys.argv[1]); n=int(sys.argv[2])
p,q,w=fit(m,n)
print(m,n,mp.nstr(w,3))
print('P', [mp.nstr(c,20) for c in p])
print('Q', [mp.nstr(c,20) for c in q])
# check poles: Q>0 on grid
print('minQ', mp.nstr(min(mp.polyval(q[::-1],X*k/2000) for k in range(2001)),5))
