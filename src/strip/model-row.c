/* model-row.c -- a load row of the strip itself (the exact kernels of
   (1.1), by the series-free solver), with the paper's models beside it
   and their errors measured against it.

   What stands behind each string:
   - P2 (the strip): the digits on which two discretisations of the
     solver agree (solver-api.c), at most ADH_SOLVER_DIGITS_LIMIT;
   - P2_halfplane = m a^2/(2 R delta_1): rigorous (pi and delta_1 as
     correctly rounded balls, the rest exact), as in the load rows;
   - P2 of (1.4) and of the O((a/h)^2) model beside it: the load rows of
     row.c (series and closed form agreeing), where their models answer;
   - their changes relative to the strip: from those digits, to three
     significant digits. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "strip/impl.h"

/* m a^2/(2 R delta_1) as a ball at precision prec. */
static int
halfplane_ball (adh_ball *P, const adh_material *m, const mpq_t E,
                const mpq_t R, const mpq_t a, mpfr_prec_t prec)
{
  adh_ball pi, d1;
  mpfr_t d;
  mpq_t f;
  int inex, st;

  adh_ball_init (&pi, prec);
  adh_ball_init (&d1, prec);
  mpfr_init2 (d, prec);
  mpq_init (f);
  /* delta_1 rounded to nearest: within half an ulp, none if exact */
  st = adh_value (d, &inex, ADH_DELTA, 1, m, MPFR_RNDN);
  if (st == ADH_OK)
    {
      mpfr_t half;
      mpfr_init2 (half, 2);
      mpfr_set_ui_2exp (half, 1, mpfr_get_exp (d) - (mpfr_exp_t) prec - 1,
                        MPFR_RNDU);
      if (inex == 0)
        mpfr_set_zero (half, 1);
      adh_ball_set_fr_err (&d1, d, half);
      mpfr_clear (half);
      /* m/(2R) a^2 = pi q a^2 */
      st = _adh_strip_mfac_q (f, m, E, R);
      mpq_mul (f, f, a);
      mpq_mul (f, f, a);
      adh_ball_const_pi (&pi);
      adh_ball_mul_q (&pi, &pi, f);
      if (st == ADH_OK)
        st = adh_ball_div (P, &pi, &d1);
    }
  adh_ball_clear (&pi);
  adh_ball_clear (&d1);
  mpfr_clear (d);
  mpq_clear (f);
  return st;
}

/* x/y - 1 to three digits in buf; "" when x is empty. */
static void
change_str (char *buf, size_t size, const char *x, const mpfr_t y)
{
  mpfr_t t;
  if (x[0] == '\0')
    {
      buf[0] = '\0';
      return;
    }
  mpfr_init2 (t, 128);
  mpfr_set_str (t, x, 10, MPFR_RNDN);
  mpfr_div (t, t, y, MPFR_RNDN);
  mpfr_sub_ui (t, t, 1, MPFR_RNDN);
  mpfr_snprintf (buf, size, "%.2Re", t);
  mpfr_clear (t);
}

/* v to `digits` significant digits, as adh_ball_get_str writes them. */
static void
digits_str (char *buf, const mpfr_t v, int digits)
{
  mpfr_sprintf (buf, "%.*Re", digits - 1, v);
}

int
adh_load_strip_row (adh_load_row *row, const adh_material *m,
                    const mpq_t E, const mpq_t h, const mpq_t R,
                    const mpq_t a, const adh_load_opts *opts)
{
  mpfr_prec_t prec;
  mpfr_t P2s, t;
  adh_ball hp;
  adh_load_row beside;
  mpq_t eta;
  int st, dc = 0, ok;

  if (opts->digits < 1 || opts->digits > ADH_SOLVER_DIGITS_LIMIT
      || (opts->order != 1 && opts->order != 2) || opts->K != 0)
    return ADH_ELIMIT;
  if (!_adh_strip_positive (E, h, R, a))
    return ADH_ERANGE;
  prec = adh_target_bits_for_digits (opts->digits) + 32;
  mpfr_inits2 (prec, P2s, t, (mpfr_ptr) 0);
  adh_ball_init (&hp, prec);
  mpq_init (eta);
  mpq_div (eta, a, h);
  st = adh_solver_load (P2s, &dc, m, ADH_MODEL_STRIP, E, h, R, a,
                        opts->digits);
  row->digits_max = dc;
  if (st == ADH_OK)
    st = halfplane_ball (&hp, m, E, R, a, prec);
  if (st == ADH_OK)
    {
      adh_ball_set_q (&row->ab, a);
      /* error bound: a and eta are exact rationals */
      mpfr_set_q (t, a, MPFR_RNDN);
      digits_str (row->a, t, opts->digits);
      mpfr_set_q (t, eta, MPFR_RNDN);
      digits_str (row->eta, t, opts->digits);
      row->eta_d = mpq_get_d (eta);
      digits_str (row->P2, P2s, opts->digits);
      /* error bound: the ball's radius (rigorous); 32 guard bits make
         an undecided rounding rare, and it is reported, not retried */
      if (adh_ball_get_str (row->P2_halfplane, &hp, opts->digits) != ADH_OK)
        st = ADH_EPREC;
      mpfr_div (t, P2s, hp.mid, MPFR_RNDN);
      digits_str (row->ratio, t, opts->digits);
      row->ratio_d = mpfr_get_d (t, MPFR_RNDN);
      row->mu_a[0] = '\0';
      row->terms = 0;
      row->K = 0;
      row->method = "superposition(two discretisations)";
    }
  if (st == ADH_OK)
    {
      /* the paper's models beside, where they answer */
      adh_load_row_init (&beside, opts->digits);
      ok = adh_load_eval (&beside, m, E, h, R, a, opts) == ADH_OK;
      row->model_error[0] = row->P2_paper[0] = row->paper_change[0] = '\0';
      row->P2_order2[0] = row->order2_change[0] = '\0';
      if (ok)
        {
          snprintf (row->P2_paper, sizeof row->P2_paper, "%s", beside.P2);
          change_str (row->paper_change, sizeof row->paper_change,
                      beside.P2, P2s);
          strcpy (row->mu_a, beside.mu_a);
          if (opts->order == 2)
            {
              strcpy (row->P2_order2, beside.P2_order2);
              change_str (row->order2_change, sizeof row->order2_change,
                          beside.P2_order2, P2s);
            }
          row->terms = beside.terms;
        }
      adh_load_row_clear (&beside);
    }
  mpq_clear (eta);
  adh_ball_clear (&hp);
  mpfr_clears (P2s, t, (mpfr_ptr) 0);
  return st;
}

/* P2 of the strip at a (exact), to `digits` confirmed digits. */
static int
strip_P2 (mpfr_t P2, const adh_material *m, const mpq_t E, const mpq_t h,
          const mpq_t R, const mpq_t a, int digits)
{
  int dc;
  return adh_solver_load (P2, &dc, m, ADH_MODEL_STRIP, E, h, R, a, digits);
}

int
adh_load_strip_solve (adh_load_row *row, const adh_material *m,
                      const mpq_t E, const mpq_t h, const mpq_t R,
                      const mpq_t P, const adh_load_opts *opts)
{
  const int D = opts->digits, Ds = D + 2;
  mpfr_t a0, a1, a2, f0, f1, lnP, t;
  mpq_t qa, qlo, qhi, eta;
  char *buf = NULL;
  int st = ADH_OK, k;

  if (D < 1 || Ds > ADH_SOLVER_DIGITS_LIMIT || opts->K != 0)
    return ADH_ELIMIT;
  if (!_adh_strip_positive (E, h, R, P))
    return ADH_ERANGE;
  mpfr_inits2 (128, a0, a1, a2, f0, f1, lnP, t, (mpfr_ptr) 0);
  mpq_inits (qa, qlo, qhi, eta, (mpq_ptr) 0);
  buf = malloc (ADH_STR_SIZE (D) + 16);
  if (buf == NULL)
    {
      st = ADH_ENOMEM;
      goto out;
    }
  mpfr_set_q (lnP, P, MPFR_RNDN);
  mpfr_log (lnP, lnP, MPFR_RNDN);
  /* start from the half-plane, P = m a^2/(2 R delta_1): the strip's load
     is m a^2/(2R) G with G of order 1, so a ~ a_hp; then the secant on
     ln P2(a) - ln P, which is nearly 2 ln a plus a slow function */
  {
    adh_ball hp;
    mpq_t one;
    adh_ball_init (&hp, 128);
    mpq_init (one);
    mpq_set_ui (one, 1, 1);
    st = halfplane_ball (&hp, m, E, R, one, 128);   /* P2_hp at a = 1 */
    if (st == ADH_OK)
      {
        mpfr_set_q (a0, P, MPFR_RNDN);
        mpfr_div (a0, a0, hp.mid, MPFR_RNDN);
        mpfr_sqrt (a0, a0, MPFR_RNDN);
      }
    adh_ball_clear (&hp);
    mpq_clear (one);
  }
  for (k = 0; st == ADH_OK && k < 40; k++)
    {
      mpfr_get_q (qa, k == 0 ? a0 : a1);   /* exact: a binary fraction */
      mpq_div (eta, qa, h);
      if (mpq_cmp_ui (eta, ADH_SOLVER_ETA_LIMIT, 1) > 0)
        {
          st = ADH_ERANGE;
          break;
        }
      if ((st = strip_P2 (t, m, E, h, R, qa, Ds)) != ADH_OK)
        break;
      mpfr_log (t, t, MPFR_RNDN);
      mpfr_sub (t, t, lnP, MPFR_RNDN);
      if (k == 0)
        {
          /* the first step as if P2 went like a^2 */
          mpfr_set (f0, t, MPFR_RNDN);
          mpfr_div_2ui (t, t, 1, MPFR_RNDN);
          mpfr_neg (t, t, MPFR_RNDN);
          mpfr_exp (t, t, MPFR_RNDN);
          mpfr_mul (a1, a0, t, MPFR_RNDN);
          continue;
        }
      mpfr_set (f1, t, MPFR_RNDN);
      /* converged when the step is below the digits asked by 10^-3 */
      mpfr_sub (t, f1, f0, MPFR_RNDN);
      if (mpfr_zero_p (t))
        break;
      mpfr_sub (a2, a1, a0, MPFR_RNDN);
      mpfr_mul (a2, a2, f1, MPFR_RNDN);
      mpfr_div (a2, a2, t, MPFR_RNDN);
      mpfr_sub (a2, a1, a2, MPFR_RNDN);
      mpfr_set (a0, a1, MPFR_RNDN);
      mpfr_set (f0, f1, MPFR_RNDN);
      mpfr_sub (t, a2, a1, MPFR_RNDN);
      mpfr_div (t, t, a1, MPFR_RNDN);
      mpfr_set (a1, a2, MPFR_RNDN);
      mpfr_abs (t, t, MPFR_RNDN);
      if (mpfr_cmp_ui_2exp (t, 1, (mpfr_exp_t) (-(D + 3) * 3.33)) < 0)
        break;
      if (k == 39)
        st = ADH_EPREC;
    }
  if (st != ADH_OK)
    goto out;
  /* a to D digits, and the proof by bracket: P2 at a -+ half a unit of
     its last digit must lie on either side of P, each to the solver's
     confirmed D + 2 digits (the difference of the two is about 2 10^-D
     relative, far above those digits' uncertainty) */
  mpfr_sprintf (buf, "%.*Re", D - 1, a1);
  {
    /* a_D exactly, and half a unit of its last digit, 5 10^(e - D) */
    char half[40];
    long e = strtol (strchr (buf, 'e') + 1, NULL, 10);
    snprintf (half, sizeof half, "5e%ld", e - D);
    if (adh_parse_rational (qa, buf) != ADH_OK
        || adh_parse_rational (qlo, half) != ADH_OK)
      {
        st = ADH_EPREC;
        goto out;
      }
    mpq_add (qhi, qa, qlo);
    mpq_sub (qlo, qa, qlo);
  }
  if (mpq_sgn (qlo) <= 0)
    {
      st = ADH_ERANGE;
      goto out;
    }
  if ((st = strip_P2 (t, m, E, h, R, qlo, Ds)) != ADH_OK)
    goto out;
  if (mpfr_cmp_q (t, P) >= 0)
    st = ADH_EPREC;
  if (st == ADH_OK && (st = strip_P2 (t, m, E, h, R, qhi, Ds)) == ADH_OK
      && mpfr_cmp_q (t, P) <= 0)
    st = ADH_EPREC;
  if (st == ADH_OK)
    st = adh_load_strip_row (row, m, E, h, R, qa, opts);
  if (st == ADH_OK)
    strcpy (row->a, buf);
out:
  free (buf);
  mpfr_clears (a0, a1, a2, f0, f1, lnP, t, (mpfr_ptr) 0);
  mpq_clears (qa, qlo, qhi, eta, (mpq_ptr) 0);
  return st;
}
