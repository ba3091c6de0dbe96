#!/bin/sh
# t-header.sh -- `adhcoef header`: the generated C headers, compiled as C
# and as C++ and checked entry by entry against the library, and the
# command-line contract of the subcommand.
#
# Run by `make check` as `$(SHELL) tests/cli/t-header.sh` with top_srcdir and
# top_builddir exported; the program is $top_builddir/src/adhcoef
# (ADHCOEF overrides it).  The consumer, tests/cli/header-consumer.c, is
# compiled against each header with $CC (default: the configured
# compiler, else cc) as C99 and with $CXX (default: the configured one,
# else c++) as C++11 (which reads the decimal literals), and the first
# header, of all five types, also as C++17 and GNU C++17 (and one scaled
# header as C++17), all with -Wall -Wextra -pedantic -Werror, and linked
# with the built library.  Without a C++ compiler the C part still runs;
# the test is skipped (77) only when nothing can be compiled and every
# other check passed.
#
# The headers: nu = 3/10 with all five types; nu = 0 and 49/100 (N = 200);
# nu = 1/2 (tau = 0, gamma_n = 0 exactly); --scaled for nu = 0 (A0 leaves
# float's range at n = 137, double's at n = 444) and nu = 499/1000 (every
# binary type, long double and binary128 from n = 2111); kappa given with
# N = 2 (no r_k tables) and plane stress with another prefix; and the
# shipped headers in $top_srcdir/gen.
#
# Then: (a) the refusal without --scaled (one error line naming the
# table, the first n and the largest --nmax that fits, which must succeed
# when N + 1 fails; the n agrees with the consumer's own range check);
# (b) -o into a missing directory (no file left) and onto a name of
# NAME_MAX - 2 characters (written); refusals with -o: no file left, an
# existing file untouched;
# (c) byte reproducibility (two runs, --nu 0.3 against 3/10, the order of
# --type, the banner's own command); (d) the banner; (e) usage errors.
#
# One line per check: "ok ...", "FAIL ..." or "skip ...".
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

: "${top_srcdir:=.}"
: "${top_builddir:=.}"
if [ -n "${ADHCOEF-}" ]; then
  ADH=$ADHCOEF
else
  ADH=$top_builddir/src/adhcoef
fi
if [ ! -f "$ADH" ] || [ ! -x "$ADH" ]; then
  echo "FAIL t-header.sh: '$ADH' is not an executable file"
  exit 1
fi
CONSUMER=$top_srcdir/tests/cli/header-consumer.c
if [ ! -f "$CONSUMER" ]; then
  echo "FAIL t-header.sh: $CONSUMER is missing"
  exit 1
fi

T=$(mktemp -d "${TMPDIR:-/tmp}/t-header.XXXXXX" 2>/dev/null) || T=
if [ -z "$T" ] || [ ! -d "$T" ]; then
  T=${TMPDIR:-/tmp}/t-header.$$
  if ! mkdir "$T"; then
    echo "FAIL t-header.sh: cannot create a scratch directory"
    exit 1
  fi
fi
trap 'chmod -R u+w "$T" 2>/dev/null; rm -rf "$T"' 0
trap 'exit 1' HUP INT PIPE TERM

if command -v timeout >/dev/null 2>&1; then
  TIMEOUT="timeout 120"
else
  TIMEOUT=
fi

ncompiled=0
KEEP_C=

# ---------------------------------------------------------------------------
# Helpers.

# The shared harness: run, bad, verdict, expect_*, no_tmp, AWKLIB.
. "$(dirname "$0")/clilib.sh"

# gen FILE ARGS...: write a header with -o; a failure is a failed check.

# ---------------------------------------------------------------------------
# Compilers.  The configured compilers come as ADH_CC and ADH_CXX (from
# Makefile.am), $CC and $CXX override them.  Of the configured CFLAGS only
# what the library's objects need at link time is kept (sanitizers, -m
# options): warnings or optimizations there must not change -Werror here.

consumer_flags
WARN="-Wall -Wextra -pedantic -Werror"
INCS="-I$top_srcdir/include -I$top_srcdir/src -I$top_builddir"
if [ -f "$top_builddir/src/.libs/libadhcoef.a" ]; then
  LIBS="$top_builddir/src/.libs/libadhcoef.a -lmpfr -lgmp -lm"
elif [ -f "$top_builddir/src/.libs/libadhcoef.so" ]; then
  LIBS="-L$top_builddir/src/.libs -ladhcoef -Wl,-rpath,$top_builddir/src/.libs -lmpfr -lgmp -lm"
else
  echo "FAIL t-header.sh: no built library in $top_builddir/src/.libs"
  exit 1
fi

# The languages that work here: "c:c99 c++:c++17 ..." in $LANGS.
printf '#include <stdio.h>\nint main (void) { puts ("x"); return 0; }\n' >"$T/probe.c"
LANGS=
if $CC -std=c99 $WARN $XFLAGS -o "$T/probe" "$T/probe.c" $XLDFLAGS >"$T/probe.err" 2>&1; then
  LANGS="c:c99"
else
  skip "the C part: $CC cannot compile C99 ($(head -n 1 "$T/probe.err"))"
fi
cxx_ok=0
for std in c++17 c++11 gnu++17; do
  if $CXX -x c++ -std=$std $WARN $XFLAGS -o "$T/probe" "$T/probe.c" -x none \
       $XLDFLAGS >"$T/probe.err" 2>&1; then
    LANGS="$LANGS c++:$std"
    cxx_ok=1
  else
    skip "the C++ part in -std=$std: $CXX cannot compile it ($(head -n 1 "$T/probe.err"))"
  fi
done
[ "$cxx_ok" -eq 1 ] || echo "note: no C++ compiler (CXX=$CXX): C++ checks skipped"
# the strictest C++ that works, the one every header is compiled in (the
# choice is explained where the headers after the first are consumed)
CXX1=
for std in c++11 c++17 gnu++17; do
  case " $LANGS " in *" c++:$std "*) CXX1=c++:$std; break ;; esac
done

# scaled_flags HEADER PREFIX: -DSCALED_<table> for each scaled table.
scaled_flags ()
{
  sed -n 's/^.*static const struct { .* long e; } '"$2"'_\([A-Za-z0-9_]*\)\[.*$/-DSCALED_\1/p' "$1" \
    | tr '\n' ' '
}

# The consumer's output of the last run, for checks on it.
: >"$T/consumer.out"

# The consumer's own includes (all above its `#include HDR`), compiled
# once per language as a precompiled header: parsing the system and
# library headers (gmp.h, mpfr.h) is most of each C++ compile, and the
# generated header, which is what is tested, is still compiled anew
# every time.  A compiler that makes no such file, or does not take it,
# reads the text instead: the same program either way.
mkdir "$T/pre"
sed '/^#include HDR$/,$d' "$CONSUMER" >"$T/pre/pre.h"
grep '^#include HDR$' "$CONSUMER" >/dev/null && use_pre=1 || use_pre=0
# pre_flags LANG CC STD: sets pre_ to the -include flag for LANG (none
# if the consumer has no `#include HDR` line to cut its head at, or LANG
# is neither C nor $CXX1: the other standards compile one or two headers,
# and making the precompiled header costs more than it saves them)
pre_flags ()
{
  pre_=
  [ "$use_pre" -eq 1 ] || return 0
  case $1 in c:*|"$CXX1") ;; *) return 0 ;; esac
  pd_=$T/pre/$(printf '%s' "$1" | tr ':+' '_p')
  if [ ! -d "$pd_" ]; then
    mkdir "$pd_"
    cp "$T/pre/pre.h" "$pd_/pre.h"
    case $1 in
      c:*) hx_=c-header ;;
      *) hx_=c++-header ;;
    esac
    $2 -x $hx_ -std=$3 $WARN $XFLAGS $INCS -o "$pd_/pre.h.gch" "$pd_/pre.h" \
      >"$pd_/err" 2>&1 || rm -f "$pd_/pre.h.gch"
  fi
  pre_="-include $pd_/pre.h"
}

# consume DESC HEADER PREFIX MATDEF TYPEDEFS: compile (in parallel) and
# run the consumer for HEADER in every language of $CLANGS; MATDEF like
# -DMAT_NU='"3/10"' (one word), TYPEDEFS the -DHAS_* and -DDIGITS flags.
# The first run also checks the banner's tau (--tau40).
CLANGS=$LANGS
consume ()
{
  d_=$1 h_=$2 p_=$3 m_=$4 t_=$5
  P_=$(printf '%s' "$p_" | tr 'a-z' 'A-Z')
  s_=$(scaled_flags "$h_" "$p_")
  tau_=$(sed -n 's/^   tau = ln(kappa)\/pi = \(.*\)\.$/\1/p' "$h_" | head -n 1)
  : >"$T/consumer.out"
  i_=0
  for l_ in $CLANGS; do
    i_=$((i_ + 1))
    std_=${l_#*:}
    case $l_ in
      c:*) cc_="$CC" x_= ;;
      *) cc_="$CXX" x_="-x c++" ;;
    esac
    rm -f "$T/consumer.$i_"
    pre_flags "$l_" "$cc_" "$std_"
    printf '%s\n' "$cc_ $x_ -std=$std_ $WARN $XFLAGS $INCS $pre_ -DHDR=\"$h_\" -DPFX=$p_ -DPFXU=$P_ $m_ $t_ $s_ $CONSUMER -x none -o $T/consumer.$i_ $LIBS $XLDFLAGS" >"$T/cc.$i_.cmd"
    ( $cc_ $x_ -std=$std_ $WARN $XFLAGS $INCS $pre_ "-DHDR=\"$h_\"" -DPFX=$p_ -DPFXU=$P_ \
        "$m_" $t_ $s_ "$CONSUMER" -x none -o "$T/consumer.$i_" $LIBS $XLDFLAGS \
        >"$T/cc.$i_.err" 2>&1
      echo $? >"$T/cc.$i_.rc" ) &
  done
  wait
  i_=0
  first_=1
  for l_ in $CLANGS; do
    i_=$((i_ + 1))
    std_=${l_#*:}
    exe_=$T/consumer.$i_
    if [ "$(cat "$T/cc.$i_.rc")" -eq 0 ]; then
      ncompiled=$((ncompiled + 1))
      if [ "$first_" -eq 1 ] && [ -n "$tau_" ]; then
        $TIMEOUT "$exe_" --tau40 "$tau_" >"$T/run.out" 2>&1
      else
        $TIMEOUT "$exe_" >"$T/run.out" 2>&1
      fi
      r_=$?
      first_=0
      cat "$T/run.out" >>"$T/consumer.out"
      if [ "$r_" -eq 0 ]; then
        echo "ok consumer $std_: $d_: $(tail -n 1 "$T/run.out")"
        npass=$((npass + 1))
      else
        echo "FAIL consumer $std_: $d_: exit code $r_"
        echo "  compiled with: $(cat "$T/cc.$i_.cmd")"
        sed 's/^/  /' "$T/run.out" | head -n 80
        nfail=$((nfail + 1))
      fi
    else
      echo "FAIL consumer $std_: $d_: does not compile"
      echo "  command: $(cat "$T/cc.$i_.cmd")"
      sed 's/^/  /' "$T/cc.$i_.err" | cut -c 1-300 | head -n 40
      nfail=$((nfail + 1))
    fi
    # the C consumer of one header is kept if asked (the version probe)
    case $l_ in
      c:*) [ -n "$KEEP_C" ] && [ -f "$exe_" ] && mv "$exe_" "$KEEP_C" ;;
    esac
    rm -f "$exe_"
  done
}

ALL5="-DHAS_FLOAT -DHAS_DOUBLE -DHAS_LDOUBLE -DHAS_F128 -DHAS_DEC"
ALLTYPES="--type double,long-double,float128,float,decimal"

# ---------------------------------------------------------------------------
# The headers, against the library.

start_time=$(date +%s)
gen "$T/h1.h" --nu 3/10 --nmax 64 $ALLTYPES --digits 60
verdict "header: nu = 3/10, N = 64, five types, 60 digits"
KEEP_C=$T/vers
consume "nu = 3/10, N = 64, all types" "$T/h1.h" adh '-DMAT_NU="3/10"' \
  "$ALL5 -DDIGITS=60 -DNMAX_EXPECT=64"
KEEP_C=
# The other headers in C99 and in one C++, the strictest that compiles
# here (C++11 first).  C++11 must not see a hex literal (-pedantic
# -Werror), so it checks each header's guard, and it alone reads the
# decimal form beside every literal -- each header's own data, checked
# against the library only there.  C++17 and GNU C++17 read the hex
# literals, the same text C99 reads and checks for every header; what
# they add is the language around them, the same generator's forms in
# every header: h1.h above (all five types) in every standard, and s1.h
# (every binary type, scaled) in C++17 too, carry it.
CLANGS=
for l in $LANGS; do
  case $l in c:*|"$CXX1") CLANGS="$CLANGS $l" ;; esac
done

for nu in 0 49/100; do
  f=$T/h_$(printf '%s' "$nu" | tr / _).h
  gen "$f" --nu $nu --nmax 200 --type double,float128,decimal --digits 30
  verdict "header: nu = $nu, N = 200, double, float128, decimal"
  consume "nu = $nu, N = 200" "$f" adh "-DMAT_NU=\"$nu\"" \
    "-DHAS_DOUBLE -DHAS_F128 -DHAS_DEC -DDIGITS=30 -DNMAX_EXPECT=200"
done

gen "$T/h_half.h" --nu 1/2 --nmax 64 $ALLTYPES --digits 20
grep -F '"0", /* [5] */' "$T/h_half.h" >/dev/null \
  || bad "gamma_5 is not written as an exact \"0\""
grep -F 'adh_tau = ADH_LIT(0x0p+0, 0.0)' "$T/h_half.h" >/dev/null \
  || bad "tau is not written as an exact 0"
verdict "header: nu = 1/2 (tau = 0), exact zeros"
consume "nu = 1/2 (tau = 0), all types" "$T/h_half.h" adh '-DMAT_NU="1/2"' \
  "$ALL5 -DDIGITS=20 -DNMAX_EXPECT=64"

gen "$T/s0.h" --nu 0 --nmax 500 --type double,float,decimal --digits 20 --scaled
for t in A0 A0_float r r_float Aplus Aplus_float; do
  scaled_flags "$T/s0.h" adh | grep -F -e "-DSCALED_$t " >/dev/null \
    || bad "table adh_$t is not scaled"
done
for t in gamma gamma_float delta delta_float; do
  scaled_flags "$T/s0.h" adh | grep -F -e "-DSCALED_$t " >/dev/null \
    && bad "table adh_$t is scaled"
done
verdict "header --scaled: nu = 0, N = 500, double and float: A0, r, Aplus scaled"
consume "nu = 0, N = 500, --scaled" "$T/s0.h" adh '-DMAT_NU="0"' \
  "-DHAS_DOUBLE -DHAS_FLOAT -DHAS_DEC -DDIGITS=20 -DNMAX_EXPECT=500"
cp "$T/consumer.out" "$T/s0.consumer"

gen "$T/s1.h" --nu 499/1000 --nmax 2150 --type float,double,long-double,float128 --scaled
[ "$(scaled_flags "$T/s1.h" adh | wc -w)" -eq 15 ] \
  || bad "expected 15 scaled tables (A0, r, Aplus in five forms), found: $(scaled_flags "$T/s1.h" adh)"
verdict "header --scaled: nu = 499/1000, N = 2150, every binary type scaled"
# (and in C++17: the scaled forms of long double and binary128 in it)
S1_CLANGS=$CLANGS
case " $LANGS " in *" c++:c++17 "*) [ "$CXX1" = c++:c++17 ] || CLANGS="$CLANGS c++:c++17" ;; esac
consume "nu = 499/1000, N = 2150, --scaled" "$T/s1.h" adh '-DMAT_NU="499/1000"' \
  "-DHAS_FLOAT -DHAS_DOUBLE -DHAS_LDOUBLE -DHAS_F128 -DNMAX_EXPECT=2150"
CLANGS=$S1_CLANGS

gen "$T/k.h" --kappa 7/3 --nmax 2 --type double,decimal --digits 10 --prefix Kap
grep -F 'no entries for N = 2' "$T/k.h" >/dev/null || bad "no note of the empty r tables"
verdict "header: kappa = 7/3, N = 2 (no r_k), prefix Kap"
consume "kappa = 7/3, N = 2, prefix Kap" "$T/k.h" Kap '-DMAT_KAPPA="7/3"' \
  "-DHAS_DOUBLE -DHAS_DEC -DDIGITS=10 -DNMAX_EXPECT=2"

gen "$T/ps.h" --nu 1/4 --plane-stress --nmax 9 --type float,long-double --prefix ps_
verdict "header: nu = 1/4 plane stress, N = 9, prefix ps_"
consume "nu = 1/4 plane stress, N = 9, prefix ps_" "$T/ps.h" ps_ \
  '-DMAT_NU="1/4"' "-DPLANE_STRESS -DHAS_FLOAT -DHAS_LDOUBLE -DNMAX_EXPECT=9"

# The shipped headers: material, types and digits from their banners
# (t-gen.sh checks that those are the commands `make gen` runs).  Their
# values are checked in C and in the strictest C++ (as the other headers
# above: C++11, the decimal literals); every other standard compiled the
# same generator's forms above, for the same types.
SAVED_CLANGS=$CLANGS
CLANGS=
for l in $SAVED_CLANGS; do
  case $l in
    c:*) CLANGS="$CLANGS $l" ;;
    *) case $CLANGS in *c++:*) ;; *) CLANGS="$CLANGS $l" ;; esac ;;
  esac
done
nshipped=0
for f in "$top_srcdir"/gen/adh_*.h; do
  [ -f "$f" ] || continue
  nshipped=$((nshipped + 1))
  line=$(sed -n '3p' "$f")
  # opt NAME: the value of the option NAME in the banner's command
  opt () { printf '%s\n' "$line" | awk -v o="$1" '{ for (i = 1; i < NF; i++) if ($i == o) print $(i + 1) }'; }
  nu=$(opt --nu)
  pfx=$(opt --prefix)
  digits=$(opt --digits)
  flags=
  for t in $(opt --type); do
    case $t in
      float) flags="$flags -DHAS_FLOAT" ;;
      double) flags="$flags -DHAS_DOUBLE" ;;
      long-double) flags="$flags -DHAS_LDOUBLE" ;;
      float128) flags="$flags -DHAS_F128" ;;
      decimal) flags="$flags -DHAS_DEC -DDIGITS=$digits" ;;
    esac
  done
  if [ -z "$nu" ] || [ -z "$pfx" ] || [ -z "$flags" ]; then
    echo "FAIL shipped $(basename "$f"): cannot read its banner command: $line"
    nfail=$((nfail + 1))
    continue
  fi
  consume "shipped gen/$(basename "$f")" "$f" "$pfx" "-DMAT_NU=\"$nu\"" "$flags"
done
[ "$nshipped" -gt 0 ] || { bad "no shipped headers in $top_srcdir/gen"; verdict "shipped headers"; }
CLANGS=$SAVED_CLANGS

# ---------------------------------------------------------------------------
# (a) Refusal without --scaled.

# refusal TYPE TABLE: the first n and the fit named for nu = 0, N = 500;
# that n must be where the consumer saw TYPE leave its range (from the
# scaled header s0.h), the fit must succeed and fit + 1 fail.
refusal ()
{
  run header --nu 0 --nmax 500 --type "$1"
  expect_rc 1
  expect_no_stdout
  expect_one_error "$2" "$1" "largest --nmax that fits" "--scaled"
  n_=$(sed -n 's/.* at n = \([0-9]*\) .*/\1/p' "$T/err")
  fit_=$(sed -n 's/.* fits is \([0-9]*\).*/\1/p' "$T/err")
  if [ -z "$n_" ] || [ -z "$fit_" ]; then
    bad "the message names no n or no fit"
    verdict "refusal: nu = 0, N = 500, $1"
    return
  fi
  [ "$fit_" -eq $((n_ - 1)) ] || bad "the fit $fit_ is not n - 1 = $((n_ - 1))"
  case $1 in
    double) pat_="^scaled adh_[A-Za-z0-9]*: " ;;
    float) pat_="^scaled adh_[A-Za-z0-9]*_float: " ;;
  esac
  if [ -s "$T/s0.consumer" ]; then
    seen_=$(grep "$pat_" "$T/s0.consumer" | sed 's/.* n = //' | sort -n | head -n 1)
    [ "$seen_" = "$n_" ] \
      || bad "the consumer found the first $1 entry out of range at n = $seen_, the refusal says $n_"
  fi
  verdict "refusal: nu = 0, N = 500, $1: $2 at n = $n_, fit $fit_"
  run header --nu 0 --nmax "$fit_" --type "$1"
  expect_rc 0
  expect_no_stderr
  [ -s "$T/out" ] || bad "no header on stdout"
  verdict "refusal: --nmax $fit_ (the fit named) succeeds for $1"
  run header --nu 0 --nmax $((fit_ + 1)) --type "$1"
  expect_rc 1
  expect_no_stdout
  expect_one_error "$2" "at n = $n_" "fits is $fit_"
  verdict "refusal: --nmax $((fit_ + 1)) fails for $1 the same way"
}
refusal double A0
refusal float A0

run header --nu 0 --nmax 500 --type double,float
expect_rc 1
expect_no_stdout
expect_one_error "A0" "of float" "at n = 137"
verdict "refusal: of two types, the first entry out of range is named"

# ---------------------------------------------------------------------------
# (b) -o.

mkdir "$T/o"
run header --nu 3/10 --nmax 5 --type double -o "$T/o/missing/h.h"
expect_rc 1
expect_no_stdout
expect_one_error "$T/o/missing/h.h"
[ -e "$T/o/missing" ] && bad "the missing directory was created"
no_tmp "$T/o"
verdict "-o into a missing directory: exit 1, one error line, nothing written"

printf 'sentinel\n' >"$T/o/existing.h"
run header --nu 0 --nmax 500 --type double -o "$T/o/existing.h"
expect_rc 1
expect_no_stdout
expect_one_error "A0"
[ "$(cat "$T/o/existing.h")" = sentinel ] || bad "the existing file was changed"
no_tmp "$T/o"
verdict "-o: a refusal leaves an existing file untouched and no temporary"

name_max=$(getconf NAME_MAX "$T/o" 2>/dev/null || echo 255)
if [ "$name_max" -ge 60 ] && [ "$name_max" -le 4096 ]; then
  # a name that fits, whose "NAME.tmp.XXXXXX" would not: the temporary
  # file has a short name of its own
  long=$(awk -v n="$((name_max - 2))" 'BEGIN { s = ""; while (length(s) < n) s = s "x"; print s }').h
  printf 'sentinel\n' >"$T/o/$long"
  run header --nu 3/10 --nmax 5 --type double -o "$T/o/$long"
  expect_rc 0
  expect_no_stdout
  expect_no_stderr
  grep -q '^#define' "$T/o/$long" || bad "the file does not hold the header"
  no_tmp "$T/o"
  verdict "-o: a name of NAME_MAX - 2 characters is written"
else
  skip "-o with a long name: NAME_MAX is '$name_max'"
fi

if [ "$(id -u 2>/dev/null)" != 0 ]; then
  mkdir "$T/ro"
  printf 'sentinel\n' >"$T/ro/h.h"
  chmod a-w "$T/ro"
  run header --nu 3/10 --nmax 5 --type double -o "$T/ro/h.h"
  expect_rc 1
  expect_one_error "$T/ro/h.h"
  [ "$(cat "$T/ro/h.h")" = sentinel ] || bad "the existing file was changed"
  chmod u+w "$T/ro"
  no_tmp "$T/ro"
  verdict "-o into a read-only directory: exit 1, the existing file untouched"
else
  skip "-o into a read-only directory (running as root)"
fi

run header --nu 3/10 --nmax 64 $ALLTYPES --digits 60 -o "$T/o/existing.h"
expect_rc 0
expect_no_stdout
expect_no_stderr
cmp -s "$T/o/existing.h" "$T/h1.h" || bad "the file differs from the first run's"
no_tmp "$T/o"
verdict "-o over an existing file replaces it with the header"

# ---------------------------------------------------------------------------
# (c) Reproducibility.

# at least a second after the first run: a timestamp would show
while [ "$(date +%s)" -le "$start_time" ]; do sleep 1; done
run header --nu 3/10 --nmax 64 $ALLTYPES --digits 60
expect_rc 0
cmp -s "$T/out" "$T/h1.h" || bad "stdout differs from the first run's -o file"
verdict "reproducible: a second run, to stdout, gives the same bytes"

run header --nu 0.3 --nmax 64 --type float --type double --type long-double \
  --type float128 --type decimal --digits 60
expect_rc 0
cmp -s "$T/out" "$T/h1.h" || bad "differs from --nu 3/10 $ALLTYPES"
verdict "reproducible: --nu 0.3 and repeated --type give the header of --nu 3/10"

banner_cmd=$(sed -n '3p' "$T/h1.h" | sed 's/^     adhcoef //')
run $banner_cmd
expect_rc 0
cmp -s "$T/out" "$T/h1.h" || bad "the banner's command does not reproduce the header"
verdict "reproducible: the banner's command regenerates the header byte for byte"

# ---------------------------------------------------------------------------
# (d) The banner.

sed -n '1,/\*\//p' "$T/h1.h" >"$T/banner"
head -n 1 "$T/banner" | grep '^/\* Generated by adhcoef [0-9][0-9.]* -- do not edit\.$' >/dev/null \
  || bad "line 1 is not '/* Generated by adhcoef VERSION -- do not edit.'"
[ "$(sed -n 2p "$T/banner")" = "   Regenerate with:" ] || bad "line 2 is not 'Regenerate with:'"
want="     adhcoef header --nu 3/10 --nmax 64 --type float --type double --type long-double --type float128 --type decimal --digits 60 --prefix adh"
[ "$(sed -n 3p "$T/banner")" = "$want" ] \
  || bad "line 3 is '$(sed -n 3p "$T/banner")', expected '$want'"
grep -F 'nu = 3/10 (plane strain), kappa = 9/5 exactly,' "$T/banner" >/dev/null \
  || bad "no 'nu = 3/10 (plane strain), kappa = 9/5 exactly'"
grep '^   tau = ln(kappa)/pi = [1-9]\.[0-9]\{39\}e-01\.$' "$T/banner" >/dev/null \
  || bad "no tau to 40 digits"
grep -E '(19|20)[0-9][0-9]-[01][0-9]-[0-3][0-9]|[0-2][0-9]:[0-5][0-9]:[0-5][0-9]|(Mon|Tue|Wed|Thu|Fri|Sat|Sun) |(Jan|Feb|Mar|Apr|May|Jun|Jul|Aug|Sep|Oct|Nov|Dec) [ 0-9]' \
  "$T/banner" >/dev/null && bad "the banner looks like it has a date or a time"
grep -F "$(date +%Y)" "$T/banner" >/dev/null && bad "the banner has this year in it"
verdict "banner: do not edit, the canonical command, kappa exactly, tau to 40 digits, no timestamp"

# The versions: what the library linked here reports.
vexe=
for l in $LANGS; do
  case $l in c:*) vexe=c ;; esac
done
if [ -n "$vexe" ]; then
  # the C consumer of h1.h, kept by its consume above (else built here)
  if [ -x "$T/vers" ] ||
     $CC -std=c99 $WARN $XFLAGS $INCS "-DHDR=\"$T/h1.h\"" -DPFX=adh -DPFXU=ADH \
       '-DMAT_NU="3/10"' $ALL5 -DDIGITS=60 "$CONSUMER" -o "$T/vers" $LIBS \
       $XLDFLAGS >"$T/cc.err" 2>&1
  then
    v=$("$T/vers" --versions)
    grep -F "   $v" "$T/banner" >/dev/null \
      || bad "the banner does not have '$v' (it has '$(grep 'MPFR' "$T/banner")')"
  else
    bad "cannot compile the version probe"
  fi
  verdict "banner: the MPFR and GMP versions of the library"
else
  grep '^   MPFR [0-9][0-9.a-z-]*, GMP [0-9][0-9.a-z-]*\.$' "$T/banner" >/dev/null \
    || bad "no 'MPFR x, GMP y.' line"
  verdict "banner: MPFR and GMP versions (format only: no C compiler)"
fi

for spec in "0|kappa = 3 exactly" "1/2|kappa = 1 exactly" "-1/2|kappa = 5 exactly"; do
  nu=${spec%%|*}
  run header --nu "$nu" --nmax 3 --type double
  expect_rc 0
  grep -F "nu = $nu (plane strain), ${spec#*|}," "$T/out" >/dev/null \
    || bad "no 'nu = $nu (plane strain), ${spec#*|}'"
  verdict "banner: nu = $nu gives ${spec#*|}"
done
grep -F 'nu = 1/4 (plane stress), kappa = 11/5 exactly,' "$T/ps.h" >/dev/null \
  || bad "no 'nu = 1/4 (plane stress), kappa = 11/5 exactly'"
grep -F -e '--nu 1/4 --plane-stress --nmax 9 --type float --type long-double --prefix ps_' "$T/ps.h" >/dev/null \
  || bad "the command is not canonical"
verdict "banner: plane stress, kappa = 11/5"
grep -F 'kappa = 7/3 exactly,' "$T/k.h" >/dev/null || bad "no 'kappa = 7/3 exactly'"
verdict "banner: kappa given"
grep -F '   tau = ln(kappa)/pi = 0.' "$T/h_half.h" >/dev/null || bad "tau is not '0.'"
verdict "banner: tau = 0 for nu = 1/2"

# ---------------------------------------------------------------------------
# (e) Usage errors: exit 2, one error line, nothing on stdout.

usage_err ()
{
  d_=$1
  p_=$2
  shift 2
  run header "$@"
  expect_rc 2
  expect_no_stdout
  expect_one_error "$p_"
  verdict "usage error: $d_"
}
usage_err "unknown --type" "int" --nu 0 --nmax 3 --type int
usage_err "--type with an empty item" "--type" --nu 0 --nmax 3 --type double,,float
usage_err "decimal without --digits" "--digits" --nu 0 --nmax 3 --type decimal
usage_err "--digits without decimal" "--digits" --nu 0 --nmax 3 --type double --digits 20
usage_err "--prefix 1abc" "1abc" --nu 0 --nmax 3 --type double --prefix 1abc
usage_err "--prefix a-b" "a-b" --nu 0 --nmax 3 --type double --prefix a-b
usage_err "empty --prefix" "prefix: ''" --nu 0 --nmax 3 --type double --prefix ''
usage_err "no --type" "--type" --nu 0 --nmax 3
usage_err "no --nmax" "--nmax" --nu 0 --type double
usage_err "no material" "" --nmax 3 --type double
usage_err "two materials" "" --nu 0 --kappa 2 --nmax 3 --type double
usage_err "--nmax -1" "--nmax" --nu 0 --nmax -1 --type double

# ---------------------------------------------------------------------------

echo "t-header.sh: $npass passed, $nfail failed, $nskip skipped; consumer built $ncompiled times; $(($(date +%s) - start_time)) s"
[ "$nfail" -eq 0 ] || exit 1
if [ "$ncompiled" -eq 0 ]; then
  echo "t-header.sh: nothing could be compiled: skipped"
  exit 77
fi
exit 0
