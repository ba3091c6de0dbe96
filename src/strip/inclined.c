/* inclined.c -- the inclined load on (1.4): the two entering ends'
   Volterra equations solved by Chebyshev collocation in MPFR.

   The contact [-a', b(a')] grows with the time a' in [0, A]; each
   increment dP_2 is the stick flat punch on the current contact with
   dP = (L + i) dP_2 and the mu term in closed form, whose slope outside
   the contact is m (dv' + i du') = (1 - iL) dP_2 X(x) [1 + mu tau l -
   i mu (x - x_c)], X = (x - b)^p (x + a')^conj(p), p = -1/2 + i tau/2,
   continued with X < 0 left of -a', l = (a' + b)/2, x_c = (b - a')/2
   (docs/math.md, "The inclined load").  A point is stuck from the time
   it enters, so the slope condition holds at each entering end.  With
   a' = A s, b = A s beta(s), dP_2/da' = (m/R) a' V(s), eps = mu A, at
   each time t (s = t sigma, omega = 1 - sigma):
     (R) beta(t) = int_0^1 sigma V(s) Re{(1 - iL) (omega E)^p
                   (beta(t) + sigma)^conj(p) [1 + eps t tau sigma (1 +
                   beta(s))/2 - i eps t (beta(t) - sigma (beta(s) - 1)/2)]}
                   dsigma,
     (L)     -1 = int_0^1 sigma V(s) Re{-(1 - iL) (1 + sigma beta(s))^p
                   omega^conj(p) [1 + eps t tau sigma (1 + beta(s))/2 +
                   i eps t (1 + sigma (beta(s) - 1)/2)]} dsigma,
   E = (t beta(t) - s beta(s))/(t - s) = beta(t) + s (beta(t) -
   beta(s))/(t - s), computed from the Chebyshev divided differences (no
   cancellation).  G = P_2/(m A^2/(2R)) = 2 int_0^1 t V(t) dt and b/a =
   beta(1).  V and beta depend on t through eps t only and are analytic
   on [0, 1]: both are sums of N shifted Chebyshev polynomials, (R) and
   (L) are imposed at the N roots of T_N(2t - 1), and the sigma
   integrals are tanh-sinh sums with 1 - sigma exact.  At eps = 0 the
   solution is the half-plane's constant one, the start of Newton's
   method; the Jacobian is computed at 64 bits (and reused: chord steps)
   while the residual is made at the working precision.

   A general law P_1 = N(P_2) (inclined-law.c) changes one factor in
   each system.  In (R) and (L) the increment at s carries its own time's
   slope, (1 - i N'(P_2(s))) for (1 - iL), P_2(s) = S p(s) with p = 2
   int_0^s sigma V the Chebyshev antiderivative (degree N + 1, its two top
   terms by the recurrence at each node); the Jacobian gains the slope's
   change with V through p, N'' by a difference of the law at 64 bits.
   In the final state's resultant (L + i) Pi becomes N(P_2)/(2 S t^2) + i
   Pi, P_2 = 2 S t^2 Pi.  So the increments use N' alone and the final
   state N alone, and P_1 is each route's own: int N' dP_2 and N(P_2).

   The value is not a proof: inclined-api.c compares two collocations
   that differ in N, in the quadrature's step and in the precision. */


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
#include <string.h>
#include "strip/impl.h"

/* The Jacobian's precision and quadrature step: 1/10 keeps its
   quadrature error near 64 bits', so that each chord step at the working
   precision gains about 12 digits (1/6: 5, and twice the steps). */
#define JAC_PREC 64
#define JAC_STEPS 10
#define NEWTON_LIMIT 30
#define CHORD_LIMIT 40

/* The tanh-sinh rule on [0, 1]: sigma, omega = 1 - sigma, ln omega and
   the weight, for nodes k h, |k| <= K. */
typedef struct
{
  long M;
  mpfr_t *sg, *om, *lom, *rom, *wt;   /* rom = omega^-1/2 */
} rule;

static void
rule_clear (rule *r)
{
  for (long j = 0; j < r->M; j++)
    mpfr_clears (r->sg[j], r->om[j], r->lom[j], r->rom[j], r->wt[j],
                 (mpfr_ptr) 0);
  free (r->rom);
  free (r->sg);
  free (r->om);
  free (r->lom);
  free (r->wt);
  r->M = 0;
}

/* The rule for precision p with step 1/steps: the range where the
   integrands, O(omega^1/2) and O(sigma^2) at the ends, are above
   2^-(p + 16). */
static int
rule_make (rule *r, mpfr_prec_t p, double steps)
{
  double tmax = asinh (2 * ((double) p + 16) * ADH_LN2 / ADH_PI);
  long K = (long) ceil (tmax * steps);
  mpfr_t t, u, e;
  r->M = 2 * K + 1;
  r->sg = malloc ((size_t) r->M * sizeof *r->sg);
  r->om = malloc ((size_t) r->M * sizeof *r->om);
  r->lom = malloc ((size_t) r->M * sizeof *r->lom);
  r->wt = malloc ((size_t) r->M * sizeof *r->wt);
  r->rom = malloc ((size_t) r->M * sizeof *r->rom);
  if (!r->sg || !r->om || !r->lom || !r->wt || !r->rom)
    {
      free (r->sg), free (r->om), free (r->lom), free (r->wt), free (r->rom);
      r->M = 0;
      return ADH_ENOMEM;
    }
  mpfr_inits2 (p + 16, t, u, e, (mpfr_ptr) 0);
  for (long k = -K; k <= K; k++)
    {
      long j = k + K;
      mpfr_inits2 (p, r->sg[j], r->om[j], r->lom[j], r->rom[j], r->wt[j],
                   (mpfr_ptr) 0);
      mpfr_set_si (t, k, MPFR_RNDN);
      mpfr_div_d (t, t, steps, MPFR_RNDN);
      mpfr_sinh (u, t, MPFR_RNDN);
      mpfr_const_pi (e, MPFR_RNDN);
      mpfr_mul (u, u, e, MPFR_RNDN);            /* 2u = pi sh t */
      /* sigma = 1/(1 + e^-2u), omega = 1/(1 + e^2u) */
      mpfr_neg (e, u, MPFR_RNDN);
      mpfr_exp (e, e, MPFR_RNDN);
      mpfr_add_ui (e, e, 1, MPFR_RNDN);
      mpfr_ui_div (r->sg[j], 1, e, MPFR_RNDN);
      mpfr_exp (e, u, MPFR_RNDN);
      mpfr_add_ui (e, e, 1, MPFR_RNDN);
      mpfr_ui_div (r->om[j], 1, e, MPFR_RNDN);
      mpfr_log (r->lom[j], r->om[j], MPFR_RNDN);
      mpfr_rec_sqrt (r->rom[j], r->om[j], MPFR_RNDN);
      /* dsigma = pi ch t sigma omega dt */
      mpfr_cosh (e, t, MPFR_RNDN);
      mpfr_mul (e, e, r->sg[j], MPFR_RNDN);
      mpfr_mul (e, e, r->om[j], MPFR_RNDN);
      mpfr_const_pi (u, MPFR_RNDN);
      mpfr_mul (e, e, u, MPFR_RNDN);
      mpfr_div_d (r->wt[j], e, steps, MPFR_RNDN);
    }
  mpfr_clears (t, u, e, (mpfr_ptr) 0);
  return ADH_OK;
}

/* One collocation: the system, N, the points and T_k there, the rule,
   the unknowns x (nx of them) and the residuals F. */
typedef struct
{
  int sys;                     /* ADH_INCL_INCREMENTS or ADH_INCL_FINAL */
  long N, nx;
  mpfr_prec_t p;
  mpfr_t tau, L, eps;
  mpfr_t *ti, *Ti;             /* t_i, T_k(u_i) at Ti[i N + k] */
  mpfr_t *x, *F;
  rule r;
  mpfr_t *tab;                 /* T_k, [T_k], T_k' at node (i, j), or NULL */
  _adh_incl_law *law;          /* NULL: P_1 = L P_2 */
  mpfr_t S;                    /* the law's scale at p */
  mpfr_t *Pa, *Pc;             /* with a law: (1 + u) V and p(s), N + 2 each */
  int order2;                  /* the O((a/h)^2) model: e1, e2 */
  mpfr_t e1, e2;               /* beta_1 A^2, beta_2 A^2 */
  mpfr_t ab[6];                /* a = (1 - i tau)/2, E2 = a (a + 1)/2, E3 =
                                  E2 (a + 2)/3: re, im each */
} colloc;

/* The largest table of Chebyshev values kept (entries): N M 3N of them
   are reused by every residual, beyond they are made at each node. */
#define TAB_LIMIT 1500000L

#define O2_TEMPS 31

/* Scratch for one evaluation. */
typedef struct
{
  mpfr_t *Ts, *Dd, *Tp;        /* T_k(u), [T_k](u_i, u), T_k'(u) */
  mpfr_t *ts, *dd, *tp;        /* the node's: these, or c's table */
  mpfr_t s, u, Vs, bs, DD, E, bi, bsg, mag, ph, cs, sn, kr, ki, brr, bri,
    er, t1, t2, ax, fx, one, ell, lN, P2n, pv, lu, lt0, lt1, lh;
  double *Tsd, *Ddd, *Qd, *Td, *Tpd, *Tid;
  mpfr_t o[O2_TEMPS];          /* bracket2's */
} scratch;

#define SCR_FIELDS(c) c.s, c.u, c.Vs, c.bs, c.DD, c.E, c.bi, c.bsg, c.mag, \
    c.ph, c.cs, c.sn, c.kr, c.ki, c.brr, c.bri, c.er, c.t1, c.t2, c.ax, c.fx, \
    c.one, c.ell, c.lN, c.P2n, c.pv, c.lu, c.lt0, c.lt1, c.lh

static int
scratch_init (scratch *w, long N, mpfr_prec_t p)
{
  w->Ts = malloc ((size_t) N * sizeof *w->Ts);
  w->Dd = malloc ((size_t) N * sizeof *w->Dd);
  w->Tp = malloc ((size_t) N * sizeof *w->Tp);
  w->Tsd = malloc ((size_t) N * sizeof *w->Tsd);
  w->Ddd = malloc ((size_t) N * sizeof *w->Ddd);
  w->Qd = malloc ((size_t) (N + 1) * sizeof *w->Qd);
  w->Td = malloc ((size_t) (N + 2) * sizeof *w->Td);
  w->Tpd = malloc ((size_t) N * sizeof *w->Tpd);
  w->Tid = malloc ((size_t) N * sizeof *w->Tid);
  if (!w->Ts || !w->Dd || !w->Tp || !w->Tsd || !w->Ddd || !w->Qd || !w->Td
      || !w->Tpd || !w->Tid)
    {
      free (w->Ts), free (w->Dd), free (w->Tp), free (w->Tsd), free (w->Ddd);
      free (w->Qd), free (w->Td), free (w->Tpd), free (w->Tid);
      return ADH_ENOMEM;
    }
  for (long k = 0; k < N; k++)
    mpfr_inits2 (p, w->Ts[k], w->Dd[k], w->Tp[k], (mpfr_ptr) 0);
  mpfr_inits2 (p, SCR_FIELDS ((*w)), (mpfr_ptr) 0);
  for (int k = 0; k < O2_TEMPS; k++)
    mpfr_init2 (w->o[k], p);
  mpfr_set_ui (w->one, 1, MPFR_RNDN);
  return ADH_OK;
}

static void
scratch_clear (scratch *w, long N)
{
  for (long k = 0; k < N; k++)
    mpfr_clears (w->Ts[k], w->Dd[k], w->Tp[k], (mpfr_ptr) 0);
  mpfr_clears (SCR_FIELDS ((*w)), (mpfr_ptr) 0);
  for (int k = 0; k < O2_TEMPS; k++)
    mpfr_clear (w->o[k]);
  free (w->Ts), free (w->Dd), free (w->Tp), free (w->Tsd), free (w->Ddd);
  free (w->Qd), free (w->Td), free (w->Tpd), free (w->Tid);
}

/* T_k(u) and the divided differences [T_k](u_i, u) for k < N; with
   deriv also T_k'(u) (the same recurrence at u_i = u). */
static void
cheb_at (scratch *w, long N, const mpfr_t u, const mpfr_t ui, int deriv)
{
  mpfr_set_ui (w->Ts[0], 1, MPFR_RNDN);
  mpfr_set_ui (w->Dd[0], 0, MPFR_RNDN);
  if (N > 1)
    {
      mpfr_set (w->Ts[1], u, MPFR_RNDN);
      mpfr_set_ui (w->Dd[1], 1, MPFR_RNDN);
    }
  for (long k = 1; k + 1 < N; k++)
    {
      /* [T_k+1] = 2 (T_k(u) + u_i [T_k]) - [T_k-1] */
      mpfr_fma (w->Dd[k + 1], ui, w->Dd[k], w->Ts[k], MPFR_RNDN);
      mpfr_mul_2ui (w->Dd[k + 1], w->Dd[k + 1], 1, MPFR_RNDN);
      mpfr_sub (w->Dd[k + 1], w->Dd[k + 1], w->Dd[k - 1], MPFR_RNDN);
      mpfr_mul (w->Ts[k + 1], u, w->Ts[k], MPFR_RNDN);
      mpfr_mul_2ui (w->Ts[k + 1], w->Ts[k + 1], 1, MPFR_RNDN);
      mpfr_sub (w->Ts[k + 1], w->Ts[k + 1], w->Ts[k - 1], MPFR_RNDN);
    }
  if (!deriv)
    return;
  mpfr_set_ui (w->Tp[0], 0, MPFR_RNDN);
  if (N > 1)
    mpfr_set_ui (w->Tp[1], 1, MPFR_RNDN);
  for (long k = 1; k + 1 < N; k++)
    {
      mpfr_fma (w->Tp[k + 1], u, w->Tp[k], w->Ts[k], MPFR_RNDN);
      mpfr_mul_2ui (w->Tp[k + 1], w->Tp[k + 1], 1, MPFR_RNDN);
      mpfr_sub (w->Tp[k + 1], w->Tp[k + 1], w->Tp[k - 1], MPFR_RNDN);
    }
}

static void
colloc_clear (colloc *c)
{
  for (long i = 0; i < c->N; i++)
    mpfr_clear (c->ti[i]);
  for (long k = 0; k < c->N * c->N; k++)
    mpfr_clear (c->Ti[k]);
  for (long k = 0; k < c->nx; k++)
    mpfr_clears (c->x[k], c->F[k], (mpfr_ptr) 0);
  if (c->tab)
    for (long k = 0; k < 3 * c->N * c->N * c->r.M; k++)
      mpfr_clear (c->tab[k]);
  free (c->tab);
  free (c->ti), free (c->Ti), free (c->x), free (c->F);
  mpfr_clears (c->tau, c->L, c->eps, c->S, c->e1, c->e2, (mpfr_ptr) 0);
  for (int k = 0; k < 6; k++)
    mpfr_clear (c->ab[k]);
  if (c->Pa)
    for (long k = 0; k < c->N + 2; k++)
      mpfr_clears (c->Pa[k], c->Pc[k], (mpfr_ptr) 0);
  free (c->Pa), free (c->Pc);
  rule_clear (&c->r);
}

static int tab_make (colloc *c);
static void cmul (mpfr_t re, mpfr_t im, const mpfr_t a, const mpfr_t b,
                  const mpfr_t c, const mpfr_t d);

/* The O((a/h)^2) bracket's moments of t ~ Beta(a, 1 - a) that depend on
   tau alone (bracket2): a, E2 = a (a + 1)/2, E3 = E2 (a + 2)/3. */
static void
moments_of_tau (colloc *c, mpfr_prec_t p)
{
  mpfr_t *m = c->ab, t;
  for (int k = 0; k < 6; k++)
    mpfr_init2 (m[k], p);
  mpfr_init2 (t, p);
  mpfr_set_d (m[0], 0.5, MPFR_RNDN);
  mpfr_div_2ui (m[1], c->tau, 1, MPFR_RNDN);
  mpfr_neg (m[1], m[1], MPFR_RNDN);
  mpfr_add_ui (t, m[0], 1, MPFR_RNDN);
  cmul (m[2], m[3], m[0], m[1], t, m[1]);
  mpfr_div_2ui (m[2], m[2], 1, MPFR_RNDN);
  mpfr_div_2ui (m[3], m[3], 1, MPFR_RNDN);
  mpfr_add_ui (t, m[0], 2, MPFR_RNDN);
  cmul (m[4], m[5], m[2], m[3], t, m[1]);
  mpfr_div_ui (m[4], m[4], 3, MPFR_RNDN);
  mpfr_div_ui (m[5], m[5], 3, MPFR_RNDN);
  mpfr_clear (t);
}

/* The points t_i = (1 + cos((2i + 1) pi/(2N)))/2, T_k(2 t_i - 1), the
   rule of step 1/steps, all at p. */
static int
colloc_init (colloc *c, int sys, long N, mpfr_prec_t p, double steps,
             const mpfr_t tau, const mpfr_t L, const mpfr_t eps,
             _adh_incl_law *law, const mpfr_t *eb)
{
  mpfr_t u, pi;
  c->sys = sys;
  c->law = law;
  c->Pa = c->Pc = NULL;
  c->N = N;
  c->nx = sys == ADH_INCL_FINAL ? 4 * N : 2 * N;
  c->p = p;
  c->ti = malloc ((size_t) N * sizeof *c->ti);
  c->Ti = malloc ((size_t) (N * N) * sizeof *c->Ti);
  c->x = malloc ((size_t) c->nx * sizeof *c->x);
  c->F = malloc ((size_t) c->nx * sizeof *c->F);
  if (!c->ti || !c->Ti || !c->x || !c->F
      || rule_make (&c->r, p, steps) != ADH_OK)
    {
      free (c->ti), free (c->Ti), free (c->x), free (c->F);
      return ADH_ENOMEM;
    }
  if (law)
    {
      c->Pa = malloc ((size_t) (N + 2) * sizeof *c->Pa);
      c->Pc = malloc ((size_t) (N + 2) * sizeof *c->Pc);
      if (!c->Pa || !c->Pc)
        {
          free (c->Pa), free (c->Pc);
          free (c->ti), free (c->Ti), free (c->x), free (c->F);
          rule_clear (&c->r);
          return ADH_ENOMEM;
        }
      for (long k = 0; k < N + 2; k++)
        mpfr_inits2 (p, c->Pa[k], c->Pc[k], (mpfr_ptr) 0);
    }
  mpfr_inits2 (p, c->tau, c->L, c->eps, c->S, c->e1, c->e2, (mpfr_ptr) 0);
  c->order2 = eb != NULL;
  if (eb)
    mpfr_set (c->e1, eb[0], MPFR_RNDN), mpfr_set (c->e2, eb[1], MPFR_RNDN);
  if (law)
    mpfr_set (c->S, law->S, MPFR_RNDN);
  mpfr_set (c->tau, tau, MPFR_RNDN);
  mpfr_set (c->L, L, MPFR_RNDN);
  mpfr_set (c->eps, eps, MPFR_RNDN);
  moments_of_tau (c, p);
  mpfr_inits2 (p + 16, u, pi, (mpfr_ptr) 0);
  mpfr_const_pi (pi, MPFR_RNDN);
  for (long k = 0; k < c->nx; k++)
    mpfr_inits2 (p, c->x[k], c->F[k], (mpfr_ptr) 0);
  for (long i = 0; i < N; i++)
    {
      mpfr_t *T = c->Ti + i * N;
      mpfr_mul_ui (u, pi, (unsigned long) (2 * i + 1), MPFR_RNDN);
      mpfr_div_ui (u, u, (unsigned long) (2 * N), MPFR_RNDN);
      mpfr_cos (u, u, MPFR_RNDN);
      mpfr_init2 (c->ti[i], p);
      mpfr_add_ui (c->ti[i], u, 1, MPFR_RNDN);
      mpfr_div_2ui (c->ti[i], c->ti[i], 1, MPFR_RNDN);
      for (long k = 0; k < N; k++)
        mpfr_init2 (T[k], p);
      mpfr_set_ui (T[0], 1, MPFR_RNDN);
      if (N > 1)
        mpfr_set (T[1], u, MPFR_RNDN);
      for (long k = 1; k + 1 < N; k++)
        {
          mpfr_mul (T[k + 1], u, T[k], MPFR_RNDN);
          mpfr_mul_2ui (T[k + 1], T[k + 1], 1, MPFR_RNDN);
          mpfr_sub (T[k + 1], T[k + 1], T[k - 1], MPFR_RNDN);
        }
    }
  mpfr_clears (u, pi, (mpfr_ptr) 0);
  return tab_make (c);
}

/* The node's values: s = t_i sigma_j, u = 2s - 1, and T_k(u), [T_k](u_i,
   u), T_k'(u) into w (made, or pointed at in c's table). */
static void
node_at (scratch *w, const colloc *c, long i, long j, int deriv)
{
  long N = c->N;
  mpfr_mul (w->s, c->ti[i], c->r.sg[j], MPFR_RNDN);
  if (c->tab)
    {
      w->ts = c->tab + (i * c->r.M + j) * 3 * N;
      w->dd = w->ts + N;
      w->tp = w->dd + N;
      return;
    }
  mpfr_mul_2ui (w->u, w->s, 1, MPFR_RNDN);
  mpfr_sub_ui (w->u, w->u, 1, MPFR_RNDN);
  mpfr_mul_2ui (w->ax, c->ti[i], 1, MPFR_RNDN);
  mpfr_sub_ui (w->ax, w->ax, 1, MPFR_RNDN);
  cheb_at (w, N, w->u, w->ax, deriv);
  w->ts = w->Ts, w->dd = w->Dd, w->tp = w->Tp;
}

/* The table of c (NULL beyond TAB_LIMIT entries or out of memory: the
   values are then made at each node). */
static int
tab_make (colloc *c)
{
  long N = c->N, M = c->r.M, n = 3 * N * N * M;
  scratch w;
  c->tab = NULL;
  if (n > TAB_LIMIT || scratch_init (&w, N, c->p) != ADH_OK)
    return ADH_OK;
  if ((c->tab = malloc ((size_t) n * sizeof *c->tab)) == NULL)
    {
      scratch_clear (&w, N);
      return ADH_OK;
    }
  for (long i = 0; i < N; i++)
    for (long j = 0; j < M; j++)
      {
        mpfr_t *t = c->tab + (i * M + j) * 3 * N;
        c->tab = NULL;                 /* node_at makes them */
        node_at (&w, c, i, j, 1);
        c->tab = t - (i * M + j) * 3 * N;
        for (long k = 0; k < N; k++)
          {
            mpfr_init2 (t[k], c->p), mpfr_set (t[k], w.Ts[k], MPFR_RNDN);
            mpfr_init2 (t[N + k], c->p), mpfr_set (t[N + k], w.Dd[k], MPFR_RNDN);
            mpfr_init2 (t[2 * N + k], c->p),
              mpfr_set (t[2 * N + k], w.Tp[k], MPFR_RNDN);
          }
      }
  scratch_clear (&w, N);
  return ADH_OK;
}

/* rop = sum_k c[k] T[k], k < N. */
static void
dot (mpfr_t rop, mpfr_t *c, mpfr_t *T, long N, mpfr_t tmp)
{
  mpfr_set_zero (rop, 1);
  for (long k = 0; k < N; k++)
    {
      mpfr_mul (tmp, c[k], T[k], MPFR_RNDN);
      mpfr_add (rop, rop, tmp, MPFR_RNDN);
    }
}

/* (kr, ki) = sign (1 - i ell) mag e^(i ph) and the real part of its
   product with (brr + i bri) into re (w->cs, w->sn hold cos, sin ph);
   ell = L, or the law's N' at the increment's own time. */
static void
kernel (scratch *w, int sign, mpfr_t re)
{
  mpfr_sin_cos (w->sn, w->cs, w->ph, MPFR_RNDN);
  mpfr_fma (w->kr, w->ell, w->sn, w->cs, MPFR_RNDN);
  mpfr_fms (w->ki, w->ell, w->cs, w->sn, MPFR_RNDN);
  mpfr_neg (w->ki, w->ki, MPFR_RNDN);
  mpfr_mul (w->kr, w->kr, w->mag, MPFR_RNDN);
  mpfr_mul (w->ki, w->ki, w->mag, MPFR_RNDN);
  if (sign < 0)
    {
      mpfr_neg (w->kr, w->kr, MPFR_RNDN);
      mpfr_neg (w->ki, w->ki, MPFR_RNDN);
    }
  mpfr_mul (re, w->kr, w->brr, MPFR_RNDN);
  mpfr_mul (w->t1, w->ki, w->bri, MPFR_RNDN);
  mpfr_sub (re, re, w->t1, MPFR_RNDN);
}

/* Im of the same product. */
static double
kernel_im (const scratch *w)
{
  return mpfr_get_d (w->kr, MPFR_RNDN) * mpfr_get_d (w->bri, MPFR_RNDN)
    + mpfr_get_d (w->ki, MPFR_RNDN) * mpfr_get_d (w->brr, MPFR_RNDN);
}

/* d/d ell of the same real part, Re(-i Z) = Im Z for Z the product
   without its (1 - i ell), in double. */
static double
kernel_imz (const scratch *w, int sign)
{
  double m = mpfr_get_d (w->mag, MPFR_RNDN);
  return sign * m * (mpfr_get_d (w->sn, MPFR_RNDN)
                     * mpfr_get_d (w->brr, MPFR_RNDN)
                     + mpfr_get_d (w->cs, MPFR_RNDN)
                     * mpfr_get_d (w->bri, MPFR_RNDN));
}

/* ---------------------------------------------------------------- */
/* A general law: the load p(s) = 2 int_0^s sigma V = P_2(A s)/S at
   each node, where the law is called.                               */

/* c->Pc = the Chebyshev coefficients of p (degree N + 1, in u = 2s - 1)
   from V's: p = (1/2) int_-1^u (1 + u) V, with (1 + u) T_k = T_k +
   (T_k+1 + T_|k-1|)/2 and int T_k = T_k+1/(2(k+1)) - T_k-1/(2(k-1)),
   the constant making p(-1) = 0.  *p1 = p(1) = G in double. */
static void
load_coefs (colloc *c, double *p1)
{
  long N = c->N;
  mpfr_t *a = c->Pa, *b = c->Pc, *V = c->x;
  for (long k = 0; k < N + 2; k++)
    mpfr_set_zero (a[k], 1);
  for (long k = 0; k < N; k++)
    {
      mpfr_add (a[k], a[k], V[k], MPFR_RNDN);
      mpfr_div_2ui (b[0], V[k], 1, MPFR_RNDN);
      mpfr_add (a[k + 1], a[k + 1], b[0], MPFR_RNDN);
      mpfr_add (a[k ? k - 1 : 1], a[k ? k - 1 : 1], b[0], MPFR_RNDN);
    }
  /* b_1 = a_0 - a_2/2, b_k = (a_k-1 - a_k+1)/(2k), a_N+1 = 0 */
  mpfr_div_2ui (b[1], a[2], 1, MPFR_RNDN);
  mpfr_sub (b[1], a[0], b[1], MPFR_RNDN);
  for (long k = 2; k < N + 2; k++)
    {
      mpfr_sub (b[k], a[k - 1], a[k + 1 < N + 2 ? k + 1 : N + 1], MPFR_RNDN);
      mpfr_div_ui (b[k], b[k], (unsigned long) (2 * k), MPFR_RNDN);
    }
  mpfr_set_zero (b[0], 1);
  for (long k = 1; k < N + 2; k++)
    if (k % 2)
      mpfr_add (b[0], b[0], b[k], MPFR_RNDN);
    else
      mpfr_sub (b[0], b[0], b[k], MPFR_RNDN);
  for (long k = 0; k < N + 2; k++)
    mpfr_div_2ui (b[k], b[k], 1, MPFR_RNDN);
  *p1 = 0;
  for (long k = 0; k < N + 2; k++)
    *p1 += mpfr_get_d (b[k], MPFR_RNDN);
}

/* w->pv = p(s) at the node (w->s, and T_k(u) for k < N in w->ts): the
   two top terms by the recurrence. */
static void
load_at (scratch *w, const colloc *c)
{
  long N = c->N;
  mpfr_mul_2ui (w->lu, w->s, 1, MPFR_RNDN);
  mpfr_sub_ui (w->lu, w->lu, 1, MPFR_RNDN);
  dot (w->pv, c->Pc, w->ts, N, w->lh);
  /* lt0 = T_N, lt1 = T_N+1 */
  if (N == 1)
    mpfr_set (w->lt0, w->lu, MPFR_RNDN);
  else
    {
      mpfr_mul (w->lt0, w->lu, w->ts[N - 1], MPFR_RNDN);
      mpfr_mul_2ui (w->lt0, w->lt0, 1, MPFR_RNDN);
      mpfr_sub (w->lt0, w->lt0, w->ts[N - 2], MPFR_RNDN);
    }
  mpfr_mul (w->lt1, w->lu, w->lt0, MPFR_RNDN);
  mpfr_mul_2ui (w->lt1, w->lt1, 1, MPFR_RNDN);
  mpfr_sub (w->lt1, w->lt1, w->ts[N - 1], MPFR_RNDN);
  mpfr_fma (w->pv, c->Pc[N], w->lt0, w->pv, MPFR_RNDN);
  mpfr_fma (w->pv, c->Pc[N + 1], w->lt1, w->pv, MPFR_RNDN);
}

/* The law at P_2 = S x: w->lN, w->ell = N, N'; with track, the largest
   |N'| of the path kept. */
static int
law_node (scratch *w, colloc *c, const mpfr_t x, int track)
{
  _adh_incl_law *l = c->law;
  int st;
  mpfr_mul (w->P2n, c->S, x, MPFR_RNDN);
  if ((st = _adh_incl_law_at (w->lN, w->ell, w->P2n, l)) != ADH_OK)
    return st;
  if (track)
    {
      double d = fabs (mpfr_get_d (w->ell, MPFR_RNDN));
      if (d >= l->worst)
        {
          l->worst = d;
          mpfr_set (l->at, w->P2n, MPFR_RNDN);
          /* at the law's precision, which judges its rounding */
          mpfr_set_prec (l->wdN, mpfr_get_prec (w->ell));
          mpfr_abs (l->wdN, w->ell, MPFR_RNDN);
        }
    }
  return ADH_OK;
}

/* Q[k] = d p(s)/dV_k = (1/2) int_-1^u (1 + u) T_k for k < N, in double,
   from A_j = int_-1^u T_j (T up to N + 1 in w->Td). */
static void
load_basis_d (scratch *w, long N, double u)
{
  double *T = w->Td, *Q = w->Qd, A[3];
  T[0] = 1, T[1] = u;
  for (long k = 2; k < N + 2; k++)
    T[k] = 2 * u * T[k - 1] - T[k - 2];
#define A_OF(j) ((j) == 0 ? u + 1 : (j) == 1 ? (T[2] - 1) / 4 \
                 : (T[(j) + 1] / ((j) + 1) - T[(j) - 1] / ((j) - 1)) / 2 \
                 - ((j) % 2 ? 1.0 : -1.0) * (1.0 / ((j) + 1) - 1.0 / ((j) - 1)) / 2)
  for (long k = 0; k < N; k++)
    {
      A[0] = A_OF (k), A[1] = A_OF (k + 1), A[2] = A_OF (k ? k - 1 : 1);
      Q[k] = (A[0] + (A[1] + A[2]) / 2) / 2;
    }
#undef A_OF
}

/* The Jacobian's share of node (i, j), in double: rows R and L of J
   (2N columns each). */
typedef struct
{
  double f, fw, reR, imR, krR, kiR, E, bsg, reL, imL, krL, kiL, g, sg, s,
    et, tau, aT;
  /* the bracket's derivatives: at (R) in beta(s) and in beta_i, at (L) in
     beta(s), complex (re, im) */
  double dR[2], dRi[2], dL[2];
} jac_node;

static void
jac_add (double *rowR, double *rowL, jac_node *n, const scratch *w, long N)
{
  double pE = -(n->reR + n->tau * n->imR) / (2 * n->E);
  double pb = -(n->reR - n->tau * n->imR) / (2 * n->bsg);
  double aD = n->f * pE * 2 * n->s;
  double aS = n->f * (n->krR * n->dR[0] - n->kiR * n->dR[1]);
  double bS = n->f * (-n->sg * (n->reL + n->tau * n->imL) / (2 * n->g)
                      + n->krL * n->dL[0] - n->kiL * n->dL[1]);
  n->aT += n->f * (pE + pb + n->krR * n->dRi[0] - n->kiR * n->dRi[1]);
  for (long k = 0; k < N; k++)
    {
      double T = w->Tsd[k];
      rowR[k] += n->fw * n->reR * T;
      rowL[k] += n->fw * n->reL * T;
      rowR[N + k] += aD * w->Ddd[k] + aS * T;
      rowL[N + k] += bS * T;
    }
}

/* The O((a/h)^2) model's bracket (docs/math.md, "The inclined load"):
   the increment on [-s, s beta(s)] is W p with p quadratic,
     p/((T/pi) dP) = p0 + p1 x + p2 x^2,  dP = (ell + i) dP_2,
     p2 = -i dD/dP, dD = (e2 - i e1 ell) dP_2,
     p1 = -i (eps + dC/dP) - p2 m1,  p0 = 1 - p1 m1 - p2 m2,
   m_k the moments of W/int W (x = -s + (s + b) t, t ~ Beta(a, 1 - a),
   a = (1 - i tau)/2), and dC = -e2 dM_2 + i e1 dM_1 from the
   increment's own moment dM = dP [m1 + p1 v + p2 (m3 - m1 m2)], v = m2 -
   m1^2: a real 2 x 2 system.  p0, p1, p2 depend on the increment's time
   s alone, so one node's two ends share them (bracket2_at).  At e1 = e2
   = 0 the bracket is (1.4)'s, 1 + eps tau l - i eps (u - x_c). */
/* bracket2's complex values at o[2k], o[2k + 1] */
enum
{
  O2_M1 = 0, O2_M2 = 2, O2_M3 = 4, O2_V = 6, O2_W3 = 8, O2_P2 = 10,
  O2_Z = 12, O2_DC = 14, O2_P1 = 16, O2_P0 = 18, O2_T = 20, O2_T2 = 22,
  O2_LS = 24, O2_S2 = 25, O2_X1 = 26, O2_X2 = 27, O2_DE = 28, O2_Q = 29,
  O2_BS = 30                   /* bracket2_d keeps beta(s) here */
};

static void
bracket2 (scratch *w, const colloc *c)
{
  mpfr_t *o = w->o;
  mpfr_srcptr sv = w->s, ell = w->ell;
  /* a, E2, E3: the collocation's (tau alone) */
  const mpfr_t *A = c->ab, *E2 = c->ab + 2, *E3 = c->ab + 4;
  /* LS = s (1 + beta(s)), the contact's length */
  mpfr_add_ui (o[O2_LS], w->bs, 1, MPFR_RNDN);
  mpfr_mul (o[O2_LS], o[O2_LS], sv, MPFR_RNDN);
  /* m1 = -s + LS a */
  mpfr_mul (o[O2_M1], o[O2_LS], A[0], MPFR_RNDN);
  mpfr_sub (o[O2_M1], o[O2_M1], sv, MPFR_RNDN);
  mpfr_mul (o[O2_M1 + 1], o[O2_LS], A[1], MPFR_RNDN);
  /* m2 = s^2 - 2 s LS a + LS^2 E2 */
  mpfr_mul (o[O2_S2], o[O2_LS], o[O2_LS], MPFR_RNDN);             /* LS^2 */
  mpfr_mul (o[O2_X1], sv, o[O2_LS], MPFR_RNDN);                /* s LS */
  mpfr_mul (o[O2_M2], o[O2_S2], E2[0], MPFR_RNDN);
  mpfr_mul (o[O2_T], o[O2_X1], A[0], MPFR_RNDN);
  mpfr_mul_2ui (o[O2_T], o[O2_T], 1, MPFR_RNDN);
  mpfr_sub (o[O2_M2], o[O2_M2], o[O2_T], MPFR_RNDN);
  mpfr_sqr (o[O2_T], sv, MPFR_RNDN);
  mpfr_add (o[O2_M2], o[O2_M2], o[O2_T], MPFR_RNDN);
  mpfr_mul (o[O2_M2 + 1], o[O2_S2], E2[1], MPFR_RNDN);
  mpfr_mul (o[O2_T], o[O2_X1], A[1], MPFR_RNDN);
  mpfr_mul_2ui (o[O2_T], o[O2_T], 1, MPFR_RNDN);
  mpfr_sub (o[O2_M2 + 1], o[O2_M2 + 1], o[O2_T], MPFR_RNDN);
  /* m3 = -s^3 + 3 s^2 LS a - 3 s LS^2 E2 + LS^3 E3 */
  mpfr_mul (o[O2_X2], o[O2_S2], o[O2_LS], MPFR_RNDN);             /* LS^3 */
  for (int k = 0; k < 2; k++)
    {
      mpfr_mul (o[O2_M3 + k], o[O2_X2], E3[k], MPFR_RNDN);
      mpfr_mul (o[O2_T], o[O2_X1], o[O2_LS], MPFR_RNDN);           /* s LS^2 */
      mpfr_mul (o[O2_T], o[O2_T], E2[k], MPFR_RNDN);
      mpfr_mul_ui (o[O2_T], o[O2_T], 3, MPFR_RNDN);
      mpfr_sub (o[O2_M3 + k], o[O2_M3 + k], o[O2_T], MPFR_RNDN);
      mpfr_mul (o[O2_T], o[O2_X1], sv, MPFR_RNDN);              /* s^2 LS */
      mpfr_mul (o[O2_T], o[O2_T], A[k], MPFR_RNDN);
      mpfr_mul_ui (o[O2_T], o[O2_T], 3, MPFR_RNDN);
      mpfr_add (o[O2_M3 + k], o[O2_M3 + k], o[O2_T], MPFR_RNDN);
    }
  mpfr_sqr (o[O2_T], sv, MPFR_RNDN);
  mpfr_mul (o[O2_T], o[O2_T], sv, MPFR_RNDN);
  mpfr_sub (o[O2_M3], o[O2_M3], o[O2_T], MPFR_RNDN);
  /* v = m2 - m1^2, W3 = m3 - m1 m2 */
  cmul (o[O2_T], o[O2_T + 1], o[O2_M1], o[O2_M1 + 1], o[O2_M1], o[O2_M1 + 1]);
  mpfr_sub (o[O2_V], o[O2_M2], o[O2_T], MPFR_RNDN);
  mpfr_sub (o[O2_V + 1], o[O2_M2 + 1], o[O2_T + 1], MPFR_RNDN);
  cmul (o[O2_T], o[O2_T + 1], o[O2_M1], o[O2_M1 + 1], o[O2_M2], o[O2_M2 + 1]);
  mpfr_sub (o[O2_W3], o[O2_M3], o[O2_T], MPFR_RNDN);
  mpfr_sub (o[O2_W3 + 1], o[O2_M3 + 1], o[O2_T + 1], MPFR_RNDN);
  /* p2 = (-e1 ell^2 - e2 + i (e1 - e2) ell)/(ell^2 + 1) */
  mpfr_sqr (o[O2_DE], ell, MPFR_RNDN);
  mpfr_add_ui (o[O2_DE], o[O2_DE], 1, MPFR_RNDN);              /* |dP|^2 */
  mpfr_sqr (o[O2_T], ell, MPFR_RNDN);
  mpfr_mul (o[O2_P2], o[O2_T], c->e1, MPFR_RNDN);
  mpfr_add (o[O2_P2], o[O2_P2], c->e2, MPFR_RNDN);
  mpfr_neg (o[O2_P2], o[O2_P2], MPFR_RNDN);
  mpfr_sub (o[O2_P2 + 1], c->e1, c->e2, MPFR_RNDN);
  mpfr_mul (o[O2_P2 + 1], o[O2_P2 + 1], ell, MPFR_RNDN);
  mpfr_div (o[O2_P2], o[O2_P2], o[O2_DE], MPFR_RNDN);
  mpfr_div (o[O2_P2 + 1], o[O2_P2 + 1], o[O2_DE], MPFR_RNDN);
  /* z0 = dP [m1 + (-i eps - p2 m1) v + p2 W3] into Z */
  cmul (o[O2_T], o[O2_T + 1], o[O2_P2], o[O2_P2 + 1], o[O2_M1], o[O2_M1 + 1]);
  mpfr_neg (o[O2_T], o[O2_T], MPFR_RNDN);
  mpfr_add (o[O2_T + 1], c->eps, o[O2_T + 1], MPFR_RNDN);
  /* -i eps - p2 m1 */
  mpfr_neg (o[O2_T + 1], o[O2_T + 1], MPFR_RNDN);
  cmul (o[O2_T2], o[O2_T2 + 1], o[O2_T], o[O2_T + 1], o[O2_V], o[O2_V + 1]);
  cmul (o[O2_T], o[O2_T + 1], o[O2_P2], o[O2_P2 + 1], o[O2_W3], o[O2_W3 + 1]);
  mpfr_add (o[O2_T], o[O2_T], o[O2_T2], MPFR_RNDN);
  mpfr_add (o[O2_T + 1], o[O2_T + 1], o[O2_T2 + 1], MPFR_RNDN);
  mpfr_add (o[O2_T], o[O2_T], o[O2_M1], MPFR_RNDN);
  mpfr_add (o[O2_T + 1], o[O2_T + 1], o[O2_M1 + 1], MPFR_RNDN);
  cmul (o[O2_Z], o[O2_Z + 1], ell, w->one, o[O2_T], o[O2_T + 1]);
  /* (1 - v_r e1) z_r + v_i e2 z_i = z0_r, -v_i e1 z_r + (1 - v_r e2) z_i
     = z0_i, by Cramer's rule */
  {
    mpfr_t *a11 = &o[O2_T], *a12 = &o[O2_T + 1];
    mpfr_t *a21 = &o[O2_T2], *a22 = &o[O2_T2 + 1];
    mpfr_mul (*a11, o[O2_V], c->e1, MPFR_RNDN);
    mpfr_ui_sub (*a11, 1, *a11, MPFR_RNDN);
    mpfr_mul (*a12, o[O2_V + 1], c->e2, MPFR_RNDN);
    mpfr_mul (*a21, o[O2_V + 1], c->e1, MPFR_RNDN);
    mpfr_neg (*a21, *a21, MPFR_RNDN);
    mpfr_mul (*a22, o[O2_V], c->e2, MPFR_RNDN);
    mpfr_ui_sub (*a22, 1, *a22, MPFR_RNDN);
    mpfr_mul (o[O2_Q], *a11, *a22, MPFR_RNDN);
    mpfr_mul (o[O2_X1], *a12, *a21, MPFR_RNDN);
    mpfr_sub (o[O2_Q], o[O2_Q], o[O2_X1], MPFR_RNDN);              /* det */
    mpfr_mul (o[O2_X1], o[O2_Z], *a22, MPFR_RNDN);
    mpfr_mul (o[O2_X2], o[O2_Z + 1], *a12, MPFR_RNDN);
    /* z_r det */
    mpfr_sub (o[O2_X1], o[O2_X1], o[O2_X2], MPFR_RNDN);
    mpfr_mul (o[O2_X2], o[O2_Z + 1], *a11, MPFR_RNDN);
    mpfr_mul (o[O2_S2], o[O2_Z], *a21, MPFR_RNDN);
    /* z_i det */
    mpfr_sub (o[O2_X2], o[O2_X2], o[O2_S2], MPFR_RNDN);
    mpfr_div (o[O2_Z], o[O2_X1], o[O2_Q], MPFR_RNDN);
    mpfr_div (o[O2_Z + 1], o[O2_X2], o[O2_Q], MPFR_RNDN);
  }
  /* dC = -e2 z_i + i e1 z_r; dC/dP = dC (ell - i)/(ell^2 + 1) */
  mpfr_mul (o[O2_DC], c->e2, o[O2_Z + 1], MPFR_RNDN);
  mpfr_neg (o[O2_DC], o[O2_DC], MPFR_RNDN);
  mpfr_mul (o[O2_DC + 1], c->e1, o[O2_Z], MPFR_RNDN);
  mpfr_neg (o[O2_X1], w->one, MPFR_RNDN);
  cmul (o[O2_T], o[O2_T + 1], o[O2_DC], o[O2_DC + 1], ell, o[O2_X1]);
  mpfr_div (o[O2_T], o[O2_T], o[O2_DE], MPFR_RNDN);
  mpfr_div (o[O2_T + 1], o[O2_T + 1], o[O2_DE], MPFR_RNDN);
  /* p1 = -i (eps + dC/dP) - p2 m1 = (Im dC/dP) - i (eps + Re dC/dP) - p2 m1 */
  cmul (o[O2_T2], o[O2_T2 + 1], o[O2_P2], o[O2_P2 + 1],
        o[O2_M1], o[O2_M1 + 1]);
  mpfr_sub (o[O2_P1], o[O2_T + 1], o[O2_T2], MPFR_RNDN);
  mpfr_add (o[O2_P1 + 1], c->eps, o[O2_T], MPFR_RNDN);
  mpfr_neg (o[O2_P1 + 1], o[O2_P1 + 1], MPFR_RNDN);
  mpfr_sub (o[O2_P1 + 1], o[O2_P1 + 1], o[O2_T2 + 1], MPFR_RNDN);
  /* p0 = 1 - p1 m1 - p2 m2 */
  cmul (o[O2_T], o[O2_T + 1], o[O2_P1], o[O2_P1 + 1], o[O2_M1], o[O2_M1 + 1]);
  cmul (o[O2_T2], o[O2_T2 + 1], o[O2_P2], o[O2_P2 + 1],
        o[O2_M2], o[O2_M2 + 1]);
  mpfr_ui_sub (o[O2_P0], 1, o[O2_T], MPFR_RNDN);
  mpfr_sub (o[O2_P0], o[O2_P0], o[O2_T2], MPFR_RNDN);
  mpfr_neg (o[O2_P0 + 1], o[O2_T + 1], MPFR_RNDN);
  mpfr_sub (o[O2_P0 + 1], o[O2_P0 + 1], o[O2_T2 + 1], MPFR_RNDN);
}

/* bracket2's p0 + u (p1 + u p2) at the end u into brr + i bri. */
static void
bracket2_at (scratch *w, mpfr_srcptr u)
{
  mpfr_t *o = w->o;
  for (int k = 0; k < 2; k++)
    {
      mpfr_fma (o[O2_T + k], u, o[O2_P2 + k], o[O2_P1 + k], MPFR_RNDN);
      mpfr_fma (k ? w->bri : w->brr, u, o[O2_T + k], o[O2_P0 + k], MPFR_RNDN);
    }
}

/* bracket2 with its derivatives for the Jacobian into n: in beta(s) by
   a difference of two brackets (beta(s) enters through the contact's
   length alone; a step of 2^-26 is far above 64 bits' noise, its error
   far below the chord steps' needs), in beta_i exactly, u = t beta_i at
   (R) and -t at (L). */
static void
bracket2_d (scratch *w, const colloc *c, jac_node *n, double t, double u)
{
  const int P[3] = { O2_P0, O2_P1, O2_P2 };
  double p[6], q[6], d[6], h = ldexp (1.0, -26);
  mpfr_t *o = w->o;
  mpfr_set (o[O2_BS], w->bs, MPFR_RNDN);
  mpfr_add_d (w->bs, w->bs, h, MPFR_RNDN);
  bracket2 (w, c);
  for (int k = 0; k < 3; k++)
    q[2 * k] = mpfr_get_d (o[P[k]], MPFR_RNDN),
      q[2 * k + 1] = mpfr_get_d (o[P[k] + 1], MPFR_RNDN);
  mpfr_set (w->bs, o[O2_BS], MPFR_RNDN);
  bracket2 (w, c);
  for (int k = 0; k < 3; k++)
    p[2 * k] = mpfr_get_d (o[P[k]], MPFR_RNDN),
      p[2 * k + 1] = mpfr_get_d (o[P[k] + 1], MPFR_RNDN);
  for (int k = 0; k < 6; k++)
    d[k] = (q[k] - p[k]) / h;
  for (int k = 0; k < 2; k++)
    {
      /* dp0 + u dp1 + u^2 dp2; t (p1 + 2 u p2); dp0 - t dp1 + t^2 dp2 */
      n->dR[k] = d[k] + u * (d[2 + k] + u * d[4 + k]);
      n->dRi[k] = t * (p[2 + k] + 2 * u * p[4 + k]);
      n->dL[k] = d[k] - t * (d[2 + k] - t * d[4 + k]);
    }
}

int
_adh_incl_bracket2 (double *p, double s, double bs, double tau, double L,
                    double eps, double e1, double e2)
{
  colloc c;
  scratch w;
  if (scratch_init (&w, 1, JAC_PREC) != ADH_OK)
    return ADH_ENOMEM;
  mpfr_inits2 (JAC_PREC, c.tau, c.eps, c.e1, c.e2, (mpfr_ptr) 0);
  mpfr_set_d (c.tau, tau, MPFR_RNDN);
  mpfr_set_d (c.eps, eps, MPFR_RNDN);
  mpfr_set_d (c.e1, e1, MPFR_RNDN);
  mpfr_set_d (c.e2, e2, MPFR_RNDN);
  moments_of_tau (&c, JAC_PREC);
  mpfr_set_d (w.s, s, MPFR_RNDN);
  mpfr_set_d (w.bs, bs, MPFR_RNDN);
  mpfr_set_d (w.ell, L, MPFR_RNDN);
  bracket2 (&w, &c);
  for (int k = 0; k < 2; k++)
    {
      p[k] = mpfr_get_d (w.o[O2_P0 + k], MPFR_RNDN);
      p[2 + k] = mpfr_get_d (w.o[O2_P1 + k], MPFR_RNDN);
      p[4 + k] = mpfr_get_d (w.o[O2_P2 + k], MPFR_RNDN);
    }
  for (int k = 0; k < 6; k++)
    mpfr_clear (c.ab[k]);
  mpfr_clears (c.tau, c.eps, c.e1, c.e2, (mpfr_ptr) 0);
  scratch_clear (&w, 1);
  return ADH_OK;
}

/* F = the residuals of (R) (rows 0..N-1) and (L) (rows N..2N-1) at c->x;
   J (2N x 2N, row-major, may be NULL) their Jacobian in double. */
static int
eval_increments (colloc *c, double *J)
{
  long N = c->N, n2 = 2 * N;
  mpfr_t *V = c->x, *B = c->x + N;
  scratch w;
  double p1 = 0;
  int st = scratch_init (&w, N, c->p);
  if (st != ADH_OK)
    return st;
  if (J)
    memset (J, 0, (size_t) (n2 * n2) * sizeof *J);
  mpfr_set (w.ell, c->L, MPFR_RNDN);
  if (c->law)
    {
      load_coefs (c, &p1);
      c->law->worst = 0;
    }
  for (long i = 0; i < N; i++)
    {
      mpfr_t *Ti = c->Ti + i * N, accR, accL, et;
      double nd = 0, imzR = 0;
      jac_node jn;
      double *rowR = J ? J + i * n2 : NULL, *rowL = J ? J + (N + i) * n2 : NULL;
      mpfr_inits2 (c->p, accR, accL, et, (mpfr_ptr) 0);
      mpfr_set_zero (accR, 1);
      mpfr_set_zero (accL, 1);
      mpfr_mul (et, c->eps, c->ti[i], MPFR_RNDN);
      dot (w.bi, B, Ti, N, w.t1);
      mpfr_mul_2ui (w.ax, c->ti[i], 1, MPFR_RNDN);
      mpfr_sub_ui (w.ax, w.ax, 1, MPFR_RNDN);          /* u_i */
      jn.aT = 0;
      jn.tau = mpfr_get_d (c->tau, MPFR_RNDN);
      jn.et = mpfr_get_d (et, MPFR_RNDN);
      for (long j = 0; j < c->r.M; j++)
        {
          mpfr_srcptr sg = c->r.sg[j];
          node_at (&w, c, i, j, 0);
          dot (w.Vs, V, w.ts, N, w.t1);
          dot (w.bs, B, w.ts, N, w.t1);
          dot (w.DD, B, w.dd, N, w.t1);
          mpfr_mul_2ui (w.DD, w.DD, 1, MPFR_RNDN);
          mpfr_fma (w.E, w.s, w.DD, w.bi, MPFR_RNDN);
          mpfr_add (w.bsg, w.bi, sg, MPFR_RNDN);
          if (mpfr_sgn (w.E) <= 0 || mpfr_sgn (w.bsg) <= 0)
            {
              st = ADH_EPREC;       /* b(s) not increasing: no solution here */
              break;
            }
          if (c->law)
            {
              /* the increment at s carries N'(P_2(s)); the Jacobian its
                 change with V through P_2 (N'' by a difference at a step
                 far above 64 bits' noise, far below p's variation) */
              load_at (&w, c);
              if ((st = law_node (&w, c, w.pv, 1)) != ADH_OK)
                break;
              if (J)
                {
                  double H = ldexp (p1 > 0 ? p1 : 1, -20);
                  mpfr_set (w.lh, w.ell, MPFR_RNDN);
                  mpfr_add_d (w.pv, w.pv, H, MPFR_RNDN);
                  if ((st = law_node (&w, c, w.pv, 0)) != ADH_OK)
                    break;
                  nd = (mpfr_get_d (w.ell, MPFR_RNDN)
                        - mpfr_get_d (w.lh, MPFR_RNDN)) / H;
                  mpfr_set (w.ell, w.lh, MPFR_RNDN);
                  load_basis_d (&w, N, 2 * mpfr_get_d (w.s, MPFR_RNDN) - 1);
                }
            }
          /* f = weight sigma V(s) */
          mpfr_mul (w.fx, c->r.wt[j], sg, MPFR_RNDN);
          mpfr_mul (w.t2, w.fx, w.Vs, MPFR_RNDN);
          /* (R): (omega E)^p (beta_i + sigma)^conj(p) */
          /* one root and one log: omega's parts are the rule's */
          mpfr_mul (w.mag, w.E, w.bsg, MPFR_RNDN);
          mpfr_rec_sqrt (w.mag, w.mag, MPFR_RNDN);
          mpfr_mul (w.mag, w.mag, c->r.rom[j], MPFR_RNDN);
          mpfr_div (w.ph, w.E, w.bsg, MPFR_RNDN);
          mpfr_log (w.ph, w.ph, MPFR_RNDN);
          mpfr_add (w.ph, w.ph, c->r.lom[j], MPFR_RNDN);
          mpfr_mul (w.ph, w.ph, c->tau, MPFR_RNDN);
          mpfr_div_2ui (w.ph, w.ph, 1, MPFR_RNDN);
          if (c->order2)
            {
              /* the O((a/h)^2) bracket in place of (1.4)'s */
              mpfr_mul (w.u, c->ti[i], w.bi, MPFR_RNDN);     /* b(t)/A */
              if (J)
                bracket2_d (&w, c, &jn, mpfr_get_d (c->ti[i], MPFR_RNDN),
                            mpfr_get_d (w.u, MPFR_RNDN));
              else
                bracket2 (&w, c);
              bracket2_at (&w, w.u);
            }
          else
            {
              /* (1.4)'s bracket, linear in beta(s) and beta_i */
              double e = jn.et * mpfr_get_d (sg, MPFR_RNDN) / 2;
              jn.dR[0] = jn.dL[0] = e * jn.tau;
              jn.dR[1] = jn.dL[1] = e;
              jn.dRi[0] = 0, jn.dRi[1] = -jn.et;
              /* brr = 1 + eps t tau sigma (1 + beta(s))/2 */
              mpfr_add_ui (w.brr, w.bs, 1, MPFR_RNDN);
              mpfr_mul (w.brr, w.brr, sg, MPFR_RNDN);
              mpfr_mul (w.brr, w.brr, c->tau, MPFR_RNDN);
              mpfr_mul (w.brr, w.brr, et, MPFR_RNDN);
              mpfr_div_2ui (w.brr, w.brr, 1, MPFR_RNDN);
              mpfr_add_ui (w.brr, w.brr, 1, MPFR_RNDN);
              /* bri = -eps t (beta_i - sigma (beta(s) - 1)/2) */
              mpfr_sub_ui (w.bri, w.bs, 1, MPFR_RNDN);
              mpfr_mul (w.bri, w.bri, sg, MPFR_RNDN);
              mpfr_div_2ui (w.bri, w.bri, 1, MPFR_RNDN);
              mpfr_sub (w.bri, w.bri, w.bi, MPFR_RNDN);
              mpfr_mul (w.bri, w.bri, et, MPFR_RNDN);
            }
          kernel (&w, 1, w.er);
          mpfr_fma (accR, w.t2, w.er, accR, MPFR_RNDN);
          if (J && c->law)
            imzR = kernel_imz (&w, 1);
          if (J)
            {
              jn.f = mpfr_get_d (w.t2, MPFR_RNDN);
              jn.fw = mpfr_get_d (w.fx, MPFR_RNDN);
              jn.reR = mpfr_get_d (w.er, MPFR_RNDN);
              jn.imR = kernel_im (&w);
              jn.krR = mpfr_get_d (w.kr, MPFR_RNDN);
              jn.kiR = mpfr_get_d (w.ki, MPFR_RNDN);
              jn.E = mpfr_get_d (w.E, MPFR_RNDN);
              jn.bsg = mpfr_get_d (w.bsg, MPFR_RNDN);
              jn.sg = mpfr_get_d (sg, MPFR_RNDN);
              jn.s = mpfr_get_d (w.s, MPFR_RNDN);
            }
          /* (L): -(1 + sigma beta(s))^p omega^conj(p) */
          mpfr_mul (w.t2, sg, w.bs, MPFR_RNDN);
          mpfr_add_ui (w.t2, w.t2, 1, MPFR_RNDN);          /* g */
          if (mpfr_sgn (w.t2) <= 0)
            {
              st = ADH_EPREC;
              break;
            }
          mpfr_rec_sqrt (w.mag, w.t2, MPFR_RNDN);
          mpfr_mul (w.mag, w.mag, c->r.rom[j], MPFR_RNDN);
          mpfr_log (w.ph, w.t2, MPFR_RNDN);
          mpfr_sub (w.ph, w.ph, c->r.lom[j], MPFR_RNDN);
          mpfr_mul (w.ph, w.ph, c->tau, MPFR_RNDN);
          mpfr_div_2ui (w.ph, w.ph, 1, MPFR_RNDN);
          if (J)
            jn.g = mpfr_get_d (w.t2, MPFR_RNDN);
          if (c->order2)
            {
              mpfr_neg (w.u, c->ti[i], MPFR_RNDN);          /* -t */
              bracket2_at (&w, w.u);             /* the node's p0, p1, p2 */
            }
          else
            {
              /* bri = eps t (1 + sigma (beta(s) - 1)/2), brr as at (R) */
              mpfr_sub_ui (w.bri, w.bs, 1, MPFR_RNDN);
              mpfr_mul (w.bri, w.bri, sg, MPFR_RNDN);
              mpfr_div_2ui (w.bri, w.bri, 1, MPFR_RNDN);
              mpfr_add_ui (w.bri, w.bri, 1, MPFR_RNDN);
              mpfr_mul (w.bri, w.bri, et, MPFR_RNDN);
            }
          kernel (&w, -1, w.er);
          mpfr_mul (w.t2, w.fx, w.Vs, MPFR_RNDN);
          mpfr_fma (accL, w.t2, w.er, accL, MPFR_RNDN);
          if (J)
            {
              jn.reL = mpfr_get_d (w.er, MPFR_RNDN);
              jn.imL = kernel_im (&w);
              jn.krL = mpfr_get_d (w.kr, MPFR_RNDN);
              jn.kiL = mpfr_get_d (w.ki, MPFR_RNDN);
              for (long k = 0; k < N; k++)
                {
                  w.Tsd[k] = mpfr_get_d (w.ts[k], MPFR_RNDN);
                  w.Ddd[k] = mpfr_get_d (w.dd[k], MPFR_RNDN);
                }
              jac_add (rowR, rowL, &jn, &w, N);
              if (c->law)
                {
                  double fR = jn.f * imzR * nd, fL = jn.f * kernel_imz (&w, -1) * nd;
                  for (long k = 0; k < N; k++)
                    {
                      rowR[k] += fR * w.Qd[k];
                      rowL[k] += fL * w.Qd[k];
                    }
                }
            }
        }
      mpfr_sub (c->F[i], accR, w.bi, MPFR_RNDN);
      mpfr_add_ui (c->F[N + i], accL, 1, MPFR_RNDN);
      if (J)
        for (long k = 0; k < N; k++)
          rowR[N + k] += (jn.aT - 1) * mpfr_get_d (Ti[k], MPFR_RNDN);
      mpfr_clears (accR, accL, et, (mpfr_ptr) 0);
      if (st != ADH_OK)
        break;
    }
  scratch_clear (&w, N);
  return st;
}

/* (re, im) = (a + ib)(c + id) (re, im distinct from a, b, c, d). */
static void
cmul (mpfr_t re, mpfr_t im, const mpfr_t a, const mpfr_t b, const mpfr_t c,
      const mpfr_t d)
{
  mpfr_mul (re, a, c, MPFR_RNDN);
  mpfr_mul (im, b, d, MPFR_RNDN);
  mpfr_sub (re, re, im, MPFR_RNDN);
  mpfr_mul (im, a, d, MPFR_RNDN);
  mpfr_fma (im, b, c, im, MPFR_RNDN);
}

/* The final state's residuals at c->x (x = k_+, k_-, beta, Pi, N each):
   at each time t, the solvability condition (2.7) S1 and the resultant
   S2 (docs/math.md), divided by t and t^2,
     S1 = J1 + eps t (pi/T) (L + i) Pi(t),
     S2 = (i T/pi) J2 - (L + i) Pi(t) [1 + eps t tau (beta + 1)/2 -
          i eps t (beta - 1)/2],
     J1 = int_0^1 [sigma beta(s) (1 + i k_+(s)) (omega E)^conj(p) (1 +
          sigma beta(s))^p b'(s) - sigma (1 + i k_-(s)) (beta(t) +
          sigma)^conj(p) omega^p] dsigma,
   J2 the same with the first term times sigma beta(s) and the second
   times -sigma, b'(s) = beta(s) + s beta'(s); rows Re S1, Im S1, Re S2,
   Im S2 at i, N + i, 2N + i, 3N + i. */
/* The linear columns of the final state's Jacobian for one term of node
   (i, j): d/dk_k of (1 + i k) A, A = (ar, ai), through J1 and (iT/pi) w2
   J2, into columns col0 + k of rows i, N + i, 2N + i, 3N + i. */
static void
jac_lin (double *J, long n, long N, long i, long col0, double ar, double ai,
         double w2, double Tpi, const double *Ts)
{
  for (long k = 0; k < N; k++)
    {
      double t = Ts[k];
      J[i * n + col0 + k] += -ai * t;
      J[(N + i) * n + col0 + k] += ar * t;
      J[(2 * N + i) * n + col0 + k] += -Tpi * w2 * ar * t;
      J[(3 * N + i) * n + col0 + k] += -Tpi * w2 * ai * t;
    }
}

/* A node's values in double for the final state's beta columns: the
   two terms A_+, A_- of J1 (with their 1 + i k), beta(s), b'(s), E,
   g = 1 + sigma beta(s), beta_i + sigma, s, sigma. */
typedef struct
{
  double apr, api, amr, ami, bs, bp, E, g, bsg, s, sg;
} final_node;

/* The beta columns of node (i, j), exact: each term of J1 is a product
   of powers of beta(s), b'(s), E, g and beta_i + sigma, all linear in B,
   so dA/dB_k = A d(ln A)/dB_k,
     d ln A_+ = dbs/bs + dbp/bp - (dE/E + dg/g)/2 + i tau/2 (dg/g - dE/E),
     d ln A_- = -(1 + i tau)/2 dbsg/bsg;
   J2 has A_+ sigma beta(s) and -sigma A_-.  (Differences of N + 1
   residuals cost more than the whole Newton iteration did.) */
static void
jac_beta (double *J, long n, long N, long i, const scratch *w,
          const final_node *v, double tau, double Tpi)
{
  for (long k = 0; k < N; k++)
    {
      double dbs = w->Tsd[k], dbp = 2 * v->s * w->Tpd[k] + dbs;
      double dE = w->Tid[k] + 2 * v->s * w->Ddd[k], dg = v->sg * dbs;
      double re = dbs / v->bs + dbp / v->bp - (dE / v->E + dg / v->g) / 2;
      double im = tau / 2 * (dg / v->g - dE / v->E);
      double pr = v->apr * re - v->api * im, pi = v->apr * im + v->api * re;
      double mre = -w->Tid[k] / v->bsg / 2, mim = tau * mre;
      double mr = v->amr * mre - v->ami * mim, mi = v->amr * mim + v->ami * mre;
      double t2 = v->sg * v->bs;
      double j2r = pr * t2 + v->apr * v->sg * dbs - v->sg * mr;
      double j2i = pi * t2 + v->api * v->sg * dbs - v->sg * mi;
      J[i * n + 2 * N + k] += pr + mr;
      J[(N + i) * n + 2 * N + k] += pi + mi;
      J[(2 * N + i) * n + 2 * N + k] += -Tpi * j2i;
      J[(3 * N + i) * n + 2 * N + k] += Tpi * j2r;
    }
}

static int
eval_final (colloc *c, double *J)
{
  long N = c->N;
  mpfr_t *Kp = c->x, *Km = c->x + N, *B = c->x + 2 * N, *Pc = c->x + 3 * N;
  mpfr_t J1r, J1i, J2r, J2i, kp, km, bp, g, zr, zi, ar, ai, Pi, et, T, pi;
  scratch w;
  double Tpi;
  int st = scratch_init (&w, N, c->p);
  if (st != ADH_OK)
    return st;
  mpfr_inits2 (c->p, J1r, J1i, J2r, J2i, kp, km, bp, g, zr, zi, ar, ai, Pi,
               et, T, pi, (mpfr_ptr) 0);
  mpfr_const_pi (pi, MPFR_RNDN);
  mpfr_mul (T, c->tau, pi, MPFR_RNDN);
  mpfr_div_2ui (T, T, 1, MPFR_RNDN);
  mpfr_cosh (T, T, MPFR_RNDN);
  Tpi = mpfr_get_d (T, MPFR_RNDN) / mpfr_get_d (pi, MPFR_RNDN);
  if (J)
    memset (J, 0, (size_t) (c->nx * c->nx) * sizeof *J);
  if (c->law)
    c->law->worst = 0;
  for (long i = 0; i < N && st == ADH_OK; i++)
    {
      mpfr_t *Ti = c->Ti + i * N;
      double Ld = mpfr_get_d (c->L, MPFR_RNDN);
      mpfr_set_zero (J1r, 1), mpfr_set_zero (J1i, 1);
      mpfr_set_zero (J2r, 1), mpfr_set_zero (J2i, 1);
      mpfr_mul (et, c->eps, c->ti[i], MPFR_RNDN);
      dot (w.bi, B, Ti, N, w.t1);
      dot (Pi, Pc, Ti, N, w.t1);
      mpfr_mul_2ui (w.ax, c->ti[i], 1, MPFR_RNDN);
      mpfr_sub_ui (w.ax, w.ax, 1, MPFR_RNDN);
      for (long k = 0; J && k < N; k++)
        w.Tid[k] = mpfr_get_d (Ti[k], MPFR_RNDN);
      for (long j = 0; j < c->r.M; j++)
        {
          mpfr_srcptr sg = c->r.sg[j];
          final_node v = { 0 };
          node_at (&w, c, i, j, 1);
          dot (w.bs, B, w.ts, N, w.t1);
          dot (w.DD, B, w.dd, N, w.t1);
          mpfr_mul_2ui (w.DD, w.DD, 1, MPFR_RNDN);
          mpfr_fma (w.E, w.s, w.DD, w.bi, MPFR_RNDN);
          dot (bp, B, w.tp, N, w.t1);
          mpfr_mul_2ui (bp, bp, 1, MPFR_RNDN);
          mpfr_fma (bp, w.s, bp, w.bs, MPFR_RNDN);     /* b'(s) */
          dot (kp, Kp, w.ts, N, w.t1);
          dot (km, Km, w.ts, N, w.t1);
          mpfr_fma (g, sg, w.bs, w.one, MPFR_RNDN);     /* 1 + sigma beta(s) */
          mpfr_add (w.bsg, w.bi, sg, MPFR_RNDN);
          if (mpfr_sgn (w.E) <= 0 || mpfr_sgn (g) <= 0 || mpfr_sgn (bp) <= 0
              || mpfr_sgn (w.bsg) <= 0)
            {
              st = ADH_EPREC;
              break;
            }
          /* +: sigma beta(s) b'(s) (1 + i k_+) omega^-1/2 (E g)^-1/2
             e^(i tau/2 (ln(g/E) - ln omega)) */
          mpfr_mul (w.mag, w.E, g, MPFR_RNDN);
          mpfr_rec_sqrt (w.mag, w.mag, MPFR_RNDN);
          mpfr_mul (w.mag, w.mag, c->r.rom[j], MPFR_RNDN);
          mpfr_mul (w.mag, w.mag, sg, MPFR_RNDN);
          mpfr_mul (w.mag, w.mag, w.bs, MPFR_RNDN);
          mpfr_mul (w.mag, w.mag, bp, MPFR_RNDN);
          mpfr_mul (w.mag, w.mag, c->r.wt[j], MPFR_RNDN);
          mpfr_div (w.ph, g, w.E, MPFR_RNDN);
          mpfr_log (w.ph, w.ph, MPFR_RNDN);
          mpfr_sub (w.ph, w.ph, c->r.lom[j], MPFR_RNDN);
          mpfr_mul (w.ph, w.ph, c->tau, MPFR_RNDN);
          mpfr_div_2ui (w.ph, w.ph, 1, MPFR_RNDN);
          mpfr_sin_cos (w.sn, w.cs, w.ph, MPFR_RNDN);
          mpfr_mul (w.cs, w.cs, w.mag, MPFR_RNDN);
          mpfr_mul (w.sn, w.sn, w.mag, MPFR_RNDN);
          cmul (ar, ai, w.cs, w.sn, w.one, kp);
          mpfr_add (J1r, J1r, ar, MPFR_RNDN);
          mpfr_add (J1i, J1i, ai, MPFR_RNDN);
          mpfr_mul (w.t2, sg, w.bs, MPFR_RNDN);
          if (J)
            {
              for (long k = 0; k < N; k++)
                {
                  w.Tsd[k] = mpfr_get_d (w.ts[k], MPFR_RNDN);
                  w.Ddd[k] = mpfr_get_d (w.dd[k], MPFR_RNDN);
                  w.Tpd[k] = mpfr_get_d (w.tp[k], MPFR_RNDN);
                }
              jac_lin (J, c->nx, N, i, 0, mpfr_get_d (w.cs, MPFR_RNDN),
                       mpfr_get_d (w.sn, MPFR_RNDN),
                       mpfr_get_d (w.t2, MPFR_RNDN), Tpi, w.Tsd);
              v.apr = mpfr_get_d (ar, MPFR_RNDN);
              v.api = mpfr_get_d (ai, MPFR_RNDN);
              v.bs = mpfr_get_d (w.bs, MPFR_RNDN);
              v.bp = mpfr_get_d (bp, MPFR_RNDN);
              v.E = mpfr_get_d (w.E, MPFR_RNDN);
              v.g = mpfr_get_d (g, MPFR_RNDN);
              v.bsg = mpfr_get_d (w.bsg, MPFR_RNDN);
              v.s = mpfr_get_d (w.s, MPFR_RNDN);
              v.sg = mpfr_get_d (sg, MPFR_RNDN);
            }
          mpfr_fma (J2r, ar, w.t2, J2r, MPFR_RNDN);
          mpfr_fma (J2i, ai, w.t2, J2i, MPFR_RNDN);
          /* -: -sigma (1 + i k_-) omega^-1/2 (beta_i + sigma)^-1/2
             e^(i tau/2 (ln omega - ln(beta_i + sigma))) */
          mpfr_rec_sqrt (w.mag, w.bsg, MPFR_RNDN);
          mpfr_mul (w.mag, w.mag, c->r.rom[j], MPFR_RNDN);
          mpfr_mul (w.mag, w.mag, sg, MPFR_RNDN);
          mpfr_mul (w.mag, w.mag, c->r.wt[j], MPFR_RNDN);
          mpfr_neg (w.mag, w.mag, MPFR_RNDN);
          mpfr_log (w.ph, w.bsg, MPFR_RNDN);
          mpfr_sub (w.ph, c->r.lom[j], w.ph, MPFR_RNDN);
          mpfr_mul (w.ph, w.ph, c->tau, MPFR_RNDN);
          mpfr_div_2ui (w.ph, w.ph, 1, MPFR_RNDN);
          mpfr_sin_cos (w.sn, w.cs, w.ph, MPFR_RNDN);
          mpfr_mul (w.cs, w.cs, w.mag, MPFR_RNDN);
          mpfr_mul (w.sn, w.sn, w.mag, MPFR_RNDN);
          cmul (ar, ai, w.cs, w.sn, w.one, km);
          mpfr_add (J1r, J1r, ar, MPFR_RNDN);
          mpfr_add (J1i, J1i, ai, MPFR_RNDN);
          if (J)
            {
              jac_lin (J, c->nx, N, i, N, mpfr_get_d (w.cs, MPFR_RNDN),
                       mpfr_get_d (w.sn, MPFR_RNDN),
                       -mpfr_get_d (sg, MPFR_RNDN), Tpi, w.Tsd);
              v.amr = mpfr_get_d (ar, MPFR_RNDN);
              v.ami = mpfr_get_d (ai, MPFR_RNDN);
              jac_beta (J, c->nx, N, i, &w, &v,
                        mpfr_get_d (c->tau, MPFR_RNDN), Tpi);
            }
          mpfr_fms (J2r, ar, sg, J2r, MPFR_RNDN);
          mpfr_neg (J2r, J2r, MPFR_RNDN);
          mpfr_fms (J2i, ai, sg, J2i, MPFR_RNDN);
          mpfr_neg (J2i, J2i, MPFR_RNDN);
        }
      if (st != ADH_OK)
        break;
      /* (L + i) Pi; with a law N(P_2)/(2 S t^2) + i Pi, P_2 = 2 S t^2 Pi
         (and L = N' in the Jacobian) */
      if (c->law)
        {
          mpfr_sqr (w.t2, c->ti[i], MPFR_RNDN);
          mpfr_mul_2ui (w.t2, w.t2, 1, MPFR_RNDN);
          mpfr_mul (w.t1, w.t2, c->S, MPFR_RNDN);      /* 2 S t^2 */
          mpfr_mul (w.t2, w.t2, Pi, MPFR_RNDN);        /* P_2/S */
          if ((st = law_node (&w, c, w.t2, 1)) != ADH_OK)
            break;
          mpfr_div (zr, w.lN, w.t1, MPFR_RNDN);
          Ld = mpfr_get_d (w.ell, MPFR_RNDN);
        }
      else
        mpfr_mul (zr, c->L, Pi, MPFR_RNDN);
      mpfr_set (zi, Pi, MPFR_RNDN);
      /* S1 = J1 + eps t (pi/T) (L + i) Pi */
      mpfr_mul (w.t1, et, pi, MPFR_RNDN);
      mpfr_div (w.t1, w.t1, T, MPFR_RNDN);
      mpfr_fma (c->F[i], w.t1, zr, J1r, MPFR_RNDN);
      mpfr_fma (c->F[N + i], w.t1, zi, J1i, MPFR_RNDN);
      /* S2 = (iT/pi) J2 - (L + i) Pi [(1 + eps t tau (beta + 1)/2) - i eps
         t (beta - 1)/2] */
      mpfr_add_ui (w.t1, w.bi, 1, MPFR_RNDN);
      mpfr_mul (w.t1, w.t1, c->tau, MPFR_RNDN);
      mpfr_mul (w.t1, w.t1, et, MPFR_RNDN);
      mpfr_div_2ui (w.t1, w.t1, 1, MPFR_RNDN);
      mpfr_add_ui (w.t1, w.t1, 1, MPFR_RNDN);
      mpfr_sub_ui (w.t2, w.bi, 1, MPFR_RNDN);
      mpfr_mul (w.t2, w.t2, et, MPFR_RNDN);
      mpfr_div_2ui (w.t2, w.t2, 1, MPFR_RNDN);
      mpfr_neg (w.t2, w.t2, MPFR_RNDN);
      cmul (ar, ai, zr, zi, w.t1, w.t2);
      mpfr_div (w.t1, T, pi, MPFR_RNDN);
      /* (iT/pi)(J2r + i J2i) = (T/pi)(-J2i + i J2r) */
      mpfr_mul (w.t2, J2i, w.t1, MPFR_RNDN);
      mpfr_neg (w.t2, w.t2, MPFR_RNDN);
      mpfr_sub (c->F[2 * N + i], w.t2, ar, MPFR_RNDN);
      mpfr_mul (w.t2, J2r, w.t1, MPFR_RNDN);
      mpfr_sub (c->F[3 * N + i], w.t2, ai, MPFR_RNDN);
      if (J)
        {
          /* d/dPi: S1 eps t (pi/T) (L + i), S2 -(L + i) br; d/dbeta_i
             of S2's bracket: -z eps t (tau - i)/2 */
          long n = c->nx;
          double e = mpfr_get_d (et, MPFR_RNDN), tau = mpfr_get_d (c->tau, MPFR_RNDN);
          double e1 = e / Tpi, b = mpfr_get_d (w.bi, MPFR_RNDN);
          double br = 1 + e * tau * (b + 1) / 2, bi = -e * (b - 1) / 2;
          double zre = mpfr_get_d (zr, MPFR_RNDN), zim = mpfr_get_d (zi, MPFR_RNDN);
          double dr = e * (zre * tau + zim) / 2, di = e * (zim * tau - zre) / 2;
          for (long k = 0; k < N; k++)
            {
              double t = w.Tid[k];
              J[i * n + 3 * N + k] = e1 * Ld * t;
              J[(N + i) * n + 3 * N + k] = e1 * t;
              J[(2 * N + i) * n + 3 * N + k] = -(Ld * br - bi) * t;
              J[(3 * N + i) * n + 3 * N + k] = -(Ld * bi + br) * t;
              J[(2 * N + i) * n + 2 * N + k] -= dr * t;
              J[(3 * N + i) * n + 2 * N + k] -= di * t;
            }
        }
    }
  mpfr_clears (J1r, J1i, J2r, J2i, kp, km, bp, g, zr, zi, ar, ai, Pi, et, T,
               pi, (mpfr_ptr) 0);
  scratch_clear (&w, N);
  return st;
}

/* F at c->x for c's system, and J (may be NULL) its Jacobian. */
static int
eval (colloc *c, double *J)
{
  if (c->sys == ADH_INCL_INCREMENTS)
    return eval_increments (c, J);
  return eval_final (c, J);
}

/* LU with partial pivoting of the n x n matrix A (row-major) in place;
   0 when singular. */
static int
lu (double *A, long *piv, long n)
{
  for (long k = 0; k < n; k++)
    {
      long m = k;
      for (long i = k + 1; i < n; i++)
        if (fabs (A[i * n + k]) > fabs (A[m * n + k]))
          m = i;
      piv[k] = m;
      if (A[m * n + k] == 0 || !isfinite (A[m * n + k]))
        return 0;
      if (m != k)
        for (long j = 0; j < n; j++)
          {
            double t = A[k * n + j];
            A[k * n + j] = A[m * n + j];
            A[m * n + j] = t;
          }
      for (long i = k + 1; i < n; i++)
        {
          double f = A[i * n + k] /= A[k * n + k];
          for (long j = k + 1; j < n; j++)
            A[i * n + j] -= f * A[k * n + j];
        }
    }
  return 1;
}

static void
lu_solve (const double *A, const long *piv, double *b, long n)
{
  for (long k = 0; k < n; k++)
    {
      double t = b[k];
      b[k] = b[piv[k]];
      b[piv[k]] = t;
    }
  for (long i = 0; i < n; i++)
    for (long j = 0; j < i; j++)
      b[i] -= A[i * n + j] * b[j];
  for (long i = n - 1; i >= 0; i--)
    {
      for (long j = i + 1; j < n; j++)
        b[i] -= A[i * n + j] * b[j];
      b[i] /= A[i * n + i];
    }
}

/* x -= J^-1 F (J factored; F scaled by a power of 2 into double's
   range); the largest |step| relative to max |x|. */
static double
step (colloc *c, const double *J, const long *piv, double *d)
{
  long n = c->nx;
  mpfr_exp_t e = mpfr_get_emin ();
  double big = 0, dx = 0;
  mpfr_t t;
  for (long k = 0; k < n; k++)
    if (mpfr_regular_p (c->F[k]) && mpfr_get_exp (c->F[k]) > e)
      e = mpfr_get_exp (c->F[k]);
  if (e == mpfr_get_emin ())
    return 0;
  mpfr_init2 (t, 53);
  for (long k = 0; k < n; k++)
    {
      mpfr_mul_2si (t, c->F[k], -e, MPFR_RNDN);
      d[k] = mpfr_get_d (t, MPFR_RNDN);
    }
  lu_solve (J, piv, d, n);
  for (long k = 0; k < n; k++)
    {
      double xk;
      mpfr_set_d (t, d[k], MPFR_RNDN);
      mpfr_mul_2si (t, t, e, MPFR_RNDN);
      mpfr_sub (c->x[k], c->x[k], t, MPFR_RNDN);
      xk = fabs (mpfr_get_d (c->x[k], MPFR_RNDN));
      big = xk > big ? xk : big;
      dx = fabs (d[k]) > dx ? fabs (d[k]) : dx;
      if (!isfinite (d[k]) || !isfinite (xk))
        dx = INFINITY;                 /* never a convergence */
    }
  mpfr_clear (t);
  dx = ldexp (dx, (int) (e < -100000 ? -100000 : e > 100000 ? 100000 : e));
  return big > 0 ? dx / big : dx;
}

static double
max_abs_F (const colloc *c)
{
  double m = 0;
  for (long k = 0; k < c->nx; k++)
    {
      double v = fabs (mpfr_get_d (c->F[k], MPFR_RNDN));
      m = v > m || !isfinite (v) ? v : m;
    }
  return m;
}

/* Newton at 64 bits from c->x; J factored at the solution on success. */
static int
newton_lo (colloc *c, double *J, long *piv, double *d)
{
  long n = c->nx;
  double r0 = INFINITY;
  int halvings = 0;
  int st = ADH_EPREC;
  mpfr_t *x0 = malloc ((size_t) (2 * n) * sizeof *x0), *dl = x0 + n;
  if (x0 == NULL)
    return ADH_ENOMEM;
  for (long k = 0; k < 2 * n; k++)
    mpfr_init2 (x0[k], c->p);
  for (int it = 0; it < NEWTON_LIMIT; it++)
    {
      double r, dx;
      st = eval (c, J);
      r = st == ADH_OK ? max_abs_F (c) : INFINITY;
      if (st == ADH_ENOMEM)
        break;
      if (!(r < 2 * r0))
        {
          /* a step that left the domain (b(s) no longer increasing) or
             made things worse: half of it from its start again */
          st = ADH_EPREC;
          if (it == 0 || halvings == 8)
            break;
          for (long k = 0; k < n; k++)
            {
              mpfr_div_2ui (dl[k], dl[k], 1, MPFR_RNDN);
              mpfr_sub (c->x[k], x0[k], dl[k], MPFR_RNDN);
            }
          halvings++;
          continue;
        }
      halvings = 0;
      st = ADH_EPREC;
      if (!lu (J, piv, n))
        break;
      /* at 64 bits the residual stops at its rounding while the steps
         of an ill-conditioned system do not: that floor is the start
         the working precision's chord steps need */
      if (r < 1e-16 && !(r < r0 / 4))
        {
          st = ADH_OK;
          break;
        }
      r0 = r;
      for (long k = 0; k < n; k++)
        mpfr_set (x0[k], c->x[k], MPFR_RNDN);
      dx = step (c, J, piv, d);
      for (long k = 0; k < n; k++)
        mpfr_sub (dl[k], x0[k], c->x[k], MPFR_RNDN);
      if (!isfinite (dx))
        break;
      if (dx < 1e-14)
        {
          st = eval (c, J) == ADH_OK && lu (J, piv, n) ? ADH_OK : ADH_EPREC;
          break;
        }
    }
  for (long k = 0; k < 2 * n; k++)
    mpfr_clear (x0[k]);
  free (x0);
  return st;
}

/* The start: the half-plane's constant solution hp = (beta, G, k_+,
   k_-). */
static void
start (colloc *c, const double *hp)
{
  long N = c->N;
  for (long k = 0; k < c->nx; k++)
    mpfr_set_zero (c->x[k], 1);
  if (c->sys == ADH_INCL_INCREMENTS)
    {
      mpfr_set_d (c->x[0], hp[1], MPFR_RNDN);         /* V = G */
      mpfr_set_d (c->x[N], hp[0], MPFR_RNDN);
      return;
    }
  mpfr_set_d (c->x[0], hp[2], MPFR_RNDN);
  mpfr_set_d (c->x[N], hp[3], MPFR_RNDN);
  mpfr_set_d (c->x[2 * N], hp[0], MPFR_RNDN);
  mpfr_set_d (c->x[3 * N], hp[1] / 2, MPFR_RNDN);    /* Pi = G/2 */
}

/* Newton at 64 bits at eps, continued from eps/2 when it fails
   (depth levels at most). */
static int
solve_lo (colloc *c, double *J, long *piv, double *d, const double *hp,
          int depth)
{
  mpfr_t e;
  int st;
  start (c, hp);
  /* a law that fails stops everything: no smaller mu a would help */
  if ((st = newton_lo (c, J, piv, d)) == ADH_OK || st == ADH_INCL_LAW_FAILED)
    return st;
  if (depth == 0)
    return ADH_EPREC;
  mpfr_init2 (e, c->p);
  mpfr_set (e, c->eps, MPFR_RNDN);
  mpfr_div_2ui (c->eps, c->eps, 1, MPFR_RNDN);
  st = solve_lo (c, J, piv, d, hp, depth - 1);
  mpfr_set (c->eps, e, MPFR_RNDN);
  mpfr_clear (e);
  return st == ADH_OK ? newton_lo (c, J, piv, d) : st;
}

/* The Jacobian's quadrature step: finer for a higher degree, whose
   polynomials the rule must still resolve. */
static double
jac_steps (long N)
{
  return (double) N / 4 > JAC_STEPS ? (double) N / 4 : JAC_STEPS;
}

/* rop = int_{-1}^1 T_n = 2/(1 - n^2) for even n, else 0. */
static void
int_T (mpfr_t rop, long n)
{
  if (n % 2)
    mpfr_set_zero (rop, 1);
  else
    {
      mpfr_set_ui (rop, 2, MPFR_RNDN);
      mpfr_div_si (rop, rop, 1 - n * n, MPFR_RNDN);
    }
}

/* rop = int_0^1 t T_k(2t - 1) dt = (int u T_k + int T_k)/4 over [-1, 1],
   int u T_k = (int T_k+1 + int T_|k-1|)/2. */
static void
moment (mpfr_t rop, long k, mpfr_t t)
{
  int_T (rop, k + 1);
  int_T (t, k > 0 ? k - 1 : 1);
  mpfr_add (rop, rop, t, MPFR_RNDN);
  mpfr_div_2ui (rop, rop, 1, MPFR_RNDN);
  int_T (t, k);
  mpfr_add (rop, rop, t, MPFR_RNDN);
  mpfr_div_2ui (rop, rop, 2, MPFR_RNDN);
}

/* law->P1 by c's own route at its solution, G = p(1): the increments'
   2 int_0^1 N'(P_2(s)) s V(s) ds on c's rule (the law's N never
   called), the final state's N(S G)/S. */
static int
law_P1 (colloc *c, const mpfr_t G)
{
  _adh_incl_law *l = c->law;
  long N = c->N;
  double p1;
  scratch w;
  int st = scratch_init (&w, N, c->p);
  if (st != ADH_OK)
    return st;
  mpfr_set_prec (l->P1, c->p);
  if (c->sys == ADH_INCL_FINAL)
    {
      if ((st = law_node (&w, c, G, 1)) == ADH_OK)
        mpfr_div (l->P1, w.lN, c->S, MPFR_RNDN);
    }
  else
    {
      load_coefs (c, &p1);
      mpfr_set_zero (l->P1, 1);
      for (long j = 0; j < c->r.M; j++)
        {
          mpfr_set (w.s, c->r.sg[j], MPFR_RNDN);
          mpfr_mul_2ui (w.u, w.s, 1, MPFR_RNDN);
          mpfr_sub_ui (w.u, w.u, 1, MPFR_RNDN);
          cheb_at (&w, N, w.u, w.u, 0);
          w.ts = w.Ts;
          load_at (&w, c);
          if ((st = law_node (&w, c, w.pv, 1)) != ADH_OK)
            break;
          dot (w.Vs, c->x, w.ts, N, w.t1);
          mpfr_mul (w.t1, w.Vs, w.s, MPFR_RNDN);
          mpfr_mul (w.t1, w.t1, c->r.wt[j], MPFR_RNDN);
          mpfr_fma (l->P1, w.t1, w.ell, l->P1, MPFR_RNDN);
        }
      mpfr_mul_2ui (l->P1, l->P1, 1, MPFR_RNDN);
    }
  scratch_clear (&w, N);
  return st;
}

int
_adh_incl_colloc_coef (mpfr_t beta1, mpfr_t G, double *coef, const mpfr_t tau,
                       const mpfr_t L, const mpfr_t eps, const double *hp,
                       int sys, long N, double steps, mpfr_prec_t p,
                       _adh_incl_law *law, const mpfr_t *eb)
{
  colloc lo, hi;
  long n2 = (sys == ADH_INCL_FINAL ? 4 : 2) * N, *piv = malloc ((size_t) n2 * sizeof *piv);
  double *J = malloc ((size_t) (n2 * n2) * sizeof *J);
  double *d = malloc ((size_t) n2 * sizeof *d);
  int st = ADH_ENOMEM;

  if (piv && J && d
      && (st = colloc_init (&lo, sys, N, JAC_PREC, jac_steps (N), tau,
                            L, eps, law, eb)) == ADH_OK)
    {
      /* halvings of mu a before giving up: a few (fewer for the final
         state: where it fails, the increments stand alone) */
      st = solve_lo (&lo, J, piv, d, hp, sys == ADH_INCL_FINAL ? 2 : 3);
      if (st == ADH_OK
          && (st = colloc_init (&hi, sys, N, p, steps, tau, L, eps,
                                law, eb)) == ADH_OK)
        {
          int it;
          for (long k = 0; k < n2; k++)
            mpfr_set (hi.x[k], lo.x[k], MPFR_RNDN);
          for (it = 0; it < CHORD_LIMIT; it++)
            {
              double dx;
              if ((st = eval (&hi, NULL)) != ADH_OK)
                break;
              dx = step (&hi, J, piv, d);
              if (!(dx < 1))
                {
                  st = ADH_EPREC;      /* diverging, or not a number */
                  break;
                }
              /* to 24 bits below the working precision: its guard */
              if (dx < ldexp (1.0, -(int) p + 24))
                break;
            }
          if (st == ADH_OK && it == CHORD_LIMIT)
            st = ADH_EPREC;
          if (st == ADH_OK)
            {
              mpfr_t t, m;
              mpfr_inits2 (p, t, m, (mpfr_ptr) 0);
              mpfr_set_prec (beta1, p);
              mpfr_set_prec (G, p);
              mpfr_set_zero (beta1, 1);
              mpfr_set_zero (G, 1);
              /* b/a = beta(1); G = 2 int t V (increments), 2 Pi(1)
                 (final state) */
              for (long k = 0; k < N; k++)
                if (sys == ADH_INCL_INCREMENTS)
                  {
                    moment (m, k, t);
                    mpfr_add (beta1, beta1, hi.x[N + k], MPFR_RNDN);
                    mpfr_mul (t, hi.x[k], m, MPFR_RNDN);
                    mpfr_add (G, G, t, MPFR_RNDN);
                  }
                else
                  {
                    mpfr_add (beta1, beta1, hi.x[2 * N + k], MPFR_RNDN);
                    mpfr_add (G, G, hi.x[3 * N + k], MPFR_RNDN);
                  }
              mpfr_mul_2ui (G, G, 1, MPFR_RNDN);
              for (long k = 0; coef && k < n2; k++)
                coef[k] = mpfr_get_d (hi.x[k], MPFR_RNDN);
              mpfr_clears (t, m, (mpfr_ptr) 0);
              if (law)
                st = law_P1 (&hi, G);
            }
          colloc_clear (&hi);
        }
      colloc_clear (&lo);
    }
  free (piv), free (J), free (d);
  return st;
}

int
_adh_incl_colloc (mpfr_t beta1, mpfr_t G, const mpfr_t tau, const mpfr_t L,
                  const mpfr_t eps, const double *hp, int sys, long N,
                  double steps, mpfr_prec_t p, _adh_incl_law *law)
{
  return _adh_incl_colloc_coef (beta1, G, NULL, tau, L, eps, hp, sys, N,
                                steps, p, law, NULL);
}
