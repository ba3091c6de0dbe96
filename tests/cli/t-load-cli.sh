#!/bin/sh
# t-load-cli.sh -- `adhcoef load` and `adhcoef stress` on the command line.
#
# Run by `make check` with top_builddir exported; ADHCOEF=/path/to/adhcoef
# overrides the program.  Exit status 0 pass, 1 fail, 77 skip.
#
#   - bad physical inputs (E, h, R, a <= 0, a range backwards, a/h > 2,
#     --tau, an even K, a text format) exit 2 with one "adhcoef: " line
#     (the library's message) and nothing on stdout and no file; more
#     digits than the routes confirm exits 1 and names the a and the
#     digits they do, a range holding such a row prints nothing; an
#     unwritable -o exits 1 and leaves nothing;
#   - a/h = 0.05 .. 0.5 answer for nu = 0, 1/3, 0.49 (issue 11); MATH.md's
#     independent values at h = 10 a; stress at a/h = 1/4;
#   - the CSV has the columns of the issue, the JSON parses (python3) with
#     the same values;
#   - D = 15 is D = 30 rounded; h = 1e30 gives P2 = P2_halfplane to 20
#     digits and ratio 1; P2_halfplane = pi E a^2/(4 (1 - nu^2) R delta_1)
#     with delta_1 from `adhcoef constants` (bc, 40 digits);
#   - --load P2(a) gives back a to the printed digits;
#   - --closed-form K approaches the series as K grows; punch_deviation
#     equals |r_K| |mu a|^(K-1) with r_K from `adhcoef values`;
#   - stress: the trapezoid sum of q_2 is P2 (to the rule's accuracy), of
#     q_1 is 0; q_2 at nu = 1/2 is the Hertz pressure; both vanish at +-a;
#   - --plot writes the same SVG twice, and it parses as XML.
# The numerical checks of the load and the stresses are in t-load.c and
# t-stress.c; these check the command line around them.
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
setup_program t-load-cli.sh 120

STRIP="--nu 3/10 --E 1 --h 30 --R 100"

# refuse RC DESCRIPTION PATTERN -- ARGS...: exit RC, one line, no output.
refuse ()
{
  want_=$1
  d_=$2
  p_=$3
  shift 4
  mkdir -p "$T/r"
  run "$@" -o "$T/r/out.csv"
  expect_rc "$want_"
  expect_no_stdout
  expect_one_error "$p_"
  [ -n "$(ls -A "$T/r")" ] && bad "files were created: $(ls -A "$T/r")"
  rm -rf "$T/r"
  verdict "refused ($want_): $d_"
}

# col FILE NAME [ROW]: the value of column NAME in row ROW (default 1).
col ()
{
  awk -F, -v n="$2" -v r="${3:-1}" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == n) c = i }
    NR == r + 1 { print $c }' "$1"
}

# ---------------------------------------------------------------------------
# Refusals.

refuse 2 "E = 0" "E: '0' must be positive" -- load --nu 3/10 --E 0 --h 30 --R 100 --a 1
refuse 2 "E < 0" "E: '-1' must be positive" -- load --nu 3/10 --E -1 --h 30 --R 100 --a 1
refuse 2 "h = 0" "h: '0' must be positive" -- load --nu 3/10 --E 1 --h 0 --R 100 --a 1
refuse 2 "R < 0" "R: '-2' must be positive" -- load --nu 3/10 --E 1 --h 30 --R -2 --a 1
refuse 2 "a = 0" "a: '0' must be positive" -- load $STRIP --a 0
refuse 2 "a not a number" "a: 'x' is not a number" -- load $STRIP --a x
refuse 2 "range backwards" "backwards" -- load $STRIP --a 2:1:5
refuse 2 "range COUNT 1" "COUNT" -- load $STRIP --a 1:2:1
refuse 2 "range malformed" "A0:A1:COUNT" -- load $STRIP --a 1:2
refuse 2 "a/h > 2" "beyond the solvers' reach (a/h <= 2)" -- load $STRIP --a 61
refuse 2 "range reaching a/h > 2" "beyond the solvers' reach" -- load $STRIP --a 1:70:3
refuse 2 "load <= 0" "load: '0' must be positive" -- load $STRIP --load 0
refuse 2 "--a and --load" "exactly one" -- load $STRIP --a 1 --load 1
refuse 2 "neither --a nor --load" "exactly one" -- load $STRIP
refuse 2 "no --h" "E, h and R are all needed" -- load --nu 3/10 --E 1 --R 100 --a 1
refuse 2 "--tau" "tau: the strip needs nu" -- load --tau 0.1 --E 1 --h 30 --R 100 --a 1
refuse 2 "--kappa 7" "kappa: '7' gives nu" -- load --kappa 7 --E 1 --h 30 --R 100 --a 1
refuse 2 "even K" "odd" -- load $STRIP --a 1 --closed-form 4
refuse 2 "K = 1" "closed_form: K = 1" -- load $STRIP --a 1 --closed-form 1
refuse 2 "--format text" "csv or json" -- load $STRIP --a 1 --format text
refuse 2 "--digits 0" "digits: 0 is beyond the limit" -- load $STRIP --a 1 --digits 0
refuse 2 "--digits 1001" "digits: 1001 is beyond the limit (1 to 1000)" -- load $STRIP --a 1 --digits 1001
refuse 2 "unknown option" "--frobnicate" -- load $STRIP --a 1 --frobnicate
# What remains refused at run time: more digits than the series and the
# collocation confirm (nu = 0, a/h = 1/2: the series' terms are smallest
# near 1e-22, the collocation of degree 240 reaches about 200 digits), in
# well under a second, saying how many they do; a range with such a row
# is refused whole (no rows, no file).
refuse 1 "digits no route confirms" "the routes confirm" -- load --nu 0 --E 1 --h 1 --R 1 --a 1/2 --digits 600
refuse 1 "a range with such a row" "the routes confirm" -- load --nu 0 --E 1 --h 1 --R 1 --a 1/10:1/2:5 --digits 600
refuse 2 "an inverse beyond a/h <= 2" "beyond the reach" -- load $STRIP --load 1e6
refuse 2 "stress without --a" "--a" -- stress $STRIP
refuse 2 "stress a/h > 2" "beyond the solvers' reach" -- stress $STRIP --a 61
refuse 2 "stress --points 1" "points: 1 is beyond the limit (2 to" -- stress $STRIP --a 1 --points 1
refuse 2 "stress --digits 13" "digits: 13 is beyond the limit (1 to 12)" -- stress $STRIP --a 1 --digits 13
# Past the old radius: answers (issue 11).  The library's routes and
# basis at a/h = 1/20, 1/10, 1/4, 1/2 for these three materials are
# t-load.c's check_rows (the same strips, 16 digits); here the command
# line prints them, at the two ends of that range: both ends in one run
# per material, the range --a 1/20:1/2:2 (its rows are those of two runs
# of one a each: the rows of a range are computed one by one).
for nu in 0 1/3 0.49; do
  run load --nu $nu --E 1 --h 1 --R 1 --a 1/20:1/2:2
  expect_rc 0
  [ "$(awk 'END { print NR }' "$T/out")" -eq 3 ] || bad "nu = $nu: not 2 rows"
  r=0
  for eta in 1/20 1/2; do
    r=$((r + 1))
    case $eta in 1/20) want=5.000000000000000e-02 ;; *) want=5.000000000000000e-01 ;; esac
    [ "$(col "$T/out" eta $r)" = "$want" ] || bad "nu = $nu: row $r has eta $(col "$T/out" eta $r), not $eta"
    [ "$(col "$T/out" method $r)" = "series+closed_form" ] || bad "nu = $nu, a/h = $eta: method $(col "$T/out" method $r)"
    [ "$(col "$T/out" basis $r)" = "two routes" ] || bad "nu = $nu, a/h = $eta: basis $(col "$T/out" basis $r)"
  done
done
verdict "load answers for nu = 0, 1/3, 0.49 at a/h = 0.05 and 0.5 (series + closed form: two routes)"
# Beyond the series: the collocation, at two discretisations, cross-checked
# against the digits the series does fix (issue 19: nu = 0 at a/h = 0.9,
# nu = -1/2 at a/h = 1/4 and 1/2; the values against an independent
# solution are in tests/strip/t-ref.c).  nu = -1/2's two a come from one
# run, the range --a 1/4:1/2:2 (rows 1 and 2; "-" below: no new run).
for case in "0 9/10 9/10 1 9.0" "-1/2 1/4 1/4:1/2:2 1 2.5" "-1/2 1/2 - 2 5.0"; do
  set -- $case
  [ "$3" = - ] || run load --nu $1 --E 1 --h 1 --R 1 --a $3 --digits 20
  expect_rc 0
  [ "$(col "$T/out" eta $4)" = "${5}000000000000000000e-01" ] \
    || bad "nu = $1: row $4 has a/h = $(col "$T/out" eta $4), not $2"
  [ "$(col "$T/out" basis $4)" = "two discretisations" ] || bad "nu = $1, a/h = $2: basis $(col "$T/out" basis $4)"
  case "$(col "$T/out" method $4)" in collocation*) ;; *) bad "nu = $1, a/h = $2: method $(col "$T/out" method $4)" ;; esac
done
verdict "load: (1.4) to 20 digits where the series stops short (collocation)"
run load $STRIP --a 1:2:11
expect_rc 0
[ "$(awk 'END { print NR }' "$T/out")" -eq 12 ] || bad "not 11 rows"
verdict "load: an --a range past the old limit (|mu| a = rho/1.25 at a = 1.3)"
run load --nu 1/3 --E 1 --h 10 --R 1 --a 1 --order 2 --digits 6
[ "$(col "$T/out" P2)" = "9.20496e-01" ] && [ "$(col "$T/out" P2_order2)" = "9.27942e-01" ] \
  || bad "h = 10: P2 $(col "$T/out" P2), P2_order2 $(col "$T/out" P2_order2); MATH.md 0.920496, 0.927942"
expect_one_error "warning" "strip correction"
verdict "load: MATH.md's h = 10 a ((1.4) and O((a/h)^2), independent), and the warning against the strip correction"
run load --nu 1/3 --E 1 --h 4 --R 1 --a 1 --digits 20
P2=$(col "$T/out" P2)
run stress --nu 1/3 --E 1 --h 4 --R 1 --a 1 --points 401
p=$(awk -F, -v P="$P2" 'NR > 1 { x[NR] = $1; q1[NR] = $2; q2[NR] = $3; n = NR }
  END { for (i = 3; i <= n; i++) { h = x[i] - x[i-1]; s1 += h * (q1[i] + q1[i-1]) / 2; s2 += h * (q2[i] + q2[i-1]) / 2 }
    if (!((s2 - P) / P < 2e-4 && (P - s2) / P < 2e-4)) print "int q2 = " s2 " vs P2 = " P
    if (!(s1 < 1e-12 && s1 > -1e-12)) print "int q1 = " s1 }' "$T/out")
[ -n "$p" ] && bad "$p"
verdict "stress at a/h = 1/4: int q_2 = P2, int q_1 = 0"
# stress --model strip at a/h = 1 (beyond (1.4)): its integral is the
# strip's own load from `load --model strip` (a separate computation: the
# load solves the Volterra equation, the stresses integrate the
# increments' tractions), q_1 integrates to 0, both vanish at the ends
run load --nu 1/3 --E 2 --h 1 --R 3 --a 1 --model strip --digits 12
P2=$(col "$T/out" P2)
run stress --nu 1/3 --E 2 --h 1 --R 3 --a 1 --points 401 --model strip
expect_rc 0
p=$(awk -F, -v P="$P2" 'NR > 1 { x[NR] = $1; q1[NR] = $2; q2[NR] = $3; n = NR }
  END { for (i = 3; i <= n; i++) { h = x[i] - x[i-1]; s1 += h * (q1[i] + q1[i-1]) / 2; s2 += h * (q2[i] + q2[i-1]) / 2 }
    if (!((s2 - P) / P < 2e-4 && (P - s2) / P < 2e-4)) print "int q2 = " s2 " vs P2 = " P
    if (!(s1 < 1e-12 && s1 > -1e-12)) print "int q1 = " s1
    if (q1[2] != 0 || q2[2] != 0 || q1[n] != 0 || q2[n] != 0) print "not zero at the ends" }' "$T/out")
[ -n "$p" ] && bad "$p"
verdict "stress --model strip at a/h = 1: int q_2 = the strip's P2, int q_1 = 0, zero at the ends"
refuse 2 "stress --model strip with --order 2" "--order 2" -- stress --nu 1/3 --E 1 --h 4 --R 1 --a 1 --model strip --order 2
refuse 2 "stress --model strip beyond a/h = 2" "beyond the solvers' reach" -- stress --nu 1/3 --E 1 --h 1 --R 1 --a 3 --model strip
run stress --nu 0.49 --E 1 --h 4 --R 1 --a 1 --points 11 --order 2
expect_rc 0
verdict "stress --order 2 at nu = 0.49, a/h = 1/4"

run load $STRIP --a 1 -o "$T/missing/l.csv"
expect_rc 1
expect_one_error "$T/missing/l.csv"
[ -e "$T/missing" ] && bad "the directory was created"
verdict "runtime error: -o into a missing directory"

# ---------------------------------------------------------------------------
# The table.

# The range 1/10:1:4, a = 0.1, 0.4, 0.7 and 1 (the ends of the former
# ten rows 1/10:1:10 and two between, every third of them): each row's
# checks are its own, the same rules on each, and four rows carry a
# range's columns, its first and last row and its steps.
run load $STRIP --a 1/10:1:4 --digits 30
expect_rc 0
expect_no_stderr
cp "$T/out" "$T/l30"
[ "$(head -n 1 "$T/l30")" = "a,eta,mu_a,P2,P2_halfplane,ratio,d,stiffness,terms,model_error,K,method,basis" ] \
  || bad "header is '$(head -n 1 "$T/l30")'"
[ "$(awk 'END { print NR }' "$T/l30")" -eq 5 ] || bad "not 4 rows"
[ "$(col "$T/l30" a 3)" = "7.00000000000000000000000000000e-01" ] || bad "third a is $(col "$T/l30" a 3)"
[ "$(col "$T/l30" a 4)" = "1.00000000000000000000000000000e+00" ] || bad "last a is $(col "$T/l30" a 4)"
[ "$(col "$T/l30" eta 1)" = "3.33333333333333333333333333333e-03" ] || bad "first eta is $(col "$T/l30" eta 1)"
p=$(awk -F, 'NR > 1 && !($6 < 1 && $6 > 0.99 && $4 < $5 && $3 < 0) { print NR }' "$T/l30")
[ -n "$p" ] && bad "rows $p: not 0.99 < ratio < 1, P2 < P2_halfplane, mu_a < 0"
verdict "load: columns, 30 digits, adhesion lowers the load"

# (this run also writes the first of the two plots compared below)
run load $STRIP --a 1/10:1:4 --digits 15 --plot "$T/p1.svg"
expect_rc 0
[ "$(awk 'END { print NR }' "$T/out")" -eq 5 ] || bad "not 4 rows"
p=$(awk -F, "$AWKLIB"'
  NR == FNR { for (j = 1; j <= 6; j++) v[FNR, j] = $j; next }
  FNR > 1 { for (j = 1; j <= 6; j++) { r = round_sci(v[FNR, j], 15)
    if (r != "TIE" && r != $j) print "row " FNR - 1 " col " j ": " $j " vs " r } }' "$T/l30" "$T/out")
[ -n "$p" ] && bad "$(printf '%s' "$p" | head -n 3 | tr '\n' ';')"
verdict "load: D = 15 is D = 30 rounded"

run load --nu 3/10 --E 1 --h 1e30 --R 100 --a 1 --digits 20
[ "$(col "$T/out" P2)" = "$(col "$T/out" P2_halfplane)" ] || bad "P2 $(col "$T/out" P2) vs $(col "$T/out" P2_halfplane)"
[ "$(col "$T/out" ratio)" = "1.0000000000000000000e+00" ] || bad "ratio $(col "$T/out" ratio)"
cp "$T/out" "$T/hp"
verdict "load: h = 1e30 is the half-plane to 20 digits"

if command -v bc >/dev/null 2>&1; then
  run constants --nu 3/10 --digits 45
  d1=$(awk -F, '$1 == "delta1" { print $2 }' "$T/out" | sed 's/e+00//; s/e-01/ * 0.1/')
  # pi E a^2/(4 (1 - nu^2) R delta_1), E = 1, a = 1, R = 100, nu = 3/10
  want=$(echo "scale=60; (4 * a(1)) / (4 * (1 - 0.09) * 100 * ($d1))" | bc -l)
  got=$(col "$T/hp" P2_halfplane)
  r=$(awk "$AWKLIB"' BEGIN { print round_plain("'"$want"'", 20) }')
  [ "$r" = "$got" ] || bad "P2_halfplane $got, bc gives $r"
  verdict "load: P2_halfplane = pi E a^2/(4 (1 - nu^2) R delta_1) (bc)"
else
  skip "load: P2_halfplane against bc (no bc)"
fi

# The inverse.
P=$(col "$T/l30" P2 3)   # a = 7/10
run load $STRIP --load "$P" --digits 25
expect_rc 0
a=$(col "$T/out" a)
[ "$a" = "7.000000000000000000000000e-01" ] || bad "--load P2(0.7) gives a = $a"
verdict "load --load: P2(7/10) gives back 7/10 to 25 digits"

# JSON.
run load $STRIP --a 1/2:1:2 --digits 12 --format json
expect_rc 0
if have_python3; then
  printf '%s\n' "import json, sys" \
    "d = json.load(open(sys.argv[1]))" \
    "print(len(d['rows']), d['rows'][1]['P2'], d['rows'][1]['terms'])" > "$T/j.py"
  got=$("$PY3" "$T/j.py" "$T/out" 2>&1)
  run load $STRIP --a 1/2:1:2 --digits 12
  want="2 $(col "$T/out" P2 2) $(col "$T/out" terms 2)"
  [ "$got" = "$want" ] || bad "json gives '$got', csv '$want'"
  verdict "load --format json parses and carries the csv's strings"
else
  skip "load --format json (no python3)"
fi

# The closed form.
# the series' P2(1) to 30 digits: the last row (a = 1) of the table l30
[ "$(col "$T/l30" a 4)" = "1.00000000000000000000000000000e+00" ] || bad "l30's row 4 is not a = 1"
s=$(col "$T/l30" P2 4)
prev=1
for K in 3 5 9 21; do
  run load $STRIP --a 1 --digits 30 --closed-form $K
  expect_rc 0
  [ "$(head -n 1 "$T/out")" = "a,eta,mu_a,P2,P2_halfplane,ratio,d,stiffness,terms,model_error,punch_deviation,K,method,basis" ] \
    || bad "header: $(head -n 1 "$T/out")"
  d=$(awk -v a="$(col "$T/out" P2)" -v b="$s" 'BEGIN { d = (a - b) / b; print d < 0 ? -d : d }')
  awk -v d="$d" -v p="$prev" 'BEGIN { exit !(d < p || d < 1e-28) }' || bad "K = $K: |P2_K/P2 - 1| = $d, not below $prev"
  prev=$d
done
[ "$(awk -v d="$prev" 'BEGIN { print (d < 1e-25) }')" = 1 ] || bad "K = 21 is $prev from the series"
verdict "load --closed-form: K = 3, 5, 9, 21 approach the series"

run values --nu 3/10 --nmax 5 --digits 20
r5=$(awk -F, '$1 == 5 { print $5 }' "$T/out")
run load $STRIP --a 2 --closed-form 5 --digits 20
x=$(col "$T/out" mu_a)
got=$(col "$T/out" punch_deviation)
want=$(awk -v r="$r5" -v x="$x" 'BEGIN { v = r * x^4; if (v < 0) v = -v; printf "%.2e", v }')
[ "$got" = "$want" ] || bad "punch_deviation $got, |r_5| |mu a|^4 = $want"
expect_rc 0
verdict "load --closed-form 5 beyond the radius: punch_deviation = |r_K| |mu a|^(K-1)"

# The O((a/h)^2) model.
refuse 2 "--order 3" "order: 3 is neither 1" -- load $STRIP --a 1 --order 3
refuse 2 "--order 2 with --closed-form" "--order 2" -- load $STRIP --a 1 --order 2 --closed-form 5
run load --nu 1/2 --E 1 --h 10 --R 100 --a 1:2:2 --order 2 --digits 25
expect_rc 0
[ "$(head -n 1 "$T/out")" = "a,eta,mu_a,P2,P2_halfplane,ratio,d,stiffness,terms,model_error,P2_order2,order2_change,K,method,basis" ] \
  || bad "header: $(head -n 1 "$T/out")"
cp "$T/out" "$T/o2"
if command -v bc >/dev/null 2>&1; then
  run constants --nu 1/2 --digits 40
  b2=$(awk -F, '$1 == "b2" { print $2 }' "$T/out" | sed 's/e-01/ * 0.1/; s/e+00//')
  for r in 1 2; do
    P=$(col "$T/o2" P2 $r | sed 's/e-0\([0-9]\)/ * 10^-\1/')
    eta=$(col "$T/o2" eta $r | sed 's/e-0\([0-9]\)/ * 10^-\1/')
    want=$(echo "scale=50; ($P) / (1 - ($b2) * ($eta)^2)" | bc -l)
    got=$(col "$T/o2" P2_order2 $r)
    w=$(awk "$AWKLIB"' BEGIN { print round_plain("'"$want"'", 20) }')
    g=$(awk "$AWKLIB"' BEGIN { print round_sci("'"$got"'", 20) }')
    [ "$w" = "$g" ] || bad "row $r: P2_order2 $got, P2/(1 - b_2 eta^2) = $w"
  done
  verdict "load --order 2 at nu = 1/2 is m a^2/(2R)/(1 - b_2 a^2/h^2) (bc)"
else
  skip "load --order 2 against bc (no bc)"
fi

# Units: P_2 is linear in E, so E = 1e11 gives the digits of E = 1 (a
# tolerance measured in the load's units would fail here).
run load --nu 3/10 --E 1 --h 1 --R 1 --a 1/100:3/100:3 --order 2 --digits 15
cp "$T/out" "$T/e1"
run load --nu 3/10 --E 1e11 --h 1 --R 1 --a 1/100:3/100:3 --order 2 --digits 15
expect_rc 0
p=$(awk -F, 'NR == FNR { for (j = 4; j <= 10; j++) v[FNR, j] = $j; next }
  FNR > 1 { for (j = 4; j <= 10; j++) if (j != 6 && j != 7 && j != 8) {
      a = v[FNR, j]; b = $j; sub(/e.*/, "", a); sub(/e.*/, "", b)
      if (a != b) print "row " FNR - 1 " col " j ": " v[FNR, j] " vs " $j } }' "$T/e1" "$T/out")
[ -n "$p" ] && bad "$(printf '%s' "$p" | head -n 3 | tr '\n' ';')"
verdict "load --order 2: E = 1e11 has the digits of E = 1 (P_2 linear in E)"

# Warnings.
run load --nu 3/10 --E 1 --h 1 --R 100 --a 1/1000:1/5:3 --closed-form 7
expect_rc 0
expect_one_error "warning" "model_error"
verdict "load warns once when model_error is not below the strip correction"

# ---------------------------------------------------------------------------
# stress.

P2=$(col "$T/l30" P2 4)   # a = 1 (the table above)
# (this run also draws the plot of "stress --plot" below: the table on
# stdout is the same bytes with --plot as without)
run stress $STRIP --a 1 --points 401 --plot "$T/s.svg"
expect_rc 0
expect_no_stderr
[ "$(head -n 1 "$T/out")" = "x,q1,q2" ] || bad "header $(head -n 1 "$T/out")"
p=$(awk -F, -v P="$P2" 'NR > 1 { x[NR] = $1; q1[NR] = $2; q2[NR] = $3; n = NR }
  END {
    for (i = 3; i <= n; i++) { h = x[i] - x[i-1]; s1 += h * (q1[i] + q1[i-1]) / 2; s2 += h * (q2[i] + q2[i-1]) / 2 }
    if (q1[2] != 0 || q2[2] != 0 || q1[n] != 0 || q2[n] != 0) print "not 0 at the edges"
    if (!((s2 - P) / P < 2e-4 && (P - s2) / P < 2e-4)) print "int q2 = " s2 " vs P2 = " P
    if (!(s1 < 1e-12 && s1 > -1e-12)) print "int q1 = " s1
    for (i = 2; i <= n; i++) if (q2[i] < 0) { print "q2 < 0 at " x[i]; break }
  }' "$T/out")
[ -n "$p" ] && bad "$(printf '%s' "$p" | tr '\n' ';')"
verdict "stress: int q_2 = P2 (trapezoid), int q_1 = 0, zero at the edges"

run stress --nu 1/2 --E 3 --h 5 --R 2 --a 1 --points 9
p=$(awk -F, 'NR > 1 { m = 3 * 3.141592653589793 / (2 * 0.75); h = m / (3.141592653589793 * 2) * sqrt(1 - $1 * $1)
    d = $3 - h; if (d < 0) d = -d; if (d > 1e-9 * m) print $1 ": " $3 " vs Hertz " h }' "$T/out")
[ -n "$p" ] && bad "$p"
verdict "stress: nu = 1/2 gives the Hertz pressure (m/(pi R)) sqrt(a^2 - x^2)"

run stress $STRIP --a 1 --points 5 --format json
if have_python3; then
  got=$("$PY3" -c "import json,sys; d=json.load(open('$T/out')); print(len(d['rows']), d['rows'][2]['x'])" 2>&1)
  [ "$got" = "5 0" ] || bad "json: $got"
fi
verdict "stress --format json"

# Plots.
# p1.svg is the D = 15 table's above (four rows: the plot's rules do not
# depend on how many)
run load $STRIP --a 1/10:1:4 --digits 15 --plot "$T/p2.svg"
cmp -s "$T/p1.svg" "$T/p2.svg" || bad "two runs differ"
grep -F "P2 / P2_halfplane" "$T/p1.svg" >/dev/null || bad "no title"
if have_python3; then
  "$PY3" -c "import xml.dom.minidom,sys; xml.dom.minidom.parse(sys.argv[1])" "$T/p1.svg" 2>/dev/null \
    || bad "not well-formed XML"
fi
no_tmp "$T"
verdict "load --plot: reproducible, well-formed SVG"

# s.svg: drawn by the stress run of 401 points above
[ -s "$T/s.svg" ] || bad "no plot written"
grep -F "q2 (pressure)" "$T/s.svg" >/dev/null || bad "no q2 curve"
verdict "stress --plot"

# radius: the boundary of the refusal is the eta_load it prints.
run radius --nu 3/10
expect_rc 0
eta=$(awk -F, '$1 == "eta_load" { print $2 }' "$T/out")
rho=$(awk -F, '$1 == "rho" { print $2 }' "$T/out")
[ "$rho" = "0.0353934" ] || bad "rho(3/10) = $rho, docs/convergence.md gives 0.0353934"
lo=$(awk -v e="$eta" 'BEGIN { printf "%.6f", 30 * e * 0.999 }')
hi=$(awk -v e="$eta" 'BEGIN { printf "%.6f", 30 * e * 1.001 }')
# both sides in one run: the range LO:HI:2 has just the rows a = LO and
# a = HI, and a range with a row refused is refused whole
run load $STRIP --a "$lo:$hi:2" --digits 10
[ "$rc" -eq 0 ] || bad "a = $lo (just below eta_load h) or $hi (just above) refused"
[ "$(awk 'END { print NR }' "$T/out")" -eq 3 ] || bad "not the 2 rows a = $lo, $hi"
verdict "radius: load answers on both sides of eta_load = $eta (the plateau)"

run radius --nu 0 --nmax 2000
expect_rc 0
p=$(awk -F, 'NR > 1 && $1 >= 1000 { d = $2 - $3; if (d < 0) d = -d; if (d > 0.005) print $1 }' "$T/out")
[ -n "$p" ] && bad "measured and predicted differ by > 0.005 at n = $(echo $p | cut -c 1-40)"
[ "$(awk 'END { print NR }' "$T/out")" -eq 1982 ] || bad "not the rows n = 20..2000"
verdict "radius --nmax: measured follows the prediction"
refuse 2 "radius --every without --nmax" "--every" -- radius --nu 0 --every 5
refuse 2 "radius --nmax at tau = 0" "tau" -- radius --nu 1/2 --nmax 100

# --model strip: the strip itself (exact kernels), with (1.4) and the
# O((a/h)^2) model beside it.  The references are docs/math.md's table
# (nu = 1/3, E = R = a = 1, h = 10: (1.4) 0.920496, O((a/h)^2) 0.927942,
# half-plane 0.927234, found by independent solutions), the strip lying
# within O((a/h)^3) of the O((a/h)^2) model.
run load --nu 1/3 --E 1 --h 10 --R 1 --a 1 --model strip --order 2 --digits 15
expect_rc 0
[ "$(col "$T/out" P2_paper | cut -c 1-8)" = "9.204964" ] || bad "P2_paper $(col "$T/out" P2_paper), not (1.4)'s 0.920496"
[ "$(col "$T/out" P2_order2 | cut -c 1-8)" = "9.279418" ] || bad "P2_order2 $(col "$T/out" P2_order2), not 0.927942"
[ "$(col "$T/out" P2_halfplane | cut -c 1-8)" = "9.272344" ] || bad "P2_halfplane $(col "$T/out" P2_halfplane)"
awk -v s="$(col "$T/out" P2)" -v o="$(col "$T/out" P2_order2)" -v c="$(col "$T/out" order2_change)" 'BEGIN {
  d = o / s - 1; if (d < 0) d = -d; e = c - (o / s - 1); if (e < 0) e = -e
  exit !(d <= 2e-3 && e <= 2e-5) }' || bad "strip $(col "$T/out" P2) not within 2 (a/h)^3 of the O((a/h)^2) model, or order2_change wrong"
case "$(col "$T/out" method)" in superposition\;order2:*\;paper:*) ;; *) bad "method $(col "$T/out" method)" ;; esac
[ "$(col "$T/out" basis)" = "two discretisations" ] || bad "basis $(col "$T/out" basis)"
verdict "load --model strip: the strip beside (1.4) and the O((a/h)^2) model"
run load --nu 1/3 --E 1 --h 1 --R 1 --a 3/2 --model strip --digits 12
expect_rc 0
[ -n "$(col "$T/out" P2_paper)" ] || bad "(1.4) does not answer at a/h = 1.5"
awk -v r="$(col "$T/out" ratio)" -v p="$(col "$T/out" paper_change)" 'BEGIN { exit !(r > 1.2 && r < 2 && p < -0.2) }' \
  || bad "ratio $(col "$T/out" ratio), paper_change $(col "$T/out" paper_change) at a/h = 1.5"
verdict "load --model strip at a/h = 1.5: (1.4) beside it, far off"
refuse 2 "--model strip beyond a/h = 2" "a/h = 2.5) is beyond the solvers' reach" -- load --nu 1/3 --E 1 --h 2 --R 1 --a 5 --model strip
refuse 2 "--model strip with 18 digits" "at most 16" -- load --nu 1/3 --E 1 --h 10 --R 1 --a 1 --model strip --digits 18
# the inverse on the strip: the load of a = 1 at h = 10 (computed above,
# given to 12 digits) gives back a = 1 to the 10 digits asked (this
# comment claimed 12 digits and a check of a/h = 1.02 that no line here
# makes)
run load --nu 1/3 --E 1 --h 10 --R 1 --load 9.27840511952e-1 --model strip --digits 10
expect_rc 0
[ "$(col "$T/out" a)" = "1.000000000e+00" ] || bad "a = $(col "$T/out" a) for the load of a = 1"
verdict "load --model strip --load: the strip's inverse gives a back"
refuse 2 "--model strip --load with 16 digits" "at most 14" -- load --nu 1/3 --E 1 --h 10 --R 1 --load 1 --model strip --digits 16
refuse 2 "--model strip --load beyond a/h = 2" "beyond the reach" -- load --nu 1/3 --E 1 --h 1 --R 1 --load 100 --model strip --digits 6
refuse 2 "--model bad" "not halfplane, paper, order2 or strip" -- load --nu 1/3 --E 1 --h 10 --R 1 --a 1 --model exact
run load --nu 0 --E 1 --h 2 --R 100 --a 1 --order 2 --digits 10
expect_rc 0
case "$(col "$T/out" method)" in *order2:collocation*) ;; *) bad "method $(col "$T/out" method)" ;; esac
verdict "--order 2 at nu = 0, a/h = 1/2: the collocation answers where the series in a cannot"

run load --help
expect_rc 0
for w in --a --load --closed-form --plot --model model_error punch_deviation P2_paper paper_change radius; do
  grep -F -e "$w" "$T/out" >/dev/null || bad "help does not mention '$w'"
done
verdict "load --help"

echo "t-load-cli.sh: $npass passed, $nfail failed"
[ "$nfail" -eq 0 ]
