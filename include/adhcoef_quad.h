/* adhcoef_quad.h -- double-exponential quadrature in MPFR.

   An independent way to the integrals gamma_n, delta_n, for the tests and
   for the audit, and a generic rule for the kernel constants.  It is a
   reference, not a proof: its error is an estimate (see "Error estimate").

   Vector-valued rules.  One call integrates m functions sampled at the same
   nodes, because for gamma_n, delta_n the costly part of a node (th, sech,
   sin, cos) is shared by every n and every n costs only a few
   multiplications.

   Precision.  The sums run at prec + ADH_QUAD_GUARD bits or a few more
   (up to whole 64-bit limbs); fn is handed f[] at that precision and
   should be accurate to a few thousand ulps of prec + ADH_QUAD_GUARD bits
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

   Cost.  For an integrand analytic in a strip of half-width d around
   the mapped real axis, the error of a level falls like exp(-2 pi d / h)
   (up to the log factor of the double-exponential theory), each halving
   about doubles the bits, and the last halving only confirms the one
   before: the final step is about pi d / (prec ln 2), within a factor 2.
   The range is about 2 ln(prec ln 2) wide on the half line and
   2 asinh(prec ln 2 / pi) on [a, b].  Every node is evaluated once over
   all levels.  Measured for gamma_delta (0 <= tau <= 0.62): 3073 nodes at
   prec 400 (h = 2^-8), 16385 at prec 3400 (h = 2^-10); tau = 6 needs
   12289 at prec 400.

   Every node made is kept for later calls at the same precision over the
   same interval (a few lists, under a lock): the values are those a new
   call would make, bit for bit, and a root finder's steps or the same
   constants at another place skip the nodes' exponentials.  Apart from
   those lists (and MPFR's own cache of pi) there is no global state: all
   functions are thread-safe and free what they allocate on every path. */

/* Copyright 2026 The adhcoef authors.

   This file is part of adhcoef.

   adhcoef is free software: you can redistribute it and/or modify it
   under the terms of the GNU Lesser General Public License as published
   by the Free Software Foundation; either version 3 of the License, or
   (at your option) any later version.

   adhcoef is distributed in the hope that it will be useful, but WITHOUT
   ANY WARRANTY; without even the implied warranty of MERCHANTABILITY or
   FITNESS FOR A PARTICULAR PURPOSE.  See the GNU Lesser General Public
   License for more details.

   You should have received a copy of the GNU Lesser General Public
   License, and of the GNU General Public License it extends, along with
   adhcoef (COPYING.LESSER and COPYING).  If not, see
   <https://www.gnu.org/licenses/>.  */

#ifndef ADHCOEF_QUAD_H
#define ADHCOEF_QUAD_H

#include <stddef.h>
#include "adhcoef.h"

#ifdef __cplusplus
extern "C" {
#endif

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
   returned by fn (result and err are then unspecified). */
int adh_quad_halfline (mpfr_t *result, mpfr_t err, size_t m, adh_quad_fn fn,
                       void *ctx, mpfr_prec_t prec);

/* The same for int_a^b f_j(s) ds, a and b finite (a > b gives the
   oriented integral; ADH_ERANGE for an infinite or NaN end). */
int adh_quad_finite (mpfr_t *result, mpfr_t err, size_t m, adh_quad_fn fn,
                     void *ctx, const mpfr_t a, const mpfr_t b,
                     mpfr_prec_t prec);

/* gamma[n] = gamma_n and delta[n] = delta_n for n = 0..nmax, by one
   adh_quad_halfline for all of them, each rounded to the precision of its
   (caller-initialised) variable; err = an estimate of the largest absolute
   error, final roundings included.  tau is taken as exact.  Status as
   adh_quad_halfline (ADH_OK means err <= 2^-(prec+2) before the final
   roundings), or ADH_ERANGE for nmax < 0.
   Cost: th, sech, sin and cos once per node, then 4 multiplications and
   2 additions per n at prec + 34 bits (more beyond nmax = 4096); nodes as
   above, more for large tau (the oscillation e^{i tau s} narrows the
   strip to about atan(1/|tau|)) and slightly more for large n.  Measured,
   nmax = 200: 0.13 s at prec 400, 12 to 15 s at prec 3400 (tau = ln 3/pi),
   on one core of a 2020s x86-64. */
int adh_quad_gamma_delta (mpfr_t *gamma, mpfr_t *delta, long nmax,
                          const mpfr_t tau, mpfr_prec_t prec, mpfr_t err);

#ifdef __cplusplus
}
#endif

#endif /* ADHCOEF_QUAD_H */
