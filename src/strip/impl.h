/* impl.h -- declarations private to the strip module. */
#ifndef ADH_STRIP_IMPL_H
#define ADH_STRIP_IMPL_H

#include "core/impl.h"
#include "adhcoef_strip.h"

/* The acceptance rule for values known from two independent
   evaluations with estimated errors (constants.c). */
int adh_const_accept (adh_ball *b, const mpfr_t v1, const mpfr_t e1,
                      const mpfr_t v2, const mpfr_t e2);

/* The one truncation rule of the strip's series (load.c): terms with
   ln |T_k| <= lt[k] + k lx, cut at the first N >= nmin whose tail
   estimate 4 |T_N|/(1 - q_N) is below e^log_tol, or at the smallest
   estimate once the terms turn up (tr->limited); ADH_ELIMIT if neither
   happens within n terms. */
int adh_series_cut (adh_trunc *tr, const double *lt, long n, double lx,
                    double log_tol, long nmin);

#endif /* ADH_STRIP_IMPL_H */
