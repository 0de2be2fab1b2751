/*
 * richardson.c: Richardson extrapolation of two panel results to an
 * infinitely fine mesh.
 */
#include "panel_internal.h"

/*
 * pfam_panel_richardson: with an error that falls as N^-p,
 * A_inf = (N2^p A2 - N1^p A1) / (N2^p - N1^p).
 */
pfam_status pfam_panel_richardson(const pfam_mat6 *A1, double n1, const pfam_mat6 *A2, double n2,
                                  double p, pfam_mat6 *out)
{
  pfam_mat6 R;
  double w1, w2;
  int i, j;
  if (A1 == NULL || A2 == NULL || out == NULL)
    return PFAM_EINVAL;
  if (!pfami_mat6_finite(A1) || !pfami_mat6_finite(A2) || !isfinite(n1) || !isfinite(n2) ||
      !isfinite(p))
    return PFAM_ENONFINITE;
  if (!(n1 > 0.0 && n2 > 0.0 && p > 0.0) || n1 == n2)
    return PFAM_EDOM;
  w2 = pow(n2, p);
  w1 = pow(n1, p);
  for (i = 0; i < 6; ++i)
    for (j = 0; j < 6; ++j)
      R.m[i][j] = (w2 * A2->m[i][j] - w1 * A1->m[i][j]) / (w2 - w1);
  if (!pfami_mat6_finite(&R))
    return PFAM_EDOM;
  *out = R;
  return PFAM_OK;
}
