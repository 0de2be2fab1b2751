/*
 * dynamics.c: momenta, Kirchhoff's nonlinear terms and the accelerations.
 *
 * Reference: Barrows (2002), Eqs. 26 and 58-69, corrected as in
 * docs/equations.md (signs of Eqs. 60-61, the order M_a D^T in Eq. 68), and
 * generalized to any symmetric 6x6 inertia and to a steady uniform wind
 * (docs/dynamics.md). Kirchhoff's equations: Lamb, Hydrodynamics, sec. 124.
 */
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
 * pfami_nonlinear: f = -w x p, g = -v x p - w x h with [p; h] = A [v; w]
 * (Kirchhoff; Eqs. 60-61 and 63-64 with the sign of 60-61 corrected). The
 * Munk moment is the part -v x (A11 v) of -v x p; PFAM_OMIT_MUNK removes it
 * by computing -v x (p - A11 v) instead of adding it back, which is exact.
 */
void pfami_nonlinear(const pfam_mat6 *A, const double v[3], const double w[3], unsigned flags,
                     double f[3], double g[3])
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

/* pfam_nonlinear: checked form of pfami_nonlinear. */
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
  pfami_nonlinear(A_o, v, w, flags, ff, gg);
  if (!pfami_all_finite(ff, 3) || !pfami_all_finite(gg, 3))
    return PFAM_EDOM;
  memcpy(f, ff, sizeof ff);
  memcpy(g, gg, sizeof gg);
  return PFAM_OK;
}

/*
 * pfam_accelerations: Eq. 69, generalized (docs/dynamics.md):
 *   (A_R + A_a) x' = F + nl(A_R; v, w) + nl(A_a; u, w) - A_a [w x wind; 0],
 * u = v - wind. The real momenta use the inertial v, the apparent momenta the
 * air-relative u; the last term is A_a times the body-frame rate of -wind,
 * d(wind)/dt = -w x wind, which enters because u' = v' + w x wind.
 */
pfam_status pfam_accelerations(const pfam_mat6 *A_real, const pfam_mat6 *A_app, const double v[3],
                               const double w[3], const double wind[3], const double f_ext[3],
                               const double g_ext[3], unsigned flags, double dv[3], double dw[3])
{
  double S[6][6], L[6][6], inv_d[6], rhs[6], u[3], c[3], fr[3], gr[3], fa[3], ga[3];
  int i, j;

  if (A_real == NULL || A_app == NULL || v == NULL || w == NULL || wind == NULL ||
      f_ext == NULL || g_ext == NULL || dv == NULL || dw == NULL)
    return PFAM_EINVAL;
  if (flags & ~PFAM_OMIT_MUNK)
    return PFAM_EINVAL;
  if (!pfami_mat6_finite(A_real) || !pfami_mat6_finite(A_app) || !pfami_all_finite(v, 3) ||
      !pfami_all_finite(w, 3) || !pfami_all_finite(wind, 3) || !pfami_all_finite(f_ext, 3) ||
      !pfami_all_finite(g_ext, 3))
    return PFAM_ENONFINITE;
  if (!pfami_symmetric(&A_real->m[0][0], 6, PFAM_SYMMETRY_RTOL) ||
      !pfami_symmetric(&A_app->m[0][0], 6, PFAM_SYMMETRY_RTOL))
    return PFAM_ENOTSPD;

  /* lower triangle of the symmetric part of the sum */
  for (i = 0; i < 6; ++i)
    for (j = 0; j <= i; ++j)
      S[i][j] = 0.5 * ((A_real->m[i][j] + A_real->m[j][i]) + (A_app->m[i][j] + A_app->m[j][i]));
  if (!pfami_all_finite(&S[0][0], 36))
    return PFAM_EDOM; /* the sum overflows */
  if (!pfami_chol6((const double(*)[6])S, L, inv_d))
    return PFAM_ENOTSPD;

  for (i = 0; i < 3; ++i)
    u[i] = v[i] - wind[i];
  pfami_nonlinear(A_real, v, w, 0u, fr, gr);
  pfami_nonlinear(A_app, u, w, flags, fa, ga);
  pfami_cross(w, wind, c);
  for (i = 0; i < 3; ++i) {
    rhs[i] = f_ext[i] + fr[i] + fa[i];
    rhs[3 + i] = g_ext[i] + gr[i] + ga[i];
  }
  for (i = 0; i < 6; ++i)
    rhs[i] -= A_app->m[i][0] * c[0] + A_app->m[i][1] * c[1] + A_app->m[i][2] * c[2];
  if (!pfami_all_finite(rhs, 6))
    return PFAM_EDOM;
  pfami_chol6_solve((const double(*)[6])L, inv_d, rhs, rhs);
  if (!pfami_all_finite(rhs, 6))
    return PFAM_EDOM;
  for (i = 0; i < 3; ++i) {
    dv[i] = rhs[i];
    dw[i] = rhs[3 + i];
  }
  return PFAM_OK;
}
