#!/bin/sh
# t-install.sh -- the Python package installs and works outside the tree.
#   1. make install DESTDIR=...: the package lands in the pythondir
#      configure chose, which the configured interpreter reads (unless
#      configure warned that it reads nothing under the prefix); from a
#      clean directory, with the staged package on the path and the
#      staged library found by the loader (LD_LIBRARY_PATH: the soname),
#      it imports and computes.
#   2. A venv of the configured interpreter as the prefix, the package
#      where python/site-dir.py says that interpreter reads (as configure
#      would choose with --prefix=VENV): the venv's python imports it with
#      no PYTHONPATH and no library path (_config.py names the library).
#   3. pip install --no-build-isolation --no-index --target (offline,
#      the system's setuptools): the metadata's version is the package's
#      and configure's, the licence LGPL-3.0-or-later, and it computes.
# Also: the library's soname is the one the package loads, and
# $ADHCOEF_LIBRARY naming a missing file is an error, not a fallback.
# Skips (77) without Python 3 or a shared library.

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
  echo "skip t-install.sh: no Python 3 or no shared library"
  exit 77
fi
# real_py PROGRAM: the interpreter PROGRAM runs (PROGRAM if it does not
# say): called through a version manager's shim, as pyenv's, every run
# starts several shells first
real_py () { "$1" -c 'import sys; print(sys.executable or "")' 2>/dev/null | grep . || echo "$1"; }
py_cfg=$py
py=$(real_py "$py")
T=$(mktemp -d "${TMPDIR:-/tmp}/t-install.XXXXXX") || exit 1
trap 'rm -rf "$T"' 0
fail=0
bad() { echo "FAIL $*"; fail=1; }
unset PYTHONPATH ADHCOEF_LIBRARY
PYTHONDONTWRITEBYTECODE=1
export PYTHONDONTWRITEBYTECODE
top=$(cd "$top_srcdir" && pwd)
bld=$(cd "$top_builddir" && pwd)
mkdir "$T/clean"

# What a user runs: import from anywhere, compute, say where it came from.
cat >"$T/use.py" <<'PY'
import sys, adhcoef, adhcoef._lib as l
assert adhcoef.__version__ == sys.argv[1], (adhcoef.__version__, sys.argv[1])
d = adhcoef.value("delta", 0, nu="3/10")
assert d == 1.50531744236587, d
print(adhcoef.__file__, l.lib._name)
PY

soname=$(cd "$T/clean" && ADHCOEF_LIBRARY=$bld/src/.libs/libadhcoef.so \
  PYTHONPATH=$top/python "$py" -c 'import adhcoef._lib as l; print(l.SONAME)')
[ -n "$soname" ] && [ -e "$bld/src/.libs/$soname" ] ||
  bad "the package loads '$soname', which the build did not make: $(ls "$bld/src/.libs" | grep '\.so')"
v=$(PYTHONPATH=$top/python "$py" -c 'import sys; sys.path.insert(0, sys.argv[1] + "/adhcoef")
import _version; print(_version.__version__)' "$top/python")
[ "$v" = "${ADH_PACKAGE_VERSION:-}" ] ||
  bad "python/adhcoef/_version.py says $v, configure.ac $ADH_PACKAGE_VERSION"
if (cd "$T/clean" && ADHCOEF_LIBRARY=$T/none.so PYTHONPATH=$top/python \
      "$py" -c 'import adhcoef') 2>"$T/err"; then
  bad "ADHCOEF_LIBRARY naming no file still imported (another library)"
elif ! grep -q 'ADHCOEF_LIBRARY names a library that does not load' "$T/err"; then
  bad "ADHCOEF_LIBRARY naming no file: $(tail -n 1 "$T/err")"
fi

# 1. make install DESTDIR=
if ! ${MAKE:-make} -s -C "$bld" install DESTDIR="$T/root" >"$T/log1" 2>&1; then
  bad "make install DESTDIR=:"; tail -n 20 "$T/log1"
else
  pkg=$T/root$ADH_PYTHONDIR/adhcoef
  for f in __init__.py _lib.py evaluator.py _version.py _config.py; do
    [ -f "$pkg/$f" ] || bad "make install put no $ADH_PYTHONDIR/adhcoef/$f"
  done
  grep -qx "LIBDIR = \"$ADH_LIBDIR\"" "$pkg/_config.py" 2>/dev/null ||
    bad "_config.py does not name $ADH_LIBDIR: $(cat "$pkg/_config.py")"
  if [ "${ADH_PYTHON_READS_SITEDIR:-}" = yes ]; then
    "$py" -c 'import os, site, sys
d = os.path.normpath(sys.argv[1])
ds = [os.path.normpath(x) for x in site.getsitepackages() + sys.path if x]
sys.exit(0 if d in ds else 1)' "$ADH_PYTHONDIR" ||
      bad "$py_cfg ($py) does not read $ADH_PYTHONDIR, where make install put the package"
  else
    echo "note: configure warned that $py_cfg reads no directory under $ADH_PREFIX: $ADH_PYTHONDIR needs PYTHONPATH"
  fi
  if out=$(cd "$T/clean" && PYTHONPATH=$T/root$ADH_PYTHONDIR \
             LD_LIBRARY_PATH=$T/root$ADH_LIBDIR "$py" "$T/use.py" "$ADH_PACKAGE_VERSION" 2>&1); then
    case $out in
      "$pkg/"*" $soname") echo "ok make install DESTDIR=: $out" ;;
      *) bad "the staged package or library is not the one used: $out" ;;
    esac
  else
    bad "the package staged by make install DESTDIR= does not work: $out"
  fi
fi

# 2. a venv as the prefix: no PYTHONPATH, no library path
if "$py" -m venv --without-pip --system-site-packages "$T/venv" >"$T/log2" 2>&1; then
  rel=$("$T/venv/bin/python" "$top/python/site-dir.py" "$T/venv") ||
    bad "site-dir.py finds no package directory in a venv"
  if [ -n "$rel" ] && ${MAKE:-make} -s -C "$bld" install prefix="$T/venv" \
       pythondir="$T/venv/$rel" >"$T/log2" 2>&1; then
    if out=$(cd "$T/clean" && "$T/venv/bin/python" "$T/use.py" "$ADH_PACKAGE_VERSION" 2>&1); then
      case $out in
        "$T/venv/$rel/adhcoef/"*" $T/venv/lib/$soname") echo "ok make install into a venv, no PYTHONPATH: $out" ;;
        *) bad "the venv's package or library is not the one installed: $out" ;;
      esac
    else
      bad "the venv's python cannot use the package make install put there: $out"
    fi
  else
    bad "make install prefix=VENV:"; tail -n 20 "$T/log2"
  fi
else
  echo "note: no venv ($py -m venv failed: $(tail -n 1 "$T/log2")), step 2 not run"
fi

# 3. pip, offline, from a copy (pip builds in the directory it installs
# from), by the configured Python or else Debian's python3, whose pip,
# setuptools and wheel ./bootstrap installs.  Each candidate is asked as
# the interpreter it runs, once (python3 is often the configured one
# again), and in one process whether it has setuptools, wheel and pip
# (an import of pip, not a run of its command line: a pip that imports
# but does not run now fails step 3 rather than skipping it).
pip_py=
asked=
for p in "$py" python3 /usr/bin/python3; do
  command -v "$p" >/dev/null 2>&1 || continue
  [ "$p" = "$py" ] || p=$(real_py "$p")
  case " $asked " in *" $p "*) continue ;; esac
  asked="$asked $p"
  if "$p" -c 'import setuptools, wheel, pip' >/dev/null 2>&1; then
    pip_py=$p
    break
  fi
done
if [ -n "$pip_py" ]; then
  py=$pip_py
  mkdir "$T/src"
  cp -R "$top/python/pyproject.toml" "$top/python/adhcoef" "$T/src/"
  rm -rf "$T/src/adhcoef/_config.py" "$T/src/adhcoef/__pycache__"
  if (cd "$T/src" && PIP_DISABLE_PIP_VERSION_CHECK=1 PIP_NO_INPUT=1 \
        "$py" -m pip install --no-build-isolation --no-index --no-cache-dir \
        --target "$T/pip" .) >"$T/log3" 2>&1; then
    if out=$(cd "$T/clean" && PYTHONPATH=$T/pip LD_LIBRARY_PATH=$bld/src/.libs \
               "$py" -c 'import sys, importlib.metadata as md
m = md.metadata("adhcoef")
print(m["Version"], m["License"])
use = sys.argv.pop(1)
exec(open(use).read())' "$T/use.py" "$ADH_PACKAGE_VERSION" 2>&1); then
      case $out in
        "$ADH_PACKAGE_VERSION LGPL-3.0-or-later"*"$T/pip/adhcoef/"*) echo "ok pip --target ($py): $out" ;;
        *) bad "pip's package: unexpected metadata or location: $out" ;;
      esac
    else
      bad "the package pip installed does not work: $out"
    fi
  else
    bad "pip install --no-build-isolation --no-index:"; tail -n 20 "$T/log3"
  fi
else
  echo "note: no Python with pip, setuptools and wheel (./bootstrap installs them), step 3 not run"
fi
exit $fail
