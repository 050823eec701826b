#!/usr/bin/env python3
"""Reverse-flow closed forms and quadrature errors for tests/components/reverse_flow_test.cpp.

For a rigid, untwisted rotor with u_T = r + mu sin(psi) (units of Omega R) it
(1) checks each closed form of the test's header against a direct integration
split at the kink u_T = 0 (run with the argument `check`), and (2) applies the
models' rule -- Gauss-Legendre in r on [0, 1], uniform azimuths -- to the exact
integrands, with |.| and sgn smoothed as aero/section.hpp does (band 1e-3),
and prints the relative error of each integral. Pure Python, no packages.
"""
import argparse
import math
def gauss(n):
    xs=[];ws=[]
    for i in range(1,n+1):
        x=math.cos(math.pi*(i-0.25)/(n+0.5))
        for _ in range(100):
            p0,p1=1.0,x
            for k in range(2,n+1):
                p0,p1=p1,((2*k-1)*x*p1-(k-1)*p0)/k
            dp=n*(x*p1-p0)/(x*x-1)
            dx=p1/dp; x-=dx
            if abs(dx)<1e-16: break
        xs.append(x); ws.append(2/((1-x*x)*dp*dp))
    return [(0.5*(x+1),0.5*w) for x,w in zip(xs,ws)]
def sgn(x,e):
    if abs(x)>=e: return 1.0 if x>0 else -1.0
    t=x/e; return 0.5*(3*t-t**3)
def ab(x,e): return x*sgn(x,e)
# closed forms (mu<=1)
def I_T(mu): return 1/3+mu**2/2-4*mu**3/(9*math.pi)   # <∫u|u|>
def I_L(mu): return 0.5+mu**2/4                       # <∫|u|>
def Q_D(mu): return 0.25+mu**2/4-mu**4/32              # <∫ r u|u|>
def Q_T(mu): return 1/3+2*mu**3/(9*math.pi)            # <∫ r|u|>
def Q_L(mu): return 0.5-mu**2/4                        # <∫ r sgn u>
def H_D(mu): return mu/2+mu**3/8                       # <sinψ ∫ u|u|>
def H_T(mu): return mu/2-2*mu**2/(3*math.pi)           # <sinψ ∫ |u|>
def H_L(mu): return mu/2                               # <sinψ ∫ sgn u>
def rule(mu,nr,npsi,eps):
    g=gauss(nr); s=dict(IT=0,IL=0,QD=0,QT=0,QL=0,HD=0,HT=0,HL=0)
    for k in range(npsi):
        psi=2*math.pi*k/npsi; sp=math.sin(psi)
        for r,w in g:
            u=r+mu*sp; a=ab(u,eps); sg=sgn(u,eps)
            s['IT']+=w*u*a; s['IL']+=w*a; s['QD']+=w*r*u*a; s['QT']+=w*r*a; s['QL']+=w*r*sg
            s['HD']+=w*sp*u*a; s['HT']+=w*sp*a; s['HL']+=w*sp*sg
    return {k:v/npsi for k,v in s.items()}
# fine reference by splitting at the kink (verifies closed forms independently)
def ref(mu):
    g=gauss(40); s=dict(IT=0,IL=0,QD=0,QT=0,QL=0,HD=0,HT=0,HL=0)
    # azimuth: integrate analytically in r after splitting; use Gauss pieces in psi on [0,pi],[pi,2pi] split at kink-free
    gp=gauss(40)
    def radial(sp):
        a=-mu*sp; pieces=[(0,1)] if not (0<a<1) else [(0,a),(a,1)]
        out=dict(IT=0,IL=0,QD=0,QT=0,QL=0,HD=0,HT=0,HL=0)
        for lo,hi in pieces:
            for x,w in g:
                r=lo+(hi-lo)*x; ww=w*(hi-lo); u=r+mu*sp; au=abs(u); sg=math.copysign(1,u)
                out['IT']+=ww*u*au; out['IL']+=ww*au; out['QD']+=ww*r*u*au; out['QT']+=ww*r*au; out['QL']+=ww*r*sg
                out['HD']+=ww*sp*u*au; out['HT']+=ww*sp*au; out['HL']+=ww*sp*sg
        return out
    # psi pieces: split at 0, pi/2, pi, 3pi/2 (and where mu|s|=1 for mu>=1 irrelevant at mu<=1)
    for lo,hi in [(0,math.pi/2),(math.pi/2,math.pi),(math.pi,1.5*math.pi),(1.5*math.pi,2*math.pi)]:
        m=64
        for j in range(m):
            a=lo+(hi-lo)*j/m; b=lo+(hi-lo)*(j+1)/m
            for x,w in gp:
                psi=a+(b-a)*x; o=radial(math.sin(psi))
                for k in s: s[k]+=w*(b-a)*o[k]/(2*math.pi)
    return s
ap=argparse.ArgumentParser(description="Reverse-flow quadrature check.")
ap.add_argument("--reference",action="store_true",help="also compare the closed form with the split reference")
args=ap.parse_args()
cf=lambda mu: dict(IT=I_T(mu),IL=I_L(mu),QD=Q_D(mu),QT=Q_T(mu),QL=Q_L(mu),HD=H_D(mu),HT=H_T(mu),HL=H_L(mu))
for mu in (0.4,0.7,1.0):
    c=cf(mu)
    if args.reference:
        rf=ref(mu); print('mu',mu,'closed form vs split reference', {k:'%.1e'%(rf[k]-c[k]) for k in c})
    for nr,npsi in [(64,720),(32,360),(16,180)]:
        q=rule(mu,nr,npsi,1e-3)
        print('mu',mu,nr,npsi,{k:'%.2e'%((q[k]-c[k])/abs(c[k])) for k in c})
