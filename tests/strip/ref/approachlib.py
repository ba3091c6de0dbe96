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

"""approachlib.py -- the stick flat punch of models (1.4) and O((a/h)^2) in
closed form, its rigid displacement, and the tanh-sinh rule ref_inclined.py
uses (through inclinedlib.py).

Python 3 + mpmath only; nothing of adhcoef is imported or run.

Unit-width flat punch.  On [-1, 1], W(x) = (1 - x)^(-1/2 + i tau/2)
(1 + x)^(-1/2 - i tau/2), T = ch(pi tau/2), int W = pi/T.  For a polynomial
p the traction q = (T/pi) W p satisfies
    S[q](x) = -pi chi q + i PV int q(xi)/(xi - x) dxi = i Pi(x),  |x| < 1,
with Pi the polynomial part of p(z) X(z) at infinity, X(z) = (z - 1)^(-1/2 +
i tau/2) (z + 1)^(-1/2 - i tau/2) = 1/z - i tau/z^2 + (1 - tau^2)/(2 z^3) + ..
The stick flat punch with unit normal load
of the O((a/h)^2) model (parameters mu^ = mu c, B_j = beta_j c^2, beta_j =
2 b_j/h^2; B_j = 0 is model (1.4)) must satisfy
    S[q] = i mu^ + B_2 x + i B_1 M_1,   int q = i,   M_1 = int x q_1,
and is
    q = (T/pi) W [c0 + c1 x + c2 x^2],
    c0 = i (1 + mu' tau) + i B_2 (1 + tau^2)/2,  c1 = mu' + B_2 tau,
    c2 = -i B_2,   mu' = mu^ + B_1 M_1  (M_1 solved for, it is linear).
Every integral of q against x^n, sgn x, ln|x| is a combination of
    A_n = (T/pi) int x^n W,  S_n = (T/pi) int x^n sgn(x) W,
    G_n = (T/pi) int x^n ln|x| W,
taken here by direct quadrature in t (x = th t, W dx = e^{-i tau t} sech t dt).
"""
from mpmath import (mp, mpf, mpc, pi, cosh, tanh, sinh, cos, sin, log, exp,
                    quad, inf, expj, fabs, nstr)


def material_ext(mat, method='tanh-sinh'):
    """adds c_2 and chi b_12 to refsolver.material(nu):
    c_2 = int_0^1 L_2/s ds + int_1^oo (L_2 - 1)/s ds - gamma_E,
    chi b_12 = -(chi/6) int (L_12 - 1) s^2 ds = (1/6) int (kappa^2 - 1 + 4s^2) s^2/D ds."""
    kap = mat['kap']
    D = lambda s: 2 * kap * cosh(2 * s) + 4 * s ** 2 + 1 + kap ** 2
    p0 = [0, mpf(1) / 2, 1]
    p1 = [1, 2, 4, 8, 16, 32, 64, inf]
    I1 = quad(lambda s: (2 * kap * sinh(2 * s) - 4 * s) / D(s) / s, p0, method=method)
    I2 = quad(lambda s: (-2 * kap * exp(-2 * s) - 4 * s - 4 * s ** 2 - 1 - kap ** 2)
              / D(s) / s, p1, method=method)
    cb = quad(lambda s: (kap ** 2 - 1 + 4 * s ** 2) * s ** 2 / D(s), p0 + p1[1:],
              method=method) / 6
    m2 = dict(mat)
    m2['c2'] = I1 + I2 - mp.euler
    m2['cb12'] = cb
    m2['T'] = cosh(pi * mat['tau'] / 2)
    return m2


def lambdas(tau, method='tanh-sinh'):
    """Lambda_c = int cos(tau t) sech t ln th t dt,
    Lambda_1s = int th t sin(tau t) sech t ln th t dt, by quadrature."""
    P = tpts()
    Lc = quad(lambda t: cos(tau * t) / cosh(t) * log(tanh(t)), P, method=method)
    L1 = quad(lambda t: tanh(t) * sin(tau * t) / cosh(t) * log(tanh(t)), P,
              method=method)
    return Lc, L1


def lambdas_hyp(tau):
    """the same from d/dlambda at lambda = 0 of
    int th^lambda(t) e^{i tau t} sech t dt
       = B(1/2 - i tau/2, lambda + 1) 2F1(lambda + 1, 1/2 - i tau/2; lambda + 3/2 - i tau/2; -1)
    (x = e^{-2t}); Lambda_c = Re d/dlambda (lambda -> lambda),
    Lambda_1s = Im d/dlambda (lambda -> lambda + 1)."""
    al = mpc(mpf(1) / 2, -tau / 2)

    def F(lam):
        return mp.beta(al, lam + 1) * mp.hyp2f1(lam + 1, al, lam + 1 + al, -1)
    d0 = mp.diff(F, 0)
    d1 = mp.diff(F, 1)
    return d0.real, d1.imag, F(0), F(1)


def tpts():
    return [0, mpf(1) / 2, 2, 8, 32, inf]


def fp_consts(tau, method='tanh-sinh'):
    """A_n (n <= 5), S_n, G_n (n <= 2) by direct quadrature."""
    T = cosh(pi * tau / 2)
    P = tpts()

    def half(F, n, sign):
        # (T/pi) int_0^oo th^n F(t) [e^{-i tau t} + sign (-1)^n e^{i tau t}] sech t dt
        s = sign * (-1) ** n
        re = quad(lambda t: tanh(t) ** n * F(t) * cos(tau * t) / cosh(t), P,
                  method=method) * (1 + s)
        im = -quad(lambda t: tanh(t) ** n * F(t) * sin(tau * t) / cosh(t), P,
                   method=method) * (1 - s)
        return T / pi * mpc(re, im)
    one = lambda t: mpf(1)
    lth = lambda t: log(tanh(t))
    A = [half(one, n, +1) for n in range(6)]
    S = [half(one, n, -1) for n in range(3)]
    G = [half(lth, n, +1) for n in range(3)]
    return dict(A=A, S=S, G=G, T=T, tau=tau)


def flat_punch(fc, chi, muh, B1, B2):
    """Coefficients c0, c1, c2 of the unit-width stick flat punch and its
    integrals (unit load, R-free).  Returns a dict."""
    tau, A, S, G = fc['tau'], fc['A'], fc['S'], fc['G']
    # M_1 = Re(c0 A1 + c1 A2 + c2 A3) with c0 = c00 + i tau mu', c1 = c10 + mu'
    c00 = 1j * (1 + B2 * (1 + tau ** 2) / 2)
    c10 = B2 * tau
    c2 = -1j * B2
    R0 = (c00 * A[1] + c10 * A[2] + c2 * A[3]).real
    K = (1j * tau * A[1] + A[2]).real
    M1 = (R0 + muh * K) / (1 - B1 * K)
    mup = muh + B1 * M1
    c0 = c00 + 1j * tau * mup
    c1 = c10 + mup
    cs = (c0, c1, c2)

    def mom(V, n):
        return sum(c * V[n + j] for j, c in enumerate(cs))
    out = dict(c=cs, mup=mup, M1=M1)
    out['P'] = mom(A, 0)                       # should be i
    out['M1chk'] = mom(A, 1).real
    out['sg1'] = mom(S, 0).real                # int q_1 sgn x
    out['lg2'] = mom(G, 0).imag                # int q_2 ln|x|
    out['x2q2'] = mom(A, 2).imag               # int x^2 q_2
    out['x3q1'] = mom(A, 3).real               # int x^3 q_1
    return out


def m_delta(fc, mat, cb12, eta, X, model, with_b12=True):
    """m delta(c) for the increment of width c = X a (a = 1), eta = a/h:
    the downward rigid displacement of the unit-load stick flat punch,
    m delta = -m v(0) = ln(h/c) + c_2 + b_2 (c/h)^2 int q^_2 x^2
              - int q^_2 ln|x| - chi (pi/2) int q^_1 sgn x - mu c M^_1
              - chi b_12 (c/h)^3 int q^_1 x^3   (order2 with b_12 only)."""
    eps = mat['cc'] * eta
    e = eta * X                                # c/h
    if model == 'paper':
        B1 = B2 = mpf(0)
    else:
        B1, B2 = 2 * mat['b1'] * e ** 2, 2 * mat['b2'] * e ** 2
    fp = flat_punch(fc, mat['chi'], eps * X, B1, B2)
    md = (-log(e) + mat['c2'] - fp['lg2'] - mat['chi'] * pi / 2 * fp['sg1']
          - eps * X * fp['M1'])
    if model != 'paper':
        md += mat['b2'] * e ** 2 * fp['x2q2']
        if with_b12:
            md -= cb12 * e ** 3 * fp['x3q1']
    return md, fp


def ts_rule(h, tmax):
    """tanh-sinh on [0, 1]: (dl, dr, w), dl, dr the distances to the ends."""
    out = []
    n = int(tmax / h)
    for j in range(-n, n + 1):
        t = j * h
        u = pi / 2 * sinh(t)
        out.append((1 / (1 + exp(-2 * u)), 1 / (1 + exp(2 * u)),
                    h * pi / 4 * cosh(t) / cosh(u) ** 2))
    return out


def cheb_antider(p):
    """coefficients (in T_k(2X - 1)) of int_0^X sum p_k T_k(2s - 1) ds"""
    n = len(p)
    q = list(p) + [mpf(0), mpf(0)]
    C = [mpf(0)] * (n + 1)
    for k in range(1, n + 1):
        prev = 2 * q[0] if k == 1 else q[k - 1]
        C[k] = (prev - q[k + 1]) / (2 * k)
    # value at u = -1 must be 0: T_k(-1) = (-1)^k
    C[0] = -sum(C[k] * (-1) ** k for k in range(1, n + 1))
    return [c / 2 for c in C]


def cheb_fit_roots(vals, Xs):
    """Chebyshev coefficients (T_k(2X - 1)) of the interpolant at the N roots"""
    N = len(vals)
    th = [mp.acos(2 * X - 1) for X in Xs]
    out = []
    for k in range(N):
        s = mpf(0)
        for v, t in zip(vals, th):
            s += v * cos(k * t)            # T_k(cos t)
        out.append(2 * s / N)
    out[0] /= 2
    return out


def cheb_deriv(coef):
    """coefficients of d/dX of sum coef_k T_k(2X - 1)"""
    n = len(coef)
    d = [mpf(0)] * (n + 1)
    for k in range(n - 1, 0, -1):
        d[k - 1] = d[k + 1] + 2 * k * coef[k]
    d[0] /= 2
    return [2 * x for x in d[:max(n - 1, 1)]]


class Traction:
    """q = q_1 + i q_2 of the frozen-slope solution on [-1, 1] from the
    solution formula (2.6) in the subtracted form of ref_stress.py,
        q(x) = -(B*/(pi i)) z(x) int (f~(v) - f~(x))/(z(v)(v - x)) dv,
    f~ = x rho + i (psi(|x|) + c)  (m = 1), z = sqrt(1 - v^2) e^{-i alpha(v)}."""

    def __init__(self, p, rho, c, tau, chi):
        big = max([fabs(x) for x in p] + [mpf(0)])
        p = list(p)
        while len(p) > 2 and fabs(p[-1]) < big * mpf(10) ** (-mp.dps - 5):
            p.pop()
        self.p, self.rho, self.c, self.tau, self.chi = p, rho, c, tau, chi
        self.Bs = 1 / (pi * (1 - chi ** 2))

    def psi(self, x):
        u = 2 * x - 1
        b1 = b2 = mpf(0)
        for ck in reversed(self.p[1:]):
            b1, b2 = 2 * u * b1 - b2 + ck, b1
        return u * b1 - b2 + self.p[0]

    def dd_psi(self, v, x):
        """(psi(|v|) - psi(|x|))/(v - x), v and x on the same side of 0"""
        s = 1 if v > 0 else -1
        if len(self.p) < 2:
            return mpf(0)
        u, u0 = 2 * fabs(v) - 1, 2 * fabs(x) - 1
        Tm, T = mpf(1), u
        Dm, D = mpf(0), mpf(1)
        acc = self.p[1] * D
        for k in range(1, len(self.p) - 1):
            Dm, D = D, 2 * T + 2 * u0 * D - Dm
            Tm, T = T, 2 * u * T - Tm
            acc += self.p[k + 1] * D
        return 2 * s * acc

    def inv_z(self, op, om):
        lp, lm = log(op), log(om)
        return exp(-(lp + lm) / 2) * expj(self.tau * (lp - lm) / 2)

    def Q(self, x, rule, xp, xm):
        """q(x), 0 < x < 1, with 1 + x = xp, 1 - x = xm exactly"""
        tot = mpc(0)
        psix = self.psi(x)
        for a, b in ((-1, 0), (0, x), (x, 1)):
            L = b - a
            for dl, dr, w in rule:
                dla, dra = L * dl, L * dr
                if a == -1:
                    v, op, om = -1 + dla, dla, 2 - dla
                elif b == 1:
                    v, op, om = 1 - dra, 2 - dra, dra
                else:
                    v = a + dla if dla < dra else b - dra
                    op, om = 1 + v, 1 - v
                if op <= 0 or om <= 0 or v == 0:
                    continue
                if a == x:
                    vx, dd = dla, self.dd_psi(v, x)
                elif b == x:
                    vx, dd = -dra, self.dd_psi(v, x)
                else:
                    vx = v - x
                    dd = (self.psi(fabs(v)) - psix) / vx
                tot += w * L * mpc(self.rho, dd) * self.inv_z(op, om)
        z = mp.sqrt(xp * xm) * expj(-self.tau * (log(xp) - log(xm)) / 2)
        return -(self.Bs / (pi * 1j)) * z * tot


def traction_moments(tr, hin, tin, hout, tout):
    """int_0^1 of q_2, q_2 ln x, q_1, x q_1, x^3 q_1, x^2 q_2 (nested tanh-sinh)"""
    rin = ts_rule(hin, tin)
    acc = [mpf(0)] * 6
    for dl, dr, w in ts_rule(hout, tout):
        x = dl if dl < dr else 1 - dr
        if dl == 0 or dr == 0:
            continue
        q = tr.Q(x, rin, 1 + x, dr)
        acc[0] += w * q.imag
        acc[1] += w * q.imag * log(dl)
        acc[2] += w * q.real
        acc[3] += w * x * q.real
        acc[4] += w * x ** 3 * q.real
        acc[5] += w * x ** 2 * q.imag
    return acc


_CM_CACHE = {}


def cauchy_moments(p, rho, c, tau, nmax, method='tanh-sinh'):
    """M_n = int x^n q dx (q = q_1 + i q_2), n <= nmax, of the bounded solution
    of S[q] = f~ = x rho + i (psi(|x|) + c) on [-1, 1], from the expansion of
    Phi(z) = (1/2 pi i) int q/(xi - z) at infinity:
        M_n = sum_{j=0}^{n} y_j G_{n+1-j},  G_k = (i T/pi) int t^k f~(t) conj W(t) dt,
    Y(z)/z = (1 - 1/z)^{1/2 + i tau/2} (1 + 1/z)^{1/2 - i tau/2} = sum y_j z^-j.
    G_0 = 0 is the solvability condition (2.7) (returned as well)."""
    T = cosh(pi * tau / 2)
    P = tpts()
    al, be = mpc(mpf(1) / 2, tau / 2), mpc(mpf(1) / 2, -tau / 2)
    y = [sum(mp.binomial(al, j) * (-1) ** j * mp.binomial(be, n - j)
             for j in range(n + 1)) for n in range(nmax + 1)]

    def psi(x):
        u = 2 * x - 1
        b1 = b2 = mpf(0)
        for ck in reversed(p[1:]):
            b1, b2 = 2 * u * b1 - b2 + ck, b1
        return u * b1 - b2 + p[0]

    def even_int(F, k):
        # int_-oo^oo th^k F(|th s|) e^{i tau s} sech s ds, F even
        if k % 2 == 0:
            return 2 * quad(lambda s: tanh(s) ** k * F(tanh(s)) * cos(tau * s)
                            / cosh(s), P, method=method)
        return 2j * quad(lambda s: tanh(s) ** k * F(tanh(s)) * sin(tau * s)
                         / cosh(s), P, method=method)
    one = lambda x: mpf(1)
    key = (tau, mp.prec, nmax, method)
    if key not in _CM_CACHE:
        _CM_CACHE[key] = [even_int(one, k) for k in range(nmax + 3)]
    E1 = _CM_CACHE[key]
    Gk = []
    for k in range(nmax + 2):
        v = rho * E1[k + 1] + 1j * c * E1[k] + 1j * even_int(psi, k)
        Gk.append(1j * T / pi * v)
    M = [sum(y[j] * Gk[n + 1 - j] for j in range(n + 1)) for n in range(nmax + 1)]
    return M, Gk[0]


def recip_u_integral(fp, Cu, tau, method='tanh-sinh'):
    """int_-1^1 q^_1 u dx for the flat punch fp, u(x) = int_0^x psi (odd),
    u = sum Cu_k T_k(2x - 1) on [0, 1]."""
    T = cosh(pi * tau / 2)
    P = tpts()

    def u(x):
        v = 2 * x - 1
        b1 = b2 = mpf(0)
        for ck in reversed(Cu[1:]):
            b1, b2 = 2 * v * b1 - b2 + ck, b1
        return v * b1 - b2 + Cu[0]
    U = []
    for n in range(3):
        if n % 2 == 0:
            U.append(-2j * T / pi * quad(lambda t: tanh(t) ** n * u(tanh(t)) * sin(tau * t)
                                         / cosh(t), P, method=method))
        else:
            U.append(2 * T / pi * quad(lambda t: tanh(t) ** n * u(tanh(t)) * cos(tau * t)
                                       / cosh(t), P, method=method))
    return sum(cn * Un for cn, Un in zip(fp['c'], U)).real
