/* solver.c -- `make bench`: the strip's load by the superposition solver
   (adh_solver_load, model strip, 15 digits) at one contact half-width,
   timed at a/h = 0.1, 1, 2 (nu = 1/3, E = R = a = 1), best of 3, against
   the target of 5 s.  Prints one line per a/h; exit 1 only if the
   solver fails. */
#define _POSIX_C_SOURCE 200112L
#include <stdio.h>
#include "adhcoef.h"
#include "adhcoef_strip.h"
#include "now.h"

int
main (void)
{
  const char *const hs[3] = { "10", "1", "1/2" };
  const char *const ah[3] = { "0.1", "1", "2" };
  adh_material m;
  mpq_t E, h, R, a;
  mpfr_t P;
  int fail = 0;

  adh_material_init (&m);
  if (adh_material_set_nu (&m, "1/3", ADH_PLANE_STRAIN) != ADH_OK)
    return 1;
  mpq_inits (E, h, R, a, (mpq_ptr) 0);
  mpq_set_ui (E, 1, 1);
  mpq_set_ui (R, 1, 1);
  mpq_set_ui (a, 1, 1);
  mpfr_init2 (P, 64);
  for (int i = 0; i < 3; i++)
    {
      double best = 1e30;
      int conf = 0, st = ADH_OK;
      adh_parse_rational (h, hs[i]);
      for (int r = 0; r < 3; r++)
        {
          double t0 = now (), t;
          st = adh_solver_load (P, &conf, &m, ADH_MODEL_STRIP, E, h, R, a, 15);
          t = now () - t0;
          if (t < best)
            best = t;
        }
      if (st != ADH_OK)
        fail = 1;
      mpfr_printf ("strip load, nu 1/3, a/h %-3s, 15 digits: %6.2f s "
                   "(target 5 s: %s), %d digits confirmed, P_2 %.15Rg\n",
                   ah[i], best, best <= 5 ? "ok" : "MISS", conf, P);
    }
  mpfr_clear (P);
  mpq_clears (E, h, R, a, (mpq_ptr) 0);
  adh_material_clear (&m);
  return fail;
}
