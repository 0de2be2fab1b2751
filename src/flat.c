/*
 * flat.c: apparent-mass terms of a wing without spanwise camber.
 *
 * Reference: Barrows (2002), Eqs. 34-39 (after Lissaman and Brown, 1993),
 * with k_A and k_B from the canopy (Eqs. 34, 35, 40).
 */
#include "internal.h"

/*
 * pfami_flat_terms: Eqs. 34-39 for a canopy already checked.
 * AR/(1+AR) is evaluated as b/(b+c), which is the same number without the
 * intermediate AR.
 */
void pfami_flat_terms(const pfam_canopy *c, pfam_terms *out)
{
  const double b = c->span, ch = c->chord, t = c->thickness;
  const double f = b / (b + ch); /* AR/(1+AR) */
  const double S = b * ch;       /* planform area */

  out->m[0] = c->k_A * PFAMI_PI * (t * t * b / 4.0);  /* Eq. 34 */
  out->m[1] = c->k_B * PFAMI_PI * (t * t * ch / 4.0); /* Eq. 35 */
  out->m[2] = f * PFAMI_PI * (ch * ch * b / 4.0);     /* Eq. 36 */
  out->I[0] = 0.055 * f * b * S * S;                  /* Eq. 37 */
  out->I[1] = 0.0308 * f * ch * ch * ch * S;          /* Eq. 38 */
  out->I[2] = 0.055 * b * b * b * t * t;              /* Eq. 39 */
  /* One centre, the centroid, at height R (issue contract; R = 0 allowed). */
  out->a_pc = c->arc_radius;
  out->a_rc = c->arc_radius;
}

/*
 * pfam_flat_terms: public, checked form of Eqs. 34-39.
 */
pfam_status pfam_flat_terms(const pfam_canopy *c, pfam_terms *out)
{
  pfam_terms r;
  pfam_status s;

  if (out == NULL)
    return PFAM_EINVAL;
  s = pfam_canopy_check(c, NULL);
  if (s != PFAM_OK)
    return s;
  pfami_flat_terms(c, &r);
  if (!pfami_terms_finite(&r))
    return PFAM_EDOM; /* overflow of b^3 t^2 or b S^2 */
  *out = r;
  return PFAM_OK;
}
