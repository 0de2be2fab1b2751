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
  return 3.0 * sum + fac / (A * sqrt(A)) *
                         (1.0 - 3.0 / 14.0 * E2 + E3 / 6.0 + 9.0 / 88.0 * E2 * E2 -
                          3.0 / 22.0 * E4 - 9.0 / 52.0 * E2 * E3 + 3.0 / 26.0 * E5);
}

/* pfam_carlson_rd: the checked form of rd(). */
pfam_status pfami_carlson_rd(double x, double y, double z, double *out)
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

static pfami_xd xsub(pfami_xd a, pfami_xd b)
{
  b.m = -b.m;
  return pfami_xadd(a, b);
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
 * Extended-exponent arithmetic (internal.h): (sj^2 - sk^2)^2 and V are far
 * out of range for axis ratios of 1e-300 while I is not. sj, sk are the
 * semi-axes as given, and bit for bit the double formula where that stays in
 * range.
 */
static pfami_xd rot(pfami_xd V, double sj, double sk, pfami_xd ci, pfami_xd cj, pfami_xd ck)
{
  const pfami_xd xj = pfami_x(sj), xk = pfami_x(sk), two = pfami_x(2.0);
  const pfami_xd sj2 = pfami_xmul(xj, xj), sk2 = pfami_xmul(xk, xk);
  const pfami_xd d = pfami_xmul(xsub(xj, xk), pfami_xadd(xj, xk)), sum2 = pfami_xadd(sj2, sk2);
  pfami_xd num, den, two_cj = cj, two_ck = ck;
  if (sj == sk)
    return pfami_x(0.0); /* axisymmetric about i: no fluid is moved */
  two_cj.e += 1;
  two_ck.e += 1;
  if (pfami_xval(ck) > 1.0) {
    num = xsub(xsub(two, ci), two_cj); /* ck - cj */
    den = pfami_xadd(pfami_x2(-sk2.m, sk2.e + 2), pfami_xmul(sum2, pfami_xadd(two_cj, ci)));
  } else if (pfami_xval(cj) > 1.0) {
    num = xsub(pfami_xadd(ci, two_ck), two); /* ck - cj */
    den = xsub(pfami_x2(sj2.m, sj2.e + 2), pfami_xmul(sum2, pfami_xadd(two_ck, ci)));
  } else {
    num = xsub(ck, cj);
    den = pfami_xadd(pfami_x2(d.m, d.e + 1), pfami_xmul(sum2, xsub(cj, ck)));
  }
  return pfami_xdiv(pfami_xmul(pfami_xmul(pfami_xmul(pfami_xdiv(V, pfami_x(5.0)), d), d), num),
                    den);
}

/*
 * pfam_ellipsoid_matrix: Lamb sec. 373. m_i = c_i/(2 - c_i) V is written
 * c_i/(c_j + c_k) V, which is exact and has no cancellation when c_i is
 * close to 2 (a thin disk moving broadside).
 *
 * Range. The coefficients c_i = (2/3) abc R_D(...) are dimensionless, so the
 * semi-axes are first scaled, exactly, by a power of two 2^j. With D the
 * spread of the binary exponents of the largest and smallest semi-axes, the
 * largest is put at 2^p, p = max(0, D - 500): then every square lies in
 * [2^-1002, 2^681] and every value of R_D in [2^-1021, 2^841], all normal
 * numbers, for D up to 840 (axis ratios down to about 1e-253). Squares of the
 * given semi-axes would underflow from ratios of 1e-154 on (1, 1, 1e-160
 * gave m33 5.6e-6 off). For a larger D with the middle semi-axis within 2^760
 * of the largest (a disk), the scale is set by the largest and the middle,
 * and the smallest square, in the first two arguments of R_D, changes R_D by
 * a relative O(smallest/middle) < 2^-80 only, whether it underflows or not;
 * the smallest axis's own coefficient is 2 minus the other two (no
 * cancellation: it is the largest of the three). A middle semi-axis below
 * 2^-760 of the largest is refused (PFAM_EDOM): for such a needle no density
 * gives a nonzero m11 and a finite I22 together (m11 ~ rho b^2 c^2/a and
 * I22 ~ rho a^3 b c, to factors below 2^12, cannot both be in range below a
 * ratio of about 2^-753). Everything after the coefficients is in
 * extended-exponent arithmetic (internal.h), and rho multiplies before the
 * one rounding to double, so a result is refused only when it does overflow
 * or a mass underflows to zero.
 */
pfam_status pfam_ellipsoid_matrix(const double semi_axes[3], double rho, pfam_mat6 *A,
                                  pfam_diag *diag)
{
  pfam_mat6 M;
  double s[3], sig[3];
  pfami_xd c[3], V, d[6], two_thirds = pfami_x(2.0 / 3.0);
  int e[3], i, imax = 0, imin = 0, imid, j, spread;

  if (semi_axes == NULL)
    return pfami_fail_null(diag, "semi_axes");
  if (A == NULL)
    return pfami_fail_null(diag, "A");
  if (!pfami_all_finite(semi_axes, 3))
    return pfami_fail_nonfinite(diag, "semi_axes", semi_axes, 3);
  if (!isfinite(rho))
    return pfami_fail_nonfinite(diag, "rho", &rho, 1);
  for (i = 0; i < 3; ++i)
    if (!(semi_axes[i] > 0.0))
      return pfam_diag_fail(diag, PFAM_EDOM, "semi_axes", "semi_axes[%d] = %g is not > 0", i,
                            semi_axes[i]);
  if (!(rho > 0.0))
    return pfam_diag_fail(diag, PFAM_EDOM, "rho", "rho = %g is not > 0", rho);
  for (i = 0; i < 3; ++i) {
    s[i] = semi_axes[i];
    (void)frexp(s[i], &e[i]);
  }
  for (i = 1; i < 3; ++i) {
    if (e[i] > e[imax])
      imax = i;
    if (e[i] < e[imin])
      imin = i;
  }
  imid = imax == imin ? (imax + 1) % 3 : 3 - imax - imin;
  spread = e[imax] - e[imin];
  if (spread > 840) {
    spread = e[imax] - e[imid];
    if (spread > 760)
      return pfam_diag_fail(diag, PFAM_EDOM, "semi_axes",
                            "semi_axes %g, %g and %g are too far apart in size (more than 2^760 "
                            "between the two largest) for double precision",
                            semi_axes[0], semi_axes[1], semi_axes[2]);
  }
  j = (spread > 500 ? spread - 500 : 0) - e[imax];
  for (i = 0; i < 3; ++i)
    sig[i] = pfami_scale2(s[i], j);

  /* alpha0 = (2/3) abc R_D(b^2, c^2, a^2): the owning axis in the third slot */
  {
    const pfami_xd abc =
        pfami_xmul(pfami_xmul(pfami_x2(s[0], j), pfami_x2(s[1], j)), pfami_x2(s[2], j));
    for (i = 0; i < 3; ++i) {
      const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
      c[i] = pfami_xmul(pfami_xmul(two_thirds, abc),
                        pfami_x(rd(sig[i1] * sig[i1], sig[i2] * sig[i2], sig[i] * sig[i])));
    }
    if (e[imax] - e[imin] > 840) /* the smallest square is negligible */
      c[imin] = xsub(xsub(pfami_x(2.0), c[(imin + 1) % 3]), c[(imin + 2) % 3]);
  }
  V = pfami_xmul(pfami_x(4.0 / 3.0 * PFAMI_PI),
                 pfami_xmul(pfami_xmul(pfami_x(s[0]), pfami_x(s[1])), pfami_x(s[2])));

  for (i = 0; i < 3; ++i)
    d[i] = pfami_xmul(pfami_xdiv(c[i], pfami_xadd(c[(i + 1) % 3], c[(i + 2) % 3])), V);
  d[3] = rot(V, s[1], s[2], c[0], c[1], c[2]); /* I_x: (b, c, beta0, gamma0) */
  d[4] = rot(V, s[2], s[0], c[1], c[2], c[0]); /* I_y: (c, a, gamma0, alpha0) */
  d[5] = rot(V, s[0], s[1], c[2], c[0], c[1]); /* I_z: (a, b, alpha0, beta0) */

  memset(&M, 0, sizeof M);
  for (i = 0; i < 6; ++i) {
    const double v = pfami_xval(pfami_xmul(pfami_x(rho), d[i]));
    /* overflow, or underflow of a mass to zero; v < 0 cannot occur (every
     * term is a ratio of same-signed quantities) and is checked for safety */
    if (!isfinite(v) || v < 0.0 || (i < 3 && !(v > 0.0)))
      return pfam_diag_fail(diag, PFAM_EDOM, "",
                            "the matrix overflows or a mass underflows to 0 in double precision "
                            "(A[%d][%d] = %g)",
                            i, i, v);
    M.m[i][i] = v;
  }
  *A = M;
  return PFAM_OK;
}
