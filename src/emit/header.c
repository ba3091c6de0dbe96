/* header.c -- emit the coefficient tables as a self-contained C header.

   Every binary entry is derived once from the verified ball: rounded to
   nearest at the format's precision by adh_ball_get_fr (so nothing is
   rounded twice), then checked against the format's normal range.  The
   literal is the exact value of that rounding, as a hex float (C99,
   C++17) and as a decimal with enough digits to round-trip (C++ before
   17), chosen by a macro.  binary128 is also given as bit patterns, which
   every compiler reads.

   Memory stays independent of N: each table is one pass of the engine
   (the rounding of a value is unique, so the passes agree), after a first
   pass that finds which tables leave their format's range. */
#include <stdlib.h>
#include <string.h>
#include "adhcoef_emit.h"

enum { Q_GAMMA, Q_DELTA, Q_A0, Q_R, Q_APLUS, Q_COUNT };
typedef struct emit_ctx emit_ctx;
static void put (emit_ctx *c, const char *text);
enum { T_FLOAT, T_DOUBLE, T_LDOUBLE, T_F128, T_DECIMAL, T_COUNT };

static const char *const q_name[Q_COUNT] = { "gamma", "delta", "A0", "r",
                                             "Aplus" };
static const char *const t_suffix[T_COUNT] = { "_float", "", "_ldouble",
                                               "_f128", "_dec" };
static const char *const t_ctype[T_COUNT] = { "float", "double",
                                              "long double", "$p_float128",
                                              "char *const" };

/* The binary formats: precision and the exponent range of normal numbers
   in MPFR's convention (x = m 2^EXP, 1/2 <= |m| < 1). */
static const struct
{
  mpfr_prec_t prec;
  mpfr_exp_t emin, emax;
  int dec_digits;           /* digits of a round-trip decimal */
  const char *lit_suffix;   /* literal suffix */
} fmt[4] = {
  { 24, -125, 128, 9, "f" },
  { 53, -1021, 1024, 17, "" },
  { 64, -16381, 16384, 21, "L" },
  { 113, -16381, 16384, 36, "" },
};

struct emit_ctx
{
  const adh_header_options *opt;
  FILE *fp;
  int q, t;                 /* the table of this pass, or q < 0 */
  int scaled;               /* this table in mantissa/exponent form */
  int bits;                 /* binary128 bit patterns instead of values */
  long count;               /* entries written */
  long first_bad[Q_COUNT][4];  /* first index out of range, or -1 */
  mpfr_t x;
  char *s, *c;
  adh_pow10 *pow;
  adh_header_failure *fail;
  char tau40[ADH_STR_SIZE (40)];
  char *scalar[2][T_COUNT];     /* tau, delta_0: literal per type */
  char scalar_bits[2][64];      /* their binary128 bit patterns */
};

/* The ball of quantity q in row, or NULL where it is not defined. */
static const adh_ball *
row_ball (const adh_row *row, int q)
{
  switch (q)
    {
    case Q_GAMMA: return &row->gamma;
    case Q_DELTA: return &row->delta;
    case Q_A0: return row->has_A0 ? &row->A0 : NULL;
    case Q_R: return row->has_rk ? &row->r : NULL;
    default: return row->has_rk ? &row->Aplus : NULL;
    }
}

/* Index of a row's entry in its table: n for gamma, delta; n - 1 for A0;
   (k - 3)/2 for r and Aplus. */
static long
entry_index (int q, long n)
{
  return q <= Q_DELTA ? n : q == Q_A0 ? n - 1 : (n - 3) / 2;
}

/* Round b to format t; 0 if in the normal range (or zero), 1 if not. */
static int
round_to_format (mpfr_t x, const adh_ball *b, int t, int *st)
{
  mpfr_exp_t e;
  mpfr_set_prec (x, fmt[t].prec);
  *st = adh_ball_get_fr (x, NULL, b, MPFR_RNDN);
  if (*st != ADH_OK || mpfr_zero_p (x))
    return 0;
  e = mpfr_get_exp (x);
  return e < fmt[t].emin || e > fmt[t].emax;
}

/* "0x1.xxxp+e" for a normal x of precision p, exactly. */
static void
hex_literal (char *out, const mpfr_t x)
{
  mpfr_prec_t p = mpfr_get_prec (x);
  mpz_t m;
  mpfr_exp_t e;
  int pad = (int) ((4 - (p - 1) % 4) % 4), nhex = (int) ((p - 1 + pad) / 4);
  char *h;

  if (mpfr_zero_p (x))
    {
      strcpy (out, mpfr_signbit (x) ? "-0x0p+0" : "0x0p+0");
      return;
    }
  mpz_init (m);
  e = mpfr_get_z_2exp (m, x);      /* |m| has exactly p bits */
  if (mpz_sgn (m) < 0)
    *out++ = '-';
  mpz_abs (m, m);
  mpz_clrbit (m, (mp_bitcnt_t) p - 1);
  mpz_mul_2exp (m, m, (mp_bitcnt_t) pad);
  strcpy (out, "0x1");
  out += 3;
  if (nhex > 0 && mpz_sgn (m) != 0)
    {
      *out++ = '.';
      h = out;
      gmp_sprintf (h, "%0*Zx", nhex, m);
      out = h + strlen (h);
      while (out[-1] == '0')
        *--out = '\0';
    }
  sprintf (out, "p%+ld", (long) (e + p - 1));
  mpz_clear (m);
}

/* A decimal that converts back to exactly x at its precision. */
static void
dec_literal (char *out, const mpfr_t x, int digits)
{
  adh_ball b;
  b.mid[0] = x[0];
  b.rad = 0;
  b.rad_exp = 0;
  adh_ball_get_str (out, &b, digits);
  if (strcmp (out, "0") == 0)
    strcpy (out, "0.0");          /* "0f" is not a C literal */
}

/* "{ 0xhigh, 0xlow }" of binary128 x (113 bits, normal or zero). */
static void
f128_bits (char *out, const mpfr_t x)
{
  mpz_t m, hi, lo;
  mpfr_exp_t e;
  mpz_inits (m, hi, lo, NULL);
  if (!mpfr_zero_p (x))
    {
      /* sign, 15-bit exponent biased by 16383, 112-bit fraction */
      e = mpfr_get_z_2exp (m, x);
      mpz_abs (m, m);
      mpz_clrbit (m, 112);
      mpz_set_ui (hi, (unsigned long) (e + 112 + 16383));
      mpz_mul_2exp (hi, hi, 112);
      mpz_ior (m, m, hi);
    }
  if (mpfr_signbit (x))
    mpz_setbit (m, 127);
  mpz_tdiv_q_2exp (hi, m, 64);
  mpz_tdiv_r_2exp (lo, m, 64);
  gmp_sprintf (out, "{ 0x%016ZxULL, 0x%016ZxULL }", hi, lo);
  mpz_clears (m, hi, lo, NULL);
}

/* The literal of x, rounded to binary format t, as "P_LIT(hex, dec)". */
static void
binary_literal (char *out, const mpfr_t x, int t)
{
  char hex[128], dec[64];
  const char *suf = fmt[t].lit_suffix;
  hex_literal (hex, x);
  dec_literal (dec, x, fmt[t].dec_digits);
  sprintf (out, "%s(%s%s, %s%s)", t == T_F128 ? "$P_F128" : "$P_LIT", hex, suf,
           dec, suf);
}

/* "[idx]", or "[idx] n = 1" for A0 and "[idx] k = 3" for r, Aplus. */
static void
entry_label (char *out, int q, long idx, long n)
{
  if (q <= Q_DELTA)
    sprintf (out, "[%ld]", idx);
  else
    sprintf (out, "[%ld] %s = %ld", idx, q == Q_A0 ? "n" : "k", n);
}

/* Write the entry of c->x, already rounded to format c->t, with the
   comment c->c (its value to 7 digits). */
static void
write_binary_entry (emit_ctx *c, long idx, long n)
{
  int t = c->t;
  char lit[256], label[64];
  mpfr_exp_t e = 0;

  entry_label (label, c->q, idx, n);
  if (c->scaled && !mpfr_zero_p (c->x))
    {
      e = mpfr_get_exp (c->x);
      mpfr_set_exp (c->x, 0);
    }
  if (c->bits)
    {
      char bits[64];
      f128_bits (bits, c->x);
      if (c->scaled)
        fprintf (c->fp, "  { %s, %ld }, /* %s %s */\n", bits, (long) e, label,
                 c->c);
      else
        fprintf (c->fp, "  %s, /* %s %s */\n", bits, label, c->c);
    }
  else if (c->scaled)
    {
      binary_literal (lit, c->x, t);
      put (c, "  { ");
      put (c, lit);
      fprintf (c->fp, ", %ld }, /* %s %s */\n", (long) e, label, c->c);
    }
  else
    {
      binary_literal (lit, c->x, t);
      fputs ("  ", c->fp);
      put (c, lit);
      fprintf (c->fp, ", /* %s %s */\n", label, c->c);
    }
}

/* tau to 40 digits for the banner, and the literals of tau and delta_0
   in every requested type. */
static int
scan_scalars (emit_ctx *c, const adh_row *row)
{
  const adh_ball *b[2] = { row->tau, row->delta0 };
  int st, i, t;

  if ((st = adh_ball_get_str (c->tau40, row->tau, 40)) != ADH_OK)
    return st;
  for (i = 0; i < 2; i++)
    for (t = 0; t < T_COUNT; t++)
      {
        if (!(c->opt->types & (1u << t)))
          continue;
        if (c->scalar[i][t] == NULL)
          c->scalar[i][t] = (char *) malloc (ADH_STR_SIZE (c->opt->digits)
                                             + 256);
        if (c->scalar[i][t] == NULL)
          return ADH_ENOMEM;
        if (t == T_DECIMAL)
          {
            st = adh_ball_get_str (c->scalar[i][t], b[i], c->opt->digits);
            if (st != ADH_OK)
              return st;
            continue;
          }
        if (round_to_format (c->x, b[i], t, &st) || st != ADH_OK)
          return st != ADH_OK ? st : ADH_ERANGE;  /* tau < 7, delta_0 < 2 */
        binary_literal (c->scalar[i][t], c->x, t);
        if (t == T_F128)
          f128_bits (c->scalar_bits[i], c->x);
      }
  return ADH_OK;
}

/* Pass 0 (c->q < 0): find the first entry of each table out of range.
   Other passes: write the entries of table (c->q, c->t). */
static int
emit_row (void *ctx, const adh_row *row)
{
  emit_ctx *c = (emit_ctx *) ctx;
  int st, q, t;

  if (c->q < 0)
    {
      if (row->n == 0 && (st = scan_scalars (c, row)) != ADH_OK)
        return st;
      for (q = 0; q < Q_COUNT; q++)
        {
          const adh_ball *b = row_ball (row, q);
          if (b == NULL)
            continue;
          for (t = 0; t < 4; t++)
            {
              if (!(c->opt->types & (1u << t)))
                continue;
              if (round_to_format (c->x, b, t, &st) && c->first_bad[q][t] < 0)
                c->first_bad[q][t] = row->n;
              if (st != ADH_OK)
                return st;
            }
          /* the entry comments, so that no later pass can fail to round */
          if ((st = adh_ball_get_str_cached (c->c, b, 7, c->pow)) != ADH_OK)
            return st;
          if ((c->opt->types & ADH_TYPE_DECIMAL)
              && (st = adh_ball_get_str (c->s, b, c->opt->digits)) != ADH_OK)
            return st;
        }
      return ADH_OK;
    }
  {
    const adh_ball *b = row_ball (row, c->q);
    long idx;
    if (b == NULL)
      return ADH_OK;
    idx = entry_index (c->q, row->n);
    if (c->t == T_DECIMAL)
      {
        if ((st = adh_ball_get_str_cached (c->s, b, c->opt->digits, c->pow))
            != ADH_OK)
          return st;
        char label[64];
        entry_label (label, c->q, idx, row->n);
        fprintf (c->fp, "  \"%s\", /* %s */\n", c->s, label);
      }
    else
      {
        /* Each pass restarts the engine, which refines only where this
           pass's own roundings fail: a row may come less precise than in
           pass 0, so both roundings are checked again here. */
        round_to_format (c->x, b, c->t, &st);
        if (st != ADH_OK
            || (st = adh_ball_get_str_cached (c->c, b, 7, c->pow)) != ADH_OK)
          return st;
        write_binary_entry (c, idx, row->n);
      }
    c->count++;
  }
  return ADH_OK;
}

static long
table_length (int q, long nmax)
{
  if (q <= Q_DELTA)
    return nmax + 1;
  if (q == Q_A0)
    return nmax;
  return nmax >= 3 ? (nmax - 3) / 2 + 1 : 0;
}

static void
upper (char *out, const char *s)
{
  for (; *s; s++)
    *out++ = (char) (*s >= 'a' && *s <= 'z' ? *s - 'a' + 'A' : *s);
  *out = '\0';
}

/* Write a fragment of the header's text, with "$p" replaced by the
   prefix and "$P" by the prefix in capitals. */
static void
put (emit_ctx *c, const char *text)
{
  const char *p = c->opt->prefix;
  char P[256];
  upper (P, p);
  for (; *text; text++)
    if (text[0] == '$' && (text[1] == 'p' || text[1] == 'P'))
      fputs (*++text == 'p' ? p : P, c->fp);
    else
      fputc (*text, c->fp);
}

static void
write_banner (emit_ctx *c, const adh_material *m, long nmax,
              const char *tau40)
{
  FILE *fp = c->fp;
  const adh_header_options *o = c->opt;
  char P[256];

  upper (P, o->prefix);
  fprintf (fp, "/* Generated by adhcoef %s -- do not edit.\n", adh_version ());
  fprintf (fp, "   Regenerate with:\n     %s\n", o->command);
  fprintf (fp, "   MPFR %s, GMP %s.\n\n", mpfr_get_version (), gmp_version);
  fputs ("   Material: ", fp);
  switch (m->input)
    {
    case ADH_INPUT_NU:
      gmp_fprintf (fp, "nu = %Qd (plane %s), kappa = %Qd exactly,\n", m->given,
                   m->plane == ADH_PLANE_STRESS ? "stress" : "strain",
                   m->kappa);
      break;
    case ADH_INPUT_KAPPA:
      gmp_fprintf (fp, "kappa = %Qd exactly,\n", m->kappa);
      break;
    default:
      gmp_fprintf (fp, "tau = %Qd given exactly,\n", m->given);
    }
  fprintf (fp, "   tau = ln(kappa)/pi = %s.\n\n", tau40);
  fputs ("   gamma_n = int_0^oo th^n(s) sin(tau s)/ch(s) ds, delta_n the same "
         "with cos;\n"
         "   A_n^0, r_k, A_k^+ as in Prikl. Mat. Mekh. 67(5), 2003 (2.24), "
         "(2.29), (2.30).\n"
         "   Every entry is the exact value correctly rounded to nearest in "
         "its format,\n"
         "   verified by rigorous error bounds; the comment beside it gives "
         "its index\n"
         "   and its value to 7 digits.\n\n", fp);
  fprintf (fp, "   Indexing (N = %s_NMAX = %ld):\n", P, nmax);
  put (c, "     $p_gamma[n], $p_delta[n]: n = 0..N\n"
       "     $p_A0[n - 1]: A_n^0, n = 1..N\n"
       "     $p_r[j], $p_Aplus[j]: r_k, A_k^+ for odd k = 2 j + 3 = 3..N\n"
       "   with the type suffix of each table: none for double, _float,\n"
       "   _ldouble (x87 80-bit), _f128 (IEEE binary128), _dec (strings).\n");
  if (o->scaled)
    put (c, "   Tables marked \"scaled\" hold { m, e } pairs, value = m 2^e with\n"
         "   1/2 <= |m| < 1 (m = 0, e = 0 for a zero): their values do not "
         "fit the type.\n");
  if (o->scaled && (o->types & ADH_TYPE_FLOAT128))
    put (c, "   In a scaled _bits table, m is the bit pattern of the "
         "binary128 m.\n");
  put (c, "\n   Literals: hex floats (C99, C++17); C++ before 17 reads the "
       "decimal\n   form beside each, which converts back to the same "
       "value.  binary128\n   values need _Float128 or __float128 (C), or a "
       "binary128 long double;\n   their bit patterns ($p_..._f128_bits, "
       "{ high, low } 64-bit halves of\n   the IEEE encoding) work "
       "everywhere, C++ included. */\n");
}

static void
write_prologue (emit_ctx *c, long nmax)
{
  char P[256];
  int q;

  upper (P, c->opt->prefix);
  fprintf (c->fp, "#ifndef %s_H\n#define %s_H\n\n", P, P);
  fprintf (c->fp, "#define %s_NMAX %ld\n", P, nmax);
  for (q = 0; q < Q_COUNT; q++)
    {
      char Qn[16];
      upper (Qn, q_name[q]);
      fprintf (c->fp, "#define %s_%s_LEN %ld\n", P, Qn, table_length (q, nmax));
    }
  put (c, "\n#if defined(__cplusplus) && __cplusplus < 201703L\n"
       "# define $P_LIT(hex, dec) dec\n"
       "#else\n"
       "# define $P_LIT(hex, dec) hex\n"
       "#endif\n");
  if (c->opt->types & ADH_TYPE_FLOAT128)
    put (c, "\n/* binary128: _Float128 (f128 literals) or __float128 (Q) in C, "
         "long double\n   where that is binary128.  Elsewhere, and in C++, "
         "use the _bits tables. */\n"
         "#define $P_PASTE_(a, b) a##b\n"
         "#define $P_PASTE(a, b) $P_PASTE_(a, b)\n"
         "#include <float.h>\n"
         "#if !defined(__cplusplus) && defined(__FLT128_MANT_DIG__)\n"
         "# define $P_HAVE_FLOAT128 1\n"
         "# define $P_F128(hex, dec) $P_PASTE(hex, f128)\n"
         "# define $P_F128_EXT __extension__\n"
         "__extension__ typedef _Float128 $p_float128;\n"
         "#elif !defined(__cplusplus) && defined(__SIZEOF_FLOAT128__)\n"
         "# define $P_HAVE_FLOAT128 1\n"
         "# define $P_F128(hex, dec) $P_PASTE(hex, Q)\n"
         "# define $P_F128_EXT __extension__\n"
         "__extension__ typedef __float128 $p_float128;\n"
         "#elif defined(LDBL_MANT_DIG) && LDBL_MANT_DIG == 113\n"
         "# define $P_HAVE_FLOAT128 1\n"
         "# define $P_F128(hex, dec) $P_PASTE($P_LIT(hex, dec), L)\n"
         "# define $P_F128_EXT\n"
         "typedef long double $p_float128;\n"
         "#endif\n");
}

static void
write_scalars (emit_ctx *c)
{
  static const char *const sname[2] = { "tau", "delta0" };
  char P[256];
  int i, t;

  upper (P, c->opt->prefix);
  for (t = 0; t < T_COUNT; t++)
    {
      if (!(c->opt->types & (1u << t)))
        continue;
      fputc ('\n', c->fp);
      if (t == T_LDOUBLE)
        fputs ("#if defined(__LDBL_MANT_DIG__) && __LDBL_MANT_DIG__ == 64\n",
               c->fp);
      if (t == T_F128)
        put (c, "#ifdef $P_HAVE_FLOAT128\n");
      for (i = 0; i < 2; i++)
        {
          if (t == T_F128)
            put (c, "$P_F128_EXT ");
          if (t == T_DECIMAL)
            fprintf (c->fp, "static const char *const %s_%s%s = \"%s\";\n",
                     c->opt->prefix, sname[i], t_suffix[t], c->scalar[i][t]);
          else
            {
              put (c, "static const ");
              put (c, t_ctype[t]);
              fprintf (c->fp, " %s_%s%s = ", c->opt->prefix, sname[i],
                       t_suffix[t]);
              put (c, c->scalar[i][t]);
              fputs (";\n", c->fp);
            }
        }
      if (t == T_LDOUBLE || t == T_F128)
        fputs ("#endif\n", c->fp);
      if (t == T_F128)
        for (i = 0; i < 2; i++)
          fprintf (c->fp, "static const unsigned long long %s_%s_f128_bits[2]"
                   " = %s;\n", c->opt->prefix, sname[i], c->scalar_bits[i]);
    }
}

/* One table: its declaration, one engine pass, its end. */
static int
write_table (emit_ctx *c, const adh_material *m, long nmax, mpfr_prec_t target,
             int q, int t, int bits)
{
  long len = table_length (q, nmax);
  int st;
  char name[320], P[256];

  upper (P, c->opt->prefix);
  snprintf (name, sizeof name, "%s_%s%s%s", c->opt->prefix, q_name[q],
            t_suffix[t], bits ? "_bits" : "");
  if (len == 0)
    {
      fprintf (c->fp, "\n/* %s: no entries for N = %ld */\n", name, nmax);
      return ADH_OK;
    }
  c->q = q;
  c->t = t;
  c->bits = bits;
  c->scaled = t < T_DECIMAL && c->first_bad[q][t] >= 0;
  c->count = 0;
  fputc ('\n', c->fp);
  if (t == T_LDOUBLE)
    fputs ("#if defined(__LDBL_MANT_DIG__) && __LDBL_MANT_DIG__ == 64\n", c->fp);
  if (t == T_F128 && !bits)
    put (c, "#ifdef $P_HAVE_FLOAT128\n$P_F128_EXT ");
  if (bits && c->scaled)
    fprintf (c->fp, "/* scaled: value = m 2^e */\nstatic const struct { "
             "unsigned long long m[2]; long e; } %s[%ld] = {\n", name, len);
  else if (bits)
    fprintf (c->fp, "static const unsigned long long %s[%ld][2] = {\n", name,
             len);
  else if (c->scaled)
    {
      put (c, "/* scaled: value = m 2^e */\nstatic const struct { ");
      put (c, t_ctype[t]);
      fprintf (c->fp, " m; long e; } %s[%ld] = {\n", name, len);
    }
  else
    {
      put (c, "static const ");
      put (c, t_ctype[t]);
      fprintf (c->fp, " %s[%ld] = {\n", name, len);
    }
  st = adh_run (m, nmax, target, emit_row, c);
  if (st != ADH_OK)
    return st;
  fputs ("};\n", c->fp);
  if (t == T_LDOUBLE || (t == T_F128 && !bits))
    fputs ("#endif\n", c->fp);
  return c->count == len ? ADH_OK : ADH_EIO;
}

static void
fill_failure (emit_ctx *c, long nmax)
{
  adh_header_failure *f = c->fail;
  long worst = nmax + 1;
  int q, t;

  f->table = NULL;
  for (t = 0; t < 4; t++)
    for (q = 0; q < Q_COUNT; q++)
      if (c->first_bad[q][t] >= 0 && c->first_bad[q][t] < worst)
        {
          worst = c->first_bad[q][t];
          f->table = q_name[q];
          f->type = 1 << t;
          f->n = worst;
        }
  f->nmax_fit = worst - 1;
}

int
adh_header_write (FILE *fp, const adh_material *m, long nmax,
                  const adh_header_options *opt, adh_header_failure *fail)
{
  emit_ctx c;
  int st = ADH_OK, q, t, digits = opt->digits > 40 ? opt->digits : 40;
  mpfr_prec_t target = adh_target_bits_for_digits (digits);

  memset (&c, 0, sizeof c);
  /* defined on every return, even one before the ranges are known */
  fail->table = NULL;
  fail->type = 0;
  fail->n = -1;
  fail->nmax_fit = -1;
  c.opt = opt;
  c.fp = fp;
  c.fail = fail;
  c.q = -1;
  for (q = 0; q < Q_COUNT; q++)
    for (t = 0; t < 4; t++)
      c.first_bad[q][t] = -1;
  if (target < 113 + 64)
    target = 113 + 64;
  mpfr_init2 (c.x, 113);
  c.s = (char *) malloc (ADH_STR_SIZE (digits));
  c.c = (char *) malloc (ADH_STR_SIZE (40));
  c.pow = adh_pow10_new ();
  if (c.s == NULL || c.c == NULL || c.pow == NULL)
    st = ADH_ENOMEM;

  /* Pass 0: ranges, and tau to 40 digits from row 0. */
  if (st == ADH_OK)
    st = adh_run (m, nmax, target, emit_row, &c);
  if (st == ADH_OK)
    {
      fill_failure (&c, nmax);
      if (fail->table != NULL && !opt->scaled)
        st = ADH_ERANGE;
    }
  if (st == ADH_OK)
    {
      write_banner (&c, m, nmax, c.tau40);
      write_prologue (&c, nmax);
      write_scalars (&c);
      for (t = 0; t < T_COUNT && st == ADH_OK; t++)
        {
          if (!(opt->types & (1u << t)))
            continue;
          for (q = 0; q < Q_COUNT && st == ADH_OK; q++)
            st = write_table (&c, m, nmax, target, q, t, 0);
          for (q = 0; t == T_F128 && q < Q_COUNT && st == ADH_OK; q++)
            st = write_table (&c, m, nmax, target, q, t, 1);
        }
      if (st == ADH_OK)
        fprintf (fp, "\n#endif\n");
    }
  mpfr_clear (c.x);
  free (c.s);
  free (c.c);
  for (q = 0; q < 2; q++)
    for (t = 0; t < T_COUNT; t++)
      free (c.scalar[q][t]);
  adh_pow10_free (c.pow);
  return st;
}
