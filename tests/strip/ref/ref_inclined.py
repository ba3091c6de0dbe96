#!/usr/bin/env python3

# Copyright 2026 The adhcoef authors.
#
# This file is part of adhcoef.
#
# adhcoef is free software: you can redistribute it and/or modify it
# under the terms of the GNU Lesser General Public License as published
# by the Free Software Foundation; either version 3 of the License, or
# (at your option) any later version.
#
# adhcoef is distributed in the hope that it will be useful, but WITHOUT
# ANY WARRANTY; without even the implied warranty of MERCHANTABILITY or
# FITNESS FOR A PARTICULAR PURPOSE.  See the GNU Lesser General Public
# License for more details.
#
# You should have received a copy of the GNU Lesser General Public
# License, and of the GNU General Public License it extends, along with
# adhcoef (COPYING.LESSER and COPYING).  If not, see
# <https://www.gnu.org/licenses/>.

"""ref_inclined.py -- independent reference values for the inclined load
P_1 = L P_2 on the stick (adhesive) parabolic punch: the half-plane (self-
similar, mu = 0) and model (1.4) of the thick strip.

    nice python3 ref_inclined.py > ref_inclined.txt     (one core, about 16
                                                        minutes; run time at the
                                                        end of the output)

Python 3 + mpmath only (inclinedlib.py, approachlib.py, refsolver.py next to
this file).  Nothing of adhcoef is imported, linked, run or read.

Conventions: plane strain, m = pi E/(2(1 - nu^2)), kappa = 3 - 4 nu, tau =
ln(kappa)/pi, T = ch(pi tau/2), chi, mu = chi c_12/h; q = q_1 + i q_2, P = P_1
+ i P_2 = int q, (1.4) in complex form
    m(v' + i u') + mu P = S[q] := -pi chi q + i PV int q(xi)/(xi - x) dxi.
Contact [-a, b] (a the time parameter, both ends move), punch g = x^2/(2R)
translating without rotation, full stick, proportional loading P_1 = L P_2.
G = P_2/(m a^2/(2R)), beta = b/a, eta = a/h.

Derivation (the increments).  With Phi(z) = (1/2 pi i) int q/(xi - z),
S[q] = -pi[(1 + chi)Phi+ + (1 - chi)Phi-]; the canonical function of the
homogeneous problem is X(z) = (z - b)^(-1/2 + i tau/2)(z + a)^(-1/2 - i tau/2)
(X+/X- = -1/kappa, kappa = e^{pi tau}), X ~ 1/zeta - i tau l/zeta^2, zeta =
z - x_c, l = (a + b)/2, x_c = (b - a)/2.  For q = (T/pi) W p, W = (x + a)^(-1/2
- i tau/2)(b - x)^(-1/2 + i tau/2) (= -X-/(i e^{pi tau/2}) on the contact),
Phi = (i/2pi)[p X - Pi], Pi the polynomial part of p X at infinity, so S[q] =
i Pi on the contact and m(v' + i u') = -2 pi Phi - mu P outside.  The stick
increment carries dP = dP_2 (L + i) and keeps u', v' on the current contact
(S[dq] = mu dP there):
    dq = dP (T/pi) W [1 + mu tau l - i mu (x - x_c)]   (int = dP: int x W ...
         = x_c pi/T - i tau l pi/T),
    outside: m(dv' + i du') = (1 - i L) dP_2 X(x) [1 + mu tau l - i mu (x - x_c)],
X continued as the analytic function: X < 0 left of -a.  A point is stuck from
the time it enters, so v' there stays g' = x/R; the slope condition at each
entering end (the Re parts; the Im parts are the frozen phi' there) gives
    m b/R  = Re int_0^a w(a') (1 - iL) X(b; a') [1 + mu tau l' - i mu(b - x_c')] da',
   -m a/R  = Re int_0^a w(a') (1 - iL) X(-a; a') [1 + mu tau l' - i mu(-a - x_c')] da',
w = dP_2/da', two real first-kind Volterra equations of Abel type (kernel
~ (b(a) - b(a'))^(-1/2), (a - a')^(-1/2)) for w and b.  P_2 = int w.

(a) Half-plane.  mu = 0: b = beta a, w = (m a'/R) G (self-similar); with a' = a s,
X(b; as) = a^-1 beta^-1/2+i tau/2 (1 - s)^(-1/2 + i tau/2)(beta + s)^(-1/2 - i tau/2)
... and Euler's integral int_0^1 t^{b-1}(1-t)^{c-b-1}(1-zt)^{-a} = B(b, c-b) 2F1(a, b; c; z):
    beta Re[(1 - iL) I_L] = Re[(1 - iL) I_R],   G_hp = 1/Re[(1 - iL) I_L],
    I_L = B(2, 1/2 - i tau/2) 2F1(1/2 - i tau/2, 2; 5/2 - i tau/2; -beta),
    I_R = beta^-1 B(2, 1/2 + i tau/2) 2F1(1/2 + i tau/2, 2; 5/2 + i tau/2; -1/beta)
(MATH.md's equation, re-derived); the frozen slopes are phi' = k_+ x/R (x > 0),
k_- x/R (x < 0), k_+ = G Im[(1 - iL) I_R]/beta, k_- = G Im[(1 - iL) I_L].
At L = 0, beta = 1 and Re I_L(1) = delta_1 (x = th t); at tau = 0, I_L(1) =
conj I_R(1) is real.  Mirror x -> -x (q_1 -> -q_1, u -> -u): the (L, a, b)
state is the (-L, a' = b, b' = a) state, so beta(-L) = 1/beta(L) and
G(-L) = G(L)/beta(L)^2.
Second method (independent of the increments): the final state only.  By
self-similarity phi' = k(x) x/R with k = k_+, k_-; the bounded solution of
S[q] = f~ = m(g' + i phi') exists iff int f~ K = 0, K = (b - t)^(-1/2 - i tau/2)
(t + a)^(-1/2 + i tau/2) (the paper's (2.7), 1/Z), and its resultant is
P = (i T/pi) int t f~(t) K(t) dt (from Phi = (Y/2 pi i) int g/(t - z), Y =
(z - b)^(1/2 + i tau/2)(z + a)^(1/2 - i tau/2), g = -f~/(pi(1 + chi) Y+),
expanded at infinity).  (2.7) is linear in k_+, k_-; P_1 = L P_2 fixes beta.
Integrals by tanh-sinh with exact distances to the ends.  A third check: the
strip solver below with mu = 0.

(b) Model (1.4).  b(a')/a = s beta(s), w = (m a/R) s V(s), s = a'/a in [0, 1];
beta(s) and V(s) are smooth (power series in mu a' at s = 0, the half-plane
values at s = 0).  Both in shifted Chebyshev polynomials, N terms each,
collocation of (R) and (L) at the N roots of T_N(2s - 1); the singular
kernels are integrated by tanh-sinh in sigma = a'/a_i with exact 1 - sigma and
the divided difference (b(s_i) - b(s))/(s_i - s) from the Chebyshev divided-
difference recurrence (no cancellation).  Newton with an analytic binary64
Jacobian (then chord steps at the working precision).  Nothing of the
series of the paper, no gamma_n, delta_n.
Mirror for the strip: (L, a, h) -> (-L, a' = b, h): if (L, eta) gives r = b/a
and G, then (-L, eta' = r eta) gives b'/a' = 1/r and G' = G/r^2 (checked).

Resolutions (strip): A = mp.dps 40, N = 24, tanh-sinh step 1/16; B = mp.dps
50, N = 32, step 1/24 (tmax so that the (1 - sigma)^(-1/2) tail is below
10^-dps).  value = B, digits = agreement of A and B minus 2.  Half-plane:
method 1 (hypergeometric, mp.dps 60, on the branch continuous from beta(0) =
1) printed; digits = agreement with method 2 (mp.dps 50, step 1/64) minus 2,
cap 45.  At tau = 0 (nu = 1/2, a check only) the 2x2 system of method 2 for
k_+- is singular (Re of (2.7) does not contain k_+-); there k_+- come from
Im (2.7) and P_1 = L P_2, beta from Re (2.7).

(c) The range of L.  The beta equation is linear in L, L(beta) = (Re I_R -
beta Re I_L)/(beta Im I_L - Im I_R); the branch from beta(0) = 1 ends in a fold
dL/dbeta = 0 at L_max: no self-similar solution of the branch for |L| >
L_max (mirror for L < 0).  The model (1.4) reduces to the half-plane as
a' -> 0, so its solution cannot exist beyond L_max either.  The pressure
q_2 of the traction rebuilt from the increments (Solution.q) is sampled on
[-a(1 - 1e-3), b(1 - 1e-3)] (uniform points and log-spaced points near the
ends) for a ladder of L and the first L with q_2 < 0 there is bisected; the
outermost sign change of q_2 near each end is located and compared with
the end asymptotics q ~ C (L + i)/(1/2 + i tau/2) (b - x)^(1/2 + i tau/2).

Output is written progressively (flushed after every case).
"""
import sys
import time
import os
sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from refsolver import (set_precision, material, Disc, agree_digits, fmt, frac,  # noqa: E402
                       q2mpf, cheb_deriv_eval)
from inclinedlib import (hp_hyp, hp_static, hp_branch, hp_fold, hp_L_of_beta,  # noqa: E402
                         Inclined, Solution)
from approachlib import ts_rule  # noqa: E402
from mpmath import (mp, mpf, mpc, nstr, asinh, pi, fabs, log, exp, atan2)  # noqa: E402

T0 = time.time()
NUS = ['1/3', '0']
LS_HP = ['-3/10', '-1/10', '0', '1/10', '3/10', '1']
ETAS = ['1/10', '1/4']
LS = ['-3/10', '-1/10', '0', '1/10', '3/10']
# strip resolutions per nu (the Chebyshev series of V, beta converge more slowly at nu = 0)
RESN = {'1/3': {'A': dict(dps=40, N=24, h=mpf(1) / 16), 'B': dict(dps=50, N=32, h=mpf(1) / 24)},
        '0': {'A': dict(dps=40, N=32, h=mpf(1) / 16), 'B': dict(dps=50, N=40, h=mpf(1) / 20)}}
HP_DPS = (60, 50)            # method 1, method 2
HP_STEP = 64                 # method 2: tanh-sinh step 1/64
SYM = dict(dps=55, N=56, h=56)   # refsolver's symmetric solver for L = 0
SCAN = dict(dps=20, N=20, h=mpf(1) / 10)
LADDER = ['1/2', '1', '3/2', '2', '5/2', '3', '5', '10']
NEAR_FOLD = ['51/20', '129/50']   # 2.55, 2.58 (strip ladder only)
WIN = mpf(10) ** -3
QUICK = bool(os.environ.get('REF_QUICK'))
if QUICK:                    # a fast smoke test, not the reference
    RESN = {k: {'A': dict(dps=20, N=10, h=mpf(1) / 8), 'B': dict(dps=24, N=12, h=mpf(1) / 10)}
            for k in NUS}
    HP_DPS = (30, 26)
    HP_STEP = 24
    SYM = dict(dps=24, N=16, h=16)
    SCAN = dict(dps=15, N=12, h=mpf(1) / 8)
    LS = ['-1/10', '0', '1/10']
    ETAS = ['1/4']
    LADDER = ['1/2', '1', '2', '3']
    NEAR_FOLD = []

timing = {}


def P(*a):
    print(*a, flush=True)


def fr(s):
    return q2mpf(frac(s))


_MAT = {}


def mat_of(nus):
    key = (nus, mp.prec)
    if key not in _MAT:
        _MAT[key] = material(fr(nus))
    return _MAT[key]


def tmax_for(dps):
    return asinh(mpf(3) / 2 * dps) + mpf(1) / 4


def line(key, v, d):
    P('%s %s %d' % (key, fmt(v, max(d, 1)), d))


def elapsed():
    return time.time() - T0


P('# ref_inclined.txt -- reference values for adhcoef (tests/strip/ref): the inclined load')
P('# P_1 = L P_2 on the stick (adhesive) parabolic punch, half-plane and model (1.4).')
P('# Computed by ref_inclined.py with Python 3 + mpmath (inclinedlib.py, approachlib.py,')
P('# refsolver.py), independently of adhcoef: no adhcoef code, library, CLI or output was')
P('# used or read; no gamma_n, delta_n, no power series of the paper.')
if QUICK:
    P('# *** REF_QUICK smoke test: low resolutions, NOT reference values ***')
P('#')
P('# Format: key value digits, one case per line; "digits" = significant digits of value')
P('# confirmed by two independent computations (agreement minus a margin of 2, cap 45);')
P('# value is printed with exactly that many significant digits.')
P('#')
P('# Definitions: plane strain, m = pi E/(2(1 - nu^2)), kappa = 3 - 4 nu, tau = ln(kappa)/pi;')
P('# contact [-a, b], a the time parameter (the left end), b = b(a); proportional loading')
P('# P_1 = L P_2, P_1 = int q_1 (shear, +x), P_2 = int q_2 > 0; full stick, the punch')
P('# g = x^2/(2R) translates, no rotation.  L, nu, eta are exact rationals.')
P('#   halfplane nu=N L=L beta|G|k_plus|k_minus: beta = b/a, G = P_2/(m a^2/(2R)) (mu = 0,')
P('#     self-similar); the frozen tangential slope phi\'(x) = u\' = k_+ x/R for x > 0 and')
P('#     k_- x/R for x < 0 (k_plus, k_minus).')
P('#   strip nu=N eta=E L=L b/a|G: model (1.4), mu = chi c_12/h, chi = (kappa - 1)/(kappa + 1),')
P('#     chi c_12 = -int_0^oo (kappa^2 - 1 + 4 s^2)/D ds (refsolver.material), eta = a/h with a')
P('#     the LEFT end; b/a and G = P_2/(m a^2/(2R)) at that a.')
P('#')
P('# Methods (derivations at the top of ref_inclined.py):')
P('#   increments: each is the stick flat punch on the current [-a, b] with dP = dP_2(L + i),')
P('#   dq = dP (T/pi) W [1 + mu tau l - i mu (x - x_c)], W = (x + a)^(-1/2 - i tau/2)(b - x)^(-1/2 +')
P('#   i tau/2); outside m(dv\' + i du\') = (1 - iL) dP_2 X(x)[1 + mu tau l - i mu(x - x_c)]; the')
P('#   Re slope conditions at the two entering ends are two Abel-type Volterra equations.')
P('#   half-plane method 1: beta Re[(1 - iL) I_L] = Re[(1 - iL) I_R], G = 1/Re[(1 - iL) I_L], I_L,')
P('#   I_R Euler integrals = 2F1 (mpmath hyp2f1, findroot on the branch continuous from')
P('#   beta(0) = 1), mp.dps %d.  Method 2: the final state alone: phi\' = k_+- x/R, the' % HP_DPS[0])
P('#   solvability condition (2.7) and the resultant P = (i T/pi) int t f~ K of the bounded')
P('#   solution, tanh-sinh (step 1/%d) with exact end distances, mp.dps %d.' % (HP_STEP, HP_DPS[1]))
P('#   value = method 1; digits = agreement of the two methods minus 2 (cap 45).')
P('#   strip: V = w/(m s a/R) and beta = b/a as functions of s = a\'/a in shifted Chebyshev')
P('#   polynomials (N terms each), collocation of the two end equations at the roots of T_N,')
P('#   tanh-sinh in the singular kernels with exact end distances and divided differences,')
P('#   Newton (binary64 analytic Jacobian, then chord steps at the working precision).')
for nus in NUS:
    RES = RESN[nus]
    P('#   nu=%s: resolution A: mp.dps %d, N = %d, step 1/%d; B: mp.dps %d, N = %d, step 1/%d' % (
        nus, RES['A']['dps'], RES['A']['N'], int(round(float(1 / RES['A']['h']))), RES['B']['dps'], RES['B']['N'],
        int(round(float(1 / RES['B']['h'])))))
P('#   (tmax: the end tail below 10^-dps).  value = B; digits = agreement of A and B minus 2')
P('#   (cap 45).  At nu = 0 the Chebyshev coefficients decay more slowly (nu=0 eta=1/4 L=-3/10:')
P('#   N = 24 is off by 6e-23, N = 32 by 4e-29 against N = 40), hence the larger N there.')
P('#')
P('# Mirror symmetry x -> -x: (L, a, b) is the (-L, a\' = b, b\' = a) state of the same punch,')
P('# so half-plane beta(-L) = 1/beta(L), G(-L) = G(L)/beta(L)^2, k_+(-L) = -k_-(L); strip (h')
P('# fixed): if (L, eta) gives r = b/a and G, then (-L, eta\' = r eta) gives b\'/a\' = 1/r and')
P('# G\' = G/r^2.  The strip keys at L < 0 are at the same eta = a/h as those at -L, so they')
P('# are NOT simply the mirror images of the L > 0 keys.')
P('#')

# ========================================================= (a) half-plane
t1 = time.time()
P('# ---- (a) half-plane (mu = 0)')
HP = {}
MAT = {}
for nus in NUS + ['1/2']:
    for prec in HP_DPS:
        mp.dps = prec
        mat = material(fr(nus))
        MAT[(nus, prec)] = mat
        Ls_list = LS_HP if nus != '1/2' else ['3/10', '1']
        for Ls in Ls_list:
            r = hp_branch(mat['tau'], fr(Ls))
            HP[(nus, Ls, prec)] = r
            if prec == HP_DPS[1]:
                HP[(nus, Ls, 'static')] = hp_static(mat['tau'], fr(Ls), r['beta'],
                                                    h=mpf(1) / HP_STEP, tmax=tmax_for(prec))
mp.dps = HP_DPS[0]
for nus in NUS:
    mat = MAT[(nus, HP_DPS[0])]
    for Ls in LS_HP:
        r = HP[(nus, Ls, HP_DPS[0])]
        r2 = HP[(nus, Ls, 'static')]
        for q, kk in (('beta', 'beta'), ('G', 'G'), ('k_plus', 'kp'), ('k_minus', 'km')):
            line('halfplane nu=%s L=%s %s' % (nus, Ls, q), r[kk], agree_digits(r[kk], r2[kk], cap=45))
        P('#   check nu=%s L=%s: method 2 - method 1: beta %s, G %s, k_+ %s, k_- %s; method 2: '
          '|(2.7)| = %s, P_1 - L P_2 = %s; method 1: residual %s' % (
              nus, Ls, nstr(r2['beta'] - r['beta'], 3), nstr(r2['G'] - r['G'], 3),
              nstr(r2['kp'] - r['kp'], 3), nstr(r2['km'] - r['km'], 3), nstr(r2['cond'], 3),
              nstr(r2['P1_LP2'], 3), nstr(r['resid'], 3)))
    for Ls, Ms in (('1/10', '-1/10'), ('3/10', '-3/10')):
        a, b = HP[(nus, Ls, HP_DPS[0])], HP[(nus, Ms, HP_DPS[0])]
        P('#   mirror nu=%s: beta(%s) beta(%s) - 1 = %s; G(%s) beta(%s)^2 - G(%s) = %s; '
          'k_+(%s) + k_-(%s) = %s' % (
              nus, Ls, Ms, nstr(a['beta'] * b['beta'] - 1, 3), Ms, Ls, Ls,
              nstr(b['G'] * a['beta'] ** 2 - a['G'], 3), Ls, Ms, nstr(a['kp'] + b['km'], 3)))
    r0 = HP[(nus, '0', HP_DPS[0])]
    P('#   nu=%s L=0: beta - 1 = %s, G - 1/delta_1 = %s (delta_1 = 1 - tau gamma_0 by digamma, '
      '1/delta_1 = %s)' % (nus, nstr(r0['beta'] - 1, 3), nstr(r0['G'] - 1 / mat['d1'], 3),
                           nstr(1 / mat['d1'], 25)))
for Ls in ('3/10', '1'):
    r, r2 = HP[('1/2', Ls, HP_DPS[0])], HP[('1/2', Ls, 'static')]
    P('#   nu=1/2 (tau = 0) L=%s: method 1: beta - 1 = %s, G - 1 = %s, k_+ + L = %s, k_- + L = %s;'
      ' method 2 (tau = 0 branch): beta - 1 = %s, G - 1 = %s, k_+ + L = %s, k_- + L = %s' % (
          Ls, nstr(r['beta'] - 1, 3), nstr(r['G'] - 1, 3), nstr(r['kp'] + fr(Ls), 3),
          nstr(r['km'] + fr(Ls), 3), nstr(r2['beta'] - 1, 3), nstr(r2['G'] - 1, 3),
          nstr(r2['kp'] + fr(Ls), 3), nstr(r2['km'] + fr(Ls), 3)))
timing['half-plane'] = time.time() - t1
P('#   (half-plane: %.0f s)' % timing['half-plane'])
P('#')

# ========================================================= (b) model (1.4)
P('# ---- (b) model (1.4)')
SOLS = {}
t1 = time.time()
for nus in NUS:
    RES = RESN[nus]
    for es in ETAS:
        for Ls in LS:
            tc = time.time()
            vals = {}
            for R in ('A', 'B'):
                cfg = RES[R]
                set_precision(cfg['dps'])
                mat = mat_of(nus)
                tau = mat['tau']
                eta, L = fr(es), fr(Ls)
                inc = Inclined(tau, L, mat['cc'] * eta, cfg['N'], cfg['h'], tmax_for(cfg['dps']))
                if R == 'A':
                    r = hp_branch(tau, L)
                    x0 = [r['G']] + [0] * (cfg['N'] - 1) + [r['beta']] + [0] * (cfg['N'] - 1)
                else:
                    xa = SOLS[('A', nus, es, Ls)].x
                    NA = RES['A']['N']
                    pad = [0] * (cfg['N'] - NA)
                    x0 = xa[:NA] + pad + xa[NA:] + pad
                x, hist = inc.solve(x0)
                SOLS[(R, nus, es, Ls)] = inc
                vals[R] = (inc.beta_at(1), inc.G(), hist, max(fabs(v) for v in (x[cfg['N'] - 1],
                                                                                 x[-1])))
            base = 'strip nu=%s eta=%s L=%s' % (nus, es, Ls)
            mp.dps = RES['B']['dps']
            line(base + ' b/a', vals['B'][0], agree_digits(vals['A'][0], vals['B'][0], cap=45))
            line(base + ' G', vals['B'][1], agree_digits(vals['A'][1], vals['B'][1], cap=45))
            P('#   check %s: B - A: b/a %s, G %s; Newton residuals A: %s; B: %s; last Chebyshev '
              'coefficients A %s, B %s; %.0f s' % (
                  base, nstr(vals['B'][0] - vals['A'][0], 3), nstr(vals['B'][1] - vals['A'][1], 3),
                  ', '.join(nstr(v, 2) for v in vals['A'][2]),
                  ', '.join(nstr(v, 2) for v in vals['B'][2]), nstr(vals['A'][3], 2),
                  nstr(vals['B'][3], 2), time.time() - tc))
timing['strip'] = time.time() - t1

# mirror checks (resolution A): (L, eta) against (-L, r eta)
t1 = time.time()
for nus, es, Ls in (('1/3', ETAS[-1], LS[-1]), ('1/3', ETAS[0], LS[-1]), ('0', ETAS[-1], LS[-1])):
    cfg = RESN[nus]['A']
    set_precision(cfg['dps'])
    mat = material(fr(nus))
    tau = mat['tau']
    inc = SOLS[('A', nus, es, Ls)]
    r_, G_ = inc.beta_at(1), inc.G()
    eta2 = r_ * fr(es)
    hm = hp_branch(tau, -fr(Ls))
    im = Inclined(tau, -fr(Ls), mat['cc'] * eta2, cfg['N'], cfg['h'], tmax_for(cfg['dps']))
    im.solve([hm['G']] + [0] * (cfg['N'] - 1) + [hm['beta']] + [0] * (cfg['N'] - 1))
    P('#   mirror (res A) nu=%s: (L = %s, eta = %s) has b/a = r = %s, G = %s; (L = -%s, eta\' = r eta '
      '= %s): b\'/a\' - 1/r = %s, G\' - G/r^2 = %s' % (
          nus, Ls, es, nstr(r_, 20), nstr(G_, 20), Ls, nstr(eta2, 20),
          nstr(im.beta_at(1) - 1 / r_, 3), nstr(im.G() - G_ / r_ ** 2, 3)))
timing['mirror'] = time.time() - t1

# L = 0 against the symmetric solver of refsolver (ref_volterra's method)
t1 = time.time()
set_precision(SYM['dps'])
for nus in NUS:
    mat = material(fr(nus))
    dz = Disc(mat, SYM['N'], mpf(1) / SYM['h'])
    for es in ETAS:
        Gs, _ = dz.solve_w(mat['cc'] * fr(es))
        if '0' in LS:
            out = []
            for R in ('A', 'B'):
                inc = SOLS[(R, nus, es, '0')]
                bmax = max(fabs(v) for v in inc.x[inc.N + 1:])
                out.append('%s: G - G_sym = %s, b/a - 1 = %s, max |beta_k|, k >= 1: %s' % (
                    R, nstr(inc.G() - Gs, 3), nstr(inc.beta_at(1) - 1, 3), nstr(bmax, 3)))
            P('#   L=0 nu=%s eta=%s against the symmetric (1.4) solver (refsolver Disc.solve_w, '
              'dps %d, N %d, step 1/%d: G_sym = %s): %s' % (
                  nus, es, SYM['dps'], SYM['N'], SYM['h'], nstr(Gs, 40), '; '.join(out)))
        if nus == '0' and es == '1/10':
            gv = mpf('1.21937443053742404539396548836169341627285207')
            P('#   overlap with ref_volterra.txt ("paper nu=0 eta=1/10 G 1.21937443053742404539396548836'
              '169341627285207 42"): G_sym - that = %s%s' % (
                  nstr(Gs - gv, 3), '' if '0' not in LS else ', strip L=0 (B) - that = %s' % nstr(
                      SOLS[('B', '0', '1/10', '0')].G() - gv, 3)))
P('#   (ref_volterra.txt has no nu=1/3 case at eta = 1/10 or 1/4: no other overlap.)')
timing['L=0 check'] = time.time() - t1

# ------------------------ independent checks of the solutions at dps 24
t1 = time.time()
mp.dps = 24
rule = ts_rule(mpf(1) / 12, tmax_for(24))
for nus in NUS:
    mat = material(fr(nus))
    tau = mat['tau']
    for es in ETAS:
        for Ls in LS:
            inc = SOLS[('B', nus, es, Ls)]
            sol = Solution(tau, fr(Ls), mat['cc'] * fr(es), [mpf(v) for v in inc.x[:inc.N]],
                           [mpf(v) for v in inc.x[inc.N:]])
            # (R), (L) off the collocation grid, by the separate Abel-integral code
            offs = []
            for s1 in (mpf(1), mpf(37) / 100):
                b1 = sol.b(s1)
                offs.append(sol.slope_outside(b1, s1, rule).real - b1)
                offs.append(sol.slope_outside(-s1, s1, rule).real + s1)
            bd = min(sol.beta(s) + s * cheb_deriv_eval(sol.Bc, s)
                     for s in [mpf(k) / 200 for k in range(201)])
            P('#   check B nu=%s eta=%s L=%s: (R), (L) residuals at s = 1, 0.37 by the direct Abel '
              'quadrature (dps 24): %s; min b\'(s) on s = k/200: %s' % (
                  nus, es, Ls, ', '.join(nstr(v, 2) for v in offs), nstr(bd, 6)))
            if es == ETAS[-1] and Ls == LS[-1]:
                # tractions: equilibrium, positivity, the contact condition of (1.4)
                bb = sol.b(1)
                rq = ts_rule(mpf(1) / 8, mpf('3.6'))
                xs = [-1 + (1 + bb) * mpf(k) / 24 for k in range(1, 24)]
                qs = [sol.q(x, rq) for x in xs]
                tot = mpc(0)
                for a_, b_ in ((-1, 0), (0, bb)):
                    for dl, dr, w in rq:
                        x = a_ + (b_ - a_) * dl
                        tot += w * (b_ - a_) * sol.q(x, rq)
                P2 = inc.G() / 2
                kmin = min(range(23), key=lambda k: qs[k].imag)
                P('#   check B nu=%s eta=%s L=%s, rebuilt tractions (dps 24, tanh-sinh 1/8, tmax 3.6): '
                  'int q - (L + i) P_2 = %s; min q_2 on 23 interior points %s (at x = %s), '
                  'q_2(0) = %s' % (nus, es, Ls, nstr(tot - mpc(fr(Ls), 1) * P2, 3),
                                   nstr(qs[kmin].imag, 6), nstr(xs[kmin], 4),
                                   nstr(sol.q(mpf(0), rq).imag, 10)))
                for x0 in (bb / 2, -mpf(1) / 2):
                    q0 = sol.q(x0, rq)
                    pv = mpc(0)
                    for a_, b_ in ((-1, min(0, x0)), (min(0, x0), max(0, x0)), (max(0, x0), bb)):
                        for dl, dr, w in rq:
                            x = a_ + (b_ - a_) * dl
                            if x == x0:
                                continue
                            pv += w * (b_ - a_) * (sol.q(x, rq) - q0) / (x - x0)
                    pv += q0 * log((bb - x0) / (x0 + 1))
                    slope = -pi * mat['chi'] * q0 + 1j * pv - sol.eps * mpc(fr(Ls), 1) * P2
                    s0 = sol.entry(x0)
                    frozen = sol.slope_outside(sol.b(s0) if x0 > 0 else -s0, s0, rule)
                    P('#     contact condition at x = %s from the tractions, m(v\' + i u\') = '
                      '-pi chi q + i PV int q/(xi - x) - mu P: Re - x/R = %s; Im (= phi\') '
                      '%s, frozen phi\' at the entering time %s: difference %s' % (
                          nstr(x0, 6), nstr(slope.real - x0, 3), nstr(slope.imag, 12),
                          nstr(frozen.imag, 12), nstr(slope.imag - frozen.imag, 3)))
timing['checks'] = time.time() - t1
P('#   (model (1.4): %s)' % ', '.join('%s %.0f s' % (k, v) for k, v in timing.items()
                                      if k != 'half-plane'))
P('#')

# ========================================================= (c) range of L
P('# ---- (c) the range of L (nu = 1/3: half-plane and model (1.4) at eta = 1/10)')
t1 = time.time()


def q2_profile(sol, bb, rule):
    """q_2 on [-(1 - WIN), bb(1 - WIN)]: uniform points and log-spaced points
    near the ends; returns (min q_2, x at the min, q_2 at the two window ends)"""
    xs = [-1 + (1 + bb) * mpf(k) / 40 for k in range(1, 40)]
    for j in range(0, 9):
        d = WIN * mpf(10) ** (mpf(j) / 4)         # 1e-3 .. 1e-1 (relative to a resp. b)
        xs += [-(1 - d), bb * (1 - d)]
    vals = [(sol.q(x, rule).imag, x) for x in xs]
    qL = sol.q(-(1 - WIN), rule).imag
    qR = sol.q(bb * (1 - WIN), rule).imag
    return min(vals), qL, qR


def outer_zero(sol, bb, rule, side):
    """the sign change of q_2 nearest to the interior within r = (distance to the
    end)/(a + b) in [1e-12, 0.3] (log scan + bisection); None if none"""
    w = 1 + bb

    def f(lr):
        r = mpf(10) ** lr
        x = bb - w * r if side == 'R' else -1 + w * r
        return sol.q(x, rule).imag
    grid = [mpf(-12) + mpf(k) / 4 for k in range(0, 46)]     # up to 10^-0.75 ~ 0.18
    vals = [f(g) for g in grid]
    if vals[-1] <= 0:
        return 'q_2 < 0 already at r = %s' % nstr(mpf(10) ** grid[-1], 2)
    for k in range(len(grid) - 1, 0, -1):
        if vals[k - 1] < 0 <= vals[k]:
            lo, hi = grid[k - 1], grid[k]
            for _ in range(30):
                mid = (lo + hi) / 2
                if f(mid) < 0:
                    lo = mid
                else:
                    hi = mid
            return mpf(10) ** ((lo + hi) / 2)
    return 'none for r in [1e-12, 0.18]'


def strip_solve(tau, L, eps, x0, cfg):
    inc = Inclined(tau, L, eps, cfg['N'], cfg['h'], tmax_for(mp.dps))
    x, hist = inc.solve(x0)
    ok = hist[-1] < mpf(10) ** (-mp.dps + 8)
    sol = Solution(tau, L, eps, x[:cfg['N']], x[cfg['N']:])
    return inc, sol, ok, hist


set_precision(SCAN['dps'])
mat = material(fr('1/3'))
tau = mat['tau']
rule = ts_rule(mpf(1) / 8, mpf('3.6'))
for nus in NUS:
    tn = material(fr(nus))['tau']
    bf, Lm = hp_fold(tn)
    P('#   half-plane nu=%s: fold of the branch beta(L) at L_max = %s (beta = %s, dps %d); the'
      ' branch has beta > %s > 0, so b = beta a increases; for |L| > L_max no self-similar'
      ' stick solution on the branch' % (nus, nstr(Lm, 15), nstr(bf, 12), mp.dps, nstr(bf, 3)))
    if nus == '1/3':
        LMAX, BFOLD = Lm, bf
# evidence that nothing on beta in [beta_fold, 1] exceeds L_max, and the other roots
bl = [(b, hp_L_of_beta(tau, b)) for b in [mpf(10) ** (-mpf(k) / 4) for k in range(0, 33)]]
P('#   nu=1/3: L(beta) (the beta equation solved for L) at beta = 10^(-k/4), k = 0..32: %s' % (
    ', '.join('%s: %s' % (nstr(b, 3), nstr(v, 5)) for b, v in bl)))
P('#   (max L(beta) = L_max at the fold; any root with beta < beta_fold is on another branch, not'
  ' connected to L = 0, with b/a < %s)' % nstr(BFOLD, 3))

# half-plane ladder
P('#   half-plane nu=1/3 ladder: L, beta, G, min q_2 on the window [-a(1 - 1e-3), b(1 - 1e-3)]'
  ' (at x), q_2 at the window ends x = -a(1 - 1e-3), b(1 - 1e-3), outermost sign change of q_2'
  ' near b and near -a as r = distance/(a + b) [asymptotic prediction exp(-2 theta/tau)]')


def zones(L):
    return (exp(-2 * atan2(1 - L * tau, L + tau) / tau) if 1 - L * tau > 0 else None,
            exp(-2 * atan2(1 + L * tau, tau - L) / tau))


HPC = {}


def hp_eval(L):
    # warm start from the nearest L done (all well below the fold here)
    near = [k for k in HPC if k <= L]
    r = hp_hyp(tau, L, HPC[max(near)]) if near and L < 2 else hp_branch(tau, L)
    assert r['beta'] > BFOLD, (L, r['beta'])
    HPC[L] = r['beta']
    sol = Solution(tau, L, mpf(0), [r['G']], [r['beta']])
    return r, sol


for Ls in LADDER:
    L = fr(Ls)
    if L > LMAX:
        P('#     L=%s: beyond L_max = %s, no solution on the branch' % (Ls, nstr(LMAX, 6)))
        continue
    r, sol = hp_eval(L)
    (qm, xm), qL, qR = q2_profile(sol, r['beta'], rule)
    zR, zL = outer_zero(sol, r['beta'], rule, 'R'), outer_zero(sol, r['beta'], rule, 'L')
    pR, pL = zones(L)
    P('#     L=%s: beta %s, G %s, min q_2 %s (x = %s), window ends %s, %s; zero near b %s [%s],'
      ' near -a %s [%s]' % (Ls, nstr(r['beta'], 10), nstr(r['G'], 10), nstr(qm, 4), nstr(xm, 6),
                           nstr(qL, 4), nstr(qR, 4),
                           zR if isinstance(zR, str) else nstr(zR, 4), nstr(pR, 4) if pR else '-',
                           zL if isinstance(zL, str) else nstr(zL, 4), nstr(pL, 4)))


def first_negative(g, lo, hi, n=30):
    """bisection for the first L with g(L) < 0, g(lo) >= 0 > g(hi)"""
    for _ in range(n):
        mid = (lo + hi) / 2
        if g(mid) < 0:
            hi = mid
        else:
            lo = mid
    return lo, hi


def g_hp(L):
    r, sol = hp_eval(L)
    return q2_profile(sol, r['beta'], rule)[0][0]


lo_h, hi_h = first_negative(g_hp, mpf(1) / 2, mpf(2), n=12 if QUICK else 20)
LSTAR_HP = (lo_h + hi_h) / 2
r, sol = hp_eval(LSTAR_HP)
P('#   half-plane nu=1/3: q_2 >= 0 on the window for L < L* = %s (bisection, bracket %s),'
  ' beta(L*) = %s; for L > L* q_2 < 0 first at x = b(1 - 1e-3) (the oscillation zone at b has'
  ' grown past the window)' % (nstr(LSTAR_HP, 8), nstr(hi_h - lo_h, 2), nstr(r['beta'], 8)))
tn = material(fr('0'))['tau']
zs = []
for Ls in ('0', '1/10', '3/10', '1'):
    rr = hp_branch(tn, fr(Ls))
    so = Solution(tn, fr(Ls), mpf(0), [rr['G']], [rr['beta']])
    z = outer_zero(so, rr['beta'], rule, 'R')
    zs.append('L=%s: %s' % (Ls, z if isinstance(z, str) else nstr(z, 3)))
P('#   half-plane nu=0 (tau = %s, zones much larger): outermost sign change of q_2 near b,'
  ' r = (b - x)/(a + b): %s.  So at nu = 0 q_2 < 0 at x = b(1 - 1e-3) already at L = 0 (the'
  ' window criterion fails for every L); the nu=0 key L=1 is near L_max, with q_2 < 0 on a'
  ' macroscopic zone at b.' % (nstr(tn, 6), '; '.join(zs)))
timing['range half-plane'] = time.time() - t1

# strip eta = 1/10 ladder (continuation in L)
t1 = time.time()
eps = mat['cc'] * fr('1/10')
N = SCAN['N']
P('#   model (1.4) nu=1/3 eta=1/10 ladder (mp.dps %d, N = %d, step 1/%d, continuation in L):'
  ' L, b/a, G, min b\'(s) on s = k/200, last Chebyshev coefficient of beta, min q_2 on the window'
  ' (at x), window ends, outermost sign change of q_2 near b, near -a (r = distance/(a + b))'
  % (SCAN['dps'], N, int(round(float(1 / SCAN['h'])))))
r = hp_branch(tau, fr(LADDER[0]))
x0 = [r['G']] + [0] * (N - 1) + [r['beta']] + [0] * (N - 1)
SL = {}
for Ls in sorted(LADDER + NEAR_FOLD, key=fr):
    L = fr(Ls)
    if QUICK and L > 2:
        break
    try:
        # continuation in sub-steps from the previous ladder value
        Lp = max([fr(k) for k in SL] + [fr(LADDER[0])])
        nsub = int((L - Lp) / (mpf(1) / 50 if L > 2 else mpf(1) / 10)) + 1
        for j in range(1, nsub + 1):
            Lsub = Lp + (L - Lp) * j / nsub
            inc, sol, ok, hist = strip_solve(tau, Lsub, eps, x0, SCAN)
            if not ok:
                break
            x0 = inc.x
    except Exception as e:       # noqa: BLE001
        ok, hist = False, [repr(e)]
    if not ok:
        P('#     L=%s: Newton (continuation from L = %s in %d sub-steps) does not converge at L = %s'
          ' (last residuals %s)%s' % (
            Ls, nstr(Lp, 6), nsub, nstr(Lsub, 6),
            ', '.join(v if isinstance(v, str) else nstr(v, 2) for v in hist[-4:]),
            ' -- beyond the half-plane L_max = %s, as expected' % nstr(LMAX, 6) if L > LMAX else ''))
        if L > LMAX:
            break
        continue
    x0 = inc.x
    SL[Ls] = (inc, sol)
    bb = sol.b(1)
    bd = min(sol.beta(s) + s * cheb_deriv_eval(sol.Bc, s) for s in [mpf(k) / 200 for k in range(201)])
    (qm, xm), qL, qR = q2_profile(sol, bb, rule)
    zR, zL = outer_zero(sol, bb, rule, 'R'), outer_zero(sol, bb, rule, 'L')
    P('#     L=%s: b/a %s, G %s, min b\' %s, |beta_N-1| %s, min q_2 %s (x = %s), window ends %s, %s;'
      ' zero near b %s, near -a %s' % (
          Ls, nstr(bb, 10), nstr(inc.G(), 10), nstr(bd, 5), nstr(fabs(inc.x[-1]), 2), nstr(qm, 4),
          nstr(xm, 6), nstr(qL, 4), nstr(qR, 4), zR if isinstance(zR, str) else nstr(zR, 4),
          zL if isinstance(zL, str) else nstr(zL, 4)))
P('#     (the growth of |beta_N-1| towards L_max: beta(s) ~ beta_hp(L) at s -> 0 approaches the fold,'
  ' where it is not smooth; the (1.4) solution cannot exist beyond the half-plane L_max because it'
  ' reduces to the half-plane as a -> 0)')

XS = {}


def g_strip(L):
    # start from the nearest ladder solution
    best = min(SL, key=lambda k: abs(fr(k) - L))
    inc, sol, ok, hist = strip_solve(tau, L, eps, SL[best][0].x, SCAN)
    assert ok, hist
    XS['last'] = (inc, sol)
    return q2_profile(sol, sol.b(1), rule)[0][0]


lo_s, hi_s = first_negative(g_strip, mpf(1) / 2, mpf(2), n=10 if QUICK else 20)
LSTAR_S = (lo_s + hi_s) / 2
g_strip(LSTAR_S)
inc, sol = XS['last']
P('#   model (1.4) nu=1/3 eta=1/10: q_2 >= 0 on the window for L < L* = %s (bisection, bracket %s),'
  ' b/a(L*) = %s, min b\'(s) = %s; for L > L* q_2 < 0 first at x = b(1 - 1e-3)' % (
      nstr(LSTAR_S, 8), nstr(hi_s - lo_s, 2), nstr(sol.b(1), 8),
      nstr(min(sol.beta(s) + s * cheb_deriv_eval(sol.Bc, s) for s in [mpf(k) / 200 for k in range(201)]), 5)))
timing['range strip'] = time.time() - t1
P('#   SUMMARY (nu = 1/3; by mirror the same for -L): the stick solution exists with b(a) increasing')
P('#   for |L| < L_max = %s (half-plane fold; also the bound for (1.4), checked at eta = 1/10 up to' % nstr(LMAX, 10))
P('#   L = %s).  q_2 >= 0 away from the ends holds only while the oscillation zone at the leading' % max(SL, key=fr))
P('#   end b (where q_2 changes sign first, at r ~ exp(-2 theta_R/tau), theta_R = atan2(1 - L tau,')
P('#   L + tau)) is small: by that formula %s (a + b) at L = 0, %s at |L| = 1/2, %s at |L| = 1, and'
  % tuple(nstr(zones(fr(v))[0], 2) for v in ('0', '1/2', '1')))
P('#   it passes the window edge b(1 - 1e-3) at |L| = L* = %s (half-plane), %s ((1.4), eta = 1/10).' % (
    nstr(LSTAR_HP, 6), nstr(LSTAR_S, 6)))
P('#')
P('# run time: %.0f s on one core (nice) (%s)' % (elapsed(), ', '.join(
    '%s %.0f s' % (k, v) for k, v in timing.items())))
