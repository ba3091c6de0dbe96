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

"""ref_inclined_law.py -- independent reference values for the inclined
load under a general loading law P_1 = N(P_2) (not proportional): the
half-plane (mu = 0, no longer self-similar) and model (1.4).

    nice python3 ref_inclined_law.py > ref_inclined_law.txt   (one core,
                                           about 20 minutes; time at the end)

Python 3 + mpmath only (inclinedlib.py, approachlib.py, refsolver.py next
to this file).  Nothing of adhcoef is imported, linked, run or read.

Conventions as ref_inclined.py: plane strain, E = R = 1, m = pi/(2(1 -
nu^2)), the contact [-a, b] with a the time parameter; a = 1 at the end,
so that S = m a^2/(2R) = m/2 is the load's scale and G = P_2/S.

The law enters the increments only: each increment at the time s carries
dP = dP_2 (N'(P_2(s)) + i), so that the constant (1 - iL) of
inclinedlib.Inclined becomes (1 - i N'(P_2(s))) at the node s = s_i sigma,
with P_2(s) = S p(s), p(s) = 2 int_0^s sigma V(sigma) dsigma (the
Chebyshev antiderivative of sigma V, approachlib.cheb_antider, evaluated
by Clenshaw's recurrence).  The resultant then is P_1 = int N'(P_2) dP_2 =
S 2 int_0^1 N'(P_2(s)) s V(s) ds (the same tanh-sinh rule at s_i = 1),
beside N(P_2(1)) from the law itself.  Newton: a Jacobian by forward
differences of the residual at 20 digits (the law's curvature included),
then chord steps at the working precision.

Laws: N(P) = L P + c P^2 (N' = L + 2 c P), |N'| <= 0.3 on the path.
Resolutions: A = mp.dps 30, N = 20, step 1/12; B = mp.dps 40, N = 26,
step 1/16.  value = B, digits = agreement of A and B minus 2 (cap 45).
"""
import sys
import time
import os
sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from refsolver import set_precision, material, agree_digits, fmt, frac, q2mpf  # noqa: E402
from inclinedlib import hp_branch, Inclined, cheb_eval_, lu_float, lu_solve_float  # noqa: E402
from approachlib import cheb_antider  # noqa: E402
from mpmath import mp, mpf, mpc, exp, log, fabs, pi, asinh, nstr  # noqa: E402

T0 = time.time()
RES = {'A': dict(dps=30, N=20, h=mpf(1) / 12), 'B': dict(dps=40, N=26, h=mpf(1) / 16)}
# (nu, eta = a/h or None for the half-plane, L, c)
CASES = [('1/3', None, '1/10', '1/20'), ('1/3', None, '-1/10', '-1/20'),
         ('1/3', '1/10', '1/10', '1/20'), ('1/3', '1/10', '-1/10', '-1/20')]


def P(*a):
    print(*a, flush=True)


def fr(s):
    return q2mpf(frac(s))


def tmax_for(dps):
    return asinh(mpf(3) / 2 * dps) + mpf(1) / 4


class InclinedLaw(Inclined):
    """Inclined with the law's slope at each increment's own time."""

    def __init__(self, tau, S, law, eps, N, h, tmax):
        Inclined.__init__(self, tau, 0, eps, N, h, tmax)
        self.S, self.law = S, law

    def load(self, x):
        """the Chebyshev coefficients of p(s) = 2 int_0^s sigma V"""
        V = x[:self.N]
        # sigma T_k(2 sigma - 1) = (T_k + (T_k+1 + T_|k-1|)/2)/2
        sv = [mpf(0)] * (self.N + 1)
        for k, v in enumerate(V):
            sv[k] += v / 2
            sv[k + 1] += v / 4
            sv[abs(k - 1)] += v / 4
        return [2 * c for c in cheb_antider(sv)]

    def residual(self, x):
        """inclinedlib.Inclined.residual with (1 - i N'(P_2(s))) per node"""
        from operator import mul
        N, FB = self.N, self.FB
        V = [int(mp.nint(mp.ldexp(v, FB))) for v in x[:N]]
        B = [int(mp.nint(mp.ldexp(v, FB))) for v in x[N:]]
        tau, eps = self.tau, self.eps
        p = mpc(-mpf(1) / 2, tau / 2)
        pb = mpc(-mpf(1) / 2, -tau / 2)
        pc = self.load(x)
        sc = mpf(2) ** (-2 * FB)
        out = []
        for si, Ti, _, rows in self.tab:
            bi = sum(x[N + k] * Ti[k] for k in range(N))
            accR = accL = mpf(0)
            for (sg, om, w), (s, lom, wsg, Tk, Dk, _, _) in zip(self.rule, rows):
                Vs = sum(map(mul, V, Tk)) * sc
                Bs = sum(map(mul, B, Tk)) * sc
                E = bi + s * 2 * sum(map(mul, B, Dk)) * sc
                c = mpc(1, -self.law(self.S * cheb_eval_(pc, 2 * s - 1))[1])
                KR = exp(p * (lom + log(E)) + pb * log(bi + sg))
                brR = mpc(1 + eps * si * tau * sg * (1 + Bs) / 2,
                          -eps * si * (bi - sg * (Bs - 1) / 2))
                KL = -exp(p * log(1 + sg * Bs) + pb * lom)
                brL = mpc(1 + eps * si * tau * sg * (1 + Bs) / 2,
                          eps * si * (1 + sg * (Bs - 1) / 2))
                f = wsg * Vs
                accR += f * (c * KR * brR).real
                accL += f * (c * KL * brL).real
            out.append((accR - bi, accL + 1))
        return out

    def solve_law(self, x0, tol):
        x = [mpf(v) for v in x0]
        n = len(x)
        dps = mp.dps
        mp.dps = 20
        F0 = self.F(x)
        J = [[0.0] * n for _ in range(n)]
        for k in range(n):
            h = mpf(10) ** -7 * (1 + fabs(x[k]))
            xp = list(x)
            xp[k] += h
            Fp = self.F(xp)
            for i in range(n):
                J[i][k] = float((Fp[i] - F0[i]) / h)
        mp.dps = dps
        LU = lu_float(J)
        hist = []
        for it in range(60):
            Fv = self.F(x)
            nr = max(fabs(v) for v in Fv)
            hist.append(float(nr))
            if nr < tol:
                break
            sc = mpf(2) ** int(mp.log(nr, 2))
            dx = lu_solve_float(LU, [float(v / sc) for v in Fv])
            x = [xv - mpf(d) * sc for xv, d in zip(x, dx)]
        self.x = x
        return x, hist

    def P1(self, x=None):
        """P_1/S = 2 int_0^1 N'(P_2(s)) s V(s) ds on the rule at s_i = 1"""
        x = self.x if x is None else x
        pc = self.load(x)
        acc = mpf(0)
        for sg, om, w in self.rule:
            u = 2 * sg - 1
            acc += w * sg * cheb_eval_(x[:self.N], u) \
                * self.law(self.S * cheb_eval_(pc, u))[1]
        return 2 * acc

    def G(self, x=None):
        x = self.x if x is None else x
        return cheb_eval_(self.load(x), mpf(1))


def quadratic(L, c):
    return lambda P2: (L * P2 + c * P2 * P2, L + 2 * c * P2)


P('# ref_inclined_law.txt -- reference values for adhcoef (tests/strip/ref): the inclined')
P('# load under a general loading law P_1 = N(P_2) on the stick (adhesive) parabolic punch,')
P('# half-plane and model (1.4).  Computed by ref_inclined_law.py with Python 3 + mpmath')
P('# (inclinedlib.py, approachlib.py, refsolver.py), independently of adhcoef: no adhcoef')
P('# code, library, CLI or output was used or read.')
P('#')
P('# Format: key value digits, one case per line; "digits" = significant digits of value')
P('# confirmed by two resolutions (agreement minus a margin of 2, cap 45); value printed')
P('# with exactly that many significant digits.')
P('#')
P('# Definitions: plane strain, E = R = 1, a = 1 (the left end at the end of the loading),')
P('# m = pi/(2(1 - nu^2)), S = m/2; the law N(P) = L P + c P^2.  Keys:')
P('#   law nu=N eta=E|hp L=L c=C b/a|P2|P1|N(P2): b/a, P_2 and P_1 = int N\'(P_2) dP_2')
P('#   (the increments), and the law at the final P_2 (the consistency of the two).')
P('#   eta = a/h (model (1.4), mu = chi c_12/h), hp the half-plane (mu = 0).')
P('# Resolutions: A = mp.dps 30, N = 20, step 1/12; B = mp.dps 40, N = 26, step 1/16;')
P('# Newton from the proportional half-plane solution at the law\'s secant slope.')
for nus, es, Ls, cs in CASES:
    tc = time.time()
    vals = {}
    prev = None
    for R in ('A', 'B'):
        cfg = RES[R]
        set_precision(cfg['dps'])
        mat = material(fr(nus))
        tau = mat['tau']
        nu = fr(nus)
        S = pi / (2 * (1 - nu * nu)) / 2
        L, c = fr(Ls), fr(cs)
        law = quadratic(L, c)
        eps = mat['cc'] * fr(es) if es else mpf(0)
        inc = InclinedLaw(tau, S, law, eps, cfg['N'], cfg['h'], tmax_for(cfg['dps']))
        if prev is None:
            # start: the half-plane at the secant slope of the law at its load
            r0 = hp_branch(tau, L)
            Lsec = law(S * r0['G'])[0] / (S * r0['G'])
            r = hp_branch(tau, Lsec)
            x0 = [r['G']] + [0] * (cfg['N'] - 1) + [r['beta']] + [0] * (cfg['N'] - 1)
        else:
            NA = RES['A']['N']
            pad = [0] * (cfg['N'] - NA)
            x0 = prev[:NA] + pad + prev[NA:] + pad
        x, hist = inc.solve_law(x0, mpf(10) ** (-cfg['dps'] + 6))
        prev = x
        G = inc.G()
        vals[R] = dict(b=inc.beta_at(1), P2=S * G, P1=S * inc.P1(), NP2=law(S * G)[0],
                       hist=hist)
    mp.dps = RES['B']['dps']
    base = 'law nu=%s eta=%s L=%s c=%s' % (nus, es or 'hp', Ls, cs)
    for key, name in (('b', 'b/a'), ('P2', 'P2'), ('P1', 'P1'), ('NP2', 'N(P2)')):
        d = agree_digits(vals['A'][key], vals['B'][key], cap=45)
        P('%s %s %s %d' % (base, name, fmt(vals['B'][key], max(d, 1)), d))
    P('#   check: P1 - N(P2) (B) %s; Newton residuals A %s, B %s; %.0f s' % (
        nstr(vals['B']['P1'] - vals['B']['NP2'], 3), nstr(vals['A']['hist'][-1], 3),
        nstr(vals['B']['hist'][-1], 3), time.time() - tc))
P('# run time %.0f s' % (time.time() - T0))
