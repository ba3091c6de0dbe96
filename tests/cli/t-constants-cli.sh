#!/bin/sh
# t-constants-cli.sh -- `adhcoef constants`: the command line and the engine's
# constants.
#
# Run by `make check` with top_builddir exported; ADHCOEF=/path/to/adhcoef
# overrides the program.  Exit status 0 pass, 1 fail, 77 skip.
#
#   - usage errors exit 2 with one "adhcoef: " line and nothing on stdout,
#     --digits beyond the limit included; an unwritable -o exits 1 with one
#     line and leaves nothing behind;
#   - CSV (name,value), JSON and text carry the same values; kappa = 1
#     marks c12 and b12 undefined and still gives chi_c12, chi_b12;
#   - tau, delta0, gamma0, delta1 equal `adhcoef values` (text header and
#     row 1), and inv_delta1 equals 1/delta_1 computed by bc from 60
#     digits of delta_1, rounded to 30;
#   - with --tau, kappa = exp(pi tau) and chi = tanh(pi tau/2) match bc;
#   - D = 20 is D = 40 rounded to 20 digits.
# The quadrature constants themselves are checked by t-constants.c.
# shellcheck disable=SC2086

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

# The shared harness: setup_program, run, bad, verdict, expect_*, no_tmp, AWKLIB.
. "$(dirname "$0")/clilib.sh"
setup_program t-constants-cli.sh 120

# usage_err DESCRIPTION PATTERN -- ARGS...
usage_err ()
{
  d_=$1
  p_=$2
  shift 3
  run "$@"
  expect_rc 2
  [ -s "$T/out" ] && bad "stdout is not empty"
  expect_one_error "$p_"
  verdict "usage error: $d_"
}

# value FILE NAME: the value of NAME in a name,value CSV.
value ()
{
  awk -F, -v n="$2" '$1 == n { print $2 }' "$1"
}


NAMES="kappa chi tau delta0 gamma0 delta1 inv_delta1 c1 c2 c12 chi_c12 b1 b2 b12 chi_b12 Lambda_c Lambda_1s C C1"

# ---------------------------------------------------------------------------
# Usage errors.

usage_err "no material" "--nu" -- constants --digits 5
usage_err "no --digits" "--digits" -- constants --nu 0.3
usage_err "--digits 0" "--digits" -- constants --nu 0.3 --digits 0
usage_err "--digits abc" "--digits" -- constants --nu 0.3 --digits abc
usage_err "--digits beyond the limit" "2001" -- constants --nu 0.3 --digits 2001
usage_err "--digits far beyond the limit" "--digits" -- constants --nu 0.3 --digits 99999999999999999999
usage_err "two materials" "--kappa" -- constants --nu 0.3 --kappa 2 --digits 5
usage_err "--nu 0.6" "nu: " -- constants --nu 0.6 --digits 5
usage_err "--nu abc" "nu: " -- constants --nu abc --digits 5
usage_err "--kappa 0.5" "kappa: " -- constants --kappa 0.5 --digits 5
usage_err "--tau -1" "tau: " -- constants --tau -1 --digits 5
usage_err "--tau 7" "tau: " -- constants --tau 7 --digits 5
usage_err "--plane-stress with --kappa" "--plane-stress" -- constants --kappa 2 --plane-stress --digits 5
usage_err "--format xml" "xml" -- constants --nu 0.3 --digits 5 --format xml
usage_err "unknown option" "--frobnicate" -- constants --nu 0.3 --digits 5 --frobnicate
usage_err "unexpected argument" "surplus" -- constants --nu 0.3 --digits 5 surplus
usage_err "option without its value" "--digits" -- constants --nu 0.3 --digits

mkdir "$T/u"
run constants --nu abc --digits 5 -o "$T/u/c.csv"
[ "$rc" -eq 2 ] || bad "exit code $rc, expected 2"
[ -n "$(ls -A "$T/u")" ] && bad "files were created: $(ls -A "$T/u")"
verdict "usage error with -o creates no file"

run constants --nu 0.3 --digits 5 -o "$T/missing/c.csv"
[ "$rc" -eq 1 ] || bad "exit code $rc, expected 1"
[ -s "$T/out" ] && bad "stdout is not empty"
expect_one_error "$T/missing/c.csv"
[ -e "$T/missing" ] && bad "the directory was created"
verdict "runtime error: -o into a missing directory"

# ---------------------------------------------------------------------------
# Formats.

run constants --nu 3/10 --digits 20
[ "$rc" -eq 0 ] || bad "exit code $rc"
[ -s "$T/err" ] && bad "stderr is not empty"
cp "$T/out" "$T/c20"
[ "$(head -n 1 "$T/c20")" = "name,value" ] || bad "first line is not 'name,value'"
got=$(awk -F, 'NR > 1 { printf "%s ", $1 }' "$T/c20")
[ "$got" = "$NAMES " ] || bad "names are '$got'"
[ "$(value "$T/c20" kappa)" = "9/5" ] || bad "kappa is not 9/5"
[ "$(value "$T/c20" chi)" = "2/7" ] || bad "chi is not 2/7"
p=$(awk -F, 'NR > 3 {
    m = $2; sub(/^-/, "", m); sub(/e.*/, "", m)
    if (m !~ /^[1-9]\.[0-9]+$/ || length(m) != 21 || $2 !~ /e[+-][0-9][0-9]$/) print $1 "=" $2
  }' "$T/c20")
[ -n "$p" ] && bad "not 20 digits: $p"
verdict "csv: nu = 3/10, name,value rows, exact kappa and chi, 20 digits"

# The published 6 digits of docs/math.md.
p=$(awk -F, '
  $1 == "b1" && sprintf("%.6f", $2) != "0.330761" { print $0 }
  $1 == "b2" && sprintf("%.6f", $2) != "0.715969" { print $0 }
  $1 == "b12" && sprintf("%.6f", $2) != "0.952436" { print $0 }' "$T/c20")
[ -n "$p" ] && bad "$p"
awk -F, '$1 == "chi_c12" && $2 + 0 >= 0 { exit 1 }' "$T/c20" || bad "chi_c12 >= 0"
verdict "csv: nu = 3/10 b1, b2, b12 as in docs/math.md, chi_c12 < 0"

if have_python3; then
  run constants --nu 3/10 --digits 20 --format json
  [ "$rc" -eq 0 ] || bad "exit code $rc"
  "$PY3" -c '
import json, sys
d = json.load(open(sys.argv[1]))
names = sys.argv[2].split()
rows = dict(l.strip().split(",", 1) for l in open(sys.argv[3]).readlines()[1:])
for n in names:
    if d.get(n) != rows[n]:
        sys.exit("%s: json %r, csv %r" % (n, d.get(n), rows[n]))
if d["input"] != "nu" or d["value"] != "3/10" or d["digits"] != 20:
    sys.exit("input/value/digits wrong")
for k in ("adhcoef", "mpfr", "gmp", "verification"):
    if k not in d:
        sys.exit("no " + k)
' "$T/out" "$NAMES" "$T/c20" 2>"$T/jerr" || bad "$(head -n 1 "$T/jerr")"
  verdict "json: valid, same values as the CSV, input and versions"
else
  echo "skip json: python3 is not installed"
fi

run constants --nu 3/10 --digits 20 --format text
[ "$rc" -eq 0 ] || bad "exit code $rc"
grep -F "verified by two independent precisions" "$T/out" >/dev/null || bad "no verification note"
grep -F "verified rigorously" "$T/out" >/dev/null || bad "no rigour note"
c1=$(value "$T/c20" c1)
grep -x -F "c1         = $c1" "$T/out" >/dev/null || bad "no line 'c1         = $c1'"
verdict "text: aligned lines, the verification notes"

run constants --nu 1/2 --digits 15
[ "$rc" -eq 0 ] || bad "exit code $rc"
cp "$T/out" "$T/half"
[ "$(value "$T/half" c12)" = "undefined (kappa = 1)" ] || bad "c12 is '$(value "$T/half" c12)'"
[ "$(value "$T/half" b12)" = "undefined (kappa = 1)" ] || bad "b12 is '$(value "$T/half" b12)'"
[ "$(value "$T/half" kappa)" = "1" ] || bad "kappa is not 1"
[ "$(value "$T/half" gamma0)" = "0" ] || bad "gamma0 is not 0"
[ "$(value "$T/half" delta1)" = "1.00000000000000e+00" ] || bad "delta1 is not 1"
case $(value "$T/half" chi_c12) in -6.37734487684989e-01) ;; *) bad "chi_c12 is '$(value "$T/half" chi_c12)'";; esac
if have_python3; then
  run constants --nu 1/2 --digits 15 --format json
  "$PY3" -c '
import json, sys
d = json.load(open(sys.argv[1]))
if d["c12"] is not None or d["b12"] is not None or "undefined" not in d:
    sys.exit("c12/b12 not null")
' "$T/out" 2>"$T/jerr" || bad "$(head -n 1 "$T/jerr")"
fi
verdict "nu = 1/2: c12, b12 undefined (kappa = 1), chi_c12 finite, exact engine values"

mkdir "$T/o"
run constants --kappa 5 --digits 25 --format json
cp "$T/out" "$T/o.ref"
run constants --kappa 5 --digits 25 --format json -o "$T/o/c.json"
[ "$rc" -eq 0 ] || bad "exit code $rc"
[ -s "$T/out" ] && bad "stdout is not empty"
cmp -s "$T/o/c.json" "$T/o.ref" || bad "the file differs from stdout"
[ "$(ls -A "$T/o")" = "c.json" ] || bad "files left: $(ls -A "$T/o")"
verdict "-o: the same bytes as stdout, nothing else left"

# ---------------------------------------------------------------------------
# The engine's constants against `adhcoef values`, 1/delta_1 against bc.

for mat in "--nu 3/10" "--nu 0" "--nu 1/2" "--kappa 5" "--tau 2" "--nu 1/4 --plane-stress"; do
  run constants $mat --digits 30
  [ "$rc" -eq 0 ] || bad "constants exit code $rc"
  cp "$T/out" "$T/c"
  # kept for the --tau checks below (the same command)
  [ "$mat" = "--tau 2" ] && cp "$T/out" "$T/c_tau2"
  run values $mat --nmax 1 --digits 30 --format text
  [ "$rc" -eq 0 ] || bad "values exit code $rc"
  for pair in tau:tau delta0:delta_0 gamma0:gamma_0; do
    want=$(sed -n "s/^${pair#*:} *= //p" "$T/out")
    got=$(value "$T/c" "${pair%%:*}")
    [ "$got" = "$want" ] || bad "${pair%%:*} $got, values has $want"
  done
  run values $mat --nmax 1 --digits 30
  want=$(awk -F, '$1 == "1" { print $3 }' "$T/out")
  got=$(value "$T/c" delta1)
  [ "$got" = "$want" ] || bad "delta1 $got, values has $want"
  if command -v bc >/dev/null 2>&1; then
    run values $mat --nmax 1 --digits 60
    d60=$(awk -F, '$1 == "1" { print $3 }' "$T/out")
    expr=$(printf '%s\n' "$d60" | awk '{ p = index($0, "e"); e = substr($0, p + 1) + 0;
      m = substr($0, 1, p - 1); if (e >= 0) print m "*10^" e; else print m "/10^" (-e) }')
    inv=$(printf 'scale = 90\n1/(%s)\n' "$expr" | bc 2>/dev/null | tr -d '\\\n')
    want=$(echo "$inv" | awk "$AWKLIB"'{ print round_plain($0, 30) }')
    got=$(value "$T/c" inv_delta1)
    [ "$want" = TIE ] || [ "$got" = "$want" ] || bad "inv_delta1 $got, 1/delta_1 by bc $want"
  fi
  cmd="adhcoef constants $mat --digits 30 (and values)"
  verdict "engine: $mat tau, delta0, gamma0, delta1 as 'adhcoef values', inv_delta1 = 1/delta_1"
done

# ---------------------------------------------------------------------------
# --tau: kappa and chi as decimals.

if command -v bc >/dev/null 2>&1; then
  for tau in 2 1/3 0.05; do
    if [ "$tau" = 2 ] && [ -s "$T/c_tau2" ]; then
      # `constants --tau 2 --digits 30` ran above (its exit status checked
      # there): the same output, not a second run
      cp "$T/c_tau2" "$T/out"
    else
      run constants --tau $tau --digits 30
      [ "$rc" -eq 0 ] || bad "exit code $rc"
    fi
    ref=$(printf 'scale = 80\np = 4*a(1)\nx = p*(%s)\ne(x)\n(e(x) - 1)/(e(x) + 1)\n' "$tau" \
          | bc -l 2>/dev/null | sed -e :a -e '/\\$/N' -e 's/\\\n//' -e ta)
    k=$(printf '%s\n' "$ref" | sed -n 1p | awk "$AWKLIB"'{ print round_plain($0, 30) }')
    c=$(printf '%s\n' "$ref" | sed -n 2p | awk "$AWKLIB"'{ print round_plain($0, 30) }')
    [ "$(value "$T/out" kappa)" = "$k" ] || bad "kappa $(value "$T/out" kappa), bc $k"
    [ "$(value "$T/out" chi)" = "$c" ] || bad "chi $(value "$T/out" chi), bc $c"
    verdict "--tau $tau: kappa = exp(pi tau), chi = tanh(pi tau/2) as bc -l, 30 digits"
  done
else
  echo "skip --tau against bc: bc is not installed"
fi

# ---------------------------------------------------------------------------
# Rounding: D = 20 is D = 40 rounded.

for mat in "--nu 1/3" "--tau 1/2"; do
  run constants $mat --digits 40
  cp "$T/out" "$T/d40"
  run constants $mat --digits 20
  [ "$rc" -eq 0 ] || bad "exit code $rc"
  p=$(awk -F, "$AWKLIB"'
    NR == FNR { v[$1] = $2; next }
    FNR > 1 && $2 ~ /e/ {
      w = round_sci(v[$1], 20)
      if (w != "TIE" && w != $2) print $1 ": " $2 " vs " v[$1]
      n++
    }
    END { if (n < 10) print "only " n " values compared" }' "$T/d40" "$T/out")
  [ -n "$p" ] && bad "$(printf '%s' "$p" | tr '\n' ';')"
  verdict "rounding: $mat, D = 20 is D = 40 rounded"
done

run constants --help
[ "$rc" -eq 0 ] || bad "exit code $rc"
for w in --nu --kappa --tau --digits --format "two independent" rigorously "undefined (kappa = 1)"; do
  grep -F -e "$w" "$T/out" >/dev/null || bad "help does not mention '$w'"
done
verdict "constants --help"

echo "t-constants-cli.sh: $npass passed, $nfail failed"
[ "$nfail" -eq 0 ]
