/*
 * matrix.c: the 6x6 apparent-mass matrix about any reference point.
 *
 * Reference: Barrows (2002), Eqs. 4, 16, 24-27, 29.
 */
#include "internal.h"

/* The refusal of inputs that the fast test in pfam_matrix found bad: the
 * first fault in the order of status.h, every finiteness test (the eight
 * terms, rho, o) before any domain test, so that a NaN density beats a
 * negative mass; then the masses (and the inertias that matter, above 1e-6
 * of the largest, as the panel module's rule) that underflow below the
 * normal range at rho, where they have lost their precision (a density of
 * 5e-324 gave a matrix of zeros). Kept out of the call's path. */
static pfam_status refuse(const pfam_terms *t, double rho, const double o[3], pfam_diag *d)
{
  const double v[12] = {t->m[0], t->m[1], t->m[2], t->I[0], t->I[1], t->I[2],
                        t->a_pc, t->a_rc, rho,     o[0],    o[1],    o[2]};
  const double Imax = fmax(t->I[0], fmax(t->I[1], t->I[2]));
  int k;

  if (!pfami_all_finite(v, 12)) {
    pfam_status s;
    if ((s = pfami_fail_nonfinite(d, "terms.m", t->m, 3)) != PFAM_OK ||
        (s = pfami_fail_nonfinite(d, "terms.I", t->I, 3)) != PFAM_OK ||
        (s = pfami_fail_nonfinite(d, "terms.a_pc", &t->a_pc, 1)) != PFAM_OK ||
        (s = pfami_fail_nonfinite(d, "terms.a_rc", &t->a_rc, 1)) != PFAM_OK ||
        (s = pfami_fail_nonfinite(d, "rho", &rho, 1)) != PFAM_OK)
      return s;
    return pfami_fail_nonfinite(d, "o", o, 3);
  }
  for (k = 0; k < 3; ++k) {
    if (!(t->m[k] > 0.0))
      return pfam_diag_fail(d, PFAM_EDOM, "terms.m", "terms.m[%d] = %g is not > 0", k, t->m[k]);
    if (t->I[k] < 0.0)
      return pfam_diag_fail(d, PFAM_EDOM, "terms.I", "terms.I[%d] = %g is negative", k, t->I[k]);
  }
  if (!(rho > 0.0))
    return pfam_diag_fail(d, PFAM_EDOM, "rho", "rho = %g is not > 0", rho);
  for (k = 0; k < 3; ++k)
    if (!(rho * t->m[k] >= DBL_MIN))
      return pfam_diag_fail(d, PFAM_EDOM, "rho",
                            "the apparent mass underflows: rho terms.m[%d] = %g x %g is below the "
                            "normal range of double precision",
                            k, rho, t->m[k]);
  /* what is left, since the fast test found a fault: an inertia */
  for (k = 0; k < 2; ++k)
    if (t->I[k] > 1e-6 * Imax && !(rho * t->I[k] >= DBL_MIN))
      break;
  return pfam_diag_fail(d, PFAM_EDOM, "rho",
                        "the apparent inertia underflows: rho terms.I[%d] = %g x %g is below the "
                        "normal range of double precision",
                        k, rho, t->I[k]);
}

/*
 * pfam_matrix: Eq. 27 with J_o of Eq. 25 (Q as in the Nomenclature).
 *
 * Written out, Eq. 27 is A_o = sum_k m_k g_k g_k^T + diag(0, 0, 0, I), where
 * g_k = [e_k; -(a_k^x)^T e_k] and a_k runs from O to the pitch centre for
 * k = 1 and to the roll centre for k = 2, 3: the momentum of Eq. 4,
 * p_k = m_k (v_o + omega x a_k)_k. Rows r_k below are e_k^T a_k^x, so
 * A_o[k][3 + j] = -m_k r_k[j] and J_o[i][j] = I_i delta_ij + sum_k m_k r_k[i] r_k[j].
 * This equals Eqs. 25, 27 entry for entry (docs/equations.md) and costs
 * about 60 flops; only the upper triangle is computed, then mirrored, so the
 * result is exactly symmetric.
 */
pfam_status pfam_matrix(const pfam_terms *t, double rho, const double o[3], pfam_mat6 *A_o,
                        pfam_diag *diag)
{
  pfam_mat6 A;
  double m[3], I[3], r[3][3], p3, a3;
  int i, j, k;

  if (t == NULL)
    return pfami_fail_null(diag, "terms");
  if (o == NULL)
    return pfami_fail_null(diag, "o");
  if (A_o == NULL)
    return pfami_fail_null(diag, "A_o");
  for (k = 0; k < 3; ++k) {
    m[k] = rho * t->m[k];
    I[k] = rho * t->I[k];
  }
  /* every input check at once, without a branch each (they were a third of
   * the call's cost that way); refuse() names the fault. NaN fails every
   * comparison. */
  {
    const double v[12] = {t->m[0], t->m[1], t->m[2], t->I[0], t->I[1], t->I[2],
                          t->a_pc, t->a_rc, rho,     o[0],    o[1],    o[2]};
    /* not fmax: a call to libm, where a NaN is refused anyway */
    const double I01 = t->I[0] > t->I[1] ? t->I[0] : t->I[1];
    const double Itol = 1e-6 * (I01 > t->I[2] ? I01 : t->I[2]);
    int ok = pfami_all_finite(v, 12) & (rho > 0.0);
    for (k = 0; k < 3; ++k)
      ok &= (t->m[k] > 0.0) & (t->I[k] >= 0.0) & (m[k] >= DBL_MIN) &
            ((t->I[k] <= Itol) | (I[k] >= DBL_MIN));
    if (!ok)
      return refuse(t, rho, o, diag);
  }
  /* a_po = (-o1, -o2, -a_pc - o3), a_ro = (-o1, -o2, -a_rc - o3): centres at
   * (0, 0, -a) with z down. Their x and y components coincide. */
  p3 = -t->a_pc - o[2];
  a3 = -t->a_rc - o[2];
  /* r_k = e_k^T a_k^x: row 0 of a_po^x, rows 1 and 2 of a_ro^x. */
  r[0][0] = 0.0;
  r[0][1] = -p3;
  r[0][2] = -o[1];
  r[1][0] = a3;
  r[1][1] = 0.0;
  r[1][2] = o[0];
  r[2][0] = o[1];
  r[2][1] = -o[0];
  r[2][2] = 0.0;

  /* an explicit loop, not memset: the compiler then drops the stores that
   * the loops below overwrite (memset of the whole matrix cost 20 ns) */
  for (i = 0; i < 6; ++i)
    for (j = 0; j < 6; ++j)
      A.m[i][j] = 0.0;
  for (k = 0; k < 3; ++k) {
    A.m[k][k] = m[k];
    for (j = 0; j < 3; ++j)
      A.m[k][3 + j] = 0.0 - m[k] * r[k][j]; /* 0 - x: no negative zeros */
  }
  for (i = 0; i < 3; ++i)
    for (j = i; j < 3; ++j) {
      double sum = (i == j) ? I[i] : 0.0;
      for (k = 0; k < 3; ++k)
        sum += m[k] * r[k][i] * r[k][j];
      A.m[3 + i][3 + j] = sum;
    }
  for (i = 0; i < 6; ++i)
    for (j = 0; j < i; ++j)
      A.m[i][j] = A.m[j][i];

  if (!pfami_mat6_finite(&A)) /* finite inputs whose product overflows */
    return pfami_fail_overflow(diag, "the matrix rho (terms) about o");
  *A_o = A;
  return PFAM_OK;
}
