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
/* The first NULL of the pointers args[0, n), named names[i], as
 * PFAM_EINVAL; called when one of them is NULL. (The names are arrays of chars,
 * not pointers, so that the tables stay in read-only data.) */
static pfam_status null_arg(pfam_diag *d, const void *const *args, const char (*names)[8], int n)
{
  int i = 0;
  while (i < n - 1 && args[i] != NULL) /* one of them is NULL: the last, if none before */
    ++i;
  return pfami_fail_null(d, names[i]);
}

/* A matrix and two vectors, all finite; else PFAM_ENONFINITE naming the first bad one. */
static pfam_status nonfinite3(pfam_diag *d, const pfam_mat6 *A_o, const double v[3],
                              const double w[3])
{
  pfam_status s = pfami_fail_nonfinite6(d, "A_o", A_o);
  if (s == PFAM_OK && (s = pfami_fail_nonfinite(d, "v", v, 3)) == PFAM_OK)
    s = pfami_fail_nonfinite(d, "w", w, 3);
  return s;
}

pfam_status pfam_momentum(const pfam_mat6 *A_o, const double v[3], const double w[3], double p[3],
                          double h[3], pfam_diag *diag)
{
  double y[6];
  int i;
  if (A_o == NULL || v == NULL || w == NULL || p == NULL || h == NULL) {
    static const char names[5][8] = {"A_o", "v", "w", "p", "h"};
    const void *const args[5] = {A_o, v, w, p, h};
    return null_arg(diag, args, names, 5);
  }
  if (!pfami_mat6_finite(A_o) || !pfami_all_finite(v, 3) || !pfami_all_finite(w, 3))
    return nonfinite3(diag, A_o, v, w);
  mul6(A_o, v, w, y);
  if (!pfami_all_finite(y, 6))
    return pfami_fail_overflow(diag, "the momentum A_o [v; w]");
  for (i = 0; i < 3; ++i) {
    p[i] = y[i];
    h[i] = y[3 + i];
  }
  return PFAM_OK;
}

/* pfam_nonlinear: checked form of nonlinear(). */
/* PFAM_EINVAL for flags with a bit that is not PFAM_OMIT_MUNK */
static pfam_status bad_flags(pfam_diag *d, unsigned flags)
{
  return pfam_diag_fail(d, PFAM_EINVAL, "flags",
                        "flags = %u has bits other than PFAM_OMIT_MUNK (%u)", flags,
                        (unsigned)PFAM_OMIT_MUNK);
}

pfam_status pfam_nonlinear(const pfam_mat6 *A_o, const double v[3], const double w[3],
                           unsigned flags, double f[3], double g[3], pfam_diag *diag)
{
  double ff[3], gg[3];
  if (A_o == NULL || v == NULL || w == NULL || f == NULL || g == NULL) {
    static const char names[5][8] = {"A_o", "v", "w", "f", "g"};
    const void *const args[5] = {A_o, v, w, f, g};
    return null_arg(diag, args, names, 5);
  }
  if (flags & ~PFAM_OMIT_MUNK)
    return bad_flags(diag, flags);
  if (!pfami_mat6_finite(A_o) || !pfami_all_finite(v, 3) || !pfami_all_finite(w, 3))
    return nonfinite3(diag, A_o, v, w);
  nonlinear(A_o, v, w, flags, ff, gg);
  if (!pfami_all_finite(ff, 3) || !pfami_all_finite(gg, 3))
    return pfami_fail_overflow(diag, "the Kirchhoff terms -w x p and -v x p - w x h");
  memcpy(f, ff, sizeof ff);
  memcpy(g, gg, sizeof gg);
  return PFAM_OK;
}

/* The inputs of pfam_accelerations, for its failure paths */
typedef struct acc_in {
  const pfam_mat6 *A_real, *A_app;
  const double *v, *w, *wind, *f_ext, *g_ext;
} acc_in;

/* On a failure path: a non-finite input, if there is one, is the cause;
 * else the failure s, which the caller has reported in d already. */
static pfam_status failed(pfam_status s, const acc_in *in, pfam_diag *d)
{
  static const char names[5][8] = {"v", "w", "wind", "f_ext", "g_ext"};
  const double *const vec[5] = {in->v, in->w, in->wind, in->f_ext, in->g_ext};
  pfam_status t;
  int k;
  if ((t = pfami_fail_nonfinite6(d, "A_real", in->A_real)) != PFAM_OK ||
      (t = pfami_fail_nonfinite6(d, "A_app", in->A_app)) != PFAM_OK)
    return t;
  for (k = 0; k < 5; ++k)
    if ((t = pfami_fail_nonfinite(d, names[k], vec[k], 3)) != PFAM_OK)
      return t;
  return s;
}

/* An overflow of finite inputs, after failed() */
static pfam_status overflow(const acc_in *in, pfam_diag *d)
{
  (void)pfami_fail_overflow(d, "the accelerations (or the summed inertia A_real + A_app)");
  return failed(PFAM_EDOM, in, d);
}

/* On a path that would report PFAM_ENOTSPD: an overflow of the summed
 * diagonal or of the right-hand side comes first in the order of status.h
 * (PFAM_EDOM), and a non-finite input before both. Only failure paths pay
 * for these scans. */
static pfam_status not_spd(const double S[6][6], const double rhs[6], const acc_in *in,
                           pfam_diag *d)
{
  const double dg[6] = {S[0][0], S[1][1], S[2][2], S[3][3], S[4][4], S[5][5]};
  if (!pfami_all_finite(dg, 6) || !pfami_all_finite(rhs, 6))
    return overflow(in, d);
  if (!pfami_symmetric(&in->A_real->m[0][0], 6, PFAM_SYMMETRY_RTOL))
    (void)pfami_fail_asymmetric(d, "A_real", &in->A_real->m[0][0], 6, PFAM_SYMMETRY_RTOL);
  else if (!pfami_symmetric(&in->A_app->m[0][0], 6, PFAM_SYMMETRY_RTOL))
    (void)pfami_fail_asymmetric(d, "A_app", &in->A_app->m[0][0], 6, PFAM_SYMMETRY_RTOL);
  else
    (void)pfam_diag_fail(d, PFAM_ENOTSPD, "",
                         "the summed inertia A_real + A_app is not positive definite (its "
                         "Cholesky factorization meets a pivot that is not positive)");
  return failed(PFAM_ENOTSPD, in, d);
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
                               const double g_ext[3], unsigned flags, double dv[3], double dw[3],
                               pfam_diag *diag)
{
  double S[6][6], rhs[6], x[6], c[3];
  int i, j;

  if (A_real == NULL || A_app == NULL || v == NULL || w == NULL || wind == NULL || f_ext == NULL ||
      g_ext == NULL || dv == NULL || dw == NULL) {
    static const char names[9][8] = {"A_real", "A_app", "v",  "w", "wind",
                                     "f_ext",  "g_ext", "dv", "dw"};
    const void *const args[9] = {A_real, A_app, v, w, wind, f_ext, g_ext, dv, dw};
    return null_arg(diag, args, names, 9);
  }
  if (flags & ~PFAM_OMIT_MUNK)
    return bad_flags(diag, flags);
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
      !pfami_symmetric(&A_app->m[0][0], 6, PFAM_SYMMETRY_RTOL)) {
    const acc_in in = {A_real, A_app, v, w, wind, f_ext, g_ext};
    return not_spd((const double(*)[6])S, rhs, &in, diag);
  }
  /* The sum of finite inputs can overflow only near DBL_MAX. On the diagonal
   * that is EDOM; off the diagonal it makes |S_ij| > sqrt(S_ii S_jj), which
   * the factorization reports as not positive definite, truly. */
  for (i = 0; i < 6; ++i)
    if (!isfinite(S[i][i])) {
      const acc_in in = {A_real, A_app, v, w, wind, f_ext, g_ext};
      return overflow(&in, diag);
    }
  if (!pfami_chol6_solve((const double(*)[6])S, rhs, x)) {
    const acc_in in = {A_real, A_app, v, w, wind, f_ext, g_ext};
    return not_spd((const double(*)[6])S, rhs, &in, diag);
  }
  if (!pfami_all_finite(x, 6)) { /* a non-finite vector input, or overflow */
    const acc_in in = {A_real, A_app, v, w, wind, f_ext, g_ext};
    return overflow(&in, diag);
  }
  for (i = 0; i < 3; ++i) {
    dv[i] = x[i];
    dw[i] = x[3 + i];
  }
  return PFAM_OK;
}
