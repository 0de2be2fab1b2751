/*
 * corrected.c: Barrows' arched-wing terms (Eqs. 43-55) times correction
 * factors fitted to the panel method over the design-space map.
 *
 * The factors are polynomials in x = (AR - 4)/2, y = (t/c - 0.165)/0.085
 * and z = (Theta / 60 deg)^2. Their coefficients are in corrected_table.h,
 * which src/core/corrected_fit.py writes from the panel results of
 * docs/sweep/grid.csv; docs/accuracy.md describes the fit.
 */
#include "internal.h"

#include "corrected_table.h"

/* a bound is met within this relative slack (terms.h) */
#define BOX_SLACK 1e-9

/* The refusal of a canopy outside the box: the quantity that is out (what,
 * x), the member it names (field), and the box. x is written in full, so
 * that a ratio just past a bound does not print as the bound. */
static pfam_status outside(pfam_diag *d, const char *field, const char *what, double x)
{
  const double deg = 180.0 / PFAMI_PI;
  if (field[0] == 'a') /* the half-angle, in radians and degrees */
    return pfam_diag_fail(d, PFAM_EDOM, field,
                          "Theta = %g rad (%.12g deg) is outside the corrected model's fitted "
                          "box, b/c in [%g, %g], t/c in [%g, %g] and Theta in [0, %.12g deg]",
                          x, x * deg, PFAM_CORRECTED_AR_MIN, PFAM_CORRECTED_AR_MAX,
                          PFAM_CORRECTED_TC_MIN, PFAM_CORRECTED_TC_MAX,
                          PFAM_CORRECTED_THETA_MAX * deg);
  return pfam_diag_fail(d, PFAM_EDOM, field,
                        "%s = %g is outside the corrected model's fitted box, b/c in [%g, %g], "
                        "t/c in [%g, %g] and Theta in [0, %.12g deg]",
                        what, x, PFAM_CORRECTED_AR_MIN, PFAM_CORRECTED_AR_MAX,
                        PFAM_CORRECTED_TC_MIN, PFAM_CORRECTED_TC_MAX,
                        PFAM_CORRECTED_THETA_MAX * deg);
}

/*
 * The canopy's check, then the box. AR = b/c and t/c are formed as ratios
 * of checked, positive lengths; a ratio that overflows or underflows is
 * outside the box.
 */
static pfam_status corrected_check(const pfam_canopy *c, pfam_diag *d, double *ar, double *tc,
                                   double *sin_th)
{
  const pfam_status s = pfami_canopy_check(c, d, sin_th); /* it names the member */
  if (s != PFAM_OK)
    return s;
  *ar = c->span / c->chord;
  *tc = c->thickness / c->chord;
  if (!(*ar >= PFAM_CORRECTED_AR_MIN * (1.0 - BOX_SLACK) &&
        *ar <= PFAM_CORRECTED_AR_MAX * (1.0 + BOX_SLACK)))
    return outside(d, "span", "b/c", *ar);
  if (!(*tc >= PFAM_CORRECTED_TC_MIN * (1.0 - BOX_SLACK) &&
        *tc <= PFAM_CORRECTED_TC_MAX * (1.0 + BOX_SLACK)))
    return outside(d, "thickness", "t/c", *tc);
  if (!(c->arc_half_angle <= PFAM_CORRECTED_THETA_MAX * (1.0 + BOX_SLACK)))
    return outside(d, "arc_half_angle", "Theta", c->arc_half_angle);
  return PFAM_OK;
}

/* pfam_corrected_check: see terms.h. */
pfam_status pfam_corrected_check(const pfam_canopy *c, pfam_diag *diag)
{
  double ar, tc, sin_th;
  return corrected_check(c, diag, &ar, &tc, &sin_th);
}

/* (1 - sin(2 th)/(2 th))/2 = (th - sin th cos th)/(2 th), the mean of
 * sin^2 over the arc [-th, th], from sin th (th <= 60 deg, so cos th > 0);
 * by its series below 0.1 rad, where the difference cancels (the next
 * term, 2 th^10 / 155925, is below 1e-12 of the sum there) */
static double mean_sin2(double th, double sin_th)
{
  const double t2 = th * th;
  if (th < 0.1)
    return t2 * (1.0 / 3.0 - t2 * (1.0 / 15.0 - t2 * (2.0 / 315.0 - t2 / 2835.0)));
  return (th - sin_th * sqrt(1.0 - sin_th * sin_th)) / (2.0 * th);
}

/*
 * pfam_corrected_terms: see terms.h. B = Eqs. 43-55; the factors are
 * q . C0 + w q . C1 + k q . C2 (corrected_table.h), with
 * - w = 1 - B.a_rc/B.a_pc = I_f11 / (R^2 m_f22 + I_f11) (Eq. 50), the share
 *   of the flat wing's roll inertia in the arched wing's side mass (Eq. 52):
 *   it carries the change from the flat wing's side mass to the arch's;
 * - k = s(Theta) c^4 / (b^2 t^2), s the mean of sin^2 over the arc: the
 *   inclined sections' chordwise rotation in yaw, whose inertia goes as
 *   c^4 b s(Theta), against the t^2 b^3 of Eq. 55.
 * z, w and k vanish with Theta, so the flat wing gets q(x, y, 0) . C0
 * and its centres stay at R. The factors are straight-line code, so that
 * their 24 short sums run side by side.
 */
pfam_status pfam_corrected_terms(const pfam_canopy *c, pfam_terms *out, pfam_diag *diag)
{
  double ar, tc, sin_th, q[20], f[8], x, y, z, w, k;
  pfam_canopy b;
  pfam_terms t, r;
  pfam_status s;
  int i;

  if (out == NULL)
    return pfami_fail_null(diag, "out");
  s = corrected_check(c, diag, &ar, &tc, &sin_th);
  if (s != PFAM_OK)
    return s;
  b = *c; /* the structure the factors were fitted to */
  b.k_A = 0.85;
  b.k_B = 1.0;
  b.hstar = PFAM_HSTAR_QUARTER_THETA;
  s = pfami_arched_terms(&b, sin_th, &t, diag);
  if (s != PFAM_OK)
    return s; /* an overflow */

  x = 0.5 * (ar - 4.0);
  y = (tc - 0.165) / 0.085;
  z = c->arc_half_angle / PFAM_CORRECTED_THETA_MAX;
  z *= z;
  w = c->arc_half_angle > 0.0 ? 1.0 - t.a_rc / t.a_pc : 0.0; /* a flat wing may have R = 0 */
  k = mean_sin2(c->arc_half_angle, sin_th) / (ar * ar * tc * tc);
  /* the monomials in graded order (corrected_table.h) */
  q[0] = 1.0;
  q[1] = x;
  q[2] = y;
  q[3] = z;
  q[4] = x * x;
  q[5] = x * y;
  q[6] = x * z;
  q[7] = y * y;
  q[8] = y * z;
  q[9] = z * z;
  q[10] = q[4] * x;
  q[11] = q[4] * y;
  q[12] = q[4] * z;
  q[13] = x * q[7];
  q[14] = q[5] * z;
  q[15] = x * q[9];
  q[16] = q[7] * y;
  q[17] = q[7] * z;
  q[18] = y * q[9];
  q[19] = q[9] * z;
  corr_factors(q, z, w, k, f);
  for (i = 0; i < 3; ++i) {
    r.m[i] = t.m[i] * f[i];
    r.I[i] = t.I[i] * f[3 + i];
  }
  /* R f[6] -> 0 as Theta -> 0 at a fixed span: z, w and k go as Theta^2
   * and R as 1/Theta */
  r.a_pc = t.a_pc + c->arc_radius * f[6];
  r.a_rc = r.a_pc * (1.0 - w * f[7]);
  if (!pfami_terms_finite(&r))
    return pfami_fail_overflow(diag, pfami_bad_term(&r));
  *out = r;
  return PFAM_OK;
}
