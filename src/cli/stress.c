/* stress.c -- adhcoef stress (to be written). */
#include "cli.h"
int
cli_stress (int argc, char **argv)
{
  (void) argc;
  (void) argv;
  cli_error ("stress: not written yet");
  return CLI_USAGE;
}
