/*
 * influence.c: exact source and doublet integrals over a flat polygon.
 *
 * References: J. L. Hess and A. M. O. Smith, "Calculation of potential flow
 * about arbitrary bodies", Prog. Aerospace Sci. 8, 1967; J. N. Newman,
 * "Distributions of sources and normal dipoles over a quadrilateral panel",
 * J. Eng. Math. 20, 1986. The edge-by-edge form below is written out in
 * docs/panel.md ("Integrals").
 */
#include "panel_internal.h"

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
 *   beta = atan(P0 l+ / (R0^2 + |d| R+)) - atan(P0 l- / (R0^2 + |d| R-))
 * and then
 *   int dS/R = sum P0 F - |d| sum beta,   solid angle = sign(d) sum beta.
 * An edge whose line passes through x (R0 = 0) contributes nothing: both of
 * its terms vanish in the limit (P0 F -> 0 and beta = 0).
 */
void pfami_panel_influence(const pfami_panel *p, const double x[3], double *S, double *D)
{
  const double d = (x[0] - p->c[0]) * p->n[0] + (x[1] - p->c[1]) * p->n[1] +
                   (x[2] - p->c[2]) * p->n[2];
  const double ad = fabs(d);
  const double rho[3] = {x[0] - d * p->n[0], x[1] - d * p->n[1], x[2] - d * p->n[2]};
  double sum_pf = 0.0, sum_b = 0.0;
  int k;
  for (k = 0; k < p->nv; ++k) {
    const double *a = p->v[k], *b = p->v[k + 1 < p->nv ? k + 1 : 0];
    const double *t = p->t[k], *u = p->u[k];
    const double ar[3] = {a[0] - rho[0], a[1] - rho[1], a[2] - rho[2]};
    const double br[3] = {b[0] - rho[0], b[1] - rho[1], b[2] - rho[2]};
    const double P0 = ar[0] * u[0] + ar[1] * u[1] + ar[2] * u[2];
    const double lm = ar[0] * t[0] + ar[1] * t[1] + ar[2] * t[2];
    const double lp = br[0] * t[0] + br[1] * t[1] + br[2] * t[2];
    const double R02 = P0 * P0 + d * d;
    const double Rm = sqrt(lm * lm + R02), Rp = sqrt(lp * lp + R02);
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
    sum_b += atan(P0 * lp / (R02 + ad * Rp)) - atan(P0 * lm / (R02 + ad * Rm));
  }
  *S = sum_pf - ad * sum_b;
  *D = d > 0.0 ? sum_b : d < 0.0 ? -sum_b : 0.0;
}
