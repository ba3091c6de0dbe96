/* round.c -- correct rounding of a ball to a binary precision. */
#include "impl.h"

int
adh_ball_get_fr (mpfr_t rop, const adh_ball *b, mpfr_rnd_t rnd)
{
  mpfr_prec_t prec = mpfr_get_prec (rop);
  mpfr_exp_t err;
  int k;

  if (!mpfr_number_p (b->mid) || !isfinite (b->rad) || b->rad < 0)
    return ADH_EOVERFLOW;
  if (b->rad == 0.0)
    {
      mpfr_set (rop, b->mid, rnd);  /* mid is the exact value */
      return ADH_OK;
    }
  if (mpfr_zero_p (b->mid))
    return ADH_EROUND;
  /* rad = f 2^k with f < 1, so |mid - x| < 2^(k + rad_exp)
     = 2^(EXP(mid) - err); one more bit decides round-to-nearest. */
  (void) frexp (b->rad, &k);
  err = mpfr_get_exp (b->mid) - ((mpfr_exp_t) k + b->rad_exp);
  if (err <= 0
      || !mpfr_can_round (b->mid, err, MPFR_RNDN, MPFR_RNDZ,
                          prec + (rnd == MPFR_RNDN)))
    return ADH_EROUND;
  mpfr_set (rop, b->mid, rnd);
  return ADH_OK;
}
