/* quad.c -- double-exponential quadrature in MPFR; see adhcoef_quad.h.

   Maps (t is the variable of the trapezoidal rule, of step h = 2^-shift):
   - half line: s = exp(t - e^-t), ds/dt = s (1 + e^-t).  For integrands
     decaying like e^-s this is the map of Ooura and Mori: both ends decay
     double-exponentially in t, and the image of a strip |Im t| < d stays a
     sector near s = +oo.  The exp-sinh map s = exp(pi/2 sinh t) would make
     the decay triple-exponential, with the poles of 1/ch s (at i pi/2
     (2k+1)) closing in on the real t axis: its convergence degrades.
   - finite: s = (a+b)/2 + (b-a)/2 tanh(u), u = pi/2 sinh t (tanh-sinh).
     s is formed as a + (b-a) q or b - (b-a) q, q = 1/(e^{2|u|} + 1), so
     that nodes near an end keep their distance to it exactly to the
     working precision, and ds/dt = pi cosh(t) (b-a) q (1 - q).

   The node range is fixed (in multiples of 1/2) before the first level, so
   that every level is the previous one plus its midpoints: with T_L the sum
   of w f over the nodes of level L, S_L = h_L T_L and
   S_L - S_{L-1} = h_L (N_L - T_{L-1}), N_L the sum over the new nodes. */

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

#include <pthread.h>
#include <stdlib.h>
#include <math.h>
#include "adhcoef_quad.h"

#define QUAD_TAIL 12   /* the neglected tails are below 2^-(prec+QUAD_TAIL) */
#define QUAD_FN_ULPS 4096.0   /* ulps of error allowed to a term w f_j */
#define QUAD_LN2 0.69314718055994530942   /* C99 lacks M_LN2 and M_PI */
#define QUAD_PI 3.14159265358979323846

/* The working precision: prec + ADH_QUAD_GUARD up to whole 64-bit limbs
   (no dearer in MPFR), so that nearby precisions share their nodes. */
static mpfr_prec_t
quad_wp (mpfr_prec_t prec)
{
  return (prec + ADH_QUAD_GUARD + 63) / 64 * 64;
}

typedef struct quad_rule quad_rule;
struct quad_rule
{
  void (*node) (mpfr_t s, mpfr_t w, const mpfr_t t, quad_rule *r);
  long klo, khi;            /* node range [klo/2, khi/2] */
  mpfr_srcptr a, b;         /* finite rule only */
  mpfr_t len, pi, e, u;     /* b - a, pi and scratch */
};

/* The nodes in the order the levels make them, for one interval (none:
   the half line) and working precision: the order is fixed by the range,
   itself fixed by the interval's length and the precision. */
typedef struct quad_nodes quad_nodes;
struct quad_nodes
{
  mpfr_prec_t wp;
  int finite;
  mpfr_t a, b;                 /* finite only */
  long n, cap;
  mpfr_t *s, *w;
};

typedef struct
{
  size_t m;
  adh_quad_fn fn;
  void *ctx;
  quad_rule *rule;
  quad_nodes *kept;         /* NULL, or the nodes so far */
  long next;                /* the next node's index in them */
  mpfr_t *f, *tot, *add;
  mpfr_t s, w, t;
  mpfr_t absum, edge;       /* 53 bits, rounded up */
} quad_state;

static void
halfline_node (mpfr_t s, mpfr_t w, const mpfr_t t, quad_rule *r)
{
  mpfr_neg (r->e, t, MPFR_RNDN);
  mpfr_exp (r->e, r->e, MPFR_RNDN);
  mpfr_sub (s, t, r->e, MPFR_RNDN);
  mpfr_exp (s, s, MPFR_RNDN);
  mpfr_add_ui (w, r->e, 1, MPFR_RNDN);
  mpfr_mul (w, w, s, MPFR_RNDN);
}

static void
finite_node (mpfr_t s, mpfr_t w, const mpfr_t t, quad_rule *r)
{
  /* r->u holds 2|u| = pi |sinh t|, then q, then 1 - q; w cosh t (one
     exp for both) until the weight is made. */
  mpfr_sinh_cosh (r->u, w, t, MPFR_RNDN);
  mpfr_abs (r->u, r->u, MPFR_RNDN);
  mpfr_mul (r->u, r->u, r->pi, MPFR_RNDN);
  mpfr_exp (r->u, r->u, MPFR_RNDN);
  mpfr_add_ui (r->u, r->u, 1, MPFR_RNDN);
  mpfr_ui_div (r->u, 1, r->u, MPFR_RNDN);            /* q */
  mpfr_mul (r->e, r->len, r->u, MPFR_RNDN);          /* (b-a) q */
  if (mpfr_sgn (t) < 0)
    mpfr_add (s, r->a, r->e, MPFR_RNDN);
  else
    mpfr_sub (s, r->b, r->e, MPFR_RNDN);
  mpfr_ui_sub (r->u, 1, r->u, MPFR_RNDN);
  mpfr_mul (r->e, r->e, r->u, MPFR_RNDN);
  mpfr_mul (w, w, r->pi, MPFR_RNDN);
  mpfr_mul (w, w, r->e, MPFR_RNDN);
}

/* The half-line range: at t = khi/2, s >= X with 16 X e^-X below
   2^-(prec+12); at t = klo/2, e^-t = E with 2 16 e^-E below that (then
   w <= 2 e^-E).  Both also bound the tails of the integral. */
static void
halfline_range (quad_rule *r, mpfr_prec_t prec)
{
  double l = (double) (prec + QUAD_TAIL) * QUAD_LN2 + log (ADH_QUAD_BOUND);
  double x = l + log (l);

  x = l + log (x) + 1.0;
  r->khi = (long) ceil (2.0 * (log (x) + 1.0 / x));
  r->klo = (long) floor (-2.0 * log (l + QUAD_LN2));
}

/* The finite range: the end term pi cosh(t) |b-a| 16 e^{-pi sinh t}
   (which bounds also the tail 16 |b-a| q) below 2^-(prec+12). */
static void
finite_range (quad_rule *r, mpfr_prec_t prec)
{
  long e;
  double d = mpfr_get_d_2exp (&e, r->len, MPFR_RNDA);
  double l = log (fabs (d)) + (double) e * QUAD_LN2
    + log (QUAD_PI * ADH_QUAD_BOUND) + (double) (prec + QUAD_TAIL) * QUAD_LN2;
  long k = 1;

  while (log (cosh (0.5 * (double) k)) - QUAD_PI * sinh (0.5 * (double) k)
         + l > 0.0)
    k++;
  r->khi = k;
  r->klo = -k;
}

/* An empty list for [a, b] (a NULL: the half line) at wp. */
static quad_nodes *
nodes_new (const mpfr_t a, const mpfr_t b, mpfr_prec_t wp)
{
  quad_nodes *k = malloc (sizeof *k);
  if (k == NULL)
    return NULL;
  k->wp = wp;
  k->finite = a != NULL;
  k->n = k->cap = 0;
  k->s = k->w = NULL;
  if (k->finite)
    {
      mpfr_init2 (k->a, mpfr_get_prec (a));
      mpfr_init2 (k->b, mpfr_get_prec (b));
      mpfr_set (k->a, a, MPFR_RNDN);
      mpfr_set (k->b, b, MPFR_RNDN);
    }
  return k;
}

static void
nodes_free (quad_nodes *k)
{
  if (k == NULL)
    return;
  for (long j = 0; j < k->n; j++)
    mpfr_clears (k->s[j], k->w[j], (mpfr_ptr) 0);
  free (k->s);
  free (k->w);
  if (k->finite)
    mpfr_clears (k->a, k->b, (mpfr_ptr) 0);
  free (k);
}

static int
nodes_keep (quad_nodes *k, const mpfr_t s, const mpfr_t w)
{
  if (k->n == k->cap)
    {
      long cap = k->cap ? 2 * k->cap : 256;
      mpfr_t *ns = realloc (k->s, (size_t) cap * sizeof *ns), *nw;
      if (ns == NULL)
        return ADH_ENOMEM;
      k->s = ns;
      if ((nw = realloc (k->w, (size_t) cap * sizeof *nw)) == NULL)
        return ADH_ENOMEM;
      k->w = nw;
      k->cap = cap;
    }
  mpfr_init2 (k->s[k->n], mpfr_get_prec (s));
  mpfr_init2 (k->w[k->n], mpfr_get_prec (w));
  mpfr_set (k->s[k->n], s, MPFR_RNDN);
  mpfr_set (k->w[k->n], w, MPFR_RNDN);
  k->n++;
  return ADH_OK;
}

/* The nodes of past calls, for every caller and thread: a node costs
   two or three exponentials, most of a simple integrand's work, and
   the library integrates over [0, 1] and the half line at the same
   precision again and again (the kernel constants for the load, the
   approach and the estimate; every step of a root finder).  A call
   copies the nodes it finds (under the lock: no entry is ever used
   while it changes), makes the rest, and leaves its longer list for
   the next.  The nodes are the ones a call would make, bit for bit.
   Kept for the life of the process (QUAD_SHARED lists at most, the
   least recently used replaced). */
#define QUAD_SHARED 8
static struct
{
  quad_nodes *nodes;      /* NULL: free */
  unsigned long used;
} shared[QUAD_SHARED];
static unsigned long shared_clock;
static pthread_mutex_t shared_lock = PTHREAD_MUTEX_INITIALIZER;

/* Is shared list i kept's interval and precision? */
static int
shared_match (int i, const quad_nodes *kept)
{
  const quad_nodes *k = shared[i].nodes;
  return k && k->finite == kept->finite && k->wp == kept->wp
    && (!k->finite || (mpfr_equal_p (k->a, kept->a)
                       && mpfr_equal_p (k->b, kept->b)));
}

/* kept (empty) gets a copy of the shared list's nodes; out of memory it
   just stays shorter. */
static void
shared_take (quad_nodes *kept)
{
  pthread_mutex_lock (&shared_lock);
  for (int i = 0; i < QUAD_SHARED; i++)
    if (shared_match (i, kept))
      {
        const quad_nodes *k = shared[i].nodes;
        for (long j = 0; j < k->n; j++)
          if (nodes_keep (kept, k->s[j], k->w[j]) != ADH_OK)
            break;
        shared[i].used = ++shared_clock;
        break;
      }
  pthread_mutex_unlock (&shared_lock);
}

/* kept (heap) into the shared lists when it is longer than the one it
   matches, or new; freed otherwise. */
static void
shared_give (quad_nodes *kept)
{
  int slot = -1, old = 0;
  pthread_mutex_lock (&shared_lock);
  for (int i = 0; i < QUAD_SHARED && slot < 0; i++)
    if (shared_match (i, kept))
      slot = i;
  if (slot >= 0 && shared[slot].nodes->n >= kept->n)
    slot = -2;                          /* nothing new */
  if (slot == -1)
    for (int i = 0; i < QUAD_SHARED; i++)
      if (shared[i].nodes == NULL || shared[i].used < shared[old].used)
        {
          old = i;
          if (shared[i].nodes == NULL)
            break;
        }
  if (slot == -1)
    slot = old;
  if (slot >= 0)
    {
      quad_nodes *out = shared[slot].nodes;
      shared[slot].nodes = kept;
      shared[slot].used = ++shared_clock;
      kept = out;
    }
  pthread_mutex_unlock (&shared_lock);
  nodes_free (kept);
}

/* Add w f_j(s) at t = k 2^-shift to sums[j]; largest |w f_j| in *big. */
static int
quad_node (quad_state *st, mpfr_t *sums, long k, int shift, mpfr_t big)
{
  size_t j, jmax = 0;
  int ret;

  mpfr_set_si_2exp (st->t, k, -shift, MPFR_RNDN);
  if (st->kept && st->next < st->kept->n)
    {
      mpfr_set (st->s, st->kept->s[st->next], MPFR_RNDN);
      mpfr_set (st->w, st->kept->w[st->next], MPFR_RNDN);
    }
  else
    {
      st->rule->node (st->s, st->w, st->t, st->rule);
      if (st->kept && nodes_keep (st->kept, st->s, st->w) != ADH_OK)
        st->kept = NULL;               /* out of memory: just not kept */
    }
  st->next++;
  ret = st->fn (st->f, st->s, st->ctx);
  if (ret != 0)
    return ret;
  for (j = 0; j < st->m; j++)
    {
      mpfr_mul (st->f[j], st->f[j], st->w, MPFR_RNDN);
      mpfr_add (sums[j], sums[j], st->f[j], MPFR_RNDN);
      if (mpfr_cmpabs (st->f[j], st->f[jmax]) > 0)
        jmax = j;
    }
  mpfr_abs (big, st->f[jmax], MPFR_RNDU);
  mpfr_add (st->absum, st->absum, big, MPFR_RNDU);
  return 0;
}

/* Level 0, h = 1/2: every node of the range into tot; the end terms into
   edge. */
static int
quad_level0 (quad_state *st, mpfr_t big)
{
  long k;
  int ret;

  for (k = st->rule->klo; k <= st->rule->khi; k++)
    {
      ret = quad_node (st, st->tot, k, 1, big);
      if (ret != 0)
        return ret;
      if (k == st->rule->klo || k == st->rule->khi)
        mpfr_add (st->edge, st->edge, big, MPFR_RNDU);
    }
  return 0;
}

/* Level L >= 1, h = 2^-(L+1): the midpoints into add, then
   diff = h max_j |add_j - tot_j| and tot += add. */
static int
quad_level (quad_state *st, int level, mpfr_t diff, mpfr_t big)
{
  long k, klo = st->rule->klo * (1L << level);
  long khi = st->rule->khi * (1L << level);
  size_t j;
  int ret;

  for (j = 0; j < st->m; j++)
    mpfr_set_zero (st->add[j], 1);
  for (k = klo + 1; k < khi; k += 2)
    {
      ret = quad_node (st, st->add, k, level + 1, big);
      if (ret != 0)
        return ret;
    }
  mpfr_set_zero (diff, 1);
  for (j = 0; j < st->m; j++)
    {
      mpfr_sub (big, st->add[j], st->tot[j], MPFR_RNDA);
      mpfr_abs (big, big, MPFR_RNDU);
      mpfr_max (diff, diff, big, MPFR_RNDU);
      mpfr_add (st->tot[j], st->tot[j], st->add[j], MPFR_RNDN);
    }
  mpfr_mul_2si (diff, diff, -(level + 1), MPFR_RNDU);
  return 0;
}

/* est = diff + 2 edge + h absum (nodes + QUAD_FN_ULPS) 2^(1-wp): the
   tails of the sum beyond an end node decay at least like e^-(t distance),
   so their sum is below twice the end term; each sum of n terms errs by at
   most (n - 1) ulps of sum |terms|, and each term by QUAD_FN_ULPS ulps. */
static void
quad_estimate (mpfr_t est, quad_state *st, mpfr_t diff, int level,
               mpfr_prec_t wp)
{
  long nodes = (st->rule->khi - st->rule->klo) * (1L << level) + 1;

  mpfr_mul_d (est, st->absum, (double) nodes + QUAD_FN_ULPS, MPFR_RNDU);
  mpfr_mul_2si (est, est, 1 - wp - (level + 1), MPFR_RNDU);
  mpfr_add (est, est, diff, MPFR_RNDU);
  mpfr_mul_2ui (diff, st->edge, 1, MPFR_RNDU);
  mpfr_add (est, est, diff, MPFR_RNDU);
}

static int
quad_alloc (quad_state *st, size_t m, mpfr_prec_t wp)
{
  size_t j;

  st->f = malloc (m * sizeof (mpfr_t));
  st->tot = malloc (m * sizeof (mpfr_t));
  st->add = malloc (m * sizeof (mpfr_t));
  if (st->f == NULL || st->tot == NULL || st->add == NULL)
    {
      free (st->f);
      free (st->tot);
      free (st->add);
      return ADH_ENOMEM;
    }
  for (j = 0; j < m; j++)
    {
      mpfr_init2 (st->f[j], wp);
      mpfr_init2 (st->tot[j], wp);
      mpfr_init2 (st->add[j], wp);
      mpfr_set_zero (st->tot[j], 1);
    }
  mpfr_inits2 (wp, st->s, st->w, st->t, (mpfr_ptr) 0);
  mpfr_inits2 (53, st->absum, st->edge, (mpfr_ptr) 0);
  mpfr_set_zero (st->absum, 1);
  mpfr_set_zero (st->edge, 1);
  return ADH_OK;
}

static void
quad_free (quad_state *st)
{
  size_t j;

  for (j = 0; j < st->m; j++)
    {
      mpfr_clear (st->f[j]);
      mpfr_clear (st->tot[j]);
      mpfr_clear (st->add[j]);
    }
  free (st->f);
  free (st->tot);
  free (st->add);
  mpfr_clears (st->s, st->w, st->t, st->absum, st->edge, (mpfr_ptr) 0);
}

/* rnd = max(rnd, the error of a rounding to v with ternary value inex):
   half an ulp of v. */
static void
quad_max_rounding (mpfr_t rnd, const mpfr_t v, int inex)
{
  mpfr_t half;

  if (inex == 0 || !mpfr_regular_p (v))
    return;
  mpfr_init2 (half, 2);
  mpfr_set_ui_2exp (half, 1, mpfr_get_exp (v) - mpfr_get_prec (v) - 1,
                    MPFR_RNDU);
  mpfr_max (rnd, rnd, half, MPFR_RNDU);
  mpfr_clear (half);
}

/* result[j] = h tot[j]; err = est + the largest rounding error. */
static void
quad_output (mpfr_t *result, mpfr_t err, quad_state *st, int level,
             const mpfr_t est)
{
  mpfr_t rnd;
  size_t j;
  int inex;

  mpfr_init2 (rnd, 53);
  mpfr_set_zero (rnd, 1);
  for (j = 0; j < st->m; j++)
    {
      inex = mpfr_mul_2si (result[j], st->tot[j], -(level + 1), MPFR_RNDN);
      quad_max_rounding (rnd, result[j], inex);
    }
  mpfr_add (err, est, rnd, MPFR_RNDU);
  mpfr_clear (rnd);
}

static int
quad_run (mpfr_t *result, mpfr_t err, size_t m, adh_quad_fn fn, void *ctx,
          quad_rule *rule, mpfr_prec_t prec)
{
  mpfr_prec_t wp = quad_wp (prec);
  int maxlevel = ADH_QUAD_MINLEVEL, level = 0, ret;
  quad_nodes *own = nodes_new (rule->a, rule->b, wp);
  quad_state st;
  mpfr_t diff, big, est;

  if (own)
    shared_take (own);

  while ((mpfr_prec_t) 1 << (maxlevel - ADH_QUAD_MINLEVEL) < prec)
    maxlevel++;
  st.m = m;
  st.fn = fn;
  st.ctx = ctx;
  st.rule = rule;
  st.kept = own;
  st.next = 0;
  if (quad_alloc (&st, m, wp) != ADH_OK)
    return ADH_ENOMEM;
  mpfr_inits2 (53, diff, big, est, (mpfr_ptr) 0);

  ret = quad_level0 (&st, big);
  /* An end term already too large cannot shrink with h. */
  mpfr_mul_2ui (est, st.edge, 1, MPFR_RNDU);
  if (ret == 0 && mpfr_cmp_ui_2exp (est, 1, -prec) > 0)
    {
      mpfr_set_inf (est, 1);
      ret = ADH_EPREC;
    }
  while (ret == 0)
    {
      level++;
      ret = quad_level (&st, level, diff, big);
      if (ret != 0)
        break;
      /* the integrand's rounding: its own temporaries may hold only
         prec + ADH_QUAD_GUARD bits */
      quad_estimate (est, &st, diff, level, prec + ADH_QUAD_GUARD);
      if (level >= ADH_QUAD_MINLEVEL && mpfr_cmp_ui_2exp (est, 1, -prec) <= 0)
        break;
      if (level >= maxlevel)
        ret = ADH_EPREC;
    }
  if (ret == 0 || ret == ADH_EPREC)
    quad_output (result, err, &st, level, est);
  mpfr_clears (diff, big, est, (mpfr_ptr) 0);
  quad_free (&st);
  if (own)
    shared_give (own);
  return ret;
}

int
adh_quad_halfline (mpfr_t *result, mpfr_t err, size_t m, adh_quad_fn fn,
                   void *ctx, mpfr_prec_t prec)
{
  quad_rule r;
  int ret;

  if (m == 0)
    {
      mpfr_set_zero (err, 1);
      return ADH_OK;
    }
  r.node = halfline_node;
  r.a = r.b = NULL;
  /* the range of the working precision: it, not prec, orders the nodes */
  halfline_range (&r, quad_wp (prec) - ADH_QUAD_GUARD);
  mpfr_init2 (r.e, quad_wp (prec));
  ret = quad_run (result, err, m, fn, ctx, &r, prec);
  mpfr_clear (r.e);
  return ret;
}

int
adh_quad_finite (mpfr_t *result, mpfr_t err, size_t m, adh_quad_fn fn,
                 void *ctx, const mpfr_t a, const mpfr_t b, mpfr_prec_t prec)
{
  mpfr_prec_t wp = quad_wp (prec);
  quad_rule r;
  size_t j;
  int ret;

  if (!mpfr_number_p (a) || !mpfr_number_p (b))
    return ADH_ERANGE;
  if (m == 0 || mpfr_equal_p (a, b))
    {
      for (j = 0; j < m; j++)
        mpfr_set_zero (result[j], 1);
      mpfr_set_zero (err, 1);
      return ADH_OK;
    }
  r.node = finite_node;
  r.a = a;
  r.b = b;
  mpfr_inits2 (wp, r.len, r.pi, r.e, r.u, (mpfr_ptr) 0);
  mpfr_sub (r.len, b, a, MPFR_RNDN);
  mpfr_const_pi (r.pi, MPFR_RNDN);
  finite_range (&r, wp - ADH_QUAD_GUARD);
  ret = quad_run (result, err, m, fn, ctx, &r, prec);
  mpfr_clears (r.len, r.pi, r.e, r.u, (mpfr_ptr) 0);
  return ret;
}

/* gamma_delta: f = (sin(tau s) th^n / ch s)_{n <= nmax} followed by the
   same with cos.  The temporaries follow the precision of f. */
typedef struct
{
  long nmax;
  mpfr_srcptr tau;
  mpfr_t th, sn, cs, p;
} gd_ctx;

/* |x| < 2^-e, zero included. */
static int
gd_below (const mpfr_t x, mpfr_prec_t e)
{
  return mpfr_zero_p (x) || mpfr_get_exp (x) < -e;
}

static int
gd_fn (mpfr_t *f, const mpfr_t s, void *vctx)
{
  gd_ctx *c = vctx;
  mpfr_prec_t wp = mpfr_get_prec (f[0]);
  mpfr_t *g = f, *d = f + c->nmax + 1;
  long n;

  if (mpfr_get_prec (c->th) != wp)
    {
      mpfr_set_prec (c->th, wp);
      mpfr_set_prec (c->sn, wp);
      mpfr_set_prec (c->cs, wp);
      mpfr_set_prec (c->p, wp);
    }
  mpfr_tanh (c->th, s, MPFR_RNDN);
  mpfr_mul (c->p, c->tau, s, MPFR_RNDN);
  mpfr_sin_cos (c->sn, c->cs, c->p, MPFR_RNDN);
  mpfr_sech (c->p, s, MPFR_RNDN);
  mpfr_mul (g[0], c->sn, c->p, MPFR_RNDN);
  mpfr_mul (d[0], c->cs, c->p, MPFR_RNDN);
  /* Each factor th adds an ulp: f_n errs by n + 4 ulps.  Once both
     components are below 2^-(wp+8) (|f_j| <= 1), the rest is below the
     rounding errors allowed to fn and is dropped. */
  for (n = 1; n <= c->nmax; n++)
    {
      if (gd_below (g[n - 1], wp + 8) && gd_below (d[n - 1], wp + 8))
        break;
      mpfr_mul (g[n], g[n - 1], c->th, MPFR_RNDN);
      mpfr_mul (d[n], d[n - 1], c->th, MPFR_RNDN);
    }
  for (; n <= c->nmax; n++)
    {
      mpfr_set_zero (g[n], 1);
      mpfr_set_zero (d[n], 1);
    }
  return 0;
}

/* Bits of nmax beyond 2^12: th^n costs n ulps, so beyond QUAD_FN_ULPS the
   working precision is raised to keep the sums as accurate as the model
   of quad_estimate assumes. */
static mpfr_prec_t
gd_extra (long nmax)
{
  mpfr_prec_t extra = 0;

  for (nmax >>= 12; nmax > 0; nmax >>= 1)
    extra++;
  return extra;
}

/* gamma[n], delta[n] from res (gamma_0..nmax then delta_0..nmax); the
   largest rounding error is added to err. */
static void
gd_round_out (mpfr_t *gamma, mpfr_t *delta, long nmax, mpfr_t *res,
              mpfr_t err)
{
  mpfr_t rnd;
  long n;
  int inex;

  mpfr_init2 (rnd, 53);
  mpfr_set_zero (rnd, 1);
  for (n = 0; n <= nmax; n++)
    {
      inex = mpfr_set (gamma[n], res[n], MPFR_RNDN);
      quad_max_rounding (rnd, gamma[n], inex);
      inex = mpfr_set (delta[n], res[nmax + 1 + n], MPFR_RNDN);
      quad_max_rounding (rnd, delta[n], inex);
    }
  mpfr_add (err, err, rnd, MPFR_RNDU);
  mpfr_clear (rnd);
}

int
adh_quad_gamma_delta (mpfr_t *gamma, mpfr_t *delta, long nmax,
                      const mpfr_t tau, mpfr_prec_t prec, mpfr_t err)
{
  /* Two bits below prec for the quadrature leave room for the final
     rounding at prec. */
  mpfr_prec_t qp = prec + 2 + gd_extra (nmax);
  size_t m, j;
  mpfr_t *res;
  gd_ctx c;
  int ret;

  if (nmax < 0)
    return ADH_ERANGE;
  m = 2 * (size_t) (nmax + 1);
  res = malloc (m * sizeof (mpfr_t));
  if (res == NULL)
    return ADH_ENOMEM;
  for (j = 0; j < m; j++)
    mpfr_init2 (res[j], qp + ADH_QUAD_GUARD);
  c.nmax = nmax;
  c.tau = tau;
  mpfr_inits2 (qp + ADH_QUAD_GUARD, c.th, c.sn, c.cs, c.p, (mpfr_ptr) 0);
  ret = adh_quad_halfline (res, err, m, gd_fn, &c, qp);
  if (ret == ADH_OK || ret == ADH_EPREC)
    gd_round_out (gamma, delta, nmax, res, err);
  mpfr_clears (c.th, c.sn, c.cs, c.p, (mpfr_ptr) 0);
  for (j = 0; j < m; j++)
    mpfr_clear (res[j]);
  free (res);
  return ret;
}
