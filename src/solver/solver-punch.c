/* solver-punch.c -- the increments of the superposition: the stick flat
   punch on [-c, c] with unit normal load, and the field it produces
   outside (impl.h).

   In sigma = x/c, with Q(sigma) = c q(c sigma) (int Q = i, q = q_1 + i q_2)
   and eps = c/h, the derivative form of (1.1) times c is
     c m (v' + i u') = T[Q](y) + eps int [-Q_1 rho + Q_2 r_2 - i Q_2 rho
                                           - i Q_1 r_1](eps (sigma - y)) dsigma,
     T[Q](y) = -pi chi Q(y) + i int Q(sigma)/(sigma - y) dsigma,
   and the stick condition is that this vanishes on (-1, 1).  With the
   weight W = (1 - sigma)^alpha (1 + sigma)^beta, alpha = -1/2 + i tau/2,
   beta = conj(alpha), T[W] = 0 on (-1, 1) (Plemelj: the jump ratio of
   (z - 1)^alpha (z + 1)^beta is -e^(-pi tau) = -(1 - chi)/(1 + chi)), and
   int W/(sigma - y) = -2 delta_0 X(y) for y > 1, X(y) = (y - 1)^alpha
   (y + 1)^beta = e^(-i theta)/sqrt(y^2 - 1), int W = 2 delta_0.  Hence for
   Q = W phi, phi a polynomial,
     T[W phi](y) = i int W (phi(sigma) - phi(y))/(sigma - y) dsigma
                   (- 2 i delta_0 X(y) phi(y) for y > 1):
   the half-plane part is an ordinary integral of a polynomial against W.
   phi = sum b_n T_n (Chebyshev); the symmetry q_1 odd, q_2 even makes b_n
   imaginary for even n and real for odd n (b_n = i beta_n or beta_n), and
   the stick condition is collocated at the N/2 positive Chebyshev points
   (real and imaginary parts: N equations; E(-y) = -conj E(y) covers the
   other half), with Im int W phi = 1: N + 1 real equations for beta_0..N.
   In sigma = tanh u, u = (pi/2) sh t, W dsigma = sech(u) e^(-i tau u) du
   exactly, and the trapezoidal rule in t (tanh-sinh) handles the
   oscillating end singularities.

   Outside (y = x/c > 1) the kernel of the Volterra equation is
   Re[T[W phi](y) + remainder]/c; the half-plane part of phi - a_0 is
   written with the singularity subtracted at sigma = 1 (below), never
   through phi(y): the Chebyshev series of phi grows like T_n(y) outside
   [-1, 1] and would amplify the rounding of its coefficients. */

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

int
_adh_sv_solve_dense (sv_real *A, sv_real *b, int n)
{
  for (int c = 0; c < n; c++)
    {
      int p = c;
      for (int r = c + 1; r < n; r++)
        if (fabsl (A[r * n + c]) > fabsl (A[p * n + c]))
          p = r;
      if (A[p * n + c] == 0)
        return ADH_EPREC;
      if (p != c)
        {
          for (int j = 0; j < n; j++)
            {
              sv_real t = A[c * n + j];
              A[c * n + j] = A[p * n + j];
              A[p * n + j] = t;
            }
          sv_real t = b[c];
          b[c] = b[p];
          b[p] = t;
        }
      for (int r = c + 1; r < n; r++)
        {
          sv_real f = A[r * n + c] / A[c * n + c];
          if (f == 0)
            continue;
          for (int j = c; j < n; j++)
            A[r * n + j] -= f * A[c * n + j];
          b[r] -= f * b[c];
        }
    }
  for (int r = n - 1; r >= 0; r--)
    {
      sv_real s = b[r];
      for (int j = r + 1; j < n; j++)
        s -= A[r * n + j] * b[j];
      b[r] = s / A[r * n + r];
    }
  return ADH_OK;
}

/* the factor of beta_n in b_n */
static sv_cplx
coef (int n)
{
  return (n % 2 == 0) ? (sv_cplx) I : (sv_cplx) 1;
}

/* coef, or for the tangential family -i coef (its q_1 even, q_2 odd) */
static sv_cplx
coef_k (int n, int tang)
{
  if (!tang)
    return coef (n);
  return (n % 2 == 0) ? (sv_cplx) 1 : -(sv_cplx) I;
}

/* The sigma nodes of step hs, |t| <= 4.3 (u <= 58: sech u < 1e-25). */
static int
nodes (sv_nodes *q, const sv_mat *sm, int N, sv_real hs)
{
  int nt = (int) ceill (4.3L / hs), n = 2 * nt + 1, N1 = N + 1;
  q->n = n;
  q->sig = malloc (sizeof (sv_real) * (size_t) n * (size_t) (2 * N1 + 2));
  q->E = malloc (sizeof (sv_cplx) * (size_t) n * 2);
  if (q->sig == NULL || q->E == NULL)
    return ADH_ENOMEM;
  q->om = q->sig + n;
  q->Tn = q->om + n;
  q->Tm1 = q->Tn + (size_t) n * N1;
  q->phi = q->E + n;
  for (int l = 0; l < n; l++)
    {
      sv_real t = (l - nt) * hs, u = SV_PI / 2 * sinhl (t);
      sv_real w = hs * SV_PI / 2 * coshl (t) / coshl (u);
      sv_real *T = q->Tn + (size_t) l * N1, *Tm = q->Tm1 + (size_t) l * N1;
      sv_real hth;
      q->sig[l] = tanhl (u);
      /* 1 - sigma without cancellation, and sigma = cos(2 hth) */
      q->om[l] = (u > 0) ? 2 / (1 + expl (2 * u)) : 1 - q->sig[l];
      hth = asinl (sqrtl (q->om[l] / 2));
      q->E[l] = w * (cosl (sm->tau * u) - I * sinl (sm->tau * u));
      T[0] = 1;
      if (N1 > 1)
        T[1] = q->sig[l];
      for (int k = 2; k < N1; k++)
        T[k] = 2 * q->sig[l] * T[k - 1] - T[k - 2];
      for (int k = 0; k < N1; k++)
        {
          sv_real sn = sinl (k * hth);
          Tm[k] = -2 * sn * sn;
        }
    }
  return ADH_OK;
}

static void
nodes_clear (sv_nodes *q)
{
  free (q->sig);
  free (q->E);
  q->sig = NULL;
  q->E = NULL;
}

/* The punch at eps: beta[0..N], and with betat (not NULL) the
   tangential family's beside it, on the same remainders (computed once
   for both; A then holds two matrices).  q[2 (n ns + l)],
   q[2 (n ns + l) + 1] are q_1 and q_2 of the family's n-th term at
   sigma_l: the real and imaginary parts of coef (n) E_l T_n(sigma_l),
   and from q + 2 N1 ns on the tangential family's (the imaginary part
   and minus the real one), which do not depend on eps. */
static int
solve_eps (sv_real *beta, sv_real *betat, const sv_punch *p,
           const sv_cplx *H, const sv_cplx *In, sv_real eps, sv_real *A,
           sv_real *r, const sv_real *q)
{
  int N = p->N, N1 = N + 1, ns = p->A.n, nf = betat ? 2 : 1, st;
  /* Im int W phi = 1; for the tangential family Re int W phi' = 1 with
     phi' = -i phi, the same row */
  for (int f = 0; f < nf; f++)
    for (int n = 0; n < N1; n++)
      A[(size_t) f * N1 * N1 + n] = cimagl (coef (n) * In[n]);
  for (int k = 1; k <= N / 2; k++)
    {
      sv_real y = cosl ((2 * k - 1) * SV_PI / (2 * N));
      /* the remainders at the nodes, once for both families */
      for (int l = 0; l < ns; l++)
        p->kz[l] = eps * (p->A.sig[l] - y);
      _adh_sv_kernel_eval_n (r, 1, p->k, p->kz, ns);
      for (int f = 0; f < nf; f++)
        {
          sv_real *re = A + (size_t) f * N1 * N1 + (size_t) (2 * k - 1) * N1;
          sv_real *im = re + N1;
          for (int n = 0; n < N1; n++)
            {
              /* the tangential family's b_n are -i times the normal
                 one's (coef_t = -i coef): its q is (q_2, -q_1) */
              sv_cplx e = f ? coef (n) * H[(size_t) (k - 1) * N1 + n]
                : coef (n) * I * H[(size_t) (k - 1) * N1 + n];
              /* the real and imaginary parts of
                 sum (-q1 r_2 + q2 r_1) - i (q2 rho + q1 r_1), in the
                 order of l: the complex sum's own operations, less its
                 zero parts */
              sv_real sr = 0, si = 0;
              const sv_real *qn = q + (size_t) 2 * N1 * ns * f
                                  + (size_t) 2 * n * ns;
              for (int l = 0; l < ns; l++)
                {
                  sv_real q1 = qn[2 * l], q2 = qn[2 * l + 1];
                  const sv_real *rr = r + 3 * l;
                  sr += -q1 * rr[2] + q2 * rr[1];
                  si -= q2 * rr[2] + q1 * rr[0];
                }
              e += eps * sv_cplx_make (sr, si);
              re[n] = creall (e);
              im[n] = cimagl (e);
            }
        }
    }
  for (int f = 0; f < nf; f++)
    {
      sv_real *bf = f ? betat : beta;
      bf[0] = 1;
      for (int n = 1; n < N1; n++)
        bf[n] = 0;
      if ((st = _adh_sv_solve_dense (A + (size_t) f * N1 * N1, bf, N1))
          != ADH_OK)
        return st;
    }
  return ADH_OK;
}

/* The family at eps in [0, emax] (emax = eta: the symmetric contact,
   c <= a), the tangential one beside when tang. */
static int
punch_init (sv_punch *p, const sv_mat *sm, const sv_kernel *k, sv_real eta,
            sv_real emax, int tang, const sv_disc *d)
{
  int N = d->N, N1 = N + 1, M = d->M, st;
  sv_cplx *H = NULL, *In = NULL;
  sv_real *A = NULL, *r = NULL, *D = NULL, *q = NULL;

  memset (p, 0, sizeof *p);
  p->sm = sm;
  p->k = k;
  p->eta = eta;
  p->N = N;
  p->M = (k->model == ADH_SOLVER_HALFPLANE) ? 0 : M;
  p->a0 = I / (2 * sm->delta0);
  p->a0t = 1 / (2 * sm->delta0);
  p->emax = emax;
  p->tang = tang;
  if ((st = nodes (&p->A, sm, N, d->hs)) != ADH_OK
      || (st = nodes (&p->B, sm, N, d->hs / 2)) != ADH_OK)
    goto done;
  p->b = malloc (sizeof (sv_cplx) * (size_t) N1);
  p->br = malloc (sizeof (sv_real) * (size_t) N1);
  p->bf = malloc (sizeof (sv_real) * (size_t) (M + 1));
  p->kz = malloc (sizeof (sv_real) * 3 * (size_t) p->A.n);
  p->kr = p->kz ? p->kz + p->A.n : NULL;
  p->cf = malloc (sizeof (sv_real) * 4 * (size_t) p->B.n);
  p->eps = malloc (sizeof (sv_real) * (size_t) (2 * M + 1));
  p->beta = malloc (sizeof (sv_real) * (size_t) (M + 1) * (size_t) N1
                   * (size_t) (tang ? 2 : 1));
  p->betat = tang && p->beta ? p->beta + (size_t) (M + 1) * N1 : NULL;
  p->mix = tang ? malloc (sizeof (sv_cplx) * ((size_t) N1 + 2 * (size_t) p->A.n
                                              + 2 * (size_t) p->B.n))
    : NULL;
  p->brt = tang ? malloc (sizeof (sv_real) * (size_t) N1) : NULL;
  H = malloc (sizeof (sv_cplx) * (size_t) (N / 2 + 1) * (size_t) N1);
  In = malloc (sizeof (sv_cplx) * (size_t) N1);
  A = malloc (sizeof (sv_real) * (size_t) N1 * (size_t) N1
              * (size_t) (tang ? 2 : 1));
  r = malloc (sizeof (sv_real) * 3 * (size_t) p->A.n);
  D = malloc (sizeof (sv_real) * 2 * (size_t) N1);
  q = malloc (sizeof (sv_real) * 2 * (size_t) N1 * (size_t) p->A.n
              * (size_t) (tang ? 2 : 1));
  st = ADH_ENOMEM;
  if (p->b == NULL || p->br == NULL || p->bf == NULL || p->kz == NULL
      || p->cf == NULL || p->eps == NULL
      || p->beta == NULL || (tang && (p->mix == NULL || p->brt == NULL))
      || H == NULL || In == NULL || A == NULL || r == NULL || D == NULL
      || q == NULL)
    goto done;
  for (int n = 0; n < N1; n++)
    for (int l = 0; l < p->A.n; l++)
      {
        sv_cplx Q = coef (n) * p->A.E[l] * p->A.Tn[(size_t) l * N1 + n];
        size_t i = 2 * ((size_t) n * p->A.n + l);
        q[i] = creall (Q);
        q[i + 1] = cimagl (Q);
        /* the tangential family's q is (q_2, -q_1) (solve_eps): its own
           array, so that solve_eps's sums choose nothing per term */
        if (tang)
          {
            sv_real *qt = q + 2 * (size_t) N1 * p->A.n;
            qt[i] = cimagl (Q);
            qt[i + 1] = -creall (Q);
          }
      }
  p->bw = p->eps + M;
  /* I_n = int W T_n, H_{k,n} = int W D_n(., y_k) */
  for (int n = 0; n < N1; n++)
    {
      In[n] = 0;
      for (int l = 0; l < p->A.n; l++)
        In[n] += p->A.E[l] * p->A.Tn[(size_t) l * N1 + n];
    }
  for (int j = 1; j <= N / 2; j++)
    {
      sv_real y = cosl ((2 * j - 1) * SV_PI / (2 * N));
      sv_real *Ty = D + N1;
      sv_cplx *h = H + (size_t) (j - 1) * N1;
      Ty[0] = 1;
      Ty[1] = y;
      for (int n = 2; n < N1; n++)
        Ty[n] = 2 * y * Ty[n - 1] - Ty[n - 2];
      for (int n = 0; n < N1; n++)
        h[n] = 0;
      for (int l = 0; l < p->A.n; l++)
        {
          sv_real s = p->A.sig[l];
          D[0] = 0;
          D[1] = 1;
          for (int n = 1; n + 1 < N1; n++)
            D[n + 1] = 2 * s * D[n] + 2 * Ty[n] - D[n - 1];
          for (int n = 1; n < N1; n++)
            h[n] += p->A.E[l] * D[n];
        }
    }
  for (int m = 0; m < p->M; m++)
    {
      sv_real th = SV_PI * (m + 0.5L) / p->M;
      p->eps[m] = emax * (1 + cosl (th)) / 2;
      p->bw[m] = ((m % 2) ? -1 : 1) * sinl (th);
      if ((st = solve_eps (p->beta + (size_t) m * N1,
                           tang ? p->betat + (size_t) m * N1 : NULL, p, H,
                           In, p->eps[m], A, r, q)) != ADH_OK)
        goto done;
    }
  st = ADH_OK;
done:
  free (H);
  free (In);
  free (A);
  free (r);
  free (D);
  free (q);
  if (st != ADH_OK)
    _adh_sv_punch_clear (p);
  return st;
}

int
_adh_sv_punch_init (sv_punch *p, const sv_mat *sm, const sv_kernel *k,
                    sv_real eta, const sv_disc *d)
{
  return punch_init (p, sm, k, eta, eta, 0, d);
}

int
_adh_sv_punch_init_incl (sv_punch *p, const sv_mat *sm, const sv_kernel *k,
                         sv_real eta, sv_real emax, const sv_disc *d)
{
  return punch_init (p, sm, k, eta, emax, 1, d);
}

void
_adh_sv_punch_clear (sv_punch *p)
{
  nodes_clear (&p->A);
  nodes_clear (&p->B);
  free (p->b);
  free (p->br);
  free (p->bf);
  free (p->kz);
  p->kz = p->kr = NULL;
  free (p->cf);
  p->cf = NULL;
  free (p->eps);
  free (p->beta);
  p->b = NULL;
  p->br = p->bf = NULL;
  p->eps = NULL;
  p->beta = p->betat = NULL;
  free (p->mix);
  free (p->brt);
  p->mix = NULL;
  p->brt = NULL;
}

/* phi's coefficients at eps from the family beta (the tangential one's
   when tang). */
static void
phi_at (sv_cplx *b, const sv_punch *p, const sv_real *beta, int tang,
        sv_real eps)
{
  int N1 = p->N + 1;
  sv_real den = 0;
  int hit = -1;

  if (p->M == 0)
    {
      /* the half-plane: W times a constant */
      for (int n = 0; n < N1; n++)
        b[n] = 0;
      b[0] = tang ? p->a0t : p->a0;
      return;
    }
  /* barycentric in eps, in real arithmetic: the beta are real (coef_k
     makes them i beta or beta, or beta or -i beta).  The weights f_m first, then each
     coefficient's sum over m in a register, four coefficients at a time
     (as many independent sums as the x87 registers hold): the same sums
     in the same order as accumulating row by row into an array, without
     an 80-bit store and load per term. */
  sv_real *f = p->bf;
  for (int m = 0; m < p->M; m++)
    {
      sv_real d = eps - p->eps[m];
      if (d == 0)
        {
          hit = m;
          break;
        }
      f[m] = p->bw[m] / d;
      den += f[m];
    }
  if (hit >= 0)
    {
      for (int n = 0; n < N1; n++)
        b[n] = coef_k (n, tang) * beta[(size_t) hit * N1 + n];
      return;
    }
  int n = 0;
  for (; n + 3 < N1; n += 4)
    {
      const sv_real *bm = beta + n;
      sv_real r0 = 0, r1 = 0, r2 = 0, r3 = 0;
      for (int m = 0; m < p->M; m++, bm += N1)
        {
          sv_real fm = f[m];
          r0 += fm * bm[0];
          r1 += fm * bm[1];
          r2 += fm * bm[2];
          r3 += fm * bm[3];
        }
      b[n] = coef_k (n, tang) * (r0 / den);
      b[n + 1] = coef_k (n + 1, tang) * (r1 / den);
      b[n + 2] = coef_k (n + 2, tang) * (r2 / den);
      b[n + 3] = coef_k (n + 3, tang) * (r3 / den);
    }
  for (; n < N1; n++)
    {
      const sv_real *bm = beta + n;
      sv_real r0 = 0;
      for (int m = 0; m < p->M; m++, bm += N1)
        r0 += f[m] * bm[0];
      b[n] = coef_k (n, tang) * (r0 / den);
    }
}

void
_adh_sv_punch_phi (sv_cplx *b, const sv_punch *p, sv_real eps)
{
  phi_at (b, p, p->beta, 0, eps);
}

/* For each of the rows T + l N1, l < nrows: f[2 l] = sum br[n] T[n] over
   n = n0, n0 + 2, ... < N1 and f[2 l + 1] over n0 + 1, n0 + 3, ....  Two
   rows at a time: four independent sums, in the order of n each, keep
   the floating-point unit busy where two would wait on each addition;
   all the rows in one call, not a call per pair. */
static void
cheb_rows (sv_real *f, const sv_real *br, const sv_real *T, int nrows,
           int n0, int N1)
{
  for (int l = 0; l < nrows; l += 2, T += 2 * (size_t) N1)
    {
      sv_real f0 = 0, f1 = 0, f2 = 0, f3 = 0;
      const sv_real *U = T + N1;
      int n = n0;
      if (l + 1 < nrows)
        {
          /* one coefficient held at a time: with the four sums it fits
             the x87 stack without exchanges */
          for (; n + 1 < N1; n += 2)
            {
              sv_real e = br[n];
              f0 += e * T[n];
              f2 += e * U[n];
              e = br[n + 1];
              f1 += e * T[n + 1];
              f3 += e * U[n + 1];
            }
          if (n < N1)
            {
              f0 += br[n] * T[n];
              f2 += br[n] * U[n];
            }
          f[2 * l + 2] = f2;
          f[2 * l + 3] = f3;
        }
      else
        {
          for (; n + 1 < N1; n += 2)
            {
              f0 += br[n] * T[n];
              f1 += br[n + 1] * T[n + 1];
            }
          if (n < N1)
            f0 += br[n] * T[n];
        }
      f[2 * l] = f0;
      f[2 * l + 1] = f1;
    }
}

sv_real
_adh_sv_punch_kernel (sv_punch *p, sv_real x, sv_real c, sv_real xmc)
{
  const sv_mat *sm = p->sm;
  int N1 = p->N + 1;
  sv_real xpc = x + c, th = sm->tau / 2 * logl (xpc / xmc);
  sv_real Khp = cosl (th) / sqrtl (xmc * xpc), Ksc, Krem = 0;
  sv_real eps = c * p->eta;
  sv_cplx S = 0;

  if (p->M == 0)
    return Khp;
  _adh_sv_punch_phi (p->b, p, eps);
  /* b_n is imaginary for even n and real for odd n: the complex sums
     below are taken as two real ones, which only leaves out the exact
     zeros the complex products would add (the same bits, half the
     multiplications); br[n] holds the nonzero part of b_n */
  for (int n = 0; n < N1; n++)
    p->br[n] = (n % 2 == 0) ? cimagl (p->b[n]) : creall (p->b[n]);
  cheb_rows (p->cf, p->br, p->A.Tn, p->A.n, 0, N1);
  for (int l = 0; l < p->A.n; l++)
    p->A.phi[l] = sv_cplx_make (p->cf[2 * l + 1], p->cf[2 * l]);
  {
    /* i int W psi/(sigma - y) = i [psi(1) int W/(sigma - y)
       + int W (psi(sigma) - psi(1))/(sigma - y)], psi = phi - a_0: in
       u = atanh(sigma) the second integrand is analytic in |Im u| < pi/2
       for every y > 1 (it is psi' times a logistic in u near sigma = 1),
       and T_n(sigma) - 1 = -2 sin^2(n theta/2) and sigma - y = (sigma - 1)
       - (y - 1) keep it free of cancellation. */
    sv_real ym1 = xmc / c;
    sv_cplx ps1 = -p->a0, X;
    for (int n = 0; n < N1; n++)
      ps1 += p->b[n];
    cheb_rows (p->cf, p->br, p->B.Tm1, p->B.n, 1, N1);
    for (int l = 0; l < p->B.n; l++)
      S += p->B.E[l] * sv_cplx_make (p->cf[2 * l], p->cf[2 * l + 1])
           / (-p->B.om[l] - ym1);
    X = (cosl (th) - I * sinl (th)) / sqrtl (ym1 * (x / c + 1));
    S = I * S - 2 * I * sm->delta0 * X * ps1;
  }
  Ksc = creall (S) / c;
  for (int l = 0; l < p->A.n; l++)
    p->kz[l] = (c * p->A.sig[l] - x) * p->eta;
  _adh_sv_kernel_eval_n (p->kr, 0, p->k, p->kz, p->A.n);
  for (int l = 0; l < p->A.n; l++)
    {
      sv_cplx Q = p->A.E[l] * p->A.phi[l];
      Krem += -creall (Q) * p->kr[2 * l + 1] + cimagl (Q) * p->kr[2 * l];
    }
  return Khp + Ksc + Krem * p->eta;
}

/* For each of the rows T + l N1, l < nrows: f[4 l], f[4 l + 1] = sum over
   even, odd n >= n0 of u[n] T[n]; f[4 l + 2], f[4 l + 3] the same of v:
   four independent sums (as cheb_rows), all the rows in one call. */
static void
sums4_rows (sv_real *f, const sv_real *u, const sv_real *v, const sv_real *T,
            int nrows, int n0, int N1)
{
  for (int l = 0; l < nrows; l++, T += N1)
    {
      sv_real ue = 0, uo = 0, ve = 0, vo = 0;
      int n = n0;
      if (n % 2)
        {
          uo += u[n] * T[n];
          vo += v[n] * T[n];
          n++;
        }
      for (; n + 1 < N1; n += 2)
        {
          ue += u[n] * T[n];
          ve += v[n] * T[n];
          uo += u[n + 1] * T[n + 1];
          vo += v[n + 1] * T[n + 1];
        }
      if (n < N1)
        {
          ue += u[n] * T[n];
          ve += v[n] * T[n];
        }
      f[4 * l] = ue;
      f[4 * l + 1] = uo;
      f[4 * l + 2] = ve;
      f[4 * l + 3] = vo;
    }
}

/* The inclined load's increment of half-width c centred at 0 (a = 1),
   prepared once for the several points at which its slope is wanted:
   the normal (n) and tangential (t) families' phi at eps = c/h, and what
   does not depend on the point, Q_l = E_l phi(sigma_l) at the A nodes
   and E_l (phi(sigma_l) - phi(1)) at the B nodes, for each family. */
void
_adh_sv_punch_mix_prepare (sv_punch *p, sv_real c)
{
  int N1 = p->N + 1;
  sv_cplx *bn = p->b, *bt = p->mix;
  sv_cplx *QA = bt + N1, *QB = QA + 2 * (size_t) p->A.n;
  sv_real eps = c * p->eta;

  p->mix_c = c;
  phi_at (bn, p, p->beta, 0, eps);
  phi_at (bt, p, p->betat, 1, eps);
  p->ps1[0] = -p->a0;
  p->ps1[1] = -p->a0t;
  for (int n = 0; n < N1; n++)
    {
      p->ps1[0] += bn[n];
      p->ps1[1] += bt[n];
    }
  if (p->M == 0)
    return;
  /* the nonzero parts, as _adh_sv_punch_kernel's br: b_n is i beta or
     beta (normal), beta or -i beta (tangential), so that each sum is
     four real ones, over the even and the odd n */
  for (int n = 0; n < N1; n++)
    {
      p->br[n] = (n % 2 == 0) ? cimagl (bn[n]) : creall (bn[n]);
      p->brt[n] = (n % 2 == 0) ? creall (bt[n]) : cimagl (bt[n]);
    }
  sums4_rows (p->cf, p->br, p->brt, p->A.Tn, p->A.n, 0, N1);
  for (int l = 0; l < p->A.n; l++)
    {
      const sv_real *f = p->cf + 4 * (size_t) l;
      QA[2 * l] = p->A.E[l] * sv_cplx_make (f[1], f[0]);
      QA[2 * l + 1] = p->A.E[l] * sv_cplx_make (f[2], f[3]);
    }
  sums4_rows (p->cf, p->br, p->brt, p->B.Tm1, p->B.n, 1, N1);
  for (int l = 0; l < p->B.n; l++)
    {
      const sv_real *f = p->cf + 4 * (size_t) l;
      QB[2 * l] = p->B.E[l] * sv_cplx_make (f[1], f[0]);
      QB[2 * l + 1] = p->B.E[l] * sv_cplx_make (f[2], f[3]);
    }
}

/* m dv'/dP_2 at X = c + xmc > c from the prepared increment carrying
   the normal unit load and L times the tangential one: the inclined
   load's Volterra kernel on the right of the increment; on its left (X
   -> -X) the mirror turns it into minus this at -L (the normal slope's
   real part is odd, the tangential one's even).  The sums of
   _adh_sv_punch_kernel with phi = phi_n + L phi_t complex: the
   half-plane part is Re[(1 - iL) X(y)], the rest psi = phi - a_0 with
   its singularity subtracted at sigma = 1, and the remainders. */
sv_real
_adh_sv_punch_mix_eval (sv_punch *p, sv_real xmc, sv_real L)
{
  const sv_mat *sm = p->sm;
  int N1 = p->N + 1;
  sv_real c = p->mix_c, x = c + xmc, xpc = x + c;
  sv_real th = sm->tau / 2 * logl (xpc / xmc);
  sv_real cs = cosl (th), sn = sinl (th), Krem = 0, ym1 = xmc / c;
  sv_real Khp = (cs - L * sn) / sqrtl (xmc * xpc);
  const sv_cplx *QA = p->mix + N1, *QB = QA + 2 * (size_t) p->A.n;
  sv_cplx S = 0, X;

  if (p->M == 0)
    return Khp;
  for (int l = 0; l < p->B.n; l++)
    S += (QB[2 * l] + L * QB[2 * l + 1]) / (-p->B.om[l] - ym1);
  X = sv_cplx_make (cs, -sn) / sqrtl (ym1 * (x / c + 1));
  S = I * S - 2 * I * sm->delta0 * X * (p->ps1[0] + L * p->ps1[1]);
  for (int l = 0; l < p->A.n; l++)
    p->kz[l] = (c * p->A.sig[l] - x) * p->eta;
  _adh_sv_kernel_eval_n (p->kr, 0, p->k, p->kz, p->A.n);
  for (int l = 0; l < p->A.n; l++)
    {
      sv_cplx Q = QA[2 * l] + L * QA[2 * l + 1];
      Krem += -creall (Q) * p->kr[2 * l + 1] + cimagl (Q) * p->kr[2 * l];
    }
  return Khp + creall (S) / c + Krem * p->eta;
}
