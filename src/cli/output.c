/* output.c -- all-or-nothing output files.

   A table is written to a temporary file in the destination's directory
   and renamed over the destination only once every byte has been
   written and flushed: a failure leaves no partial file and leaves an
   existing file as it was. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include "cli.h"

int
cli_out_open (cli_out *o, const char *path)
{
  int fd;
  mode_t mask;

  o->path = path;
  o->tmp = NULL;
  if (path == NULL || strcmp (path, "-") == 0)
    {
      o->fp = stdout;
      return CLI_OK;
    }
  o->tmp = (char *) malloc (strlen (path) + 16);
  if (o->tmp == NULL)
    {
      cli_error ("out of memory");
      return CLI_RUNTIME;
    }
  strcpy (o->tmp, path);
  strcat (o->tmp, ".tmp.XXXXXX");
  fd = mkstemp (o->tmp);
  if (fd < 0)
    {
      cli_error ("cannot write '%s': %s", path, strerror (errno));
      free (o->tmp);
      o->tmp = NULL;
      return CLI_RUNTIME;
    }
  mask = umask (0);
  umask (mask);
  (void) fchmod (fd, 0666 & ~mask);
  o->fp = fdopen (fd, "w");
  if (o->fp == NULL)
    {
      cli_error ("cannot write '%s': %s", path, strerror (errno));
      close (fd);
      unlink (o->tmp);
      free (o->tmp);
      o->tmp = NULL;
      return CLI_RUNTIME;
    }
  return CLI_OK;
}

int
cli_out_commit (cli_out *o)
{
  int bad = fflush (o->fp) != 0 || ferror (o->fp);

  if (o->tmp == NULL)
    {
      if (bad)
        cli_error ("error writing standard output: %s", strerror (errno));
      return bad ? CLI_RUNTIME : CLI_OK;
    }
  if (fclose (o->fp) != 0)
    bad = 1;
  if (!bad && rename (o->tmp, o->path) != 0)
    bad = 1;
  if (bad)
    {
      cli_error ("cannot write '%s': %s", o->path, strerror (errno));
      unlink (o->tmp);
    }
  free (o->tmp);
  o->tmp = NULL;
  return bad ? CLI_RUNTIME : CLI_OK;
}

void
cli_out_abort (cli_out *o)
{
  if (o->tmp == NULL)
    {
      fflush (o->fp);
      return;
    }
  fclose (o->fp);
  unlink (o->tmp);
  free (o->tmp);
  o->tmp = NULL;
}
