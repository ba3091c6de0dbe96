#!/usr/bin/env python3
"""ref_approach.py -- independent reference values of the approach d of the
adhesive (full stick) parabolic punch on a thick strip, and of the contact
stiffness S = dP_2/dd, for model (1.4) (the paper's) and the O((a/h)^2)
model ("order2"); the integrals Lambda_c, Lambda_1s and the constants C, C_1
of the thick-strip law d = (P_2/m)[ln(h/a) + C + C_1 a/h + O((a/h)^2)].

    nice python3 ref_approach.py > ref_approach.txt      (one core, see the
                                                          run time in the output)

Python 3 + mpmath only (refsolver.py, approachlib.py next to this file).
Nothing of adhcoef is imported, linked, run or read.

Conventions: plane strain, m = pi E/(2(1 - nu^2)), kappa = 3 - 4 nu,
tau = ln(kappa)/pi, T = ch(pi tau/2), mu = chi c_12/h (< 0), y upward,
q_2 = -sigma_y > 0, q_1 = tau_xy on y = h, (1.1) and (1.4) as printed.
G = P_2/(m a^2/(2R)),  G_d = d/(a^2/(2R)),  G_S = S/m;  all three depend on
nu and eta = a/h only.

Definition.  On the contact v(x) = x^2/(2R) - d, d = -v(0).  From (1.1) at
x = 0 with the model's kernels,
    m v(0) = chi int q_1(xi) k_12(xi/h) dxi - int q_2(xi) k_2(xi/h) dxi,
    (1.4):   k_2 = -ln|z| + c_2,            k_12 = (pi/2) sgn z + c_12 z,
    order2:  k_2 = -ln|z| + c_2 + b_2 z^2,  k_12 = (pi/2) sgn z + c_12 z
             [+ b_12 z^3, see "b_12" below].
Sign check of this formula against (1.1): differentiating (1.1) with these
kernels (d/dx k_12((xi - x)/h) = -pi delta(xi - x) - c_12/h, d/dx k_2 =
1/(xi - x) - 2 b_2 (xi - x)/h^2) gives exactly (1.4) (and the order2
equations of refsolver.py, m v' + beta_2 x P_2 = ...); a normal load gives
v < 0 (k_2 > 0 near the load), so d > 0; the horizontal displacement of a
normal point load, u = -(1 - 2nu)(1 + nu) P sgn(x)/(2E), is Flamant's; and
the cross terms obey Betti's theorem.  The sign convention of the brief is
right.

b_12.  The order2 equations (refsolver.py: rho = 1/R + beta_2 P_2/m, c =
(mu P_2 + beta_1 M_1)/m) keep b_1, b_2 but not b_12 (its term in u' is
O((a/h)^3)).  Keeping b_12 z^3 in the k_12 of v only (as the brief asks) is
therefore one order beyond the model's own equations and not reciprocal.
Both are given: "G_d" with the b_12 term (the brief's definition), and
"G_d_nob12" with the kernels of the order2 equations themselves; their
difference is -2 chi b_12 eta^3 int x^3 q_1 dx (a = 1, m = 1).

Derivation of the increment and of delta(c) (model (1.4)).
  With Phi(z) = (1/2 pi i) int q/(xi - z), S[q] = -pi chi q + i PV int
  q/(xi - x) = -pi[(1 + chi) Phi+ + (1 - chi) Phi-]; the homogeneous problem
  Phi+ = -(1/kappa) Phi- has X(z) = (z - c)^(-1/2 + i tau/2)(z + c)^(-1/2 -
  i tau/2) ~ 1/z - i tau c/z^2 + (1 - tau^2) c^2/(2 z^3).  For q = (T/pi)
  W p, W = (c - x)^(-1/2 + i tau/2)(c + x)^(-1/2 - i tau/2), one finds Phi =
  (i/2pi)[p X - Pi], Pi the polynomial part of p X, hence S[q] = i Pi on the
  contact and m(v' + i u') = S[q] - mu P = -2 pi Phi - mu P outside.  The
  stick increment (S[q] = i mu on [-c, c], int q = i) is
      q_inc = (T/pi) W [i(1 + mu tau c) + mu x],
      q_1 = (T/pi)[mu x cos th + (1 + mu tau c) sin th]/sqrt(c^2 - x^2),
      q_2 = (T/pi)[(1 + mu tau c) cos th - mu x sin th]/sqrt(c^2 - x^2),
  th = (tau/2) ln((c + x)/(c - x)); outside, m(dv' + i du') = dP_2 (1 + mu
  tau c - i mu x) e^{-i theta}/sqrt(x^2 - c^2) (MATH.md).  With x = c th t
  (dx/sqrt(c^2 - x^2) = dt/ch t, th = tau t), int q_1 sgn x = (2T/pi)[mu c
  delta_1 + (1 + mu tau c) gamma_0], int x q_1 = (2T/pi) c [mu c delta_2 +
  (1 + mu tau c) gamma_1], int q_2 ln|x| = ln c + (2T/pi)[(1 + mu tau c)
  Lambda_c - mu c Lambda_1s]; with delta_1 = 1 - tau gamma_0, gamma_1 = tau
  delta_0, delta_2 = (1 - tau^2) delta_0/2, delta_0 = pi/(2T):
      m delta(c) = -m v_inc(0)
        = ln(h/c) + c_2 - (2T/pi) Lambda_c - chi T gamma_0
          - mu c [(2T/pi)(tau Lambda_c - Lambda_1s) + chi T + tau]
          - mu^2 c^2 (1 + tau^2)/2.
  (the mu^2 term is mu M_1 with M_1's own mu term.)  By superposition of the
  increments d(a) = int_0^a w(c) delta(c) dc, w = dP_2/dc, and since delta(c)
  does not depend on a, dd/da = w(a) delta(a): the stiffness is that of the
  stick flat punch of the current width, S = dP_2/dd = 1/delta(a) (checked
  below against finite differences of route (c)).
  order2: the increment must satisfy S[q] = i mu + beta_2 x + i beta_1 M_1
  (M_1 its own moment); with mu' = mu + beta_1 M_1,
      q = (T/pi) W [c0 + c1 x + c2 x^2],  c0 = i(1 + mu' tau c) + i beta_2
      (1 + tau^2) c^2/2, c1 = mu' + beta_2 tau c, c2 = -i beta_2
  (beta_2 (T/pi) W (x^2 + i tau c x - (1 + tau^2) c^2/2) has Pi = x and zero
  resultant), M_1 solved from its linear equation; delta*(c) then follows from
  the moments A_n, S_n, G_n of approachlib.py (direct quadrature).  With
  beta = 0 it reproduces the closed form above (checked).

Thick-strip law.  With w = (m c/(R delta_1))(1 + rho mu c + O(mu^2)), rho =
tau(1 + tau^2)/(1 - tau^2) (first order of the Volterra equation), and
int_0^a c^{j+1} ln(h/c) dc = a^{j+2}/(j+2) [ln(h/a) + 1/(j+2)], the ln(h/a)
separates exactly and m d/P_2 - ln(h/a) is a power series in mu a, whose first
two terms are the C and C_1 of the brief.  Checked numerically below by
extrapolation in eta (not only evaluated).

Routes.
 (b) d = int_0^a w(c) delta(c) dc: w from the first-kind Volterra equation of
     the increments (refsolver.Disc.solve_w: Chebyshev functions, direct
     exp-sinh quadrature of the kernels, collocation), delta closed form;
     order2: w = dP_2/dc from the Chebyshev interpolant of P_2 at the
     collocation points of the frozen-slope solution (solve_psi), delta* of
     the order2 increment.
 (c) Betti's reciprocal theorem with the unit-load stick flat punch q* of
     the same model on the final contact (u* = 0, v* = -delta(a) there):
         d = delta(a) P_2 + (1/2R) int q*_2 x^2 - int q*_1 u,
     u(x) = int_0^x psi, psi the frozen slope u' of the frozen-slope solution
     (solve_psi, a different equation than (b)'s).  The b_12 term needs
     int x^3 q_1, taken from the moments of the solution formula: with
     Phi ~ -sum M_n/(2 pi i z^{n+1}), M_n = sum_j y_j G_{n+1-j}, G_k = (i T/pi)
     int t^k f~ conj W (approachlib.cauchy_moments; M_0 = i P_2 and Re M_1 =
     M_1 of solve_psi are checked).
 (a) d directly from the tractions: q_1, q_2 from the solution formula (2.6)
     (subtracted Cauchy form of ref_stress.py) and nested tanh-sinh quadrature
     of m v(0) above (lower precision, a check of (b) and (c)).
Values printed: route (c) for G_d (both models); route (b) agrees (checks).

Resolutions: A = mp.dps 60, N = 64, kernel step 1/64; B = mp.dps 80, N = 80,
step 1/96 (those of ref_volterra.py).  digits = agreement of A and B minus 2
(cap 45).  The quadratures of the constants are mpmath tanh-sinh at the
working precision (Gauss-Legendre and hypergeometric forms as checks).
"""
import sys
import time
import os
sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from refsolver import (set_precision, material, Disc, cheb_eval, agree_digits,  # noqa: E402
                       fmt, frac, q2mpf)
from approachlib import (material_ext, lambdas, lambdas_hyp, fp_consts,  # noqa: E402
                         m_delta, cheb_antider, cheb_fit_roots, cheb_deriv,
                         cauchy_moments, recip_u_integral, Traction,
                         traction_moments)
from mpmath import (mp, mpf, pi, log, nstr, quad, matrix, lu_solve, fabs, cosh)  # noqa: E402

T0 = time.time()
RES = {'A': dict(dps=60, N=64, hq=mpf(1) / 64),
       'B': dict(dps=80, N=80, hq=mpf(1) / 96)}
POINTS = [('1/3', '1/10'), ('1/3', '1/2'), ('1/3', '1'), ('0', '1/2'),
          ('0', '9/10'), ('1/2', '1/2')]
NUS_L = ['0', '1/4', '1/3', '49/100', '1/2']
FIT_NU = ['1/3', '0']
FIT_ETA = [mpf(1) / (20 * 2 ** k) for k in range(8)]
FD_POINTS = [('1/3', '1/10'), ('0', '9/10'), ('1/2', '1/2')]
ROUTE_A = [('paper', '1/3', '1/10'), ('paper', '0', '9/10'), ('paper', '1/2', '1/2'),
           ('order2', '1/3', '1/2'), ('order2', '1/3', '1'), ('order2', '0', '9/10')]
if os.environ.get('REF_QUICK'):          # a fast smoke test, not the reference
    RES = {'A': dict(dps=30, N=20, hq=mpf(1) / 20), 'B': dict(dps=34, N=24, hq=mpf(1) / 24)}


def fr(s):
    return q2mpf(frac(s))


res = {}
checks = []
timing = {}


def chk(s):
    checks.append(s)


def law_constants(mat):
    """Lambda_c, Lambda_1s, C, C_1 of the brief's formulas"""
    tau, chi, T = mat['tau'], mat['chi'], mat['T']
    Lc, L1 = lambdas(tau)
    C = mat['c2'] + mpf(1) / 2 - 2 * T / pi * Lc - chi * T * mat['g0']
    rho = tau * (1 + tau ** 2) / (1 - tau ** 2)
    C1 = -mpf(2) / 3 * mat['cc'] * (2 * T / pi * (tau * Lc - L1) + chi * T + tau + rho / 6)
    return dict(Lc=Lc, L1=L1, C=C, C1=C1)


def route_b_paper(fc, mat, eta, V):
    f = lambda X: cheb_eval(V, X) * m_delta(fc, mat, mat['cb12'], eta, X, 'paper')[0]
    return 2 * quad(f, [0, mpf(1) / 2, 1])


def route_b_order2(fc, mat, eta, dz, S, with_b12):
    cf = cheb_fit_roots(S['Pall'][:-1], dz.Xs)
    w = cheb_deriv(cf)
    f = lambda X: cheb_eval(w, X) * m_delta(fc, mat, mat['cb12'], eta, X, 'order2',
                                            with_b12)[0]
    return 2 * quad(f, [0, mpf(1) / 2, 1]), cheb_eval(cf, 1) - S['P']


def route_c(fc, mat, eta, S, model):
    """G_d by reciprocity (kernels of the model's equations: no b_12), and
    the b_12 term from the moments"""
    md1, fp1 = m_delta(fc, mat, mat['cb12'], eta, 1, model, with_b12=False)
    Cu = cheb_antider(S['p'])
    d = md1 * S['P'] + fp1['x2q2'] / 2 - recip_u_integral(fp1, Cu, mat['tau'])
    return 2 * d, md1


def moments(mat, S):
    M, g0 = cauchy_moments(S['p'], S['rho'], S['c'], mat['tau'], 3)
    return M, g0


def solve_G_Gd(dz, fc, mat, eta, model, with_moments):
    """G and G_d (route c) at eta; order2 G_d with the b_12 term if asked"""
    eps = mat['cc'] * eta
    if model == 'paper':
        S = dz.solve_psi(eps, 0, 0)
    else:
        S = dz.solve_psi(eps, 2 * mat['b1'] * eta ** 2, 2 * mat['b2'] * eta ** 2)
    Gd, md1 = route_c(fc, mat, eta, S, model)
    out = dict(G=S['G'], Gd=Gd, md1=md1, S=S)
    if with_moments:
        M, g0 = moments(mat, S)
        out['M'] = M
        out['g0'] = g0
        out['Gd_b12'] = Gd - 2 * mat['cb12'] * eta ** 3 * M[3].real
    return out


SOL = {}
FITTRUNC = {}
for R in ('A', 'B'):
    cfg = RES[R]
    set_precision(cfg['dps'])
    # ---------------------------------------------------------- constants
    t1 = time.time()
    for nus in NUS_L:
        mat = material_ext(material(fr(nus)))
        lc = law_constants(mat)
        for k in ('Lc', 'L1', 'C', 'C1'):
            res[(R, 'const nu=%s %s' % (nus, {'Lc': 'Lambda_c', 'L1': 'Lambda_1s', 'C': 'C',
                                               'C1': 'C_1'}[k]))] = lc[k]
        res[(R, 'const nu=%s c_2' % nus)] = mat['c2']
        res[(R, 'const nu=%s chi_b12' % nus)] = mat['cb12']
        if R == 'B':
            mp.dps += 20
            a, b, F0, F1 = lambdas_hyp(mat['tau'])
            mp.dps -= 20
            chk('nu=%s (dps 80; hypergeometric form at dps 100): Lambda_c tanh-sinh - hypergeometric derivative = %s, Lambda_1s: %s; '
                'hypergeometric form at lambda = 0, 1 minus (delta_0 + i gamma_0), '
                '(delta_1 + i gamma_1): %s, %s' % (
                    nus, nstr(lc['Lc'] - a, 3), nstr(lc['L1'] - b, 3),
                    nstr(abs(F0 - (mat['d0'] + 1j * mat['g0'])), 3),
                    nstr(abs(F1 - (mat['d1'] + 1j * mat['tau'] * mat['d0'])), 3)))
            m2 = material_ext(mat, method='gauss-legendre')
            chk('nu=%s: Gauss-Legendre - tanh-sinh: c_2 %s, chi b_12 %s' % (
                nus, nstr(m2['c2'] - mat['c2'], 3), nstr(m2['cb12'] - mat['cb12'], 3)))
            if nus == '1/2':
                chk('nu=1/2: Lambda_c + (pi/2) ln 2 = %s, Lambda_1s = %s' % (
                    nstr(lc['Lc'] + pi / 2 * log(2), 3), nstr(lc['L1'], 3)))
    timing[(R, 'constants')] = time.time() - t1

    for nus in ('1/3', '0', '1/2'):
        t1 = time.time()
        mat = material_ext(material(fr(nus)))
        tau = mat['tau']
        fc = fp_consts(tau)
        dz = Disc(mat, cfg['N'], cfg['hq'])
        lc = law_constants(mat)
        if R == 'B':
            chk('nu=%s: quadrature moments of W: A_0 - 1 = %s, A_1 + i tau = %s, '
                'A_2 - (1 - tau^2)/2 = %s' % (
                    nus, nstr(abs(fc['A'][0] - 1), 3), nstr(abs(fc['A'][1] + 1j * tau), 3),
                    nstr(abs(fc['A'][2] - (1 - tau ** 2) / 2), 3)))
        for n_, e_ in POINTS:
            if n_ != nus:
                continue
            eta = fr(e_)
            eps = mat['cc'] * eta
            base = 'nu=%s eta=%s' % (nus, e_)
            # ---------------- model (1.4)
            G, V = dz.solve_w(eps)
            Gd_b = route_b_paper(fc, mat, eta, V)
            o = solve_G_Gd(dz, fc, mat, eta, 'paper', True)
            res[(R, 'approach paper %s G' % base)] = G
            res[(R, 'approach paper %s G_d' % base)] = o['Gd']
            res[(R, 'approach paper %s G_S' % base)] = 1 / o['md1']
            SOL[(R, 'paper', base)] = o
            # closed form of MATH.md for m delta(a)
            T = mat['T']
            mdm = (-log(eta) + mat['c2'] - 2 * T / pi * lc['Lc'] - mat['chi'] * T * mat['g0']
                   - eps * (2 * T / pi * (tau * lc['Lc'] - lc['L1']) + mat['chi'] * T + tau)
                   - eps ** 2 * (1 + tau ** 2) / 2)
            chk('res %s paper %s: G_d route (c) %s; route (b) - (c) = %s; G w-form - '
                'psi-form = %s; m delta(a) moments - closed form = %s; M_0 - i P_2 = %s, '
                'Re M_1 - M_1 = %s, condition (2.7) G_0 = %s' % (
                    R, base, nstr(o['Gd'], 30), nstr(Gd_b - o['Gd'], 3), nstr(G - o['G'], 3),
                    nstr(o['md1'] - mdm, 3), nstr(abs(o['M'][0] - 1j * o['S']['P']), 3),
                    nstr(o['M'][1].real - o['S']['M'], 3), nstr(abs(o['g0']), 3)))
            if nus == '1/2':
                cf = -log(eta) + log(2) + mpf(1) / 2 + mat['c2']
                chk('res %s paper nu=1/2 eta=%s: G - 1 = %s; G_d - [ln(2h/a) + 1/2 + c_2] = %s; '
                    'predicted by the mu^2 term: -(chi c_12 eta)^2/4 = %s; residual %s' % (
                        R, e_, nstr(G - 1, 3), nstr(o['Gd'] - cf, 20),
                        nstr(-eps ** 2 / 4, 20), nstr(o['Gd'] - cf + eps ** 2 / 4, 3)))
            # ---------------- order2
            o2 = solve_G_Gd(dz, fc, mat, eta, 'order2', True)
            SOL[(R, 'order2', base)] = o2
            Gd_b2, pint = route_b_order2(fc, mat, eta, dz, o2['S'], False)
            Gd_b2b, _ = route_b_order2(fc, mat, eta, dz, o2['S'], True)
            md1b, _ = m_delta(fc, mat, mat['cb12'], eta, 1, 'order2', with_b12=True)
            res[(R, 'approach order2 %s G' % base)] = o2['G']
            res[(R, 'approach order2 %s G_d' % base)] = o2['Gd_b12']
            res[(R, 'approach order2 %s G_d_nob12' % base)] = o2['Gd']
            res[(R, 'approach order2 %s G_S' % base)] = 1 / md1b
            res[(R, 'approach order2 %s G_S_nob12' % base)] = 1 / o2['md1']
            chk('res %s order2 %s: G_d_nob12 route (c) %s; route (b) - (c) = %s '
                '(interpolant P_2(a) - P_2 = %s); with b_12: (c) %s, route (b) - (c) = %s; '
                'M_0 - i P_2 = %s, Re M_1 - M_1 = %s' % (
                    R, base, nstr(o2['Gd'], 30), nstr(Gd_b2 - o2['Gd'], 3), nstr(pint, 3),
                    nstr(o2['Gd_b12'], 30), nstr(Gd_b2b - o2['Gd_b12'], 3),
                    nstr(abs(o2['M'][0] - 1j * o2['S']['P']), 3),
                    nstr(o2['M'][1].real - o2['S']['M'], 3)))
            # ---------------- stiffness by finite differences (resolution A)
            if R == 'A' and (n_, e_) in FD_POINTS:
                hstep = mpf(10) ** -6
                for model in ('paper', 'order2'):
                    vals = {}
                    for k in (-2, -1, 1, 2):
                        ok = solve_G_Gd(dz, fc, mat, eta * (1 + k * hstep), model,
                                        model == 'order2')
                        vals[k] = (ok['G'], ok['Gd_b12'] if model == 'order2' else ok['Gd'])
                    o_ = o if model == 'paper' else o2
                    Gd0 = o_['Gd'] if model == 'paper' else o_['Gd_b12']
                    der = [(8 * (vals[1][j] - vals[-1][j]) - (vals[2][j] - vals[-2][j]))
                           / (12 * hstep) for j in (0, 1)]      # d/d(ln eta)
                    GS_fd = (2 * o_['G'] + der[0]) / (2 * Gd0 + der[1])
                    GS = res[(R, 'approach %s %s G_S' % (model, base))]
                    chk('res A %s %s: G_S = 1/(m delta(a)) = %s; finite differences '
                        '(2G + eta G\')/(2G_d + eta G_d\') of route (c), 5-point, step '
                        '1e-6 in ln eta: %s, difference %s' % (
                            model, base, nstr(GS, 25), nstr(GS_fd, 25), nstr(GS_fd - GS, 3)))
        # ---------------------------------------------------- small-eta law
        if nus in FIT_NU:
            Fs = []
            Fs2 = []
            for eta in FIT_ETA:
                G, V = dz.solve_w(mat['cc'] * eta)
                Gd = route_b_paper(fc, mat, eta, V)
                Fs.append(Gd / G + log(eta))
                if R == 'A' and nus == '1/3':
                    o2 = solve_G_Gd(dz, fc, mat, eta, 'order2', False)
                    Fs2.append(o2['Gd'] / o2['G'] + log(eta))

            def polyfit(xs, ys):
                n = len(xs)
                M = matrix(n, n)
                for i in range(n):
                    for j in range(n):
                        M[i, j] = xs[i] ** j
                return lu_solve(M, matrix(ys))
            cf = polyfit(FIT_ETA, Fs)
            cf3 = polyfit(FIT_ETA[:3], Fs[:3])
            cf7 = polyfit(FIT_ETA[1:], Fs[1:])
            for j, q in enumerate(('C', 'C_1', 'C_2')):
                res[(R, 'law paper nu=%s fit %s' % (nus, q))] = cf[j]
                FITTRUNC[(R, 'law paper nu=%s fit %s' % (nus, q))] = cf7[j]
            chk('res %s nu=%s (1.4), m d/P_2 - ln(h/a) at eta = 1/20 ... 1/2560 (8 values), '
                'degree-7 fit: C_fit - C = %s, C1_fit - C_1 = %s (C = %s, C_1 = %s), '
                'C_2 ~ %s; quadratic through eta = 1/20, 1/40, 1/80: C - C = %s, '
                'C_1 - C_1 = %s; degree-6 fit without eta = 1/20 minus degree-7: C %s, C_1 %s, '
                'C_2 %s' % (
                    R, nus, nstr(cf[0] - lc['C'], 3), nstr(cf[1] - lc['C1'], 3),
                    nstr(lc['C'], 20), nstr(lc['C1'], 20), nstr(cf[2], 12),
                    nstr(cf3[0] - lc['C'], 3), nstr(cf3[1] - lc['C1'], 3),
                    nstr(cf7[0] - cf[0], 3), nstr(cf7[1] - cf[1], 3), nstr(cf7[2] - cf[2], 3)))
            for eta, F in zip(FIT_ETA[:3], Fs[:3]):
                chk('res %s nu=%s eta=1/%d (1.4): m d/P_2 - ln(h/a) - C - C_1 eta = %s '
                    '(/eta^2: %s)' % (R, nus, int(mp.nint(1 / eta)), nstr(F - lc['C'] - lc['C1'] * eta, 6),
                                      nstr((F - lc['C'] - lc['C1'] * eta) / eta ** 2, 8)))
            if Fs2:
                cf2 = polyfit(FIT_ETA, Fs2)
                chk('res A nu=%s order2 (no b_12), same fit: C_fit - C = %s, '
                    'C1_fit - C_1 = %s, C_2 ~ %s' % (nus, nstr(cf2[0] - lc['C'], 3),
                                                     nstr(cf2[1] - lc['C1'], 3),
                                                     nstr(cf2[2], 12)))
        timing[(R, nus)] = time.time() - t1

# --------------------------------------------------- route (a), nested quadrature
t1 = time.time()
mp.dps = 24
for model, n_, e_ in ROUTE_A:
    base = 'nu=%s eta=%s' % (n_, e_)
    eta = fr(e_)
    if True:
        o = SOL[('B', model, base)]
        mat = material_ext(material(fr(n_)))
        S = o['S']
        tr = Traction(S['p'], S['rho'], S['c'], mat['tau'], mat['chi'])
        acc = traction_moments(tr, mpf(1) / 16, mpf('4.0'), mpf(1) / 16, mpf('3.7'))
        I = [2 * v for v in acc]
        mv0 = (mat['chi'] * pi / 2 * I[2] + mat['cc'] * eta * I[3] + I[1]
               - (-log(eta) + mat['c2']) * I[0])
        if model == 'order2':
            mv0 -= mat['b2'] * eta ** 2 * I[5]
            mv0b = mv0 + mat['cb12'] * eta ** 3 * I[4]
            chk('route (a) order2 %s (dps 24, nested tanh-sinh step 1/16): G_d %s, - route (c) '
                '= %s; G_d_nob12 - route (c) = %s; int q_2 - P_2 = %s, int x^3 q_1 - '
                'Re M_3 = %s' % (base, nstr(-2 * mv0b, 20), nstr(-2 * mv0b - o['Gd_b12'], 3),
                                 nstr(-2 * mv0 - o['Gd'], 3), nstr(I[0] - S['P'], 3),
                                 nstr(I[4] - o['M'][3].real, 3)))
        else:
            chk('route (a) paper %s (dps 24, nested tanh-sinh step 1/16): G_d %s, - route (c) '
                '= %s; int q_2 - P_2 = %s, int x q_1 - M_1 = %s' % (
                    base, nstr(-2 * mv0, 20), nstr(-2 * mv0 - o['Gd'], 3),
                    nstr(I[0] - S['P'], 3), nstr(I[3] - S['M'], 3)))
timing['route a'] = time.time() - t1

# ------------------------------------------------------------------- output
set_precision(80)
order = []
for nus in NUS_L:
    for q in ('Lambda_c', 'Lambda_1s', 'c_2', 'chi_b12', 'C', 'C_1'):
        order.append('const nu=%s %s' % (nus, q))
for n_, e_ in POINTS:
    base = 'nu=%s eta=%s' % (n_, e_)
    for q in ('G', 'G_d', 'G_S'):
        order.append('approach paper %s %s' % (base, q))
    for q in ('G', 'G_d', 'G_d_nob12', 'G_S', 'G_S_nob12'):
        order.append('approach order2 %s %s' % (base, q))
for nus in FIT_NU:
    for q in ('C', 'C_1', 'C_2'):
        order.append('law paper nu=%s fit %s' % (nus, q))
lines = []
for k in order:
    a, b = res[('A', k)], res[('B', k)]
    d = agree_digits(a, b, cap=45)
    if ('B', k) in FITTRUNC:
        d = min(d, agree_digits(FITTRUNC[('B', k)], b, cap=45))
    lines.append('%s %s %d' % (k, fmt(b, max(d + 3, 20) if d < 42 else 45), d))

P = print
P('# ref_approach.txt -- reference values for adhcoef (tests/strip/ref): the approach d')
P('# and the stiffness S = dP_2/dd of the stick parabolic punch on a thick strip, models')
P('# (1.4) and O((a/h)^2) ("order2"), and the constants of the thick-strip law.')
P('# Computed by ref_approach.py with Python 3 + mpmath (refsolver.py, approachlib.py),')
P('# independently of adhcoef: no adhcoef code, library, CLI or output was used or read;')
P('# no gamma_n, delta_n recurrence and no power series (the solutions are Chebyshev')
P('# collocations with kernel integrals by direct quadrature, the constants direct')
P('# quadratures of their defining integrals).')
P('#')
P('# Definitions (plane strain, m = pi E/(2(1 - nu^2)), R the punch radius, eta = a/h):')
P('#   v(x) = x^2/(2R) - d on the contact, d = -v(0) > 0, with m v(0) = chi int q_1 k_12(xi/h)')
P('#   - int q_2 k_2(xi/h) (the sign of (1.1), re-derived: see ref_approach.py), each model')
P('#   with its own kernels: (1.4): k_2 = -ln|z| + c_2, k_12 = (pi/2)sgn z + c_12 z;')
P('#   order2: k_2 += b_2 z^2 and k_12 += b_12 z^3 in "G_d" (the brief\'s definition) or')
P('#   without b_12 in "G_d_nob12" (the kernels of the order2 equations themselves, which')
P('#   keep b_1, b_2 but not b_12; only this one is reciprocal).')
P('#   G = P_2/(m a^2/(2R)), G_d = d/(a^2/(2R)), G_S = S/m with S = dP_2/dd; S = 1/delta(a),')
P('#   delta(a) the rigid displacement of the unit-load stick flat punch of the current')
P('#   width in the same model (exact for the incremental stick solution: dd/da = w delta(a)).')
P('#   d for E = 1, R = 1, h given: d = (a^2/2) G_d, a = eta h.')
P('#   const: Lambda_c = int_0^oo cos(tau t) sech t ln th t dt, Lambda_1s = int_0^oo th t')
P('#   sin(tau t) sech t ln th t dt, c_2 and chi b_12 = -(chi/6) int (L_12 - 1) s^2 ds of')
P('#   MATH.md, C = c_2 + 1/2 - (2T/pi) Lambda_c - chi T gamma_0, C_1 = -(2/3) chi c_12')
P('#   [(2T/pi)(tau Lambda_c - Lambda_1s) + chi T + tau + rho/6], rho = tau(1 + tau^2)/(1 - tau^2),')
P('#   T = ch(pi tau/2).  law paper nu=N fit C|C_1|C_2: the coefficients of')
P('#   m d/P_2 - ln(h/a) = C + C_1 eta + C_2 eta^2 + ... fitted to the computed d of (1.4).')
P('#')
P('# Methods (details and derivations at the top of ref_approach.py):')
P('#   (b) d = int_0^a w(c) delta(c) dc, w = dP_2/dc from the Volterra equation of the')
P('#       increments (order2: from P_2(c) of the frozen-slope solution), delta(c) in')
P('#       closed form (derived; (1.4): m delta = ln(h/c) + c_2 - (2T/pi)Lambda_c - chi T')
P('#       gamma_0 - mu c[(2T/pi)(tau Lambda_c - Lambda_1s) + chi T + tau] - mu^2 c^2(1 + tau^2)/2).')
P('#   (c) Betti: d = delta(a) P_2 + (1/2R) int q*_2 x^2 - int q*_1 u, q* the unit stick flat')
P('#       punch of the final width, u = int psi from the frozen-slope solution; the b_12')
P('#       term from the moment int x^3 q_1 of the solution formula (Cauchy integral at oo).')
P('#   (a) nested quadrature of m v(0) over the tractions of the solution formula (2.6).')
P('#   Values printed: route (c), resolution B.')
P('# Resolution A: mp.dps 60, N = 64 Chebyshev functions, kernel quadrature step 1/64.')
P('# Resolution B: mp.dps 80, N = 80, step 1/96.  digits = agreement of A and B minus 2')
P('# (cap 45).  Routes (b), (c) agree to the residuals below, (a) to ~20 digits.')
P('# law ... fit: digits = the smaller of the A/B agreement and the agreement of the')
P('# degree-7 fit (8 values) with the degree-6 fit (7 values), minus 2.')
P('#')
P('# FINDINGS')
P('#  1. nu = 1/2: for model (1.4) with full stick the closed form d = (P/m)[ln(2h/a) + 1/2 + c_2]')
P('#     does NOT hold exactly: chi c_12 stays finite (-0.6377) at nu = 1/2, so mu != 0, the')
P('#     increments carry q_1 = (mu/pi) x/sqrt(c^2 - x^2), M_1 = mu c^2/2, and')
P('#     m delta(c) = ln(2h/c) + c_2 - mu^2 c^2/2;  with G = 1 (w = m c/R):')
P('#         d = (P/m)[ln(2h/a) + 1/2 + c_2 - (chi c_12 a/h)^2/4]      (exact for (1.4)).')
P('#     The printed closed form is right to O(eta) (C_1 = 0 at nu = 1/2) and is the')
P('#     frictionless result; the difference is O((a/h)^2) (checked below to ~1e-70).')
P('#  2. The brief\'s C and C_1 hold: the extrapolated coefficients of m d/P_2 - ln(h/a) agree')
P('#     with them to the residuals below (nu = 1/3 and 0).  The order2 model has the same')
P('#     C and C_1.')
P('#  3. The order2 model\'s equations do not contain b_12; with b_12 z^3 in k_12 of v only,')
P('#     G_d differs from G_d_nob12 by -2 chi b_12 eta^3 int x^3 q_1 (a = 1, m = 1), which is')
P('#     O(eta^3), beyond the model\'s order (0.04 % of G_d at nu = 1/3, eta = 1/2, 2.2 %')
P('#     at eta = 1, where the order2 model itself is far outside its range: G = 3.28')
P('#     against 0.98 for (1.4)).')
P('#')
P('# Checks:')
for c in checks:
    P('#   ' + c)
P('#')
P('# run time: %.0f s on one core (%s)' % (time.time() - T0, ', '.join(
    '%s %.0f s' % (k if isinstance(k, str) else '/'.join(k), v) for k, v in timing.items())))
for l in lines:
    P(l)
