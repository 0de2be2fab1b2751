/*
 * mass.c: pfam_mesh_air_matrix, the rigid-body inertia of the air (or of any
 * uniform material) filling a closed mesh.
 *
 * Reference: Barrows (2002), Eq. 59 (the real mass's matrix; the enclosed
 * air is part of the real mass, Nomenclature). The moments are the
 * divergence theorem over the triangles of the faces (the split of
 * pfami_face_triangles, as the checks use): the tetrahedron from a point P
 * over the triangle (p0, p1, p2), with D = p0 . (p1 x p2) relative to P, has
 *   volume D/6, int r dV = (D/24) s, s = p0 + p1 + p2,
 *   int r r^T dV = (D/120) (p0 p0^T + p1 p1^T + p2 p2^T + s s^T)
 * (Tonon, J. Math. Stat. 1 (2005), Eqs. 2-3), and the signed sum over a
 * closed, outward surface is the body's.
 */
#include "mesh_internal.h"

/* The volume and first moment (k = 1), or the second moments (k = 2), of
 * the unit-size copy's faces about P, each vertex taken as (v - c) 2^-e - P
 * (the same rounding as pfami_unit_copy, then P). */
static void moments(const pfam_mesh *m, const double c[3], int e, const double P[3], int k,
                    double *vol6, double first[3], double second[3][3])
{
  double V = 0.0, F[3] = {0.0, 0.0, 0.0}, S[3][3] = {{0.0}};
  size_t i;
  int t, a, j, l;
  for (i = 0; i < m->nf; ++i) {
    int32_t tri[2][3];
    const int nt = pfami_face_triangles(m, m->f[i], tri);
    for (t = 0; t < nt; ++t) {
      double p[3][3], s[3], cr[3], D;
      for (a = 0; a < 3; ++a)
        for (j = 0; j < 3; ++j)
          p[a][j] = ldexp(m->v[tri[t][a]][j] - c[j], -e) - P[j];
      pfami_cross(p[1], p[2], cr);
      D = p[0][0] * cr[0] + p[0][1] * cr[1] + p[0][2] * cr[2];
      for (j = 0; j < 3; ++j)
        s[j] = p[0][j] + p[1][j] + p[2][j];
      if (k == 1) {
        V += D;
        for (j = 0; j < 3; ++j)
          F[j] += D * s[j];
      } else {
        for (j = 0; j < 3; ++j)
          for (l = j; l < 3; ++l)
            S[j][l] +=
                D * (p[0][j] * p[0][l] + p[1][j] * p[1][l] + p[2][j] * p[2][l] + s[j] * s[l]);
      }
    }
  }
  if (k == 1) {
    *vol6 = V;
    for (j = 0; j < 3; ++j)
      first[j] = F[j] / 24.0;
  } else {
    for (j = 0; j < 3; ++j)
      for (l = 0; l < 3; ++l)
        second[j][l] = (l >= j ? S[j][l] : S[l][j]) / 120.0;
  }
}

/* x 2^p times rho, rounded once */
static double scaled(double rho, double x, int p)
{
  return pfami_xval(pfami_xmul(pfami_x(rho), pfami_x2(x, p)));
}

/* PFAM_EDOM for the mass (k = 3; x the unit-size volume) or the central
 * moment J_kk (x its unit-size value) that underflows at density rho, the
 * body scaled by 2^p: the density and the quantity at unit density named
 * apart, since their product may itself be 0 ("0 times 2^6" says nothing),
 * the power of two only where the quantity at unit density is out of range
 * too (a body of side 1e-100). */
static pfam_status underflow(pfam_diag *diag, int k, double rho, double x, int p)
{
  static const char *const what[4] = {"its moment of inertia Jxx about the centroid",
                                      "its moment of inertia Jyy about the centroid",
                                      "its moment of inertia Jzz about the centroid",
                                      "the body's mass"};
  const char *of = k == 3 ? " (its volume)" : "";
  const double unit = ldexp(x, p);
  if (isfinite(unit) && unit >= DBL_MIN)
    return pfam_diag_fail(diag, PFAM_EDOM, "",
                          "the matrix underflows: %s is the density %g times %.6g%s, below the "
                          "normal range of double precision",
                          what[k], rho, unit, of);
  return pfam_diag_fail(diag, PFAM_EDOM, "",
                        "the matrix underflows: %s is the density %g times %.6g x 2^%d%s, below "
                        "the normal range of double precision",
                        what[k], rho, x, p, of);
}

pfam_status pfam_mesh_air_matrix(const pfam_mesh *m, double rho, const double o[3], pfam_mat6 *A_o,
                                 pfam_diag *diag)
{
  pfam_mat6 A;
  pfam_status st;
  double c[3], vol6, V, F[3], G[3], S[3][3], J[3][3], r[3], o0[3], mass, jmax;
  size_t i;
  int e, j, l, under;

  if (m == NULL || o == NULL || A_o == NULL)
    return pfam_diag_fail(diag, PFAM_EINVAL,
                          m == NULL   ? "m"
                          : o == NULL ? "o"
                                      : "A_o",
                          "no %s",
                          m == NULL   ? "mesh"
                          : o == NULL ? "reference point"
                                      : "result");
  if (m->v == NULL || m->f == NULL)
    return pfam_diag_fail(diag, PFAM_EINVAL, "mesh", "the mesh has no %s array",
                          m->v == NULL ? "vertex" : "face");
  if (!pfami_all_finite(o, 3))
    return pfam_diag_fail(diag, PFAM_ENONFINITE, "o", "the reference point is NaN or infinite");
  if (!isfinite(rho))
    return pfam_diag_fail(diag, PFAM_ENONFINITE, "rho", "the density is NaN or infinite");
  for (i = 0; i < m->nv; ++i)
    if (!pfami_all_finite(m->v[i], 3))
      return pfam_diag_fail(diag, PFAM_ENONFINITE, "mesh",
                            "vertex %zu has a NaN or infinite coordinate",
                            i + (size_t)pfami_base(diag));
  if (!(rho > 0.0))
    return pfam_diag_fail(diag, PFAM_EDOM, "rho", "the density %.6g is not positive", rho);
  if ((st = pfam_mesh_check(m, diag)) != PFAM_OK)
    return st;
  for (j = 0; j < 3; ++j)
    o0[j] = o[j]; /* o may point into A_o */

  /* on the unit-size copy: the centroid from the moments about the box's
   * centre, then the second moments about the centroid itself, so that
   * neither where the body lies nor its units change a digit but for the
   * one rounding of each vertex's move */
  pfami_unit_frame(m, 0, c, &e);
  {
    const double zero[3] = {0.0, 0.0, 0.0};
    moments(m, c, e, zero, 1, &vol6, F, S);
  }
  V = vol6 / 6.0; /* > 0: pfam_mesh_check found every component outward */
  for (j = 0; j < 3; ++j)
    G[j] = F[j] / V;
  moments(m, c, e, G, 2, &vol6, F, S);
  /* J_G = tr(S) I - S, the diagonal as the other two squares */
  for (j = 0; j < 3; ++j)
    for (l = 0; l < 3; ++l)
      J[j][l] = j == l ? S[(j + 1) % 3][(j + 1) % 3] + S[(j + 2) % 3][(j + 2) % 3] : -S[j][l];

  /* back to the mesh's units, L = 2^e: mass rho V L^3, inertia rho J L^5,
   * G = c + G' L */
  jmax = fmax(J[0][0], fmax(J[1][1], J[2][2]));
  mass = scaled(rho, V, 3 * e);
  /* as pfam_panel_solve: the mass, and a central moment that matters (above
   * 1e-6 of the largest), must not underflow out of the normal range */
  under = !(mass >= DBL_MIN) ? 3 : -1;
  for (j = 0; j < 3 && under < 0; ++j)
    if (J[j][j] > 1e-6 * jmax && !(scaled(rho, J[j][j], 5 * e) >= DBL_MIN))
      under = j;
  if (under >= 0)
    return underflow(diag, under, rho, under == 3 ? V : J[under][under],
                     under == 3 ? 3 * e : 5 * e);
  for (j = 0; j < 3; ++j) {
    r[j] = (c[j] - o0[j]) + pfami_xval(pfami_x2(G[j], e));
    for (l = 0; l < 3; ++l)
      J[j][l] = scaled(rho, J[j][l], 5 * e);
  }
  pfami_rigid_form(mass, r, (const double(*)[3])J, &A); /* Eq. 59's form */
  if (!pfami_mat6_finite(&A))
    return pfam_diag_fail(diag, PFAM_EDOM, "",
                          "the matrix overflows: the body's mass is %.6g times 2^%d, %.6g from "
                          "the reference point",
                          rho * V, 3 * e, fmax(fabs(r[0]), fmax(fabs(r[1]), fabs(r[2]))));
  *A_o = A;
  return PFAM_OK;
}
