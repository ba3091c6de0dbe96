/* svg.c -- a small line plot in SVG, written without any external tool.

   The figures of `load --plot` and `stress --plot` are simple curves; a
   self-contained writer keeps them byte-reproducible (fixed %.6g
   coordinates, no dates) and free of a run-time dependency. */
#include <math.h>
#include <string.h>
#include "cli.h"

#define W 720.0
#define H 450.0
#define L 80.0    /* margins: left, right, top, bottom */
#define R 150.0
#define T 40.0
#define B 60.0

static const char *colour[] = { "#1f77b4", "#d62728", "#2ca02c", "#9467bd" };

/* A round step for about 5 ticks over [lo, hi]. */
static double
tick_step (double lo, double hi)
{
  double span = hi - lo, s = pow (10, floor (log10 (span / 5)));
  if (span / s > 25)
    s *= 5;
  else if (span / s > 10)
    s *= 2;
  return s;
}

static void
range (const cli_plot *p, int axis, double *lo, double *hi)
{
  *lo = INFINITY;
  *hi = -INFINITY;
  for (int k = 0; k < p->nseries; k++)
    for (long i = 0; i < p->n; i++)
      {
        double v = axis ? p->y[k][i] : p->x[i];
        *lo = fmin (*lo, v);
        *hi = fmax (*hi, v);
      }
  if (!(*hi > *lo))
    {
      double d = *lo == 0 ? 1 : fabs (*lo) * 1e-3;
      *lo -= d;
      *hi += d;
    }
  else
    {
      double d = 0.05 * (*hi - *lo);
      *lo -= d;
      *hi += d;
    }
}

int
cli_plot_write (const cli_plot *p, const char *path)
{
  cli_out o;
  int s;

  if ((s = cli_out_open (&o, path)) != CLI_OK)
    return s;
  cli_plot_emit (p, o.fp);
  return cli_out_commit (&o);
}

void
cli_plot_emit (const cli_plot *p, FILE *fp)
{
  struct { FILE *fp; } o = { fp };
  double x0, x1, y0, y1, st;

  range (p, 0, &x0, &x1);
  range (p, 1, &y0, &y1);
#define PX(v) (L + ((v) - x0) / (x1 - x0) * (W - L - R))
#define PY(v) (H - B - ((v) - y0) / (y1 - y0) * (H - T - B))
  fprintf (o.fp, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
           "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%g\" height=\"%g\" "
           "viewBox=\"0 0 %g %g\" font-family=\"sans-serif\" font-size=\"12\">\n"
           "<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n"
           "<text x=\"%g\" y=\"24\" text-anchor=\"middle\" font-size=\"14\">%s</text>\n",
           W, H, W, H, (L + W - R) / 2, p->title);
  fprintf (o.fp, "<rect x=\"%g\" y=\"%g\" width=\"%g\" height=\"%g\" fill=\"none\" "
           "stroke=\"black\"/>\n", L, T, W - L - R, H - T - B);
  st = tick_step (x0, x1);
  for (double v = ceil (x0 / st) * st; v <= x1; v += st)
    fprintf (o.fp, "<line x1=\"%.6g\" y1=\"%g\" x2=\"%.6g\" y2=\"%g\" stroke=\"#ddd\"/>"
             "<text x=\"%.6g\" y=\"%g\" text-anchor=\"middle\">%.4g</text>\n",
             PX (v), T, PX (v), H - B, PX (v), H - B + 16, fabs (v) < st * 1e-9 ? 0 : v);
  st = tick_step (y0, y1);
  for (double v = ceil (y0 / st) * st; v <= y1; v += st)
    fprintf (o.fp, "<line x1=\"%g\" y1=\"%.6g\" x2=\"%g\" y2=\"%.6g\" stroke=\"#ddd\"/>"
             "<text x=\"%g\" y=\"%.6g\" text-anchor=\"end\">%.6g</text>\n",
             L, PY (v), W - R, PY (v), L - 6, PY (v) + 4, fabs (v) < st * 1e-9 ? 0 : v);
  fprintf (o.fp, "<text x=\"%g\" y=\"%g\" text-anchor=\"middle\">%s</text>\n"
           "<text transform=\"translate(18,%g) rotate(-90)\" text-anchor=\"middle\">%s</text>\n",
           (L + W - R) / 2, H - 16, p->xlabel, (T + H - B) / 2, p->ylabel);
  for (int k = 0; k < p->nseries; k++)
    {
      const char *c = colour[k % 4];
      fprintf (o.fp, "<polyline fill=\"none\" stroke=\"%s\" stroke-width=\"1.5\" points=\"", c);
      for (long i = 0; i < p->n; i++)
        fprintf (o.fp, "%s%.6g,%.6g", i ? " " : "", PX (p->x[i]), PY (p->y[k][i]));
      fputs ("\"/>\n", o.fp);
      if (p->n == 1)
        fprintf (o.fp, "<circle cx=\"%.6g\" cy=\"%.6g\" r=\"3\" fill=\"%s\"/>\n",
                 PX (p->x[0]), PY (p->y[k][0]), c);
      fprintf (o.fp, "<line x1=\"%g\" y1=\"%g\" x2=\"%g\" y2=\"%g\" stroke=\"%s\" "
               "stroke-width=\"2\"/><text x=\"%g\" y=\"%g\">%s</text>\n",
               W - R + 12, T + 14 + 18 * k, W - R + 32, T + 14 + 18 * k, c,
               W - R + 38, T + 18 + 18 * k, p->name[k]);
    }
  fputs ("</svg>\n", o.fp);
#undef PX
#undef PY
}
