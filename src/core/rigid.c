/*
 * rigid.c: the generalized inertia of the real mass.
 *
 * Reference: Barrows (2002), Eq. 59; J_oR by the parallel-axis theorem
 * (Hughes, Spacecraft Attitude Dynamics, sec. 3.3).
 */
#include "internal.h"

/* 3x3 symmetric positive definite, to working precision (Cholesky pivots). */
static int spd3(const double J[3][3])
{
  const double d0 = J[0][0];
  double l10, l20, d1, l21, d2;
  if (!(d0 > 0.0))
    return 0;
  l10 = J[1][0] / sqrt(d0);
  l20 = J[2][0] / sqrt(d0);
  d1 = J[1][1] - l10 * l10;
  if (!(d1 > 16.0 * DBL_EPSILON * J[1][1]))
    return 0;
  l21 = (J[2][1] - l20 * l10) / sqrt(d1);
  d2 = J[2][2] - l20 * l20 - l21 * l21;
  return d2 > 16.0 * DBL_EPSILON * J[2][2];
}

/*
 * pfam_rigid_matrix: Eq. 59, A_oR = [m I, -m r^x; m r^x, J_oR] with
 * J_oR = J_cg - m r^x r^x = J_cg + m (|r|^2 I - r r^T), with the diagonal
 * m (|r|^2 - r_i^2) evaluated as m times the other two squares.
 * The symmetric part of J_cg is used; the result is exactly symmetric.
 *
 * Order of the checks (status.h): the result is built and tested for
 * overflow (PFAM_EDOM) before J_cg is tested for symmetry and definiteness
 * (PFAM_ENOTSPD), so that an input bad in both ways gets PFAM_EDOM. The
 * symmetric part is formed as 0.5 J_ij + 0.5 J_ji, which cannot overflow
 * (the mean of two finite numbers is finite), and as J_ij itself when the two
 * are equal, which keeps a symmetric J_cg bit for bit, subnormals included.
 */
pfam_status pfam_rigid_matrix(double mass, const double r_cg[3], const pfam_mat3 *J_cg,
                              pfam_mat6 *A_o, pfam_diag *diag)
{
  pfam_mat6 A;
  double J[3][3], r[3];
  int i, j;

  if (r_cg == NULL)
    return pfami_fail_null(diag, "r_cg");
  if (J_cg == NULL)
    return pfami_fail_null(diag, "J_cg");
  if (A_o == NULL)
    return pfami_fail_null(diag, "A_o");
  if (!isfinite(mass))
    return pfam_diag_fail(diag, PFAM_ENONFINITE, "mass", "mass = %g", mass);
  if (!pfami_all_finite(r_cg, 3))
    return pfami_fail_nonfinite(diag, "r_cg", r_cg, 3);
  for (i = 0; i < 3; ++i)
    for (j = 0; j < 3; ++j)
      if (!isfinite(J_cg->m[i][j]))
        return pfam_diag_fail(diag, PFAM_ENONFINITE, "J_cg", "J_cg[%d][%d] = %g", i, j,
                              J_cg->m[i][j]);
  if (!(mass > 0.0))
    return pfam_diag_fail(diag, PFAM_EDOM, "mass", "mass = %g is not > 0", mass);
  for (i = 0; i < 3; ++i)
    for (j = 0; j < 3; ++j) {
      const double a = J_cg->m[i][j], b = J_cg->m[j][i];
      J[i][j] = a == b ? a : 0.5 * a + 0.5 * b;
    }
  r[0] = r_cg[0];
  r[1] = r_cg[1];
  r[2] = r_cg[2];

  pfami_rigid_form(mass, r, (const double(*)[3])J, &A);

  if (!pfami_mat6_finite(&A))
    return pfami_fail_overflow(diag, "the inertia about O (m, m r and J_cg - m r^x r^x)");
  if (!pfami_symmetric(&J_cg->m[0][0], 3, PFAM_SYMMETRY_RTOL))
    return pfami_fail_asymmetric(diag, "J_cg", &J_cg->m[0][0], 3, PFAM_SYMMETRY_RTOL);
  if (!spd3((const double(*)[3])J))
    return pfam_diag_fail(diag, PFAM_ENOTSPD, "J_cg",
                          "J_cg is not positive definite (its Cholesky factorization meets a "
                          "pivot below 16 eps of its diagonal)");
  *A_o = A;
  return PFAM_OK;
}
