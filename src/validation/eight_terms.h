/*
 * eight_terms.h: the eight parameters of a panel result, for the
 * validation programs (pfam-panel-validate, pfam-sweep).
 */
#ifndef PFAM_EIGHT_TERMS_H
#define PFAM_EIGHT_TERMS_H

#include <parafoil_am/parafoil_am.h>

/* The eight parameters of a matrix about the confluence point (Barrows
 * 2002, Eqs. 28, 29, 56, 57): m11, m22, m33, I11 about the roll centre, I22
 * about the pitch centre, I33, a_pc, a_rc. 0, or -1 when pfam_centres
 * refuses the matrix, with d (may be NULL) saying why. */
static int eight_terms(const pfam_mat6 *A, double t[8], pfam_diag *d)
{
  if (pfam_centres(A, &t[6], &t[7], d) != PFAM_OK)
    return -1;
  t[0] = A->m[0][0];
  t[1] = A->m[1][1];
  t[2] = A->m[2][2];
  t[3] = A->m[3][3] - A->m[1][1] * t[7] * t[7];
  t[4] = A->m[4][4] - A->m[0][0] * t[6] * t[6];
  t[5] = A->m[5][5];
  return 0;
}

#endif /* PFAM_EIGHT_TERMS_H */
