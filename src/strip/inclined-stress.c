/* inclined-stress.c -- the stresses of the inclined load over [-a, b],
   every printed digit on two routes.

   Scaled: x = A u on [-1, beta1], beta1 = b/a, q(x) = (m A/R) Q(u),
   phi'(x) = (A/R) Phi(u); the solution is that of adh_strip_inclined
   (inclined-api.c), kept as Chebyshev sums in double: the increments'
   V(s), beta(s) (b(a') = A s beta(s), dP_2/da' = (m/R) a' V) and the
   final state's k_+(s), k_-(s), beta(s) (docs/math.md, "The inclined
   load").  Two routes:
   - B, the superposition: each increment is the stick flat punch on
     [-s, s beta(s)] carrying (L + i) dP_2, so
       Q(u) = (L + i) (T/pi) int_{s0}^1 s V(s) (u + s)^conj(p)
              (s beta(s) - u)^p [1 + eps tau s (1 + beta(s))/2
              - i eps (u - s (beta(s) - 1)/2)] ds,
     s0 the time u entered (s0 beta(s0) = u on the right, -u on the
     left), p = -1/2 + i tau/2, T = ch(pi tau/2); and the slope a point
     keeps is the one outside the contact when it entered,
       u + i Phi(u) = (1 - iL) int_0^{s0} s V(s) X(u, s) [same] ds,
     X = (u - s beta)^p (u + s)^conj(p) right of the contact, -(s beta -
     u)^p (-u - s)^conj(p) left of it.  The real part must come back as
     u (the stuck normal slope x/R): checked at every point.
   - A, the solution formula (2.6) on [-1, beta1] with F = u + i Phi(u),
     Phi = u k_+-(s0) from the final state:
       Q(u) = (i T^2/pi^2) z(u) int (F(v) - F(u))/(z(v) (v - u)) dv,
     z = (1 + u)^(1/2 - i tau/2) (beta1 - u)^(1/2 + i tau/2) (the
     symmetric stress.c's, on the new interval: its principal value is
     the same, A* = chi B* cancels again; the constant mu P of f drops
     out of F(v) - F(u)).
   Each is a tanh-sinh rule in double at steps h and h/2 (their
   difference its estimate), the distances to the ends and to the
   entering point taken without cancellation (the divided differences of
   the Chebyshev sums).  The half-plane has a constant V = G, beta, k_+-. */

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

#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "strip/impl.h"

/* The tanh-sinh rule on [0, 1]: step H/2 for the finer sum, H for the
   coarser (its even nodes), to |k h| <= RULE_END, where y ~ e^-140: the
   square-root ends leave below 1e-30 beyond. */
#define RULE_H 0.125
#define RULE_END 4.5
#define RULE_K 72   /* 2 RULE_END/RULE_H */

typedef struct
{
  double y, ym, w;   /* node, 1 - node, weight at the fine step */
} node;

/* The O((a/h)^2) bracket's p0, p1, p2 (re, im) as Chebyshev sums in the
   time s on [0, 1] of BR_N terms, checked between their nodes. */
#define BR_N 40

typedef struct istate istate;
struct istate
{
  double tau, L, eps, T, beta1;
  long N1, N2;
  const double *V, *B;             /* the increments (N1 each) */
  const double *Kp, *Km, *BF;      /* the final state (N2 each), or NULL */
  double hp[4];
  int phi_b;                       /* route A takes Phi from route B */
  node r[2 * RULE_K + 1];
  int o2;                          /* the O((a/h)^2) model: its bracket */
  double e1, e2, pc[6][BR_N];
  const istate *alt;               /* o2: the other discretisation, route A */
};

static void
rule (node *r)
{
  adh_ts_node nd[2 * RULE_K + 1];
  _adh_ts_nodes (nd, RULE_K, RULE_H / 2);
  for (int k = 0; k <= 2 * RULE_K; k++)
    {
      _adh_ts_unit (&r[k].y, &r[k].ym, &nd[k]);
      r[k].w = RULE_H / 2 * nd[k].weight / 2;
    }
}

/* f(s), f'(s) and the divided difference [f](s, s0) of the Chebyshev sum
   f = sum c_k T_k(2s - 1), k < N (f' and dd may be NULL). */
static double
cheb (const double *c, long N, double s, double s0, double *fp, double *dd)
{
  double x = 2 * s - 1, x0 = 2 * s0 - 1;
  double t0 = 1, t1 = x, p0 = 0, p1 = 1, d0 = 0, d1 = 1;
  double f = c[0], df = 0, D = 0;
  if (!fp && !dd)
    {
      /* the value alone (most calls): Clenshaw's recurrence */
      double b1 = 0, b2 = 0;
      for (long k = N - 1; k >= 1; k--)
        {
          double b0 = c[k] + 2 * x * b1 - b2;
          b2 = b1, b1 = b0;
        }
      return c[0] + x * b1 - b2;
    }
  if (N > 1)
    f += c[1] * x, df += c[1], D += c[1];
  for (long k = 1; k + 1 < N; k++)
    {
      double t2 = 2 * x * t1 - t0, p2 = 2 * (t1 + x * p1) - p0;
      double d2 = 2 * (x0 * d1 + t1) - d0;
      f += c[k + 1] * t2, df += c[k + 1] * p2, D += c[k + 1] * d2;
      t0 = t1, t1 = t2, p0 = p1, p1 = p2, d0 = d1, d1 = d2;
    }
  if (fp)
    *fp = 2 * df;
  if (dd)
    *dd = 2 * D;
  return f;
}

static double
beta_at (const istate *q, const double *B, long N, double s)
{
  return N ? cheb (B, N, s, s, NULL, NULL) : q->hp[0];
}

/* (s beta(s) - s0 beta(s0))/(s - s0) = beta(s) + s0 [beta](s, s0) */
static double
slope_dd (const istate *q, const double *B, long N, double s, double s0)
{
  double dd;
  double b = N ? cheb (B, N, s, s0, NULL, &dd) : q->hp[0];
  return N ? b + s0 * dd : b;
}

/* The time s0 at which the right end s beta(s) reached u > 0. */
static double
entry (const istate *q, const double *B, long N, double u)
{
  double s = u / q->beta1;
  if (N == 0)
    return s;
  /* Newton; b(s) is near linear, so a few steps reach the rounding */
  for (int it = 0; it < 30; it++)
    {
      double bp, b = cheb (B, N, s, s, &bp, NULL);
      double d = (s * b - u) / (b + s * bp);
      s -= d;
      s = s < 0 ? 0 : s > 1 ? 1 : s;
      if (fabs (d) <= 4e-16 * s)
        break;
    }
  return s;
}

/* d_a^conj(p) d_b^p = (d_a d_b)^-1/2 e^(i tau/2 (ln d_b - ln d_a)); the
   roots apart, since the rule's nodes reach distances whose product
   underflows */
static double complex
weight (double tau, double da, double db)
{
  return cexp (I * 0.5 * tau * (log (db) - log (da))) / (sqrt (da) * sqrt (db));
}

/* The increments' bracket 1 + eps tau s (1 + beta)/2 - i eps (u - s (beta
   - 1)/2); the O((a/h)^2) model's p0 + p1 u + p2 u^2 (inclined.c). */
static double complex
bracket (const istate *q, double s, double b, double u)
{
  if (q->o2)
    {
      double complex p[3];
      for (int k = 0; k < 3; k++)
        p[k] = cheb (q->pc[2 * k], BR_N, s, s, NULL, NULL)
          + I * cheb (q->pc[2 * k + 1], BR_N, s, s, NULL, NULL);
      return p[0] + u * (p[1] + u * p[2]);
    }
  return 1 + q->eps * q->tau * s * (1 + b) / 2
    - I * q->eps * (u - s * (b - 1) / 2);
}

static double
V_at (const istate *q, double s)
{
  return q->N1 ? cheb (q->V, q->N1, s, s, NULL, NULL) : q->hp[1];
}

/* The integrand of a piece at x, with x - lo = dlo and hi - x = dhi
   exact (the ends' distances without cancellation). */
typedef double complex (*piece_fn) (void *ctx, double x, double lo,
                                    double hi, double dlo, double dhi);

/* S[0] += the finer rule's int_lo^hi f, S[1] += the coarser's. */
static void
piece (double complex *S, const node *r, piece_fn f, void *ctx, double lo,
       double hi)
{
  double len = hi - lo;
  if (!(len > 0))
    return;
  for (int k = 0; k <= 2 * RULE_K; k++)
    {
      const node *n = &r[k];
      double dlo = len * n->y, dhi = len * n->ym;
      double x = n->y < 0.5 ? lo + dlo : hi - dhi;
      double complex v;
      if (!(dlo > 0 && dhi > 0))
        continue;
      v = len * f (ctx, x, lo, hi, dlo, dhi);
      S[0] += n->w * v;
      if (k % 2 == 0)
        S[1] += 2 * n->w * v;
    }
}

/* int over [lo, hi] with a near singularity at distance delta outside
   the end lo (at_lo) or hi: pieces graded geometrically from that end,
   delta 4^k, so that each sees the singularity at a distance of its own
   length (the point next to x = 0, where the stresses' entering time
   and Phi's kink meet). */
static void
graded (double complex *S, const node *r, piece_fn f, void *ctx, double lo,
        double hi, double delta, int at_lo)
{
  double a = lo, b = hi, d = delta;
  for (int k = 0; k < 40 && delta > 0 && 4 * d < hi - lo; k++, d *= 4)
    {
      if (at_lo)
        piece (S, r, f, ctx, a, lo + d), a = lo + d;
      else
        piece (S, r, f, ctx, hi - d, b), b = hi - d;
    }
  piece (S, r, f, ctx, a, b);
}

typedef struct
{
  const istate *q;
  double u, s0;
} bctx;

/* the tractions' integrand at s in [s0, 1] */
static double complex
traction_at (void *c, double s, double lo, double hi, double dlo,
             double dhi)
{
  const bctx *x = c;
  const istate *q = x->q;
  double u = x->u, b = beta_at (q, q->B, q->N1, s);
  double ds = lo == x->s0 ? dlo : s - x->s0;
  double da = u < 0 ? ds : u + s;
  double db = u > 0 ? ds * slope_dd (q, q->B, q->N1, s, x->s0) : s * b - u;
  (void) hi, (void) dhi;
  if (!(da > 0 && db > 0))
    return 0;
  return s * V_at (q, s) * weight (q->tau, da, db) * bracket (q, s, b, u);
}

/* the outside slope's integrand at s in [0, s0] (X < 0 left of the
   contact) */
static double complex
slope_at (void *c, double s, double lo, double hi, double dlo,
          double dhi)
{
  const bctx *x = c;
  const istate *q = x->q;
  double u = x->u, b = beta_at (q, q->B, q->N1, s), ea, eb;
  (void) lo, (void) hi, (void) dlo;
  if (u > 0)
    ea = u + s, eb = dhi * slope_dd (q, q->B, q->N1, s, x->s0);
  else
    ea = dhi, eb = s * b - u;
  if (!(ea > 0 && eb > 0))
    return 0;
  return (u > 0 ? 1 : -1) * s * V_at (q, s) * weight (q->tau, ea, eb)
    * bracket (q, s, b, u);
}

/* Route B at u: Q (fine, coarse; Q may be NULL) and u + i Phi (fine,
   coarse).  Next to u = 0 the tractions' integrand has, beside the
   entering end s0, the other end's root at s = -u (or -u/beta): a
   distance of about |u| outside [s0, 1]. */
static void
route_superposition (double complex *Q, double complex *F, const istate *q,
                     double u)
{
  double complex S[2] = { 0, 0 }, P[2] = { 0, 0 };
  bctx c;
  c.q = q;
  c.u = u;
  /* at an end, or beyond it by a rounding (route A's nodes next to
     beta1), Q = 0 and the slope is the last one to enter */
  c.s0 = u <= 0 ? fmin (-u, 1) : entry (q, q->B, q->N1, u);
  if (Q && u > -1 && u < q->beta1)
    graded (S, q->r, traction_at, &c, c.s0, 1, fabs (u), 1);
  if (c.s0 > 0)
    piece (P, q->r, slope_at, &c, 0, c.s0);
  for (int j = 0; j < 2; j++)
    {
      if (Q)
        Q[j] = (q->L + I) * (q->T / ADH_PI) * S[j];
      F[j] = (1 - I * q->L) * P[j];
    }
}

/* F(v) = v + i Phi(v) for route A: Phi from the final state's stuck
   slopes, or (where it found none) from the superposition's. */
static double complex
F_final (const istate *q, double v)
{
  double k;
  if (v == 0)
    return 0;
  if (q->phi_b)
    {
      double complex F[2];
      route_superposition (NULL, F, q, v);
      return v + I * cimag (F[0]);
    }
  if (q->N2 == 0)
    k = v > 0 ? q->hp[2] : q->hp[3];
  else if (v > 0)
    k = cheb (q->Kp, q->N2, entry (q, q->BF, q->N2, v), 0, NULL, NULL);
  else
    k = cheb (q->Km, q->N2, fmin (-v, 1), 0, NULL, NULL);
  return v + I * v * k;
}

/* 1/z(v) from the distances to the ends */
static double complex
inv_z (double tau, double dl, double dr)
{
  return weight (-tau, dl, dr);
}

typedef struct
{
  const istate *q;
  double u, beta1;
  double complex Fu;
} actx;

/* (F(v) - F(u))/(z(v) (v - u)) on a piece of [-1, beta1] */
static double complex
formula_at (void *c, double v, double lo, double hi, double dlo,
            double dhi)
{
  const actx *x = c;
  double dl = lo == -1 ? dlo : 1 + v;
  double dr = hi == x->beta1 ? dhi : x->beta1 - v;
  double dvu = lo == x->u ? dlo : hi == x->u ? -dhi : v - x->u;
  if (!(dl > 0 && dr > 0) || dvu == 0)
    return 0;
  return (F_final (x->q, v) - x->Fu) * inv_z (x->q->tau, dl, dr) / dvu;
}

/* Route A at u on [-1, beta1] (beta1 the final state's): Q (fine,
   coarse), the pieces cut at 0 (Phi's kink) and at u, graded next to 0
   when u is near it (the difference quotient then varies on the scale
   |u| there). */
static void
route_formula (double complex *Q, const istate *q, double u, double beta1)
{
  double cut[4];
  int nc = 0;
  double complex S[2] = { 0, 0 };
  actx c;
  Q[0] = Q[1] = 0;
  if (u <= -1 || u >= beta1)
    return;
  c.q = q;
  c.u = u;
  c.beta1 = beta1;
  c.Fu = F_final (q, u);
  cut[nc++] = -1;
  if (u < 0)
    cut[nc++] = u, cut[nc++] = 0;
  else if (u > 0)
    cut[nc++] = 0, cut[nc++] = u;
  else
    cut[nc++] = 0;
  for (int k = 0; k < nc; k++)
    {
      double lo = cut[k], hi = k + 1 < nc ? cut[k + 1] : beta1;
      /* the piece that starts (u < 0) or ends (u > 0) at 0 away from u,
         and those that start or end at u next to an end of the contact
         (1/z's root just outside them) */
      if (u < 0 && lo == 0)
        graded (S, q->r, formula_at, &c, lo, hi, -u, 1);
      else if (u > 0 && hi == 0)
        graded (S, q->r, formula_at, &c, lo, hi, u, 0);
      else if (lo == u && lo != -1)
        graded (S, q->r, formula_at, &c, lo, hi, 1 + u, 1);
      else if (hi == u && hi != beta1)
        graded (S, q->r, formula_at, &c, lo, hi, beta1 - u, 0);
      else
        piece (S, q->r, formula_at, &c, lo, hi);
    }
  for (int j = 0; j < 2; j++)
    Q[j] = (I * q->T * q->T / (ADH_PI * ADH_PI)) * S[j]
      / inv_z (q->tau, 1 + u, beta1 - u);
}

/* The integration rule of the checks over [-1, 0] and [0, beta1] (the
   kink of Phi at 0): tanh-sinh, step 1/8, as the symmetric stresses'. */
#define CHECK_H 0.125
#define CHECK_K 26
#define CHECK_N (2 * (2 * CHECK_K + 1))

static void
check_rule (double *u, double *w, double beta1)
{
  adh_ts_node nd[2 * CHECK_K + 1];
  _adh_ts_nodes (nd, CHECK_K, CHECK_H);
  for (int i = 0; i <= 2 * CHECK_K; i++)
    {
      double y, ym, wt = CHECK_H * nd[i].weight / 2;
      _adh_ts_unit (&y, &ym, &nd[i]);
      u[i] = -y, w[i] = wt;
      u[2 * CHECK_K + 1 + i] = beta1 * y, w[2 * CHECK_K + 1 + i] = beta1 * wt;
    }
}

/* The O((a/h)^2) bracket's Chebyshev sums from its values at BR_N
   Chebyshev points of [0, 1], and their check at the BR_N + 1 points
   between (the ends included): ADH_EPREC if the sums miss the bracket
   by more than 1e-14 of its size there. */
static int
bracket_table (istate *q)
{
  double f[BR_N][6], big = 0, miss = 0;
  for (int j = 0; j < BR_N; j++)
    {
      double s = (1 + cos (ADH_PI * (j + 0.5) / BR_N)) / 2;
      int st = _adh_incl_bracket2 (f[j], s, beta_at (q, q->B, q->N1, s),
                                   q->tau, q->L, q->eps, q->e1, q->e2);
      if (st != ADH_OK)
        return st;
    }
  for (int m = 0; m < 6; m++)
    for (int k = 0; k < BR_N; k++)
      {
        double c = 0;
        for (int j = 0; j < BR_N; j++)
          c += f[j][m] * cos (ADH_PI * k * (j + 0.5) / BR_N);
        q->pc[m][k] = (k ? 2.0 : 1.0) * c / BR_N;
      }
  for (int j = 0; j <= BR_N; j++)
    {
      double s = (1 + cos (ADH_PI * j / BR_N)) / 2, p[6];
      int st = _adh_incl_bracket2 (p, s, beta_at (q, q->B, q->N1, s),
                                   q->tau, q->L, q->eps, q->e1, q->e2);
      if (st != ADH_OK)
        return st;
      for (int m = 0; m < 6; m++)
        {
          big = fmax (big, fabs (p[m]));
          miss = fmax (miss, fabs (p[m] - cheb (q->pc[m], BR_N, s, s, NULL,
                                                NULL)));
        }
    }
  return miss <= 1e-14 * big ? ADH_OK : ADH_EPREC;
}

/* The state of the stresses from the kept solution. */
static void
state_of (istate *q, const adh_incl_keep *k, double L)
{
  memset (q, 0, sizeof *q);
  q->tau = k->tau;
  q->L = L;
  q->eps = k->eps;
  q->T = cosh (0.5 * ADH_PI * k->tau);
  q->N1 = k->N1;
  q->N2 = k->N2;
  memcpy (q->hp, k->hp, sizeof q->hp);
  if (q->N1)
    q->V = k->inc, q->B = k->inc + q->N1;
  if (q->N2 && k->final)
    q->Kp = k->fin, q->Km = k->fin + q->N2, q->BF = k->fin + 2 * q->N2;
  q->phi_b = q->N2 && !k->final;
  q->beta1 = beta_at (q, q->B, q->N1, 1);
  rule (q->r);
}

/* The O((a/h)^2) model's two states, each the increments of one
   discretisation with its bracket (q at N1, q2 at N2): q->alt = q2 takes
   route A's place. */
static int
state_o2 (istate *q, istate *q2, const adh_incl_keep *k, double L)
{
  int st;
  state_of (q, k, L);
  q->Kp = q->Km = q->BF = NULL;
  q->phi_b = 0;
  q->o2 = 1, q->e1 = k->e1, q->e2 = k->e2;
  *q2 = *q;
  q2->N1 = k->N2;
  q2->V = k->fin, q2->B = k->fin + k->N2;
  q2->beta1 = beta_at (q2, q2->B, q2->N1, 1);
  q2->N2 = 0;
  q->alt = q2;
  if ((st = bracket_table (q)) != ADH_OK)
    return st;
  return bracket_table (q2);
}

/* u on [-1, beta1] of the grid's v in [-1, 1] */
static double
at (double v, double beta1)
{
  return v == 1 ? beta1 : -1 + (1 + beta1) * (v + 1) / 2;
}

/* the inclined load's checks, and the stresses' digits */
static int
check_args (const adh_strip *s, const mpq_t L, const mpq_t a, int digits)
{
  int st = adh_strip_check_inclined (s, L, a, 1);
  if (st != ADH_OK)
    return st;
  if (s->model == ADH_STRIP_STRIP)
    return _adh_fail (ADH_ERANGE,
                      "the inclined stresses: solved for the half-plane, "
                      "(1.4) and the O((a/h)^2) model, not yet for %s",
                      _adh_strip_model_words (s->model));
  if (digits < 1 || digits > ADH_STRIP_STRESS_DIGITS_LIMIT)
    return _adh_fail (ADH_ELIMIT, "digits: %d is beyond the limit of the "
                      "stresses (1 to %d)", digits,
                      ADH_STRIP_STRESS_DIGITS_LIMIT);
  return ADH_OK;
}

int
adh_strip_check_stress_inclined (const adh_strip *s, const mpq_t L,
                                 const mpq_t a, long points, int digits)
{
  int st = check_args (s, L, a, digits);
  return st == ADH_OK ? adh_strip_stress_grid (NULL, points) : st;
}

/* The values at the user's points and the check rule's: QA, QB, their
   estimates; FB the superposition's u + i Phi. */
typedef struct
{
  double complex QA[2], QB[2], FB[2], FA;
  double u;
} ipoint;

static void
evaluate (ipoint *p, const istate *q, double uB, double uA, double beta1A)
{
  p->u = uB;
  route_superposition (p->QB, p->FB, q, uB);
  if (q->alt)
    {
      /* the O((a/h)^2) model: the superposition of the other
         discretisation in route A's place */
      double complex F[2];
      route_superposition (p->QA, F, q->alt, uA);
      p->FA = F[0];
      return;
    }
  route_formula (p->QA, q, uA, beta1A);
  p->FA = F_final (q, uA);
}

/* Both routes at the n points u and the rule's nodes ru, and the
   errors: the routes' difference and each one's two steps, absolute
   over the points asked (as the symmetric stresses'), weighted by the
   rule over its nodes (for the check of the load); *slip how far the
   superposed normal slope is from the stuck one, x/R. */
static int
errors (int *dig, double *E, double *Ep, double *Eint, double *slip,
        ipoint *pt, const istate *q, const double *u, long n,
        const double *ru, const double *rw, double beta1A, int digits)
{
  double qmax = 0;
  *E = *Ep = *Eint = *slip = 0;
  for (long i = 0; i < n + CHECK_N; i++)
    {
      ipoint *p = &pt[i];
      double e, ep;
      if (i < n)
        evaluate (p, q, at (u[i], q->beta1), at (u[i], beta1A), beta1A);
      else
        evaluate (p, q, ru[i - n], ru[i - n] * (ru[i - n] > 0
                                                ? beta1A / q->beta1 : 1),
                  beta1A);
      e = fmax (cabs (p->QA[0] - p->QB[0]),
                fmax (cabs (p->QA[0] - p->QA[1]), cabs (p->QB[0] - p->QB[1])));
      ep = fmax (fabs (cimag (p->FA) - cimag (p->FB[0])),
                 cabs (p->FB[0] - p->FB[1]));
      /* a value that is not a number is no digit (fmax would drop it):
         the call refuses */
      if (!isfinite (cabs (p->QA[0]) + cabs (p->QA[1]) + cabs (p->QB[0])
                     + cabs (p->QB[1]) + cabs (p->FA) + cabs (p->FB[0])
                     + cabs (p->FB[1])))
        return ADH_EPREC;
      *slip = fmax (*slip, fabs (creal (p->FB[0]) - p->u));
      if (i < n)
        {
          *E = fmax (*E, e), *Ep = fmax (*Ep, ep);
          qmax = fmax (qmax, cabs (p->QB[0]));
        }
      else
        *Eint += rw[i - n] * e;
    }
  *dig = _adh_strip_digits_at (qmax, *E, digits);
  return ADH_OK;
}

/* Is it the routes' difference that limits the digits (rather than a
   route's own two steps)? */
static int
routes_limit (const ipoint *pt, long n, double E)
{
  for (long i = 0; i < n; i++)
    if (cabs (pt[i].QA[0] - pt[i].QB[0]) >= E)
      return 1;
  return 0;
}

int
adh_strip_stress_inclined (double *X, double *Q1, double *Q2, double *Phi,
                           int *d1, int *d2, int *dphi,
                           adh_strip_result *res, adh_strip *s,
                           const mpq_t L, const mpq_t a, const double *u,
                           long n, int digits)
{
  adh_strip_result dummy, r;
  adh_incl_keep keep;
  adh_ball b, P1, P2;
  istate *q = NULL, *q2 = NULL;
  ipoint *pt = NULL;
  double rw[CHECK_N], ru[CHECK_N], E = 0, Ep = 0, Eint = 0, slip = 0,
    beta1A, G;
  char w[96];
  int st;

  if (res == NULL)
    res = &dummy;
  memset (res, 0, sizeof *res);
  if ((st = check_args (s, L, a, digits)) != ADH_OK
      || (st = _adh_strip_check_points (u, n, "x from -a to b")) != ADH_OK)
    return st;
  memset (&keep, 0, sizeof keep);
  adh_ball_init (&b, 64);
  adh_ball_init (&P1, 64);
  adh_ball_init (&P2, 64);
  /* the load's solution, a few digits beyond the stresses' (the routes
     below measure what it leaves), or as many as its collocations
     confirm if that is still more than asked */
  st = _adh_incl_solve (&b, &P1, &P2, &r, s, L, a, digits + 4, &keep);
  if (st == ADH_ELIMIT && r.digits > digits)
    st = _adh_incl_solve (&b, &P1, &P2, &r, s, L, a, r.digits, &keep);
  if (st == ADH_ELIMIT)
    st = _adh_fail (ADH_ELIMIT,
                    "the inclined stresses at %s: the inclined load's "
                    "collocations confirm %d digits, and the stresses need "
                    "one more than they print: %s",
                    _adh_strip_where (w, sizeof w, s, a), r.digits,
                    r.digits > 1 ? "ask for fewer digits" : "no digit stands");
  q = malloc (sizeof *q);
  q2 = malloc (sizeof *q2);
  pt = malloc ((size_t) (n + CHECK_N) * sizeof *pt);
  if (st == ADH_OK && (q == NULL || q2 == NULL || pt == NULL))
    st = _adh_fail (ADH_ENOMEM, "stress: out of memory");
  if (st != ADH_OK)
    goto out;
  if (keep.o2)
    {
      if ((st = state_o2 (q, q2, &keep, mpq_get_d (L))) != ADH_OK)
        {
          st = _adh_fail (st, "the inclined stresses at %s: the "
                          "O((a/h)^2) bracket is not resolved in double",
                          _adh_strip_where (w, sizeof w, s, a));
          goto out;
        }
      beta1A = q2->beta1;
    }
  else
    {
      state_of (q, &keep, mpq_get_d (L));
      beta1A = q->BF ? beta_at (q, q->BF, q->N2, 1) : q->beta1;
    }
  {
    /* G = P_2/(m a^2/(2R)): the scale from the exact inputs */
    adh_ball f;
    adh_ball_init (&f, 64);
    _adh_strip_scale (&f, s, a, 80);
    G = mpfr_get_d (P2.mid, MPFR_RNDN) / mpfr_get_d (f.mid, MPFR_RNDN);
    adh_ball_clear (&f);
  }
  check_rule (ru, rw, q->beta1);
  /* near tau = 0 the final state's (2.7) is singular in k_+- (its
     determinant ~ tau) and fixes the slopes less well than the
     stresses need: route A then takes Phi from the superposition (the
     basis says so) */
  st = errors (&res->digits, &E, &Ep, &Eint, &slip, pt, q, u, n, ru, rw,
               beta1A, digits);
  if (st == ADH_OK && res->digits < digits && !q->phi_b && !q->alt
      && routes_limit (pt, n, E))
    {
      q->phi_b = 1;
      q->Kp = q->Km = q->BF = NULL;
      beta1A = q->beta1;
      st = errors (&res->digits, &E, &Ep, &Eint, &slip, pt, q, u, n, ru, rw,
                   beta1A, digits);
    }
  if (st != ADH_OK)
    {
      st = _adh_fail (ADH_EPREC,
                      "the inclined stresses at %s: a route gave no "
                      "number", _adh_strip_where (w, sizeof w, s, a));
      goto out;
    }
  res->routes = keep.N1 ? ADH_STRIP_ROUTE_COLLOCATION
    | ADH_STRIP_ROUTE_SUPERPOSITION | ADH_STRIP_ROUTE_QUADRATURE
    : ADH_STRIP_ROUTE_CLOSED | ADH_STRIP_ROUTE_SUPERPOSITION
    | ADH_STRIP_ROUTE_QUADRATURE;
  if (q->BF)
    res->routes |= ADH_STRIP_ROUTE_FINAL_STATE;
  /* with Phi from route B the formula checks the tractions, not the
     solution: two discretisations of one solution (and the O((a/h)^2)
     model's two are the superposition's alone) */
  res->basis = q->phi_b || q->alt ? ADH_STRIP_DISCRETISATIONS
    : ADH_STRIP_ROUTES;
  res->degree = r.degree;
  if (res->digits < digits)
    {
      if (res->digits > 0)
        st = _adh_fail (ADH_ELIMIT, "the inclined stresses at %s: the routes "
                        "confirm %d digits of the stresses here, not %d",
                        _adh_strip_where (w, sizeof w, s, a), res->digits,
                        digits);
      else
        st = _adh_fail (ADH_ELIMIT, "the inclined stresses at %s: the routes "
                        "confirm no digit of the stresses here",
                        _adh_strip_where (w, sizeof w, s, a));
      goto out;
    }
  {
    double I1 = 0, I2 = 0, tol = 4 * Eint + 1e-11 * fabs (G);
    for (int k = 0; k < CHECK_N; k++)
      {
        I1 += rw[k] * creal (pt[n + k].QB[0]);
        I2 += rw[k] * cimag (pt[n + k].QB[0]);
      }
    /* int q_2 = P_2, int q_1 = L P_2: int Q = (L + i) G/2 */
    if (!(fabs (I2 - G / 2) <= tol && fabs (I1 - q->L * G / 2) <= tol))
      {
        st = _adh_fail (ADH_EPREC,
                        "the inclined stresses at %s: the stresses do "
                        "not integrate to the load (int q_2/P_2 - 1 = %.2e, "
                        "int q_1/P_2 - L = %.2e)",
                        _adh_strip_where (w, sizeof w, s, a),
                        2 * I2 / G - 1, 2 * I1 / G - q->L);
        goto out;
      }
    if (!(slip <= pow (10.0, -(digits + 1)) * q->beta1))
      {
        st = _adh_fail (ADH_EPREC,
                        "the inclined stresses at %s: the superposed "
                        "increments do not keep the stuck normal slope x/R "
                        "(off by %.2e of a/R)",
                        _adh_strip_where (w, sizeof w, s, a), slip);
        goto out;
      }
  }
  for (long i = 0; i < n; i++)
    {
      double complex Q = pt[i].QB[0];
      double ph = cimag (pt[i].FB[0]);
      int k1 = _adh_strip_digits_at (creal (Q), E, digits);
      int k2 = _adh_strip_digits_at (cimag (Q), E, digits);
      int kp = _adh_strip_digits_at (ph, Ep, digits);
      if (X)
        X[i] = pt[i].u;
      Q1[i] = k1 > 0 ? creal (Q) : 0;
      Q2[i] = k2 > 0 ? cimag (Q) : 0;
      if (Phi)
        Phi[i] = kp > 0 ? ph : 0;
      if (d1)
        d1[i] = k1;
      if (d2)
        d2[i] = k2;
      if (dphi)
        dphi[i] = kp;
    }
  st = ADH_OK;
out:
  _adh_incl_keep_clear (&keep);
  adh_ball_clear (&b);
  adh_ball_clear (&P1);
  adh_ball_clear (&P2);
  free (q);
  free (q2);
  free (pt);
  return st;
}
