/* header.c -- adhcoef header: the tables as a C header. */
#include <errno.h>
#include <getopt.h>
#include <stdlib.h>
#include <string.h>
#include "cli.h"
#include "adhcoef_emit.h"

#define HEADER_NMAX_LIMIT 1000000L

static const struct
{
  const char *name;
  unsigned bit;
} type_names[] = {
  { "float", ADH_TYPE_FLOAT },
  { "double", ADH_TYPE_DOUBLE },
  { "long-double", ADH_TYPE_LONG_DOUBLE },
  { "float128", ADH_TYPE_FLOAT128 },
  { "decimal", ADH_TYPE_DECIMAL },
};
#define NTYPES (sizeof type_names / sizeof type_names[0])

static void
header_usage (FILE *fp)
{
  fputs ("Usage: adhcoef header (--nu X [--plane-stress] | --kappa K | --tau T)\n"
         "                      --nmax N --type TYPE [--type TYPE...] [--digits D]\n"
         "                      [--prefix P] [--scaled] [-o FILE]\n"
         "\n"
         "Write a C header with the tables gamma_n, delta_n (n = 0..N), A_n^0,\n"
         "r_k, A_k^+, every entry correctly rounded to nearest in its type.\n"
         "\n"
         "  --type TYPE   float, double, long-double (x87 80-bit), float128\n"
         "                (IEEE binary128) or decimal (strings); repeat or\n"
         "                separate with commas for several\n"
         "  --digits D    digits of the decimal strings (required with decimal)\n"
         "  --prefix P    a C identifier (default adh): P_gamma, P_H, ...\n"
         "  --scaled      tables that leave a type's range as { m, e },\n"
         "                value = m 2^e; without it such a request is refused\n"
         "  --nmax N      0 <= N <= 1000000\n"
         "  -o FILE       write FILE atomically instead of standard output\n",
         fp);
}

static int
parse_types (unsigned *types, const char *s)
{
  char buf[64];
  const char *p = s;

  if (!cli_list_wellformed (s))
    goto bad;
  while (*p)
    {
      size_t n = strcspn (p, ",");
      size_t i;
      if (n == 0 || n >= sizeof buf)
        goto bad;
      memcpy (buf, p, n);
      buf[n] = '\0';
      for (i = 0; i < NTYPES; i++)
        if (strcmp (buf, type_names[i].name) == 0)
          break;
      if (i == NTYPES)
        goto bad;
      *types |= type_names[i].bit;
      p += n;
      if (*p == ',')
        p++;
    }
  return CLI_OK;
bad:
  cli_error ("--type: '%s' is not one of float, double, long-double, "
             "float128, decimal", cli_echo (s));
  return CLI_USAGE;
}

static int
valid_identifier (const char *s)
{
  if (!((*s >= 'a' && *s <= 'z') || (*s >= 'A' && *s <= 'Z') || *s == '_'))
    return 0;
  for (; *s; s++)
    if (!((*s >= 'a' && *s <= 'z') || (*s >= 'A' && *s <= 'Z') || *s == '_'
          || (*s >= '0' && *s <= '9')))
      return 0;
  return 1;
}

static const char *
type_name (unsigned bit)
{
  for (size_t i = 0; i < NTYPES; i++)
    if (type_names[i].bit == bit)
      return type_names[i].name;
  return "?";
}

/* The canonical command line, for the banner: the material as an exact
   rational, the types in a fixed order, no output path. */
static char *
canonical_command (const adh_material *m, long nmax, unsigned types,
                   int digits, const char *prefix, int scaled)
{
  char *q = NULL, *cmd;
  size_t len;
  const char *flag = m->input == ADH_INPUT_NU ? "--nu"
    : m->input == ADH_INPUT_KAPPA ? "--kappa" : "--tau";

  gmp_asprintf (&q, "%Qd", m->given);
  len = strlen (q) + strlen (prefix) + 256;
  cmd = (char *) malloc (len);
  if (cmd == NULL)
    return NULL;
  snprintf (cmd, len, "adhcoef header %s %s%s --nmax %ld", flag, q,
            m->plane == ADH_PLANE_STRESS ? " --plane-stress" : "", nmax);
  for (size_t i = 0; i < NTYPES; i++)
    if (types & type_names[i].bit)
      {
        strcat (cmd, " --type ");
        strcat (cmd, type_names[i].name);
      }
  if (types & ADH_TYPE_DECIMAL)
    snprintf (cmd + strlen (cmd), len - strlen (cmd), " --digits %d", digits);
  snprintf (cmd + strlen (cmd), len - strlen (cmd), " --prefix %s%s", prefix,
            scaled ? " --scaled" : "");
  {
    void (*freefunc) (void *, size_t);
    mp_get_memory_functions (NULL, NULL, &freefunc);
    freefunc (q, strlen (q) + 1);
  }
  return cmd;
}

int
cli_header (int argc, char **argv)
{
  static const struct option opts[] = {
    CLI_MATERIAL_OPTIONS,
    {"nmax", required_argument, NULL, 'N'},
    {"digits", required_argument, NULL, 'D'},
    {"type", required_argument, NULL, 'T'},
    {"prefix", required_argument, NULL, 'p'},
    {"scaled", no_argument, NULL, 'S'},
    {"output", required_argument, NULL, 'o'},
    {"help", no_argument, NULL, 'h'},
    {NULL, 0, NULL, 0}
  };
  cli_once once;
  cli_material flags = {NULL, NULL, NULL, 0};
  const char *nmax_s = NULL, *digits_s = NULL, *out_path = NULL,
    *prefix = "adh";
  adh_header_options opt;
  adh_header_failure fail;
  adh_material m;
  cli_out out;
  long nmax, digits = 0;
  unsigned types = 0;
  int ch, st, scaled = 0;
  char *cmd;

  cli_once_init (&once, "header", opts, "T");
  opterr = 0;
  while ((ch = cli_getopt (&once, argc, argv, ":o:h")) != -1)
    switch (ch)
      {
      case 'N': nmax_s = optarg; break;
      case 'D': digits_s = optarg; break;
      case 'p': prefix = optarg; break;
      case 'S': scaled = 1; break;
      case 'o': out_path = optarg; break;
      case 'T':
        if (parse_types (&types, optarg) != CLI_OK)
          return CLI_USAGE;
        break;
      case 'h': header_usage (stdout); return CLI_OK;
      default:
        if (!cli_material_option (&flags, ch, optarg))
          return cli_option_error ("header", ch, argv);
      }
  if (cli_no_operands ("header", argc, argv) != CLI_OK)
    return CLI_USAGE;
  if (nmax_s == NULL || types == 0)
    {
      cli_error ("header: %s is required", nmax_s ? "--type" : "--nmax");
      return CLI_USAGE;
    }
  if (cli_parse_long (&nmax, "--nmax", nmax_s, 0, HEADER_NMAX_LIMIT))
    return CLI_USAGE;
  if ((types & ADH_TYPE_DECIMAL) && digits_s == NULL)
    {
      cli_error ("header: --type decimal needs --digits");
      return CLI_USAGE;
    }
  if (digits_s && !(types & ADH_TYPE_DECIMAL))
    {
      cli_error ("header: --digits goes with --type decimal");
      return CLI_USAGE;
    }
  if (digits_s && cli_parse_long (&digits, "--digits", digits_s, 1, 10000))
    return CLI_USAGE;
  if (!valid_identifier (prefix) || strlen (prefix) > 64)
    {
      cli_error ("--prefix: '%s' is not a C identifier of at most 64 "
                 "characters", cli_echo (prefix));
      return CLI_USAGE;
    }
  adh_material_init (&m);
  if (cli_material_resolve (&m, &flags) != CLI_OK)
    {
      adh_material_clear (&m);
      return CLI_USAGE;
    }
  cmd = canonical_command (&m, nmax, types, (int) digits, prefix, scaled);
  if (cmd == NULL || cli_out_open (&out, out_path) != CLI_OK)
    {
      free (cmd);
      adh_material_clear (&m);
      return CLI_RUNTIME;
    }
  setvbuf (out.fp, NULL, _IOFBF, 1 << 20);
  opt.types = types;
  opt.digits = (int) digits;
  opt.prefix = prefix;
  opt.scaled = scaled;
  opt.command = cmd;
  st = adh_header_write (out.fp, &m, nmax, &opt, &fail);
  free (cmd);
  adh_material_clear (&m);
  if (st == ADH_OK && ferror (out.fp))
    st = ADH_EIO;
  if (st != ADH_OK)
    {
      int err = errno;
      const char *dest = cli_out_name (&out);
      cli_out_abort (&out);
      if (st == ADH_ERANGE && fail.table != NULL)
        cli_error ("header: %s at n = %ld is outside the range of %s; the "
                   "largest --nmax that fits is %ld (or use --scaled)",
                   fail.table, fail.n, type_name (fail.type), fail.nmax_fit);
      else if (st == ADH_EIO)
        cli_error ("cannot write '%s': %s", dest, strerror (err));
      else
        return cli_report_status (st, -1, "header");
      return CLI_RUNTIME;
    }
  return cli_out_commit (&out);
}
