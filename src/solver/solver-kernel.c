/* solver-kernel.c -- the material and the smooth kernel remainders of the
   superposition solver (impl.h).

   With g_1 = 1 - L_1, g_2 = 1 - L_2, g_12 = chi (L_12 - 1) written without
   cancellation (as in constants.c, sh 2s - ch 2s = -e^-2s and
   chi/(kappa - 1) = 1/(kappa + 1)):
       g_1 = (2 kappa e^-2s + (2s - 1)^2 + kappa^2)/D,
       g_2 = (2 kappa e^-2s + (2s + 1)^2 + kappa^2)/D,
       g_12 = -(kappa^2 - 1 + 4 s^2)/D,   D = 2 kappa ch 2s + 4 s^2 + 1 + kappa^2,
   the remainders of the derivative form of (1.1) are
       r_j(z) = int_0^oo g_j(s) sin(zs) ds,  rho(z) = int_0^oo g_12(s) cos(zs) ds.
   They are analytic for |Im z| < 2 (g ~ s^2 e^-2s), so a Chebyshev series
   on [-zmax, zmax] converges like ((2 + sqrt(4 + zmax^2))/zmax)^-n.  The
   s-integrals use composite Gauss-Legendre panels on [0, 28] (g < 1e-22
   beyond): the poles of 1/D lie at least about 0.7 from the real axis,
   and a panel of width 1/2 with 20 nodes then converges like 6^-40.  The
   same nodes give chi c_12 = rho(0) and b_j = (1/2) int g_j s ds for the
   truncated models: an evaluation independent of constants.c.
   The kernels themselves (the punch's displacement) are the integrals
   of the remainders, R_2(z) = int g_2 (1 - cos zs)/s ds and P(z) =
   int g_12 sin(zs)/s ds, on the same nodes, and
       c_2 = ln 2 + int_0^oo (e^-2s - g_2(s))/s ds:
   docs/math.md's c_2 = int_0^1 L_2/s + int_1^oo (L_2 - 1)/s - gamma_E
   with the step at s = 1 traded for 1 - e^-2s, whose own integral
   against 1/s is Ein(2) - E_1(2) = gamma_E + ln 2, so that the integrand
   is smooth and decays like e^-2s. */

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
#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include "solver/impl.h"

#define SV_SMAX 28.0L

int
_adh_sv_mat_set (sv_mat *sm, const adh_material *m)
{
  mpfr_t t, u, pi;
  mpq_t q;

  mpfr_inits2 (160, t, u, pi, (mpfr_ptr) 0);
  mpq_init (q);
  mpfr_const_pi (pi, MPFR_RNDN);
  if (m->kappa_exact)
    {
      /* kappa, chi, kappa^2 - 1 exact; tau = ln(kappa)/pi */
      mpfr_set_q (t, m->kappa, MPFR_RNDN);
      sm->kappa = mpfr_get_ld (t, MPFR_RNDN);
      mpfr_log (u, t, MPFR_RNDN);
      mpfr_div (u, u, pi, MPFR_RNDN);
      mpq_mul (q, m->kappa, m->kappa);
      {
        mpq_t one;
        mpq_init (one);
        mpq_set_ui (one, 1, 1);
        mpq_sub (q, q, one);
        mpq_clear (one);
      }
      mpfr_set_q (t, q, MPFR_RNDN);
      sm->km1sq = mpfr_get_ld (t, MPFR_RNDN);
      mpfr_set_q (t, m->chi, MPFR_RNDN);
      sm->chi = mpfr_get_ld (t, MPFR_RNDN);
    }
  else
    {
      /* tau given: kappa = e^(pi tau), kappa^2 - 1 = expm1(2 pi tau),
         chi = th(pi tau/2) */
      mpfr_set_q (u, m->tau, MPFR_RNDN);
      mpfr_mul (t, u, pi, MPFR_RNDN);
      mpfr_exp (t, t, MPFR_RNDN);
      sm->kappa = mpfr_get_ld (t, MPFR_RNDN);
      mpfr_mul (t, u, pi, MPFR_RNDN);
      mpfr_mul_2ui (t, t, 1, MPFR_RNDN);
      mpfr_expm1 (t, t, MPFR_RNDN);
      sm->km1sq = mpfr_get_ld (t, MPFR_RNDN);
      mpfr_mul (t, u, pi, MPFR_RNDN);
      mpfr_div_2ui (t, t, 1, MPFR_RNDN);
      mpfr_tanh (t, t, MPFR_RNDN);
      sm->chi = mpfr_get_ld (t, MPFR_RNDN);
    }
  sm->tau = mpfr_get_ld (u, MPFR_RNDN);
  /* delta_0 = (pi/2)/ch(pi tau/2) */
  mpfr_mul (t, u, pi, MPFR_RNDN);
  mpfr_div_2ui (t, t, 1, MPFR_RNDN);
  mpfr_cosh (t, t, MPFR_RNDN);
  mpfr_div (t, pi, t, MPFR_RNDN);
  mpfr_div_2ui (t, t, 1, MPFR_RNDN);
  sm->delta0 = mpfr_get_ld (t, MPFR_RNDN);
  mpq_clear (q);
  mpfr_clears (t, u, pi, (mpfr_ptr) 0);
  return ADH_OK;
}

/* P_n(z) into *pn (by the three-term recurrence) and P_n'(z) returned. */
static sv_real
legendre (sv_real z, int n, sv_real *pn)
{
  sv_real p0 = 1, p1 = z;
  for (int k = 2; k <= n; k++)
    {
      sv_real p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k;
      p0 = p1;
      p1 = p2;
    }
  *pn = p1;
  return n * (z * p1 - p0) / (z * z - 1);
}

void
_adh_sv_gauss_legendre (sv_real *x, sv_real *w, int n)
{
  const sv_real pi = 3.14159265358979323846264338327950288L;
  for (int i = 0; i < n; i++)
    {
      sv_real z = cosl (pi * (i + 0.75L) / (n + 0.5L)), pn, dp;
      for (int it = 0; it < 100; it++)
        {
          sv_real dz;
          dp = legendre (z, n, &pn);
          dz = pn / dp;
          z -= dz;
          if (fabsl (dz) < 1e-21L && it > 0)
            break;
        }
      dp = legendre (z, n, &pn);
      x[i] = z;
      w[i] = 2 / ((1 - z * z) * dp * dp);
    }
}

/* g_1, g_2, g_12 at s >= 0. */
static void
gfun (sv_real g[3], const sv_mat *sm, sv_real s)
{
  sv_real e = expl (-2 * s), k = sm->kappa;
  sv_real D = k * (1 / e + e) + 4 * s * s + 1 + k * k;
  g[0] = (2 * k * e + (2 * s - 1) * (2 * s - 1) + k * k) / D;
  g[1] = (2 * k * e + (2 * s + 1) * (2 * s + 1) + k * k) / D;
  g[2] = -(sm->km1sq + 4 * s * s) / D;
}

/* The strip's R_2 (even) and P (odd) as Chebyshev series on the
   remainders' interval, from their values f[2 i], f[2 i + 1] at the
   Chebyshev points (kernel_compute). */
static int
kernel_integrals (sv_kernel *k, const sv_real *f)
{
  const sv_real pi = 3.14159265358979323846264338327950288L;
  int n = k->nr;
  sv_real *c = malloc (sizeof (sv_real) * (size_t) n);

  if (c == NULL)
    return ADH_ENOMEM;
  k->nie = (n + 1) / 2;
  k->nio = n / 2;
  k->cR2e = c;
  k->cPo = c + k->nie;
  for (int j = 0; j < n; j++)
    {
      sv_real a = 0, b = 0;
      for (int i = 0; i < n; i++)
        {
          sv_real t = cosl (pi * j * (i + 0.5L) / n);
          a += f[2 * i] * t;
          b += f[2 * i + 1] * t;
        }
      a *= (j == 0 ? 1 : 2) / (sv_real) n;
      b *= (j == 0 ? 1 : 2) / (sv_real) n;
      if (j % 2 == 0)
        k->cR2e[j / 2] = a;
      else
        k->cPo[j / 2] = b;
    }
  return ADH_OK;
}

static int
kernel_compute (sv_kernel *k, const sv_mat *sm, int model, sv_real eta,
                const sv_disc *d)
{
  const sv_real pi = 3.14159265358979323846264338327950288L;
  int np = (int) ceill (SV_SMAX / d->pw), ns = np * d->pq;
  sv_real gx[64], gw[64];
  sv_real *s = malloc (sizeof (sv_real) * 4 * (size_t) ns);
  sv_real *g, *f, *fi;
  int st;

  k->model = model;
  k->c1 = k->c2 = k->c12 = NULL;
  k->cR2e = k->cPo = NULL;
  k->nr = k->nie = k->nio = 0;
  if (s == NULL)
    return ADH_ENOMEM;
  g = s + ns;
  _adh_sv_gauss_legendre (gx, gw, d->pq);
  k->chi_c12 = k->b1 = k->b2 = 0;
  k->c2k = logl (2);
  for (int p = 0; p < np; p++)
    for (int i = 0; i < d->pq; i++)
      {
        int l = p * d->pq + i;
        sv_real gg[3], wt = gw[i] * d->pw / 2;
        s[l] = (p + (gx[i] + 1) / 2) * d->pw;
        gfun (gg, sm, s[l]);
        for (int j = 0; j < 3; j++)
          g[3 * l + j] = gg[j] * wt;   /* weights folded in */
        k->chi_c12 += g[3 * l + 2];
        k->b1 += g[3 * l] * s[l] / 2;
        k->b2 += g[3 * l + 1] * s[l] / 2;
        k->c2k += (expl (-2 * s[l]) - gg[1]) / s[l] * wt;
      }
  if (model == ADH_SOLVER_STRIP)
    {
      /* Chebyshev terms for about 1e-22, below long double's 5e-20 */
      sv_real zm = 2 * eta * 1.0001L + 1e-30L;
      sv_real rho = (2 + sqrtl (4 + zm * zm)) / zm;
      int n = (int) ceill (50.7L / logl (rho)) + 8;
      if (n < 8)
        n = 8;
      k->zmax = zm;
      k->nr = n;
      f = malloc (sizeof (sv_real) * 6 * (size_t) n);
      fi = malloc (sizeof (sv_real) * 2 * (size_t) n);
      if (f == NULL || fi == NULL)
        {
          free (f);
          free (fi);
          free (s);
          return ADH_ENOMEM;
        }
      k->c1 = f + 3 * n;
      k->c2 = f + 4 * n;
      k->c12 = f + 5 * n;
      for (int i = 0; i < n; i++)
        {
          sv_real z = zm * cosl (pi * (i + 0.5L) / n);
          sv_real a1 = 0, a2 = 0, a12 = 0, ai = 0, bi = 0;
          for (int l = 0; l < ns; l++)
            {
              sv_real sn = sinl (z * s[l]), cs = cosl (z * s[l]);
              /* 1 - cos = 2 sin^2(zs/2): no cancellation at small zs */
              sv_real h = sinl (z * s[l] / 2);
              a1 += g[3 * l] * sn;
              a2 += g[3 * l + 1] * sn;
              a12 += g[3 * l + 2] * cs;
              /* R_2 and P at z, for kernel_integrals: sin(zs) serves
                 both */
              ai += g[3 * l + 1] * 2 * h * h / s[l];
              bi += g[3 * l + 2] * sn / s[l];
            }
          f[3 * i] = a1;
          f[3 * i + 1] = a2;
          f[3 * i + 2] = a12;
          fi[2 * i] = ai;
          fi[2 * i + 1] = bi;
        }
      for (int j = 0; j < n; j++)
        {
          sv_real a1 = 0, a2 = 0, a12 = 0;
          for (int i = 0; i < n; i++)
            {
              sv_real c = cosl (pi * j * (i + 0.5L) / n);
              a1 += f[3 * i] * c;
              a2 += f[3 * i + 1] * c;
              a12 += f[3 * i + 2] * c;
            }
          k->c1[j] = 2 * a1 / n;
          k->c2[j] = 2 * a2 / n;
          k->c12[j] = 2 * a12 / n;
        }
      k->c1[0] /= 2;
      k->c2[0] /= 2;
      k->c12[0] /= 2;
      /* the odd coefficients of r_j, the even ones of rho, packed into
         f's head (scratch until now) */
      k->nodd = n / 2;
      k->neven = (n + 1) / 2;
      k->c1o = f;
      k->c2o = f + n;
      k->c12e = f + 2 * n;
      for (int j = 0; j < k->nodd; j++)
        {
          k->c1o[j] = k->c1[2 * j + 1];
          k->c2o[j] = k->c2[2 * j + 1];
        }
      for (int j = 0; j < k->neven; j++)
        k->c12e[j] = k->c12[2 * j];
      st = kernel_integrals (k, fi);
      free (fi);
      if (st != ADH_OK)
        {
          free (s);
          _adh_sv_kernel_clear (k);
          return ADH_ENOMEM;
        }
    }
  free (s);
  return ADH_OK;
}

/* dst, with arrays of its own, the same as src. */
static int
kernel_copy (sv_kernel *dst, const sv_kernel *src)
{
  *dst = *src;
  dst->c1 = dst->c2 = dst->c12 = dst->c1o = dst->c2o = dst->c12e = NULL;
  dst->cR2e = dst->cPo = NULL;
  if (src->c1 != NULL)
    {
      int n = src->nr;
      sv_real *f = malloc (sizeof (sv_real) * 6 * (size_t) n);
      sv_real *c = malloc (sizeof (sv_real) * (size_t) n);
      if (f == NULL || c == NULL)
        {
          free (f);
          free (c);
          return ADH_ENOMEM;
        }
      memcpy (f, src->c1 - 3 * n, sizeof (sv_real) * 6 * (size_t) n);
      memcpy (c, src->cR2e, sizeof (sv_real) * (size_t) n);
      dst->c1o = f;
      dst->c2o = f + n;
      dst->c12e = f + 2 * n;
      dst->c1 = f + 3 * n;
      dst->c2 = f + 4 * n;
      dst->c12 = f + 5 * n;
      dst->cR2e = c;
      dst->cPo = c + src->nie;
    }
  return ADH_OK;
}

/* The kernels computed last.  They depend on the material, eta and the
   s-quadrature (pw, pq) alone, which the levels of solver-api.c
   alternate between two of: levels L and L + 2 share their kernels, and
   a copy of the arrays costs nothing beside the trigonometric sums that
   make them.  The copy is the computed kernel bit for bit.  Shared by
   threads under a lock; the entries are never freed (a few kB). */
#define SV_KCACHE 4
typedef struct
{
  int used, model, pq;
  sv_real eta, pw, tau, chi, kappa, km1sq, delta0;
  sv_kernel k;
} sv_kcache;
static sv_kcache kcache[SV_KCACHE];
static int kcache_next;
static pthread_mutex_t kcache_lock = PTHREAD_MUTEX_INITIALIZER;

static int
kcache_match (const sv_kcache *e, const sv_mat *sm, int model, sv_real eta,
              const sv_disc *d)
{
  return e->used && e->model == model && e->pq == d->pq && e->eta == eta
         && e->pw == d->pw && e->tau == sm->tau && e->chi == sm->chi
         && e->kappa == sm->kappa && e->km1sq == sm->km1sq
         && e->delta0 == sm->delta0;
}

int
_adh_sv_kernel_init (sv_kernel *k, const sv_mat *sm, int model, sv_real eta,
                const sv_disc *d)
{
  int st, found = 0;
  sv_kcache *e;
  pthread_mutex_lock (&kcache_lock);
  for (int i = 0; i < SV_KCACHE && !found; i++)
    if (kcache_match (&kcache[i], sm, model, eta, d))
      {
        found = 1;
        st = kernel_copy (k, &kcache[i].k);
      }
  pthread_mutex_unlock (&kcache_lock);
  if (found)
    return st;
  if ((st = kernel_compute (k, sm, model, eta, d)) != ADH_OK)
    return st;
  pthread_mutex_lock (&kcache_lock);
  e = &kcache[kcache_next];
  kcache_next = (kcache_next + 1) % SV_KCACHE;
  if (e->used)
    _adh_sv_kernel_clear (&e->k);
  e->used = 0;
  if (kernel_copy (&e->k, k) == ADH_OK)
    {
      e->used = 1;
      e->model = model;
      e->pq = d->pq;
      e->eta = eta;
      e->pw = d->pw;
      e->tau = sm->tau;
      e->chi = sm->chi;
      e->kappa = sm->kappa;
      e->km1sq = sm->km1sq;
      e->delta0 = sm->delta0;
    }
  pthread_mutex_unlock (&kcache_lock);
  return ADH_OK;
}

void
_adh_sv_kernel_clear (sv_kernel *k)
{
  if (k->c1 != NULL)
    free (k->c1 - 3 * k->nr);
  k->c1 = k->c2 = k->c12 = NULL;
  free (k->cR2e);
  k->cR2e = k->cPo = NULL;
}

/* The strip's remainders by Clenshaw's rule in y = 2 x^2 - 1: r_1 and r_2
   are odd in z, rho is even, so only every other Chebyshev coefficient
   is not zero (k->c1o, c2o hold c_(2k+1), k->c12e c_(2k)), and
       sum_k c_(2k) T_(2k)(x) = sum_k c_(2k) T_k(y),
       sum_k c_(2k+1) T_(2k+1)(x) = x sum_k c_(2k+1) W_k(y),
   W_0 = 1, W_1 = 2y - 1 and the same recurrence as T (T_(2k+1)/x): half
   the terms of the plain rule.  At the n points z[l], into r as
   _adh_sv_kernel_eval_n: the loop over the points here, so that the
   coefficients' addresses and counts are loaded once for them all (the
   Volterra kernel needs r_2 and rho alone, at every node of the punch's
   rule). */
static void
strip_eval (sv_real *r, int with_r1, const sv_kernel *k, const sv_real *z,
            int n)
{
  const sv_real *c1o = k->c1o, *c2o = k->c2o, *c12e = k->c12e;
  int no = k->nodd, ne = k->neven, top = (no > ne ? no : ne) - 1;
  for (int l = 0; l < n; l++)
    {
      sv_real x = z[l] / k->zmax, y = 2 * x * x - 1, y2 = 2 * y, t;
      sv_real a1 = 0, b1 = 0, a2 = 0, b2 = 0, a3 = 0, b3 = 0;
      int j = top;
      /* the top terms that only one of the sums has (ne - no is 0 or
         1) */
      for (; j >= 1 && (j >= no || j >= ne); j--)
        {
          if (j < no)
            {
              if (with_r1)
                {
                  t = y2 * a1 - b1 + c1o[j]; b1 = a1; a1 = t;
                }
              t = y2 * a2 - b2 + c2o[j]; b2 = a2; a2 = t;
            }
          if (j < ne)
            {
              t = y2 * a3 - b3 + c12e[j]; b3 = a3; a3 = t;
            }
        }
      /* the terms all sums have, without the tests: the same operations
         in the same order, two steps at a time, the two registers of
         each recurrence trading roles instead of moving (b := y2 a - b
         + c, then a := y2 b - a + c is the pair of steps t = y2 a - b +
         c, b = a, a = t); r_1's sum beside the others or not at all */
      if (with_r1)
        {
          for (; j >= 2; j -= 2)
            {
              b1 = y2 * a1 - b1 + c1o[j];
              b2 = y2 * a2 - b2 + c2o[j];
              b3 = y2 * a3 - b3 + c12e[j];
              a1 = y2 * b1 - a1 + c1o[j - 1];
              a2 = y2 * b2 - a2 + c2o[j - 1];
              a3 = y2 * b3 - a3 + c12e[j - 1];
            }
          if (j == 1)
            {
              t = y2 * a1 - b1 + c1o[1]; b1 = a1; a1 = t;
              t = y2 * a2 - b2 + c2o[1]; b2 = a2; a2 = t;
              t = y2 * a3 - b3 + c12e[1]; b3 = a3; a3 = t;
            }
          /* W: b_0 - b_1 with b_0 = c_0 + 2y b_1 - b_2; T: b_0 - y b_1 */
          r[3 * l] = x * (y2 * a1 - b1 + c1o[0] - a1);
          r[3 * l + 1] = x * (y2 * a2 - b2 + c2o[0] - a2);
          r[3 * l + 2] = y * a3 - b3 + c12e[0];
        }
      else
        {
          for (; j >= 2; j -= 2)
            {
              b2 = y2 * a2 - b2 + c2o[j];
              b3 = y2 * a3 - b3 + c12e[j];
              a2 = y2 * b2 - a2 + c2o[j - 1];
              a3 = y2 * b3 - a3 + c12e[j - 1];
            }
          if (j == 1)
            {
              t = y2 * a2 - b2 + c2o[1]; b2 = a2; a2 = t;
              t = y2 * a3 - b3 + c12e[1]; b3 = a3; a3 = t;
            }
          r[2 * l] = x * (y2 * a2 - b2 + c2o[0] - a2);
          r[2 * l + 1] = y * a3 - b3 + c12e[0];
        }
    }
}

void
_adh_sv_kernel_eval (sv_real *r1, sv_real *r2, sv_real *rho, const sv_kernel *k,
                sv_real z)
{
  switch (k->model)
    {
    case ADH_SOLVER_HALFPLANE:
      if (r1)
        *r1 = 0;
      *r2 = *rho = 0;
      return;
    case ADH_SOLVER_PAPER:
      if (r1)
        *r1 = 0;
      *r2 = 0;
      *rho = k->chi_c12;
      return;
    case ADH_SOLVER_ORDER2:
      if (r1)
        *r1 = 2 * k->b1 * z;
      *r2 = 2 * k->b2 * z;
      *rho = k->chi_c12;
      return;
    default:
      {
        sv_real r[3];
        strip_eval (r, r1 != NULL, k, &z, 1);
        if (r1)
          {
            *r1 = r[0];
            *r2 = r[1];
            *rho = r[2];
          }
        else
          {
            *r2 = r[0];
            *rho = r[1];
          }
      }
    }
}

void
_adh_sv_kernel_eval_n (sv_real *r, int with_r1, const sv_kernel *k,
                       const sv_real *z, int n)
{
  if (k->model == ADH_SOLVER_STRIP)
    strip_eval (r, with_r1, k, z, n);
  else if (with_r1)
    for (int l = 0; l < n; l++)
      _adh_sv_kernel_eval (&r[3 * l], &r[3 * l + 1], &r[3 * l + 2], k, z[l]);
  else
    for (int l = 0; l < n; l++)
      _adh_sv_kernel_eval (NULL, &r[2 * l], &r[2 * l + 1], k, z[l]);
}

/* Even and odd Chebyshev sums in y = 2 x^2 - 1, as strip_eval. */
static sv_real
even_sum (const sv_real *c, int n, sv_real y)
{
  sv_real a = 0, b = 0, t, y2 = 2 * y;
  for (int j = n - 1; j >= 1; j--)
    {
      t = y2 * a - b + c[j]; b = a; a = t;
    }
  return y * a - b + c[0];
}

static sv_real
odd_sum (const sv_real *c, int n, sv_real x, sv_real y)
{
  sv_real a = 0, b = 0, t, y2 = 2 * y;
  for (int j = n - 1; j >= 1; j--)
    {
      t = y2 * a - b + c[j]; b = a; a = t;
    }
  return x * (y2 * a - b + c[0] - a);
}

void
_adh_sv_kernel_eval_int (sv_real *R2, sv_real *P, const sv_kernel *k,
                         sv_real z)
{
  switch (k->model)
    {
    case ADH_SOLVER_HALFPLANE:
      *R2 = *P = 0;
      return;
    case ADH_SOLVER_PAPER:
      *R2 = 0;
      *P = k->chi_c12 * z;
      return;
    case ADH_SOLVER_ORDER2:
      *R2 = k->b2 * z * z;
      *P = k->chi_c12 * z;
      return;
    default:
      {
        sv_real x = z / k->zmax, y = 2 * x * x - 1;
        *R2 = even_sum (k->cR2e, k->nie, y);
        *P = odd_sum (k->cPo, k->nio, x, y);
      }
    }
}
