ACLOCAL_AMFLAGS = -I m4
AM_CPPFLAGS = -I$(top_srcdir)/include -I$(top_srcdir)/src
AM_CFLAGS = -std=c99 -Wall -Wextra

# Library.  -version-info current:revision:age, libtool's rules: bump
# revision on any source change; on an interface change bump current and
# zero revision; on an addition bump age too; on a removal zero age.
lib_LTLIBRARIES = src/libadhcoef.la
include_HEADERS = include/adhcoef.h
pkgconfigdir = $(libdir)/pkgconfig
pkgconfig_DATA = adhcoef.pc
src_libadhcoef_la_SOURCES = src/adh-impl.h src/version.c src/rational.c \
  src/material.c src/bounds.c src/gamma0.c src/scalars.c src/chain.c \
  src/coef.c src/engine.c src/round.c src/decimal.c src/run.c \
  src/quad.h src/quad.c
src_libadhcoef_la_LDFLAGS = -version-info 0:0:0 -no-undefined
src_libadhcoef_la_LIBADD = -lmpfr -lgmp -lm

# Command-line tool: one file per subcommand.
bin_PROGRAMS = src/adhcoef
src_adhcoef_SOURCES = src/cli/cli.h src/cli/main.c src/cli/common.c \
  src/cli/output.c src/cli/values.c
src_adhcoef_LDADD = src/libadhcoef.la -lmpfr -lgmp -lm

# Tests.
TEST_EXTENSIONS = .sh
SH_LOG_COMPILER = $(SHELL)
AM_TESTS_ENVIRONMENT = top_srcdir='$(top_srcdir)'; top_builddir='$(top_builddir)'; \
  export top_srcdir top_builddir;
check_PROGRAMS = tests/t-parse tests/t-quad tests/t-engine-quad \
  tests/t-invariant tests/t-rounding tests/t-bounds tests/t-residual \
  tests/t-decimal tests/t-engine-api
check_HEADERS = tests/tests.h tests/ref-digamma.h
TESTS = $(check_PROGRAMS) tests/t-cli.sh
TESTLIBS = tests/libtests.la src/libadhcoef.la -lmpfr -lgmp -lm
noinst_LTLIBRARIES = tests/libtests.la
tests_libtests_la_SOURCES = tests/tests.c tests/ref-digamma.c
tests_t_parse_LDADD = $(TESTLIBS)
tests_t_quad_LDADD = $(TESTLIBS)
tests_t_engine_quad_LDADD = $(TESTLIBS)
tests_t_invariant_LDADD = $(TESTLIBS)
tests_t_rounding_LDADD = $(TESTLIBS)
tests_t_bounds_LDADD = $(TESTLIBS)
tests_t_residual_LDADD = $(TESTLIBS)
tests_t_decimal_LDADD = $(TESTLIBS)
tests_t_engine_api_CFLAGS = $(AM_CFLAGS) -pthread
tests_t_engine_api_LDADD = $(TESTLIBS) -lpthread
EXTRA_DIST = bootstrap README.md .ci/run tests/t-cli.sh bench/run-bench.sh \
  bench/runstat.c

# Sanitizer and valgrind runs of the whole suite (.ci/run uses one).
check-valgrind:
	$(MAKE) $(AM_MAKEFLAGS) check \
	  LOG_COMPILER='$(LIBTOOL) --mode=execute $(VALGRIND) -q --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite' \
	  ADH_UNDER_VALGRIND=1

# Benchmark.
EXTRA_PROGRAMS = bench/plain
bench_plain_SOURCES = bench/plain.c
bench_plain_LDADD = -lmpfr -lgmp -lm
CLEANFILES = bench/plain bench/runstat
bench: src/adhcoef bench/plain
	top_builddir='$(top_builddir)' top_srcdir='$(top_srcdir)' \
	  $(SHELL) $(top_srcdir)/bench/run-bench.sh

.PHONY: bench check-valgrind
