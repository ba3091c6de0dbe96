/* row.c -- the verified load row: what `adhcoef load` prints, as a
   library call.

   The policy that used to live in the command-line tool: the Ziv loop
   over the working precision, the two routes that must agree before a
   digit is printed, the model error and its warning, the order-2 change.
   See adhcoef_strip.h, "The verified load row", for which digits stand
   on what. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "strip/impl.h"

static const char METHOD_SERIES_CF[] = "series+closed_form";
static const char METHOD_CF[] = "closed_form";
static const char METHOD_O2[] = "series+closed_form;order2:series+longer_series";
static const char METHOD_O2_SOLVER[] =
  "series+closed_form;order2:superposition(two discretisations)";

/* P2_order2 by the series-free solver of the same model, where its series
   in a cannot fix D digits (the terms turn up first, as at nu = 0 and
   a/h >= 1/4): the digits two discretisations agree on (solver-api.c).
   ADH_ELIMIT with row->digits_max when they agree on fewer. */
static int
order2_by_solver (adh_load_row *row, const adh_strip *st, const adh_strip_point *pt,
                  const mpq_t a, int D)
{
  mpfr_t P, e;
  int dc = 0, s;

  if (D > ADH_SOLVER_DIGITS_LIMIT)
    return ADH_ELIMIT;
  mpfr_inits2 (adh_target_bits_for_digits (D) + 32, P, e, (mpfr_ptr) 0);
  s = adh_solver_load (P, &dc, &st->mat, ADH_MODEL_ORDER2, st->E, st->h,
                       st->R, a, D);
  if (s == ADH_OK)
    {
      mpfr_sprintf (row->P2_order2, "%.*Re", D - 1, P);
      /* the ball: the value and a unit of its D-th digit */
      mpfr_abs (e, P, MPFR_RNDU);
      mpfr_mul_d (e, e, pow (10.0, 1 - D), MPFR_RNDU);
      adh_ball_clear (&row->P2_o2b);
      adh_ball_init (&row->P2_o2b, mpfr_get_prec (P));
      adh_ball_set_fr_err (&row->P2_o2b, P, e);
      mpfr_div (e, P, pt->P2.mid, MPFR_RNDN);
      mpfr_sub_ui (e, e, 1, MPFR_RNDN);
      mpfr_snprintf (row->order2_change, 32, "%.3Re", e);
      row->method = METHOD_O2_SOLVER;
    }
  else if (s == ADH_EPREC)
    {
      row->digits_max = dc;
      row->limit_order = 2;
      s = ADH_ELIMIT;
    }
  mpfr_clears (P, e, (mpfr_ptr) 0);
  return s;
}

void
adh_load_row_init (adh_load_row *r, int digits)
{
  char **s[7] = { &r->a, &r->eta, &r->mu_a, &r->P2, &r->P2_halfplane,
                  &r->ratio, &r->P2_order2 };
  memset (r, 0, sizeof *r);
  for (int i = 0; i < 7; i++)
    {
      *s[i] = malloc (ADH_STR_SIZE (digits < 1 ? 1 : digits));
      if (*s[i])
        (*s[i])[0] = '\0';
    }
  adh_ball *b[5] = { &r->ab, &r->P2b, &r->P2_hpb, &r->ratiob, &r->P2_o2b };
  for (int i = 0; i < 5; i++)
    adh_ball_init (b[i], 64);
  r->method = "";
}

void
adh_load_row_clear (adh_load_row *r)
{
  char *s[7] = { r->a, r->eta, r->mu_a, r->P2, r->P2_halfplane, r->ratio,
                 r->P2_order2 };
  for (int i = 0; i < 7; i++)
    free (s[i]);
  adh_ball *b[5] = { &r->ab, &r->P2b, &r->P2_hpb, &r->ratiob, &r->P2_o2b };
  for (int i = 0; i < 5; i++)
    adh_ball_clear (b[i]);
}

static int
row_ok (const adh_load_row *r)
{
  return r->a && r->eta && r->mu_a && r->P2 && r->P2_halfplane && r->ratio
    && r->P2_order2;
}

/* A copy of b at b's precision into rop (re-initialised to it). */
static void
keep (adh_ball *rop, const adh_ball *b)
{
  adh_ball_clear (rop);
  adh_ball_init (rop, mpfr_get_prec (b->mid));
  adh_ball_set (rop, b);
}

/* The digits a relative error e^l (l natural log) leaves standing, with
   a digit to spare for the rounding test's guard (so that the count
   said is one that then succeeds). */
static int
digits_for (double l, int digits)
{
  double d = floor (-l / log (10.0)) - 2;
  return d < 0 ? 0 : d >= digits ? digits - 1 : (int) d;
}

/* %.2Re of |v| (a value near 1e-600 must not print 0). */
static void
small_str (char *buf, const mpfr_t v)
{
  mpfr_t t;
  mpfr_init2 (t, 64);
  mpfr_abs (t, v, MPFR_RNDN);
  mpfr_snprintf (buf, 32, "%.2Re", t);
  mpfr_clear (t);
}

/* Both routes at a; ADH_EROUND to retry at a higher precision,
   ADH_ELIMIT (row->digits_max set) when no precision would do. */
static int
row_at (adh_load_row *row, adh_strip *st, adh_strip_point *pt, const mpq_t a,
        const adh_load_opts *o)
{
  int D = o->digits, s;
  char *buf = malloc (ADH_STR_SIZE (D));
  adh_ball G, t;
  adh_trunc trc;
  mpq_t q;
  double lim = -INFINITY;   /* the larger log error of a limited route */

  if (buf == NULL)
    return ADH_ENOMEM;
  adh_ball_init (&G, st->prec);
  adh_ball_init (&t, st->prec);
  mpq_init (q);
  row->digits_max = 0;
  row->limit_order = 1;
  adh_ball_set_q (&pt->a, a);
  if ((s = adh_strip_load (pt, st, a, ADH_LOAD_FORM_217)) != ADH_OK)
    goto out;
  if (pt->trunc.limited)
    lim = pt->trunc.log_err;
  row->terms = pt->terms;
  row->K = st->K;
  row->method = st->K > 0 ? METHOD_CF : o->order == 2 ? METHOD_O2
    : METHOD_SERIES_CF;
  /* error bound: each ball holds the verified terms, chi c_12 to its
     quadrature estimate times 2^ADH_CONST_SAFETY_BITS, pi's rounding,
     and the cut's estimate (argued: load.c); the strings below are their
     correct roundings or the attempt is undecided */
  if ((s = adh_ball_get_str (row->a, &pt->a, D)) != ADH_OK
      || (s = adh_ball_get_str (row->eta, &pt->eta, D)) != ADH_OK
      || (s = adh_ball_get_str (row->mu_a, &pt->x, D)) != ADH_OK
      || (s = adh_ball_get_str (row->P2, &pt->P2, D)) != ADH_OK
      || (s = adh_ball_get_str (row->P2_halfplane, &pt->P2_hp, D)) != ADH_OK
      || (s = adh_ball_get_str (row->ratio, &pt->ratio, D)) != ADH_OK)
    goto undecided;
  if (st->K == 0)
    {
      /* the second route: the closed form (2.22), K from its deviation,
         form P; P2 = (m/(2R)) a^2 G_K and ratio = delta_1 G_K must round
         to the same strings */
      s = adh_strip_G_closed (&G, &trc, st, &pt->x);
      if (s != ADH_OK)
        goto undecided;
      if (trc.limited)
        lim = fmax (lim, trc.log_err);
      row->K = trc.N;
      mpq_mul (q, a, a);
      adh_ball_mul_q (&t, &st->mfac, q);
      adh_ball_mul (&t, &t, &G);
      /* error bound: as above, with 4 |r_K| |mu a|^(K-1) for the cut */
      if (adh_ball_get_str (buf, &t, D) != ADH_OK || strcmp (buf, row->P2))
        goto undecided;
      adh_ball_mul (&t, &G, &st->delta1);
      if (adh_ball_get_str (buf, &t, D) != ADH_OK || strcmp (buf, row->ratio))
        goto undecided;
      row->punch_deviation[0] = '\0';
    }
  else
    {
      /* |r_K| |mu a|^(K-1) */
      mpfr_t v;
      mpfr_init2 (v, 64);
      adh_load_series_rK (&G, st->ser, st->K);
      mpfr_abs (v, pt->x.mid, MPFR_RNDN);
      mpfr_pow_ui (v, v, (unsigned long) st->K - 1, MPFR_RNDN);
      mpfr_mul (v, v, G.mid, MPFR_RNDN);
      small_str (row->punch_deviation, v);
      mpfr_clear (v);
    }
  {
    /* model_error = |b_2| eta^2 P2, in MPFR: a load near 1e-600 must not
       print 0 or nan */
    mpfr_t v;
    mpfr_init2 (v, 64);
    mpfr_sqr (v, pt->eta.mid, MPFR_RNDN);
    mpfr_mul (v, v, pt->P2.mid, MPFR_RNDN);
    mpfr_mul (v, v, st->b2x.mid, MPFR_RNDN);
    small_str (row->model_error, v);
    mpfr_clear (v);
  }
  row->eta_d = mpfr_get_d (pt->eta.mid, MPFR_RNDN);
  row->ratio_d = mpfr_get_d (pt->ratio.mid, MPFR_RNDN);
  row->model_rel = fabs (st->b2) * row->eta_d * row->eta_d;
  {
    mpfr_t v;
    mpfr_init2 (v, mpfr_get_prec (pt->ratio.mid));
    mpfr_sub_ui (v, pt->ratio.mid, 1, MPFR_RNDN);
    row->corr_rel = fabs (mpfr_get_d (v, MPFR_RNDN));
    mpfr_clear (v);
  }
  /* the strip correction P2 - P2_halfplane against the model's error */
  row->model_warning = !(row->model_rel < row->corr_rel);
  row->P2_order2[0] = row->order2_change[0] = '\0';
  if (o->order == 2)
    {
      adh_trunc t2;
      adh_ball d;
      int rs;
      row->terms_o2 = pt->terms_o2;
      if (pt->status_o2 == ADH_ENOMEM)
        {
          s = ADH_ENOMEM;
          goto out;
        }
      /* the series in a undecided here: its coefficients' balls grow
         faster than precision buys back (nu = 0, a/h >= 1/4) */
      if (pt->status_o2 != ADH_OK
          || adh_ball_get_str (row->P2_order2, &pt->P2_o2, D) != ADH_OK)
        {
          s = order2_by_solver (row, st, pt, a, D);
          if (s != ADH_OK)
            goto out;
          goto order2_done;
        }
      /* the second evaluation: more terms (order2.c) */
      t2.limited = 0;
      s = adh_order2_load (&t, &t2, st->o2, a, 1);
      if (s != ADH_OK && !t2.limited)
        goto undecided;
      /* error bound: as P2, the cut's estimate at the longer cut; a ball
         too wide to round asks for precision, but two sums that round
         to different digits, or a cut at the smallest term, say that
         the series cannot fix D digits here: the solver answers then */
      if (!t2.limited && adh_ball_get_str (buf, &t, D) != ADH_OK)
        {
          s = ADH_EROUND;
          goto undecided;
        }
      if (t2.limited || strcmp (buf, row->P2_order2))
        {
          s = order2_by_solver (row, st, pt, a, D);
          if (s == ADH_ELIMIT && D > ADH_SOLVER_DIGITS_LIMIT)
            {
              /* the solver would answer with fewer digits */
              int ds = t2.limited ? digits_for (t2.log_err
                - log (fabs (mpfr_get_d (pt->P2_o2.mid, MPFR_RNDN))), D) : 0;
              row->digits_max = ds > ADH_SOLVER_DIGITS_LIMIT ? ds
                : ADH_SOLVER_DIGITS_LIMIT;
              row->limit_order = 2;
            }
          if (s != ADH_OK)
            goto out;
          goto order2_done;
        }
      /* P2_order2/P2 - 1 from the balls, to 4 digits */
      adh_ball_init (&d, st->prec);
      adh_ball_sub (&d, &pt->P2_o2, &pt->P2);
      rs = adh_ball_div (&d, &d, &pt->P2);
      if (rs == ADH_OK && d.rad != 0)
        {
          /* error bound: the ball's radius below 1e-5 of the value */
          mpfr_t v, r;
          mpfr_inits2 (64, v, r, (mpfr_ptr) 0);
          mpfr_abs (v, d.mid, MPFR_RNDD);
          mpfr_mul_d (v, v, 1e-5, MPFR_RNDD);
          adh_ball_get_rad (r, &d);
          if (mpfr_cmp (r, v) > 0)
            rs = ADH_EROUND;
          mpfr_clears (v, r, (mpfr_ptr) 0);
        }
      if (rs == ADH_OK)
        mpfr_snprintf (row->order2_change, 32, "%.3Re", d.mid);
      adh_ball_clear (&d);
      if (rs != ADH_OK)
        {
          s = ADH_EROUND;
          goto undecided;
        }
      keep (&row->P2_o2b, &pt->P2_o2);
    }
order2_done:
  keep (&row->ab, &pt->a);
  keep (&row->P2b, &pt->P2);
  keep (&row->P2_hpb, &pt->P2_hp);
  keep (&row->ratiob, &pt->ratio);
  s = ADH_OK;
  goto out;
undecided:
  if (s == ADH_ENOMEM || s == ADH_EOVERFLOW)
    goto out;
  if (lim > -INFINITY)
    {
      /* a route at its smallest term: more precision will not help */
      row->digits_max = digits_for (lim, D);
      s = ADH_ELIMIT;
    }
  else
    s = ADH_EROUND;
out:
  free (buf);
  adh_ball_clear (&G);
  adh_ball_clear (&t);
  mpq_clear (q);
  return s;
}

static int
check_opts (const adh_load_opts *o)
{
  if (o->digits < 1 || o->digits > ADH_LOAD_DIGITS_LIMIT)
    return ADH_ELIMIT;
  if (o->order != 1 && o->order != 2)
    return ADH_ERANGE;
  if (o->K != 0 && (o->K < 3 || o->K % 2 == 0 || o->K > ADH_LOAD_K_LIMIT
                    || o->order == 2))
    return ADH_ERANGE;
  return ADH_OK;
}

/* The cut's target: 2^-20 below the last digit, the same at every
   precision of the Ziv loop. */
static mpfr_prec_t
tol_bits (const adh_load_opts *o)
{
  return adh_digits_to_bits (o->digits) + 20;
}

/* a/h < 1 */
static int
thick (const mpq_t a, const mpq_t h)
{
  mpq_t t;
  int ok;
  mpq_init (t);
  mpq_div (t, a, h);
  ok = mpq_sgn (a) > 0 && mpq_cmp_ui (t, 1, 1) < 0;
  mpq_clear (t);
  return ok;
}

/* The strip and a point of it for one attempt of Ziv's loop at `bits`;
   the status of adh_strip_init (both are to be cleared either way). */
static int
strip_open (adh_strip *st, adh_strip_point *pt, const adh_material *m,
            const mpq_t E, const mpq_t h, const mpq_t R,
            const adh_load_opts *o, mpfr_prec_t bits)
{
  int s = adh_strip_init (st, m, E, h, R, bits, o->K);
  adh_strip_point_init (pt, st->prec);
  st->order = o->order;
  adh_strip_set_tol (st, tol_bits (o));
  return s;
}

static int
table_at (adh_load_row *rows, long *failed, const adh_material *m,
          const mpq_t E, const mpq_t h, const mpq_t R, const mpq_t *a,
          long n, const adh_load_opts *o, mpfr_prec_t bits)
{
  adh_strip st;
  adh_strip_point pt;
  mpq_t amax;
  int s;

  mpq_init (amax);
  s = strip_open (&st, &pt, m, E, h, R, o, bits);
  for (long i = 0; i < n; i++)
    if (mpq_cmp (a[i], amax) > 0)
      mpq_set (amax, a[i]);
  if (s == ADH_OK)
    s = adh_strip_prepare (&st, amax);
  for (long i = 0; i < n && s == ADH_OK; i++)
    {
      s = row_at (&rows[i], &st, &pt, a[i], o);
      /* more rows, where the cut ran out of terms rather than digits */
      while (s == ADH_ELIMIT && rows[i].digits_max == 0
             && _adh_strip_grow (&st) == ADH_OK)
        s = row_at (&rows[i], &st, &pt, a[i], o);
      if (s != ADH_OK && failed)
        *failed = i;
    }
  adh_strip_point_clear (&pt);
  adh_strip_clear (&st);
  mpq_clear (amax);
  return s;
}

int
adh_load_table (adh_load_row *rows, long *failed, const adh_material *m,
                const mpq_t E, const mpq_t h, const mpq_t R, const mpq_t *a,
                long n, const adh_load_opts *o)
{
  adh_ziv z;
  mpfr_prec_t p0;
  int s;

  if (failed)
    *failed = -1;
  if ((s = check_opts (o)) != ADH_OK)
    return s;
  for (long i = 0; i < n; i++)
    {
      if (!row_ok (&rows[i]))
        return ADH_ENOMEM;
      if (!thick (a[i], h))
        {
          if (failed)
            *failed = i;
          return ADH_ERANGE;
        }
    }
  p0 = adh_target_bits_for_digits (o->digits) + 8;
  for (_adh_ziv_init (&z, p0, p0);;)
    {
      s = table_at (rows, failed, m, E, h, R, a, n, o, z.prec);
      /* error bound: row_at's, for every value of every row; ADH_EROUND
         when one of them is undecided or the two routes round apart */
      if (s != ADH_EROUND)
        break;
      if (!_adh_ziv_next (&z, 0))
        {
          s = ADH_EPREC;
          break;
        }
    }
  return s;
}

int
adh_load_eval (adh_load_row *row, const adh_material *m, const mpq_t E,
               const mpq_t h, const mpq_t R, const mpq_t a,
               const adh_load_opts *o)
{
  const mpq_t *aa = (const mpq_t *) a;
  return adh_load_table (row, NULL, m, E, h, R, aa, 1, o);
}

static int
solve_at (adh_load_row *row, const adh_material *m, const mpq_t E,
          const mpq_t h, const mpq_t R, const mpq_t P,
          const adh_load_opts *o, mpfr_prec_t bits)
{
  adh_strip st;
  adh_strip_point pt;
  mpq_t amid;
  int s;

  mpq_init (amid);
  s = strip_open (&st, &pt, m, E, h, R, o, bits);
  if (s == ADH_OK)
    s = adh_strip_solve (&pt, &st, P);
  if (s == ADH_OK)
    {
      adh_ball ab;
      adh_ball_init (&ab, st.prec);
      adh_ball_set (&ab, &pt.a);
      mpfr_get_q (amid, ab.mid);
      if (!thick (amid, h))
        s = ADH_ERANGE;
      else
        s = row_at (row, &st, &pt, amid, o);
      /* error bound: the bracket of adh_strip_solve, verified by the
         balls of P_2 at its ends, as the ball of a */
      if (s == ADH_OK && adh_ball_get_str (row->a, &ab, o->digits) != ADH_OK)
        s = ADH_EROUND;
      if (s == ADH_OK)
        keep (&row->ab, &ab);
      adh_ball_clear (&ab);
    }
  adh_strip_point_clear (&pt);
  adh_strip_clear (&st);
  mpq_clear (amid);
  return s;
}

int
adh_load_solve (adh_load_row *row, const adh_material *m, const mpq_t E,
                const mpq_t h, const mpq_t R, const mpq_t P,
                const adh_load_opts *o)
{
  adh_ziv z;
  mpfr_prec_t p0;
  int s;

  if ((s = check_opts (o)) != ADH_OK)
    return s;
  if (!row_ok (row))
    return ADH_ENOMEM;
  if (mpq_sgn (P) <= 0)
    return ADH_ERANGE;
  p0 = adh_target_bits_for_digits (o->digits) + 8;
  for (_adh_ziv_init (&z, p0, p0);;)
    {
      s = solve_at (row, m, E, h, R, P, o, z.prec);
      /* error bound: solve_at's bracket and row_at's balls */
      if (s != ADH_EROUND)
        break;
      if (!_adh_ziv_next (&z, 0))
        {
          s = ADH_EPREC;
          break;
        }
    }
  return s;
}
