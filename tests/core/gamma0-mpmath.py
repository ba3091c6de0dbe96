#!/usr/bin/env python3
"""gamma0-mpmath.py -- tests/core/gamma0-mpmath.txt, the reference of t-gamma0.

gamma_0 for nu = 3/10 in plane strain: tau = ln(3 - 4 nu)/pi = ln(9/5)/pi and
gamma_0 = (1/2) Im[psi((1 + i tau)/4) - psi((3 + i tau)/4)] (docs/math.md),
by mpmath's digamma (the Euler-Maclaurin/Stirling series with Bernoulli
numbers, independent of the CVZ sum the library uses), printed with 8010
significant digits from an 8030-digit evaluation.  Takes about half an hour:

    python3 tests/core/gamma0-mpmath.py > tests/core/gamma0-mpmath.txt
"""
from mpmath import mp, mpf, mpc, psi, log, pi

DIGITS = 8010
mp.dps = DIGITS + 20
tau = log(mpf(9) / 5) / pi
g = (psi(0, mpc(1, tau) / 4) - psi(0, mpc(3, tau) / 4)).imag / 2
print(mp.nstr(g, DIGITS, strip_zeros=False))
