/* inclined-hp.c -- the inclined load on the half-plane, two ways.

   With P_1 = L P_2 and mu = 0 the growth is self-similar: b = beta a,
   P_2 = (m a^2/(2R)) G (docs/math.md, "The inclined load").  Two
   independent routes to (beta, G):

   - the increments (the closed form): the slope condition at the two
     entering ends, with Euler's integral for 2F1,
         beta Re[(1 - iL) I_L] = Re[(1 - iL) I_R],  G = 1/Re[(1 - iL) I_L],
         I_L = int_0^1 t^(alpha-1) (1 - t) (1 + beta t)^-2 dt,
         I_R = beta^-1 int_0^1 t^(conj alpha - 1) (1 - t) (1 + t/beta)^-2 dt,
     alpha = 1/2 - i tau/2; with t = u^2 the integrands are bounded,
         I_L = 2 int_0^1 u^(-i tau) (1 - u^2) (1 + beta u^2)^-2 du,
         I_R = 2 beta int_0^1 u^(i tau) (1 - u^2) (beta + u^2)^-2 du,
     and beta by Newton's method;
   - the final state alone: the stuck slope phi' = k_+ x/R (x > 0),
     k_- x/R (x < 0) by self-similarity, the solvability condition of the
     bounded solution int f K = 0 (the paper's (2.7)), f = t (1 + i k(t)),
     K = (beta - t)^(-1/2 - i tau/2) (t + 1)^(-1/2 + i tau/2), which is
     linear in k_+-, and the resultant P = (i T/pi) int t f K dt (T =
     ch(pi tau/2)), whose P_1 = L P_2 fixes beta (by secants); G = 2 Im P.
     With t = beta (1 - u^2) on [0, beta] and t = u^2 - 1 on [-1, 0] the
     integrands are bounded.

   Both integrate by adh_quad_finite (whose nodes are kept between a
   root finder's steps) and return their values with an
   estimate of the error; the caller accepts what they agree on. */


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
#include "adhcoef_quad.h"
#include "strip/impl.h"

#define HP_ITER_LIMIT 80

typedef struct
{
  mpfr_srcptr tau, beta;
  mpfr_t lu, ph, cs, sn, g, t, w;
  mpfr_t lb, sb;                 /* ln beta, sqrt beta (the final state) */
} hp_ctx;

static void
hp_ctx_init (hp_ctx *c, mpfr_srcptr tau, mpfr_srcptr beta, mpfr_prec_t p)
{
  c->tau = tau;
  c->beta = beta;
  mpfr_inits2 (p + ADH_QUAD_GUARD, c->lu, c->ph, c->cs, c->sn, c->g, c->t,
               c->w, (mpfr_ptr) 0);
}

static void
hp_ctx_clear (hp_ctx *c)
{
  mpfr_clears (c->lu, c->ph, c->cs, c->sn, c->g, c->t, c->w, (mpfr_ptr) 0);
}

/* f[j] = r (cs, sign sn) into f[j], f[j+1]. */
static void
put_c (mpfr_t *f, int j, const mpfr_t r, const hp_ctx *c, int sign)
{
  mpfr_mul (f[j], r, c->cs, MPFR_RNDN);
  mpfr_mul (f[j + 1], r, c->sn, MPFR_RNDN);
  if (sign < 0)
    mpfr_neg (f[j + 1], f[j + 1], MPFR_RNDN);
}

static int
zero_at_end (mpfr_t *f, int m, const mpfr_t u)
{
  if (mpfr_sgn (u) > 0)
    return 0;
  /* u^(i tau) has no limit at 0; the node's weight there is far below
     the precision */
  for (int j = 0; j < m; j++)
    mpfr_set_zero (f[j], 1);
  return 1;
}

/* The increments' integrands: I_L, dI_L/dbeta, J_R, dJ_R/dbeta (I_R =
   beta J_R), complex, at u. */
static int
closed_integrand (mpfr_t *f, const mpfr_t u, void *vc)
{
  hp_ctx *c = (hp_ctx *) vc;
  if (zero_at_end (f, 8, u))
    return 0;
  mpfr_log (c->lu, u, MPFR_RNDN);
  mpfr_mul (c->ph, c->tau, c->lu, MPFR_RNDN);
  mpfr_sin_cos (c->sn, c->cs, c->ph, MPFR_RNDN);
  mpfr_sqr (c->t, u, MPFR_RNDN);
  mpfr_ui_sub (c->g, 1, c->t, MPFR_RNDN);                 /* 1 - u^2 */
  /* left: 2 g/(1 + beta u^2)^2 and -4 g u^2/(1 + beta u^2)^3 */
  mpfr_mul (c->w, c->beta, c->t, MPFR_RNDN);
  mpfr_add_ui (c->w, c->w, 1, MPFR_RNDN);
  mpfr_ui_div (c->w, 1, c->w, MPFR_RNDN);
  mpfr_mul (c->ph, c->g, c->w, MPFR_RNDN);
  mpfr_mul (c->ph, c->ph, c->w, MPFR_RNDN);
  mpfr_mul_2ui (c->ph, c->ph, 1, MPFR_RNDN);
  put_c (f, 0, c->ph, c, -1);
  mpfr_mul (c->ph, c->ph, c->w, MPFR_RNDN);
  mpfr_mul (c->ph, c->ph, c->t, MPFR_RNDN);
  mpfr_mul_si (c->ph, c->ph, -2, MPFR_RNDN);
  put_c (f, 2, c->ph, c, -1);
  /* right: 2 g/(beta + u^2)^2 and -4 g/(beta + u^2)^3 */
  mpfr_add (c->w, c->beta, c->t, MPFR_RNDN);
  mpfr_ui_div (c->w, 1, c->w, MPFR_RNDN);
  mpfr_mul (c->ph, c->g, c->w, MPFR_RNDN);
  mpfr_mul (c->ph, c->ph, c->w, MPFR_RNDN);
  mpfr_mul_2ui (c->ph, c->ph, 1, MPFR_RNDN);
  put_c (f, 4, c->ph, c, 1);
  mpfr_mul (c->ph, c->ph, c->w, MPFR_RNDN);
  mpfr_mul_si (c->ph, c->ph, -2, MPFR_RNDN);
  put_c (f, 6, c->ph, c, 1);
  return 0;
}

/* Re[(1 - iL) (x + iy)] = x + L y. */
static void
re_c (mpfr_t rop, const mpfr_t x, const mpfr_t y, const mpfr_t L)
{
  mpfr_fma (rop, L, y, x, MPFR_RNDN);
}

static int
integrate (mpfr_t *I, mpfr_t qerr, adh_quad_fn fn, hp_ctx *c, mpfr_prec_t p)
{
  mpfr_t lo, hi;
  int st;
  mpfr_inits2 (8, lo, hi, (mpfr_ptr) 0);
  mpfr_set_ui (lo, 0, MPFR_RNDN);
  mpfr_set_ui (hi, 1, MPFR_RNDN);
  st = adh_quad_finite (I, qerr, 8, fn, c, lo, hi, p);
  mpfr_clears (lo, hi, (mpfr_ptr) 0);
  return st;
}

/* Is the step d small against x at precision p (16 bits kept)? */
static int
converged (const mpfr_t d, const mpfr_t x, mpfr_prec_t p)
{
  if (mpfr_zero_p (d))
    return 1;
  return mpfr_get_exp (d) < mpfr_get_exp (x) - (mpfr_exp_t) p + 16;
}

/* The root first at 64 bits, where the iterations are cheap, then at p
   from there (one or two steps). */
#define HP_PILOT_PREC 64

static int closed_from (mpfr_t beta, mpfr_t G, mpfr_t err, const mpfr_t tau,
                        const mpfr_t L, mpfr_prec_t p, const mpfr_t start);

/* The closed form at 64 bits from its own start, then at p from there
   (the final state starts from its root instead). */
int
_adh_incl_hp_closed (mpfr_t beta, mpfr_t G, mpfr_t err, const mpfr_t tau,
                     const mpfr_t L, mpfr_prec_t p)
{
  mpfr_t b0;
  int st;
  if (p <= HP_PILOT_PREC + 16)
    return closed_from (beta, G, err, tau, L, p, NULL);
  mpfr_init2 (b0, HP_PILOT_PREC);
  st = closed_from (b0, G, err, tau, L, HP_PILOT_PREC, NULL);
  if (st == ADH_OK)
    st = closed_from (beta, G, err, tau, L, p, b0);
  mpfr_clear (b0);
  return st;
}

static int
closed_from (mpfr_t beta, mpfr_t G, mpfr_t err, const mpfr_t tau,
             const mpfr_t L, mpfr_prec_t p, const mpfr_t start)
{
  mpfr_t I[8], qerr, F, dF, ReL, t, d;
  hp_ctx c;
  int st = ADH_OK, it;

  mpfr_set_prec (beta, p);
  mpfr_set_prec (G, p);
  for (int j = 0; j < 8; j++)
    mpfr_init2 (I[j], p);
  mpfr_inits2 (p, F, dF, ReL, t, d, (mpfr_ptr) 0);
  mpfr_init2 (qerr, 53);
  hp_ctx_init (&c, tau, beta, p);
  /* beta ~ 1 - L tau/3 for small L */
  mpfr_mul (beta, L, tau, MPFR_RNDN);
  mpfr_div_ui (beta, beta, 3, MPFR_RNDN);
  mpfr_ui_sub (beta, 1, beta, MPFR_RNDN);
  if (mpfr_cmp_d (beta, 0.25) < 0)
    mpfr_set_d (beta, 0.25, MPFR_RNDN);
  if (start)
    mpfr_set (beta, start, MPFR_RNDN);
  for (it = 0; it < HP_ITER_LIMIT; it++)
    {
      if ((st = integrate (I, qerr, closed_integrand, &c, p)) != ADH_OK)
        break;
      /* F = beta Re[c I_L] - beta Re[c J_R] (I_R = beta J_R), so beta
         solves Re[c I_L] = Re[c J_R]: the root of f = Re[c I_L] - Re[c
         J_R], f' = Re[c dI_L] - Re[c dJ_R] */
      re_c (ReL, I[0], I[1], L);
      re_c (t, I[4], I[5], L);
      mpfr_sub (F, ReL, t, MPFR_RNDN);
      re_c (dF, I[2], I[3], L);
      re_c (t, I[6], I[7], L);
      mpfr_sub (dF, dF, t, MPFR_RNDN);
      mpfr_div (d, F, dF, MPFR_RNDN);
      mpfr_sub (beta, beta, d, MPFR_RNDN);
      if (mpfr_cmp_d (beta, 0.0625) < 0 || !mpfr_number_p (beta))
        {
          st = ADH_EPREC;
          break;
        }
      if (converged (d, beta, p - 24))
        break;
    }
  if (st == ADH_OK && it == HP_ITER_LIMIT)
    st = ADH_EPREC;
  if (st == ADH_OK)
    {
      /* Re[c I_L] at the new beta from the last one's integrals, to
         first order (its derivative is dI_L's): the step was below
         2^-(p - 24), its square far below the working precision */
      re_c (t, I[2], I[3], L);
      mpfr_mul (t, t, d, MPFR_RNDN);
      mpfr_sub (ReL, ReL, t, MPFR_RNDN);
      mpfr_ui_div (G, 1, ReL, MPFR_RNDN);
      /* err: the last step and the quadrature's estimate through 1/f'
         and G^2 */
      mpfr_abs (d, d, MPFR_RNDU);
      mpfr_abs (t, dF, MPFR_RNDN);
      mpfr_div (t, qerr, t, MPFR_RNDU);
      mpfr_add (t, t, d, MPFR_RNDU);
      mpfr_sqr (F, G, MPFR_RNDU);
      mpfr_mul (F, F, qerr, MPFR_RNDU);
      mpfr_max (t, t, F, MPFR_RNDU);
      mpfr_mul_2ui (err, t, 2, MPFR_RNDU);
    }
  hp_ctx_clear (&c);
  for (int j = 0; j < 8; j++)
    mpfr_clear (I[j]);
  mpfr_clears (F, dF, ReL, t, d, qerr, (mpfr_ptr) 0);
  return st;
}

/* The final state's integrands at u: int t K and int t^2 K over [0,
   beta] (t = beta (1 - u^2)) and over [-1, 0] (t = u^2 - 1), complex. */
static int
static_integrand (mpfr_t *f, const mpfr_t u, void *vc)
{
  hp_ctx *c = (hp_ctx *) vc;
  if (zero_at_end (f, 8, u))
    return 0;
  mpfr_log (c->lu, u, MPFR_RNDN);
  mpfr_sqr (c->g, u, MPFR_RNDN);
  /* [0, beta]: 2 sqrt(beta/(1 + t)) e^(i tau/2 (ln(1 + t) - ln beta -
     2 ln u)) */
  mpfr_ui_sub (c->t, 1, c->g, MPFR_RNDN);
  mpfr_mul (c->t, c->t, c->beta, MPFR_RNDN);
  mpfr_add_ui (c->w, c->t, 1, MPFR_RNDN);
  mpfr_log1p (c->ph, c->t, MPFR_RNDN);
  mpfr_sub (c->ph, c->ph, c->lb, MPFR_RNDN);
  mpfr_sub (c->ph, c->ph, c->lu, MPFR_RNDN);
  mpfr_sub (c->ph, c->ph, c->lu, MPFR_RNDN);
  mpfr_mul (c->ph, c->ph, c->tau, MPFR_RNDN);
  mpfr_div_2ui (c->ph, c->ph, 1, MPFR_RNDN);
  mpfr_sin_cos (c->sn, c->cs, c->ph, MPFR_RNDN);
  mpfr_rec_sqrt (c->w, c->w, MPFR_RNDN);
  mpfr_mul (c->w, c->w, c->sb, MPFR_RNDN);
  mpfr_mul_2ui (c->w, c->w, 1, MPFR_RNDN);
  mpfr_mul (c->w, c->w, c->t, MPFR_RNDN);
  put_c (f, 0, c->w, c, 1);
  mpfr_mul (c->w, c->w, c->t, MPFR_RNDN);
  put_c (f, 2, c->w, c, 1);
  /* [-1, 0]: 2 (beta - t)^-1/2 e^(i tau/2 (2 ln u - ln(beta - t))) */
  mpfr_sub_ui (c->t, c->g, 1, MPFR_RNDN);
  mpfr_sub (c->w, c->beta, c->t, MPFR_RNDN);
  mpfr_log (c->ph, c->w, MPFR_RNDN);
  mpfr_sub (c->ph, c->lu, c->ph, MPFR_RNDN);
  mpfr_add (c->ph, c->ph, c->lu, MPFR_RNDN);
  mpfr_mul (c->ph, c->ph, c->tau, MPFR_RNDN);
  mpfr_div_2ui (c->ph, c->ph, 1, MPFR_RNDN);
  mpfr_sin_cos (c->sn, c->cs, c->ph, MPFR_RNDN);
  mpfr_rec_sqrt (c->w, c->w, MPFR_RNDN);
  mpfr_mul_2ui (c->w, c->w, 1, MPFR_RNDN);
  mpfr_mul (c->w, c->w, c->t, MPFR_RNDN);
  put_c (f, 4, c->w, c, 1);
  mpfr_mul (c->w, c->w, c->t, MPFR_RNDN);
  put_c (f, 6, c->w, c, 1);
  return 0;
}

/* At beta: the slopes from (2.7) and P/(T/pi) = i Q; f = Im Q + L Re Q
   (zero when P_1 = L P_2) and Re Q (G = (2T/pi) Re Q). */
static int
static_at (mpfr_t fval, mpfr_t ReQ, mpfr_t qerr, hp_ctx *c, const mpfr_t L,
           mpfr_prec_t p, double *k)
{
  mpfr_t I[8], kp, km, det, t, u, ImQ;
  int st;
  for (int j = 0; j < 8; j++)
    mpfr_init2 (I[j], p);
  mpfr_inits2 (p, kp, km, det, t, u, ImQ, (mpfr_ptr) 0);
  mpfr_log (c->lb, c->beta, MPFR_RNDN);
  mpfr_sqrt (c->sb, c->beta, MPFR_RNDN);
  st = integrate (I, qerr, static_integrand, c, p);
  if (st == ADH_OK)
    {
      /* E0 + i kp Ep + i km Em = 0, E0 = Ep + Em:
         -Im Ep kp - Im Em km = -Re E0, Re Ep kp + Re Em km = -Im E0 */
      mpfr_mul (det, I[1], I[4], MPFR_RNDN);
      mpfr_mul (t, I[5], I[0], MPFR_RNDN);
      mpfr_sub (det, t, det, MPFR_RNDN);       /* -Im Ep Re Em + Im Em Re Ep */
      mpfr_add (t, I[0], I[4], MPFR_RNDN);     /* Re E0 */
      mpfr_add (u, I[1], I[5], MPFR_RNDN);     /* Im E0 */
      /* kp = (-Re E0 Re Em - Im Em Im E0)/det... by Cramer on
         [[-Im Ep, -Im Em], [Re Ep, Re Em]] (kp, km) = (-Re E0, -Im E0) */
      mpfr_mul (kp, t, I[4], MPFR_RNDN);
      mpfr_fma (kp, u, I[5], kp, MPFR_RNDN);
      mpfr_neg (kp, kp, MPFR_RNDN);
      mpfr_div (kp, kp, det, MPFR_RNDN);
      mpfr_mul (km, u, I[1], MPFR_RNDN);
      mpfr_fma (km, t, I[0], km, MPFR_RNDN);
      mpfr_div (km, km, det, MPFR_RNDN);
      /* Q = Fp + Fm + i kp Fp + i km Fm */
      mpfr_add (ReQ, I[2], I[6], MPFR_RNDN);
      mpfr_mul (t, kp, I[3], MPFR_RNDN);
      mpfr_sub (ReQ, ReQ, t, MPFR_RNDN);
      mpfr_mul (t, km, I[7], MPFR_RNDN);
      mpfr_sub (ReQ, ReQ, t, MPFR_RNDN);
      mpfr_add (ImQ, I[3], I[7], MPFR_RNDN);
      mpfr_fma (ImQ, kp, I[2], ImQ, MPFR_RNDN);
      mpfr_fma (ImQ, km, I[6], ImQ, MPFR_RNDN);
      mpfr_fma (fval, L, ReQ, ImQ, MPFR_RNDN);
      if (k)
        k[0] = mpfr_get_d (kp, MPFR_RNDN), k[1] = mpfr_get_d (km, MPFR_RNDN);
    }
  for (int j = 0; j < 8; j++)
    mpfr_clear (I[j]);
  mpfr_clears (kp, km, det, t, u, ImQ, (mpfr_ptr) 0);
  return st;
}

int
_adh_incl_hp_static (mpfr_t beta, mpfr_t G, mpfr_t err, const mpfr_t tau,
                     const mpfr_t L, mpfr_prec_t p, const mpfr_t start)
{
  mpfr_t b0, f0, f1, ReQ, Q0, Q1, qerr, d, t;
  hp_ctx c;
  int st, it;

  mpfr_set_prec (beta, p);
  mpfr_set_prec (G, p);
  mpfr_inits2 (p, b0, f0, f1, ReQ, Q0, Q1, d, t, (mpfr_ptr) 0);
  mpfr_init2 (qerr, 53);
  hp_ctx_init (&c, tau, beta, p);
  mpfr_inits2 (p + ADH_QUAD_GUARD, c.lb, c.sb, (mpfr_ptr) 0);
  /* secants from the start and a point 2^-48 beside it */
  mpfr_set (b0, start, MPFR_RNDN);
  mpfr_mul_2si (beta, start, -48, MPFR_RNDN);
  mpfr_add (beta, beta, start, MPFR_RNDN);
  c.beta = b0;
  st = static_at (f0, Q0, qerr, &c, L, p, NULL);
  c.beta = beta;
  mpfr_set_zero (d, 1);
  for (it = 0; st == ADH_OK && it < HP_ITER_LIMIT; it++)
    {
      if ((st = static_at (f1, ReQ, qerr, &c, L, p, NULL)) != ADH_OK)
        break;
      mpfr_set_zero (d, 1);
      if (mpfr_zero_p (f1))
        break;
      mpfr_sub (t, f1, f0, MPFR_RNDN);
      if (mpfr_zero_p (t))
        break;                          /* at the working precision's floor */
      mpfr_sub (d, beta, b0, MPFR_RNDN);
      mpfr_mul (d, d, f1, MPFR_RNDN);
      mpfr_div (d, d, t, MPFR_RNDN);
      /* Re Q at the new beta by the same secant: its error is the step
         times the secant's width, far below 2^-p at convergence */
      mpfr_sub (t, ReQ, Q0, MPFR_RNDN);
      mpfr_sub (Q1, beta, b0, MPFR_RNDN);
      mpfr_div (t, t, Q1, MPFR_RNDN);
      mpfr_set (Q0, ReQ, MPFR_RNDN);
      mpfr_mul (t, t, d, MPFR_RNDN);
      mpfr_sub (ReQ, ReQ, t, MPFR_RNDN);
      mpfr_set (b0, beta, MPFR_RNDN);
      mpfr_set (f0, f1, MPFR_RNDN);
      mpfr_sub (beta, beta, d, MPFR_RNDN);
      if (mpfr_cmp_d (beta, 0.0625) < 0 || mpfr_cmp_ui (beta, 16) > 0
          || !mpfr_number_p (beta))
        {
          st = ADH_EPREC;
          break;
        }
      if (converged (d, beta, p - 24))
        break;
    }
  if (st == ADH_OK && it == HP_ITER_LIMIT)
    st = ADH_EPREC;
  if (st == ADH_OK)
    {
      mpfr_const_pi (t, MPFR_RNDN);
      mpfr_div (G, ReQ, t, MPFR_RNDN);
      mpfr_mul (t, tau, t, MPFR_RNDN);
      mpfr_div_2ui (t, t, 1, MPFR_RNDN);
      mpfr_cosh (t, t, MPFR_RNDN);
      mpfr_mul (G, G, t, MPFR_RNDN);
      mpfr_mul_2ui (G, G, 1, MPFR_RNDN);
      /* err: the last step, and the quadrature's estimate through the
         solve (taken as 2^10 times it) */
      mpfr_abs (d, d, MPFR_RNDU);
      mpfr_mul_2ui (t, qerr, 10, MPFR_RNDU);
      mpfr_add (err, d, t, MPFR_RNDU);
      mpfr_mul_2ui (err, err, 2, MPFR_RNDU);
    }
  mpfr_clears (c.lb, c.sb, (mpfr_ptr) 0);
  hp_ctx_clear (&c);
  mpfr_clears (b0, f0, f1, ReQ, Q0, Q1, qerr, d, t, (mpfr_ptr) 0);
  return st;
}

int
_adh_incl_hp_slopes (double *k, const mpfr_t beta, const mpfr_t tau,
                     const mpfr_t L, mpfr_prec_t p)
{
  mpfr_t f, ReQ, qerr;
  hp_ctx c;
  int st;
  mpfr_inits2 (p, f, ReQ, (mpfr_ptr) 0);
  mpfr_init2 (qerr, 53);
  hp_ctx_init (&c, tau, beta, p);
  mpfr_inits2 (p + ADH_QUAD_GUARD, c.lb, c.sb, (mpfr_ptr) 0);
  st = static_at (f, ReQ, qerr, &c, L, p, k);
  mpfr_clears (c.lb, c.sb, (mpfr_ptr) 0);
  hp_ctx_clear (&c);
  mpfr_clears (f, ReQ, qerr, (mpfr_ptr) 0);
  return st;
}
