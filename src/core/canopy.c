/*
 * canopy.c: the canopy description, its defaults and its domain check.
 *
 * Reference: Barrows (2002), text after Eq. 40 (k_A = 0.85, k_B = 1.0) and
 * Eq. 43 (h*).
 */
#include "internal.h"

/* A canopy with the constants used for Tables 1 and 2: k_A = 0.85,
 * k_B = 1.0 (text after Eq. 40), h* = Theta/4 (Eq. 43, right); unchecked. */
static pfam_canopy paper_canopy(double span, double chord, double thickness, double arc_radius,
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
pfam_status pfami_canopy_check(const pfam_canopy *c, pfam_diag *d, double *sin_th)
{
  /* chars, not pointers: the table stays in read-only data */
  static const char names[7][16] = {"span",           "chord", "thickness", "arc_radius",
                                    "arc_half_angle", "k_A",   "k_B"};
  double v[7];
  int i;

  if (c == NULL)
    return pfam_diag_fail(d, PFAM_EINVAL, "canopy", "the canopy is NULL");
  if (c->hstar != PFAM_HSTAR_QUARTER_THETA && c->hstar != PFAM_HSTAR_ARC)
    return pfam_diag_fail(d, PFAM_EINVAL, "hstar",
                          "hstar = %d is not PFAM_HSTAR_QUARTER_THETA (0) or PFAM_HSTAR_ARC (1)",
                          (int)c->hstar);

  v[0] = c->span;
  v[1] = c->chord;
  v[2] = c->thickness;
  v[3] = c->arc_radius;
  v[4] = c->arc_half_angle;
  v[5] = c->k_A;
  v[6] = c->k_B;
  for (i = 0; i < 7; ++i)
    if (!isfinite(v[i]))
      return pfam_diag_fail(d, PFAM_ENONFINITE, names[i], "%s = %g", names[i], v[i]);

  if (!(c->span > 0.0))
    return pfam_diag_fail(d, PFAM_EDOM, "span", "span = %g is not > 0", c->span);
  if (!(c->chord > 0.0))
    return pfam_diag_fail(d, PFAM_EDOM, "chord", "chord = %g is not > 0", c->chord);
  if (!(c->thickness > 0.0))
    return pfam_diag_fail(d, PFAM_EDOM, "thickness", "thickness = %g is not > 0", c->thickness);
  if (c->thickness > c->chord)
    return pfam_diag_fail(d, PFAM_EDOM, "thickness", "thickness = %g is more than the chord, %g",
                          c->thickness, c->chord);
  if (c->arc_radius < 0.0)
    return pfam_diag_fail(d, PFAM_EDOM, "arc_radius", "arc_radius = %g is not %s", c->arc_radius,
                          c->arc_half_angle == 0.0 ? ">= 0 for a flat wing" : "> 0");
  if (c->arc_half_angle < 0.0 || c->arc_half_angle > 0.5 * PFAMI_PI)
    return pfam_diag_fail(d, PFAM_EDOM, "arc_half_angle", "arc_half_angle = %g is not in [0, pi/2]",
                          c->arc_half_angle);
  if (c->arc_half_angle > 0.0 && !(c->arc_radius > 0.0))
    return pfam_diag_fail(d, PFAM_EDOM, "arc_radius", "arc_radius = %g is not > 0", c->arc_radius);
  if (!(c->k_A > 0.0))
    return pfam_diag_fail(d, PFAM_EDOM, "k_A", "k_A = %g is not > 0", c->k_A);
  if (!(c->k_B > 0.0))
    return pfam_diag_fail(d, PFAM_EDOM, "k_B", "k_B = %g is not > 0", c->k_B);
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
    if (!(fabs(b - (2.0 * h + t)) <= PFAM_SPAN_RTOL * b)) {
      const double arc = 2.0 * c->arc_radius * *sin_th + c->thickness;
      if (isfinite(arc))
        return pfam_diag_fail(d, PFAM_EDOM, "span",
                              "b = %g does not fit 2 R sin(Theta) + t = %.4g within %g%%", c->span,
                              arc, 100.0 * PFAM_SPAN_RTOL);
      return pfam_diag_fail(d, PFAM_EDOM, "span",
                            "b = %g does not fit 2 R sin(Theta) + t within %g%%", c->span,
                            100.0 * PFAM_SPAN_RTOL);
    }
  }
  return PFAM_OK;
}

/* pfam_canopy_check: pfami_canopy_check, for callers. */
pfam_status pfam_canopy_check(const pfam_canopy *c, pfam_diag *diag)
{
  double sin_th;
  return pfami_canopy_check(c, diag, &sin_th);
}

/* pfam_canopy_make: the paper's constants, and the canopy checked. */
pfam_status pfam_canopy_make(double span, double chord, double thickness, double arc_radius,
                             double arc_half_angle, pfam_canopy *out, pfam_diag *diag)
{
  pfam_canopy c;
  pfam_status s;
  double sin_th;
  if (out == NULL)
    return pfam_diag_fail(diag, PFAM_EINVAL, "out", "the output canopy is NULL");
  c = paper_canopy(span, chord, thickness, arc_radius, arc_half_angle);
  if ((s = pfami_canopy_check(&c, diag, &sin_th)) != PFAM_OK)
    return s;
  *out = c;
  return PFAM_OK;
}

/* PFAM_ENONFINITE naming the first of the four inputs that is not finite
 * (x is the fourth, x_name its name), or PFAM_OK. */
static pfam_status nonfinite(double span, double chord, double thickness, double x,
                             const char *x_name, pfam_diag *d)
{
  static const char names[3][16] = {"span", "chord", "thickness"};
  const double v[4] = {span, chord, thickness, x};
  int i;
  for (i = 0; i < 4; ++i)
    if (!isfinite(v[i]))
      return pfam_diag_fail(d, PFAM_ENONFINITE, i < 3 ? names[i] : x_name, "%s = %g",
                            i < 3 ? names[i] : x_name, v[i]);
  return PFAM_OK;
}

/* b > t, which both constructors need before the arc */
static pfam_status span_over_thickness(double span, double thickness, pfam_diag *d)
{
  if (span > thickness)
    return PFAM_OK;
  return pfam_diag_fail(d, PFAM_EDOM, "span", "b = %g is not more than the thickness, %g", span,
                        thickness);
}

/* pfam_canopy_from_span_angle: b = 2 R sin(Theta) + t solved for R. */
pfam_status pfam_canopy_from_span_angle(double span, double chord, double thickness,
                                        double arc_half_angle, pfam_canopy *out, pfam_diag *diag)
{
  pfam_canopy c;
  pfam_status s;
  double sin_th;
  if (out == NULL)
    return pfam_diag_fail(diag, PFAM_EINVAL, "out", "the output canopy is NULL");
  if ((s = nonfinite(span, chord, thickness, arc_half_angle, "arc_half_angle", diag)) != PFAM_OK)
    return s;
  if (!(arc_half_angle > 0.0 && arc_half_angle <= 0.5 * PFAMI_PI))
    return pfam_diag_fail(diag, PFAM_EDOM, "arc_half_angle",
                          "arc_half_angle = %g is not in (0, pi/2]", arc_half_angle);
  if ((s = span_over_thickness(span, thickness, diag)) != PFAM_OK)
    return s;
  /* one rounding after b - t: halving b and t first would round twice for
   * subnormal lengths (b, c, t = 3, 1, 1 units of 2^-1074 at Theta = pi/6
   * gave R = 4 units, not 2, and a canopy the check refuses); 2 sin(Theta)
   * is exact, and b - t overflows only for t < 0 (an infinite R, refused
   * below as EDOM, the status the check gives such a t) */
  c = paper_canopy(span, chord, thickness, (span - thickness) / (2.0 * sin(arc_half_angle)),
                   arc_half_angle);
  if (!isfinite(c.arc_radius)) /* an angle so small that the radius overflows */
    return pfam_diag_fail(diag, PFAM_EDOM, "arc_half_angle",
                          "arc_half_angle = %g gives an arc radius (b - t)/(2 sin Theta) "
                          "beyond the largest double",
                          arc_half_angle);
  if ((s = pfami_canopy_check(&c, diag, &sin_th)) != PFAM_OK)
    return s;
  *out = c;
  return PFAM_OK;
}

/* pfam_canopy_from_span_radius: b = 2 R sin(Theta) + t solved for Theta. */
pfam_status pfam_canopy_from_span_radius(double span, double chord, double thickness,
                                         double arc_radius, pfam_canopy *out, pfam_diag *diag)
{
  pfam_canopy c;
  pfam_status s;
  double q, sin_th;
  if (out == NULL)
    return pfam_diag_fail(diag, PFAM_EINVAL, "out", "the output canopy is NULL");
  if ((s = nonfinite(span, chord, thickness, arc_radius, "arc_radius", diag)) != PFAM_OK)
    return s;
  if (!(arc_radius > 0.0))
    return pfam_diag_fail(diag, PFAM_EDOM, "arc_radius", "arc_radius = %g is not > 0", arc_radius);
  if ((s = span_over_thickness(span, thickness, diag)) != PFAM_OK)
    return s;
  /* (b - t)/(2R), rounded once, as in pfam_canopy_from_span_angle: 2R
   * cannot overflow up to R = 2^1000, and beyond it (b - t)/2 is exact
   * unless b - t < 2^-1021, when q underflows to 0 anyway */
  q = arc_radius <= 0x1p1000 ? (span - thickness) / (2.0 * arc_radius)
                             : 0.5 * (span - thickness) / arc_radius;
  if (!(q <= 1.0)) /* more than the semicircle */
    return pfam_diag_fail(diag, PFAM_EDOM, "span",
                          "b - t = %g is more than 2 R = %g (beyond the semicircle)",
                          span - thickness, 2.0 * arc_radius);
  c = paper_canopy(span, chord, thickness, arc_radius, asin(q));
  if (!(c.arc_half_angle > 0.0)) /* a half-angle that underflows: R beyond the span's reach */
    return pfam_diag_fail(diag, PFAM_EDOM, "arc_radius",
                          "arc_radius = %g is so large against b - t = %g that the half-angle "
                          "asin((b - t)/(2 R)) underflows to 0",
                          arc_radius, span - thickness);
  if ((s = pfami_canopy_check(&c, diag, &sin_th)) != PFAM_OK)
    return s;
  *out = c;
  return PFAM_OK;
}
