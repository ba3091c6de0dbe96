#!/bin/sh
# t-paths.sh -- every path of the project that a comment, a document or
# a build file names exists: a token such as src/strip/load.c or
# tests/cli/t-cli.sh in the sources, headers, scripts, documents,
# Makefile.am, configure.ac, the man page.  A path counts as existing when
# a file or folder of the source tree has it (or starts with it: "the
# headers include/adhcoef*.h"), or when it is a program built from
# PATH.c, or one of the few build products named below.  Files that move
# leave their old names behind in comments; this finds them.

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
build=$(cd "$top_builddir" && pwd) || exit 1
cd "$top_srcdir" || exit 1
LC_ALL=C
export LC_ALL

tree=$(mktemp) || exit 1
trap 'rm -f "$tree" "$tree.left"' 0
# the source tree's files (a distribution has no git: find)
find . -path ./.git -prune -o -type f -print | sed 's|^\./||' > "$tree"

# build products a text may name (they exist after make)
built='src/adhcoef src/libadhcoef.la src/libadhcoef-objs.la tests/libtests.la
src/emit/eval-kernel.c doc/x.1'   # doc/x.1: a scratch file of t-licence.sh

# The files scanned, and in one grep the paths each names (FILE:PATH;
# neither a path nor the character before it holds a colon).  One awk
# then drops, for each file's distinct paths, those that exist as
# strings: a build product above, src/.libs, a path through "..", a
# placeholder in upper case (bench/NAME, gen/adh_nu_NU.h), and a path
# that a line of the tree starts with ("grep ^PATH": PATH as a basic
# regular expression, whose "." is any character and "+" itself -- so
# also the program built from PATH.c); the shell asks the build tree only
# about the few left.  (Each test a process per path took seconds.)
# shellcheck disable=SC2046
set -- $(grep -E '\.(c|h|md|sh|py|am|ac|in|1|toml)$|^bootstrap$|^\.ci/run$|^tools/' "$tree" \
           | grep -vE '^(gen|data)/|\.(o|lo)$|/\.deps/|/\.libs/|^(config\.h\.in|aclocal\.m4|Makefile\.in|configure)$|/Makefile\.in$|^build-aux/|^m4/|^autom4te|^adhcoef-[0-9]')
scanned=$#
bad=0
if [ "$scanned" -gt 0 ]; then
  grep -oHE '(^|[^A-Za-z0-9_./:-])(src|include|tests|docs|gen|data|bench|python|tools|doc)/[A-Za-z0-9_./+-]*[A-Za-z0-9_]' "$@" \
    | awk -v built="$built" -v tree="$tree" '
      BEGIN {
        nb = split(built, b, /[ \t\n]+/)
        for (i = 1; i <= nb; i++) if (b[i] != "") isbuilt[b[i]] = 1
        while ((getline l < tree) > 0) { nt++; t[nt] = l; intree[l] = 1 }
      }
      {
        match($0, /:[^:]*$/)
        f = substr($0, 1, RSTART - 1)
        p = substr($0, RSTART + 1)
        sub(/^[^a-z]/, "", p)
        if ((f, p) in seen) next
        seen[f, p] = 1
        if (p in isbuilt) next
        if (p ~ /^src\/\.libs/ || p ~ /\/\.\.\//) next
        if (p ~ /[A-Z][A-Z]/ && p ~ /(^|[\/_])[A-Z][A-Z]+(\.|$|\/)/) next
        if (p in intree) next
        re = p
        gsub(/\+/, "[+]", re)
        re = "^" re
        for (i = 1; i <= nt; i++) if (t[i] ~ re) next
        print f, p
      }' > "$tree.left"
  while read -r f p; do
    [ -e "$build/$p" ] && continue     # a program or file the build made
    echo "FAIL $f names $p, which is not in the tree"
    bad=$((bad + 1))
  done < "$tree.left"
fi
echo "t-paths.sh: $scanned files scanned, $bad missing paths"
[ "$scanned" -gt 100 ] || { echo "FAIL too few files scanned ($scanned)"; exit 1; }
[ "$bad" -eq 0 ]
