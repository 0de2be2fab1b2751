/*
 * dynamics.c: momenta, Kirchhoff's nonlinear terms and the accelerations.
 *
 * Reference: Barrows (2002), Eqs. 26 and 58-69, corrected as in
 * docs/equations.md (signs of Eqs. 60-61, the order M_a D^T in Eq. 68), and
 * generalized to any symmetric 6x6 inertia and to a steady uniform wind
 * (docs/dynamics.md). Kirchhoff's equations: Lamb, Hydrodynamics, sec. 124.
 */
#include "cholesky.h"
#include "internal.h"

/* y = A x for the 6-vector x = [v; w] */
static void mul6(const pfam_mat6 *A, const double v[3], const double w[3], double y[6])
{
  int i;
  for (i = 0; i < 6; ++i) {
    const double *a = A->m[i];
    y[i] = a[0] * v[0] + a[1] * v[1] + a[2] * v[2] + a[3] * w[0] + a[4] * w[1] + a[5] * w[2];
  }
}

/*
 * nonlinear: f = -w x p, g = -v x p - w x h with [p; h] = A [v; w]
 * (Kirchhoff; Eqs. 60-61 and 63-64 with the sign of 60-61 corrected). The
 * Munk moment is the part -v x (A11 v) of -v x p; PFAM_OMIT_MUNK removes it
 * by computing -v x (p - A11 v) instead of adding it back, which is exact.
 */
static inline void nonlinear(const pfam_mat6 *A, const double v[3], const double w[3],
                             unsigned flags, double f[3], double g[3])
{
  double ph[6], p[3], h[3], vp[3], wh[3], wp[3];
  int i;
  mul6(A, v, w, ph);
  for (i = 0; i < 3; ++i) {
    p[i] = ph[i];
    h[i] = ph[3 + i];
  }
  pfami_cross(w, p, wp);
  pfami_cross(w, h, wh);
  if (flags & PFAM_OMIT_MUNK) {
    double q[3]; /* p - A11 v = A12 w */
    for (i = 0; i < 3; ++i)
      q[i] = A->m[i][3] * w[0] + A->m[i][4] * w[1] + A->m[i][5] * w[2];
    pfami_cross(v, q, vp);
  } else {
    pfami_cross(v, p, vp);
  }
  for (i = 0; i < 3; ++i) {
    f[i] = -wp[i];
    g[i] = -vp[i] - wh[i];
  }
}

/* pfam_momentum: Eq. 26. */
pfam_status pfam_momentum(const pfam_mat6 *A_o, const double v[3], const double w[3], double p[3],
                          double h[3])
{
  double y[6];
  int i;
  if (A_o == NULL || v == NULL || w == NULL || p == NULL || h == NULL)
    return PFAM_EINVAL;
  if (!pfami_mat6_finite(A_o) || !pfami_all_finite(v, 3) || !pfami_all_finite(w, 3))
    return PFAM_ENONFINITE;
  mul6(A_o, v, w, y);
  if (!pfami_all_finite(y, 6))
    return PFAM_EDOM;
  for (i = 0; i < 3; ++i) {
    p[i] = y[i];
    h[i] = y[3 + i];
  }
  return PFAM_OK;
}

/* pfam_nonlinear: checked form of nonlinear(). */
pfam_status pfam_nonlinear(const pfam_mat6 *A_o, const double v[3], const double w[3],
                           unsigned flags, double f[3], double g[3])
{
  double ff[3], gg[3];
  if (A_o == NULL || v == NULL || w == NULL || f == NULL || g == NULL)
    return PFAM_EINVAL;
  if (flags & ~PFAM_OMIT_MUNK)
    return PFAM_EINVAL;
  if (!pfami_mat6_finite(A_o) || !pfami_all_finite(v, 3) || !pfami_all_finite(w, 3))
    return PFAM_ENONFINITE;
  nonlinear(A_o, v, w, flags, ff, gg);
  if (!pfami_all_finite(ff, 3) || !pfami_all_finite(gg, 3))
    return PFAM_EDOM;
  memcpy(f, ff, sizeof ff);
  memcpy(g, gg, sizeof gg);
  return PFAM_OK;
}

/* On a failure path: a non-finite input, if there is one, is the cause. */
static pfam_status failed(pfam_status s, const pfam_mat6 *A_real, const pfam_mat6 *A_app,
                          const double v[3], const double w[3], const double wind[3],
                          const double f_ext[3], const double g_ext[3])
{
  if (!pfami_mat6_finite(A_real) || !pfami_mat6_finite(A_app) || !pfami_all_finite(v, 3) ||
      !pfami_all_finite(w, 3) || !pfami_all_finite(wind, 3) || !pfami_all_finite(f_ext, 3) ||
      !pfami_all_finite(g_ext, 3))
    return PFAM_ENONFINITE;
  return s;
}

/* On a path that would report PFAM_ENOTSPD: an overflow of the summed
 * diagonal or of the right-hand side comes first in the order of status.h
 * (PFAM_EDOM), and a non-finite input before both. Only failure paths pay
 * for these scans. */
static pfam_status not_spd(const double S[6][6], const double rhs[6], const pfam_mat6 *A_real,
                           const pfam_mat6 *A_app, const double v[3], const double w[3],
                           const double wind[3], const double f_ext[3], const double g_ext[3])
{
  const double diag[6] = {S[0][0], S[1][1], S[2][2], S[3][3], S[4][4], S[5][5]};
  const pfam_status s =
      pfami_all_finite(diag, 6) && pfami_all_finite(rhs, 6) ? PFAM_ENOTSPD : PFAM_EDOM;
  return failed(s, A_real, A_app, v, w, wind, f_ext, g_ext);
}

/*
 * pfam_accelerations: Eq. 69, generalized (docs/dynamics.md):
 *   (A_R + A_a) x' = F + nl(A_R; v, w) + nl(A_a; u, w) - A_a [w x wind; 0],
 * u = v - wind. The real momenta use the inertial v, the apparent momenta the
 * air-relative u; the last term is A_a times the body-frame rate of -wind,
 * d(wind)/dt = -w x wind, which enters because u' = v' + w x wind.
 *
 * Non-finite inputs are not scanned for up front (87 values; a tenth of the
 * cost): each one is certain to end on a failure path, where failed() names
 * it. Every matrix entry enters the lower triangle of S, which the
 * factorization reads whole, so a NaN or Inf there fails a pivot test (or the
 * symmetry or diagonal test). Every vector input reaches the right-hand side,
 * by addition or through products in the Kirchhoff terms (0 * Inf is NaN),
 * and so the final finiteness test.
 *
 * Precedence (status.h): the right-hand side is formed before any test of
 * symmetry or definiteness, and every path to PFAM_ENOTSPD goes through
 * not_spd(), which reports an overflow of the right-hand side or of the
 * summed diagonal as PFAM_EDOM instead.
 */
pfam_status pfam_accelerations(const pfam_mat6 *A_real, const pfam_mat6 *A_app, const double v[3],
                               const double w[3], const double wind[3], const double f_ext[3],
                               const double g_ext[3], unsigned flags, double dv[3], double dw[3])
{
  double S[6][6], rhs[6], x[6], c[3];
  int i, j;

  if (A_real == NULL || A_app == NULL || v == NULL || w == NULL || wind == NULL ||
      f_ext == NULL || g_ext == NULL || dv == NULL || dw == NULL)
    return PFAM_EINVAL;
  if (flags & ~PFAM_OMIT_MUNK)
    return PFAM_EINVAL;
  /* the lower triangle of the symmetric part of the sum */
  for (i = 0; i < 6; ++i) {
    S[i][i] = A_real->m[i][i] + A_app->m[i][i];
    for (j = 0; j < i; ++j)
      S[i][j] = 0.5 * ((A_real->m[i][j] + A_real->m[j][i]) + (A_app->m[i][j] + A_app->m[j][i]));
  }
  /* The right-hand side first: it does not depend on the factorization, so
   * the processor can overlap it with the factorization's serial pivot chain. */
  {
    double u[3], fr[3], gr[3], fa[3], ga[3];
    for (i = 0; i < 3; ++i)
      u[i] = v[i] - wind[i];
    nonlinear(A_real, v, w, 0U, fr, gr);
    nonlinear(A_app, u, w, flags, fa, ga);
    for (i = 0; i < 3; ++i) {
      rhs[i] = f_ext[i] + fr[i] + fa[i];
      rhs[3 + i] = g_ext[i] + gr[i] + ga[i];
    }
  }
  pfami_cross(w, wind, c); /* the body-frame rate of the earth-fixed wind is -c */
  for (i = 0; i < 6; ++i)
    rhs[i] -= A_app->m[i][0] * c[0] + A_app->m[i][1] * c[1] + A_app->m[i][2] * c[2];
  if (!pfami_symmetric(&A_real->m[0][0], 6, PFAM_SYMMETRY_RTOL) ||
      !pfami_symmetric(&A_app->m[0][0], 6, PFAM_SYMMETRY_RTOL))
    return not_spd((const double(*)[6])S, rhs, A_real, A_app, v, w, wind, f_ext, g_ext);
  /* The sum of finite inputs can overflow only near DBL_MAX. On the diagonal
   * that is EDOM; off the diagonal it makes |S_ij| > sqrt(S_ii S_jj), which
   * the factorization reports as not positive definite, truly. */
  for (i = 0; i < 6; ++i)
    if (!isfinite(S[i][i]))
      return failed(PFAM_EDOM, A_real, A_app, v, w, wind, f_ext, g_ext);
  if (!pfami_chol6_solve((const double(*)[6])S, rhs, x))
    return not_spd((const double(*)[6])S, rhs, A_real, A_app, v, w, wind, f_ext, g_ext);
  if (!pfami_all_finite(x, 6)) /* a non-finite vector input, or overflow */
    return failed(PFAM_EDOM, A_real, A_app, v, w, wind, f_ext, g_ext);
  for (i = 0; i < 3; ++i) {
    dv[i] = x[i];
    dw[i] = x[3 + i];
  }
  return PFAM_OK;
}
