/* solver.c -- the load of the adhesive parabolic punch by incremental
   superposition (adhcoef_solver.h, "The load by incremental
   superposition").

   The contact [-c, c] grows from 0 to a; stuck points keep u' and v', so
   the increment dP_2 = w(c) dc is the stick flat punch of half-width c
   (solver-punch.c), and the point x = a, entering at c = a, must then have
   v'(a) = g'(a) = a/R:
       m a/R = int_0^a w(c) K(a, c) dc,   P_2(a) = int_0^a w(c) dc,
   a Volterra equation of the first kind, K = m dv'/dP_2 outside the
   increment (cos theta/sqrt(a^2 - c^2) for the half-plane).  With lengths
   scaled by the final a and w = (m/R) c sum_j W_j T_j(2c - 1), it is
   collocated at J Chebyshev points of (0, 1]; each row's integral over
   c in (0, x) is a tanh-sinh rule, which absorbs the kernel's
   (x - c)^(-1/2 +- i tau/2) end.  Then G = P_2/(m a^2/(2R)) =
   2 sum_j W_j int_0^1 t T_j(2t - 1) dt.

   Two discretisations that differ in every parameter (degrees, nodes in
   eps, quadrature steps) are compared; the digits they agree on are the
   ones returned, and a request beyond them is refused. */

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
#include "solver/impl.h"

#define SV_PI 3.14159265358979323846264338327950288L

/* int_{-1}^{1} T_j */
static sv_real
cheb_int (int j)
{
  return (j % 2) ? 0 : 2.0L / (1 - (sv_real) j * j);
}

sv_real
_adh_sv_G_of (const sv_real *W, int J)
{
  /* int_0^1 t T_j(2t - 1) dt = (int s T_j + int T_j)/4 on [-1, 1] */
  sv_real g = 0;
  for (int j = 0; j < J; j++)
    {
      sv_real st1 = (j == 0) ? 0 : (cheb_int (j + 1) + cheb_int (j - 1)) / 2;
      g += W[j] * (st1 + cheb_int (j)) / 4;
    }
  return 2 * g;
}

int
_adh_sv_solve (sv_sol *sol, const sv_mat *sm, int model, sv_real eta,
          const sv_disc *d)
{
  sv_kernel *k = &sol->k;
  sv_punch *p = &sol->p;
  int J = d->J, st, nt = (int) ceill (4.3L / d->hc);
  sv_real *A = NULL, *b = NULL;

  sol->W = NULL;
  sol->J = J;
  sol->d = *d;
  _adh_sv_gauss_legendre (sol->gx, sol->gw, d->pq);
  if ((st = _adh_sv_kernel_init (k, sm, model, eta, d)) != ADH_OK)
    return st;
  if ((st = _adh_sv_punch_init (p, sm, k, eta, d)) != ADH_OK)
    {
      _adh_sv_kernel_clear (k);
      return st;
    }
  A = malloc (sizeof (sv_real) * (size_t) J * (size_t) (J + 1));
  st = ADH_ENOMEM;
  if (A == NULL)
    goto done;
  b = A + (size_t) J * J;
  for (int i = 0; i < J; i++)
    {
      sv_real x = (1 + cosl ((2 * i + 1) * SV_PI / (2 * J))) / 2;
      sv_real *row = A + (size_t) i * J;
      for (int j = 0; j < J; j++)
        row[j] = 0;
      b[i] = x;
      for (int l = -nt; l <= nt; l++)
        {
          sv_real t = l * d->hc, u = SV_PI / 2 * sinhl (t), ch = coshl (u);
          sv_real c = x / (1 + expl (-2 * u)), xmc = x / (1 + expl (2 * u));
          sv_real wc = d->hc * SV_PI / 2 * coshl (t) * x / (2 * ch * ch);
          sv_real f, s = 2 * c - 1, t0 = 1, t1 = s, t2;
          if (wc == 0 || c == 0 || xmc == 0)
            continue;
          f = wc * c * _adh_sv_punch_kernel (p, x, c, xmc);
          row[0] += f;
          if (J > 1)
            row[1] += f * s;
          for (int j = 2; j < J; j++)
            {
              t2 = 2 * s * t1 - t0;
              t0 = t1;
              t1 = t2;
              row[j] += f * t1;
            }
        }
    }
  {
    /* solve (Gaussian elimination, partial pivoting) */
    for (int c = 0; c < J; c++)
      {
        int q = c;
        for (int r = c + 1; r < J; r++)
          if (fabsl (A[r * J + c]) > fabsl (A[q * J + c]))
            q = r;
        if (A[q * J + c] == 0)
          {
            st = ADH_EPREC;
            goto done;
          }
        for (int j = 0; j < J && q != c; j++)
          {
            sv_real t = A[c * J + j];
            A[c * J + j] = A[q * J + j];
            A[q * J + j] = t;
          }
        if (q != c)
          {
            sv_real t = b[c];
            b[c] = b[q];
            b[q] = t;
          }
        for (int r = c + 1; r < J; r++)
          {
            sv_real f = A[r * J + c] / A[c * J + c];
            for (int j = c; j < J; j++)
              A[r * J + j] -= f * A[c * J + j];
            b[r] -= f * b[c];
          }
      }
    for (int r = J - 1; r >= 0; r--)
      {
        sv_real s = b[r];
        for (int j = r + 1; j < J; j++)
          s -= A[r * J + j] * b[j];
        b[r] = s / A[r * J + r];
      }
  }
  sol->G = _adh_sv_G_of (b, J);
  /* b (the W_j) moves to the front of A's block, which sol keeps */
  memmove (A, b, sizeof (sv_real) * (size_t) J);
  sol->W = A;
  A = NULL;
  st = ADH_OK;
done:
  free (A);
  if (st != ADH_OK)
    {
      _adh_sv_punch_clear (p);
      _adh_sv_kernel_clear (k);
    }
  return st;
}

void
_adh_sv_sol_clear (sv_sol *sol)
{
  free (sol->W);
  sol->W = NULL;
  _adh_sv_punch_clear (&sol->p);
  _adh_sv_kernel_clear (&sol->k);
}

int
_adh_sv_load_G (sv_real *G, const sv_mat *sm, int model, sv_real eta,
           const sv_disc *d)
{
  sv_sol sol;
  int st = _adh_sv_solve (&sol, sm, model, eta, d);
  if (st != ADH_OK)
    return st;
  *G = sol.G;
  _adh_sv_sol_clear (&sol);
  return ADH_OK;
}
