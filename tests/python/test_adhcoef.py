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

"""Tests of the Python bindings (python/adhcoef).

References that share no code with libadhcoef:
- gamma_n, delta_n by mpmath's quadrature of their integrals
  int_0^oo th^n(s) {sin, cos}(tau s)/ch(s) ds at 45 digits, tau = ln(kappa)/pi,
  read from ref-values.txt (written by ref-values.py, which does them);
- delta_0 = (pi/2)/ch(pi tau/2) in closed form;
- A_n^0 and r_k, A_k^+ from those by the formulas of docs/math.md, in mpmath;
- the invariant (k+1)(gamma_k gamma_{k+1} + delta_k delta_{k+1}) = delta_0;
- exact values at nu = 1/2 (tau = 0): A_2^0 = -1, everything else 0.
Exit status: 0 pass, 1 fail, 77 skip (no mpmath).
"""

import decimal
import fractions
import os
import sys

try:
    import mpmath
except ImportError:
    print("skip: no mpmath")
    sys.exit(77)

import adhcoef

failures = 0


def fail(msg):
    global failures
    failures += 1
    print("FAIL " + msg)


mpmath.mp.dps = 45
_refs = {}


def reference(nu, nmax):
    if (nu, nmax) not in _refs:
        _refs[(nu, nmax)] = _reference(nu, nmax)
    return _refs[(nu, nmax)]


def _quadratures():
    """{nu: (gamma, delta)} from ref-values.txt beside this file."""
    q = {}
    with open(os.path.join(os.path.dirname(os.path.abspath(__file__)),
                           "ref-values.txt")) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            nu, n, g, d = line.split()
            gs, ds = q.setdefault(nu, ([], []))
            if int(n) != len(gs):
                sys.exit("FAIL ref-values.txt: nu = %s, n = %s out of order" % (nu, n))
            gs.append(mpmath.mpf(g))
            ds.append(mpmath.mpf(d))
    return q


def _reference(nu, nmax):
    kappa = 3 - 4 * mpmath.mpf(fractions.Fraction(nu).numerator) \
        / fractions.Fraction(nu).denominator
    tau = mpmath.log(kappa) / mpmath.pi
    if "q" not in _refs:
        _refs["q"] = _quadratures()
    if nu not in _refs["q"] or len(_refs["q"][nu][0]) < nmax + 2:
        sys.exit("FAIL ref-values.txt lacks nu = %s, n = 0..%d "
                 "(tests/python/ref-values.py writes it)" % (nu, nmax + 1))
    g, d = (x[:nmax + 2] for x in _refs["q"][nu])
    A = [None, -tau * d[0] / d[1], -d[0] / (2 * d[1] * d[2])]
    for n in range(3, nmax + 1):
        A.append(-(tau * d[n - 1] - g[n]) * A[n - 1] / d[n])
    return tau, g, d, A


def close(x, ref, digits):
    """x (a Decimal of `digits` digits) is ref rounded, within one unit."""
    x = mpmath.mpf(str(x))
    if ref == 0:
        return x == 0
    return abs(x - ref) <= abs(ref) * mpmath.mpf(10) ** (1 - digits)


def test_values():
    for nu in ("3/10", "0", "49/100"):
        rows = adhcoef.values(nu=nu, nmax=12, digits=30)
        tau, g, d, A = reference(nu, 12)
        if [r["n"] for r in rows] != list(range(13)):
            fail("nu = %s: rows are not n = 0..12" % nu)
        for r in rows:
            n = r["n"]
            for k in ("gamma", "delta"):
                if not isinstance(r[k], decimal.Decimal):
                    fail("nu = %s: %s_%d is not a Decimal" % (nu, k, n))
            if len(r["delta"].as_tuple().digits) != 30:
                fail("nu = %s: delta_%d has not 30 digits: %s" % (nu, n, r["delta"]))
            if not close(r["gamma"], g[n], 30) or not close(r["delta"], d[n], 30):
                fail("nu = %s: gamma/delta_%d = %s, %s; quadrature %s, %s"
                     % (nu, n, r["gamma"], r["delta"], g[n], d[n]))
            if n == 0:
                if r["A0"] is not None:
                    fail("A0 at n = 0 must be None")
            elif not close(r["A0"], A[n], 30):
                fail("nu = %s: A0_%d = %s, reference %s" % (nu, n, r["A0"], A[n]))
            has_rk = n >= 3 and n % 2 == 1
            if has_rk != (r["r"] is not None) or has_rk != (r["Aplus"] is not None):
                fail("nu = %s: r/Aplus presence wrong at n = %d" % (nu, n))
            if has_rk:
                f = (n + 1) * d[n] / d[0] * A[n]
                if not close(r["r"], f * (g[n + 1] - tau * d[n]), 30) \
                        or not close(r["Aplus"], f * (d[n + 1] + tau * g[n]), 30):
                    fail("nu = %s: r/Aplus_%d" % (nu, n))
        # the invariant, on the Decimals themselves
        d0 = mpmath.mpf(str(rows[0]["delta"]))
        for k in range(1, 12):
            s = (k + 1) * (mpmath.mpf(str(rows[k]["gamma"])) * mpmath.mpf(str(rows[k + 1]["gamma"]))
                           + mpmath.mpf(str(rows[k]["delta"])) * mpmath.mpf(str(rows[k + 1]["delta"])))
            if abs(s - d0) > mpmath.mpf(10) ** -27:
                fail("nu = %s: invariant at k = %d: %s vs %s" % (nu, k, s, d0))


def test_exact():
    rows = adhcoef.values(nu="1/2", nmax=5, digits=10)
    if rows[2]["A0"] != -1 or rows[3]["gamma"] != 0 or rows[5]["r"] != 0:
        fail("nu = 1/2: A_2^0 = -1, gamma_n = r_k = 0 exactly: got %s" % rows)


def test_value():
    tau, g, d, A = reference("3/10", 12)
    # double, round to nearest: the float nearest to the reference
    x = adhcoef.value("delta", 0, nu="3/10")
    want = float(mpmath.pi / 2 / mpmath.cosh(mpmath.log(mpmath.mpf(9) / 5) / 2))
    if not isinstance(x, float) or x != want:
        fail("value delta_0 (double) = %r, closed form %r" % (x, want))
    for prec in (24, 64, 113):   # the reference has about 150 bits
        for q, ref in (("A0", A[12]), ("gamma", g[11]), ("delta", d[3])):
            n = {"A0": 12, "gamma": 11, "delta": 3}[q]
            lo = adhcoef.value(q, n, nu="3/10", prec=prec, rnd="D")
            hi = adhcoef.value(q, n, nu="3/10", prec=prec, rnd="U")
            ne = adhcoef.value(q, n, nu="3/10", prec=prec, rnd="N")
            if not (lo < ref < hi):
                fail("%s_%d at %d bits: [%s, %s] does not bracket %s"
                     % (q, n, prec, lo, hi, ref))
            ulp = mpmath.ldexp(1, int(mpmath.floor(mpmath.log(abs(ref), 2))) + 1 - prec)
            if hi - lo > ulp * 1.0000001:
                fail("%s_%d at %d bits: RNDD and RNDU more than an ulp apart" % (q, n, prec))
            if ne not in (lo, hi) or abs(ne - ref) > ulp / 2:
                fail("%s_%d at %d bits: RNDN %s not the nearest" % (q, n, prec, ne))


def test_constants():
    c = adhcoef.constants(nu="3/10", digits=25)
    if c["kappa"] != fractions.Fraction(9, 5) or c["chi"] != fractions.Fraction(2, 7):
        fail("constants: kappa, chi = %s, %s" % (c["kappa"], c["chi"]))
    tau = mpmath.log(mpmath.mpf(9) / 5) / mpmath.pi
    if not close(c["tau"], tau, 25):
        fail("constants: tau = %s, ln(9/5)/pi = %s" % (c["tau"], tau))
    d0 = mpmath.pi / 2 / mpmath.cosh(mpmath.pi * tau / 2)
    if not close(c["delta0"], d0, 25):
        fail("constants: delta0 = %s, closed form %s" % (c["delta0"], d0))
    if c["c12"] is None or c["chi_c12"] is None:
        fail("constants: c12 must be defined at nu = 3/10")
    if adhcoef.constants(nu="1/2", digits=10)["c12"] is not None:
        fail("constants: c12 must be None at kappa = 1")
    # every constant `adhcoef constants` prints, as many as the library
    # fills (a count of 8 kernel constants overflowed its array at 12)
    names = ["kappa", "chi", "tau", "delta0", "gamma0", "delta1",
             "inv_delta1", "c1", "c2", "c12", "chi_c12", "b1", "b2", "b12",
             "chi_b12", "Lambda_c", "Lambda_1s", "C", "C1"]
    if list(c) != names:
        fail("constants: names %s, want %s" % (list(c), names))
    if adhcoef.constants(tau=1, digits=10)["C1"] is not None:
        fail("constants: C1 must be None at tau >= 1")


def test_errors():
    cases = [
        (lambda: adhcoef.values(nu="0.7", nmax=3, digits=5), ValueError, "out of range"),
        (lambda: adhcoef.values(nu="zero", nmax=3, digits=5), ValueError, "not a number"),
        (lambda: adhcoef.values(nu=0.3, nmax=3, digits=5), TypeError, "exact"),
        (lambda: adhcoef.values(nu="1/3", kappa="2", nmax=3, digits=5), ValueError, "exactly one"),
        (lambda: adhcoef.values(nu="1/3", nmax=-1, digits=5), ValueError, "nmax"),
        (lambda: adhcoef.value("A0", 0, nu="1/3"), ValueError, "outside the range"),
        (lambda: adhcoef.value("r", 4, nu="1/3"), ValueError, "outside the range"),
        (lambda: adhcoef.value("x", 4, nu="1/3"), ValueError, "q must be"),
        (lambda: adhcoef.values(tau="7", nmax=3, digits=5), ValueError, "beyond the supported limit"),
        # precisions MPFR would abort on: refused by adh_prec_check first
        (lambda: adhcoef.value("A0", 2, nu="1/3", prec=0), ValueError, "below MPFR's least precision"),
        (lambda: adhcoef.value("A0", 2, nu="1/3", prec=2 ** 70), ValueError, "beyond the limit"),
    ]
    for f, exc, text in cases:
        try:
            f()
        except exc as e:
            if text not in str(e):
                fail("error message %r lacks %r" % (str(e), text))
        except Exception as e:
            fail("expected %s, got %r" % (exc.__name__, e))
        else:
            fail("expected %s (%s), got no error" % (exc.__name__, text))


def test_load_stress():
    # docs/math.md's table (nu = 1/3, E = R = a = 1, h = 10), values of
    # independent solutions: (1.4) 0.920496, O((a/h)^2) 0.927942,
    # half-plane 0.927234
    r = adhcoef.load(nu="1/3", E=1, h=10, R=1, a=1, order=2, digits=12)
    for k, want in (("P2", "0.920496"), ("P2_order2", "0.927942"),
                    ("P2_halfplane", "0.927234")):
        if abs(r[k] - decimal.Decimal(want)) > decimal.Decimal("6e-7"):
            fail("load: %s = %s, the independent value %s" % (k, r[k], want))
    if not isinstance(r["terms"], int) or "closed_form" not in r["method"]:
        fail("load: terms %r, method %r" % (r["terms"], r["method"]))
    # the inverse gives a back
    back = adhcoef.load(nu="1/3", E=1, h=10, R=1, P=str(r["P2"]), digits=10)
    if abs(back["a"] - 1) > decimal.Decimal("2e-10"):
        fail("load: the inverse of P2(a = 1) gives a = %s" % back["a"])
    s = adhcoef.load(nu="1/3", E=1, h=10, R=1, a=1, model="strip", digits=12)
    if not (abs(s["P2_paper"] - r["P2"]) == 0 and s["paper_change"] < 0
            and abs(s["P2"] / r["P2_order2"] - 1) < decimal.Decimal("2e-4")):
        fail("load model strip: %s" % s)
    # int q2 = P2 (trapezoid over 401 points, the edges' square roots
    # cost it about 1e-4), int q1 = 0
    q = adhcoef.stress(nu="1/3", E=1, h=4, R=1, a=1, points=401)
    P2 = adhcoef.load(nu="1/3", E=1, h=4, R=1, a=1, digits=10)["P2"]
    s1 = s2 = decimal.Decimal(0)
    for i in range(1, len(q)):
        dx = q[i]["x"] - q[i - 1]["x"]
        s1 += dx * (q[i]["q1"] + q[i - 1]["q1"]) / 2
        s2 += dx * (q[i]["q2"] + q[i - 1]["q2"]) / 2
    if abs(s2 / P2 - 1) > decimal.Decimal("2e-4") or abs(s1) > decimal.Decimal("1e-12"):
        fail("stress: int q2 = %s against P2 = %s, int q1 = %s" % (s2, P2, s1))
    if q[0]["q2"] != 0 or q[-1]["q1"] != 0:
        fail("stress: not zero at the ends")
    for f, exc in ((lambda: adhcoef.load(nu="1/3", E=1.0, h=10, R=1, a=1), TypeError),
                   (lambda: adhcoef.load(nu="1/3", h=10, R=1, a=1), ValueError),
                   (lambda: adhcoef.load(nu="1/3", E=1, h=10, R=1, a=1, model="exact"), ValueError),
                   (lambda: adhcoef.load(nu="1/3", E=1, h=1, R=1, a=3), ValueError),
                   (lambda: adhcoef.stress(nu="1/3", E=1, h=10, R=1, a=-1), ValueError)):
        try:
            f()
        except exc:
            pass
        except Exception as e:
            fail("expected %s, got %r" % (exc.__name__, e))
        else:
            fail("expected %s, got no error" % exc.__name__)


def test_approach():
    # the stiffness is dP2/dd: against a central difference of the load
    # and of the approach (an identity of the superposition, not the
    # closed form m/delta the library uses), nu = 1/3, h = 4, a = 1
    s = adhcoef.Strip(nu="1/3", E=1, h=4, R=1)
    e = fractions.Fraction(1, 10 ** 4)
    lo = s.load(1 - e, digits=20, quantity="d")["d"], s.load(1 - e, digits=20)["P2"]
    hi = s.load(1 + e, digits=20, quantity="d")["d"], s.load(1 + e, digits=20)["P2"]
    S = s.load(1, digits=20, quantity="stiffness")["stiffness"]
    fd = (hi[1] - lo[1]) / (hi[0] - lo[0])
    if abs(fd / S - 1) > decimal.Decimal("1e-7"):
        fail("approach: stiffness %s, dP2/dd by differences %s" % (S, fd))
    # the inverse in d gives a back, and load() carries both columns
    d = s.load(1, digits=16, quantity="d")["d"]
    a = s.solve(d=str(d), digits=12)
    if abs(a - 1) > decimal.Decimal("1e-12"):
        fail("approach: the inverse of d(a = 1) gives a = %s" % a)
    r = adhcoef.load(nu="1/3", E=1, h=4, R=1, approach=str(d), digits=12)
    if abs(r["a"] - 1) > decimal.Decimal("1e-12") \
            or abs(r["stiffness"] / S - 1) > decimal.Decimal("1e-10"):
        fail("approach: load(approach=d) %s" % r)
    # the half-plane has no approach: the library refuses it, so Python does
    for f in (lambda: adhcoef.Strip(nu="1/3", E=1, R=1, model="halfplane").load(1, quantity="d"),
              lambda: adhcoef.load(nu="1/3", E=1, h=4, R=1, a=1, P=1),
              lambda: s.solve()):
        try:
            f()
        except ValueError:
            pass
        except Exception as e:
            fail("approach: expected ValueError, got %r" % e)
        else:
            fail("approach: expected ValueError, got no error")


def test_inclined():
    """The inclined load: L = 0 is the symmetric load (the closed form
    m a^2/(2R delta_1) of the half-plane, a proof); the half-plane's mirror
    b(L) b(-L) = a^2; a bad L gets the library's message, as the CLI's."""
    s = adhcoef.Strip(nu="1/3", E=1, R=1, model="halfplane")
    r = s.inclined(1, 0, 20)
    assert r["P2"] == s.load(1, 20)["P2"] and r["b"] == 1 and r["P1"] == 0
    p, m = s.inclined(1, "3/10", 20), s.inclined(1, "-3/10", 20)
    assert abs(p["b"] * m["b"] - 1) < decimal.Decimal("1e-18")
    assert p["basis"] == "two routes"
    row = adhcoef.load(nu="1/3", E=1, R=1, a=1, model="halfplane",
                       shear="3/10", digits=20)
    assert row["b"] == p["b"] and row["P1"] == p["P1"] and row["a"] == 1
    inv = s.solve_inclined(p["P2"], "3/10", 18)
    assert inv["a"] == 1 and abs(inv["b"] - p["b"]) < decimal.Decimal("1e-17")
    try:
        s.inclined(1, "31/100")
    except ValueError as e:
        assert "beyond the range checked (|L| <= 3/10" in str(e)
    else:
        raise AssertionError("L = 2 accepted")
    # the stresses at tau = 0 in closed form: b = a, q = (L + i) Hertz, the
    # stuck slope phi' = -L x/R
    rows = adhcoef.stress(nu="1/2", E=1, R=1, a=1, model="halfplane",
                          shear="3/10", points=11, digits=10)
    tol = decimal.Decimal("1e-9")
    assert rows[0]["x"] == -1 and rows[-1]["x"] == 1
    assert rows[0]["q2"] == 0 and rows[-1]["q1"] == 0
    for r in rows[1:-1]:
        assert abs(r["q1"] / r["q2"] - decimal.Decimal("0.3")) < tol, r
        assert abs(r["phi"] + decimal.Decimal("0.3") * r["x"]) < tol, r
    try:
        adhcoef.stress(nu="1/3", E=1, h=10, R=1, a=1, shear="1/10",
                       model="strip")
    except ValueError as e:
        assert "not yet for the strip" in str(e)
    else:
        raise AssertionError("the strip's inclined stresses accepted")
    # the strip's inclined load through the library: L = 0 is its
    # symmetric load
    t = adhcoef.Strip(nu="1/3", E=1, h=10, R=1, model="strip")
    r = t.inclined(1, 0, 15)
    assert r["P2"] == t.load(1, 15)["P2"] and r["b"] == 1
    assert r["basis"] == "two discretisations"


def test_inclined_law():
    """A general loading law: a linear one gives the proportional digits;
    each bad law gets the library's one message (N(0) != 0, |N'| beyond
    3/10 at 0 and on the path, an exception in the law, chained, a NaN)."""
    F = fractions.Fraction
    s = adhcoef.Strip(nu="1/3", E=1, R=1, model="halfplane")
    r = s.inclined_law(1, lambda P: (F(1, 10) * P, F(1, 10)), 10)
    p = s.inclined(1, "1/10", 10)
    assert (r["b"], r["P1"], r["P2"]) == (p["b"], p["P1"], p["P2"]), (r, p)
    assert r["basis"] == "two routes"

    def bad(P):
        raise ZeroDivisionError("no law here")
    for law, words in (
            (lambda P: (P / 10 + 1, F(1, 10)), "N(0) = 1, not 0"),
            (lambda P: (P / 2, F(1, 2)), "N'(P2) = 0.5 at P2 = 0"),
            (lambda P: (P / 5 + P * P / 10, F(1, 5) + P / 5),
             "beyond the range checked (|N'| <= 3/10"),
            (bad, "the loading law failed at P2 = 0 (its status 100): "
                  "ZeroDivisionError: no law here"),
            (lambda P: (float("nan"), 0.1) if P else (0, 0.1),
             "the loading law returned NaN at P2 = ")):
        try:
            s.inclined_law(1, law, 8)
        except ValueError as e:
            if words not in str(e) or "\n" in str(e):
                fail("inclined_law: %r, expected %r" % (str(e), words))
            if law is bad and not isinstance(e.__cause__, ZeroDivisionError):
                fail("inclined_law: the law's exception not chained")
        except Exception as e:
            fail("inclined_law: expected ValueError, got %r" % e)
        else:
            fail("inclined_law: %r accepted" % words)


for t in (test_inclined, test_inclined_law, test_values, test_exact, test_value, test_constants, test_errors,
          test_load_stress, test_approach):
    t()
print("%s: %d failure(s)" % ("FAIL" if failures else "ok", failures))
sys.exit(1 if failures else 0)

