/* gamma0.c -- gamma_0 = 2 tau sum_{k>=0} (-1)^k / ((2k+1)^2 + tau^2).

   The series comes from 1/ch s = 2 sum (-1)^k e^{-(2k+1)s}; it converges
   like 1/k^2 and alternates, so it is summed with Algorithm 1 of Cohen,
   Rodriguez Villegas and Zagier, "Convergence acceleration of alternating
   series" (Exp. Math. 9, 2000), with its integer coefficients kept exact
   in GMP.

   Truncation.  a_k = 1/((2k+1)^2 + tau^2) = int_0^1 x^k dmu(x), the image
   under x = e^{-2s} of dmu = e^{-s} sin(tau s)/tau ds.  The n-term sum then
   errs by at most int |dmu| / d_n, d_n = T_n(3) >= (3 + sqrt 8)^n / 2, and
   int |dmu| <= int e^{-s} min(s, 1/tau) ds <= min(1, 1/tau).  Multiplied by
   2 tau, gamma_0 errs by at most 2 min(tau, 1)/d_n <= 2/d_n.

   Rounding.  With working precision w, q + tau^2 is within 2.01 2^-w of
   the truth relatively and c_k / (q + tau^2) (with c_k rounded to w bits)
   within 4.02 2^-w; each partial sum
   adds half an ulp.  Both are accumulated in a rounded-up bound. */
#include <stdlib.h>
#include "impl.h"

/* Number of terms: d_n >= 2^(p+2) makes the truncation below 2^-(p+1).
   log2(3 + sqrt 8) > 2.54. */
static unsigned long
cvz_terms (mpfr_prec_t p)
{
  return (unsigned long) ((double) (p + 3) / 2.54) + 2;
}

double
_adh_gamma0_cvz (mpfr_t rop, const mpfr_t tau)
{
  mpfr_prec_t p = mpfr_get_prec (rop);
  unsigned long n = cvz_terms (p), k;
  mpfr_prec_t w;
  mpz_t d, b, c, t0, t1;
  mpfr_t tau2, a, cf, term, s, bound, tmp;
  double e;
  int inex;

  {
    /* Guard bits for n partial sums. */
    unsigned long nn = n;
    w = p + 12;
    while (nn >>= 1)
      w++;
  }
  mpz_inits (d, b, c, t0, t1, NULL);
  mpfr_inits2 (w, tau2, a, cf, term, s, NULL);
  mpfr_inits2 (32, bound, tmp, NULL);

  /* d = T_n(3) by T_{k+1} = 6 T_k - T_{k-1}. */
  mpz_set_ui (t0, 1);
  mpz_set_ui (t1, 3);
  for (k = 1; k < n; k++)
    {
      mpz_mul_ui (d, t1, 6);
      mpz_sub (d, d, t0);
      mpz_swap (t0, t1);
      mpz_swap (t1, d);
    }
  mpz_set (d, t1);

  mpfr_sqr (tau2, tau, MPFR_RNDN);
  mpz_set_si (b, -1);
  mpz_neg (c, d);
  mpfr_set_ui (s, 0, MPFR_RNDN);
  mpfr_set_ui (bound, 0, MPFR_RNDU);
  for (k = 0; k < n; k++)
    {
      unsigned long q = 2 * k + 1, r;
      mpz_sub (c, b, c);
      mpfr_add_ui (a, tau2, q * q, MPFR_RNDN);
      /* One division rather than a reciprocal and a product (a third
         less time): c_k rounded to w bits (exact while it fits) adds at
         most 2^-w relatively, so the quotient is within 4.02 2^-w. */
      mpfr_set_z (cf, c, MPFR_RNDN);
      mpfr_div (term, cf, a, MPFR_RNDN);
      mpfr_add (s, s, term, MPFR_RNDN);
      /* bound += 4.02 |term| 2^-w + ulp(s)/2, rounded up. */
      mpfr_abs (tmp, term, MPFR_RNDU);
      mpfr_mul_d (tmp, tmp, 4.02, MPFR_RNDU);
      mpfr_div_2ui (tmp, tmp, w, MPFR_RNDU);
      mpfr_add (bound, bound, tmp, MPFR_RNDU);
      if (!mpfr_zero_p (s))
        {
          mpfr_set_ui_2exp (tmp, 1, mpfr_get_exp (s) - w - 1, MPFR_RNDU);
          mpfr_add (bound, bound, tmp, MPFR_RNDU);
        }
      /* b <- b (k + n)(k - n) / ((k + 1/2)(k + 1)), exactly. */
      mpz_mul_si (b, b, (long) (k + n));
      mpz_mul_si (b, b, (long) k - (long) n);
      mpz_mul_2exp (b, b, 1);
      r = mpz_tdiv_q_ui (b, b, (2 * k + 1) * (k + 1));
      if (r != 0)
        abort ();  /* the coefficients of T_n(1 - 2x) are integers */
    }

  /* gamma_0 = 2 tau s / d: two more roundings at p. */
  mpfr_div_z (s, s, d, MPFR_RNDN);
  inex = mpfr_mul (rop, s, tau, MPFR_RNDN);
  mpfr_mul_2ui (rop, rop, 1, MPFR_RNDN);
  /* |2 tau| bound / d, in units of 2^-p, plus the rounding of the division
     (relative 2^-w of |s|) and of the product (half an ulp of rop),
     plus the truncation 2 min(tau, 1)/d <= min(tau, 1) 2^-(p+1). */
  mpfr_abs (tmp, tau, MPFR_RNDU);
  mpfr_mul (bound, bound, tmp, MPFR_RNDU);
  mpfr_mul_2ui (bound, bound, 1, MPFR_RNDU);
  mpfr_div_z (bound, bound, d, MPFR_RNDU);
  mpfr_mul_2ui (bound, bound, p, MPFR_RNDU);
  e = mpfr_get_d (bound, MPFR_RNDU);
  e += ldexp (adh_abs_up (rop), (int) (p - w)) + adh_round_abs (rop, inex)
    + 0.5 * fmin (adh_abs_up (tau), 1.0);

  mpz_clears (d, b, c, t0, t1, NULL);
  mpfr_clears (tau2, a, cf, term, s, bound, tmp, NULL);
  return ADH_UP (e);
}
