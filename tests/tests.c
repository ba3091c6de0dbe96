/* tests.c -- helpers shared by the test programs. */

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
#include <stdarg.h>
#include <string.h>
#include "tests.h"
#include "adhcoef_strip.h"

const char *const test_nus[] = { "-1/2", "0", "1/4", "3/10", "1/3",
                                 "49/100", "1/2" };
const int test_nnus = 7;

static int failures;

void
test_fail (const char *fmt, ...)
{
  va_list ap;
  fputs ("FAIL ", stdout);
  va_start (ap, fmt);
  vprintf (fmt, ap);
  va_end (ap);
  fputc ('\n', stdout);
  failures++;
}

int
test_failures (void)
{
  return failures;
}

int
test_exit (void)
{
  mpfr_free_cache ();
  if (failures)
    printf ("%d failure(s)\n", failures);
  return failures ? 1 : 0;
}

void
test_material_nu (adh_material *m, const char *nu)
{
  if (adh_material_set_nu (m, nu, ADH_PLANE_STRAIN) != ADH_OK)
    {
      printf ("bad test material nu = %s\n", nu);
      exit (1);
    }
}


typedef struct
{
  test_table *t;
  mpfr_prec_t check_bits;
} table_ctx;

static void
ball_store (adh_ball *dst, const adh_ball *src)
{
  if (mpfr_get_prec (dst->mid) != mpfr_get_prec (src->mid))
    mpfr_set_prec (dst->mid, mpfr_get_prec (src->mid));
  mpfr_set (dst->mid, src->mid, MPFR_RNDN);
  dst->rad = src->rad;
  dst->rad_exp = src->rad_exp;
}

static int
check_ball (const adh_ball *b, mpfr_prec_t bits)
{
  mpfr_t x;
  int st;
  mpfr_init2 (x, bits);
  st = adh_ball_get_fr (x, NULL, b, MPFR_RNDN);
  mpfr_clear (x);
  return st;
}

static int
table_row (void *ctx, const adh_row *row)
{
  table_ctx *c = (table_ctx *) ctx;
  test_table *t = c->t;
  long n = row->n;

  if (c->check_bits)
    {
      int st = check_ball (&row->gamma, c->check_bits);
      st = st ? st : check_ball (&row->delta, c->check_bits);
      if (!st && row->has_A0)
        st = check_ball (&row->A0, c->check_bits);
      if (!st && row->has_rk)
        st = check_ball (&row->r, c->check_bits);
      if (!st && row->has_rk)
        st = check_ball (&row->Aplus, c->check_bits);
      if (st)
        return st;
    }
  if (n == 0)
    {
      ball_store (&t->tau, row->tau);
      ball_store (&t->delta0, row->delta0);
      ball_store (&t->gamma0, row->gamma0);
    }
  ball_store (&t->gamma[n], &row->gamma);
  ball_store (&t->delta[n], &row->delta);
  if (row->has_A0)
    ball_store (&t->A0[n], &row->A0);
  if (row->has_rk)
    {
      ball_store (&t->r[n], &row->r);
      ball_store (&t->Aplus[n], &row->Aplus);
    }
  t->prec = mpfr_get_prec (row->gamma.mid);
  return ADH_OK;
}

static adh_ball *
balls_new (long n)
{
  adh_ball *b = (adh_ball *) calloc ((size_t) n + 2, sizeof *b);
  for (long i = 0; i < n + 2; i++)
    {
      mpfr_init2 (b[i].mid, 2);
      mpfr_set_nan (b[i].mid);
    }
  return b;
}

static void
balls_free (adh_ball *b, long n)
{
  for (long i = 0; i < n + 2; i++)
    mpfr_clear (b[i].mid);
  free (b);
}

int
test_table_compute (test_table *t, const adh_material *m, long nmax,
                    mpfr_prec_t target_bits, mpfr_prec_t check_bits)
{
  table_ctx c;
  t->nmax = nmax;
  t->gamma = balls_new (nmax);
  t->delta = balls_new (nmax);
  t->A0 = balls_new (nmax);
  t->r = balls_new (nmax);
  t->Aplus = balls_new (nmax);
  mpfr_init2 (t->tau.mid, 2);
  mpfr_init2 (t->delta0.mid, 2);
  mpfr_init2 (t->gamma0.mid, 2);
  c.t = t;
  c.check_bits = check_bits;
  return adh_run (m, nmax, target_bits, table_row, &c);
}

int
test_table_for_nu (test_table *t, adh_material *m, const char *nu, long nmax,
                   mpfr_prec_t target_bits)
{
  adh_material_init (m);
  test_material_nu (m, nu);
  if (test_table_compute (t, m, nmax, target_bits, 0) == ADH_OK)
    return 1;
  test_fail ("nu = %s: engine failed", nu);
  test_table_clear (t);
  adh_material_clear (m);
  return 0;
}

void
test_table_clear (test_table *t)
{
  balls_free (t->gamma, t->nmax);
  balls_free (t->delta, t->nmax);
  balls_free (t->A0, t->nmax);
  balls_free (t->r, t->nmax);
  balls_free (t->Aplus, t->nmax);
  mpfr_clears (t->tau.mid, t->delta0.mid, t->gamma0.mid, NULL);
}

void
test_table_audit (adh_audit_table *a, const test_table *t)
{
  a->nmax = t->nmax;
  a->gamma = t->gamma;
  a->delta = t->delta;
  a->A0 = t->A0;
  a->r = t->r;
  a->Aplus = t->Aplus;
  a->tau = &t->tau;
  a->delta0 = &t->delta0;
}

int
test_close_rel (const mpfr_t a, const mpfr_t b, mpfr_prec_t bits)
{
  mpfr_t d, s;
  int ok;
  mpfr_inits2 (64, d, s, NULL);
  mpfr_sub (d, a, b, MPFR_RNDA);
  mpfr_abs (d, d, MPFR_RNDN);
  mpfr_abs (s, b, MPFR_RNDN);
  mpfr_div_2si (s, s, bits, MPFR_RNDN);
  ok = mpfr_lessequal_p (d, s);
  mpfr_clears (d, s, NULL);
  return ok;
}

int
test_ball_contains (const adh_ball *b, const mpfr_t x, const mpfr_t slack)
{
  mpfr_t d, r;
  int ok;
  mpfr_inits2 (64, d, r, NULL);
  mpfr_sub (d, b->mid, x, MPFR_RNDA);
  mpfr_abs (d, d, MPFR_RNDN);
  adh_ball_get_rad (r, b);
  mpfr_add (r, r, slack, MPFR_RNDU);
  ok = mpfr_lessequal_p (d, r);
  mpfr_clears (d, r, NULL);
  return ok;
}

void
test_ball_nudge (adh_ball *b, double f)
{
  mpfr_t r;
  mpfr_init2 (r, 64);
  adh_ball_get_rad (r, b);
  mpfr_mul_d (r, r, f, MPFR_RNDN);
  mpfr_add (b->mid, b->mid, r, MPFR_RNDN);
  mpfr_clear (r);
}

struct adh_strip *
test_strip (const char *nu, const char *E, const char *h, const char *R,
            const char *model)
{
  adh_strip *s;
  if (adh_strip_new (&s) != ADH_OK || adh_strip_set (s, "nu", nu) != ADH_OK
      || adh_strip_set (s, "E", E) != ADH_OK
      || (h && adh_strip_set (s, "h", h) != ADH_OK)
      || adh_strip_set (s, "R", R) != ADH_OK
      || adh_strip_set (s, "model", model) != ADH_OK)
    {
      fprintf (stderr, "test_strip: %s\n", adh_message ());
      abort ();
    }
  return s;
}

int
test_strip_load (char *buf, struct adh_strip *s, int q, const char *a,
                 int digits, void *res)
{
  adh_ball b;
  mpq_t x;
  int st;
  adh_ball_init (&b, 64);
  mpq_init (x);
  if (adh_parse_rational (x, a) != ADH_OK)
    abort ();
  st = adh_strip_load (&b, (adh_strip_result *) res, s, (adh_strip_quantity) q,
                       x, digits);
  buf[0] = '\0';
  if (st == ADH_OK && adh_ball_get_str (buf, &b, digits) != ADH_OK)
    st = ADH_EROUND;
  adh_ball_clear (&b);
  mpq_clear (x);
  return st;
}

FILE *
test_open_ref (const char *name)
{
  const char *top = getenv ("top_srcdir");
  char path[4096];
  FILE *f;
  snprintf (path, sizeof path, "%s/tests/strip/ref/%s", top ? top : ".", name);
  if ((f = fopen (path, "r")) == NULL)
    {
      test_fail ("cannot read %s", path);
      exit (test_exit ());
    }
  return f;
}

void
test_same (const char *what, const char *x, const char *y)
{
  if (strcmp (x, y) != 0)
    test_fail ("%s: %s != %s", what, x, y);
}

void
test_near (const char *what, double x, double y, double tol)
{
  if (!(fabs (x - y) <= tol * fabs (y)))
    test_fail ("%s: %.17g, expected %.17g (tol %g)", what, x, y, tol);
}

test_incl
test_inclined (adh_strip *s, const char *L, const char *a, int digits)
{
  test_incl r;
  adh_ball b, P1, P2;
  mpq_t qL, qa;
  mpq_inits (qL, qa, (mpq_ptr) 0);
  if (adh_parse_rational (qL, L) != ADH_OK
      || adh_parse_rational (qa, a) != ADH_OK)
    abort ();
  adh_ball_init (&b, 64);
  adh_ball_init (&P1, 64);
  adh_ball_init (&P2, 64);
  memset (&r.res, 0, sizeof r.res);
  r.st = adh_strip_inclined (&b, &P1, &P2, &r.res, s, qL, qa, digits);
  r.b[0] = r.P1[0] = r.P2[0] = '\0';
  if (r.st == ADH_OK)
    {
      adh_ball_get_str (r.b, &b, digits);
      adh_ball_get_str (r.P2, &P2, digits);
      if (mpq_sgn (qL))
        adh_ball_get_str (r.P1, &P1, digits);
    }
  else
    test_fail ("inclined L = %s a = %s: %s", L, a, adh_message ());
  adh_ball_clear (&b);
  adh_ball_clear (&P1);
  adh_ball_clear (&P2);
  mpq_clears (qL, qa, (mpq_ptr) 0);
  return r;
}
