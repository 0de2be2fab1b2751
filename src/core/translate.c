/*
 * translate.c: moving a generalized inertia to another reference point.
 *
 * Reference: Barrows (2002), Eqs. 22-23 (the rigid change of reference
 * point) applied to the whole 6x6 matrix, as in the text after Eq. 29 and the
 * paper's Abstract ("used to compute the corresponding apparent mass matrix at
 * any other reference point").
 */
#include "internal.h"

/*
 * pfam_translate: A_q = T^T A_o T with T = [I, d^x; 0, I].
 *
 * Eq. 22 with r -> O, o -> Q gives v_o = v_q + d^x omega. Expanded by blocks,
 *   A_q12 = A12 + A11 d^x
 *   A_q21 = A21 - d^x A11
 *   A_q22 = A22 + A21 d^x - d^x A_q12
 * using (X d^x) row i = (X row i) x d and -(d^x Y) column j = (Y column j) x d.
 * No symmetry is assumed, so any 6x6 matrix is moved exactly; about 150 flops.
 */
pfam_status pfam_translate(const pfam_mat6 *A_o, const double d[3], pfam_mat6 *A_q, pfam_diag *diag)
{
  pfam_mat6 A;
  double d0, d1, d2;
  int i, j;

  if (A_o == NULL)
    return pfami_fail_null(diag, "A_o");
  if (d == NULL)
    return pfami_fail_null(diag, "d");
  if (A_q == NULL)
    return pfami_fail_null(diag, "A_q");
  d0 = d[0]; /* d may point into A_q */
  d1 = d[1];
  d2 = d[2];

  for (i = 0; i < 3; ++i) {
    const double *a11 = A_o->m[i], *a12 = A_o->m[i] + 3;
    /* A_q11 = A11; row i of A_q12 = A12 + A11 d^x */
    A.m[i][0] = a11[0];
    A.m[i][1] = a11[1];
    A.m[i][2] = a11[2];
    A.m[i][3] = a12[0] + (a11[1] * d2 - a11[2] * d1);
    A.m[i][4] = a12[1] + (a11[2] * d0 - a11[0] * d2);
    A.m[i][5] = a12[2] + (a11[0] * d1 - a11[1] * d0);
  }
  for (j = 0; j < 3; ++j) {
    /* column j of A_q21 = A21 - d^x A11, and of A_q22 = A22 + A21 d^x - d^x A_q12 */
    const double c0 = A_o->m[0][j], c1 = A_o->m[1][j], c2 = A_o->m[2][j];
    const double q0 = A.m[0][3 + j], q1 = A.m[1][3 + j], q2 = A.m[2][3 + j];
    const int jp = (j + 1) % 3, jm = (j + 2) % 3;
    /* (A21 d^x)[i][j] = A21[i][jp] d[jm] - A21[i][jm] d[jp] */
    const double djm = j == 0 ? d2 : j == 1 ? d0 : d1;
    const double djp = j == 0 ? d1 : j == 1 ? d2 : d0;
    A.m[3][j] = A_o->m[3][j] + (c1 * d2 - c2 * d1);
    A.m[4][j] = A_o->m[4][j] + (c2 * d0 - c0 * d2);
    A.m[5][j] = A_o->m[5][j] + (c0 * d1 - c1 * d0);
    for (i = 0; i < 3; ++i) {
      const double *a21 = A_o->m[3 + i];
      const double q_x_d = i == 0   ? q1 * d2 - q2 * d1
                           : i == 1 ? q2 * d0 - q0 * d2
                                    : q0 * d1 - q1 * d0;
      A.m[3 + i][3 + j] = A_o->m[3 + i][3 + j] + (a21[jp] * djm - a21[jm] * djp) + q_x_d;
    }
  }

  /* One scan of the result checks the inputs too: every A_q[i][j] is
   * A_o[i][j] plus finite terms, and each d[k] multiplies some entry in
   * A_q12, so a NaN or Inf anywhere in the input (Inf * 0 = NaN included)
   * reaches the result. Only on failure are the inputs scanned, to tell a
   * bad input from an overflow. */
  if (!pfami_mat6_finite(&A)) {
    const pfam_status s = pfami_fail_nonfinite6(diag, "A_o", A_o);
    if (s != PFAM_OK)
      return s;
    if (!pfami_all_finite(d, 3))
      return pfami_fail_nonfinite(diag, "d", d, 3);
    return pfami_fail_overflow(diag, "the matrix moved by d");
  }
  *A_q = A;
  return PFAM_OK;
}
