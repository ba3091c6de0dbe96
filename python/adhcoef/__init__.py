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

"""adhcoef -- verified coefficients of the adhesive thick-strip punch problem.

Python bindings of libadhcoef (ctypes).  Every number returned is the
correct rounding of the exact value as the C library vouches for it, and
every check is the library's: a bad input raises with the library's own
message, the one the command line prints.

    >>> import adhcoef
    >>> rows = adhcoef.values(nu="3/10", nmax=3, digits=12)
    >>> rows[1]["A0"]
    Decimal('-0.300190271778')
    >>> adhcoef.value("delta", 0, nu="3/10")
    1.50531744236587
    >>> r = adhcoef.load(nu="1/3", E=1, h=10, R=1, a=1, digits=8)
    >>> r["P2"], r["basis"]
    (Decimal('0.92049649'), 'two routes')

Inputs (nu, kappa, tau, E, h, R, a, P) are exact: give them as strings
("0.3", "3/10"), ints, fractions.Fraction or decimal.Decimal, never as
binary floats, which are refused (0.3 as a float is not 3/10).
"""

import ctypes
import decimal
import fractions

from . import _lib
from ._lib import lib
from .evaluator import evaluate, evaluate_bound

__all__ = ["values", "value", "constants", "load", "stress", "Strip",
           "version", "AdhcoefError", "__version__", "evaluate",
           "evaluate_bound"]

QUANTITIES = {"gamma": 0, "delta": 1, "A0": 2, "r": 3, "Aplus": 4}
ROUNDING = {"N": 0, "Z": 1, "U": 2, "D": 3, "A": 4}
MODELS = {"halfplane": 0, "paper": 1, "order2": 2, "strip": 3}


class AdhcoefError(RuntimeError):
    """A failure of the library that is not the caller's input: digits
    that no route confirms, a precision cap, memory."""


def version():
    """The library's version, "MAJOR.MINOR.PATCH" (the package's own is
    __version__; the library may be a later release of the same major
    version).

    >>> version() == __version__
    True
    """
    return lib.adh_version().decode()


__version__ = _lib.__version__


def _raise(status):
    """The library's message of the refusal it just made."""
    msg = lib.adh_message().decode() or lib.adh_strerror(status).decode()
    if status in (_lib.ADH_EPARSE, _lib.ADH_ERANGE, _lib.ADH_ELIMIT):
        raise ValueError("adhcoef: " + msg)
    raise AdhcoefError("adhcoef: " + msg)


def _check(status):
    if status != _lib.ADH_OK:
        _raise(status)


def _exact(x, name):
    """x as the string the library parses (a float is refused: it is not
    the decimal its repr shows)."""
    if isinstance(x, (bool, float)):
        raise TypeError("adhcoef: %s must be exact: give a string such as "
                        "'0.3' or a Fraction, not a %s" % (name, type(x).__name__))
    if isinstance(x, (int, fractions.Fraction, decimal.Decimal)):
        x = str(fractions.Fraction(x))
    if not isinstance(x, str):
        raise TypeError("adhcoef: %s must be a string, int or Fraction" % name)
    return x.encode()


def _int(x, name, cmax=_lib.INT_MAX):
    """An int for a C argument: the library checks its range (a value
    beyond C's is passed as the largest, which the library refuses with
    its message)."""
    if isinstance(x, bool) or not isinstance(x, int):
        raise TypeError("adhcoef: %s must be an int" % name)
    return max(min(x, cmax), -cmax - 1)


class _Rational:
    """An exact rational of the library (an opaque mpq_t), parsed by it."""

    def __init__(self, x, name):
        self.p = lib.adh_q_new()
        if not self.p:
            raise MemoryError("adhcoef: out of memory")
        s = _exact(x, name)
        _check(lib.adh_parse_input_n(self.p, name.encode(), s, len(s)))

    def __del__(self):
        if getattr(self, "p", None):
            lib.adh_q_free(self.p)
            self.p = None


class _Material:
    def __init__(self, nu=None, kappa=None, tau=None, plane="strain"):
        given = [k for k, v in (("nu", nu), ("kappa", kappa), ("tau", tau))
                 if v is not None]
        if len(given) != 1:
            raise ValueError("adhcoef: give exactly one of nu, kappa, tau")
        if plane not in ("strain", "stress"):
            raise ValueError("adhcoef: plane must be 'strain' or 'stress'")
        if plane == "stress" and nu is None:
            raise ValueError("adhcoef: plane='stress' goes with nu")
        self.p = lib.adh_material_new()
        if not self.p:
            raise MemoryError("adhcoef: out of memory")
        v = {"nu": nu, "kappa": kappa, "tau": tau}[given[0]]
        s = _exact(v, given[0])
        # a NUL inside is the library's to refuse (a C string would cut it)
        q = _Rational("0", "n")
        st = lib.adh_parse_input_n(q.p, given[0].encode(), s, len(s))
        if st == _lib.ADH_OK:
            if nu is not None:
                st = lib.adh_material_set_nu(self.p, s,
                                             1 if plane == "stress" else 0)
            elif kappa is not None:
                st = lib.adh_material_set_kappa(self.p, s)
            else:
                st = lib.adh_material_set_tau(self.p, s)
        if st != _lib.ADH_OK:
            lib.adh_material_free(self.p)
            self.p = None
            _raise(st)

    def __del__(self):
        if getattr(self, "p", None):
            lib.adh_material_free(self.p)
            self.p = None


class _Ball:
    """An adh_ball on the heap, read through adh_ball_get_str."""

    def __init__(self, p=None):
        self.own = p is None
        self.p = lib.adh_ball_new(64) if p is None else p
        if not self.p:
            raise MemoryError("adhcoef: out of memory")

    def decimal(self, digits):
        buf = ctypes.create_string_buffer(digits + 48)
        _check(lib.adh_ball_get_str(buf, self.p, digits))
        return decimal.Decimal(buf.value.decode())

    def __del__(self):
        if getattr(self, "own", False) and self.p:
            lib.adh_ball_free(self.p)
            self.p = None


def values(nu=None, kappa=None, tau=None, plane="strain", nmax=None,
           digits=None, threads=0):
    """Rows n = 0..nmax as dicts with keys n, gamma, delta, A0, r, Aplus.

    Each value is a decimal.Decimal holding exactly the correctly rounded
    `digits` significant digits (None where a column has no entry: A0 at
    n = 0, r and Aplus at even n or n = 1).  The decimal conversion runs
    on `threads` threads (0: the library's setting); the digits are the
    same for any number.

    >>> [str(r["gamma"]) for r in values(nu="1/2", nmax=2, digits=5)]
    ['0', '0', '0']
    """
    m = _Material(nu, kappa, tau, plane)
    nmax = _int(nmax, "nmax", _lib.LONG_MAX)
    digits = _int(digits, "digits")
    threads = _int(threads, "threads")
    names = ("gamma", "delta", "A0", "r", "Aplus")
    rows, failure = [], []

    def on_row(ctx, row):
        try:
            d = {"n": lib.adh_row_str_n(row)}
            for k in names:
                v = lib.adh_row_str_get(row, k.encode())
                d[k] = decimal.Decimal(v.decode()) if v is not None else None
            rows.append(d)
            return _lib.ADH_OK
        except BaseException as e:     # never unwind through C
            failure.append(e)
            return _lib.ADH_EPREC

    cb = _lib.ROW_STR_FN(on_row)
    st = lib.adh_run_str(m.p, nmax, digits, threads, cb, None)
    if failure:
        raise failure[0]
    _check(st)
    return rows


def value(q, n, nu=None, kappa=None, tau=None, plane="strain", prec=53,
          rnd="N"):
    """The exact value of q ("gamma", "delta", "A0", "r", "Aplus") at index
    n, correctly rounded to `prec` bits in direction rnd ("N", "Z", "U",
    "D", "A", as MPFR's).  A float for prec = 53, else an mpmath.mpf
    holding the rounded value exactly (mpmath is needed then).

    >>> value("A0", 2, nu="1/2")
    -1.0
    >>> value("A0", 2, nu="1/2", prec=2**40)     # checked before MPFR allocates
    Traceback (most recent call last):
    ...
    ValueError: adhcoef: prec: 1099511627776 bits is beyond the limit (prec <= 332200 bits)
    """
    if q not in QUANTITIES:
        raise ValueError("adhcoef: q must be one of %s" % ", ".join(QUANTITIES))
    if rnd not in ROUNDING:
        raise ValueError("adhcoef: rnd must be one of N, Z, U, D, A")
    n = _int(n, "n", _lib.LONG_MAX)
    prec = _int(prec, "prec", _lib.LONG_MAX)
    if prec != 53:
        try:
            import mpmath
        except ImportError:
            raise ImportError("adhcoef: value() with prec other than 53 "
                              "returns an mpmath.mpf: install mpmath "
                              "(Debian: apt-get install python3-mpmath)") from None
    m = _Material(nu, kappa, tau, plane)
    _check(lib.adh_prec_check(prec))   # before any allocation of prec bits
    x = lib.adh_fr_new(prec)
    if not x:
        _raise(_lib.ADH_ENOMEM)
    try:
        inex = ctypes.c_int(0)
        _check(lib.adh_value(x, ctypes.byref(inex), QUANTITIES[q], n, m.p,
                             ROUNDING[rnd]))
        man, exp = _mantissa_exponent(x)
    finally:
        lib.adh_fr_free(x)
    if prec == 53:
        return float(fractions.Fraction(man) * fractions.Fraction(2) ** exp)
    with mpmath.workprec(max(prec, 53)):
        return mpmath.mpf((man, exp))


# The status a law returns when the Python callable raised (any nonzero
# value is the law's own to choose; the library returns it as it is).
_LAW_RAISED = 100


def _set_fr(rop, v, name):
    """rop (an mpfr_t of the library) = v, rounded to its precision once:
    a float as the binary value it is (a NaN or an infinity too, which
    the library then refuses), anything exact through its Fraction."""
    if isinstance(v, float):
        _lib.mpfr.mpfr_set_d(rop, v, 0)
        return
    if isinstance(v, bool) or not isinstance(
            v, (int, fractions.Fraction, decimal.Decimal, str)):
        raise TypeError("the law's %s must be a number, not a %s"
                        % (name, type(v).__name__))
    if isinstance(v, decimal.Decimal) and not v.is_finite():
        _lib.mpfr.mpfr_set_d(rop, float(v), 0)
        return
    q = fractions.Fraction(v)
    num, den = q.numerator, q.denominator
    # num and den exactly at their bit lengths, one rounding in the division
    a = lib.adh_fr_new(max(abs(num).bit_length(), 2))
    b = lib.adh_fr_new(max(den.bit_length(), 2))
    try:
        _lib.mpfr.mpfr_set_str(a, ("%x" % num).encode(), 16, 0)
        _lib.mpfr.mpfr_set_str(b, ("%x" % den).encode(), 16, 0)
        _lib.mpfr.mpfr_div(rop, a, b, 0)
    finally:
        lib.adh_fr_free(a)
        lib.adh_fr_free(b)


def _mantissa_exponent(x):
    """x = man 2^exp exactly (MPFR's binary digits)."""
    if _lib.mpfr.mpfr_zero_p(x):
        return 0, 0
    e = ctypes.c_long(0)
    p = _lib.mpfr.mpfr_get_str(None, ctypes.byref(e), 2, 0, x, 0)
    s = ctypes.cast(p, ctypes.c_char_p).value.decode()
    _lib.mpfr.mpfr_free_str(p)
    neg = s.startswith("-")
    bits = s.lstrip("-")
    man = int(bits, 2)
    return (-man if neg else man), e.value - len(bits)


def constants(nu=None, kappa=None, tau=None, plane="strain", digits=20):
    """kappa, chi, tau, delta0, gamma0, delta1, inv_delta1, the kernel
    constants c1, c2, c12, chi_c12, b1, b2, b12, chi_b12 and those of the
    approach, Lambda_c, Lambda_1s, C, C1, as `adhcoef constants` prints
    them: a dict name -> decimal.Decimal (kappa and chi as exact
    fractions.Fraction when the material gives them exactly; None for a
    constant not defined: c12 and b12 at kappa = 1, C1 at tau >= 1).  The engine's
    constants are rigorous; the kernel constants come from quadrature
    confirmed by two independent evaluations (docs/conventions.md).

    >>> constants(nu="1/2", digits=5)["c12"] is None
    True
    """
    m = _Material(nu, kappa, tau, plane)
    digits = _int(digits, "digits")
    out = {}
    if nu is not None or kappa is not None:
        if nu is not None:
            f = fractions.Fraction(_exact(nu, "nu").decode())
            k = 3 - 4 * f if plane == "strain" else (3 - f) / (1 + f)
        else:
            k = fractions.Fraction(_exact(kappa, "kappa").decode())
        out["kappa"] = k
        out["chi"] = (k - 1) / (k + 1)
    else:
        kb, cb = _Ball(), _Ball()
        _check(lib.adh_strip_kappa_chi(kb.p, cb.p, m.p, digits))
        out["kappa"] = kb.decimal(digits)
        out["chi"] = cb.decimal(digits)
    for fill, name, defined in (
            (lib.adh_strip_engine_constants, lib.adh_strip_engine_name,
             lambda i: True),
            (lib.adh_strip_constants, lib.adh_strip_const_name,
             lambda i: lib.adh_strip_const_defined(m.p, i))):
        # as many balls as the library fills: it names each, NULL after
        # the last (a count written here overflowed when it grew)
        n_ = 0
        while name(n_) is not None:
            n_ += 1
        arr = lib.adh_ball_array_new(n_, 64)
        if not arr:
            _raise(_lib.ADH_ENOMEM)
        try:
            _check(fill(arr, m.p, digits))
            for i in range(n_):
                b = _Ball(lib.adh_ball_array_at(arr, i))
                out[name(i).decode()] = b.decimal(digits) if defined(i) else None
        finally:
            lib.adh_ball_array_free(arr, n_)
    return out


class Strip:
    """The problem: a strip (E, nu or kappa, thickness h) bonded to a
    rigid base, a parabolic punch of radius R, a model ("halfplane",
    "paper" -- the paper's (1.4) --, "order2" or "strip").  Every input is
    checked by the library as it is set.

    >>> s = Strip(nu="1/3", E=1, h=10, R=1)
    >>> v = s.load(1, digits=6)
    >>> v["P2"], v["basis"], v["routes"]
    (Decimal('0.920496'), 'two routes', ['series', 'closed_form'])
    """

    def __init__(self, nu=None, kappa=None, plane="strain", E=None, h=None,
                 R=None, model="paper", closed_form=0, tau=None):
        p = ctypes.c_void_p()
        _check(lib.adh_strip_new(ctypes.byref(p)))
        self.p = p
        given = [("plane", plane), ("nu", nu), ("kappa", kappa), ("tau", tau),
                 ("E", E),
                 ("h", h), ("R", R), ("model", model),
                 ("closed_form", closed_form)]
        for name, v in given:
            if v is None:
                continue
            if name in ("plane", "model"):
                if not isinstance(v, str):
                    raise TypeError("adhcoef: %s must be a string" % name)
                s = v.encode()
            elif name == "closed_form":
                s = str(_int(v, name, _lib.LONG_MAX)).encode()
            else:
                s = _exact(v, name)
            _check(lib.adh_strip_set_n(self.p, name.encode(), s, len(s)))
        _check(lib.adh_strip_check(self.p))

    def __del__(self):
        if getattr(self, "p", None):
            lib.adh_strip_free(self.p)
            self.p = None

    def _with_model(self, model):
        other = Strip.__new__(Strip)
        p = ctypes.c_void_p()
        _check(lib.adh_strip_copy(ctypes.byref(p), self.p))
        other.p = p
        _check(lib.adh_strip_set_closed_form(other.p, 0))
        _check(lib.adh_strip_set_model(other.p, MODELS[model]))
        return other

    @staticmethod
    def _result(r, digits):
        routes = lib.adh_strip_result_get(r, b"routes")
        names = [lib.adh_strip_route_name(1 << i).decode() for i in range(8)
                 if routes & (1 << i)]
        basis = lib.adh_strip_basis_name(lib.adh_strip_result_get(r, b"basis"))
        return {"digits": digits, "basis": basis.decode() if basis else None,
                "routes": names, "terms": lib.adh_strip_result_get(r, b"terms"),
                "K": lib.adh_strip_result_get(r, b"K"),
                "degree": lib.adh_strip_result_get(r, b"degree")}

    def load(self, a, digits=16, quantity="P2"):
        """The load at contact half-width a: a dict with the value (a
        Decimal of `digits` correct digits) under the quantity's name
        ("P2", "P2_halfplane", "ratio", "mu_a", "d" -- the approach, how
        far the tip has moved --, "stiffness" -- dP2/dd) and what stands
        behind it: basis (the standard), routes, terms, K, degree."""
        qs = {"P2": 0, "P2_halfplane": 1, "ratio": 2, "mu_a": 3, "d": 4,
              "stiffness": 5}
        if quantity not in qs:
            raise ValueError("adhcoef: quantity must be one of %s" % ", ".join(qs))
        x = _Rational(a, "a")
        digits = _int(digits, "digits")
        b = _Ball()
        r = lib.adh_strip_result_new()
        try:
            _check(lib.adh_strip_load(b.p, r, self.p, qs[quantity], x.p, digits))
            out = self._result(r, digits)
        finally:
            lib.adh_strip_result_free(r)
        out[quantity] = b.decimal(digits)
        return out

    def inclined(self, a, L, digits=16):
        """The inclined load P1 = L P2 with the contact [-a, b] (`adhcoef
        load --shear L`): a dict with b, P1, P2 (Decimals of `digits`
        correct digits) and what stands behind them (as load)."""
        x = _Rational(a, "a")
        q = _Rational(L, "shear")
        digits = _int(digits, "digits")
        bb, b1, b2 = _Ball(), _Ball(), _Ball()
        r = lib.adh_strip_result_new()
        try:
            _check(lib.adh_strip_inclined(bb.p, b1.p, b2.p, r, self.p, q.p,
                                          x.p, digits))
            out = self._result(r, digits)
        finally:
            lib.adh_strip_result_free(r)
        out["b"] = bb.decimal(digits)
        out["P1"] = (b1.decimal(digits) if fractions.Fraction(str(L)) != 0
                     else decimal.Decimal(0))
        out["P2"] = b2.decimal(digits)
        return out

    def inclined_law(self, a, law, digits=16):
        """The inclined load under a general loading law P1 = N(P2)
        (adh_strip_inclined_law): law(P2) is called with P2 as an exact
        fractions.Fraction (the library's binary value, in the units of
        the load) and returns (N, dN), N(P2) and its derivative, as
        exact numbers (int, Fraction, Decimal, str) or floats (taken as
        the binary values they are: the two routes then agree to about
        16 digits at most).  N(0) must be 0 and |N'| at most 3/10 along
        the path; the library checks both.  An exception in law stops
        the computation: it is raised again with the library's message
        (the P2 where it happened), chained.  A dict as inclined's."""
        x = _Rational(a, "a")
        digits = _int(digits, "digits")
        if not callable(law):
            raise TypeError("adhcoef: law must be a callable P2 -> (N, dN)")
        caught = []

        def trampoline(N, dN, P2, data):
            try:
                man, exp = _mantissa_exponent(P2)
                v = law(fractions.Fraction(man) * fractions.Fraction(2) ** exp)
                n, dn = v
                _set_fr(N, n, "N")
                _set_fr(dN, dn, "dN")
                return 0
            except BaseException as e:  # noqa: B902 -- carried back
                caught.append(e)
                return _LAW_RAISED

        fn = _lib.LAW_FN(trampoline)
        bb, b1, b2 = _Ball(), _Ball(), _Ball()
        r = lib.adh_strip_result_new()
        try:
            st = lib.adh_strip_inclined_law(bb.p, b1.p, b2.p, r, self.p, fn,
                                            None, x.p, digits)
            if st != _lib.ADH_OK:
                if caught:
                    msg = lib.adh_message().decode()
                    raise ValueError("adhcoef: %s: %s: %s" % (
                        msg, type(caught[0]).__name__, caught[0])) from caught[0]
                _raise(st)
            out = self._result(r, digits)
        finally:
            lib.adh_strip_result_free(r)
        out["b"] = bb.decimal(digits)
        out["P1"] = b1.decimal(digits)
        out["P2"] = b2.decimal(digits)
        return out

    def solve_inclined(self, P, L, digits=16):
        """The inverse of inclined: the left end a and the right end b at
        which P2 = P for P1 = L P2 (Decimals of `digits` correct digits)."""
        q = _Rational(L, "shear")
        x = _Rational(P, "load")
        digits = _int(digits, "digits")
        ba, bb = _Ball(), _Ball()
        r = lib.adh_strip_result_new()
        try:
            _check(lib.adh_strip_solve_inclined(ba.p, bb.p, r, self.p, q.p,
                                                x.p, digits))
            out = self._result(r, digits)
        finally:
            lib.adh_strip_result_free(r)
        out["a"] = ba.decimal(digits)
        out["b"] = bb.decimal(digits)
        return out

    def solve(self, P=None, digits=16, d=None):
        """The contact half-width a at which the load is P, or (with d
        instead) at which the approach is d: a Decimal of `digits` digits,
        bracketed by two values of the quantity on either side."""
        if (P is None) == (d is None):
            raise ValueError("adhcoef: give exactly one of P and d")
        x = _Rational(P, "load") if d is None else _Rational(d, "approach")
        digits = _int(digits, "digits")
        b = _Ball()
        _check(lib.adh_strip_solve(b.p, None, self.p, 0 if d is None else 4,
                                   x.p, digits))
        return b.decimal(digits)

    def stress(self, a, points=101, digits=10, shear=None):
        """The contact stresses at `points` equally spaced x in [-a, a]: a
        list of dicts x, q1 (shear), q2 (pressure, > 0 in compression),
        each a Decimal of the digits two routes confirm there (0 below
        what they resolve), in the units of E.  With shear=L, those of the
        inclined load P1 = L P2 (`adhcoef stress --shear`): x from -a to
        b, and phi, the tangential slope each point keeps from the time
        it entered the contact."""
        x = _Rational(a, "a")
        n = _int(points, "points", _lib.LONG_MAX)
        digits = _int(digits, "digits")
        if shear is not None:
            q = _Rational(shear, "shear")
            _check(lib.adh_strip_check_stress_inclined(self.p, q.p, x.p, n,
                                                       digits))
        else:
            _check(lib.adh_strip_check_stress(self.p, x.p, n, digits))
        U = (ctypes.c_double * n)()
        _check(lib.adh_strip_stress_grid(U, n))
        X = (ctypes.c_double * n)()
        Q1 = (ctypes.c_double * n)()
        Q2 = (ctypes.c_double * n)()
        PH = (ctypes.c_double * n)()
        D1 = (ctypes.c_int * n)()
        D2 = (ctypes.c_int * n)()
        DP = (ctypes.c_int * n)()
        if shear is not None:
            _check(lib.adh_strip_stress_inclined(X, Q1, Q2, PH, D1, D2, DP,
                                                 None, self.p, q.p, x.p, U,
                                                 n, digits))
        else:
            _check(lib.adh_strip_stress(Q1, Q2, D1, D2, None, self.p, x.p, U,
                                        n, digits))
            X = U
        scale = self._scale(lib.adh_strip_stress_scale, x)
        af = fractions.Fraction(_exact(a, "a").decode())

        def dec(f, d):
            if d <= 0 or f == 0:
                return decimal.Decimal(0)
            ctx = decimal.Context(prec=d, rounding=decimal.ROUND_HALF_EVEN)
            return ctx.divide(decimal.Decimal(f.numerator),
                              decimal.Decimal(f.denominator))

        rows = [{"x": dec(af * fractions.Fraction(X[i]), digits),
                 "q1": dec(scale * fractions.Fraction(Q1[i]), D1[i]),
                 "q2": dec(scale * fractions.Fraction(Q2[i]), D2[i])}
                for i in range(n)]
        if shear is not None:
            sscale = self._scale(lib.adh_strip_slope_scale, x)
            for i in range(n):
                rows[i]["phi"] = dec(sscale * fractions.Fraction(PH[i]), DP[i])
        return rows

    def _scale(self, fn, x):
        """A scale of the library's (m a/R, a/R) as an exact Fraction of its
        128-bit value."""
        sc = lib.adh_fr_new(128)
        try:
            _check(fn(sc, self.p, x.p))
            man, ex = _mantissa_exponent(sc)
        finally:
            lib.adh_fr_free(sc)
        return fractions.Fraction(man) * fractions.Fraction(2) ** ex


def _change(x, y, digits=3):
    """x/y - 1 to `digits` digits from two of the library's balls, or None."""
    c = lib.adh_fr_new(64)
    try:
        for d in range(digits, 0, -1):
            if lib.adh_strip_change(c, x.p, y.p, d) == _lib.ADH_OK:
                return _fr_decimal(c, d)
    finally:
        lib.adh_fr_free(c)
    return None


def _fr_decimal(x, d):
    man, ex = _mantissa_exponent(x)
    f = fractions.Fraction(man) * fractions.Fraction(2) ** ex
    ctx = decimal.Context(prec=d, rounding=decimal.ROUND_HALF_EVEN)
    return ctx.divide(decimal.Decimal(f.numerator), decimal.Decimal(f.denominator))


def load(nu=None, kappa=None, plane="strain", E=None, h=None, R=None,
         a=None, P=None, digits=16, order=1, model="paper", closed_form=0,
         tau=None, approach=None, shear=None):
    """The load of `adhcoef load` at one contact half-width a (or, with P,
    the a of that load, or with approach the a of that approach d): a dict
    of the CLI's columns, each a
    decimal.Decimal of `digits` correct digits (terms and K ints, method
    and basis strs, None where the CLI prints nothing).  model: "paper"
    ((1.4)), "order2" (adds the O((a/h)^2) model's P2_order2), "strip"
    (the exact kernels, with P2_paper and paper_change beside) or
    "halfplane".  (tau is refused by the library: the load needs nu.)"""
    if sum(v is not None for v in (a, P, approach)) != 1:
        raise ValueError("adhcoef: give exactly one of a, P and approach")
    _check(lib.adh_strip_check_order(_int(order, "order", _lib.LONG_MAX)))
    if shear is not None:
        return _load_shear(nu, kappa, plane, E, h, R, a, P, digits, model,
                           closed_form, tau, approach, shear, order)
    beside_o2 = model == "order2" or order == 2
    s = Strip(nu=nu, kappa=kappa, plane=plane, E=E, h=h, R=R,
              model="paper" if model == "order2" else model,
              closed_form=closed_form, tau=tau)
    digits = _int(digits, "digits")
    if P is not None:
        a = s.solve(P, digits)
    elif approach is not None:
        a = s.solve(d=approach, digits=digits)
    x = _Rational(a, "a")
    out = {"a": None}
    balls = {}
    r = lib.adh_strip_result_new()
    try:
        for q, name in ((0, "P2"), (2, "ratio"), (1, "P2_halfplane")):
            b = _Ball()
            _check(lib.adh_strip_load(b.p, r if q == 0 else None, s.p, q, x.p,
                                      digits))
            balls[name] = b
            out[name] = b.decimal(digits)
        res = Strip._result(r, digits)
    finally:
        lib.adh_strip_result_free(r)
    out["a"] = _q_decimal(a, digits)
    out["method"] = "+".join(res["routes"])
    out["basis"] = res["basis"]
    if model != "halfplane":
        out["eta"] = _q_decimal(fractions.Fraction(_exact(a, "a").decode())
                                / fractions.Fraction(_exact(h, "h").decode()),
                                digits)
        b = _Ball()
        _check(lib.adh_strip_load(b.p, None, s.p, 3, x.p, digits))
        out["mu_a"] = b.decimal(digits)
        for q, name in ((4, "d"), (5, "stiffness")):
            b = _Ball()
            _check(lib.adh_strip_load(b.p, None, s.p, q, x.p, digits))
            out[name] = b.decimal(digits)
    if model in ("paper", "order2"):
        out["terms"], out["K"] = res["terms"], res["K"]
        out["model_error"] = _estimate(s, 0, x)
        if closed_form:
            out["punch_deviation"] = _estimate(s, 1, x)
    if beside_o2 and model != "halfplane":
        o2 = s._with_model("order2")
        v = o2.load(a, digits)
        b = _Ball()
        _check(lib.adh_strip_load(b.p, None, o2.p, 0, x.p, digits))
        out["P2_order2"] = v["P2"]
        out["order2_change"] = _change(b, balls["P2"])
        out["method"] += ";order2:" + "+".join(v["routes"])
    if model == "strip":
        pp = s._with_model("paper")
        b = _Ball()
        st = lib.adh_strip_load(b.p, None, pp.p, 0, x.p, digits)
        out["P2_paper"] = b.decimal(digits) if st == _lib.ADH_OK else None
        out["paper_change"] = _change(b, balls["P2"]) if st == _lib.ADH_OK else None
    return out


def _load_shear(nu, kappa, plane, E, h, R, a, P, digits, model, closed_form,
                tau, approach, shear, order):
    """load(shear=L): the columns of `adhcoef load --shear L`."""
    if approach is not None:
        raise ValueError("adhcoef: load: --shear takes --a or --load, not "
                         "--approach (the inclined load's approach is not "
                         "solved yet)")
    # --order 2 with --shear is the O((a/h)^2) model's inclined load
    s = Strip(nu=nu, kappa=kappa, plane=plane, E=E, h=h, R=R,
              model="order2" if order == 2 else model,
              closed_form=closed_form, tau=tau)
    digits = _int(digits, "digits")
    if P is not None:
        q, x = _Rational(shear, "shear"), _Rational(P, "load")
        _check(lib.adh_strip_check_solve_inclined(s.p, q.p, x.p, digits))
        v = s.solve_inclined(P, shear, digits)
        a = v["a"]
        p2 = fractions.Fraction(_exact(P, "load").decode())
        out = {"a": v["a"], "b": v["b"], "P2": _q_decimal(p2, digits),
               "P1": _q_decimal(p2 * fractions.Fraction(
                   _exact(shear, "shear").decode()), digits)}
    else:
        q, x = _Rational(shear, "shear"), _Rational(a, "a")
        _check(lib.adh_strip_check_inclined(s.p, q.p, x.p, digits))
        v = s.inclined(a, shear, digits)
        out = {"a": _q_decimal(a, digits), "b": v["b"], "P1": v["P1"],
               "P2": v["P2"]}
    if model != "halfplane":
        out["eta"] = _q_decimal(fractions.Fraction(str(a))
                                / fractions.Fraction(_exact(h, "h").decode()),
                                digits)
        b, xa = _Ball(), _Rational(str(a), "a")   # both alive through the call
        _check(lib.adh_strip_load(b.p, None, s.p, 3, xa.p, digits))
        out["mu_a"] = b.decimal(digits)
    out["method"] = "+".join(v["routes"])
    out["basis"] = v["basis"]
    return out


def _q_decimal(v, digits):
    f = fractions.Fraction(_exact(v, "a").decode()) \
        if not isinstance(v, fractions.Fraction) else v
    ctx = decimal.Context(prec=digits, rounding=decimal.ROUND_HALF_EVEN)
    return ctx.divide(decimal.Decimal(f.numerator), decimal.Decimal(f.denominator))


def _estimate(s, which, x):
    v = lib.adh_fr_new(64)
    try:
        if lib.adh_strip_estimate(v, s.p, which, x.p) != _lib.ADH_OK:
            return None
        return _fr_decimal(v, 3)
    finally:
        lib.adh_fr_free(v)


def stress(nu=None, kappa=None, plane="strain", E=None, h=None, R=None,
           a=None, points=101, model="paper", closed_form=0, digits=10,
           tau=None, order=1, shear=None):
    """The contact stresses of `adhcoef stress`: a list of dicts x, q1
    (shear), q2 (pressure, > 0 in compression) at `points` equally spaced
    x in [-a, a], each a decimal.Decimal of the digits two independent
    routes agree on there (docs/conventions.md), in the units of E.  order
    2 is the O((a/h)^2) model's stresses (as model="order2").  shear=L:
    the inclined load's (`adhcoef stress --shear L`), x from -a to b, and
    phi, the slope each point keeps."""
    _check(lib.adh_strip_check_order(_int(order, "order", _lib.LONG_MAX)))
    s = Strip(nu=nu, kappa=kappa, plane=plane, E=E, h=h, R=R,
              model="order2" if order == 2 else model,
              closed_form=closed_form, tau=tau)
    return s.stress(a, points, digits, shear)
