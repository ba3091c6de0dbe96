/* ref-digamma.h -- gamma_0 through the complex digamma function (tests only).

   gamma_0 = int_0^oo sin(tau s)/ch(s) ds = (1/2) Im[psi((1+i tau)/4)
   - psi((3+i tau)/4)], an evaluation independent of both the quadrature
   and the alternating series used by the library. */
#ifndef REF_DIGAMMA_H
#define REF_DIGAMMA_H

#include <mpfr.h>

/* rop = gamma_0 for tau (taken as exact), within about 2^-prec absolutely
   before the final rounding to the precision of rop.  Returns 0, or -1 if
   a bound could not be established (|tau| too large for the fixed shift
   strategy, memory). */
int ref_gamma0_digamma (mpfr_t rop, const mpfr_t tau, mpfr_prec_t prec);

#endif /* REF_DIGAMMA_H */
