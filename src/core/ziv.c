/* ziv.c -- the one shape of Ziv's loop in the library.

   Every verified result is computed at a working precision, its error
   bounded, and rounded if the bound allows (mpfr_can_round, or a ball's
   rounding); otherwise the precision is raised and the computation redone
   (mpfr:doc/README.dev, MPFR_ZIV_INIT/NEXT).  The increments grow
   geometrically, each at least double the one before, so the work of the
   failed attempts is a bounded multiple of the last one's; a caller that
   knows how many bits it lacks can ask for more.  The cap is the same
   everywhere: beyond it the library answers ADH_EPREC rather than loop
   for ever on a value that may be exactly at a rounding boundary. */
#include "impl.h"

void
_adh_ziv_init (adh_ziv *z, mpfr_prec_t p0, mpfr_prec_t step0)
{
  z->prec = p0;
  z->step = step0 > 64 ? step0 : 64;
  z->cap = ADH_ZIV_CAP (p0);
  z->attempts = 1;
}

int
_adh_ziv_next (adh_ziv *z, mpfr_prec_t at_least)
{
  mpfr_prec_t step = z->step > at_least ? z->step : at_least;
  if (z->prec + step > z->cap)
    return 0;
  z->prec += step;
  z->step = 2 * step;
  z->attempts++;
  return 1;
}
