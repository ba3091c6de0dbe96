/* quantity.c -- the load at one contact half-width: one chain of routes
   per model, and the checks of every call.

   The chains (adhcoef_strip.h, adh_strip_load):
   - half-plane: m a^2/(2 R delta_1), a rigorous ball;
   - (1.4), O((a/h)^2): the series with its second route
     (series-route.c); where it cannot fix the digits, the collocation
     in MPFR (colloc-load.c), cross-checked against the digits the series
     does fix; then a refusal that says how many digits both can have;
   - the strip: the long-double solver (adhcoef_solver.h).
   Whether a route can reach D digits is decided cheaply first: the
   series' cut is found from its terms' sizes at a low precision, the
   collocation's rate from a pilot pair of low degree, so that a refusal
   takes a fraction of a second even at a thousand digits. */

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
#include "strip/impl.h"

void
_adh_strip_cache_init (adh_strip *s)
{
  s->ser = NULL;
  s->ser_order = 0;
  for (int i = 0; i < ADH_STRIP_SERIES_KEPT; i++)
    {
      s->kept[i] = NULL;
      s->kept_order[i] = 0;
    }
  s->pt.valid = 0;
  mpq_init (s->pt.a);
  adh_ball_init (&s->pt.P2, 64);
  adh_ball_init (&s->pt.ratio, 64);
  s->pt.has_d = 0;
  s->pt.digits = 0;
  adh_ball_init (&s->pt.d, 64);
  adh_ball_init (&s->pt.S, 64);
  s->ac = NULL;
  s->ac_bits = 0;
}

void
_adh_strip_cache_clear (adh_strip *s)
{
  for (int i = 0; i < ADH_STRIP_SERIES_KEPT; i++)
    if (s->kept[i])
      {
        _adh_series_clear (s->kept[i]);
        free (s->kept[i]);
        s->kept[i] = NULL;
      }
  s->ser = NULL;
  mpq_clear (s->pt.a);
  adh_ball_clear (&s->pt.P2);
  adh_ball_clear (&s->pt.ratio);
  adh_ball_clear (&s->pt.d);
  adh_ball_clear (&s->pt.S);
  s->pt.valid = 0;
  s->pt.has_d = 0;
  if (s->ac)
    {
      _adh_approach_coefs_clear (s->ac);
      free (s->ac);
      s->ac = NULL;
    }
}

/* ---------------------------------------------------------------- */
/* Pieces every route needs.                                         */

/* a and a/h for messages: "a = 0.9 (a/h = 0.9)". */
const char *
_adh_strip_where (char *buf, size_t n, const adh_strip *s, const mpq_t a)
{
  mpfr_t x, e;
  mpfr_inits2 (64, x, e, (mpfr_ptr) 0);
  mpfr_set_q (x, a, MPFR_RNDN);
  if (s->model == ADH_STRIP_HALFPLANE)
    mpfr_snprintf (buf, n, "a = %.6Rg", x);
  else
    {
      mpfr_div_q (e, x, s->h, MPFR_RNDN);
      mpfr_snprintf (buf, n, "a = %.6Rg (a/h = %.4Rg)", x, e);
    }
  mpfr_clears (x, e, (mpfr_ptr) 0);
  return buf;
}

/* delta_1 as a ball at precision p (rounded to nearest: half an ulp). */
static int
delta1_ball (adh_ball *d1, const adh_material *m, mpfr_prec_t p)
{
  mpfr_t d, half;
  int inex, st;
  mpfr_init2 (d, p);
  mpfr_init2 (half, 2);
  st = adh_value (d, &inex, ADH_DELTA, 1, m, MPFR_RNDN);
  if (st == ADH_OK)
    {
      mpfr_set_ui_2exp (half, 1, mpfr_get_exp (d) - (mpfr_exp_t) p - 1,
                        MPFR_RNDU);
      if (inex == 0)
        mpfr_set_zero (half, 1);
      mpfr_set_prec (d1->mid, p);
      adh_ball_set_fr_err (d1, d, half);
    }
  mpfr_clears (d, half, (mpfr_ptr) 0);
  return st;
}

/* m a^2/(2R) = pi q a^2 as a ball at precision p. */
void
_adh_strip_scale (adh_ball *f, const adh_strip *s, const mpq_t a, mpfr_prec_t p)
{
  mpq_t q;
  mpq_init (q);
  (void) _adh_strip_mfac_q (q, &s->mat, s->E, s->R);
  mpq_mul (q, q, a);
  mpq_mul (q, q, a);
  mpfr_set_prec (f->mid, p);
  adh_ball_const_pi (f);
  adh_ball_mul_q (f, f, q);
  mpq_clear (q);
}

/* The half-plane's load, rigorous, rounding to D digits. */
int
_adh_strip_halfplane (adh_ball *P, adh_strip *s, const mpq_t a, int D)
{
  char *buf = malloc (ADH_STR_SIZE (D));
  adh_ball d1, f;
  adh_ziv z;
  mpfr_prec_t p0 = adh_target_bits_for_digits (D) + 16;
  int st;

  if (buf == NULL)
    return _adh_fail (ADH_ENOMEM, "the load: out of memory");
  adh_ball_init (&d1, 64);
  adh_ball_init (&f, 64);
  for (_adh_ziv_init (&z, p0, p0 / 2);;)
    {
      if ((st = delta1_ball (&d1, &s->mat, z.prec)) != ADH_OK)
        break;
      _adh_strip_scale (&f, s, a, z.prec);
      mpfr_set_prec (P->mid, z.prec);
      if ((st = adh_ball_div (P, &f, &d1)) != ADH_OK)
        break;
      /* error bound: pi and delta_1 to half an ulp, the rest exact */
      if ((st = adh_ball_get_str (buf, P, D)) != ADH_EROUND)
        break;
      if (!_adh_ziv_next (&z, 0))
        {
          st = ADH_EPREC;
          break;
        }
    }
  adh_ball_clear (&d1);
  adh_ball_clear (&f);
  free (buf);
  return st;
}

/* The series' state at `bits` for the model's order, its cut aimed at D
   digits, in the cache. */
int
_adh_strip_series_state (adh_strip *s, mpfr_prec_t bits, int D)
{
  int order = s->model == ADH_STRIP_ORDER2 ? 2 : 1, st = ADH_OK, i, last;
  mpfr_prec_t tol = adh_digits_to_bits (D) + 20;
  adh_series *ser;

  for (i = 0; i < ADH_STRIP_SERIES_KEPT; i++)
    {
      ser = s->kept[i];
      if (ser && ser->bits == bits && s->kept_order[i] == order
          && ser->tol_bits == tol)
        break;
    }
  if (i == ADH_STRIP_SERIES_KEPT)
    {
      /* a new state in place of the least recently used */
      last = ADH_STRIP_SERIES_KEPT - 1;
      if (s->kept[last])
        {
          _adh_series_clear (s->kept[last]);
          free (s->kept[last]);
          s->kept[last] = NULL;
        }
      if ((ser = malloc (sizeof *ser)) == NULL)
        {
          s->ser = s->kept[0];
          return ADH_ENOMEM;
        }
      st = _adh_series_init (ser, &s->mat, s->E, s->h, s->R, bits, s->K);
      if (st != ADH_OK)
        {
          /* not kept: the same request must fail the same way again */
          _adh_series_clear (ser);
          free (ser);
          s->ser = s->kept[0];
          s->ser_order = s->kept_order[0];
          return st;
        }
      ser->order = order;
      _adh_series_set_tol (ser, tol);
      i = last;
      s->kept[i] = ser;
      s->kept_order[i] = order;
    }
  /* to the front */
  for (; i > 0; i--)
    {
      s->kept[i] = s->kept[i - 1];
      s->kept_order[i] = s->kept_order[i - 1];
    }
  s->kept[0] = ser;
  s->kept_order[0] = order;
  s->ser = ser;
  s->ser_order = order;
  return st;
}

/* ---------------------------------------------------------------- */
/* The routes.                                                        */

/* The series route at D digits (series-route.c) in Ziv's loop; at most
   `attempts` precisions when another route can follow.  The first
   attempt, at no more than 40 digits' precision, already finds the cut
   (the terms' sizes do not depend on the precision): a series limited
   by its smallest term says so at once. */
static int
by_series (adh_ball *P2, adh_ball *ratio, adh_strip_result *res,
           adh_strip *s, const mpq_t a, int D, int attempts)
{
  mpfr_prec_t p0 = adh_target_bits_for_digits (D) + 8;
  mpfr_prec_t probe = adh_target_bits_for_digits (40) + 8;
  adh_series_point pt;
  adh_ziv z;
  int st = ADH_EROUND;

  if (probe < p0)
    {
      /* the cut, and whether the terms turn up first, at low cost */
      if ((st = _adh_strip_series_state (s, probe, D)) == ADH_OK
          && (st = _adh_series_prepare (s->ser, a)) == ADH_OK)
        {
          _adh_series_point_init (&pt, s->ser->prec);
          st = _adh_series_route (P2, ratio, res, s->ser, &pt, a, D);
          _adh_series_point_clear (&pt);
        }
      if (st == ADH_ELIMIT)
        return st;
    }
  memset (res, 0, sizeof *res);
  for (_adh_ziv_init (&z, p0, p0); attempts-- > 0;)
    {
      if ((st = _adh_strip_series_state (s, z.prec, D)) != ADH_OK
          || (st = _adh_series_prepare (s->ser, a)) != ADH_OK)
        break;
      _adh_series_point_init (&pt, s->ser->prec);
      st = _adh_series_route (P2, ratio, res, s->ser, &pt, a, D);
      /* more rows, where the cut ran out of terms rather than digits */
      while (st == ADH_SERIES_SHORT && s->ser_order == 1
             && _adh_series_grow (s->ser) == ADH_OK)
        st = _adh_series_route (P2, ratio, res, s->ser, &pt, a, D);
      if (st == ADH_SERIES_SHORT)
        st = ADH_ELIMIT;
      _adh_series_point_clear (&pt);
      /* error bound: the route's, for P2 and ratio; ADH_EROUND when
         one is undecided at this precision */
      if (st != ADH_EROUND || !_adh_ziv_next (&z, 0))
        break;
    }
  return st == ADH_EROUND ? ADH_EPREC : st;
}

/* The collocation's inputs X = mu a, B_j = 2 b_j (a/h)^2 from the series'
   state, at precision p. */
static void
colloc_inputs (adh_colloc_in *in, const adh_strip *s, const mpq_t a)
{
  mpq_t eta2;
  mpq_init (eta2);
  if (s->model == ADH_STRIP_HALFPLANE)
    mpfr_set_zero (in->X, 1);
  else
    {
      mpfr_mul_q (in->X, s->ser->mu.mid, a, MPFR_RNDN);
      mpq_div (eta2, a, s->h);
      mpq_mul (eta2, eta2, eta2);
      mpq_mul_2exp (eta2, eta2, 1);
    }
  if (s->model == ADH_STRIP_ORDER2)
    {
      mpfr_mul_q (in->B1, s->ser->b1x.mid, eta2, MPFR_RNDN);
      mpfr_mul_q (in->B2, s->ser->b2x.mid, eta2, MPFR_RNDN);
    }
  else
    mpfr_set_zero (in->B1, 1), mpfr_set_zero (in->B2, 1);
  mpq_clear (eta2);
}

/* The pilot of the collocation on the state's constants. */
static int
pilot (adh_strip *s, const mpq_t a, int *reach)
{
  adh_colloc_in in;
  int st;
  mpfr_inits2 (s->ser->prec, in.X, in.B1, in.B2, (mpfr_ptr) 0);
  colloc_inputs (&in, s, a);
  st = _adh_colloc_pilot (reach, &s->mat, &in);
  mpfr_clears (in.X, in.B1, in.B2, (mpfr_ptr) 0);
  return st;
}

/* The approach's inputs to the collocation at a, at precision p, from
   the handle's constants: L = ln(h/a) + C0, K1, X = mu a, q = 1 + tau^2;
   *err (64 bits) a bound of the constants' effect on Gd per unit of G,
   |dL| + |X| |dK1| + |dX| (|K1| + 2 |X| q). */
static int
colloc_ap_inputs (adh_colloc_ap *ap, mpfr_t err, adh_strip *s,
                  const mpq_t a, mpfr_prec_t p)
{
  adh_approach_w aw;
  adh_ball X;
  mpfr_t t, u;
  int st;

  adh_ball_init (&aw.L, p);
  adh_ball_init (&aw.K1, p);
  adh_ball_init (&aw.q, p);
  adh_ball_init (&X, p);
  mpfr_inits2 (64, t, u, (mpfr_ptr) 0);
  st = _adh_strip_approach_w (&aw, &X, s, a, p);
  if (st == ADH_OK)
    {
      mpfr_set (ap->L, aw.L.mid, MPFR_RNDN);
      mpfr_set (ap->K1, aw.K1.mid, MPFR_RNDN);
      mpfr_set (ap->X, X.mid, MPFR_RNDN);
      mpfr_set (ap->q, aw.q.mid, MPFR_RNDN);
      adh_ball_get_rad (err, &aw.L);
      adh_ball_get_rad (t, &aw.K1);
      adh_ball_abs_bound (u, &X);
      mpfr_mul (t, t, u, MPFR_RNDU);
      mpfr_add (err, err, t, MPFR_RNDU);
      adh_ball_abs_bound (t, &aw.q);
      mpfr_mul (t, t, u, MPFR_RNDU);
      mpfr_mul_2ui (t, t, 1, MPFR_RNDU);
      adh_ball_abs_bound (u, &aw.K1);
      mpfr_add (t, t, u, MPFR_RNDU);
      adh_ball_get_rad (u, &X);
      mpfr_mul (t, t, u, MPFR_RNDU);
      mpfr_add (err, err, t, MPFR_RNDU);
    }
  adh_ball_clear (&aw.L);
  adh_ball_clear (&aw.K1);
  adh_ball_clear (&aw.q);
  adh_ball_clear (&X);
  mpfr_clears (t, u, (mpfr_ptr) 0);
  return st;
}

/* The collocation at D digits (colloc-load.c), from the kernel constants
   of the series' state; keep (may be NULL) gets the finer solution; Gd
   (may be NULL: the load alone) the approach d/(a^2/(2R)) of (1.4). */
int
_adh_strip_colloc (adh_ball *P2, adh_ball *ratio, adh_ball *Gd,
                   adh_strip_result *res, adh_strip *s, const mpq_t a, int D,
                   adh_colloc *keep)
{
  mpfr_prec_t kb = adh_digits_to_bits (D) + 64, p;
  adh_colloc_in in;
  adh_colloc own;
  adh_ball G, f, d1, t;
  mpq_t eta2;
  char *buf = malloc (ADH_STR_SIZE (D));
  int st, reach = 0;
  long degree = 0;

  if (buf == NULL)
    return ADH_ENOMEM;
  if (s->model == ADH_STRIP_HALFPLANE)
    st = ADH_OK;   /* no mu, no b_j: no kernel constants */
  else if (s->ser == NULL || s->ser->bits < kb)
    {
      /* whether the collocation can reach D digits, from the pilot on the
         constants of the state there is (or of 40 digits), before the
         constants of D digits are computed */
      if (s->ser == NULL)
        st = _adh_strip_series_state (s, adh_target_bits_for_digits (40) + 8,
                                      D);
      else
        st = ADH_OK;
      if (st == ADH_OK && (st = pilot (s, a, &reach)) == ADH_OK
          && reach - 2 < D)
        {
          res->digits = reach - 2 < 0 ? 0 : reach - 2;
          free (buf);
          return ADH_ELIMIT;
        }
      if (st == ADH_OK)
        st = _adh_strip_series_state (s, kb, D);
    }
  else
    st = ADH_OK;
  p = s->ser && s->model != ADH_STRIP_HALFPLANE ? s->ser->prec : kb + 32;
  mpfr_inits2 (p, in.X, in.B1, in.B2, (mpfr_ptr) 0);
  adh_ball_init (&G, p);
  adh_ball_init (&f, p);
  adh_ball_init (&d1, p);
  adh_ball_init (&t, p);
  mpq_init (eta2);
  _adh_colloc_init (&own);
  if (st != ADH_OK)
    goto out;
  /* X = mu a, B_j = beta_j a^2 = 2 b_j (a/h)^2 */
  colloc_inputs (&in, s, a);
  if (s->model != ADH_STRIP_HALFPLANE)
    {
      mpq_div (eta2, a, s->h);
      mpq_mul (eta2, eta2, eta2);
      mpq_mul_2exp (eta2, eta2, 1);
    }
  if (Gd)
    {
      adh_colloc_ap ap;
      mpfr_t cerr;
      mpfr_inits2 (p, ap.L, ap.K1, ap.X, ap.q, (mpfr_ptr) 0);
      mpfr_init2 (cerr, 64);
      st = colloc_ap_inputs (&ap, cerr, s, a, p);
      if (st == ADH_OK)
        st = _adh_colloc_approach (&G, Gd, &reach, &degree,
                                   keep ? keep : &own, &s->mat, &in, &ap,
                                   D + 2);
      if (st == ADH_OK)
        {
          /* the constants' own error moves Gd by at most 2 G times cerr
             (Gd's derivatives in L, K1, X are 2 P^ times the factors) */
          adh_ball_abs_bound (ap.L, &G);
          mpfr_mul (cerr, cerr, ap.L, MPFR_RNDU);
          mpfr_mul_2ui (cerr, cerr, 1, MPFR_RNDU);
          adh_ball_add_error (Gd, cerr);
        }
      mpfr_clears (ap.L, ap.K1, ap.X, ap.q, cerr, (mpfr_ptr) 0);
    }
  else
    st = _adh_colloc_load (&G, &reach, &degree, keep ? keep : &own,
                           &s->mat, &in, D + 2);
  res->degree = degree;
  /* the pair was asked D + 2 digits of G, for P2's and ratio's rounding */
  reach -= 2;
  res->digits = reach >= D ? D - 1 : reach < 0 ? 0 : reach;
  if (st != ADH_OK)
    goto out;
  {
    /* the kernel constants' own error moves G by at most 4 times it (G
       varies by less than 4 per unit of X and of B_j over the models'
       range, measured when this was set: an estimate) */
    mpfr_t r, e;
    mpfr_inits2 (64, r, e, (mpfr_ptr) 0);
    mpfr_set_zero (r, 1);
    if (s->model != ADH_STRIP_HALFPLANE)
      adh_ball_get_rad (r, &s->ser->mu);
    mpfr_mul_q (r, r, a, MPFR_RNDU);
    if (s->model == ADH_STRIP_ORDER2)
      {
        adh_ball_get_rad (e, &s->ser->b1x);
        mpfr_mul_q (e, e, eta2, MPFR_RNDU);
        mpfr_add (r, r, e, MPFR_RNDU);
        adh_ball_get_rad (e, &s->ser->b2x);
        mpfr_mul_q (e, e, eta2, MPFR_RNDU);
        mpfr_add (r, r, e, MPFR_RNDU);
      }
    mpfr_mul_2ui (r, r, 2, MPFR_RNDU);
    adh_ball_add_error (&G, r);
    mpfr_clears (r, e, (mpfr_ptr) 0);
  }
  /* P2 = (m a^2/(2R)) G, ratio = delta_1 G */
  _adh_strip_scale (&f, s, a, mpfr_get_prec (G.mid));
  mpfr_set_prec (P2->mid, mpfr_get_prec (G.mid));
  adh_ball_mul (P2, &f, &G);
  if ((st = delta1_ball (&d1, &s->mat, mpfr_get_prec (G.mid))) != ADH_OK)
    goto out;
  mpfr_set_prec (ratio->mid, mpfr_get_prec (G.mid));
  adh_ball_mul (ratio, &d1, &G);
  /* error bound: G's two collocations and the constants', pi's and
     delta_1's roundings */
  if (adh_ball_get_str (buf, P2, D) != ADH_OK
      || adh_ball_get_str (buf, ratio, D) != ADH_OK)
    st = ADH_EROUND;
  res->routes = ADH_STRIP_ROUTE_COLLOCATION;
  res->basis = ADH_STRIP_DISCRETISATIONS;
  res->digits = D;
out:
  _adh_colloc_clear (&own);
  mpfr_clears (in.X, in.B1, in.B2, (mpfr_ptr) 0);
  adh_ball_clear (&G);
  adh_ball_clear (&f);
  adh_ball_clear (&d1);
  adh_ball_clear (&t);
  mpq_clear (eta2);
  free (buf);
  return st;
}

/* The strip by the long-double solver, D digits confirmed.  One solve
   gives G with the approach's Gd and Delta (about 3 % dearer than G
   alone): where those round too, d and the stiffness go to the point's
   cache beside P_2, so that a row of the load costs one solve, not two.
   Where the three confirm fewer digits than G alone, G alone. */
static int
by_solver_with (adh_ball *P2, adh_ball *ratio, adh_strip_result *res,
                adh_strip *s, const mpq_t a, int D, int with_d)
{
  mpfr_prec_t p = adh_target_bits_for_digits (ADH_SOLVER_DIGITS_LIMIT) + 32;
  char *buf = malloc (ADH_STR_SIZE (ADH_SOLVER_DIGITS_LIMIT + 2));
  adh_ball Gb, f, d1;
  mpfr_t G, gd, De, r;
  mpq_t eta;
  int st = ADH_ELIMIT, conf = 0, carried, got = 0;

  if (buf == NULL)
    return ADH_ENOMEM;
  mpq_init (eta);
  mpq_div (eta, a, s->h);
  carried = adh_solver_digits_carried (mpq_get_d (eta));
  mpfr_inits2 (p, G, gd, De, r, (mpfr_ptr) 0);
  adh_ball_init (&Gb, p);
  adh_ball_init (&f, p);
  adh_ball_init (&d1, p);
  res->routes = ADH_STRIP_ROUTE_SUPERPOSITION;
  res->basis = ADH_STRIP_DISCRETISATIONS;
  for (int d = D; d <= carried; d++)
    {
      st = with_d
        ? adh_solver_approach (G, gd, De, &conf, &s->mat, ADH_SOLVER_STRIP,
                               eta, d)
        : adh_solver_G (G, &conf, &s->mat, ADH_SOLVER_STRIP, eta, d);
      if (st != ADH_OK)
        break;
      if (!got)
        {
          /* error bound: an estimate, the two discretisations'
             agreement, |G - G'| < 10^-(conf + 1) |G| */
          mpfr_abs (r, G, MPFR_RNDU);
          mpfr_mul_d (r, r, pow (10.0, -(conf + 1)), MPFR_RNDU);
          adh_ball_set_fr_err (&Gb, G, r);
          _adh_strip_scale (&f, s, a, p);
          adh_ball_mul (P2, &f, &Gb);
          if ((st = delta1_ball (&d1, &s->mat, p)) != ADH_OK)
            break;
          adh_ball_mul (ratio, &d1, &Gb);
          got = adh_ball_get_str (buf, P2, D) == ADH_OK
                && adh_ball_get_str (buf, ratio, D) == ADH_OK;
        }
      if (got && !with_d)
        break;
      if (got && _adh_strip_approach_set (&s->pt.d, &s->pt.S, s, a, gd, De,
                                          conf, D) == ADH_OK)
        {
          memset (&s->pt.dres, 0, sizeof s->pt.dres);
          s->pt.dres.routes = ADH_STRIP_ROUTE_SUPERPOSITION;
          s->pt.dres.basis = ADH_STRIP_DISCRETISATIONS;
          s->pt.dres.digits = D;
          s->pt.has_d = 1;
          break;
        }
      /* near a rounding boundary (of P2, or of d and the stiffness once
         P2 stands, which keeps its balls): one digit more */
      st = ADH_EPREC;
    }
  if (got)
    st = ADH_OK;   /* P2 stood; d, if it did not, is the approach's to find */
  if (st == ADH_EPREC || st == ADH_ELIMIT)
    {
      res->digits = conf < carried ? conf : carried;
      if (res->digits >= D)
        res->digits = D - 1;
      st = ADH_ELIMIT;
    }
  res->degree = 0;
  mpfr_clears (G, gd, De, r, (mpfr_ptr) 0);
  adh_ball_clear (&Gb);
  adh_ball_clear (&f);
  adh_ball_clear (&d1);
  mpq_clear (eta);
  free (buf);
  return st;
}

static int
by_solver (adh_ball *P2, adh_ball *ratio, adh_strip_result *res,
           adh_strip *s, const mpq_t a, int D)
{
  int st = by_solver_with (P2, ratio, res, s, a, D, 1);
  if (st != ADH_OK && st != ADH_ENOMEM)
    {
      memset (res, 0, sizeof *res);
      st = by_solver_with (P2, ratio, res, s, a, D, 0);
    }
  return st;
}

/* ---------------------------------------------------------------- */
/* The chain.                                                         */

/* The series and the collocation must agree on the digits the series
   fixes: two routes for those. */
static int
cross_check (adh_strip *s, const mpq_t a, const adh_ball *P2, int dser)
{
  adh_ball Ps, rs;
  adh_strip_result r;
  int ok = 1;

  if (dser < 3)
    return ADH_OK;
  adh_ball_init (&Ps, 64);
  adh_ball_init (&rs, 64);
  memset (&r, 0, sizeof r);
  if (by_series (&Ps, &rs, &r, s, a, dser, 3) == ADH_OK)
    ok = _adh_strip_overlap (&Ps, P2);   /* the two balls must overlap */
  adh_ball_clear (&Ps);
  adh_ball_clear (&rs);
  return ok ? ADH_OK : ADH_EPREC;
}

/* P2 and ratio at a by the model's chain, into the cache. */
static int
compute_point (adh_strip *s, const mpq_t a, int D)
{
  adh_strip_point *pt = &s->pt;
  adh_strip_result *res = &pt->res;
  char w[96];
  int st, dser = 0;

  memset (res, 0, sizeof *res);
  pt->valid = 0;
  if (!(pt->digits == D && mpq_equal (pt->a, a)))
    pt->has_d = 0;
  switch (s->model)
    {
    case ADH_STRIP_HALFPLANE:
      st = _adh_strip_halfplane (&pt->P2, s, a, D);
      adh_ball_set_si (&pt->ratio, 1);
      res->routes = ADH_STRIP_ROUTE_CLOSED;
      res->basis = ADH_STRIP_PROOF;
      break;
    case ADH_STRIP_STRIP:
      st = by_solver (&pt->P2, &pt->ratio, res, s, a, D);
      if (st == ADH_ELIMIT)
        return _adh_fail (st, "load at %s: two discretisations of the "
                          "strip confirm %d digits here, not %d (the "
                          "long-double solver carries at most %d at this "
                          "a/h)", _adh_strip_where (w, sizeof w, s, a), res->digits, D,
                          adh_solver_digits_carried (mpq_get_d (s->h) > 0
                            ? mpq_get_d (a) / mpq_get_d (s->h) : 0));
      break;
    default:
      st = by_series (&pt->P2, &pt->ratio, res, s, a, D,
                      s->K > 0 ? 1000 : 3);
      if (st == ADH_OK || s->K > 0 || st == ADH_ENOMEM)
        break;
      dser = st == ADH_ELIMIT ? res->digits : 0;
      memset (res, 0, sizeof *res);
      st = _adh_strip_colloc (&pt->P2, &pt->ratio, NULL, res, s, a, D, NULL);
      if (st == ADH_OK && (st = cross_check (s, a, &pt->P2, dser)) != ADH_OK)
        return _adh_fail (st, "load at %s: the series and the collocation "
                          "of %s disagree within the %d digits the series "
                          "fixes", _adh_strip_where (w, sizeof w, s, a),
                          _adh_strip_model_words (s->model), dser);
      if (st == ADH_OK && dser >= 3)
        res->routes |= ADH_STRIP_ROUTE_SERIES;
      if (st != ADH_OK && st != ADH_ENOMEM)
        {
          int best = res->digits > dser ? res->digits : dser;
          if (s->model == ADH_STRIP_ORDER2 && best == 0)
            return _adh_fail (ADH_ERANGE, "load at %s: the O((a/h)^2) model "
                              "has no solution the collocation can confirm "
                              "here (its load grows without bound near a/h "
                              "= b_2^(-1/2), where the kernel 2 b_j z makes "
                              "its operator singular)",
                              _adh_strip_where (w, sizeof w, s, a));
          res->digits = best;
          return _adh_fail (ADH_ELIMIT, "load at %s: the routes confirm %d "
                            "digits of %s here, not %d (the series fixes %d, "
                            "the collocation of degree <= %d about %d); ask "
                            "for %d digits or fewer",
                            _adh_strip_where (w, sizeof w, s, a), best,
                            _adh_strip_model_words (s->model), D, dser,
                            ADH_COLLOC_DEGREE_LIMIT, res->digits, best);
        }
    }
  if (st == ADH_ELIMIT && s->K > 0)
    return _adh_fail (st, "load at %s: the closed form K = %ld does not fix "
                      "%d digits here", _adh_strip_where (w, sizeof w, s, a), s->K, D);
  if (st == ADH_ELIMIT)
    return _adh_fail (st, "load at %s: %s confirms %d digits here, not %d",
                      _adh_strip_where (w, sizeof w, s, a), _adh_strip_model_words (s->model),
                      res->digits, D);
  if (st == ADH_EPREC)
    return _adh_fail (st, "load at %s: not decided within the precision "
                      "cap", _adh_strip_where (w, sizeof w, s, a));
  if (st != ADH_OK)
    return _adh_fail (st, "load at %s: %s", _adh_strip_where (w, sizeof w, s, a),
                      adh_strerror (st));
  res->digits = D;
  mpq_set (pt->a, a);
  pt->digits = D;
  pt->valid = 1;
  return ADH_OK;
}

/* The checks of a call at a with D digits. */
int
_adh_strip_check_call (const adh_strip *s, const char *what, const mpq_t a, int D,
            int limit)
{
  int st = adh_strip_check (s);
  if (st != ADH_OK)
    return st;
  if (D < 1 || D > limit)
    return _adh_fail (ADH_ELIMIT, "digits: %d is beyond the limit (1 to %d)",
                      D, limit);
  if (mpq_sgn (a) <= 0)
    {
      char q[ADH_QUOTE_SIZE], v[64];
      gmp_snprintf (v, sizeof v, "%Qd", a);
      return _adh_fail (ADH_ERANGE, "%s: %s must be positive", what,
                        _adh_quote (q, v));
    }
  if (s->model != ADH_STRIP_HALFPLANE)
    {
      mpq_t t;
      int far;
      mpq_init (t);
      mpq_div (t, a, s->h);
      far = mpq_cmp_ui (t, ADH_STRIP_ETA_LIMIT, 1) > 0;
      if (far)
        {
          char w[96];
          mpq_clear (t);
          return _adh_fail (ADH_ERANGE, "%s: %s is beyond the solvers' reach "
                            "(a/h <= %d)", what, _adh_strip_where (w, sizeof w, s, a),
                            ADH_STRIP_ETA_LIMIT);
        }
      mpq_clear (t);
    }
  return ADH_OK;
}

/* mu a as a ball rounding to D digits (the kernel constants'). */
static int
mu_a (adh_ball *rop, adh_strip *s, const mpq_t a, int D)
{
  char *buf = malloc (ADH_STR_SIZE (D));
  adh_ziv z;
  mpfr_prec_t p0 = adh_target_bits_for_digits (D) + 8;
  int st;
  if (buf == NULL)
    return ADH_ENOMEM;
  for (_adh_ziv_init (&z, p0, p0);;)
    {
      if ((st = _adh_strip_series_state (s, z.prec, D)) != ADH_OK)
        break;
      mpfr_set_prec (rop->mid, s->ser->prec);
      adh_ball_mul_q (rop, &s->ser->mu, a);
      /* error bound: chi c_12's two evaluations, a and h exact */
      if ((st = adh_ball_get_str (buf, rop, D)) != ADH_EROUND
          || !_adh_ziv_next (&z, 0))
        break;
    }
  free (buf);
  return st;
}

/* The ball b at its precision into rop. */
static void
copy_ball (adh_ball *rop, const adh_ball *b)
{
  mpfr_set_prec (rop->mid, mpfr_get_prec (b->mid));
  adh_ball_set (rop, b);
}

int
adh_strip_load (adh_ball *rop, adh_strip_result *res, adh_strip *s,
                adh_strip_quantity q, const mpq_t a, int digits)
{
  adh_strip_result dummy;
  int st;

  if (res == NULL)
    res = &dummy;
  memset (res, 0, sizeof *res);
  if ((st = adh_strip_check_load (s, a, digits)) != ADH_OK)
    return st;
  switch (q)
    {
    case ADH_STRIP_P2_HALFPLANE:
      st = _adh_strip_halfplane (rop, s, a, digits);
      res->routes = ADH_STRIP_ROUTE_CLOSED;
      res->basis = ADH_STRIP_PROOF;
      res->digits = st == ADH_OK ? digits : 0;
      return st == ADH_OK ? st : _adh_fail (st, "the half-plane's load: %s",
                                            adh_strerror (st));
    case ADH_STRIP_MU_A:
      if (s->model == ADH_STRIP_HALFPLANE)
        return _adh_fail (ADH_ERANGE, "mu a: the half-plane has no mu "
                          "(mu = chi c_12/h)");
      st = mu_a (rop, s, a, digits);
      res->basis = ADH_STRIP_EVALUATIONS;
      res->routes = ADH_STRIP_ROUTE_QUADRATURE;
      res->digits = st == ADH_OK ? digits : 0;
      return st == ADH_OK ? st : _adh_fail (st, "mu a: %s", adh_strerror (st));
    case ADH_STRIP_P2:
    case ADH_STRIP_RATIO:
    case ADH_STRIP_APPROACH:
    case ADH_STRIP_STIFFNESS:
      break;
    default:
      return _adh_fail (ADH_ERANGE, "the load: %d is not a quantity of the "
                        "load", (int) q);
    }
  if (q == ADH_STRIP_APPROACH || q == ADH_STRIP_STIFFNESS)
    {
      /* the approach alone: its routes do not need the load's */
      if (!(s->pt.has_d && s->pt.digits == digits && mpq_equal (s->pt.a, a)))
        {
          if (!(s->pt.digits == digits && mpq_equal (s->pt.a, a)))
            {
              s->pt.valid = 0;
              mpq_set (s->pt.a, a);
              s->pt.digits = digits;
            }
          s->pt.has_d = 0;
          st = _adh_strip_approach (&s->pt.d, &s->pt.S, &s->pt.dres, s, a,
                                    digits);
          if (st != ADH_OK)
            {
              res->digits = s->pt.dres.digits;
              return st;
            }
          s->pt.has_d = 1;
        }
      *res = s->pt.dres;
      copy_ball (rop, q == ADH_STRIP_APPROACH ? &s->pt.d : &s->pt.S);
      return ADH_OK;
    }
  if (!(s->pt.valid && s->pt.digits == digits && mpq_equal (s->pt.a, a)))
    {
      st = compute_point (s, a, digits);
      if (st != ADH_OK)
        {
          res->digits = s->pt.res.digits;
          return st;
        }
    }
  *res = s->pt.res;
  copy_ball (rop, q == ADH_STRIP_P2 ? &s->pt.P2 : &s->pt.ratio);
  return ADH_OK;
}

/* The strip's solver carries so many digits at a/h (its arithmetic):
   a request beyond them is refused before any computation. */
static int
check_carried (const adh_strip *s, const mpq_t a, int digits, int spare)
{
  int carried;
  if (s->model != ADH_STRIP_STRIP)
    return ADH_OK;
  carried = adh_solver_digits_carried (mpq_get_d (a) / mpq_get_d (s->h));
  if (digits + spare > carried)
    return _adh_fail (ADH_ELIMIT, "digits: %d is beyond what the strip's "
                      "long-double solver carries (at most %d%s)", digits,
                      carried - spare, spare ? ", two digits kept for the "
                      "inverse's bracket" : "");
  return ADH_OK;
}

int
adh_strip_check_load (const adh_strip *s, const mpq_t a, int digits)
{
  int st = _adh_strip_check_call (s, "a", a, digits, ADH_STRIP_DIGITS_LIMIT);
  return st == ADH_OK ? check_carried (s, a, digits, 0) : st;
}

int
adh_strip_check_solve (const adh_strip *s, adh_strip_quantity q,
                       const mpq_t value, int digits)
{
  mpq_t zero;
  int st;
  if ((st = adh_strip_check (s)) != ADH_OK)
    return st;
  if (q != ADH_STRIP_P2 && q != ADH_STRIP_APPROACH)
    return _adh_fail (ADH_ERANGE, "the inverse: only the load P2 and the "
                      "approach d are solved for a");
  if (q == ADH_STRIP_APPROACH && (st = adh_strip_check_approach (s)) != ADH_OK)
    return st;
  if (digits < 1 || digits > ADH_STRIP_DIGITS_LIMIT - 2)
    return _adh_fail (ADH_ELIMIT, "digits: %d is beyond the inverse's limit "
                      "(1 to %d: the bracket asks two digits more of the "
                      "loads)", digits, ADH_STRIP_DIGITS_LIMIT - 2);
  if (mpq_sgn (value) <= 0)
    {
      char qt[ADH_QUOTE_SIZE], v[64];
      gmp_snprintf (v, sizeof v, "%Qd", value);
      return _adh_fail (ADH_ERANGE, "%s: %s must be positive",
                        q == ADH_STRIP_APPROACH ? "approach" : "load",
                        _adh_quote (qt, v));
    }
  mpq_init (zero);
  st = check_carried (s, zero, digits, 2);
  mpq_clear (zero);
  return st;
}

int
adh_strip_check_table (long count, int digits)
{
  if (count < 1 || count > ADH_STRIP_TABLE_COUNT_LIMIT)
    return _adh_fail (ADH_ELIMIT, "a: %ld points is beyond the limit (1 to "
                      "%ld)", count, ADH_STRIP_TABLE_COUNT_LIMIT);
  if ((double) count * digits > ADH_STRIP_TABLE_COST_LIMIT)
    return _adh_fail (ADH_ELIMIT, "a: %ld points at %d digits is beyond the "
                      "cost limit (points times digits <= 2e6)", count,
                      digits);
  return ADH_OK;
}

int
adh_strip_check_order (long order)
{
  if (order != 1 && order != 2)
    return _adh_fail (ADH_ERANGE, "order: %ld is neither 1 (the paper's "
                      "model) nor 2 (the O((a/h)^2) model beside it)", order);
  return ADH_OK;
}
