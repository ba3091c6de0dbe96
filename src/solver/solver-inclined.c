/* solver-inclined.c -- the inclined load P_1 = L P_2 on the strip by
   incremental superposition, in long double (docs/math.md, "The inclined
   load", the strip).

   The contact [-a', b'] grows at both ends; every point sticks from the
   time it enters, so the increment at a' is the stick flat punch on the
   current contact carrying dP = (L + i) dP_2.  The strip is translation
   invariant: that punch is the one of half-width c = (a' + b')/2 centred
   at x_c = (b' - a')/2, i.e. the symmetric solver's normal unit punch
   plus L times the tangential one (solver-punch.c; the strip's kernels
   do not make the second -i times the first, as (1.4)'s do).  With
   lengths in units of the final a, a' = s, b' = s beta(s) and w =
   dP_2/da' = (m/R) s V(s), the normal slope of a point stays x/R once it
   entered, so at each time t, at both entering ends,
     int_0^t s V(s) K(c(s), t beta(t) - s beta(s); L) ds = t beta(t),
     int_0^t s V(s) K(c(s), t - s; -L) ds = t,
   K = _adh_sv_punch_mix_eval (the right end is at distance t beta(t) -
   s beta(s) beyond the increment's right end, the left one at t - s
   beyond its left end, where the mirror x -> -x turns L into -L and the
   sign of the normal slope).  V and beta are Chebyshev sums of N terms
   in 2s - 1, collocated at the roots of T_N(2t - 1), as inclined.c does
   for (1.4); each row's integral is the symmetric solver's tanh-sinh rule
   in s, t beta(t) - s beta(s) = (t - s)(beta(t) + s [beta]) formed from
   Chebyshev divided differences, never by subtraction.  Newton's method
   from the half-plane's constant solution (each finer level from the
   coarser one's); the Jacobian has K's derivatives in c and in the
   distance by forward differences at each node (relative step 1e-9),
   and its change with the rows' end kept as (t - s) times a divided
   difference, since its beta(t) and beta(s) parts apart would each be
   the divergent int dK/dx; near the root it serves as a chord.  G = P_2/(m a^2/(2R)) = 2 int_0^1 s V,
   b/a = beta(1).

   At L = 0 beta = 1 solves the system and V is the symmetric solver's
   w/c; the two discretisations compared (solver-api.c's levels, with the
   punch family stretched to the largest half-width) give the digits. */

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
#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include "solver/impl.h"
#include "internal.h"

#define SV_PI 3.14159265358979323846264338327950288L
#define INCL_NEWTON 30
#define INCL_FD 1e-9L

/* Newton's start: the Chebyshev coefficients of V, then of beta. */
#define SV_INCL_START 128
typedef struct
{
  int N;
  sv_real c[2 * SV_INCL_START];
} sv_incl_start;

typedef struct
{
  sv_punch *p;
  sv_real L;
  int N, nt;
  sv_real hc;
  sv_real *t;                   /* collocation nodes */
  sv_real *T, *D;               /* scratch: T_j(2s - 1), divided differences */
  sv_real cmax;                 /* the largest half-width met, or half
                                   the largest reach */
} incl;

/* T_j(x) into T[0..N-1] */
static void
cheb (sv_real *T, int N, sv_real x)
{
  T[0] = 1;
  if (N > 1)
    T[1] = x;
  for (int j = 2; j < N; j++)
    T[j] = 2 * x * T[j - 1] - T[j - 2];
}

static sv_real
sum (const sv_real *c, const sv_real *T, int N)
{
  sv_real r = 0;
  for (int j = N - 1; j >= 0; j--)
    r += c[j] * T[j];
  return r;
}

/* One node s of row t's rule (its weight wc folded with s): the
   increment's V, half-width and the right end's distance. */
typedef struct
{
  sv_real s, tms, ws, V, c, xr, kr, kl;
} incl_node;

static void
node_at (incl_node *nd, incl *q, const sv_real *x, sv_real t, sv_real bt,
         sv_real s, sv_real tms)
{
  int N = q->N;
  const sv_real *bc = x + N;
  sv_real *Ts = q->T + N, *D = q->D, bs, db;
  cheb (Ts, N, 2 * s - 1);
  /* D_j = (T_j(2t - 1) - T_j(2s - 1))/(t - s) */
  D[0] = 0;
  if (N > 1)
    D[1] = 2;
  for (int j = 1; j + 1 < N; j++)
    D[j + 1] = 2 * (2 * t - 1) * D[j] + 4 * Ts[j] - D[j - 1];
  nd->s = s;
  nd->tms = tms;
  nd->V = sum (x, Ts, N);
  bs = sum (bc, Ts, N);
  db = sum (bc, D, N);
  nd->c = s * (1 + bs) / 2;
  nd->xr = tms * (bt + s * db);
  /* the family's eps = c/h and the remainders' reach, the largest
     distance between a point of the increment and an end, 2c + xmc
     (s + t beta(t) and s beta(s) + t), in units of 2 cmax */
  q->cmax = fmaxl (q->cmax, fmaxl (nd->c, fmaxl (s + t * bt, s * bs + t) / 2));
  _adh_sv_punch_mix_prepare (q->p, nd->c);
  nd->kr = _adh_sv_punch_mix_eval (q->p, nd->xr, q->L);
  nd->kl = -_adh_sv_punch_mix_eval (q->p, tms, -q->L);
}

/* The node's share of the Jacobian rows jr (right end) and jl (left). */
static void
node_jac (sv_real *jr, sv_real *jl, incl *q, const incl_node *nd)
{
  int N = q->N;
  const sv_real *Tt = q->T, *Ts = q->T + N, *D = q->D;
  sv_punch *p = q->p;
  sv_real s = nd->s, c = nd->c, wv = nd->ws * nd->V;
  /* forward differences: at step 1e-9 their error, about 1e-9 of the
     derivative, only slows Newton's last step */
  sv_real hc = INCL_FD * c, hx = INCL_FD * nd->xr, krx, krc, klc;
  krx = (_adh_sv_punch_mix_eval (p, nd->xr + hx, q->L) - nd->kr) / hx;
  _adh_sv_punch_mix_prepare (p, c + hc);
  krc = (_adh_sv_punch_mix_eval (p, nd->xr, q->L) - nd->kr) / hc;
  klc = (-_adh_sv_punch_mix_eval (p, nd->tms, -q->L) - nd->kl) / hc;
  for (int j = 0; j < N; j++)
    {
      jr[j] += nd->ws * Ts[j] * nd->kr;
      jl[j] += nd->ws * Ts[j] * nd->kl;
      /* c = s (1 + beta(s))/2 and the right distance (t - s)(beta(t) +
         s [beta]): its derivative kept as (t - s)(T_j(2t - 1) + s D_j),
         O(t - s); its beta(t) and beta(s) parts apart would each give
         the divergent int K_x (K ~ (t - s)^-1/2) */
      jr[N + j] += wv * (krc * s / 2 * Ts[j]
                         + krx * nd->tms * (Tt[j] + s * D[j]));
      jl[N + j] += wv * klc * s / 2 * Ts[j];
    }
}

/* The residuals F (2N: right ends, then left ends) at x = (V_j, beta_j),
   and with Jm (may be NULL) their Jacobian, row-major 2N x 2N. */
static void
residual (sv_real *F, sv_real *Jm, incl *q, const sv_real *x)
{
  int N = q->N, n2 = 2 * N;
  sv_real *Tt = q->T;

  if (Jm)
    memset (Jm, 0, sizeof (sv_real) * (size_t) n2 * n2);
  q->cmax = 0;
  for (int i = 0; i < N; i++)
    {
      sv_real t = q->t[i], bt, fr = 0, fl = 0;
      sv_real *jr = Jm ? Jm + (size_t) i * n2 : NULL;
      sv_real *jl = Jm ? Jm + (size_t) (N + i) * n2 : NULL;
      cheb (Tt, N, 2 * t - 1);
      bt = sum (x + N, Tt, N);
      for (int l = -q->nt; l <= q->nt; l++)
        {
          /* the symmetric solver's rule in s on (0, t) */
          sv_real u = l * q->hc, w = SV_PI / 2 * sinhl (u), ch = coshl (w);
          sv_real s = t / (1 + expl (-2 * w)), tms = t / (1 + expl (2 * w));
          sv_real wc = q->hc * SV_PI / 2 * coshl (u) * t / (2 * ch * ch);
          incl_node nd;
          if (wc == 0 || s == 0 || tms == 0)
            continue;
          node_at (&nd, q, x, t, bt, s, tms);
          nd.ws = wc * s;
          fr += nd.ws * nd.V * nd.kr;
          fl += nd.ws * nd.V * nd.kl;
          if (Jm)
            node_jac (jr, jl, q, &nd);
        }
      F[i] = fr - t * bt;
      F[N + i] = fl + t;
      if (Jm)
        for (int j = 0; j < N; j++)
          jr[N + j] -= t * Tt[j];
    }
}

/* Newton on x (2N), from x.  ADH_OK, ADH_EPREC (no convergence, or a
   singular Jacobian), ADH_ENOMEM. */
static int
newton (sv_real *x, incl *q)
{
  int n2 = 2 * q->N, st = ADH_EPREC;
  sv_real *F = malloc (sizeof (sv_real) * (size_t) n2 * (2 * n2 + 1));
  sv_real *Jm = F + n2, *Jc = Jm + (size_t) n2 * n2;
  sv_real prev = INFINITY;
  if (F == NULL)
    return ADH_ENOMEM;
  for (int k = 0; k < INCL_NEWTON; k++)
    {
      sv_real step = 0, scale = 0;
      /* a fresh Jacobian while far; near the root its change is below
         the differences' own error, and the last one serves (a chord:
         a residual costs a fifth of a Jacobian) */
      int fresh = k == 0 || (k == 1 && prev > 1e-6L);
      residual (F, fresh ? Jc : NULL, q, x);
      memcpy (Jm, Jc, sizeof (sv_real) * (size_t) n2 * n2);
      for (int i = 0; i < n2; i++)
        if (!isfinite (F[i]))
          goto out;
      if ((st = _adh_sv_solve_dense (Jm, F, n2)) != ADH_OK)
        goto out;
      for (int i = 0; i < n2; i++)
        {
          x[i] -= F[i];
          step = fmaxl (step, fabsl (F[i]));
          scale = fmaxl (scale, fabsl (x[i]));
        }
      st = ADH_EPREC;
      if (!isfinite (step))
        goto out;
      /* done when the step, or what the chord's linear rate still
         leaves after it, is below the arithmetic's 5e-20, or when steps
         below 1e-17 no longer shrink: the residual's rounding (a few
         units of 1e-19 here) */
      {
        sv_real r = step / scale / prev, left = step / scale;
        if (k > 0 && r < 0.5L)
          left = step / scale * r / (1 - r);
        if (left <= 1e-19L || (left < 1e-17L && r > 0.25L))
          {
            st = ADH_OK;
            goto out;
          }
        /* a chord that stopped converging (measured: the solved cases
           shrink their steps at least tenfold a step from the third
           on) finds nothing in the remaining steps but costs them */
        if (k >= 3 && r > 0.5L)
          goto out;
      }
      prev = step / scale;
    }
out:
  free (F);
  return st;
}

/* beta = b/a and G at one discretisation (level), the punch family on
   half-widths up to cmax; *met the largest half-width the solution's
   increments reach (beyond cmax: ADH_EPREC). */
static int
incl_once (sv_real *beta, sv_real *G, sv_real *met, sv_incl_start *x0,
           const sv_mat *sm, sv_real eta, sv_real L, sv_real cmax, int level)
{
  sv_kernel k;
  sv_punch p;
  sv_disc d;
  incl q;
  int st, N;
  sv_real *x = NULL;

  /* the discretisation of the symmetric solver for the largest
     increment, eps <= eta cmax */
  _adh_sv_disc_level (&d, ADH_SOLVER_STRIP, eta * cmax, level);
  N = d.J;
  if ((st = _adh_sv_kernel_init (&k, sm, ADH_SOLVER_STRIP, eta * cmax, &d))
      != ADH_OK)
    return st;
  if ((st = _adh_sv_punch_init_incl (&p, sm, &k, eta, eta * cmax, &d))
      != ADH_OK)
    {
      _adh_sv_kernel_clear (&k);
      return st;
    }
  memset (&q, 0, sizeof q);
  q.p = &p;
  q.L = L;
  q.N = N;
  q.hc = d.hc;
  q.nt = (int) ceill (4.3L / d.hc);
  x = malloc (sizeof (sv_real) * (size_t) (2 * N + N + 4 * N));
  st = ADH_ENOMEM;
  if (x == NULL)
    goto done;
  q.t = x + 2 * N;
  q.T = q.t + N;
  q.D = q.T + 2 * N;
  for (int i = 0; i < N; i++)
    q.t[i] = (1 + cosl ((2 * i + 1) * SV_PI / (2 * N))) / 2;
  /* from the start's coefficients (the previous level's, or the
     half-plane's constants), padded with zeros */
  for (int j = 0; j < N; j++)
    {
      x[j] = j < x0->N ? x0->c[j] : 0;
      x[N + j] = j < x0->N ? x0->c[x0->N + j] : 0;
    }
  if ((st = newton (x, &q)) != ADH_OK)
    goto done;
  x0->N = N < SV_INCL_START ? N : SV_INCL_START;
  for (int j = 0; j < x0->N; j++)
    {
      x0->c[j] = x[j];
      x0->c[x0->N + j] = x[N + j];
    }
  *met = q.cmax * (1 + 4 * INCL_FD);
  if (*met > cmax)
    {
      /* the family was interpolated beyond its nodes: not an answer */
      st = ADH_EPREC;
      goto done;
    }
  /* w = (m/R) s V(s) as the symmetric solver's w(c); beta(1) =
     sum beta_j */
  *G = _adh_sv_G_of (x, N);
  *beta = 0;
  for (int j = 0; j < N; j++)
    *beta += x[N + j];
  st = ADH_OK;
done:
  free (x);
  _adh_sv_punch_clear (&p);
  _adh_sv_kernel_clear (&k);
  return st;
}

/* One level, the family stretched again (once) where the increments
   outgrew it. */
static int
level (sv_real *beta, sv_real *G, sv_incl_start *x0, const sv_mat *sm,
       sv_real eta, sv_real L, sv_real beta0, int lev)
{
  /* the increments' half-widths reach (1 + b/a)/2: the half-plane's b/a
     with a quarter to spare (the strip moves it by a few per cent) */
  sv_real cmax = (1 + 1.25L * (beta0 > 1 ? beta0 : 1)) / 2, met = 0;
  sv_incl_start keep = *x0;
  int st = incl_once (beta, G, &met, x0, sm, eta, L, cmax, lev);
  if (st == ADH_EPREC && met > cmax)
    {
      *x0 = keep;
      st = incl_once (beta, G, &met, x0, sm, eta, L, 1.1L * met, lev);
    }
  return st;
}

/* The coarsest level from the half-plane's constant solution; where
   Newton finds nothing from there (the strip's b/a far from the
   half-plane's: nu = 0.49, a/h = 1, L = 0.3 has 1.14 against 0.996),
   by continuation in a/h, each quarter started from the last. */
static int
first_level (sv_real *beta, sv_real *G, sv_incl_start *x0, const sv_mat *sm,
             sv_real eta, sv_real L, sv_real beta0, sv_real G0)
{
  int st;
  x0->N = 1;
  x0->c[0] = G0;
  x0->c[1] = beta0;
  st = level (beta, G, x0, sm, eta, L, beta0, 0);
  if (st != ADH_EPREC)
    return st;
  x0->N = 1;
  x0->c[0] = G0;
  x0->c[1] = beta0;
  for (int j = 1; j <= 4 && st != ADH_ENOMEM; j++)
    if ((st = level (beta, G, x0, sm, eta * j / 4, L, beta0, 0)) != ADH_OK)
      break;
  return st;
}

/* The levels solved last, as solver-api.c's memo of the symmetric
   ones.  A level's result depends on the material, eta, L, the
   half-plane's start (beta0, G0) and the level, and on the coarser
   levels only through the start they hand on, which those same inputs
   fix: so the entry keeps beta, G and the start after the level, and a
   caller that asks again (the inverse, the mirror check, a digit more)
   gets, bit for bit, what a new solve would give, without solving any
   level twice.  Shared by threads under a lock. */
#define SV_IMEMO 32
typedef struct
{
  int used, lev;
  sv_real tau, chi, kappa, km1sq, delta0, eta, L, beta0, G0;
  sv_real beta, G;
  sv_incl_start x0;
} sv_imemo;
static sv_imemo imemo[SV_IMEMO];
static int imemo_next;
static pthread_mutex_t imemo_lock = PTHREAD_MUTEX_INITIALIZER;

static int
imemo_get (sv_real *beta, sv_real *G, sv_incl_start *x0, const sv_mat *sm,
           sv_real eta, sv_real L, sv_real beta0, sv_real G0, int lev)
{
  int found = 0;
  pthread_mutex_lock (&imemo_lock);
  for (int i = 0; i < SV_IMEMO && !found; i++)
    {
      const sv_imemo *e = &imemo[i];
      if (e->used && e->lev == lev && e->eta == eta && e->L == L
          && e->beta0 == beta0 && e->G0 == G0 && e->tau == sm->tau
          && e->chi == sm->chi && e->kappa == sm->kappa
          && e->km1sq == sm->km1sq && e->delta0 == sm->delta0)
        {
          *beta = e->beta;
          *G = e->G;
          *x0 = e->x0;
          found = 1;
        }
    }
  pthread_mutex_unlock (&imemo_lock);
  return found;
}

static void
imemo_put (sv_real beta, sv_real G, const sv_incl_start *x0,
           const sv_mat *sm, sv_real eta, sv_real L, sv_real beta0,
           sv_real G0, int lev)
{
  sv_imemo *e;
  pthread_mutex_lock (&imemo_lock);
  e = &imemo[imemo_next];
  imemo_next = (imemo_next + 1) % SV_IMEMO;
  e->used = 1;
  e->lev = lev;
  e->tau = sm->tau;
  e->chi = sm->chi;
  e->kappa = sm->kappa;
  e->km1sq = sm->km1sq;
  e->delta0 = sm->delta0;
  e->eta = eta;
  e->L = L;
  e->beta0 = beta0;
  e->G0 = G0;
  e->beta = beta;
  e->G = G;
  e->x0 = *x0;
  pthread_mutex_unlock (&imemo_lock);
}

int
_adh_solver_inclined (mpfr_t beta, mpfr_t G, int *digits_confirmed,
                      const adh_material *m, const mpq_t eta, const mpq_t L,
                      double beta0, double G0, int digits)
{
  adh_solver_kernel model;
  sv_mat sm;
  sv_real e, Ll, b0, g0, b1, g1;
  sv_incl_start x0;
  int st, conf = 0, carried;
  mpfr_t t;

  if (digits < 1 || digits > ADH_SOLVER_DIGITS_LIMIT)
    return ADH_ELIMIT;
  if ((st = _adh_sv_args (&sm, &e, &model, m, ADH_SOLVER_STRIP, eta))
      != ADH_OK)
    return st;
  if (model != ADH_SOLVER_STRIP)
    return ADH_ERANGE;
  mpfr_init2 (t, 80);
  mpfr_set_q (t, L, MPFR_RNDN);
  Ll = mpfr_get_ld (t, MPFR_RNDN);
  mpfr_clear (t);
  carried = adh_solver_digits_carried ((double) e);
  if (!imemo_get (&b0, &g0, &x0, &sm, e, Ll, beta0, G0, 0))
    {
      if ((st = first_level (&b0, &g0, &x0, &sm, e, Ll, beta0, G0))
          != ADH_OK)
        return st;
      imemo_put (b0, g0, &x0, &sm, e, Ll, beta0, G0, 0);
    }
  for (int l = 1; l <= 3; l++)
    {
      int cb, cg;
      if (!imemo_get (&b1, &g1, &x0, &sm, e, Ll, beta0, G0, l))
        {
          if ((st = level (&b1, &g1, &x0, &sm, e, Ll, beta0, l)) != ADH_OK)
            return st;
          imemo_put (b1, g1, &x0, &sm, e, Ll, beta0, G0, l);
        }
      cb = _adh_sv_agree (b0, b1);
      cg = _adh_sv_agree (g0, g1);
      conf = cb < cg ? cb : cg;
      if (conf > carried)
        conf = carried;
      if (conf >= digits)
        break;
      b0 = b1;
      g0 = g1;
    }
  mpfr_set_ld (beta, b1, MPFR_RNDN);
  mpfr_set_ld (G, g1, MPFR_RNDN);
  if (digits_confirmed != NULL)
    *digits_confirmed = conf;
  return conf >= digits ? ADH_OK : ADH_EPREC;
}
