/*
 * section.c: the canopy's section shapes: the paper's ellipse, the NACA
 * 4-digit sections and the Clark Y, as a mean line and a thickness form.
 *
 * References:
 * - NACA 4-digit: Jacobs, Ward and Pinkerton, "The characteristics of 78
 *   related airfoil sections from tests in the variable-density wind
 *   tunnel", NACA Report 460 (1933); Abbott and von Doenhoff, "Theory of
 *   Wing Sections" (1959), sec. 6.4, Eqs. 6.2 (thickness) and 6.4 (mean
 *   line).
 * - Clark Y: the table below.
 *
 * Every section is a mean line y_c(x) and a thickness form T(x) of maximum
 * exactly 1, for x from the leading edge over the chord; the surfaces are
 * y_c +- (t/2) T, the thickness laid off normal to the chord (the common
 * simplification), so that t is exactly the section's maximum thickness.
 */
#include "shapes_internal.h"

/* A name for a message: at most 24 of its bytes, the unprintable shown as
 * \xNN. */
#define PFAMI_QUOTED 100
static const char *spec_quoted(const char *t, char out[PFAMI_QUOTED])
{
  size_t i, o = 0;
  for (i = 0; i < 24 && t[i] != '\0'; ++i) {
    const unsigned char ch = (unsigned char)t[i];
    if (ch >= 0x20 && ch < 0x7f)
      out[o++] = (char)ch;
    else
      o += (size_t)snprintf(out + o, 5, "\\x%02x", ch);
  }
  if (t[i] != '\0')
    o += (size_t)snprintf(out + o, 4, "...");
  out[o] = '\0';
  return out;
}

/* ---- NACA 4-digit ------------------------------------------------------ */

/* The thickness form y_t / (5 tau) of Abbott and von Doenhoff's Eq. 6.2 in
 * u = sqrt(x), with the x^4 coefficient -0.1036 for the published -0.1015,
 * so that the section closes at one trailing-edge point (the published
 * form leaves 0.0021 x 5 tau = 0.126% of the chord open at 12%). */
static const double naca_a[5] = {0.2969, -0.1260, -0.3516, 0.2843, -0.1036};

static double naca_form(double u)
{
  const double x = u * u;
  return u * naca_a[0] + x * (naca_a[1] + x * (naca_a[2] + x * (naca_a[3] + x * naca_a[4])));
}

/* The form's maximum, by Newton's method on its derivative in u from
 * x = 0.3 (the published maximum): 0.1000119 at x = 0.2995, to rounding
 * after 6 steps (quadratic convergence from 1e-3); 8 are taken. */
static double naca_form_max(void)
{
  double u = 0.5477225575051661;
  int k;
  for (k = 0; k < 8; ++k) {
    const double x = u * u;
    const double d1 =
        naca_a[0] +
        u * (2.0 * naca_a[1] + x * (4.0 * naca_a[2] + x * (6.0 * naca_a[3] + x * 8.0 * naca_a[4])));
    const double d2 =
        2.0 * naca_a[1] + x * (12.0 * naca_a[2] + x * (30.0 * naca_a[3] + x * 56.0 * naca_a[4]));
    u -= d1 / d2;
  }
  return naca_form(u);
}

/* The NACA 4-digit mean line (Eq. 6.4): two parabolas meeting at their
 * common maximum m at x = p. */
static double naca_mean(double m, double p, double x)
{
  if (x <= p)
    return m / (p * p) * (2.0 * p * x - x * x);
  return m / ((1.0 - p) * (1.0 - p)) * ((1.0 - 2.0 * p) + 2.0 * p * x - x * x);
}

/* ---- Clark Y ----------------------------------------------------------- */

/*
 * The Clark Y (V. E. Clark, 1922): ordinates in per cent of the chord at
 * the 17 stations of the NACA's tables, heights above the line of its flat
 * lower surface (which is flat from 30% of the chord aft; 11.7% thick; a
 * 0.12% thick trailing edge). This is the classic table of the section, as
 * reproduced in airfoil collections (for its history and description:
 * A. Piccirillo, "The Clark Y airfoil: a historical retrospective",
 * SAE/AIAA paper 2000-01-5517, 2000).
 *
 * From it:
 * - the chord is the line from the leading edge (x = 0, height 3.50) to
 *   the trailing edge, and heights are measured from it: a shear of the
 *   table's heights by a linear function of x, which keeps every vertical
 *   thickness;
 * - the trailing edge is closed by lowering the upper surface by
 *   0.12 x^4 per cent (the form of NACA's own closing of its 4-digit
 *   sections), which keeps the flat lower surface: 0.05% of the chord at
 *   80%, nothing ahead of 40% beyond 0.003%;
 * - the thickness (upper - lower) and the mean line ((upper + lower)/2) are
 *   each a natural cubic spline through the stations in u = sqrt(x), in
 *   which a round nose (thickness and mean line ~ sqrt(x)) is smooth. The
 *   surfaces pass through the table's ordinates at the stations; between
 *   them the lower surface is flat from 30% aft within 1e-5 of the chord
 *   (the table's last digit is 1e-4).
 */
static const double clarky_x[PFAMI_CLARKY_N] = {0.0,  1.25, 2.5,  5.0,  7.5,  10.0,
                                                15.0, 20.0, 30.0, 40.0, 50.0, 60.0,
                                                70.0, 80.0, 90.0, 95.0, 100.0};
static const double clarky_upper[PFAMI_CLARKY_N] = {3.50,  5.45,  6.50,  7.90,  8.85,  9.60,
                                                    10.69, 11.36, 11.70, 11.40, 10.52, 9.15,
                                                    7.35,  5.22,  2.80,  1.49,  0.12};
static const double clarky_lower[PFAMI_CLARKY_N] = {
    3.50, 1.93, 1.47, 0.93, 0.63, 0.42, 0.15, 0.03, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};

/* The second derivatives y2 of the natural cubic spline through (u, y):
 * the tridiagonal system of its continuous slopes, by elimination. */
static void spline_make(const double *u, const double *y, double *y2)
{
  double c[PFAMI_CLARKY_N], r[PFAMI_CLARKY_N];
  int i;
  c[0] = r[0] = 0.0; /* natural: y2 = 0 at both ends */
  for (i = 1; i + 1 < PFAMI_CLARKY_N; ++i) {
    const double h0 = u[i] - u[i - 1], h1 = u[i + 1] - u[i];
    const double rhs = 6.0 * ((y[i + 1] - y[i]) / h1 - (y[i] - y[i - 1]) / h0);
    const double piv = 2.0 * (h0 + h1) - h0 * c[i - 1];
    c[i] = h1 / piv;
    r[i] = (rhs - h0 * r[i - 1]) / piv;
  }
  y2[PFAMI_CLARKY_N - 1] = 0.0;
  for (i = PFAMI_CLARKY_N - 2; i >= 0; --i)
    y2[i] = r[i] - c[i] * y2[i + 1];
}

/* the spline on interval k, at fraction w of it */
static double spline_piece(const double *u, const double *y, const double *y2, int k, double w)
{
  const double h = u[k + 1] - u[k], a = 1.0 - w;
  return a * y[k] + w * y[k + 1] +
         ((a * a * a - a) * y2[k] + (w * w * w - w) * y2[k + 1]) * (h * h / 6.0);
}

static double spline_at(const double *u, const double *y, const double *y2, double v)
{
  int k = 0;
  while (k < PFAMI_CLARKY_N - 2 && v > u[k + 1])
    ++k;
  return spline_piece(u, y, y2, k, (v - u[k]) / (u[k + 1] - u[k]));
}

/* The spline's maximum and where it is (in u): the knots and the zeros of
 * its derivative, a quadratic in the fraction w of each interval,
 * a w^2 + b w + c0 with a = h^2 (y2[k+1] - y2[k]) / 2, b = h^2 y2[k],
 * c0 = y[k+1] - y[k] - h^2 (2 y2[k] + y2[k+1]) / 6. */
static double spline_max(const double *u, const double *y, const double *y2, double *where)
{
  double best = y[0], at = u[0];
  int k, r;
  for (k = 0; k + 1 < PFAMI_CLARKY_N; ++k) {
    const double h = u[k + 1] - u[k], h2 = h * h;
    const double a = 0.5 * h2 * (y2[k + 1] - y2[k]), b = h2 * y2[k];
    const double c0 = y[k + 1] - y[k] - h2 * (2.0 * y2[k] + y2[k + 1]) / 6.0;
    const double disc = b * b - 4.0 * a * c0;
    if (y[k + 1] > best) {
      best = y[k + 1];
      at = u[k + 1];
    }
    if (disc >= 0.0) {
      /* the roots without cancellation: q / a and c0 / q */
      const double q = -0.5 * (b + (b < 0.0 ? -sqrt(disc) : sqrt(disc)));
      const double w[2] = {q / a, c0 / q};
      for (r = 0; r < 2; ++r)
        if (w[r] > 0.0 && w[r] < 1.0) {
          const double v = spline_piece(u, y, y2, k, w[r]);
          if (v > best) {
            best = v;
            at = u[k] + w[r] * h;
          }
        }
    }
  }
  *where = at;
  return best;
}

/* The Clark Y's thickness (upper - lower) and mean line, both from its
 * chord, in chord units, at the stations; their splines in u. */
static void clarky_make(pfami_section *S)
{
  int i;
  for (i = 0; i < PFAMI_CLARKY_N; ++i) {
    const double x = clarky_x[i] / 100.0, x4 = x * x * x * x;
    const double up = clarky_upper[i] - 0.12 * x4, lo = clarky_lower[i];
    const double chord = clarky_upper[0] * (1.0 - x); /* the chord line: LE at 3.50, TE at 0 */
    S->u[i] = sqrt(x);
    S->th[i] = (up - lo) / 100.0;
    S->mn[i] = (0.5 * (up + lo) - chord) / 100.0;
  }
  spline_make(S->u, S->th, S->th2);
  spline_make(S->u, S->mn, S->mn2);
}

/* ---- the section ------------------------------------------------------- */

pfam_section pfam_section_ellipse(void)
{
  pfam_section s;
  s.kind = PFAM_SECTION_ELLIPSE;
  s.camber = 0.0;
  s.camber_position = 0.5;
  return s;
}

/* ELLIPSE and NACA4 take the NACA mean line; CLARKY its own. */
static int naca_line(pfam_section_kind k)
{
  return k != PFAM_SECTION_CLARKY;
}

pfam_status pfami_section_check(const pfam_section *s, const char *prefix, pfam_diag *diag)
{
  char field[PFAM_DIAG_FIELD_LEN];
  if (s == NULL)
    return pfami_fail_null(diag, prefix);
  if (s->kind != PFAM_SECTION_ELLIPSE && s->kind != PFAM_SECTION_NACA4 &&
      s->kind != PFAM_SECTION_CLARKY) {
    (void)snprintf(field, sizeof field, "%s.kind", prefix);
    return pfam_diag_fail(diag, PFAM_EINVAL, field,
                          "kind = %d is not PFAM_SECTION_ELLIPSE, _NACA4 or _CLARKY", (int)s->kind);
  }
  (void)snprintf(field, sizeof field, "%s.camber", prefix);
  if (!isfinite(s->camber))
    return pfam_diag_fail(diag, PFAM_ENONFINITE, field, "camber = %g", s->camber);
  if (naca_line(s->kind) && s->camber > 0.0 && !isfinite(s->camber_position)) {
    (void)snprintf(field, sizeof field, "%s.camber_position", prefix);
    return pfam_diag_fail(diag, PFAM_ENONFINITE, field, "camber_position = %g", s->camber_position);
  }
  if (!(s->camber >= 0.0 && s->camber <= PFAM_SECTION_MAX_CAMBER))
    return pfam_diag_fail(diag, PFAM_EDOM, field, "camber = %g is not in [0, %g]", s->camber,
                          PFAM_SECTION_MAX_CAMBER);
  if (naca_line(s->kind) && s->camber > 0.0 &&
      !(s->camber_position > 0.05 && s->camber_position < 0.95)) {
    (void)snprintf(field, sizeof field, "%s.camber_position", prefix);
    return pfam_diag_fail(diag, PFAM_EDOM, field, "camber_position = %g is not in (0.05, 0.95)",
                          s->camber_position);
  }
  return PFAM_OK;
}

void pfami_section_init(const pfam_section *s, pfami_section *S)
{
  double where;
  memset(S, 0, sizeof *S);
  S->kind = s->kind;
  S->plain = s->kind == PFAM_SECTION_ELLIPSE && s->camber == 0.0;
  if (naca_line(s->kind) && s->camber > 0.0) {
    S->m = s->camber;
    S->p = s->camber_position;
  }
  S->form_scale = 1.0;
  if (s->kind == PFAM_SECTION_NACA4) {
    S->form_scale = 1.0 / naca_form_max();
  } else if (s->kind == PFAM_SECTION_CLARKY) {
    clarky_make(S);
    S->form_scale = 1.0 / spline_max(S->u, S->th, S->th2, &where);
    S->mean_scale = s->camber / spline_max(S->u, S->mn, S->mn2, &where);
  }
}

void pfami_section_at(const pfami_section *S, double x, double *mean, double *form)
{
  const double u = sqrt(x);
  double f;
  if (S->kind == PFAM_SECTION_CLARKY) {
    *mean = S->mean_scale * spline_at(S->u, S->mn, S->mn2, u);
    f = spline_at(S->u, S->th, S->th2, u);
  } else {
    *mean = S->m > 0.0 ? naca_mean(S->m, S->p, x) : 0.0;
    f = S->kind == PFAM_SECTION_NACA4 ? naca_form(u) : 2.0 * sqrt(x * (1.0 - x));
  }
  /* no thickness below 0 at the closed trailing edge, where the form is a
   * rounding from 0 */
  *form = f > 0.0 ? S->form_scale * f : 0.0;
}

pfam_status pfam_section_eval(const pfam_section *s, double thickness_ratio, double x, double *mean,
                              double *half_thickness, pfam_diag *diag)
{
  pfami_section S;
  pfam_diag sd;
  pfam_status st;
  double m, f;
  if (mean == NULL)
    return pfami_fail_null(diag, "mean");
  if (half_thickness == NULL)
    return pfami_fail_null(diag, "half_thickness");
  /* the section's own failure waits for the order of status.h */
  memset(&sd, 0, sizeof sd);
  sd.index_base = diag != NULL ? diag->index_base : 0;
  st = pfami_section_check(s, "s", &sd);
  if (st == PFAM_EINVAL || st == PFAM_ENONFINITE) {
    if (diag != NULL)
      *diag = sd;
    return st;
  }
  if (!isfinite(thickness_ratio))
    return pfam_diag_fail(diag, PFAM_ENONFINITE, "thickness_ratio", "thickness_ratio = %g",
                          thickness_ratio);
  if (!isfinite(x))
    return pfam_diag_fail(diag, PFAM_ENONFINITE, "x", "x = %g", x);
  if (st != PFAM_OK) {
    if (diag != NULL)
      *diag = sd;
    return st;
  }
  if (!(thickness_ratio > 0.0 && thickness_ratio <= 1.0))
    return pfam_diag_fail(diag, PFAM_EDOM, "thickness_ratio",
                          "thickness_ratio = %g is not in (0, 1]", thickness_ratio);
  if (!(x >= 0.0 && x <= 1.0))
    return pfam_diag_fail(diag, PFAM_EDOM, "x", "x = %g is not in [0, 1]", x);
  pfami_section_init(s, &S);
  pfami_section_at(&S, x, &m, &f);
  *mean = m;
  *half_thickness = 0.5 * thickness_ratio * f;
  return PFAM_OK;
}

pfam_status pfam_section_parse(const char *spec, pfam_section *out, double *thickness_ratio,
                               pfam_diag *diag)
{
  pfam_section s = pfam_section_ellipse();
  double tr = 0.0;
  char q[PFAMI_QUOTED];
  if (spec == NULL)
    return pfami_fail_null(diag, "section");
  if (out == NULL)
    return pfami_fail_null(diag, "out");
  if (strcmp(spec, "ellipse") == 0) {
    /* the paper's: no camber, no thickness of its own */
  } else if (strncmp(spec, "naca4:", 6) == 0) {
    const char *d = spec + 6;
    int k;
    for (k = 0; k < 4; ++k)
      if (d[k] < '0' || d[k] > '9')
        break;
    if (k < 4 || d[4] != '\0')
      return pfam_diag_fail(diag, PFAM_EINVAL, "section", "%s is not naca4: and four digits",
                            spec_quoted(spec, q));
    /* M0XX (camber at the leading edge), 0PXX with P > 0 (a position of no
     * camber) and MP00 (no thickness) are digits of no section */
    if ((d[0] != '0') != (d[1] != '0'))
      return pfam_diag_fail(diag, PFAM_EDOM, "section",
                            "%s has %s: camber and its position are both zero or both not", spec,
                            d[0] != '0' ? "camber at the leading edge" : "a position of no camber");
    if (d[2] == '0' && d[3] == '0')
      return pfam_diag_fail(diag, PFAM_EDOM, "section", "%s has no thickness", spec);
    s.kind = PFAM_SECTION_NACA4;
    if (d[0] != '0') {
      s.camber = (d[0] - '0') / 100.0;
      s.camber_position = (d[1] - '0') / 10.0;
    }
    tr = (10 * (d[2] - '0') + (d[3] - '0')) / 100.0;
  } else if (strcmp(spec, "clarky") == 0) {
    pfami_section S;
    double where;
    s.kind = PFAM_SECTION_CLARKY;
    clarky_make(&S);
    s.camber = spline_max(S.u, S.mn, S.mn2, &where);
    s.camber_position = where * where;
    tr = PFAM_SECTION_CLARKY_THICKNESS;
  } else {
    return pfam_diag_fail(diag, PFAM_EINVAL, "section", "%s is not ellipse, naca4:MPXX or clarky",
                          spec_quoted(spec, q));
  }
  *out = s;
  if (thickness_ratio != NULL)
    *thickness_ratio = tr;
  return PFAM_OK;
}
