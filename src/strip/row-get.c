/* row-get.c -- a load row's columns by name, for bindings and the CLI,
   so that neither needs the row's layout. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "strip/impl.h"

adh_load_row *
adh_load_row_new (int digits)
{
  adh_load_row *r = (adh_load_row *) malloc (sizeof *r);
  if (r != NULL)
    adh_load_row_init (r, digits);
  return r;
}

void
adh_load_row_free (adh_load_row *r)
{
  if (r == NULL)
    return;
  adh_load_row_clear (r);
  free (r);
}

static const char *const names[ADH_LOAD_NCOLUMNS] = {
  "a", "eta", "mu_a", "P2", "P2_halfplane", "ratio", "terms",
  "model_error", "punch_deviation", "P2_order2", "order2_change", "K",
  "method", "P2_paper", "paper_change"
};

const char *
adh_load_column_name (int j)
{
  return j >= 0 && j < ADH_LOAD_NCOLUMNS ? names[j] : NULL;
}

const char *
adh_load_row_get (const adh_load_row *r, const char *column, char *buf)
{
  int i;
  for (i = 0; i < ADH_LOAD_NCOLUMNS; i++)
    if (strcmp (column, names[i]) == 0)
      break;
  switch (i)
    {
    case 0: return r->a;
    case 1: return r->eta;
    case 2: return r->mu_a;
    case 3: return r->P2;
    case 4: return r->P2_halfplane;
    case 5: return r->ratio;
    case 6: snprintf (buf, ADH_LOAD_CELL_SIZE, "%ld", r->terms); return buf;
    case 7: return r->model_error;
    case 8: return r->punch_deviation;
    case 9: return r->P2_order2;
    case 10: return r->order2_change;
    case 11: snprintf (buf, ADH_LOAD_CELL_SIZE, "%ld", r->K); return buf;
    case 12: return r->method;
    case 13: return r->P2_paper;
    case 14: return r->paper_change;
    default: return NULL;
    }
}
