/* compare.c -- adhcoef compare: check a user's table of gamma_n, delta_n,
   A_n^0, r_k, A_k^+ against the correctly rounded values in a type.

   The user's values are read as the type reads them: mpfr_strtofr
   rounds each decimal or hex float to nearest at the type's precision,
   in the type's exponent range (subnormals emulated with
   mpfr_subnormalize), once, so a hex float is taken exactly and a
   decimal as a correct strtod would.  The reference is the exact value
   rounded to nearest in the same type by adh_ball_get_fr (the engine
   refines until it can), in its subnormal range at the reduced precision
   there.  The error is the number of representable values between the
   two (ulps, an integer) and their relative difference. */
#include <errno.h>
#include <getopt.h>
#include <stdlib.h>
#include <string.h>
#include "cli.h"

enum { C_N = -1, C_GAMMA, C_DELTA, C_A0, C_R, C_APLUS, C_COUNT };
static const char *const col_name[C_COUNT] = { "gamma", "delta", "A0", "r",
                                               "Aplus" };

/* The types, with MPFR's exponent range of normal numbers (x = m 2^E,
   1/2 <= |m| < 1, emin <= E <= emax). */
static const struct
{
  const char *name;
  mpfr_prec_t prec;
  mpfr_exp_t emin, emax;
} types[] = {
  { "float", 24, -125, 128 },
  { "double", 53, -1021, 1024 },
  { "long-double", 64, -16381, 16384 },
  { "float128", 113, -16381, 16384 },
};
#define NTYPES (sizeof types / sizeof types[0])

typedef struct
{
  long n, line;
  unsigned has;               /* bit c: column c given */
  mpfr_t v[C_COUNT];
} crow;

typedef struct
{
  long rows, beyond;
  int worst_inf;              /* the largest error is infinite (or NaN) */
  mpz_t worst;                /* the largest error in ulps */
  mpfr_t rel;                 /* the largest relative error */
  long worst_n, worst_line;   /* where the largest ulp error is */
} cstat;

typedef struct
{
  int t;
  mpz_t tol;
  crow **idx;                 /* rows sorted by n */
  long nrows, next;
  cstat st[C_COUNT];
  mpfr_t ref[C_COUNT];
  mpz_t oa, ob, d;
  mpfr_t diff;
} cctx;

static void
compare_usage (FILE *fp)
{
  fputs ("Usage: adhcoef compare (--nu X [--plane-stress] | --kappa K | --tau T)\n"
         "                       [--type TYPE] [--tolerance ULPS] FILE\n"
         "\n"
         "Compare a table of yours with the correctly rounded values: FILE is\n"
         "a CSV whose first line (after '#' comment lines) names its columns,\n"
         "n and any of gamma, delta, A0, r, Aplus; each value a decimal or a\n"
         "C99 hex float (an empty field is skipped), read as TYPE reads it.\n"
         "For each column: the rows compared, the largest error in ulps (the\n"
         "representable values between yours and the correctly rounded one)\n"
         "and relative, and the row where it occurs.\n"
         "\n"
         "  --type TYPE      float, double (default), long-double (x87 80-bit)\n"
         "                   or float128 (IEEE binary128)\n"
         "  --tolerance U    the error allowed, in ulps (default 0: exact)\n"
         "  FILE             the table, or - for standard input\n"
         "\n"
         "Exit status: 0 every error within the tolerance, 1 some beyond it\n"
         "(or a failure), 2 a usage error or a malformed file (its line named).\n",
         fp);
}

/* ---------------------------------------------------------------- */
/* Reading the file.                                                 */

/* One line into *buf (without its newline or a CR before it); 0 at the
   end, -1 on a read error. */
static int
read_line (char **buf, size_t *cap, FILE *fp)
{
  size_t len = 0;
  int ch;
  while ((ch = getc (fp)) != EOF && ch != '\n')
    {
      if (len + 2 > *cap)
        {
          size_t nc = *cap ? 2 * *cap : 256;
          char *nb = (char *) realloc (*buf, nc);
          if (nb == NULL)
            return -2;
          *buf = nb;
          *cap = nc;
        }
      (*buf)[len++] = (char) ch;
    }
  if (ferror (fp))
    return -1;
  if (ch == EOF && len == 0)
    return 0;
  if (*buf == NULL)
    {
      *buf = (char *) malloc (1);
      if (*buf == NULL)
        return -2;
      *cap = 1;
    }
  if (len > 0 && (*buf)[len - 1] == '\r')
    len--;
  (*buf)[len] = '\0';
  return 1;
}

/* The fields of a line, split at commas in place; their count. */
static int
split (char *s, char **f, int max)
{
  int k = 0;
  for (;;)
    {
      if (k == max)
        return max + 1;
      f[k++] = s;
      s = strchr (s, ',');
      if (s == NULL)
        return k;
      *s++ = '\0';
    }
}

/* Does row n have quantity c? */
static int
defined_at (int c, long n)
{
  return c <= C_DELTA || (c == C_A0 && n >= 1)
    || (c >= C_R && n >= 3 && (n & 1));
}

/* A value as the type reads it; 0 if s is not one. */
static int
parse_value (mpfr_t x, const char *s, int t)
{
  mpfr_exp_t emin = mpfr_get_emin (), emax = mpfr_get_emax ();
  char *end;
  int i;

  if (*s == '\0' || *s == ' ' || *s == '\t' || strlen (s) > 10000)
    return 0;
  /* the type's range: subnormals from 2^(emin - prec) */
  mpfr_set_emin (types[t].emin - types[t].prec + 1);
  mpfr_set_emax (types[t].emax);
  i = mpfr_strtofr (x, s, &end, 0, MPFR_RNDN);
  i = mpfr_check_range (x, i, MPFR_RNDN);
  mpfr_subnormalize (x, i, MPFR_RNDN);
  mpfr_set_emin (emin);
  mpfr_set_emax (emax);
  return end != s && *end == '\0';
}

static int
cmp_row (const void *a, const void *b)
{
  const crow *x = *(const crow *const *) a, *y = *(const crow *const *) b;
  if (x->n != y->n)
    return x->n < y->n ? -1 : 1;
  return x->line < y->line ? -1 : x->line > y->line;
}

/* Read the whole file into c->idx; CLI_USAGE (with a message naming the
   line) when it is malformed. */
static int
read_table (cctx *c, FILE *fp, const char *path)
{
  char *buf = NULL, *f[16];
  size_t cap = 0;
  long line = 0, alloc = 0;
  int cols[8], ncols = -1, k, r, st = CLI_OK;

  while ((r = read_line (&buf, &cap, fp)) == 1)
    {
      line++;
      if (buf[0] == '#' || buf[0] == '\0')
        continue;
      if (ncols < 0)
        {
          unsigned seen = 0;
          int have_n = 0;
          ncols = split (buf, f, 6);
          if (ncols > 6)
            {
              cli_error ("compare: %s:%ld: more than 6 columns in the header",
                         path, line);
              st = CLI_USAGE;
              break;
            }
          for (k = 0; k < ncols; k++)
            {
              int q;
              if (strcmp (f[k], "n") == 0)
                q = C_N;
              else
                {
                  for (q = 0; q < C_COUNT; q++)
                    if (strcmp (f[k], col_name[q]) == 0)
                      break;
                  if (q == C_COUNT)
                    {
                      cli_error ("compare: %s:%ld: column '%.40s' is not one "
                                 "of n, gamma, delta, A0, r, Aplus", path,
                                 line, f[k]);
                      st = CLI_USAGE;
                      goto done;
                    }
                }
              if ((q == C_N && have_n) || (q >= 0 && (seen & (1u << q))))
                {
                  cli_error ("compare: %s:%ld: column '%s' twice", path, line,
                             f[k]);
                  st = CLI_USAGE;
                  goto done;
                }
              if (q == C_N)
                have_n = 1;
              else
                seen |= 1u << q;
              cols[k] = q;
            }
          if (!have_n || seen == 0)
            {
              cli_error ("compare: %s:%ld: the header needs n and at least "
                         "one of gamma, delta, A0, r, Aplus", path, line);
              st = CLI_USAGE;
              break;
            }
          continue;
        }
      {
        crow *w;
        int nf = split (buf, f, ncols);
        if (nf != ncols)
          {
            cli_error ("compare: %s:%ld: %s fields, the header has %d", path,
                       line, nf > ncols ? "more" : "fewer", ncols);
            st = CLI_USAGE;
            break;
          }
        if (c->nrows == alloc)
          {
            long na = alloc ? 2 * alloc : 64;
            crow **ni = (crow **) realloc (c->idx, (size_t) na * sizeof *ni);
            if (ni == NULL)
              {
                cli_error ("compare: out of memory");
                st = CLI_RUNTIME;
                break;
              }
            c->idx = ni;
            alloc = na;
          }
        w = (crow *) malloc (sizeof *w);
        if (w == NULL)
          {
            cli_error ("compare: out of memory");
            st = CLI_RUNTIME;
            break;
          }
        w->line = line;
        w->has = 0;
        w->n = -1;
        for (k = 0; k < C_COUNT; k++)
          mpfr_init2 (w->v[k], types[c->t].prec);
        c->idx[c->nrows++] = w;
        for (k = 0; k < ncols; k++)
          if (cols[k] == C_N)
            {
              char *end;
              errno = 0;
              w->n = strtol (f[k], &end, 10);
              if (f[k][0] < '0' || f[k][0] > '9' || *end != '\0' || errno
                  || w->n > ADH_NMAX_LIMIT)
                {
                  cli_error ("compare: %s:%ld: n = '%.40s' is not an integer "
                             "in 0..%ld", path, line, f[k], ADH_NMAX_LIMIT);
                  st = CLI_USAGE;
                  goto done;
                }
            }
        for (k = 0; k < ncols; k++)
          {
            int q = cols[k];
            if (q == C_N || f[k][0] == '\0')
              continue;
            if (!parse_value (w->v[q], f[k], c->t))
              {
                cli_error ("compare: %s:%ld: %s = '%.40s%s' is not a number",
                           path, line, col_name[q], f[k],
                           strlen (f[k]) > 40 ? "..." : "");
                st = CLI_USAGE;
                goto done;
              }
            if (!defined_at (q, w->n))
              {
                cli_error ("compare: %s:%ld: %s has no value at n = %ld (A0 "
                           "is from n = 1, r and Aplus at odd n >= 3)", path,
                           line, col_name[q], w->n);
                st = CLI_USAGE;
                goto done;
              }
            w->has |= 1u << q;
          }
      }
    }
  if (st == CLI_OK && r < 0)
    {
      cli_error (r == -2 ? "compare: out of memory"
                 : "compare: cannot read '%s'", path);
      st = CLI_RUNTIME;
    }
  if (st == CLI_OK && ncols < 0)
    {
      cli_error ("compare: %s: no header line", path);
      st = CLI_USAGE;
    }
done:
  free (buf);
  if (st == CLI_OK && c->nrows > 0)
    qsort (c->idx, (size_t) c->nrows, sizeof *c->idx, cmp_row);
  return st;
}

/* ---------------------------------------------------------------- */
/* Comparing.                                                        */

/* The position of finite x (precision <= prec) among the type's values:
   consecutive values have consecutive positions, +-0 is 0; infinities
   one past the largest finite value. */
static void
ordinal (mpz_t o, const mpfr_t x, int t)
{
  mpfr_prec_t p = types[t].prec;
  mpfr_exp_t emin = types[t].emin, emax = types[t].emax;
  mpfr_t y;

  if (mpfr_zero_p (x))
    {
      mpz_set_ui (o, 0);
      return;
    }
  if (mpfr_inf_p (x))
    {
      mpz_set_si (o, (long) (emax - emin + 2));
      mpz_mul_2exp (o, o, (mp_bitcnt_t) (p - 1));
    }
  else
    {
      mpfr_exp_t e = mpfr_get_exp (x);
      mpfr_init2 (y, p);
      mpfr_abs (y, x, MPFR_RNDN);
      if (e >= emin)
        {
          /* (E - emin) 2^(p-1) + |x| 2^(p-E), |x| 2^(p-E) in [2^(p-1), 2^p) */
          mpfr_mul_2si (y, y, (long) (p - e), MPFR_RNDN);
          mpfr_get_z (o, y, MPFR_RNDN);
          mpz_t h;
          mpz_init_set_si (h, (long) (e - emin));
          mpz_mul_2exp (h, h, (mp_bitcnt_t) (p - 1));
          mpz_add (o, o, h);
          mpz_clear (h);
        }
      else
        {
          /* a subnormal, k 2^(emin - p) */
          mpfr_mul_2si (y, y, (long) (p - emin), MPFR_RNDN);
          mpfr_get_z (o, y, MPFR_RNDN);
        }
      mpfr_clear (y);
    }
  if (mpfr_signbit (x))
    mpz_neg (o, o);
}

/* The exact value of b rounded to nearest in type t, subnormals and
   overflow included: ADH_OK or ADH_EROUND. */
static int
reference (mpfr_t r, const adh_ball *b, int t)
{
  mpfr_prec_t p = types[t].prec;
  mpfr_exp_t e, emin = types[t].emin;
  int st, neg;

  mpfr_set_prec (r, p);
  if ((st = adh_ball_get_fr (r, NULL, b, MPFR_RNDN)) != ADH_OK || mpfr_zero_p (r))
    return st;
  e = mpfr_get_exp (r);
  neg = mpfr_signbit (r);
  if (e > types[t].emax)
    mpfr_set_inf (r, neg ? -1 : 1);
  else if (e < emin)
    {
      /* the grid there is 2^(emin - p): p - (emin - e) bits in this binade
         (the p-bit rounding moved e up only onto a point of that grid) */
      mpfr_prec_t q = p - (emin - e);
      if (q >= 1)
        {
          mpfr_t s;
          mpfr_init2 (s, q);
          st = adh_ball_get_fr (s, NULL, b, MPFR_RNDN);
          mpfr_set (r, s, MPFR_RNDN);
          mpfr_clear (s);
        }
      else if (q == 0)
        {
          /* |x| in [2^(emin-p-1), 2^(emin-p)): the smallest subnormal */
          mpfr_set_ui_2exp (r, 1, emin - p, MPFR_RNDN);
          if (neg)
            mpfr_neg (r, r, MPFR_RNDN);
        }
      else
        mpfr_set_zero (r, neg ? -1 : 1);   /* below half the smallest */
    }
  return st;
}

static void
account (cctx *c, int q, const crow *w)
{
  cstat *s = &c->st[q];
  const mpfr_t *u = &w->v[q], *ref = &c->ref[q];
  int inf = 0, beyond;

  s->rows++;
  if (mpfr_nan_p (*u))
    inf = 1;
  else
    {
      ordinal (c->oa, *u, c->t);
      ordinal (c->ob, *ref, c->t);
      mpz_sub (c->d, c->oa, c->ob);
      mpz_abs (c->d, c->d);
    }
  beyond = inf || mpz_cmp (c->d, c->tol) > 0;
  if (beyond)
    s->beyond++;
  if (!s->worst_inf && (inf || mpz_cmp (c->d, s->worst) > 0))
    {
      s->worst_inf = inf;
      if (!inf)
        mpz_set (s->worst, c->d);
      s->worst_n = w->n;
      s->worst_line = w->line;
    }
  /* |u - ref| / |ref|, to 53 bits; infinite for a NaN, an infinity or
     a zero on one side only */
  if (!inf && mpz_sgn (c->d) == 0)
    mpfr_set_zero (c->diff, 1);
  else if (inf || mpfr_zero_p (*ref) || mpfr_inf_p (*ref) || mpfr_inf_p (*u))
    mpfr_set_inf (c->diff, 1);
  else
    {
      mpfr_sub (c->diff, *u, *ref, MPFR_RNDU);
      mpfr_abs (c->diff, c->diff, MPFR_RNDU);
      mpfr_div (c->diff, c->diff, *ref, MPFR_RNDU);
      mpfr_abs (c->diff, c->diff, MPFR_RNDU);
    }
  if (mpfr_greater_p (c->diff, s->rel))
    mpfr_set (s->rel, c->diff, MPFR_RNDU);
}

static int
compare_row (void *ctx, const adh_row *row)
{
  cctx *c = (cctx *) ctx;
  const adh_ball *b[C_COUNT];
  unsigned need = 0;
  long i;
  int q, st;

  while (c->next < c->nrows && c->idx[c->next]->n < row->n)
    c->next++;
  for (i = c->next; i < c->nrows && c->idx[i]->n == row->n; i++)
    need |= c->idx[i]->has;
  if (need == 0)
    return ADH_OK;
  b[C_GAMMA] = &row->gamma;
  b[C_DELTA] = &row->delta;
  b[C_A0] = &row->A0;
  b[C_R] = &row->r;
  b[C_APLUS] = &row->Aplus;
  /* every reference of the row first: an ADH_EROUND brings the row back
     and nothing may have been counted */
  for (q = 0; q < C_COUNT; q++)
    if ((need & (1u << q)) && (st = reference (c->ref[q], b[q], c->t)) != ADH_OK)
      return st;
  for (i = c->next; i < c->nrows && c->idx[i]->n == row->n; i++)
    for (q = 0; q < C_COUNT; q++)
      if (c->idx[i]->has & (1u << q))
        account (c, q, c->idx[i]);
  return ADH_OK;
}

static int
print_report (cctx *c, const adh_material *m, const char *path)
{
  long total = 0, beyond = 0;
  int q;

  fputs ("compare: ", stdout);
  cli_material_describe (stdout, m);
  gmp_printf (", %s, tolerance %Zd ulp, %s\n", types[c->t].name, c->tol, path);
  for (q = 0; q < C_COUNT; q++)
    {
      cstat *s = &c->st[q];
      if (s->rows == 0)
        continue;
      total += s->rows;
      beyond += s->beyond;
      printf ("%s: %ld rows, largest error ", col_name[q], s->rows);
      if (s->worst_inf)
        printf ("inf");
      else
        gmp_printf ("%Zd", s->worst);
      mpfr_printf (" ulp, relative %.3Rg", s->rel);
      if (s->worst_inf || mpz_sgn (s->worst) > 0)
        printf (", at n = %ld (line %ld)", s->worst_n, s->worst_line);
      if (s->beyond)
        printf ("; %ld beyond the tolerance", s->beyond);
      putchar ('\n');
    }
  if (beyond)
    gmp_printf ("compare: %ld of %ld values beyond %Zd ulp\n", beyond, total,
                c->tol);
  else
    gmp_printf ("compare: all %ld values within %Zd ulp\n", total, c->tol);
  return beyond ? CLI_RUNTIME : CLI_OK;
}

int
cli_compare (int argc, char **argv)
{
  static const struct option opts[] = {
    CLI_MATERIAL_OPTIONS,
    {"type", required_argument, NULL, 'T'},
    {"tolerance", required_argument, NULL, 'u'},
    {"help", no_argument, NULL, 'h'},
    {NULL, 0, NULL, 0}
  };
  cli_material flags = {NULL, NULL, NULL, 0};
  const char *type_s = NULL, *tol_s = NULL, *path;
  adh_material m;
  cctx c;
  FILE *fp;
  int ch, st, q;
  long i;
  cli_once once;

  cli_once_init (&once, "compare", opts, NULL);
  opterr = 0;
  while ((ch = cli_getopt (&once, argc, argv, ":h")) != -1)
    switch (ch)
      {
      case 'T':
        if (type_s != NULL)
          {
            cli_error ("compare: --type given twice");
            return CLI_USAGE;
          }
        type_s = optarg;
        break;
      case 'u': tol_s = optarg; break;
      case 'h': compare_usage (stdout); return CLI_OK;
      default:
        if (!cli_material_option (&flags, ch, optarg))
          return cli_option_error ("compare", ch, argv);
      }
  if (optind != argc - 1)
    {
      if (optind >= argc)
        cli_error ("compare: a FILE is required");
      else
        cli_error ("compare: unexpected argument '%s'", argv[optind + 1]);
      return CLI_USAGE;
    }
  path = argv[optind];
  memset (&c, 0, sizeof c);
  c.t = 1;
  if (type_s != NULL)
    {
      for (c.t = 0; c.t < (int) NTYPES; c.t++)
        if (strcmp (type_s, types[c.t].name) == 0)
          break;
      if (c.t == (int) NTYPES)
        {
          cli_error ("compare: --type: '%s' is not one of float, double, "
                     "long-double, float128", type_s);
          return CLI_USAGE;
        }
    }
  mpz_init (c.tol);
  if (tol_s != NULL)
    {
      if (tol_s[0] < '0' || tol_s[0] > '9' || strlen (tol_s) > 40
          || mpz_set_str (c.tol, tol_s, 10) != 0)
        {
          cli_error ("--tolerance: '%.40s' is not a whole number of ulps",
                     tol_s);
          mpz_clear (c.tol);
          return CLI_USAGE;
        }
    }
  adh_material_init (&m);
  if (cli_material_resolve (&m, &flags) != CLI_OK)
    {
      adh_material_clear (&m);
      mpz_clear (c.tol);
      return CLI_USAGE;
    }
  if (strcmp (path, "-") == 0)
    fp = stdin;
  else if ((fp = fopen (path, "r")) == NULL)
    {
      cli_error ("compare: cannot open '%s': %s", path, strerror (errno));
      adh_material_clear (&m);
      mpz_clear (c.tol);
      return CLI_RUNTIME;
    }
  st = read_table (&c, fp, path);
  if (fp != stdin)
    fclose (fp);
  if (st == CLI_OK)
    {
      long nmax = c.nrows > 0 ? c.idx[c.nrows - 1]->n : -1;
      mpz_inits (c.oa, c.ob, c.d, NULL);
      mpfr_init2 (c.diff, 53);
      for (q = 0; q < C_COUNT; q++)
        {
          mpz_init (c.st[q].worst);
          mpfr_init2 (c.st[q].rel, 53);
          mpfr_set_zero (c.st[q].rel, 1);
          mpfr_init2 (c.ref[q], types[c.t].prec);
        }
      if (nmax >= 0)
        {
          int e = adh_run (&m, nmax, types[c.t].prec + 32, compare_row, &c);
          if (e != ADH_OK)
            st = cli_report_status (e, -1, "compare");
        }
      if (st == CLI_OK)
        st = print_report (&c, &m, path);
      mpz_clears (c.oa, c.ob, c.d, NULL);
      mpfr_clear (c.diff);
      for (q = 0; q < C_COUNT; q++)
        {
          mpz_clear (c.st[q].worst);
          mpfr_clear (c.st[q].rel);
          mpfr_clear (c.ref[q]);
        }
    }
  for (i = 0; i < c.nrows; i++)
    {
      for (q = 0; q < C_COUNT; q++)
        mpfr_clear (c.idx[i]->v[q]);
      free (c.idx[i]);
    }
  free (c.idx);
  mpz_clear (c.tol);
  adh_material_clear (&m);
  return st;
}
