/*
 * ellipsoid.c: the apparent mass of an ellipsoid (Lamb, Hydrodynamics,
 * sec. 373), with Carlson's R_D.
 */
#include "internal.h"

/*
 * rd: R_D(x, y, z) by duplication (Carlson 1995, sec. 2). Each step
 * replaces (x, y, z) by ((x + l)/4, ...), l = sqrt(xy) + sqrt(xz) + sqrt(yz),
 * which leaves R_D(x,y,z) = 3 sum 4^-k / (sqrt(z_k) (z_k + l_k)) + 4^-n
 * R_D(x_n, y_n, z_n) invariant and pulls the three arguments together by a
 * factor of about 4 per step. When their relative spread is below 0.0015,
 * the fifth-order Taylor series of R_D about the mean A = (x + y + 3z)/5,
 *   A^-3/2 (1 - 3/14 E2 + 1/6 E3 + 9/88 E2^2 - 3/22 E4 - 9/52 E2 E3 + 3/26 E5)
 * with X = (A-x)/A, Y = (A-y)/A, Z = (A-z)/A and E2 = XY - 6Z^2,
 * E3 = (3XY - 8Z^2) Z, E4 = 3 (XY - Z^2) Z^2, E5 = X Y Z^3, is exact to
 * 0.0015^6 < 2e-17.
 * Arguments are assumed checked: x, y >= 0 (one may be 0), z > 0, finite.
 */
static double rd(double x, double y, double z)
{
  double sum = 0.0, fac = 1.0, A, X, Y, Z, E2, E3, E4, E5;
  int k;
  /* The spread shrinks by a factor of 4 or more per step, so fewer than 30
   * steps reach 0.0015 from any finite, checked arguments; the bound of 200
   * only guards the loop and is never reached (coverage: docs/validation.md). */
  for (k = 0; k < 200; ++k) {
    const double sx = sqrt(x), sy = sqrt(y), sz = sqrt(z);
    const double l = sx * (sy + sz) + sy * sz;
    double dev;
    A = (x + y + 3.0 * z) / 5.0;
    X = (A - x) / A;
    Y = (A - y) / A;
    Z = (A - z) / A;
    dev = fmax(fabs(X), fmax(fabs(Y), fabs(Z)));
    if (dev < 0.0015)
      break;
    sum += fac / (sz * (z + l));
    fac *= 0.25;
    x = 0.25 * (x + l);
    y = 0.25 * (y + l);
    z = 0.25 * (z + l);
  }
  E2 = X * Y - 6.0 * Z * Z;
  E3 = (3.0 * X * Y - 8.0 * Z * Z) * Z;
  E4 = 3.0 * (X * Y - Z * Z) * Z * Z;
  E5 = X * Y * Z * Z * Z;
  return 3.0 * sum +
         fac / (A * sqrt(A)) *
             (1.0 - 3.0 / 14.0 * E2 + E3 / 6.0 + 9.0 / 88.0 * E2 * E2 - 3.0 / 22.0 * E4 -
              9.0 / 52.0 * E2 * E3 + 3.0 / 26.0 * E5);
}

/* pfam_carlson_rd: the checked form of rd(). */
pfam_status pfam_carlson_rd(double x, double y, double z, double *out)
{
  double r;
  if (out == NULL)
    return PFAM_EINVAL;
  if (!isfinite(x) || !isfinite(y) || !isfinite(z))
    return PFAM_ENONFINITE;
  if (x < 0.0 || y < 0.0 || !(z > 0.0) || (x == 0.0 && y == 0.0))
    return PFAM_EDOM;
  r = rd(x, y, z);
  if (!isfinite(r) || !(r > 0.0))
    return PFAM_EDOM; /* overflow, or underflow of a positive value to 0 (fuzzing found it) */
  *out = r;
  return PFAM_OK;
}

/*
 * Rotational term about axis i, whose plane holds the semi-axes sj, sk with
 * coefficients cj, ck; ci is the coefficient of axis i (Lamb sec. 373):
 *   I = (V/5) (sj^2 - sk^2)^2 (ck - cj) / [2(sj^2 - sk^2) + (sj^2 + sk^2)(cj - ck)].
 * For a thin body one coefficient is close to 2 and the denominator is a
 * difference of nearly equal numbers. Replacing that coefficient by 2 minus
 * the other two (they sum to 2) gives a denominator of two small terms
 * instead:
 *   ck near 2:  -4 sk^2 + (sj^2 + sk^2)(2 cj + ci)
 *   cj near 2:   4 sj^2 - (sj^2 + sk^2)(2 ck + ci)
 * and ck - cj likewise: 2 - ci - 2 cj, or ci + 2 ck - 2 (sign flipped).
 */
static double rot(double V, double sj, double sk, double ci, double cj, double ck)
{
  const double sj2 = sj * sj, sk2 = sk * sk, d = (sj - sk) * (sj + sk);
  double num, den;
  if (sj == sk)
    return 0.0; /* axisymmetric about i: no fluid is moved */
  if (ck > 1.0) {
    num = 2.0 - ci - 2.0 * cj; /* ck - cj */
    den = -4.0 * sk2 + (sj2 + sk2) * (2.0 * cj + ci);
  } else if (cj > 1.0) {
    num = ci + 2.0 * ck - 2.0; /* ck - cj */
    den = 4.0 * sj2 - (sj2 + sk2) * (2.0 * ck + ci);
  } else {
    num = ck - cj;
    den = 2.0 * d + (sj2 + sk2) * (cj - ck);
  }
  return V / 5.0 * d * d * num / den;
}

/*
 * pfam_ellipsoid_matrix: Lamb sec. 373. m_i = c_i/(2 - c_i) V is written
 * c_i/(c_j + c_k) V, which is exact and has no cancellation when c_i is
 * close to 2 (a thin disk moving broadside).
 */
pfam_status pfam_ellipsoid_matrix(const double semi_axes[3], double rho, pfam_mat6 *A)
{
  pfam_mat6 M;
  double s[3], c[3], V, abc, d[6];
  int i;

  if (semi_axes == NULL || A == NULL)
    return PFAM_EINVAL;
  if (!pfami_all_finite(semi_axes, 3) || !isfinite(rho))
    return PFAM_ENONFINITE;
  for (i = 0; i < 3; ++i)
    if (!(semi_axes[i] > 0.0))
      return PFAM_EDOM;
  if (!(rho > 0.0))
    return PFAM_EDOM;
  for (i = 0; i < 3; ++i)
    s[i] = semi_axes[i];

  abc = s[0] * s[1] * s[2];
  V = 4.0 / 3.0 * PFAMI_PI * abc;
  /* alpha0 = (2/3) abc R_D(b^2, c^2, a^2): the owning axis in the third slot */
  c[0] = 2.0 / 3.0 * abc * rd(s[1] * s[1], s[2] * s[2], s[0] * s[0]);
  c[1] = 2.0 / 3.0 * abc * rd(s[2] * s[2], s[0] * s[0], s[1] * s[1]);
  c[2] = 2.0 / 3.0 * abc * rd(s[0] * s[0], s[1] * s[1], s[2] * s[2]);

  d[0] = c[0] / (c[1] + c[2]) * V;
  d[1] = c[1] / (c[2] + c[0]) * V;
  d[2] = c[2] / (c[0] + c[1]) * V;
  d[3] = rot(V, s[1], s[2], c[0], c[1], c[2]); /* I_x: (b, c, beta0, gamma0) */
  d[4] = rot(V, s[2], s[0], c[1], c[2], c[0]); /* I_y: (c, a, gamma0, alpha0) */
  d[5] = rot(V, s[0], s[1], c[2], c[0], c[1]); /* I_z: (a, b, alpha0, beta0) */

  memset(&M, 0, sizeof M);
  for (i = 0; i < 6; ++i) {
    const double v = rho * d[i];
    /* overflow, or underflow of a mass to zero; v < 0 cannot occur (every
     * term is a ratio of same-signed quantities) and is checked for safety */
    if (!isfinite(v) || v < 0.0 || (i < 3 && !(v > 0.0)))
      return PFAM_EDOM;
    M.m[i][i] = v;
  }
  *A = M;
  return PFAM_OK;
}
