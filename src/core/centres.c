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
pfam_status pfam_centres(const pfam_mat6 *A_c, double *a_pc, double *a_rc)
{
  double pc, rc;

  if (A_c == NULL || a_pc == NULL || a_rc == NULL)
    return PFAM_EINVAL;
  if (!pfami_mat6_finite(A_c))
    return PFAM_ENONFINITE;
  if (!(A_c->m[0][0] > 0.0) || !(A_c->m[1][1] > 0.0))
    return PFAM_EDOM;
  pc = -A_c->m[0][4] / A_c->m[0][0];
  rc = A_c->m[1][3] / A_c->m[1][1];
  if (!isfinite(pc) || !isfinite(rc))
    return PFAM_EDOM; /* e.g. a denormal diagonal */
  *a_pc = pc;
  *a_rc = rc;
  return PFAM_OK;
}
