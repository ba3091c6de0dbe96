/* doors.c -- the C door of tests/cli/t-doors.sh: one case of
   tests/cli/doors.txt through the public API (adhcoef_strip.h), printing
   the exit status the command line gives for it and the library's
   message, one line: "2 nu: '0.7' is out of range (...)".

   Usage: doors - < cases (one answer line per case line).  Without an
   argument it
   checks that every case of doors.txt (read from $top_srcdir) is refused
   with a one-line message and the status the file names: the C side of
   the test on its own. */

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

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "adhcoef.h"
#include "adhcoef_strip.h"

/* \n and \t as the file writes them, in place */
static void
unescape (char *s)
{
  char *d = s;
  for (; *s; s++)
    if (s[0] == '\\' && (s[1] == 'n' || s[1] == 't'))
      *d++ = *++s == 'n' ? '\n' : '\t';
    else
      *d++ = *s;
  *d = '\0';
}

/* The status as the command line maps it: 2 for a bad input (the
   checks before a computation), 1 for a computation that failed. */
static int
run_case (char *line, char *msg, size_t n)
{
  char *cmd = strtok (line, "|"), *want = strtok (NULL, "|");
  char *kv = strtok (NULL, "\n"), *a = NULL, *load = NULL, *shear = NULL;
  long digits, points = 101, order = 1;
  adh_strip *s;
  int st = ADH_OK, computing = 0;

  (void) want;
  msg[0] = '\0';
  if (cmd == NULL || kv == NULL || adh_strip_new (&s) != ADH_OK)
    return -1;
  /* the doors' defaults */
  digits = strcmp (cmd, "stress") == 0 ? ADH_STRIP_STRESS_DIGITS : 16;
  for (char *p = strtok (kv, ";"); p && st == ADH_OK; p = strtok (NULL, ";"))
    {
      char *eq = strchr (p, '=');
      if (eq == NULL)
        return -1;
      *eq = '\0';
      unescape (eq + 1);
      if (strcmp (p, "a") == 0)
        a = eq + 1;
      else if (strcmp (p, "load") == 0)
        load = eq + 1;
      else if (strcmp (p, "shear") == 0)
        shear = eq + 1;
      else if (strcmp (p, "digits") == 0)
        digits = strtol (eq + 1, NULL, 10);
      else if (strcmp (p, "points") == 0)
        points = strtol (eq + 1, NULL, 10);
      else if (strcmp (p, "order") == 0)
        st = adh_strip_check_order (order = strtol (eq + 1, NULL, 10));
      else
        st = adh_strip_set (s, p, eq + 1);
    }
  if (st == ADH_OK)
    st = adh_strip_check (s);
  if (st == ADH_OK)
    {
      mpq_t x, L;
      mpq_inits (x, L, (mpq_ptr) 0);
      st = adh_parse_input (x, load ? "load" : "a", load ? load : a);
      if (st == ADH_OK && shear)
        st = adh_parse_input (L, "shear", shear);
      if (st == ADH_OK && shear && strcmp (cmd, "stress") == 0)
        st = adh_strip_check_stress_inclined (s, L, x, points, (int) digits);
      else if (st == ADH_OK && shear)
        st = load ? adh_strip_check_solve_inclined (s, L, x, (int) digits)
          : adh_strip_check_inclined (s, L, x, (int) digits);
      else if (st == ADH_OK && strcmp (cmd, "stress") == 0)
        st = adh_strip_check_stress (s, x, points, (int) digits);
      else if (st == ADH_OK && load)
        st = adh_strip_check_solve (s, ADH_STRIP_P2, x, (int) digits);
      else if (st == ADH_OK)
        st = adh_strip_check_load (s, x, (int) digits);
      if (st == ADH_OK)
        {
          adh_ball b, c, d;
          computing = 1;
          adh_ball_init (&b, 64);
          adh_ball_init (&c, 64);
          adh_ball_init (&d, 64);
          if (shear)
            st = load ? adh_strip_solve_inclined (&b, &c, NULL, s, L, x,
                                                  (int) digits)
              : adh_strip_inclined (&b, &c, &d, NULL, s, L, x, (int) digits);
          else
            st = load ? adh_strip_solve (&b, NULL, s, ADH_STRIP_P2, x,
                                         (int) digits)
              : adh_strip_load (&b, NULL, s, ADH_STRIP_P2, x, (int) digits);
          adh_ball_clear (&b);
          adh_ball_clear (&c);
          adh_ball_clear (&d);
        }
      mpq_clears (x, L, (mpq_ptr) 0);
    }
  adh_strip_free (s);
  snprintf (msg, n, "%s", adh_message ());
  if (st == ADH_OK)
    return 0;
  return computing ? 1 : 2;
}

int
main (int argc, char **argv)
{
  char line[2048], msg[ADH_MESSAGE_SIZE];
  const char *top = getenv ("top_srcdir");
  FILE *fp;
  int fail = 0, cases = 0;

  if (argc > 1 && strcmp (argv[1], "-") == 0)
    {
      /* every case line of stdin, one answer line each */
      while (fgets (line, sizeof line, stdin))
        {
          int rc;
          if (line[0] == '#' || line[0] == '\n')
            continue;
          rc = run_case (line, msg, sizeof msg);
          printf ("%d %s\n", rc, msg);
        }
      return 0;
    }
  snprintf (line, sizeof line, "%s/tests/cli/doors.txt", top ? top : ".");
  if ((fp = fopen (line, "r")) == NULL)
    {
      printf ("doors: cannot read %s\n", line);
      return 77;
    }
  while (fgets (line, sizeof line, fp))
    {
      char copy[2048];
      int want, rc;
      if (line[0] == '#' || line[0] == '\n')
        continue;
      snprintf (copy, sizeof copy, "%s", line);
      want = atoi (strchr (copy, '|') + 1);
      rc = run_case (line, msg, sizeof msg);
      cases++;
      if (rc != want || msg[0] == '\0' || strchr (msg, '\n'))
        {
          printf ("FAIL %s: status %d (want %d), message '%s'\n", copy, rc,
                  want, msg);
          fail++;
        }
    }
  fclose (fp);
  printf ("doors: %d cases, %d failed\n", cases, fail);
  return fail ? 1 : 0;
}
