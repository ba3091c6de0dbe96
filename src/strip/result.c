/* result.c -- what stands behind a value, for the doors: the names of
   the standards and routes, the result's fields for bindings, and the
   relative change of one value against another. */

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

#include <stdlib.h>
#include <string.h>
#include "strip/impl.h"

const char *
adh_strip_basis_name (int basis)
{
  static const char *const names[] = { "proof", "two evaluations",
                                       "two routes", "two discretisations" };
  if (basis < ADH_STRIP_PROOF || basis > ADH_STRIP_DISCRETISATIONS)
    return NULL;
  return names[basis - ADH_STRIP_PROOF];
}

const char *
adh_strip_route_name (unsigned route)
{
  static const char *const names[ADH_STRIP_ROUTE_COUNT] = {
    "closed", "series", "closed_form", "longer_series", "collocation",
    "superposition", "quadrature", "final_state" };
  for (int i = 0; i < ADH_STRIP_ROUTE_COUNT; i++)
    if (route == 1u << i)
      return names[i];
  return NULL;
}

adh_strip_result *
adh_strip_result_new (void)
{
  return calloc (1, sizeof (adh_strip_result));
}

void
adh_strip_result_free (adh_strip_result *r)
{
  free (r);
}

long
adh_strip_result_get (const adh_strip_result *r, const char *field)
{
  if (strcmp (field, "digits") == 0)
    return r->digits;
  if (strcmp (field, "basis") == 0)
    return r->basis;
  if (strcmp (field, "routes") == 0)
    return (long) r->routes;
  if (strcmp (field, "terms") == 0)
    return r->terms;
  if (strcmp (field, "K") == 0)
    return r->K;
  if (strcmp (field, "degree") == 0)
    return r->degree;
  return 0;
}

int
adh_strip_change (mpfr_t rop, const adh_ball *x, const adh_ball *y,
                  int digits)
{
  adh_ball d;
  char buf[ADH_STR_SIZE (6)];
  int st;

  if (digits < 1 || digits > 6)
    return _adh_fail (ADH_ELIMIT, "digits: %d of a change is beyond the "
                      "limit (1 to 6)", digits);
  adh_ball_init (&d, mpfr_get_prec (x->mid) + 16);
  adh_ball_sub (&d, x, y);
  st = adh_ball_div (&d, &d, y);
  if (st != ADH_OK)
    st = _adh_fail (ADH_ERANGE, "a change against a value that may be 0");
  /* error bound: the two balls' radii, through the division */
  else if (!mpfr_zero_p (d.mid) || d.rad != 0)
    st = adh_ball_get_str (buf, &d, digits);
  if (st == ADH_OK)
    mpfr_set (rop, d.mid, MPFR_RNDN);
  adh_ball_clear (&d);
  return st;
}

int
adh_strip_estimate (mpfr_t rop, adh_strip *s, int which, const mpq_t a)
{
  mpfr_prec_t bits = adh_target_bits_for_digits (16) + 8;
  int st;

  if ((st = _adh_strip_check_call (s, "a", a, 1, 1)) != ADH_OK)
    return st;
  if (which == ADH_STRIP_MODEL_ERROR)
    {
      adh_ball P2;
      mpq_t e2;
      if (s->model != ADH_STRIP_PAPER)
        return _adh_fail (ADH_ERANGE, "model error: an estimate of (1.4)'s "
                          "dropped O((a/h)^2) term, for the model paper");
      /* the modified punch's load is (1.4)'s as well: the same term */
      adh_ball_init (&P2, 64);
      if (s->pt.valid && mpq_equal (s->pt.a, a))
        adh_ball_set (&P2, &s->pt.P2);
      else if ((st = adh_strip_load (&P2, NULL, s, ADH_STRIP_P2, a, 6)) != ADH_OK)
        {
          adh_ball_clear (&P2);
          return st;
        }
      if ((st = _adh_strip_series_state (s, bits, 16)) == ADH_OK)
        {
          /* |b_2| (a/h)^2 P_2, in MPFR: a load near 1e-600 must not be
             0 or nan */
          mpq_init (e2);
          mpq_div (e2, a, s->h);
          mpq_mul (e2, e2, e2);
          mpfr_abs (rop, s->ser->b2x.mid, MPFR_RNDN);
          mpfr_mul_q (rop, rop, e2, MPFR_RNDN);
          mpfr_mul (rop, rop, P2.mid, MPFR_RNDN);
          mpq_clear (e2);
        }
      adh_ball_clear (&P2);
      return st;
    }
  if (which == ADH_STRIP_PUNCH_DEVIATION)
    {
      adh_ball r;
      mpfr_t x;
      if (s->K == 0)
        return _adh_fail (ADH_ERANGE, "punch deviation: for the closed form "
                          "K only");
      if ((st = _adh_strip_series_state (s, bits, 16)) != ADH_OK
          || (st = _adh_series_prepare (s->ser, a)) != ADH_OK)
        return _adh_fail (st, "punch deviation: %s", adh_strerror (st));
      adh_ball_init (&r, 64);
      mpfr_init2 (x, 64);
      /* |r_K| |mu a|^(K-1) */
      st = _adh_load_series_rK (&r, s->ser->ser, s->K);
      mpfr_mul_q (x, s->ser->mu.mid, a, MPFR_RNDN);
      mpfr_abs (x, x, MPFR_RNDN);
      mpfr_pow_ui (x, x, (unsigned long) s->K - 1, MPFR_RNDN);
      mpfr_abs (rop, r.mid, MPFR_RNDN);
      mpfr_mul (rop, rop, x, MPFR_RNDN);
      adh_ball_clear (&r);
      mpfr_clear (x);
      return st;
    }
  if (which == ADH_STRIP_APPROACH_LAW)
    {
      adh_ball P2;
      if ((st = adh_strip_check_approach (s)) != ADH_OK)
        return st;
      adh_ball_init (&P2, 64);
      if (s->pt.valid && mpq_equal (s->pt.a, a))
        adh_ball_set (&P2, &s->pt.P2);
      else
        st = adh_strip_load (&P2, NULL, s, ADH_STRIP_P2, a, 6);
      if (st == ADH_OK)
        st = _adh_strip_approach_law (rop, s, a, P2.mid);
      adh_ball_clear (&P2);
      return st;
    }
  return _adh_fail (ADH_ERANGE, "estimate: %d is not one of the estimates",
                    which);
}
