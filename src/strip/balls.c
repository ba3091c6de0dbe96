/* balls.c -- the small judgements on balls that the strip's routes
   share: whether two routes' balls overlap (a cross-check), the digits a
   relative error leaves standing, the log of a ball's size, and the name
   of a model in a message. */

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
#include "strip/impl.h"

int
_adh_strip_overlap (const adh_ball *x, const adh_ball *y)
{
  mpfr_t d, t;
  int ok;
  mpfr_inits2 (64, d, t, (mpfr_ptr) 0);
  adh_ball_get_rad (t, x);
  adh_ball_get_rad (d, y);
  mpfr_add (t, t, d, MPFR_RNDU);
  mpfr_sub (d, x->mid, y->mid, MPFR_RNDA);
  mpfr_abs (d, d, MPFR_RNDU);
  ok = mpfr_lessequal_p (d, t);
  mpfr_clears (d, t, (mpfr_ptr) 0);
  return ok;
}

int
_adh_strip_digits_for (double l, int digits)
{
  double d = floor (-l / log (10.0)) - 2;
  return d < 0 ? 0 : d >= digits ? digits - 1 : (int) d;
}

double
_adh_strip_log_abs (const adh_ball *b)
{
  long e;
  double m;
  if (mpfr_zero_p (b->mid))
    return -INFINITY;
  m = mpfr_get_d_2exp (&e, b->mid, MPFR_RNDN);
  return log (fabs (m)) + (double) e * ADH_LN2;
}

/* -log10 |x/y - 1| (+inf for equal values, 0 for a NaN: it confirms
   nothing). */
double
_adh_strip_agreement (const mpfr_t x, const mpfr_t y)
{
  mpfr_t d;
  double r;
  mpfr_prec_t p = mpfr_get_prec (x) > mpfr_get_prec (y) ? mpfr_get_prec (x)
    : mpfr_get_prec (y);
  mpfr_init2 (d, p);
  /* (x - y)/y, exact to the working precision: equal values at 64 bits
     may still differ */
  mpfr_sub (d, x, y, MPFR_RNDN);
  mpfr_div (d, d, y, MPFR_RNDN);
  if (mpfr_nan_p (d))
    r = 0;
  else if (mpfr_zero_p (d))
    r = INFINITY;
  else
    {
      mpfr_abs (d, d, MPFR_RNDN);
      mpfr_log10 (d, d, MPFR_RNDN);
      r = -mpfr_get_d (d, MPFR_RNDN);
    }
  mpfr_clear (d);
  return r;
}

int
_adh_strip_digits_at (double v, double e, int D)
{
  double d;
  if (v == 0 || !(e > 0))
    return e > 0 ? 0 : D;
  d = floor (log10 (fabs (v) / e)) - 1;
  return d <= 0 ? 0 : d >= D ? D : (int) d;
}

const char *
_adh_strip_model_words (adh_strip_model model)
{
  static const char *const w[] = { "the half-plane", "(1.4)",
                                   "the O((a/h)^2) model", "the strip" };
  return w[model];
}
