/*
 * cholesky.h: the 6x6 Cholesky solve behind Eq. 69, in its square-root-free
 * form S = L D L^T (L unit lower triangular). Internal.
 *
 * Reference: Golub and Van Loan, Matrix Computations, sec. 4.1 (LDL^T) and
 * Alg. 4.2.1; the Cholesky factor is L D^(1/2).
 *
 * Two choices are for speed, which is dominated by serial dependency chains
 * (n = 6 is too small for anything else to matter):
 * - no square roots (LDL^T rather than L L^T);
 * - the right-hand side b rides along as a seventh row of the factorization:
 *   its row of L D is then exactly the forward-substitution result y with
 *   L y = b, so the forward solve costs no chain of its own.
 * The function is static inline so that, with n fixed, the compiler unrolls
 * it into the caller.
 */
#ifndef PFAM_CHOLESKY_H
#define PFAM_CHOLESKY_H

#include "internal.h"

/*
 * Solves S x = b for symmetric S (lower triangle read). Returns 0, with x
 * unspecified, unless every pivot D_j exceeds 16 eps S_jj: a pivot at
 * rounding level means S is singular to working precision (or indefinite),
 * and a solution would be noise. x may alias b.
 */
static inline int pfami_chol6_solve(const double S[6][6], const double b[6], double x[6])
{
  double Ld[7][6]; /* Ld[i][k] = L[i][k] D_k; row 6 is b's: y */
  double L[7][6], inv_d[6], y[6];
  int i, j, k;
  for (j = 0; j < 6; ++j) {
    double dj = S[j][j];
    for (k = 0; k < j; ++k)
      dj -= Ld[j][k] * L[j][k];
    if (!(dj > 16.0 * DBL_EPSILON * S[j][j]))
      return 0;
    inv_d[j] = 1.0 / dj;
    for (i = j + 1; i < 7; ++i) {
      double s = i < 6 ? S[i][j] : b[j];
      for (k = 0; k < j; ++k)
        s -= Ld[i][k] * L[j][k];
      Ld[i][j] = s;
      L[i][j] = s * inv_d[j];
    }
  }
  /* L[6][j] = y_j / D_j; back substitution L^T x = D^-1 y */
  for (j = 0; j < 6; ++j)
    y[j] = L[6][j];
  for (j = 5; j > 0; --j)
    for (i = 0; i < j; ++i)
      y[i] -= L[j][i] * y[j];
  for (i = 0; i < 6; ++i)
    x[i] = y[i];
  return 1;
}

#endif /* PFAM_CHOLESKY_H */
