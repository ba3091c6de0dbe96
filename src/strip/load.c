/* load.c -- the load P_2(a) of the parabolic punch as a series in x = mu a.

   With psi(x) = sum_n mu^n A_{n+1}^0 x^{n+1}/R and L1(a; x^j) = a^j delta_j,
   L2(a; x^j) = a^{j+1} gamma_{j+1} (docs/math.md), the load (2.17) is
       P_2 = (m a^2/(2R)) G(x),
       G(x) = (2/delta_0) [delta_0 (1 + tau^2)/2 + sum_n x^n tI_n],
       tI_n = A_{n+1}^0 (tau delta_{n+1} - gamma_{n+2})        (form 2.17).
   A second form comes from the equilibrium of the loads before P_2 is
   eliminated (docs/math.md, "The load"): P_2 (1 + mu tau a) =
   (m/delta_0) [int_0^a x g'(x) cos(alpha)/sqrt(a^2 - x^2) dx - L2(a; psi)],
       G(x) = 2/(delta_0 (1 + tau x)) [delta_2 - sum_n x^n tII_n],
       tII_n = A_{n+1}^0 gamma_{n+2}                            (form P).
   The two agree wherever (2.16) holds, i.e. for the whole series, and
   differ for a truncated one by its residual: they check each other.

   The modified punch (2.27) of odd K >= 3 has the finite solution (2.22),
   psi = sum_{n <= K-2} mu^n A_{n+1}^0 x^{n+1}/R + mu^(K-1) A_K^+ x^K/R,
   and g' gains mu^(K-1) r_K x^K/R; the same two forms give
       G = (2/delta_0) [delta_0 (1 + tau^2)/2 + sum_{n <= K-2} x^n tI_n
           + x^(K-1) (r_K (delta_{K+1} + tau gamma_K)
                      + A_K^+ (tau delta_K - gamma_{K+1}))],
       G = 2/(delta_0 (1 + tau x)) [delta_2 - sum_{n <= K-2} x^n tII_n
           + x^(K-1) (r_K delta_{K+1} - A_K^+ gamma_{K+1})],
   equal to the working precision since (2.28) holds exactly.

   Truncation.  The terms are verified balls from the engine; the tail
   sum_{n >= N} x^n t_n is bounded by C q^N/(1 - q), q = |x| B with
   B = ADH_RADIUS_MARGIN/rho(tau) (radius.c) and C = max |t_n|/B^n over
   the terms computed, at least twice as many as are summed.  That
   |t_n| <= C B^n holds beyond them is the one assumption: it rests on
   limsup |t_n|^(1/n) = 1/rho (docs/convergence.md), with the margin
   covering the approach to the limit (at nu = 0, where the limit is
   reached by n = 1000, the largest |A_n^0|^(1/n) exceeds 1/rho by 0.7 %).
   |x| B >= 1 is refused: beyond the margin the series is not summed. */
#include <math.h>
#include <stdlib.h>
#include "adhcoef_strip.h"

#define LOAD_DONE 1000   /* the callback's "enough rows" */

struct adh_load_series
{
  mpfr_prec_t prec;
  long K;                  /* 0: the series; odd >= 3: the closed form */
  long n, alloc;           /* terms stored: tI[0..n-1], tII[0..n-1] */
  adh_ball *tI, *tII;
  mpfr_t *A;               /* A[k] = A_{k+1}^0 (midpoints), for psi */
  adh_ball tau, delta0, delta1, delta2, half_c;   /* half_c = delta_0 (1 + tau^2)/2 */
  adh_ball eI, eII, rK;   /* closed form: the x^(K-1) terms and r_K */
  double rho, log_B, log_C[2];
  double target;           /* ln of the absolute tolerance of the sums */
  double xmax;
  int tau_zero;
  /* the engine's stream */
  adh_ball A_prev, d_prev, g_K, d_K, Aplus_K;
  int status;
};

static int
grow (adh_load_series *s)
{
  long alloc = s->alloc ? 2 * s->alloc : 64;
  adh_ball *a = realloc (s->tI, (size_t) alloc * sizeof *a);
  adh_ball *b;
  if (a == NULL)
    return ADH_ENOMEM;
  s->tI = a;
  b = realloc (s->tII, (size_t) alloc * sizeof *b);
  if (b == NULL)
    return ADH_ENOMEM;
  s->tII = b;
  mpfr_t *c = realloc (s->A, (size_t) alloc * sizeof *c);
  if (c == NULL)
    return ADH_ENOMEM;
  s->A = c;
  for (long i = s->alloc; i < alloc; i++)
    {
      adh_ball_init (&s->tI[i], s->prec);
      adh_ball_init (&s->tII[i], s->prec);
      mpfr_init2 (s->A[i], s->prec);
    }
  s->alloc = alloc;
  return ADH_OK;
}

/* ln(|mid| + rad), -inf for 0. */
static double
log_mag (const adh_ball *b)
{
  mpfr_t t;
  long e;
  double d;
  mpfr_init2 (t, 64);
  adh_ball_abs_bound (t, b);
  d = mpfr_get_d_2exp (&e, t, MPFR_RNDU);
  mpfr_clear (t);
  return d == 0 ? -INFINITY : log (d) + (double) e * ADH_LN2;
}

/* The smallest N with C q^N/(1 - q) <= e^target, or -1 if q >= 1. */
static long
terms_needed (double log_C, double q, double target)
{
  double n;
  if (!(q < 1))
    return -1;
  if (q == 0 || log_C == -INFINITY)
    return 1;
  n = ceil ((target - log_C + log1p (-q)) / log (q));
  return n < 1 ? 1 : n > 1e15 ? (long) 1e15 : (long) n;
}

/* Record the terms of index n - 2 from row n (and the closed form's
   pieces at rows K and K + 1). */
static int
take_row (void *vs, const adh_row *row)
{
  adh_load_series *s = (adh_load_series *) vs;
  long n = row->n, k = n - 2;
  adh_ball g, d, t;
  int st = ADH_OK;

  adh_ball_init (&g, s->prec);
  adh_ball_init (&d, s->prec);
  adh_ball_init (&t, s->prec);
  adh_ball_set (&g, &row->gamma);
  adh_ball_set (&d, &row->delta);
  if (n == 0)
    {
      adh_ball_set (&s->tau, row->tau);
      adh_ball_set (&s->delta0, row->delta0);
    }
  else if (n == 1)
    adh_ball_set (&s->delta1, &d);
  else if (n == 2)
    adh_ball_set (&s->delta2, &d);
  if (k >= 0 && (s->K == 0 || k <= s->K - 2))
    {
      if (s->n == s->alloc && (st = grow (s)) != ADH_OK)
        goto done;
      /* tI_k = A_{k+1} (tau delta_{k+1} - gamma_{k+2}), tII_k = A_{k+1} gamma_{k+2} */
      adh_ball_mul (&t, &s->tau, &s->d_prev);
      adh_ball_sub (&t, &t, &g);
      adh_ball_mul (&s->tI[k], &s->A_prev, &t);
      adh_ball_mul (&s->tII[k], &s->A_prev, &g);
      mpfr_set (s->A[k], s->A_prev.mid, MPFR_RNDN);
      for (int f = 0; f < 2; f++)
        {
          double l = log_mag (f ? &s->tII[k] : &s->tI[k]) - k * s->log_B;
          if (s->tau_zero)
            l = -INFINITY;
          if (l > s->log_C[f])
            s->log_C[f] = l;
        }
      s->n = k + 1;
    }
  if (s->K > 0 && n == s->K)
    {
      adh_ball_set (&s->rK, &row->r);
      adh_ball_set (&s->Aplus_K, &row->Aplus);
      adh_ball_set (&s->g_K, &g);
      adh_ball_set (&s->d_K, &d);
    }
  if (s->K > 0 && n == s->K + 1)
    {
      /* eI = r_K (delta_{K+1} + tau gamma_K) + A_K^+ (tau delta_K - gamma_{K+1}) */
      adh_ball u;
      adh_ball_init (&u, s->prec);
      adh_ball_mul (&t, &s->tau, &s->g_K);
      adh_ball_add (&t, &t, &d);
      adh_ball_mul (&s->eI, &s->rK, &t);
      adh_ball_mul (&t, &s->tau, &s->d_K);
      adh_ball_sub (&t, &t, &g);
      adh_ball_mul (&u, &s->Aplus_K, &t);
      adh_ball_add (&s->eI, &s->eI, &u);
      /* eII = r_K delta_{K+1} - A_K^+ gamma_{K+1} */
      adh_ball_mul (&s->eII, &s->rK, &d);
      adh_ball_mul (&u, &s->Aplus_K, &g);
      adh_ball_sub (&s->eII, &s->eII, &u);
      adh_ball_clear (&u);
    }
  if (row->has_A0)
    adh_ball_set (&s->A_prev, &row->A0);
  adh_ball_set (&s->d_prev, &d);
  /* enough terms for |x| <= xmax, counted twice over */
  if (s->K == 0 && k >= 8)
    {
      long need = terms_needed (fmax (s->log_C[0], s->log_C[1]),
                                s->xmax * exp (s->log_B), s->target);
      if (need > 0 && s->n >= 2 * need + 8)
        st = LOAD_DONE;
    }
done:
  adh_ball_clear (&g);
  adh_ball_clear (&d);
  adh_ball_clear (&t);
  return st;
}

/* r = 1 + a, as balls. */
static void
one_plus (adh_ball *r, const adh_ball *a)
{
  adh_ball one;
  adh_ball_init (&one, 2);
  adh_ball_set_si (&one, 1);
  adh_ball_add (r, &one, a);
  adh_ball_clear (&one);
}

void
adh_load_series_free (adh_load_series *s)
{
  if (s == NULL)
    return;
  for (long i = 0; i < s->alloc; i++)
    {
      adh_ball_clear (&s->tI[i]);
      adh_ball_clear (&s->tII[i]);
      mpfr_clear (s->A[i]);
    }
  free (s->tI);
  free (s->tII);
  free (s->A);
  adh_ball *b[] = { &s->tau, &s->delta0, &s->delta1, &s->delta2, &s->half_c,
                     &s->eI, &s->eII, &s->rK, &s->A_prev, &s->d_prev,
                     &s->g_K, &s->d_K, &s->Aplus_K };
  for (size_t i = 0; i < sizeof b / sizeof *b; i++)
    adh_ball_clear (b[i]);
  free (s);
}

int
adh_load_series_new (adh_load_series **sp, const adh_material *m,
                     mpfr_prec_t bits, double xmax, long K, double rho)
{
  adh_load_series *s = calloc (1, sizeof *s);
  double tau, log_limsup;
  long nmax;
  int st;

  *sp = NULL;
  if (s == NULL)
    return ADH_ENOMEM;
  if (K != 0 && (K < 3 || K % 2 == 0 || K > ADH_LOAD_K_LIMIT))
    {
      free (s);
      return ADH_ERANGE;
    }
  s->prec = bits + 32;
  s->K = K;
  s->xmax = xmax;
  s->target = -((double) bits + 8) * ADH_LN2;
  adh_ball *b[] = { &s->tau, &s->delta0, &s->delta1, &s->delta2, &s->half_c,
                     &s->eI, &s->eII, &s->rK, &s->A_prev, &s->d_prev,
                     &s->g_K, &s->d_K, &s->Aplus_K };
  for (size_t i = 0; i < sizeof b / sizeof *b; i++)
    adh_ball_init (b[i], s->prec);
  s->tau_zero = adh_material_tau_is_zero (m);
  s->log_C[0] = s->log_C[1] = -INFINITY;

  /* tau as a double is enough for the radius (used with a margin) */
  if (rho > 0)
    log_limsup = -log (rho);
  else
    {
      tau = adh_material_tau_d (m);
      rho = adh_radius (tau, &log_limsup);
    }
  s->rho = rho;
  s->log_B = s->tau_zero ? -INFINITY : log (ADH_RADIUS_MARGIN) + log_limsup;
  if (K > 0)
    nmax = K + 1;
  else if (s->tau_zero)
    nmax = 4;
  else
    {
      double q = xmax * exp (s->log_B);
      long need = terms_needed (0.0, q, s->target);
      if (need < 0)
        {
          adh_load_series_free (s);
          return ADH_ERANGE;
        }
      /* the callback stops once 2 N + 8 terms cover the observed C */
      nmax = need > ADH_LOAD_TERMS_LIMIT ? ADH_LOAD_TERMS_LIMIT + 2
        : 8 * need + 64 < ADH_LOAD_TERMS_LIMIT + 2 ? 8 * need + 64
        : ADH_LOAD_TERMS_LIMIT + 2;
    }
  st = adh_run (m, nmax, s->prec, take_row, s);
  if (st == LOAD_DONE)
    st = ADH_OK;
  else if (st == ADH_OK && K == 0 && !s->tau_zero)
    {
      long need = terms_needed (fmax (s->log_C[0], s->log_C[1]),
                                xmax * exp (s->log_B), s->target);
      if (need < 0 || s->n < 2 * need + 8)
        st = ADH_ELIMIT;
    }
  if (st != ADH_OK)
    {
      adh_load_series_free (s);
      return st;
    }
  /* half_c = delta_0 (1 + tau^2)/2 */
  adh_ball_mul (&s->half_c, &s->tau, &s->tau);
  one_plus (&s->half_c, &s->half_c);
  adh_ball_mul (&s->half_c, &s->half_c, &s->delta0);
  adh_ball_mul_2si (&s->half_c, &s->half_c, -1);
  *sp = s;
  return ADH_OK;
}

long
adh_load_series_count (const adh_load_series *s)
{
  return s->n;
}

double
adh_load_series_rho (const adh_load_series *s)
{
  return s->rho;
}

void
adh_load_series_delta1 (adh_ball *rop, const adh_load_series *s)
{
  adh_ball_set (rop, &s->delta1);
}

void
adh_load_series_rK (adh_ball *rop, const adh_load_series *s)
{
  adh_ball_set (rop, &s->rK);
}

long
adh_load_series_psi (double *w, double *cK, long N, const adh_load_series *s,
                     const mpfr_t x)
{
  mpfr_t xn, t;
  long n = s->K > 0 ? s->n : N < s->n ? N : s->n;

  mpfr_inits2 (s->prec, xn, t, (mpfr_ptr) 0);
  mpfr_set_ui (xn, 1, MPFR_RNDN);
  for (long k = 0; k < n; k++)
    {
      mpfr_mul (t, xn, s->A[k], MPFR_RNDN);
      w[k] = mpfr_get_d (t, MPFR_RNDN);
      mpfr_mul (xn, xn, x, MPFR_RNDN);
    }
  *cK = 0;
  if (s->K > 0)
    {
      /* x^(K-1) A_K^+ |u|^K in psi, x^(K-1) r_K u^K in g' */
      mpfr_mul (t, xn, s->Aplus_K.mid, MPFR_RNDN);
      w[n++] = mpfr_get_d (t, MPFR_RNDN);
      mpfr_mul (t, xn, s->rK.mid, MPFR_RNDN);
      *cK = mpfr_get_d (t, MPFR_RNDN);
    }
  mpfr_clears (xn, t, (mpfr_ptr) 0);
  return n;
}

/* sum_{n < N} x^n t_n by Horner, in balls. */
static void
horner (adh_ball *S, const adh_ball *t, long N, const adh_ball *x)
{
  adh_ball_set_si (S, 0);
  for (long n = N - 1; n >= 0; n--)
    {
      adh_ball_mul (S, S, x);
      adh_ball_add (S, S, &t[n]);
    }
}

/* G from the first N terms, plus `tail` (an MPFR bound) in the radius
   when it is not NULL. */
static int
G_from_terms (adh_ball *G, const adh_load_series *s, const adh_ball *x,
              long N, const mpfr_t tail, int form)
{
  adh_ball S, t;
  int st;

  adh_ball_init (&S, s->prec);
  adh_ball_init (&t, s->prec);
  horner (&S, form ? s->tII : s->tI, N, x);
  if (s->K > 0)
    {
      /* + x^(K-1) e */
      adh_ball_set_si (&t, 1);
      for (long i = 0; i < s->K - 1; i++)
        adh_ball_mul (&t, &t, x);
      adh_ball_mul (&t, &t, form ? &s->eII : &s->eI);
      if (form)
        adh_ball_sub (&S, &S, &t);
      else
        adh_ball_add (&S, &S, &t);
    }
  if (tail)
    adh_ball_add_error (&S, tail);
  if (form == ADH_LOAD_FORM_217)
    {
      /* G = (2/delta_0) (delta_0 (1 + tau^2)/2 + S) */
      adh_ball_add (&S, &S, &s->half_c);
      st = adh_ball_div (G, &S, &s->delta0);
    }
  else
    {
      /* G = 2 (delta_2 - S)/(delta_0 (1 + tau x)) */
      adh_ball_sub (&S, &s->delta2, &S);
      adh_ball_mul (&t, &s->tau, x);
      one_plus (&t, &t);
      adh_ball_mul (&t, &t, &s->delta0);
      st = adh_ball_div (G, &S, &t);
    }
  adh_ball_mul_2si (G, G, 1);
  adh_ball_clear (&S);
  adh_ball_clear (&t);
  return st;
}

int
adh_load_G (adh_ball *G, long *terms, const adh_load_series *s,
            const adh_ball *x, int form)
{
  mpfr_t mag;
  long N = s->n;
  int st, has_tail = 0;

  mpfr_init2 (mag, 64);
  if (s->K == 0 && !s->tau_zero)
    {
      double q, l;
      adh_ball_abs_bound (mag, x);
      q = mpfr_get_d (mag, MPFR_RNDU) * exp (s->log_B);
      N = terms_needed (s->log_C[form], q, s->target);
      if (N < 0 || 2 * N + 8 > s->n)
        {
          mpfr_clear (mag);
          return N < 0 ? ADH_ERANGE : ADH_ELIMIT;
        }
      /* the tail: C q^N/(1 - q), rounded up */
      l = s->log_C[form] + N * log (q) - log1p (-q);
      has_tail = l > -INFINITY;
      if (has_tail)
        {
          mpfr_set_d (mag, l + 1e-9 * (1 + fabs (l)), MPFR_RNDU);
          mpfr_exp (mag, mag, MPFR_RNDU);
        }
    }
  st = G_from_terms (G, s, x, N, has_tail ? mag : NULL, form);
  if (terms)
    *terms = N + (s->K > 0);
  mpfr_clear (mag);
  return st;
}

int
adh_load_G_truncated (adh_ball *G, const adh_load_series *s,
                      const adh_ball *x, long N, int form)
{
  if (s->K > 0 || N < 0 || N > s->n)
    return ADH_ERANGE;
  return G_from_terms (G, s, x, N, NULL, form);
}

/* G(x) and G'(x) from the midpoints (form 2.17), for Newton's method. */
void
adh_load_G_approx (mpfr_t G, mpfr_t dG, const adh_load_series *s,
                   const mpfr_t x)
{
  mpfr_prec_t p = mpfr_get_prec (G);
  mpfr_t S, D, t;
  long N = s->n;

  mpfr_inits2 (p, S, D, t, (mpfr_ptr) 0);
  mpfr_set_zero (S, 1);
  mpfr_set_zero (D, 1);
  if (s->K == 0 && N > 1)
    N = (N - 8) / 2;
  for (long n = N - 1; n >= 0; n--)
    {
      mpfr_mul (D, D, x, MPFR_RNDN);
      mpfr_add (D, D, S, MPFR_RNDN);   /* D = S' by Horner */
      mpfr_mul (S, S, x, MPFR_RNDN);
      mpfr_add (S, S, s->tI[n].mid, MPFR_RNDN);
    }
  if (s->K > 0)
    {
      mpfr_pow_ui (t, x, (unsigned long) s->K - 2, MPFR_RNDN);
      mpfr_mul (t, t, s->eI.mid, MPFR_RNDN);
      mpfr_mul_ui (t, t, (unsigned long) s->K - 1, MPFR_RNDN);
      mpfr_add (D, D, t, MPFR_RNDN);
      mpfr_pow_ui (t, x, (unsigned long) s->K - 1, MPFR_RNDN);
      mpfr_mul (t, t, s->eI.mid, MPFR_RNDN);
      mpfr_add (S, S, t, MPFR_RNDN);
    }
  mpfr_add (S, S, s->half_c.mid, MPFR_RNDN);
  mpfr_div (G, S, s->delta0.mid, MPFR_RNDN);
  mpfr_mul_2ui (G, G, 1, MPFR_RNDN);
  mpfr_div (dG, D, s->delta0.mid, MPFR_RNDN);
  mpfr_mul_2ui (dG, dG, 1, MPFR_RNDN);
  mpfr_clears (S, D, t, (mpfr_ptr) 0);
}

/* A lower bound of (2 G + x G')(delta_0/2) = delta_0 (1 + tau^2)
   + sum (n + 2) x^n tI_n over |x| <= X, in doubles with a safety
   factor: positive means P_2 = (m/(2R)) a^2 G(mu a) increases with a
   while |mu a| <= X. */
double
adh_load_slope_lower (const adh_load_series *s, double X)
{
  double lo = 2 * mpfr_get_d (s->half_c.mid, MPFR_RNDN), lX = log (X);
  long N = s->K > 0 ? s->n : (s->n - 8) / 2;
  for (long n = 0; n < N; n++)
    if (n == 0)
      lo += 2 * mpfr_get_d (s->tI[0].mid, MPFR_RNDN);
    else
      /* in logarithms: |tI_n| spans thousands of decades */
      lo -= exp (log_mag (&s->tI[n]) + n * lX + log (n + 2.0));
  if (s->K > 0)
    lo -= (s->K + 1) * pow (X, (double) s->K - 1)
      * fabs (mpfr_get_d (s->eI.mid, MPFR_RNDN));
  else if (!s->tau_zero)
    {
      /* the tail sum_{n >= N} (n + 2) C q^n, q = X B */
      double q = X * exp (s->log_B);
      if (q >= 1)
        return -1;
      /* in logarithms, like the terms */
      lo -= exp (s->log_C[0] + N * log (q) + log (N + 2.0) - 2 * log1p (-q));
    }
  return lo * (1 - 1e-6) - 1e-12;
}
