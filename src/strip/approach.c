/* approach.c -- the approach d (how far the punch's tip has moved
   towards the base) and the stiffness dP_2/dd at one contact half-width,
   for every model with a base (docs/math.md, "The approach").

   Each increment of the contact is the stick flat punch on [-c, c] with
   the model's kernels, which moves the punch by delta(c) per unit load,
   so d = int_0^a w(c) delta(c) dc (w = dP_2/dc) and dP_2/dd = 1/delta(a).
   For (1.4) delta has a closed form (approach-constants.c),
       m delta(c) = ln(h/c) + C0 - mu c K1 - (mu c)^2 (1 + tau^2)/2,
   and d follows from the load's own routes:
   - the series (2.19) integrated term by term (load.c, _adh_load_Gd),
     cut as the load's, AND the closed form (2.22) integrated the same
     way with its own K: two routes that must round alike;
   - where the series cannot fix the digits, the collocation in MPFR
     (colloc-load.c: two discretisations that must agree on the load and
     on d), cross-checked against the digits the series does fix;
   - the O((a/h)^2) model and the strip: the long-double solver
     (adhcoef_solver.h), which finds delta(c) from the flat punch's
     traction and the model's kernels themselves, two discretisations.
   The stiffness of (1.4) is m/delta(a) from the closed form and the
   constants (two evaluations); of the others, the solver's. */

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
#include <string.h>
#include "adhcoef_solver.h"
#include "strip/impl.h"

/* The approach's constants at bits or more, cached in the handle; c_2
   and chi c_12 from the series' state when it holds them at bits (the
   load has just made them). */
static int
coefs_at (adh_strip *s, mpfr_prec_t bits)
{
  int st, have = s->ser && s->ser->prec >= bits;
  if (s->ac && s->ac_bits >= bits)
    return ADH_OK;
  if (s->ac == NULL)
    {
      if ((s->ac = malloc (sizeof *s->ac)) == NULL)
        return ADH_ENOMEM;
      _adh_approach_coefs_init (s->ac, bits + 32);
    }
  st = _adh_approach_coefs (s->ac, &s->mat, bits,
                            have ? &s->ser->c2x : NULL,
                            have ? &s->ser->chi_c12 : NULL);
  if (st != ADH_OK)
    {
      _adh_approach_coefs_clear (s->ac);
      free (s->ac);
      s->ac = NULL;
      return st;
    }
  s->ac_bits = bits;
  return ADH_OK;
}

int
_adh_strip_approach_w (adh_approach_w *aw, adh_ball *X, adh_strip *s,
                       const mpq_t a, mpfr_prec_t p)
{
  adh_ball t;
  mpfr_t l, e;
  mpq_t q;
  int st;

  if ((st = coefs_at (s, p)) != ADH_OK)
    return st;
  adh_ball_init (&t, p);
  mpfr_inits2 (p, l, e, (mpfr_ptr) 0);
  mpq_init (q);
  /* L = ln(h/a) + C0: the log rounded to nearest, half an ulp */
  mpq_div (q, s->h, a);
  mpfr_set_q (l, q, MPFR_RNDN);
  mpfr_log (l, l, MPFR_RNDN);
  /* (a = h: ln 1 = 0 exactly, and a zero has no exponent to take) */
  if (mpfr_zero_p (l))
    mpfr_set_zero (e, 1);
  else
    mpfr_set_ui_2exp (e, 1, mpfr_get_exp (l) - (mpfr_exp_t) p, MPFR_RNDU);
  mpfr_set_prec (aw->L.mid, p);
  adh_ball_set_fr_err (&aw->L, l, e);
  adh_ball_add (&aw->L, &aw->L, &s->ac->C0);
  mpfr_set_prec (aw->K1.mid, p);
  adh_ball_set (&aw->K1, &s->ac->K1);
  /* q = 1 + tau^2 */
  mpfr_set_prec (aw->q.mid, p);
  adh_ball_mul (&aw->q, &s->ac->tau, &s->ac->tau);
  adh_ball_set_si (&t, 1);
  adh_ball_add (&aw->q, &aw->q, &t);
  /* X = mu a = chi c_12 a/h */
  mpq_div (q, a, s->h);
  mpfr_set_prec (X->mid, p);
  adh_ball_mul_q (X, &s->ac->chi_c12, q);
  adh_ball_clear (&t);
  mpfr_clears (l, e, (mpfr_ptr) 0);
  mpq_clear (q);
  return ADH_OK;
}

/* d = (a^2/(2R)) Gd (d may be Gd). */
static void
scale_d (adh_ball *d, const adh_ball *Gd, const adh_strip *s, const mpq_t a)
{
  mpq_t q;
  mpq_init (q);
  mpq_mul (q, a, a);
  mpq_div (q, q, s->R);
  mpq_div_2exp (q, q, 1);
  if (d != Gd)
    mpfr_set_prec (d->mid, mpfr_get_prec (Gd->mid));
  adh_ball_mul_q (d, Gd, q);
  mpq_clear (q);
}

/* m = 2 pi R (m/(2 pi R)) as a ball at precision p. */
static void
m_ball (adh_ball *m, const adh_strip *s, mpfr_prec_t p)
{
  mpq_t q;
  mpq_init (q);
  (void) _adh_strip_mfac_q (q, &s->mat, s->E, s->R);
  mpq_mul (q, q, s->R);
  mpq_mul_2exp (q, q, 1);
  mpfr_set_prec (m->mid, p);
  adh_ball_const_pi (m);
  adh_ball_mul_q (m, m, q);
  mpq_clear (q);
}

/* (1.4) by its series at the state's precision: d from the two routes'
   Gd accepted at D digits, or the status (ADH_EROUND: refine;
   ADH_ELIMIT: res->digits the digits a limited route fixes;
   ADH_SERIES_SHORT). */
static int
series_once (adh_ball *d, adh_strip_result *res, adh_strip *s,
             const mpq_t a, int D, char *buf)
{
  adh_series *ser = s->ser;
  mpfr_prec_t p = ser->prec;
  adh_approach_w aw;
  adh_ball x, G, g1, g2;
  adh_trunc tr, trc;
  double lim = -INFINITY;
  int st;

  adh_ball_init (&aw.L, p);
  adh_ball_init (&aw.K1, p);
  adh_ball_init (&aw.q, p);
  adh_ball_init (&x, p);
  adh_ball_init (&G, p);
  adh_ball_init (&g1, p);
  adh_ball_init (&g2, p);
  if ((st = _adh_strip_approach_w (&aw, &x, s, a, p)) != ADH_OK)
    goto out;
  /* x = mu a from the series' own mu, as its load has it */
  adh_ball_mul_q (&x, &ser->mu, a);
  if (s->K > 0)
    {
      /* the modified punch: its closed form alone */
      st = _adh_load_G_closed (&G, &trc, ser->ser, &x, ser->log_tol, s->K,
                               ADH_LOAD_FORM_217);
      if (st == ADH_OK)
        st = _adh_load_Gd (&g2, ser->ser, &x, &aw, trc.N - 1, trc.N,
                           trc.log_err);
      if (st == ADH_OK)
        {
          scale_d (&g2, &g2, s, a);
          st = _adh_accept (d, &g2, &g2, 0, D, buf);
        }
      res->routes = ADH_STRIP_ROUTE_CLOSED_FORM;
      res->basis = ADH_STRIP_EVALUATIONS;
      res->K = s->K;
      goto out;
    }
  st = _adh_load_G_series (&G, &tr, ser->ser, &x, ser->log_tol,
                           ADH_LOAD_FORM_217);
  if (st == ADH_OK)
    st = _adh_load_G_closed (&G, &trc, ser->ser, &x, ser->log_tol, 0,
                             ADH_LOAD_FORM_217);
  if (st == ADH_ELIMIT)
    st = ADH_SERIES_SHORT;
  if (st != ADH_OK)
    goto out;
  if (tr.limited)
    lim = tr.log_err;
  if (trc.limited)
    lim = fmax (lim, trc.log_err);
  /* error bound: each route's ball (terms, constants, the cut's estimate
     times the largest weight) */
  st = _adh_load_Gd (&g1, ser->ser, &x, &aw, tr.N, 0, tr.log_err);
  if (st == ADH_OK)
    st = _adh_load_Gd (&g2, ser->ser, &x, &aw, trc.N - 1, trc.N,
                       trc.log_err);
  res->terms = tr.N;
  res->K = trc.N;
  res->routes = ADH_STRIP_ROUTE_SERIES | ADH_STRIP_ROUTE_CLOSED_FORM;
  res->basis = ADH_STRIP_ROUTES;
  if (st == ADH_OK)
    {
      scale_d (&g1, &g1, s, a);
      scale_d (&g2, &g2, s, a);
      st = _adh_accept (d, &g1, &g2, 0, D, buf);
    }
  if (st != ADH_OK && st != ADH_ENOMEM && lim > -INFINITY)
    {
      /* a route at its smallest term, relative to Gd */
      mpfr_t l;
      double ll;
      mpfr_init2 (l, 64);
      adh_ball_abs_bound (l, &aw.L);
      ll = log (2 + mpfr_get_d (l, MPFR_RNDU));
      mpfr_clear (l);
      res->digits = _adh_strip_digits_for (lim + ll - _adh_strip_log_abs (&G), D);
      st = ADH_ELIMIT;
    }
  else if (st == ADH_EPREC)
    st = ADH_ELIMIT;
out:
  adh_ball_clear (&aw.L);
  adh_ball_clear (&aw.K1);
  adh_ball_clear (&aw.q);
  adh_ball_clear (&x);
  adh_ball_clear (&G);
  adh_ball_clear (&g1);
  adh_ball_clear (&g2);
  return st;
}

/* (1.4) by the series in Ziv's loop, at most `attempts` precisions.  The
   series' cut is relative to G: where d is much smaller than the load's
   scale, its cut is asked the digits d's size costs. */
static int
by_series (adh_ball *d, adh_strip_result *res, adh_strip *s, const mpq_t a,
           int D, int attempts)
{
  char *buf = malloc (ADH_STR_SIZE (D));
  /* first at the load's own precision and cut (the state the load's
     series has just used, kept), then with guard digits */
  int extra = 0, st = ADH_EROUND;
  adh_ziv z;

  if (buf == NULL)
    return ADH_ENOMEM;
  for (_adh_ziv_init (&z, adh_target_bits_for_digits (D + extra) + 8,
                      adh_target_bits_for_digits (D) / 2 + 8);
       attempts-- > 0;)
    {
      if ((st = _adh_strip_series_state (s, z.prec, D + extra)) != ADH_OK
          || (st = _adh_series_prepare (s->ser, a)) != ADH_OK)
        break;
      memset (res, 0, sizeof *res);
      st = series_once (d, res, s, a, D, buf);
      while (st == ADH_SERIES_SHORT && _adh_series_grow (s->ser) == ADH_OK)
        st = series_once (d, res, s, a, D, buf);
      if (st == ADH_SERIES_SHORT)
        st = ADH_ELIMIT;
      if (st != ADH_EROUND || !_adh_ziv_next (&z, 0))
        break;
      extra = 2;
      /* d small beside the load's scale a^2/(2R): its size in digits
         more for the cut */
      if (!mpfr_zero_p (d->mid))
        {
          mpq_t q;
          double r;
          mpq_init (q);
          mpq_mul (q, a, a);
          mpq_div (q, q, s->R);
          r = -log10 (fabs (mpfr_get_d (d->mid, MPFR_RNDN)) * 2
                      / mpq_get_d (q));
          mpq_clear (q);
          if (r > 0 && r < 1e4)
            extra = 2 + (int) ceil (r);
        }
    }
  free (buf);
  return st == ADH_EROUND ? ADH_EPREC : st;
}

/* (1.4) by the collocation: d beside the load, its Gd asked two digits
   more again where d does not round (the scale moves the boundary). */
static int
by_colloc (adh_ball *d, adh_strip_result *res, adh_strip *s, const mpq_t a,
           int D)
{
  char *buf = malloc (ADH_STR_SIZE (D));
  adh_ball P2, ratio;
  int st = ADH_ENOMEM;

  adh_ball_init (&P2, 64);
  adh_ball_init (&ratio, 64);
  for (int extra = 0; buf != NULL && extra <= 2; extra += 2)
    {
      memset (res, 0, sizeof *res);
      st = _adh_strip_colloc (&P2, &ratio, d, res, s, a, D + extra, NULL);
      if (st != ADH_OK)
        break;
      scale_d (d, d, s, a);
      if (adh_ball_get_str (buf, d, D) == ADH_OK)
        break;
      st = ADH_EPREC;
    }
  if (st == ADH_ELIMIT && res->digits > D)
    res->digits = D - 1;
  adh_ball_clear (&P2);
  adh_ball_clear (&ratio);
  free (buf);
  return st;
}

/* The series' ball of d and the collocation's must overlap on the
   digits the series fixes. */
static int
cross_check (adh_strip *s, const mpq_t a, const adh_ball *dc, int dser)
{
  adh_ball g;
  adh_strip_result r;
  int ok = 1;
  if (dser < 3)
    return ADH_OK;
  adh_ball_init (&g, 64);
  if (by_series (&g, &r, s, a, dser, 3) == ADH_OK)
    ok = _adh_strip_overlap (&g, dc);
  adh_ball_clear (&g);
  return ok ? ADH_OK : ADH_EPREC;
}

/* The stiffness of (1.4), m/Delta(a), Delta = L - X K1 - X^2 q/2, the
   constants' balls through the formula, rounding to D digits. */
static int
paper_stiffness (adh_ball *S, adh_strip *s, const mpq_t a, int D)
{
  char *buf = malloc (ADH_STR_SIZE (D));
  mpfr_prec_t p0 = adh_target_bits_for_digits (D) + 16;
  adh_approach_w aw;
  adh_ball X, t, De, m;
  adh_ziv z;
  int st = ADH_OK;

  if (buf == NULL)
    return ADH_ENOMEM;
  adh_ball_init (&aw.L, p0);
  adh_ball_init (&aw.K1, p0);
  adh_ball_init (&aw.q, p0);
  adh_ball_init (&X, p0);
  adh_ball_init (&t, p0);
  adh_ball_init (&De, p0);
  adh_ball_init (&m, p0);
  for (_adh_ziv_init (&z, p0, p0 / 2);;)
    {
      mpfr_set_prec (t.mid, z.prec);
      mpfr_set_prec (De.mid, z.prec);
      if ((st = _adh_strip_approach_w (&aw, &X, s, a, z.prec)) != ADH_OK)
        break;
      adh_ball_mul (&t, &X, &aw.K1);
      adh_ball_sub (&De, &aw.L, &t);
      adh_ball_mul (&t, &X, &X);
      adh_ball_mul (&t, &t, &aw.q);
      adh_ball_mul_2si (&t, &t, -1);
      adh_ball_sub (&De, &De, &t);
      m_ball (&m, s, z.prec);
      mpfr_set_prec (S->mid, z.prec);
      /* error bound: the constants' balls (two evaluations), the log's
         and pi's roundings */
      if ((st = adh_ball_div (S, &m, &De)) == ADH_OK)
        st = adh_ball_get_str (buf, S, D);
      if (st != ADH_EROUND)
        break;
      if (!_adh_ziv_next (&z, 0))
        {
          st = ADH_EPREC;
          break;
        }
    }
  adh_ball_clear (&aw.L);
  adh_ball_clear (&aw.K1);
  adh_ball_clear (&aw.q);
  adh_ball_clear (&X);
  adh_ball_clear (&t);
  adh_ball_clear (&De);
  adh_ball_clear (&m);
  free (buf);
  return st;
}


/* d and the stiffness from one answer of the long-double solver (Gd and
   Delta = m delta(a), conf digits confirmed by two discretisations):
   ADH_OK when both round to D digits, ADH_EPREC when one does not.  The
   load's solver route (quantity.c) asks the solver for all three at once
   and keeps these beside P_2. */
int
_adh_strip_approach_set (adh_ball *d, adh_ball *S, const adh_strip *s,
                         const mpq_t a, const mpfr_t gd, const mpfr_t De,
                         int conf, int D)
{
  mpfr_prec_t p = mpfr_get_prec (gd);
  char *buf = malloc (ADH_STR_SIZE (ADH_SOLVER_DIGITS_LIMIT + 2));
  adh_ball Db, m;
  mpfr_t r;
  int st = ADH_EPREC;

  if (buf == NULL)
    return ADH_ENOMEM;
  mpfr_init2 (r, 64);
  adh_ball_init (&Db, p);
  adh_ball_init (&m, p);
  /* error bound: an estimate, the two discretisations' agreement,
     |x - x'| < 10^-(conf + 1) |x| */
  mpfr_abs (r, gd, MPFR_RNDU);
  mpfr_mul_d (r, r, pow (10.0, -(conf + 1)), MPFR_RNDU);
  mpfr_set_prec (d->mid, p);
  adh_ball_set_fr_err (d, gd, r);
  scale_d (d, d, s, a);
  mpfr_abs (r, De, MPFR_RNDU);
  mpfr_mul_d (r, r, pow (10.0, -(conf + 1)), MPFR_RNDU);
  adh_ball_set_fr_err (&Db, De, r);
  m_ball (&m, s, p);
  mpfr_set_prec (S->mid, p);
  if (adh_ball_div (S, &m, &Db) == ADH_OK
      && adh_ball_get_str (buf, d, D) == ADH_OK
      && adh_ball_get_str (buf, S, D) == ADH_OK)
    st = ADH_OK;
  mpfr_clear (r);
  adh_ball_clear (&Db);
  adh_ball_clear (&m);
  free (buf);
  return st;
}

/* The O((a/h)^2) model and the strip: the solver's d and m/Delta(a), D
   digits confirmed by two discretisations. */
static int
by_solver (adh_ball *d, adh_ball *S, adh_strip_result *res, adh_strip *s,
           const mpq_t a, int D)
{
  adh_solver_kernel k = s->model == ADH_STRIP_STRIP ? ADH_SOLVER_STRIP
                                                    : ADH_SOLVER_ORDER2;
  mpfr_prec_t p = adh_target_bits_for_digits (ADH_SOLVER_DIGITS_LIMIT) + 32;
  mpfr_t G, gd, De;
  mpq_t eta;
  int st = ADH_ELIMIT, conf = 0, carried;

  mpq_init (eta);
  mpq_div (eta, a, s->h);
  carried = adh_solver_digits_carried (mpq_get_d (eta));
  mpfr_inits2 (p, G, gd, De, (mpfr_ptr) 0);
  res->routes = ADH_STRIP_ROUTE_SUPERPOSITION;
  res->basis = ADH_STRIP_DISCRETISATIONS;
  for (int dg = D; dg <= carried; dg++)
    {
      st = adh_solver_approach (G, gd, De, &conf, &s->mat, k, eta, dg);
      if (st != ADH_OK)
        break;
      st = _adh_strip_approach_set (d, S, s, a, gd, De, conf, D);
      if (st != ADH_EPREC)
        break;          /* else near a rounding boundary: one digit more */
    }
  if (st == ADH_EPREC || st == ADH_ELIMIT)
    {
      res->digits = conf < carried ? conf : carried;
      if (res->digits >= D)
        res->digits = D - 1;
      st = ADH_ELIMIT;
    }
  mpfr_clears (G, gd, De, (mpfr_ptr) 0);
  mpq_clear (eta);
  return st;
}

int
_adh_strip_approach (adh_ball *d, adh_ball *S, adh_strip_result *res,
                     adh_strip *s, const mpq_t a, int D)
{
  char w[96];
  int st, dser = 0;

  memset (res, 0, sizeof *res);
  if ((st = adh_strip_check_approach (s)) != ADH_OK)
    return st;
  if (s->model != ADH_STRIP_PAPER)
    {
      st = by_solver (d, S, res, s, a, D);
      if (st == ADH_ELIMIT)
        {
          return _adh_fail (st, "approach at %s: two discretisations of %s "
                            "confirm %d digits here, not %d (the "
                            "long-double solver carries at most %d)",
                            _adh_strip_where (w, sizeof w, s, a),
                            _adh_strip_model_words (s->model), res->digits, D,
                            adh_solver_digits_carried (mpq_get_d (a)
                                                       / mpq_get_d (s->h)));
        }
    }
  else
    {
      st = by_series (d, res, s, a, D, s->K > 0 ? 1000 : 4);
      if (st != ADH_OK && s->K == 0 && st != ADH_ENOMEM)
        {
          dser = st == ADH_ELIMIT ? res->digits : 0;
          st = by_colloc (d, res, s, a, D);
          if (st == ADH_OK && (st = cross_check (s, a, d, dser)) != ADH_OK)
            {
              return _adh_fail (st, "approach at %s: the series and the "
                                "collocation of (1.4) disagree within the "
                                "%d digits the series fixes",
                                _adh_strip_where (w, sizeof w, s, a), dser);
            }
          if (st == ADH_OK && dser >= 3)
            res->routes |= ADH_STRIP_ROUTE_SERIES;
          if (st != ADH_OK && st != ADH_ENOMEM)
            {
              int best = res->digits > dser ? res->digits : dser;
              res->digits = best;
              return _adh_fail (ADH_ELIMIT, "approach at %s: the routes "
                                "confirm %d digits of (1.4)'s d here, not "
                                "%d; ask for %d digits or fewer",
                                _adh_strip_where (w, sizeof w, s, a), best,
                                D, best);
            }
        }
      if (st == ADH_OK)
        st = paper_stiffness (S, s, a, D);
    }
  if (st == ADH_ELIMIT)
    return _adh_fail (st, "approach at %s: %s confirms %d digits of d "
                      "here, not %d", _adh_strip_where (w, sizeof w, s, a),
                      _adh_strip_model_words (s->model), res->digits, D);
  if (st == ADH_EPREC || st == ADH_EROUND)
    return _adh_fail (ADH_EPREC, "approach at %s: not decided within the "
                      "precision cap", _adh_strip_where (w, sizeof w, s, a));
  if (st != ADH_OK)
    return _adh_fail (st, "approach at %s: %s",
                      _adh_strip_where (w, sizeof w, s, a), adh_strerror (st));
  res->digits = D;
  return ADH_OK;
}

int
adh_strip_check_approach (const adh_strip *s)
{
  int st = adh_strip_check (s);
  if (st != ADH_OK)
    return st;
  if (s->model == ADH_STRIP_HALFPLANE)
    return _adh_fail (ADH_ERANGE, "the approach: the half-plane has none "
                      "(its displacement grows like ln|x| at infinity: d "
                      "is finite only over a base, at a depth h)");
  return ADH_OK;
}

int
_adh_strip_approach_law (mpfr_t rop, adh_strip *s, const mpq_t a,
                         const mpfr_t P2)
{
  adh_ball b[ADH_STRIP_CONST_N], m;
  mpfr_t t;
  mpq_t q;
  int st;

  if (!adh_strip_const_defined (&s->mat, ADH_STRIP_C1_APPROACH))
    return _adh_fail (ADH_ERANGE, "the approach's law: C_1 is not defined "
                      "at tau >= 1");
  for (int i = 0; i < ADH_STRIP_CONST_N; i++)
    adh_ball_init (&b[i], 64);
  adh_ball_init (&m, 64);
  mpfr_init2 (t, 64);
  mpq_init (q);
  st = adh_strip_constants (b, &s->mat, 6);
  if (st == ADH_OK)
    {
      /* (P2/m) (ln(h/a) + C + C_1 a/h) */
      mpq_div (q, s->h, a);
      mpfr_set_q (t, q, MPFR_RNDN);
      mpfr_log (t, t, MPFR_RNDN);
      mpfr_add (t, t, b[ADH_STRIP_C_APPROACH].mid, MPFR_RNDN);
      mpq_inv (q, q);
      mpfr_mul_q (rop, b[ADH_STRIP_C1_APPROACH].mid, q, MPFR_RNDN);
      mpfr_add (t, t, rop, MPFR_RNDN);
      m_ball (&m, s, 64);
      mpfr_div (rop, P2, m.mid, MPFR_RNDN);
      mpfr_mul (rop, rop, t, MPFR_RNDN);
    }
  for (int i = 0; i < ADH_STRIP_CONST_N; i++)
    adh_ball_clear (&b[i]);
  adh_ball_clear (&m);
  mpfr_clear (t);
  mpq_clear (q);
  return st;
}
