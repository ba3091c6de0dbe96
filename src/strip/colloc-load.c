/* colloc-load.c -- the collocation's value and the digits it confirms.

   G = P_2/(m A^2/(2R)) from two collocations (colloc.c) that differ in
   every parameter: the degree (J and J + max(6, J/5)), the points
   (Chebyshev points of the first and of the second kind) and the working
   precision (32 bits apart).  The error falls geometrically with the
   degree, at a rate set by how far the solution's singularities lie from
   [0, A] (about 0.35 digits a degree at nu = -1/2, a/h = 2; 0.8 at nu =
   0, a/h = 0.9; far more as tau -> 0), so the degree for D digits is
   predicted from a pilot pair (degrees 20 and 32), which costs
   milliseconds: a request that the largest degree cannot meet is
   refused at once, with the digits it could meet.  The value is the
   finer collocation's, the ball's radius twice the two values'
   difference: an estimate confirmed by agreement, not a bound. */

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
#include <stdlib.h>
#include "adhcoef_quad.h"
#include "strip/impl.h"

/* The working precision for degree J and target bits tb. */
static mpfr_prec_t
work_prec (long J, mpfr_prec_t tb)
{
  return tb + (mpfr_prec_t) (ADH_COLLOC_BITS_PER_DEGREE * (double) J) + 64;
}

/* G = 2 P^(1) of one collocation, c kept. */
static int
colloc_G (mpfr_t G, adh_colloc *c, const adh_material *m,
          const adh_colloc_in *in, long J, int nodes, mpfr_prec_t p)
{
  mpfr_t one;
  int st = _adh_colloc_solve (c, m, in, J, nodes, p);
  if (st != ADH_OK)
    return st;
  mpfr_init2 (one, 2);
  mpfr_set_ui (one, 1, MPFR_RNDN);
  mpfr_set_prec (G, p);
  st = _adh_colloc_at (G, NULL, c, one);
  mpfr_mul_2ui (G, G, 1, MPFR_RNDN);
  mpfr_clear (one);
  if (st == ADH_OK && !mpfr_regular_p (G))
    st = ADH_EPREC;
  return st;
}

/* The approach's integrals: f = (P^/s, P^, P^ s) at s. */
typedef struct
{
  const adh_colloc *c;
  mpfr_t P;
} ap_ctx;

static int
ap_integrand (mpfr_t *f, const mpfr_t s, void *vc)
{
  ap_ctx *a = (ap_ctx *) vc;
  int st;
  if (mpfr_sgn (s) <= 0)
    {
      for (int i = 0; i < 3; i++)
        mpfr_set_zero (f[i], 1);
      return 0;
    }
  if ((st = _adh_colloc_at (a->P, NULL, a->c, s)) != ADH_OK)
    return st;
  mpfr_div (f[0], a->P, s, MPFR_RNDN);
  mpfr_set (f[1], a->P, MPFR_RNDN);
  mpfr_mul (f[2], a->P, s, MPFR_RNDN);
  return 0;
}

/* Gd of one collocation (adh_colloc_ap), the quadrature's estimate in
   *qerr, at target bits tb. */
static int
colloc_Gd (mpfr_t Gd, mpfr_t qerr, const adh_colloc *c,
           const adh_colloc_ap *ap, mpfr_prec_t tb)
{
  mpfr_prec_t p = mpfr_get_prec (Gd);
  mpfr_t I[3], lo, hi, P1, t, u;
  ap_ctx a;
  int st;

  a.c = c;
  mpfr_init2 (a.P, c->prec);
  mpfr_inits2 (p, I[0], I[1], I[2], P1, t, u, (mpfr_ptr) 0);
  mpfr_inits2 (8, lo, hi, (mpfr_ptr) 0);
  mpfr_set_ui (lo, 0, MPFR_RNDN);
  mpfr_set_ui (hi, 1, MPFR_RNDN);
  st = adh_quad_finite (I, qerr, 3, ap_integrand, &a, lo, hi, tb + 16);
  if (st == ADH_OK)
    st = _adh_colloc_at (P1, NULL, c, hi);
  if (st == ADH_OK)
    {
      /* L P1 + I0' - X K1 (P1 - I1) - X^2 (q/2) (P1 - 2 I2) */
      mpfr_mul (Gd, ap->L, P1, MPFR_RNDN);
      mpfr_add (Gd, Gd, I[0], MPFR_RNDN);
      mpfr_sub (t, P1, I[1], MPFR_RNDN);
      mpfr_mul (u, ap->X, ap->K1, MPFR_RNDN);
      mpfr_mul (t, t, u, MPFR_RNDN);
      mpfr_sub (Gd, Gd, t, MPFR_RNDN);
      mpfr_mul_2ui (t, I[2], 1, MPFR_RNDN);
      mpfr_sub (t, P1, t, MPFR_RNDN);
      mpfr_mul (u, ap->X, ap->X, MPFR_RNDN);
      mpfr_mul (u, u, ap->q, MPFR_RNDN);
      mpfr_div_2ui (u, u, 1, MPFR_RNDN);
      mpfr_mul (t, t, u, MPFR_RNDN);
      mpfr_sub (Gd, Gd, t, MPFR_RNDN);
      mpfr_mul_2ui (Gd, Gd, 1, MPFR_RNDN);
      /* the estimate enters Gd with the weights' size: 2 (1 + |X K1| +
         |X|^2 q) times it, taken as 4 + 4 |X K1| + 4 X^2 q */
      mpfr_abs (u, u, MPFR_RNDN);
      mpfr_mul_2ui (u, u, 1, MPFR_RNDN);
      mpfr_mul (t, ap->X, ap->K1, MPFR_RNDN);
      mpfr_abs (t, t, MPFR_RNDN);
      mpfr_add (t, t, u, MPFR_RNDN);
      mpfr_add_ui (t, t, 1, MPFR_RNDN);
      mpfr_mul_2ui (t, t, 2, MPFR_RNDN);
      mpfr_mul (qerr, qerr, t, MPFR_RNDU);
    }
  else if (st == ADH_EPREC)
    st = ADH_EPREC;
  mpfr_clears (I[0], I[1], I[2], P1, t, u, lo, hi, a.P, (mpfr_ptr) 0);
  return st;
}

/* The finer degree of the pair for coarse degree J. */
static long
finer (long J)
{
  return J + (J / 5 > 6 ? J / 5 : 6);
}

/* The error of degree J falls slower than geometrically: the digits grow
   like J^0.8 over the range of degrees and the materials measured (nu =
   -1/2 ... 0.49, a/h <= 2, when the rule was set; it only chooses
   degrees, the two discretisations decide the digits), which a pair that
   agreed to d0 digits at degree J0 extrapolates: a degree for `digits`,
   and the digits of the largest pair. */
#define ADH_COLLOC_GROWTH 0.8

static long
degree_for (double digits, long J0, double d0)
{
  double J = (double) J0 * pow (digits / d0, 1 / ADH_COLLOC_GROWTH) + 4;
  return J < 16 ? 16 : J > 1e6 ? 1000000 : (long) ceil (J);
}

int
_adh_colloc_digits_reachable (long J0, double d0)
{
  /* the coarse degree of the largest pair, less the margin kept */
  double J = ADH_COLLOC_DEGREE_LIMIT * 5.0 / 6 - 4;
  double d = d0 * pow (J / (double) J0, ADH_COLLOC_GROWTH) - 3;
  return d < 0 ? 0 : d > 1e6 ? 1000000 : (int) d;
}

int
_adh_colloc_pilot (int *reachable, const adh_material *m,
                   const adh_colloc_in *in)
{
  mpfr_t G0, G1;
  adh_colloc c0, c1;
  double d0 = 0;
  int st;

  mpfr_inits2 (64, G0, G1, (mpfr_ptr) 0);
  _adh_colloc_init (&c0);
  _adh_colloc_init (&c1);
  st = colloc_G (G0, &c0, m, in, 20, ADH_COLLOC_NODES_FIRST, work_prec (20, 96));
  if (st == ADH_OK)
    st = colloc_G (G1, &c1, m, in, 32, ADH_COLLOC_NODES_SECOND,
                   work_prec (32, 128));
  if (st == ADH_OK)
    {
      d0 = _adh_strip_agreement (G0, G1);
      if (isinf (d0))
        d0 = 96 * 0.30103;
    }
  *reachable = d0 > 0.5 ? _adh_colloc_digits_reachable (20, d0) : 0;
  _adh_colloc_clear (&c0);
  _adh_colloc_clear (&c1);
  mpfr_clears (G0, G1, (mpfr_ptr) 0);
  return st;
}

int
_adh_colloc_load (adh_ball *G, int *reachable, long *degree,
                  adh_colloc *keep, const adh_material *m,
                  const adh_colloc_in *in, int digits)
{
  return _adh_colloc_approach (G, NULL, reachable, degree, keep, m, in,
                               NULL, digits);
}

/* d0 and d1 (the pair's Gd) into the ball Gd at the finer value, with
   twice their difference and the quadratures' estimates. */
static void
set_pair (adh_ball *B, const mpfr_t v0, const mpfr_t v1, const mpfr_t e0,
          const mpfr_t e1)
{
  mpfr_t r;
  mpfr_init2 (r, 64);
  mpfr_sub (r, v1, v0, MPFR_RNDA);
  mpfr_abs (r, r, MPFR_RNDU);
  mpfr_mul_2ui (r, r, 1, MPFR_RNDU);
  if (e0)
    {
      mpfr_add (r, r, e0, MPFR_RNDU);
      mpfr_add (r, r, e1, MPFR_RNDU);
    }
  mpfr_set_prec (B->mid, mpfr_get_prec (v1));
  adh_ball_set_fr_err (B, v1, r);
  mpfr_clear (r);
}

int
_adh_colloc_approach (adh_ball *G, adh_ball *Gd, int *reachable,
                      long *degree, adh_colloc *keep, const adh_material *m,
                      const adh_colloc_in *in, const adh_colloc_ap *ap,
                      int digits)
{
  mpfr_prec_t tb = adh_digits_to_bits (digits) + 24;
  mpfr_t G0, G1, D0, D1, e0, e1;
  adh_colloc c0;
  double d0, want = digits + 3;
  long J0 = 20;
  char *buf = malloc (ADH_STR_SIZE (digits));
  int st, done = 0;

  *reachable = 0;
  *degree = 0;
  if (buf == NULL)
    return ADH_ENOMEM;
  mpfr_inits2 (64, G0, G1, D0, D1, e0, e1, (mpfr_ptr) 0);
  _adh_colloc_init (&c0);
  /* the pilot: degrees 20 and 32, the coarse one's error about their
     difference */
  st = colloc_G (G0, &c0, m, in, 20, ADH_COLLOC_NODES_FIRST, work_prec (20, 96));
  if (st == ADH_OK)
    st = colloc_G (G1, keep, m, in, 32, ADH_COLLOC_NODES_SECOND,
                   work_prec (32, 128));
  d0 = st == ADH_OK ? _adh_strip_agreement (G0, G1) : 0;
  if (isinf (d0))
    d0 = 96 * 0.30103;   /* agreement to the pilot's precision */
  for (int attempt = 0; st == ADH_OK && attempt < 6; attempt++)
    {
      long J, J1;
      double agreed;
      if (!(d0 > 0.5))
        {
          st = ADH_EPREC;
          break;
        }
      J = degree_for (want, J0, d0);
      J1 = finer (J);
      *reachable = _adh_colloc_digits_reachable (J0, d0);
      if (J1 > ADH_COLLOC_DEGREE_LIMIT)
        {
          st = ADH_ELIMIT;
          break;
        }
      st = colloc_G (G0, &c0, m, in, J, ADH_COLLOC_NODES_FIRST,
                     work_prec (J, tb));
      if (st == ADH_OK)
        st = colloc_G (G1, keep, m, in, J1, ADH_COLLOC_NODES_SECOND,
                       work_prec (J1, tb + 32));
      if (st != ADH_OK)
        break;
      *degree = J1;
      agreed = _adh_strip_agreement (G0, G1);
      if (ap && agreed >= digits + 1)
        {
          /* the approach of each, at the same standard */
          mpfr_set_prec (D0, mpfr_get_prec (G0));
          mpfr_set_prec (D1, mpfr_get_prec (G1));
          st = colloc_Gd (D0, e0, &c0, ap, tb);
          if (st == ADH_OK)
            st = colloc_Gd (D1, e1, keep, ap, tb);
          if (st != ADH_OK)
            break;
          agreed = fmin (agreed, _adh_strip_agreement (D0, D1));
        }
      if (agreed >= digits + 1)
        {
          /* error bound: an estimate, twice the two values' difference
             (the coarse collocation's error is about their difference,
             the finer one's far below it), and the rounding of G1; Gd's
             the same with its quadratures' estimates */
          set_pair (G, G0, G1, NULL, NULL);
          if (ap)
            set_pair (Gd, D0, D1, e0, e1);
          if (adh_ball_get_str (buf, G, digits) == ADH_OK
              && (ap == NULL || adh_ball_get_str (buf, Gd, digits) == ADH_OK))
            {
              done = 1;
              break;
            }
          /* near a rounding boundary: two more digits */
          want += 2;
          continue;
        }
      /* the coarse error is about the difference: a new anchor */
      if (isfinite (agreed) && agreed > 0.5)
        J0 = J, d0 = agreed;
      else
        d0 *= 0.5;
      want += 1;
    }
  if (st == ADH_OK && !done)
    st = ADH_EPREC;
  _adh_colloc_clear (&c0);
  mpfr_clears (G0, G1, D0, D1, e0, e1, (mpfr_ptr) 0);
  free (buf);
  return st;
}
