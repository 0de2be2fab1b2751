/*
 * translate.c: moving a generalized inertia to another reference point.
 *
 * Reference: Barrows (2002), Eqs. 22-23 (the rigid change of reference
 * point) applied to the whole 6x6 matrix, as in the text after Eq. 29 and the
 * paper's Abstract ("used to compute the corresponding apparent mass matrix at
 * any other reference point").
 */
#include "internal.h"

/* out = x cross d */
static inline void cross(const double x[3], const double d[3], double out[3])
{
  out[0] = x[1] * d[2] - x[2] * d[1];
  out[1] = x[2] * d[0] - x[0] * d[2];
  out[2] = x[0] * d[1] - x[1] * d[0];
}

/*
 * pfam_translate: A_q = T^T A_o T with T = [I, d^x; 0, I].
 *
 * Eq. 22 with r -> O, o -> Q gives v_o = v_q + d^x omega. Expanded by blocks,
 *   A_q12 = A12 + A11 d^x
 *   A_q21 = A21 - d^x A11
 *   A_q22 = A22 + A21 d^x - d^x A_q12
 * using (X d^x) row i = (X row i) x d and (d^x Y) column j = d x (Y column j).
 * No symmetry is assumed, so any 6x6 matrix is moved exactly; about 150 flops.
 */
pfam_status pfam_translate(const pfam_mat6 *A_o, const double d[3], pfam_mat6 *A_q)
{
  pfam_mat6 A;
  double dd[3], x[3], y[3];
  int i, j;

  if (A_o == NULL || d == NULL || A_q == NULL)
    return PFAM_EINVAL;
  if (!pfami_mat6_finite(A_o) || !pfami_all_finite(d, 3))
    return PFAM_ENONFINITE;
  dd[0] = d[0]; /* d may point into A_q */
  dd[1] = d[1];
  dd[2] = d[2];

  for (i = 0; i < 3; ++i) {
    for (j = 0; j < 3; ++j) {
      A.m[i][j] = A_o->m[i][j];
      A.m[3 + i][3 + j] = A_o->m[3 + i][3 + j];
    }
    /* row i of A11 d^x and of A21 d^x */
    cross(&A_o->m[i][0], dd, x);
    cross(&A_o->m[3 + i][0], dd, y);
    for (j = 0; j < 3; ++j) {
      A.m[i][3 + j] = A_o->m[i][3 + j] + x[j];
      A.m[3 + i][3 + j] += y[j];
    }
  }
  for (j = 0; j < 3; ++j) {
    /* column j of d^x A11 and of d^x A_q12 */
    const double c11[3] = {A_o->m[0][j], A_o->m[1][j], A_o->m[2][j]};
    const double c12[3] = {A.m[0][3 + j], A.m[1][3 + j], A.m[2][3 + j]};
    cross(c11, dd, x); /* = -(d x c11) */
    cross(c12, dd, y); /* = -(d x c12) */
    for (i = 0; i < 3; ++i) {
      A.m[3 + i][j] = A_o->m[3 + i][j] + x[i];
      A.m[3 + i][3 + j] += y[i];
    }
  }

  if (!pfami_mat6_finite(&A))
    return PFAM_EDOM; /* finite inputs whose product overflows */
  *A_q = A;
  return PFAM_OK;
}
