#!/bin/sh
# t-cli.sh -- the command-line contract of `adhcoef values`.
#
# Run by `make check` as `$(SHELL) tests/cli/t-cli.sh` with top_srcdir and
# top_builddir exported; the program is $top_builddir/src/adhcoef (a
# libtool wrapper script is fine).  ADHCOEF=/path/to/adhcoef overrides it.
#
# Exit status: 0 all checks passed, 1 some check failed, 77 skipped (no
# program to test).  One line per check: "ok ...", "FAIL ..." or "skip ...".
#
# The contract checked here:
#   - usage errors exit 2 with exactly one "adhcoef: " line on stderr that
#     names the problem, and nothing on stdout;
#   - runtime failures (unwritable output) exit 1 with one such line and
#     leave no partial or temporary file, and an existing file untouched;
#   - the CSV, JSON and text tables: layout, digit counts, exact parsing,
#     correct rounding (D = 20 against D = 40), closed forms computed with
#     bc, atomic and reproducible -o.
#
# Argument lists kept in variables ($A and the like) are word-split on
# purpose.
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

# ---------------------------------------------------------------------------
# The program under test.

if [ -n "${ADHCOEF-}" ]; then
  ADH=$ADHCOEF
elif [ -n "${top_builddir-}" ]; then
  ADH=$top_builddir/src/adhcoef
else
  ADH=
fi
if [ -z "$ADH" ]; then
  echo "skip t-cli.sh: neither ADHCOEF nor top_builddir is set"
  exit 77
fi
if [ ! -f "$ADH" ] || [ ! -x "$ADH" ]; then
  echo "FAIL t-cli.sh: '$ADH' is not an executable file"
  exit 1
fi

# Scratch space, removed on exit (made writable again first: some checks
# make a directory read-only).
T=$(mktemp -d "${TMPDIR:-/tmp}/t-cli.XXXXXX" 2>/dev/null) || T=
if [ -z "$T" ] || [ ! -d "$T" ]; then
  T=${TMPDIR:-/tmp}/t-cli.$$
  if ! mkdir "$T"; then
    echo "FAIL t-cli.sh: cannot create a scratch directory"
    exit 1
  fi
fi
trap 'chmod -R u+w "$T" 2>/dev/null; rm -rf "$T"' 0
trap 'exit 1' HUP INT PIPE TERM

# A guard against a program that would hang (only where timeout exists).
if command -v timeout >/dev/null 2>&1; then
  TIMEOUT="timeout 60"
else
  TIMEOUT=
fi

# ---------------------------------------------------------------------------
# Helpers.

# The shared harness: run, bad, verdict, expect_*, no_tmp, AWKLIB.
. "$(dirname "$0")/clilib.sh"

# quote ARG: ARG as a shell word, for messages.
# usage_err DESCRIPTION PATTERN... -- ARGS...
usage_err ()
{
  d_=$1
  shift
  : >"$T/pats"
  while [ $# -gt 0 ] && [ "$1" != "--" ]; do
    printf '%s\n' "$1" >>"$T/pats"
    shift
  done
  shift
  run ${1+"$@"}
  expect_rc 2
  expect_no_stdout
  n_=$(awk 'END { print NR }' "$T/err")
  [ "$n_" -eq 1 ] || bad "$n_ lines on stderr, expected 1"
  head -n 1 "$T/err" | grep '^adhcoef: ' >/dev/null \
    || bad "stderr does not start with 'adhcoef: '"
  while IFS= read -r p_; do
    grep -F -e "$p_" "$T/err" >/dev/null \
      || bad "stderr does not mention '$p_'"
  done <"$T/pats"
  verdict "usage error: $d_"
}


A="--nmax 3 --digits 5"  # small and valid, for the usage errors

# ---------------------------------------------------------------------------
# Usage errors: exit 2, one line on stderr, nothing on stdout.

usage_err "no command" "command" --
usage_err "unknown command" "frobnicate" -- frobnicate
usage_err "unknown option" "--frobnicate" -- values --nu 0.3 $A --frobnicate
usage_err "missing --nmax" "--nmax" -- values --nu 0.3 --digits 5
usage_err "missing --digits" "--digits" -- values --nu 0.3 --nmax 3
usage_err "no material" "--nu" -- values $A
usage_err "two materials" "--nu" "--kappa" -- values --nu 0.3 --kappa 2 $A
usage_err "--plane-stress with --kappa" "--plane-stress" -- \
  values --kappa 2 --plane-stress $A

for v in abc 0.3.1 1/0 0x1 inf nan ' 0.3' 0.51 -1 1; do
  usage_err "--nu $(quote "$v")" "nu: " "$v" -- values --nu "$v" $A
done
usage_err "--nu ''" "nu: " -- values --nu '' $A
usage_err "--kappa 0.5" "kappa: " "0.5" -- values --kappa 0.5 $A
usage_err "--kappa 1e9" "kappa: " "1e9" -- values --kappa 1e9 $A
usage_err "--tau -1" "tau: " "-1" -- values --tau -1 $A
usage_err "--tau 7" "tau: " "7" -- values --tau 7 $A
usage_err "--nu -0.99999999999 --plane-stress (kappa beyond the limit)" \
  "nu: " "-0.99999999999" -- \
  values --nu -0.99999999999 --plane-stress $A

for v in -1 1e3 100000001 99999999999999999999999; do
  usage_err "--nmax $v" "nmax" "$v" -- values --nu 0.3 --digits 5 --nmax "$v"
done
for v in 0 100001 abc; do
  usage_err "--digits $v" "digits" "$v" -- values --nu 0.3 --nmax 3 --digits "$v"
done
usage_err "too large a table (--nmax 100000000 --digits 1000)" \
  "100000000" "1000" -- values --nu 0.3 --nmax 100000000 --digits 1000
usage_err "--format xml" "--format" "xml" -- values --nu 0.3 $A --format xml
usage_err "unexpected positional argument" "surplus" -- \
  values --nu 0.3 $A surplus
usage_err "option without its value (--nmax last)" "--nmax" -- \
  values --nu 0.3 --digits 5 --nmax

# An input echoed in a message is escaped as the library escapes it:
# one line, whatever control characters the input holds.
nl='
'
tab=$(printf '\t')
usage_err "--format with a newline" "--format" "'xml\\nfoo'" -- \
  values --nu 0.3 $A --format "xml${nl}foo"
usage_err "--nmax with a newline" "--nmax" "'3\\n4'" -- \
  values --nu 0.3 --digits 5 --nmax "3${nl}4"
usage_err "--nu with a newline (the library's message)" "nu: " "'0.3\\n1'" -- \
  values --nu "0.3${nl}1" $A
usage_err "an unknown option with a tab" "'--fro\\tb'" -- \
  values --nu 0.3 $A "--fro${tab}b"
usage_err "an operand with a newline and an escape" "'sur\\nplus\\x1b'" -- \
  values --nu 0.3 $A "sur${nl}plus$(printf '\033')"
usage_err "an unknown command with a newline" "'frob\\nnicate'" -- \
  "frob${nl}nicate"

# A usage error creates no output file.
mkdir "$T/u"
run values --nu abc $A -o "$T/u/out.csv"
expect_rc 2
[ -e "$T/u/out.csv" ] && bad "the output file was created"
no_tmp "$T/u"
verdict "usage error with -o creates no file"

# ---------------------------------------------------------------------------
# Runtime failures: exit 1, one line naming the file, nothing left behind.

mkdir "$T/r"
dest="$T/r/missing-dir/out.csv"
run values --nu 0.3 $A -o "$dest"
expect_rc 1
expect_no_stdout
expect_one_error "$dest"
[ -e "$dest" ] && bad "'$dest' exists"
[ -e "$T/r/missing-dir" ] && bad "the missing directory was created"
no_tmp "$T/r"
verdict "runtime error: -o into a directory that does not exist"

# The destination is a directory: the rename fails (even as root).
mkdir "$T/d" "$T/d/isdir"
printf 'inside\n' >"$T/d/isdir/inside"
run values --nu 0.3 $A -o "$T/d/isdir"
expect_rc 1
expect_no_stdout
expect_one_error "$T/d/isdir"
[ -d "$T/d/isdir" ] || bad "the destination is no longer a directory"
[ "$(ls -a "$T/d/isdir" | grep -v '^\.\.*$')" = inside ] \
  || bad "the directory's contents changed"
no_tmp "$T/d"
verdict "runtime error: -o onto a directory"

# A read-only directory: a new file cannot be written, an existing one
# must stay as it was.  Root ignores the permission: skip then.
mkdir "$T/ro"
printf 'precious contents\n' >"$T/ro/keep.csv"
cp "$T/ro/keep.csv" "$T/keep.ref"
chmod a-w "$T/ro"
if (: >"$T/ro/probe") 2>/dev/null; then
  rm -f "$T/ro/probe"
  skip "runtime error: read-only directory (writable anyway: running as root?)"
  skip "runtime error: existing file in a read-only directory untouched (as above)"
else
  run values --nu 0.3 $A -o "$T/ro/new.csv"
  expect_rc 1
  expect_no_stdout
  expect_one_error "$T/ro/new.csv"
  [ -e "$T/ro/new.csv" ] && bad "'new.csv' was created"
  no_tmp "$T/ro"
  verdict "runtime error: -o into a read-only directory"

  run values --nu 0.3 $A -o "$T/ro/keep.csv"
  expect_rc 1
  expect_no_stdout
  expect_one_error "$T/ro/keep.csv"
  cmp -s "$T/ro/keep.csv" "$T/keep.ref" || bad "the existing file was changed"
  no_tmp "$T/ro"
  verdict "runtime error: existing file in a read-only directory untouched"
fi
chmod u+w "$T/ro"

# An existing file whose name is 248 bytes long: a temporary name beside it
# made of the name and a suffix (name + ".tmp.XXXXXX", as the program does)
# exceeds the usual 255-byte limit of a name, so the output cannot be
# opened, even as root; the file must stay as it was.
long=$(printf '%0248d' 0 | tr 0 x)
mkdir "$T/l"
if ! printf 'precious contents\n' >"$T/l/$long" 2>/dev/null; then
  skip "runtime error: overlong temporary name (cannot create a 248-byte file name)"
elif (: >"$T/l/$long.tmp.probe") 2>/dev/null; then
  rm -f "$T/l/$long.tmp.probe"
  skip "runtime error: overlong temporary name (this file system accepts names longer than 255 bytes)"
else
  run values --nu 0.3 $A -o "$T/l/$long"
  if [ "$rc" -eq 0 ]; then
    skip "runtime error: overlong temporary name (the output could be written: the program's temporary names must be shorter)"
  else
    expect_rc 1
    expect_no_stdout
    expect_one_error "$T/l/$long"
    cmp -s "$T/l/$long" "$T/keep.ref" || bad "the existing file was changed"
    no_tmp "$T/l"
    [ "$(ls "$T/l" | wc -l)" -eq 1 ] || bad "files were added beside it"
    verdict "runtime error: overlong temporary name, existing file untouched"
  fi
fi

# A write that fails half-way (a file-size limit, which binds root too,
# with SIGXFSZ ignored so that write() fails with EFBIG): exit 1, one
# error line, the existing destination byte-for-byte as it was, no
# temporary file.  The limit is 1024 or 2048 bytes (ulimit -f counts 512
# or 1024-byte blocks depending on the shell); a 2.7 kB table fails when
# the file is flushed at the end, a 108 kB one while the rows are written.
# run_limited ARGS...: run with the file-size limit.
run_limited ()
{
  set_cmd "$@"
  cmd="(trap '' XFSZ; ulimit -f 2; $cmd)"
  (trap '' XFSZ; ulimit -f 2; exec $TIMEOUT "$ADH" "$@") >"$T/out" 2>"$T/err"
  rc=$?
}
if (trap '' XFSZ && ulimit -f 2) 2>/dev/null; then
  mkdir "$T/f"
  for size in "18 30:at the final flush" "400 60:while writing rows"; do
    nd=${size%%:*}
    when=${size#*:}
    cp "$T/keep.ref" "$T/f/keep.csv"
    run_limited values --nu 0.3 --nmax ${nd% *} --digits ${nd#* } -o "$T/f/keep.csv"
    expect_rc 1
    expect_no_stdout
    n_=$(awk 'END { print NR }' "$T/err")
    [ "$n_" -eq 1 ] || bad "$n_ lines on stderr, expected 1"
    head -n 1 "$T/err" | grep '^adhcoef: ' >/dev/null \
      || bad "stderr does not start with 'adhcoef: '"
    cmp -s "$T/f/keep.csv" "$T/keep.ref" || bad "the existing file was changed"
    no_tmp "$T/f"
    [ "$(ls "$T/f")" = keep.csv ] || bad "files were added beside it"
    verdict "runtime error: write fails $when (file-size limit), existing file untouched"
    expect_one_error "$T/f/keep.csv"
    verdict "runtime error: write fails $when (file-size limit), the error names the file"
  done
else
  skip "runtime error: file-size limit (no ulimit -f or trap XFSZ in this shell)"
fi

# Standard output that cannot be written.
if [ -c /dev/full ] && [ -w /dev/full ]; then
  run_to /dev/full values --nu 0.3 $A
  expect_rc 1
  expect_one_error
  verdict "runtime error: small table to a full standard output"
  run_to /dev/full values --nu 0.3 --nmax 400 --digits 60
  expect_rc 1
  expect_one_error
  verdict "runtime error: large table to a full standard output"
else
  skip "runtime error: full standard output (no /dev/full)"
fi

# ---------------------------------------------------------------------------
# The CSV table.

# check_csv FILE NMAX DIGITS: layout and number format; prints the
# problems found (nothing when the table is right).
check_csv ()
{
  awk -F, -v nmax="$2" -v D="$3" '
    function num(s, where,    m) {
      if (s == "0") return
      if (D == 1) {
        if (s !~ /^-?[1-9]e[+-][0-9][0-9]+$/) err(where ": malformed \"" s "\"")
        return
      }
      if (s !~ /^-?[1-9]\.[0-9]+e[+-][0-9][0-9]+$/) {
        err(where ": malformed \"" s "\""); return
      }
      m = s; sub(/^-/, "", m); sub(/e.*/, "", m)
      if (length(m) - 1 != D) err(where ": " length(m) - 1 " digits in \"" s "\"")
    }
    function err(s) { if (nerr++ < 5) print s }
    NR == 1 {
      if ($0 != "n,gamma,delta,A0,r,Aplus") err("header is \"" $0 "\"")
      next
    }
    {
      n = NR - 2
      if (NF != 6) { err("row " n ": " NF " fields"); next }
      if ($1 != n "") err("row " n ": n is \"" $1 "\"")
      if ($2 == "") err("row " n ": gamma is empty")
      if ($3 == "") err("row " n ": delta is empty")
      if (n == 0 && $4 != "") err("row 0: A0 is not empty")
      if (n >= 1 && $4 == "") err("row " n ": A0 is empty")
      odd = (n >= 3 && n % 2 == 1)
      if (odd && ($5 == "" || $6 == "")) err("row " n ": r or Aplus is empty")
      if (!odd && ($5 != "" || $6 != "")) err("row " n ": r or Aplus is filled")
      for (i = 2; i <= 6; i++) if ($i != "") num($i, "row " n " field " i)
    }
    END { if (NR != nmax + 2) err(NR " lines, expected " nmax + 2) }
  ' "$1"
}

run values --nu 3/10 --nmax 10 --digits 30
expect_rc 0
expect_no_stderr
cp "$T/out" "$T/csv30"
p=$(check_csv "$T/csv30" 10 30)
[ -n "$p" ] && bad "$(printf '%s' "$p" | tr '\n' ';')"
verdict "csv: --nu 3/10 --nmax 10 --digits 30 (header, rows 0..10, 30 digits, empty cells)"

run values --nu 3/10 --nmax 10 --digits 1
expect_rc 0
expect_no_stderr
p=$(check_csv "$T/out" 10 1)
[ -n "$p" ] && bad "$(printf '%s' "$p" | tr '\n' ';')"
verdict "csv: --digits 1 (numbers like -3e-01)"

run values --nu 0.3 --nmax 0 --digits 10
expect_rc 0
expect_no_stderr
p=$(check_csv "$T/out" 0 10)
[ -n "$p" ] && bad "$(printf '%s' "$p" | tr '\n' ';')"
verdict "csv: --nmax 0 (one row)"

# Exact parsing: the same rational gives the same bytes.
# same_output DESCRIPTION "ARGS 1" "ARGS 2" (word-split on purpose).
same_output ()
{
  run values $2
  rc1=$rc
  cp "$T/out" "$T/same1"
  run values $3
  expect_rc 0
  [ "$rc1" -eq 0 ] || bad "'values $2' exited $rc1"
  expect_no_stderr
  [ -s "$T/out" ] || bad "no output"
  cmp -s "$T/same1" "$T/out" || bad "the outputs differ"
  verdict "exact parsing: $1"
}
same_output "--nu 0.3 = --nu 3/10" \
  "--nu 0.3 --nmax 10 --digits 30" "--nu 3/10 --nmax 10 --digits 30"
same_output "--kappa 9/5 = --kappa 1.8" \
  "--kappa 9/5 --nmax 10 --digits 30" "--kappa 1.8 --nmax 10 --digits 30"
same_output "--nu 3/10 = --kappa 9/5 (kappa = 3 - 4 nu)" \
  "--nu 3/10 --nmax 10 --digits 30" "--kappa 9/5 --nmax 10 --digits 30"
same_output "--nu 0.3 --plane-stress = --kappa 27/13" \
  "--nu 0.3 --plane-stress --nmax 10 --digits 30" "--kappa 27/13 --nmax 10 --digits 30"

# nu = 1/2: tau = 0, every value exact.
run values --nu 1/2 --nmax 10 --digits 30
expect_rc 0
expect_no_stderr
p=$(check_csv "$T/out" 10 30)
[ -n "$p" ] && bad "$(printf '%s' "$p" | tr '\n' ';')"
p=$(awk -F, -v one="1.00000000000000000000000000000e+00" '
  function err(s) { if (nerr++ < 5) print s }
  NR == 1 { next }
  {
    n = $1
    if ($2 != "0") err("row " n ": gamma = " $2 ", expected 0")
    if (n == 1 && $3 != one) err("row 1: delta = " $3 ", expected " one)
    if (n == 2 && $4 != "-" one) err("row 2: A0 = " $4 ", expected -" one)
    if (n != 0 && n != 2 && $4 != "0") err("row " n ": A0 = " $4 ", expected 0")
    if (n >= 3 && n % 2 == 1 && ($5 != "0" || $6 != "0"))
      err("row " n ": r, Aplus = " $5 ", " $6 ", expected 0, 0")
  }' "$T/out")
[ -n "$p" ] && bad "$(printf '%s' "$p" | tr '\n' ';')"
verdict "nu = 1/2: gamma = 0, delta_1 = 1, A0 = -1 at n = 2 and 0 elsewhere, r = Aplus = 0"

# Correct rounding: the values at D = 20 are those at D = 40 rounded.
check_rounding ()
{
  run values $1 --nmax 30 --digits 40
  rc1=$rc
  cp "$T/out" "$T/d40"
  run values $1 --nmax 30 --digits 20
  expect_rc 0
  [ "$rc1" -eq 0 ] || bad "the --digits 40 run exited $rc1"
  expect_no_stderr
  p=$(awk -F, "$AWKLIB"'
    function err(s) { if (nerr++ < 5) print s }
    NR == FNR { l40[FNR] = $0; n40 = FNR; next }
    FNR == 1 { next }
    {
      if (!(FNR in l40)) { err("row " $1 " missing at D = 40"); next }
      nf = split(l40[FNR], f40, ",")
      if (nf != NF) { err("row " $1 ": field counts differ"); next }
      for (i = 2; i <= NF; i++) {
        want = round_sci(f40[i], 20)
        if (want == "TIE") { ties++; continue }
        checked++
        if ($i != want) err("row " $1 " field " i ": " $i " at D = 20, " f40[i] " at D = 40")
      }
    }
    END {
      if (checked == 0) err("nothing compared")
      if (FNR != n40) err("row counts differ")
    }' "$T/d40" "$T/out")
  [ -n "$p" ] && bad "$(printf '%s' "$p" | tr '\n' ';')"
  verdict "rounding: $1, D = 20 is D = 40 rounded to 20 digits (rows 0..30)"
}
check_rounding "--nu 3/10"
check_rounding "--kappa 5"
check_rounding "--tau 2"

# Independent reference values from bc (closed forms of docs/math.md):
#   delta_0 = (pi/2)/cosh(pi tau/2), tau = ln(9/5)/pi for nu = 3/10,
#   gamma_1 = tau delta_0, delta_2 = (1 - tau^2)/2 delta_0.
if command -v bc >/dev/null 2>&1; then
  ref=$(printf '%s\n' 'scale = 70' 'p = 4*a(1)' 't = l(9/5)/p' 'x = p*t/2' \
          'd = (p/2)/((e(x) + e(-x))/2)' 't' 'd' 't*d' '(1 - t*t)/2*d' \
        | bc -l 2>/dev/null | sed -e :a -e '/\\$/N' -e 's/\\\n//' -e ta)
  run values --nu 3/10 --nmax 2 --digits 30 --format text
  tau=$(sed -n 's/^tau *= //p' "$T/out")
  run values --nu 3/10 --nmax 2 --digits 30
  expect_rc 0
  expect_no_stderr
  p=$(printf '%s\n' "$ref" | awk -F, -v tau="$tau" "$AWKLIB"'
    function err(s) { if (nerr++ < 5) print s }
    NR == FNR { r[FNR] = $0; n = FNR; next }
    FNR == 2 { d0 = $3 }
    FNR == 3 { g1 = $2 }
    FNR == 4 { d2 = $3 }
    END {
      if (n != 4) { err("bc gave " n " values, expected 4"); exit }
      cmp1("tau (text header)", tau, round_plain(r[1], 30))
      cmp1("delta_0 (row 0)", d0, round_plain(r[2], 30))
      cmp1("gamma_1 (row 1)", g1, round_plain(r[3], 30))
      cmp1("delta_2 (row 2)", d2, round_plain(r[4], 30))
    }
    function cmp1(what, got, want) {
      if (want == "TIE") return
      if (got != want) err(what ": adhcoef " got ", bc " want)
    }' - "$T/out")
  [ -n "$p" ] && bad "$(printf '%s' "$p" | tr '\n' ';')"
  verdict "reference: nu = 3/10 tau, delta_0, gamma_1 = tau delta_0, delta_2 = (1 - tau^2)/2 delta_0 match bc -l to 30 digits"
else
  skip "reference: bc is not installed"
fi

# ---------------------------------------------------------------------------
# JSON and text.

run values --nu 3/10 --nmax 10 --digits 30 --format json
expect_rc 0
expect_no_stderr
cp "$T/out" "$T/json"
if have_python3; then
  "$PY3" -m json.tool <"$T/json" >/dev/null 2>"$T/jerr" \
    || bad "not valid JSON: $(head -n 1 "$T/jerr")"
  verdict "json: --format json is valid JSON"

  "$PY3" -c '
import json, sys
d = json.load(open(sys.argv[1]))
print("n,gamma,delta,A0,r,Aplus")
for r in d["rows"]:
    print(",".join([str(r["n"])] + ["" if r[k] is None else r[k]
                                    for k in ("gamma", "delta", "A0", "r", "Aplus")]))
rows = d["rows"]
if d.get("delta0") != rows[0]["delta"] or d.get("gamma0") != rows[0]["gamma"]:
    sys.stderr.write("delta0/gamma0 differ from row 0\n")
    sys.exit(1)
if d.get("digits") != 30 or d.get("nmax") != 10:
    sys.stderr.write("digits/nmax are wrong\n")
    sys.exit(1)
' "$T/json" >"$T/json.csv" 2>"$T/jerr" || bad "$(head -n 1 "$T/jerr")"
  cmp -s "$T/json.csv" "$T/csv30" || bad "the JSON rows differ from the CSV"
  verdict "json: rows carry the same numbers as the CSV (and delta0, gamma0, digits, nmax)"
else
  skip "json: python3 is not installed"
fi

run values --nu 3/10 --nmax 10 --digits 30 --format text
expect_rc 0
expect_no_stderr
[ -s "$T/out" ] || bad "no output"
d0=$(awk -F, 'NR == 2 { print $3 }' "$T/csv30")
grep -F -x -e "delta_0 = $d0" "$T/out" >/dev/null \
  || bad "no line 'delta_0 = $d0'"
verdict "text: --format text works"

# ---------------------------------------------------------------------------
# -o FILE: the same bytes as stdout, atomically, reproducibly.

mkdir "$T/o"
for fmt in csv json text; do
  run values --nu 3/10 --nmax 10 --digits 30 --format $fmt
  cp "$T/out" "$T/o.ref"
  run values --nu 3/10 --nmax 10 --digits 30 --format $fmt -o "$T/o/table.$fmt"
  expect_rc 0
  expect_no_stdout
  expect_no_stderr
  cmp -s "$T/o/table.$fmt" "$T/o.ref" || bad "the file differs from stdout"
  no_tmp "$T/o"
  cp "$T/o/table.$fmt" "$T/o.first" 2>/dev/null
  # Again, over the existing file.
  run values --nu 3/10 --nmax 10 --digits 30 --format $fmt -o "$T/o/table.$fmt"
  expect_rc 0
  expect_no_stdout
  expect_no_stderr
  cmp -s "$T/o/table.$fmt" "$T/o.first" || bad "a second run gave different bytes"
  no_tmp "$T/o"
  verdict "-o: --format $fmt writes what stdout has, no temporary left, reproducible"
done
[ "$(ls -a "$T/o" | grep -v '^\.\.*$' | wc -l)" -eq 3 ] \
  || { bad "unexpected files in the output directory: $(ls -a "$T/o" | tr '\n' ' ')"; }
verdict "-o: only the three tables in the output directory"

# ---------------------------------------------------------------------------
# Help and version.

run --help
expect_rc 0
expect_no_stderr
grep -F values "$T/out" >/dev/null || bad "stdout does not mention 'values'"
verdict "--help"

run --version
expect_rc 0
expect_no_stderr
grep '^adhcoef ' "$T/out" >/dev/null || bad "stdout does not start with 'adhcoef '"
verdict "--version"

run values --help
expect_rc 0
expect_no_stderr
for f in --nu --kappa --tau --nmax --digits --format; do
  grep -F -e "$f" "$T/out" >/dev/null || bad "stdout does not mention $f"
done
verdict "values --help"

# ---------------------------------------------------------------------------

echo "t-cli.sh: $npass passed, $nfail failed, $nskip skipped"
[ "$nfail" -eq 0 ] || exit 1
exit 0
