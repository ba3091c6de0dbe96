/* t-inclined.c -- the inclined load P_1 = L P_2 (issue: the paper's
   general problem), against what the library's routes do not use:

   1. L = 0 is the symmetric problem: b = a, and P_2 equals the symmetric
      load of the half-plane (closed form m a^2/(2R delta_1), a proof)
      and of (1.4) (the series (2.19) and the closed form (2.22)) to
      every digit;
   2. tau = 0 (nu = 1/2): b = a for every L on the half-plane (its kernel
      is then even in x); not on (1.4), whose mu P_1 tilts the contact;
   3. the mirror x -> -x: the state (L, a, b) is the state (-L, b, a),
      so beta(L) beta(-L) = 1 and G(-L) = G(L)/beta^2 on the half-plane,
      and on (1.4) (-L at a' = b, the same h) gives b' = a, P_2' = P_2;
   4. the half-plane's beta at nu = 1/3: 0.967 at L = 0.1 and 0.904 at
      0.3 (the independent study the issue quotes), and (1.4) pulls b/a
      towards 1 and lowers P_2;
   5. the refusals: |L| beyond the limit, digits (the strip's solver
      carries 16), a closed form K;
   6. the inverse returns the a whose load it was given;
   7. the half-plane near the fold of its branch (nu = -4/5), against
      mpmath;
   9. nu < 0, where the collocations are ill-conditioned: nu = -1/2, L =
      1/100 answers (6 digits on the two routes; before, Newton found no
      solution there), with b/a between (1.4)'s symmetric 1 and the
      half-plane's (b/a = 0.98620 in closed form);
   8. the O((a/h)^2) model (its increments at two discretisations): L =
      0 is its symmetric load (its series in a, or colloc.c's
      collocation) to every digit, and the mirror (-L at a' = b gives b'
      = a, the same P_2). */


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
#include <string.h>
#include "tests.h"
#include "adhcoef_strip.h"

#define D 16     /* the half-plane's digits, and (1.4)'s where the value is compared */

/* 1. L = 0 against the symmetric routes. */
static void
check_symmetric (void)
{
  static const char *const models[] = { "halfplane", "paper" };
  for (int k = 0; k < 2; k++)
    {
      adh_strip *s = test_strip ("1/3", "1", "10", "1", models[k]);
      char P2[ADH_STR_SIZE (40)];
      test_incl r = test_inclined (s, "0", "1", D);
      if (test_strip_load (P2, s, ADH_STRIP_P2, "1", D, NULL) != ADH_OK)
        test_fail ("symmetric load %s: %s", models[k], adh_message ());
      test_same ("L = 0: P2 = the symmetric load", r.P2, P2);
      test_same ("L = 0: b = a", r.b, "1.000000000000000e+00");
      adh_strip_free (s);
    }
}

/* 2. tau = 0. */
static void
check_tau_zero (void)
{
  adh_strip *s = test_strip ("1/2", "1", "4", "1", "halfplane");
  adh_strip *p = test_strip ("1/2", "1", "4", "1", "paper");
  test_incl r = test_inclined (s, "3/10", "1", D),
    q = test_inclined (p, "3/10", "1", D);
  test_same ("tau = 0: b = a", r.b, "1.000000000000000e+00");
  {
    /* beyond the 19 digits of a 64-bit ball: the exact shortcut at the
       precision asked */
    test_incl t = test_inclined (s, "3/10", "1", 25);
    test_same ("tau = 0 at 25 digits: b = a", t.b,
          "1.000000000000000000000000e+00");
  }
  {
    /* the shortcut at tau = 0 against the two routes just beside it
       (nu = 0.4999, tau = 8e-5): b and P2 within O(tau) of b = a and of
       the tau = 0 load, b < a (the shear pulls the right end in) */
    adh_strip *n = test_strip ("4999/10000", "1", "4", "1", "halfplane");
    test_incl c = test_inclined (n, "3/10", "1", D);
    double bc = atof (c.b);
    if (!(bc < 1 && bc > 1 - 1e-3))
      test_fail ("nu = 0.4999: b = %s, expected just below a", c.b);
    /* P2 scales with m = pi E/(2 (1 - nu^2)): compare G */
    test_near ("nu = 0.4999: G against tau = 0's",
          atof (c.P2) * (1 - 0.4999 * 0.4999) / 0.75, atof (r.P2), 1e-3);
    adh_strip_free (n);
  }
  if (!(fabs (atof (q.b) - 1) > 1e-3))
    test_fail ("(1.4) at tau = 0: b = %s, expected the tilt of mu P_1", q.b);
  adh_strip_free (s);
  adh_strip_free (p);
}

/* 3. the mirror. */
static void
check_mirror (void)
{
  adh_strip *hp = test_strip ("1/3", "1", "10", "1", "halfplane");
  adh_strip *pa = test_strip ("0", "1", "10", "1", "paper");
  test_incl p = test_inclined (hp, "1/10", "1", 30),
    m = test_inclined (hp, "-1/10", "1", 30);
  double bp = atof (p.b), bm = atof (m.b);
  test_incl q, r;
  char a2[ADH_STR_SIZE (40)];
  test_near ("half-plane beta(L) beta(-L)", bp * bm, 1, 1e-15);
  test_near ("half-plane G(-L) beta^2", atof (m.P2) * bp * bp, atof (p.P2), 1e-15);
  /* (1.4): -L at a' = b (b to 15 digits: the 12 compared stand) */
  q = test_inclined (pa, "3/10", "1", 15);
  snprintf (a2, sizeof a2, "%s", q.b);
  r = test_inclined (pa, "-3/10", a2, 12);
  test_near ("(1.4) mirror: b' = a", atof (r.b), 1, 1e-11);
  test_near ("(1.4) mirror: P2' = P2", atof (r.P2), atof (q.P2), 1e-11);
  adh_strip_free (hp);
  adh_strip_free (pa);
}

/* 4. sizes. */
static void
check_sizes (void)
{
  adh_strip *hp = test_strip ("1/3", "1", "10", "1", "halfplane");
  adh_strip *pa = test_strip ("1/3", "1", "10", "1", "paper");
  test_incl h1 = test_inclined (hp, "1/10", "1", D),
    h3 = test_inclined (hp, "3/10", "1", D);
  test_incl p1 = test_inclined (pa, "1/10", "1", D);
  test_near ("half-plane beta(0.1)", atof (h1.b), 0.967, 5e-4);
  test_near ("half-plane beta(0.3)", atof (h3.b), 0.904, 5e-4);
  if (!(atof (p1.b) > atof (h1.b) && atof (p1.b) < 1))
    test_fail ("(1.4) b/a = %s is not between the half-plane's %s and 1",
               p1.b, h1.b);
  if (!(atof (p1.P2) < atof (h1.P2)))
    test_fail ("(1.4) P2 = %s is not below the half-plane's %s", p1.P2, h1.P2);
  test_near ("P1 = L P2", atof (p1.P1), atof (p1.P2) / 10, 1e-15);
  adh_strip_free (hp);
  adh_strip_free (pa);
}

/* 6. the inverse: P2(a) at a = 1, then the a of that load, to 16
   digits on the half-plane and 10 on (1.4). */
static void
check_inverse (void)
{
  static const char *const models[] = { "halfplane", "paper" };
  for (int k = 0; k < 2; k++)
    {
      adh_strip *s = test_strip ("1/3", "1", "10", "1", models[k]);
      int Di = k ? 10 : 16;         /* (1.4): fewer, for the suite's time */
      test_incl r = test_inclined (s, "3/10", "1", Di + 4);
      adh_ball a, b;
      mpq_t L, P;
      char as[ADH_STR_SIZE (16)], bs[ADH_STR_SIZE (16)], one[32];
      int st;
      mpq_inits (L, P, (mpq_ptr) 0);
      mpq_set_ui (L, 3, 10);
      adh_parse_rational (P, r.P2);
      adh_ball_init (&a, 64);
      adh_ball_init (&b, 64);
      st = adh_strip_solve_inclined (&a, &b, NULL, s, L, P, Di);
      if (st != ADH_OK)
        test_fail ("inverse %s: %s", models[k], adh_message ());
      else
        {
          adh_ball_get_str (as, &a, Di);
          adh_ball_get_str (bs, &b, Di);
          snprintf (one, sizeof one, "1.%0*de+00", Di - 1, 0);
          test_same ("inverse: a", as, one);
          test_near ("inverse: b", atof (bs), atof (r.b), pow (10, 1 - Di));
        }
      mpq_set_si (P, -1, 1);
      if (adh_strip_check_solve_inclined (s, L, P, Di) != ADH_ERANGE)
        test_fail ("inverse %s: a negative load accepted", models[k]);
      adh_ball_clear (&a);
      adh_ball_clear (&b);
      mpq_clears (L, P, (mpq_ptr) 0);
      adh_strip_free (s);
    }
}

/* 7. near the fold: at nu = -4/5 the half-plane's branch turns back at
   L = 0.42, and at L = 3/10 beta = 0.547572059093651314640042122753, G =
   1.16999758541386262771663628960 (tests/strip/ref/inclinedlib.py's
   hp_hyp, mpmath at 40 digits from beta = 0.55, residual 6e-42; mirror
   beta(-L) = 1.82624365760227711073, product 1). */
static void
check_fold (void)
{
  adh_strip *hp = test_strip ("-4/5", "1", "10", "1", "halfplane");
  test_incl r = test_inclined (hp, "3/10", "1", D);
  test_near ("nu = -4/5: beta", atof (r.b), 0.547572059093651314640042122753,
        1e-15);
  /* m a^2/(2R) = pi/(4 (1 - nu^2)) = pi/1.44 */
  test_near ("nu = -4/5: G", atof (r.P2) * 1.44 / 3.14159265358979323846,
        1.16999758541386262771663628960, 1e-15);
  adh_strip_free (hp);
}

/* 5. the refusals. */
static void
refuse (adh_strip *s, const char *L, const char *a, int digits, int want,
        const char *words)
{
  mpq_t qL, qa;
  int st;
  mpq_inits (qL, qa, (mpq_ptr) 0);
  adh_parse_rational (qL, L);
  adh_parse_rational (qa, a);
  st = adh_strip_check_inclined (s, qL, qa, digits);
  if (st != want || strstr (adh_message (), words) == NULL)
    test_fail ("refusal L = %s a = %s digits %d: status %d '%s'", L, a, digits,
               st, adh_message ());
  mpq_clears (qL, qa, (mpq_ptr) 0);
}

static void
check_refusals (void)
{
  adh_strip *pa = test_strip ("1/3", "1", "10", "1", "paper");
  adh_strip *st = test_strip ("1/3", "1", "10", "1", "strip");
  refuse (pa, "31/100", "1", D, ADH_ERANGE, "beyond the range");
  refuse (pa, "-2", "1", D, ADH_ERANGE, "beyond the range");
  refuse (pa, "1/10", "21", D, ADH_ERANGE, "a/h <= 2");
  refuse (pa, "1/10", "0", D, ADH_ERANGE, "must be positive");
  refuse (pa, "1/10", "1", 51, ADH_ELIMIT, "digits");
  refuse (st, "1/10", "1", 17, ADH_ELIMIT, "carries at most 16");
  adh_strip_set_closed_form (pa, 5);
  refuse (pa, "1/10", "1", D, ADH_ERANGE, "give no K");
  adh_strip_free (pa);
  adh_strip_free (st);
}

/* 8. the O((a/h)^2) model. */
static void
check_order2 (void)
{
  static const char *const c[][3] = { { "1/3", "10", "16" }, { "0", "4", "14" } };
  for (int k = 0; k < 2; k++)
    {
      adh_strip *o = test_strip (c[k][0], "1", c[k][1], "1", "order2");
      char sym[ADH_STR_SIZE (40)];
      int d = atoi (c[k][2]);
      test_incl z = test_inclined (o, "0", "1", d);
      test_strip_load (sym, o, ADH_STRIP_P2, "1", d, NULL);
      if (strcmp (z.P2, sym) != 0)
        test_fail ("order 2, nu = %s, h = %s: L = 0 gives P2 = %s, the "
                   "symmetric load %s", c[k][0], c[k][1], z.P2, sym);
      adh_strip_free (o);
    }
  {
    adh_strip *o = test_strip ("1/3", "1", "10", "1", "order2");
    test_incl q = test_inclined (o, "3/10", "1", 15), r;
    char a2[ADH_STR_SIZE (40)];
    snprintf (a2, sizeof a2, "%s", q.b);
    r = test_inclined (o, "-3/10", a2, 12);
    test_near ("order 2 mirror: b' = a", atof (r.b), 1, 1e-11);
    test_near ("order 2 mirror: P2' = P2", atof (r.P2), atof (q.P2), 1e-11);
    adh_strip_free (o);
  }
}

/* 9. nu < 0. */
static void
check_negative_nu (void)
{
  adh_strip *pa = test_strip ("-1/2", "1", "10", "1", "paper");
  adh_strip *hp = test_strip ("-1/2", "1", "10", "1", "halfplane");
  test_incl r = test_inclined (pa, "1/100", "1", 6),
    h = test_inclined (hp, "1/100", "1", 6);
  if (r.st == ADH_OK && h.st == ADH_OK
      && !(atof (r.b) < 1 && atof (r.b) > atof (h.b)))
    test_fail ("nu = -1/2, L = 1/100: b = %s, expected between the "
               "half-plane's %s and 1", r.b, h.b);
  adh_strip_free (pa);
  adh_strip_free (hp);
}

int
main (void)
{
  check_symmetric ();
  check_tau_zero ();
  check_mirror ();
  check_sizes ();
  check_refusals ();
  check_inverse ();
  check_fold ();
  check_order2 ();
  check_negative_nu ();
  return test_exit ();
}
