/* stress-api.c -- the contact stresses, every printed digit confirmed by
   two routes.

   The stresses are homogeneous, q(a u) = (m a/R) Q(u), Q a function of
   the material and a/h alone.  Two independent routes compute Q:
   - A: the solution formula (2.6) of the dominant singular equation by
     quadrature (stress.c, two step sizes), with psi and the constants of
     f~ from the collocation of the model (or from the closed form (2.22)
     of the modified punch);
   - B: the superposed increments' tractions of the long-double solver
     (adhcoef_solver.h, two discretisations).
   They share no code but the material.  Where the models have both
   (the half-plane, (1.4), the O((a/h)^2) model) the digits that stand
   at a point are those above the larger of: the routes' difference, A's
   two step sizes', B's two discretisations'.  The strip itself has B
   alone (its kernels are not polynomials), the modified punch A alone.
   On every call int_{-1}^{1} Q_2 du = G/2 (the load) and int Q_1 = 0 are
   checked by a tanh-sinh rule on the same routes. */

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

#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "strip/impl.h"

/* The integration rule for the checks: tanh-sinh on [-1, 0] and [0, 1],
   step 1/8.  The stresses have a kink at x = 0 (psi is a function of
   |x|: q has an x ln|x| term there), so the rule must not step over it. */
#define RULE_H 0.125
#define RULE_K 26
#define RULE_N (2 * (2 * RULE_K + 1))

static void
rule (double *u, double *w)
{
  adh_ts_node nd[2 * RULE_K + 1];
  _adh_ts_nodes (nd, RULE_K, RULE_H);
  for (int i = 0; i <= 2 * RULE_K; i++)
    {
      double x, xm;
      _adh_ts_unit (&x, &xm, &nd[i]);
      u[i] = x;
      w[i] = RULE_H * nd[i].weight / 2;
      u[2 * RULE_K + 1 + i] = -x;
      w[2 * RULE_K + 1 + i] = w[i];
    }
}

/* Route A at the n points: Q (finer step) and its error estimate at
   each, the difference to the coarser step. */
static int
route_formula (double complex *Q, double *err, double *G, adh_strip *s,
               const mpq_t a, const double *u, long n)
{
  adh_stress str;
  adh_strip_result r;
  adh_ball P2, ratio;
  int st;

  memset (&r, 0, sizeof r);
  adh_ball_init (&P2, 64);
  adh_ball_init (&ratio, 64);
  str.w = NULL;
  if (s->K > 0)
    {
      /* the modified punch: its closed form, from the series' state */
      adh_series_point pt;
      st = _adh_strip_series_state (s, adh_target_bits_for_digits (20) + 8, 20);
      if (st == ADH_OK)
        st = _adh_series_prepare (s->ser, a);
      _adh_series_point_init (&pt, s->ser ? s->ser->prec : 64);
      if (st == ADH_OK)
        st = _adh_series_load (&pt, s->ser, a, ADH_LOAD_FORM_217);
      if (st == ADH_OK)
        st = _adh_stress_init (&str, s->ser, &pt);
      if (st == ADH_OK)
        *G = mpfr_get_d (pt.ratio.mid, MPFR_RNDN)
          / mpfr_get_d (s->ser->delta1.mid, MPFR_RNDN);
      _adh_series_point_clear (&pt);
    }
  else
    {
      adh_colloc c;
      mpfr_t P, M, one;
      _adh_colloc_init (&c);
      st = _adh_strip_colloc (&P2, &ratio, NULL, &r, s, a, 16, &c);
      if (st == ADH_OK)
        {
          mpfr_inits2 (c.prec, P, M, one, (mpfr_ptr) 0);
          mpfr_set_ui (one, 1, MPFR_RNDN);
          st = _adh_colloc_at (P, M, &c, one);
          /* slope = 1 + B_2 P^, shift = X P^ + B_1 M^ (colloc.c) */
          double Pd = mpfr_get_d (P, MPFR_RNDN), Md = mpfr_get_d (M, MPFR_RNDN);
          double slope = 1 + mpfr_get_d (c.B2, MPFR_RNDN) * Pd;
          double shift = mpfr_get_d (c.X, MPFR_RNDN) * Pd
            + mpfr_get_d (c.B1, MPFR_RNDN) * Md;
          *G = 2 * Pd;
          if (st == ADH_OK)
            st = _adh_stress_init_poly (&str, mpfr_get_d (c.tau, MPFR_RNDN),
                                        (const mpfr_t *) c.psi, c.J, c.prec,
                                        slope, shift);
          mpfr_clears (P, M, one, (mpfr_ptr) 0);
        }
      _adh_colloc_clear (&c);
    }
  for (long i = 0; i < n && st == ADH_OK; i++)
    {
      double q[2], qc[2];
      st = _adh_stress_Q (q, qc, &str, u[i]);
      Q[i] = q[0] + I * q[1];
      err[i] = hypot (q[0] - qc[0], q[1] - qc[1]);
    }
  _adh_stress_clear (&str);
  adh_ball_clear (&P2);
  adh_ball_clear (&ratio);
  return st;
}

/* Route B at the n points: Q and its error estimate from the digits of
   max |Q| two discretisations agree on; G from the same solver. */
static int
route_solver (double complex *Q, double *err, double *G, adh_strip *s,
              const mpq_t a, const double *u, long n, int digits)
{
  adh_solver_kernel k = (adh_solver_kernel) s->model;
  double *q1 = malloc ((size_t) n * sizeof *q1);
  double *q2 = malloc ((size_t) n * sizeof *q2), qmax = 0;
  mpq_t eta;
  mpfr_t g;
  int st, conf = 0, gconf;

  if (q1 == NULL || q2 == NULL)
    {
      free (q1);
      free (q2);
      return ADH_ENOMEM;
    }
  mpq_init (eta);
  mpfr_init2 (g, 64);
  if (s->model == ADH_STRIP_HALFPLANE)
    mpq_set_ui (eta, 0, 1);
  else
    mpq_div (eta, a, s->h);
  if (digits > ADH_SOLVER_STRESS_DIGITS_LIMIT)
    digits = ADH_SOLVER_STRESS_DIGITS_LIMIT;
  st = adh_solver_stress_Q (q1, q2, &conf, &s->mat, k, eta, u, n, digits);
  if (st == ADH_EPREC)
    st = ADH_OK;   /* the error estimate says how many digits stand */
  for (long i = 0; i < n; i++)
    {
      Q[i] = q1[i] + I * q2[i];
      qmax = fmax (qmax, cabs (Q[i]));
    }
  *err = qmax * pow (10.0, -(conf + 1));
  if (st == ADH_OK)
    st = adh_solver_G (g, &gconf, &s->mat, k, eta, conf < 12 ? conf + 1 : 12);
  if (st == ADH_EPREC)
    st = ADH_OK;
  *G = mpfr_get_d (g, MPFR_RNDN);
  mpfr_clear (g);
  mpq_clear (eta);
  free (q1);
  free (q2);
  return st;
}

int
adh_strip_stress (double *Q1, double *Q2, int *d1, int *d2,
                  adh_strip_result *res, adh_strip *s, const mpq_t a,
                  const double *u, long n, int digits)
{
  int both = s->model != ADH_STRIP_STRIP && s->K == 0;
  int use_a = s->model != ADH_STRIP_STRIP;
  long N = n + RULE_N;
  double complex *QA = NULL, *QB = NULL, *Q;
  double *uu = NULL, *eA = NULL, eB = 0, E, Eint, qmax = 0, GA = 0, GB = 0, G;
  double rw[RULE_N];
  adh_strip_result dummy;
  char w[96];
  int st;

  if (res == NULL)
    res = &dummy;
  memset (res, 0, sizeof *res);
  if ((st = _adh_strip_check_call (s, "a", a, digits,
                                   ADH_STRIP_STRESS_DIGITS_LIMIT)) != ADH_OK)
    return st;
  if ((st = _adh_strip_check_points (u, n, "x = a u")) != ADH_OK)
    return st;
  uu = malloc ((size_t) N * sizeof *uu);
  eA = calloc ((size_t) N, sizeof *eA);
  QA = malloc ((size_t) N * sizeof *QA);
  QB = malloc ((size_t) N * sizeof *QB);
  if (uu == NULL || eA == NULL || QA == NULL || QB == NULL)
    {
      st = _adh_fail (ADH_ENOMEM, "stress: out of memory");
      goto out;
    }
  memcpy (uu, u, (size_t) n * sizeof *uu);
  rule (uu + n, rw);
  /* a route that does not answer has said why (the load's message) */
  if (use_a && (st = route_formula (QA, eA, &GA, s, a, uu, N)) != ADH_OK)
    goto out;
  if ((both || !use_a)
      && (st = route_solver (QB, &eB, &GB, s, a, uu, N, digits + 2)) != ADH_OK)
    {
      st = _adh_fail (st, "stress at %s: the superposition solver does not "
                      "answer here (%s)", _adh_strip_where (w, sizeof w, s, a),
                      adh_strerror (st));
      goto out;
    }
  Q = use_a ? QA : QB;
  G = use_a ? GA : GB;
  /* error bound: an estimate, the larger of the routes' difference and
     their own two-level estimates, absolute over the points asked; over
     the rule's nodes weighted by the rule, for the check of the load
     (at nodes next to x = 0, where q_1 ~ x ln|x|, the routes resolve
     less, and it matters nothing to the integrals) */
  E = eB;
  Eint = 0;
  for (long i = 0; i < N; i++)
    {
      double d = fmax (both ? cabs (QA[i] - QB[i]) : 0, eA[i]);
      qmax = fmax (qmax, cabs (Q[i]));
      if (i < n)
        E = fmax (E, d);
      else
        Eint += rw[i - n] * d;
    }
  res->routes = use_a ? ADH_STRIP_ROUTE_QUADRATURE | ADH_STRIP_ROUTE_COLLOCATION
    : ADH_STRIP_ROUTE_SUPERPOSITION;
  if (both)
    res->routes |= ADH_STRIP_ROUTE_SUPERPOSITION;
  if (s->K > 0)
    res->routes = ADH_STRIP_ROUTE_QUADRATURE | ADH_STRIP_ROUTE_CLOSED_FORM;
  res->basis = both ? ADH_STRIP_ROUTES : ADH_STRIP_DISCRETISATIONS;
  res->digits = _adh_strip_digits_at (qmax, E, digits);
  if (res->digits < digits)
    {
      st = _adh_fail (ADH_ELIMIT, "stress at %s: the routes confirm %d digits "
                      "of the stresses here, not %d; ask for %d digits or "
                      "fewer", _adh_strip_where (w, sizeof w, s, a),
                      res->digits, digits, res->digits);
      goto out;
    }
  {
    /* int Q_2 du = G/2 (the load) and int Q_1 du = 0, by the rule at the
       points after the user's */
    double I1 = 0, I2 = 0, tol;
    for (int k = 0; k < RULE_N; k++)
      {
        I1 += rw[k] * creal (Q[n + k]);
        I2 += rw[k] * cimag (Q[n + k]);
      }
    /* the rule's own error is below 1e-12 of the load for these smooth
       square-root ends (tests/strip/t-stress.c checks int q_2 = P_2) */
    tol = 4 * (Eint + eB) + 1e-12 * fabs (G);
    if (!(fabs (I2 - G / 2) <= tol && fabs (I1) <= tol))
      {
        st = _adh_fail (ADH_EPREC, "stress at %s: the stresses do not "
                        "integrate to the load (int q_2/P_2 - 1 = %.2e, "
                        "int q_1/P_2 = %.2e)",
                        _adh_strip_where (w, sizeof w, s, a),
                        2 * I2 / G - 1, 2 * I1 / G);
        goto out;
      }
  }
  for (long i = 0; i < n; i++)
    {
      int k1 = _adh_strip_digits_at (creal (Q[i]), E, digits);
      int k2 = _adh_strip_digits_at (cimag (Q[i]), E, digits);
      /* below what the routes resolve a value is 0 (q_1 at x = 0 is 0 by
         symmetry, not 1e-19) */
      Q1[i] = k1 > 0 ? creal (Q[i]) : 0;
      Q2[i] = k2 > 0 ? cimag (Q[i]) : 0;
      if (d1)
        d1[i] = k1;
      if (d2)
        d2[i] = k2;
    }
  st = ADH_OK;
out:
  free (uu);
  free (eA);
  free (QA);
  free (QB);
  return st;
}

int
_adh_strip_check_points (const double *u, long n, const char *map)
{
  if (n < 1 || n > ADH_STRIP_POINTS_LIMIT)
    return _adh_fail (ADH_ELIMIT, "points: %ld is beyond the limit (1 to %ld)",
                      n, ADH_STRIP_POINTS_LIMIT);
  for (long i = 0; i < n; i++)
    if (!(u[i] >= -1 && u[i] <= 1))
      return _adh_fail (ADH_ERANGE, "stress: the point u = %g is outside "
                        "[-1, 1] (%s)", u[i], map);
  return ADH_OK;
}

int
adh_strip_check_stress (const adh_strip *s, const mpq_t a, long points,
                        int digits)
{
  int st = _adh_strip_check_call (s, "a", a, digits,
                                  ADH_STRIP_STRESS_DIGITS_LIMIT);
  return st == ADH_OK ? adh_strip_stress_grid (NULL, points) : st;
}

int
adh_strip_stress_grid (double *u, long points)
{
  if (points < 2 || points > ADH_STRIP_POINTS_LIMIT)
    return _adh_fail (ADH_ELIMIT, "points: %ld is beyond the limit (2 to "
                      "%ld)", points, ADH_STRIP_POINTS_LIMIT);
  for (long i = 0; u && i < points; i++)
    u[i] = i == points - 1 ? 1 : -1 + 2.0 * (double) i / (double) (points - 1);
  return ADH_OK;
}

int
adh_strip_stress_scale (mpfr_t scale, adh_strip *s, const mpq_t a)
{
  mpq_t q;
  int st;
  if ((st = adh_strip_check (s)) != ADH_OK)
    return st;
  mpq_init (q);
  (void) _adh_strip_mfac_q (q, &s->mat, s->E, s->R);
  /* m a/R = 2 (m/(2R)) a = 2 pi q a */
  mpq_mul (q, q, a);
  mpq_mul_2exp (q, q, 1);
  mpfr_const_pi (scale, MPFR_RNDN);
  mpfr_mul_q (scale, scale, q, MPFR_RNDN);
  mpq_clear (q);
  if (!mpfr_regular_p (scale))
    return _adh_fail (ADH_EOVERFLOW, "stress: the scale m a/R is out of "
                      "MPFR's range");
  return ADH_OK;
}

int
adh_strip_slope_scale (mpfr_t scale, adh_strip *s, const mpq_t a)
{
  mpq_t q;
  int st;
  if ((st = adh_strip_check (s)) != ADH_OK)
    return st;
  mpq_init (q);
  mpq_div (q, a, s->R);
  mpfr_set_q (scale, q, MPFR_RNDN);
  mpq_clear (q);
  if (!mpfr_regular_p (scale))
    return _adh_fail (ADH_EOVERFLOW, "stress: the scale a/R of the slope is "
                      "out of MPFR's range");
  return ADH_OK;
}
