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

ACLOCAL_AMFLAGS = -I m4
AM_CPPFLAGS = -I$(top_srcdir)/include -I$(top_srcdir)/src -I$(top_srcdir)/tests
AM_CFLAGS = -std=c99 -Wall -Wextra -Wmissing-prototypes -Wshadow -Wstrict-prototypes

# Library.  -version-info current:revision:age, libtool's rules: bump
# revision on any source change; on an interface change bump current and
# zero revision; on an addition bump age too; on a removal zero age.
lib_LTLIBRARIES = src/libadhcoef.la
include_HEADERS = include/adhcoef.h include/adhcoef_emit.h \
  include/adhcoef_quad.h include/adhcoef_solver.h include/adhcoef_strip.h
include_HEADERS += include/adhcoef_audit.h
pkgconfigdir = $(libdir)/pkgconfig
pkgconfig_DATA = adhcoef.pc
# One folder per module (core, emit, quad, strip); impl.h is private.
CORE_SOURCES = src/internal.h src/core/impl.h src/core/message.c src/core/version.c src/core/rational.c \
  src/core/material.c src/core/bounds.c src/core/gamma0.c \
  src/core/gamma0-terms.c src/core/gamma0-blocks.c \
  src/core/scalars.c src/core/chain.c src/core/coef.c src/core/engine.c \
  src/core/round.c src/core/decimal.c src/core/run.c src/core/ball.c \
  src/core/ziv.c src/core/accept.c src/core/value.c src/core/threads.c \
  src/core/work.c src/core/run-str.c src/core/ieee.c src/core/handles.c
EMIT_SOURCES = src/emit/impl.h src/emit/header.c src/emit/fortran.c \
  src/emit/symbolic.c src/emit/stability.c src/emit/growth.c
QUAD_SOURCES = src/quad/quad.c
STRIP_SOURCES = src/strip/impl.h src/strip/balls.c src/strip/ts-nodes.c src/strip/constants.c src/strip/radius.c \
  src/strip/load.c src/strip/series.c src/strip/stress.c src/strip/order2.c \
  src/strip/colloc.c src/strip/colloc-load.c src/strip/problem.c \
  src/strip/series-route.c src/strip/quantity.c src/strip/result.c \
  src/strip/stress-api.c src/strip/solve.c src/strip/approach-constants.c src/strip/approach.c \
  src/strip/inclined-hp.c src/strip/inclined.c src/strip/inclined-api.c \
  src/strip/inclined-stress.c src/strip/inclined-law.c
# The long-double superposition solver (adhcoef_solver.h).
SOLVER_SOURCES = src/solver/impl.h src/solver/solver.c \
  src/solver/solver-punch.c src/solver/solver-kernel.c \
  src/solver/solver-api.c src/solver/solver-stress.c \
  src/solver/solver-approach.c src/solver/solver-inclined.c
# Every object goes into one convenience library; the installed library
# is made of it and exports the public API alone (adh_*; internals are
# _adh_*, and tests/cli/t-symbols.sh compares the exports with the
# installed headers).  The CLI and the tests link the convenience
# library statically: the in-tree programs are real binaries, not
# libtool wrapper scripts, and the tests may reach the internals.
noinst_LTLIBRARIES = src/libadhcoef-objs.la tests/libtests.la
src_libadhcoef_objs_la_SOURCES = $(CORE_SOURCES) $(EMIT_SOURCES) \
  $(QUAD_SOURCES) $(SOLVER_SOURCES) $(STRIP_SOURCES)
# audit/: what `adhcoef check` verifies, callable from the library.
AUDIT_SOURCES = src/audit/impl.h src/audit/check.c src/audit/invariant.c \
  src/audit/aplus.c src/audit/quadrature.c src/audit/residual.c \
  src/audit/run.c
src_libadhcoef_objs_la_SOURCES += $(AUDIT_SOURCES)
src_libadhcoef_la_SOURCES =
src_libadhcoef_la_LIBADD = src/libadhcoef-objs.la -lmpfr -lgmp -lm -lpthread
src_libadhcoef_la_LDFLAGS = -version-info 0:0:0 -no-undefined \
  -export-symbols-regex '^adh_'

# Command-line tool: one file per subcommand, built on the installed
# headers alone (no -I$(top_srcdir)/src for it).
bin_PROGRAMS = src/adhcoef
src_adhcoef_CPPFLAGS = -I$(top_srcdir)/include
src_adhcoef_SOURCES = src/cli/cli.h src/cli/main.c src/cli/common.c \
  src/cli/output.c src/cli/values.c src/cli/header.c src/cli/symbolic.c \
  src/cli/check.c src/cli/stability.c src/cli/constants.c \
  src/cli/load.c src/cli/stress.c src/cli/svg.c src/cli/strip-args.c \
  src/cli/radius.c src/cli/compare.c src/cli/csv.h src/cli/csv.c \
  src/cli/progress.c
src_adhcoef_LDADD = src/libadhcoef-objs.la -lmpfr -lgmp -lm
# values --threads; the library does not need them.
src_adhcoef_CFLAGS = $(AM_CFLAGS) $(PTHREAD_CFLAGS)
src_adhcoef_LDFLAGS = $(PTHREAD_CFLAGS)

# Tests.
TEST_EXTENSIONS = .sh
SH_LOG_COMPILER = $(SHELL)
AM_TESTS_ENVIRONMENT = top_srcdir='$(top_srcdir)'; top_builddir='$(top_builddir)'; \
  export top_srcdir top_builddir;
check_PROGRAMS = tests/core/t-parse tests/core/t-rounding tests/core/t-bounds \
  tests/core/t-decimal tests/core/t-engine-api tests/core/t-invariant \
  tests/core/t-residual tests/core/t-value tests/emit/t-symbolic \
  tests/emit/t-stability tests/emit/t-header-api tests/emit/t-api-args \
  tests/quad/t-quad tests/quad/t-engine-quad tests/strip/t-constants \
  tests/strip/t-radius tests/strip/t-load tests/strip/t-stress \
  tests/strip/t-solver tests/strip/t-load-solver tests/core/t-threads tests/fuzz/t-fuzz-replay
check_PROGRAMS += tests/audit/t-invariant tests/audit/t-aplus \
  tests/audit/t-quadrature tests/audit/t-residual tests/audit/t-run
check_HEADERS = tests/tests.h tests/ref-digamma.h
CLI_TESTS = tests/cli/t-cli.sh tests/cli/t-symbolic-syntax.sh \
  tests/cli/t-data.sh tests/cli/t-check.sh tests/cli/t-stability-cli.sh \
  tests/cli/t-constants-cli.sh tests/cli/t-load-cli.sh tests/cli/t-approach-cli.sh \
  tests/cli/t-inclined-cli.sh \
  tests/cli/t-header.sh tests/cli/t-gen.sh tests/cli/t-symbols.sh \
  tests/cli/t-pkgconfig.sh tests/cli/t-reliability.sh
CLI_TESTS += tests/cli/t-threads.sh
TESTS = $(check_PROGRAMS) $(CLI_TESTS)
TESTLIBS = tests/libtests.la src/libadhcoef-objs.la -lmpfr -lgmp -lm -lpthread
tests_libtests_la_SOURCES = tests/tests.c tests/ref-digamma.c
tests_core_t_parse_LDADD = $(TESTLIBS)
tests_quad_t_quad_LDADD = $(TESTLIBS)
tests_quad_t_engine_quad_LDADD = $(TESTLIBS)
tests_core_t_invariant_LDADD = $(TESTLIBS)
tests_core_t_rounding_LDADD = $(TESTLIBS)
tests_core_t_bounds_LDADD = $(TESTLIBS)
tests_core_t_residual_LDADD = $(TESTLIBS)
tests_core_t_decimal_LDADD = $(TESTLIBS)
tests_core_t_value_LDADD = $(TESTLIBS)
tests_emit_t_symbolic_LDADD = $(TESTLIBS)
tests_emit_t_api_args_LDADD = $(TESTLIBS)
tests_emit_t_stability_LDADD = $(TESTLIBS)
tests_emit_t_header_api_LDADD = $(TESTLIBS)
tests_strip_t_constants_LDADD = $(TESTLIBS)
tests_strip_t_radius_LDADD = $(TESTLIBS)
tests_strip_t_load_LDADD = $(TESTLIBS)
tests_strip_t_stress_LDADD = $(TESTLIBS)
tests_audit_t_invariant_LDADD = $(TESTLIBS)
tests_audit_t_aplus_LDADD = $(TESTLIBS)
tests_audit_t_quadrature_LDADD = $(TESTLIBS)
tests_audit_t_residual_LDADD = $(TESTLIBS)
tests_audit_t_run_LDADD = $(TESTLIBS)
check_PROGRAMS += tests/core/t-gamma0 tests/core/t-gamma0-blocks
tests_core_t_gamma0_LDADD = $(TESTLIBS)
tests_core_t_gamma0_blocks_LDADD = $(TESTLIBS)
tests_strip_t_solver_LDADD = $(TESTLIBS)
tests_strip_t_load_solver_LDADD = $(TESTLIBS)
check_PROGRAMS += tests/strip/t-solver-stress
tests_strip_t_solver_stress_LDADD = $(TESTLIBS)
check_PROGRAMS += tests/strip/t-approach
tests_strip_t_approach_LDADD = $(TESTLIBS)
check_PROGRAMS += tests/strip/t-ref
tests_strip_t_ref_LDADD = $(TESTLIBS)
check_PROGRAMS += tests/strip/t-inclined tests/strip/t-ref-inclined \
  tests/strip/t-stress-inclined tests/strip/t-inclined-law \
  tests/strip/t-inclined-strip
tests_strip_t_inclined_LDADD = $(TESTLIBS)
tests_strip_t_inclined_strip_LDADD = $(TESTLIBS)
tests_strip_t_stress_inclined_LDADD = $(TESTLIBS)
tests_strip_t_inclined_law_LDADD = $(TESTLIBS)
tests_strip_t_ref_inclined_LDADD = $(TESTLIBS)
tests_core_t_engine_api_CFLAGS = $(AM_CFLAGS) -pthread
tests_core_t_engine_api_LDADD = $(TESTLIBS) -lpthread
check_PROGRAMS += tests/core/t-message
tests_core_t_message_LDADD = $(TESTLIBS)
check_PROGRAMS += tests/core/t-ieee
tests_core_t_ieee_LDADD = $(TESTLIBS)
check_PROGRAMS += tests/core/t-run-str
tests_core_t_run_str_CPPFLAGS = $(AM_CPPFLAGS) -I$(top_srcdir)/src/core
tests_core_t_run_str_LDADD = $(TESTLIBS)
tests_core_t_threads_CFLAGS = $(AM_CFLAGS) -pthread
tests_core_t_threads_LDADD = $(TESTLIBS) -lpthread
# the C door of t-doors.sh (alone: every case of doors.txt refused)
check_PROGRAMS += tests/cli/doors
tests_cli_doors_LDADD = $(TESTLIBS)
CLI_TESTS += tests/cli/t-doors.sh
# the libFuzzer target, replayed over its corpus (.ci/run fuzzes it)
tests_fuzz_t_fuzz_replay_SOURCES = tests/fuzz/fuzz-parse.c tests/fuzz/replay.c
tests_fuzz_t_fuzz_replay_LDADD = $(TESTLIBS)
# compare's CSV reader, its own target and corpus (src/cli/csv.c alone)
check_PROGRAMS += tests/fuzz/t-fuzz-strip-replay
tests_fuzz_t_fuzz_strip_replay_SOURCES = tests/fuzz/fuzz-strip.c tests/fuzz/replay.c \
  tests/fuzz/fuzz-check.h
tests_fuzz_t_fuzz_strip_replay_CPPFLAGS = $(AM_CPPFLAGS) \
  -DREPLAY_CORPUS='"tests/fuzz/corpus-strip"'
tests_fuzz_t_fuzz_strip_replay_LDADD = $(TESTLIBS)
check_PROGRAMS += tests/fuzz/t-fuzz-options-replay
tests_fuzz_t_fuzz_options_replay_SOURCES = tests/fuzz/fuzz-options.c \
  tests/fuzz/replay.c src/cli/common.c src/cli/strip-args.c
tests_fuzz_t_fuzz_options_replay_CPPFLAGS = $(AM_CPPFLAGS) -I$(top_srcdir)/src/cli \
  -DREPLAY_CORPUS='"tests/fuzz/corpus-options"'
tests_fuzz_t_fuzz_options_replay_LDADD = $(TESTLIBS)
check_PROGRAMS += tests/fuzz/t-fuzz-csv-replay
tests_fuzz_t_fuzz_csv_replay_SOURCES = tests/fuzz/fuzz-csv.c tests/fuzz/replay.c \
  src/cli/csv.c src/cli/csv.h
tests_fuzz_t_fuzz_csv_replay_CPPFLAGS = $(AM_CPPFLAGS) -I$(top_srcdir)/src/cli \
  -DREPLAY_CORPUS='"tests/fuzz/corpus-csv"'
tests_fuzz_t_fuzz_csv_replay_LDADD = $(TESTLIBS)
EXTRA_DIST = bootstrap README.md .ci/run bench/run-bench.sh bench/runstat.c \
  tests/cli/clilib.sh $(CLI_TESTS) docs/stability.md docs/conventions.md docs/stability-nu-0.svg \
  docs/stability-nu-0.txt docs/stability-nu-3_10.svg \
  docs/stability-nu-3_10.txt docs/convergence.md docs/convergence.sh docs/math.md \
  docs/convergence.svg \
  data/README.md \
  data/make-data.sh $(DATA_SHIPPED)
# the bad inputs of t-doors.sh
EXTRA_DIST += tests/cli/doors.txt
# t-gamma0's 8010 digits by mpmath, and the script that made them
EXTRA_DIST += tests/core/gamma0-mpmath.txt tests/core/gamma0-mpmath.py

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
# The superposition solver's strip load (bench/run-bench.sh's last block).
EXTRA_PROGRAMS += bench/solver
bench_solver_SOURCES = bench/solver.c bench/now.h
bench_solver_CPPFLAGS = -I$(top_srcdir)/include
bench_solver_LDADD = src/libadhcoef-objs.la -lmpfr -lgmp -lm -lpthread
CLEANFILES += bench/solver
bench: bench/solver
# gamma_0 at 10^3..10^5 digits, one term at a time and by blocks.
EXTRA_PROGRAMS += bench/gamma0
bench_gamma0_SOURCES = bench/gamma0.c bench/now.h
bench_gamma0_CPPFLAGS = -I$(top_srcdir)/include -I$(top_srcdir)/src
bench_gamma0_LDADD = src/libadhcoef-objs.la -lmpfr -lgmp -lm -lpthread
CLEANFILES += bench/gamma0
bench: bench/gamma0

# C headers: the consumer test (tests/cli/t-header.sh compiles
# tests/cli/header-consumer.c as C and C++ against generated headers, with the
# configured compilers), and the shipped headers in gen/, regenerated by
# `make gen` and checked by tests/cli/t-gen.sh.
GEN_NUS = 0 1/4 3/10 1/3 49/100
GEN_OPTIONS = --nmax 64 --type double --type long-double --type float128 \
  --type decimal --digits 100
GEN_SHIPPED = gen/adh_nu_0.h gen/adh_nu_1_4.h gen/adh_nu_3_10.h \
  gen/adh_nu_1_3.h gen/adh_nu_49_100.h
EXTRA_DIST += tests/cli/header-consumer.c \
  gen/README.md $(GEN_SHIPPED)
AM_TESTS_ENVIRONMENT += ADH_CC='$(CC)' ADH_CXX='$(CXX)' \
  ADH_CFLAGS='$(CFLAGS)' ADH_LDFLAGS='$(LDFLAGS)' \
  ADH_GEN_NUS='$(GEN_NUS)' ADH_GEN_OPTIONS='$(GEN_OPTIONS)'; \
  export ADH_CC ADH_CXX ADH_CFLAGS ADH_LDFLAGS ADH_GEN_NUS ADH_GEN_OPTIONS;
gen: src/adhcoef
	@for nu in $(GEN_NUS); do \
	  p=adh_nu_`echo "$$nu" | sed 's|/|_|'`; \
	  echo "  GEN      gen/$$p.h"; \
	  $(top_builddir)/src/adhcoef header --nu "$$nu" $(GEN_OPTIONS) \
	    --prefix "$$p" -o "$(top_srcdir)/gen/$$p.h" || exit 1; \
	done
.PHONY: gen

# Reference tables in data/, regenerated by `make data` and checked by
# tests/cli/t-data.sh.
DATA_SHIPPED = data/nu_m1_2.csv.gz data/nu_0.csv.gz data/nu_1_4.csv.gz \
  data/nu_3_10.csv.gz data/nu_1_3.csv.gz data/nu_49_100.csv.gz \
  data/nu_1_2.csv.gz
data: src/adhcoef
	$(SHELL) $(top_srcdir)/data/make-data.sh $(top_builddir)/src/adhcoef \
	  $(top_srcdir)/data
.PHONY: data

# Python bindings (ctypes): python/adhcoef, usable in the tree with
# PYTHONPATH=python, installed into the directory configure found that
# the interpreter reads (python/site-dir.py) with a _config.py that
# names the installed library's directory; python/pyproject.toml builds
# the same package with pip.
PY_SOURCES = python/adhcoef/__init__.py python/adhcoef/_lib.py \
  python/adhcoef/evaluator.py python/adhcoef/_version.py
EXTRA_DIST += python/pyproject.toml python/site-dir.py
EXTRA_DIST += $(PY_SOURCES) tests/python/test_adhcoef.py \
  tests/python/ref-values.py tests/python/ref-values.txt \
  tests/python/test_evaluator.py
TESTS += tests/python/t-python.sh
EXTRA_DIST += tests/python/t-python.sh
AM_TESTS_ENVIRONMENT += PYTHON='$(PYTHON)'; export PYTHON;
if HAVE_PYTHON
adhcoefpydir = $(pythondir)/adhcoef
adhcoefpy_PYTHON = $(PY_SOURCES)
# _config.py is written straight into the installed package by each
# make install, so that `make install prefix=...` (or libdir=...) names
# the library it installs, and two installs from one build tree (the
# tests run side by side) share no file.
install-data-local: install-python-config
uninstall-local: uninstall-python-config
install-python-config:
	$(MKDIR_P) '$(DESTDIR)$(adhcoefpydir)'
	{ echo '# Written by make install: where libadhcoef is installed.'; \
	  echo 'LIBDIR = "$(libdir)"'; } >'$(DESTDIR)$(adhcoefpydir)/_config.py'
uninstall-python-config:
	rm -f '$(DESTDIR)$(adhcoefpydir)/_config.py' \
	  '$(DESTDIR)$(adhcoefpydir)'/__pycache__/_config.*.pyc
endif
.PHONY: install-python-config uninstall-python-config
# make install and pip: each installs a package that imports and computes
# from outside the tree (tests/python/t-install.sh).
TESTS += tests/python/t-install.sh
EXTRA_DIST += tests/python/t-install.sh
AM_TESTS_ENVIRONMENT += ADH_PREFIX='$(prefix)' ADH_LIBDIR='$(libdir)' \
  ADH_PYTHONDIR='$(pythondir)' \
  ADH_PYTHON_READS_SITEDIR='$(ADH_PYTHON_READS_SITEDIR)' \
  ADH_PACKAGE_VERSION='$(PACKAGE_VERSION)'; \
  export ADH_PREFIX ADH_LIBDIR ADH_PYTHONDIR ADH_PYTHON_READS_SITEDIR \
  ADH_PACKAGE_VERSION;

# The Fortran modules, enclosures and compare (gfortran, the C compiler).
CLI_TESTS += tests/cli/t-fortran.sh tests/cli/t-round.sh tests/cli/t-compare.sh
EXTRA_DIST += tests/cli/fortran-consumer.f90 tests/cli/fortran-ref.c \
  tests/cli/round-consumer.c tests/cli/csv-double.c

# The man page, and its test (renders cleanly, names every --help option).
man_MANS = doc/adhcoef.1
EXTRA_DIST += doc/adhcoef.1
CLI_TESTS += tests/cli/t-man.sh tests/cli/t-progress.sh tests/cli/t-plot-out.sh \
  tests/cli/t-bootstrap.sh tests/cli/t-sweep.sh

# the fuzz corpora, replayed by t-fuzz-replay and t-fuzz-csv-replay
EXTRA_DIST += tests/fuzz/corpus tests/fuzz/corpus-csv tests/fuzz/corpus-strip \
  tests/fuzz/corpus-options
# docs/models.md and docs/models.svg: the four models' loads against a/h
# (docs/models.c over the library), regenerated by `make models`.
EXTRA_PROGRAMS += docs/models
docs_models_SOURCES = docs/models.c
docs_models_CPPFLAGS = -I$(top_srcdir)/include
docs_models_LDADD = src/libadhcoef-objs.la -lmpfr -lgmp -lm -lpthread
CLEANFILES += docs/models
EXTRA_DIST += docs/models.md docs/models.svg
models: docs/models
	./docs/models $(top_srcdir)/docs
.PHONY: models

# eval/: every coefficient as a function of the material, in binary
# arithmetic with a proven bound (adhcoef_eval.h); kernel.h is the
# run-time arithmetic, compiled here and written into the evaluator
# headers.
include_HEADERS += include/adhcoef_eval.h
EVAL_SOURCES = src/eval/impl.h src/eval/kernel.h src/eval/spec.c \
  src/eval/ellipse.c src/eval/nodes.c src/eval/cheb.c src/eval/store.c \
  src/eval/compose.c src/eval/build.c src/eval/table.c src/eval/run.c
src_libadhcoef_objs_la_SOURCES += $(EVAL_SOURCES)
# The kernel's text for the header writers, from the file compiled above.
src/emit/eval-kernel.c: $(top_srcdir)/src/eval/kernel.h \
  $(top_srcdir)/src/eval/kernel.f90 $(top_srcdir)/src/eval/embed.sh
	$(AM_V_GEN)$(MKDIR_P) src/emit && \
	  $(SHELL) $(top_srcdir)/src/eval/embed.sh \
	    $(top_srcdir)/src/eval/kernel.h _adh_eval_kernel_c \
	    $(top_srcdir)/src/eval/kernel.f90 _adh_eval_kernel_f >$@-t && \
	  mv $@-t $@
BUILT_SOURCES = src/emit/eval-kernel.c
CLEANFILES += src/emit/eval-kernel.c
nodist_src_libadhcoef_objs_la_SOURCES = src/emit/eval-kernel.c
src_libadhcoef_objs_la_SOURCES += src/emit/eval-header.c src/emit/eval-fortran.c
src_adhcoef_SOURCES += src/cli/header-eval.c
EXTRA_DIST += src/eval/embed.sh src/eval/kernel.f90
# The evaluator's standard tables (nu in [0, 1/2], plane strain, N = 64,
# double), shipped in gen/ and compiled into the library (src/eval/std.c,
# adh_eval_nu); `make gen` rewrites them, tests/cli/t-gen.sh checks them.
GEN_EVAL = gen/eval_std.h
GEN_EVAL_OPTIONS = --nu-range 0:1/2 --nmax 64 --type double --prefix adh_eval_std
src_libadhcoef_objs_la_SOURCES += src/eval/std.c $(GEN_EVAL)
AM_TESTS_ENVIRONMENT += ADH_GEN_EVAL='$(GEN_EVAL)' \
  ADH_GEN_EVAL_OPTIONS='$(GEN_EVAL_OPTIONS)'; \
  export ADH_GEN_EVAL ADH_GEN_EVAL_OPTIONS;
gen: gen-eval
gen-eval: src/adhcoef
	@echo "  GEN      $(GEN_EVAL)"; \
	  $(top_builddir)/src/adhcoef header $(GEN_EVAL_OPTIONS) \
	    -o "$(top_srcdir)/$(GEN_EVAL)"
.PHONY: gen-eval
# The evaluator against the engine, and its refusals.
check_PROGRAMS += tests/eval/t-eval
tests_eval_t_eval_LDADD = $(TESTLIBS)
check_PROGRAMS += tests/eval/t-eval-refuse
tests_eval_t_eval_refuse_LDADD = $(TESTLIBS)
CLI_TESTS += tests/cli/t-eval-header.sh
EXTRA_DIST += tests/cli/eval-consumer.c tests/cli/eval-consumer.f90 \
  tests/cli/eval-ref.c
# The evaluator per call, beside the engine for one material (bench/eval.c).
EXTRA_PROGRAMS += bench/eval
bench_eval_SOURCES = bench/eval.c bench/now.h
bench_eval_CPPFLAGS = -I$(top_srcdir)/include
bench_eval_LDADD = src/libadhcoef-objs.la -lmpfr -lgmp -lm -lpthread
CLEANFILES += bench/eval
bench: bench/eval

# The licence (COPYING.LESSER, the GNU LGPL version 3 or later, and
# COPYING, the GPL it extends): tools/licence-notice writes its notice
# at the head of every source file, tests/dist/t-licence.sh checks that
# none lacks it; t-output-notice.sh that what adhcoef writes says it
# is not covered.
EXTRA_DIST += tools/licence-notice
CLI_TESTS += tests/dist/t-licence.sh tests/cli/t-output-notice.sh
# What make dist ships (tests/dist/t-dist.sh): the licences, NEWS, every
# tracked file; the strip's independent reference values with the tests.
CLI_TESTS += tests/dist/t-dist.sh
# docs/api.md: every exported function's contract (tests/dist/t-api-doc.sh).
EXTRA_DIST += docs/api.md
CLI_TESTS += tests/dist/t-api-doc.sh
EXTRA_DIST += tests/strip/ref/refsolver.py tests/strip/ref/ref_stress.py \
  tests/strip/ref/ref_stress.txt tests/strip/ref/ref_volterra.py \
  tests/strip/ref/ref_volterra.txt tests/strip/ref/ref_inclined.py \
  tests/strip/ref/inclinedlib.py tests/strip/ref/approachlib.py \
  tests/strip/ref/ref_inclined.txt tests/strip/ref/ref_inclined_law.py \
  tests/strip/ref/ref_inclined_law.txt
# The README's synopses are the commands' --help (tests/dist/t-readme-help.sh).
CLI_TESTS += tests/dist/t-readme-help.sh
# Every path a comment, document or build file names exists
# (tests/dist/t-paths.sh).
CLI_TESTS += tests/dist/t-paths.sh
