/* stress.c -- adhcoef stress: the contact stresses q_1(x), q_2(x) under
   the punch (adh_strip_stress, src/strip/stress-api.c): parsing and
   printing. */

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

#include <getopt.h>
#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "cli.h"
#include "adhcoef_strip.h"


static void
stress_usage (FILE *fp)
{
  fprintf (fp,
    "Usage: adhcoef stress (--nu X [--plane-stress] | --kappa K) --E E --h H --R R\n"
    "                      --a A [--points M] [--digits D]\n"
    "                      [--model halfplane|paper|order2|strip] [--order 1|2]\n"
    "                      [--closed-form K] [--shear L [--slope]]\n"
    "                      [--format csv|json]\n"
    "                      [--plot FILE.svg] [-o FILE]\n"
    "\n"
    "The contact stresses under the punch of 'adhcoef load' at half-width a:\n"
    "q_1 = tau_xy (shear) and q_2 = -sigma_y (pressure, > 0 in compression) at\n"
    "M equally spaced points x from -a to a, in the units of E.  Both vanish\n"
    "at x = +-a.  Every printed digit stands on two independent routes that\n"
    "agree on it: the solution formula (2.6) by quadrature with psi from the\n"
    "collocation of the model, and the long-double superposition solver (the\n"
    "strip itself: that solver at two discretisations; the modified punch:\n"
    "(2.6) at two step sizes); int q_2 = P_2 and int q_1 = 0 are checked on\n"
    "every call.  A value has D significant digits, fewer near a zero where\n"
    "the routes resolve less (0 below what they resolve: q_1 at x = 0).\n"
    "\n"
    CLI_STRIP_USAGE
    "  --a A             the contact half-width, 0 < A, a/h <= %d\n"
    "  --points M        2 <= M <= %ld (default 101)\n"
    "  --digits D        1 <= D <= %d (default %d)\n"
    "  --shear L         the inclined load P1 = L P2 of 'adhcoef load --shear'\n"
    "                    (halfplane, paper, --order 2): M points x from -a\n"
    "                    to b, the right end; the routes: the superposed\n"
    "                    increments and (2.6) on [-a, b] with the final\n"
    "                    state's slopes (--order 2: the superposition at two\n"
    "                    discretisations); int q1 = P1, int q2 = P2 checked\n"
    "  --slope           with --shear: a column phi, the tangential slope\n"
    "                    du/dx each point keeps from the time it entered\n"
    "  --format F        csv (default: lines x,q1,q2) or json\n"
    "  --plot FILE.svg   draw q_1 and q_2 against x\n"
    "  -o FILE           write FILE atomically instead of standard output\n",
    ADH_STRIP_ETA_LIMIT, ADH_STRIP_POINTS_LIMIT, ADH_STRIP_STRESS_DIGITS_LIMIT,
    ADH_STRIP_STRESS_DIGITS);
}

typedef struct
{
  cli_strip s;
  const char *a, *plot, *out, *shear;
  long points, digits;
  int format, slope;
  mpq_t qa, qL;
  adh_strip *pb;
  char desc[256];
} stress_args;

/* The stresses are homogeneous: q(a u) = (m a/R) Q(u) with Q a function
   of the material and a/h alone.  Q and its digits come from the library;
   the scale m a/R and x = a u are formed in MPFR from the exact inputs,
   so an E of 1e1000 or an a of 1e-1000 print as they are instead of
   overflowing or underflowing a double. */
typedef struct
{
  double *u, *Q1, *Q2;   /* Q at the points u in [-1, 1] */
  double *X, *Phi;       /* x/a of each point; the slope (--shear) */
  int *d1, *d2, *dp;     /* their digits that stand */
  mpfr_t scale, sscale;  /* m a/R, a/R */
} stress_table;

/* Q at the M points and the scale; the library's messages. */
static int
compute (stress_table *t, stress_args *g)
{
  int s;

  s = adh_strip_stress_grid (t->u, g->points);
  if (s == ADH_OK && g->shear)
    s = adh_strip_stress_inclined (t->X, t->Q1, t->Q2, t->Phi, t->d1, t->d2,
                                   t->dp, NULL, g->pb, g->qL, g->qa, t->u,
                                   g->points, (int) g->digits);
  else if (s == ADH_OK)
    {
      s = adh_strip_stress (t->Q1, t->Q2, t->d1, t->d2, NULL, g->pb, g->qa,
                            t->u, g->points, (int) g->digits);
      memcpy (t->X, t->u, (size_t) g->points * sizeof *t->X);
    }
  if (s == ADH_OK)
    s = adh_strip_stress_scale (t->scale, g->pb, g->qa);
  if (s == ADH_OK)
    s = adh_strip_slope_scale (t->sscale, g->pb, g->qa);
  if (s == ADH_OK)
    return CLI_OK;
  cli_library_error (s);
  return s == ADH_ERANGE || s == ADH_EPARSE ? CLI_USAGE : CLI_RUNTIME;
}

/* x, q1, q2, phi of point i: a X, scale Q1, scale Q2, (a/R) Phi, each to
   64 bits (an exact zero stays +0). */
static void
point_values (mpfr_t v[4], const stress_table *t, const stress_args *g,
              long i)
{
  mpfr_set_d (v[0], t->X[i], MPFR_RNDN);
  mpfr_mul_q (v[0], v[0], g->qa, MPFR_RNDN);
  mpfr_mul_d (v[1], t->scale, t->Q1[i], MPFR_RNDN);
  mpfr_mul_d (v[2], t->scale, t->Q2[i], MPFR_RNDN);
  mpfr_mul_d (v[3], t->sscale, g->shear ? t->Phi[i] : 0, MPFR_RNDN);
  for (int k = 0; k < 4; k++)
    if (mpfr_zero_p (v[k]))
      mpfr_set_zero (v[k], 1);
}

/* v to d significant digits ("0" for d = 0 or an exact zero). */
static void
put (FILE *fp, const mpfr_t v, int d)
{
  if (d <= 0 || mpfr_zero_p (v))
    fputs ("0", fp);
  else
    mpfr_fprintf (fp, "%.*Re", d - 1, v);
}

static void
write_table (FILE *fp, const stress_table *t, const stress_args *g)
{
  mpfr_t v[4];
  int D = (int) g->digits;

  mpfr_inits2 (64, v[0], v[1], v[2], v[3], (mpfr_ptr) 0);
  if (g->format == CLI_FMT_JSON)
    {
      fprintf (fp, "{\n  \"problem\": \"%s\", \"a\": \"%s\",\n",
               g->desc, cli_echo (g->a));
      if (g->shear)
        fprintf (fp, "  \"shear\": \"%s\",\n", cli_echo (g->shear));
      fprintf (fp, "  \"digits\": %d,\n  \"rows\": [\n", D);
    }
  else
    fputs (g->slope ? "x,q1,q2,phi\n" : "x,q1,q2\n", fp);
  for (long i = 0; i < g->points; i++)
    {
      point_values (v, t, g, i);
      if (g->format == CLI_FMT_JSON)
        fputs ("    {\"x\": \"", fp);
      put (fp, v[0], D);
      fputs (g->format == CLI_FMT_JSON ? "\", \"q1\": \"" : ",", fp);
      put (fp, v[1], t->d1[i]);
      fputs (g->format == CLI_FMT_JSON ? "\", \"q2\": \"" : ",", fp);
      put (fp, v[2], t->d2[i]);
      if (g->slope)
        {
          fputs (g->format == CLI_FMT_JSON ? "\", \"phi\": \"" : ",", fp);
          put (fp, v[3], t->dp[i]);
        }
      if (g->format == CLI_FMT_JSON)
        fprintf (fp, "\"}%s\n", i + 1 < g->points ? "," : "");
      else
        fputc ('\n', fp);
    }
  if (g->format == CLI_FMT_JSON)
    fputs ("  ]\n}\n", fp);
  mpfr_clears (v[0], v[1], v[2], v[3], (mpfr_ptr) 0);
}

/* The plot's curves in double; CLI_RUNTIME (one line) if a value is
   beyond double's normal range, where a plot in double would be wrong. */
static int
plot_data (double *x, double *q1, double *q2, const stress_table *t,
           const stress_args *g)
{
  mpfr_t v[4];
  int ok = 1;

  mpfr_inits2 (64, v[0], v[1], v[2], v[3], (mpfr_ptr) 0);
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
  mpfr_clears (v[0], v[1], v[2], v[3], (mpfr_ptr) 0);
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
  t.d1 = malloc (n * sizeof *t.d1);
  t.d2 = malloc (n * sizeof *t.d2);
  t.X = malloc (n * sizeof *t.X);
  t.Phi = malloc (n * sizeof *t.Phi);
  t.dp = malloc (n * sizeof *t.dp);
  mpfr_inits2 (64, t.scale, t.sscale, (mpfr_ptr) 0);
  if (x == NULL || q1 == NULL || q2 == NULL || t.u == NULL || t.Q1 == NULL
      || t.Q2 == NULL || t.d1 == NULL || t.d2 == NULL || t.X == NULL
      || t.Phi == NULL || t.dp == NULL)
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
      char title[320];
      cli_plot p = { title, "x", "stress (units of E)", 2,
                     { "q1 (shear)", "q2 (pressure)" }, g->points, x,
                     { q1, q2 } };
      snprintf (title, sizeof title, "contact stresses at a = %s: %s",
                cli_echo (g->a), g->desc);
      cli_plot_emit (&p, op.fp);
    }
  st = cli_out_commit2 (&o, g->plot ? &op : NULL);
out:
  mpfr_clears (t.scale, t.sscale, (mpfr_ptr) 0);
  free (t.X);
  free (t.Phi);
  free (t.dp);
  free (t.u);
  free (t.Q1);
  free (t.Q2);
  free (t.d1);
  free (t.d2);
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
    {"digits", required_argument, NULL, 'd'},
    {"format", required_argument, NULL, 'f'},
    {"plot", required_argument, NULL, 'p'},
    {"shear", required_argument, NULL, 'S' + 256},
    {"slope", no_argument, NULL, 'P' + 256},
    {"help", no_argument, NULL, '?' + 256},
    {NULL, 0, NULL, 0}
  };
  cli_once once;
  stress_args g;
  int ch, st = CLI_OK, s;

  memset (&g, 0, sizeof g);
  g.points = 101;
  g.digits = ADH_STRIP_STRESS_DIGITS;
  g.s.order = 1;
  g.format = CLI_FMT_CSV;
  mpq_inits (g.qa, g.qL, (mpq_ptr) 0);
  optind = 1;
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
        case 'S' + 256: g.shear = optarg; break;
        case 'P' + 256: g.slope = 1; break;
        case 'M':
          /* the syntax here; the range is the library's (below) */
          st = cli_parse_long (&g.points, "--points", optarg, 0, LONG_MAX);
          break;
        case 'd':
          st = cli_parse_long (&g.digits, "--digits", optarg, 0, INT_MAX);
          break;
        case 'f':
          st = cli_parse_format_table (&g.format, optarg, "stress");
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
  /* the stresses are of one model: --order 2 is the O((a/h)^2) model's */
  if (st == CLI_OK && g.s.order == 2)
    {
      if (g.s.model && strcmp (g.s.model, "paper") != 0
          && strcmp (g.s.model, "order2") != 0)
        {
          cli_error ("stress: --order 2 goes with --model paper or order2 "
                     "(the stresses are one model's)");
          st = CLI_USAGE;
        }
      else
        g.s.model = "order2", g.s.order = 1;
    }
  if (st == CLI_OK && g.s.model && strcmp (g.s.model, "order2") == 0)
    {
      /* cli_strip_new reads --model order2 as (1.4) with order 2 beside */
      g.s.model = NULL;
      st = cli_strip_new (&g.pb, &g.s, "stress");
      if (st == CLI_OK && (s = adh_strip_set_model (g.pb, ADH_STRIP_ORDER2))
          != ADH_OK)
        st = cli_library_error (s);
      if (st == CLI_OK && (s = adh_strip_check (g.pb)) != ADH_OK)
        st = cli_library_error (s);
    }
  else if (st == CLI_OK)
    st = cli_strip_new (&g.pb, &g.s, "stress");
  if (st == CLI_OK && g.a == NULL)
    {
      cli_error ("stress: --a is needed");
      st = CLI_USAGE;
    }
  if (st == CLI_OK)
    st = cli_parse_number (g.qa, "a", g.a);
  if (st == CLI_OK && g.slope && !g.shear)
    {
      cli_error ("stress: --slope goes with --shear (the symmetric punch's "
                 "slope is psi, adhcoef load's)");
      st = CLI_USAGE;
    }
  if (st == CLI_OK && g.shear)
    st = cli_parse_number (g.qL, "shear", g.shear);
  if (st == CLI_OK && g.shear)
    {
      if ((s = adh_strip_check_stress_inclined (g.pb, g.qL, g.qa, g.points,
                                                (int) g.digits)) != ADH_OK)
        st = cli_library_error (s);
    }
  else if (st == CLI_OK && (s = adh_strip_check_stress (g.pb, g.qa, g.points,
                                                        (int) g.digits)) != ADH_OK)
    st = cli_library_error (s);
  if (st == CLI_OK && cli_same_output (g.out, g.plot))
    {
      cli_error ("stress: -o and --plot name the same file");
      st = CLI_USAGE;
    }
  if (st == CLI_OK)
    {
      cli_strip_describe (g.desc, sizeof g.desc, &g.s, g.pb);
      st = run (&g);
    }
out:
  mpq_clears (g.qa, g.qL, (mpq_ptr) 0);
  adh_strip_free (g.pb);
  return st;
}
