/* adhcoef_strip.h -- the physics of the strip: the constants of its
   kernels, the radius of the series (2.19), the load P_2(a) of (2.17),
   the O((a/h)^2) model and the contact stresses of (2.6).  See
   docs/math.md, "The load" and docs/convergence.md. */
#ifndef ADHCOEF_STRIP_H
#define ADHCOEF_STRIP_H

#include "adhcoef.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---------------------------------------------------------------- */
/* The constants of the kernels (constants.c).

   The kernels of (1.1), with D = 2 kappa ch 2s + 4 s^2 + 1 + kappa^2,
       L_1 = (2 kappa sh 2s + 4s)/D,   L_2 = (2 kappa sh 2s - 4s)/D,
       L_12 = (2 kappa (ch 2s - 1) - 8 s^2/(kappa - 1))/D,
   give k_j(z) = -ln|z| + c_j + b_j z^2 + O(z^4) and
   k_12(z) = (pi/2) sgn z + c_12 z + b_12 z^3 + O(z^5) with (docs/math.md)
       c_j  = int_0^1 L_j/s ds + int_1^oo (L_j - 1)/s ds - gamma_E,
       b_j  = 1/4 - (1/2) [int_0^1 L_j s ds + int_1^oo (L_j - 1) s ds],
       c_12 = int_0^oo (L_12 - 1) ds,
       b_12 = -(1/6) int_0^oo (L_12 - 1) s^2 ds.
   c_12 and b_12 grow like 1/(kappa - 1): at kappa = 1 they are not
   defined, while chi c_12 and chi b_12 (chi = (kappa - 1)/(kappa + 1))
   stay finite and continuous; both are computed directly.

   These values come from the double-exponential quadrature of quad.h:
   its error is an estimate, not a proof.  adh_const_get_str verifies
   them the way quadrature values can be verified: by two independent
   precisions that must round to the same digits, and by the estimated
   error, which must be far below half a unit of the last digit.  The
   engine's values (tau, delta_0, gamma_0, delta_1) and 1/delta_1 derived
   from its ball are rigorous (adh_const_engine_str). */

/* The quadrature constants, in this order. */
enum
{
  ADH_CONST_C1, ADH_CONST_C2, ADH_CONST_C12, ADH_CONST_CHI_C12,
  ADH_CONST_B1, ADH_CONST_B2, ADH_CONST_B12, ADH_CONST_CHI_B12,
  ADH_CONST_N
};

/* The engine's constants, in this order. */
enum
{
  ADH_CONST_TAU, ADH_CONST_DELTA0, ADH_CONST_GAMMA0, ADH_CONST_DELTA1,
  ADH_CONST_INV_DELTA1,
  ADH_CONST_ENGINE_N
};

/* Largest number of digits of adh_const_get_str (the cost grows like
   D^2 log D: about 10 s at D = 1000, see README.md). */
#define ADH_CONST_DIGITS_LIMIT 2000

/* Guard of the verification: the estimated error times 2^this must still
   leave the D-digit rounding decided. */
#define ADH_CONST_SAFETY_BITS 16

/* Names: "c1", "c2", "c12", "chi_c12", "b1", "b2", "b12", "chi_b12", and
   "tau", "delta0", "gamma0", "delta1", "inv_delta1" for the engine's. */
const char *adh_const_name (int i);
const char *adh_const_engine_name (int i);

/* Is constant i defined for m?  c_12 and b_12 are not at kappa = 1. */
int adh_const_defined (const adh_material *m, int i);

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
   i < ADH_CONST_N.  An undefined constant gets NaN in both.
   ADH_OK; ADH_EPREC when a quadrature did not reach its tolerance 2^-prec
   (the values are then the best found, with their larger estimates);
   ADH_ENOMEM.  Cost: one or two quadratures of 7 integrands sharing one
   expm1 or exp per node. */
int adh_const_eval (mpfr_t *val, mpfr_t *err, const adh_material *m,
                    mpfr_prec_t prec, int form);

typedef struct
{
  mpfr_prec_t p1, p2;   /* the two precisions of the last attempt (the
                           accepted one on success) */
  int attempts;
} adh_const_info;

/* str[i] = constant i rounded to nearest with `digits` significant
   digits, as adh_ball_get_str writes it, verified as described above,
   or "" for an undefined one; each str[i] holds ADH_STR_SIZE(digits).
   An attempt evaluates the half-line form at p1 and the split form at
   p2: with p1 = bits(digits) + 32 and p2 = p1 + 64, it is accepted when
   both round to the same digits with their estimated errors times
   2^ADH_CONST_SAFETY_BITS and the two values differ by no more than the
   sum of their estimates; otherwise p1 is raised by half (at least 64
   bits, or what a constant near zero is seen to need) up to
   2 bits(digits) + 4096, beyond which ADH_EPREC (at most a dozen
   attempts).  info may be NULL.
   ADH_ELIMIT for digits outside 1..ADH_CONST_DIGITS_LIMIT. */
int adh_const_get_str (char **str, const adh_material *m, int digits,
                       adh_const_info *info);

/* str[i] for the engine's constants (i < ADH_CONST_ENGINE_N), rigorous:
   adh_run with nmax = 1; 1/delta_1 from delta_1's ball by
   adh_const_ball_inv.  Status of adh_run. */
int adh_const_engine_str (char **str, const adh_material *m, int digits);

/* rop = 1/x as a ball: rop->mid (initialised by the caller, its
   precision is kept) = 1/x->mid rounded to nearest, radius
   r/(|m| (|m| - r)) plus that rounding, rounded up.  ADH_EROUND when the
   ball x contains 0. */
int adh_const_ball_inv (adh_ball *rop, const adh_ball *x);

/* For a material given by tau (kappa not rational): kappa = exp(pi tau)
   and chi = tanh(pi tau/2) correctly rounded to `digits` digits, by
   interval arithmetic from the exact tau (rigorous).  ADH_EPREC beyond
   the precision cap. */
int adh_const_kappa_chi_str (char *kappa, char *chi, const adh_material *m,
                             int digits);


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

/* The largest |mu| a where the series converges with a margin of 25 %
   (adhcoef radius prints it).  The load no longer stops there: the terms
   fall over a long plateau before the radius matters (load.c,
   docs/convergence.md). */
#define ADH_RADIUS_MARGIN 1.25

/* tau as a double (ln(kappa)/pi when it is not exact). */
double adh_material_tau_d (const adh_material *m);


/* ---------------------------------------------------------------- */
/* The load series and the closed form (load.c).                     */

/* The two forms of G (load.c): (2.17), and the equilibrium form P. */
enum { ADH_LOAD_FORM_217 = 0, ADH_LOAD_FORM_P = 1 };

#define ADH_LOAD_TERMS_LIMIT 200000L   /* rows of the engine for a series */
#define ADH_LOAD_K_LIMIT 100001L       /* largest K of the closed form */

typedef struct adh_load_series adh_load_series;

/* How a sum was cut (adh_series_cut in load.c): N terms summed (the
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
int adh_series_cut (adh_trunc *tr, const double *lt, long n, double lx,
                    double log_tol, long nmin);

/* Rows 0..nrows (>= 4) of the engine at about 2^-bits: the terms of G
   for n <= nrows - 2 and the closed form's pieces for every odd
   3 <= K <= nrows - 1.  ADH_ELIMIT beyond ADH_LOAD_TERMS_LIMIT; or the
   engine's status. */
int adh_load_series_new (adh_load_series **s, const adh_material *m,
                         mpfr_prec_t bits, long nrows);
void adh_load_series_free (adh_load_series *s);
long adh_load_series_count (const adh_load_series *s);  /* terms stored */
long adh_load_series_kmax (const adh_load_series *s);   /* largest K */
void adh_load_series_delta1 (adh_ball *rop, const adh_load_series *s);
/* r_K; ADH_ERANGE if K is not an odd 3 <= K <= kmax. */
int adh_load_series_rK (adh_ball *rop, const adh_load_series *s, long K);

/* The coefficients of Psi(u) = a^-1 R psi(a u) = sum_k w[k] |u|^(k+1)
   at x = mu a, in double: w[k] = x^k A_{k+1}^0 for k < N (K = 0, the
   series) or k <= K-2 and then w[K-1] = x^(K-1) A_K^+ (closed form K,
   where *cK = x^(K-1) r_K, the modified punch's term, else 0).  w holds
   N (or K) values; returns the count, -1 for a K not stored. */
long adh_load_series_psi (double *w, double *cK, long N, long K,
                          const adh_load_series *s, const mpfr_t x);

/* The series route: G(x) = P_2/(m a^2/(2R)) as a ball (G initialised), x
   = mu a a ball, summed to the cut of adh_series_cut for the absolute
   target e^log_tol (or to the smallest term: tr->limited), its estimate
   in the radius.  tr may be NULL.  ADH_ELIMIT: more terms are needed
   than stored. */
int adh_load_G_series (adh_ball *G, adh_trunc *tr, const adh_load_series *s,
                       const adh_ball *x, double log_tol, int form);

/* The closed-form route: G_K of (2.22) for the first odd K whose error
   estimate 4 |r_K| |x|^(K-1) (load.c) meets e^log_tol (or the K of the
   smallest: tr->limited), the estimate in the radius; with K > 0 given,
   that K and no estimate (the modified punch's own load).  tr->N = K.
   ADH_ELIMIT: more rows are needed; ADH_ERANGE: K given not stored. */
int adh_load_G_closed (adh_ball *G, adh_trunc *tr, const adh_load_series *s,
                       const adh_ball *x, double log_tol, long K, int form);

/* The series truncated after N terms, without its tail (for the tests
   of convergence); ADH_ERANGE for N beyond the terms stored. */
int adh_load_G_truncated (adh_ball *G, const adh_load_series *s,
                          const adh_ball *x, long N, int form);

/* G and G' from the midpoints of N terms, form (2.17): for Newton. */
void adh_load_G_approx (mpfr_t G, mpfr_t dG, const adh_load_series *s,
                        const mpfr_t x, long N);

/* A lower bound of delta_0 (2 G + x G')/2 over |x| <= X (K > 0: of the
   closed form K): positive when P_2 increases with a there; NAN when the
   terms cannot be cut. */
double adh_load_slope_lower (const adh_load_series *s, double X, long K);

/* ---------------------------------------------------------------- */
/* The O((a/h)^2) model (order2.c).                                  */

typedef struct adh_order2 adh_order2;

/* The physical inputs: m, 1/R, mu = chi c_12/h, beta_j = 2 b_j/h^2, and
   the material's adh_radius rho (for information only). */
typedef struct
{
  adh_ball m, inv_R, mu, beta1, beta2;
  double rho;
  mpfr_prec_t tol_bits;   /* the cut's relative target 2^-(tol_bits + 8); 0: bits */
} adh_order2_input;

/* The power series in a of P_2, M_1, psi, c, rho, with as many terms as
   the cut at amax asks for (and half as many again).  ADH_ELIMIT: more
   than ADH_LOAD_TERMS_LIMIT would be needed. */
int adh_order2_new (adh_order2 **o, const adh_material *m,
                    const adh_order2_input *in, mpfr_prec_t bits,
                    double amax);
void adh_order2_free (adh_order2 *o);
long adh_order2_count (const adh_order2 *o);
/* P_2(a) as a ball, cut as adh_load_G_series; second = 1: summed to the
   first cut past N + N/4 whose estimate is no larger (the second
   evaluation of the row).  tr may be
   NULL.  ADH_ELIMIT: more terms needed. */
int adh_order2_load (adh_ball *P2, adh_trunc *tr, const adh_order2 *o,
                     const mpq_t a, int second);
/* P_2 and dP_2/da from the midpoints, for Newton's method. */
void adh_order2_approx (mpfr_t P, mpfr_t dP, const adh_order2 *o,
                        const mpfr_t a);
/* A lower bound of (dP_2/da)/a over 0 < a <= A; NAN if not cut. */
double adh_order2_slope_lower (const adh_order2 *o, double A);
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
  long K;                 /* 0, or the closed form's K chosen by the user */
  adh_ball chi_c12;      /* quadrature, radius as strip.c says */
  adh_ball mu;           /* chi c_12/h */
  adh_ball mfac;         /* m/(2R) */
  adh_ball delta1;
  double b2;              /* b_2, for the model error */
  adh_ball b1x, b2x;     /* b_1, b_2 as balls (quadrature, as chi c_12) */
  int order;              /* 1: the paper's model (1.4); 2: with b_1, b_2 */
  adh_order2 *o2;         /* order 2: built on demand for a <= o2_amax */
  double o2_amax;
  double rho;             /* the radius in mu a (information) */
  adh_load_series *ser;   /* built on demand for |mu a| <= xmax */
  double xmax;
  double log_tol;         /* the cut's target in G: 2^-(bits + 8), or as
                             adh_strip_set_tol set it */
  mpfr_prec_t tol_bits;   /* 0, or the bits of that target */
} adh_strip;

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
} adh_strip_point;

/* E, h, R > 0 (not checked here); nu or kappa given (rational kappa).
   Status of the chi c_12 quadrature (ADH_EPREC if its two evaluations
   disagree). */
int adh_strip_init (adh_strip *st, const adh_material *m, const mpq_t E,
                    const mpq_t h, const mpq_t R, mpfr_prec_t bits, long K);
void adh_strip_clear (adh_strip *st);
/* Cut the series at 2^-(tol_bits + 8) whatever the working precision
   (before adh_strip_prepare): a Ziv loop then raises the precision of
   the terms without moving the cut onto the plateau's floor. */
void adh_strip_set_tol (adh_strip *st, mpfr_prec_t tol_bits);
/* Make the series (and the closed form, and order 2's series) cover
   0 < a <= amax: rows are added until both routes can be cut there. */
int adh_strip_prepare (adh_strip *st, const mpq_t amax);

void adh_strip_point_init (adh_strip_point *pt, mpfr_prec_t prec);
void adh_strip_point_clear (adh_strip_point *pt);
/* The row at a (pt->a is left alone), by the series route cut at
   st->log_tol (the closed form if st->K > 0); status of the cut. */
int adh_strip_load (adh_strip_point *pt, adh_strip *st, const mpq_t a,
                    int form);
/* G at x = mu a by the closed form, K automatic (st->K = 0): for the
   second route of row.c. */
int adh_strip_G_closed (adh_ball *G, adh_trunc *tr, adh_strip *st,
                        const adh_ball *x);
/* The a with P_2(a) = P > 0 (order 2: P2_order2(a) = P), verified: pt->a
   holds a ball around the root and the rest of pt the row at its
   midpoint.  ADH_EROUND: the bracket could not be verified at this
   precision; ADH_ERANGE: P_2 not shown increasing up to a (the root may
   not be unique). */
int adh_strip_solve (adh_strip_point *pt, adh_strip *st, const mpq_t P);

/* ---------------------------------------------------------------- */
/* The verified load row (row.c): what `adhcoef load` prints, for a C
   program.  The Ziv loop is inside: the strip is set up at a working
   precision, every value computed as a ball, and the precision raised
   until every string is decided (adh_ziv).

   Which digits stand on what (docs/convergence.md, "Which route"):
   - order 1, K = 0 (default): G by the series (2.19) cut by
     adh_series_cut, AND G by the closed form (2.22) with K chosen from
     its deviation; both balls must round to the same string, for P2,
     P2_halfplane and ratio alike (method "series+closed_form");
   - order 1, K given: the closed form's load, which is the modified
     punch's (2.27) (method "closed_form"), with punch_deviation;
   - order 2: the series in a cut the same way, AND the same series
     summed at least a quarter more terms (method "series+longer_series");
     P2 (of (1.4)) as in the default.
   The estimates of the cuts are argued, not proven; the agreement of
   the two routes is what a printed digit rests on. */

#define ADH_LOAD_DIGITS_LIMIT 1000

typedef struct
{
  int digits;   /* 1 <= digits <= ADH_LOAD_DIGITS_LIMIT */
  int order;    /* 1: (1.4), 2: add the O((a/h)^2) model */
  long K;       /* 0, or the closed form's odd K >= 3 (order 1) */
} adh_load_opts;

typedef struct
{
  /* correctly rounded to opts->digits, as adh_ball_get_str writes them;
     P2_order2 and order2_change "" unless order 2, punch_deviation ""
     unless K given */
  char *a, *eta, *mu_a, *P2, *P2_halfplane, *ratio, *P2_order2;
  char model_error[32], punch_deviation[32], order2_change[32];
  const char *method;    /* the routes behind the digits, as above */
  long terms;            /* series terms summed (order 1) */
  long K;                /* closed form's K used */
  long terms_o2;         /* order 2's terms */
  /* the verified balls (series route); the strings are their roundings */
  adh_ball ab, P2b, P2_hpb, ratiob, P2_o2b;
  double eta_d, ratio_d;       /* for plots */
  double model_rel;            /* model_error/P2 = |b_2| eta^2 */
  double corr_rel;             /* |P2/P2_halfplane - 1| */
  int model_warning;           /* model_error >= |P2 - P2_halfplane| */
  int digits_max;   /* after ADH_ELIMIT: digits the routes fix here (0: none) */
  int limit_order;  /* after ADH_ELIMIT: the model whose series stopped (1, 2) */
  /* adh_load_strip_row: P2 is the strip's own; P2_paper the load of (1.4)
     at the same a ("" where that model does not answer) and paper_change
     = P2_paper/P2 - 1, order2_change = P2_order2/P2 - 1: the models'
     errors, measured against the strip (3 digits) */
  char P2_paper[80], paper_change[32];
} adh_load_row;

void adh_load_row_init (adh_load_row *r, int digits);
void adh_load_row_clear (adh_load_row *r);
/* A row on the heap (NULL if out of memory), for bindings that cannot
   know sizeof (adh_load_row); adh_load_row_free accepts NULL. */
adh_load_row *adh_load_row_new (int digits);
void adh_load_row_free (adh_load_row *r);
/* Column `column` of the row as `adhcoef load` prints it ("a", "eta",
   "mu_a", "P2", "P2_halfplane", "ratio", "terms", "model_error",
   "punch_deviation", "P2_order2", "order2_change", "K", "method",
   "P2_paper", "paper_change"; "" where the row has none), NULL for an
   unknown name; the counts are written into buf (ADH_LOAD_CELL_SIZE
   bytes).  Valid while the row is. */
#define ADH_LOAD_CELL_SIZE 32
const char *adh_load_row_get (const adh_load_row *r, const char *column,
                              char *buf);
/* The names of the columns above, j < ADH_LOAD_NCOLUMNS, in that order
   (NULL for another j). */
#define ADH_LOAD_NCOLUMNS 15
const char *adh_load_column_name (int j);

/* rows[i] at a[i], i < n, sharing one strip and one Ziv loop (each row
   initialised with opts->digits).  Every row is computed before the
   call returns, so a caller prints all or nothing.  ADH_ERANGE: an a/h
   >= 1 (the thick-strip model does not apply) or K with order 2;
   ADH_ELIMIT: at a[*failed] the routes cannot fix opts->digits digits
   (rows[*failed].digits_max says how many they fix; 0 if none);
   ADH_EPREC: undecided within the precision cap; failed may be NULL. */
int adh_load_table (adh_load_row *rows, long *failed, const adh_material *m,
                    const mpq_t E, const mpq_t h, const mpq_t R,
                    const mpq_t *a, long n, const adh_load_opts *opts);
/* One row. */
int adh_load_eval (adh_load_row *row, const adh_material *m, const mpq_t E,
                   const mpq_t h, const mpq_t R, const mpq_t a,
                   const adh_load_opts *opts);
/* The inverse: the row at the a with P_2(a) = P (order 2: P2_order2(a) =
   P), a verified and rounded like the rest.  ADH_ERANGE: no unique root
   shown, or the root has a/h >= 1; else as adh_load_table. */
int adh_load_solve (adh_load_row *row, const adh_material *m, const mpq_t E,
                    const mpq_t h, const mpq_t R, const mpq_t P,
                    const adh_load_opts *opts);

/* The row of the strip itself (model-row.c): P2 by the series-free
   solver with the exact kernels of (1.1) (the digits two discretisations
   agree on; opts->digits <= ADH_SOLVER_DIGITS_LIMIT, a/h <=
   ADH_SOLVER_ETA_LIMIT), P2_halfplane and a, eta rigorous, ratio from
   P2, and beside them P2_paper, paper_change and (order 2) P2_order2,
   order2_change where those models answer; mu_a and terms are theirs,
   method "superposition(two discretisations)", model_error "".
   ADH_ELIMIT: digits or a/h beyond the solver's limits, or K given;
   ADH_EPREC: fewer digits confirmed (row->digits_max says how many);
   ADH_ERANGE: E, h, R or a not positive. */
int adh_load_strip_row (adh_load_row *row, const adh_material *m,
                        const mpq_t E, const mpq_t h, const mpq_t R,
                        const mpq_t a, const adh_load_opts *opts);
/* The inverse: the row of the strip at the a with P_2(a) = P, a to
   opts->digits digits (<= ADH_SOLVER_DIGITS_LIMIT - 2), found by the
   secant method on ln P_2 and shown by a bracket: the strip's load at
   a -+ half a unit of a's last digit lies on either side of P, each to
   the digits + 2 its solver confirms.  ADH_ERANGE: the root is beyond
   a/h = ADH_SOLVER_ETA_LIMIT; ADH_EPREC: not bracketed; else as
   adh_load_strip_row. */
int adh_load_strip_solve (adh_load_row *row, const adh_material *m,
                          const mpq_t E, const mpq_t h, const mpq_t R,
                          const mpq_t P, const adh_load_opts *opts);

/* ---------------------------------------------------------------- */
/* Contact stresses (stress.c), in double complex arithmetic inside;
   a complex value crosses the API as double[2] = { re, im }, the layout
   C99 gives double complex. */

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
void adh_stress_F (double F[2], const adh_stress *s, double u);
/* Q(u) = q(a u)/(m a/R), -1 <= u <= 1 (0 at the ends); *Qcoarse (may be
   NULL) the same at the coarser step.  ADH_ERANGE outside [-1, 1]. */
int adh_stress_Q (double Q[2], double Qcoarse[2], const adh_stress *s,
                  double u);

/* ---------------------------------------------------------------- */
/* The load by incremental superposition (solver.c, solver-punch.c,
   solver-kernel.c): the adhesive parabolic punch, symmetric case
   (P_1 = 0), solved with no series, for the half-plane, the paper's
   model (1.4), the O((a/h)^2) model and the strip of (1.1) itself.

   Each increment of the contact [-c, c] is the stick flat punch with the
   model's kernel; the entering point's condition v'(a) = a/R is a Volterra
   equation of the first kind for w(c) = dP_2/dc, P_2(a) = int_0^a w dc,
   solved by Chebyshev collocation (docs/math.md, "Solving (1.4) without
   the series").  The kernels of the derivative form of (1.1) are the
   half-plane's plus a smooth remainder:
     ADH_MODEL_HALFPLANE  none:            P_2 = m a^2/(2 R delta_1)
     ADH_MODEL_PAPER      chi c_12:        (1.4)
     ADH_MODEL_ORDER2     chi c_12, 2 b_j z: the O((a/h)^2) model
     ADH_MODEL_STRIP      chi int (L_12 - 1) cos(zs) ds and
                          -int (L_j - 1) sin(zs) ds: the strip itself.
   m = pi E/(2 (1 - nu^2)) (plane strain; pi E/2 in plane stress), as in
   strip.c.  Arithmetic: C99 long double (x86: 64-bit mantissa); the
   digits are those on which two discretisations differing in every
   parameter agree, an estimate confirmed by the agreement, not a bound. */

typedef enum
{
  ADH_MODEL_HALFPLANE = 0, ADH_MODEL_PAPER, ADH_MODEL_ORDER2, ADH_MODEL_STRIP
} adh_model;

/* Largest number of digits the solver can confirm (long double). */
#define ADH_SOLVER_DIGITS_LIMIT 17
/* Smallest h/a accepted (the remainders' Chebyshev range grows with a/h,
   and so do the degrees). */
#define ADH_SOLVER_ETA_LIMIT 2

/* "halfplane", "paper", "order2", "strip"; NULL for another value. */
const char *adh_model_name (adh_model model);
/* ADH_OK and *model from a name, else ADH_EPARSE. */
int adh_model_parse (adh_model *model, const char *name);

/* G = P_2/(m a^2/(2R)) at eta = a/h > 0 (any a/h <= ADH_SOLVER_ETA_LIMIT;
   eta = 0 is the half-plane for every model).  G (initialised, any
   precision) gets the value of the finer discretisation, rounded;
   *digits_confirmed (may be NULL) the significant digits the two agree
   on: their relative difference is below 10^-(digits_confirmed + 1).
   ADH_ELIMIT for digits outside 1..ADH_SOLVER_DIGITS_LIMIT or eta beyond
   its limit, ADH_EPREC when fewer than `digits` digits are confirmed
   after three refinements (G and *digits_confirmed are then set all the
   same, for diagnosis), ADH_ENOMEM. */
int adh_solver_G (mpfr_t G, int *digits_confirmed, const adh_material *m,
                  adh_model model, const mpq_t eta, int digits);

/* P_2 = (m a^2/(2R)) G for the strip (E, h, R > 0) and contact half-width
   a > 0; statuses and digits_confirmed as adh_solver_G (m/(2R) is pi times
   an exact rational, rounded at P2's precision + 32 bits). */
int adh_solver_load (mpfr_t P2, int *digits_confirmed,
                     const adh_material *m, adh_model model, const mpq_t E,
                     const mpq_t h, const mpq_t R, const mpq_t a, int digits);

/* The stresses by incremental superposition (solver-stress.c): the
   contact stresses of the same problem, q = q_1 + i q_2 (q_2 > 0 in
   compression; q_1 odd, q_2 even), as the superposed increments'
   tractions: q(x) = int_|x|^a w(c) q_c(x) dc, q_c the stick flat punch's
   traction on [-c, c] for unit load.  They vanish at x = +-a like
   (a - |x|)^(1/2) with the oscillating factor (a - |x|)^(i tau/2).
   The values are those of the finer of two discretisations (each a load
   solve and a tanh-sinh rule in c, differing in every parameter);
   *digits_confirmed (may be NULL) is the number of digits of max |q|
   they agree on: max_i |q - q'| < 10^-(digits_confirmed + 1) max_i |q|. */

/* Most digits asked of the stresses (double output). */
#define ADH_SOLVER_STRESS_DIGITS_LIMIT 15

/* Q(u_i) = q(a u_i)/(m a/R) at n >= 1 points -1 <= u_i <= 1, for eta =
   a/h as adh_solver_G: q1[i] = Re, q2[i] = Im.  ADH_ERANGE for a point
   outside [-1, 1] (or NaN), ADH_ELIMIT for digits outside
   1..ADH_SOLVER_STRESS_DIGITS_LIMIT, n < 1 or eta beyond its limit,
   ADH_EPREC when fewer than `digits` are confirmed after three
   refinements (the values are set all the same), ADH_ENOMEM. */
int adh_solver_stress_Q (double *q1, double *q2, int *digits_confirmed,
                         const adh_material *m, adh_model model,
                         const mpq_t eta, const double *u, long n,
                         int digits);

/* q(a u_i) itself, in the units of E, for the strip (E, h, R > 0) and
   contact half-width a > 0: (m a/R) times adh_solver_stress_Q's values;
   statuses as there, and ADH_ERANGE for E, h, R or a <= 0 or a material
   given by a non-rational tau. */
int adh_solver_stress (double *q1, double *q2, int *digits_confirmed,
                       const adh_material *m, adh_model model, const mpq_t E,
                       const mpq_t h, const mpq_t R, const mpq_t a,
                       const double *u, long n, int digits);

/* The contact stresses at n points u_i of [-1, 1] (stress-table.c), as
   `adhcoef stress` prints them: q(a u_i) = scale (Q1[i] + i Q2[i]), q_1
   the shear, q_2 the pressure (> 0 in compression), scale = m a/R in
   MPFR (initialised by the caller) and Q in double, for the model
   ADH_MODEL_PAPER ((1.4); K > 0: the closed form of the modified punch),
   ADH_MODEL_ORDER2 or ADH_MODEL_STRIP (the strip itself, a/h <=
   ADH_SOLVER_ETA_LIMIT).  Q has ADH_STRESS_DIGITS digits that two
   quadrature levels (series) or two discretisations (strip) agree on:
   an estimate confirmed by agreement; *digits_confirmed (may be NULL)
   the solver's count.  ADH_ERANGE: bad inputs or a point outside
   [-1, 1]; ADH_ELIMIT: the series cannot fix the load to the 13 digits
   the stresses need (the refusal of adh_load_table, or the solver's
   limits); ADH_EPREC: the levels disagree; ADH_EOVERFLOW: the scale left
   MPFR's range. */
#define ADH_STRESS_DIGITS 10
int adh_stress_table (mpfr_t scale, double *Q1, double *Q2,
                      int *digits_confirmed, const double *u, long n,
                      const adh_material *m, const mpq_t E, const mpq_t h,
                      const mpq_t R, const mpq_t a, adh_model model, long K);

#ifdef __cplusplus
}
#endif

#endif /* ADHCOEF_STRIP_H */
