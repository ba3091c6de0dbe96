/* t-load-solver.c -- the load of `adhcoef load` (the series (2.19) summed
   to its cut and confirmed by the closed form (2.22), src/strip/row.c)
   against the series-free solution of the same model by incremental
   superposition (src/strip/solver*.c: a Chebyshev collocation of the
   Volterra equation, no gamma_n, delta_n, no series), for nu = 0, 1/3,
   0.49 at a/h = 0.05, 0.1, 0.25, 0.5: (1.4) to D1 digits and the
   O((a/h)^2) model to D2 digits.  And the strip itself: --model strip's
   row against the solver directly is the same code, so its checks are
   the limits: h -> oo gives the half-plane (through (1.4), which holds
   the strip's O(a/h) term, to O((a/h)^2)), and the O((a/h)^2) model is
   within O((a/h)^3) of it -- at nu = 1/2 (tau = 0) too, where the strip is
   frictionless and that model is P_2 = m a^2/(2R)/(1 - b_2 a^2/h^2). */
#include <math.h>
#include <string.h>
#include "tests.h"
#include "adhcoef_strip.h"

#define D1 15
#define D2 10

/* |x - y| <= 10^(1 - digits) |y|: the same to `digits` digits, give or
   take a unit of the last. */
static int
agree (const mpfr_t x, const char *ys, int digits)
{
  mpfr_t y, d;
  int ok;
  mpfr_inits2 (128, y, d, (mpfr_ptr) 0);
  mpfr_set_str (y, ys, 10, MPFR_RNDN);
  mpfr_sub (d, x, y, MPFR_RNDN);
  mpfr_div (d, d, y, MPFR_RNDN);
  ok = fabs (mpfr_get_d (d, MPFR_RNDN)) <= pow (10, 1 - digits);
  mpfr_clears (y, d, (mpfr_ptr) 0);
  return ok;
}

static void
check (const char *nu, const char *eta_s)
{
  adh_material m;
  adh_load_row row;
  adh_load_opts o1 = { D1, 1, 0 }, o2 = { D2, 2, 0 };
  mpq_t E, h, R, a;
  mpfr_t P;
  int dc, st;

  adh_material_init (&m);
  test_material_nu (&m, nu);
  mpq_inits (E, h, R, a, (mpq_ptr) 0);
  mpq_set_ui (E, 1, 1);
  mpq_set_ui (R, 100, 1);
  mpq_set_ui (a, 1, 1);
  mpq_set_str (h, eta_s, 10);
  mpq_canonicalize (h);
  mpq_inv (h, h);          /* h = a/eta */
  mpfr_init2 (P, 128);

  adh_load_row_init (&row, D1);
  st = adh_load_eval (&row, &m, E, h, R, a, &o1);
  if (st != ADH_OK)
    test_fail ("nu = %s, a/h = %s: load (1.4) status %d", nu, eta_s, st);
  else if ((st = adh_solver_load (P, &dc, &m, ADH_MODEL_PAPER, E, h, R, a,
                                  D1)) != ADH_OK)
    test_fail ("nu = %s, a/h = %s: solver (1.4) status %d (%d digits)", nu,
               eta_s, st, dc);
  else if (!agree (P, row.P2, D1))
    mpfr_printf ("FAIL nu = %s, a/h = %s: (1.4) series %s, solver %.20Re\n",
                 nu, eta_s, row.P2, P), test_fail ("(above)");
  adh_load_row_clear (&row);

  adh_load_row_init (&row, D2);
  st = adh_load_eval (&row, &m, E, h, R, a, &o2);
  if (st != ADH_OK)
    test_fail ("nu = %s, a/h = %s: load order 2 status %d (%d digits fixed)",
               nu, eta_s, st, row.digits_max);
  else if (strstr (row.method, "order2:superposition") != NULL)
    ;   /* the row came from the solver itself: nothing to compare */
  else if ((st = adh_solver_load (P, &dc, &m, ADH_MODEL_ORDER2, E, h, R, a,
                                  D2)) != ADH_OK)
    test_fail ("nu = %s, a/h = %s: solver order 2 status %d", nu, eta_s, st);
  else if (!agree (P, row.P2_order2, D2))
    mpfr_printf ("FAIL nu = %s, a/h = %s: O((a/h)^2) series %s, solver "
                 "%.20Re\n", nu, eta_s, row.P2_order2, P),
      test_fail ("(above)");
  adh_load_row_clear (&row);
  mpfr_clear (P);
  mpq_clears (E, h, R, a, (mpq_ptr) 0);
  adh_material_clear (&m);
}

/* --model strip: at h = 1e5 a the half-plane, to the digits printed;
   at h = 10a and 20a the O((a/h)^2) model within 2 (a/h)^3. */
static void
check_strip (const char *nu)
{
  adh_material m;
  adh_load_row row;
  adh_load_opts o = { 15, 2, 0 };
  mpq_t E, h, R, a;
  static const long hs[] = { 100000, 20, 10 };

  adh_material_init (&m);
  test_material_nu (&m, nu);
  mpq_inits (E, h, R, a, (mpq_ptr) 0);
  mpq_set_ui (E, 3, 1);
  mpq_set_ui (R, 7, 1);
  mpq_set_ui (a, 1, 1);
  for (int i = 0; i < 3; i++)
    {
      int st;
      mpq_set_ui (h, (unsigned long) hs[i], 1);
      adh_load_row_init (&row, 15);
      st = adh_load_strip_row (&row, &m, E, h, R, a, &o);
      if (st != ADH_OK)
        test_fail ("nu = %s, h = %ld: strip row status %d", nu, hs[i], st);
      else if (hs[i] == 100000)
        {
          /* the thickness enters at O(a/h) through mu, the same in (1.4),
             which the strip then differs from at O((a/h)^2) = 1e-10 */
          double r = atof (row.ratio), c = atof (row.paper_change);
          if (!(fabs (r - 1) <= 10 * 1e-5) || !(fabs (c) <= 1e-9)
              || row.paper_change[0] == '\0')
            test_fail ("nu = %s, h = 1e5 a: strip %s, half-plane %s, (1.4) "
                       "off by %s", nu, row.P2, row.P2_halfplane,
                       row.paper_change);
        }
      else
        {
          double e = 1.0 / (double) hs[i];
          double c = atof (row.order2_change);
          if (!(fabs (c) <= 2 * e * e * e) || row.order2_change[0] == '\0')
            test_fail ("nu = %s, h = %ld a: O((a/h)^2) model off the strip "
                       "by %s, more than 2 (a/h)^3", nu, hs[i],
                       row.order2_change);
        }
      adh_load_row_clear (&row);
    }
  mpq_clears (E, h, R, a, (mpq_ptr) 0);
  adh_material_clear (&m);
}

int
main (void)
{
  const char *nus[] = { "0", "1/3", "49/100" };
  const char *etas[] = { "1/20", "1/10", "1/4", "1/2" };
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 4; j++)
      check (nus[i], etas[j]);
  check_strip ("1/3");
  check_strip ("0");
  check_strip ("1/2");   /* tau = 0: the frictionless strip */
  return test_exit ();
}
