/* check.c -- adhcoef check: audit the engine with independent methods.

   The audit itself is adh_audit_run (src/audit/, adhcoef_audit.h):
   quadrature of gamma_n, delta_n, the Casoratian invariant, the two
   forms of A_k^+, and the residuals of (2.16) and (2.28).  This file
   parses the options and prints the report as a table of what was
   checked and the worst discrepancy of each; exit status 1 if anything
   fails. */
#include <getopt.h>
#include "cli.h"
#include "adhcoef_audit.h"

static void
print_check (const adh_audit_check *r)
{
  printf ("%-34s %8ld  %10.3g %-10s at %-8ld %s%s\n", r->name, r->cases,
          r->worst, r->unit, r->where, r->fails ? "FAIL" : "ok", r->note);
}

static void
check_usage (FILE *fp)
{
  fputs ("Usage: adhcoef check (--nu X [--plane-stress] | --kappa K | --tau T)\n"
         "                     --nmax N --digits D\n"
         "\n"
         "Audit the verified values with methods independent of the engine:\n"
         "quadrature of the integrals (n <= 30 and a log-spaced sample up to\n"
         "N), the invariant (k+1)(gamma_k gamma_{k+1} + delta_k delta_{k+1})\n"
         "= delta_0 for every k <= N, the two forms of A_k^+, and the\n"
         "integral equations (2.16) and (2.28).  Exit status 1 on any failure.\n"
         "  --nmax N     1 <= N <= 1000000\n"
         "  --digits D   1 <= D <= 2000 (quadrature costs grow like D^2)\n", fp);
}

int
cli_check (int argc, char **argv)
{
  static const struct option opts[] = {
    CLI_MATERIAL_OPTIONS,
    {"nmax", required_argument, NULL, 'N'},
    {"digits", required_argument, NULL, 'D'},
    {"help", no_argument, NULL, 'h'},
    {NULL, 0, NULL, 0}
  };
  cli_once once;
  cli_material flags = {NULL, NULL, NULL, 0};
  const char *nmax_s = NULL, *digits_s = NULL;
  adh_material m;
  adh_audit_report rep;
  long nmax, digits;
  int ch, st;

  cli_once_init (&once, "check", opts, NULL);
  opterr = 0;
  while ((ch = cli_getopt (&once, argc, argv, ":h")) != -1)
    switch (ch)
      {
      case 'N': nmax_s = optarg; break;
      case 'D': digits_s = optarg; break;
      case 'h': check_usage (stdout); return CLI_OK;
      default:
        if (!cli_material_option (&flags, ch, optarg))
          return cli_option_error ("check", ch, argv);
      }
  if (cli_no_operands ("check", argc, argv) != CLI_OK)
    return CLI_USAGE;
  if (nmax_s == NULL || digits_s == NULL)
    {
      cli_error ("check: %s is required", nmax_s ? "--digits" : "--nmax");
      return CLI_USAGE;
    }
  if (cli_parse_long (&nmax, "--nmax", nmax_s, 1, ADH_AUDIT_NMAX_LIMIT)
      || cli_parse_long (&digits, "--digits", digits_s, 1,
                         ADH_AUDIT_DIGITS_LIMIT))
    return CLI_USAGE;
  adh_material_init (&m);
  if (cli_material_resolve (&m, &flags) != CLI_OK)
    {
      adh_material_clear (&m);
      return CLI_USAGE;
    }
  st = adh_audit_run (&rep, &m, nmax, (int) digits);
  if (st != ADH_OK)
    {
      adh_material_clear (&m);
      return cli_report_status (st, -1, "check");
    }
  printf ("adhcoef check: ");
  cli_material_describe (stdout, &m);
  printf (", N = %ld, %ld digits\n\n", nmax, digits);
  printf ("%-34s %8s  %10s %-10s %-11s %s\n", "check", "cases", "worst", "",
          "", "result");
  for (int k = 0; k < ADH_AUDIT_NCHECKS; k++)
    print_check (&rep.check[k]);
  adh_material_clear (&m);
  printf ("\n%s\n", rep.failed ? "FAILED" : "all checks passed");
  return rep.failed ? CLI_RUNTIME : CLI_OK;
}
