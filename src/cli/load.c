/* load.c -- adhcoef load: the load P_2(a) of a parabolic punch on a
   thick strip, or its inverse a(P).  Parsing and formatting only: the
   rows, their verification and the model error come from the library
   (adh_load_table, adh_load_solve in src/strip/row.c). */
#define _POSIX_C_SOURCE 200809L
#include <getopt.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "cli.h"
#include "adhcoef_strip.h"

#define LOAD_COUNT_LIMIT 100000L
/* COUNT x D: memory (a dozen strings of D digits a row, held until the
   whole table is verified) and time (about 20 s for 100 rows of 1000
   digits, the cost growing like D^2): 2e6 bounds both to minutes and tens
   of MB and keeps the default 16 digits up to COUNT = 100000. */
#define LOAD_COST_LIMIT 2000000.0
#define NCOL ADH_LOAD_NCOLUMNS

typedef struct
{
  cli_strip s;
  const char *a, *load, *plot, *out;
  int digits, format;
  long count, order;
  int strip;               /* --model strip */
  mpq_t qP, a0, a1;
  int col[NCOL], ncol;     /* the columns printed */
} load_args;

static void
load_usage (FILE *fp)
{
  fprintf (fp,
    "Usage: adhcoef load (--nu X [--plane-stress] | --kappa K) --E E --h H --R R\n"
    "                    (--a A | --a A0:A1:COUNT | --load P) [--digits D]\n"
    "                    [--closed-form K] [--order 1|2]\n"
    "                    [--model paper|order2|strip] [--format csv|json]\n"
    "                    [--plot FILE.svg] [-o FILE]\n"
    "\n"
    "The load per unit length P_2 needed for a contact half-width a of a rigid\n"
    "parabolic punch (radius R) pressed with adhesion into a strip of thickness\n"
    "h bonded to a rigid base: (2.17) of the paper, the model (1.4), with psi\n"
    "from the series (2.19) in mu = chi c_12/h.  P_2 = (m a^2/(2R)) G(mu a),\n"
    "m = pi E/(2(1-nu^2)) (plane strain; pi E/2 in plane stress).  Units: E any\n"
    "pressure unit; h, R, a one length unit; P_2 in E times length.\n"
    "\n"
    "Columns: a, eta = a/h, mu_a = mu a, P2 (the model (1.4)), P2_halfplane =\n"
    "m a^2/(2 R delta_1) (the limit h -> oo), ratio = P2/P2_halfplane, terms\n"
    "(of the series summed), model_error = |b_2| eta^2 P2, an estimate of the\n"
    "O(eta^2) term that the kernel expansion (1.2) drops, K (the closed form's\n"
    "K) and method (the routes behind the digits).  With --closed-form also\n"
    "punch_deviation = |r_K| |mu a|^(K-1), the largest relative difference of\n"
    "the slope of the modified punch (2.27) from the parabola's.  With\n"
    "--order 2 also P2_order2, the load of the O(eta^2) model that keeps b_1,\n"
    "b_2 of the kernels (docs/math.md), and order2_change = P2_order2/P2 - 1\n"
    "(4 digits): how much the term the paper drops moves the load.\n"
    "\n"
    "Verification (docs/convergence.md): every printed digit of P2 and ratio is\n"
    "the correct rounding of two balls that agree: the series summed to where\n"
    "its terms have fallen below the target (at most to its smallest term),\n"
    "and the closed form (2.22) with K chosen from its deviation (method\n"
    "series+closed_form); both hold the terms rigorously and chi c_12 to its\n"
    "quadrature estimate times 2^%d, and each its truncation by an argued\n"
    "estimate.  P2_order2: its series in a, cut the same way, and summed to\n"
    "at least a quarter more terms.  --closed-form K gives the modified punch's\n"
    "own load.  Refused: a/h >= 1 (the thick-strip model (1.3) does not\n"
    "apply), and more digits than the series fixes at that a/h (the message\n"
    "says how many it fixes).  A whole --a range is computed before anything\n"
    "is printed: a row that fails fails the command, with no output.  A\n"
    "warning is printed when model_error is not below the strip correction\n"
    "|P2 - P2_halfplane|: the digits are (1.4)'s, but (1.4) does not resolve\n"
    "the thickness effect there (try --order 2).\n"
    "\n"
    CLI_STRIP_USAGE
    "  --a A             one half-width, or COUNT >= 2 equally spaced values\n"
    "                    from A0 to A1 > A0 (COUNT <= %ld, COUNT D <= 2e6)\n"
    "  --load P          solve P_2(a) = P > 0 for a (with --order 2:\n"
    "                    P2_order2(a) = P), verified likewise\n"
    "  --model M         paper (default): the model (1.4); order2: as --order 2;\n"
    "                    strip: the strip itself, the exact kernels of (1.1)\n"
    "                    solved with no series by incremental superposition\n"
    "                    (a/h <= %d, digits <= %d: those two discretisations\n"
    "                    agree on), with columns a, eta, P2 (the strip's),\n"
    "                    P2_halfplane, ratio, P2_paper (the load of (1.4), empty\n"
    "                    where it does not answer) and paper_change =\n"
    "                    P2_paper/P2 - 1, the paper's error measured; with\n"
    "                    --order 2 also P2_order2 and order2_change against\n"
    "                    the strip (not with --closed-form; with --load, a is\n"
    "                    found by the secant method and shown by a bracket of\n"
    "                    two loads, to at most 15 digits)\n"
    "  --order N         1 (default): the paper's model (1.4); 2: add the\n"
    "                    O((a/h)^2) model's columns (not with --closed-form)\n"
    "  --digits D        1 <= D <= %d (default 16)\n"
    "  --format F        csv (default) or json (numbers as strings)\n"
    "  --plot FILE.svg   draw P2/P2_halfplane against a/h\n"
    "  -o FILE           write FILE atomically instead of standard output\n",
    ADH_CONST_SAFETY_BITS, LOAD_COUNT_LIMIT, ADH_SOLVER_ETA_LIMIT,
    ADH_SOLVER_DIGITS_LIMIT, ADH_LOAD_DIGITS_LIMIT);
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

/* The value of column j of a row. */
static const char *
cell (char *buf, const adh_load_row *r, int j)
{
  return adh_load_row_get (r, adh_load_column_name (j), buf);
}

static void
write_csv (FILE *fp, const adh_load_row *rows, long n, const load_args *g)
{
  char buf[ADH_LOAD_CELL_SIZE];
  for (int j = 0; j < g->ncol; j++)
    fprintf (fp, "%s%s", j ? "," : "", adh_load_column_name (g->col[j]));
  fputc ('\n', fp);
  for (long i = 0; i < n; i++)
    for (int j = 0; j < g->ncol; j++)
      {
        const char *v = cell (buf, &rows[i], g->col[j]);
        /* the method holds no comma but may hold a space */
        fprintf (fp, "%s%s", v, j + 1 < g->ncol ? "," : "\n");
      }
}

static void
write_json (FILE *fp, const adh_load_row *rows, long n, const load_args *g)
{
  char buf[ADH_LOAD_CELL_SIZE];
  fputs ("{\n  \"material\": \"", fp);
  cli_material_describe (fp, &g->s.m);
  fprintf (fp, "\",\n  \"E\": \"%s\", \"h\": \"%s\", \"R\": \"%s\",\n"
           "  \"digits\": %d,\n", g->s.E, g->s.h, g->s.R, g->digits);
  fprintf (fp, "  \"model\": {\"P2\": \"%s\"%s%s},\n",
           g->strip ? "strip (1.1)" : "(1.4)",
           g->strip ? ", \"P2_paper\": \"(1.4)\"" : "",
           g->order == 2 ? ", \"P2_order2\": \"O((a/h)^2)\"" : "");
  fprintf (fp, "  \"method\": \"%s\",\n  \"rows\": [\n",
           n > 0 ? rows[0].method : "");
  for (long i = 0; i < n; i++)
    {
      fputs ("    {", fp);
      for (int j = 0; j < g->ncol; j++)
        {
          int c = g->col[j];
          const char *v = cell (buf, &rows[i], c);
          /* counts as JSON numbers (as `values` writes n), values as strings */
          if (c == 6 || c == 11)
            fprintf (fp, "%s\"%s\": %s", j ? ", " : "", adh_load_column_name (c), v);
          else
            fprintf (fp, "%s\"%s\": \"%s\"", j ? ", " : "", adh_load_column_name (c), v);
        }
      fprintf (fp, "}%s\n", i + 1 < n ? "," : "");
    }
  fputs ("  ]\n}\n", fp);
}

/* The plot's curve (x, y malloc'd, freed by the caller). */
static int
plot_data (cli_plot *p, const adh_load_row *rows, long n)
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
    x[i] = rows[i].eta_d, y[i] = rows[i].ratio_d;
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
  if (cli_same_output (g->out, g->plot))
    {
      cli_error ("load: -o and --plot name the same file");
      return CLI_USAGE;
    }
  if (g->strip && g->digits > ADH_SOLVER_DIGITS_LIMIT)
    {
      cli_error ("load: --model strip confirms at most %d digits (its "
                 "solver works in long double); use --digits %d or fewer",
                 ADH_SOLVER_DIGITS_LIMIT, ADH_SOLVER_DIGITS_LIMIT);
      return CLI_USAGE;
    }
  if (g->strip && g->s.K > 0)
    {
      cli_error ("load: --model strip: not with --closed-form (the strip is "
                 "solved for the parabola)");
      return CLI_USAGE;
    }
  if (g->strip && g->load && g->digits > ADH_SOLVER_DIGITS_LIMIT - 2)
    {
      cli_error ("load: --model strip --load: a is shown to at most %d "
                 "digits (the solver's %d, less two for the bracket); use "
                 "--digits %d or fewer", ADH_SOLVER_DIGITS_LIMIT - 2,
                 ADH_SOLVER_DIGITS_LIMIT, ADH_SOLVER_DIGITS_LIMIT - 2);
      return CLI_USAGE;
    }
  if (g->order == 2 && g->s.K > 0)
    {
      cli_error ("--order 2: not with --closed-form (the O((a/h)^2) model is "
                 "solved for the parabola)");
      return CLI_USAGE;
    }
  g->ncol = 0;
  if (g->strip)
    {
      static const int strip_cols[] = { 0, 1, 3, 4, 5, 13, 14 };
      for (int j = 0; j < 7; j++)
        g->col[g->ncol++] = strip_cols[j];
    }
  else
    for (int j = 0; j < 8; j++)
      g->col[g->ncol++] = j;
  if (g->s.K > 0)
    g->col[g->ncol++] = 8;
  if (g->order == 2)
    g->col[g->ncol++] = 9, g->col[g->ncol++] = 10;
  if (!g->strip)
    g->col[g->ncol++] = 11;
  g->col[g->ncol++] = 12;
  if (g->a)
    return cli_strip_check_eta (&g->s, g->a1, g->count > 1 ? "--a (A1)" : "--a",
                                g->strip);
  return CLI_OK;
}

/* The message of a failed computation at a (NULL: the inverse). */
static int
refuse (int s, const adh_load_row *r, const load_args *g, const mpq_t a)
{
  char what[80];
  if (a)
    {
      mpfr_t t, e;
      mpfr_inits2 (64, t, e, (mpfr_ptr) 0);
      mpfr_set_q (t, a, MPFR_RNDN);
      mpfr_set_q (e, a, MPFR_RNDN);
      mpfr_div_q (e, e, g->s.qh, MPFR_RNDN);
      mpfr_snprintf (what, sizeof what, "a = %.6Rg (a/h = %.4Rg)", t, e);
      mpfr_clears (t, e, (mpfr_ptr) 0);
    }
  else
    snprintf (what, sizeof what, "--load %.40s", g->load);
  if (g->strip && (s == ADH_EPREC || s == ADH_ELIMIT || s == ADH_ERANGE))
    {
      if (s == ADH_ERANGE && !a)
        cli_error ("%s: the a this load needs is beyond a/h = %d, the strip "
                   "solver's reach; use a smaller load or a thicker strip",
                   what, ADH_SOLVER_ETA_LIMIT);
      else if (!a)
        cli_error ("%s: the solver's discretisations do not fix a to %d "
                   "digits here; use fewer digits", what, g->digits);
      else
        cli_error ("%s: two discretisations of the strip agree on %d digits "
                   "only, not %d; use --digits %d or fewer", what,
                   r->digits_max, g->digits, r->digits_max);
      return CLI_RUNTIME;
    }
  if (s == ADH_ELIMIT && r->digits_max > 0)
    cli_error ("%s: %s fix only %d digits of the load of %s here (their "
               "terms are smallest there); use --digits %d or fewer, or a "
               "thicker strip", what, r->limit_order == 2
               ? "the series in a of the O((a/h)^2) model and its longer sum"
               : "the series (2.19) and the closed form (2.22)",
               r->digits_max, r->limit_order == 2 ? "the O((a/h)^2) model"
               : "(1.4)", r->digits_max);
  else if (s == ADH_ELIMIT && !a)
    cli_error ("%s: the a this load needs is beyond where the series fixes "
               "the load of %s (the thick-strip model needs a/h < 1); use a "
               "smaller load or a thicker strip", what,
               r->limit_order == 2 ? "the O((a/h)^2) model" : "(1.4)");
  else if (s == ADH_ELIMIT)
    cli_error ("%s: the series of %s does not fix the load here, not even "
               "to 1 digit (its terms turn up before they fall far enough); "
               "use a thicker strip", what,
               r->limit_order == 2 ? "the O((a/h)^2) model" : "(1.4)");
  else if (s == ADH_ERANGE && !a)
    cli_error ("%s: no unique a with a/h < 1 was found for this load (the "
               "thick-strip model (1.3) needs a/h < 1); use a smaller load "
               "or a thicker strip", what);
  else if (s == ADH_ERANGE)
    cli_error ("%s: a/h >= 1: the thick-strip model (1.3) does not apply",
               what);
  else
    return cli_report_status (s, -1, "the load");
  return CLI_RUNTIME;
}

static int
run (load_args *g)
{
  long n = g->load ? 1 : g->count, failed = -1;
  adh_load_row *rows = calloc ((size_t) n, sizeof *rows);
  mpq_t *a = calloc ((size_t) n, sizeof *a);
  adh_load_opts opts;
  int st = CLI_OK, s;
  cli_out o, op;
  cli_plot pl;

  if (rows == NULL || a == NULL)
    {
      free (rows);
      free (a);
      cli_error ("out of memory");
      return CLI_RUNTIME;
    }
  for (long i = 0; i < n; i++)
    {
      adh_load_row_init (&rows[i], g->digits);
      mpq_init (a[i]);
      a_value (a[i], g, i);
    }
  opts.digits = g->digits;
  opts.order = (int) g->order;
  opts.K = g->s.K;
  if (g->strip && g->load)
    s = adh_load_strip_solve (&rows[0], &g->s.m, g->s.qE, g->s.qh, g->s.qR,
                              g->qP, &opts);
  else if (g->strip)
    {
      s = ADH_OK;
      for (long i = 0; i < n && s == ADH_OK; i++)
        if ((s = adh_load_strip_row (&rows[i], &g->s.m, g->s.qE, g->s.qh,
                                     g->s.qR, a[i], &opts)) != ADH_OK)
          failed = i;
    }
  else if (g->load)
    s = adh_load_solve (&rows[0], &g->s.m, g->s.qE, g->s.qh, g->s.qR, g->qP,
                        &opts);
  else
    s = adh_load_table (rows, &failed, &g->s.m, g->s.qE, g->s.qh, g->s.qR,
                        (const mpq_t *) a, n, &opts);
  if (s != ADH_OK)
    {
      st = refuse (s, failed >= 0 ? &rows[failed] : &rows[0], g,
                   g->load ? NULL : failed >= 0 ? a[failed] : a[0]);
      goto out;
    }
  /* the table and the plot are committed together, or neither */
  st = plot_data (&pl, rows, n);
  if (st == CLI_OK && (st = cli_out_open (&o, g->out)) == CLI_OK
      && g->plot && (st = cli_out_open (&op, g->plot)) != CLI_OK)
    cli_out_abort (&o);
  if (st == CLI_OK)
    {
      if (g->format == CLI_FMT_JSON)
        write_json (o.fp, rows, n, g);
      else
        write_csv (o.fp, rows, n, g);
      if (g->plot)
        cli_plot_emit (&pl, op.fp);
      st = cli_out_commit2 (&o, g->plot ? &op : NULL);
    }
  free ((void *) pl.x);
  free ((void *) pl.y[0]);
  /* after the output: a failure says one thing, not a warning too */
  for (long i = 0; st == CLI_OK && i < n; i++)
    if (rows[i].model_warning)
      {
        cli_error ("warning: at a/h = %.4g model_error (%.2g %% of P2, the "
                   "O((a/h)^2) term that (1.2) drops) is not below the strip "
                   "correction |P2/P2_halfplane - 1| = %.2g %%: the digits "
                   "are those of (1.4), which does not resolve the thickness "
                   "effect there (see --order 2)", rows[i].eta_d,
                   100 * rows[i].model_rel, 100 * rows[i].corr_rel);
        break;
      }
out:
  for (long i = 0; i < n; i++)
    {
      adh_load_row_clear (&rows[i]);
      mpq_clear (a[i]);
    }
  free (rows);
  free (a);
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
    {"model", required_argument, NULL, 'M'},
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
        case 'M':
          if (strcmp (optarg, "paper") == 0)
            ;
          else if (strcmp (optarg, "order2") == 0)
            g.order = 2;
          else if (strcmp (optarg, "strip") == 0)
            g.strip = 1;
          else
            {
              cli_error ("--model: '%s' is not paper, order2 or strip",
                         cli_echo (optarg));
              st = CLI_USAGE;
            }
          break;
        case 'd':
          st = cli_parse_long (&digits, "--digits", optarg, 1, ADH_LOAD_DIGITS_LIMIT);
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
