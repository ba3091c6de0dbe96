/* stability.c -- adhcoef stability: digits lost by the recurrences.

   For each arithmetic named, the engine's forward recurrences and
   coefficient formulas run in that arithmetic (library: adh_stepper) and
   every row is compared with the engine's verified values, computed at a
   precision far above all of them.  Streaming: memory does not grow with
   N (the growth law is fitted from running sums). */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "cli.h"
#include "adhcoef_emit.h"

#define STAB_NMAX_LIMIT 10000000L
#define STAB_MAX_RUNS 24
#define STAB_BITS_LIMIT 100000L
/* The cost of a study: N rows of the reference at B bits (the largest
   BITS + 64), each step about B max(1, B/1024) word operations (MPFR's
   multiplication turns superlinear past a few hundred words): 2e9 is a
   minute or so (mpfr:100000 with N = 200; the default types with
   N = 1e7). */
#define STAB_COST_LIMIT 2e9

typedef struct
{
  int arith, form;
  mpfr_prec_t bits;        /* the arithmetic's precision */
  char name[48];           /* e.g. double_diff */
  adh_stepper *s;
  adh_stepper_values v;
  /* summary */
  long half_at, range_at, worst_at;
  double worst_lost, worst_lost_bits;
  double sx, sy, sxx, sxy;  /* least squares of log10 err on log10 n */
  long nfit;
  double last_digits;
  double bucket_dig, bucket_drift;  /* the plot: worst of each K rows */
} run_t;

typedef struct
{
  run_t run[STAB_MAX_RUNS];
  int nruns;
  long nmax, every, last_n;
  FILE *csv, *plot;        /* the CSV, and gnuplot's data */
  mpfr_t t, u, w, ref_d0;   /* w: exact-enough products for the drift */
  int guard_bits;          /* the engine's guard at this N */
} stab_ctx;

static const char *
arith_name (int arith)
{
  static const char *const names[] = { "float", "double", "ldouble",
                                       "float128", "mpfr" };
  return names[arith];
}

/* Parse "float,double,long-double,float128,mpfr:BITS". */
static int
parse_types (stab_ctx *c, const char *s, const int *forms, int nforms)
{
  const char *p = s;
  if (!cli_list_wellformed (s))
    goto bad;
  while (*p)
    {
      size_t n = strcspn (p, ",");
      char buf[64];
      int arith;
      long bits = 0;
      if (n == 0 || n >= sizeof buf)
        goto bad;
      memcpy (buf, p, n);
      buf[n] = '\0';
      if (strcmp (buf, "float") == 0)
        arith = ADH_ARITH_FLOAT;
      else if (strcmp (buf, "double") == 0)
        arith = ADH_ARITH_DOUBLE;
      else if (strcmp (buf, "long-double") == 0)
        arith = ADH_ARITH_LONG_DOUBLE;
      else if (strcmp (buf, "float128") == 0)
        arith = ADH_ARITH_FLOAT128;
      else if (strncmp (buf, "mpfr:", 5) == 0)
        {
          arith = ADH_ARITH_MPFR;
          if (cli_parse_long (&bits, "--types mpfr:BITS", buf + 5, 2,
                              STAB_BITS_LIMIT) != CLI_OK)
            return CLI_USAGE;
        }
      else
        goto bad;
      if (!adh_stepper_available (arith))
        {
          cli_error ("--types: '%s' is not available on this platform", buf);
          return CLI_USAGE;
        }
      for (int f = 0; f < nforms; f++)
        {
          run_t *r;
          if (c->nruns == STAB_MAX_RUNS)
            {
              cli_error ("--types: at most %d arithmetics and forms",
                         STAB_MAX_RUNS);
              return CLI_USAGE;
            }
          r = &c->run[c->nruns++];
          memset (r, 0, sizeof *r);
          r->arith = arith;
          r->form = forms[f];
          r->bits = adh_stepper_precision (arith, (mpfr_prec_t) bits);
          if (arith == ADH_ARITH_MPFR)
            snprintf (r->name, sizeof r->name, "mpfr%ld_%s", bits,
                      forms[f] == ADH_FORM_THREE_TERM ? "3t" : "diff");
          else
            snprintf (r->name, sizeof r->name, "%s_%s", arith_name (arith),
                      forms[f] == ADH_FORM_THREE_TERM ? "3t" : "diff");
          r->half_at = r->range_at = -1;
        }
      p += n;
      if (*p == ',' && *++p == '\0')
        goto bad;
    }
  if (c->nruns > 0)
    return CLI_OK;
bad:
  cli_error ("--types: '%s' is not a list of float, double, long-double, "
             "float128, mpfr:BITS", cli_echo (s));
  return CLI_USAGE;
}

/* |x - ref| / |ref| as a double (0 for equal values; 1 if ref is 0 and x
   is not); non-finite x gives +inf. */
static double
rel_err (stab_ctx *c, const mpfr_t x, const mpfr_t ref)
{
  if (!mpfr_number_p (x))
    return INFINITY;
  if (mpfr_zero_p (ref))
    return mpfr_zero_p (x) ? 0.0 : 1.0;
  mpfr_sub (c->t, x, ref, MPFR_RNDN);
  mpfr_div (c->t, c->t, ref, MPFR_RNDN);
  return fabs (mpfr_get_d (c->t, MPFR_RNDN));
}

static double
digits_of (double err, mpfr_prec_t bits)
{
  double full = (double) bits * 0.30102999566398120;
  if (err <= 0)
    return full;
  double d = -log10 (err);
  return d > full ? full : d < 0 ? 0 : d;
}

/* |(n+1)(g g1 + d d1) - delta_0|/delta_0 of the arithmetic's own values. */
static double
drift (stab_ctx *c, const adh_stepper_values *v, long n)
{
  if (!mpfr_number_p (v->gamma) || !mpfr_number_p (v->gamma1)
      || !mpfr_number_p (v->delta) || !mpfr_number_p (v->delta1))
    return INFINITY;
  mpfr_mul (c->w, v->gamma, v->gamma1, MPFR_RNDN);
  mpfr_fma (c->w, v->delta, v->delta1, c->w, MPFR_RNDN);
  mpfr_mul_ui (c->w, c->w, (unsigned long) n + 1, MPFR_RNDN);
  return rel_err (c, c->w, c->ref_d0);
}

/* O: A_n^0 overflowed, U: underflowed to 0 or a subnormal, N: not a
   number; empty if A_n^0 is a normal number of the arithmetic. */
static const char *
range_flag (const run_t *r, const mpfr_t A, int has)
{
  if (!has || r->arith == ADH_ARITH_MPFR)
    return "";
  if (mpfr_nan_p (A))
    return "N";
  if (mpfr_inf_p (A))
    return "O";
  if (mpfr_zero_p (A))
    return "U";
  {
    mpfr_exp_t e = mpfr_get_exp (A), emin;
    emin = r->arith == ADH_ARITH_FLOAT ? -125 : r->arith == ADH_ARITH_DOUBLE
      ? -1021 : -16381;
    return e < emin ? "U" : "";
  }
}

static void
csv_header (stab_ctx *c)
{
  fputs ("n", c->csv);
  for (int i = 0; i < c->nruns; i++)
    {
      const char *q = c->run[i].name;
      fprintf (c->csv, ",%s_gamma_relerr,%s_delta_relerr,%s_A0_relerr,"
               "%s_digits,%s_A0_digits,%s_lost,%s_drift,%s_flags",
               q, q, q, q, q, q, q, q);
    }
  fputc ('\n', c->csv);
}

static int
stab_row (void *ctx, const adh_row *row)
{
  stab_ctx *c = (stab_ctx *) ctx;
  long n = row->n;
  int write = (n % c->every == 0) || n == c->nmax;

  if (n <= c->last_n)
    return ADH_OK;   /* a row the engine delivered again after refining */
  if (n == 0)
    {
      mpfr_set (c->ref_d0, row->delta0->mid, MPFR_RNDN);
      for (int i = 0; i < c->nruns; i++)
        {
          run_t *r = &c->run[i];
          int st = adh_stepper_new (&r->s, r->arith, r->bits, r->form,
                                    row->tau, row->gamma0, row->delta0);
          if (st != ADH_OK)
            return st;
        }
    }
  c->last_n = n;
  if (write && c->csv)
    fprintf (c->csv, "%ld", n);
  if (write && c->plot)
    fprintf (c->plot, "%ld", n);
  for (int i = 0; i < c->nruns; i++)
    {
      run_t *r = &c->run[i];
      adh_stepper_values *v = &r->v;
      double eg, ed, ea = 0, worst, dig, adig, lost, dr;
      const char *flag;
      adh_stepper_next (r->s, v);
      eg = rel_err (c, v->gamma, row->gamma.mid);
      ed = rel_err (c, v->delta, row->delta.mid);
      if (row->has_A0)
        ea = rel_err (c, v->A0, row->A0.mid);
      worst = eg > ed ? eg : ed;
      dig = digits_of (worst, r->bits);
      adig = row->has_A0 ? digits_of (ea, r->bits) : dig;
      lost = worst > 0 ? log10 (worst) + (double) r->bits * 0.30102999566398120
        : 0;
      if (lost < 0)
        lost = 0;
      dr = drift (c, v, n);
      flag = range_flag (r, v->A0, row->has_A0);
      if (r->half_at < 0 && dig < (double) r->bits * 0.30102999566398120 / 2)
        r->half_at = n;
      if (r->range_at < 0 && *flag)
        r->range_at = n;
      if (lost > r->worst_lost)
        r->worst_lost = lost, r->worst_at = n;
      if (n >= 10 && worst > 0 && isfinite (worst))
        {
          double x = log10 ((double) n), y = log10 (worst);
          r->sx += x, r->sy += y, r->sxx += x * x, r->sxy += x * y;
          r->nfit++;
        }
      r->last_digits = dig;
      if (n % c->every == 1 % c->every || c->every == 1 || n == 0)
        r->bucket_dig = dig, r->bucket_drift = dr;
      else
        {
          if (dig < r->bucket_dig)
            r->bucket_dig = dig;
          if (dr > r->bucket_drift || !(dr == dr))
            r->bucket_drift = dr;
        }
      if (write && c->csv)
        fprintf (c->csv, ",%.3e,%.3e,%.3e,%.2f,%.2f,%.2f,%.3e,%s", eg, ed,
                 row->has_A0 ? ea : 0.0, dig, adig, lost, dr, flag);
      if (write && c->plot)
        fprintf (c->plot, " %.3f %.3e", r->bucket_dig,
                 r->bucket_drift > 0 ? r->bucket_drift : 1e-300);
    }
  if (write && c->csv)
    fputc ('\n', c->csv);
  if (write && c->plot)
    fputc ('\n', c->plot);
  return c->csv && ferror (c->csv) ? ADH_EIO : ADH_OK;
}

static void
summary (stab_ctx *c, const adh_material *m, FILE *fp)
{
  fputs ("adhcoef stability: ", fp);
  cli_material_describe (fp, m);
  fprintf (fp, ", n = 0..%ld\n\n", c->nmax);
  fprintf (fp, "%-16s %5s %12s %16s %14s   %s\n", "arithmetic", "bits",
           "half lost at", "worst loss", "A0 range left", "fitted law");
  for (int i = 0; i < c->nruns; i++)
    {
      run_t *r = &c->run[i];
      char half[32], range[32], law[64];
      double p = 0, lc = 0;
      if (r->nfit >= 2)
        {
          double d = r->nfit * r->sxx - r->sx * r->sx;
          p = d != 0 ? (r->nfit * r->sxy - r->sx * r->sy) / d : 0;
          lc = (r->sy - p * r->sx) / r->nfit;
          /* err ~ c n^p u, u = 2^-bits */
          snprintf (law, sizeof law, "err ~ %.2g n^%.2f u",
                    pow (10, lc + (double) r->bits * 0.30102999566398120), p);
        }
      else
        snprintf (law, sizeof law, "(too few points)");
      snprintf (half, sizeof half, r->half_at < 0 ? "never" : "n = %ld",
                r->half_at);
      snprintf (range, sizeof range, r->arith == ADH_ARITH_MPFR ? "-"
                : r->range_at < 0 ? "never" : "n = %ld", r->range_at);
      fprintf (fp, "%-16s %5ld %12s %7.2f d @ %-6ld %14s   %s\n", r->name,
               (long) r->bits, half, r->worst_lost, r->worst_at, range, law);
    }
  /* the guard-bit question, for the MPFR arithmetics */
  for (int i = 0; i < c->nruns; i++)
    {
      run_t *r = &c->run[i];
      double bits_lost = r->worst_lost / 0.30102999566398120;
      if (r->arith != ADH_ARITH_MPFR)
        continue;
      fprintf (fp, "\n%s: at most %.1f bits lost up to n = %ld; the engine's "
               "guard for this N is %d bits: %s", r->name, bits_lost,
               c->nmax, c->guard_bits,
               bits_lost <= c->guard_bits ? "covers it" : "BELOW IT");
    }
  fputc ('\n', fp);
}

/* The plotter: $ADH_GNUPLOT if set, else gnuplot from PATH. */
static const char *
gnuplot_command (void)
{
  const char *g = getenv ("ADH_GNUPLOT");
  return g && *g ? g : "gnuplot";
}

static int
have_gnuplot (void)
{
  const char *path = getenv ("PATH");
  char buf[4096];
  if (getenv ("ADH_GNUPLOT") && *getenv ("ADH_GNUPLOT"))
    return access (getenv ("ADH_GNUPLOT"), X_OK) == 0;
  if (path == NULL)
    return 0;
  while (*path)
    {
      size_t n = strcspn (path, ":");
      if (n > 0 && n < sizeof buf - 16)
        {
          memcpy (buf, path, n);
          strcpy (buf + n, "/gnuplot");
          if (access (buf, X_OK) == 0)
            return 1;
        }
      path += n + (path[n] == ':');
    }
  return 0;
}

/* A new empty temporary file in path's directory, with a short name
   (".adhXXXXXX": a long path must not overflow NAME_MAX) registered for
   removal on signals in *slot; NULL (errno set) on failure. */
static char *
tmp_beside (const char *path, int *slot)
{
  const char *slash = strrchr (path, '/');
  size_t dir = slash ? (size_t) (slash - path) + 1 : 0;
  char *t = (char *) malloc (dir + 16);
  int fd;
  *slot = -1;
  if (t == NULL)
    return NULL;
  memcpy (t, path, dir);
  strcpy (t + dir, ".adhXXXXXX");
  fd = mkstemp (t);
  if (fd < 0)
    {
      free (t);
      return NULL;
    }
  close (fd);
  *slot = cli_tmp_register (t);
  return t;
}

/* Draw the study with gnuplot into path, atomically. */
static int
draw (stab_ctx *c, const char *data, const char *path)
{
  int slot;
  char *tmp = tmp_beside (path, &slot), *script;
  size_t len = 4096 + 256 * (size_t) c->nruns + 4 * strlen (data)
    + 2 * strlen (path);
  FILE *gp;
  int st;

  script = (char *) malloc (len);
  if (tmp == NULL || script == NULL)
    {
      cli_error ("--plot: cannot make a temporary file beside '%s': %s",
                 path, strerror (errno));
      free (tmp);
      free (script);
      return CLI_RUNTIME;
    }
  snprintf (script, len,
            "set terminal svg size 900,900 dynamic noenhanced\n"
            "set output '%s'\nset multiplot layout 2,1\nset logscale x\n"
            "set xlabel 'n'\nset ylabel 'correct digits'\nset key outside\n"
            "set grid\nplot ", tmp);
  for (int i = 0; i < c->nruns; i++)
    snprintf (script + strlen (script), len - strlen (script),
              "%s'%s' using 1:%d with lines title '%s'", i ? ", " : "", data,
              2 + 2 * i, c->run[i].name);
  snprintf (script + strlen (script), len - strlen (script),
            "\nset logscale y\nset format y '%%.0e'\n"
            "set ylabel 'invariant drift'\nplot ");
  for (int i = 0; i < c->nruns; i++)
    snprintf (script + strlen (script), len - strlen (script),
              "%s'%s' using 1:%d with lines title '%s'", i ? ", " : "", data,
              3 + 2 * i, c->run[i].name);
  strcat (script, "\nunset multiplot\n");
  gp = popen (gnuplot_command (), "w");
  st = gp == NULL;
  if (!st)
    {
      fputs (script, gp);
      st = pclose (gp) != 0;
    }
  if (!st)
    st = rename (tmp, path) != 0;
  if (st)
    {
      cli_error ("--plot: gnuplot could not write '%s'", path);
      unlink (tmp);
    }
  cli_tmp_forget (slot);
  free (tmp);
  free (script);
  return st ? CLI_RUNTIME : CLI_OK;
}

static void
stability_usage (FILE *fp)
{
  fputs ("Usage: adhcoef stability (--nu X [--plane-stress] | --kappa K | --tau T)\n"
         "         --nmax N [--types LIST] [--form three-term|difference|both]\n"
         "         [--every K] [-o study.csv] [--plot study.svg]\n"
         "\n"
         "Run the engine's recurrences in fixed arithmetics and compare every\n"
         "row with the verified values.\n"
         "  --types LIST  comma-separated: float, double, long-double, float128,\n"
         "                mpfr:BITS (default float,double,long-double,float128)\n"
         "  --nmax N      0 <= N <= 1e7, and N B max(1, B/1024) <= 2e9, B the\n"
         "                largest BITS + 64 (about a minute of work)\n"
         "  --form F      three-term (as printed), difference, or both (default)\n"
         "  --every K     write every K-th row to the CSV (default 1); the plot\n"
         "                shows the worst row of each K, so no dip is lost\n"
         "  -o FILE       the per-row CSV (atomically); the summary goes to stdout\n"
         "  --plot FILE   an SVG of correct digits and invariant drift (gnuplot)\n",
         fp);
}

int
cli_stability (int argc, char **argv)
{
  static const struct option opts[] = {
    CLI_MATERIAL_OPTIONS,
    {"nmax", required_argument, NULL, 'N'},
    {"types", required_argument, NULL, 'T'},
    {"form", required_argument, NULL, 'f'},
    {"every", required_argument, NULL, 'e'},
    {"plot", required_argument, NULL, 'p'},
    {"output", required_argument, NULL, 'o'},
    {"help", no_argument, NULL, 'h'},
    {NULL, 0, NULL, 0}
  };
  cli_once once;
  cli_material flags = {NULL, NULL, NULL, 0};
  const char *nmax_s = NULL, *types_s = "float,double,long-double,float128",
    *form_s = "both", *every_s = "1", *plot_path = NULL, *out_path = NULL;
  int forms[2] = { ADH_FORM_THREE_TERM, ADH_FORM_DIFFERENCE }, nforms = 2;
  stab_ctx *c;
  adh_material m;
  cli_out out;
  char *datafile = NULL;
  int data_slot = -1;
  mpfr_prec_t ref_bits = 0;
  int ch, st, rc = CLI_OK;

  cli_once_init (&once, "stability", opts, NULL);
  opterr = 0;
  while ((ch = cli_getopt (&once, argc, argv, ":o:h")) != -1)
    switch (ch)
      {
      case 'N': nmax_s = optarg; break;
      case 'T': types_s = optarg; break;
      case 'f': form_s = optarg; break;
      case 'e': every_s = optarg; break;
      case 'p': plot_path = optarg; break;
      case 'o': out_path = optarg; break;
      case 'h': stability_usage (stdout); return CLI_OK;
      default:
        if (!cli_material_option (&flags, ch, optarg))
          return cli_option_error ("stability", ch, argv);
      }
  if (cli_no_operands ("stability", argc, argv) != CLI_OK)
    return CLI_USAGE;
  if (nmax_s == NULL)
    {
      cli_error ("stability: --nmax is required");
      return CLI_USAGE;
    }
  if (strcmp (form_s, "three-term") == 0)
    nforms = 1;
  else if (strcmp (form_s, "difference") == 0)
    forms[0] = ADH_FORM_DIFFERENCE, nforms = 1;
  else if (strcmp (form_s, "both") != 0)
    {
      cli_error ("--form: '%s' is not one of three-term, difference, both",
                 cli_echo (form_s));
      return CLI_USAGE;
    }
  c = (stab_ctx *) calloc (1, sizeof *c);
  if (cli_parse_long (&c->nmax, "--nmax", nmax_s, 0, STAB_NMAX_LIMIT)
      || cli_parse_long (&c->every, "--every", every_s, 1, STAB_NMAX_LIMIT)
      || parse_types (c, types_s, forms, nforms))
    {
      free (c);
      return CLI_USAGE;
    }
  {
    double b = 0, cost;
    for (int i = 0; i < c->nruns; i++)
      b = fmax (b, (double) c->run[i].bits);
    b += 64;
    cost = (double) c->nmax * b * fmax (1, b / 1024);
    if (cost > STAB_COST_LIMIT)
      {
        cli_error ("stability: --nmax %ld with %.0f bits is beyond the cost "
                   "limit (N B max(1, B/1024) <= 2e9, B = the largest "
                   "BITS + 64)", c->nmax, b - 64);
        free (c);
        return CLI_USAGE;
      }
  }
  if (cli_same_output (out_path, plot_path))
    {
      cli_error ("stability: -o and --plot name the same file");
      free (c);
      return CLI_USAGE;
    }
  if (plot_path && !have_gnuplot ())
    {
      cli_error ("--plot needs gnuplot, which is not installed (Debian: "
                 "apt-get install gnuplot-nox)");
      free (c);
      return CLI_RUNTIME;
    }
  adh_material_init (&m);
  if (cli_material_resolve (&m, &flags) != CLI_OK)
    {
      adh_material_clear (&m);
      free (c);
      return CLI_USAGE;
    }
  for (int i = 0; i < c->nruns; i++)
    if (c->run[i].bits > ref_bits)
      ref_bits = c->run[i].bits;
  ref_bits += 64;
  {
    adh_engine *e;
    if (adh_engine_new (&e, &m, c->nmax, ref_bits) == ADH_OK)
      c->guard_bits = (int) (adh_engine_prec (e) - ref_bits);
    adh_engine_free (e);
  }
  mpfr_inits2 (64, c->t, c->u, NULL);
  mpfr_init2 (c->ref_d0, ref_bits + 200);
  mpfr_init2 (c->w, 2 * ref_bits + 64);
  for (int i = 0; i < c->nruns; i++)
    {
      adh_stepper_values *v = &c->run[i].v;
      mpfr_prec_t p = c->run[i].bits;
      mpfr_inits2 (p, v->gamma, v->delta, v->gamma1, v->delta1, v->A0, v->r,
                   v->Aplus, NULL);
    }
  c->last_n = -1;
  st = ADH_OK;
  if (out_path && cli_out_open (&out, out_path) != CLI_OK)
    rc = CLI_RUNTIME;
  if (rc == CLI_OK && out_path)
    {
      c->csv = out.fp;
      setvbuf (c->csv, NULL, _IOFBF, 1 << 20);
      csv_header (c);
    }
  if (rc == CLI_OK && plot_path)
    {
      /* gnuplot's data beside the plot, removed when it is drawn */
      datafile = tmp_beside (plot_path, &data_slot);
      c->plot = datafile ? fopen (datafile, "w") : NULL;
      if (c->plot == NULL)
        {
          cli_error ("--plot: cannot make a temporary file: %s",
                     strerror (errno));
          rc = CLI_RUNTIME;
        }
    }
  if (rc == CLI_OK)
    st = adh_run (&m, c->nmax, ref_bits, stab_row, c);
  if (rc == CLI_OK && st != ADH_OK)
    rc = cli_report_status (st, c->last_n, "stability");
  if (c->plot)
    {
      if (fclose (c->plot) != 0)
        rc = rc ? rc : CLI_RUNTIME;
      if (rc == CLI_OK)
        rc = draw (c, datafile, plot_path);
      unlink (datafile);
    }
  else if (datafile && *datafile)
    unlink (datafile);
  cli_tmp_forget (data_slot);
  free (datafile);
  if (out_path && c->csv)
    {
      if (rc == CLI_OK)
        rc = cli_out_commit (&out);
      else
        cli_out_abort (&out);
    }
  if (rc == CLI_OK)
    summary (c, &m, stdout);
  for (int i = 0; i < c->nruns; i++)
    {
      adh_stepper_values *v = &c->run[i].v;
      adh_stepper_free (c->run[i].s);
      mpfr_clears (v->gamma, v->delta, v->gamma1, v->delta1, v->A0, v->r,
                   v->Aplus, NULL);
    }
  mpfr_clears (c->t, c->u, c->w, c->ref_d0, NULL);
  adh_material_clear (&m);
  free (c);
  return rc;
}
