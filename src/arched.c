/*
 * arched.c: apparent-mass terms of a wing with circular-arc spanwise camber.
 *
 * Reference: Barrows (2002), Eqs. 43-55.
 */
#include "internal.h"

/*
 * pfam_arched_terms: Eqs. 43-55 (see terms.h for the list).
 *
 * Eq. 53 is evaluated as I11 = R^2 m_f22 I_f11 / (R^2 m_f22 + I_f11):
 * substituting Eq. 50 (and a_pr = a_pc - a_rc = a_pc I_f11/(R^2 m_f22 +
 * I_f11)) into (a_pr/a_pc)^2 R^2 m_f22 + (a_rc/a_pc)^2 I_f11 gives exactly
 * this product-over-sum form, with no subtraction (docs/equations.md).
 */
pfam_status pfam_arched_terms(const pfam_canopy *c, pfam_terms *out)
{
  pfam_terms f, r;
  pfam_status s;
  double th, R, hs, apc, r2m, den;

  if (out == NULL)
    return PFAM_EINVAL;
  s = pfam_canopy_check(c, NULL);
  if (s != PFAM_OK)
    return s;

  pfami_flat_terms(c, &f);
  th = c->arc_half_angle;
  if (th == 0.0) { /* a flat wing, exactly */
    if (!pfami_terms_finite(&f))
      return PFAM_EDOM;
    *out = f;
    return PFAM_OK;
  }
  R = c->arc_radius;
  pfami_arch(c, &hs, &apc); /* Eqs. 43, 44: the arc's centroid is the pitch centre */
  r2m = R * R * f.m[1];  /* J_c11 = R^2 m_f22, Eq. 45 */
  den = r2m + f.I[0];

  r.a_pc = apc;
  r.a_rc = apc * (r2m / den); /* Eq. 50 */
  r.m[0] = c->k_A * (1.0 + (8.0 / 3.0) * hs * hs) * PFAMI_PI *
           (c->thickness * c->thickness * c->span / 4.0); /* Eq. 51 */
  r.m[1] = den / (apc * apc);                             /* Eq. 52 */
  r.m[2] = f.m[2];                                        /* Eq. 36 unchanged */
  r.I[0] = r2m * (f.I[0] / den);                          /* Eq. 53 */
  r.I[1] = f.I[1];                                        /* Eq. 54 */
  r.I[2] = 0.055 * (1.0 + 8.0 * hs * hs) * c->span * c->span * c->span * c->thickness *
           c->thickness; /* Eq. 55 */
  if (!pfami_terms_finite(&r))
    return PFAM_EDOM; /* overflow, or underflow to 0/0 */
  *out = r;
  return PFAM_OK;
}
