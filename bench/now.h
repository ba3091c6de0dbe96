/* now.h -- the benchmarks' clock: wall time in seconds, monotonic.  The
   including file defines _POSIX_C_SOURCE (clock_gettime) first. */
#ifndef ADH_BENCH_NOW_H
#define ADH_BENCH_NOW_H

#include <time.h>

static double
now (void)
{
  struct timespec t;
  clock_gettime (CLOCK_MONOTONIC, &t);
  return (double) t.tv_sec + 1e-9 * (double) t.tv_nsec;
}

#endif
