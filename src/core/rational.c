/* rational.c -- exact parsing of decimal and fractional numbers.

   "0.3" must mean 3/10, not the binary double nearest to it, so numbers
   are read digit by digit into GMP integers and never pass through a
   floating-point type. */
#include <limits.h>
#include <string.h>
#include "impl.h"

/* The exponent of a decimal is bounded so that a short string cannot ask
   for a gigantic power of ten. */
#define ADH_EXP10_LIMIT 1000

/* The integer whose digits are [a, a + na) then [b, b + nb) into z (0
   for no digits).  adh_parse_rational bounds the whole string by
   ADH_NUMBER_LENGTH_LIMIT first, so the digits fit on the stack. */
static void
digits_to_z (mpz_t z, const char *a, size_t na, const char *b, size_t nb)
{
  char buf[ADH_NUMBER_LENGTH_LIMIT + 1];

  if (na + nb == 0)
    {
      mpz_set_ui (z, 0);
      return;
    }
  memcpy (buf, a, na);
  memcpy (buf + na, b, nb);
  buf[na + nb] = '\0';
  mpz_set_str (z, buf, 10);
}

/* rop = (neg ? -num : num)/den, den > 0; num and den are cleared. */
static int
set_rational (mpq_t rop, mpz_t num, mpz_t den, int neg)
{
  if (neg)
    mpz_neg (num, num);
  mpq_set_num (rop, num);
  mpq_set_den (rop, den);
  mpq_canonicalize (rop);
  mpz_clear (num);
  mpz_clear (den);
  return ADH_OK;
}

static size_t
span_digits (const char *s)
{
  size_t n = 0;
  while (s[n] >= '0' && s[n] <= '9')
    n++;
  return n;
}

/* [+-]digits[.digits][(e|E)[+-]digits] with at least one mantissa digit. */
static int
parse_decimal (mpq_t rop, const char *s)
{
  int neg = 0;
  long exp10 = 0;
  size_t ni, nf;
  const char *ip, *fp = "";
  mpz_t num, den;

  if (*s == '+' || *s == '-')
    neg = (*s++ == '-');
  ip = s;
  ni = span_digits (s);
  s += ni;
  nf = 0;
  if (*s == '.')
    {
      fp = ++s;
      nf = span_digits (s);
      s += nf;
    }
  if (ni + nf == 0)
    return ADH_EPARSE;
  if (*s == 'e' || *s == 'E')
    {
      int eneg = 0;
      size_t ne;
      s++;
      if (*s == '+' || *s == '-')
        eneg = (*s++ == '-');
      ne = span_digits (s);
      if (ne == 0)
        return ADH_EPARSE;
      for (size_t i = 0; i < ne; i++)
        {
          exp10 = 10 * exp10 + (s[i] - '0');
          if (exp10 > ADH_EXP10_LIMIT)
            return ADH_EPARSE;
        }
      s += ne;
      if (eneg)
        exp10 = -exp10;
    }
  if (*s != '\0')
    return ADH_EPARSE;

  mpz_init (num);
  mpz_init (den);
  /* The integer and fraction digits side by side form the numerator. */
  digits_to_z (num, ip, ni, fp, nf);
  exp10 -= (long) nf;
  mpz_ui_pow_ui (den, 10, (unsigned long) (exp10 < 0 ? -exp10 : exp10));
  if (exp10 > 0)
    {
      mpz_mul (num, num, den);
      mpz_set_ui (den, 1);
    }
  return set_rational (rop, num, den, neg);
}

/* [+-]digits/digits, denominator non-zero. */
static int
parse_fraction (mpq_t rop, const char *s, const char *slash)
{
  int neg = 0;
  size_t nn, nd;
  mpz_t num, den;

  if (*s == '+' || *s == '-')
    neg = (*s++ == '-');
  nn = span_digits (s);
  if (nn == 0 || s + nn != slash)
    return ADH_EPARSE;
  nd = span_digits (slash + 1);
  if (nd == 0 || slash[1 + nd] != '\0')
    return ADH_EPARSE;
  mpz_init (num);
  mpz_init (den);
  digits_to_z (num, s, nn, "", 0);
  digits_to_z (den, slash + 1, nd, "", 0);
  if (mpz_sgn (den) == 0)
    {
      mpz_clear (num);
      mpz_clear (den);
      return ADH_EPARSE;
    }
  return set_rational (rop, num, den, neg);
}

int
adh_parse_rational (mpq_t rop, const char *s)
{
  const char *slash;

  if (s == NULL || *s == '\0' || strlen (s) > ADH_NUMBER_LENGTH_LIMIT)
    return ADH_EPARSE;
  slash = strchr (s, '/');
  return slash ? parse_fraction (rop, s, slash) : parse_decimal (rop, s);
}
