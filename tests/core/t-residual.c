/* t-residual.c -- the coefficients solve the integral equation (docs/math.md).

   With x = a th s the operators of (2.16) reduce to the integrals,
   L1(a; x^j) = a^j delta_j and L2(a; x^j) = a^{j+1} gamma_{j+1}, so for
   psi(x) = sum_n mu^n A_{n+1}^0 x^{n+1} (R = 1) equation (2.16),
     L1 + mu (tau a L1 - L2) = -tau delta_0 a - mu (1 + tau^2) delta_0 a^2/2,
   must hold order by order: the residual of the series cut after K terms
   falls geometrically in K.  Reference residuals, from docs/math.md's own
   independent check (mu = 0.3, a = 0.7, nu = 3/10): 2e-7, 1e-13, 7e-25,
   2e-35 for K = 5, 10, 20, 30.
   For the modified punch (2.27) with odd k, psi = sum_{n<=k-2} mu^n
   A_{n+1}^0 x^{n+1} + mu^{k-1} A_k^+ x^k solves (2.28) exactly: its residual
   is at the working precision for any mu and a. */
#include <math.h>
#include "tests.h"

#define BITS 256

/* lhs - rhs of (2.16) or (2.28) for psi = sum_j c_j x^j (j = 1..J), with
   extra right-hand terms for (2.28) when k > 0; scale gets the largest
   term's magnitude. */
static void
residual (mpfr_t res, mpfr_t scale, const test_table *t, const mpfr_t *c,
          long J, const mpfr_t mu, const mpfr_t a, long k)
{
  mpfr_t L1, L2, aj, term, tmp;
  mpfr_inits2 (BITS + 64, L1, L2, aj, term, tmp, NULL);
  mpfr_set_ui (L1, 0, MPFR_RNDN);
  mpfr_set_ui (L2, 0, MPFR_RNDN);
  mpfr_set_ui (scale, 0, MPFR_RNDN);
  mpfr_set (aj, a, MPFR_RNDN);
  for (long j = 1; j <= J; j++)
    {
      mpfr_mul (term, c[j], aj, MPFR_RNDN);        /* c_j a^j */
      mpfr_mul (tmp, term, t->delta[j].mid, MPFR_RNDN);
      mpfr_add (L1, L1, tmp, MPFR_RNDN);
      mpfr_mul (tmp, term, a, MPFR_RNDN);
      mpfr_mul (tmp, tmp, t->gamma[j + 1].mid, MPFR_RNDN);
      mpfr_add (L2, L2, tmp, MPFR_RNDN);
      mpfr_abs (tmp, tmp, MPFR_RNDN);
      mpfr_max (scale, scale, tmp, MPFR_RNDN);
      mpfr_mul (aj, aj, a, MPFR_RNDN);
    }
  /* res = L1 + mu (tau a L1 - L2) + tau delta_0 a + mu c delta_0 a^2/2 */
  mpfr_mul (tmp, t->tau.mid, a, MPFR_RNDN);
  mpfr_mul (tmp, tmp, L1, MPFR_RNDN);
  mpfr_sub (tmp, tmp, L2, MPFR_RNDN);
  mpfr_mul (tmp, tmp, mu, MPFR_RNDN);
  mpfr_add (res, L1, tmp, MPFR_RNDN);
  mpfr_mul (tmp, t->tau.mid, t->delta0.mid, MPFR_RNDN);
  mpfr_mul (tmp, tmp, a, MPFR_RNDN);
  mpfr_add (res, res, tmp, MPFR_RNDN);
  mpfr_sqr (tmp, t->tau.mid, MPFR_RNDN);
  mpfr_add_ui (tmp, tmp, 1, MPFR_RNDN);
  mpfr_mul (tmp, tmp, t->delta0.mid, MPFR_RNDN);
  mpfr_mul (tmp, tmp, mu, MPFR_RNDN);
  mpfr_mul (tmp, tmp, a, MPFR_RNDN);
  mpfr_mul (tmp, tmp, a, MPFR_RNDN);
  mpfr_div_2ui (tmp, tmp, 1, MPFR_RNDN);
  mpfr_add (res, res, tmp, MPFR_RNDN);
  if (k > 0)
    {
      /* + mu^{k-1} r_k gamma_k a^k + mu^k r_k (delta_{k+1} + tau gamma_k)
         a^{k+1} */
      mpfr_pow_ui (term, mu, (unsigned long) k - 1, MPFR_RNDN);
      mpfr_pow_ui (aj, a, (unsigned long) k, MPFR_RNDN);
      mpfr_mul (term, term, aj, MPFR_RNDN);
      mpfr_mul (term, term, t->r[k].mid, MPFR_RNDN);
      mpfr_mul (tmp, term, t->gamma[k].mid, MPFR_RNDN);
      mpfr_add (res, res, tmp, MPFR_RNDN);
      mpfr_mul (term, term, mu, MPFR_RNDN);
      mpfr_mul (term, term, a, MPFR_RNDN);
      mpfr_fma (tmp, t->tau.mid, t->gamma[k].mid, t->delta[k + 1].mid,
                MPFR_RNDN);
      mpfr_mul (tmp, tmp, term, MPFR_RNDN);
      mpfr_add (res, res, tmp, MPFR_RNDN);
    }
  mpfr_abs (res, res, MPFR_RNDN);
  mpfr_clears (L1, L2, aj, term, tmp, NULL);
}

static void
check_series (const test_table *t)
{
  static const long K[] = { 5, 10, 20, 30 };
  static const double ref[] = { 2e-7, 1e-13, 7e-25, 2e-35 };
  mpfr_t c[40], mu, a, res, scale;
  double prev = 1.0;

  mpfr_inits2 (BITS + 64, mu, a, res, scale, NULL);
  mpfr_set_str (mu, "0.3", 10, MPFR_RNDN);
  mpfr_set_str (a, "0.7", 10, MPFR_RNDN);
  for (int j = 0; j < 40; j++)
    mpfr_init2 (c[j], BITS + 64);
  for (size_t i = 0; i < sizeof K / sizeof K[0]; i++)
    {
      /* c_j = mu^{j-1} A_j^0, j = 1..K */
      mpfr_set_ui (c[0], 0, MPFR_RNDN);
      for (long j = 1; j <= K[i]; j++)
        {
          mpfr_pow_ui (c[j], mu, (unsigned long) j - 1, MPFR_RNDN);
          mpfr_mul (c[j], c[j], t->A0[j].mid, MPFR_RNDN);
        }
      residual (res, scale, t, c, K[i], mu, a, 0);
      double r = mpfr_get_d (res, MPFR_RNDN);
      printf ("series residual, K = %2ld: %.2e (docs/math.md: %.0e)\n", K[i], r,
              ref[i]);
      if (!(r < 3 * ref[i] && r > ref[i] / 3))
        test_fail ("residual at K = %ld is %.3e, docs/math.md says %.0e", K[i], r,
                   ref[i]);
      if (!(r < prev * 1e-4))
        test_fail ("residual does not fall geometrically at K = %ld", K[i]);
      prev = r;
    }
  for (int j = 0; j < 40; j++)
    mpfr_clear (c[j]);
  mpfr_clears (mu, a, res, scale, NULL);
}

static void
check_terminating (const test_table *t, const char *nu)
{
  static const long ks[] = { 3, 5, 7, 21, 39 };
  static const char *mus[] = { "0.3", "-0.5", "2" };
  static const char *as[] = { "0.7", "1.3", "0.4" };
  mpfr_t c[40], mu, a, res, scale;

  mpfr_inits2 (BITS + 64, mu, a, res, scale, NULL);
  for (int j = 0; j < 40; j++)
    mpfr_init2 (c[j], BITS + 64);
  for (size_t i = 0; i < sizeof ks / sizeof ks[0]; i++)
    for (int q = 0; q < 3; q++)
      {
        long k = ks[i];
        mpfr_set_str (mu, mus[q], 10, MPFR_RNDN);
        mpfr_set_str (a, as[q], 10, MPFR_RNDN);
        mpfr_set_ui (c[0], 0, MPFR_RNDN);
        for (long j = 1; j < k; j++)
          {
            mpfr_pow_ui (c[j], mu, (unsigned long) j - 1, MPFR_RNDN);
            mpfr_mul (c[j], c[j], t->A0[j].mid, MPFR_RNDN);
          }
        mpfr_pow_ui (c[k], mu, (unsigned long) k - 1, MPFR_RNDN);
        mpfr_mul (c[k], c[k], t->Aplus[k].mid, MPFR_RNDN);
        residual (res, scale, t, c, k, mu, a, k);
        /* exact up to the rounding of the values: ~2^-(BITS - 16) of the
           largest term, or of 1 */
        mpfr_max (scale, scale, mpfr_get_exp (scale) > 0 ? scale : a,
                  MPFR_RNDN);
        mpfr_div_2ui (scale, scale, BITS - 24, MPFR_RNDN);
        if (mpfr_greater_p (res, scale))
          mpfr_printf ("FAIL nu = %s k = %ld mu = %s a = %s: (2.28) residual "
                       "%.3Re\n", nu, k, mus[q], as[q], res),
            test_fail ("(above)");
      }
  for (int j = 0; j < 40; j++)
    mpfr_clear (c[j]);
  mpfr_clears (mu, a, res, scale, NULL);
}

int
main (void)
{
  for (int i = 0; i < test_nnus; i++)
    {
      adh_material m;
      test_table t;
      adh_material_init (&m);
      test_material_nu (&m, test_nus[i]);
      if (test_table_compute (&t, &m, 60, BITS, 0) != ADH_OK)
        test_fail ("nu = %s: engine failed", test_nus[i]);
      else
        {
          if (i == 3)
            check_series (&t);
          if (!adh_material_tau_is_zero (&m))
            check_terminating (&t, test_nus[i]);
        }
      test_table_clear (&t);
      adh_material_clear (&m);
    }
  return test_exit ();
}
