/* values.c -- adhcoef values: the verified table as CSV, JSON or text. */
#include <errno.h>
#include <getopt.h>
#include <stdlib.h>
#include <string.h>
#include "cli.h"


typedef struct
{
  FILE *fp;
  const adh_material *m;
  int digits, format;
  long nmax, last_n;
  int io_errno;  /* errno of a failed write */
  char *buf[8];  /* gamma, delta, A0, r, Aplus, tau, delta0, gamma0 */
  adh_pow10 *pow[8];  /* one cache per column */
} values_ctx;

static void
values_usage (FILE *fp)
{
  fputs ("Usage: adhcoef values (--nu X [--plane-stress] | --kappa K | --tau T)\n"
         "                      --nmax N --digits D [--format csv|json|text] [-o FILE]\n"
         "\n"
         "Print gamma_n, delta_n (n = 0..N), A_n^0 (n >= 1), r_k and A_k^+ (odd\n"
         "k >= 3), each correctly rounded to nearest with D significant digits\n"
         "and verified.  Numbers are exact: 0.3 and 3/10 both mean 3/10.\n"
         "\n"
         "  --nu X          Poisson's ratio, -1 < X <= 1/2 (plane strain)\n"
         "  --plane-stress  with --nu: kappa = (3 - nu)/(1 + nu)\n"
         "  --kappa K       1 <= K <= 1e8\n"
         "  --tau T         0 <= T <= 6\n"
         "  --nmax N        0 <= N <= 100000000\n"
         "  --digits D      1 <= D <= 100000 (and N * D <= 1e10)\n"
         "  --format F      csv (default), json or text\n"
         "  -o FILE         write FILE atomically instead of standard output\n",
         fp);
}

/* Format every value of a row; ADH_EROUND if any cannot be decided yet,
   before anything of the row is written. */
static int
format_row (values_ctx *c, const adh_row *row)
{
  const adh_ball *col[8] = { &row->gamma, &row->delta, NULL, NULL, NULL,
                            NULL, NULL, NULL };
  int st = ADH_OK;

  if (row->has_A0)
    col[2] = &row->A0;
  if (row->has_rk)
    col[3] = &row->r, col[4] = &row->Aplus;
  if (row->n == 0)
    col[5] = row->tau, col[6] = row->delta0, col[7] = row->gamma0;
  for (int i = 0; i < 8 && st == ADH_OK; i++)
    if (col[i] == NULL)
      c->buf[i][0] = '\0';
    else
      st = adh_ball_get_str_cached (c->buf[i], col[i], c->digits, c->pow[i]);
  return st;
}

static void
json_value (FILE *fp, const char *name, const char *v, int last)
{
  if (*v)
    fprintf (fp, "\"%s\": \"%s\"%s", name, v, last ? "" : ", ");
  else
    fprintf (fp, "\"%s\": null%s", name, last ? "" : ", ");
}

static void
write_header (values_ctx *c)
{
  FILE *fp = c->fp;
  const adh_material *m = c->m;

  if (c->format == CLI_FMT_CSV)
    {
      fputs ("n,gamma,delta,A0,r,Aplus\n", fp);
      return;
    }
  if (c->format == CLI_FMT_TEXT)
    {
      fputs ("# adhcoef values: ", fp);
      cli_material_describe (fp, m);
      fprintf (fp, ", %d digits, verified and correctly rounded\n", c->digits);
      fprintf (fp, "tau     = %s\ndelta_0 = %s\ngamma_0 = %s\n", c->buf[5],
               c->buf[6], c->buf[7]);
      return;
    }
  fprintf (fp, "{\n  \"adhcoef\": \"%s\", \"mpfr\": \"%s\", \"gmp\": \"%s\",\n",
           adh_version (), mpfr_get_version (), gmp_version);
  gmp_fprintf (fp, "  \"input\": \"%s\", \"value\": \"%Qd\", \"plane\": \"%s\",\n",
               m->input == ADH_INPUT_NU ? "nu"
               : m->input == ADH_INPUT_KAPPA ? "kappa" : "tau", m->given,
               m->plane == ADH_PLANE_STRESS ? "stress" : "strain");
  if (m->kappa_exact)
    gmp_fprintf (fp, "  \"kappa\": \"%Qd\", \"chi\": \"%Qd\",\n", m->kappa,
                 m->chi);
  else
    fputs ("  \"kappa\": null, \"chi\": null,\n", fp);
  fprintf (fp, "  \"digits\": %d, \"nmax\": %ld,\n", c->digits, c->nmax);
  fprintf (fp, "  \"tau\": \"%s\", \"delta0\": \"%s\", \"gamma0\": \"%s\",\n",
           c->buf[5], c->buf[6], c->buf[7]);
  fputs ("  \"rows\": [\n", fp);
}

static void
write_row (values_ctx *c, long n)
{
  FILE *fp = c->fp;
  char **b = c->buf;

  if (c->format == CLI_FMT_CSV)
    fprintf (fp, "%ld,%s,%s,%s,%s,%s\n", n, b[0], b[1], b[2], b[3], b[4]);
  else if (c->format == CLI_FMT_TEXT)
    {
      fprintf (fp, "n = %ld\n  gamma = %s\n  delta = %s\n", n, b[0], b[1]);
      if (*b[2])
        fprintf (fp, "  A0    = %s\n", b[2]);
      if (*b[3])
        fprintf (fp, "  r     = %s\n  Aplus = %s\n", b[3], b[4]);
    }
  else
    {
      fprintf (fp, "    {\"n\": %ld, ", n);
      json_value (fp, "gamma", b[0], 0);
      json_value (fp, "delta", b[1], 0);
      json_value (fp, "A0", b[2], 0);
      json_value (fp, "r", b[3], 0);
      json_value (fp, "Aplus", b[4], 1);
      fputs (n == c->nmax ? "}\n  ]\n}\n" : "},\n", fp);
    }
}

static int
values_row (void *ctx, const adh_row *row)
{
  values_ctx *c = (values_ctx *) ctx;
  int st;

  c->last_n = row->n;
  st = format_row (c, row);
  if (st != ADH_OK)
    return st;
  if (row->n == 0)
    write_header (c);
  write_row (c, row->n);
  if (ferror (c->fp))
    {
      c->io_errno = errno;
      return ADH_EIO;
    }
  return ADH_OK;
}

int
cli_values (int argc, char **argv)
{
  static const struct option opts[] = {
    CLI_MATERIAL_OPTIONS,
    {"nmax", required_argument, NULL, 'N'},
    {"digits", required_argument, NULL, 'D'},
    {"format", required_argument, NULL, 'f'},
    {"output", required_argument, NULL, 'o'},
    {"help", no_argument, NULL, 'h'},
    {NULL, 0, NULL, 0}
  };
  cli_once once;
  cli_material flags = {NULL, NULL, NULL, 0};
  const char *nmax_s = NULL, *digits_s = NULL, *out_path = NULL;
  values_ctx c;
  adh_material m;
  cli_out out;
  long nmax, digits;
  int ch, st, i;

  memset (&c, 0, sizeof c);
  c.format = CLI_FMT_CSV;
  cli_once_init (&once, "values", opts, NULL);
  opterr = 0;
  while ((ch = cli_getopt (&once, argc, argv, ":o:h")) != -1)
    switch (ch)
      {
      case 'N': nmax_s = optarg; break;
      case 'D': digits_s = optarg; break;
      case 'o': out_path = optarg; break;
      case 'f':
        if (cli_parse_format (&c.format, optarg) != CLI_OK)
          return CLI_USAGE;
        break;
      case 'h': values_usage (stdout); return CLI_OK;
      default:
        if (!cli_material_option (&flags, ch, optarg))
          return cli_option_error ("values", ch, argv);
      }
  if (cli_no_operands ("values", argc, argv) != CLI_OK)
    return CLI_USAGE;
  if (nmax_s == NULL || digits_s == NULL)
    {
      cli_error ("values: %s is required", nmax_s ? "--digits" : "--nmax");
      return CLI_USAGE;
    }
  if (cli_parse_long (&nmax, "--nmax", nmax_s, 0, ADH_NMAX_LIMIT)
      || cli_parse_long (&digits, "--digits", digits_s, 1, ADH_DIGITS_LIMIT))
    return CLI_USAGE;
  if ((double) nmax * (double) digits > CLI_TABLE_LIMIT)
    {
      cli_error ("values: --nmax %ld with --digits %ld is too large a table "
                 "(N * D must not exceed 1e10)", nmax, digits);
      return CLI_USAGE;
    }
  adh_material_init (&m);
  if (cli_material_resolve (&m, &flags) != CLI_OK)
    {
      adh_material_clear (&m);
      return CLI_USAGE;
    }
  if (cli_out_open (&out, out_path) != CLI_OK)
    {
      adh_material_clear (&m);
      return CLI_RUNTIME;
    }

  c.fp = out.fp;
  /* Tables are large: write them in big pieces. */
  setvbuf (c.fp, NULL, _IOFBF, 1 << 20);
  c.m = &m;
  c.digits = (int) digits;
  c.nmax = nmax;
  c.last_n = -1;
  for (i = 0; i < 8; i++)
    {
      c.buf[i] = (char *) malloc (ADH_STR_SIZE (digits));
      c.pow[i] = adh_pow10_new ();
      if (c.buf[i] == NULL || c.pow[i] == NULL)
        {
          cli_error ("out of memory");
          return CLI_RUNTIME;
        }
    }
  st = adh_run (&m, nmax, adh_target_bits_for_digits ((int) digits),
                values_row, &c);
  for (i = 0; i < 8; i++)
    {
      free (c.buf[i]);
      adh_pow10_free (c.pow[i]);
    }
  adh_material_clear (&m);
  if (st != ADH_OK)
    {
      const char *dest = cli_out_name (&out);
      cli_out_abort (&out);
      if (st == ADH_EIO)
        {
          cli_error ("cannot write '%s': %s", dest, strerror (c.io_errno));
          return CLI_RUNTIME;
        }
      return cli_report_status (st, c.last_n, "values");
    }
  return cli_out_commit (&out);
}
