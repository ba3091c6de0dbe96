/* decimal.c -- correct rounding of a ball to D significant decimal digits.

   One conversion per value: the midpoint is converted by MPFR to
   D + ADH_GUARD_DIGITS digits (correctly rounded), which puts it within
   half a unit of the last guard digit; the ball adds rad 2^rad_exp.  If
   the guard digits stay clear of ...5000... by more than that total, every
   point of the ball rounds to the same D digits, which are then those of
   the exact value.  Otherwise the caller refines (ADH_EROUND). */
#include <stdio.h>
#include <string.h>
#include "adh-impl.h"

#define ADH_GUARD_DIGITS 9
#define ADH_GUARD_MID 500000000L   /* 5 10^(ADH_GUARD_DIGITS - 1) */
#define ADH_LOG2_10 3.32192809488736234787

mpfr_prec_t
adh_digits_to_bits (int digits)
{
  return (mpfr_prec_t) ceil ((double) digits * ADH_LOG2_10);
}

mpfr_prec_t
adh_target_bits_for_digits (int digits)
{
  return adh_digits_to_bits (digits + ADH_GUARD_DIGITS) + 1;
}

/* Round the D leading digits up by one unit; 1 if they carried into a
   new leading digit (999 -> 1000, written as 100 with the exponent + 1). */
static int
increment_digits (char *dig, int D)
{
  int i;
  for (i = D - 1; i >= 0; i--)
    {
      if (dig[i] != '9')
        {
          dig[i]++;
          return 0;
        }
      dig[i] = '0';
    }
  dig[0] = '1';
  return 1;
}

/* buf[1..] holds "[-]digits" with exponent e10 (value 0.digits 10^e10);
   rewrite it in place as "[-]d.ddde+XX" with D digits. */
static void
format_scientific (char *buf, int D, mpfr_exp_t e10)
{
  int neg = buf[1] == '-';
  char *dig = buf + 1 + neg;

  if (neg)
    buf[0] = '-';
  buf[neg] = dig[0];
  if (D > 1)
    buf[neg + 1] = '.';
  sprintf (buf + neg + (D > 1 ? 1 : 0) + D, "e%c%02ld",
           e10 - 1 < 0 ? '-' : '+', (long) (e10 - 1 < 0 ? 1 - e10 : e10 - 1));
}

int
adh_ball_get_str (char *buf, const adh_ball *b, int digits)
{
  int D = digits, nd = digits + ADH_GUARD_DIGITS, neg;
  mpfr_exp_t e10;
  char *dig;
  long T;
  double lg, u;

  if (!mpfr_number_p (b->mid))
    return ADH_EOVERFLOW;
  if (mpfr_zero_p (b->mid))
    {
      if (b->rad != 0.0)
        return ADH_EROUND;
      strcpy (buf, "0");
      return ADH_OK;
    }
  if (b->rad == 0.0)
    {
      /* An exact midpoint: MPFR rounds it correctly, ties included. */
      mpfr_get_str (buf + 1, &e10, 10, (size_t) (D < 2 ? 2 : D), b->mid,
                    MPFR_RNDN);
      if (D < 2)
        {
          /* Two digits were the least MPFR gives; redo with one. */
          mpfr_t t;
          mpfr_init2 (t, mpfr_get_prec (b->mid));
          mpfr_set (t, b->mid, MPFR_RNDN);
          mpfr_get_str (buf + 1, &e10, 10, 1, t, MPFR_RNDN);
          mpfr_clear (t);
        }
      format_scientific (buf, D, e10);
      return ADH_OK;
    }

  mpfr_get_str (buf + 1, &e10, 10, (size_t) nd, b->mid, MPFR_RNDN);
  neg = buf[1] == '-';
  dig = buf + 1 + neg;
  T = 0;
  for (int i = D; i < nd; i++)
    T = 10 * T + (dig[i] - '0');

  /* Uncertainty in units of the last guard digit, 10^(e10 - nd): half a
     unit from the conversion plus rad 2^rad_exp.  The logarithm is
     computed in double with a relative margin far above its rounding. */
  lg = log2 (b->rad) + (double) b->rad_exp - (double) (e10 - nd) * ADH_LOG2_10;
  if (lg > 24)
    return ADH_EROUND;
  u = 0.5 + exp2 (lg) * 1.001 + 1e-6;
  if (fabs ((double) (T - ADH_GUARD_MID)) <= u)
    return ADH_EROUND;
  if (T > ADH_GUARD_MID && increment_digits (dig, D))
    e10++;
  format_scientific (buf, D, e10);
  return ADH_OK;
}
