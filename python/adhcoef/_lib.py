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

"""ctypes declarations of libadhcoef (include/adhcoef*.h).

Every object crosses as an opaque pointer (c_void_p) created and read by
the library's own functions (adh_q_new, adh_fr_new, adh_ball_new,
adh_strip_new, adh_row_str_get, ...): no C struct layout is copied here,
so a change of layout in the library cannot silently break the package.

The library is $ADHCOEF_LIBRARY (a path) when it is set, and nothing
else then; otherwise the first found of: the build tree this package
sits in (python/../src/.libs), the directory `make install` put it in
(_config.LIBDIR, written then), and SONAME through the loader's search
path (LD_LIBRARY_PATH, the ldconfig cache, /usr/lib...), which is how a
package installed by pip finds a library installed by make install or a
distribution.  Its version must match the package's (_version.py).
"""

import ctypes
import ctypes.util
import os

from ._version import __version__

try:
    from . import _config       # written by `make install`
except ImportError:
    _config = None

# -version-info C:R:A in Makefile.am makes libadhcoef.so.(C - A);
# tests/python/t-install.sh checks that the build has this file.
SONAME = "libadhcoef.so.0"

ADH_OK = 0
ADH_EPARSE, ADH_ERANGE, ADH_ELIMIT, ADH_EROUND, ADH_EPREC = 1, 2, 3, 4, 5
ADH_EOVERFLOW, ADH_ENOMEM, ADH_EIO = 6, 7, 8
INT_MAX = 2 ** 31 - 1
LONG_MAX = 2 ** 63 - 1


def _candidates():
    env = os.environ.get("ADHCOEF_LIBRARY")
    if env:
        # named by the user: that library or an error, never another
        yield env
        return
    here = os.path.dirname(os.path.abspath(__file__))
    yield os.path.join(here, "..", "..", "src", ".libs", "libadhcoef.so")
    if _config is not None and _config.LIBDIR:
        yield os.path.join(_config.LIBDIR, SONAME)
    yield SONAME


def _load():
    tried = []
    for path in _candidates():
        if os.path.sep in path and not os.path.exists(path) \
                and not os.environ.get("ADHCOEF_LIBRARY"):
            continue
        try:
            return ctypes.CDLL(path)
        except OSError as e:
            tried.append(str(e))
    how = ("ADHCOEF_LIBRARY names a library that does not load"
           if os.environ.get("ADHCOEF_LIBRARY") else
           "install it where the loader finds it (ldconfig, LD_LIBRARY_PATH) "
           "or set ADHCOEF_LIBRARY to its path")
    raise ImportError("adhcoef: cannot load libadhcoef (%s): %s; %s"
                      % (SONAME, how, "; ".join(tried)))


def _check_version(lib):
    """The library must offer the API this package calls (the rule of
    ADH_VERSION_OK): the same major version, the minor at least ours."""
    lib.adh_version.restype = ctypes.c_char_p
    lib.adh_version_num.restype = ctypes.c_long
    num = lib.adh_version_num()
    major, minor = (int(x) for x in __version__.split(".")[:2])
    if num >> 16 != major or (num >> 8) & 0xff < minor:
        raise ImportError("adhcoef: the library is version %s, this package "
                          "%s needs %d.%d or a later %d.x"
                          % (lib.adh_version().decode(), __version__, major,
                             minor, major))


lib = _load()
_check_version(lib)
mpfr = ctypes.CDLL(ctypes.util.find_library("mpfr") or "libmpfr.so.6")

P = ctypes.c_void_p
S = ctypes.c_char_p
I = ctypes.c_int
L = ctypes.c_long
D = ctypes.POINTER(ctypes.c_double)
IP = ctypes.POINTER(ctypes.c_int)
ROW_STR_FN = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_void_p, ctypes.c_void_p)
# adh_strip_law: (mpfr_t N, mpfr_t dN, const mpfr_t P2, void *data)
LAW_FN = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_void_p, ctypes.c_void_p,
                          ctypes.c_void_p, ctypes.c_void_p)


def _sig(f, res, *args):
    f.restype = res
    f.argtypes = list(args)


for name, res, args in [
        ("adh_strerror", S, [I]), ("adh_message", S, []),
        ("adh_version", S, []),
        ("adh_prec_check", I, [L]),
        ("adh_q_new", P, []), ("adh_q_free", None, [P]),
        ("adh_fr_new", P, [L]), ("adh_fr_free", None, [P]),
        ("adh_ball_new", P, [L]), ("adh_ball_free", None, [P]),
        ("adh_ball_array_new", P, [L, L]), ("adh_ball_array_at", P, [P, L]),
        ("adh_ball_array_free", None, [P, L]),
        ("adh_parse_input_n", I, [P, S, S, ctypes.c_size_t]),
        ("adh_material_new", P, []), ("adh_material_free", None, [P]),
        ("adh_material_set_nu", I, [P, S, I]),
        ("adh_material_set_kappa", I, [P, S]),
        ("adh_material_set_tau", I, [P, S]),
        ("adh_material_tau_is_zero", I, [P]),
        ("adh_ball_get_str", I, [S, P, I]),
        ("adh_run_str", I, [P, L, I, I, ROW_STR_FN, P]),
        ("adh_row_str_get", S, [P, S]), ("adh_row_str_n", L, [P]),
        ("adh_value", I, [P, IP, I, L, P, I]),
        ("adh_strip_new", I, [ctypes.POINTER(P)]),
        ("adh_strip_free", None, [P]),
        ("adh_strip_copy", I, [ctypes.POINTER(P), P]),
        ("adh_strip_set_n", I, [P, S, S, ctypes.c_size_t]),
        ("adh_strip_set_model", I, [P, I]),
        ("adh_strip_set_closed_form", I, [P, L]),
        ("adh_strip_check", I, [P]),
        ("adh_strip_get_model", I, [P]),
        ("adh_strip_get_closed_form", L, [P]),
        ("adh_strip_get_material", P, [P]),
        ("adh_strip_model_name", S, [I]),
        ("adh_strip_basis_name", S, [I]),
        ("adh_strip_route_name", S, [ctypes.c_uint]),
        ("adh_strip_result_new", P, []), ("adh_strip_result_free", None, [P]),
        ("adh_strip_result_get", L, [P, S]),
        ("adh_strip_load", I, [P, P, P, I, P, I]),
        ("adh_strip_solve", I, [P, P, P, I, P, I]),
        ("adh_strip_inclined", I, [P, P, P, P, P, P, P, I]),
        ("adh_strip_check_inclined", I, [P, P, P, I]),
        ("adh_strip_solve_inclined", I, [P, P, P, P, P, P, I]),
        ("adh_strip_check_solve_inclined", I, [P, P, P, I]),
        ("adh_strip_inclined_law", I, [P, P, P, P, P, LAW_FN, P, P, I]),
        ("adh_strip_check_inclined_law", I, [P, LAW_FN, P, P, I]),
        ("adh_strip_check_load", I, [P, P, I]),
        ("adh_strip_check_solve", I, [P, I, P, I]),
        ("adh_strip_check_order", I, [L]),
        ("adh_strip_estimate", I, [P, P, I, P]),
        ("adh_strip_change", I, [P, P, P, I]),
        ("adh_strip_stress", I, [D, D, IP, IP, P, P, P, D, L, I]),
        ("adh_strip_stress_scale", I, [P, P, P]),
        ("adh_strip_slope_scale", I, [P, P, P]),
        ("adh_strip_stress_inclined", I, [D, D, D, D, IP, IP, IP, P, P, P, P,
                                          D, L, I]),
        ("adh_strip_check_stress_inclined", I, [P, P, P, L, I]),
        ("adh_strip_stress_grid", I, [D, L]),
        ("adh_strip_check_stress", I, [P, P, L, I]),
        ("adh_strip_const_name", S, [I]), ("adh_strip_engine_name", S, [I]),
        ("adh_strip_const_defined", I, [P, I]),
        ("adh_strip_constants", I, [P, P, I]),
        ("adh_strip_engine_constants", I, [P, P, I]),
        ("adh_strip_kappa_chi", I, [P, P, P, I])]:
    _sig(getattr(lib, name), res, *args)

_sig(mpfr.mpfr_get_str, ctypes.c_void_p, S, ctypes.POINTER(ctypes.c_long),
     I, ctypes.c_size_t, P, I)
_sig(mpfr.mpfr_free_str, None, ctypes.c_void_p)
_sig(mpfr.mpfr_zero_p, I, P)
_sig(mpfr.mpfr_get_d, ctypes.c_double, P, I)
_sig(mpfr.mpfr_set_str, I, P, S, I, I)
_sig(mpfr.mpfr_set_d, I, P, ctypes.c_double, I)
_sig(mpfr.mpfr_div, I, P, P, P, I)
_sig(mpfr.mpfr_get_prec, L, P)
