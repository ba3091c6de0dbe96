#!/bin/sh
# t-inclined-cli.sh -- load --shear at the command line: the columns b,
# P1 and P2 obey the problem's own identities (P1 = L P2, homogeneity in
# E and the lengths, the half-plane's mirror b(L) b(-L) = a^2), L = 0 is
# the symmetric load, and bad requests get one line and exit 2.
# The digits themselves are checked in tests/strip/t-inclined.
# load --order 2 --shear 0 is the O((a/h)^2) model's symmetric load, and
# stress --order 2 --shear 0 its symmetric stresses.
# stress --shear: the first row at x = -a, the last at x = b (load's b),
# zero stresses there, the scaling q ~ E a/R, x ~ a, phi ~ a/R, and the
# refusals; its digits are checked in tests/strip/t-stress-inclined.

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
setup_program t-inclined-cli 120

col ()
{
  awk -F, -v n="$2" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == n) c = i }
    NR == 2 { print $c }' "$1"
}

run load --nu 1/3 --E 1 --R 1 --a 1 --model halfplane --shear 3/10 --digits 20
expect_rc 0
cp "$T/out" "$T/p"
run load --nu 1/3 --E 7 --R 2 --a 2 --model halfplane --shear 3/10 --digits 20
expect_rc 0
cp "$T/out" "$T/s"
run load --nu 1/3 --E 1 --R 1 --a 1 --model halfplane --shear -3/10 --digits 20
expect_rc 0
cp "$T/out" "$T/m"
p=$(awk -v b="$(col "$T/p" b)" -v P1="$(col "$T/p" P1)" -v P2="$(col "$T/p" P2)" \
      -v b2="$(col "$T/s" b)" -v Q2="$(col "$T/s" P2)" -v bm="$(col "$T/m" b)" \
      -v Pm="$(col "$T/m" P2)" 'BEGIN {
    if (P1 / (0.3 * P2) - 1 > 1e-15 || 1 - P1 / (0.3 * P2) > 1e-15) print "P1 " P1 " against 0.3 P2 " P2
    if (b2 / (2 * b) - 1 > 1e-15 || 1 - b2 / (2 * b) > 1e-15) print "b " b2 " against 2 x " b
    if (Q2 / (14 * P2) - 1 > 1e-15 || 1 - Q2 / (14 * P2) > 1e-15) print "P2 " Q2 " against 14 x " P2
    if (b * bm - 1 > 1e-15 || 1 - b * bm > 1e-15) print "b(L) b(-L) = " b * bm
    if (Pm * b * b / P2 - 1 > 1e-14 || 1 - Pm * b * b / P2 > 1e-14) print "P2(-L) b^2 = " Pm * b * b " against " P2 }')
[ -n "$p" ] && bad "$(printf '%s' "$p" | tr '\n' ';')"
grep -F 'two routes' "$T/p" >/dev/null || bad "the half-plane's basis is not two routes"
verdict "load --shear (half-plane): P1 = L P2, homogeneity, the mirror"

run load --nu 1/3 --E 1 --h 10 --R 1 --a 1 --shear 0 --digits 16
expect_rc 0
cp "$T/out" "$T/z"
run load --nu 1/3 --E 1 --h 10 --R 1 --a 1 --digits 16
[ "$(col "$T/z" P2)" = "$(col "$T/out" P2)" ] || bad "P2 $(col "$T/z" P2) against the symmetric $(col "$T/out" P2)"
[ "$(col "$T/z" b)" = "$(col "$T/z" a)" ] || bad "b $(col "$T/z" b) is not a"
[ "$(col "$T/z" P1)" = "0" ] || bad "P1 $(col "$T/z" P1) is not 0"
grep -F 'collocation+final_state,two routes' "$T/z" >/dev/null || bad "(1.4)'s basis is not two routes"
verdict "load --shear 0 on (1.4) is the symmetric load"

run load --nu 1/3 --E 1 --R 1 --model halfplane --load "$(col "$T/p" P2)" --shear 3/10 --digits 18
expect_rc 0
[ "$(col "$T/out" a)" = "1.00000000000000000e+00" ] || bad "a = $(col "$T/out" a), expected 1 (18 digits)"
p=$(awk -v x="$(col "$T/out" b)" -v y="$(col "$T/p" b)" 'BEGIN {
    if (x / y - 1 > 1e-15 || 1 - x / y > 1e-15) print "b " x " against " y }')
[ -n "$p" ] && bad "$p"
verdict "load --shear --load P2(1) gives a = 1 back (half-plane)"

run load --nu 1/3 --E 1 --R 1 --model halfplane --load 1/10 --shear 1/10 --digits 25
expect_rc 0
[ "$(col "$T/out" P2)" = "1.000000000000000000000000e-01" ] || bad "P2 = '$(col "$T/out" P2)'"
[ "$(col "$T/out" P1)" = "1.000000000000000000000000e-02" ] || bad "P1 = '$(col "$T/out" P1)'"
[ -n "$(col "$T/out" a)" ] && [ -n "$(col "$T/out" b)" ] || bad "an empty a or b"
verdict "load --shear --load at 25 digits: every cell printed"

run stress --nu 1/3 --E 1 --R 1 --a 1 --model halfplane --shear 3/10 --points 5 --slope
expect_rc 0
cp "$T/out" "$T/sp"
run stress --nu 1/3 --E 7 --R 2 --a 2 --model halfplane --shear 3/10 --points 5 --slope
expect_rc 0
cp "$T/out" "$T/ss"
[ "$(sed -n 1p "$T/sp")" = "x,q1,q2,phi" ] || bad "header '$(sed -n 1p "$T/sp")'"
p=$(paste -d, "$T/sp" "$T/ss" | awk -F, -v b="$(col "$T/p" b)" 'NR == 1 { next }
    function off(x, y) { return y == 0 ? x != 0 : (x / y - 1 > 1e-9 || 1 - x / y > 1e-9) }
    NR == 2 && ($1 != -1 || $2 != 0 || $3 != 0) { print "first row " $0 }
    NR == 6 && (off($1, b) || $2 != 0 || $3 != 0) { print "last row " $0 " (b = " b ")" }
    off($5, 2 * $1) || off($6, 7 * $2) || off($7, 7 * $3) || off($8, $4) { print "scaling " $0 }')
[ -n "$p" ] && bad "$(printf '%s' "$p" | tr '\n' ';')"
verdict "stress --shear (half-plane): x from -a to b, zero ends, the scaling"

run load --nu 1/3 --E 1 --h 10 --R 1 --a 1 --order 2 --shear 0 --digits 12
expect_rc 0
cp "$T/out" "$T/o2"
run load --nu 1/3 --E 1 --h 10 --R 1 --a 1 --order 2 --digits 12
[ "$(col "$T/o2" P2)" = "$(col "$T/out" P2_order2)" ] || bad "--order 2 --shear 0: P2 $(col "$T/o2" P2) against P2_order2 $(col "$T/out" P2_order2)"
grep -F 'collocation,two discretisations' "$T/o2" >/dev/null || bad "--order 2 --shear: basis is not two discretisations"
verdict "load --order 2 --shear 0 is the O((a/h)^2) model's symmetric load"

# stress --order 2 --shear 0: the O((a/h)^2) model's superposition at two
# discretisations gives its symmetric stresses (the series' psi in
# (2.6)) on every printed digit through the command line (the library's
# at a/h = 1/2, where the models differ in the third digit, are
# t-stress-inclined's)
run stress --nu 1/3 --E 1 --h 10 --R 1 --a 1 --order 2 --shear 0 --points 9 --digits 8
expect_rc 0
cut -d, -f1-3 "$T/out" >"$T/o2s"
run stress --nu 1/3 --E 1 --h 10 --R 1 --a 1 --order 2 --points 9 --digits 8
cut -d, -f1-3 "$T/out" | cmp -s - "$T/o2s" || bad "stress --order 2 --shear 0 differs from stress --order 2: $(cut -d, -f1-3 "$T/out" | diff - "$T/o2s" | head -n 2 | tr '\n' ';')"
verdict "stress --order 2 --shear 0 is the O((a/h)^2) model's symmetric stresses"

# the strip: --shear 0 is the symmetric strip's load (its own solver's
# Volterra equation), and --shear its columns and basis (the mirror, b'
# = a at a' = b with -L, is t-inclined-strip's, on the library's digits)
run load --nu 1/3 --E 1 --h 10 --R 1 --a 1 --model strip --shear 0 --digits 15
expect_rc 0
cp "$T/out" "$T/s0"
run load --nu 1/3 --E 1 --h 10 --R 1 --a 1 --model strip --digits 15
[ "$(col "$T/s0" P2)" = "$(col "$T/out" P2)" ] || bad "--model strip --shear 0: P2 $(col "$T/s0" P2) against the symmetric $(col "$T/out" P2)"
[ "$(col "$T/s0" b)" = "1.00000000000000e+00" ] || bad "--model strip --shear 0: b = $(col "$T/s0" b)"
run load --nu 1/3 --E 1 --h 10 --R 1 --a 1 --model strip --shear 3/10 --digits 15
expect_rc 0
cp "$T/out" "$T/s3"
grep -F 'superposition,two discretisations' "$T/s3" >/dev/null || bad "--model strip --shear: basis is not two discretisations"
[ "$(head -n 1 "$T/s3")" = "a,b,eta,mu_a,P1,P2,method,basis" ] || bad "--model strip --shear: columns $(head -n 1 "$T/s3")"
verdict "load --model strip --shear: L = 0 is the symmetric strip load; the columns"

refuse ()
{
  want_=$1
  shift
  run "$@"
  expect_rc 2
  expect_no_stdout
  expect_one_error "$want_"
  verdict "$* refused: $(head -n 1 "$T/err" | cut -c 1-70)"
}
refuse "beyond the range" load --nu 1/3 --E 1 --h 10 --R 1 --a 1 --shear 31/100
refuse "carries at most 16" load --nu 1/3 --E 1 --h 10 --R 1 --a 1 --shear 1/10 --model strip --digits 17
refuse "not --approach" load --nu 1/3 --E 1 --h 10 --R 1 --approach 1 --shear 1/10
refuse "must be positive" load --nu 1/3 --E 1 --h 10 --R 1 --load -1 --shear 1/10
refuse "no --plot" load --nu 1/3 --E 1 --h 10 --R 1 --a 1 --shear 1/10 --plot "$T/x.svg"
refuse "shear" load --nu 1/3 --E 1 --h 10 --R 1 --a 1 --shear x
refuse "digits" load --nu 1/3 --E 1 --h 10 --R 1 --a 1 --shear 1/10 --digits 51

refuse "beyond the range" stress --nu 1/3 --E 1 --h 10 --R 1 --a 1 --shear 31/100
refuse "not yet for the strip" stress --nu 1/3 --E 1 --h 10 --R 1 --a 1 --shear 1/10 --model strip
refuse "--slope goes with --shear" stress --nu 1/3 --E 1 --h 10 --R 1 --a 1 --slope
refuse "digits" stress --nu 1/3 --E 1 --h 10 --R 1 --a 1 --shear 1/10 --digits 13

echo "t-inclined-cli.sh: $npass passed, $nfail failed"
[ "$nfail" -eq 0 ]
