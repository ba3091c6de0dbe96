/* stress.c -- the contact stresses q = q_1 + i q_2 of (2.6), b = a.

   Scaled: x = a u, q(x) = (m a/R) Q(u), f~(x) = (m a/R) F(u) with
       F(u) = u + cK u^K + i (Psi(|u|) + x G/2),    x = mu a,
   from (2.4): g~' = g' = x/R (+ the modified punch's mu^(K-1) r_K x^K/R),
   phi~' = psi + mu P_2/m and mu P_2 R/(m a) = x G/2; Psi as in adhcoef_strip.h.
   With z(u) = sqrt(1 - u^2) e^(-i alpha(u)), alpha = (tau/2) ln((1+u)/(1-u)),
   the principal value of the fundamental solution is known:
       PV int_-1^1 dv/(z(v) (v - u)) = pi i chi / z(u)
   (Plemelj applied to X(w) = (w + 1)^(-1/2 + i tau/2) (w - 1)^(-1/2 - i tau/2),
   whose jump ratio is -e^(pi tau): pi cot(pi beta) = pi i th(pi tau/2) =
   pi i chi), and since A* = chi B* the term A* F of (2.6) cancels:
       Q(u) = -(B* / (pi i)) z(u) int_-1^1 (F(v) - F(u))/(z(v) (v - u)) dv,
   an ordinary integral.  Q vanishes at u = +-1 with z.  It is integrated
   by tanh-sinh in double complex arithmetic on the pieces between -1, 0
   (where |v| has its kink), u and 1, with 1 +- v taken from the distance
   to the nearer end so that the end singularities keep full accuracy.
   Two step sizes must agree to ADH_STRESS_TOL of max |Q| (adh_stress_Q's
   status): an estimate, checked by the tests against (2.3), the loads and
   the closed forms (tests/t-stress.c), not a proof. */
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include "adhcoef_strip.h"

/* Double precision needs only the terms of Psi that reach 1e-19 of the
   sum (|u| <= 1): the load's tail bound asked for far more. */
static void
trim (adh_stress *s)
{
  double total = 0, tail = 0;
  for (long k = 0; k < s->n; k++)
    total += fabs (s->w[k]);
  while (s->n > 1 && tail + fabs (s->w[s->n - 1]) < 1e-19 * total)
    tail += fabs (s->w[--s->n]);
}

void
adh_stress_clear (adh_stress *s)
{
  free (s->w);
  s->w = NULL;
}

int
adh_stress_init (adh_stress *s, const adh_strip *st,
                 const adh_strip_point *pt)
{
  long cap = pt->terms + 2 + (st->K > 0 ? st->K : 0);
  double tau = adh_material_tau_d (&st->mat);

  s->w = malloc ((size_t) cap * sizeof *s->w);
  if (s->w == NULL)
    return ADH_ENOMEM;
  s->n = adh_load_series_psi (s->w, &s->cK, pt->terms, st->K, st->ser,
                              pt->x.mid);
  if (s->n < 0)
    {
      free (s->w);
      s->w = NULL;
      return ADH_ERANGE;
    }
  if (st->K == 0)
    trim (s);
  s->K = st->K;
  s->slope = 1;
  s->tau = tau;
  s->chi = tanh (0.5 * ADH_PI * tau);
  s->Bstar = 1 / (ADH_PI * (1 - s->chi * s->chi));
  s->shift = 0.5 * mpfr_get_d (pt->x.mid, MPFR_RNDN)
    * mpfr_get_d (pt->ratio.mid, MPFR_RNDN)
    / mpfr_get_d (st->delta1.mid, MPFR_RNDN);   /* x G/2, G = ratio/delta_1 */
  return ADH_OK;
}

int
adh_stress_init_order2 (adh_stress *s, const adh_strip *st, const mpq_t a,
                        long N, double *M1)
{
  double tau = adh_material_tau_d (&st->mat), R = mpq_get_d (st->R);
  double A = mpq_get_d (a), c, rho, *p;

  if (st->o2 == NULL)
    return ADH_ERANGE;
  if (N > adh_order2_count (st->o2))
    N = adh_order2_count (st->o2);
  p = malloc ((size_t) (N + 1) * sizeof *p);
  s->w = malloc ((size_t) (N + 1) * sizeof *s->w);
  if (p == NULL || s->w == NULL)
    {
      free (p);
      free (s->w);
      s->w = NULL;
      return ADH_ENOMEM;
    }
  adh_order2_state (p, M1, &c, &rho, st->o2, a, N);
  /* F(u) = R rho u + i (R psi(a u)/a + R c/a): w[k-1] = R p_k a^(k-1) */
  s->n = N > 1 ? N - 1 : 1;
  s->w[0] = 0;
  for (long k = 1; k < N; k++)
    s->w[k - 1] = R * p[k] * pow (A, (double) k - 1);
  free (p);
  trim (s);
  s->K = 0;
  s->cK = 0;
  s->slope = R * rho;
  s->shift = R * c / A;
  s->tau = tau;
  s->chi = tanh (0.5 * ADH_PI * tau);
  s->Bstar = 1 / (ADH_PI * (1 - s->chi * s->chi));
  return ADH_OK;
}

/* Psi(|u|) and its derivative in |u|, by Horner. */
static void
psi (const adh_stress *s, double au, double *p, double *dp)
{
  double v = 0, d = 0;
  for (long k = s->n - 1; k >= 0; k--)
    {
      d = d * au + v;
      v = v * au + s->w[k];
    }
  /* sum w_k au^(k+1) = au v;  derivative v + au v' */
  *p = au * v;
  *dp = v + au * d;
}

static double complex
stress_F (const adh_stress *s, double u)
{
  double p, dp;
  psi (s, fabs (u), &p, &dp);
  return s->slope * u + s->cK * pow (u, (double) s->K) + I * (p + s->shift);
}

/* dF/du, for the difference quotient at v = u. */
static double complex
dF (const adh_stress *s, double u)
{
  double p, dp;
  psi (s, fabs (u), &p, &dp);
  return s->slope
    + (s->K > 0 ? s->K * s->cK * pow (u, (double) s->K - 1) : 0)
    + I * (u < 0 ? -dp : dp);
}

/* 1/z(v) = (1 + v)^(-1/2 + i tau/2) (1 - v)^(-1/2 - i tau/2), from
   p = 1 + v and m = 1 - v. */
static double complex
inv_z (double tau, double p, double m)
{
  double lp = log (p), lm = log (m);
  return cexp ((-0.5 + 0.5 * I * tau) * lp + (-0.5 - 0.5 * I * tau) * lm);
}

/* int over [lo, hi] of (F(v) - F(u))/(z(v) (v - u)) at step 2^-level/8. */
static double complex
piece (const adh_stress *s, double u, double complex Fu, double lo, double hi,
       int level)
{
  double step = ldexp (1.0 / 8, -level), r = 0.5 * (hi - lo);
  double complex sum = 0;
  int jmax = (int) (4.5 / step);

  for (int j = -jmax; j <= jmax; j++)
    {
      double t = j * step, e = 0.5 * ADH_PI * sinh (t), ce = cosh (e);
      double weight = 0.5 * ADH_PI * cosh (t) / (ce * ce);
      double d = r * exp (-fabs (e)) / ce, v, p, m;
      double complex q;

      if (d <= 0 || weight < 1e-300)
        continue;
      v = e >= 0 ? hi - d : lo + d;
      p = e < 0 && lo == -1 ? d : 1 + v;
      m = e >= 0 && hi == 1 ? d : 1 - v;
      if (p <= 0 || m <= 0)
        continue;
      if (fabs (v - u) > 1e-7)
        q = (stress_F (s, v) - Fu) / (v - u);
      else
        q = dF (s, v);
      sum += weight * q * inv_z (s->tau, p, m);
    }
  return sum * r * step;
}

static double complex
integral (const adh_stress *s, double u, int level)
{
  double cut[4] = { -1, 0, u, 1 };
  double complex Fu = stress_F (s, u), sum = 0;
  if (u < 0)
    cut[1] = u, cut[2] = 0;
  for (int i = 0; i < 3; i++)
    if (cut[i + 1] > cut[i])
      sum += piece (s, u, Fu, cut[i], cut[i + 1], level);
  return sum;
}

void
adh_stress_F (double F[2], const adh_stress *s, double u)
{
  double complex f = stress_F (s, u);
  F[0] = creal (f);
  F[1] = cimag (f);
}

static int
stress_Q (double complex *Q, double complex *Qcoarse, const adh_stress *s,
          double u)
{
  double complex z, i1, i2;
  double m;

  if (!(u > -1 && u < 1))
    {
      *Q = 0;
      if (Qcoarse)
        *Qcoarse = 0;
      return fabs (u) == 1 ? ADH_OK : ADH_ERANGE;
    }
  m = 1 - u;
  z = 1 / inv_z (s->tau, 1 + u, m);
  i1 = integral (s, u, 2);
  i2 = integral (s, u, 3);
  *Q = -(s->Bstar / (ADH_PI * I)) * z * i2;
  if (Qcoarse)
    *Qcoarse = -(s->Bstar / (ADH_PI * I)) * z * i1;
  return ADH_OK;
}

int
adh_stress_Q (double Q[2], double Qcoarse[2], const adh_stress *s, double u)
{
  double complex q, qc;
  int status = stress_Q (&q, Qcoarse ? &qc : NULL, s, u);
  Q[0] = creal (q);
  Q[1] = cimag (q);
  if (Qcoarse)
    {
      Qcoarse[0] = creal (qc);
      Qcoarse[1] = cimag (qc);
    }
  return status;
}
