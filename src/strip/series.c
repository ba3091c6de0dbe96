/* series.c -- the physical problem by the series: a strip (E, nu, h)
   and a punch R.

   Units: E any pressure unit, h, R, a one length unit; the load is per
   unit length of the punch, in E times length.  Plane strain:
   m = pi E/(2 (1 - nu^2)); plane stress: m = pi E/2 (with kappa =
   (3 - nu)/(1 + nu)); with kappa given, nu = (3 - kappa)/4 (plane
   strain).  mu = chi c_12/h.  What is verified how:
   - E, h, R, a, nu, kappa are exact rationals; m/(2R) is pi times an
     exact rational (pi correctly rounded, its half ulp in the radius);
   - chi c_12 comes from the quadrature of constants.c at two precisions
     and two forms of its integral; its radius is the larger of their
     estimated errors and their difference, times 2^ADH_CONST_SAFETY_BITS
     (the same standard as `adhcoef constants`);
   - G(mu a) is the ball of load.c: verified terms, the series cut by
     _adh_series_cut with its estimate in the radius (argued, and
     confirmed by the closed form in series-route.c). */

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
#include "strip/impl.h"

static void
nu_factor (mpq_t f, const adh_material *m)
{
  /* f = 1/(1 - nu^2) (plane strain) or 1 (plane stress) */
  mpq_t nu;
  mpq_init (nu);
  if (m->input == ADH_INPUT_NU)
    mpq_set (nu, m->given);
  else
    {
      /* nu = (3 - kappa)/4 */
      mpq_set_ui (nu, 3, 1);
      mpq_sub (nu, nu, m->kappa);
      mpq_set_ui (f, 4, 1);
      mpq_div (nu, nu, f);
    }
  if (m->input == ADH_INPUT_NU && m->plane == ADH_PLANE_STRESS)
    mpq_set_ui (f, 1, 1);
  else
    {
      mpq_mul (nu, nu, nu);
      mpq_set_ui (f, 1, 1);
      mpq_sub (f, f, nu);
      mpq_inv (f, f);
    }
  mpq_clear (nu);
}

int
_adh_strip_mfac_q (mpq_t q, const adh_material *m, const mpq_t E,
                   const mpq_t R)
{
  if (m->input == ADH_INPUT_TAU && !m->kappa_exact)
    return ADH_ERANGE;
  nu_factor (q, m);
  mpq_mul (q, q, E);
  mpq_div (q, q, R);
  mpq_div_2exp (q, q, 2);
  return ADH_OK;
}

/* chi c_12, b_1, b_2 and c_2 at precision prec as balls, checked as
   above (c_2 for the approach: the same quadrature makes it). */
static int
kernel_balls (adh_ball *chi_c12, adh_ball *b1, adh_ball *b2, adh_ball *c2,
              const adh_material *m, mpfr_prec_t prec)
{
  mpfr_t v1[ADH_KERNEL_N], e1[ADH_KERNEL_N], v2[ADH_KERNEL_N], e2[ADH_KERNEL_N];
  int st1, st2, st = ADH_OK;
  const int which[4] = { ADH_STRIP_CHI_C12, ADH_STRIP_B1, ADH_STRIP_B2,
                         ADH_STRIP_C2 };
  adh_ball *out[4] = { chi_c12, b1, b2, c2 };

  for (int j = 0; j < ADH_KERNEL_N; j++)
    {
      mpfr_init2 (v1[j], prec);
      mpfr_init2 (v2[j], prec + 64);
      mpfr_init2 (e1[j], 64);
      mpfr_init2 (e2[j], 64);
    }
  st1 = _adh_const_eval (v1, e1, m, prec, ADH_CONST_FORM_HALFLINE);
  st2 = _adh_const_eval (v2, e2, m, prec + 64, ADH_CONST_FORM_SPLIT);
  if (st1 == ADH_ENOMEM || st2 == ADH_ENOMEM)
    st = ADH_ENOMEM;
  else if (st1 != ADH_OK || st2 != ADH_OK)
    st = ADH_EPREC;
  for (int k = 0; k < 4 && st == ADH_OK; k++)
    {
      int i = which[k];
      st = _adh_const_accept (out[k], v1[i], e1[i], v2[i], e2[i], 0, NULL);
      if (st == ADH_EROUND)
        st = ADH_EPREC;
    }
  for (int j = 0; j < ADH_KERNEL_N; j++)
    mpfr_clears (v1[j], v2[j], e1[j], e2[j], (mpfr_ptr) 0);
  return st;
}

int
_adh_series_init (adh_series *st, const adh_material *m, const mpq_t E,
                const mpq_t h, const mpq_t R, mpfr_prec_t bits, long K)
{
  mpq_t f;
  adh_ball pi;
  int s;

  st->prec = bits + 32;
  st->bits = bits;
  st->K = K;
  st->ser = NULL;
  st->xmax = 0;
  st->order = 1;
  st->o2 = NULL;
  st->o2_amax = 0;
  st->log_tol = -((double) bits + 8) * ADH_LN2;
  st->tol_bits = 0;
  adh_material_init (&st->mat);
  adh_material_set (&st->mat, m);
  mpq_inits (st->E, st->h, st->R, f, (mpq_ptr) 0);
  mpq_set (st->E, E);
  mpq_set (st->h, h);
  mpq_set (st->R, R);
  adh_ball_init (&st->chi_c12, st->prec);
  adh_ball_init (&st->mfac, st->prec);
  adh_ball_init (&st->mu, st->prec);
  adh_ball_init (&st->delta1, st->prec);
  adh_ball_init (&st->b1x, st->prec);
  adh_ball_init (&st->b2x, st->prec);
  adh_ball_init (&st->c2x, st->prec);
  adh_ball_init (&pi, st->prec);
  /* m/(2R) = pi f; a material given by tau is the caller's to refuse */
  (void) _adh_strip_mfac_q (f, m, E, R);
  adh_ball_const_pi (&pi);
  adh_ball_mul_q (&st->mfac, &pi, f);
  adh_ball_clear (&pi);
  mpq_clear (f);
  s = kernel_balls (&st->chi_c12, &st->b1x, &st->b2x, &st->c2x, m,
                    st->prec);
  st->b2 = mpfr_get_d (st->b2x.mid, MPFR_RNDN);
  if (s == ADH_OK)
    {
      mpq_t ih;
      mpq_init (ih);
      mpq_inv (ih, h);
      adh_ball_mul_q (&st->mu, &st->chi_c12, ih);
      mpq_clear (ih);
    }
  return s;
}

void
_adh_series_set_tol (adh_series *st, mpfr_prec_t tol_bits)
{
  st->tol_bits = tol_bits;
  st->log_tol = -((double) tol_bits + 8) * ADH_LN2;
}

void
_adh_series_clear (adh_series *st)
{
  _adh_load_series_free (st->ser);
  _adh_order2_free (st->o2);
  adh_ball_clear (&st->b1x);
  adh_ball_clear (&st->b2x);
  adh_ball_clear (&st->c2x);
  adh_material_clear (&st->mat);
  mpq_clears (st->E, st->h, st->R, (mpq_ptr) 0);
  adh_ball_clear (&st->chi_c12);
  adh_ball_clear (&st->mfac);
  adh_ball_clear (&st->mu);
  adh_ball_clear (&st->delta1);
}

/* An upper bound of |mu| a as a double. */
static double
x_upper (const adh_series *st, const mpq_t a)
{
  mpfr_t t;
  double d;
  mpfr_init2 (t, 64);
  adh_ball_abs_bound (t, &st->mu);
  mpfr_mul_q (t, t, a, MPFR_RNDU);
  d = mpfr_get_d (t, MPFR_RNDU);
  mpfr_clear (t);
  return d * (1 + 1e-12);
}

/* The order-2 series for 0 < a <= amax (with some room). */
static int
prepare_order2 (adh_series *st, const mpq_t amax)
{
  adh_order2_input in;
  double a = mpq_get_d (amax) * (1 + 1e-12);
  mpq_t t;
  int s;

  if (st->o2 != NULL && a <= st->o2_amax)
    return ADH_OK;
  _adh_order2_free (st->o2);
  st->o2 = NULL;
  adh_ball *b[] = { &in.m, &in.inv_R, &in.mu, &in.beta1, &in.beta2 };
  for (int i = 0; i < 5; i++)
    adh_ball_init (b[i], st->prec);
  mpq_init (t);
  /* m = 2 R (m/(2R)), beta_j = 2 b_j/h^2 */
  mpq_mul_2exp (t, st->R, 1);
  adh_ball_mul_q (&in.m, &st->mfac, t);
  mpq_inv (t, st->R);
  adh_ball_set_q (&in.inv_R, t);
  adh_ball_set (&in.mu, &st->mu);
  in.tol_bits = st->tol_bits;
  mpq_mul (t, st->h, st->h);
  mpq_inv (t, t);
  mpq_mul_2exp (t, t, 1);
  adh_ball_mul_q (&in.beta1, &st->b1x, t);
  adh_ball_mul_q (&in.beta2, &st->b2x, t);
  mpq_clear (t);
  s = _adh_order2_new (&st->o2, &st->mat, &in, st->bits, a * 1.0625);
  if (s == ADH_ERANGE || s == ADH_ELIMIT)   /* the room was too much */
    s = _adh_order2_new (&st->o2, &st->mat, &in, st->bits, a);
  else
    a *= 1.0625;
  if (s == ADH_OK)
    st->o2_amax = a;
  for (int i = 0; i < 5; i++)
    adh_ball_clear (b[i]);
  return s;
}

/* Do the stored rows let both routes be cut at |x| <= X? */
static int
rows_enough (const adh_series *st, double X)
{
  adh_ball x, G;
  mpfr_t t;
  int s1, s2;

  adh_ball_init (&x, 64);
  adh_ball_init (&G, st->prec);
  mpfr_init2 (t, 64);
  mpfr_set_d (t, X, MPFR_RNDU);
  mpfr_mul_2si (t, t, -1, MPFR_RNDU);
  adh_ball_set_fr_err (&x, t, t);   /* [0, X] */
  s1 = _adh_load_G_series (&G, NULL, st->ser, &x, st->log_tol, 0);
  s2 = st->K > 0 ? ADH_OK
    : _adh_load_G_closed (&G, NULL, st->ser, &x, st->log_tol, 0, 1);
  mpfr_clear (t);
  adh_ball_clear (&x);
  adh_ball_clear (&G);
  return (s1 == ADH_OK || s1 == ADH_EROUND)
    && (s2 == ADH_OK || s2 == ADH_EROUND);
}

int
_adh_series_prepare (adh_series *st, const mpq_t amax)
{
  double x = x_upper (st, amax);
  long nrows;
  int s;

  if (st->order == 2 && (s = prepare_order2 (st, amax)) != ADH_OK)
    return s;
  if (st->ser != NULL && (st->K > 0 || x <= st->xmax))
    return ADH_OK;
  /* a little room, so that a range or a solve rarely rebuilds */
  x *= 1.0625;
  nrows = st->ser ? 2 * _adh_load_series_count (st->ser) : 48;
  if (st->K > 0)
    nrows = st->K + 1;
  for (;;)
    {
      _adh_load_series_free (st->ser);
      st->ser = NULL;
      s = _adh_load_series_new (&st->ser, &st->mat, st->bits, nrows);
      if (s != ADH_OK)
        return s;
      if (st->K > 0 || rows_enough (st, x))
        break;
      if (nrows > ADH_LOAD_TERMS_LIMIT)
        return ADH_ELIMIT;
      nrows = 2 * nrows > ADH_LOAD_TERMS_LIMIT + 2 ? ADH_LOAD_TERMS_LIMIT + 2
        : 2 * nrows;
    }
  st->xmax = x;
  _adh_load_series_delta1 (&st->delta1, st->ser);
  return ADH_OK;
}

int
_adh_series_grow (adh_series *st)
{
  long nrows = 2 * _adh_load_series_count (st->ser) + 2;
  adh_load_series *s;
  int r;
  if (st->K > 0 || nrows > ADH_LOAD_TERMS_LIMIT + 2)
    return ADH_ELIMIT;
  if ((r = _adh_load_series_new (&s, &st->mat, st->bits, nrows)) != ADH_OK)
    return r;
  _adh_load_series_free (st->ser);
  st->ser = s;
  return ADH_OK;
}

int
_adh_series_G_closed (adh_ball *G, adh_trunc *tr, adh_series *st,
                    const adh_ball *x)
{
  return _adh_load_G_closed (G, tr, st->ser, x, st->log_tol, 0,
                            ADH_LOAD_FORM_P);
}

int
_adh_series_load (adh_series_point *pt, adh_series *st, const mpq_t a, int form)
{
  adh_ball a2;
  mpq_t q;
  int s;

  if ((s = _adh_series_prepare (st, a)) != ADH_OK)
    return s;
  mpq_init (q);
  adh_ball_init (&a2, st->prec);
  /* x = mu a */
  adh_ball_mul_q (&pt->x, &st->mu, a);
  if (st->K > 0)
    s = _adh_load_G_closed (&pt->ratio, &pt->trunc, st->ser, &pt->x,
                           st->log_tol, st->K, form);
  else
    s = _adh_load_G_series (&pt->ratio, &pt->trunc, st->ser, &pt->x,
                           st->log_tol, form);
  pt->terms = pt->trunc.N;
  if (s == ADH_OK)
    {
      /* P2 = (m/(2R)) a^2 G, P2_halfplane = (m/(2R)) a^2/delta_1,
         ratio = delta_1 G */
      mpq_mul (q, a, a);
      adh_ball_mul_q (&a2, &st->mfac, q);
      adh_ball_mul (&pt->P2, &a2, &pt->ratio);
      s = adh_ball_div (&pt->P2_hp, &a2, &st->delta1);
      adh_ball_mul (&pt->ratio, &pt->ratio, &st->delta1);
      mpq_div (q, a, st->h);
      adh_ball_set_q (&pt->eta, q);
      if (st->order == 2)
        {
          /* its failure is the caller's to handle (series-route.c has a
             second route), not the load's */
          adh_trunc t2;
          t2.N = 0;
          pt->status_o2 = _adh_order2_load (&pt->P2_o2, &t2, st->o2, a, 0);
          pt->terms_o2 = t2.N;
        }
    }
  adh_ball_clear (&a2);
  mpq_clear (q);
  return s;
}

void
_adh_series_point_init (adh_series_point *pt, mpfr_prec_t prec)
{
  adh_ball_init (&pt->x, prec);
  adh_ball_init (&pt->P2, prec);
  adh_ball_init (&pt->P2_hp, prec);
  adh_ball_init (&pt->ratio, prec);
  adh_ball_init (&pt->eta, prec);
  adh_ball_init (&pt->a, prec);
  adh_ball_init (&pt->P2_o2, prec);
  pt->terms_o2 = 0;
  pt->terms = 0;
  pt->trunc.N = 0;
  pt->trunc.log_err = -INFINITY;
  pt->trunc.limited = 0;
}

void
_adh_series_point_clear (adh_series_point *pt)
{
  adh_ball_clear (&pt->x);
  adh_ball_clear (&pt->P2);
  adh_ball_clear (&pt->P2_hp);
  adh_ball_clear (&pt->ratio);
  adh_ball_clear (&pt->eta);
  adh_ball_clear (&pt->a);
  adh_ball_clear (&pt->P2_o2);
}

/* Is the verified P2 ball of pt strictly below (dir < 0) or above P? */
static int
ball_vs (const adh_ball *b, const mpq_t P, int dir)
{
  mpfr_t t, r;
  int ok;
  mpfr_init2 (t, mpfr_get_prec (b->mid) + 64);
  mpfr_init2 (r, 64);
  adh_ball_get_rad (r, b);
  if (dir < 0)
    {
      mpfr_add (t, b->mid, r, MPFR_RNDU);
      ok = mpfr_cmp_q (t, P) < 0;
    }
  else
    {
      mpfr_sub (t, b->mid, r, MPFR_RNDD);
      ok = mpfr_cmp_q (t, P) > 0;
    }
  mpfr_clears (t, r, (mpfr_ptr) 0);
  return ok;
}

/* The approximate load and its derivative in a at a (midpoints), for
   Newton: order 1 from the series cut at mu a, order 2 from its series. */
static int
approx (mpfr_t f, mpfr_t df, adh_series *st, const mpfr_t a)
{
  mpfr_prec_t p = mpfr_get_prec (f);
  mpfr_t G, dG, x, t;
  int s = ADH_OK;

  if (st->order == 2)
    {
      _adh_order2_approx (f, df, st->o2, a);
      return ADH_OK;
    }
  mpfr_inits2 (p, G, dG, x, t, (mpfr_ptr) 0);
  mpfr_mul (x, st->mu.mid, a, MPFR_RNDN);
  {
    adh_ball xb, Gb;
    adh_trunc tr;
    adh_ball_init (&xb, p);
    adh_ball_init (&Gb, p);
    mpfr_set (xb.mid, x, MPFR_RNDN);
    if (st->K > 0)
      tr.N = st->K - 1;
    else
      s = _adh_load_G_series (&Gb, &tr, st->ser, &xb, st->log_tol, 0);
    adh_ball_clear (&xb);
    adh_ball_clear (&Gb);
    if (s != ADH_OK && s != ADH_EROUND)
      goto out;
    s = ADH_OK;
    _adh_load_G_approx (G, dG, st->ser, x, tr.N);
  }
  /* f = mfac a^2 G, f' = mfac a (2 G + x G') */
  mpfr_mul (f, a, a, MPFR_RNDN);
  mpfr_mul (f, f, G, MPFR_RNDN);
  mpfr_mul (f, f, st->mfac.mid, MPFR_RNDN);
  mpfr_mul (df, x, dG, MPFR_RNDN);
  mpfr_mul_2ui (t, G, 1, MPFR_RNDN);
  mpfr_add (df, df, t, MPFR_RNDN);
  mpfr_mul (df, df, a, MPFR_RNDN);
  mpfr_mul (df, df, st->mfac.mid, MPFR_RNDN);
out:
  mpfr_clears (G, dG, x, t, (mpfr_ptr) 0);
  return s;
}

int
_adh_series_solve (adh_series_point *pt, adh_series *st, const mpq_t P)
{
  mpfr_prec_t p = st->prec;
  mpfr_t a, f, df, t;
  mpq_t q, alo, ahi;
  int s = ADH_OK, found = 0;
  const adh_ball *Pb = st->order == 2 ? &pt->P2_o2 : &pt->P2;

  mpfr_inits2 (p, a, f, df, t, (mpfr_ptr) 0);
  mpq_inits (q, alo, ahi, (mpq_ptr) 0);
  /* the frictionless a = sqrt(P/(m/(2R))) to start (G varies by a few
     per cent), then Newton with the midpoints */
  mpfr_set_q (a, P, MPFR_RNDN);
  mpfr_div (a, a, st->mfac.mid, MPFR_RNDN);
  mpfr_sqrt (a, a, MPFR_RNDN);
  for (int it = 0; it < 200; it++)
    {
      mpfr_get_q (q, a);
      mpq_set_ui (alo, 9, 8);            /* room for the iterates */
      mpq_mul (q, q, alo);
      if (mpq_cmp (q, st->h) >= 0)
        mpq_set (q, st->h);
      if ((s = _adh_series_prepare (st, q)) != ADH_OK)
        goto done;
      if ((s = approx (f, df, st, a)) != ADH_OK)
        goto done;
      mpfr_sub_q (f, f, P, MPFR_RNDN);
      if (mpfr_sgn (df) <= 0)
        {
          s = ADH_ERANGE;
          goto done;
        }
      mpfr_div (t, f, df, MPFR_RNDN);
      mpfr_sub (a, a, t, MPFR_RNDN);
      if (mpfr_sgn (a) <= 0 || mpfr_cmp_q (a, st->h) >= 0)
        {
          s = ADH_ERANGE;
          goto done;
        }
      if (mpfr_zero_p (t)
          || mpfr_get_exp (t) < mpfr_get_exp (a) - (mpfr_exp_t) p + 8)
        {
          found = 1;
          break;
        }
    }
  if (!found)
    {
      s = ADH_EPREC;
      goto done;
    }
  /* bracket: P_2(a (1 - eps)) < P < P_2(a (1 + eps)), verified; the
     continuity of P_2 puts a root between */
  s = ADH_EROUND;
  for (mpfr_exp_t k = (mpfr_exp_t) st->bits + 4; k > (mpfr_exp_t) st->bits / 2;
       k -= 16)
    {
      mpfr_set_ui_2exp (t, 1, -k, MPFR_RNDN);
      mpfr_ui_sub (t, 1, t, MPFR_RNDN);
      mpfr_mul (f, a, t, MPFR_RNDD);
      mpfr_get_q (alo, f);
      mpfr_set_ui_2exp (t, 1, -k, MPFR_RNDN);
      mpfr_add_ui (t, t, 1, MPFR_RNDN);
      mpfr_mul (f, a, t, MPFR_RNDU);
      mpfr_get_q (ahi, f);
      if ((s = _adh_series_load (pt, st, alo, ADH_LOAD_FORM_217)) != ADH_OK)
        goto done;
      if (!ball_vs (Pb, P, -1))
        {
          s = ADH_EROUND;
          continue;
        }
      if ((s = _adh_series_load (pt, st, ahi, ADH_LOAD_FORM_217)) != ADH_OK)
        goto done;
      if (!ball_vs (Pb, P, +1))
        {
          s = ADH_EROUND;
          continue;
        }
      /* the root as a ball: the midpoint of the bracket, half its width */
      mpq_add (q, alo, ahi);
      mpq_div_2exp (q, q, 1);
      adh_ball_set_q (&pt->a, q);
      mpq_sub (q, ahi, alo);
      mpq_div_2exp (q, q, 1);
      mpfr_set_q (t, q, MPFR_RNDU);
      adh_ball_add_error (&pt->a, t);
      /* and the rest of the row at the midpoint, for the table */
      mpq_add (q, alo, ahi);
      mpq_div_2exp (q, q, 1);
      s = _adh_series_load (pt, st, q, ADH_LOAD_FORM_217);
      if (s == ADH_OK)
        {
          /* uniqueness: P_2 increases on [0, a_hi] */
          double lo;
          if (st->order == 2)
            lo = _adh_order2_slope_lower (st->o2, mpq_get_d (ahi) * (1 + 1e-9));
          else
            {
              mpfr_t X;
              mpfr_init2 (X, 64);
              adh_ball_abs_bound (X, &st->mu);
              mpfr_mul_q (X, X, ahi, MPFR_RNDU);
              lo = _adh_load_slope_lower (st->ser, mpfr_get_d (X, MPFR_RNDU),
                                         st->K);
              mpfr_clear (X);
            }
          if (!(lo > 0))
            s = ADH_ERANGE;
        }
      break;
    }
done:
  mpfr_clears (a, f, df, t, (mpfr_ptr) 0);
  mpq_clears (q, alo, ahi, (mpq_ptr) 0);
  return s;
}
