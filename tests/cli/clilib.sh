# clilib.sh -- the harness shared by the command-line test scripts
# (t-cli.sh, t-header.sh, t-constants-cli.sh, t-load-cli.sh), sourced after
# each has set ADH (the program), T (its scratch directory) and TIMEOUT --
# by hand, or with `setup_program` below.
#
# A check runs the program with `run`, records what is wrong with `bad`
# and ends with `verdict DESCRIPTION`, which prints "ok ..." or "FAIL ..."
# with the command, the exit status and stderr.  Counters: npass, nfail,
# nskip.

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

# setup_program NAME SECONDS: ADH from $ADHCOEF or $top_builddir (skip,
# exit 77, if neither is set; fail if it is not executable), T a scratch
# directory removed on exit, TIMEOUT a limit of SECONDS per run.
setup_program ()
{
  if [ -n "${ADHCOEF-}" ]; then
    ADH=$ADHCOEF
  elif [ -n "${top_builddir-}" ]; then
    ADH=$top_builddir/src/adhcoef
  else
    echo "skip $1: neither ADHCOEF nor top_builddir is set"
    exit 77
  fi
  if [ ! -x "$ADH" ]; then
    echo "FAIL $1: '$ADH' is not an executable file"
    exit 1
  fi
  T=$(mktemp -d "${TMPDIR:-/tmp}/$1.XXXXXX") || exit 1
  trap 'rm -rf "$T"' 0
  trap 'exit 1' HUP INT PIPE TERM
  if command -v timeout >/dev/null 2>&1; then TIMEOUT="timeout $2"; else TIMEOUT=; fi
}

# have_python3: true if `python3` runs, with $PY3 the interpreter it
# runs, found once: where `python3` is a version manager's shim (pyenv's
# starts several shells a call) calling the interpreter itself saves that
# on every call.  The same interpreter either way; if it does not name
# itself, $PY3 is python3.  Call it in the test's own shell, not in
# $(...), for the answer to be kept.
have_python3 ()
{
  if [ -z "${py3_found_-}" ]; then
    py3_found_=1
    PY3=
    if command -v python3 >/dev/null 2>&1; then
      PY3=$(python3 -c 'import sys; print(sys.executable or "")' 2>/dev/null)
      [ -n "$PY3" ] && [ -x "$PY3" ] || PY3=python3
    fi
  fi
  [ -n "$PY3" ]
}

npass=0
nfail=0
nskip=0
rc=0
cmd=
why=

quote ()
{
  case $1 in
    '' | *[!A-Za-z0-9_./=+,:@%-]*)
      printf "'%s'" "$(printf '%s' "$1" | sed "s/'/'\\\\''/g")" ;;
    *)
      printf '%s' "$1" ;;
  esac
}

# quote_var ARG: ARG as a shell word (as quote prints it) in $q_,
# without a subshell unless ARG holds a single quote: set_cmd runs for
# every command of every test, and a fork per argument added up to
# seconds a test.
quote_var ()
{
  case $1 in
    *\'*) q_=$(quote "$1") ;;
    '' | *[!A-Za-z0-9_./=+,:@%-]*) q_="'$1'" ;;
    *) q_=$1 ;;
  esac
}

# set_cmd ARGS...: the printable command line in $cmd.
set_cmd ()
{
  cmd=adhcoef
  for a_ do
    quote_var "$a_"
    cmd="$cmd $q_"
  done
}

# run ARGS...: run the program; stdout in $T/out, stderr in $T/err, the
# exit status in $rc.
run ()
{
  set_cmd ${1+"$@"}
  $TIMEOUT "$ADH" ${1+"$@"} >"$T/out" 2>"$T/err"
  rc=$?
}

# run_to FILE ARGS...: the same with stdout sent to FILE.
run_to ()
{
  dest_=$1
  shift
  set_cmd "$@"
  cmd="$cmd > $dest_"
  $TIMEOUT "$ADH" "$@" >"$dest_" 2>"$T/err"
  rc=$?
  : >"$T/out"
}

# bad REASON: add REASON to the failures of the current check.
bad ()
{
  if [ -z "$why" ]; then why=$1; else why="$why; $1"; fi
}

# verdict DESCRIPTION: report the current check, reset $why.
verdict ()
{
  if [ -z "$why" ]; then
    echo "ok $1"
    npass=$((npass + 1))
  else
    echo "FAIL $1: $why"
    echo "  command:   $cmd"
    echo "  exit code: $rc"
    if [ -s "$T/err" ]; then
      sed 's/^/  stderr:    /' "$T/err" | head -n 40
    else
      echo "  stderr:    (empty)"
    fi
    nfail=$((nfail + 1))
  fi
  why=
}

skip ()
{
  echo "skip $1"
  nskip=$((nskip + 1))
}

# gen FILE ARGS...: `adhcoef header ARGS -o FILE`, which must succeed
# quietly and write something.
gen ()
{
  f_=$1
  shift
  run header "$@" -o "$f_"
  expect_rc 0
  expect_no_stdout
  expect_no_stderr
  [ -s "$f_" ] || bad "nothing written"
}

# expect_rc N
expect_rc ()
{
  [ "$rc" -eq "$1" ] || bad "exit code $rc, expected $1"
}

expect_no_stdout ()
{
  [ -s "$T/out" ] && bad "stdout is not empty ($(head -n 1 "$T/out" | cut -c 1-60)...)"
  :
}

expect_no_stderr ()
{
  [ -s "$T/err" ] && bad "stderr is not empty"
  :
}

# expect_one_error PATTERN...: stderr is exactly one line, starting with
# "adhcoef: " and containing each PATTERN (fixed strings).
expect_one_error ()
{
  # read by the shell itself (a last line without its newline counts, as
  # for awk's NR): three to five processes a check otherwise, and this
  # runs for every refusal of every test
  eo_n_=0
  eo_f_=
  eo_e_=
  while IFS= read -r eo_l_ || [ -n "$eo_l_" ]; do
    [ "$eo_n_" -eq 0 ] && eo_f_=$eo_l_
    eo_e_="$eo_e_$eo_l_
"
    eo_n_=$((eo_n_ + 1))
  done <"$T/err"
  [ "$eo_n_" -eq 1 ] || bad "$eo_n_ lines on stderr, expected 1"
  case $eo_f_ in
    'adhcoef: '*) ;;
    *) bad "stderr does not start with 'adhcoef: '" ;;
  esac
  for p_ in "$@"; do
    case $eo_e_ in
      *"$p_"*) [ "$eo_n_" -gt 0 ] || bad "stderr does not mention '$p_'" ;;
      *) bad "stderr does not mention '$p_'" ;;
    esac
  done
}


# no_tmp DIR: no temporary output file is left in DIR.
no_tmp ()
{
  for f_ in "$1"/*.tmp.* "$1"/.*.tmp.* "$1"/.adh??????; do
    [ -e "$f_" ] && bad "temporary file left behind: $(basename "$f_")"
  done
  :
}

# The awk functions shared by the numeric checks.
AWKLIB='
# The digit string dig (sign sg, first digit of weight 10^e) rounded to
# nearest with D significant digits, as adhcoef writes it; "TIE" when the
# dropped digits are exactly 5000...0 (undecidable from the string).
function round_digits(sg, dig, e, D,    keep, rest, tie, i, c, out) {
  while (length(dig) < D) dig = dig "0"
  keep = substr(dig, 1, D)
  rest = substr(dig, D + 1)
  if (rest != "") {
    tie = "5"
    for (i = 2; i <= length(rest); i++) tie = tie "0"
    if (rest == tie) return "TIE"
    if (substr(rest, 1, 1) >= "5") {
      out = ""
      for (i = D; i >= 1; i--) {
        c = substr(keep, i, 1)
        if (c == "9") out = "0" out
        else { out = substr(keep, 1, i - 1) (c + 1) out; break }
      }
      if (i < 1) { out = "1" out; e++ }
      keep = substr(out, 1, D)
    }
  }
  out = sg substr(keep, 1, 1)
  if (D > 1) out = out "." substr(keep, 2)
  return out "e" (e < 0 ? "-" : "+") sprintf("%02d", e < 0 ? -e : e)
}
# A value as adhcoef writes it ("-1.234e-05", "0", "") rounded to D digits.
function round_sci(s, D,    sg, p, m, e) {
  if (s == "" || s == "0") return s
  sg = ""
  if (substr(s, 1, 1) == "-") { sg = "-"; s = substr(s, 2) }
  p = index(s, "e")
  m = substr(s, 1, p - 1)
  e = substr(s, p + 1) + 0
  return round_digits(sg, substr(m, 1, 1) substr(m, 3), e, D)
}
# A plain decimal as bc writes it ("-.0123", "1.505") rounded to D digits.
function round_plain(s, D,    sg, p, ip, fp, dig, e) {
  sg = ""
  if (substr(s, 1, 1) == "-") { sg = "-"; s = substr(s, 2) }
  p = index(s, ".")
  if (p) { ip = substr(s, 1, p - 1); fp = substr(s, p + 1) }
  else { ip = s; fp = "" }
  dig = ip fp
  e = length(ip) - 1
  while (substr(dig, 1, 1) == "0" && length(dig) > 0) { dig = substr(dig, 2); e-- }
  if (dig == "") return "0"
  return round_digits(sg, dig, e, D)
}
'

# consumer_flags: what a test needs to compile a consumer of the library
# with the configured compilers (ADH_CC, ADH_CXX from Makefile.am; $CC
# and $CXX override them): CC, CXX; XFLAGS, the configured CFLAGS that
# the library's objects need at link time (sanitizers, -m options:
# warnings or optimizations there must not change -Werror here);
# XLDFLAGS; LIBS, the built library (static if there is one) and its
# dependencies.
consumer_flags ()
{
  CC=${CC:-${ADH_CC:-cc}}
  CXX=${CXX:-${ADH_CXX:-c++}}
  XFLAGS=
  for f in ${ADH_CFLAGS-}; do
    case $f in
      -fsanitize*|-fno-sanitize*|-m*|-pthread) XFLAGS="$XFLAGS $f" ;;
    esac
  done
  XLDFLAGS=${ADH_LDFLAGS-}
  if [ -f "$top_builddir/src/.libs/libadhcoef.a" ]; then
    LIBS="$top_builddir/src/.libs/libadhcoef.a -lmpfr -lgmp -lm"
  else
    LIBS="-L$top_builddir/src/.libs -ladhcoef -Wl,-rpath,$top_builddir/src/.libs -lmpfr -lgmp -lm"
  fi
}
