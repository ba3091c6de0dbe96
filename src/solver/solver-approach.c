/* solver-approach.c -- the approach d of the superposition solver
   (adhcoef_solver.h, adh_solver_approach).

   The increment of half-width c is the stick flat punch with unit load
   (solver-punch.c): traction Q(sigma) = c q(c sigma) = W phi, int Q = i.
   It moves the punch down by delta(c), the displacement of y = h at
   x = 0 (the punch is rigid: every point of the increment's contact moves
   alike), and with the model's kernels
       m delta = int Q_2 k_2(eps sigma) dsigma
                 - int Q_1 chi k_12(eps sigma) dsigma,      eps = c/h,
   (docs/math.md, "The approach"), which with k_2 = -ln|z| + c_2 + R_2
   and chi k_12 = chi (pi/2) sgn z + P (solver-kernel.c) is
       m delta = -ln eps + Dt(eps),
       Dt = c_2 - int Q_2 ln|sigma| + int Q_2 R_2(eps sigma)
            - chi (pi/2) int Q_1 sgn sigma - int Q_1 P(eps sigma).
   Q_2 is even and Q_1 odd, so the two integrals with a singular weight
   are twice their halves on (0, 1), where sigma = th u turns W dsigma
   into sech(u) e^(-i tau u) du and u = exp((pi/2) sh t) (exp-sinh) takes
   ln th u's end at u = 0 and the decay at infinity, with a quarter of
   the punch's step (at its full step the displacement had 9 digits
   where the load had 17; at a quarter, both 17); the smooth ones use
   the punch's own rule.  Dt is smooth in eps: it is found at the punch's
   Chebyshev nodes in eps and interpolated like phi.  Then, the punch
   going down by delta(c) dP_2 per increment,
       d = int_0^a w(c) delta(c) dc,   dP_2/dd = 1/delta(a),
   and in the solver's units (a = 1, m/R = 1) Gd = d/(a^2/(2R)) =
   2 int_0^1 w Delta dc, Delta = m delta, by a tanh-sinh rule in c (w Delta
   ~ c ln c at 0).  In the half-plane limit Dt is the closed form's
   c_2 - (2T/pi) Lambda_c - chi T gamma_0 (tests/strip/t-approach.c). */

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

/* sum b_n T_n for b_n = i br_n (n even), br_n (n odd): the complex sum's
   nonzero halves alone, in its order (the same bits; the products with
   the zero parts only add exact zeros). */
static sv_cplx
cheb_sum (const sv_real *br, const sv_real *T, int N1)
{
  sv_real fr = 0, fi = 0;
  int n = 0;
  for (; n + 1 < N1; n += 2)
    {
      fi += br[n] * T[n];
      fr += br[n + 1] * T[n + 1];
    }
  if (n < N1)
    fi += br[n] * T[n];
  return sv_cplx_make (fr, fi);
}

/* Dt at one eps node: br the punch's phi coefficients there (b_n =
   i br_n for even n, br_n for odd n). */
static sv_real
dtil_at (const sv_punch *p, const sv_real *br, sv_real *T, sv_real eps,
         sv_real hs)
{
  const sv_kernel *k = p->k;
  int N1 = p->N + 1, nt = (int) ceill (6.0L / hs);
  sv_real Iln = 0, Isg = 0, IR = 0, IP = 0;

  /* the halves on (0, 1): u = exp((pi/2) sh t) */
  for (int l = -nt; l <= nt; l++)
    {
      sv_real t = l * hs, u = expl (SV_PI / 2 * sinhl (t));
      sv_real w = hs * SV_PI / 2 * coshl (t) * u / coshl (u), sg, lth;
      sv_cplx f, Q;
      if (w == 0 || u > 60 || u < 1e-300L)
        continue;
      sg = tanhl (u);
      /* ln th u = ln(1 - 2/(e^(2u) + 1)), its e^-2u kept for large u */
      lth = u > 0.5L ? log1pl (-2 / (expl (2 * u) + 1)) : logl (sg);
      T[0] = 1;
      if (N1 > 1)
        T[1] = sg;
      for (int n = 2; n < N1; n++)
        T[n] = 2 * sg * T[n - 1] - T[n - 2];
      f = cheb_sum (br, T, N1);
      Q = w * (cosl (p->sm->tau * u) - I * sinl (p->sm->tau * u)) * f;
      Iln += 2 * cimagl (Q) * lth;
      Isg += 2 * creall (Q);
    }
  /* the smooth ones on the punch's rule */
  for (int l = 0; l < p->A.n; l++)
    {
      sv_cplx Q;
      sv_real R2, P;
      Q = p->A.E[l] * cheb_sum (br, p->A.Tn + (size_t) l * N1, N1);
      _adh_sv_kernel_eval_int (&R2, &P, k, eps * p->A.sig[l]);
      IR += cimagl (Q) * R2;
      IP += creall (Q) * P;
    }
  return k->c2k - Iln + IR - p->sm->chi * SV_PI / 2 * Isg - IP;
}

/* Dt at eps, barycentric in the eps nodes (as _adh_sv_punch_phi). */
static sv_real
dtil_interp (const sv_punch *p, const sv_real *dt, sv_real eps)
{
  sv_real num = 0, den = 0;
  for (int m = 0; m < p->M; m++)
    {
      sv_real d = eps - p->eps[m], f;
      if (d == 0)
        return dt[m];
      f = p->bw[m] / d;
      num += f * dt[m];
      den += f;
    }
  return num / den;
}

int
_adh_sv_approach (sv_real *Gd, sv_real *Delta, const sv_sol *s)
{
  const sv_punch *p = &s->p;
  int N1 = p->N + 1, nt = (int) ceill (4.3L / s->d.hc);
  sv_real *dt, g = 0;

  if (p->M == 0)
    return ADH_ERANGE;   /* the half-plane has no approach */
  dt = malloc (sizeof (sv_real) * (size_t) (p->M + N1));
  if (dt == NULL)
    return ADH_ENOMEM;
  for (int m = 0; m < p->M; m++)
    dt[m] = dtil_at (p, p->beta + (size_t) m * N1, dt + p->M, p->eps[m],
                     s->d.hs / 4);
  for (int l = -nt; l <= nt; l++)
    {
      sv_real t = l * s->d.hc, u = SV_PI / 2 * sinhl (t), ch = coshl (u);
      sv_real c = 1 / (1 + expl (-2 * u));
      sv_real wc = s->d.hc * SV_PI / 2 * coshl (t) / (2 * ch * ch);
      sv_real x2 = 2 * c - 1, t0 = 1, t1 = x2, t2, w;
      if (wc == 0 || c == 0)
        continue;
      /* w(c) = c sum_j W_j T_j(2c - 1) */
      w = s->W[0] + (s->J > 1 ? s->W[1] * x2 : 0);
      for (int j = 2; j < s->J; j++)
        {
          t2 = 2 * x2 * t1 - t0;
          t0 = t1;
          t1 = t2;
          w += s->W[j] * t1;
        }
      w *= c;
      g += wc * w * (-logl (c * p->eta) + dtil_interp (p, dt, c * p->eta));
    }
  *Gd = 2 * g;
  *Delta = -logl (p->eta) + dtil_interp (p, dt, p->eta);
  free (dt);
  return ADH_OK;
}
