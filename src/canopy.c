/*
 * canopy.c: the canopy description, its defaults and its domain check.
 *
 * Reference: Barrows (2002), text after Eq. 40 (k_A = 0.85, k_B = 1.0) and
 * Eq. 43 (h*).
 */
#include "internal.h"

/*
 * pfam_canopy_make: canopy with the constants used for Tables 1 and 2.
 * k_A = 0.85, k_B = 1.0 (text after Eq. 40), h* = Theta/4 (Eq. 43, right).
 */
pfam_canopy pfam_canopy_make(double span, double chord, double thickness, double arc_radius,
                             double arc_half_angle)
{
  pfam_canopy c;
  c.span = span;
  c.chord = chord;
  c.thickness = thickness;
  c.arc_radius = arc_radius;
  c.arc_half_angle = arc_half_angle;
  c.k_A = 0.85;
  c.k_B = 1.0;
  c.hstar = PFAM_HSTAR_QUARTER_THETA;
  return c;
}

static pfam_status fail(pfam_status s, const char *name, const char **field)
{
  if (field != NULL)
    *field = name;
  return s;
}

/*
 * pfam_canopy_check: domain of the parametric models (see canopy.h).
 * Checks run in the documented precedence: EINVAL, ENONFINITE, EDOM.
 * Theta <= pi/2 is the semicircle, the end of Fig. 6.
 */
pfam_status pfam_canopy_check(const pfam_canopy *c, const char **field)
{
  /* chars, not pointers: the table stays in read-only data */
  static const char names[7][16] = {"span",           "chord", "thickness", "arc_radius",
                                    "arc_half_angle", "k_A",   "k_B"};
  double v[7];
  int i;

  if (c == NULL)
    return fail(PFAM_EINVAL, "canopy", field);
  if (c->hstar != PFAM_HSTAR_QUARTER_THETA && c->hstar != PFAM_HSTAR_ARC)
    return fail(PFAM_EINVAL, "hstar", field);

  v[0] = c->span;
  v[1] = c->chord;
  v[2] = c->thickness;
  v[3] = c->arc_radius;
  v[4] = c->arc_half_angle;
  v[5] = c->k_A;
  v[6] = c->k_B;
  for (i = 0; i < 7; ++i)
    if (!isfinite(v[i]))
      return fail(PFAM_ENONFINITE, names[i], field);

  if (!(c->span > 0.0))
    return fail(PFAM_EDOM, "span", field);
  if (!(c->chord > 0.0))
    return fail(PFAM_EDOM, "chord", field);
  if (!(c->thickness > 0.0) || c->thickness > c->chord)
    return fail(PFAM_EDOM, "thickness", field);
  if (c->arc_radius < 0.0)
    return fail(PFAM_EDOM, "arc_radius", field);
  if (c->arc_half_angle < 0.0 || c->arc_half_angle > 0.5 * PFAMI_PI)
    return fail(PFAM_EDOM, "arc_half_angle", field);
  if (c->arc_half_angle > 0.0 && !(c->arc_radius > 0.0))
    return fail(PFAM_EDOM, "arc_radius", field);
  if (!(c->k_A > 0.0))
    return fail(PFAM_EDOM, "k_A", field);
  if (!(c->k_B > 0.0))
    return fail(PFAM_EDOM, "k_B", field);
  return PFAM_OK;
}
