/* ts-nodes.c -- the tanh-sinh nodes of the strip's double-precision
   quadratures (the stresses' (2.6) and their checks, the inclined
   stresses' routes and checks, the radius's h), made once by each, and
   their map to [0, 1] with both ends' distances free of cancellation. */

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

#include <math.h>
#include "strip/impl.h"

void
_adh_ts_nodes (adh_ts_node *nd, int jmax, double step)
{
  for (int j = -jmax; j <= jmax; j++)
    {
      adh_ts_node *n = &nd[j + jmax];
      double t = j * step;
      n->e = 0.5 * ADH_PI * sinh (t);
      n->ce = cosh (n->e);
      n->weight = 0.5 * ADH_PI * cosh (t) / (n->ce * n->ce);
      n->ex = exp (-fabs (n->e));
    }
}

void
_adh_ts_unit (double *y, double *ym, const adh_ts_node *n)
{
  double d = 0.5 * n->ex / n->ce;
  if (n->e < 0)
    *y = d, *ym = 1 - d;
  else
    *ym = d, *y = 1 - d;
}
