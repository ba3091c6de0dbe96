/* t-inclined-strip.c -- the strip's inclined load P_1 = L P_2 (the exact
   kernels of (1.1), the long-double solver's increments), against what
   its routes do not share:

   1. L = 0 is the symmetric problem: b = a, and P_2 is the symmetric
      strip solver's load (its own Volterra equation for w(c)) to every
      digit both confirm;
   2. the mirror x -> -x: -L at a' = b (the same h) gives b' = a and the
      same P_2;
   3. thick strips: at h = 100a b/a and P_2 are (1.4)'s (its collocation
      and final state, in MPFR) within the size of the symmetric case's
      own strip-vs-(1.4) difference at that h, measured at L = 0; the
      first term both models share is the O(a/h) one of chi c_12; and
      their differences from the O((a/h)^2) model's (in MPFR) fall as
      (a/h)^3 between h = 100a and 30a: the strip's terms through
      (a/h)^2 are the model's;
   4. tau = 0 (nu = 1/2): b != a, as on (1.4) and for the same reason:
      chi c_12 stays finite as nu -> 1/2 (docs/math.md), so the shear
      tilts the contact; b/a - 1 is (1.4)'s to O(a/h) of itself;
   5. nu = 1/3 at h = 4a, L = 3/10 and nu = 1/4 at h = 10a, L = -1/10:
      the library confirms 15 digits by two discretisations, and b/a
      lies between the half-plane's (closed form) and 1: the layer's
      rigid base pulls b/a towards 1, as (1.4) does at these h (in thin
      strips, a/h near 1 and beyond, b/a passes 1 at L = 3/10: not
      checked); at L > 0 P_2 lies above the half-plane's: the stiffening
      of the symmetric case at these h and the larger contact (b/a
      nearer 1) act together (at L < 0 the smaller contact works against
      the stiffening: nu = 1/4, h = 10a, L = -1/10 gives P_2 below the
      half-plane's, no bound is claimed);
   6. the inverse (P_2 given) returns the a whose load it was given. */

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

#define D 15

static void
between (const char *what, double x, double lo, double hi)
{
  if (lo > hi)
    {
      double t = lo;
      lo = hi;
      hi = t;
    }
  if (!(x > lo && x < hi))
    test_fail ("%s: %.17g is not between %.17g and %.17g", what, x, lo, hi);
}

/* 1. */
static void
check_symmetric (void)
{
  adh_strip *s = test_strip ("1/3", "1", "10", "1", "strip");
  char P2[ADH_STR_SIZE (40)];
  test_incl r = test_inclined (s, "0", "1", D);
  if (test_strip_load (P2, s, ADH_STRIP_P2, "1", D, NULL) != ADH_OK)
    test_fail ("symmetric strip load: %s", adh_message ());
  test_same ("L = 0: P2 = the symmetric strip's", r.P2, P2);
  test_same ("L = 0: b = a", r.b, "1.00000000000000e+00");
  if (r.res.basis != ADH_STRIP_DISCRETISATIONS)
    test_fail ("basis %d, expected two discretisations", (int) r.res.basis);
  adh_strip_free (s);
}

/* 2. */
static void
check_mirror (void)
{
  adh_strip *s = test_strip ("1/3", "1", "10", "1", "strip");
  test_incl q = test_inclined (s, "3/10", "1", D),
    r = test_inclined (s, "-3/10", q.b, D);
  /* a' = b to 15 digits (within 5e-16 of b), each value to 15: the -L
     problem is collocated in the time of its own left end, another
     discretisation of the same states */
  test_near ("mirror: b' = a", atof (r.b), 1, 3e-15);
  test_near ("mirror: P2' = P2", atof (r.P2), atof (q.P2), 3e-15);
  adh_strip_free (s);
}

/* 3. */
static void
check_thick (void)
{
  adh_strip *st = test_strip ("1/3", "1", "100", "1", "strip");
  adh_strip *pa = test_strip ("1/3", "1", "100", "1", "paper");
  char s0[ADH_STR_SIZE (40)], p0[ADH_STR_SIZE (40)];
  /* 8 digits: the differences compared are near 1e-5 */
  test_incl s = test_inclined (st, "3/10", "1", 8),
    p = test_inclined (pa, "3/10", "1", 8);
  double scale;
  test_strip_load (s0, st, ADH_STRIP_P2, "1", 8, NULL);
  test_strip_load (p0, pa, ADH_STRIP_P2, "1", 8, NULL);
  /* 8.1e-5 at nu = 1/3 */
  scale = fabs (atof (s0) / atof (p0) - 1);
  if (!(scale > 1e-5 && scale < 1e-3))
    test_fail ("h = 100a: the symmetric strip-vs-(1.4) difference %g", scale);
  test_near ("h = 100a: b against (1.4)'s", atof (s.b), atof (p.b), scale);
  test_near ("h = 100a: P2 against (1.4)'s", atof (s.P2), atof (p.P2), scale);
  {
    /* against the O((a/h)^2) model (MPFR, its b_j terms from the
       kernels' z^2 terms): the differences fall as (a/h)^3, so the
       strip's O((a/h)^2) terms, the tangential punch's r_1 among them,
       are the model's (measured: b 0.1610 and 0.1606 (a/h)^3, P2 0.206
       and 0.218 (a/h)^3 at h = 100a and 30a) */
    adh_strip *o = test_strip ("1/3", "1", "100", "1", "order2");
    adh_strip *o30 = test_strip ("1/3", "1", "30", "1", "order2");
    adh_strip *s30 = test_strip ("1/3", "1", "30", "1", "strip");
    test_incl q = test_inclined (o, "3/10", "1", 12),
      q30 = test_inclined (o30, "3/10", "1", 12);
    test_incl t = test_inclined (st, "3/10", "1", 12),
      t30 = test_inclined (s30, "3/10", "1",
                                                           12);
    double cb = (atof (q.b) - atof (t.b)) * 1e6;
    double cb30 = (atof (q30.b) - atof (t30.b)) * 27000;
    double cp = (atof (q.P2) / atof (t.P2) - 1) * 1e6;
    double cp30 = (atof (q30.P2) / atof (t30.P2) - 1) * 27000;
    test_near ("b: the O((a/h)^2) model's difference over (a/h)^3", cb, cb30, 0.05);
    test_near ("P2: the O((a/h)^2) model's difference over (a/h)^3", cp, cp30, 0.1);
    adh_strip_free (o);
    adh_strip_free (o30);
    adh_strip_free (s30);
  }
  adh_strip_free (st);
  adh_strip_free (pa);
}

/* 4. */
static void
check_tau_zero (void)
{
  adh_strip *st = test_strip ("1/2", "1", "10", "1", "strip");
  adh_strip *pa = test_strip ("1/2", "1", "10", "1", "paper");
  test_incl s = test_inclined (st, "3/10", "1", 8),
    p = test_inclined (pa, "3/10", "1", 8);
  double ts = atof (s.b) - 1, tp = atof (p.b) - 1;
  if (!(fabs (ts) > 1e-3))
    test_fail ("tau = 0: b/a - 1 = %g, expected the tilt of chi c_12", ts);
  test_near ("tau = 0: the tilt against (1.4)'s", ts, tp, 0.1);
  adh_strip_free (st);
  adh_strip_free (pa);
}

/* 5. */
static void
check_bounds (void)
{
  static const char *const c[][3] = { { "1/3", "4", "3/10" },
                                      { "1/4", "10", "-1/10" } };
  for (int k = 0; k < 2; k++)
    {
      adh_strip *st = test_strip (c[k][0], "1", c[k][1], "1", "strip");
      adh_strip *hp = test_strip (c[k][0], "1", c[k][1], "1", "halfplane");
      test_incl s = test_inclined (st, c[k][2], "1", D),
        h = test_inclined (hp, c[k][2], "1",
                                                           D);
      if (s.res.digits != D)
        test_fail ("nu = %s: %d digits confirmed", c[k][0], s.res.digits);
      between ("b/a between the half-plane's and 1", atof (s.b), atof (h.b),
               1);
      if (c[k][2][0] != '-' && !(atof (s.P2) > atof (h.P2)))
        test_fail ("nu = %s h = %s: P2 = %s not above the half-plane's %s",
                   c[k][0], c[k][1], s.P2, h.P2);
      adh_strip_free (st);
      adh_strip_free (hp);
    }
}

/* 6. */
static void
check_inverse (void)
{
  adh_strip *st = test_strip ("1/3", "1", "10", "1", "strip");
  test_incl s = test_inclined (st, "1/10", "1", 12);
  adh_ball a, b;
  mpq_t L, P;
  mpq_inits (L, P, (mpq_ptr) 0);
  adh_parse_rational (L, "1/10");
  adh_parse_rational (P, s.P2);
  adh_ball_init (&a, 64);
  adh_ball_init (&b, 64);
  if (adh_strip_solve_inclined (&a, &b, NULL, st, L, P, 10) != ADH_OK)
    test_fail ("inverse: %s", adh_message ());
  else
    {
      test_near ("inverse: a", mpfr_get_d (a.mid, MPFR_RNDN), 1, 1e-10);
      test_near ("inverse: b", mpfr_get_d (b.mid, MPFR_RNDN), atof (s.b), 1e-10);
    }
  adh_ball_clear (&a);
  adh_ball_clear (&b);
  mpq_clears (L, P, (mpq_ptr) 0);
  adh_strip_free (st);
}

int
main (void)
{
  check_symmetric ();
  check_mirror ();
  check_thick ();
  check_tau_zero ();
  check_bounds ();
  check_inverse ();
  return test_exit ();
}
