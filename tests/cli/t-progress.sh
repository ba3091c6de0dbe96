#!/bin/sh
# t-progress.sh -- progress of long runs is shown on a terminal and never in
# a file or a pipe: `values` with N >= 1e5, its stderr on a pseudo terminal
# (made by Python's pty module) and its table in a file -- a redirected
# stdout, or -o FILE with stdout on the same terminal -- shows a line with
# done/total, rate and time left, and erases it; the same run with stderr
# in a file or a pipe shows nothing; --quiet silences the terminal;
# --progress forces it into a file; both together are refused.  The table
# is the same bytes in every case.  Skips (77) without Python 3.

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
ADH=${ADHCOEF:-$top_builddir/src/adhcoef}
py=${PYTHON:-python3}
if [ "$py" = : ] || ! command -v "$py" >/dev/null 2>&1; then
  echo "skip t-progress.sh: no Python 3"; exit 77
fi
# the interpreter itself, found once (a version manager's shim, as
# pyenv's, starts several shells for every call of run_pty's)
py=$("$py" -c 'import sys; print(sys.executable or "")' 2>/dev/null | grep . || echo "$py")
T=$(mktemp -d "${TMPDIR:-/tmp}/t-progress.XXXXXX") || exit 1
trap 'rm -rf "$T"' 0
fail=0
# N = 1e5, the least N that auto mode counts as a long run (values.c:
# nmax >= 100000); the last row always draws the line, so no N above
# the rule's is needed for it to appear
args="values --nu 3/10 --nmax 100000 --digits 20"
# run_pty OUT CAPTURE ARGS...: stderr on a pty, stdout to the file OUT or,
# with OUT = -, to the same pty (a person at a terminal); everything the
# terminal shows in CAPTURE
run_pty () {
  out=$1; cap=$2; shift 2
  "$py" - "$out" "$cap" "$ADH" "$@" <<'PY'
import os, pty, subprocess, sys
out, cap, argv = sys.argv[1], sys.argv[2], sys.argv[3:]
master, slave = pty.openpty()
fo = slave if out == "-" else open(out, "wb")
p = subprocess.Popen(argv, stdout=fo, stderr=slave, stdin=subprocess.DEVNULL)
if out != "-":
    fo.close()
os.close(slave)
data = b""
while True:
    try:
        chunk = os.read(master, 65536)
    except OSError:
        break
    if not chunk:
        break
    data += chunk
rc = p.wait()
open(cap, "wb").write(data)
sys.exit(rc)
PY
}
# shellcheck disable=SC2086
"$ADH" $args --threads 1 >"$T/ref.csv" 2>"$T/ref.err" || { echo "FAIL reference run"; exit 1; }
[ -s "$T/ref.err" ] && { echo "FAIL stderr in a file got: $(head -c 200 "$T/ref.err")"; fail=1; }
# shellcheck disable=SC2086
"$ADH" $args --threads 1 2>&1 >"$T/pipe.csv" | cat >"$T/pipe.err"
[ -s "$T/pipe.err" ] && { echo "FAIL stderr in a pipe got progress"; fail=1; }
# shellcheck disable=SC2086
if run_pty "$T/tty.csv" "$T/tty.err" $args; then
  if ! grep -q 'adhcoef values: [0-9]*/100000 rows ([0-9]*%), .* rows/s' "$T/tty.err"; then
    echo "FAIL no progress line on the terminal: $(head -c 300 "$T/tty.err" | od -c | head -5)"; fail=1
  fi
  if ! tail -c 8 "$T/tty.err" | od -c | grep -q '\\r'; then
    echo "FAIL the progress line is not erased at the end"; fail=1
  fi
else
  echo "FAIL the run on a terminal failed"; fail=1
fi
cmp -s "$T/ref.csv" "$T/tty.csv" || { echo "FAIL the table differs with progress shown"; fail=1; }
# At a terminal with -o FILE the table goes to the file: the progress is
# shown (the rule looks at the output, not at standard output).
# shellcheck disable=SC2086
if run_pty - "$T/o.tty" $args -o "$T/o.csv"; then
  grep -q 'adhcoef values: [0-9]*/100000 rows' "$T/o.tty" \
    || { echo "FAIL -o FILE at a terminal shows no progress"; fail=1; }
  cmp -s "$T/ref.csv" "$T/o.csv" || { echo "FAIL the -o table differs"; fail=1; }
else
  echo "FAIL the run with -o at a terminal failed"; fail=1
fi
run_pty - "$T/h.tty" header --nu 1/2 --nmax 100000 --type double -o "$T/h3.h" \
  || { echo "FAIL header -o at a terminal failed"; fail=1; }
grep -q 'adhcoef header: [0-9]*/[0-9]* rows' "$T/h.tty" \
  || { echo "FAIL header -o FILE at a terminal shows no progress"; fail=1; }
# shellcheck disable=SC2086
run_pty "$T/q.csv" "$T/q.err" $args --quiet
[ -s "$T/q.err" ] && { echo "FAIL --quiet still shows progress"; fail=1; }
# shellcheck disable=SC2086
# forced, the line needs no long run (N >= 1e5 is auto mode's rule): a
# short table and its own reference
short="values --nu 3/10 --nmax 1000 --digits 20"
"$ADH" $short --threads 1 >"$T/fref.csv" 2>/dev/null || { echo "FAIL the short reference run"; fail=1; }
"$ADH" $short --progress >"$T/f.csv" 2>"$T/f.err"
grep -q 'adhcoef values: 1000/1000 rows (100%), .* rows/s' "$T/f.err" || { echo "FAIL --progress shows nothing in a file"; fail=1; }
cmp -s "$T/fref.csv" "$T/f.csv" || { echo "FAIL the table differs with --progress"; fail=1; }
# shellcheck disable=SC2086
"$ADH" $args --progress --quiet >"$T/x" 2>"$T/x.err"; rc=$?
{ [ "$rc" = 2 ] && [ "$(wc -l <"$T/x.err")" = 1 ]; } \
  || { echo "FAIL --progress --quiet: exit $rc, stderr $(cat "$T/x.err")"; fail=1; }
"$ADH" radius --nu 3/10 --nmax 100000 --progress -o "$T/r.csv" 2>"$T/r.err"
grep -q 'adhcoef radius: 100000/100000 rows' "$T/r.err" || { echo "FAIL radius --progress shows no progress"; fail=1; }
"$ADH" radius --nu 3/10 --nmax 100000 -o "$T/r2.csv" 2>"$T/r2.err"
[ -s "$T/r2.err" ] && { echo "FAIL radius shows progress in a file"; fail=1; }
cmp -s "$T/r.csv" "$T/r2.csv" || { echo "FAIL radius output differs with --progress"; fail=1; }
"$ADH" header --nu 3/10 --nmax 3000 --type double --progress -o "$T/h.h" 2>"$T/h.err"
grep -q 'adhcoef header: [0-9]*/[0-9]* rows' "$T/h.err" || { echo "FAIL header --progress shows no progress"; fail=1; }
"$ADH" header --nu 3/10 --nmax 3000 --type double -o "$T/h2.h" 2>"$T/h2.err"
[ -s "$T/h2.err" ] && { echo "FAIL header shows progress in a file"; fail=1; }
cmp -s "$T/h.h" "$T/h2.h" || { echo "FAIL the header differs with --progress"; fail=1; }
[ "$fail" = 0 ] && echo "ok progress on a terminal only, erased, forced and silenced"
exit $fail
