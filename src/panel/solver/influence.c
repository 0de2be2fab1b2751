/*
 * influence.c: exact source and doublet integrals over a flat polygon.
 *
 * References: J. L. Hess and A. M. O. Smith, "Calculation of potential flow
 * about arbitrary bodies", Prog. Aerospace Sci. 8, 1967; J. N. Newman,
 * "Distributions of sources and normal dipoles over a quadrilateral panel",
 * J. Eng. Math. 20, 1986. The edge-by-edge form below is written out in
 * docs/panel.md ("Integrals").
 */
#include "solver_internal.h"

/*
 * pfami_panel_influence: for a field point x, with d = (x - c).n its height
 * over the panel's plane and rho = x - d n its projection, each edge from
 * a = v[k] to b = v[k+1] contributes, with P0 = (a - rho).u (the distance of
 * rho from the edge's line, positive inside), l- = (a - rho).t,
 * l+ = (b - rho).t, R- = |a - x|, R+ = |b - x| and R0^2 = P0^2 + d^2:
 *   F    = ln((R+ + l+)/(R- + l-))   [= ln((R- - l-)/(R+ - l+)); that form
 *                                     when both l are negative, and
 *                                     R- + l- = R0^2/(R- - l-) when only
 *                                     l- is, for accuracy near the edge]
 * and then
 *   int dS/R = sum P0 F - d Omega,   solid angle = Omega,
 * where Omega, the solid angle the panel subtends at x (Hess and Smith's
 * sum of arctangents, sign(d) sum beta), is summed over the triangles
 * (v0, v_k, v_k+1) by the formula of A. van Oosterom and J. Strackee, "The
 * solid angle of a plane triangle", IEEE Trans. Biomed. Eng. 30, 1983:
 *   tan(Omega/2) = A.(B x C) / (|A||B||C| + (A.B)|C| + (A.C)|B| + (B.C)|A|),
 * A, B, C the vertices less x: one atan2 per triangle instead of two
 * arctangents per edge, and the vertex distances |A| computed once for the
 * two edges that meet there. An edge whose line passes through x (R0 = 0)
 * contributes no F term: P0 F -> 0 in the limit.
 */
void pfami_panel_influence(const pfami_panel *p, const double x[3], double *S, double *D)
{
  const double d =
      (x[0] - p->c[0]) * p->n[0] + (x[1] - p->c[1]) * p->n[1] + (x[2] - p->c[2]) * p->n[2];
  double A[4][3], R[4], sum_pf = 0.0, omega = 0.0;
  int k;
  for (k = 0; k < p->nv; ++k) {
    A[k][0] = p->v[k][0] - x[0];
    A[k][1] = p->v[k][1] - x[1];
    A[k][2] = p->v[k][2] - x[2];
    R[k] = sqrt(A[k][0] * A[k][0] + A[k][1] * A[k][1] + A[k][2] * A[k][2]);
  }
  for (k = 0; k < p->nv; ++k) {
    const int k1 = k + 1 < p->nv ? k + 1 : 0;
    const double *t = p->t[k], *u = p->u[k];
    /* a - rho = (a - x) + d n, and n is orthogonal to t and u */
    const double P0 = A[k][0] * u[0] + A[k][1] * u[1] + A[k][2] * u[2];
    const double lm = A[k][0] * t[0] + A[k][1] * t[1] + A[k][2] * t[2];
    const double lp = A[k1][0] * t[0] + A[k1][1] * t[1] + A[k1][2] * t[2];
    const double R02 = P0 * P0 + d * d, Rm = R[k], Rp = R[k1];
    double F;
    if (!(R02 > 1e-30 * (lm * lm + lp * lp)))
      continue;
    if (lm < 0.0 && lp < 0.0)
      F = log((Rm - lm) / (Rp - lp));
    else if (lm < 0.0) /* R- + l- = R0^2 / (R- - l-), without cancellation */
      F = log((Rp + lp) * (Rm - lm) / R02);
    else
      F = log((Rp + lp) / (Rm + lm));
    sum_pf += P0 * F;
  }
  for (k = 1; k + 1 < p->nv; ++k) {
    const double *a = A[0], *b = A[k], *c = A[k + 1];
    const double bc[3] = {b[1] * c[2] - b[2] * c[1], b[2] * c[0] - b[0] * c[2],
                          b[0] * c[1] - b[1] * c[0]};
    const double num = a[0] * bc[0] + a[1] * bc[1] + a[2] * bc[2];
    const double ab = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    const double ac = a[0] * c[0] + a[1] * c[1] + a[2] * c[2];
    const double bcd = b[0] * c[0] + b[1] * c[1] + b[2] * c[2];
    const double den = R[0] * R[k] * R[k + 1] + ab * R[k + 1] + ac * R[k] + bcd * R[0];
    omega -= 2.0 * atan2(num, den); /* positive on the side of n */
  }
  /* the panel's own plane: no solid angle (and no -0 from atan2's sign) */
  if (d == 0.0)
    omega = 0.0;
  *S = sum_pf - d * omega;
  *D = omega;
}
