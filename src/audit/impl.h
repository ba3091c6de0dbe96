/* impl.h -- private helpers of the audit module. */
#ifndef ADH_AUDIT_IMPL_H
#define ADH_AUDIT_IMPL_H

#include "adhcoef_audit.h"

/* |err| / tol rounded up as a double (0 when err is 0, +inf when only
   tol is). */
double _adh_audit_ratio (const mpfr_t err, const mpfr_t tol);

/* Record one case of discrepancy `worst` (in the check's unit) at index
   `at`, `ratio` times its tolerance. */
void _adh_audit_record (adh_audit_check *res, double worst, double ratio,
                        long at);

/* A ball usable by the audit: non-NULL with a finite midpoint and a
   finite radius. */
int _adh_audit_ball_ok (const adh_ball *b);

/* The largest midpoint precision of the balls given (NULL-terminated). */
mpfr_prec_t _adh_audit_max_prec (const adh_ball *b, ...);

#endif /* ADH_AUDIT_IMPL_H */
