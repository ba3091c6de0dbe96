/* strip-args.c -- the options shared by `load` and `stress`: the
   material, the strip (E, h), the punch (R, --closed-form K). */
#include <string.h>
#include "cli.h"
#include "adhcoef_strip.h"

int
cli_parse_positive (mpq_t q, const char *flag, const char *s)
{
  if (adh_parse_rational (q, s) != ADH_OK)
    return cli_number_error (flag, s);
  if (mpq_sgn (q) <= 0)
    {
      cli_error ("%s: '%s' must be positive", flag, cli_echo (s));
      return CLI_USAGE;
    }
  return CLI_OK;
}

void
cli_strip_init (cli_strip *g)
{
  memset (g, 0, sizeof *g);
  adh_material_init (&g->m);
  mpq_inits (g->qE, g->qh, g->qR, (mpq_ptr) 0);
}

void
cli_strip_clear (cli_strip *g)
{
  adh_material_clear (&g->m);
  mpq_clears (g->qE, g->qh, g->qR, (mpq_ptr) 0);
}

int
cli_strip_option (cli_strip *g, int ch, const char *arg, int *st)
{
  if (cli_material_option (&g->mf, ch, arg))
    return 1;
  switch (ch)
    {
    case 'E': g->E = arg; return 1;
    case 'H': g->h = arg; return 1;
    case 'R': g->R = arg; return 1;
    case 'K':
      *st = cli_parse_long (&g->K, "--closed-form", arg, 3, CLI_CLOSED_FORM_LIMIT);
      if (*st == CLI_OK && g->K % 2 == 0)
        {
          cli_error ("--closed-form: K = %ld must be odd (2.27)", g->K);
          *st = CLI_USAGE;
        }
      return 1;
    default:
      return 0;
    }
}

int
cli_strip_resolve (cli_strip *g, const char *cmd)
{
  int st;

  if (g->mf.tau)
    {
      cli_error ("%s: give --nu or --kappa (m = pi E/(2 (1 - nu^2)) needs nu, "
                 "which --tau does not fix)", cmd);
      return CLI_USAGE;
    }
  if ((st = cli_material_resolve (&g->m, &g->mf)) != CLI_OK)
    return st;
  if (g->mf.kappa && mpq_cmp_ui (g->m.kappa, 7, 1) >= 0)
    {
      cli_error ("--kappa: '%s' gives nu = (3 - kappa)/4 <= -1 (plane strain): "
                 "no isotropic material; %s takes 1 <= kappa < 7", cli_echo (g->mf.kappa),
                 cmd);
      return CLI_USAGE;
    }
  if (!g->E || !g->h || !g->R)
    {
      cli_error ("%s: --E, --h and --R are all needed", cmd);
      return CLI_USAGE;
    }
  if ((st = cli_parse_positive (g->qE, "--E", g->E)) != CLI_OK
      || (st = cli_parse_positive (g->qh, "--h", g->h)) != CLI_OK
      || (st = cli_parse_positive (g->qR, "--R", g->R)) != CLI_OK)
    return st;
  return CLI_OK;
}

int
cli_strip_check_eta (const cli_strip *g, const mpq_t a, const char *what,
                     int strip)
{
  mpq_t t;
  int bad;
  mpq_init (t);
  mpq_div (t, a, g->qh);
  bad = strip ? mpq_cmp_ui (t, ADH_SOLVER_ETA_LIMIT, 1) > 0
    : mpq_cmp_ui (t, 1, 1) >= 0;
  if (bad)
    {
      mpfr_t v;
      mpfr_init2 (v, 64);
      mpfr_set_q (v, t, MPFR_RNDN);
      if (strip)
        mpfr_fprintf (stderr, "adhcoef: %s: a/h = %.6Rg > %d: beyond the "
                      "strip solver's reach (h >= a/%d)\n", what, v,
                      ADH_SOLVER_ETA_LIMIT, ADH_SOLVER_ETA_LIMIT);
      else
        mpfr_fprintf (stderr, "adhcoef: %s: a/h = %.6Rg >= 1: the thick-strip "
                      "model (1.3), a/h << 1, does not apply; --model strip "
                      "solves the strip itself up to a/h = %d\n", what, v,
                      ADH_SOLVER_ETA_LIMIT);
      mpfr_clear (v);
    }
  mpq_clear (t);
  return bad ? CLI_USAGE : CLI_OK;
}
