/* t-gamma0-blocks.c -- the two summations of the CVZ sum for gamma_0.

   gamma0-blocks.c forms the sum m terms at a time from exact polynomials
   in tau^2 and a recurrence for the weights taken block by block;
   gamma0-terms.c takes one term at a time, with the weights stepped one
   by one.  Only the number of terms and the last steps are shared, so
   their agreement checks the block algebra (the polynomials, the weight
   steps across a block boundary, the last, shorter block) and its error
   bound: for every tau, precision and block size (1, small, odd, larger
   than the whole sum) the two balls must overlap and the block ball
   must be narrow (below 2 units of 2^-p), two threads must give the
   same bits as one, and the dispatcher's choice must be sensible.  Whether the shared truncation is right is
   t-gamma0's business (against the digamma reference, and at 8000 digits
   against mpmath). */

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

#include "tests.h"
#include "core/impl.h"

static void
check (const char *tau_s, const mpfr_t tau, mpfr_prec_t p,
       int full_block_1200)
{
  static const unsigned long ms[] = { 1, 2, 3, 7, 16, 41, 1000000 };
  mpfr_t a, b, b2, diff, lim;
  double ea, eb, eb2;

  mpfr_inits2 (p, a, b, b2, NULL);
  mpfr_inits2 (64, diff, lim, NULL);
  ea = _adh_gamma0_cvz_terms (a, tau);
  for (size_t i = 0; i < sizeof ms / sizeof ms[0]; i++)
    {
      /* One block of all the terms costs O(n^3): small p only, and at
         1200 bits (n about 470 terms, 1 s a tau) for the taus that
         bound the single block's polynomial in tau^2 -- the largest
         (6), the tiniest (2^-300) -- and the transcendental one; tau =
         0 (no powers), 10^-30 (tiny, as 2^-300) and 1/3 (of nu = 3/10's
         size) have that block (m clamped to n, the same path) at 64
         and 300 bits. */
      if (ms[i] > 41 && (p > 1200 || (p == 1200 && !full_block_1200)))
        continue;
      eb = _adh_gamma0_cvz_blocks (b, tau, ms[i], 1);
      /* A second thread sums the odd blocks: the same bits (for two
         block sizes, to keep the test short). */
      if (ms[i] == 3 || ms[i] == 16)
        {
          eb2 = _adh_gamma0_cvz_blocks (b2, tau, ms[i], 2);
          if (!mpfr_equal_p (b, b2) || eb != eb2)
            test_fail ("tau = %s, p = %ld, m = %lu: two threads give "
                       "another value or bound", tau_s, (long) p, ms[i]);
        }
      /* |a - b| 2^p <= ea + eb: the balls overlap. */
      mpfr_sub (diff, a, b, MPFR_RNDA);
      mpfr_abs (diff, diff, MPFR_RNDU);
      mpfr_mul_2ui (diff, diff, p, MPFR_RNDU);
      mpfr_set_d (lim, ea + eb, MPFR_RNDD);
      if (mpfr_cmp (diff, lim) > 0)
        mpfr_printf ("FAIL tau = %s, p = %ld, m = %lu: blocks %.30Re "
                     "(bound %g) vs terms %.30Re (bound %g)\n", tau_s,
                     (long) p, ms[i], b, eb, a, ea), test_fail ("(above)");
      if (!(eb < 2.0))
        test_fail ("tau = %s, p = %ld, m = %lu: block bound %g units",
                   tau_s, (long) p, ms[i], eb);
    }
  mpfr_clears (a, b, b2, diff, lim, NULL);
}

int
main (void)
{
  static const char *taus[] = { "0", "1/1000000000000000000000000000000",
                                "1/3", "6", "nu=3/10" };
  static const mpfr_prec_t bits[] = { 64, 300, 1200, 5000, 20000 };
  mpfr_t tau;

  mpfr_init2 (tau, 20100);
  for (size_t i = 0; i < sizeof taus / sizeof taus[0]; i++)
    {
      if (taus[i][0] == 'n')
        {
          /* tau = ln(3 - 4 nu)/pi for nu = 3/10: transcendental. */
          mpfr_t pi;
          mpfr_init2 (pi, 20100);
          mpfr_set_ui (tau, 9, MPFR_RNDN);
          mpfr_div_ui (tau, tau, 5, MPFR_RNDN);
          mpfr_log (tau, tau, MPFR_RNDN);
          mpfr_const_pi (pi, MPFR_RNDN);
          mpfr_div (tau, tau, pi, MPFR_RNDN);
          mpfr_clear (pi);
        }
      else
        {
          mpq_t q;
          mpq_init (q);
          mpq_set_str (q, taus[i], 10);
          mpq_canonicalize (q);
          mpfr_set_q (tau, q, MPFR_RNDN);
          mpq_clear (q);
        }
      /* 20000 bits (thousands of terms: the long sums' bound) for
         nu = 3/10's transcendental tau alone; tau = 6, the range's end,
         takes the same paths up to 5000 bits, and each tau at 20000
         bits costs as much as all the other checks together */
      for (size_t j = 0; j < sizeof bits / sizeof bits[0]; j++)
        if (bits[j] < 20000 || i == 4)
          check (taus[i], tau, bits[j], i >= 3);
    }

  /* The dispatcher: blocks from ADH_GAMMA0_BLOCKS_FROM bits, shorter ones
     for a tiny tau (the powers of tau^2 in a block span m |log2 tau^2|
     bits), none when they would be too short. */
  mpfr_set_ui (tau, 1, MPFR_RNDN);
  if (_adh_gamma0_cvz_block (ADH_GAMMA0_BLOCKS_FROM - 1, tau) != 0
      || _adh_gamma0_cvz_block (ADH_GAMMA0_BLOCKS_FROM, tau) == 0)
    test_fail ("the dispatcher does not switch at %d bits",
               ADH_GAMMA0_BLOCKS_FROM);
  for (long ex = 1; ex <= 100000; ex *= 10)
    {
      unsigned long m;
      mpfr_set_ui_2exp (tau, 1, -ex, MPFR_RNDN);
      m = _adh_gamma0_cvz_block (20000, tau);
      if ((double) m * 2.0 * (double) ex > 10000.0
          || (m != 0 && m < 4) || (ex == 1 && m == 0))
        test_fail ("tau = 2^-%ld, 20000 bits: block size %lu", ex, m);
    }
  /* And the blocks stay right for a tiny tau (slow but correct). */
  mpfr_set_ui_2exp (tau, 1, -300, MPFR_RNDN);
  check ("2^-300", tau, 1200, 1);
  mpfr_clear (tau);
  printf ("gamma0 blocks: %d taus x %d precisions x 7 block sizes against "
          "the term-by-term sum\n", (int) (sizeof taus / sizeof taus[0]),
          (int) (sizeof bits / sizeof bits[0]));
  return test_exit ();
}
