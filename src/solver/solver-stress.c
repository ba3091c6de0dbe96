/* solver-stress.c -- the contact stresses of the superposition solver
   (adhcoef_solver.h, adh_solver_stress_Q).

   The increment of half-width c carries the traction (1/c) W(x/c)
   phi(x/c; c/h) per unit of dP_2 (solver-punch.c; int = i), and points
   with |x| > c are not yet in contact, so with a = 1 and
   w(c) = (m/R) c sum_j W_j T_j(2c - 1),
       Q(xi) = q(xi)/(m/R) = int_|xi|^1 sum_j W_j T_j(2c - 1)
                                      W(xi/c) phi(xi/c; c eta) dc,
   where, with sigma = xi/c,
       W(sigma) = c/sqrt((c - xi)(c + xi)) e^(i (tau/2) ln((c - xi)/(c + xi)))
   is taken from c - xi, which the rules give without cancellation.  The
   integrand has the increment's edge factor (c - xi)^(-1/2 + i tau/2) at
   the lower end and is smooth at c = 1; a tanh-sinh rule absorbs the
   end (_adh_sv_traction says how small xi is handled).  As xi -> 1 the range shrinks and Q vanishes like
   (1 - xi)^(1/2 + i tau/2) w(1): the smooth punch's contact stresses
   vanish at the edges.  q_1 is odd and q_2 even (P_1 = 0): Q(-xi) =
   -conj Q(xi). */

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
#include "solver/impl.h"

#define SV_PI 3.14159265358979323846264338327950288L

/* The integrand at c, with c - xi given accurately; b is scratch. */
static sv_cplx
integrand (const sv_sol *s, sv_cplx *b, sv_real xi, sv_real c, sv_real cmx)
{
  const sv_punch *p = &s->p;
  int N1 = p->N + 1;
  sv_real x2 = 2 * c - 1, t0 = 1, t1 = x2, t2, wc, sig;
  sv_cplx W, phi;

  /* w(c)/c */
  wc = s->W[0] + (s->J > 1 ? s->W[1] * x2 : 0);
  for (int j = 2; j < s->J; j++)
    {
      t2 = 2 * x2 * t1 - t0;
      t0 = t1;
      t1 = t2;
      wc += s->W[j] * t1;
    }
  {
    sv_real cpx = c + xi, ph = p->sm->tau / 2 * logl (cmx / cpx);
    W = c / sqrtl (cmx * cpx) * (cosl (ph) + I * sinl (ph));
  }
  _adh_sv_punch_phi (b, p, c * p->eta);
  sig = xi / c;
  phi = b[0];
  t0 = 1;
  t1 = sig;
  if (N1 > 1)
    phi += b[1] * sig;
  for (int n = 2; n < N1; n++)
    {
      t2 = 2 * sig * t1 - t0;
      t0 = t1;
      t1 = t2;
      phi += b[n] * t1;
    }
  return wc * W * phi;
}

/* tanh-sinh of step ht on [xi, hi], singular at xi */
static sv_cplx
rule_ts (const sv_sol *s, sv_real xi, sv_real hi, sv_real ht)
{
  int nt = (int) ceill (4.3L / ht);
  sv_real L = hi - xi;
  sv_cplx Q = 0;
  for (int l = -nt; l <= nt; l++)
    {
      sv_real t = l * ht, u = SV_PI / 2 * sinhl (t), ch = coshl (u);
      sv_real cmx = L / (1 + expl (-2 * u)), omc = L / (1 + expl (2 * u));
      sv_real wt = ht * SV_PI / 2 * coshl (t) * L / (2 * ch * ch);
      sv_real c = (u > 0) ? hi - omc : xi + cmx;
      if (wt == 0 || cmx == 0 || omc == 0)
        continue;
      Q += wt * integrand (s, s->p.b, xi, c, cmx);
    }
  return Q;
}

/* With xi > 0 small the integrand changes on the scale xi near c = xi,
   which one tanh-sinh rule on [xi, 1] does not resolve (at xi = 1e-4 it
   loses 12 digits of the 19): [xi, 2 xi] gets the tanh-sinh rule for the
   edge factor, and [2 xi, 1] panels [A, 2A] with Gauss-Legendre, the
   nearest singularity (c = xi) then at least half a width before each
   panel, where d.pq = 20 nodes converge like (2 + sqrt 3)^-40 = 1e-23. */
sv_cplx
_adh_sv_traction (const sv_sol *s, sv_real xi)
{
  sv_cplx Q;
  sv_real A;

  if (!(xi < 1))
    return 0;
  if (xi == 0 || xi >= 0.25L)
    return rule_ts (s, xi, 1, s->d.hc);
  Q = rule_ts (s, xi, 2 * xi, s->d.hc);
  for (A = 2 * xi; A < 1; A *= 2)
    {
      sv_real B = (2 * A < 1) ? 2 * A : 1, hw = (B - A) / 2;
      for (int i = 0; i < s->d.pq; i++)
        {
          sv_real c = A + hw * (1 + s->gx[i]);
          /* c - xi = (A - xi) + (c - A), both exact enough */
          Q += hw * s->gw[i] * integrand (s, s->p.b, xi, c,
                                          (A - xi) + hw * (1 + s->gx[i]));
        }
    }
  return Q;
}

/* |u| and its index, for the order by |u| */
typedef struct
{
  double au;
  long i;
} sv_pt;

static int
pt_cmp (const void *a, const void *b)
{
  const sv_pt *x = a, *y = b;
  if (x->au != y->au)
    return x->au < y->au ? -1 : 1;
  return (x->i > y->i) - (x->i < y->i);
}

/* Q at n points for one level; *qmax = max |Q|.  The traction is found
   at |u| and mirrored, so u and -u (the CLI's points are symmetric) need
   it once: ord, the points in the order of |u| (made once for both
   levels), gives each |u| its computation, shared by the points that
   have it.  The values are those of one computation per point. */
static void
at_points (sv_cplx *Q, sv_real *qmax, const sv_sol *s, const double *u,
           const sv_pt *ord, long n)
{
  *qmax = 0;
  for (long k = 0; k < n; k++)
    Q[ord[k].i] = (k > 0 && ord[k].au == ord[k - 1].au)
      ? Q[ord[k - 1].i] : _adh_sv_traction (s, fabsl ((sv_real) u[ord[k].i]));
  for (long i = 0; i < n; i++)
    {
      sv_cplx q = Q[i];
      /* q_1 is odd: 0 at the centre, not the rule's 1e-22 */
      if (u[i] == 0)
        q = cimagl (q) * I;
      else if (u[i] < 0)
        q = (0 - creall (q)) + cimagl (q) * I;   /* 0 - 0 is +0 */
      Q[i] = q;
      if (cabsl (q) > *qmax)
        *qmax = cabsl (q);
    }
}

int
adh_solver_stress_Q (double *q1, double *q2, int *digits_confirmed,
                     const adh_material *m, adh_solver_kernel model, const mpq_t eta,
                     const double *u, long n, int digits)
{
  sv_mat sm;
  sv_real e, qmax = 0;
  sv_disc d;
  sv_sol s0, s1;
  sv_cplx *buf, *Q0, *Q1, *t;
  sv_pt *ord;
  int st, conf = 0, L;

  if (digits < 1 || digits > ADH_SOLVER_STRESS_DIGITS_LIMIT || n < 1)
    return ADH_ELIMIT;
  for (long i = 0; i < n; i++)
    if (!(u[i] >= -1 && u[i] <= 1))
      return ADH_ERANGE;
  if ((st = _adh_sv_args (&sm, &e, &model, m, model, eta)) != ADH_OK)
    return st;
  buf = malloc (sizeof (sv_cplx) * 2 * (size_t) n);
  ord = malloc (sizeof (sv_pt) * (size_t) n);
  if (buf == NULL || ord == NULL)
    {
      free (buf);
      free (ord);
      return ADH_ENOMEM;
    }
  for (long i = 0; i < n; i++)
    {
      ord[i].au = fabs (u[i]);
      ord[i].i = i;
    }
  qsort (ord, (size_t) n, sizeof *ord, pt_cmp);
  Q0 = buf;
  Q1 = buf + n;
  _adh_sv_disc_level (&d, model, e, 0);
  if ((st = _adh_sv_solve (&s0, &sm, model, e, &d)) != ADH_OK)
    {
      free (buf);
      free (ord);
      return st;
    }
  at_points (Q0, &qmax, &s0, u, ord, n);
  for (L = 1; L <= 3; L++)
    {
      sv_real dmax = 0, r;
      _adh_sv_disc_level (&d, model, e, L);
      if ((st = _adh_sv_solve (&s1, &sm, model, e, &d)) != ADH_OK)
        break;
      at_points (Q1, &qmax, &s1, u, ord, n);
      for (long i = 0; i < n; i++)
        if (cabsl (Q1[i] - Q0[i]) > dmax)
          dmax = cabsl (Q1[i] - Q0[i]);
      /* digits of max |Q| the two levels agree on, as _adh_sv_agree */
      r = (qmax > 0) ? dmax / qmax : 0;
      conf = (r == 0) ? 19 : (int) floorl (-log10l (r)) - 1;
      conf = conf < 0 ? 0 : (conf > 19 ? 19 : conf);
      if (conf > adh_solver_digits_carried ((double) e))
        conf = adh_solver_digits_carried ((double) e);
      _adh_sv_sol_clear (&s0);
      s0 = s1;
      t = Q0;
      Q0 = Q1;
      Q1 = t;
      if (conf >= digits)
        break;
    }
  _adh_sv_sol_clear (&s0);
  if (st == ADH_OK)
    {
      /* Q0 is the finer level's now */
      for (long i = 0; i < n; i++)
        {
          q1[i] = (double) creall (Q0[i]);
          q2[i] = (double) cimagl (Q0[i]);
        }
      if (digits_confirmed != NULL)
        *digits_confirmed = conf;
      if (conf < digits)
        st = ADH_EPREC;
    }
  free (buf);
  free (ord);
  return st;
}
