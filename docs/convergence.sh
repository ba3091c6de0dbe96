#!/bin/sh
# convergence.sh -- regenerate docs/convergence.svg and the numbers of
# docs/convergence.md: |A_n^0|^(1/n), the root test of the series (2.19) in
# mu, for nu = 0, 1/4, 3/10, 49/100 and n <= 100000.
#   sh docs/convergence.sh [ADHCOEF] [OUTDIR]
set -eu
LC_ALL=C
export LC_ALL
adhcoef=${1:-src/adhcoef}
out=${2:-docs}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/convergence.XXXXXX")
trap 'rm -rf "$tmp"' EXIT INT TERM
plot=""
for nu in 0 1/4 3/10 49/100; do
  f=$tmp/$(printf '%s' "$nu" | sed 's|/|_|').dat
  # log10 |A_n^0| / n from the verified 8-digit values (exponent + mantissa)
  "$adhcoef" values --nu "$nu" --nmax 100000 --digits 8 |
    awk -F, 'NR > 2 && $4 != "" {
      split($4, a, "e"); m = a[1] < 0 ? -a[1] : a[1]
      l = (a[2] + log(m) / log(10)) / $1
      if ($1 >= 20 && (at == "" || l > best)) { best = l; at = $1 }
      if ($1 < 100 || $1 % 50 == 0) print $1, l
    } END { printf "max %s %.6f\n", at, best > "/dev/stderr" }' > "$f" 2> "$f.max"
  echo "nu = $nu: largest log10|A_n^0|/n = $(cut -d' ' -f3 "$f.max") at n = $(cut -d' ' -f2 "$f.max"), so rho <= $(awk '{ printf "%.4g", 10^-$3 }' "$f.max")"
  plot="$plot${plot:+, }'$f' using 1:2 with lines title 'nu = $nu'"
done
gnuplot <<GP
set terminal svg size 800,500 dynamic noenhanced
set output '$out/convergence.svg'
set logscale x
set xlabel 'n'
set ylabel 'log10 |A_n^0|^(1/n)'
set grid
set key left top
plot $plot
GP
