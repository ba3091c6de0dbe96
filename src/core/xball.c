/* xball.c -- balls with an MPFR radius, for the strip computations.

   The engine's adh_ball keeps its radius as a double times 2^rad_exp,
   which suits values it carries by the million.  The strip's formulas
   (load.c, stress.c) combine a few dozen balls per value and are clearer
   with the radius as a 64-bit MPFR number rounded up: every operation
   below returns a ball that contains the exact result of the operation on
   any points of its operands' balls (midpoint rounding included). */
#include "adhcoef_strip.h"

#define RAD_PREC 64

void
adh_xball_init (adh_xball *b, mpfr_prec_t prec)
{
  mpfr_init2 (b->mid, prec);
  mpfr_init2 (b->rad, RAD_PREC);
  mpfr_set_zero (b->mid, 1);
  mpfr_set_zero (b->rad, 1);
}

void
adh_xball_clear (adh_xball *b)
{
  mpfr_clear (b->mid);
  mpfr_clear (b->rad);
}

/* rad += half an ulp of mid if the operation that made it was inexact;
   a result that underflowed to 0 is off by at most 2^(emin - 1). */
static void
add_rounding (adh_xball *b, int inex)
{
  if (inex != 0 && mpfr_zero_p (b->mid))
    {
      mpfr_t h;
      mpfr_init2 (h, 2);
      mpfr_set_ui_2exp (h, 1, mpfr_get_emin (), MPFR_RNDU);
      mpfr_add (b->rad, b->rad, h, MPFR_RNDU);
      mpfr_clear (h);
    }
  else if (inex != 0 && mpfr_regular_p (b->mid))
    {
      mpfr_t h;
      mpfr_init2 (h, 2);
      mpfr_set_ui_2exp (h, 1, mpfr_get_exp (b->mid)
                        - mpfr_get_prec (b->mid) - 1, MPFR_RNDU);
      mpfr_add (b->rad, b->rad, h, MPFR_RNDU);
      mpfr_clear (h);
    }
}

void
adh_xball_set (adh_xball *r, const adh_xball *a)
{
  int inex = mpfr_set (r->mid, a->mid, MPFR_RNDN);
  mpfr_set (r->rad, a->rad, MPFR_RNDU);
  add_rounding (r, inex);
}

void
adh_xball_set_ball (adh_xball *r, const adh_ball *b)
{
  int inex = mpfr_set (r->mid, b->mid, MPFR_RNDN);
  mpfr_set_d (r->rad, b->rad, MPFR_RNDU);
  mpfr_mul_2si (r->rad, r->rad, b->rad_exp, MPFR_RNDU);
  add_rounding (r, inex);
}

void
adh_xball_set_q (adh_xball *r, const mpq_t q)
{
  int inex = mpfr_set_q (r->mid, q, MPFR_RNDN);
  mpfr_set_zero (r->rad, 1);
  add_rounding (r, inex);
}

void
adh_xball_set_si (adh_xball *r, long v)
{
  int inex = mpfr_set_si (r->mid, v, MPFR_RNDN);
  mpfr_set_zero (r->rad, 1);
  add_rounding (r, inex);
}

void
adh_xball_set_fr_err (adh_xball *r, const mpfr_t v, const mpfr_t err)
{
  int inex = mpfr_set (r->mid, v, MPFR_RNDN);
  mpfr_abs (r->rad, err, MPFR_RNDU);
  add_rounding (r, inex);
}

void
adh_xball_pi (adh_xball *r)
{
  int inex = mpfr_const_pi (r->mid, MPFR_RNDN);
  mpfr_set_zero (r->rad, 1);
  add_rounding (r, inex);
}

/* |mid| + rad, an upper bound of |x| over the ball, at RAD_PREC. */
void
adh_xball_mag (mpfr_t rop, const adh_xball *a)
{
  mpfr_abs (rop, a->mid, MPFR_RNDU);
  mpfr_add (rop, rop, a->rad, MPFR_RNDU);
}

static void
add_sub (adh_xball *r, const adh_xball *a, const adh_xball *b, int sub)
{
  mpfr_t e;
  int inex;
  mpfr_init2 (e, RAD_PREC);
  mpfr_add (e, a->rad, b->rad, MPFR_RNDU);
  inex = sub ? mpfr_sub (r->mid, a->mid, b->mid, MPFR_RNDN)
    : mpfr_add (r->mid, a->mid, b->mid, MPFR_RNDN);
  mpfr_swap (r->rad, e);
  add_rounding (r, inex);
  mpfr_clear (e);
}

void
adh_xball_add (adh_xball *r, const adh_xball *a, const adh_xball *b)
{
  add_sub (r, a, b, 0);
}

void
adh_xball_sub (adh_xball *r, const adh_xball *a, const adh_xball *b)
{
  add_sub (r, a, b, 1);
}

/* |ab - AB| <= |a| eB + |b| eA + eA eB. */
void
adh_xball_mul (adh_xball *r, const adh_xball *a, const adh_xball *b)
{
  mpfr_t e, t;
  int inex;
  mpfr_inits2 (RAD_PREC, e, t, (mpfr_ptr) 0);
  mpfr_abs (e, a->mid, MPFR_RNDU);
  mpfr_mul (e, e, b->rad, MPFR_RNDU);
  mpfr_abs (t, b->mid, MPFR_RNDU);
  mpfr_mul (t, t, a->rad, MPFR_RNDU);
  mpfr_add (e, e, t, MPFR_RNDU);
  mpfr_mul (t, a->rad, b->rad, MPFR_RNDU);
  mpfr_add (e, e, t, MPFR_RNDU);
  inex = mpfr_mul (r->mid, a->mid, b->mid, MPFR_RNDN);
  mpfr_swap (r->rad, e);
  add_rounding (r, inex);
  mpfr_clears (e, t, (mpfr_ptr) 0);
}

void
adh_xball_mul_q (adh_xball *r, const adh_xball *a, const mpq_t q)
{
  adh_xball b;
  adh_xball_init (&b, mpfr_get_prec (r->mid) + 16);
  adh_xball_set_q (&b, q);
  adh_xball_mul (r, a, &b);
  adh_xball_clear (&b);
}

/* |a/b - A/B| <= (|a| eB + |b| eA) / (|b| (|b| - eB)) for eB < |b|;
   ADH_EROUND when the ball b contains 0. */
int
adh_xball_div (adh_xball *r, const adh_xball *a, const adh_xball *b)
{
  mpfr_t e, t, lo;
  int inex;
  mpfr_inits2 (RAD_PREC, e, t, lo, (mpfr_ptr) 0);
  mpfr_abs (lo, b->mid, MPFR_RNDD);
  mpfr_sub (lo, lo, b->rad, MPFR_RNDD);
  if (!(mpfr_sgn (lo) > 0))
    {
      mpfr_clears (e, t, lo, (mpfr_ptr) 0);
      return ADH_EROUND;
    }
  mpfr_abs (e, a->mid, MPFR_RNDU);
  mpfr_mul (e, e, b->rad, MPFR_RNDU);
  mpfr_abs (t, b->mid, MPFR_RNDU);
  mpfr_mul (t, t, a->rad, MPFR_RNDU);
  mpfr_add (e, e, t, MPFR_RNDU);
  mpfr_abs (t, b->mid, MPFR_RNDD);
  mpfr_mul (t, t, lo, MPFR_RNDD);
  mpfr_div (e, e, t, MPFR_RNDU);
  inex = mpfr_div (r->mid, a->mid, b->mid, MPFR_RNDN);
  mpfr_swap (r->rad, e);
  add_rounding (r, inex);
  mpfr_clears (e, t, lo, (mpfr_ptr) 0);
  return ADH_OK;
}

/* The ball as an adh_ball whose mid has the caller's precision. */
void
adh_xball_get_ball (adh_ball *rop, const adh_xball *a)
{
  adh_xball t;
  long e;
  adh_xball_init (&t, mpfr_get_prec (rop->mid));
  adh_xball_set (&t, a);
  mpfr_set (rop->mid, t.mid, MPFR_RNDN);
  rop->rad = mpfr_get_d_2exp (&e, t.rad, MPFR_RNDU);
  rop->rad_exp = (mpfr_exp_t) e;
  adh_xball_clear (&t);
}
