/* material.c -- exact material parameters: nu, kappa, chi, tau.

   Plane strain: kappa = 3 - 4 nu; plane stress: kappa = (3 - nu)/(1 + nu);
   chi = (kappa - 1)/(kappa + 1) in both, and tau = ln(kappa)/pi.  All of
   these but tau are rational when nu or kappa is, and are kept exactly. */
#include <stdlib.h>
#include "impl.h"

void
adh_material_init (adh_material *m)
{
  m->input = ADH_INPUT_NU;
  m->plane = ADH_PLANE_STRAIN;
  mpq_init (m->given);
  mpq_init (m->kappa);
  mpq_init (m->chi);
  mpq_init (m->tau);
  m->kappa_exact = 0;
  m->tau_exact = 0;
}

void
adh_material_clear (adh_material *m)
{
  mpq_clear (m->given);
  mpq_clear (m->kappa);
  mpq_clear (m->chi);
  mpq_clear (m->tau);
}

adh_material *
adh_material_new (void)
{
  adh_material *m = (adh_material *) malloc (sizeof *m);
  if (m != NULL)
    adh_material_init (m);
  return m;
}

void
adh_material_free (adh_material *m)
{
  if (m == NULL)
    return;
  adh_material_clear (m);
  free (m);
}

void
adh_material_set (adh_material *rop, const adh_material *op)
{
  rop->input = op->input;
  rop->plane = op->plane;
  rop->kappa_exact = op->kappa_exact;
  rop->tau_exact = op->tau_exact;
  mpq_set (rop->given, op->given);
  mpq_set (rop->kappa, op->kappa);
  mpq_set (rop->chi, op->chi);
  mpq_set (rop->tau, op->tau);
}

static int
cmp_si (const mpq_t q, long num, unsigned long den)
{
  return mpq_cmp_si (q, num, den);
}

/* Fill kappa, chi and, when kappa = 1, tau = 0 from an exact kappa. */
static void
set_from_kappa (adh_material *m, const mpq_t kappa)
{
  mpq_t one;
  mpq_init (one);
  mpq_set_ui (one, 1, 1);
  mpq_set (m->kappa, kappa);
  m->kappa_exact = 1;
  mpq_sub (m->chi, kappa, one);
  mpq_add (one, kappa, one);
  mpq_div (m->chi, m->chi, one);
  m->tau_exact = (cmp_si (kappa, 1, 1) == 0);
  mpq_set_ui (m->tau, 0, 1);
  mpq_clear (one);
}

/* 1e-200 exactly. */
static void
tiny (mpq_t q)
{
  mpz_t d;
  mpz_init (d);
  mpz_ui_pow_ui (d, 10, 200);
  mpq_set_ui (q, 1, 1);
  mpq_set_den (q, d);
  mpz_clear (d);
}

/* tau must be 0 or at least about 1e-200: the engine's bounds are
   absolute for gamma_n, which are proportional to tau. */
static int
tau_within_limit (const mpq_t tau_or_kappa_minus_1)
{
  mpq_t t;
  int ok;
  if (mpq_sgn (tau_or_kappa_minus_1) == 0)
    return 1;
  mpq_init (t);
  tiny (t);
  ok = mpq_cmp (tau_or_kappa_minus_1, t) >= 0;
  mpq_clear (t);
  return ok;
}

static int
kappa_within_limit (const mpq_t kappa)
{
  mpq_t x;
  int ok;
  mpq_init (x);
  mpq_set_ui (x, 1, 1);
  mpq_sub (x, kappa, x);
  ok = cmp_si (kappa, ADH_KAPPA_LIMIT, 1) <= 0 && tau_within_limit (x);
  mpq_clear (x);
  return ok;
}

int
adh_material_set_nu_q (adh_material *m, const mpq_t nu, adh_plane plane)
{
  mpq_t kappa, t;
  int st = ADH_OK;

  if (plane != ADH_PLANE_STRAIN && plane != ADH_PLANE_STRESS)
    return ADH_ERANGE;
  if (cmp_si (nu, -1, 1) <= 0 || cmp_si (nu, 1, 2) > 0)
    return ADH_ERANGE;
  mpq_init (kappa);
  mpq_init (t);
  if (plane == ADH_PLANE_STRAIN)
    {
      mpq_set_si (t, 4, 1);          /* kappa = 3 - 4 nu */
      mpq_mul (t, t, nu);
      mpq_set_si (kappa, 3, 1);
      mpq_sub (kappa, kappa, t);
    }
  else
    {
      mpq_set_si (t, 3, 1);          /* kappa = (3 - nu)/(1 + nu) */
      mpq_sub (kappa, t, nu);
      mpq_set_si (t, 1, 1);
      mpq_add (t, t, nu);
      mpq_div (kappa, kappa, t);
    }
  if (!kappa_within_limit (kappa))
    st = ADH_ELIMIT;
  if (st == ADH_OK)
    {
      m->input = ADH_INPUT_NU;
      m->plane = plane;
      mpq_set (m->given, nu);
      set_from_kappa (m, kappa);
    }
  mpq_clear (kappa);
  mpq_clear (t);
  return st;
}

int
adh_material_set_kappa_q (adh_material *m, const mpq_t kappa)
{
  if (cmp_si (kappa, 1, 1) < 0)
    return ADH_ERANGE;
  if (!kappa_within_limit (kappa))
    return ADH_ELIMIT;
  m->input = ADH_INPUT_KAPPA;
  m->plane = ADH_PLANE_STRAIN;
  mpq_set (m->given, kappa);
  set_from_kappa (m, kappa);
  return ADH_OK;
}

int
adh_material_set_tau_q (adh_material *m, const mpq_t tau)
{
  if (mpq_sgn (tau) < 0)
    return ADH_ERANGE;
  if (cmp_si (tau, ADH_TAU_LIMIT, 1) > 0 || !tau_within_limit (tau))
    return ADH_ELIMIT;
  m->input = ADH_INPUT_TAU;
  m->plane = ADH_PLANE_STRAIN;
  mpq_set (m->given, tau);
  mpq_set (m->tau, tau);
  m->tau_exact = 1;
  m->kappa_exact = (mpq_sgn (tau) == 0);
  mpq_set_ui (m->kappa, 1, 1);
  mpq_set_ui (m->chi, 0, 1);
  return ADH_OK;
}

/* The string setters: parse exactly, then the rational setter. */
typedef int (*set_q_fn) (adh_material *, const mpq_t, adh_plane);

static int
set_from_string (adh_material *m, const char *s, adh_plane plane,
                 set_q_fn set)
{
  mpq_t q;
  int st;
  mpq_init (q);
  st = adh_parse_rational (q, s);
  if (st == ADH_OK)
    st = set (m, q, plane);
  mpq_clear (q);
  return st;
}

static int
kappa_q (adh_material *m, const mpq_t q, adh_plane plane)
{
  (void) plane;
  return adh_material_set_kappa_q (m, q);
}

static int
tau_q (adh_material *m, const mpq_t q, adh_plane plane)
{
  (void) plane;
  return adh_material_set_tau_q (m, q);
}

int
adh_material_set_nu (adh_material *m, const char *s, adh_plane plane)
{
  return set_from_string (m, s, plane, adh_material_set_nu_q);
}

int
adh_material_set_kappa (adh_material *m, const char *s)
{
  return set_from_string (m, s, ADH_PLANE_STRAIN, kappa_q);
}

int
adh_material_set_tau (adh_material *m, const char *s)
{
  return set_from_string (m, s, ADH_PLANE_STRAIN, tau_q);
}

int
adh_material_tau_is_zero (const adh_material *m)
{
  return m->tau_exact && mpq_sgn (m->tau) == 0;
}
