#!/bin/sh
# t-reliability.sh -- nothing lost, nothing partial, nothing silently
# wrong (issue 12): the -o contract, stdout failures, duplicate options,
# the messages of refused numbers, the cost limits and `stress` far out of
# double's range.
#
# Run by `make check` with top_builddir exported; ADHCOEF=/path/to/adhcoef
# overrides the program.  Exit status 0 pass, 1 fail, 77 skip.
#
#   - -o: SIGTERM and SIGINT during a long run leave no temporary file and
#     no output; /dev/full fails (exit 1, one line); /dev/null, a FIFO and
#     a symlink to /dev/full are written through and stay what they are; a
#     symlink to a regular file stays a symlink and its target is
#     replaced; a 0600 file stays 0600; a 250-character name works;
#   - stdout full (/dev/full) or closed: --help, --version, a subcommand's
#     --help, stability's summary, check's report, symbolic and values fail
#     with exit 1 and one line;
#   - load and stress --plot: a failing plot leaves no table, -o X --plot X
#     is refused (exit 2); a load that fails after a warning prints one line;
#   - an option given twice is refused (exit 2, one line) in every
#     subcommand, header's repeatable --type excepted; "double," is refused
#     like ",double";
#   - a number refused for its length or exponent says so, and the echo of
#     a 100000-character input is cut short;
#   - the cost limits of load --a ranges, symbolic --nmax and stability
#     --types mpfr:BITS --nmax N;
#   - stress at E = 1e309, 1e-310, 1e-320, 1e1000 (R = 100), a = 1e-1000: every
#     value finite, and equal to the E = 1 (or a = 1e-10) row times the
#     scale, by homogeneity (q = (m a/R) Q(a/h)): the mantissas agree and
#     the exponents shift by exactly the scale's; the JSON parses.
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

. "$(dirname "$0")/clilib.sh"
setup_program t-reliability.sh 60

V="values --nu 3/10 --nmax 5 --digits 12"

# refuse RC DESCRIPTION PATTERN... -- ARGS...: exit RC, one line naming
# each PATTERN, no stdout.
refuse ()
{
  want_=$1
  d_=$2
  shift 2
  : >"$T/pats"
  while [ "$1" != "--" ]; do
    printf '%s\n' "$1" >>"$T/pats"
    shift
  done
  shift
  run "$@"
  expect_rc "$want_"
  expect_no_stdout
  while IFS= read -r p_; do
    expect_one_error "$p_"
  done <"$T/pats"
  verdict "refused ($want_): $d_"
}

# ---------------------------------------------------------------------------
# -o onto unusual destinations.

run $V
cp "$T/out" "$T/ref.csv"

mkdir "$T/d"
# Devices: copies made with mknod (as root), never the system's own, so
# that a regression replacing the destination cannot harm /dev; as
# another user /dev/full and /dev/null themselves (which it cannot
# replace).
if mknod "$T/d/full" c 1 7 2>/dev/null && mknod "$T/d/null" c 1 3 2>/dev/null; then
  FULL=$T/d/full
  NULL=$T/d/null
elif [ "$(id -u)" != 0 ]; then
  FULL=/dev/full
  NULL=/dev/null
else
  FULL=
fi
if [ -n "$FULL" ] && [ -c "$FULL" ]; then
  run $V -o "$FULL"
  expect_rc 1
  expect_one_error "No space"
  [ -c "$FULL" ] || bad "the device was replaced"
  verdict "-o onto a full device fails"

  run $V -o "$NULL"
  expect_rc 0
  expect_no_stderr
  [ -c "$NULL" ] || bad "the device was replaced"
  verdict "-o onto a null device is written through"
else
  FULL=
  skip "-o onto devices (no mknod as root)"
fi

ln -s /dev/full "$T/d/lfull"
run $V -o "$T/d/lfull"
expect_rc 1
expect_one_error "No space"
[ -L "$T/d/lfull" ] || bad "the symlink was replaced"
no_tmp "$T/d"
verdict "-o onto a symlink to /dev/full fails and leaves the link"
rm -f "$T/d/lfull"

if mkfifo "$T/d/fifo" 2>/dev/null; then
  cat "$T/d/fifo" >"$T/fifo.out" &
  reader=$!
  run $V -o "$T/d/fifo"
  # a FIFO replaced by a file would leave the reader waiting for ever
  [ -p "$T/d/fifo" ] || kill $reader 2>/dev/null
  wait $reader
  expect_rc 0
  cmp -s "$T/fifo.out" "$T/ref.csv" || bad "the reader of the FIFO got other bytes"
  [ -p "$T/d/fifo" ] || bad "the FIFO was replaced"
  no_tmp "$T/d"
  verdict "-o onto a FIFO writes through it"
  rm -f "$T/d/fifo"
else
  skip "-o onto a FIFO (no mkfifo)"
fi

printf 'old\n' >"$T/d/target.csv"
ln -s target.csv "$T/d/link.csv"
run $V -o "$T/d/link.csv"
expect_rc 0
[ -L "$T/d/link.csv" ] || bad "the symlink was replaced by a file"
cmp -s "$T/d/target.csv" "$T/ref.csv" || bad "the target does not hold the table"
no_tmp "$T/d"
verdict "-o onto a symlink replaces the file it points to"

ln -s new.csv "$T/d/dangling.csv"
run $V -o "$T/d/dangling.csv"
expect_rc 0
[ -L "$T/d/dangling.csv" ] || bad "the symlink was replaced by a file"
cmp -s "$T/d/new.csv" "$T/ref.csv" || bad "the target was not created with the table"
verdict "-o onto a dangling symlink creates its target"

printf 'old\n' >"$T/d/private.csv"
chmod 600 "$T/d/private.csv"
run $V -o "$T/d/private.csv"
expect_rc 0
perm=$(ls -l "$T/d/private.csv" | cut -c 1-10)
[ "$perm" = "-rw-------" ] || bad "mode became $perm"
cmp -s "$T/d/private.csv" "$T/ref.csv" || bad "the file does not hold the table"
verdict "-o over a 0600 file keeps its mode"

long=$(awk 'BEGIN { s = ""; while (length(s) < 246) s = s "n"; print s }').csv
run $V -o "$T/d/$long"
expect_rc 0
expect_no_stderr
cmp -s "$T/d/$long" "$T/ref.csv" || bad "the file does not hold the table"
no_tmp "$T/d"
verdict "-o with a 250-character name"

# ---------------------------------------------------------------------------
# Signals: the temporary file is removed.  A run that takes many seconds,
# interrupted once its temporary file exists.

# interrupt SIGNAL: run a long -o into $T/s, send SIGNAL when the
# temporary file is there; $rc its exit status.
interrupt ()
{
  rm -rf "$T/s"
  mkdir "$T/s"
  set_cmd values --nu 3/10 --nmax 1000000 --digits 1000 -o "$T/s/big.csv"
  if [ "$1" = INT ]; then
    # a background job of a script starts with SIGINT ignored: python
    # gives it the default disposition back
    "$PY3" -c 'import os, signal, sys
signal.signal(signal.SIGINT, signal.SIG_DFL)
os.execv(sys.argv[1], sys.argv[1:])' "$ADH" values --nu 3/10 --nmax 1000000 \
      --digits 1000 -o "$T/s/big.csv" 2>"$T/err" &
  else
    "$ADH" values --nu 3/10 --nmax 1000000 --digits 1000 -o "$T/s/big.csv" 2>"$T/err" &
  fi
  pid_=$!
  i_=0
  while [ $i_ -lt 100 ] && [ -z "$(ls -A "$T/s")" ]; do
    sleep 0.1
    i_=$((i_ + 1))
  done
  sleep 0.3
  [ -n "$(ls -A "$T/s")" ] || bad "no temporary file appeared"
  kill -"$1" $pid_
  wait $pid_
  rc=$?
}

for sig in TERM INT; do
  if [ $sig = INT ] && ! have_python3; then
    skip "SIGINT during -o (no python3)"
    continue
  fi
  interrupt $sig
  [ $rc -gt 128 ] || bad "exit status $rc, not death by a signal"
  [ -z "$(ls -A "$T/s")" ] || bad "left behind: $(ls -A "$T/s")"
  verdict "SIG$sig during -o leaves no file"
done

# ---------------------------------------------------------------------------
# stdout full or closed.

for args in "--help" "--version" "values --help" "load --help" \
  "stability --nu 3/10 --nmax 20" "check --nu 3/10 --nmax 8 --digits 10" \
  "symbolic --nmax 3" "$V" "constants --nu 3/10 --digits 10" \
  "stress --nu 3/10 --E 1 --h 100 --R 1 --a 1/2 --points 5"; do
  run_to /dev/full $args
  expect_rc 1
  expect_one_error "standard output"
  verdict "stdout full: $args"
done

set_cmd stability --nu 3/10 --nmax 20 ">&-"
"$ADH" stability --nu 3/10 --nmax 20 >&- 2>"$T/err"
rc=$?
expect_rc 1
expect_one_error "standard output"
verdict "stdout closed: stability's summary"

set_cmd $V -o "$T/d/closed.csv" ">&-"
"$ADH" $V -o "$T/d/closed.csv" >&- 2>"$T/err"
rc=$?
expect_rc 0
cmp -s "$T/d/closed.csv" "$T/ref.csv" || bad "the file does not hold the table"
verdict "stdout closed but unused (-o FILE) is no failure"

# ---------------------------------------------------------------------------
# --plot with -o.

# stability --plot: -o X --plot X refused; nothing is left behind, and a
# long name works (short temporary names)
rm -rf "$T/s"
mkdir "$T/s"
run stability --nu 3/10 --nmax 50 --types double -o "$T/s/same" --plot "$T/s/same"
expect_rc 2
expect_one_error "same file"
[ -e "$T/s/same" ] && bad "a file was written"
verdict "stability: -o X --plot X is refused"
long=$(printf 'p%.0s' $(seq 1 240)).svg
run stability --nu 3/10 --nmax 50 --types double -o "$T/s/t.csv" --plot "$T/s/$long"
expect_rc 0
[ "$(ls -A "$T/s" | sort | tr '\n' ' ')" = "$long t.csv " ] || bad "left: $(ls -A "$T/s" | cut -c 1-60)"
verdict "stability --plot: a 244-character name, no temporary file left"

LOAD="load --nu 3/10 --E 1 --h 100 --R 1 --a 1/10:1/2:5"
STRESS="stress --nu 3/10 --E 1 --h 100 --R 1 --a 1/2 --points 5"
STAB="stability --nu 3/10 --nmax 50 --types double"
for c in "$LOAD" "$STRESS" "$STAB"; do
  rm -rf "$T/p"
  mkdir "$T/p"
  run $c -o "$T/p/table.csv" --plot "$T/p/missing/plot.svg"
  expect_rc 1
  expect_one_error "missing"
  [ -z "$(ls -A "$T/p")" ] || bad "left: $(ls -A "$T/p")"
  verdict "${c%% *}: a plot that cannot be written leaves no table"

  if [ -n "$FULL" ]; then
    run $c -o "$T/p/table.csv" --plot "$FULL"
    expect_rc 1
    expect_one_error "No space"
    [ -z "$(ls -A "$T/p")" ] || bad "left: $(ls -A "$T/p")"
    verdict "${c%% *}: a plot onto a full device leaves no table"
  fi

  run $c -o "$T/p/same" --plot "$T/p/same"
  expect_rc 2
  expect_one_error "same file"
  [ -e "$T/p/same" ] && bad "a file was written"
  verdict "${c%% *}: -o X --plot X is refused"

  run $c -o "$T/p/table.csv" --plot "$T/p/plot.svg"
  expect_rc 0
  [ -s "$T/p/table.csv" ] && [ -s "$T/p/plot.svg" ] || bad "a file is missing"
  verdict "${c%% *}: -o and --plot both written"
done

run load --nu 3/10 --E 1 --h 1 --R 100 --a 3/10 --closed-form 3 -o "$T/nodir/x.csv"
expect_rc 1
expect_one_error "cannot write"
verdict "load: a failure after a warning prints one line"

# ---------------------------------------------------------------------------
# Options given twice.

refuse 2 "--nu twice" "'--nu' given twice" -- values --nu 0.3 --nu 0.4 --nmax 3 --digits 5
refuse 2 "--nmax twice" "'--nmax' given twice" -- values --nu 0.3 --nmax 3 --nmax 5 --digits 5
refuse 2 "-o twice" "'-o' given twice" -- values --nu 0.3 --nmax 3 --digits 5 -o "$T/a" -o "$T/b"
refuse 2 "--plane-stress twice" "given twice" -- values --nu 0.3 --plane-stress --plane-stress --nmax 3 --digits 5
refuse 2 "header --nmax twice" "given twice" -- header --nu 0.3 --nmax 3 --nmax 4 --type double
refuse 2 "symbolic --syntax twice" "given twice" -- symbolic --nmax 3 --syntax c --syntax c
refuse 2 "check --digits twice" "given twice" -- check --nu 0.3 --nmax 3 --digits 5 --digits 6
refuse 2 "stability --every twice" "given twice" -- stability --nu 0.3 --nmax 3 --every 1 --every 2
refuse 2 "compare --type twice" "given twice" -- compare --nu 0.3 --type double --type float -
refuse 2 "constants --format twice" "given twice" -- constants --nu 0.3 --digits 5 --format csv --format json
refuse 2 "load --E twice" "'--E' given twice" -- load --nu 0.3 --E 1 --E 2 --h 100 --R 1 --a 1/2
refuse 2 "stress --a twice" "'--a' given twice" -- stress --nu 0.3 --E 1 --h 100 --R 1 --a 1/2 --a 1/3
refuse 2 "radius --nmax twice" "given twice" -- radius --nu 0.3 --nmax 30 --nmax 40
refuse 2 "--type double," "double," -- header --nu 0.3 --nmax 3 --type double,
refuse 2 "--types double," "double," -- stability --nu 0.3 --nmax 3 --types double,
refuse 2 "--types float,,double" "float,,double" -- stability --nu 0.3 --nmax 3 --types float,,double

run header --nu 0.3 --nmax 3 --type double --type float
expect_rc 0
verdict "header --type may repeat"

# A stray argument after --help or --version is a usage error, for the
# program and for every command (before, --help printed and exit 0).
refuse 2 "--version with an argument" "--version takes no argument" "'x'" -- --version x
refuse 2 "--help with an argument" "--help takes no argument" -- --help values
for c in values header symbolic check stability constants load stress radius compare; do
  refuse 2 "$c --help with an argument" "$c: --help takes no argument" "'surplus'" -- \
    $c --help surplus
  refuse 2 "$c with an argument before --help" "$c: --help takes no argument" -- \
    $c surplus --help
done

# ---------------------------------------------------------------------------
# Messages of refused numbers.

huge=$(awk 'BEGIN { s = ""; while (length(s) < 100000) s = s "1234567890"; print s }')
run values --nu "$huge" --nmax 3 --digits 5
expect_rc 2
expect_one_error "too long"
[ "$(wc -c <"$T/err")" -lt 300 ] || bad "the message echoes the input whole ($(wc -c <"$T/err") bytes)"
verdict "a 100000-character number is too long, echoed short"

refuse 2 "exponent 1001" "exponent too large" -- values --nu 1e1001 --nmax 3 --digits 5
refuse 2 "exponent -1001" "exponent too large" -- load --nu 0.3 --E 1e-1001 --h 100 --R 1 --a 1/2
refuse 2 "not a number" "is not a number" -- values --nu 0.3x --nmax 3 --digits 5

# ---------------------------------------------------------------------------
# Cost limits.

refuse 2 "load range too costly" "cost limit" -- load --nu 0.3 --E 1 --h 100 --R 1 --a 0.001:0.5:100000 --digits 1000
refuse 2 "symbolic beyond 800" "800" -- symbolic --nmax 801
refuse 2 "stability mpfr:100000 N = 1e7" "cost limit" -- stability --nu 0.3 --types mpfr:100000 --nmax 10000000
# One budget, the library's: passes x N x D <= 1e10 for values, header
# (a pass per table) and check (whose quadratures count 5 D^2.5 each);
# the message names N, D and the limit.  Before it, header took this
# request and ran for hours, check took D = 2000.
refuse 2 "values N D = 1e11" "nmax = 100000000 with 1000 digits" "1e+10" -- \
  values --nu 0.3 --nmax 100000000 --digits 1000
refuse 2 "header decimal N = 1e6, D = 1e4" "nmax = 1000000 with 10000 digits" \
  "6 passes" "1e+10" -- header --nu 0.3 --nmax 1000000 --type decimal --digits 10000
refuse 2 "header beyond its nmax" "nmax: 2000000" "1000000" -- \
  header --nu 0.3 --nmax 2000000 --type double
refuse 2 "check D = 2000" "nmax = 100 with 2000 digits" "1e+10" -- \
  check --nu 0.3 --nmax 100 --digits 2000
for c in values header check; do
  run $c --help
  grep -q '^Time' "$T/out" || bad "$c --help gives no time estimate"
  grep -q '1e10' "$T/out" || bad "$c --help does not give the work limit"
done
verdict "values, header and check --help estimate the time and give the limit"
run symbolic --help
grep -q 800 "$T/out" || bad "symbolic --help does not give the limit"
run load --help
grep -q 'COUNT D' "$T/out" || bad "load --help does not give the limit"
run stability --help
grep -q '2e9' "$T/out" || bad "stability --help does not give the limit"
verdict "the limits are in --help"

# ---------------------------------------------------------------------------
# stress beyond double's range: homogeneity gives the reference.

# scaled FILE SHIFT REF: every field of FILE's columns q1, q2 is finite and
# equals REF's with the decimal exponent raised by SHIFT.
scaled ()
{
  awk -F, -v shift="$2" 'NR == FNR { r[FNR] = $2 "," $3; next }
    FNR > 1 {
      for (k = 2; k <= 3; k++) {
        split(r[FNR], ref, ",")
        v = $k; w = ref[k - 1]
        if (v !~ /^-?[0-9](\.[0-9]+)?e[-+][0-9]+$/ && v != "0") { print "not finite: " v; exit 1 }
        if (w == "0") { if (v != "0") { print "not 0: " v; exit 1 } continue }
        mv = substr(v, 1, index(v, "e") - 1); ev = substr(v, index(v, "e") + 1) + 0
        mw = substr(w, 1, index(w, "e") - 1); ew = substr(w, index(w, "e") + 1) + 0
        if (mv != mw || ev != ew + shift) { print v " is not " w " times 1e" shift; exit 1 }
      }
    }' "$3" "$1"
}

P="--points 7"
run stress --nu 3/10 --E 1 --h 100 --R 1 --a 1/2 $P
cp "$T/out" "$T/s1.csv"
for case in "1e309 1 309" "1e-310 1 -310" "1e-320 1 -320" "1e1000 100 998"; do
  set -- $case
  run stress --nu 3/10 --E "$1" --h 100 --R "$2" --a 1/2 $P
  expect_rc 0
  msg=$(scaled "$T/out" "$3" "$T/s1.csv") || bad "$msg"
  verdict "stress --E $1 --R $2: the E = 1 rows times 1e$3"
done
run stress --nu 3/10 --E 1 --h 1e10 --R 1 --a 1e-10 $P
cp "$T/out" "$T/s2.csv"
run stress --nu 3/10 --E 1 --h 1e-990 --R 1 --a 1e-1000 $P
expect_rc 0
msg=$(scaled "$T/out" -990 "$T/s2.csv") || bad "$msg"
grep -q '^-1.000000000e-1000,' "$T/out" || bad "x = -a is not printed as -1e-1000"
verdict "stress --a 1e-1000: the a = 1e-10 rows times 1e-990"

if have_python3; then
  for E in 1e309 1e-310 1e1000; do
    run stress --nu 3/10 --E $E --h 100 --R 1 --a 1/2 $P --format json
    "$PY3" -c 'import json, sys; json.load(open(sys.argv[1]))' "$T/out" 2>/dev/null \
      || bad "the JSON does not parse"
    grep -qi 'nan\|inf' "$T/out" && bad "nan or inf in the JSON"
    verdict "stress --E $E --format json parses"
  done
else
  skip "stress JSON (no python3)"
fi

run stress --nu 3/10 --E 1e309 --h 100 --R 1 --a 1/2 $P --plot "$T/big.svg"
expect_rc 1
expect_one_error "range of a double"
[ -e "$T/big.svg" ] && bad "a plot was written"
verdict "stress --plot beyond double's range is refused"

echo "t-reliability.sh: $npass passed, $nfail failed, $nskip skipped"
[ "$nfail" -eq 0 ]
