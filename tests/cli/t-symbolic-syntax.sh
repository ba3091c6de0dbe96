#!/bin/sh
# t-symbolic-syntax.sh -- `adhcoef symbolic` output reads back in the systems it
# targets, and means what the engine computes.
#
# Reference: `adhcoef values --tau 1/5` (the verified floating-point
# engine, a different algorithm).  gamma_12 and delta_12 from the symbolic
# output, evaluated by sympy, by Maxima and as compiled C at tau = 1/5 and
# the engine's gamma_0, delta_0, must agree with the engine's values (to 30
# digits for the exact syntaxes, 1e-13 for C's doubles).  A system that is
# not installed is skipped with a message; the test as a whole is skipped
# only if none of them could run.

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

set -u
LC_ALL=C
export LC_ALL
top_builddir=${top_builddir:-.}
ADHCOEF=${ADHCOEF:-$top_builddir/src/adhcoef}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/t-symbolic-syntax.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
fails=0
ran=0
fail () { echo "FAIL $*"; fails=$((fails + 1)); }
ok () { echo "ok $*"; ran=$((ran + 1)); }

"$ADHCOEF" values --tau 1/5 --nmax 12 --digits 40 > "$tmp/values.csv" || {
  echo "FAIL adhcoef values"; exit 1; }
row () { awk -F, -v n="$1" -v c="$2" '$1 == n { print $c }' "$tmp/values.csv"; }
g0=$(row 0 2); d0=$(row 0 3); g12=$(row 12 2); d12=$(row 12 3)

# The usage error.
if "$ADHCOEF" symbolic --nmax 3 --syntax fortran > "$tmp/out" 2> "$tmp/err"; then
  fail "--syntax fortran accepted"
elif [ $? -ne 2 ] || [ -s "$tmp/out" ] || ! grep -q "fortran" "$tmp/err"; then
  fail "--syntax fortran: wrong exit status or message"
else
  ok "bad --syntax refused"
fi

# Compare two decimal numbers to a relative tolerance.
close () {
  awk -v a="$1" -v b="$2" -v tol="$3" 'BEGIN {
    d = a - b; if (d < 0) d = -d; s = b < 0 ? -b : b;
    exit !(d <= tol * s) }'
}
# Compare the leading digits of two decimals (awk has only doubles): the
# mantissas to `n` digits after normalising the exponent form.
same_digits () {
  python_or_awk=$(printf '%s\n%s\n' "$1" "$2" | awk -v n="$3" '
    function norm(x,   m, e, i) {
      sub(/^ +/, "", x); neg = (substr(x, 1, 1) == "-"); if (neg) x = substr(x, 2)
      e = 0; if (match(x, /[eE]/)) { e = substr(x, RSTART + 1) + 0; x = substr(x, 1, RSTART - 1) }
      i = index(x, "."); if (i) { e += i - 2; x = substr(x, 1, i - 1) substr(x, i + 1) } else e += length(x) - 1
      while (substr(x, 1, 1) == "0" && length(x) > 1) { x = substr(x, 2); e-- }
      return (neg ? "-" : "") substr(x, 1, n) "e" e
    }
    { v[NR] = norm($0) } END { print (v[1] == v[2]) ? "same" : v[1] " vs " v[2] }')
  [ "$python_or_awk" = same ] || { echo "  $python_or_awk"; return 1; }
}

# sympy: the program is written first and each Python runs the check
# itself; only if that fails is it asked whether it has sympy at all (a
# Python without it is passed over, as before) -- one sympy import, about
# half a second, for a Python that has it, not two.
sym_rc=0
"$ADHCOEF" symbolic --nmax 12 --syntax sympy > "$tmp/sym.py" || sym_rc=1
cat > "$tmp/check.py" <<PY
import sympy
ns = {}
exec(open("$tmp/sym.py").read(), ns)
tau, g0s, d0s = ns['tau'], ns['gamma_0'], ns['delta_0']
# every coefficient is an exact rational
for name in ('gamma_12', 'delta_12', 'gamma_5', 'alpha_7', 'beta_7'):
    e = sympy.expand(ns[name])
    for c in sympy.Poly(e, tau, g0s, d0s).coeffs():
        assert isinstance(c, sympy.Rational), (name, c)
sub = {tau: sympy.Rational(1, 5), g0s: sympy.Float("$g0", 50), d0s: sympy.Float("$d0", 50)}
print(sympy.N(ns['gamma_12'].subs(sub), 40))
print(sympy.N(ns['delta_12'].subs(sub), 40))
PY
py=""
py_ok=0
for p in python3 /usr/bin/python3; do
  command -v "$p" > /dev/null 2>&1 || continue
  if "$p" "$tmp/check.py" > "$tmp/py.out" 2> "$tmp/py.err"; then
    py=$p; py_ok=1; break
  elif "$p" -c 'import sympy' 2> /dev/null; then
    py=$p; break
  fi
done
if [ -n "$py" ]; then
  [ "$sym_rc" -eq 0 ] || fail "symbolic sympy"
  if [ "$py_ok" -eq 1 ]; then
    if same_digits "$(sed -n 1p "$tmp/py.out")" "$g12" 30 &&
       same_digits "$(sed -n 2p "$tmp/py.out")" "$d12" 30; then
      ok "sympy reads the output; gamma_12, delta_12 agree with the engine to 30 digits"
    else
      fail "sympy values differ from the engine"
    fi
  else
    fail "sympy could not read the output: $(tail -n 3 "$tmp/py.err")"
  fi
else
  echo "skip sympy: python3 with sympy is not installed"
fi

# Maxima
if command -v maxima > /dev/null 2>&1; then
  "$ADHCOEF" symbolic --nmax 12 --syntax maxima > "$tmp/sym.mac" || fail "symbolic maxima"
  # bigfloat inputs: a decimal with e would be read as a double
  g0b=$(printf '%s' "$g0" | sed 's/e/b/'); d0b=$(printf '%s' "$d0" | sed 's/e/b/')
  out=$(cd "$tmp" && timeout 60 maxima --very-quiet --batch-string="
    batchload(\"sym.mac\")\$ fpprec : 45\$
    ratprint : false\$
    print(bfloat(subst([tau = 1/5, gamma_0 = $g0b, delta_0 = $d0b], gamma_12)))\$
    print(bfloat(subst([tau = 1/5, gamma_0 = $g0b, delta_0 = $d0b], delta_12)))\$
    print(is(ratnump(coeff(expand(gamma_12 * 1), tau, 3))))\$" 2>&1)
  vals=$(printf '%s\n' "$out" | grep -E '^ *-?[0-9]\.[0-9]+b[-+]?[0-9]+ *$' | sed 's/b/e/; s/ //g')
  v1=$(printf '%s\n' "$vals" | sed -n 1p); v2=$(printf '%s\n' "$vals" | sed -n 2p)
  if [ -z "$v1" ] || [ -z "$v2" ]; then
    fail "Maxima could not read the output: $(printf '%s' "$out" | tail -n 3)"
  elif same_digits "$v1" "$g12" 30 && same_digits "$v2" "$d12" 30; then
    ok "Maxima reads the output; gamma_12, delta_12 agree with the engine to 30 digits"
  else
    fail "Maxima values differ from the engine"
  fi
else
  echo "skip maxima: not installed"
fi

# C
cc=${CC:-cc}
if command -v "$cc" > /dev/null 2>&1; then
  "$ADHCOEF" symbolic --nmax 12 --syntax c > "$tmp/sym.h" || fail "symbolic c"
  cat > "$tmp/main.c" <<C
#include <stdio.h>
#include "sym.h"
int main (void) {
  printf ("%.17g\n%.17g\n", adh_sym_gamma_12 (0.2, $g0, $d0),
          adh_sym_delta_12 (0.2, $g0, $d0));
  return 0;
}
C
  if "$cc" -std=c99 -Wall -Wextra -pedantic -Werror -Wno-unused-function \
       -o "$tmp/main" "$tmp/main.c" 2> "$tmp/cc.err"; then
    "$tmp/main" > "$tmp/c.out"
    if close "$(sed -n 1p "$tmp/c.out")" "$g12" 1e-13 &&
       close "$(sed -n 2p "$tmp/c.out")" "$d12" 1e-13; then
      ok "the C syntax compiles warning-free and agrees with the engine to 1e-13"
    else
      fail "C values differ: $(cat "$tmp/c.out") vs $g12 $d12"
    fi
  else
    fail "the C syntax does not compile: $(head -n 5 "$tmp/cc.err")"
  fi
fi

# Mathematica and text: shape only (no Mathematica here).
"$ADHCOEF" symbolic --nmax 6 --syntax mathematica > "$tmp/sym.m" || fail "symbolic mathematica"
if grep -q '^gamma\[6\] = .*gamma\[0\]' "$tmp/sym.m" &&
   ! sed '1,/\*)/d' "$tmp/sym.m" | grep -q '_'; then
  ok "Mathematica syntax: gamma[n] = ...; no underscores (patterns)"
else
  fail "Mathematica syntax"
fi
"$ADHCOEF" symbolic --nmax 4 > "$tmp/sym.txt" || fail "symbolic text"
if grep -q '^gamma_4 = ' "$tmp/sym.txt" && grep -q '^delta_4 = ' "$tmp/sym.txt"; then
  ok "text syntax"
else
  fail "text syntax"
fi

echo "$ran passed, $fails failed"
[ "$fails" -eq 0 ] || exit 1
[ "$ran" -gt 0 ] || exit 77
exit 0
