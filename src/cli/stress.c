/* stress.c -- adhcoef stress: the contact stresses q_1(x), q_2(x) under
   the punch (adh_stress_table, src/strip/stress-table.c): parsing and
   printing. */
#include <getopt.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "cli.h"
#include "adhcoef_strip.h"

#define STRESS_POINTS_LIMIT 100001L
#define STRESS_DIGITS ADH_STRESS_DIGITS

static void
stress_usage (FILE *fp)
{
  fprintf (fp,
    "Usage: adhcoef stress (--nu X [--plane-stress] | --kappa K) --E E --h H --R R\n"
    "                      --a A [--points M] [--closed-form K] [--order 1|2]\n"
    "                      [--model paper|order2|strip]\n"
    "                      [--format csv|json] [--plot FILE.svg] [-o FILE]\n"
    "\n"
    "The contact stresses under the punch of 'adhcoef load' at half-width a:\n"
    "q_1 = tau_xy (shear) and q_2 = -sigma_y (pressure, > 0 in compression) at\n"
    "M equally spaced points x from -a to a, from the solution (2.6) of (2.3)\n"
    "with f~ of (2.4) (symmetric case: b = a, P_1 = 0), in the units of E.\n"
    "Both vanish at x = +-a.  The series psi and mu P_2 are those of 'load'\n"
    "(refused where it refuses).  Values have %d significant digits, from a\n"
    "double-precision tanh-sinh quadrature whose two finest levels must agree\n"
    "to %.0e of max |q| -- an estimate, not a proof (the tests check (2.3),\n"
    "int q_2 = P_2, int q_1 = 0 and the Hertz pressure at nu = 1/2); a value\n"
    "below 1e-12 of max |q| is printed as 0.\n"
    "\n"
    CLI_STRIP_USAGE
    "  --a A             the contact half-width, 0 < A < h\n"
    "  --points M        2 <= M <= %ld (default 101)\n"
    "  --order N         1 (default): the model (1.4); 2: the O((a/h)^2) model\n"
    "  --model M         paper (default), order2 (as --order 2), or strip: the\n"
    "                    strip itself (exact kernels of (1.1), a/h <= %d), by\n"
    "                    the series-free solver, the %d digits two of its\n"
    "                    discretisations agree on\n"
    "  --format F        csv (default: lines x,q1,q2) or json\n"
    "  --plot FILE.svg   draw q_1 and q_2 against x\n"
    "  -o FILE           write FILE atomically instead of standard output\n",
    STRESS_DIGITS, ADH_STRESS_TOL, STRESS_POINTS_LIMIT, ADH_SOLVER_ETA_LIMIT,
    STRESS_DIGITS);
}

typedef struct
{
  cli_strip s;
  const char *a, *plot, *out;
  long points, order;
  int strip;               /* --model strip */
  int format;
  mpq_t qa;
} stress_args;

/* The stresses are homogeneous: q(a u) = (m a/R) Q(u) with Q a function
   of the material and a/h alone.  Q comes from the double quadrature;
   the scale m a/R and x = a u are formed in MPFR from the exact inputs,
   so an E of 1e1000 or an a of 1e-1000 print as they are instead of
   overflowing or underflowing a double. */
typedef struct
{
  double *u, *Q1, *Q2;   /* Q at the points u in [-1, 1] */
  mpfr_t scale;          /* m a/R */
} stress_table;

/* Q at the M points and the scale (adh_stress_table); the messages of
   its refusals in the user's terms. */
static int
compute (stress_table *t, stress_args *g)
{
  adh_model model = g->strip ? ADH_MODEL_STRIP
    : g->order == 2 ? ADH_MODEL_ORDER2 : ADH_MODEL_PAPER;
  int s, conf = 0;

  for (long i = 0; i < g->points; i++)
    t->u[i] = i == g->points - 1 ? 1 : -1 + 2.0 * i / (double) (g->points - 1);
  s = adh_stress_table (t->scale, t->Q1, t->Q2, &conf, t->u, g->points,
                        &g->s.m, g->s.qE, g->s.qh, g->s.qR, g->qa, model,
                        g->s.K);
  if (s == ADH_OK)
    return CLI_OK;
  if (s == ADH_ELIMIT && !g->strip)
    cli_error ("--a %s: the series of %s does not fix the load to the 13 "
               "digits the stresses need at a/h = %.4g for this material "
               "(its terms turn up first); use a thicker strip, --closed-form "
               "K or --model strip", cli_echo (g->a), g->order == 2
               ? "the O((a/h)^2) model" : "(1.4)",
               mpq_get_d (g->qa) / mpq_get_d (g->s.qh));
  else if (s == ADH_EPREC && g->strip)
    cli_error ("stress --model strip: two discretisations agree on %d "
               "digits of the stresses, not %d", conf, STRESS_DIGITS);
  else if (s == ADH_EPREC)
    cli_error ("stress: the quadrature did not settle (its two finest levels "
               "differ by more than %.0e of max |q|)", ADH_STRESS_TOL);
  else if (s == ADH_EOVERFLOW)
    cli_error ("stress: the scale m a/R is out of MPFR's range");
  else
    return cli_report_status (s, -1, "the stresses");
  return CLI_RUNTIME;
}

/* x, q1, q2 of point i: a u, scale Q1, scale Q2, each to 64 bits (an
   exact zero stays +0). */
static void
point_values (mpfr_t v[3], const stress_table *t, const stress_args *g,
              long i)
{
  mpfr_set_d (v[0], t->u[i], MPFR_RNDN);
  mpfr_mul_q (v[0], v[0], g->qa, MPFR_RNDN);
  mpfr_mul_d (v[1], t->scale, t->Q1[i], MPFR_RNDN);
  mpfr_mul_d (v[2], t->scale, t->Q2[i], MPFR_RNDN);
  for (int k = 0; k < 3; k++)
    if (mpfr_zero_p (v[k]))
      mpfr_set_zero (v[k], 1);
}

static void
write_table (FILE *fp, const stress_table *t, const stress_args *g)
{
  mpfr_t v[3];

  mpfr_inits2 (64, v[0], v[1], v[2], (mpfr_ptr) 0);
  if (g->format == CLI_FMT_JSON)
    {
      fputs ("{\n  \"material\": \"", fp);
      cli_material_describe (fp, &g->s.m);
      fprintf (fp, "\",\n  \"E\": \"%s\", \"h\": \"%s\", \"R\": \"%s\", "
               "\"a\": \"%s\",\n  \"model\": \"%s\",\n  \"rows\": [\n",
               g->s.E, g->s.h, g->s.R, g->a, g->strip ? "strip (1.1)"
               : g->order == 2 ? "O((a/h)^2)" : "(1.4)");
    }
  else
    fputs ("x,q1,q2\n", fp);
  for (long i = 0; i < g->points; i++)
    {
      point_values (v, t, g, i);
      if (g->format == CLI_FMT_JSON)
        mpfr_fprintf (fp, "    {\"x\": \"%.*Re\", \"q1\": \"%.*Re\", \"q2\": \"%.*Re\"}%s\n",
                      STRESS_DIGITS - 1, v[0], STRESS_DIGITS - 1, v[1],
                      STRESS_DIGITS - 1, v[2], i + 1 < g->points ? "," : "");
      else
        mpfr_fprintf (fp, "%.*Re,%.*Re,%.*Re\n", STRESS_DIGITS - 1, v[0],
                      STRESS_DIGITS - 1, v[1], STRESS_DIGITS - 1, v[2]);
    }
  if (g->format == CLI_FMT_JSON)
    fputs ("  ]\n}\n", fp);
  mpfr_clears (v[0], v[1], v[2], (mpfr_ptr) 0);
}

/* The plot's curves in double; CLI_RUNTIME (one line) if a value is
   beyond double's normal range, where a plot in double would be wrong. */
static int
plot_data (double *x, double *q1, double *q2, const stress_table *t,
           const stress_args *g)
{
  mpfr_t v[3];
  int ok = 1;

  mpfr_inits2 (64, v[0], v[1], v[2], (mpfr_ptr) 0);
  for (long i = 0; i < g->points && ok; i++)
    {
      double *d[3] = { &x[i], &q1[i], &q2[i] };
      point_values (v, t, g, i);
      for (int k = 0; k < 3; k++)
        {
          *d[k] = mpfr_get_d (v[k], MPFR_RNDN);
          if (!mpfr_zero_p (v[k]) && !isnormal (*d[k]))
            ok = 0;
        }
    }
  mpfr_clears (v[0], v[1], v[2], (mpfr_ptr) 0);
  if (!ok)
    {
      cli_error ("--plot: x or the stresses are beyond the range of a double "
                 "(the table prints them; scale E, h, R, a for a plot)");
      return CLI_RUNTIME;
    }
  return CLI_OK;
}

static int
run (stress_args *g)
{
  size_t n = (size_t) g->points;
  stress_table t;
  double *x = malloc (n * sizeof *x), *q1 = malloc (n * sizeof *q1),
    *q2 = malloc (n * sizeof *q2);
  cli_out o, op;
  int st;

  t.u = malloc (n * sizeof *t.u);
  t.Q1 = malloc (n * sizeof *t.Q1);
  t.Q2 = malloc (n * sizeof *t.Q2);
  mpfr_init2 (t.scale, 64);
  if (x == NULL || q1 == NULL || q2 == NULL || t.u == NULL || t.Q1 == NULL
      || t.Q2 == NULL)
    {
      cli_error ("out of memory");
      st = CLI_RUNTIME;
      goto out;
    }
  if ((st = compute (&t, g)) != CLI_OK)
    goto out;
  if (g->plot && (st = plot_data (x, q1, q2, &t, g)) != CLI_OK)
    goto out;
  /* the table and the plot together, or neither */
  if ((st = cli_out_open (&o, g->out)) != CLI_OK)
    goto out;
  if (g->plot && (st = cli_out_open (&op, g->plot)) != CLI_OK)
    {
      cli_out_abort (&o);
      goto out;
    }
  write_table (o.fp, &t, g);
  if (g->plot)
    {
      cli_plot p = { "contact stresses", "x", "stress (units of E)", 2,
                     { "q1 (shear)", "q2 (pressure)" }, g->points, x,
                     { q1, q2 } };
      cli_plot_emit (&p, op.fp);
    }
  st = cli_out_commit2 (&o, g->plot ? &op : NULL);
out:
  mpfr_clear (t.scale);
  free (t.u);
  free (t.Q1);
  free (t.Q2);
  free (x);
  free (q1);
  free (q2);
  return st;
}

int
cli_stress (int argc, char **argv)
{
  static const struct option opts[] = {
    CLI_STRIP_OPTIONS,
    {"a", required_argument, NULL, 'a'},
    {"points", required_argument, NULL, 'M'},
    {"order", required_argument, NULL, 'O'},
    {"model", required_argument, NULL, 'm' + 256},
    {"format", required_argument, NULL, 'f'},
    {"plot", required_argument, NULL, 'p'},
    {"help", no_argument, NULL, '?' + 256},
    {NULL, 0, NULL, 0}
  };
  cli_once once;
  stress_args g;
  int ch, st = CLI_OK;

  memset (&g, 0, sizeof g);
  g.points = 101;
  g.order = 1;
  g.format = CLI_FMT_CSV;
  cli_strip_init (&g.s);
  mpq_init (g.qa);
  cli_once_init (&once, "stress", opts, NULL);
  opterr = 0;
  while (st == CLI_OK
         && (ch = cli_getopt (&once, argc, argv, ":o:")) != -1)
    {
      if (cli_strip_option (&g.s, ch, optarg, &st))
        continue;
      switch (ch)
        {
        case 'a': g.a = optarg; break;
        case 'o': g.out = optarg; break;
        case 'p': g.plot = optarg; break;
        case 'M':
          st = cli_parse_long (&g.points, "--points", optarg, 2,
                               STRESS_POINTS_LIMIT);
          break;
        case 'O':
          st = cli_parse_long (&g.order, "--order", optarg, 1, 2);
          break;
        case 'f':
          st = cli_parse_format_table (&g.format, optarg, "stress");
          break;
        case 'm' + 256:
          if (strcmp (optarg, "order2") == 0)
            g.order = 2;
          else if (strcmp (optarg, "strip") == 0)
            g.strip = 1;
          else if (strcmp (optarg, "paper") != 0)
            {
              cli_error ("--model: '%s' is not paper, order2 or strip",
                         cli_echo (optarg));
              st = CLI_USAGE;
            }
          break;
        case '?' + 256:
          stress_usage (stdout);
          goto out;
        default:
          st = cli_option_error ("stress", ch, argv);
        }
    }
  if (st == CLI_OK)
    st = cli_no_operands ("stress", argc, argv);
  if (st == CLI_OK)
    st = cli_strip_resolve (&g.s, "stress");
  if (st == CLI_OK && g.a == NULL)
    {
      cli_error ("stress: --a is needed");
      st = CLI_USAGE;
    }
  if (st == CLI_OK)
    st = cli_parse_positive (g.qa, "--a", g.a);
  if (st == CLI_OK)
    st = cli_strip_check_eta (&g.s, g.qa, "--a", g.strip);
  if (st == CLI_OK && g.strip && (g.s.K > 0 || g.order == 2))
    {
      cli_error ("stress: --model strip: not with %s (the strip is one model, "
                 "solved for the parabola)", g.s.K > 0 ? "--closed-form"
                 : "--order 2");
      st = CLI_USAGE;
    }
  if (st == CLI_OK && cli_same_output (g.out, g.plot))
    {
      cli_error ("stress: -o and --plot name the same file");
      st = CLI_USAGE;
    }
  if (st == CLI_OK && g.order == 2 && g.s.K > 0)
    {
      cli_error ("--order 2: not with --closed-form (the O((a/h)^2) model is "
                 "solved for the parabola)");
      st = CLI_USAGE;
    }
  if (st == CLI_OK)
    st = run (&g);
out:
  mpq_clear (g.qa);
  cli_strip_clear (&g.s);
  return st;
}
