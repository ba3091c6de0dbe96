/* t-stress.c -- the contact stresses of src/strip/stress.c.

   Scaled as there: q(a u) = (m a/R) Q(u), f~(a u) = (m a/R) F(u).  For
   nu = 0 and 3/10 at h = 30, a = 1 (the series), nu = 3/10 at a = 3 with
   the closed form K = 5 (beyond the series' radius), and nu = 3/10 at
   h = 10^30 (the half-plane):
   (1) int Q_2 du = G/2, i.e. int q_2 = P_2 of (2.17), to 1e-12, and
       int Q_1 du = 0 (P_1 = 0), by tanh-sinh on [-1, 0] and [0, 1]
       (at h = 10^30 G/2 = 1/(2 delta_1): the half-plane load);
   (2) the integral equation (2.3) itself at interior points:
       -pi chi Q(u) + i PV int Q(v)/(v - u) dv = F(u), the principal value
       by subtracting Q(u) (PV int dv/(v - u) = ln((1 - u)/(1 + u))), to
       1e-8 (the nested quadrature's own accuracy);
   (3) q_1 odd, q_2 even; both bounded, and vanishing at the edges:
       |Q(+-(1 - 1e-10))| below 1e-4 max |Q|; the two quadrature levels
       agree to ADH_STRESS_TOL;
   These cases include a/h = 1/4 (h = 4, a = 1) for nu = 0 and 1/3 (0.49 in t-load-cli.sh),
   where the series is summed past its old radius, to its cut.
   (4) nu = 1/2 (tau = chi = 0): q_2 is the Hertz pressure
       (m/(pi R)) sqrt(a^2 - x^2) for any h, Q_2 = sqrt(1 - u^2)/pi.
   (5) The O((a/h)^2) model by its collocation (colloc.c): the traction
       reconstructed by (2.6) from its psi, c(a) and rho(a) must satisfy
       (2.3) with its f~ (the solvability condition (C)), and its moments
       must be the model's P_2 (equation (P)) and M_1 (equation (M)), to
       1e-12, by quadrature. */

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
#include "tests.h"
#include "strip/impl.h"

typedef double complex (*ufn) (void *ctx, double u);

/* int_lo^hi f by tanh-sinh (ends may be singular), step 1/16 on
   [-5, 5]: the step 1/32 of before gave the same loads to 4e-16 and the
   same residuals of (2.3) (1e-10 .. 2e-9, the stresses' own accuracy,
   against the tolerance 1e-8), at twice the evaluations of Q. */
static double complex
ts (ufn f, void *c, double lo, double hi)
{
  double step = 1.0 / 16, r = 0.5 * (hi - lo);
  double complex s = 0;
  for (int j = -80; j <= 80; j++)
    {
      double t = j * step, e = 0.5 * ADH_PI * sinh (t), ce = cosh (e);
      double w = 0.5 * ADH_PI * cosh (t) / (ce * ce), d = r * exp (-fabs (e)) / ce;
      if (d <= 0 || w < 1e-300)
        continue;
      s += w * f (c, e >= 0 ? hi - d : lo + d);
    }
  return s * step * r;
}

/* int_-1^1 f, cut at 0 and at u. */
static double complex
ts_cut (ufn f, void *c, double u)
{
  double cut[4] = { -1, 0, u, 1 };
  double complex s = 0;
  if (!(u > -1 && u < 1))
    cut[2] = 1;            /* no cut but 0 */
  else if (u < 0)
    cut[1] = u, cut[2] = 0;
  for (int i = 0; i < 3; i++)
    if (cut[i + 1] > cut[i])
      s += ts (f, c, cut[i], cut[i + 1]);
  return s;
}

static double complex
Q_at (void *c, double u)
{
  double complex Q;
  _adh_stress_Q ((double *) &Q, NULL, (const adh_stress *) c, u);
  return Q;
}

typedef struct
{
  const adh_stress *s;
  double u;
  double complex Qu;
} pv_ctx;

static double complex
pv_at (void *vc, double v)
{
  pv_ctx *c = (pv_ctx *) vc;
  double complex Q;
  if (fabs (v - c->u) < 1e-9)
    return 0;
  _adh_stress_Q ((double *) &Q, NULL, c->s, v);
  return (Q - c->Qu) / (v - c->u);
}

/* The strip E = 1, R = 100 with nu, h, a and K (order 1 or 2), and its
   load at a. */
typedef struct
{
  adh_material m;
  adh_series st;
  adh_series_point pt;
  mpq_t E, qh, R, qa;
} fixture;

static int
fix_init (fixture *f, const char *nu, const char *h, const char *a, long K,
          int order)
{
  adh_material_init (&f->m);
  test_material_nu (&f->m, nu);
  mpq_inits (f->E, f->qh, f->R, f->qa, (mpq_ptr) 0);
  adh_parse_rational (f->E, "1");
  adh_parse_rational (f->qh, h);
  adh_parse_rational (f->R, "100");
  adh_parse_rational (f->qa, a);
  if (_adh_series_init (&f->st, &f->m, f->E, f->qh, f->R, 100, K) != ADH_OK)
    abort ();
  f->st.order = order;
  _adh_series_point_init (&f->pt, f->st.prec);
  return _adh_series_load (&f->pt, &f->st, f->qa, ADH_LOAD_FORM_217);
}

static void
fix_clear (fixture *f)
{
  _adh_series_point_clear (&f->pt);
  _adh_series_clear (&f->st);
  adh_material_clear (&f->m);
  mpq_clears (f->E, f->qh, f->R, f->qa, (mpq_ptr) 0);
}

static void
check_case (const char *nu, const char *h, const char *a, long K)
{
  fixture f;
  adh_stress s;
  double G, qmax = 0;
  double complex I0;
  const double us[] = { -0.85, -0.4, 0.1, 0.35, 0.7 };

  if (fix_init (&f, nu, h, a, K, 1) != ADH_OK
      || _adh_stress_init (&s, &f.st, &f.pt) != ADH_OK)
    {
      test_fail ("nu = %s, h = %s, a = %s, K = %ld: no load", nu, h, a, K);
      fix_clear (&f);
      return;
    }
  G = mpfr_get_d (f.pt.ratio.mid, MPFR_RNDN) / mpfr_get_d (f.st.delta1.mid, MPFR_RNDN);

  /* (1) the loads */
  I0 = ts_cut (Q_at, &s, 2);
  if (!(fabs (cimag (I0) - G / 2) < 1e-12 && fabs (creal (I0)) < 1e-13))
    test_fail ("nu = %s, h = %s, a = %s, K = %ld: int Q = %.15g + %.15g i, "
               "want 0 + %.15g i (P_2 of (2.17))", nu, h, a, K, creal (I0),
               cimag (I0), G / 2);
  if (h[1] == 'e' && !(fabs (cimag (I0) - 0.5 / mpfr_get_d (f.st.delta1.mid, MPFR_RNDN)) < 1e-12))
    test_fail ("nu = %s, h = %s: int Q_2 = %.15g, half-plane 1/(2 delta_1) = "
               "%.15g", nu, h, cimag (I0),
               0.5 / mpfr_get_d (f.st.delta1.mid, MPFR_RNDN));

  /* (3) symmetry, levels, edges */
  for (double u = -0.95; u < 0.96; u += 0.05)
    {
      double complex Q, Qc, Qm;
      _adh_stress_Q ((double *) &Q, (double *) &Qc, &s, u);
      _adh_stress_Q ((double *) &Qm, NULL, &s, -u);
      qmax = fmax (qmax, cabs (Q));
      if (!isfinite (cabs (Q)) || cabs (Q - Qc) > ADH_STRESS_TOL * 0.3
          || fabs (creal (Q) + creal (Qm)) > 1e-13
          || fabs (cimag (Q) - cimag (Qm)) > 1e-13)
        test_fail ("nu = %s, h = %s, a = %s, K = %ld, u = %g: Q = %.15g + "
                   "%.15g i, Q(-u) = %.15g + %.15g i, coarser level %.15g + "
                   "%.15g i", nu, h, a, K, u, creal (Q), cimag (Q), creal (Qm),
                   cimag (Qm), creal (Qc), cimag (Qc));
    }
  for (int sgn = -1; sgn <= 1; sgn += 2)
    {
      double complex Q;
      _adh_stress_Q ((double *) &Q, NULL, &s, sgn * (1 - 1e-10));
      if (!(cabs (Q) < 1e-4 * qmax))
        test_fail ("nu = %s, h = %s: |Q| = %.3g at u = %d (1 - 1e-10)", nu, h,
                   cabs (Q), sgn);
    }

  /* (2) the integral equation at interior points */
  for (int i = 0; i < 5; i++)
    {
      pv_ctx c = { &s, us[i], 0 };
      double complex lhs, F;
      _adh_stress_Q ((double *) &c.Qu, NULL, &s, us[i]);
      lhs = -ADH_PI * s.chi * c.Qu
        + I * (ts_cut (pv_at, &c, us[i]) + c.Qu * log ((1 - us[i]) / (1 + us[i])));
      _adh_stress_F ((double *) &F, &s, us[i]);
      if (!(cabs (lhs - F) < 1e-8))
        test_fail ("nu = %s, h = %s, a = %s, K = %ld, u = %g: (2.3) gives "
                   "%.12g + %.12g i, f~ = %.12g + %.12g i", nu, h, a, K, us[i],
                   creal (lhs), cimag (lhs), creal (F), cimag (F));
    }

  /* (4) Hertz at tau = 0 */
  if (s.tau == 0)
    for (double u = -0.9; u < 1; u += 0.3)
      {
        double complex Q;
        _adh_stress_Q ((double *) &Q, NULL, &s, u);
        if (!(fabs (cimag (Q) - sqrt (1 - u * u) / ADH_PI) < 1e-12))
          test_fail ("nu = 1/2, u = %g: Q_2 = %.15g, Hertz %.15g", u,
                     cimag (Q), sqrt (1 - u * u) / ADH_PI);
      }
  _adh_stress_clear (&s);
  fix_clear (&f);
}

static double complex
uQ1_at (void *c, double u)
{
  double complex Q;
  _adh_stress_Q ((double *) &Q, NULL, (const adh_stress *) c, u);
  return u * creal (Q);
}

/* The O((a/h)^2) model's traction from its collocation (colloc.c):
   P^ = P_2/(m a^2/R) and M^ = M_1/(m a^3/R) of the model beside it. */
static int
order2_stress (adh_stress *s, double *P, double *M, const char *nu,
               const char *h, const char *a)
{
  adh_strip *pb = test_strip (nu, "1", h, "1", "order2");
  adh_strip_result res;
  adh_colloc c;
  adh_ball P2, ratio;
  mpfr_t Pm, Mm, one;
  mpq_t qa;
  int st;

  _adh_colloc_init (&c);
  adh_ball_init (&P2, 64);
  adh_ball_init (&ratio, 64);
  mpq_init (qa);
  adh_parse_rational (qa, a);
  st = _adh_strip_colloc (&P2, &ratio, NULL, &res, pb, qa, 16, &c);
  if (st == ADH_OK)
    {
      mpfr_inits2 (c.prec, Pm, Mm, one, (mpfr_ptr) 0);
      mpfr_set_ui (one, 1, MPFR_RNDN);
      _adh_colloc_at (Pm, Mm, &c, one);
      *P = mpfr_get_d (Pm, MPFR_RNDN);
      *M = mpfr_get_d (Mm, MPFR_RNDN);
      st = _adh_stress_init_poly (s, mpfr_get_d (c.tau, MPFR_RNDN),
                                  (const mpfr_t *) c.psi, c.J, c.prec,
                                  1 + mpfr_get_d (c.B2, MPFR_RNDN) * *P,
                                  mpfr_get_d (c.X, MPFR_RNDN) * *P
                                  + mpfr_get_d (c.B1, MPFR_RNDN) * *M);
      mpfr_clears (Pm, Mm, one, (mpfr_ptr) 0);
    }
  _adh_colloc_clear (&c);
  adh_ball_clear (&P2);
  adh_ball_clear (&ratio);
  mpq_clear (qa);
  adh_strip_free (pb);
  return st;
}

static void
check_order2 (const char *nu, const char *h, const char *a)
{
  adh_stress s;
  double P, M, I1;
  double complex I0;

  if (order2_stress (&s, &P, &M, nu, h, a) != ADH_OK)
    {
      test_fail ("order 2, nu = %s, h = %s, a = %s: no load: %s", nu, h, a,
                 adh_message ());
      return;
    }
  /* int Q du = P^ (i.e. int q_2 = P_2), int u Q_1 du = M^ (int x q_1 =
     M_1), in the units of (2.6)'s scaling */
  I0 = ts_cut (Q_at, &s, 2);
  I1 = creal (ts_cut (uQ1_at, &s, 2));
  if (!(fabs (cimag (I0) - P) < 1e-12 * P && fabs (creal (I0)) < 1e-13))
    test_fail ("order 2, nu = %s, h = %s, a = %s: int Q = %.15g + %.15g i, "
               "the model's P^ = %.15g", nu, h, a, creal (I0), cimag (I0), P);
  if (!(fabs (I1 - M) < 1e-12 * P))
    test_fail ("order 2, nu = %s, h = %s, a = %s: int u Q_1 = %.15g, the "
               "model's M^ = %.15g", nu, h, a, I1, M);
  for (double u = -0.7; u < 0.85; u += 0.45)
    {
      pv_ctx c = { &s, u, 0 };
      double complex lhs, F;
      _adh_stress_Q ((double *) &c.Qu, NULL, &s, u);
      lhs = -ADH_PI * s.chi * c.Qu
        + I * (ts_cut (pv_at, &c, u) + c.Qu * log ((1 - u) / (1 + u)));
      _adh_stress_F ((double *) &F, &s, u);
      if (!(cabs (lhs - F) < 1e-8))
        test_fail ("order 2, nu = %s, h = %s, a = %s, u = %g: (2.3) gives "
                   "%.12g + %.12g i, f~ = %.12g + %.12g i", nu, h, a, u,
                   creal (lhs), cimag (lhs), creal (F), cimag (F));
    }
  _adh_stress_clear (&s);
}

int
main (void)
{
  check_case ("0", "30", "1", 0);
  check_case ("3/10", "30", "1", 0);
  check_case ("3/10", "30", "3", 5);
  check_case ("3/10", "1e30", "1", 0);
  check_case ("1/2", "3", "1", 0);
  /* a/h = 1/4, beyond the old radius of the series (issue 11): the
     series summed to its cut */
  check_case ("0", "4", "1", 0);
  check_case ("1/3", "4", "1", 0);
  check_order2 ("1/3", "4", "1");
  check_order2 ("3/10", "30", "1");
  check_order2 ("0", "10", "1/2");
  check_order2 ("1/2", "5", "1");
  /* beyond the order-2 series' reach, where its stresses once printed
     3 of 10 digits (nu = 0, a/h = 1/2) */
  check_order2 ("0", "2", "1");
  return test_exit ();
}
