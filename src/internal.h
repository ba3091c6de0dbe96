/* internal.h -- what the library's modules share (not installed).

   Each module keeps its own internals in its folder's impl.h; what they
   all need of one another goes here, and nothing else: the messages of
   refusals, the one precision loop (Ziv's), and the one acceptance rule
   for a value known from two evaluations.  No module includes another
   module's impl.h. */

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

#ifndef ADH_INTERNAL_H
#define ADH_INTERNAL_H

#include <stddef.h>
#include "adhcoef.h"

/* ---------------------------------------------------------------- */
/* Messages (core/message.c).                                        */

/* Record the message of a refusal for adh_message () (printf format,
   one line, no trailing period) and return status, so that a check
   reads  return _adh_fail (ADH_ERANGE, "nu: %s is out of range (...)",
   _adh_quote (q, s));  */
int _adh_fail (int status, const char *fmt, ...)
#if defined __GNUC__
  __attribute__ ((format (printf, 2, 3)))
#endif
  ;

/* Forget the last message (a call that succeeds after a refusal that it
   handled itself). */
void _adh_fail_clear (void);

/* s quoted for a message: '...' around at most ADH_QUOTE_CHARS of its
   bytes, control characters and backslash escaped (\n, \t, \x01, \\),
   "..." after a longer string, so that a message stays one line whatever
   the input.  buf holds ADH_QUOTE_SIZE bytes; returns buf. */
#define ADH_QUOTE_CHARS 40
#define ADH_QUOTE_SIZE (4 * ADH_QUOTE_CHARS + 8)
const char *_adh_quote (char *buf, const char *s);
/* The same for the n bytes at s (a NUL among them shown as \x00). */
const char *_adh_quote_n (char *buf, const char *s, size_t n);

/* A size `name` = v checked against min <= v <= max: ADH_OK, or ADH_ERANGE
   below ("nmax: -1 is out of range (nmax >= 0)"), ADH_ELIMIT above
   ("digits: 100001 is beyond the limit (digits <= 100000)", `of` naming
   whose limit, e.g. " of a header", or ""), with the message (work.c). */
int _adh_check_size (const char *name, long v, long min, long max,
                     const char *of);

/* ---------------------------------------------------------------- */
/* Ziv's loop (core/ziv.c): start at p0; on failure _adh_ziv_next raises
   prec by the current step (at least `at_least` bits, the first step at
   least max(64, step0)), doubling the step each time, and answers 0 once
   the next precision would pass ADH_ZIV_CAP(p0): give up with ADH_EPREC.
   Use:
       adh_ziv z;
       for (_adh_ziv_init (&z, p0, p0 / 2);; )
         {
           compute at z.prec; bound the error;
           / * error bound: ... * /
           if (roundable) break;
           if (!_adh_ziv_next (&z, 0)) return ADH_EPREC;
         }  */
#define ADH_ZIV_CAP(p0) (2 * (p0) + 4096)
typedef struct
{
  mpfr_prec_t prec, step, cap;
  int attempts;
} adh_ziv;
void _adh_ziv_init (adh_ziv *z, mpfr_prec_t p0, mpfr_prec_t step0);
int _adh_ziv_next (adh_ziv *z, mpfr_prec_t at_least);

/* ---------------------------------------------------------------- */
/* The acceptance rule for a value known from two independent estimates
   (core/accept.c): x and y, balls whose radii are the estimated errors,
   must overlap; rop (initialised, any precision: it takes y's) is then
   y +- (|x - y| + max(rad x, rad y)) 2^safety_bits, and with digits > 0
   it must round to that many digits (buf: ADH_STR_SIZE(digits) bytes of
   scratch).  ADH_OK; ADH_EROUND (too wide to round, or not a number:
   refine); ADH_EPREC (the two disagree: one estimate is wrong).  rop may
   alias neither x nor y. */
int _adh_accept (adh_ball *rop, const adh_ball *x, const adh_ball *y,
                 int safety_bits, int digits, char *buf);

/* ---------------------------------------------------------------- */
/* The strip's inclined load by the long-double solver
   (solver/solver-inclined.c): beta = b/a and G = P_2/(m a^2/(2R)) for
   P_1 = L P_2 at eta = a/h (0 < eta <= ADH_SOLVER_ETA_LIMIT), from
   Newton's start beta0, G0 (the half-plane's); *digits_confirmed the
   digits of both on which two discretisations agree.  Statuses as
   adh_solver_G (ADH_EPREC also where Newton's method found no
   solution; ADH_ERANGE at eta = 0). */
int _adh_solver_inclined (mpfr_t beta, mpfr_t G, int *digits_confirmed,
                          const adh_material *m, const mpq_t eta,
                          const mpq_t L, double beta0, double G0,
                          int digits);

#endif /* ADH_INTERNAL_H */
