/* load.c -- adhcoef load: the load P_2(a) of a parabolic punch on a
   thick strip, from (2.17) and the series (2.19), verified (src/load.c,
   src/strip.c), or its inverse a(P). */
#define _POSIX_C_SOURCE 200809L
#include <getopt.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "cli.h"
#include "adhcoef_strip.h"

#define LOAD_DIGITS_LIMIT 1000
#define LOAD_COUNT_LIMIT 100000L
/* COUNT x D: memory (11 strings of D digits a row, held until the whole
   table is verified) and time (about 20 s for 100 rows of 1000 digits,
   the cost growing like D^2): 2e6 bounds both to minutes and tens of MB
   and keeps the default 16 digits up to COUNT = 100000. */
#define LOAD_COST_LIMIT 2000000.0
#define NCOL 11

static const char *col_name[NCOL] = {
  "a", "eta", "mu_a", "P2", "P2_halfplane", "ratio", "terms", "model_error",
  "punch_deviation", "P2_order2", "order2_change"
};

typedef struct
{
  cli_strip s;
  const char *a, *load, *plot, *out;
  int digits, format;
  long count, order;
  mpq_t qP, a0, a1;
  int col[NCOL], ncol;     /* the columns printed */
} load_args;

typedef struct
{
  char *s[NCOL];
  double eta, ratio;
  double model_rel;   /* model_error/P2 = |b_2| eta^2 */
} load_row;

static void
load_usage (FILE *fp)
{
  fprintf (fp,
    "Usage: adhcoef load (--nu X [--plane-stress] | --kappa K) --E E --h H --R R\n"
    "                    (--a A | --a A0:A1:COUNT | --load P) [--digits D]\n"
    "                    [--closed-form K] [--order 1|2] [--format csv|json]\n"
    "                    [--plot FILE.svg] [-o FILE]\n"
    "\n"
    "The load per unit length P_2 needed for a contact half-width a of a rigid\n"
    "parabolic punch (radius R) pressed with adhesion into a strip of thickness\n"
    "h bonded to a rigid base: (2.17) of the paper with psi from the series\n"
    "(2.19) in mu = chi c_12/h.  P_2 = (m a^2/(2R)) G(mu a), m = pi E/(2(1-nu^2))\n"
    "(plane strain; pi E/2 in plane stress).  Units: E any pressure unit; h, R,\n"
    "a one length unit; P_2 in E times length.\n"
    "\n"
    "Columns: a, eta = a/h, mu_a = mu a, P2, P2_halfplane = m a^2/(2 R delta_1)\n"
    "(the limit h -> oo), ratio = P2/P2_halfplane, terms (of the series summed),\n"
    "model_error = |b_2| eta^2 P2, an estimate of the O(eta^2) term that the\n"
    "kernel expansion (1.2) drops: P2 is the model's load to the digits printed,\n"
    "and the model is this far from the strip.  With --closed-form also\n"
    "punch_deviation = |r_K| |mu a|^(K-1), the largest relative difference of\n"
    "the slope of the modified punch (2.27) from the parabola's over the contact.\n"
    "With --order 2 also P2_order2, the load of the O(eta^2) model that keeps\n"
    "b_1, b_2 of the kernels (docs/math.md; verified like P2, its series in a\n"
    "bounded the same way), and order2_change = P2_order2/P2 - 1 (4 digits,\n"
    "resolved by the balls): how much the term the paper drops moves the load.\n"
    "\n"
    "Verification: every printed digit is correctly rounded from a ball that\n"
    "holds the terms of the series rigorously, chi c_12 to its quadrature\n"
    "estimate times 2^%d (as in 'adhcoef constants'), and the tail of the\n"
    "series by a bound that assumes |t_n| <= C (%.2f/rho)^n beyond the terms\n"
    "computed, rho the radius of convergence in |mu| a (docs/convergence.md).\n"
    "Refused: a/h >= 1 (the thick-strip model (1.3) does not apply), and\n"
    "|mu| a >= rho/%.2f (the series diverges or converges too slowly to be\n"
    "bounded): use --closed-form K there.  A warning is printed when\n"
    "model_error exceeds 1%% of P2.\n"
    "\n"
    CLI_STRIP_USAGE
    "  --a A             one half-width, or COUNT >= 2 equally spaced values\n"
    "                    from A0 to A1 > A0 (COUNT <= %ld, COUNT D <= 2e6)\n"
    "  --load P          solve P_2(a) = P > 0 for a (verified likewise)\n"
    "  --order N         1 (default): the paper's model (1.4); 2: add the\n"
    "                    O((a/h)^2) model's columns (not with --load or\n"
    "                    --closed-form)\n"
    "  --digits D        1 <= D <= %d (default 16)\n"
    "  --format F        csv (default) or json\n"
    "  --plot FILE.svg   draw P2/P2_halfplane against a/h\n"
    "  -o FILE           write FILE atomically instead of standard output\n",
    ADH_CONST_SAFETY_BITS, ADH_RADIUS_MARGIN, ADH_RADIUS_MARGIN,
    LOAD_COUNT_LIMIT, LOAD_DIGITS_LIMIT);
}

/* --a A or --a A0:A1:COUNT. */
static int
parse_a (load_args *g)
{
  const char *c1 = strchr (g->a, ':'), *c2;
  char *buf;
  int st;

  if (c1 == NULL)
    {
      g->count = 1;
      st = cli_parse_positive (g->a0, "--a", g->a);
      mpq_set (g->a1, g->a0);
      return st;
    }
  c2 = strchr (c1 + 1, ':');
  if (c2 == NULL || strchr (c2 + 1, ':'))
    {
      cli_error ("--a: '%s' is neither A nor A0:A1:COUNT", cli_echo (g->a));
      return CLI_USAGE;
    }
  buf = strdup (g->a);
  if (buf == NULL)
    return CLI_RUNTIME;
  buf[c1 - g->a] = buf[c2 - g->a] = '\0';
  st = cli_parse_positive (g->a0, "--a (A0)", buf);
  if (st == CLI_OK)
    st = cli_parse_positive (g->a1, "--a (A1)", buf + (c1 - g->a) + 1);
  if (st == CLI_OK)
    st = cli_parse_long (&g->count, "--a (COUNT)", buf + (c2 - g->a) + 1, 2,
                         LOAD_COUNT_LIMIT);
  if (st == CLI_OK && mpq_cmp (g->a1, g->a0) <= 0)
    {
      cli_error ("--a: the range '%s' runs backwards or is empty (A1 must "
                 "exceed A0)", cli_echo (g->a));
      st = CLI_USAGE;
    }
  free (buf);
  return st;
}

/* a_i = A0 + i (A1 - A0)/(COUNT - 1), exactly. */
static void
a_value (mpq_t a, const load_args *g, long i)
{
  mpq_t t;
  if (g->count == 1)
    {
      mpq_set (a, g->a0);
      return;
    }
  mpq_init (t);
  mpq_sub (t, g->a1, g->a0);
  mpq_set_si (a, i, g->count - 1);
  mpq_mul (t, t, a);
  mpq_add (a, g->a0, t);
  mpq_clear (t);
}

/* A ball to a string of the chosen digits; ADH_EROUND if undecided. */
static int
ball_str (char *buf, const adh_ball *b, int digits, mpfr_prec_t prec)
{
  adh_ball t;
  int st;
  mpfr_init2 (t.mid, prec);
  adh_ball_set (&t, b);
  st = adh_ball_get_str (buf, &t, digits);
  mpfr_clear (t.mid);
  return st;
}

static void
rows_free (load_row *rows, long n)
{
  for (long i = 0; i < n; i++)
    for (int j = 0; j < NCOL; j++)
      free (rows[i].s[j]);
  free (rows);
}

/* Format one computed point; ADH_EROUND if a value is undecided. */
static int
format_row (load_row *r, const adh_strip_point *pt, const adh_strip *st,
            const load_args *g)
{
  const adh_ball *b[6] = { &pt->a, &pt->eta, &pt->x, &pt->P2, &pt->P2_hp,
                            &pt->ratio };
  int s = ADH_OK;
  for (int j = 0; j < 6 && s == ADH_OK; j++)
    s = ball_str (r->s[j], b[j], g->digits, st->prec);
  if (s != ADH_OK)
    return s;
  sprintf (r->s[6], "%ld", pt->terms);
  {
    /* |b_2| eta^2 P2 and P2_order2/P2 - 1 in MPFR: a load near 1e-600
       must not print 0 or nan */
    mpfr_t t, u;
    mpfr_inits2 (64, t, u, (mpfr_ptr) 0);
    mpfr_sqr (t, pt->eta.mid, MPFR_RNDN);
    mpfr_mul (t, t, pt->P2.mid, MPFR_RNDN);
    mpfr_mul (t, t, st->b2x.mid, MPFR_RNDN);
    mpfr_abs (t, t, MPFR_RNDN);
    mpfr_sprintf (r->s[7], "%.2Re", t);
    mpfr_clears (t, u, (mpfr_ptr) 0);
  }
  if (g->order == 2)
    {
      /* P2_order2/P2 - 1 from the balls, to 4 digits; refine (Ziv) while
         the balls cannot resolve it (a/h tiny) */
      adh_ball d;
      int rs;
      adh_ball_init (&d, st->prec);
      adh_ball_sub (&d, &pt->P2_o2, &pt->P2);
      rs = adh_ball_div (&d, &d, &pt->P2);
      if (rs == ADH_OK && d.rad != 0)
        {
          /* resolved: radius below 1e-5 of the value */
          mpfr_t t, r;
          mpfr_inits2 (64, t, r, (mpfr_ptr) 0);
          mpfr_abs (t, d.mid, MPFR_RNDD);
          mpfr_mul_d (t, t, 1e-5, MPFR_RNDD);
          adh_ball_get_rad (r, &d);
          if (mpfr_cmp (r, t) > 0)
            rs = ADH_EROUND;
          mpfr_clears (t, r, (mpfr_ptr) 0);
        }
      if (rs == ADH_OK)
        mpfr_sprintf (r->s[10], "%.3Re", d.mid);
      adh_ball_clear (&d);
      if (rs != ADH_OK)
        return ADH_EROUND;
    }
  if (g->s.K > 0)
    {
      /* |r_K| |mu a|^(K-1) */
      adh_ball rk;
      mpfr_t t;
      adh_ball_init (&rk, 64);
      mpfr_init2 (t, 64);
      adh_load_series_rK (&rk, st->ser);
      mpfr_abs (t, pt->x.mid, MPFR_RNDN);
      mpfr_pow_ui (t, t, (unsigned long) g->s.K - 1, MPFR_RNDN);
      mpfr_mul (t, t, rk.mid, MPFR_RNDN);
      mpfr_abs (t, t, MPFR_RNDN);
      mpfr_sprintf (r->s[8], "%.2Re", t);
      mpfr_clear (t);
      adh_ball_clear (&rk);
    }
  else
    r->s[8][0] = '\0';
  if (g->order == 2)
    {
      if ((s = ball_str (r->s[9], &pt->P2_o2, g->digits, st->prec)) != ADH_OK)
        return s;
    }
  r->eta = mpfr_get_d (pt->eta.mid, MPFR_RNDN);
  r->model_rel = fabs (st->b2) * r->eta * r->eta;
  r->ratio = mpfr_get_d (pt->ratio.mid, MPFR_RNDN);
  return ADH_OK;
}

static int
refuse_point (int s, const adh_strip *st, const char *what, const char *val)
{
  if (s == ADH_ERANGE)
    cli_error ("%s = %s: |mu| a reaches rho/%.2f = %.3g, where rho = %.4g is "
               "the radius of convergence of the series (2.19) in |mu| a for "
               "this material (docs/convergence.md); use a thicker strip, a "
               "smaller load or --closed-form K", what, val, ADH_RADIUS_MARGIN,
               st->rho / ADH_RADIUS_MARGIN, st->rho);
  else if (s == ADH_ELIMIT)
    cli_error ("%s = %s: the series needs more than %ld terms so close to its "
               "radius (rho = %.4g in |mu| a); use --closed-form K", what, val,
               ADH_LOAD_TERMS_LIMIT, st->rho);
  else
    return cli_report_status (s, -1, "the load");
  return CLI_RUNTIME;
}

/* All rows at `bits`; ADH_EROUND to retry with more, CLI_* codes
   (negated) for a refusal already reported. */
static int
compute (load_row *rows, long *nrows, const load_args *g, mpfr_prec_t bits)
{
  adh_strip st;
  adh_strip_point pt;
  mpq_t a;
  int s;
  char val[64];

  s = adh_strip_init (&st, &g->s.m, g->s.qE, g->s.qh, g->s.qR, bits, g->s.K);
  if (s != ADH_OK)
    {
      adh_strip_clear (&st);
      cli_report_status (s, -1, "chi c_12");
      return -CLI_RUNTIME;
    }
  adh_strip_point_init (&pt, st.prec);
  st.order = (int) g->order;
  mpq_init (a);
  if (g->load)
    {
      *nrows = 1;
      s = adh_strip_solve (&pt, &st, g->qP);
      if (s == ADH_OK)
        s = format_row (&rows[0], &pt, &st, g);
      if (s != ADH_OK && s != ADH_EROUND)
        s = -refuse_point (s, &st, "--load", g->load);
    }
  else
    {
      a_value (a, g, g->count - 1);
      s = adh_strip_prepare (&st, a);
      *nrows = g->count;
      for (long i = 0; i < g->count && s == ADH_OK; i++)
        {
          a_value (a, g, i);
          adh_ball_set_q (&pt.a, a);
          s = adh_strip_load (&pt, &st, a, ADH_LOAD_FORM_217);
          if (s == ADH_OK)
            s = format_row (&rows[i], &pt, &st, g);
        }
      if (s != ADH_OK && s != ADH_EROUND)
        {
          mpfr_t t;
          mpfr_init2 (t, 64);
          mpfr_set_q (t, a, MPFR_RNDN);
          mpfr_sprintf (val, "%.6Rg", t);
          mpfr_clear (t);
          s = -refuse_point (s, &st, "a", val);
        }
    }
  mpq_clear (a);
  adh_strip_point_clear (&pt);
  adh_strip_clear (&st);
  return s;
}

static void
write_csv (FILE *fp, const load_row *rows, long n, const load_args *g)
{
  for (int j = 0; j < g->ncol; j++)
    fprintf (fp, "%s%s", j ? "," : "", col_name[g->col[j]]);
  fputc ('\n', fp);
  for (long i = 0; i < n; i++)
    for (int j = 0; j < g->ncol; j++)
      fprintf (fp, "%s%s", rows[i].s[g->col[j]], j + 1 < g->ncol ? "," : "\n");
}

static void
write_json (FILE *fp, const load_row *rows, long n, const load_args *g)
{
  fputs ("{\n  \"material\": \"", fp);
  cli_material_describe (fp, &g->s.m);
  fprintf (fp, "\",\n  \"E\": \"%s\", \"h\": \"%s\", \"R\": \"%s\",\n"
           "  \"digits\": %d,\n  \"rows\": [\n", g->s.E, g->s.h, g->s.R,
           g->digits);
  for (long i = 0; i < n; i++)
    {
      fputs ("    {", fp);
      for (int j = 0; j < g->ncol; j++)
        fprintf (fp, "%s\"%s\": %s", j ? ", " : "", col_name[g->col[j]],
                 rows[i].s[g->col[j]]);
      fprintf (fp, "}%s\n", i + 1 < n ? "," : "");
    }
  fputs ("  ]\n}\n", fp);
}

/* The plot's curve (x, y malloc'd, freed by the caller). */
static int
plot_data (cli_plot *p, const load_row *rows, long n)
{
  double *x = malloc ((size_t) n * sizeof *x), *y = malloc ((size_t) n * sizeof *y);
  cli_plot q = { "P2 / P2_halfplane against a/h", "a/h", "P2 / P2_halfplane",
                 1, { "load ratio" }, n, x, { y } };
  *p = q;
  if (x == NULL || y == NULL)
    {
      cli_error ("out of memory");
      return CLI_RUNTIME;
    }
  for (long i = 0; i < n; i++)
    x[i] = rows[i].eta, y[i] = rows[i].ratio;
  return CLI_OK;
}

/* The checks of the inputs that need no computation. */
static int
validate (load_args *g)
{
  int st;

  if ((st = cli_strip_resolve (&g->s, "load")) != CLI_OK)
    return st;
  if ((g->a != NULL) == (g->load != NULL))
    {
      cli_error ("load: give exactly one of --a and --load");
      return CLI_USAGE;
    }
  if (g->load && (st = cli_parse_positive (g->qP, "--load", g->load)) != CLI_OK)
    return st;
  if (g->a && (st = parse_a (g)) != CLI_OK)
    return st;
  if (g->a && (double) g->count * g->digits > LOAD_COST_LIMIT)
    {
      cli_error ("load: --a with %ld points and --digits %d is beyond the "
                 "cost limit (COUNT D <= 2e6)", g->count, g->digits);
      return CLI_USAGE;
    }
  if (g->order == 2 && (g->s.K > 0 || g->load))
    {
      cli_error ("--order 2: not with %s (the O((a/h)^2) model is solved for "
                 "the parabola, a given)", g->s.K > 0 ? "--closed-form" : "--load");
      return CLI_USAGE;
    }
  g->ncol = 0;
  for (int j = 0; j < 8; j++)
    g->col[g->ncol++] = j;
  if (g->s.K > 0)
    g->col[g->ncol++] = 8;
  if (g->order == 2)
    g->col[g->ncol++] = 9, g->col[g->ncol++] = 10;
  if (cli_same_output (g->out, g->plot))
    {
      cli_error ("load: -o and --plot name the same file");
      return CLI_USAGE;
    }
  if (g->a)
    return cli_strip_check_eta (&g->s, g->a1, g->count > 1 ? "--a (A1)" : "--a");
  return CLI_OK;
}

static int
run (load_args *g)
{
  load_row *rows;
  long n = g->load ? 1 : g->count, nrows = 0;
  mpfr_prec_t bits = adh_target_bits_for_digits (g->digits) + 8;
  int st = ADH_EROUND;
  cli_out o, op;
  cli_plot pl;

  rows = calloc ((size_t) n, sizeof *rows);
  if (rows == NULL)
    {
      cli_error ("out of memory");
      return CLI_RUNTIME;
    }
  for (long i = 0; i < n; i++)
    for (int j = 0; j < NCOL; j++)
      if ((rows[i].s[j] = malloc (ADH_STR_SIZE (g->digits))) == NULL)
        {
          rows_free (rows, n);
          cli_error ("out of memory");
          return CLI_RUNTIME;
        }
  /* Ziv: double the precision until every value is decided */
  for (int attempt = 0; attempt < 4 && st == ADH_EROUND; attempt++, bits *= 2)
    st = compute (rows, &nrows, g, bits);
  if (st < 0)
    {
      rows_free (rows, n);
      return -st;
    }
  if (st != ADH_OK)
    {
      rows_free (rows, n);
      return cli_report_status (st == ADH_EROUND ? ADH_EPREC : st, -1,
                                "the load");
    }
  if (g->load)
    {
      /* the solved a must be in the model's range too */
      if (rows[0].eta >= 1)
        {
          cli_error ("--load: a/h = %.4g >= 1: the thick-strip model (1.3) "
                     "does not apply", rows[0].eta);
          rows_free (rows, n);
          return CLI_RUNTIME;
        }
    }
  /* the table and the plot are committed together, or neither */
  st = plot_data (&pl, rows, nrows);
  if (st == CLI_OK && (st = cli_out_open (&o, g->out)) == CLI_OK
      && g->plot && (st = cli_out_open (&op, g->plot)) != CLI_OK)
    cli_out_abort (&o);
  if (st == CLI_OK)
    {
      if (g->format == CLI_FMT_JSON)
        write_json (o.fp, rows, nrows, g);
      else
        write_csv (o.fp, rows, nrows, g);
      if (g->plot)
        cli_plot_emit (&pl, op.fp);
      st = cli_out_commit2 (&o, g->plot ? &op : NULL);
    }
  free ((void *) pl.x);
  free ((void *) pl.y[0]);
  /* after the output: a failure says one thing, not a warning too */
  for (long i = 0; st == CLI_OK && i < nrows; i++)
    if (rows[i].model_rel > 0.01)
      {
        cli_error ("warning: at a/h = %.4g the O((a/h)^2) term that (1.2) "
                   "drops is %.2g%% of the load (column model_error)",
                   rows[i].eta, 100 * rows[i].model_rel);
        break;
      }
  rows_free (rows, n);
  return st;
}

int
cli_load (int argc, char **argv)
{
  static const struct option opts[] = {
    CLI_STRIP_OPTIONS,
    {"a", required_argument, NULL, 'a'},
    {"load", required_argument, NULL, 'P'},
    {"digits", required_argument, NULL, 'd'},
    {"order", required_argument, NULL, 'O'},
    {"format", required_argument, NULL, 'f'},
    {"plot", required_argument, NULL, 'p'},
    {"help", no_argument, NULL, '?' + 256},
    {NULL, 0, NULL, 0}
  };
  cli_once once;
  load_args g;
  long digits = 16;
  int ch, st = CLI_OK;

  memset (&g, 0, sizeof g);
  g.format = CLI_FMT_CSV;
  g.order = 1;
  cli_strip_init (&g.s);
  mpq_inits (g.qP, g.a0, g.a1, (mpq_ptr) 0);
  optind = 1;
  cli_once_init (&once, "load", opts, NULL);
  opterr = 0;
  while (st == CLI_OK
         && (ch = cli_getopt (&once, argc, argv, ":o:")) != -1)
    {
      if (cli_strip_option (&g.s, ch, optarg, &st))
        continue;
      switch (ch)
        {
        case 'a': g.a = optarg; break;
        case 'P': g.load = optarg; break;
        case 'o': g.out = optarg; break;
        case 'p': g.plot = optarg; break;
        case 'd':
          st = cli_parse_long (&digits, "--digits", optarg, 1, LOAD_DIGITS_LIMIT);
          break;
        case 'O':
          st = cli_parse_long (&g.order, "--order", optarg, 1, 2);
          break;
        case 'f':
          st = cli_parse_format_table (&g.format, optarg, "load");
          break;
        case '?' + 256:
          load_usage (stdout);
          goto out;
        default:
          st = cli_option_error ("load", ch, argv);
        }
    }
  if (st == CLI_OK)
    st = cli_no_operands ("load", argc, argv);
  g.digits = (int) digits;
  if (st == CLI_OK)
    st = validate (&g);
  if (st == CLI_OK)
    st = run (&g);
out:
  mpq_clears (g.qP, g.a0, g.a1, (mpq_ptr) 0);
  cli_strip_clear (&g.s);
  return st;
}
