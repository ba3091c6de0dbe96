"""ctypes declarations of libadhcoef (include/adhcoef.h) and MPFR.

The library is looked for, in order: $ADHCOEF_LIBRARY (a path); the build
tree this package sits in (python/../src/.libs); the directory it was
installed to (_config.LIBDIR, written by configure); the loader's search
path.
"""

import ctypes
import ctypes.util
import os

try:
    from . import _config       # written by `make install`
except ImportError:
    _config = None

ADH_OK = 0
STATUS = ["success", "malformed number", "out of range",
          "beyond the documented limits", "cannot be rounded",
          "cannot be verified within the precision cap",
          "a value left MPFR's exponent range", "out of memory",
          "input/output error"]
ADH_EPARSE, ADH_ERANGE, ADH_ELIMIT, ADH_EROUND, ADH_EPREC = 1, 2, 3, 4, 5


def _candidates():
    env = os.environ.get("ADHCOEF_LIBRARY")
    if env:
        yield env
    here = os.path.dirname(os.path.abspath(__file__))
    yield os.path.join(here, "..", "..", "src", ".libs", "libadhcoef.so")
    if _config is not None and _config.LIBDIR:
        yield os.path.join(_config.LIBDIR, "libadhcoef.so")
    found = ctypes.util.find_library("adhcoef")
    if found:
        yield found


def _load():
    errors = []
    for path in _candidates():
        if os.path.sep in path and not os.path.exists(path):
            continue
        try:
            return ctypes.CDLL(path)
        except OSError as e:
            errors.append(str(e))
    raise ImportError("adhcoef: cannot find libadhcoef.so (set ADHCOEF_LIBRARY)"
                      + ("; " + "; ".join(errors) if errors else ""))


lib = _load()
mpfr = ctypes.CDLL(ctypes.util.find_library("mpfr") or "libmpfr.so.6")


class Mpfr(ctypes.Structure):
    """__mpfr_struct (mpfr.h); its layout is MPFR's public ABI."""
    _fields_ = [("prec", ctypes.c_long), ("sign", ctypes.c_int),
                ("exp", ctypes.c_long), ("d", ctypes.c_void_p)]


class Ball(ctypes.Structure):
    _fields_ = [("mid", Mpfr), ("rad", ctypes.c_double),
                ("rad_exp", ctypes.c_long)]


class Row(ctypes.Structure):
    _fields_ = [("n", ctypes.c_long), ("gamma", Ball), ("delta", Ball),
                ("has_A0", ctypes.c_int), ("A0", Ball),
                ("has_rk", ctypes.c_int), ("r", Ball), ("Aplus", Ball),
                ("tau", ctypes.POINTER(Ball)),
                ("delta0", ctypes.POINTER(Ball)),
                ("gamma0", ctypes.POINTER(Ball))]


ROW_FN = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_void_p, ctypes.POINTER(Row))
_P = ctypes.c_void_p


def _sig(f, res, *args):
    f.restype = res
    f.argtypes = list(args)


_sig(lib.adh_strerror, ctypes.c_char_p, ctypes.c_int)
_sig(lib.adh_version, ctypes.c_char_p)
_sig(lib.adh_material_new, _P)
_sig(lib.adh_material_free, None, _P)
_sig(lib.adh_material_set_nu, ctypes.c_int, _P, ctypes.c_char_p, ctypes.c_int)
_sig(lib.adh_material_set_kappa, ctypes.c_int, _P, ctypes.c_char_p)
_sig(lib.adh_material_set_tau, ctypes.c_int, _P, ctypes.c_char_p)
_sig(lib.adh_target_bits_for_digits, ctypes.c_long, ctypes.c_int)
_sig(lib.adh_ball_get_str, ctypes.c_int, ctypes.c_char_p, ctypes.POINTER(Ball),
     ctypes.c_int)
_sig(lib.adh_run, ctypes.c_int, _P, ctypes.c_long, ctypes.c_long, ROW_FN, _P)
_sig(lib.adh_value, ctypes.c_int, ctypes.POINTER(Mpfr),
     ctypes.POINTER(ctypes.c_int), ctypes.c_int, ctypes.c_long, _P,
     ctypes.c_int)
_sig(lib.adh_const_name, ctypes.c_char_p, ctypes.c_int)
_sig(lib.adh_const_engine_name, ctypes.c_char_p, ctypes.c_int)
_sig(lib.adh_const_defined, ctypes.c_int, _P, ctypes.c_int)
_sig(lib.adh_const_get_str, ctypes.c_int, ctypes.POINTER(ctypes.c_char_p), _P,
     ctypes.c_int, _P)
_sig(lib.adh_const_engine_str, ctypes.c_int, ctypes.POINTER(ctypes.c_char_p),
     _P, ctypes.c_int)
_sig(lib.adh_const_kappa_chi_str, ctypes.c_int, ctypes.c_char_p,
     ctypes.c_char_p, _P, ctypes.c_int)

class Mpq(ctypes.Structure):
    """__mpq_struct (gmp.h): two __mpz_struct {int alloc, size; limbs *}."""
    _fields_ = [("num_alloc", ctypes.c_int), ("num_size", ctypes.c_int),
                ("num_d", ctypes.c_void_p), ("den_alloc", ctypes.c_int),
                ("den_size", ctypes.c_int), ("den_d", ctypes.c_void_p)]


class LoadOpts(ctypes.Structure):
    _fields_ = [("digits", ctypes.c_int), ("order", ctypes.c_int),
                ("K", ctypes.c_long)]


gmp = ctypes.CDLL(ctypes.util.find_library("gmp") or "libgmp.so.10")
_sig(gmp.__gmpq_init, None, ctypes.POINTER(Mpq))
_sig(gmp.__gmpq_clear, None, ctypes.POINTER(Mpq))
_Q = ctypes.POINTER(Mpq)
mpq_init = gmp.__gmpq_init       # names that a class body would mangle
mpq_clear = gmp.__gmpq_clear
_sig(lib.adh_parse_rational, ctypes.c_int, _Q, ctypes.c_char_p)
_sig(lib.adh_load_row_new, _P, ctypes.c_int)
_sig(lib.adh_load_row_free, None, _P)
_sig(lib.adh_load_row_get, ctypes.c_char_p, _P, ctypes.c_char_p,
     ctypes.c_char_p)
_sig(lib.adh_load_column_name, ctypes.c_char_p, ctypes.c_int)
_sig(lib.adh_load_eval, ctypes.c_int, _P, _P, _Q, _Q, _Q, _Q,
     ctypes.POINTER(LoadOpts))
_sig(lib.adh_load_solve, ctypes.c_int, _P, _P, _Q, _Q, _Q, _Q,
     ctypes.POINTER(LoadOpts))
_sig(lib.adh_load_strip_row, ctypes.c_int, _P, _P, _Q, _Q, _Q, _Q,
     ctypes.POINTER(LoadOpts))
_sig(lib.adh_load_strip_solve, ctypes.c_int, _P, _P, _Q, _Q, _Q, _Q,
     ctypes.POINTER(LoadOpts))
_DP = ctypes.POINTER(ctypes.c_double)
_sig(lib.adh_stress_table, ctypes.c_int, ctypes.POINTER(Mpfr), _DP, _DP,
     ctypes.POINTER(ctypes.c_int), _DP, ctypes.c_long, _P, _Q, _Q, _Q, _Q,
     ctypes.c_int, ctypes.c_long)

_sig(mpfr.mpfr_init2, None, ctypes.POINTER(Mpfr), ctypes.c_long)
_sig(mpfr.mpfr_clear, None, ctypes.POINTER(Mpfr))
_sig(mpfr.mpfr_get_str, ctypes.c_void_p, ctypes.c_char_p,
     ctypes.POINTER(ctypes.c_long), ctypes.c_int, ctypes.c_size_t,
     ctypes.POINTER(Mpfr), ctypes.c_int)
_sig(mpfr.mpfr_free_str, None, ctypes.c_void_p)
_sig(mpfr.mpfr_zero_p, ctypes.c_int, ctypes.POINTER(Mpfr))
_sig(mpfr.mpfr_get_exp, ctypes.c_long, ctypes.POINTER(Mpfr))
