/* impl.h -- private to the incremental-superposition solver
   (solver.c, solver-kernel.c, solver-punch.c).  See adhcoef_solver.h,
   "The load by incremental superposition".

   Lengths are scaled by the final contact half-width a (a = 1 here), so
   the strip is described by eta = a/h alone.  The arithmetic is C99
   long double: on x86 the 64-bit-mantissa extended format (about 19
   digits), which is what makes 15 and more confirmed digits possible
   without MPFR's cost; a double-only long double cannot confirm 15
   digits, and the comparison of two discretisations says so. */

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

#ifndef ADH_SOLVER_IMPL_H
#define ADH_SOLVER_IMPL_H

#include <complex.h>
#include "adhcoef_solver.h"

typedef long double sv_real;
typedef long double complex sv_cplx;

/* re + i im with the parts as given (CMPLXL is C11; re + I im would
   turn a -0 real part into +0) */
static inline sv_cplx
sv_cplx_make (sv_real re, sv_real im)
{
  sv_cplx z;
  ((sv_real *) &z)[0] = re;
  ((sv_real *) &z)[1] = im;
  return z;
}

/* The material as the solver needs it. */
typedef struct
{
  sv_real tau, chi, kappa, km1sq;   /* km1sq = kappa^2 - 1 */
  sv_real delta0;                   /* (pi/2)/ch(pi tau/2) */
} sv_mat;

/* The smooth remainders of the derivative kernels (solver-kernel.c):
   r_j(z) = k_j'(z) + 1/z = int_0^oo (1 - L_j) sin(zs) ds and
   rho(z) = chi (k_12'(z) - pi delta(z)) = int_0^oo chi (L_12 - 1) cos(zs) ds,
   in the model's form. */
typedef struct
{
  int model;
  sv_real zmax;                 /* Chebyshev interval [-zmax, zmax] */
  int nr;                       /* Chebyshev terms */
  sv_real *c1, *c2, *c12;       /* their coefficients (model strip) */
  int nodd, neven;              /* the nonzero ones: r_j odd, rho even */
  sv_real *c1o, *c2o, *c12e;    /* c_(2k+1) of r_1, r_2; c_(2k) of rho */
  sv_real chi_c12, b1, b2;      /* by the same s-quadrature */
  /* The kernels themselves, for the punch's displacement (solver-
     approach.c): k_2(z) = -ln|z| + c2 + R_2(z) and chi k_12(z) =
     chi (pi/2) sgn z + P(z), R_2 = int_0^z r_2 (even) and P = int_0^z rho
     (odd); the strip's by Chebyshev series on [-zmax, zmax]. */
  sv_real c2k;                  /* c_2, by the same quadrature */
  int nie, nio;                 /* even terms of R_2, odd terms of P */
  sv_real *cR2e, *cPo;
} sv_kernel;

/* One discretisation. */
typedef struct
{
  int N;          /* degree of phi (even) in the punch traction W phi */
  int M;          /* Chebyshev nodes in eps = c/h */
  int J;          /* terms of w(c)/c in the Volterra collocation */
  sv_real hs;     /* tanh-sinh step in sigma (punch) */
  sv_real hc;     /* tanh-sinh step in c (Volterra rows) */
  sv_real pw;     /* panel width of the s-quadrature of the kernels */
  int pq;         /* Gauss-Legendre nodes per panel */
} sv_disc;

int _adh_sv_mat_set (sv_mat *sm, const adh_material *m);

/* ADH_OK or ADH_ENOMEM. */
int _adh_sv_kernel_init (sv_kernel *k, const sv_mat *sm, int model, sv_real eta,
                    const sv_disc *d);
void _adh_sv_kernel_clear (sv_kernel *k);
/* r_1, r_2, rho at z (|z| <= zmax for the strip model); r1 may be
   NULL. */
void _adh_sv_kernel_eval (sv_real *r1, sv_real *r2, sv_real *rho,
                     const sv_kernel *k, sv_real z);

/* The same at the n points z[l]: r_1, r_2, rho into r[3 l], r[3 l + 1],
   r[3 l + 2], or without r_1 r_2, rho into r[2 l], r[2 l + 1]. */
void _adh_sv_kernel_eval_n (sv_real *r, int with_r1, const sv_kernel *k,
                            const sv_real *z, int n);

/* R_2(z) and P(z) (above). */
void _adh_sv_kernel_eval_int (sv_real *R2, sv_real *P, const sv_kernel *k,
                              sv_real z);

/* Gaussian elimination with partial pivoting of A (n x n, row-major,
   destroyed) x = b, x into b: ADH_OK, or ADH_EPREC for a zero pivot. */
int _adh_sv_solve_dense (sv_real *A, sv_real *b, int n);

/* G = P_2/(m a^2/(2R)) = 2 int_0^1 w(c) dc for w = (m/R) c sum_j W_j
   T_j(2c - 1) (a = 1). */
sv_real _adh_sv_G_of (const sv_real *W, int J);

/* Gauss-Legendre nodes and weights on [-1, 1], n <= 64. */
void _adh_sv_gauss_legendre (sv_real *x, sv_real *w, int n);

/* The family of stick flat punches on [-c, c], 0 < c <= a, with unit
   normal load (solver-punch.c): traction (1/c) W(x/c) phi(x/c), phi of
   degree N solved at M Chebyshev nodes of eps = c/h in [0, eta] and
   interpolated between them. */
/* A tanh-sinh rule in sigma with the Chebyshev polynomials at its nodes. */
typedef struct
{
  int n;
  sv_real *sig, *om;     /* nodes, 1 - sigma */
  sv_real *Tn, *Tm1;     /* T_k(sigma_l) and T_k(sigma_l) - 1 at [l (N+1) + k] */
  sv_cplx *E;            /* weight of W dsigma at node l */
  sv_cplx *phi;          /* scratch */
} sv_nodes;

typedef struct
{
  const sv_mat *sm;
  const sv_kernel *k;
  sv_real eta;
  int N, M;
  sv_nodes A;            /* step hs: the punch and the remainders */
  sv_nodes B;            /* step hs/2: the half-plane part outside */
  sv_real *eps, *bw;     /* eps nodes, barycentric weights */
  sv_real *beta;         /* beta[m (N+1) + n]: the solution at eps_m */
  sv_cplx a0;            /* i/(2 delta_0): the half-plane traction's factor */
  sv_cplx a0t;           /* 1/(2 delta_0): the same under a tangential load */
  sv_real emax;          /* the eps nodes span [0, emax] */
  int tang;              /* the tangential family too (betat) */
  sv_real *betat;        /* its solution, as beta, b_n = beta_n or -i beta_n */
  sv_cplx *mix;          /* _adh_sv_punch_mix_prepare's: the tangential
                            phi, then the A and B nodes' sums */
  sv_real *brt;          /* the tangential br */
  sv_cplx ps1[2];        /* phi(1) - a_0 of either family */
  sv_real mix_c;         /* the half-width prepared */
  sv_cplx *b;            /* scratch of _adh_sv_punch_kernel: N + 1 */
  sv_real *br;           /* real scratch of _adh_sv_punch_kernel: N + 1 */
  sv_real *bf;           /* scratch of _adh_sv_punch_phi: M + 1 */
  sv_real *kz, *kr;      /* scratch of the kernels' remainders at the A
                            nodes: their z, then r_2, rho (2 A.n) */
  sv_real *cf;           /* scratch of phi's sums at the A or B nodes
                            (4 B.n: the inclined load's two families) */
} sv_punch;

int _adh_sv_punch_init (sv_punch *p, const sv_mat *sm, const sv_kernel *k,
                   sv_real eta, const sv_disc *d);
/* The family for the inclined load: eps nodes on [0, emax] (the
   increments' half-widths reach (a + b)/2), and beside the unit normal
   load the unit tangential one (int Q = 1, q_1 even, q_2 odd). */
int _adh_sv_punch_init_incl (sv_punch *p, const sv_mat *sm,
                             const sv_kernel *k, sv_real eta, sv_real emax,
                             const sv_disc *d);
void _adh_sv_punch_clear (sv_punch *p);
/* m dv'/dP_2 at x from the increment of half-width c < x (a = 1), with
   xmc = x - c given accurately: the kernel of the Volterra equation.
   Uses p's scratch (one thread per sv_punch). */
sv_real _adh_sv_punch_kernel (sv_punch *p, sv_real x, sv_real c, sv_real xmc);
/* The inclined load's kernel: m dv'/dP_2 at X = c + xmc > c from the
   increment of half-width c centred at 0 carrying (L + i) dP_2 (needs
   _adh_sv_punch_init_incl): prepare at c, then evaluate at any xmc and
   L (both use p's scratch). */
void _adh_sv_punch_mix_prepare (sv_punch *p, sv_real c);
sv_real _adh_sv_punch_mix_eval (sv_punch *p, sv_real xmc, sv_real L);

/* One discretisation's solution (solver.c): the kernels, the punch
   family and w(c) = (m/R) c sum_j W[j] T_j(2c - 1) (a = 1), kept for the
   stresses (solver-stress.c). */
typedef struct
{
  sv_kernel k;
  sv_punch p;
  int J;
  sv_real *W;
  sv_real G;             /* P_2/(m a^2/(2R)) */
  sv_disc d;             /* the discretisation (the stresses' rules) */
  sv_real gx[64], gw[64];   /* d.pq Gauss-Legendre nodes (stresses) */
} sv_sol;

/* ADH_OK, ADH_EPREC (singular system) or ADH_ENOMEM; s is cleared on
   failure. */
int _adh_sv_solve (sv_sol *s, const sv_mat *sm, int model, sv_real eta,
              const sv_disc *d);
void _adh_sv_sol_clear (sv_sol *s);

/* phi's Chebyshev coefficients b[0..N] (b_n = i beta_n or beta_n) at
   eps, interpolated (W a_0 alone for the half-plane). */
void _adh_sv_punch_phi (sv_cplx *b, const sv_punch *p, sv_real eps);

/* G = P_2/(m a^2/(2R)) for one discretisation. */
int _adh_sv_load_G (sv_real *G, const sv_mat *sm, int model, sv_real eta,
               const sv_disc *d);

/* The discretisation of level L (solver-api.c). */
void _adh_sv_disc_level (sv_disc *d, int model, sv_real eta, int L);
/* Significant digits on which a and b agree, |a - b| < 10^-(d + 1) |b|,
   0 ... 19. */
int _adh_sv_agree (sv_real a, sv_real b);
/* eta to long double, and the material; ADH_ELIMIT/ADH_ERANGE as
   adh_solver_G. */
int _adh_sv_args (sv_mat *sm, sv_real *e, adh_solver_kernel *model,
             const adh_material *m, adh_solver_kernel model_in, const mpq_t eta);

/* The approach of one discretisation (solver-approach.c): Gd = d/(a^2/
   (2R)) = 2 int_0^1 w(c) Delta(c) dc (a = 1, m/R = 1) and Delta(a) = m
   delta(a), the unit flat punch's rigid displacement at the final
   half-width (the stiffness dP_2/dd is m/Delta(a)).  ADH_ENOMEM. */
int _adh_sv_approach (sv_real *Gd, sv_real *Delta, const sv_sol *s);

/* Q(xi) = q(a xi)/(m a/R) for 0 <= xi <= 1 (solver-stress.c), by the
   rules of s->d.  Uses s->p's scratch: one thread per sv_sol. */
sv_cplx _adh_sv_traction (const sv_sol *s, sv_real xi);

#endif
