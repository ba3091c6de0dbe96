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

/* f = 1/(1 - nu^2) in plane strain (nu = (3 - kappa)/4 for a kappa
   given), 1 in plane stress: m = (pi E/2) f (strip.c). */
void _adh_strip_nu_factor (mpq_t f, const adh_material *m);

#endif /* ADH_STRIP_IMPL_H */
