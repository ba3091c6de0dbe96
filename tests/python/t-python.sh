#!/bin/sh
# t-python.sh -- run tests/python/test_adhcoef.py and test_evaluator.py
# against the library just built (ADHCOEF_LIBRARY names it, so that a
# build outside the source tree works too).  Skips (77) without Python 3
# or a shared library.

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

: "${top_srcdir:=.}"
: "${top_builddir:=.}"
py=${PYTHON:-python3}
so=$top_builddir/src/.libs/libadhcoef.so
if [ "$py" = : ] || ! command -v "$py" >/dev/null 2>&1 || [ ! -f "$so" ]; then
  echo "skip t-python.sh: no Python 3 or no shared library"
  exit 77
fi
# the interpreter itself, found once: through a version manager's shim,
# as pyenv's, each of the four runs below starts several shells first
py=$("$py" -c 'import sys; print(sys.executable or "")' 2>/dev/null | grep . || echo "$py")
ADHCOEF_LIBRARY=$so PYTHONPATH=$top_srcdir/python${PYTHONPATH:+:$PYTHONPATH} \
  PYTHONDONTWRITEBYTECODE=1
export ADHCOEF_LIBRARY PYTHONPATH PYTHONDONTWRITEBYTECODE
# the docstrings' examples, as doctests, in every module of the
# package: each shows its output, and a public module without one fails
"$py" -c 'import doctest, sys, adhcoef, adhcoef.evaluator, adhcoef._lib
bad = 0
for m in (adhcoef, adhcoef.evaluator, adhcoef._lib):
    f, n = doctest.testmod(m)
    print("doctests of %s: %d of %d failed" % (m.__name__, f, n))
    bad += f or (n == 0 and m is not adhcoef._lib)
sys.exit(1 if bad else 0)' || exit 1
# without mpmath the package imports and computes at 53 bits; beyond,
# the error names the package to install, not a bare ModuleNotFoundError
"$py" -c 'import sys
sys.modules["mpmath"] = None          # as if python3-mpmath were missing
import adhcoef
assert adhcoef.value("A0", 2, nu="1/2") == -1.0
try:
    adhcoef.value("A0", 3, nu="1/3", prec=113)
except ModuleNotFoundError as e:
    sys.exit("FAIL a bare ModuleNotFoundError: %s" % e)
except ImportError as e:
    if "python3-mpmath" not in str(e):
        sys.exit("FAIL the message does not name python3-mpmath: %s" % e)
    print("ok without mpmath: %s" % e)
else:
    sys.exit("FAIL value(prec=113) without mpmath did not raise")' || exit 1
"$py" "$top_srcdir/tests/python/test_adhcoef.py" || exit $?
exec "$py" "$top_srcdir/tests/python/test_evaluator.py"
