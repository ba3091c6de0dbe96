/* bounds.c -- conversions between absolute and relative error bounds. */
#include "impl.h"

double
_adh_abs_to_rel (const mpfr_t v, double e_abs, mpfr_prec_t p)
{
  long e;
  double m, rel;

  if (mpfr_zero_p (v) || !mpfr_number_p (v))
    return e_abs == 0.0 && mpfr_zero_p (v) ? 0.0 : INFINITY;
  if (e_abs == 0.0)
    return 0.0;
  /* |v| >= |m| 2^e, so e_abs 2^-p / |v| <= (e_abs / |m|) 2^-e 2^-p. */
  m = fabs (mpfr_get_d_2exp (&e, v, MPFR_RNDZ));
  if (e < -1000 || e > 1000)
    return INFINITY;
  rel = ADH_UP (ldexp (e_abs / m, (int) -e));
  /* A relative error of 1 or more means the ball may contain 0. */
  if (!adh_bound_ok (rel, p))
    return INFINITY;
  return rel;
}

double
_adh_rel_to_abs (const mpfr_t v, double e_rel)
{
  if (e_rel == 0.0 || mpfr_zero_p (v))
    return 0.0;
  return ADH_UP (ldexp (e_rel, (int) mpfr_get_exp (v)));
}
