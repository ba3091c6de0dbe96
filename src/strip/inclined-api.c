/* inclined-api.c -- the inclined load as one call: the checks, the
   routes, the digits they confirm.

   The half-plane: beta and G by the increments (2F1) and by the final
   state (2.7), each Ziv-refined until both round alike (_adh_accept);
   (1.4): the two systems of inclined.c, the increments and the final
   state, each by collocation, at discretisations that differ in the
   degree, the quadrature's step and the precision (the final state's
   failing, the increments at both); the second value with twice the
   difference as its radius, and the radius of mu a (chi c_12 by
   quadrature) carried through |dG/d(mu a)| <= 2.  The number of terms
   and the step for D digits were measured (nu = 1/3 and 0, L = 0.3):
   the quadrature's error falls about 2.25 digits per unit of 1/step,
   the collocation's at a rate that falls with a/h and tau; a pair that
   does not agree is retried with both scaled by the digits it missed,
   twice. */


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
#include "strip/impl.h"

#define INCL_ATTEMPTS 3
/* The largest degree of the coarser collocation: its pair costs a few
   seconds; a request that needs more is refused with the digits the
   pair did confirm (nu = 0 and -1/2 at a/h near 2). */
#define INCL_DEGREE_LIMIT 40
#define INCL_SAFETY_BITS 8

static int
shear_check (const mpq_t L)
{
  mpq_t lim, l;
  int far;
  mpq_inits (lim, l, (mpq_ptr) 0);
  mpq_abs (l, L);
  (void) mpq_set_str (lim, ADH_STRIP_SHEAR_LIMIT, 10);
  far = mpq_cmp (l, lim) > 0;
  mpq_clears (lim, l, (mpq_ptr) 0);
  if (far)
    {
      char q[ADH_QUOTE_SIZE], v[64];
      gmp_snprintf (v, sizeof v, "%Qd", L);
      return _adh_fail (ADH_ERANGE, "shear: L = %s is beyond the range "
                        "checked (|L| <= %s: further out the solution may "
                        "not be unique, nor the pressure positive)",
                        _adh_quote (q, v), ADH_STRIP_SHEAR_LIMIT);
    }
  return ADH_OK;
}

int
adh_strip_check_inclined (const adh_strip *s, const mpq_t L, const mpq_t a,
                          int digits)
{
  int st = _adh_strip_check_call (s, "the inclined load", a, digits,
                                  ADH_STRIP_INCLINED_DIGITS_LIMIT);
  if (st != ADH_OK)
    return st;
  if (s->model == ADH_STRIP_STRIP)
    {
      /* the long-double solver's digits (solver-inclined.c) */
      int carried = adh_solver_digits_carried (mpq_get_d (a)
                                               / mpq_get_d (s->h));
      if (digits > carried)
        return _adh_fail (ADH_ELIMIT, "the inclined load: the strip's "
                          "long-double solver carries at most %d digits "
                          "(%d asked)", carried, digits);
    }
  if (s->K != 0)
    return _adh_fail (ADH_ERANGE, "the inclined load: the closed form "
                      "(2.22) is the symmetric punch's; give no K");
  return shear_check (L);
}

/* tau at precision p (a rigorous ball's midpoint: far below the
   collocation's digits). */
static int
tau_at (mpfr_t tau, const adh_material *m, int D)
{
  adh_ball e[ADH_STRIP_ENGINE_N];
  int st;
  for (int i = 0; i < ADH_STRIP_ENGINE_N; i++)
    adh_ball_init (&e[i], mpfr_get_prec (tau));
  st = adh_strip_engine_constants (e, m, D);
  if (st == ADH_OK)
    mpfr_set (tau, e[ADH_STRIP_TAU].mid, MPFR_RNDN);
  for (int i = 0; i < ADH_STRIP_ENGINE_N; i++)
    adh_ball_clear (&e[i]);
  return st;
}

/* A route's (beta, G) at -L into those at L (the mirror x -> -x: beta(L)
   = 1/beta(-L), G(L) = G(-L)/beta(-L)^2), err (bounding both errors)
   carried: d(1/b) = db/b^2, d(G/b^2) = dG/b^2 + 2 G db/b^3, doubled. */
static void
mirror (mpfr_t beta, mpfr_t G, mpfr_t err)
{
  mpfr_t t;
  mpfr_init2 (t, 64);
  mpfr_div (t, G, beta, MPFR_RNDU);
  mpfr_abs (t, t, MPFR_RNDU);
  mpfr_mul_2ui (t, t, 1, MPFR_RNDU);
  mpfr_add_ui (t, t, 1, MPFR_RNDU);
  mpfr_mul (err, err, t, MPFR_RNDU);
  mpfr_div (err, err, beta, MPFR_RNDU);
  mpfr_div (err, err, beta, MPFR_RNDU);
  mpfr_mul_2ui (err, err, 1, MPFR_RNDU);
  mpfr_div (G, G, beta, MPFR_RNDN);
  mpfr_div (G, G, beta, MPFR_RNDN);
  mpfr_ui_div (beta, 1, beta, MPFR_RNDN);
  mpfr_clear (t);
}

/* The half-plane's beta and G as balls rounding to D digits.  For L > 0
   both routes solve the mirror problem at -L, whose root beta > 1 lies
   far from the fold of the branch (at nu = -0.8 the branch turns back at
   L = 0.42, beta = 0.55 at L = 0.3: the iterations from beta ~ 1 find no
   root there, or the fold's other one). */
static int
halfplane (adh_ball *beta, adh_ball *G, const adh_material *m,
           const mpfr_t L, int D)
{
  char *buf = malloc (ADH_STR_SIZE (D + 2));
  mpfr_t tau, b1, G1, e1, b2, G2, e2, Lm;
  adh_ball x, y;
  adh_ziv z;
  mpfr_prec_t p0 = adh_target_bits_for_digits (D + 2) + 32;
  int st;

  if (buf == NULL)
    return ADH_ENOMEM;
  if (adh_material_tau_is_zero (m))
    {
      /* tau = 0: the kernel is even in x, so b = a and G = 1 (Hertz)
         exactly, whatever L; the final state's (2.7) is then singular.
         At p0 bits: results() multiplies at G's precision */
      mpfr_set_prec (beta->mid, p0);
      mpfr_set_prec (G->mid, p0);
      adh_ball_set_si (beta, 1);
      adh_ball_set_si (G, 1);
      free (buf);
      return ADH_OK;
    }
  adh_ball_init (&x, 64);
  adh_ball_init (&y, 64);
  mpfr_inits2 (64, tau, b1, G1, e1, b2, G2, e2, (mpfr_ptr) 0);
  mpfr_init2 (Lm, mpfr_get_prec (L));
  mpfr_abs (Lm, L, MPFR_RNDN);
  mpfr_neg (Lm, Lm, MPFR_RNDN);                      /* -|L| */
  for (_adh_ziv_init (&z, p0, p0 / 2);;)
    {
      mpfr_set_prec (tau, z.prec);
      if ((st = tau_at (tau, m, D + 8)) != ADH_OK
          || (st = _adh_incl_hp_closed (b1, G1, e1, tau, Lm, z.prec)) != ADH_OK
          || (st = _adh_incl_hp_static (b2, G2, e2, tau, Lm, z.prec, b1)) != ADH_OK)
        break;
      if (mpfr_sgn (L) > 0)
        mirror (b1, G1, e1), mirror (b2, G2, e2);
      mpfr_set_prec (x.mid, z.prec);
      mpfr_set_prec (y.mid, z.prec);
      adh_ball_set_fr_err (&x, b2, e2);
      adh_ball_set_fr_err (&y, b1, e1);
      st = _adh_accept (beta, &x, &y, INCL_SAFETY_BITS, D + 2, buf);
      if (st == ADH_OK)
        {
          adh_ball_set_fr_err (&x, G2, e2);
          adh_ball_set_fr_err (&y, G1, e1);
          st = _adh_accept (G, &x, &y, INCL_SAFETY_BITS, D + 2, buf);
        }
      if (st != ADH_EROUND || !_adh_ziv_next (&z, 0))
        break;
    }
  mpfr_clears (tau, b1, G1, e1, b2, G2, e2, Lm, (mpfr_ptr) 0);
  adh_ball_clear (&x);
  adh_ball_clear (&y);
  free (buf);
  return st;
}

/* The finer value with radius 2 |difference| + 2 |rad mu a| into r. */
static void
ball_of (adh_ball *r, const mpfr_t fine, const mpfr_t coarse,
         const mpfr_t erad)
{
  mpfr_t d;
  mpfr_init2 (d, 64);
  mpfr_sub (d, fine, coarse, MPFR_RNDA);
  mpfr_abs (d, d, MPFR_RNDU);
  mpfr_add (d, d, erad, MPFR_RNDU);
  mpfr_mul_2ui (d, d, 1, MPFR_RNDU);
  mpfr_set_prec (r->mid, mpfr_get_prec (fine));
  adh_ball_set_fr_err (r, fine, d);
  mpfr_clear (d);
}

/* One collocation with the law's judgement of its path: the P1 of its
   route into P1 (law only). */
static int
colloc_law (mpfr_t b, mpfr_t G, mpfr_t P1, double *coef, const mpfr_t tau,
            const mpfr_t L, const mpfr_t eps, const double *hp, int sys,
            long N, double steps, mpfr_prec_t p, _adh_incl_law *law,
            const mpfr_t *eb)
{
  int st = _adh_incl_colloc_coef (b, G, coef, tau, L, eps, hp, sys, N, steps,
                                  p, law, eb);
  if (st == ADH_OK && law)
    {
      st = _adh_incl_law_slope (law, law->wdN, law->at);
      mpfr_set_prec (P1, mpfr_get_prec (law->P1));
      mpfr_set (P1, law->P1, MPFR_RNDN);
    }
  return st;
}

static int
keep_alloc (adh_incl_keep *k, long N1, long N2)
{
  free (k->inc);
  free (k->fin);
  k->N1 = N1;
  k->N2 = N2;
  k->inc = malloc ((size_t) (2 * N1) * sizeof *k->inc);
  k->fin = malloc ((size_t) (4 * N2) * sizeof *k->fin);
  return k->inc && k->fin ? ADH_OK : ADH_ENOMEM;
}

void
_adh_incl_keep_clear (adh_incl_keep *k)
{
  free (k->inc);
  free (k->fin);
  memset (k, 0, sizeof *k);
}

/* The O((a/h)^2) model's beta_j A^2 = 2 b_j (a/h)^2 into eb, their
   radii added to erad (|dG/d e_j| below 2, as for mu a). */
static int
order2_terms (mpfr_t *eb, mpfr_t erad, const adh_strip *s, const mpq_t a)
{
  mpq_t eta2;
  adh_ball e;
  mpfr_t r;
  const adh_ball *bx[2] = { &s->ser->b1x, &s->ser->b2x };
  mpq_init (eta2);
  mpq_div (eta2, a, s->h);
  mpq_mul (eta2, eta2, eta2);
  mpq_mul_2exp (eta2, eta2, 1);
  mpfr_init2 (r, 64);
  for (int j = 0; j < 2; j++)
    {
      adh_ball_init (&e, mpfr_get_prec (bx[j]->mid) + 32);
      adh_ball_mul_q (&e, bx[j], eta2);
      mpfr_set (eb[j], e.mid, MPFR_RNDN);
      adh_ball_get_rad (r, &e);
      mpfr_add (erad, erad, r, MPFR_RNDU);
      adh_ball_clear (&e);
    }
  mpfr_clear (r);
  mpq_clear (eta2);
  return ADH_OK;
}

/* (1.4)'s beta and G (and with a law P1/(m a^2/(2R)) in P1s) as balls
   rounding to D digits; *reach the digits the last pair confirmed,
   *routes2 whether the pair was the two systems (else the increments at
   two discretisations).  With a law the half-plane is (1.4) at mu a =
   0. */
static int
paper (adh_ball *beta, adh_ball *G, adh_ball *P1s, long *degree, int *reach,
       int *routes2, adh_strip *s, const mpfr_t L, _adh_incl_law *law,
       const mpq_t a, int D, adh_incl_keep *keep)
{
  mpfr_prec_t bits = adh_target_bits_for_digits (D + 4);
  mpfr_t tau, eps, erad, b1, G1, b2, G2, bh, Gh, he, Q1, Q2, eb[2];
  char *buf = malloc (ADH_STR_SIZE (D));
  int hp0 = s->model == ADH_STRIP_HALFPLANE;
  int o2 = s->model == ADH_STRIP_ORDER2;
  double eta = hp0 ? 0 : mpq_get_d (a) / mpq_get_d (s->h);
  double td = adh_material_tau_d (&s->mat);
  /* digits a term, measured: 2.4/(1 + 0.9 a/h) at nu = 1/3 (tau =
     0.163), 1.53/(1 + 1.79 a/h) at nu = 0 (tau = 0.350), interpolated in
     tau (a first guess: the retries scale N by what the pair missed) */
  double r0 = 3.14 - 4.55 * td, c = 0.9 + 4.76 * (td - 0.163);
  double rate = (r0 < 0.4 ? 0.4 : r0) / (1 + (c < 0.5 ? 0.5 : c) * eta);
  double N, steps = D / 2.25 + 1, hp[4];
  int st, shrunk = 0, best = 0;

  /* a law's slope varies along the path, and the history with it: about
     1.3 digits a term were measured (nu = 1/3, N = 0.1 P + 0.05 P^2,
     the half-plane), where a constant slope gives the constant solution
     at mu a = 0 */
  if (law && rate > 1.25)
    rate = 1.25;
  N = (D + 4) / rate + 2;
  *reach = 0;
  if (buf == NULL)
    return ADH_ENOMEM;
  if (!hp0 && (st = _adh_strip_series_state (s, bits + 16, D + 4)) != ADH_OK)
    {
      free (buf);
      return st;
    }
  mpfr_inits2 (bits + 64, tau, eps, b1, G1, b2, G2, bh, Gh, Q1, Q2, eb[0],
               eb[1], (mpfr_ptr) 0);
  mpfr_inits2 (64, erad, he, (mpfr_ptr) 0);
  if (hp0)
    mpfr_set_zero (eps, 1), mpfr_set_zero (erad, 1);
  else
    {
      adh_ball e;
      mpfr_mul_q (eps, s->ser->mu.mid, a, MPFR_RNDN);
      adh_ball_init (&e, mpfr_get_prec (s->ser->mu.mid) + 32);
      adh_ball_mul_q (&e, &s->ser->mu, a);
      adh_ball_get_rad (erad, &e);
      adh_ball_clear (&e);
    }
  if (o2 && (st = order2_terms (eb, erad, s, a)) != ADH_OK)
    goto out;
  if ((st = tau_at (tau, &s->mat, D + 8)) == ADH_OK)
    st = _adh_incl_hp_closed (bh, Gh, he, tau, L, 64);
  if (st == ADH_OK)
    {
      hp[0] = mpfr_get_d (bh, MPFR_RNDN);
      hp[1] = mpfr_get_d (Gh, MPFR_RNDN);
      st = _adh_incl_hp_slopes (hp + 2, bh, tau, L, 64);
    }
  if (st != ADH_OK)
    goto out;
  for (int k = 0; k < INCL_ATTEMPTS; k++)
    {
      long N1 = N < INCL_DEGREE_LIMIT ? (long) N : INCL_DEGREE_LIMIT;
      long N2 = N1 + (N1 / 5 > 4 ? N1 / 5 : 4);
      double d;
      mpfr_prec_t p1 = bits + 32;
      /* the increments, and the final state at another discretisation;
         where the latter finds no solution, the increments again */
      if (keep && (st = keep_alloc (keep, N1, N2)) != ADH_OK)
        break;
      st = colloc_law (b1, G1, Q1, keep ? keep->inc : NULL, tau, L, eps, hp,
                       ADH_INCL_INCREMENTS, N1, steps, p1, law,
                       o2 ? (const mpfr_t *) eb : NULL);
      if (st != ADH_OK)
        break;
      /* the O((a/h)^2) model has the increments alone (at two
         discretisations) */
      *routes2 = !o2;
      st = o2 ? ADH_EPREC
        : colloc_law (b2, G2, Q2, keep ? keep->fin : NULL, tau, L, eps, hp,
                      ADH_INCL_FINAL, N2, steps * 1.25 + 2, p1 + 32, law,
                      NULL);
      if (st == ADH_EPREC)
        {
          /* (1.4)'s stresses then have the increments alone (fin
             unset); the O((a/h)^2) model's keep these, its second
             discretisation */
          *routes2 = 0;
          st = colloc_law (b2, G2, Q2, keep && o2 ? keep->fin : NULL, tau,
                           L, eps, hp, ADH_INCL_INCREMENTS, N2,
                           steps * 1.25 + 2, p1 + 32, law,
                           o2 ? (const mpfr_t *) eb : NULL);
        }
      if (keep)
        {
          keep->final = *routes2;
          keep->o2 = o2;
          keep->e1 = o2 ? mpfr_get_d (eb[0], MPFR_RNDN) : 0;
          keep->e2 = o2 ? mpfr_get_d (eb[1], MPFR_RNDN) : 0;
          keep->eps = mpfr_get_d (eps, MPFR_RNDN);
          keep->tau = mpfr_get_d (tau, MPFR_RNDN);
          memcpy (keep->hp, hp, sizeof keep->hp);
        }
      if (st != ADH_OK)
        break;
      d = fmin (_adh_strip_agreement (b1, b2),
                _adh_strip_agreement (G1, G2));
      if (law)
        d = fmin (d, _adh_strip_agreement (Q1, Q2));
      *reach = d - 2 < 0 ? 0 : d - 2 > D ? D : (int) (d - 2);
      *degree = N2;
      ball_of (beta, b2, b1, erad);
      ball_of (G, G2, G1, erad);
      if (law)
        ball_of (P1s, Q2, Q1, erad);
      if (adh_ball_get_str (buf, beta, D) == ADH_OK
          && adh_ball_get_str (buf, G, D) == ADH_OK
          && (law == NULL || adh_ball_get_str (buf, P1s, D) == ADH_OK))
        break;
      st = ADH_EROUND;
      best = *reach > best ? *reach : best;
      if (shrunk)
        break;
      if (d < 0.5 * (D + 3))
        {
          /* far below the rate measured for nu >= 0: for nu < 0 the
             collocations stop converging as the degree grows (nu =
             -1/4, L = 0.1: 4 digits at N = 25, 10 at N = 15), so a
             larger pair costs seconds to minutes for nothing; one
             smaller pair says how many digits can be had */
          if (N1 <= 12)
            break;
          N = 0.6 * N1;
          shrunk = 1;
          continue;
        }
      /* the digits grow about linearly in N and in 1/step: both scaled
         by what the pair missed */
      {
        double f = 1.1 * (D + 3) / (d > 1 ? d : 1);
        f = f < 1.25 ? 1.25 : f > 3 ? 3 : f;
        if (N1 == INCL_DEGREE_LIMIT)
          break;                        /* the digits confirmed stand */
        N *= f;
        steps *= f;
      }
    }
  if (st == ADH_EROUND && best > *reach)
    *reach = best;
out:
  mpfr_clears (tau, eps, erad, b1, G1, b2, G2, bh, Gh, he, Q1, Q2, eb[0],
               eb[1], (mpfr_ptr) 0);
  free (buf);
  return st;
}

/* The strip's beta and G as balls, by the long-double solver's
   increments at two discretisations (solver-inclined.c), Newton started
   from the half-plane's closed form; the radius is the two's
   agreement, |x - x'| < 10^-(conf + 1) |x| (an estimate, as for the
   symmetric strip); *reach the digits they confirm.  ADH_EROUND where
   fewer than D are confirmed. */
static int
strip (adh_ball *beta, adh_ball *G, int *reach, adh_strip *s,
       const mpq_t L, const mpq_t a, int D)
{
  mpfr_prec_t p = adh_target_bits_for_digits (ADH_SOLVER_DIGITS_LIMIT) + 32;
  mpfr_t tau, bh, Gh, he, b1, G1, r;
  mpq_t eta;
  double b0 = 1, G0 = 1;
  int st = ADH_OK, conf = 0;

  mpfr_inits2 (p, tau, bh, Gh, he, b1, G1, r, (mpfr_ptr) 0);
  mpq_init (eta);
  mpq_div (eta, a, s->h);
  /* at tau = 0 the half-plane has b = a, G = 1 (its closed form is
     singular there) */
  if (!adh_material_tau_is_zero (&s->mat)
      && (st = tau_at (tau, &s->mat, 20)) == ADH_OK)
    {
      mpfr_t Lf;
      mpfr_init2 (Lf, 64);
      mpfr_set_q (Lf, L, MPFR_RNDN);
      st = _adh_incl_hp_closed (bh, Gh, he, tau, Lf, 64);
      b0 = mpfr_get_d (bh, MPFR_RNDN);
      G0 = mpfr_get_d (Gh, MPFR_RNDN);
      mpfr_clear (Lf);
    }
  if (st == ADH_OK)
    st = _adh_solver_inclined (b1, G1, &conf, &s->mat, eta, L, b0, G0,
                               D < ADH_SOLVER_DIGITS_LIMIT ? D : ADH_SOLVER_DIGITS_LIMIT);
  *reach = conf;
  if (st == ADH_EPREC && conf > 0 && conf < D)
    st = ADH_EROUND;
  if (st == ADH_OK)
    {
      mpfr_abs (r, b1, MPFR_RNDU);
      mpfr_mul_d (r, r, pow (10.0, -(conf + 1)), MPFR_RNDU);
      mpfr_set_prec (beta->mid, p);
      adh_ball_set_fr_err (beta, b1, r);
      mpfr_abs (r, G1, MPFR_RNDU);
      mpfr_mul_d (r, r, pow (10.0, -(conf + 1)), MPFR_RNDU);
      mpfr_set_prec (G->mid, p);
      adh_ball_set_fr_err (G, G1, r);
    }
  mpfr_clears (tau, bh, Gh, he, b1, G1, r, (mpfr_ptr) 0);
  mpq_clear (eta);
  return st;
}

/* b = beta a, P2 = G m a^2/(2R), P1 = L P2 (with a law P1s m a^2/(2R))
   into the caller's balls; ADH_EROUND when one of them does not round
   to D digits. */
static int
results (adh_ball *b, adh_ball *P1, adh_ball *P2, const adh_ball *beta,
         const adh_ball *G, const adh_ball *P1s, adh_strip *s, const mpq_t L,
         const mpq_t a, int D)
{
  char *buf = malloc (ADH_STR_SIZE (D));
  adh_ball f;
  int st = ADH_OK;
  mpfr_prec_t p = mpfr_get_prec (G->mid);
  if (buf == NULL)
    return ADH_ENOMEM;
  adh_ball_init (&f, p);
  _adh_strip_scale (&f, s, a, p + 16);
  mpfr_set_prec (P2->mid, p);
  adh_ball_mul (P2, G, &f);
  mpfr_set_prec (P1->mid, p);
  if (P1s)
    adh_ball_mul (P1, P1s, &f);
  else
    adh_ball_mul_q (P1, P2, L);
  mpfr_set_prec (b->mid, p);
  adh_ball_mul_q (b, beta, a);
  if (adh_ball_get_str (buf, b, D) != ADH_OK
      || adh_ball_get_str (buf, P2, D) != ADH_OK
      || ((P1s ? !mpfr_zero_p (P1s->mid) : mpq_sgn (L) != 0)
          && adh_ball_get_str (buf, P1, D) != ADH_OK))
    st = ADH_EROUND;
  adh_ball_clear (&f);
  free (buf);
  return st;
}

/* The law's P1/(m a^2/(2R)) at tau = 0 on the half-plane, where b = a
   and P2 = m a^2/(2R) whatever the law (the kernel is real, and the
   slope N' multiplies only an imaginary part there): N at P2's midpoint,
   its radius the law's rounding (2^8 ulps) and P2's through |N'| and
   |N/P2|, each at most the limit. */
static int
law_tau_zero (adh_ball *P1s, const adh_ball *S, _adh_incl_law *law)
{
  mpfr_prec_t p = mpfr_get_prec (law->S);
  mpfr_t N, dN, r, t;
  int st;
  mpfr_inits2 (p, N, dN, (mpfr_ptr) 0);
  mpfr_inits2 (64, r, t, (mpfr_ptr) 0);
  if ((st = _adh_incl_law_at (N, dN, S->mid, law)) == ADH_OK
      && (st = _adh_incl_law_slope (law, dN, S->mid)) == ADH_OK)
    {
      mpfr_set_prec (P1s->mid, p);
      mpfr_div (P1s->mid, N, S->mid, MPFR_RNDN);
      mpfr_abs (r, P1s->mid, MPFR_RNDU);
      mpfr_mul_2si (r, r, 8 - (long) p, MPFR_RNDU);
      adh_ball_get_rad (t, S);
      mpfr_div (t, t, S->mid, MPFR_RNDU);
      mpfr_abs (t, t, MPFR_RNDU);
      mpfr_mul_2ui (t, t, 1, MPFR_RNDU);
      mpfr_add (r, r, t, MPFR_RNDU);
      adh_ball_set_fr_err (P1s, P1s->mid, r);
    }
  mpfr_clears (N, dN, r, t, (mpfr_ptr) 0);
  return st;
}

/* Newton's start for a law: the half-plane's constant solution at the
   secant slope N(P)/P of the law, P the half-plane's load at N'(0) (the
   mean of N' over the path, which a constant solution stands for); P
   and N'(P) into eP, edN, for a refusal where no solution is found. */
static int
law_start (mpfr_t Ls, mpfr_t eP, mpfr_t edN, _adh_incl_law *law,
           const adh_material *m, int D)
{
  mpfr_t N, dN, x, tau, b, G, e;
  int st;
  mpfr_inits2 (64, N, dN, x, tau, b, G, e, (mpfr_ptr) 0);
  mpfr_set_zero (x, 1);
  if ((st = _adh_incl_law_at (N, dN, x, law)) != ADH_OK
      || (st = tau_at (tau, m, D)) != ADH_OK)
    goto out;
  if (mpfr_cmp_d (dN, 0.3) > 0)
    mpfr_set_d (dN, 0.3, MPFR_RNDN);
  if (mpfr_cmp_d (dN, -0.3) < 0)
    mpfr_set_d (dN, -0.3, MPFR_RNDN);
  if (_adh_incl_hp_closed (b, G, e, tau, dN, 64) != ADH_OK)
    mpfr_set_ui (G, 1, MPFR_RNDN);
  mpfr_mul (x, G, law->S, MPFR_RNDN);
  if ((st = _adh_incl_law_at (N, dN, x, law)) != ADH_OK)
    goto out;
  mpfr_set (eP, x, MPFR_RNDN);
  mpfr_set (edN, dN, MPFR_RNDN);
  mpfr_div (Ls, N, x, MPFR_RNDN);
  if (!mpfr_number_p (Ls) || mpfr_cmp_d (Ls, 0.3) > 0)
    mpfr_set_d (Ls, mpfr_number_p (Ls) ? 0.3 : 0, MPFR_RNDN);
  if (mpfr_cmp_d (Ls, -0.3) < 0)
    mpfr_set_d (Ls, -0.3, MPFR_RNDN);
out:
  mpfr_clears (N, dN, x, tau, b, G, e, (mpfr_ptr) 0);
  return st;
}

/* The half-plane's state for the stresses: beta, G, k_+, k_- in
   double (at tau = 0 the increments' slope outside is (1 - iL) times
   the normal one: k = -L on both sides). */
static int
keep_halfplane (adh_incl_keep *k, const adh_ball *beta, const adh_ball *G,
                const adh_material *m, const mpfr_t L)
{
  mpfr_t tau;
  int st = ADH_OK;
  k->N1 = k->N2 = 0;
  k->final = 1;
  k->eps = 0;
  k->hp[0] = mpfr_get_d (beta->mid, MPFR_RNDN);
  k->hp[1] = mpfr_get_d (G->mid, MPFR_RNDN);
  mpfr_init2 (tau, 64);
  if (adh_material_tau_is_zero (m))
    {
      k->tau = 0;
      k->hp[2] = k->hp[3] = -mpfr_get_d (L, MPFR_RNDN);
    }
  else if ((st = tau_at (tau, m, 20)) == ADH_OK)
    {
      k->tau = mpfr_get_d (tau, MPFR_RNDN);
      st = _adh_incl_hp_slopes (k->hp + 2, beta->mid, tau, L, 64);
    }
  mpfr_clear (tau);
  return st;
}

/* The inclined load for P_1 = L P_2 (f NULL) or P_1 = N(P_2); keep (may
   be NULL) the solution for the stresses. */
static int
inclined (adh_ball *b, adh_ball *P1, adh_ball *P2, adh_strip_result *res,
          adh_strip *s, const mpq_t L, adh_strip_law f, void *data,
          const mpq_t a, int digits, adh_incl_keep *keep)
{
  adh_strip_result dummy;
  adh_ball beta, G, P1s, S;
  _adh_incl_law lw, *law = f ? &lw : NULL;
  mpfr_t Lf, eP, edN;
  long degree = 0;
  int st, reach = digits, D = digits, routes2 = 0;
  int hp = s->model == ADH_STRIP_HALFPLANE;
  int closed = hp && !law, tau0 = adh_material_tau_is_zero (&s->mat);
  char w[96];

  if (res == NULL)
    res = &dummy;
  *res = (adh_strip_result) { 0, 0, 0, 0, 0, 0 };
  st = law ? adh_strip_check_inclined_law (s, f, data, a, digits)
    : adh_strip_check_inclined (s, L, a, digits);
  if (st != ADH_OK)
    return st;
  adh_ball_init (&beta, 64);
  adh_ball_init (&G, 64);
  adh_ball_init (&P1s, 64);
  adh_ball_init (&S, 64);
  mpfr_init2 (Lf, adh_target_bits_for_digits (D + 4) + 96);
  mpfr_inits2 (64, eP, edN, (mpfr_ptr) 0);
  mpfr_set_zero (eP, 1), mpfr_set_zero (edN, 1);
  if (law)
    {
      /* the law is dimensional: P_2 = S p, S = m a^2/(2R) */
      mpfr_prec_t ps = adh_target_bits_for_digits (digits + 12) + 160;
      lw.f = f, lw.data = data, lw.st = ADH_OK, lw.worst = 0;
      mpfr_inits2 (ps, lw.S, lw.P1, lw.at, lw.wdN, (mpfr_ptr) 0);
      _adh_strip_scale (&S, s, a, ps);
      mpfr_set (lw.S, S.mid, MPFR_RNDN);
      st = hp && tau0 ? ADH_OK : law_start (Lf, eP, edN, law, &s->mat, D + 8);
    }
  else
    mpfr_set_q (Lf, L, MPFR_RNDN);
  /* two more digits than asked, so that the products still round */
  for (int k = 0; k < 2 && st == ADH_OK; k++, D += 3)
    {
      if (closed)
        {
          st = halfplane (&beta, &G, &s->mat, Lf, D + 2);
          if (st == ADH_OK && keep)
            st = keep_halfplane (keep, &beta, &G, &s->mat, Lf);
        }
      else if (hp && tau0)
        {
          mpfr_set_prec (beta.mid, mpfr_get_prec (lw.S));
          mpfr_set_prec (G.mid, mpfr_get_prec (lw.S));
          adh_ball_set_si (&beta, 1);
          adh_ball_set_si (&G, 1);
          st = law_tau_zero (&P1s, &S, law);
        }
      else if (s->model == ADH_STRIP_STRIP)
        {
          /* the digits the solver confirms: one more than asked while
             it carries them, so that the products still round */
          int want = digits + 1 + k;
          int carried = adh_solver_digits_carried (mpq_get_d (a)
                                                   / mpq_get_d (s->h));
          st = strip (&beta, &G, &reach, s, L, a,
                      want < carried ? want : carried);
          if (st == ADH_EROUND)
            break;     /* its levels are spent: the digits stand */
          /* another pass only while more can be had */
          D = want >= carried ? reach : reach - 2;
        }
      else
        st = paper (&beta, &G, &P1s, &degree, &reach, &routes2, s, Lf, law,
                    a, D + 2, keep);
      if (st == ADH_OK)
        st = results (b, P1, P2, &beta, &G, law ? &P1s : NULL, s, L, a,
                      digits);
      if (st != ADH_EROUND || reach < D + 2)
        break;
    }
  if (hp && tau0)
    res->basis = ADH_STRIP_PROOF, res->routes = ADH_STRIP_ROUTE_CLOSED;
  else if (s->model == ADH_STRIP_STRIP)
    {
      res->basis = ADH_STRIP_DISCRETISATIONS;
      res->routes = ADH_STRIP_ROUTE_SUPERPOSITION;
    }
  else if (!closed)
    {
      res->basis = routes2 ? ADH_STRIP_ROUTES : ADH_STRIP_DISCRETISATIONS;
      res->routes = ADH_STRIP_ROUTE_COLLOCATION
        | (routes2 ? ADH_STRIP_ROUTE_FINAL_STATE : 0);
    }
  else
    res->basis = ADH_STRIP_ROUTES,
      res->routes = ADH_STRIP_ROUTE_CLOSED | ADH_STRIP_ROUTE_FINAL_STATE;
  res->degree = degree;
  adh_ball_clear (&beta);
  adh_ball_clear (&G);
  adh_ball_clear (&P1s);
  adh_ball_clear (&S);
  mpfr_clear (Lf);
  /* no solution, and the law already too steep where the load is about
     to be: that is what to say */
  if (law && st == ADH_EPREC
      && _adh_incl_law_slope (&lw, edN, eP) == ADH_INCL_LAW_FAILED)
    st = ADH_INCL_LAW_FAILED;
  if (law)
    mpfr_clears (lw.S, lw.P1, lw.at, lw.wdN, (mpfr_ptr) 0);
  mpfr_clears (eP, edN, (mpfr_ptr) 0);
  if (st == ADH_OK)
    {
      res->digits = digits;
      return ADH_OK;
    }
  if (st == ADH_INCL_LAW_FAILED)
    return lw.st;                       /* the message is the law's */
  if (st == ADH_EROUND && closed)
    return _adh_fail (ADH_EPREC, "the inclined load: at %s the half-plane's "
                      "two routes were not decided within the precision cap",
                      _adh_strip_where (w, sizeof w, s, a));
  if (st == ADH_EPREC && closed)
    return _adh_fail (ADH_EPREC, "the inclined load: at %s the half-plane's "
                      "two routes found no common root (b/a)",
                      _adh_strip_where (w, sizeof w, s, a));
  if (st == ADH_EROUND)
    {
      res->digits = reach < digits ? reach : digits - 1;
      return _adh_fail (ADH_ELIMIT, "the inclined load: at %s the "
                        "two %s confirm %d digits, not %d", _adh_strip_where (w, sizeof w, s, a),
                        s->model == ADH_STRIP_STRIP
                        ? "discretisations of the strip" : "collocations",
                        res->digits, digits);
    }
  if (st == ADH_EPREC)
    return _adh_fail (ADH_EPREC, "the inclined load: at %s the "
                      "collocation found no solution with both ends growing "
                      "(Newton's method did not converge; the solution need "
                      "not be unique there, docs/math.md)",
                      _adh_strip_where (w, sizeof w, s, a));
  return _adh_fail (st, "the inclined load: %s", adh_strerror (st));
}

int
adh_strip_inclined (adh_ball *b, adh_ball *P1, adh_ball *P2,
                    adh_strip_result *res, adh_strip *s, const mpq_t L,
                    const mpq_t a, int digits)
{
  return inclined (b, P1, P2, res, s, L, NULL, NULL, a, digits, NULL);
}

int
_adh_incl_solve (adh_ball *b, adh_ball *P1, adh_ball *P2,
                 adh_strip_result *res, adh_strip *s, const mpq_t L,
                 const mpq_t a, int digits, adh_incl_keep *keep)
{
  return inclined (b, P1, P2, res, s, L, NULL, NULL, a, digits, keep);
}

int
adh_strip_inclined_law (adh_ball *b, adh_ball *P1, adh_ball *P2,
                        adh_strip_result *res, adh_strip *s,
                        adh_strip_law law, void *data, const mpq_t a,
                        int digits)
{
  mpq_t zero;
  int st;
  mpq_init (zero);
  st = law == NULL
    ? _adh_fail (ADH_ERANGE, "the loading law: none given")
    : inclined (b, P1, P2, res, s, zero, law, data, a, digits, NULL);
  mpq_clear (zero);
  return st;
}

/* ---------------------------------------------------------------- */
/* The inverse: the left end a at which P_2 = P.                    */

static int
check_solve_inclined (const adh_strip *s, const mpq_t L, const mpq_t P,
                      int digits)
{
  mpq_t one;
  int st;
  mpq_init (one);
  mpq_set_ui (one, 1, 1000000);
  /* the model, K, L and digits as for the forward call (at a tiny a, so
     that no a/h is refused before the root is known) */
  if (s->model != ADH_STRIP_HALFPLANE)
    mpq_mul (one, one, s->h);
  st = adh_strip_check_inclined (s, L, one, digits);
  mpq_clear (one);
  if (st == ADH_OK && mpq_sgn (P) <= 0)
    {
      char q[ADH_QUOTE_SIZE], v[64];
      gmp_snprintf (v, sizeof v, "%Qd", P);
      st = _adh_fail (ADH_ERANGE, "the inclined load: the load %s must be "
                      "positive", _adh_quote (q, v));
    }
  return st;
}

int
adh_strip_check_solve_inclined (const adh_strip *s, const mpq_t L,
                                const mpq_t P, int digits)
{
  return check_solve_inclined (s, L, P, digits);
}

/* ln(P2(a)/P) at a (exact), P2 and b as balls, at D digits. */
static int
log_ratio (double *f, adh_ball *b, adh_ball *P2, adh_strip_result *res,
           adh_strip *s, const mpq_t L, const mpq_t a, const mpq_t P, int D)
{
  adh_ball P1;
  mpfr_t t;
  int st;
  adh_ball_init (&P1, 64);
  st = adh_strip_inclined (b, &P1, P2, res, s, L, a, D);
  adh_ball_clear (&P1);
  if (st != ADH_OK)
    return st;
  mpfr_init2 (t, mpfr_get_prec (P2->mid));
  mpfr_div_q (t, P2->mid, P, MPFR_RNDN);
  mpfr_log (t, t, MPFR_RNDN);
  *f = mpfr_get_d (t, MPFR_RNDN);
  mpfr_clear (t);
  return ADH_OK;
}

int
adh_strip_solve_inclined (adh_ball *a, adh_ball *b, adh_strip_result *res,
                          adh_strip *s, const mpq_t L, const mpq_t P,
                          int digits)
{
  adh_strip_result dummy;
  adh_ball P2;
  mpfr_t x, x0, dx, t;
  mpq_t aq, lim;
  double f, f0 = 0;
  int st, D, k;
  char *buf;

  if (res == NULL)
    res = &dummy;
  *res = (adh_strip_result) { 0, 0, 0, 0, 0, 0 };
  if ((st = check_solve_inclined (s, L, P, digits)) != ADH_OK)
    return st;
  if ((buf = malloc (ADH_STR_SIZE (digits))) == NULL)
    return _adh_fail (ADH_ENOMEM, "the inclined load: out of memory");
  adh_ball_init (&P2, 64);
  mpfr_inits2 (adh_target_bits_for_digits (digits + 8) + 32, x, x0, dx, t,
               (mpfr_ptr) 0);
  mpq_inits (aq, lim, (mpq_ptr) 0);
  /* x = ln a: ln P2 = 2 x + ln G(a), G slowly varying; the start is the
     half-plane's G at L = 0, 1/delta_1 > 1: a = sqrt(2RP/m) */
  mpq_set_ui (aq, 1, 1);
  _adh_strip_scale (&P2, s, aq, mpfr_get_prec (x));
  mpfr_set_q (x, P, MPFR_RNDN);
  mpfr_div (x, x, P2.mid, MPFR_RNDN);
  mpfr_log (x, x, MPFR_RNDN);
  mpfr_div_2ui (x, x, 1, MPFR_RNDN);
  mpfr_set_zero (dx, 1);
  if (s->model != ADH_STRIP_HALFPLANE)
    mpq_set_si (lim, ADH_STRIP_ETA_LIMIT, 1), mpq_mul (lim, lim, s->h);
  for (k = 0, st = ADH_OK; k < 16; k++)
    {
      /* cheap digits while far, all of them to finish */
      D = k < 2 ? (digits < 10 ? digits : 10) : digits + 3;
      if (D > ADH_STRIP_INCLINED_DIGITS_LIMIT)
        D = ADH_STRIP_INCLINED_DIGITS_LIMIT;
      mpfr_exp (t, x, MPFR_RNDN);
      mpfr_get_q (aq, t);
      if (s->model != ADH_STRIP_HALFPLANE && mpq_cmp (aq, lim) > 0)
        {
          char w[96];
          st = _adh_fail (ADH_ERANGE, "the inclined load: the load is "
                          "reached beyond the solvers' reach (a/h <= %d; "
                          "%s)", ADH_STRIP_ETA_LIMIT,
                          _adh_strip_where (w, sizeof w, s, aq));
          break;
        }
      if ((st = log_ratio (&f, b, &P2, res, s, L, aq, P, D)) != ADH_OK)
        break;
      /* secant in x (slope 2 at first) */
      mpfr_set (x0, x, MPFR_RNDN);
      if (k == 0)
        mpfr_set_d (dx, -f / 2, MPFR_RNDN);
      else if (f != f0)
        mpfr_mul_d (dx, dx, -f / (f - f0), MPFR_RNDN);
      else
        mpfr_set_zero (dx, 1);
      f0 = f;
      mpfr_add (x, x, dx, MPFR_RNDN);
      /* two evaluations at all the digits before the last step counts */
      if (k >= 3 && fabs (mpfr_get_d (dx, MPFR_RNDN)) < pow (10, -(digits + 3)))
        break;
    }
  if (st == ADH_OK && k == 16)
    st = _adh_fail (ADH_EPREC, "the inclined load: the inverse did not "
                    "converge");
  if (st == ADH_OK)
    {
      /* a = e^x, radius 2 |a dx| + a rad(P2)/(2 P2) (d ln a = d ln P2/2);
         b = b(a_k) a/a_k, radius 2 |b dx| more (beta moves by less) */
      mpfr_t r, u;
      mpfr_inits2 (64, r, u, (mpfr_ptr) 0);
      mpfr_set_prec (a->mid, mpfr_get_prec (x));
      mpfr_exp (a->mid, x, MPFR_RNDN);
      adh_ball_get_rad (r, &P2);
      mpfr_div (r, r, P2.mid, MPFR_RNDU);
      mpfr_abs (r, r, MPFR_RNDU);
      mpfr_div_2ui (r, r, 1, MPFR_RNDU);
      mpfr_abs (u, dx, MPFR_RNDU);
      mpfr_mul_2ui (u, u, 1, MPFR_RNDU);
      mpfr_add (r, r, u, MPFR_RNDU);
      mpfr_mul_2ui (r, r, 1, MPFR_RNDU);       /* e^x's rounding and more */
      mpfr_mul (u, r, a->mid, MPFR_RNDU);
      adh_ball_set_fr_err (a, a->mid, u);
      mpfr_set_prec (t, mpfr_get_prec (x));
      mpfr_sub (t, x, x0, MPFR_RNDN);
      mpfr_exp (t, t, MPFR_RNDN);                 /* a/a_k */
      mpfr_mul (b->mid, b->mid, t, MPFR_RNDN);
      adh_ball_get_rad (u, b);
      mpfr_fma (u, r, b->mid, u, MPFR_RNDU);
      mpfr_abs (u, u, MPFR_RNDU);
      adh_ball_set_rad (b, u);
      if (adh_ball_get_str (buf, a, digits) != ADH_OK
          || adh_ball_get_str (buf, b, digits) != ADH_OK)
        st = _adh_fail (ADH_ELIMIT, "the inclined load: the inverse "
                        "confirms fewer than %d digits", digits);
      mpfr_clears (r, u, (mpfr_ptr) 0);
    }
  if (st == ADH_OK)
    res->digits = digits;
  adh_ball_clear (&P2);
  mpfr_clears (x, x0, dx, t, (mpfr_ptr) 0);
  mpq_clears (aq, lim, (mpq_ptr) 0);
  free (buf);
  return st;
}
