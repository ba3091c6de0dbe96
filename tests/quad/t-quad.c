/* t-quad.c -- the double-exponential quadrature of src/quad/quad.c.

   gamma_n, delta_n by adh_quad_gamma_delta at PREC bits are checked
   against:
   - the same at PREC + 64 bits (the returned err must bound the change);
   - delta_0 = (pi/2)/ch(pi tau/2), gamma_1 = tau delta_0,
     delta_1 = 1 - tau gamma_0, and gamma_0 by the digamma function;
   - the corrected start of the recurrence (docs/math.md) and the three-term
     recurrence for n = 2..30;
   - at tau = 0, gamma_n = 0 and delta_n = the Wallis integrals, exactly;
   - the invariant (k+1)(gamma_k gamma_{k+1} + delta_k delta_{k+1})
     = delta_0, k = 1..50 (and k = 1..199 for nmax = 200 at 400 bits).
   The generic rules are checked on closed-form integrals, and must fail
   (not return a wrong value) on an integrand that decays too slowly.

   Every tolerance is c err + 2^-(prec+120): err as returned, c = 1 + the
   sum of the absolute coefficients of the relation checked (each value
   entering it errs by at most err), and the second term for the checks'
   own arithmetic at prec + 128 bits. */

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

#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <math.h>
#include <gmp.h>
#include <mpfr.h>
#include "adhcoef_quad.h"
#include "ref-digamma.h"

#define PREC 200
#define NMAX 51
#define CPREC(tc) ((tc)->prec + 128)   /* the checks' arithmetic */

static int failures, checks;

typedef struct
{
  const char *name;
  mpfr_t tau;
  mpfr_prec_t prec;
  long nmax;
  mpfr_t *g, *d;         /* gamma_n, delta_n at prec, n <= nmax */
  mpfr_t err;
} tcase;

/* Report |lhs - rhs| > c err + 2^-(prec+120), with what reproduces it. */
static void
expect (const char *what, const tcase *tc, long n, const mpfr_t lhs,
        const mpfr_t rhs, double c)
{
  mpfr_t diff, tol, small;

  mpfr_inits2 (CPREC (tc), diff, tol, (mpfr_ptr) 0);
  mpfr_init2 (small, 53);
  checks++;
  mpfr_sub (diff, lhs, rhs, MPFR_RNDN);
  mpfr_abs (diff, diff, MPFR_RNDN);
  mpfr_mul_d (tol, tc->err, c, MPFR_RNDU);
  mpfr_set_ui_2exp (small, 1, -(CPREC (tc) - 8), MPFR_RNDN);
  mpfr_add (tol, tol, small, MPFR_RNDU);
  if (mpfr_cmp (diff, tol) > 0)
    {
      failures++;
      mpfr_printf ("FAIL %s: tau = %s = %Ra, prec = %ld, nmax = %ld, "
                   "n = %ld\n  got      %.70Rg\n  expected %.70Rg\n"
                   "  |diff| = %.5Rg > tol = %.5Rg (err = %.5Rg)\n",
                   what, tc->name, tc->tau, (long) tc->prec, tc->nmax, n,
                   lhs, rhs, diff, tol, tc->err);
    }
  mpfr_clears (diff, tol, small, (mpfr_ptr) 0);
}

static void
fail_status (const char *what, const char *name, const mpfr_t tau,
             mpfr_prec_t prec, long nmax, int ret, const mpfr_t err)
{
  failures++;
  mpfr_printf ("FAIL %s: tau = %s = %Ra, prec = %ld, nmax = %ld: status %d,"
               " err = %.5Rg\n", what, name, tau, (long) prec, nmax, ret,
               err);
}

static void
fail_generic (const char *what, mpfr_prec_t prec, int ret, const mpfr_t err)
{
  failures++;
  mpfr_printf ("FAIL %s: prec = %ld: status %d, err = %.5Rg\n", what,
               (long) prec, ret, err);
}

static mpfr_t *
vec_new (long n, mpfr_prec_t prec)
{
  mpfr_t *v = malloc ((size_t) n * sizeof (mpfr_t));
  long i;

  if (v == NULL)
    {
      printf ("out of memory\n");
      exit (1);
    }
  for (i = 0; i < n; i++)
    mpfr_init2 (v[i], prec);
  return v;
}

static void
vec_free (mpfr_t *v, long n)
{
  long i;

  for (i = 0; i < n; i++)
    mpfr_clear (v[i]);
  free (v);
}

/* The err estimate must bound the change from PREC to PREC + 64 bits. */
static void
check_higher (const tcase *tc)
{
  mpfr_prec_t hp = tc->prec + 64;
  mpfr_t *g = vec_new (tc->nmax + 1, hp), *d = vec_new (tc->nmax + 1, hp);
  mpfr_t err, sum;
  tcase hi = *tc;
  long n;
  int ret;

  mpfr_init2 (err, 53);
  ret = adh_quad_gamma_delta (g, d, tc->nmax, tc->tau, hp, err);
  if (ret != 0)
    fail_status ("adh_quad_gamma_delta at prec + 64", tc->name, tc->tau, hp,
                 tc->nmax, ret, err);
  mpfr_init2 (sum, 53);
  mpfr_add (sum, tc->err, err, MPFR_RNDU);
  mpfr_init2 (hi.err, 53);
  mpfr_set (hi.err, sum, MPFR_RNDU);
  for (n = 0; n <= tc->nmax; n++)
    {
      expect ("gamma_n at prec vs prec + 64", &hi, n, tc->g[n], g[n], 1.0);
      expect ("delta_n at prec vs prec + 64", &hi, n, tc->d[n], d[n], 1.0);
    }
  mpfr_clears (err, sum, hi.err, (mpfr_ptr) 0);
  vec_free (g, tc->nmax + 1);
  vec_free (d, tc->nmax + 1);
}

static double
absd (const mpfr_t x)
{
  return fabs (mpfr_get_d (x, MPFR_RNDA));
}

/* delta_0, gamma_1, delta_1 and gamma_0 by digamma. */
static void
check_closed (const tcase *tc)
{
  mpfr_t x, y;
  double t = absd (tc->tau);

  mpfr_inits2 (CPREC (tc), x, y, (mpfr_ptr) 0);
  mpfr_const_pi (x, MPFR_RNDN);
  mpfr_mul (y, x, tc->tau, MPFR_RNDN);
  mpfr_div_2ui (y, y, 1, MPFR_RNDN);
  mpfr_cosh (y, y, MPFR_RNDN);
  mpfr_div (x, x, y, MPFR_RNDN);
  mpfr_div_2ui (x, x, 1, MPFR_RNDN);
  expect ("delta_0 = (pi/2)/ch(pi tau/2)", tc, 0, tc->d[0], x, 1.0);

  mpfr_mul (x, tc->tau, tc->d[0], MPFR_RNDN);
  expect ("gamma_1 = tau delta_0", tc, 1, tc->g[1], x, 1.0 + t);
  mpfr_mul (x, tc->tau, tc->g[0], MPFR_RNDN);
  mpfr_ui_sub (x, 1, x, MPFR_RNDN);
  expect ("delta_1 = 1 - tau gamma_0", tc, 1, tc->d[1], x, 1.0 + t);

  if (ref_gamma0_digamma (x, tc->tau, CPREC (tc)) != 0)
    {
      failures++;
      mpfr_printf ("FAIL ref_gamma0_digamma: tau = %s = %Ra, prec = %d\n",
                   tc->name, tc->tau, (int) CPREC (tc));
    }
  else
    expect ("gamma_0 = Im[psi((1+i tau)/4) - psi((3+i tau)/4)]/2", tc, 0,
            tc->g[0], x, 1.0);
  mpfr_clears (x, y, (mpfr_ptr) 0);
}

/* The corrected start (n = 0, 1) and the recurrence for n = 2..30. */
static void
check_recurrence (const tcase *tc)
{
  mpfr_t x, a, b, t2;
  double c;
  long n;
  int k;

  mpfr_inits2 (CPREC (tc), x, a, b, t2, (mpfr_ptr) 0);
  mpfr_sqr (t2, tc->tau, MPFR_RNDN);

  mpfr_ui_sub (a, 1, t2, MPFR_RNDN);
  mpfr_div_2ui (a, a, 1, MPFR_RNDN);                 /* (1 - tau^2)/2 */
  c = 1.0 + absd (a);
  mpfr_mul (x, a, tc->g[0], MPFR_RNDN);
  mpfr_div_2ui (b, tc->tau, 1, MPFR_RNDN);
  mpfr_add (x, x, b, MPFR_RNDN);
  expect ("gamma_2 = (1-tau^2)/2 gamma_0 + tau/2", tc, 2, tc->g[2], x, c);
  mpfr_mul (x, a, tc->d[0], MPFR_RNDN);
  expect ("delta_2 = (1-tau^2)/2 delta_0", tc, 2, tc->d[2], x, c);

  mpfr_ui_sub (a, 5, t2, MPFR_RNDN);
  mpfr_div_ui (a, a, 6, MPFR_RNDN);                  /* (5 - tau^2)/6 */
  c = 1.0 + absd (a);
  mpfr_mul (x, a, tc->g[1], MPFR_RNDN);
  expect ("gamma_3 = (5-tau^2)/6 gamma_1", tc, 3, tc->g[3], x, c);
  mpfr_mul (x, a, tc->d[1], MPFR_RNDN);
  mpfr_set_ui (b, 1, MPFR_RNDN);
  mpfr_div_ui (b, b, 6, MPFR_RNDN);
  mpfr_sub (x, x, b, MPFR_RNDN);
  expect ("delta_3 = (5-tau^2)/6 delta_1 - 1/6", tc, 3, tc->d[3], x, c);

  for (n = 2; n <= 30; n++)
    {
      /* a = ((n+1)^2 + n^2 - tau^2)/((n+1)(n+2)), b = (n-1)n/((n+1)(n+2)) */
      mpfr_set_si (a, (n + 1) * (n + 1) + n * n, MPFR_RNDN);
      mpfr_sub (a, a, t2, MPFR_RNDN);
      mpfr_div_si (a, a, (n + 1) * (n + 2), MPFR_RNDN);
      mpfr_set_si (b, (n - 1) * n, MPFR_RNDN);
      mpfr_div_si (b, b, (n + 1) * (n + 2), MPFR_RNDN);
      c = 1.0 + absd (a) + absd (b);
      for (k = 0; k < 2; k++)
        {
          mpfr_t *X = k == 0 ? tc->g : tc->d;
          mpfr_mul (x, a, X[n], MPFR_RNDN);
          mpfr_fms (x, b, X[n - 2], x, MPFR_RNDN);
          mpfr_neg (x, x, MPFR_RNDN);
          expect (k == 0 ? "gamma_{n+2} by the recurrence"
                  : "delta_{n+2} by the recurrence", tc, n + 2, X[n + 2], x,
                  c);
        }
    }
  mpfr_clears (x, a, b, t2, (mpfr_ptr) 0);
}

/* (k+1)(gamma_k gamma_{k+1} + delta_k delta_{k+1}) = delta_0, k < kmax. */
static void
check_invariant (const tcase *tc, long kmax)
{
  mpfr_t x, y;
  double c;
  long k;

  mpfr_inits2 (CPREC (tc), x, y, (mpfr_ptr) 0);
  for (k = 1; k < kmax; k++)
    {
      mpfr_mul (x, tc->g[k], tc->g[k + 1], MPFR_RNDN);
      mpfr_fma (x, tc->d[k], tc->d[k + 1], x, MPFR_RNDN);
      mpfr_mul_si (x, x, k + 1, MPFR_RNDN);
      c = 1.0 + (double) (k + 1) * (absd (tc->g[k]) + absd (tc->g[k + 1])
                                    + absd (tc->d[k]) + absd (tc->d[k + 1]));
      expect ("(k+1)(g_k g_k+1 + d_k d_k+1) = delta_0", tc, k, x, tc->d[0],
              c);
    }
  mpfr_clears (x, y, (mpfr_ptr) 0);
}

/* tau = 0: gamma_n = 0, delta_n = int_0^1 t^n / sqrt(1-t^2) dt =
   (n-1)!!/n!! times pi/2 for even n; w[n % 2] runs over one parity. */
static void
check_wallis (const tcase *tc)
{
  mpq_t w[2];
  mpfr_t x, pi2, zero;
  long n;

  mpq_inits (w[0], w[1], (mpq_ptr) 0);
  mpq_set_ui (w[0], 1, 1);
  mpq_set_ui (w[1], 1, 1);
  mpfr_inits2 (CPREC (tc), x, pi2, zero, (mpfr_ptr) 0);
  mpfr_set_zero (zero, 1);
  mpfr_const_pi (pi2, MPFR_RNDN);
  mpfr_div_2ui (pi2, pi2, 1, MPFR_RNDN);
  for (n = 0; n <= tc->nmax; n++)
    {
      mpq_ptr v = w[n % 2];
      if (n >= 2)
        {
          mpz_mul_ui (mpq_numref (v), mpq_numref (v), (unsigned long) n - 1);
          mpz_mul_ui (mpq_denref (v), mpq_denref (v), (unsigned long) n);
          mpq_canonicalize (v);
        }
      mpfr_set_q (x, v, MPFR_RNDN);
      if (n % 2 == 0)
        mpfr_mul (x, x, pi2, MPFR_RNDN);
      expect ("tau = 0: delta_n = Wallis integral", tc, n, tc->d[n], x, 1.0);
      expect ("tau = 0: gamma_n = 0", tc, n, tc->g[n], zero, 1.0);
    }
  mpfr_clears (x, pi2, zero, (mpfr_ptr) 0);
  mpq_clears (w[0], w[1], (mpq_ptr) 0);
}

/* Everything for one tau at (prec, nmax); the identities that need
   n <= 32 only when nmax allows. */
static void
check_tau (const char *name, const mpfr_t tau, mpfr_prec_t prec, long nmax)
{
  tcase tc;
  int ret;

  tc.name = name;
  tc.prec = prec;
  tc.nmax = nmax;
  mpfr_init2 (tc.tau, mpfr_get_prec (tau));
  mpfr_set (tc.tau, tau, MPFR_RNDN);
  tc.g = vec_new (nmax + 1, prec);
  tc.d = vec_new (nmax + 1, prec);
  mpfr_init2 (tc.err, 53);
  ret = adh_quad_gamma_delta (tc.g, tc.d, nmax, tau, prec, tc.err);
  /* err <= 2^-prec, plus half an ulp of a value below 2 */
  if (ret != 0 || mpfr_cmp_ui_2exp (tc.err, 1, -(prec - 1)) > 0)
    fail_status ("adh_quad_gamma_delta", name, tau, prec, nmax, ret, tc.err);
  else
    {
      check_higher (&tc);
      check_closed (&tc);
      if (nmax >= 32)
        check_recurrence (&tc);
      check_invariant (&tc, nmax);
      if (mpfr_zero_p (tau))
        check_wallis (&tc);
    }
  vec_free (tc.g, nmax + 1);
  vec_free (tc.d, nmax + 1);
  mpfr_clears (tc.tau, tc.err, (mpfr_ptr) 0);
}

/* The generic rules.  Each integrand is a vector of closed-form cases. */

static int
fn_halfline (mpfr_t *f, const mpfr_t s, void *ctx)
{
  (void) ctx;
  mpfr_neg (f[0], s, MPFR_RNDN);
  mpfr_exp (f[0], f[0], MPFR_RNDN);               /* e^-s -> 1 */
  mpfr_cos (f[1], s, MPFR_RNDN);
  mpfr_mul (f[1], f[1], f[0], MPFR_RNDN);         /* e^-s cos s -> 1/2 */
  mpfr_sech (f[2], s, MPFR_RNDN);
  mpfr_sqr (f[2], f[2], MPFR_RNDN);               /* sech^2 s -> 1 */
  return 0;
}

static int
fn_slow (mpfr_t *f, const mpfr_t s, void *ctx)
{
  (void) ctx;
  mpfr_div_2ui (f[0], s, 2, MPFR_RNDN);
  mpfr_neg (f[0], f[0], MPFR_RNDN);
  mpfr_exp (f[0], f[0], MPFR_RNDN);               /* e^(-s/4) */
  return 0;
}

static int
fn_abort (mpfr_t *f, const mpfr_t s, void *ctx)
{
  (void) f;
  (void) ctx;
  return mpfr_cmp_ui (s, 1) > 0 ? 42 : 0;
}

/* ctx: the number of components to fill (1/s is bounded on [1,3] only). */
static int
fn_finite (mpfr_t *f, const mpfr_t s, void *ctx)
{
  size_t m = *(const size_t *) ctx;

  mpfr_sqr (f[0], s, MPFR_RNDN);
  mpfr_add_ui (f[0], f[0], 1, MPFR_RNDN);
  mpfr_ui_div (f[0], 4, f[0], MPFR_RNDN);         /* 4/(1+s^2) */
  mpfr_log1p (f[1], s, MPFR_RNDN);
  mpfr_div (f[1], f[1], s, MPFR_RNDN);            /* ln(1+s)/s */
  mpfr_sqrt (f[2], s, MPFR_RNDN);                 /* sqrt s */
  if (m > 3)
    mpfr_ui_div (f[3], 1, s, MPFR_RNDN);          /* 1/s */
  return 0;
}

/* result[j] against exact[j] within err. */
static void
expect_vec (const char *what, mpfr_prec_t prec, const char *range,
            mpfr_t *result, mpfr_t *exact, size_t m, const mpfr_t err)
{
  tcase tc;
  size_t j;

  tc.name = range;
  tc.prec = prec;
  tc.nmax = 0;
  mpfr_init2 (tc.tau, 2);
  mpfr_set_zero (tc.tau, 1);
  mpfr_init2 (tc.err, 53);
  mpfr_set (tc.err, err, MPFR_RNDU);
  for (j = 0; j < m; j++)
    expect (what, &tc, (long) j, result[j], exact[j], 1.0);
  mpfr_clears (tc.tau, tc.err, (mpfr_ptr) 0);
}

static void
check_generic (mpfr_prec_t prec)
{
  mpfr_t *r = vec_new (4, prec + 16), *x = vec_new (4, prec + 128);
  mpfr_t err, a, b, c;
  size_t three = 3, four = 4;
  int ret;

  mpfr_init2 (err, 53);
  mpfr_inits2 (prec + 128, a, b, c, (mpfr_ptr) 0);

  ret = adh_quad_halfline (r, err, 3, fn_halfline, NULL, prec);
  if (ret != 0 || mpfr_cmp_ui_2exp (err, 1, -(prec - 1)) > 0)
    fail_generic ("adh_quad_halfline", prec, ret, err);
  mpfr_set_ui (x[0], 1, MPFR_RNDN);
  mpfr_set_ui_2exp (x[1], 1, -1, MPFR_RNDN);
  mpfr_set_ui (x[2], 1, MPFR_RNDN);
  expect_vec ("halfline: e^-s, e^-s cos s, sech^2 s (index j)", prec,
              "[0,oo)", r, x, 3, err);

  ret = adh_quad_halfline (r, err, 1, fn_slow, NULL, prec);
  if (ret == 0)
    fail_generic ("adh_quad_halfline must refuse e^(-s/4)", prec, ret, err);
  ret = adh_quad_halfline (r, err, 1, fn_abort, NULL, prec);
  if (ret != 42)
    fail_generic ("adh_quad_halfline must pass fn's status on", prec, ret,
                  err);

  mpfr_set_ui (a, 0, MPFR_RNDN);
  mpfr_set_ui (b, 1, MPFR_RNDN);
  ret = adh_quad_finite (r, err, 3, fn_finite, &three, a, b, prec);
  if (ret != 0 || mpfr_cmp_ui_2exp (err, 1, -(prec - 1)) > 0)
    fail_generic ("adh_quad_finite on [0,1]", prec, ret, err);
  mpfr_const_pi (x[0], MPFR_RNDN);
  mpfr_sqr (x[1], x[0], MPFR_RNDN);
  mpfr_div_ui (x[1], x[1], 12, MPFR_RNDN);
  mpfr_set_ui (x[2], 2, MPFR_RNDN);
  mpfr_div_ui (x[2], x[2], 3, MPFR_RNDN);
  expect_vec ("finite: 4/(1+s^2), ln(1+s)/s, sqrt s (index j)", prec,
              "[0,1]", r, x, 3, err);

  /* reversed: -pi, -pi^2/12, -2/3 */
  ret = adh_quad_finite (r, err, 3, fn_finite, &three, b, a, prec);
  if (ret != 0 || mpfr_cmp_ui_2exp (err, 1, -(prec - 1)) > 0)
    fail_generic ("adh_quad_finite on [1,0]", prec, ret, err);
  mpfr_neg (x[0], x[0], MPFR_RNDN);
  mpfr_neg (x[1], x[1], MPFR_RNDN);
  mpfr_neg (x[2], x[2], MPFR_RNDN);
  expect_vec ("finite, reversed (index j)", prec, "[1,0]", r, x, 3, err);

  mpfr_set_ui (a, 1, MPFR_RNDN);
  mpfr_set_ui (b, 3, MPFR_RNDN);
  ret = adh_quad_finite (r, err, 4, fn_finite, &four, a, b, prec);
  if (ret != 0 || mpfr_cmp_ui_2exp (err, 1, -(prec - 1)) > 0)
    fail_generic ("adh_quad_finite on [1,3]", prec, ret, err);
  mpfr_set_ui (c, 3, MPFR_RNDN);
  mpfr_log (x[3], c, MPFR_RNDN);
  expect_vec ("finite: int_1^3 ds/s = ln 3 (index 3)", prec, "[1,3]",
              r + 3, x + 3, 1, err);

  mpfr_clears (err, a, b, c, (mpfr_ptr) 0);
  vec_free (r, 4);
  vec_free (x, 4);
}

/* The nodes kept between calls: a second call at the same interval and
   precision (its nodes taken from the first's), a call after nine others
   (its list replaced, made anew) and calls in two threads at once all
   give the first call's values and error, bit for bit. */
typedef struct
{
  unsigned a, b;
  mpfr_prec_t prec;
  mpfr_t r[3], e;
  int st;
} shared_case;

static void
shared_run (shared_case *c)
{
  mpfr_t a, b;
  size_t three = 3;
  mpfr_inits2 (16, a, b, (mpfr_ptr) 0);
  mpfr_set_ui (a, c->a, MPFR_RNDN);
  mpfr_set_ui (b, c->b, MPFR_RNDN);
  c->st = adh_quad_finite (c->r, c->e, 3, fn_finite, &three, a, b, c->prec);
  mpfr_clears (a, b, (mpfr_ptr) 0);
}

static void
shared_init (shared_case *c, unsigned a, unsigned b, mpfr_prec_t prec)
{
  c->a = a, c->b = b, c->prec = prec;
  for (int j = 0; j < 3; j++)
    mpfr_init2 (c->r[j], prec);
  mpfr_init2 (c->e, 53);
}

static void
shared_clear (shared_case *c)
{
  for (int j = 0; j < 3; j++)
    mpfr_clear (c->r[j]);
  mpfr_clear (c->e);
}

static void
shared_same (const char *what, const shared_case *x, const shared_case *y)
{
  checks++;
  if (x->st != y->st || !mpfr_equal_p (x->e, y->e)
      || !mpfr_equal_p (x->r[0], y->r[0]) || !mpfr_equal_p (x->r[1], y->r[1])
      || !mpfr_equal_p (x->r[2], y->r[2]))
    {
      printf ("FAIL: kept nodes: %s ([%u,%u] at %ld bits) differs from the "
              "first call\n", what, x->a, x->b, (long) x->prec);
      failures++;
    }
}

static void *
shared_thread (void *c)
{
  shared_run ((shared_case *) c);
  mpfr_free_cache ();                   /* MPFR's per-thread constants */
  return NULL;
}

static void
check_shared (void)
{
  shared_case first, again, other, late, t[2];
  pthread_t th[2];
  int made[2];
  /* a precision no other check uses: the first call makes its nodes */
  shared_init (&first, 0, 1, 137);
  shared_init (&again, 0, 1, 137);
  shared_init (&late, 0, 1, 137);
  shared_run (&first);
  shared_run (&again);
  shared_same ("the second call", &again, &first);
  for (int k = 0; k < 9; k++)
    {
      shared_init (&other, 1, 3, 140 + k);
      shared_run (&other);
      shared_clear (&other);
    }
  shared_run (&late);
  shared_same ("a call after nine others", &late, &first);
  for (int k = 0; k < 2; k++)
    shared_init (&t[k], 0, 1, 137);
  for (int k = 0; k < 2; k++)
    made[k] = pthread_create (&th[k], NULL, shared_thread, &t[k]) == 0;
  for (int k = 0; k < 2; k++)
    if (made[k])
      pthread_join (th[k], NULL);
    else
      shared_run (&t[k]);             /* no thread: the check still runs */
  for (int k = 0; k < 2; k++)
    shared_same ("a call in a thread", &t[k], &first);
  shared_clear (&first);
  shared_clear (&again);
  shared_clear (&late);
  for (int k = 0; k < 2; k++)
    shared_clear (&t[k]);
}

int
main (void)
{
  /* tau = 0, ln(1.8)/pi, ln(3)/pi, ln(5)/pi (kappa = 1.8, 3, 5) and 2.5,
     each rounded once to PREC + 64 bits and then taken as exact. */
  static const char *const names[] = { "0", "ln(1.8)/pi", "ln(3)/pi",
                                       "ln(5)/pi", "2.5" };
  static const char *const kappas[] = { "1", "1.8", "3", "5", NULL };
  mpfr_t tau, pi;
  int i;

  mpfr_inits2 (PREC + 64, tau, pi, (mpfr_ptr) 0);
  mpfr_const_pi (pi, MPFR_RNDN);
  for (i = 0; i < 5; i++)
    {
      if (kappas[i] != NULL)
        {
          mpfr_set_str (tau, kappas[i], 10, MPFR_RNDN);
          mpfr_log (tau, tau, MPFR_RNDN);
          mpfr_div (tau, tau, pi, MPFR_RNDN);
        }
      else
        mpfr_set_str (tau, names[i], 10, MPFR_RNDN);
      check_tau (names[i], tau, PREC, NMAX);
    }
  /* The performance case of adhcoef_quad.h at a physical tau. */
  mpfr_set_ui (tau, 3, MPFR_RNDN);
  mpfr_log (tau, tau, MPFR_RNDN);
  mpfr_div (tau, tau, pi, MPFR_RNDN);
  check_tau ("ln(3)/pi", tau, 400, 200);

  check_generic (53);
  check_generic (PREC);
  check_shared ();
  check_generic (500);

  mpfr_clears (tau, pi, (mpfr_ptr) 0);
  mpfr_free_cache ();
  printf ("t-quad: %d comparisons, %d failure(s)\n", checks, failures);
  return failures ? 1 : 0;
}
