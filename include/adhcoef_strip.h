/* adhcoef_strip.h -- the physics of the strip, as numbers.

   A rigid parabolic punch (radius R) pressed with adhesion into an
   elastic strip (E, nu, thickness h) bonded to a rigid base, the contact
   [-a, a] (docs/math.md).  The problem is described once, by an
   adh_strip handle that checks every input as it is set; each quantity
   is then one call that returns a ball (or doubles), a status, and in an
   adh_strip_result the digits it carries and the standard they rest on.
   The command-line tool and the Python package present these numbers;
   every check, cap, fallback and message is here.

   Models (adh_strip_set_model):
     ADH_STRIP_HALFPLANE  h -> oo: P_2 = m a^2/(2 R delta_1), closed form;
     ADH_STRIP_PAPER      the paper's model (1.4), kernels (1.2) to O(a/h);
     ADH_STRIP_ORDER2     the kernels to O((a/h)^2): b_1, b_2 kept;
     ADH_STRIP_STRIP      the strip itself, the exact kernels of (1.1).
   m = pi E/(2 (1 - nu^2)) in plane strain, pi E/2 in plane stress; with
   kappa given, nu = (3 - kappa)/4 (plane strain).  Units: E any pressure
   unit, h, R, a one length unit, the load per unit length in E times
   length.

   What a digit rests on (adh_strip_result.basis, docs/conventions.md):
     ADH_STRIP_PROOF            a rigorous ball: every error bounded;
     ADH_STRIP_EVALUATIONS      a quadrature value: two evaluations (two
                                forms of the integrals, two precisions)
                                round alike with their estimated errors;
     ADH_STRIP_ROUTES           two independent methods round alike (the
                                series and the closed form; the series
                                and a solver);
     ADH_STRIP_DISCRETISATIONS  one method at two discretisations that
                                differ in every parameter agrees, within
                                what its arithmetic carries.
   Every value also rests on its inputs' standards (the kernel constants
   are ADH_STRIP_EVALUATIONS); the basis reported is the weakest. */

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

#ifndef ADHCOEF_STRIP_H
#define ADHCOEF_STRIP_H

#include "adhcoef.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---------------------------------------------------------------- */
/* The problem.                                                      */

typedef enum
{
  ADH_STRIP_HALFPLANE = 0, ADH_STRIP_PAPER, ADH_STRIP_ORDER2, ADH_STRIP_STRIP
} adh_strip_model;

typedef struct adh_strip adh_strip;

/* A new problem with nothing set (model ADH_STRIP_PAPER, plane strain);
   ADH_ENOMEM.  adh_strip_free accepts NULL.  A handle caches what its
   calls compute (the series' rows, the constants): one handle per
   thread. */
int adh_strip_new (adh_strip **s);
void adh_strip_free (adh_strip *s);
/* A new problem with the same inputs as s (and an empty cache). */
int adh_strip_copy (adh_strip **rop, const adh_strip *s);

/* Set one input by name from a string, as a user gives it:
     "nu"           Poisson's ratio, -1 < nu <= 1/2 (exact: "0.3" = 3/10)
     "kappa"        1 <= kappa < 7 (plane strain; nu = (3 - kappa)/4)
     "plane"        "strain" (default) or "stress" (with nu)
     "E", "h", "R"  positive numbers (h is not used by the half-plane)
     "model"        "halfplane", "paper", "order2" or "strip"
     "closed_form"  an odd K >= 3, or 0 (none): the terminating solution
                    (2.22) of the modified punch (2.27), model paper only
   ADH_OK, or ADH_EPARSE / ADH_ERANGE / ADH_ELIMIT with adh_message
   naming the input, its value and its range; s is unchanged on error.
   The _n form takes the length of value, so that a NUL inside is
   refused rather than cut. */
int adh_strip_set (adh_strip *s, const char *name, const char *value);
int adh_strip_set_n (adh_strip *s, const char *name, const char *value,
                     size_t n);
/* The same from C values. */
int adh_strip_set_q (adh_strip *s, const char *name, const mpq_t value);
int adh_strip_set_material (adh_strip *s, const adh_material *m);
int adh_strip_set_model (adh_strip *s, adh_strip_model model);
int adh_strip_set_closed_form (adh_strip *s, long K);

/* Is the problem complete and consistent (a material that fixes nu, E,
   R, and h unless the half-plane; K with the paper's model only)?
   ADH_OK, or ADH_ERANGE with the message. */
int adh_strip_check (const adh_strip *s);

adh_strip_model adh_strip_get_model (const adh_strip *s);
long adh_strip_get_closed_form (const adh_strip *s);
/* The material (NULL before one is set). */
const adh_material *adh_strip_get_material (const adh_strip *s);
/* "halfplane", "paper", "order2", "strip"; NULL for another value. */
const char *adh_strip_model_name (adh_strip_model model);

/* ---------------------------------------------------------------- */
/* What stands behind a value.                                       */

enum
{
  ADH_STRIP_PROOF = 1, ADH_STRIP_EVALUATIONS, ADH_STRIP_ROUTES,
  ADH_STRIP_DISCRETISATIONS
};
/* The routes (bits of adh_strip_result.routes). */
#define ADH_STRIP_ROUTE_CLOSED 1u        /* a closed form (the half-plane) */
#define ADH_STRIP_ROUTE_SERIES 2u        /* the series (2.19), or in a (order 2) */
#define ADH_STRIP_ROUTE_CLOSED_FORM 4u   /* the terminating solution (2.22) */
#define ADH_STRIP_ROUTE_LONGER_SERIES 8u /* the same series, a quarter longer */
#define ADH_STRIP_ROUTE_COLLOCATION 16u  /* the series-free solver in MPFR */
#define ADH_STRIP_ROUTE_SUPERPOSITION 32u /* the long-double solver */
#define ADH_STRIP_ROUTE_QUADRATURE 64u   /* the solution formula (2.6) */
#define ADH_STRIP_ROUTE_FINAL_STATE 128u /* the final state's (2.7) alone */
#define ADH_STRIP_ROUTE_COUNT 8

typedef struct
{
  int digits;        /* ADH_OK: the digits asked, all standing; ADH_ELIMIT:
                        the most the chain of routes confirms here (0: none) */
  int basis;         /* ADH_STRIP_PROOF ... ADH_STRIP_DISCRETISATIONS */
  unsigned routes;   /* ADH_STRIP_ROUTE_* bits */
  long terms;        /* terms of a series summed, 0 if none */
  long K;            /* the closed form's K, 0 if none */
  long degree;       /* the degree of a solver's discretisation, 0 if none */
} adh_strip_result;

/* "proof", "two evaluations", "two routes", "two discretisations";
   NULL for another value. */
const char *adh_strip_basis_name (int basis);
/* "closed", "series", "closed_form", "longer_series", "collocation",
   "superposition", "quadrature", "final_state" for the bits in that
   order; NULL for another value. */
const char *adh_strip_route_name (unsigned route);
/* For bindings that cannot know the layout: a result on the heap (NULL
   when out of memory; free accepts NULL) and its fields by name
   ("digits", "basis", "routes", "terms", "K", "degree"; 0 for another). */
adh_strip_result *adh_strip_result_new (void);
void adh_strip_result_free (adh_strip_result *r);
long adh_strip_result_get (const adh_strip_result *r, const char *field);

/* ---------------------------------------------------------------- */
/* The load.                                                         */

typedef enum
{
  ADH_STRIP_P2 = 0,       /* the normal load P_2 per unit length */
  ADH_STRIP_P2_HALFPLANE, /* m a^2/(2 R delta_1) at the same a (proof) */
  ADH_STRIP_RATIO,        /* P_2/P_2_HALFPLANE */
  ADH_STRIP_MU_A,         /* mu a = chi c_12 a/h (models with mu) */
  ADH_STRIP_APPROACH,     /* d: how far the punch's tip has moved towards
                             the base (not the half-plane's) */
  ADH_STRIP_STIFFNESS     /* dP_2/dd, the load-indentation slope */
} adh_strip_quantity;

/* Largest number of digits asked of a load (the series; the solvers
   confirm fewer, and say how many). */
#define ADH_STRIP_DIGITS_LIMIT 1000
/* Largest a/h: the long-double solver's reach, and the collocation's. */
#define ADH_STRIP_ETA_LIMIT 2

/* rop = quantity q at the contact half-width a > 0, its exact value
   within a ball that rounds to `digits` significant digits
   (adh_ball_get_str (buf, rop, digits) == ADH_OK), rop initialised by
   the caller (any precision: the library sets what it needs).  res (may
   be NULL) says how.  The routes, in order (docs/convergence.md):
   - half-plane: the closed form (proof);
   - (1.4): the series (2.19) and the closed form (2.22) rounding alike;
     where the series cannot fix the digits, the collocation in MPFR
     (two discretisations); with K given, the closed form alone;
   - O((a/h)^2): its series in a and the same series a quarter longer;
     else the collocation;
   - the strip: the long-double solver (two discretisations, at most
     the digits its arithmetic carries at that a/h).
   ADH_ERANGE: a <= 0, a/h beyond ADH_STRIP_ETA_LIMIT (or where the
   O((a/h)^2) model has no solution), an incomplete problem, a quantity
   the model lacks; ADH_ELIMIT: digits outside 1..ADH_STRIP_DIGITS_LIMIT,
   or more digits than the routes confirm here (res->digits says how
   many they do); ADH_EPREC: undecided within the precision cap; each
   with adh_message.  No refusal takes more than about a second. */
int adh_strip_load (adh_ball *rop, adh_strip_result *res, adh_strip *s,
                    adh_strip_quantity q, const mpq_t a, int digits);

/* The checks adh_strip_load makes before it computes, alone: a complete
   problem, 1 <= digits <= ADH_STRIP_DIGITS_LIMIT, a > 0 and within the
   model's reach; ADH_OK or the status and message adh_strip_load would
   give.  A door that tells a bad input (exit 2) from a computation that
   cannot confirm the digits (exit 1) calls this first. */
int adh_strip_check_load (const adh_strip *s, const mpq_t a, int digits);

/* The checks of adh_strip_solve before it computes: a complete problem,
   q ADH_STRIP_P2 or ADH_STRIP_APPROACH (and then a problem with an
   approach), 1 <= digits <= ADH_STRIP_DIGITS_LIMIT - 2 (the strip: two
   digits fewer than its solver carries), value > 0; the message names
   the quantity. */
int adh_strip_check_solve (const adh_strip *s, adh_strip_quantity q,
                           const mpq_t value, int digits);

/* The doors' --order: 1, or 2 (the O((a/h)^2) model beside the
   model's load); ADH_ERANGE with the message otherwise. */
int adh_strip_check_order (long order);

/* The cost of a table of `count` loads at `digits` digits: ADH_ELIMIT
   (with the message) beyond count <= ADH_STRIP_TABLE_COUNT_LIMIT and
   count digits <= ADH_STRIP_TABLE_COST_LIMIT (about 20 s for 100 rows of
   1000 digits; the default 16 digits up to 100000 rows). */
#define ADH_STRIP_TABLE_COUNT_LIMIT 100000L
#define ADH_STRIP_TABLE_COST_LIMIT 2e6
int adh_strip_check_table (long count, int digits);

/* Has the model an approach (every model with a base: not the
   half-plane)?  ADH_OK, or ADH_ERANGE with the message; also the checks
   of adh_strip_check. */
int adh_strip_check_approach (const adh_strip *s);

/* The inverse: rop = the a at which quantity q (ADH_STRIP_P2 or
   ADH_STRIP_APPROACH) equals value > 0, as a ball that rounds to
   `digits` digits; the root seen unique (the quantity increasing up to
   it at eight points) and bracketed by two values on either side, each
   to its route's standard.  Statuses as adh_strip_load (ADH_ERANGE also
   when the root is beyond the model's reach, or not seen unique). */
int adh_strip_solve (adh_ball *rop, adh_strip_result *res, adh_strip *s,
                     adh_strip_quantity q, const mpq_t value, int digits);

/* Estimates beside the load (not confirmed digits, three are given):
   - ADH_STRIP_MODEL_ERROR: |b_2| (a/h)^2 P_2 (model paper): the size of
     the O((a/h)^2) term that (1.2) drops;
   - ADH_STRIP_PUNCH_DEVIATION: |r_K| |mu a|^(K-1) (closed form K): the
     largest relative difference of the modified punch's slope from the
     parabola's;
   - ADH_STRIP_APPROACH_LAW: (P_2/m) (ln(h/a) + C + C_1 a/h), the
     thick-strip law of the approach (adh_strip_constants) at the
     model's load: what d tends to as h/a grows.
   rop (initialised, any precision) gets it; ADH_ERANGE where the model
   has none. */
enum
{
  ADH_STRIP_MODEL_ERROR = 0, ADH_STRIP_PUNCH_DEVIATION = 1,
  ADH_STRIP_APPROACH_LAW = 2
};
int adh_strip_estimate (mpfr_t rop, adh_strip *s, int which, const mpq_t a);

/* x/y - 1 to `digits` significant digits (1 <= digits <= 6) from two
   balls, e.g. one model's load against another's: rop (initialised)
   gets it, ADH_EROUND when the balls cannot fix that many, ADH_ERANGE
   when y contains 0. */
int adh_strip_change (mpfr_t rop, const adh_ball *x, const adh_ball *y,
                      int digits);

/* ---------------------------------------------------------------- */
/* The inclined load: P_1 = L P_2, the contact [-a, b].              */

/* The punch pushed at an angle, P_1 = L P_2 from the start (proportional
   loading; q_1 = tau_xy, P_1 = int q_1, the signs of (1.1)): the contact
   [-a, b] grows at both ends, b(a) unknown, the punch translates without
   rotating and every point sticks from the time it enters (docs/math.md,
   "The inclined load").  The half-plane, (1.4) and the O((a/h)^2) model
   (models halfplane, paper and order2); the strip is not solved yet
   (ADH_ERANGE). */

/* Largest digits of the inclined load, and the largest |L| (an exact
   rational, as a string): where the solution was checked unique, with
   both ends growing and the pressure positive outside the oscillation
   zones at the ends, for every material tried (docs/math.md; at nu = 0
   the solution is no longer unique at L = 1). */
#define ADH_STRIP_INCLINED_DIGITS_LIMIT 50
#define ADH_STRIP_SHEAR_LIMIT "3/10"

/* b (the right end of the contact), P1, P2 (initialised by the caller,
   any precision) at the left end a > 0 for P_1 = L P_2, each a ball
   that rounds to `digits` significant digits; res (may be NULL) says
   how.  The routes: the half-plane by its closed form in 2F1 (the
   increments) and by the final state's solvability condition (2.7)
   (ADH_STRIP_ROUTES); (1.4) by the collocation in MPFR of its two
   entering ends' Volterra equations and, at another discretisation, of
   the final state's (2.7) and resultant with the stuck slopes as the
   unknowns (ADH_STRIP_ROUTES; where the second finds no solution, the
   first at two discretisations, ADH_STRIP_DISCRETISATIONS); the
   O((a/h)^2) model by the collocation of its entering ends' equations
   at two discretisations (ADH_STRIP_DISCRETISATIONS); the strip by the
   long-double solver's increments (the stick flat punch under normal
   and tangential load with the exact kernels) at two discretisations
   (ADH_STRIP_DISCRETISATIONS, at most adh_solver_digits_carried
   digits).  L = 0 is the symmetric load (b = a).
   ADH_ERANGE: |L| > ADH_STRIP_SHEAR_LIMIT,
   a <= 0 or a/h beyond ADH_STRIP_ETA_LIMIT; ADH_ELIMIT: digits outside
   1..ADH_STRIP_INCLINED_DIGITS_LIMIT (for the strip beyond the digits
   its solver carries), or more than the discretisations
   confirm (res->digits says how many they do); ADH_EPREC: no solution
   found (b(a) not increasing); each with adh_message. */
int adh_strip_inclined (adh_ball *b, adh_ball *P1, adh_ball *P2,
                        adh_strip_result *res, adh_strip *s, const mpq_t L,
                        const mpq_t a, int digits);
/* Its checks alone, before it computes: ADH_OK or the status and message
   adh_strip_inclined would give. */
int adh_strip_check_inclined (const adh_strip *s, const mpq_t L,
                              const mpq_t a, int digits);

/* A general loading law P_1 = N(P_2): the punch pushed along a path
   that need not be a straight line (docs/math.md, "The inclined load").
   The law is a C function with its derivative: it sets N = N(P2) and
   dN = N'(P2) to the precision of N and dN (the library's working
   precision: the law is trusted to a few ulps there) and returns 0, or
   a nonzero value of its own when it cannot (which the library returns
   as it is).  P2 is in the units of the load (E times length): the law
   is dimensional, and the scale a matters.  It is called from the
   calling thread only, at every node of the collocations (thousands of
   times); data is passed through. */
typedef int (*adh_strip_law) (mpfr_t N, mpfr_t dN, const mpfr_t P2,
                              void *data);

/* b, P1, P2 as adh_strip_inclined for P_1 = N(P_2), every point
   sticking from the time it enters.  Each increment dP = (N'(P_2) + i)
   dP_2 carries the law's slope at its own time, so that the half-plane
   is no longer self-similar: both models are solved by the two
   collocations of (1.4) (the half-plane at mu a = 0), the increments
   using N' alone and the final state N alone; P1 is the increments'
   int N'(P_2) dP_2 and the final state's N(P_2), agreeing like b and P2
   (ADH_STRIP_ROUTES; where the final state finds no solution, the
   increments at two discretisations, ADH_STRIP_DISCRETISATIONS).  At
   tau = 0 on the half-plane b = a and P2 = m a^2/(2R) exactly (the law
   drops out) and P1 = N(P2), the law at P2 (ADH_STRIP_PROOF for b and
   P2).  The O((a/h)^2) model: its increments at two discretisations
   (ADH_STRIP_DISCRETISATIONS), P1 = int N'(P_2) dP_2; the strip: not
   yet (ADH_ERANGE).  A linear law N = L P_2 gives the digits of
   adh_strip_inclined.
   Beside adh_strip_inclined's statuses, ADH_ERANGE when N(0) != 0
   exactly (no shear without contact), when |N'(P_2)| >
   ADH_STRIP_SHEAR_LIMIT at a node of the solution's loading path (or,
   where no solution is found, at the half-plane's estimate of the load
   reached), or when the law returns a NaN or an infinity; the law's own nonzero
   value when it fails; each with adh_message naming the P_2 at fault. */
int adh_strip_inclined_law (adh_ball *b, adh_ball *P1, adh_ball *P2,
                            adh_strip_result *res, adh_strip *s,
                            adh_strip_law law, void *data, const mpq_t a,
                            int digits);
/* Its checks before the collocations: those of adh_strip_check_inclined
   but L's, and the law at P_2 = 0 (N(0) = 0 exactly, |N'(0)| within the
   limit, the law's status, finite values). */
int adh_strip_check_inclined_law (const adh_strip *s, adh_strip_law law,
                                  void *data, const mpq_t a, int digits);

/* The inverse: a (the left end) and b at which P_2 = P > 0 for P_1 = L
   P_2 (P_1 = L P exactly), balls that round to `digits` digits; the
   secants in ln a converge on the forward call's values, the radius of
   a is twice the last step and the load's radius carried.  Statuses as
   adh_strip_inclined (ADH_ERANGE also when the root lies beyond a/h =
   ADH_STRIP_ETA_LIMIT); the checks alone: adh_strip_check_solve_inclined. */
int adh_strip_solve_inclined (adh_ball *a, adh_ball *b, adh_strip_result *res,
                              adh_strip *s, const mpq_t L, const mpq_t P,
                              int digits);
int adh_strip_check_solve_inclined (const adh_strip *s, const mpq_t L,
                                    const mpq_t P, int digits);

/* ---------------------------------------------------------------- */
/* The contact stresses.                                             */

/* Largest number of digits asked of a stress, and of points. */
#define ADH_STRIP_STRESS_DIGITS_LIMIT 12
#define ADH_STRIP_STRESS_DIGITS 10    /* the default of the doors */
#define ADH_STRIP_POINTS_LIMIT 100001L

/* The contact stresses at the n points x_i = a u_i, -1 <= u_i <= 1:
   q(x_i) = scale (Q1[i] + i Q2[i]), q_1 = tau_xy the shear, q_2 =
   -sigma_y the pressure (> 0 in compression), scale = m a/R
   (adh_strip_stress_scale).  d1[i], d2[i] (either may be NULL): the
   significant digits of Q1[i], Q2[i] that stand, at most `digits` (0
   where the value is below what the routes resolve: Q is then 0).
   Two independent routes must agree: the solution formula (2.6) by
   quadrature, with psi from the series or the collocation, and the
   long-double superposition solver (the strip itself: that solver at two
   discretisations); int q_2 = P_2 and int q_1 = 0 are checked on each
   call.  Statuses as adh_strip_load, ADH_ERANGE for a point outside
   [-1, 1], ADH_ELIMIT for n outside 1..ADH_STRIP_POINTS_LIMIT or digits
   outside 1..ADH_STRIP_STRESS_DIGITS_LIMIT. */
int adh_strip_stress (double *Q1, double *Q2, int *d1, int *d2,
                      adh_strip_result *res, adh_strip *s, const mpq_t a,
                      const double *u, long n, int digits);
/* The checks of adh_strip_stress before it computes, for a grid of
   `points` points (adh_strip_stress_grid): ADH_OK or the status and
   message the computation would give. */
int adh_strip_check_stress (const adh_strip *s, const mpq_t a, long points,
                            int digits);

/* The stresses of the inclined load P_1 = L P_2 (adh_strip_inclined)
   over its contact [-a, b], at the n points x_i = a X[i] with X[i] = -1 +
   (1 + b/a)(u_i + 1)/2 for -1 <= u_i <= 1 (X may be NULL; u = 1 is x =
   b): q(x_i) = scale (Q1[i] + i Q2[i]) as for adh_strip_stress (scale =
   m a/R), and the stuck tangential slope phi'(x_i) = (a/R) Phi[i] (Phi
   may be NULL: the slope of the surface there when the point entered
   the contact, which it keeps; 0 at x = 0).  d1, d2, dphi (each may be
   NULL): the digits of Q1, Q2, Phi that stand, at most `digits`.  Two
   routes agree on every digit: the superposition of the increments (the
   stick flat punch on [-a', b(a')] for each a' a point has been in
   contact, with the increments' solution; phi' the slope outside the
   contact until the point entered) and the solution formula (2.6) on
   [-a, b] with phi' from the final state's stuck slopes (the
   half-plane: the closed form and its final state), each by a rule at
   two steps; the O((a/h)^2) model (no final state): the superposition
   at the increments' two discretisations.  On each call: int q_2 = P_2,
   int q_1 = L P_2, and the superposed normal slope is the stuck one,
   x/R.  Models, ranges and statuses as adh_strip_inclined (ADH_ERANGE
   for the strip: not yet); ADH_ELIMIT for n outside
   1..ADH_STRIP_POINTS_LIMIT or digits outside
   1..ADH_STRIP_STRESS_DIGITS_LIMIT, or more digits than the routes
   confirm (res->digits says how many). */
int adh_strip_stress_inclined (double *X, double *Q1, double *Q2, double *Phi,
                               int *d1, int *d2, int *dphi,
                               adh_strip_result *res, adh_strip *s,
                               const mpq_t L, const mpq_t a, const double *u,
                               long n, int digits);
/* Its checks alone, for a grid of `points` points. */
int adh_strip_check_stress_inclined (const adh_strip *s, const mpq_t L,
                                     const mpq_t a, long points, int digits);

/* The doors' grid: u[i] = -1 + 2 i/(points - 1), i < points (the last
   exactly 1), for 2 <= points <= ADH_STRIP_POINTS_LIMIT; u may be NULL
   (only the check, with its message). */
int adh_strip_stress_grid (double *u, long points);

/* scale = m a/R (rounded to scale's precision); ADH_EOVERFLOW when it
   leaves MPFR's range. */
int adh_strip_stress_scale (mpfr_t scale, adh_strip *s, const mpq_t a);

/* scale = a/R (rounded to scale's precision), the scale of the slopes
   (adh_strip_stress_inclined's Phi); ADH_EOVERFLOW beyond MPFR's range. */
int adh_strip_slope_scale (mpfr_t scale, adh_strip *s, const mpq_t a);

/* ---------------------------------------------------------------- */
/* The constants of the material and of the kernels.                 */

/* The kernels of (1.1), with D = 2 kappa ch 2s + 4 s^2 + 1 + kappa^2,
       L_1 = (2 kappa sh 2s + 4s)/D,   L_2 = (2 kappa sh 2s - 4s)/D,
       L_12 = (2 kappa (ch 2s - 1) - 8 s^2/(kappa - 1))/D,
   give k_j(z) = -ln|z| + c_j + b_j z^2 + O(z^4) and
   k_12(z) = (pi/2) sgn z + c_12 z + b_12 z^3 + O(z^5) (docs/math.md).
   c_12 and b_12 grow like 1/(kappa - 1) and are not defined at kappa =
   1; chi c_12 and chi b_12 stay finite.
   The approach (docs/math.md): Lambda_c = int_0^oo cos(tau t) sech t
   ln th t dt, Lambda_1s = int_0^oo th t sin(tau t) sech t ln th t dt,
   and the constants of d = (P_2/m) [ln(h/a) + C + C_1 a/h + ...] as
   h -> oo: C = c_2 + 1/2 - (2T/pi) Lambda_c - chi T gamma_0 and C_1 =
   -(2/3) chi c_12 [(2T/pi)(tau Lambda_c - Lambda_1s) + chi T + tau +
   rho/6], T = ch(pi tau/2), rho = tau (1 + tau^2)/(1 - tau^2). */
enum
{
  ADH_STRIP_C1, ADH_STRIP_C2, ADH_STRIP_C12, ADH_STRIP_CHI_C12,
  ADH_STRIP_B1, ADH_STRIP_B2, ADH_STRIP_B12, ADH_STRIP_CHI_B12,
  ADH_STRIP_LAMBDA_C, ADH_STRIP_LAMBDA_1S, ADH_STRIP_C_APPROACH,
  ADH_STRIP_C1_APPROACH,
  ADH_STRIP_CONST_N
};
/* The engine's constants (rigorous). */
enum
{
  ADH_STRIP_TAU, ADH_STRIP_DELTA0, ADH_STRIP_GAMMA0, ADH_STRIP_DELTA1,
  ADH_STRIP_INV_DELTA1,
  ADH_STRIP_ENGINE_N
};
/* Largest digits of the kernel constants (the cost grows like D^2 log D:
   about 10 s at D = 1000). */
#define ADH_STRIP_CONST_DIGITS_LIMIT 2000

/* "c1", "c2", "c12", "chi_c12", "b1", "b2", "b12", "chi_b12", "Lambda_c",
   "Lambda_1s", "C", "C1"; and "tau",
   "delta0", "gamma0", "delta1", "inv_delta1"; NULL for another i. */
const char *adh_strip_const_name (int i);
const char *adh_strip_engine_name (int i);
/* Is kernel constant i defined for m?  c_12 and b_12 are not at kappa =
   1, C_1 is not at tau >= 1 (kappa >= e^pi, where rho has its pole);
   adh_strip_const_undefined_why says which ("kappa = 1", "tau >= 1"),
   NULL for a defined one. */
int adh_strip_const_defined (const adh_material *m, int i);
const char *adh_strip_const_undefined_why (const adh_material *m, int i);

/* val[i] (initialised by the caller, i < ADH_STRIP_CONST_N) = kernel
   constant i as a ball that rounds to `digits` digits (basis
   ADH_STRIP_EVALUATIONS: two evaluations at two precisions, two forms of
   the integrals, round alike with their estimated errors times 2^16);
   an undefined one is NaN with radius 0.  ADH_ELIMIT for digits outside
   1..ADH_STRIP_CONST_DIGITS_LIMIT, ADH_EPREC beyond the precision cap,
   each with adh_message. */
int adh_strip_constants (adh_ball *val, const adh_material *m, int digits);
/* val[i] (i < ADH_STRIP_ENGINE_N) the engine's constants, rigorous
   balls that round to `digits` digits. */
int adh_strip_engine_constants (adh_ball *val, const adh_material *m,
                                int digits);
/* For a material given by tau (kappa not rational): kappa = exp(pi tau)
   and chi = tanh(pi tau/2) as rigorous balls that round to `digits`. */
int adh_strip_kappa_chi (adh_ball *kappa, adh_ball *chi,
                         const adh_material *m, int digits);

/* ---------------------------------------------------------------- */
/* The radius of convergence of the series (2.19) in x = mu a.        */

/* F(s) = int_0^oo ln |tau + tan(psi + tau u/2)| e^-u du at the phase
   psi = pi/2 - tau s/2: the limit of ln |A_n^0|^(1/n) at phase psi_n.
   tau > 0. */
double adh_strip_radius_F (double tau, double s);
/* rho(tau) = exp(-max F) = 1/limsup |A_n^0|^(1/n), and ln limsup in
   *log_limsup (may be NULL); +inf (and -inf) for tau = 0, where the
   series terminates.  Double precision, about 9 digits. */
double adh_strip_radius (double tau, double *log_limsup);
/* The margin of the radius `adhcoef radius` prints (rho/1.25). */
#define ADH_STRIP_RADIUS_MARGIN 1.25

#ifdef __cplusplus
}
#endif

#endif /* ADHCOEF_STRIP_H */
