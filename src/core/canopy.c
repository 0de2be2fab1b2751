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

/*
 * pfami_canopy_check: domain of the parametric models (see canopy.h).
 * Checks run in the documented precedence: EINVAL, ENONFINITE, EDOM.
 * Theta <= pi/2 is the semicircle, the end of Fig. 6. *sin_th is set to
 * sin(Theta) for Theta > 0 (0 otherwise), for the models to reuse.
 */
pfam_status pfami_canopy_check(const pfam_canopy *c, const char **field, double *sin_th)
{
  /* chars, not pointers: the table stays in read-only data */
  static const char names[7][16] = {"span",           "chord", "thickness", "arc_radius",
                                    "arc_half_angle", "k_A",   "k_B"};
  double v[7];
  int i;

  if (c == NULL)
    return pfami_fail_field(PFAM_EINVAL, "canopy", field);
  if (c->hstar != PFAM_HSTAR_QUARTER_THETA && c->hstar != PFAM_HSTAR_ARC)
    return pfami_fail_field(PFAM_EINVAL, "hstar", field);

  v[0] = c->span;
  v[1] = c->chord;
  v[2] = c->thickness;
  v[3] = c->arc_radius;
  v[4] = c->arc_half_angle;
  v[5] = c->k_A;
  v[6] = c->k_B;
  for (i = 0; i < 7; ++i)
    if (!isfinite(v[i]))
      return pfami_fail_field(PFAM_ENONFINITE, names[i], field);

  if (!(c->span > 0.0))
    return pfami_fail_field(PFAM_EDOM, "span", field);
  if (!(c->chord > 0.0))
    return pfami_fail_field(PFAM_EDOM, "chord", field);
  if (!(c->thickness > 0.0) || c->thickness > c->chord)
    return pfami_fail_field(PFAM_EDOM, "thickness", field);
  if (c->arc_radius < 0.0)
    return pfami_fail_field(PFAM_EDOM, "arc_radius", field);
  if (c->arc_half_angle < 0.0 || c->arc_half_angle > 0.5 * PFAMI_PI)
    return pfami_fail_field(PFAM_EDOM, "arc_half_angle", field);
  if (c->arc_half_angle > 0.0 && !(c->arc_radius > 0.0))
    return pfami_fail_field(PFAM_EDOM, "arc_radius", field);
  if (!(c->k_A > 0.0))
    return pfami_fail_field(PFAM_EDOM, "k_A", field);
  if (!(c->k_B > 0.0))
    return pfami_fail_field(PFAM_EDOM, "k_B", field);
  /* the span of an arched wing is that of its arc and tip caps,
   * b = 2 R sin(Theta) + t, within 5% of b. h = R sin(Theta) is at most R,
   * but 2h + t may overflow for a span within 5% of it (b = 0.99 DBL_MAX,
   * R = 0.51 DBL_MAX, Theta = pi/2): beyond 2^1000 all three are halved,
   * which is exact there (a subnormal t or h, which halving rounds, is far
   * below 5% of such a b). */
  *sin_th = 0.0;
  if (c->arc_half_angle > 0.0) {
    double b = c->span, t = c->thickness, h;
    *sin_th = sin(c->arc_half_angle);
    h = c->arc_radius * *sin_th;
    if (b > 0x1p1000) {
      b *= 0.5;
      t *= 0.5;
      h *= 0.5;
    }
    if (!(fabs(b - (2.0 * h + t)) <= PFAM_SPAN_RTOL * b))
      return pfami_fail_field(PFAM_EDOM, "span", field);
  }
  return PFAM_OK;
}

/* pfam_canopy_check: pfami_canopy_check, for callers. */
pfam_status pfam_canopy_check(const pfam_canopy *c, const char **field)
{
  double sin_th;
  return pfami_canopy_check(c, field, &sin_th);
}

/* pfam_canopy_from_span_angle: b = 2 R sin(Theta) + t solved for R. */
pfam_status pfam_canopy_from_span_angle(double span, double chord, double thickness,
                                        double arc_half_angle, pfam_canopy *out)
{
  pfam_canopy c;
  pfam_status s;
  double sin_th;
  if (out == NULL)
    return PFAM_EINVAL;
  if (!isfinite(span) || !isfinite(chord) || !isfinite(thickness) || !isfinite(arc_half_angle))
    return PFAM_ENONFINITE;
  if (!(arc_half_angle > 0.0 && arc_half_angle <= 0.5 * PFAMI_PI) || !(span > thickness))
    return PFAM_EDOM;
  /* one rounding after b - t: halving b and t first would round twice for
   * subnormal lengths (b, c, t = 3, 1, 1 units of 2^-1074 at Theta = pi/6
   * gave R = 4 units, not 2, and a canopy the check refuses); 2 sin(Theta)
   * is exact, and b - t overflows only for t < 0 (an infinite R, refused
   * below as EDOM, the status the check gives such a t) */
  c = pfam_canopy_make(span, chord, thickness, (span - thickness) / (2.0 * sin(arc_half_angle)),
                       arc_half_angle);
  if (!isfinite(c.arc_radius))
    return PFAM_EDOM; /* an angle so small that the radius overflows */
  if ((s = pfami_canopy_check(&c, NULL, &sin_th)) != PFAM_OK)
    return s;
  *out = c;
  return PFAM_OK;
}

/* pfam_canopy_from_span_radius: b = 2 R sin(Theta) + t solved for Theta. */
pfam_status pfam_canopy_from_span_radius(double span, double chord, double thickness,
                                         double arc_radius, pfam_canopy *out)
{
  pfam_canopy c;
  pfam_status s;
  double q, sin_th;
  if (out == NULL)
    return PFAM_EINVAL;
  if (!isfinite(span) || !isfinite(chord) || !isfinite(thickness) || !isfinite(arc_radius))
    return PFAM_ENONFINITE;
  if (!(arc_radius > 0.0) || !(span > thickness))
    return PFAM_EDOM;
  /* (b - t)/(2R), rounded once, as in pfam_canopy_from_span_angle: 2R
   * cannot overflow up to R = 2^1000, and beyond it (b - t)/2 is exact
   * unless b - t < 2^-1021, when q underflows to 0 anyway */
  q = arc_radius <= 0x1p1000 ? (span - thickness) / (2.0 * arc_radius)
                             : 0.5 * (span - thickness) / arc_radius;
  if (!(q <= 1.0))
    return PFAM_EDOM; /* more than the semicircle */
  c = pfam_canopy_make(span, chord, thickness, arc_radius, asin(q));
  if (!(c.arc_half_angle > 0.0))
    return PFAM_EDOM; /* a half-angle that underflows: R beyond the span's reach */
  if ((s = pfami_canopy_check(&c, NULL, &sin_th)) != PFAM_OK)
    return s;
  *out = c;
  return PFAM_OK;
}
