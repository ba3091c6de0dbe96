/* inclined-law.c -- a general loading law P_1 = N(P_2): every call of
   the caller's function and every judgement of what it returned, so
   that each door (C, Python) meets the same refusals and messages.

   The law is evaluated at points the library chooses: P_2 = 0 before
   anything is computed (N(0) = 0, no shear without contact), then at
   every node of the collocations (inclined.c).  Its failure, and a NaN
   or an infinity, stop the computation where they occur; |N'| is judged
   on the solution's loading path only, since Newton's iterates may pass
   where the law was never meant to be used. */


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
#include "strip/impl.h"

/* P2 as a message shows it. */
static const char *
where (char *buf, size_t n, const mpfr_t P2)
{
  mpfr_snprintf (buf, n, "%.10Rg", P2);
  return buf;
}

int
_adh_incl_law_at (mpfr_t N, mpfr_t dN, const mpfr_t P2, _adh_incl_law *law)
{
  char w[64];
  int r = law->f (N, dN, P2, law->data);
  if (r != 0)
    {
      law->st = r;
      _adh_fail (r, "the loading law failed at P2 = %s (its status %d)",
                 where (w, sizeof w, P2), r);
      return ADH_INCL_LAW_FAILED;
    }
  if (!mpfr_number_p (N) || !mpfr_number_p (dN))
    {
      law->st = ADH_ERANGE;
      _adh_fail (ADH_ERANGE, "the loading law returned %s at P2 = %s "
                 "(N and N' must be finite numbers)",
                 mpfr_nan_p (N) || mpfr_nan_p (dN) ? "NaN" : "an infinity",
                 where (w, sizeof w, P2));
      return ADH_INCL_LAW_FAILED;
    }
  return ADH_OK;
}

int
_adh_incl_law_slope (_adh_incl_law *law, const mpfr_t dN, const mpfr_t P2)
{
  mpq_t lim;
  mpfr_t x, l;
  int far;
  mpq_init (lim);
  (void) mpq_set_str (lim, ADH_STRIP_SHEAR_LIMIT, 10);
  mpfr_inits2 (mpfr_get_prec (dN) + 8, x, l, (mpfr_ptr) 0);
  mpfr_abs (x, dN, MPFR_RNDN);
  mpfr_set_q (l, lim, MPFR_RNDU);
  /* the law's own rounding of a slope at the limit (L = 3/10 exactly)
     is not a slope beyond it: |N'| - 3/10 > 2^(4 - p) 3/10 is */
  mpfr_sub (x, x, l, MPFR_RNDN);
  mpfr_mul_2si (l, l, 4 - (long) mpfr_get_prec (dN), MPFR_RNDN);
  far = mpfr_cmp (x, l) > 0;
  mpfr_clears (x, l, (mpfr_ptr) 0);
  mpq_clear (lim);
  if (far)
    {
      char w[64], v[64];
      law->st = ADH_ERANGE;
      mpfr_snprintf (v, sizeof v, "%.6Rg", dN);
      _adh_fail (ADH_ERANGE, "the loading law: N'(P2) = %s at P2 = %s on "
                 "the loading path, beyond the range checked (|N'| <= %s: "
                 "further out the solution may not be unique, nor the "
                 "pressure positive)", v, where (w, sizeof w, P2),
                 ADH_STRIP_SHEAR_LIMIT);
      return ADH_INCL_LAW_FAILED;
    }
  return ADH_OK;
}

int
adh_strip_check_inclined_law (const adh_strip *s, adh_strip_law law,
                              void *data, const mpq_t a, int digits)
{
  _adh_incl_law l;
  mpq_t zero;
  mpfr_t N, dN, P2;
  int st;
  mpq_init (zero);
  st = adh_strip_check_inclined (s, zero, a, digits);
  mpq_clear (zero);
  if (st != ADH_OK)
    return st;
  if (law == NULL)
    return _adh_fail (ADH_ERANGE, "the loading law: none given");
  if (s->model == ADH_STRIP_STRIP)
    return _adh_fail (ADH_ERANGE, "the loading law: solved for the "
                      "half-plane, (1.4) and the O((a/h)^2) model, not yet "
                      "for %s (proportional loading is)",
                      _adh_strip_model_words (s->model));
  l.f = law;
  l.data = data;
  l.st = ADH_OK;
  mpfr_inits2 (128, N, dN, P2, (mpfr_ptr) 0);
  mpfr_set_zero (P2, 1);
  st = _adh_incl_law_at (N, dN, P2, &l);
  if (st == ADH_OK && !mpfr_zero_p (N))
    {
      char v[64];
      mpfr_snprintf (v, sizeof v, "%.6Rg", N);
      l.st = _adh_fail (ADH_ERANGE, "the loading law: N(0) = %s, not 0 "
                        "(no shear without contact)", v);
      st = ADH_INCL_LAW_FAILED;
    }
  if (st == ADH_OK)
    st = _adh_incl_law_slope (&l, dN, P2);
  mpfr_clears (N, dN, P2, (mpfr_ptr) 0);
  return st == ADH_OK ? ADH_OK : l.st;
}
