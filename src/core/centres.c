/*
 * centres.c: pitch and roll centres from a matrix about the confluence point.
 *
 * Reference: Barrows (2002), Eqs. 56, 57 (from Eq. 29 with O = c).
 */
#include "internal.h"

/*
 * pfam_centres: a_pc = -A_c15/A_c11 (56), a_rc = A_c24/A_c22 (57).
 * Heights are positive above the confluence point (z is down), which is the
 * sign under which Eqs. 56 and 57 hold as printed (docs/conventions.md,
 * "Frame"; docs/equations.md, correction 6).
 */
pfam_status pfam_centres(const pfam_mat6 *A_c, double *a_pc, double *a_rc, pfam_diag *diag)
{
  double pc, rc;

  if (A_c == NULL)
    return pfami_fail_null(diag, "A_c");
  if (a_pc == NULL)
    return pfami_fail_null(diag, "a_pc");
  if (a_rc == NULL)
    return pfami_fail_null(diag, "a_rc");
  if (!pfami_mat6_finite(A_c))
    return pfami_fail_nonfinite6(diag, "A_c", A_c);
  if (!(A_c->m[0][0] > 0.0) || !(A_c->m[1][1] > 0.0)) {
    const int k = A_c->m[0][0] > 0.0 ? 1 : 0;
    return pfam_diag_fail(diag, PFAM_EDOM, "A_c", "A_c[%d][%d] = %g is not > 0", k, k,
                          A_c->m[k][k]);
  }
  pc = -A_c->m[0][4] / A_c->m[0][0];
  rc = A_c->m[1][3] / A_c->m[1][1];
  if (!isfinite(pc) || !isfinite(rc)) /* e.g. a denormal diagonal */
    return pfami_fail_overflow(diag, isfinite(pc) ? "a_rc = A_c[1][3] / A_c[1][1]"
                                                  : "a_pc = -A_c[0][4] / A_c[0][0]");
  *a_pc = pc;
  *a_rc = rc;
  return PFAM_OK;
}
