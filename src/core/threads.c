/* threads.c -- how many threads one call of the library may use.

   Default 1: the library starts no thread unless asked.  Today the only
   user is gamma_0's block sum (gamma0-blocks.c) in adh_engine_new,
   adh_engine_refine and adh_run, which takes a second thread from 2 on;
   the results are the same bytes whatever the number. */
#include "impl.h"

static int adh_threads = 1;

int
adh_set_threads (int threads)
{
  int old = adh_threads;

  adh_threads = threads < 1 ? 1 : threads;
  return old;
}

int
adh_get_threads (void)
{
  return adh_threads;
}
