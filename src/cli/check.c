/* check.c -- adhcoef check: audit the engine with independent methods.

   - direct double-exponential quadrature of the integrals (src/quad.c),
     for every n <= 30 and a log-spaced sample up to N: the printed digits
     must be within half a unit of the last digit of the quadrature's
     value, up to its own error estimate;
   - the Casoratian invariant (k+1)(gamma_k gamma_{k+1} + delta_k
     delta_{k+1}) = delta_0 for every k <= N, and the two forms of A_k^+,
     each within the radii the engine propagated (so a wrong bound shows);
   - the integral equation (2.16) for the series cut after K terms (the
     residual must be exactly the next order of the series, whether or not
     the series converges; its decay is shown) and (2.28) for the
     terminating odd-k form (residual at the working precision), at a few
     (mu, a).
   Prints a table of what was checked and the worst discrepancy of each;
   exits 1 if anything fails. */
#include <getopt.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "cli.h"
#include "adhcoef_quad.h"

#define CHECK_NMAX_LIMIT 1000000L
#define CHECK_DIGITS_LIMIT 2000
#define NSMALL 62           /* rows kept for the residual checks */
#define NSAMPLE 16          /* log-spaced quadrature points beyond 30 */

typedef struct
{
  long n;
  mpfr_t g, d;              /* engine midpoints */
  char *gs, *ds;            /* printed values */
} sample;

typedef struct
{
  int digits;
  long nmax;
  mpfr_prec_t prec;
  /* the previous row, for the invariant */
  mpfr_t pg, pd, t, u, tol;
  double prad_g, prad_d;
  mpfr_exp_t prexp_g, prexp_d;
  int have_prev;
  /* worst discrepancies relative to their tolerance, and where */
  double inv_worst, aplus_worst;
  long inv_at, aplus_at, inv_fail, aplus_fail;
  /* what the residual checks need */
  mpfr_t tau, delta0, gamma0, G[NSMALL + 2], Dl[NSMALL + 2], A[NSMALL + 2],
    R[NSMALL + 2], Ap[NSMALL + 2];
  /* the quadrature sample */
  sample s[31 + NSAMPLE];
  int ns;
  char *buf;
} check_ctx;

/* rad 2^rad_exp as an mpfr number (rounded up). */
static void
ball_radius (mpfr_t r, const adh_ball *b)
{
  mpfr_set_d (r, b->rad, MPFR_RNDU);
  mpfr_mul_2si (r, r, b->rad_exp, MPFR_RNDU);
}

/* |x| rad(y) + |y| rad(x) + rad(x) rad(y), added to tol (rounded up). */
static void
add_product_radius (check_ctx *c, const mpfr_t x, const mpfr_t rx,
                    const mpfr_t y, const mpfr_t ry)
{
  mpfr_t a;
  mpfr_init2 (a, 64);
  mpfr_abs (a, x, MPFR_RNDU);
  mpfr_mul (a, a, ry, MPFR_RNDU);
  mpfr_add (c->tol, c->tol, a, MPFR_RNDU);
  mpfr_abs (a, y, MPFR_RNDU);
  mpfr_mul (a, a, rx, MPFR_RNDU);
  mpfr_add (c->tol, c->tol, a, MPFR_RNDU);
  mpfr_mul (a, rx, ry, MPFR_RNDU);
  mpfr_add (c->tol, c->tol, a, MPFR_RNDU);
  mpfr_clear (a);
}

/* How far |err| is into its tolerance: err / tol (0 when both are 0). */
static double
ratio (const mpfr_t err, const mpfr_t tol)
{
  mpfr_t q;
  double r;
  if (mpfr_zero_p (err))
    return 0.0;
  if (mpfr_zero_p (tol))
    return INFINITY;
  mpfr_init2 (q, 53);
  mpfr_div (q, err, tol, MPFR_RNDU);
  mpfr_abs (q, q, MPFR_RNDU);
  r = mpfr_get_d (q, MPFR_RNDU);
  mpfr_clear (q);
  return r;
}

static void
check_invariant (check_ctx *c, const adh_row *row)
{
  mpfr_t rg, rd, rpg, rpd;
  long k = row->n - 1;
  double q;

  if (!c->have_prev || k < 1)
    return;
  mpfr_inits2 (64, rg, rd, rpg, rpd, NULL);
  ball_radius (rg, &row->gamma);
  ball_radius (rd, &row->delta);
  mpfr_set_d (rpg, c->prad_g, MPFR_RNDU);
  mpfr_mul_2si (rpg, rpg, c->prexp_g, MPFR_RNDU);
  mpfr_set_d (rpd, c->prad_d, MPFR_RNDU);
  mpfr_mul_2si (rpd, rpd, c->prexp_d, MPFR_RNDU);
  /* t = (k+1)(g_k g_{k+1} + d_k d_{k+1}) - delta_0 at twice the
     precision: its own rounding is negligible against the radii */
  mpfr_mul (c->t, c->pg, row->gamma.mid, MPFR_RNDN);
  mpfr_fma (c->t, c->pd, row->delta.mid, c->t, MPFR_RNDN);
  mpfr_mul_ui (c->t, c->t, (unsigned long) k + 1, MPFR_RNDN);
  mpfr_sub (c->t, c->t, row->delta0->mid, MPFR_RNDN);
  mpfr_set_ui (c->tol, 0, MPFR_RNDU);
  add_product_radius (c, c->pg, rpg, row->gamma.mid, rg);
  add_product_radius (c, c->pd, rpd, row->delta.mid, rd);
  mpfr_mul_ui (c->tol, c->tol, (unsigned long) k + 1, MPFR_RNDU);
  ball_radius (rg, row->delta0);
  mpfr_add (c->tol, c->tol, rg, MPFR_RNDU);
  mpfr_mul_2ui (c->tol, c->tol, 1, MPFR_RNDU);   /* the check's roundings */
  q = ratio (c->t, c->tol);
  if (q > c->inv_worst)
    c->inv_worst = q, c->inv_at = k;
  if (q > 1)
    c->inv_fail++;
  mpfr_clears (rg, rd, rpg, rpd, NULL);
}

/* A_k^+ against A_k^0 - (gamma_k/delta_k) r_k, within first-order
   propagated radii. */
static void
check_aplus (check_ctx *c, const adh_row *row)
{
  mpfr_t ra, rr, rp, rg, rd, q;
  double x;

  if (!row->has_rk)
    return;
  mpfr_inits2 (64, ra, rr, rp, rg, rd, q, NULL);
  ball_radius (ra, &row->A0);
  ball_radius (rr, &row->r);
  ball_radius (rp, &row->Aplus);
  ball_radius (rg, &row->gamma);
  ball_radius (rd, &row->delta);
  mpfr_div (c->u, row->gamma.mid, row->delta.mid, MPFR_RNDN);
  mpfr_mul (c->t, c->u, row->r.mid, MPFR_RNDN);
  mpfr_sub (c->t, row->A0.mid, c->t, MPFR_RNDN);
  mpfr_sub (c->t, c->t, row->Aplus.mid, MPFR_RNDN);
  /* tol = rad A0 + rad A+ + |g/d| rad r + |r/d| rad g + |g r/d^2| rad d */
  mpfr_add (c->tol, ra, rp, MPFR_RNDU);
  mpfr_abs (q, c->u, MPFR_RNDU);
  mpfr_mul (q, q, rr, MPFR_RNDU);
  mpfr_add (c->tol, c->tol, q, MPFR_RNDU);
  mpfr_div (q, row->r.mid, row->delta.mid, MPFR_RNDU);
  mpfr_abs (q, q, MPFR_RNDU);
  mpfr_mul (rg, rg, q, MPFR_RNDU);
  mpfr_add (c->tol, c->tol, rg, MPFR_RNDU);
  mpfr_mul (q, q, c->u, MPFR_RNDU);
  mpfr_abs (q, q, MPFR_RNDU);
  mpfr_mul (rd, rd, q, MPFR_RNDU);
  mpfr_add (c->tol, c->tol, rd, MPFR_RNDU);
  mpfr_mul_2ui (c->tol, c->tol, 2, MPFR_RNDU);  /* second order, roundings */
  x = ratio (c->t, c->tol);
  if (x > c->aplus_worst)
    c->aplus_worst = x, c->aplus_at = row->n;
  if (x > 1)
    c->aplus_fail++;
  mpfr_clears (ra, rr, rp, rg, rd, q, NULL);
}

static int
is_sampled (const check_ctx *c, long n, int *slot)
{
  for (int i = 0; i < c->ns; i++)
    if (c->s[i].n == n)
      {
        *slot = i;
        return 1;
      }
  return 0;
}

static int
check_row (void *ctx, const adh_row *row)
{
  check_ctx *c = (check_ctx *) ctx;
  long n = row->n;
  int st, i;

  /* what is printed must be decided first: that is what is audited */
  if ((st = adh_ball_get_str (c->buf, &row->gamma, c->digits)) != ADH_OK
      || (st = adh_ball_get_str (c->buf, &row->delta, c->digits)) != ADH_OK)
    return st;
  if (n == 0)
    {
      mpfr_set (c->tau, row->tau->mid, MPFR_RNDN);
      mpfr_set (c->delta0, row->delta0->mid, MPFR_RNDN);
      mpfr_set (c->gamma0, row->gamma0->mid, MPFR_RNDN);
    }
  check_invariant (c, row);
  check_aplus (c, row);
  if (is_sampled (c, n, &i))
    {
      mpfr_set (c->s[i].g, row->gamma.mid, MPFR_RNDN);
      mpfr_set (c->s[i].d, row->delta.mid, MPFR_RNDN);
      adh_ball_get_str (c->s[i].gs, &row->gamma, c->digits);
      adh_ball_get_str (c->s[i].ds, &row->delta, c->digits);
    }
  if (n <= NSMALL + 1)
    {
      mpfr_set (c->G[n], row->gamma.mid, MPFR_RNDN);
      mpfr_set (c->Dl[n], row->delta.mid, MPFR_RNDN);
      if (row->has_A0)
        mpfr_set (c->A[n], row->A0.mid, MPFR_RNDN);
      if (row->has_rk)
        {
          mpfr_set (c->R[n], row->r.mid, MPFR_RNDN);
          mpfr_set (c->Ap[n], row->Aplus.mid, MPFR_RNDN);
        }
    }
  mpfr_set (c->pg, row->gamma.mid, MPFR_RNDN);
  mpfr_set (c->pd, row->delta.mid, MPFR_RNDN);
  c->prad_g = row->gamma.rad;
  c->prad_d = row->delta.rad;
  c->prexp_g = row->gamma.rad_exp;
  c->prexp_d = row->delta.rad_exp;
  c->have_prev = 1;
  return ADH_OK;
}

/* The integrands of gamma_n, delta_n for one n. */
typedef struct
{
  unsigned long n;
  const mpfr_t *tau;
} quad_n;

static int
integrand (mpfr_t *f, const mpfr_t s, void *ctx)
{
  quad_n *q = (quad_n *) ctx;
  mpfr_prec_t p = mpfr_get_prec (f[0]);
  mpfr_t th, w;
  mpfr_inits2 (p + 16, th, w, NULL);
  mpfr_tanh (th, s, MPFR_RNDN);
  mpfr_pow_ui (th, th, q->n, MPFR_RNDN);
  mpfr_cosh (w, s, MPFR_RNDN);
  mpfr_div (th, th, w, MPFR_RNDN);
  mpfr_mul (w, *q->tau, s, MPFR_RNDN);
  mpfr_sin_cos (f[0], f[1], w, MPFR_RNDN);
  mpfr_mul (f[0], f[0], th, MPFR_RNDN);
  mpfr_mul (f[1], f[1], th, MPFR_RNDN);
  mpfr_clears (th, w, NULL);
  return 0;
}

/* Distance from the printed value to the quadrature, in units of the
   printed last digit, and whether it is within 1/2 + the quadrature's
   error in the same units. */
static double
ulps_from (const char *printed, const mpfr_t ref, const mpfr_t err, int D,
           int *ok)
{
  mpfr_t x, d, u;
  long e;
  double r, eu;
  mpfr_inits2 (mpfr_get_prec (ref) + 64, x, d, u, NULL);
  mpfr_set_str (x, printed, 10, MPFR_RNDN);
  mpfr_sub (d, x, ref, MPFR_RNDN);
  mpfr_abs (d, d, MPFR_RNDN);
  /* unit of the last printed digit: 10^(e - D + 1) with e the exponent */
  e = strchr (printed, 'e') ? atol (strchr (printed, 'e') + 1) : 0;
  mpfr_ui_pow_ui (u, 10, (unsigned long) labs (e - D + 1), MPFR_RNDN);
  if (e - D + 1 < 0)
    mpfr_ui_div (u, 1, u, MPFR_RNDN);
  mpfr_div (d, d, u, MPFR_RNDN);
  r = mpfr_get_d (d, MPFR_RNDU);
  mpfr_div (x, err, u, MPFR_RNDU);
  eu = mpfr_get_d (x, MPFR_RNDU);
  *ok = strcmp (printed, "0") == 0 ? mpfr_cmp (ref, err) <= 0
    : r <= 0.5 + eu * 1.01 + 1e-9;
  mpfr_clears (x, d, u, NULL);
  return r;
}

typedef struct
{
  const char *name;
  long cases, fails;
  double worst;
  long where;
  const char *unit;
  char note[96];
} result;

static void
print_result (const result *r)
{
  printf ("%-34s %8ld  %10.3g %-10s at %-8ld %s%s\n", r->name, r->cases,
          r->worst, r->unit, r->where, r->fails ? "FAIL" : "ok",
          r->note[0] ? r->note : "");
}

static void
quadrature_checks (check_ctx *c, result *res)
{
  mpfr_prec_t qp = adh_digits_to_bits (c->digits) + 24;
  mpfr_t f[2], err;
  quad_n q;
  mpfr_inits2 (qp, f[0], f[1], NULL);
  mpfr_init2 (err, 64);
  q.tau = (const mpfr_t *) &c->tau;
  res->name = "quadrature of gamma_n, delta_n";
  res->unit = "ulp";
  for (int i = 0; i < c->ns; i++)
    {
      int ok1, ok2, st;
      double u1, u2;
      q.n = (unsigned long) c->s[i].n;
      st = adh_quad_halfline (f, err, 2, integrand, &q, qp);
      res->cases += 2;
      if (st != ADH_OK)
        {
          res->fails++;
          snprintf (res->note, sizeof res->note,
                    " (quadrature did not converge at n = %ld)", c->s[i].n);
          continue;
        }
      u1 = ulps_from (c->s[i].gs, f[0], err, c->digits, &ok1);
      u2 = ulps_from (c->s[i].ds, f[1], err, c->digits, &ok2);
      if (!ok1 || !ok2)
        res->fails++;
      if (u1 > res->worst)
        res->worst = u1, res->where = c->s[i].n;
      if (u2 > res->worst)
        res->worst = u2, res->where = c->s[i].n;
    }
  mpfr_clears (f[0], f[1], err, NULL);
}

/* lhs - rhs of (2.16) for psi = sum_{j<=J} c_j x^j, with the (2.28) terms
   for odd k > 0; R = 1. */
static void
residual (mpfr_t res, check_ctx *c, mpfr_t *cf, long J, const mpfr_t mu,
          const mpfr_t a, long k)
{
  mpfr_prec_t p = mpfr_get_prec (res);
  mpfr_t L1, L2, aj, tm, t2;
  mpfr_inits2 (p, L1, L2, aj, tm, t2, NULL);
  mpfr_set_ui (L1, 0, MPFR_RNDN);
  mpfr_set_ui (L2, 0, MPFR_RNDN);
  mpfr_set (aj, a, MPFR_RNDN);
  for (long j = 1; j <= J; j++)
    {
      mpfr_mul (tm, cf[j], aj, MPFR_RNDN);
      mpfr_fma (L1, tm, c->Dl[j], L1, MPFR_RNDN);
      mpfr_mul (tm, tm, a, MPFR_RNDN);
      mpfr_fma (L2, tm, c->G[j + 1], L2, MPFR_RNDN);
      mpfr_mul (aj, aj, a, MPFR_RNDN);
    }
  mpfr_mul (tm, c->tau, a, MPFR_RNDN);
  mpfr_mul (tm, tm, L1, MPFR_RNDN);
  mpfr_sub (tm, tm, L2, MPFR_RNDN);
  mpfr_fma (res, tm, mu, L1, MPFR_RNDN);
  mpfr_mul (tm, c->tau, c->delta0, MPFR_RNDN);
  mpfr_fma (res, tm, a, res, MPFR_RNDN);
  mpfr_sqr (tm, c->tau, MPFR_RNDN);
  mpfr_add_ui (tm, tm, 1, MPFR_RNDN);
  mpfr_mul (tm, tm, c->delta0, MPFR_RNDN);
  mpfr_mul (tm, tm, mu, MPFR_RNDN);
  mpfr_mul (tm, tm, a, MPFR_RNDN);
  mpfr_mul (tm, tm, a, MPFR_RNDN);
  mpfr_div_2ui (tm, tm, 1, MPFR_RNDN);
  mpfr_add (res, res, tm, MPFR_RNDN);
  if (k > 0)
    {
      mpfr_pow_ui (tm, mu, (unsigned long) k - 1, MPFR_RNDN);
      mpfr_pow_ui (aj, a, (unsigned long) k, MPFR_RNDN);
      mpfr_mul (tm, tm, aj, MPFR_RNDN);
      mpfr_mul (tm, tm, c->R[k], MPFR_RNDN);
      mpfr_fma (res, tm, c->G[k], res, MPFR_RNDN);
      mpfr_mul (tm, tm, mu, MPFR_RNDN);
      mpfr_mul (tm, tm, a, MPFR_RNDN);
      mpfr_fma (t2, c->tau, c->G[k], c->Dl[k + 1], MPFR_RNDN);
      mpfr_fma (res, tm, t2, res, MPFR_RNDN);
    }
  mpfr_clears (L1, L2, aj, tm, t2, NULL);
}

/* Truncated after K terms, the series leaves exactly the next order:
   with E(psi_n) + F(psi_{n-1}) = f_n for n < K and f_n = 0 for n >= 2,
   lhs - rhs = mu^K F(psi_{K-1}) = mu^K A_K^0 a^{K+1} (tau delta_K
   - gamma_{K+1}).  That identity is checked whether or not the series
   converges; the decay of the residual is shown for information. */
static void
residual_checks (check_ctx *c, result *series, result *term)
{
  static const char *const mus[3] = { "0.3", "-0.2", "0.1" };
  static const char *const as[3] = { "0.7", "1", "2" };
  static const long ks[] = { 3, 5, 7, 11, 21, 41, 61 };
  mpfr_prec_t p = c->prec;
  mpfr_t cf[NSMALL + 2], mu, a, res, pred, scale, floor;
  long Kmax = c->nmax - 1 < NSMALL ? c->nmax - 1 : NSMALL;
  double decay = 0;

  series->name = "(2.16) residual = next order";
  series->unit = "rel";
  term->name = "(2.28) residual, odd k closed form";
  term->unit = "rel";
  for (int j = 0; j <= NSMALL + 1; j++)
    mpfr_init2 (cf[j], p);
  mpfr_inits2 (p, mu, a, res, pred, scale, floor, NULL);
  mpfr_set_ui_2exp (floor, 1, -(mpfr_exp_t) (adh_digits_to_bits (c->digits)
                                               - 8), MPFR_RNDN);
  for (int q = 0; q < 3; q++)
    {
      double prev = -1;
      mpfr_set_str (mu, mus[q], 10, MPFR_RNDN);
      mpfr_set_str (a, as[q], 10, MPFR_RNDN);
      for (long K = 2; K <= Kmax; K++)
        {
          double rel;
          for (long j = 1; j <= K; j++)
            {
              mpfr_pow_ui (cf[j], mu, (unsigned long) j - 1, MPFR_RNDN);
              mpfr_mul (cf[j], cf[j], c->A[j], MPFR_RNDN);
            }
          residual (res, c, cf, K, mu, a, 0);
          /* pred = mu^K A_K a^{K+1} (tau delta_K - gamma_{K+1}) */
          mpfr_fms (pred, c->tau, c->Dl[K], c->G[K + 1], MPFR_RNDN);
          mpfr_mul (pred, pred, cf[K], MPFR_RNDN);
          mpfr_mul (pred, pred, mu, MPFR_RNDN);
          mpfr_pow_ui (scale, a, (unsigned long) K + 1, MPFR_RNDN);
          mpfr_mul (pred, pred, scale, MPFR_RNDN);
          /* scale: the right-hand side, or the predicted term if larger */
          mpfr_mul (scale, c->delta0, a, MPFR_RNDN);
          if (mpfr_cmpabs (pred, scale) > 0)
            mpfr_abs (scale, pred, MPFR_RNDN);
          mpfr_sub (res, res, pred, MPFR_RNDN);
          mpfr_div (res, res, scale, MPFR_RNDN);
          rel = fabs (mpfr_get_d (res, MPFR_RNDU));
          series->cases++;
          if (rel > series->worst)
            series->worst = rel, series->where = K;
          if (mpfr_cmpabs (res, floor) > 0)
            series->fails++;
          if (K % 5 == 0)
            {
              double r = fabs (mpfr_get_d (pred, MPFR_RNDN));
              if (prev > 0 && r / prev > decay)
                decay = r / prev;
              prev = r;
            }
        }
    }
  snprintf (series->note, sizeof series->note,
            " (5 more terms scale it by at most %.2g)", decay);
  for (int q = 0; q < 3; q++)
    for (size_t i = 0; i < sizeof ks / sizeof ks[0]; i++)
      {
        long k = ks[i];
        double rel;
        if (k > c->nmax - 1 || k > NSMALL)
          continue;
        mpfr_set_str (mu, mus[q], 10, MPFR_RNDN);
        mpfr_set_str (a, as[q], 10, MPFR_RNDN);
        for (long j = 1; j < k; j++)
          {
            mpfr_pow_ui (cf[j], mu, (unsigned long) j - 1, MPFR_RNDN);
            mpfr_mul (cf[j], cf[j], c->A[j], MPFR_RNDN);
          }
        mpfr_pow_ui (cf[k], mu, (unsigned long) k - 1, MPFR_RNDN);
        mpfr_mul (cf[k], cf[k], c->Ap[k], MPFR_RNDN);
        residual (res, c, cf, k, mu, a, k);
        /* relative to delta_0 a, the size of the right-hand side */
        mpfr_div (res, res, c->delta0, MPFR_RNDN);
        mpfr_div (res, res, a, MPFR_RNDN);
        rel = fabs (mpfr_get_d (res, MPFR_RNDU));
        term->cases++;
        if (rel > term->worst)
          term->worst = rel, term->where = k;
        if (mpfr_cmpabs (res, floor) > 0)
          term->fails++;
      }
  for (int j = 0; j <= NSMALL + 1; j++)
    mpfr_clear (cf[j]);
  mpfr_clears (mu, a, res, pred, scale, floor, NULL);
}

static void
choose_sample (check_ctx *c)
{
  long nmax = c->nmax;
  c->ns = 0;
  for (long n = 0; n <= 30 && n <= nmax; n++)
    c->s[c->ns++].n = n;
  for (int i = 1; i <= NSAMPLE && nmax > 30; i++)
    {
      long n = (long) floor (30.0 * pow ((double) nmax / 30.0,
                                         (double) i / NSAMPLE) + 0.5);
      if (n > c->s[c->ns - 1].n && n <= nmax)
        c->s[c->ns++].n = n;
    }
}

static void
check_usage (FILE *fp)
{
  fputs ("Usage: adhcoef check (--nu X [--plane-stress] | --kappa K | --tau T)\n"
         "                     --nmax N --digits D\n"
         "\n"
         "Audit the verified values with methods independent of the engine:\n"
         "quadrature of the integrals (n <= 30 and a log-spaced sample up to\n"
         "N), the invariant (k+1)(gamma_k gamma_{k+1} + delta_k delta_{k+1})\n"
         "= delta_0 for every k <= N, the two forms of A_k^+, and the\n"
         "integral equations (2.16) and (2.28).  Exit status 1 on any failure.\n"
         "  --nmax N     1 <= N <= 1000000\n"
         "  --digits D   1 <= D <= 2000 (quadrature costs grow like D^2)\n", fp);
}

int
cli_check (int argc, char **argv)
{
  static const struct option opts[] = {
    CLI_MATERIAL_OPTIONS,
    {"nmax", required_argument, NULL, 'N'},
    {"digits", required_argument, NULL, 'D'},
    {"help", no_argument, NULL, 'h'},
    {NULL, 0, NULL, 0}
  };
  cli_once once;
  cli_material flags = {NULL, NULL, NULL, 0};
  const char *nmax_s = NULL, *digits_s = NULL;
  adh_material m;
  check_ctx *c;
  result rq, ri, ra, rs, rt;
  long nmax, digits;
  int ch, st, failed;

  cli_once_init (&once, "check", opts, NULL);
  opterr = 0;
  while ((ch = cli_getopt (&once, argc, argv, ":h")) != -1)
    switch (ch)
      {
      case 'N': nmax_s = optarg; break;
      case 'D': digits_s = optarg; break;
      case 'h': check_usage (stdout); return CLI_OK;
      default:
        if (!cli_material_option (&flags, ch, optarg))
          return cli_option_error ("check", ch, argv);
      }
  if (cli_no_operands ("check", argc, argv) != CLI_OK)
    return CLI_USAGE;
  if (nmax_s == NULL || digits_s == NULL)
    {
      cli_error ("check: %s is required", nmax_s ? "--digits" : "--nmax");
      return CLI_USAGE;
    }
  if (cli_parse_long (&nmax, "--nmax", nmax_s, 1, CHECK_NMAX_LIMIT)
      || cli_parse_long (&digits, "--digits", digits_s, 1, CHECK_DIGITS_LIMIT))
    return CLI_USAGE;
  adh_material_init (&m);
  if (cli_material_resolve (&m, &flags) != CLI_OK)
    {
      adh_material_clear (&m);
      return CLI_USAGE;
    }

  c = (check_ctx *) calloc (1, sizeof *c);
  c->digits = (int) digits;
  c->nmax = nmax;
  c->prec = 2 * adh_target_bits_for_digits ((int) digits) + 64;
  c->buf = (char *) malloc (ADH_STR_SIZE (digits));
  mpfr_inits2 (c->prec, c->pg, c->pd, c->t, c->u, c->tau, c->delta0,
               c->gamma0, NULL);
  mpfr_init2 (c->tol, 64);
  for (int j = 0; j <= NSMALL + 1; j++)
    mpfr_inits2 (c->prec, c->G[j], c->Dl[j], c->A[j], c->R[j], c->Ap[j],
                 NULL);
  choose_sample (c);
  for (int i = 0; i < c->ns; i++)
    {
      mpfr_inits2 (c->prec, c->s[i].g, c->s[i].d, NULL);
      c->s[i].gs = (char *) malloc (ADH_STR_SIZE (digits));
      c->s[i].ds = (char *) malloc (ADH_STR_SIZE (digits));
    }
  /* keep the rows at the precision the printed digits come from; the
     extra rows past nmax needed by the residuals come from the table */
  st = adh_run (&m, nmax < NSMALL + 1 ? NSMALL + 1 : nmax,
                adh_target_bits_for_digits ((int) digits), check_row, c);
  memset (&rq, 0, sizeof rq);
  memset (&ri, 0, sizeof ri);
  memset (&ra, 0, sizeof ra);
  memset (&rs, 0, sizeof rs);
  memset (&rt, 0, sizeof rt);
  if (st == ADH_OK)
    {
      printf ("adhcoef check: ");
      cli_material_describe (stdout, &m);
      printf (", N = %ld, %ld digits\n\n", nmax, digits);
      printf ("%-34s %8s  %10s %-10s %-11s %s\n", "check", "cases", "worst",
              "", "", "result");
      quadrature_checks (c, &rq);
      print_result (&rq);
      ri.name = "invariant (k+1)(gg + dd) = delta_0";
      ri.unit = "of bound";
      ri.cases = (nmax < NSMALL + 1 ? NSMALL + 1 : nmax);
      ri.worst = c->inv_worst;
      ri.where = c->inv_at;
      ri.fails = c->inv_fail;
      print_result (&ri);
      ra.name = "A+ = A0 - (gamma/delta) r";
      ra.unit = "of bound";
      ra.cases = ri.cases / 2;
      ra.worst = c->aplus_worst;
      ra.where = c->aplus_at;
      ra.fails = c->aplus_fail;
      print_result (&ra);
      residual_checks (c, &rs, &rt);
      print_result (&rs);
      print_result (&rt);
    }
  failed = rq.fails + ri.fails + ra.fails + rs.fails + rt.fails > 0;
  for (int i = 0; i < c->ns; i++)
    {
      mpfr_clears (c->s[i].g, c->s[i].d, NULL);
      free (c->s[i].gs);
      free (c->s[i].ds);
    }
  for (int j = 0; j <= NSMALL + 1; j++)
    mpfr_clears (c->G[j], c->Dl[j], c->A[j], c->R[j], c->Ap[j], NULL);
  mpfr_clears (c->pg, c->pd, c->t, c->u, c->tau, c->delta0, c->gamma0,
               c->tol, NULL);
  free (c->buf);
  free (c);
  adh_material_clear (&m);
  if (st != ADH_OK)
    return cli_report_status (st, -1, "check");
  printf ("\n%s\n", failed ? "FAILED" : "all checks passed");
  return failed ? CLI_RUNTIME : CLI_OK;
}
