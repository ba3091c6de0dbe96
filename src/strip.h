/* strip.h -- the physics of the strip (library-internal): the radius of
   the series (2.19), the load P_2(a) of (2.17) and the contact stresses
   of (2.6).  See docs/math.md, "The load" and docs/convergence.md. */
#ifndef ADH_STRIP_H
#define ADH_STRIP_H

#include "adhcoef.h"

/* C99 has no M_PI or M_LN2 */
#define ADH_PI 3.14159265358979323846
#define ADH_LN2 0.69314718055994530942

/* ---------------------------------------------------------------- */
/* The radius of convergence in x = mu a (radius.c).                 */

/* F(s) = int_0^oo ln |tau + tan(psi + tau u/2)| e^-u du at the phase
   psi = pi/2 - tau s/2: the limit of ln |A_n^0|^(1/n) at phase psi_n
   (radius.c).  tau > 0. */
double adh_radius_F (double tau, double s);

/* rho(tau) = exp(-max F) = 1/limsup |A_n^0|^(1/n), and ln limsup in
   *log_limsup (may be NULL); +inf (and -inf) for tau = 0, where the
   series terminates.  Double precision, about 9 digits. */
double adh_radius (double tau, double *log_limsup);

/* The series is only summed where |x| ADH_RADIUS_MARGIN / rho < 1, and
   its tail is bounded by assuming |t_n| <= C (ADH_RADIUS_MARGIN/rho)^n
   beyond the terms computed, C the largest ratio seen (load.c). */
#define ADH_RADIUS_MARGIN 1.25

/* tau as a double (ln(kappa)/pi when it is not exact). */
double adh_material_tau_d (const adh_material *m);


/* ---------------------------------------------------------------- */
/* Balls with an MPFR radius (xball.c).                              */

typedef struct
{
  mpfr_t mid;   /* at the working precision */
  mpfr_t rad;   /* 64 bits, rounded up: |exact - mid| <= rad */
} adh_xball;

void adh_xball_init (adh_xball *b, mpfr_prec_t prec);   /* 0 +- 0 */
void adh_xball_clear (adh_xball *b);
void adh_xball_set (adh_xball *r, const adh_xball *a);
void adh_xball_set_ball (adh_xball *r, const adh_ball *b);
void adh_xball_set_q (adh_xball *r, const mpq_t q);
void adh_xball_set_si (adh_xball *r, long v);
void adh_xball_set_fr_err (adh_xball *r, const mpfr_t v, const mpfr_t err);
void adh_xball_pi (adh_xball *r);
void adh_xball_mag (mpfr_t rop, const adh_xball *a);  /* |mid| + rad, up */
void adh_xball_add (adh_xball *r, const adh_xball *a, const adh_xball *b);
void adh_xball_sub (adh_xball *r, const adh_xball *a, const adh_xball *b);
void adh_xball_mul (adh_xball *r, const adh_xball *a, const adh_xball *b);
void adh_xball_mul_q (adh_xball *r, const adh_xball *a, const mpq_t q);
/* ADH_EROUND when b contains 0 (r unchanged then). */
int adh_xball_div (adh_xball *r, const adh_xball *a, const adh_xball *b);
/* Into an adh_ball (rop->mid initialised: its precision is kept). */
void adh_xball_get_ball (adh_ball *rop, const adh_xball *a);

/* ---------------------------------------------------------------- */
/* The load series (load.c).                                         */

/* The two forms of G (load.c): (2.17), and the equilibrium form P. */
enum { ADH_LOAD_FORM_217 = 0, ADH_LOAD_FORM_P = 1 };

#define ADH_LOAD_TERMS_LIMIT 200000L   /* terms of the series */
#define ADH_LOAD_K_LIMIT 100001L       /* largest K of the closed form */

typedef struct adh_load_series adh_load_series;

/* The terms of G for |x| <= xmax, accurate to about 2^-bits (K = 0), or
   the closed form (2.22) of the modified punch (2.27), odd K >= 3.
   ADH_ERANGE: xmax is beyond the radius with its margin (or K is not odd
   and >= 3); ADH_ELIMIT: more than ADH_LOAD_TERMS_LIMIT terms would be
   needed; or the engine's status.  rho: the material's adh_radius if
   the caller has it, else 0. */
int adh_load_series_new (adh_load_series **s, const adh_material *m,
                         mpfr_prec_t bits, double xmax, long K, double rho);
void adh_load_series_free (adh_load_series *s);
long adh_load_series_count (const adh_load_series *s);  /* terms stored */
double adh_load_series_rho (const adh_load_series *s);
void adh_load_series_delta1 (adh_xball *rop, const adh_load_series *s);
void adh_load_series_rK (adh_xball *rop, const adh_load_series *s);

/* The coefficients of Psi(u) = a^-1 R psi(a u) = sum_k w[k] |u|^(k+1)
   at x = mu a, in double: w[k] = x^k A_{k+1}^0 for k < N (the series) or
   k <= K-2 and then w[K-1] = x^(K-1) A_K^+ (closed form, where *cK =
   x^(K-1) r_K, the modified punch's term, else 0).  w holds N + 1 (or
   K) values; returns the count. */
long adh_load_series_psi (double *w, double *cK, long N,
                          const adh_load_series *s, const mpfr_t x);

/* G(x) = P_2/(m a^2/(2R)) as a ball (G initialised), x = mu a a ball;
   *terms (may be NULL) the terms summed.  ADH_ERANGE beyond the radius,
   ADH_ELIMIT if |x| needs more terms than stored (|x| > xmax). */
int adh_load_G (adh_xball *G, long *terms, const adh_load_series *s,
                const adh_xball *x, int form);

/* The series truncated after N terms, without its tail (for the tests
   of convergence); ADH_ERANGE for the closed form or N beyond the terms
   stored. */
int adh_load_G_truncated (adh_xball *G, const adh_load_series *s,
                          const adh_xball *x, long N, int form);

/* G and G' from the midpoints, form (2.17): for Newton's method. */
void adh_load_G_approx (mpfr_t G, mpfr_t dG, const adh_load_series *s,
                        const mpfr_t x);

/* A lower bound of delta_0 (2 G + x G')/2 over |x| <= X: positive when
   P_2 increases with a there. */
double adh_load_slope_lower (const adh_load_series *s, double X);

/* ---------------------------------------------------------------- */
/* The O((a/h)^2) model (order2.c).                                  */

typedef struct adh_order2 adh_order2;

/* The physical inputs: m, 1/R, mu = chi c_12/h, beta_j = 2 b_j/h^2, and
   the material's adh_radius rho. */
typedef struct
{
  adh_xball m, inv_R, mu, beta1, beta2;
  double rho;
} adh_order2_input;

/* The power series in a of P_2, M_1, psi, c, rho for 0 < a <= amax at
   about 2^-bits.  ADH_ERANGE: amax beyond the assumed radius (order2.c);
   ADH_ELIMIT: too many terms. */
int adh_order2_new (adh_order2 **o, const adh_material *m,
                    const adh_order2_input *in, mpfr_prec_t bits,
                    double amax);
void adh_order2_free (adh_order2 *o);
long adh_order2_count (const adh_order2 *o);
/* P_2(a) as a ball, *terms the terms summed; ADH_ERANGE, ADH_ELIMIT as
   adh_load_G. */
int adh_order2_load (adh_xball *P2, long *terms, const adh_order2 *o,
                     const mpq_t a);
/* In double, for the stresses: psi[k] = p_k (psi(x) = sum p_k x^k,
   k < N), and M_1(a), c(a), rho(a) from N terms. */
void adh_order2_state (double *psi, double *M1, double *c, double *rho,
                       const adh_order2 *o, const mpq_t a, long N);

/* ---------------------------------------------------------------- */
/* The strip and the punch (strip.c).                                */

typedef struct
{
  adh_material mat;
  mpq_t E, h, R;          /* exact */
  mpfr_prec_t bits, prec; /* target and working precision */
  long K;                 /* 0, or the closed form's K */
  adh_xball chi_c12;      /* quadrature, radius as strip.c says */
  adh_xball mu;           /* chi c_12/h */
  adh_xball mfac;         /* m/(2R) */
  adh_xball delta1;
  double b2;              /* b_2, for the model error */
  adh_xball b1x, b2x;     /* b_1, b_2 as balls (quadrature, as chi c_12) */
  int order;              /* 1: the paper's model (1.4); 2: with b_1, b_2 */
  adh_order2 *o2;         /* order 2: built on demand for a <= o2_amax */
  double o2_amax;
  double rho;             /* the radius in mu a */
  adh_load_series *ser;   /* built on demand for |mu a| <= xmax */
  double xmax;
} adh_strip;

/* One row of the load table. */
typedef struct
{
  adh_xball a, eta, x, P2, P2_hp, ratio;   /* x = mu a */
  long terms;
  adh_xball P2_o2;      /* order 2: P_2 of the O(eta^2) model */
  long terms_o2;
} adh_strip_point;

/* E, h, R > 0 (not checked here); nu or kappa given (rational kappa).
   Status of the chi c_12 quadrature (ADH_EPREC if its two evaluations
   disagree). */
int adh_strip_init (adh_strip *st, const adh_material *m, const mpq_t E,
                    const mpq_t h, const mpq_t R, mpfr_prec_t bits, long K);
void adh_strip_clear (adh_strip *st);
/* Make the series cover 0 < a <= amax. */
int adh_strip_prepare (adh_strip *st, const mpq_t amax);

void adh_strip_point_init (adh_strip_point *pt, mpfr_prec_t prec);
void adh_strip_point_clear (adh_strip_point *pt);
/* The row at a (pt->a is left alone); status of adh_load_G. */
int adh_strip_load (adh_strip_point *pt, adh_strip *st, const mpq_t a,
                    int form);
/* The a with P_2(a) = P > 0, verified: pt->a holds a ball around the root
   and the rest of pt the row at its midpoint.  ADH_EROUND: the bracket
   could not be verified at this precision; ADH_ERANGE: beyond the radius,
   or P_2 not shown increasing up to a (the root may not be unique). */
int adh_strip_solve (adh_strip_point *pt, adh_strip *st, const mpq_t P);

/* ---------------------------------------------------------------- */
/* Contact stresses (stress.c), in double complex arithmetic.        */

#ifndef __cplusplus
#include <complex.h>

/* Agreement asked of two quadrature levels, relative to max |Q|. */
#define ADH_STRESS_TOL 1e-11

typedef struct
{
  double tau, chi, Bstar;   /* B* = 1/(pi (1 - chi^2)) */
  long n, K;
  double *w;                /* Psi(u) = sum_k w[k] |u|^(k+1) */
  double cK;                /* closed form: Re F gains cK u^K */
  double shift;             /* x G/2 = mu P_2 R/(m a) */
  double slope;             /* Re F = slope u (+ cK u^K): 1, or R rho(a) */
} adh_stress;

/* From a load point computed by adh_strip_load (same strip). */
int adh_stress_init (adh_stress *s, const adh_strip *st,
                     const adh_strip_point *pt);
/* The order-2 model's stresses at a (st->o2 built for it), from N terms
   of its series; *M1 = M_1(a) from its moment formula. */
int adh_stress_init_order2 (adh_stress *s, const adh_strip *st,
                            const mpq_t a, long N, double *M1);
void adh_stress_clear (adh_stress *s);
/* F(u) = f~(a u)/(m a/R). */
double complex adh_stress_F (const adh_stress *s, double u);
/* Q(u) = q(a u)/(m a/R), -1 <= u <= 1 (0 at the ends); *Qcoarse (may be
   NULL) the same at the coarser step.  ADH_ERANGE outside [-1, 1]. */
int adh_stress_Q (double complex *Q, double complex *Qcoarse,
                  const adh_stress *s, double u);
#endif

#endif /* ADH_STRIP_H */
