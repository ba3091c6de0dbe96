#!/bin/sh
# t-eval-header.sh -- `adhcoef header --nu-range ...`: the evaluator
# headers and modules compile warning-free as C99 (-pedantic), C++11
# (and the shipped one as C++17) and Fortran 2008, and compute the
# library's bits.
#
# Run by `make check` with top_srcdir and top_builddir exported (ADHCOEF
# overrides the program; CC, CXX, FC the compilers).  Fortran is skipped
# without gfortran.
#
# tests/cli/eval-consumer.c (and .f90) print, for a list of nu, every
# coefficient's bits from a header (module); tests/cli/eval-ref.c prints
# the same from the library (adh_eval_nu, or a table built in its
# process), whose values tests/eval/t-eval.c checks against the engine
# within the stated bounds: the outputs must agree byte for byte.  The
# standard header gen/eval_std.h, a float plane-stress header, a
# long double header and two Fortran modules are checked; then the
# banner's claims, byte reproducibility, and the refusals (a range that
# reaches nu = -1, an N past what the bound covers, the options of one
# material's tables), each one line on stderr, exit status 2, no file.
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
setup_program t-eval-header 300
consumer_flags
FC=${FC:-gfortran}
SRC=$(cd "$top_srcdir/tests/cli" && pwd)
INC=$(cd "$top_srcdir/include" && pwd)
GEN=$(cd "$top_srcdir/gen" && pwd)
WFLAGS="-Wall -Wextra -pedantic -Werror"

# the points: ends, 1/2 and the double below it, subinterval ends, and
# some outside the range (status 1, nothing else printed)
cat >"$T/nus" <<'EOF'
0
0.5
0.49999999999999994
0.3
0.1
0.25
0.28125
0.03125
0.4375
0.4999
0.7
-0.1
nan
EOF

# compile OUT COMPILER FLAGS... SOURCE...: compile or record the failure.
compile ()
{
  o_=$1
  shift
  if ! "$@" -o "$o_" >"$T/cc.err" 2>&1; then
    bad "$1 failed: $(head -n 5 "$T/cc.err" | tr '\n' ' ')"
    return 1
  fi
  if [ -s "$T/cc.err" ]; then
    bad "$1 warns: $(head -n 3 "$T/cc.err" | tr '\n' ' ')"
  fi
  return 0
}

# same WHAT A B: files A and B are the same bytes.
same ()
{
  if ! cmp -s "$2" "$3"; then
    l_=$(cmp "$2" "$3" 2>/dev/null | sed -n 's/.* line \([0-9]*\).*/\1/p')
    bad "$1 differ${l_:+ at line $l_: $(sed -n "${l_}p" "$2" | cut -c 1-60) vs $(sed -n "${l_}p" "$3" | cut -c 1-60)}"
  fi
}

# The reference printer.
compile "$T/ref" $CC -std=c99 -Wall -Wextra $XFLAGS -I"$INC" "$SRC/eval-ref.c" \
  $XLDFLAGS $LIBS
verdict "the reference printer (the library) compiles"

# consumer NAME HEADER PREFIX TYPE [CXXSTDS]: the C consumer built as
# C99 and as C++ in each of CXXSTDS (default C++11 and C++17), each run
# on the points into $T/NAME.*.out.  The tables are bit patterns, the
# same text in C and every C++ (no literal read one way in one standard,
# another in the next, as in the headers of one material): C++11, the
# strictest, for every header; C++17 for gen/eval_std.h, the shipped one
# -- the float and long double headers are the same generator's forms
# around another type, which C99 and C++11 compile and check.
consumer ()
{
  n_=$1 h_=$2 p_=$3 t_=$4 stds_=${5:-c++11 c++17}
  P_=$(printf '%s' "$p_" | tr 'a-z' 'A-Z')
  D_="-DEVAL_HEADER=\"$h_\" -DEVAL_PREFIX=$p_ -DEVAL_NMAX=${P_}_NMAX"
  compile "$T/$n_.c99" $CC -std=c99 $WFLAGS $XFLAGS -I"$T" -I"$GEN" \
    $D_ "-DEVAL_T=$t_" "$SRC/eval-consumer.c" $XLDFLAGS \
    && "$T/$n_.c99" <"$T/nus" >"$T/$n_.c99.out"
  for std in $stds_; do
    compile "$T/$n_.$std" $CXX -std=$std $WFLAGS $XFLAGS -I"$T" -I"$GEN" \
      $D_ "-DEVAL_T=$t_" -x c++ "$SRC/eval-consumer.c" $XLDFLAGS \
      && "$T/$n_.$std" <"$T/nus" >"$T/$n_.$std.out"
  done
}

# The standard tables, as shipped.
consumer std eval_std.h adh_eval_std double
"$T/ref" std <"$T/nus" >"$T/std.ref" 2>"$T/err" || bad "eval-ref std failed"
for s in c99 c++11 c++17; do
  [ -f "$T/std.$s.out" ] && same "gen/eval_std.h ($s) and adh_eval_nu" \
    "$T/std.$s.out" "$T/std.ref"
done
grep -q '^0.7 1$' "$T/std.ref" || bad "nu = 0.7 is not refused (status 1)"
grep -q '^nan 1$' "$T/std.ref" || bad "NaN is not refused (status 1)"
verdict "gen/eval_std.h in C99, C++11, C++17 computes adh_eval_nu's bits"

# check_header NAME TYPE PLANE RANGE WHAT: a header of N = 12 for TYPE
# (float, long-double) in PLANE (strain, stress) over RANGE, in C99 and
# C++11 (C++17: gen/eval_std.h above), against the library.
check_header ()
{
  hn_=$1 ty_=$2 pl_=$3 r_=$4
  if [ "$pl_" = stress ]; then ps_=--plane-stress; else ps_=; fi
  gen "$T/$hn_.h" --nu-range "$r_" $ps_ --nmax 12 --type "$ty_" --prefix "adh_$hn_"
  consumer "$hn_" "$hn_.h" "adh_$hn_" "$(printf '%s' "$ty_" | tr - ' ')" c++11
  "$T/ref" nu "$pl_" "$r_" 12 "$ty_" <"$T/nus" >"$T/$hn_.ref" 2>"$T/err" \
    || bad "eval-ref failed: $(cat "$T/err")"
  for s_ in c99 c++11 c++17; do
    [ -f "$T/$hn_.$s_.out" ] && same "the $ty_ header ($s_) and the library" \
      "$T/$hn_.$s_.out" "$T/$hn_.ref"
  done
  verdict "a $ty_ plane-$pl_ header computes the library's bits (C99, C++11)"
}

# A float header, plane stress, and a long double one.
check_header ef float stress 1/4:1/2
if [ "$(printf '#include <float.h>\nLDBL_MANT_DIG\n' | $CC -E - 2>/dev/null | tail -n 1)" = 64 ]; then
  check_header el long-double strain 0:1/2
else
  skip "long double: not the x87 80-bit format here"
fi

# Fortran modules: double (plane strain) and float (plane stress).
if command -v "$FC" >/dev/null 2>&1; then
  gen "$T/adh_fd.f90" --nu-range 0:1/2 --nmax 12 --type double --prefix adh_fd --lang fortran
  gen "$T/adh_ff.f90" --nu-range 1/4:1/2 --plane-stress --nmax 12 --type float --prefix adh_ff --lang fortran
  verdict "two Fortran modules written"
  awk 'length > 132 { print FILENAME ": line " FNR " has " length " characters"; exit 1 }' \
    "$T/adh_fd.f90" "$T/adh_ff.f90" >"$T/long" || bad "$(cat "$T/long")"
  awk '/&$/ { c++; if (c > 255) { print FILENAME ": a statement of more than 255 lines"; exit 1 } next } { c = 0 }' \
    "$T/adh_fd.f90" "$T/adh_ff.f90" >"$T/long" || bad "$(cat "$T/long")"
  verdict "the modules keep to 132 characters a line and 255 continuations"
  for m in fd:real64:int64:16:double:strain:0:1/2 ff:real32:int32:8:float:stress:1/4:1/2; do
    IFS=: read -r k kind int w ty pl lo hi <<EOF
$m
EOF
    sed -e "s/@P@/adh_$k/g" -e "s/@KIND@/$kind/g" -e "s/@INT@/$int/g" \
      -e "s/@W@/$w/g" "$SRC/eval-consumer.f90" >"$T/c_$k.f90"
    if (cd "$T" && $FC -std=f2008 -Wall -pedantic -Werror -c "adh_$k.f90" \
          -o "adh_$k.o" && $FC -std=f2008 -Wall -pedantic -Werror \
          -o "fc_$k" "c_$k.f90" "adh_$k.o") >"$T/fc.err" 2>&1; then
      "$T/fc_$k" <"$T/nus" >"$T/fc_$k.out" 2>&1 || bad "the $ty consumer failed"
      "$T/ref" nu $pl "$lo:$hi" 12 $ty <"$T/nus" >"$T/fc_$k.ref" 2>"$T/err" \
        || bad "eval-ref failed: $(cat "$T/err")"
      same "the Fortran $ty module and the library" "$T/fc_$k.out" "$T/fc_$k.ref"
    else
      bad "$FC: $(head -n 5 "$T/fc.err" | tr '\n' ' ')"
    fi
  done
  verdict "the Fortran modules ($FC -std=f2008) compute the library's bits"
else
  skip "Fortran: no $FC"
fi

# The banner: the command, the bounds as macros and in words.
b=$top_srcdir/gen/eval_std.h
sed -n 3p "$b" | grep -q -- '--nu-range 0:1/2 --nmax 64 --type double --prefix adh_eval_std' \
  || bad "the banner does not name the command"
for m in GAMMA DELTA A0 R APLUS; do
  grep -q "^#define ADH_EVAL_STD_${m}_ULPS [0-9.]*$" "$b" || bad "no ADH_EVAL_STD_${m}_ULPS"
done
grep -q '^#define ADH_EVAL_STD_NU_MIN 0.0$' "$b" || bad "ADH_EVAL_STD_NU_MIN is not 0.0"
grep -q '^#define ADH_EVAL_STD_NU_MAX 0.5$' "$b" || bad "ADH_EVAL_STD_NU_MAX is not 0.5"
grep -q 'Proven bound' "$b" || bad "the banner states no bound"
verdict "the banner names the command and the proven bounds"

# Byte for byte reproducible.
run header --nu-range 1/4:1/2 --plane-stress --nmax 12 --type float --prefix adh_ef -o "$T/ef2.h"
expect_rc 0
cmp -s "$T/ef.h" "$T/ef2.h" || bad "two runs differ"
verdict "the same command writes the same bytes"

# Refusals: one line, exit 2, no file.
refuse ()
{
  rm -f "$T/no.h"
  run header "$@" -o "$T/no.h"
  expect_rc 2
  [ -e "$T/no.h" ] && bad "a file was written"
}
refuse --nu-range -1:0 --nmax 8 --type double
expect_one_error "nu range" "reaches nu = -1"
verdict "a range that reaches nu = -1 is refused"
refuse --nu-range 0:1/2 --nmax 140 --type float
expect_one_error "A_136^0" "range of float" "the largest N covered is 135"
verdict "an N past what the bound covers (float's range) is refused, naming n"
refuse --kappa-range 6:7 --nmax 16 --type double
expect_one_error "delta_14" "pole" "the largest N covered is 13"
verdict "an N past what the bound covers (a pole of A_14^0) is refused, naming n"
refuse --nu-range 0:1/2 --nmax 8 --type float128
expect_one_error "--type" "float128"
verdict "--type float128 is not an evaluator type"
refuse --nu-range 0:1/2 --nmax 8 --type long-double --lang fortran
expect_one_error "Fortran" "float or double"
verdict "a long double Fortran module is refused"
refuse --nu-range 0:1/2 --nu 0.3 --nmax 8 --type double
expect_one_error "--nu" "not with a range"
verdict "--nu does not go with --nu-range"
refuse --nu-range 0:1/2 --nmax 8 --type double --scaled
expect_one_error "--scaled" "not with a range"
verdict "--scaled does not go with --nu-range"
refuse --nu-range 0.1 --nmax 8 --type double
expect_one_error "nu range" "LO:HI"
verdict "a malformed range is refused"
refuse --kappa-range 1:2 --plane-stress --nmax 8 --type double
expect_one_error "--plane-stress"
verdict "--plane-stress goes with --nu-range only"
run header --nu-range 0:1/2 --nmax 4 --type double -o /dev/full
expect_rc 1
verdict "a failed write is exit status 1"

run header --help
for o in --nu-range --kappa-range --tau-range; do
  grep -q -- "$o" "$T/out" || bad "header --help does not list $o"
done
verdict "header --help lists the range options"

echo "t-eval-header.sh: $npass passed, $nfail failed, $nskip skipped"
[ "$nfail" -eq 0 ]
