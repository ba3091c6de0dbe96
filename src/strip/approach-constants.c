/* approach-constants.c -- the constants of the approach (docs/math.md,
   "The approach"): the two integrals of the unit stick flat punch's rigid
   displacement,
       Lambda_c  = int_0^oo cos(tau t) sech t ln th t dt,
       Lambda_1s = int_0^oo th t sin(tau t) sech t ln th t dt,
   and from them, with T = ch(pi tau/2), the constants of the approach of
   the paper's model as h -> oo,
       d = (P_2/m) [ln(h/a) + C + C_1 a/h + O((a/h)^2)],
       C   = c_2 + 1/2 - (2T/pi) Lambda_c - chi T gamma_0,
       C_1 = -(2/3) chi c_12 [(2T/pi)(tau Lambda_c - Lambda_1s) + chi T
             + tau + rho/6],   rho = tau (1 + tau^2)/(1 - tau^2).
   Two forms of the integrals, with other variables and other nodes, as
   for the kernel constants (constants.c): in u = th t on [0, 1],
       Lambda_c = int_0^1 ln u cos(tau artanh u)/sqrt(1 - u^2) du,
       Lambda_1s = int_0^1 u ln u sin(tau artanh u)/sqrt(1 - u^2) du
   (tanh-sinh takes the ln u and (1 - u)^(-1/2) ends), and in t, split
   at t = 1 (tanh-sinh on [0, 1] with its log end, the half-line rule on
   t - 1 >= 0, where ln th t = log1p(-2/(e^2t + 1)) keeps its e^-2t
   accurate). */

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

#include <math.h>
#include <stdlib.h>
#include "adhcoef_quad.h"
#include "strip/impl.h"

typedef struct
{
  mpfr_t tau, t, c, s, l, w;
  double shift;           /* 1: the half-line piece of t - 1 */
} lam_ctx;

/* In u: ln u (cos, u sin)(tau artanh u)/sqrt(1 - u^2). */
static int
lam_u (mpfr_t *f, const mpfr_t u, void *vc)
{
  lam_ctx *c = (lam_ctx *) vc;
  mpfr_prec_t p = mpfr_get_prec (f[0]);
  mpfr_set_prec (c->t, p), mpfr_set_prec (c->c, p), mpfr_set_prec (c->s, p);
  mpfr_set_prec (c->l, p), mpfr_set_prec (c->w, p);
  if (mpfr_sgn (u) <= 0 || mpfr_cmp_ui (u, 1) >= 0)
    {
      mpfr_set_zero (f[0], 1);
      mpfr_set_zero (f[1], 1);
      return 0;
    }
  mpfr_atanh (c->t, u, MPFR_RNDN);
  mpfr_mul (c->t, c->t, c->tau, MPFR_RNDN);
  mpfr_sin_cos (c->s, c->c, c->t, MPFR_RNDN);
  mpfr_log (c->l, u, MPFR_RNDN);
  /* 1/sqrt(1 - u^2) = 1/sqrt((1 - u)(1 + u)) */
  mpfr_ui_sub (c->w, 1, u, MPFR_RNDN);
  mpfr_add_ui (c->t, u, 1, MPFR_RNDN);
  mpfr_mul (c->w, c->w, c->t, MPFR_RNDN);
  mpfr_rec_sqrt (c->w, c->w, MPFR_RNDN);
  mpfr_mul (c->w, c->w, c->l, MPFR_RNDN);
  mpfr_mul (f[0], c->w, c->c, MPFR_RNDN);
  mpfr_mul (f[1], c->w, c->s, MPFR_RNDN);
  mpfr_mul (f[1], f[1], u, MPFR_RNDN);
  return 0;
}

/* In t (t = shift + s): (cos, th sin)(tau t) sech t ln th t. */
static int
lam_t (mpfr_t *f, const mpfr_t s, void *vc)
{
  lam_ctx *c = (lam_ctx *) vc;
  mpfr_prec_t p = mpfr_get_prec (f[0]);
  mpfr_set_prec (c->t, p), mpfr_set_prec (c->c, p), mpfr_set_prec (c->s, p);
  mpfr_set_prec (c->l, p), mpfr_set_prec (c->w, p);
  mpfr_add_d (c->t, s, c->shift, MPFR_RNDN);
  if (mpfr_sgn (c->t) <= 0)
    {
      mpfr_set_zero (f[0], 1);
      mpfr_set_zero (f[1], 1);
      return 0;
    }
  /* th t and sech t from one exponential, E = e^(2t): th = (E - 1)/(E +
     1), sech = 2 sqrt(E)/(E + 1); c->c holds E (or E - 1), c->s E + 1 */
  mpfr_mul_2ui (c->c, c->t, 1, MPFR_RNDN);
  if (mpfr_cmp_ui (c->t, 1) <= 0)
    {
      /* E - 1 by expm1: th t to its last bit for small t, and so its log */
      mpfr_expm1 (c->c, c->c, MPFR_RNDN);
      mpfr_add_ui (c->s, c->c, 2, MPFR_RNDN);
      mpfr_div (c->w, c->c, c->s, MPFR_RNDN);
      mpfr_log (c->l, c->w, MPFR_RNDN);
      mpfr_add_ui (c->c, c->c, 1, MPFR_RNDN);
    }
  else
    {
      /* ln th t = log1p(-2/(E + 1)): the e^-2t of the log kept */
      mpfr_exp (c->c, c->c, MPFR_RNDN);
      mpfr_add_ui (c->s, c->c, 1, MPFR_RNDN);
      mpfr_ui_div (c->l, 2, c->s, MPFR_RNDN);
      mpfr_ui_sub (c->w, 1, c->l, MPFR_RNDN);
      mpfr_neg (c->l, c->l, MPFR_RNDN);
      mpfr_log1p (c->l, c->l, MPFR_RNDN);
    }
  mpfr_sqrt (c->c, c->c, MPFR_RNDN);
  mpfr_mul_2ui (c->c, c->c, 1, MPFR_RNDN);
  mpfr_div (c->c, c->c, c->s, MPFR_RNDN);
  mpfr_mul (c->l, c->l, c->c, MPFR_RNDN);       /* sech t ln th t */
  mpfr_mul (c->s, c->t, c->tau, MPFR_RNDN);
  mpfr_sin_cos (c->s, c->c, c->s, MPFR_RNDN);
  mpfr_mul (c->s, c->s, c->w, MPFR_RNDN);       /* th t sin */
  mpfr_mul (f[0], c->l, c->c, MPFR_RNDN);
  mpfr_mul (f[1], c->l, c->s, MPFR_RNDN);
  return 0;
}

int
_adh_lambda_eval (mpfr_t *val, mpfr_t *err, const adh_material *m,
                  mpfr_prec_t prec, int form)
{
  mpfr_prec_t p = prec + 32;
  lam_ctx c;
  mpfr_t lo, hi, r[2], e2;
  int st;

  mpfr_inits2 (p, c.tau, c.t, c.c, c.s, c.l, c.w, lo, hi, r[0], r[1], e2,
               (mpfr_ptr) 0);
  /* tau = ln(kappa)/pi, or as given */
  if (m->tau_exact)
    mpfr_set_q (c.tau, m->tau, MPFR_RNDN);
  else
    {
      mpfr_set_q (c.tau, m->kappa, MPFR_RNDN);
      mpfr_log (c.tau, c.tau, MPFR_RNDN);
      mpfr_const_pi (c.t, MPFR_RNDN);
      mpfr_div (c.tau, c.tau, c.t, MPFR_RNDN);
    }
  if (form == ADH_CONST_FORM_SPLIT)
    {
      mpfr_set_ui (lo, 0, MPFR_RNDN);
      mpfr_set_ui (hi, 1, MPFR_RNDN);
      c.shift = 0;
      st = adh_quad_finite (val, err[0], 2, lam_t, &c, lo, hi, prec);
      if (st == ADH_OK || st == ADH_EPREC)
        {
          int s2;
          c.shift = 1;
          s2 = adh_quad_halfline (r, e2, 2, lam_t, &c, prec);
          mpfr_add (val[0], val[0], r[0], MPFR_RNDN);
          mpfr_add (val[1], val[1], r[1], MPFR_RNDN);
          mpfr_add (err[0], err[0], e2, MPFR_RNDU);
          if (s2 != ADH_OK)
            st = s2;
        }
    }
  else
    {
      mpfr_set_ui (lo, 0, MPFR_RNDN);
      mpfr_set_ui (hi, 1, MPFR_RNDN);
      st = adh_quad_finite (val, err[0], 2, lam_u, &c, lo, hi, prec);
    }
  mpfr_set (err[1], err[0], MPFR_RNDU);
  mpfr_clears (c.tau, c.t, c.c, c.s, c.l, c.w, lo, hi, r[0], r[1], e2,
               (mpfr_ptr) 0);
  return st;
}

/* Lambda_c and Lambda_1s as balls at `digits` (D > 0) or at the
   precision bits (D = 0: no rounding asked), two forms accepted. */
int
_adh_lambda_balls (adh_ball *lc, adh_ball *l1s, const adh_material *m,
                   mpfr_prec_t bits, int digits)
{
  mpfr_t v1[2], e1[2], v2[2], e2[2];
  char *buf = digits > 0 ? malloc (ADH_STR_SIZE (digits)) : NULL;
  adh_ziv z;
  int st;

  if (digits > 0 && buf == NULL)
    return ADH_ENOMEM;
  for (int i = 0; i < 2; i++)
    mpfr_inits2 (64, v1[i], e1[i], v2[i], e2[i], (mpfr_ptr) 0);
  for (_adh_ziv_init (&z, bits + 32, (bits + 32) / 2);;)
    {
      for (int i = 0; i < 2; i++)
        {
          mpfr_set_prec (v1[i], z.prec + 32);
          mpfr_set_prec (v2[i], z.prec + 96);
        }
      st = _adh_lambda_eval (v1, e1, m, z.prec, ADH_CONST_FORM_HALFLINE);
      if (st == ADH_OK || st == ADH_EPREC)
        st = _adh_lambda_eval (v2, e2, m, z.prec + 64, ADH_CONST_FORM_SPLIT);
      if (st != ADH_OK && st != ADH_EPREC)
        break;
      /* error bound: two forms at two precisions, _adh_const_accept */
      st = _adh_const_accept (lc, v1[0], e1[0], v2[0], e2[0], digits, buf);
      if (st == ADH_OK)
        st = _adh_const_accept (l1s, v1[1], e1[1], v2[1], e2[1], digits, buf);
      if (st != ADH_EROUND && st != ADH_EPREC)
        break;
      if (!_adh_ziv_next (&z, 0))
        {
          st = ADH_EPREC;
          break;
        }
    }
  for (int i = 0; i < 2; i++)
    mpfr_clears (v1[i], e1[i], v2[i], e2[i], (mpfr_ptr) 0);
  free (buf);
  return st;
}

/* T = ch(pi tau/2) and tau as balls from the engine's tau ball (a
   rigorous enclosure: cosh is increasing on tau >= 0). */
static int
tau_T (adh_ball *tau, adh_ball *T, const adh_material *m, mpfr_prec_t p)
{
  adh_ball b[ADH_STRIP_ENGINE_N];
  mpfr_t lo, hi, r, pi;
  int st;
  for (int i = 0; i < ADH_STRIP_ENGINE_N; i++)
    adh_ball_init (&b[i], 64);
  st = adh_strip_engine_constants (b, m, (int) ((double) p * 0.30103) + 1);
  mpfr_inits2 (p + 32, lo, hi, r, pi, (mpfr_ptr) 0);
  if (st == ADH_OK)
    {
      mpfr_set_prec (tau->mid, mpfr_get_prec (b[ADH_STRIP_TAU].mid));
      adh_ball_set (tau, &b[ADH_STRIP_TAU]);
      adh_ball_get_rad (r, tau);
      mpfr_sub (lo, tau->mid, r, MPFR_RNDD);
      mpfr_add (hi, tau->mid, r, MPFR_RNDU);
      if (mpfr_sgn (lo) < 0)
        mpfr_set_zero (lo, 1);
      mpfr_const_pi (pi, MPFR_RNDD);
      mpfr_mul (lo, lo, pi, MPFR_RNDD);
      mpfr_const_pi (pi, MPFR_RNDU);
      mpfr_mul (hi, hi, pi, MPFR_RNDU);
      mpfr_div_2ui (lo, lo, 1, MPFR_RNDD);
      mpfr_div_2ui (hi, hi, 1, MPFR_RNDU);
      mpfr_cosh (lo, lo, MPFR_RNDD);
      mpfr_cosh (hi, hi, MPFR_RNDU);
      /* error bound: none, [lo, hi] encloses T */
      mpfr_set_prec (T->mid, p + 32);
      mpfr_add (T->mid, lo, hi, MPFR_RNDN);
      mpfr_div_2ui (T->mid, T->mid, 1, MPFR_RNDN);
      mpfr_sub (r, hi, lo, MPFR_RNDU);
      adh_ball_set_rad (T, r);
    }
  mpfr_clears (lo, hi, r, pi, (mpfr_ptr) 0);
  for (int i = 0; i < ADH_STRIP_ENGINE_N; i++)
    adh_ball_clear (&b[i]);
  return st;
}

/* The pieces of the approach at precision about bits: C0, K1, and the
   balls they are made of (approach-constants.c's header).  Lambda_c,
   Lambda_1s to about 2^-(bits + 32): their own loop adds its guard. */
int
_adh_approach_coefs (adh_approach_coefs *a, const adh_material *m,
                     mpfr_prec_t bits, const adh_ball *c2,
                     const adh_ball *chi_c12)
{
  mpfr_prec_t p = bits + 32;
  int D = (int) ((double) bits * 0.30103) + 1, st;
  adh_ball T, k[ADH_KERNEL_N], e[ADH_STRIP_ENGINE_N], t, u, pi;

  adh_ball_init (&T, p);
  adh_ball_init (&t, p);
  adh_ball_init (&u, p);
  adh_ball_init (&pi, p);
  for (int i = 0; i < ADH_KERNEL_N; i++)
    adh_ball_init (&k[i], 64);
  for (int i = 0; i < ADH_STRIP_ENGINE_N; i++)
    adh_ball_init (&e[i], 64);
  st = tau_T (&a->tau, &T, m, p);
  if (st == ADH_OK)
    st = adh_strip_engine_constants (e, m, D);
  if (st == ADH_OK && c2)
    {
      mpfr_set_prec (k[ADH_STRIP_C2].mid, mpfr_get_prec (c2->mid));
      mpfr_set_prec (k[ADH_STRIP_CHI_C12].mid, mpfr_get_prec (chi_c12->mid));
      adh_ball_set (&k[ADH_STRIP_C2], c2);
      adh_ball_set (&k[ADH_STRIP_CHI_C12], chi_c12);
    }
  else if (st == ADH_OK)
    st = _adh_kernel_constants (k, m, D);
  if (st == ADH_OK)
    st = _adh_lambda_balls (&a->lc, &a->l1s, m, bits, 0);
  if (st == ADH_OK)
    {
      /* C0 = c_2 - (2T/pi) Lambda_c - chi T gamma_0 */
      adh_ball_const_pi (&pi);
      adh_ball_mul_2si (&t, &T, 1);
      st = adh_ball_div (&t, &t, &pi);            /* 2T/pi */
      adh_ball_mul (&u, &t, &a->lc);
      adh_ball_sub (&a->C0, &k[ADH_STRIP_C2], &u);
      adh_ball_mul_q (&u, &T, m->chi);
      adh_ball_mul (&u, &u, &e[ADH_STRIP_GAMMA0]);
      adh_ball_sub (&a->C0, &a->C0, &u);
      /* K1 = (2T/pi)(tau Lambda_c - Lambda_1s) + chi T + tau */
      adh_ball_mul (&u, &a->tau, &a->lc);
      adh_ball_sub (&u, &u, &a->l1s);
      adh_ball_mul (&a->K1, &t, &u);
      adh_ball_mul_q (&u, &T, m->chi);
      adh_ball_add (&a->K1, &a->K1, &u);
      adh_ball_add (&a->K1, &a->K1, &a->tau);
      adh_ball_set (&a->chi_c12, &k[ADH_STRIP_CHI_C12]);
    }
  adh_ball_clear (&T);
  adh_ball_clear (&t);
  adh_ball_clear (&u);
  adh_ball_clear (&pi);
  for (int i = 0; i < ADH_KERNEL_N; i++)
    adh_ball_clear (&k[i]);
  for (int i = 0; i < ADH_STRIP_ENGINE_N; i++)
    adh_ball_clear (&e[i]);
  return st;
}

void
_adh_approach_coefs_init (adh_approach_coefs *a, mpfr_prec_t p)
{
  adh_ball_init (&a->C0, p);
  adh_ball_init (&a->K1, p);
  adh_ball_init (&a->tau, p);
  adh_ball_init (&a->lc, p);
  adh_ball_init (&a->l1s, p);
  adh_ball_init (&a->chi_c12, p);
}

void
_adh_approach_coefs_clear (adh_approach_coefs *a)
{
  adh_ball_clear (&a->C0);
  adh_ball_clear (&a->K1);
  adh_ball_clear (&a->tau);
  adh_ball_clear (&a->lc);
  adh_ball_clear (&a->l1s);
  adh_ball_clear (&a->chi_c12);
}

/* C = C0 + 1/2 and C_1 = -(2/3) chi c_12 [K1 + rho/6] as balls at
   precision about bits, with Lambda_c, Lambda_1s: out[0..3]. */
static int
approach_at (adh_ball *out, const adh_material *m, mpfr_prec_t bits)
{
  mpfr_prec_t p = bits + 32;
  adh_approach_coefs a;
  adh_ball rho, t, one;
  int st;

  _adh_approach_coefs_init (&a, p);
  adh_ball_init (&rho, p);
  adh_ball_init (&t, p);
  adh_ball_init (&one, 2);
  st = _adh_approach_coefs (&a, m, bits, NULL, NULL);
  if (st == ADH_OK)
    {
      for (int i = 0; i < 4; i++)
        mpfr_set_prec (out[i].mid, p);
      /* C = C0 + 1/2 */
      adh_ball_set_si (&one, 1);
      adh_ball_mul_2si (&one, &one, -1);
      adh_ball_add (&out[2], &a.C0, &one);
      adh_ball_set (&out[0], &a.lc);
      adh_ball_set (&out[1], &a.l1s);
    }
  if (st == ADH_OK && adh_material_tau_is_zero (m))
    {
      /* tau = 0: sin(tau t) = 0 and chi = 0, so Lambda_1s = K1 = 0 and
         C_1 = 0 exactly (a ball about 0 would never round) */
      adh_ball_set_si (&out[1], 0);
      adh_ball_set_si (&out[3], 0);
    }
  else if (st == ADH_OK && !_adh_tau_below_one (m))
    {
      mpfr_set_nan (out[3].mid);
      out[3].rad = 0;
      out[3].rad_exp = 0;
    }
  else if (st == ADH_OK)
    {
      /* rho = tau (1 + tau^2)/(1 - tau^2), tau < 1 */
      adh_ball_mul (&t, &a.tau, &a.tau);
      adh_ball_set_si (&one, 1);
      adh_ball_add (&rho, &one, &t);
      adh_ball_mul (&rho, &rho, &a.tau);
      adh_ball_sub (&t, &one, &t);
      st = adh_ball_div (&rho, &rho, &t);
      /* C_1 = -(2/3) chi c_12 (K1 + rho/6) */
      adh_ball_set_si (&t, 6);
      if (st == ADH_OK)
        st = adh_ball_div (&rho, &rho, &t);
      adh_ball_add (&t, &a.K1, &rho);
      adh_ball_mul (&t, &t, &a.chi_c12);
      adh_ball_set_si (&one, -2);
      adh_ball_mul (&t, &t, &one);
      adh_ball_set_si (&one, 3);
      if (st == ADH_OK)
        st = adh_ball_div (&out[3], &t, &one);
    }
  _adh_approach_coefs_clear (&a);
  adh_ball_clear (&rho);
  adh_ball_clear (&t);
  adh_ball_clear (&one);
  return st;
}

/* tau < 1, where C_1's rho = tau (1 + tau^2)/(1 - tau^2) is finite:
   kappa < e^pi.  kappa is rational and e^pi is not, so the two differ
   and 128 bits decide it for any kappa the material accepts. */
int
_adh_tau_below_one (const adh_material *m)
{
  mpfr_t t, u;
  int below;
  mpfr_inits2 (128, t, u, (mpfr_ptr) 0);
  if (m->tau_exact)
    {
      mpfr_set_q (t, m->tau, MPFR_RNDN);
      below = mpfr_cmp_ui (t, 1) < 0;
    }
  else
    {
      mpfr_set_q (t, m->kappa, MPFR_RNDN);
      mpfr_const_pi (u, MPFR_RNDN);
      mpfr_exp (u, u, MPFR_RNDN);
      below = mpfr_cmp (t, u) < 0;
    }
  mpfr_clears (t, u, (mpfr_ptr) 0);
  return below;
}

int
_adh_approach_constants (adh_ball *out, const adh_material *m, int digits)
{
  mpfr_prec_t p0 = adh_target_bits_for_digits (digits) + 16;
  char *buf = malloc (ADH_STR_SIZE (digits));
  adh_ziv z;
  int st;
  if (buf == NULL)
    return ADH_ENOMEM;
  for (_adh_ziv_init (&z, p0, p0 / 2);;)
    {
      st = approach_at (out, m, z.prec);
      /* error bound: the balls of their quadratures (two forms each) and
         of the engine's constants, through the formulas */
      for (int i = 0; i < 4 && st == ADH_OK; i++)
        if (adh_strip_const_defined (m, ADH_KERNEL_N + i))
          st = adh_ball_get_str (buf, &out[i], digits);
      if (st != ADH_EROUND || !_adh_ziv_next (&z, 0))
        break;
    }
  free (buf);
  return st == ADH_EROUND ? ADH_EPREC : st;
}
