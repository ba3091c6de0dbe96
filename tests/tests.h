/* tests.h -- helpers shared by the test programs.

   Exit statuses follow Automake: 0 pass, 77 skip, 1 fail.  A failure
   prints every input needed to reproduce it. */

/* Copyright 2026 The adhcoef authors.

   This file is part of adhcoef.

   adhcoef is free software: you can redistribute it and/or modify it
   under the terms of the GNU Lesser General Public License as published
   by the Free Software Foundation; either version 3 of the License, or
   (at your option) any later version.

   adhcoef is distributed in the hope that it will be useful, but WITHOUT
   ANY WARRANTY; without even the implied warranty of MERCHANTABILITY or
   FITNESS FOR A PARTICULAR PURPOSE.  See the GNU Lesser General Public
   License for more details.

   You should have received a copy of the GNU Lesser General Public
   License, and of the GNU General Public License it extends, along with
   adhcoef (COPYING.LESSER and COPYING).  If not, see
   <https://www.gnu.org/licenses/>.  */

#ifndef ADH_TESTS_H
#define ADH_TESTS_H

#include <stdio.h>
#include <stdlib.h>
#include "adhcoef.h"
#include "adhcoef_audit.h"
#include "adhcoef_strip.h"

#define TEST_SKIP 77

/* The materials every engine test runs through (plane strain nu). */
extern const char *const test_nus[];
extern const int test_nnus;

/* Count a failure; print the message with "FAIL " in front. */
void test_fail (const char *fmt, ...);
int test_failures (void);
/* Exit status for main. */
int test_exit (void);

/* Set m from plane-strain nu; abort on error (the tests' inputs are
   valid). */
void test_material_nu (adh_material *m, const char *nu);

/* A whole table of rows held in memory (tests only: the library streams).
   Each value is the midpoint with its ball radius, as delivered. */
typedef struct
{
  long nmax;
  mpfr_prec_t prec;           /* working precision reached */
  long restarts;
  adh_ball *gamma, *delta, *A0, *r, *Aplus;   /* index n */
  adh_ball tau, delta0, gamma0;
} test_table;

/* Run the engine on m for rows 0..nmax at target_bits, keeping every
   ball.  Values are taken as delivered, so the table reflects the final
   working precision only if no refinement happened after a row; the
   run uses adh_ball_get_fr at `check_bits` (0: none) to force Ziv's loop
   exactly as a consumer would. */
int test_table_compute (test_table *t, const adh_material *m, long nmax,
                        mpfr_prec_t target_bits, mpfr_prec_t check_bits);
void test_table_clear (test_table *t);

/* m from plane-strain nu (initialised here) and t its table, as
   test_table_compute with no rounding forced; 1 on success, else one
   failure naming nu, t and m cleared, and 0. */
int test_table_for_nu (test_table *t, adh_material *m, const char *nu,
                       long nmax, mpfr_prec_t target_bits);

/* The audit's view of t (pointers into it). */
void test_table_audit (adh_audit_table *a, const test_table *t);

/* Fail (naming what) unless the strings x and y are equal. */
void test_same (const char *what, const char *x, const char *y);
/* Fail (naming what) unless |x - y| <= tol |y|. */
void test_near (const char *what, double x, double y, double tol);

/* |a - b| <= 2^-bits max(|b|, tiny)? */
int test_close_rel (const mpfr_t a, const mpfr_t b, mpfr_prec_t bits);

/* Does the ball contain x, allowing extra absolute slack (>= 0)? */
int test_ball_contains (const adh_ball *b, const mpfr_t x, const mpfr_t slack);

/* Move b's midpoint by f times its radius, the radius kept: f > 1 puts
   the exact value outside the ball (to corrupt a table on purpose). */
void test_ball_nudge (adh_ball *b, double f);

/* A problem of the strip: plane-strain nu, E, h (NULL for none), R and
   the model's name; abort on a bad input (the tests' are valid). */
struct adh_strip;
struct adh_strip *test_strip (const char *nu, const char *E, const char *h,
                              const char *R, const char *model);
/* buf (ADH_STR_SIZE(digits)) = the load q (ADH_STRIP_P2, ...) at a
   (a string) to `digits` digits through the public API; its status, res
   (may be NULL) filled. */
/* $top_srcdir/tests/strip/ref/NAME open for reading; a failure counted and
   the test ended when it is not there. */
FILE *test_open_ref (const char *name);
int test_strip_load (char *buf, struct adh_strip *s, int q, const char *a,
                     int digits, void *res);
/* The inclined load P_1 = L P_2 at a (L and a strings) to `digits`
   digits through the public API: b, P1 (empty at L = 0, a ball about 0
   rounds to no digit) and P2 as strings, the status and res; a failure
   counted, with the library's message, when it does not answer. */
typedef struct
{
  char b[ADH_STR_SIZE (40)], P1[ADH_STR_SIZE (40)], P2[ADH_STR_SIZE (40)];
  int st;
  adh_strip_result res;
} test_incl;
test_incl test_inclined (struct adh_strip *s, const char *L, const char *a,
                         int digits);

#endif
