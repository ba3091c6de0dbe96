#!/bin/sh
# t-stability-cli.sh -- `adhcoef stability` as a command: the CSV has a
# column set per arithmetic and form and one row per n; the plot is a
# well-formed SVG (parsed as XML); without a plotter it fails before
# computing and writes nothing; bad --types are refused with one line.
set -u
LC_ALL=C
export LC_ALL
top_builddir=${top_builddir:-.}
ADHCOEF=${ADHCOEF:-$top_builddir/src/adhcoef}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/t-stability.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
fails=0
passes=0
ok () { echo "ok $*"; passes=$((passes + 1)); }
fail () { echo "FAIL $*"; fails=$((fails + 1)); }

if "$ADHCOEF" stability --nu 0 --nmax 700 --types double,mpfr:80 \
     -o "$tmp/s.csv" > "$tmp/summary"; then
  cols=$(head -n 1 "$tmp/s.csv" | tr ',' '\n' | wc -l)
  rows=$(wc -l < "$tmp/s.csv")
  if [ "$cols" -eq $((1 + 4 * 8)) ] && [ "$rows" -eq 702 ] &&
     grep -q '^double_3t' "$tmp/summary" && grep -q 'covers it' "$tmp/summary"; then
    ok "CSV: 4 runs x 8 columns, rows 0..700; summary with the guard-bit answer"
  else
    fail "CSV shape: $cols columns, $rows lines"; cat "$tmp/summary"
  fi
else
  fail "stability run"
fi

if command -v gnuplot > /dev/null 2>&1; then
  if "$ADHCOEF" stability --nu 3/10 --nmax 2000 --every 10 --types double \
       --plot "$tmp/s.svg" > /dev/null; then
    py=""
    for p in python3 /usr/bin/python3; do command -v "$p" > /dev/null 2>&1 && { py=$p; break; }; done
    if [ -n "$py" ] && "$py" -c "import sys, xml.etree.ElementTree as E; r = E.parse(sys.argv[1]).getroot(); sys.exit(0 if r.tag.endswith('svg') else 1)" "$tmp/s.svg"; then
      ok "--plot writes a well-formed SVG"
    elif [ -z "$py" ] && head -c 400 "$tmp/s.svg" | grep -q '<svg'; then
      ok "--plot writes an SVG (no XML parser here to check it further)"
    else
      fail "--plot output is not a well-formed SVG"
    fi
    ls "$tmp" | grep -q 'dat\.' && fail "--plot left its data file behind"
  else
    fail "--plot run"
  fi
else
  echo "skip the plot check: gnuplot is not installed"
fi

ADH_GNUPLOT=$tmp/no-such-gnuplot "$ADHCOEF" stability --nu 0 --nmax 10 \
  --plot "$tmp/none.svg" > "$tmp/out" 2> "$tmp/err"
rc=$?
if [ $rc -eq 1 ] && [ ! -e "$tmp/none.svg" ] && [ ! -s "$tmp/out" ] &&
   grep -q 'gnuplot' "$tmp/err"; then
  ok "no plotter: exit 1, a message naming gnuplot, no file"
else
  fail "no plotter: exit $rc"; cat "$tmp/err"
fi

for bad in "double,quad" "mpfr:" "mpfr:1" "mpfr:abc" "float,,double" "" ; do
  "$ADHCOEF" stability --nu 0 --nmax 10 --types "$bad" > "$tmp/out" 2> "$tmp/err"
  rc=$?
  if [ $rc -eq 2 ] && [ ! -s "$tmp/out" ] && [ "$(wc -l < "$tmp/err")" -eq 1 ] &&
     grep -q '^adhcoef: --types' "$tmp/err"; then
    ok "--types '$bad' refused"
  else
    fail "--types '$bad': exit $rc"; cat "$tmp/err"
  fi
done
echo "$passes passed, $fails failed"
[ "$fails" -eq 0 ]
