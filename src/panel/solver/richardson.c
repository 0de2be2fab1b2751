/*
 * richardson.c: Richardson extrapolation of two panel results to an
 * infinitely fine mesh.
 */
#include "solver_internal.h"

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
                                  double p, pfam_mat6 *out, pfam_diag *diag)
{
  pfam_mat6 R;
  pfam_status st;
  double w1, w2, mmax = 0.0;
  int i, j;
  if (A1 == NULL)
    return pfami_fail_null(diag, "A1");
  if (A2 == NULL)
    return pfami_fail_null(diag, "A2");
  if (out == NULL)
    return pfami_fail_null(diag, "out");
  if ((st = pfami_fail_nonfinite6(diag, "A1", A1)) != PFAM_OK ||
      (st = pfami_fail_nonfinite6(diag, "A2", A2)) != PFAM_OK ||
      (st = pfami_fail_nonfinite(diag, "n1", &n1, 1)) != PFAM_OK ||
      (st = pfami_fail_nonfinite(diag, "n2", &n2, 1)) != PFAM_OK ||
      (st = pfami_fail_nonfinite(diag, "p", &p, 1)) != PFAM_OK)
    return st;
  if (!(n1 > 0.0))
    return pfam_diag_fail(diag, PFAM_EDOM, "n1", "n1 = %g is not positive", n1);
  if (!(p > 0.0))
    return pfam_diag_fail(diag, PFAM_EDOM, "p", "p = %g is not positive", p);
  if (!(n1 <= MAX_RATIO * n2))
    return pfam_diag_fail(diag, PFAM_EDOM, "n1",
                          "n1 = %g is above 2/3 of n2 = %g: the extrapolation would amplify "
                          "the difference of the two results more than twofold",
                          n1, n2);
  for (i = 0; i < 3; ++i)
    mmax = fmax(mmax, fabs(A2->m[i][i]));
  for (i = 0; i < 3; ++i)
    if (!(fabs(A2->m[i][i] - A1->m[i][i]) <= MAX_CHANGE * mmax))
      return pfam_diag_fail(diag, PFAM_EDOM, "A1",
                            "m%d%d differs between the two results by more than 25%% of the "
                            "largest translational mass (%g and %g): two bodies, or a mesh far "
                            "too coarse",
                            i + 1, i + 1, A1->m[i][i], A2->m[i][i]);
  w2 = pow(n2, p);
  w1 = pow(n1, p);
  for (i = 0; i < 6; ++i)
    for (j = 0; j < 6; ++j)
      R.m[i][j] = (w2 * A2->m[i][j] - w1 * A1->m[i][j]) / (w2 - w1);
  if (!pfami_mat6_finite(&R))
    return pfami_fail_overflow(diag, "the extrapolated matrix");
  {
    pfam_mat6 S; /* the symmetric part, which is what a panel result is */
    for (i = 0; i < 6; ++i)
      for (j = 0; j < 6; ++j)
        S.m[i][j] = 0.5 * (R.m[i][j] + R.m[j][i]);
    if ((st = pfami_check_psd(&S, (size_t)fmin(fmax(n2, 1.0), 1e15), 0.0, diag)) != PFAM_OK)
      return st;
  }
  *out = R;
  return PFAM_OK;
}
