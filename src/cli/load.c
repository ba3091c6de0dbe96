/* load.c -- adhcoef load: the load P_2(a) of a parabolic punch on a
   thick strip, or its inverse a(P).  Parsing and presentation only: every
   number, its digits and what stands behind them come from the library
   (adh_strip_load, adh_strip_solve), every refusal is its message. */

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

#define _POSIX_C_SOURCE 200809L
#include <getopt.h>
#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "cli.h"
#include "adhcoef_solver.h"

/* The columns a row may have. */
enum
{
  C_A, C_ETA, C_MU_A, C_P2, C_P2_HP, C_RATIO, C_D, C_STIFF, C_TERMS,
  C_MODEL_ERROR, C_PUNCH, C_P2_O2, C_O2_CHANGE, C_P2_PAPER, C_PAPER_CHANGE,
  C_K, C_METHOD, C_BASIS, C_B, C_P1, NCOL
};
static const char *const col_name[NCOL] = {
  "a", "eta", "mu_a", "P2", "P2_halfplane", "ratio", "d", "stiffness",
  "terms", "model_error", "punch_deviation", "P2_order2", "order2_change",
  "P2_paper", "paper_change", "K", "method", "basis", "b", "P1" };

typedef struct
{
  cli_strip s;
  const char *a, *load, *approach, *plot, *plot_kind, *out, *shear;
  int digits, format, curve;
  long count;
  mpq_t qP, a0, a1, qL;
  adh_strip *pb, *o2, *paper;   /* the problem, and the models beside */
  int col[NCOL], ncol;
  char desc[256];
} load_args;

/* One row: each cell as printed (NULL: not in this row's columns). */
typedef struct
{
  char *cell[NCOL];
  double eta, ratio;   /* for the plot */
  double P2, d, law;   /* the load-indentation curve and its law */
  double model_rel;    /* model_error/P2 = |b_2| eta^2 (model paper) */
} row_t;

static void
load_usage (FILE *fp)
{
  fprintf (fp,
    "Usage: adhcoef load (--nu X [--plane-stress] | --kappa K) --E E --h H --R R\n"
    "                    (--a A | --a A0:A1:COUNT | --load P | --approach D)\n"
    "                    [--digits D] [--model halfplane|paper|order2|strip]\n"
    "                    [--order 1|2] [--closed-form K] [--shear L]\n"
    "                    [--format csv|json] [--plot FILE.svg\n"
    "                    [--plot-kind ratio|curve]] [-o FILE]\n"
    "\n"
    "The load per unit length P_2 needed for a contact half-width a of a rigid\n"
    "parabolic punch (radius R) pressed with adhesion into a strip of thickness\n"
    "h bonded to a rigid base, P_2 = (m a^2/(2R)) G, m = pi E/(2(1-nu^2))\n"
    "(plane strain; pi E/2 in plane stress).  Units: E any pressure unit; h, R,\n"
    "a one length unit; P_2 in E times length.\n"
    "\n"
    "Columns: a, eta = a/h, mu_a = mu a (mu = chi c_12/h), P2 (the model's),\n"
    "P2_halfplane = m a^2/(2 R delta_1) (h -> oo), ratio = P2/P2_halfplane,\n"
    "d (the approach: how far the punch's tip has moved towards the base, in\n"
    "length units), stiffness = dP2/dd (the slope of the load-indentation\n"
    "curve, in E units), terms (of a series summed), model_error = |b_2| eta^2\n"
    "P2 (the size of the\n"
    "O(eta^2) term (1.2) drops: an estimate, 3 digits), K (the closed form's),\n"
    "method (the routes behind the digits) and basis (the standard they rest\n"
    "on: proof, two evaluations, two routes, two discretisations; see\n"
    "docs/conventions.md).  With --closed-form also punch_deviation = |r_K|\n"
    "|mu a|^(K-1).  With --order 2 also P2_order2 (the O((a/h)^2) model) and\n"
    "order2_change = P2_order2/P2 - 1.  With --model strip: a, eta, P2 (the\n"
    "strip's), P2_halfplane, ratio, d, stiffness, P2_paper (the load of (1.4),\n"
    "empty where\n"
    "it does not answer), paper_change = P2_paper/P2 - 1 (and with --order 2\n"
    "P2_order2, order2_change against the strip), method, basis.\n"
    "\n"
    "Every printed digit of P2 and ratio stands on two routes or a proof\n"
    "(basis): (1.4) by the series (2.19) and the closed form (2.22), where the\n"
    "series cannot fix the digits by the series-free collocation in MPFR at\n"
    "two discretisations; the O((a/h)^2) model by its series in a and a longer\n"
    "sum, else the collocation; the strip by the long-double solver at two\n"
    "discretisations (at most %d digits); the half-plane in closed form.  A\n"
    "request the routes cannot confirm is refused, saying how many digits\n"
    "they do.  d and stiffness of (1.4) stand on the same routes (its series\n"
    "integrated term by term against the flat punch's displacement, in closed\n"
    "form, and the closed form (2.22) the same way; else the collocation);\n"
    "those of the O((a/h)^2) model and of the strip on the long-double solver.\n"
    "The half-plane has no approach (its displacement grows like ln at\n"
    "infinity).  A whole --a range is computed before anything is printed.\n"
    "\n"
    CLI_STRIP_USAGE
    "  --a A             one half-width, or COUNT >= 2 equally spaced values\n"
    "                    from A0 to A1 > A0 (COUNT <= %ld, COUNT D <= 2e6);\n"
    "                    a/h <= %d\n"
    "  --load P          solve P_2(a) = P > 0 for a, shown by a bracket of two\n"
    "                    loads\n"
    "  --approach D      solve d(a) = D > 0 for a, the same way\n"
    "  --shear L         the inclined load P1 = L P2, |L| <= %s: the contact\n"
    "                    [-a, b] grows at both ends (with --a, or --load P:\n"
    "                    the a of P2 = P); columns a, b (the right\n"
    "                    end), eta and mu_a (not the half-plane), P1, P2,\n"
    "                    method, basis; the half-plane (closed form in 2F1\n"
    "                    and the final state's (2.7), two routes) and (1.4)\n"
    "                    (the increments' and the final state's equations,\n"
    "                    each by collocation: two routes); with --order 2\n"
    "                    the O((a/h)^2) model's (its increments at two\n"
    "                    discretisations); with --model strip the strip's\n"
    "                    (its increments in long double at two\n"
    "                    discretisations, D <= 16), D <= %d\n"
    "  --digits D        1 <= D <= %d (default 16)\n"
    "  --format F        csv (default) or json (numbers as strings)\n"
    "  --plot FILE.svg   draw P2/P2_halfplane against a/h, or with\n"
    "  --plot-kind curve the load-indentation curve P2 against d, beside the\n"
    "                    thick-strip law d = (P2/m)(ln(h/a) + C + C1 a/h)\n"
    "                    (constants --help)\n"
    "  -o FILE           write FILE atomically instead of standard output\n",
    adh_solver_digits_carried (0), ADH_STRIP_TABLE_COUNT_LIMIT,
    ADH_STRIP_ETA_LIMIT, ADH_STRIP_SHEAR_LIMIT,
    ADH_STRIP_INCLINED_DIGITS_LIMIT, ADH_STRIP_DIGITS_LIMIT);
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
      st = cli_parse_number (g->a0, "a", g->a);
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
  st = cli_parse_number (g->a0, "a (A0)", buf);
  if (st == CLI_OK)
    st = cli_parse_number (g->a1, "a (A1)", buf + (c1 - g->a) + 1);
  if (st == CLI_OK)
    st = cli_parse_long (&g->count, "--a (COUNT)", buf + (c2 - g->a) + 1, 2,
                         LONG_MAX / 2);
  if (st == CLI_OK && g->count >= 2 && mpq_cmp (g->a1, g->a0) <= 0)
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

/* The columns of this command line. */
static void
columns (load_args *g)
{
  adh_strip_model model = adh_strip_get_model (g->pb);
  int *c = g->col, n = 0;
  if (g->shear)
    {
      c[n++] = C_A, c[n++] = C_B;
      if (model != ADH_STRIP_HALFPLANE)
        c[n++] = C_ETA, c[n++] = C_MU_A;
      c[n++] = C_P1, c[n++] = C_P2, c[n++] = C_METHOD, c[n++] = C_BASIS;
      g->ncol = n;
      return;
    }
  if (model == ADH_STRIP_STRIP)
    {
      static const int strip_cols[] = { C_A, C_ETA, C_P2, C_P2_HP, C_RATIO,
                                        C_D, C_STIFF, C_P2_PAPER,
                                        C_PAPER_CHANGE };
      for (int j = 0; j < 9; j++)
        c[n++] = strip_cols[j];
    }
  else if (model == ADH_STRIP_HALFPLANE)
    c[n++] = C_A, c[n++] = C_P2;
  else
    for (int j = C_A; j <= C_MODEL_ERROR; j++)
      c[n++] = j;
  if (adh_strip_get_closed_form (g->pb) > 0)
    c[n++] = C_PUNCH;
  if (g->o2)
    c[n++] = C_P2_O2, c[n++] = C_O2_CHANGE;
  if (model == ADH_STRIP_PAPER)
    c[n++] = C_K;
  c[n++] = C_METHOD;
  c[n++] = C_BASIS;
  g->ncol = n;
}

/* --shear L: with --a only, no plot, no model beside (--order 2 is the
   O((a/h)^2) model's inclined load itself). */
static int
validate_shear (load_args *g)
{
  int st = cli_parse_number (g->qL, "shear", g->shear);
  if (st != CLI_OK)
    return st;
  if (g->approach)
    {
      cli_error ("load: --shear takes --a or --load, not --approach (the "
                 "inclined load's approach is not solved yet)");
      return CLI_USAGE;
    }
  if (g->plot)
    {
      cli_error ("load: --shear takes no --plot");
      return CLI_USAGE;
    }
  return CLI_OK;
}

/* The checks of the inputs that need no computation. */
static int
validate (load_args *g)
{
  int st, s;
  mpq_t a;

  if ((st = cli_strip_new (&g->pb, &g->s, "load")) != CLI_OK)
    return st;
  if ((g->a != NULL) + (g->load != NULL) + (g->approach != NULL) != 1)
    {
      cli_error ("load: give exactly one of --a, --load and --approach");
      return CLI_USAGE;
    }
  if (g->load && (st = cli_parse_number (g->qP, "load", g->load)) != CLI_OK)
    return st;
  if (g->approach
      && (st = cli_parse_number (g->qP, "approach", g->approach)) != CLI_OK)
    return st;
  g->curve = 0;
  if (g->plot_kind)
    {
      if (!g->plot)
        {
          cli_error ("load: --plot-kind without --plot");
          return CLI_USAGE;
        }
      if (strcmp (g->plot_kind, "curve") == 0)
        g->curve = 1;
      else if (strcmp (g->plot_kind, "ratio") != 0)
        {
          cli_error ("--plot-kind: '%s' is neither ratio nor curve",
                     cli_echo (g->plot_kind));
          return CLI_USAGE;
        }
    }
  if (g->a && (st = parse_a (g)) != CLI_OK)
    return st;
  if (g->shear && (st = validate_shear (g)) != CLI_OK)
    return st;
  if (g->a && (s = adh_strip_check_table (g->count, g->digits)) != ADH_OK)
    return cli_library_error (s);
  if (cli_same_output (g->out, g->plot))
    {
      cli_error ("load: -o and --plot name the same file");
      return CLI_USAGE;
    }
  if ((g->s.order == 2 || (g->s.model && strcmp (g->s.model, "order2") == 0))
      && g->shear)
    {
      if ((s = adh_strip_set_model (g->pb, ADH_STRIP_ORDER2)) != ADH_OK)
        return cli_library_error (s);
    }
  else if (g->s.order == 2
           || (g->s.model && strcmp (g->s.model, "order2") == 0))
    if ((st = cli_strip_with_model (&g->o2, g->pb, ADH_STRIP_ORDER2)) != CLI_OK)
      return st;
  if (adh_strip_get_model (g->pb) == ADH_STRIP_STRIP
      && (st = cli_strip_with_model (&g->paper, g->pb, ADH_STRIP_PAPER))
         != CLI_OK)
    return st;
  columns (g);
  cli_strip_describe (g->desc, sizeof g->desc, &g->s, g->pb);
  if (g->o2 && adh_strip_get_closed_form (g->pb) > 0)
    {
      cli_error ("--order 2: not with --closed-form (the O((a/h)^2) model is "
                 "solved for the parabola)");
      return CLI_USAGE;
    }
  /* the inputs of the computation, before any: the range's last a, or the
     inverse's load */
  mpq_init (a);
  s = g->shear ? (g->a ? adh_strip_check_inclined (g->pb, g->qL, g->a0,
                                                     g->digits)
                  : adh_strip_check_solve_inclined (g->pb, g->qL, g->qP,
                                                    g->digits))
    : !g->a ? adh_strip_check_solve (g->pb, g->approach
                                     ? ADH_STRIP_APPROACH : ADH_STRIP_P2,
                                     g->qP, g->digits)
    : adh_strip_check_load (g->pb, g->a0, g->digits);
  if (s == ADH_OK && (g->approach || g->curve))
    s = adh_strip_check_approach (g->pb);
  if (s == ADH_OK && g->a)
    s = g->shear ? adh_strip_check_inclined (g->pb, g->qL, g->a1, g->digits)
      : adh_strip_check_load (g->pb, g->a1, g->digits);
  mpq_clear (a);
  return s == ADH_OK ? CLI_OK : cli_library_error (s);
}

static char *
dup_str (const char *s)
{
  char *d = malloc (strlen (s) + 1);
  if (d)
    strcpy (d, s);
  return d;
}

/* A ball to `digits` digits as a new string. */
static char *
ball_str (const adh_ball *b, int digits)
{
  char *buf = malloc (ADH_STR_SIZE (digits));
  if (buf && adh_ball_get_str (buf, b, digits) != ADH_OK)
    buf[0] = '\0';   /* the library decided it: not reached */
  return buf;
}

/* x/y - 1 to three digits (fewer where the balls fix fewer), or "". */
static char *
change_str (const adh_ball *x, const adh_ball *y)
{
  char buf[48] = "";
  mpfr_t c;
  mpfr_init2 (c, 64);
  for (int d = 3; d >= 1; d--)
    if (adh_strip_change (c, x, y, d) == ADH_OK)
      {
        mpfr_snprintf (buf, sizeof buf, "%.*Re", d - 1, c);
        break;
      }
  mpfr_clear (c);
  return dup_str (buf);
}

/* An estimate to three digits (|x|, "%.2Re"). */
static char *
estimate_str (adh_strip *s, int which, const mpq_t a)
{
  char buf[48] = "";
  mpfr_t v;
  mpfr_init2 (v, 64);
  if (adh_strip_estimate (v, s, which, a) == ADH_OK)
    mpfr_snprintf (buf, sizeof buf, "%.2Re", v);
  mpfr_clear (v);
  return dup_str (buf);
}

/* The method column: the routes of P2, of d where they differ, and of
   the models beside. */
static char *
method_str (const adh_strip_result *r, const adh_strip_result *ro2,
            const adh_strip_result *rp, const adh_strip_result *rd)
{
  char buf[320], part[128];
  cli_routes (buf, sizeof buf, r);
  if (rd && rd->routes != r->routes)
    {
      cli_routes (part, sizeof part, rd);
      snprintf (buf + strlen (buf), sizeof buf - strlen (buf), ";d:%s", part);
    }
  if (ro2)
    {
      cli_routes (part, sizeof part, ro2);
      snprintf (buf + strlen (buf), sizeof buf - strlen (buf), ";order2:%s",
                part);
    }
  if (rp && rp->routes)
    {
      cli_routes (part, sizeof part, rp);
      snprintf (buf + strlen (buf), sizeof buf - strlen (buf), ";paper:%s",
                part);
    }
  return dup_str (buf);
}

/* The basis column: the standard of P2 (the weakest of those beside). */
static char *
basis_str (int basis)
{
  const char *b = adh_strip_basis_name (basis);
  return dup_str (b ? b : "");
}

static char *
count_str (long v)
{
  char buf[32];
  snprintf (buf, sizeof buf, "%ld", v);
  return dup_str (buf);
}

static int row_plain (row_t *row, load_args *g, const mpq_t a,
                      const adh_ball *aball);

/* The row of the inclined load at a; with --load, at the a that gives
   P2 = P (a and b solved, P1 = L P exactly). */
static int
row_shear (row_t *row, load_args *g, const mpq_t a_given)
{
  adh_ball b, P1, P2, x, q, ab;
  adh_strip_result r;
  int D = g->digits, st;
  mpq_t a;

  memset (row, 0, sizeof *row);
  /* exact values (a, P, L P) at the digits printed */
  adh_ball_init (&b, 64);
  adh_ball_init (&P1, adh_digits_to_bits (D) + 32);
  adh_ball_init (&P2, adh_digits_to_bits (D) + 32);
  adh_ball_init (&x, 64);
  adh_ball_init (&q, adh_digits_to_bits (D) + 32);
  adh_ball_init (&ab, adh_digits_to_bits (D) + 32);
  mpq_init (a);
  if (g->load)
    {
      st = adh_strip_solve_inclined (&ab, &b, &r, g->pb, g->qL, g->qP, D);
      mpfr_get_q (a, ab.mid);
      adh_ball_set_q (&P2, g->qP);
      adh_ball_mul_q (&P1, &P2, g->qL);
    }
  else
    {
      mpq_set (a, a_given);
      adh_ball_set_q (&ab, a);
      st = adh_strip_inclined (&b, &P1, &P2, &r, g->pb, g->qL, a, D);
    }
  if (st == ADH_OK && adh_strip_get_model (g->pb) != ADH_STRIP_HALFPLANE)
    {
      mpq_t eta, h;
      mpq_inits (eta, h, (mpq_ptr) 0);
      st = adh_strip_load (&x, NULL, g->pb, ADH_STRIP_MU_A, a, D);
      adh_parse_rational (h, g->s.h);
      mpq_div (eta, a, h);
      adh_ball_set_q (&q, eta);
      row->cell[C_ETA] = ball_str (&q, D);
      row->cell[C_MU_A] = ball_str (&x, D);
      mpq_clears (eta, h, (mpq_ptr) 0);
    }
  if (st == ADH_OK)
    {
      row->cell[C_A] = ball_str (&ab, D);
      row->cell[C_B] = ball_str (&b, D);
      /* P1 = L P2 is 0 exactly at L = 0 */
      row->cell[C_P1] = mpq_sgn (g->qL) ? ball_str (&P1, D)
        : dup_str ("0");
      row->cell[C_P2] = ball_str (&P2, D);
      row->cell[C_METHOD] = method_str (&r, NULL, NULL, NULL);
      row->cell[C_BASIS] = basis_str (r.basis);
    }
  adh_ball_clear (&b);
  adh_ball_clear (&P1);
  adh_ball_clear (&P2);
  adh_ball_clear (&x);
  adh_ball_clear (&q);
  adh_ball_clear (&ab);
  mpq_clear (a);
  return st;
}

/* The row at a (the inverse's a given as a ball). */
static int
row_at (row_t *row, load_args *g, const mpq_t a, const adh_ball *aball)
{
  if (g->shear)
    return row_shear (row, g, a);
  return row_plain (row, g, a, aball);
}

/* The row of the symmetric load at a. */
static int
row_plain (row_t *row, load_args *g, const mpq_t a, const adh_ball *aball)
{
  adh_strip_model model = adh_strip_get_model (g->pb);
  adh_ball P2, hp, ratio, x, P2o, P2p, d, S;
  adh_strip_result r, ro2, rp, rd;
  int D = g->digits, st;
  mpq_t eta;

  memset (row, 0, sizeof *row);
  memset (&ro2, 0, sizeof ro2);
  memset (&rp, 0, sizeof rp);
  adh_ball_init (&P2, 64);
  adh_ball_init (&hp, 64);
  adh_ball_init (&ratio, 64);
  adh_ball_init (&x, 64);
  adh_ball_init (&P2o, 64);
  adh_ball_init (&P2p, 64);
  adh_ball_init (&d, 64);
  adh_ball_init (&S, 64);
  memset (&rd, 0, sizeof rd);
  mpq_init (eta);
  if ((st = adh_strip_load (&P2, &r, g->pb, ADH_STRIP_P2, a, D)) != ADH_OK
      || (st = adh_strip_load (&ratio, NULL, g->pb, ADH_STRIP_RATIO, a, D))
         != ADH_OK
      || (st = adh_strip_load (&hp, NULL, g->pb, ADH_STRIP_P2_HALFPLANE, a,
                               D)) != ADH_OK)
    goto out;
  if (model != ADH_STRIP_HALFPLANE
      && ((model != ADH_STRIP_STRIP
           && (st = adh_strip_load (&x, NULL, g->pb, ADH_STRIP_MU_A, a, D))
              != ADH_OK)
          || (st = adh_strip_load (&d, &rd, g->pb, ADH_STRIP_APPROACH, a, D))
             != ADH_OK
          || (st = adh_strip_load (&S, NULL, g->pb, ADH_STRIP_STIFFNESS, a,
                                   D)) != ADH_OK))
    goto out;
  if (g->o2 && (st = adh_strip_load (&P2o, &ro2, g->o2, ADH_STRIP_P2, a, D))
      != ADH_OK)
    goto out;
  /* beside the strip, (1.4) where it answers (its refusal empties the
     column, it fails nothing) */
  if (g->paper && adh_strip_load (&P2p, &rp, g->paper, ADH_STRIP_P2, a, D)
      != ADH_OK)
    memset (&rp, 0, sizeof rp);
  {
    /* the exact a and a/h */
    adh_ball q;
    adh_ball_init (&q, adh_digits_to_bits (D) + 32);
    if (aball)
      row->cell[C_A] = ball_str (aball, D);
    else
      {
        adh_ball_set_q (&q, a);
        row->cell[C_A] = ball_str (&q, D);
      }
    if (model != ADH_STRIP_HALFPLANE)
      {
        mpq_t h;
        mpq_init (h);
        adh_parse_rational (h, g->s.h);
        mpq_div (eta, a, h);
        mpq_clear (h);
        adh_ball_set_q (&q, eta);
        row->cell[C_ETA] = ball_str (&q, D);
        row->eta = mpq_get_d (eta);
      }
    adh_ball_clear (&q);
  }
  row->cell[C_P2] = ball_str (&P2, D);
  row->cell[C_P2_HP] = ball_str (&hp, D);
  row->cell[C_RATIO] = ball_str (&ratio, D);
  row->ratio = mpfr_get_d (ratio.mid, MPFR_RNDN);
  row->P2 = mpfr_get_d (P2.mid, MPFR_RNDN);
  if (model != ADH_STRIP_HALFPLANE)
    {
      mpfr_t law;
      if (model != ADH_STRIP_STRIP)
        row->cell[C_MU_A] = ball_str (&x, D);
      row->cell[C_D] = ball_str (&d, D);
      row->cell[C_STIFF] = ball_str (&S, D);
      row->d = mpfr_get_d (d.mid, MPFR_RNDN);
      mpfr_init2 (law, 64);
      /* the law is drawn beside the curve, and only there */
      row->law = g->curve && adh_strip_estimate (law, g->pb,
                                                 ADH_STRIP_APPROACH_LAW, a)
                             == ADH_OK ? mpfr_get_d (law, MPFR_RNDN) : NAN;
      mpfr_clear (law);
    }
  row->cell[C_TERMS] = count_str (r.terms);
  row->cell[C_K] = count_str (r.K);
  row->cell[C_MODEL_ERROR] = model == ADH_STRIP_PAPER
    ? estimate_str (g->pb, ADH_STRIP_MODEL_ERROR, a) : dup_str ("");
  row->model_rel = row->cell[C_MODEL_ERROR][0]
    ? atof (row->cell[C_MODEL_ERROR]) / mpfr_get_d (P2.mid, MPFR_RNDN) : 0;
  if (adh_strip_get_closed_form (g->pb) > 0)
    row->cell[C_PUNCH] = estimate_str (g->pb, ADH_STRIP_PUNCH_DEVIATION, a);
  if (g->o2)
    {
      row->cell[C_P2_O2] = ball_str (&P2o, D);
      row->cell[C_O2_CHANGE] = change_str (&P2o, &P2);
    }
  if (g->paper)
    {
      row->cell[C_P2_PAPER] = rp.routes ? ball_str (&P2p, D) : dup_str ("");
      row->cell[C_PAPER_CHANGE] = rp.routes ? change_str (&P2p, &P2)
        : dup_str ("");
    }
  row->cell[C_METHOD] = method_str (&r, g->o2 ? &ro2 : NULL,
                                    g->paper ? &rp : NULL,
                                    rd.routes ? &rd : NULL);
  {
    /* the weakest standard of the columns printed */
    int b = r.basis;
    if (g->o2 && ro2.basis > b)
      b = ro2.basis;
    if (rd.routes && rd.basis > b)
      b = rd.basis;
    row->cell[C_BASIS] = basis_str (b);
  }
out:
  adh_ball_clear (&P2);
  adh_ball_clear (&hp);
  adh_ball_clear (&ratio);
  adh_ball_clear (&x);
  adh_ball_clear (&P2o);
  adh_ball_clear (&P2p);
  adh_ball_clear (&d);
  adh_ball_clear (&S);
  mpq_clear (eta);
  return st;
}

static void
row_clear (row_t *row)
{
  for (int j = 0; j < NCOL; j++)
    free (row->cell[j]);
}

static const char *
cell (const row_t *r, int c)
{
  return r->cell[c] ? r->cell[c] : "";
}

static void
write_csv (FILE *fp, const row_t *rows, long n, const load_args *g)
{
  for (int j = 0; j < g->ncol; j++)
    fprintf (fp, "%s%s", j ? "," : "", col_name[g->col[j]]);
  fputc ('\n', fp);
  for (long i = 0; i < n; i++)
    for (int j = 0; j < g->ncol; j++)
      fprintf (fp, "%s%s", cell (&rows[i], g->col[j]),
               j + 1 < g->ncol ? "," : "\n");
}

static void
write_json (FILE *fp, const row_t *rows, long n, const load_args *g)
{
  fputs ("{\n  \"problem\": \"", fp);
  fputs (g->desc, fp);
  fprintf (fp, "\",\n  \"digits\": %d,\n  \"rows\": [\n", g->digits);
  for (long i = 0; i < n; i++)
    {
      fputs ("    {", fp);
      for (int j = 0; j < g->ncol; j++)
        {
          int c = g->col[j];
          /* counts as JSON numbers, values as strings */
          if (c == C_TERMS || c == C_K)
            fprintf (fp, "%s\"%s\": %s", j ? ", " : "", col_name[c],
                     cell (&rows[i], c));
          else
            fprintf (fp, "%s\"%s\": \"%s\"", j ? ", " : "", col_name[c],
                     cell (&rows[i], c));
        }
      fprintf (fp, "}%s\n", i + 1 < n ? "," : "");
    }
  fputs ("  ]\n}\n", fp);
}

static int
run (load_args *g)
{
  long n = g->a ? g->count : 1;
  row_t *rows = calloc ((size_t) n, sizeof *rows);
  double *x = malloc ((size_t) n * sizeof *x), *y = malloc ((size_t) n * sizeof *y);
  double *y2 = malloc ((size_t) n * sizeof *y2);
  int st = CLI_OK, s = ADH_OK;
  char title[320];
  cli_out o, op;
  mpq_t a;

  mpq_init (a);
  if (rows == NULL || x == NULL || y == NULL || y2 == NULL)
    {
      cli_error ("out of memory");
      st = CLI_RUNTIME;
      goto out;
    }
  if (!g->a && g->shear)
    s = row_shear (&rows[0], g, a);
  else if (!g->a)
    {
      adh_ball ab;
      adh_strip_result r;
      adh_ball_init (&ab, 64);
      s = adh_strip_solve (&ab, &r, g->pb, g->load ? ADH_STRIP_P2
                           : ADH_STRIP_APPROACH, g->qP, g->digits);
      if (s == ADH_OK)
        {
          mpfr_get_q (a, ab.mid);
          s = row_at (&rows[0], g, a, &ab);
        }
      adh_ball_clear (&ab);
    }
  else
    for (long i = 0; i < n && s == ADH_OK; i++)
      {
        a_value (a, g, i);
        s = row_at (&rows[i], g, a, NULL);
      }
  if (s != ADH_OK)
    {
      /* the library's message names the point and the reason */
      cli_library_error (s);
      st = s == ADH_ENOMEM || s == ADH_ELIMIT || s == ADH_EPREC ? CLI_RUNTIME
        : CLI_USAGE;
      goto out;
    }
  for (long i = 0; i < n; i++)
    if (g->curve)
      x[i] = rows[i].d, y[i] = rows[i].P2, y2[i] = rows[i].law;
    else
      x[i] = rows[i].eta, y[i] = rows[i].ratio;
  /* the table and the plot are committed together, or neither */
  if ((st = cli_out_open (&o, g->out)) == CLI_OK
      && g->plot && (st = cli_out_open (&op, g->plot)) != CLI_OK)
    cli_out_abort (&o);
  if (st == CLI_OK)
    {
      cli_plot pl = { title, "a/h", "P2 / P2_halfplane", 1, { "load ratio" },
                      n, x, { y } };
      cli_plot pc = { title, "d (approach)", "P2 (load)", 2,
                      { "the model's curve",
                        "thick-strip law (P2/m)(ln(h/a) + C + C1 a/h)" },
                      n, x, { y, y2 } };
      snprintf (title, sizeof title, g->curve
                ? "load against approach: %s" : "P2 / P2_halfplane against "
                "a/h: %s", g->desc);
      if (g->format == CLI_FMT_JSON)
        write_json (o.fp, rows, n, g);
      else
        write_csv (o.fp, rows, n, g);
      if (g->plot)
        cli_plot_emit (g->curve ? &pc : &pl, op.fp);
      st = cli_out_commit2 (&o, g->plot ? &op : NULL);
    }
  /* after the output: a failure says one thing, not a warning too */
  for (long i = 0; st == CLI_OK && i < n; i++)
    if (rows[i].model_rel > 0
        && !(rows[i].model_rel < fabs (rows[i].ratio - 1)))
      {
        cli_error ("warning: at a/h = %.4g model_error (%.2g %% of P2, the "
                   "O((a/h)^2) term that (1.2) drops) is not below the strip "
                   "correction |P2/P2_halfplane - 1| = %.2g %%: the digits "
                   "are those of (1.4), which does not resolve the thickness "
                   "effect there (see --order 2)", rows[i].eta,
                   100 * rows[i].model_rel, 100 * fabs (rows[i].ratio - 1));
        break;
      }
out:
  for (long i = 0; rows && i < n; i++)
    row_clear (&rows[i]);
  free (rows);
  free (x);
  free (y);
  free (y2);
  mpq_clear (a);
  return st;
}

int
cli_load (int argc, char **argv)
{
  static const struct option opts[] = {
    CLI_STRIP_OPTIONS,
    {"a", required_argument, NULL, 'a'},
    {"load", required_argument, NULL, 'P'},
    {"approach", required_argument, NULL, 'D' + 256},
    {"shear", required_argument, NULL, 'S' + 256},
    {"plot-kind", required_argument, NULL, 'k' + 256},
    {"digits", required_argument, NULL, 'd'},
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
  g.s.order = 1;
  mpq_inits (g.qP, g.a0, g.a1, g.qL, (mpq_ptr) 0);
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
        case 'D' + 256: g.approach = optarg; break;
        case 'S' + 256: g.shear = optarg; break;
        case 'k' + 256: g.plot_kind = optarg; break;
        case 'o': g.out = optarg; break;
        case 'p': g.plot = optarg; break;
        case 'd':
          /* the syntax here; the range is the library's */
          st = cli_parse_long (&digits, "--digits", optarg, 0, INT_MAX);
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
  mpq_clears (g.qP, g.a0, g.a1, g.qL, (mpq_ptr) 0);
  adh_strip_free (g.pb);
  adh_strip_free (g.o2);
  adh_strip_free (g.paper);
  return st;
}
