#!/bin/sh
# t-approach-cli.sh -- the approach at the command line: the d and
# stiffness columns obey the problem's own identities, --approach
# inverts them, --plot-kind curve draws the load-indentation curve, and
# bad requests get one line and exit 2.
#   - homogeneity: scaling h, R, a by 2 doubles d and P2 and leaves the
#     stiffness (a load per length over a length, in E units) times 2/2;
#     E scales P2 and the stiffness, never d;
#   - --approach d(a) gives a back to the digits asked;
#   - the curve plot: reproducible, well-formed SVG;
#   - refusals: the half-plane (no approach), a negative approach, two
#     of --a/--load/--approach, --plot-kind without --plot or unknown,
#     an approach beyond (1.4)'s reach.
# The digits of d themselves are checked in tests/strip/t-approach.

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

. "$(dirname "$0")/clilib.sh"
setup_program t-approach-cli 300

col ()
{
  awk -F, -v n="$2" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == n) c = i }
    NR == 2 { print $c }' "$1"
}

run load --nu 1/3 --E 1 --h 4 --R 1 --a 1 --digits 16
expect_rc 0
cp "$T/out" "$T/base"
d1=$(col "$T/base" d)
S1=$(col "$T/base" stiffness)
P1=$(col "$T/base" P2)
run load --nu 1/3 --E 7 --h 8 --R 2 --a 2 --digits 16
expect_rc 0
cp "$T/out" "$T/scaled"
p=$(awk -v d1="$d1" -v S1="$S1" -v P1="$P1" -v d2="$(col "$T/scaled" d)" \
      -v S2="$(col "$T/scaled" stiffness)" -v P2="$(col "$T/scaled" P2)" 'BEGIN {
    if (d2 / (2 * d1) - 1 > 1e-15 || 1 - d2 / (2 * d1) > 1e-15) print "d " d2 " against 2 x " d1
    if (P2 / (14 * P1) - 1 > 1e-15 || 1 - P2 / (14 * P1) > 1e-15) print "P2 " P2 " against 14 x " P1
    if (S2 / (7 * S1) - 1 > 1e-15 || 1 - S2 / (7 * S1) > 1e-15) print "stiffness " S2 " against 7 x " S1 }')
[ -n "$p" ] && bad "$(printf '%s' "$p" | tr '\n' ';')"
verdict "load: d scales with the lengths and not with E, the stiffness with E"

run load --nu 1/3 --E 1 --h 4 --R 1 --approach "$d1" --digits 12
expect_rc 0
[ "$(col "$T/out" a)" = "1.00000000000e+00" ] || bad "a = $(col "$T/out" a), expected 1.00000000000e+00"
verdict "load --approach d(1) gives a = 1 to 12 digits"

run load --nu 1/3 --E 1 --h 4 --R 1 --a 1/10:1:6 --plot "$T/c1.svg" --plot-kind curve
expect_rc 0
run load --nu 1/3 --E 1 --h 4 --R 1 --a 1/10:1:6 --plot "$T/c2.svg" --plot-kind curve
cmp -s "$T/c1.svg" "$T/c2.svg" || bad "two runs differ"
grep -F "load against approach" "$T/c1.svg" >/dev/null || bad "no title"
if have_python3; then
  "$PY3" -c "import xml.dom.minidom,sys; xml.dom.minidom.parse(sys.argv[1])" "$T/c1.svg" 2>/dev/null \
    || bad "not well-formed XML"
fi
no_tmp "$T"
verdict "load --plot-kind curve: reproducible, well-formed SVG"

refuse ()
{
  want_=$1
  shift
  run load --nu 1/3 --E 1 --R 1 "$@"
  expect_rc 2
  expect_no_stdout
  expect_one_error "$want_"
  verdict "load $* refused: $(head -n 1 "$T/err" | cut -c 1-70)"
}
refuse "half-plane" --model halfplane --approach 1
refuse "positive" --h 4 --approach -1
refuse "exactly one" --h 4 --approach 1 --a 1
refuse "--plot-kind" --h 4 --a 1 --plot-kind curve
refuse "bar" --h 4 --a 1 --plot "$T/x.svg" --plot-kind bar
refuse "beyond the reach" --h 4 --approach 100
[ -e "$T/x.svg" ] && { bad "a plot was written"; verdict "no plot on refusal"; }

echo "t-approach-cli.sh: $npass passed, $nfail failed"
[ "$nfail" -eq 0 ]
