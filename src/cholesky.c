/*
 * cholesky.c: the 6x6 Cholesky factorization behind Eq. 69.
 *
 * Reference: Golub and Van Loan, Matrix Computations, Alg. 4.2.1 (the
 * column-oriented "gaxpy" Cholesky), specialised to n = 6.
 */
#include "internal.h"

/*
 * pfami_chol6: S = L L^T. The pivot test is relative, d_j > 16 eps S_jj:
 * a pivot at rounding level means the sum of inertias is singular to working
 * precision, and solving with it would return noise, not accelerations.
 */
int pfami_chol6(const double S[6][6], double L[6][6], double inv_d[6])
{
  int i, j, k;
  for (j = 0; j < 6; ++j) {
    double d = S[j][j];
    for (k = 0; k < j; ++k)
      d -= L[j][k] * L[j][k];
    if (!(d > 16.0 * DBL_EPSILON * S[j][j]) || !(S[j][j] > 0.0))
      return 0;
    L[j][j] = sqrt(d);
    inv_d[j] = 1.0 / L[j][j];
    for (i = j + 1; i < 6; ++i) {
      double s = S[i][j];
      for (k = 0; k < j; ++k)
        s -= L[i][k] * L[j][k];
      L[i][j] = s * inv_d[j];
    }
  }
  return 1;
}

/* pfami_chol6_solve: forward then back substitution. */
void pfami_chol6_solve(const double L[6][6], const double inv_d[6], const double b[6], double x[6])
{
  double y[6];
  int i, k;
  for (i = 0; i < 6; ++i) {
    double s = b[i];
    for (k = 0; k < i; ++k)
      s -= L[i][k] * y[k];
    y[i] = s * inv_d[i];
  }
  for (i = 5; i >= 0; --i) {
    double s = y[i];
    for (k = i + 1; k < 6; ++k)
      s -= L[k][i] * y[k];
    y[i] = s * inv_d[i];
  }
  for (i = 0; i < 6; ++i)
    x[i] = y[i];
}
