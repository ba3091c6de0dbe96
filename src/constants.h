/* constants.h -- the constants of the strip's kernels (library-internal).

   The kernels of (1.1), with D = 2 kappa ch 2s + 4 s^2 + 1 + kappa^2,
       L_1 = (2 kappa sh 2s + 4s)/D,   L_2 = (2 kappa sh 2s - 4s)/D,
       L_12 = (2 kappa (ch 2s - 1) - 8 s^2/(kappa - 1))/D,
   give k_j(z) = -ln|z| + c_j + b_j z^2 + O(z^4) and
   k_12(z) = (pi/2) sgn z + c_12 z + b_12 z^3 + O(z^5) with (docs/math.md)
       c_j  = int_0^1 L_j/s ds + int_1^oo (L_j - 1)/s ds - gamma_E,
       b_j  = 1/4 - (1/2) [int_0^1 L_j s ds + int_1^oo (L_j - 1) s ds],
       c_12 = int_0^oo (L_12 - 1) ds,
       b_12 = -(1/6) int_0^oo (L_12 - 1) s^2 ds.
   c_12 and b_12 grow like 1/(kappa - 1): at kappa = 1 they are not
   defined, while chi c_12 and chi b_12 (chi = (kappa - 1)/(kappa + 1))
   stay finite and continuous; both are computed directly.

   These values come from the double-exponential quadrature of quad.h:
   its error is an estimate, not a proof.  adh_const_get_str verifies
   them the way quadrature values can be verified: by two independent
   precisions that must round to the same digits, and by the estimated
   error, which must be far below half a unit of the last digit.  The
   engine's values (tau, delta_0, gamma_0, delta_1) and 1/delta_1 derived
   from its ball are rigorous (adh_const_engine_str). */
#ifndef ADH_CONSTANTS_H
#define ADH_CONSTANTS_H

#include "adhcoef.h"

/* The quadrature constants, in this order. */
enum
{
  ADH_CONST_C1, ADH_CONST_C2, ADH_CONST_C12, ADH_CONST_CHI_C12,
  ADH_CONST_B1, ADH_CONST_B2, ADH_CONST_B12, ADH_CONST_CHI_B12,
  ADH_CONST_N
};

/* The engine's constants, in this order. */
enum
{
  ADH_CONST_TAU, ADH_CONST_DELTA0, ADH_CONST_GAMMA0, ADH_CONST_DELTA1,
  ADH_CONST_INV_DELTA1,
  ADH_CONST_ENGINE_N
};

/* Largest number of digits of adh_const_get_str (the cost grows like
   D^2 log D: about 10 s at D = 1000, see README.md). */
#define ADH_CONST_DIGITS_LIMIT 2000

/* Guard of the verification: the estimated error times 2^this must still
   leave the D-digit rounding decided. */
#define ADH_CONST_SAFETY_BITS 16

/* Names: "c1", "c2", "c12", "chi_c12", "b1", "b2", "b12", "chi_b12", and
   "tau", "delta0", "gamma0", "delta1", "inv_delta1" for the engine's. */
const char *adh_const_name (int i);
const char *adh_const_engine_name (int i);

/* Is constant i defined for m?  c_12 and b_12 are not at kappa = 1. */
int adh_const_defined (const adh_material *m, int i);

/* The two ways to the same constants:
   - ADH_CONST_FORM_SPLIT: the integrals above as they stand, on [0, 1]
     (tanh-sinh) and [1, oo) (half-line rule), with gamma_E;
   - ADH_CONST_FORM_HALFLINE: one half-line quadrature of exact rewrites,
       c_j = int_0^oo (L_j - 1 + e^-s)/s ds,   b_j = -(1/2) int_0^oo (L_j - 1) s ds
     (from int_0^1 (1 - e^-s)/s ds - int_1^oo e^-s/s ds = gamma_E and
     int_0^1 s ds = 1/2); no gamma_E, other nodes, about a third of the
     cost.
   The L_12 constants come from the moments in both, over [0, 1] + [1, oo)
   or [0, oo). */
enum { ADH_CONST_FORM_SPLIT = 0, ADH_CONST_FORM_HALFLINE = 1 };

/* One evaluation at absolute precision prec (>= 16): val[i] (initialised
   by the caller, any precision) and err[i] (ditto, 53 bits are plenty),
   an estimate of |val[i] - exact| including the final rounding, for
   i < ADH_CONST_N.  An undefined constant gets NaN in both.
   ADH_OK; ADH_EPREC when a quadrature did not reach its tolerance 2^-prec
   (the values are then the best found, with their larger estimates);
   ADH_ENOMEM.  Cost: one or two quadratures of 7 integrands sharing one
   expm1 or exp per node. */
int adh_const_eval (mpfr_t *val, mpfr_t *err, const adh_material *m,
                    mpfr_prec_t prec, int form);

typedef struct
{
  mpfr_prec_t p1, p2;   /* the two precisions of the last attempt (the
                           accepted one on success) */
  int attempts;
} adh_const_info;

/* str[i] = constant i rounded to nearest with `digits` significant
   digits, as adh_ball_get_str writes it, verified as described above,
   or "" for an undefined one; each str[i] holds ADH_STR_SIZE(digits).
   An attempt evaluates the half-line form at p1 and the split form at
   p2: with p1 = bits(digits) + 32 and p2 = p1 + 64, it is accepted when
   both round to the same digits with their estimated errors times
   2^ADH_CONST_SAFETY_BITS and the two values differ by no more than the
   sum of their estimates; otherwise p1 is raised by half (at least 64
   bits, or what a constant near zero is seen to need) up to
   2 bits(digits) + 4096, beyond which ADH_EPREC (at most a dozen
   attempts).  info may be NULL.
   ADH_ELIMIT for digits outside 1..ADH_CONST_DIGITS_LIMIT. */
int adh_const_get_str (char **str, const adh_material *m, int digits,
                       adh_const_info *info);

/* str[i] for the engine's constants (i < ADH_CONST_ENGINE_N), rigorous:
   adh_run with nmax = 1; 1/delta_1 from delta_1's ball by
   adh_const_ball_inv.  Status of adh_run. */
int adh_const_engine_str (char **str, const adh_material *m, int digits);

/* rop = 1/x as a ball: rop->mid (initialised by the caller, its
   precision is kept) = 1/x->mid rounded to nearest, radius
   r/(|m| (|m| - r)) plus that rounding, rounded up.  ADH_EROUND when the
   ball x contains 0. */
int adh_const_ball_inv (adh_ball *rop, const adh_ball *x);

/* For a material given by tau (kappa not rational): kappa = exp(pi tau)
   and chi = tanh(pi tau/2) correctly rounded to `digits` digits, by
   interval arithmetic from the exact tau (rigorous).  ADH_EPREC beyond
   the precision cap. */
int adh_const_kappa_chi_str (char *kappa, char *chi, const adh_material *m,
                             int digits);

#endif /* ADH_CONSTANTS_H */
