/* stress-table.c -- the contact stresses at a set of points, for any of
   the models, as a library call: what `adhcoef stress` prints.

   The stresses are homogeneous, q(a u) = (m a/R) Q(u), Q a function of
   the material and a/h alone.  Q is a double (10 digits are asked of it:
   two quadrature levels, or two discretisations of the solver, must
   agree); the scale m a/R is formed in MPFR from the exact inputs, so
   that no E or a overflows a double on its way. */
#include <math.h>
#include <stdlib.h>
#include "strip/impl.h"

/* The scale m a/R = 2 (m/(2R)) a = 2 pi q a; ADH_ERANGE for a material
   that fixes no nu. */
static int
scale_of (mpfr_t scale, const adh_material *m, const mpq_t E, const mpq_t R,
          const mpq_t a)
{
  mpq_t q;
  int st;
  mpq_init (q);
  st = _adh_strip_mfac_q (q, m, E, R);
  mpq_mul (q, q, a);
  mpq_mul_2exp (q, q, 1);
  mpfr_const_pi (scale, MPFR_RNDN);
  mpfr_mul_q (scale, scale, q, MPFR_RNDN);
  mpq_clear (q);
  return st;
}

/* (1.4) or the O((a/h)^2) model by the series and the double
   quadrature of (2.6). */
static int
series_Q (double *Q1, double *Q2, const double *u, long n,
          const adh_material *m, const mpq_t E, const mpq_t h, const mpq_t R,
          const mpq_t a, int order, long K)
{
  adh_strip st;
  adh_strip_point pt;
  adh_stress str;
  double qmax = 0, dmax = 0;
  int s;

  s = adh_strip_init (&st, m, E, h, R, adh_target_bits_for_digits (20), K);
  adh_strip_point_init (&pt, st.prec);
  st.order = order;
  if (s == ADH_OK)
    s = adh_strip_load (&pt, &st, a, ADH_LOAD_FORM_217);
  /* the stresses are doubles: the series must fix G to 1e-13 */
  if (s == ADH_OK && pt.trunc.limited && pt.trunc.log_err > -13 * log (10.0))
    s = ADH_ELIMIT;
  if (s == ADH_OK && order == 2)
    {
      double M1;
      s = adh_stress_init_order2 (&str, &st, a, pt.terms_o2 + 2, &M1);
    }
  else if (s == ADH_OK)
    s = adh_stress_init (&str, &st, &pt);
  if (s == ADH_OK)
    {
      for (long i = 0; i < n; i++)
        {
          double Q[2], Qc[2];
          adh_stress_Q (Q, Qc, &str, u[i]);
          Q1[i] = Q[0];
          Q2[i] = Q[1];
          qmax = fmax (qmax, hypot (Q[0], Q[1]));
          dmax = fmax (dmax, hypot (Q[0] - Qc[0], Q[1] - Qc[1]));
        }
      adh_stress_clear (&str);
      /* below the quadrature's absolute accuracy a value is 0 (q_1 at
         x = 0 is 0 by symmetry, not 1e-19) */
      for (long i = 0; i < n; i++)
        {
          if (fabs (Q1[i]) < 1e-12 * qmax)
            Q1[i] = 0;
          if (fabs (Q2[i]) < 1e-12 * qmax)
            Q2[i] = 0;
        }
      /* error bound: an estimate, the two finest levels' difference */
      if (!(dmax <= ADH_STRESS_TOL * qmax) || !isfinite (qmax))
        s = ADH_EPREC;
    }
  adh_strip_point_clear (&pt);
  adh_strip_clear (&st);
  return s;
}

int
adh_stress_table (mpfr_t scale, double *Q1, double *Q2, int *digits_confirmed,
                  const double *u, long n, const adh_material *m,
                  const mpq_t E, const mpq_t h, const mpq_t R, const mpq_t a,
                  adh_model model, long K)
{
  int s, conf = 10;

  if (n < 1 || (K != 0 && model != ADH_MODEL_PAPER))
    return ADH_ERANGE;
  if (!_adh_strip_positive (E, h, R, a))
    return ADH_ERANGE;
  for (long i = 0; i < n; i++)
    if (!(u[i] >= -1 && u[i] <= 1))
      return ADH_ERANGE;
  if (model == ADH_MODEL_STRIP)
    {
      mpq_t eta;
      mpq_init (eta);
      mpq_div (eta, a, h);
      s = adh_solver_stress_Q (Q1, Q2, &conf, m, ADH_MODEL_STRIP, eta, u, n,
                               ADH_STRESS_DIGITS);
      mpq_clear (eta);
    }
  else if (model == ADH_MODEL_PAPER || model == ADH_MODEL_ORDER2)
    s = series_Q (Q1, Q2, u, n, m, E, h, R, a,
                  model == ADH_MODEL_ORDER2 ? 2 : 1, K);
  else
    return ADH_ERANGE;
  if (digits_confirmed != NULL)
    *digits_confirmed = conf;
  if (scale_of (scale, m, E, R, a) != ADH_OK)
    return ADH_ERANGE;
  if (s == ADH_OK && !mpfr_regular_p (scale))
    s = ADH_EOVERFLOW;
  return s;
}
