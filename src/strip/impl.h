/* impl.h -- declarations private to the strip module.

   The public side (include/adhcoef_strip.h) is the problem handle and
   one call per quantity; what stands behind those calls is here: the
   kernel constants by quadrature (constants.c), the series (2.19) and
   the closed form (2.22) (load.c), the O((a/h)^2) model's series in a
   (order2.c), their state for one strip at one precision (series.c), the
   collocation in MPFR (colloc.c), the solution formula (2.6) by
   quadrature (stress.c). */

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

#ifndef ADH_STRIP_IMPL_H
#define ADH_STRIP_IMPL_H

#include "internal.h"
#include "adhcoef_strip.h"
#include "adhcoef_solver.h"

/* C99 has no M_PI or M_LN2 */
#define ADH_PI 3.14159265358979323846
#define ADH_LN2 0.69314718055994530942

/* ---------------------------------------------------------------- */
/* The constants of the kernels (constants.c).

   These values come from the double-exponential quadrature of
   adhcoef_quad.h: its error is an estimate, not a proof.  They are
   verified the way quadrature values can be: by two independent
   precisions and forms that must round to the same digits, with the
   estimated error far below half a unit of the last digit. */

/* The constants of one quadrature of the kernels (_adh_const_eval): the
   first eight of adhcoef_strip.h's list, c_1 ... chi b_12. */
#define ADH_KERNEL_N 8

/* Guard of the verification: the estimated error times 2^this must still
   leave the D-digit rounding decided. */
#define ADH_CONST_SAFETY_BITS 16

/* The two ways to the same constants:
   - ADH_CONST_FORM_SPLIT: the integrals above as they stand, on [0, 1]
     (tanh-sinh) and [1, oo) (half-line rule), with gamma_E;
   - ADH_CONST_FORM_HALFLINE: one half-line quadrature of exact rewrites,
       c_j = int_0^oo (L_j - 1 + e^-s)/s ds,   b_j = -(1/2) int_0^oo (L_j - 1) s ds
     (from int_0^1 (1 - e^-s)/s ds - int_1^oo e^-s/s ds = gamma_E and
     int_0^1 s ds = 1/2); no gamma_E, other nodes, about a third of the
     cost.
   The L_12 constants come from the moments in both, over [0, 1] + [1, oo)
   or [0, oo). */
enum { ADH_CONST_FORM_SPLIT = 0, ADH_CONST_FORM_HALFLINE = 1 };

/* One evaluation at absolute precision prec (>= 16): val[i] (initialised
   by the caller, any precision) and err[i] (ditto, 53 bits are plenty),
   an estimate of |val[i] - exact| including the final rounding, for
   i < ADH_KERNEL_N.  An undefined constant gets NaN in both.
   ADH_OK; ADH_EPREC when a quadrature did not reach its tolerance 2^-prec
   (the values are then the best found, with their larger estimates);
   ADH_ENOMEM.  Cost: one or two quadratures of 7 integrands sharing one
   expm1 or exp per node. */
int _adh_const_eval (mpfr_t *val, mpfr_t *err, const adh_material *m,
                    mpfr_prec_t prec, int form);

/* Two evaluations (v1, e1), (v2, e2) with estimated errors, accepted by
   _adh_accept with the safety 2^ADH_CONST_SAFETY_BITS (constants.c); with
   digits > 0 the ball b must round to that many (buf: scratch). */
int _adh_const_accept (adh_ball *b, const mpfr_t v1, const mpfr_t e1,
                       const mpfr_t v2, const mpfr_t e2, int digits,
                       char *buf);

/* rop = 1/x as a ball: rop->mid (initialised by the caller, its
   precision is kept) = 1/x->mid rounded to nearest, radius
   r/(|m| (|m| - r)) plus that rounding, rounded up.  ADH_EROUND when the
   ball x contains 0. */
int _adh_const_ball_inv (adh_ball *rop, const adh_ball *x);



/* ---------------------------------------------------------------- */
/* The load series and the closed form (load.c).                     */

/* The two forms of G (load.c): (2.17), and the equilibrium form P. */
enum { ADH_LOAD_FORM_217 = 0, ADH_LOAD_FORM_P = 1 };

#define ADH_LOAD_TERMS_LIMIT 200000L   /* rows of the engine for a series */
#define ADH_LOAD_K_LIMIT 100001L       /* largest K of the closed form */

typedef struct adh_load_series adh_load_series;

/* How a sum was cut (_adh_series_cut in load.c): N terms summed (the
   closed form: N = K), log_err the natural log of the estimated
   truncation error (absolute, in the sum; -inf: none), limited = 1 when
   the target was out of reach and N is the optimal truncation point. */
typedef struct
{
  long N;
  double log_err;
  int limited;
} adh_trunc;

/* The one truncation rule of the strip's series (load.c; order2.c uses
   it too): terms with ln |T_k| <= lt[k] + k lx, cut at the first
   N >= nmin whose tail estimate 4 |T_N|/(1 - q_N), q_N the largest ratio
   of the last four terms, is below e^log_tol, or at the smallest estimate
   once the terms turn up by 2^32 (tr->limited); ADH_ELIMIT if neither
   happens within n terms. */
int _adh_series_cut (adh_trunc *tr, const double *lt, long n, double lx,
                    double log_tol, long nmin);

/* Rows 0..nrows (>= 4) of the engine at about 2^-bits: the terms of G
   for n <= nrows - 2 and the closed form's pieces for every odd
   3 <= K <= nrows - 1.  ADH_ELIMIT beyond ADH_LOAD_TERMS_LIMIT; or the
   engine's status. */
int _adh_load_series_new (adh_load_series **s, const adh_material *m,
                         mpfr_prec_t bits, long nrows);
void _adh_load_series_free (adh_load_series *s);
long _adh_load_series_count (const adh_load_series *s);  /* terms stored */
long _adh_load_series_kmax (const adh_load_series *s);   /* largest K */
void _adh_load_series_delta1 (adh_ball *rop, const adh_load_series *s);
/* r_K; ADH_ERANGE if K is not an odd 3 <= K <= kmax. */
int _adh_load_series_rK (adh_ball *rop, const adh_load_series *s, long K);

/* The coefficients of Psi(u) = a^-1 R psi(a u) = sum_k w[k] |u|^(k+1)
   at x = mu a, in double: w[k] = x^k A_{k+1}^0 for k < N (K = 0, the
   series) or k <= K-2 and then w[K-1] = x^(K-1) A_K^+ (closed form K,
   where *cK = x^(K-1) r_K, the modified punch's term, else 0).  w holds
   N (or K) values; returns the count, -1 for a K not stored. */
long _adh_load_series_psi (double *w, double *cK, long N, long K,
                          const adh_load_series *s, const mpfr_t x);

/* The series route: G(x) = P_2/(m a^2/(2R)) as a ball (G initialised), x
   = mu a a ball, summed to the cut of _adh_series_cut for the absolute
   target e^log_tol (or to the smallest term: tr->limited), its estimate
   in the radius.  tr may be NULL.  ADH_ELIMIT: more terms are needed
   than stored. */
int _adh_load_G_series (adh_ball *G, adh_trunc *tr, const adh_load_series *s,
                       const adh_ball *x, double log_tol, int form);

/* The closed-form route: G_K of (2.22) for the first odd K whose error
   estimate 4 |r_K| |x|^(K-1) (load.c) meets e^log_tol (or the K of the
   smallest: tr->limited), the estimate in the radius; with K > 0 given,
   that K and no estimate (the modified punch's own load).  tr->N = K.
   ADH_ELIMIT: more rows are needed; ADH_ERANGE: K given not stored. */
int _adh_load_G_closed (adh_ball *G, adh_trunc *tr, const adh_load_series *s,
                       const adh_ball *x, double log_tol, long K, int form);

/* The approach's weights (load.c, _adh_load_Gd): L = ln(h/a) + C0, K1,
   q = 1 + tau^2 as balls. */
typedef struct
{
  adh_ball L, K1, q;
} adh_approach_w;

/* Gd = d/(a^2/(2R)) of (1.4) by the terms of G (form 2.17) each weighted
   by the integral of the flat punch's displacement against its increment
   (docs/math.md, "The approach"): the first N terms and (K > 0: N = K -
   1) the closed form's x^(K-1) term, the estimate e^log_err of G's sum
   (as _adh_load_G_series / _closed give it) times the largest weight in
   the radius.  ADH_ERANGE for N or K beyond the terms stored. */
int _adh_load_Gd (adh_ball *Gd, const adh_load_series *s, const adh_ball *x,
                  const adh_approach_w *aw, long N, long K, double log_err);

/* The series truncated after N terms, without its tail (for the tests
   of convergence); ADH_ERANGE for N beyond the terms stored. */
int _adh_load_G_truncated (adh_ball *G, const adh_load_series *s,
                          const adh_ball *x, long N, int form);

/* G and G' from the midpoints of N terms, form (2.17): for Newton. */
void _adh_load_G_approx (mpfr_t G, mpfr_t dG, const adh_load_series *s,
                        const mpfr_t x, long N);

/* A lower bound of delta_0 (2 G + x G')/2 over |x| <= X (K > 0: of the
   closed form K): positive when P_2 increases with a there; NAN when the
   terms cannot be cut. */
double _adh_load_slope_lower (const adh_load_series *s, double X, long K);

/* ---------------------------------------------------------------- */
/* The O((a/h)^2) model (order2.c).                                  */

typedef struct adh_order2 adh_order2;

/* The most terms of the O((a/h)^2) series: where its cut is not found by
   then, the terms fall too slowly for the series to be the cheap route,
   and the collocation answers. */
#define ADH_ORDER2_TERMS_LIMIT 6144L

/* The physical inputs: m, 1/R, mu = chi c_12/h, beta_j = 2 b_j/h^2. */
typedef struct
{
  adh_ball m, inv_R, mu, beta1, beta2;
  mpfr_prec_t tol_bits;   /* the cut's relative target 2^-(tol_bits + 8); 0: bits */
} adh_order2_input;

/* The power series in a of P_2, M_1, psi, c, rho, with as many terms as
   the cut at amax asks for (and half as many again).  ADH_ELIMIT: more
   than ADH_LOAD_TERMS_LIMIT would be needed. */
int _adh_order2_new (adh_order2 **o, const adh_material *m,
                    const adh_order2_input *in, mpfr_prec_t bits,
                    double amax);
void _adh_order2_free (adh_order2 *o);
long _adh_order2_count (const adh_order2 *o);
/* P_2(a) as a ball, cut as _adh_load_G_series; second = 1: summed to the
   first cut past N + N/4 whose estimate is no larger (the second
   evaluation of the row).  tr may be
   NULL.  ADH_ELIMIT: more terms needed. */
int _adh_order2_load (adh_ball *P2, adh_trunc *tr, const adh_order2 *o,
                     const mpq_t a, int second);
/* P_2 and dP_2/da from the midpoints, for Newton's method. */
void _adh_order2_approx (mpfr_t P, mpfr_t dP, const adh_order2 *o,
                        const mpfr_t a);
/* A lower bound of (dP_2/da)/a over 0 < a <= A; NAN if not cut. */
double _adh_order2_slope_lower (const adh_order2 *o, double A);
/* In double, for the stresses: psi[k] = p_k (psi(x) = sum p_k x^k,
   k < N), and M_1(a), c(a), rho(a) from N terms. */
void _adh_order2_state (double *psi, double *M1, double *c, double *rho,
                       const adh_order2 *o, const mpq_t a, long N);

/* ---------------------------------------------------------------- */
/* The inclined load P_1 = L P_2 (inclined-hp.c, inclined.c).        */

/* The half-plane's beta = b/a and G = P_2/(m a^2/(2R)) at precision p,
   err an estimate of the larger error of the two: by the increments
   (the closed form in 2F1) and by the final state (the paper's (2.7)).
   ADH_EPREC when the iteration fails.  The final state's secants start
   from start, the closed form's root: no pilot of its own and fewer
   steps, and the root found is still the final state's own (the start
   only picks which). */
int _adh_incl_hp_closed (mpfr_t beta, mpfr_t G, mpfr_t err, const mpfr_t tau,
                         const mpfr_t L, mpfr_prec_t p);
int _adh_incl_hp_static (mpfr_t beta, mpfr_t G, mpfr_t err, const mpfr_t tau,
                         const mpfr_t L, mpfr_prec_t p, const mpfr_t start);
/* The final state's slopes k_+, k_- at beta (phi' = k x/R), in double. */
int _adh_incl_hp_slopes (double *k, const mpfr_t beta, const mpfr_t tau,
                         const mpfr_t L, mpfr_prec_t p);
/* (1.4)'s beta1 = b/a and G at eps = mu a by the collocation of N
   Chebyshev terms (inclined.c) of one of its two systems: the entering
   ends' increments, or the final state's (2.7) and resultant with the
   stuck slopes as unknowns; the sigma integrals with step 1/steps, at
   precision p.  Newton starts from the half-plane's hp = (beta, G, k_+,
   k_-).  ADH_EPREC when it does not converge. */
enum { ADH_INCL_INCREMENTS = 0, ADH_INCL_FINAL = 1 };
/* A general loading law P_1 = N(P_2) for _adh_incl_colloc (NULL there:
   P_1 = L P_2).  P_2 = S p in the collocation's scaled load p (G =
   p(1)), S = m A^2/(2R) given at the working precision or more.  Out:
   P1 = P_1(A)/S by the system's own route (the increments: 2 int_0^1
   N'(P_2(s)) s V(s) ds, which never calls N itself; the final state:
   N(S G)/S), and the largest |N'| met by the last residual (at the
   solution) with the P_2 where it was (worst, at; wdN that |N'| at
   the law's precision).  A law that fails or
   returns a NaN or an infinity makes the collocation return
   ADH_INCL_LAW_FAILED with st (the law's own value, or ADH_ERANGE) and
   adh_message set: no halving of mu a nor another route is tried then. */
typedef struct
{
  adh_strip_law f;
  void *data;
  mpfr_t S;
  mpfr_t P1, at, wdN;
  double worst;
  int st;
} _adh_incl_law;
#define ADH_INCL_LAW_FAILED (-1)
/* N(P2), N'(P2) at the precision of N, dN through the law, checked
   finite; ADH_OK or ADH_INCL_LAW_FAILED (law->st and the message set). */
int _adh_incl_law_at (mpfr_t N, mpfr_t dN, const mpfr_t P2,
                      _adh_incl_law *law);
/* ADH_OK, or ADH_INCL_LAW_FAILED (law->st = ADH_ERANGE, the message)
   when |dN| > ADH_STRIP_SHEAR_LIMIT by more than dN's rounding, P2
   where it was. */
int _adh_incl_law_slope (_adh_incl_law *law, const mpfr_t dN,
                         const mpfr_t P2);
int _adh_incl_colloc (mpfr_t beta1, mpfr_t G, const mpfr_t tau,
                      const mpfr_t L, const mpfr_t eps, const double *hp,
                      int sys, long N, double steps, mpfr_prec_t p,
                      _adh_incl_law *law);
/* The solution kept for the stresses (inclined-api.c): the degrees N1
   (the increments) and N2 (the final state) and the coefficients in
   double, final = 0 where the final state found none; N1 = N2 = 0 for
   the half-plane, whose state is hp = (beta, G, k_+, k_-).  For the
   O((a/h)^2) model (o2) fin holds the increments at N2 (V then beta),
   and e1, e2 its beta_1 A^2, beta_2 A^2. */
typedef struct
{
  long N1, N2;
  double *inc, *fin;
  int final, o2;
  double tau, eps, hp[4], e1, e2;
} adh_incl_keep;
/* The O((a/h)^2) increments' bracket p0 + p1 u + p2 u^2 (u = x/A) of the
   increment at time s with beta(s) = bs (inclined.c, bracket2, at 64
   bits): p[0..5] = re, im of p0, p1, p2. */
int _adh_incl_bracket2 (double *p, double s, double bs, double tau, double L,
                        double eps, double e1, double e2);
void _adh_incl_keep_clear (adh_incl_keep *k);
/* adh_strip_inclined, keeping the solution (keep may be NULL; zeroed by
   the caller, cleared by _adh_incl_keep_clear). */
int _adh_incl_solve (adh_ball *b, adh_ball *P1, adh_ball *P2,
                     adh_strip_result *res, adh_strip *s, const mpq_t L,
                     const mpq_t a, int digits, adh_incl_keep *keep);
/* The same, and the solution's Chebyshev coefficients in double into
   coef (2N of them, V then beta, for the increments; 4N, k_+, k_-, beta
   then Pi, for the final state): the stresses' state; eb (NULL for
   (1.4)) = beta_1 A^2, beta_2 A^2 of the O((a/h)^2) model (the
   increments only). */
int _adh_incl_colloc_coef (mpfr_t beta1, mpfr_t G, double *coef,
                           const mpfr_t tau, const mpfr_t L, const mpfr_t eps,
                           const double *hp, int sys, long N, double steps,
                           mpfr_prec_t p, _adh_incl_law *law,
                           const mpfr_t *eb);

/* ---------------------------------------------------------------- */
/* The strip and the punch by the series (series.c).                 */

typedef struct
{
  adh_material mat;
  mpq_t E, h, R;          /* exact */
  mpfr_prec_t bits, prec; /* target and working precision */
  long K;                 /* 0, or the closed form's K chosen by the user */
  adh_ball chi_c12;      /* quadrature, radius as series.c says */
  adh_ball mu;           /* chi c_12/h */
  adh_ball mfac;         /* m/(2R) */
  adh_ball delta1;
  double b2;              /* b_2, for the model error */
  adh_ball b1x, b2x;     /* b_1, b_2 as balls (quadrature, as chi c_12) */
  adh_ball c2x;          /* c_2, for the approach (the same quadrature) */
  int order;              /* 1: the paper's model (1.4); 2: with b_1, b_2 */
  adh_order2 *o2;         /* order 2: built on demand for a <= o2_amax */
  double o2_amax;
  adh_load_series *ser;   /* built on demand for |mu a| <= xmax */
  double xmax;
  double log_tol;         /* the cut's target in G: 2^-(bits + 8), or as
                             _adh_series_set_tol set it */
  mpfr_prec_t tol_bits;   /* 0, or the bits of that target */
} adh_series;

/* One row of the load table, by the series route (or the user's closed
   form K). */
typedef struct
{
  adh_ball a, eta, x, P2, P2_hp, ratio;   /* x = mu a */
  long terms;
  adh_trunc trunc;     /* how G was cut */
  adh_ball P2_o2;      /* order 2: P_2 of the O(eta^2) model */
  long terms_o2;
  int status_o2;       /* order 2: the status of its series (P2_o2) */
} adh_series_point;

/* E, h, R > 0 (not checked here); nu or kappa given (rational kappa).
   Status of the chi c_12 quadrature (ADH_EPREC if its two evaluations
   disagree). */
int _adh_series_init (adh_series *st, const adh_material *m, const mpq_t E,
                    const mpq_t h, const mpq_t R, mpfr_prec_t bits, long K);
void _adh_series_clear (adh_series *st);
/* Cut the series at 2^-(tol_bits + 8) whatever the working precision
   (before _adh_series_prepare): a Ziv loop then raises the precision of
   the terms without moving the cut onto the plateau's floor. */
void _adh_series_set_tol (adh_series *st, mpfr_prec_t tol_bits);
/* Make the series (and the closed form, and order 2's series) cover
   0 < a <= amax: rows are added until both routes can be cut there. */
int _adh_series_prepare (adh_series *st, const mpq_t amax);

void _adh_series_point_init (adh_series_point *pt, mpfr_prec_t prec);
void _adh_series_point_clear (adh_series_point *pt);
/* The row at a (pt->a is left alone), by the series route cut at
   st->log_tol (the closed form if st->K > 0); status of the cut. */
int _adh_series_load (adh_series_point *pt, adh_series *st, const mpq_t a,
                    int form);
/* G at x = mu a by the closed form, K automatic (st->K = 0): for the
   second route of series-route.c. */
int _adh_series_G_closed (adh_ball *G, adh_trunc *tr, adh_series *st,
                        const adh_ball *x);
/* The a with P_2(a) = P > 0 (order 2: P2_order2(a) = P), verified: pt->a
   holds a ball around the root and the rest of pt the row at its
   midpoint.  ADH_EROUND: the bracket could not be verified at this
   precision; ADH_ERANGE: P_2 not shown increasing up to a (the root may
   not be unique). */
int _adh_series_solve (adh_series_point *pt, adh_series *st, const mpq_t P);
/* The series route of a load point (series-route.c): P2 and ratio (either
   initialised; ratio may be NULL) accepted from two estimates at D
   digits, res's routes, basis, terms and K filled.  ADH_EROUND: refine
   the precision; ADH_ELIMIT: the series cannot fix D digits here
   (res->digits the number it fixes, 0 if none); ADH_SERIES_SHORT: the
   cut needs more rows than stored (_adh_series_grow, then again). */
#define ADH_SERIES_SHORT 100   /* internal: the stored rows ran out */
int _adh_series_route (adh_ball *P2, adh_ball *ratio, adh_strip_result *res,
                       adh_series *st, adh_series_point *pt, const mpq_t a,
                       int D);

/* Contact stresses (stress.c), in double complex arithmetic inside;
   a complex value crosses the API as double[2] = { re, im }, the layout
   C99 gives double complex. */

/* Agreement asked of two quadrature levels, relative to max |Q|. */
#define ADH_STRESS_TOL 1e-11

typedef struct
{
  double tau, chi, Bstar;   /* B* = 1/(pi (1 - chi^2)) */
  long n, K;
  double *w, *dc;           /* Psi(t) = sum_k w[k] T_k(2t - 1), t = |u|, and
                               dPsi/dt = sum_k dc[k] T_k(2t - 1) */
  double cK;                /* closed form: Re F gains cK u^K */
  double shift;             /* the constant of Im F: mu P_2 R/(m a) (and
                               beta_1 M_1 R/(m a) for order 2) */
  double slope;             /* Re F = slope u (+ cK u^K): 1, or R rho(a) */
} adh_stress;

/* From a load point computed by _adh_series_load (same strip). */
int _adh_stress_init (adh_stress *s, const adh_series *st,
                     const adh_series_point *pt);
/* From Psi(t) = sum_k psi[k] t^(k+1), k < n, at precision prec (the
   collocation's solution), and the constants of F. */
int _adh_stress_init_poly (adh_stress *s, double tau, const mpfr_t *psi,
                           long n, mpfr_prec_t prec, double slope,
                           double shift);
void _adh_stress_clear (adh_stress *s);
/* F(u) = f~(a u)/(m a/R). */
void _adh_stress_F (double F[2], const adh_stress *s, double u);
/* Q(u) = q(a u)/(m a/R), -1 <= u <= 1 (0 at the ends); *Qcoarse (may be
   NULL) the same at the coarser step.  ADH_ERANGE outside [-1, 1]. */
int _adh_stress_Q (double Q[2], double Qcoarse[2], const adh_stress *s,
                  double u);

/* Double the rows of the strip's series (a smaller |mu| a than the one
   it was prepared for may need more before its terms turn up). */
int _adh_series_grow (adh_series *st);

/* q with m/(2R) = pi q exactly: q = E f/(4R), m = (pi E/2) f the
   modulus of the problem, f = 1/(1 - nu^2) in plane strain (nu = (3 -
   kappa)/4 for a kappa given), 1 in plane stress (series.c).  ADH_ERANGE
   for a material given by a tau other than 0, which fixes no nu. */
int _adh_strip_mfac_q (mpq_t q, const adh_material *m, const mpq_t E,
                       const mpq_t R);

/* ---------------------------------------------------------------- */
/* The series-free solver of (1.4) and the O((a/h)^2) model in MPFR
   (colloc.c): Psi(t) = sum_j psi[j] t^(j+1), j < J, on the contact
   [0, A] scaled to [0, 1]; see colloc.c for the equations. */
enum { ADH_COLLOC_NODES_FIRST = 0, ADH_COLLOC_NODES_SECOND = 1 };
/* Working bits per degree that the monomial basis costs. */
#define ADH_COLLOC_BITS_PER_DEGREE 2.6

typedef struct
{
  mpfr_t X, B1, B2;   /* mu A, beta_1 A^2, beta_2 A^2 (0, 0 for (1.4)) */
} adh_colloc_in;

typedef struct
{
  mpfr_prec_t prec;
  long J;
  int nodes;
  mpfr_t *psi;                 /* the solution, J values */
  /* the scalars and the moments of Psi's powers (colloc.c) */
  mpfr_t tau, delta0, delta2, k, X, B1, B2;
  mpfr_t *L1c, *L2c, *L3c;
} adh_colloc;

void _adh_colloc_init (adh_colloc *c);
void _adh_colloc_clear (adh_colloc *c);
/* Solve at degree J with the points of kind `nodes`, at working
   precision prec (moments from the engine at prec).  ADH_EPREC: the
   system is singular; ADH_ENOMEM; or the engine's status. */
int _adh_colloc_solve (adh_colloc *c, const adh_material *m,
                       const adh_colloc_in *in, long J, int nodes,
                       mpfr_prec_t prec);
/* The largest degree of the finer collocation of a pair: its cost grows
   like J^3 at 2.6 J bits, about 3 s for the pair at J = 240. */
#define ADH_COLLOC_DEGREE_LIMIT 240

/* G = P_2/(m A^2/(2R)) by two collocations (colloc-load.c) that agree to
   `digits`: G (initialised) the finer one's value within twice their
   difference, rounding to `digits`; keep (initialised by
   _adh_colloc_init) the finer solution.  *reachable: the digits the
   largest pair would confirm at the rate seen; *degree the finer
   degree.  ADH_ELIMIT: beyond ADH_COLLOC_DEGREE_LIMIT; ADH_EPREC: no
   agreement (or no convergence). */
int _adh_colloc_load (adh_ball *G, int *reachable, long *degree,
                      adh_colloc *keep, const adh_material *m,
                      const adh_colloc_in *in, int digits);
/* The approach beside G (docs/math.md, "The approach"): with L = ln(h/A)
   + C0, K1, X = mu A and q = 1 + tau^2 (any precision),
     Gd = d/(A^2/(2R)) = 2 [L P^(1) + int_0^1 P^/s - X K1 (P^(1) - int P^)
                           - X^2 (q/2) (P^(1) - 2 int P^ s)],
   the integrals by tanh-sinh (adh_quad_finite).  The pair must agree on
   G and on Gd to `digits`; Gd (initialised) as G. */
typedef struct
{
  mpfr_t L, K1, X, q;
} adh_colloc_ap;
int _adh_colloc_approach (adh_ball *G, adh_ball *Gd, int *reachable,
                          long *degree, adh_colloc *keep,
                          const adh_material *m, const adh_colloc_in *in,
                          const adh_colloc_ap *ap, int digits);
/* The pilot alone: the digits the largest pair would confirm, from the
   pair of degrees 20 and 32 at low precision (in's values need only that
   precision: the decision costs milliseconds, before constants of many
   digits are computed). */
int _adh_colloc_pilot (int *reachable, const adh_material *m,
                       const adh_colloc_in *in);
/* The digits the largest pair confirms, from a pair of coarse degree J0
   that agreed to d0 digits. */
int _adh_colloc_digits_reachable (long J0, double d0);

/* P^(s) and M^(s) (either may be NULL) at 0 < s <= 1 from the solution:
   P_2(A s) = (m A^2/R) P^, M_1(A s) = (m A^3/R) M^. */
int _adh_colloc_at (mpfr_t P, mpfr_t M, const adh_colloc *c,
                    const mpfr_t s);

/* ---------------------------------------------------------------- */
/* The approach (approach-constants.c, approach.c).                  */

/* Lambda_c, Lambda_1s by one form at absolute precision prec: val[0],
   val[1] and their error estimates err[0], err[1] (as _adh_const_eval). */
int _adh_lambda_eval (mpfr_t *val, mpfr_t *err, const adh_material *m,
                      mpfr_prec_t prec, int form);
/* Lambda_c and Lambda_1s as balls from two forms (_adh_const_accept), at
   bits (digits = 0) or rounding to `digits`. */
int _adh_lambda_balls (adh_ball *lc, adh_ball *l1s, const adh_material *m,
                       mpfr_prec_t bits, int digits);
/* The unit flat punch's displacement of (1.4), m delta(c) = ln(h/c) + C0
   - mu c K1 - (mu c)^2 (1 + tau^2)/2: its constants C0 = c_2 - (2T/pi)
   Lambda_c - chi T gamma_0 and K1 = (2T/pi)(tau Lambda_c - Lambda_1s) +
   chi T + tau, and the balls they come from, to about 2^-bits. */
typedef struct
{
  adh_ball C0, K1, tau, lc, l1s, chi_c12;
} adh_approach_coefs;

void _adh_approach_coefs_init (adh_approach_coefs *a, mpfr_prec_t p);
void _adh_approach_coefs_clear (adh_approach_coefs *a);
/* c2, chi_c12: those kernel constants as balls to about 2^-bits when
   the caller has them (the series' state), NULL to make them. */
int _adh_approach_coefs (adh_approach_coefs *a, const adh_material *m,
                         mpfr_prec_t bits, const adh_ball *c2,
                         const adh_ball *chi_c12);
/* The eight kernel constants (adh_strip_constants without the
   approach's), val[0 .. ADH_KERNEL_N - 1]. */
int _adh_kernel_constants (adh_ball *val, const adh_material *m,
                           int digits);

/* tau < 1 (kappa < e^pi), where C_1 is defined. */
int _adh_tau_below_one (const adh_material *m);

/* out[0..3] (initialised) = Lambda_c, Lambda_1s, C, C_1 as balls that
   round to `digits` (adhcoef_strip.h). */
int _adh_approach_constants (adh_ball *out, const adh_material *m,
                             int digits);

/* ---------------------------------------------------------------- */
/* The problem handle (problem.c) and what its calls cache (load.c's
   chain, quantity.c). */

#define SET_NU 1u
#define SET_KAPPA 2u
#define SET_E 4u
#define SET_H 8u
#define SET_R 16u

/* One load point as the chain found it: every quantity at a, digits. */
typedef struct
{
  int valid;
  mpq_t a;
  int digits;
  adh_ball P2, ratio;
  adh_strip_result res;
  /* the approach at the same a and digits, when asked (has_d) */
  int has_d;
  adh_ball d, S;
  adh_strip_result dres;
} adh_strip_point;

/* Shared judgements on balls (balls.c): x and y overlap; the digits a
   relative error e^l leaves standing, one to spare for the rounding
   test's guard; ln |mid| (-inf for 0); a model's name in a message. */
int _adh_strip_overlap (const adh_ball *x, const adh_ball *y);
int _adh_strip_digits_for (double l, int digits);
double _adh_strip_log_abs (const adh_ball *b);
/* -log10 |x/y - 1| at the larger precision: +inf for equal values, 0
   for a NaN (balls.c; the collocations' agreement). */
double _adh_strip_agreement (const mpfr_t x, const mpfr_t y);
/* The significant digits of v that an absolute error e leaves standing,
   at most D (0: v is below what the routes resolve; the stresses). */
int _adh_strip_digits_at (double v, double e, int D);
/* The stresses' points: 1 <= n <= ADH_STRIP_POINTS_LIMIT, each u in
   [-1, 1] (map says what u is in the message); ADH_OK or the status. */
int _adh_strip_check_points (const double *u, long n, const char *map);
const char *_adh_strip_model_words (adh_strip_model model);

/* Tanh-sinh nodes in double at t = j step, |j| <= jmax, into nd[j + jmax]
   (ts-nodes.c): e = (pi/2) sh t, ce = ch e, the weight (pi/2) ch t/ce^2
   and ex = e^-|e|; a node lies r ex/ce from the nearer end of a piece of
   half-width r.  The stresses and the radius make theirs once. */
typedef struct
{
  double e, ce, weight, ex;
} adh_ts_node;
void _adh_ts_nodes (adh_ts_node *nd, int jmax, double step);
/* The node n mapped to [0, 1]: y and 1 - y, the nearer end's distance
   ex/(2 ce) exact and the other by subtraction from 1 (its weight there is
   step weight/2). */
void _adh_ts_unit (double *y, double *ym, const adh_ts_node *n);

#define ADH_STRIP_SERIES_KEPT 3
struct adh_strip
{
  unsigned set;              /* SET_* bits of the inputs given */
  adh_material mat;
  adh_plane plane;
  mpq_t nu;                  /* as given, for a change of plane */
  mpq_t E, h, R;
  adh_strip_model model;
  long K;
  /* the cache */
  adh_series *ser;           /* the series' state at ser->bits */
  int ser_order;
  /* the last states, ser first: a row of the load asks for P2 (and, past
     40 digits, a probe) at one precision and tolerance and for d at two
     digits more, and a state is costly to make (the radius and the
     kernel constants by quadrature) */
  adh_series *kept[ADH_STRIP_SERIES_KEPT];
  int kept_order[ADH_STRIP_SERIES_KEPT];
  adh_strip_point pt;        /* the last point computed */
  adh_approach_coefs *ac;    /* the approach's constants at ac_bits */
  mpfr_prec_t ac_bits;
};

void _adh_strip_cache_init (adh_strip *s);
/* The pieces of the chain that the stresses share (quantity.c). */
int _adh_strip_check_call (const adh_strip *s, const char *what,
                           const mpq_t a, int D, int limit);
const char *_adh_strip_where (char *buf, size_t n, const adh_strip *s,
                              const mpq_t a);
/* m a^2/(2R) as a ball at precision p. */
void _adh_strip_scale (adh_ball *f, const adh_strip *s, const mpq_t a,
                       mpfr_prec_t p);
int _adh_strip_halfplane (adh_ball *P, adh_strip *s, const mpq_t a, int D);
int _adh_strip_series_state (adh_strip *s, mpfr_prec_t bits, int D);
/* The collocation route at D digits; keep (may be NULL, else
   initialised) gets the finer solution; Gd (may be NULL) the approach
   d/(a^2/(2R)) of (1.4) confirmed with the load. */
int _adh_strip_colloc (adh_ball *P2, adh_ball *ratio, adh_ball *Gd,
                       adh_strip_result *res, adh_strip *s, const mpq_t a,
                       int D, adh_colloc *keep);
/* The approach's weights at a (aw initialised, precision p): L = ln(h/a)
   + C0, K1, q = 1 + tau^2, and X = mu a, from the handle's cached
   constants (approach.c). */
int _adh_strip_approach_w (adh_approach_w *aw, adh_ball *X, adh_strip *s,
                           const mpq_t a, mpfr_prec_t p);
/* The thick-strip law (P2/m)(ln(h/a) + C + C_1 a/h) in rop (approach.c). */
int _adh_strip_approach_law (mpfr_t rop, adh_strip *s, const mpq_t a,
                             const mpfr_t P2);
/* The approach d and the stiffness dP_2/dd at a by the model's chain
   (approach.c), both rounding to D digits; res says how d stands. */
int _adh_strip_approach_set (adh_ball *d, adh_ball *S, const adh_strip *s,
                             const mpq_t a, const mpfr_t gd, const mpfr_t De,
                             int conf, int D);
int _adh_strip_approach (adh_ball *d, adh_ball *S, adh_strip_result *res,
                         adh_strip *s, const mpq_t a, int D);
void _adh_strip_cache_clear (adh_strip *s);

#endif /* ADH_STRIP_IMPL_H */
