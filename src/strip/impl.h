/* impl.h -- declarations private to the strip module. */
#ifndef ADH_STRIP_IMPL_H
#define ADH_STRIP_IMPL_H

#include "core/impl.h"
#include "adhcoef_strip.h"

/* The acceptance rule for values known from two independent
   evaluations with estimated errors (constants.c). */
int _adh_const_accept (adh_ball *b, const mpfr_t v1, const mpfr_t e1,
                      const mpfr_t v2, const mpfr_t e2);

/* Double the rows of the strip's series (a smaller |mu| a than the one
   it was prepared for may need more before its terms turn up). */
int _adh_strip_grow (adh_strip *st);

/* q with m/(2R) = pi q exactly: q = E f/(4R), m = (pi E/2) f the
   modulus of the problem, f = 1/(1 - nu^2) in plane strain (nu = (3 -
   kappa)/4 for a kappa given), 1 in plane stress (strip.c).  ADH_ERANGE
   for a material given by a tau other than 0, which fixes no nu. */
int _adh_strip_mfac_q (mpq_t q, const adh_material *m, const mpq_t E,
                       const mpq_t R);

/* Are the strip's E, h, R and a (or P) all > 0, as every entry point
   asks? */
static inline int
_adh_strip_positive (const mpq_t E, const mpq_t h, const mpq_t R,
                     const mpq_t x)
{
  return mpq_sgn (E) > 0 && mpq_sgn (h) > 0 && mpq_sgn (R) > 0
    && mpq_sgn (x) > 0;
}

#endif /* ADH_STRIP_IMPL_H */
