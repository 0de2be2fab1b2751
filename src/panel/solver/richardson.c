/*
 * richardson.c: Richardson extrapolation of two panel results to an
 * infinitely fine mesh.
 */
#include "../panel_internal.h"

/* The coarse mesh must have at most this share of the fine one's panels:
 * the extrapolation multiplies the difference of the two results by
 * N1^p/(N2^p - N1^p), which is 2 at this ratio for p = 1. */
#define MAX_RATIO (2.0 / 3.0)
/* Two discretisations of one body differ by their discretisation errors,
 * a few per cent at the coarsest sizes worth extrapolating from; a larger
 * difference in a translational mass, against the largest, means two
 * bodies or a mesh far too coarse. */
#define MAX_CHANGE 0.25

/*
 * pfam_panel_richardson: with an error that falls as N^-p,
 * A_inf = (N2^p A2 - N1^p A1) / (N2^p - N1^p). The result must itself be
 * a generalized inertia, within the finer solve's error (pfami_check_psd).
 */
pfam_status pfam_panel_richardson(const pfam_mat6 *A1, double n1, const pfam_mat6 *A2, double n2,
                                  double p, pfam_mat6 *out)
{
  pfam_mat6 R;
  double w1, w2, mmax = 0.0;
  int i, j;
  if (A1 == NULL || A2 == NULL || out == NULL)
    return PFAM_EINVAL;
  if (!pfami_mat6_finite(A1) || !pfami_mat6_finite(A2) || !isfinite(n1) || !isfinite(n2) ||
      !isfinite(p))
    return PFAM_ENONFINITE;
  if (!(n1 > 0.0 && p > 0.0) || !(n1 <= MAX_RATIO * n2))
    return PFAM_EDOM;
  for (i = 0; i < 3; ++i)
    mmax = fmax(mmax, fabs(A2->m[i][i]));
  for (i = 0; i < 3; ++i)
    if (!(fabs(A2->m[i][i] - A1->m[i][i]) <= MAX_CHANGE * mmax))
      return PFAM_EDOM;
  w2 = pow(n2, p);
  w1 = pow(n1, p);
  for (i = 0; i < 6; ++i)
    for (j = 0; j < 6; ++j)
      R.m[i][j] = (w2 * A2->m[i][j] - w1 * A1->m[i][j]) / (w2 - w1);
  if (!pfami_mat6_finite(&R))
    return PFAM_EDOM;
  {
    pfam_mat6 S; /* the symmetric part, which is what a panel result is */
    for (i = 0; i < 6; ++i)
      for (j = 0; j < 6; ++j)
        S.m[i][j] = 0.5 * (R.m[i][j] + R.m[j][i]);
    if (pfami_check_psd(&S, (size_t)fmin(fmax(n2, 1.0), 1e15), 0.0, NULL) != PFAM_OK)
      return PFAM_ENOTSPD;
  }
  *out = R;
  return PFAM_OK;
}
