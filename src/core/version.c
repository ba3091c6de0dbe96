/* version.c -- the library's version and status messages. */
#include "impl.h"

#define ADH_STR2(x) #x
#define ADH_STR(x) ADH_STR2 (x)

const char *
adh_version (void)
{
  return ADH_STR (ADH_VERSION_MAJOR) "." ADH_STR (ADH_VERSION_MINOR) "."
    ADH_STR (ADH_VERSION_PATCH);
}

long
adh_version_num (void)
{
  return ADH_VERSION;
}

int
adh_thread_safe (void)
{
  return mpfr_buildopt_tls_p ();
}

const char *
adh_strerror (int status)
{
  switch (status)
    {
    case ADH_OK: return "success";
    case ADH_EPARSE: return "malformed number";
    case ADH_ERANGE: return "out of range";
    case ADH_ELIMIT: return "beyond the documented limits";
    case ADH_EROUND: return "cannot be rounded at the working precision";
    case ADH_EPREC: return "cannot be verified within the precision cap";
    case ADH_EOVERFLOW: return "a value left MPFR's exponent range";
    case ADH_ENOMEM: return "out of memory";
    case ADH_EIO: return "input/output error";
    default: return "unknown status";
    }
}
