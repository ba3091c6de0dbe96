/* t-ref.c -- the library against reference values it had no part in:
   tests/strip/ref/ref_volterra.txt and ref_stress.txt, made by
   ref_volterra.py and ref_stress.py (Python and mpmath alone: a Volterra
   collocation of the incremental superposition with direct quadrature of
   the kernels, no gamma_n, delta_n, no series, no adhcoef code).
   1. G of (1.4) and of the O((a/h)^2) model at every (nu, a/h) the file
      holds (nu = -1/2 ... 1/2, a/h up to 2): the load P_2 = m a^2/(2R) G
      the library prints at D = min(20, digits - 2) digits must be the
      reference rounded to D digits, every digit;
   2. the O((a/h)^2) model's inverse at nu = 0 (the a at which the load
      is 11/10 of the load at a/h = 9/10) to 16 digits;
   3. the O((a/h)^2) model's stresses at nu = 0, a/h = 1/2: every digit
      the library says stands (at least 8 of the 10 asked) is within one
      unit of its last place of the reference. */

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

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "tests.h"
#include "adhcoef_strip.h"

#define PREC 256

/* x = the rational s ("1/3", "-1/2", "9/10", "0") */
static void
set_q (mpfr_t x, const char *s)
{
  mpq_t q;
  mpq_init (q);
  if (mpq_set_str (q, s, 10) != 0)
    {
      test_fail ("bad rational '%s' in the reference file", s);
      mpq_set_ui (q, 0, 1);
    }
  mpq_canonicalize (q);
  mpfr_set_q (x, q, MPFR_RNDN);
  mpq_clear (q);
}

/* P = (pi/(2 (1 - nu^2))) eta^2 G: E = 1, h = 1, R = 1/2, a = eta. */
static void
load_of_G (mpfr_t P, const char *nu, const char *eta, const mpfr_t G)
{
  mpfr_t n, e;
  mpfr_inits2 (PREC, n, e, (mpfr_ptr) 0);
  set_q (n, nu);
  set_q (e, eta);
  mpfr_sqr (n, n, MPFR_RNDN);
  mpfr_ui_sub (n, 1, n, MPFR_RNDN);
  mpfr_mul_2ui (n, n, 1, MPFR_RNDN);
  mpfr_const_pi (P, MPFR_RNDN);
  mpfr_div (P, P, n, MPFR_RNDN);
  mpfr_sqr (e, e, MPFR_RNDN);
  mpfr_mul (P, P, e, MPFR_RNDN);
  mpfr_mul (P, P, G, MPFR_RNDN);
  mpfr_clears (n, e, (mpfr_ptr) 0);
}

static int
check_G (const char *model, const char *nu, const char *eta,
         const char *value, int digits)
{
  int D = digits - 2 < 20 ? digits - 2 : 20, st;
  char got[ADH_STR_SIZE (40)], want[ADH_STR_SIZE (40)];
  adh_strip *s = test_strip (nu, "1", "1", "1/2", model);
  mpfr_t G, P;

  mpfr_inits2 (PREC, G, P, (mpfr_ptr) 0);
  mpfr_set_str (G, value, 10, MPFR_RNDN);
  load_of_G (P, nu, eta, G);
  mpfr_sprintf (want, "%.*Re", D - 1, P);
  st = test_strip_load (got, s, ADH_STRIP_P2, eta, D, NULL);
  if (st != ADH_OK)
    test_fail ("%s nu = %s a/h = %s: status %d (%s)", model, nu, eta, st,
               adh_message ());
  else if (strcmp (got, want) != 0)
    test_fail ("%s nu = %s a/h = %s: P2 = %s, the reference %s", model, nu,
               eta, got, want);
  mpfr_clears (G, P, (mpfr_ptr) 0);
  adh_strip_free (s);
  return st == ADH_OK;
}

/* 2. the inverse: a with P2(a) = (11/10) P2(9/10), nu = 0, O((a/h)^2) */
static void
check_inverse (const char *value, int digits)
{
  const int D = 16;
  adh_strip *s = test_strip ("0", "1", "1", "1/2", "order2");
  char p9[ADH_STR_SIZE (30)], want[ADH_STR_SIZE (30)], got[ADH_STR_SIZE (30)];
  adh_ball a;
  mpq_t P;
  mpfr_t x;
  int st;

  (void) digits;
  adh_ball_init (&a, 64);
  mpq_init (P);
  mpfr_init2 (x, PREC);
  /* the load at 9/10 to 30 digits (check 1 confirms it against the
     reference), times 11/10, as an exact rational */
  st = test_strip_load (p9, s, ADH_STRIP_P2, "9/10", 30, NULL);
  if (st == ADH_OK)
    {
      mpfr_set_str (x, p9, 10, MPFR_RNDN);
      mpfr_mul_ui (x, x, 11, MPFR_RNDN);
      mpfr_div_ui (x, x, 10, MPFR_RNDN);
      mpfr_get_q (P, x);
      st = adh_strip_solve (&a, NULL, s, ADH_STRIP_P2, P, D);
    }
  if (st != ADH_OK)
    test_fail ("order2 inverse: status %d (%s)", st, adh_message ());
  else
    {
      mpfr_set_str (x, value, 10, MPFR_RNDN);
      mpfr_sprintf (want, "%.*Re", D - 1, x);
      adh_ball_get_str (got, &a, D);
      if (strcmp (got, want) != 0)
        test_fail ("order2 inverse: a = %s, the reference %s", got, want);
    }
  mpfr_clear (x);
  mpq_clear (P);
  adh_ball_clear (&a);
  adh_strip_free (s);
}

/* 3. the stresses of ref_stress.txt's order2 block (E = 1, h = 2, R = 1,
   a = 1: scale m a/R = pi/2). */
static int
check_stresses (void)
{
  FILE *f = test_open_ref ("ref_stress.txt");
  char line[1024], xs[64], which[8], val[128];
  double u[64], ref1[64], ref2[64];
  int n = 0, ok = 0;

  while (fgets (line, sizeof line, f) && n < 64)
    {
      int dg;
      if (sscanf (line, "stress order2 nu=0 eta=1/2 E=1 h=2 R=1 a=1 x=%63s %7s %127s %d",
                  xs, which, val, &dg) != 4)
        continue;
      mpfr_t t;
      mpfr_init2 (t, 64);
      set_q (t, xs);
      double x = mpfr_get_d (t, MPFR_RNDN);
      mpfr_clear (t);
      int k;
      for (k = 0; k < n && u[k] != x; k++)
        ;
      if (k == n)
        {
          u[n] = x;
          ref1[n] = ref2[n] = NAN;
          n++;
        }
      (strcmp (which, "q1") == 0 ? ref1 : ref2)[k] = atof (val);
    }
  fclose (f);
  if (n < 5)
    {
      test_fail ("ref_stress.txt: %d order2 points, expected 9", n);
      return 0;
    }
  {
    adh_strip *s = test_strip ("0", "1", "2", "1", "order2");
    double Q1[64], Q2[64];
    int d1[64], d2[64], st;
    mpq_t a;
    mpq_init (a);
    mpq_set_ui (a, 1, 1);
    st = adh_strip_stress (Q1, Q2, d1, d2, NULL, s, a, u, n, 10);
    if (st != ADH_OK)
      test_fail ("order2 stresses: status %d (%s)", st, adh_message ());
    else
      for (int i = 0; i < n; i++)
        for (int c = 0; c < 2; c++)
          {
            double q = (c ? Q2[i] : Q1[i]) * 1.5707963267948966;
            double r = c ? ref2[i] : ref1[i];
            int d = c ? d2[i] : d1[i];
            if (r != r || r == 0)
              continue;
            ok++;
            if (d < 8)
              test_fail ("order2 q%d(%g): %d digits stand, expected 8 or more",
                         c + 1, u[i], d);
            else if (fabs (q - r) > pow (10.0, 1 - d) * fabs (r))
              test_fail ("order2 q%d(%g) = %.12g (%d digits), the reference "
                         "%.15g", c + 1, u[i], q, d, r);
          }
    if (ok < 10)
      test_fail ("order2 stresses: %d values compared, expected 15", ok);
    mpq_clear (a);
    adh_strip_free (s);
  }
  return ok;
}

int
main (void)
{
  FILE *f = test_open_ref ("ref_volterra.txt");
  char line[1024], model[16], nu[32], eta[32], val[128];
  int n = 0, dg;

  while (fgets (line, sizeof line, f))
    {
      if (sscanf (line, "%15s nu=%31s eta=%31s G %127s %d", model, nu, eta,
                  val, &dg) == 5
          && (strcmp (model, "paper") == 0 || strcmp (model, "order2") == 0))
        n += check_G (model, nu, eta, val, dg);
      else if (sscanf (line, "order2 nu=0 inverse %*s %127s %d", val, &dg) == 2)
        check_inverse (val, dg);
    }
  fclose (f);
  if (n < 15)
    test_fail ("ref_volterra.txt: %d loads confirmed, expected 18", n);
  dg = check_stresses ();
  printf ("t-ref: %d loads to every digit, the inverse, %d stresses\n", n, dg);
  return test_exit ();
}
