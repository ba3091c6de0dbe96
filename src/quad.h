/* quad.h -- double-exponential quadrature in MPFR (library-internal).

   An independent way to the integrals gamma_n, delta_n, for the tests and
   for the audit, and a generic rule for the kernel constants.  It is a
   reference, not a proof: its error is an estimate (see "Error estimate").

   Vector-valued rules.  One call integrates m functions sampled at the same
   nodes, because for gamma_n, delta_n the costly part of a node (th, sech,
   sin, cos) is shared by every n and every n costs only a few
   multiplications.

   Precision.  The sums run at prec + ADH_QUAD_GUARD bits; fn is handed f[]
   at that precision and should be accurate to a few thousand of its ulps
   (relative to max |f_j|), which leaves room for n-fold products such as
   th^n with n up to about 2^20.

   Error estimate.  The step h is halved (the nodes of the previous levels
   are kept) until two successive levels agree.  The rule errs like
   exp(-c/h), so the difference of the last two levels bounds the error of
   the coarser one and thus, very pessimistically, of the finer one that is
   returned.  To it are added the end terms of the sum (which dominate the
   neglected tails of the nodes, both being double-exponentially small) and
   a bound on the rounding errors of the sums.  Coarse levels can agree by
   accident, so at least ADH_QUAD_MINLEVEL halvings are made.  This is
   what every double-exponential code does; it is not rigorous.

   Assumptions (they fix where the node range is cut):
   - adh_quad_halfline: every component is analytic near [0, +oo), bounded
     by ADH_QUAD_BOUND at s -> 0 and by ADH_QUAD_BOUND e^-s as s -> +oo.
     The range is cut where the neglected tails are below 2^-(prec+12).
     An integrand decaying more slowly shows large end terms and makes the
     call fail rather than return a wrong value.
   - adh_quad_finite: every component is analytic in (a, b) and bounded by
     ADH_QUAD_BOUND there; the range is cut where the neglected tails are
     below 2^-(prec+12).  Endpoint singularities of the derivatives are
     fine (tanh-sinh is made for them); fn is never evaluated at a or b
     except when a node rounds to an endpoint at the working precision.
   - the error is absolute: prec is meant for integrals of size about 1.

   Cost.  For an analytic integrand whose strip of analyticity around the
   (mapped) real axis has half-width d, the final step is about
   pi d / (prec ln 2), the node range about 2 ln(prec) wide on the half
   line (2 asinh(prec ln 2 / pi) on a finite interval), hence about
   (2/3) prec ln(prec) / d evaluations of fn over all levels.

   All functions are thread-safe (no global state, only MPFR's own cache of
   pi) and free what they allocate on every path. */
#ifndef ADH_QUAD_H
#define ADH_QUAD_H

#include <stddef.h>
#include "adhcoef.h"

#define ADH_QUAD_GUARD 32     /* bits added to prec for the sums */
#define ADH_QUAD_BOUND 16     /* assumed bound of |f| (see above) */
#define ADH_QUAD_MINLEVEL 3   /* halvings made before trusting agreement */

/* Fill f[0..m-1] with the integrand at the node s (f is at the working
   precision, s may be at another one).  Return 0, or non-zero to abort the
   quadrature with that value. */
typedef int (*adh_quad_fn) (mpfr_t *f, const mpfr_t s, void *ctx);

/* result[j] = int_0^oo f_j(s) ds for j < m, each rounded to the precision
   of result[j] (the caller initialises them); err = an estimate of
   max_j |result[j] - exact_j|, rounding of the results included.
   Returns ADH_OK when err <= 2^-prec (up to the rounding of the results to
   their own precision), ADH_EPREC when that is not reached within
   ceil(log2 prec) + 3 halvings (result and err are then the best values
   found, and err may exceed 2^-prec), ADH_ENOMEM, or the non-zero value
   returned by fn. */
int adh_quad_halfline (mpfr_t *result, mpfr_t err, size_t m, adh_quad_fn fn,
                       void *ctx, mpfr_prec_t prec);

/* The same for int_a^b f_j(s) ds (a > b gives the oriented integral). */
int adh_quad_finite (mpfr_t *result, mpfr_t err, size_t m, adh_quad_fn fn,
                     void *ctx, const mpfr_t a, const mpfr_t b,
                     mpfr_prec_t prec);

/* gamma[n] = gamma_n and delta[n] = delta_n for n = 0..nmax, by one
   adh_quad_halfline for all of them, each rounded to the precision of its
   (caller-initialised) variable; err = an estimate of the largest absolute
   error.  tau is taken as exact.  Status as adh_quad_halfline, or
   ADH_ERANGE for nmax < 0.  Cost: about 5 (nmax + 1) multiplications at
   prec + 40 bits per node, and (2/3) prec ln(prec) / d nodes, where
   d = min(0.7, atan(1/|tau|)) roughly (the oscillation e^{i tau s} narrows
   the usable strip). */
int adh_quad_gamma_delta (mpfr_t *gamma, mpfr_t *delta, long nmax,
                          const mpfr_t tau, mpfr_prec_t prec, mpfr_t err);

#endif /* ADH_QUAD_H */
