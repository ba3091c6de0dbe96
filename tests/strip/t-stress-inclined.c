/* t-stress-inclined.c -- the stresses of the inclined load through the
   public API (adh_strip_stress_inclined), against what does not come
   from its two routes:
   (1) tau = 0 (nu = 1/2), the half-plane: b = a, each increment is (L +
       i) times Hertz's, so Q_2 = sqrt(1 - u^2)/pi, Q_1 = L Q_2 and the
       stuck slope phi' = -L x/R (the slope outside the contact is (1 -
       iL) times the normal one), all three in closed form; and just
       beside it (nu = 1/2 - 1e-8) 12 digits within O(tau) of these;
   (2) L = 0: the symmetric stresses of adh_strip_stress (the series'
       psi in (2.6), and the long-double superposition solver) for the
       half-plane and (1.4);
   (3) the stick condition: the tractions returned, put back into (1.4),
         -pi chi Q(u) + i PV int_{-1}^{b/a} Q(v)/(v - u) dv
           = u + i Phi(u) + eps (L + i) G/2,
       give the stuck normal slope x/R (the real part u) and the slope
       Phi returned, at interior points, to 1e-8 (eps = mu a = chi c_12
       a/h from adh_strip_constants, G = P_2/(m a^2/(2R)) from
       adh_strip_inclined); the principal value by subtracting Q(u)
       (PV int dv/(v - u) = ln((b/a - u)/(1 + u))), tanh-sinh on the
       pieces cut at u and at x = 0 (where Phi has its kink), over the
       API's own points;
   (4) equilibrium int q_1 = L P_2 and int q_2 = P_2 by that rule (not
       the library's), and bounded ends: |Q| within 1e-8 of either end
       below 1e-3 of max |Q|.
   Cases: nu = 1/3 and 0, L = 0.3 and -0.1, the half-plane and (1.4) at
   h = 10a and 4a.  The O((a/h)^2) model (its stresses the superposition
   at two discretisations): (2) at nu = 0, a/h = 1/2 against its own
   symmetric stresses, and (4) at nu = 1/3, h = 10a, L = 0.3 ((3) is
   (1.4)'s operator, not this model's). */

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
#include "tests.h"
#include "adhcoef_strip.h"

#define PI 3.14159265358979323846
/* the tanh-sinh rule of the test: step 1/10 on [-4.8, 4.8] */
#define TS_J 48
#define TS_N (2 * TS_J + 1)

typedef struct
{
  double *v, *X, *Q1, *Q2, *Phi;
  int *d1, *d2, *dp;
  long n;
  double beta1;   /* b/a */
} grid;

static void
grid_clear (grid *g)
{
  free (g->v), free (g->X), free (g->Q1), free (g->Q2), free (g->Phi);
  free (g->d1), free (g->d2), free (g->dp);
}

static int
grid_eval (grid *g, adh_strip *s, const mpq_t L, const mpq_t a, int digits)
{
  long n = g->n;
  adh_strip_result r;
  int st;
  g->X = malloc (n * sizeof *g->X), g->Q1 = malloc (n * sizeof *g->Q1);
  g->Q2 = malloc (n * sizeof *g->Q2), g->Phi = malloc (n * sizeof *g->Phi);
  g->d1 = malloc (n * sizeof *g->d1), g->d2 = malloc (n * sizeof *g->d2);
  g->dp = malloc (n * sizeof *g->dp);
  st = adh_strip_stress_inclined (g->X, g->Q1, g->Q2, g->Phi, g->d1, g->d2,
                                  g->dp, &r, s, L, a, g->v, n, digits);
  if (st != ADH_OK)
    test_fail ("stress_inclined: %s", adh_message ());
  return st;
}

/* the tanh-sinh nodes of [lo, hi] (in the grid's v) into v, weights w;
   none within 1e-9 of the contact's ends v = +-1 (the weight 0 there):
   a point is passed as a double, so its distance to an end carries an
   absolute error of 1e-16, and Q ~ sqrt(distance) there; what the
   rule leaves out is below 1e-9 of the integrals */
static void
ts_nodes (double *v, double *w, double lo, double hi)
{
  double step = 1.0 / 10, r = 0.5 * (hi - lo);
  for (int j = -TS_J; j <= TS_J; j++)
    {
      double t = j * step, e = 0.5 * PI * sinh (t), ce = cosh (e);
      double d = r * exp (-fabs (e)) / ce, x = e >= 0 ? hi - d : lo + d;
      int near_end = (e >= 0 && hi == 1) || (e < 0 && lo == -1);
      v[j + TS_J] = x;
      w[j + TS_J] = step * r * 0.5 * PI * cosh (t) / (ce * ce);
      if (near_end && d < 1e-9)
        v[j + TS_J] = e >= 0 ? 1 - 1e-9 : -1 + 1e-9, w[j + TS_J] = 0;
    }
}

/* b/a, G and eps = mu a of the load, for the checks */
static void
load_of (double *beta1, double *G, double *eps, adh_strip *s, const mpq_t L,
         const mpq_t a, const char *h)
{
  adh_ball b, P1, P2, c[ADH_STRIP_CONST_N];
  mpfr_t sc;
  adh_ball_init (&b, 64), adh_ball_init (&P1, 64), adh_ball_init (&P2, 64);
  mpfr_init2 (sc, 64);
  if (adh_strip_inclined (&b, &P1, &P2, NULL, s, L, a, 12) != ADH_OK)
    test_fail ("inclined: %s", adh_message ());
  *beta1 = mpfr_get_d (b.mid, MPFR_RNDN) / mpq_get_d (a);
  adh_strip_stress_scale (sc, s, a);               /* m a/R */
  *G = mpfr_get_d (P2.mid, MPFR_RNDN) / (mpfr_get_d (sc, MPFR_RNDN)
                                         * mpq_get_d (a) / 2);
  *eps = 0;
  if (h)
    {
      for (int i = 0; i < ADH_STRIP_CONST_N; i++)
        adh_ball_init (&c[i], 64);
      adh_strip_constants (c, adh_strip_get_material (s), 12);
      *eps = mpfr_get_d (c[ADH_STRIP_CHI_C12].mid, MPFR_RNDN) * mpq_get_d (a)
        / atof (h);
      for (int i = 0; i < ADH_STRIP_CONST_N; i++)
        adh_ball_clear (&c[i]);
    }
  adh_ball_clear (&b), adh_ball_clear (&P1), adh_ball_clear (&P2);
  mpfr_clear (sc);
}

static double
tau_of (adh_strip *s)
{
  adh_ball e[ADH_STRIP_ENGINE_N];
  double t;
  for (int i = 0; i < ADH_STRIP_ENGINE_N; i++)
    adh_ball_init (&e[i], 64);
  adh_strip_engine_constants (e, adh_strip_get_material (s), 17);
  t = mpfr_get_d (e[ADH_STRIP_TAU].mid, MPFR_RNDN);
  for (int i = 0; i < ADH_STRIP_ENGINE_N; i++)
    adh_ball_clear (&e[i]);
  return t;
}

/* (3) and (4) for one case of model (NULL: (1.4), or the half-plane
   without h); (3) is (1.4)'s operator, so the O((a/h)^2) model has (4)
   alone */
static void
check_case (const char *nu, const char *h, const char *Ls, const char *as,
            const char *model)
{
  static const double v0s[] = { -0.7, -0.2, 0.35, 0.8 };
  enum { P = 4 };
  adh_strip *s = test_strip (nu, "1", h, "1",
                             model ? model : h ? "paper" : "halfplane");
  mpq_t L, a;
  double beta1, G, eps, tau, chi, vz, qmax = 0;
  double *w;
  grid g = { 0 };
  long per = 3 * TS_N, base;

  mpq_inits (L, a, (mpq_ptr) 0);
  adh_parse_rational (L, Ls);
  adh_parse_rational (a, as);
  load_of (&beta1, &G, &eps, s, L, a, h);
  tau = tau_of (s);
  chi = tanh (0.5 * PI * tau);
  vz = 2 / (1 + beta1) - 1;           /* x = 0 */
  /* the points: the P interior ones, the pieces of each one's rule, the
     load's rule on [-1, vz], [vz, 1], and the two next to the ends */
  g.n = P + P * per + 2 * TS_N + 2;
  g.v = malloc (g.n * sizeof *g.v);
  w = malloc (g.n * sizeof *w);
  for (int i = 0; i < P; i++)
    {
      double c[4] = { -1, v0s[i] < vz ? v0s[i] : vz, v0s[i] < vz ? vz : v0s[i], 1 };
      g.v[i] = v0s[i];
      for (int k = 0; k < 3; k++)
        ts_nodes (g.v + P + i * per + k * TS_N, w + P + i * per + k * TS_N,
                  c[k], c[k + 1]);
    }
  base = P + P * per;
  ts_nodes (g.v + base, w + base, -1, vz);
  ts_nodes (g.v + base + TS_N, w + base + TS_N, vz, 1);
  g.v[g.n - 2] = -1 + 1e-8, g.v[g.n - 1] = 1 - 1e-8;
  if (grid_eval (&g, s, L, a, 10) != ADH_OK)
    goto out;

  /* (4) the loads: int Q du = (1 + b/a)/2 int Q dv = (L + i) G/2 */
  {
    double I1 = 0, I2 = 0, J = (1 + beta1) / 2;
    for (long k = base; k < base + 2 * TS_N; k++)
      {
        I1 += w[k] * J * g.Q1[k], I2 += w[k] * J * g.Q2[k];
        qmax = fmax (qmax, hypot (g.Q1[k], g.Q2[k]));
      }
    if (!(fabs (I2 - G / 2) < 1e-9 * G && fabs (I1 - mpq_get_d (L) * G / 2)
          < 1e-9 * G))
      test_fail ("nu = %s, h = %s, L = %s: int Q = %.12g + %.12g i, want "
                 "(L + i) G/2 = %.12g + %.12g i", nu, h ? h : "-", Ls, I1, I2,
                 mpq_get_d (L) * G / 2, G / 2);
    for (long k = g.n - 2; k < g.n; k++)
      if (!(hypot (g.Q1[k], g.Q2[k]) < 1e-3 * qmax))
        test_fail ("nu = %s, L = %s: |Q| = %.3g within 1e-8 of an end",
                   nu, Ls, hypot (g.Q1[k], g.Q2[k]));
  }

  /* (3) (1.4) at the interior points */
  for (int i = 0; i < P && !model; i++)
    {
      double complex Qu = g.Q1[i] + I * g.Q2[i], pv = 0, lhs, F;
      double u = g.X[i];
      for (long k = P + i * per; k < P + (i + 1) * per; k++)
        {
          double dv = g.v[k] - g.v[i];
          if (dv != 0)
            pv += w[k] * (g.Q1[k] + I * g.Q2[k] - Qu) / dv;
        }
      /* (Q(x) - Q(u)) dx/(x - u) = (Q(v) - Q(v0)) dv/(v - v0) */
      pv += Qu * log ((beta1 - u) / (1 + u));
      lhs = -PI * chi * Qu + I * pv;
      F = u + I * g.Phi[i] + eps * (mpq_get_d (L) + I) * G / 2;
      if (!(cabs (lhs - F) < 1e-8))
        test_fail ("nu = %s, h = %s, L = %s, x/a = %g: (1.4) gives %.12g + "
                   "%.12g i, the stuck slopes u + i Phi + mu P = %.12g + "
                   "%.12g i", nu, h ? h : "-", Ls, u, creal (lhs), cimag (lhs),
                   creal (F), cimag (F));
    }
out:
  grid_clear (&g);
  free (w);
  mpq_clears (L, a, (mpq_ptr) 0);
  adh_strip_free (s);
}

/* (1) Hertz at tau = 0 */
static void
check_hertz (void)
{
  adh_strip *s = test_strip ("1/2", "1", NULL, "1", "halfplane");
  mpq_t L, a;
  grid g = { 0 };
  mpq_inits (L, a, (mpq_ptr) 0);
  adh_parse_rational (L, "3/10");
  adh_parse_rational (a, "1");
  g.n = 21;
  g.v = malloc (g.n * sizeof *g.v);
  adh_strip_stress_grid (g.v, g.n);
  if (grid_eval (&g, s, L, a, 12) == ADH_OK)
    for (long i = 0; i < g.n; i++)
      {
        double u = g.X[i], q2 = sqrt (fmax (0, 1 - u * u)) / PI;
        if (!(fabs (g.Q2[i] - q2) <= 1e-12 * (1 / PI) && fabs (g.Q1[i] - 0.3 * q2)
              <= 1e-12 * (1 / PI) && fabs (g.Phi[i] + 0.3 * u) <= 1e-12
              && fabs (u - g.v[i]) <= 1e-15))
          test_fail ("nu = 1/2, L = 3/10, x/a = %g: Q = %.15g + %.15g i, "
                     "Phi = %.15g; Hertz: %.15g + %.15g i, -L u = %.15g", u,
                     g.Q1[i], g.Q2[i], g.Phi[i], 0.3 * q2, q2, -0.3 * u);
      }
  grid_clear (&g);
  adh_strip_free (s);
  {
    /* just beside tau = 0 (tau = 2e-8), where the final state's slopes
       are ill-conditioned: 12 digits still stand, within O(tau) of
       Hertz */
    grid h = { 0 };
    s = test_strip ("49999999/100000000", "1", NULL, "1", "halfplane");
    h.n = 21;
    h.v = malloc (h.n * sizeof *h.v);
    adh_strip_stress_grid (h.v, h.n);
    if (grid_eval (&h, s, L, a, 12) == ADH_OK)
      for (long i = 1; i + 1 < h.n; i++)     /* b/a = 1 - O(tau) */
        {
          double u = h.X[i], q2 = sqrt (fmax (0, 1 - u * u)) / PI;
          if (!(fabs (h.Q2[i] - q2) < 1e-6 && fabs (h.Phi[i] + 0.3 * u) < 1e-6))
            test_fail ("nu = 1/2 - 1e-8, x/a = %g: Q_2 = %.12g, Phi = %.12g "
                       "against Hertz %.12g, -L u = %.12g", u, h.Q2[i],
                       h.Phi[i], q2, -0.3 * u);
        }
    grid_clear (&h);
    adh_strip_free (s);
  }
  mpq_clears (L, a, (mpq_ptr) 0);
}

/* (2) L = 0 against the symmetric stresses (model NULL: (1.4), or the
   half-plane without h) */
static void
check_symmetric (const char *nu, const char *h, const char *model)
{
  adh_strip *s = test_strip (nu, "1", h, "1",
                             model ? model : h ? "paper" : "halfplane");
  mpq_t L, a;
  double Q1[11], Q2[11];
  int d1[11], d2[11];
  grid g = { 0 };
  mpq_inits (L, a, (mpq_ptr) 0);
  adh_parse_rational (a, "1");
  g.n = 11;
  g.v = malloc (g.n * sizeof *g.v);
  adh_strip_stress_grid (g.v, g.n);
  if (adh_strip_stress (Q1, Q2, d1, d2, NULL, s, a, g.v, g.n, 10) != ADH_OK)
    test_fail ("stress: %s", adh_message ());
  else if (grid_eval (&g, s, L, a, 10) == ADH_OK)
    for (long i = 0; i < g.n; i++)
      if (!(fabs (g.Q1[i] - Q1[i]) < 1e-10 && fabs (g.Q2[i] - Q2[i]) < 1e-10))
        test_fail ("h = %s, L = 0, u = %g: Q = %.12g + %.12g i, the "
                   "symmetric stresses %.12g + %.12g i", h ? h : "-", g.v[i],
                   g.Q1[i], g.Q2[i], Q1[i], Q2[i]);
  grid_clear (&g);
  mpq_clears (L, a, (mpq_ptr) 0);
  adh_strip_free (s);
}

int
main (void)
{
  check_hertz ();
  check_symmetric ("1/3", NULL, NULL);
  check_symmetric ("1/3", "10", NULL);
  /* the O((a/h)^2) model's (its two discretisations of the
     superposition) against its symmetric stresses (the series' psi in
     (2.6)) at a/h = 1/2, where its q_2(0) = 0.75587 differs from
     (1.4)'s in the third digit (h = 10a, 0.6 s more, adds nothing a
     case further from (1.4) does not check) */
  check_symmetric ("0", "2", "order2");
  check_case ("1/3", NULL, "3/10", "1", NULL);
  check_case ("1/3", "10", "3/10", "1", NULL);
  check_case ("0", "4", "-1/10", "1", NULL);
  check_case ("1/3", "10", "3/10", "1", "order2");
  return test_exit ();
}
