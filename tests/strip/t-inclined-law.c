/* t-inclined-law.c -- the inclined load under a general loading law
   P_1 = N(P_2) (adh_strip_inclined_law), against what its routes do not
   use:

   1. a linear law N = L P_2 gives the digits of proportional loading
      (adh_strip_inclined: the half-plane's closed form in 2F1 and its
      final state; (1.4)'s collocations with the constant slope), on the
      half-plane (solved now by the collocations at mu a = 0), on (1.4),
      and at tau = 0, where the law drops out of b and P_2;
   2. a quadratic law N = L P + c P^2 against an independent mpmath
      solution (tests/strip/ref/ref_inclined_law.py, its table beside it),
      half-plane and (1.4); the O((a/h)^2) model's (linear: as 1., and
      quadratic: P1 = N(P2), its difference from (1.4)'s as the
      proportional load's);
   3. the refusals, each with its status and one message: N(0) != 0,
      |N'| beyond the limit at P_2 = 0 and further along the path, the
      law's own failure (its status returned), a NaN, no law. */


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

#define D 12     /* the digits compared with mpmath: the suite's time */

/* N = L P + c P^2 + n0, failing (status fail) or NaN beyond P = cut. */
typedef struct
{
  mpq_t L, c, n0;
  double cut;
  int fail, nan;
} quad;

static int
law (mpfr_t N, mpfr_t dN, const mpfr_t P, void *data)
{
  quad *q = data;
  mpfr_t t;
  if (q->cut >= 0 && mpfr_cmp_d (P, q->cut) > 0)
    {
      if (q->fail)
        return q->fail;
      if (q->nan)
        {
          mpfr_set_nan (N);
          mpfr_set_nan (dN);
          return 0;
        }
    }
  mpfr_init2 (t, mpfr_get_prec (N) + 16);
  mpfr_mul_q (t, P, q->c, MPFR_RNDN);
  mpfr_add_q (t, t, q->L, MPFR_RNDN);
  mpfr_mul (t, t, P, MPFR_RNDN);
  mpfr_add_q (N, t, q->n0, MPFR_RNDN);
  mpfr_mul_q (t, P, q->c, MPFR_RNDN);
  mpfr_mul_2ui (t, t, 1, MPFR_RNDN);
  mpfr_add_q (dN, t, q->L, MPFR_RNDN);
  mpfr_clear (t);
  return 0;
}

static void
quad_init (quad *q, const char *L, const char *c)
{
  mpq_inits (q->L, q->c, q->n0, (mpq_ptr) 0);
  adh_parse_rational (q->L, L);
  adh_parse_rational (q->c, c);
  q->cut = -1;
  q->fail = q->nan = 0;
}

static void
quad_clear (quad *q)
{
  mpq_clears (q->L, q->c, q->n0, (mpq_ptr) 0);
}

typedef struct
{
  char b[ADH_STR_SIZE (40)], P1[ADH_STR_SIZE (40)], P2[ADH_STR_SIZE (40)];
  int st, basis;
} incl;

/* The law's result (q non-NULL) or the proportional one at q's L. */
static incl
inclined (adh_strip *s, quad *q, const char *L, const char *a, int digits,
          int law_call)
{
  incl r;
  adh_ball b, P1, P2;
  adh_strip_result res;
  mpq_t qL, qa;
  mpq_inits (qL, qa, (mpq_ptr) 0);
  adh_parse_rational (qL, L);
  adh_parse_rational (qa, a);
  adh_ball_init (&b, 64);
  adh_ball_init (&P1, 64);
  adh_ball_init (&P2, 64);
  r.st = law_call
    ? adh_strip_inclined_law (&b, &P1, &P2, &res, s, law, q, qa, digits)
    : adh_strip_inclined (&b, &P1, &P2, &res, s, qL, qa, digits);
  r.basis = res.basis;
  r.b[0] = r.P1[0] = r.P2[0] = '\0';
  if (r.st == ADH_OK)
    {
      adh_ball_get_str (r.b, &b, digits);
      adh_ball_get_str (r.P2, &P2, digits);
      adh_ball_get_str (r.P1, &P1, digits);
    }
  adh_ball_clear (&b);
  adh_ball_clear (&P1);
  adh_ball_clear (&P2);
  mpq_clears (qL, qa, (mpq_ptr) 0);
  return r;
}

/* 1. linear laws. */
static void
check_linear (void)
{
  static const struct
  {
    const char *nu, *model, *L;
    int digits;
  } c[] = {
    { "1/3", "halfplane", "3/10", 14 }, { "1/3", "halfplane", "-1/10", 14 },
    { "1/3", "paper", "-3/10", 10 }, { "1/2", "halfplane", "1/5", 20 },
    { "1/3", "order2", "3/10", 10 }
  };
  for (size_t k = 0; k < sizeof c / sizeof c[0]; k++)
    {
      adh_strip *s = test_strip (c[k].nu, "1", "10", "1", c[k].model);
      quad q;
      incl x, y;
      quad_init (&q, c[k].L, "0");
      x = inclined (s, &q, c[k].L, "1", c[k].digits, 1);
      y = inclined (s, &q, c[k].L, "1", c[k].digits, 0);
      if (x.st != ADH_OK || y.st != ADH_OK)
        test_fail ("linear law nu = %s %s L = %s: %d %d: %s", c[k].nu,
                   c[k].model, c[k].L, x.st, y.st, adh_message ());
      test_same ("linear law: b", x.b, y.b);
      test_same ("linear law: P1", x.P1, y.P1);
      test_same ("linear law: P2", x.P2, y.P2);
      if (x.basis != (!strcmp (c[k].model, "order2")
                      ? ADH_STRIP_DISCRETISATIONS
                      : strcmp (c[k].nu, "1/2") ? ADH_STRIP_ROUTES
                      : ADH_STRIP_PROOF))
        test_fail ("linear law nu = %s %s: basis %d", c[k].nu, c[k].model,
                   x.basis);
      quad_clear (&q);
      adh_strip_free (s);
    }
}

/* The reference's value of key (its decimal string, NULL if absent)
   and its digits in *d. */
static char *
ref_value (char *buf, size_t n, const char *key, int *d)
{
  FILE *f = test_open_ref ("ref_inclined_law.txt");
  char line[512];
  size_t k = strlen (key);
  char *v = NULL;
  *d = 0;
  while (fgets (line, sizeof line, f))
    if (strncmp (line, key, k) == 0 && line[k] == ' ')
      {
        char fmt[32];
        snprintf (fmt, sizeof fmt, "%%%zus %%d", n - 1);
        if (sscanf (line + k, fmt, buf, d) == 2)
          v = buf;
        break;
      }
  fclose (f);
  if (v == NULL)
    test_fail ("ref_inclined_law.txt: no '%s'", key);
  return v;
}

/* got (D digits) is the reference rounded to D digits: every digit
   (the reference carries at least D + 2). */
static void
near_ref (const char *key, const char *got)
{
  char v[128], r[ADH_STR_SIZE (D)];
  int d;
  mpfr_t x;
  if (ref_value (v, sizeof v, key, &d) == NULL)
    return;
  if (d < D + 2)
    {
      test_fail ("%s: the reference has %d digits, fewer than %d", key, d,
                 D + 2);
      return;
    }
  mpfr_init2 (x, 256);
  mpfr_set_str (x, v, 10, MPFR_RNDN);
  mpfr_snprintf (r, sizeof r, "%.*Re", D - 1, x);
  mpfr_clear (x);
  test_same (key, got, r);
}

/* 2. quadratic laws against mpmath. */
static void
check_quadratic (void)
{
  static const struct
  {
    const char *model, *eta, *L, *c;
  } c[] = {
    { "halfplane", "hp", "1/10", "1/20" }, { "paper", "1/10", "-1/10", "-1/20" }
  };
  for (size_t k = 0; k < sizeof c / sizeof c[0]; k++)
    {
      adh_strip *s = test_strip ("1/3", "1", "10", "1", c[k].model);
      quad q;
      incl x;
      char key[128], kb[160];
      quad_init (&q, c[k].L, c[k].c);
      x = inclined (s, &q, c[k].L, "1", D, 1);
      if (x.st != ADH_OK)
        test_fail ("quadratic law %s: %s", c[k].model, adh_message ());
      else
        {
          snprintf (key, sizeof key, "law nu=1/3 eta=%s L=%s c=%s", c[k].eta,
                    c[k].L, c[k].c);
          snprintf (kb, sizeof kb, "%s b/a", key);
          near_ref (kb, x.b);
          snprintf (kb, sizeof kb, "%s P2", key);
          near_ref (kb, x.P2);
          snprintf (kb, sizeof kb, "%s P1", key);
          near_ref (kb, x.P1);
          if (x.basis != ADH_STRIP_ROUTES)
            test_fail ("quadratic law %s: basis %d", c[k].model, x.basis);
        }
      quad_clear (&q);
      adh_strip_free (s);
    }
}

/* 2b. the O((a/h)^2) model's quadratic law (its increments at two
   discretisations, the bracket with the law's slope at each increment's
   time): P1 = N(P2) on the printed digits (its P1 is the increments'
   int N' dP_2, not N of the final P2), and its difference from (1.4)'s
   (the mpmath reference) within a tenth of the proportional load's
   difference of the two models at the same L and h. */
static void
check_quadratic_order2 (void)
{
  adh_strip *o = test_strip ("1/3", "1", "10", "1", "order2");
  adh_strip *p = test_strip ("1/3", "1", "10", "1", "paper");
  quad q;
  incl x, po, pp;
  char v[128];
  int d;
  quad_init (&q, "-1/10", "-1/20");
  x = inclined (o, &q, "-1/10", "1", 10, 1);
  po = inclined (o, &q, "-1/10", "1", 10, 0);
  pp = inclined (p, &q, "-1/10", "1", 10, 0);
  if (x.st != ADH_OK || po.st != ADH_OK || pp.st != ADH_OK)
    test_fail ("order 2, quadratic law: %d %d %d: %s", x.st, po.st, pp.st,
               adh_message ());
  else if (ref_value (v, sizeof v, "law nu=1/3 eta=1/10 L=-1/10 c=-1/20 P2",
                      &d) != NULL)
    {
      double P2 = atof (x.P2), N = -0.1 * P2 - 0.05 * P2 * P2;
      double dprop = atof (po.P2) / atof (pp.P2) - 1;
      double dlaw = P2 / atof (v) - 1;
      test_near ("order 2, quadratic law: P1 = N(P2)", atof (x.P1), N, 1e-9);
      if (!(fabs (dlaw - dprop) <= 0.1 * fabs (dprop)))
        test_fail ("order 2, quadratic law: P2 %.3e from (1.4)'s, the "
                   "proportional load %.3e", dlaw, dprop);
      if (x.basis != ADH_STRIP_DISCRETISATIONS)
        test_fail ("order 2, quadratic law: basis %d", x.basis);
    }
  quad_clear (&q);
  adh_strip_free (o);
  adh_strip_free (p);
}

/* 3. the refusals: the check alone where it sees them, else the call. */
static void
refuse (adh_strip *s, quad *q, int check, int want, const char *words)
{
  mpq_t a;
  int st;
  mpq_init (a);
  mpq_set_ui (a, 1, 1);
  if (check)
    st = adh_strip_check_inclined_law (s, q ? law : NULL, q, a, D);
  else
    {
      incl r = inclined (s, q, "0", "1", 10, 1);
      st = r.st;
    }
  if (st != want || strstr (adh_message (), words) == NULL
      || strchr (adh_message (), '\n') != NULL)
    test_fail ("refusal '%s': status %d (want %d) '%s'", words, st, want,
               adh_message ());
  mpq_clear (a);
}

static void
check_refusals (void)
{
  adh_strip *hp = test_strip ("1/3", "1", "10", "1", "halfplane");
  adh_strip *pa = test_strip ("1/3", "1", "10", "1", "paper");
  quad q;
  quad_init (&q, "1/10", "0");
  mpq_set_ui (q.n0, 1, 1000);
  refuse (hp, &q, 1, ADH_ERANGE, "N(0) = 0.001, not 0");
  mpq_set_ui (q.n0, 0, 1);
  mpq_set_si (q.L, -31, 100);
  refuse (hp, &q, 1, ADH_ERANGE, "N'(P2) = -0.31 at P2 = 0 on");
  /* N' = 0.2 + 0.2 P2 passes 3/10 at P2 = 1/2, before the end (0.9) */
  mpq_set_ui (q.L, 1, 5);
  mpq_set_ui (q.c, 1, 10);
  refuse (hp, &q, 1, ADH_OK, "");
  refuse (hp, &q, 0, ADH_ERANGE, "beyond the range checked (|N'| <= 3/10");
  mpq_set_ui (q.c, 0, 1);
  q.cut = 0.5, q.fail = 42;
  refuse (pa, &q, 0, 42, "the loading law failed at P2 = ");
  q.fail = 0, q.nan = 1;
  refuse (hp, &q, 0, ADH_ERANGE, "the loading law returned NaN at P2 = ");
  refuse (hp, NULL, 1, ADH_ERANGE, "the loading law: none given");
  /* L's checks stay the proportional call's, the model's are shared */
  {
    adh_strip *st = test_strip ("1/3", "1", "10", "1", "strip");
    q.cut = -1, q.nan = 0;
    refuse (st, &q, 1, ADH_ERANGE, "not yet for the strip");
    adh_strip_free (st);
  }
  quad_clear (&q);
  adh_strip_free (hp);
  adh_strip_free (pa);
}

int
main (void)
{
  check_refusals ();
  check_linear ();
  check_quadratic ();
  check_quadratic_order2 ();
  return test_exit ();
}
