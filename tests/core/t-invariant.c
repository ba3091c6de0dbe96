/* t-invariant.c -- identities every table must satisfy (docs/math.md).

   - the Casoratian (k+1)(gamma_k gamma_{k+1} + delta_k delta_{k+1})
     = delta_0 for every k >= 1, here k = 1..5000;
   - the two forms of A_k^+: A_k^0 - (gamma_k/delta_k) r_k (the engine
     computes the other, (k+1)(delta_k/delta_0)(delta_{k+1} + tau gamma_k)
     A_k^0);
   - r_k = (k+1) (delta_k/delta_0) delta_{k+1} A_{k+1}^0, which follows
     from the recurrence of A (the engine uses gamma_{k+1} - tau delta_k);
   - at tau = 0 (nu = 1/2): gamma_n = 0, A_2^0 = -1, other A, r, A+ = 0.
   They are checked on the engine's balls: each identity must hold within
   the sum of the propagated radii, a handful of ulps. */
#include "tests.h"

#define NMAX 5001
#define BITS 300

/* |lhs - rhs| <= 2^-(BITS - slack) |rhs| */
static void
expect_close (const mpfr_t lhs, const mpfr_t rhs, int slack, const char *what,
              const char *nu, long k)
{
  if (!test_close_rel (lhs, rhs, BITS - slack))
    mpfr_printf ("FAIL %s, nu = %s, k = %ld: %.30Rg vs %.30Rg\n", what, nu, k,
                 lhs, rhs), test_fail ("(above)");
}

static void
check_material (const char *nu)
{
  adh_material m;
  test_table t;
  mpfr_t a, b, c;
  long k;
  int st;
  mpfr_exp_t worst = -100000;

  adh_material_init (&m);
  test_material_nu (&m, nu);
  st = test_table_compute (&t, &m, NMAX, BITS, BITS);
  if (st != ADH_OK)
    {
      test_fail ("nu = %s: engine status %d", nu, st);
      return;
    }
  mpfr_inits2 (BITS + 64, a, b, c, NULL);
  for (k = 1; k < NMAX; k++)
    {
      mpfr_mul (a, t.gamma[k].mid, t.gamma[k + 1].mid, MPFR_RNDN);
      mpfr_fma (a, t.delta[k].mid, t.delta[k + 1].mid, a, MPFR_RNDN);
      mpfr_mul_ui (a, a, (unsigned long) k + 1, MPFR_RNDN);
      /* the values carry ~2 log2 k bits of error each, times k + 1 */
      expect_close (a, t.delta0.mid, 48, "invariant", nu, k);
      mpfr_sub (c, a, t.delta0.mid, MPFR_RNDN);
      mpfr_div (c, c, t.delta0.mid, MPFR_RNDN);
      if (!mpfr_zero_p (c) && mpfr_get_exp (c) > worst)
        worst = mpfr_get_exp (c);
    }
  printf ("nu = %-6s invariant to 2^%ld relatively up to k = %d "
          "(working precision %ld bits)\n", nu, (long) worst, NMAX - 1,
          (long) t.prec);
  if (adh_material_tau_is_zero (&m))
    {
      for (k = 0; k <= NMAX; k++)
        if (!mpfr_zero_p (t.gamma[k].mid) || t.gamma[k].rad != 0)
          test_fail ("tau = 0: gamma_%ld is not an exact 0", k);
      for (k = 1; k <= NMAX; k++)
        {
          long want = k == 2 ? -1 : 0;
          if (mpfr_cmp_si (t.A0[k].mid, want) != 0 || t.A0[k].rad != 0)
            test_fail ("tau = 0: A_%ld^0 is not exactly %ld", k, want);
          if (k >= 3 && (k & 1) && (!mpfr_zero_p (t.r[k].mid)
                                    || !mpfr_zero_p (t.Aplus[k].mid)))
            test_fail ("tau = 0: r_%ld or A_%ld^+ is not 0", k, k);
        }
    }
  else
    for (k = 3; k < NMAX; k += 2)
      {
        /* A+ = A0 - (gamma/delta) r */
        mpfr_div (a, t.gamma[k].mid, t.delta[k].mid, MPFR_RNDN);
        mpfr_mul (a, a, t.r[k].mid, MPFR_RNDN);
        mpfr_sub (a, t.A0[k].mid, a, MPFR_RNDN);
        expect_close (a, t.Aplus[k].mid, 60, "A+ two forms", nu, k);
        /* r = (k+1) delta_k delta_{k+1} A_{k+1} / delta_0 */
        mpfr_mul (b, t.delta[k].mid, t.delta[k + 1].mid, MPFR_RNDN);
        mpfr_mul (b, b, t.A0[k + 1].mid, MPFR_RNDN);
        mpfr_mul_ui (b, b, (unsigned long) k + 1, MPFR_RNDN);
        mpfr_div (b, b, t.delta0.mid, MPFR_RNDN);
        expect_close (b, t.r[k].mid, 60, "r from A_{k+1}", nu, k);
      }
  mpfr_clears (a, b, c, NULL);
  test_table_clear (&t);
  adh_material_clear (&m);
}

int
main (void)
{
  for (int i = 0; i < test_nnus; i++)
    check_material (test_nus[i]);
  return test_exit ();
}
