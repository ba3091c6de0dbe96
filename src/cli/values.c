/* values.c -- adhcoef values: the verified table as CSV, JSON or text.

   With --threads T > 1 the decimal conversion, most of the cost of a
   table, runs on T - 1 worker threads (and on the main thread when it
   would otherwise wait) while the main thread runs the engine; and the
   library may take a second thread for gamma_0 above 3000 bits
   (adh_set_threads), most of the cost of a short table at high
   precision.

   The pipeline.  The main thread copies the balls of each row into a
   batch of a bounded ring (memory flat in N), publishes full batches,
   and writes batches out strictly in order, each when its ring slot is
   needed again or at the end.  A worker converts a whole batch into the
   batch's text, stopping at the first row a value of which it cannot
   round.  Such a row is settled by the main thread when it writes the
   batch: it converts it again and, on ADH_EROUND, takes the row from a
   second engine of its own (the fallback), advanced to that row and
   refined by Ziv's loop until the row rounds, exactly as adh_run would
   have refined the first engine.  The fallback only moves forward, so
   all refinements together cost at most one more pass.

   Why the bytes are those of --threads 1.  Every value printed is the
   correct rounding of the exact value to D digits, certified by
   adh_ball_get_str on a verified ball, so it does not depend on which
   engine or precision produced the ball; rows are written in order; a
   failure other than ADH_EROUND stops the output after the rows before
   it, as without threads.  MPFR must be thread-safe (TLS) for this;
   otherwise the table is made on one thread. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <getopt.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "cli.h"

#define NCOL 8  /* gamma, delta, A0, r, Aplus, tau, delta0, gamma0 */
#define NBALL 5 /* the per-row ones */
#define MAX_THREADS 64

/* A growing text buffer. */
typedef struct
{
  char *s;
  size_t len, cap;
  int oom;
} sbuf;

/* Converted strings, with one power-of-ten cache per column. */
typedef struct
{
  char *buf[NCOL];
  adh_pow10 *pow[NCOL];
} conv;

/* A row as the pipeline keeps it. */
typedef struct
{
  long n;
  int has_A0, has_rk;
  adh_ball b[NBALL];
} slot_row;

enum { SLOT_EMPTY, SLOT_FILLED, SLOT_BUSY, SLOT_DONE };

typedef struct
{
  int state, count;
  int fail;      /* first row not converted, or -1 */
  int fail_st;   /* its status */
  slot_row *rows;
  sbuf out;      /* the text of rows 0 .. fail - 1 */
} slot;

struct values_ctx;

typedef struct
{
  struct values_ctx *c;
  conv cv;
  pthread_t tid;
  int started;
} worker;

typedef struct
{
  pthread_mutex_t mu;
  pthread_cond_t work, done;
  slot *slots;
  int nslots, batch, nworkers, quit;
  int filling;              /* rows in the batch being filled */
  long published, next_conv, flushed;  /* batch sequence numbers */
  worker *w;
  adh_engine *fb;           /* the fallback engine, made when needed */
  const adh_row *fb_row;
  int failed;               /* a batch could not be written: stop */
} pipeline;

typedef struct values_ctx
{
  FILE *fp;
  const adh_material *m;
  int digits, format;
  long nmax, last_n;
  mpfr_prec_t target;
  int io_errno;  /* errno of a failed write */
  conv cv;       /* the main thread's */
  sbuf line;
  pipeline *pl;  /* NULL without threads */
  long refuse;   /* tests only: workers refuse rows n = 0 mod refuse */
  cli_progress prog;
} values_ctx;

static void
values_usage (FILE *fp)
{
  fputs ("Usage: adhcoef values (--nu X [--plane-stress] | --kappa K | --tau T)\n"
         "                      --nmax N --digits D [--format csv|json|text] [-o FILE]\n"
         "                      [--threads T] [--progress | --quiet]\n"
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
         "  -o FILE         write FILE atomically instead of standard output\n"
         "  --threads T     decimal conversion on T threads, gamma_0 on two\n"
         "                  (default: the cores available; 1 disables; the\n"
         "                  output is the same)\n"
         CLI_PROGRESS_HELP, fp);
}

/* ---------------------------------------------------------------- */
/* Text.                                                             */

static void
sb_printf (sbuf *b, const char *fmt, ...)
{
  va_list ap;
  int k;

  if (b->oom)
    return;
  for (;;)
    {
      size_t room = b->cap - b->len;
      va_start (ap, fmt);
      k = vsnprintf (b->s + b->len, room, fmt, ap);
      va_end (ap);
      if (k < 0)
        {
          b->oom = 1;
          return;
        }
      if ((size_t) k < room)
        {
          b->len += (size_t) k;
          return;
        }
      {
        size_t cap = 2 * b->cap + (size_t) k + 256;
        char *s = (char *) realloc (b->s, cap);
        if (s == NULL)
          {
            b->oom = 1;
            return;
          }
        b->s = s;
        b->cap = cap;
      }
    }
}

static void
json_value (sbuf *b, const char *name, const char *v, int last)
{
  if (*v)
    sb_printf (b, "\"%s\": \"%s\"%s", name, v, last ? "" : ", ");
  else
    sb_printf (b, "\"%s\": null%s", name, last ? "" : ", ");
}

/* The text of row n from its converted strings b[0..4]. */
static void
row_text (sbuf *sb, int format, long n, long nmax, char *const *b)
{
  if (format == CLI_FMT_CSV)
    sb_printf (sb, "%ld,%s,%s,%s,%s,%s\n", n, b[0], b[1], b[2], b[3], b[4]);
  else if (format == CLI_FMT_TEXT)
    {
      sb_printf (sb, "n = %ld\n  gamma = %s\n  delta = %s\n", n, b[0], b[1]);
      if (*b[2])
        sb_printf (sb, "  A0    = %s\n", b[2]);
      if (*b[3])
        sb_printf (sb, "  r     = %s\n  Aplus = %s\n", b[3], b[4]);
    }
  else
    {
      sb_printf (sb, "    {\"n\": %ld, ", n);
      json_value (sb, "gamma", b[0], 0);
      json_value (sb, "delta", b[1], 0);
      json_value (sb, "A0", b[2], 0);
      json_value (sb, "r", b[3], 0);
      json_value (sb, "Aplus", b[4], 1);
      sb_printf (sb, "%s", n == nmax ? "}\n  ]\n}\n" : "},\n");
    }
}

static void
write_header (values_ctx *c)
{
  FILE *fp = c->fp;
  const adh_material *m = c->m;
  char **b = c->cv.buf;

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
      fprintf (fp, "tau     = %s\ndelta_0 = %s\ngamma_0 = %s\n", b[5], b[6],
               b[7]);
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
           b[5], b[6], b[7]);
  fputs ("  \"rows\": [\n", fp);
}

/* ---------------------------------------------------------------- */
/* Conversion.                                                       */

static int
conv_init (conv *cv, int digits)
{
  int ok = 1;
  for (int i = 0; i < NCOL; i++)
    {
      cv->buf[i] = (char *) malloc (ADH_STR_SIZE (digits));
      cv->pow[i] = adh_pow10_new ();
      ok = ok && cv->buf[i] != NULL && cv->pow[i] != NULL;
    }
  return ok;
}

static void
conv_clear (conv *cv)
{
  for (int i = 0; i < NCOL; i++)
    {
      free (cv->buf[i]);
      adh_pow10_free (cv->pow[i]);
    }
}

/* Convert every column present; ADH_EROUND if any cannot be decided
   yet, before anything of the row is written. */
static int
conv_cols (conv *cv, const adh_ball *const *col, int digits)
{
  int st = ADH_OK;
  for (int i = 0; i < NCOL && st == ADH_OK; i++)
    if (col[i] == NULL)
      cv->buf[i][0] = '\0';
    else
      st = adh_ball_get_str_cached (cv->buf[i], col[i], digits, cv->pow[i]);
  return st;
}

static int
conv_row (conv *cv, const adh_row *row, int digits)
{
  const adh_ball *col[NCOL] = { &row->gamma, &row->delta, NULL, NULL, NULL,
                                NULL, NULL, NULL };
  if (row->has_A0)
    col[2] = &row->A0;
  if (row->has_rk)
    col[3] = &row->r, col[4] = &row->Aplus;
  if (row->n == 0)
    col[5] = row->tau, col[6] = row->delta0, col[7] = row->gamma0;
  return conv_cols (cv, col, digits);
}

static int
conv_slot_row (conv *cv, const slot_row *r, int digits)
{
  const adh_ball *col[NCOL] = { &r->b[0], &r->b[1], NULL, NULL, NULL,
                                NULL, NULL, NULL };
  if (r->has_A0)
    col[2] = &r->b[2];
  if (r->has_rk)
    col[3] = &r->b[3], col[4] = &r->b[4];
  return conv_cols (cv, col, digits);
}

/* Write the text in b; ADH_EIO (errno kept) on a write error. */
static int
put_text (values_ctx *c, sbuf *b)
{
  if (b->oom)
    return ADH_ENOMEM;
  if (b->len)
    fwrite (b->s, 1, b->len, c->fp);
  b->len = 0;
  if (ferror (c->fp))
    {
      c->io_errno = errno;
      return ADH_EIO;
    }
  return ADH_OK;
}

/* Row 0 (with the header) and, without threads, every row. */
static int
values_row (void *ctx, const adh_row *row)
{
  values_ctx *c = (values_ctx *) ctx;
  int st;

  c->last_n = row->n;
  cli_progress_update (&c->prog, (double) row->n);
  st = conv_row (&c->cv, row, c->digits);
  if (st != ADH_OK)
    return st;
  if (row->n == 0)
    write_header (c);
  row_text (&c->line, c->format, row->n, c->nmax, c->cv.buf);
  return put_text (c, &c->line);
}

/* ---------------------------------------------------------------- */
/* The pipeline.                                                     */

/* The balls' layout is the library's adh_ball: mid and its radius. */
static void
ball_copy (adh_ball *d, const adh_ball *s)
{
  if (mpfr_get_prec (d->mid) != mpfr_get_prec (s->mid))
    mpfr_set_prec (d->mid, mpfr_get_prec (s->mid));
  mpfr_set (d->mid, s->mid, MPFR_RNDN);  /* exact: same precision */
  d->rad = s->rad;
  d->rad_exp = s->rad_exp;
}

/* Convert a batch into its text, up to the first row that fails. */
static void
convert_slot (values_ctx *c, conv *cv, slot *s)
{
  s->fail = -1;
  s->out.len = 0;
  for (int i = 0; i < s->count; i++)
    {
      int st = conv_slot_row (cv, &s->rows[i], c->digits);
      if (st == ADH_OK && c->refuse > 0 && s->rows[i].n % c->refuse == 0
          && cv != &c->cv)
        st = ADH_EROUND;
      if (st != ADH_OK)
        {
          s->fail = i;
          s->fail_st = st;
          return;
        }
      row_text (&s->out, c->format, s->rows[i].n, c->nmax, cv->buf);
    }
}

static void *
worker_main (void *arg)
{
  worker *w = (worker *) arg;
  values_ctx *c = w->c;
  pipeline *pl = c->pl;

  pthread_mutex_lock (&pl->mu);
  for (;;)
    {
      slot *s;
      while (!pl->quit && pl->next_conv >= pl->published)
        pthread_cond_wait (&pl->work, &pl->mu);
      if (pl->quit)
        break;
      s = &pl->slots[pl->next_conv++ % pl->nslots];
      s->state = SLOT_BUSY;
      pthread_mutex_unlock (&pl->mu);
      convert_slot (c, &w->cv, s);
      pthread_mutex_lock (&pl->mu);
      s->state = SLOT_DONE;
      pthread_cond_broadcast (&pl->done);
    }
  pthread_mutex_unlock (&pl->mu);
  mpfr_free_cache ();
  return NULL;
}

/* Row n from the fallback engine, converted into c->cv: the engine is
   advanced to row n and refined until the row rounds, as adh_run does. */
static int
fallback_row (values_ctx *c, long n)
{
  pipeline *pl = c->pl;
  int st = ADH_OK;

  if (pl->fb == NULL)
    {
      st = adh_engine_new (&pl->fb, c->m, c->nmax, c->target);
      if (st != ADH_OK)
        return st;
      pl->fb_row = NULL;
    }
  while (pl->fb_row == NULL || pl->fb_row->n < n)
    {
      st = adh_engine_next (pl->fb, &pl->fb_row);
      while (st == ADH_EROUND)
        st = adh_engine_refine (pl->fb, &pl->fb_row);
      if (st != ADH_OK)
        return st;
      if (pl->fb_row == NULL)
        return ADH_EROUND;  /* cannot happen: n <= nmax */
    }
  while ((st = conv_row (&c->cv, pl->fb_row, c->digits)) == ADH_EROUND)
    {
      st = adh_engine_refine (pl->fb, &pl->fb_row);
      while (st == ADH_EROUND)
        st = adh_engine_refine (pl->fb, &pl->fb_row);
      if (st != ADH_OK)
        return st;
    }
  return st;
}

/* Write batch q out, converting it here if no worker has taken it. */
static int
flush_batch (values_ctx *c, long q)
{
  pipeline *pl = c->pl;
  slot *s = &pl->slots[q % pl->nslots];
  int st;

  pthread_mutex_lock (&pl->mu);
  while (s->state != SLOT_DONE)
    {
      if (s->state == SLOT_FILLED && pl->next_conv == q)
        {
          pl->next_conv++;
          s->state = SLOT_BUSY;
          pthread_mutex_unlock (&pl->mu);
          convert_slot (c, &c->cv, s);
          pthread_mutex_lock (&pl->mu);
          s->state = SLOT_DONE;
        }
      else
        pthread_cond_wait (&pl->done, &pl->mu);
    }
  pthread_mutex_unlock (&pl->mu);

  st = put_text (c, &s->out);
  for (int i = s->fail; st == ADH_OK && i >= 0 && i < s->count; i++)
    {
      slot_row *r = &s->rows[i];
      /* The row the worker stopped at was refused with s->fail_st; the
         rest of the batch is converted here. */
      st = i == s->fail ? s->fail_st : conv_slot_row (&c->cv, r, c->digits);
      if (st == ADH_EROUND)
        st = fallback_row (c, r->n);
      if (st != ADH_OK)
        {
          c->last_n = r->n;
          break;
        }
      row_text (&c->line, c->format, r->n, c->nmax, c->cv.buf);
      st = put_text (c, &c->line);
    }
  s->state = SLOT_EMPTY;
  s->count = 0;
  pl->flushed = q + 1;
  if (st != ADH_OK)
    pl->failed = 1;
  return st;
}

static void
publish (pipeline *pl)
{
  pthread_mutex_lock (&pl->mu);
  pl->slots[pl->published % pl->nslots].state = SLOT_FILLED;
  pl->published++;
  pl->filling = 0;
  pthread_cond_signal (&pl->work);
  pthread_mutex_unlock (&pl->mu);
}

static int
values_row_mt (void *ctx, const adh_row *row)
{
  values_ctx *c = (values_ctx *) ctx;
  pipeline *pl = c->pl;
  slot *s;
  slot_row *r;
  int st;

  if (row->n == 0)
    return values_row (ctx, row);
  c->last_n = row->n;
  cli_progress_update (&c->prog, (double) row->n);
  s = &pl->slots[pl->published % pl->nslots];
  if (pl->filling == 0 && pl->published - pl->nslots >= pl->flushed)
    {
      st = flush_batch (c, pl->published - pl->nslots);
      if (st != ADH_OK)
        return st;
      c->last_n = row->n;
    }
  r = &s->rows[pl->filling++];
  s->count = pl->filling;
  r->n = row->n;
  r->has_A0 = row->has_A0;
  r->has_rk = row->has_rk;
  ball_copy (&r->b[0], &row->gamma);
  ball_copy (&r->b[1], &row->delta);
  if (row->has_A0)
    ball_copy (&r->b[2], &row->A0);
  if (row->has_rk)
    {
      ball_copy (&r->b[3], &row->r);
      ball_copy (&r->b[4], &row->Aplus);
    }
  if (s->count == pl->batch || row->n == c->nmax)
    publish (pl);
  return ADH_OK;
}

/* The batches not yet written, in order (after the engine's last row,
   or after its failure: what it delivered before is written first). */
static int
drain (values_ctx *c)
{
  pipeline *pl = c->pl;
  int st = ADH_OK;

  if (pl->filling > 0)
    publish (pl);
  while (st == ADH_OK && pl->flushed < pl->published)
    st = flush_batch (c, pl->flushed);
  return st;
}

static void
pipeline_stop (pipeline *pl)
{
  pthread_mutex_lock (&pl->mu);
  pl->quit = 1;
  pthread_cond_broadcast (&pl->work);
  pthread_mutex_unlock (&pl->mu);
  for (int i = 0; i < pl->nworkers; i++)
    if (pl->w[i].started)
      pthread_join (pl->w[i].tid, NULL);
}

static void
pipeline_free (pipeline *pl)
{
  for (int i = 0; i < pl->nworkers; i++)
    conv_clear (&pl->w[i].cv);
  for (int i = 0; i < pl->nslots; i++)
    {
      for (int j = 0; pl->slots[i].rows && j < pl->batch; j++)
        for (int k = 0; k < NBALL; k++)
          mpfr_clear (pl->slots[i].rows[j].b[k].mid);
      free (pl->slots[i].rows);
      free (pl->slots[i].out.s);
    }
  free (pl->slots);
  free (pl->w);
  if (pl->fb)
    adh_engine_free (pl->fb);
  pthread_mutex_destroy (&pl->mu);
  pthread_cond_destroy (&pl->work);
  pthread_cond_destroy (&pl->done);
  free (pl);
}

/* A pipeline with nthreads - 1 workers; NULL when out of memory. */
static pipeline *
pipeline_new (values_ctx *c, int nthreads)
{
  pipeline *pl = (pipeline *) calloc (1, sizeof *pl);
  int ok;

  if (pl == NULL)
    return NULL;
  pthread_mutex_init (&pl->mu, NULL);
  pthread_cond_init (&pl->work, NULL);
  pthread_cond_init (&pl->done, NULL);
  /* About 16 000 digits a batch keeps the locking negligible; a few
     batches a thread keep every thread busy. */
  pl->batch = 16384 / (c->digits + 8);
  pl->batch = pl->batch < 1 ? 1 : pl->batch > 512 ? 512 : pl->batch;
  pl->nslots = 4 * nthreads;
  pl->nworkers = nthreads - 1;
  pl->slots = (slot *) calloc ((size_t) pl->nslots, sizeof (slot));
  pl->w = (worker *) calloc ((size_t) pl->nworkers, sizeof (worker));
  ok = pl->slots != NULL && pl->w != NULL;
  for (int i = 0; ok && i < pl->nslots; i++)
    {
      slot_row *rows = (slot_row *) malloc ((size_t) pl->batch
                                            * sizeof (slot_row));
      pl->slots[i].rows = rows;
      ok = rows != NULL;
      for (int j = 0; ok && j < pl->batch; j++)
        for (int k = 0; k < NBALL; k++)
          mpfr_init2 (rows[j].b[k].mid, MPFR_PREC_MIN);
    }
  for (int i = 0; ok && i < pl->nworkers; i++)
    {
      pl->w[i].c = c;
      ok = conv_init (&pl->w[i].cv, c->digits);
    }
  if (!ok)
    {
      /* conv_clear and free accept the NULLs calloc left. */
      pl->nworkers = pl->w ? pl->nworkers : 0;
      if (pl->slots == NULL)
        pl->nslots = 0;
      pipeline_free (pl);
      return NULL;
    }
  c->pl = pl;
  for (int i = 0; i < pl->nworkers; i++)
    pl->w[i].started = pthread_create (&pl->w[i].tid, NULL, worker_main,
                                       &pl->w[i]) == 0;
  return pl;
}

/* The default number of threads: the cores online. */
static long
default_threads (void)
{
  long n = sysconf (_SC_NPROCESSORS_ONLN);
  return n < 1 ? 1 : n > MAX_THREADS ? MAX_THREADS : n;
}

/* ---------------------------------------------------------------- */

int
cli_values (int argc, char **argv)
{
  static const struct option opts[] = {
    CLI_MATERIAL_OPTIONS,
    {"nmax", required_argument, NULL, 'N'},
    {"digits", required_argument, NULL, 'D'},
    {"format", required_argument, NULL, 'f'},
    {"output", required_argument, NULL, 'o'},
    {"threads", required_argument, NULL, 'T'},
    CLI_PROGRESS_OPTIONS,
    {"help", no_argument, NULL, 'h'},
    {NULL, 0, NULL, 0}
  };
  cli_once once;
  cli_material flags = {NULL, NULL, NULL, 0};
  const char *nmax_s = NULL, *digits_s = NULL, *out_path = NULL;
  const char *threads_s = NULL;
  values_ctx c;
  adh_material m;
  cli_out out;
  long nmax, digits, nthreads;
  int ch, st, ok, pmode = CLI_PROGRESS_AUTO;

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
      case 'T': threads_s = optarg; break;
      case 'f':
        if (cli_parse_format (&c.format, optarg) != CLI_OK)
          return CLI_USAGE;
        break;
      case 'h': values_usage (stdout); return CLI_OK;
      default:
        if ((ok = cli_progress_option (&pmode, ch)) != 0)
          {
            if (ok < 0)
              return CLI_USAGE;
            break;
          }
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
  nthreads = default_threads ();
  if (threads_s != NULL
      && cli_parse_long (&nthreads, "--threads", threads_s, 1, MAX_THREADS))
    return CLI_USAGE;
  if ((double) nmax * (double) digits > CLI_TABLE_LIMIT)
    {
      cli_error ("values: --nmax %ld with --digits %ld is too large a table "
                 "(N * D must not exceed 1e10)", nmax, digits);
      return CLI_USAGE;
    }
  /* Threads need an MPFR with thread-local caches.  The library's own
     (gamma_0) serve every table; conversion threads gain nothing on a row
     or two. */
  if (!mpfr_buildopt_tls_p ())
    nthreads = 1;
  adh_set_threads ((int) nthreads);
  if (nmax < 2)
    nthreads = 1;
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
  c.target = adh_target_bits_for_digits ((int) digits);
  /* For the test suite: make the workers refuse rows, as if they could
     not round them, so that the fallback engine is exercised. */
  if (getenv ("ADHCOEF_TEST_REFUSE") != NULL)
    c.refuse = atol (getenv ("ADHCOEF_TEST_REFUSE"));
  ok = conv_init (&c.cv, c.digits);
  if (ok && nthreads > 1)
    ok = pipeline_new (&c, (int) nthreads) != NULL;
  if (!ok)
    {
      conv_clear (&c.cv);
      adh_material_clear (&m);
      cli_out_abort (&out);
      cli_error ("out of memory");
      return CLI_RUNTIME;
    }
  cli_progress_init (&c.prog, "values", "rows", (double) nmax, pmode,
                     nmax >= 100000);
  if (c.pl == NULL)
    st = adh_run (&m, nmax, c.target, values_row, &c);
  else
    {
      int st2;
      st = adh_run (&m, nmax, c.target, values_row_mt, &c);
      /* What the engine delivered before it stopped is written first; a
         failure among those rows comes first, as it would without
         threads.  After a write failure nothing more is written. */
      if (!c.pl->failed)
        {
          long last = c.last_n;
          st2 = drain (&c);
          if (st2 != ADH_OK)
            st = st2;
          else
            c.last_n = last;
        }
      pipeline_stop (c.pl);
      pipeline_free (c.pl);
    }
  cli_progress_end (&c.prog);
  conv_clear (&c.cv);
  free (c.line.s);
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
