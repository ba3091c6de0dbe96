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

"""ref-values.py -- tests/python/ref-values.txt, the quadratures of test_adhcoef.py.

gamma_n and delta_n for nu = 3/10, 0 and 49/100 (plane strain), n = 0..13,
by mpmath's quadrature (tanh-sinh, on [0, 2], [2, 10], [10, oo]) of their
integrals int_0^oo th^n(s) {sin, cos}(tau s)/ch(s) ds at 45 digits, with
tau = ln(kappa)/pi, kappa = 3 - 4 nu: nothing of libadhcoef is used.
One line per n: "nu n gamma_n delta_n", each printed with 50 significant
digits (the 45-digit numbers exactly enough to read them back).  Takes
about ten seconds; test_adhcoef.py computes A_n^0, r_k and A_k^+ from
these by the formulas of docs/math.md.

    python3 tests/python/ref-values.py > tests/python/ref-values.txt
"""
import fractions

import mpmath

NUS = ("3/10", "0", "49/100")
NMAX = 12            # test_values' N; gamma_{N+1}, delta_{N+1} for r_k, A_k^+
mpmath.mp.dps = 45

print("# gamma_n, delta_n by mpmath.quad at 45 digits: tests/python/ref-values.py")
for nu in NUS:
    f = fractions.Fraction(nu)
    kappa = 3 - 4 * mpmath.mpf(f.numerator) / f.denominator
    tau = mpmath.log(kappa) / mpmath.pi
    for n in range(NMAX + 2):
        g = mpmath.quad(lambda s: mpmath.tanh(s) ** n * mpmath.sin(tau * s)
                        / mpmath.cosh(s), [0, 2, 10, mpmath.inf])
        d = mpmath.quad(lambda s: mpmath.tanh(s) ** n * mpmath.cos(tau * s)
                        / mpmath.cosh(s), [0, 2, 10, mpmath.inf])
        print(nu, n, mpmath.nstr(g, 50, strip_zeros=False),
              mpmath.nstr(d, 50, strip_zeros=False))
