/* t-radius.c -- the radius of convergence of (2.19), src/strip/radius.c.

   (1) F against an independent evaluation: its Fourier series.  From
       ln |sin w| = -ln 2 - sum_k cos(2kw)/k and int_0^oo cos(2k(phi + tau
       u/2)) e^-u du = (cos 2k phi - k tau sin 2k phi)/(1 + k^2 tau^2),
           H(phi) = -ln 2 - sum_k (cos 2k phi - k tau sin 2k phi)/(k (1 + k^2 tau^2)),
           F(psi) = (1/2) ln(1 + tau^2) + H(psi + atan tau) - H(psi + pi/2),
       summed to 1e6 terms (tail below 1/(tau 1e6)); and the maximum of
       adh_strip_radius against the Fourier maximum (grid, then golden sections).
   (2) The theory against the engine: at n = 2000, 10^4, 5 10^4, for
       nu = 0, 1/4, 3/10, 49/100, ln |A_n^0|/n must equal F at the phase
       measured from the engine's own delta_n - i gamma_n, to within
       3 ln(n)/n (the Riemann sum's error).  This is what makes rho(tau)
       trustworthy for the materials whose maximum lies beyond any n that
       can be computed (docs/convergence.md).
   (3) the maxima that can be reached: nu = 0, max |A_n^0|^(1/n) over
       20 <= n <= 2000 within 2 % of exp(max F) (measured: n = 905, 0.7 %
       above); nu = 1/4, max over 10^5 <= n <= 2 10^5 within 0.1 % (measured:
       n = 162 500, 0.005 % above) -- a maximum the theory places at
       n = 1.8 10^5 before any A_n^0 that far is computed; and tau = 0 gives
       an infinite radius. */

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
#include "tests.h"
#include "strip/impl.h"

/* The terms from k = 10^6 down to 1 (the small ones first); cos and sin
   of 2 k phi by rotation through -2 phi, restarted from cos and sin
   themselves every 1000 terms (a rotation's rounding, below 1e-13 after
   1000 steps, is smaller than that of the argument 2 k phi itself). */
static double
fourier_H (double phi, double tau)
{
  const double c1 = cos (2 * phi), s1 = sin (2 * phi);
  double s = 0;
  for (long k0 = 1000000; k0 >= 1; k0 -= 1000)
    {
      double c = cos (2 * k0 * phi), sn = sin (2 * k0 * phi), cn;
      for (long k = k0; k > k0 - 1000; k--)
        {
          s += (c - k * tau * sn) / (k * (1 + (double) k * k * tau * tau));
          cn = c * c1 + sn * s1;
          sn = sn * c1 - c * s1;
          c = cn;
        }
    }
  return -log (2.0) - s;
}

/* F at psi = pi/2 - tau s/2, by the Fourier series; each (tau, s) is
   summed once (the grid, the golden sections and the spot checks below
   meet at the same points). */
static double
fourier_F (double tau, double s)
{
  static double memo[128][3];
  static int nmemo;
  double psi = 0.5 * ADH_PI - 0.5 * tau * s, f;
  for (int i = 0; i < nmemo; i++)
    if (memo[i][0] == tau && memo[i][1] == s)
      return memo[i][2];
  f = 0.5 * log1p (tau * tau) + fourier_H (psi + atan (tau), tau)
    - fourier_H (psi + 0.5 * ADH_PI, tau);
  if (nmemo < 128)
    {
      memo[nmemo][0] = tau;
      memo[nmemo][1] = s;
      memo[nmemo++][2] = f;
    }
  return f;
}

static double
tau_of (const char *nu)
{
  adh_material m;
  double t;
  adh_material_init (&m);
  test_material_nu (&m, nu);
  t = adh_material_tau_d (&m);
  adh_material_clear (&m);
  return t;
}

static void
check_fourier (const char *nu)
{
  double tau = tau_of (nu), best = -INFINITY, lmax, arg = 0, lo, hi;
  const double s[] = { -3.0, 0.5, 2.0, 7.0 };
  for (int i = 0; i < 4; i++)
    {
      double a = adh_strip_radius_F (tau, s[i]), b = fourier_F (tau, s[i]);
      if (!(fabs (a - b) < 2e-5))
        test_fail ("nu = %s, s = %g: F = %.10g by quadrature, %.10g by "
                   "Fourier", nu, s[i], a, b);
    }
  adh_strip_radius (tau, &lmax);
  for (double x = -2; x <= 4; x += 0.25)
    if (fourier_F (tau, x) > best)
      best = fourier_F (tau, x), arg = x;
  lo = arg - 0.25;
  hi = arg + 0.25;
  {
    /* golden sections: one new point, hence one new sum, each step */
    const double r = 0.5 * (sqrt (5.0) - 1);
    double m1 = hi - r * (hi - lo), m2 = lo + r * (hi - lo);
    double f1 = fourier_F (tau, m1), f2 = fourier_F (tau, m2);
    for (int it = 0; it < 24; it++)
      if (f1 > f2)
        {
          hi = m2, m2 = m1, f2 = f1;
          m1 = hi - r * (hi - lo), f1 = fourier_F (tau, m1);
        }
      else
        {
          lo = m1, m1 = m2, f1 = f2;
          m2 = lo + r * (hi - lo), f2 = fourier_F (tau, m2);
        }
  }
  best = fmax (best, fourier_F (tau, 0.5 * (lo + hi)));
  if (!(fabs (lmax - best) < 2e-5))
    test_fail ("nu = %s: max F = %.10g, Fourier grid max %.10g", nu, lmax,
               best);
}

typedef struct
{
  double tau, maxlog;     /* max ln|A_n|/n over 20 <= n <= 2000 */
  double maxlog2;         /* over 1e5 <= n <= 2e5 */
  const char *nu;
} theory_ctx;

static int
theory_row (void *vc, const adh_row *row)
{
  theory_ctx *c = (theory_ctx *) vc;
  long n = row->n;
  mpfr_t t;
  double l, psi, s, F, tol;

  if (!row->has_A0 || n < 20)
    return ADH_OK;
  mpfr_init2 (t, 64);
  mpfr_abs (t, row->A0.mid, MPFR_RNDN);
  mpfr_log (t, t, MPFR_RNDN);
  l = mpfr_get_d (t, MPFR_RNDN) / n;
  mpfr_clear (t);
  if (n <= 2000)
    c->maxlog = fmax (c->maxlog, l);
  if (n >= 100000)
    c->maxlog2 = fmax (c->maxlog2, l);
  if (n != 2000 && n != 10000 && n != 50000)
    return ADH_OK;
  /* the phase of delta_n - i gamma_n, then s = (pi/2 - psi) 2/tau */
  psi = atan2 (-mpfr_get_d (row->gamma.mid, MPFR_RNDN),
               mpfr_get_d (row->delta.mid, MPFR_RNDN));
  s = (0.5 * ADH_PI - psi) * 2 / c->tau;
  F = adh_strip_radius_F (c->tau, s);
  tol = 3 * log ((double) n) / n;
  if (!(fabs (F - l) < tol))
    test_fail ("nu = %s, n = %ld: ln|A_n|/n = %.8g but F(phase) = %.8g "
               "(tolerance %.2g)", c->nu, n, l, F, tol);
  return ADH_OK;
}

static void
check_theory (const char *nu, long nmax)
{
  adh_material m;
  theory_ctx c;
  double lmax;
  int st;

  adh_material_init (&m);
  test_material_nu (&m, nu);
  c.tau = adh_material_tau_d (&m);
  c.maxlog = c.maxlog2 = -INFINITY;
  c.nu = nu;
  st = adh_run (&m, nmax, 64, theory_row, &c);
  if (st != ADH_OK)
    test_fail ("nu = %s: adh_run status %d", nu, st);
  adh_strip_radius (c.tau, &lmax);
  if (nu[0] == '0' && nu[1] == '\0'
      && !(c.maxlog > lmax - 0.02 && c.maxlog < lmax + 0.02))
    test_fail ("nu = 0: max ln|A_n|/n (n <= 2000) = %.6g, max F = %.6g",
               c.maxlog, lmax);
  if (nmax >= 200000 && !(fabs (c.maxlog2 - lmax) < 1e-3))
    test_fail ("nu = %s: max ln|A_n|/n (1e5 <= n <= 2e5) = %.6g, max F = %.6g",
               nu, c.maxlog2, lmax);
  adh_material_clear (&m);
}

int
main (void)
{
  double l;
  check_fourier ("0");
  check_fourier ("3/10");
  check_theory ("0", 50000);
  check_theory ("1/4", 200000);
  check_theory ("3/10", 50000);
  check_theory ("49/100", 50000);
  if (!(isinf (adh_strip_radius (0, &l)) && l < 0))
    test_fail ("tau = 0: the radius should be infinite");
  return test_exit ();
}
