/* t-ref-inclined.c -- the library's inclined load against the independent
   mpmath reference tests/strip/ref/ref_inclined.txt, made by
   ref_inclined.py (Python and mpmath alone: the half-plane by the 2F1
   closed form at 60 digits and the final state at 50, 45 digits
   confirmed; (1.4) by its own collocation at two resolutions, 25 to 40
   digits confirmed).  The half-plane keys with |L| <= 3/10 at 40 digits
   (nu = 1/3, and nu = 0 at L = +-3/10), and three (1.4) keys at 16 (nu =
   1/3 at a/h = 1/10 and 1/4, nu = 0 at its weakest, a/h = 1/4 and L =
   -3/10): the library's ball, which rounds to the
   digits asked, must meet the reference's value within half a unit of
   its last digit. */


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


#include <string.h>
#include "tests.h"
#include "adhcoef_strip.h"

#define PREC 256
#define HP_DIGITS 40
#define PAPER_DIGITS 16

/* Does the ball (mid, rad) meet the reference value ref given to `digits`
   significant digits (half a unit of its last one)? */
static int
meets (const mpfr_t mid, const mpfr_t rad, const char *ref, int digits)
{
  mpfr_t r, e, d;
  int ok;
  mpfr_inits2 (PREC, r, e, d, (mpfr_ptr) 0);
  mpfr_set_str (r, ref, 10, MPFR_RNDN);
  mpfr_abs (e, r, MPFR_RNDN);
  mpfr_log10 (e, e, MPFR_RNDN);
  mpfr_floor (e, e);
  mpfr_sub_si (e, e, digits - 1, MPFR_RNDN);
  mpfr_exp10 (e, e, MPFR_RNDU);
  mpfr_div_2ui (e, e, 1, MPFR_RNDU);
  mpfr_add (e, e, rad, MPFR_RNDU);
  mpfr_sub (d, mid, r, MPFR_RNDN);
  mpfr_abs (d, d, MPFR_RNDN);
  ok = mpfr_lessequal_p (d, e);
  mpfr_clears (r, e, d, (mpfr_ptr) 0);
  return ok;
}

/* beta = b/a and G = P2/(m a^2/(2R)) at a = R = E = 1 (m/2 = pi/(4 (1 -
   nu^2))), as midpoints and radii. */
static int
inclined (mpfr_t beta, mpfr_t brad, mpfr_t G, mpfr_t grad, const char *model,
          const char *nu, const char *eta, const char *L, int digits)
{
  char h[64];
  adh_strip *s;
  adh_ball b, P1, P2;
  mpq_t qL, one, n2;
  mpfr_t scale;
  int st;
  snprintf (h, sizeof h, "%s", eta ? eta : "1");
  if (eta)
    {
      /* h = 1/eta */
      mpq_t e;
      mpq_init (e);
      mpq_set_str (e, eta, 10);
      mpq_canonicalize (e);
      mpq_inv (e, e);
      gmp_snprintf (h, sizeof h, "%Qd", e);
      mpq_clear (e);
    }
  s = test_strip (nu, "1", h, "1", model);
  mpq_inits (qL, one, n2, (mpq_ptr) 0);
  mpq_set_str (qL, L, 10);
  mpq_canonicalize (qL);
  mpq_set_ui (one, 1, 1);
  adh_ball_init (&b, PREC);
  adh_ball_init (&P1, PREC);
  adh_ball_init (&P2, PREC);
  st = adh_strip_inclined (&b, &P1, &P2, NULL, s, qL, one, digits);
  if (st == ADH_OK)
    {
      mpfr_init2 (scale, PREC);
      mpq_set_str (n2, nu, 10);
      mpq_canonicalize (n2);
      mpq_mul (n2, n2, n2);
      mpq_sub (n2, one, n2);
      mpfr_const_pi (scale, MPFR_RNDN);
      mpfr_div_q (scale, scale, n2, MPFR_RNDN);
      mpfr_div_2ui (scale, scale, 2, MPFR_RNDN);
      mpfr_set (beta, b.mid, MPFR_RNDN);
      adh_ball_get_rad (brad, &b);
      mpfr_div (G, P2.mid, scale, MPFR_RNDN);
      adh_ball_get_rad (grad, &P2);
      mpfr_div (grad, grad, scale, MPFR_RNDU);
      /* the scale's rounding, far below the digits compared */
      mpfr_clear (scale);
    }
  else
    test_fail ("%s nu = %s eta = %s L = %s: %s", model, nu, eta ? eta : "-",
               L, adh_message ());
  adh_ball_clear (&b);
  adh_ball_clear (&P1);
  adh_ball_clear (&P2);
  mpq_clears (qL, one, n2, (mpq_ptr) 0);
  adh_strip_free (s);
  return st;
}

/* The (1.4) keys compared. */
static int
paper_key (const char *nu, const char *eta, const char *L)
{
  static const char *const keys[][3] = {
    { "1/3", "1/10", "-1/10" }, { "1/3", "1/4", "3/10" },
    { "0", "1/4", "-3/10" } };
  for (size_t i = 0; i < sizeof keys / sizeof keys[0]; i++)
    if (!strcmp (keys[i][0], nu) && !strcmp (keys[i][1], eta)
        && !strcmp (keys[i][2], L))
      return 1;
  return 0;
}

/* Is |L| <= 3/10? */
static int
in_range (const char *L)
{
  mpq_t l, lim;
  int ok;
  mpq_inits (l, lim, (mpq_ptr) 0);
  mpq_set_str (l, L, 10);
  mpq_canonicalize (l);
  mpq_abs (l, l);
  mpq_set_ui (lim, 3, 10);
  ok = mpq_cmp (l, lim) <= 0;
  mpq_clears (l, lim, (mpq_ptr) 0);
  return ok;
}

int
main (void)
{
  FILE *f = test_open_ref ("ref_inclined.txt");
  char line[1024], prev[256] = "";
  mpfr_t beta, brad, G, grad;
  int nhp = 0, npa = 0, have = 0;
  mpfr_inits2 (PREC, beta, brad, G, grad, (mpfr_ptr) 0);
  while (fgets (line, sizeof line, f))
    {
      char model[16], nu[16], eta[16] = "", L[16], key[16], val[128], here[256];
      int digits, strip, D;
      if (line[0] == '#' || line[0] == '\n')
        continue;
      strip = strncmp (line, "strip ", 6) == 0;
      if (strip ? sscanf (line, "%15s nu=%15s eta=%15s L=%15s %15s %127s %d",
                          model, nu, eta, L, key, val, &digits) != 7
          : sscanf (line, "%15s nu=%15s L=%15s %15s %127s %d", model, nu, L,
                    key, val, &digits) != 6)
        continue;
      if (strcmp (key, "beta") && strcmp (key, "b/a") && strcmp (key, "G"))
        continue;
      if (!in_range (L) || (strip && !paper_key (nu, eta, L))
          || (!strip && !strcmp (nu, "0") && strcmp (L, "3/10")
              && strcmp (L, "-3/10")))
        continue;
      D = strip ? PAPER_DIGITS : HP_DIGITS;
      if (digits < D + 2)
        {
          test_fail ("%s: the reference confirms %d digits, fewer than %d",
                     line, digits, D + 2);
          continue;
        }
      snprintf (here, sizeof here, "%s %s %s %s", model, nu, eta, L);
      if (strcmp (here, prev) != 0)
        {
          have = inclined (beta, brad, G, grad, strip ? "paper" : "halfplane",
                           nu, strip ? eta : NULL, L, D) == ADH_OK;
          snprintf (prev, sizeof prev, "%s", here);
          if (have)
            strip ? npa++ : nhp++;
        }
      if (have && !(strcmp (key, "G") ? meets (beta, brad, val, digits)
                    : meets (G, grad, val, digits)))
        mpfr_fprintf (stderr, "FAIL %s: %s = %.45Rg, the reference %s\n",
                      here, key, strcmp (key, "G") ? beta : G, val),
          test_fail ("%s %s", here, key);
    }
  fclose (f);
  if (nhp != 7 || npa != 3)
    test_fail ("compared %d half-plane and %d (1.4) cases, expected 7 and 3",
               nhp, npa);
  mpfr_clears (beta, brad, G, grad, (mpfr_ptr) 0);
  return test_exit ();
}
