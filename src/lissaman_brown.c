/*
 * lissaman_brown.c: the earlier ellipsoid-based model, for comparison.
 *
 * Reference: P. B. S. Lissaman and G. J. Brown, "Apparent Mass Effects on
 * Parafoil Dynamics", AIAA 93-1236, 1993, as summarised by Barrows (2002),
 * Eqs. 34-39 and 51, 55 and the text around them. The formulas, per unit
 * density, with a* = h* (Eq. 43), t* = t/c and AR = b/c:
 *   m11 = 0.666 (1 + 8/3 a*^2) t^2 b
 *   m22 = 0.267 [1 + 2 (a* / t*)^2 AR^2 (1 - t*^2)] t^2 c
 *   m33 = 0.785 sqrt(1 + 2 a*^2 (1 - t*^2)) AR/(1+AR) b c^2
 *   I11 = 0.055 AR/(1+AR) b^3 c^2
 *   I22 = 0.0308 AR/(1+AR) [1 + (pi/6)(1+AR) AR a*^2 t*^2] c^4 b
 *   I33 = 0.0555 (1 + 8 a*^2) t^2 b^3
 */
#include "internal.h"

/*
 * pfam_lissaman_brown_terms: the table above. The model has a single
 * centre; it is put at the arc centroid, a_pc = a_rc = R sin(Theta)/Theta
 * (Eq. 44), and at height R for Theta = 0 (as pfam_flat_terms).
 * (a* / t*)^2 AR^2 is evaluated as (a* b / t)^2, the same number.
 */
pfam_status pfam_lissaman_brown_terms(const pfam_canopy *c, pfam_terms *out)
{
  pfam_terms r;
  pfam_status s;
  double th, as, ts, AR, f, b, ch, t, centre;

  if (out == NULL)
    return PFAM_EINVAL;
  s = pfam_canopy_check(c, NULL);
  if (s != PFAM_OK)
    return s;
  b = c->span;
  ch = c->chord;
  t = c->thickness;
  th = c->arc_half_angle;
  if (th == 0.0) {
    as = 0.0;
    centre = c->arc_radius;
  } else {
    pfami_arch(c, &as, &centre); /* Eqs. 43, 44 */
  }
  ts = t / ch;
  AR = b / ch;
  f = b / (b + ch); /* AR/(1+AR) */

  r.m[0] = 0.666 * (1.0 + (8.0 / 3.0) * as * as) * t * t * b;
  r.m[1] = 0.267 * (1.0 + 2.0 * (as * b / t) * (as * b / t) * (1.0 - ts * ts)) * t * t * ch;
  r.m[2] = 0.785 * sqrt(1.0 + 2.0 * as * as * (1.0 - ts * ts)) * f * b * ch * ch;
  r.I[0] = 0.055 * f * b * b * b * ch * ch;
  r.I[1] = 0.0308 * f * (1.0 + (PFAMI_PI / 6.0) * (1.0 + AR) * AR * as * as * ts * ts) * ch * ch *
           ch * ch * b;
  r.I[2] = 0.0555 * (1.0 + 8.0 * as * as) * t * t * b * b * b;
  r.a_pc = centre;
  r.a_rc = centre;
  if (!pfami_terms_finite(&r))
    return PFAM_EDOM;
  *out = r;
  return PFAM_OK;
}
