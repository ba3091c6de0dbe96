/* run.c -- drive an engine through Ziv's loop for a row consumer. */
#include "impl.h"

int
adh_run (const adh_material *m, long nmax, mpfr_prec_t target_bits,
         adh_row_fn fn, void *ctx)
{
  adh_engine *e;
  const adh_row *row;
  int st = adh_engine_new (&e, m, nmax, target_bits);

  while (st == ADH_OK)
    {
      st = adh_engine_next (e, &row);
      /* A row the engine or the consumer cannot vouch for is computed
         again at a higher precision, until the cap. */
      while (st == ADH_EROUND
             || (st == ADH_OK && row != NULL
                 && (st = fn (ctx, row)) == ADH_EROUND))
        st = adh_engine_refine (e, &row);
      if (row == NULL)
        break;
    }
  adh_engine_free (e);
  return st;
}
