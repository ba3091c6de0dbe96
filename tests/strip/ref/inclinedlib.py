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

"""inclinedlib.py -- the inclined load P_1 = L P_2 on the stick parabolic punch:
half-plane (two methods) and model (1.4) by incremental superposition.
Used by ref_inclined.py (derivations there).  Python 3 + mpmath only.

Scaling: m = R = 1, lengths in units of the final left half-width a; s in
[0, 1] is the time parameter a'/a, b(s) = s beta(s), w(s) = dP_2/ds = s V(s),
eps = mu a = chi c_12 eta.  X(x; s) = (x - b)^(-1/2 + i tau/2)(x + s)^(-1/2 -
i tau/2) for x > b, -(b - x)^(-1/2 + i tau/2)(-s - x)^(-1/2 - i tau/2) for
x < -s.  The two entering-end equations at time s_i, written with s = s_i
sigma:
 (R) beta_i = int_0^1 sigma V(s) Re{(1 - iL)(1 - sigma)^p E^p (beta_i + sigma)^pb
              [1 + eps s_i (tau sigma (1 + beta_s)/2 - i(beta_i - sigma(beta_s - 1)/2))]} dsigma
 (L) -1     = int_0^1 sigma V(s) Re{-(1 - iL)(1 + sigma beta_s)^p (1 - sigma)^pb
              [1 + eps s_i (tau sigma (1 + beta_s)/2 + i(1 + sigma(beta_s - 1)/2))]} dsigma
 p = -1/2 + i tau/2, pb = conj p, beta_s = beta(s_i sigma),
 E = (b(s_i) - b(s))/(s_i - s) = beta_i + s DD[beta](s_i, s) (no cancellation).
"""
import cmath
import math
from mpmath import (mp, mpf, mpc, pi, cos, sin, cosh, log, exp, fabs, nstr,
                    beta as Beta, hyp2f1, findroot, sqrt, expj)
from approachlib import ts_rule


# ------------------------------------------------------------- half-plane
def hp_IL_IR(tau, b):
    al = mpc(mpf(1) / 2, -tau / 2)
    ar = mpc(mpf(1) / 2, tau / 2)
    IL = Beta(2, al) * hyp2f1(al, 2, al + 2, -b)
    IR = Beta(2, ar) * hyp2f1(ar, 2, ar + 2, -1 / b) / b
    return IL, IR


def hp_L_of_beta(tau, b):
    """the beta equation is linear in L: L(beta) = (Re I_R - beta Re I_L)/(beta Im I_L - Im I_R)"""
    IL, IR = hp_IL_IR(tau, b)
    return (IR.real - b * IL.real) / (b * IL.imag - IR.imag)


def hp_fold(tau, b0=None):
    """the turning point of the branch beta(L) that starts at beta(0) = 1:
    dL/dbeta = 0, returns (beta_fold, L_max).  No self-similar solution of
    the branch for L > L_max."""
    if b0 is None:
        # coarse scan of L(beta) on the branch, beta from 1 down
        best = None
        for j in range(1, 100):
            b = 1 - mpf(j) / 100
            v = hp_L_of_beta(tau, b)
            if best is None or v > best[1]:
                best = (b, v)
        b0 = best[0]
    bf = findroot(lambda b: mp.diff(lambda c: hp_L_of_beta(tau, c), b), b0)
    return bf, hp_L_of_beta(tau, bf)


def hp_branch(tau, L, steps=None):
    """hp_hyp on the branch continuous from beta(0) = 1 (continuation in L at
    low precision, then the root at mp.dps).  For L near the fold the
    equation has a second root (smaller beta), and log-periodic roots as
    beta -> 0: a bare findroot from a poor guess may land on those."""
    dps = mp.dps
    if steps is None:
        steps = max(1, int(abs(L) * 20) + 1)
    b = mpf(1)
    try:
        mp.dps = 20
        for j in range(1, steps + 1):
            b = hp_hyp(tau, mpf(L) * j / steps, b)['beta']
    finally:
        mp.dps = dps
    return hp_hyp(tau, L, b)


def hp_hyp(tau, L, b0=None):
    """beta and G_hp from beta Re[(1-iL) I_L] = Re[(1-iL) I_R], G = 1/Re[(1-iL) I_L];
    also k_+ = G Im[(1-iL) I_R]/beta, k_- = G Im[(1-iL) I_L] (phi' = k x/R)"""
    c = mpc(1, -L)

    def F(b):
        IL, IR = hp_IL_IR(tau, b)
        return b * (c * IL).real - (c * IR).real
    b = findroot(F, b0 if b0 is not None else mpf(1) - L * tau / 3,
                 tol=mpf(10) ** (-mp.dps + 8))
    IL, IR = hp_IL_IR(tau, b)
    G = 1 / (c * IL).real
    return dict(beta=b, G=G, kp=G * (c * IR).imag / b, km=G * (c * IL).imag,
                resid=F(b))


def hp_static(tau, L, b0, h=None, tmax=None):
    """Second method: the final state with the frozen slope phi'(x) = k_+ x
    (x > 0), k_- x (x < 0) (self-similarity), the solvability condition (2.7)
    int f~/Z = 0 and the resultant of the bounded solution
        P = (i T/pi) int t f~(t) K(t) dt,  K = (beta - t)^(-1/2 - i tau/2)(t + 1)^(-1/2 + i tau/2),
    f~ = t (1 + i k(t)); k_+-, beta from the condition and P_1 = L P_2.
    Integrals by tanh-sinh with exact distances to the ends."""
    if h is None:
        h = mpf(1) / 2 ** int(mp.dps / 10 + 3)
    if tmax is None:
        tmax = mpf(mp.dps) / 10 + mpf(3) / 2
    rule = ts_rule(h, tmax)
    T = cosh(pi * tau / 2)
    pm = mpc(-mpf(1) / 2, -tau / 2)     # exponent at beta - t
    pp = mpc(-mpf(1) / 2, tau / 2)      # exponent at t + 1

    def pieces(b):
        Ep = Em = Fp = Fm = mpc(0)
        for dl, dr, w in rule:
            # [0, b]: t = b dl, b - t = b dr
            t = b * dl
            K = exp(pm * log(b * dr) + pp * log(1 + t))
            Ep += w * b * t * K
            Fp += w * b * t * t * K
            # [-1, 0]: t = -1 + dl = -dr, t + 1 = dl
            t = -dr
            K = exp(pm * log(b + dr) + pp * log(dl))
            Em += w * t * K
            Fm += w * t * t * K
        return Ep, Em, Fp, Fm

    def solve(b):
        Ep, Em, Fp, Fm = pieces(b)
        E0 = Ep + Em
        F0 = Fp + Fm
        if tau != 0:
            # k_+, k_- from (2.7): Re: Re E0 - kp Im Ep - km Im Em = 0,
            #                      Im: Im E0 + kp Re Ep + km Re Em = 0;
            # the root in b is then taken on P_1 - L P_2
            a11, a12, r1 = -Ep.imag, -Em.imag, -E0.real
            a21, a22, r2 = Ep.real, Em.real, -E0.imag
        else:
            # tau = 0: Ep, Em are real and the Re part of (2.7) does not contain
            # k_+-, so the 2x2 system above is singular (det = 0).  Take k_+-
            # from the Im part of (2.7) and P_1 - L P_2 = 0 (both linear in
            # k_+-); the root in b is then taken on the Re part of (2.7).
            # P_1 = -(T/pi)[Im F0 + kp Re Fp + km Re Fm],
            # P_2 =  (T/pi)[Re F0 - kp Im Fp - km Im Fm].
            a11, a12, r1 = Ep.real, Em.real, -E0.imag
            a21, a22 = Fp.real - L * Fp.imag, Fm.real - L * Fm.imag
            r2 = -(F0.imag + L * F0.real)
        det = a11 * a22 - a12 * a21
        kp = (r1 * a22 - a12 * r2) / det
        km = (a11 * r2 - a21 * r1) / det
        P = 1j * T / pi * (F0 + 1j * kp * Fp + 1j * km * Fm)
        cond = E0 + 1j * kp * Ep + 1j * km * Em      # (2.7), = 0 at the solution
        return P, kp, km, cond
    if tau != 0:
        f = lambda b: (lambda P: P[0].real - L * P[0].imag)(solve(b))
    else:
        f = lambda b: solve(b)[3].real
    b = findroot(f, b0, tol=mpf(10) ** (-mp.dps + 8))
    P, kp, km, cond = solve(b)
    return dict(beta=b, G=2 * P.imag, kp=kp, km=km, P1_LP2=P.real - L * P.imag,
                cond=abs(cond))


# ----------------------------------------------------------- Chebyshev
def cheb_roots01(N):
    return [(1 + cos((2 * i - 1) * pi / (2 * N))) / 2 for i in range(N, 0, -1)]


def int_s_T(k):
    """int_0^1 s T_k(2s - 1) ds"""
    def iT(n):      # int_-1^1 T_n
        return mpf(0) if n % 2 else mpf(2) / (1 - n * n)
    return (iT(k + 1) / 2 + iT(abs(k - 1)) / 2 + iT(k)) / 4


# ------------------------------------------------------------ strip (1.4)
class Inclined:
    """Collocation of (R), (L) at the N roots s_i of T_N(2s - 1), unknowns the
    Chebyshev coefficients of V and beta; Newton with a binary64 Jacobian.
    T_k(u) and the divided differences D_k = (T_k(u_i) - T_k(u))/(u_i - u)
    at every (collocation point, node) are tabulated once, in exact integer
    fixed point (FB fraction bits) and in binary64; the transcendental parts
    are mpmath at mp.dps."""

    def __init__(self, tau, L, eps, N, h, tmax):
        self.tau, self.L, self.eps, self.N = mpf(tau), mpf(L), mpf(eps), N
        self.rule = ts_rule(h, tmax)
        self.S = cheb_roots01(N)
        self.fS = [float(s) for s in self.S]
        self.frule = [(float(a), float(b), float(w)) for a, b, w in self.rule]
        self.FB = FB = int(mp.dps * 3.33) + 40
        self.tab = []
        for si in self.S:
            ui = 2 * si - 1
            Ti = [mpf(1), ui]
            for k in range(2, N):
                Ti.append(2 * ui * Ti[-1] - Ti[-2])
            uiX = int(mp.nint(mp.ldexp(ui, FB)))
            rows = []
            for sg, om, w in self.rule:
                s = si * sg
                u = 2 * s - 1
                U = int(mp.nint(mp.ldexp(u, FB)))
                one = 1 << FB
                Tk = [one, U]
                Dk = [0, one]
                for k in range(1, N - 1):
                    Dk.append(2 * Tk[k] + ((2 * uiX * Dk[k]) >> FB) - Dk[k - 1])
                    Tk.append(((2 * U * Tk[k]) >> FB) - Tk[k - 1])
                rows.append((s, log(om), w * sg, Tk, Dk,
                             [math.ldexp(t, -FB) for t in Tk],
                             [math.ldexp(d, -FB) for d in Dk]))
            self.tab.append((si, Ti, [float(t) for t in Ti], rows))

    # ---- the residual at working precision at the collocation points
    def residual(self, x):
        N = self.N
        FB = self.FB
        from operator import mul
        V = [int(mp.nint(mp.ldexp(v, FB))) for v in x[:N]]
        B = [int(mp.nint(mp.ldexp(v, FB))) for v in x[N:]]
        tau, eps = self.tau, self.eps
        c = mpc(1, -self.L)
        p = mpc(-mpf(1) / 2, tau / 2)
        pb = mpc(-mpf(1) / 2, -tau / 2)
        out = []
        sc = mpf(2) ** (-2 * FB)
        for si, Ti, _, rows in self.tab:
            bi = sum(x[N + k] * Ti[k] for k in range(N))
            accR = mpf(0)
            accL = mpf(0)
            for (sg, om, w), (s, lom, wsg, Tk, Dk, _, _) in zip(self.rule, rows):
                Vs = sum(map(mul, V, Tk)) * sc
                Bs = sum(map(mul, B, Tk)) * sc
                DD = 2 * sum(map(mul, B, Dk)) * sc
                E = bi + s * DD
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

    def F(self, x):
        r = self.residual(x)
        return [a for a, b in r] + [b for a, b in r]

    # ---- the Jacobian (and the residual) in binary64
    def jacobian(self, x):
        N = self.N
        V = [float(v) for v in x[:N]]
        B = [float(v) for v in x[N:]]
        tau, eps, L = float(self.tau), float(self.eps), float(self.L)
        c = complex(1, -L)
        p = complex(-0.5, tau / 2)
        pb = complex(-0.5, -tau / 2)
        J = [[0.0] * (2 * N) for _ in range(2 * N)]
        Ff = [0.0] * (2 * N)
        for i, (si_m, _, Ti, rows) in enumerate(self.tab):
            si = float(si_m)
            bi = sum(B[k] * Ti[k] for k in range(N))
            rowR = J[i]
            rowL = J[N + i]
            for (sg, om, w), (s_m, lom_m, wsg_m, _, _, Tk, Dk) in zip(self.frule, rows):
                s = float(s_m)
                lom = float(lom_m)
                Vs = sum(V[k] * Tk[k] for k in range(N))
                Bs = sum(B[k] * Tk[k] for k in range(N))
                DD = 2 * sum(B[k] * Dk[k] for k in range(N))
                E = bi + s * DD
                K0R = c * cmath.exp(p * (lom + math.log(E)) + pb * math.log(bi + sg))
                brR = complex(1 + eps * si * tau * sg * (1 + Bs) / 2,
                              -eps * si * (bi - sg * (Bs - 1) / 2))
                K0L = -c * cmath.exp(p * math.log(1 + sg * Bs) + pb * lom)
                brL = complex(1 + eps * si * tau * sg * (1 + Bs) / 2,
                              eps * si * (1 + sg * (Bs - 1) / 2))
                KR = K0R * brR
                KL = K0L * brL
                f = w * sg
                fR, fL = f * KR.real, f * KL.real
                fV = f * Vs
                Ff[i] += fV * KR.real
                Ff[N + i] += fV * KL.real
                aE = p / E
                ab = pb / (bi + sg)
                a1L = p * sg / (1 + sg * Bs)
                es = eps * si
                cR1 = KR * aE
                cR2 = KR * ab
                for k in range(N):
                    t, ti = Tk[k], Ti[k]
                    rowR[k] += fR * t
                    rowL[k] += fL * t
                    dR = cR1 * (ti + 2 * s * Dk[k]) + cR2 * ti + K0R * complex(
                        es * tau * sg * t / 2, -es * (ti - sg * t / 2))
                    dL = (KL * a1L + K0L * complex(es * tau * sg / 2, es * sg / 2)) * t
                    rowR[N + k] += fV * dR.real
                    rowL[N + k] += fV * dL.real
            for k in range(N):
                rowR[N + k] -= Ti[k]
            Ff[i] -= bi
            Ff[N + i] += 1
        return J, Ff

    def solve(self, x0, tol=None, maxit=12, log_=None):
        """Newton: binary64 Newton first, then chord steps at working precision"""
        if tol is None:
            tol = mpf(10) ** (-mp.dps + 6)
        x = [mpf(v) for v in x0]
        hist = []
        # phase 1: Newton in binary64
        xf = [float(v) for v in x]
        for it in range(maxit):
            J, Ff = self.jacobian(xf)
            nr = max(abs(v) for v in Ff)
            hist.append(nr)
            if nr < 1e-13:
                break
            LU = lu_float(J)
            dx = lu_solve_float(LU, Ff)
            xf = [a - d for a, d in zip(xf, dx)]
        LU = lu_float(J)
        x = [mpf(v) for v in xf]
        # phase 2: chord steps at working precision with the binary64 Jacobian
        for it in range(maxit):
            Fv = self.F(x)
            nr = max(fabs(v) for v in Fv)
            hist.append(nr)
            if nr < tol:
                break
            dx = lu_solve_float(LU, [float(v) for v in Fv])
            x = [xv - mpf(d) for xv, d in zip(x, dx)]
        self.x = x
        self.hist = hist
        return x, hist

    # ---- results
    def beta_at(self, s, x=None):
        x = self.x if x is None else x
        B = x[self.N:]
        u = 2 * s - 1
        return cheb_eval_(B, u)

    def V_at(self, s, x=None):
        x = self.x if x is None else x
        return cheb_eval_(x[:self.N], 2 * s - 1)

    def G(self, x=None):
        x = self.x if x is None else x
        return 2 * sum(x[k] * int_s_T(k) for k in range(self.N))


def cheb_eval_(c, u):
    b1 = b2 = mpf(0)
    for ck in reversed(c[1:]):
        b1, b2 = 2 * u * b1 - b2 + ck, b1
    return u * b1 - b2 + c[0]


def lu_float(A):
    n = len(A)
    A = [row[:] for row in A]
    piv = list(range(n))
    for k in range(n):
        m = max(range(k, n), key=lambda i: abs(A[i][k]))
        A[k], A[m] = A[m], A[k]
        piv[k], piv[m] = piv[m], piv[k]
        for i in range(k + 1, n):
            f = A[i][k] / A[k][k]
            A[i][k] = f
            if f:
                Ai, Ak = A[i], A[k]
                for j in range(k + 1, n):
                    Ai[j] -= f * Ak[j]
    return A, piv


def lu_solve_float(LU, b):
    A, piv = LU
    n = len(A)
    y = [b[piv[i]] for i in range(n)]
    for i in range(n):
        for j in range(i):
            y[i] -= A[i][j] * y[j]
    for i in range(n - 1, -1, -1):
        for j in range(i + 1, n):
            y[i] -= A[i][j] * y[j]
        y[i] /= A[i][i]
    return y


# ------------------------------------------------ tractions and checks
class Solution:
    """A solution (tau, L, eps, V(s), beta(s) as callables at mp.dps) and the
    tractions rebuilt from the increments:
      q(x) = (L + i)(T/pi) int_{a_x}^1 s V(s) (x + s)^p' (b(s) - x)^p
             [1 + eps tau l(s) - i eps (x - x_c(s))] ds,
    p = -1/2 + i tau/2, p' = conj p, a_x the time at which x entered."""

    def __init__(self, tau, L, eps, Vc, Bc):
        self.tau, self.L, self.eps = tau, L, eps
        self.Vc, self.Bc = Vc, Bc
        self.T = cosh(pi * tau / 2)

    def V(self, s):
        return cheb_eval_(self.Vc, 2 * s - 1)

    def beta(self, s):
        return cheb_eval_(self.Bc, 2 * s - 1)

    def b(self, s):
        return s * self.beta(s)

    def ddbeta(self, s, s0):
        """(beta(s) - beta(s0))/(s - s0) without cancellation"""
        if len(self.Bc) < 2:
            return mpf(0)
        u, u0 = 2 * s - 1, 2 * s0 - 1
        Tm, T = mpf(1), u
        Dm, D = mpf(0), mpf(1)
        acc = self.Bc[1] * D
        for k in range(1, len(self.Bc) - 1):
            Dm, D = D, 2 * T + 2 * u0 * D - Dm
            Tm, T = T, 2 * u * T - Tm
            acc += self.Bc[k + 1] * D
        return 2 * acc

    def entry(self, x):
        if x <= 0:
            return -x
        return findroot(lambda s: self.b(s) - x, x / self.beta(1))

    def q(self, x, rule):
        tau, eps = self.tau, self.eps
        p = mpc(-mpf(1) / 2, tau / 2)
        ax = self.entry(x)
        L1 = 1 - ax
        bax = self.beta(ax)
        acc = mpc(0)
        for dl, dr, w in rule:
            s = ax + L1 * dl
            d = L1 * dl              # s - a_x exactly
            bs = self.beta(s)
            if x <= 0:
                A = d                # x + s
                Bd = s * bs - x      # b(s) - x
            else:
                A = x + s
                Bd = d * (bax + s * self.ddbeta(s, ax))
            l = s * (1 + bs) / 2
            xc = s * (bs - 1) / 2
            K = exp(p.conjugate() * log(A) + p * log(Bd))
            acc += w * L1 * s * self.V(s) * K * mpc(1 + eps * tau * l, -eps * (x - xc))
        return mpc(self.L, 1) * self.T / pi * acc

    def slope_outside(self, x, s1, rule):
        """m(v' + i u')(x) at time s1 for x outside [-s1, b(s1)] (Abel integral)"""
        tau, eps = self.tau, self.eps
        p = mpc(-mpf(1) / 2, tau / 2)
        acc = mpc(0)
        b1 = self.b(s1)
        for dl, dr, w in rule:
            s = s1 * dl
            bs = self.beta(s)
            if x > 0:
                # x - b(s) = (b(s1) - b(s)) + (x - b(s1))
                xb = s1 * dr * (self.beta(s1) + s * self.ddbeta(s1, s)) + (x - b1)
                K = exp(p * log(xb) + p.conjugate() * log(x + s))
            else:
                K = -exp(p * log(s * bs - x) + p.conjugate() * log((-x - s1) + s1 * dr))
            l = s * (1 + bs) / 2
            xc = s * (bs - 1) / 2
            acc += w * s1 * s * self.V(s) * K * mpc(1 + eps * tau * l, -eps * (x - xc))
        return mpc(1, -self.L) * acc
